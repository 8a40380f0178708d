<?xml version="1.0" encoding="UTF-8"?>

<!-- town02_like.net.xml: built by harness.sumo.netbuild from networks/src/town02_like/ with netconvert 1.28.0, options: offset.disable-normalization sidewalks.guess default.sidewalk-width=2.0 crossings.guess no-turnarounds default.junctions.radius=8 tls.default-type=static junctions.corner-detail=5 output.original-names=false xml-validation=never -->

<net version="1.20" junctionCornerDetail="5" walkingareas="true" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="0.00,0.00,300.00,260.00" origBoundary="0.00,0.00,300.00,260.00" projParameter="!"/>

    <edge id=":b1_0" function="internal">
        <lane id=":b1_0_0" index="0" disallow="pedestrian" speed="8.42" length="11.68" width="3.50" shape="98.25,11.50 97.64,7.23 95.81,4.19 92.77,2.36 92.50,2.32"/>
    </edge>
    <edge id=":b1_1" function="internal">
        <lane id=":b1_1_0" index="0" disallow="pedestrian" speed="9.73" length="17.33" width="3.50" shape="98.25,11.50 99.08,5.70 101.56,1.56 105.70,-0.92 107.50,-1.18"/>
    </edge>
    <edge id=":b1_6" function="internal">
        <lane id=":b1_6_0" index="0" disallow="pedestrian" speed="8.42" length="4.04" width="3.50" shape="92.50,2.32 88.50,1.75"/>
    </edge>
    <edge id=":b1_7" function="internal">
        <lane id=":b1_7_0" index="0" disallow="pedestrian" speed="9.73" length="4.04" width="3.50" shape="107.50,-1.18 111.50,-1.75"/>
    </edge>
    <edge id=":b1_2" function="internal">
        <lane id=":b1_2_0" index="0" disallow="pedestrian" speed="8.42" length="11.68" width="3.50" shape="111.50,1.75 107.23,2.36 104.19,4.19 102.36,7.23 102.32,7.50"/>
    </edge>
    <edge id=":b1_3" function="internal">
        <lane id=":b1_3_0" index="0" disallow="pedestrian" speed="11.11" length="23.00" width="3.50" shape="111.50,1.75 88.50,1.75"/>
    </edge>
    <edge id=":b1_8" function="internal">
        <lane id=":b1_8_0" index="0" disallow="pedestrian" speed="8.42" length="4.04" width="3.50" shape="102.32,7.50 101.75,11.50"/>
    </edge>
    <edge id=":b1_4" function="internal">
        <lane id=":b1_4_0" index="0" disallow="pedestrian" speed="11.11" length="23.00" width="3.50" shape="88.50,-1.75 111.50,-1.75"/>
    </edge>
    <edge id=":b1_5" function="internal">
        <lane id=":b1_5_0" index="0" disallow="pedestrian" speed="9.73" length="5.86" width="3.50" shape="88.50,-1.75 94.30,-0.92"/>
    </edge>
    <edge id=":b1_9" function="internal">
        <lane id=":b1_9_0" index="0" disallow="pedestrian" speed="9.73" length="15.51" width="3.50" shape="94.30,-0.92 98.44,1.56 100.92,5.70 101.75,11.50"/>
    </edge>
    <edge id=":b1_c0" function="crossing" crossingEdges="b1_x11 x11_b1">
        <lane id=":b1_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="103.50,9.50 96.50,9.50" outlineShape="103.60,11.50 96.40,11.50 96.28,9.06 95.76,7.50 104.24,7.50 103.72,9.06"/>
    </edge>
    <edge id=":b1_c1" function="crossing" crossingEdges="b1_r1 r1_b1">
        <lane id=":b1_c1_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="109.50,-3.50 109.50,3.50" outlineShape="111.50,-3.50 111.50,3.50 109.06,3.72 107.50,4.24 107.50,-3.50"/>
    </edge>
    <edge id=":b1_c2" function="crossing" crossingEdges="b1_l1 l1_b1">
        <lane id=":b1_c2_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="90.50,3.50 90.50,-3.50" outlineShape="88.50,3.50 88.50,-3.50 92.50,-3.50 92.50,4.24 90.94,3.72"/>
    </edge>
    <edge id=":b1_w0" function="walkingarea">
        <lane id=":b1_w0_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="88.50,3.50 88.50,5.50 94.50,11.50 96.50,11.50 96.28,9.06 95.61,7.06 94.50,5.50 92.94,4.39 90.94,3.72"/>
    </edge>
    <edge id=":b1_w1" function="walkingarea">
        <lane id=":b1_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="103.50,11.50 105.50,11.50 111.50,5.50 111.50,3.50 109.06,3.72 107.06,4.39 105.50,5.50 104.39,7.06 103.72,9.06"/>
    </edge>
    <edge id=":b1_w2" function="walkingarea">
        <lane id=":b1_w2_0" index="0" allow="pedestrian" speed="2.78" length="14.75" width="4.00" shape="107.50,-3.50 111.50,-3.50 111.50,-5.50 88.50,-5.50 88.50,-3.50 92.50,-3.50"/>
    </edge>
    <edge id=":l1_0" function="internal">
        <lane id=":l1_0_0" index="0" disallow="pedestrian" speed="11.11" length="23.00" width="3.50" shape="-1.75,101.50 -1.75,78.50"/>
    </edge>
    <edge id=":l1_1" function="internal">
        <lane id=":l1_1_0" index="0" disallow="pedestrian" speed="9.73" length="5.86" width="3.50" shape="-1.75,101.50 -0.92,95.70"/>
    </edge>
    <edge id=":l1_6" function="internal">
        <lane id=":l1_6_0" index="0" disallow="pedestrian" speed="9.73" length="15.51" width="3.50" shape="-0.92,95.70 1.56,91.56 5.70,89.08 11.50,88.25"/>
    </edge>
    <edge id=":l1_2" function="internal">
        <lane id=":l1_2_0" index="0" disallow="pedestrian" speed="8.42" length="11.68" width="3.50" shape="11.50,91.75 7.23,92.36 4.19,94.19 2.36,97.23 2.32,97.50"/>
    </edge>
    <edge id=":l1_3" function="internal">
        <lane id=":l1_3_0" index="0" disallow="pedestrian" speed="9.73" length="17.33" width="3.50" shape="11.50,91.75 5.70,90.92 1.56,88.44 -0.92,84.30 -1.18,82.50"/>
    </edge>
    <edge id=":l1_7" function="internal">
        <lane id=":l1_7_0" index="0" disallow="pedestrian" speed="8.42" length="4.04" width="3.50" shape="2.32,97.50 1.75,101.50"/>
    </edge>
    <edge id=":l1_8" function="internal">
        <lane id=":l1_8_0" index="0" disallow="pedestrian" speed="9.73" length="4.04" width="3.50" shape="-1.18,82.50 -1.75,78.50"/>
    </edge>
    <edge id=":l1_4" function="internal">
        <lane id=":l1_4_0" index="0" disallow="pedestrian" speed="8.42" length="11.68" width="3.50" shape="1.75,78.50 2.36,82.77 4.19,85.81 7.23,87.64 7.50,87.68"/>
    </edge>
    <edge id=":l1_5" function="internal">
        <lane id=":l1_5_0" index="0" disallow="pedestrian" speed="11.11" length="23.00" width="3.50" shape="1.75,78.50 1.75,101.50"/>
    </edge>
    <edge id=":l1_9" function="internal">
        <lane id=":l1_9_0" index="0" disallow="pedestrian" speed="8.42" length="4.04" width="3.50" shape="7.50,87.68 11.50,88.25"/>
    </edge>
    <edge id=":l1_c0" function="crossing" crossingEdges="l1_l2 l2_l1">
        <lane id=":l1_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="3.50,99.50 -3.50,99.50" outlineShape="3.50,101.50 -3.50,101.50 -3.50,97.50 4.24,97.50 3.72,99.06"/>
    </edge>
    <edge id=":l1_c1" function="crossing" crossingEdges="l1_x11 x11_l1">
        <lane id=":l1_c1_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="9.50,86.50 9.50,93.50" outlineShape="11.50,86.40 11.50,93.60 9.06,93.72 7.50,94.24 7.50,85.76 9.06,86.28"/>
    </edge>
    <edge id=":l1_c2" function="crossing" crossingEdges="l1_b1 b1_l1">
        <lane id=":l1_c2_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="-3.50,80.50 3.50,80.50" outlineShape="-3.50,78.50 3.50,78.50 3.72,80.94 4.24,82.50 -3.50,82.50"/>
    </edge>
    <edge id=":l1_w0" function="walkingarea">
        <lane id=":l1_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.75" width="4.00" shape="-3.50,82.50 -3.50,78.50 -5.50,78.50 -5.50,101.50 -3.50,101.50 -3.50,97.50"/>
    </edge>
    <edge id=":l1_w1" function="walkingarea">
        <lane id=":l1_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="3.50,101.50 5.50,101.50 11.50,95.50 11.50,93.50 9.06,93.72 7.06,94.39 5.50,95.50 4.39,97.06 3.72,99.06"/>
    </edge>
    <edge id=":l1_w2" function="walkingarea">
        <lane id=":l1_w2_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="11.50,86.50 11.50,84.50 5.50,78.50 3.50,78.50 3.72,80.94 4.39,82.94 5.50,84.50 7.06,85.61 9.06,86.28"/>
    </edge>
    <edge id=":l2_0" function="internal">
        <lane id=":l2_0_0" index="0" disallow="pedestrian" speed="11.11" length="23.00" width="3.50" shape="-1.75,186.50 -1.75,163.50"/>
    </edge>
    <edge id=":l2_1" function="internal">
        <lane id=":l2_1_0" index="0" disallow="pedestrian" speed="9.73" length="5.86" width="3.50" shape="-1.75,186.50 -0.92,180.70"/>
    </edge>
    <edge id=":l2_6" function="internal">
        <lane id=":l2_6_0" index="0" disallow="pedestrian" speed="9.73" length="15.51" width="3.50" shape="-0.92,180.70 1.56,176.56 5.70,174.08 11.50,173.25"/>
    </edge>
    <edge id=":l2_2" function="internal">
        <lane id=":l2_2_0" index="0" disallow="pedestrian" speed="8.42" length="15.72" width="3.50" shape="11.50,176.75 7.23,177.36 4.19,179.19 2.36,182.23 1.75,186.50"/>
    </edge>
    <edge id=":l2_3" function="internal">
        <lane id=":l2_3_0" index="0" disallow="pedestrian" speed="9.73" length="21.37" width="3.50" shape="11.50,176.75 5.70,175.92 1.56,173.44 -0.92,169.30 -1.75,163.50"/>
    </edge>
    <edge id=":l2_4" function="internal">
        <lane id=":l2_4_0" index="0" disallow="pedestrian" speed="8.42" length="11.68" width="3.50" shape="1.75,163.50 2.36,167.77 4.19,170.81 7.23,172.64 7.50,172.68"/>
    </edge>
    <edge id=":l2_5" function="internal">
        <lane id=":l2_5_0" index="0" disallow="pedestrian" speed="11.11" length="23.00" width="3.50" shape="1.75,163.50 1.75,186.50"/>
    </edge>
    <edge id=":l2_7" function="internal">
        <lane id=":l2_7_0" index="0" disallow="pedestrian" speed="8.42" length="4.04" width="3.50" shape="7.50,172.68 11.50,173.25"/>
    </edge>
    <edge id=":l2_c0" function="crossing" crossingEdges="l2_t1 t1_l2">
        <lane id=":l2_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="3.50,184.50 -3.50,184.50" outlineShape="3.50,186.50 -3.50,186.50 -3.50,182.50 4.24,182.50 3.72,184.06"/>
    </edge>
    <edge id=":l2_c1" function="crossing" crossingEdges="l2_x12 x12_l2">
        <lane id=":l2_c1_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="9.50,171.50 9.50,178.50" outlineShape="11.50,171.40 11.50,178.60 9.06,178.72 7.50,179.24 7.50,170.76 9.06,171.28"/>
    </edge>
    <edge id=":l2_c2" function="crossing" crossingEdges="l2_l1 l1_l2">
        <lane id=":l2_c2_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="-3.50,165.50 3.50,165.50" outlineShape="-3.50,163.50 3.50,163.50 3.72,165.94 4.24,167.50 -3.50,167.50"/>
    </edge>
    <edge id=":l2_w0" function="walkingarea">
        <lane id=":l2_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.75" width="4.00" shape="-3.50,167.50 -3.50,163.50 -5.50,163.50 -5.50,186.50 -3.50,186.50 -3.50,182.50"/>
    </edge>
    <edge id=":l2_w1" function="walkingarea">
        <lane id=":l2_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="3.50,186.50 5.50,186.50 11.50,180.50 11.50,178.50 9.06,178.72 7.06,179.39 5.50,180.50 4.39,182.06 3.72,184.06"/>
    </edge>
    <edge id=":l2_w2" function="walkingarea">
        <lane id=":l2_w2_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="11.50,171.50 11.50,169.50 5.50,163.50 3.50,163.50 3.72,165.94 4.39,167.94 5.50,169.50 7.06,170.61 9.06,171.28"/>
    </edge>
    <edge id=":r1_0" function="internal">
        <lane id=":r1_0_0" index="0" disallow="pedestrian" speed="8.42" length="11.68" width="3.50" shape="298.25,101.50 297.64,97.23 295.81,94.19 292.77,92.36 292.50,92.32"/>
    </edge>
    <edge id=":r1_1" function="internal">
        <lane id=":r1_1_0" index="0" disallow="pedestrian" speed="11.11" length="23.00" width="3.50" shape="298.25,101.50 298.25,78.50"/>
    </edge>
    <edge id=":r1_6" function="internal">
        <lane id=":r1_6_0" index="0" disallow="pedestrian" speed="8.42" length="4.04" width="3.50" shape="292.50,92.32 288.50,91.75"/>
    </edge>
    <edge id=":r1_2" function="internal">
        <lane id=":r1_2_0" index="0" disallow="pedestrian" speed="11.11" length="23.00" width="3.50" shape="301.75,78.50 301.75,101.50"/>
    </edge>
    <edge id=":r1_3" function="internal">
        <lane id=":r1_3_0" index="0" disallow="pedestrian" speed="9.73" length="5.86" width="3.50" shape="301.75,78.50 300.92,84.30"/>
    </edge>
    <edge id=":r1_7" function="internal">
        <lane id=":r1_7_0" index="0" disallow="pedestrian" speed="9.73" length="15.51" width="3.50" shape="300.92,84.30 298.44,88.44 294.30,90.92 288.50,91.75"/>
    </edge>
    <edge id=":r1_4" function="internal">
        <lane id=":r1_4_0" index="0" disallow="pedestrian" speed="8.42" length="15.72" width="3.50" shape="288.50,88.25 292.77,87.64 295.81,85.81 297.64,82.77 298.25,78.50"/>
    </edge>
    <edge id=":r1_5" function="internal">
        <lane id=":r1_5_0" index="0" disallow="pedestrian" speed="9.73" length="21.37" width="3.50" shape="288.50,88.25 294.30,89.08 298.44,91.56 300.92,95.70 301.75,101.50"/>
    </edge>
    <edge id=":r1_c0" function="crossing" crossingEdges="r1_r2 r2_r1">
        <lane id=":r1_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="303.50,99.50 296.50,99.50" outlineShape="303.50,101.50 296.50,101.50 296.28,99.06 295.76,97.50 303.50,97.50"/>
    </edge>
    <edge id=":r1_c1" function="crossing" crossingEdges="r1_b1 b1_r1">
        <lane id=":r1_c1_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="296.50,80.50 303.50,80.50" outlineShape="296.50,78.50 303.50,78.50 303.50,82.50 295.76,82.50 296.28,80.94"/>
    </edge>
    <edge id=":r1_c2" function="crossing" crossingEdges="r1_x21 x21_r1">
        <lane id=":r1_c2_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="290.50,93.50 290.50,86.50" outlineShape="288.50,93.60 288.50,86.40 290.94,86.28 292.50,85.76 292.50,94.24 290.94,93.72"/>
    </edge>
    <edge id=":r1_w0" function="walkingarea">
        <lane id=":r1_w0_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="288.50,93.50 288.50,95.50 294.50,101.50 296.50,101.50 296.28,99.06 295.61,97.06 294.50,95.50 292.94,94.39 290.94,93.72"/>
    </edge>
    <edge id=":r1_w1" function="walkingarea">
        <lane id=":r1_w1_0" index="0" allow="pedestrian" speed="2.78" length="14.75" width="4.00" shape="303.50,97.50 303.50,101.50 305.50,101.50 305.50,78.50 303.50,78.50 303.50,82.50"/>
    </edge>
    <edge id=":r1_w2" function="walkingarea">
        <lane id=":r1_w2_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="296.50,78.50 294.50,78.50 288.50,84.50 288.50,86.50 290.94,86.28 292.94,85.61 294.50,84.50 295.61,82.94 296.28,80.94"/>
    </edge>
    <edge id=":r2_0" function="internal">
        <lane id=":r2_0_0" index="0" disallow="pedestrian" speed="8.42" length="11.68" width="3.50" shape="298.25,186.50 297.64,182.23 295.81,179.19 292.77,177.36 292.50,177.32"/>
    </edge>
    <edge id=":r2_1" function="internal">
        <lane id=":r2_1_0" index="0" disallow="pedestrian" speed="11.11" length="23.00" width="3.50" shape="298.25,186.50 298.25,163.50"/>
    </edge>
    <edge id=":r2_6" function="internal">
        <lane id=":r2_6_0" index="0" disallow="pedestrian" speed="8.42" length="4.04" width="3.50" shape="292.50,177.32 288.50,176.75"/>
    </edge>
    <edge id=":r2_2" function="internal">
        <lane id=":r2_2_0" index="0" disallow="pedestrian" speed="11.11" length="23.00" width="3.50" shape="301.75,163.50 301.75,186.50"/>
    </edge>
    <edge id=":r2_3" function="internal">
        <lane id=":r2_3_0" index="0" disallow="pedestrian" speed="9.73" length="5.86" width="3.50" shape="301.75,163.50 300.92,169.30"/>
    </edge>
    <edge id=":r2_7" function="internal">
        <lane id=":r2_7_0" index="0" disallow="pedestrian" speed="9.73" length="15.51" width="3.50" shape="300.92,169.30 298.44,173.44 294.30,175.92 288.50,176.75"/>
    </edge>
    <edge id=":r2_4" function="internal">
        <lane id=":r2_4_0" index="0" disallow="pedestrian" speed="8.42" length="11.68" width="3.50" shape="288.50,173.25 292.77,172.64 295.81,170.81 297.64,167.77 297.68,167.50"/>
    </edge>
    <edge id=":r2_5" function="internal">
        <lane id=":r2_5_0" index="0" disallow="pedestrian" speed="9.73" length="17.33" width="3.50" shape="288.50,173.25 294.30,174.08 298.44,176.56 300.92,180.70 301.18,182.50"/>
    </edge>
    <edge id=":r2_8" function="internal">
        <lane id=":r2_8_0" index="0" disallow="pedestrian" speed="8.42" length="4.04" width="3.50" shape="297.68,167.50 298.25,163.50"/>
    </edge>
    <edge id=":r2_9" function="internal">
        <lane id=":r2_9_0" index="0" disallow="pedestrian" speed="9.73" length="4.04" width="3.50" shape="301.18,182.50 301.75,186.50"/>
    </edge>
    <edge id=":r2_c0" function="crossing" crossingEdges="r2_t2 t2_r2">
        <lane id=":r2_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="303.50,184.50 296.50,184.50" outlineShape="303.50,186.50 296.50,186.50 296.28,184.06 295.76,182.50 303.50,182.50"/>
    </edge>
    <edge id=":r2_c1" function="crossing" crossingEdges="r2_r1 r1_r2">
        <lane id=":r2_c1_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="296.50,165.50 303.50,165.50" outlineShape="296.50,163.50 303.50,163.50 303.50,167.50 295.76,167.50 296.28,165.94"/>
    </edge>
    <edge id=":r2_c2" function="crossing" crossingEdges="r2_x22 x22_r2">
        <lane id=":r2_c2_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="290.50,178.50 290.50,171.50" outlineShape="288.50,178.60 288.50,171.40 290.94,171.28 292.50,170.76 292.50,179.24 290.94,178.72"/>
    </edge>
    <edge id=":r2_w0" function="walkingarea">
        <lane id=":r2_w0_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="288.50,178.50 288.50,180.50 294.50,186.50 296.50,186.50 296.28,184.06 295.61,182.06 294.50,180.50 292.94,179.39 290.94,178.72"/>
    </edge>
    <edge id=":r2_w1" function="walkingarea">
        <lane id=":r2_w1_0" index="0" allow="pedestrian" speed="2.78" length="14.75" width="4.00" shape="303.50,182.50 303.50,186.50 305.50,186.50 305.50,163.50 303.50,163.50 303.50,167.50"/>
    </edge>
    <edge id=":r2_w2" function="walkingarea">
        <lane id=":r2_w2_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="296.50,163.50 294.50,163.50 288.50,169.50 288.50,171.50 290.94,171.28 292.94,170.61 294.50,169.50 295.61,167.94 296.28,165.94"/>
    </edge>
    <edge id=":t1_0" function="internal">
        <lane id=":t1_0_0" index="0" disallow="pedestrian" speed="11.11" length="23.00" width="3.50" shape="111.50,261.75 88.50,261.75"/>
    </edge>
    <edge id=":t1_1" function="internal">
        <lane id=":t1_1_0" index="0" disallow="pedestrian" speed="9.73" length="5.86" width="3.50" shape="111.50,261.75 105.70,260.92"/>
    </edge>
    <edge id=":t1_6" function="internal">
        <lane id=":t1_6_0" index="0" disallow="pedestrian" speed="9.73" length="15.51" width="3.50" shape="105.70,260.92 101.56,258.44 99.08,254.30 98.25,248.50"/>
    </edge>
    <edge id=":t1_2" function="internal">
        <lane id=":t1_2_0" index="0" disallow="pedestrian" speed="8.42" length="15.72" width="3.50" shape="101.75,248.50 102.36,252.77 104.19,255.81 107.23,257.64 111.50,258.25"/>
    </edge>
    <edge id=":t1_3" function="internal">
        <lane id=":t1_3_0" index="0" disallow="pedestrian" speed="9.73" length="21.37" width="3.50" shape="101.75,248.50 100.92,254.30 98.44,258.44 94.30,260.92 88.50,261.75"/>
    </edge>
    <edge id=":t1_4" function="internal">
        <lane id=":t1_4_0" index="0" disallow="pedestrian" speed="8.42" length="11.68" width="3.50" shape="88.50,258.25 92.77,257.64 95.81,255.81 97.64,252.77 97.68,252.50"/>
    </edge>
    <edge id=":t1_5" function="internal">
        <lane id=":t1_5_0" index="0" disallow="pedestrian" speed="11.11" length="23.00" width="3.50" shape="88.50,258.25 111.50,258.25"/>
    </edge>
    <edge id=":t1_7" function="internal">
        <lane id=":t1_7_0" index="0" disallow="pedestrian" speed="8.42" length="4.04" width="3.50" shape="97.68,252.50 98.25,248.50"/>
    </edge>
    <edge id=":t1_c0" function="crossing" crossingEdges="t1_t2 t2_t1">
        <lane id=":t1_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="109.50,256.50 109.50,263.50" outlineShape="111.50,256.50 111.50,263.50 107.50,263.50 107.50,255.76 109.06,256.28"/>
    </edge>
    <edge id=":t1_c1" function="crossing" crossingEdges="t1_x12 x12_t1">
        <lane id=":t1_c1_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="96.50,250.50 103.50,250.50" outlineShape="96.40,248.50 103.60,248.50 103.72,250.94 104.24,252.50 95.76,252.50 96.28,250.94"/>
    </edge>
    <edge id=":t1_c2" function="crossing" crossingEdges="t1_l2 l2_t1">
        <lane id=":t1_c2_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="90.50,263.50 90.50,256.50" outlineShape="88.50,263.50 88.50,256.50 90.94,256.28 92.50,255.76 92.50,263.50"/>
    </edge>
    <edge id=":t1_w0" function="walkingarea">
        <lane id=":t1_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.75" width="4.00" shape="92.50,263.50 88.50,263.50 88.50,265.50 111.50,265.50 111.50,263.50 107.50,263.50"/>
    </edge>
    <edge id=":t1_w1" function="walkingarea">
        <lane id=":t1_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="111.50,256.50 111.50,254.50 105.50,248.50 103.50,248.50 103.72,250.94 104.39,252.94 105.50,254.50 107.06,255.61 109.06,256.28"/>
    </edge>
    <edge id=":t1_w2" function="walkingarea">
        <lane id=":t1_w2_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="96.50,248.50 94.50,248.50 88.50,254.50 88.50,256.50 90.94,256.28 92.94,255.61 94.50,254.50 95.61,252.94 96.28,250.94"/>
    </edge>
    <edge id=":t2_0" function="internal">
        <lane id=":t2_0_0" index="0" disallow="pedestrian" speed="11.11" length="23.00" width="3.50" shape="211.50,261.75 188.50,261.75"/>
    </edge>
    <edge id=":t2_1" function="internal">
        <lane id=":t2_1_0" index="0" disallow="pedestrian" speed="9.73" length="5.86" width="3.50" shape="211.50,261.75 205.70,260.92"/>
    </edge>
    <edge id=":t2_6" function="internal">
        <lane id=":t2_6_0" index="0" disallow="pedestrian" speed="9.73" length="15.51" width="3.50" shape="205.70,260.92 201.56,258.44 199.08,254.30 198.25,248.50"/>
    </edge>
    <edge id=":t2_2" function="internal">
        <lane id=":t2_2_0" index="0" disallow="pedestrian" speed="8.42" length="11.68" width="3.50" shape="201.75,248.50 202.36,252.77 204.19,255.81 207.23,257.64 207.50,257.68"/>
    </edge>
    <edge id=":t2_3" function="internal">
        <lane id=":t2_3_0" index="0" disallow="pedestrian" speed="9.73" length="17.33" width="3.50" shape="201.75,248.50 200.92,254.30 198.44,258.44 194.30,260.92 192.50,261.18"/>
    </edge>
    <edge id=":t2_7" function="internal">
        <lane id=":t2_7_0" index="0" disallow="pedestrian" speed="8.42" length="4.04" width="3.50" shape="207.50,257.68 211.50,258.25"/>
    </edge>
    <edge id=":t2_8" function="internal">
        <lane id=":t2_8_0" index="0" disallow="pedestrian" speed="9.73" length="4.04" width="3.50" shape="192.50,261.18 188.50,261.75"/>
    </edge>
    <edge id=":t2_4" function="internal">
        <lane id=":t2_4_0" index="0" disallow="pedestrian" speed="8.42" length="11.68" width="3.50" shape="188.50,258.25 192.77,257.64 195.81,255.81 197.64,252.77 197.68,252.50"/>
    </edge>
    <edge id=":t2_5" function="internal">
        <lane id=":t2_5_0" index="0" disallow="pedestrian" speed="11.11" length="23.00" width="3.50" shape="188.50,258.25 211.50,258.25"/>
    </edge>
    <edge id=":t2_9" function="internal">
        <lane id=":t2_9_0" index="0" disallow="pedestrian" speed="8.42" length="4.04" width="3.50" shape="197.68,252.50 198.25,248.50"/>
    </edge>
    <edge id=":t2_c0" function="crossing" crossingEdges="t2_r2 r2_t2">
        <lane id=":t2_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="209.50,256.50 209.50,263.50" outlineShape="211.50,256.50 211.50,263.50 207.50,263.50 207.50,255.76 209.06,256.28"/>
    </edge>
    <edge id=":t2_c1" function="crossing" crossingEdges="t2_x22 x22_t2">
        <lane id=":t2_c1_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="196.50,250.50 203.50,250.50" outlineShape="196.40,248.50 203.60,248.50 203.72,250.94 204.24,252.50 195.76,252.50 196.28,250.94"/>
    </edge>
    <edge id=":t2_c2" function="crossing" crossingEdges="t2_t1 t1_t2">
        <lane id=":t2_c2_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="190.50,263.50 190.50,256.50" outlineShape="188.50,263.50 188.50,256.50 190.94,256.28 192.50,255.76 192.50,263.50"/>
    </edge>
    <edge id=":t2_w0" function="walkingarea">
        <lane id=":t2_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.75" width="4.00" shape="192.50,263.50 188.50,263.50 188.50,265.50 211.50,265.50 211.50,263.50 207.50,263.50"/>
    </edge>
    <edge id=":t2_w1" function="walkingarea">
        <lane id=":t2_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="211.50,256.50 211.50,254.50 205.50,248.50 203.50,248.50 203.72,250.94 204.39,252.94 205.50,254.50 207.06,255.61 209.06,256.28"/>
    </edge>
    <edge id=":t2_w2" function="walkingarea">
        <lane id=":t2_w2_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="196.50,248.50 194.50,248.50 188.50,254.50 188.50,256.50 190.94,256.28 192.94,255.61 194.50,254.50 195.61,252.94 196.28,250.94"/>
    </edge>
    <edge id=":x11_0" function="internal">
        <lane id=":x11_0_0" index="0" disallow="pedestrian" speed="8.42" length="11.68" width="3.50" shape="98.25,101.50 97.64,97.23 95.81,94.19 92.77,92.36 92.50,92.32"/>
    </edge>
    <edge id=":x11_1" function="internal">
        <lane id=":x11_1_0" index="0" disallow="pedestrian" speed="11.11" length="23.00" width="3.50" shape="98.25,101.50 98.25,78.50"/>
    </edge>
    <edge id=":x11_2" function="internal">
        <lane id=":x11_2_0" index="0" disallow="pedestrian" speed="9.73" length="5.86" width="3.50" shape="98.25,101.50 99.08,95.70"/>
    </edge>
    <edge id=":x11_12" function="internal">
        <lane id=":x11_12_0" index="0" disallow="pedestrian" speed="8.42" length="4.04" width="3.50" shape="92.50,92.32 88.50,91.75"/>
    </edge>
    <edge id=":x11_13" function="internal">
        <lane id=":x11_13_0" index="0" disallow="pedestrian" speed="9.73" length="15.51" width="3.50" shape="99.08,95.70 101.56,91.56 105.70,89.08 111.50,88.25"/>
    </edge>
    <edge id=":x11_3" function="internal">
        <lane id=":x11_3_0" index="0" disallow="pedestrian" speed="8.42" length="11.68" width="3.50" shape="111.50,91.75 107.23,92.36 104.19,94.19 102.36,97.23 102.32,97.50"/>
    </edge>
    <edge id=":x11_4" function="internal">
        <lane id=":x11_4_0" index="0" disallow="pedestrian" speed="11.11" length="23.00" width="3.50" shape="111.50,91.75 88.50,91.75"/>
    </edge>
    <edge id=":x11_5" function="internal">
        <lane id=":x11_5_0" index="0" disallow="pedestrian" speed="9.73" length="5.86" width="3.50" shape="111.50,91.75 105.70,90.92"/>
    </edge>
    <edge id=":x11_14" function="internal">
        <lane id=":x11_14_0" index="0" disallow="pedestrian" speed="8.42" length="4.04" width="3.50" shape="102.32,97.50 101.75,101.50"/>
    </edge>
    <edge id=":x11_15" function="internal">
        <lane id=":x11_15_0" index="0" disallow="pedestrian" speed="9.73" length="15.51" width="3.50" shape="105.70,90.92 101.56,88.44 99.08,84.30 98.25,78.50"/>
    </edge>
    <edge id=":x11_6" function="internal">
        <lane id=":x11_6_0" index="0" disallow="pedestrian" speed="8.42" length="11.68" width="3.50" shape="101.75,78.50 102.36,82.77 104.19,85.81 107.23,87.64 107.50,87.68"/>
    </edge>
    <edge id=":x11_7" function="internal">
        <lane id=":x11_7_0" index="0" disallow="pedestrian" speed="11.11" length="23.00" width="3.50" shape="101.75,78.50 101.75,101.50"/>
    </edge>
    <edge id=":x11_8" function="internal">
        <lane id=":x11_8_0" index="0" disallow="pedestrian" speed="9.73" length="5.86" width="3.50" shape="101.75,78.50 100.92,84.30"/>
    </edge>
    <edge id=":x11_16" function="internal">
        <lane id=":x11_16_0" index="0" disallow="pedestrian" speed="8.42" length="4.04" width="3.50" shape="107.50,87.68 111.50,88.25"/>
    </edge>
    <edge id=":x11_17" function="internal">
        <lane id=":x11_17_0" index="0" disallow="pedestrian" speed="9.73" length="15.51" width="3.50" shape="100.92,84.30 98.44,88.44 94.30,90.92 88.50,91.75"/>
    </edge>
    <edge id=":x11_9" function="internal">
        <lane id=":x11_9_0" index="0" disallow="pedestrian" speed="8.42" length="11.68" width="3.50" shape="88.50,88.25 92.77,87.64 95.81,85.81 97.64,82.77 97.68,82.50"/>
    </edge>
    <edge id=":x11_10" function="internal">
        <lane id=":x11_10_0" index="0" disallow="pedestrian" speed="11.11" length="23.00" width="3.50" shape="88.50,88.25 111.50,88.25"/>
    </edge>
    <edge id=":x11_11" function="internal">
        <lane id=":x11_11_0" index="0" disallow="pedestrian" speed="9.73" length="5.86" width="3.50" shape="88.50,88.25 94.30,89.08"/>
    </edge>
    <edge id=":x11_18" function="internal">
        <lane id=":x11_18_0" index="0" disallow="pedestrian" speed="8.42" length="4.04" width="3.50" shape="97.68,82.50 98.25,78.50"/>
    </edge>
    <edge id=":x11_19" function="internal">
        <lane id=":x11_19_0" index="0" disallow="pedestrian" speed="9.73" length="15.51" width="3.50" shape="94.30,89.08 98.44,91.56 100.92,95.70 101.75,101.50"/>
    </edge>
    <edge id=":x11_c0" function="crossing" crossingEdges="x11_x12 x12_x11">
        <lane id=":x11_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="103.50,99.50 96.50,99.50" outlineShape="103.60,101.50 96.40,101.50 96.28,99.06 95.76,97.50 104.24,97.50 103.72,99.06"/>
    </edge>
    <edge id=":x11_c1" function="crossing" crossingEdges="x11_x21 x21_x11">
        <lane id=":x11_c1_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="109.50,86.50 109.50,93.50" outlineShape="111.50,86.40 111.50,93.60 109.06,93.72 107.50,94.24 107.50,85.76 109.06,86.28"/>
    </edge>
    <edge id=":x11_c2" function="crossing" crossingEdges="x11_b1 b1_x11">
        <lane id=":x11_c2_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="96.50,80.50 103.50,80.50" outlineShape="96.40,78.50 103.60,78.50 103.72,80.94 104.24,82.50 95.76,82.50 96.28,80.94"/>
    </edge>
    <edge id=":x11_c3" function="crossing" crossingEdges="x11_l1 l1_x11">
        <lane id=":x11_c3_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="90.50,93.50 90.50,86.50" outlineShape="88.50,93.60 88.50,86.40 90.94,86.28 92.50,85.76 92.50,94.24 90.94,93.72"/>
    </edge>
    <edge id=":x11_w0" function="walkingarea">
        <lane id=":x11_w0_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="88.50,93.50 88.50,95.50 94.50,101.50 96.50,101.50 96.28,99.06 95.61,97.06 94.50,95.50 92.94,94.39 90.94,93.72"/>
    </edge>
    <edge id=":x11_w1" function="walkingarea">
        <lane id=":x11_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="103.50,101.50 105.50,101.50 111.50,95.50 111.50,93.50 109.06,93.72 107.06,94.39 105.50,95.50 104.39,97.06 103.72,99.06"/>
    </edge>
    <edge id=":x11_w2" function="walkingarea">
        <lane id=":x11_w2_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="111.50,86.50 111.50,84.50 105.50,78.50 103.50,78.50 103.72,80.94 104.39,82.94 105.50,84.50 107.06,85.61 109.06,86.28"/>
    </edge>
    <edge id=":x11_w3" function="walkingarea">
        <lane id=":x11_w3_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="96.50,78.50 94.50,78.50 88.50,84.50 88.50,86.50 90.94,86.28 92.94,85.61 94.50,84.50 95.61,82.94 96.28,80.94"/>
    </edge>
    <edge id=":x12_0" function="internal">
        <lane id=":x12_0_0" index="0" disallow="pedestrian" speed="8.42" length="11.68" width="3.50" shape="98.25,186.50 97.64,182.23 95.81,179.19 92.77,177.36 92.50,177.32"/>
    </edge>
    <edge id=":x12_1" function="internal">
        <lane id=":x12_1_0" index="0" disallow="pedestrian" speed="11.11" length="23.00" width="3.50" shape="98.25,186.50 98.25,163.50"/>
    </edge>
    <edge id=":x12_2" function="internal">
        <lane id=":x12_2_0" index="0" disallow="pedestrian" speed="9.73" length="5.86" width="3.50" shape="98.25,186.50 99.08,180.70"/>
    </edge>
    <edge id=":x12_12" function="internal">
        <lane id=":x12_12_0" index="0" disallow="pedestrian" speed="8.42" length="4.04" width="3.50" shape="92.50,177.32 88.50,176.75"/>
    </edge>
    <edge id=":x12_13" function="internal">
        <lane id=":x12_13_0" index="0" disallow="pedestrian" speed="9.73" length="15.51" width="3.50" shape="99.08,180.70 101.56,176.56 105.70,174.08 111.50,173.25"/>
    </edge>
    <edge id=":x12_3" function="internal">
        <lane id=":x12_3_0" index="0" disallow="pedestrian" speed="8.42" length="11.68" width="3.50" shape="111.50,176.75 107.23,177.36 104.19,179.19 102.36,182.23 102.32,182.50"/>
    </edge>
    <edge id=":x12_4" function="internal">
        <lane id=":x12_4_0" index="0" disallow="pedestrian" speed="11.11" length="23.00" width="3.50" shape="111.50,176.75 88.50,176.75"/>
    </edge>
    <edge id=":x12_5" function="internal">
        <lane id=":x12_5_0" index="0" disallow="pedestrian" speed="9.73" length="5.86" width="3.50" shape="111.50,176.75 105.70,175.92"/>
    </edge>
    <edge id=":x12_14" function="internal">
        <lane id=":x12_14_0" index="0" disallow="pedestrian" speed="8.42" length="4.04" width="3.50" shape="102.32,182.50 101.75,186.50"/>
    </edge>
    <edge id=":x12_15" function="internal">
        <lane id=":x12_15_0" index="0" disallow="pedestrian" speed="9.73" length="15.51" width="3.50" shape="105.70,175.92 101.56,173.44 99.08,169.30 98.25,163.50"/>
    </edge>
    <edge id=":x12_6" function="internal">
        <lane id=":x12_6_0" index="0" disallow="pedestrian" speed="8.42" length="11.68" width="3.50" shape="101.75,163.50 102.36,167.77 104.19,170.81 107.23,172.64 107.50,172.68"/>
    </edge>
    <edge id=":x12_7" function="internal">
        <lane id=":x12_7_0" index="0" disallow="pedestrian" speed="11.11" length="23.00" width="3.50" shape="101.75,163.50 101.75,186.50"/>
    </edge>
    <edge id=":x12_8" function="internal">
        <lane id=":x12_8_0" index="0" disallow="pedestrian" speed="9.73" length="5.86" width="3.50" shape="101.75,163.50 100.92,169.30"/>
    </edge>
    <edge id=":x12_16" function="internal">
        <lane id=":x12_16_0" index="0" disallow="pedestrian" speed="8.42" length="4.04" width="3.50" shape="107.50,172.68 111.50,173.25"/>
    </edge>
    <edge id=":x12_17" function="internal">
        <lane id=":x12_17_0" index="0" disallow="pedestrian" speed="9.73" length="15.51" width="3.50" shape="100.92,169.30 98.44,173.44 94.30,175.92 88.50,176.75"/>
    </edge>
    <edge id=":x12_9" function="internal">
        <lane id=":x12_9_0" index="0" disallow="pedestrian" speed="8.42" length="11.68" width="3.50" shape="88.50,173.25 92.77,172.64 95.81,170.81 97.64,167.77 97.68,167.50"/>
    </edge>
    <edge id=":x12_10" function="internal">
        <lane id=":x12_10_0" index="0" disallow="pedestrian" speed="11.11" length="23.00" width="3.50" shape="88.50,173.25 111.50,173.25"/>
    </edge>
    <edge id=":x12_11" function="internal">
        <lane id=":x12_11_0" index="0" disallow="pedestrian" speed="9.73" length="5.86" width="3.50" shape="88.50,173.25 94.30,174.08"/>
    </edge>
    <edge id=":x12_18" function="internal">
        <lane id=":x12_18_0" index="0" disallow="pedestrian" speed="8.42" length="4.04" width="3.50" shape="97.68,167.50 98.25,163.50"/>
    </edge>
    <edge id=":x12_19" function="internal">
        <lane id=":x12_19_0" index="0" disallow="pedestrian" speed="9.73" length="15.51" width="3.50" shape="94.30,174.08 98.44,176.56 100.92,180.70 101.75,186.50"/>
    </edge>
    <edge id=":x12_c0" function="crossing" crossingEdges="x12_t1 t1_x12">
        <lane id=":x12_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="103.50,184.50 96.50,184.50" outlineShape="103.60,186.50 96.40,186.50 96.28,184.06 95.76,182.50 104.24,182.50 103.72,184.06"/>
    </edge>
    <edge id=":x12_c1" function="crossing" crossingEdges="x12_x22 x22_x12">
        <lane id=":x12_c1_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="109.50,171.50 109.50,178.50" outlineShape="111.50,171.40 111.50,178.60 109.06,178.72 107.50,179.24 107.50,170.76 109.06,171.28"/>
    </edge>
    <edge id=":x12_c2" function="crossing" crossingEdges="x12_x11 x11_x12">
        <lane id=":x12_c2_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="96.50,165.50 103.50,165.50" outlineShape="96.40,163.50 103.60,163.50 103.72,165.94 104.24,167.50 95.76,167.50 96.28,165.94"/>
    </edge>
    <edge id=":x12_c3" function="crossing" crossingEdges="x12_l2 l2_x12">
        <lane id=":x12_c3_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="90.50,178.50 90.50,171.50" outlineShape="88.50,178.60 88.50,171.40 90.94,171.28 92.50,170.76 92.50,179.24 90.94,178.72"/>
    </edge>
    <edge id=":x12_w0" function="walkingarea">
        <lane id=":x12_w0_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="88.50,178.50 88.50,180.50 94.50,186.50 96.50,186.50 96.28,184.06 95.61,182.06 94.50,180.50 92.94,179.39 90.94,178.72"/>
    </edge>
    <edge id=":x12_w1" function="walkingarea">
        <lane id=":x12_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="103.50,186.50 105.50,186.50 111.50,180.50 111.50,178.50 109.06,178.72 107.06,179.39 105.50,180.50 104.39,182.06 103.72,184.06"/>
    </edge>
    <edge id=":x12_w2" function="walkingarea">
        <lane id=":x12_w2_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="111.50,171.50 111.50,169.50 105.50,163.50 103.50,163.50 103.72,165.94 104.39,167.94 105.50,169.50 107.06,170.61 109.06,171.28"/>
    </edge>
    <edge id=":x12_w3" function="walkingarea">
        <lane id=":x12_w3_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="96.50,163.50 94.50,163.50 88.50,169.50 88.50,171.50 90.94,171.28 92.94,170.61 94.50,169.50 95.61,167.94 96.28,165.94"/>
    </edge>
    <edge id=":x21_0" function="internal">
        <lane id=":x21_0_0" index="0" disallow="pedestrian" speed="8.42" length="15.72" width="3.50" shape="198.25,101.50 197.64,97.23 195.81,94.19 192.77,92.36 188.50,91.75"/>
    </edge>
    <edge id=":x21_1" function="internal">
        <lane id=":x21_1_0" index="0" disallow="pedestrian" speed="9.73" length="21.37" width="3.50" shape="198.25,101.50 199.08,95.70 201.56,91.56 205.70,89.08 211.50,88.25"/>
    </edge>
    <edge id=":x21_2" function="internal">
        <lane id=":x21_2_0" index="0" disallow="pedestrian" speed="8.42" length="11.68" width="3.50" shape="211.50,91.75 207.23,92.36 204.19,94.19 202.36,97.23 202.32,97.50"/>
    </edge>
    <edge id=":x21_3" function="internal">
        <lane id=":x21_3_0" index="0" disallow="pedestrian" speed="11.11" length="23.00" width="3.50" shape="211.50,91.75 188.50,91.75"/>
    </edge>
    <edge id=":x21_6" function="internal">
        <lane id=":x21_6_0" index="0" disallow="pedestrian" speed="8.42" length="4.04" width="3.50" shape="202.32,97.50 201.75,101.50"/>
    </edge>
    <edge id=":x21_4" function="internal">
        <lane id=":x21_4_0" index="0" disallow="pedestrian" speed="11.11" length="23.00" width="3.50" shape="188.50,88.25 211.50,88.25"/>
    </edge>
    <edge id=":x21_5" function="internal">
        <lane id=":x21_5_0" index="0" disallow="pedestrian" speed="9.73" length="5.86" width="3.50" shape="188.50,88.25 194.30,89.08"/>
    </edge>
    <edge id=":x21_7" function="internal">
        <lane id=":x21_7_0" index="0" disallow="pedestrian" speed="9.73" length="15.51" width="3.50" shape="194.30,89.08 198.44,91.56 200.92,95.70 201.75,101.50"/>
    </edge>
    <edge id=":x21_c0" function="crossing" crossingEdges="x21_x22 x22_x21">
        <lane id=":x21_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="203.50,99.50 196.50,99.50" outlineShape="203.60,101.50 196.40,101.50 196.28,99.06 195.76,97.50 204.24,97.50 203.72,99.06"/>
    </edge>
    <edge id=":x21_c1" function="crossing" crossingEdges="x21_r1 r1_x21">
        <lane id=":x21_c1_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="209.50,86.50 209.50,93.50" outlineShape="211.50,86.40 211.50,93.60 209.06,93.72 207.50,94.24 207.50,86.50"/>
    </edge>
    <edge id=":x21_c2" function="crossing" crossingEdges="x21_x11 x11_x21">
        <lane id=":x21_c2_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="190.50,93.50 190.50,86.50" outlineShape="188.50,93.60 188.50,86.40 192.50,86.50 192.50,94.24 190.94,93.72"/>
    </edge>
    <edge id=":x21_w0" function="walkingarea">
        <lane id=":x21_w0_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="188.50,93.50 188.50,95.50 194.50,101.50 196.50,101.50 196.28,99.06 195.61,97.06 194.50,95.50 192.94,94.39 190.94,93.72"/>
    </edge>
    <edge id=":x21_w1" function="walkingarea">
        <lane id=":x21_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="203.50,101.50 205.50,101.50 211.50,95.50 211.50,93.50 209.06,93.72 207.06,94.39 205.50,95.50 204.39,97.06 203.72,99.06"/>
    </edge>
    <edge id=":x21_w2" function="walkingarea">
        <lane id=":x21_w2_0" index="0" allow="pedestrian" speed="2.78" length="14.75" width="4.00" shape="207.50,86.50 211.50,86.50 211.50,84.50 188.50,84.50 188.50,86.50 192.50,86.50"/>
    </edge>
    <edge id=":x22_0" function="internal">
        <lane id=":x22_0_0" index="0" disallow="pedestrian" speed="8.42" length="15.72" width="3.50" shape="198.25,186.50 197.64,182.23 195.81,179.19 192.77,177.36 188.50,176.75"/>
    </edge>
    <edge id=":x22_1" function="internal">
        <lane id=":x22_1_0" index="0" disallow="pedestrian" speed="11.11" length="23.00" width="3.50" shape="198.25,186.50 198.25,163.50"/>
    </edge>
    <edge id=":x22_2" function="internal">
        <lane id=":x22_2_0" index="0" disallow="pedestrian" speed="9.73" length="21.37" width="3.50" shape="198.25,186.50 199.08,180.70 201.56,176.56 205.70,174.08 211.50,173.25"/>
    </edge>
    <edge id=":x22_3" function="internal">
        <lane id=":x22_3_0" index="0" disallow="pedestrian" speed="8.42" length="15.72" width="3.50" shape="211.50,176.75 207.23,177.36 204.19,179.19 202.36,182.23 201.75,186.50"/>
    </edge>
    <edge id=":x22_4" function="internal">
        <lane id=":x22_4_0" index="0" disallow="pedestrian" speed="11.11" length="23.00" width="3.50" shape="211.50,176.75 188.50,176.75"/>
    </edge>
    <edge id=":x22_5" function="internal">
        <lane id=":x22_5_0" index="0" disallow="pedestrian" speed="9.73" length="21.37" width="3.50" shape="211.50,176.75 205.70,175.92 201.56,173.44 199.08,169.30 198.25,163.50"/>
    </edge>
    <edge id=":x22_6" function="internal">
        <lane id=":x22_6_0" index="0" disallow="pedestrian" speed="8.42" length="15.72" width="3.50" shape="201.75,163.50 202.36,167.77 204.19,170.81 207.23,172.64 211.50,173.25"/>
    </edge>
    <edge id=":x22_7" function="internal">
        <lane id=":x22_7_0" index="0" disallow="pedestrian" speed="11.11" length="23.00" width="3.50" shape="201.75,163.50 201.75,186.50"/>
    </edge>
    <edge id=":x22_8" function="internal">
        <lane id=":x22_8_0" index="0" disallow="pedestrian" speed="9.73" length="21.37" width="3.50" shape="201.75,163.50 200.92,169.30 198.44,173.44 194.30,175.92 188.50,176.75"/>
    </edge>
    <edge id=":x22_9" function="internal">
        <lane id=":x22_9_0" index="0" disallow="pedestrian" speed="8.42" length="15.72" width="3.50" shape="188.50,173.25 192.77,172.64 195.81,170.81 197.64,167.77 198.25,163.50"/>
    </edge>
    <edge id=":x22_10" function="internal">
        <lane id=":x22_10_0" index="0" disallow="pedestrian" speed="11.11" length="23.00" width="3.50" shape="188.50,173.25 211.50,173.25"/>
    </edge>
    <edge id=":x22_11" function="internal">
        <lane id=":x22_11_0" index="0" disallow="pedestrian" speed="9.73" length="21.37" width="3.50" shape="188.50,173.25 194.30,174.08 198.44,176.56 200.92,180.70 201.75,186.50"/>
    </edge>
    <edge id=":x22_c0" function="crossing" crossingEdges="x22_t2 t2_x22">
        <lane id=":x22_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="203.50,184.50 196.50,184.50" outlineShape="203.60,186.50 196.40,186.50 196.28,184.06 195.76,182.50 204.24,182.50 203.72,184.06"/>
    </edge>
    <edge id=":x22_c1" function="crossing" crossingEdges="x22_r2 r2_x22">
        <lane id=":x22_c1_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="209.50,171.50 209.50,178.50" outlineShape="211.50,171.40 211.50,178.60 209.06,178.72 207.50,179.24 207.50,170.76 209.06,171.28"/>
    </edge>
    <edge id=":x22_c2" function="crossing" crossingEdges="x22_x21 x21_x22">
        <lane id=":x22_c2_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="196.50,165.50 203.50,165.50" outlineShape="196.40,163.50 203.60,163.50 203.72,165.94 204.24,167.50 195.76,167.50 196.28,165.94"/>
    </edge>
    <edge id=":x22_c3" function="crossing" crossingEdges="x22_x12 x12_x22">
        <lane id=":x22_c3_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="190.50,178.50 190.50,171.50" outlineShape="188.50,178.60 188.50,171.40 190.94,171.28 192.50,170.76 192.50,179.24 190.94,178.72"/>
    </edge>
    <edge id=":x22_w0" function="walkingarea">
        <lane id=":x22_w0_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="188.50,178.50 188.50,180.50 194.50,186.50 196.50,186.50 196.28,184.06 195.61,182.06 194.50,180.50 192.94,179.39 190.94,178.72"/>
    </edge>
    <edge id=":x22_w1" function="walkingarea">
        <lane id=":x22_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="203.50,186.50 205.50,186.50 211.50,180.50 211.50,178.50 209.06,178.72 207.06,179.39 205.50,180.50 204.39,182.06 203.72,184.06"/>
    </edge>
    <edge id=":x22_w2" function="walkingarea">
        <lane id=":x22_w2_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="211.50,171.50 211.50,169.50 205.50,163.50 203.50,163.50 203.72,165.94 204.39,167.94 205.50,169.50 207.06,170.61 209.06,171.28"/>
    </edge>
    <edge id=":x22_w3" function="walkingarea">
        <lane id=":x22_w3_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="196.50,163.50 194.50,163.50 188.50,169.50 188.50,171.50 190.94,171.28 192.94,170.61 194.50,169.50 195.61,167.94 196.28,165.94"/>
    </edge>

    <edge id="b1_l1" from="b1" to="l1" priority="3" shape="100.00,0.00 15.00,0.00 12.40,0.23 9.87,0.90 7.50,2.01 5.36,3.51 3.51,5.36 2.01,7.50 0.90,9.87 0.23,12.40 0.00,15.00 0.00,90.00">
        <lane id="b1_l1_0" index="0" allow="pedestrian" speed="11.11" length="155.61" width="2.00" shape="88.50,4.50 15.20,4.50 13.18,4.68 11.41,5.15 9.76,5.92 8.26,6.97 6.97,8.26 5.92,9.76 5.15,11.41 4.68,13.18 4.50,15.20 4.50,78.50"/>
        <lane id="b1_l1_1" index="1" disallow="pedestrian" speed="11.11" length="155.61" width="3.50" shape="88.50,1.75 15.08,1.75 12.70,1.96 10.47,2.55 8.38,3.53 6.49,4.86 4.86,6.49 3.53,8.38 2.55,10.47 1.96,12.70 1.75,15.08 1.75,78.50"/>
    </edge>
    <edge id="b1_r1" from="b1" to="r1" priority="3" shape="100.00,0.00 285.00,0.00 287.60,0.23 290.13,0.90 292.50,2.01 294.64,3.51 296.49,5.36 297.99,7.50 299.10,9.87 299.77,12.40 300.00,15.00 300.00,90.00">
        <lane id="b1_r1_0" index="0" allow="pedestrian" speed="11.11" length="265.45" width="2.00" shape="111.50,-4.50 285.20,-4.50 288.38,-4.22 291.67,-3.35 294.76,-1.90 297.54,0.05 299.95,2.46 301.90,5.24 303.35,8.33 304.22,11.62 304.50,14.80 304.50,78.50"/>
        <lane id="b1_r1_1" index="1" disallow="pedestrian" speed="11.11" length="265.45" width="3.50" shape="111.50,-1.75 285.08,-1.75 287.90,-1.50 290.73,-0.75 293.38,0.49 295.77,2.16 297.84,4.23 299.51,6.62 300.75,9.27 301.50,12.10 301.75,14.92 301.75,78.50"/>
    </edge>
    <edge id="b1_x11" from="b1" to="x11" priority="2">
        <lane id="b1_x11_0" index="0" allow="pedestrian" speed="11.11" length="67.00" width="2.00" shape="104.50,11.50 104.50,78.50"/>
        <lane id="b1_x11_1" index="1" disallow="pedestrian" speed="11.11" length="67.00" width="3.50" shape="101.75,11.50 101.75,78.50"/>
    </edge>
    <edge id="l1_b1" from="l1" to="b1" priority="3" shape="0.00,90.00 0.00,15.00 0.23,12.40 0.90,9.87 2.01,7.50 3.51,5.36 5.36,3.51 7.50,2.01 9.87,0.90 12.40,0.23 15.00,0.00 100.00,0.00">
        <lane id="l1_b1_0" index="0" allow="pedestrian" speed="11.11" length="165.45" width="2.00" shape="-4.50,78.50 -4.50,14.80 -4.22,11.62 -3.35,8.33 -1.90,5.24 0.05,2.46 2.46,0.05 5.24,-1.90 8.33,-3.35 11.62,-4.22 14.80,-4.50 88.50,-4.50"/>
        <lane id="l1_b1_1" index="1" disallow="pedestrian" speed="11.11" length="165.45" width="3.50" shape="-1.75,78.50 -1.75,14.92 -1.50,12.10 -0.75,9.27 0.49,6.62 2.16,4.23 4.23,2.16 6.62,0.49 9.27,-0.75 12.10,-1.50 14.92,-1.75 88.50,-1.75"/>
    </edge>
    <edge id="l1_l2" from="l1" to="l2" priority="3">
        <lane id="l1_l2_0" index="0" allow="pedestrian" speed="11.11" length="62.00" width="2.00" shape="4.50,101.50 4.50,163.50"/>
        <lane id="l1_l2_1" index="1" disallow="pedestrian" speed="11.11" length="62.00" width="3.50" shape="1.75,101.50 1.75,163.50"/>
    </edge>
    <edge id="l1_x11" from="l1" to="x11" priority="2">
        <lane id="l1_x11_0" index="0" allow="pedestrian" speed="11.11" length="77.00" width="2.00" shape="11.50,85.50 88.50,85.50"/>
        <lane id="l1_x11_1" index="1" disallow="pedestrian" speed="11.11" length="77.00" width="3.50" shape="11.50,88.25 88.50,88.25"/>
    </edge>
    <edge id="l2_l1" from="l2" to="l1" priority="3">
        <lane id="l2_l1_0" index="0" allow="pedestrian" speed="11.11" length="62.00" width="2.00" shape="-4.50,163.50 -4.50,101.50"/>
        <lane id="l2_l1_1" index="1" disallow="pedestrian" speed="11.11" length="62.00" width="3.50" shape="-1.75,163.50 -1.75,101.50"/>
    </edge>
    <edge id="l2_t1" from="l2" to="t1" priority="3" shape="0.00,175.00 0.00,245.00 0.23,247.60 0.90,250.13 2.01,252.50 3.51,254.64 5.36,256.49 7.50,257.99 9.87,259.10 12.40,259.77 15.00,260.00 100.00,260.00">
        <lane id="l2_t1_0" index="0" allow="pedestrian" speed="11.11" length="150.61" width="2.00" shape="4.50,186.50 4.50,244.80 4.68,246.82 5.15,248.59 5.92,250.24 6.97,251.74 8.26,253.03 9.76,254.08 11.41,254.85 13.18,255.32 15.20,255.50 88.50,255.50"/>
        <lane id="l2_t1_1" index="1" disallow="pedestrian" speed="11.11" length="150.61" width="3.50" shape="1.75,186.50 1.75,244.92 1.96,247.30 2.55,249.53 3.53,251.62 4.86,253.51 6.49,255.14 8.38,256.47 10.47,257.45 12.70,258.04 15.08,258.25 88.50,258.25"/>
    </edge>
    <edge id="l2_x12" from="l2" to="x12" priority="1">
        <lane id="l2_x12_0" index="0" allow="pedestrian" speed="11.11" length="77.00" width="2.00" shape="11.50,170.50 88.50,170.50"/>
        <lane id="l2_x12_1" index="1" disallow="pedestrian" speed="11.11" length="77.00" width="3.50" shape="11.50,173.25 88.50,173.25"/>
    </edge>
    <edge id="r1_b1" from="r1" to="b1" priority="3" shape="300.00,90.00 300.00,15.00 299.77,12.40 299.10,9.87 297.99,7.50 296.49,5.36 294.64,3.51 292.50,2.01 290.13,0.90 287.60,0.23 285.00,0.00 100.00,0.00">
        <lane id="r1_b1_0" index="0" allow="pedestrian" speed="11.11" length="255.61" width="2.00" shape="295.50,78.50 295.50,15.20 295.32,13.18 294.85,11.41 294.08,9.76 293.03,8.26 291.74,6.97 290.24,5.92 288.59,5.15 286.82,4.68 284.80,4.50 111.50,4.50"/>
        <lane id="r1_b1_1" index="1" disallow="pedestrian" speed="11.11" length="255.61" width="3.50" shape="298.25,78.50 298.25,15.08 298.04,12.70 297.45,10.47 296.47,8.38 295.14,6.49 293.51,4.86 291.62,3.53 289.53,2.55 287.30,1.96 284.92,1.75 111.50,1.75"/>
    </edge>
    <edge id="r1_r2" from="r1" to="r2" priority="3">
        <lane id="r1_r2_0" index="0" allow="pedestrian" speed="11.11" length="62.00" width="2.00" shape="304.50,101.50 304.50,163.50"/>
        <lane id="r1_r2_1" index="1" disallow="pedestrian" speed="11.11" length="62.00" width="3.50" shape="301.75,101.50 301.75,163.50"/>
    </edge>
    <edge id="r1_x21" from="r1" to="x21" priority="2">
        <lane id="r1_x21_0" index="0" allow="pedestrian" speed="11.11" length="77.00" width="2.00" shape="288.50,94.50 211.50,94.50"/>
        <lane id="r1_x21_1" index="1" disallow="pedestrian" speed="11.11" length="77.00" width="3.50" shape="288.50,91.75 211.50,91.75"/>
    </edge>
    <edge id="r2_r1" from="r2" to="r1" priority="3">
        <lane id="r2_r1_0" index="0" allow="pedestrian" speed="11.11" length="62.00" width="2.00" shape="295.50,163.50 295.50,101.50"/>
        <lane id="r2_r1_1" index="1" disallow="pedestrian" speed="11.11" length="62.00" width="3.50" shape="298.25,163.50 298.25,101.50"/>
    </edge>
    <edge id="r2_t2" from="r2" to="t2" priority="3" shape="300.00,175.00 300.00,245.00 299.77,247.60 299.10,250.13 297.99,252.50 296.49,254.64 294.64,256.49 292.50,257.99 290.13,259.10 287.60,259.77 285.00,260.00 200.00,260.00">
        <lane id="r2_t2_0" index="0" allow="pedestrian" speed="11.11" length="160.45" width="2.00" shape="304.50,186.50 304.50,245.20 304.22,248.38 303.35,251.67 301.90,254.76 299.95,257.54 297.54,259.95 294.76,261.90 291.67,263.35 288.38,264.22 285.20,264.50 211.50,264.50"/>
        <lane id="r2_t2_1" index="1" disallow="pedestrian" speed="11.11" length="160.45" width="3.50" shape="301.75,186.50 301.75,245.08 301.50,247.90 300.75,250.73 299.51,253.38 297.84,255.77 295.77,257.84 293.38,259.51 290.73,260.75 287.90,261.50 285.08,261.75 211.50,261.75"/>
    </edge>
    <edge id="r2_x22" from="r2" to="x22" priority="1">
        <lane id="r2_x22_0" index="0" allow="pedestrian" speed="11.11" length="77.00" width="2.00" shape="288.50,179.50 211.50,179.50"/>
        <lane id="r2_x22_1" index="1" disallow="pedestrian" speed="11.11" length="77.00" width="3.50" shape="288.50,176.75 211.50,176.75"/>
    </edge>
    <edge id="t1_l2" from="t1" to="l2" priority="3" shape="100.00,260.00 15.00,260.00 12.40,259.77 9.87,259.10 7.50,257.99 5.36,256.49 3.51,254.64 2.01,252.50 0.90,250.13 0.23,247.60 0.00,245.00 0.00,175.00">
        <lane id="t1_l2_0" index="0" allow="pedestrian" speed="11.11" length="160.45" width="2.00" shape="88.50,264.50 14.80,264.50 11.62,264.22 8.33,263.35 5.24,261.90 2.46,259.95 0.05,257.54 -1.90,254.76 -3.35,251.67 -4.22,248.38 -4.50,245.20 -4.50,186.50"/>
        <lane id="t1_l2_1" index="1" disallow="pedestrian" speed="11.11" length="160.45" width="3.50" shape="88.50,261.75 14.92,261.75 12.10,261.50 9.27,260.75 6.62,259.51 4.23,257.84 2.16,255.77 0.49,253.38 -0.75,250.73 -1.50,247.90 -1.75,245.08 -1.75,186.50"/>
    </edge>
    <edge id="t1_t2" from="t1" to="t2" priority="3">
        <lane id="t1_t2_0" index="0" allow="pedestrian" speed="11.11" length="77.00" width="2.00" shape="111.50,255.50 188.50,255.50"/>
        <lane id="t1_t2_1" index="1" disallow="pedestrian" speed="11.11" length="77.00" width="3.50" shape="111.50,258.25 188.50,258.25"/>
    </edge>
    <edge id="t1_x12" from="t1" to="x12" priority="1">
        <lane id="t1_x12_0" index="0" allow="pedestrian" speed="11.11" length="62.00" width="2.00" shape="95.50,248.50 95.50,186.50"/>
        <lane id="t1_x12_1" index="1" disallow="pedestrian" speed="11.11" length="62.00" width="3.50" shape="98.25,248.50 98.25,186.50"/>
    </edge>
    <edge id="t2_r2" from="t2" to="r2" priority="3" shape="200.00,260.00 285.00,260.00 287.60,259.77 290.13,259.10 292.50,257.99 294.64,256.49 296.49,254.64 297.99,252.50 299.10,250.13 299.77,247.60 300.00,245.00 300.00,175.00">
        <lane id="t2_r2_0" index="0" allow="pedestrian" speed="11.11" length="150.61" width="2.00" shape="211.50,255.50 284.80,255.50 286.82,255.32 288.59,254.85 290.24,254.08 291.74,253.03 293.03,251.74 294.08,250.24 294.85,248.59 295.32,246.82 295.50,244.80 295.50,186.50"/>
        <lane id="t2_r2_1" index="1" disallow="pedestrian" speed="11.11" length="150.61" width="3.50" shape="211.50,258.25 284.92,258.25 287.30,258.04 289.53,257.45 291.62,256.47 293.51,255.14 295.14,253.51 296.47,251.62 297.45,249.53 298.04,247.30 298.25,244.92 298.25,186.50"/>
    </edge>
    <edge id="t2_t1" from="t2" to="t1" priority="3">
        <lane id="t2_t1_0" index="0" allow="pedestrian" speed="11.11" length="77.00" width="2.00" shape="188.50,264.50 111.50,264.50"/>
        <lane id="t2_t1_1" index="1" disallow="pedestrian" speed="11.11" length="77.00" width="3.50" shape="188.50,261.75 111.50,261.75"/>
    </edge>
    <edge id="t2_x22" from="t2" to="x22" priority="1">
        <lane id="t2_x22_0" index="0" allow="pedestrian" speed="11.11" length="62.00" width="2.00" shape="195.50,248.50 195.50,186.50"/>
        <lane id="t2_x22_1" index="1" disallow="pedestrian" speed="11.11" length="62.00" width="3.50" shape="198.25,248.50 198.25,186.50"/>
    </edge>
    <edge id="x11_b1" from="x11" to="b1" priority="2">
        <lane id="x11_b1_0" index="0" allow="pedestrian" speed="11.11" length="67.00" width="2.00" shape="95.50,78.50 95.50,11.50"/>
        <lane id="x11_b1_1" index="1" disallow="pedestrian" speed="11.11" length="67.00" width="3.50" shape="98.25,78.50 98.25,11.50"/>
    </edge>
    <edge id="x11_l1" from="x11" to="l1" priority="2">
        <lane id="x11_l1_0" index="0" allow="pedestrian" speed="11.11" length="77.00" width="2.00" shape="88.50,94.50 11.50,94.50"/>
        <lane id="x11_l1_1" index="1" disallow="pedestrian" speed="11.11" length="77.00" width="3.50" shape="88.50,91.75 11.50,91.75"/>
    </edge>
    <edge id="x11_x12" from="x11" to="x12" priority="2">
        <lane id="x11_x12_0" index="0" allow="pedestrian" speed="11.11" length="62.00" width="2.00" shape="104.50,101.50 104.50,163.50"/>
        <lane id="x11_x12_1" index="1" disallow="pedestrian" speed="11.11" length="62.00" width="3.50" shape="101.75,101.50 101.75,163.50"/>
    </edge>
    <edge id="x11_x21" from="x11" to="x21" priority="2">
        <lane id="x11_x21_0" index="0" allow="pedestrian" speed="11.11" length="77.00" width="2.00" shape="111.50,85.50 188.50,85.50"/>
        <lane id="x11_x21_1" index="1" disallow="pedestrian" speed="11.11" length="77.00" width="3.50" shape="111.50,88.25 188.50,88.25"/>
    </edge>
    <edge id="x12_l2" from="x12" to="l2" priority="1">
        <lane id="x12_l2_0" index="0" allow="pedestrian" speed="11.11" length="77.00" width="2.00" shape="88.50,179.50 11.50,179.50"/>
        <lane id="x12_l2_1" index="1" disallow="pedestrian" speed="11.11" length="77.00" width="3.50" shape="88.50,176.75 11.50,176.75"/>
    </edge>
    <edge id="x12_t1" from="x12" to="t1" priority="1">
        <lane id="x12_t1_0" index="0" allow="pedestrian" speed="11.11" length="62.00" width="2.00" shape="104.50,186.50 104.50,248.50"/>
        <lane id="x12_t1_1" index="1" disallow="pedestrian" speed="11.11" length="62.00" width="3.50" shape="101.75,186.50 101.75,248.50"/>
    </edge>
    <edge id="x12_x11" from="x12" to="x11" priority="2">
        <lane id="x12_x11_0" index="0" allow="pedestrian" speed="11.11" length="62.00" width="2.00" shape="95.50,163.50 95.50,101.50"/>
        <lane id="x12_x11_1" index="1" disallow="pedestrian" speed="11.11" length="62.00" width="3.50" shape="98.25,163.50 98.25,101.50"/>
    </edge>
    <edge id="x12_x22" from="x12" to="x22" priority="1">
        <lane id="x12_x22_0" index="0" allow="pedestrian" speed="11.11" length="77.00" width="2.00" shape="111.50,170.50 188.50,170.50"/>
        <lane id="x12_x22_1" index="1" disallow="pedestrian" speed="11.11" length="77.00" width="3.50" shape="111.50,173.25 188.50,173.25"/>
    </edge>
    <edge id="x21_r1" from="x21" to="r1" priority="2">
        <lane id="x21_r1_0" index="0" allow="pedestrian" speed="11.11" length="77.00" width="2.00" shape="211.50,85.50 288.50,85.50"/>
        <lane id="x21_r1_1" index="1" disallow="pedestrian" speed="11.11" length="77.00" width="3.50" shape="211.50,88.25 288.50,88.25"/>
    </edge>
    <edge id="x21_x11" from="x21" to="x11" priority="2">
        <lane id="x21_x11_0" index="0" allow="pedestrian" speed="11.11" length="77.00" width="2.00" shape="188.50,94.50 111.50,94.50"/>
        <lane id="x21_x11_1" index="1" disallow="pedestrian" speed="11.11" length="77.00" width="3.50" shape="188.50,91.75 111.50,91.75"/>
    </edge>
    <edge id="x21_x22" from="x21" to="x22" priority="1">
        <lane id="x21_x22_0" index="0" allow="pedestrian" speed="11.11" length="62.00" width="2.00" shape="204.50,101.50 204.50,163.50"/>
        <lane id="x21_x22_1" index="1" disallow="pedestrian" speed="11.11" length="62.00" width="3.50" shape="201.75,101.50 201.75,163.50"/>
    </edge>
    <edge id="x22_r2" from="x22" to="r2" priority="1">
        <lane id="x22_r2_0" index="0" allow="pedestrian" speed="11.11" length="77.00" width="2.00" shape="211.50,170.50 288.50,170.50"/>
        <lane id="x22_r2_1" index="1" disallow="pedestrian" speed="11.11" length="77.00" width="3.50" shape="211.50,173.25 288.50,173.25"/>
    </edge>
    <edge id="x22_t2" from="x22" to="t2" priority="1">
        <lane id="x22_t2_0" index="0" allow="pedestrian" speed="11.11" length="62.00" width="2.00" shape="204.50,186.50 204.50,248.50"/>
        <lane id="x22_t2_1" index="1" disallow="pedestrian" speed="11.11" length="62.00" width="3.50" shape="201.75,186.50 201.75,248.50"/>
    </edge>
    <edge id="x22_x12" from="x22" to="x12" priority="1">
        <lane id="x22_x12_0" index="0" allow="pedestrian" speed="11.11" length="77.00" width="2.00" shape="188.50,179.50 111.50,179.50"/>
        <lane id="x22_x12_1" index="1" disallow="pedestrian" speed="11.11" length="77.00" width="3.50" shape="188.50,176.75 111.50,176.75"/>
    </edge>
    <edge id="x22_x21" from="x22" to="x21" priority="1">
        <lane id="x22_x21_0" index="0" allow="pedestrian" speed="11.11" length="62.00" width="2.00" shape="195.50,163.50 195.50,101.50"/>
        <lane id="x22_x21_1" index="1" disallow="pedestrian" speed="11.11" length="62.00" width="3.50" shape="198.25,163.50 198.25,101.50"/>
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

    <junction id="b1" type="traffic_light" x="100.00" y="0.00" incLanes="x11_b1_0 x11_b1_1 r1_b1_0 r1_b1_1 l1_b1_0 l1_b1_1 :b1_w1_0 :b1_w2_0 :b1_w0_0" intLanes=":b1_6_0 :b1_7_0 :b1_8_0 :b1_3_0 :b1_4_0 :b1_9_0 :b1_c0_0 :b1_c1_0 :b1_c2_0" shape="94.50,11.50 105.50,11.50 106.17,8.17 107.00,7.00 108.17,6.17 109.67,5.67 111.50,5.50 111.50,-5.50 88.50,-5.50 88.50,5.50 91.83,6.17 93.00,7.00 93.83,8.17 94.33,9.67" radius="6.00">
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
    <junction id="l1" type="traffic_light" x="0.00" y="90.00" incLanes="l2_l1_0 l2_l1_1 x11_l1_0 x11_l1_1 b1_l1_0 b1_l1_1 :l1_w1_0 :l1_w2_0 :l1_w0_0" intLanes=":l1_0_0 :l1_6_0 :l1_7_0 :l1_8_0 :l1_9_0 :l1_5_0 :l1_c0_0 :l1_c1_0 :l1_c2_0" shape="-5.50,101.50 5.50,101.50 6.17,98.17 7.00,97.00 8.17,96.17 9.67,95.67 11.50,95.50 11.50,84.50 8.17,83.83 7.00,83.00 6.17,81.83 5.67,80.33 5.50,78.50 -5.50,78.50" radius="6.00">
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
    <junction id="l2" type="priority_stop" x="0.00" y="175.00" incLanes="t1_l2_0 t1_l2_1 x12_l2_0 x12_l2_1 l1_l2_0 l1_l2_1 :l2_w1_0 :l2_w2_0 :l2_w0_0" intLanes=":l2_0_0 :l2_6_0 :l2_2_0 :l2_3_0 :l2_7_0 :l2_5_0 :l2_c0_0 :l2_c1_0 :l2_c2_0" shape="-5.50,186.50 5.50,186.50 6.17,183.17 7.00,182.00 8.17,181.17 9.67,180.67 11.50,180.50 11.50,169.50 8.17,168.83 7.00,168.00 6.17,166.83 5.67,165.33 5.50,163.50 -5.50,163.50" radius="6.00">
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
    <junction id="r1" type="priority" x="300.00" y="90.00" incLanes="r2_r1_0 r2_r1_1 b1_r1_0 b1_r1_1 x21_r1_0 x21_r1_1 :r1_w1_0 :r1_w2_0 :r1_w0_0" intLanes=":r1_6_0 :r1_1_0 :r1_2_0 :r1_7_0 :r1_4_0 :r1_5_0 :r1_c0_0 :r1_c1_0 :r1_c2_0" shape="294.50,101.50 305.50,101.50 305.50,78.50 294.50,78.50 293.83,81.83 293.00,83.00 291.83,83.83 290.33,84.33 288.50,84.50 288.50,95.50 291.83,96.17 293.00,97.00 293.83,98.17 294.33,99.67" radius="6.00">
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
    <junction id="r2" type="traffic_light" x="300.00" y="175.00" incLanes="t2_r2_0 t2_r2_1 r1_r2_0 r1_r2_1 x22_r2_0 x22_r2_1 :r2_w1_0 :r2_w2_0 :r2_w0_0" intLanes=":r2_6_0 :r2_1_0 :r2_2_0 :r2_7_0 :r2_8_0 :r2_9_0 :r2_c0_0 :r2_c1_0 :r2_c2_0" shape="294.50,186.50 305.50,186.50 305.50,163.50 294.50,163.50 293.83,166.83 293.00,168.00 291.83,168.83 290.33,169.33 288.50,169.50 288.50,180.50 291.83,181.17 293.00,182.00 293.83,183.17 294.33,184.67" radius="6.00">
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
    <junction id="t1" type="priority_stop" x="100.00" y="260.00" incLanes="t2_t1_0 t2_t1_1 x12_t1_0 x12_t1_1 l2_t1_0 l2_t1_1 :t1_w1_0 :t1_w2_0 :t1_w0_0" intLanes=":t1_0_0 :t1_6_0 :t1_2_0 :t1_3_0 :t1_7_0 :t1_5_0 :t1_c0_0 :t1_c1_0 :t1_c2_0" shape="111.50,265.50 111.50,254.50 108.17,253.83 107.00,253.00 106.17,251.83 105.67,250.33 105.50,248.50 94.50,248.50 93.83,251.83 93.00,253.00 91.83,253.83 90.33,254.33 88.50,254.50 88.50,265.50" radius="6.00">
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
    <junction id="t2" type="traffic_light" x="200.00" y="260.00" incLanes="r2_t2_0 r2_t2_1 x22_t2_0 x22_t2_1 t1_t2_0 t1_t2_1 :t2_w1_0 :t2_w2_0 :t2_w0_0" intLanes=":t2_0_0 :t2_6_0 :t2_7_0 :t2_8_0 :t2_9_0 :t2_5_0 :t2_c0_0 :t2_c1_0 :t2_c2_0" shape="211.50,265.50 211.50,254.50 208.17,253.83 207.00,253.00 206.17,251.83 205.67,250.33 205.50,248.50 194.50,248.50 193.83,251.83 193.00,253.00 191.83,253.83 190.33,254.33 188.50,254.50 188.50,265.50" radius="6.00">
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
    <junction id="x11" type="traffic_light" x="100.00" y="90.00" incLanes="x12_x11_0 x12_x11_1 x21_x11_0 x21_x11_1 b1_x11_0 b1_x11_1 l1_x11_0 l1_x11_1 :x11_w1_0 :x11_w2_0 :x11_w3_0 :x11_w0_0" intLanes=":x11_12_0 :x11_1_0 :x11_13_0 :x11_14_0 :x11_4_0 :x11_15_0 :x11_16_0 :x11_7_0 :x11_17_0 :x11_18_0 :x11_10_0 :x11_19_0 :x11_c0_0 :x11_c1_0 :x11_c2_0 :x11_c3_0" shape="94.50,101.50 105.50,101.50 106.17,98.17 107.00,97.00 108.17,96.17 109.67,95.67 111.50,95.50 111.50,84.50 108.17,83.83 107.00,83.00 106.17,81.83 105.67,80.33 105.50,78.50 94.50,78.50 93.83,81.83 93.00,83.00 91.83,83.83 90.33,84.33 88.50,84.50 88.50,95.50 91.83,96.17 93.00,97.00 93.83,98.17 94.33,99.67" radius="6.00">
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
    <junction id="x12" type="traffic_light" x="100.00" y="175.00" incLanes="t1_x12_0 t1_x12_1 x22_x12_0 x22_x12_1 x11_x12_0 x11_x12_1 l2_x12_0 l2_x12_1 :x12_w1_0 :x12_w2_0 :x12_w3_0 :x12_w0_0" intLanes=":x12_12_0 :x12_1_0 :x12_13_0 :x12_14_0 :x12_4_0 :x12_15_0 :x12_16_0 :x12_7_0 :x12_17_0 :x12_18_0 :x12_10_0 :x12_19_0 :x12_c0_0 :x12_c1_0 :x12_c2_0 :x12_c3_0" shape="94.50,186.50 105.50,186.50 106.17,183.17 107.00,182.00 108.17,181.17 109.67,180.67 111.50,180.50 111.50,169.50 108.17,168.83 107.00,168.00 106.17,166.83 105.67,165.33 105.50,163.50 94.50,163.50 93.83,166.83 93.00,168.00 91.83,168.83 90.33,169.33 88.50,169.50 88.50,180.50 91.83,181.17 93.00,182.00 93.83,183.17 94.33,184.67" radius="6.00">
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
    <junction id="x21" type="priority_stop" x="200.00" y="90.00" incLanes="x22_x21_0 x22_x21_1 r1_x21_0 r1_x21_1 x11_x21_0 x11_x21_1 :x21_w1_0 :x21_w2_0 :x21_w0_0" intLanes=":x21_0_0 :x21_1_0 :x21_6_0 :x21_3_0 :x21_4_0 :x21_7_0 :x21_c0_0 :x21_c1_0 :x21_c2_0" shape="194.50,101.50 205.50,101.50 206.17,98.17 207.00,97.00 208.17,96.17 209.67,95.67 211.50,95.50 211.50,84.50 188.50,84.50 188.50,95.50 191.83,96.17 193.00,97.00 193.83,98.17 194.33,99.67" radius="6.00">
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
    <junction id="x22" type="allway_stop" x="200.00" y="175.00" incLanes="t2_x22_0 t2_x22_1 r2_x22_0 r2_x22_1 x21_x22_0 x21_x22_1 x12_x22_0 x12_x22_1 :x22_w1_0 :x22_w2_0 :x22_w3_0 :x22_w0_0" intLanes=":x22_0_0 :x22_1_0 :x22_2_0 :x22_3_0 :x22_4_0 :x22_5_0 :x22_6_0 :x22_7_0 :x22_8_0 :x22_9_0 :x22_10_0 :x22_11_0 :x22_c0_0 :x22_c1_0 :x22_c2_0 :x22_c3_0" shape="194.50,186.50 205.50,186.50 206.17,183.17 207.00,182.00 208.17,181.17 209.67,180.67 211.50,180.50 211.50,169.50 208.17,168.83 207.00,168.00 206.17,166.83 205.67,165.33 205.50,163.50 194.50,163.50 193.83,166.83 193.00,168.00 191.83,168.83 190.33,169.33 188.50,169.50 188.50,180.50 191.83,181.17 193.00,182.00 193.83,183.17 194.33,184.67" radius="6.00">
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

    <junction id=":b1_6_0" type="internal" x="92.50" y="2.32" incLanes=":b1_0_0" intLanes=":b1_3_0 :b1_c0_0 :b1_c2_0"/>
    <junction id=":b1_7_0" type="internal" x="107.50" y="-1.18" incLanes=":b1_1_0" intLanes=":b1_3_0 :b1_4_0 :b1_5_0 :b1_c0_0 :b1_c1_0"/>
    <junction id=":b1_8_0" type="internal" x="102.32" y="7.50" incLanes=":b1_2_0" intLanes=":b1_5_0 :b1_c0_0 :b1_c1_0"/>
    <junction id=":b1_9_0" type="internal" x="94.30" y="-0.92" incLanes=":b1_5_0 r1_b1_1" intLanes=":b1_1_0 :b1_2_0 :b1_3_0 :b1_c0_0 :b1_c2_0"/>
    <junction id=":l1_6_0" type="internal" x="-0.92" y="95.70" incLanes=":l1_1_0 b1_l1_1" intLanes=":l1_3_0 :l1_4_0 :l1_5_0 :l1_c0_0 :l1_c1_0"/>
    <junction id=":l1_7_0" type="internal" x="2.32" y="97.50" incLanes=":l1_2_0" intLanes=":l1_5_0 :l1_c0_0 :l1_c1_0"/>
    <junction id=":l1_8_0" type="internal" x="-1.18" y="82.50" incLanes=":l1_3_0" intLanes=":l1_0_0 :l1_1_0 :l1_5_0 :l1_c1_0 :l1_c2_0"/>
    <junction id=":l1_9_0" type="internal" x="7.50" y="87.68" incLanes=":l1_4_0" intLanes=":l1_1_0 :l1_c1_0 :l1_c2_0"/>
    <junction id=":l2_6_0" type="internal" x="-0.92" y="180.70" incLanes=":l2_1_0 l1_l2_1" intLanes=":l2_3_0 :l2_4_0 :l2_5_0 :l2_c0_0 :l2_c1_0"/>
    <junction id=":l2_7_0" type="internal" x="7.50" y="172.68" incLanes=":l2_4_0" intLanes=":l2_1_0 :l2_c1_0 :l2_c2_0"/>
    <junction id=":r1_6_0" type="internal" x="292.50" y="92.32" incLanes=":r1_0_0" intLanes=":r1_3_0 :r1_c0_0 :r1_c2_0"/>
    <junction id=":r1_7_0" type="internal" x="300.92" y="84.30" incLanes=":r1_3_0 r2_r1_1" intLanes=":r1_0_0 :r1_1_0 :r1_5_0 :r1_c1_0 :r1_c2_0"/>
    <junction id=":r2_6_0" type="internal" x="292.50" y="177.32" incLanes=":r2_0_0" intLanes=":r2_3_0 :r2_c0_0 :r2_c2_0"/>
    <junction id=":r2_7_0" type="internal" x="300.92" y="169.30" incLanes=":r2_3_0 t2_r2_1" intLanes=":r2_0_0 :r2_1_0 :r2_5_0 :r2_c1_0 :r2_c2_0"/>
    <junction id=":r2_8_0" type="internal" x="297.68" y="167.50" incLanes=":r2_4_0" intLanes=":r2_1_0 :r2_c1_0 :r2_c2_0"/>
    <junction id=":r2_9_0" type="internal" x="301.18" y="182.50" incLanes=":r2_5_0" intLanes=":r2_1_0 :r2_2_0 :r2_3_0 :r2_c0_0 :r2_c2_0"/>
    <junction id=":t1_6_0" type="internal" x="105.70" y="260.92" incLanes=":t1_1_0 l2_t1_1" intLanes=":t1_3_0 :t1_4_0 :t1_5_0 :t1_c0_0 :t1_c1_0"/>
    <junction id=":t1_7_0" type="internal" x="97.68" y="252.50" incLanes=":t1_4_0" intLanes=":t1_1_0 :t1_c1_0 :t1_c2_0"/>
    <junction id=":t2_6_0" type="internal" x="205.70" y="260.92" incLanes=":t2_1_0 t1_t2_1" intLanes=":t2_3_0 :t2_4_0 :t2_5_0 :t2_c0_0 :t2_c1_0"/>
    <junction id=":t2_7_0" type="internal" x="207.50" y="257.68" incLanes=":t2_2_0" intLanes=":t2_5_0 :t2_c0_0 :t2_c1_0"/>
    <junction id=":t2_8_0" type="internal" x="192.50" y="261.18" incLanes=":t2_3_0" intLanes=":t2_0_0 :t2_1_0 :t2_5_0 :t2_c1_0 :t2_c2_0"/>
    <junction id=":t2_9_0" type="internal" x="197.68" y="252.50" incLanes=":t2_4_0" intLanes=":t2_1_0 :t2_c1_0 :t2_c2_0"/>
    <junction id=":x11_12_0" type="internal" x="92.50" y="92.32" incLanes=":x11_0_0" intLanes=":x11_4_0 :x11_8_0 :x11_c0_0 :x11_c3_0"/>
    <junction id=":x11_13_0" type="internal" x="99.08" y="95.70" incLanes=":x11_2_0 b1_x11_1" intLanes=":x11_4_0 :x11_5_0 :x11_6_0 :x11_7_0 :x11_10_0 :x11_11_0 :x11_c0_0 :x11_c1_0"/>
    <junction id=":x11_14_0" type="internal" x="102.32" y="97.50" incLanes=":x11_3_0" intLanes=":x11_7_0 :x11_11_0 :x11_c0_0 :x11_c1_0"/>
    <junction id=":x11_15_0" type="internal" x="105.70" y="90.92" incLanes=":x11_5_0 l1_x11_1" intLanes=":x11_1_0 :x11_2_0 :x11_7_0 :x11_8_0 :x11_9_0 :x11_10_0 :x11_c1_0 :x11_c2_0"/>
    <junction id=":x11_16_0" type="internal" x="107.50" y="87.68" incLanes=":x11_6_0" intLanes=":x11_2_0 :x11_10_0 :x11_c1_0 :x11_c2_0"/>
    <junction id=":x11_17_0" type="internal" x="100.92" y="84.30" incLanes=":x11_8_0 x12_x11_1" intLanes=":x11_0_0 :x11_1_0 :x11_4_0 :x11_5_0 :x11_10_0 :x11_11_0 :x11_c2_0 :x11_c3_0"/>
    <junction id=":x11_18_0" type="internal" x="97.68" y="82.50" incLanes=":x11_9_0" intLanes=":x11_1_0 :x11_5_0 :x11_c2_0 :x11_c3_0"/>
    <junction id=":x11_19_0" type="internal" x="94.30" y="89.08" incLanes=":x11_11_0 x21_x11_1" intLanes=":x11_1_0 :x11_2_0 :x11_3_0 :x11_4_0 :x11_7_0 :x11_8_0 :x11_c0_0 :x11_c3_0"/>
    <junction id=":x12_12_0" type="internal" x="92.50" y="177.32" incLanes=":x12_0_0" intLanes=":x12_4_0 :x12_8_0 :x12_c0_0 :x12_c3_0"/>
    <junction id=":x12_13_0" type="internal" x="99.08" y="180.70" incLanes=":x12_2_0 x11_x12_1" intLanes=":x12_4_0 :x12_5_0 :x12_6_0 :x12_7_0 :x12_10_0 :x12_11_0 :x12_c0_0 :x12_c1_0"/>
    <junction id=":x12_14_0" type="internal" x="102.32" y="182.50" incLanes=":x12_3_0" intLanes=":x12_7_0 :x12_11_0 :x12_c0_0 :x12_c1_0"/>
    <junction id=":x12_15_0" type="internal" x="105.70" y="175.92" incLanes=":x12_5_0 l2_x12_1" intLanes=":x12_1_0 :x12_2_0 :x12_7_0 :x12_8_0 :x12_9_0 :x12_10_0 :x12_c1_0 :x12_c2_0"/>
    <junction id=":x12_16_0" type="internal" x="107.50" y="172.68" incLanes=":x12_6_0" intLanes=":x12_2_0 :x12_10_0 :x12_c1_0 :x12_c2_0"/>
    <junction id=":x12_17_0" type="internal" x="100.92" y="169.30" incLanes=":x12_8_0 t1_x12_1" intLanes=":x12_0_0 :x12_1_0 :x12_4_0 :x12_5_0 :x12_10_0 :x12_11_0 :x12_c2_0 :x12_c3_0"/>
    <junction id=":x12_18_0" type="internal" x="97.68" y="167.50" incLanes=":x12_9_0" intLanes=":x12_1_0 :x12_5_0 :x12_c2_0 :x12_c3_0"/>
    <junction id=":x12_19_0" type="internal" x="94.30" y="174.08" incLanes=":x12_11_0 x22_x12_1" intLanes=":x12_1_0 :x12_2_0 :x12_3_0 :x12_4_0 :x12_7_0 :x12_8_0 :x12_c0_0 :x12_c3_0"/>
    <junction id=":x21_6_0" type="internal" x="202.32" y="97.50" incLanes=":x21_2_0" intLanes=":x21_5_0 :x21_c0_0 :x21_c1_0"/>
    <junction id=":x21_7_0" type="internal" x="194.30" y="89.08" incLanes=":x21_5_0 r1_x21_1" intLanes=":x21_1_0 :x21_2_0 :x21_3_0 :x21_c0_0 :x21_c2_0"/>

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
