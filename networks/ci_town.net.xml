<?xml version="1.0" encoding="UTF-8"?>

<!-- ci_town.net.xml: built by harness.sumo.netbuild from networks/src/ci_town/ with netconvert 1.28.0, options: offset.disable-normalization sidewalks.guess default.sidewalk-width=2.0 crossings.guess no-turnarounds default.junctions.radius=8 tls.default-type=static junctions.corner-detail=5 output.original-names=false xml-validation=never -->

<net version="1.20" junctionCornerDetail="5" walkingareas="true" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="0.00,0.00,340.00,260.00" origBoundary="0.00,0.00,340.00,260.00" projParameter="!"/>

    <edge id=":c_0" function="internal">
        <lane id=":c_0_0" index="0" disallow="pedestrian" speed="8.42" length="11.68" width="3.50" shape="168.25,141.50 167.64,137.23 165.81,134.19 162.77,132.36 162.50,132.32"/>
    </edge>
    <edge id=":c_1" function="internal">
        <lane id=":c_1_0" index="0" disallow="pedestrian" speed="13.89" length="23.00" width="3.50" shape="168.25,141.50 168.25,118.50"/>
    </edge>
    <edge id=":c_2" function="internal">
        <lane id=":c_2_0" index="0" disallow="pedestrian" speed="9.73" length="5.86" width="3.50" shape="168.25,141.50 169.08,135.70"/>
    </edge>
    <edge id=":c_12" function="internal">
        <lane id=":c_12_0" index="0" disallow="pedestrian" speed="8.42" length="4.04" width="3.50" shape="162.50,132.32 158.50,131.75"/>
    </edge>
    <edge id=":c_13" function="internal">
        <lane id=":c_13_0" index="0" disallow="pedestrian" speed="9.73" length="15.51" width="3.50" shape="169.08,135.70 171.56,131.56 175.70,129.08 181.50,128.25"/>
    </edge>
    <edge id=":c_3" function="internal">
        <lane id=":c_3_0" index="0" disallow="pedestrian" speed="8.42" length="11.68" width="3.50" shape="181.50,131.75 177.23,132.36 174.19,134.19 172.36,137.23 172.32,137.50"/>
    </edge>
    <edge id=":c_4" function="internal">
        <lane id=":c_4_0" index="0" disallow="pedestrian" speed="13.89" length="23.00" width="3.50" shape="181.50,131.75 158.50,131.75"/>
    </edge>
    <edge id=":c_5" function="internal">
        <lane id=":c_5_0" index="0" disallow="pedestrian" speed="9.73" length="5.86" width="3.50" shape="181.50,131.75 175.70,130.92"/>
    </edge>
    <edge id=":c_14" function="internal">
        <lane id=":c_14_0" index="0" disallow="pedestrian" speed="8.42" length="4.04" width="3.50" shape="172.32,137.50 171.75,141.50"/>
    </edge>
    <edge id=":c_15" function="internal">
        <lane id=":c_15_0" index="0" disallow="pedestrian" speed="9.73" length="15.51" width="3.50" shape="175.70,130.92 171.56,128.44 169.08,124.30 168.25,118.50"/>
    </edge>
    <edge id=":c_6" function="internal">
        <lane id=":c_6_0" index="0" disallow="pedestrian" speed="8.42" length="11.68" width="3.50" shape="171.75,118.50 172.36,122.77 174.19,125.81 177.23,127.64 177.50,127.68"/>
    </edge>
    <edge id=":c_7" function="internal">
        <lane id=":c_7_0" index="0" disallow="pedestrian" speed="13.89" length="23.00" width="3.50" shape="171.75,118.50 171.75,141.50"/>
    </edge>
    <edge id=":c_8" function="internal">
        <lane id=":c_8_0" index="0" disallow="pedestrian" speed="9.73" length="5.86" width="3.50" shape="171.75,118.50 170.92,124.30"/>
    </edge>
    <edge id=":c_16" function="internal">
        <lane id=":c_16_0" index="0" disallow="pedestrian" speed="8.42" length="4.04" width="3.50" shape="177.50,127.68 181.50,128.25"/>
    </edge>
    <edge id=":c_17" function="internal">
        <lane id=":c_17_0" index="0" disallow="pedestrian" speed="9.73" length="15.51" width="3.50" shape="170.92,124.30 168.44,128.44 164.30,130.92 158.50,131.75"/>
    </edge>
    <edge id=":c_9" function="internal">
        <lane id=":c_9_0" index="0" disallow="pedestrian" speed="8.42" length="11.68" width="3.50" shape="158.50,128.25 162.77,127.64 165.81,125.81 167.64,122.77 167.68,122.50"/>
    </edge>
    <edge id=":c_10" function="internal">
        <lane id=":c_10_0" index="0" disallow="pedestrian" speed="13.89" length="23.00" width="3.50" shape="158.50,128.25 181.50,128.25"/>
    </edge>
    <edge id=":c_11" function="internal">
        <lane id=":c_11_0" index="0" disallow="pedestrian" speed="9.73" length="5.86" width="3.50" shape="158.50,128.25 164.30,129.08"/>
    </edge>
    <edge id=":c_18" function="internal">
        <lane id=":c_18_0" index="0" disallow="pedestrian" speed="8.42" length="4.04" width="3.50" shape="167.68,122.50 168.25,118.50"/>
    </edge>
    <edge id=":c_19" function="internal">
        <lane id=":c_19_0" index="0" disallow="pedestrian" speed="9.73" length="15.51" width="3.50" shape="164.30,129.08 168.44,131.56 170.92,135.70 171.75,141.50"/>
    </edge>
    <edge id=":c_c0" function="crossing" crossingEdges="c_n n_c">
        <lane id=":c_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="173.50,139.50 166.50,139.50" outlineShape="173.60,141.50 166.40,141.50 166.28,139.06 165.76,137.50 174.24,137.50 173.72,139.06"/>
    </edge>
    <edge id=":c_c1" function="crossing" crossingEdges="c_e e_c">
        <lane id=":c_c1_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="179.50,126.50 179.50,133.50" outlineShape="181.50,126.40 181.50,133.60 179.06,133.72 177.50,134.24 177.50,125.76 179.06,126.28"/>
    </edge>
    <edge id=":c_c2" function="crossing" crossingEdges="c_s s_c">
        <lane id=":c_c2_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="166.50,120.50 173.50,120.50" outlineShape="166.40,118.50 173.60,118.50 173.72,120.94 174.24,122.50 165.76,122.50 166.28,120.94"/>
    </edge>
    <edge id=":c_c3" function="crossing" crossingEdges="c_w w_c">
        <lane id=":c_c3_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="160.50,133.50 160.50,126.50" outlineShape="158.50,133.60 158.50,126.40 160.94,126.28 162.50,125.76 162.50,134.24 160.94,133.72"/>
    </edge>
    <edge id=":c_w0" function="walkingarea">
        <lane id=":c_w0_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="158.50,133.50 158.50,135.50 164.50,141.50 166.50,141.50 166.28,139.06 165.61,137.06 164.50,135.50 162.94,134.39 160.94,133.72"/>
    </edge>
    <edge id=":c_w1" function="walkingarea">
        <lane id=":c_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="173.50,141.50 175.50,141.50 181.50,135.50 181.50,133.50 179.06,133.72 177.06,134.39 175.50,135.50 174.39,137.06 173.72,139.06"/>
    </edge>
    <edge id=":c_w2" function="walkingarea">
        <lane id=":c_w2_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="181.50,126.50 181.50,124.50 175.50,118.50 173.50,118.50 173.72,120.94 174.39,122.94 175.50,124.50 177.06,125.61 179.06,126.28"/>
    </edge>
    <edge id=":c_w3" function="walkingarea">
        <lane id=":c_w3_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="166.50,118.50 164.50,118.50 158.50,124.50 158.50,126.50 160.94,126.28 162.94,125.61 164.50,124.50 165.61,122.94 166.28,120.94"/>
    </edge>
    <edge id=":e_0" function="internal">
        <lane id=":e_0_0" index="0" disallow="pedestrian" speed="8.42" length="11.68" width="3.50" shape="338.25,141.50 337.64,137.23 335.81,134.19 332.77,132.36 332.50,132.32"/>
    </edge>
    <edge id=":e_1" function="internal">
        <lane id=":e_1_0" index="0" disallow="pedestrian" speed="13.89" length="23.00" width="3.50" shape="338.25,141.50 338.25,118.50"/>
    </edge>
    <edge id=":e_6" function="internal">
        <lane id=":e_6_0" index="0" disallow="pedestrian" speed="8.42" length="4.04" width="3.50" shape="332.50,132.32 328.50,131.75"/>
    </edge>
    <edge id=":e_2" function="internal">
        <lane id=":e_2_0" index="0" disallow="pedestrian" speed="13.89" length="23.00" width="3.50" shape="341.75,118.50 341.75,141.50"/>
    </edge>
    <edge id=":e_3" function="internal">
        <lane id=":e_3_0" index="0" disallow="pedestrian" speed="9.73" length="5.86" width="3.50" shape="341.75,118.50 340.92,124.30"/>
    </edge>
    <edge id=":e_7" function="internal">
        <lane id=":e_7_0" index="0" disallow="pedestrian" speed="9.73" length="15.51" width="3.50" shape="340.92,124.30 338.44,128.44 334.30,130.92 328.50,131.75"/>
    </edge>
    <edge id=":e_4" function="internal">
        <lane id=":e_4_0" index="0" disallow="pedestrian" speed="8.42" length="15.72" width="3.50" shape="328.50,128.25 332.77,127.64 335.81,125.81 337.64,122.77 338.25,118.50"/>
    </edge>
    <edge id=":e_5" function="internal">
        <lane id=":e_5_0" index="0" disallow="pedestrian" speed="9.73" length="21.37" width="3.50" shape="328.50,128.25 334.30,129.08 338.44,131.56 340.92,135.70 341.75,141.50"/>
    </edge>
    <edge id=":e_c0" function="crossing" crossingEdges="e_ne ne_e">
        <lane id=":e_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="343.50,139.50 336.50,139.50" outlineShape="343.50,141.50 336.50,141.50 336.28,139.06 335.76,137.50 343.50,137.50"/>
    </edge>
    <edge id=":e_c1" function="crossing" crossingEdges="e_se se_e">
        <lane id=":e_c1_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="336.50,120.50 343.50,120.50" outlineShape="336.50,118.50 343.50,118.50 343.50,122.50 335.76,122.50 336.28,120.94"/>
    </edge>
    <edge id=":e_c2" function="crossing" crossingEdges="e_c c_e">
        <lane id=":e_c2_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="330.50,133.50 330.50,126.50" outlineShape="328.50,133.60 328.50,126.40 330.94,126.28 332.50,125.76 332.50,134.24 330.94,133.72"/>
    </edge>
    <edge id=":e_w0" function="walkingarea">
        <lane id=":e_w0_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="328.50,133.50 328.50,135.50 334.50,141.50 336.50,141.50 336.28,139.06 335.61,137.06 334.50,135.50 332.94,134.39 330.94,133.72"/>
    </edge>
    <edge id=":e_w1" function="walkingarea">
        <lane id=":e_w1_0" index="0" allow="pedestrian" speed="2.78" length="14.75" width="4.00" shape="343.50,137.50 343.50,141.50 345.50,141.50 345.50,118.50 343.50,118.50 343.50,122.50"/>
    </edge>
    <edge id=":e_w2" function="walkingarea">
        <lane id=":e_w2_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="336.50,118.50 334.50,118.50 328.50,124.50 328.50,126.50 330.94,126.28 332.94,125.61 334.50,124.50 335.61,122.94 336.28,120.94"/>
    </edge>
    <edge id=":n_0" function="internal">
        <lane id=":n_0_0" index="0" disallow="pedestrian" speed="13.89" length="23.00" width="3.50" shape="181.50,261.75 158.50,261.75"/>
    </edge>
    <edge id=":n_1" function="internal">
        <lane id=":n_1_0" index="0" disallow="pedestrian" speed="9.73" length="5.86" width="3.50" shape="181.50,261.75 175.70,260.92"/>
    </edge>
    <edge id=":n_6" function="internal">
        <lane id=":n_6_0" index="0" disallow="pedestrian" speed="9.73" length="15.51" width="3.50" shape="175.70,260.92 171.56,258.44 169.08,254.30 168.25,248.50"/>
    </edge>
    <edge id=":n_2" function="internal">
        <lane id=":n_2_0" index="0" disallow="pedestrian" speed="8.42" length="15.72" width="3.50" shape="171.75,248.50 172.36,252.77 174.19,255.81 177.23,257.64 181.50,258.25"/>
    </edge>
    <edge id=":n_3" function="internal">
        <lane id=":n_3_0" index="0" disallow="pedestrian" speed="9.73" length="21.37" width="3.50" shape="171.75,248.50 170.92,254.30 168.44,258.44 164.30,260.92 158.50,261.75"/>
    </edge>
    <edge id=":n_4" function="internal">
        <lane id=":n_4_0" index="0" disallow="pedestrian" speed="8.42" length="11.68" width="3.50" shape="158.50,258.25 162.77,257.64 165.81,255.81 167.64,252.77 167.68,252.50"/>
    </edge>
    <edge id=":n_5" function="internal">
        <lane id=":n_5_0" index="0" disallow="pedestrian" speed="13.89" length="23.00" width="3.50" shape="158.50,258.25 181.50,258.25"/>
    </edge>
    <edge id=":n_7" function="internal">
        <lane id=":n_7_0" index="0" disallow="pedestrian" speed="8.42" length="4.04" width="3.50" shape="167.68,252.50 168.25,248.50"/>
    </edge>
    <edge id=":n_c0" function="crossing" crossingEdges="n_ne ne_n">
        <lane id=":n_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="179.50,256.50 179.50,263.50" outlineShape="181.50,256.50 181.50,263.50 177.50,263.50 177.50,255.76 179.06,256.28"/>
    </edge>
    <edge id=":n_c1" function="crossing" crossingEdges="n_c c_n">
        <lane id=":n_c1_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="166.50,250.50 173.50,250.50" outlineShape="166.40,248.50 173.60,248.50 173.72,250.94 174.24,252.50 165.76,252.50 166.28,250.94"/>
    </edge>
    <edge id=":n_c2" function="crossing" crossingEdges="n_nw nw_n">
        <lane id=":n_c2_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="160.50,263.50 160.50,256.50" outlineShape="158.50,263.50 158.50,256.50 160.94,256.28 162.50,255.76 162.50,263.50"/>
    </edge>
    <edge id=":n_w0" function="walkingarea">
        <lane id=":n_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.75" width="4.00" shape="162.50,263.50 158.50,263.50 158.50,265.50 181.50,265.50 181.50,263.50 177.50,263.50"/>
    </edge>
    <edge id=":n_w1" function="walkingarea">
        <lane id=":n_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="181.50,256.50 181.50,254.50 175.50,248.50 173.50,248.50 173.72,250.94 174.39,252.94 175.50,254.50 177.06,255.61 179.06,256.28"/>
    </edge>
    <edge id=":n_w2" function="walkingarea">
        <lane id=":n_w2_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="166.50,248.50 164.50,248.50 158.50,254.50 158.50,256.50 160.94,256.28 162.94,255.61 164.50,254.50 165.61,252.94 166.28,250.94"/>
    </edge>
    <edge id=":ne_0" function="internal">
        <lane id=":ne_0_0" index="0" disallow="pedestrian" speed="7.34" length="11.69" width="3.50" shape="341.75,254.50 341.30,257.67 339.94,259.94 337.67,261.30 334.50,261.75"/>
    </edge>
    <edge id=":ne_1" function="internal">
        <lane id=":ne_1_0" index="0" disallow="pedestrian" speed="5.50" length="6.05" width="3.50" shape="334.50,258.25 336.14,258.02 337.31,257.31 338.02,256.14 338.25,254.50"/>
    </edge>
    <edge id=":ne_c0" function="crossing" crossingEdges="ne_e e_ne">
        <lane id=":ne_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="336.50,256.50 343.50,256.50" outlineShape="336.50,254.50 343.50,254.50 344.98,258.50 345.19,257.86 345.50,254.50 343.50,254.50 343.50,258.50 336.50,258.50 334.50,256.50 335.11,256.44 335.61,256.28 336.00,256.00 336.28,255.61 336.44,255.11"/>
    </edge>
    <edge id=":ne_w0" function="walkingarea">
        <lane id=":ne_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.47" width="4.00" shape="334.50,263.50 334.50,265.50 337.86,265.19 340.61,264.28 342.75,262.75 344.28,260.61 345.19,257.86 345.50,254.50 343.50,254.50 343.25,257.25 342.50,259.50 341.25,261.25 339.50,262.50 337.25,263.25"/>
    </edge>
    <edge id=":ne_w1" function="walkingarea">
        <lane id=":ne_w1_0" index="0" allow="pedestrian" speed="2.78" length="1.96" width="4.00" shape="336.50,254.50 334.50,254.50 334.50,256.50 335.11,256.44 335.61,256.28 336.00,256.00 336.28,255.61 336.44,255.11"/>
    </edge>
    <edge id=":nw_0" function="internal">
        <lane id=":nw_0_0" index="0" disallow="pedestrian" speed="7.34" length="11.69" width="3.50" shape="5.50,261.75 2.33,261.30 0.06,259.94 -1.30,257.67 -1.75,254.50"/>
    </edge>
    <edge id=":nw_1" function="internal">
        <lane id=":nw_1_0" index="0" disallow="pedestrian" speed="5.50" length="6.05" width="3.50" shape="1.75,254.50 1.98,256.14 2.69,257.31 3.86,258.02 5.50,258.25"/>
    </edge>
    <edge id=":nw_c0" function="crossing" crossingEdges="nw_n n_nw">
        <lane id=":nw_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="3.50,256.50 3.50,263.50" outlineShape="5.50,256.50 5.50,263.50 1.50,264.98 2.14,265.19 5.50,265.50 5.50,263.50 1.50,263.50 1.50,256.50 3.50,254.50 3.56,255.11 3.72,255.61 4.00,256.00 4.39,256.28 4.89,256.44"/>
    </edge>
    <edge id=":nw_w0" function="walkingarea">
        <lane id=":nw_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.47" width="4.00" shape="-3.50,254.50 -5.50,254.50 -5.19,257.86 -4.28,260.61 -2.75,262.75 -0.61,264.28 2.14,265.19 5.50,265.50 5.50,263.50 2.75,263.25 0.50,262.50 -1.25,261.25 -2.50,259.50 -3.25,257.25"/>
    </edge>
    <edge id=":nw_w1" function="walkingarea">
        <lane id=":nw_w1_0" index="0" allow="pedestrian" speed="2.78" length="1.96" width="4.00" shape="5.50,256.50 5.50,254.50 3.50,254.50 3.56,255.11 3.72,255.61 4.00,256.00 4.39,256.28 4.89,256.44"/>
    </edge>
    <edge id=":s_0" function="internal">
        <lane id=":s_0_0" index="0" disallow="pedestrian" speed="8.42" length="15.72" width="3.50" shape="168.25,11.50 167.64,7.23 165.81,4.19 162.77,2.36 158.50,1.75"/>
    </edge>
    <edge id=":s_1" function="internal">
        <lane id=":s_1_0" index="0" disallow="pedestrian" speed="9.73" length="21.37" width="3.50" shape="168.25,11.50 169.08,5.70 171.56,1.56 175.70,-0.92 181.50,-1.75"/>
    </edge>
    <edge id=":s_2" function="internal">
        <lane id=":s_2_0" index="0" disallow="pedestrian" speed="8.42" length="11.68" width="3.50" shape="181.50,1.75 177.23,2.36 174.19,4.19 172.36,7.23 172.32,7.50"/>
    </edge>
    <edge id=":s_3" function="internal">
        <lane id=":s_3_0" index="0" disallow="pedestrian" speed="13.89" length="23.00" width="3.50" shape="181.50,1.75 158.50,1.75"/>
    </edge>
    <edge id=":s_6" function="internal">
        <lane id=":s_6_0" index="0" disallow="pedestrian" speed="8.42" length="4.04" width="3.50" shape="172.32,7.50 171.75,11.50"/>
    </edge>
    <edge id=":s_4" function="internal">
        <lane id=":s_4_0" index="0" disallow="pedestrian" speed="13.89" length="23.00" width="3.50" shape="158.50,-1.75 181.50,-1.75"/>
    </edge>
    <edge id=":s_5" function="internal">
        <lane id=":s_5_0" index="0" disallow="pedestrian" speed="9.73" length="5.86" width="3.50" shape="158.50,-1.75 164.30,-0.92"/>
    </edge>
    <edge id=":s_7" function="internal">
        <lane id=":s_7_0" index="0" disallow="pedestrian" speed="9.73" length="15.51" width="3.50" shape="164.30,-0.92 168.44,1.56 170.92,5.70 171.75,11.50"/>
    </edge>
    <edge id=":s_c0" function="crossing" crossingEdges="s_c c_s">
        <lane id=":s_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="173.50,9.50 166.50,9.50" outlineShape="173.60,11.50 166.40,11.50 166.28,9.06 165.76,7.50 174.24,7.50 173.72,9.06"/>
    </edge>
    <edge id=":s_c1" function="crossing" crossingEdges="s_se se_s">
        <lane id=":s_c1_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="179.50,-3.50 179.50,3.50" outlineShape="181.50,-3.50 181.50,3.60 181.50,3.50 179.06,3.72 177.50,4.24 177.50,-3.50"/>
    </edge>
    <edge id=":s_c2" function="crossing" crossingEdges="s_sw sw_s">
        <lane id=":s_c2_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="160.50,3.50 160.50,-3.50" outlineShape="158.50,3.50 158.50,-3.50 162.50,-3.50 162.50,4.24 160.94,3.72"/>
    </edge>
    <edge id=":s_w0" function="walkingarea">
        <lane id=":s_w0_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="158.50,3.50 158.50,5.50 164.50,11.50 166.50,11.50 166.28,9.06 165.61,7.06 164.50,5.50 162.94,4.39 160.94,3.72"/>
    </edge>
    <edge id=":s_w1" function="walkingarea">
        <lane id=":s_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="173.50,11.50 175.50,11.50 181.50,5.50 181.50,3.50 179.06,3.72 177.06,4.39 175.50,5.50 174.39,7.06 173.72,9.06"/>
    </edge>
    <edge id=":s_w2" function="walkingarea">
        <lane id=":s_w2_0" index="0" allow="pedestrian" speed="2.78" length="14.75" width="4.00" shape="177.50,-3.50 181.50,-3.50 181.50,-5.50 158.50,-5.50 158.50,-3.50 162.50,-3.50"/>
    </edge>
    <edge id=":se_0" function="internal">
        <lane id=":se_0_0" index="0" disallow="pedestrian" speed="5.50" length="6.05" width="3.50" shape="338.25,5.50 338.02,3.86 337.31,2.69 336.14,1.98 334.50,1.75"/>
    </edge>
    <edge id=":se_1" function="internal">
        <lane id=":se_1_0" index="0" disallow="pedestrian" speed="7.34" length="11.69" width="3.50" shape="334.50,-1.75 337.67,-1.30 339.94,0.06 341.30,2.33 341.75,5.50"/>
    </edge>
    <edge id=":se_c0" function="crossing" crossingEdges="se_e e_se">
        <lane id=":se_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="343.50,3.50 336.50,3.50" outlineShape="343.50,5.50 336.50,5.50 334.50,3.50 334.50,5.50 336.45,5.50 336.50,1.50 343.50,1.50 344.98,1.50 344.28,-0.61 342.75,-2.75 340.61,-4.28 337.86,-5.19 334.50,-5.50 334.50,-3.50 337.25,-3.25 339.50,-2.50 341.25,-1.25 342.50,0.50 343.25,2.75"/>
    </edge>
    <edge id=":se_w0" function="walkingarea">
        <lane id=":se_w0_0" index="0" allow="pedestrian" speed="2.78" length="1.96" width="4.00" shape="334.50,3.50 334.50,5.50 336.50,5.50 336.44,4.89 336.28,4.39 336.00,4.00 335.61,3.72 335.11,3.56"/>
    </edge>
    <edge id=":se_w1" function="walkingarea">
        <lane id=":se_w1_0" index="0" allow="pedestrian" speed="2.78" length="9.47" width="4.00" shape="343.50,5.50 345.50,5.50 345.19,2.14 344.28,-0.61 342.75,-2.75 340.61,-4.28 337.86,-5.19 334.50,-5.50 334.50,-3.50 337.25,-3.25 339.50,-2.50 341.25,-1.25 342.50,0.50 343.25,2.75"/>
    </edge>
    <edge id=":sw_0" function="internal">
        <lane id=":sw_0_0" index="0" disallow="pedestrian" speed="7.34" length="11.69" width="3.50" shape="-1.75,5.50 -1.30,2.33 0.06,0.06 2.33,-1.30 5.50,-1.75"/>
    </edge>
    <edge id=":sw_1" function="internal">
        <lane id=":sw_1_0" index="0" disallow="pedestrian" speed="5.50" length="6.05" width="3.50" shape="5.50,1.75 3.86,1.98 2.69,2.69 1.98,3.86 1.75,5.50"/>
    </edge>
    <edge id=":sw_c0" function="crossing" crossingEdges="sw_w w_sw">
        <lane id=":sw_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="3.50,3.50 -3.50,3.50" outlineShape="3.50,5.50 -3.50,5.50 -4.98,1.50 -5.19,2.14 -5.50,5.50 -3.50,5.50 -3.50,1.50 3.50,1.50 5.50,3.50 4.89,3.56 4.39,3.72 4.00,4.00 3.72,4.39 3.56,4.89"/>
    </edge>
    <edge id=":sw_w0" function="walkingarea">
        <lane id=":sw_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.47" width="4.00" shape="5.50,-3.50 5.50,-5.50 2.14,-5.19 -0.61,-4.28 -2.75,-2.75 -4.28,-0.61 -5.19,2.14 -5.50,5.50 -3.50,5.50 -3.25,2.75 -2.50,0.50 -1.25,-1.25 0.50,-2.50 2.75,-3.25"/>
    </edge>
    <edge id=":sw_w1" function="walkingarea">
        <lane id=":sw_w1_0" index="0" allow="pedestrian" speed="2.78" length="1.96" width="4.00" shape="3.50,5.50 5.50,5.50 5.50,3.50 4.89,3.56 4.39,3.72 4.00,4.00 3.72,4.39 3.56,4.89"/>
    </edge>
    <edge id=":w_0" function="internal">
        <lane id=":w_0_0" index="0" disallow="pedestrian" speed="13.89" length="23.00" width="3.50" shape="-1.75,141.50 -1.75,118.50"/>
    </edge>
    <edge id=":w_1" function="internal">
        <lane id=":w_1_0" index="0" disallow="pedestrian" speed="9.73" length="5.86" width="3.50" shape="-1.75,141.50 -0.92,135.70"/>
    </edge>
    <edge id=":w_6" function="internal">
        <lane id=":w_6_0" index="0" disallow="pedestrian" speed="9.73" length="15.51" width="3.50" shape="-0.92,135.70 1.56,131.56 5.70,129.08 11.50,128.25"/>
    </edge>
    <edge id=":w_2" function="internal">
        <lane id=":w_2_0" index="0" disallow="pedestrian" speed="8.42" length="15.72" width="3.50" shape="11.50,131.75 7.23,132.36 4.19,134.19 2.36,137.23 1.75,141.50"/>
    </edge>
    <edge id=":w_3" function="internal">
        <lane id=":w_3_0" index="0" disallow="pedestrian" speed="9.73" length="21.37" width="3.50" shape="11.50,131.75 5.70,130.92 1.56,128.44 -0.92,124.30 -1.75,118.50"/>
    </edge>
    <edge id=":w_4" function="internal">
        <lane id=":w_4_0" index="0" disallow="pedestrian" speed="8.42" length="11.68" width="3.50" shape="1.75,118.50 2.36,122.77 4.19,125.81 7.23,127.64 7.50,127.68"/>
    </edge>
    <edge id=":w_5" function="internal">
        <lane id=":w_5_0" index="0" disallow="pedestrian" speed="13.89" length="23.00" width="3.50" shape="1.75,118.50 1.75,141.50"/>
    </edge>
    <edge id=":w_7" function="internal">
        <lane id=":w_7_0" index="0" disallow="pedestrian" speed="8.42" length="4.04" width="3.50" shape="7.50,127.68 11.50,128.25"/>
    </edge>
    <edge id=":w_c0" function="crossing" crossingEdges="w_nw nw_w">
        <lane id=":w_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="3.50,139.50 -3.50,139.50" outlineShape="3.50,141.50 -3.50,141.50 -3.50,137.50 4.24,137.50 3.72,139.06"/>
    </edge>
    <edge id=":w_c1" function="crossing" crossingEdges="w_c c_w">
        <lane id=":w_c1_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="9.50,126.50 9.50,133.50" outlineShape="11.50,126.40 11.50,133.60 9.06,133.72 7.50,134.24 7.50,125.76 9.06,126.28"/>
    </edge>
    <edge id=":w_c2" function="crossing" crossingEdges="w_sw sw_w">
        <lane id=":w_c2_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="-3.50,120.50 3.50,120.50" outlineShape="-3.50,118.50 3.50,118.50 3.72,120.94 4.24,122.50 -3.50,122.50"/>
    </edge>
    <edge id=":w_w0" function="walkingarea">
        <lane id=":w_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.75" width="4.00" shape="-3.50,122.50 -3.50,118.50 -5.50,118.50 -5.50,141.50 -3.50,141.50 -3.50,137.50"/>
    </edge>
    <edge id=":w_w1" function="walkingarea">
        <lane id=":w_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="3.50,141.50 5.50,141.50 11.50,135.50 11.50,133.50 9.06,133.72 7.06,134.39 5.50,135.50 4.39,137.06 3.72,139.06"/>
    </edge>
    <edge id=":w_w2" function="walkingarea">
        <lane id=":w_w2_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="11.50,126.50 11.50,124.50 5.50,118.50 3.50,118.50 3.72,120.94 4.39,122.94 5.50,124.50 7.06,125.61 9.06,126.28"/>
    </edge>

    <edge id="c_e" from="c" to="e" priority="2">
        <lane id="c_e_0" index="0" allow="pedestrian" speed="13.89" length="147.00" width="2.00" shape="181.50,125.50 328.50,125.50"/>
        <lane id="c_e_1" index="1" disallow="pedestrian" speed="13.89" length="147.00" width="3.50" shape="181.50,128.25 328.50,128.25"/>
    </edge>
    <edge id="c_n" from="c" to="n" priority="2">
        <lane id="c_n_0" index="0" allow="pedestrian" speed="13.89" length="107.00" width="2.00" shape="174.50,141.50 174.50,248.50"/>
        <lane id="c_n_1" index="1" disallow="pedestrian" speed="13.89" length="107.00" width="3.50" shape="171.75,141.50 171.75,248.50"/>
    </edge>
    <edge id="c_s" from="c" to="s" priority="2">
        <lane id="c_s_0" index="0" allow="pedestrian" speed="13.89" length="107.00" width="2.00" shape="165.50,118.50 165.50,11.50"/>
        <lane id="c_s_1" index="1" disallow="pedestrian" speed="13.89" length="107.00" width="3.50" shape="168.25,118.50 168.25,11.50"/>
    </edge>
    <edge id="c_w" from="c" to="w" priority="2">
        <lane id="c_w_0" index="0" allow="pedestrian" speed="13.89" length="147.00" width="2.00" shape="158.50,134.50 11.50,134.50"/>
        <lane id="c_w_1" index="1" disallow="pedestrian" speed="13.89" length="147.00" width="3.50" shape="158.50,131.75 11.50,131.75"/>
    </edge>
    <edge id="e_c" from="e" to="c" priority="2">
        <lane id="e_c_0" index="0" allow="pedestrian" speed="13.89" length="147.00" width="2.00" shape="328.50,134.50 181.50,134.50"/>
        <lane id="e_c_1" index="1" disallow="pedestrian" speed="13.89" length="147.00" width="3.50" shape="328.50,131.75 181.50,131.75"/>
    </edge>
    <edge id="e_ne" from="e" to="ne" priority="3">
        <lane id="e_ne_0" index="0" allow="pedestrian" speed="13.89" length="113.00" width="2.00" shape="344.50,141.50 344.50,254.50"/>
        <lane id="e_ne_1" index="1" disallow="pedestrian" speed="13.89" length="113.00" width="3.50" shape="341.75,141.50 341.75,254.50"/>
    </edge>
    <edge id="e_se" from="e" to="se" priority="3">
        <lane id="e_se_0" index="0" allow="pedestrian" speed="13.89" length="113.00" width="2.00" shape="335.50,118.50 335.50,5.50"/>
        <lane id="e_se_1" index="1" disallow="pedestrian" speed="13.89" length="113.00" width="3.50" shape="338.25,118.50 338.25,5.50"/>
    </edge>
    <edge id="n_c" from="n" to="c" priority="2">
        <lane id="n_c_0" index="0" allow="pedestrian" speed="13.89" length="107.00" width="2.00" shape="165.50,248.50 165.50,141.50"/>
        <lane id="n_c_1" index="1" disallow="pedestrian" speed="13.89" length="107.00" width="3.50" shape="168.25,248.50 168.25,141.50"/>
    </edge>
    <edge id="n_ne" from="n" to="ne" priority="3">
        <lane id="n_ne_0" index="0" allow="pedestrian" speed="13.89" length="153.00" width="2.00" shape="181.50,255.50 334.50,255.50"/>
        <lane id="n_ne_1" index="1" disallow="pedestrian" speed="13.89" length="153.00" width="3.50" shape="181.50,258.25 334.50,258.25"/>
    </edge>
    <edge id="n_nw" from="n" to="nw" priority="3">
        <lane id="n_nw_0" index="0" allow="pedestrian" speed="13.89" length="153.00" width="2.00" shape="158.50,264.50 5.50,264.50"/>
        <lane id="n_nw_1" index="1" disallow="pedestrian" speed="13.89" length="153.00" width="3.50" shape="158.50,261.75 5.50,261.75"/>
    </edge>
    <edge id="ne_e" from="ne" to="e" priority="3">
        <lane id="ne_e_0" index="0" allow="pedestrian" speed="13.89" length="113.00" width="2.00" shape="335.50,254.50 335.50,141.50"/>
        <lane id="ne_e_1" index="1" disallow="pedestrian" speed="13.89" length="113.00" width="3.50" shape="338.25,254.50 338.25,141.50"/>
    </edge>
    <edge id="ne_n" from="ne" to="n" priority="3">
        <lane id="ne_n_0" index="0" allow="pedestrian" speed="13.89" length="153.00" width="2.00" shape="334.50,264.50 181.50,264.50"/>
        <lane id="ne_n_1" index="1" disallow="pedestrian" speed="13.89" length="153.00" width="3.50" shape="334.50,261.75 181.50,261.75"/>
    </edge>
    <edge id="nw_n" from="nw" to="n" priority="3">
        <lane id="nw_n_0" index="0" allow="pedestrian" speed="13.89" length="153.00" width="2.00" shape="5.50,255.50 158.50,255.50"/>
        <lane id="nw_n_1" index="1" disallow="pedestrian" speed="13.89" length="153.00" width="3.50" shape="5.50,258.25 158.50,258.25"/>
    </edge>
    <edge id="nw_w" from="nw" to="w" priority="3">
        <lane id="nw_w_0" index="0" allow="pedestrian" speed="13.89" length="113.00" width="2.00" shape="-4.50,254.50 -4.50,141.50"/>
        <lane id="nw_w_1" index="1" disallow="pedestrian" speed="13.89" length="113.00" width="3.50" shape="-1.75,254.50 -1.75,141.50"/>
    </edge>
    <edge id="s_c" from="s" to="c" priority="2">
        <lane id="s_c_0" index="0" allow="pedestrian" speed="13.89" length="107.00" width="2.00" shape="174.50,11.50 174.50,118.50"/>
        <lane id="s_c_1" index="1" disallow="pedestrian" speed="13.89" length="107.00" width="3.50" shape="171.75,11.50 171.75,118.50"/>
    </edge>
    <edge id="s_se" from="s" to="se" priority="3">
        <lane id="s_se_0" index="0" allow="pedestrian" speed="13.89" length="153.00" width="2.00" shape="181.50,-4.50 334.50,-4.50"/>
        <lane id="s_se_1" index="1" disallow="pedestrian" speed="13.89" length="153.00" width="3.50" shape="181.50,-1.75 334.50,-1.75"/>
    </edge>
    <edge id="s_sw" from="s" to="sw" priority="3">
        <lane id="s_sw_0" index="0" allow="pedestrian" speed="13.89" length="153.00" width="2.00" shape="158.50,4.50 5.50,4.50"/>
        <lane id="s_sw_1" index="1" disallow="pedestrian" speed="13.89" length="153.00" width="3.50" shape="158.50,1.75 5.50,1.75"/>
    </edge>
    <edge id="se_e" from="se" to="e" priority="3">
        <lane id="se_e_0" index="0" allow="pedestrian" speed="13.89" length="113.00" width="2.00" shape="344.50,5.50 344.50,118.50"/>
        <lane id="se_e_1" index="1" disallow="pedestrian" speed="13.89" length="113.00" width="3.50" shape="341.75,5.50 341.75,118.50"/>
    </edge>
    <edge id="se_s" from="se" to="s" priority="3">
        <lane id="se_s_0" index="0" allow="pedestrian" speed="13.89" length="153.00" width="2.00" shape="334.50,4.50 181.50,4.50"/>
        <lane id="se_s_1" index="1" disallow="pedestrian" speed="13.89" length="153.00" width="3.50" shape="334.50,1.75 181.50,1.75"/>
    </edge>
    <edge id="sw_s" from="sw" to="s" priority="3">
        <lane id="sw_s_0" index="0" allow="pedestrian" speed="13.89" length="153.00" width="2.00" shape="5.50,-4.50 158.50,-4.50"/>
        <lane id="sw_s_1" index="1" disallow="pedestrian" speed="13.89" length="153.00" width="3.50" shape="5.50,-1.75 158.50,-1.75"/>
    </edge>
    <edge id="sw_w" from="sw" to="w" priority="3">
        <lane id="sw_w_0" index="0" allow="pedestrian" speed="13.89" length="113.00" width="2.00" shape="4.50,5.50 4.50,118.50"/>
        <lane id="sw_w_1" index="1" disallow="pedestrian" speed="13.89" length="113.00" width="3.50" shape="1.75,5.50 1.75,118.50"/>
    </edge>
    <edge id="w_c" from="w" to="c" priority="2">
        <lane id="w_c_0" index="0" allow="pedestrian" speed="13.89" length="147.00" width="2.00" shape="11.50,125.50 158.50,125.50"/>
        <lane id="w_c_1" index="1" disallow="pedestrian" speed="13.89" length="147.00" width="3.50" shape="11.50,128.25 158.50,128.25"/>
    </edge>
    <edge id="w_nw" from="w" to="nw" priority="3">
        <lane id="w_nw_0" index="0" allow="pedestrian" speed="13.89" length="113.00" width="2.00" shape="4.50,141.50 4.50,254.50"/>
        <lane id="w_nw_1" index="1" disallow="pedestrian" speed="13.89" length="113.00" width="3.50" shape="1.75,141.50 1.75,254.50"/>
    </edge>
    <edge id="w_sw" from="w" to="sw" priority="3">
        <lane id="w_sw_0" index="0" allow="pedestrian" speed="13.89" length="113.00" width="2.00" shape="-4.50,118.50 -4.50,5.50"/>
        <lane id="w_sw_1" index="1" disallow="pedestrian" speed="13.89" length="113.00" width="3.50" shape="-1.75,118.50 -1.75,5.50"/>
    </edge>

    <tlLogic id="c" type="static" programID="0" offset="0">
        <phase duration="37" state="gGgrrrgGgrrrrGrG"/>
        <phase duration="5"  state="gGgrrrgGgrrrrrrr"/>
        <phase duration="3"  state="yyyrrryyyrrrrrrr"/>
        <phase duration="37" state="rrrgGgrrrgGgGrGr"/>
        <phase duration="5"  state="rrrgGgrrrgGgrrrr"/>
        <phase duration="3"  state="rrryyyrrryyyrrrr"/>
    </tlLogic>

    <junction id="c" type="traffic_light" x="170.00" y="130.00" incLanes="n_c_0 n_c_1 e_c_0 e_c_1 s_c_0 s_c_1 w_c_0 w_c_1 :c_w1_0 :c_w2_0 :c_w3_0 :c_w0_0" intLanes=":c_12_0 :c_1_0 :c_13_0 :c_14_0 :c_4_0 :c_15_0 :c_16_0 :c_7_0 :c_17_0 :c_18_0 :c_10_0 :c_19_0 :c_c0_0 :c_c1_0 :c_c2_0 :c_c3_0" shape="164.50,141.50 175.50,141.50 176.17,138.17 177.00,137.00 178.17,136.17 179.67,135.67 181.50,135.50 181.50,124.50 178.17,123.83 177.00,123.00 176.17,121.83 175.67,120.33 175.50,118.50 164.50,118.50 163.83,121.83 163.00,123.00 161.83,123.83 160.33,124.33 158.50,124.50 158.50,135.50 161.83,136.17 163.00,137.00 163.83,138.17 164.33,139.67" radius="6.00">
        <request index="0"  response="1001000000000000" foes="1001000100010000" cont="1"/>
        <request index="1"  response="0101101000100000" foes="0101111100110000" cont="0"/>
        <request index="2"  response="0011100011100000" foes="0011110011110000" cont="1"/>
        <request index="3"  response="0011000010000000" foes="0011100010000000" cont="1"/>
        <request index="4"  response="1010000110000111" foes="1010100110000111" cont="0"/>
        <request index="5"  response="0110011110000110" foes="0110011110000110" cont="1"/>
        <request index="6"  response="0110000000000000" foes="0110010000000100" cont="1"/>
        <request index="7"  response="0101100000101000" foes="0101110000111100" cont="0"/>
        <request index="8"  response="1100100000100011" foes="1100110000110011" cont="1"/>
        <request index="9"  response="1100000000000010" foes="1100000000100010" cont="1"/>
        <request index="10" response="1010000111000110" foes="1010000111100110" cont="0"/>
        <request index="11" response="1001000110011110" foes="1001000110011110" cont="1"/>
        <request index="12" response="0000000000000000" foes="0000100010001111" cont="0"/>
        <request index="13" response="0000000000000000" foes="0000010001111100" cont="0"/>
        <request index="14" response="0000000000000000" foes="0000001111100010" cont="0"/>
        <request index="15" response="0000000000000000" foes="0000111100010001" cont="0"/>
    </junction>
    <junction id="e" type="priority_stop" x="340.00" y="130.00" incLanes="ne_e_0 ne_e_1 se_e_0 se_e_1 c_e_0 c_e_1 :e_w1_0 :e_w2_0 :e_w0_0" intLanes=":e_6_0 :e_1_0 :e_2_0 :e_7_0 :e_4_0 :e_5_0 :e_c0_0 :e_c1_0 :e_c2_0" shape="334.50,141.50 345.50,141.50 345.50,118.50 334.50,118.50 333.83,121.83 333.00,123.00 331.83,123.83 330.33,124.33 328.50,124.50 328.50,135.50 331.83,136.17 333.00,137.00 333.83,138.17 334.33,139.67" radius="6.00">
        <request index="0" response="100000000" foes="101001000" cont="1"/>
        <request index="1" response="000000000" foes="011111000" cont="0"/>
        <request index="2" response="000000000" foes="011100000" cont="0"/>
        <request index="3" response="100000011" foes="110100011" cont="1"/>
        <request index="4" response="010000010" foes="110000010" cont="0"/>
        <request index="5" response="001001110" foes="101001110" cont="0"/>
        <request index="6" response="000000111" foes="000100111" cont="0"/>
        <request index="7" response="000001110" foes="000011110" cont="0"/>
        <request index="8" response="000110000" foes="000111001" cont="0"/>
    </junction>
    <junction id="n" type="priority_stop" x="170.00" y="260.00" incLanes="ne_n_0 ne_n_1 c_n_0 c_n_1 nw_n_0 nw_n_1 :n_w1_0 :n_w2_0 :n_w0_0" intLanes=":n_0_0 :n_6_0 :n_2_0 :n_3_0 :n_7_0 :n_5_0 :n_c0_0 :n_c1_0 :n_c2_0" shape="181.50,265.50 181.50,254.50 178.17,253.83 177.00,253.00 176.17,251.83 175.67,250.33 175.50,248.50 164.50,248.50 163.83,251.83 163.00,253.00 161.83,253.83 160.33,254.33 158.50,254.50 158.50,265.50" radius="6.00">
        <request index="0" response="000000000" foes="101001000" cont="0"/>
        <request index="1" response="010110000" foes="011111000" cont="1"/>
        <request index="2" response="001100000" foes="011100000" cont="0"/>
        <request index="3" response="100100011" foes="110100011" cont="0"/>
        <request index="4" response="010000000" foes="110000010" cont="1"/>
        <request index="5" response="000000000" foes="101001110" cont="0"/>
        <request index="6" response="000100011" foes="000100111" cont="0"/>
        <request index="7" response="000001100" foes="000011110" cont="0"/>
        <request index="8" response="000110001" foes="000111001" cont="0"/>
    </junction>
    <junction id="ne" type="priority" x="340.00" y="260.00" incLanes="e_ne_0 e_ne_1 n_ne_0 n_ne_1 :ne_w1_0" intLanes=":ne_0_0 :ne_1_0 :ne_c0_0" shape="345.50,254.50 334.50,254.50 334.50,265.50 337.86,265.19 340.61,264.28 342.75,262.75 344.28,260.61 345.19,257.86" radius="6.00">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="100" foes="100" cont="0"/>
        <request index="2" response="001" foes="011" cont="0"/>
    </junction>
    <junction id="nw" type="priority" x="0.00" y="260.00" incLanes="n_nw_0 n_nw_1 w_nw_0 w_nw_1 :nw_w1_0" intLanes=":nw_0_0 :nw_1_0 :nw_c0_0" shape="5.50,265.50 5.50,254.50 -5.50,254.50 -5.19,257.86 -4.28,260.61 -2.75,262.75 -0.61,264.28 2.14,265.19" radius="6.00">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="100" foes="100" cont="0"/>
        <request index="2" response="001" foes="011" cont="0"/>
    </junction>
    <junction id="s" type="priority" x="170.00" y="0.00" incLanes="c_s_0 c_s_1 se_s_0 se_s_1 sw_s_0 sw_s_1 :s_w1_0 :s_w2_0 :s_w0_0" intLanes=":s_0_0 :s_1_0 :s_6_0 :s_3_0 :s_4_0 :s_7_0 :s_c0_0 :s_c1_0 :s_c2_0" shape="164.50,11.50 175.50,11.50 176.17,8.17 177.00,7.00 178.17,6.17 179.67,5.67 181.50,5.50 181.50,-5.50 158.50,-5.50 158.50,5.50 161.83,6.17 163.00,7.00 163.83,8.17 164.33,9.67" radius="6.00">
        <request index="0" response="100001000" foes="101001000" cont="0"/>
        <request index="1" response="010111000" foes="011111000" cont="0"/>
        <request index="2" response="001000000" foes="011100000" cont="1"/>
        <request index="3" response="000000000" foes="110100011" cont="0"/>
        <request index="4" response="000000000" foes="110000010" cont="0"/>
        <request index="5" response="001001100" foes="101001110" cont="1"/>
        <request index="6" response="000000011" foes="000100111" cont="0"/>
        <request index="7" response="000011100" foes="000011110" cont="0"/>
        <request index="8" response="000111000" foes="000111001" cont="0"/>
    </junction>
    <junction id="se" type="priority" x="340.00" y="0.00" incLanes="e_se_0 e_se_1 s_se_0 s_se_1 :se_w1_0" intLanes=":se_0_0 :se_1_0 :se_c0_0" shape="334.50,5.50 345.50,5.50 345.19,2.14 344.28,-0.61 342.75,-2.75 340.61,-4.28 337.86,-5.19 334.50,-5.50" radius="6.00">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="100" foes="100" cont="0"/>
        <request index="2" response="001" foes="011" cont="0"/>
    </junction>
    <junction id="sw" type="priority" x="0.00" y="0.00" incLanes="w_sw_0 w_sw_1 s_sw_0 s_sw_1 :sw_w1_0" intLanes=":sw_0_0 :sw_1_0 :sw_c0_0" shape="-5.50,5.50 5.50,5.50 5.50,-5.50 2.14,-5.19 -0.61,-4.28 -2.75,-2.75 -4.28,-0.61 -5.19,2.14" radius="6.00">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="100" foes="100" cont="0"/>
        <request index="2" response="001" foes="011" cont="0"/>
    </junction>
    <junction id="w" type="priority" x="0.00" y="130.00" incLanes="nw_w_0 nw_w_1 c_w_0 c_w_1 sw_w_0 sw_w_1 :w_w1_0 :w_w2_0 :w_w0_0" intLanes=":w_0_0 :w_6_0 :w_2_0 :w_3_0 :w_7_0 :w_5_0 :w_c0_0 :w_c1_0 :w_c2_0" shape="-5.50,141.50 5.50,141.50 6.17,138.17 7.00,137.00 8.17,136.17 9.67,135.67 11.50,135.50 11.50,124.50 8.17,123.83 7.00,123.00 6.17,121.83 5.67,120.33 5.50,118.50 -5.50,118.50" radius="6.00">
        <request index="0" response="000000000" foes="101001000" cont="0"/>
        <request index="1" response="010110000" foes="011111000" cont="1"/>
        <request index="2" response="001100000" foes="011100000" cont="0"/>
        <request index="3" response="100100011" foes="110100011" cont="0"/>
        <request index="4" response="010000000" foes="110000010" cont="1"/>
        <request index="5" response="000000000" foes="101001110" cont="0"/>
        <request index="6" response="000100011" foes="000100111" cont="0"/>
        <request index="7" response="000001100" foes="000011110" cont="0"/>
        <request index="8" response="000110001" foes="000111001" cont="0"/>
    </junction>

    <junction id=":c_12_0" type="internal" x="162.50" y="132.32" incLanes=":c_0_0" intLanes=":c_4_0 :c_8_0 :c_c0_0 :c_c3_0"/>
    <junction id=":c_13_0" type="internal" x="169.08" y="135.70" incLanes=":c_2_0 s_c_1" intLanes=":c_4_0 :c_5_0 :c_6_0 :c_7_0 :c_10_0 :c_11_0 :c_c0_0 :c_c1_0"/>
    <junction id=":c_14_0" type="internal" x="172.32" y="137.50" incLanes=":c_3_0" intLanes=":c_7_0 :c_11_0 :c_c0_0 :c_c1_0"/>
    <junction id=":c_15_0" type="internal" x="175.70" y="130.92" incLanes=":c_5_0 w_c_1" intLanes=":c_1_0 :c_2_0 :c_7_0 :c_8_0 :c_9_0 :c_10_0 :c_c1_0 :c_c2_0"/>
    <junction id=":c_16_0" type="internal" x="177.50" y="127.68" incLanes=":c_6_0" intLanes=":c_2_0 :c_10_0 :c_c1_0 :c_c2_0"/>
    <junction id=":c_17_0" type="internal" x="170.92" y="124.30" incLanes=":c_8_0 n_c_1" intLanes=":c_0_0 :c_1_0 :c_4_0 :c_5_0 :c_10_0 :c_11_0 :c_c2_0 :c_c3_0"/>
    <junction id=":c_18_0" type="internal" x="167.68" y="122.50" incLanes=":c_9_0" intLanes=":c_1_0 :c_5_0 :c_c2_0 :c_c3_0"/>
    <junction id=":c_19_0" type="internal" x="164.30" y="129.08" incLanes=":c_11_0 e_c_1" intLanes=":c_1_0 :c_2_0 :c_3_0 :c_4_0 :c_7_0 :c_8_0 :c_c0_0 :c_c3_0"/>
    <junction id=":e_6_0" type="internal" x="332.50" y="132.32" incLanes=":e_0_0" intLanes=":e_3_0 :e_c0_0 :e_c2_0"/>
    <junction id=":e_7_0" type="internal" x="340.92" y="124.30" incLanes=":e_3_0 ne_e_1" intLanes=":e_0_0 :e_1_0 :e_5_0 :e_c1_0 :e_c2_0"/>
    <junction id=":n_6_0" type="internal" x="175.70" y="260.92" incLanes=":n_1_0 nw_n_1" intLanes=":n_3_0 :n_4_0 :n_5_0 :n_c0_0 :n_c1_0"/>
    <junction id=":n_7_0" type="internal" x="167.68" y="252.50" incLanes=":n_4_0" intLanes=":n_1_0 :n_c1_0 :n_c2_0"/>
    <junction id=":s_6_0" type="internal" x="172.32" y="7.50" incLanes=":s_2_0" intLanes=":s_5_0 :s_c0_0 :s_c1_0"/>
    <junction id=":s_7_0" type="internal" x="164.30" y="-0.92" incLanes=":s_5_0 se_s_1" intLanes=":s_1_0 :s_2_0 :s_3_0 :s_c0_0 :s_c2_0"/>
    <junction id=":w_6_0" type="internal" x="-0.92" y="135.70" incLanes=":w_1_0 sw_w_1" intLanes=":w_3_0 :w_4_0 :w_5_0 :w_c0_0 :w_c1_0"/>
    <junction id=":w_7_0" type="internal" x="7.50" y="127.68" incLanes=":w_4_0" intLanes=":w_1_0 :w_c1_0 :w_c2_0"/>

    <connection from="c_e" to="e_se" fromLane="1" toLane="1" via=":e_4_0" dir="r" state="s"/>
    <connection from="c_e" to="e_ne" fromLane="1" toLane="1" via=":e_5_0" dir="l" state="s"/>
    <connection from="c_n" to="n_ne" fromLane="1" toLane="1" via=":n_2_0" dir="r" state="s"/>
    <connection from="c_n" to="n_nw" fromLane="1" toLane="1" via=":n_3_0" dir="l" state="s"/>
    <connection from="c_s" to="s_sw" fromLane="1" toLane="1" via=":s_0_0" dir="r" state="m"/>
    <connection from="c_s" to="s_se" fromLane="1" toLane="1" via=":s_1_0" dir="l" state="m"/>
    <connection from="c_w" to="w_nw" fromLane="1" toLane="1" via=":w_2_0" dir="r" state="m"/>
    <connection from="c_w" to="w_sw" fromLane="1" toLane="1" via=":w_3_0" dir="l" state="m"/>
    <connection from="e_c" to="c_n" fromLane="1" toLane="1" via=":c_3_0" tl="c" linkIndex="3" dir="r" state="o"/>
    <connection from="e_c" to="c_w" fromLane="1" toLane="1" via=":c_4_0" tl="c" linkIndex="4" dir="s" state="o"/>
    <connection from="e_c" to="c_s" fromLane="1" toLane="1" via=":c_5_0" tl="c" linkIndex="5" dir="l" state="o"/>
    <connection from="e_ne" to="ne_n" fromLane="1" toLane="1" via=":ne_0_0" dir="l" state="M"/>
    <connection from="e_se" to="se_s" fromLane="1" toLane="1" via=":se_0_0" dir="r" state="M"/>
    <connection from="n_c" to="c_w" fromLane="1" toLane="1" via=":c_0_0" tl="c" linkIndex="0" dir="r" state="o"/>
    <connection from="n_c" to="c_s" fromLane="1" toLane="1" via=":c_1_0" tl="c" linkIndex="1" dir="s" state="o"/>
    <connection from="n_c" to="c_e" fromLane="1" toLane="1" via=":c_2_0" tl="c" linkIndex="2" dir="l" state="o"/>
    <connection from="n_ne" to="ne_e" fromLane="1" toLane="1" via=":ne_1_0" dir="r" state="m"/>
    <connection from="n_nw" to="nw_w" fromLane="1" toLane="1" via=":nw_0_0" dir="l" state="M"/>
    <connection from="ne_e" to="e_c" fromLane="1" toLane="1" via=":e_0_0" dir="r" state="m"/>
    <connection from="ne_e" to="e_se" fromLane="1" toLane="1" via=":e_1_0" dir="s" state="M"/>
    <connection from="ne_n" to="n_nw" fromLane="1" toLane="1" via=":n_0_0" dir="s" state="M"/>
    <connection from="ne_n" to="n_c" fromLane="1" toLane="1" via=":n_1_0" dir="l" state="m"/>
    <connection from="nw_n" to="n_c" fromLane="1" toLane="1" via=":n_4_0" dir="r" state="m"/>
    <connection from="nw_n" to="n_ne" fromLane="1" toLane="1" via=":n_5_0" dir="s" state="M"/>
    <connection from="nw_w" to="w_sw" fromLane="1" toLane="1" via=":w_0_0" dir="s" state="M"/>
    <connection from="nw_w" to="w_c" fromLane="1" toLane="1" via=":w_1_0" dir="l" state="m"/>
    <connection from="s_c" to="c_e" fromLane="1" toLane="1" via=":c_6_0" tl="c" linkIndex="6" dir="r" state="o"/>
    <connection from="s_c" to="c_n" fromLane="1" toLane="1" via=":c_7_0" tl="c" linkIndex="7" dir="s" state="o"/>
    <connection from="s_c" to="c_w" fromLane="1" toLane="1" via=":c_8_0" tl="c" linkIndex="8" dir="l" state="o"/>
    <connection from="s_se" to="se_e" fromLane="1" toLane="1" via=":se_1_0" dir="l" state="m"/>
    <connection from="s_sw" to="sw_w" fromLane="1" toLane="1" via=":sw_1_0" dir="r" state="m"/>
    <connection from="se_e" to="e_ne" fromLane="1" toLane="1" via=":e_2_0" dir="s" state="M"/>
    <connection from="se_e" to="e_c" fromLane="1" toLane="1" via=":e_3_0" dir="l" state="m"/>
    <connection from="se_s" to="s_c" fromLane="1" toLane="1" via=":s_2_0" dir="r" state="m"/>
    <connection from="se_s" to="s_sw" fromLane="1" toLane="1" via=":s_3_0" dir="s" state="M"/>
    <connection from="sw_s" to="s_se" fromLane="1" toLane="1" via=":s_4_0" dir="s" state="M"/>
    <connection from="sw_s" to="s_c" fromLane="1" toLane="1" via=":s_5_0" dir="l" state="m"/>
    <connection from="sw_w" to="w_c" fromLane="1" toLane="1" via=":w_4_0" dir="r" state="m"/>
    <connection from="sw_w" to="w_nw" fromLane="1" toLane="1" via=":w_5_0" dir="s" state="M"/>
    <connection from="w_c" to="c_s" fromLane="1" toLane="1" via=":c_9_0" tl="c" linkIndex="9" dir="r" state="o"/>
    <connection from="w_c" to="c_e" fromLane="1" toLane="1" via=":c_10_0" tl="c" linkIndex="10" dir="s" state="o"/>
    <connection from="w_c" to="c_n" fromLane="1" toLane="1" via=":c_11_0" tl="c" linkIndex="11" dir="l" state="o"/>
    <connection from="w_nw" to="nw_n" fromLane="1" toLane="1" via=":nw_1_0" dir="r" state="m"/>
    <connection from="w_sw" to="sw_s" fromLane="1" toLane="1" via=":sw_0_0" dir="l" state="M"/>

    <connection from=":c_0" to="c_w" fromLane="0" toLane="1" via=":c_12_0" dir="r" state="m"/>
    <connection from=":c_12" to="c_w" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":c_1" to="c_s" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":c_2" to="c_e" fromLane="0" toLane="1" via=":c_13_0" dir="l" state="m"/>
    <connection from=":c_13" to="c_e" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":c_3" to="c_n" fromLane="0" toLane="1" via=":c_14_0" dir="r" state="m"/>
    <connection from=":c_14" to="c_n" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":c_4" to="c_w" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":c_5" to="c_s" fromLane="0" toLane="1" via=":c_15_0" dir="l" state="m"/>
    <connection from=":c_15" to="c_s" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":c_6" to="c_e" fromLane="0" toLane="1" via=":c_16_0" dir="r" state="m"/>
    <connection from=":c_16" to="c_e" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":c_7" to="c_n" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":c_8" to="c_w" fromLane="0" toLane="1" via=":c_17_0" dir="l" state="m"/>
    <connection from=":c_17" to="c_w" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":c_9" to="c_s" fromLane="0" toLane="1" via=":c_18_0" dir="r" state="m"/>
    <connection from=":c_18" to="c_s" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":c_10" to="c_e" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":c_11" to="c_n" fromLane="0" toLane="1" via=":c_19_0" dir="l" state="m"/>
    <connection from=":c_19" to="c_n" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":e_0" to="e_c" fromLane="0" toLane="1" via=":e_6_0" dir="r" state="m"/>
    <connection from=":e_6" to="e_c" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":e_1" to="e_se" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":e_2" to="e_ne" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":e_3" to="e_c" fromLane="0" toLane="1" via=":e_7_0" dir="l" state="m"/>
    <connection from=":e_7" to="e_c" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":e_4" to="e_se" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":e_5" to="e_ne" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":n_0" to="n_nw" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n_1" to="n_c" fromLane="0" toLane="1" via=":n_6_0" dir="l" state="m"/>
    <connection from=":n_6" to="n_c" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":n_2" to="n_ne" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":n_3" to="n_nw" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":n_4" to="n_c" fromLane="0" toLane="1" via=":n_7_0" dir="r" state="m"/>
    <connection from=":n_7" to="n_c" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":n_5" to="n_ne" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":ne_0" to="ne_n" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":ne_1" to="ne_e" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":nw_0" to="nw_w" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":nw_1" to="nw_n" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":s_0" to="s_sw" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":s_1" to="s_se" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":s_2" to="s_c" fromLane="0" toLane="1" via=":s_6_0" dir="r" state="m"/>
    <connection from=":s_6" to="s_c" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":s_3" to="s_sw" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":s_4" to="s_se" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":s_5" to="s_c" fromLane="0" toLane="1" via=":s_7_0" dir="l" state="m"/>
    <connection from=":s_7" to="s_c" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":se_0" to="se_s" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":se_1" to="se_e" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":sw_0" to="sw_s" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":sw_1" to="sw_w" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":w_0" to="w_sw" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":w_1" to="w_c" fromLane="0" toLane="1" via=":w_6_0" dir="l" state="m"/>
    <connection from=":w_6" to="w_c" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":w_2" to="w_nw" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":w_3" to="w_sw" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":w_4" to="w_c" fromLane="0" toLane="1" via=":w_7_0" dir="r" state="m"/>
    <connection from=":w_7" to="w_c" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":w_5" to="w_nw" fromLane="0" toLane="1" dir="s" state="M"/>

    <connection from=":c_c0" to=":c_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c_c1" to=":c_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c_c2" to=":c_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c_c3" to=":c_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c_w0" to=":c_c3" fromLane="0" toLane="0" tl="c" linkIndex="15" dir="s" state="M"/>
    <connection from=":c_w0" to="c_w" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n_c" to=":c_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c_w1" to=":c_c0" fromLane="0" toLane="0" tl="c" linkIndex="12" dir="s" state="M"/>
    <connection from=":c_w1" to="c_n" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="e_c" to=":c_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c_w2" to=":c_c1" fromLane="0" toLane="0" tl="c" linkIndex="13" dir="s" state="M"/>
    <connection from=":c_w2" to="c_e" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="s_c" to=":c_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c_w3" to=":c_c2" fromLane="0" toLane="0" tl="c" linkIndex="14" dir="s" state="M"/>
    <connection from=":c_w3" to="c_s" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="w_c" to=":c_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":e_c0" to=":e_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":e_c1" to=":e_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":e_c2" to=":e_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":e_w0" to=":e_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":e_w0" to="e_c" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="ne_e" to=":e_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":e_w1" to=":e_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":e_w1" to="e_ne" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="se_e" to=":e_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":e_w2" to=":e_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":e_w2" to="e_se" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="c_e" to=":e_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n_c0" to=":n_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n_c1" to=":n_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n_c2" to=":n_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n_w0" to=":n_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":n_w0" to="n_nw" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="ne_n" to=":n_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n_w1" to=":n_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":n_w1" to="n_ne" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="c_n" to=":n_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n_w2" to=":n_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":n_w2" to="n_c" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="nw_n" to=":n_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":ne_c0" to=":ne_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":ne_w0" to="ne_n" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="e_ne" to=":ne_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":ne_w1" to=":ne_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":ne_w1" to="ne_e" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n_ne" to=":ne_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":nw_c0" to=":nw_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":nw_w0" to="nw_w" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n_nw" to=":nw_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":nw_w1" to=":nw_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":nw_w1" to="nw_n" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="w_nw" to=":nw_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":s_c0" to=":s_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":s_c1" to=":s_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":s_c2" to=":s_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":s_w0" to=":s_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":s_w0" to="s_sw" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="c_s" to=":s_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":s_w1" to=":s_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":s_w1" to="s_c" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="se_s" to=":s_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":s_w2" to=":s_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":s_w2" to="s_se" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="sw_s" to=":s_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":se_c0" to=":se_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":se_w0" to="se_s" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="e_se" to=":se_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":se_w1" to=":se_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":se_w1" to="se_e" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="s_se" to=":se_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":sw_c0" to=":sw_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":sw_w0" to="sw_s" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="w_sw" to=":sw_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":sw_w1" to=":sw_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":sw_w1" to="sw_w" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="s_sw" to=":sw_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":w_c0" to=":w_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":w_c1" to=":w_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":w_c2" to=":w_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":w_w0" to=":w_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":w_w0" to="w_sw" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="nw_w" to=":w_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":w_w1" to=":w_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":w_w1" to="w_nw" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="c_w" to=":w_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":w_w2" to=":w_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":w_w2" to="w_c" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="sw_w" to=":w_w2" fromLane="0" toLane="0" dir="s" state="M"/>
</net>
