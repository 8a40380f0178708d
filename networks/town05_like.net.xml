<?xml version="1.0" encoding="UTF-8"?>

<!-- town05_like.net.xml: built by harness.sumo.netbuild from networks/src/town05_like/ with netconvert 1.28.0, options: offset.disable-normalization sidewalks.guess default.sidewalk-width=2.0 crossings.guess no-turnarounds default.junctions.radius=8 tls.default-type=static junctions.corner-detail=5 output.original-names=false xml-validation=never -->

<net version="1.20" junctionCornerDetail="5" walkingareas="true" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="0.00,0.00,620.00,500.00" origBoundary="0.00,0.00,620.00,500.00" projParameter="!"/>

    <edge id=":g00_0" function="internal">
        <lane id=":g00_0_0" index="0" disallow="pedestrian" speed="8.42" length="11.68" width="3.50" shape="149.75,140.00 149.14,135.73 147.31,132.69 144.27,130.86 144.00,130.82"/>
    </edge>
    <edge id=":g00_1" function="internal">
        <lane id=":g00_1_0" index="0" disallow="pedestrian" speed="13.89" length="30.00" width="3.50" shape="149.75,140.00 149.75,110.00"/>
        <lane id=":g00_1_1" index="1" disallow="pedestrian" speed="13.89" length="30.00" width="3.50" shape="153.25,140.00 153.25,110.00"/>
    </edge>
    <edge id=":g00_3" function="internal">
        <lane id=":g00_3_0" index="0" disallow="pedestrian" speed="10.88" length="6.07" width="3.50" shape="153.25,140.00 154.11,133.99"/>
    </edge>
    <edge id=":g00_16" function="internal">
        <lane id=":g00_16_0" index="0" disallow="pedestrian" speed="8.42" length="4.04" width="3.50" shape="144.00,130.82 140.00,130.25"/>
    </edge>
    <edge id=":g00_17" function="internal">
        <lane id=":g00_17_0" index="0" disallow="pedestrian" speed="10.88" length="20.94" width="3.50" shape="154.11,133.99 154.30,132.67 157.44,127.44 162.67,124.30 170.00,123.25"/>
    </edge>
    <edge id=":g00_4" function="internal">
        <lane id=":g00_4_0" index="0" disallow="pedestrian" speed="8.42" length="11.68" width="3.50" shape="170.00,130.25 165.73,130.86 162.69,132.69 160.86,135.73 160.82,136.00"/>
    </edge>
    <edge id=":g00_5" function="internal">
        <lane id=":g00_5_0" index="0" disallow="pedestrian" speed="13.89" length="30.00" width="3.50" shape="170.00,130.25 140.00,130.25"/>
        <lane id=":g00_5_1" index="1" disallow="pedestrian" speed="13.89" length="30.00" width="3.50" shape="170.00,126.75 140.00,126.75"/>
    </edge>
    <edge id=":g00_7" function="internal">
        <lane id=":g00_7_0" index="0" disallow="pedestrian" speed="10.88" length="6.07" width="3.50" shape="170.00,126.75 163.99,125.89"/>
    </edge>
    <edge id=":g00_18" function="internal">
        <lane id=":g00_18_0" index="0" disallow="pedestrian" speed="8.42" length="4.04" width="3.50" shape="160.82,136.00 160.25,140.00"/>
    </edge>
    <edge id=":g00_19" function="internal">
        <lane id=":g00_19_0" index="0" disallow="pedestrian" speed="10.88" length="20.94" width="3.50" shape="163.99,125.89 162.67,125.70 157.44,122.56 154.30,117.33 153.25,110.00"/>
    </edge>
    <edge id=":g00_8" function="internal">
        <lane id=":g00_8_0" index="0" disallow="pedestrian" speed="8.42" length="11.68" width="3.50" shape="160.25,110.00 160.86,114.27 162.69,117.31 165.73,119.14 166.00,119.18"/>
    </edge>
    <edge id=":g00_9" function="internal">
        <lane id=":g00_9_0" index="0" disallow="pedestrian" speed="13.89" length="30.00" width="3.50" shape="160.25,110.00 160.25,140.00"/>
        <lane id=":g00_9_1" index="1" disallow="pedestrian" speed="13.89" length="30.00" width="3.50" shape="156.75,110.00 156.75,140.00"/>
    </edge>
    <edge id=":g00_11" function="internal">
        <lane id=":g00_11_0" index="0" disallow="pedestrian" speed="10.88" length="6.07" width="3.50" shape="156.75,110.00 155.89,116.01"/>
    </edge>
    <edge id=":g00_20" function="internal">
        <lane id=":g00_20_0" index="0" disallow="pedestrian" speed="8.42" length="4.04" width="3.50" shape="166.00,119.18 170.00,119.75"/>
    </edge>
    <edge id=":g00_21" function="internal">
        <lane id=":g00_21_0" index="0" disallow="pedestrian" speed="10.88" length="20.94" width="3.50" shape="155.89,116.01 155.70,117.33 152.56,122.56 147.33,125.70 140.00,126.75"/>
    </edge>
    <edge id=":g00_12" function="internal">
        <lane id=":g00_12_0" index="0" disallow="pedestrian" speed="8.42" length="11.68" width="3.50" shape="140.00,119.75 144.27,119.14 147.31,117.31 149.14,114.27 149.18,114.00"/>
    </edge>
    <edge id=":g00_13" function="internal">
        <lane id=":g00_13_0" index="0" disallow="pedestrian" speed="13.89" length="30.00" width="3.50" shape="140.00,119.75 170.00,119.75"/>
        <lane id=":g00_13_1" index="1" disallow="pedestrian" speed="13.89" length="30.00" width="3.50" shape="140.00,123.25 170.00,123.25"/>
    </edge>
    <edge id=":g00_15" function="internal">
        <lane id=":g00_15_0" index="0" disallow="pedestrian" speed="10.88" length="6.07" width="3.50" shape="140.00,123.25 146.01,124.11"/>
    </edge>
    <edge id=":g00_22" function="internal">
        <lane id=":g00_22_0" index="0" disallow="pedestrian" speed="8.42" length="4.04" width="3.50" shape="149.18,114.00 149.75,110.00"/>
    </edge>
    <edge id=":g00_23" function="internal">
        <lane id=":g00_23_0" index="0" disallow="pedestrian" speed="10.88" length="20.94" width="3.50" shape="146.01,124.11 147.33,124.30 152.56,127.44 155.70,132.67 156.75,140.00"/>
    </edge>
    <edge id=":g00_c0" function="crossing" crossingEdges="g00_g01 g01_g00">
        <lane id=":g00_c0_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="162.00,138.00 148.00,138.00" outlineShape="162.10,140.00 147.90,140.00 147.78,137.56 147.26,136.00 162.74,136.00 162.22,137.56"/>
    </edge>
    <edge id=":g00_c1" function="crossing" crossingEdges="g00_g10 g10_g00">
        <lane id=":g00_c1_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="168.00,118.00 168.00,132.00" outlineShape="170.00,117.90 170.00,132.10 167.56,132.22 166.00,132.74 166.00,117.26 167.56,117.78"/>
    </edge>
    <edge id=":g00_c2" function="crossing" crossingEdges="g00_rb0 rb0_g00">
        <lane id=":g00_c2_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="148.00,112.00 162.00,112.00" outlineShape="147.90,110.00 162.10,110.00 162.22,112.44 162.74,114.00 147.26,114.00 147.78,112.44"/>
    </edge>
    <edge id=":g00_c3" function="crossing" crossingEdges="g00_rl0 rl0_g00">
        <lane id=":g00_c3_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="142.00,132.00 142.00,118.00" outlineShape="140.00,132.10 140.00,117.90 142.44,117.78 144.00,117.26 144.00,132.74 142.44,132.22"/>
    </edge>
    <edge id=":g00_w0" function="walkingarea">
        <lane id=":g00_w0_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="140.00,132.00 140.00,134.00 146.00,140.00 148.00,140.00 147.78,137.56 147.11,135.56 146.00,134.00 144.44,132.89 142.44,132.22"/>
    </edge>
    <edge id=":g00_w1" function="walkingarea">
        <lane id=":g00_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="162.00,140.00 164.00,140.00 170.00,134.00 170.00,132.00 167.56,132.22 165.56,132.89 164.00,134.00 162.89,135.56 162.22,137.56"/>
    </edge>
    <edge id=":g00_w2" function="walkingarea">
        <lane id=":g00_w2_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="170.00,118.00 170.00,116.00 164.00,110.00 162.00,110.00 162.22,112.44 162.89,114.44 164.00,116.00 165.56,117.11 167.56,117.78"/>
    </edge>
    <edge id=":g00_w3" function="walkingarea">
        <lane id=":g00_w3_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="148.00,110.00 146.00,110.00 140.00,116.00 140.00,118.00 142.44,117.78 144.44,117.11 146.00,116.00 147.11,114.44 147.78,112.44"/>
    </edge>
    <edge id=":g01_0" function="internal">
        <lane id=":g01_0_0" index="0" disallow="pedestrian" speed="8.42" length="11.68" width="3.50" shape="149.75,265.00 149.14,260.73 147.31,257.69 144.27,255.86 144.00,255.82"/>
    </edge>
    <edge id=":g01_1" function="internal">
        <lane id=":g01_1_0" index="0" disallow="pedestrian" speed="13.89" length="30.00" width="3.50" shape="149.75,265.00 149.75,235.00"/>
        <lane id=":g01_1_1" index="1" disallow="pedestrian" speed="13.89" length="30.00" width="3.50" shape="153.25,265.00 153.25,235.00"/>
    </edge>
    <edge id=":g01_3" function="internal">
        <lane id=":g01_3_0" index="0" disallow="pedestrian" speed="10.88" length="6.07" width="3.50" shape="153.25,265.00 154.11,258.99"/>
    </edge>
    <edge id=":g01_16" function="internal">
        <lane id=":g01_16_0" index="0" disallow="pedestrian" speed="8.42" length="4.04" width="3.50" shape="144.00,255.82 140.00,255.25"/>
    </edge>
    <edge id=":g01_17" function="internal">
        <lane id=":g01_17_0" index="0" disallow="pedestrian" speed="10.88" length="20.94" width="3.50" shape="154.11,258.99 154.30,257.67 157.44,252.44 162.67,249.30 170.00,248.25"/>
    </edge>
    <edge id=":g01_4" function="internal">
        <lane id=":g01_4_0" index="0" disallow="pedestrian" speed="8.42" length="11.68" width="3.50" shape="170.00,255.25 165.73,255.86 162.69,257.69 160.86,260.73 160.82,261.00"/>
    </edge>
    <edge id=":g01_5" function="internal">
        <lane id=":g01_5_0" index="0" disallow="pedestrian" speed="13.89" length="30.00" width="3.50" shape="170.00,255.25 140.00,255.25"/>
        <lane id=":g01_5_1" index="1" disallow="pedestrian" speed="13.89" length="30.00" width="3.50" shape="170.00,251.75 140.00,251.75"/>
    </edge>
    <edge id=":g01_7" function="internal">
        <lane id=":g01_7_0" index="0" disallow="pedestrian" speed="10.88" length="6.07" width="3.50" shape="170.00,251.75 163.99,250.89"/>
    </edge>
    <edge id=":g01_18" function="internal">
        <lane id=":g01_18_0" index="0" disallow="pedestrian" speed="8.42" length="4.04" width="3.50" shape="160.82,261.00 160.25,265.00"/>
    </edge>
    <edge id=":g01_19" function="internal">
        <lane id=":g01_19_0" index="0" disallow="pedestrian" speed="10.88" length="20.94" width="3.50" shape="163.99,250.89 162.67,250.70 157.44,247.56 154.30,242.33 153.25,235.00"/>
    </edge>
    <edge id=":g01_8" function="internal">
        <lane id=":g01_8_0" index="0" disallow="pedestrian" speed="8.42" length="11.68" width="3.50" shape="160.25,235.00 160.86,239.27 162.69,242.31 165.73,244.14 166.00,244.18"/>
    </edge>
    <edge id=":g01_9" function="internal">
        <lane id=":g01_9_0" index="0" disallow="pedestrian" speed="13.89" length="30.00" width="3.50" shape="160.25,235.00 160.25,265.00"/>
        <lane id=":g01_9_1" index="1" disallow="pedestrian" speed="13.89" length="30.00" width="3.50" shape="156.75,235.00 156.75,265.00"/>
    </edge>
    <edge id=":g01_11" function="internal">
        <lane id=":g01_11_0" index="0" disallow="pedestrian" speed="10.88" length="6.07" width="3.50" shape="156.75,235.00 155.89,241.01"/>
    </edge>
    <edge id=":g01_20" function="internal">
        <lane id=":g01_20_0" index="0" disallow="pedestrian" speed="8.42" length="4.04" width="3.50" shape="166.00,244.18 170.00,244.75"/>
    </edge>
    <edge id=":g01_21" function="internal">
        <lane id=":g01_21_0" index="0" disallow="pedestrian" speed="10.88" length="20.94" width="3.50" shape="155.89,241.01 155.70,242.33 152.56,247.56 147.33,250.70 140.00,251.75"/>
    </edge>
    <edge id=":g01_12" function="internal">
        <lane id=":g01_12_0" index="0" disallow="pedestrian" speed="8.42" length="11.68" width="3.50" shape="140.00,244.75 144.27,244.14 147.31,242.31 149.14,239.27 149.18,239.00"/>
    </edge>
    <edge id=":g01_13" function="internal">
        <lane id=":g01_13_0" index="0" disallow="pedestrian" speed="13.89" length="30.00" width="3.50" shape="140.00,244.75 170.00,244.75"/>
        <lane id=":g01_13_1" index="1" disallow="pedestrian" speed="13.89" length="30.00" width="3.50" shape="140.00,248.25 170.00,248.25"/>
    </edge>
    <edge id=":g01_15" function="internal">
        <lane id=":g01_15_0" index="0" disallow="pedestrian" speed="10.88" length="6.07" width="3.50" shape="140.00,248.25 146.01,249.11"/>
    </edge>
    <edge id=":g01_22" function="internal">
        <lane id=":g01_22_0" index="0" disallow="pedestrian" speed="8.42" length="4.04" width="3.50" shape="149.18,239.00 149.75,235.00"/>
    </edge>
    <edge id=":g01_23" function="internal">
        <lane id=":g01_23_0" index="0" disallow="pedestrian" speed="10.88" length="20.94" width="3.50" shape="146.01,249.11 147.33,249.30 152.56,252.44 155.70,257.67 156.75,265.00"/>
    </edge>
    <edge id=":g01_c0" function="crossing" crossingEdges="g01_g02 g02_g01">
        <lane id=":g01_c0_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="162.00,263.00 148.00,263.00" outlineShape="162.10,265.00 147.90,265.00 147.78,262.56 147.26,261.00 162.74,261.00 162.22,262.56"/>
    </edge>
    <edge id=":g01_c1" function="crossing" crossingEdges="g01_m1a m1a_g01">
        <lane id=":g01_c1_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="168.00,243.00 168.00,257.00" outlineShape="170.00,242.90 170.00,257.00 167.56,257.22 166.00,257.74 166.00,242.26 167.56,242.78"/>
    </edge>
    <edge id=":g01_c2" function="crossing" crossingEdges="g01_g00 g00_g01">
        <lane id=":g01_c2_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="148.00,237.00 162.00,237.00" outlineShape="147.90,235.00 162.10,235.00 162.22,237.44 162.74,239.00 147.26,239.00 147.78,237.44"/>
    </edge>
    <edge id=":g01_c3" function="crossing" crossingEdges="g01_rl1 rl1_g01">
        <lane id=":g01_c3_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="142.00,257.00 142.00,243.00" outlineShape="140.00,257.00 140.00,242.90 142.44,242.78 144.00,242.26 144.00,257.74 142.44,257.22"/>
    </edge>
    <edge id=":g01_w0" function="walkingarea">
        <lane id=":g01_w0_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="140.00,257.00 140.00,259.00 146.00,265.00 148.00,265.00 147.78,262.56 147.11,260.56 146.00,259.00 144.44,257.89 142.44,257.22"/>
    </edge>
    <edge id=":g01_w1" function="walkingarea">
        <lane id=":g01_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="162.00,265.00 164.00,265.00 170.00,259.00 170.00,257.00 167.56,257.22 165.56,257.89 164.00,259.00 162.89,260.56 162.22,262.56"/>
    </edge>
    <edge id=":g01_w2" function="walkingarea">
        <lane id=":g01_w2_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="170.00,243.00 170.00,241.00 164.00,235.00 162.00,235.00 162.22,237.44 162.89,239.44 164.00,241.00 165.56,242.11 167.56,242.78"/>
    </edge>
    <edge id=":g01_w3" function="walkingarea">
        <lane id=":g01_w3_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="148.00,235.00 146.00,235.00 140.00,241.00 140.00,243.00 142.44,242.78 144.44,242.11 146.00,241.00 147.11,239.44 147.78,237.44"/>
    </edge>
    <edge id=":g02_0" function="internal">
        <lane id=":g02_0_0" index="0" disallow="pedestrian" speed="8.42" length="11.68" width="3.50" shape="149.75,390.00 149.14,385.73 147.31,382.69 144.27,380.86 144.00,380.82"/>
    </edge>
    <edge id=":g02_1" function="internal">
        <lane id=":g02_1_0" index="0" disallow="pedestrian" speed="13.89" length="30.00" width="3.50" shape="149.75,390.00 149.75,360.00"/>
        <lane id=":g02_1_1" index="1" disallow="pedestrian" speed="13.89" length="30.00" width="3.50" shape="153.25,390.00 153.25,360.00"/>
    </edge>
    <edge id=":g02_3" function="internal">
        <lane id=":g02_3_0" index="0" disallow="pedestrian" speed="10.88" length="6.07" width="3.50" shape="153.25,390.00 154.11,383.99"/>
    </edge>
    <edge id=":g02_16" function="internal">
        <lane id=":g02_16_0" index="0" disallow="pedestrian" speed="8.42" length="4.04" width="3.50" shape="144.00,380.82 140.00,380.25"/>
    </edge>
    <edge id=":g02_17" function="internal">
        <lane id=":g02_17_0" index="0" disallow="pedestrian" speed="10.88" length="20.94" width="3.50" shape="154.11,383.99 154.30,382.67 157.44,377.44 162.67,374.30 170.00,373.25"/>
    </edge>
    <edge id=":g02_4" function="internal">
        <lane id=":g02_4_0" index="0" disallow="pedestrian" speed="8.42" length="11.68" width="3.50" shape="170.00,380.25 165.73,380.86 162.69,382.69 160.86,385.73 160.82,386.00"/>
    </edge>
    <edge id=":g02_5" function="internal">
        <lane id=":g02_5_0" index="0" disallow="pedestrian" speed="13.89" length="30.00" width="3.50" shape="170.00,380.25 140.00,380.25"/>
        <lane id=":g02_5_1" index="1" disallow="pedestrian" speed="13.89" length="30.00" width="3.50" shape="170.00,376.75 140.00,376.75"/>
    </edge>
    <edge id=":g02_7" function="internal">
        <lane id=":g02_7_0" index="0" disallow="pedestrian" speed="10.88" length="6.07" width="3.50" shape="170.00,376.75 163.99,375.89"/>
    </edge>
    <edge id=":g02_18" function="internal">
        <lane id=":g02_18_0" index="0" disallow="pedestrian" speed="8.42" length="4.04" width="3.50" shape="160.82,386.00 160.25,390.00"/>
    </edge>
    <edge id=":g02_19" function="internal">
        <lane id=":g02_19_0" index="0" disallow="pedestrian" speed="10.88" length="20.94" width="3.50" shape="163.99,375.89 162.67,375.70 157.44,372.56 154.30,367.33 153.25,360.00"/>
    </edge>
    <edge id=":g02_8" function="internal">
        <lane id=":g02_8_0" index="0" disallow="pedestrian" speed="8.42" length="11.68" width="3.50" shape="160.25,360.00 160.86,364.27 162.69,367.31 165.73,369.14 166.00,369.18"/>
    </edge>
    <edge id=":g02_9" function="internal">
        <lane id=":g02_9_0" index="0" disallow="pedestrian" speed="13.89" length="30.00" width="3.50" shape="160.25,360.00 160.25,390.00"/>
        <lane id=":g02_9_1" index="1" disallow="pedestrian" speed="13.89" length="30.00" width="3.50" shape="156.75,360.00 156.75,390.00"/>
    </edge>
    <edge id=":g02_11" function="internal">
        <lane id=":g02_11_0" index="0" disallow="pedestrian" speed="10.88" length="6.07" width="3.50" shape="156.75,360.00 155.89,366.01"/>
    </edge>
    <edge id=":g02_20" function="internal">
        <lane id=":g02_20_0" index="0" disallow="pedestrian" speed="8.42" length="4.04" width="3.50" shape="166.00,369.18 170.00,369.75"/>
    </edge>
    <edge id=":g02_21" function="internal">
        <lane id=":g02_21_0" index="0" disallow="pedestrian" speed="10.88" length="20.94" width="3.50" shape="155.89,366.01 155.70,367.33 152.56,372.56 147.33,375.70 140.00,376.75"/>
    </edge>
    <edge id=":g02_12" function="internal">
        <lane id=":g02_12_0" index="0" disallow="pedestrian" speed="8.42" length="11.68" width="3.50" shape="140.00,369.75 144.27,369.14 147.31,367.31 149.14,364.27 149.18,364.00"/>
    </edge>
    <edge id=":g02_13" function="internal">
        <lane id=":g02_13_0" index="0" disallow="pedestrian" speed="13.89" length="30.00" width="3.50" shape="140.00,369.75 170.00,369.75"/>
        <lane id=":g02_13_1" index="1" disallow="pedestrian" speed="13.89" length="30.00" width="3.50" shape="140.00,373.25 170.00,373.25"/>
    </edge>
    <edge id=":g02_15" function="internal">
        <lane id=":g02_15_0" index="0" disallow="pedestrian" speed="10.88" length="6.07" width="3.50" shape="140.00,373.25 146.01,374.11"/>
    </edge>
    <edge id=":g02_22" function="internal">
        <lane id=":g02_22_0" index="0" disallow="pedestrian" speed="8.42" length="4.04" width="3.50" shape="149.18,364.00 149.75,360.00"/>
    </edge>
    <edge id=":g02_23" function="internal">
        <lane id=":g02_23_0" index="0" disallow="pedestrian" speed="10.88" length="20.94" width="3.50" shape="146.01,374.11 147.33,374.30 152.56,377.44 155.70,382.67 156.75,390.00"/>
    </edge>
    <edge id=":g02_c0" function="crossing" crossingEdges="g02_rt0 rt0_g02">
        <lane id=":g02_c0_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="162.00,388.00 148.00,388.00" outlineShape="162.10,390.00 147.90,390.00 147.78,387.56 147.26,386.00 162.74,386.00 162.22,387.56"/>
    </edge>
    <edge id=":g02_c1" function="crossing" crossingEdges="g02_m1b m1b_g02">
        <lane id=":g02_c1_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="168.00,368.00 168.00,382.00" outlineShape="170.00,368.00 170.00,382.00 167.56,382.22 166.00,382.74 166.00,367.26 167.56,367.78"/>
    </edge>
    <edge id=":g02_c2" function="crossing" crossingEdges="g02_g01 g01_g02">
        <lane id=":g02_c2_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="148.00,362.00 162.00,362.00" outlineShape="147.90,360.00 162.10,360.00 162.22,362.44 162.74,364.00 147.26,364.00 147.78,362.44"/>
    </edge>
    <edge id=":g02_c3" function="crossing" crossingEdges="g02_rl2 rl2_g02">
        <lane id=":g02_c3_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="142.00,382.00 142.00,368.00" outlineShape="140.00,382.00 140.00,368.00 142.44,367.78 144.00,367.26 144.00,382.74 142.44,382.22"/>
    </edge>
    <edge id=":g02_w0" function="walkingarea">
        <lane id=":g02_w0_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="140.00,382.00 140.00,384.00 146.00,390.00 148.00,390.00 147.78,387.56 147.11,385.56 146.00,384.00 144.44,382.89 142.44,382.22"/>
    </edge>
    <edge id=":g02_w1" function="walkingarea">
        <lane id=":g02_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="162.00,390.00 164.00,390.00 170.00,384.00 170.00,382.00 167.56,382.22 165.56,382.89 164.00,384.00 162.89,385.56 162.22,387.56"/>
    </edge>
    <edge id=":g02_w2" function="walkingarea">
        <lane id=":g02_w2_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="170.00,368.00 170.00,366.00 164.00,360.00 162.00,360.00 162.22,362.44 162.89,364.44 164.00,366.00 165.56,367.11 167.56,367.78"/>
    </edge>
    <edge id=":g02_w3" function="walkingarea">
        <lane id=":g02_w3_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="148.00,360.00 146.00,360.00 140.00,366.00 140.00,368.00 142.44,367.78 144.44,367.11 146.00,366.00 147.11,364.44 147.78,362.44"/>
    </edge>
    <edge id=":g10_0" function="internal">
        <lane id=":g10_0_0" index="0" disallow="pedestrian" speed="8.42" length="11.68" width="3.50" shape="304.75,140.00 304.14,135.73 302.31,132.69 299.27,130.86 299.00,130.82"/>
    </edge>
    <edge id=":g10_1" function="internal">
        <lane id=":g10_1_0" index="0" disallow="pedestrian" speed="13.89" length="30.00" width="3.50" shape="304.75,140.00 304.75,110.00"/>
        <lane id=":g10_1_1" index="1" disallow="pedestrian" speed="13.89" length="30.00" width="3.50" shape="308.25,140.00 308.25,110.00"/>
    </edge>
    <edge id=":g10_3" function="internal">
        <lane id=":g10_3_0" index="0" disallow="pedestrian" speed="10.88" length="6.07" width="3.50" shape="308.25,140.00 309.11,133.99"/>
    </edge>
    <edge id=":g10_16" function="internal">
        <lane id=":g10_16_0" index="0" disallow="pedestrian" speed="8.42" length="4.04" width="3.50" shape="299.00,130.82 295.00,130.25"/>
    </edge>
    <edge id=":g10_17" function="internal">
        <lane id=":g10_17_0" index="0" disallow="pedestrian" speed="10.88" length="20.94" width="3.50" shape="309.11,133.99 309.30,132.67 312.44,127.44 317.67,124.30 325.00,123.25"/>
    </edge>
    <edge id=":g10_4" function="internal">
        <lane id=":g10_4_0" index="0" disallow="pedestrian" speed="8.42" length="11.68" width="3.50" shape="325.00,130.25 320.73,130.86 317.69,132.69 315.86,135.73 315.82,136.00"/>
    </edge>
    <edge id=":g10_5" function="internal">
        <lane id=":g10_5_0" index="0" disallow="pedestrian" speed="13.89" length="30.00" width="3.50" shape="325.00,130.25 295.00,130.25"/>
        <lane id=":g10_5_1" index="1" disallow="pedestrian" speed="13.89" length="30.00" width="3.50" shape="325.00,126.75 295.00,126.75"/>
    </edge>
    <edge id=":g10_7" function="internal">
        <lane id=":g10_7_0" index="0" disallow="pedestrian" speed="10.88" length="6.07" width="3.50" shape="325.00,126.75 318.99,125.89"/>
    </edge>
    <edge id=":g10_18" function="internal">
        <lane id=":g10_18_0" index="0" disallow="pedestrian" speed="8.42" length="4.04" width="3.50" shape="315.82,136.00 315.25,140.00"/>
    </edge>
    <edge id=":g10_19" function="internal">
        <lane id=":g10_19_0" index="0" disallow="pedestrian" speed="10.88" length="20.94" width="3.50" shape="318.99,125.89 317.67,125.70 312.44,122.56 309.30,117.33 308.25,110.00"/>
    </edge>
    <edge id=":g10_8" function="internal">
        <lane id=":g10_8_0" index="0" disallow="pedestrian" speed="8.42" length="11.68" width="3.50" shape="315.25,110.00 315.86,114.27 317.69,117.31 320.73,119.14 321.00,119.18"/>
    </edge>
    <edge id=":g10_9" function="internal">
        <lane id=":g10_9_0" index="0" disallow="pedestrian" speed="13.89" length="30.00" width="3.50" shape="315.25,110.00 315.25,140.00"/>
        <lane id=":g10_9_1" index="1" disallow="pedestrian" speed="13.89" length="30.00" width="3.50" shape="311.75,110.00 311.75,140.00"/>
    </edge>
    <edge id=":g10_11" function="internal">
        <lane id=":g10_11_0" index="0" disallow="pedestrian" speed="10.88" length="6.07" width="3.50" shape="311.75,110.00 310.89,116.01"/>
    </edge>
    <edge id=":g10_20" function="internal">
        <lane id=":g10_20_0" index="0" disallow="pedestrian" speed="8.42" length="4.04" width="3.50" shape="321.00,119.18 325.00,119.75"/>
    </edge>
    <edge id=":g10_21" function="internal">
        <lane id=":g10_21_0" index="0" disallow="pedestrian" speed="10.88" length="20.94" width="3.50" shape="310.89,116.01 310.70,117.33 307.56,122.56 302.33,125.70 295.00,126.75"/>
    </edge>
    <edge id=":g10_12" function="internal">
        <lane id=":g10_12_0" index="0" disallow="pedestrian" speed="8.42" length="11.68" width="3.50" shape="295.00,119.75 299.27,119.14 302.31,117.31 304.14,114.27 304.18,114.00"/>
    </edge>
    <edge id=":g10_13" function="internal">
        <lane id=":g10_13_0" index="0" disallow="pedestrian" speed="13.89" length="30.00" width="3.50" shape="295.00,119.75 325.00,119.75"/>
        <lane id=":g10_13_1" index="1" disallow="pedestrian" speed="13.89" length="30.00" width="3.50" shape="295.00,123.25 325.00,123.25"/>
    </edge>
    <edge id=":g10_15" function="internal">
        <lane id=":g10_15_0" index="0" disallow="pedestrian" speed="10.88" length="6.07" width="3.50" shape="295.00,123.25 301.01,124.11"/>
    </edge>
    <edge id=":g10_22" function="internal">
        <lane id=":g10_22_0" index="0" disallow="pedestrian" speed="8.42" length="4.04" width="3.50" shape="304.18,114.00 304.75,110.00"/>
    </edge>
    <edge id=":g10_23" function="internal">
        <lane id=":g10_23_0" index="0" disallow="pedestrian" speed="10.88" length="20.94" width="3.50" shape="301.01,124.11 302.33,124.30 307.56,127.44 310.70,132.67 311.75,140.00"/>
    </edge>
    <edge id=":g10_c0" function="crossing" crossingEdges="g10_m2a m2a_g10">
        <lane id=":g10_c0_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="317.00,138.00 303.00,138.00" outlineShape="317.00,140.00 303.00,140.00 302.78,137.56 302.26,136.00 317.74,136.00 317.22,137.56"/>
    </edge>
    <edge id=":g10_c1" function="crossing" crossingEdges="g10_m3b m3b_g10">
        <lane id=":g10_c1_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="323.00,118.00 323.00,132.00" outlineShape="325.00,117.90 325.00,132.10 322.56,132.22 321.00,132.74 321.00,117.26 322.56,117.78"/>
    </edge>
    <edge id=":g10_c2" function="crossing" crossingEdges="g10_rb1 rb1_g10">
        <lane id=":g10_c2_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="303.00,112.00 317.00,112.00" outlineShape="303.00,110.00 317.00,110.00 317.22,112.44 317.74,114.00 302.26,114.00 302.78,112.44"/>
    </edge>
    <edge id=":g10_c3" function="crossing" crossingEdges="g10_g00 g00_g10">
        <lane id=":g10_c3_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="297.00,132.00 297.00,118.00" outlineShape="295.00,132.10 295.00,117.90 297.44,117.78 299.00,117.26 299.00,132.74 297.44,132.22"/>
    </edge>
    <edge id=":g10_w0" function="walkingarea">
        <lane id=":g10_w0_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="295.00,132.00 295.00,134.00 301.00,140.00 303.00,140.00 302.78,137.56 302.11,135.56 301.00,134.00 299.44,132.89 297.44,132.22"/>
    </edge>
    <edge id=":g10_w1" function="walkingarea">
        <lane id=":g10_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="317.00,140.00 319.00,140.00 325.00,134.00 325.00,132.00 322.56,132.22 320.56,132.89 319.00,134.00 317.89,135.56 317.22,137.56"/>
    </edge>
    <edge id=":g10_w2" function="walkingarea">
        <lane id=":g10_w2_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="325.00,118.00 325.00,116.00 319.00,110.00 317.00,110.00 317.22,112.44 317.89,114.44 319.00,116.00 320.56,117.11 322.56,117.78"/>
    </edge>
    <edge id=":g10_w3" function="walkingarea">
        <lane id=":g10_w3_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="303.00,110.00 301.00,110.00 295.00,116.00 295.00,118.00 297.44,117.78 299.44,117.11 301.00,116.00 302.11,114.44 302.78,112.44"/>
    </edge>
    <edge id=":g11_0" function="internal">
        <lane id=":g11_0_0" index="0" disallow="pedestrian" speed="8.42" length="11.68" width="3.50" shape="304.75,265.00 304.14,260.73 302.31,257.69 299.27,255.86 299.00,255.82"/>
    </edge>
    <edge id=":g11_1" function="internal">
        <lane id=":g11_1_0" index="0" disallow="pedestrian" speed="13.89" length="30.00" width="3.50" shape="304.75,265.00 304.75,235.00"/>
        <lane id=":g11_1_1" index="1" disallow="pedestrian" speed="13.89" length="30.00" width="3.50" shape="308.25,265.00 308.25,235.00"/>
    </edge>
    <edge id=":g11_3" function="internal">
        <lane id=":g11_3_0" index="0" disallow="pedestrian" speed="10.88" length="6.07" width="3.50" shape="308.25,265.00 309.11,258.99"/>
    </edge>
    <edge id=":g11_16" function="internal">
        <lane id=":g11_16_0" index="0" disallow="pedestrian" speed="8.42" length="4.04" width="3.50" shape="299.00,255.82 295.00,255.25"/>
    </edge>
    <edge id=":g11_17" function="internal">
        <lane id=":g11_17_0" index="0" disallow="pedestrian" speed="10.88" length="20.94" width="3.50" shape="309.11,258.99 309.30,257.67 312.44,252.44 317.67,249.30 325.00,248.25"/>
    </edge>
    <edge id=":g11_4" function="internal">
        <lane id=":g11_4_0" index="0" disallow="pedestrian" speed="8.42" length="11.68" width="3.50" shape="325.00,255.25 320.73,255.86 317.69,257.69 315.86,260.73 315.82,261.00"/>
    </edge>
    <edge id=":g11_5" function="internal">
        <lane id=":g11_5_0" index="0" disallow="pedestrian" speed="13.89" length="30.00" width="3.50" shape="325.00,255.25 295.00,255.25"/>
        <lane id=":g11_5_1" index="1" disallow="pedestrian" speed="13.89" length="30.00" width="3.50" shape="325.00,251.75 295.00,251.75"/>
    </edge>
    <edge id=":g11_7" function="internal">
        <lane id=":g11_7_0" index="0" disallow="pedestrian" speed="10.88" length="6.07" width="3.50" shape="325.00,251.75 318.99,250.89"/>
    </edge>
    <edge id=":g11_18" function="internal">
        <lane id=":g11_18_0" index="0" disallow="pedestrian" speed="8.42" length="4.04" width="3.50" shape="315.82,261.00 315.25,265.00"/>
    </edge>
    <edge id=":g11_19" function="internal">
        <lane id=":g11_19_0" index="0" disallow="pedestrian" speed="10.88" length="20.94" width="3.50" shape="318.99,250.89 317.67,250.70 312.44,247.56 309.30,242.33 308.25,235.00"/>
    </edge>
    <edge id=":g11_8" function="internal">
        <lane id=":g11_8_0" index="0" disallow="pedestrian" speed="8.42" length="11.68" width="3.50" shape="315.25,235.00 315.86,239.27 317.69,242.31 320.73,244.14 321.00,244.18"/>
    </edge>
    <edge id=":g11_9" function="internal">
        <lane id=":g11_9_0" index="0" disallow="pedestrian" speed="13.89" length="30.00" width="3.50" shape="315.25,235.00 315.25,265.00"/>
        <lane id=":g11_9_1" index="1" disallow="pedestrian" speed="13.89" length="30.00" width="3.50" shape="311.75,235.00 311.75,265.00"/>
    </edge>
    <edge id=":g11_11" function="internal">
        <lane id=":g11_11_0" index="0" disallow="pedestrian" speed="10.88" length="6.07" width="3.50" shape="311.75,235.00 310.89,241.01"/>
    </edge>
    <edge id=":g11_20" function="internal">
        <lane id=":g11_20_0" index="0" disallow="pedestrian" speed="8.42" length="4.04" width="3.50" shape="321.00,244.18 325.00,244.75"/>
    </edge>
    <edge id=":g11_21" function="internal">
        <lane id=":g11_21_0" index="0" disallow="pedestrian" speed="10.88" length="20.94" width="3.50" shape="310.89,241.01 310.70,242.33 307.56,247.56 302.33,250.70 295.00,251.75"/>
    </edge>
    <edge id=":g11_12" function="internal">
        <lane id=":g11_12_0" index="0" disallow="pedestrian" speed="8.42" length="11.68" width="3.50" shape="295.00,244.75 299.27,244.14 302.31,242.31 304.14,239.27 304.18,239.00"/>
    </edge>
    <edge id=":g11_13" function="internal">
        <lane id=":g11_13_0" index="0" disallow="pedestrian" speed="13.89" length="30.00" width="3.50" shape="295.00,244.75 325.00,244.75"/>
        <lane id=":g11_13_1" index="1" disallow="pedestrian" speed="13.89" length="30.00" width="3.50" shape="295.00,248.25 325.00,248.25"/>
    </edge>
    <edge id=":g11_15" function="internal">
        <lane id=":g11_15_0" index="0" disallow="pedestrian" speed="10.88" length="6.07" width="3.50" shape="295.00,248.25 301.01,249.11"/>
    </edge>
    <edge id=":g11_22" function="internal">
        <lane id=":g11_22_0" index="0" disallow="pedestrian" speed="8.42" length="4.04" width="3.50" shape="304.18,239.00 304.75,235.00"/>
    </edge>
    <edge id=":g11_23" function="internal">
        <lane id=":g11_23_0" index="0" disallow="pedestrian" speed="10.88" length="20.94" width="3.50" shape="301.01,249.11 302.33,249.30 307.56,252.44 310.70,257.67 311.75,265.00"/>
    </edge>
    <edge id=":g11_c0" function="crossing" crossingEdges="g11_g12 g12_g11">
        <lane id=":g11_c0_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="317.00,263.00 303.00,263.00" outlineShape="317.00,265.00 303.00,265.00 302.78,262.56 302.26,261.00 317.74,261.00 317.22,262.56"/>
    </edge>
    <edge id=":g11_c1" function="crossing" crossingEdges="g11_g21 g21_g11">
        <lane id=":g11_c1_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="323.00,243.00 323.00,257.00" outlineShape="325.00,242.90 325.00,257.00 322.56,257.22 321.00,257.74 321.00,242.26 322.56,242.78"/>
    </edge>
    <edge id=":g11_c2" function="crossing" crossingEdges="g11_m2a m2a_g11">
        <lane id=":g11_c2_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="303.00,237.00 317.00,237.00" outlineShape="303.00,235.00 317.00,235.00 317.22,237.44 317.74,239.00 302.26,239.00 302.78,237.44"/>
    </edge>
    <edge id=":g11_c3" function="crossing" crossingEdges="g11_m1a m1a_g11">
        <lane id=":g11_c3_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="297.00,257.00 297.00,243.00" outlineShape="295.00,257.00 295.00,242.90 297.44,242.78 299.00,242.26 299.00,257.74 297.44,257.22"/>
    </edge>
    <edge id=":g11_w0" function="walkingarea">
        <lane id=":g11_w0_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="295.00,257.00 295.00,259.00 301.00,265.00 303.00,265.00 302.78,262.56 302.11,260.56 301.00,259.00 299.44,257.89 297.44,257.22"/>
    </edge>
    <edge id=":g11_w1" function="walkingarea">
        <lane id=":g11_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="317.00,265.00 319.00,265.00 325.00,259.00 325.00,257.00 322.56,257.22 320.56,257.89 319.00,259.00 317.89,260.56 317.22,262.56"/>
    </edge>
    <edge id=":g11_w2" function="walkingarea">
        <lane id=":g11_w2_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="325.00,243.00 325.00,241.00 319.00,235.00 317.00,235.00 317.22,237.44 317.89,239.44 319.00,241.00 320.56,242.11 322.56,242.78"/>
    </edge>
    <edge id=":g11_w3" function="walkingarea">
        <lane id=":g11_w3_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="303.00,235.00 301.00,235.00 295.00,241.00 295.00,243.00 297.44,242.78 299.44,242.11 301.00,241.00 302.11,239.44 302.78,237.44"/>
    </edge>
    <edge id=":g12_0" function="internal">
        <lane id=":g12_0_0" index="0" disallow="pedestrian" speed="8.42" length="11.68" width="3.50" shape="304.75,390.00 304.14,385.73 302.31,382.69 299.27,380.86 299.00,380.82"/>
    </edge>
    <edge id=":g12_1" function="internal">
        <lane id=":g12_1_0" index="0" disallow="pedestrian" speed="13.89" length="30.00" width="3.50" shape="304.75,390.00 304.75,360.00"/>
        <lane id=":g12_1_1" index="1" disallow="pedestrian" speed="13.89" length="30.00" width="3.50" shape="308.25,390.00 308.25,360.00"/>
    </edge>
    <edge id=":g12_3" function="internal">
        <lane id=":g12_3_0" index="0" disallow="pedestrian" speed="10.88" length="6.07" width="3.50" shape="308.25,390.00 309.11,383.99"/>
    </edge>
    <edge id=":g12_16" function="internal">
        <lane id=":g12_16_0" index="0" disallow="pedestrian" speed="8.42" length="4.04" width="3.50" shape="299.00,380.82 295.00,380.25"/>
    </edge>
    <edge id=":g12_17" function="internal">
        <lane id=":g12_17_0" index="0" disallow="pedestrian" speed="10.88" length="20.94" width="3.50" shape="309.11,383.99 309.30,382.67 312.44,377.44 317.67,374.30 325.00,373.25"/>
    </edge>
    <edge id=":g12_4" function="internal">
        <lane id=":g12_4_0" index="0" disallow="pedestrian" speed="8.42" length="11.68" width="3.50" shape="325.00,380.25 320.73,380.86 317.69,382.69 315.86,385.73 315.82,386.00"/>
    </edge>
    <edge id=":g12_5" function="internal">
        <lane id=":g12_5_0" index="0" disallow="pedestrian" speed="13.89" length="30.00" width="3.50" shape="325.00,380.25 295.00,380.25"/>
        <lane id=":g12_5_1" index="1" disallow="pedestrian" speed="13.89" length="30.00" width="3.50" shape="325.00,376.75 295.00,376.75"/>
    </edge>
    <edge id=":g12_7" function="internal">
        <lane id=":g12_7_0" index="0" disallow="pedestrian" speed="10.88" length="6.07" width="3.50" shape="325.00,376.75 318.99,375.89"/>
    </edge>
    <edge id=":g12_18" function="internal">
        <lane id=":g12_18_0" index="0" disallow="pedestrian" speed="8.42" length="4.04" width="3.50" shape="315.82,386.00 315.25,390.00"/>
    </edge>
    <edge id=":g12_19" function="internal">
        <lane id=":g12_19_0" index="0" disallow="pedestrian" speed="10.88" length="20.94" width="3.50" shape="318.99,375.89 317.67,375.70 312.44,372.56 309.30,367.33 308.25,360.00"/>
    </edge>
    <edge id=":g12_8" function="internal">
        <lane id=":g12_8_0" index="0" disallow="pedestrian" speed="8.42" length="11.68" width="3.50" shape="315.25,360.00 315.86,364.27 317.69,367.31 320.73,369.14 321.00,369.18"/>
    </edge>
    <edge id=":g12_9" function="internal">
        <lane id=":g12_9_0" index="0" disallow="pedestrian" speed="13.89" length="30.00" width="3.50" shape="315.25,360.00 315.25,390.00"/>
        <lane id=":g12_9_1" index="1" disallow="pedestrian" speed="13.89" length="30.00" width="3.50" shape="311.75,360.00 311.75,390.00"/>
    </edge>
    <edge id=":g12_11" function="internal">
        <lane id=":g12_11_0" index="0" disallow="pedestrian" speed="10.88" length="6.07" width="3.50" shape="311.75,360.00 310.89,366.01"/>
    </edge>
    <edge id=":g12_20" function="internal">
        <lane id=":g12_20_0" index="0" disallow="pedestrian" speed="8.42" length="4.04" width="3.50" shape="321.00,369.18 325.00,369.75"/>
    </edge>
    <edge id=":g12_21" function="internal">
        <lane id=":g12_21_0" index="0" disallow="pedestrian" speed="10.88" length="20.94" width="3.50" shape="310.89,366.01 310.70,367.33 307.56,372.56 302.33,375.70 295.00,376.75"/>
    </edge>
    <edge id=":g12_12" function="internal">
        <lane id=":g12_12_0" index="0" disallow="pedestrian" speed="8.42" length="11.68" width="3.50" shape="295.00,369.75 299.27,369.14 302.31,367.31 304.14,364.27 304.18,364.00"/>
    </edge>
    <edge id=":g12_13" function="internal">
        <lane id=":g12_13_0" index="0" disallow="pedestrian" speed="13.89" length="30.00" width="3.50" shape="295.00,369.75 325.00,369.75"/>
        <lane id=":g12_13_1" index="1" disallow="pedestrian" speed="13.89" length="30.00" width="3.50" shape="295.00,373.25 325.00,373.25"/>
    </edge>
    <edge id=":g12_15" function="internal">
        <lane id=":g12_15_0" index="0" disallow="pedestrian" speed="10.88" length="6.07" width="3.50" shape="295.00,373.25 301.01,374.11"/>
    </edge>
    <edge id=":g12_22" function="internal">
        <lane id=":g12_22_0" index="0" disallow="pedestrian" speed="8.42" length="4.04" width="3.50" shape="304.18,364.00 304.75,360.00"/>
    </edge>
    <edge id=":g12_23" function="internal">
        <lane id=":g12_23_0" index="0" disallow="pedestrian" speed="10.88" length="20.94" width="3.50" shape="301.01,374.11 302.33,374.30 307.56,377.44 310.70,382.67 311.75,390.00"/>
    </edge>
    <edge id=":g12_c0" function="crossing" crossingEdges="g12_rt1 rt1_g12">
        <lane id=":g12_c0_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="317.00,388.00 303.00,388.00" outlineShape="317.00,390.00 303.00,390.00 302.78,387.56 302.26,386.00 317.74,386.00 317.22,387.56"/>
    </edge>
    <edge id=":g12_c1" function="crossing" crossingEdges="g12_g22 g22_g12">
        <lane id=":g12_c1_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="323.00,368.00 323.00,382.00" outlineShape="325.00,368.00 325.00,382.00 322.56,382.22 321.00,382.74 321.00,367.26 322.56,367.78"/>
    </edge>
    <edge id=":g12_c2" function="crossing" crossingEdges="g12_g11 g11_g12">
        <lane id=":g12_c2_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="303.00,362.00 317.00,362.00" outlineShape="303.00,360.00 317.00,360.00 317.22,362.44 317.74,364.00 302.26,364.00 302.78,362.44"/>
    </edge>
    <edge id=":g12_c3" function="crossing" crossingEdges="g12_m1b m1b_g12">
        <lane id=":g12_c3_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="297.00,382.00 297.00,368.00" outlineShape="295.00,382.00 295.00,368.00 297.44,367.78 299.00,367.26 299.00,382.74 297.44,382.22"/>
    </edge>
    <edge id=":g12_w0" function="walkingarea">
        <lane id=":g12_w0_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="295.00,382.00 295.00,384.00 301.00,390.00 303.00,390.00 302.78,387.56 302.11,385.56 301.00,384.00 299.44,382.89 297.44,382.22"/>
    </edge>
    <edge id=":g12_w1" function="walkingarea">
        <lane id=":g12_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="317.00,390.00 319.00,390.00 325.00,384.00 325.00,382.00 322.56,382.22 320.56,382.89 319.00,384.00 317.89,385.56 317.22,387.56"/>
    </edge>
    <edge id=":g12_w2" function="walkingarea">
        <lane id=":g12_w2_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="325.00,368.00 325.00,366.00 319.00,360.00 317.00,360.00 317.22,362.44 317.89,364.44 319.00,366.00 320.56,367.11 322.56,367.78"/>
    </edge>
    <edge id=":g12_w3" function="walkingarea">
        <lane id=":g12_w3_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="303.00,360.00 301.00,360.00 295.00,366.00 295.00,368.00 297.44,367.78 299.44,367.11 301.00,366.00 302.11,364.44 302.78,362.44"/>
    </edge>
    <edge id=":g20_0" function="internal">
        <lane id=":g20_0_0" index="0" disallow="pedestrian" speed="8.42" length="11.68" width="3.50" shape="459.75,140.00 459.14,135.73 457.31,132.69 454.27,130.86 454.00,130.82"/>
    </edge>
    <edge id=":g20_1" function="internal">
        <lane id=":g20_1_0" index="0" disallow="pedestrian" speed="13.89" length="30.00" width="3.50" shape="459.75,140.00 459.75,110.00"/>
        <lane id=":g20_1_1" index="1" disallow="pedestrian" speed="13.89" length="30.00" width="3.50" shape="463.25,140.00 463.25,110.00"/>
    </edge>
    <edge id=":g20_3" function="internal">
        <lane id=":g20_3_0" index="0" disallow="pedestrian" speed="10.88" length="6.07" width="3.50" shape="463.25,140.00 464.11,133.99"/>
    </edge>
    <edge id=":g20_16" function="internal">
        <lane id=":g20_16_0" index="0" disallow="pedestrian" speed="8.42" length="4.04" width="3.50" shape="454.00,130.82 450.00,130.25"/>
    </edge>
    <edge id=":g20_17" function="internal">
        <lane id=":g20_17_0" index="0" disallow="pedestrian" speed="10.88" length="20.94" width="3.50" shape="464.11,133.99 464.30,132.67 467.44,127.44 472.67,124.30 480.00,123.25"/>
    </edge>
    <edge id=":g20_4" function="internal">
        <lane id=":g20_4_0" index="0" disallow="pedestrian" speed="8.42" length="11.68" width="3.50" shape="480.00,130.25 475.73,130.86 472.69,132.69 470.86,135.73 470.82,136.00"/>
    </edge>
    <edge id=":g20_5" function="internal">
        <lane id=":g20_5_0" index="0" disallow="pedestrian" speed="13.89" length="30.00" width="3.50" shape="480.00,130.25 450.00,130.25"/>
        <lane id=":g20_5_1" index="1" disallow="pedestrian" speed="13.89" length="30.00" width="3.50" shape="480.00,126.75 450.00,126.75"/>
    </edge>
    <edge id=":g20_7" function="internal">
        <lane id=":g20_7_0" index="0" disallow="pedestrian" speed="10.88" length="6.07" width="3.50" shape="480.00,126.75 473.99,125.89"/>
    </edge>
    <edge id=":g20_18" function="internal">
        <lane id=":g20_18_0" index="0" disallow="pedestrian" speed="8.42" length="4.04" width="3.50" shape="470.82,136.00 470.25,140.00"/>
    </edge>
    <edge id=":g20_19" function="internal">
        <lane id=":g20_19_0" index="0" disallow="pedestrian" speed="10.88" length="20.94" width="3.50" shape="473.99,125.89 472.67,125.70 467.44,122.56 464.30,117.33 463.25,110.00"/>
    </edge>
    <edge id=":g20_8" function="internal">
        <lane id=":g20_8_0" index="0" disallow="pedestrian" speed="8.42" length="11.68" width="3.50" shape="470.25,110.00 470.86,114.27 472.69,117.31 475.73,119.14 476.00,119.18"/>
    </edge>
    <edge id=":g20_9" function="internal">
        <lane id=":g20_9_0" index="0" disallow="pedestrian" speed="13.89" length="30.00" width="3.50" shape="470.25,110.00 470.25,140.00"/>
        <lane id=":g20_9_1" index="1" disallow="pedestrian" speed="13.89" length="30.00" width="3.50" shape="466.75,110.00 466.75,140.00"/>
    </edge>
    <edge id=":g20_11" function="internal">
        <lane id=":g20_11_0" index="0" disallow="pedestrian" speed="10.88" length="6.07" width="3.50" shape="466.75,110.00 465.89,116.01"/>
    </edge>
    <edge id=":g20_20" function="internal">
        <lane id=":g20_20_0" index="0" disallow="pedestrian" speed="8.42" length="4.04" width="3.50" shape="476.00,119.18 480.00,119.75"/>
    </edge>
    <edge id=":g20_21" function="internal">
        <lane id=":g20_21_0" index="0" disallow="pedestrian" speed="10.88" length="20.94" width="3.50" shape="465.89,116.01 465.70,117.33 462.56,122.56 457.33,125.70 450.00,126.75"/>
    </edge>
    <edge id=":g20_12" function="internal">
        <lane id=":g20_12_0" index="0" disallow="pedestrian" speed="8.42" length="11.68" width="3.50" shape="450.00,119.75 454.27,119.14 457.31,117.31 459.14,114.27 459.18,114.00"/>
    </edge>
    <edge id=":g20_13" function="internal">
        <lane id=":g20_13_0" index="0" disallow="pedestrian" speed="13.89" length="30.00" width="3.50" shape="450.00,119.75 480.00,119.75"/>
        <lane id=":g20_13_1" index="1" disallow="pedestrian" speed="13.89" length="30.00" width="3.50" shape="450.00,123.25 480.00,123.25"/>
    </edge>
    <edge id=":g20_15" function="internal">
        <lane id=":g20_15_0" index="0" disallow="pedestrian" speed="10.88" length="6.07" width="3.50" shape="450.00,123.25 456.01,124.11"/>
    </edge>
    <edge id=":g20_22" function="internal">
        <lane id=":g20_22_0" index="0" disallow="pedestrian" speed="8.42" length="4.04" width="3.50" shape="459.18,114.00 459.75,110.00"/>
    </edge>
    <edge id=":g20_23" function="internal">
        <lane id=":g20_23_0" index="0" disallow="pedestrian" speed="10.88" length="20.94" width="3.50" shape="456.01,124.11 457.33,124.30 462.56,127.44 465.70,132.67 466.75,140.00"/>
    </edge>
    <edge id=":g20_c0" function="crossing" crossingEdges="g20_m2b m2b_g20">
        <lane id=":g20_c0_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="472.00,138.00 458.00,138.00" outlineShape="472.00,140.00 458.00,140.00 457.78,137.56 457.26,136.00 472.74,136.00 472.22,137.56"/>
    </edge>
    <edge id=":g20_c1" function="crossing" crossingEdges="g20_rr0 rr0_g20">
        <lane id=":g20_c1_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="478.00,118.00 478.00,132.00" outlineShape="480.00,117.90 480.00,132.10 477.56,132.22 476.00,132.74 476.00,117.26 477.56,117.78"/>
    </edge>
    <edge id=":g20_c2" function="crossing" crossingEdges="g20_rb2 rb2_g20">
        <lane id=":g20_c2_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="458.00,112.00 472.00,112.00" outlineShape="458.00,110.00 472.00,110.00 472.22,112.44 472.74,114.00 457.26,114.00 457.78,112.44"/>
    </edge>
    <edge id=":g20_c3" function="crossing" crossingEdges="g20_m3b m3b_g20">
        <lane id=":g20_c3_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="452.00,132.00 452.00,118.00" outlineShape="450.00,132.10 450.00,117.90 452.44,117.78 454.00,117.26 454.00,132.74 452.44,132.22"/>
    </edge>
    <edge id=":g20_w0" function="walkingarea">
        <lane id=":g20_w0_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="450.00,132.00 450.00,134.00 456.00,140.00 458.00,140.00 457.78,137.56 457.11,135.56 456.00,134.00 454.44,132.89 452.44,132.22"/>
    </edge>
    <edge id=":g20_w1" function="walkingarea">
        <lane id=":g20_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="472.00,140.00 474.00,140.00 480.00,134.00 480.00,132.00 477.56,132.22 475.56,132.89 474.00,134.00 472.89,135.56 472.22,137.56"/>
    </edge>
    <edge id=":g20_w2" function="walkingarea">
        <lane id=":g20_w2_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="480.00,118.00 480.00,116.00 474.00,110.00 472.00,110.00 472.22,112.44 472.89,114.44 474.00,116.00 475.56,117.11 477.56,117.78"/>
    </edge>
    <edge id=":g20_w3" function="walkingarea">
        <lane id=":g20_w3_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="458.00,110.00 456.00,110.00 450.00,116.00 450.00,118.00 452.44,117.78 454.44,117.11 456.00,116.00 457.11,114.44 457.78,112.44"/>
    </edge>
    <edge id=":g21_0" function="internal">
        <lane id=":g21_0_0" index="0" disallow="pedestrian" speed="8.42" length="11.68" width="3.50" shape="459.75,265.00 459.14,260.73 457.31,257.69 454.27,255.86 454.00,255.82"/>
    </edge>
    <edge id=":g21_1" function="internal">
        <lane id=":g21_1_0" index="0" disallow="pedestrian" speed="13.89" length="30.00" width="3.50" shape="459.75,265.00 459.75,235.00"/>
        <lane id=":g21_1_1" index="1" disallow="pedestrian" speed="13.89" length="30.00" width="3.50" shape="463.25,265.00 463.25,235.00"/>
    </edge>
    <edge id=":g21_3" function="internal">
        <lane id=":g21_3_0" index="0" disallow="pedestrian" speed="10.88" length="6.07" width="3.50" shape="463.25,265.00 464.11,258.99"/>
    </edge>
    <edge id=":g21_16" function="internal">
        <lane id=":g21_16_0" index="0" disallow="pedestrian" speed="8.42" length="4.04" width="3.50" shape="454.00,255.82 450.00,255.25"/>
    </edge>
    <edge id=":g21_17" function="internal">
        <lane id=":g21_17_0" index="0" disallow="pedestrian" speed="10.88" length="20.94" width="3.50" shape="464.11,258.99 464.30,257.67 467.44,252.44 472.67,249.30 480.00,248.25"/>
    </edge>
    <edge id=":g21_4" function="internal">
        <lane id=":g21_4_0" index="0" disallow="pedestrian" speed="8.42" length="11.68" width="3.50" shape="480.00,255.25 475.73,255.86 472.69,257.69 470.86,260.73 470.82,261.00"/>
    </edge>
    <edge id=":g21_5" function="internal">
        <lane id=":g21_5_0" index="0" disallow="pedestrian" speed="13.89" length="30.00" width="3.50" shape="480.00,255.25 450.00,255.25"/>
        <lane id=":g21_5_1" index="1" disallow="pedestrian" speed="13.89" length="30.00" width="3.50" shape="480.00,251.75 450.00,251.75"/>
    </edge>
    <edge id=":g21_7" function="internal">
        <lane id=":g21_7_0" index="0" disallow="pedestrian" speed="10.88" length="6.07" width="3.50" shape="480.00,251.75 473.99,250.89"/>
    </edge>
    <edge id=":g21_18" function="internal">
        <lane id=":g21_18_0" index="0" disallow="pedestrian" speed="8.42" length="4.04" width="3.50" shape="470.82,261.00 470.25,265.00"/>
    </edge>
    <edge id=":g21_19" function="internal">
        <lane id=":g21_19_0" index="0" disallow="pedestrian" speed="10.88" length="20.94" width="3.50" shape="473.99,250.89 472.67,250.70 467.44,247.56 464.30,242.33 463.25,235.00"/>
    </edge>
    <edge id=":g21_8" function="internal">
        <lane id=":g21_8_0" index="0" disallow="pedestrian" speed="8.42" length="11.68" width="3.50" shape="470.25,235.00 470.86,239.27 472.69,242.31 475.73,244.14 476.00,244.18"/>
    </edge>
    <edge id=":g21_9" function="internal">
        <lane id=":g21_9_0" index="0" disallow="pedestrian" speed="13.89" length="30.00" width="3.50" shape="470.25,235.00 470.25,265.00"/>
        <lane id=":g21_9_1" index="1" disallow="pedestrian" speed="13.89" length="30.00" width="3.50" shape="466.75,235.00 466.75,265.00"/>
    </edge>
    <edge id=":g21_11" function="internal">
        <lane id=":g21_11_0" index="0" disallow="pedestrian" speed="10.88" length="6.07" width="3.50" shape="466.75,235.00 465.89,241.01"/>
    </edge>
    <edge id=":g21_20" function="internal">
        <lane id=":g21_20_0" index="0" disallow="pedestrian" speed="8.42" length="4.04" width="3.50" shape="476.00,244.18 480.00,244.75"/>
    </edge>
    <edge id=":g21_21" function="internal">
        <lane id=":g21_21_0" index="0" disallow="pedestrian" speed="10.88" length="20.94" width="3.50" shape="465.89,241.01 465.70,242.33 462.56,247.56 457.33,250.70 450.00,251.75"/>
    </edge>
    <edge id=":g21_12" function="internal">
        <lane id=":g21_12_0" index="0" disallow="pedestrian" speed="8.42" length="11.68" width="3.50" shape="450.00,244.75 454.27,244.14 457.31,242.31 459.14,239.27 459.18,239.00"/>
    </edge>
    <edge id=":g21_13" function="internal">
        <lane id=":g21_13_0" index="0" disallow="pedestrian" speed="13.89" length="30.00" width="3.50" shape="450.00,244.75 480.00,244.75"/>
        <lane id=":g21_13_1" index="1" disallow="pedestrian" speed="13.89" length="30.00" width="3.50" shape="450.00,248.25 480.00,248.25"/>
    </edge>
    <edge id=":g21_15" function="internal">
        <lane id=":g21_15_0" index="0" disallow="pedestrian" speed="10.88" length="6.07" width="3.50" shape="450.00,248.25 456.01,249.11"/>
    </edge>
    <edge id=":g21_22" function="internal">
        <lane id=":g21_22_0" index="0" disallow="pedestrian" speed="8.42" length="4.04" width="3.50" shape="459.18,239.00 459.75,235.00"/>
    </edge>
    <edge id=":g21_23" function="internal">
        <lane id=":g21_23_0" index="0" disallow="pedestrian" speed="10.88" length="20.94" width="3.50" shape="456.01,249.11 457.33,249.30 462.56,252.44 465.70,257.67 466.75,265.00"/>
    </edge>
    <edge id=":g21_c0" function="crossing" crossingEdges="g21_g22 g22_g21">
        <lane id=":g21_c0_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="472.00,263.00 458.00,263.00" outlineShape="472.00,265.00 458.00,265.00 457.78,262.56 457.26,261.00 472.74,261.00 472.22,262.56"/>
    </edge>
    <edge id=":g21_c1" function="crossing" crossingEdges="g21_rr1 rr1_g21">
        <lane id=":g21_c1_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="478.00,243.00 478.00,257.00" outlineShape="480.00,242.90 480.00,257.00 477.56,257.22 476.00,257.74 476.00,242.26 477.56,242.78"/>
    </edge>
    <edge id=":g21_c2" function="crossing" crossingEdges="g21_m2b m2b_g21">
        <lane id=":g21_c2_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="458.00,237.00 472.00,237.00" outlineShape="458.00,235.00 472.00,235.00 472.22,237.44 472.74,239.00 457.26,239.00 457.78,237.44"/>
    </edge>
    <edge id=":g21_c3" function="crossing" crossingEdges="g21_g11 g11_g21">
        <lane id=":g21_c3_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="452.00,257.00 452.00,243.00" outlineShape="450.00,257.00 450.00,242.90 452.44,242.78 454.00,242.26 454.00,257.74 452.44,257.22"/>
    </edge>
    <edge id=":g21_w0" function="walkingarea">
        <lane id=":g21_w0_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="450.00,257.00 450.00,259.00 456.00,265.00 458.00,265.00 457.78,262.56 457.11,260.56 456.00,259.00 454.44,257.89 452.44,257.22"/>
    </edge>
    <edge id=":g21_w1" function="walkingarea">
        <lane id=":g21_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="472.00,265.00 474.00,265.00 480.00,259.00 480.00,257.00 477.56,257.22 475.56,257.89 474.00,259.00 472.89,260.56 472.22,262.56"/>
    </edge>
    <edge id=":g21_w2" function="walkingarea">
        <lane id=":g21_w2_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="480.00,243.00 480.00,241.00 474.00,235.00 472.00,235.00 472.22,237.44 472.89,239.44 474.00,241.00 475.56,242.11 477.56,242.78"/>
    </edge>
    <edge id=":g21_w3" function="walkingarea">
        <lane id=":g21_w3_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="458.00,235.00 456.00,235.00 450.00,241.00 450.00,243.00 452.44,242.78 454.44,242.11 456.00,241.00 457.11,239.44 457.78,237.44"/>
    </edge>
    <edge id=":g22_0" function="internal">
        <lane id=":g22_0_0" index="0" disallow="pedestrian" speed="8.42" length="11.68" width="3.50" shape="459.75,390.00 459.14,385.73 457.31,382.69 454.27,380.86 454.00,380.82"/>
    </edge>
    <edge id=":g22_1" function="internal">
        <lane id=":g22_1_0" index="0" disallow="pedestrian" speed="13.89" length="30.00" width="3.50" shape="459.75,390.00 459.75,360.00"/>
        <lane id=":g22_1_1" index="1" disallow="pedestrian" speed="13.89" length="30.00" width="3.50" shape="463.25,390.00 463.25,360.00"/>
    </edge>
    <edge id=":g22_3" function="internal">
        <lane id=":g22_3_0" index="0" disallow="pedestrian" speed="10.88" length="6.07" width="3.50" shape="463.25,390.00 464.11,383.99"/>
    </edge>
    <edge id=":g22_16" function="internal">
        <lane id=":g22_16_0" index="0" disallow="pedestrian" speed="8.42" length="4.04" width="3.50" shape="454.00,380.82 450.00,380.25"/>
    </edge>
    <edge id=":g22_17" function="internal">
        <lane id=":g22_17_0" index="0" disallow="pedestrian" speed="10.88" length="20.94" width="3.50" shape="464.11,383.99 464.30,382.67 467.44,377.44 472.67,374.30 480.00,373.25"/>
    </edge>
    <edge id=":g22_4" function="internal">
        <lane id=":g22_4_0" index="0" disallow="pedestrian" speed="8.42" length="11.68" width="3.50" shape="480.00,380.25 475.73,380.86 472.69,382.69 470.86,385.73 470.82,386.00"/>
    </edge>
    <edge id=":g22_5" function="internal">
        <lane id=":g22_5_0" index="0" disallow="pedestrian" speed="13.89" length="30.00" width="3.50" shape="480.00,380.25 450.00,380.25"/>
        <lane id=":g22_5_1" index="1" disallow="pedestrian" speed="13.89" length="30.00" width="3.50" shape="480.00,376.75 450.00,376.75"/>
    </edge>
    <edge id=":g22_7" function="internal">
        <lane id=":g22_7_0" index="0" disallow="pedestrian" speed="10.88" length="6.07" width="3.50" shape="480.00,376.75 473.99,375.89"/>
    </edge>
    <edge id=":g22_18" function="internal">
        <lane id=":g22_18_0" index="0" disallow="pedestrian" speed="8.42" length="4.04" width="3.50" shape="470.82,386.00 470.25,390.00"/>
    </edge>
    <edge id=":g22_19" function="internal">
        <lane id=":g22_19_0" index="0" disallow="pedestrian" speed="10.88" length="20.94" width="3.50" shape="473.99,375.89 472.67,375.70 467.44,372.56 464.30,367.33 463.25,360.00"/>
    </edge>
    <edge id=":g22_8" function="internal">
        <lane id=":g22_8_0" index="0" disallow="pedestrian" speed="8.42" length="11.68" width="3.50" shape="470.25,360.00 470.86,364.27 472.69,367.31 475.73,369.14 476.00,369.18"/>
    </edge>
    <edge id=":g22_9" function="internal">
        <lane id=":g22_9_0" index="0" disallow="pedestrian" speed="13.89" length="30.00" width="3.50" shape="470.25,360.00 470.25,390.00"/>
        <lane id=":g22_9_1" index="1" disallow="pedestrian" speed="13.89" length="30.00" width="3.50" shape="466.75,360.00 466.75,390.00"/>
    </edge>
    <edge id=":g22_11" function="internal">
        <lane id=":g22_11_0" index="0" disallow="pedestrian" speed="10.88" length="6.07" width="3.50" shape="466.75,360.00 465.89,366.01"/>
    </edge>
    <edge id=":g22_20" function="internal">
        <lane id=":g22_20_0" index="0" disallow="pedestrian" speed="8.42" length="4.04" width="3.50" shape="476.00,369.18 480.00,369.75"/>
    </edge>
    <edge id=":g22_21" function="internal">
        <lane id=":g22_21_0" index="0" disallow="pedestrian" speed="10.88" length="20.94" width="3.50" shape="465.89,366.01 465.70,367.33 462.56,372.56 457.33,375.70 450.00,376.75"/>
    </edge>
    <edge id=":g22_12" function="internal">
        <lane id=":g22_12_0" index="0" disallow="pedestrian" speed="8.42" length="11.68" width="3.50" shape="450.00,369.75 454.27,369.14 457.31,367.31 459.14,364.27 459.18,364.00"/>
    </edge>
    <edge id=":g22_13" function="internal">
        <lane id=":g22_13_0" index="0" disallow="pedestrian" speed="13.89" length="30.00" width="3.50" shape="450.00,369.75 480.00,369.75"/>
        <lane id=":g22_13_1" index="1" disallow="pedestrian" speed="13.89" length="30.00" width="3.50" shape="450.00,373.25 480.00,373.25"/>
    </edge>
    <edge id=":g22_15" function="internal">
        <lane id=":g22_15_0" index="0" disallow="pedestrian" speed="10.88" length="6.07" width="3.50" shape="450.00,373.25 456.01,374.11"/>
    </edge>
    <edge id=":g22_22" function="internal">
        <lane id=":g22_22_0" index="0" disallow="pedestrian" speed="8.42" length="4.04" width="3.50" shape="459.18,364.00 459.75,360.00"/>
    </edge>
    <edge id=":g22_23" function="internal">
        <lane id=":g22_23_0" index="0" disallow="pedestrian" speed="10.88" length="20.94" width="3.50" shape="456.01,374.11 457.33,374.30 462.56,377.44 465.70,382.67 466.75,390.00"/>
    </edge>
    <edge id=":g22_c0" function="crossing" crossingEdges="g22_rt2 rt2_g22">
        <lane id=":g22_c0_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="472.00,388.00 458.00,388.00" outlineShape="472.00,390.00 458.00,390.00 457.78,387.56 457.26,386.00 472.74,386.00 472.22,387.56"/>
    </edge>
    <edge id=":g22_c1" function="crossing" crossingEdges="g22_rr2 rr2_g22">
        <lane id=":g22_c1_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="478.00,368.00 478.00,382.00" outlineShape="480.00,368.00 480.00,382.00 477.56,382.22 476.00,382.74 476.00,367.26 477.56,367.78"/>
    </edge>
    <edge id=":g22_c2" function="crossing" crossingEdges="g22_g21 g21_g22">
        <lane id=":g22_c2_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="458.00,362.00 472.00,362.00" outlineShape="458.00,360.00 472.00,360.00 472.22,362.44 472.74,364.00 457.26,364.00 457.78,362.44"/>
    </edge>
    <edge id=":g22_c3" function="crossing" crossingEdges="g22_g12 g12_g22">
        <lane id=":g22_c3_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="452.00,382.00 452.00,368.00" outlineShape="450.00,382.00 450.00,368.00 452.44,367.78 454.00,367.26 454.00,382.74 452.44,382.22"/>
    </edge>
    <edge id=":g22_w0" function="walkingarea">
        <lane id=":g22_w0_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="450.00,382.00 450.00,384.00 456.00,390.00 458.00,390.00 457.78,387.56 457.11,385.56 456.00,384.00 454.44,382.89 452.44,382.22"/>
    </edge>
    <edge id=":g22_w1" function="walkingarea">
        <lane id=":g22_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="472.00,390.00 474.00,390.00 480.00,384.00 480.00,382.00 477.56,382.22 475.56,382.89 474.00,384.00 472.89,385.56 472.22,387.56"/>
    </edge>
    <edge id=":g22_w2" function="walkingarea">
        <lane id=":g22_w2_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="480.00,368.00 480.00,366.00 474.00,360.00 472.00,360.00 472.22,362.44 472.89,364.44 474.00,366.00 475.56,367.11 477.56,367.78"/>
    </edge>
    <edge id=":g22_w3" function="walkingarea">
        <lane id=":g22_w3_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="458.00,360.00 456.00,360.00 450.00,366.00 450.00,368.00 452.44,367.78 454.44,367.11 456.00,366.00 457.11,364.44 457.78,362.44"/>
    </edge>
    <edge id=":m1a_0" function="internal">
        <lane id=":m1a_0_0" index="0" disallow="pedestrian" speed="8.42" length="15.72" width="3.50" shape="230.75,265.00 230.14,260.73 228.31,257.69 225.27,255.86 221.00,255.25"/>
    </edge>
    <edge id=":m1a_1" function="internal">
        <lane id=":m1a_1_0" index="0" disallow="pedestrian" speed="10.33" length="24.26" width="3.50" shape="230.75,265.00 231.58,257.67 234.06,252.44 238.20,249.30 244.00,248.25"/>
    </edge>
    <edge id=":m1a_2" function="internal">
        <lane id=":m1a_2_0" index="0" disallow="pedestrian" speed="8.42" length="11.68" width="3.50" shape="244.00,255.25 239.73,255.86 236.69,257.69 234.86,260.73 234.82,261.00"/>
    </edge>
    <edge id=":m1a_3" function="internal">
        <lane id=":m1a_3_0" index="0" disallow="pedestrian" speed="13.89" length="23.00" width="3.50" shape="244.00,255.25 221.00,255.25"/>
        <lane id=":m1a_3_1" index="1" disallow="pedestrian" speed="13.89" length="23.00" width="3.50" shape="244.00,251.75 221.00,251.75"/>
    </edge>
    <edge id=":m1a_8" function="internal">
        <lane id=":m1a_8_0" index="0" disallow="pedestrian" speed="8.42" length="4.04" width="3.50" shape="234.82,261.00 234.25,265.00"/>
    </edge>
    <edge id=":m1a_5" function="internal">
        <lane id=":m1a_5_0" index="0" disallow="pedestrian" speed="13.89" length="23.00" width="3.50" shape="221.00,244.75 244.00,244.75"/>
        <lane id=":m1a_5_1" index="1" disallow="pedestrian" speed="13.89" length="23.00" width="3.50" shape="221.00,248.25 244.00,248.25"/>
    </edge>
    <edge id=":m1a_7" function="internal">
        <lane id=":m1a_7_0" index="0" disallow="pedestrian" speed="10.33" length="4.86" width="3.50" shape="221.00,248.25 225.79,249.11"/>
    </edge>
    <edge id=":m1a_9" function="internal">
        <lane id=":m1a_9_0" index="0" disallow="pedestrian" speed="10.33" length="19.39" width="3.50" shape="225.79,249.11 226.80,249.30 230.94,252.44 233.42,257.67 234.25,265.00"/>
    </edge>
    <edge id=":m1a_c0" function="crossing" crossingEdges="m1a_m1b m1b_m1a">
        <lane id=":m1a_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="236.00,263.00 229.00,263.00" outlineShape="236.10,265.00 228.90,265.00 228.78,262.56 228.26,261.00 236.74,261.00 236.22,262.56"/>
    </edge>
    <edge id=":m1a_c1" function="crossing" crossingEdges="m1a_g11 g11_m1a">
        <lane id=":m1a_c1_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="242.00,243.00 242.00,257.00" outlineShape="244.00,242.90 244.00,257.00 241.56,257.22 240.00,257.74 240.00,243.00"/>
    </edge>
    <edge id=":m1a_c2" function="crossing" crossingEdges="m1a_g01 g01_m1a">
        <lane id=":m1a_c2_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="223.00,257.00 223.00,243.00" outlineShape="221.00,257.00 221.00,242.90 225.00,243.00 225.00,257.74 223.44,257.22"/>
    </edge>
    <edge id=":m1a_w0" function="walkingarea">
        <lane id=":m1a_w0_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="221.00,257.00 221.00,259.00 227.00,265.00 229.00,265.00 228.78,262.56 228.11,260.56 227.00,259.00 225.44,257.89 223.44,257.22"/>
    </edge>
    <edge id=":m1a_w1" function="walkingarea">
        <lane id=":m1a_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="236.00,265.00 238.00,265.00 244.00,259.00 244.00,257.00 241.56,257.22 239.56,257.89 238.00,259.00 236.89,260.56 236.22,262.56"/>
    </edge>
    <edge id=":m1a_w2" function="walkingarea">
        <lane id=":m1a_w2_0" index="0" allow="pedestrian" speed="2.78" length="14.75" width="4.00" shape="240.00,243.00 244.00,243.00 244.00,241.00 221.00,241.00 221.00,243.00 225.00,243.00"/>
    </edge>
    <edge id=":m1b_0" function="internal">
        <lane id=":m1b_0_0" index="0" disallow="pedestrian" speed="13.89" length="23.00" width="3.50" shape="244.00,380.25 221.00,380.25"/>
        <lane id=":m1b_0_1" index="1" disallow="pedestrian" speed="13.89" length="23.00" width="3.50" shape="244.00,376.75 221.00,376.75"/>
    </edge>
    <edge id=":m1b_2" function="internal">
        <lane id=":m1b_2_0" index="0" disallow="pedestrian" speed="10.33" length="4.86" width="3.50" shape="244.00,376.75 239.21,375.89"/>
    </edge>
    <edge id=":m1b_8" function="internal">
        <lane id=":m1b_8_0" index="0" disallow="pedestrian" speed="10.33" length="19.39" width="3.50" shape="239.21,375.89 238.20,375.70 234.06,372.56 231.58,367.33 230.75,360.00"/>
    </edge>
    <edge id=":m1b_3" function="internal">
        <lane id=":m1b_3_0" index="0" disallow="pedestrian" speed="8.42" length="15.72" width="3.50" shape="234.25,360.00 234.86,364.27 236.69,367.31 239.73,369.14 244.00,369.75"/>
    </edge>
    <edge id=":m1b_4" function="internal">
        <lane id=":m1b_4_0" index="0" disallow="pedestrian" speed="10.33" length="24.26" width="3.50" shape="234.25,360.00 233.42,367.33 230.94,372.56 226.80,375.70 221.00,376.75"/>
    </edge>
    <edge id=":m1b_5" function="internal">
        <lane id=":m1b_5_0" index="0" disallow="pedestrian" speed="8.42" length="11.68" width="3.50" shape="221.00,369.75 225.27,369.14 228.31,367.31 230.14,364.27 230.18,364.00"/>
    </edge>
    <edge id=":m1b_6" function="internal">
        <lane id=":m1b_6_0" index="0" disallow="pedestrian" speed="13.89" length="23.00" width="3.50" shape="221.00,369.75 244.00,369.75"/>
        <lane id=":m1b_6_1" index="1" disallow="pedestrian" speed="13.89" length="23.00" width="3.50" shape="221.00,373.25 244.00,373.25"/>
    </edge>
    <edge id=":m1b_9" function="internal">
        <lane id=":m1b_9_0" index="0" disallow="pedestrian" speed="8.42" length="4.04" width="3.50" shape="230.18,364.00 230.75,360.00"/>
    </edge>
    <edge id=":m1b_c0" function="crossing" crossingEdges="m1b_g12 g12_m1b">
        <lane id=":m1b_c0_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="242.00,368.00 242.00,382.00" outlineShape="244.00,368.00 244.00,382.00 240.00,382.00 240.00,367.26 241.56,367.78"/>
    </edge>
    <edge id=":m1b_c1" function="crossing" crossingEdges="m1b_m1a m1a_m1b">
        <lane id=":m1b_c1_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="229.00,362.00 236.00,362.00" outlineShape="228.90,360.00 236.10,360.00 236.22,362.44 236.74,364.00 228.26,364.00 228.78,362.44"/>
    </edge>
    <edge id=":m1b_c2" function="crossing" crossingEdges="m1b_g02 g02_m1b">
        <lane id=":m1b_c2_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="223.00,382.00 223.00,368.00" outlineShape="221.00,382.00 221.00,368.00 223.44,367.78 225.00,367.26 225.00,382.00"/>
    </edge>
    <edge id=":m1b_w0" function="walkingarea">
        <lane id=":m1b_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.75" width="4.00" shape="225.00,382.00 221.00,382.00 221.00,384.00 244.00,384.00 244.00,382.00 240.00,382.00"/>
    </edge>
    <edge id=":m1b_w1" function="walkingarea">
        <lane id=":m1b_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="244.00,368.00 244.00,366.00 238.00,360.00 236.00,360.00 236.22,362.44 236.89,364.44 238.00,366.00 239.56,367.11 241.56,367.78"/>
    </edge>
    <edge id=":m1b_w2" function="walkingarea">
        <lane id=":m1b_w2_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="229.00,360.00 227.00,360.00 221.00,366.00 221.00,368.00 223.44,367.78 225.44,367.11 227.00,366.00 228.11,364.44 228.78,362.44"/>
    </edge>
    <edge id=":m2a_0" function="internal">
        <lane id=":m2a_0_0" index="0" disallow="pedestrian" speed="13.89" length="23.00" width="3.50" shape="304.75,199.00 304.75,176.00"/>
        <lane id=":m2a_0_1" index="1" disallow="pedestrian" speed="13.89" length="23.00" width="3.50" shape="308.25,199.00 308.25,176.00"/>
    </edge>
    <edge id=":m2a_2" function="internal">
        <lane id=":m2a_2_0" index="0" disallow="pedestrian" speed="10.33" length="4.86" width="3.50" shape="308.25,199.00 309.11,194.21"/>
    </edge>
    <edge id=":m2a_8" function="internal">
        <lane id=":m2a_8_0" index="0" disallow="pedestrian" speed="10.33" length="19.39" width="3.50" shape="309.11,194.21 309.30,193.20 312.44,189.06 317.67,186.58 325.00,185.75"/>
    </edge>
    <edge id=":m2a_3" function="internal">
        <lane id=":m2a_3_0" index="0" disallow="pedestrian" speed="8.42" length="15.72" width="3.50" shape="325.00,189.25 320.73,189.86 317.69,191.69 315.86,194.73 315.25,199.00"/>
    </edge>
    <edge id=":m2a_4" function="internal">
        <lane id=":m2a_4_0" index="0" disallow="pedestrian" speed="10.33" length="24.26" width="3.50" shape="325.00,189.25 317.67,188.42 312.44,185.94 309.30,181.80 308.25,176.00"/>
    </edge>
    <edge id=":m2a_5" function="internal">
        <lane id=":m2a_5_0" index="0" disallow="pedestrian" speed="8.42" length="11.68" width="3.50" shape="315.25,176.00 315.86,180.27 317.69,183.31 320.73,185.14 321.00,185.18"/>
    </edge>
    <edge id=":m2a_6" function="internal">
        <lane id=":m2a_6_0" index="0" disallow="pedestrian" speed="13.89" length="23.00" width="3.50" shape="315.25,176.00 315.25,199.00"/>
        <lane id=":m2a_6_1" index="1" disallow="pedestrian" speed="13.89" length="23.00" width="3.50" shape="311.75,176.00 311.75,199.00"/>
    </edge>
    <edge id=":m2a_9" function="internal">
        <lane id=":m2a_9_0" index="0" disallow="pedestrian" speed="8.42" length="4.04" width="3.50" shape="321.00,185.18 325.00,185.75"/>
    </edge>
    <edge id=":m2a_c0" function="crossing" crossingEdges="m2a_g11 g11_m2a">
        <lane id=":m2a_c0_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="317.00,197.00 303.00,197.00" outlineShape="317.00,199.00 303.00,199.00 303.00,195.00 317.74,195.00 317.22,196.56"/>
    </edge>
    <edge id=":m2a_c1" function="crossing" crossingEdges="m2a_m2b m2b_m2a">
        <lane id=":m2a_c1_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="323.00,184.00 323.00,191.00" outlineShape="325.00,183.90 325.00,191.10 322.56,191.22 321.00,191.74 321.00,183.26 322.56,183.78"/>
    </edge>
    <edge id=":m2a_c2" function="crossing" crossingEdges="m2a_g10 g10_m2a">
        <lane id=":m2a_c2_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="303.00,178.00 317.00,178.00" outlineShape="303.00,176.00 317.00,176.00 317.22,178.44 317.74,180.00 303.00,180.00"/>
    </edge>
    <edge id=":m2a_w0" function="walkingarea">
        <lane id=":m2a_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.75" width="4.00" shape="303.00,180.00 303.00,176.00 301.00,176.00 301.00,199.00 303.00,199.00 303.00,195.00"/>
    </edge>
    <edge id=":m2a_w1" function="walkingarea">
        <lane id=":m2a_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="317.00,199.00 319.00,199.00 325.00,193.00 325.00,191.00 322.56,191.22 320.56,191.89 319.00,193.00 317.89,194.56 317.22,196.56"/>
    </edge>
    <edge id=":m2a_w2" function="walkingarea">
        <lane id=":m2a_w2_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="325.00,184.00 325.00,182.00 319.00,176.00 317.00,176.00 317.22,178.44 317.89,180.44 319.00,182.00 320.56,183.11 322.56,183.78"/>
    </edge>
    <edge id=":m2b_0" function="internal">
        <lane id=":m2b_0_0" index="0" disallow="pedestrian" speed="8.42" length="11.68" width="3.50" shape="459.75,199.00 459.14,194.73 457.31,191.69 454.27,189.86 454.00,189.82"/>
    </edge>
    <edge id=":m2b_1" function="internal">
        <lane id=":m2b_1_0" index="0" disallow="pedestrian" speed="13.89" length="23.00" width="3.50" shape="459.75,199.00 459.75,176.00"/>
        <lane id=":m2b_1_1" index="1" disallow="pedestrian" speed="13.89" length="23.00" width="3.50" shape="463.25,199.00 463.25,176.00"/>
    </edge>
    <edge id=":m2b_8" function="internal">
        <lane id=":m2b_8_0" index="0" disallow="pedestrian" speed="8.42" length="4.04" width="3.50" shape="454.00,189.82 450.00,189.25"/>
    </edge>
    <edge id=":m2b_3" function="internal">
        <lane id=":m2b_3_0" index="0" disallow="pedestrian" speed="13.89" length="23.00" width="3.50" shape="470.25,176.00 470.25,199.00"/>
        <lane id=":m2b_3_1" index="1" disallow="pedestrian" speed="13.89" length="23.00" width="3.50" shape="466.75,176.00 466.75,199.00"/>
    </edge>
    <edge id=":m2b_5" function="internal">
        <lane id=":m2b_5_0" index="0" disallow="pedestrian" speed="10.33" length="4.86" width="3.50" shape="466.75,176.00 465.89,180.79"/>
    </edge>
    <edge id=":m2b_9" function="internal">
        <lane id=":m2b_9_0" index="0" disallow="pedestrian" speed="10.33" length="19.39" width="3.50" shape="465.89,180.79 465.70,181.80 462.56,185.94 457.33,188.42 450.00,189.25"/>
    </edge>
    <edge id=":m2b_6" function="internal">
        <lane id=":m2b_6_0" index="0" disallow="pedestrian" speed="8.42" length="15.72" width="3.50" shape="450.00,185.75 454.27,185.14 457.31,183.31 459.14,180.27 459.75,176.00"/>
    </edge>
    <edge id=":m2b_7" function="internal">
        <lane id=":m2b_7_0" index="0" disallow="pedestrian" speed="10.33" length="24.26" width="3.50" shape="450.00,185.75 457.33,186.58 462.56,189.06 465.70,193.20 466.75,199.00"/>
    </edge>
    <edge id=":m2b_c0" function="crossing" crossingEdges="m2b_g21 g21_m2b">
        <lane id=":m2b_c0_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="472.00,197.00 458.00,197.00" outlineShape="472.00,199.00 458.00,199.00 457.78,196.56 457.26,195.00 472.00,195.00"/>
    </edge>
    <edge id=":m2b_c1" function="crossing" crossingEdges="m2b_g20 g20_m2b">
        <lane id=":m2b_c1_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="458.00,178.00 472.00,178.00" outlineShape="458.00,176.00 472.00,176.00 472.00,180.00 457.26,180.00 457.78,178.44"/>
    </edge>
    <edge id=":m2b_c2" function="crossing" crossingEdges="m2b_m2a m2a_m2b">
        <lane id=":m2b_c2_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="452.00,191.00 452.00,184.00" outlineShape="450.00,191.10 450.00,183.90 452.44,183.78 454.00,183.26 454.00,191.74 452.44,191.22"/>
    </edge>
    <edge id=":m2b_w0" function="walkingarea">
        <lane id=":m2b_w0_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="450.00,191.00 450.00,193.00 456.00,199.00 458.00,199.00 457.78,196.56 457.11,194.56 456.00,193.00 454.44,191.89 452.44,191.22"/>
    </edge>
    <edge id=":m2b_w1" function="walkingarea">
        <lane id=":m2b_w1_0" index="0" allow="pedestrian" speed="2.78" length="14.75" width="4.00" shape="472.00,195.00 472.00,199.00 474.00,199.00 474.00,176.00 472.00,176.00 472.00,180.00"/>
    </edge>
    <edge id=":m2b_w2" function="walkingarea">
        <lane id=":m2b_w2_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="458.00,176.00 456.00,176.00 450.00,182.00 450.00,184.00 452.44,183.78 454.44,183.11 456.00,182.00 457.11,180.44 457.78,178.44"/>
    </edge>
    <edge id=":m3a_0" function="internal">
        <lane id=":m3a_0_0" index="0" disallow="pedestrian" speed="8.02" length="14.15" width="3.50" shape="385.75,13.00 385.14,9.61 383.31,7.19 380.27,5.73 376.00,5.25"/>
    </edge>
    <edge id=":m3a_1" function="internal">
        <lane id=":m3a_1_0" index="0" disallow="pedestrian" speed="9.99" length="22.59" width="3.50" shape="385.75,13.00 386.58,6.55 389.06,1.94 393.20,-0.83 399.00,-1.75"/>
    </edge>
    <edge id=":m3a_2" function="internal">
        <lane id=":m3a_2_0" index="0" disallow="pedestrian" speed="8.02" length="9.94" width="3.50" shape="399.00,5.25 394.73,5.73 391.69,7.19 390.32,9.00"/>
    </edge>
    <edge id=":m3a_3" function="internal">
        <lane id=":m3a_3_0" index="0" disallow="pedestrian" speed="22.22" length="23.00" width="3.50" shape="399.00,5.25 376.00,5.25"/>
        <lane id=":m3a_3_1" index="1" disallow="pedestrian" speed="22.22" length="23.00" width="3.50" shape="399.00,1.75 376.00,1.75"/>
    </edge>
    <edge id=":m3a_8" function="internal">
        <lane id=":m3a_8_0" index="0" disallow="pedestrian" speed="8.02" length="4.21" width="3.50" shape="390.32,9.00 389.86,9.61 389.25,13.00"/>
    </edge>
    <edge id=":m3a_5" function="internal">
        <lane id=":m3a_5_0" index="0" disallow="pedestrian" speed="22.22" length="23.00" width="3.50" shape="376.00,-5.25 399.00,-5.25"/>
        <lane id=":m3a_5_1" index="1" disallow="pedestrian" speed="22.22" length="23.00" width="3.50" shape="376.00,-1.75 399.00,-1.75"/>
    </edge>
    <edge id=":m3a_7" function="internal">
        <lane id=":m3a_7_0" index="0" disallow="pedestrian" speed="9.99" length="5.48" width="3.50" shape="376.00,-1.75 381.42,-0.89"/>
    </edge>
    <edge id=":m3a_9" function="internal">
        <lane id=":m3a_9_0" index="0" disallow="pedestrian" speed="9.99" length="17.11" width="3.50" shape="381.42,-0.89 381.80,-0.83 385.94,1.94 388.42,6.55 389.25,13.00"/>
    </edge>
    <edge id=":m3a_c0" function="crossing" crossingEdges="m3a_m3b m3b_m3a">
        <lane id=":m3a_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="391.00,11.00 384.00,11.00" outlineShape="391.00,13.00 384.00,13.00 383.78,11.17 383.11,9.67 382.48,9.00 392.52,9.00 391.89,9.67 391.22,11.17"/>
    </edge>
    <edge id=":m3a_w0" function="walkingarea">
        <lane id=":m3a_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.24" width="4.00" shape="382.00,13.00 384.00,13.00 383.78,11.17 383.11,9.67 382.00,8.50 380.44,7.67 378.44,7.17"/>
    </edge>
    <edge id=":m3a_w1" function="walkingarea">
        <lane id=":m3a_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.24" width="4.00" shape="391.00,13.00 393.00,13.00 396.56,7.17 394.56,7.67 393.00,8.50 391.89,9.67 391.22,11.17"/>
    </edge>
    <edge id=":m3b_0" function="internal">
        <lane id=":m3b_0_0" index="0" disallow="pedestrian" speed="13.89" length="23.00" width="3.50" shape="399.00,130.25 376.00,130.25"/>
        <lane id=":m3b_0_1" index="1" disallow="pedestrian" speed="13.89" length="23.00" width="3.50" shape="399.00,126.75 376.00,126.75"/>
    </edge>
    <edge id=":m3b_2" function="internal">
        <lane id=":m3b_2_0" index="0" disallow="pedestrian" speed="10.33" length="4.86" width="3.50" shape="399.00,126.75 394.21,125.89"/>
    </edge>
    <edge id=":m3b_8" function="internal">
        <lane id=":m3b_8_0" index="0" disallow="pedestrian" speed="10.33" length="19.39" width="3.50" shape="394.21,125.89 393.20,125.70 389.06,122.56 386.58,117.33 385.75,110.00"/>
    </edge>
    <edge id=":m3b_3" function="internal">
        <lane id=":m3b_3_0" index="0" disallow="pedestrian" speed="8.42" length="15.72" width="3.50" shape="389.25,110.00 389.86,114.27 391.69,117.31 394.73,119.14 399.00,119.75"/>
    </edge>
    <edge id=":m3b_4" function="internal">
        <lane id=":m3b_4_0" index="0" disallow="pedestrian" speed="10.33" length="24.26" width="3.50" shape="389.25,110.00 388.42,117.33 385.94,122.56 381.80,125.70 376.00,126.75"/>
    </edge>
    <edge id=":m3b_5" function="internal">
        <lane id=":m3b_5_0" index="0" disallow="pedestrian" speed="8.42" length="11.68" width="3.50" shape="376.00,119.75 380.27,119.14 383.31,117.31 385.14,114.27 385.18,114.00"/>
    </edge>
    <edge id=":m3b_6" function="internal">
        <lane id=":m3b_6_0" index="0" disallow="pedestrian" speed="13.89" length="23.00" width="3.50" shape="376.00,119.75 399.00,119.75"/>
        <lane id=":m3b_6_1" index="1" disallow="pedestrian" speed="13.89" length="23.00" width="3.50" shape="376.00,123.25 399.00,123.25"/>
    </edge>
    <edge id=":m3b_9" function="internal">
        <lane id=":m3b_9_0" index="0" disallow="pedestrian" speed="8.42" length="4.04" width="3.50" shape="385.18,114.00 385.75,110.00"/>
    </edge>
    <edge id=":m3b_c0" function="crossing" crossingEdges="m3b_g20 g20_m3b">
        <lane id=":m3b_c0_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="397.00,118.00 397.00,132.00" outlineShape="399.00,117.90 399.00,132.10 395.00,132.00 395.00,117.26 396.56,117.78"/>
    </edge>
    <edge id=":m3b_c1" function="crossing" crossingEdges="m3b_m3a m3a_m3b">
        <lane id=":m3b_c1_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="384.00,112.00 391.00,112.00" outlineShape="384.00,110.00 391.00,110.00 391.22,112.44 391.74,114.00 383.26,114.00 383.78,112.44"/>
    </edge>
    <edge id=":m3b_c2" function="crossing" crossingEdges="m3b_g10 g10_m3b">
        <lane id=":m3b_c2_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="378.00,132.00 378.00,118.00" outlineShape="376.00,132.10 376.00,117.90 378.44,117.78 380.00,117.26 380.00,132.00"/>
    </edge>
    <edge id=":m3b_w0" function="walkingarea">
        <lane id=":m3b_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.75" width="4.00" shape="380.00,132.00 376.00,132.00 376.00,134.00 399.00,134.00 399.00,132.00 395.00,132.00"/>
    </edge>
    <edge id=":m3b_w1" function="walkingarea">
        <lane id=":m3b_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="399.00,118.00 399.00,116.00 393.00,110.00 391.00,110.00 391.22,112.44 391.89,114.44 393.00,116.00 394.56,117.11 396.56,117.78"/>
    </edge>
    <edge id=":m3b_w2" function="walkingarea">
        <lane id=":m3b_w2_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="384.00,110.00 382.00,110.00 376.00,116.00 376.00,118.00 378.44,117.78 380.44,117.11 382.00,116.00 383.11,114.44 383.78,112.44"/>
    </edge>
    <edge id=":rb0_0" function="internal">
        <lane id=":rb0_0_0" index="0" disallow="pedestrian" speed="8.02" length="14.15" width="3.50" shape="149.75,13.00 149.14,9.61 147.31,7.19 144.27,5.73 140.00,5.25"/>
    </edge>
    <edge id=":rb0_1" function="internal">
        <lane id=":rb0_1_0" index="0" disallow="pedestrian" speed="10.57" length="25.42" width="3.50" shape="153.25,13.00 154.30,6.55 157.44,1.94 162.67,-0.83 170.00,-1.75"/>
    </edge>
    <edge id=":rb0_2" function="internal">
        <lane id=":rb0_2_0" index="0" disallow="pedestrian" speed="8.02" length="9.94" width="3.50" shape="170.00,5.25 165.73,5.73 162.69,7.19 161.32,9.00"/>
    </edge>
    <edge id=":rb0_3" function="internal">
        <lane id=":rb0_3_0" index="0" disallow="pedestrian" speed="22.22" length="30.00" width="3.50" shape="170.00,5.25 140.00,5.25"/>
        <lane id=":rb0_3_1" index="1" disallow="pedestrian" speed="22.22" length="30.00" width="3.50" shape="170.00,1.75 140.00,1.75"/>
    </edge>
    <edge id=":rb0_8" function="internal">
        <lane id=":rb0_8_0" index="0" disallow="pedestrian" speed="8.02" length="4.21" width="3.50" shape="161.32,9.00 160.86,9.61 160.25,13.00"/>
    </edge>
    <edge id=":rb0_5" function="internal">
        <lane id=":rb0_5_0" index="0" disallow="pedestrian" speed="22.22" length="30.00" width="3.50" shape="140.00,-5.25 170.00,-5.25"/>
        <lane id=":rb0_5_1" index="1" disallow="pedestrian" speed="22.22" length="30.00" width="3.50" shape="140.00,-1.75 170.00,-1.75"/>
    </edge>
    <edge id=":rb0_7" function="internal">
        <lane id=":rb0_7_0" index="0" disallow="pedestrian" speed="10.57" length="6.87" width="3.50" shape="140.00,-1.75 146.81,-0.89"/>
    </edge>
    <edge id=":rb0_9" function="internal">
        <lane id=":rb0_9_0" index="0" disallow="pedestrian" speed="10.57" length="18.55" width="3.50" shape="146.81,-0.89 147.33,-0.83 152.56,1.94 155.70,6.55 156.75,13.00"/>
    </edge>
    <edge id=":rb0_c0" function="crossing" crossingEdges="rb0_g00 g00_rb0">
        <lane id=":rb0_c0_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="162.00,11.00 148.00,11.00" outlineShape="162.10,13.00 147.90,13.00 147.78,11.17 147.11,9.67 146.48,9.00 163.52,9.00 162.89,9.67 162.22,11.17"/>
    </edge>
    <edge id=":rb0_w0" function="walkingarea">
        <lane id=":rb0_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.24" width="4.00" shape="146.00,13.00 148.00,13.00 147.78,11.17 147.11,9.67 146.00,8.50 144.44,7.67 142.44,7.17"/>
    </edge>
    <edge id=":rb0_w1" function="walkingarea">
        <lane id=":rb0_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.24" width="4.00" shape="162.00,13.00 164.00,13.00 167.56,7.17 165.56,7.67 164.00,8.50 162.89,9.67 162.22,11.17"/>
    </edge>
    <edge id=":rb1_0" function="internal">
        <lane id=":rb1_0_0" index="0" disallow="pedestrian" speed="8.02" length="14.15" width="3.50" shape="304.75,13.00 304.14,9.61 302.31,7.19 299.27,5.73 295.00,5.25"/>
        <lane id=":rb1_0_1" index="1" disallow="pedestrian" speed="9.38" length="19.78" width="3.50" shape="308.25,13.00 307.42,8.08 304.94,4.56 300.80,2.45 295.00,1.75"/>
    </edge>
    <edge id=":rb1_2" function="internal">
        <lane id=":rb1_2_0" index="0" disallow="pedestrian" speed="10.57" length="25.42" width="3.50" shape="308.25,13.00 309.30,6.55 312.44,1.94 317.67,-0.83 325.00,-1.75"/>
    </edge>
    <edge id=":rb1_3" function="internal">
        <lane id=":rb1_3_0" index="0" disallow="pedestrian" speed="8.02" length="9.94" width="3.50" shape="325.00,5.25 320.73,5.73 317.69,7.19 316.32,9.00"/>
    </edge>
    <edge id=":rb1_4" function="internal">
        <lane id=":rb1_4_0" index="0" disallow="pedestrian" speed="22.22" length="30.00" width="3.50" shape="325.00,5.25 295.00,5.25"/>
        <lane id=":rb1_4_1" index="1" disallow="pedestrian" speed="22.22" length="30.00" width="3.50" shape="325.00,1.75 295.00,1.75"/>
    </edge>
    <edge id=":rb1_9" function="internal">
        <lane id=":rb1_9_0" index="0" disallow="pedestrian" speed="8.02" length="4.21" width="3.50" shape="316.32,9.00 315.86,9.61 315.25,13.00"/>
    </edge>
    <edge id=":rb1_6" function="internal">
        <lane id=":rb1_6_0" index="0" disallow="pedestrian" speed="22.22" length="30.00" width="3.50" shape="295.00,-5.25 325.00,-5.25"/>
        <lane id=":rb1_6_1" index="1" disallow="pedestrian" speed="22.22" length="30.00" width="3.50" shape="295.00,-1.75 325.00,-1.75"/>
    </edge>
    <edge id=":rb1_8" function="internal">
        <lane id=":rb1_8_0" index="0" disallow="pedestrian" speed="10.57" length="6.87" width="3.50" shape="295.00,-1.75 301.81,-0.89"/>
    </edge>
    <edge id=":rb1_10" function="internal">
        <lane id=":rb1_10_0" index="0" disallow="pedestrian" speed="10.57" length="18.55" width="3.50" shape="301.81,-0.89 302.33,-0.83 307.56,1.94 310.70,6.55 311.75,13.00"/>
    </edge>
    <edge id=":rb1_c0" function="crossing" crossingEdges="rb1_g10 g10_rb1">
        <lane id=":rb1_c0_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="317.00,11.00 303.00,11.00" outlineShape="317.00,13.00 303.00,13.00 302.78,11.17 302.11,9.67 301.48,9.00 318.52,9.00 317.89,9.67 317.22,11.17"/>
    </edge>
    <edge id=":rb1_w0" function="walkingarea">
        <lane id=":rb1_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.24" width="4.00" shape="301.00,13.00 303.00,13.00 302.78,11.17 302.11,9.67 301.00,8.50 299.44,7.67 297.44,7.17"/>
    </edge>
    <edge id=":rb1_w1" function="walkingarea">
        <lane id=":rb1_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.24" width="4.00" shape="317.00,13.00 319.00,13.00 322.56,7.17 320.56,7.67 319.00,8.50 317.89,9.67 317.22,11.17"/>
    </edge>
    <edge id=":rb2_0" function="internal">
        <lane id=":rb2_0_0" index="0" disallow="pedestrian" speed="8.02" length="14.15" width="3.50" shape="459.75,13.00 459.14,9.61 457.31,7.19 454.27,5.73 450.00,5.25"/>
    </edge>
    <edge id=":rb2_1" function="internal">
        <lane id=":rb2_1_0" index="0" disallow="pedestrian" speed="10.57" length="25.42" width="3.50" shape="463.25,13.00 464.30,6.55 467.44,1.94 472.67,-0.83 480.00,-1.75"/>
    </edge>
    <edge id=":rb2_2" function="internal">
        <lane id=":rb2_2_0" index="0" disallow="pedestrian" speed="8.02" length="9.94" width="3.50" shape="480.00,5.25 475.73,5.73 472.69,7.19 471.32,9.00"/>
    </edge>
    <edge id=":rb2_3" function="internal">
        <lane id=":rb2_3_0" index="0" disallow="pedestrian" speed="22.22" length="30.00" width="3.50" shape="480.00,5.25 450.00,5.25"/>
        <lane id=":rb2_3_1" index="1" disallow="pedestrian" speed="22.22" length="30.00" width="3.50" shape="480.00,1.75 450.00,1.75"/>
    </edge>
    <edge id=":rb2_8" function="internal">
        <lane id=":rb2_8_0" index="0" disallow="pedestrian" speed="8.02" length="4.21" width="3.50" shape="471.32,9.00 470.86,9.61 470.25,13.00"/>
    </edge>
    <edge id=":rb2_5" function="internal">
        <lane id=":rb2_5_0" index="0" disallow="pedestrian" speed="22.22" length="30.00" width="3.50" shape="450.00,-5.25 480.00,-5.25"/>
        <lane id=":rb2_5_1" index="1" disallow="pedestrian" speed="22.22" length="30.00" width="3.50" shape="450.00,-1.75 480.00,-1.75"/>
    </edge>
    <edge id=":rb2_7" function="internal">
        <lane id=":rb2_7_0" index="0" disallow="pedestrian" speed="10.57" length="6.87" width="3.50" shape="450.00,-1.75 456.81,-0.89"/>
    </edge>
    <edge id=":rb2_9" function="internal">
        <lane id=":rb2_9_0" index="0" disallow="pedestrian" speed="10.57" length="18.55" width="3.50" shape="456.81,-0.89 457.33,-0.83 462.56,1.94 465.70,6.55 466.75,13.00"/>
    </edge>
    <edge id=":rb2_c0" function="crossing" crossingEdges="rb2_g20 g20_rb2">
        <lane id=":rb2_c0_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="472.00,11.00 458.00,11.00" outlineShape="472.00,13.00 458.00,13.00 457.78,11.17 457.11,9.67 456.48,9.00 473.52,9.00 472.89,9.67 472.22,11.17"/>
    </edge>
    <edge id=":rb2_w0" function="walkingarea">
        <lane id=":rb2_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.24" width="4.00" shape="456.00,13.00 458.00,13.00 457.78,11.17 457.11,9.67 456.00,8.50 454.44,7.67 452.44,7.17"/>
    </edge>
    <edge id=":rb2_w1" function="walkingarea">
        <lane id=":rb2_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.24" width="4.00" shape="472.00,13.00 474.00,13.00 477.56,7.17 475.56,7.67 474.00,8.50 472.89,9.67 472.22,11.17"/>
    </edge>
    <edge id=":rl0_0" function="internal">
        <lane id=":rl0_0_0" index="0" disallow="pedestrian" speed="22.22" length="30.00" width="3.50" shape="-5.25,140.00 -5.25,110.00"/>
        <lane id=":rl0_0_1" index="1" disallow="pedestrian" speed="22.22" length="30.00" width="3.50" shape="-1.75,140.00 -1.75,110.00"/>
    </edge>
    <edge id=":rl0_2" function="internal">
        <lane id=":rl0_2_0" index="0" disallow="pedestrian" speed="10.57" length="6.87" width="3.50" shape="-1.75,140.00 -0.89,133.19"/>
    </edge>
    <edge id=":rl0_8" function="internal">
        <lane id=":rl0_8_0" index="0" disallow="pedestrian" speed="10.57" length="18.55" width="3.50" shape="-0.89,133.19 -0.83,132.67 1.94,127.44 6.55,124.30 13.00,123.25"/>
    </edge>
    <edge id=":rl0_3" function="internal">
        <lane id=":rl0_3_0" index="0" disallow="pedestrian" speed="8.02" length="14.15" width="3.50" shape="13.00,130.25 9.61,130.86 7.19,132.69 5.73,135.73 5.25,140.00"/>
    </edge>
    <edge id=":rl0_4" function="internal">
        <lane id=":rl0_4_0" index="0" disallow="pedestrian" speed="10.57" length="25.42" width="3.50" shape="13.00,126.75 6.55,125.70 1.94,122.56 -0.83,117.33 -1.75,110.00"/>
    </edge>
    <edge id=":rl0_5" function="internal">
        <lane id=":rl0_5_0" index="0" disallow="pedestrian" speed="8.02" length="9.94" width="3.50" shape="5.25,110.00 5.73,114.27 7.19,117.31 9.00,118.68"/>
    </edge>
    <edge id=":rl0_6" function="internal">
        <lane id=":rl0_6_0" index="0" disallow="pedestrian" speed="22.22" length="30.00" width="3.50" shape="5.25,110.00 5.25,140.00"/>
        <lane id=":rl0_6_1" index="1" disallow="pedestrian" speed="22.22" length="30.00" width="3.50" shape="1.75,110.00 1.75,140.00"/>
    </edge>
    <edge id=":rl0_9" function="internal">
        <lane id=":rl0_9_0" index="0" disallow="pedestrian" speed="8.02" length="4.21" width="3.50" shape="9.00,118.68 9.61,119.14 13.00,119.75"/>
    </edge>
    <edge id=":rl0_c0" function="crossing" crossingEdges="rl0_g00 g00_rl0">
        <lane id=":rl0_c0_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="11.00,118.00 11.00,132.00" outlineShape="13.00,117.90 13.00,132.10 11.17,132.22 9.67,132.89 9.00,133.52 9.00,116.48 9.67,117.11 11.17,117.78"/>
    </edge>
    <edge id=":rl0_w0" function="walkingarea">
        <lane id=":rl0_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.24" width="4.00" shape="13.00,134.00 13.00,132.00 11.17,132.22 9.67,132.89 8.50,134.00 7.67,135.56 7.17,137.56"/>
    </edge>
    <edge id=":rl0_w1" function="walkingarea">
        <lane id=":rl0_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.24" width="4.00" shape="13.00,118.00 13.00,116.00 7.17,112.44 7.67,114.44 8.50,116.00 9.67,117.11 11.17,117.78"/>
    </edge>
    <edge id=":rl1_0" function="internal">
        <lane id=":rl1_0_0" index="0" disallow="pedestrian" speed="22.22" length="30.00" width="3.50" shape="-5.25,265.00 -5.25,235.00"/>
        <lane id=":rl1_0_1" index="1" disallow="pedestrian" speed="22.22" length="30.00" width="3.50" shape="-1.75,265.00 -1.75,235.00"/>
    </edge>
    <edge id=":rl1_2" function="internal">
        <lane id=":rl1_2_0" index="0" disallow="pedestrian" speed="10.57" length="6.87" width="3.50" shape="-1.75,265.00 -0.89,258.19"/>
    </edge>
    <edge id=":rl1_9" function="internal">
        <lane id=":rl1_9_0" index="0" disallow="pedestrian" speed="10.57" length="18.55" width="3.50" shape="-0.89,258.19 -0.83,257.67 1.94,252.44 6.55,249.30 13.00,248.25"/>
    </edge>
    <edge id=":rl1_3" function="internal">
        <lane id=":rl1_3_0" index="0" disallow="pedestrian" speed="8.02" length="14.15" width="3.50" shape="13.00,255.25 9.61,255.86 7.19,257.69 5.73,260.73 5.25,265.00"/>
        <lane id=":rl1_3_1" index="1" disallow="pedestrian" speed="9.38" length="19.78" width="3.50" shape="13.00,251.75 8.08,252.58 4.56,255.06 2.45,259.20 1.75,265.00"/>
    </edge>
    <edge id=":rl1_5" function="internal">
        <lane id=":rl1_5_0" index="0" disallow="pedestrian" speed="10.57" length="25.42" width="3.50" shape="13.00,251.75 6.55,250.70 1.94,247.56 -0.83,242.33 -1.75,235.00"/>
    </edge>
    <edge id=":rl1_6" function="internal">
        <lane id=":rl1_6_0" index="0" disallow="pedestrian" speed="8.02" length="9.94" width="3.50" shape="5.25,235.00 5.73,239.27 7.19,242.31 9.00,243.68"/>
    </edge>
    <edge id=":rl1_7" function="internal">
        <lane id=":rl1_7_0" index="0" disallow="pedestrian" speed="22.22" length="30.00" width="3.50" shape="5.25,235.00 5.25,265.00"/>
        <lane id=":rl1_7_1" index="1" disallow="pedestrian" speed="22.22" length="30.00" width="3.50" shape="1.75,235.00 1.75,265.00"/>
    </edge>
    <edge id=":rl1_10" function="internal">
        <lane id=":rl1_10_0" index="0" disallow="pedestrian" speed="8.02" length="4.21" width="3.50" shape="9.00,243.68 9.61,244.14 13.00,244.75"/>
    </edge>
    <edge id=":rl1_c0" function="crossing" crossingEdges="rl1_g01 g01_rl1">
        <lane id=":rl1_c0_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="11.00,243.00 11.00,257.00" outlineShape="13.00,242.90 13.00,257.10 13.00,257.20 13.00,257.00 11.17,257.22 9.67,257.89 9.00,258.52 9.00,241.48 9.67,242.11 11.17,242.78"/>
    </edge>
    <edge id=":rl1_w0" function="walkingarea">
        <lane id=":rl1_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.24" width="4.00" shape="13.00,259.00 13.00,257.00 11.17,257.22 9.67,257.89 8.50,259.00 7.67,260.56 7.17,262.56"/>
    </edge>
    <edge id=":rl1_w1" function="walkingarea">
        <lane id=":rl1_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.24" width="4.00" shape="13.00,243.00 13.00,241.00 7.17,237.44 7.67,239.44 8.50,241.00 9.67,242.11 11.17,242.78"/>
    </edge>
    <edge id=":rl2_0" function="internal">
        <lane id=":rl2_0_0" index="0" disallow="pedestrian" speed="22.22" length="30.00" width="3.50" shape="-5.25,390.00 -5.25,360.00"/>
        <lane id=":rl2_0_1" index="1" disallow="pedestrian" speed="22.22" length="30.00" width="3.50" shape="-1.75,390.00 -1.75,360.00"/>
    </edge>
    <edge id=":rl2_2" function="internal">
        <lane id=":rl2_2_0" index="0" disallow="pedestrian" speed="10.57" length="6.87" width="3.50" shape="-1.75,390.00 -0.89,383.19"/>
    </edge>
    <edge id=":rl2_8" function="internal">
        <lane id=":rl2_8_0" index="0" disallow="pedestrian" speed="10.57" length="18.55" width="3.50" shape="-0.89,383.19 -0.83,382.67 1.94,377.44 6.55,374.30 13.00,373.25"/>
    </edge>
    <edge id=":rl2_3" function="internal">
        <lane id=":rl2_3_0" index="0" disallow="pedestrian" speed="8.02" length="14.15" width="3.50" shape="13.00,380.25 9.61,380.86 7.19,382.69 5.73,385.73 5.25,390.00"/>
    </edge>
    <edge id=":rl2_4" function="internal">
        <lane id=":rl2_4_0" index="0" disallow="pedestrian" speed="10.57" length="25.42" width="3.50" shape="13.00,376.75 6.55,375.70 1.94,372.56 -0.83,367.33 -1.75,360.00"/>
    </edge>
    <edge id=":rl2_5" function="internal">
        <lane id=":rl2_5_0" index="0" disallow="pedestrian" speed="8.02" length="9.94" width="3.50" shape="5.25,360.00 5.73,364.27 7.19,367.31 9.00,368.68"/>
    </edge>
    <edge id=":rl2_6" function="internal">
        <lane id=":rl2_6_0" index="0" disallow="pedestrian" speed="22.22" length="30.00" width="3.50" shape="5.25,360.00 5.25,390.00"/>
        <lane id=":rl2_6_1" index="1" disallow="pedestrian" speed="22.22" length="30.00" width="3.50" shape="1.75,360.00 1.75,390.00"/>
    </edge>
    <edge id=":rl2_9" function="internal">
        <lane id=":rl2_9_0" index="0" disallow="pedestrian" speed="8.02" length="4.21" width="3.50" shape="9.00,368.68 9.61,369.14 13.00,369.75"/>
    </edge>
    <edge id=":rl2_c0" function="crossing" crossingEdges="rl2_g02 g02_rl2">
        <lane id=":rl2_c0_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="11.00,368.00 11.00,382.00" outlineShape="13.00,368.00 13.00,382.10 13.00,382.20 13.00,382.00 11.17,382.22 9.67,382.89 9.00,383.52 9.00,366.48 9.67,367.11 11.17,367.78"/>
    </edge>
    <edge id=":rl2_w0" function="walkingarea">
        <lane id=":rl2_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.24" width="4.00" shape="13.00,384.00 13.00,382.00 11.17,382.22 9.67,382.89 8.50,384.00 7.67,385.56 7.17,387.56"/>
    </edge>
    <edge id=":rl2_w1" function="walkingarea">
        <lane id=":rl2_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.24" width="4.00" shape="13.00,368.00 13.00,366.00 7.17,362.44 7.67,364.44 8.50,366.00 9.67,367.11 11.17,367.78"/>
    </edge>
    <edge id=":rr0_0" function="internal">
        <lane id=":rr0_0_0" index="0" disallow="pedestrian" speed="8.02" length="9.94" width="3.50" shape="614.75,140.00 614.27,135.73 612.81,132.69 611.00,131.32"/>
    </edge>
    <edge id=":rr0_1" function="internal">
        <lane id=":rr0_1_0" index="0" disallow="pedestrian" speed="22.22" length="30.00" width="3.50" shape="614.75,140.00 614.75,110.00"/>
        <lane id=":rr0_1_1" index="1" disallow="pedestrian" speed="22.22" length="30.00" width="3.50" shape="618.25,140.00 618.25,110.00"/>
    </edge>
    <edge id=":rr0_8" function="internal">
        <lane id=":rr0_8_0" index="0" disallow="pedestrian" speed="8.02" length="4.21" width="3.50" shape="611.00,131.32 610.39,130.86 607.00,130.25"/>
    </edge>
    <edge id=":rr0_3" function="internal">
        <lane id=":rr0_3_0" index="0" disallow="pedestrian" speed="22.22" length="30.00" width="3.50" shape="625.25,110.00 625.25,140.00"/>
        <lane id=":rr0_3_1" index="1" disallow="pedestrian" speed="22.22" length="30.00" width="3.50" shape="621.75,110.00 621.75,140.00"/>
    </edge>
    <edge id=":rr0_5" function="internal">
        <lane id=":rr0_5_0" index="0" disallow="pedestrian" speed="10.57" length="6.87" width="3.50" shape="621.75,110.00 620.89,116.81"/>
    </edge>
    <edge id=":rr0_9" function="internal">
        <lane id=":rr0_9_0" index="0" disallow="pedestrian" speed="10.57" length="18.55" width="3.50" shape="620.89,116.81 620.83,117.33 618.06,122.56 613.45,125.70 607.00,126.75"/>
    </edge>
    <edge id=":rr0_6" function="internal">
        <lane id=":rr0_6_0" index="0" disallow="pedestrian" speed="8.02" length="14.15" width="3.50" shape="607.00,119.75 610.39,119.14 612.81,117.31 614.27,114.27 614.75,110.00"/>
    </edge>
    <edge id=":rr0_7" function="internal">
        <lane id=":rr0_7_0" index="0" disallow="pedestrian" speed="10.57" length="25.42" width="3.50" shape="607.00,123.25 613.45,124.30 618.06,127.44 620.83,132.67 621.75,140.00"/>
    </edge>
    <edge id=":rr0_c0" function="crossing" crossingEdges="rr0_g20 g20_rr0">
        <lane id=":rr0_c0_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="609.00,132.00 609.00,118.00" outlineShape="607.00,132.10 607.00,117.90 608.83,117.78 610.33,117.11 611.00,116.48 611.00,133.52 610.33,132.89 608.83,132.22"/>
    </edge>
    <edge id=":rr0_w0" function="walkingarea">
        <lane id=":rr0_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.24" width="4.00" shape="607.00,116.00 607.00,118.00 608.83,117.78 610.33,117.11 611.50,116.00 612.33,114.44 612.83,112.44"/>
    </edge>
    <edge id=":rr0_w1" function="walkingarea">
        <lane id=":rr0_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.24" width="4.00" shape="607.00,132.00 607.00,134.00 612.83,137.56 612.33,135.56 611.50,134.00 610.33,132.89 608.83,132.22"/>
    </edge>
    <edge id=":rr1_0" function="internal">
        <lane id=":rr1_0_0" index="0" disallow="pedestrian" speed="8.02" length="9.94" width="3.50" shape="614.75,265.00 614.27,260.73 612.81,257.69 611.00,256.32"/>
    </edge>
    <edge id=":rr1_1" function="internal">
        <lane id=":rr1_1_0" index="0" disallow="pedestrian" speed="22.22" length="30.00" width="3.50" shape="614.75,265.00 614.75,235.00"/>
        <lane id=":rr1_1_1" index="1" disallow="pedestrian" speed="22.22" length="30.00" width="3.50" shape="618.25,265.00 618.25,235.00"/>
    </edge>
    <edge id=":rr1_9" function="internal">
        <lane id=":rr1_9_0" index="0" disallow="pedestrian" speed="8.02" length="4.21" width="3.50" shape="611.00,256.32 610.39,255.86 607.00,255.25"/>
    </edge>
    <edge id=":rr1_3" function="internal">
        <lane id=":rr1_3_0" index="0" disallow="pedestrian" speed="22.22" length="30.00" width="3.50" shape="625.25,235.00 625.25,265.00"/>
        <lane id=":rr1_3_1" index="1" disallow="pedestrian" speed="22.22" length="30.00" width="3.50" shape="621.75,235.00 621.75,265.00"/>
    </edge>
    <edge id=":rr1_5" function="internal">
        <lane id=":rr1_5_0" index="0" disallow="pedestrian" speed="10.57" length="6.87" width="3.50" shape="621.75,235.00 620.89,241.81"/>
    </edge>
    <edge id=":rr1_10" function="internal">
        <lane id=":rr1_10_0" index="0" disallow="pedestrian" speed="10.57" length="18.55" width="3.50" shape="620.89,241.81 620.83,242.33 618.06,247.56 613.45,250.70 607.00,251.75"/>
    </edge>
    <edge id=":rr1_6" function="internal">
        <lane id=":rr1_6_0" index="0" disallow="pedestrian" speed="8.02" length="14.15" width="3.50" shape="607.00,244.75 610.39,244.14 612.81,242.31 614.27,239.27 614.75,235.00"/>
        <lane id=":rr1_6_1" index="1" disallow="pedestrian" speed="9.38" length="19.78" width="3.50" shape="607.00,248.25 611.92,247.42 615.44,244.94 617.55,240.80 618.25,235.00"/>
    </edge>
    <edge id=":rr1_8" function="internal">
        <lane id=":rr1_8_0" index="0" disallow="pedestrian" speed="10.57" length="25.42" width="3.50" shape="607.00,248.25 613.45,249.30 618.06,252.44 620.83,257.67 621.75,265.00"/>
    </edge>
    <edge id=":rr1_c0" function="crossing" crossingEdges="rr1_g21 g21_rr1">
        <lane id=":rr1_c0_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="609.00,257.00 609.00,243.00" outlineShape="607.00,257.00 607.00,242.90 608.83,242.78 610.33,242.11 611.00,241.48 611.00,258.52 610.33,257.89 608.83,257.22"/>
    </edge>
    <edge id=":rr1_w0" function="walkingarea">
        <lane id=":rr1_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.24" width="4.00" shape="607.00,241.00 607.00,243.00 608.83,242.78 610.33,242.11 611.50,241.00 612.33,239.44 612.83,237.44"/>
    </edge>
    <edge id=":rr1_w1" function="walkingarea">
        <lane id=":rr1_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.24" width="4.00" shape="607.00,257.00 607.00,259.00 612.83,262.56 612.33,260.56 611.50,259.00 610.33,257.89 608.83,257.22"/>
    </edge>
    <edge id=":rr2_0" function="internal">
        <lane id=":rr2_0_0" index="0" disallow="pedestrian" speed="8.02" length="9.94" width="3.50" shape="614.75,390.00 614.27,385.73 612.81,382.69 611.00,381.32"/>
    </edge>
    <edge id=":rr2_1" function="internal">
        <lane id=":rr2_1_0" index="0" disallow="pedestrian" speed="22.22" length="30.00" width="3.50" shape="614.75,390.00 614.75,360.00"/>
        <lane id=":rr2_1_1" index="1" disallow="pedestrian" speed="22.22" length="30.00" width="3.50" shape="618.25,390.00 618.25,360.00"/>
    </edge>
    <edge id=":rr2_8" function="internal">
        <lane id=":rr2_8_0" index="0" disallow="pedestrian" speed="8.02" length="4.21" width="3.50" shape="611.00,381.32 610.39,380.86 607.00,380.25"/>
    </edge>
    <edge id=":rr2_3" function="internal">
        <lane id=":rr2_3_0" index="0" disallow="pedestrian" speed="22.22" length="30.00" width="3.50" shape="625.25,360.00 625.25,390.00"/>
        <lane id=":rr2_3_1" index="1" disallow="pedestrian" speed="22.22" length="30.00" width="3.50" shape="621.75,360.00 621.75,390.00"/>
    </edge>
    <edge id=":rr2_5" function="internal">
        <lane id=":rr2_5_0" index="0" disallow="pedestrian" speed="10.57" length="6.87" width="3.50" shape="621.75,360.00 620.89,366.81"/>
    </edge>
    <edge id=":rr2_9" function="internal">
        <lane id=":rr2_9_0" index="0" disallow="pedestrian" speed="10.57" length="18.55" width="3.50" shape="620.89,366.81 620.83,367.33 618.06,372.56 613.45,375.70 607.00,376.75"/>
    </edge>
    <edge id=":rr2_6" function="internal">
        <lane id=":rr2_6_0" index="0" disallow="pedestrian" speed="8.02" length="14.15" width="3.50" shape="607.00,369.75 610.39,369.14 612.81,367.31 614.27,364.27 614.75,360.00"/>
    </edge>
    <edge id=":rr2_7" function="internal">
        <lane id=":rr2_7_0" index="0" disallow="pedestrian" speed="10.57" length="25.42" width="3.50" shape="607.00,373.25 613.45,374.30 618.06,377.44 620.83,382.67 621.75,390.00"/>
    </edge>
    <edge id=":rr2_c0" function="crossing" crossingEdges="rr2_g22 g22_rr2">
        <lane id=":rr2_c0_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="609.00,382.00 609.00,368.00" outlineShape="607.00,382.00 607.00,368.00 608.83,367.78 610.33,367.11 611.00,366.48 611.00,383.52 610.33,382.89 608.83,382.22"/>
    </edge>
    <edge id=":rr2_w0" function="walkingarea">
        <lane id=":rr2_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.24" width="4.00" shape="607.00,366.00 607.00,368.00 608.83,367.78 610.33,367.11 611.50,366.00 612.33,364.44 612.83,362.44"/>
    </edge>
    <edge id=":rr2_w1" function="walkingarea">
        <lane id=":rr2_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.24" width="4.00" shape="607.00,382.00 607.00,384.00 612.83,387.56 612.33,385.56 611.50,384.00 610.33,382.89 608.83,382.22"/>
    </edge>
    <edge id=":rt0_0" function="internal">
        <lane id=":rt0_0_0" index="0" disallow="pedestrian" speed="22.22" length="30.00" width="3.50" shape="170.00,505.25 140.00,505.25"/>
        <lane id=":rt0_0_1" index="1" disallow="pedestrian" speed="22.22" length="30.00" width="3.50" shape="170.00,501.75 140.00,501.75"/>
    </edge>
    <edge id=":rt0_2" function="internal">
        <lane id=":rt0_2_0" index="0" disallow="pedestrian" speed="10.57" length="6.87" width="3.50" shape="170.00,501.75 163.19,500.89"/>
    </edge>
    <edge id=":rt0_8" function="internal">
        <lane id=":rt0_8_0" index="0" disallow="pedestrian" speed="10.57" length="18.55" width="3.50" shape="163.19,500.89 162.67,500.83 157.44,498.06 154.30,493.45 153.25,487.00"/>
    </edge>
    <edge id=":rt0_3" function="internal">
        <lane id=":rt0_3_0" index="0" disallow="pedestrian" speed="8.02" length="14.15" width="3.50" shape="160.25,487.00 160.86,490.39 162.69,492.81 165.73,494.27 170.00,494.75"/>
    </edge>
    <edge id=":rt0_4" function="internal">
        <lane id=":rt0_4_0" index="0" disallow="pedestrian" speed="10.57" length="25.42" width="3.50" shape="156.75,487.00 155.70,493.45 152.56,498.06 147.33,500.83 140.00,501.75"/>
    </edge>
    <edge id=":rt0_5" function="internal">
        <lane id=":rt0_5_0" index="0" disallow="pedestrian" speed="8.02" length="9.94" width="3.50" shape="140.00,494.75 144.27,494.27 147.31,492.81 148.68,491.00"/>
    </edge>
    <edge id=":rt0_6" function="internal">
        <lane id=":rt0_6_0" index="0" disallow="pedestrian" speed="22.22" length="30.00" width="3.50" shape="140.00,494.75 170.00,494.75"/>
        <lane id=":rt0_6_1" index="1" disallow="pedestrian" speed="22.22" length="30.00" width="3.50" shape="140.00,498.25 170.00,498.25"/>
    </edge>
    <edge id=":rt0_9" function="internal">
        <lane id=":rt0_9_0" index="0" disallow="pedestrian" speed="8.02" length="4.21" width="3.50" shape="148.68,491.00 149.14,490.39 149.75,487.00"/>
    </edge>
    <edge id=":rt0_c0" function="crossing" crossingEdges="rt0_g02 g02_rt0">
        <lane id=":rt0_c0_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="148.00,489.00 162.00,489.00" outlineShape="147.90,487.00 162.10,487.00 162.22,488.83 162.89,490.33 163.52,491.00 146.48,491.00 147.11,490.33 147.78,488.83"/>
    </edge>
    <edge id=":rt0_w0" function="walkingarea">
        <lane id=":rt0_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.24" width="4.00" shape="164.00,487.00 162.00,487.00 162.22,488.83 162.89,490.33 164.00,491.50 165.56,492.33 167.56,492.83"/>
    </edge>
    <edge id=":rt0_w1" function="walkingarea">
        <lane id=":rt0_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.24" width="4.00" shape="148.00,487.00 146.00,487.00 142.44,492.83 144.44,492.33 146.00,491.50 147.11,490.33 147.78,488.83"/>
    </edge>
    <edge id=":rt1_0" function="internal">
        <lane id=":rt1_0_0" index="0" disallow="pedestrian" speed="22.22" length="30.00" width="3.50" shape="325.00,505.25 295.00,505.25"/>
        <lane id=":rt1_0_1" index="1" disallow="pedestrian" speed="22.22" length="30.00" width="3.50" shape="325.00,501.75 295.00,501.75"/>
    </edge>
    <edge id=":rt1_2" function="internal">
        <lane id=":rt1_2_0" index="0" disallow="pedestrian" speed="10.57" length="6.87" width="3.50" shape="325.00,501.75 318.19,500.89"/>
    </edge>
    <edge id=":rt1_9" function="internal">
        <lane id=":rt1_9_0" index="0" disallow="pedestrian" speed="10.57" length="18.55" width="3.50" shape="318.19,500.89 317.67,500.83 312.44,498.06 309.30,493.45 308.25,487.00"/>
    </edge>
    <edge id=":rt1_3" function="internal">
        <lane id=":rt1_3_0" index="0" disallow="pedestrian" speed="8.02" length="14.15" width="3.50" shape="315.25,487.00 315.86,490.39 317.69,492.81 320.73,494.27 325.00,494.75"/>
        <lane id=":rt1_3_1" index="1" disallow="pedestrian" speed="9.38" length="19.78" width="3.50" shape="311.75,487.00 312.58,491.92 315.06,495.44 319.20,497.55 325.00,498.25"/>
    </edge>
    <edge id=":rt1_5" function="internal">
        <lane id=":rt1_5_0" index="0" disallow="pedestrian" speed="10.57" length="25.42" width="3.50" shape="311.75,487.00 310.70,493.45 307.56,498.06 302.33,500.83 295.00,501.75"/>
    </edge>
    <edge id=":rt1_6" function="internal">
        <lane id=":rt1_6_0" index="0" disallow="pedestrian" speed="8.02" length="9.94" width="3.50" shape="295.00,494.75 299.27,494.27 302.31,492.81 303.68,491.00"/>
    </edge>
    <edge id=":rt1_7" function="internal">
        <lane id=":rt1_7_0" index="0" disallow="pedestrian" speed="22.22" length="30.00" width="3.50" shape="295.00,494.75 325.00,494.75"/>
        <lane id=":rt1_7_1" index="1" disallow="pedestrian" speed="22.22" length="30.00" width="3.50" shape="295.00,498.25 325.00,498.25"/>
    </edge>
    <edge id=":rt1_10" function="internal">
        <lane id=":rt1_10_0" index="0" disallow="pedestrian" speed="8.02" length="4.21" width="3.50" shape="303.68,491.00 304.14,490.39 304.75,487.00"/>
    </edge>
    <edge id=":rt1_c0" function="crossing" crossingEdges="rt1_g12 g12_rt1">
        <lane id=":rt1_c0_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="303.00,489.00 317.00,489.00" outlineShape="303.00,487.00 317.00,487.00 317.22,488.83 317.89,490.33 318.52,491.00 301.48,491.00 302.11,490.33 302.78,488.83"/>
    </edge>
    <edge id=":rt1_w0" function="walkingarea">
        <lane id=":rt1_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.24" width="4.00" shape="319.00,487.00 317.00,487.00 317.22,488.83 317.89,490.33 319.00,491.50 320.56,492.33 322.56,492.83"/>
    </edge>
    <edge id=":rt1_w1" function="walkingarea">
        <lane id=":rt1_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.24" width="4.00" shape="303.00,487.00 301.00,487.00 297.44,492.83 299.44,492.33 301.00,491.50 302.11,490.33 302.78,488.83"/>
    </edge>
    <edge id=":rt2_0" function="internal">
        <lane id=":rt2_0_0" index="0" disallow="pedestrian" speed="22.22" length="30.00" width="3.50" shape="480.00,505.25 450.00,505.25"/>
        <lane id=":rt2_0_1" index="1" disallow="pedestrian" speed="22.22" length="30.00" width="3.50" shape="480.00,501.75 450.00,501.75"/>
    </edge>
    <edge id=":rt2_2" function="internal">
        <lane id=":rt2_2_0" index="0" disallow="pedestrian" speed="10.57" length="6.87" width="3.50" shape="480.00,501.75 473.19,500.89"/>
    </edge>
    <edge id=":rt2_8" function="internal">
        <lane id=":rt2_8_0" index="0" disallow="pedestrian" speed="10.57" length="18.55" width="3.50" shape="473.19,500.89 472.67,500.83 467.44,498.06 464.30,493.45 463.25,487.00"/>
    </edge>
    <edge id=":rt2_3" function="internal">
        <lane id=":rt2_3_0" index="0" disallow="pedestrian" speed="8.02" length="14.15" width="3.50" shape="470.25,487.00 470.86,490.39 472.69,492.81 475.73,494.27 480.00,494.75"/>
    </edge>
    <edge id=":rt2_4" function="internal">
        <lane id=":rt2_4_0" index="0" disallow="pedestrian" speed="10.57" length="25.42" width="3.50" shape="466.75,487.00 465.70,493.45 462.56,498.06 457.33,500.83 450.00,501.75"/>
    </edge>
    <edge id=":rt2_5" function="internal">
        <lane id=":rt2_5_0" index="0" disallow="pedestrian" speed="8.02" length="9.94" width="3.50" shape="450.00,494.75 454.27,494.27 457.31,492.81 458.68,491.00"/>
    </edge>
    <edge id=":rt2_6" function="internal">
        <lane id=":rt2_6_0" index="0" disallow="pedestrian" speed="22.22" length="30.00" width="3.50" shape="450.00,494.75 480.00,494.75"/>
        <lane id=":rt2_6_1" index="1" disallow="pedestrian" speed="22.22" length="30.00" width="3.50" shape="450.00,498.25 480.00,498.25"/>
    </edge>
    <edge id=":rt2_9" function="internal">
        <lane id=":rt2_9_0" index="0" disallow="pedestrian" speed="8.02" length="4.21" width="3.50" shape="458.68,491.00 459.14,490.39 459.75,487.00"/>
    </edge>
    <edge id=":rt2_c0" function="crossing" crossingEdges="rt2_g22 g22_rt2">
        <lane id=":rt2_c0_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="458.00,489.00 472.00,489.00" outlineShape="458.00,487.00 472.00,487.00 472.22,488.83 472.89,490.33 473.52,491.00 456.48,491.00 457.11,490.33 457.78,488.83"/>
    </edge>
    <edge id=":rt2_w0" function="walkingarea">
        <lane id=":rt2_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.24" width="4.00" shape="474.00,487.00 472.00,487.00 472.22,488.83 472.89,490.33 474.00,491.50 475.56,492.33 477.56,492.83"/>
    </edge>
    <edge id=":rt2_w1" function="walkingarea">
        <lane id=":rt2_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.24" width="4.00" shape="458.00,487.00 456.00,487.00 452.44,492.83 454.44,492.33 456.00,491.50 457.11,490.33 457.78,488.83"/>
    </edge>

    <edge id="g00_g01" from="g00" to="g01" priority="3">
        <lane id="g00_g01_0" index="0" allow="pedestrian" speed="13.89" length="95.00" width="2.00" shape="163.00,140.00 163.00,235.00"/>
        <lane id="g00_g01_1" index="1" disallow="pedestrian" speed="13.89" length="95.00" width="3.50" shape="160.25,140.00 160.25,235.00"/>
        <lane id="g00_g01_2" index="2" disallow="pedestrian" speed="13.89" length="95.00" width="3.50" shape="156.75,140.00 156.75,235.00"/>
    </edge>
    <edge id="g00_g10" from="g00" to="g10" priority="3">
        <lane id="g00_g10_0" index="0" allow="pedestrian" speed="13.89" length="125.00" width="2.00" shape="170.00,117.00 295.00,117.00"/>
        <lane id="g00_g10_1" index="1" disallow="pedestrian" speed="13.89" length="125.00" width="3.50" shape="170.00,119.75 295.00,119.75"/>
        <lane id="g00_g10_2" index="2" disallow="pedestrian" speed="13.89" length="125.00" width="3.50" shape="170.00,123.25 295.00,123.25"/>
    </edge>
    <edge id="g00_rb0" from="g00" to="rb0" priority="3">
        <lane id="g00_rb0_0" index="0" allow="pedestrian" speed="13.89" length="97.00" width="2.00" shape="147.00,110.00 147.00,13.00"/>
        <lane id="g00_rb0_1" index="1" disallow="pedestrian" speed="13.89" length="97.00" width="3.50" shape="149.75,110.00 149.75,13.00"/>
        <lane id="g00_rb0_2" index="2" disallow="pedestrian" speed="13.89" length="97.00" width="3.50" shape="153.25,110.00 153.25,13.00"/>
    </edge>
    <edge id="g00_rl0" from="g00" to="rl0" priority="3">
        <lane id="g00_rl0_0" index="0" allow="pedestrian" speed="13.89" length="127.00" width="2.00" shape="140.00,133.00 13.00,133.00"/>
        <lane id="g00_rl0_1" index="1" disallow="pedestrian" speed="13.89" length="127.00" width="3.50" shape="140.00,130.25 13.00,130.25"/>
        <lane id="g00_rl0_2" index="2" disallow="pedestrian" speed="13.89" length="127.00" width="3.50" shape="140.00,126.75 13.00,126.75"/>
    </edge>
    <edge id="g01_g00" from="g01" to="g00" priority="3">
        <lane id="g01_g00_0" index="0" allow="pedestrian" speed="13.89" length="95.00" width="2.00" shape="147.00,235.00 147.00,140.00"/>
        <lane id="g01_g00_1" index="1" disallow="pedestrian" speed="13.89" length="95.00" width="3.50" shape="149.75,235.00 149.75,140.00"/>
        <lane id="g01_g00_2" index="2" disallow="pedestrian" speed="13.89" length="95.00" width="3.50" shape="153.25,235.00 153.25,140.00"/>
    </edge>
    <edge id="g01_g02" from="g01" to="g02" priority="3">
        <lane id="g01_g02_0" index="0" allow="pedestrian" speed="13.89" length="95.00" width="2.00" shape="163.00,265.00 163.00,360.00"/>
        <lane id="g01_g02_1" index="1" disallow="pedestrian" speed="13.89" length="95.00" width="3.50" shape="160.25,265.00 160.25,360.00"/>
        <lane id="g01_g02_2" index="2" disallow="pedestrian" speed="13.89" length="95.00" width="3.50" shape="156.75,265.00 156.75,360.00"/>
    </edge>
    <edge id="g01_m1a" from="g01" to="m1a" priority="3">
        <lane id="g01_m1a_0" index="0" allow="pedestrian" speed="13.89" length="51.00" width="2.00" shape="170.00,242.00 221.00,242.00"/>
        <lane id="g01_m1a_1" index="1" disallow="pedestrian" speed="13.89" length="51.00" width="3.50" shape="170.00,244.75 221.00,244.75"/>
        <lane id="g01_m1a_2" index="2" disallow="pedestrian" speed="13.89" length="51.00" width="3.50" shape="170.00,248.25 221.00,248.25"/>
    </edge>
    <edge id="g01_rl1" from="g01" to="rl1" priority="3">
        <lane id="g01_rl1_0" index="0" allow="pedestrian" speed="13.89" length="127.00" width="2.00" shape="140.00,258.00 13.00,258.00"/>
        <lane id="g01_rl1_1" index="1" disallow="pedestrian" speed="13.89" length="127.00" width="3.50" shape="140.00,255.25 13.00,255.25"/>
        <lane id="g01_rl1_2" index="2" disallow="pedestrian" speed="13.89" length="127.00" width="3.50" shape="140.00,251.75 13.00,251.75"/>
    </edge>
    <edge id="g02_g01" from="g02" to="g01" priority="3">
        <lane id="g02_g01_0" index="0" allow="pedestrian" speed="13.89" length="95.00" width="2.00" shape="147.00,360.00 147.00,265.00"/>
        <lane id="g02_g01_1" index="1" disallow="pedestrian" speed="13.89" length="95.00" width="3.50" shape="149.75,360.00 149.75,265.00"/>
        <lane id="g02_g01_2" index="2" disallow="pedestrian" speed="13.89" length="95.00" width="3.50" shape="153.25,360.00 153.25,265.00"/>
    </edge>
    <edge id="g02_m1b" from="g02" to="m1b" priority="3">
        <lane id="g02_m1b_0" index="0" allow="pedestrian" speed="13.89" length="51.00" width="2.00" shape="170.00,367.00 221.00,367.00"/>
        <lane id="g02_m1b_1" index="1" disallow="pedestrian" speed="13.89" length="51.00" width="3.50" shape="170.00,369.75 221.00,369.75"/>
        <lane id="g02_m1b_2" index="2" disallow="pedestrian" speed="13.89" length="51.00" width="3.50" shape="170.00,373.25 221.00,373.25"/>
    </edge>
    <edge id="g02_rl2" from="g02" to="rl2" priority="3">
        <lane id="g02_rl2_0" index="0" allow="pedestrian" speed="13.89" length="127.00" width="2.00" shape="140.00,383.00 13.00,383.00"/>
        <lane id="g02_rl2_1" index="1" disallow="pedestrian" speed="13.89" length="127.00" width="3.50" shape="140.00,380.25 13.00,380.25"/>
        <lane id="g02_rl2_2" index="2" disallow="pedestrian" speed="13.89" length="127.00" width="3.50" shape="140.00,376.75 13.00,376.75"/>
    </edge>
    <edge id="g02_rt0" from="g02" to="rt0" priority="3">
        <lane id="g02_rt0_0" index="0" allow="pedestrian" speed="13.89" length="97.00" width="2.00" shape="163.00,390.00 163.00,487.00"/>
        <lane id="g02_rt0_1" index="1" disallow="pedestrian" speed="13.89" length="97.00" width="3.50" shape="160.25,390.00 160.25,487.00"/>
        <lane id="g02_rt0_2" index="2" disallow="pedestrian" speed="13.89" length="97.00" width="3.50" shape="156.75,390.00 156.75,487.00"/>
    </edge>
    <edge id="g10_g00" from="g10" to="g00" priority="3">
        <lane id="g10_g00_0" index="0" allow="pedestrian" speed="13.89" length="125.00" width="2.00" shape="295.00,133.00 170.00,133.00"/>
        <lane id="g10_g00_1" index="1" disallow="pedestrian" speed="13.89" length="125.00" width="3.50" shape="295.00,130.25 170.00,130.25"/>
        <lane id="g10_g00_2" index="2" disallow="pedestrian" speed="13.89" length="125.00" width="3.50" shape="295.00,126.75 170.00,126.75"/>
    </edge>
    <edge id="g10_m2a" from="g10" to="m2a" priority="3">
        <lane id="g10_m2a_0" index="0" allow="pedestrian" speed="13.89" length="36.00" width="2.00" shape="318.00,140.00 318.00,176.00"/>
        <lane id="g10_m2a_1" index="1" disallow="pedestrian" speed="13.89" length="36.00" width="3.50" shape="315.25,140.00 315.25,176.00"/>
        <lane id="g10_m2a_2" index="2" disallow="pedestrian" speed="13.89" length="36.00" width="3.50" shape="311.75,140.00 311.75,176.00"/>
    </edge>
    <edge id="g10_m3b" from="g10" to="m3b" priority="3">
        <lane id="g10_m3b_0" index="0" allow="pedestrian" speed="13.89" length="51.00" width="2.00" shape="325.00,117.00 376.00,117.00"/>
        <lane id="g10_m3b_1" index="1" disallow="pedestrian" speed="13.89" length="51.00" width="3.50" shape="325.00,119.75 376.00,119.75"/>
        <lane id="g10_m3b_2" index="2" disallow="pedestrian" speed="13.89" length="51.00" width="3.50" shape="325.00,123.25 376.00,123.25"/>
    </edge>
    <edge id="g10_rb1" from="g10" to="rb1" priority="3">
        <lane id="g10_rb1_0" index="0" allow="pedestrian" speed="13.89" length="97.00" width="2.00" shape="302.00,110.00 302.00,13.00"/>
        <lane id="g10_rb1_1" index="1" disallow="pedestrian" speed="13.89" length="97.00" width="3.50" shape="304.75,110.00 304.75,13.00"/>
        <lane id="g10_rb1_2" index="2" disallow="pedestrian" speed="13.89" length="97.00" width="3.50" shape="308.25,110.00 308.25,13.00"/>
    </edge>
    <edge id="g11_g12" from="g11" to="g12" priority="3">
        <lane id="g11_g12_0" index="0" allow="pedestrian" speed="13.89" length="95.00" width="2.00" shape="318.00,265.00 318.00,360.00"/>
        <lane id="g11_g12_1" index="1" disallow="pedestrian" speed="13.89" length="95.00" width="3.50" shape="315.25,265.00 315.25,360.00"/>
        <lane id="g11_g12_2" index="2" disallow="pedestrian" speed="13.89" length="95.00" width="3.50" shape="311.75,265.00 311.75,360.00"/>
    </edge>
    <edge id="g11_g21" from="g11" to="g21" priority="3">
        <lane id="g11_g21_0" index="0" allow="pedestrian" speed="13.89" length="125.00" width="2.00" shape="325.00,242.00 450.00,242.00"/>
        <lane id="g11_g21_1" index="1" disallow="pedestrian" speed="13.89" length="125.00" width="3.50" shape="325.00,244.75 450.00,244.75"/>
        <lane id="g11_g21_2" index="2" disallow="pedestrian" speed="13.89" length="125.00" width="3.50" shape="325.00,248.25 450.00,248.25"/>
    </edge>
    <edge id="g11_m1a" from="g11" to="m1a" priority="3">
        <lane id="g11_m1a_0" index="0" allow="pedestrian" speed="13.89" length="51.00" width="2.00" shape="295.00,258.00 244.00,258.00"/>
        <lane id="g11_m1a_1" index="1" disallow="pedestrian" speed="13.89" length="51.00" width="3.50" shape="295.00,255.25 244.00,255.25"/>
        <lane id="g11_m1a_2" index="2" disallow="pedestrian" speed="13.89" length="51.00" width="3.50" shape="295.00,251.75 244.00,251.75"/>
    </edge>
    <edge id="g11_m2a" from="g11" to="m2a" priority="3">
        <lane id="g11_m2a_0" index="0" allow="pedestrian" speed="13.89" length="36.00" width="2.00" shape="302.00,235.00 302.00,199.00"/>
        <lane id="g11_m2a_1" index="1" disallow="pedestrian" speed="13.89" length="36.00" width="3.50" shape="304.75,235.00 304.75,199.00"/>
        <lane id="g11_m2a_2" index="2" disallow="pedestrian" speed="13.89" length="36.00" width="3.50" shape="308.25,235.00 308.25,199.00"/>
    </edge>
    <edge id="g12_g11" from="g12" to="g11" priority="3">
        <lane id="g12_g11_0" index="0" allow="pedestrian" speed="13.89" length="95.00" width="2.00" shape="302.00,360.00 302.00,265.00"/>
        <lane id="g12_g11_1" index="1" disallow="pedestrian" speed="13.89" length="95.00" width="3.50" shape="304.75,360.00 304.75,265.00"/>
        <lane id="g12_g11_2" index="2" disallow="pedestrian" speed="13.89" length="95.00" width="3.50" shape="308.25,360.00 308.25,265.00"/>
    </edge>
    <edge id="g12_g22" from="g12" to="g22" priority="3">
        <lane id="g12_g22_0" index="0" allow="pedestrian" speed="13.89" length="125.00" width="2.00" shape="325.00,367.00 450.00,367.00"/>
        <lane id="g12_g22_1" index="1" disallow="pedestrian" speed="13.89" length="125.00" width="3.50" shape="325.00,369.75 450.00,369.75"/>
        <lane id="g12_g22_2" index="2" disallow="pedestrian" speed="13.89" length="125.00" width="3.50" shape="325.00,373.25 450.00,373.25"/>
    </edge>
    <edge id="g12_m1b" from="g12" to="m1b" priority="3">
        <lane id="g12_m1b_0" index="0" allow="pedestrian" speed="13.89" length="51.00" width="2.00" shape="295.00,383.00 244.00,383.00"/>
        <lane id="g12_m1b_1" index="1" disallow="pedestrian" speed="13.89" length="51.00" width="3.50" shape="295.00,380.25 244.00,380.25"/>
        <lane id="g12_m1b_2" index="2" disallow="pedestrian" speed="13.89" length="51.00" width="3.50" shape="295.00,376.75 244.00,376.75"/>
    </edge>
    <edge id="g12_rt1" from="g12" to="rt1" priority="3">
        <lane id="g12_rt1_0" index="0" allow="pedestrian" speed="13.89" length="97.00" width="2.00" shape="318.00,390.00 318.00,487.00"/>
        <lane id="g12_rt1_1" index="1" disallow="pedestrian" speed="13.89" length="97.00" width="3.50" shape="315.25,390.00 315.25,487.00"/>
        <lane id="g12_rt1_2" index="2" disallow="pedestrian" speed="13.89" length="97.00" width="3.50" shape="311.75,390.00 311.75,487.00"/>
    </edge>
    <edge id="g20_m2b" from="g20" to="m2b" priority="3">
        <lane id="g20_m2b_0" index="0" allow="pedestrian" speed="13.89" length="36.00" width="2.00" shape="473.00,140.00 473.00,176.00"/>
        <lane id="g20_m2b_1" index="1" disallow="pedestrian" speed="13.89" length="36.00" width="3.50" shape="470.25,140.00 470.25,176.00"/>
        <lane id="g20_m2b_2" index="2" disallow="pedestrian" speed="13.89" length="36.00" width="3.50" shape="466.75,140.00 466.75,176.00"/>
    </edge>
    <edge id="g20_m3b" from="g20" to="m3b" priority="3">
        <lane id="g20_m3b_0" index="0" allow="pedestrian" speed="13.89" length="51.00" width="2.00" shape="450.00,133.00 399.00,133.00"/>
        <lane id="g20_m3b_1" index="1" disallow="pedestrian" speed="13.89" length="51.00" width="3.50" shape="450.00,130.25 399.00,130.25"/>
        <lane id="g20_m3b_2" index="2" disallow="pedestrian" speed="13.89" length="51.00" width="3.50" shape="450.00,126.75 399.00,126.75"/>
    </edge>
    <edge id="g20_rb2" from="g20" to="rb2" priority="3">
        <lane id="g20_rb2_0" index="0" allow="pedestrian" speed="13.89" length="97.00" width="2.00" shape="457.00,110.00 457.00,13.00"/>
        <lane id="g20_rb2_1" index="1" disallow="pedestrian" speed="13.89" length="97.00" width="3.50" shape="459.75,110.00 459.75,13.00"/>
        <lane id="g20_rb2_2" index="2" disallow="pedestrian" speed="13.89" length="97.00" width="3.50" shape="463.25,110.00 463.25,13.00"/>
    </edge>
    <edge id="g20_rr0" from="g20" to="rr0" priority="3">
        <lane id="g20_rr0_0" index="0" allow="pedestrian" speed="13.89" length="127.00" width="2.00" shape="480.00,117.00 607.00,117.00"/>
        <lane id="g20_rr0_1" index="1" disallow="pedestrian" speed="13.89" length="127.00" width="3.50" shape="480.00,119.75 607.00,119.75"/>
        <lane id="g20_rr0_2" index="2" disallow="pedestrian" speed="13.89" length="127.00" width="3.50" shape="480.00,123.25 607.00,123.25"/>
    </edge>
    <edge id="g21_g11" from="g21" to="g11" priority="3">
        <lane id="g21_g11_0" index="0" allow="pedestrian" speed="13.89" length="125.00" width="2.00" shape="450.00,258.00 325.00,258.00"/>
        <lane id="g21_g11_1" index="1" disallow="pedestrian" speed="13.89" length="125.00" width="3.50" shape="450.00,255.25 325.00,255.25"/>
        <lane id="g21_g11_2" index="2" disallow="pedestrian" speed="13.89" length="125.00" width="3.50" shape="450.00,251.75 325.00,251.75"/>
    </edge>
    <edge id="g21_g22" from="g21" to="g22" priority="3">
        <lane id="g21_g22_0" index="0" allow="pedestrian" speed="13.89" length="95.00" width="2.00" shape="473.00,265.00 473.00,360.00"/>
        <lane id="g21_g22_1" index="1" disallow="pedestrian" speed="13.89" length="95.00" width="3.50" shape="470.25,265.00 470.25,360.00"/>
        <lane id="g21_g22_2" index="2" disallow="pedestrian" speed="13.89" length="95.00" width="3.50" shape="466.75,265.00 466.75,360.00"/>
    </edge>
    <edge id="g21_m2b" from="g21" to="m2b" priority="3">
        <lane id="g21_m2b_0" index="0" allow="pedestrian" speed="13.89" length="36.00" width="2.00" shape="457.00,235.00 457.00,199.00"/>
        <lane id="g21_m2b_1" index="1" disallow="pedestrian" speed="13.89" length="36.00" width="3.50" shape="459.75,235.00 459.75,199.00"/>
        <lane id="g21_m2b_2" index="2" disallow="pedestrian" speed="13.89" length="36.00" width="3.50" shape="463.25,235.00 463.25,199.00"/>
    </edge>
    <edge id="g21_rr1" from="g21" to="rr1" priority="3">
        <lane id="g21_rr1_0" index="0" allow="pedestrian" speed="13.89" length="127.00" width="2.00" shape="480.00,242.00 607.00,242.00"/>
        <lane id="g21_rr1_1" index="1" disallow="pedestrian" speed="13.89" length="127.00" width="3.50" shape="480.00,244.75 607.00,244.75"/>
        <lane id="g21_rr1_2" index="2" disallow="pedestrian" speed="13.89" length="127.00" width="3.50" shape="480.00,248.25 607.00,248.25"/>
    </edge>
    <edge id="g22_g12" from="g22" to="g12" priority="3">
        <lane id="g22_g12_0" index="0" allow="pedestrian" speed="13.89" length="125.00" width="2.00" shape="450.00,383.00 325.00,383.00"/>
        <lane id="g22_g12_1" index="1" disallow="pedestrian" speed="13.89" length="125.00" width="3.50" shape="450.00,380.25 325.00,380.25"/>
        <lane id="g22_g12_2" index="2" disallow="pedestrian" speed="13.89" length="125.00" width="3.50" shape="450.00,376.75 325.00,376.75"/>
    </edge>
    <edge id="g22_g21" from="g22" to="g21" priority="3">
        <lane id="g22_g21_0" index="0" allow="pedestrian" speed="13.89" length="95.00" width="2.00" shape="457.00,360.00 457.00,265.00"/>
        <lane id="g22_g21_1" index="1" disallow="pedestrian" speed="13.89" length="95.00" width="3.50" shape="459.75,360.00 459.75,265.00"/>
        <lane id="g22_g21_2" index="2" disallow="pedestrian" speed="13.89" length="95.00" width="3.50" shape="463.25,360.00 463.25,265.00"/>
    </edge>
    <edge id="g22_rr2" from="g22" to="rr2" priority="3">
        <lane id="g22_rr2_0" index="0" allow="pedestrian" speed="13.89" length="127.00" width="2.00" shape="480.00,367.00 607.00,367.00"/>
        <lane id="g22_rr2_1" index="1" disallow="pedestrian" speed="13.89" length="127.00" width="3.50" shape="480.00,369.75 607.00,369.75"/>
        <lane id="g22_rr2_2" index="2" disallow="pedestrian" speed="13.89" length="127.00" width="3.50" shape="480.00,373.25 607.00,373.25"/>
    </edge>
    <edge id="g22_rt2" from="g22" to="rt2" priority="3">
        <lane id="g22_rt2_0" index="0" allow="pedestrian" speed="13.89" length="97.00" width="2.00" shape="473.00,390.00 473.00,487.00"/>
        <lane id="g22_rt2_1" index="1" disallow="pedestrian" speed="13.89" length="97.00" width="3.50" shape="470.25,390.00 470.25,487.00"/>
        <lane id="g22_rt2_2" index="2" disallow="pedestrian" speed="13.89" length="97.00" width="3.50" shape="466.75,390.00 466.75,487.00"/>
    </edge>
    <edge id="m1a_g01" from="m1a" to="g01" priority="3">
        <lane id="m1a_g01_0" index="0" allow="pedestrian" speed="13.89" length="51.00" width="2.00" shape="221.00,258.00 170.00,258.00"/>
        <lane id="m1a_g01_1" index="1" disallow="pedestrian" speed="13.89" length="51.00" width="3.50" shape="221.00,255.25 170.00,255.25"/>
        <lane id="m1a_g01_2" index="2" disallow="pedestrian" speed="13.89" length="51.00" width="3.50" shape="221.00,251.75 170.00,251.75"/>
    </edge>
    <edge id="m1a_g11" from="m1a" to="g11" priority="3">
        <lane id="m1a_g11_0" index="0" allow="pedestrian" speed="13.89" length="51.00" width="2.00" shape="244.00,242.00 295.00,242.00"/>
        <lane id="m1a_g11_1" index="1" disallow="pedestrian" speed="13.89" length="51.00" width="3.50" shape="244.00,244.75 295.00,244.75"/>
        <lane id="m1a_g11_2" index="2" disallow="pedestrian" speed="13.89" length="51.00" width="3.50" shape="244.00,248.25 295.00,248.25"/>
    </edge>
    <edge id="m1a_m1b" from="m1a" to="m1b" priority="1">
        <lane id="m1a_m1b_0" index="0" allow="pedestrian" speed="11.11" length="95.00" width="2.00" shape="237.00,265.00 237.00,360.00"/>
        <lane id="m1a_m1b_1" index="1" disallow="pedestrian" speed="11.11" length="95.00" width="3.50" shape="234.25,265.00 234.25,360.00"/>
    </edge>
    <edge id="m1b_g02" from="m1b" to="g02" priority="3">
        <lane id="m1b_g02_0" index="0" allow="pedestrian" speed="13.89" length="51.00" width="2.00" shape="221.00,383.00 170.00,383.00"/>
        <lane id="m1b_g02_1" index="1" disallow="pedestrian" speed="13.89" length="51.00" width="3.50" shape="221.00,380.25 170.00,380.25"/>
        <lane id="m1b_g02_2" index="2" disallow="pedestrian" speed="13.89" length="51.00" width="3.50" shape="221.00,376.75 170.00,376.75"/>
    </edge>
    <edge id="m1b_g12" from="m1b" to="g12" priority="3">
        <lane id="m1b_g12_0" index="0" allow="pedestrian" speed="13.89" length="51.00" width="2.00" shape="244.00,367.00 295.00,367.00"/>
        <lane id="m1b_g12_1" index="1" disallow="pedestrian" speed="13.89" length="51.00" width="3.50" shape="244.00,369.75 295.00,369.75"/>
        <lane id="m1b_g12_2" index="2" disallow="pedestrian" speed="13.89" length="51.00" width="3.50" shape="244.00,373.25 295.00,373.25"/>
    </edge>
    <edge id="m1b_m1a" from="m1b" to="m1a" priority="1">
        <lane id="m1b_m1a_0" index="0" allow="pedestrian" speed="11.11" length="95.00" width="2.00" shape="228.00,360.00 228.00,265.00"/>
        <lane id="m1b_m1a_1" index="1" disallow="pedestrian" speed="11.11" length="95.00" width="3.50" shape="230.75,360.00 230.75,265.00"/>
    </edge>
    <edge id="m2a_g10" from="m2a" to="g10" priority="3">
        <lane id="m2a_g10_0" index="0" allow="pedestrian" speed="13.89" length="36.00" width="2.00" shape="302.00,176.00 302.00,140.00"/>
        <lane id="m2a_g10_1" index="1" disallow="pedestrian" speed="13.89" length="36.00" width="3.50" shape="304.75,176.00 304.75,140.00"/>
        <lane id="m2a_g10_2" index="2" disallow="pedestrian" speed="13.89" length="36.00" width="3.50" shape="308.25,176.00 308.25,140.00"/>
    </edge>
    <edge id="m2a_g11" from="m2a" to="g11" priority="3">
        <lane id="m2a_g11_0" index="0" allow="pedestrian" speed="13.89" length="36.00" width="2.00" shape="318.00,199.00 318.00,235.00"/>
        <lane id="m2a_g11_1" index="1" disallow="pedestrian" speed="13.89" length="36.00" width="3.50" shape="315.25,199.00 315.25,235.00"/>
        <lane id="m2a_g11_2" index="2" disallow="pedestrian" speed="13.89" length="36.00" width="3.50" shape="311.75,199.00 311.75,235.00"/>
    </edge>
    <edge id="m2a_m2b" from="m2a" to="m2b" priority="1">
        <lane id="m2a_m2b_0" index="0" allow="pedestrian" speed="11.11" length="125.00" width="2.00" shape="325.00,183.00 450.00,183.00"/>
        <lane id="m2a_m2b_1" index="1" disallow="pedestrian" speed="11.11" length="125.00" width="3.50" shape="325.00,185.75 450.00,185.75"/>
    </edge>
    <edge id="m2b_g20" from="m2b" to="g20" priority="3">
        <lane id="m2b_g20_0" index="0" allow="pedestrian" speed="13.89" length="36.00" width="2.00" shape="457.00,176.00 457.00,140.00"/>
        <lane id="m2b_g20_1" index="1" disallow="pedestrian" speed="13.89" length="36.00" width="3.50" shape="459.75,176.00 459.75,140.00"/>
        <lane id="m2b_g20_2" index="2" disallow="pedestrian" speed="13.89" length="36.00" width="3.50" shape="463.25,176.00 463.25,140.00"/>
    </edge>
    <edge id="m2b_g21" from="m2b" to="g21" priority="3">
        <lane id="m2b_g21_0" index="0" allow="pedestrian" speed="13.89" length="36.00" width="2.00" shape="473.00,199.00 473.00,235.00"/>
        <lane id="m2b_g21_1" index="1" disallow="pedestrian" speed="13.89" length="36.00" width="3.50" shape="470.25,199.00 470.25,235.00"/>
        <lane id="m2b_g21_2" index="2" disallow="pedestrian" speed="13.89" length="36.00" width="3.50" shape="466.75,199.00 466.75,235.00"/>
    </edge>
    <edge id="m2b_m2a" from="m2b" to="m2a" priority="1">
        <lane id="m2b_m2a_0" index="0" allow="pedestrian" speed="11.11" length="125.00" width="2.00" shape="450.00,192.00 325.00,192.00"/>
        <lane id="m2b_m2a_1" index="1" disallow="pedestrian" speed="11.11" length="125.00" width="3.50" shape="450.00,189.25 325.00,189.25"/>
    </edge>
    <edge id="m3a_m3b" from="m3a" to="m3b" priority="1">
        <lane id="m3a_m3b_0" index="0" allow="pedestrian" speed="11.11" length="97.00" width="2.00" shape="392.00,13.00 392.00,110.00"/>
        <lane id="m3a_m3b_1" index="1" disallow="pedestrian" speed="11.11" length="97.00" width="3.50" shape="389.25,13.00 389.25,110.00"/>
    </edge>
    <edge id="m3a_rb1" from="m3a" to="rb1" priority="4">
        <lane id="m3a_rb1_0" index="0" disallow="pedestrian" speed="22.22" length="51.00" width="3.50" shape="376.00,5.25 325.00,5.25"/>
        <lane id="m3a_rb1_1" index="1" disallow="pedestrian" speed="22.22" length="51.00" width="3.50" shape="376.00,1.75 325.00,1.75"/>
    </edge>
    <edge id="m3a_rb2" from="m3a" to="rb2" priority="4">
        <lane id="m3a_rb2_0" index="0" disallow="pedestrian" speed="22.22" length="51.00" width="3.50" shape="399.00,-5.25 450.00,-5.25"/>
        <lane id="m3a_rb2_1" index="1" disallow="pedestrian" speed="22.22" length="51.00" width="3.50" shape="399.00,-1.75 450.00,-1.75"/>
    </edge>
    <edge id="m3b_g10" from="m3b" to="g10" priority="3">
        <lane id="m3b_g10_0" index="0" allow="pedestrian" speed="13.89" length="51.00" width="2.00" shape="376.00,133.00 325.00,133.00"/>
        <lane id="m3b_g10_1" index="1" disallow="pedestrian" speed="13.89" length="51.00" width="3.50" shape="376.00,130.25 325.00,130.25"/>
        <lane id="m3b_g10_2" index="2" disallow="pedestrian" speed="13.89" length="51.00" width="3.50" shape="376.00,126.75 325.00,126.75"/>
    </edge>
    <edge id="m3b_g20" from="m3b" to="g20" priority="3">
        <lane id="m3b_g20_0" index="0" allow="pedestrian" speed="13.89" length="51.00" width="2.00" shape="399.00,117.00 450.00,117.00"/>
        <lane id="m3b_g20_1" index="1" disallow="pedestrian" speed="13.89" length="51.00" width="3.50" shape="399.00,119.75 450.00,119.75"/>
        <lane id="m3b_g20_2" index="2" disallow="pedestrian" speed="13.89" length="51.00" width="3.50" shape="399.00,123.25 450.00,123.25"/>
    </edge>
    <edge id="m3b_m3a" from="m3b" to="m3a" priority="1">
        <lane id="m3b_m3a_0" index="0" allow="pedestrian" speed="11.11" length="97.00" width="2.00" shape="383.00,110.00 383.00,13.00"/>
        <lane id="m3b_m3a_1" index="1" disallow="pedestrian" speed="11.11" length="97.00" width="3.50" shape="385.75,110.00 385.75,13.00"/>
    </edge>
    <edge id="rb0_g00" from="rb0" to="g00" priority="3">
        <lane id="rb0_g00_0" index="0" allow="pedestrian" speed="13.89" length="97.00" width="2.00" shape="163.00,13.00 163.00,110.00"/>
        <lane id="rb0_g00_1" index="1" disallow="pedestrian" speed="13.89" length="97.00" width="3.50" shape="160.25,13.00 160.25,110.00"/>
        <lane id="rb0_g00_2" index="2" disallow="pedestrian" speed="13.89" length="97.00" width="3.50" shape="156.75,13.00 156.75,110.00"/>
    </edge>
    <edge id="rb0_rb1" from="rb0" to="rb1" priority="4">
        <lane id="rb0_rb1_0" index="0" disallow="pedestrian" speed="22.22" length="125.00" width="3.50" shape="170.00,-5.25 295.00,-5.25"/>
        <lane id="rb0_rb1_1" index="1" disallow="pedestrian" speed="22.22" length="125.00" width="3.50" shape="170.00,-1.75 295.00,-1.75"/>
    </edge>
    <edge id="rb0_rl0" from="rb0" to="rl0" priority="4" shape="155.00,0.00 40.00,0.00 33.05,0.61 26.32,2.41 20.00,5.36 14.29,9.36 9.36,14.29 5.36,20.00 2.41,26.32 0.61,33.05 0.00,40.00 0.00,125.00">
        <lane id="rb0_rl0_0" index="0" disallow="pedestrian" speed="22.22" length="227.24" width="3.50" shape="140.00,5.25 40.23,5.25 33.96,5.80 28.12,7.36 22.64,9.92 17.68,13.40 13.40,17.68 9.92,22.64 7.36,28.12 5.80,33.96 5.25,40.23 5.25,110.00"/>
        <lane id="rb0_rl0_1" index="1" disallow="pedestrian" speed="22.22" length="227.24" width="3.50" shape="140.00,1.75 40.08,1.75 33.35,2.34 26.92,4.06 20.88,6.88 15.42,10.71 10.71,15.42 6.88,20.88 4.06,26.92 2.34,33.35 1.75,40.08 1.75,110.00"/>
    </edge>
    <edge id="rb1_g10" from="rb1" to="g10" priority="3">
        <lane id="rb1_g10_0" index="0" allow="pedestrian" speed="13.89" length="97.00" width="2.00" shape="318.00,13.00 318.00,110.00"/>
        <lane id="rb1_g10_1" index="1" disallow="pedestrian" speed="13.89" length="97.00" width="3.50" shape="315.25,13.00 315.25,110.00"/>
        <lane id="rb1_g10_2" index="2" disallow="pedestrian" speed="13.89" length="97.00" width="3.50" shape="311.75,13.00 311.75,110.00"/>
    </edge>
    <edge id="rb1_m3a" from="rb1" to="m3a" priority="4">
        <lane id="rb1_m3a_0" index="0" disallow="pedestrian" speed="22.22" length="51.00" width="3.50" shape="325.00,-5.25 376.00,-5.25"/>
        <lane id="rb1_m3a_1" index="1" disallow="pedestrian" speed="22.22" length="51.00" width="3.50" shape="325.00,-1.75 376.00,-1.75"/>
    </edge>
    <edge id="rb1_rb0" from="rb1" to="rb0" priority="4">
        <lane id="rb1_rb0_0" index="0" disallow="pedestrian" speed="22.22" length="125.00" width="3.50" shape="295.00,5.25 170.00,5.25"/>
        <lane id="rb1_rb0_1" index="1" disallow="pedestrian" speed="22.22" length="125.00" width="3.50" shape="295.00,1.75 170.00,1.75"/>
    </edge>
    <edge id="rb2_g20" from="rb2" to="g20" priority="3">
        <lane id="rb2_g20_0" index="0" allow="pedestrian" speed="13.89" length="97.00" width="2.00" shape="473.00,13.00 473.00,110.00"/>
        <lane id="rb2_g20_1" index="1" disallow="pedestrian" speed="13.89" length="97.00" width="3.50" shape="470.25,13.00 470.25,110.00"/>
        <lane id="rb2_g20_2" index="2" disallow="pedestrian" speed="13.89" length="97.00" width="3.50" shape="466.75,13.00 466.75,110.00"/>
    </edge>
    <edge id="rb2_m3a" from="rb2" to="m3a" priority="4">
        <lane id="rb2_m3a_0" index="0" disallow="pedestrian" speed="22.22" length="51.00" width="3.50" shape="450.00,5.25 399.00,5.25"/>
        <lane id="rb2_m3a_1" index="1" disallow="pedestrian" speed="22.22" length="51.00" width="3.50" shape="450.00,1.75 399.00,1.75"/>
    </edge>
    <edge id="rb2_rr0" from="rb2" to="rr0" priority="4" shape="465.00,0.00 580.00,0.00 586.95,0.61 593.68,2.41 600.00,5.36 605.71,9.36 610.64,14.29 614.64,20.00 617.59,26.32 619.39,33.05 620.00,40.00 620.00,125.00">
        <lane id="rb2_rr0_0" index="0" disallow="pedestrian" speed="22.22" length="238.26" width="3.50" shape="480.00,-5.25 580.23,-5.25 587.86,-4.58 595.48,-2.54 602.64,0.80 609.10,5.32 614.68,10.90 619.20,17.36 622.54,24.52 624.58,32.14 625.25,39.77 625.25,110.00"/>
        <lane id="rb2_rr0_1" index="1" disallow="pedestrian" speed="22.22" length="238.26" width="3.50" shape="480.00,-1.75 580.08,-1.75 587.25,-1.12 594.28,0.76 600.88,3.84 606.84,8.01 611.99,13.16 616.16,19.12 619.24,25.72 621.12,32.75 621.75,39.92 621.75,110.00"/>
    </edge>
    <edge id="rl0_g00" from="rl0" to="g00" priority="3">
        <lane id="rl0_g00_0" index="0" allow="pedestrian" speed="13.89" length="127.00" width="2.00" shape="13.00,117.00 140.00,117.00"/>
        <lane id="rl0_g00_1" index="1" disallow="pedestrian" speed="13.89" length="127.00" width="3.50" shape="13.00,119.75 140.00,119.75"/>
        <lane id="rl0_g00_2" index="2" disallow="pedestrian" speed="13.89" length="127.00" width="3.50" shape="13.00,123.25 140.00,123.25"/>
    </edge>
    <edge id="rl0_rb0" from="rl0" to="rb0" priority="4" shape="0.00,125.00 0.00,40.00 0.61,33.05 2.41,26.32 5.36,20.00 9.36,14.29 14.29,9.36 20.00,5.36 26.32,2.41 33.05,0.61 40.00,0.00 155.00,0.00">
        <lane id="rl0_rb0_0" index="0" disallow="pedestrian" speed="22.22" length="238.26" width="3.50" shape="-5.25,110.00 -5.25,39.77 -4.58,32.14 -2.54,24.52 0.80,17.36 5.32,10.90 10.90,5.32 17.36,0.80 24.52,-2.54 32.14,-4.58 39.77,-5.25 140.00,-5.25"/>
        <lane id="rl0_rb0_1" index="1" disallow="pedestrian" speed="22.22" length="238.26" width="3.50" shape="-1.75,110.00 -1.75,39.92 -1.12,32.75 0.76,25.72 3.84,19.12 8.01,13.16 13.16,8.01 19.12,3.84 25.72,0.76 32.75,-1.12 39.92,-1.75 140.00,-1.75"/>
    </edge>
    <edge id="rl0_rl1" from="rl0" to="rl1" priority="4">
        <lane id="rl0_rl1_0" index="0" disallow="pedestrian" speed="22.22" length="95.00" width="3.50" shape="5.25,140.00 5.25,235.00"/>
        <lane id="rl0_rl1_1" index="1" disallow="pedestrian" speed="22.22" length="95.00" width="3.50" shape="1.75,140.00 1.75,235.00"/>
    </edge>
    <edge id="rl1_g01" from="rl1" to="g01" priority="3">
        <lane id="rl1_g01_0" index="0" allow="pedestrian" speed="13.89" length="127.00" width="2.00" shape="13.00,242.00 140.00,242.00"/>
        <lane id="rl1_g01_1" index="1" disallow="pedestrian" speed="13.89" length="127.00" width="3.50" shape="13.00,244.75 140.00,244.75"/>
        <lane id="rl1_g01_2" index="2" disallow="pedestrian" speed="13.89" length="127.00" width="3.50" shape="13.00,248.25 140.00,248.25"/>
    </edge>
    <edge id="rl1_rl0" from="rl1" to="rl0" priority="4">
        <lane id="rl1_rl0_0" index="0" disallow="pedestrian" speed="22.22" length="95.00" width="3.50" shape="-5.25,235.00 -5.25,140.00"/>
        <lane id="rl1_rl0_1" index="1" disallow="pedestrian" speed="22.22" length="95.00" width="3.50" shape="-1.75,235.00 -1.75,140.00"/>
    </edge>
    <edge id="rl1_rl2" from="rl1" to="rl2" priority="4">
        <lane id="rl1_rl2_0" index="0" disallow="pedestrian" speed="22.22" length="95.00" width="3.50" shape="5.25,265.00 5.25,360.00"/>
        <lane id="rl1_rl2_1" index="1" disallow="pedestrian" speed="22.22" length="95.00" width="3.50" shape="1.75,265.00 1.75,360.00"/>
    </edge>
    <edge id="rl2_g02" from="rl2" to="g02" priority="3">
        <lane id="rl2_g02_0" index="0" allow="pedestrian" speed="13.89" length="127.00" width="2.00" shape="13.00,367.00 140.00,367.00"/>
        <lane id="rl2_g02_1" index="1" disallow="pedestrian" speed="13.89" length="127.00" width="3.50" shape="13.00,369.75 140.00,369.75"/>
        <lane id="rl2_g02_2" index="2" disallow="pedestrian" speed="13.89" length="127.00" width="3.50" shape="13.00,373.25 140.00,373.25"/>
    </edge>
    <edge id="rl2_rl1" from="rl2" to="rl1" priority="4">
        <lane id="rl2_rl1_0" index="0" disallow="pedestrian" speed="22.22" length="95.00" width="3.50" shape="-5.25,360.00 -5.25,265.00"/>
        <lane id="rl2_rl1_1" index="1" disallow="pedestrian" speed="22.22" length="95.00" width="3.50" shape="-1.75,360.00 -1.75,265.00"/>
    </edge>
    <edge id="rl2_rt0" from="rl2" to="rt0" priority="4" shape="0.00,375.00 0.00,460.00 0.49,466.26 1.96,472.36 4.36,478.16 7.64,483.51 11.72,488.28 16.49,492.36 21.84,495.64 27.64,498.04 33.74,499.51 40.00,500.00 155.00,500.00">
        <lane id="rl2_rt0_0" index="0" disallow="pedestrian" speed="22.22" length="227.26" width="3.50" shape="5.25,390.00 5.25,459.79 5.69,465.44 6.97,470.73 9.05,475.77 11.90,480.41 15.44,484.56 19.59,488.10 24.23,490.95 29.27,493.03 34.56,494.31 40.21,494.75 140.00,494.75"/>
        <lane id="rl2_rt0_1" index="1" disallow="pedestrian" speed="22.22" length="227.26" width="3.50" shape="1.75,390.00 1.75,459.93 2.22,465.99 3.63,471.82 5.92,477.36 9.06,482.48 12.96,487.04 17.52,490.94 22.64,494.08 28.18,496.37 34.01,497.78 40.07,498.25 140.00,498.25"/>
    </edge>
    <edge id="rr0_g20" from="rr0" to="g20" priority="3">
        <lane id="rr0_g20_0" index="0" allow="pedestrian" speed="13.89" length="127.00" width="2.00" shape="607.00,133.00 480.00,133.00"/>
        <lane id="rr0_g20_1" index="1" disallow="pedestrian" speed="13.89" length="127.00" width="3.50" shape="607.00,130.25 480.00,130.25"/>
        <lane id="rr0_g20_2" index="2" disallow="pedestrian" speed="13.89" length="127.00" width="3.50" shape="607.00,126.75 480.00,126.75"/>
    </edge>
    <edge id="rr0_rb2" from="rr0" to="rb2" priority="4" shape="620.00,125.00 620.00,40.00 619.39,33.05 617.59,26.32 614.64,20.00 610.64,14.29 605.71,9.36 600.00,5.36 593.68,2.41 586.95,0.61 580.00,0.00 465.00,0.00">
        <lane id="rr0_rb2_0" index="0" disallow="pedestrian" speed="22.22" length="227.24" width="3.50" shape="614.75,110.00 614.75,40.23 614.20,33.96 612.64,28.12 610.08,22.64 606.60,17.68 602.32,13.40 597.36,9.92 591.88,7.36 586.04,5.80 579.77,5.25 480.00,5.25"/>
        <lane id="rr0_rb2_1" index="1" disallow="pedestrian" speed="22.22" length="227.24" width="3.50" shape="618.25,110.00 618.25,40.08 617.66,33.35 615.94,26.92 613.12,20.88 609.29,15.42 604.58,10.71 599.12,6.88 593.08,4.06 586.65,2.34 579.92,1.75 480.00,1.75"/>
    </edge>
    <edge id="rr0_rr1" from="rr0" to="rr1" priority="4">
        <lane id="rr0_rr1_0" index="0" disallow="pedestrian" speed="22.22" length="95.00" width="3.50" shape="625.25,140.00 625.25,235.00"/>
        <lane id="rr0_rr1_1" index="1" disallow="pedestrian" speed="22.22" length="95.00" width="3.50" shape="621.75,140.00 621.75,235.00"/>
    </edge>
    <edge id="rr1_g21" from="rr1" to="g21" priority="3">
        <lane id="rr1_g21_0" index="0" allow="pedestrian" speed="13.89" length="127.00" width="2.00" shape="607.00,258.00 480.00,258.00"/>
        <lane id="rr1_g21_1" index="1" disallow="pedestrian" speed="13.89" length="127.00" width="3.50" shape="607.00,255.25 480.00,255.25"/>
        <lane id="rr1_g21_2" index="2" disallow="pedestrian" speed="13.89" length="127.00" width="3.50" shape="607.00,251.75 480.00,251.75"/>
    </edge>
    <edge id="rr1_rr0" from="rr1" to="rr0" priority="4">
        <lane id="rr1_rr0_0" index="0" disallow="pedestrian" speed="22.22" length="95.00" width="3.50" shape="614.75,235.00 614.75,140.00"/>
        <lane id="rr1_rr0_1" index="1" disallow="pedestrian" speed="22.22" length="95.00" width="3.50" shape="618.25,235.00 618.25,140.00"/>
    </edge>
    <edge id="rr1_rr2" from="rr1" to="rr2" priority="4">
        <lane id="rr1_rr2_0" index="0" disallow="pedestrian" speed="22.22" length="95.00" width="3.50" shape="625.25,265.00 625.25,360.00"/>
        <lane id="rr1_rr2_1" index="1" disallow="pedestrian" speed="22.22" length="95.00" width="3.50" shape="621.75,265.00 621.75,360.00"/>
    </edge>
    <edge id="rr2_g22" from="rr2" to="g22" priority="3">
        <lane id="rr2_g22_0" index="0" allow="pedestrian" speed="13.89" length="127.00" width="2.00" shape="607.00,383.00 480.00,383.00"/>
        <lane id="rr2_g22_1" index="1" disallow="pedestrian" speed="13.89" length="127.00" width="3.50" shape="607.00,380.25 480.00,380.25"/>
        <lane id="rr2_g22_2" index="2" disallow="pedestrian" speed="13.89" length="127.00" width="3.50" shape="607.00,376.75 480.00,376.75"/>
    </edge>
    <edge id="rr2_rr1" from="rr2" to="rr1" priority="4">
        <lane id="rr2_rr1_0" index="0" disallow="pedestrian" speed="22.22" length="95.00" width="3.50" shape="614.75,360.00 614.75,265.00"/>
        <lane id="rr2_rr1_1" index="1" disallow="pedestrian" speed="22.22" length="95.00" width="3.50" shape="618.25,360.00 618.25,265.00"/>
    </edge>
    <edge id="rr2_rt2" from="rr2" to="rt2" priority="4" shape="620.00,375.00 620.00,460.00 619.39,466.95 617.59,473.68 614.64,480.00 610.64,485.71 605.71,490.64 600.00,494.64 593.68,497.59 586.95,499.39 580.00,500.00 465.00,500.00">
        <lane id="rr2_rt2_0" index="0" disallow="pedestrian" speed="22.22" length="238.26" width="3.50" shape="625.25,390.00 625.25,460.23 624.58,467.86 622.54,475.48 619.20,482.64 614.68,489.10 609.10,494.68 602.64,499.20 595.48,502.54 587.86,504.58 580.23,505.25 480.00,505.25"/>
        <lane id="rr2_rt2_1" index="1" disallow="pedestrian" speed="22.22" length="238.26" width="3.50" shape="621.75,390.00 621.75,460.08 621.12,467.25 619.24,474.28 616.16,480.88 611.99,486.84 606.84,491.99 600.88,496.16 594.28,499.24 587.25,501.12 580.08,501.75 480.00,501.75"/>
    </edge>
    <edge id="rt0_g02" from="rt0" to="g02" priority="3">
        <lane id="rt0_g02_0" index="0" allow="pedestrian" speed="13.89" length="97.00" width="2.00" shape="147.00,487.00 147.00,390.00"/>
        <lane id="rt0_g02_1" index="1" disallow="pedestrian" speed="13.89" length="97.00" width="3.50" shape="149.75,487.00 149.75,390.00"/>
        <lane id="rt0_g02_2" index="2" disallow="pedestrian" speed="13.89" length="97.00" width="3.50" shape="153.25,487.00 153.25,390.00"/>
    </edge>
    <edge id="rt0_rl2" from="rt0" to="rl2" priority="4" shape="155.00,500.00 40.00,500.00 33.74,499.51 27.64,498.04 21.84,495.64 16.49,492.36 11.72,488.28 7.64,483.51 4.36,478.16 1.96,472.36 0.49,466.26 0.00,460.00 0.00,375.00">
        <lane id="rt0_rl2_0" index="0" disallow="pedestrian" speed="22.22" length="238.27" width="3.50" shape="140.00,505.25 39.79,505.25 32.92,504.71 26.01,503.05 19.45,500.33 13.39,496.62 8.00,492.00 3.38,486.61 -0.33,480.55 -3.05,473.99 -4.71,467.08 -5.25,460.21 -5.25,390.00"/>
        <lane id="rt0_rl2_1" index="1" disallow="pedestrian" speed="22.22" length="238.27" width="3.50" shape="140.00,501.75 39.93,501.75 33.47,501.24 27.10,499.71 21.04,497.20 15.46,493.78 10.48,489.52 6.22,484.54 2.80,478.96 0.29,472.90 -1.24,466.53 -1.75,460.07 -1.75,390.00"/>
    </edge>
    <edge id="rt0_rt1" from="rt0" to="rt1" priority="4">
        <lane id="rt0_rt1_0" index="0" disallow="pedestrian" speed="22.22" length="125.00" width="3.50" shape="170.00,494.75 295.00,494.75"/>
        <lane id="rt0_rt1_1" index="1" disallow="pedestrian" speed="22.22" length="125.00" width="3.50" shape="170.00,498.25 295.00,498.25"/>
    </edge>
    <edge id="rt1_g12" from="rt1" to="g12" priority="3">
        <lane id="rt1_g12_0" index="0" allow="pedestrian" speed="13.89" length="97.00" width="2.00" shape="302.00,487.00 302.00,390.00"/>
        <lane id="rt1_g12_1" index="1" disallow="pedestrian" speed="13.89" length="97.00" width="3.50" shape="304.75,487.00 304.75,390.00"/>
        <lane id="rt1_g12_2" index="2" disallow="pedestrian" speed="13.89" length="97.00" width="3.50" shape="308.25,487.00 308.25,390.00"/>
    </edge>
    <edge id="rt1_rt0" from="rt1" to="rt0" priority="4">
        <lane id="rt1_rt0_0" index="0" disallow="pedestrian" speed="22.22" length="125.00" width="3.50" shape="295.00,505.25 170.00,505.25"/>
        <lane id="rt1_rt0_1" index="1" disallow="pedestrian" speed="22.22" length="125.00" width="3.50" shape="295.00,501.75 170.00,501.75"/>
    </edge>
    <edge id="rt1_rt2" from="rt1" to="rt2" priority="4">
        <lane id="rt1_rt2_0" index="0" disallow="pedestrian" speed="22.22" length="125.00" width="3.50" shape="325.00,494.75 450.00,494.75"/>
        <lane id="rt1_rt2_1" index="1" disallow="pedestrian" speed="22.22" length="125.00" width="3.50" shape="325.00,498.25 450.00,498.25"/>
    </edge>
    <edge id="rt2_g22" from="rt2" to="g22" priority="3">
        <lane id="rt2_g22_0" index="0" allow="pedestrian" speed="13.89" length="97.00" width="2.00" shape="457.00,487.00 457.00,390.00"/>
        <lane id="rt2_g22_1" index="1" disallow="pedestrian" speed="13.89" length="97.00" width="3.50" shape="459.75,487.00 459.75,390.00"/>
        <lane id="rt2_g22_2" index="2" disallow="pedestrian" speed="13.89" length="97.00" width="3.50" shape="463.25,487.00 463.25,390.00"/>
    </edge>
    <edge id="rt2_rr2" from="rt2" to="rr2" priority="4" shape="465.00,500.00 580.00,500.00 586.95,499.39 593.68,497.59 600.00,494.64 605.71,490.64 610.64,485.71 614.64,480.00 617.59,473.68 619.39,466.95 620.00,460.00 620.00,375.00">
        <lane id="rt2_rr2_0" index="0" disallow="pedestrian" speed="22.22" length="227.24" width="3.50" shape="480.00,494.75 579.77,494.75 586.04,494.20 591.88,492.64 597.36,490.08 602.32,486.60 606.60,482.32 610.08,477.36 612.64,471.88 614.20,466.04 614.75,459.77 614.75,390.00"/>
        <lane id="rt2_rr2_1" index="1" disallow="pedestrian" speed="22.22" length="227.24" width="3.50" shape="480.00,498.25 579.92,498.25 586.65,497.66 593.08,495.94 599.12,493.12 604.58,489.29 609.29,484.58 613.12,479.12 615.94,473.08 617.66,466.65 618.25,459.92 618.25,390.00"/>
    </edge>
    <edge id="rt2_rt1" from="rt2" to="rt1" priority="4">
        <lane id="rt2_rt1_0" index="0" disallow="pedestrian" speed="22.22" length="125.00" width="3.50" shape="450.00,505.25 325.00,505.25"/>
        <lane id="rt2_rt1_1" index="1" disallow="pedestrian" speed="22.22" length="125.00" width="3.50" shape="450.00,501.75 325.00,501.75"/>
    </edge>

    <tlLogic id="g00" type="static" programID="0" offset="0">
        <phase duration="37" state="gGGgrrrrgGGgrrrrrGrG"/>
        <phase duration="5"  state="gGGgrrrrgGGgrrrrrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrrrrrr"/>
        <phase duration="37" state="rrrrgGGgrrrrgGGgGrGr"/>
        <phase duration="5"  state="rrrrgGGgrrrrgGGgrrrr"/>
        <phase duration="3"  state="rrrryyyyrrrryyyyrrrr"/>
    </tlLogic>
    <tlLogic id="g01" type="static" programID="0" offset="0">
        <phase duration="37" state="gGGgrrrrgGGgrrrrrGrG"/>
        <phase duration="5"  state="gGGgrrrrgGGgrrrrrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrrrrrr"/>
        <phase duration="37" state="rrrrgGGgrrrrgGGgGrGr"/>
        <phase duration="5"  state="rrrrgGGgrrrrgGGgrrrr"/>
        <phase duration="3"  state="rrrryyyyrrrryyyyrrrr"/>
    </tlLogic>
    <tlLogic id="g02" type="static" programID="0" offset="0">
        <phase duration="37" state="gGGgrrrrgGGgrrrrrGrG"/>
        <phase duration="5"  state="gGGgrrrrgGGgrrrrrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrrrrrr"/>
        <phase duration="37" state="rrrrgGGgrrrrgGGgGrGr"/>
        <phase duration="5"  state="rrrrgGGgrrrrgGGgrrrr"/>
        <phase duration="3"  state="rrrryyyyrrrryyyyrrrr"/>
    </tlLogic>
    <tlLogic id="g10" type="static" programID="0" offset="0">
        <phase duration="37" state="gGGgrrrrgGGgrrrrrGrG"/>
        <phase duration="5"  state="gGGgrrrrgGGgrrrrrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrrrrrr"/>
        <phase duration="37" state="rrrrgGGgrrrrgGGgGrGr"/>
        <phase duration="5"  state="rrrrgGGgrrrrgGGgrrrr"/>
        <phase duration="3"  state="rrrryyyyrrrryyyyrrrr"/>
    </tlLogic>
    <tlLogic id="g11" type="static" programID="0" offset="0">
        <phase duration="37" state="gGGgrrrrgGGgrrrrrGrG"/>
        <phase duration="5"  state="gGGgrrrrgGGgrrrrrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrrrrrr"/>
        <phase duration="37" state="rrrrgGGgrrrrgGGgGrGr"/>
        <phase duration="5"  state="rrrrgGGgrrrrgGGgrrrr"/>
        <phase duration="3"  state="rrrryyyyrrrryyyyrrrr"/>
    </tlLogic>
    <tlLogic id="g12" type="static" programID="0" offset="0">
        <phase duration="37" state="gGGgrrrrgGGgrrrrrGrG"/>
        <phase duration="5"  state="gGGgrrrrgGGgrrrrrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrrrrrr"/>
        <phase duration="37" state="rrrrgGGgrrrrgGGgGrGr"/>
        <phase duration="5"  state="rrrrgGGgrrrrgGGgrrrr"/>
        <phase duration="3"  state="rrrryyyyrrrryyyyrrrr"/>
    </tlLogic>
    <tlLogic id="g20" type="static" programID="0" offset="0">
        <phase duration="37" state="gGGgrrrrgGGgrrrrrGrG"/>
        <phase duration="5"  state="gGGgrrrrgGGgrrrrrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrrrrrr"/>
        <phase duration="37" state="rrrrgGGgrrrrgGGgGrGr"/>
        <phase duration="5"  state="rrrrgGGgrrrrgGGgrrrr"/>
        <phase duration="3"  state="rrrryyyyrrrryyyyrrrr"/>
    </tlLogic>
    <tlLogic id="g21" type="static" programID="0" offset="0">
        <phase duration="37" state="gGGgrrrrgGGgrrrrrGrG"/>
        <phase duration="5"  state="gGGgrrrrgGGgrrrrrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrrrrrr"/>
        <phase duration="37" state="rrrrgGGgrrrrgGGgGrGr"/>
        <phase duration="5"  state="rrrrgGGgrrrrgGGgrrrr"/>
        <phase duration="3"  state="rrrryyyyrrrryyyyrrrr"/>
    </tlLogic>
    <tlLogic id="g22" type="static" programID="0" offset="0">
        <phase duration="37" state="gGGgrrrrgGGgrrrrrGrG"/>
        <phase duration="5"  state="gGGgrrrrgGGgrrrrrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrrrrrr"/>
        <phase duration="37" state="rrrrgGGgrrrrgGGgGrGr"/>
        <phase duration="5"  state="rrrrgGGgrrrrgGGgrrrr"/>
        <phase duration="3"  state="rrrryyyyrrrryyyyrrrr"/>
    </tlLogic>
    <tlLogic id="rb1" type="static" programID="0" offset="0">
        <phase duration="35" state="rrrgGGGGgG"/>
        <phase duration="5"  state="rrrgGGGGgr"/>
        <phase duration="5"  state="rrryyyyyyr"/>
        <phase duration="40" state="GGGrrrrrrr"/>
        <phase duration="5"  state="yyyrrrrrrr"/>
    </tlLogic>
    <tlLogic id="rl1" type="static" programID="0" offset="0">
        <phase duration="35" state="GGgrrrgGGG"/>
        <phase duration="5"  state="GGgrrrgGGr"/>
        <phase duration="5"  state="yyyrrryyyr"/>
        <phase duration="40" state="rrrGGGrrrr"/>
        <phase duration="5"  state="rrryyyrrrr"/>
    </tlLogic>
    <tlLogic id="rr1" type="static" programID="0" offset="0">
        <phase duration="35" state="gGGGGgrrrG"/>
        <phase duration="5"  state="gGGGGgrrrr"/>
        <phase duration="5"  state="yyyyyyrrrr"/>
        <phase duration="40" state="rrrrrrGGGr"/>
        <phase duration="5"  state="rrrrrryyyr"/>
    </tlLogic>
    <tlLogic id="rt1" type="static" programID="0" offset="0">
        <phase duration="35" state="GGgrrrgGGG"/>
        <phase duration="5"  state="GGgrrrgGGr"/>
        <phase duration="5"  state="yyyrrryyyr"/>
        <phase duration="40" state="rrrGGGrrrr"/>
        <phase duration="5"  state="rrryyyrrrr"/>
    </tlLogic>

    <junction id="g00" type="traffic_light" x="155.00" y="125.00" incLanes="g01_g00_0 g01_g00_1 g01_g00_2 g10_g00_0 g10_g00_1 g10_g00_2 rb0_g00_0 rb0_g00_1 rb0_g00_2 rl0_g00_0 rl0_g00_1 rl0_g00_2 :g00_w1_0 :g00_w2_0 :g00_w3_0 :g00_w0_0" intLanes=":g00_16_0 :g00_1_0 :g00_1_1 :g00_17_0 :g00_18_0 :g00_5_0 :g00_5_1 :g00_19_0 :g00_20_0 :g00_9_0 :g00_9_1 :g00_21_0 :g00_22_0 :g00_13_0 :g00_13_1 :g00_23_0 :g00_c0_0 :g00_c1_0 :g00_c2_0 :g00_c3_0" shape="146.00,140.00 164.00,140.00 164.67,136.67 165.50,135.50 166.67,134.67 168.17,134.17 170.00,134.00 170.00,116.00 166.67,115.33 165.50,114.50 164.67,113.33 164.17,111.83 164.00,110.00 146.00,110.00 145.33,113.33 144.50,114.50 143.33,115.33 141.83,115.83 140.00,116.00 140.00,134.00 143.33,134.67 144.50,135.50 145.33,136.67 145.83,138.17" radius="6.00">
        <request index="0"  response="10010000000000000000" foes="10010000000001100000" cont="1"/>
        <request index="1"  response="01011001000000000000" foes="01011111100011100000" cont="0"/>
        <request index="2"  response="01011000000010000000" foes="01011111100011100000" cont="0"/>
        <request index="3"  response="00111000011010000000" foes="00111110011011100000" cont="1"/>
        <request index="4"  response="00110000011000000000" foes="00110000011000000000" cont="1"/>
        <request index="5"  response="10100000111000001111" foes="10101000111000001111" cont="0"/>
        <request index="6"  response="10100000111000001111" foes="10101000111000001111" cont="0"/>
        <request index="7"  response="01100110111000001110" foes="01100110111000001110" cont="1"/>
        <request index="8"  response="01100000000000000000" foes="01100110000000000000" cont="1"/>
        <request index="9"  response="01010000000010010000" foes="01011110000011111000" cont="0"/>
        <request index="10" response="01011000000010000000" foes="01011110000011111000" cont="0"/>
        <request index="11" response="11001000000010000110" foes="11001110000011100110" cont="1"/>
        <request index="12" response="11000000000000000110" foes="11000000000000000110" cont="1"/>
        <request index="13" response="10100000111100001110" foes="10100000111110001110" cont="0"/>
        <request index="14" response="10100000111100001110" foes="10100000111110001110" cont="0"/>
        <request index="15" response="10010000111001101110" foes="10010000111001101110" cont="1"/>
        <request index="16" response="00000000000000000000" foes="00001000011000011111" cont="0"/>
        <request index="17" response="00000000000000000000" foes="00000110000111111000" cont="0"/>
        <request index="18" response="00000000000000000000" foes="00000001111110000110" cont="0"/>
        <request index="19" response="00000000000000000000" foes="00001111100001100001" cont="0"/>
    </junction>
    <junction id="g01" type="traffic_light" x="155.00" y="250.00" incLanes="g02_g01_0 g02_g01_1 g02_g01_2 m1a_g01_0 m1a_g01_1 m1a_g01_2 g00_g01_0 g00_g01_1 g00_g01_2 rl1_g01_0 rl1_g01_1 rl1_g01_2 :g01_w1_0 :g01_w2_0 :g01_w3_0 :g01_w0_0" intLanes=":g01_16_0 :g01_1_0 :g01_1_1 :g01_17_0 :g01_18_0 :g01_5_0 :g01_5_1 :g01_19_0 :g01_20_0 :g01_9_0 :g01_9_1 :g01_21_0 :g01_22_0 :g01_13_0 :g01_13_1 :g01_23_0 :g01_c0_0 :g01_c1_0 :g01_c2_0 :g01_c3_0" shape="146.00,265.00 164.00,265.00 164.67,261.67 165.50,260.50 166.67,259.67 168.17,259.17 170.00,259.00 170.00,241.00 166.67,240.33 165.50,239.50 164.67,238.33 164.17,236.83 164.00,235.00 146.00,235.00 145.33,238.33 144.50,239.50 143.33,240.33 141.83,240.83 140.00,241.00 140.00,259.00 143.33,259.67 144.50,260.50 145.33,261.67 145.83,263.17" radius="6.00">
        <request index="0"  response="10010000000000000000" foes="10010000000001100000" cont="1"/>
        <request index="1"  response="01011001000000000000" foes="01011111100011100000" cont="0"/>
        <request index="2"  response="01011000000010000000" foes="01011111100011100000" cont="0"/>
        <request index="3"  response="00111000011010000000" foes="00111110011011100000" cont="1"/>
        <request index="4"  response="00110000011000000000" foes="00110000011000000000" cont="1"/>
        <request index="5"  response="10100000111000001111" foes="10101000111000001111" cont="0"/>
        <request index="6"  response="10100000111000001111" foes="10101000111000001111" cont="0"/>
        <request index="7"  response="01100110111000001110" foes="01100110111000001110" cont="1"/>
        <request index="8"  response="01100000000000000000" foes="01100110000000000000" cont="1"/>
        <request index="9"  response="01010000000010010000" foes="01011110000011111000" cont="0"/>
        <request index="10" response="01011000000010000000" foes="01011110000011111000" cont="0"/>
        <request index="11" response="11001000000010000110" foes="11001110000011100110" cont="1"/>
        <request index="12" response="11000000000000000110" foes="11000000000000000110" cont="1"/>
        <request index="13" response="10100000111100001110" foes="10100000111110001110" cont="0"/>
        <request index="14" response="10100000111100001110" foes="10100000111110001110" cont="0"/>
        <request index="15" response="10010000111001101110" foes="10010000111001101110" cont="1"/>
        <request index="16" response="00000000000000000000" foes="00001000011000011111" cont="0"/>
        <request index="17" response="00000000000000000000" foes="00000110000111111000" cont="0"/>
        <request index="18" response="00000000000000000000" foes="00000001111110000110" cont="0"/>
        <request index="19" response="00000000000000000000" foes="00001111100001100001" cont="0"/>
    </junction>
    <junction id="g02" type="traffic_light" x="155.00" y="375.00" incLanes="rt0_g02_0 rt0_g02_1 rt0_g02_2 m1b_g02_0 m1b_g02_1 m1b_g02_2 g01_g02_0 g01_g02_1 g01_g02_2 rl2_g02_0 rl2_g02_1 rl2_g02_2 :g02_w1_0 :g02_w2_0 :g02_w3_0 :g02_w0_0" intLanes=":g02_16_0 :g02_1_0 :g02_1_1 :g02_17_0 :g02_18_0 :g02_5_0 :g02_5_1 :g02_19_0 :g02_20_0 :g02_9_0 :g02_9_1 :g02_21_0 :g02_22_0 :g02_13_0 :g02_13_1 :g02_23_0 :g02_c0_0 :g02_c1_0 :g02_c2_0 :g02_c3_0" shape="146.00,390.00 164.00,390.00 164.67,386.67 165.50,385.50 166.67,384.67 168.17,384.17 170.00,384.00 170.00,366.00 166.67,365.33 165.50,364.50 164.67,363.33 164.17,361.83 164.00,360.00 146.00,360.00 145.33,363.33 144.50,364.50 143.33,365.33 141.83,365.83 140.00,366.00 140.00,384.00 143.33,384.67 144.50,385.50 145.33,386.67 145.83,388.17" radius="6.00">
        <request index="0"  response="10010000000000000000" foes="10010000000001100000" cont="1"/>
        <request index="1"  response="01011001000000000000" foes="01011111100011100000" cont="0"/>
        <request index="2"  response="01011000000010000000" foes="01011111100011100000" cont="0"/>
        <request index="3"  response="00111000011010000000" foes="00111110011011100000" cont="1"/>
        <request index="4"  response="00110000011000000000" foes="00110000011000000000" cont="1"/>
        <request index="5"  response="10100000111000001111" foes="10101000111000001111" cont="0"/>
        <request index="6"  response="10100000111000001111" foes="10101000111000001111" cont="0"/>
        <request index="7"  response="01100110111000001110" foes="01100110111000001110" cont="1"/>
        <request index="8"  response="01100000000000000000" foes="01100110000000000000" cont="1"/>
        <request index="9"  response="01010000000010010000" foes="01011110000011111000" cont="0"/>
        <request index="10" response="01011000000010000000" foes="01011110000011111000" cont="0"/>
        <request index="11" response="11001000000010000110" foes="11001110000011100110" cont="1"/>
        <request index="12" response="11000000000000000110" foes="11000000000000000110" cont="1"/>
        <request index="13" response="10100000111100001110" foes="10100000111110001110" cont="0"/>
        <request index="14" response="10100000111100001110" foes="10100000111110001110" cont="0"/>
        <request index="15" response="10010000111001101110" foes="10010000111001101110" cont="1"/>
        <request index="16" response="00000000000000000000" foes="00001000011000011111" cont="0"/>
        <request index="17" response="00000000000000000000" foes="00000110000111111000" cont="0"/>
        <request index="18" response="00000000000000000000" foes="00000001111110000110" cont="0"/>
        <request index="19" response="00000000000000000000" foes="00001111100001100001" cont="0"/>
    </junction>
    <junction id="g10" type="traffic_light" x="310.00" y="125.00" incLanes="m2a_g10_0 m2a_g10_1 m2a_g10_2 m3b_g10_0 m3b_g10_1 m3b_g10_2 rb1_g10_0 rb1_g10_1 rb1_g10_2 g00_g10_0 g00_g10_1 g00_g10_2 :g10_w1_0 :g10_w2_0 :g10_w3_0 :g10_w0_0" intLanes=":g10_16_0 :g10_1_0 :g10_1_1 :g10_17_0 :g10_18_0 :g10_5_0 :g10_5_1 :g10_19_0 :g10_20_0 :g10_9_0 :g10_9_1 :g10_21_0 :g10_22_0 :g10_13_0 :g10_13_1 :g10_23_0 :g10_c0_0 :g10_c1_0 :g10_c2_0 :g10_c3_0" shape="301.00,140.00 319.00,140.00 319.67,136.67 320.50,135.50 321.67,134.67 323.17,134.17 325.00,134.00 325.00,116.00 321.67,115.33 320.50,114.50 319.67,113.33 319.17,111.83 319.00,110.00 301.00,110.00 300.33,113.33 299.50,114.50 298.33,115.33 296.83,115.83 295.00,116.00 295.00,134.00 298.33,134.67 299.50,135.50 300.33,136.67 300.83,138.17" radius="6.00">
        <request index="0"  response="10010000000000000000" foes="10010000000001100000" cont="1"/>
        <request index="1"  response="01011001000000000000" foes="01011111100011100000" cont="0"/>
        <request index="2"  response="01011000000010000000" foes="01011111100011100000" cont="0"/>
        <request index="3"  response="00111000011010000000" foes="00111110011011100000" cont="1"/>
        <request index="4"  response="00110000011000000000" foes="00110000011000000000" cont="1"/>
        <request index="5"  response="10100000111000001111" foes="10101000111000001111" cont="0"/>
        <request index="6"  response="10100000111000001111" foes="10101000111000001111" cont="0"/>
        <request index="7"  response="01100110111000001110" foes="01100110111000001110" cont="1"/>
        <request index="8"  response="01100000000000000000" foes="01100110000000000000" cont="1"/>
        <request index="9"  response="01010000000010010000" foes="01011110000011111000" cont="0"/>
        <request index="10" response="01011000000010000000" foes="01011110000011111000" cont="0"/>
        <request index="11" response="11001000000010000110" foes="11001110000011100110" cont="1"/>
        <request index="12" response="11000000000000000110" foes="11000000000000000110" cont="1"/>
        <request index="13" response="10100000111100001110" foes="10100000111110001110" cont="0"/>
        <request index="14" response="10100000111100001110" foes="10100000111110001110" cont="0"/>
        <request index="15" response="10010000111001101110" foes="10010000111001101110" cont="1"/>
        <request index="16" response="00000000000000000000" foes="00001000011000011111" cont="0"/>
        <request index="17" response="00000000000000000000" foes="00000110000111111000" cont="0"/>
        <request index="18" response="00000000000000000000" foes="00000001111110000110" cont="0"/>
        <request index="19" response="00000000000000000000" foes="00001111100001100001" cont="0"/>
    </junction>
    <junction id="g11" type="traffic_light" x="310.00" y="250.00" incLanes="g12_g11_0 g12_g11_1 g12_g11_2 g21_g11_0 g21_g11_1 g21_g11_2 m2a_g11_0 m2a_g11_1 m2a_g11_2 m1a_g11_0 m1a_g11_1 m1a_g11_2 :g11_w1_0 :g11_w2_0 :g11_w3_0 :g11_w0_0" intLanes=":g11_16_0 :g11_1_0 :g11_1_1 :g11_17_0 :g11_18_0 :g11_5_0 :g11_5_1 :g11_19_0 :g11_20_0 :g11_9_0 :g11_9_1 :g11_21_0 :g11_22_0 :g11_13_0 :g11_13_1 :g11_23_0 :g11_c0_0 :g11_c1_0 :g11_c2_0 :g11_c3_0" shape="301.00,265.00 319.00,265.00 319.67,261.67 320.50,260.50 321.67,259.67 323.17,259.17 325.00,259.00 325.00,241.00 321.67,240.33 320.50,239.50 319.67,238.33 319.17,236.83 319.00,235.00 301.00,235.00 300.33,238.33 299.50,239.50 298.33,240.33 296.83,240.83 295.00,241.00 295.00,259.00 298.33,259.67 299.50,260.50 300.33,261.67 300.83,263.17" radius="6.00">
        <request index="0"  response="10010000000000000000" foes="10010000000001100000" cont="1"/>
        <request index="1"  response="01011001000000000000" foes="01011111100011100000" cont="0"/>
        <request index="2"  response="01011000000010000000" foes="01011111100011100000" cont="0"/>
        <request index="3"  response="00111000011010000000" foes="00111110011011100000" cont="1"/>
        <request index="4"  response="00110000011000000000" foes="00110000011000000000" cont="1"/>
        <request index="5"  response="10100000111000001111" foes="10101000111000001111" cont="0"/>
        <request index="6"  response="10100000111000001111" foes="10101000111000001111" cont="0"/>
        <request index="7"  response="01100110111000001110" foes="01100110111000001110" cont="1"/>
        <request index="8"  response="01100000000000000000" foes="01100110000000000000" cont="1"/>
        <request index="9"  response="01010000000010010000" foes="01011110000011111000" cont="0"/>
        <request index="10" response="01011000000010000000" foes="01011110000011111000" cont="0"/>
        <request index="11" response="11001000000010000110" foes="11001110000011100110" cont="1"/>
        <request index="12" response="11000000000000000110" foes="11000000000000000110" cont="1"/>
        <request index="13" response="10100000111100001110" foes="10100000111110001110" cont="0"/>
        <request index="14" response="10100000111100001110" foes="10100000111110001110" cont="0"/>
        <request index="15" response="10010000111001101110" foes="10010000111001101110" cont="1"/>
        <request index="16" response="00000000000000000000" foes="00001000011000011111" cont="0"/>
        <request index="17" response="00000000000000000000" foes="00000110000111111000" cont="0"/>
        <request index="18" response="00000000000000000000" foes="00000001111110000110" cont="0"/>
        <request index="19" response="00000000000000000000" foes="00001111100001100001" cont="0"/>
    </junction>
    <junction id="g12" type="traffic_light" x="310.00" y="375.00" incLanes="rt1_g12_0 rt1_g12_1 rt1_g12_2 g22_g12_0 g22_g12_1 g22_g12_2 g11_g12_0 g11_g12_1 g11_g12_2 m1b_g12_0 m1b_g12_1 m1b_g12_2 :g12_w1_0 :g12_w2_0 :g12_w3_0 :g12_w0_0" intLanes=":g12_16_0 :g12_1_0 :g12_1_1 :g12_17_0 :g12_18_0 :g12_5_0 :g12_5_1 :g12_19_0 :g12_20_0 :g12_9_0 :g12_9_1 :g12_21_0 :g12_22_0 :g12_13_0 :g12_13_1 :g12_23_0 :g12_c0_0 :g12_c1_0 :g12_c2_0 :g12_c3_0" shape="301.00,390.00 319.00,390.00 319.67,386.67 320.50,385.50 321.67,384.67 323.17,384.17 325.00,384.00 325.00,366.00 321.67,365.33 320.50,364.50 319.67,363.33 319.17,361.83 319.00,360.00 301.00,360.00 300.33,363.33 299.50,364.50 298.33,365.33 296.83,365.83 295.00,366.00 295.00,384.00 298.33,384.67 299.50,385.50 300.33,386.67 300.83,388.17" radius="6.00">
        <request index="0"  response="10010000000000000000" foes="10010000000001100000" cont="1"/>
        <request index="1"  response="01011001000000000000" foes="01011111100011100000" cont="0"/>
        <request index="2"  response="01011000000010000000" foes="01011111100011100000" cont="0"/>
        <request index="3"  response="00111000011010000000" foes="00111110011011100000" cont="1"/>
        <request index="4"  response="00110000011000000000" foes="00110000011000000000" cont="1"/>
        <request index="5"  response="10100000111000001111" foes="10101000111000001111" cont="0"/>
        <request index="6"  response="10100000111000001111" foes="10101000111000001111" cont="0"/>
        <request index="7"  response="01100110111000001110" foes="01100110111000001110" cont="1"/>
        <request index="8"  response="01100000000000000000" foes="01100110000000000000" cont="1"/>
        <request index="9"  response="01010000000010010000" foes="01011110000011111000" cont="0"/>
        <request index="10" response="01011000000010000000" foes="01011110000011111000" cont="0"/>
        <request index="11" response="11001000000010000110" foes="11001110000011100110" cont="1"/>
        <request index="12" response="11000000000000000110" foes="11000000000000000110" cont="1"/>
        <request index="13" response="10100000111100001110" foes="10100000111110001110" cont="0"/>
        <request index="14" response="10100000111100001110" foes="10100000111110001110" cont="0"/>
        <request index="15" response="10010000111001101110" foes="10010000111001101110" cont="1"/>
        <request index="16" response="00000000000000000000" foes="00001000011000011111" cont="0"/>
        <request index="17" response="00000000000000000000" foes="00000110000111111000" cont="0"/>
        <request index="18" response="00000000000000000000" foes="00000001111110000110" cont="0"/>
        <request index="19" response="00000000000000000000" foes="00001111100001100001" cont="0"/>
    </junction>
    <junction id="g20" type="traffic_light" x="465.00" y="125.00" incLanes="m2b_g20_0 m2b_g20_1 m2b_g20_2 rr0_g20_0 rr0_g20_1 rr0_g20_2 rb2_g20_0 rb2_g20_1 rb2_g20_2 m3b_g20_0 m3b_g20_1 m3b_g20_2 :g20_w1_0 :g20_w2_0 :g20_w3_0 :g20_w0_0" intLanes=":g20_16_0 :g20_1_0 :g20_1_1 :g20_17_0 :g20_18_0 :g20_5_0 :g20_5_1 :g20_19_0 :g20_20_0 :g20_9_0 :g20_9_1 :g20_21_0 :g20_22_0 :g20_13_0 :g20_13_1 :g20_23_0 :g20_c0_0 :g20_c1_0 :g20_c2_0 :g20_c3_0" shape="456.00,140.00 474.00,140.00 474.67,136.67 475.50,135.50 476.67,134.67 478.17,134.17 480.00,134.00 480.00,116.00 476.67,115.33 475.50,114.50 474.67,113.33 474.17,111.83 474.00,110.00 456.00,110.00 455.33,113.33 454.50,114.50 453.33,115.33 451.83,115.83 450.00,116.00 450.00,134.00 453.33,134.67 454.50,135.50 455.33,136.67 455.83,138.17" radius="6.00">
        <request index="0"  response="10010000000000000000" foes="10010000000001100000" cont="1"/>
        <request index="1"  response="01011001000000000000" foes="01011111100011100000" cont="0"/>
        <request index="2"  response="01011000000010000000" foes="01011111100011100000" cont="0"/>
        <request index="3"  response="00111000011010000000" foes="00111110011011100000" cont="1"/>
        <request index="4"  response="00110000011000000000" foes="00110000011000000000" cont="1"/>
        <request index="5"  response="10100000111000001111" foes="10101000111000001111" cont="0"/>
        <request index="6"  response="10100000111000001111" foes="10101000111000001111" cont="0"/>
        <request index="7"  response="01100110111000001110" foes="01100110111000001110" cont="1"/>
        <request index="8"  response="01100000000000000000" foes="01100110000000000000" cont="1"/>
        <request index="9"  response="01010000000010010000" foes="01011110000011111000" cont="0"/>
        <request index="10" response="01011000000010000000" foes="01011110000011111000" cont="0"/>
        <request index="11" response="11001000000010000110" foes="11001110000011100110" cont="1"/>
        <request index="12" response="11000000000000000110" foes="11000000000000000110" cont="1"/>
        <request index="13" response="10100000111100001110" foes="10100000111110001110" cont="0"/>
        <request index="14" response="10100000111100001110" foes="10100000111110001110" cont="0"/>
        <request index="15" response="10010000111001101110" foes="10010000111001101110" cont="1"/>
        <request index="16" response="00000000000000000000" foes="00001000011000011111" cont="0"/>
        <request index="17" response="00000000000000000000" foes="00000110000111111000" cont="0"/>
        <request index="18" response="00000000000000000000" foes="00000001111110000110" cont="0"/>
        <request index="19" response="00000000000000000000" foes="00001111100001100001" cont="0"/>
    </junction>
    <junction id="g21" type="traffic_light" x="465.00" y="250.00" incLanes="g22_g21_0 g22_g21_1 g22_g21_2 rr1_g21_0 rr1_g21_1 rr1_g21_2 m2b_g21_0 m2b_g21_1 m2b_g21_2 g11_g21_0 g11_g21_1 g11_g21_2 :g21_w1_0 :g21_w2_0 :g21_w3_0 :g21_w0_0" intLanes=":g21_16_0 :g21_1_0 :g21_1_1 :g21_17_0 :g21_18_0 :g21_5_0 :g21_5_1 :g21_19_0 :g21_20_0 :g21_9_0 :g21_9_1 :g21_21_0 :g21_22_0 :g21_13_0 :g21_13_1 :g21_23_0 :g21_c0_0 :g21_c1_0 :g21_c2_0 :g21_c3_0" shape="456.00,265.00 474.00,265.00 474.67,261.67 475.50,260.50 476.67,259.67 478.17,259.17 480.00,259.00 480.00,241.00 476.67,240.33 475.50,239.50 474.67,238.33 474.17,236.83 474.00,235.00 456.00,235.00 455.33,238.33 454.50,239.50 453.33,240.33 451.83,240.83 450.00,241.00 450.00,259.00 453.33,259.67 454.50,260.50 455.33,261.67 455.83,263.17" radius="6.00">
        <request index="0"  response="10010000000000000000" foes="10010000000001100000" cont="1"/>
        <request index="1"  response="01011001000000000000" foes="01011111100011100000" cont="0"/>
        <request index="2"  response="01011000000010000000" foes="01011111100011100000" cont="0"/>
        <request index="3"  response="00111000011010000000" foes="00111110011011100000" cont="1"/>
        <request index="4"  response="00110000011000000000" foes="00110000011000000000" cont="1"/>
        <request index="5"  response="10100000111000001111" foes="10101000111000001111" cont="0"/>
        <request index="6"  response="10100000111000001111" foes="10101000111000001111" cont="0"/>
        <request index="7"  response="01100110111000001110" foes="01100110111000001110" cont="1"/>
        <request index="8"  response="01100000000000000000" foes="01100110000000000000" cont="1"/>
        <request index="9"  response="01010000000010010000" foes="01011110000011111000" cont="0"/>
        <request index="10" response="01011000000010000000" foes="01011110000011111000" cont="0"/>
        <request index="11" response="11001000000010000110" foes="11001110000011100110" cont="1"/>
        <request index="12" response="11000000000000000110" foes="11000000000000000110" cont="1"/>
        <request index="13" response="10100000111100001110" foes="10100000111110001110" cont="0"/>
        <request index="14" response="10100000111100001110" foes="10100000111110001110" cont="0"/>
        <request index="15" response="10010000111001101110" foes="10010000111001101110" cont="1"/>
        <request index="16" response="00000000000000000000" foes="00001000011000011111" cont="0"/>
        <request index="17" response="00000000000000000000" foes="00000110000111111000" cont="0"/>
        <request index="18" response="00000000000000000000" foes="00000001111110000110" cont="0"/>
        <request index="19" response="00000000000000000000" foes="00001111100001100001" cont="0"/>
    </junction>
    <junction id="g22" type="traffic_light" x="465.00" y="375.00" incLanes="rt2_g22_0 rt2_g22_1 rt2_g22_2 rr2_g22_0 rr2_g22_1 rr2_g22_2 g21_g22_0 g21_g22_1 g21_g22_2 g12_g22_0 g12_g22_1 g12_g22_2 :g22_w1_0 :g22_w2_0 :g22_w3_0 :g22_w0_0" intLanes=":g22_16_0 :g22_1_0 :g22_1_1 :g22_17_0 :g22_18_0 :g22_5_0 :g22_5_1 :g22_19_0 :g22_20_0 :g22_9_0 :g22_9_1 :g22_21_0 :g22_22_0 :g22_13_0 :g22_13_1 :g22_23_0 :g22_c0_0 :g22_c1_0 :g22_c2_0 :g22_c3_0" shape="456.00,390.00 474.00,390.00 474.67,386.67 475.50,385.50 476.67,384.67 478.17,384.17 480.00,384.00 480.00,366.00 476.67,365.33 475.50,364.50 474.67,363.33 474.17,361.83 474.00,360.00 456.00,360.00 455.33,363.33 454.50,364.50 453.33,365.33 451.83,365.83 450.00,366.00 450.00,384.00 453.33,384.67 454.50,385.50 455.33,386.67 455.83,388.17" radius="6.00">
        <request index="0"  response="10010000000000000000" foes="10010000000001100000" cont="1"/>
        <request index="1"  response="01011001000000000000" foes="01011111100011100000" cont="0"/>
        <request index="2"  response="01011000000010000000" foes="01011111100011100000" cont="0"/>
        <request index="3"  response="00111000011010000000" foes="00111110011011100000" cont="1"/>
        <request index="4"  response="00110000011000000000" foes="00110000011000000000" cont="1"/>
        <request index="5"  response="10100000111000001111" foes="10101000111000001111" cont="0"/>
        <request index="6"  response="10100000111000001111" foes="10101000111000001111" cont="0"/>
        <request index="7"  response="01100110111000001110" foes="01100110111000001110" cont="1"/>
        <request index="8"  response="01100000000000000000" foes="01100110000000000000" cont="1"/>
        <request index="9"  response="01010000000010010000" foes="01011110000011111000" cont="0"/>
        <request index="10" response="01011000000010000000" foes="01011110000011111000" cont="0"/>
        <request index="11" response="11001000000010000110" foes="11001110000011100110" cont="1"/>
        <request index="12" response="11000000000000000110" foes="11000000000000000110" cont="1"/>
        <request index="13" response="10100000111100001110" foes="10100000111110001110" cont="0"/>
        <request index="14" response="10100000111100001110" foes="10100000111110001110" cont="0"/>
        <request index="15" response="10010000111001101110" foes="10010000111001101110" cont="1"/>
        <request index="16" response="00000000000000000000" foes="00001000011000011111" cont="0"/>
        <request index="17" response="00000000000000000000" foes="00000110000111111000" cont="0"/>
        <request index="18" response="00000000000000000000" foes="00000001111110000110" cont="0"/>
        <request index="19" response="00000000000000000000" foes="00001111100001100001" cont="0"/>
    </junction>
    <junction id="m1a" type="priority_stop" x="232.50" y="250.00" incLanes="m1b_m1a_0 m1b_m1a_1 g11_m1a_0 g11_m1a_1 g11_m1a_2 g01_m1a_0 g01_m1a_1 g01_m1a_2 :m1a_w1_0 :m1a_w2_0 :m1a_w0_0" intLanes=":m1a_0_0 :m1a_1_0 :m1a_8_0 :m1a_3_0 :m1a_3_1 :m1a_5_0 :m1a_5_1 :m1a_9_0 :m1a_c0_0 :m1a_c1_0 :m1a_c2_0" shape="227.00,265.00 238.00,265.00 238.67,261.67 239.50,260.50 240.67,259.67 242.17,259.17 244.00,259.00 244.00,241.00 221.00,241.00 221.00,259.00 224.33,259.67 225.50,260.50 226.33,261.67 226.83,263.17" radius="6.00">
        <request index="0"  response="10000011000" foes="10100011000" cont="0"/>
        <request index="1"  response="01011111000" foes="01111111000" cont="0"/>
        <request index="2"  response="00100000000" foes="01110000000" cont="1"/>
        <request index="3"  response="00000000000" foes="11010000011" cont="0"/>
        <request index="4"  response="00000000000" foes="11010000011" cont="0"/>
        <request index="5"  response="00000000000" foes="11000000010" cont="0"/>
        <request index="6"  response="00000000000" foes="11000000010" cont="0"/>
        <request index="7"  response="00100011100" foes="10100011110" cont="1"/>
        <request index="8"  response="00000000011" foes="00010000111" cont="0"/>
        <request index="9"  response="00001111100" foes="00001111110" cont="0"/>
        <request index="10" response="00011111000" foes="00011111001" cont="0"/>
    </junction>
    <junction id="m1b" type="priority_stop" x="232.50" y="375.00" incLanes="g12_m1b_0 g12_m1b_1 g12_m1b_2 m1a_m1b_0 m1a_m1b_1 g02_m1b_0 g02_m1b_1 g02_m1b_2 :m1b_w1_0 :m1b_w2_0 :m1b_w0_0" intLanes=":m1b_0_0 :m1b_0_1 :m1b_8_0 :m1b_3_0 :m1b_4_0 :m1b_9_0 :m1b_6_0 :m1b_6_1 :m1b_c0_0 :m1b_c1_0 :m1b_c2_0" shape="244.00,384.00 244.00,366.00 240.67,365.33 239.50,364.50 238.67,363.33 238.17,361.83 238.00,360.00 227.00,360.00 226.33,363.33 225.50,364.50 224.33,365.33 222.83,365.83 221.00,366.00 221.00,384.00" radius="6.00">
        <request index="0"  response="00000000000" foes="10100010000" cont="0"/>
        <request index="1"  response="00000000000" foes="10100010000" cont="0"/>
        <request index="2"  response="01011100000" foes="01111110000" cont="1"/>
        <request index="3"  response="00111000000" foes="01111000000" cont="0"/>
        <request index="4"  response="10011000111" foes="11011000111" cont="0"/>
        <request index="5"  response="01000000000" foes="11000000100" cont="1"/>
        <request index="6"  response="00000000000" foes="10100011100" cont="0"/>
        <request index="7"  response="00000000000" foes="10100011100" cont="0"/>
        <request index="8"  response="00011000111" foes="00011001111" cont="0"/>
        <request index="9"  response="00000011000" foes="00000111100" cont="0"/>
        <request index="10" response="00011100011" foes="00011110011" cont="0"/>
    </junction>
    <junction id="m2a" type="priority_stop" x="310.00" y="187.50" incLanes="g11_m2a_0 g11_m2a_1 g11_m2a_2 m2b_m2a_0 m2b_m2a_1 g10_m2a_0 g10_m2a_1 g10_m2a_2 :m2a_w1_0 :m2a_w2_0 :m2a_w0_0" intLanes=":m2a_0_0 :m2a_0_1 :m2a_8_0 :m2a_3_0 :m2a_4_0 :m2a_9_0 :m2a_6_0 :m2a_6_1 :m2a_c0_0 :m2a_c1_0 :m2a_c2_0" shape="301.00,199.00 319.00,199.00 319.67,195.67 320.50,194.50 321.67,193.67 323.17,193.17 325.00,193.00 325.00,182.00 321.67,181.33 320.50,180.50 319.67,179.33 319.17,177.83 319.00,176.00 301.00,176.00" radius="6.00">
        <request index="0"  response="00000000000" foes="10100010000" cont="0"/>
        <request index="1"  response="00000000000" foes="10100010000" cont="0"/>
        <request index="2"  response="01011100000" foes="01111110000" cont="1"/>
        <request index="3"  response="00111000000" foes="01111000000" cont="0"/>
        <request index="4"  response="10011000111" foes="11011000111" cont="0"/>
        <request index="5"  response="01000000000" foes="11000000100" cont="1"/>
        <request index="6"  response="00000000000" foes="10100011100" cont="0"/>
        <request index="7"  response="00000000000" foes="10100011100" cont="0"/>
        <request index="8"  response="00011000111" foes="00011001111" cont="0"/>
        <request index="9"  response="00000011000" foes="00000111100" cont="0"/>
        <request index="10" response="00011100011" foes="00011110011" cont="0"/>
    </junction>
    <junction id="m2b" type="priority_stop" x="465.00" y="187.50" incLanes="g21_m2b_0 g21_m2b_1 g21_m2b_2 g20_m2b_0 g20_m2b_1 g20_m2b_2 m2a_m2b_0 m2a_m2b_1 :m2b_w1_0 :m2b_w2_0 :m2b_w0_0" intLanes=":m2b_8_0 :m2b_1_0 :m2b_1_1 :m2b_3_0 :m2b_3_1 :m2b_9_0 :m2b_6_0 :m2b_7_0 :m2b_c0_0 :m2b_c1_0 :m2b_c2_0" shape="456.00,199.00 474.00,199.00 474.00,176.00 456.00,176.00 455.33,179.33 454.50,180.50 453.33,181.33 451.83,181.83 450.00,182.00 450.00,193.00 453.33,193.67 454.50,194.50 455.33,195.67 455.83,197.17" radius="6.00">
        <request index="0"  response="10000000000" foes="10100100000" cont="1"/>
        <request index="1"  response="00000000000" foes="01111100000" cont="0"/>
        <request index="2"  response="00000000000" foes="01111100000" cont="0"/>
        <request index="3"  response="00000000000" foes="01110000000" cont="0"/>
        <request index="4"  response="00000000000" foes="01110000000" cont="0"/>
        <request index="5"  response="10000000111" foes="11010000111" cont="1"/>
        <request index="6"  response="01000000110" foes="11000000110" cont="0"/>
        <request index="7"  response="00100111110" foes="10100111110" cont="0"/>
        <request index="8"  response="00000011111" foes="00010011111" cont="0"/>
        <request index="9"  response="00000111110" foes="00001111110" cont="0"/>
        <request index="10" response="00011000000" foes="00011100001" cont="0"/>
    </junction>
    <junction id="m3a" type="priority_stop" x="387.50" y="0.00" incLanes="m3b_m3a_0 m3b_m3a_1 rb2_m3a_0 rb2_m3a_1 rb1_m3a_0 rb1_m3a_1 :m3a_w1_0" intLanes=":m3a_0_0 :m3a_1_0 :m3a_8_0 :m3a_3_0 :m3a_3_1 :m3a_5_0 :m3a_5_1 :m3a_9_0 :m3a_c0_0" shape="382.00,13.00 393.00,13.00 393.67,9.67 394.50,8.50 395.67,7.67 397.17,7.17 399.00,7.00 399.00,-7.00 376.00,-7.00 376.00,7.00 379.33,7.67 380.50,8.50 381.33,9.67 381.83,11.17" radius="6.00">
        <request index="0" response="000011000" foes="100011000" cont="0"/>
        <request index="1" response="011111000" foes="111111000" cont="0"/>
        <request index="2" response="100000000" foes="110000000" cont="1"/>
        <request index="3" response="000000000" foes="010000011" cont="0"/>
        <request index="4" response="000000000" foes="010000011" cont="0"/>
        <request index="5" response="000000000" foes="000000010" cont="0"/>
        <request index="6" response="000000000" foes="000000010" cont="0"/>
        <request index="7" response="100011100" foes="100011110" cont="1"/>
        <request index="8" response="000000011" foes="010000111" cont="0"/>
    </junction>
    <junction id="m3b" type="priority_stop" x="387.50" y="125.00" incLanes="g20_m3b_0 g20_m3b_1 g20_m3b_2 m3a_m3b_0 m3a_m3b_1 g10_m3b_0 g10_m3b_1 g10_m3b_2 :m3b_w1_0 :m3b_w2_0 :m3b_w0_0" intLanes=":m3b_0_0 :m3b_0_1 :m3b_8_0 :m3b_3_0 :m3b_4_0 :m3b_9_0 :m3b_6_0 :m3b_6_1 :m3b_c0_0 :m3b_c1_0 :m3b_c2_0" shape="399.00,134.00 399.00,116.00 395.67,115.33 394.50,114.50 393.67,113.33 393.17,111.83 393.00,110.00 382.00,110.00 381.33,113.33 380.50,114.50 379.33,115.33 377.83,115.83 376.00,116.00 376.00,134.00" radius="6.00">
        <request index="0"  response="00000000000" foes="10100010000" cont="0"/>
        <request index="1"  response="00000000000" foes="10100010000" cont="0"/>
        <request index="2"  response="01011100000" foes="01111110000" cont="1"/>
        <request index="3"  response="00111000000" foes="01111000000" cont="0"/>
        <request index="4"  response="10011000111" foes="11011000111" cont="0"/>
        <request index="5"  response="01000000000" foes="11000000100" cont="1"/>
        <request index="6"  response="00000000000" foes="10100011100" cont="0"/>
        <request index="7"  response="00000000000" foes="10100011100" cont="0"/>
        <request index="8"  response="00011000111" foes="00011001111" cont="0"/>
        <request index="9"  response="00000011000" foes="00000111100" cont="0"/>
        <request index="10" response="00011100011" foes="00011110011" cont="0"/>
    </junction>
    <junction id="rb0" type="priority" x="155.00" y="0.00" incLanes="g00_rb0_0 g00_rb0_1 g00_rb0_2 rb1_rb0_0 rb1_rb0_1 rl0_rb0_0 rl0_rb0_1 :rb0_w1_0" intLanes=":rb0_0_0 :rb0_1_0 :rb0_8_0 :rb0_3_0 :rb0_3_1 :rb0_5_0 :rb0_5_1 :rb0_9_0 :rb0_c0_0" shape="146.00,13.00 164.00,13.00 164.67,9.67 165.50,8.50 166.67,7.67 168.17,7.17 170.00,7.00 170.00,-7.00 140.00,-7.00 140.00,7.00 143.33,7.67 144.50,8.50 145.33,9.67 145.83,11.17" radius="6.00">
        <request index="0" response="000011000" foes="100011000" cont="0"/>
        <request index="1" response="011111000" foes="111111000" cont="0"/>
        <request index="2" response="100000000" foes="100000000" cont="1"/>
        <request index="3" response="000000000" foes="010000011" cont="0"/>
        <request index="4" response="000000000" foes="010000011" cont="0"/>
        <request index="5" response="000000000" foes="000000010" cont="0"/>
        <request index="6" response="000000000" foes="000000010" cont="0"/>
        <request index="7" response="100011000" foes="100011010" cont="1"/>
        <request index="8" response="000000011" foes="010000111" cont="0"/>
    </junction>
    <junction id="rb1" type="traffic_light" x="310.00" y="0.00" incLanes="g10_rb1_0 g10_rb1_1 g10_rb1_2 m3a_rb1_0 m3a_rb1_1 rb0_rb1_0 rb0_rb1_1 :rb1_w1_0" intLanes=":rb1_0_0 :rb1_0_1 :rb1_2_0 :rb1_9_0 :rb1_4_0 :rb1_4_1 :rb1_6_0 :rb1_6_1 :rb1_10_0 :rb1_c0_0" shape="301.00,13.00 319.00,13.00 319.67,9.67 320.50,8.50 321.67,7.67 323.17,7.17 325.00,7.00 325.00,-7.00 295.00,-7.00 295.00,7.00 298.33,7.67 299.50,8.50 300.33,9.67 300.83,11.17" radius="6.00">
        <request index="0" response="1000110000" foes="1000110000" cont="0"/>
        <request index="1" response="1000110000" foes="1000110000" cont="0"/>
        <request index="2" response="1111110000" foes="1111110000" cont="0"/>
        <request index="3" response="1000000000" foes="1000000000" cont="1"/>
        <request index="4" response="0000000000" foes="0100000111" cont="0"/>
        <request index="5" response="0000000000" foes="0100000111" cont="0"/>
        <request index="6" response="0000000000" foes="0000000100" cont="0"/>
        <request index="7" response="0000000000" foes="0000000100" cont="0"/>
        <request index="8" response="1000110000" foes="1000110100" cont="1"/>
        <request index="9" response="0000000000" foes="0100001111" cont="0"/>
    </junction>
    <junction id="rb2" type="priority" x="465.00" y="0.00" incLanes="g20_rb2_0 g20_rb2_1 g20_rb2_2 rr0_rb2_0 rr0_rb2_1 m3a_rb2_0 m3a_rb2_1 :rb2_w1_0" intLanes=":rb2_0_0 :rb2_1_0 :rb2_8_0 :rb2_3_0 :rb2_3_1 :rb2_5_0 :rb2_5_1 :rb2_9_0 :rb2_c0_0" shape="456.00,13.00 474.00,13.00 474.67,9.67 475.50,8.50 476.67,7.67 478.17,7.17 480.00,7.00 480.00,-7.00 450.00,-7.00 450.00,7.00 453.33,7.67 454.50,8.50 455.33,9.67 455.83,11.17" radius="6.00">
        <request index="0" response="000011000" foes="100011000" cont="0"/>
        <request index="1" response="011111000" foes="111111000" cont="0"/>
        <request index="2" response="100000000" foes="100000000" cont="1"/>
        <request index="3" response="000000000" foes="010000011" cont="0"/>
        <request index="4" response="000000000" foes="010000011" cont="0"/>
        <request index="5" response="000000000" foes="000000010" cont="0"/>
        <request index="6" response="000000000" foes="000000010" cont="0"/>
        <request index="7" response="100011000" foes="100011010" cont="1"/>
        <request index="8" response="000000011" foes="010000111" cont="0"/>
    </junction>
    <junction id="rl0" type="priority" x="0.00" y="125.00" incLanes="rl1_rl0_0 rl1_rl0_1 g00_rl0_0 g00_rl0_1 g00_rl0_2 rb0_rl0_0 rb0_rl0_1 :rl0_w1_0" intLanes=":rl0_0_0 :rl0_0_1 :rl0_8_0 :rl0_3_0 :rl0_4_0 :rl0_9_0 :rl0_6_0 :rl0_6_1 :rl0_c0_0" shape="-7.00,140.00 7.00,140.00 7.67,136.67 8.50,135.50 9.67,134.67 11.17,134.17 13.00,134.00 13.00,116.00 9.67,115.33 8.50,114.50 7.67,113.33 7.17,111.83 7.00,110.00 -7.00,110.00" radius="6.00">
        <request index="0" response="000000000" foes="000010000" cont="0"/>
        <request index="1" response="000000000" foes="000010000" cont="0"/>
        <request index="2" response="111000000" foes="111010000" cont="1"/>
        <request index="3" response="011000000" foes="111000000" cont="0"/>
        <request index="4" response="011000111" foes="111000111" cont="0"/>
        <request index="5" response="100000000" foes="100000000" cont="1"/>
        <request index="6" response="000000000" foes="000011100" cont="0"/>
        <request index="7" response="000000000" foes="000011100" cont="0"/>
        <request index="8" response="000011000" foes="000111100" cont="0"/>
    </junction>
    <junction id="rl1" type="traffic_light" x="0.00" y="250.00" incLanes="rl2_rl1_0 rl2_rl1_1 g01_rl1_0 g01_rl1_1 g01_rl1_2 rl0_rl1_0 rl0_rl1_1 :rl1_w1_0" intLanes=":rl1_0_0 :rl1_0_1 :rl1_9_0 :rl1_3_0 :rl1_3_1 :rl1_5_0 :rl1_10_0 :rl1_7_0 :rl1_7_1 :rl1_c0_0" shape="-7.00,265.00 7.00,265.00 7.67,261.67 8.50,260.50 9.67,259.67 11.17,259.17 13.00,259.00 13.00,241.00 9.67,240.33 8.50,239.50 7.67,238.33 7.17,236.83 7.00,235.00 -7.00,235.00" radius="6.00">
        <request index="0" response="0000000000" foes="0000100000" cont="0"/>
        <request index="1" response="0000000000" foes="0000100000" cont="0"/>
        <request index="2" response="1110000000" foes="1110100000" cont="1"/>
        <request index="3" response="1110000000" foes="1110000000" cont="0"/>
        <request index="4" response="1110000000" foes="1110000000" cont="0"/>
        <request index="5" response="1110000111" foes="1110000111" cont="0"/>
        <request index="6" response="1000000000" foes="1000000000" cont="1"/>
        <request index="7" response="0000000000" foes="0000111100" cont="0"/>
        <request index="8" response="0000000000" foes="0000111100" cont="0"/>
        <request index="9" response="0000000000" foes="0001111100" cont="0"/>
    </junction>
    <junction id="rl2" type="priority" x="0.00" y="375.00" incLanes="rt0_rl2_0 rt0_rl2_1 g02_rl2_0 g02_rl2_1 g02_rl2_2 rl1_rl2_0 rl1_rl2_1 :rl2_w1_0" intLanes=":rl2_0_0 :rl2_0_1 :rl2_8_0 :rl2_3_0 :rl2_4_0 :rl2_9_0 :rl2_6_0 :rl2_6_1 :rl2_c0_0" shape="-7.00,390.00 7.00,390.00 7.67,386.67 8.50,385.50 9.67,384.67 11.17,384.17 13.00,384.00 13.00,366.00 9.67,365.33 8.50,364.50 7.67,363.33 7.17,361.83 7.00,360.00 -7.00,360.00" radius="6.00">
        <request index="0" response="000000000" foes="000010000" cont="0"/>
        <request index="1" response="000000000" foes="000010000" cont="0"/>
        <request index="2" response="111000000" foes="111010000" cont="1"/>
        <request index="3" response="011000000" foes="111000000" cont="0"/>
        <request index="4" response="011000111" foes="111000111" cont="0"/>
        <request index="5" response="100000000" foes="100000000" cont="1"/>
        <request index="6" response="000000000" foes="000011100" cont="0"/>
        <request index="7" response="000000000" foes="000011100" cont="0"/>
        <request index="8" response="000011000" foes="000111100" cont="0"/>
    </junction>
    <junction id="rr0" type="priority" x="620.00" y="125.00" incLanes="rr1_rr0_0 rr1_rr0_1 rb2_rr0_0 rb2_rr0_1 g20_rr0_0 g20_rr0_1 g20_rr0_2 :rr0_w1_0" intLanes=":rr0_8_0 :rr0_1_0 :rr0_1_1 :rr0_3_0 :rr0_3_1 :rr0_9_0 :rr0_6_0 :rr0_7_0 :rr0_c0_0" shape="613.00,140.00 627.00,140.00 627.00,110.00 613.00,110.00 612.33,113.33 611.50,114.50 610.33,115.33 608.83,115.83 607.00,116.00 607.00,134.00 610.33,134.67 611.50,135.50 612.33,136.67 612.83,138.17" radius="6.00">
        <request index="0" response="100000000" foes="100000000" cont="1"/>
        <request index="1" response="000000000" foes="011100000" cont="0"/>
        <request index="2" response="000000000" foes="011100000" cont="0"/>
        <request index="3" response="000000000" foes="010000000" cont="0"/>
        <request index="4" response="000000000" foes="010000000" cont="0"/>
        <request index="5" response="100000110" foes="110000110" cont="1"/>
        <request index="6" response="000000110" foes="100000110" cont="0"/>
        <request index="7" response="000111110" foes="100111110" cont="0"/>
        <request index="8" response="011000000" foes="011100001" cont="0"/>
    </junction>
    <junction id="rr1" type="traffic_light" x="620.00" y="250.00" incLanes="rr2_rr1_0 rr2_rr1_1 rr0_rr1_0 rr0_rr1_1 g21_rr1_0 g21_rr1_1 g21_rr1_2 :rr1_w1_0" intLanes=":rr1_9_0 :rr1_1_0 :rr1_1_1 :rr1_3_0 :rr1_3_1 :rr1_10_0 :rr1_6_0 :rr1_6_1 :rr1_8_0 :rr1_c0_0" shape="613.00,265.00 627.00,265.00 627.00,235.00 613.00,235.00 612.33,238.33 611.50,239.50 610.33,240.33 608.83,240.83 607.00,241.00 607.00,259.00 610.33,259.67 611.50,260.50 612.33,261.67 612.83,263.17" radius="6.00">
        <request index="0" response="1000000000" foes="1000000000" cont="1"/>
        <request index="1" response="0000000000" foes="0111100000" cont="0"/>
        <request index="2" response="0000000000" foes="0111100000" cont="0"/>
        <request index="3" response="0000000000" foes="0100000000" cont="0"/>
        <request index="4" response="0000000000" foes="0100000000" cont="0"/>
        <request index="5" response="1000000110" foes="1100000110" cont="1"/>
        <request index="6" response="1000000110" foes="1000000110" cont="0"/>
        <request index="7" response="1000000110" foes="1000000110" cont="0"/>
        <request index="8" response="1000111110" foes="1000111110" cont="0"/>
        <request index="9" response="0000000000" foes="0111100001" cont="0"/>
    </junction>
    <junction id="rr2" type="priority" x="620.00" y="375.00" incLanes="rt2_rr2_0 rt2_rr2_1 rr1_rr2_0 rr1_rr2_1 g22_rr2_0 g22_rr2_1 g22_rr2_2 :rr2_w1_0" intLanes=":rr2_8_0 :rr2_1_0 :rr2_1_1 :rr2_3_0 :rr2_3_1 :rr2_9_0 :rr2_6_0 :rr2_7_0 :rr2_c0_0" shape="613.00,390.00 627.00,390.00 627.00,360.00 613.00,360.00 612.33,363.33 611.50,364.50 610.33,365.33 608.83,365.83 607.00,366.00 607.00,384.00 610.33,384.67 611.50,385.50 612.33,386.67 612.83,388.17" radius="6.00">
        <request index="0" response="100000000" foes="100000000" cont="1"/>
        <request index="1" response="000000000" foes="011100000" cont="0"/>
        <request index="2" response="000000000" foes="011100000" cont="0"/>
        <request index="3" response="000000000" foes="010000000" cont="0"/>
        <request index="4" response="000000000" foes="010000000" cont="0"/>
        <request index="5" response="100000110" foes="110000110" cont="1"/>
        <request index="6" response="000000110" foes="100000110" cont="0"/>
        <request index="7" response="000111110" foes="100111110" cont="0"/>
        <request index="8" response="011000000" foes="011100001" cont="0"/>
    </junction>
    <junction id="rt0" type="priority" x="155.00" y="500.00" incLanes="rt1_rt0_0 rt1_rt0_1 g02_rt0_0 g02_rt0_1 g02_rt0_2 rl2_rt0_0 rl2_rt0_1 :rt0_w1_0" intLanes=":rt0_0_0 :rt0_0_1 :rt0_8_0 :rt0_3_0 :rt0_4_0 :rt0_9_0 :rt0_6_0 :rt0_6_1 :rt0_c0_0" shape="170.00,507.00 170.00,493.00 166.67,492.33 165.50,491.50 164.67,490.33 164.17,488.83 164.00,487.00 146.00,487.00 145.33,490.33 144.50,491.50 143.33,492.33 141.83,492.83 140.00,493.00 140.00,507.00" radius="6.00">
        <request index="0" response="000000000" foes="000010000" cont="0"/>
        <request index="1" response="000000000" foes="000010000" cont="0"/>
        <request index="2" response="111000000" foes="111010000" cont="1"/>
        <request index="3" response="011000000" foes="111000000" cont="0"/>
        <request index="4" response="011000111" foes="111000111" cont="0"/>
        <request index="5" response="100000000" foes="100000000" cont="1"/>
        <request index="6" response="000000000" foes="000011100" cont="0"/>
        <request index="7" response="000000000" foes="000011100" cont="0"/>
        <request index="8" response="000011000" foes="000111100" cont="0"/>
    </junction>
    <junction id="rt1" type="traffic_light" x="310.00" y="500.00" incLanes="rt2_rt1_0 rt2_rt1_1 g12_rt1_0 g12_rt1_1 g12_rt1_2 rt0_rt1_0 rt0_rt1_1 :rt1_w1_0" intLanes=":rt1_0_0 :rt1_0_1 :rt1_9_0 :rt1_3_0 :rt1_3_1 :rt1_5_0 :rt1_10_0 :rt1_7_0 :rt1_7_1 :rt1_c0_0" shape="325.00,507.00 325.00,493.00 321.67,492.33 320.50,491.50 319.67,490.33 319.17,488.83 319.00,487.00 301.00,487.00 300.33,490.33 299.50,491.50 298.33,492.33 296.83,492.83 295.00,493.00 295.00,507.00" radius="6.00">
        <request index="0" response="0000000000" foes="0000100000" cont="0"/>
        <request index="1" response="0000000000" foes="0000100000" cont="0"/>
        <request index="2" response="1110000000" foes="1110100000" cont="1"/>
        <request index="3" response="1110000000" foes="1110000000" cont="0"/>
        <request index="4" response="1110000000" foes="1110000000" cont="0"/>
        <request index="5" response="1110000111" foes="1110000111" cont="0"/>
        <request index="6" response="1000000000" foes="1000000000" cont="1"/>
        <request index="7" response="0000000000" foes="0000111100" cont="0"/>
        <request index="8" response="0000000000" foes="0000111100" cont="0"/>
        <request index="9" response="0000000000" foes="0001111100" cont="0"/>
    </junction>
    <junction id="rt2" type="priority" x="465.00" y="500.00" incLanes="rr2_rt2_0 rr2_rt2_1 g22_rt2_0 g22_rt2_1 g22_rt2_2 rt1_rt2_0 rt1_rt2_1 :rt2_w1_0" intLanes=":rt2_0_0 :rt2_0_1 :rt2_8_0 :rt2_3_0 :rt2_4_0 :rt2_9_0 :rt2_6_0 :rt2_6_1 :rt2_c0_0" shape="480.00,507.00 480.00,493.00 476.67,492.33 475.50,491.50 474.67,490.33 474.17,488.83 474.00,487.00 456.00,487.00 455.33,490.33 454.50,491.50 453.33,492.33 451.83,492.83 450.00,493.00 450.00,507.00" radius="6.00">
        <request index="0" response="000000000" foes="000010000" cont="0"/>
        <request index="1" response="000000000" foes="000010000" cont="0"/>
        <request index="2" response="111000000" foes="111010000" cont="1"/>
        <request index="3" response="011000000" foes="111000000" cont="0"/>
        <request index="4" response="011000111" foes="111000111" cont="0"/>
        <request index="5" response="100000000" foes="100000000" cont="1"/>
        <request index="6" response="000000000" foes="000011100" cont="0"/>
        <request index="7" response="000000000" foes="000011100" cont="0"/>
        <request index="8" response="000011000" foes="000111100" cont="0"/>
    </junction>

    <junction id=":g00_16_0" type="internal" x="144.00" y="130.82" incLanes=":g00_0_0" intLanes=":g00_5_0 :g00_5_1 :g00_11_0 :g00_c0_0 :g00_c3_0"/>
    <junction id=":g00_17_0" type="internal" x="154.11" y="133.99" incLanes=":g00_3_0 rb0_g00_1 rb0_g00_2" intLanes=":g00_5_0 :g00_5_1 :g00_7_0 :g00_8_0 :g00_9_0 :g00_9_1 :g00_13_0 :g00_13_1 :g00_15_0 :g00_c0_0 :g00_c1_0"/>
    <junction id=":g00_18_0" type="internal" x="160.82" y="136.00" incLanes=":g00_4_0" intLanes=":g00_9_0 :g00_9_1 :g00_15_0 :g00_c0_0 :g00_c1_0"/>
    <junction id=":g00_19_0" type="internal" x="163.99" y="125.89" incLanes=":g00_7_0 rl0_g00_1 rl0_g00_2" intLanes=":g00_1_0 :g00_1_1 :g00_3_0 :g00_9_0 :g00_9_1 :g00_11_0 :g00_12_0 :g00_13_0 :g00_13_1 :g00_c1_0 :g00_c2_0"/>
    <junction id=":g00_20_0" type="internal" x="166.00" y="119.18" incLanes=":g00_8_0" intLanes=":g00_3_0 :g00_13_0 :g00_13_1 :g00_c1_0 :g00_c2_0"/>
    <junction id=":g00_21_0" type="internal" x="155.89" y="116.01" incLanes=":g00_11_0 g01_g00_1 g01_g00_2" intLanes=":g00_0_0 :g00_1_0 :g00_1_1 :g00_5_0 :g00_5_1 :g00_7_0 :g00_13_0 :g00_13_1 :g00_15_0 :g00_c2_0 :g00_c3_0"/>
    <junction id=":g00_22_0" type="internal" x="149.18" y="114.00" incLanes=":g00_12_0" intLanes=":g00_1_0 :g00_1_1 :g00_7_0 :g00_c2_0 :g00_c3_0"/>
    <junction id=":g00_23_0" type="internal" x="146.01" y="124.11" incLanes=":g00_15_0 g10_g00_1 g10_g00_2" intLanes=":g00_1_0 :g00_1_1 :g00_3_0 :g00_4_0 :g00_5_0 :g00_5_1 :g00_9_0 :g00_9_1 :g00_11_0 :g00_c0_0 :g00_c3_0"/>
    <junction id=":g01_16_0" type="internal" x="144.00" y="255.82" incLanes=":g01_0_0" intLanes=":g01_5_0 :g01_5_1 :g01_11_0 :g01_c0_0 :g01_c3_0"/>
    <junction id=":g01_17_0" type="internal" x="154.11" y="258.99" incLanes=":g01_3_0 g00_g01_1 g00_g01_2" intLanes=":g01_5_0 :g01_5_1 :g01_7_0 :g01_8_0 :g01_9_0 :g01_9_1 :g01_13_0 :g01_13_1 :g01_15_0 :g01_c0_0 :g01_c1_0"/>
    <junction id=":g01_18_0" type="internal" x="160.82" y="261.00" incLanes=":g01_4_0" intLanes=":g01_9_0 :g01_9_1 :g01_15_0 :g01_c0_0 :g01_c1_0"/>
    <junction id=":g01_19_0" type="internal" x="163.99" y="250.89" incLanes=":g01_7_0 rl1_g01_1 rl1_g01_2" intLanes=":g01_1_0 :g01_1_1 :g01_3_0 :g01_9_0 :g01_9_1 :g01_11_0 :g01_12_0 :g01_13_0 :g01_13_1 :g01_c1_0 :g01_c2_0"/>
    <junction id=":g01_20_0" type="internal" x="166.00" y="244.18" incLanes=":g01_8_0" intLanes=":g01_3_0 :g01_13_0 :g01_13_1 :g01_c1_0 :g01_c2_0"/>
    <junction id=":g01_21_0" type="internal" x="155.89" y="241.01" incLanes=":g01_11_0 g02_g01_1 g02_g01_2" intLanes=":g01_0_0 :g01_1_0 :g01_1_1 :g01_5_0 :g01_5_1 :g01_7_0 :g01_13_0 :g01_13_1 :g01_15_0 :g01_c2_0 :g01_c3_0"/>
    <junction id=":g01_22_0" type="internal" x="149.18" y="239.00" incLanes=":g01_12_0" intLanes=":g01_1_0 :g01_1_1 :g01_7_0 :g01_c2_0 :g01_c3_0"/>
    <junction id=":g01_23_0" type="internal" x="146.01" y="249.11" incLanes=":g01_15_0 m1a_g01_1 m1a_g01_2" intLanes=":g01_1_0 :g01_1_1 :g01_3_0 :g01_4_0 :g01_5_0 :g01_5_1 :g01_9_0 :g01_9_1 :g01_11_0 :g01_c0_0 :g01_c3_0"/>
    <junction id=":g02_16_0" type="internal" x="144.00" y="380.82" incLanes=":g02_0_0" intLanes=":g02_5_0 :g02_5_1 :g02_11_0 :g02_c0_0 :g02_c3_0"/>
    <junction id=":g02_17_0" type="internal" x="154.11" y="383.99" incLanes=":g02_3_0 g01_g02_1 g01_g02_2" intLanes=":g02_5_0 :g02_5_1 :g02_7_0 :g02_8_0 :g02_9_0 :g02_9_1 :g02_13_0 :g02_13_1 :g02_15_0 :g02_c0_0 :g02_c1_0"/>
    <junction id=":g02_18_0" type="internal" x="160.82" y="386.00" incLanes=":g02_4_0" intLanes=":g02_9_0 :g02_9_1 :g02_15_0 :g02_c0_0 :g02_c1_0"/>
    <junction id=":g02_19_0" type="internal" x="163.99" y="375.89" incLanes=":g02_7_0 rl2_g02_1 rl2_g02_2" intLanes=":g02_1_0 :g02_1_1 :g02_3_0 :g02_9_0 :g02_9_1 :g02_11_0 :g02_12_0 :g02_13_0 :g02_13_1 :g02_c1_0 :g02_c2_0"/>
    <junction id=":g02_20_0" type="internal" x="166.00" y="369.18" incLanes=":g02_8_0" intLanes=":g02_3_0 :g02_13_0 :g02_13_1 :g02_c1_0 :g02_c2_0"/>
    <junction id=":g02_21_0" type="internal" x="155.89" y="366.01" incLanes=":g02_11_0 rt0_g02_1 rt0_g02_2" intLanes=":g02_0_0 :g02_1_0 :g02_1_1 :g02_5_0 :g02_5_1 :g02_7_0 :g02_13_0 :g02_13_1 :g02_15_0 :g02_c2_0 :g02_c3_0"/>
    <junction id=":g02_22_0" type="internal" x="149.18" y="364.00" incLanes=":g02_12_0" intLanes=":g02_1_0 :g02_1_1 :g02_7_0 :g02_c2_0 :g02_c3_0"/>
    <junction id=":g02_23_0" type="internal" x="146.01" y="374.11" incLanes=":g02_15_0 m1b_g02_1 m1b_g02_2" intLanes=":g02_1_0 :g02_1_1 :g02_3_0 :g02_4_0 :g02_5_0 :g02_5_1 :g02_9_0 :g02_9_1 :g02_11_0 :g02_c0_0 :g02_c3_0"/>
    <junction id=":g10_16_0" type="internal" x="299.00" y="130.82" incLanes=":g10_0_0" intLanes=":g10_5_0 :g10_5_1 :g10_11_0 :g10_c0_0 :g10_c3_0"/>
    <junction id=":g10_17_0" type="internal" x="309.11" y="133.99" incLanes=":g10_3_0 rb1_g10_1 rb1_g10_2" intLanes=":g10_5_0 :g10_5_1 :g10_7_0 :g10_8_0 :g10_9_0 :g10_9_1 :g10_13_0 :g10_13_1 :g10_15_0 :g10_c0_0 :g10_c1_0"/>
    <junction id=":g10_18_0" type="internal" x="315.82" y="136.00" incLanes=":g10_4_0" intLanes=":g10_9_0 :g10_9_1 :g10_15_0 :g10_c0_0 :g10_c1_0"/>
    <junction id=":g10_19_0" type="internal" x="318.99" y="125.89" incLanes=":g10_7_0 g00_g10_1 g00_g10_2" intLanes=":g10_1_0 :g10_1_1 :g10_3_0 :g10_9_0 :g10_9_1 :g10_11_0 :g10_12_0 :g10_13_0 :g10_13_1 :g10_c1_0 :g10_c2_0"/>
    <junction id=":g10_20_0" type="internal" x="321.00" y="119.18" incLanes=":g10_8_0" intLanes=":g10_3_0 :g10_13_0 :g10_13_1 :g10_c1_0 :g10_c2_0"/>
    <junction id=":g10_21_0" type="internal" x="310.89" y="116.01" incLanes=":g10_11_0 m2a_g10_1 m2a_g10_2" intLanes=":g10_0_0 :g10_1_0 :g10_1_1 :g10_5_0 :g10_5_1 :g10_7_0 :g10_13_0 :g10_13_1 :g10_15_0 :g10_c2_0 :g10_c3_0"/>
    <junction id=":g10_22_0" type="internal" x="304.18" y="114.00" incLanes=":g10_12_0" intLanes=":g10_1_0 :g10_1_1 :g10_7_0 :g10_c2_0 :g10_c3_0"/>
    <junction id=":g10_23_0" type="internal" x="301.01" y="124.11" incLanes=":g10_15_0 m3b_g10_1 m3b_g10_2" intLanes=":g10_1_0 :g10_1_1 :g10_3_0 :g10_4_0 :g10_5_0 :g10_5_1 :g10_9_0 :g10_9_1 :g10_11_0 :g10_c0_0 :g10_c3_0"/>
    <junction id=":g11_16_0" type="internal" x="299.00" y="255.82" incLanes=":g11_0_0" intLanes=":g11_5_0 :g11_5_1 :g11_11_0 :g11_c0_0 :g11_c3_0"/>
    <junction id=":g11_17_0" type="internal" x="309.11" y="258.99" incLanes=":g11_3_0 m2a_g11_1 m2a_g11_2" intLanes=":g11_5_0 :g11_5_1 :g11_7_0 :g11_8_0 :g11_9_0 :g11_9_1 :g11_13_0 :g11_13_1 :g11_15_0 :g11_c0_0 :g11_c1_0"/>
    <junction id=":g11_18_0" type="internal" x="315.82" y="261.00" incLanes=":g11_4_0" intLanes=":g11_9_0 :g11_9_1 :g11_15_0 :g11_c0_0 :g11_c1_0"/>
    <junction id=":g11_19_0" type="internal" x="318.99" y="250.89" incLanes=":g11_7_0 m1a_g11_1 m1a_g11_2" intLanes=":g11_1_0 :g11_1_1 :g11_3_0 :g11_9_0 :g11_9_1 :g11_11_0 :g11_12_0 :g11_13_0 :g11_13_1 :g11_c1_0 :g11_c2_0"/>
    <junction id=":g11_20_0" type="internal" x="321.00" y="244.18" incLanes=":g11_8_0" intLanes=":g11_3_0 :g11_13_0 :g11_13_1 :g11_c1_0 :g11_c2_0"/>
    <junction id=":g11_21_0" type="internal" x="310.89" y="241.01" incLanes=":g11_11_0 g12_g11_1 g12_g11_2" intLanes=":g11_0_0 :g11_1_0 :g11_1_1 :g11_5_0 :g11_5_1 :g11_7_0 :g11_13_0 :g11_13_1 :g11_15_0 :g11_c2_0 :g11_c3_0"/>
    <junction id=":g11_22_0" type="internal" x="304.18" y="239.00" incLanes=":g11_12_0" intLanes=":g11_1_0 :g11_1_1 :g11_7_0 :g11_c2_0 :g11_c3_0"/>
    <junction id=":g11_23_0" type="internal" x="301.01" y="249.11" incLanes=":g11_15_0 g21_g11_1 g21_g11_2" intLanes=":g11_1_0 :g11_1_1 :g11_3_0 :g11_4_0 :g11_5_0 :g11_5_1 :g11_9_0 :g11_9_1 :g11_11_0 :g11_c0_0 :g11_c3_0"/>
    <junction id=":g12_16_0" type="internal" x="299.00" y="380.82" incLanes=":g12_0_0" intLanes=":g12_5_0 :g12_5_1 :g12_11_0 :g12_c0_0 :g12_c3_0"/>
    <junction id=":g12_17_0" type="internal" x="309.11" y="383.99" incLanes=":g12_3_0 g11_g12_1 g11_g12_2" intLanes=":g12_5_0 :g12_5_1 :g12_7_0 :g12_8_0 :g12_9_0 :g12_9_1 :g12_13_0 :g12_13_1 :g12_15_0 :g12_c0_0 :g12_c1_0"/>
    <junction id=":g12_18_0" type="internal" x="315.82" y="386.00" incLanes=":g12_4_0" intLanes=":g12_9_0 :g12_9_1 :g12_15_0 :g12_c0_0 :g12_c1_0"/>
    <junction id=":g12_19_0" type="internal" x="318.99" y="375.89" incLanes=":g12_7_0 m1b_g12_1 m1b_g12_2" intLanes=":g12_1_0 :g12_1_1 :g12_3_0 :g12_9_0 :g12_9_1 :g12_11_0 :g12_12_0 :g12_13_0 :g12_13_1 :g12_c1_0 :g12_c2_0"/>
    <junction id=":g12_20_0" type="internal" x="321.00" y="369.18" incLanes=":g12_8_0" intLanes=":g12_3_0 :g12_13_0 :g12_13_1 :g12_c1_0 :g12_c2_0"/>
    <junction id=":g12_21_0" type="internal" x="310.89" y="366.01" incLanes=":g12_11_0 rt1_g12_1 rt1_g12_2" intLanes=":g12_0_0 :g12_1_0 :g12_1_1 :g12_5_0 :g12_5_1 :g12_7_0 :g12_13_0 :g12_13_1 :g12_15_0 :g12_c2_0 :g12_c3_0"/>
    <junction id=":g12_22_0" type="internal" x="304.18" y="364.00" incLanes=":g12_12_0" intLanes=":g12_1_0 :g12_1_1 :g12_7_0 :g12_c2_0 :g12_c3_0"/>
    <junction id=":g12_23_0" type="internal" x="301.01" y="374.11" incLanes=":g12_15_0 g22_g12_1 g22_g12_2" intLanes=":g12_1_0 :g12_1_1 :g12_3_0 :g12_4_0 :g12_5_0 :g12_5_1 :g12_9_0 :g12_9_1 :g12_11_0 :g12_c0_0 :g12_c3_0"/>
    <junction id=":g20_16_0" type="internal" x="454.00" y="130.82" incLanes=":g20_0_0" intLanes=":g20_5_0 :g20_5_1 :g20_11_0 :g20_c0_0 :g20_c3_0"/>
    <junction id=":g20_17_0" type="internal" x="464.11" y="133.99" incLanes=":g20_3_0 rb2_g20_1 rb2_g20_2" intLanes=":g20_5_0 :g20_5_1 :g20_7_0 :g20_8_0 :g20_9_0 :g20_9_1 :g20_13_0 :g20_13_1 :g20_15_0 :g20_c0_0 :g20_c1_0"/>
    <junction id=":g20_18_0" type="internal" x="470.82" y="136.00" incLanes=":g20_4_0" intLanes=":g20_9_0 :g20_9_1 :g20_15_0 :g20_c0_0 :g20_c1_0"/>
    <junction id=":g20_19_0" type="internal" x="473.99" y="125.89" incLanes=":g20_7_0 m3b_g20_1 m3b_g20_2" intLanes=":g20_1_0 :g20_1_1 :g20_3_0 :g20_9_0 :g20_9_1 :g20_11_0 :g20_12_0 :g20_13_0 :g20_13_1 :g20_c1_0 :g20_c2_0"/>
    <junction id=":g20_20_0" type="internal" x="476.00" y="119.18" incLanes=":g20_8_0" intLanes=":g20_3_0 :g20_13_0 :g20_13_1 :g20_c1_0 :g20_c2_0"/>
    <junction id=":g20_21_0" type="internal" x="465.89" y="116.01" incLanes=":g20_11_0 m2b_g20_1 m2b_g20_2" intLanes=":g20_0_0 :g20_1_0 :g20_1_1 :g20_5_0 :g20_5_1 :g20_7_0 :g20_13_0 :g20_13_1 :g20_15_0 :g20_c2_0 :g20_c3_0"/>
    <junction id=":g20_22_0" type="internal" x="459.18" y="114.00" incLanes=":g20_12_0" intLanes=":g20_1_0 :g20_1_1 :g20_7_0 :g20_c2_0 :g20_c3_0"/>
    <junction id=":g20_23_0" type="internal" x="456.01" y="124.11" incLanes=":g20_15_0 rr0_g20_1 rr0_g20_2" intLanes=":g20_1_0 :g20_1_1 :g20_3_0 :g20_4_0 :g20_5_0 :g20_5_1 :g20_9_0 :g20_9_1 :g20_11_0 :g20_c0_0 :g20_c3_0"/>
    <junction id=":g21_16_0" type="internal" x="454.00" y="255.82" incLanes=":g21_0_0" intLanes=":g21_5_0 :g21_5_1 :g21_11_0 :g21_c0_0 :g21_c3_0"/>
    <junction id=":g21_17_0" type="internal" x="464.11" y="258.99" incLanes=":g21_3_0 m2b_g21_1 m2b_g21_2" intLanes=":g21_5_0 :g21_5_1 :g21_7_0 :g21_8_0 :g21_9_0 :g21_9_1 :g21_13_0 :g21_13_1 :g21_15_0 :g21_c0_0 :g21_c1_0"/>
    <junction id=":g21_18_0" type="internal" x="470.82" y="261.00" incLanes=":g21_4_0" intLanes=":g21_9_0 :g21_9_1 :g21_15_0 :g21_c0_0 :g21_c1_0"/>
    <junction id=":g21_19_0" type="internal" x="473.99" y="250.89" incLanes=":g21_7_0 g11_g21_1 g11_g21_2" intLanes=":g21_1_0 :g21_1_1 :g21_3_0 :g21_9_0 :g21_9_1 :g21_11_0 :g21_12_0 :g21_13_0 :g21_13_1 :g21_c1_0 :g21_c2_0"/>
    <junction id=":g21_20_0" type="internal" x="476.00" y="244.18" incLanes=":g21_8_0" intLanes=":g21_3_0 :g21_13_0 :g21_13_1 :g21_c1_0 :g21_c2_0"/>
    <junction id=":g21_21_0" type="internal" x="465.89" y="241.01" incLanes=":g21_11_0 g22_g21_1 g22_g21_2" intLanes=":g21_0_0 :g21_1_0 :g21_1_1 :g21_5_0 :g21_5_1 :g21_7_0 :g21_13_0 :g21_13_1 :g21_15_0 :g21_c2_0 :g21_c3_0"/>
    <junction id=":g21_22_0" type="internal" x="459.18" y="239.00" incLanes=":g21_12_0" intLanes=":g21_1_0 :g21_1_1 :g21_7_0 :g21_c2_0 :g21_c3_0"/>
    <junction id=":g21_23_0" type="internal" x="456.01" y="249.11" incLanes=":g21_15_0 rr1_g21_1 rr1_g21_2" intLanes=":g21_1_0 :g21_1_1 :g21_3_0 :g21_4_0 :g21_5_0 :g21_5_1 :g21_9_0 :g21_9_1 :g21_11_0 :g21_c0_0 :g21_c3_0"/>
    <junction id=":g22_16_0" type="internal" x="454.00" y="380.82" incLanes=":g22_0_0" intLanes=":g22_5_0 :g22_5_1 :g22_11_0 :g22_c0_0 :g22_c3_0"/>
    <junction id=":g22_17_0" type="internal" x="464.11" y="383.99" incLanes=":g22_3_0 g21_g22_1 g21_g22_2" intLanes=":g22_5_0 :g22_5_1 :g22_7_0 :g22_8_0 :g22_9_0 :g22_9_1 :g22_13_0 :g22_13_1 :g22_15_0 :g22_c0_0 :g22_c1_0"/>
    <junction id=":g22_18_0" type="internal" x="470.82" y="386.00" incLanes=":g22_4_0" intLanes=":g22_9_0 :g22_9_1 :g22_15_0 :g22_c0_0 :g22_c1_0"/>
    <junction id=":g22_19_0" type="internal" x="473.99" y="375.89" incLanes=":g22_7_0 g12_g22_1 g12_g22_2" intLanes=":g22_1_0 :g22_1_1 :g22_3_0 :g22_9_0 :g22_9_1 :g22_11_0 :g22_12_0 :g22_13_0 :g22_13_1 :g22_c1_0 :g22_c2_0"/>
    <junction id=":g22_20_0" type="internal" x="476.00" y="369.18" incLanes=":g22_8_0" intLanes=":g22_3_0 :g22_13_0 :g22_13_1 :g22_c1_0 :g22_c2_0"/>
    <junction id=":g22_21_0" type="internal" x="465.89" y="366.01" incLanes=":g22_11_0 rt2_g22_1 rt2_g22_2" intLanes=":g22_0_0 :g22_1_0 :g22_1_1 :g22_5_0 :g22_5_1 :g22_7_0 :g22_13_0 :g22_13_1 :g22_15_0 :g22_c2_0 :g22_c3_0"/>
    <junction id=":g22_22_0" type="internal" x="459.18" y="364.00" incLanes=":g22_12_0" intLanes=":g22_1_0 :g22_1_1 :g22_7_0 :g22_c2_0 :g22_c3_0"/>
    <junction id=":g22_23_0" type="internal" x="456.01" y="374.11" incLanes=":g22_15_0 rr2_g22_1 rr2_g22_2" intLanes=":g22_1_0 :g22_1_1 :g22_3_0 :g22_4_0 :g22_5_0 :g22_5_1 :g22_9_0 :g22_9_1 :g22_11_0 :g22_c0_0 :g22_c3_0"/>
    <junction id=":m1a_8_0" type="internal" x="234.82" y="261.00" incLanes=":m1a_2_0" intLanes=":m1a_7_0 :m1a_c0_0 :m1a_c1_0"/>
    <junction id=":m1a_9_0" type="internal" x="225.79" y="249.11" incLanes=":m1a_7_0 g11_m1a_1 g11_m1a_2" intLanes=":m1a_1_0 :m1a_2_0 :m1a_3_0 :m1a_3_1 :m1a_c0_0 :m1a_c2_0"/>
    <junction id=":m1b_8_0" type="internal" x="239.21" y="375.89" incLanes=":m1b_2_0 g02_m1b_1 g02_m1b_2" intLanes=":m1b_4_0 :m1b_5_0 :m1b_6_0 :m1b_6_1 :m1b_c0_0 :m1b_c1_0"/>
    <junction id=":m1b_9_0" type="internal" x="230.18" y="364.00" incLanes=":m1b_5_0" intLanes=":m1b_2_0 :m1b_c1_0 :m1b_c2_0"/>
    <junction id=":m2a_8_0" type="internal" x="309.11" y="194.21" incLanes=":m2a_2_0 g10_m2a_1 g10_m2a_2" intLanes=":m2a_4_0 :m2a_5_0 :m2a_6_0 :m2a_6_1 :m2a_c0_0 :m2a_c1_0"/>
    <junction id=":m2a_9_0" type="internal" x="321.00" y="185.18" incLanes=":m2a_5_0" intLanes=":m2a_2_0 :m2a_c1_0 :m2a_c2_0"/>
    <junction id=":m2b_8_0" type="internal" x="454.00" y="189.82" incLanes=":m2b_0_0" intLanes=":m2b_5_0 :m2b_c0_0 :m2b_c2_0"/>
    <junction id=":m2b_9_0" type="internal" x="465.89" y="180.79" incLanes=":m2b_5_0 g21_m2b_1 g21_m2b_2" intLanes=":m2b_0_0 :m2b_1_0 :m2b_1_1 :m2b_7_0 :m2b_c1_0 :m2b_c2_0"/>
    <junction id=":m3a_8_0" type="internal" x="390.32" y="9.00" incLanes=":m3a_2_0" intLanes=":m3a_7_0 :m3a_c0_0"/>
    <junction id=":m3a_9_0" type="internal" x="381.42" y="-0.89" incLanes=":m3a_7_0 rb2_m3a_0 rb2_m3a_1" intLanes=":m3a_1_0 :m3a_2_0 :m3a_3_0 :m3a_3_1 :m3a_c0_0"/>
    <junction id=":m3b_8_0" type="internal" x="394.21" y="125.89" incLanes=":m3b_2_0 g10_m3b_1 g10_m3b_2" intLanes=":m3b_4_0 :m3b_5_0 :m3b_6_0 :m3b_6_1 :m3b_c0_0 :m3b_c1_0"/>
    <junction id=":m3b_9_0" type="internal" x="385.18" y="114.00" incLanes=":m3b_5_0" intLanes=":m3b_2_0 :m3b_c1_0 :m3b_c2_0"/>
    <junction id=":rb0_8_0" type="internal" x="161.32" y="9.00" incLanes=":rb0_2_0" intLanes=":rb0_c0_0"/>
    <junction id=":rb0_9_0" type="internal" x="146.81" y="-0.89" incLanes=":rb0_7_0 rb1_rb0_0 rb1_rb0_1" intLanes=":rb0_1_0 :rb0_3_0 :rb0_3_1 :rb0_c0_0"/>
    <junction id=":rb1_9_0" type="internal" x="316.32" y="9.00" incLanes=":rb1_3_0" intLanes=":rb1_c0_0"/>
    <junction id=":rb1_10_0" type="internal" x="301.81" y="-0.89" incLanes=":rb1_8_0 m3a_rb1_0 m3a_rb1_1" intLanes=":rb1_2_0 :rb1_4_0 :rb1_4_1 :rb1_c0_0"/>
    <junction id=":rb2_8_0" type="internal" x="471.32" y="9.00" incLanes=":rb2_2_0" intLanes=":rb2_c0_0"/>
    <junction id=":rb2_9_0" type="internal" x="456.81" y="-0.89" incLanes=":rb2_7_0 rr0_rb2_0 rr0_rb2_1" intLanes=":rb2_1_0 :rb2_3_0 :rb2_3_1 :rb2_c0_0"/>
    <junction id=":rl0_8_0" type="internal" x="-0.89" y="133.19" incLanes=":rl0_2_0 rb0_rl0_0 rb0_rl0_1" intLanes=":rl0_4_0 :rl0_6_0 :rl0_6_1 :rl0_c0_0"/>
    <junction id=":rl0_9_0" type="internal" x="9.00" y="118.68" incLanes=":rl0_5_0" intLanes=":rl0_c0_0"/>
    <junction id=":rl1_9_0" type="internal" x="-0.89" y="258.19" incLanes=":rl1_2_0 rl0_rl1_0 rl0_rl1_1" intLanes=":rl1_5_0 :rl1_7_0 :rl1_7_1 :rl1_c0_0"/>
    <junction id=":rl1_10_0" type="internal" x="9.00" y="243.68" incLanes=":rl1_6_0" intLanes=":rl1_c0_0"/>
    <junction id=":rl2_8_0" type="internal" x="-0.89" y="383.19" incLanes=":rl2_2_0 rl1_rl2_0 rl1_rl2_1" intLanes=":rl2_4_0 :rl2_6_0 :rl2_6_1 :rl2_c0_0"/>
    <junction id=":rl2_9_0" type="internal" x="9.00" y="368.68" incLanes=":rl2_5_0" intLanes=":rl2_c0_0"/>
    <junction id=":rr0_8_0" type="internal" x="611.00" y="131.32" incLanes=":rr0_0_0" intLanes=":rr0_c0_0"/>
    <junction id=":rr0_9_0" type="internal" x="620.89" y="116.81" incLanes=":rr0_5_0 rr1_rr0_0 rr1_rr0_1" intLanes=":rr0_1_0 :rr0_1_1 :rr0_7_0 :rr0_c0_0"/>
    <junction id=":rr1_9_0" type="internal" x="611.00" y="256.32" incLanes=":rr1_0_0" intLanes=":rr1_c0_0"/>
    <junction id=":rr1_10_0" type="internal" x="620.89" y="241.81" incLanes=":rr1_5_0 rr2_rr1_0 rr2_rr1_1" intLanes=":rr1_1_0 :rr1_1_1 :rr1_8_0 :rr1_c0_0"/>
    <junction id=":rr2_8_0" type="internal" x="611.00" y="381.32" incLanes=":rr2_0_0" intLanes=":rr2_c0_0"/>
    <junction id=":rr2_9_0" type="internal" x="620.89" y="366.81" incLanes=":rr2_5_0 rt2_rr2_0 rt2_rr2_1" intLanes=":rr2_1_0 :rr2_1_1 :rr2_7_0 :rr2_c0_0"/>
    <junction id=":rt0_8_0" type="internal" x="163.19" y="500.89" incLanes=":rt0_2_0 rl2_rt0_0 rl2_rt0_1" intLanes=":rt0_4_0 :rt0_6_0 :rt0_6_1 :rt0_c0_0"/>
    <junction id=":rt0_9_0" type="internal" x="148.68" y="491.00" incLanes=":rt0_5_0" intLanes=":rt0_c0_0"/>
    <junction id=":rt1_9_0" type="internal" x="318.19" y="500.89" incLanes=":rt1_2_0 rt0_rt1_0 rt0_rt1_1" intLanes=":rt1_5_0 :rt1_7_0 :rt1_7_1 :rt1_c0_0"/>
    <junction id=":rt1_10_0" type="internal" x="303.68" y="491.00" incLanes=":rt1_6_0" intLanes=":rt1_c0_0"/>
    <junction id=":rt2_8_0" type="internal" x="473.19" y="500.89" incLanes=":rt2_2_0 rt1_rt2_0 rt1_rt2_1" intLanes=":rt2_4_0 :rt2_6_0 :rt2_6_1 :rt2_c0_0"/>
    <junction id=":rt2_9_0" type="internal" x="458.68" y="491.00" incLanes=":rt2_5_0" intLanes=":rt2_c0_0"/>

    <connection from="g00_g01" to="g01_m1a" fromLane="1" toLane="1" via=":g01_8_0" tl="g01" linkIndex="8" dir="r" state="o"/>
    <connection from="g00_g01" to="g01_g02" fromLane="1" toLane="1" via=":g01_9_0" tl="g01" linkIndex="9" dir="s" state="o"/>
    <connection from="g00_g01" to="g01_g02" fromLane="2" toLane="2" via=":g01_9_1" tl="g01" linkIndex="10" dir="s" state="o"/>
    <connection from="g00_g01" to="g01_rl1" fromLane="2" toLane="2" via=":g01_11_0" tl="g01" linkIndex="11" dir="l" state="o"/>
    <connection from="g00_g10" to="g10_rb1" fromLane="1" toLane="1" via=":g10_12_0" tl="g10" linkIndex="12" dir="r" state="o"/>
    <connection from="g00_g10" to="g10_m3b" fromLane="1" toLane="1" via=":g10_13_0" tl="g10" linkIndex="13" dir="s" state="o"/>
    <connection from="g00_g10" to="g10_m3b" fromLane="2" toLane="2" via=":g10_13_1" tl="g10" linkIndex="14" dir="s" state="o"/>
    <connection from="g00_g10" to="g10_m2a" fromLane="2" toLane="2" via=":g10_15_0" tl="g10" linkIndex="15" dir="l" state="o"/>
    <connection from="g00_rb0" to="rb0_rl0" fromLane="1" toLane="0" via=":rb0_0_0" dir="r" state="m"/>
    <connection from="g00_rb0" to="rb0_rb1" fromLane="2" toLane="1" via=":rb0_1_0" dir="l" state="m"/>
    <connection from="g00_rl0" to="rl0_rl1" fromLane="1" toLane="0" via=":rl0_3_0" dir="r" state="m"/>
    <connection from="g00_rl0" to="rl0_rb0" fromLane="2" toLane="1" via=":rl0_4_0" dir="l" state="m"/>
    <connection from="g01_g00" to="g00_rl0" fromLane="1" toLane="1" via=":g00_0_0" tl="g00" linkIndex="0" dir="r" state="o"/>
    <connection from="g01_g00" to="g00_rb0" fromLane="1" toLane="1" via=":g00_1_0" tl="g00" linkIndex="1" dir="s" state="o"/>
    <connection from="g01_g00" to="g00_rb0" fromLane="2" toLane="2" via=":g00_1_1" tl="g00" linkIndex="2" dir="s" state="o"/>
    <connection from="g01_g00" to="g00_g10" fromLane="2" toLane="2" via=":g00_3_0" tl="g00" linkIndex="3" dir="l" state="o"/>
    <connection from="g01_g02" to="g02_m1b" fromLane="1" toLane="1" via=":g02_8_0" tl="g02" linkIndex="8" dir="r" state="o"/>
    <connection from="g01_g02" to="g02_rt0" fromLane="1" toLane="1" via=":g02_9_0" tl="g02" linkIndex="9" dir="s" state="o"/>
    <connection from="g01_g02" to="g02_rt0" fromLane="2" toLane="2" via=":g02_9_1" tl="g02" linkIndex="10" dir="s" state="o"/>
    <connection from="g01_g02" to="g02_rl2" fromLane="2" toLane="2" via=":g02_11_0" tl="g02" linkIndex="11" dir="l" state="o"/>
    <connection from="g01_m1a" to="m1a_g11" fromLane="1" toLane="1" via=":m1a_5_0" dir="s" state="M"/>
    <connection from="g01_m1a" to="m1a_g11" fromLane="2" toLane="2" via=":m1a_5_1" dir="s" state="M"/>
    <connection from="g01_m1a" to="m1a_m1b" fromLane="2" toLane="1" via=":m1a_7_0" dir="l" state="m"/>
    <connection from="g01_rl1" to="rl1_rl2" fromLane="1" toLane="0" via=":rl1_3_0" tl="rl1" linkIndex="3" dir="r" state="o"/>
    <connection from="g01_rl1" to="rl1_rl2" fromLane="2" toLane="1" via=":rl1_3_1" tl="rl1" linkIndex="4" dir="r" state="o"/>
    <connection from="g01_rl1" to="rl1_rl0" fromLane="2" toLane="1" via=":rl1_5_0" tl="rl1" linkIndex="5" dir="l" state="o"/>
    <connection from="g02_g01" to="g01_rl1" fromLane="1" toLane="1" via=":g01_0_0" tl="g01" linkIndex="0" dir="r" state="o"/>
    <connection from="g02_g01" to="g01_g00" fromLane="1" toLane="1" via=":g01_1_0" tl="g01" linkIndex="1" dir="s" state="o"/>
    <connection from="g02_g01" to="g01_g00" fromLane="2" toLane="2" via=":g01_1_1" tl="g01" linkIndex="2" dir="s" state="o"/>
    <connection from="g02_g01" to="g01_m1a" fromLane="2" toLane="2" via=":g01_3_0" tl="g01" linkIndex="3" dir="l" state="o"/>
    <connection from="g02_m1b" to="m1b_m1a" fromLane="1" toLane="1" via=":m1b_5_0" dir="r" state="m"/>
    <connection from="g02_m1b" to="m1b_g12" fromLane="1" toLane="1" via=":m1b_6_0" dir="s" state="M"/>
    <connection from="g02_m1b" to="m1b_g12" fromLane="2" toLane="2" via=":m1b_6_1" dir="s" state="M"/>
    <connection from="g02_rl2" to="rl2_rt0" fromLane="1" toLane="0" via=":rl2_3_0" dir="r" state="m"/>
    <connection from="g02_rl2" to="rl2_rl1" fromLane="2" toLane="1" via=":rl2_4_0" dir="l" state="m"/>
    <connection from="g02_rt0" to="rt0_rt1" fromLane="1" toLane="0" via=":rt0_3_0" dir="r" state="m"/>
    <connection from="g02_rt0" to="rt0_rl2" fromLane="2" toLane="1" via=":rt0_4_0" dir="l" state="m"/>
    <connection from="g10_g00" to="g00_g01" fromLane="1" toLane="1" via=":g00_4_0" tl="g00" linkIndex="4" dir="r" state="o"/>
    <connection from="g10_g00" to="g00_rl0" fromLane="1" toLane="1" via=":g00_5_0" tl="g00" linkIndex="5" dir="s" state="o"/>
    <connection from="g10_g00" to="g00_rl0" fromLane="2" toLane="2" via=":g00_5_1" tl="g00" linkIndex="6" dir="s" state="o"/>
    <connection from="g10_g00" to="g00_rb0" fromLane="2" toLane="2" via=":g00_7_0" tl="g00" linkIndex="7" dir="l" state="o"/>
    <connection from="g10_m2a" to="m2a_m2b" fromLane="1" toLane="1" via=":m2a_5_0" dir="r" state="m"/>
    <connection from="g10_m2a" to="m2a_g11" fromLane="1" toLane="1" via=":m2a_6_0" dir="s" state="M"/>
    <connection from="g10_m2a" to="m2a_g11" fromLane="2" toLane="2" via=":m2a_6_1" dir="s" state="M"/>
    <connection from="g10_m3b" to="m3b_m3a" fromLane="1" toLane="1" via=":m3b_5_0" dir="r" state="m"/>
    <connection from="g10_m3b" to="m3b_g20" fromLane="1" toLane="1" via=":m3b_6_0" dir="s" state="M"/>
    <connection from="g10_m3b" to="m3b_g20" fromLane="2" toLane="2" via=":m3b_6_1" dir="s" state="M"/>
    <connection from="g10_rb1" to="rb1_rb0" fromLane="1" toLane="0" via=":rb1_0_0" tl="rb1" linkIndex="0" dir="r" state="o"/>
    <connection from="g10_rb1" to="rb1_rb0" fromLane="2" toLane="1" via=":rb1_0_1" tl="rb1" linkIndex="1" dir="r" state="o"/>
    <connection from="g10_rb1" to="rb1_m3a" fromLane="2" toLane="1" via=":rb1_2_0" tl="rb1" linkIndex="2" dir="l" state="o"/>
    <connection from="g11_g12" to="g12_g22" fromLane="1" toLane="1" via=":g12_8_0" tl="g12" linkIndex="8" dir="r" state="o"/>
    <connection from="g11_g12" to="g12_rt1" fromLane="1" toLane="1" via=":g12_9_0" tl="g12" linkIndex="9" dir="s" state="o"/>
    <connection from="g11_g12" to="g12_rt1" fromLane="2" toLane="2" via=":g12_9_1" tl="g12" linkIndex="10" dir="s" state="o"/>
    <connection from="g11_g12" to="g12_m1b" fromLane="2" toLane="2" via=":g12_11_0" tl="g12" linkIndex="11" dir="l" state="o"/>
    <connection from="g11_g21" to="g21_m2b" fromLane="1" toLane="1" via=":g21_12_0" tl="g21" linkIndex="12" dir="r" state="o"/>
    <connection from="g11_g21" to="g21_rr1" fromLane="1" toLane="1" via=":g21_13_0" tl="g21" linkIndex="13" dir="s" state="o"/>
    <connection from="g11_g21" to="g21_rr1" fromLane="2" toLane="2" via=":g21_13_1" tl="g21" linkIndex="14" dir="s" state="o"/>
    <connection from="g11_g21" to="g21_g22" fromLane="2" toLane="2" via=":g21_15_0" tl="g21" linkIndex="15" dir="l" state="o"/>
    <connection from="g11_m1a" to="m1a_m1b" fromLane="1" toLane="1" via=":m1a_2_0" dir="r" state="m"/>
    <connection from="g11_m1a" to="m1a_g01" fromLane="1" toLane="1" via=":m1a_3_0" dir="s" state="M"/>
    <connection from="g11_m1a" to="m1a_g01" fromLane="2" toLane="2" via=":m1a_3_1" dir="s" state="M"/>
    <connection from="g11_m2a" to="m2a_g10" fromLane="1" toLane="1" via=":m2a_0_0" dir="s" state="M"/>
    <connection from="g11_m2a" to="m2a_g10" fromLane="2" toLane="2" via=":m2a_0_1" dir="s" state="M"/>
    <connection from="g11_m2a" to="m2a_m2b" fromLane="2" toLane="1" via=":m2a_2_0" dir="l" state="m"/>
    <connection from="g12_g11" to="g11_m1a" fromLane="1" toLane="1" via=":g11_0_0" tl="g11" linkIndex="0" dir="r" state="o"/>
    <connection from="g12_g11" to="g11_m2a" fromLane="1" toLane="1" via=":g11_1_0" tl="g11" linkIndex="1" dir="s" state="o"/>
    <connection from="g12_g11" to="g11_m2a" fromLane="2" toLane="2" via=":g11_1_1" tl="g11" linkIndex="2" dir="s" state="o"/>
    <connection from="g12_g11" to="g11_g21" fromLane="2" toLane="2" via=":g11_3_0" tl="g11" linkIndex="3" dir="l" state="o"/>
    <connection from="g12_g22" to="g22_g21" fromLane="1" toLane="1" via=":g22_12_0" tl="g22" linkIndex="12" dir="r" state="o"/>
    <connection from="g12_g22" to="g22_rr2" fromLane="1" toLane="1" via=":g22_13_0" tl="g22" linkIndex="13" dir="s" state="o"/>
    <connection from="g12_g22" to="g22_rr2" fromLane="2" toLane="2" via=":g22_13_1" tl="g22" linkIndex="14" dir="s" state="o"/>
    <connection from="g12_g22" to="g22_rt2" fromLane="2" toLane="2" via=":g22_15_0" tl="g22" linkIndex="15" dir="l" state="o"/>
    <connection from="g12_m1b" to="m1b_g02" fromLane="1" toLane="1" via=":m1b_0_0" dir="s" state="M"/>
    <connection from="g12_m1b" to="m1b_g02" fromLane="2" toLane="2" via=":m1b_0_1" dir="s" state="M"/>
    <connection from="g12_m1b" to="m1b_m1a" fromLane="2" toLane="1" via=":m1b_2_0" dir="l" state="m"/>
    <connection from="g12_rt1" to="rt1_rt2" fromLane="1" toLane="0" via=":rt1_3_0" tl="rt1" linkIndex="3" dir="r" state="o"/>
    <connection from="g12_rt1" to="rt1_rt2" fromLane="2" toLane="1" via=":rt1_3_1" tl="rt1" linkIndex="4" dir="r" state="o"/>
    <connection from="g12_rt1" to="rt1_rt0" fromLane="2" toLane="1" via=":rt1_5_0" tl="rt1" linkIndex="5" dir="l" state="o"/>
    <connection from="g20_m2b" to="m2b_g21" fromLane="1" toLane="1" via=":m2b_3_0" dir="s" state="M"/>
    <connection from="g20_m2b" to="m2b_g21" fromLane="2" toLane="2" via=":m2b_3_1" dir="s" state="M"/>
    <connection from="g20_m2b" to="m2b_m2a" fromLane="2" toLane="1" via=":m2b_5_0" dir="l" state="m"/>
    <connection from="g20_m3b" to="m3b_g10" fromLane="1" toLane="1" via=":m3b_0_0" dir="s" state="M"/>
    <connection from="g20_m3b" to="m3b_g10" fromLane="2" toLane="2" via=":m3b_0_1" dir="s" state="M"/>
    <connection from="g20_m3b" to="m3b_m3a" fromLane="2" toLane="1" via=":m3b_2_0" dir="l" state="m"/>
    <connection from="g20_rb2" to="rb2_m3a" fromLane="1" toLane="0" via=":rb2_0_0" dir="r" state="m"/>
    <connection from="g20_rb2" to="rb2_rr0" fromLane="2" toLane="1" via=":rb2_1_0" dir="l" state="m"/>
    <connection from="g20_rr0" to="rr0_rb2" fromLane="1" toLane="0" via=":rr0_6_0" dir="r" state="m"/>
    <connection from="g20_rr0" to="rr0_rr1" fromLane="2" toLane="1" via=":rr0_7_0" dir="l" state="m"/>
    <connection from="g21_g11" to="g11_g12" fromLane="1" toLane="1" via=":g11_4_0" tl="g11" linkIndex="4" dir="r" state="o"/>
    <connection from="g21_g11" to="g11_m1a" fromLane="1" toLane="1" via=":g11_5_0" tl="g11" linkIndex="5" dir="s" state="o"/>
    <connection from="g21_g11" to="g11_m1a" fromLane="2" toLane="2" via=":g11_5_1" tl="g11" linkIndex="6" dir="s" state="o"/>
    <connection from="g21_g11" to="g11_m2a" fromLane="2" toLane="2" via=":g11_7_0" tl="g11" linkIndex="7" dir="l" state="o"/>
    <connection from="g21_g22" to="g22_rr2" fromLane="1" toLane="1" via=":g22_8_0" tl="g22" linkIndex="8" dir="r" state="o"/>
    <connection from="g21_g22" to="g22_rt2" fromLane="1" toLane="1" via=":g22_9_0" tl="g22" linkIndex="9" dir="s" state="o"/>
    <connection from="g21_g22" to="g22_rt2" fromLane="2" toLane="2" via=":g22_9_1" tl="g22" linkIndex="10" dir="s" state="o"/>
    <connection from="g21_g22" to="g22_g12" fromLane="2" toLane="2" via=":g22_11_0" tl="g22" linkIndex="11" dir="l" state="o"/>
    <connection from="g21_m2b" to="m2b_m2a" fromLane="1" toLane="1" via=":m2b_0_0" dir="r" state="m"/>
    <connection from="g21_m2b" to="m2b_g20" fromLane="1" toLane="1" via=":m2b_1_0" dir="s" state="M"/>
    <connection from="g21_m2b" to="m2b_g20" fromLane="2" toLane="2" via=":m2b_1_1" dir="s" state="M"/>
    <connection from="g21_rr1" to="rr1_rr0" fromLane="1" toLane="0" via=":rr1_6_0" tl="rr1" linkIndex="6" dir="r" state="o"/>
    <connection from="g21_rr1" to="rr1_rr0" fromLane="2" toLane="1" via=":rr1_6_1" tl="rr1" linkIndex="7" dir="r" state="o"/>
    <connection from="g21_rr1" to="rr1_rr2" fromLane="2" toLane="1" via=":rr1_8_0" tl="rr1" linkIndex="8" dir="l" state="o"/>
    <connection from="g22_g12" to="g12_rt1" fromLane="1" toLane="1" via=":g12_4_0" tl="g12" linkIndex="4" dir="r" state="o"/>
    <connection from="g22_g12" to="g12_m1b" fromLane="1" toLane="1" via=":g12_5_0" tl="g12" linkIndex="5" dir="s" state="o"/>
    <connection from="g22_g12" to="g12_m1b" fromLane="2" toLane="2" via=":g12_5_1" tl="g12" linkIndex="6" dir="s" state="o"/>
    <connection from="g22_g12" to="g12_g11" fromLane="2" toLane="2" via=":g12_7_0" tl="g12" linkIndex="7" dir="l" state="o"/>
    <connection from="g22_g21" to="g21_g11" fromLane="1" toLane="1" via=":g21_0_0" tl="g21" linkIndex="0" dir="r" state="o"/>
    <connection from="g22_g21" to="g21_m2b" fromLane="1" toLane="1" via=":g21_1_0" tl="g21" linkIndex="1" dir="s" state="o"/>
    <connection from="g22_g21" to="g21_m2b" fromLane="2" toLane="2" via=":g21_1_1" tl="g21" linkIndex="2" dir="s" state="o"/>
    <connection from="g22_g21" to="g21_rr1" fromLane="2" toLane="2" via=":g21_3_0" tl="g21" linkIndex="3" dir="l" state="o"/>
    <connection from="g22_rr2" to="rr2_rr1" fromLane="1" toLane="0" via=":rr2_6_0" dir="r" state="m"/>
    <connection from="g22_rr2" to="rr2_rt2" fromLane="2" toLane="1" via=":rr2_7_0" dir="l" state="m"/>
    <connection from="g22_rt2" to="rt2_rr2" fromLane="1" toLane="0" via=":rt2_3_0" dir="r" state="m"/>
    <connection from="g22_rt2" to="rt2_rt1" fromLane="2" toLane="1" via=":rt2_4_0" dir="l" state="m"/>
    <connection from="m1a_g01" to="g01_g02" fromLane="1" toLane="1" via=":g01_4_0" tl="g01" linkIndex="4" dir="r" state="o"/>
    <connection from="m1a_g01" to="g01_rl1" fromLane="1" toLane="1" via=":g01_5_0" tl="g01" linkIndex="5" dir="s" state="o"/>
    <connection from="m1a_g01" to="g01_rl1" fromLane="2" toLane="2" via=":g01_5_1" tl="g01" linkIndex="6" dir="s" state="o"/>
    <connection from="m1a_g01" to="g01_g00" fromLane="2" toLane="2" via=":g01_7_0" tl="g01" linkIndex="7" dir="l" state="o"/>
    <connection from="m1a_g11" to="g11_m2a" fromLane="1" toLane="1" via=":g11_12_0" tl="g11" linkIndex="12" dir="r" state="o"/>
    <connection from="m1a_g11" to="g11_g21" fromLane="1" toLane="1" via=":g11_13_0" tl="g11" linkIndex="13" dir="s" state="o"/>
    <connection from="m1a_g11" to="g11_g21" fromLane="2" toLane="2" via=":g11_13_1" tl="g11" linkIndex="14" dir="s" state="o"/>
    <connection from="m1a_g11" to="g11_g12" fromLane="2" toLane="2" via=":g11_15_0" tl="g11" linkIndex="15" dir="l" state="o"/>
    <connection from="m1a_m1b" to="m1b_g12" fromLane="1" toLane="1" via=":m1b_3_0" dir="r" state="s"/>
    <connection from="m1a_m1b" to="m1b_g02" fromLane="1" toLane="2" via=":m1b_4_0" dir="l" state="s"/>
    <connection from="m1b_g02" to="g02_rt0" fromLane="1" toLane="1" via=":g02_4_0" tl="g02" linkIndex="4" dir="r" state="o"/>
    <connection from="m1b_g02" to="g02_rl2" fromLane="1" toLane="1" via=":g02_5_0" tl="g02" linkIndex="5" dir="s" state="o"/>
    <connection from="m1b_g02" to="g02_rl2" fromLane="2" toLane="2" via=":g02_5_1" tl="g02" linkIndex="6" dir="s" state="o"/>
    <connection from="m1b_g02" to="g02_g01" fromLane="2" toLane="2" via=":g02_7_0" tl="g02" linkIndex="7" dir="l" state="o"/>
    <connection from="m1b_g12" to="g12_g11" fromLane="1" toLane="1" via=":g12_12_0" tl="g12" linkIndex="12" dir="r" state="o"/>
    <connection from="m1b_g12" to="g12_g22" fromLane="1" toLane="1" via=":g12_13_0" tl="g12" linkIndex="13" dir="s" state="o"/>
    <connection from="m1b_g12" to="g12_g22" fromLane="2" toLane="2" via=":g12_13_1" tl="g12" linkIndex="14" dir="s" state="o"/>
    <connection from="m1b_g12" to="g12_rt1" fromLane="2" toLane="2" via=":g12_15_0" tl="g12" linkIndex="15" dir="l" state="o"/>
    <connection from="m1b_m1a" to="m1a_g01" fromLane="1" toLane="1" via=":m1a_0_0" dir="r" state="s"/>
    <connection from="m1b_m1a" to="m1a_g11" fromLane="1" toLane="2" via=":m1a_1_0" dir="l" state="s"/>
    <connection from="m2a_g10" to="g10_g00" fromLane="1" toLane="1" via=":g10_0_0" tl="g10" linkIndex="0" dir="r" state="o"/>
    <connection from="m2a_g10" to="g10_rb1" fromLane="1" toLane="1" via=":g10_1_0" tl="g10" linkIndex="1" dir="s" state="o"/>
    <connection from="m2a_g10" to="g10_rb1" fromLane="2" toLane="2" via=":g10_1_1" tl="g10" linkIndex="2" dir="s" state="o"/>
    <connection from="m2a_g10" to="g10_m3b" fromLane="2" toLane="2" via=":g10_3_0" tl="g10" linkIndex="3" dir="l" state="o"/>
    <connection from="m2a_g11" to="g11_g21" fromLane="1" toLane="1" via=":g11_8_0" tl="g11" linkIndex="8" dir="r" state="o"/>
    <connection from="m2a_g11" to="g11_g12" fromLane="1" toLane="1" via=":g11_9_0" tl="g11" linkIndex="9" dir="s" state="o"/>
    <connection from="m2a_g11" to="g11_g12" fromLane="2" toLane="2" via=":g11_9_1" tl="g11" linkIndex="10" dir="s" state="o"/>
    <connection from="m2a_g11" to="g11_m1a" fromLane="2" toLane="2" via=":g11_11_0" tl="g11" linkIndex="11" dir="l" state="o"/>
    <connection from="m2a_m2b" to="m2b_g20" fromLane="1" toLane="1" via=":m2b_6_0" dir="r" state="s"/>
    <connection from="m2a_m2b" to="m2b_g21" fromLane="1" toLane="2" via=":m2b_7_0" dir="l" state="s"/>
    <connection from="m2b_g20" to="g20_m3b" fromLane="1" toLane="1" via=":g20_0_0" tl="g20" linkIndex="0" dir="r" state="o"/>
    <connection from="m2b_g20" to="g20_rb2" fromLane="1" toLane="1" via=":g20_1_0" tl="g20" linkIndex="1" dir="s" state="o"/>
    <connection from="m2b_g20" to="g20_rb2" fromLane="2" toLane="2" via=":g20_1_1" tl="g20" linkIndex="2" dir="s" state="o"/>
    <connection from="m2b_g20" to="g20_rr0" fromLane="2" toLane="2" via=":g20_3_0" tl="g20" linkIndex="3" dir="l" state="o"/>
    <connection from="m2b_g21" to="g21_rr1" fromLane="1" toLane="1" via=":g21_8_0" tl="g21" linkIndex="8" dir="r" state="o"/>
    <connection from="m2b_g21" to="g21_g22" fromLane="1" toLane="1" via=":g21_9_0" tl="g21" linkIndex="9" dir="s" state="o"/>
    <connection from="m2b_g21" to="g21_g22" fromLane="2" toLane="2" via=":g21_9_1" tl="g21" linkIndex="10" dir="s" state="o"/>
    <connection from="m2b_g21" to="g21_g11" fromLane="2" toLane="2" via=":g21_11_0" tl="g21" linkIndex="11" dir="l" state="o"/>
    <connection from="m2b_m2a" to="m2a_g11" fromLane="1" toLane="1" via=":m2a_3_0" dir="r" state="s"/>
    <connection from="m2b_m2a" to="m2a_g10" fromLane="1" toLane="2" via=":m2a_4_0" dir="l" state="s"/>
    <connection from="m3a_m3b" to="m3b_g20" fromLane="1" toLane="1" via=":m3b_3_0" dir="r" state="s"/>
    <connection from="m3a_m3b" to="m3b_g10" fromLane="1" toLane="2" via=":m3b_4_0" dir="l" state="s"/>
    <connection from="m3a_rb1" to="rb1_g10" fromLane="0" toLane="1" via=":rb1_3_0" tl="rb1" linkIndex="3" dir="r" state="o"/>
    <connection from="m3a_rb1" to="rb1_rb0" fromLane="0" toLane="0" via=":rb1_4_0" tl="rb1" linkIndex="4" dir="s" state="O"/>
    <connection from="m3a_rb1" to="rb1_rb0" fromLane="1" toLane="1" via=":rb1_4_1" tl="rb1" linkIndex="5" dir="s" state="O"/>
    <connection from="m3a_rb2" to="rb2_rr0" fromLane="0" toLane="0" via=":rb2_5_0" dir="s" state="M"/>
    <connection from="m3a_rb2" to="rb2_rr0" fromLane="1" toLane="1" via=":rb2_5_1" dir="s" state="M"/>
    <connection from="m3a_rb2" to="rb2_g20" fromLane="1" toLane="2" via=":rb2_7_0" dir="l" state="m"/>
    <connection from="m3b_g10" to="g10_m2a" fromLane="1" toLane="1" via=":g10_4_0" tl="g10" linkIndex="4" dir="r" state="o"/>
    <connection from="m3b_g10" to="g10_g00" fromLane="1" toLane="1" via=":g10_5_0" tl="g10" linkIndex="5" dir="s" state="o"/>
    <connection from="m3b_g10" to="g10_g00" fromLane="2" toLane="2" via=":g10_5_1" tl="g10" linkIndex="6" dir="s" state="o"/>
    <connection from="m3b_g10" to="g10_rb1" fromLane="2" toLane="2" via=":g10_7_0" tl="g10" linkIndex="7" dir="l" state="o"/>
    <connection from="m3b_g20" to="g20_rb2" fromLane="1" toLane="1" via=":g20_12_0" tl="g20" linkIndex="12" dir="r" state="o"/>
    <connection from="m3b_g20" to="g20_rr0" fromLane="1" toLane="1" via=":g20_13_0" tl="g20" linkIndex="13" dir="s" state="o"/>
    <connection from="m3b_g20" to="g20_rr0" fromLane="2" toLane="2" via=":g20_13_1" tl="g20" linkIndex="14" dir="s" state="o"/>
    <connection from="m3b_g20" to="g20_m2b" fromLane="2" toLane="2" via=":g20_15_0" tl="g20" linkIndex="15" dir="l" state="o"/>
    <connection from="m3b_m3a" to="m3a_rb1" fromLane="1" toLane="0" via=":m3a_0_0" dir="r" state="s"/>
    <connection from="m3b_m3a" to="m3a_rb2" fromLane="1" toLane="1" via=":m3a_1_0" dir="l" state="s"/>
    <connection from="rb0_g00" to="g00_g10" fromLane="1" toLane="1" via=":g00_8_0" tl="g00" linkIndex="8" dir="r" state="o"/>
    <connection from="rb0_g00" to="g00_g01" fromLane="1" toLane="1" via=":g00_9_0" tl="g00" linkIndex="9" dir="s" state="o"/>
    <connection from="rb0_g00" to="g00_g01" fromLane="2" toLane="2" via=":g00_9_1" tl="g00" linkIndex="10" dir="s" state="o"/>
    <connection from="rb0_g00" to="g00_rl0" fromLane="2" toLane="2" via=":g00_11_0" tl="g00" linkIndex="11" dir="l" state="o"/>
    <connection from="rb0_rb1" to="rb1_m3a" fromLane="0" toLane="0" via=":rb1_6_0" tl="rb1" linkIndex="6" dir="s" state="O"/>
    <connection from="rb0_rb1" to="rb1_m3a" fromLane="1" toLane="1" via=":rb1_6_1" tl="rb1" linkIndex="7" dir="s" state="O"/>
    <connection from="rb0_rb1" to="rb1_g10" fromLane="1" toLane="2" via=":rb1_8_0" tl="rb1" linkIndex="8" dir="l" state="o"/>
    <connection from="rb0_rl0" to="rl0_g00" fromLane="0" toLane="1" via=":rl0_5_0" dir="r" state="m"/>
    <connection from="rb0_rl0" to="rl0_rl1" fromLane="0" toLane="0" via=":rl0_6_0" dir="s" state="M"/>
    <connection from="rb0_rl0" to="rl0_rl1" fromLane="1" toLane="1" via=":rl0_6_1" dir="s" state="M"/>
    <connection from="rb1_g10" to="g10_m3b" fromLane="1" toLane="1" via=":g10_8_0" tl="g10" linkIndex="8" dir="r" state="o"/>
    <connection from="rb1_g10" to="g10_m2a" fromLane="1" toLane="1" via=":g10_9_0" tl="g10" linkIndex="9" dir="s" state="o"/>
    <connection from="rb1_g10" to="g10_m2a" fromLane="2" toLane="2" via=":g10_9_1" tl="g10" linkIndex="10" dir="s" state="o"/>
    <connection from="rb1_g10" to="g10_g00" fromLane="2" toLane="2" via=":g10_11_0" tl="g10" linkIndex="11" dir="l" state="o"/>
    <connection from="rb1_m3a" to="m3a_rb2" fromLane="0" toLane="0" via=":m3a_5_0" dir="s" state="M"/>
    <connection from="rb1_m3a" to="m3a_rb2" fromLane="1" toLane="1" via=":m3a_5_1" dir="s" state="M"/>
    <connection from="rb1_m3a" to="m3a_m3b" fromLane="1" toLane="1" via=":m3a_7_0" dir="l" state="m"/>
    <connection from="rb1_rb0" to="rb0_g00" fromLane="0" toLane="1" via=":rb0_2_0" dir="r" state="m"/>
    <connection from="rb1_rb0" to="rb0_rl0" fromLane="0" toLane="0" via=":rb0_3_0" dir="s" state="M"/>
    <connection from="rb1_rb0" to="rb0_rl0" fromLane="1" toLane="1" via=":rb0_3_1" dir="s" state="M"/>
    <connection from="rb2_g20" to="g20_rr0" fromLane="1" toLane="1" via=":g20_8_0" tl="g20" linkIndex="8" dir="r" state="o"/>
    <connection from="rb2_g20" to="g20_m2b" fromLane="1" toLane="1" via=":g20_9_0" tl="g20" linkIndex="9" dir="s" state="o"/>
    <connection from="rb2_g20" to="g20_m2b" fromLane="2" toLane="2" via=":g20_9_1" tl="g20" linkIndex="10" dir="s" state="o"/>
    <connection from="rb2_g20" to="g20_m3b" fromLane="2" toLane="2" via=":g20_11_0" tl="g20" linkIndex="11" dir="l" state="o"/>
    <connection from="rb2_m3a" to="m3a_m3b" fromLane="0" toLane="1" via=":m3a_2_0" dir="r" state="m"/>
    <connection from="rb2_m3a" to="m3a_rb1" fromLane="0" toLane="0" via=":m3a_3_0" dir="s" state="M"/>
    <connection from="rb2_m3a" to="m3a_rb1" fromLane="1" toLane="1" via=":m3a_3_1" dir="s" state="M"/>
    <connection from="rb2_rr0" to="rr0_rr1" fromLane="0" toLane="0" via=":rr0_3_0" dir="s" state="M"/>
    <connection from="rb2_rr0" to="rr0_rr1" fromLane="1" toLane="1" via=":rr0_3_1" dir="s" state="M"/>
    <connection from="rb2_rr0" to="rr0_g20" fromLane="1" toLane="2" via=":rr0_5_0" dir="l" state="m"/>
    <connection from="rl0_g00" to="g00_rb0" fromLane="1" toLane="1" via=":g00_12_0" tl="g00" linkIndex="12" dir="r" state="o"/>
    <connection from="rl0_g00" to="g00_g10" fromLane="1" toLane="1" via=":g00_13_0" tl="g00" linkIndex="13" dir="s" state="o"/>
    <connection from="rl0_g00" to="g00_g10" fromLane="2" toLane="2" via=":g00_13_1" tl="g00" linkIndex="14" dir="s" state="o"/>
    <connection from="rl0_g00" to="g00_g01" fromLane="2" toLane="2" via=":g00_15_0" tl="g00" linkIndex="15" dir="l" state="o"/>
    <connection from="rl0_rb0" to="rb0_rb1" fromLane="0" toLane="0" via=":rb0_5_0" dir="s" state="M"/>
    <connection from="rl0_rb0" to="rb0_rb1" fromLane="1" toLane="1" via=":rb0_5_1" dir="s" state="M"/>
    <connection from="rl0_rb0" to="rb0_g00" fromLane="1" toLane="2" via=":rb0_7_0" dir="l" state="m"/>
    <connection from="rl0_rl1" to="rl1_g01" fromLane="0" toLane="1" via=":rl1_6_0" tl="rl1" linkIndex="6" dir="r" state="o"/>
    <connection from="rl0_rl1" to="rl1_rl2" fromLane="0" toLane="0" via=":rl1_7_0" tl="rl1" linkIndex="7" dir="s" state="O"/>
    <connection from="rl0_rl1" to="rl1_rl2" fromLane="1" toLane="1" via=":rl1_7_1" tl="rl1" linkIndex="8" dir="s" state="O"/>
    <connection from="rl1_g01" to="g01_g00" fromLane="1" toLane="1" via=":g01_12_0" tl="g01" linkIndex="12" dir="r" state="o"/>
    <connection from="rl1_g01" to="g01_m1a" fromLane="1" toLane="1" via=":g01_13_0" tl="g01" linkIndex="13" dir="s" state="o"/>
    <connection from="rl1_g01" to="g01_m1a" fromLane="2" toLane="2" via=":g01_13_1" tl="g01" linkIndex="14" dir="s" state="o"/>
    <connection from="rl1_g01" to="g01_g02" fromLane="2" toLane="2" via=":g01_15_0" tl="g01" linkIndex="15" dir="l" state="o"/>
    <connection from="rl1_rl0" to="rl0_rb0" fromLane="0" toLane="0" via=":rl0_0_0" dir="s" state="M"/>
    <connection from="rl1_rl0" to="rl0_rb0" fromLane="1" toLane="1" via=":rl0_0_1" dir="s" state="M"/>
    <connection from="rl1_rl0" to="rl0_g00" fromLane="1" toLane="2" via=":rl0_2_0" dir="l" state="m"/>
    <connection from="rl1_rl2" to="rl2_g02" fromLane="0" toLane="1" via=":rl2_5_0" dir="r" state="m"/>
    <connection from="rl1_rl2" to="rl2_rt0" fromLane="0" toLane="0" via=":rl2_6_0" dir="s" state="M"/>
    <connection from="rl1_rl2" to="rl2_rt0" fromLane="1" toLane="1" via=":rl2_6_1" dir="s" state="M"/>
    <connection from="rl2_g02" to="g02_g01" fromLane="1" toLane="1" via=":g02_12_0" tl="g02" linkIndex="12" dir="r" state="o"/>
    <connection from="rl2_g02" to="g02_m1b" fromLane="1" toLane="1" via=":g02_13_0" tl="g02" linkIndex="13" dir="s" state="o"/>
    <connection from="rl2_g02" to="g02_m1b" fromLane="2" toLane="2" via=":g02_13_1" tl="g02" linkIndex="14" dir="s" state="o"/>
    <connection from="rl2_g02" to="g02_rt0" fromLane="2" toLane="2" via=":g02_15_0" tl="g02" linkIndex="15" dir="l" state="o"/>
    <connection from="rl2_rl1" to="rl1_rl0" fromLane="0" toLane="0" via=":rl1_0_0" tl="rl1" linkIndex="0" dir="s" state="O"/>
    <connection from="rl2_rl1" to="rl1_rl0" fromLane="1" toLane="1" via=":rl1_0_1" tl="rl1" linkIndex="1" dir="s" state="O"/>
    <connection from="rl2_rl1" to="rl1_g01" fromLane="1" toLane="2" via=":rl1_2_0" tl="rl1" linkIndex="2" dir="l" state="o"/>
    <connection from="rl2_rt0" to="rt0_g02" fromLane="0" toLane="1" via=":rt0_5_0" dir="r" state="m"/>
    <connection from="rl2_rt0" to="rt0_rt1" fromLane="0" toLane="0" via=":rt0_6_0" dir="s" state="M"/>
    <connection from="rl2_rt0" to="rt0_rt1" fromLane="1" toLane="1" via=":rt0_6_1" dir="s" state="M"/>
    <connection from="rr0_g20" to="g20_m2b" fromLane="1" toLane="1" via=":g20_4_0" tl="g20" linkIndex="4" dir="r" state="o"/>
    <connection from="rr0_g20" to="g20_m3b" fromLane="1" toLane="1" via=":g20_5_0" tl="g20" linkIndex="5" dir="s" state="o"/>
    <connection from="rr0_g20" to="g20_m3b" fromLane="2" toLane="2" via=":g20_5_1" tl="g20" linkIndex="6" dir="s" state="o"/>
    <connection from="rr0_g20" to="g20_rb2" fromLane="2" toLane="2" via=":g20_7_0" tl="g20" linkIndex="7" dir="l" state="o"/>
    <connection from="rr0_rb2" to="rb2_g20" fromLane="0" toLane="1" via=":rb2_2_0" dir="r" state="m"/>
    <connection from="rr0_rb2" to="rb2_m3a" fromLane="0" toLane="0" via=":rb2_3_0" dir="s" state="M"/>
    <connection from="rr0_rb2" to="rb2_m3a" fromLane="1" toLane="1" via=":rb2_3_1" dir="s" state="M"/>
    <connection from="rr0_rr1" to="rr1_rr2" fromLane="0" toLane="0" via=":rr1_3_0" tl="rr1" linkIndex="3" dir="s" state="O"/>
    <connection from="rr0_rr1" to="rr1_rr2" fromLane="1" toLane="1" via=":rr1_3_1" tl="rr1" linkIndex="4" dir="s" state="O"/>
    <connection from="rr0_rr1" to="rr1_g21" fromLane="1" toLane="2" via=":rr1_5_0" tl="rr1" linkIndex="5" dir="l" state="o"/>
    <connection from="rr1_g21" to="g21_g22" fromLane="1" toLane="1" via=":g21_4_0" tl="g21" linkIndex="4" dir="r" state="o"/>
    <connection from="rr1_g21" to="g21_g11" fromLane="1" toLane="1" via=":g21_5_0" tl="g21" linkIndex="5" dir="s" state="o"/>
    <connection from="rr1_g21" to="g21_g11" fromLane="2" toLane="2" via=":g21_5_1" tl="g21" linkIndex="6" dir="s" state="o"/>
    <connection from="rr1_g21" to="g21_m2b" fromLane="2" toLane="2" via=":g21_7_0" tl="g21" linkIndex="7" dir="l" state="o"/>
    <connection from="rr1_rr0" to="rr0_g20" fromLane="0" toLane="1" via=":rr0_0_0" dir="r" state="m"/>
    <connection from="rr1_rr0" to="rr0_rb2" fromLane="0" toLane="0" via=":rr0_1_0" dir="s" state="M"/>
    <connection from="rr1_rr0" to="rr0_rb2" fromLane="1" toLane="1" via=":rr0_1_1" dir="s" state="M"/>
    <connection from="rr1_rr2" to="rr2_rt2" fromLane="0" toLane="0" via=":rr2_3_0" dir="s" state="M"/>
    <connection from="rr1_rr2" to="rr2_rt2" fromLane="1" toLane="1" via=":rr2_3_1" dir="s" state="M"/>
    <connection from="rr1_rr2" to="rr2_g22" fromLane="1" toLane="2" via=":rr2_5_0" dir="l" state="m"/>
    <connection from="rr2_g22" to="g22_rt2" fromLane="1" toLane="1" via=":g22_4_0" tl="g22" linkIndex="4" dir="r" state="o"/>
    <connection from="rr2_g22" to="g22_g12" fromLane="1" toLane="1" via=":g22_5_0" tl="g22" linkIndex="5" dir="s" state="o"/>
    <connection from="rr2_g22" to="g22_g12" fromLane="2" toLane="2" via=":g22_5_1" tl="g22" linkIndex="6" dir="s" state="o"/>
    <connection from="rr2_g22" to="g22_g21" fromLane="2" toLane="2" via=":g22_7_0" tl="g22" linkIndex="7" dir="l" state="o"/>
    <connection from="rr2_rr1" to="rr1_g21" fromLane="0" toLane="1" via=":rr1_0_0" tl="rr1" linkIndex="0" dir="r" state="o"/>
    <connection from="rr2_rr1" to="rr1_rr0" fromLane="0" toLane="0" via=":rr1_1_0" tl="rr1" linkIndex="1" dir="s" state="O"/>
    <connection from="rr2_rr1" to="rr1_rr0" fromLane="1" toLane="1" via=":rr1_1_1" tl="rr1" linkIndex="2" dir="s" state="O"/>
    <connection from="rr2_rt2" to="rt2_rt1" fromLane="0" toLane="0" via=":rt2_0_0" dir="s" state="M"/>
    <connection from="rr2_rt2" to="rt2_rt1" fromLane="1" toLane="1" via=":rt2_0_1" dir="s" state="M"/>
    <connection from="rr2_rt2" to="rt2_g22" fromLane="1" toLane="2" via=":rt2_2_0" dir="l" state="m"/>
    <connection from="rt0_g02" to="g02_rl2" fromLane="1" toLane="1" via=":g02_0_0" tl="g02" linkIndex="0" dir="r" state="o"/>
    <connection from="rt0_g02" to="g02_g01" fromLane="1" toLane="1" via=":g02_1_0" tl="g02" linkIndex="1" dir="s" state="o"/>
    <connection from="rt0_g02" to="g02_g01" fromLane="2" toLane="2" via=":g02_1_1" tl="g02" linkIndex="2" dir="s" state="o"/>
    <connection from="rt0_g02" to="g02_m1b" fromLane="2" toLane="2" via=":g02_3_0" tl="g02" linkIndex="3" dir="l" state="o"/>
    <connection from="rt0_rl2" to="rl2_rl1" fromLane="0" toLane="0" via=":rl2_0_0" dir="s" state="M"/>
    <connection from="rt0_rl2" to="rl2_rl1" fromLane="1" toLane="1" via=":rl2_0_1" dir="s" state="M"/>
    <connection from="rt0_rl2" to="rl2_g02" fromLane="1" toLane="2" via=":rl2_2_0" dir="l" state="m"/>
    <connection from="rt0_rt1" to="rt1_g12" fromLane="0" toLane="1" via=":rt1_6_0" tl="rt1" linkIndex="6" dir="r" state="o"/>
    <connection from="rt0_rt1" to="rt1_rt2" fromLane="0" toLane="0" via=":rt1_7_0" tl="rt1" linkIndex="7" dir="s" state="O"/>
    <connection from="rt0_rt1" to="rt1_rt2" fromLane="1" toLane="1" via=":rt1_7_1" tl="rt1" linkIndex="8" dir="s" state="O"/>
    <connection from="rt1_g12" to="g12_m1b" fromLane="1" toLane="1" via=":g12_0_0" tl="g12" linkIndex="0" dir="r" state="o"/>
    <connection from="rt1_g12" to="g12_g11" fromLane="1" toLane="1" via=":g12_1_0" tl="g12" linkIndex="1" dir="s" state="o"/>
    <connection from="rt1_g12" to="g12_g11" fromLane="2" toLane="2" via=":g12_1_1" tl="g12" linkIndex="2" dir="s" state="o"/>
    <connection from="rt1_g12" to="g12_g22" fromLane="2" toLane="2" via=":g12_3_0" tl="g12" linkIndex="3" dir="l" state="o"/>
    <connection from="rt1_rt0" to="rt0_rl2" fromLane="0" toLane="0" via=":rt0_0_0" dir="s" state="M"/>
    <connection from="rt1_rt0" to="rt0_rl2" fromLane="1" toLane="1" via=":rt0_0_1" dir="s" state="M"/>
    <connection from="rt1_rt0" to="rt0_g02" fromLane="1" toLane="2" via=":rt0_2_0" dir="l" state="m"/>
    <connection from="rt1_rt2" to="rt2_g22" fromLane="0" toLane="1" via=":rt2_5_0" dir="r" state="m"/>
    <connection from="rt1_rt2" to="rt2_rr2" fromLane="0" toLane="0" via=":rt2_6_0" dir="s" state="M"/>
    <connection from="rt1_rt2" to="rt2_rr2" fromLane="1" toLane="1" via=":rt2_6_1" dir="s" state="M"/>
    <connection from="rt2_g22" to="g22_g12" fromLane="1" toLane="1" via=":g22_0_0" tl="g22" linkIndex="0" dir="r" state="o"/>
    <connection from="rt2_g22" to="g22_g21" fromLane="1" toLane="1" via=":g22_1_0" tl="g22" linkIndex="1" dir="s" state="o"/>
    <connection from="rt2_g22" to="g22_g21" fromLane="2" toLane="2" via=":g22_1_1" tl="g22" linkIndex="2" dir="s" state="o"/>
    <connection from="rt2_g22" to="g22_rr2" fromLane="2" toLane="2" via=":g22_3_0" tl="g22" linkIndex="3" dir="l" state="o"/>
    <connection from="rt2_rr2" to="rr2_g22" fromLane="0" toLane="1" via=":rr2_0_0" dir="r" state="m"/>
    <connection from="rt2_rr2" to="rr2_rr1" fromLane="0" toLane="0" via=":rr2_1_0" dir="s" state="M"/>
    <connection from="rt2_rr2" to="rr2_rr1" fromLane="1" toLane="1" via=":rr2_1_1" dir="s" state="M"/>
    <connection from="rt2_rt1" to="rt1_rt0" fromLane="0" toLane="0" via=":rt1_0_0" tl="rt1" linkIndex="0" dir="s" state="O"/>
    <connection from="rt2_rt1" to="rt1_rt0" fromLane="1" toLane="1" via=":rt1_0_1" tl="rt1" linkIndex="1" dir="s" state="O"/>
    <connection from="rt2_rt1" to="rt1_g12" fromLane="1" toLane="2" via=":rt1_2_0" tl="rt1" linkIndex="2" dir="l" state="o"/>

    <connection from=":g00_0" to="g00_rl0" fromLane="0" toLane="1" via=":g00_16_0" dir="r" state="m"/>
    <connection from=":g00_16" to="g00_rl0" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":g00_1" to="g00_rb0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":g00_1" to="g00_rb0" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":g00_3" to="g00_g10" fromLane="0" toLane="2" via=":g00_17_0" dir="l" state="m"/>
    <connection from=":g00_17" to="g00_g10" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":g00_4" to="g00_g01" fromLane="0" toLane="1" via=":g00_18_0" dir="r" state="m"/>
    <connection from=":g00_18" to="g00_g01" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":g00_5" to="g00_rl0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":g00_5" to="g00_rl0" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":g00_7" to="g00_rb0" fromLane="0" toLane="2" via=":g00_19_0" dir="l" state="m"/>
    <connection from=":g00_19" to="g00_rb0" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":g00_8" to="g00_g10" fromLane="0" toLane="1" via=":g00_20_0" dir="r" state="m"/>
    <connection from=":g00_20" to="g00_g10" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":g00_9" to="g00_g01" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":g00_9" to="g00_g01" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":g00_11" to="g00_rl0" fromLane="0" toLane="2" via=":g00_21_0" dir="l" state="m"/>
    <connection from=":g00_21" to="g00_rl0" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":g00_12" to="g00_rb0" fromLane="0" toLane="1" via=":g00_22_0" dir="r" state="m"/>
    <connection from=":g00_22" to="g00_rb0" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":g00_13" to="g00_g10" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":g00_13" to="g00_g10" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":g00_15" to="g00_g01" fromLane="0" toLane="2" via=":g00_23_0" dir="l" state="m"/>
    <connection from=":g00_23" to="g00_g01" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":g01_0" to="g01_rl1" fromLane="0" toLane="1" via=":g01_16_0" dir="r" state="m"/>
    <connection from=":g01_16" to="g01_rl1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":g01_1" to="g01_g00" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":g01_1" to="g01_g00" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":g01_3" to="g01_m1a" fromLane="0" toLane="2" via=":g01_17_0" dir="l" state="m"/>
    <connection from=":g01_17" to="g01_m1a" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":g01_4" to="g01_g02" fromLane="0" toLane="1" via=":g01_18_0" dir="r" state="m"/>
    <connection from=":g01_18" to="g01_g02" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":g01_5" to="g01_rl1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":g01_5" to="g01_rl1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":g01_7" to="g01_g00" fromLane="0" toLane="2" via=":g01_19_0" dir="l" state="m"/>
    <connection from=":g01_19" to="g01_g00" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":g01_8" to="g01_m1a" fromLane="0" toLane="1" via=":g01_20_0" dir="r" state="m"/>
    <connection from=":g01_20" to="g01_m1a" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":g01_9" to="g01_g02" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":g01_9" to="g01_g02" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":g01_11" to="g01_rl1" fromLane="0" toLane="2" via=":g01_21_0" dir="l" state="m"/>
    <connection from=":g01_21" to="g01_rl1" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":g01_12" to="g01_g00" fromLane="0" toLane="1" via=":g01_22_0" dir="r" state="m"/>
    <connection from=":g01_22" to="g01_g00" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":g01_13" to="g01_m1a" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":g01_13" to="g01_m1a" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":g01_15" to="g01_g02" fromLane="0" toLane="2" via=":g01_23_0" dir="l" state="m"/>
    <connection from=":g01_23" to="g01_g02" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":g02_0" to="g02_rl2" fromLane="0" toLane="1" via=":g02_16_0" dir="r" state="m"/>
    <connection from=":g02_16" to="g02_rl2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":g02_1" to="g02_g01" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":g02_1" to="g02_g01" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":g02_3" to="g02_m1b" fromLane="0" toLane="2" via=":g02_17_0" dir="l" state="m"/>
    <connection from=":g02_17" to="g02_m1b" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":g02_4" to="g02_rt0" fromLane="0" toLane="1" via=":g02_18_0" dir="r" state="m"/>
    <connection from=":g02_18" to="g02_rt0" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":g02_5" to="g02_rl2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":g02_5" to="g02_rl2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":g02_7" to="g02_g01" fromLane="0" toLane="2" via=":g02_19_0" dir="l" state="m"/>
    <connection from=":g02_19" to="g02_g01" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":g02_8" to="g02_m1b" fromLane="0" toLane="1" via=":g02_20_0" dir="r" state="m"/>
    <connection from=":g02_20" to="g02_m1b" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":g02_9" to="g02_rt0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":g02_9" to="g02_rt0" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":g02_11" to="g02_rl2" fromLane="0" toLane="2" via=":g02_21_0" dir="l" state="m"/>
    <connection from=":g02_21" to="g02_rl2" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":g02_12" to="g02_g01" fromLane="0" toLane="1" via=":g02_22_0" dir="r" state="m"/>
    <connection from=":g02_22" to="g02_g01" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":g02_13" to="g02_m1b" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":g02_13" to="g02_m1b" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":g02_15" to="g02_rt0" fromLane="0" toLane="2" via=":g02_23_0" dir="l" state="m"/>
    <connection from=":g02_23" to="g02_rt0" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":g10_0" to="g10_g00" fromLane="0" toLane="1" via=":g10_16_0" dir="r" state="m"/>
    <connection from=":g10_16" to="g10_g00" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":g10_1" to="g10_rb1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":g10_1" to="g10_rb1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":g10_3" to="g10_m3b" fromLane="0" toLane="2" via=":g10_17_0" dir="l" state="m"/>
    <connection from=":g10_17" to="g10_m3b" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":g10_4" to="g10_m2a" fromLane="0" toLane="1" via=":g10_18_0" dir="r" state="m"/>
    <connection from=":g10_18" to="g10_m2a" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":g10_5" to="g10_g00" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":g10_5" to="g10_g00" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":g10_7" to="g10_rb1" fromLane="0" toLane="2" via=":g10_19_0" dir="l" state="m"/>
    <connection from=":g10_19" to="g10_rb1" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":g10_8" to="g10_m3b" fromLane="0" toLane="1" via=":g10_20_0" dir="r" state="m"/>
    <connection from=":g10_20" to="g10_m3b" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":g10_9" to="g10_m2a" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":g10_9" to="g10_m2a" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":g10_11" to="g10_g00" fromLane="0" toLane="2" via=":g10_21_0" dir="l" state="m"/>
    <connection from=":g10_21" to="g10_g00" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":g10_12" to="g10_rb1" fromLane="0" toLane="1" via=":g10_22_0" dir="r" state="m"/>
    <connection from=":g10_22" to="g10_rb1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":g10_13" to="g10_m3b" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":g10_13" to="g10_m3b" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":g10_15" to="g10_m2a" fromLane="0" toLane="2" via=":g10_23_0" dir="l" state="m"/>
    <connection from=":g10_23" to="g10_m2a" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":g11_0" to="g11_m1a" fromLane="0" toLane="1" via=":g11_16_0" dir="r" state="m"/>
    <connection from=":g11_16" to="g11_m1a" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":g11_1" to="g11_m2a" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":g11_1" to="g11_m2a" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":g11_3" to="g11_g21" fromLane="0" toLane="2" via=":g11_17_0" dir="l" state="m"/>
    <connection from=":g11_17" to="g11_g21" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":g11_4" to="g11_g12" fromLane="0" toLane="1" via=":g11_18_0" dir="r" state="m"/>
    <connection from=":g11_18" to="g11_g12" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":g11_5" to="g11_m1a" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":g11_5" to="g11_m1a" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":g11_7" to="g11_m2a" fromLane="0" toLane="2" via=":g11_19_0" dir="l" state="m"/>
    <connection from=":g11_19" to="g11_m2a" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":g11_8" to="g11_g21" fromLane="0" toLane="1" via=":g11_20_0" dir="r" state="m"/>
    <connection from=":g11_20" to="g11_g21" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":g11_9" to="g11_g12" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":g11_9" to="g11_g12" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":g11_11" to="g11_m1a" fromLane="0" toLane="2" via=":g11_21_0" dir="l" state="m"/>
    <connection from=":g11_21" to="g11_m1a" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":g11_12" to="g11_m2a" fromLane="0" toLane="1" via=":g11_22_0" dir="r" state="m"/>
    <connection from=":g11_22" to="g11_m2a" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":g11_13" to="g11_g21" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":g11_13" to="g11_g21" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":g11_15" to="g11_g12" fromLane="0" toLane="2" via=":g11_23_0" dir="l" state="m"/>
    <connection from=":g11_23" to="g11_g12" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":g12_0" to="g12_m1b" fromLane="0" toLane="1" via=":g12_16_0" dir="r" state="m"/>
    <connection from=":g12_16" to="g12_m1b" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":g12_1" to="g12_g11" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":g12_1" to="g12_g11" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":g12_3" to="g12_g22" fromLane="0" toLane="2" via=":g12_17_0" dir="l" state="m"/>
    <connection from=":g12_17" to="g12_g22" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":g12_4" to="g12_rt1" fromLane="0" toLane="1" via=":g12_18_0" dir="r" state="m"/>
    <connection from=":g12_18" to="g12_rt1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":g12_5" to="g12_m1b" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":g12_5" to="g12_m1b" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":g12_7" to="g12_g11" fromLane="0" toLane="2" via=":g12_19_0" dir="l" state="m"/>
    <connection from=":g12_19" to="g12_g11" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":g12_8" to="g12_g22" fromLane="0" toLane="1" via=":g12_20_0" dir="r" state="m"/>
    <connection from=":g12_20" to="g12_g22" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":g12_9" to="g12_rt1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":g12_9" to="g12_rt1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":g12_11" to="g12_m1b" fromLane="0" toLane="2" via=":g12_21_0" dir="l" state="m"/>
    <connection from=":g12_21" to="g12_m1b" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":g12_12" to="g12_g11" fromLane="0" toLane="1" via=":g12_22_0" dir="r" state="m"/>
    <connection from=":g12_22" to="g12_g11" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":g12_13" to="g12_g22" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":g12_13" to="g12_g22" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":g12_15" to="g12_rt1" fromLane="0" toLane="2" via=":g12_23_0" dir="l" state="m"/>
    <connection from=":g12_23" to="g12_rt1" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":g20_0" to="g20_m3b" fromLane="0" toLane="1" via=":g20_16_0" dir="r" state="m"/>
    <connection from=":g20_16" to="g20_m3b" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":g20_1" to="g20_rb2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":g20_1" to="g20_rb2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":g20_3" to="g20_rr0" fromLane="0" toLane="2" via=":g20_17_0" dir="l" state="m"/>
    <connection from=":g20_17" to="g20_rr0" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":g20_4" to="g20_m2b" fromLane="0" toLane="1" via=":g20_18_0" dir="r" state="m"/>
    <connection from=":g20_18" to="g20_m2b" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":g20_5" to="g20_m3b" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":g20_5" to="g20_m3b" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":g20_7" to="g20_rb2" fromLane="0" toLane="2" via=":g20_19_0" dir="l" state="m"/>
    <connection from=":g20_19" to="g20_rb2" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":g20_8" to="g20_rr0" fromLane="0" toLane="1" via=":g20_20_0" dir="r" state="m"/>
    <connection from=":g20_20" to="g20_rr0" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":g20_9" to="g20_m2b" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":g20_9" to="g20_m2b" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":g20_11" to="g20_m3b" fromLane="0" toLane="2" via=":g20_21_0" dir="l" state="m"/>
    <connection from=":g20_21" to="g20_m3b" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":g20_12" to="g20_rb2" fromLane="0" toLane="1" via=":g20_22_0" dir="r" state="m"/>
    <connection from=":g20_22" to="g20_rb2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":g20_13" to="g20_rr0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":g20_13" to="g20_rr0" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":g20_15" to="g20_m2b" fromLane="0" toLane="2" via=":g20_23_0" dir="l" state="m"/>
    <connection from=":g20_23" to="g20_m2b" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":g21_0" to="g21_g11" fromLane="0" toLane="1" via=":g21_16_0" dir="r" state="m"/>
    <connection from=":g21_16" to="g21_g11" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":g21_1" to="g21_m2b" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":g21_1" to="g21_m2b" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":g21_3" to="g21_rr1" fromLane="0" toLane="2" via=":g21_17_0" dir="l" state="m"/>
    <connection from=":g21_17" to="g21_rr1" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":g21_4" to="g21_g22" fromLane="0" toLane="1" via=":g21_18_0" dir="r" state="m"/>
    <connection from=":g21_18" to="g21_g22" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":g21_5" to="g21_g11" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":g21_5" to="g21_g11" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":g21_7" to="g21_m2b" fromLane="0" toLane="2" via=":g21_19_0" dir="l" state="m"/>
    <connection from=":g21_19" to="g21_m2b" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":g21_8" to="g21_rr1" fromLane="0" toLane="1" via=":g21_20_0" dir="r" state="m"/>
    <connection from=":g21_20" to="g21_rr1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":g21_9" to="g21_g22" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":g21_9" to="g21_g22" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":g21_11" to="g21_g11" fromLane="0" toLane="2" via=":g21_21_0" dir="l" state="m"/>
    <connection from=":g21_21" to="g21_g11" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":g21_12" to="g21_m2b" fromLane="0" toLane="1" via=":g21_22_0" dir="r" state="m"/>
    <connection from=":g21_22" to="g21_m2b" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":g21_13" to="g21_rr1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":g21_13" to="g21_rr1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":g21_15" to="g21_g22" fromLane="0" toLane="2" via=":g21_23_0" dir="l" state="m"/>
    <connection from=":g21_23" to="g21_g22" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":g22_0" to="g22_g12" fromLane="0" toLane="1" via=":g22_16_0" dir="r" state="m"/>
    <connection from=":g22_16" to="g22_g12" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":g22_1" to="g22_g21" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":g22_1" to="g22_g21" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":g22_3" to="g22_rr2" fromLane="0" toLane="2" via=":g22_17_0" dir="l" state="m"/>
    <connection from=":g22_17" to="g22_rr2" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":g22_4" to="g22_rt2" fromLane="0" toLane="1" via=":g22_18_0" dir="r" state="m"/>
    <connection from=":g22_18" to="g22_rt2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":g22_5" to="g22_g12" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":g22_5" to="g22_g12" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":g22_7" to="g22_g21" fromLane="0" toLane="2" via=":g22_19_0" dir="l" state="m"/>
    <connection from=":g22_19" to="g22_g21" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":g22_8" to="g22_rr2" fromLane="0" toLane="1" via=":g22_20_0" dir="r" state="m"/>
    <connection from=":g22_20" to="g22_rr2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":g22_9" to="g22_rt2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":g22_9" to="g22_rt2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":g22_11" to="g22_g12" fromLane="0" toLane="2" via=":g22_21_0" dir="l" state="m"/>
    <connection from=":g22_21" to="g22_g12" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":g22_12" to="g22_g21" fromLane="0" toLane="1" via=":g22_22_0" dir="r" state="m"/>
    <connection from=":g22_22" to="g22_g21" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":g22_13" to="g22_rr2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":g22_13" to="g22_rr2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":g22_15" to="g22_rt2" fromLane="0" toLane="2" via=":g22_23_0" dir="l" state="m"/>
    <connection from=":g22_23" to="g22_rt2" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":m1a_0" to="m1a_g01" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":m1a_1" to="m1a_g11" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":m1a_2" to="m1a_m1b" fromLane="0" toLane="1" via=":m1a_8_0" dir="r" state="m"/>
    <connection from=":m1a_8" to="m1a_m1b" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":m1a_3" to="m1a_g01" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":m1a_3" to="m1a_g01" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":m1a_5" to="m1a_g11" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":m1a_5" to="m1a_g11" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":m1a_7" to="m1a_m1b" fromLane="0" toLane="1" via=":m1a_9_0" dir="l" state="m"/>
    <connection from=":m1a_9" to="m1a_m1b" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":m1b_0" to="m1b_g02" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":m1b_0" to="m1b_g02" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":m1b_2" to="m1b_m1a" fromLane="0" toLane="1" via=":m1b_8_0" dir="l" state="m"/>
    <connection from=":m1b_8" to="m1b_m1a" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":m1b_3" to="m1b_g12" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":m1b_4" to="m1b_g02" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":m1b_5" to="m1b_m1a" fromLane="0" toLane="1" via=":m1b_9_0" dir="r" state="m"/>
    <connection from=":m1b_9" to="m1b_m1a" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":m1b_6" to="m1b_g12" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":m1b_6" to="m1b_g12" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":m2a_0" to="m2a_g10" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":m2a_0" to="m2a_g10" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":m2a_2" to="m2a_m2b" fromLane="0" toLane="1" via=":m2a_8_0" dir="l" state="m"/>
    <connection from=":m2a_8" to="m2a_m2b" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":m2a_3" to="m2a_g11" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":m2a_4" to="m2a_g10" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":m2a_5" to="m2a_m2b" fromLane="0" toLane="1" via=":m2a_9_0" dir="r" state="m"/>
    <connection from=":m2a_9" to="m2a_m2b" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":m2a_6" to="m2a_g11" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":m2a_6" to="m2a_g11" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":m2b_0" to="m2b_m2a" fromLane="0" toLane="1" via=":m2b_8_0" dir="r" state="m"/>
    <connection from=":m2b_8" to="m2b_m2a" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":m2b_1" to="m2b_g20" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":m2b_1" to="m2b_g20" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":m2b_3" to="m2b_g21" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":m2b_3" to="m2b_g21" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":m2b_5" to="m2b_m2a" fromLane="0" toLane="1" via=":m2b_9_0" dir="l" state="m"/>
    <connection from=":m2b_9" to="m2b_m2a" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":m2b_6" to="m2b_g20" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":m2b_7" to="m2b_g21" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":m3a_0" to="m3a_rb1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":m3a_1" to="m3a_rb2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":m3a_2" to="m3a_m3b" fromLane="0" toLane="1" via=":m3a_8_0" dir="r" state="m"/>
    <connection from=":m3a_8" to="m3a_m3b" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":m3a_3" to="m3a_rb1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":m3a_3" to="m3a_rb1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":m3a_5" to="m3a_rb2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":m3a_5" to="m3a_rb2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":m3a_7" to="m3a_m3b" fromLane="0" toLane="1" via=":m3a_9_0" dir="l" state="m"/>
    <connection from=":m3a_9" to="m3a_m3b" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":m3b_0" to="m3b_g10" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":m3b_0" to="m3b_g10" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":m3b_2" to="m3b_m3a" fromLane="0" toLane="1" via=":m3b_8_0" dir="l" state="m"/>
    <connection from=":m3b_8" to="m3b_m3a" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":m3b_3" to="m3b_g20" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":m3b_4" to="m3b_g10" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":m3b_5" to="m3b_m3a" fromLane="0" toLane="1" via=":m3b_9_0" dir="r" state="m"/>
    <connection from=":m3b_9" to="m3b_m3a" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":m3b_6" to="m3b_g20" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":m3b_6" to="m3b_g20" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":rb0_0" to="rb0_rl0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":rb0_1" to="rb0_rb1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":rb0_2" to="rb0_g00" fromLane="0" toLane="1" via=":rb0_8_0" dir="r" state="m"/>
    <connection from=":rb0_8" to="rb0_g00" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":rb0_3" to="rb0_rl0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rb0_3" to="rb0_rl0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":rb0_5" to="rb0_rb1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rb0_5" to="rb0_rb1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":rb0_7" to="rb0_g00" fromLane="0" toLane="2" via=":rb0_9_0" dir="l" state="m"/>
    <connection from=":rb0_9" to="rb0_g00" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":rb1_0" to="rb1_rb0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":rb1_0" to="rb1_rb0" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":rb1_2" to="rb1_m3a" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":rb1_3" to="rb1_g10" fromLane="0" toLane="1" via=":rb1_9_0" dir="r" state="m"/>
    <connection from=":rb1_9" to="rb1_g10" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":rb1_4" to="rb1_rb0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rb1_4" to="rb1_rb0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":rb1_6" to="rb1_m3a" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rb1_6" to="rb1_m3a" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":rb1_8" to="rb1_g10" fromLane="0" toLane="2" via=":rb1_10_0" dir="l" state="m"/>
    <connection from=":rb1_10" to="rb1_g10" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":rb2_0" to="rb2_m3a" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":rb2_1" to="rb2_rr0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":rb2_2" to="rb2_g20" fromLane="0" toLane="1" via=":rb2_8_0" dir="r" state="m"/>
    <connection from=":rb2_8" to="rb2_g20" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":rb2_3" to="rb2_m3a" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rb2_3" to="rb2_m3a" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":rb2_5" to="rb2_rr0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rb2_5" to="rb2_rr0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":rb2_7" to="rb2_g20" fromLane="0" toLane="2" via=":rb2_9_0" dir="l" state="m"/>
    <connection from=":rb2_9" to="rb2_g20" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":rl0_0" to="rl0_rb0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rl0_0" to="rl0_rb0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":rl0_2" to="rl0_g00" fromLane="0" toLane="2" via=":rl0_8_0" dir="l" state="m"/>
    <connection from=":rl0_8" to="rl0_g00" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":rl0_3" to="rl0_rl1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":rl0_4" to="rl0_rb0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":rl0_5" to="rl0_g00" fromLane="0" toLane="1" via=":rl0_9_0" dir="r" state="m"/>
    <connection from=":rl0_9" to="rl0_g00" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":rl0_6" to="rl0_rl1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rl0_6" to="rl0_rl1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":rl1_0" to="rl1_rl0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rl1_0" to="rl1_rl0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":rl1_2" to="rl1_g01" fromLane="0" toLane="2" via=":rl1_9_0" dir="l" state="m"/>
    <connection from=":rl1_9" to="rl1_g01" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":rl1_3" to="rl1_rl2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":rl1_3" to="rl1_rl2" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":rl1_5" to="rl1_rl0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":rl1_6" to="rl1_g01" fromLane="0" toLane="1" via=":rl1_10_0" dir="r" state="m"/>
    <connection from=":rl1_10" to="rl1_g01" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":rl1_7" to="rl1_rl2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rl1_7" to="rl1_rl2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":rl2_0" to="rl2_rl1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rl2_0" to="rl2_rl1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":rl2_2" to="rl2_g02" fromLane="0" toLane="2" via=":rl2_8_0" dir="l" state="m"/>
    <connection from=":rl2_8" to="rl2_g02" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":rl2_3" to="rl2_rt0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":rl2_4" to="rl2_rl1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":rl2_5" to="rl2_g02" fromLane="0" toLane="1" via=":rl2_9_0" dir="r" state="m"/>
    <connection from=":rl2_9" to="rl2_g02" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":rl2_6" to="rl2_rt0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rl2_6" to="rl2_rt0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":rr0_0" to="rr0_g20" fromLane="0" toLane="1" via=":rr0_8_0" dir="r" state="m"/>
    <connection from=":rr0_8" to="rr0_g20" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":rr0_1" to="rr0_rb2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rr0_1" to="rr0_rb2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":rr0_3" to="rr0_rr1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rr0_3" to="rr0_rr1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":rr0_5" to="rr0_g20" fromLane="0" toLane="2" via=":rr0_9_0" dir="l" state="m"/>
    <connection from=":rr0_9" to="rr0_g20" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":rr0_6" to="rr0_rb2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":rr0_7" to="rr0_rr1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":rr1_0" to="rr1_g21" fromLane="0" toLane="1" via=":rr1_9_0" dir="r" state="m"/>
    <connection from=":rr1_9" to="rr1_g21" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":rr1_1" to="rr1_rr0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rr1_1" to="rr1_rr0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":rr1_3" to="rr1_rr2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rr1_3" to="rr1_rr2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":rr1_5" to="rr1_g21" fromLane="0" toLane="2" via=":rr1_10_0" dir="l" state="m"/>
    <connection from=":rr1_10" to="rr1_g21" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":rr1_6" to="rr1_rr0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":rr1_6" to="rr1_rr0" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":rr1_8" to="rr1_rr2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":rr2_0" to="rr2_g22" fromLane="0" toLane="1" via=":rr2_8_0" dir="r" state="m"/>
    <connection from=":rr2_8" to="rr2_g22" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":rr2_1" to="rr2_rr1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rr2_1" to="rr2_rr1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":rr2_3" to="rr2_rt2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rr2_3" to="rr2_rt2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":rr2_5" to="rr2_g22" fromLane="0" toLane="2" via=":rr2_9_0" dir="l" state="m"/>
    <connection from=":rr2_9" to="rr2_g22" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":rr2_6" to="rr2_rr1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":rr2_7" to="rr2_rt2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":rt0_0" to="rt0_rl2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rt0_0" to="rt0_rl2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":rt0_2" to="rt0_g02" fromLane="0" toLane="2" via=":rt0_8_0" dir="l" state="m"/>
    <connection from=":rt0_8" to="rt0_g02" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":rt0_3" to="rt0_rt1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":rt0_4" to="rt0_rl2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":rt0_5" to="rt0_g02" fromLane="0" toLane="1" via=":rt0_9_0" dir="r" state="m"/>
    <connection from=":rt0_9" to="rt0_g02" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":rt0_6" to="rt0_rt1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rt0_6" to="rt0_rt1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":rt1_0" to="rt1_rt0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rt1_0" to="rt1_rt0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":rt1_2" to="rt1_g12" fromLane="0" toLane="2" via=":rt1_9_0" dir="l" state="m"/>
    <connection from=":rt1_9" to="rt1_g12" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":rt1_3" to="rt1_rt2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":rt1_3" to="rt1_rt2" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":rt1_5" to="rt1_rt0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":rt1_6" to="rt1_g12" fromLane="0" toLane="1" via=":rt1_10_0" dir="r" state="m"/>
    <connection from=":rt1_10" to="rt1_g12" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":rt1_7" to="rt1_rt2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rt1_7" to="rt1_rt2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":rt2_0" to="rt2_rt1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rt2_0" to="rt2_rt1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":rt2_2" to="rt2_g22" fromLane="0" toLane="2" via=":rt2_8_0" dir="l" state="m"/>
    <connection from=":rt2_8" to="rt2_g22" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":rt2_3" to="rt2_rr2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":rt2_4" to="rt2_rt1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":rt2_5" to="rt2_g22" fromLane="0" toLane="1" via=":rt2_9_0" dir="r" state="m"/>
    <connection from=":rt2_9" to="rt2_g22" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":rt2_6" to="rt2_rr2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rt2_6" to="rt2_rr2" fromLane="1" toLane="1" dir="s" state="M"/>

    <connection from=":g00_c0" to=":g00_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":g00_c1" to=":g00_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":g00_c2" to=":g00_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":g00_c3" to=":g00_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":g00_w0" to=":g00_c3" fromLane="0" toLane="0" tl="g00" linkIndex="19" dir="s" state="M"/>
    <connection from=":g00_w0" to="g00_rl0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="g01_g00" to=":g00_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":g00_w1" to=":g00_c0" fromLane="0" toLane="0" tl="g00" linkIndex="16" dir="s" state="M"/>
    <connection from=":g00_w1" to="g00_g01" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="g10_g00" to=":g00_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":g00_w2" to=":g00_c1" fromLane="0" toLane="0" tl="g00" linkIndex="17" dir="s" state="M"/>
    <connection from=":g00_w2" to="g00_g10" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="rb0_g00" to=":g00_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":g00_w3" to=":g00_c2" fromLane="0" toLane="0" tl="g00" linkIndex="18" dir="s" state="M"/>
    <connection from=":g00_w3" to="g00_rb0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="rl0_g00" to=":g00_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":g01_c0" to=":g01_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":g01_c1" to=":g01_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":g01_c2" to=":g01_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":g01_c3" to=":g01_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":g01_w0" to=":g01_c3" fromLane="0" toLane="0" tl="g01" linkIndex="19" dir="s" state="M"/>
    <connection from=":g01_w0" to="g01_rl1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="g02_g01" to=":g01_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":g01_w1" to=":g01_c0" fromLane="0" toLane="0" tl="g01" linkIndex="16" dir="s" state="M"/>
    <connection from=":g01_w1" to="g01_g02" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="m1a_g01" to=":g01_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":g01_w2" to=":g01_c1" fromLane="0" toLane="0" tl="g01" linkIndex="17" dir="s" state="M"/>
    <connection from=":g01_w2" to="g01_m1a" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="g00_g01" to=":g01_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":g01_w3" to=":g01_c2" fromLane="0" toLane="0" tl="g01" linkIndex="18" dir="s" state="M"/>
    <connection from=":g01_w3" to="g01_g00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="rl1_g01" to=":g01_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":g02_c0" to=":g02_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":g02_c1" to=":g02_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":g02_c2" to=":g02_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":g02_c3" to=":g02_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":g02_w0" to=":g02_c3" fromLane="0" toLane="0" tl="g02" linkIndex="19" dir="s" state="M"/>
    <connection from=":g02_w0" to="g02_rl2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="rt0_g02" to=":g02_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":g02_w1" to=":g02_c0" fromLane="0" toLane="0" tl="g02" linkIndex="16" dir="s" state="M"/>
    <connection from=":g02_w1" to="g02_rt0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="m1b_g02" to=":g02_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":g02_w2" to=":g02_c1" fromLane="0" toLane="0" tl="g02" linkIndex="17" dir="s" state="M"/>
    <connection from=":g02_w2" to="g02_m1b" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="g01_g02" to=":g02_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":g02_w3" to=":g02_c2" fromLane="0" toLane="0" tl="g02" linkIndex="18" dir="s" state="M"/>
    <connection from=":g02_w3" to="g02_g01" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="rl2_g02" to=":g02_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":g10_c0" to=":g10_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":g10_c1" to=":g10_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":g10_c2" to=":g10_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":g10_c3" to=":g10_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":g10_w0" to=":g10_c3" fromLane="0" toLane="0" tl="g10" linkIndex="19" dir="s" state="M"/>
    <connection from=":g10_w0" to="g10_g00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="m2a_g10" to=":g10_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":g10_w1" to=":g10_c0" fromLane="0" toLane="0" tl="g10" linkIndex="16" dir="s" state="M"/>
    <connection from=":g10_w1" to="g10_m2a" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="m3b_g10" to=":g10_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":g10_w2" to=":g10_c1" fromLane="0" toLane="0" tl="g10" linkIndex="17" dir="s" state="M"/>
    <connection from=":g10_w2" to="g10_m3b" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="rb1_g10" to=":g10_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":g10_w3" to=":g10_c2" fromLane="0" toLane="0" tl="g10" linkIndex="18" dir="s" state="M"/>
    <connection from=":g10_w3" to="g10_rb1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="g00_g10" to=":g10_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":g11_c0" to=":g11_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":g11_c1" to=":g11_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":g11_c2" to=":g11_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":g11_c3" to=":g11_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":g11_w0" to=":g11_c3" fromLane="0" toLane="0" tl="g11" linkIndex="19" dir="s" state="M"/>
    <connection from=":g11_w0" to="g11_m1a" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="g12_g11" to=":g11_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":g11_w1" to=":g11_c0" fromLane="0" toLane="0" tl="g11" linkIndex="16" dir="s" state="M"/>
    <connection from=":g11_w1" to="g11_g12" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="g21_g11" to=":g11_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":g11_w2" to=":g11_c1" fromLane="0" toLane="0" tl="g11" linkIndex="17" dir="s" state="M"/>
    <connection from=":g11_w2" to="g11_g21" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="m2a_g11" to=":g11_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":g11_w3" to=":g11_c2" fromLane="0" toLane="0" tl="g11" linkIndex="18" dir="s" state="M"/>
    <connection from=":g11_w3" to="g11_m2a" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="m1a_g11" to=":g11_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":g12_c0" to=":g12_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":g12_c1" to=":g12_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":g12_c2" to=":g12_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":g12_c3" to=":g12_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":g12_w0" to=":g12_c3" fromLane="0" toLane="0" tl="g12" linkIndex="19" dir="s" state="M"/>
    <connection from=":g12_w0" to="g12_m1b" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="rt1_g12" to=":g12_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":g12_w1" to=":g12_c0" fromLane="0" toLane="0" tl="g12" linkIndex="16" dir="s" state="M"/>
    <connection from=":g12_w1" to="g12_rt1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="g22_g12" to=":g12_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":g12_w2" to=":g12_c1" fromLane="0" toLane="0" tl="g12" linkIndex="17" dir="s" state="M"/>
    <connection from=":g12_w2" to="g12_g22" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="g11_g12" to=":g12_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":g12_w3" to=":g12_c2" fromLane="0" toLane="0" tl="g12" linkIndex="18" dir="s" state="M"/>
    <connection from=":g12_w3" to="g12_g11" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="m1b_g12" to=":g12_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":g20_c0" to=":g20_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":g20_c1" to=":g20_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":g20_c2" to=":g20_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":g20_c3" to=":g20_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":g20_w0" to=":g20_c3" fromLane="0" toLane="0" tl="g20" linkIndex="19" dir="s" state="M"/>
    <connection from=":g20_w0" to="g20_m3b" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="m2b_g20" to=":g20_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":g20_w1" to=":g20_c0" fromLane="0" toLane="0" tl="g20" linkIndex="16" dir="s" state="M"/>
    <connection from=":g20_w1" to="g20_m2b" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="rr0_g20" to=":g20_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":g20_w2" to=":g20_c1" fromLane="0" toLane="0" tl="g20" linkIndex="17" dir="s" state="M"/>
    <connection from=":g20_w2" to="g20_rr0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="rb2_g20" to=":g20_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":g20_w3" to=":g20_c2" fromLane="0" toLane="0" tl="g20" linkIndex="18" dir="s" state="M"/>
    <connection from=":g20_w3" to="g20_rb2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="m3b_g20" to=":g20_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":g21_c0" to=":g21_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":g21_c1" to=":g21_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":g21_c2" to=":g21_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":g21_c3" to=":g21_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":g21_w0" to=":g21_c3" fromLane="0" toLane="0" tl="g21" linkIndex="19" dir="s" state="M"/>
    <connection from=":g21_w0" to="g21_g11" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="g22_g21" to=":g21_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":g21_w1" to=":g21_c0" fromLane="0" toLane="0" tl="g21" linkIndex="16" dir="s" state="M"/>
    <connection from=":g21_w1" to="g21_g22" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="rr1_g21" to=":g21_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":g21_w2" to=":g21_c1" fromLane="0" toLane="0" tl="g21" linkIndex="17" dir="s" state="M"/>
    <connection from=":g21_w2" to="g21_rr1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="m2b_g21" to=":g21_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":g21_w3" to=":g21_c2" fromLane="0" toLane="0" tl="g21" linkIndex="18" dir="s" state="M"/>
    <connection from=":g21_w3" to="g21_m2b" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="g11_g21" to=":g21_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":g22_c0" to=":g22_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":g22_c1" to=":g22_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":g22_c2" to=":g22_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":g22_c3" to=":g22_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":g22_w0" to=":g22_c3" fromLane="0" toLane="0" tl="g22" linkIndex="19" dir="s" state="M"/>
    <connection from=":g22_w0" to="g22_g12" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="rt2_g22" to=":g22_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":g22_w1" to=":g22_c0" fromLane="0" toLane="0" tl="g22" linkIndex="16" dir="s" state="M"/>
    <connection from=":g22_w1" to="g22_rt2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="rr2_g22" to=":g22_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":g22_w2" to=":g22_c1" fromLane="0" toLane="0" tl="g22" linkIndex="17" dir="s" state="M"/>
    <connection from=":g22_w2" to="g22_rr2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="g21_g22" to=":g22_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":g22_w3" to=":g22_c2" fromLane="0" toLane="0" tl="g22" linkIndex="18" dir="s" state="M"/>
    <connection from=":g22_w3" to="g22_g21" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="g12_g22" to=":g22_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":m1a_c0" to=":m1a_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":m1a_c1" to=":m1a_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":m1a_c2" to=":m1a_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":m1a_w0" to=":m1a_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":m1a_w0" to="m1a_g01" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="m1b_m1a" to=":m1a_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":m1a_w1" to=":m1a_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":m1a_w1" to="m1a_m1b" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="g11_m1a" to=":m1a_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":m1a_w2" to=":m1a_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":m1a_w2" to="m1a_g11" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="g01_m1a" to=":m1a_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":m1b_c0" to=":m1b_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":m1b_c1" to=":m1b_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":m1b_c2" to=":m1b_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":m1b_w0" to=":m1b_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":m1b_w0" to="m1b_g02" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="g12_m1b" to=":m1b_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":m1b_w1" to=":m1b_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":m1b_w1" to="m1b_g12" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="m1a_m1b" to=":m1b_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":m1b_w2" to=":m1b_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":m1b_w2" to="m1b_m1a" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="g02_m1b" to=":m1b_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":m2a_c0" to=":m2a_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":m2a_c1" to=":m2a_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":m2a_c2" to=":m2a_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":m2a_w0" to=":m2a_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":m2a_w0" to="m2a_g10" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="g11_m2a" to=":m2a_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":m2a_w1" to=":m2a_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":m2a_w1" to="m2a_g11" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="m2b_m2a" to=":m2a_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":m2a_w2" to=":m2a_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":m2a_w2" to="m2a_m2b" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="g10_m2a" to=":m2a_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":m2b_c0" to=":m2b_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":m2b_c1" to=":m2b_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":m2b_c2" to=":m2b_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":m2b_w0" to=":m2b_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":m2b_w0" to="m2b_m2a" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="g21_m2b" to=":m2b_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":m2b_w1" to=":m2b_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":m2b_w1" to="m2b_g21" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="g20_m2b" to=":m2b_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":m2b_w2" to=":m2b_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":m2b_w2" to="m2b_g20" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="m2a_m2b" to=":m2b_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":m3a_c0" to=":m3a_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="m3b_m3a" to=":m3a_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":m3a_w1" to=":m3a_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":m3a_w1" to="m3a_m3b" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":m3b_c0" to=":m3b_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":m3b_c1" to=":m3b_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":m3b_c2" to=":m3b_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":m3b_w0" to=":m3b_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":m3b_w0" to="m3b_g10" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="g20_m3b" to=":m3b_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":m3b_w1" to=":m3b_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":m3b_w1" to="m3b_g20" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="m3a_m3b" to=":m3b_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":m3b_w2" to=":m3b_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":m3b_w2" to="m3b_m3a" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="g10_m3b" to=":m3b_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rb0_c0" to=":rb0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="g00_rb0" to=":rb0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rb0_w1" to=":rb0_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":rb0_w1" to="rb0_g00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rb1_c0" to=":rb1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="g10_rb1" to=":rb1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rb1_w1" to=":rb1_c0" fromLane="0" toLane="0" tl="rb1" linkIndex="9" dir="s" state="M"/>
    <connection from=":rb1_w1" to="rb1_g10" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rb2_c0" to=":rb2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="g20_rb2" to=":rb2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rb2_w1" to=":rb2_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":rb2_w1" to="rb2_g20" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rl0_c0" to=":rl0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="g00_rl0" to=":rl0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rl0_w1" to=":rl0_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":rl0_w1" to="rl0_g00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rl1_c0" to=":rl1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="g01_rl1" to=":rl1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rl1_w1" to=":rl1_c0" fromLane="0" toLane="0" tl="rl1" linkIndex="9" dir="s" state="M"/>
    <connection from=":rl1_w1" to="rl1_g01" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rl2_c0" to=":rl2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="g02_rl2" to=":rl2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rl2_w1" to=":rl2_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":rl2_w1" to="rl2_g02" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rr0_c0" to=":rr0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="g20_rr0" to=":rr0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rr0_w1" to=":rr0_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":rr0_w1" to="rr0_g20" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rr1_c0" to=":rr1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="g21_rr1" to=":rr1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rr1_w1" to=":rr1_c0" fromLane="0" toLane="0" tl="rr1" linkIndex="9" dir="s" state="M"/>
    <connection from=":rr1_w1" to="rr1_g21" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rr2_c0" to=":rr2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="g22_rr2" to=":rr2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rr2_w1" to=":rr2_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":rr2_w1" to="rr2_g22" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rt0_c0" to=":rt0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="g02_rt0" to=":rt0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rt0_w1" to=":rt0_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":rt0_w1" to="rt0_g02" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rt1_c0" to=":rt1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="g12_rt1" to=":rt1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rt1_w1" to=":rt1_c0" fromLane="0" toLane="0" tl="rt1" linkIndex="9" dir="s" state="M"/>
    <connection from=":rt1_w1" to="rt1_g12" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rt2_c0" to=":rt2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="g22_rt2" to=":rt2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rt2_w1" to=":rt2_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":rt2_w1" to="rt2_g22" fromLane="0" toLane="0" dir="s" state="M"/>
</net>
