<?xml version="1.0" encoding="UTF-8"?>

<!-- town02_like.net.xml: built by harness.netbuild from networks/src/town02_like/ with netconvert 1.28.0, options: offset.disable-normalization sidewalks.guess default.sidewalk-width=2.0 crossings.guess no-turnarounds tls.default-type=static junctions.corner-detail=5 output.original-names=false xml-validation=never -->

<net version="1.20" junctionCornerDetail="5" walkingareas="true" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="0.00,0.00,300.00,260.00" origBoundary="0.00,0.00,300.00,260.00" projParameter="!"/>

    <edge id=":b1_0" function="internal">
        <lane id=":b1_0_0" index="0" disallow="pedestrian" speed="6.62" length="5.00" width="3.50" shape="98.25,7.50 97.89,4.98 96.81,3.19 96.50,3.00"/>
    </edge>
    <edge id=":b1_1" function="internal">
        <lane id=":b1_1_0" index="0" disallow="pedestrian" speed="8.22" length="10.83" width="3.50" shape="98.25,7.50 98.83,3.45 100.56,0.56 103.45,-1.17"/>
    </edge>
    <edge id=":b1_6" function="internal">
        <lane id=":b1_6_0" index="0" disallow="pedestrian" speed="6.62" length="4.27" width="3.50" shape="96.50,3.00 95.02,2.11 92.50,1.75"/>
    </edge>
    <edge id=":b1_7" function="internal">
        <lane id=":b1_7_0" index="0" disallow="pedestrian" speed="8.22" length="4.09" width="3.50" shape="103.45,-1.17 107.50,-1.75"/>
    </edge>
    <edge id=":b1_2" function="internal">
        <lane id=":b1_2_0" index="0" disallow="pedestrian" speed="6.62" length="5.00" width="3.50" shape="107.50,1.75 104.98,2.11 103.19,3.19 103.00,3.50"/>
    </edge>
    <edge id=":b1_3" function="internal">
        <lane id=":b1_3_0" index="0" disallow="pedestrian" speed="11.11" length="15.00" width="3.50" shape="107.50,1.75 92.50,1.75"/>
    </edge>
    <edge id=":b1_8" function="internal">
        <lane id=":b1_8_0" index="0" disallow="pedestrian" speed="6.62" length="4.27" width="3.50" shape="103.00,3.50 102.11,4.98 101.75,7.50"/>
    </edge>
    <edge id=":b1_4" function="internal">
        <lane id=":b1_4_0" index="0" disallow="pedestrian" speed="11.11" length="15.00" width="3.50" shape="92.50,-1.75 107.50,-1.75"/>
    </edge>
    <edge id=":b1_5" function="internal">
        <lane id=":b1_5_0" index="0" disallow="pedestrian" speed="8.22" length="4.50" width="3.50" shape="92.50,-1.75 96.55,-1.17 96.90,-0.96"/>
    </edge>
    <edge id=":b1_9" function="internal">
        <lane id=":b1_9_0" index="0" disallow="pedestrian" speed="8.22" length="10.42" width="3.50" shape="96.90,-0.96 99.44,0.56 101.17,3.45 101.75,7.50"/>
    </edge>
    <edge id=":b1_c0" function="crossing" crossingEdges="b1_x11 x11_b1">
        <lane id=":b1_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="103.50,5.50 96.50,5.50" outlineShape="103.60,7.50 96.40,7.50 92.50,3.50 92.50,5.50 94.50,7.50 96.50,7.50 92.50,3.50 107.50,3.50 106.28,3.61 105.28,3.94 104.50,4.50 103.94,5.28 103.61,6.28"/>
    </edge>
    <edge id=":b1_c1" function="crossing" crossingEdges="b1_r1 r1_b1">
        <lane id=":b1_c1_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="105.50,-3.50 105.50,3.50" outlineShape="107.50,-3.50 107.50,3.50 103.50,7.50 105.50,7.50 107.50,5.50 107.50,3.50 103.50,7.50 103.50,-3.50"/>
    </edge>
    <edge id=":b1_c2" function="crossing" crossingEdges="b1_l1 l1_b1">
        <lane id=":b1_c2_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="94.50,3.50 94.50,-3.50" outlineShape="92.50,3.50 92.50,-3.50 96.50,-3.50 96.50,7.50 96.39,6.28 96.06,5.28 95.50,4.50 94.72,3.94 93.72,3.61"/>
    </edge>
    <edge id=":b1_w0" function="walkingarea">
        <lane id=":b1_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="92.50,3.50 92.50,5.50 94.50,7.50 96.50,7.50 96.39,6.28 96.06,5.28 95.50,4.50 94.72,3.94 93.72,3.61"/>
    </edge>
    <edge id=":b1_w1" function="walkingarea">
        <lane id=":b1_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="103.50,7.50 105.50,7.50 107.50,5.50 107.50,3.50 106.28,3.61 105.28,3.94 104.50,4.50 103.94,5.28 103.61,6.28"/>
    </edge>
    <edge id=":b1_w2" function="walkingarea">
        <lane id=":b1_w2_0" index="0" allow="pedestrian" speed="2.78" length="9.42" width="4.00" shape="103.50,-3.50 107.50,-3.50 107.50,-5.50 92.50,-5.50 92.50,-3.50 96.50,-3.50"/>
    </edge>
    <edge id=":l1_0" function="internal">
        <lane id=":l1_0_0" index="0" disallow="pedestrian" speed="11.11" length="15.00" width="3.50" shape="-1.75,97.50 -1.75,82.50"/>
    </edge>
    <edge id=":l1_1" function="internal">
        <lane id=":l1_1_0" index="0" disallow="pedestrian" speed="8.22" length="4.50" width="3.50" shape="-1.75,97.50 -1.17,93.45 -0.96,93.10"/>
    </edge>
    <edge id=":l1_6" function="internal">
        <lane id=":l1_6_0" index="0" disallow="pedestrian" speed="8.22" length="10.42" width="3.50" shape="-0.96,93.10 0.56,90.56 3.45,88.83 7.50,88.25"/>
    </edge>
    <edge id=":l1_2" function="internal">
        <lane id=":l1_2_0" index="0" disallow="pedestrian" speed="6.62" length="5.00" width="3.50" shape="7.50,91.75 4.98,92.11 3.19,93.19 3.00,93.50"/>
    </edge>
    <edge id=":l1_3" function="internal">
        <lane id=":l1_3_0" index="0" disallow="pedestrian" speed="8.22" length="10.83" width="3.50" shape="7.50,91.75 3.45,91.17 0.56,89.44 -1.17,86.55"/>
    </edge>
    <edge id=":l1_7" function="internal">
        <lane id=":l1_7_0" index="0" disallow="pedestrian" speed="6.62" length="4.27" width="3.50" shape="3.00,93.50 2.11,94.98 1.75,97.50"/>
    </edge>
    <edge id=":l1_8" function="internal">
        <lane id=":l1_8_0" index="0" disallow="pedestrian" speed="8.22" length="4.09" width="3.50" shape="-1.17,86.55 -1.75,82.50"/>
    </edge>
    <edge id=":l1_4" function="internal">
        <lane id=":l1_4_0" index="0" disallow="pedestrian" speed="6.62" length="5.00" width="3.50" shape="1.75,82.50 2.11,85.02 3.19,86.81 3.50,87.00"/>
    </edge>
    <edge id=":l1_5" function="internal">
        <lane id=":l1_5_0" index="0" disallow="pedestrian" speed="11.11" length="15.00" width="3.50" shape="1.75,82.50 1.75,97.50"/>
    </edge>
    <edge id=":l1_9" function="internal">
        <lane id=":l1_9_0" index="0" disallow="pedestrian" speed="6.62" length="4.27" width="3.50" shape="3.50,87.00 4.98,87.89 7.50,88.25"/>
    </edge>
    <edge id=":l1_c0" function="crossing" crossingEdges="l1_l2 l2_l1">
        <lane id=":l1_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="3.50,95.50 -3.50,95.50" outlineShape="3.50,97.50 -3.50,97.50 -3.50,93.50 7.50,93.50 6.28,93.61 5.28,93.94 4.50,94.50 3.94,95.28 3.61,96.28"/>
    </edge>
    <edge id=":l1_c1" function="crossing" crossingEdges="l1_x11 x11_l1">
        <lane id=":l1_c1_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="5.50,86.50 5.50,93.50" outlineShape="7.50,86.40 7.50,93.60 3.50,97.50 5.50,97.50 7.50,95.50 7.50,93.50 3.50,97.50 3.50,82.50 3.61,83.72 3.94,84.72 4.50,85.50 5.28,86.06 6.28,86.39"/>
    </edge>
    <edge id=":l1_c2" function="crossing" crossingEdges="l1_b1 b1_l1">
        <lane id=":l1_c2_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="-3.50,84.50 3.50,84.50" outlineShape="-3.50,82.50 3.50,82.50 7.50,86.50 7.50,84.50 5.50,82.50 3.50,82.50 7.50,86.50 -3.50,86.50"/>
    </edge>
    <edge id=":l1_w0" function="walkingarea">
        <lane id=":l1_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.42" width="4.00" shape="-3.50,86.50 -3.50,82.50 -5.50,82.50 -5.50,97.50 -3.50,97.50 -3.50,93.50"/>
    </edge>
    <edge id=":l1_w1" function="walkingarea">
        <lane id=":l1_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="3.50,97.50 5.50,97.50 7.50,95.50 7.50,93.50 6.28,93.61 5.28,93.94 4.50,94.50 3.94,95.28 3.61,96.28"/>
    </edge>
    <edge id=":l1_w2" function="walkingarea">
        <lane id=":l1_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="7.50,86.50 7.50,84.50 5.50,82.50 3.50,82.50 3.61,83.72 3.94,84.72 4.50,85.50 5.28,86.06 6.28,86.39"/>
    </edge>
    <edge id=":l2_0" function="internal">
        <lane id=":l2_0_0" index="0" disallow="pedestrian" speed="11.11" length="15.00" width="3.50" shape="-1.75,182.50 -1.75,167.50"/>
    </edge>
    <edge id=":l2_1" function="internal">
        <lane id=":l2_1_0" index="0" disallow="pedestrian" speed="8.22" length="4.50" width="3.50" shape="-1.75,182.50 -1.17,178.45 -0.96,178.10"/>
    </edge>
    <edge id=":l2_6" function="internal">
        <lane id=":l2_6_0" index="0" disallow="pedestrian" speed="8.22" length="10.42" width="3.50" shape="-0.96,178.10 0.56,175.56 3.45,173.83 7.50,173.25"/>
    </edge>
    <edge id=":l2_2" function="internal">
        <lane id=":l2_2_0" index="0" disallow="pedestrian" speed="6.62" length="9.27" width="3.50" shape="7.50,176.75 4.98,177.11 3.19,178.19 2.11,179.98 1.75,182.50"/>
    </edge>
    <edge id=":l2_3" function="internal">
        <lane id=":l2_3_0" index="0" disallow="pedestrian" speed="8.22" length="14.92" width="3.50" shape="7.50,176.75 3.45,176.17 0.56,174.44 -1.17,171.55 -1.75,167.50"/>
    </edge>
    <edge id=":l2_4" function="internal">
        <lane id=":l2_4_0" index="0" disallow="pedestrian" speed="6.62" length="5.00" width="3.50" shape="1.75,167.50 2.11,170.02 3.19,171.81 3.50,172.00"/>
    </edge>
    <edge id=":l2_5" function="internal">
        <lane id=":l2_5_0" index="0" disallow="pedestrian" speed="11.11" length="15.00" width="3.50" shape="1.75,167.50 1.75,182.50"/>
    </edge>
    <edge id=":l2_7" function="internal">
        <lane id=":l2_7_0" index="0" disallow="pedestrian" speed="6.62" length="4.27" width="3.50" shape="3.50,172.00 4.98,172.89 7.50,173.25"/>
    </edge>
    <edge id=":l2_c0" function="crossing" crossingEdges="l2_t1 t1_l2">
        <lane id=":l2_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="3.50,180.50 -3.50,180.50" outlineShape="3.50,182.50 -3.50,182.50 -3.50,178.50 7.50,178.50 6.28,178.61 5.28,178.94 4.50,179.50 3.94,180.28 3.61,181.28"/>
    </edge>
    <edge id=":l2_c1" function="crossing" crossingEdges="l2_x12 x12_l2">
        <lane id=":l2_c1_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="5.50,171.50 5.50,178.50" outlineShape="7.50,171.40 7.50,178.60 3.50,182.50 5.50,182.50 7.50,180.50 7.50,178.50 3.50,182.50 3.50,167.50 3.61,168.72 3.94,169.72 4.50,170.50 5.28,171.06 6.28,171.39"/>
    </edge>
    <edge id=":l2_c2" function="crossing" crossingEdges="l2_l1 l1_l2">
        <lane id=":l2_c2_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="-3.50,169.50 3.50,169.50" outlineShape="-3.50,167.50 3.50,167.50 7.50,171.50 7.50,169.50 5.50,167.50 3.50,167.50 7.50,171.50 -3.50,171.50"/>
    </edge>
    <edge id=":l2_w0" function="walkingarea">
        <lane id=":l2_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.42" width="4.00" shape="-3.50,171.50 -3.50,167.50 -5.50,167.50 -5.50,182.50 -3.50,182.50 -3.50,178.50"/>
    </edge>
    <edge id=":l2_w1" function="walkingarea">
        <lane id=":l2_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="3.50,182.50 5.50,182.50 7.50,180.50 7.50,178.50 6.28,178.61 5.28,178.94 4.50,179.50 3.94,180.28 3.61,181.28"/>
    </edge>
    <edge id=":l2_w2" function="walkingarea">
        <lane id=":l2_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="7.50,171.50 7.50,169.50 5.50,167.50 3.50,167.50 3.61,168.72 3.94,169.72 4.50,170.50 5.28,171.06 6.28,171.39"/>
    </edge>
    <edge id=":r1_0" function="internal">
        <lane id=":r1_0_0" index="0" disallow="pedestrian" speed="6.62" length="5.00" width="3.50" shape="298.25,97.50 297.89,94.98 296.81,93.19 296.50,93.00"/>
    </edge>
    <edge id=":r1_1" function="internal">
        <lane id=":r1_1_0" index="0" disallow="pedestrian" speed="11.11" length="15.00" width="3.50" shape="298.25,97.50 298.25,82.50"/>
    </edge>
    <edge id=":r1_6" function="internal">
        <lane id=":r1_6_0" index="0" disallow="pedestrian" speed="6.62" length="4.27" width="3.50" shape="296.50,93.00 295.02,92.11 292.50,91.75"/>
    </edge>
    <edge id=":r1_2" function="internal">
        <lane id=":r1_2_0" index="0" disallow="pedestrian" speed="11.11" length="15.00" width="3.50" shape="301.75,82.50 301.75,97.50"/>
    </edge>
    <edge id=":r1_3" function="internal">
        <lane id=":r1_3_0" index="0" disallow="pedestrian" speed="8.22" length="4.50" width="3.50" shape="301.75,82.50 301.17,86.55 300.96,86.90"/>
    </edge>
    <edge id=":r1_7" function="internal">
        <lane id=":r1_7_0" index="0" disallow="pedestrian" speed="8.22" length="10.42" width="3.50" shape="300.96,86.90 299.44,89.44 296.55,91.17 292.50,91.75"/>
    </edge>
    <edge id=":r1_4" function="internal">
        <lane id=":r1_4_0" index="0" disallow="pedestrian" speed="6.62" length="9.27" width="3.50" shape="292.50,88.25 295.02,87.89 296.81,86.81 297.89,85.02 298.25,82.50"/>
    </edge>
    <edge id=":r1_5" function="internal">
        <lane id=":r1_5_0" index="0" disallow="pedestrian" speed="8.22" length="14.92" width="3.50" shape="292.50,88.25 296.55,88.83 299.44,90.56 301.17,93.45 301.75,97.50"/>
    </edge>
    <edge id=":r1_c0" function="crossing" crossingEdges="r1_r2 r2_r1">
        <lane id=":r1_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="303.50,95.50 296.50,95.50" outlineShape="303.50,97.50 296.50,97.50 292.50,93.50 292.50,95.50 294.50,97.50 296.50,97.50 292.50,93.50 303.50,93.50"/>
    </edge>
    <edge id=":r1_c1" function="crossing" crossingEdges="r1_b1 b1_r1">
        <lane id=":r1_c1_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="296.50,84.50 303.50,84.50" outlineShape="296.50,82.50 303.50,82.50 303.50,86.50 292.50,86.50 293.72,86.39 294.72,86.06 295.50,85.50 296.06,84.72 296.39,83.72"/>
    </edge>
    <edge id=":r1_c2" function="crossing" crossingEdges="r1_x21 x21_r1">
        <lane id=":r1_c2_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="294.50,93.50 294.50,86.50" outlineShape="292.50,93.60 292.50,86.40 296.50,82.50 294.50,82.50 292.50,84.50 292.50,86.50 296.50,82.50 296.50,97.50 296.39,96.28 296.06,95.28 295.50,94.50 294.72,93.94 293.72,93.61"/>
    </edge>
    <edge id=":r1_w0" function="walkingarea">
        <lane id=":r1_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="292.50,93.50 292.50,95.50 294.50,97.50 296.50,97.50 296.39,96.28 296.06,95.28 295.50,94.50 294.72,93.94 293.72,93.61"/>
    </edge>
    <edge id=":r1_w1" function="walkingarea">
        <lane id=":r1_w1_0" index="0" allow="pedestrian" speed="2.78" length="9.42" width="4.00" shape="303.50,93.50 303.50,97.50 305.50,97.50 305.50,82.50 303.50,82.50 303.50,86.50"/>
    </edge>
    <edge id=":r1_w2" function="walkingarea">
        <lane id=":r1_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="296.50,82.50 294.50,82.50 292.50,84.50 292.50,86.50 293.72,86.39 294.72,86.06 295.50,85.50 296.06,84.72 296.39,83.72"/>
    </edge>
    <edge id=":r2_0" function="internal">
        <lane id=":r2_0_0" index="0" disallow="pedestrian" speed="6.62" length="5.00" width="3.50" shape="298.25,182.50 297.89,179.98 296.81,178.19 296.50,178.00"/>
    </edge>
    <edge id=":r2_1" function="internal">
        <lane id=":r2_1_0" index="0" disallow="pedestrian" speed="11.11" length="15.00" width="3.50" shape="298.25,182.50 298.25,167.50"/>
    </edge>
    <edge id=":r2_6" function="internal">
        <lane id=":r2_6_0" index="0" disallow="pedestrian" speed="6.62" length="4.27" width="3.50" shape="296.50,178.00 295.02,177.11 292.50,176.75"/>
    </edge>
    <edge id=":r2_2" function="internal">
        <lane id=":r2_2_0" index="0" disallow="pedestrian" speed="11.11" length="15.00" width="3.50" shape="301.75,167.50 301.75,182.50"/>
    </edge>
    <edge id=":r2_3" function="internal">
        <lane id=":r2_3_0" index="0" disallow="pedestrian" speed="8.22" length="4.50" width="3.50" shape="301.75,167.50 301.17,171.55 300.96,171.90"/>
    </edge>
    <edge id=":r2_7" function="internal">
        <lane id=":r2_7_0" index="0" disallow="pedestrian" speed="8.22" length="10.42" width="3.50" shape="300.96,171.90 299.44,174.44 296.55,176.17 292.50,176.75"/>
    </edge>
    <edge id=":r2_4" function="internal">
        <lane id=":r2_4_0" index="0" disallow="pedestrian" speed="6.62" length="5.00" width="3.50" shape="292.50,173.25 295.02,172.89 296.81,171.81 297.00,171.50"/>
    </edge>
    <edge id=":r2_5" function="internal">
        <lane id=":r2_5_0" index="0" disallow="pedestrian" speed="8.22" length="10.83" width="3.50" shape="292.50,173.25 296.55,173.83 299.44,175.56 301.17,178.45"/>
    </edge>
    <edge id=":r2_8" function="internal">
        <lane id=":r2_8_0" index="0" disallow="pedestrian" speed="6.62" length="4.27" width="3.50" shape="297.00,171.50 297.89,170.02 298.25,167.50"/>
    </edge>
    <edge id=":r2_9" function="internal">
        <lane id=":r2_9_0" index="0" disallow="pedestrian" speed="8.22" length="4.09" width="3.50" shape="301.17,178.45 301.75,182.50"/>
    </edge>
    <edge id=":r2_c0" function="crossing" crossingEdges="r2_t2 t2_r2">
        <lane id=":r2_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="303.50,180.50 296.50,180.50" outlineShape="303.50,182.50 296.50,182.50 292.50,178.50 292.50,180.50 294.50,182.50 296.50,182.50 292.50,178.50 303.50,178.50"/>
    </edge>
    <edge id=":r2_c1" function="crossing" crossingEdges="r2_r1 r1_r2">
        <lane id=":r2_c1_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="296.50,169.50 303.50,169.50" outlineShape="296.50,167.50 303.50,167.50 303.50,171.50 292.50,171.50 293.72,171.39 294.72,171.06 295.50,170.50 296.06,169.72 296.39,168.72"/>
    </edge>
    <edge id=":r2_c2" function="crossing" crossingEdges="r2_x22 x22_r2">
        <lane id=":r2_c2_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="294.50,178.50 294.50,171.50" outlineShape="292.50,178.60 292.50,171.40 296.50,167.50 294.50,167.50 292.50,169.50 292.50,171.50 296.50,167.50 296.50,182.50 296.39,181.28 296.06,180.28 295.50,179.50 294.72,178.94 293.72,178.61"/>
    </edge>
    <edge id=":r2_w0" function="walkingarea">
        <lane id=":r2_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="292.50,178.50 292.50,180.50 294.50,182.50 296.50,182.50 296.39,181.28 296.06,180.28 295.50,179.50 294.72,178.94 293.72,178.61"/>
    </edge>
    <edge id=":r2_w1" function="walkingarea">
        <lane id=":r2_w1_0" index="0" allow="pedestrian" speed="2.78" length="9.42" width="4.00" shape="303.50,178.50 303.50,182.50 305.50,182.50 305.50,167.50 303.50,167.50 303.50,171.50"/>
    </edge>
    <edge id=":r2_w2" function="walkingarea">
        <lane id=":r2_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="296.50,167.50 294.50,167.50 292.50,169.50 292.50,171.50 293.72,171.39 294.72,171.06 295.50,170.50 296.06,169.72 296.39,168.72"/>
    </edge>
    <edge id=":t1_0" function="internal">
        <lane id=":t1_0_0" index="0" disallow="pedestrian" speed="11.11" length="15.00" width="3.50" shape="107.50,261.75 92.50,261.75"/>
    </edge>
    <edge id=":t1_1" function="internal">
        <lane id=":t1_1_0" index="0" disallow="pedestrian" speed="8.22" length="4.50" width="3.50" shape="107.50,261.75 103.45,261.17 103.10,260.96"/>
    </edge>
    <edge id=":t1_6" function="internal">
        <lane id=":t1_6_0" index="0" disallow="pedestrian" speed="8.22" length="10.42" width="3.50" shape="103.10,260.96 100.56,259.44 98.83,256.55 98.25,252.50"/>
    </edge>
    <edge id=":t1_2" function="internal">
        <lane id=":t1_2_0" index="0" disallow="pedestrian" speed="6.62" length="9.27" width="3.50" shape="101.75,252.50 102.11,255.02 103.19,256.81 104.98,257.89 107.50,258.25"/>
    </edge>
    <edge id=":t1_3" function="internal">
        <lane id=":t1_3_0" index="0" disallow="pedestrian" speed="8.22" length="14.92" width="3.50" shape="101.75,252.50 101.17,256.55 99.44,259.44 96.55,261.17 92.50,261.75"/>
    </edge>
    <edge id=":t1_4" function="internal">
        <lane id=":t1_4_0" index="0" disallow="pedestrian" speed="6.62" length="5.00" width="3.50" shape="92.50,258.25 95.02,257.89 96.81,256.81 97.00,256.50"/>
    </edge>
    <edge id=":t1_5" function="internal">
        <lane id=":t1_5_0" index="0" disallow="pedestrian" speed="11.11" length="15.00" width="3.50" shape="92.50,258.25 107.50,258.25"/>
    </edge>
    <edge id=":t1_7" function="internal">
        <lane id=":t1_7_0" index="0" disallow="pedestrian" speed="6.62" length="4.27" width="3.50" shape="97.00,256.50 97.89,255.02 98.25,252.50"/>
    </edge>
    <edge id=":t1_c0" function="crossing" crossingEdges="t1_t2 t2_t1">
        <lane id=":t1_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="105.50,256.50 105.50,263.50" outlineShape="107.50,256.50 107.50,263.50 103.50,263.50 103.50,252.50 103.61,253.72 103.94,254.72 104.50,255.50 105.28,256.06 106.28,256.39"/>
    </edge>
    <edge id=":t1_c1" function="crossing" crossingEdges="t1_x12 x12_t1">
        <lane id=":t1_c1_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="96.50,254.50 103.50,254.50" outlineShape="96.40,252.50 103.60,252.50 107.50,256.50 107.50,254.50 105.50,252.50 103.50,252.50 107.50,256.50 92.50,256.50 93.72,256.39 94.72,256.06 95.50,255.50 96.06,254.72 96.39,253.72"/>
    </edge>
    <edge id=":t1_c2" function="crossing" crossingEdges="t1_l2 l2_t1">
        <lane id=":t1_c2_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="94.50,263.50 94.50,256.50" outlineShape="92.50,263.50 92.50,256.50 96.50,252.50 94.50,252.50 92.50,254.50 92.50,256.50 96.50,252.50 96.50,263.50"/>
    </edge>
    <edge id=":t1_w0" function="walkingarea">
        <lane id=":t1_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.42" width="4.00" shape="96.50,263.50 92.50,263.50 92.50,265.50 107.50,265.50 107.50,263.50 103.50,263.50"/>
    </edge>
    <edge id=":t1_w1" function="walkingarea">
        <lane id=":t1_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="107.50,256.50 107.50,254.50 105.50,252.50 103.50,252.50 103.61,253.72 103.94,254.72 104.50,255.50 105.28,256.06 106.28,256.39"/>
    </edge>
    <edge id=":t1_w2" function="walkingarea">
        <lane id=":t1_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="96.50,252.50 94.50,252.50 92.50,254.50 92.50,256.50 93.72,256.39 94.72,256.06 95.50,255.50 96.06,254.72 96.39,253.72"/>
    </edge>
    <edge id=":t2_0" function="internal">
        <lane id=":t2_0_0" index="0" disallow="pedestrian" speed="11.11" length="15.00" width="3.50" shape="207.50,261.75 192.50,261.75"/>
    </edge>
    <edge id=":t2_1" function="internal">
        <lane id=":t2_1_0" index="0" disallow="pedestrian" speed="8.22" length="4.50" width="3.50" shape="207.50,261.75 203.45,261.17 203.10,260.96"/>
    </edge>
    <edge id=":t2_6" function="internal">
        <lane id=":t2_6_0" index="0" disallow="pedestrian" speed="8.22" length="10.42" width="3.50" shape="203.10,260.96 200.56,259.44 198.83,256.55 198.25,252.50"/>
    </edge>
    <edge id=":t2_2" function="internal">
        <lane id=":t2_2_0" index="0" disallow="pedestrian" speed="6.62" length="5.00" width="3.50" shape="201.75,252.50 202.11,255.02 203.19,256.81 203.50,257.00"/>
    </edge>
    <edge id=":t2_3" function="internal">
        <lane id=":t2_3_0" index="0" disallow="pedestrian" speed="8.22" length="10.83" width="3.50" shape="201.75,252.50 201.17,256.55 199.44,259.44 196.55,261.17"/>
    </edge>
    <edge id=":t2_7" function="internal">
        <lane id=":t2_7_0" index="0" disallow="pedestrian" speed="6.62" length="4.27" width="3.50" shape="203.50,257.00 204.98,257.89 207.50,258.25"/>
    </edge>
    <edge id=":t2_8" function="internal">
        <lane id=":t2_8_0" index="0" disallow="pedestrian" speed="8.22" length="4.09" width="3.50" shape="196.55,261.17 192.50,261.75"/>
    </edge>
    <edge id=":t2_4" function="internal">
        <lane id=":t2_4_0" index="0" disallow="pedestrian" speed="6.62" length="5.00" width="3.50" shape="192.50,258.25 195.02,257.89 196.81,256.81 197.00,256.50"/>
    </edge>
    <edge id=":t2_5" function="internal">
        <lane id=":t2_5_0" index="0" disallow="pedestrian" speed="11.11" length="15.00" width="3.50" shape="192.50,258.25 207.50,258.25"/>
    </edge>
    <edge id=":t2_9" function="internal">
        <lane id=":t2_9_0" index="0" disallow="pedestrian" speed="6.62" length="4.27" width="3.50" shape="197.00,256.50 197.89,255.02 198.25,252.50"/>
    </edge>
    <edge id=":t2_c0" function="crossing" crossingEdges="t2_r2 r2_t2">
        <lane id=":t2_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="205.50,256.50 205.50,263.50" outlineShape="207.50,256.50 207.50,263.50 203.50,263.50 203.50,252.50 203.61,253.72 203.94,254.72 204.50,255.50 205.28,256.06 206.28,256.39"/>
    </edge>
    <edge id=":t2_c1" function="crossing" crossingEdges="t2_x22 x22_t2">
        <lane id=":t2_c1_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="196.50,254.50 203.50,254.50" outlineShape="196.40,252.50 203.60,252.50 207.50,256.50 207.50,254.50 205.50,252.50 203.50,252.50 207.50,256.50 192.50,256.50 193.72,256.39 194.72,256.06 195.50,255.50 196.06,254.72 196.39,253.72"/>
    </edge>
    <edge id=":t2_c2" function="crossing" crossingEdges="t2_t1 t1_t2">
        <lane id=":t2_c2_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="194.50,263.50 194.50,256.50" outlineShape="192.50,263.50 192.50,256.50 196.50,252.50 194.50,252.50 192.50,254.50 192.50,256.50 196.50,252.50 196.50,263.50"/>
    </edge>
    <edge id=":t2_w0" function="walkingarea">
        <lane id=":t2_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.42" width="4.00" shape="196.50,263.50 192.50,263.50 192.50,265.50 207.50,265.50 207.50,263.50 203.50,263.50"/>
    </edge>
    <edge id=":t2_w1" function="walkingarea">
        <lane id=":t2_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="207.50,256.50 207.50,254.50 205.50,252.50 203.50,252.50 203.61,253.72 203.94,254.72 204.50,255.50 205.28,256.06 206.28,256.39"/>
    </edge>
    <edge id=":t2_w2" function="walkingarea">
        <lane id=":t2_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="196.50,252.50 194.50,252.50 192.50,254.50 192.50,256.50 193.72,256.39 194.72,256.06 195.50,255.50 196.06,254.72 196.39,253.72"/>
    </edge>
    <edge id=":x11_0" function="internal">
        <lane id=":x11_0_0" index="0" disallow="pedestrian" speed="6.62" length="5.00" width="3.50" shape="98.25,97.50 97.89,94.98 96.81,93.19 96.50,93.00"/>
    </edge>
    <edge id=":x11_1" function="internal">
        <lane id=":x11_1_0" index="0" disallow="pedestrian" speed="11.11" length="15.00" width="3.50" shape="98.25,97.50 98.25,82.50"/>
    </edge>
    <edge id=":x11_2" function="internal">
        <lane id=":x11_2_0" index="0" disallow="pedestrian" speed="8.01" length="4.50" width="3.50" shape="98.25,97.50 99.08,94.22 99.74,93.31"/>
    </edge>
    <edge id=":x11_12" function="internal">
        <lane id=":x11_12_0" index="0" disallow="pedestrian" speed="6.62" length="4.27" width="3.50" shape="96.50,93.00 95.02,92.11 92.50,91.75"/>
    </edge>
    <edge id=":x11_13" function="internal">
        <lane id=":x11_13_0" index="0" disallow="pedestrian" speed="8.01" length="9.63" width="3.50" shape="99.74,93.31 101.24,91.24 104.22,89.08 107.50,88.25"/>
    </edge>
    <edge id=":x11_3" function="internal">
        <lane id=":x11_3_0" index="0" disallow="pedestrian" speed="6.62" length="5.00" width="3.50" shape="107.50,91.75 104.98,92.11 103.19,93.19 103.00,93.50"/>
    </edge>
    <edge id=":x11_4" function="internal">
        <lane id=":x11_4_0" index="0" disallow="pedestrian" speed="11.11" length="15.00" width="3.50" shape="107.50,91.75 92.50,91.75"/>
    </edge>
    <edge id=":x11_5" function="internal">
        <lane id=":x11_5_0" index="0" disallow="pedestrian" speed="8.01" length="4.50" width="3.50" shape="107.50,91.75 104.22,90.92 103.31,90.26"/>
    </edge>
    <edge id=":x11_14" function="internal">
        <lane id=":x11_14_0" index="0" disallow="pedestrian" speed="6.62" length="4.27" width="3.50" shape="103.00,93.50 102.11,94.98 101.75,97.50"/>
    </edge>
    <edge id=":x11_15" function="internal">
        <lane id=":x11_15_0" index="0" disallow="pedestrian" speed="8.01" length="9.63" width="3.50" shape="103.31,90.26 101.24,88.76 99.08,85.78 98.25,82.50"/>
    </edge>
    <edge id=":x11_6" function="internal">
        <lane id=":x11_6_0" index="0" disallow="pedestrian" speed="6.62" length="5.00" width="3.50" shape="101.75,82.50 102.11,85.02 103.19,86.81 103.50,87.00"/>
    </edge>
    <edge id=":x11_7" function="internal">
        <lane id=":x11_7_0" index="0" disallow="pedestrian" speed="11.11" length="15.00" width="3.50" shape="101.75,82.50 101.75,97.50"/>
    </edge>
    <edge id=":x11_8" function="internal">
        <lane id=":x11_8_0" index="0" disallow="pedestrian" speed="8.01" length="4.50" width="3.50" shape="101.75,82.50 100.92,85.78 100.26,86.69"/>
    </edge>
    <edge id=":x11_16" function="internal">
        <lane id=":x11_16_0" index="0" disallow="pedestrian" speed="6.62" length="4.27" width="3.50" shape="103.50,87.00 104.98,87.89 107.50,88.25"/>
    </edge>
    <edge id=":x11_17" function="internal">
        <lane id=":x11_17_0" index="0" disallow="pedestrian" speed="8.01" length="9.63" width="3.50" shape="100.26,86.69 98.76,88.76 95.78,90.92 92.50,91.75"/>
    </edge>
    <edge id=":x11_9" function="internal">
        <lane id=":x11_9_0" index="0" disallow="pedestrian" speed="6.62" length="5.00" width="3.50" shape="92.50,88.25 95.02,87.89 96.81,86.81 97.00,86.50"/>
    </edge>
    <edge id=":x11_10" function="internal">
        <lane id=":x11_10_0" index="0" disallow="pedestrian" speed="11.11" length="15.00" width="3.50" shape="92.50,88.25 107.50,88.25"/>
    </edge>
    <edge id=":x11_11" function="internal">
        <lane id=":x11_11_0" index="0" disallow="pedestrian" speed="8.01" length="4.50" width="3.50" shape="92.50,88.25 95.78,89.08 96.69,89.74"/>
    </edge>
    <edge id=":x11_18" function="internal">
        <lane id=":x11_18_0" index="0" disallow="pedestrian" speed="6.62" length="4.27" width="3.50" shape="97.00,86.50 97.89,85.02 98.25,82.50"/>
    </edge>
    <edge id=":x11_19" function="internal">
        <lane id=":x11_19_0" index="0" disallow="pedestrian" speed="8.01" length="9.63" width="3.50" shape="96.69,89.74 98.76,91.24 100.92,94.22 101.75,97.50"/>
    </edge>
    <edge id=":x11_c0" function="crossing" crossingEdges="x11_x12 x12_x11">
        <lane id=":x11_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="103.50,95.50 96.50,95.50" outlineShape="103.60,97.50 96.40,97.50 92.50,93.50 92.50,95.50 94.50,97.50 96.50,97.50 92.50,93.50 107.50,93.50 106.28,93.61 105.28,93.94 104.50,94.50 103.94,95.28 103.61,96.28"/>
    </edge>
    <edge id=":x11_c1" function="crossing" crossingEdges="x11_x21 x21_x11">
        <lane id=":x11_c1_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="105.50,86.50 105.50,93.50" outlineShape="107.50,86.40 107.50,93.60 103.50,97.50 105.50,97.50 107.50,95.50 107.50,93.50 103.50,97.50 103.50,82.50 103.61,83.72 103.94,84.72 104.50,85.50 105.28,86.06 106.28,86.39"/>
    </edge>
    <edge id=":x11_c2" function="crossing" crossingEdges="x11_b1 b1_x11">
        <lane id=":x11_c2_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="96.50,84.50 103.50,84.50" outlineShape="96.40,82.50 103.60,82.50 107.50,86.50 107.50,84.50 105.50,82.50 103.50,82.50 107.50,86.50 92.50,86.50 93.72,86.39 94.72,86.06 95.50,85.50 96.06,84.72 96.39,83.72"/>
    </edge>
    <edge id=":x11_c3" function="crossing" crossingEdges="x11_l1 l1_x11">
        <lane id=":x11_c3_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="94.50,93.50 94.50,86.50" outlineShape="92.50,93.60 92.50,86.40 96.50,82.50 94.50,82.50 92.50,84.50 92.50,86.50 96.50,82.50 96.50,97.50 96.39,96.28 96.06,95.28 95.50,94.50 94.72,93.94 93.72,93.61"/>
    </edge>
    <edge id=":x11_w0" function="walkingarea">
        <lane id=":x11_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="92.50,93.50 92.50,95.50 94.50,97.50 96.50,97.50 96.39,96.28 96.06,95.28 95.50,94.50 94.72,93.94 93.72,93.61"/>
    </edge>
    <edge id=":x11_w1" function="walkingarea">
        <lane id=":x11_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="103.50,97.50 105.50,97.50 107.50,95.50 107.50,93.50 106.28,93.61 105.28,93.94 104.50,94.50 103.94,95.28 103.61,96.28"/>
    </edge>
    <edge id=":x11_w2" function="walkingarea">
        <lane id=":x11_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="107.50,86.50 107.50,84.50 105.50,82.50 103.50,82.50 103.61,83.72 103.94,84.72 104.50,85.50 105.28,86.06 106.28,86.39"/>
    </edge>
    <edge id=":x11_w3" function="walkingarea">
        <lane id=":x11_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="96.50,82.50 94.50,82.50 92.50,84.50 92.50,86.50 93.72,86.39 94.72,86.06 95.50,85.50 96.06,84.72 96.39,83.72"/>
    </edge>
    <edge id=":x12_0" function="internal">
        <lane id=":x12_0_0" index="0" disallow="pedestrian" speed="6.62" length="5.00" width="3.50" shape="98.25,182.50 97.89,179.98 96.81,178.19 96.50,178.00"/>
    </edge>
    <edge id=":x12_1" function="internal">
        <lane id=":x12_1_0" index="0" disallow="pedestrian" speed="11.11" length="15.00" width="3.50" shape="98.25,182.50 98.25,167.50"/>
    </edge>
    <edge id=":x12_2" function="internal">
        <lane id=":x12_2_0" index="0" disallow="pedestrian" speed="8.01" length="4.50" width="3.50" shape="98.25,182.50 99.08,179.22 99.74,178.31"/>
    </edge>
    <edge id=":x12_12" function="internal">
        <lane id=":x12_12_0" index="0" disallow="pedestrian" speed="6.62" length="4.27" width="3.50" shape="96.50,178.00 95.02,177.11 92.50,176.75"/>
    </edge>
    <edge id=":x12_13" function="internal">
        <lane id=":x12_13_0" index="0" disallow="pedestrian" speed="8.01" length="9.63" width="3.50" shape="99.74,178.31 101.24,176.24 104.22,174.08 107.50,173.25"/>
    </edge>
    <edge id=":x12_3" function="internal">
        <lane id=":x12_3_0" index="0" disallow="pedestrian" speed="6.62" length="5.00" width="3.50" shape="107.50,176.75 104.98,177.11 103.19,178.19 103.00,178.50"/>
    </edge>
    <edge id=":x12_4" function="internal">
        <lane id=":x12_4_0" index="0" disallow="pedestrian" speed="11.11" length="15.00" width="3.50" shape="107.50,176.75 92.50,176.75"/>
    </edge>
    <edge id=":x12_5" function="internal">
        <lane id=":x12_5_0" index="0" disallow="pedestrian" speed="8.01" length="4.50" width="3.50" shape="107.50,176.75 104.22,175.92 103.31,175.26"/>
    </edge>
    <edge id=":x12_14" function="internal">
        <lane id=":x12_14_0" index="0" disallow="pedestrian" speed="6.62" length="4.27" width="3.50" shape="103.00,178.50 102.11,179.98 101.75,182.50"/>
    </edge>
    <edge id=":x12_15" function="internal">
        <lane id=":x12_15_0" index="0" disallow="pedestrian" speed="8.01" length="9.63" width="3.50" shape="103.31,175.26 101.24,173.76 99.08,170.78 98.25,167.50"/>
    </edge>
    <edge id=":x12_6" function="internal">
        <lane id=":x12_6_0" index="0" disallow="pedestrian" speed="6.62" length="5.00" width="3.50" shape="101.75,167.50 102.11,170.02 103.19,171.81 103.50,172.00"/>
    </edge>
    <edge id=":x12_7" function="internal">
        <lane id=":x12_7_0" index="0" disallow="pedestrian" speed="11.11" length="15.00" width="3.50" shape="101.75,167.50 101.75,182.50"/>
    </edge>
    <edge id=":x12_8" function="internal">
        <lane id=":x12_8_0" index="0" disallow="pedestrian" speed="8.01" length="4.50" width="3.50" shape="101.75,167.50 100.92,170.78 100.26,171.69"/>
    </edge>
    <edge id=":x12_16" function="internal">
        <lane id=":x12_16_0" index="0" disallow="pedestrian" speed="6.62" length="4.27" width="3.50" shape="103.50,172.00 104.98,172.89 107.50,173.25"/>
    </edge>
    <edge id=":x12_17" function="internal">
        <lane id=":x12_17_0" index="0" disallow="pedestrian" speed="8.01" length="9.63" width="3.50" shape="100.26,171.69 98.76,173.76 95.78,175.92 92.50,176.75"/>
    </edge>
    <edge id=":x12_9" function="internal">
        <lane id=":x12_9_0" index="0" disallow="pedestrian" speed="6.62" length="5.00" width="3.50" shape="92.50,173.25 95.02,172.89 96.81,171.81 97.00,171.50"/>
    </edge>
    <edge id=":x12_10" function="internal">
        <lane id=":x12_10_0" index="0" disallow="pedestrian" speed="11.11" length="15.00" width="3.50" shape="92.50,173.25 107.50,173.25"/>
    </edge>
    <edge id=":x12_11" function="internal">
        <lane id=":x12_11_0" index="0" disallow="pedestrian" speed="8.01" length="4.50" width="3.50" shape="92.50,173.25 95.78,174.08 96.69,174.74"/>
    </edge>
    <edge id=":x12_18" function="internal">
        <lane id=":x12_18_0" index="0" disallow="pedestrian" speed="6.62" length="4.27" width="3.50" shape="97.00,171.50 97.89,170.02 98.25,167.50"/>
    </edge>
    <edge id=":x12_19" function="internal">
        <lane id=":x12_19_0" index="0" disallow="pedestrian" speed="8.01" length="9.63" width="3.50" shape="96.69,174.74 98.76,176.24 100.92,179.22 101.75,182.50"/>
    </edge>
    <edge id=":x12_c0" function="crossing" crossingEdges="x12_t1 t1_x12">
        <lane id=":x12_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="103.50,180.50 96.50,180.50" outlineShape="103.60,182.50 96.40,182.50 92.50,178.50 92.50,180.50 94.50,182.50 96.50,182.50 92.50,178.50 107.50,178.50 106.28,178.61 105.28,178.94 104.50,179.50 103.94,180.28 103.61,181.28"/>
    </edge>
    <edge id=":x12_c1" function="crossing" crossingEdges="x12_x22 x22_x12">
        <lane id=":x12_c1_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="105.50,171.50 105.50,178.50" outlineShape="107.50,171.40 107.50,178.60 103.50,182.50 105.50,182.50 107.50,180.50 107.50,178.50 103.50,182.50 103.50,167.50 103.61,168.72 103.94,169.72 104.50,170.50 105.28,171.06 106.28,171.39"/>
    </edge>
    <edge id=":x12_c2" function="crossing" crossingEdges="x12_x11 x11_x12">
        <lane id=":x12_c2_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="96.50,169.50 103.50,169.50" outlineShape="96.40,167.50 103.60,167.50 107.50,171.50 107.50,169.50 105.50,167.50 103.50,167.50 107.50,171.50 92.50,171.50 93.72,171.39 94.72,171.06 95.50,170.50 96.06,169.72 96.39,168.72"/>
    </edge>
    <edge id=":x12_c3" function="crossing" crossingEdges="x12_l2 l2_x12">
        <lane id=":x12_c3_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="94.50,178.50 94.50,171.50" outlineShape="92.50,178.60 92.50,171.40 96.50,167.50 94.50,167.50 92.50,169.50 92.50,171.50 96.50,167.50 96.50,182.50 96.39,181.28 96.06,180.28 95.50,179.50 94.72,178.94 93.72,178.61"/>
    </edge>
    <edge id=":x12_w0" function="walkingarea">
        <lane id=":x12_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="92.50,178.50 92.50,180.50 94.50,182.50 96.50,182.50 96.39,181.28 96.06,180.28 95.50,179.50 94.72,178.94 93.72,178.61"/>
    </edge>
    <edge id=":x12_w1" function="walkingarea">
        <lane id=":x12_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="103.50,182.50 105.50,182.50 107.50,180.50 107.50,178.50 106.28,178.61 105.28,178.94 104.50,179.50 103.94,180.28 103.61,181.28"/>
    </edge>
    <edge id=":x12_w2" function="walkingarea">
        <lane id=":x12_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="107.50,171.50 107.50,169.50 105.50,167.50 103.50,167.50 103.61,168.72 103.94,169.72 104.50,170.50 105.28,171.06 106.28,171.39"/>
    </edge>
    <edge id=":x12_w3" function="walkingarea">
        <lane id=":x12_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="96.50,167.50 94.50,167.50 92.50,169.50 92.50,171.50 93.72,171.39 94.72,171.06 95.50,170.50 96.06,169.72 96.39,168.72"/>
    </edge>
    <edge id=":x21_0" function="internal">
        <lane id=":x21_0_0" index="0" disallow="pedestrian" speed="6.62" length="9.27" width="3.50" shape="198.25,97.50 197.89,94.98 196.81,93.19 195.02,92.11 192.50,91.75"/>
    </edge>
    <edge id=":x21_1" function="internal">
        <lane id=":x21_1_0" index="0" disallow="pedestrian" speed="8.22" length="14.92" width="3.50" shape="198.25,97.50 198.83,93.45 200.56,90.56 203.45,88.83 207.50,88.25"/>
    </edge>
    <edge id=":x21_2" function="internal">
        <lane id=":x21_2_0" index="0" disallow="pedestrian" speed="6.62" length="5.00" width="3.50" shape="207.50,91.75 204.98,92.11 203.19,93.19 203.00,93.50"/>
    </edge>
    <edge id=":x21_3" function="internal">
        <lane id=":x21_3_0" index="0" disallow="pedestrian" speed="11.11" length="15.00" width="3.50" shape="207.50,91.75 192.50,91.75"/>
    </edge>
    <edge id=":x21_6" function="internal">
        <lane id=":x21_6_0" index="0" disallow="pedestrian" speed="6.62" length="4.27" width="3.50" shape="203.00,93.50 202.11,94.98 201.75,97.50"/>
    </edge>
    <edge id=":x21_4" function="internal">
        <lane id=":x21_4_0" index="0" disallow="pedestrian" speed="11.11" length="15.00" width="3.50" shape="192.50,88.25 207.50,88.25"/>
    </edge>
    <edge id=":x21_5" function="internal">
        <lane id=":x21_5_0" index="0" disallow="pedestrian" speed="8.22" length="4.50" width="3.50" shape="192.50,88.25 196.55,88.83 196.90,89.04"/>
    </edge>
    <edge id=":x21_7" function="internal">
        <lane id=":x21_7_0" index="0" disallow="pedestrian" speed="8.22" length="10.42" width="3.50" shape="196.90,89.04 199.44,90.56 201.17,93.45 201.75,97.50"/>
    </edge>
    <edge id=":x21_c0" function="crossing" crossingEdges="x21_x22 x22_x21">
        <lane id=":x21_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="203.50,95.50 196.50,95.50" outlineShape="203.60,97.50 196.40,97.50 192.50,93.50 192.50,95.50 194.50,97.50 196.50,97.50 192.50,93.50 207.50,93.50 206.28,93.61 205.28,93.94 204.50,94.50 203.94,95.28 203.61,96.28"/>
    </edge>
    <edge id=":x21_c1" function="crossing" crossingEdges="x21_r1 r1_x21">
        <lane id=":x21_c1_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="205.50,86.50 205.50,93.50" outlineShape="207.50,86.40 207.50,93.60 203.50,97.50 205.50,97.50 207.50,95.50 207.50,93.50 203.50,97.50 203.50,86.50"/>
    </edge>
    <edge id=":x21_c2" function="crossing" crossingEdges="x21_x11 x11_x21">
        <lane id=":x21_c2_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="194.50,93.50 194.50,86.50" outlineShape="192.50,93.60 192.50,86.40 196.50,86.50 196.50,97.50 196.39,96.28 196.06,95.28 195.50,94.50 194.72,93.94 193.72,93.61"/>
    </edge>
    <edge id=":x21_w0" function="walkingarea">
        <lane id=":x21_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="192.50,93.50 192.50,95.50 194.50,97.50 196.50,97.50 196.39,96.28 196.06,95.28 195.50,94.50 194.72,93.94 193.72,93.61"/>
    </edge>
    <edge id=":x21_w1" function="walkingarea">
        <lane id=":x21_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="203.50,97.50 205.50,97.50 207.50,95.50 207.50,93.50 206.28,93.61 205.28,93.94 204.50,94.50 203.94,95.28 203.61,96.28"/>
    </edge>
    <edge id=":x21_w2" function="walkingarea">
        <lane id=":x21_w2_0" index="0" allow="pedestrian" speed="2.78" length="9.42" width="4.00" shape="203.50,86.50 207.50,86.50 207.50,84.50 192.50,84.50 192.50,86.50 196.50,86.50"/>
    </edge>
    <edge id=":x22_0" function="internal">
        <lane id=":x22_0_0" index="0" disallow="pedestrian" speed="6.62" length="9.27" width="3.50" shape="198.25,182.50 197.89,179.98 196.81,178.19 195.02,177.11 192.50,176.75"/>
    </edge>
    <edge id=":x22_1" function="internal">
        <lane id=":x22_1_0" index="0" disallow="pedestrian" speed="11.11" length="15.00" width="3.50" shape="198.25,182.50 198.25,167.50"/>
    </edge>
    <edge id=":x22_2" function="internal">
        <lane id=":x22_2_0" index="0" disallow="pedestrian" speed="8.01" length="14.13" width="3.50" shape="198.25,182.50 199.08,179.22 201.24,176.24 204.22,174.08 207.50,173.25"/>
    </edge>
    <edge id=":x22_3" function="internal">
        <lane id=":x22_3_0" index="0" disallow="pedestrian" speed="6.62" length="9.27" width="3.50" shape="207.50,176.75 204.98,177.11 203.19,178.19 202.11,179.98 201.75,182.50"/>
    </edge>
    <edge id=":x22_4" function="internal">
        <lane id=":x22_4_0" index="0" disallow="pedestrian" speed="11.11" length="15.00" width="3.50" shape="207.50,176.75 192.50,176.75"/>
    </edge>
    <edge id=":x22_5" function="internal">
        <lane id=":x22_5_0" index="0" disallow="pedestrian" speed="8.01" length="14.13" width="3.50" shape="207.50,176.75 204.22,175.92 201.24,173.76 199.08,170.78 198.25,167.50"/>
    </edge>
    <edge id=":x22_6" function="internal">
        <lane id=":x22_6_0" index="0" disallow="pedestrian" speed="6.62" length="9.27" width="3.50" shape="201.75,167.50 202.11,170.02 203.19,171.81 204.98,172.89 207.50,173.25"/>
    </edge>
    <edge id=":x22_7" function="internal">
        <lane id=":x22_7_0" index="0" disallow="pedestrian" speed="11.11" length="15.00" width="3.50" shape="201.75,167.50 201.75,182.50"/>
    </edge>
    <edge id=":x22_8" function="internal">
        <lane id=":x22_8_0" index="0" disallow="pedestrian" speed="8.01" length="14.13" width="3.50" shape="201.75,167.50 200.92,170.78 198.76,173.76 195.78,175.92 192.50,176.75"/>
    </edge>
    <edge id=":x22_9" function="internal">
        <lane id=":x22_9_0" index="0" disallow="pedestrian" speed="6.62" length="9.27" width="3.50" shape="192.50,173.25 195.02,172.89 196.81,171.81 197.89,170.02 198.25,167.50"/>
    </edge>
    <edge id=":x22_10" function="internal">
        <lane id=":x22_10_0" index="0" disallow="pedestrian" speed="11.11" length="15.00" width="3.50" shape="192.50,173.25 207.50,173.25"/>
    </edge>
    <edge id=":x22_11" function="internal">
        <lane id=":x22_11_0" index="0" disallow="pedestrian" speed="8.01" length="14.13" width="3.50" shape="192.50,173.25 195.78,174.08 198.76,176.24 200.92,179.22 201.75,182.50"/>
    </edge>
    <edge id=":x22_c0" function="crossing" crossingEdges="x22_t2 t2_x22">
        <lane id=":x22_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="203.50,180.50 196.50,180.50" outlineShape="203.60,182.50 196.40,182.50 192.50,178.50 192.50,180.50 194.50,182.50 196.50,182.50 192.50,178.50 207.50,178.50 206.28,178.61 205.28,178.94 204.50,179.50 203.94,180.28 203.61,181.28"/>
    </edge>
    <edge id=":x22_c1" function="crossing" crossingEdges="x22_r2 r2_x22">
        <lane id=":x22_c1_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="205.50,171.50 205.50,178.50" outlineShape="207.50,171.40 207.50,178.60 203.50,182.50 205.50,182.50 207.50,180.50 207.50,178.50 203.50,182.50 203.50,167.50 203.61,168.72 203.94,169.72 204.50,170.50 205.28,171.06 206.28,171.39"/>
    </edge>
    <edge id=":x22_c2" function="crossing" crossingEdges="x22_x21 x21_x22">
        <lane id=":x22_c2_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="196.50,169.50 203.50,169.50" outlineShape="196.40,167.50 203.60,167.50 207.50,171.50 207.50,169.50 205.50,167.50 203.50,167.50 207.50,171.50 192.50,171.50 193.72,171.39 194.72,171.06 195.50,170.50 196.06,169.72 196.39,168.72"/>
    </edge>
    <edge id=":x22_c3" function="crossing" crossingEdges="x22_x12 x12_x22">
        <lane id=":x22_c3_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="194.50,178.50 194.50,171.50" outlineShape="192.50,178.60 192.50,171.40 196.50,167.50 194.50,167.50 192.50,169.50 192.50,171.50 196.50,167.50 196.50,182.50 196.39,181.28 196.06,180.28 195.50,179.50 194.72,178.94 193.72,178.61"/>
    </edge>
    <edge id=":x22_w0" function="walkingarea">
        <lane id=":x22_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="192.50,178.50 192.50,180.50 194.50,182.50 196.50,182.50 196.39,181.28 196.06,180.28 195.50,179.50 194.72,178.94 193.72,178.61"/>
    </edge>
    <edge id=":x22_w1" function="walkingarea">
        <lane id=":x22_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="203.50,182.50 205.50,182.50 207.50,180.50 207.50,178.50 206.28,178.61 205.28,178.94 204.50,179.50 203.94,180.28 203.61,181.28"/>
    </edge>
    <edge id=":x22_w2" function="walkingarea">
        <lane id=":x22_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="207.50,171.50 207.50,169.50 205.50,167.50 203.50,167.50 203.61,168.72 203.94,169.72 204.50,170.50 205.28,171.06 206.28,171.39"/>
    </edge>
    <edge id=":x22_w3" function="walkingarea">
        <lane id=":x22_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="196.50,167.50 194.50,167.50 192.50,169.50 192.50,171.50 193.72,171.39 194.72,171.06 195.50,170.50 196.06,169.72 196.39,168.72"/>
    </edge>

    <edge id="b1_l1" from="b1" to="l1" priority="3" shape="100.00,0.00 15.00,0.00 12.40,0.23 9.87,0.90 7.50,2.01 5.36,3.51 3.51,5.36 2.01,7.50 0.90,9.87 0.23,12.40 0.00,15.00 0.00,90.00">
        <lane id="b1_l1_0" index="0" allow="pedestrian" speed="11.11" length="163.61" width="2.00" shape="92.50,4.50 15.20,4.50 13.18,4.68 11.41,5.15 9.76,5.92 8.26,6.97 6.97,8.26 5.92,9.76 5.15,11.41 4.68,13.18 4.50,15.20 4.50,82.50"/>
        <lane id="b1_l1_1" index="1" disallow="pedestrian" speed="11.11" length="163.61" width="3.50" shape="92.50,1.75 15.08,1.75 12.70,1.96 10.47,2.55 8.38,3.53 6.49,4.86 4.86,6.49 3.53,8.38 2.55,10.47 1.96,12.70 1.75,15.08 1.75,82.50"/>
    </edge>
    <edge id="b1_r1" from="b1" to="r1" priority="3" shape="100.00,0.00 285.00,0.00 287.60,0.23 290.13,0.90 292.50,2.01 294.64,3.51 296.49,5.36 297.99,7.50 299.10,9.87 299.77,12.40 300.00,15.00 300.00,90.00">
        <lane id="b1_r1_0" index="0" allow="pedestrian" speed="11.11" length="273.45" width="2.00" shape="107.50,-4.50 285.20,-4.50 288.38,-4.22 291.67,-3.35 294.76,-1.90 297.54,0.05 299.95,2.46 301.90,5.24 303.35,8.33 304.22,11.62 304.50,14.80 304.50,82.50"/>
        <lane id="b1_r1_1" index="1" disallow="pedestrian" speed="11.11" length="273.45" width="3.50" shape="107.50,-1.75 285.08,-1.75 287.90,-1.50 290.73,-0.75 293.38,0.49 295.77,2.16 297.84,4.23 299.51,6.62 300.75,9.27 301.50,12.10 301.75,14.92 301.75,82.50"/>
    </edge>
    <edge id="b1_x11" from="b1" to="x11" priority="2">
        <lane id="b1_x11_0" index="0" allow="pedestrian" speed="11.11" length="75.00" width="2.00" shape="104.50,7.50 104.50,82.50"/>
        <lane id="b1_x11_1" index="1" disallow="pedestrian" speed="11.11" length="75.00" width="3.50" shape="101.75,7.50 101.75,82.50"/>
    </edge>
    <edge id="l1_b1" from="l1" to="b1" priority="3" shape="0.00,90.00 0.00,15.00 0.23,12.40 0.90,9.87 2.01,7.50 3.51,5.36 5.36,3.51 7.50,2.01 9.87,0.90 12.40,0.23 15.00,0.00 100.00,0.00">
        <lane id="l1_b1_0" index="0" allow="pedestrian" speed="11.11" length="173.45" width="2.00" shape="-4.50,82.50 -4.50,14.80 -4.22,11.62 -3.35,8.33 -1.90,5.24 0.05,2.46 2.46,0.05 5.24,-1.90 8.33,-3.35 11.62,-4.22 14.80,-4.50 92.50,-4.50"/>
        <lane id="l1_b1_1" index="1" disallow="pedestrian" speed="11.11" length="173.45" width="3.50" shape="-1.75,82.50 -1.75,14.92 -1.50,12.10 -0.75,9.27 0.49,6.62 2.16,4.23 4.23,2.16 6.62,0.49 9.27,-0.75 12.10,-1.50 14.92,-1.75 92.50,-1.75"/>
    </edge>
    <edge id="l1_l2" from="l1" to="l2" priority="3">
        <lane id="l1_l2_0" index="0" allow="pedestrian" speed="11.11" length="70.00" width="2.00" shape="4.50,97.50 4.50,167.50"/>
        <lane id="l1_l2_1" index="1" disallow="pedestrian" speed="11.11" length="70.00" width="3.50" shape="1.75,97.50 1.75,167.50"/>
    </edge>
    <edge id="l1_x11" from="l1" to="x11" priority="2">
        <lane id="l1_x11_0" index="0" allow="pedestrian" speed="11.11" length="85.00" width="2.00" shape="7.50,85.50 92.50,85.50"/>
        <lane id="l1_x11_1" index="1" disallow="pedestrian" speed="11.11" length="85.00" width="3.50" shape="7.50,88.25 92.50,88.25"/>
    </edge>
    <edge id="l2_l1" from="l2" to="l1" priority="3">
        <lane id="l2_l1_0" index="0" allow="pedestrian" speed="11.11" length="70.00" width="2.00" shape="-4.50,167.50 -4.50,97.50"/>
        <lane id="l2_l1_1" index="1" disallow="pedestrian" speed="11.11" length="70.00" width="3.50" shape="-1.75,167.50 -1.75,97.50"/>
    </edge>
    <edge id="l2_t1" from="l2" to="t1" priority="3" shape="0.00,175.00 0.00,245.00 0.23,247.60 0.90,250.13 2.01,252.50 3.51,254.64 5.36,256.49 7.50,257.99 9.87,259.10 12.40,259.77 15.00,260.00 100.00,260.00">
        <lane id="l2_t1_0" index="0" allow="pedestrian" speed="11.11" length="158.61" width="2.00" shape="4.50,182.50 4.50,244.80 4.68,246.82 5.15,248.59 5.92,250.24 6.97,251.74 8.26,253.03 9.76,254.08 11.41,254.85 13.18,255.32 15.20,255.50 92.50,255.50"/>
        <lane id="l2_t1_1" index="1" disallow="pedestrian" speed="11.11" length="158.61" width="3.50" shape="1.75,182.50 1.75,244.92 1.96,247.30 2.55,249.53 3.53,251.62 4.86,253.51 6.49,255.14 8.38,256.47 10.47,257.45 12.70,258.04 15.08,258.25 92.50,258.25"/>
    </edge>
    <edge id="l2_x12" from="l2" to="x12" priority="1">
        <lane id="l2_x12_0" index="0" allow="pedestrian" speed="11.11" length="85.00" width="2.00" shape="7.50,170.50 92.50,170.50"/>
        <lane id="l2_x12_1" index="1" disallow="pedestrian" speed="11.11" length="85.00" width="3.50" shape="7.50,173.25 92.50,173.25"/>
    </edge>
    <edge id="r1_b1" from="r1" to="b1" priority="3" shape="300.00,90.00 300.00,15.00 299.77,12.40 299.10,9.87 297.99,7.50 296.49,5.36 294.64,3.51 292.50,2.01 290.13,0.90 287.60,0.23 285.00,0.00 100.00,0.00">
        <lane id="r1_b1_0" index="0" allow="pedestrian" speed="11.11" length="263.61" width="2.00" shape="295.50,82.50 295.50,15.20 295.32,13.18 294.85,11.41 294.08,9.76 293.03,8.26 291.74,6.97 290.24,5.92 288.59,5.15 286.82,4.68 284.80,4.50 107.50,4.50"/>
        <lane id="r1_b1_1" index="1" disallow="pedestrian" speed="11.11" length="263.61" width="3.50" shape="298.25,82.50 298.25,15.08 298.04,12.70 297.45,10.47 296.47,8.38 295.14,6.49 293.51,4.86 291.62,3.53 289.53,2.55 287.30,1.96 284.92,1.75 107.50,1.75"/>
    </edge>
    <edge id="r1_r2" from="r1" to="r2" priority="3">
        <lane id="r1_r2_0" index="0" allow="pedestrian" speed="11.11" length="70.00" width="2.00" shape="304.50,97.50 304.50,167.50"/>
        <lane id="r1_r2_1" index="1" disallow="pedestrian" speed="11.11" length="70.00" width="3.50" shape="301.75,97.50 301.75,167.50"/>
    </edge>
    <edge id="r1_x21" from="r1" to="x21" priority="2">
        <lane id="r1_x21_0" index="0" allow="pedestrian" speed="11.11" length="85.00" width="2.00" shape="292.50,94.50 207.50,94.50"/>
        <lane id="r1_x21_1" index="1" disallow="pedestrian" speed="11.11" length="85.00" width="3.50" shape="292.50,91.75 207.50,91.75"/>
    </edge>
    <edge id="r2_r1" from="r2" to="r1" priority="3">
        <lane id="r2_r1_0" index="0" allow="pedestrian" speed="11.11" length="70.00" width="2.00" shape="295.50,167.50 295.50,97.50"/>
        <lane id="r2_r1_1" index="1" disallow="pedestrian" speed="11.11" length="70.00" width="3.50" shape="298.25,167.50 298.25,97.50"/>
    </edge>
    <edge id="r2_t2" from="r2" to="t2" priority="3" shape="300.00,175.00 300.00,245.00 299.77,247.60 299.10,250.13 297.99,252.50 296.49,254.64 294.64,256.49 292.50,257.99 290.13,259.10 287.60,259.77 285.00,260.00 200.00,260.00">
        <lane id="r2_t2_0" index="0" allow="pedestrian" speed="11.11" length="168.45" width="2.00" shape="304.50,182.50 304.50,245.20 304.22,248.38 303.35,251.67 301.90,254.76 299.95,257.54 297.54,259.95 294.76,261.90 291.67,263.35 288.38,264.22 285.20,264.50 207.50,264.50"/>
        <lane id="r2_t2_1" index="1" disallow="pedestrian" speed="11.11" length="168.45" width="3.50" shape="301.75,182.50 301.75,245.08 301.50,247.90 300.75,250.73 299.51,253.38 297.84,255.77 295.77,257.84 293.38,259.51 290.73,260.75 287.90,261.50 285.08,261.75 207.50,261.75"/>
    </edge>
    <edge id="r2_x22" from="r2" to="x22" priority="1">
        <lane id="r2_x22_0" index="0" allow="pedestrian" speed="11.11" length="85.00" width="2.00" shape="292.50,179.50 207.50,179.50"/>
        <lane id="r2_x22_1" index="1" disallow="pedestrian" speed="11.11" length="85.00" width="3.50" shape="292.50,176.75 207.50,176.75"/>
    </edge>
    <edge id="t1_l2" from="t1" to="l2" priority="3" shape="100.00,260.00 15.00,260.00 12.40,259.77 9.87,259.10 7.50,257.99 5.36,256.49 3.51,254.64 2.01,252.50 0.90,250.13 0.23,247.60 0.00,245.00 0.00,175.00">
        <lane id="t1_l2_0" index="0" allow="pedestrian" speed="11.11" length="168.45" width="2.00" shape="92.50,264.50 14.80,264.50 11.62,264.22 8.33,263.35 5.24,261.90 2.46,259.95 0.05,257.54 -1.90,254.76 -3.35,251.67 -4.22,248.38 -4.50,245.20 -4.50,182.50"/>
        <lane id="t1_l2_1" index="1" disallow="pedestrian" speed="11.11" length="168.45" width="3.50" shape="92.50,261.75 14.92,261.75 12.10,261.50 9.27,260.75 6.62,259.51 4.23,257.84 2.16,255.77 0.49,253.38 -0.75,250.73 -1.50,247.90 -1.75,245.08 -1.75,182.50"/>
    </edge>
    <edge id="t1_t2" from="t1" to="t2" priority="3">
        <lane id="t1_t2_0" index="0" allow="pedestrian" speed="11.11" length="85.00" width="2.00" shape="107.50,255.50 192.50,255.50"/>
        <lane id="t1_t2_1" index="1" disallow="pedestrian" speed="11.11" length="85.00" width="3.50" shape="107.50,258.25 192.50,258.25"/>
    </edge>
    <edge id="t1_x12" from="t1" to="x12" priority="1">
        <lane id="t1_x12_0" index="0" allow="pedestrian" speed="11.11" length="70.00" width="2.00" shape="95.50,252.50 95.50,182.50"/>
        <lane id="t1_x12_1" index="1" disallow="pedestrian" speed="11.11" length="70.00" width="3.50" shape="98.25,252.50 98.25,182.50"/>
    </edge>
    <edge id="t2_r2" from="t2" to="r2" priority="3" shape="200.00,260.00 285.00,260.00 287.60,259.77 290.13,259.10 292.50,257.99 294.64,256.49 296.49,254.64 297.99,252.50 299.10,250.13 299.77,247.60 300.00,245.00 300.00,175.00">
        <lane id="t2_r2_0" index="0" allow="pedestrian" speed="11.11" length="158.61" width="2.00" shape="207.50,255.50 284.80,255.50 286.82,255.32 288.59,254.85 290.24,254.08 291.74,253.03 293.03,251.74 294.08,250.24 294.85,248.59 295.32,246.82 295.50,244.80 295.50,182.50"/>
        <lane id="t2_r2_1" index="1" disallow="pedestrian" speed="11.11" length="158.61" width="3.50" shape="207.50,258.25 284.92,258.25 287.30,258.04 289.53,257.45 291.62,256.47 293.51,255.14 295.14,253.51 296.47,251.62 297.45,249.53 298.04,247.30 298.25,244.92 298.25,182.50"/>
    </edge>
    <edge id="t2_t1" from="t2" to="t1" priority="3">
        <lane id="t2_t1_0" index="0" allow="pedestrian" speed="11.11" length="85.00" width="2.00" shape="192.50,264.50 107.50,264.50"/>
        <lane id="t2_t1_1" index="1" disallow="pedestrian" speed="11.11" length="85.00" width="3.50" shape="192.50,261.75 107.50,261.75"/>
    </edge>
    <edge id="t2_x22" from="t2" to="x22" priority="1">
        <lane id="t2_x22_0" index="0" allow="pedestrian" speed="11.11" length="70.00" width="2.00" shape="195.50,252.50 195.50,182.50"/>
        <lane id="t2_x22_1" index="1" disallow="pedestrian" speed="11.11" length="70.00" width="3.50" shape="198.25,252.50 198.25,182.50"/>
    </edge>
    <edge id="x11_b1" from="x11" to="b1" priority="2">
        <lane id="x11_b1_0" index="0" allow="pedestrian" speed="11.11" length="75.00" width="2.00" shape="95.50,82.50 95.50,7.50"/>
        <lane id="x11_b1_1" index="1" disallow="pedestrian" speed="11.11" length="75.00" width="3.50" shape="98.25,82.50 98.25,7.50"/>
    </edge>
    <edge id="x11_l1" from="x11" to="l1" priority="2">
        <lane id="x11_l1_0" index="0" allow="pedestrian" speed="11.11" length="85.00" width="2.00" shape="92.50,94.50 7.50,94.50"/>
        <lane id="x11_l1_1" index="1" disallow="pedestrian" speed="11.11" length="85.00" width="3.50" shape="92.50,91.75 7.50,91.75"/>
    </edge>
    <edge id="x11_x12" from="x11" to="x12" priority="2">
        <lane id="x11_x12_0" index="0" allow="pedestrian" speed="11.11" length="70.00" width="2.00" shape="104.50,97.50 104.50,167.50"/>
        <lane id="x11_x12_1" index="1" disallow="pedestrian" speed="11.11" length="70.00" width="3.50" shape="101.75,97.50 101.75,167.50"/>
    </edge>
    <edge id="x11_x21" from="x11" to="x21" priority="2">
        <lane id="x11_x21_0" index="0" allow="pedestrian" speed="11.11" length="85.00" width="2.00" shape="107.50,85.50 192.50,85.50"/>
        <lane id="x11_x21_1" index="1" disallow="pedestrian" speed="11.11" length="85.00" width="3.50" shape="107.50,88.25 192.50,88.25"/>
    </edge>
    <edge id="x12_l2" from="x12" to="l2" priority="1">
        <lane id="x12_l2_0" index="0" allow="pedestrian" speed="11.11" length="85.00" width="2.00" shape="92.50,179.50 7.50,179.50"/>
        <lane id="x12_l2_1" index="1" disallow="pedestrian" speed="11.11" length="85.00" width="3.50" shape="92.50,176.75 7.50,176.75"/>
    </edge>
    <edge id="x12_t1" from="x12" to="t1" priority="1">
        <lane id="x12_t1_0" index="0" allow="pedestrian" speed="11.11" length="70.00" width="2.00" shape="104.50,182.50 104.50,252.50"/>
        <lane id="x12_t1_1" index="1" disallow="pedestrian" speed="11.11" length="70.00" width="3.50" shape="101.75,182.50 101.75,252.50"/>
    </edge>
    <edge id="x12_x11" from="x12" to="x11" priority="2">
        <lane id="x12_x11_0" index="0" allow="pedestrian" speed="11.11" length="70.00" width="2.00" shape="95.50,167.50 95.50,97.50"/>
        <lane id="x12_x11_1" index="1" disallow="pedestrian" speed="11.11" length="70.00" width="3.50" shape="98.25,167.50 98.25,97.50"/>
    </edge>
    <edge id="x12_x22" from="x12" to="x22" priority="1">
        <lane id="x12_x22_0" index="0" allow="pedestrian" speed="11.11" length="85.00" width="2.00" shape="107.50,170.50 192.50,170.50"/>
        <lane id="x12_x22_1" index="1" disallow="pedestrian" speed="11.11" length="85.00" width="3.50" shape="107.50,173.25 192.50,173.25"/>
    </edge>
    <edge id="x21_r1" from="x21" to="r1" priority="2">
        <lane id="x21_r1_0" index="0" allow="pedestrian" speed="11.11" length="85.00" width="2.00" shape="207.50,85.50 292.50,85.50"/>
        <lane id="x21_r1_1" index="1" disallow="pedestrian" speed="11.11" length="85.00" width="3.50" shape="207.50,88.25 292.50,88.25"/>
    </edge>
    <edge id="x21_x11" from="x21" to="x11" priority="2">
        <lane id="x21_x11_0" index="0" allow="pedestrian" speed="11.11" length="85.00" width="2.00" shape="192.50,94.50 107.50,94.50"/>
        <lane id="x21_x11_1" index="1" disallow="pedestrian" speed="11.11" length="85.00" width="3.50" shape="192.50,91.75 107.50,91.75"/>
    </edge>
    <edge id="x21_x22" from="x21" to="x22" priority="1">
        <lane id="x21_x22_0" index="0" allow="pedestrian" speed="11.11" length="70.00" width="2.00" shape="204.50,97.50 204.50,167.50"/>
        <lane id="x21_x22_1" index="1" disallow="pedestrian" speed="11.11" length="70.00" width="3.50" shape="201.75,97.50 201.75,167.50"/>
    </edge>
    <edge id="x22_r2" from="x22" to="r2" priority="1">
        <lane id="x22_r2_0" index="0" allow="pedestrian" speed="11.11" length="85.00" width="2.00" shape="207.50,170.50 292.50,170.50"/>
        <lane id="x22_r2_1" index="1" disallow="pedestrian" speed="11.11" length="85.00" width="3.50" shape="207.50,173.25 292.50,173.25"/>
    </edge>
    <edge id="x22_t2" from="x22" to="t2" priority="1">
        <lane id="x22_t2_0" index="0" allow="pedestrian" speed="11.11" length="70.00" width="2.00" shape="204.50,182.50 204.50,252.50"/>
        <lane id="x22_t2_1" index="1" disallow="pedestrian" speed="11.11" length="70.00" width="3.50" shape="201.75,182.50 201.75,252.50"/>
    </edge>
    <edge id="x22_x12" from="x22" to="x12" priority="1">
        <lane id="x22_x12_0" index="0" allow="pedestrian" speed="11.11" length="85.00" width="2.00" shape="192.50,179.50 107.50,179.50"/>
        <lane id="x22_x12_1" index="1" disallow="pedestrian" speed="11.11" length="85.00" width="3.50" shape="192.50,176.75 107.50,176.75"/>
    </edge>
    <edge id="x22_x21" from="x22" to="x21" priority="1">
        <lane id="x22_x21_0" index="0" allow="pedestrian" speed="11.11" length="70.00" width="2.00" shape="195.50,167.50 195.50,97.50"/>
        <lane id="x22_x21_1" index="1" disallow="pedestrian" speed="11.11" length="70.00" width="3.50" shape="198.25,167.50 198.25,97.50"/>
    </edge>

    <tlLogic id="b1" type="static" programID="0" offset="0">
        <phase duration="37" state="rrgGGgGrr"/>
        <phase duration="5"  state="rrgGGgrrr"/>
        <phase duration="3"  state="rryyyyrrr"/>
        <phase duration="37" state="ggrrrrrGG"/>
        <phase duration="5"  state="ggrrrrrrr"/>
        <phase duration="3"  state="yyrrrrrrr"/>
    </tlLogic>
    <tlLogic id="l1" type="static" programID="0" offset="0">
        <phase duration="37" state="GgrrgGrGr"/>
        <phase duration="5"  state="GgrrgGrrr"/>
        <phase duration="3"  state="yyrryyrrr"/>
        <phase duration="37" state="rrggrrGrG"/>
        <phase duration="5"  state="rrggrrrrr"/>
        <phase duration="3"  state="rryyrrrrr"/>
    </tlLogic>
    <tlLogic id="r2" type="static" programID="0" offset="0">
        <phase duration="37" state="gGGgrrrrG"/>
        <phase duration="5"  state="gGGgrrrrr"/>
        <phase duration="3"  state="yyyyrrrrr"/>
        <phase duration="37" state="rrrrggGGr"/>
        <phase duration="5"  state="rrrrggrrr"/>
        <phase duration="3"  state="rrrryyrrr"/>
    </tlLogic>
    <tlLogic id="t2" type="static" programID="0" offset="0">
        <phase duration="37" state="GgrrgGrGr"/>
        <phase duration="5"  state="GgrrgGrrr"/>
        <phase duration="3"  state="yyrryyrrr"/>
        <phase duration="37" state="rrggrrGrG"/>
        <phase duration="5"  state="rrggrrrrr"/>
        <phase duration="3"  state="rryyrrrrr"/>
    </tlLogic>
    <tlLogic id="x11" type="static" programID="0" offset="0">
        <phase duration="37" state="gGgrrrgGgrrrrGrG"/>
        <phase duration="5"  state="gGgrrrgGgrrrrrrr"/>
        <phase duration="3"  state="yyyrrryyyrrrrrrr"/>
        <phase duration="37" state="rrrgGgrrrgGgGrGr"/>
        <phase duration="5"  state="rrrgGgrrrgGgrrrr"/>
        <phase duration="3"  state="rrryyyrrryyyrrrr"/>
    </tlLogic>
    <tlLogic id="x12" type="static" programID="0" offset="0">
        <phase duration="37" state="gGgrrrgGgrrrrGrG"/>
        <phase duration="5"  state="gGgrrrgGgrrrrrrr"/>
        <phase duration="3"  state="yyyrrryyyrrrrrrr"/>
        <phase duration="37" state="rrrgGgrrrgGgGrGr"/>
        <phase duration="5"  state="rrrgGgrrrgGgrrrr"/>
        <phase duration="3"  state="rrryyyrrryyyrrrr"/>
    </tlLogic>

    <junction id="b1" type="traffic_light" x="100.00" y="0.00" incLanes="x11_b1_0 x11_b1_1 r1_b1_0 r1_b1_1 l1_b1_0 l1_b1_1 :b1_w1_0 :b1_w2_0 :b1_w0_0" intLanes=":b1_6_0 :b1_7_0 :b1_8_0 :b1_3_0 :b1_4_0 :b1_9_0 :b1_c0_0 :b1_c1_0 :b1_c2_0" shape="94.50,7.50 105.50,7.50 105.72,6.39 106.00,6.00 106.39,5.72 106.89,5.56 107.50,5.50 107.50,-5.50 92.50,-5.50 92.50,5.50 93.61,5.72 94.00,6.00 94.28,6.39 94.44,6.89">
        <request index="0" response="101001000" foes="101001000" cont="1"/>
        <request index="1" response="011111000" foes="011111000" cont="1"/>
        <request index="2" response="011000000" foes="011100000" cont="1"/>
        <request index="3" response="110000011" foes="110100011" cont="0"/>
        <request index="4" response="110000010" foes="110000010" cont="0"/>
        <request index="5" response="101001110" foes="101001110" cont="1"/>
        <request index="6" response="000000000" foes="000100111" cont="0"/>
        <request index="7" response="000000000" foes="000011110" cont="0"/>
        <request index="8" response="000000000" foes="000111001" cont="0"/>
    </junction>
    <junction id="l1" type="traffic_light" x="0.00" y="90.00" incLanes="l2_l1_0 l2_l1_1 x11_l1_0 x11_l1_1 b1_l1_0 b1_l1_1 :l1_w1_0 :l1_w2_0 :l1_w0_0" intLanes=":l1_0_0 :l1_6_0 :l1_7_0 :l1_8_0 :l1_9_0 :l1_5_0 :l1_c0_0 :l1_c1_0 :l1_c2_0" shape="-5.50,97.50 5.50,97.50 5.72,96.39 6.00,96.00 6.39,95.72 6.89,95.56 7.50,95.50 7.50,84.50 6.39,84.28 6.00,84.00 5.72,83.61 5.56,83.11 5.50,82.50 -5.50,82.50">
        <request index="0" response="101001000" foes="101001000" cont="0"/>
        <request index="1" response="011111000" foes="011111000" cont="1"/>
        <request index="2" response="011100000" foes="011100000" cont="1"/>
        <request index="3" response="110100011" foes="110100011" cont="1"/>
        <request index="4" response="110000000" foes="110000010" cont="1"/>
        <request index="5" response="101001100" foes="101001110" cont="0"/>
        <request index="6" response="000000000" foes="000100111" cont="0"/>
        <request index="7" response="000000000" foes="000011110" cont="0"/>
        <request index="8" response="000000000" foes="000111001" cont="0"/>
    </junction>
    <junction id="l2" type="priority_stop" x="0.00" y="175.00" incLanes="t1_l2_0 t1_l2_1 x12_l2_0 x12_l2_1 l1_l2_0 l1_l2_1 :l2_w1_0 :l2_w2_0 :l2_w0_0" intLanes=":l2_0_0 :l2_6_0 :l2_2_0 :l2_3_0 :l2_7_0 :l2_5_0 :l2_c0_0 :l2_c1_0 :l2_c2_0" shape="-5.50,182.50 5.50,182.50 5.72,181.39 6.00,181.00 6.39,180.72 6.89,180.56 7.50,180.50 7.50,169.50 6.39,169.28 6.00,169.00 5.72,168.61 5.56,168.11 5.50,167.50 -5.50,167.50">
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
    <junction id="r1" type="priority" x="300.00" y="90.00" incLanes="r2_r1_0 r2_r1_1 b1_r1_0 b1_r1_1 x21_r1_0 x21_r1_1 :r1_w1_0 :r1_w2_0 :r1_w0_0" intLanes=":r1_6_0 :r1_1_0 :r1_2_0 :r1_7_0 :r1_4_0 :r1_5_0 :r1_c0_0 :r1_c1_0 :r1_c2_0" shape="294.50,97.50 305.50,97.50 305.50,82.50 294.50,82.50 294.28,83.61 294.00,84.00 293.61,84.28 293.11,84.44 292.50,84.50 292.50,95.50 293.61,95.72 294.00,96.00 294.28,96.39 294.44,96.89">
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
    <junction id="r2" type="traffic_light" x="300.00" y="175.00" incLanes="t2_r2_0 t2_r2_1 r1_r2_0 r1_r2_1 x22_r2_0 x22_r2_1 :r2_w1_0 :r2_w2_0 :r2_w0_0" intLanes=":r2_6_0 :r2_1_0 :r2_2_0 :r2_7_0 :r2_8_0 :r2_9_0 :r2_c0_0 :r2_c1_0 :r2_c2_0" shape="294.50,182.50 305.50,182.50 305.50,167.50 294.50,167.50 294.28,168.61 294.00,169.00 293.61,169.28 293.11,169.44 292.50,169.50 292.50,180.50 293.61,180.72 294.00,181.00 294.28,181.39 294.44,181.89">
        <request index="0" response="101000000" foes="101001000" cont="1"/>
        <request index="1" response="011110000" foes="011111000" cont="0"/>
        <request index="2" response="011100000" foes="011100000" cont="0"/>
        <request index="3" response="110100011" foes="110100011" cont="1"/>
        <request index="4" response="110000010" foes="110000010" cont="1"/>
        <request index="5" response="101001110" foes="101001110" cont="1"/>
        <request index="6" response="000000000" foes="000100111" cont="0"/>
        <request index="7" response="000000000" foes="000011110" cont="0"/>
        <request index="8" response="000000000" foes="000111001" cont="0"/>
    </junction>
    <junction id="t1" type="priority_stop" x="100.00" y="260.00" incLanes="t2_t1_0 t2_t1_1 x12_t1_0 x12_t1_1 l2_t1_0 l2_t1_1 :t1_w1_0 :t1_w2_0 :t1_w0_0" intLanes=":t1_0_0 :t1_6_0 :t1_2_0 :t1_3_0 :t1_7_0 :t1_5_0 :t1_c0_0 :t1_c1_0 :t1_c2_0" shape="107.50,265.50 107.50,254.50 106.39,254.28 106.00,254.00 105.72,253.61 105.56,253.11 105.50,252.50 94.50,252.50 94.28,253.61 94.00,254.00 93.61,254.28 93.11,254.44 92.50,254.50 92.50,265.50">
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
    <junction id="t2" type="traffic_light" x="200.00" y="260.00" incLanes="r2_t2_0 r2_t2_1 x22_t2_0 x22_t2_1 t1_t2_0 t1_t2_1 :t2_w1_0 :t2_w2_0 :t2_w0_0" intLanes=":t2_0_0 :t2_6_0 :t2_7_0 :t2_8_0 :t2_9_0 :t2_5_0 :t2_c0_0 :t2_c1_0 :t2_c2_0" shape="207.50,265.50 207.50,254.50 206.39,254.28 206.00,254.00 205.72,253.61 205.56,253.11 205.50,252.50 194.50,252.50 194.28,253.61 194.00,254.00 193.61,254.28 193.11,254.44 192.50,254.50 192.50,265.50">
        <request index="0" response="101001000" foes="101001000" cont="0"/>
        <request index="1" response="011111000" foes="011111000" cont="1"/>
        <request index="2" response="011100000" foes="011100000" cont="1"/>
        <request index="3" response="110100011" foes="110100011" cont="1"/>
        <request index="4" response="110000000" foes="110000010" cont="1"/>
        <request index="5" response="101001100" foes="101001110" cont="0"/>
        <request index="6" response="000000000" foes="000100111" cont="0"/>
        <request index="7" response="000000000" foes="000011110" cont="0"/>
        <request index="8" response="000000000" foes="000111001" cont="0"/>
    </junction>
    <junction id="x11" type="traffic_light" x="100.00" y="90.00" incLanes="x12_x11_0 x12_x11_1 x21_x11_0 x21_x11_1 b1_x11_0 b1_x11_1 l1_x11_0 l1_x11_1 :x11_w1_0 :x11_w2_0 :x11_w3_0 :x11_w0_0" intLanes=":x11_12_0 :x11_1_0 :x11_13_0 :x11_14_0 :x11_4_0 :x11_15_0 :x11_16_0 :x11_7_0 :x11_17_0 :x11_18_0 :x11_10_0 :x11_19_0 :x11_c0_0 :x11_c1_0 :x11_c2_0 :x11_c3_0" shape="94.50,97.50 105.50,97.50 105.72,96.39 106.00,96.00 106.39,95.72 106.89,95.56 107.50,95.50 107.50,84.50 106.39,84.28 106.00,84.00 105.72,83.61 105.56,83.11 105.50,82.50 94.50,82.50 94.28,83.61 94.00,84.00 93.61,84.28 93.11,84.44 92.50,84.50 92.50,95.50 93.61,95.72 94.00,96.00 94.28,96.39 94.44,96.89">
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
    <junction id="x12" type="traffic_light" x="100.00" y="175.00" incLanes="t1_x12_0 t1_x12_1 x22_x12_0 x22_x12_1 x11_x12_0 x11_x12_1 l2_x12_0 l2_x12_1 :x12_w1_0 :x12_w2_0 :x12_w3_0 :x12_w0_0" intLanes=":x12_12_0 :x12_1_0 :x12_13_0 :x12_14_0 :x12_4_0 :x12_15_0 :x12_16_0 :x12_7_0 :x12_17_0 :x12_18_0 :x12_10_0 :x12_19_0 :x12_c0_0 :x12_c1_0 :x12_c2_0 :x12_c3_0" shape="94.50,182.50 105.50,182.50 105.72,181.39 106.00,181.00 106.39,180.72 106.89,180.56 107.50,180.50 107.50,169.50 106.39,169.28 106.00,169.00 105.72,168.61 105.56,168.11 105.50,167.50 94.50,167.50 94.28,168.61 94.00,169.00 93.61,169.28 93.11,169.44 92.50,169.50 92.50,180.50 93.61,180.72 94.00,181.00 94.28,181.39 94.44,181.89">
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
    <junction id="x21" type="priority_stop" x="200.00" y="90.00" incLanes="x22_x21_0 x22_x21_1 r1_x21_0 r1_x21_1 x11_x21_0 x11_x21_1 :x21_w1_0 :x21_w2_0 :x21_w0_0" intLanes=":x21_0_0 :x21_1_0 :x21_6_0 :x21_3_0 :x21_4_0 :x21_7_0 :x21_c0_0 :x21_c1_0 :x21_c2_0" shape="194.50,97.50 205.50,97.50 205.72,96.39 206.00,96.00 206.39,95.72 206.89,95.56 207.50,95.50 207.50,84.50 192.50,84.50 192.50,95.50 193.61,95.72 194.00,96.00 194.28,96.39 194.44,96.89">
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
    <junction id="x22" type="allway_stop" x="200.00" y="175.00" incLanes="t2_x22_0 t2_x22_1 r2_x22_0 r2_x22_1 x21_x22_0 x21_x22_1 x12_x22_0 x12_x22_1 :x22_w1_0 :x22_w2_0 :x22_w3_0 :x22_w0_0" intLanes=":x22_0_0 :x22_1_0 :x22_2_0 :x22_3_0 :x22_4_0 :x22_5_0 :x22_6_0 :x22_7_0 :x22_8_0 :x22_9_0 :x22_10_0 :x22_11_0 :x22_c0_0 :x22_c1_0 :x22_c2_0 :x22_c3_0" shape="194.50,182.50 205.50,182.50 205.72,181.39 206.00,181.00 206.39,180.72 206.89,180.56 207.50,180.50 207.50,169.50 206.39,169.28 206.00,169.00 205.72,168.61 205.56,168.11 205.50,167.50 194.50,167.50 194.28,168.61 194.00,169.00 193.61,169.28 193.11,169.44 192.50,169.50 192.50,180.50 193.61,180.72 194.00,181.00 194.28,181.39 194.44,181.89">
        <request index="0"  response="1000000100010000" foes="1001000100010000" cont="0"/>
        <request index="1"  response="0000111100110000" foes="0101111100110000" cont="0"/>
        <request index="2"  response="0010110011110000" foes="0011110011110000" cont="0"/>
        <request index="3"  response="0001100010000000" foes="0011100010000000" cont="0"/>
        <request index="4"  response="0000100110000111" foes="1010100110000111" cont="0"/>
        <request index="5"  response="0100011110000110" foes="0110011110000110" cont="0"/>
        <request index="6"  response="0010010000000100" foes="0110010000000100" cont="0"/>
        <request index="7"  response="0000110000111100" foes="0101110000111100" cont="0"/>
        <request index="8"  response="1000110000110011" foes="1100110000110011" cont="0"/>
        <request index="9"  response="0100000000100010" foes="1100000000100010" cont="0"/>
        <request index="10" response="0000000111100110" foes="1010000111100110" cont="0"/>
        <request index="11" response="0001000110011110" foes="1001000110011110" cont="0"/>
        <request index="12" response="0000000010000111" foes="0000100010001111" cont="0"/>
        <request index="13" response="0000010000111000" foes="0000010001111100" cont="0"/>
        <request index="14" response="0000000111000010" foes="0000001111100010" cont="0"/>
        <request index="15" response="0000111000010000" foes="0000111100010001" cont="0"/>
    </junction>

    <junction id=":b1_6_0" type="internal" x="96.50" y="3.00" incLanes=":b1_0_0" intLanes=":b1_3_0 :b1_c0_0 :b1_c2_0"/>
    <junction id=":b1_7_0" type="internal" x="103.45" y="-1.17" incLanes=":b1_1_0" intLanes=":b1_3_0 :b1_4_0 :b1_5_0 :b1_c0_0 :b1_c1_0"/>
    <junction id=":b1_8_0" type="internal" x="103.00" y="3.50" incLanes=":b1_2_0" intLanes=":b1_5_0 :b1_c0_0 :b1_c1_0"/>
    <junction id=":b1_9_0" type="internal" x="96.90" y="-0.96" incLanes=":b1_5_0 r1_b1_1" intLanes=":b1_1_0 :b1_2_0 :b1_3_0 :b1_c0_0 :b1_c2_0"/>
    <junction id=":l1_6_0" type="internal" x="-0.96" y="93.10" incLanes=":l1_1_0 b1_l1_1" intLanes=":l1_3_0 :l1_4_0 :l1_5_0 :l1_c0_0 :l1_c1_0"/>
    <junction id=":l1_7_0" type="internal" x="3.00" y="93.50" incLanes=":l1_2_0" intLanes=":l1_5_0 :l1_c0_0 :l1_c1_0"/>
    <junction id=":l1_8_0" type="internal" x="-1.17" y="86.55" incLanes=":l1_3_0" intLanes=":l1_0_0 :l1_1_0 :l1_5_0 :l1_c1_0 :l1_c2_0"/>
    <junction id=":l1_9_0" type="internal" x="3.50" y="87.00" incLanes=":l1_4_0" intLanes=":l1_1_0 :l1_c1_0 :l1_c2_0"/>
    <junction id=":l2_6_0" type="internal" x="-0.96" y="178.10" incLanes=":l2_1_0 l1_l2_1" intLanes=":l2_3_0 :l2_4_0 :l2_5_0 :l2_c0_0 :l2_c1_0"/>
    <junction id=":l2_7_0" type="internal" x="3.50" y="172.00" incLanes=":l2_4_0" intLanes=":l2_1_0 :l2_c1_0 :l2_c2_0"/>
    <junction id=":r1_6_0" type="internal" x="296.50" y="93.00" incLanes=":r1_0_0" intLanes=":r1_3_0 :r1_c0_0 :r1_c2_0"/>
    <junction id=":r1_7_0" type="internal" x="300.96" y="86.90" incLanes=":r1_3_0 r2_r1_1" intLanes=":r1_0_0 :r1_1_0 :r1_5_0 :r1_c1_0 :r1_c2_0"/>
    <junction id=":r2_6_0" type="internal" x="296.50" y="178.00" incLanes=":r2_0_0" intLanes=":r2_3_0 :r2_c0_0 :r2_c2_0"/>
    <junction id=":r2_7_0" type="internal" x="300.96" y="171.90" incLanes=":r2_3_0 t2_r2_1" intLanes=":r2_0_0 :r2_1_0 :r2_5_0 :r2_c1_0 :r2_c2_0"/>
    <junction id=":r2_8_0" type="internal" x="297.00" y="171.50" incLanes=":r2_4_0" intLanes=":r2_1_0 :r2_c1_0 :r2_c2_0"/>
    <junction id=":r2_9_0" type="internal" x="301.17" y="178.45" incLanes=":r2_5_0" intLanes=":r2_1_0 :r2_2_0 :r2_3_0 :r2_c0_0 :r2_c2_0"/>
    <junction id=":t1_6_0" type="internal" x="103.10" y="260.96" incLanes=":t1_1_0 l2_t1_1" intLanes=":t1_3_0 :t1_4_0 :t1_5_0 :t1_c0_0 :t1_c1_0"/>
    <junction id=":t1_7_0" type="internal" x="97.00" y="256.50" incLanes=":t1_4_0" intLanes=":t1_1_0 :t1_c1_0 :t1_c2_0"/>
    <junction id=":t2_6_0" type="internal" x="203.10" y="260.96" incLanes=":t2_1_0 t1_t2_1" intLanes=":t2_3_0 :t2_4_0 :t2_5_0 :t2_c0_0 :t2_c1_0"/>
    <junction id=":t2_7_0" type="internal" x="203.50" y="257.00" incLanes=":t2_2_0" intLanes=":t2_5_0 :t2_c0_0 :t2_c1_0"/>
    <junction id=":t2_8_0" type="internal" x="196.55" y="261.17" incLanes=":t2_3_0" intLanes=":t2_0_0 :t2_1_0 :t2_5_0 :t2_c1_0 :t2_c2_0"/>
    <junction id=":t2_9_0" type="internal" x="197.00" y="256.50" incLanes=":t2_4_0" intLanes=":t2_1_0 :t2_c1_0 :t2_c2_0"/>
    <junction id=":x11_12_0" type="internal" x="96.50" y="93.00" incLanes=":x11_0_0" intLanes=":x11_4_0 :x11_8_0 :x11_c0_0 :x11_c3_0"/>
    <junction id=":x11_13_0" type="internal" x="99.74" y="93.31" incLanes=":x11_2_0 b1_x11_1" intLanes=":x11_4_0 :x11_5_0 :x11_6_0 :x11_7_0 :x11_10_0 :x11_11_0 :x11_c0_0 :x11_c1_0"/>
    <junction id=":x11_14_0" type="internal" x="103.00" y="93.50" incLanes=":x11_3_0" intLanes=":x11_7_0 :x11_11_0 :x11_c0_0 :x11_c1_0"/>
    <junction id=":x11_15_0" type="internal" x="103.31" y="90.26" incLanes=":x11_5_0 l1_x11_1" intLanes=":x11_1_0 :x11_2_0 :x11_7_0 :x11_8_0 :x11_9_0 :x11_10_0 :x11_c1_0 :x11_c2_0"/>
    <junction id=":x11_16_0" type="internal" x="103.50" y="87.00" incLanes=":x11_6_0" intLanes=":x11_2_0 :x11_10_0 :x11_c1_0 :x11_c2_0"/>
    <junction id=":x11_17_0" type="internal" x="100.26" y="86.69" incLanes=":x11_8_0 x12_x11_1" intLanes=":x11_0_0 :x11_1_0 :x11_4_0 :x11_5_0 :x11_10_0 :x11_11_0 :x11_c2_0 :x11_c3_0"/>
    <junction id=":x11_18_0" type="internal" x="97.00" y="86.50" incLanes=":x11_9_0" intLanes=":x11_1_0 :x11_5_0 :x11_c2_0 :x11_c3_0"/>
    <junction id=":x11_19_0" type="internal" x="96.69" y="89.74" incLanes=":x11_11_0 x21_x11_1" intLanes=":x11_1_0 :x11_2_0 :x11_3_0 :x11_4_0 :x11_7_0 :x11_8_0 :x11_c0_0 :x11_c3_0"/>
    <junction id=":x12_12_0" type="internal" x="96.50" y="178.00" incLanes=":x12_0_0" intLanes=":x12_4_0 :x12_8_0 :x12_c0_0 :x12_c3_0"/>
    <junction id=":x12_13_0" type="internal" x="99.74" y="178.31" incLanes=":x12_2_0 x11_x12_1" intLanes=":x12_4_0 :x12_5_0 :x12_6_0 :x12_7_0 :x12_10_0 :x12_11_0 :x12_c0_0 :x12_c1_0"/>
    <junction id=":x12_14_0" type="internal" x="103.00" y="178.50" incLanes=":x12_3_0" intLanes=":x12_7_0 :x12_11_0 :x12_c0_0 :x12_c1_0"/>
    <junction id=":x12_15_0" type="internal" x="103.31" y="175.26" incLanes=":x12_5_0 l2_x12_1" intLanes=":x12_1_0 :x12_2_0 :x12_7_0 :x12_8_0 :x12_9_0 :x12_10_0 :x12_c1_0 :x12_c2_0"/>
    <junction id=":x12_16_0" type="internal" x="103.50" y="172.00" incLanes=":x12_6_0" intLanes=":x12_2_0 :x12_10_0 :x12_c1_0 :x12_c2_0"/>
    <junction id=":x12_17_0" type="internal" x="100.26" y="171.69" incLanes=":x12_8_0 t1_x12_1" intLanes=":x12_0_0 :x12_1_0 :x12_4_0 :x12_5_0 :x12_10_0 :x12_11_0 :x12_c2_0 :x12_c3_0"/>
    <junction id=":x12_18_0" type="internal" x="97.00" y="171.50" incLanes=":x12_9_0" intLanes=":x12_1_0 :x12_5_0 :x12_c2_0 :x12_c3_0"/>
    <junction id=":x12_19_0" type="internal" x="96.69" y="174.74" incLanes=":x12_11_0 x22_x12_1" intLanes=":x12_1_0 :x12_2_0 :x12_3_0 :x12_4_0 :x12_7_0 :x12_8_0 :x12_c0_0 :x12_c3_0"/>
    <junction id=":x21_6_0" type="internal" x="203.00" y="93.50" incLanes=":x21_2_0" intLanes=":x21_5_0 :x21_c0_0 :x21_c1_0"/>
    <junction id=":x21_7_0" type="internal" x="196.90" y="89.04" incLanes=":x21_5_0 r1_x21_1" intLanes=":x21_1_0 :x21_2_0 :x21_3_0 :x21_c0_0 :x21_c2_0"/>

    <connection from="b1_l1" to="l1_x11" fromLane="1" toLane="1" via=":l1_4_0" tl="l1" linkIndex="4" dir="r" state="o"/>
    <connection from="b1_l1" to="l1_l2" fromLane="1" toLane="1" via=":l1_5_0" tl="l1" linkIndex="5" dir="s" state="o"/>
    <connection from="b1_r1" to="r1_r2" fromLane="1" toLane="1" via=":r1_2_0" dir="s" state="M"/>
    <connection from="b1_r1" to="r1_x21" fromLane="1" toLane="1" via=":r1_3_0" dir="l" state="m"/>
    <connection from="b1_x11" to="x11_x21" fromLane="1" toLane="1" via=":x11_6_0" tl="x11" linkIndex="6" dir="r" state="o"/>
    <connection from="b1_x11" to="x11_x12" fromLane="1" toLane="1" via=":x11_7_0" tl="x11" linkIndex="7" dir="s" state="o"/>
    <connection from="b1_x11" to="x11_l1" fromLane="1" toLane="1" via=":x11_8_0" tl="x11" linkIndex="8" dir="l" state="o"/>
    <connection from="l1_b1" to="b1_r1" fromLane="1" toLane="1" via=":b1_4_0" tl="b1" linkIndex="4" dir="s" state="o"/>
    <connection from="l1_b1" to="b1_x11" fromLane="1" toLane="1" via=":b1_5_0" tl="b1" linkIndex="5" dir="l" state="o"/>
    <connection from="l1_l2" to="l2_x12" fromLane="1" toLane="1" via=":l2_4_0" dir="r" state="m"/>
    <connection from="l1_l2" to="l2_t1" fromLane="1" toLane="1" via=":l2_5_0" dir="s" state="M"/>
    <connection from="l1_x11" to="x11_b1" fromLane="1" toLane="1" via=":x11_9_0" tl="x11" linkIndex="9" dir="r" state="o"/>
    <connection from="l1_x11" to="x11_x21" fromLane="1" toLane="1" via=":x11_10_0" tl="x11" linkIndex="10" dir="s" state="o"/>
    <connection from="l1_x11" to="x11_x12" fromLane="1" toLane="1" via=":x11_11_0" tl="x11" linkIndex="11" dir="l" state="o"/>
    <connection from="l2_l1" to="l1_b1" fromLane="1" toLane="1" via=":l1_0_0" tl="l1" linkIndex="0" dir="s" state="o"/>
    <connection from="l2_l1" to="l1_x11" fromLane="1" toLane="1" via=":l1_1_0" tl="l1" linkIndex="1" dir="l" state="o"/>
    <connection from="l2_t1" to="t1_x12" fromLane="1" toLane="1" via=":t1_4_0" dir="r" state="m"/>
    <connection from="l2_t1" to="t1_t2" fromLane="1" toLane="1" via=":t1_5_0" dir="s" state="M"/>
    <connection from="l2_x12" to="x12_x11" fromLane="1" toLane="1" via=":x12_9_0" tl="x12" linkIndex="9" dir="r" state="o"/>
    <connection from="l2_x12" to="x12_x22" fromLane="1" toLane="1" via=":x12_10_0" tl="x12" linkIndex="10" dir="s" state="o"/>
    <connection from="l2_x12" to="x12_t1" fromLane="1" toLane="1" via=":x12_11_0" tl="x12" linkIndex="11" dir="l" state="o"/>
    <connection from="r1_b1" to="b1_x11" fromLane="1" toLane="1" via=":b1_2_0" tl="b1" linkIndex="2" dir="r" state="o"/>
    <connection from="r1_b1" to="b1_l1" fromLane="1" toLane="1" via=":b1_3_0" tl="b1" linkIndex="3" dir="s" state="o"/>
    <connection from="r1_r2" to="r2_t2" fromLane="1" toLane="1" via=":r2_2_0" tl="r2" linkIndex="2" dir="s" state="o"/>
    <connection from="r1_r2" to="r2_x22" fromLane="1" toLane="1" via=":r2_3_0" tl="r2" linkIndex="3" dir="l" state="o"/>
    <connection from="r1_x21" to="x21_x22" fromLane="1" toLane="1" via=":x21_2_0" dir="r" state="m"/>
    <connection from="r1_x21" to="x21_x11" fromLane="1" toLane="1" via=":x21_3_0" dir="s" state="M"/>
    <connection from="r2_r1" to="r1_x21" fromLane="1" toLane="1" via=":r1_0_0" dir="r" state="m"/>
    <connection from="r2_r1" to="r1_b1" fromLane="1" toLane="1" via=":r1_1_0" dir="s" state="M"/>
    <connection from="r2_t2" to="t2_t1" fromLane="1" toLane="1" via=":t2_0_0" tl="t2" linkIndex="0" dir="s" state="o"/>
    <connection from="r2_t2" to="t2_x22" fromLane="1" toLane="1" via=":t2_1_0" tl="t2" linkIndex="1" dir="l" state="o"/>
    <connection from="r2_x22" to="x22_t2" fromLane="1" toLane="1" via=":x22_3_0" dir="r" state="w"/>
    <connection from="r2_x22" to="x22_x12" fromLane="1" toLane="1" via=":x22_4_0" dir="s" state="w"/>
    <connection from="r2_x22" to="x22_x21" fromLane="1" toLane="1" via=":x22_5_0" dir="l" state="w"/>
    <connection from="t1_l2" to="l2_l1" fromLane="1" toLane="1" via=":l2_0_0" dir="s" state="M"/>
    <connection from="t1_l2" to="l2_x12" fromLane="1" toLane="1" via=":l2_1_0" dir="l" state="m"/>
    <connection from="t1_t2" to="t2_x22" fromLane="1" toLane="1" via=":t2_4_0" tl="t2" linkIndex="4" dir="r" state="o"/>
    <connection from="t1_t2" to="t2_r2" fromLane="1" toLane="1" via=":t2_5_0" tl="t2" linkIndex="5" dir="s" state="o"/>
    <connection from="t1_x12" to="x12_l2" fromLane="1" toLane="1" via=":x12_0_0" tl="x12" linkIndex="0" dir="r" state="o"/>
    <connection from="t1_x12" to="x12_x11" fromLane="1" toLane="1" via=":x12_1_0" tl="x12" linkIndex="1" dir="s" state="o"/>
    <connection from="t1_x12" to="x12_x22" fromLane="1" toLane="1" via=":x12_2_0" tl="x12" linkIndex="2" dir="l" state="o"/>
    <connection from="t2_r2" to="r2_x22" fromLane="1" toLane="1" via=":r2_0_0" tl="r2" linkIndex="0" dir="r" state="o"/>
    <connection from="t2_r2" to="r2_r1" fromLane="1" toLane="1" via=":r2_1_0" tl="r2" linkIndex="1" dir="s" state="o"/>
    <connection from="t2_t1" to="t1_l2" fromLane="1" toLane="1" via=":t1_0_0" dir="s" state="M"/>
    <connection from="t2_t1" to="t1_x12" fromLane="1" toLane="1" via=":t1_1_0" dir="l" state="m"/>
    <connection from="t2_x22" to="x22_x12" fromLane="1" toLane="1" via=":x22_0_0" dir="r" state="w"/>
    <connection from="t2_x22" to="x22_x21" fromLane="1" toLane="1" via=":x22_1_0" dir="s" state="w"/>
    <connection from="t2_x22" to="x22_r2" fromLane="1" toLane="1" via=":x22_2_0" dir="l" state="w"/>
    <connection from="x11_b1" to="b1_l1" fromLane="1" toLane="1" via=":b1_0_0" tl="b1" linkIndex="0" dir="r" state="o"/>
    <connection from="x11_b1" to="b1_r1" fromLane="1" toLane="1" via=":b1_1_0" tl="b1" linkIndex="1" dir="l" state="o"/>
    <connection from="x11_l1" to="l1_l2" fromLane="1" toLane="1" via=":l1_2_0" tl="l1" linkIndex="2" dir="r" state="o"/>
    <connection from="x11_l1" to="l1_b1" fromLane="1" toLane="1" via=":l1_3_0" tl="l1" linkIndex="3" dir="l" state="o"/>
    <connection from="x11_x12" to="x12_x22" fromLane="1" toLane="1" via=":x12_6_0" tl="x12" linkIndex="6" dir="r" state="o"/>
    <connection from="x11_x12" to="x12_t1" fromLane="1" toLane="1" via=":x12_7_0" tl="x12" linkIndex="7" dir="s" state="o"/>
    <connection from="x11_x12" to="x12_l2" fromLane="1" toLane="1" via=":x12_8_0" tl="x12" linkIndex="8" dir="l" state="o"/>
    <connection from="x11_x21" to="x21_r1" fromLane="1" toLane="1" via=":x21_4_0" dir="s" state="M"/>
    <connection from="x11_x21" to="x21_x22" fromLane="1" toLane="1" via=":x21_5_0" dir="l" state="m"/>
    <connection from="x12_l2" to="l2_t1" fromLane="1" toLane="1" via=":l2_2_0" dir="r" state="s"/>
    <connection from="x12_l2" to="l2_l1" fromLane="1" toLane="1" via=":l2_3_0" dir="l" state="s"/>
    <connection from="x12_t1" to="t1_t2" fromLane="1" toLane="1" via=":t1_2_0" dir="r" state="s"/>
    <connection from="x12_t1" to="t1_l2" fromLane="1" toLane="1" via=":t1_3_0" dir="l" state="s"/>
    <connection from="x12_x11" to="x11_l1" fromLane="1" toLane="1" via=":x11_0_0" tl="x11" linkIndex="0" dir="r" state="o"/>
    <connection from="x12_x11" to="x11_b1" fromLane="1" toLane="1" via=":x11_1_0" tl="x11" linkIndex="1" dir="s" state="o"/>
    <connection from="x12_x11" to="x11_x21" fromLane="1" toLane="1" via=":x11_2_0" tl="x11" linkIndex="2" dir="l" state="o"/>
    <connection from="x12_x22" to="x22_x21" fromLane="1" toLane="1" via=":x22_9_0" dir="r" state="w"/>
    <connection from="x12_x22" to="x22_r2" fromLane="1" toLane="1" via=":x22_10_0" dir="s" state="w"/>
    <connection from="x12_x22" to="x22_t2" fromLane="1" toLane="1" via=":x22_11_0" dir="l" state="w"/>
    <connection from="x21_r1" to="r1_b1" fromLane="1" toLane="1" via=":r1_4_0" dir="r" state="m"/>
    <connection from="x21_r1" to="r1_r2" fromLane="1" toLane="1" via=":r1_5_0" dir="l" state="m"/>
    <connection from="x21_x11" to="x11_x12" fromLane="1" toLane="1" via=":x11_3_0" tl="x11" linkIndex="3" dir="r" state="o"/>
    <connection from="x21_x11" to="x11_l1" fromLane="1" toLane="1" via=":x11_4_0" tl="x11" linkIndex="4" dir="s" state="o"/>
    <connection from="x21_x11" to="x11_b1" fromLane="1" toLane="1" via=":x11_5_0" tl="x11" linkIndex="5" dir="l" state="o"/>
    <connection from="x21_x22" to="x22_r2" fromLane="1" toLane="1" via=":x22_6_0" dir="r" state="w"/>
    <connection from="x21_x22" to="x22_t2" fromLane="1" toLane="1" via=":x22_7_0" dir="s" state="w"/>
    <connection from="x21_x22" to="x22_x12" fromLane="1" toLane="1" via=":x22_8_0" dir="l" state="w"/>
    <connection from="x22_r2" to="r2_r1" fromLane="1" toLane="1" via=":r2_4_0" tl="r2" linkIndex="4" dir="r" state="o"/>
    <connection from="x22_r2" to="r2_t2" fromLane="1" toLane="1" via=":r2_5_0" tl="r2" linkIndex="5" dir="l" state="o"/>
    <connection from="x22_t2" to="t2_r2" fromLane="1" toLane="1" via=":t2_2_0" tl="t2" linkIndex="2" dir="r" state="o"/>
    <connection from="x22_t2" to="t2_t1" fromLane="1" toLane="1" via=":t2_3_0" tl="t2" linkIndex="3" dir="l" state="o"/>
    <connection from="x22_x12" to="x12_t1" fromLane="1" toLane="1" via=":x12_3_0" tl="x12" linkIndex="3" dir="r" state="o"/>
    <connection from="x22_x12" to="x12_l2" fromLane="1" toLane="1" via=":x12_4_0" tl="x12" linkIndex="4" dir="s" state="o"/>
    <connection from="x22_x12" to="x12_x11" fromLane="1" toLane="1" via=":x12_5_0" tl="x12" linkIndex="5" dir="l" state="o"/>
    <connection from="x22_x21" to="x21_x11" fromLane="1" toLane="1" via=":x21_0_0" dir="r" state="s"/>
    <connection from="x22_x21" to="x21_r1" fromLane="1" toLane="1" via=":x21_1_0" dir="l" state="s"/>

    <connection from=":b1_0" to="b1_l1" fromLane="0" toLane="1" via=":b1_6_0" dir="r" state="m"/>
    <connection from=":b1_6" to="b1_l1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":b1_1" to="b1_r1" fromLane="0" toLane="1" via=":b1_7_0" dir="l" state="m"/>
    <connection from=":b1_7" to="b1_r1" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":b1_2" to="b1_x11" fromLane="0" toLane="1" via=":b1_8_0" dir="r" state="m"/>
    <connection from=":b1_8" to="b1_x11" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":b1_3" to="b1_l1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":b1_4" to="b1_r1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":b1_5" to="b1_x11" fromLane="0" toLane="1" via=":b1_9_0" dir="l" state="m"/>
    <connection from=":b1_9" to="b1_x11" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":l1_0" to="l1_b1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":l1_1" to="l1_x11" fromLane="0" toLane="1" via=":l1_6_0" dir="l" state="m"/>
    <connection from=":l1_6" to="l1_x11" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":l1_2" to="l1_l2" fromLane="0" toLane="1" via=":l1_7_0" dir="r" state="m"/>
    <connection from=":l1_7" to="l1_l2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":l1_3" to="l1_b1" fromLane="0" toLane="1" via=":l1_8_0" dir="l" state="m"/>
    <connection from=":l1_8" to="l1_b1" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":l1_4" to="l1_x11" fromLane="0" toLane="1" via=":l1_9_0" dir="r" state="m"/>
    <connection from=":l1_9" to="l1_x11" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":l1_5" to="l1_l2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":l2_0" to="l2_l1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":l2_1" to="l2_x12" fromLane="0" toLane="1" via=":l2_6_0" dir="l" state="m"/>
    <connection from=":l2_6" to="l2_x12" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":l2_2" to="l2_t1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":l2_3" to="l2_l1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":l2_4" to="l2_x12" fromLane="0" toLane="1" via=":l2_7_0" dir="r" state="m"/>
    <connection from=":l2_7" to="l2_x12" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":l2_5" to="l2_t1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":r1_0" to="r1_x21" fromLane="0" toLane="1" via=":r1_6_0" dir="r" state="m"/>
    <connection from=":r1_6" to="r1_x21" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":r1_1" to="r1_b1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":r1_2" to="r1_r2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":r1_3" to="r1_x21" fromLane="0" toLane="1" via=":r1_7_0" dir="l" state="m"/>
    <connection from=":r1_7" to="r1_x21" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":r1_4" to="r1_b1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":r1_5" to="r1_r2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":r2_0" to="r2_x22" fromLane="0" toLane="1" via=":r2_6_0" dir="r" state="m"/>
    <connection from=":r2_6" to="r2_x22" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":r2_1" to="r2_r1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":r2_2" to="r2_t2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":r2_3" to="r2_x22" fromLane="0" toLane="1" via=":r2_7_0" dir="l" state="m"/>
    <connection from=":r2_7" to="r2_x22" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":r2_4" to="r2_r1" fromLane="0" toLane="1" via=":r2_8_0" dir="r" state="m"/>
    <connection from=":r2_8" to="r2_r1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":r2_5" to="r2_t2" fromLane="0" toLane="1" via=":r2_9_0" dir="l" state="m"/>
    <connection from=":r2_9" to="r2_t2" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":t1_0" to="t1_l2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":t1_1" to="t1_x12" fromLane="0" toLane="1" via=":t1_6_0" dir="l" state="m"/>
    <connection from=":t1_6" to="t1_x12" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":t1_2" to="t1_t2" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":t1_3" to="t1_l2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":t1_4" to="t1_x12" fromLane="0" toLane="1" via=":t1_7_0" dir="r" state="m"/>
    <connection from=":t1_7" to="t1_x12" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":t1_5" to="t1_t2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":t2_0" to="t2_t1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":t2_1" to="t2_x22" fromLane="0" toLane="1" via=":t2_6_0" dir="l" state="m"/>
    <connection from=":t2_6" to="t2_x22" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":t2_2" to="t2_r2" fromLane="0" toLane="1" via=":t2_7_0" dir="r" state="m"/>
    <connection from=":t2_7" to="t2_r2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":t2_3" to="t2_t1" fromLane="0" toLane="1" via=":t2_8_0" dir="l" state="m"/>
    <connection from=":t2_8" to="t2_t1" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":t2_4" to="t2_x22" fromLane="0" toLane="1" via=":t2_9_0" dir="r" state="m"/>
    <connection from=":t2_9" to="t2_x22" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":t2_5" to="t2_r2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":x11_0" to="x11_l1" fromLane="0" toLane="1" via=":x11_12_0" dir="r" state="m"/>
    <connection from=":x11_12" to="x11_l1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":x11_1" to="x11_b1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":x11_2" to="x11_x21" fromLane="0" toLane="1" via=":x11_13_0" dir="l" state="m"/>
    <connection from=":x11_13" to="x11_x21" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":x11_3" to="x11_x12" fromLane="0" toLane="1" via=":x11_14_0" dir="r" state="m"/>
    <connection from=":x11_14" to="x11_x12" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":x11_4" to="x11_l1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":x11_5" to="x11_b1" fromLane="0" toLane="1" via=":x11_15_0" dir="l" state="m"/>
    <connection from=":x11_15" to="x11_b1" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":x11_6" to="x11_x21" fromLane="0" toLane="1" via=":x11_16_0" dir="r" state="m"/>
    <connection from=":x11_16" to="x11_x21" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":x11_7" to="x11_x12" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":x11_8" to="x11_l1" fromLane="0" toLane="1" via=":x11_17_0" dir="l" state="m"/>
    <connection from=":x11_17" to="x11_l1" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":x11_9" to="x11_b1" fromLane="0" toLane="1" via=":x11_18_0" dir="r" state="m"/>
    <connection from=":x11_18" to="x11_b1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":x11_10" to="x11_x21" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":x11_11" to="x11_x12" fromLane="0" toLane="1" via=":x11_19_0" dir="l" state="m"/>
    <connection from=":x11_19" to="x11_x12" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":x12_0" to="x12_l2" fromLane="0" toLane="1" via=":x12_12_0" dir="r" state="m"/>
    <connection from=":x12_12" to="x12_l2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":x12_1" to="x12_x11" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":x12_2" to="x12_x22" fromLane="0" toLane="1" via=":x12_13_0" dir="l" state="m"/>
    <connection from=":x12_13" to="x12_x22" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":x12_3" to="x12_t1" fromLane="0" toLane="1" via=":x12_14_0" dir="r" state="m"/>
    <connection from=":x12_14" to="x12_t1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":x12_4" to="x12_l2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":x12_5" to="x12_x11" fromLane="0" toLane="1" via=":x12_15_0" dir="l" state="m"/>
    <connection from=":x12_15" to="x12_x11" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":x12_6" to="x12_x22" fromLane="0" toLane="1" via=":x12_16_0" dir="r" state="m"/>
    <connection from=":x12_16" to="x12_x22" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":x12_7" to="x12_t1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":x12_8" to="x12_l2" fromLane="0" toLane="1" via=":x12_17_0" dir="l" state="m"/>
    <connection from=":x12_17" to="x12_l2" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":x12_9" to="x12_x11" fromLane="0" toLane="1" via=":x12_18_0" dir="r" state="m"/>
    <connection from=":x12_18" to="x12_x11" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":x12_10" to="x12_x22" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":x12_11" to="x12_t1" fromLane="0" toLane="1" via=":x12_19_0" dir="l" state="m"/>
    <connection from=":x12_19" to="x12_t1" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":x21_0" to="x21_x11" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":x21_1" to="x21_r1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":x21_2" to="x21_x22" fromLane="0" toLane="1" via=":x21_6_0" dir="r" state="m"/>
    <connection from=":x21_6" to="x21_x22" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":x21_3" to="x21_x11" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":x21_4" to="x21_r1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":x21_5" to="x21_x22" fromLane="0" toLane="1" via=":x21_7_0" dir="l" state="m"/>
    <connection from=":x21_7" to="x21_x22" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":x22_0" to="x22_x12" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":x22_1" to="x22_x21" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":x22_2" to="x22_r2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":x22_3" to="x22_t2" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":x22_4" to="x22_x12" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":x22_5" to="x22_x21" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":x22_6" to="x22_r2" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":x22_7" to="x22_t2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":x22_8" to="x22_x12" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":x22_9" to="x22_x21" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":x22_10" to="x22_r2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":x22_11" to="x22_t2" fromLane="0" toLane="1" dir="l" state="M"/>

    <connection from=":b1_c0" to=":b1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":b1_c1" to=":b1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":b1_c2" to=":b1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":b1_w0" to=":b1_c2" fromLane="0" toLane="0" tl="b1" linkIndex="8" dir="s" state="M"/>
    <connection from=":b1_w0" to="b1_l1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="x11_b1" to=":b1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":b1_w1" to=":b1_c0" fromLane="0" toLane="0" tl="b1" linkIndex="6" dir="s" state="M"/>
    <connection from=":b1_w1" to="b1_x11" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="r1_b1" to=":b1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":b1_w2" to=":b1_c1" fromLane="0" toLane="0" tl="b1" linkIndex="7" dir="s" state="M"/>
    <connection from=":b1_w2" to="b1_r1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="l1_b1" to=":b1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":l1_c0" to=":l1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":l1_c1" to=":l1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":l1_c2" to=":l1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":l1_w0" to=":l1_c2" fromLane="0" toLane="0" tl="l1" linkIndex="8" dir="s" state="M"/>
    <connection from=":l1_w0" to="l1_b1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="l2_l1" to=":l1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":l1_w1" to=":l1_c0" fromLane="0" toLane="0" tl="l1" linkIndex="6" dir="s" state="M"/>
    <connection from=":l1_w1" to="l1_l2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="x11_l1" to=":l1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":l1_w2" to=":l1_c1" fromLane="0" toLane="0" tl="l1" linkIndex="7" dir="s" state="M"/>
    <connection from=":l1_w2" to="l1_x11" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="b1_l1" to=":l1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":l2_c0" to=":l2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":l2_c1" to=":l2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":l2_c2" to=":l2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":l2_w0" to=":l2_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":l2_w0" to="l2_l1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="t1_l2" to=":l2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":l2_w1" to=":l2_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":l2_w1" to="l2_t1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="x12_l2" to=":l2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":l2_w2" to=":l2_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":l2_w2" to="l2_x12" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="l1_l2" to=":l2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r1_c0" to=":r1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r1_c1" to=":r1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r1_c2" to=":r1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r1_w0" to=":r1_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":r1_w0" to="r1_x21" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="r2_r1" to=":r1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r1_w1" to=":r1_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":r1_w1" to="r1_r2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="b1_r1" to=":r1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r1_w2" to=":r1_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":r1_w2" to="r1_b1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="x21_r1" to=":r1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r2_c0" to=":r2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r2_c1" to=":r2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r2_c2" to=":r2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r2_w0" to=":r2_c2" fromLane="0" toLane="0" tl="r2" linkIndex="8" dir="s" state="M"/>
    <connection from=":r2_w0" to="r2_x22" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="t2_r2" to=":r2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r2_w1" to=":r2_c0" fromLane="0" toLane="0" tl="r2" linkIndex="6" dir="s" state="M"/>
    <connection from=":r2_w1" to="r2_t2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="r1_r2" to=":r2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r2_w2" to=":r2_c1" fromLane="0" toLane="0" tl="r2" linkIndex="7" dir="s" state="M"/>
    <connection from=":r2_w2" to="r2_r1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="x22_r2" to=":r2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":t1_c0" to=":t1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":t1_c1" to=":t1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":t1_c2" to=":t1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":t1_w0" to=":t1_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":t1_w0" to="t1_l2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="t2_t1" to=":t1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":t1_w1" to=":t1_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":t1_w1" to="t1_t2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="x12_t1" to=":t1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":t1_w2" to=":t1_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":t1_w2" to="t1_x12" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="l2_t1" to=":t1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":t2_c0" to=":t2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":t2_c1" to=":t2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":t2_c2" to=":t2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":t2_w0" to=":t2_c2" fromLane="0" toLane="0" tl="t2" linkIndex="8" dir="s" state="M"/>
    <connection from=":t2_w0" to="t2_t1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="r2_t2" to=":t2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":t2_w1" to=":t2_c0" fromLane="0" toLane="0" tl="t2" linkIndex="6" dir="s" state="M"/>
    <connection from=":t2_w1" to="t2_r2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="x22_t2" to=":t2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":t2_w2" to=":t2_c1" fromLane="0" toLane="0" tl="t2" linkIndex="7" dir="s" state="M"/>
    <connection from=":t2_w2" to="t2_x22" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="t1_t2" to=":t2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":x11_c0" to=":x11_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":x11_c1" to=":x11_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":x11_c2" to=":x11_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":x11_c3" to=":x11_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":x11_w0" to=":x11_c3" fromLane="0" toLane="0" tl="x11" linkIndex="15" dir="s" state="M"/>
    <connection from=":x11_w0" to="x11_l1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="x12_x11" to=":x11_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":x11_w1" to=":x11_c0" fromLane="0" toLane="0" tl="x11" linkIndex="12" dir="s" state="M"/>
    <connection from=":x11_w1" to="x11_x12" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="x21_x11" to=":x11_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":x11_w2" to=":x11_c1" fromLane="0" toLane="0" tl="x11" linkIndex="13" dir="s" state="M"/>
    <connection from=":x11_w2" to="x11_x21" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="b1_x11" to=":x11_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":x11_w3" to=":x11_c2" fromLane="0" toLane="0" tl="x11" linkIndex="14" dir="s" state="M"/>
    <connection from=":x11_w3" to="x11_b1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="l1_x11" to=":x11_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":x12_c0" to=":x12_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":x12_c1" to=":x12_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":x12_c2" to=":x12_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":x12_c3" to=":x12_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":x12_w0" to=":x12_c3" fromLane="0" toLane="0" tl="x12" linkIndex="15" dir="s" state="M"/>
    <connection from=":x12_w0" to="x12_l2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="t1_x12" to=":x12_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":x12_w1" to=":x12_c0" fromLane="0" toLane="0" tl="x12" linkIndex="12" dir="s" state="M"/>
    <connection from=":x12_w1" to="x12_t1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="x22_x12" to=":x12_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":x12_w2" to=":x12_c1" fromLane="0" toLane="0" tl="x12" linkIndex="13" dir="s" state="M"/>
    <connection from=":x12_w2" to="x12_x22" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="x11_x12" to=":x12_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":x12_w3" to=":x12_c2" fromLane="0" toLane="0" tl="x12" linkIndex="14" dir="s" state="M"/>
    <connection from=":x12_w3" to="x12_x11" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="l2_x12" to=":x12_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":x21_c0" to=":x21_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":x21_c1" to=":x21_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":x21_c2" to=":x21_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":x21_w0" to=":x21_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":x21_w0" to="x21_x11" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="x22_x21" to=":x21_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":x21_w1" to=":x21_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":x21_w1" to="x21_x22" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="r1_x21" to=":x21_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":x21_w2" to=":x21_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":x21_w2" to="x21_r1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="x11_x21" to=":x21_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":x22_c0" to=":x22_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":x22_c1" to=":x22_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":x22_c2" to=":x22_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":x22_c3" to=":x22_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":x22_w0" to=":x22_c3" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":x22_w0" to="x22_x12" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="t2_x22" to=":x22_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":x22_w1" to=":x22_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":x22_w1" to="x22_t2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="r2_x22" to=":x22_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":x22_w2" to=":x22_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":x22_w2" to="x22_r2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="x21_x22" to=":x22_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":x22_w3" to=":x22_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":x22_w3" to="x22_x21" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="x12_x22" to=":x22_w3" fromLane="0" toLane="0" dir="s" state="M"/>
</net>
