<?xml version="1.0" encoding="UTF-8"?>

<!-- town05_like.net.xml: built by harness.netbuild from networks/src/town05_like/ with netconvert 1.28.0, options: offset.disable-normalization sidewalks.guess default.sidewalk-width=2.0 crossings.guess no-turnarounds tls.default-type=static junctions.corner-detail=5 output.original-names=false xml-validation=never -->

<net version="1.20" junctionCornerDetail="5" walkingareas="true" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="0.00,0.00,620.00,500.00" origBoundary="0.00,0.00,620.00,500.00" projParameter="!"/>

    <edge id=":g00_0" function="internal">
        <lane id=":g00_0_0" index="0" disallow="pedestrian" speed="6.62" length="5.00" width="3.50" shape="149.75,136.00 149.39,133.48 148.31,131.69 148.00,131.50"/>
    </edge>
    <edge id=":g00_1" function="internal">
        <lane id=":g00_1_0" index="0" disallow="pedestrian" speed="13.89" length="22.00" width="3.50" shape="149.75,136.00 149.75,114.00"/>
        <lane id=":g00_1_1" index="1" disallow="pedestrian" speed="13.89" length="22.00" width="3.50" shape="153.25,136.00 153.25,114.00"/>
    </edge>
    <edge id=":g00_3" function="internal">
        <lane id=":g00_3_0" index="0" disallow="pedestrian" speed="9.55" length="5.63" width="3.50" shape="153.25,136.00 154.05,130.42"/>
    </edge>
    <edge id=":g00_16" function="internal">
        <lane id=":g00_16_0" index="0" disallow="pedestrian" speed="6.62" length="4.27" width="3.50" shape="148.00,131.50 146.52,130.61 144.00,130.25"/>
    </edge>
    <edge id=":g00_17" function="internal">
        <lane id=":g00_17_0" index="0" disallow="pedestrian" speed="9.55" length="14.93" width="3.50" shape="154.05,130.42 156.44,126.44 160.42,124.05 166.00,123.25"/>
    </edge>
    <edge id=":g00_4" function="internal">
        <lane id=":g00_4_0" index="0" disallow="pedestrian" speed="6.62" length="5.00" width="3.50" shape="166.00,130.25 163.48,130.61 161.69,131.69 161.50,132.00"/>
    </edge>
    <edge id=":g00_5" function="internal">
        <lane id=":g00_5_0" index="0" disallow="pedestrian" speed="13.89" length="22.00" width="3.50" shape="166.00,130.25 144.00,130.25"/>
        <lane id=":g00_5_1" index="1" disallow="pedestrian" speed="13.89" length="22.00" width="3.50" shape="166.00,126.75 144.00,126.75"/>
    </edge>
    <edge id=":g00_7" function="internal">
        <lane id=":g00_7_0" index="0" disallow="pedestrian" speed="9.55" length="5.63" width="3.50" shape="166.00,126.75 160.42,125.95"/>
    </edge>
    <edge id=":g00_18" function="internal">
        <lane id=":g00_18_0" index="0" disallow="pedestrian" speed="6.62" length="4.27" width="3.50" shape="161.50,132.00 160.61,133.48 160.25,136.00"/>
    </edge>
    <edge id=":g00_19" function="internal">
        <lane id=":g00_19_0" index="0" disallow="pedestrian" speed="9.55" length="14.93" width="3.50" shape="160.42,125.95 156.44,123.56 154.05,119.58 153.25,114.00"/>
    </edge>
    <edge id=":g00_8" function="internal">
        <lane id=":g00_8_0" index="0" disallow="pedestrian" speed="6.62" length="5.00" width="3.50" shape="160.25,114.00 160.61,116.52 161.69,118.31 162.00,118.50"/>
    </edge>
    <edge id=":g00_9" function="internal">
        <lane id=":g00_9_0" index="0" disallow="pedestrian" speed="13.89" length="22.00" width="3.50" shape="160.25,114.00 160.25,136.00"/>
        <lane id=":g00_9_1" index="1" disallow="pedestrian" speed="13.89" length="22.00" width="3.50" shape="156.75,114.00 156.75,136.00"/>
    </edge>
    <edge id=":g00_11" function="internal">
        <lane id=":g00_11_0" index="0" disallow="pedestrian" speed="9.55" length="5.63" width="3.50" shape="156.75,114.00 155.95,119.58"/>
    </edge>
    <edge id=":g00_20" function="internal">
        <lane id=":g00_20_0" index="0" disallow="pedestrian" speed="6.62" length="4.27" width="3.50" shape="162.00,118.50 163.48,119.39 166.00,119.75"/>
    </edge>
    <edge id=":g00_21" function="internal">
        <lane id=":g00_21_0" index="0" disallow="pedestrian" speed="9.55" length="14.93" width="3.50" shape="155.95,119.58 153.56,123.56 149.58,125.95 144.00,126.75"/>
    </edge>
    <edge id=":g00_12" function="internal">
        <lane id=":g00_12_0" index="0" disallow="pedestrian" speed="6.62" length="5.00" width="3.50" shape="144.00,119.75 146.52,119.39 148.31,118.31 148.50,118.00"/>
    </edge>
    <edge id=":g00_13" function="internal">
        <lane id=":g00_13_0" index="0" disallow="pedestrian" speed="13.89" length="22.00" width="3.50" shape="144.00,119.75 166.00,119.75"/>
        <lane id=":g00_13_1" index="1" disallow="pedestrian" speed="13.89" length="22.00" width="3.50" shape="144.00,123.25 166.00,123.25"/>
    </edge>
    <edge id=":g00_15" function="internal">
        <lane id=":g00_15_0" index="0" disallow="pedestrian" speed="9.55" length="5.63" width="3.50" shape="144.00,123.25 149.58,124.05"/>
    </edge>
    <edge id=":g00_22" function="internal">
        <lane id=":g00_22_0" index="0" disallow="pedestrian" speed="6.62" length="4.27" width="3.50" shape="148.50,118.00 149.39,116.52 149.75,114.00"/>
    </edge>
    <edge id=":g00_23" function="internal">
        <lane id=":g00_23_0" index="0" disallow="pedestrian" speed="9.55" length="14.93" width="3.50" shape="149.58,124.05 153.56,126.44 155.95,130.42 156.75,136.00"/>
    </edge>
    <edge id=":g00_c0" function="crossing" crossingEdges="g00_g01 g01_g00">
        <lane id=":g00_c0_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="162.00,134.00 148.00,134.00" outlineShape="162.10,136.00 147.90,136.00 144.00,132.00 144.00,134.00 146.00,136.00 148.00,136.00 144.00,132.00 166.00,132.00 164.78,132.11 163.78,132.44 163.00,133.00 162.44,133.78 162.11,134.78"/>
    </edge>
    <edge id=":g00_c1" function="crossing" crossingEdges="g00_g10 g10_g00">
        <lane id=":g00_c1_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="164.00,118.00 164.00,132.00" outlineShape="166.00,117.90 166.00,132.10 162.00,136.00 164.00,136.00 166.00,134.00 166.00,132.00 162.00,136.00 162.00,114.00 162.11,115.22 162.44,116.22 163.00,117.00 163.78,117.56 164.78,117.89"/>
    </edge>
    <edge id=":g00_c2" function="crossing" crossingEdges="g00_rb0 rb0_g00">
        <lane id=":g00_c2_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="148.00,116.00 162.00,116.00" outlineShape="147.90,114.00 162.10,114.00 166.00,118.00 166.00,116.00 164.00,114.00 162.00,114.00 166.00,118.00 144.00,118.00 145.22,117.89 146.22,117.56 147.00,117.00 147.56,116.22 147.89,115.22"/>
    </edge>
    <edge id=":g00_c3" function="crossing" crossingEdges="g00_rl0 rl0_g00">
        <lane id=":g00_c3_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="146.00,132.00 146.00,118.00" outlineShape="144.00,132.10 144.00,117.90 148.00,114.00 146.00,114.00 144.00,116.00 144.00,118.00 148.00,114.00 148.00,136.00 147.89,134.78 147.56,133.78 147.00,133.00 146.22,132.44 145.22,132.11"/>
    </edge>
    <edge id=":g00_w0" function="walkingarea">
        <lane id=":g00_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="144.00,132.00 144.00,134.00 146.00,136.00 148.00,136.00 147.89,134.78 147.56,133.78 147.00,133.00 146.22,132.44 145.22,132.11"/>
    </edge>
    <edge id=":g00_w1" function="walkingarea">
        <lane id=":g00_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="162.00,136.00 164.00,136.00 166.00,134.00 166.00,132.00 164.78,132.11 163.78,132.44 163.00,133.00 162.44,133.78 162.11,134.78"/>
    </edge>
    <edge id=":g00_w2" function="walkingarea">
        <lane id=":g00_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="166.00,118.00 166.00,116.00 164.00,114.00 162.00,114.00 162.11,115.22 162.44,116.22 163.00,117.00 163.78,117.56 164.78,117.89"/>
    </edge>
    <edge id=":g00_w3" function="walkingarea">
        <lane id=":g00_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="148.00,114.00 146.00,114.00 144.00,116.00 144.00,118.00 145.22,117.89 146.22,117.56 147.00,117.00 147.56,116.22 147.89,115.22"/>
    </edge>
    <edge id=":g01_0" function="internal">
        <lane id=":g01_0_0" index="0" disallow="pedestrian" speed="6.62" length="5.00" width="3.50" shape="149.75,261.00 149.39,258.48 148.31,256.69 148.00,256.50"/>
    </edge>
    <edge id=":g01_1" function="internal">
        <lane id=":g01_1_0" index="0" disallow="pedestrian" speed="13.89" length="22.00" width="3.50" shape="149.75,261.00 149.75,239.00"/>
        <lane id=":g01_1_1" index="1" disallow="pedestrian" speed="13.89" length="22.00" width="3.50" shape="153.25,261.00 153.25,239.00"/>
    </edge>
    <edge id=":g01_3" function="internal">
        <lane id=":g01_3_0" index="0" disallow="pedestrian" speed="9.55" length="5.63" width="3.50" shape="153.25,261.00 154.05,255.42"/>
    </edge>
    <edge id=":g01_16" function="internal">
        <lane id=":g01_16_0" index="0" disallow="pedestrian" speed="6.62" length="4.27" width="3.50" shape="148.00,256.50 146.52,255.61 144.00,255.25"/>
    </edge>
    <edge id=":g01_17" function="internal">
        <lane id=":g01_17_0" index="0" disallow="pedestrian" speed="9.55" length="14.93" width="3.50" shape="154.05,255.42 156.44,251.44 160.42,249.05 166.00,248.25"/>
    </edge>
    <edge id=":g01_4" function="internal">
        <lane id=":g01_4_0" index="0" disallow="pedestrian" speed="6.62" length="5.00" width="3.50" shape="166.00,255.25 163.48,255.61 161.69,256.69 161.50,257.00"/>
    </edge>
    <edge id=":g01_5" function="internal">
        <lane id=":g01_5_0" index="0" disallow="pedestrian" speed="13.89" length="22.00" width="3.50" shape="166.00,255.25 144.00,255.25"/>
        <lane id=":g01_5_1" index="1" disallow="pedestrian" speed="13.89" length="22.00" width="3.50" shape="166.00,251.75 144.00,251.75"/>
    </edge>
    <edge id=":g01_7" function="internal">
        <lane id=":g01_7_0" index="0" disallow="pedestrian" speed="9.55" length="5.63" width="3.50" shape="166.00,251.75 160.42,250.95"/>
    </edge>
    <edge id=":g01_18" function="internal">
        <lane id=":g01_18_0" index="0" disallow="pedestrian" speed="6.62" length="4.27" width="3.50" shape="161.50,257.00 160.61,258.48 160.25,261.00"/>
    </edge>
    <edge id=":g01_19" function="internal">
        <lane id=":g01_19_0" index="0" disallow="pedestrian" speed="9.55" length="14.93" width="3.50" shape="160.42,250.95 156.44,248.56 154.05,244.58 153.25,239.00"/>
    </edge>
    <edge id=":g01_8" function="internal">
        <lane id=":g01_8_0" index="0" disallow="pedestrian" speed="6.62" length="5.00" width="3.50" shape="160.25,239.00 160.61,241.52 161.69,243.31 162.00,243.50"/>
    </edge>
    <edge id=":g01_9" function="internal">
        <lane id=":g01_9_0" index="0" disallow="pedestrian" speed="13.89" length="22.00" width="3.50" shape="160.25,239.00 160.25,261.00"/>
        <lane id=":g01_9_1" index="1" disallow="pedestrian" speed="13.89" length="22.00" width="3.50" shape="156.75,239.00 156.75,261.00"/>
    </edge>
    <edge id=":g01_11" function="internal">
        <lane id=":g01_11_0" index="0" disallow="pedestrian" speed="9.55" length="5.63" width="3.50" shape="156.75,239.00 155.95,244.58"/>
    </edge>
    <edge id=":g01_20" function="internal">
        <lane id=":g01_20_0" index="0" disallow="pedestrian" speed="6.62" length="4.27" width="3.50" shape="162.00,243.50 163.48,244.39 166.00,244.75"/>
    </edge>
    <edge id=":g01_21" function="internal">
        <lane id=":g01_21_0" index="0" disallow="pedestrian" speed="9.55" length="14.93" width="3.50" shape="155.95,244.58 153.56,248.56 149.58,250.95 144.00,251.75"/>
    </edge>
    <edge id=":g01_12" function="internal">
        <lane id=":g01_12_0" index="0" disallow="pedestrian" speed="6.62" length="5.00" width="3.50" shape="144.00,244.75 146.52,244.39 148.31,243.31 148.50,243.00"/>
    </edge>
    <edge id=":g01_13" function="internal">
        <lane id=":g01_13_0" index="0" disallow="pedestrian" speed="13.89" length="22.00" width="3.50" shape="144.00,244.75 166.00,244.75"/>
        <lane id=":g01_13_1" index="1" disallow="pedestrian" speed="13.89" length="22.00" width="3.50" shape="144.00,248.25 166.00,248.25"/>
    </edge>
    <edge id=":g01_15" function="internal">
        <lane id=":g01_15_0" index="0" disallow="pedestrian" speed="9.55" length="5.63" width="3.50" shape="144.00,248.25 149.58,249.05"/>
    </edge>
    <edge id=":g01_22" function="internal">
        <lane id=":g01_22_0" index="0" disallow="pedestrian" speed="6.62" length="4.27" width="3.50" shape="148.50,243.00 149.39,241.52 149.75,239.00"/>
    </edge>
    <edge id=":g01_23" function="internal">
        <lane id=":g01_23_0" index="0" disallow="pedestrian" speed="9.55" length="14.93" width="3.50" shape="149.58,249.05 153.56,251.44 155.95,255.42 156.75,261.00"/>
    </edge>
    <edge id=":g01_c0" function="crossing" crossingEdges="g01_g02 g02_g01">
        <lane id=":g01_c0_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="162.00,259.00 148.00,259.00" outlineShape="162.10,261.00 147.90,261.00 144.00,257.00 144.00,259.00 146.00,261.00 148.00,261.00 144.00,257.00 166.00,257.00 164.78,257.11 163.78,257.44 163.00,258.00 162.44,258.78 162.11,259.78"/>
    </edge>
    <edge id=":g01_c1" function="crossing" crossingEdges="g01_m1a m1a_g01">
        <lane id=":g01_c1_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="164.00,243.00 164.00,257.00" outlineShape="166.00,242.90 166.00,257.00 162.00,261.00 164.00,261.00 166.00,259.00 166.00,257.00 162.00,261.00 162.00,239.00 162.11,240.22 162.44,241.22 163.00,242.00 163.78,242.56 164.78,242.89"/>
    </edge>
    <edge id=":g01_c2" function="crossing" crossingEdges="g01_g00 g00_g01">
        <lane id=":g01_c2_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="148.00,241.00 162.00,241.00" outlineShape="147.90,239.00 162.10,239.00 166.00,243.00 166.00,241.00 164.00,239.00 162.00,239.00 166.00,243.00 144.00,243.00 145.22,242.89 146.22,242.56 147.00,242.00 147.56,241.22 147.89,240.22"/>
    </edge>
    <edge id=":g01_c3" function="crossing" crossingEdges="g01_rl1 rl1_g01">
        <lane id=":g01_c3_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="146.00,257.00 146.00,243.00" outlineShape="144.00,257.00 144.00,242.90 148.00,239.00 146.00,239.00 144.00,241.00 144.00,243.00 148.00,239.00 148.00,261.00 147.89,259.78 147.56,258.78 147.00,258.00 146.22,257.44 145.22,257.11"/>
    </edge>
    <edge id=":g01_w0" function="walkingarea">
        <lane id=":g01_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="144.00,257.00 144.00,259.00 146.00,261.00 148.00,261.00 147.89,259.78 147.56,258.78 147.00,258.00 146.22,257.44 145.22,257.11"/>
    </edge>
    <edge id=":g01_w1" function="walkingarea">
        <lane id=":g01_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="162.00,261.00 164.00,261.00 166.00,259.00 166.00,257.00 164.78,257.11 163.78,257.44 163.00,258.00 162.44,258.78 162.11,259.78"/>
    </edge>
    <edge id=":g01_w2" function="walkingarea">
        <lane id=":g01_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="166.00,243.00 166.00,241.00 164.00,239.00 162.00,239.00 162.11,240.22 162.44,241.22 163.00,242.00 163.78,242.56 164.78,242.89"/>
    </edge>
    <edge id=":g01_w3" function="walkingarea">
        <lane id=":g01_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="148.00,239.00 146.00,239.00 144.00,241.00 144.00,243.00 145.22,242.89 146.22,242.56 147.00,242.00 147.56,241.22 147.89,240.22"/>
    </edge>
    <edge id=":g02_0" function="internal">
        <lane id=":g02_0_0" index="0" disallow="pedestrian" speed="6.62" length="5.00" width="3.50" shape="149.75,386.00 149.39,383.48 148.31,381.69 148.00,381.50"/>
    </edge>
    <edge id=":g02_1" function="internal">
        <lane id=":g02_1_0" index="0" disallow="pedestrian" speed="13.89" length="22.00" width="3.50" shape="149.75,386.00 149.75,364.00"/>
        <lane id=":g02_1_1" index="1" disallow="pedestrian" speed="13.89" length="22.00" width="3.50" shape="153.25,386.00 153.25,364.00"/>
    </edge>
    <edge id=":g02_3" function="internal">
        <lane id=":g02_3_0" index="0" disallow="pedestrian" speed="9.55" length="5.63" width="3.50" shape="153.25,386.00 154.05,380.42"/>
    </edge>
    <edge id=":g02_16" function="internal">
        <lane id=":g02_16_0" index="0" disallow="pedestrian" speed="6.62" length="4.27" width="3.50" shape="148.00,381.50 146.52,380.61 144.00,380.25"/>
    </edge>
    <edge id=":g02_17" function="internal">
        <lane id=":g02_17_0" index="0" disallow="pedestrian" speed="9.55" length="14.93" width="3.50" shape="154.05,380.42 156.44,376.44 160.42,374.05 166.00,373.25"/>
    </edge>
    <edge id=":g02_4" function="internal">
        <lane id=":g02_4_0" index="0" disallow="pedestrian" speed="6.62" length="5.00" width="3.50" shape="166.00,380.25 163.48,380.61 161.69,381.69 161.50,382.00"/>
    </edge>
    <edge id=":g02_5" function="internal">
        <lane id=":g02_5_0" index="0" disallow="pedestrian" speed="13.89" length="22.00" width="3.50" shape="166.00,380.25 144.00,380.25"/>
        <lane id=":g02_5_1" index="1" disallow="pedestrian" speed="13.89" length="22.00" width="3.50" shape="166.00,376.75 144.00,376.75"/>
    </edge>
    <edge id=":g02_7" function="internal">
        <lane id=":g02_7_0" index="0" disallow="pedestrian" speed="9.55" length="5.63" width="3.50" shape="166.00,376.75 160.42,375.95"/>
    </edge>
    <edge id=":g02_18" function="internal">
        <lane id=":g02_18_0" index="0" disallow="pedestrian" speed="6.62" length="4.27" width="3.50" shape="161.50,382.00 160.61,383.48 160.25,386.00"/>
    </edge>
    <edge id=":g02_19" function="internal">
        <lane id=":g02_19_0" index="0" disallow="pedestrian" speed="9.55" length="14.93" width="3.50" shape="160.42,375.95 156.44,373.56 154.05,369.58 153.25,364.00"/>
    </edge>
    <edge id=":g02_8" function="internal">
        <lane id=":g02_8_0" index="0" disallow="pedestrian" speed="6.62" length="5.00" width="3.50" shape="160.25,364.00 160.61,366.52 161.69,368.31 162.00,368.50"/>
    </edge>
    <edge id=":g02_9" function="internal">
        <lane id=":g02_9_0" index="0" disallow="pedestrian" speed="13.89" length="22.00" width="3.50" shape="160.25,364.00 160.25,386.00"/>
        <lane id=":g02_9_1" index="1" disallow="pedestrian" speed="13.89" length="22.00" width="3.50" shape="156.75,364.00 156.75,386.00"/>
    </edge>
    <edge id=":g02_11" function="internal">
        <lane id=":g02_11_0" index="0" disallow="pedestrian" speed="9.55" length="5.63" width="3.50" shape="156.75,364.00 155.95,369.58"/>
    </edge>
    <edge id=":g02_20" function="internal">
        <lane id=":g02_20_0" index="0" disallow="pedestrian" speed="6.62" length="4.27" width="3.50" shape="162.00,368.50 163.48,369.39 166.00,369.75"/>
    </edge>
    <edge id=":g02_21" function="internal">
        <lane id=":g02_21_0" index="0" disallow="pedestrian" speed="9.55" length="14.93" width="3.50" shape="155.95,369.58 153.56,373.56 149.58,375.95 144.00,376.75"/>
    </edge>
    <edge id=":g02_12" function="internal">
        <lane id=":g02_12_0" index="0" disallow="pedestrian" speed="6.62" length="5.00" width="3.50" shape="144.00,369.75 146.52,369.39 148.31,368.31 148.50,368.00"/>
    </edge>
    <edge id=":g02_13" function="internal">
        <lane id=":g02_13_0" index="0" disallow="pedestrian" speed="13.89" length="22.00" width="3.50" shape="144.00,369.75 166.00,369.75"/>
        <lane id=":g02_13_1" index="1" disallow="pedestrian" speed="13.89" length="22.00" width="3.50" shape="144.00,373.25 166.00,373.25"/>
    </edge>
    <edge id=":g02_15" function="internal">
        <lane id=":g02_15_0" index="0" disallow="pedestrian" speed="9.55" length="5.63" width="3.50" shape="144.00,373.25 149.58,374.05"/>
    </edge>
    <edge id=":g02_22" function="internal">
        <lane id=":g02_22_0" index="0" disallow="pedestrian" speed="6.62" length="4.27" width="3.50" shape="148.50,368.00 149.39,366.52 149.75,364.00"/>
    </edge>
    <edge id=":g02_23" function="internal">
        <lane id=":g02_23_0" index="0" disallow="pedestrian" speed="9.55" length="14.93" width="3.50" shape="149.58,374.05 153.56,376.44 155.95,380.42 156.75,386.00"/>
    </edge>
    <edge id=":g02_c0" function="crossing" crossingEdges="g02_rt0 rt0_g02">
        <lane id=":g02_c0_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="162.00,384.00 148.00,384.00" outlineShape="162.10,386.00 147.90,386.00 144.00,382.00 144.00,384.00 146.00,386.00 148.00,386.00 144.00,382.00 166.00,382.00 164.78,382.11 163.78,382.44 163.00,383.00 162.44,383.78 162.11,384.78"/>
    </edge>
    <edge id=":g02_c1" function="crossing" crossingEdges="g02_m1b m1b_g02">
        <lane id=":g02_c1_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="164.00,368.00 164.00,382.00" outlineShape="166.00,368.00 166.00,382.00 162.00,386.00 164.00,386.00 166.00,384.00 166.00,382.00 162.00,386.00 162.00,364.00 162.11,365.22 162.44,366.22 163.00,367.00 163.78,367.56 164.78,367.89"/>
    </edge>
    <edge id=":g02_c2" function="crossing" crossingEdges="g02_g01 g01_g02">
        <lane id=":g02_c2_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="148.00,366.00 162.00,366.00" outlineShape="147.90,364.00 162.10,364.00 166.00,368.00 166.00,366.00 164.00,364.00 162.00,364.00 166.00,368.00 144.00,368.00 145.22,367.89 146.22,367.56 147.00,367.00 147.56,366.22 147.89,365.22"/>
    </edge>
    <edge id=":g02_c3" function="crossing" crossingEdges="g02_rl2 rl2_g02">
        <lane id=":g02_c3_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="146.00,382.00 146.00,368.00" outlineShape="144.00,382.00 144.00,368.00 148.00,364.00 146.00,364.00 144.00,366.00 144.00,368.00 148.00,364.00 148.00,386.00 147.89,384.78 147.56,383.78 147.00,383.00 146.22,382.44 145.22,382.11"/>
    </edge>
    <edge id=":g02_w0" function="walkingarea">
        <lane id=":g02_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="144.00,382.00 144.00,384.00 146.00,386.00 148.00,386.00 147.89,384.78 147.56,383.78 147.00,383.00 146.22,382.44 145.22,382.11"/>
    </edge>
    <edge id=":g02_w1" function="walkingarea">
        <lane id=":g02_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="162.00,386.00 164.00,386.00 166.00,384.00 166.00,382.00 164.78,382.11 163.78,382.44 163.00,383.00 162.44,383.78 162.11,384.78"/>
    </edge>
    <edge id=":g02_w2" function="walkingarea">
        <lane id=":g02_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="166.00,368.00 166.00,366.00 164.00,364.00 162.00,364.00 162.11,365.22 162.44,366.22 163.00,367.00 163.78,367.56 164.78,367.89"/>
    </edge>
    <edge id=":g02_w3" function="walkingarea">
        <lane id=":g02_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="148.00,364.00 146.00,364.00 144.00,366.00 144.00,368.00 145.22,367.89 146.22,367.56 147.00,367.00 147.56,366.22 147.89,365.22"/>
    </edge>
    <edge id=":g10_0" function="internal">
        <lane id=":g10_0_0" index="0" disallow="pedestrian" speed="6.62" length="5.00" width="3.50" shape="304.75,136.00 304.39,133.48 303.31,131.69 303.00,131.50"/>
    </edge>
    <edge id=":g10_1" function="internal">
        <lane id=":g10_1_0" index="0" disallow="pedestrian" speed="13.89" length="22.00" width="3.50" shape="304.75,136.00 304.75,114.00"/>
        <lane id=":g10_1_1" index="1" disallow="pedestrian" speed="13.89" length="22.00" width="3.50" shape="308.25,136.00 308.25,114.00"/>
    </edge>
    <edge id=":g10_3" function="internal">
        <lane id=":g10_3_0" index="0" disallow="pedestrian" speed="9.55" length="5.63" width="3.50" shape="308.25,136.00 309.05,130.42"/>
    </edge>
    <edge id=":g10_16" function="internal">
        <lane id=":g10_16_0" index="0" disallow="pedestrian" speed="6.62" length="4.27" width="3.50" shape="303.00,131.50 301.52,130.61 299.00,130.25"/>
    </edge>
    <edge id=":g10_17" function="internal">
        <lane id=":g10_17_0" index="0" disallow="pedestrian" speed="9.55" length="14.93" width="3.50" shape="309.05,130.42 311.44,126.44 315.42,124.05 321.00,123.25"/>
    </edge>
    <edge id=":g10_4" function="internal">
        <lane id=":g10_4_0" index="0" disallow="pedestrian" speed="6.62" length="5.00" width="3.50" shape="321.00,130.25 318.48,130.61 316.69,131.69 316.50,132.00"/>
    </edge>
    <edge id=":g10_5" function="internal">
        <lane id=":g10_5_0" index="0" disallow="pedestrian" speed="13.89" length="22.00" width="3.50" shape="321.00,130.25 299.00,130.25"/>
        <lane id=":g10_5_1" index="1" disallow="pedestrian" speed="13.89" length="22.00" width="3.50" shape="321.00,126.75 299.00,126.75"/>
    </edge>
    <edge id=":g10_7" function="internal">
        <lane id=":g10_7_0" index="0" disallow="pedestrian" speed="9.55" length="5.63" width="3.50" shape="321.00,126.75 315.42,125.95"/>
    </edge>
    <edge id=":g10_18" function="internal">
        <lane id=":g10_18_0" index="0" disallow="pedestrian" speed="6.62" length="4.27" width="3.50" shape="316.50,132.00 315.61,133.48 315.25,136.00"/>
    </edge>
    <edge id=":g10_19" function="internal">
        <lane id=":g10_19_0" index="0" disallow="pedestrian" speed="9.55" length="14.93" width="3.50" shape="315.42,125.95 311.44,123.56 309.05,119.58 308.25,114.00"/>
    </edge>
    <edge id=":g10_8" function="internal">
        <lane id=":g10_8_0" index="0" disallow="pedestrian" speed="6.62" length="5.00" width="3.50" shape="315.25,114.00 315.61,116.52 316.69,118.31 317.00,118.50"/>
    </edge>
    <edge id=":g10_9" function="internal">
        <lane id=":g10_9_0" index="0" disallow="pedestrian" speed="13.89" length="22.00" width="3.50" shape="315.25,114.00 315.25,136.00"/>
        <lane id=":g10_9_1" index="1" disallow="pedestrian" speed="13.89" length="22.00" width="3.50" shape="311.75,114.00 311.75,136.00"/>
    </edge>
    <edge id=":g10_11" function="internal">
        <lane id=":g10_11_0" index="0" disallow="pedestrian" speed="9.55" length="5.63" width="3.50" shape="311.75,114.00 310.95,119.58"/>
    </edge>
    <edge id=":g10_20" function="internal">
        <lane id=":g10_20_0" index="0" disallow="pedestrian" speed="6.62" length="4.27" width="3.50" shape="317.00,118.50 318.48,119.39 321.00,119.75"/>
    </edge>
    <edge id=":g10_21" function="internal">
        <lane id=":g10_21_0" index="0" disallow="pedestrian" speed="9.55" length="14.93" width="3.50" shape="310.95,119.58 308.56,123.56 304.58,125.95 299.00,126.75"/>
    </edge>
    <edge id=":g10_12" function="internal">
        <lane id=":g10_12_0" index="0" disallow="pedestrian" speed="6.62" length="5.00" width="3.50" shape="299.00,119.75 301.52,119.39 303.31,118.31 303.50,118.00"/>
    </edge>
    <edge id=":g10_13" function="internal">
        <lane id=":g10_13_0" index="0" disallow="pedestrian" speed="13.89" length="22.00" width="3.50" shape="299.00,119.75 321.00,119.75"/>
        <lane id=":g10_13_1" index="1" disallow="pedestrian" speed="13.89" length="22.00" width="3.50" shape="299.00,123.25 321.00,123.25"/>
    </edge>
    <edge id=":g10_15" function="internal">
        <lane id=":g10_15_0" index="0" disallow="pedestrian" speed="9.55" length="5.63" width="3.50" shape="299.00,123.25 304.58,124.05"/>
    </edge>
    <edge id=":g10_22" function="internal">
        <lane id=":g10_22_0" index="0" disallow="pedestrian" speed="6.62" length="4.27" width="3.50" shape="303.50,118.00 304.39,116.52 304.75,114.00"/>
    </edge>
    <edge id=":g10_23" function="internal">
        <lane id=":g10_23_0" index="0" disallow="pedestrian" speed="9.55" length="14.93" width="3.50" shape="304.58,124.05 308.56,126.44 310.95,130.42 311.75,136.00"/>
    </edge>
    <edge id=":g10_c0" function="crossing" crossingEdges="g10_m2a m2a_g10">
        <lane id=":g10_c0_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="317.00,134.00 303.00,134.00" outlineShape="317.00,136.00 303.00,136.00 299.00,132.00 299.00,134.00 301.00,136.00 303.00,136.00 299.00,132.00 321.00,132.00 319.78,132.11 318.78,132.44 318.00,133.00 317.44,133.78 317.11,134.78"/>
    </edge>
    <edge id=":g10_c1" function="crossing" crossingEdges="g10_m3b m3b_g10">
        <lane id=":g10_c1_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="319.00,118.00 319.00,132.00" outlineShape="321.00,117.90 321.00,132.10 317.00,136.00 319.00,136.00 321.00,134.00 321.00,132.00 317.00,136.00 317.00,114.00 317.11,115.22 317.44,116.22 318.00,117.00 318.78,117.56 319.78,117.89"/>
    </edge>
    <edge id=":g10_c2" function="crossing" crossingEdges="g10_rb1 rb1_g10">
        <lane id=":g10_c2_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="303.00,116.00 317.00,116.00" outlineShape="303.00,114.00 317.00,114.00 321.00,118.00 321.00,116.00 319.00,114.00 317.00,114.00 321.00,118.00 299.00,118.00 300.22,117.89 301.22,117.56 302.00,117.00 302.56,116.22 302.89,115.22"/>
    </edge>
    <edge id=":g10_c3" function="crossing" crossingEdges="g10_g00 g00_g10">
        <lane id=":g10_c3_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="301.00,132.00 301.00,118.00" outlineShape="299.00,132.10 299.00,117.90 303.00,114.00 301.00,114.00 299.00,116.00 299.00,118.00 303.00,114.00 303.00,136.00 302.89,134.78 302.56,133.78 302.00,133.00 301.22,132.44 300.22,132.11"/>
    </edge>
    <edge id=":g10_w0" function="walkingarea">
        <lane id=":g10_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="299.00,132.00 299.00,134.00 301.00,136.00 303.00,136.00 302.89,134.78 302.56,133.78 302.00,133.00 301.22,132.44 300.22,132.11"/>
    </edge>
    <edge id=":g10_w1" function="walkingarea">
        <lane id=":g10_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="317.00,136.00 319.00,136.00 321.00,134.00 321.00,132.00 319.78,132.11 318.78,132.44 318.00,133.00 317.44,133.78 317.11,134.78"/>
    </edge>
    <edge id=":g10_w2" function="walkingarea">
        <lane id=":g10_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="321.00,118.00 321.00,116.00 319.00,114.00 317.00,114.00 317.11,115.22 317.44,116.22 318.00,117.00 318.78,117.56 319.78,117.89"/>
    </edge>
    <edge id=":g10_w3" function="walkingarea">
        <lane id=":g10_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="303.00,114.00 301.00,114.00 299.00,116.00 299.00,118.00 300.22,117.89 301.22,117.56 302.00,117.00 302.56,116.22 302.89,115.22"/>
    </edge>
    <edge id=":g11_0" function="internal">
        <lane id=":g11_0_0" index="0" disallow="pedestrian" speed="6.62" length="5.00" width="3.50" shape="304.75,261.00 304.39,258.48 303.31,256.69 303.00,256.50"/>
    </edge>
    <edge id=":g11_1" function="internal">
        <lane id=":g11_1_0" index="0" disallow="pedestrian" speed="13.89" length="22.00" width="3.50" shape="304.75,261.00 304.75,239.00"/>
        <lane id=":g11_1_1" index="1" disallow="pedestrian" speed="13.89" length="22.00" width="3.50" shape="308.25,261.00 308.25,239.00"/>
    </edge>
    <edge id=":g11_3" function="internal">
        <lane id=":g11_3_0" index="0" disallow="pedestrian" speed="9.55" length="5.63" width="3.50" shape="308.25,261.00 309.05,255.42"/>
    </edge>
    <edge id=":g11_16" function="internal">
        <lane id=":g11_16_0" index="0" disallow="pedestrian" speed="6.62" length="4.27" width="3.50" shape="303.00,256.50 301.52,255.61 299.00,255.25"/>
    </edge>
    <edge id=":g11_17" function="internal">
        <lane id=":g11_17_0" index="0" disallow="pedestrian" speed="9.55" length="14.93" width="3.50" shape="309.05,255.42 311.44,251.44 315.42,249.05 321.00,248.25"/>
    </edge>
    <edge id=":g11_4" function="internal">
        <lane id=":g11_4_0" index="0" disallow="pedestrian" speed="6.62" length="5.00" width="3.50" shape="321.00,255.25 318.48,255.61 316.69,256.69 316.50,257.00"/>
    </edge>
    <edge id=":g11_5" function="internal">
        <lane id=":g11_5_0" index="0" disallow="pedestrian" speed="13.89" length="22.00" width="3.50" shape="321.00,255.25 299.00,255.25"/>
        <lane id=":g11_5_1" index="1" disallow="pedestrian" speed="13.89" length="22.00" width="3.50" shape="321.00,251.75 299.00,251.75"/>
    </edge>
    <edge id=":g11_7" function="internal">
        <lane id=":g11_7_0" index="0" disallow="pedestrian" speed="9.55" length="5.63" width="3.50" shape="321.00,251.75 315.42,250.95"/>
    </edge>
    <edge id=":g11_18" function="internal">
        <lane id=":g11_18_0" index="0" disallow="pedestrian" speed="6.62" length="4.27" width="3.50" shape="316.50,257.00 315.61,258.48 315.25,261.00"/>
    </edge>
    <edge id=":g11_19" function="internal">
        <lane id=":g11_19_0" index="0" disallow="pedestrian" speed="9.55" length="14.93" width="3.50" shape="315.42,250.95 311.44,248.56 309.05,244.58 308.25,239.00"/>
    </edge>
    <edge id=":g11_8" function="internal">
        <lane id=":g11_8_0" index="0" disallow="pedestrian" speed="6.62" length="5.00" width="3.50" shape="315.25,239.00 315.61,241.52 316.69,243.31 317.00,243.50"/>
    </edge>
    <edge id=":g11_9" function="internal">
        <lane id=":g11_9_0" index="0" disallow="pedestrian" speed="13.89" length="22.00" width="3.50" shape="315.25,239.00 315.25,261.00"/>
        <lane id=":g11_9_1" index="1" disallow="pedestrian" speed="13.89" length="22.00" width="3.50" shape="311.75,239.00 311.75,261.00"/>
    </edge>
    <edge id=":g11_11" function="internal">
        <lane id=":g11_11_0" index="0" disallow="pedestrian" speed="9.55" length="5.63" width="3.50" shape="311.75,239.00 310.95,244.58"/>
    </edge>
    <edge id=":g11_20" function="internal">
        <lane id=":g11_20_0" index="0" disallow="pedestrian" speed="6.62" length="4.27" width="3.50" shape="317.00,243.50 318.48,244.39 321.00,244.75"/>
    </edge>
    <edge id=":g11_21" function="internal">
        <lane id=":g11_21_0" index="0" disallow="pedestrian" speed="9.55" length="14.93" width="3.50" shape="310.95,244.58 308.56,248.56 304.58,250.95 299.00,251.75"/>
    </edge>
    <edge id=":g11_12" function="internal">
        <lane id=":g11_12_0" index="0" disallow="pedestrian" speed="6.62" length="5.00" width="3.50" shape="299.00,244.75 301.52,244.39 303.31,243.31 303.50,243.00"/>
    </edge>
    <edge id=":g11_13" function="internal">
        <lane id=":g11_13_0" index="0" disallow="pedestrian" speed="13.89" length="22.00" width="3.50" shape="299.00,244.75 321.00,244.75"/>
        <lane id=":g11_13_1" index="1" disallow="pedestrian" speed="13.89" length="22.00" width="3.50" shape="299.00,248.25 321.00,248.25"/>
    </edge>
    <edge id=":g11_15" function="internal">
        <lane id=":g11_15_0" index="0" disallow="pedestrian" speed="9.55" length="5.63" width="3.50" shape="299.00,248.25 304.58,249.05"/>
    </edge>
    <edge id=":g11_22" function="internal">
        <lane id=":g11_22_0" index="0" disallow="pedestrian" speed="6.62" length="4.27" width="3.50" shape="303.50,243.00 304.39,241.52 304.75,239.00"/>
    </edge>
    <edge id=":g11_23" function="internal">
        <lane id=":g11_23_0" index="0" disallow="pedestrian" speed="9.55" length="14.93" width="3.50" shape="304.58,249.05 308.56,251.44 310.95,255.42 311.75,261.00"/>
    </edge>
    <edge id=":g11_c0" function="crossing" crossingEdges="g11_g12 g12_g11">
        <lane id=":g11_c0_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="317.00,259.00 303.00,259.00" outlineShape="317.00,261.00 303.00,261.00 299.00,257.00 299.00,259.00 301.00,261.00 303.00,261.00 299.00,257.00 321.00,257.00 319.78,257.11 318.78,257.44 318.00,258.00 317.44,258.78 317.11,259.78"/>
    </edge>
    <edge id=":g11_c1" function="crossing" crossingEdges="g11_g21 g21_g11">
        <lane id=":g11_c1_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="319.00,243.00 319.00,257.00" outlineShape="321.00,242.90 321.00,257.00 317.00,261.00 319.00,261.00 321.00,259.00 321.00,257.00 317.00,261.00 317.00,239.00 317.11,240.22 317.44,241.22 318.00,242.00 318.78,242.56 319.78,242.89"/>
    </edge>
    <edge id=":g11_c2" function="crossing" crossingEdges="g11_m2a m2a_g11">
        <lane id=":g11_c2_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="303.00,241.00 317.00,241.00" outlineShape="303.00,239.00 317.00,239.00 321.00,243.00 321.00,241.00 319.00,239.00 317.00,239.00 321.00,243.00 299.00,243.00 300.22,242.89 301.22,242.56 302.00,242.00 302.56,241.22 302.89,240.22"/>
    </edge>
    <edge id=":g11_c3" function="crossing" crossingEdges="g11_m1a m1a_g11">
        <lane id=":g11_c3_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="301.00,257.00 301.00,243.00" outlineShape="299.00,257.00 299.00,242.90 303.00,239.00 301.00,239.00 299.00,241.00 299.00,243.00 303.00,239.00 303.00,261.00 302.89,259.78 302.56,258.78 302.00,258.00 301.22,257.44 300.22,257.11"/>
    </edge>
    <edge id=":g11_w0" function="walkingarea">
        <lane id=":g11_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="299.00,257.00 299.00,259.00 301.00,261.00 303.00,261.00 302.89,259.78 302.56,258.78 302.00,258.00 301.22,257.44 300.22,257.11"/>
    </edge>
    <edge id=":g11_w1" function="walkingarea">
        <lane id=":g11_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="317.00,261.00 319.00,261.00 321.00,259.00 321.00,257.00 319.78,257.11 318.78,257.44 318.00,258.00 317.44,258.78 317.11,259.78"/>
    </edge>
    <edge id=":g11_w2" function="walkingarea">
        <lane id=":g11_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="321.00,243.00 321.00,241.00 319.00,239.00 317.00,239.00 317.11,240.22 317.44,241.22 318.00,242.00 318.78,242.56 319.78,242.89"/>
    </edge>
    <edge id=":g11_w3" function="walkingarea">
        <lane id=":g11_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="303.00,239.00 301.00,239.00 299.00,241.00 299.00,243.00 300.22,242.89 301.22,242.56 302.00,242.00 302.56,241.22 302.89,240.22"/>
    </edge>
    <edge id=":g12_0" function="internal">
        <lane id=":g12_0_0" index="0" disallow="pedestrian" speed="6.62" length="5.00" width="3.50" shape="304.75,386.00 304.39,383.48 303.31,381.69 303.00,381.50"/>
    </edge>
    <edge id=":g12_1" function="internal">
        <lane id=":g12_1_0" index="0" disallow="pedestrian" speed="13.89" length="22.00" width="3.50" shape="304.75,386.00 304.75,364.00"/>
        <lane id=":g12_1_1" index="1" disallow="pedestrian" speed="13.89" length="22.00" width="3.50" shape="308.25,386.00 308.25,364.00"/>
    </edge>
    <edge id=":g12_3" function="internal">
        <lane id=":g12_3_0" index="0" disallow="pedestrian" speed="9.55" length="5.63" width="3.50" shape="308.25,386.00 309.05,380.42"/>
    </edge>
    <edge id=":g12_16" function="internal">
        <lane id=":g12_16_0" index="0" disallow="pedestrian" speed="6.62" length="4.27" width="3.50" shape="303.00,381.50 301.52,380.61 299.00,380.25"/>
    </edge>
    <edge id=":g12_17" function="internal">
        <lane id=":g12_17_0" index="0" disallow="pedestrian" speed="9.55" length="14.93" width="3.50" shape="309.05,380.42 311.44,376.44 315.42,374.05 321.00,373.25"/>
    </edge>
    <edge id=":g12_4" function="internal">
        <lane id=":g12_4_0" index="0" disallow="pedestrian" speed="6.62" length="5.00" width="3.50" shape="321.00,380.25 318.48,380.61 316.69,381.69 316.50,382.00"/>
    </edge>
    <edge id=":g12_5" function="internal">
        <lane id=":g12_5_0" index="0" disallow="pedestrian" speed="13.89" length="22.00" width="3.50" shape="321.00,380.25 299.00,380.25"/>
        <lane id=":g12_5_1" index="1" disallow="pedestrian" speed="13.89" length="22.00" width="3.50" shape="321.00,376.75 299.00,376.75"/>
    </edge>
    <edge id=":g12_7" function="internal">
        <lane id=":g12_7_0" index="0" disallow="pedestrian" speed="9.55" length="5.63" width="3.50" shape="321.00,376.75 315.42,375.95"/>
    </edge>
    <edge id=":g12_18" function="internal">
        <lane id=":g12_18_0" index="0" disallow="pedestrian" speed="6.62" length="4.27" width="3.50" shape="316.50,382.00 315.61,383.48 315.25,386.00"/>
    </edge>
    <edge id=":g12_19" function="internal">
        <lane id=":g12_19_0" index="0" disallow="pedestrian" speed="9.55" length="14.93" width="3.50" shape="315.42,375.95 311.44,373.56 309.05,369.58 308.25,364.00"/>
    </edge>
    <edge id=":g12_8" function="internal">
        <lane id=":g12_8_0" index="0" disallow="pedestrian" speed="6.62" length="5.00" width="3.50" shape="315.25,364.00 315.61,366.52 316.69,368.31 317.00,368.50"/>
    </edge>
    <edge id=":g12_9" function="internal">
        <lane id=":g12_9_0" index="0" disallow="pedestrian" speed="13.89" length="22.00" width="3.50" shape="315.25,364.00 315.25,386.00"/>
        <lane id=":g12_9_1" index="1" disallow="pedestrian" speed="13.89" length="22.00" width="3.50" shape="311.75,364.00 311.75,386.00"/>
    </edge>
    <edge id=":g12_11" function="internal">
        <lane id=":g12_11_0" index="0" disallow="pedestrian" speed="9.55" length="5.63" width="3.50" shape="311.75,364.00 310.95,369.58"/>
    </edge>
    <edge id=":g12_20" function="internal">
        <lane id=":g12_20_0" index="0" disallow="pedestrian" speed="6.62" length="4.27" width="3.50" shape="317.00,368.50 318.48,369.39 321.00,369.75"/>
    </edge>
    <edge id=":g12_21" function="internal">
        <lane id=":g12_21_0" index="0" disallow="pedestrian" speed="9.55" length="14.93" width="3.50" shape="310.95,369.58 308.56,373.56 304.58,375.95 299.00,376.75"/>
    </edge>
    <edge id=":g12_12" function="internal">
        <lane id=":g12_12_0" index="0" disallow="pedestrian" speed="6.62" length="5.00" width="3.50" shape="299.00,369.75 301.52,369.39 303.31,368.31 303.50,368.00"/>
    </edge>
    <edge id=":g12_13" function="internal">
        <lane id=":g12_13_0" index="0" disallow="pedestrian" speed="13.89" length="22.00" width="3.50" shape="299.00,369.75 321.00,369.75"/>
        <lane id=":g12_13_1" index="1" disallow="pedestrian" speed="13.89" length="22.00" width="3.50" shape="299.00,373.25 321.00,373.25"/>
    </edge>
    <edge id=":g12_15" function="internal">
        <lane id=":g12_15_0" index="0" disallow="pedestrian" speed="9.55" length="5.63" width="3.50" shape="299.00,373.25 304.58,374.05"/>
    </edge>
    <edge id=":g12_22" function="internal">
        <lane id=":g12_22_0" index="0" disallow="pedestrian" speed="6.62" length="4.27" width="3.50" shape="303.50,368.00 304.39,366.52 304.75,364.00"/>
    </edge>
    <edge id=":g12_23" function="internal">
        <lane id=":g12_23_0" index="0" disallow="pedestrian" speed="9.55" length="14.93" width="3.50" shape="304.58,374.05 308.56,376.44 310.95,380.42 311.75,386.00"/>
    </edge>
    <edge id=":g12_c0" function="crossing" crossingEdges="g12_rt1 rt1_g12">
        <lane id=":g12_c0_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="317.00,384.00 303.00,384.00" outlineShape="317.00,386.00 303.00,386.00 299.00,382.00 299.00,384.00 301.00,386.00 303.00,386.00 299.00,382.00 321.00,382.00 319.78,382.11 318.78,382.44 318.00,383.00 317.44,383.78 317.11,384.78"/>
    </edge>
    <edge id=":g12_c1" function="crossing" crossingEdges="g12_g22 g22_g12">
        <lane id=":g12_c1_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="319.00,368.00 319.00,382.00" outlineShape="321.00,368.00 321.00,382.00 317.00,386.00 319.00,386.00 321.00,384.00 321.00,382.00 317.00,386.00 317.00,364.00 317.11,365.22 317.44,366.22 318.00,367.00 318.78,367.56 319.78,367.89"/>
    </edge>
    <edge id=":g12_c2" function="crossing" crossingEdges="g12_g11 g11_g12">
        <lane id=":g12_c2_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="303.00,366.00 317.00,366.00" outlineShape="303.00,364.00 317.00,364.00 321.00,368.00 321.00,366.00 319.00,364.00 317.00,364.00 321.00,368.00 299.00,368.00 300.22,367.89 301.22,367.56 302.00,367.00 302.56,366.22 302.89,365.22"/>
    </edge>
    <edge id=":g12_c3" function="crossing" crossingEdges="g12_m1b m1b_g12">
        <lane id=":g12_c3_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="301.00,382.00 301.00,368.00" outlineShape="299.00,382.00 299.00,368.00 303.00,364.00 301.00,364.00 299.00,366.00 299.00,368.00 303.00,364.00 303.00,386.00 302.89,384.78 302.56,383.78 302.00,383.00 301.22,382.44 300.22,382.11"/>
    </edge>
    <edge id=":g12_w0" function="walkingarea">
        <lane id=":g12_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="299.00,382.00 299.00,384.00 301.00,386.00 303.00,386.00 302.89,384.78 302.56,383.78 302.00,383.00 301.22,382.44 300.22,382.11"/>
    </edge>
    <edge id=":g12_w1" function="walkingarea">
        <lane id=":g12_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="317.00,386.00 319.00,386.00 321.00,384.00 321.00,382.00 319.78,382.11 318.78,382.44 318.00,383.00 317.44,383.78 317.11,384.78"/>
    </edge>
    <edge id=":g12_w2" function="walkingarea">
        <lane id=":g12_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="321.00,368.00 321.00,366.00 319.00,364.00 317.00,364.00 317.11,365.22 317.44,366.22 318.00,367.00 318.78,367.56 319.78,367.89"/>
    </edge>
    <edge id=":g12_w3" function="walkingarea">
        <lane id=":g12_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="303.00,364.00 301.00,364.00 299.00,366.00 299.00,368.00 300.22,367.89 301.22,367.56 302.00,367.00 302.56,366.22 302.89,365.22"/>
    </edge>
    <edge id=":g20_0" function="internal">
        <lane id=":g20_0_0" index="0" disallow="pedestrian" speed="6.62" length="5.00" width="3.50" shape="459.75,136.00 459.39,133.48 458.31,131.69 458.00,131.50"/>
    </edge>
    <edge id=":g20_1" function="internal">
        <lane id=":g20_1_0" index="0" disallow="pedestrian" speed="13.89" length="22.00" width="3.50" shape="459.75,136.00 459.75,114.00"/>
        <lane id=":g20_1_1" index="1" disallow="pedestrian" speed="13.89" length="22.00" width="3.50" shape="463.25,136.00 463.25,114.00"/>
    </edge>
    <edge id=":g20_3" function="internal">
        <lane id=":g20_3_0" index="0" disallow="pedestrian" speed="9.55" length="5.63" width="3.50" shape="463.25,136.00 464.05,130.42"/>
    </edge>
    <edge id=":g20_16" function="internal">
        <lane id=":g20_16_0" index="0" disallow="pedestrian" speed="6.62" length="4.27" width="3.50" shape="458.00,131.50 456.52,130.61 454.00,130.25"/>
    </edge>
    <edge id=":g20_17" function="internal">
        <lane id=":g20_17_0" index="0" disallow="pedestrian" speed="9.55" length="14.93" width="3.50" shape="464.05,130.42 466.44,126.44 470.42,124.05 476.00,123.25"/>
    </edge>
    <edge id=":g20_4" function="internal">
        <lane id=":g20_4_0" index="0" disallow="pedestrian" speed="6.62" length="5.00" width="3.50" shape="476.00,130.25 473.48,130.61 471.69,131.69 471.50,132.00"/>
    </edge>
    <edge id=":g20_5" function="internal">
        <lane id=":g20_5_0" index="0" disallow="pedestrian" speed="13.89" length="22.00" width="3.50" shape="476.00,130.25 454.00,130.25"/>
        <lane id=":g20_5_1" index="1" disallow="pedestrian" speed="13.89" length="22.00" width="3.50" shape="476.00,126.75 454.00,126.75"/>
    </edge>
    <edge id=":g20_7" function="internal">
        <lane id=":g20_7_0" index="0" disallow="pedestrian" speed="9.55" length="5.63" width="3.50" shape="476.00,126.75 470.42,125.95"/>
    </edge>
    <edge id=":g20_18" function="internal">
        <lane id=":g20_18_0" index="0" disallow="pedestrian" speed="6.62" length="4.27" width="3.50" shape="471.50,132.00 470.61,133.48 470.25,136.00"/>
    </edge>
    <edge id=":g20_19" function="internal">
        <lane id=":g20_19_0" index="0" disallow="pedestrian" speed="9.55" length="14.93" width="3.50" shape="470.42,125.95 466.44,123.56 464.05,119.58 463.25,114.00"/>
    </edge>
    <edge id=":g20_8" function="internal">
        <lane id=":g20_8_0" index="0" disallow="pedestrian" speed="6.62" length="5.00" width="3.50" shape="470.25,114.00 470.61,116.52 471.69,118.31 472.00,118.50"/>
    </edge>
    <edge id=":g20_9" function="internal">
        <lane id=":g20_9_0" index="0" disallow="pedestrian" speed="13.89" length="22.00" width="3.50" shape="470.25,114.00 470.25,136.00"/>
        <lane id=":g20_9_1" index="1" disallow="pedestrian" speed="13.89" length="22.00" width="3.50" shape="466.75,114.00 466.75,136.00"/>
    </edge>
    <edge id=":g20_11" function="internal">
        <lane id=":g20_11_0" index="0" disallow="pedestrian" speed="9.55" length="5.63" width="3.50" shape="466.75,114.00 465.95,119.58"/>
    </edge>
    <edge id=":g20_20" function="internal">
        <lane id=":g20_20_0" index="0" disallow="pedestrian" speed="6.62" length="4.27" width="3.50" shape="472.00,118.50 473.48,119.39 476.00,119.75"/>
    </edge>
    <edge id=":g20_21" function="internal">
        <lane id=":g20_21_0" index="0" disallow="pedestrian" speed="9.55" length="14.93" width="3.50" shape="465.95,119.58 463.56,123.56 459.58,125.95 454.00,126.75"/>
    </edge>
    <edge id=":g20_12" function="internal">
        <lane id=":g20_12_0" index="0" disallow="pedestrian" speed="6.62" length="5.00" width="3.50" shape="454.00,119.75 456.52,119.39 458.31,118.31 458.50,118.00"/>
    </edge>
    <edge id=":g20_13" function="internal">
        <lane id=":g20_13_0" index="0" disallow="pedestrian" speed="13.89" length="22.00" width="3.50" shape="454.00,119.75 476.00,119.75"/>
        <lane id=":g20_13_1" index="1" disallow="pedestrian" speed="13.89" length="22.00" width="3.50" shape="454.00,123.25 476.00,123.25"/>
    </edge>
    <edge id=":g20_15" function="internal">
        <lane id=":g20_15_0" index="0" disallow="pedestrian" speed="9.55" length="5.63" width="3.50" shape="454.00,123.25 459.58,124.05"/>
    </edge>
    <edge id=":g20_22" function="internal">
        <lane id=":g20_22_0" index="0" disallow="pedestrian" speed="6.62" length="4.27" width="3.50" shape="458.50,118.00 459.39,116.52 459.75,114.00"/>
    </edge>
    <edge id=":g20_23" function="internal">
        <lane id=":g20_23_0" index="0" disallow="pedestrian" speed="9.55" length="14.93" width="3.50" shape="459.58,124.05 463.56,126.44 465.95,130.42 466.75,136.00"/>
    </edge>
    <edge id=":g20_c0" function="crossing" crossingEdges="g20_m2b m2b_g20">
        <lane id=":g20_c0_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="472.00,134.00 458.00,134.00" outlineShape="472.00,136.00 458.00,136.00 454.00,132.00 454.00,134.00 456.00,136.00 458.00,136.00 454.00,132.00 476.00,132.00 474.78,132.11 473.78,132.44 473.00,133.00 472.44,133.78 472.11,134.78"/>
    </edge>
    <edge id=":g20_c1" function="crossing" crossingEdges="g20_rr0 rr0_g20">
        <lane id=":g20_c1_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="474.00,118.00 474.00,132.00" outlineShape="476.00,117.90 476.00,132.10 472.00,136.00 474.00,136.00 476.00,134.00 476.00,132.00 472.00,136.00 472.00,114.00 472.11,115.22 472.44,116.22 473.00,117.00 473.78,117.56 474.78,117.89"/>
    </edge>
    <edge id=":g20_c2" function="crossing" crossingEdges="g20_rb2 rb2_g20">
        <lane id=":g20_c2_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="458.00,116.00 472.00,116.00" outlineShape="458.00,114.00 472.00,114.00 476.00,118.00 476.00,116.00 474.00,114.00 472.00,114.00 476.00,118.00 454.00,118.00 455.22,117.89 456.22,117.56 457.00,117.00 457.56,116.22 457.89,115.22"/>
    </edge>
    <edge id=":g20_c3" function="crossing" crossingEdges="g20_m3b m3b_g20">
        <lane id=":g20_c3_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="456.00,132.00 456.00,118.00" outlineShape="454.00,132.10 454.00,117.90 458.00,114.00 456.00,114.00 454.00,116.00 454.00,118.00 458.00,114.00 458.00,136.00 457.89,134.78 457.56,133.78 457.00,133.00 456.22,132.44 455.22,132.11"/>
    </edge>
    <edge id=":g20_w0" function="walkingarea">
        <lane id=":g20_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="454.00,132.00 454.00,134.00 456.00,136.00 458.00,136.00 457.89,134.78 457.56,133.78 457.00,133.00 456.22,132.44 455.22,132.11"/>
    </edge>
    <edge id=":g20_w1" function="walkingarea">
        <lane id=":g20_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="472.00,136.00 474.00,136.00 476.00,134.00 476.00,132.00 474.78,132.11 473.78,132.44 473.00,133.00 472.44,133.78 472.11,134.78"/>
    </edge>
    <edge id=":g20_w2" function="walkingarea">
        <lane id=":g20_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="476.00,118.00 476.00,116.00 474.00,114.00 472.00,114.00 472.11,115.22 472.44,116.22 473.00,117.00 473.78,117.56 474.78,117.89"/>
    </edge>
    <edge id=":g20_w3" function="walkingarea">
        <lane id=":g20_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="458.00,114.00 456.00,114.00 454.00,116.00 454.00,118.00 455.22,117.89 456.22,117.56 457.00,117.00 457.56,116.22 457.89,115.22"/>
    </edge>
    <edge id=":g21_0" function="internal">
        <lane id=":g21_0_0" index="0" disallow="pedestrian" speed="6.62" length="5.00" width="3.50" shape="459.75,261.00 459.39,258.48 458.31,256.69 458.00,256.50"/>
    </edge>
    <edge id=":g21_1" function="internal">
        <lane id=":g21_1_0" index="0" disallow="pedestrian" speed="13.89" length="22.00" width="3.50" shape="459.75,261.00 459.75,239.00"/>
        <lane id=":g21_1_1" index="1" disallow="pedestrian" speed="13.89" length="22.00" width="3.50" shape="463.25,261.00 463.25,239.00"/>
    </edge>
    <edge id=":g21_3" function="internal">
        <lane id=":g21_3_0" index="0" disallow="pedestrian" speed="9.55" length="5.63" width="3.50" shape="463.25,261.00 464.05,255.42"/>
    </edge>
    <edge id=":g21_16" function="internal">
        <lane id=":g21_16_0" index="0" disallow="pedestrian" speed="6.62" length="4.27" width="3.50" shape="458.00,256.50 456.52,255.61 454.00,255.25"/>
    </edge>
    <edge id=":g21_17" function="internal">
        <lane id=":g21_17_0" index="0" disallow="pedestrian" speed="9.55" length="14.93" width="3.50" shape="464.05,255.42 466.44,251.44 470.42,249.05 476.00,248.25"/>
    </edge>
    <edge id=":g21_4" function="internal">
        <lane id=":g21_4_0" index="0" disallow="pedestrian" speed="6.62" length="5.00" width="3.50" shape="476.00,255.25 473.48,255.61 471.69,256.69 471.50,257.00"/>
    </edge>
    <edge id=":g21_5" function="internal">
        <lane id=":g21_5_0" index="0" disallow="pedestrian" speed="13.89" length="22.00" width="3.50" shape="476.00,255.25 454.00,255.25"/>
        <lane id=":g21_5_1" index="1" disallow="pedestrian" speed="13.89" length="22.00" width="3.50" shape="476.00,251.75 454.00,251.75"/>
    </edge>
    <edge id=":g21_7" function="internal">
        <lane id=":g21_7_0" index="0" disallow="pedestrian" speed="9.55" length="5.63" width="3.50" shape="476.00,251.75 470.42,250.95"/>
    </edge>
    <edge id=":g21_18" function="internal">
        <lane id=":g21_18_0" index="0" disallow="pedestrian" speed="6.62" length="4.27" width="3.50" shape="471.50,257.00 470.61,258.48 470.25,261.00"/>
    </edge>
    <edge id=":g21_19" function="internal">
        <lane id=":g21_19_0" index="0" disallow="pedestrian" speed="9.55" length="14.93" width="3.50" shape="470.42,250.95 466.44,248.56 464.05,244.58 463.25,239.00"/>
    </edge>
    <edge id=":g21_8" function="internal">
        <lane id=":g21_8_0" index="0" disallow="pedestrian" speed="6.62" length="5.00" width="3.50" shape="470.25,239.00 470.61,241.52 471.69,243.31 472.00,243.50"/>
    </edge>
    <edge id=":g21_9" function="internal">
        <lane id=":g21_9_0" index="0" disallow="pedestrian" speed="13.89" length="22.00" width="3.50" shape="470.25,239.00 470.25,261.00"/>
        <lane id=":g21_9_1" index="1" disallow="pedestrian" speed="13.89" length="22.00" width="3.50" shape="466.75,239.00 466.75,261.00"/>
    </edge>
    <edge id=":g21_11" function="internal">
        <lane id=":g21_11_0" index="0" disallow="pedestrian" speed="9.55" length="5.63" width="3.50" shape="466.75,239.00 465.95,244.58"/>
    </edge>
    <edge id=":g21_20" function="internal">
        <lane id=":g21_20_0" index="0" disallow="pedestrian" speed="6.62" length="4.27" width="3.50" shape="472.00,243.50 473.48,244.39 476.00,244.75"/>
    </edge>
    <edge id=":g21_21" function="internal">
        <lane id=":g21_21_0" index="0" disallow="pedestrian" speed="9.55" length="14.93" width="3.50" shape="465.95,244.58 463.56,248.56 459.58,250.95 454.00,251.75"/>
    </edge>
    <edge id=":g21_12" function="internal">
        <lane id=":g21_12_0" index="0" disallow="pedestrian" speed="6.62" length="5.00" width="3.50" shape="454.00,244.75 456.52,244.39 458.31,243.31 458.50,243.00"/>
    </edge>
    <edge id=":g21_13" function="internal">
        <lane id=":g21_13_0" index="0" disallow="pedestrian" speed="13.89" length="22.00" width="3.50" shape="454.00,244.75 476.00,244.75"/>
        <lane id=":g21_13_1" index="1" disallow="pedestrian" speed="13.89" length="22.00" width="3.50" shape="454.00,248.25 476.00,248.25"/>
    </edge>
    <edge id=":g21_15" function="internal">
        <lane id=":g21_15_0" index="0" disallow="pedestrian" speed="9.55" length="5.63" width="3.50" shape="454.00,248.25 459.58,249.05"/>
    </edge>
    <edge id=":g21_22" function="internal">
        <lane id=":g21_22_0" index="0" disallow="pedestrian" speed="6.62" length="4.27" width="3.50" shape="458.50,243.00 459.39,241.52 459.75,239.00"/>
    </edge>
    <edge id=":g21_23" function="internal">
        <lane id=":g21_23_0" index="0" disallow="pedestrian" speed="9.55" length="14.93" width="3.50" shape="459.58,249.05 463.56,251.44 465.95,255.42 466.75,261.00"/>
    </edge>
    <edge id=":g21_c0" function="crossing" crossingEdges="g21_g22 g22_g21">
        <lane id=":g21_c0_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="472.00,259.00 458.00,259.00" outlineShape="472.00,261.00 458.00,261.00 454.00,257.00 454.00,259.00 456.00,261.00 458.00,261.00 454.00,257.00 476.00,257.00 474.78,257.11 473.78,257.44 473.00,258.00 472.44,258.78 472.11,259.78"/>
    </edge>
    <edge id=":g21_c1" function="crossing" crossingEdges="g21_rr1 rr1_g21">
        <lane id=":g21_c1_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="474.00,243.00 474.00,257.00" outlineShape="476.00,242.90 476.00,257.00 472.00,261.00 474.00,261.00 476.00,259.00 476.00,257.00 472.00,261.00 472.00,239.00 472.11,240.22 472.44,241.22 473.00,242.00 473.78,242.56 474.78,242.89"/>
    </edge>
    <edge id=":g21_c2" function="crossing" crossingEdges="g21_m2b m2b_g21">
        <lane id=":g21_c2_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="458.00,241.00 472.00,241.00" outlineShape="458.00,239.00 472.00,239.00 476.00,243.00 476.00,241.00 474.00,239.00 472.00,239.00 476.00,243.00 454.00,243.00 455.22,242.89 456.22,242.56 457.00,242.00 457.56,241.22 457.89,240.22"/>
    </edge>
    <edge id=":g21_c3" function="crossing" crossingEdges="g21_g11 g11_g21">
        <lane id=":g21_c3_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="456.00,257.00 456.00,243.00" outlineShape="454.00,257.00 454.00,242.90 458.00,239.00 456.00,239.00 454.00,241.00 454.00,243.00 458.00,239.00 458.00,261.00 457.89,259.78 457.56,258.78 457.00,258.00 456.22,257.44 455.22,257.11"/>
    </edge>
    <edge id=":g21_w0" function="walkingarea">
        <lane id=":g21_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="454.00,257.00 454.00,259.00 456.00,261.00 458.00,261.00 457.89,259.78 457.56,258.78 457.00,258.00 456.22,257.44 455.22,257.11"/>
    </edge>
    <edge id=":g21_w1" function="walkingarea">
        <lane id=":g21_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="472.00,261.00 474.00,261.00 476.00,259.00 476.00,257.00 474.78,257.11 473.78,257.44 473.00,258.00 472.44,258.78 472.11,259.78"/>
    </edge>
    <edge id=":g21_w2" function="walkingarea">
        <lane id=":g21_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="476.00,243.00 476.00,241.00 474.00,239.00 472.00,239.00 472.11,240.22 472.44,241.22 473.00,242.00 473.78,242.56 474.78,242.89"/>
    </edge>
    <edge id=":g21_w3" function="walkingarea">
        <lane id=":g21_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="458.00,239.00 456.00,239.00 454.00,241.00 454.00,243.00 455.22,242.89 456.22,242.56 457.00,242.00 457.56,241.22 457.89,240.22"/>
    </edge>
    <edge id=":g22_0" function="internal">
        <lane id=":g22_0_0" index="0" disallow="pedestrian" speed="6.62" length="5.00" width="3.50" shape="459.75,386.00 459.39,383.48 458.31,381.69 458.00,381.50"/>
    </edge>
    <edge id=":g22_1" function="internal">
        <lane id=":g22_1_0" index="0" disallow="pedestrian" speed="13.89" length="22.00" width="3.50" shape="459.75,386.00 459.75,364.00"/>
        <lane id=":g22_1_1" index="1" disallow="pedestrian" speed="13.89" length="22.00" width="3.50" shape="463.25,386.00 463.25,364.00"/>
    </edge>
    <edge id=":g22_3" function="internal">
        <lane id=":g22_3_0" index="0" disallow="pedestrian" speed="9.55" length="5.63" width="3.50" shape="463.25,386.00 464.05,380.42"/>
    </edge>
    <edge id=":g22_16" function="internal">
        <lane id=":g22_16_0" index="0" disallow="pedestrian" speed="6.62" length="4.27" width="3.50" shape="458.00,381.50 456.52,380.61 454.00,380.25"/>
    </edge>
    <edge id=":g22_17" function="internal">
        <lane id=":g22_17_0" index="0" disallow="pedestrian" speed="9.55" length="14.93" width="3.50" shape="464.05,380.42 466.44,376.44 470.42,374.05 476.00,373.25"/>
    </edge>
    <edge id=":g22_4" function="internal">
        <lane id=":g22_4_0" index="0" disallow="pedestrian" speed="6.62" length="5.00" width="3.50" shape="476.00,380.25 473.48,380.61 471.69,381.69 471.50,382.00"/>
    </edge>
    <edge id=":g22_5" function="internal">
        <lane id=":g22_5_0" index="0" disallow="pedestrian" speed="13.89" length="22.00" width="3.50" shape="476.00,380.25 454.00,380.25"/>
        <lane id=":g22_5_1" index="1" disallow="pedestrian" speed="13.89" length="22.00" width="3.50" shape="476.00,376.75 454.00,376.75"/>
    </edge>
    <edge id=":g22_7" function="internal">
        <lane id=":g22_7_0" index="0" disallow="pedestrian" speed="9.55" length="5.63" width="3.50" shape="476.00,376.75 470.42,375.95"/>
    </edge>
    <edge id=":g22_18" function="internal">
        <lane id=":g22_18_0" index="0" disallow="pedestrian" speed="6.62" length="4.27" width="3.50" shape="471.50,382.00 470.61,383.48 470.25,386.00"/>
    </edge>
    <edge id=":g22_19" function="internal">
        <lane id=":g22_19_0" index="0" disallow="pedestrian" speed="9.55" length="14.93" width="3.50" shape="470.42,375.95 466.44,373.56 464.05,369.58 463.25,364.00"/>
    </edge>
    <edge id=":g22_8" function="internal">
        <lane id=":g22_8_0" index="0" disallow="pedestrian" speed="6.62" length="5.00" width="3.50" shape="470.25,364.00 470.61,366.52 471.69,368.31 472.00,368.50"/>
    </edge>
    <edge id=":g22_9" function="internal">
        <lane id=":g22_9_0" index="0" disallow="pedestrian" speed="13.89" length="22.00" width="3.50" shape="470.25,364.00 470.25,386.00"/>
        <lane id=":g22_9_1" index="1" disallow="pedestrian" speed="13.89" length="22.00" width="3.50" shape="466.75,364.00 466.75,386.00"/>
    </edge>
    <edge id=":g22_11" function="internal">
        <lane id=":g22_11_0" index="0" disallow="pedestrian" speed="9.55" length="5.63" width="3.50" shape="466.75,364.00 465.95,369.58"/>
    </edge>
    <edge id=":g22_20" function="internal">
        <lane id=":g22_20_0" index="0" disallow="pedestrian" speed="6.62" length="4.27" width="3.50" shape="472.00,368.50 473.48,369.39 476.00,369.75"/>
    </edge>
    <edge id=":g22_21" function="internal">
        <lane id=":g22_21_0" index="0" disallow="pedestrian" speed="9.55" length="14.93" width="3.50" shape="465.95,369.58 463.56,373.56 459.58,375.95 454.00,376.75"/>
    </edge>
    <edge id=":g22_12" function="internal">
        <lane id=":g22_12_0" index="0" disallow="pedestrian" speed="6.62" length="5.00" width="3.50" shape="454.00,369.75 456.52,369.39 458.31,368.31 458.50,368.00"/>
    </edge>
    <edge id=":g22_13" function="internal">
        <lane id=":g22_13_0" index="0" disallow="pedestrian" speed="13.89" length="22.00" width="3.50" shape="454.00,369.75 476.00,369.75"/>
        <lane id=":g22_13_1" index="1" disallow="pedestrian" speed="13.89" length="22.00" width="3.50" shape="454.00,373.25 476.00,373.25"/>
    </edge>
    <edge id=":g22_15" function="internal">
        <lane id=":g22_15_0" index="0" disallow="pedestrian" speed="9.55" length="5.63" width="3.50" shape="454.00,373.25 459.58,374.05"/>
    </edge>
    <edge id=":g22_22" function="internal">
        <lane id=":g22_22_0" index="0" disallow="pedestrian" speed="6.62" length="4.27" width="3.50" shape="458.50,368.00 459.39,366.52 459.75,364.00"/>
    </edge>
    <edge id=":g22_23" function="internal">
        <lane id=":g22_23_0" index="0" disallow="pedestrian" speed="9.55" length="14.93" width="3.50" shape="459.58,374.05 463.56,376.44 465.95,380.42 466.75,386.00"/>
    </edge>
    <edge id=":g22_c0" function="crossing" crossingEdges="g22_rt2 rt2_g22">
        <lane id=":g22_c0_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="472.00,384.00 458.00,384.00" outlineShape="472.00,386.00 458.00,386.00 454.00,382.00 454.00,384.00 456.00,386.00 458.00,386.00 454.00,382.00 476.00,382.00 474.78,382.11 473.78,382.44 473.00,383.00 472.44,383.78 472.11,384.78"/>
    </edge>
    <edge id=":g22_c1" function="crossing" crossingEdges="g22_rr2 rr2_g22">
        <lane id=":g22_c1_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="474.00,368.00 474.00,382.00" outlineShape="476.00,368.00 476.00,382.00 472.00,386.00 474.00,386.00 476.00,384.00 476.00,382.00 472.00,386.00 472.00,364.00 472.11,365.22 472.44,366.22 473.00,367.00 473.78,367.56 474.78,367.89"/>
    </edge>
    <edge id=":g22_c2" function="crossing" crossingEdges="g22_g21 g21_g22">
        <lane id=":g22_c2_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="458.00,366.00 472.00,366.00" outlineShape="458.00,364.00 472.00,364.00 476.00,368.00 476.00,366.00 474.00,364.00 472.00,364.00 476.00,368.00 454.00,368.00 455.22,367.89 456.22,367.56 457.00,367.00 457.56,366.22 457.89,365.22"/>
    </edge>
    <edge id=":g22_c3" function="crossing" crossingEdges="g22_g12 g12_g22">
        <lane id=":g22_c3_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="456.00,382.00 456.00,368.00" outlineShape="454.00,382.00 454.00,368.00 458.00,364.00 456.00,364.00 454.00,366.00 454.00,368.00 458.00,364.00 458.00,386.00 457.89,384.78 457.56,383.78 457.00,383.00 456.22,382.44 455.22,382.11"/>
    </edge>
    <edge id=":g22_w0" function="walkingarea">
        <lane id=":g22_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="454.00,382.00 454.00,384.00 456.00,386.00 458.00,386.00 457.89,384.78 457.56,383.78 457.00,383.00 456.22,382.44 455.22,382.11"/>
    </edge>
    <edge id=":g22_w1" function="walkingarea">
        <lane id=":g22_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="472.00,386.00 474.00,386.00 476.00,384.00 476.00,382.00 474.78,382.11 473.78,382.44 473.00,383.00 472.44,383.78 472.11,384.78"/>
    </edge>
    <edge id=":g22_w2" function="walkingarea">
        <lane id=":g22_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="476.00,368.00 476.00,366.00 474.00,364.00 472.00,364.00 472.11,365.22 472.44,366.22 473.00,367.00 473.78,367.56 474.78,367.89"/>
    </edge>
    <edge id=":g22_w3" function="walkingarea">
        <lane id=":g22_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="458.00,364.00 456.00,364.00 454.00,366.00 454.00,368.00 455.22,367.89 456.22,367.56 457.00,367.00 457.56,366.22 457.89,365.22"/>
    </edge>
    <edge id=":m1a_0" function="internal">
        <lane id=":m1a_0_0" index="0" disallow="pedestrian" speed="6.62" length="9.27" width="3.50" shape="230.75,261.00 230.39,258.48 229.31,256.69 227.52,255.61 225.00,255.25"/>
    </edge>
    <edge id=":m1a_1" function="internal">
        <lane id=":m1a_1_0" index="0" disallow="pedestrian" speed="8.93" length="17.83" width="3.50" shape="230.75,261.00 231.33,255.42 233.06,251.44 235.95,249.05 240.00,248.25"/>
    </edge>
    <edge id=":m1a_2" function="internal">
        <lane id=":m1a_2_0" index="0" disallow="pedestrian" speed="6.62" length="5.00" width="3.50" shape="240.00,255.25 237.48,255.61 235.69,256.69 235.50,257.00"/>
    </edge>
    <edge id=":m1a_3" function="internal">
        <lane id=":m1a_3_0" index="0" disallow="pedestrian" speed="13.89" length="15.00" width="3.50" shape="240.00,255.25 225.00,255.25"/>
        <lane id=":m1a_3_1" index="1" disallow="pedestrian" speed="13.89" length="15.00" width="3.50" shape="240.00,251.75 225.00,251.75"/>
    </edge>
    <edge id=":m1a_8" function="internal">
        <lane id=":m1a_8_0" index="0" disallow="pedestrian" speed="6.62" length="4.27" width="3.50" shape="235.50,257.00 234.61,258.48 234.25,261.00"/>
    </edge>
    <edge id=":m1a_5" function="internal">
        <lane id=":m1a_5_0" index="0" disallow="pedestrian" speed="13.89" length="15.00" width="3.50" shape="225.00,244.75 240.00,244.75"/>
        <lane id=":m1a_5_1" index="1" disallow="pedestrian" speed="13.89" length="15.00" width="3.50" shape="225.00,248.25 240.00,248.25"/>
    </edge>
    <edge id=":m1a_7" function="internal">
        <lane id=":m1a_7_0" index="0" disallow="pedestrian" speed="8.93" length="4.12" width="3.50" shape="225.00,248.25 229.05,249.05"/>
    </edge>
    <edge id=":m1a_9" function="internal">
        <lane id=":m1a_9_0" index="0" disallow="pedestrian" speed="8.93" length="13.70" width="3.50" shape="229.05,249.05 231.94,251.44 233.67,255.42 234.25,261.00"/>
    </edge>
    <edge id=":m1a_c0" function="crossing" crossingEdges="m1a_m1b m1b_m1a">
        <lane id=":m1a_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="236.00,259.00 229.00,259.00" outlineShape="236.10,261.00 228.90,261.00 225.00,257.00 225.00,259.00 227.00,261.00 229.00,261.00 225.00,257.00 240.00,257.00 238.78,257.11 237.78,257.44 237.00,258.00 236.44,258.78 236.11,259.78"/>
    </edge>
    <edge id=":m1a_c1" function="crossing" crossingEdges="m1a_g11 g11_m1a">
        <lane id=":m1a_c1_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="238.00,243.00 238.00,257.00" outlineShape="240.00,242.90 240.00,257.00 236.00,261.00 238.00,261.00 240.00,259.00 240.00,257.00 236.00,261.00 236.00,243.00"/>
    </edge>
    <edge id=":m1a_c2" function="crossing" crossingEdges="m1a_g01 g01_m1a">
        <lane id=":m1a_c2_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="227.00,257.00 227.00,243.00" outlineShape="225.00,257.00 225.00,242.90 229.00,243.00 229.00,261.00 228.89,259.78 228.56,258.78 228.00,258.00 227.22,257.44 226.22,257.11"/>
    </edge>
    <edge id=":m1a_w0" function="walkingarea">
        <lane id=":m1a_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="225.00,257.00 225.00,259.00 227.00,261.00 229.00,261.00 228.89,259.78 228.56,258.78 228.00,258.00 227.22,257.44 226.22,257.11"/>
    </edge>
    <edge id=":m1a_w1" function="walkingarea">
        <lane id=":m1a_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="236.00,261.00 238.00,261.00 240.00,259.00 240.00,257.00 238.78,257.11 237.78,257.44 237.00,258.00 236.44,258.78 236.11,259.78"/>
    </edge>
    <edge id=":m1a_w2" function="walkingarea">
        <lane id=":m1a_w2_0" index="0" allow="pedestrian" speed="2.78" length="9.42" width="4.00" shape="236.00,243.00 240.00,243.00 240.00,241.00 225.00,241.00 225.00,243.00 229.00,243.00"/>
    </edge>
    <edge id=":m1b_0" function="internal">
        <lane id=":m1b_0_0" index="0" disallow="pedestrian" speed="13.89" length="15.00" width="3.50" shape="240.00,380.25 225.00,380.25"/>
        <lane id=":m1b_0_1" index="1" disallow="pedestrian" speed="13.89" length="15.00" width="3.50" shape="240.00,376.75 225.00,376.75"/>
    </edge>
    <edge id=":m1b_2" function="internal">
        <lane id=":m1b_2_0" index="0" disallow="pedestrian" speed="8.93" length="4.12" width="3.50" shape="240.00,376.75 235.95,375.95"/>
    </edge>
    <edge id=":m1b_8" function="internal">
        <lane id=":m1b_8_0" index="0" disallow="pedestrian" speed="8.93" length="13.70" width="3.50" shape="235.95,375.95 233.06,373.56 231.33,369.58 230.75,364.00"/>
    </edge>
    <edge id=":m1b_3" function="internal">
        <lane id=":m1b_3_0" index="0" disallow="pedestrian" speed="6.62" length="9.27" width="3.50" shape="234.25,364.00 234.61,366.52 235.69,368.31 237.48,369.39 240.00,369.75"/>
    </edge>
    <edge id=":m1b_4" function="internal">
        <lane id=":m1b_4_0" index="0" disallow="pedestrian" speed="8.93" length="17.83" width="3.50" shape="234.25,364.00 233.67,369.58 231.94,373.56 229.05,375.95 225.00,376.75"/>
    </edge>
    <edge id=":m1b_5" function="internal">
        <lane id=":m1b_5_0" index="0" disallow="pedestrian" speed="6.62" length="5.00" width="3.50" shape="225.00,369.75 227.52,369.39 229.31,368.31 229.50,368.00"/>
    </edge>
    <edge id=":m1b_6" function="internal">
        <lane id=":m1b_6_0" index="0" disallow="pedestrian" speed="13.89" length="15.00" width="3.50" shape="225.00,369.75 240.00,369.75"/>
        <lane id=":m1b_6_1" index="1" disallow="pedestrian" speed="13.89" length="15.00" width="3.50" shape="225.00,373.25 240.00,373.25"/>
    </edge>
    <edge id=":m1b_9" function="internal">
        <lane id=":m1b_9_0" index="0" disallow="pedestrian" speed="6.62" length="4.27" width="3.50" shape="229.50,368.00 230.39,366.52 230.75,364.00"/>
    </edge>
    <edge id=":m1b_c0" function="crossing" crossingEdges="m1b_g12 g12_m1b">
        <lane id=":m1b_c0_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="238.00,368.00 238.00,382.00" outlineShape="240.00,368.00 240.00,382.00 236.00,382.00 236.00,364.00 236.11,365.22 236.44,366.22 237.00,367.00 237.78,367.56 238.78,367.89"/>
    </edge>
    <edge id=":m1b_c1" function="crossing" crossingEdges="m1b_m1a m1a_m1b">
        <lane id=":m1b_c1_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="229.00,366.00 236.00,366.00" outlineShape="228.90,364.00 236.10,364.00 240.00,368.00 240.00,366.00 238.00,364.00 236.00,364.00 240.00,368.00 225.00,368.00 226.22,367.89 227.22,367.56 228.00,367.00 228.56,366.22 228.89,365.22"/>
    </edge>
    <edge id=":m1b_c2" function="crossing" crossingEdges="m1b_g02 g02_m1b">
        <lane id=":m1b_c2_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="227.00,382.00 227.00,368.00" outlineShape="225.00,382.00 225.00,368.00 229.00,364.00 227.00,364.00 225.00,366.00 225.00,368.00 229.00,364.00 229.00,382.00"/>
    </edge>
    <edge id=":m1b_w0" function="walkingarea">
        <lane id=":m1b_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.42" width="4.00" shape="229.00,382.00 225.00,382.00 225.00,384.00 240.00,384.00 240.00,382.00 236.00,382.00"/>
    </edge>
    <edge id=":m1b_w1" function="walkingarea">
        <lane id=":m1b_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="240.00,368.00 240.00,366.00 238.00,364.00 236.00,364.00 236.11,365.22 236.44,366.22 237.00,367.00 237.78,367.56 238.78,367.89"/>
    </edge>
    <edge id=":m1b_w2" function="walkingarea">
        <lane id=":m1b_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="229.00,364.00 227.00,364.00 225.00,366.00 225.00,368.00 226.22,367.89 227.22,367.56 228.00,367.00 228.56,366.22 228.89,365.22"/>
    </edge>
    <edge id=":m2a_0" function="internal">
        <lane id=":m2a_0_0" index="0" disallow="pedestrian" speed="13.89" length="15.00" width="3.50" shape="304.75,195.00 304.75,180.00"/>
        <lane id=":m2a_0_1" index="1" disallow="pedestrian" speed="13.89" length="15.00" width="3.50" shape="308.25,195.00 308.25,180.00"/>
    </edge>
    <edge id=":m2a_2" function="internal">
        <lane id=":m2a_2_0" index="0" disallow="pedestrian" speed="8.93" length="4.12" width="3.50" shape="308.25,195.00 309.05,190.95"/>
    </edge>
    <edge id=":m2a_8" function="internal">
        <lane id=":m2a_8_0" index="0" disallow="pedestrian" speed="8.93" length="13.70" width="3.50" shape="309.05,190.95 311.44,188.06 315.42,186.33 321.00,185.75"/>
    </edge>
    <edge id=":m2a_3" function="internal">
        <lane id=":m2a_3_0" index="0" disallow="pedestrian" speed="6.62" length="9.27" width="3.50" shape="321.00,189.25 318.48,189.61 316.69,190.69 315.61,192.48 315.25,195.00"/>
    </edge>
    <edge id=":m2a_4" function="internal">
        <lane id=":m2a_4_0" index="0" disallow="pedestrian" speed="8.93" length="17.83" width="3.50" shape="321.00,189.25 315.42,188.67 311.44,186.94 309.05,184.05 308.25,180.00"/>
    </edge>
    <edge id=":m2a_5" function="internal">
        <lane id=":m2a_5_0" index="0" disallow="pedestrian" speed="6.62" length="5.00" width="3.50" shape="315.25,180.00 315.61,182.52 316.69,184.31 317.00,184.50"/>
    </edge>
    <edge id=":m2a_6" function="internal">
        <lane id=":m2a_6_0" index="0" disallow="pedestrian" speed="13.89" length="15.00" width="3.50" shape="315.25,180.00 315.25,195.00"/>
        <lane id=":m2a_6_1" index="1" disallow="pedestrian" speed="13.89" length="15.00" width="3.50" shape="311.75,180.00 311.75,195.00"/>
    </edge>
    <edge id=":m2a_9" function="internal">
        <lane id=":m2a_9_0" index="0" disallow="pedestrian" speed="6.62" length="4.27" width="3.50" shape="317.00,184.50 318.48,185.39 321.00,185.75"/>
    </edge>
    <edge id=":m2a_c0" function="crossing" crossingEdges="m2a_g11 g11_m2a">
        <lane id=":m2a_c0_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="317.00,193.00 303.00,193.00" outlineShape="317.00,195.00 303.00,195.00 303.00,191.00 321.00,191.00 319.78,191.11 318.78,191.44 318.00,192.00 317.44,192.78 317.11,193.78"/>
    </edge>
    <edge id=":m2a_c1" function="crossing" crossingEdges="m2a_m2b m2b_m2a">
        <lane id=":m2a_c1_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="319.00,184.00 319.00,191.00" outlineShape="321.00,183.90 321.00,191.10 317.00,195.00 319.00,195.00 321.00,193.00 321.00,191.00 317.00,195.00 317.00,180.00 317.11,181.22 317.44,182.22 318.00,183.00 318.78,183.56 319.78,183.89"/>
    </edge>
    <edge id=":m2a_c2" function="crossing" crossingEdges="m2a_g10 g10_m2a">
        <lane id=":m2a_c2_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="303.00,182.00 317.00,182.00" outlineShape="303.00,180.00 317.00,180.00 321.00,184.00 321.00,182.00 319.00,180.00 317.00,180.00 321.00,184.00 303.00,184.00"/>
    </edge>
    <edge id=":m2a_w0" function="walkingarea">
        <lane id=":m2a_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.42" width="4.00" shape="303.00,184.00 303.00,180.00 301.00,180.00 301.00,195.00 303.00,195.00 303.00,191.00"/>
    </edge>
    <edge id=":m2a_w1" function="walkingarea">
        <lane id=":m2a_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="317.00,195.00 319.00,195.00 321.00,193.00 321.00,191.00 319.78,191.11 318.78,191.44 318.00,192.00 317.44,192.78 317.11,193.78"/>
    </edge>
    <edge id=":m2a_w2" function="walkingarea">
        <lane id=":m2a_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="321.00,184.00 321.00,182.00 319.00,180.00 317.00,180.00 317.11,181.22 317.44,182.22 318.00,183.00 318.78,183.56 319.78,183.89"/>
    </edge>
    <edge id=":m2b_0" function="internal">
        <lane id=":m2b_0_0" index="0" disallow="pedestrian" speed="6.62" length="5.00" width="3.50" shape="459.75,195.00 459.39,192.48 458.31,190.69 458.00,190.50"/>
    </edge>
    <edge id=":m2b_1" function="internal">
        <lane id=":m2b_1_0" index="0" disallow="pedestrian" speed="13.89" length="15.00" width="3.50" shape="459.75,195.00 459.75,180.00"/>
        <lane id=":m2b_1_1" index="1" disallow="pedestrian" speed="13.89" length="15.00" width="3.50" shape="463.25,195.00 463.25,180.00"/>
    </edge>
    <edge id=":m2b_8" function="internal">
        <lane id=":m2b_8_0" index="0" disallow="pedestrian" speed="6.62" length="4.27" width="3.50" shape="458.00,190.50 456.52,189.61 454.00,189.25"/>
    </edge>
    <edge id=":m2b_3" function="internal">
        <lane id=":m2b_3_0" index="0" disallow="pedestrian" speed="13.89" length="15.00" width="3.50" shape="470.25,180.00 470.25,195.00"/>
        <lane id=":m2b_3_1" index="1" disallow="pedestrian" speed="13.89" length="15.00" width="3.50" shape="466.75,180.00 466.75,195.00"/>
    </edge>
    <edge id=":m2b_5" function="internal">
        <lane id=":m2b_5_0" index="0" disallow="pedestrian" speed="8.93" length="4.12" width="3.50" shape="466.75,180.00 465.95,184.05"/>
    </edge>
    <edge id=":m2b_9" function="internal">
        <lane id=":m2b_9_0" index="0" disallow="pedestrian" speed="8.93" length="13.70" width="3.50" shape="465.95,184.05 463.56,186.94 459.58,188.67 454.00,189.25"/>
    </edge>
    <edge id=":m2b_6" function="internal">
        <lane id=":m2b_6_0" index="0" disallow="pedestrian" speed="6.62" length="9.27" width="3.50" shape="454.00,185.75 456.52,185.39 458.31,184.31 459.39,182.52 459.75,180.00"/>
    </edge>
    <edge id=":m2b_7" function="internal">
        <lane id=":m2b_7_0" index="0" disallow="pedestrian" speed="8.93" length="17.83" width="3.50" shape="454.00,185.75 459.58,186.33 463.56,188.06 465.95,190.95 466.75,195.00"/>
    </edge>
    <edge id=":m2b_c0" function="crossing" crossingEdges="m2b_g21 g21_m2b">
        <lane id=":m2b_c0_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="472.00,193.00 458.00,193.00" outlineShape="472.00,195.00 458.00,195.00 454.00,191.00 454.00,193.00 456.00,195.00 458.00,195.00 454.00,191.00 472.00,191.00"/>
    </edge>
    <edge id=":m2b_c1" function="crossing" crossingEdges="m2b_g20 g20_m2b">
        <lane id=":m2b_c1_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="458.00,182.00 472.00,182.00" outlineShape="458.00,180.00 472.00,180.00 472.00,184.00 454.00,184.00 455.22,183.89 456.22,183.56 457.00,183.00 457.56,182.22 457.89,181.22"/>
    </edge>
    <edge id=":m2b_c2" function="crossing" crossingEdges="m2b_m2a m2a_m2b">
        <lane id=":m2b_c2_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="456.00,191.00 456.00,184.00" outlineShape="454.00,191.10 454.00,183.90 458.00,180.00 456.00,180.00 454.00,182.00 454.00,184.00 458.00,180.00 458.00,195.00 457.89,193.78 457.56,192.78 457.00,192.00 456.22,191.44 455.22,191.11"/>
    </edge>
    <edge id=":m2b_w0" function="walkingarea">
        <lane id=":m2b_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="454.00,191.00 454.00,193.00 456.00,195.00 458.00,195.00 457.89,193.78 457.56,192.78 457.00,192.00 456.22,191.44 455.22,191.11"/>
    </edge>
    <edge id=":m2b_w1" function="walkingarea">
        <lane id=":m2b_w1_0" index="0" allow="pedestrian" speed="2.78" length="9.42" width="4.00" shape="472.00,191.00 472.00,195.00 474.00,195.00 474.00,180.00 472.00,180.00 472.00,184.00"/>
    </edge>
    <edge id=":m2b_w2" function="walkingarea">
        <lane id=":m2b_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="458.00,180.00 456.00,180.00 454.00,182.00 454.00,184.00 455.22,183.89 456.22,183.56 457.00,183.00 457.56,182.22 457.89,181.22"/>
    </edge>
    <edge id=":m3a_0" function="internal">
        <lane id=":m3a_0_0" index="0" disallow="pedestrian" speed="6.11" length="7.73" width="3.50" shape="385.75,9.00 385.39,7.36 384.31,6.19 382.52,5.48 380.00,5.25"/>
    </edge>
    <edge id=":m3a_1" function="internal">
        <lane id=":m3a_1_0" index="0" disallow="pedestrian" speed="8.52" length="16.15" width="3.50" shape="385.75,9.00 386.33,4.30 388.06,0.94 390.95,-1.08 395.00,-1.75"/>
    </edge>
    <edge id=":m3a_2" function="internal">
        <lane id=":m3a_2_0" index="0" disallow="pedestrian" speed="6.11" length="7.73" width="3.50" shape="395.00,5.25 392.48,5.48 390.69,6.19 389.61,7.36 389.25,9.00"/>
    </edge>
    <edge id=":m3a_3" function="internal">
        <lane id=":m3a_3_0" index="0" disallow="pedestrian" speed="22.22" length="15.00" width="3.50" shape="395.00,5.25 380.00,5.25"/>
        <lane id=":m3a_3_1" index="1" disallow="pedestrian" speed="22.22" length="15.00" width="3.50" shape="395.00,1.75 380.00,1.75"/>
    </edge>
    <edge id=":m3a_5" function="internal">
        <lane id=":m3a_5_0" index="0" disallow="pedestrian" speed="22.22" length="15.00" width="3.50" shape="380.00,-5.25 395.00,-5.25"/>
        <lane id=":m3a_5_1" index="1" disallow="pedestrian" speed="22.22" length="15.00" width="3.50" shape="380.00,-1.75 395.00,-1.75"/>
    </edge>
    <edge id=":m3a_7" function="internal">
        <lane id=":m3a_7_0" index="0" disallow="pedestrian" speed="8.52" length="4.29" width="3.50" shape="380.00,-1.75 384.05,-1.08 384.20,-0.97"/>
    </edge>
    <edge id=":m3a_8" function="internal">
        <lane id=":m3a_8_0" index="0" disallow="pedestrian" speed="8.52" length="11.86" width="3.50" shape="384.20,-0.97 386.94,0.94 388.67,4.30 389.25,9.00"/>
    </edge>
    <edge id=":m3a_c0" function="crossing" crossingEdges="m3a_m3b m3b_m3a">
        <lane id=":m3a_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="391.00,7.00 384.00,7.00" outlineShape="391.00,9.00 384.00,9.00 383.89,8.39 383.56,7.89 383.00,7.50 382.22,7.22 381.65,7.13 384.00,5.00 391.00,5.00 393.35,7.13 392.78,7.22 392.00,7.50 391.44,7.89 391.11,8.39"/>
    </edge>
    <edge id=":m3a_w0" function="walkingarea">
        <lane id=":m3a_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.24" width="4.00" shape="382.00,9.00 384.00,9.00 383.89,8.39 383.56,7.89 383.00,7.50 382.22,7.22 381.22,7.06"/>
    </edge>
    <edge id=":m3a_w1" function="walkingarea">
        <lane id=":m3a_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.24" width="4.00" shape="391.00,9.00 393.00,9.00 393.78,7.06 392.78,7.22 392.00,7.50 391.44,7.89 391.11,8.39"/>
    </edge>
    <edge id=":m3b_0" function="internal">
        <lane id=":m3b_0_0" index="0" disallow="pedestrian" speed="13.89" length="15.00" width="3.50" shape="395.00,130.25 380.00,130.25"/>
        <lane id=":m3b_0_1" index="1" disallow="pedestrian" speed="13.89" length="15.00" width="3.50" shape="395.00,126.75 380.00,126.75"/>
    </edge>
    <edge id=":m3b_2" function="internal">
        <lane id=":m3b_2_0" index="0" disallow="pedestrian" speed="8.93" length="4.12" width="3.50" shape="395.00,126.75 390.95,125.95"/>
    </edge>
    <edge id=":m3b_8" function="internal">
        <lane id=":m3b_8_0" index="0" disallow="pedestrian" speed="8.93" length="13.70" width="3.50" shape="390.95,125.95 388.06,123.56 386.33,119.58 385.75,114.00"/>
    </edge>
    <edge id=":m3b_3" function="internal">
        <lane id=":m3b_3_0" index="0" disallow="pedestrian" speed="6.62" length="9.27" width="3.50" shape="389.25,114.00 389.61,116.52 390.69,118.31 392.48,119.39 395.00,119.75"/>
    </edge>
    <edge id=":m3b_4" function="internal">
        <lane id=":m3b_4_0" index="0" disallow="pedestrian" speed="8.93" length="17.83" width="3.50" shape="389.25,114.00 388.67,119.58 386.94,123.56 384.05,125.95 380.00,126.75"/>
    </edge>
    <edge id=":m3b_5" function="internal">
        <lane id=":m3b_5_0" index="0" disallow="pedestrian" speed="6.62" length="5.00" width="3.50" shape="380.00,119.75 382.52,119.39 384.31,118.31 384.50,118.00"/>
    </edge>
    <edge id=":m3b_6" function="internal">
        <lane id=":m3b_6_0" index="0" disallow="pedestrian" speed="13.89" length="15.00" width="3.50" shape="380.00,119.75 395.00,119.75"/>
        <lane id=":m3b_6_1" index="1" disallow="pedestrian" speed="13.89" length="15.00" width="3.50" shape="380.00,123.25 395.00,123.25"/>
    </edge>
    <edge id=":m3b_9" function="internal">
        <lane id=":m3b_9_0" index="0" disallow="pedestrian" speed="6.62" length="4.27" width="3.50" shape="384.50,118.00 385.39,116.52 385.75,114.00"/>
    </edge>
    <edge id=":m3b_c0" function="crossing" crossingEdges="m3b_g20 g20_m3b">
        <lane id=":m3b_c0_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="393.00,118.00 393.00,132.00" outlineShape="395.00,117.90 395.00,132.10 391.00,132.00 391.00,114.00 391.11,115.22 391.44,116.22 392.00,117.00 392.78,117.56 393.78,117.89"/>
    </edge>
    <edge id=":m3b_c1" function="crossing" crossingEdges="m3b_m3a m3a_m3b">
        <lane id=":m3b_c1_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="384.00,116.00 391.00,116.00" outlineShape="384.00,114.00 391.00,114.00 395.00,118.00 395.00,116.00 393.00,114.00 391.00,114.00 395.00,118.00 380.00,118.00 381.22,117.89 382.22,117.56 383.00,117.00 383.56,116.22 383.89,115.22"/>
    </edge>
    <edge id=":m3b_c2" function="crossing" crossingEdges="m3b_g10 g10_m3b">
        <lane id=":m3b_c2_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="382.00,132.00 382.00,118.00" outlineShape="380.00,132.10 380.00,117.90 384.00,114.00 382.00,114.00 380.00,116.00 380.00,118.00 384.00,114.00 384.00,132.00"/>
    </edge>
    <edge id=":m3b_w0" function="walkingarea">
        <lane id=":m3b_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.42" width="4.00" shape="384.00,132.00 380.00,132.00 380.00,134.00 395.00,134.00 395.00,132.00 391.00,132.00"/>
    </edge>
    <edge id=":m3b_w1" function="walkingarea">
        <lane id=":m3b_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="395.00,118.00 395.00,116.00 393.00,114.00 391.00,114.00 391.11,115.22 391.44,116.22 392.00,117.00 392.78,117.56 393.78,117.89"/>
    </edge>
    <edge id=":m3b_w2" function="walkingarea">
        <lane id=":m3b_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="384.00,114.00 382.00,114.00 380.00,116.00 380.00,118.00 381.22,117.89 382.22,117.56 383.00,117.00 383.56,116.22 383.89,115.22"/>
    </edge>
    <edge id=":rb0_0" function="internal">
        <lane id=":rb0_0_0" index="0" disallow="pedestrian" speed="6.11" length="7.73" width="3.50" shape="149.75,9.00 149.39,7.36 148.31,6.19 146.52,5.48 144.00,5.25"/>
    </edge>
    <edge id=":rb0_1" function="internal">
        <lane id=":rb0_1_0" index="0" disallow="pedestrian" speed="9.19" length="18.98" width="3.50" shape="153.25,9.00 154.05,4.30 156.44,0.94 160.42,-1.08 166.00,-1.75"/>
    </edge>
    <edge id=":rb0_2" function="internal">
        <lane id=":rb0_2_0" index="0" disallow="pedestrian" speed="6.11" length="7.73" width="3.50" shape="166.00,5.25 163.48,5.48 161.69,6.19 160.61,7.36 160.25,9.00"/>
    </edge>
    <edge id=":rb0_3" function="internal">
        <lane id=":rb0_3_0" index="0" disallow="pedestrian" speed="22.22" length="22.00" width="3.50" shape="166.00,5.25 144.00,5.25"/>
        <lane id=":rb0_3_1" index="1" disallow="pedestrian" speed="22.22" length="22.00" width="3.50" shape="166.00,1.75 144.00,1.75"/>
    </edge>
    <edge id=":rb0_5" function="internal">
        <lane id=":rb0_5_0" index="0" disallow="pedestrian" speed="22.22" length="22.00" width="3.50" shape="144.00,-5.25 166.00,-5.25"/>
        <lane id=":rb0_5_1" index="1" disallow="pedestrian" speed="22.22" length="22.00" width="3.50" shape="144.00,-1.75 166.00,-1.75"/>
    </edge>
    <edge id=":rb0_7" function="internal">
        <lane id=":rb0_7_0" index="0" disallow="pedestrian" speed="9.19" length="5.91" width="3.50" shape="144.00,-1.75 149.58,-1.08 149.84,-0.95"/>
    </edge>
    <edge id=":rb0_8" function="internal">
        <lane id=":rb0_8_0" index="0" disallow="pedestrian" speed="9.19" length="13.07" width="3.50" shape="149.84,-0.95 153.56,0.94 155.95,4.30 156.75,9.00"/>
    </edge>
    <edge id=":rb0_c0" function="crossing" crossingEdges="rb0_g00 g00_rb0">
        <lane id=":rb0_c0_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="162.00,7.00 148.00,7.00" outlineShape="162.10,9.00 147.90,9.00 147.89,8.39 147.56,7.89 147.00,7.50 146.22,7.22 145.65,7.13 148.00,5.00 162.00,5.00 164.35,7.13 163.78,7.22 163.00,7.50 162.44,7.89 162.11,8.39"/>
    </edge>
    <edge id=":rb0_w0" function="walkingarea">
        <lane id=":rb0_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.24" width="4.00" shape="146.00,9.00 148.00,9.00 147.89,8.39 147.56,7.89 147.00,7.50 146.22,7.22 145.22,7.06"/>
    </edge>
    <edge id=":rb0_w1" function="walkingarea">
        <lane id=":rb0_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.24" width="4.00" shape="162.00,9.00 164.00,9.00 164.78,7.06 163.78,7.22 163.00,7.50 162.44,7.89 162.11,8.39"/>
    </edge>
    <edge id=":rb1_0" function="internal">
        <lane id=":rb1_0_0" index="0" disallow="pedestrian" speed="6.11" length="7.73" width="3.50" shape="304.75,9.00 304.39,7.36 303.31,6.19 301.52,5.48 299.00,5.25"/>
        <lane id=":rb1_0_1" index="1" disallow="pedestrian" speed="7.80" length="13.34" width="3.50" shape="308.25,9.00 307.67,5.83 305.94,3.56 303.05,2.20 299.00,1.75"/>
    </edge>
    <edge id=":rb1_2" function="internal">
        <lane id=":rb1_2_0" index="0" disallow="pedestrian" speed="9.19" length="18.98" width="3.50" shape="308.25,9.00 309.05,4.30 311.44,0.94 315.42,-1.08 321.00,-1.75"/>
    </edge>
    <edge id=":rb1_3" function="internal">
        <lane id=":rb1_3_0" index="0" disallow="pedestrian" speed="6.11" length="7.73" width="3.50" shape="321.00,5.25 318.48,5.48 316.69,6.19 315.61,7.36 315.25,9.00"/>
    </edge>
    <edge id=":rb1_4" function="internal">
        <lane id=":rb1_4_0" index="0" disallow="pedestrian" speed="22.22" length="22.00" width="3.50" shape="321.00,5.25 299.00,5.25"/>
        <lane id=":rb1_4_1" index="1" disallow="pedestrian" speed="22.22" length="22.00" width="3.50" shape="321.00,1.75 299.00,1.75"/>
    </edge>
    <edge id=":rb1_6" function="internal">
        <lane id=":rb1_6_0" index="0" disallow="pedestrian" speed="22.22" length="22.00" width="3.50" shape="299.00,-5.25 321.00,-5.25"/>
        <lane id=":rb1_6_1" index="1" disallow="pedestrian" speed="22.22" length="22.00" width="3.50" shape="299.00,-1.75 321.00,-1.75"/>
    </edge>
    <edge id=":rb1_8" function="internal">
        <lane id=":rb1_8_0" index="0" disallow="pedestrian" speed="9.19" length="5.91" width="3.50" shape="299.00,-1.75 304.58,-1.08 304.84,-0.95"/>
    </edge>
    <edge id=":rb1_9" function="internal">
        <lane id=":rb1_9_0" index="0" disallow="pedestrian" speed="9.19" length="13.07" width="3.50" shape="304.84,-0.95 308.56,0.94 310.95,4.30 311.75,9.00"/>
    </edge>
    <edge id=":rb1_c0" function="crossing" crossingEdges="rb1_g10 g10_rb1">
        <lane id=":rb1_c0_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="317.00,7.00 303.00,7.00" outlineShape="317.00,9.00 303.00,9.00 302.89,8.39 302.56,7.89 302.00,7.50 301.22,7.22 300.65,7.13 303.00,5.00 317.00,5.00 319.35,7.13 318.78,7.22 318.00,7.50 317.44,7.89 317.11,8.39"/>
    </edge>
    <edge id=":rb1_w0" function="walkingarea">
        <lane id=":rb1_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.24" width="4.00" shape="301.00,9.00 303.00,9.00 302.89,8.39 302.56,7.89 302.00,7.50 301.22,7.22 300.22,7.06"/>
    </edge>
    <edge id=":rb1_w1" function="walkingarea">
        <lane id=":rb1_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.24" width="4.00" shape="317.00,9.00 319.00,9.00 319.78,7.06 318.78,7.22 318.00,7.50 317.44,7.89 317.11,8.39"/>
    </edge>
    <edge id=":rb2_0" function="internal">
        <lane id=":rb2_0_0" index="0" disallow="pedestrian" speed="6.11" length="7.73" width="3.50" shape="459.75,9.00 459.39,7.36 458.31,6.19 456.52,5.48 454.00,5.25"/>
    </edge>
    <edge id=":rb2_1" function="internal">
        <lane id=":rb2_1_0" index="0" disallow="pedestrian" speed="9.19" length="18.98" width="3.50" shape="463.25,9.00 464.05,4.30 466.44,0.94 470.42,-1.08 476.00,-1.75"/>
    </edge>
    <edge id=":rb2_2" function="internal">
        <lane id=":rb2_2_0" index="0" disallow="pedestrian" speed="6.11" length="7.73" width="3.50" shape="476.00,5.25 473.48,5.48 471.69,6.19 470.61,7.36 470.25,9.00"/>
    </edge>
    <edge id=":rb2_3" function="internal">
        <lane id=":rb2_3_0" index="0" disallow="pedestrian" speed="22.22" length="22.00" width="3.50" shape="476.00,5.25 454.00,5.25"/>
        <lane id=":rb2_3_1" index="1" disallow="pedestrian" speed="22.22" length="22.00" width="3.50" shape="476.00,1.75 454.00,1.75"/>
    </edge>
    <edge id=":rb2_5" function="internal">
        <lane id=":rb2_5_0" index="0" disallow="pedestrian" speed="22.22" length="22.00" width="3.50" shape="454.00,-5.25 476.00,-5.25"/>
        <lane id=":rb2_5_1" index="1" disallow="pedestrian" speed="22.22" length="22.00" width="3.50" shape="454.00,-1.75 476.00,-1.75"/>
    </edge>
    <edge id=":rb2_7" function="internal">
        <lane id=":rb2_7_0" index="0" disallow="pedestrian" speed="9.19" length="5.91" width="3.50" shape="454.00,-1.75 459.58,-1.08 459.84,-0.95"/>
    </edge>
    <edge id=":rb2_8" function="internal">
        <lane id=":rb2_8_0" index="0" disallow="pedestrian" speed="9.19" length="13.07" width="3.50" shape="459.84,-0.95 463.56,0.94 465.95,4.30 466.75,9.00"/>
    </edge>
    <edge id=":rb2_c0" function="crossing" crossingEdges="rb2_g20 g20_rb2">
        <lane id=":rb2_c0_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="472.00,7.00 458.00,7.00" outlineShape="472.00,9.00 458.00,9.00 457.89,8.39 457.56,7.89 457.00,7.50 456.22,7.22 455.65,7.13 458.00,5.00 472.00,5.00 474.35,7.13 473.78,7.22 473.00,7.50 472.44,7.89 472.11,8.39"/>
    </edge>
    <edge id=":rb2_w0" function="walkingarea">
        <lane id=":rb2_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.24" width="4.00" shape="456.00,9.00 458.00,9.00 457.89,8.39 457.56,7.89 457.00,7.50 456.22,7.22 455.22,7.06"/>
    </edge>
    <edge id=":rb2_w1" function="walkingarea">
        <lane id=":rb2_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.24" width="4.00" shape="472.00,9.00 474.00,9.00 474.78,7.06 473.78,7.22 473.00,7.50 472.44,7.89 472.11,8.39"/>
    </edge>
    <edge id=":rl0_0" function="internal">
        <lane id=":rl0_0_0" index="0" disallow="pedestrian" speed="22.22" length="22.00" width="3.50" shape="-5.25,136.00 -5.25,114.00"/>
        <lane id=":rl0_0_1" index="1" disallow="pedestrian" speed="22.22" length="22.00" width="3.50" shape="-1.75,136.00 -1.75,114.00"/>
    </edge>
    <edge id=":rl0_2" function="internal">
        <lane id=":rl0_2_0" index="0" disallow="pedestrian" speed="9.19" length="5.91" width="3.50" shape="-1.75,136.00 -1.08,130.42 -0.95,130.16"/>
    </edge>
    <edge id=":rl0_8" function="internal">
        <lane id=":rl0_8_0" index="0" disallow="pedestrian" speed="9.19" length="13.07" width="3.50" shape="-0.95,130.16 0.94,126.44 4.30,124.05 9.00,123.25"/>
    </edge>
    <edge id=":rl0_3" function="internal">
        <lane id=":rl0_3_0" index="0" disallow="pedestrian" speed="6.11" length="7.73" width="3.50" shape="9.00,130.25 7.36,130.61 6.19,131.69 5.48,133.48 5.25,136.00"/>
    </edge>
    <edge id=":rl0_4" function="internal">
        <lane id=":rl0_4_0" index="0" disallow="pedestrian" speed="9.19" length="18.98" width="3.50" shape="9.00,126.75 4.30,125.95 0.94,123.56 -1.08,119.58 -1.75,114.00"/>
    </edge>
    <edge id=":rl0_5" function="internal">
        <lane id=":rl0_5_0" index="0" disallow="pedestrian" speed="6.11" length="7.73" width="3.50" shape="5.25,114.00 5.48,116.52 6.19,118.31 7.36,119.39 9.00,119.75"/>
    </edge>
    <edge id=":rl0_6" function="internal">
        <lane id=":rl0_6_0" index="0" disallow="pedestrian" speed="22.22" length="22.00" width="3.50" shape="5.25,114.00 5.25,136.00"/>
        <lane id=":rl0_6_1" index="1" disallow="pedestrian" speed="22.22" length="22.00" width="3.50" shape="1.75,114.00 1.75,136.00"/>
    </edge>
    <edge id=":rl0_c0" function="crossing" crossingEdges="rl0_g00 g00_rl0">
        <lane id=":rl0_c0_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="7.00,118.00 7.00,132.00" outlineShape="9.00,117.90 9.00,132.10 8.39,132.11 7.89,132.44 7.50,133.00 7.22,133.78 7.13,134.35 5.00,132.00 5.00,118.00 7.13,115.65 7.22,116.22 7.50,117.00 7.89,117.56 8.39,117.89"/>
    </edge>
    <edge id=":rl0_w0" function="walkingarea">
        <lane id=":rl0_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.24" width="4.00" shape="9.00,134.00 9.00,132.00 8.39,132.11 7.89,132.44 7.50,133.00 7.22,133.78 7.06,134.78"/>
    </edge>
    <edge id=":rl0_w1" function="walkingarea">
        <lane id=":rl0_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.24" width="4.00" shape="9.00,118.00 9.00,116.00 7.06,115.22 7.22,116.22 7.50,117.00 7.89,117.56 8.39,117.89"/>
    </edge>
    <edge id=":rl1_0" function="internal">
        <lane id=":rl1_0_0" index="0" disallow="pedestrian" speed="22.22" length="22.00" width="3.50" shape="-5.25,261.00 -5.25,239.00"/>
        <lane id=":rl1_0_1" index="1" disallow="pedestrian" speed="22.22" length="22.00" width="3.50" shape="-1.75,261.00 -1.75,239.00"/>
    </edge>
    <edge id=":rl1_2" function="internal">
        <lane id=":rl1_2_0" index="0" disallow="pedestrian" speed="9.19" length="5.91" width="3.50" shape="-1.75,261.00 -1.08,255.42 -0.95,255.16"/>
    </edge>
    <edge id=":rl1_9" function="internal">
        <lane id=":rl1_9_0" index="0" disallow="pedestrian" speed="9.19" length="13.07" width="3.50" shape="-0.95,255.16 0.94,251.44 4.30,249.05 9.00,248.25"/>
    </edge>
    <edge id=":rl1_3" function="internal">
        <lane id=":rl1_3_0" index="0" disallow="pedestrian" speed="6.11" length="7.73" width="3.50" shape="9.00,255.25 7.36,255.61 6.19,256.69 5.48,258.48 5.25,261.00"/>
        <lane id=":rl1_3_1" index="1" disallow="pedestrian" speed="7.80" length="13.34" width="3.50" shape="9.00,251.75 5.83,252.33 3.56,254.06 2.20,256.95 1.75,261.00"/>
    </edge>
    <edge id=":rl1_5" function="internal">
        <lane id=":rl1_5_0" index="0" disallow="pedestrian" speed="9.19" length="18.98" width="3.50" shape="9.00,251.75 4.30,250.95 0.94,248.56 -1.08,244.58 -1.75,239.00"/>
    </edge>
    <edge id=":rl1_6" function="internal">
        <lane id=":rl1_6_0" index="0" disallow="pedestrian" speed="6.11" length="7.73" width="3.50" shape="5.25,239.00 5.48,241.52 6.19,243.31 7.36,244.39 9.00,244.75"/>
    </edge>
    <edge id=":rl1_7" function="internal">
        <lane id=":rl1_7_0" index="0" disallow="pedestrian" speed="22.22" length="22.00" width="3.50" shape="5.25,239.00 5.25,261.00"/>
        <lane id=":rl1_7_1" index="1" disallow="pedestrian" speed="22.22" length="22.00" width="3.50" shape="1.75,239.00 1.75,261.00"/>
    </edge>
    <edge id=":rl1_c0" function="crossing" crossingEdges="rl1_g01 g01_rl1">
        <lane id=":rl1_c0_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="7.00,243.00 7.00,257.00" outlineShape="9.00,242.90 9.00,257.00 8.39,257.11 7.89,257.44 7.50,258.00 7.22,258.78 7.13,259.35 5.00,257.00 5.00,243.00 7.13,240.65 7.22,241.22 7.50,242.00 7.89,242.56 8.39,242.89"/>
    </edge>
    <edge id=":rl1_w0" function="walkingarea">
        <lane id=":rl1_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.24" width="4.00" shape="9.00,259.00 9.00,257.00 8.39,257.11 7.89,257.44 7.50,258.00 7.22,258.78 7.06,259.78"/>
    </edge>
    <edge id=":rl1_w1" function="walkingarea">
        <lane id=":rl1_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.24" width="4.00" shape="9.00,243.00 9.00,241.00 7.06,240.22 7.22,241.22 7.50,242.00 7.89,242.56 8.39,242.89"/>
    </edge>
    <edge id=":rl2_0" function="internal">
        <lane id=":rl2_0_0" index="0" disallow="pedestrian" speed="22.22" length="22.00" width="3.50" shape="-5.25,386.00 -5.25,364.00"/>
        <lane id=":rl2_0_1" index="1" disallow="pedestrian" speed="22.22" length="22.00" width="3.50" shape="-1.75,386.00 -1.75,364.00"/>
    </edge>
    <edge id=":rl2_2" function="internal">
        <lane id=":rl2_2_0" index="0" disallow="pedestrian" speed="9.19" length="5.91" width="3.50" shape="-1.75,386.00 -1.08,380.42 -0.95,380.16"/>
    </edge>
    <edge id=":rl2_8" function="internal">
        <lane id=":rl2_8_0" index="0" disallow="pedestrian" speed="9.19" length="13.07" width="3.50" shape="-0.95,380.16 0.94,376.44 4.30,374.05 9.00,373.25"/>
    </edge>
    <edge id=":rl2_3" function="internal">
        <lane id=":rl2_3_0" index="0" disallow="pedestrian" speed="6.11" length="7.73" width="3.50" shape="9.00,380.25 7.36,380.61 6.19,381.69 5.48,383.48 5.25,386.00"/>
    </edge>
    <edge id=":rl2_4" function="internal">
        <lane id=":rl2_4_0" index="0" disallow="pedestrian" speed="9.19" length="18.98" width="3.50" shape="9.00,376.75 4.30,375.95 0.94,373.56 -1.08,369.58 -1.75,364.00"/>
    </edge>
    <edge id=":rl2_5" function="internal">
        <lane id=":rl2_5_0" index="0" disallow="pedestrian" speed="6.11" length="7.73" width="3.50" shape="5.25,364.00 5.48,366.52 6.19,368.31 7.36,369.39 9.00,369.75"/>
    </edge>
    <edge id=":rl2_6" function="internal">
        <lane id=":rl2_6_0" index="0" disallow="pedestrian" speed="22.22" length="22.00" width="3.50" shape="5.25,364.00 5.25,386.00"/>
        <lane id=":rl2_6_1" index="1" disallow="pedestrian" speed="22.22" length="22.00" width="3.50" shape="1.75,364.00 1.75,386.00"/>
    </edge>
    <edge id=":rl2_c0" function="crossing" crossingEdges="rl2_g02 g02_rl2">
        <lane id=":rl2_c0_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="7.00,368.00 7.00,382.00" outlineShape="9.00,368.00 9.00,382.00 8.39,382.11 7.89,382.44 7.50,383.00 7.22,383.78 7.13,384.35 5.00,382.00 5.00,368.00 7.13,365.65 7.22,366.22 7.50,367.00 7.89,367.56 8.39,367.89"/>
    </edge>
    <edge id=":rl2_w0" function="walkingarea">
        <lane id=":rl2_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.24" width="4.00" shape="9.00,384.00 9.00,382.00 8.39,382.11 7.89,382.44 7.50,383.00 7.22,383.78 7.06,384.78"/>
    </edge>
    <edge id=":rl2_w1" function="walkingarea">
        <lane id=":rl2_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.24" width="4.00" shape="9.00,368.00 9.00,366.00 7.06,365.22 7.22,366.22 7.50,367.00 7.89,367.56 8.39,367.89"/>
    </edge>
    <edge id=":rr0_0" function="internal">
        <lane id=":rr0_0_0" index="0" disallow="pedestrian" speed="6.11" length="7.73" width="3.50" shape="614.75,136.00 614.52,133.48 613.81,131.69 612.64,130.61 611.00,130.25"/>
    </edge>
    <edge id=":rr0_1" function="internal">
        <lane id=":rr0_1_0" index="0" disallow="pedestrian" speed="22.22" length="22.00" width="3.50" shape="614.75,136.00 614.75,114.00"/>
        <lane id=":rr0_1_1" index="1" disallow="pedestrian" speed="22.22" length="22.00" width="3.50" shape="618.25,136.00 618.25,114.00"/>
    </edge>
    <edge id=":rr0_3" function="internal">
        <lane id=":rr0_3_0" index="0" disallow="pedestrian" speed="22.22" length="22.00" width="3.50" shape="625.25,114.00 625.25,136.00"/>
        <lane id=":rr0_3_1" index="1" disallow="pedestrian" speed="22.22" length="22.00" width="3.50" shape="621.75,114.00 621.75,136.00"/>
    </edge>
    <edge id=":rr0_5" function="internal">
        <lane id=":rr0_5_0" index="0" disallow="pedestrian" speed="9.19" length="5.91" width="3.50" shape="621.75,114.00 621.08,119.58 620.95,119.84"/>
    </edge>
    <edge id=":rr0_8" function="internal">
        <lane id=":rr0_8_0" index="0" disallow="pedestrian" speed="9.19" length="13.07" width="3.50" shape="620.95,119.84 619.06,123.56 615.70,125.95 611.00,126.75"/>
    </edge>
    <edge id=":rr0_6" function="internal">
        <lane id=":rr0_6_0" index="0" disallow="pedestrian" speed="6.11" length="7.73" width="3.50" shape="611.00,119.75 612.64,119.39 613.81,118.31 614.52,116.52 614.75,114.00"/>
    </edge>
    <edge id=":rr0_7" function="internal">
        <lane id=":rr0_7_0" index="0" disallow="pedestrian" speed="9.19" length="18.98" width="3.50" shape="611.00,123.25 615.70,124.05 619.06,126.44 621.08,130.42 621.75,136.00"/>
    </edge>
    <edge id=":rr0_c0" function="crossing" crossingEdges="rr0_g20 g20_rr0">
        <lane id=":rr0_c0_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="613.00,132.00 613.00,118.00" outlineShape="611.00,132.10 611.00,117.90 611.61,117.89 612.11,117.56 612.50,117.00 612.78,116.22 612.87,115.65 615.00,118.00 615.00,132.00 612.87,134.35 612.78,133.78 612.50,133.00 612.11,132.44 611.61,132.11"/>
    </edge>
    <edge id=":rr0_w0" function="walkingarea">
        <lane id=":rr0_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.24" width="4.00" shape="611.00,116.00 611.00,118.00 611.61,117.89 612.11,117.56 612.50,117.00 612.78,116.22 612.94,115.22"/>
    </edge>
    <edge id=":rr0_w1" function="walkingarea">
        <lane id=":rr0_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.24" width="4.00" shape="611.00,132.00 611.00,134.00 612.94,134.78 612.78,133.78 612.50,133.00 612.11,132.44 611.61,132.11"/>
    </edge>
    <edge id=":rr1_0" function="internal">
        <lane id=":rr1_0_0" index="0" disallow="pedestrian" speed="6.11" length="7.73" width="3.50" shape="614.75,261.00 614.52,258.48 613.81,256.69 612.64,255.61 611.00,255.25"/>
    </edge>
    <edge id=":rr1_1" function="internal">
        <lane id=":rr1_1_0" index="0" disallow="pedestrian" speed="22.22" length="22.00" width="3.50" shape="614.75,261.00 614.75,239.00"/>
        <lane id=":rr1_1_1" index="1" disallow="pedestrian" speed="22.22" length="22.00" width="3.50" shape="618.25,261.00 618.25,239.00"/>
    </edge>
    <edge id=":rr1_3" function="internal">
        <lane id=":rr1_3_0" index="0" disallow="pedestrian" speed="22.22" length="22.00" width="3.50" shape="625.25,239.00 625.25,261.00"/>
        <lane id=":rr1_3_1" index="1" disallow="pedestrian" speed="22.22" length="22.00" width="3.50" shape="621.75,239.00 621.75,261.00"/>
    </edge>
    <edge id=":rr1_5" function="internal">
        <lane id=":rr1_5_0" index="0" disallow="pedestrian" speed="9.19" length="5.91" width="3.50" shape="621.75,239.00 621.08,244.58 620.95,244.84"/>
    </edge>
    <edge id=":rr1_9" function="internal">
        <lane id=":rr1_9_0" index="0" disallow="pedestrian" speed="9.19" length="13.07" width="3.50" shape="620.95,244.84 619.06,248.56 615.70,250.95 611.00,251.75"/>
    </edge>
    <edge id=":rr1_6" function="internal">
        <lane id=":rr1_6_0" index="0" disallow="pedestrian" speed="6.11" length="7.73" width="3.50" shape="611.00,244.75 612.64,244.39 613.81,243.31 614.52,241.52 614.75,239.00"/>
        <lane id=":rr1_6_1" index="1" disallow="pedestrian" speed="7.80" length="13.34" width="3.50" shape="611.00,248.25 614.17,247.67 616.44,245.94 617.80,243.05 618.25,239.00"/>
    </edge>
    <edge id=":rr1_8" function="internal">
        <lane id=":rr1_8_0" index="0" disallow="pedestrian" speed="9.19" length="18.98" width="3.50" shape="611.00,248.25 615.70,249.05 619.06,251.44 621.08,255.42 621.75,261.00"/>
    </edge>
    <edge id=":rr1_c0" function="crossing" crossingEdges="rr1_g21 g21_rr1">
        <lane id=":rr1_c0_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="613.00,257.00 613.00,243.00" outlineShape="611.00,257.00 611.00,242.90 611.61,242.89 612.11,242.56 612.50,242.00 612.78,241.22 612.87,240.65 615.00,243.00 615.00,257.00 612.87,259.35 612.78,258.78 612.50,258.00 612.11,257.44 611.61,257.11"/>
    </edge>
    <edge id=":rr1_w0" function="walkingarea">
        <lane id=":rr1_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.24" width="4.00" shape="611.00,241.00 611.00,243.00 611.61,242.89 612.11,242.56 612.50,242.00 612.78,241.22 612.94,240.22"/>
    </edge>
    <edge id=":rr1_w1" function="walkingarea">
        <lane id=":rr1_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.24" width="4.00" shape="611.00,257.00 611.00,259.00 612.94,259.78 612.78,258.78 612.50,258.00 612.11,257.44 611.61,257.11"/>
    </edge>
    <edge id=":rr2_0" function="internal">
        <lane id=":rr2_0_0" index="0" disallow="pedestrian" speed="6.11" length="7.73" width="3.50" shape="614.75,386.00 614.52,383.48 613.81,381.69 612.64,380.61 611.00,380.25"/>
    </edge>
    <edge id=":rr2_1" function="internal">
        <lane id=":rr2_1_0" index="0" disallow="pedestrian" speed="22.22" length="22.00" width="3.50" shape="614.75,386.00 614.75,364.00"/>
        <lane id=":rr2_1_1" index="1" disallow="pedestrian" speed="22.22" length="22.00" width="3.50" shape="618.25,386.00 618.25,364.00"/>
    </edge>
    <edge id=":rr2_3" function="internal">
        <lane id=":rr2_3_0" index="0" disallow="pedestrian" speed="22.22" length="22.00" width="3.50" shape="625.25,364.00 625.25,386.00"/>
        <lane id=":rr2_3_1" index="1" disallow="pedestrian" speed="22.22" length="22.00" width="3.50" shape="621.75,364.00 621.75,386.00"/>
    </edge>
    <edge id=":rr2_5" function="internal">
        <lane id=":rr2_5_0" index="0" disallow="pedestrian" speed="9.19" length="5.91" width="3.50" shape="621.75,364.00 621.08,369.58 620.95,369.84"/>
    </edge>
    <edge id=":rr2_8" function="internal">
        <lane id=":rr2_8_0" index="0" disallow="pedestrian" speed="9.19" length="13.07" width="3.50" shape="620.95,369.84 619.06,373.56 615.70,375.95 611.00,376.75"/>
    </edge>
    <edge id=":rr2_6" function="internal">
        <lane id=":rr2_6_0" index="0" disallow="pedestrian" speed="6.11" length="7.73" width="3.50" shape="611.00,369.75 612.64,369.39 613.81,368.31 614.52,366.52 614.75,364.00"/>
    </edge>
    <edge id=":rr2_7" function="internal">
        <lane id=":rr2_7_0" index="0" disallow="pedestrian" speed="9.19" length="18.98" width="3.50" shape="611.00,373.25 615.70,374.05 619.06,376.44 621.08,380.42 621.75,386.00"/>
    </edge>
    <edge id=":rr2_c0" function="crossing" crossingEdges="rr2_g22 g22_rr2">
        <lane id=":rr2_c0_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="613.00,382.00 613.00,368.00" outlineShape="611.00,382.00 611.00,368.00 611.61,367.89 612.11,367.56 612.50,367.00 612.78,366.22 612.87,365.65 615.00,368.00 615.00,382.00 612.87,384.35 612.78,383.78 612.50,383.00 612.11,382.44 611.61,382.11"/>
    </edge>
    <edge id=":rr2_w0" function="walkingarea">
        <lane id=":rr2_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.24" width="4.00" shape="611.00,366.00 611.00,368.00 611.61,367.89 612.11,367.56 612.50,367.00 612.78,366.22 612.94,365.22"/>
    </edge>
    <edge id=":rr2_w1" function="walkingarea">
        <lane id=":rr2_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.24" width="4.00" shape="611.00,382.00 611.00,384.00 612.94,384.78 612.78,383.78 612.50,383.00 612.11,382.44 611.61,382.11"/>
    </edge>
    <edge id=":rt0_0" function="internal">
        <lane id=":rt0_0_0" index="0" disallow="pedestrian" speed="22.22" length="22.00" width="3.50" shape="166.00,505.25 144.00,505.25"/>
        <lane id=":rt0_0_1" index="1" disallow="pedestrian" speed="22.22" length="22.00" width="3.50" shape="166.00,501.75 144.00,501.75"/>
    </edge>
    <edge id=":rt0_2" function="internal">
        <lane id=":rt0_2_0" index="0" disallow="pedestrian" speed="9.19" length="5.91" width="3.50" shape="166.00,501.75 160.42,501.08 160.16,500.95"/>
    </edge>
    <edge id=":rt0_8" function="internal">
        <lane id=":rt0_8_0" index="0" disallow="pedestrian" speed="9.19" length="13.07" width="3.50" shape="160.16,500.95 156.44,499.06 154.05,495.70 153.25,491.00"/>
    </edge>
    <edge id=":rt0_3" function="internal">
        <lane id=":rt0_3_0" index="0" disallow="pedestrian" speed="6.11" length="7.73" width="3.50" shape="160.25,491.00 160.61,492.64 161.69,493.81 163.48,494.52 166.00,494.75"/>
    </edge>
    <edge id=":rt0_4" function="internal">
        <lane id=":rt0_4_0" index="0" disallow="pedestrian" speed="9.19" length="18.98" width="3.50" shape="156.75,491.00 155.95,495.70 153.56,499.06 149.58,501.08 144.00,501.75"/>
    </edge>
    <edge id=":rt0_5" function="internal">
        <lane id=":rt0_5_0" index="0" disallow="pedestrian" speed="6.11" length="7.73" width="3.50" shape="144.00,494.75 146.52,494.52 148.31,493.81 149.39,492.64 149.75,491.00"/>
    </edge>
    <edge id=":rt0_6" function="internal">
        <lane id=":rt0_6_0" index="0" disallow="pedestrian" speed="22.22" length="22.00" width="3.50" shape="144.00,494.75 166.00,494.75"/>
        <lane id=":rt0_6_1" index="1" disallow="pedestrian" speed="22.22" length="22.00" width="3.50" shape="144.00,498.25 166.00,498.25"/>
    </edge>
    <edge id=":rt0_c0" function="crossing" crossingEdges="rt0_g02 g02_rt0">
        <lane id=":rt0_c0_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="148.00,493.00 162.00,493.00" outlineShape="147.90,491.00 162.10,491.00 162.11,491.61 162.44,492.11 163.00,492.50 163.78,492.78 164.35,492.87 162.00,495.00 148.00,495.00 145.65,492.87 146.22,492.78 147.00,492.50 147.56,492.11 147.89,491.61"/>
    </edge>
    <edge id=":rt0_w0" function="walkingarea">
        <lane id=":rt0_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.24" width="4.00" shape="164.00,491.00 162.00,491.00 162.11,491.61 162.44,492.11 163.00,492.50 163.78,492.78 164.78,492.94"/>
    </edge>
    <edge id=":rt0_w1" function="walkingarea">
        <lane id=":rt0_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.24" width="4.00" shape="148.00,491.00 146.00,491.00 145.22,492.94 146.22,492.78 147.00,492.50 147.56,492.11 147.89,491.61"/>
    </edge>
    <edge id=":rt1_0" function="internal">
        <lane id=":rt1_0_0" index="0" disallow="pedestrian" speed="22.22" length="22.00" width="3.50" shape="321.00,505.25 299.00,505.25"/>
        <lane id=":rt1_0_1" index="1" disallow="pedestrian" speed="22.22" length="22.00" width="3.50" shape="321.00,501.75 299.00,501.75"/>
    </edge>
    <edge id=":rt1_2" function="internal">
        <lane id=":rt1_2_0" index="0" disallow="pedestrian" speed="9.19" length="5.91" width="3.50" shape="321.00,501.75 315.42,501.08 315.16,500.95"/>
    </edge>
    <edge id=":rt1_9" function="internal">
        <lane id=":rt1_9_0" index="0" disallow="pedestrian" speed="9.19" length="13.07" width="3.50" shape="315.16,500.95 311.44,499.06 309.05,495.70 308.25,491.00"/>
    </edge>
    <edge id=":rt1_3" function="internal">
        <lane id=":rt1_3_0" index="0" disallow="pedestrian" speed="6.11" length="7.73" width="3.50" shape="315.25,491.00 315.61,492.64 316.69,493.81 318.48,494.52 321.00,494.75"/>
        <lane id=":rt1_3_1" index="1" disallow="pedestrian" speed="7.80" length="13.34" width="3.50" shape="311.75,491.00 312.33,494.17 314.06,496.44 316.95,497.80 321.00,498.25"/>
    </edge>
    <edge id=":rt1_5" function="internal">
        <lane id=":rt1_5_0" index="0" disallow="pedestrian" speed="9.19" length="18.98" width="3.50" shape="311.75,491.00 310.95,495.70 308.56,499.06 304.58,501.08 299.00,501.75"/>
    </edge>
    <edge id=":rt1_6" function="internal">
        <lane id=":rt1_6_0" index="0" disallow="pedestrian" speed="6.11" length="7.73" width="3.50" shape="299.00,494.75 301.52,494.52 303.31,493.81 304.39,492.64 304.75,491.00"/>
    </edge>
    <edge id=":rt1_7" function="internal">
        <lane id=":rt1_7_0" index="0" disallow="pedestrian" speed="22.22" length="22.00" width="3.50" shape="299.00,494.75 321.00,494.75"/>
        <lane id=":rt1_7_1" index="1" disallow="pedestrian" speed="22.22" length="22.00" width="3.50" shape="299.00,498.25 321.00,498.25"/>
    </edge>
    <edge id=":rt1_c0" function="crossing" crossingEdges="rt1_g12 g12_rt1">
        <lane id=":rt1_c0_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="303.00,493.00 317.00,493.00" outlineShape="303.00,491.00 317.00,491.00 317.11,491.61 317.44,492.11 318.00,492.50 318.78,492.78 319.35,492.87 317.00,495.00 303.00,495.00 300.65,492.87 301.22,492.78 302.00,492.50 302.56,492.11 302.89,491.61"/>
    </edge>
    <edge id=":rt1_w0" function="walkingarea">
        <lane id=":rt1_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.24" width="4.00" shape="319.00,491.00 317.00,491.00 317.11,491.61 317.44,492.11 318.00,492.50 318.78,492.78 319.78,492.94"/>
    </edge>
    <edge id=":rt1_w1" function="walkingarea">
        <lane id=":rt1_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.24" width="4.00" shape="303.00,491.00 301.00,491.00 300.22,492.94 301.22,492.78 302.00,492.50 302.56,492.11 302.89,491.61"/>
    </edge>
    <edge id=":rt2_0" function="internal">
        <lane id=":rt2_0_0" index="0" disallow="pedestrian" speed="22.22" length="22.00" width="3.50" shape="476.00,505.25 454.00,505.25"/>
        <lane id=":rt2_0_1" index="1" disallow="pedestrian" speed="22.22" length="22.00" width="3.50" shape="476.00,501.75 454.00,501.75"/>
    </edge>
    <edge id=":rt2_2" function="internal">
        <lane id=":rt2_2_0" index="0" disallow="pedestrian" speed="9.19" length="5.91" width="3.50" shape="476.00,501.75 470.42,501.08 470.16,500.95"/>
    </edge>
    <edge id=":rt2_8" function="internal">
        <lane id=":rt2_8_0" index="0" disallow="pedestrian" speed="9.19" length="13.07" width="3.50" shape="470.16,500.95 466.44,499.06 464.05,495.70 463.25,491.00"/>
    </edge>
    <edge id=":rt2_3" function="internal">
        <lane id=":rt2_3_0" index="0" disallow="pedestrian" speed="6.11" length="7.73" width="3.50" shape="470.25,491.00 470.61,492.64 471.69,493.81 473.48,494.52 476.00,494.75"/>
    </edge>
    <edge id=":rt2_4" function="internal">
        <lane id=":rt2_4_0" index="0" disallow="pedestrian" speed="9.19" length="18.98" width="3.50" shape="466.75,491.00 465.95,495.70 463.56,499.06 459.58,501.08 454.00,501.75"/>
    </edge>
    <edge id=":rt2_5" function="internal">
        <lane id=":rt2_5_0" index="0" disallow="pedestrian" speed="6.11" length="7.73" width="3.50" shape="454.00,494.75 456.52,494.52 458.31,493.81 459.39,492.64 459.75,491.00"/>
    </edge>
    <edge id=":rt2_6" function="internal">
        <lane id=":rt2_6_0" index="0" disallow="pedestrian" speed="22.22" length="22.00" width="3.50" shape="454.00,494.75 476.00,494.75"/>
        <lane id=":rt2_6_1" index="1" disallow="pedestrian" speed="22.22" length="22.00" width="3.50" shape="454.00,498.25 476.00,498.25"/>
    </edge>
    <edge id=":rt2_c0" function="crossing" crossingEdges="rt2_g22 g22_rt2">
        <lane id=":rt2_c0_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="458.00,493.00 472.00,493.00" outlineShape="458.00,491.00 472.00,491.00 472.11,491.61 472.44,492.11 473.00,492.50 473.78,492.78 474.35,492.87 472.00,495.00 458.00,495.00 455.65,492.87 456.22,492.78 457.00,492.50 457.56,492.11 457.89,491.61"/>
    </edge>
    <edge id=":rt2_w0" function="walkingarea">
        <lane id=":rt2_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.24" width="4.00" shape="474.00,491.00 472.00,491.00 472.11,491.61 472.44,492.11 473.00,492.50 473.78,492.78 474.78,492.94"/>
    </edge>
    <edge id=":rt2_w1" function="walkingarea">
        <lane id=":rt2_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.24" width="4.00" shape="458.00,491.00 456.00,491.00 455.22,492.94 456.22,492.78 457.00,492.50 457.56,492.11 457.89,491.61"/>
    </edge>

    <edge id="g00_g01" from="g00" to="g01" priority="3">
        <lane id="g00_g01_0" index="0" allow="pedestrian" speed="13.89" length="103.00" width="2.00" shape="163.00,136.00 163.00,239.00"/>
        <lane id="g00_g01_1" index="1" disallow="pedestrian" speed="13.89" length="103.00" width="3.50" shape="160.25,136.00 160.25,239.00"/>
        <lane id="g00_g01_2" index="2" disallow="pedestrian" speed="13.89" length="103.00" width="3.50" shape="156.75,136.00 156.75,239.00"/>
    </edge>
    <edge id="g00_g10" from="g00" to="g10" priority="3">
        <lane id="g00_g10_0" index="0" allow="pedestrian" speed="13.89" length="133.00" width="2.00" shape="166.00,117.00 299.00,117.00"/>
        <lane id="g00_g10_1" index="1" disallow="pedestrian" speed="13.89" length="133.00" width="3.50" shape="166.00,119.75 299.00,119.75"/>
        <lane id="g00_g10_2" index="2" disallow="pedestrian" speed="13.89" length="133.00" width="3.50" shape="166.00,123.25 299.00,123.25"/>
    </edge>
    <edge id="g00_rb0" from="g00" to="rb0" priority="3">
        <lane id="g00_rb0_0" index="0" allow="pedestrian" speed="13.89" length="105.00" width="2.00" shape="147.00,114.00 147.00,9.00"/>
        <lane id="g00_rb0_1" index="1" disallow="pedestrian" speed="13.89" length="105.00" width="3.50" shape="149.75,114.00 149.75,9.00"/>
        <lane id="g00_rb0_2" index="2" disallow="pedestrian" speed="13.89" length="105.00" width="3.50" shape="153.25,114.00 153.25,9.00"/>
    </edge>
    <edge id="g00_rl0" from="g00" to="rl0" priority="3">
        <lane id="g00_rl0_0" index="0" allow="pedestrian" speed="13.89" length="135.00" width="2.00" shape="144.00,133.00 9.00,133.00"/>
        <lane id="g00_rl0_1" index="1" disallow="pedestrian" speed="13.89" length="135.00" width="3.50" shape="144.00,130.25 9.00,130.25"/>
        <lane id="g00_rl0_2" index="2" disallow="pedestrian" speed="13.89" length="135.00" width="3.50" shape="144.00,126.75 9.00,126.75"/>
    </edge>
    <edge id="g01_g00" from="g01" to="g00" priority="3">
        <lane id="g01_g00_0" index="0" allow="pedestrian" speed="13.89" length="103.00" width="2.00" shape="147.00,239.00 147.00,136.00"/>
        <lane id="g01_g00_1" index="1" disallow="pedestrian" speed="13.89" length="103.00" width="3.50" shape="149.75,239.00 149.75,136.00"/>
        <lane id="g01_g00_2" index="2" disallow="pedestrian" speed="13.89" length="103.00" width="3.50" shape="153.25,239.00 153.25,136.00"/>
    </edge>
    <edge id="g01_g02" from="g01" to="g02" priority="3">
        <lane id="g01_g02_0" index="0" allow="pedestrian" speed="13.89" length="103.00" width="2.00" shape="163.00,261.00 163.00,364.00"/>
        <lane id="g01_g02_1" index="1" disallow="pedestrian" speed="13.89" length="103.00" width="3.50" shape="160.25,261.00 160.25,364.00"/>
        <lane id="g01_g02_2" index="2" disallow="pedestrian" speed="13.89" length="103.00" width="3.50" shape="156.75,261.00 156.75,364.00"/>
    </edge>
    <edge id="g01_m1a" from="g01" to="m1a" priority="3">
        <lane id="g01_m1a_0" index="0" allow="pedestrian" speed="13.89" length="59.00" width="2.00" shape="166.00,242.00 225.00,242.00"/>
        <lane id="g01_m1a_1" index="1" disallow="pedestrian" speed="13.89" length="59.00" width="3.50" shape="166.00,244.75 225.00,244.75"/>
        <lane id="g01_m1a_2" index="2" disallow="pedestrian" speed="13.89" length="59.00" width="3.50" shape="166.00,248.25 225.00,248.25"/>
    </edge>
    <edge id="g01_rl1" from="g01" to="rl1" priority="3">
        <lane id="g01_rl1_0" index="0" allow="pedestrian" speed="13.89" length="135.00" width="2.00" shape="144.00,258.00 9.00,258.00"/>
        <lane id="g01_rl1_1" index="1" disallow="pedestrian" speed="13.89" length="135.00" width="3.50" shape="144.00,255.25 9.00,255.25"/>
        <lane id="g01_rl1_2" index="2" disallow="pedestrian" speed="13.89" length="135.00" width="3.50" shape="144.00,251.75 9.00,251.75"/>
    </edge>
    <edge id="g02_g01" from="g02" to="g01" priority="3">
        <lane id="g02_g01_0" index="0" allow="pedestrian" speed="13.89" length="103.00" width="2.00" shape="147.00,364.00 147.00,261.00"/>
        <lane id="g02_g01_1" index="1" disallow="pedestrian" speed="13.89" length="103.00" width="3.50" shape="149.75,364.00 149.75,261.00"/>
        <lane id="g02_g01_2" index="2" disallow="pedestrian" speed="13.89" length="103.00" width="3.50" shape="153.25,364.00 153.25,261.00"/>
    </edge>
    <edge id="g02_m1b" from="g02" to="m1b" priority="3">
        <lane id="g02_m1b_0" index="0" allow="pedestrian" speed="13.89" length="59.00" width="2.00" shape="166.00,367.00 225.00,367.00"/>
        <lane id="g02_m1b_1" index="1" disallow="pedestrian" speed="13.89" length="59.00" width="3.50" shape="166.00,369.75 225.00,369.75"/>
        <lane id="g02_m1b_2" index="2" disallow="pedestrian" speed="13.89" length="59.00" width="3.50" shape="166.00,373.25 225.00,373.25"/>
    </edge>
    <edge id="g02_rl2" from="g02" to="rl2" priority="3">
        <lane id="g02_rl2_0" index="0" allow="pedestrian" speed="13.89" length="135.00" width="2.00" shape="144.00,383.00 9.00,383.00"/>
        <lane id="g02_rl2_1" index="1" disallow="pedestrian" speed="13.89" length="135.00" width="3.50" shape="144.00,380.25 9.00,380.25"/>
        <lane id="g02_rl2_2" index="2" disallow="pedestrian" speed="13.89" length="135.00" width="3.50" shape="144.00,376.75 9.00,376.75"/>
    </edge>
    <edge id="g02_rt0" from="g02" to="rt0" priority="3">
        <lane id="g02_rt0_0" index="0" allow="pedestrian" speed="13.89" length="105.00" width="2.00" shape="163.00,386.00 163.00,491.00"/>
        <lane id="g02_rt0_1" index="1" disallow="pedestrian" speed="13.89" length="105.00" width="3.50" shape="160.25,386.00 160.25,491.00"/>
        <lane id="g02_rt0_2" index="2" disallow="pedestrian" speed="13.89" length="105.00" width="3.50" shape="156.75,386.00 156.75,491.00"/>
    </edge>
    <edge id="g10_g00" from="g10" to="g00" priority="3">
        <lane id="g10_g00_0" index="0" allow="pedestrian" speed="13.89" length="133.00" width="2.00" shape="299.00,133.00 166.00,133.00"/>
        <lane id="g10_g00_1" index="1" disallow="pedestrian" speed="13.89" length="133.00" width="3.50" shape="299.00,130.25 166.00,130.25"/>
        <lane id="g10_g00_2" index="2" disallow="pedestrian" speed="13.89" length="133.00" width="3.50" shape="299.00,126.75 166.00,126.75"/>
    </edge>
    <edge id="g10_m2a" from="g10" to="m2a" priority="3">
        <lane id="g10_m2a_0" index="0" allow="pedestrian" speed="13.89" length="44.00" width="2.00" shape="318.00,136.00 318.00,180.00"/>
        <lane id="g10_m2a_1" index="1" disallow="pedestrian" speed="13.89" length="44.00" width="3.50" shape="315.25,136.00 315.25,180.00"/>
        <lane id="g10_m2a_2" index="2" disallow="pedestrian" speed="13.89" length="44.00" width="3.50" shape="311.75,136.00 311.75,180.00"/>
    </edge>
    <edge id="g10_m3b" from="g10" to="m3b" priority="3">
        <lane id="g10_m3b_0" index="0" allow="pedestrian" speed="13.89" length="59.00" width="2.00" shape="321.00,117.00 380.00,117.00"/>
        <lane id="g10_m3b_1" index="1" disallow="pedestrian" speed="13.89" length="59.00" width="3.50" shape="321.00,119.75 380.00,119.75"/>
        <lane id="g10_m3b_2" index="2" disallow="pedestrian" speed="13.89" length="59.00" width="3.50" shape="321.00,123.25 380.00,123.25"/>
    </edge>
    <edge id="g10_rb1" from="g10" to="rb1" priority="3">
        <lane id="g10_rb1_0" index="0" allow="pedestrian" speed="13.89" length="105.00" width="2.00" shape="302.00,114.00 302.00,9.00"/>
        <lane id="g10_rb1_1" index="1" disallow="pedestrian" speed="13.89" length="105.00" width="3.50" shape="304.75,114.00 304.75,9.00"/>
        <lane id="g10_rb1_2" index="2" disallow="pedestrian" speed="13.89" length="105.00" width="3.50" shape="308.25,114.00 308.25,9.00"/>
    </edge>
    <edge id="g11_g12" from="g11" to="g12" priority="3">
        <lane id="g11_g12_0" index="0" allow="pedestrian" speed="13.89" length="103.00" width="2.00" shape="318.00,261.00 318.00,364.00"/>
        <lane id="g11_g12_1" index="1" disallow="pedestrian" speed="13.89" length="103.00" width="3.50" shape="315.25,261.00 315.25,364.00"/>
        <lane id="g11_g12_2" index="2" disallow="pedestrian" speed="13.89" length="103.00" width="3.50" shape="311.75,261.00 311.75,364.00"/>
    </edge>
    <edge id="g11_g21" from="g11" to="g21" priority="3">
        <lane id="g11_g21_0" index="0" allow="pedestrian" speed="13.89" length="133.00" width="2.00" shape="321.00,242.00 454.00,242.00"/>
        <lane id="g11_g21_1" index="1" disallow="pedestrian" speed="13.89" length="133.00" width="3.50" shape="321.00,244.75 454.00,244.75"/>
        <lane id="g11_g21_2" index="2" disallow="pedestrian" speed="13.89" length="133.00" width="3.50" shape="321.00,248.25 454.00,248.25"/>
    </edge>
    <edge id="g11_m1a" from="g11" to="m1a" priority="3">
        <lane id="g11_m1a_0" index="0" allow="pedestrian" speed="13.89" length="59.00" width="2.00" shape="299.00,258.00 240.00,258.00"/>
        <lane id="g11_m1a_1" index="1" disallow="pedestrian" speed="13.89" length="59.00" width="3.50" shape="299.00,255.25 240.00,255.25"/>
        <lane id="g11_m1a_2" index="2" disallow="pedestrian" speed="13.89" length="59.00" width="3.50" shape="299.00,251.75 240.00,251.75"/>
    </edge>
    <edge id="g11_m2a" from="g11" to="m2a" priority="3">
        <lane id="g11_m2a_0" index="0" allow="pedestrian" speed="13.89" length="44.00" width="2.00" shape="302.00,239.00 302.00,195.00"/>
        <lane id="g11_m2a_1" index="1" disallow="pedestrian" speed="13.89" length="44.00" width="3.50" shape="304.75,239.00 304.75,195.00"/>
        <lane id="g11_m2a_2" index="2" disallow="pedestrian" speed="13.89" length="44.00" width="3.50" shape="308.25,239.00 308.25,195.00"/>
    </edge>
    <edge id="g12_g11" from="g12" to="g11" priority="3">
        <lane id="g12_g11_0" index="0" allow="pedestrian" speed="13.89" length="103.00" width="2.00" shape="302.00,364.00 302.00,261.00"/>
        <lane id="g12_g11_1" index="1" disallow="pedestrian" speed="13.89" length="103.00" width="3.50" shape="304.75,364.00 304.75,261.00"/>
        <lane id="g12_g11_2" index="2" disallow="pedestrian" speed="13.89" length="103.00" width="3.50" shape="308.25,364.00 308.25,261.00"/>
    </edge>
    <edge id="g12_g22" from="g12" to="g22" priority="3">
        <lane id="g12_g22_0" index="0" allow="pedestrian" speed="13.89" length="133.00" width="2.00" shape="321.00,367.00 454.00,367.00"/>
        <lane id="g12_g22_1" index="1" disallow="pedestrian" speed="13.89" length="133.00" width="3.50" shape="321.00,369.75 454.00,369.75"/>
        <lane id="g12_g22_2" index="2" disallow="pedestrian" speed="13.89" length="133.00" width="3.50" shape="321.00,373.25 454.00,373.25"/>
    </edge>
    <edge id="g12_m1b" from="g12" to="m1b" priority="3">
        <lane id="g12_m1b_0" index="0" allow="pedestrian" speed="13.89" length="59.00" width="2.00" shape="299.00,383.00 240.00,383.00"/>
        <lane id="g12_m1b_1" index="1" disallow="pedestrian" speed="13.89" length="59.00" width="3.50" shape="299.00,380.25 240.00,380.25"/>
        <lane id="g12_m1b_2" index="2" disallow="pedestrian" speed="13.89" length="59.00" width="3.50" shape="299.00,376.75 240.00,376.75"/>
    </edge>
    <edge id="g12_rt1" from="g12" to="rt1" priority="3">
        <lane id="g12_rt1_0" index="0" allow="pedestrian" speed="13.89" length="105.00" width="2.00" shape="318.00,386.00 318.00,491.00"/>
        <lane id="g12_rt1_1" index="1" disallow="pedestrian" speed="13.89" length="105.00" width="3.50" shape="315.25,386.00 315.25,491.00"/>
        <lane id="g12_rt1_2" index="2" disallow="pedestrian" speed="13.89" length="105.00" width="3.50" shape="311.75,386.00 311.75,491.00"/>
    </edge>
    <edge id="g20_m2b" from="g20" to="m2b" priority="3">
        <lane id="g20_m2b_0" index="0" allow="pedestrian" speed="13.89" length="44.00" width="2.00" shape="473.00,136.00 473.00,180.00"/>
        <lane id="g20_m2b_1" index="1" disallow="pedestrian" speed="13.89" length="44.00" width="3.50" shape="470.25,136.00 470.25,180.00"/>
        <lane id="g20_m2b_2" index="2" disallow="pedestrian" speed="13.89" length="44.00" width="3.50" shape="466.75,136.00 466.75,180.00"/>
    </edge>
    <edge id="g20_m3b" from="g20" to="m3b" priority="3">
        <lane id="g20_m3b_0" index="0" allow="pedestrian" speed="13.89" length="59.00" width="2.00" shape="454.00,133.00 395.00,133.00"/>
        <lane id="g20_m3b_1" index="1" disallow="pedestrian" speed="13.89" length="59.00" width="3.50" shape="454.00,130.25 395.00,130.25"/>
        <lane id="g20_m3b_2" index="2" disallow="pedestrian" speed="13.89" length="59.00" width="3.50" shape="454.00,126.75 395.00,126.75"/>
    </edge>
    <edge id="g20_rb2" from="g20" to="rb2" priority="3">
        <lane id="g20_rb2_0" index="0" allow="pedestrian" speed="13.89" length="105.00" width="2.00" shape="457.00,114.00 457.00,9.00"/>
        <lane id="g20_rb2_1" index="1" disallow="pedestrian" speed="13.89" length="105.00" width="3.50" shape="459.75,114.00 459.75,9.00"/>
        <lane id="g20_rb2_2" index="2" disallow="pedestrian" speed="13.89" length="105.00" width="3.50" shape="463.25,114.00 463.25,9.00"/>
    </edge>
    <edge id="g20_rr0" from="g20" to="rr0" priority="3">
        <lane id="g20_rr0_0" index="0" allow="pedestrian" speed="13.89" length="135.00" width="2.00" shape="476.00,117.00 611.00,117.00"/>
        <lane id="g20_rr0_1" index="1" disallow="pedestrian" speed="13.89" length="135.00" width="3.50" shape="476.00,119.75 611.00,119.75"/>
        <lane id="g20_rr0_2" index="2" disallow="pedestrian" speed="13.89" length="135.00" width="3.50" shape="476.00,123.25 611.00,123.25"/>
    </edge>
    <edge id="g21_g11" from="g21" to="g11" priority="3">
        <lane id="g21_g11_0" index="0" allow="pedestrian" speed="13.89" length="133.00" width="2.00" shape="454.00,258.00 321.00,258.00"/>
        <lane id="g21_g11_1" index="1" disallow="pedestrian" speed="13.89" length="133.00" width="3.50" shape="454.00,255.25 321.00,255.25"/>
        <lane id="g21_g11_2" index="2" disallow="pedestrian" speed="13.89" length="133.00" width="3.50" shape="454.00,251.75 321.00,251.75"/>
    </edge>
    <edge id="g21_g22" from="g21" to="g22" priority="3">
        <lane id="g21_g22_0" index="0" allow="pedestrian" speed="13.89" length="103.00" width="2.00" shape="473.00,261.00 473.00,364.00"/>
        <lane id="g21_g22_1" index="1" disallow="pedestrian" speed="13.89" length="103.00" width="3.50" shape="470.25,261.00 470.25,364.00"/>
        <lane id="g21_g22_2" index="2" disallow="pedestrian" speed="13.89" length="103.00" width="3.50" shape="466.75,261.00 466.75,364.00"/>
    </edge>
    <edge id="g21_m2b" from="g21" to="m2b" priority="3">
        <lane id="g21_m2b_0" index="0" allow="pedestrian" speed="13.89" length="44.00" width="2.00" shape="457.00,239.00 457.00,195.00"/>
        <lane id="g21_m2b_1" index="1" disallow="pedestrian" speed="13.89" length="44.00" width="3.50" shape="459.75,239.00 459.75,195.00"/>
        <lane id="g21_m2b_2" index="2" disallow="pedestrian" speed="13.89" length="44.00" width="3.50" shape="463.25,239.00 463.25,195.00"/>
    </edge>
    <edge id="g21_rr1" from="g21" to="rr1" priority="3">
        <lane id="g21_rr1_0" index="0" allow="pedestrian" speed="13.89" length="135.00" width="2.00" shape="476.00,242.00 611.00,242.00"/>
        <lane id="g21_rr1_1" index="1" disallow="pedestrian" speed="13.89" length="135.00" width="3.50" shape="476.00,244.75 611.00,244.75"/>
        <lane id="g21_rr1_2" index="2" disallow="pedestrian" speed="13.89" length="135.00" width="3.50" shape="476.00,248.25 611.00,248.25"/>
    </edge>
    <edge id="g22_g12" from="g22" to="g12" priority="3">
        <lane id="g22_g12_0" index="0" allow="pedestrian" speed="13.89" length="133.00" width="2.00" shape="454.00,383.00 321.00,383.00"/>
        <lane id="g22_g12_1" index="1" disallow="pedestrian" speed="13.89" length="133.00" width="3.50" shape="454.00,380.25 321.00,380.25"/>
        <lane id="g22_g12_2" index="2" disallow="pedestrian" speed="13.89" length="133.00" width="3.50" shape="454.00,376.75 321.00,376.75"/>
    </edge>
    <edge id="g22_g21" from="g22" to="g21" priority="3">
        <lane id="g22_g21_0" index="0" allow="pedestrian" speed="13.89" length="103.00" width="2.00" shape="457.00,364.00 457.00,261.00"/>
        <lane id="g22_g21_1" index="1" disallow="pedestrian" speed="13.89" length="103.00" width="3.50" shape="459.75,364.00 459.75,261.00"/>
        <lane id="g22_g21_2" index="2" disallow="pedestrian" speed="13.89" length="103.00" width="3.50" shape="463.25,364.00 463.25,261.00"/>
    </edge>
    <edge id="g22_rr2" from="g22" to="rr2" priority="3">
        <lane id="g22_rr2_0" index="0" allow="pedestrian" speed="13.89" length="135.00" width="2.00" shape="476.00,367.00 611.00,367.00"/>
        <lane id="g22_rr2_1" index="1" disallow="pedestrian" speed="13.89" length="135.00" width="3.50" shape="476.00,369.75 611.00,369.75"/>
        <lane id="g22_rr2_2" index="2" disallow="pedestrian" speed="13.89" length="135.00" width="3.50" shape="476.00,373.25 611.00,373.25"/>
    </edge>
    <edge id="g22_rt2" from="g22" to="rt2" priority="3">
        <lane id="g22_rt2_0" index="0" allow="pedestrian" speed="13.89" length="105.00" width="2.00" shape="473.00,386.00 473.00,491.00"/>
        <lane id="g22_rt2_1" index="1" disallow="pedestrian" speed="13.89" length="105.00" width="3.50" shape="470.25,386.00 470.25,491.00"/>
        <lane id="g22_rt2_2" index="2" disallow="pedestrian" speed="13.89" length="105.00" width="3.50" shape="466.75,386.00 466.75,491.00"/>
    </edge>
    <edge id="m1a_g01" from="m1a" to="g01" priority="3">
        <lane id="m1a_g01_0" index="0" allow="pedestrian" speed="13.89" length="59.00" width="2.00" shape="225.00,258.00 166.00,258.00"/>
        <lane id="m1a_g01_1" index="1" disallow="pedestrian" speed="13.89" length="59.00" width="3.50" shape="225.00,255.25 166.00,255.25"/>
        <lane id="m1a_g01_2" index="2" disallow="pedestrian" speed="13.89" length="59.00" width="3.50" shape="225.00,251.75 166.00,251.75"/>
    </edge>
    <edge id="m1a_g11" from="m1a" to="g11" priority="3">
        <lane id="m1a_g11_0" index="0" allow="pedestrian" speed="13.89" length="59.00" width="2.00" shape="240.00,242.00 299.00,242.00"/>
        <lane id="m1a_g11_1" index="1" disallow="pedestrian" speed="13.89" length="59.00" width="3.50" shape="240.00,244.75 299.00,244.75"/>
        <lane id="m1a_g11_2" index="2" disallow="pedestrian" speed="13.89" length="59.00" width="3.50" shape="240.00,248.25 299.00,248.25"/>
    </edge>
    <edge id="m1a_m1b" from="m1a" to="m1b" priority="1">
        <lane id="m1a_m1b_0" index="0" allow="pedestrian" speed="11.11" length="103.00" width="2.00" shape="237.00,261.00 237.00,364.00"/>
        <lane id="m1a_m1b_1" index="1" disallow="pedestrian" speed="11.11" length="103.00" width="3.50" shape="234.25,261.00 234.25,364.00"/>
    </edge>
    <edge id="m1b_g02" from="m1b" to="g02" priority="3">
        <lane id="m1b_g02_0" index="0" allow="pedestrian" speed="13.89" length="59.00" width="2.00" shape="225.00,383.00 166.00,383.00"/>
        <lane id="m1b_g02_1" index="1" disallow="pedestrian" speed="13.89" length="59.00" width="3.50" shape="225.00,380.25 166.00,380.25"/>
        <lane id="m1b_g02_2" index="2" disallow="pedestrian" speed="13.89" length="59.00" width="3.50" shape="225.00,376.75 166.00,376.75"/>
    </edge>
    <edge id="m1b_g12" from="m1b" to="g12" priority="3">
        <lane id="m1b_g12_0" index="0" allow="pedestrian" speed="13.89" length="59.00" width="2.00" shape="240.00,367.00 299.00,367.00"/>
        <lane id="m1b_g12_1" index="1" disallow="pedestrian" speed="13.89" length="59.00" width="3.50" shape="240.00,369.75 299.00,369.75"/>
        <lane id="m1b_g12_2" index="2" disallow="pedestrian" speed="13.89" length="59.00" width="3.50" shape="240.00,373.25 299.00,373.25"/>
    </edge>
    <edge id="m1b_m1a" from="m1b" to="m1a" priority="1">
        <lane id="m1b_m1a_0" index="0" allow="pedestrian" speed="11.11" length="103.00" width="2.00" shape="228.00,364.00 228.00,261.00"/>
        <lane id="m1b_m1a_1" index="1" disallow="pedestrian" speed="11.11" length="103.00" width="3.50" shape="230.75,364.00 230.75,261.00"/>
    </edge>
    <edge id="m2a_g10" from="m2a" to="g10" priority="3">
        <lane id="m2a_g10_0" index="0" allow="pedestrian" speed="13.89" length="44.00" width="2.00" shape="302.00,180.00 302.00,136.00"/>
        <lane id="m2a_g10_1" index="1" disallow="pedestrian" speed="13.89" length="44.00" width="3.50" shape="304.75,180.00 304.75,136.00"/>
        <lane id="m2a_g10_2" index="2" disallow="pedestrian" speed="13.89" length="44.00" width="3.50" shape="308.25,180.00 308.25,136.00"/>
    </edge>
    <edge id="m2a_g11" from="m2a" to="g11" priority="3">
        <lane id="m2a_g11_0" index="0" allow="pedestrian" speed="13.89" length="44.00" width="2.00" shape="318.00,195.00 318.00,239.00"/>
        <lane id="m2a_g11_1" index="1" disallow="pedestrian" speed="13.89" length="44.00" width="3.50" shape="315.25,195.00 315.25,239.00"/>
        <lane id="m2a_g11_2" index="2" disallow="pedestrian" speed="13.89" length="44.00" width="3.50" shape="311.75,195.00 311.75,239.00"/>
    </edge>
    <edge id="m2a_m2b" from="m2a" to="m2b" priority="1">
        <lane id="m2a_m2b_0" index="0" allow="pedestrian" speed="11.11" length="133.00" width="2.00" shape="321.00,183.00 454.00,183.00"/>
        <lane id="m2a_m2b_1" index="1" disallow="pedestrian" speed="11.11" length="133.00" width="3.50" shape="321.00,185.75 454.00,185.75"/>
    </edge>
    <edge id="m2b_g20" from="m2b" to="g20" priority="3">
        <lane id="m2b_g20_0" index="0" allow="pedestrian" speed="13.89" length="44.00" width="2.00" shape="457.00,180.00 457.00,136.00"/>
        <lane id="m2b_g20_1" index="1" disallow="pedestrian" speed="13.89" length="44.00" width="3.50" shape="459.75,180.00 459.75,136.00"/>
        <lane id="m2b_g20_2" index="2" disallow="pedestrian" speed="13.89" length="44.00" width="3.50" shape="463.25,180.00 463.25,136.00"/>
    </edge>
    <edge id="m2b_g21" from="m2b" to="g21" priority="3">
        <lane id="m2b_g21_0" index="0" allow="pedestrian" speed="13.89" length="44.00" width="2.00" shape="473.00,195.00 473.00,239.00"/>
        <lane id="m2b_g21_1" index="1" disallow="pedestrian" speed="13.89" length="44.00" width="3.50" shape="470.25,195.00 470.25,239.00"/>
        <lane id="m2b_g21_2" index="2" disallow="pedestrian" speed="13.89" length="44.00" width="3.50" shape="466.75,195.00 466.75,239.00"/>
    </edge>
    <edge id="m2b_m2a" from="m2b" to="m2a" priority="1">
        <lane id="m2b_m2a_0" index="0" allow="pedestrian" speed="11.11" length="133.00" width="2.00" shape="454.00,192.00 321.00,192.00"/>
        <lane id="m2b_m2a_1" index="1" disallow="pedestrian" speed="11.11" length="133.00" width="3.50" shape="454.00,189.25 321.00,189.25"/>
    </edge>
    <edge id="m3a_m3b" from="m3a" to="m3b" priority="1">
        <lane id="m3a_m3b_0" index="0" allow="pedestrian" speed="11.11" length="105.00" width="2.00" shape="392.00,9.00 392.00,114.00"/>
        <lane id="m3a_m3b_1" index="1" disallow="pedestrian" speed="11.11" length="105.00" width="3.50" shape="389.25,9.00 389.25,114.00"/>
    </edge>
    <edge id="m3a_rb1" from="m3a" to="rb1" priority="4">
        <lane id="m3a_rb1_0" index="0" disallow="pedestrian" speed="22.22" length="59.00" width="3.50" shape="380.00,5.25 321.00,5.25"/>
        <lane id="m3a_rb1_1" index="1" disallow="pedestrian" speed="22.22" length="59.00" width="3.50" shape="380.00,1.75 321.00,1.75"/>
    </edge>
    <edge id="m3a_rb2" from="m3a" to="rb2" priority="4">
        <lane id="m3a_rb2_0" index="0" disallow="pedestrian" speed="22.22" length="59.00" width="3.50" shape="395.00,-5.25 454.00,-5.25"/>
        <lane id="m3a_rb2_1" index="1" disallow="pedestrian" speed="22.22" length="59.00" width="3.50" shape="395.00,-1.75 454.00,-1.75"/>
    </edge>
    <edge id="m3b_g10" from="m3b" to="g10" priority="3">
        <lane id="m3b_g10_0" index="0" allow="pedestrian" speed="13.89" length="59.00" width="2.00" shape="380.00,133.00 321.00,133.00"/>
        <lane id="m3b_g10_1" index="1" disallow="pedestrian" speed="13.89" length="59.00" width="3.50" shape="380.00,130.25 321.00,130.25"/>
        <lane id="m3b_g10_2" index="2" disallow="pedestrian" speed="13.89" length="59.00" width="3.50" shape="380.00,126.75 321.00,126.75"/>
    </edge>
    <edge id="m3b_g20" from="m3b" to="g20" priority="3">
        <lane id="m3b_g20_0" index="0" allow="pedestrian" speed="13.89" length="59.00" width="2.00" shape="395.00,117.00 454.00,117.00"/>
        <lane id="m3b_g20_1" index="1" disallow="pedestrian" speed="13.89" length="59.00" width="3.50" shape="395.00,119.75 454.00,119.75"/>
        <lane id="m3b_g20_2" index="2" disallow="pedestrian" speed="13.89" length="59.00" width="3.50" shape="395.00,123.25 454.00,123.25"/>
    </edge>
    <edge id="m3b_m3a" from="m3b" to="m3a" priority="1">
        <lane id="m3b_m3a_0" index="0" allow="pedestrian" speed="11.11" length="105.00" width="2.00" shape="383.00,114.00 383.00,9.00"/>
        <lane id="m3b_m3a_1" index="1" disallow="pedestrian" speed="11.11" length="105.00" width="3.50" shape="385.75,114.00 385.75,9.00"/>
    </edge>
    <edge id="rb0_g00" from="rb0" to="g00" priority="3">
        <lane id="rb0_g00_0" index="0" allow="pedestrian" speed="13.89" length="105.00" width="2.00" shape="163.00,9.00 163.00,114.00"/>
        <lane id="rb0_g00_1" index="1" disallow="pedestrian" speed="13.89" length="105.00" width="3.50" shape="160.25,9.00 160.25,114.00"/>
        <lane id="rb0_g00_2" index="2" disallow="pedestrian" speed="13.89" length="105.00" width="3.50" shape="156.75,9.00 156.75,114.00"/>
    </edge>
    <edge id="rb0_rb1" from="rb0" to="rb1" priority="4">
        <lane id="rb0_rb1_0" index="0" disallow="pedestrian" speed="22.22" length="133.00" width="3.50" shape="166.00,-5.25 299.00,-5.25"/>
        <lane id="rb0_rb1_1" index="1" disallow="pedestrian" speed="22.22" length="133.00" width="3.50" shape="166.00,-1.75 299.00,-1.75"/>
    </edge>
    <edge id="rb0_rl0" from="rb0" to="rl0" priority="4" shape="155.00,0.00 40.00,0.00 33.05,0.61 26.32,2.41 20.00,5.36 14.29,9.36 9.36,14.29 5.36,20.00 2.41,26.32 0.61,33.05 0.00,40.00 0.00,125.00">
        <lane id="rb0_rl0_0" index="0" disallow="pedestrian" speed="22.22" length="235.24" width="3.50" shape="144.00,5.25 40.23,5.25 33.96,5.80 28.12,7.36 22.64,9.92 17.68,13.40 13.40,17.68 9.92,22.64 7.36,28.12 5.80,33.96 5.25,40.23 5.25,114.00"/>
        <lane id="rb0_rl0_1" index="1" disallow="pedestrian" speed="22.22" length="235.24" width="3.50" shape="144.00,1.75 40.08,1.75 33.35,2.34 26.92,4.06 20.88,6.88 15.42,10.71 10.71,15.42 6.88,20.88 4.06,26.92 2.34,33.35 1.75,40.08 1.75,114.00"/>
    </edge>
    <edge id="rb1_g10" from="rb1" to="g10" priority="3">
        <lane id="rb1_g10_0" index="0" allow="pedestrian" speed="13.89" length="105.00" width="2.00" shape="318.00,9.00 318.00,114.00"/>
        <lane id="rb1_g10_1" index="1" disallow="pedestrian" speed="13.89" length="105.00" width="3.50" shape="315.25,9.00 315.25,114.00"/>
        <lane id="rb1_g10_2" index="2" disallow="pedestrian" speed="13.89" length="105.00" width="3.50" shape="311.75,9.00 311.75,114.00"/>
    </edge>
    <edge id="rb1_m3a" from="rb1" to="m3a" priority="4">
        <lane id="rb1_m3a_0" index="0" disallow="pedestrian" speed="22.22" length="59.00" width="3.50" shape="321.00,-5.25 380.00,-5.25"/>
        <lane id="rb1_m3a_1" index="1" disallow="pedestrian" speed="22.22" length="59.00" width="3.50" shape="321.00,-1.75 380.00,-1.75"/>
    </edge>
    <edge id="rb1_rb0" from="rb1" to="rb0" priority="4">
        <lane id="rb1_rb0_0" index="0" disallow="pedestrian" speed="22.22" length="133.00" width="3.50" shape="299.00,5.25 166.00,5.25"/>
        <lane id="rb1_rb0_1" index="1" disallow="pedestrian" speed="22.22" length="133.00" width="3.50" shape="299.00,1.75 166.00,1.75"/>
    </edge>
    <edge id="rb2_g20" from="rb2" to="g20" priority="3">
        <lane id="rb2_g20_0" index="0" allow="pedestrian" speed="13.89" length="105.00" width="2.00" shape="473.00,9.00 473.00,114.00"/>
        <lane id="rb2_g20_1" index="1" disallow="pedestrian" speed="13.89" length="105.00" width="3.50" shape="470.25,9.00 470.25,114.00"/>
        <lane id="rb2_g20_2" index="2" disallow="pedestrian" speed="13.89" length="105.00" width="3.50" shape="466.75,9.00 466.75,114.00"/>
    </edge>
    <edge id="rb2_m3a" from="rb2" to="m3a" priority="4">
        <lane id="rb2_m3a_0" index="0" disallow="pedestrian" speed="22.22" length="59.00" width="3.50" shape="454.00,5.25 395.00,5.25"/>
        <lane id="rb2_m3a_1" index="1" disallow="pedestrian" speed="22.22" length="59.00" width="3.50" shape="454.00,1.75 395.00,1.75"/>
    </edge>
    <edge id="rb2_rr0" from="rb2" to="rr0" priority="4" shape="465.00,0.00 580.00,0.00 586.95,0.61 593.68,2.41 600.00,5.36 605.71,9.36 610.64,14.29 614.64,20.00 617.59,26.32 619.39,33.05 620.00,40.00 620.00,125.00">
        <lane id="rb2_rr0_0" index="0" disallow="pedestrian" speed="22.22" length="246.26" width="3.50" shape="476.00,-5.25 580.23,-5.25 587.86,-4.58 595.48,-2.54 602.64,0.80 609.10,5.32 614.68,10.90 619.20,17.36 622.54,24.52 624.58,32.14 625.25,39.77 625.25,114.00"/>
        <lane id="rb2_rr0_1" index="1" disallow="pedestrian" speed="22.22" length="246.26" width="3.50" shape="476.00,-1.75 580.08,-1.75 587.25,-1.12 594.28,0.76 600.88,3.84 606.84,8.01 611.99,13.16 616.16,19.12 619.24,25.72 621.12,32.75 621.75,39.92 621.75,114.00"/>
    </edge>
    <edge id="rl0_g00" from="rl0" to="g00" priority="3">
        <lane id="rl0_g00_0" index="0" allow="pedestrian" speed="13.89" length="135.00" width="2.00" shape="9.00,117.00 144.00,117.00"/>
        <lane id="rl0_g00_1" index="1" disallow="pedestrian" speed="13.89" length="135.00" width="3.50" shape="9.00,119.75 144.00,119.75"/>
        <lane id="rl0_g00_2" index="2" disallow="pedestrian" speed="13.89" length="135.00" width="3.50" shape="9.00,123.25 144.00,123.25"/>
    </edge>
    <edge id="rl0_rb0" from="rl0" to="rb0" priority="4" shape="0.00,125.00 0.00,40.00 0.61,33.05 2.41,26.32 5.36,20.00 9.36,14.29 14.29,9.36 20.00,5.36 26.32,2.41 33.05,0.61 40.00,0.00 155.00,0.00">
        <lane id="rl0_rb0_0" index="0" disallow="pedestrian" speed="22.22" length="246.26" width="3.50" shape="-5.25,114.00 -5.25,39.77 -4.58,32.14 -2.54,24.52 0.80,17.36 5.32,10.90 10.90,5.32 17.36,0.80 24.52,-2.54 32.14,-4.58 39.77,-5.25 144.00,-5.25"/>
        <lane id="rl0_rb0_1" index="1" disallow="pedestrian" speed="22.22" length="246.26" width="3.50" shape="-1.75,114.00 -1.75,39.92 -1.12,32.75 0.76,25.72 3.84,19.12 8.01,13.16 13.16,8.01 19.12,3.84 25.72,0.76 32.75,-1.12 39.92,-1.75 144.00,-1.75"/>
    </edge>
    <edge id="rl0_rl1" from="rl0" to="rl1" priority="4">
        <lane id="rl0_rl1_0" index="0" disallow="pedestrian" speed="22.22" length="103.00" width="3.50" shape="5.25,136.00 5.25,239.00"/>
        <lane id="rl0_rl1_1" index="1" disallow="pedestrian" speed="22.22" length="103.00" width="3.50" shape="1.75,136.00 1.75,239.00"/>
    </edge>
    <edge id="rl1_g01" from="rl1" to="g01" priority="3">
        <lane id="rl1_g01_0" index="0" allow="pedestrian" speed="13.89" length="135.00" width="2.00" shape="9.00,242.00 144.00,242.00"/>
        <lane id="rl1_g01_1" index="1" disallow="pedestrian" speed="13.89" length="135.00" width="3.50" shape="9.00,244.75 144.00,244.75"/>
        <lane id="rl1_g01_2" index="2" disallow="pedestrian" speed="13.89" length="135.00" width="3.50" shape="9.00,248.25 144.00,248.25"/>
    </edge>
    <edge id="rl1_rl0" from="rl1" to="rl0" priority="4">
        <lane id="rl1_rl0_0" index="0" disallow="pedestrian" speed="22.22" length="103.00" width="3.50" shape="-5.25,239.00 -5.25,136.00"/>
        <lane id="rl1_rl0_1" index="1" disallow="pedestrian" speed="22.22" length="103.00" width="3.50" shape="-1.75,239.00 -1.75,136.00"/>
    </edge>
    <edge id="rl1_rl2" from="rl1" to="rl2" priority="4">
        <lane id="rl1_rl2_0" index="0" disallow="pedestrian" speed="22.22" length="103.00" width="3.50" shape="5.25,261.00 5.25,364.00"/>
        <lane id="rl1_rl2_1" index="1" disallow="pedestrian" speed="22.22" length="103.00" width="3.50" shape="1.75,261.00 1.75,364.00"/>
    </edge>
    <edge id="rl2_g02" from="rl2" to="g02" priority="3">
        <lane id="rl2_g02_0" index="0" allow="pedestrian" speed="13.89" length="135.00" width="2.00" shape="9.00,367.00 144.00,367.00"/>
        <lane id="rl2_g02_1" index="1" disallow="pedestrian" speed="13.89" length="135.00" width="3.50" shape="9.00,369.75 144.00,369.75"/>
        <lane id="rl2_g02_2" index="2" disallow="pedestrian" speed="13.89" length="135.00" width="3.50" shape="9.00,373.25 144.00,373.25"/>
    </edge>
    <edge id="rl2_rl1" from="rl2" to="rl1" priority="4">
        <lane id="rl2_rl1_0" index="0" disallow="pedestrian" speed="22.22" length="103.00" width="3.50" shape="-5.25,364.00 -5.25,261.00"/>
        <lane id="rl2_rl1_1" index="1" disallow="pedestrian" speed="22.22" length="103.00" width="3.50" shape="-1.75,364.00 -1.75,261.00"/>
    </edge>
    <edge id="rl2_rt0" from="rl2" to="rt0" priority="4" shape="0.00,375.00 0.00,460.00 0.49,466.26 1.96,472.36 4.36,478.16 7.64,483.51 11.72,488.28 16.49,492.36 21.84,495.64 27.64,498.04 33.74,499.51 40.00,500.00 155.00,500.00">
        <lane id="rl2_rt0_0" index="0" disallow="pedestrian" speed="22.22" length="235.26" width="3.50" shape="5.25,386.00 5.25,459.79 5.69,465.44 6.97,470.73 9.05,475.77 11.90,480.41 15.44,484.56 19.59,488.10 24.23,490.95 29.27,493.03 34.56,494.31 40.21,494.75 144.00,494.75"/>
        <lane id="rl2_rt0_1" index="1" disallow="pedestrian" speed="22.22" length="235.26" width="3.50" shape="1.75,386.00 1.75,459.93 2.22,465.99 3.63,471.82 5.92,477.36 9.06,482.48 12.96,487.04 17.52,490.94 22.64,494.08 28.18,496.37 34.01,497.78 40.07,498.25 144.00,498.25"/>
    </edge>
    <edge id="rr0_g20" from="rr0" to="g20" priority="3">
        <lane id="rr0_g20_0" index="0" allow="pedestrian" speed="13.89" length="135.00" width="2.00" shape="611.00,133.00 476.00,133.00"/>
        <lane id="rr0_g20_1" index="1" disallow="pedestrian" speed="13.89" length="135.00" width="3.50" shape="611.00,130.25 476.00,130.25"/>
        <lane id="rr0_g20_2" index="2" disallow="pedestrian" speed="13.89" length="135.00" width="3.50" shape="611.00,126.75 476.00,126.75"/>
    </edge>
    <edge id="rr0_rb2" from="rr0" to="rb2" priority="4" shape="620.00,125.00 620.00,40.00 619.39,33.05 617.59,26.32 614.64,20.00 610.64,14.29 605.71,9.36 600.00,5.36 593.68,2.41 586.95,0.61 580.00,0.00 465.00,0.00">
        <lane id="rr0_rb2_0" index="0" disallow="pedestrian" speed="22.22" length="235.24" width="3.50" shape="614.75,114.00 614.75,40.23 614.20,33.96 612.64,28.12 610.08,22.64 606.60,17.68 602.32,13.40 597.36,9.92 591.88,7.36 586.04,5.80 579.77,5.25 476.00,5.25"/>
        <lane id="rr0_rb2_1" index="1" disallow="pedestrian" speed="22.22" length="235.24" width="3.50" shape="618.25,114.00 618.25,40.08 617.66,33.35 615.94,26.92 613.12,20.88 609.29,15.42 604.58,10.71 599.12,6.88 593.08,4.06 586.65,2.34 579.92,1.75 476.00,1.75"/>
    </edge>
    <edge id="rr0_rr1" from="rr0" to="rr1" priority="4">
        <lane id="rr0_rr1_0" index="0" disallow="pedestrian" speed="22.22" length="103.00" width="3.50" shape="625.25,136.00 625.25,239.00"/>
        <lane id="rr0_rr1_1" index="1" disallow="pedestrian" speed="22.22" length="103.00" width="3.50" shape="621.75,136.00 621.75,239.00"/>
    </edge>
    <edge id="rr1_g21" from="rr1" to="g21" priority="3">
        <lane id="rr1_g21_0" index="0" allow="pedestrian" speed="13.89" length="135.00" width="2.00" shape="611.00,258.00 476.00,258.00"/>
        <lane id="rr1_g21_1" index="1" disallow="pedestrian" speed="13.89" length="135.00" width="3.50" shape="611.00,255.25 476.00,255.25"/>
        <lane id="rr1_g21_2" index="2" disallow="pedestrian" speed="13.89" length="135.00" width="3.50" shape="611.00,251.75 476.00,251.75"/>
    </edge>
    <edge id="rr1_rr0" from="rr1" to="rr0" priority="4">
        <lane id="rr1_rr0_0" index="0" disallow="pedestrian" speed="22.22" length="103.00" width="3.50" shape="614.75,239.00 614.75,136.00"/>
        <lane id="rr1_rr0_1" index="1" disallow="pedestrian" speed="22.22" length="103.00" width="3.50" shape="618.25,239.00 618.25,136.00"/>
    </edge>
    <edge id="rr1_rr2" from="rr1" to="rr2" priority="4">
        <lane id="rr1_rr2_0" index="0" disallow="pedestrian" speed="22.22" length="103.00" width="3.50" shape="625.25,261.00 625.25,364.00"/>
        <lane id="rr1_rr2_1" index="1" disallow="pedestrian" speed="22.22" length="103.00" width="3.50" shape="621.75,261.00 621.75,364.00"/>
    </edge>
    <edge id="rr2_g22" from="rr2" to="g22" priority="3">
        <lane id="rr2_g22_0" index="0" allow="pedestrian" speed="13.89" length="135.00" width="2.00" shape="611.00,383.00 476.00,383.00"/>
        <lane id="rr2_g22_1" index="1" disallow="pedestrian" speed="13.89" length="135.00" width="3.50" shape="611.00,380.25 476.00,380.25"/>
        <lane id="rr2_g22_2" index="2" disallow="pedestrian" speed="13.89" length="135.00" width="3.50" shape="611.00,376.75 476.00,376.75"/>
    </edge>
    <edge id="rr2_rr1" from="rr2" to="rr1" priority="4">
        <lane id="rr2_rr1_0" index="0" disallow="pedestrian" speed="22.22" length="103.00" width="3.50" shape="614.75,364.00 614.75,261.00"/>
        <lane id="rr2_rr1_1" index="1" disallow="pedestrian" speed="22.22" length="103.00" width="3.50" shape="618.25,364.00 618.25,261.00"/>
    </edge>
    <edge id="rr2_rt2" from="rr2" to="rt2" priority="4" shape="620.00,375.00 620.00,460.00 619.39,466.95 617.59,473.68 614.64,480.00 610.64,485.71 605.71,490.64 600.00,494.64 593.68,497.59 586.95,499.39 580.00,500.00 465.00,500.00">
        <lane id="rr2_rt2_0" index="0" disallow="pedestrian" speed="22.22" length="246.26" width="3.50" shape="625.25,386.00 625.25,460.23 624.58,467.86 622.54,475.48 619.20,482.64 614.68,489.10 609.10,494.68 602.64,499.20 595.48,502.54 587.86,504.58 580.23,505.25 476.00,505.25"/>
        <lane id="rr2_rt2_1" index="1" disallow="pedestrian" speed="22.22" length="246.26" width="3.50" shape="621.75,386.00 621.75,460.08 621.12,467.25 619.24,474.28 616.16,480.88 611.99,486.84 606.84,491.99 600.88,496.16 594.28,499.24 587.25,501.12 580.08,501.75 476.00,501.75"/>
    </edge>
    <edge id="rt0_g02" from="rt0" to="g02" priority="3">
        <lane id="rt0_g02_0" index="0" allow="pedestrian" speed="13.89" length="105.00" width="2.00" shape="147.00,491.00 147.00,386.00"/>
        <lane id="rt0_g02_1" index="1" disallow="pedestrian" speed="13.89" length="105.00" width="3.50" shape="149.75,491.00 149.75,386.00"/>
        <lane id="rt0_g02_2" index="2" disallow="pedestrian" speed="13.89" length="105.00" width="3.50" shape="153.25,491.00 153.25,386.00"/>
    </edge>
    <edge id="rt0_rl2" from="rt0" to="rl2" priority="4" shape="155.00,500.00 40.00,500.00 33.74,499.51 27.64,498.04 21.84,495.64 16.49,492.36 11.72,488.28 7.64,483.51 4.36,478.16 1.96,472.36 0.49,466.26 0.00,460.00 0.00,375.00">
        <lane id="rt0_rl2_0" index="0" disallow="pedestrian" speed="22.22" length="246.27" width="3.50" shape="144.00,505.25 39.79,505.25 32.92,504.71 26.01,503.05 19.45,500.33 13.39,496.62 8.00,492.00 3.38,486.61 -0.33,480.55 -3.05,473.99 -4.71,467.08 -5.25,460.21 -5.25,386.00"/>
        <lane id="rt0_rl2_1" index="1" disallow="pedestrian" speed="22.22" length="246.27" width="3.50" shape="144.00,501.75 39.93,501.75 33.47,501.24 27.10,499.71 21.04,497.20 15.46,493.78 10.48,489.52 6.22,484.54 2.80,478.96 0.29,472.90 -1.24,466.53 -1.75,460.07 -1.75,386.00"/>
    </edge>
    <edge id="rt0_rt1" from="rt0" to="rt1" priority="4">
        <lane id="rt0_rt1_0" index="0" disallow="pedestrian" speed="22.22" length="133.00" width="3.50" shape="166.00,494.75 299.00,494.75"/>
        <lane id="rt0_rt1_1" index="1" disallow="pedestrian" speed="22.22" length="133.00" width="3.50" shape="166.00,498.25 299.00,498.25"/>
    </edge>
    <edge id="rt1_g12" from="rt1" to="g12" priority="3">
        <lane id="rt1_g12_0" index="0" allow="pedestrian" speed="13.89" length="105.00" width="2.00" shape="302.00,491.00 302.00,386.00"/>
        <lane id="rt1_g12_1" index="1" disallow="pedestrian" speed="13.89" length="105.00" width="3.50" shape="304.75,491.00 304.75,386.00"/>
        <lane id="rt1_g12_2" index="2" disallow="pedestrian" speed="13.89" length="105.00" width="3.50" shape="308.25,491.00 308.25,386.00"/>
    </edge>
    <edge id="rt1_rt0" from="rt1" to="rt0" priority="4">
        <lane id="rt1_rt0_0" index="0" disallow="pedestrian" speed="22.22" length="133.00" width="3.50" shape="299.00,505.25 166.00,505.25"/>
        <lane id="rt1_rt0_1" index="1" disallow="pedestrian" speed="22.22" length="133.00" width="3.50" shape="299.00,501.75 166.00,501.75"/>
    </edge>
    <edge id="rt1_rt2" from="rt1" to="rt2" priority="4">
        <lane id="rt1_rt2_0" index="0" disallow="pedestrian" speed="22.22" length="133.00" width="3.50" shape="321.00,494.75 454.00,494.75"/>
        <lane id="rt1_rt2_1" index="1" disallow="pedestrian" speed="22.22" length="133.00" width="3.50" shape="321.00,498.25 454.00,498.25"/>
    </edge>
    <edge id="rt2_g22" from="rt2" to="g22" priority="3">
        <lane id="rt2_g22_0" index="0" allow="pedestrian" speed="13.89" length="105.00" width="2.00" shape="457.00,491.00 457.00,386.00"/>
        <lane id="rt2_g22_1" index="1" disallow="pedestrian" speed="13.89" length="105.00" width="3.50" shape="459.75,491.00 459.75,386.00"/>
        <lane id="rt2_g22_2" index="2" disallow="pedestrian" speed="13.89" length="105.00" width="3.50" shape="463.25,491.00 463.25,386.00"/>
    </edge>
    <edge id="rt2_rr2" from="rt2" to="rr2" priority="4" shape="465.00,500.00 580.00,500.00 586.95,499.39 593.68,497.59 600.00,494.64 605.71,490.64 610.64,485.71 614.64,480.00 617.59,473.68 619.39,466.95 620.00,460.00 620.00,375.00">
        <lane id="rt2_rr2_0" index="0" disallow="pedestrian" speed="22.22" length="235.24" width="3.50" shape="476.00,494.75 579.77,494.75 586.04,494.20 591.88,492.64 597.36,490.08 602.32,486.60 606.60,482.32 610.08,477.36 612.64,471.88 614.20,466.04 614.75,459.77 614.75,386.00"/>
        <lane id="rt2_rr2_1" index="1" disallow="pedestrian" speed="22.22" length="235.24" width="3.50" shape="476.00,498.25 579.92,498.25 586.65,497.66 593.08,495.94 599.12,493.12 604.58,489.29 609.29,484.58 613.12,479.12 615.94,473.08 617.66,466.65 618.25,459.92 618.25,386.00"/>
    </edge>
    <edge id="rt2_rt1" from="rt2" to="rt1" priority="4">
        <lane id="rt2_rt1_0" index="0" disallow="pedestrian" speed="22.22" length="133.00" width="3.50" shape="454.00,505.25 321.00,505.25"/>
        <lane id="rt2_rt1_1" index="1" disallow="pedestrian" speed="22.22" length="133.00" width="3.50" shape="454.00,501.75 321.00,501.75"/>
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

    <junction id="g00" type="traffic_light" x="155.00" y="125.00" incLanes="g01_g00_0 g01_g00_1 g01_g00_2 g10_g00_0 g10_g00_1 g10_g00_2 rb0_g00_0 rb0_g00_1 rb0_g00_2 rl0_g00_0 rl0_g00_1 rl0_g00_2 :g00_w1_0 :g00_w2_0 :g00_w3_0 :g00_w0_0" intLanes=":g00_16_0 :g00_1_0 :g00_1_1 :g00_17_0 :g00_18_0 :g00_5_0 :g00_5_1 :g00_19_0 :g00_20_0 :g00_9_0 :g00_9_1 :g00_21_0 :g00_22_0 :g00_13_0 :g00_13_1 :g00_23_0 :g00_c0_0 :g00_c1_0 :g00_c2_0 :g00_c3_0" shape="146.00,136.00 164.00,136.00 164.22,134.89 164.50,134.50 164.89,134.22 165.39,134.06 166.00,134.00 166.00,116.00 164.89,115.78 164.50,115.50 164.22,115.11 164.06,114.61 164.00,114.00 146.00,114.00 145.78,115.11 145.50,115.50 145.11,115.78 144.61,115.94 144.00,116.00 144.00,134.00 145.11,134.22 145.50,134.50 145.78,134.89 145.94,135.39">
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
    <junction id="g01" type="traffic_light" x="155.00" y="250.00" incLanes="g02_g01_0 g02_g01_1 g02_g01_2 m1a_g01_0 m1a_g01_1 m1a_g01_2 g00_g01_0 g00_g01_1 g00_g01_2 rl1_g01_0 rl1_g01_1 rl1_g01_2 :g01_w1_0 :g01_w2_0 :g01_w3_0 :g01_w0_0" intLanes=":g01_16_0 :g01_1_0 :g01_1_1 :g01_17_0 :g01_18_0 :g01_5_0 :g01_5_1 :g01_19_0 :g01_20_0 :g01_9_0 :g01_9_1 :g01_21_0 :g01_22_0 :g01_13_0 :g01_13_1 :g01_23_0 :g01_c0_0 :g01_c1_0 :g01_c2_0 :g01_c3_0" shape="146.00,261.00 164.00,261.00 164.22,259.89 164.50,259.50 164.89,259.22 165.39,259.06 166.00,259.00 166.00,241.00 164.89,240.78 164.50,240.50 164.22,240.11 164.06,239.61 164.00,239.00 146.00,239.00 145.78,240.11 145.50,240.50 145.11,240.78 144.61,240.94 144.00,241.00 144.00,259.00 145.11,259.22 145.50,259.50 145.78,259.89 145.94,260.39">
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
    <junction id="g02" type="traffic_light" x="155.00" y="375.00" incLanes="rt0_g02_0 rt0_g02_1 rt0_g02_2 m1b_g02_0 m1b_g02_1 m1b_g02_2 g01_g02_0 g01_g02_1 g01_g02_2 rl2_g02_0 rl2_g02_1 rl2_g02_2 :g02_w1_0 :g02_w2_0 :g02_w3_0 :g02_w0_0" intLanes=":g02_16_0 :g02_1_0 :g02_1_1 :g02_17_0 :g02_18_0 :g02_5_0 :g02_5_1 :g02_19_0 :g02_20_0 :g02_9_0 :g02_9_1 :g02_21_0 :g02_22_0 :g02_13_0 :g02_13_1 :g02_23_0 :g02_c0_0 :g02_c1_0 :g02_c2_0 :g02_c3_0" shape="146.00,386.00 164.00,386.00 164.22,384.89 164.50,384.50 164.89,384.22 165.39,384.06 166.00,384.00 166.00,366.00 164.89,365.78 164.50,365.50 164.22,365.11 164.06,364.61 164.00,364.00 146.00,364.00 145.78,365.11 145.50,365.50 145.11,365.78 144.61,365.94 144.00,366.00 144.00,384.00 145.11,384.22 145.50,384.50 145.78,384.89 145.94,385.39">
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
    <junction id="g10" type="traffic_light" x="310.00" y="125.00" incLanes="m2a_g10_0 m2a_g10_1 m2a_g10_2 m3b_g10_0 m3b_g10_1 m3b_g10_2 rb1_g10_0 rb1_g10_1 rb1_g10_2 g00_g10_0 g00_g10_1 g00_g10_2 :g10_w1_0 :g10_w2_0 :g10_w3_0 :g10_w0_0" intLanes=":g10_16_0 :g10_1_0 :g10_1_1 :g10_17_0 :g10_18_0 :g10_5_0 :g10_5_1 :g10_19_0 :g10_20_0 :g10_9_0 :g10_9_1 :g10_21_0 :g10_22_0 :g10_13_0 :g10_13_1 :g10_23_0 :g10_c0_0 :g10_c1_0 :g10_c2_0 :g10_c3_0" shape="301.00,136.00 319.00,136.00 319.22,134.89 319.50,134.50 319.89,134.22 320.39,134.06 321.00,134.00 321.00,116.00 319.89,115.78 319.50,115.50 319.22,115.11 319.06,114.61 319.00,114.00 301.00,114.00 300.78,115.11 300.50,115.50 300.11,115.78 299.61,115.94 299.00,116.00 299.00,134.00 300.11,134.22 300.50,134.50 300.78,134.89 300.94,135.39">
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
    <junction id="g11" type="traffic_light" x="310.00" y="250.00" incLanes="g12_g11_0 g12_g11_1 g12_g11_2 g21_g11_0 g21_g11_1 g21_g11_2 m2a_g11_0 m2a_g11_1 m2a_g11_2 m1a_g11_0 m1a_g11_1 m1a_g11_2 :g11_w1_0 :g11_w2_0 :g11_w3_0 :g11_w0_0" intLanes=":g11_16_0 :g11_1_0 :g11_1_1 :g11_17_0 :g11_18_0 :g11_5_0 :g11_5_1 :g11_19_0 :g11_20_0 :g11_9_0 :g11_9_1 :g11_21_0 :g11_22_0 :g11_13_0 :g11_13_1 :g11_23_0 :g11_c0_0 :g11_c1_0 :g11_c2_0 :g11_c3_0" shape="301.00,261.00 319.00,261.00 319.22,259.89 319.50,259.50 319.89,259.22 320.39,259.06 321.00,259.00 321.00,241.00 319.89,240.78 319.50,240.50 319.22,240.11 319.06,239.61 319.00,239.00 301.00,239.00 300.78,240.11 300.50,240.50 300.11,240.78 299.61,240.94 299.00,241.00 299.00,259.00 300.11,259.22 300.50,259.50 300.78,259.89 300.94,260.39">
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
    <junction id="g12" type="traffic_light" x="310.00" y="375.00" incLanes="rt1_g12_0 rt1_g12_1 rt1_g12_2 g22_g12_0 g22_g12_1 g22_g12_2 g11_g12_0 g11_g12_1 g11_g12_2 m1b_g12_0 m1b_g12_1 m1b_g12_2 :g12_w1_0 :g12_w2_0 :g12_w3_0 :g12_w0_0" intLanes=":g12_16_0 :g12_1_0 :g12_1_1 :g12_17_0 :g12_18_0 :g12_5_0 :g12_5_1 :g12_19_0 :g12_20_0 :g12_9_0 :g12_9_1 :g12_21_0 :g12_22_0 :g12_13_0 :g12_13_1 :g12_23_0 :g12_c0_0 :g12_c1_0 :g12_c2_0 :g12_c3_0" shape="301.00,386.00 319.00,386.00 319.22,384.89 319.50,384.50 319.89,384.22 320.39,384.06 321.00,384.00 321.00,366.00 319.89,365.78 319.50,365.50 319.22,365.11 319.06,364.61 319.00,364.00 301.00,364.00 300.78,365.11 300.50,365.50 300.11,365.78 299.61,365.94 299.00,366.00 299.00,384.00 300.11,384.22 300.50,384.50 300.78,384.89 300.94,385.39">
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
    <junction id="g20" type="traffic_light" x="465.00" y="125.00" incLanes="m2b_g20_0 m2b_g20_1 m2b_g20_2 rr0_g20_0 rr0_g20_1 rr0_g20_2 rb2_g20_0 rb2_g20_1 rb2_g20_2 m3b_g20_0 m3b_g20_1 m3b_g20_2 :g20_w1_0 :g20_w2_0 :g20_w3_0 :g20_w0_0" intLanes=":g20_16_0 :g20_1_0 :g20_1_1 :g20_17_0 :g20_18_0 :g20_5_0 :g20_5_1 :g20_19_0 :g20_20_0 :g20_9_0 :g20_9_1 :g20_21_0 :g20_22_0 :g20_13_0 :g20_13_1 :g20_23_0 :g20_c0_0 :g20_c1_0 :g20_c2_0 :g20_c3_0" shape="456.00,136.00 474.00,136.00 474.22,134.89 474.50,134.50 474.89,134.22 475.39,134.06 476.00,134.00 476.00,116.00 474.89,115.78 474.50,115.50 474.22,115.11 474.06,114.61 474.00,114.00 456.00,114.00 455.78,115.11 455.50,115.50 455.11,115.78 454.61,115.94 454.00,116.00 454.00,134.00 455.11,134.22 455.50,134.50 455.78,134.89 455.94,135.39">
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
    <junction id="g21" type="traffic_light" x="465.00" y="250.00" incLanes="g22_g21_0 g22_g21_1 g22_g21_2 rr1_g21_0 rr1_g21_1 rr1_g21_2 m2b_g21_0 m2b_g21_1 m2b_g21_2 g11_g21_0 g11_g21_1 g11_g21_2 :g21_w1_0 :g21_w2_0 :g21_w3_0 :g21_w0_0" intLanes=":g21_16_0 :g21_1_0 :g21_1_1 :g21_17_0 :g21_18_0 :g21_5_0 :g21_5_1 :g21_19_0 :g21_20_0 :g21_9_0 :g21_9_1 :g21_21_0 :g21_22_0 :g21_13_0 :g21_13_1 :g21_23_0 :g21_c0_0 :g21_c1_0 :g21_c2_0 :g21_c3_0" shape="456.00,261.00 474.00,261.00 474.22,259.89 474.50,259.50 474.89,259.22 475.39,259.06 476.00,259.00 476.00,241.00 474.89,240.78 474.50,240.50 474.22,240.11 474.06,239.61 474.00,239.00 456.00,239.00 455.78,240.11 455.50,240.50 455.11,240.78 454.61,240.94 454.00,241.00 454.00,259.00 455.11,259.22 455.50,259.50 455.78,259.89 455.94,260.39">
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
    <junction id="g22" type="traffic_light" x="465.00" y="375.00" incLanes="rt2_g22_0 rt2_g22_1 rt2_g22_2 rr2_g22_0 rr2_g22_1 rr2_g22_2 g21_g22_0 g21_g22_1 g21_g22_2 g12_g22_0 g12_g22_1 g12_g22_2 :g22_w1_0 :g22_w2_0 :g22_w3_0 :g22_w0_0" intLanes=":g22_16_0 :g22_1_0 :g22_1_1 :g22_17_0 :g22_18_0 :g22_5_0 :g22_5_1 :g22_19_0 :g22_20_0 :g22_9_0 :g22_9_1 :g22_21_0 :g22_22_0 :g22_13_0 :g22_13_1 :g22_23_0 :g22_c0_0 :g22_c1_0 :g22_c2_0 :g22_c3_0" shape="456.00,386.00 474.00,386.00 474.22,384.89 474.50,384.50 474.89,384.22 475.39,384.06 476.00,384.00 476.00,366.00 474.89,365.78 474.50,365.50 474.22,365.11 474.06,364.61 474.00,364.00 456.00,364.00 455.78,365.11 455.50,365.50 455.11,365.78 454.61,365.94 454.00,366.00 454.00,384.00 455.11,384.22 455.50,384.50 455.78,384.89 455.94,385.39">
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
    <junction id="m1a" type="priority_stop" x="232.50" y="250.00" incLanes="m1b_m1a_0 m1b_m1a_1 g11_m1a_0 g11_m1a_1 g11_m1a_2 g01_m1a_0 g01_m1a_1 g01_m1a_2 :m1a_w1_0 :m1a_w2_0 :m1a_w0_0" intLanes=":m1a_0_0 :m1a_1_0 :m1a_8_0 :m1a_3_0 :m1a_3_1 :m1a_5_0 :m1a_5_1 :m1a_9_0 :m1a_c0_0 :m1a_c1_0 :m1a_c2_0" shape="227.00,261.00 238.00,261.00 238.22,259.89 238.50,259.50 238.89,259.22 239.39,259.06 240.00,259.00 240.00,241.00 225.00,241.00 225.00,259.00 226.11,259.22 226.50,259.50 226.78,259.89 226.94,260.39">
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
    <junction id="m1b" type="priority_stop" x="232.50" y="375.00" incLanes="g12_m1b_0 g12_m1b_1 g12_m1b_2 m1a_m1b_0 m1a_m1b_1 g02_m1b_0 g02_m1b_1 g02_m1b_2 :m1b_w1_0 :m1b_w2_0 :m1b_w0_0" intLanes=":m1b_0_0 :m1b_0_1 :m1b_8_0 :m1b_3_0 :m1b_4_0 :m1b_9_0 :m1b_6_0 :m1b_6_1 :m1b_c0_0 :m1b_c1_0 :m1b_c2_0" shape="240.00,384.00 240.00,366.00 238.89,365.78 238.50,365.50 238.22,365.11 238.06,364.61 238.00,364.00 227.00,364.00 226.78,365.11 226.50,365.50 226.11,365.78 225.61,365.94 225.00,366.00 225.00,384.00">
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
    <junction id="m2a" type="priority_stop" x="310.00" y="187.50" incLanes="g11_m2a_0 g11_m2a_1 g11_m2a_2 m2b_m2a_0 m2b_m2a_1 g10_m2a_0 g10_m2a_1 g10_m2a_2 :m2a_w1_0 :m2a_w2_0 :m2a_w0_0" intLanes=":m2a_0_0 :m2a_0_1 :m2a_8_0 :m2a_3_0 :m2a_4_0 :m2a_9_0 :m2a_6_0 :m2a_6_1 :m2a_c0_0 :m2a_c1_0 :m2a_c2_0" shape="301.00,195.00 319.00,195.00 319.22,193.89 319.50,193.50 319.89,193.22 320.39,193.06 321.00,193.00 321.00,182.00 319.89,181.78 319.50,181.50 319.22,181.11 319.06,180.61 319.00,180.00 301.00,180.00">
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
    <junction id="m2b" type="priority_stop" x="465.00" y="187.50" incLanes="g21_m2b_0 g21_m2b_1 g21_m2b_2 g20_m2b_0 g20_m2b_1 g20_m2b_2 m2a_m2b_0 m2a_m2b_1 :m2b_w1_0 :m2b_w2_0 :m2b_w0_0" intLanes=":m2b_8_0 :m2b_1_0 :m2b_1_1 :m2b_3_0 :m2b_3_1 :m2b_9_0 :m2b_6_0 :m2b_7_0 :m2b_c0_0 :m2b_c1_0 :m2b_c2_0" shape="456.00,195.00 474.00,195.00 474.00,180.00 456.00,180.00 455.78,181.11 455.50,181.50 455.11,181.78 454.61,181.94 454.00,182.00 454.00,193.00 455.11,193.22 455.50,193.50 455.78,193.89 455.94,194.39">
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
    <junction id="m3a" type="priority_stop" x="387.50" y="0.00" incLanes="m3b_m3a_0 m3b_m3a_1 rb2_m3a_0 rb2_m3a_1 rb1_m3a_0 rb1_m3a_1 :m3a_w1_0" intLanes=":m3a_0_0 :m3a_1_0 :m3a_2_0 :m3a_3_0 :m3a_3_1 :m3a_5_0 :m3a_5_1 :m3a_8_0 :m3a_c0_0" shape="382.00,9.00 393.00,9.00 393.22,7.89 393.50,7.50 393.89,7.22 394.39,7.06 395.00,7.00 395.00,-7.00 380.00,-7.00 380.00,7.00 381.11,7.22 381.50,7.50 381.78,7.89 381.94,8.39">
        <request index="0" response="000011000" foes="100011000" cont="0"/>
        <request index="1" response="011111000" foes="111111000" cont="0"/>
        <request index="2" response="100000000" foes="110000000" cont="0"/>
        <request index="3" response="000000000" foes="010000011" cont="0"/>
        <request index="4" response="000000000" foes="010000011" cont="0"/>
        <request index="5" response="000000000" foes="000000010" cont="0"/>
        <request index="6" response="000000000" foes="000000010" cont="0"/>
        <request index="7" response="100011100" foes="100011110" cont="1"/>
        <request index="8" response="000000011" foes="010000111" cont="0"/>
    </junction>
    <junction id="m3b" type="priority_stop" x="387.50" y="125.00" incLanes="g20_m3b_0 g20_m3b_1 g20_m3b_2 m3a_m3b_0 m3a_m3b_1 g10_m3b_0 g10_m3b_1 g10_m3b_2 :m3b_w1_0 :m3b_w2_0 :m3b_w0_0" intLanes=":m3b_0_0 :m3b_0_1 :m3b_8_0 :m3b_3_0 :m3b_4_0 :m3b_9_0 :m3b_6_0 :m3b_6_1 :m3b_c0_0 :m3b_c1_0 :m3b_c2_0" shape="395.00,134.00 395.00,116.00 393.89,115.78 393.50,115.50 393.22,115.11 393.06,114.61 393.00,114.00 382.00,114.00 381.78,115.11 381.50,115.50 381.11,115.78 380.61,115.94 380.00,116.00 380.00,134.00">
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
    <junction id="rb0" type="priority" x="155.00" y="0.00" incLanes="g00_rb0_0 g00_rb0_1 g00_rb0_2 rb1_rb0_0 rb1_rb0_1 rl0_rb0_0 rl0_rb0_1 :rb0_w1_0" intLanes=":rb0_0_0 :rb0_1_0 :rb0_2_0 :rb0_3_0 :rb0_3_1 :rb0_5_0 :rb0_5_1 :rb0_8_0 :rb0_c0_0" shape="146.00,9.00 164.00,9.00 164.22,7.89 164.50,7.50 164.89,7.22 165.39,7.06 166.00,7.00 166.00,-7.00 144.00,-7.00 144.00,7.00 145.11,7.22 145.50,7.50 145.78,7.89 145.94,8.39">
        <request index="0" response="000011000" foes="100011000" cont="0"/>
        <request index="1" response="011111000" foes="111111000" cont="0"/>
        <request index="2" response="100000000" foes="100000000" cont="0"/>
        <request index="3" response="000000000" foes="010000011" cont="0"/>
        <request index="4" response="000000000" foes="010000011" cont="0"/>
        <request index="5" response="000000000" foes="000000010" cont="0"/>
        <request index="6" response="000000000" foes="000000010" cont="0"/>
        <request index="7" response="100011000" foes="100011010" cont="1"/>
        <request index="8" response="000000011" foes="010000111" cont="0"/>
    </junction>
    <junction id="rb1" type="traffic_light" x="310.00" y="0.00" incLanes="g10_rb1_0 g10_rb1_1 g10_rb1_2 m3a_rb1_0 m3a_rb1_1 rb0_rb1_0 rb0_rb1_1 :rb1_w1_0" intLanes=":rb1_0_0 :rb1_0_1 :rb1_2_0 :rb1_3_0 :rb1_4_0 :rb1_4_1 :rb1_6_0 :rb1_6_1 :rb1_9_0 :rb1_c0_0" shape="301.00,9.00 319.00,9.00 319.22,7.89 319.50,7.50 319.89,7.22 320.39,7.06 321.00,7.00 321.00,-7.00 299.00,-7.00 299.00,7.00 300.11,7.22 300.50,7.50 300.78,7.89 300.94,8.39">
        <request index="0" response="1000110000" foes="1000110000" cont="0"/>
        <request index="1" response="1000110000" foes="1000110000" cont="0"/>
        <request index="2" response="1111110000" foes="1111110000" cont="0"/>
        <request index="3" response="1000000000" foes="1000000000" cont="0"/>
        <request index="4" response="0000000000" foes="0100000111" cont="0"/>
        <request index="5" response="0000000000" foes="0100000111" cont="0"/>
        <request index="6" response="0000000000" foes="0000000100" cont="0"/>
        <request index="7" response="0000000000" foes="0000000100" cont="0"/>
        <request index="8" response="1000110000" foes="1000110100" cont="1"/>
        <request index="9" response="0000000000" foes="0100001111" cont="0"/>
    </junction>
    <junction id="rb2" type="priority" x="465.00" y="0.00" incLanes="g20_rb2_0 g20_rb2_1 g20_rb2_2 rr0_rb2_0 rr0_rb2_1 m3a_rb2_0 m3a_rb2_1 :rb2_w1_0" intLanes=":rb2_0_0 :rb2_1_0 :rb2_2_0 :rb2_3_0 :rb2_3_1 :rb2_5_0 :rb2_5_1 :rb2_8_0 :rb2_c0_0" shape="456.00,9.00 474.00,9.00 474.22,7.89 474.50,7.50 474.89,7.22 475.39,7.06 476.00,7.00 476.00,-7.00 454.00,-7.00 454.00,7.00 455.11,7.22 455.50,7.50 455.78,7.89 455.94,8.39">
        <request index="0" response="000011000" foes="100011000" cont="0"/>
        <request index="1" response="011111000" foes="111111000" cont="0"/>
        <request index="2" response="100000000" foes="100000000" cont="0"/>
        <request index="3" response="000000000" foes="010000011" cont="0"/>
        <request index="4" response="000000000" foes="010000011" cont="0"/>
        <request index="5" response="000000000" foes="000000010" cont="0"/>
        <request index="6" response="000000000" foes="000000010" cont="0"/>
        <request index="7" response="100011000" foes="100011010" cont="1"/>
        <request index="8" response="000000011" foes="010000111" cont="0"/>
    </junction>
    <junction id="rl0" type="priority" x="0.00" y="125.00" incLanes="rl1_rl0_0 rl1_rl0_1 g00_rl0_0 g00_rl0_1 g00_rl0_2 rb0_rl0_0 rb0_rl0_1 :rl0_w1_0" intLanes=":rl0_0_0 :rl0_0_1 :rl0_8_0 :rl0_3_0 :rl0_4_0 :rl0_5_0 :rl0_6_0 :rl0_6_1 :rl0_c0_0" shape="-7.00,136.00 7.00,136.00 7.22,134.89 7.50,134.50 7.89,134.22 8.39,134.06 9.00,134.00 9.00,116.00 7.89,115.78 7.50,115.50 7.22,115.11 7.06,114.61 7.00,114.00 -7.00,114.00">
        <request index="0" response="000000000" foes="000010000" cont="0"/>
        <request index="1" response="000000000" foes="000010000" cont="0"/>
        <request index="2" response="111000000" foes="111010000" cont="1"/>
        <request index="3" response="011000000" foes="111000000" cont="0"/>
        <request index="4" response="011000111" foes="111000111" cont="0"/>
        <request index="5" response="100000000" foes="100000000" cont="0"/>
        <request index="6" response="000000000" foes="000011100" cont="0"/>
        <request index="7" response="000000000" foes="000011100" cont="0"/>
        <request index="8" response="000011000" foes="000111100" cont="0"/>
    </junction>
    <junction id="rl1" type="traffic_light" x="0.00" y="250.00" incLanes="rl2_rl1_0 rl2_rl1_1 g01_rl1_0 g01_rl1_1 g01_rl1_2 rl0_rl1_0 rl0_rl1_1 :rl1_w1_0" intLanes=":rl1_0_0 :rl1_0_1 :rl1_9_0 :rl1_3_0 :rl1_3_1 :rl1_5_0 :rl1_6_0 :rl1_7_0 :rl1_7_1 :rl1_c0_0" shape="-7.00,261.00 7.00,261.00 7.22,259.89 7.50,259.50 7.89,259.22 8.39,259.06 9.00,259.00 9.00,241.00 7.89,240.78 7.50,240.50 7.22,240.11 7.06,239.61 7.00,239.00 -7.00,239.00">
        <request index="0" response="0000000000" foes="0000100000" cont="0"/>
        <request index="1" response="0000000000" foes="0000100000" cont="0"/>
        <request index="2" response="1110000000" foes="1110100000" cont="1"/>
        <request index="3" response="1110000000" foes="1110000000" cont="0"/>
        <request index="4" response="1110000000" foes="1110000000" cont="0"/>
        <request index="5" response="1110000111" foes="1110000111" cont="0"/>
        <request index="6" response="1000000000" foes="1000000000" cont="0"/>
        <request index="7" response="0000000000" foes="0000111100" cont="0"/>
        <request index="8" response="0000000000" foes="0000111100" cont="0"/>
        <request index="9" response="0000000000" foes="0001111100" cont="0"/>
    </junction>
    <junction id="rl2" type="priority" x="0.00" y="375.00" incLanes="rt0_rl2_0 rt0_rl2_1 g02_rl2_0 g02_rl2_1 g02_rl2_2 rl1_rl2_0 rl1_rl2_1 :rl2_w1_0" intLanes=":rl2_0_0 :rl2_0_1 :rl2_8_0 :rl2_3_0 :rl2_4_0 :rl2_5_0 :rl2_6_0 :rl2_6_1 :rl2_c0_0" shape="-7.00,386.00 7.00,386.00 7.22,384.89 7.50,384.50 7.89,384.22 8.39,384.06 9.00,384.00 9.00,366.00 7.89,365.78 7.50,365.50 7.22,365.11 7.06,364.61 7.00,364.00 -7.00,364.00">
        <request index="0" response="000000000" foes="000010000" cont="0"/>
        <request index="1" response="000000000" foes="000010000" cont="0"/>
        <request index="2" response="111000000" foes="111010000" cont="1"/>
        <request index="3" response="011000000" foes="111000000" cont="0"/>
        <request index="4" response="011000111" foes="111000111" cont="0"/>
        <request index="5" response="100000000" foes="100000000" cont="0"/>
        <request index="6" response="000000000" foes="000011100" cont="0"/>
        <request index="7" response="000000000" foes="000011100" cont="0"/>
        <request index="8" response="000011000" foes="000111100" cont="0"/>
    </junction>
    <junction id="rr0" type="priority" x="620.00" y="125.00" incLanes="rr1_rr0_0 rr1_rr0_1 rb2_rr0_0 rb2_rr0_1 g20_rr0_0 g20_rr0_1 g20_rr0_2 :rr0_w1_0" intLanes=":rr0_0_0 :rr0_1_0 :rr0_1_1 :rr0_3_0 :rr0_3_1 :rr0_8_0 :rr0_6_0 :rr0_7_0 :rr0_c0_0" shape="613.00,136.00 627.00,136.00 627.00,114.00 613.00,114.00 612.78,115.11 612.50,115.50 612.11,115.78 611.61,115.94 611.00,116.00 611.00,134.00 612.11,134.22 612.50,134.50 612.78,134.89 612.94,135.39">
        <request index="0" response="100000000" foes="100000000" cont="0"/>
        <request index="1" response="000000000" foes="011100000" cont="0"/>
        <request index="2" response="000000000" foes="011100000" cont="0"/>
        <request index="3" response="000000000" foes="010000000" cont="0"/>
        <request index="4" response="000000000" foes="010000000" cont="0"/>
        <request index="5" response="100000110" foes="110000110" cont="1"/>
        <request index="6" response="000000110" foes="100000110" cont="0"/>
        <request index="7" response="000111110" foes="100111110" cont="0"/>
        <request index="8" response="011000000" foes="011100001" cont="0"/>
    </junction>
    <junction id="rr1" type="traffic_light" x="620.00" y="250.00" incLanes="rr2_rr1_0 rr2_rr1_1 rr0_rr1_0 rr0_rr1_1 g21_rr1_0 g21_rr1_1 g21_rr1_2 :rr1_w1_0" intLanes=":rr1_0_0 :rr1_1_0 :rr1_1_1 :rr1_3_0 :rr1_3_1 :rr1_9_0 :rr1_6_0 :rr1_6_1 :rr1_8_0 :rr1_c0_0" shape="613.00,261.00 627.00,261.00 627.00,239.00 613.00,239.00 612.78,240.11 612.50,240.50 612.11,240.78 611.61,240.94 611.00,241.00 611.00,259.00 612.11,259.22 612.50,259.50 612.78,259.89 612.94,260.39">
        <request index="0" response="1000000000" foes="1000000000" cont="0"/>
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
    <junction id="rr2" type="priority" x="620.00" y="375.00" incLanes="rt2_rr2_0 rt2_rr2_1 rr1_rr2_0 rr1_rr2_1 g22_rr2_0 g22_rr2_1 g22_rr2_2 :rr2_w1_0" intLanes=":rr2_0_0 :rr2_1_0 :rr2_1_1 :rr2_3_0 :rr2_3_1 :rr2_8_0 :rr2_6_0 :rr2_7_0 :rr2_c0_0" shape="613.00,386.00 627.00,386.00 627.00,364.00 613.00,364.00 612.78,365.11 612.50,365.50 612.11,365.78 611.61,365.94 611.00,366.00 611.00,384.00 612.11,384.22 612.50,384.50 612.78,384.89 612.94,385.39">
        <request index="0" response="100000000" foes="100000000" cont="0"/>
        <request index="1" response="000000000" foes="011100000" cont="0"/>
        <request index="2" response="000000000" foes="011100000" cont="0"/>
        <request index="3" response="000000000" foes="010000000" cont="0"/>
        <request index="4" response="000000000" foes="010000000" cont="0"/>
        <request index="5" response="100000110" foes="110000110" cont="1"/>
        <request index="6" response="000000110" foes="100000110" cont="0"/>
        <request index="7" response="000111110" foes="100111110" cont="0"/>
        <request index="8" response="011000000" foes="011100001" cont="0"/>
    </junction>
    <junction id="rt0" type="priority" x="155.00" y="500.00" incLanes="rt1_rt0_0 rt1_rt0_1 g02_rt0_0 g02_rt0_1 g02_rt0_2 rl2_rt0_0 rl2_rt0_1 :rt0_w1_0" intLanes=":rt0_0_0 :rt0_0_1 :rt0_8_0 :rt0_3_0 :rt0_4_0 :rt0_5_0 :rt0_6_0 :rt0_6_1 :rt0_c0_0" shape="166.00,507.00 166.00,493.00 164.89,492.78 164.50,492.50 164.22,492.11 164.06,491.61 164.00,491.00 146.00,491.00 145.78,492.11 145.50,492.50 145.11,492.78 144.61,492.94 144.00,493.00 144.00,507.00">
        <request index="0" response="000000000" foes="000010000" cont="0"/>
        <request index="1" response="000000000" foes="000010000" cont="0"/>
        <request index="2" response="111000000" foes="111010000" cont="1"/>
        <request index="3" response="011000000" foes="111000000" cont="0"/>
        <request index="4" response="011000111" foes="111000111" cont="0"/>
        <request index="5" response="100000000" foes="100000000" cont="0"/>
        <request index="6" response="000000000" foes="000011100" cont="0"/>
        <request index="7" response="000000000" foes="000011100" cont="0"/>
        <request index="8" response="000011000" foes="000111100" cont="0"/>
    </junction>
    <junction id="rt1" type="traffic_light" x="310.00" y="500.00" incLanes="rt2_rt1_0 rt2_rt1_1 g12_rt1_0 g12_rt1_1 g12_rt1_2 rt0_rt1_0 rt0_rt1_1 :rt1_w1_0" intLanes=":rt1_0_0 :rt1_0_1 :rt1_9_0 :rt1_3_0 :rt1_3_1 :rt1_5_0 :rt1_6_0 :rt1_7_0 :rt1_7_1 :rt1_c0_0" shape="321.00,507.00 321.00,493.00 319.89,492.78 319.50,492.50 319.22,492.11 319.06,491.61 319.00,491.00 301.00,491.00 300.78,492.11 300.50,492.50 300.11,492.78 299.61,492.94 299.00,493.00 299.00,507.00">
        <request index="0" response="0000000000" foes="0000100000" cont="0"/>
        <request index="1" response="0000000000" foes="0000100000" cont="0"/>
        <request index="2" response="1110000000" foes="1110100000" cont="1"/>
        <request index="3" response="1110000000" foes="1110000000" cont="0"/>
        <request index="4" response="1110000000" foes="1110000000" cont="0"/>
        <request index="5" response="1110000111" foes="1110000111" cont="0"/>
        <request index="6" response="1000000000" foes="1000000000" cont="0"/>
        <request index="7" response="0000000000" foes="0000111100" cont="0"/>
        <request index="8" response="0000000000" foes="0000111100" cont="0"/>
        <request index="9" response="0000000000" foes="0001111100" cont="0"/>
    </junction>
    <junction id="rt2" type="priority" x="465.00" y="500.00" incLanes="rr2_rt2_0 rr2_rt2_1 g22_rt2_0 g22_rt2_1 g22_rt2_2 rt1_rt2_0 rt1_rt2_1 :rt2_w1_0" intLanes=":rt2_0_0 :rt2_0_1 :rt2_8_0 :rt2_3_0 :rt2_4_0 :rt2_5_0 :rt2_6_0 :rt2_6_1 :rt2_c0_0" shape="476.00,507.00 476.00,493.00 474.89,492.78 474.50,492.50 474.22,492.11 474.06,491.61 474.00,491.00 456.00,491.00 455.78,492.11 455.50,492.50 455.11,492.78 454.61,492.94 454.00,493.00 454.00,507.00">
        <request index="0" response="000000000" foes="000010000" cont="0"/>
        <request index="1" response="000000000" foes="000010000" cont="0"/>
        <request index="2" response="111000000" foes="111010000" cont="1"/>
        <request index="3" response="011000000" foes="111000000" cont="0"/>
        <request index="4" response="011000111" foes="111000111" cont="0"/>
        <request index="5" response="100000000" foes="100000000" cont="0"/>
        <request index="6" response="000000000" foes="000011100" cont="0"/>
        <request index="7" response="000000000" foes="000011100" cont="0"/>
        <request index="8" response="000011000" foes="000111100" cont="0"/>
    </junction>

    <junction id=":g00_16_0" type="internal" x="148.00" y="131.50" incLanes=":g00_0_0" intLanes=":g00_5_0 :g00_5_1 :g00_11_0 :g00_c0_0 :g00_c3_0"/>
    <junction id=":g00_17_0" type="internal" x="154.05" y="130.42" incLanes=":g00_3_0 rb0_g00_1 rb0_g00_2" intLanes=":g00_5_0 :g00_5_1 :g00_7_0 :g00_8_0 :g00_9_0 :g00_9_1 :g00_13_0 :g00_13_1 :g00_15_0 :g00_c0_0 :g00_c1_0"/>
    <junction id=":g00_18_0" type="internal" x="161.50" y="132.00" incLanes=":g00_4_0" intLanes=":g00_9_0 :g00_9_1 :g00_15_0 :g00_c0_0 :g00_c1_0"/>
    <junction id=":g00_19_0" type="internal" x="160.42" y="125.95" incLanes=":g00_7_0 rl0_g00_1 rl0_g00_2" intLanes=":g00_1_0 :g00_1_1 :g00_3_0 :g00_9_0 :g00_9_1 :g00_11_0 :g00_12_0 :g00_13_0 :g00_13_1 :g00_c1_0 :g00_c2_0"/>
    <junction id=":g00_20_0" type="internal" x="162.00" y="118.50" incLanes=":g00_8_0" intLanes=":g00_3_0 :g00_13_0 :g00_13_1 :g00_c1_0 :g00_c2_0"/>
    <junction id=":g00_21_0" type="internal" x="155.95" y="119.58" incLanes=":g00_11_0 g01_g00_1 g01_g00_2" intLanes=":g00_0_0 :g00_1_0 :g00_1_1 :g00_5_0 :g00_5_1 :g00_7_0 :g00_13_0 :g00_13_1 :g00_15_0 :g00_c2_0 :g00_c3_0"/>
    <junction id=":g00_22_0" type="internal" x="148.50" y="118.00" incLanes=":g00_12_0" intLanes=":g00_1_0 :g00_1_1 :g00_7_0 :g00_c2_0 :g00_c3_0"/>
    <junction id=":g00_23_0" type="internal" x="149.58" y="124.05" incLanes=":g00_15_0 g10_g00_1 g10_g00_2" intLanes=":g00_1_0 :g00_1_1 :g00_3_0 :g00_4_0 :g00_5_0 :g00_5_1 :g00_9_0 :g00_9_1 :g00_11_0 :g00_c0_0 :g00_c3_0"/>
    <junction id=":g01_16_0" type="internal" x="148.00" y="256.50" incLanes=":g01_0_0" intLanes=":g01_5_0 :g01_5_1 :g01_11_0 :g01_c0_0 :g01_c3_0"/>
    <junction id=":g01_17_0" type="internal" x="154.05" y="255.42" incLanes=":g01_3_0 g00_g01_1 g00_g01_2" intLanes=":g01_5_0 :g01_5_1 :g01_7_0 :g01_8_0 :g01_9_0 :g01_9_1 :g01_13_0 :g01_13_1 :g01_15_0 :g01_c0_0 :g01_c1_0"/>
    <junction id=":g01_18_0" type="internal" x="161.50" y="257.00" incLanes=":g01_4_0" intLanes=":g01_9_0 :g01_9_1 :g01_15_0 :g01_c0_0 :g01_c1_0"/>
    <junction id=":g01_19_0" type="internal" x="160.42" y="250.95" incLanes=":g01_7_0 rl1_g01_1 rl1_g01_2" intLanes=":g01_1_0 :g01_1_1 :g01_3_0 :g01_9_0 :g01_9_1 :g01_11_0 :g01_12_0 :g01_13_0 :g01_13_1 :g01_c1_0 :g01_c2_0"/>
    <junction id=":g01_20_0" type="internal" x="162.00" y="243.50" incLanes=":g01_8_0" intLanes=":g01_3_0 :g01_13_0 :g01_13_1 :g01_c1_0 :g01_c2_0"/>
    <junction id=":g01_21_0" type="internal" x="155.95" y="244.58" incLanes=":g01_11_0 g02_g01_1 g02_g01_2" intLanes=":g01_0_0 :g01_1_0 :g01_1_1 :g01_5_0 :g01_5_1 :g01_7_0 :g01_13_0 :g01_13_1 :g01_15_0 :g01_c2_0 :g01_c3_0"/>
    <junction id=":g01_22_0" type="internal" x="148.50" y="243.00" incLanes=":g01_12_0" intLanes=":g01_1_0 :g01_1_1 :g01_7_0 :g01_c2_0 :g01_c3_0"/>
    <junction id=":g01_23_0" type="internal" x="149.58" y="249.05" incLanes=":g01_15_0 m1a_g01_1 m1a_g01_2" intLanes=":g01_1_0 :g01_1_1 :g01_3_0 :g01_4_0 :g01_5_0 :g01_5_1 :g01_9_0 :g01_9_1 :g01_11_0 :g01_c0_0 :g01_c3_0"/>
    <junction id=":g02_16_0" type="internal" x="148.00" y="381.50" incLanes=":g02_0_0" intLanes=":g02_5_0 :g02_5_1 :g02_11_0 :g02_c0_0 :g02_c3_0"/>
    <junction id=":g02_17_0" type="internal" x="154.05" y="380.42" incLanes=":g02_3_0 g01_g02_1 g01_g02_2" intLanes=":g02_5_0 :g02_5_1 :g02_7_0 :g02_8_0 :g02_9_0 :g02_9_1 :g02_13_0 :g02_13_1 :g02_15_0 :g02_c0_0 :g02_c1_0"/>
    <junction id=":g02_18_0" type="internal" x="161.50" y="382.00" incLanes=":g02_4_0" intLanes=":g02_9_0 :g02_9_1 :g02_15_0 :g02_c0_0 :g02_c1_0"/>
    <junction id=":g02_19_0" type="internal" x="160.42" y="375.95" incLanes=":g02_7_0 rl2_g02_1 rl2_g02_2" intLanes=":g02_1_0 :g02_1_1 :g02_3_0 :g02_9_0 :g02_9_1 :g02_11_0 :g02_12_0 :g02_13_0 :g02_13_1 :g02_c1_0 :g02_c2_0"/>
    <junction id=":g02_20_0" type="internal" x="162.00" y="368.50" incLanes=":g02_8_0" intLanes=":g02_3_0 :g02_13_0 :g02_13_1 :g02_c1_0 :g02_c2_0"/>
    <junction id=":g02_21_0" type="internal" x="155.95" y="369.58" incLanes=":g02_11_0 rt0_g02_1 rt0_g02_2" intLanes=":g02_0_0 :g02_1_0 :g02_1_1 :g02_5_0 :g02_5_1 :g02_7_0 :g02_13_0 :g02_13_1 :g02_15_0 :g02_c2_0 :g02_c3_0"/>
    <junction id=":g02_22_0" type="internal" x="148.50" y="368.00" incLanes=":g02_12_0" intLanes=":g02_1_0 :g02_1_1 :g02_7_0 :g02_c2_0 :g02_c3_0"/>
    <junction id=":g02_23_0" type="internal" x="149.58" y="374.05" incLanes=":g02_15_0 m1b_g02_1 m1b_g02_2" intLanes=":g02_1_0 :g02_1_1 :g02_3_0 :g02_4_0 :g02_5_0 :g02_5_1 :g02_9_0 :g02_9_1 :g02_11_0 :g02_c0_0 :g02_c3_0"/>
    <junction id=":g10_16_0" type="internal" x="303.00" y="131.50" incLanes=":g10_0_0" intLanes=":g10_5_0 :g10_5_1 :g10_11_0 :g10_c0_0 :g10_c3_0"/>
    <junction id=":g10_17_0" type="internal" x="309.05" y="130.42" incLanes=":g10_3_0 rb1_g10_1 rb1_g10_2" intLanes=":g10_5_0 :g10_5_1 :g10_7_0 :g10_8_0 :g10_9_0 :g10_9_1 :g10_13_0 :g10_13_1 :g10_15_0 :g10_c0_0 :g10_c1_0"/>
    <junction id=":g10_18_0" type="internal" x="316.50" y="132.00" incLanes=":g10_4_0" intLanes=":g10_9_0 :g10_9_1 :g10_15_0 :g10_c0_0 :g10_c1_0"/>
    <junction id=":g10_19_0" type="internal" x="315.42" y="125.95" incLanes=":g10_7_0 g00_g10_1 g00_g10_2" intLanes=":g10_1_0 :g10_1_1 :g10_3_0 :g10_9_0 :g10_9_1 :g10_11_0 :g10_12_0 :g10_13_0 :g10_13_1 :g10_c1_0 :g10_c2_0"/>
    <junction id=":g10_20_0" type="internal" x="317.00" y="118.50" incLanes=":g10_8_0" intLanes=":g10_3_0 :g10_13_0 :g10_13_1 :g10_c1_0 :g10_c2_0"/>
    <junction id=":g10_21_0" type="internal" x="310.95" y="119.58" incLanes=":g10_11_0 m2a_g10_1 m2a_g10_2" intLanes=":g10_0_0 :g10_1_0 :g10_1_1 :g10_5_0 :g10_5_1 :g10_7_0 :g10_13_0 :g10_13_1 :g10_15_0 :g10_c2_0 :g10_c3_0"/>
    <junction id=":g10_22_0" type="internal" x="303.50" y="118.00" incLanes=":g10_12_0" intLanes=":g10_1_0 :g10_1_1 :g10_7_0 :g10_c2_0 :g10_c3_0"/>
    <junction id=":g10_23_0" type="internal" x="304.58" y="124.05" incLanes=":g10_15_0 m3b_g10_1 m3b_g10_2" intLanes=":g10_1_0 :g10_1_1 :g10_3_0 :g10_4_0 :g10_5_0 :g10_5_1 :g10_9_0 :g10_9_1 :g10_11_0 :g10_c0_0 :g10_c3_0"/>
    <junction id=":g11_16_0" type="internal" x="303.00" y="256.50" incLanes=":g11_0_0" intLanes=":g11_5_0 :g11_5_1 :g11_11_0 :g11_c0_0 :g11_c3_0"/>
    <junction id=":g11_17_0" type="internal" x="309.05" y="255.42" incLanes=":g11_3_0 m2a_g11_1 m2a_g11_2" intLanes=":g11_5_0 :g11_5_1 :g11_7_0 :g11_8_0 :g11_9_0 :g11_9_1 :g11_13_0 :g11_13_1 :g11_15_0 :g11_c0_0 :g11_c1_0"/>
    <junction id=":g11_18_0" type="internal" x="316.50" y="257.00" incLanes=":g11_4_0" intLanes=":g11_9_0 :g11_9_1 :g11_15_0 :g11_c0_0 :g11_c1_0"/>
    <junction id=":g11_19_0" type="internal" x="315.42" y="250.95" incLanes=":g11_7_0 m1a_g11_1 m1a_g11_2" intLanes=":g11_1_0 :g11_1_1 :g11_3_0 :g11_9_0 :g11_9_1 :g11_11_0 :g11_12_0 :g11_13_0 :g11_13_1 :g11_c1_0 :g11_c2_0"/>
    <junction id=":g11_20_0" type="internal" x="317.00" y="243.50" incLanes=":g11_8_0" intLanes=":g11_3_0 :g11_13_0 :g11_13_1 :g11_c1_0 :g11_c2_0"/>
    <junction id=":g11_21_0" type="internal" x="310.95" y="244.58" incLanes=":g11_11_0 g12_g11_1 g12_g11_2" intLanes=":g11_0_0 :g11_1_0 :g11_1_1 :g11_5_0 :g11_5_1 :g11_7_0 :g11_13_0 :g11_13_1 :g11_15_0 :g11_c2_0 :g11_c3_0"/>
    <junction id=":g11_22_0" type="internal" x="303.50" y="243.00" incLanes=":g11_12_0" intLanes=":g11_1_0 :g11_1_1 :g11_7_0 :g11_c2_0 :g11_c3_0"/>
    <junction id=":g11_23_0" type="internal" x="304.58" y="249.05" incLanes=":g11_15_0 g21_g11_1 g21_g11_2" intLanes=":g11_1_0 :g11_1_1 :g11_3_0 :g11_4_0 :g11_5_0 :g11_5_1 :g11_9_0 :g11_9_1 :g11_11_0 :g11_c0_0 :g11_c3_0"/>
    <junction id=":g12_16_0" type="internal" x="303.00" y="381.50" incLanes=":g12_0_0" intLanes=":g12_5_0 :g12_5_1 :g12_11_0 :g12_c0_0 :g12_c3_0"/>
    <junction id=":g12_17_0" type="internal" x="309.05" y="380.42" incLanes=":g12_3_0 g11_g12_1 g11_g12_2" intLanes=":g12_5_0 :g12_5_1 :g12_7_0 :g12_8_0 :g12_9_0 :g12_9_1 :g12_13_0 :g12_13_1 :g12_15_0 :g12_c0_0 :g12_c1_0"/>
    <junction id=":g12_18_0" type="internal" x="316.50" y="382.00" incLanes=":g12_4_0" intLanes=":g12_9_0 :g12_9_1 :g12_15_0 :g12_c0_0 :g12_c1_0"/>
    <junction id=":g12_19_0" type="internal" x="315.42" y="375.95" incLanes=":g12_7_0 m1b_g12_1 m1b_g12_2" intLanes=":g12_1_0 :g12_1_1 :g12_3_0 :g12_9_0 :g12_9_1 :g12_11_0 :g12_12_0 :g12_13_0 :g12_13_1 :g12_c1_0 :g12_c2_0"/>
    <junction id=":g12_20_0" type="internal" x="317.00" y="368.50" incLanes=":g12_8_0" intLanes=":g12_3_0 :g12_13_0 :g12_13_1 :g12_c1_0 :g12_c2_0"/>
    <junction id=":g12_21_0" type="internal" x="310.95" y="369.58" incLanes=":g12_11_0 rt1_g12_1 rt1_g12_2" intLanes=":g12_0_0 :g12_1_0 :g12_1_1 :g12_5_0 :g12_5_1 :g12_7_0 :g12_13_0 :g12_13_1 :g12_15_0 :g12_c2_0 :g12_c3_0"/>
    <junction id=":g12_22_0" type="internal" x="303.50" y="368.00" incLanes=":g12_12_0" intLanes=":g12_1_0 :g12_1_1 :g12_7_0 :g12_c2_0 :g12_c3_0"/>
    <junction id=":g12_23_0" type="internal" x="304.58" y="374.05" incLanes=":g12_15_0 g22_g12_1 g22_g12_2" intLanes=":g12_1_0 :g12_1_1 :g12_3_0 :g12_4_0 :g12_5_0 :g12_5_1 :g12_9_0 :g12_9_1 :g12_11_0 :g12_c0_0 :g12_c3_0"/>
    <junction id=":g20_16_0" type="internal" x="458.00" y="131.50" incLanes=":g20_0_0" intLanes=":g20_5_0 :g20_5_1 :g20_11_0 :g20_c0_0 :g20_c3_0"/>
    <junction id=":g20_17_0" type="internal" x="464.05" y="130.42" incLanes=":g20_3_0 rb2_g20_1 rb2_g20_2" intLanes=":g20_5_0 :g20_5_1 :g20_7_0 :g20_8_0 :g20_9_0 :g20_9_1 :g20_13_0 :g20_13_1 :g20_15_0 :g20_c0_0 :g20_c1_0"/>
    <junction id=":g20_18_0" type="internal" x="471.50" y="132.00" incLanes=":g20_4_0" intLanes=":g20_9_0 :g20_9_1 :g20_15_0 :g20_c0_0 :g20_c1_0"/>
    <junction id=":g20_19_0" type="internal" x="470.42" y="125.95" incLanes=":g20_7_0 m3b_g20_1 m3b_g20_2" intLanes=":g20_1_0 :g20_1_1 :g20_3_0 :g20_9_0 :g20_9_1 :g20_11_0 :g20_12_0 :g20_13_0 :g20_13_1 :g20_c1_0 :g20_c2_0"/>
    <junction id=":g20_20_0" type="internal" x="472.00" y="118.50" incLanes=":g20_8_0" intLanes=":g20_3_0 :g20_13_0 :g20_13_1 :g20_c1_0 :g20_c2_0"/>
    <junction id=":g20_21_0" type="internal" x="465.95" y="119.58" incLanes=":g20_11_0 m2b_g20_1 m2b_g20_2" intLanes=":g20_0_0 :g20_1_0 :g20_1_1 :g20_5_0 :g20_5_1 :g20_7_0 :g20_13_0 :g20_13_1 :g20_15_0 :g20_c2_0 :g20_c3_0"/>
    <junction id=":g20_22_0" type="internal" x="458.50" y="118.00" incLanes=":g20_12_0" intLanes=":g20_1_0 :g20_1_1 :g20_7_0 :g20_c2_0 :g20_c3_0"/>
    <junction id=":g20_23_0" type="internal" x="459.58" y="124.05" incLanes=":g20_15_0 rr0_g20_1 rr0_g20_2" intLanes=":g20_1_0 :g20_1_1 :g20_3_0 :g20_4_0 :g20_5_0 :g20_5_1 :g20_9_0 :g20_9_1 :g20_11_0 :g20_c0_0 :g20_c3_0"/>
    <junction id=":g21_16_0" type="internal" x="458.00" y="256.50" incLanes=":g21_0_0" intLanes=":g21_5_0 :g21_5_1 :g21_11_0 :g21_c0_0 :g21_c3_0"/>
    <junction id=":g21_17_0" type="internal" x="464.05" y="255.42" incLanes=":g21_3_0 m2b_g21_1 m2b_g21_2" intLanes=":g21_5_0 :g21_5_1 :g21_7_0 :g21_8_0 :g21_9_0 :g21_9_1 :g21_13_0 :g21_13_1 :g21_15_0 :g21_c0_0 :g21_c1_0"/>
    <junction id=":g21_18_0" type="internal" x="471.50" y="257.00" incLanes=":g21_4_0" intLanes=":g21_9_0 :g21_9_1 :g21_15_0 :g21_c0_0 :g21_c1_0"/>
    <junction id=":g21_19_0" type="internal" x="470.42" y="250.95" incLanes=":g21_7_0 g11_g21_1 g11_g21_2" intLanes=":g21_1_0 :g21_1_1 :g21_3_0 :g21_9_0 :g21_9_1 :g21_11_0 :g21_12_0 :g21_13_0 :g21_13_1 :g21_c1_0 :g21_c2_0"/>
    <junction id=":g21_20_0" type="internal" x="472.00" y="243.50" incLanes=":g21_8_0" intLanes=":g21_3_0 :g21_13_0 :g21_13_1 :g21_c1_0 :g21_c2_0"/>
    <junction id=":g21_21_0" type="internal" x="465.95" y="244.58" incLanes=":g21_11_0 g22_g21_1 g22_g21_2" intLanes=":g21_0_0 :g21_1_0 :g21_1_1 :g21_5_0 :g21_5_1 :g21_7_0 :g21_13_0 :g21_13_1 :g21_15_0 :g21_c2_0 :g21_c3_0"/>
    <junction id=":g21_22_0" type="internal" x="458.50" y="243.00" incLanes=":g21_12_0" intLanes=":g21_1_0 :g21_1_1 :g21_7_0 :g21_c2_0 :g21_c3_0"/>
    <junction id=":g21_23_0" type="internal" x="459.58" y="249.05" incLanes=":g21_15_0 rr1_g21_1 rr1_g21_2" intLanes=":g21_1_0 :g21_1_1 :g21_3_0 :g21_4_0 :g21_5_0 :g21_5_1 :g21_9_0 :g21_9_1 :g21_11_0 :g21_c0_0 :g21_c3_0"/>
    <junction id=":g22_16_0" type="internal" x="458.00" y="381.50" incLanes=":g22_0_0" intLanes=":g22_5_0 :g22_5_1 :g22_11_0 :g22_c0_0 :g22_c3_0"/>
    <junction id=":g22_17_0" type="internal" x="464.05" y="380.42" incLanes=":g22_3_0 g21_g22_1 g21_g22_2" intLanes=":g22_5_0 :g22_5_1 :g22_7_0 :g22_8_0 :g22_9_0 :g22_9_1 :g22_13_0 :g22_13_1 :g22_15_0 :g22_c0_0 :g22_c1_0"/>
    <junction id=":g22_18_0" type="internal" x="471.50" y="382.00" incLanes=":g22_4_0" intLanes=":g22_9_0 :g22_9_1 :g22_15_0 :g22_c0_0 :g22_c1_0"/>
    <junction id=":g22_19_0" type="internal" x="470.42" y="375.95" incLanes=":g22_7_0 g12_g22_1 g12_g22_2" intLanes=":g22_1_0 :g22_1_1 :g22_3_0 :g22_9_0 :g22_9_1 :g22_11_0 :g22_12_0 :g22_13_0 :g22_13_1 :g22_c1_0 :g22_c2_0"/>
    <junction id=":g22_20_0" type="internal" x="472.00" y="368.50" incLanes=":g22_8_0" intLanes=":g22_3_0 :g22_13_0 :g22_13_1 :g22_c1_0 :g22_c2_0"/>
    <junction id=":g22_21_0" type="internal" x="465.95" y="369.58" incLanes=":g22_11_0 rt2_g22_1 rt2_g22_2" intLanes=":g22_0_0 :g22_1_0 :g22_1_1 :g22_5_0 :g22_5_1 :g22_7_0 :g22_13_0 :g22_13_1 :g22_15_0 :g22_c2_0 :g22_c3_0"/>
    <junction id=":g22_22_0" type="internal" x="458.50" y="368.00" incLanes=":g22_12_0" intLanes=":g22_1_0 :g22_1_1 :g22_7_0 :g22_c2_0 :g22_c3_0"/>
    <junction id=":g22_23_0" type="internal" x="459.58" y="374.05" incLanes=":g22_15_0 rr2_g22_1 rr2_g22_2" intLanes=":g22_1_0 :g22_1_1 :g22_3_0 :g22_4_0 :g22_5_0 :g22_5_1 :g22_9_0 :g22_9_1 :g22_11_0 :g22_c0_0 :g22_c3_0"/>
    <junction id=":m1a_8_0" type="internal" x="235.50" y="257.00" incLanes=":m1a_2_0" intLanes=":m1a_7_0 :m1a_c0_0 :m1a_c1_0"/>
    <junction id=":m1a_9_0" type="internal" x="229.05" y="249.05" incLanes=":m1a_7_0 g11_m1a_1 g11_m1a_2" intLanes=":m1a_1_0 :m1a_2_0 :m1a_3_0 :m1a_3_1 :m1a_c0_0 :m1a_c2_0"/>
    <junction id=":m1b_8_0" type="internal" x="235.95" y="375.95" incLanes=":m1b_2_0 g02_m1b_1 g02_m1b_2" intLanes=":m1b_4_0 :m1b_5_0 :m1b_6_0 :m1b_6_1 :m1b_c0_0 :m1b_c1_0"/>
    <junction id=":m1b_9_0" type="internal" x="229.50" y="368.00" incLanes=":m1b_5_0" intLanes=":m1b_2_0 :m1b_c1_0 :m1b_c2_0"/>
    <junction id=":m2a_8_0" type="internal" x="309.05" y="190.95" incLanes=":m2a_2_0 g10_m2a_1 g10_m2a_2" intLanes=":m2a_4_0 :m2a_5_0 :m2a_6_0 :m2a_6_1 :m2a_c0_0 :m2a_c1_0"/>
    <junction id=":m2a_9_0" type="internal" x="317.00" y="184.50" incLanes=":m2a_5_0" intLanes=":m2a_2_0 :m2a_c1_0 :m2a_c2_0"/>
    <junction id=":m2b_8_0" type="internal" x="458.00" y="190.50" incLanes=":m2b_0_0" intLanes=":m2b_5_0 :m2b_c0_0 :m2b_c2_0"/>
    <junction id=":m2b_9_0" type="internal" x="465.95" y="184.05" incLanes=":m2b_5_0 g21_m2b_1 g21_m2b_2" intLanes=":m2b_0_0 :m2b_1_0 :m2b_1_1 :m2b_7_0 :m2b_c1_0 :m2b_c2_0"/>
    <junction id=":m3a_8_0" type="internal" x="384.20" y="-0.97" incLanes=":m3a_7_0 rb2_m3a_0 rb2_m3a_1" intLanes=":m3a_1_0 :m3a_2_0 :m3a_3_0 :m3a_3_1 :m3a_c0_0"/>
    <junction id=":m3b_8_0" type="internal" x="390.95" y="125.95" incLanes=":m3b_2_0 g10_m3b_1 g10_m3b_2" intLanes=":m3b_4_0 :m3b_5_0 :m3b_6_0 :m3b_6_1 :m3b_c0_0 :m3b_c1_0"/>
    <junction id=":m3b_9_0" type="internal" x="384.50" y="118.00" incLanes=":m3b_5_0" intLanes=":m3b_2_0 :m3b_c1_0 :m3b_c2_0"/>
    <junction id=":rb0_8_0" type="internal" x="149.84" y="-0.95" incLanes=":rb0_7_0 rb1_rb0_0 rb1_rb0_1" intLanes=":rb0_1_0 :rb0_3_0 :rb0_3_1 :rb0_c0_0"/>
    <junction id=":rb1_9_0" type="internal" x="304.84" y="-0.95" incLanes=":rb1_8_0 m3a_rb1_0 m3a_rb1_1" intLanes=":rb1_2_0 :rb1_4_0 :rb1_4_1 :rb1_c0_0"/>
    <junction id=":rb2_8_0" type="internal" x="459.84" y="-0.95" incLanes=":rb2_7_0 rr0_rb2_0 rr0_rb2_1" intLanes=":rb2_1_0 :rb2_3_0 :rb2_3_1 :rb2_c0_0"/>
    <junction id=":rl0_8_0" type="internal" x="-0.95" y="130.16" incLanes=":rl0_2_0 rb0_rl0_0 rb0_rl0_1" intLanes=":rl0_4_0 :rl0_6_0 :rl0_6_1 :rl0_c0_0"/>
    <junction id=":rl1_9_0" type="internal" x="-0.95" y="255.16" incLanes=":rl1_2_0 rl0_rl1_0 rl0_rl1_1" intLanes=":rl1_5_0 :rl1_7_0 :rl1_7_1 :rl1_c0_0"/>
    <junction id=":rl2_8_0" type="internal" x="-0.95" y="380.16" incLanes=":rl2_2_0 rl1_rl2_0 rl1_rl2_1" intLanes=":rl2_4_0 :rl2_6_0 :rl2_6_1 :rl2_c0_0"/>
    <junction id=":rr0_8_0" type="internal" x="620.95" y="119.84" incLanes=":rr0_5_0 rr1_rr0_0 rr1_rr0_1" intLanes=":rr0_1_0 :rr0_1_1 :rr0_7_0 :rr0_c0_0"/>
    <junction id=":rr1_9_0" type="internal" x="620.95" y="244.84" incLanes=":rr1_5_0 rr2_rr1_0 rr2_rr1_1" intLanes=":rr1_1_0 :rr1_1_1 :rr1_8_0 :rr1_c0_0"/>
    <junction id=":rr2_8_0" type="internal" x="620.95" y="369.84" incLanes=":rr2_5_0 rt2_rr2_0 rt2_rr2_1" intLanes=":rr2_1_0 :rr2_1_1 :rr2_7_0 :rr2_c0_0"/>
    <junction id=":rt0_8_0" type="internal" x="160.16" y="500.95" incLanes=":rt0_2_0 rl2_rt0_0 rl2_rt0_1" intLanes=":rt0_4_0 :rt0_6_0 :rt0_6_1 :rt0_c0_0"/>
    <junction id=":rt1_9_0" type="internal" x="315.16" y="500.95" incLanes=":rt1_2_0 rt0_rt1_0 rt0_rt1_1" intLanes=":rt1_5_0 :rt1_7_0 :rt1_7_1 :rt1_c0_0"/>
    <junction id=":rt2_8_0" type="internal" x="470.16" y="500.95" incLanes=":rt2_2_0 rt1_rt2_0 rt1_rt2_1" intLanes=":rt2_4_0 :rt2_6_0 :rt2_6_1 :rt2_c0_0"/>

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
    <connection from=":m3a_2" to="m3a_m3b" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":m3a_3" to="m3a_rb1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":m3a_3" to="m3a_rb1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":m3a_5" to="m3a_rb2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":m3a_5" to="m3a_rb2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":m3a_7" to="m3a_m3b" fromLane="0" toLane="1" via=":m3a_8_0" dir="l" state="m"/>
    <connection from=":m3a_8" to="m3a_m3b" fromLane="0" toLane="1" dir="l" state="m"/>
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
    <connection from=":rb0_2" to="rb0_g00" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":rb0_3" to="rb0_rl0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rb0_3" to="rb0_rl0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":rb0_5" to="rb0_rb1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rb0_5" to="rb0_rb1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":rb0_7" to="rb0_g00" fromLane="0" toLane="2" via=":rb0_8_0" dir="l" state="m"/>
    <connection from=":rb0_8" to="rb0_g00" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":rb1_0" to="rb1_rb0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":rb1_0" to="rb1_rb0" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":rb1_2" to="rb1_m3a" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":rb1_3" to="rb1_g10" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":rb1_4" to="rb1_rb0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rb1_4" to="rb1_rb0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":rb1_6" to="rb1_m3a" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rb1_6" to="rb1_m3a" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":rb1_8" to="rb1_g10" fromLane="0" toLane="2" via=":rb1_9_0" dir="l" state="m"/>
    <connection from=":rb1_9" to="rb1_g10" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":rb2_0" to="rb2_m3a" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":rb2_1" to="rb2_rr0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":rb2_2" to="rb2_g20" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":rb2_3" to="rb2_m3a" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rb2_3" to="rb2_m3a" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":rb2_5" to="rb2_rr0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rb2_5" to="rb2_rr0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":rb2_7" to="rb2_g20" fromLane="0" toLane="2" via=":rb2_8_0" dir="l" state="m"/>
    <connection from=":rb2_8" to="rb2_g20" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":rl0_0" to="rl0_rb0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rl0_0" to="rl0_rb0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":rl0_2" to="rl0_g00" fromLane="0" toLane="2" via=":rl0_8_0" dir="l" state="m"/>
    <connection from=":rl0_8" to="rl0_g00" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":rl0_3" to="rl0_rl1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":rl0_4" to="rl0_rb0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":rl0_5" to="rl0_g00" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":rl0_6" to="rl0_rl1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rl0_6" to="rl0_rl1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":rl1_0" to="rl1_rl0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rl1_0" to="rl1_rl0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":rl1_2" to="rl1_g01" fromLane="0" toLane="2" via=":rl1_9_0" dir="l" state="m"/>
    <connection from=":rl1_9" to="rl1_g01" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":rl1_3" to="rl1_rl2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":rl1_3" to="rl1_rl2" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":rl1_5" to="rl1_rl0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":rl1_6" to="rl1_g01" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":rl1_7" to="rl1_rl2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rl1_7" to="rl1_rl2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":rl2_0" to="rl2_rl1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rl2_0" to="rl2_rl1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":rl2_2" to="rl2_g02" fromLane="0" toLane="2" via=":rl2_8_0" dir="l" state="m"/>
    <connection from=":rl2_8" to="rl2_g02" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":rl2_3" to="rl2_rt0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":rl2_4" to="rl2_rl1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":rl2_5" to="rl2_g02" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":rl2_6" to="rl2_rt0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rl2_6" to="rl2_rt0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":rr0_0" to="rr0_g20" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":rr0_1" to="rr0_rb2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rr0_1" to="rr0_rb2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":rr0_3" to="rr0_rr1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rr0_3" to="rr0_rr1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":rr0_5" to="rr0_g20" fromLane="0" toLane="2" via=":rr0_8_0" dir="l" state="m"/>
    <connection from=":rr0_8" to="rr0_g20" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":rr0_6" to="rr0_rb2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":rr0_7" to="rr0_rr1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":rr1_0" to="rr1_g21" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":rr1_1" to="rr1_rr0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rr1_1" to="rr1_rr0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":rr1_3" to="rr1_rr2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rr1_3" to="rr1_rr2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":rr1_5" to="rr1_g21" fromLane="0" toLane="2" via=":rr1_9_0" dir="l" state="m"/>
    <connection from=":rr1_9" to="rr1_g21" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":rr1_6" to="rr1_rr0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":rr1_6" to="rr1_rr0" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":rr1_8" to="rr1_rr2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":rr2_0" to="rr2_g22" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":rr2_1" to="rr2_rr1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rr2_1" to="rr2_rr1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":rr2_3" to="rr2_rt2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rr2_3" to="rr2_rt2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":rr2_5" to="rr2_g22" fromLane="0" toLane="2" via=":rr2_8_0" dir="l" state="m"/>
    <connection from=":rr2_8" to="rr2_g22" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":rr2_6" to="rr2_rr1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":rr2_7" to="rr2_rt2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":rt0_0" to="rt0_rl2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rt0_0" to="rt0_rl2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":rt0_2" to="rt0_g02" fromLane="0" toLane="2" via=":rt0_8_0" dir="l" state="m"/>
    <connection from=":rt0_8" to="rt0_g02" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":rt0_3" to="rt0_rt1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":rt0_4" to="rt0_rl2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":rt0_5" to="rt0_g02" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":rt0_6" to="rt0_rt1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rt0_6" to="rt0_rt1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":rt1_0" to="rt1_rt0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rt1_0" to="rt1_rt0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":rt1_2" to="rt1_g12" fromLane="0" toLane="2" via=":rt1_9_0" dir="l" state="m"/>
    <connection from=":rt1_9" to="rt1_g12" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":rt1_3" to="rt1_rt2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":rt1_3" to="rt1_rt2" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":rt1_5" to="rt1_rt0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":rt1_6" to="rt1_g12" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":rt1_7" to="rt1_rt2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rt1_7" to="rt1_rt2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":rt2_0" to="rt2_rt1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rt2_0" to="rt2_rt1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":rt2_2" to="rt2_g22" fromLane="0" toLane="2" via=":rt2_8_0" dir="l" state="m"/>
    <connection from=":rt2_8" to="rt2_g22" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":rt2_3" to="rt2_rr2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":rt2_4" to="rt2_rt1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":rt2_5" to="rt2_g22" fromLane="0" toLane="1" dir="r" state="M"/>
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
