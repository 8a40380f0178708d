<?xml version="1.0" encoding="UTF-8"?>

<!-- town01_like.net.xml: built by harness.sumo.netbuild from networks/src/town01_like/ with netconvert 1.28.0, options: offset.disable-normalization sidewalks.guess default.sidewalk-width=2.0 crossings.guess no-turnarounds default.junctions.radius=8 tls.default-type=static junctions.corner-detail=5 output.original-names=false xml-validation=never -->

<net version="1.20" junctionCornerDetail="5" walkingareas="true" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="0.00,0.00,400.00,330.00" origBoundary="0.00,0.00,400.00,330.00" projParameter="!"/>

    <edge id=":b1_0" function="internal">
        <lane id=":b1_0_0" index="0" disallow="pedestrian" speed="8.56" length="12.09" width="4.00" shape="138.00,12.00 137.38,7.62 135.50,4.50 132.38,2.62 132.00,2.57"/>
    </edge>
    <edge id=":b1_1" function="internal">
        <lane id=":b1_1_0" index="0" disallow="pedestrian" speed="10.02" length="18.54" width="4.00" shape="138.00,12.00 138.88,5.87 141.50,1.50 145.88,-1.13 148.00,-1.43"/>
    </edge>
    <edge id=":b1_6" function="internal">
        <lane id=":b1_6_0" index="0" disallow="pedestrian" speed="8.56" length="4.04" width="4.00" shape="132.00,2.57 128.00,2.00"/>
    </edge>
    <edge id=":b1_7" function="internal">
        <lane id=":b1_7_0" index="0" disallow="pedestrian" speed="10.02" length="4.04" width="4.00" shape="148.00,-1.43 152.00,-2.00"/>
    </edge>
    <edge id=":b1_2" function="internal">
        <lane id=":b1_2_0" index="0" disallow="pedestrian" speed="8.56" length="12.09" width="4.00" shape="152.00,2.00 147.62,2.62 144.50,4.50 142.62,7.62 142.57,8.00"/>
    </edge>
    <edge id=":b1_3" function="internal">
        <lane id=":b1_3_0" index="0" disallow="pedestrian" speed="13.89" length="24.00" width="4.00" shape="152.00,2.00 128.00,2.00"/>
    </edge>
    <edge id=":b1_8" function="internal">
        <lane id=":b1_8_0" index="0" disallow="pedestrian" speed="8.56" length="4.04" width="4.00" shape="142.57,8.00 142.00,12.00"/>
    </edge>
    <edge id=":b1_4" function="internal">
        <lane id=":b1_4_0" index="0" disallow="pedestrian" speed="13.89" length="24.00" width="4.00" shape="128.00,-2.00 152.00,-2.00"/>
    </edge>
    <edge id=":b1_5" function="internal">
        <lane id=":b1_5_0" index="0" disallow="pedestrian" speed="10.02" length="6.51" width="4.00" shape="128.00,-2.00 134.12,-1.13 134.40,-0.96"/>
    </edge>
    <edge id=":b1_9" function="internal">
        <lane id=":b1_9_0" index="0" disallow="pedestrian" speed="10.02" length="16.07" width="4.00" shape="134.40,-0.96 138.50,1.50 141.12,5.87 142.00,12.00"/>
    </edge>
    <edge id=":b1_c0" function="crossing" crossingEdges="b1_h1a h1a_b1">
        <lane id=":b1_c0_0" index="0" allow="pedestrian" speed="2.78" length="8.00" width="4.00" shape="144.00,10.00 136.00,10.00" outlineShape="144.10,12.00 135.90,12.00 135.78,9.56 135.26,8.00 144.74,8.00 144.22,9.56"/>
    </edge>
    <edge id=":b1_c1" function="crossing" crossingEdges="b1_r1 r1_b1">
        <lane id=":b1_c1_0" index="0" allow="pedestrian" speed="2.78" length="8.00" width="4.00" shape="150.00,-4.00 150.00,4.00" outlineShape="152.00,-4.10 152.00,4.10 149.56,4.22 148.00,4.74 148.00,-4.00"/>
    </edge>
    <edge id=":b1_c2" function="crossing" crossingEdges="b1_l1 l1_b1">
        <lane id=":b1_c2_0" index="0" allow="pedestrian" speed="2.78" length="8.00" width="4.00" shape="130.00,4.00 130.00,-4.00" outlineShape="128.00,4.10 128.00,-4.10 132.00,-4.00 132.00,4.74 130.44,4.22"/>
    </edge>
    <edge id=":b1_w0" function="walkingarea">
        <lane id=":b1_w0_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="128.00,4.00 128.00,6.00 134.00,12.00 136.00,12.00 135.78,9.56 135.11,7.56 134.00,6.00 132.44,4.89 130.44,4.22"/>
    </edge>
    <edge id=":b1_w1" function="walkingarea">
        <lane id=":b1_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="144.00,12.00 146.00,12.00 152.00,6.00 152.00,4.00 149.56,4.22 147.56,4.89 146.00,6.00 144.89,7.56 144.22,9.56"/>
    </edge>
    <edge id=":b1_w2" function="walkingarea">
        <lane id=":b1_w2_0" index="0" allow="pedestrian" speed="2.78" length="15.42" width="4.00" shape="148.00,-4.00 152.00,-4.00 152.00,-6.00 128.00,-6.00 128.00,-4.00 132.00,-4.00"/>
    </edge>
    <edge id=":h1a_0" function="internal">
        <lane id=":h1a_0_0" index="0" disallow="pedestrian" speed="13.89" length="24.00" width="4.00" shape="152.00,132.00 128.00,132.00"/>
    </edge>
    <edge id=":h1a_1" function="internal">
        <lane id=":h1a_1_0" index="0" disallow="pedestrian" speed="10.02" length="6.51" width="4.00" shape="152.00,132.00 145.88,131.12 145.60,130.96"/>
    </edge>
    <edge id=":h1a_6" function="internal">
        <lane id=":h1a_6_0" index="0" disallow="pedestrian" speed="10.02" length="16.07" width="4.00" shape="145.60,130.96 141.50,128.50 138.88,124.12 138.00,118.00"/>
    </edge>
    <edge id=":h1a_2" function="internal">
        <lane id=":h1a_2_0" index="0" disallow="pedestrian" speed="8.56" length="12.09" width="4.00" shape="142.00,118.00 142.62,122.38 144.50,125.50 147.62,127.38 148.00,127.43"/>
    </edge>
    <edge id=":h1a_3" function="internal">
        <lane id=":h1a_3_0" index="0" disallow="pedestrian" speed="10.02" length="18.54" width="4.00" shape="142.00,118.00 141.12,124.12 138.50,128.50 134.12,131.12 132.00,131.43"/>
    </edge>
    <edge id=":h1a_7" function="internal">
        <lane id=":h1a_7_0" index="0" disallow="pedestrian" speed="8.56" length="4.04" width="4.00" shape="148.00,127.43 152.00,128.00"/>
    </edge>
    <edge id=":h1a_8" function="internal">
        <lane id=":h1a_8_0" index="0" disallow="pedestrian" speed="10.02" length="4.04" width="4.00" shape="132.00,131.43 128.00,132.00"/>
    </edge>
    <edge id=":h1a_4" function="internal">
        <lane id=":h1a_4_0" index="0" disallow="pedestrian" speed="8.56" length="12.09" width="4.00" shape="128.00,128.00 132.38,127.38 135.50,125.50 137.38,122.38 137.43,122.00"/>
    </edge>
    <edge id=":h1a_5" function="internal">
        <lane id=":h1a_5_0" index="0" disallow="pedestrian" speed="13.89" length="24.00" width="4.00" shape="128.00,128.00 152.00,128.00"/>
    </edge>
    <edge id=":h1a_9" function="internal">
        <lane id=":h1a_9_0" index="0" disallow="pedestrian" speed="8.56" length="4.04" width="4.00" shape="137.43,122.00 138.00,118.00"/>
    </edge>
    <edge id=":h1a_c0" function="crossing" crossingEdges="h1a_h1b h1b_h1a">
        <lane id=":h1a_c0_0" index="0" allow="pedestrian" speed="2.78" length="8.00" width="4.00" shape="150.00,126.00 150.00,134.00" outlineShape="152.00,125.90 152.00,134.10 148.00,134.00 148.00,125.26 149.56,125.78"/>
    </edge>
    <edge id=":h1a_c1" function="crossing" crossingEdges="h1a_b1 b1_h1a">
        <lane id=":h1a_c1_0" index="0" allow="pedestrian" speed="2.78" length="8.00" width="4.00" shape="136.00,120.00 144.00,120.00" outlineShape="135.90,118.00 144.10,118.00 144.22,120.44 144.74,122.00 135.26,122.00 135.78,120.44"/>
    </edge>
    <edge id=":h1a_c2" function="crossing" crossingEdges="h1a_l1 l1_h1a">
        <lane id=":h1a_c2_0" index="0" allow="pedestrian" speed="2.78" length="8.00" width="4.00" shape="130.00,134.00 130.00,126.00" outlineShape="128.00,134.10 128.00,125.90 130.44,125.78 132.00,125.26 132.00,134.00"/>
    </edge>
    <edge id=":h1a_w0" function="walkingarea">
        <lane id=":h1a_w0_0" index="0" allow="pedestrian" speed="2.78" length="15.42" width="4.00" shape="132.00,134.00 128.00,134.00 128.00,136.00 152.00,136.00 152.00,134.00 148.00,134.00"/>
    </edge>
    <edge id=":h1a_w1" function="walkingarea">
        <lane id=":h1a_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="152.00,126.00 152.00,124.00 146.00,118.00 144.00,118.00 144.22,120.44 144.89,122.44 146.00,124.00 147.56,125.11 149.56,125.78"/>
    </edge>
    <edge id=":h1a_w2" function="walkingarea">
        <lane id=":h1a_w2_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="136.00,118.00 134.00,118.00 128.00,124.00 128.00,126.00 130.44,125.78 132.44,125.11 134.00,124.00 135.11,122.44 135.78,120.44"/>
    </edge>
    <edge id=":h1b_0" function="internal">
        <lane id=":h1b_0_0" index="0" disallow="pedestrian" speed="8.56" length="12.09" width="4.00" shape="268.00,142.00 267.38,137.62 265.50,134.50 262.38,132.62 262.00,132.57"/>
    </edge>
    <edge id=":h1b_1" function="internal">
        <lane id=":h1b_1_0" index="0" disallow="pedestrian" speed="10.02" length="18.54" width="4.00" shape="268.00,142.00 268.88,135.88 271.50,131.50 275.88,128.88 278.00,128.57"/>
    </edge>
    <edge id=":h1b_6" function="internal">
        <lane id=":h1b_6_0" index="0" disallow="pedestrian" speed="8.56" length="4.04" width="4.00" shape="262.00,132.57 258.00,132.00"/>
    </edge>
    <edge id=":h1b_7" function="internal">
        <lane id=":h1b_7_0" index="0" disallow="pedestrian" speed="10.02" length="4.04" width="4.00" shape="278.00,128.57 282.00,128.00"/>
    </edge>
    <edge id=":h1b_2" function="internal">
        <lane id=":h1b_2_0" index="0" disallow="pedestrian" speed="8.56" length="12.09" width="4.00" shape="282.00,132.00 277.62,132.62 274.50,134.50 272.62,137.62 272.57,138.00"/>
    </edge>
    <edge id=":h1b_3" function="internal">
        <lane id=":h1b_3_0" index="0" disallow="pedestrian" speed="13.89" length="24.00" width="4.00" shape="282.00,132.00 258.00,132.00"/>
    </edge>
    <edge id=":h1b_8" function="internal">
        <lane id=":h1b_8_0" index="0" disallow="pedestrian" speed="8.56" length="4.04" width="4.00" shape="272.57,138.00 272.00,142.00"/>
    </edge>
    <edge id=":h1b_4" function="internal">
        <lane id=":h1b_4_0" index="0" disallow="pedestrian" speed="13.89" length="24.00" width="4.00" shape="258.00,128.00 282.00,128.00"/>
    </edge>
    <edge id=":h1b_5" function="internal">
        <lane id=":h1b_5_0" index="0" disallow="pedestrian" speed="10.02" length="6.51" width="4.00" shape="258.00,128.00 264.12,128.88 264.40,129.04"/>
    </edge>
    <edge id=":h1b_9" function="internal">
        <lane id=":h1b_9_0" index="0" disallow="pedestrian" speed="10.02" length="16.07" width="4.00" shape="264.40,129.04 268.50,131.50 271.12,135.88 272.00,142.00"/>
    </edge>
    <edge id=":h1b_c0" function="crossing" crossingEdges="h1b_v3m v3m_h1b">
        <lane id=":h1b_c0_0" index="0" allow="pedestrian" speed="2.78" length="8.00" width="4.00" shape="274.00,140.00 266.00,140.00" outlineShape="274.00,142.00 266.00,142.00 265.78,139.56 265.26,138.00 274.74,138.00 274.22,139.56"/>
    </edge>
    <edge id=":h1b_c1" function="crossing" crossingEdges="h1b_r1 r1_h1b">
        <lane id=":h1b_c1_0" index="0" allow="pedestrian" speed="2.78" length="8.00" width="4.00" shape="280.00,126.00 280.00,134.00" outlineShape="282.00,125.90 282.00,134.10 279.56,134.22 278.00,134.74 278.00,126.00"/>
    </edge>
    <edge id=":h1b_c2" function="crossing" crossingEdges="h1b_h1a h1a_h1b">
        <lane id=":h1b_c2_0" index="0" allow="pedestrian" speed="2.78" length="8.00" width="4.00" shape="260.00,134.00 260.00,126.00" outlineShape="258.00,134.10 258.00,125.90 262.00,126.00 262.00,134.74 260.44,134.22"/>
    </edge>
    <edge id=":h1b_w0" function="walkingarea">
        <lane id=":h1b_w0_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="258.00,134.00 258.00,136.00 264.00,142.00 266.00,142.00 265.78,139.56 265.11,137.56 264.00,136.00 262.44,134.89 260.44,134.22"/>
    </edge>
    <edge id=":h1b_w1" function="walkingarea">
        <lane id=":h1b_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="274.00,142.00 276.00,142.00 282.00,136.00 282.00,134.00 279.56,134.22 277.56,134.89 276.00,136.00 274.89,137.56 274.22,139.56"/>
    </edge>
    <edge id=":h1b_w2" function="walkingarea">
        <lane id=":h1b_w2_0" index="0" allow="pedestrian" speed="2.78" length="15.42" width="4.00" shape="278.00,126.00 282.00,126.00 282.00,124.00 258.00,124.00 258.00,126.00 262.00,126.00"/>
    </edge>
    <edge id=":h2a_0" function="internal">
        <lane id=":h2a_0_0" index="0" disallow="pedestrian" speed="8.56" length="16.13" width="4.00" shape="128.00,242.00 127.38,237.62 125.50,234.50 122.38,232.62 118.00,232.00"/>
    </edge>
    <edge id=":h2a_1" function="internal">
        <lane id=":h2a_1_0" index="0" disallow="pedestrian" speed="10.02" length="22.58" width="4.00" shape="128.00,242.00 128.88,235.88 131.50,231.50 135.88,228.88 142.00,228.00"/>
    </edge>
    <edge id=":h2a_2" function="internal">
        <lane id=":h2a_2_0" index="0" disallow="pedestrian" speed="8.56" length="12.09" width="4.00" shape="142.00,232.00 137.62,232.62 134.50,234.50 132.62,237.62 132.57,238.00"/>
    </edge>
    <edge id=":h2a_3" function="internal">
        <lane id=":h2a_3_0" index="0" disallow="pedestrian" speed="13.89" length="24.00" width="4.00" shape="142.00,232.00 118.00,232.00"/>
    </edge>
    <edge id=":h2a_6" function="internal">
        <lane id=":h2a_6_0" index="0" disallow="pedestrian" speed="8.56" length="4.04" width="4.00" shape="132.57,238.00 132.00,242.00"/>
    </edge>
    <edge id=":h2a_4" function="internal">
        <lane id=":h2a_4_0" index="0" disallow="pedestrian" speed="13.89" length="24.00" width="4.00" shape="118.00,228.00 142.00,228.00"/>
    </edge>
    <edge id=":h2a_5" function="internal">
        <lane id=":h2a_5_0" index="0" disallow="pedestrian" speed="10.02" length="6.51" width="4.00" shape="118.00,228.00 124.12,228.88 124.40,229.04"/>
    </edge>
    <edge id=":h2a_7" function="internal">
        <lane id=":h2a_7_0" index="0" disallow="pedestrian" speed="10.02" length="16.07" width="4.00" shape="124.40,229.04 128.50,231.50 131.12,235.88 132.00,242.00"/>
    </edge>
    <edge id=":h2a_c0" function="crossing" crossingEdges="h2a_t4 t4_h2a">
        <lane id=":h2a_c0_0" index="0" allow="pedestrian" speed="2.78" length="8.00" width="4.00" shape="134.00,240.00 126.00,240.00" outlineShape="134.10,242.00 125.90,242.00 125.78,239.56 125.26,238.00 134.74,238.00 134.22,239.56"/>
    </edge>
    <edge id=":h2a_c1" function="crossing" crossingEdges="h2a_v3m v3m_h2a">
        <lane id=":h2a_c1_0" index="0" allow="pedestrian" speed="2.78" length="8.00" width="4.00" shape="140.00,226.00 140.00,234.00" outlineShape="142.00,225.90 142.00,234.10 139.56,234.22 138.00,234.74 138.00,226.00"/>
    </edge>
    <edge id=":h2a_c2" function="crossing" crossingEdges="h2a_l2 l2_h2a">
        <lane id=":h2a_c2_0" index="0" allow="pedestrian" speed="2.78" length="8.00" width="4.00" shape="120.00,234.00 120.00,226.00" outlineShape="118.00,234.10 118.00,225.90 122.00,226.00 122.00,234.74 120.44,234.22"/>
    </edge>
    <edge id=":h2a_w0" function="walkingarea">
        <lane id=":h2a_w0_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="118.00,234.00 118.00,236.00 124.00,242.00 126.00,242.00 125.78,239.56 125.11,237.56 124.00,236.00 122.44,234.89 120.44,234.22"/>
    </edge>
    <edge id=":h2a_w1" function="walkingarea">
        <lane id=":h2a_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="134.00,242.00 136.00,242.00 142.00,236.00 142.00,234.00 139.56,234.22 137.56,234.89 136.00,236.00 134.89,237.56 134.22,239.56"/>
    </edge>
    <edge id=":h2a_w2" function="walkingarea">
        <lane id=":h2a_w2_0" index="0" allow="pedestrian" speed="2.78" length="15.42" width="4.00" shape="138.00,226.00 142.00,226.00 142.00,224.00 118.00,224.00 118.00,226.00 122.00,226.00"/>
    </edge>
    <edge id=":l1_0" function="internal">
        <lane id=":l1_0_0" index="0" disallow="pedestrian" speed="13.89" length="24.00" width="4.00" shape="-2.00,142.00 -2.00,118.00"/>
    </edge>
    <edge id=":l1_1" function="internal">
        <lane id=":l1_1_0" index="0" disallow="pedestrian" speed="10.02" length="6.51" width="4.00" shape="-2.00,142.00 -1.13,135.88 -0.96,135.60"/>
    </edge>
    <edge id=":l1_6" function="internal">
        <lane id=":l1_6_0" index="0" disallow="pedestrian" speed="10.02" length="16.07" width="4.00" shape="-0.96,135.60 1.50,131.50 5.87,128.88 12.00,128.00"/>
    </edge>
    <edge id=":l1_2" function="internal">
        <lane id=":l1_2_0" index="0" disallow="pedestrian" speed="8.56" length="12.09" width="4.00" shape="12.00,132.00 7.62,132.62 4.50,134.50 2.62,137.62 2.57,138.00"/>
    </edge>
    <edge id=":l1_3" function="internal">
        <lane id=":l1_3_0" index="0" disallow="pedestrian" speed="10.02" length="18.54" width="4.00" shape="12.00,132.00 5.87,131.12 1.50,128.50 -1.13,124.12 -1.43,122.00"/>
    </edge>
    <edge id=":l1_7" function="internal">
        <lane id=":l1_7_0" index="0" disallow="pedestrian" speed="8.56" length="4.04" width="4.00" shape="2.57,138.00 2.00,142.00"/>
    </edge>
    <edge id=":l1_8" function="internal">
        <lane id=":l1_8_0" index="0" disallow="pedestrian" speed="10.02" length="4.04" width="4.00" shape="-1.43,122.00 -2.00,118.00"/>
    </edge>
    <edge id=":l1_4" function="internal">
        <lane id=":l1_4_0" index="0" disallow="pedestrian" speed="8.56" length="12.09" width="4.00" shape="2.00,118.00 2.62,122.38 4.50,125.50 7.62,127.38 8.00,127.43"/>
    </edge>
    <edge id=":l1_5" function="internal">
        <lane id=":l1_5_0" index="0" disallow="pedestrian" speed="13.89" length="24.00" width="4.00" shape="2.00,118.00 2.00,142.00"/>
    </edge>
    <edge id=":l1_9" function="internal">
        <lane id=":l1_9_0" index="0" disallow="pedestrian" speed="8.56" length="4.04" width="4.00" shape="8.00,127.43 12.00,128.00"/>
    </edge>
    <edge id=":l1_c0" function="crossing" crossingEdges="l1_l2 l2_l1">
        <lane id=":l1_c0_0" index="0" allow="pedestrian" speed="2.78" length="8.00" width="4.00" shape="4.00,140.00 -4.00,140.00" outlineShape="4.10,142.00 -4.10,142.00 -4.00,138.00 4.74,138.00 4.22,139.56"/>
    </edge>
    <edge id=":l1_c1" function="crossing" crossingEdges="l1_h1a h1a_l1">
        <lane id=":l1_c1_0" index="0" allow="pedestrian" speed="2.78" length="8.00" width="4.00" shape="10.00,126.00 10.00,134.00" outlineShape="12.00,125.90 12.00,134.10 9.56,134.22 8.00,134.74 8.00,125.26 9.56,125.78"/>
    </edge>
    <edge id=":l1_c2" function="crossing" crossingEdges="l1_b1 b1_l1">
        <lane id=":l1_c2_0" index="0" allow="pedestrian" speed="2.78" length="8.00" width="4.00" shape="-4.00,120.00 4.00,120.00" outlineShape="-4.10,118.00 4.00,118.00 4.22,120.44 4.74,122.00 -4.00,122.00"/>
    </edge>
    <edge id=":l1_w0" function="walkingarea">
        <lane id=":l1_w0_0" index="0" allow="pedestrian" speed="2.78" length="15.42" width="4.00" shape="-4.00,122.00 -4.00,118.00 -6.00,118.00 -6.00,142.00 -4.00,142.00 -4.00,138.00"/>
    </edge>
    <edge id=":l1_w1" function="walkingarea">
        <lane id=":l1_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="4.00,142.00 6.00,142.00 12.00,136.00 12.00,134.00 9.56,134.22 7.56,134.89 6.00,136.00 4.89,137.56 4.22,139.56"/>
    </edge>
    <edge id=":l1_w2" function="walkingarea">
        <lane id=":l1_w2_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="12.00,126.00 12.00,124.00 6.00,118.00 4.00,118.00 4.22,120.44 4.89,122.44 6.00,124.00 7.56,125.11 9.56,125.78"/>
    </edge>
    <edge id=":l2_0" function="internal">
        <lane id=":l2_0_0" index="0" disallow="pedestrian" speed="13.89" length="24.00" width="4.00" shape="-2.00,242.00 -2.00,218.00"/>
    </edge>
    <edge id=":l2_1" function="internal">
        <lane id=":l2_1_0" index="0" disallow="pedestrian" speed="10.02" length="6.51" width="4.00" shape="-2.00,242.00 -1.13,235.88 -0.96,235.60"/>
    </edge>
    <edge id=":l2_6" function="internal">
        <lane id=":l2_6_0" index="0" disallow="pedestrian" speed="10.02" length="16.07" width="4.00" shape="-0.96,235.60 1.50,231.50 5.87,228.88 12.00,228.00"/>
    </edge>
    <edge id=":l2_2" function="internal">
        <lane id=":l2_2_0" index="0" disallow="pedestrian" speed="8.56" length="12.09" width="4.00" shape="12.00,232.00 7.62,232.62 4.50,234.50 2.62,237.62 2.57,238.00"/>
    </edge>
    <edge id=":l2_3" function="internal">
        <lane id=":l2_3_0" index="0" disallow="pedestrian" speed="10.02" length="18.54" width="4.00" shape="12.00,232.00 5.87,231.12 1.50,228.50 -1.13,224.12 -1.43,222.00"/>
    </edge>
    <edge id=":l2_7" function="internal">
        <lane id=":l2_7_0" index="0" disallow="pedestrian" speed="8.56" length="4.04" width="4.00" shape="2.57,238.00 2.00,242.00"/>
    </edge>
    <edge id=":l2_8" function="internal">
        <lane id=":l2_8_0" index="0" disallow="pedestrian" speed="10.02" length="4.04" width="4.00" shape="-1.43,222.00 -2.00,218.00"/>
    </edge>
    <edge id=":l2_4" function="internal">
        <lane id=":l2_4_0" index="0" disallow="pedestrian" speed="8.56" length="12.09" width="4.00" shape="2.00,218.00 2.62,222.38 4.50,225.50 7.62,227.38 8.00,227.43"/>
    </edge>
    <edge id=":l2_5" function="internal">
        <lane id=":l2_5_0" index="0" disallow="pedestrian" speed="13.89" length="24.00" width="4.00" shape="2.00,218.00 2.00,242.00"/>
    </edge>
    <edge id=":l2_9" function="internal">
        <lane id=":l2_9_0" index="0" disallow="pedestrian" speed="8.56" length="4.04" width="4.00" shape="8.00,227.43 12.00,228.00"/>
    </edge>
    <edge id=":l2_c0" function="crossing" crossingEdges="l2_t4 t4_l2">
        <lane id=":l2_c0_0" index="0" allow="pedestrian" speed="2.78" length="8.00" width="4.00" shape="4.00,240.00 -4.00,240.00" outlineShape="4.10,242.00 -4.10,242.00 -4.00,238.00 4.74,238.00 4.22,239.56"/>
    </edge>
    <edge id=":l2_c1" function="crossing" crossingEdges="l2_h2a h2a_l2">
        <lane id=":l2_c1_0" index="0" allow="pedestrian" speed="2.78" length="8.00" width="4.00" shape="10.00,226.00 10.00,234.00" outlineShape="12.00,225.90 12.00,234.10 9.56,234.22 8.00,234.74 8.00,225.26 9.56,225.78"/>
    </edge>
    <edge id=":l2_c2" function="crossing" crossingEdges="l2_l1 l1_l2">
        <lane id=":l2_c2_0" index="0" allow="pedestrian" speed="2.78" length="8.00" width="4.00" shape="-4.00,220.00 4.00,220.00" outlineShape="-4.10,218.00 4.00,218.00 4.22,220.44 4.74,222.00 -4.00,222.00"/>
    </edge>
    <edge id=":l2_w0" function="walkingarea">
        <lane id=":l2_w0_0" index="0" allow="pedestrian" speed="2.78" length="15.42" width="4.00" shape="-4.00,222.00 -4.00,218.00 -6.00,218.00 -6.00,242.00 -4.00,242.00 -4.00,238.00"/>
    </edge>
    <edge id=":l2_w1" function="walkingarea">
        <lane id=":l2_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="4.00,242.00 6.00,242.00 12.00,236.00 12.00,234.00 9.56,234.22 7.56,234.89 6.00,236.00 4.89,237.56 4.22,239.56"/>
    </edge>
    <edge id=":l2_w2" function="walkingarea">
        <lane id=":l2_w2_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="12.00,226.00 12.00,224.00 6.00,218.00 4.00,218.00 4.22,220.44 4.89,222.44 6.00,224.00 7.56,225.11 9.56,225.78"/>
    </edge>
    <edge id=":r1_0" function="internal">
        <lane id=":r1_0_0" index="0" disallow="pedestrian" speed="8.56" length="12.09" width="4.00" shape="398.00,142.00 397.38,137.62 395.50,134.50 392.38,132.62 392.00,132.57"/>
    </edge>
    <edge id=":r1_1" function="internal">
        <lane id=":r1_1_0" index="0" disallow="pedestrian" speed="13.89" length="24.00" width="4.00" shape="398.00,142.00 398.00,118.00"/>
    </edge>
    <edge id=":r1_6" function="internal">
        <lane id=":r1_6_0" index="0" disallow="pedestrian" speed="8.56" length="4.04" width="4.00" shape="392.00,132.57 388.00,132.00"/>
    </edge>
    <edge id=":r1_2" function="internal">
        <lane id=":r1_2_0" index="0" disallow="pedestrian" speed="13.89" length="24.00" width="4.00" shape="402.00,118.00 402.00,142.00"/>
    </edge>
    <edge id=":r1_3" function="internal">
        <lane id=":r1_3_0" index="0" disallow="pedestrian" speed="10.02" length="6.51" width="4.00" shape="402.00,118.00 401.12,124.12 400.96,124.40"/>
    </edge>
    <edge id=":r1_7" function="internal">
        <lane id=":r1_7_0" index="0" disallow="pedestrian" speed="10.02" length="16.07" width="4.00" shape="400.96,124.40 398.50,128.50 394.12,131.12 388.00,132.00"/>
    </edge>
    <edge id=":r1_4" function="internal">
        <lane id=":r1_4_0" index="0" disallow="pedestrian" speed="8.56" length="12.09" width="4.00" shape="388.00,128.00 392.38,127.38 395.50,125.50 397.38,122.38 397.43,122.00"/>
    </edge>
    <edge id=":r1_5" function="internal">
        <lane id=":r1_5_0" index="0" disallow="pedestrian" speed="10.02" length="18.54" width="4.00" shape="388.00,128.00 394.12,128.88 398.50,131.50 401.12,135.88 401.43,138.00"/>
    </edge>
    <edge id=":r1_8" function="internal">
        <lane id=":r1_8_0" index="0" disallow="pedestrian" speed="8.56" length="4.04" width="4.00" shape="397.43,122.00 398.00,118.00"/>
    </edge>
    <edge id=":r1_9" function="internal">
        <lane id=":r1_9_0" index="0" disallow="pedestrian" speed="10.02" length="4.04" width="4.00" shape="401.43,138.00 402.00,142.00"/>
    </edge>
    <edge id=":r1_c0" function="crossing" crossingEdges="r1_t1 t1_r1">
        <lane id=":r1_c0_0" index="0" allow="pedestrian" speed="2.78" length="8.00" width="4.00" shape="404.00,140.00 396.00,140.00" outlineShape="404.00,142.00 396.00,142.00 395.78,139.56 395.26,138.00 404.00,138.00"/>
    </edge>
    <edge id=":r1_c1" function="crossing" crossingEdges="r1_b1 b1_r1">
        <lane id=":r1_c1_0" index="0" allow="pedestrian" speed="2.78" length="8.00" width="4.00" shape="396.00,120.00 404.00,120.00" outlineShape="396.00,118.00 404.00,118.00 404.00,122.00 395.26,122.00 395.78,120.44"/>
    </edge>
    <edge id=":r1_c2" function="crossing" crossingEdges="r1_h1b h1b_r1">
        <lane id=":r1_c2_0" index="0" allow="pedestrian" speed="2.78" length="8.00" width="4.00" shape="390.00,134.00 390.00,126.00" outlineShape="388.00,134.10 388.00,125.90 390.44,125.78 392.00,125.26 392.00,134.74 390.44,134.22"/>
    </edge>
    <edge id=":r1_w0" function="walkingarea">
        <lane id=":r1_w0_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="388.00,134.00 388.00,136.00 394.00,142.00 396.00,142.00 395.78,139.56 395.11,137.56 394.00,136.00 392.44,134.89 390.44,134.22"/>
    </edge>
    <edge id=":r1_w1" function="walkingarea">
        <lane id=":r1_w1_0" index="0" allow="pedestrian" speed="2.78" length="15.42" width="4.00" shape="404.00,138.00 404.00,142.00 406.00,142.00 406.00,118.00 404.00,118.00 404.00,122.00"/>
    </edge>
    <edge id=":r1_w2" function="walkingarea">
        <lane id=":r1_w2_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="396.00,118.00 394.00,118.00 388.00,124.00 388.00,126.00 390.44,125.78 392.44,125.11 394.00,124.00 395.11,122.44 395.78,120.44"/>
    </edge>
    <edge id=":t1_0" function="internal">
        <lane id=":t1_0_0" index="0" disallow="pedestrian" speed="13.89" length="24.00" width="4.00" shape="282.00,332.00 258.00,332.00"/>
    </edge>
    <edge id=":t1_1" function="internal">
        <lane id=":t1_1_0" index="0" disallow="pedestrian" speed="10.02" length="6.51" width="4.00" shape="282.00,332.00 275.88,331.12 275.60,330.96"/>
    </edge>
    <edge id=":t1_6" function="internal">
        <lane id=":t1_6_0" index="0" disallow="pedestrian" speed="10.02" length="16.07" width="4.00" shape="275.60,330.96 271.50,328.50 268.88,324.12 268.00,318.00"/>
    </edge>
    <edge id=":t1_2" function="internal">
        <lane id=":t1_2_0" index="0" disallow="pedestrian" speed="8.56" length="12.09" width="4.00" shape="272.00,318.00 272.62,322.38 274.50,325.50 277.62,327.38 278.00,327.43"/>
    </edge>
    <edge id=":t1_3" function="internal">
        <lane id=":t1_3_0" index="0" disallow="pedestrian" speed="10.02" length="18.54" width="4.00" shape="272.00,318.00 271.12,324.12 268.50,328.50 264.12,331.12 262.00,331.43"/>
    </edge>
    <edge id=":t1_7" function="internal">
        <lane id=":t1_7_0" index="0" disallow="pedestrian" speed="8.56" length="4.04" width="4.00" shape="278.00,327.43 282.00,328.00"/>
    </edge>
    <edge id=":t1_8" function="internal">
        <lane id=":t1_8_0" index="0" disallow="pedestrian" speed="10.02" length="4.04" width="4.00" shape="262.00,331.43 258.00,332.00"/>
    </edge>
    <edge id=":t1_4" function="internal">
        <lane id=":t1_4_0" index="0" disallow="pedestrian" speed="8.56" length="12.09" width="4.00" shape="258.00,328.00 262.38,327.38 265.50,325.50 267.38,322.38 267.43,322.00"/>
    </edge>
    <edge id=":t1_5" function="internal">
        <lane id=":t1_5_0" index="0" disallow="pedestrian" speed="13.89" length="24.00" width="4.00" shape="258.00,328.00 282.00,328.00"/>
    </edge>
    <edge id=":t1_9" function="internal">
        <lane id=":t1_9_0" index="0" disallow="pedestrian" speed="8.56" length="4.04" width="4.00" shape="267.43,322.00 268.00,318.00"/>
    </edge>
    <edge id=":t1_c0" function="crossing" crossingEdges="t1_r1 r1_t1">
        <lane id=":t1_c0_0" index="0" allow="pedestrian" speed="2.78" length="8.00" width="4.00" shape="280.00,326.00 280.00,334.00" outlineShape="282.00,326.00 282.00,334.00 278.00,334.00 278.00,325.26 279.56,325.78"/>
    </edge>
    <edge id=":t1_c1" function="crossing" crossingEdges="t1_v3m v3m_t1">
        <lane id=":t1_c1_0" index="0" allow="pedestrian" speed="2.78" length="8.00" width="4.00" shape="266.00,320.00 274.00,320.00" outlineShape="266.00,318.00 274.00,318.00 274.22,320.44 274.74,322.00 265.26,322.00 265.78,320.44"/>
    </edge>
    <edge id=":t1_c2" function="crossing" crossingEdges="t1_t4 t4_t1">
        <lane id=":t1_c2_0" index="0" allow="pedestrian" speed="2.78" length="8.00" width="4.00" shape="260.00,334.00 260.00,326.00" outlineShape="258.00,334.00 258.00,326.00 260.44,325.78 262.00,325.26 262.00,334.00"/>
    </edge>
    <edge id=":t1_w0" function="walkingarea">
        <lane id=":t1_w0_0" index="0" allow="pedestrian" speed="2.78" length="15.42" width="4.00" shape="262.00,334.00 258.00,334.00 258.00,336.00 282.00,336.00 282.00,334.00 278.00,334.00"/>
    </edge>
    <edge id=":t1_w1" function="walkingarea">
        <lane id=":t1_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="282.00,326.00 282.00,324.00 276.00,318.00 274.00,318.00 274.22,320.44 274.89,322.44 276.00,324.00 277.56,325.11 279.56,325.78"/>
    </edge>
    <edge id=":t1_w2" function="walkingarea">
        <lane id=":t1_w2_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="266.00,318.00 264.00,318.00 258.00,324.00 258.00,326.00 260.44,325.78 262.44,325.11 264.00,324.00 265.11,322.44 265.78,320.44"/>
    </edge>
    <edge id=":t4_0" function="internal">
        <lane id=":t4_0_0" index="0" disallow="pedestrian" speed="13.89" length="24.00" width="4.00" shape="142.00,332.00 118.00,332.00"/>
    </edge>
    <edge id=":t4_1" function="internal">
        <lane id=":t4_1_0" index="0" disallow="pedestrian" speed="10.02" length="6.51" width="4.00" shape="142.00,332.00 135.88,331.12 135.60,330.96"/>
    </edge>
    <edge id=":t4_6" function="internal">
        <lane id=":t4_6_0" index="0" disallow="pedestrian" speed="10.02" length="16.07" width="4.00" shape="135.60,330.96 131.50,328.50 128.88,324.12 128.00,318.00"/>
    </edge>
    <edge id=":t4_2" function="internal">
        <lane id=":t4_2_0" index="0" disallow="pedestrian" speed="8.56" length="16.13" width="4.00" shape="132.00,318.00 132.62,322.38 134.50,325.50 137.62,327.38 142.00,328.00"/>
    </edge>
    <edge id=":t4_3" function="internal">
        <lane id=":t4_3_0" index="0" disallow="pedestrian" speed="10.02" length="22.58" width="4.00" shape="132.00,318.00 131.12,324.12 128.50,328.50 124.12,331.12 118.00,332.00"/>
    </edge>
    <edge id=":t4_4" function="internal">
        <lane id=":t4_4_0" index="0" disallow="pedestrian" speed="8.56" length="12.09" width="4.00" shape="118.00,328.00 122.38,327.38 125.50,325.50 127.38,322.38 127.43,322.00"/>
    </edge>
    <edge id=":t4_5" function="internal">
        <lane id=":t4_5_0" index="0" disallow="pedestrian" speed="13.89" length="24.00" width="4.00" shape="118.00,328.00 142.00,328.00"/>
    </edge>
    <edge id=":t4_7" function="internal">
        <lane id=":t4_7_0" index="0" disallow="pedestrian" speed="8.56" length="4.04" width="4.00" shape="127.43,322.00 128.00,318.00"/>
    </edge>
    <edge id=":t4_c0" function="crossing" crossingEdges="t4_t1 t1_t4">
        <lane id=":t4_c0_0" index="0" allow="pedestrian" speed="2.78" length="8.00" width="4.00" shape="140.00,326.00 140.00,334.00" outlineShape="142.00,326.00 142.00,334.00 138.00,334.00 138.00,325.26 139.56,325.78"/>
    </edge>
    <edge id=":t4_c1" function="crossing" crossingEdges="t4_h2a h2a_t4">
        <lane id=":t4_c1_0" index="0" allow="pedestrian" speed="2.78" length="8.00" width="4.00" shape="126.00,320.00 134.00,320.00" outlineShape="125.90,318.00 134.10,318.00 134.22,320.44 134.74,322.00 125.26,322.00 125.78,320.44"/>
    </edge>
    <edge id=":t4_c2" function="crossing" crossingEdges="t4_l2 l2_t4">
        <lane id=":t4_c2_0" index="0" allow="pedestrian" speed="2.78" length="8.00" width="4.00" shape="120.00,334.00 120.00,326.00" outlineShape="118.00,334.00 118.00,326.00 120.44,325.78 122.00,325.26 122.00,334.00"/>
    </edge>
    <edge id=":t4_w0" function="walkingarea">
        <lane id=":t4_w0_0" index="0" allow="pedestrian" speed="2.78" length="15.42" width="4.00" shape="122.00,334.00 118.00,334.00 118.00,336.00 142.00,336.00 142.00,334.00 138.00,334.00"/>
    </edge>
    <edge id=":t4_w1" function="walkingarea">
        <lane id=":t4_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="142.00,326.00 142.00,324.00 136.00,318.00 134.00,318.00 134.22,320.44 134.89,322.44 136.00,324.00 137.56,325.11 139.56,325.78"/>
    </edge>
    <edge id=":t4_w2" function="walkingarea">
        <lane id=":t4_w2_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="126.00,318.00 124.00,318.00 118.00,324.00 118.00,326.00 120.44,325.78 122.44,325.11 124.00,324.00 125.11,322.44 125.78,320.44"/>
    </edge>
    <edge id=":v3m_0" function="internal">
        <lane id=":v3m_0_0" index="0" disallow="pedestrian" speed="8.56" length="12.09" width="4.00" shape="268.00,242.00 267.38,237.62 265.50,234.50 262.38,232.62 262.00,232.57"/>
    </edge>
    <edge id=":v3m_1" function="internal">
        <lane id=":v3m_1_0" index="0" disallow="pedestrian" speed="13.89" length="24.00" width="4.00" shape="268.00,242.00 268.00,218.00"/>
    </edge>
    <edge id=":v3m_6" function="internal">
        <lane id=":v3m_6_0" index="0" disallow="pedestrian" speed="8.56" length="4.04" width="4.00" shape="262.00,232.57 258.00,232.00"/>
    </edge>
    <edge id=":v3m_2" function="internal">
        <lane id=":v3m_2_0" index="0" disallow="pedestrian" speed="13.89" length="24.00" width="4.00" shape="272.00,218.00 272.00,242.00"/>
    </edge>
    <edge id=":v3m_3" function="internal">
        <lane id=":v3m_3_0" index="0" disallow="pedestrian" speed="10.02" length="6.51" width="4.00" shape="272.00,218.00 271.12,224.12 270.96,224.40"/>
    </edge>
    <edge id=":v3m_7" function="internal">
        <lane id=":v3m_7_0" index="0" disallow="pedestrian" speed="10.02" length="16.07" width="4.00" shape="270.96,224.40 268.50,228.50 264.12,231.12 258.00,232.00"/>
    </edge>
    <edge id=":v3m_4" function="internal">
        <lane id=":v3m_4_0" index="0" disallow="pedestrian" speed="8.56" length="16.13" width="4.00" shape="258.00,228.00 262.38,227.38 265.50,225.50 267.38,222.38 268.00,218.00"/>
    </edge>
    <edge id=":v3m_5" function="internal">
        <lane id=":v3m_5_0" index="0" disallow="pedestrian" speed="10.02" length="22.58" width="4.00" shape="258.00,228.00 264.12,228.88 268.50,231.50 271.12,235.88 272.00,242.00"/>
    </edge>
    <edge id=":v3m_c0" function="crossing" crossingEdges="v3m_t1 t1_v3m">
        <lane id=":v3m_c0_0" index="0" allow="pedestrian" speed="2.78" length="8.00" width="4.00" shape="274.00,240.00 266.00,240.00" outlineShape="274.00,242.00 266.00,242.00 265.78,239.56 265.26,238.00 274.00,238.00"/>
    </edge>
    <edge id=":v3m_c1" function="crossing" crossingEdges="v3m_h1b h1b_v3m">
        <lane id=":v3m_c1_0" index="0" allow="pedestrian" speed="2.78" length="8.00" width="4.00" shape="266.00,220.00 274.00,220.00" outlineShape="266.00,218.00 274.00,218.00 274.00,222.00 265.26,222.00 265.78,220.44"/>
    </edge>
    <edge id=":v3m_c2" function="crossing" crossingEdges="v3m_h2a h2a_v3m">
        <lane id=":v3m_c2_0" index="0" allow="pedestrian" speed="2.78" length="8.00" width="4.00" shape="260.00,234.00 260.00,226.00" outlineShape="258.00,234.10 258.00,225.90 260.44,225.78 262.00,225.26 262.00,234.74 260.44,234.22"/>
    </edge>
    <edge id=":v3m_w0" function="walkingarea">
        <lane id=":v3m_w0_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="258.00,234.00 258.00,236.00 264.00,242.00 266.00,242.00 265.78,239.56 265.11,237.56 264.00,236.00 262.44,234.89 260.44,234.22"/>
    </edge>
    <edge id=":v3m_w1" function="walkingarea">
        <lane id=":v3m_w1_0" index="0" allow="pedestrian" speed="2.78" length="15.42" width="4.00" shape="274.00,238.00 274.00,242.00 276.00,242.00 276.00,218.00 274.00,218.00 274.00,222.00"/>
    </edge>
    <edge id=":v3m_w2" function="walkingarea">
        <lane id=":v3m_w2_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="266.00,218.00 264.00,218.00 258.00,224.00 258.00,226.00 260.44,225.78 262.44,225.11 264.00,224.00 265.11,222.44 265.78,220.44"/>
    </edge>

    <edge id="b1_h1a" from="b1" to="h1a" priority="2">
        <lane id="b1_h1a_0" index="0" allow="pedestrian" speed="13.89" length="106.00" width="2.00" shape="145.00,12.00 145.00,118.00"/>
        <lane id="b1_h1a_1" index="1" disallow="pedestrian" speed="13.89" length="106.00" width="4.00" shape="142.00,12.00 142.00,118.00"/>
    </edge>
    <edge id="b1_l1" from="b1" to="l1" priority="3" shape="140.00,0.00 18.00,0.00 14.87,0.27 11.84,1.09 9.00,2.41 6.43,4.21 4.21,6.43 2.41,9.00 1.09,11.84 0.27,14.87 0.00,18.00 0.00,130.00">
        <lane id="b1_l1_0" index="0" allow="pedestrian" speed="13.89" length="232.73" width="2.00" shape="128.00,5.00 18.22,5.00 15.74,5.21 13.56,5.80 11.51,6.76 9.66,8.05 8.05,9.66 6.76,11.51 5.80,13.56 5.21,15.74 5.00,18.22 5.00,118.00"/>
        <lane id="b1_l1_1" index="1" disallow="pedestrian" speed="13.89" length="232.73" width="4.00" shape="128.00,2.00 18.09,2.00 15.22,2.25 12.53,2.98 10.00,4.15 7.72,5.75 5.75,7.72 4.15,10.00 2.98,12.53 2.25,15.22 2.00,18.09 2.00,118.00"/>
    </edge>
    <edge id="b1_r1" from="b1" to="r1" priority="3" shape="140.00,0.00 382.00,0.00 385.13,0.27 388.16,1.09 391.00,2.41 393.57,4.21 395.79,6.43 397.59,9.00 398.91,11.84 399.73,14.87 400.00,18.00 400.00,130.00">
        <lane id="b1_r1_0" index="0" allow="pedestrian" speed="13.89" length="363.75" width="2.00" shape="152.00,-5.00 382.22,-5.00 386.00,-4.67 389.88,-3.62 393.51,-1.94 396.80,0.37 399.63,3.20 401.94,6.49 403.62,10.12 404.67,14.00 405.00,17.78 405.00,118.00"/>
        <lane id="b1_r1_1" index="1" disallow="pedestrian" speed="13.89" length="363.75" width="4.00" shape="152.00,-2.00 382.09,-2.00 385.48,-1.71 388.85,-0.80 392.00,0.67 394.86,2.67 397.33,5.14 399.33,8.00 400.80,11.15 401.71,14.52 402.00,17.91 402.00,118.00"/>
    </edge>
    <edge id="h1a_b1" from="h1a" to="b1" priority="2">
        <lane id="h1a_b1_0" index="0" allow="pedestrian" speed="13.89" length="106.00" width="2.00" shape="135.00,118.00 135.00,12.00"/>
        <lane id="h1a_b1_1" index="1" disallow="pedestrian" speed="13.89" length="106.00" width="4.00" shape="138.00,118.00 138.00,12.00"/>
    </edge>
    <edge id="h1a_h1b" from="h1a" to="h1b" priority="3">
        <lane id="h1a_h1b_0" index="0" allow="pedestrian" speed="13.89" length="106.00" width="2.00" shape="152.00,125.00 258.00,125.00"/>
        <lane id="h1a_h1b_1" index="1" disallow="pedestrian" speed="13.89" length="106.00" width="4.00" shape="152.00,128.00 258.00,128.00"/>
    </edge>
    <edge id="h1a_l1" from="h1a" to="l1" priority="3">
        <lane id="h1a_l1_0" index="0" allow="pedestrian" speed="13.89" length="116.00" width="2.00" shape="128.00,135.00 12.00,135.00"/>
        <lane id="h1a_l1_1" index="1" disallow="pedestrian" speed="13.89" length="116.00" width="4.00" shape="128.00,132.00 12.00,132.00"/>
    </edge>
    <edge id="h1b_h1a" from="h1b" to="h1a" priority="3">
        <lane id="h1b_h1a_0" index="0" allow="pedestrian" speed="13.89" length="106.00" width="2.00" shape="258.00,135.00 152.00,135.00"/>
        <lane id="h1b_h1a_1" index="1" disallow="pedestrian" speed="13.89" length="106.00" width="4.00" shape="258.00,132.00 152.00,132.00"/>
    </edge>
    <edge id="h1b_r1" from="h1b" to="r1" priority="3">
        <lane id="h1b_r1_0" index="0" allow="pedestrian" speed="13.89" length="106.00" width="2.00" shape="282.00,125.00 388.00,125.00"/>
        <lane id="h1b_r1_1" index="1" disallow="pedestrian" speed="13.89" length="106.00" width="4.00" shape="282.00,128.00 388.00,128.00"/>
    </edge>
    <edge id="h1b_v3m" from="h1b" to="v3m" priority="3">
        <lane id="h1b_v3m_0" index="0" allow="pedestrian" speed="13.89" length="76.00" width="2.00" shape="275.00,142.00 275.00,218.00"/>
        <lane id="h1b_v3m_1" index="1" disallow="pedestrian" speed="13.89" length="76.00" width="4.00" shape="272.00,142.00 272.00,218.00"/>
    </edge>
    <edge id="h2a_l2" from="h2a" to="l2" priority="2">
        <lane id="h2a_l2_0" index="0" allow="pedestrian" speed="13.89" length="106.00" width="2.00" shape="118.00,235.00 12.00,235.00"/>
        <lane id="h2a_l2_1" index="1" disallow="pedestrian" speed="13.89" length="106.00" width="4.00" shape="118.00,232.00 12.00,232.00"/>
    </edge>
    <edge id="h2a_t4" from="h2a" to="t4" priority="1">
        <lane id="h2a_t4_0" index="0" allow="pedestrian" speed="13.89" length="76.00" width="2.00" shape="135.00,242.00 135.00,318.00"/>
        <lane id="h2a_t4_1" index="1" disallow="pedestrian" speed="13.89" length="76.00" width="4.00" shape="132.00,242.00 132.00,318.00"/>
    </edge>
    <edge id="h2a_v3m" from="h2a" to="v3m" priority="2">
        <lane id="h2a_v3m_0" index="0" allow="pedestrian" speed="13.89" length="116.00" width="2.00" shape="142.00,225.00 258.00,225.00"/>
        <lane id="h2a_v3m_1" index="1" disallow="pedestrian" speed="13.89" length="116.00" width="4.00" shape="142.00,228.00 258.00,228.00"/>
    </edge>
    <edge id="l1_b1" from="l1" to="b1" priority="3" shape="0.00,130.00 0.00,18.00 0.27,14.87 1.09,11.84 2.41,9.00 4.21,6.43 6.43,4.21 9.00,2.41 11.84,1.09 14.87,0.27 18.00,0.00 140.00,0.00">
        <lane id="l1_b1_0" index="0" allow="pedestrian" speed="13.89" length="243.75" width="2.00" shape="-5.00,118.00 -5.00,17.78 -4.67,14.00 -3.62,10.12 -1.94,6.49 0.37,3.20 3.20,0.37 6.49,-1.94 10.12,-3.62 14.00,-4.67 17.78,-5.00 128.00,-5.00"/>
        <lane id="l1_b1_1" index="1" disallow="pedestrian" speed="13.89" length="243.75" width="4.00" shape="-2.00,118.00 -2.00,17.91 -1.71,14.52 -0.80,11.15 0.67,8.00 2.67,5.14 5.14,2.67 8.00,0.67 11.15,-0.80 14.52,-1.71 17.91,-2.00 128.00,-2.00"/>
    </edge>
    <edge id="l1_h1a" from="l1" to="h1a" priority="3">
        <lane id="l1_h1a_0" index="0" allow="pedestrian" speed="13.89" length="116.00" width="2.00" shape="12.00,125.00 128.00,125.00"/>
        <lane id="l1_h1a_1" index="1" disallow="pedestrian" speed="13.89" length="116.00" width="4.00" shape="12.00,128.00 128.00,128.00"/>
    </edge>
    <edge id="l1_l2" from="l1" to="l2" priority="3">
        <lane id="l1_l2_0" index="0" allow="pedestrian" speed="13.89" length="76.00" width="2.00" shape="5.00,142.00 5.00,218.00"/>
        <lane id="l1_l2_1" index="1" disallow="pedestrian" speed="13.89" length="76.00" width="4.00" shape="2.00,142.00 2.00,218.00"/>
    </edge>
    <edge id="l2_h2a" from="l2" to="h2a" priority="2">
        <lane id="l2_h2a_0" index="0" allow="pedestrian" speed="13.89" length="106.00" width="2.00" shape="12.00,225.00 118.00,225.00"/>
        <lane id="l2_h2a_1" index="1" disallow="pedestrian" speed="13.89" length="106.00" width="4.00" shape="12.00,228.00 118.00,228.00"/>
    </edge>
    <edge id="l2_l1" from="l2" to="l1" priority="3">
        <lane id="l2_l1_0" index="0" allow="pedestrian" speed="13.89" length="76.00" width="2.00" shape="-5.00,218.00 -5.00,142.00"/>
        <lane id="l2_l1_1" index="1" disallow="pedestrian" speed="13.89" length="76.00" width="4.00" shape="-2.00,218.00 -2.00,142.00"/>
    </edge>
    <edge id="l2_t4" from="l2" to="t4" priority="3" shape="0.00,230.00 0.00,312.00 0.22,314.82 0.88,317.56 1.96,320.17 3.44,322.58 5.27,324.73 7.42,326.56 9.83,328.04 12.44,329.12 15.18,329.78 18.00,330.00 130.00,330.00">
        <lane id="l2_t4_0" index="0" allow="pedestrian" speed="13.89" length="192.74" width="2.00" shape="5.00,242.00 5.00,311.81 5.17,314.04 5.65,316.01 6.43,317.89 7.50,319.63 8.82,321.18 10.37,322.50 12.11,323.57 13.99,324.35 15.96,324.83 18.19,325.00 118.00,325.00"/>
        <lane id="l2_t4_1" index="1" disallow="pedestrian" speed="13.89" length="192.74" width="4.00" shape="2.00,242.00 2.00,311.92 2.20,314.51 2.79,316.94 3.75,319.26 5.06,321.40 6.69,323.31 8.60,324.94 10.74,326.25 13.06,327.21 15.49,327.80 18.08,328.00 118.00,328.00"/>
    </edge>
    <edge id="r1_b1" from="r1" to="b1" priority="3" shape="400.00,130.00 400.00,18.00 399.73,14.87 398.91,11.84 397.59,9.00 395.79,6.43 393.57,4.21 391.00,2.41 388.16,1.09 385.13,0.27 382.00,0.00 140.00,0.00">
        <lane id="r1_b1_0" index="0" allow="pedestrian" speed="13.89" length="352.73" width="2.00" shape="395.00,118.00 395.00,18.22 394.79,15.74 394.20,13.56 393.24,11.51 391.95,9.66 390.34,8.05 388.49,6.76 386.44,5.80 384.26,5.21 381.78,5.00 152.00,5.00"/>
        <lane id="r1_b1_1" index="1" disallow="pedestrian" speed="13.89" length="352.73" width="4.00" shape="398.00,118.00 398.00,18.09 397.75,15.22 397.02,12.53 395.85,10.00 394.25,7.72 392.28,5.75 390.00,4.15 387.47,2.98 384.78,2.25 381.91,2.00 152.00,2.00"/>
    </edge>
    <edge id="r1_h1b" from="r1" to="h1b" priority="3">
        <lane id="r1_h1b_0" index="0" allow="pedestrian" speed="13.89" length="106.00" width="2.00" shape="388.00,135.00 282.00,135.00"/>
        <lane id="r1_h1b_1" index="1" disallow="pedestrian" speed="13.89" length="106.00" width="4.00" shape="388.00,132.00 282.00,132.00"/>
    </edge>
    <edge id="r1_t1" from="r1" to="t1" priority="3" shape="400.00,130.00 400.00,312.00 399.73,315.13 398.91,318.16 397.59,321.00 395.79,323.57 393.57,325.79 391.00,327.59 388.16,328.91 385.13,329.73 382.00,330.00 270.00,330.00">
        <lane id="r1_t1_0" index="0" allow="pedestrian" speed="13.89" length="303.75" width="2.00" shape="405.00,142.00 405.00,312.22 404.67,316.00 403.62,319.88 401.94,323.51 399.63,326.80 396.80,329.63 393.51,331.94 389.88,333.62 386.00,334.67 382.22,335.00 282.00,335.00"/>
        <lane id="r1_t1_1" index="1" disallow="pedestrian" speed="13.89" length="303.75" width="4.00" shape="402.00,142.00 402.00,312.09 401.71,315.48 400.80,318.85 399.33,322.00 397.33,324.86 394.86,327.33 392.00,329.33 388.85,330.80 385.48,331.71 382.09,332.00 282.00,332.00"/>
    </edge>
    <edge id="t1_r1" from="t1" to="r1" priority="3" shape="270.00,330.00 382.00,330.00 385.13,329.73 388.16,328.91 391.00,327.59 393.57,325.79 395.79,323.57 397.59,321.00 398.91,318.16 399.73,315.13 400.00,312.00 400.00,130.00">
        <lane id="t1_r1_0" index="0" allow="pedestrian" speed="13.89" length="292.73" width="2.00" shape="282.00,325.00 381.78,325.00 384.26,324.79 386.44,324.20 388.49,323.24 390.34,321.95 391.95,320.34 393.24,318.49 394.20,316.44 394.79,314.26 395.00,311.78 395.00,142.00"/>
        <lane id="t1_r1_1" index="1" disallow="pedestrian" speed="13.89" length="292.73" width="4.00" shape="282.00,328.00 381.91,328.00 384.78,327.75 387.47,327.02 390.00,325.85 392.28,324.25 394.25,322.28 395.85,320.00 397.02,317.47 397.75,314.78 398.00,311.91 398.00,142.00"/>
    </edge>
    <edge id="t1_t4" from="t1" to="t4" priority="3">
        <lane id="t1_t4_0" index="0" allow="pedestrian" speed="13.89" length="116.00" width="2.00" shape="258.00,335.00 142.00,335.00"/>
        <lane id="t1_t4_1" index="1" disallow="pedestrian" speed="13.89" length="116.00" width="4.00" shape="258.00,332.00 142.00,332.00"/>
    </edge>
    <edge id="t1_v3m" from="t1" to="v3m" priority="3">
        <lane id="t1_v3m_0" index="0" allow="pedestrian" speed="13.89" length="76.00" width="2.00" shape="265.00,318.00 265.00,242.00"/>
        <lane id="t1_v3m_1" index="1" disallow="pedestrian" speed="13.89" length="76.00" width="4.00" shape="268.00,318.00 268.00,242.00"/>
    </edge>
    <edge id="t4_h2a" from="t4" to="h2a" priority="1">
        <lane id="t4_h2a_0" index="0" allow="pedestrian" speed="13.89" length="76.00" width="2.00" shape="125.00,318.00 125.00,242.00"/>
        <lane id="t4_h2a_1" index="1" disallow="pedestrian" speed="13.89" length="76.00" width="4.00" shape="128.00,318.00 128.00,242.00"/>
    </edge>
    <edge id="t4_l2" from="t4" to="l2" priority="3" shape="130.00,330.00 18.00,330.00 15.18,329.78 12.44,329.12 9.83,328.04 7.42,326.56 5.27,324.73 3.44,322.58 1.96,320.17 0.88,317.56 0.22,314.82 0.00,312.00 0.00,230.00">
        <lane id="t4_l2_0" index="0" allow="pedestrian" speed="13.89" length="203.75" width="2.00" shape="118.00,335.00 17.81,335.00 14.40,334.73 10.89,333.89 7.55,332.51 4.47,330.62 1.72,328.28 -0.62,325.53 -2.51,322.45 -3.89,319.11 -4.73,315.60 -5.00,312.19 -5.00,242.00"/>
        <lane id="t4_l2_1" index="1" disallow="pedestrian" speed="13.89" length="203.75" width="4.00" shape="118.00,332.00 17.92,332.00 14.87,331.76 11.82,331.03 8.92,329.83 6.24,328.18 3.85,326.15 1.82,323.76 0.17,321.08 -1.03,318.18 -1.76,315.13 -2.00,312.08 -2.00,242.00"/>
    </edge>
    <edge id="t4_t1" from="t4" to="t1" priority="3">
        <lane id="t4_t1_0" index="0" allow="pedestrian" speed="13.89" length="116.00" width="2.00" shape="142.00,325.00 258.00,325.00"/>
        <lane id="t4_t1_1" index="1" disallow="pedestrian" speed="13.89" length="116.00" width="4.00" shape="142.00,328.00 258.00,328.00"/>
    </edge>
    <edge id="v3m_h1b" from="v3m" to="h1b" priority="3">
        <lane id="v3m_h1b_0" index="0" allow="pedestrian" speed="13.89" length="76.00" width="2.00" shape="265.00,218.00 265.00,142.00"/>
        <lane id="v3m_h1b_1" index="1" disallow="pedestrian" speed="13.89" length="76.00" width="4.00" shape="268.00,218.00 268.00,142.00"/>
    </edge>
    <edge id="v3m_h2a" from="v3m" to="h2a" priority="2">
        <lane id="v3m_h2a_0" index="0" allow="pedestrian" speed="13.89" length="116.00" width="2.00" shape="258.00,235.00 142.00,235.00"/>
        <lane id="v3m_h2a_1" index="1" disallow="pedestrian" speed="13.89" length="116.00" width="4.00" shape="258.00,232.00 142.00,232.00"/>
    </edge>
    <edge id="v3m_t1" from="v3m" to="t1" priority="3">
        <lane id="v3m_t1_0" index="0" allow="pedestrian" speed="13.89" length="76.00" width="2.00" shape="275.00,242.00 275.00,318.00"/>
        <lane id="v3m_t1_1" index="1" disallow="pedestrian" speed="13.89" length="76.00" width="4.00" shape="272.00,242.00 272.00,318.00"/>
    </edge>

    <tlLogic id="b1" type="static" programID="0" offset="0">
        <phase duration="37" state="rrgGGgGrr"/>
        <phase duration="5"  state="rrgGGgrrr"/>
        <phase duration="3"  state="rryyyyrrr"/>
        <phase duration="37" state="ggrrrrrGG"/>
        <phase duration="5"  state="ggrrrrrrr"/>
        <phase duration="3"  state="yyrrrrrrr"/>
    </tlLogic>
    <tlLogic id="h1a" type="static" programID="0" offset="0">
        <phase duration="37" state="GgrrgGrGr"/>
        <phase duration="5"  state="GgrrgGrrr"/>
        <phase duration="3"  state="yyrryyrrr"/>
        <phase duration="37" state="rrggrrGrG"/>
        <phase duration="5"  state="rrggrrrrr"/>
        <phase duration="3"  state="rryyrrrrr"/>
    </tlLogic>
    <tlLogic id="h1b" type="static" programID="0" offset="0">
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
    <tlLogic id="l2" type="static" programID="0" offset="0">
        <phase duration="37" state="GgrrgGrGr"/>
        <phase duration="5"  state="GgrrgGrrr"/>
        <phase duration="3"  state="yyrryyrrr"/>
        <phase duration="37" state="rrggrrGrG"/>
        <phase duration="5"  state="rrggrrrrr"/>
        <phase duration="3"  state="rryyrrrrr"/>
    </tlLogic>
    <tlLogic id="r1" type="static" programID="0" offset="0">
        <phase duration="37" state="gGGgrrrrG"/>
        <phase duration="5"  state="gGGgrrrrr"/>
        <phase duration="3"  state="yyyyrrrrr"/>
        <phase duration="37" state="rrrrggGGr"/>
        <phase duration="5"  state="rrrrggrrr"/>
        <phase duration="3"  state="rrrryyrrr"/>
    </tlLogic>
    <tlLogic id="t1" type="static" programID="0" offset="0">
        <phase duration="37" state="GgrrgGrGr"/>
        <phase duration="5"  state="GgrrgGrrr"/>
        <phase duration="3"  state="yyrryyrrr"/>
        <phase duration="37" state="rrggrrGrG"/>
        <phase duration="5"  state="rrggrrrrr"/>
        <phase duration="3"  state="rryyrrrrr"/>
    </tlLogic>

    <junction id="b1" type="traffic_light" x="140.00" y="0.00" incLanes="h1a_b1_0 h1a_b1_1 r1_b1_0 r1_b1_1 l1_b1_0 l1_b1_1 :b1_w1_0 :b1_w2_0 :b1_w0_0" intLanes=":b1_6_0 :b1_7_0 :b1_8_0 :b1_3_0 :b1_4_0 :b1_9_0 :b1_c0_0 :b1_c1_0 :b1_c2_0" shape="134.00,12.00 146.00,12.00 146.67,8.67 147.50,7.50 148.67,6.67 150.17,6.17 152.00,6.00 152.00,-6.00 128.00,-6.00 128.00,6.00 131.33,6.67 132.50,7.50 133.33,8.67 133.83,10.17" radius="6.00">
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
    <junction id="h1a" type="traffic_light" x="140.00" y="130.00" incLanes="h1b_h1a_0 h1b_h1a_1 b1_h1a_0 b1_h1a_1 l1_h1a_0 l1_h1a_1 :h1a_w1_0 :h1a_w2_0 :h1a_w0_0" intLanes=":h1a_0_0 :h1a_6_0 :h1a_7_0 :h1a_8_0 :h1a_9_0 :h1a_5_0 :h1a_c0_0 :h1a_c1_0 :h1a_c2_0" shape="152.00,136.00 152.00,124.00 148.67,123.33 147.50,122.50 146.67,121.33 146.17,119.83 146.00,118.00 134.00,118.00 133.33,121.33 132.50,122.50 131.33,123.33 129.83,123.83 128.00,124.00 128.00,136.00" radius="6.00">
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
    <junction id="h1b" type="traffic_light" x="270.00" y="130.00" incLanes="v3m_h1b_0 v3m_h1b_1 r1_h1b_0 r1_h1b_1 h1a_h1b_0 h1a_h1b_1 :h1b_w1_0 :h1b_w2_0 :h1b_w0_0" intLanes=":h1b_6_0 :h1b_7_0 :h1b_8_0 :h1b_3_0 :h1b_4_0 :h1b_9_0 :h1b_c0_0 :h1b_c1_0 :h1b_c2_0" shape="264.00,142.00 276.00,142.00 276.67,138.67 277.50,137.50 278.67,136.67 280.17,136.17 282.00,136.00 282.00,124.00 258.00,124.00 258.00,136.00 261.33,136.67 262.50,137.50 263.33,138.67 263.83,140.17" radius="6.00">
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
    <junction id="h2a" type="priority_stop" x="130.00" y="230.00" incLanes="t4_h2a_0 t4_h2a_1 v3m_h2a_0 v3m_h2a_1 l2_h2a_0 l2_h2a_1 :h2a_w1_0 :h2a_w2_0 :h2a_w0_0" intLanes=":h2a_0_0 :h2a_1_0 :h2a_6_0 :h2a_3_0 :h2a_4_0 :h2a_7_0 :h2a_c0_0 :h2a_c1_0 :h2a_c2_0" shape="124.00,242.00 136.00,242.00 136.67,238.67 137.50,237.50 138.67,236.67 140.17,236.17 142.00,236.00 142.00,224.00 118.00,224.00 118.00,236.00 121.33,236.67 122.50,237.50 123.33,238.67 123.83,240.17" radius="6.00">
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
    <junction id="l1" type="traffic_light" x="0.00" y="130.00" incLanes="l2_l1_0 l2_l1_1 h1a_l1_0 h1a_l1_1 b1_l1_0 b1_l1_1 :l1_w1_0 :l1_w2_0 :l1_w0_0" intLanes=":l1_0_0 :l1_6_0 :l1_7_0 :l1_8_0 :l1_9_0 :l1_5_0 :l1_c0_0 :l1_c1_0 :l1_c2_0" shape="-6.00,142.00 6.00,142.00 6.67,138.67 7.50,137.50 8.67,136.67 10.17,136.17 12.00,136.00 12.00,124.00 8.67,123.33 7.50,122.50 6.67,121.33 6.17,119.83 6.00,118.00 -6.00,118.00" radius="6.00">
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
    <junction id="l2" type="traffic_light" x="0.00" y="230.00" incLanes="t4_l2_0 t4_l2_1 h2a_l2_0 h2a_l2_1 l1_l2_0 l1_l2_1 :l2_w1_0 :l2_w2_0 :l2_w0_0" intLanes=":l2_0_0 :l2_6_0 :l2_7_0 :l2_8_0 :l2_9_0 :l2_5_0 :l2_c0_0 :l2_c1_0 :l2_c2_0" shape="-6.00,242.00 6.00,242.00 6.67,238.67 7.50,237.50 8.67,236.67 10.17,236.17 12.00,236.00 12.00,224.00 8.67,223.33 7.50,222.50 6.67,221.33 6.17,219.83 6.00,218.00 -6.00,218.00" radius="6.00">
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
    <junction id="r1" type="traffic_light" x="400.00" y="130.00" incLanes="t1_r1_0 t1_r1_1 b1_r1_0 b1_r1_1 h1b_r1_0 h1b_r1_1 :r1_w1_0 :r1_w2_0 :r1_w0_0" intLanes=":r1_6_0 :r1_1_0 :r1_2_0 :r1_7_0 :r1_8_0 :r1_9_0 :r1_c0_0 :r1_c1_0 :r1_c2_0" shape="394.00,142.00 406.00,142.00 406.00,118.00 394.00,118.00 393.33,121.33 392.50,122.50 391.33,123.33 389.83,123.83 388.00,124.00 388.00,136.00 391.33,136.67 392.50,137.50 393.33,138.67 393.83,140.17" radius="6.00">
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
    <junction id="t1" type="traffic_light" x="270.00" y="330.00" incLanes="r1_t1_0 r1_t1_1 v3m_t1_0 v3m_t1_1 t4_t1_0 t4_t1_1 :t1_w1_0 :t1_w2_0 :t1_w0_0" intLanes=":t1_0_0 :t1_6_0 :t1_7_0 :t1_8_0 :t1_9_0 :t1_5_0 :t1_c0_0 :t1_c1_0 :t1_c2_0" shape="282.00,336.00 282.00,324.00 278.67,323.33 277.50,322.50 276.67,321.33 276.17,319.83 276.00,318.00 264.00,318.00 263.33,321.33 262.50,322.50 261.33,323.33 259.83,323.83 258.00,324.00 258.00,336.00" radius="6.00">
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
    <junction id="t4" type="priority_stop" x="130.00" y="330.00" incLanes="t1_t4_0 t1_t4_1 h2a_t4_0 h2a_t4_1 l2_t4_0 l2_t4_1 :t4_w1_0 :t4_w2_0 :t4_w0_0" intLanes=":t4_0_0 :t4_6_0 :t4_2_0 :t4_3_0 :t4_7_0 :t4_5_0 :t4_c0_0 :t4_c1_0 :t4_c2_0" shape="142.00,336.00 142.00,324.00 138.67,323.33 137.50,322.50 136.67,321.33 136.17,319.83 136.00,318.00 124.00,318.00 123.33,321.33 122.50,322.50 121.33,323.33 119.83,323.83 118.00,324.00 118.00,336.00" radius="6.00">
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
    <junction id="v3m" type="priority_stop" x="270.00" y="230.00" incLanes="t1_v3m_0 t1_v3m_1 h1b_v3m_0 h1b_v3m_1 h2a_v3m_0 h2a_v3m_1 :v3m_w1_0 :v3m_w2_0 :v3m_w0_0" intLanes=":v3m_6_0 :v3m_1_0 :v3m_2_0 :v3m_7_0 :v3m_4_0 :v3m_5_0 :v3m_c0_0 :v3m_c1_0 :v3m_c2_0" shape="264.00,242.00 276.00,242.00 276.00,218.00 264.00,218.00 263.33,221.33 262.50,222.50 261.33,223.33 259.83,223.83 258.00,224.00 258.00,236.00 261.33,236.67 262.50,237.50 263.33,238.67 263.83,240.17" radius="6.00">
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

    <junction id=":b1_6_0" type="internal" x="132.00" y="2.57" incLanes=":b1_0_0" intLanes=":b1_3_0 :b1_c0_0 :b1_c2_0"/>
    <junction id=":b1_7_0" type="internal" x="148.00" y="-1.43" incLanes=":b1_1_0" intLanes=":b1_3_0 :b1_4_0 :b1_5_0 :b1_c0_0 :b1_c1_0"/>
    <junction id=":b1_8_0" type="internal" x="142.57" y="8.00" incLanes=":b1_2_0" intLanes=":b1_5_0 :b1_c0_0 :b1_c1_0"/>
    <junction id=":b1_9_0" type="internal" x="134.40" y="-0.96" incLanes=":b1_5_0 r1_b1_1" intLanes=":b1_1_0 :b1_2_0 :b1_3_0 :b1_c0_0 :b1_c2_0"/>
    <junction id=":h1a_6_0" type="internal" x="145.60" y="130.96" incLanes=":h1a_1_0 l1_h1a_1" intLanes=":h1a_3_0 :h1a_4_0 :h1a_5_0 :h1a_c0_0 :h1a_c1_0"/>
    <junction id=":h1a_7_0" type="internal" x="148.00" y="127.43" incLanes=":h1a_2_0" intLanes=":h1a_5_0 :h1a_c0_0 :h1a_c1_0"/>
    <junction id=":h1a_8_0" type="internal" x="132.00" y="131.43" incLanes=":h1a_3_0" intLanes=":h1a_0_0 :h1a_1_0 :h1a_5_0 :h1a_c1_0 :h1a_c2_0"/>
    <junction id=":h1a_9_0" type="internal" x="137.43" y="122.00" incLanes=":h1a_4_0" intLanes=":h1a_1_0 :h1a_c1_0 :h1a_c2_0"/>
    <junction id=":h1b_6_0" type="internal" x="262.00" y="132.57" incLanes=":h1b_0_0" intLanes=":h1b_3_0 :h1b_c0_0 :h1b_c2_0"/>
    <junction id=":h1b_7_0" type="internal" x="278.00" y="128.57" incLanes=":h1b_1_0" intLanes=":h1b_3_0 :h1b_4_0 :h1b_5_0 :h1b_c0_0 :h1b_c1_0"/>
    <junction id=":h1b_8_0" type="internal" x="272.57" y="138.00" incLanes=":h1b_2_0" intLanes=":h1b_5_0 :h1b_c0_0 :h1b_c1_0"/>
    <junction id=":h1b_9_0" type="internal" x="264.40" y="129.04" incLanes=":h1b_5_0 r1_h1b_1" intLanes=":h1b_1_0 :h1b_2_0 :h1b_3_0 :h1b_c0_0 :h1b_c2_0"/>
    <junction id=":h2a_6_0" type="internal" x="132.57" y="238.00" incLanes=":h2a_2_0" intLanes=":h2a_5_0 :h2a_c0_0 :h2a_c1_0"/>
    <junction id=":h2a_7_0" type="internal" x="124.40" y="229.04" incLanes=":h2a_5_0 v3m_h2a_1" intLanes=":h2a_1_0 :h2a_2_0 :h2a_3_0 :h2a_c0_0 :h2a_c2_0"/>
    <junction id=":l1_6_0" type="internal" x="-0.96" y="135.60" incLanes=":l1_1_0 b1_l1_1" intLanes=":l1_3_0 :l1_4_0 :l1_5_0 :l1_c0_0 :l1_c1_0"/>
    <junction id=":l1_7_0" type="internal" x="2.57" y="138.00" incLanes=":l1_2_0" intLanes=":l1_5_0 :l1_c0_0 :l1_c1_0"/>
    <junction id=":l1_8_0" type="internal" x="-1.43" y="122.00" incLanes=":l1_3_0" intLanes=":l1_0_0 :l1_1_0 :l1_5_0 :l1_c1_0 :l1_c2_0"/>
    <junction id=":l1_9_0" type="internal" x="8.00" y="127.43" incLanes=":l1_4_0" intLanes=":l1_1_0 :l1_c1_0 :l1_c2_0"/>
    <junction id=":l2_6_0" type="internal" x="-0.96" y="235.60" incLanes=":l2_1_0 l1_l2_1" intLanes=":l2_3_0 :l2_4_0 :l2_5_0 :l2_c0_0 :l2_c1_0"/>
    <junction id=":l2_7_0" type="internal" x="2.57" y="238.00" incLanes=":l2_2_0" intLanes=":l2_5_0 :l2_c0_0 :l2_c1_0"/>
    <junction id=":l2_8_0" type="internal" x="-1.43" y="222.00" incLanes=":l2_3_0" intLanes=":l2_0_0 :l2_1_0 :l2_5_0 :l2_c1_0 :l2_c2_0"/>
    <junction id=":l2_9_0" type="internal" x="8.00" y="227.43" incLanes=":l2_4_0" intLanes=":l2_1_0 :l2_c1_0 :l2_c2_0"/>
    <junction id=":r1_6_0" type="internal" x="392.00" y="132.57" incLanes=":r1_0_0" intLanes=":r1_3_0 :r1_c0_0 :r1_c2_0"/>
    <junction id=":r1_7_0" type="internal" x="400.96" y="124.40" incLanes=":r1_3_0 t1_r1_1" intLanes=":r1_0_0 :r1_1_0 :r1_5_0 :r1_c1_0 :r1_c2_0"/>
    <junction id=":r1_8_0" type="internal" x="397.43" y="122.00" incLanes=":r1_4_0" intLanes=":r1_1_0 :r1_c1_0 :r1_c2_0"/>
    <junction id=":r1_9_0" type="internal" x="401.43" y="138.00" incLanes=":r1_5_0" intLanes=":r1_1_0 :r1_2_0 :r1_3_0 :r1_c0_0 :r1_c2_0"/>
    <junction id=":t1_6_0" type="internal" x="275.60" y="330.96" incLanes=":t1_1_0 t4_t1_1" intLanes=":t1_3_0 :t1_4_0 :t1_5_0 :t1_c0_0 :t1_c1_0"/>
    <junction id=":t1_7_0" type="internal" x="278.00" y="327.43" incLanes=":t1_2_0" intLanes=":t1_5_0 :t1_c0_0 :t1_c1_0"/>
    <junction id=":t1_8_0" type="internal" x="262.00" y="331.43" incLanes=":t1_3_0" intLanes=":t1_0_0 :t1_1_0 :t1_5_0 :t1_c1_0 :t1_c2_0"/>
    <junction id=":t1_9_0" type="internal" x="267.43" y="322.00" incLanes=":t1_4_0" intLanes=":t1_1_0 :t1_c1_0 :t1_c2_0"/>
    <junction id=":t4_6_0" type="internal" x="135.60" y="330.96" incLanes=":t4_1_0 l2_t4_1" intLanes=":t4_3_0 :t4_4_0 :t4_5_0 :t4_c0_0 :t4_c1_0"/>
    <junction id=":t4_7_0" type="internal" x="127.43" y="322.00" incLanes=":t4_4_0" intLanes=":t4_1_0 :t4_c1_0 :t4_c2_0"/>
    <junction id=":v3m_6_0" type="internal" x="262.00" y="232.57" incLanes=":v3m_0_0" intLanes=":v3m_3_0 :v3m_c0_0 :v3m_c2_0"/>
    <junction id=":v3m_7_0" type="internal" x="270.96" y="224.40" incLanes=":v3m_3_0 t1_v3m_1" intLanes=":v3m_0_0 :v3m_1_0 :v3m_5_0 :v3m_c1_0 :v3m_c2_0"/>

    <connection from="b1_h1a" to="h1a_h1b" fromLane="1" toLane="1" via=":h1a_2_0" tl="h1a" linkIndex="2" dir="r" state="o"/>
    <connection from="b1_h1a" to="h1a_l1" fromLane="1" toLane="1" via=":h1a_3_0" tl="h1a" linkIndex="3" dir="l" state="o"/>
    <connection from="b1_l1" to="l1_h1a" fromLane="1" toLane="1" via=":l1_4_0" tl="l1" linkIndex="4" dir="r" state="o"/>
    <connection from="b1_l1" to="l1_l2" fromLane="1" toLane="1" via=":l1_5_0" tl="l1" linkIndex="5" dir="s" state="o"/>
    <connection from="b1_r1" to="r1_t1" fromLane="1" toLane="1" via=":r1_2_0" tl="r1" linkIndex="2" dir="s" state="o"/>
    <connection from="b1_r1" to="r1_h1b" fromLane="1" toLane="1" via=":r1_3_0" tl="r1" linkIndex="3" dir="l" state="o"/>
    <connection from="h1a_b1" to="b1_l1" fromLane="1" toLane="1" via=":b1_0_0" tl="b1" linkIndex="0" dir="r" state="o"/>
    <connection from="h1a_b1" to="b1_r1" fromLane="1" toLane="1" via=":b1_1_0" tl="b1" linkIndex="1" dir="l" state="o"/>
    <connection from="h1a_h1b" to="h1b_r1" fromLane="1" toLane="1" via=":h1b_4_0" tl="h1b" linkIndex="4" dir="s" state="o"/>
    <connection from="h1a_h1b" to="h1b_v3m" fromLane="1" toLane="1" via=":h1b_5_0" tl="h1b" linkIndex="5" dir="l" state="o"/>
    <connection from="h1a_l1" to="l1_l2" fromLane="1" toLane="1" via=":l1_2_0" tl="l1" linkIndex="2" dir="r" state="o"/>
    <connection from="h1a_l1" to="l1_b1" fromLane="1" toLane="1" via=":l1_3_0" tl="l1" linkIndex="3" dir="l" state="o"/>
    <connection from="h1b_h1a" to="h1a_l1" fromLane="1" toLane="1" via=":h1a_0_0" tl="h1a" linkIndex="0" dir="s" state="o"/>
    <connection from="h1b_h1a" to="h1a_b1" fromLane="1" toLane="1" via=":h1a_1_0" tl="h1a" linkIndex="1" dir="l" state="o"/>
    <connection from="h1b_r1" to="r1_b1" fromLane="1" toLane="1" via=":r1_4_0" tl="r1" linkIndex="4" dir="r" state="o"/>
    <connection from="h1b_r1" to="r1_t1" fromLane="1" toLane="1" via=":r1_5_0" tl="r1" linkIndex="5" dir="l" state="o"/>
    <connection from="h1b_v3m" to="v3m_t1" fromLane="1" toLane="1" via=":v3m_2_0" dir="s" state="M"/>
    <connection from="h1b_v3m" to="v3m_h2a" fromLane="1" toLane="1" via=":v3m_3_0" dir="l" state="m"/>
    <connection from="h2a_l2" to="l2_t4" fromLane="1" toLane="1" via=":l2_2_0" tl="l2" linkIndex="2" dir="r" state="o"/>
    <connection from="h2a_l2" to="l2_l1" fromLane="1" toLane="1" via=":l2_3_0" tl="l2" linkIndex="3" dir="l" state="o"/>
    <connection from="h2a_t4" to="t4_t1" fromLane="1" toLane="1" via=":t4_2_0" dir="r" state="s"/>
    <connection from="h2a_t4" to="t4_l2" fromLane="1" toLane="1" via=":t4_3_0" dir="l" state="s"/>
    <connection from="h2a_v3m" to="v3m_h1b" fromLane="1" toLane="1" via=":v3m_4_0" dir="r" state="s"/>
    <connection from="h2a_v3m" to="v3m_t1" fromLane="1" toLane="1" via=":v3m_5_0" dir="l" state="s"/>
    <connection from="l1_b1" to="b1_r1" fromLane="1" toLane="1" via=":b1_4_0" tl="b1" linkIndex="4" dir="s" state="o"/>
    <connection from="l1_b1" to="b1_h1a" fromLane="1" toLane="1" via=":b1_5_0" tl="b1" linkIndex="5" dir="l" state="o"/>
    <connection from="l1_h1a" to="h1a_b1" fromLane="1" toLane="1" via=":h1a_4_0" tl="h1a" linkIndex="4" dir="r" state="o"/>
    <connection from="l1_h1a" to="h1a_h1b" fromLane="1" toLane="1" via=":h1a_5_0" tl="h1a" linkIndex="5" dir="s" state="o"/>
    <connection from="l1_l2" to="l2_h2a" fromLane="1" toLane="1" via=":l2_4_0" tl="l2" linkIndex="4" dir="r" state="o"/>
    <connection from="l1_l2" to="l2_t4" fromLane="1" toLane="1" via=":l2_5_0" tl="l2" linkIndex="5" dir="s" state="o"/>
    <connection from="l2_h2a" to="h2a_v3m" fromLane="1" toLane="1" via=":h2a_4_0" dir="s" state="M"/>
    <connection from="l2_h2a" to="h2a_t4" fromLane="1" toLane="1" via=":h2a_5_0" dir="l" state="m"/>
    <connection from="l2_l1" to="l1_b1" fromLane="1" toLane="1" via=":l1_0_0" tl="l1" linkIndex="0" dir="s" state="o"/>
    <connection from="l2_l1" to="l1_h1a" fromLane="1" toLane="1" via=":l1_1_0" tl="l1" linkIndex="1" dir="l" state="o"/>
    <connection from="l2_t4" to="t4_h2a" fromLane="1" toLane="1" via=":t4_4_0" dir="r" state="m"/>
    <connection from="l2_t4" to="t4_t1" fromLane="1" toLane="1" via=":t4_5_0" dir="s" state="M"/>
    <connection from="r1_b1" to="b1_h1a" fromLane="1" toLane="1" via=":b1_2_0" tl="b1" linkIndex="2" dir="r" state="o"/>
    <connection from="r1_b1" to="b1_l1" fromLane="1" toLane="1" via=":b1_3_0" tl="b1" linkIndex="3" dir="s" state="o"/>
    <connection from="r1_h1b" to="h1b_v3m" fromLane="1" toLane="1" via=":h1b_2_0" tl="h1b" linkIndex="2" dir="r" state="o"/>
    <connection from="r1_h1b" to="h1b_h1a" fromLane="1" toLane="1" via=":h1b_3_0" tl="h1b" linkIndex="3" dir="s" state="o"/>
    <connection from="r1_t1" to="t1_t4" fromLane="1" toLane="1" via=":t1_0_0" tl="t1" linkIndex="0" dir="s" state="o"/>
    <connection from="r1_t1" to="t1_v3m" fromLane="1" toLane="1" via=":t1_1_0" tl="t1" linkIndex="1" dir="l" state="o"/>
    <connection from="t1_r1" to="r1_h1b" fromLane="1" toLane="1" via=":r1_0_0" tl="r1" linkIndex="0" dir="r" state="o"/>
    <connection from="t1_r1" to="r1_b1" fromLane="1" toLane="1" via=":r1_1_0" tl="r1" linkIndex="1" dir="s" state="o"/>
    <connection from="t1_t4" to="t4_l2" fromLane="1" toLane="1" via=":t4_0_0" dir="s" state="M"/>
    <connection from="t1_t4" to="t4_h2a" fromLane="1" toLane="1" via=":t4_1_0" dir="l" state="m"/>
    <connection from="t1_v3m" to="v3m_h2a" fromLane="1" toLane="1" via=":v3m_0_0" dir="r" state="m"/>
    <connection from="t1_v3m" to="v3m_h1b" fromLane="1" toLane="1" via=":v3m_1_0" dir="s" state="M"/>
    <connection from="t4_h2a" to="h2a_l2" fromLane="1" toLane="1" via=":h2a_0_0" dir="r" state="s"/>
    <connection from="t4_h2a" to="h2a_v3m" fromLane="1" toLane="1" via=":h2a_1_0" dir="l" state="s"/>
    <connection from="t4_l2" to="l2_l1" fromLane="1" toLane="1" via=":l2_0_0" tl="l2" linkIndex="0" dir="s" state="o"/>
    <connection from="t4_l2" to="l2_h2a" fromLane="1" toLane="1" via=":l2_1_0" tl="l2" linkIndex="1" dir="l" state="o"/>
    <connection from="t4_t1" to="t1_v3m" fromLane="1" toLane="1" via=":t1_4_0" tl="t1" linkIndex="4" dir="r" state="o"/>
    <connection from="t4_t1" to="t1_r1" fromLane="1" toLane="1" via=":t1_5_0" tl="t1" linkIndex="5" dir="s" state="o"/>
    <connection from="v3m_h1b" to="h1b_h1a" fromLane="1" toLane="1" via=":h1b_0_0" tl="h1b" linkIndex="0" dir="r" state="o"/>
    <connection from="v3m_h1b" to="h1b_r1" fromLane="1" toLane="1" via=":h1b_1_0" tl="h1b" linkIndex="1" dir="l" state="o"/>
    <connection from="v3m_h2a" to="h2a_t4" fromLane="1" toLane="1" via=":h2a_2_0" dir="r" state="m"/>
    <connection from="v3m_h2a" to="h2a_l2" fromLane="1" toLane="1" via=":h2a_3_0" dir="s" state="M"/>
    <connection from="v3m_t1" to="t1_r1" fromLane="1" toLane="1" via=":t1_2_0" tl="t1" linkIndex="2" dir="r" state="o"/>
    <connection from="v3m_t1" to="t1_t4" fromLane="1" toLane="1" via=":t1_3_0" tl="t1" linkIndex="3" dir="l" state="o"/>

    <connection from=":b1_0" to="b1_l1" fromLane="0" toLane="1" via=":b1_6_0" dir="r" state="m"/>
    <connection from=":b1_6" to="b1_l1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":b1_1" to="b1_r1" fromLane="0" toLane="1" via=":b1_7_0" dir="l" state="m"/>
    <connection from=":b1_7" to="b1_r1" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":b1_2" to="b1_h1a" fromLane="0" toLane="1" via=":b1_8_0" dir="r" state="m"/>
    <connection from=":b1_8" to="b1_h1a" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":b1_3" to="b1_l1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":b1_4" to="b1_r1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":b1_5" to="b1_h1a" fromLane="0" toLane="1" via=":b1_9_0" dir="l" state="m"/>
    <connection from=":b1_9" to="b1_h1a" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":h1a_0" to="h1a_l1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":h1a_1" to="h1a_b1" fromLane="0" toLane="1" via=":h1a_6_0" dir="l" state="m"/>
    <connection from=":h1a_6" to="h1a_b1" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":h1a_2" to="h1a_h1b" fromLane="0" toLane="1" via=":h1a_7_0" dir="r" state="m"/>
    <connection from=":h1a_7" to="h1a_h1b" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":h1a_3" to="h1a_l1" fromLane="0" toLane="1" via=":h1a_8_0" dir="l" state="m"/>
    <connection from=":h1a_8" to="h1a_l1" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":h1a_4" to="h1a_b1" fromLane="0" toLane="1" via=":h1a_9_0" dir="r" state="m"/>
    <connection from=":h1a_9" to="h1a_b1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":h1a_5" to="h1a_h1b" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":h1b_0" to="h1b_h1a" fromLane="0" toLane="1" via=":h1b_6_0" dir="r" state="m"/>
    <connection from=":h1b_6" to="h1b_h1a" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":h1b_1" to="h1b_r1" fromLane="0" toLane="1" via=":h1b_7_0" dir="l" state="m"/>
    <connection from=":h1b_7" to="h1b_r1" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":h1b_2" to="h1b_v3m" fromLane="0" toLane="1" via=":h1b_8_0" dir="r" state="m"/>
    <connection from=":h1b_8" to="h1b_v3m" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":h1b_3" to="h1b_h1a" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":h1b_4" to="h1b_r1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":h1b_5" to="h1b_v3m" fromLane="0" toLane="1" via=":h1b_9_0" dir="l" state="m"/>
    <connection from=":h1b_9" to="h1b_v3m" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":h2a_0" to="h2a_l2" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":h2a_1" to="h2a_v3m" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":h2a_2" to="h2a_t4" fromLane="0" toLane="1" via=":h2a_6_0" dir="r" state="m"/>
    <connection from=":h2a_6" to="h2a_t4" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":h2a_3" to="h2a_l2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":h2a_4" to="h2a_v3m" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":h2a_5" to="h2a_t4" fromLane="0" toLane="1" via=":h2a_7_0" dir="l" state="m"/>
    <connection from=":h2a_7" to="h2a_t4" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":l1_0" to="l1_b1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":l1_1" to="l1_h1a" fromLane="0" toLane="1" via=":l1_6_0" dir="l" state="m"/>
    <connection from=":l1_6" to="l1_h1a" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":l1_2" to="l1_l2" fromLane="0" toLane="1" via=":l1_7_0" dir="r" state="m"/>
    <connection from=":l1_7" to="l1_l2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":l1_3" to="l1_b1" fromLane="0" toLane="1" via=":l1_8_0" dir="l" state="m"/>
    <connection from=":l1_8" to="l1_b1" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":l1_4" to="l1_h1a" fromLane="0" toLane="1" via=":l1_9_0" dir="r" state="m"/>
    <connection from=":l1_9" to="l1_h1a" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":l1_5" to="l1_l2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":l2_0" to="l2_l1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":l2_1" to="l2_h2a" fromLane="0" toLane="1" via=":l2_6_0" dir="l" state="m"/>
    <connection from=":l2_6" to="l2_h2a" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":l2_2" to="l2_t4" fromLane="0" toLane="1" via=":l2_7_0" dir="r" state="m"/>
    <connection from=":l2_7" to="l2_t4" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":l2_3" to="l2_l1" fromLane="0" toLane="1" via=":l2_8_0" dir="l" state="m"/>
    <connection from=":l2_8" to="l2_l1" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":l2_4" to="l2_h2a" fromLane="0" toLane="1" via=":l2_9_0" dir="r" state="m"/>
    <connection from=":l2_9" to="l2_h2a" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":l2_5" to="l2_t4" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":r1_0" to="r1_h1b" fromLane="0" toLane="1" via=":r1_6_0" dir="r" state="m"/>
    <connection from=":r1_6" to="r1_h1b" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":r1_1" to="r1_b1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":r1_2" to="r1_t1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":r1_3" to="r1_h1b" fromLane="0" toLane="1" via=":r1_7_0" dir="l" state="m"/>
    <connection from=":r1_7" to="r1_h1b" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":r1_4" to="r1_b1" fromLane="0" toLane="1" via=":r1_8_0" dir="r" state="m"/>
    <connection from=":r1_8" to="r1_b1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":r1_5" to="r1_t1" fromLane="0" toLane="1" via=":r1_9_0" dir="l" state="m"/>
    <connection from=":r1_9" to="r1_t1" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":t1_0" to="t1_t4" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":t1_1" to="t1_v3m" fromLane="0" toLane="1" via=":t1_6_0" dir="l" state="m"/>
    <connection from=":t1_6" to="t1_v3m" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":t1_2" to="t1_r1" fromLane="0" toLane="1" via=":t1_7_0" dir="r" state="m"/>
    <connection from=":t1_7" to="t1_r1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":t1_3" to="t1_t4" fromLane="0" toLane="1" via=":t1_8_0" dir="l" state="m"/>
    <connection from=":t1_8" to="t1_t4" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":t1_4" to="t1_v3m" fromLane="0" toLane="1" via=":t1_9_0" dir="r" state="m"/>
    <connection from=":t1_9" to="t1_v3m" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":t1_5" to="t1_r1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":t4_0" to="t4_l2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":t4_1" to="t4_h2a" fromLane="0" toLane="1" via=":t4_6_0" dir="l" state="m"/>
    <connection from=":t4_6" to="t4_h2a" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":t4_2" to="t4_t1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":t4_3" to="t4_l2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":t4_4" to="t4_h2a" fromLane="0" toLane="1" via=":t4_7_0" dir="r" state="m"/>
    <connection from=":t4_7" to="t4_h2a" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":t4_5" to="t4_t1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":v3m_0" to="v3m_h2a" fromLane="0" toLane="1" via=":v3m_6_0" dir="r" state="m"/>
    <connection from=":v3m_6" to="v3m_h2a" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":v3m_1" to="v3m_h1b" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":v3m_2" to="v3m_t1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":v3m_3" to="v3m_h2a" fromLane="0" toLane="1" via=":v3m_7_0" dir="l" state="m"/>
    <connection from=":v3m_7" to="v3m_h2a" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":v3m_4" to="v3m_h1b" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":v3m_5" to="v3m_t1" fromLane="0" toLane="1" dir="l" state="M"/>

    <connection from=":b1_c0" to=":b1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":b1_c1" to=":b1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":b1_c2" to=":b1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":b1_w0" to=":b1_c2" fromLane="0" toLane="0" tl="b1" linkIndex="8" dir="s" state="M"/>
    <connection from=":b1_w0" to="b1_l1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="h1a_b1" to=":b1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":b1_w1" to=":b1_c0" fromLane="0" toLane="0" tl="b1" linkIndex="6" dir="s" state="M"/>
    <connection from=":b1_w1" to="b1_h1a" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="r1_b1" to=":b1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":b1_w2" to=":b1_c1" fromLane="0" toLane="0" tl="b1" linkIndex="7" dir="s" state="M"/>
    <connection from=":b1_w2" to="b1_r1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="l1_b1" to=":b1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":h1a_c0" to=":h1a_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":h1a_c1" to=":h1a_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":h1a_c2" to=":h1a_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":h1a_w0" to=":h1a_c2" fromLane="0" toLane="0" tl="h1a" linkIndex="8" dir="s" state="M"/>
    <connection from=":h1a_w0" to="h1a_l1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="h1b_h1a" to=":h1a_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":h1a_w1" to=":h1a_c0" fromLane="0" toLane="0" tl="h1a" linkIndex="6" dir="s" state="M"/>
    <connection from=":h1a_w1" to="h1a_h1b" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="b1_h1a" to=":h1a_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":h1a_w2" to=":h1a_c1" fromLane="0" toLane="0" tl="h1a" linkIndex="7" dir="s" state="M"/>
    <connection from=":h1a_w2" to="h1a_b1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="l1_h1a" to=":h1a_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":h1b_c0" to=":h1b_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":h1b_c1" to=":h1b_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":h1b_c2" to=":h1b_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":h1b_w0" to=":h1b_c2" fromLane="0" toLane="0" tl="h1b" linkIndex="8" dir="s" state="M"/>
    <connection from=":h1b_w0" to="h1b_h1a" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="v3m_h1b" to=":h1b_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":h1b_w1" to=":h1b_c0" fromLane="0" toLane="0" tl="h1b" linkIndex="6" dir="s" state="M"/>
    <connection from=":h1b_w1" to="h1b_v3m" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="r1_h1b" to=":h1b_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":h1b_w2" to=":h1b_c1" fromLane="0" toLane="0" tl="h1b" linkIndex="7" dir="s" state="M"/>
    <connection from=":h1b_w2" to="h1b_r1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="h1a_h1b" to=":h1b_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":h2a_c0" to=":h2a_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":h2a_c1" to=":h2a_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":h2a_c2" to=":h2a_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":h2a_w0" to=":h2a_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":h2a_w0" to="h2a_l2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="t4_h2a" to=":h2a_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":h2a_w1" to=":h2a_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":h2a_w1" to="h2a_t4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="v3m_h2a" to=":h2a_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":h2a_w2" to=":h2a_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":h2a_w2" to="h2a_v3m" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="l2_h2a" to=":h2a_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":l1_c0" to=":l1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":l1_c1" to=":l1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":l1_c2" to=":l1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":l1_w0" to=":l1_c2" fromLane="0" toLane="0" tl="l1" linkIndex="8" dir="s" state="M"/>
    <connection from=":l1_w0" to="l1_b1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="l2_l1" to=":l1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":l1_w1" to=":l1_c0" fromLane="0" toLane="0" tl="l1" linkIndex="6" dir="s" state="M"/>
    <connection from=":l1_w1" to="l1_l2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="h1a_l1" to=":l1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":l1_w2" to=":l1_c1" fromLane="0" toLane="0" tl="l1" linkIndex="7" dir="s" state="M"/>
    <connection from=":l1_w2" to="l1_h1a" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="b1_l1" to=":l1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":l2_c0" to=":l2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":l2_c1" to=":l2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":l2_c2" to=":l2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":l2_w0" to=":l2_c2" fromLane="0" toLane="0" tl="l2" linkIndex="8" dir="s" state="M"/>
    <connection from=":l2_w0" to="l2_l1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="t4_l2" to=":l2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":l2_w1" to=":l2_c0" fromLane="0" toLane="0" tl="l2" linkIndex="6" dir="s" state="M"/>
    <connection from=":l2_w1" to="l2_t4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="h2a_l2" to=":l2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":l2_w2" to=":l2_c1" fromLane="0" toLane="0" tl="l2" linkIndex="7" dir="s" state="M"/>
    <connection from=":l2_w2" to="l2_h2a" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="l1_l2" to=":l2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r1_c0" to=":r1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r1_c1" to=":r1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r1_c2" to=":r1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r1_w0" to=":r1_c2" fromLane="0" toLane="0" tl="r1" linkIndex="8" dir="s" state="M"/>
    <connection from=":r1_w0" to="r1_h1b" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="t1_r1" to=":r1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r1_w1" to=":r1_c0" fromLane="0" toLane="0" tl="r1" linkIndex="6" dir="s" state="M"/>
    <connection from=":r1_w1" to="r1_t1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="b1_r1" to=":r1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r1_w2" to=":r1_c1" fromLane="0" toLane="0" tl="r1" linkIndex="7" dir="s" state="M"/>
    <connection from=":r1_w2" to="r1_b1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="h1b_r1" to=":r1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":t1_c0" to=":t1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":t1_c1" to=":t1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":t1_c2" to=":t1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":t1_w0" to=":t1_c2" fromLane="0" toLane="0" tl="t1" linkIndex="8" dir="s" state="M"/>
    <connection from=":t1_w0" to="t1_t4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="r1_t1" to=":t1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":t1_w1" to=":t1_c0" fromLane="0" toLane="0" tl="t1" linkIndex="6" dir="s" state="M"/>
    <connection from=":t1_w1" to="t1_r1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="v3m_t1" to=":t1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":t1_w2" to=":t1_c1" fromLane="0" toLane="0" tl="t1" linkIndex="7" dir="s" state="M"/>
    <connection from=":t1_w2" to="t1_v3m" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="t4_t1" to=":t1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":t4_c0" to=":t4_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":t4_c1" to=":t4_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":t4_c2" to=":t4_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":t4_w0" to=":t4_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":t4_w0" to="t4_l2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="t1_t4" to=":t4_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":t4_w1" to=":t4_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":t4_w1" to="t4_t1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="h2a_t4" to=":t4_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":t4_w2" to=":t4_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":t4_w2" to="t4_h2a" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="l2_t4" to=":t4_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":v3m_c0" to=":v3m_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":v3m_c1" to=":v3m_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":v3m_c2" to=":v3m_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":v3m_w0" to=":v3m_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":v3m_w0" to="v3m_h2a" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="t1_v3m" to=":v3m_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":v3m_w1" to=":v3m_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":v3m_w1" to="v3m_t1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="h1b_v3m" to=":v3m_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":v3m_w2" to=":v3m_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":v3m_w2" to="v3m_h1b" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="h2a_v3m" to=":v3m_w2" fromLane="0" toLane="0" dir="s" state="M"/>
</net>
