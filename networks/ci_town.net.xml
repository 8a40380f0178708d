<?xml version="1.0" encoding="UTF-8"?>

<!-- ci_town.net.xml: built by harness.netbuild from networks/src/ci_town/ with netconvert 1.28.0, options: offset.disable-normalization sidewalks.guess default.sidewalk-width=2.0 crossings.guess no-turnarounds tls.default-type=static junctions.corner-detail=5 output.original-names=false xml-validation=never -->

<net version="1.20" junctionCornerDetail="5" walkingareas="true" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="0.00,0.00,340.00,260.00" origBoundary="0.00,0.00,340.00,260.00" projParameter="!"/>

    <edge id=":c_0" function="internal">
        <lane id=":c_0_0" index="0" disallow="pedestrian" speed="6.62" length="5.00" width="3.50" shape="168.25,137.50 167.89,134.98 166.81,133.19 166.50,133.00"/>
    </edge>
    <edge id=":c_1" function="internal">
        <lane id=":c_1_0" index="0" disallow="pedestrian" speed="13.89" length="15.00" width="3.50" shape="168.25,137.50 168.25,122.50"/>
    </edge>
    <edge id=":c_2" function="internal">
        <lane id=":c_2_0" index="0" disallow="pedestrian" speed="8.01" length="4.50" width="3.50" shape="168.25,137.50 169.08,134.22 169.74,133.31"/>
    </edge>
    <edge id=":c_12" function="internal">
        <lane id=":c_12_0" index="0" disallow="pedestrian" speed="6.62" length="4.27" width="3.50" shape="166.50,133.00 165.02,132.11 162.50,131.75"/>
    </edge>
    <edge id=":c_13" function="internal">
        <lane id=":c_13_0" index="0" disallow="pedestrian" speed="8.01" length="9.63" width="3.50" shape="169.74,133.31 171.24,131.24 174.22,129.08 177.50,128.25"/>
    </edge>
    <edge id=":c_3" function="internal">
        <lane id=":c_3_0" index="0" disallow="pedestrian" speed="6.62" length="5.00" width="3.50" shape="177.50,131.75 174.98,132.11 173.19,133.19 173.00,133.50"/>
    </edge>
    <edge id=":c_4" function="internal">
        <lane id=":c_4_0" index="0" disallow="pedestrian" speed="13.89" length="15.00" width="3.50" shape="177.50,131.75 162.50,131.75"/>
    </edge>
    <edge id=":c_5" function="internal">
        <lane id=":c_5_0" index="0" disallow="pedestrian" speed="8.01" length="4.50" width="3.50" shape="177.50,131.75 174.22,130.92 173.31,130.26"/>
    </edge>
    <edge id=":c_14" function="internal">
        <lane id=":c_14_0" index="0" disallow="pedestrian" speed="6.62" length="4.27" width="3.50" shape="173.00,133.50 172.11,134.98 171.75,137.50"/>
    </edge>
    <edge id=":c_15" function="internal">
        <lane id=":c_15_0" index="0" disallow="pedestrian" speed="8.01" length="9.63" width="3.50" shape="173.31,130.26 171.24,128.76 169.08,125.78 168.25,122.50"/>
    </edge>
    <edge id=":c_6" function="internal">
        <lane id=":c_6_0" index="0" disallow="pedestrian" speed="6.62" length="5.00" width="3.50" shape="171.75,122.50 172.11,125.02 173.19,126.81 173.50,127.00"/>
    </edge>
    <edge id=":c_7" function="internal">
        <lane id=":c_7_0" index="0" disallow="pedestrian" speed="13.89" length="15.00" width="3.50" shape="171.75,122.50 171.75,137.50"/>
    </edge>
    <edge id=":c_8" function="internal">
        <lane id=":c_8_0" index="0" disallow="pedestrian" speed="8.01" length="4.50" width="3.50" shape="171.75,122.50 170.92,125.78 170.26,126.69"/>
    </edge>
    <edge id=":c_16" function="internal">
        <lane id=":c_16_0" index="0" disallow="pedestrian" speed="6.62" length="4.27" width="3.50" shape="173.50,127.00 174.98,127.89 177.50,128.25"/>
    </edge>
    <edge id=":c_17" function="internal">
        <lane id=":c_17_0" index="0" disallow="pedestrian" speed="8.01" length="9.63" width="3.50" shape="170.26,126.69 168.76,128.76 165.78,130.92 162.50,131.75"/>
    </edge>
    <edge id=":c_9" function="internal">
        <lane id=":c_9_0" index="0" disallow="pedestrian" speed="6.62" length="5.00" width="3.50" shape="162.50,128.25 165.02,127.89 166.81,126.81 167.00,126.50"/>
    </edge>
    <edge id=":c_10" function="internal">
        <lane id=":c_10_0" index="0" disallow="pedestrian" speed="13.89" length="15.00" width="3.50" shape="162.50,128.25 177.50,128.25"/>
    </edge>
    <edge id=":c_11" function="internal">
        <lane id=":c_11_0" index="0" disallow="pedestrian" speed="8.01" length="4.50" width="3.50" shape="162.50,128.25 165.78,129.08 166.69,129.74"/>
    </edge>
    <edge id=":c_18" function="internal">
        <lane id=":c_18_0" index="0" disallow="pedestrian" speed="6.62" length="4.27" width="3.50" shape="167.00,126.50 167.89,125.02 168.25,122.50"/>
    </edge>
    <edge id=":c_19" function="internal">
        <lane id=":c_19_0" index="0" disallow="pedestrian" speed="8.01" length="9.63" width="3.50" shape="166.69,129.74 168.76,131.24 170.92,134.22 171.75,137.50"/>
    </edge>
    <edge id=":c_c0" function="crossing" crossingEdges="c_n n_c">
        <lane id=":c_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="173.50,135.50 166.50,135.50" outlineShape="173.60,137.50 166.40,137.50 162.50,133.50 162.50,135.50 164.50,137.50 166.50,137.50 162.50,133.50 177.50,133.50 176.28,133.61 175.28,133.94 174.50,134.50 173.94,135.28 173.61,136.28"/>
    </edge>
    <edge id=":c_c1" function="crossing" crossingEdges="c_e e_c">
        <lane id=":c_c1_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="175.50,126.50 175.50,133.50" outlineShape="177.50,126.40 177.50,133.60 173.50,137.50 175.50,137.50 177.50,135.50 177.50,133.50 173.50,137.50 173.50,122.50 173.61,123.72 173.94,124.72 174.50,125.50 175.28,126.06 176.28,126.39"/>
    </edge>
    <edge id=":c_c2" function="crossing" crossingEdges="c_s s_c">
        <lane id=":c_c2_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="166.50,124.50 173.50,124.50" outlineShape="166.40,122.50 173.60,122.50 177.50,126.50 177.50,124.50 175.50,122.50 173.50,122.50 177.50,126.50 162.50,126.50 163.72,126.39 164.72,126.06 165.50,125.50 166.06,124.72 166.39,123.72"/>
    </edge>
    <edge id=":c_c3" function="crossing" crossingEdges="c_w w_c">
        <lane id=":c_c3_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="164.50,133.50 164.50,126.50" outlineShape="162.50,133.60 162.50,126.40 166.50,122.50 164.50,122.50 162.50,124.50 162.50,126.50 166.50,122.50 166.50,137.50 166.39,136.28 166.06,135.28 165.50,134.50 164.72,133.94 163.72,133.61"/>
    </edge>
    <edge id=":c_w0" function="walkingarea">
        <lane id=":c_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="162.50,133.50 162.50,135.50 164.50,137.50 166.50,137.50 166.39,136.28 166.06,135.28 165.50,134.50 164.72,133.94 163.72,133.61"/>
    </edge>
    <edge id=":c_w1" function="walkingarea">
        <lane id=":c_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="173.50,137.50 175.50,137.50 177.50,135.50 177.50,133.50 176.28,133.61 175.28,133.94 174.50,134.50 173.94,135.28 173.61,136.28"/>
    </edge>
    <edge id=":c_w2" function="walkingarea">
        <lane id=":c_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="177.50,126.50 177.50,124.50 175.50,122.50 173.50,122.50 173.61,123.72 173.94,124.72 174.50,125.50 175.28,126.06 176.28,126.39"/>
    </edge>
    <edge id=":c_w3" function="walkingarea">
        <lane id=":c_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="166.50,122.50 164.50,122.50 162.50,124.50 162.50,126.50 163.72,126.39 164.72,126.06 165.50,125.50 166.06,124.72 166.39,123.72"/>
    </edge>
    <edge id=":e_0" function="internal">
        <lane id=":e_0_0" index="0" disallow="pedestrian" speed="6.62" length="5.00" width="3.50" shape="338.25,137.50 337.89,134.98 336.81,133.19 336.50,133.00"/>
    </edge>
    <edge id=":e_1" function="internal">
        <lane id=":e_1_0" index="0" disallow="pedestrian" speed="13.89" length="15.00" width="3.50" shape="338.25,137.50 338.25,122.50"/>
    </edge>
    <edge id=":e_6" function="internal">
        <lane id=":e_6_0" index="0" disallow="pedestrian" speed="6.62" length="4.27" width="3.50" shape="336.50,133.00 335.02,132.11 332.50,131.75"/>
    </edge>
    <edge id=":e_2" function="internal">
        <lane id=":e_2_0" index="0" disallow="pedestrian" speed="13.89" length="15.00" width="3.50" shape="341.75,122.50 341.75,137.50"/>
    </edge>
    <edge id=":e_3" function="internal">
        <lane id=":e_3_0" index="0" disallow="pedestrian" speed="8.22" length="4.50" width="3.50" shape="341.75,122.50 341.17,126.55 340.96,126.90"/>
    </edge>
    <edge id=":e_7" function="internal">
        <lane id=":e_7_0" index="0" disallow="pedestrian" speed="8.22" length="10.42" width="3.50" shape="340.96,126.90 339.44,129.44 336.55,131.17 332.50,131.75"/>
    </edge>
    <edge id=":e_4" function="internal">
        <lane id=":e_4_0" index="0" disallow="pedestrian" speed="6.62" length="9.27" width="3.50" shape="332.50,128.25 335.02,127.89 336.81,126.81 337.89,125.02 338.25,122.50"/>
    </edge>
    <edge id=":e_5" function="internal">
        <lane id=":e_5_0" index="0" disallow="pedestrian" speed="8.22" length="14.92" width="3.50" shape="332.50,128.25 336.55,128.83 339.44,130.56 341.17,133.45 341.75,137.50"/>
    </edge>
    <edge id=":e_c0" function="crossing" crossingEdges="e_ne ne_e">
        <lane id=":e_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="343.50,135.50 336.50,135.50" outlineShape="343.50,137.50 336.50,137.50 332.50,133.50 332.50,135.50 334.50,137.50 336.50,137.50 332.50,133.50 343.50,133.50"/>
    </edge>
    <edge id=":e_c1" function="crossing" crossingEdges="e_se se_e">
        <lane id=":e_c1_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="336.50,124.50 343.50,124.50" outlineShape="336.50,122.50 343.50,122.50 343.50,126.50 332.50,126.50 333.72,126.39 334.72,126.06 335.50,125.50 336.06,124.72 336.39,123.72"/>
    </edge>
    <edge id=":e_c2" function="crossing" crossingEdges="e_c c_e">
        <lane id=":e_c2_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="334.50,133.50 334.50,126.50" outlineShape="332.50,133.60 332.50,126.40 336.50,122.50 334.50,122.50 332.50,124.50 332.50,126.50 336.50,122.50 336.50,137.50 336.39,136.28 336.06,135.28 335.50,134.50 334.72,133.94 333.72,133.61"/>
    </edge>
    <edge id=":e_w0" function="walkingarea">
        <lane id=":e_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="332.50,133.50 332.50,135.50 334.50,137.50 336.50,137.50 336.39,136.28 336.06,135.28 335.50,134.50 334.72,133.94 333.72,133.61"/>
    </edge>
    <edge id=":e_w1" function="walkingarea">
        <lane id=":e_w1_0" index="0" allow="pedestrian" speed="2.78" length="9.42" width="4.00" shape="343.50,133.50 343.50,137.50 345.50,137.50 345.50,122.50 343.50,122.50 343.50,126.50"/>
    </edge>
    <edge id=":e_w2" function="walkingarea">
        <lane id=":e_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="336.50,122.50 334.50,122.50 332.50,124.50 332.50,126.50 333.72,126.39 334.72,126.06 335.50,125.50 336.06,124.72 336.39,123.72"/>
    </edge>
    <edge id=":n_0" function="internal">
        <lane id=":n_0_0" index="0" disallow="pedestrian" speed="13.89" length="15.00" width="3.50" shape="177.50,261.75 162.50,261.75"/>
    </edge>
    <edge id=":n_1" function="internal">
        <lane id=":n_1_0" index="0" disallow="pedestrian" speed="8.22" length="4.50" width="3.50" shape="177.50,261.75 173.45,261.17 173.10,260.96"/>
    </edge>
    <edge id=":n_6" function="internal">
        <lane id=":n_6_0" index="0" disallow="pedestrian" speed="8.22" length="10.42" width="3.50" shape="173.10,260.96 170.56,259.44 168.83,256.55 168.25,252.50"/>
    </edge>
    <edge id=":n_2" function="internal">
        <lane id=":n_2_0" index="0" disallow="pedestrian" speed="6.62" length="9.27" width="3.50" shape="171.75,252.50 172.11,255.02 173.19,256.81 174.98,257.89 177.50,258.25"/>
    </edge>
    <edge id=":n_3" function="internal">
        <lane id=":n_3_0" index="0" disallow="pedestrian" speed="8.22" length="14.92" width="3.50" shape="171.75,252.50 171.17,256.55 169.44,259.44 166.55,261.17 162.50,261.75"/>
    </edge>
    <edge id=":n_4" function="internal">
        <lane id=":n_4_0" index="0" disallow="pedestrian" speed="6.62" length="5.00" width="3.50" shape="162.50,258.25 165.02,257.89 166.81,256.81 167.00,256.50"/>
    </edge>
    <edge id=":n_5" function="internal">
        <lane id=":n_5_0" index="0" disallow="pedestrian" speed="13.89" length="15.00" width="3.50" shape="162.50,258.25 177.50,258.25"/>
    </edge>
    <edge id=":n_7" function="internal">
        <lane id=":n_7_0" index="0" disallow="pedestrian" speed="6.62" length="4.27" width="3.50" shape="167.00,256.50 167.89,255.02 168.25,252.50"/>
    </edge>
    <edge id=":n_c0" function="crossing" crossingEdges="n_ne ne_n">
        <lane id=":n_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="175.50,256.50 175.50,263.50" outlineShape="177.50,256.50 177.50,263.50 173.50,263.50 173.50,252.50 173.61,253.72 173.94,254.72 174.50,255.50 175.28,256.06 176.28,256.39"/>
    </edge>
    <edge id=":n_c1" function="crossing" crossingEdges="n_c c_n">
        <lane id=":n_c1_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="166.50,254.50 173.50,254.50" outlineShape="166.40,252.50 173.60,252.50 177.50,256.50 177.50,254.50 175.50,252.50 173.50,252.50 177.50,256.50 162.50,256.50 163.72,256.39 164.72,256.06 165.50,255.50 166.06,254.72 166.39,253.72"/>
    </edge>
    <edge id=":n_c2" function="crossing" crossingEdges="n_nw nw_n">
        <lane id=":n_c2_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="164.50,263.50 164.50,256.50" outlineShape="162.50,263.50 162.50,256.50 166.50,252.50 164.50,252.50 162.50,254.50 162.50,256.50 166.50,252.50 166.50,263.50"/>
    </edge>
    <edge id=":n_w0" function="walkingarea">
        <lane id=":n_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.42" width="4.00" shape="166.50,263.50 162.50,263.50 162.50,265.50 177.50,265.50 177.50,263.50 173.50,263.50"/>
    </edge>
    <edge id=":n_w1" function="walkingarea">
        <lane id=":n_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="177.50,256.50 177.50,254.50 175.50,252.50 173.50,252.50 173.61,253.72 173.94,254.72 174.50,255.50 175.28,256.06 176.28,256.39"/>
    </edge>
    <edge id=":n_w2" function="walkingarea">
        <lane id=":n_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="166.50,252.50 164.50,252.50 162.50,254.50 162.50,256.50 163.72,256.39 164.72,256.06 165.50,255.50 166.06,254.72 166.39,253.72"/>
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
        <lane id=":s_0_0" index="0" disallow="pedestrian" speed="6.62" length="9.27" width="3.50" shape="168.25,7.50 167.89,4.98 166.81,3.19 165.02,2.11 162.50,1.75"/>
    </edge>
    <edge id=":s_1" function="internal">
        <lane id=":s_1_0" index="0" disallow="pedestrian" speed="8.22" length="14.92" width="3.50" shape="168.25,7.50 168.83,3.45 170.56,0.56 173.45,-1.17 177.50,-1.75"/>
    </edge>
    <edge id=":s_2" function="internal">
        <lane id=":s_2_0" index="0" disallow="pedestrian" speed="6.62" length="5.00" width="3.50" shape="177.50,1.75 174.98,2.11 173.19,3.19 173.00,3.50"/>
    </edge>
    <edge id=":s_3" function="internal">
        <lane id=":s_3_0" index="0" disallow="pedestrian" speed="13.89" length="15.00" width="3.50" shape="177.50,1.75 162.50,1.75"/>
    </edge>
    <edge id=":s_6" function="internal">
        <lane id=":s_6_0" index="0" disallow="pedestrian" speed="6.62" length="4.27" width="3.50" shape="173.00,3.50 172.11,4.98 171.75,7.50"/>
    </edge>
    <edge id=":s_4" function="internal">
        <lane id=":s_4_0" index="0" disallow="pedestrian" speed="13.89" length="15.00" width="3.50" shape="162.50,-1.75 177.50,-1.75"/>
    </edge>
    <edge id=":s_5" function="internal">
        <lane id=":s_5_0" index="0" disallow="pedestrian" speed="8.22" length="4.50" width="3.50" shape="162.50,-1.75 166.55,-1.17 166.90,-0.96"/>
    </edge>
    <edge id=":s_7" function="internal">
        <lane id=":s_7_0" index="0" disallow="pedestrian" speed="8.22" length="10.42" width="3.50" shape="166.90,-0.96 169.44,0.56 171.17,3.45 171.75,7.50"/>
    </edge>
    <edge id=":s_c0" function="crossing" crossingEdges="s_c c_s">
        <lane id=":s_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="173.50,5.50 166.50,5.50" outlineShape="173.60,7.50 166.40,7.50 162.50,3.50 162.50,5.50 164.50,7.50 166.50,7.50 162.50,3.50 177.50,3.50 176.28,3.61 175.28,3.94 174.50,4.50 173.94,5.28 173.61,6.28"/>
    </edge>
    <edge id=":s_c1" function="crossing" crossingEdges="s_se se_s">
        <lane id=":s_c1_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="175.50,-3.50 175.50,3.50" outlineShape="177.50,-3.50 177.50,3.60 173.50,7.50 175.50,7.50 177.50,5.50 177.50,3.50 173.50,7.50 173.50,-3.50"/>
    </edge>
    <edge id=":s_c2" function="crossing" crossingEdges="s_sw sw_s">
        <lane id=":s_c2_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="164.50,3.50 164.50,-3.50" outlineShape="162.50,3.50 162.50,-3.50 166.50,-3.50 166.50,7.50 166.39,6.28 166.06,5.28 165.50,4.50 164.72,3.94 163.72,3.61"/>
    </edge>
    <edge id=":s_w0" function="walkingarea">
        <lane id=":s_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="162.50,3.50 162.50,5.50 164.50,7.50 166.50,7.50 166.39,6.28 166.06,5.28 165.50,4.50 164.72,3.94 163.72,3.61"/>
    </edge>
    <edge id=":s_w1" function="walkingarea">
        <lane id=":s_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="173.50,7.50 175.50,7.50 177.50,5.50 177.50,3.50 176.28,3.61 175.28,3.94 174.50,4.50 173.94,5.28 173.61,6.28"/>
    </edge>
    <edge id=":s_w2" function="walkingarea">
        <lane id=":s_w2_0" index="0" allow="pedestrian" speed="2.78" length="9.42" width="4.00" shape="173.50,-3.50 177.50,-3.50 177.50,-5.50 162.50,-5.50 162.50,-3.50 166.50,-3.50"/>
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
        <lane id=":w_0_0" index="0" disallow="pedestrian" speed="13.89" length="15.00" width="3.50" shape="-1.75,137.50 -1.75,122.50"/>
    </edge>
    <edge id=":w_1" function="internal">
        <lane id=":w_1_0" index="0" disallow="pedestrian" speed="8.22" length="4.50" width="3.50" shape="-1.75,137.50 -1.17,133.45 -0.96,133.10"/>
    </edge>
    <edge id=":w_6" function="internal">
        <lane id=":w_6_0" index="0" disallow="pedestrian" speed="8.22" length="10.42" width="3.50" shape="-0.96,133.10 0.56,130.56 3.45,128.83 7.50,128.25"/>
    </edge>
    <edge id=":w_2" function="internal">
        <lane id=":w_2_0" index="0" disallow="pedestrian" speed="6.62" length="9.27" width="3.50" shape="7.50,131.75 4.98,132.11 3.19,133.19 2.11,134.98 1.75,137.50"/>
    </edge>
    <edge id=":w_3" function="internal">
        <lane id=":w_3_0" index="0" disallow="pedestrian" speed="8.22" length="14.92" width="3.50" shape="7.50,131.75 3.45,131.17 0.56,129.44 -1.17,126.55 -1.75,122.50"/>
    </edge>
    <edge id=":w_4" function="internal">
        <lane id=":w_4_0" index="0" disallow="pedestrian" speed="6.62" length="5.00" width="3.50" shape="1.75,122.50 2.11,125.02 3.19,126.81 3.50,127.00"/>
    </edge>
    <edge id=":w_5" function="internal">
        <lane id=":w_5_0" index="0" disallow="pedestrian" speed="13.89" length="15.00" width="3.50" shape="1.75,122.50 1.75,137.50"/>
    </edge>
    <edge id=":w_7" function="internal">
        <lane id=":w_7_0" index="0" disallow="pedestrian" speed="6.62" length="4.27" width="3.50" shape="3.50,127.00 4.98,127.89 7.50,128.25"/>
    </edge>
    <edge id=":w_c0" function="crossing" crossingEdges="w_nw nw_w">
        <lane id=":w_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="3.50,135.50 -3.50,135.50" outlineShape="3.50,137.50 -3.50,137.50 -3.50,133.50 7.50,133.50 6.28,133.61 5.28,133.94 4.50,134.50 3.94,135.28 3.61,136.28"/>
    </edge>
    <edge id=":w_c1" function="crossing" crossingEdges="w_c c_w">
        <lane id=":w_c1_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="5.50,126.50 5.50,133.50" outlineShape="7.50,126.40 7.50,133.60 6.28,133.61 5.28,133.94 4.50,134.50 3.94,135.28 3.83,135.61 3.50,133.50 3.50,126.50 3.83,124.39 3.94,124.72 4.50,125.50 5.28,126.06 6.28,126.39"/>
    </edge>
    <edge id=":w_c2" function="crossing" crossingEdges="w_sw sw_w">
        <lane id=":w_c2_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="-3.50,124.50 3.50,124.50" outlineShape="-3.50,122.50 3.50,122.50 3.61,123.72 3.94,124.72 4.50,125.50 5.28,126.06 5.61,126.17 3.50,126.50 -3.50,126.50"/>
    </edge>
    <edge id=":w_w0" function="walkingarea">
        <lane id=":w_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.42" width="4.00" shape="-3.50,126.50 -3.50,122.50 -5.50,122.50 -5.50,137.50 -3.50,137.50 -3.50,133.50"/>
    </edge>
    <edge id=":w_w1" function="walkingarea">
        <lane id=":w_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="3.50,137.50 5.50,137.50 7.50,135.50 7.50,133.50 6.28,133.61 5.28,133.94 4.50,134.50 3.94,135.28 3.61,136.28"/>
    </edge>
    <edge id=":w_w2" function="walkingarea">
        <lane id=":w_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="7.50,126.50 7.50,124.50 5.50,122.50 3.50,122.50 3.61,123.72 3.94,124.72 4.50,125.50 5.28,126.06 6.28,126.39"/>
    </edge>

    <edge id="c_e" from="c" to="e" priority="2">
        <lane id="c_e_0" index="0" allow="pedestrian" speed="13.89" length="155.00" width="2.00" shape="177.50,125.50 332.50,125.50"/>
        <lane id="c_e_1" index="1" disallow="pedestrian" speed="13.89" length="155.00" width="3.50" shape="177.50,128.25 332.50,128.25"/>
    </edge>
    <edge id="c_n" from="c" to="n" priority="2">
        <lane id="c_n_0" index="0" allow="pedestrian" speed="13.89" length="115.00" width="2.00" shape="174.50,137.50 174.50,252.50"/>
        <lane id="c_n_1" index="1" disallow="pedestrian" speed="13.89" length="115.00" width="3.50" shape="171.75,137.50 171.75,252.50"/>
    </edge>
    <edge id="c_s" from="c" to="s" priority="2">
        <lane id="c_s_0" index="0" allow="pedestrian" speed="13.89" length="115.00" width="2.00" shape="165.50,122.50 165.50,7.50"/>
        <lane id="c_s_1" index="1" disallow="pedestrian" speed="13.89" length="115.00" width="3.50" shape="168.25,122.50 168.25,7.50"/>
    </edge>
    <edge id="c_w" from="c" to="w" priority="2">
        <lane id="c_w_0" index="0" allow="pedestrian" speed="13.89" length="155.00" width="2.00" shape="162.50,134.50 7.50,134.50"/>
        <lane id="c_w_1" index="1" disallow="pedestrian" speed="13.89" length="155.00" width="3.50" shape="162.50,131.75 7.50,131.75"/>
    </edge>
    <edge id="e_c" from="e" to="c" priority="2">
        <lane id="e_c_0" index="0" allow="pedestrian" speed="13.89" length="155.00" width="2.00" shape="332.50,134.50 177.50,134.50"/>
        <lane id="e_c_1" index="1" disallow="pedestrian" speed="13.89" length="155.00" width="3.50" shape="332.50,131.75 177.50,131.75"/>
    </edge>
    <edge id="e_ne" from="e" to="ne" priority="3">
        <lane id="e_ne_0" index="0" allow="pedestrian" speed="13.89" length="117.00" width="2.00" shape="344.50,137.50 344.50,254.50"/>
        <lane id="e_ne_1" index="1" disallow="pedestrian" speed="13.89" length="117.00" width="3.50" shape="341.75,137.50 341.75,254.50"/>
    </edge>
    <edge id="e_se" from="e" to="se" priority="3">
        <lane id="e_se_0" index="0" allow="pedestrian" speed="13.89" length="117.00" width="2.00" shape="335.50,122.50 335.50,5.50"/>
        <lane id="e_se_1" index="1" disallow="pedestrian" speed="13.89" length="117.00" width="3.50" shape="338.25,122.50 338.25,5.50"/>
    </edge>
    <edge id="n_c" from="n" to="c" priority="2">
        <lane id="n_c_0" index="0" allow="pedestrian" speed="13.89" length="115.00" width="2.00" shape="165.50,252.50 165.50,137.50"/>
        <lane id="n_c_1" index="1" disallow="pedestrian" speed="13.89" length="115.00" width="3.50" shape="168.25,252.50 168.25,137.50"/>
    </edge>
    <edge id="n_ne" from="n" to="ne" priority="3">
        <lane id="n_ne_0" index="0" allow="pedestrian" speed="13.89" length="157.00" width="2.00" shape="177.50,255.50 334.50,255.50"/>
        <lane id="n_ne_1" index="1" disallow="pedestrian" speed="13.89" length="157.00" width="3.50" shape="177.50,258.25 334.50,258.25"/>
    </edge>
    <edge id="n_nw" from="n" to="nw" priority="3">
        <lane id="n_nw_0" index="0" allow="pedestrian" speed="13.89" length="157.00" width="2.00" shape="162.50,264.50 5.50,264.50"/>
        <lane id="n_nw_1" index="1" disallow="pedestrian" speed="13.89" length="157.00" width="3.50" shape="162.50,261.75 5.50,261.75"/>
    </edge>
    <edge id="ne_e" from="ne" to="e" priority="3">
        <lane id="ne_e_0" index="0" allow="pedestrian" speed="13.89" length="117.00" width="2.00" shape="335.50,254.50 335.50,137.50"/>
        <lane id="ne_e_1" index="1" disallow="pedestrian" speed="13.89" length="117.00" width="3.50" shape="338.25,254.50 338.25,137.50"/>
    </edge>
    <edge id="ne_n" from="ne" to="n" priority="3">
        <lane id="ne_n_0" index="0" allow="pedestrian" speed="13.89" length="157.00" width="2.00" shape="334.50,264.50 177.50,264.50"/>
        <lane id="ne_n_1" index="1" disallow="pedestrian" speed="13.89" length="157.00" width="3.50" shape="334.50,261.75 177.50,261.75"/>
    </edge>
    <edge id="nw_n" from="nw" to="n" priority="3">
        <lane id="nw_n_0" index="0" allow="pedestrian" speed="13.89" length="157.00" width="2.00" shape="5.50,255.50 162.50,255.50"/>
        <lane id="nw_n_1" index="1" disallow="pedestrian" speed="13.89" length="157.00" width="3.50" shape="5.50,258.25 162.50,258.25"/>
    </edge>
    <edge id="nw_w" from="nw" to="w" priority="3">
        <lane id="nw_w_0" index="0" allow="pedestrian" speed="13.89" length="117.00" width="2.00" shape="-4.50,254.50 -4.50,137.50"/>
        <lane id="nw_w_1" index="1" disallow="pedestrian" speed="13.89" length="117.00" width="3.50" shape="-1.75,254.50 -1.75,137.50"/>
    </edge>
    <edge id="s_c" from="s" to="c" priority="2">
        <lane id="s_c_0" index="0" allow="pedestrian" speed="13.89" length="115.00" width="2.00" shape="174.50,7.50 174.50,122.50"/>
        <lane id="s_c_1" index="1" disallow="pedestrian" speed="13.89" length="115.00" width="3.50" shape="171.75,7.50 171.75,122.50"/>
    </edge>
    <edge id="s_se" from="s" to="se" priority="3">
        <lane id="s_se_0" index="0" allow="pedestrian" speed="13.89" length="157.00" width="2.00" shape="177.50,-4.50 334.50,-4.50"/>
        <lane id="s_se_1" index="1" disallow="pedestrian" speed="13.89" length="157.00" width="3.50" shape="177.50,-1.75 334.50,-1.75"/>
    </edge>
    <edge id="s_sw" from="s" to="sw" priority="3">
        <lane id="s_sw_0" index="0" allow="pedestrian" speed="13.89" length="157.00" width="2.00" shape="162.50,4.50 5.50,4.50"/>
        <lane id="s_sw_1" index="1" disallow="pedestrian" speed="13.89" length="157.00" width="3.50" shape="162.50,1.75 5.50,1.75"/>
    </edge>
    <edge id="se_e" from="se" to="e" priority="3">
        <lane id="se_e_0" index="0" allow="pedestrian" speed="13.89" length="117.00" width="2.00" shape="344.50,5.50 344.50,122.50"/>
        <lane id="se_e_1" index="1" disallow="pedestrian" speed="13.89" length="117.00" width="3.50" shape="341.75,5.50 341.75,122.50"/>
    </edge>
    <edge id="se_s" from="se" to="s" priority="3">
        <lane id="se_s_0" index="0" allow="pedestrian" speed="13.89" length="157.00" width="2.00" shape="334.50,4.50 177.50,4.50"/>
        <lane id="se_s_1" index="1" disallow="pedestrian" speed="13.89" length="157.00" width="3.50" shape="334.50,1.75 177.50,1.75"/>
    </edge>
    <edge id="sw_s" from="sw" to="s" priority="3">
        <lane id="sw_s_0" index="0" allow="pedestrian" speed="13.89" length="157.00" width="2.00" shape="5.50,-4.50 162.50,-4.50"/>
        <lane id="sw_s_1" index="1" disallow="pedestrian" speed="13.89" length="157.00" width="3.50" shape="5.50,-1.75 162.50,-1.75"/>
    </edge>
    <edge id="sw_w" from="sw" to="w" priority="3">
        <lane id="sw_w_0" index="0" allow="pedestrian" speed="13.89" length="117.00" width="2.00" shape="4.50,5.50 4.50,122.50"/>
        <lane id="sw_w_1" index="1" disallow="pedestrian" speed="13.89" length="117.00" width="3.50" shape="1.75,5.50 1.75,122.50"/>
    </edge>
    <edge id="w_c" from="w" to="c" priority="2">
        <lane id="w_c_0" index="0" allow="pedestrian" speed="13.89" length="155.00" width="2.00" shape="7.50,125.50 162.50,125.50"/>
        <lane id="w_c_1" index="1" disallow="pedestrian" speed="13.89" length="155.00" width="3.50" shape="7.50,128.25 162.50,128.25"/>
    </edge>
    <edge id="w_nw" from="w" to="nw" priority="3">
        <lane id="w_nw_0" index="0" allow="pedestrian" speed="13.89" length="117.00" width="2.00" shape="4.50,137.50 4.50,254.50"/>
        <lane id="w_nw_1" index="1" disallow="pedestrian" speed="13.89" length="117.00" width="3.50" shape="1.75,137.50 1.75,254.50"/>
    </edge>
    <edge id="w_sw" from="w" to="sw" priority="3">
        <lane id="w_sw_0" index="0" allow="pedestrian" speed="13.89" length="117.00" width="2.00" shape="-4.50,122.50 -4.50,5.50"/>
        <lane id="w_sw_1" index="1" disallow="pedestrian" speed="13.89" length="117.00" width="3.50" shape="-1.75,122.50 -1.75,5.50"/>
    </edge>

    <tlLogic id="c" type="static" programID="0" offset="0">
        <phase duration="37" state="gGgrrrgGgrrrrGrG"/>
        <phase duration="5"  state="gGgrrrgGgrrrrrrr"/>
        <phase duration="3"  state="yyyrrryyyrrrrrrr"/>
        <phase duration="37" state="rrrgGgrrrgGgGrGr"/>
        <phase duration="5"  state="rrrgGgrrrgGgrrrr"/>
        <phase duration="3"  state="rrryyyrrryyyrrrr"/>
    </tlLogic>

    <junction id="c" type="traffic_light" x="170.00" y="130.00" incLanes="n_c_0 n_c_1 e_c_0 e_c_1 s_c_0 s_c_1 w_c_0 w_c_1 :c_w1_0 :c_w2_0 :c_w3_0 :c_w0_0" intLanes=":c_12_0 :c_1_0 :c_13_0 :c_14_0 :c_4_0 :c_15_0 :c_16_0 :c_7_0 :c_17_0 :c_18_0 :c_10_0 :c_19_0 :c_c0_0 :c_c1_0 :c_c2_0 :c_c3_0" shape="164.50,137.50 175.50,137.50 175.72,136.39 176.00,136.00 176.39,135.72 176.89,135.56 177.50,135.50 177.50,124.50 176.39,124.28 176.00,124.00 175.72,123.61 175.56,123.11 175.50,122.50 164.50,122.50 164.28,123.61 164.00,124.00 163.61,124.28 163.11,124.44 162.50,124.50 162.50,135.50 163.61,135.72 164.00,136.00 164.28,136.39 164.44,136.89">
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
    <junction id="e" type="priority_stop" x="340.00" y="130.00" incLanes="ne_e_0 ne_e_1 se_e_0 se_e_1 c_e_0 c_e_1 :e_w1_0 :e_w2_0 :e_w0_0" intLanes=":e_6_0 :e_1_0 :e_2_0 :e_7_0 :e_4_0 :e_5_0 :e_c0_0 :e_c1_0 :e_c2_0" shape="334.50,137.50 345.50,137.50 345.50,122.50 334.50,122.50 334.28,123.61 334.00,124.00 333.61,124.28 333.11,124.44 332.50,124.50 332.50,135.50 333.61,135.72 334.00,136.00 334.28,136.39 334.44,136.89">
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
    <junction id="n" type="priority_stop" x="170.00" y="260.00" incLanes="ne_n_0 ne_n_1 c_n_0 c_n_1 nw_n_0 nw_n_1 :n_w1_0 :n_w2_0 :n_w0_0" intLanes=":n_0_0 :n_6_0 :n_2_0 :n_3_0 :n_7_0 :n_5_0 :n_c0_0 :n_c1_0 :n_c2_0" shape="177.50,265.50 177.50,254.50 176.39,254.28 176.00,254.00 175.72,253.61 175.56,253.11 175.50,252.50 164.50,252.50 164.28,253.61 164.00,254.00 163.61,254.28 163.11,254.44 162.50,254.50 162.50,265.50">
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
    <junction id="ne" type="priority" x="340.00" y="260.00" incLanes="e_ne_0 e_ne_1 n_ne_0 n_ne_1 :ne_w1_0" intLanes=":ne_0_0 :ne_1_0 :ne_c0_0" shape="345.50,254.50 334.50,254.50 334.50,265.50 337.86,265.19 340.61,264.28 342.75,262.75 344.28,260.61 345.19,257.86">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="100" foes="100" cont="0"/>
        <request index="2" response="001" foes="011" cont="0"/>
    </junction>
    <junction id="nw" type="priority" x="0.00" y="260.00" incLanes="n_nw_0 n_nw_1 w_nw_0 w_nw_1 :nw_w1_0" intLanes=":nw_0_0 :nw_1_0 :nw_c0_0" shape="5.50,265.50 5.50,254.50 -5.50,254.50 -5.19,257.86 -4.28,260.61 -2.75,262.75 -0.61,264.28 2.14,265.19">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="100" foes="100" cont="0"/>
        <request index="2" response="001" foes="011" cont="0"/>
    </junction>
    <junction id="s" type="priority" x="170.00" y="0.00" incLanes="c_s_0 c_s_1 se_s_0 se_s_1 sw_s_0 sw_s_1 :s_w1_0 :s_w2_0 :s_w0_0" intLanes=":s_0_0 :s_1_0 :s_6_0 :s_3_0 :s_4_0 :s_7_0 :s_c0_0 :s_c1_0 :s_c2_0" shape="164.50,7.50 175.50,7.50 175.72,6.39 176.00,6.00 176.39,5.72 176.89,5.56 177.50,5.50 177.50,-5.50 162.50,-5.50 162.50,5.50 163.61,5.72 164.00,6.00 164.28,6.39 164.44,6.89">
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
    <junction id="se" type="priority" x="340.00" y="0.00" incLanes="e_se_0 e_se_1 s_se_0 s_se_1 :se_w1_0" intLanes=":se_0_0 :se_1_0 :se_c0_0" shape="334.50,5.50 345.50,5.50 345.19,2.14 344.28,-0.61 342.75,-2.75 340.61,-4.28 337.86,-5.19 334.50,-5.50">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="100" foes="100" cont="0"/>
        <request index="2" response="001" foes="011" cont="0"/>
    </junction>
    <junction id="sw" type="priority" x="0.00" y="0.00" incLanes="w_sw_0 w_sw_1 s_sw_0 s_sw_1 :sw_w1_0" intLanes=":sw_0_0 :sw_1_0 :sw_c0_0" shape="-5.50,5.50 5.50,5.50 5.50,-5.50 2.14,-5.19 -0.61,-4.28 -2.75,-2.75 -4.28,-0.61 -5.19,2.14">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="100" foes="100" cont="0"/>
        <request index="2" response="001" foes="011" cont="0"/>
    </junction>
    <junction id="w" type="priority" x="0.00" y="130.00" incLanes="nw_w_0 nw_w_1 c_w_0 c_w_1 sw_w_0 sw_w_1 :w_w1_0 :w_w2_0 :w_w0_0" intLanes=":w_0_0 :w_6_0 :w_2_0 :w_3_0 :w_7_0 :w_5_0 :w_c0_0 :w_c1_0 :w_c2_0" shape="-5.50,137.50 5.50,137.50 5.72,136.39 6.00,136.00 6.39,135.72 6.89,135.56 7.50,135.50 7.50,124.50 6.39,124.28 6.00,124.00 5.72,123.61 5.56,123.11 5.50,122.50 -5.50,122.50">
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

    <junction id=":c_12_0" type="internal" x="166.50" y="133.00" incLanes=":c_0_0" intLanes=":c_4_0 :c_8_0 :c_c0_0 :c_c3_0"/>
    <junction id=":c_13_0" type="internal" x="169.74" y="133.31" incLanes=":c_2_0 s_c_1" intLanes=":c_4_0 :c_5_0 :c_6_0 :c_7_0 :c_10_0 :c_11_0 :c_c0_0 :c_c1_0"/>
    <junction id=":c_14_0" type="internal" x="173.00" y="133.50" incLanes=":c_3_0" intLanes=":c_7_0 :c_11_0 :c_c0_0 :c_c1_0"/>
    <junction id=":c_15_0" type="internal" x="173.31" y="130.26" incLanes=":c_5_0 w_c_1" intLanes=":c_1_0 :c_2_0 :c_7_0 :c_8_0 :c_9_0 :c_10_0 :c_c1_0 :c_c2_0"/>
    <junction id=":c_16_0" type="internal" x="173.50" y="127.00" incLanes=":c_6_0" intLanes=":c_2_0 :c_10_0 :c_c1_0 :c_c2_0"/>
    <junction id=":c_17_0" type="internal" x="170.26" y="126.69" incLanes=":c_8_0 n_c_1" intLanes=":c_0_0 :c_1_0 :c_4_0 :c_5_0 :c_10_0 :c_11_0 :c_c2_0 :c_c3_0"/>
    <junction id=":c_18_0" type="internal" x="167.00" y="126.50" incLanes=":c_9_0" intLanes=":c_1_0 :c_5_0 :c_c2_0 :c_c3_0"/>
    <junction id=":c_19_0" type="internal" x="166.69" y="129.74" incLanes=":c_11_0 e_c_1" intLanes=":c_1_0 :c_2_0 :c_3_0 :c_4_0 :c_7_0 :c_8_0 :c_c0_0 :c_c3_0"/>
    <junction id=":e_6_0" type="internal" x="336.50" y="133.00" incLanes=":e_0_0" intLanes=":e_3_0 :e_c0_0 :e_c2_0"/>
    <junction id=":e_7_0" type="internal" x="340.96" y="126.90" incLanes=":e_3_0 ne_e_1" intLanes=":e_0_0 :e_1_0 :e_5_0 :e_c1_0 :e_c2_0"/>
    <junction id=":n_6_0" type="internal" x="173.10" y="260.96" incLanes=":n_1_0 nw_n_1" intLanes=":n_3_0 :n_4_0 :n_5_0 :n_c0_0 :n_c1_0"/>
    <junction id=":n_7_0" type="internal" x="167.00" y="256.50" incLanes=":n_4_0" intLanes=":n_1_0 :n_c1_0 :n_c2_0"/>
    <junction id=":s_6_0" type="internal" x="173.00" y="3.50" incLanes=":s_2_0" intLanes=":s_5_0 :s_c0_0 :s_c1_0"/>
    <junction id=":s_7_0" type="internal" x="166.90" y="-0.96" incLanes=":s_5_0 se_s_1" intLanes=":s_1_0 :s_2_0 :s_3_0 :s_c0_0 :s_c2_0"/>
    <junction id=":w_6_0" type="internal" x="-0.96" y="133.10" incLanes=":w_1_0 sw_w_1" intLanes=":w_3_0 :w_4_0 :w_5_0 :w_c0_0 :w_c1_0"/>
    <junction id=":w_7_0" type="internal" x="3.50" y="127.00" incLanes=":w_4_0" intLanes=":w_1_0 :w_c1_0 :w_c2_0"/>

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
