<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-21T02:10:20.655435+00:00 by Eclipse SUMO netgenerate 1.28.0
<netgenerateConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netgenerateConfiguration.xsd">

    <random_network>
        <rand value="true"/>
        <rand.iterations value="60"/>
        <rand.max-distance value="140"/>
        <rand.min-distance value="70"/>
        <rand.min-angle value="60"/>
        <rand.connectivity value="0.95"/>
    </random_network>

    <output>
        <output-file value="results/diagnosis/open_loop_turns/networks/screen_321.net.xml"/>
    </output>

    <processing>
        <random-lanenumber value="true"/>
    </processing>

    <building_defaults>
        <default.lanenumber value="2"/>
        <default.junctions.type value="priority_stop"/>
    </building_defaults>

    <tls_building>
        <tls.guess value="true"/>
        <tls.guess.threshold value="60"/>
    </tls_building>

    <junctions>
        <no-turnarounds value="true"/>
        <junctions.corner-detail value="5"/>
    </junctions>

    <pedestrian>
        <sidewalks.guess value="true"/>
        <crossings.guess value="true"/>
    </pedestrian>

    <random_number>
        <seed value="321"/>
    </random_number>

</netgenerateConfiguration>
-->

<net version="1.20" junctionCornerDetail="5" walkingareas="true" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="517.49,304.92" convBoundary="0.00,0.00,1036.71,947.89" origBoundary="-517.49,-304.92,519.22,642.97" projParameter="!"/>

    <edge id=":1_0" function="internal">
        <lane id=":1_0_0" index="0" disallow="pedestrian" speed="6.18" length="6.66" shape="516.47,321.14 515.29,318.13 513.60,316.70 512.38,316.78"/>
    </edge>
    <edge id=":1_1" function="internal">
        <lane id=":1_1_0" index="0" disallow="pedestrian" speed="13.89" length="32.20" shape="516.47,321.14 514.53,311.93 514.05,304.82 515.13,297.78 517.86,288.77"/>
        <lane id=":1_1_1" index="1" disallow="pedestrian" speed="13.89" length="32.20" shape="519.58,320.39 517.63,311.45 517.12,304.95 518.17,298.52 520.89,289.79"/>
    </edge>
    <edge id=":1_3" function="internal">
        <lane id=":1_3_0" index="0" disallow="pedestrian" speed="10.44" length="22.94" shape="519.58,320.39 518.87,312.89 520.80,307.22 525.37,303.38 528.69,302.45"/>
    </edge>
    <edge id=":1_16" function="internal">
        <lane id=":1_16_0" index="0" disallow="pedestrian" speed="6.18" length="4.22" shape="512.38,316.78 511.39,316.85 508.66,318.56"/>
    </edge>
    <edge id=":1_17" function="internal">
        <lane id=":1_17_0" index="0" disallow="pedestrian" speed="10.44" length="4.04" shape="528.69,302.45 532.58,301.37"/>
    </edge>
    <edge id=":1_4" function="internal">
        <lane id=":1_4_0" index="0" disallow="pedestrian" speed="8.76" length="14.60" shape="533.40,307.71 527.79,309.09 524.13,311.54 522.43,315.06 522.46,315.58"/>
    </edge>
    <edge id=":1_5" function="internal">
        <lane id=":1_5_0" index="0" disallow="pedestrian" speed="13.89" length="28.59" shape="533.40,307.71 525.34,308.92 519.89,310.53 515.01,313.45 508.66,318.56"/>
        <lane id=":1_5_1" index="1" disallow="pedestrian" speed="13.89" length="28.59" shape="532.99,304.54 524.40,305.82 518.59,307.55 513.38,310.66 506.60,316.10"/>
    </edge>
    <edge id=":1_7" function="internal">
        <lane id=":1_7_0" index="0" disallow="pedestrian" speed="9.11" length="3.64" shape="532.99,304.54 529.35,304.51"/>
    </edge>
    <edge id=":1_18" function="internal">
        <lane id=":1_18_0" index="0" disallow="pedestrian" speed="8.76" length="4.07" shape="522.46,315.58 522.69,319.64"/>
    </edge>
    <edge id=":1_19" function="internal">
        <lane id=":1_19_0" index="0" disallow="pedestrian" speed="9.11" length="21.52" shape="529.35,304.51 525.55,304.48 521.05,302.00 519.50,297.10 520.89,289.79"/>
    </edge>
    <edge id=":1_8" function="internal">
        <lane id=":1_8_0" index="0" disallow="pedestrian" speed="6.19" length="6.62" shape="526.96,291.83 526.36,294.99 527.03,297.10 528.08,297.68"/>
    </edge>
    <edge id=":1_9" function="internal">
        <lane id=":1_9_0" index="0" disallow="pedestrian" speed="13.89" length="24.59" shape="526.96,291.83 524.07,300.43 522.26,307.09 521.74,313.06 522.11,315.66"/>
    </edge>
    <edge id=":1_10" function="internal">
        <lane id=":1_10_0" index="0" disallow="pedestrian" speed="13.89" length="32.18" shape="526.96,291.83 523.70,300.65 520.33,306.92 515.70,312.32 508.66,318.56"/>
        <lane id=":1_10_1" index="1" disallow="pedestrian" speed="13.89" length="32.18" shape="523.93,290.81 520.82,299.41 517.79,305.18 513.49,310.09 506.60,316.10"/>
    </edge>
    <edge id=":1_20" function="internal">
        <lane id=":1_20_0" index="0" disallow="pedestrian" speed="6.19" length="4.23" shape="528.08,297.68 528.97,298.17 532.18,298.19"/>
    </edge>
    <edge id=":1_21" function="internal">
        <lane id=":1_21_0" index="0" disallow="pedestrian" speed="13.89" length="4.02" shape="522.11,315.66 522.69,319.64"/>
    </edge>
    <edge id=":1_12" function="internal">
        <lane id=":1_12_0" index="0" disallow="pedestrian" speed="13.89" length="24.67" shape="504.55,313.65 509.24,308.94 512.40,303.82 514.96,297.40 516.59,292.56"/>
    </edge>
    <edge id=":1_13" function="internal">
        <lane id=":1_13_0" index="0" disallow="pedestrian" speed="13.89" length="31.72" shape="504.55,313.65 510.01,308.80 515.66,304.23 522.66,300.51 532.18,298.19"/>
        <lane id=":1_13_1" index="1" disallow="pedestrian" speed="13.89" length="31.72" shape="504.55,313.65 510.08,309.29 515.87,305.82 523.01,303.19 532.58,301.37"/>
    </edge>
    <edge id=":1_15" function="internal">
        <lane id=":1_15_0" index="0" disallow="pedestrian" speed="9.11" length="6.06" shape="504.55,313.65 509.69,310.43"/>
    </edge>
    <edge id=":1_22" function="internal">
        <lane id=":1_22_0" index="0" disallow="pedestrian" speed="13.89" length="4.00" shape="516.59,292.56 517.86,288.77"/>
    </edge>
    <edge id=":1_23" function="internal">
        <lane id=":1_23_0" index="0" disallow="pedestrian" speed="9.11" length="19.20" shape="509.69,310.43 510.89,309.67 516.03,309.34 519.96,312.66 522.69,319.64"/>
    </edge>
    <edge id=":1_c0" function="crossing" crossingEdges="17 -17">
        <lane id=":1_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="523.78,317.32 514.44,319.57" outlineShape="524.25,319.26 514.91,321.51 514.82,321.54 514.91,321.51 514.43,320.06 513.79,319.07 512.99,318.54 512.04,318.49 513.97,317.63 523.31,315.37 524.22,315.15 523.94,316.62"/>
    </edge>
    <edge id=":1_c1" function="crossing" crossingEdges="5 -5">
        <lane id=":1_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="529.99,296.86 531.62,309.56" outlineShape="531.97,296.61 533.60,309.30 530.17,309.99 529.68,310.18 529.64,309.81 528.00,297.12 528.13,295.01 528.52,295.87 529.29,296.43 530.44,296.67"/>
    </edge>
    <edge id=":1_c2" function="crossing" crossingEdges="3 -3">
        <lane id=":1_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="515.71,290.16 527.84,294.24" outlineShape="516.25,288.23 528.57,292.38 528.11,293.83 528.13,295.01 528.52,295.87 529.29,296.43 527.20,296.13 515.07,292.05 515.18,292.09"/>
    </edge>
    <edge id=":1_c3" function="crossing" crossingEdges="7 -7">
        <lane id=":1_c3_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="511.22,318.50 505.06,311.14" outlineShape="509.68,319.79 503.53,312.42 506.48,309.71 506.60,309.86 512.75,317.22 513.79,319.07 512.99,318.54 512.04,318.49 510.94,318.90"/>
    </edge>
    <edge id=":1_w0" function="walkingarea">
        <lane id=":1_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.36" width="4.00" shape="509.68,319.79 510.97,321.32 512.97,321.98 514.91,321.51 514.43,320.06 513.79,319.07 512.99,318.54 512.04,318.49 510.94,318.90"/>
    </edge>
    <edge id=":1_w1" function="walkingarea">
        <lane id=":1_w1_0" index="0" allow="pedestrian" speed="2.78" length="8.55" width="4.00" shape="524.25,319.26 526.19,318.79 533.86,311.28 533.60,309.30 530.17,309.99 527.49,311.06 525.56,312.52 524.37,314.38 523.94,316.62"/>
    </edge>
    <edge id=":1_w2" function="walkingarea">
        <lane id=":1_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.36" width="4.00" shape="531.97,296.61 531.72,294.62 530.37,292.98 528.48,292.34 528.11,293.83 528.13,295.01 528.52,295.87 529.29,296.43 530.44,296.67"/>
    </edge>
    <edge id=":1_w3" function="walkingarea">
        <lane id=":1_w3_0" index="0" allow="pedestrian" speed="2.78" length="17.54" width="4.00" shape="516.34,288.26 514.45,287.62 502.24,310.89 503.53,312.42 507.82,308.49 510.54,305.14 512.23,301.91 513.41,298.34 514.61,293.94"/>
    </edge>
    <edge id=":1058_w0" function="walkingarea">
        <lane id=":1058_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.80" width="2.00" shape="724.16,175.14 723.89,177.12 726.17,160.48 725.90,162.46"/>
    </edge>
    <edge id=":1060_w0" function="walkingarea">
        <lane id=":1060_w0_0" index="0" allow="pedestrian" speed="2.78" length="11.60" width="2.00" shape="681.36,88.80 683.19,89.60 670.73,84.15 672.57,84.96"/>
    </edge>
    <edge id=":1182_w0" function="walkingarea">
        <lane id=":1182_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.40" width="2.00" shape="360.98,713.63 359.19,714.51 368.51,709.91 366.72,710.79"/>
    </edge>
    <edge id=":123_0" function="internal">
        <lane id=":123_0_0" index="0" disallow="pedestrian" speed="13.89" length="17.94" shape="389.32,477.56 384.42,475.99 381.00,474.87 377.55,474.41 372.52,474.81"/>
        <lane id=":123_0_1" index="1" disallow="pedestrian" speed="13.89" length="17.94" shape="390.18,474.48 384.91,472.80 381.22,471.64 377.48,471.19 372.06,471.65"/>
    </edge>
    <edge id=":123_2" function="internal">
        <lane id=":123_2_0" index="0" disallow="pedestrian" speed="9.09" length="6.32" shape="390.18,474.48 384.40,471.93"/>
    </edge>
    <edge id=":123_8" function="internal">
        <lane id=":123_8_0" index="0" disallow="pedestrian" speed="9.09" length="16.86" shape="384.40,471.93 384.07,471.78 380.97,467.98 380.87,463.07 383.79,457.06"/>
    </edge>
    <edge id=":123_3" function="internal">
        <lane id=":123_3_0" index="0" disallow="pedestrian" speed="6.24" length="5.95" shape="389.10,460.64 387.81,463.29 387.85,465.45 388.38,466.10"/>
    </edge>
    <edge id=":123_4" function="internal">
        <lane id=":123_4_0" index="0" disallow="pedestrian" speed="13.89" length="15.55" shape="386.44,458.85 382.54,464.11 378.85,467.99 375.89,470.12"/>
    </edge>
    <edge id=":123_9" function="internal">
        <lane id=":123_9_0" index="0" disallow="pedestrian" speed="6.24" length="4.27" shape="388.38,466.10 389.22,467.13 391.92,468.32"/>
    </edge>
    <edge id=":123_10" function="internal">
        <lane id=":123_10_0" index="0" disallow="pedestrian" speed="13.89" length="4.14" shape="375.89,470.12 375.35,470.50 372.06,471.65"/>
    </edge>
    <edge id=":123_5" function="internal">
        <lane id=":123_5_0" index="0" disallow="pedestrian" speed="11.93" length="10.40" shape="371.16,465.31 373.12,464.49 375.43,462.55 378.11,459.47 378.79,458.52"/>
    </edge>
    <edge id=":123_6" function="internal">
        <lane id=":123_6_0" index="0" disallow="pedestrian" speed="13.89" length="20.60" shape="371.16,465.31 377.36,464.75 381.64,465.19 385.87,466.44 391.92,468.32"/>
        <lane id=":123_6_1" index="1" disallow="pedestrian" speed="13.89" length="20.60" shape="371.61,468.48 377.42,467.97 381.43,468.42 385.39,469.62 391.05,471.40"/>
    </edge>
    <edge id=":123_11" function="internal">
        <lane id=":123_11_0" index="0" disallow="pedestrian" speed="11.93" length="4.00" shape="378.79,458.52 381.14,455.28"/>
    </edge>
    <edge id=":123_c0" function="crossing" crossingEdges="-124 124">
        <lane id=":123_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="390.42,466.23 386.96,478.56" outlineShape="392.35,466.78 388.88,479.10 385.52,478.05 385.07,477.89 385.03,478.01 388.50,465.69 389.46,463.87 389.58,464.82 390.10,465.62 391.02,466.27"/>
    </edge>
    <edge id=":123_c1" function="crossing" crossingEdges="-128 128">
        <lane id=":123_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="378.69,456.04 389.31,463.19" outlineShape="379.81,454.38 390.43,461.53 389.74,462.78 389.46,463.87 389.58,464.82 390.10,465.62 388.19,464.85 377.57,457.70 377.49,457.64 377.89,457.12"/>
    </edge>
    <edge id=":123_c2" function="crossing" crossingEdges="719 -719">
        <lane id=":123_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="374.72,476.11 372.91,463.44" outlineShape="372.74,476.40 370.93,463.73 371.97,463.35 373.19,462.51 374.58,461.19 376.74,476.05 376.21,476.04"/>
    </edge>
    <edge id=":123_w0" function="walkingarea">
        <lane id=":123_w0_0" index="0" allow="pedestrian" speed="2.78" length="10.24" width="4.00" shape="372.74,476.40 373.03,478.38 388.34,481.02 388.88,479.10 385.52,478.05 383.00,477.16 380.90,476.48 378.78,476.09 376.21,476.04"/>
    </edge>
    <edge id=":123_w1" function="walkingarea">
        <lane id=":123_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.35" width="4.00" shape="392.35,466.78 392.89,464.85 392.08,462.65 390.43,461.53 389.74,462.78 389.46,463.87 389.58,464.82 390.10,465.62 391.02,466.27"/>
    </edge>
    <edge id=":123_w2" function="walkingarea">
        <lane id=":123_w2_0" index="0" allow="pedestrian" speed="2.78" length="7.95" width="4.00" shape="379.81,454.38 378.15,453.26 370.65,461.75 370.93,463.73 371.97,463.35 373.19,462.51 374.58,461.19 376.15,459.39 377.89,457.12"/>
    </edge>
    <edge id=":1234_0" function="internal">
        <lane id=":1234_0_0" index="0" disallow="pedestrian" speed="9.68" length="22.51" shape="245.75,683.44 240.91,679.51 238.64,675.04 238.93,670.02 241.78,664.48"/>
        <lane id=":1234_0_1" index="1" disallow="pedestrian" speed="8.49" length="17.06" shape="247.40,680.70 243.73,677.72 242.01,674.33 242.23,670.53 244.39,666.33"/>
    </edge>
    <edge id=":1234_2" function="internal">
        <lane id=":1234_2_0" index="0" disallow="pedestrian" speed="5.36" length="6.14" shape="249.60,670.04 248.83,671.55 248.75,672.92 249.37,674.14 250.69,675.21"/>
        <lane id=":1234_2_1" index="1" disallow="pedestrian" speed="7.10" length="7.42" shape="246.99,668.18 245.53,671.04 245.38,673.62 246.11,675.06"/>
    </edge>
    <edge id=":1234_4" function="internal">
        <lane id=":1234_4_0" index="0" disallow="pedestrian" speed="7.10" length="4.18" shape="246.11,675.06 246.55,675.93 249.04,677.95"/>
    </edge>
    <edge id=":1234_c0" function="crossing" crossingEdges="-1406 1406">
        <lane id=":1234_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="249.79,672.81 243.22,683.79" outlineShape="251.56,673.75 244.88,684.90 240.66,684.16 243.90,686.53 244.93,684.82 241.50,682.76 248.08,671.78 250.84,671.07 250.58,671.53 250.42,672.07 250.43,672.56 250.62,673.02 250.98,673.45"/>
    </edge>
    <edge id=":1234_w0" function="walkingarea">
        <lane id=":1234_w0_0" index="0" allow="pedestrian" speed="2.78" length="15.52" width="4.00" shape="240.47,663.55 238.84,662.39 236.06,667.18 234.73,671.65 234.85,675.83 236.42,679.70 239.44,683.27 243.90,686.53 244.93,684.82 241.00,681.94 238.34,678.80 236.95,675.39 236.85,671.71 238.02,667.76"/>
    </edge>
    <edge id=":1234_w1" function="walkingarea">
        <lane id=":1234_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.00" width="4.00" shape="251.51,673.84 252.54,672.12 250.91,670.96 250.58,671.53 250.42,672.07 250.43,672.56 250.62,673.02 250.98,673.45"/>
    </edge>
    <edge id=":1255_0" function="internal">
        <lane id=":1255_0_0" index="0" disallow="pedestrian" speed="8.30" length="11.84" shape="383.25,758.26 381.26,756.56 378.22,756.40 374.15,757.79 372.52,758.72"/>
        <lane id=":1255_0_1" index="1" disallow="pedestrian" speed="9.49" length="17.02" shape="386.00,756.61 383.08,753.78 378.99,753.07 373.72,754.49 370.80,756.10"/>
    </edge>
    <edge id=":1255_2" function="internal">
        <lane id=":1255_2_0" index="0" disallow="pedestrian" speed="8.92" length="15.84" shape="386.00,756.61 383.92,751.57 384.17,747.24 386.73,743.64 388.14,742.81"/>
    </edge>
    <edge id=":1255_8" function="internal">
        <lane id=":1255_8_0" index="0" disallow="pedestrian" speed="8.30" length="4.01" shape="372.52,758.72 369.04,760.71"/>
        <lane id=":1255_8_1" index="1" disallow="pedestrian" speed="9.49" length="4.01" shape="370.80,756.10 367.28,758.04"/>
    </edge>
    <edge id=":1255_9" function="internal">
        <lane id=":1255_9_0" index="0" disallow="pedestrian" speed="8.92" length="4.04" shape="388.14,742.81 391.62,740.76"/>
    </edge>
    <edge id=":1255_3" function="internal">
        <lane id=":1255_3_0" index="0" disallow="pedestrian" speed="6.88" length="7.31" shape="392.85,743.72 390.63,745.20 389.66,747.30 389.91,749.62"/>
    </edge>
    <edge id=":1255_4" function="internal">
        <lane id=":1255_4_0" index="0" disallow="pedestrian" speed="13.89" length="29.35" shape="392.85,743.72 386.95,746.86 382.07,750.64 376.62,755.21 369.04,760.71"/>
        <lane id=":1255_4_1" index="1" disallow="pedestrian" speed="13.89" length="29.35" shape="392.85,743.72 386.68,746.44 381.20,749.30 375.15,752.95 367.28,758.04"/>
    </edge>
    <edge id=":1255_10" function="internal">
        <lane id=":1255_10_0" index="0" disallow="pedestrian" speed="6.88" length="4.06" shape="389.91,749.62 389.95,750.01 391.49,753.33"/>
    </edge>
    <edge id=":1255_6" function="internal">
        <lane id=":1255_6_0" index="0" disallow="pedestrian" speed="13.89" length="30.40" shape="363.77,752.69 372.11,747.89 378.94,745.08 385.14,743.09 391.62,740.76"/>
    </edge>
    <edge id=":1255_7" function="internal">
        <lane id=":1255_7_0" index="0" disallow="pedestrian" speed="10.55" length="8.62" shape="365.53,755.36 373.12,751.28"/>
    </edge>
    <edge id=":1255_11" function="internal">
        <lane id=":1255_11_0" index="0" disallow="pedestrian" speed="10.55" length="17.65" shape="373.12,751.28 373.29,751.19 379.75,749.74 384.90,751.00 388.75,754.97"/>
    </edge>
    <edge id=":1255_c0" function="crossing" crossingEdges="1401 -1401">
        <lane id=":1255_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="391.84,750.79 380.85,757.36" outlineShape="392.87,752.51 381.88,759.08 380.97,758.19 379.62,757.85 378.27,758.01 379.83,755.65 390.81,749.08 391.39,748.73 391.43,749.18 391.94,750.73"/>
    </edge>
    <edge id=":1255_c1" function="crossing" crossingEdges="-1256 1256">
        <lane id=":1255_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="389.16,740.05 391.62,745.96" outlineShape="391.00,739.28 393.46,745.19 392.34,745.86 391.63,746.74 391.32,747.85 391.37,748.51 389.77,746.73 387.31,740.82 387.27,740.72"/>
    </edge>
    <edge id=":1255_c2" function="crossing" crossingEdges="1393 -1393">
        <lane id=":1255_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="371.59,760.95 364.57,750.25" outlineShape="369.92,762.05 362.89,751.35 366.30,749.25 373.35,759.99 372.99,760.17"/>
    </edge>
    <edge id=":1255_w0" function="walkingarea">
        <lane id=":1255_w0_0" index="0" allow="pedestrian" speed="2.78" length="7.79" width="4.00" shape="369.92,762.05 371.01,763.72 380.16,760.11 381.88,759.08 380.97,758.19 379.62,757.85 377.84,758.07 375.63,758.84 372.99,760.17"/>
    </edge>
    <edge id=":1255_w1" function="walkingarea">
        <lane id=":1255_w1_0" index="0" allow="pedestrian" speed="2.78" length="4.44" width="4.00" shape="392.87,752.51 394.58,751.48 394.23,747.04 393.46,745.19 392.34,745.86 391.63,746.74 391.32,747.85 391.43,749.18 391.94,750.73"/>
    </edge>
    <edge id=":1255_w2" function="walkingarea">
        <lane id=":1255_w2_0" index="0" allow="pedestrian" speed="2.78" length="19.88" width="4.00" shape="391.00,739.28 390.23,737.44 385.50,739.30 380.62,741.10 375.69,742.94 370.83,744.92 366.16,747.13 361.80,749.68 362.89,751.35 368.43,747.95 372.73,745.80 376.45,744.37 380.28,743.16 384.91,741.64"/>
    </edge>
    <edge id=":130_0" function="internal">
        <lane id=":130_0_0" index="0" disallow="pedestrian" speed="7.14" length="3.54" shape="657.26,492.68 654.93,492.27 653.76,492.38"/>
    </edge>
    <edge id=":130_1" function="internal">
        <lane id=":130_1_0" index="0" disallow="pedestrian" speed="9.18" length="9.86" shape="658.12,489.59 655.44,488.27 653.42,485.98 652.04,482.72 652.00,482.45"/>
    </edge>
    <edge id=":130_6" function="internal">
        <lane id=":130_6_0" index="0" disallow="pedestrian" speed="7.14" length="4.56" shape="653.76,492.38 652.93,492.45 651.26,493.21 649.92,494.54"/>
    </edge>
    <edge id=":130_7" function="internal">
        <lane id=":130_7_0" index="0" disallow="pedestrian" speed="9.18" length="4.01" shape="652.00,482.45 651.33,478.49"/>
    </edge>
    <edge id=":130_2" function="internal">
        <lane id=":130_2_0" index="0" disallow="pedestrian" speed="7.86" length="5.25" shape="654.52,478.23 655.02,481.45 655.71,483.32"/>
    </edge>
    <edge id=":130_3" function="internal">
        <lane id=":130_3_0" index="0" disallow="pedestrian" speed="13.89" length="17.57" shape="654.52,478.23 654.79,483.37 654.34,486.97 652.83,490.28 649.92,494.54"/>
    </edge>
    <edge id=":130_8" function="internal">
        <lane id=":130_8_0" index="0" disallow="pedestrian" speed="7.86" length="4.72" shape="655.71,483.32 655.93,483.90 657.25,485.59 658.98,486.51"/>
    </edge>
    <edge id=":130_4" function="internal">
        <lane id=":130_4_0" index="0" disallow="pedestrian" speed="13.59" length="14.57" shape="644.73,490.81 647.56,487.47 649.77,485.13 651.11,482.56 651.33,478.49"/>
    </edge>
    <edge id=":130_5" function="internal">
        <lane id=":130_5_0" index="0" disallow="pedestrian" speed="9.23" length="4.99" shape="647.33,492.67 650.17,489.35 650.66,488.98"/>
    </edge>
    <edge id=":130_9" function="internal">
        <lane id=":130_9_0" index="0" disallow="pedestrian" speed="9.23" length="9.05" shape="650.66,488.98 653.06,487.22 655.99,486.27 658.98,486.51"/>
    </edge>
    <edge id=":130_c0" function="crossing" crossingEdges="151 -151">
        <lane id=":130_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="657.48,484.43 654.91,493.68" outlineShape="659.40,484.97 656.84,494.22 656.81,494.31 656.84,494.22 655.59,493.95 654.47,493.87 653.47,493.99 652.67,494.27 656.47,480.57 656.70,481.57 657.19,482.86 657.80,483.86 658.54,484.56"/>
    </edge>
    <edge id=":130_c1" function="crossing" crossingEdges="153 -153">
        <lane id=":130_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="649.90,480.62 656.28,480.09" outlineShape="649.73,478.63 656.11,478.10 656.34,479.98 656.70,481.57 656.88,482.05 649.33,482.67 649.71,481.33"/>
    </edge>
    <edge id=":130_c2" function="crossing" crossingEdges="-131 131">
        <lane id=":130_c2_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="652.39,493.85 644.60,488.25" outlineShape="651.22,495.48 643.43,489.87 643.35,489.81 643.43,489.87 645.24,487.67 646.07,486.84 656.10,494.06 655.59,493.95 654.47,493.87 653.47,493.99 652.60,494.29 651.85,494.79"/>
    </edge>
    <edge id=":130_w0" function="walkingarea">
        <lane id=":130_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.29" width="4.00" shape="651.22,495.48 652.85,496.65 656.30,496.14 656.84,494.22 655.59,493.95 654.47,493.87 653.47,493.99 652.60,494.29 651.85,494.79"/>
    </edge>
    <edge id=":130_w1" function="walkingarea">
        <lane id=":130_w1_0" index="0" allow="pedestrian" speed="2.78" length="4.52" width="4.00" shape="659.40,484.97 659.94,483.04 658.10,477.93 656.11,478.10 656.34,479.98 656.70,481.57 657.19,482.86 657.80,483.86 658.54,484.56"/>
    </edge>
    <edge id=":130_w2" function="walkingarea">
        <lane id=":130_w2_0" index="0" allow="pedestrian" speed="2.78" length="7.95" width="4.00" shape="649.73,478.63 647.74,478.79 641.81,488.70 643.43,489.87 645.24,487.67 646.85,486.06 648.19,484.69 649.17,483.23 649.71,481.33"/>
    </edge>
    <edge id=":1329_w0" function="walkingarea">
        <lane id=":1329_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.80" width="2.00" shape="637.51,848.32 635.51,848.17 652.27,849.45 650.27,849.30"/>
    </edge>
    <edge id=":1354_0" function="internal">
        <lane id=":1354_0_0" index="0" disallow="pedestrian" speed="9.70" length="25.11" shape="365.37,734.77 362.17,741.75 357.99,745.60 352.85,746.33 346.74,743.94"/>
        <lane id=":1354_0_1" index="1" disallow="pedestrian" speed="9.11" length="22.03" shape="365.37,734.77 362.64,740.40 358.90,743.35 354.15,743.61 348.38,741.19"/>
    </edge>
    <edge id=":1354_2" function="internal">
        <lane id=":1354_2_0" index="0" disallow="pedestrian" speed="6.29" length="5.58" shape="351.67,735.70 354.25,736.79 356.38,736.67 356.89,736.27"/>
        <lane id=":1354_2_1" index="1" disallow="pedestrian" speed="7.83" length="11.90" shape="350.03,738.45 354.20,740.20 357.64,740.01 360.35,737.87 360.56,737.44"/>
    </edge>
    <edge id=":1354_4" function="internal">
        <lane id=":1354_4_0" index="0" disallow="pedestrian" speed="6.29" length="4.28" shape="356.89,736.27 358.05,735.35 359.27,732.83"/>
        <lane id=":1354_4_1" index="1" disallow="pedestrian" speed="7.83" length="4.04" shape="360.56,737.44 362.32,733.80"/>
    </edge>
    <edge id=":1354_c0" function="crossing" crossingEdges="-1355 1355">
        <lane id=":1354_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="357.14,734.25 366.29,737.16" outlineShape="357.65,732.31 366.99,735.29 366.88,739.45 368.80,735.87 366.90,735.26 365.68,739.07 356.54,736.16 354.72,735.13 355.75,735.00 356.55,734.48 357.22,733.60"/>
    </edge>
    <edge id=":1354_w0" function="walkingarea">
        <lane id=":1354_w0_0" index="0" allow="pedestrian" speed="2.78" length="16.60" width="4.00" shape="345.92,745.31 344.89,747.03 349.09,748.35 353.85,748.00 358.67,746.28 363.09,743.49 366.63,739.92 368.80,735.87 366.90,735.26 364.99,738.85 361.89,742.03 358.02,744.55 353.79,746.12 349.62,746.46"/>
    </edge>
    <edge id=":1354_w1" function="walkingarea">
        <lane id=":1354_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.50" width="4.00" shape="357.75,732.34 355.84,731.74 353.52,732.61 352.49,734.33 353.72,734.92 354.80,735.14 355.75,735.00 356.55,734.48 357.22,733.60"/>
    </edge>
    <edge id=":1361_0" function="internal">
        <lane id=":1361_0_0" index="0" disallow="pedestrian" speed="13.89" length="12.31" shape="740.26,335.16 738.16,332.15 736.61,330.09 734.68,328.52 731.45,326.99"/>
    </edge>
    <edge id=":1361_1" function="internal">
        <lane id=":1361_1_0" index="0" disallow="pedestrian" speed="9.92" length="4.86" shape="740.26,335.16 738.06,331.18 738.01,330.87"/>
    </edge>
    <edge id=":1361_6" function="internal">
        <lane id=":1361_6_0" index="0" disallow="pedestrian" speed="9.92" length="12.40" shape="738.01,330.87 737.34,327.19 738.09,323.19 740.32,319.17"/>
    </edge>
    <edge id=":1361_2" function="internal">
        <lane id=":1361_2_0" index="0" disallow="pedestrian" speed="8.11" length="6.40" shape="745.48,322.97 743.39,326.22 742.44,328.57"/>
    </edge>
    <edge id=":1361_3" function="internal">
        <lane id=":1361_3_0" index="0" disallow="pedestrian" speed="8.77" length="9.44" shape="742.90,321.07 739.95,324.48 737.06,326.60 735.76,326.98"/>
    </edge>
    <edge id=":1361_7" function="internal">
        <lane id=":1361_7_0" index="0" disallow="pedestrian" speed="8.11" length="4.87" shape="742.44,328.57 742.26,329.01 742.07,331.36 742.83,333.25"/>
    </edge>
    <edge id=":1361_8" function="internal">
        <lane id=":1361_8_0" index="0" disallow="pedestrian" speed="8.77" length="4.41" shape="735.76,326.98 734.22,327.43 731.45,326.99"/>
    </edge>
    <edge id=":1361_4" function="internal">
        <lane id=":1361_4_0" index="0" disallow="pedestrian" speed="6.55" length="2.89" shape="733.81,321.04 735.71,321.51 736.64,321.43"/>
    </edge>
    <edge id=":1361_5" function="internal">
        <lane id=":1361_5_0" index="0" disallow="pedestrian" speed="13.89" length="14.10" shape="732.63,324.01 736.35,325.75 738.60,327.51 740.41,329.83 742.83,333.25"/>
    </edge>
    <edge id=":1361_9" function="internal">
        <lane id=":1361_9_0" index="0" disallow="pedestrian" speed="6.55" length="4.47" shape="736.64,321.43 737.43,321.36 738.97,320.58 740.32,319.17"/>
    </edge>
    <edge id=":1361_c0" function="crossing" crossingEdges="-1388 1388">
        <lane id=":1361_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="742.93,330.69 737.79,334.50" outlineShape="744.12,332.30 738.98,336.11 737.58,334.13 736.70,332.82 736.60,332.89 741.74,329.09 744.21,328.25 743.90,329.01 743.63,330.31 743.70,331.40"/>
    </edge>
    <edge id=":1361_c1" function="crossing" crossingEdges="1413 -1413">
        <lane id=":1361_c1_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="737.85,319.83 745.58,325.53" outlineShape="739.04,318.22 746.76,323.92 746.84,323.98 746.76,323.92 745.46,325.82 744.62,327.31 744.39,327.14 736.66,321.44 735.19,319.79 735.32,319.82 736.17,319.90 736.98,319.78 737.72,319.46 738.41,318.94"/>
    </edge>
    <edge id=":1361_c2" function="crossing" crossingEdges="-1362 1362">
        <lane id=":1361_c2_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="732.72,329.21 736.26,320.29" outlineShape="730.86,328.47 734.40,319.55 735.32,319.82 736.17,319.90 736.98,319.78 737.72,319.46 738.41,318.94 738.49,318.84 738.12,321.03 734.58,329.95 734.44,330.31 733.03,329.44"/>
    </edge>
    <edge id=":1361_w0" function="walkingarea">
        <lane id=":1361_w0_0" index="0" allow="pedestrian" speed="2.78" length="6.76" width="4.00" shape="730.86,328.47 730.12,330.33 737.37,337.30 738.98,336.11 737.58,334.13 736.55,332.59 735.62,331.38 734.53,330.37 733.03,329.44"/>
    </edge>
    <edge id=":1361_w1" function="walkingarea">
        <lane id=":1361_w1_0" index="0" allow="pedestrian" speed="2.78" length="5.31" width="4.00" shape="744.12,332.30 745.73,331.11 748.37,325.11 746.76,323.92 745.46,325.82 744.51,327.51 743.90,329.01 743.63,330.31 743.70,331.40"/>
    </edge>
    <edge id=":1361_w2" function="walkingarea">
        <lane id=":1361_w2_0" index="0" allow="pedestrian" speed="2.78" length="2.72" width="4.00" shape="739.04,318.22 737.43,317.04 735.14,317.69 734.40,319.55 735.32,319.82 736.17,319.90 736.98,319.78 737.72,319.46 738.41,318.94"/>
    </edge>
    <edge id=":1373_w0" function="walkingarea">
        <lane id=":1373_w0_0" index="0" allow="pedestrian" speed="2.78" length="11.60" width="2.00" shape="462.87,-2.43 464.17,-3.94 455.30,6.37 456.61,4.85"/>
    </edge>
    <edge id=":1381_w0" function="walkingarea">
        <lane id=":1381_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.40" width="2.00" shape="1033.97,903.34 1032.26,904.38 1041.16,899.00 1039.45,900.04"/>
    </edge>
    <edge id=":1392_w0" function="walkingarea">
        <lane id=":1392_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.80" width="2.00" shape="275.66,808.61 274.56,806.94 283.78,820.98 282.68,819.31"/>
    </edge>
    <edge id=":140_0" function="internal">
        <lane id=":140_0_0" index="0" disallow="pedestrian" speed="7.58" length="12.50" shape="531.60,674.51 529.78,669.67 527.24,667.15 523.97,666.95 523.56,667.17"/>
    </edge>
    <edge id=":140_1" function="internal">
        <lane id=":140_1_0" index="0" disallow="pedestrian" speed="13.89" length="20.88" shape="531.60,674.51 530.40,667.36 530.45,660.97 531.76,655.34 532.44,654.05"/>
    </edge>
    <edge id=":140_2" function="internal">
        <lane id=":140_2_0" index="0" disallow="pedestrian" speed="9.10" length="20.42" shape="531.60,674.51 530.89,667.37 532.80,662.69 537.35,660.47 540.48,660.57"/>
    </edge>
    <edge id=":140_13" function="internal">
        <lane id=":140_13_0" index="0" disallow="pedestrian" speed="7.58" length="4.05" shape="523.56,667.17 519.98,669.06"/>
    </edge>
    <edge id=":140_14" function="internal">
        <lane id=":140_14_0" index="0" disallow="pedestrian" speed="13.89" length="4.04" shape="532.44,654.05 534.31,650.48"/>
    </edge>
    <edge id=":140_15" function="internal">
        <lane id=":140_15_0" index="0" disallow="pedestrian" speed="9.10" length="4.04" shape="540.48,660.57 544.52,660.70"/>
    </edge>
    <edge id=":140_3" function="internal">
        <lane id=":140_3_0" index="0" disallow="pedestrian" speed="6.20" length="6.38" shape="543.43,667.01 540.32,666.91 538.34,667.87 537.94,668.86"/>
    </edge>
    <edge id=":140_4" function="internal">
        <lane id=":140_4_0" index="0" disallow="pedestrian" speed="13.89" length="20.01" shape="543.43,667.01 535.64,666.05 529.14,666.07 523.92,667.08 523.61,667.23"/>
    </edge>
    <edge id=":140_5" function="internal">
        <lane id=":140_5_0" index="0" disallow="pedestrian" speed="8.43" length="17.22" shape="543.97,663.86 536.97,661.92 533.02,659.04 532.14,655.23 532.62,654.18"/>
    </edge>
    <edge id=":140_16" function="internal">
        <lane id=":140_16_0" index="0" disallow="pedestrian" speed="6.20" length="4.24" shape="537.94,668.86 537.51,669.91 537.82,673.01"/>
    </edge>
    <edge id=":140_17" function="internal">
        <lane id=":140_17_0" index="0" disallow="pedestrian" speed="13.89" length="4.06" shape="523.61,667.23 519.98,669.06"/>
    </edge>
    <edge id=":140_18" function="internal">
        <lane id=":140_18_0" index="0" disallow="pedestrian" speed="8.43" length="4.07" shape="532.62,654.18 534.31,650.48"/>
    </edge>
    <edge id=":140_6" function="internal">
        <lane id=":140_6_0" index="0" disallow="pedestrian" speed="7.00" length="10.24" shape="536.92,652.33 535.72,655.22 536.59,657.57 539.52,659.40 540.63,659.69"/>
    </edge>
    <edge id=":140_7" function="internal">
        <lane id=":140_7_0" index="0" disallow="pedestrian" speed="13.89" length="18.17" shape="536.92,652.33 534.72,656.59 533.61,661.57 533.61,667.30 534.03,669.81"/>
    </edge>
    <edge id=":140_8" function="internal">
        <lane id=":140_8_0" index="0" disallow="pedestrian" speed="13.89" length="23.94" shape="536.92,652.33 532.96,657.54 529.28,661.50 525.18,665.06 519.98,669.06"/>
    </edge>
    <edge id=":140_19" function="internal">
        <lane id=":140_19_0" index="0" disallow="pedestrian" speed="7.00" length="4.01" shape="540.63,659.69 544.52,660.70"/>
    </edge>
    <edge id=":140_20" function="internal">
        <lane id=":140_20_0" index="0" disallow="pedestrian" speed="13.89" length="4.01" shape="534.03,669.81 534.71,673.76"/>
    </edge>
    <edge id=":140_9" function="internal">
        <lane id=":140_9_0" index="0" disallow="pedestrian" speed="13.89" length="22.83" shape="518.06,666.50 522.65,662.47 525.44,658.75 527.95,654.44 531.71,648.63"/>
        <lane id=":140_9_1" index="1" disallow="pedestrian" speed="13.89" length="22.83" shape="518.06,666.50 523.04,662.77 526.71,659.73 530.11,656.06 534.31,650.48"/>
    </edge>
    <edge id=":140_11" function="internal">
        <lane id=":140_11_0" index="0" disallow="pedestrian" speed="13.89" length="6.20" shape="518.06,666.50 523.37,663.31"/>
    </edge>
    <edge id=":140_12" function="internal">
        <lane id=":140_12_0" index="0" disallow="pedestrian" speed="8.92" length="4.40" shape="518.06,666.50 521.94,664.42"/>
    </edge>
    <edge id=":140_21" function="internal">
        <lane id=":140_21_0" index="0" disallow="pedestrian" speed="13.89" length="21.65" shape="523.37,663.31 523.92,662.98 530.28,660.84 537.15,660.08 544.52,660.70"/>
    </edge>
    <edge id=":140_22" function="internal">
        <lane id=":140_22_0" index="0" disallow="pedestrian" speed="8.92" length="19.05" shape="521.94,664.42 523.82,663.40 528.52,663.58 532.15,667.03 534.71,673.76"/>
    </edge>
    <edge id=":140_c0" function="crossing" crossingEdges="287 -287">
        <lane id=":140_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="538.90,670.69 529.57,672.94" outlineShape="539.37,672.63 530.04,674.89 529.94,674.91 530.04,674.89 529.14,672.08 528.59,671.12 529.10,671.00 538.43,668.74 540.53,668.66 539.73,669.17 539.27,670.00 539.15,671.16"/>
    </edge>
    <edge id=":140_c1" function="crossing" crossingEdges="351 -351">
        <lane id=":140_c1_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="542.82,658.79 541.19,668.25" outlineShape="544.79,659.13 543.16,668.59 541.67,668.46 540.53,668.66 539.73,669.17 539.27,670.00 539.22,667.91 540.85,658.45 540.90,658.13 541.95,658.51"/>
    </edge>
    <edge id=":140_c2" function="crossing" crossingEdges="-141 141">
        <lane id=":140_c2_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="529.24,649.33 537.07,654.89" outlineShape="530.40,647.70 538.23,653.26 537.58,654.59 537.63,655.79 538.37,656.84 535.91,656.52 528.09,650.96 528.21,651.05"/>
    </edge>
    <edge id=":140_c3" function="crossing" crossingEdges="285 -285">
        <lane id=":140_c3_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="522.54,669.14 518.69,664.02" outlineShape="520.94,670.34 517.10,665.23 520.18,662.68 524.68,668.66 523.07,669.05"/>
    </edge>
    <edge id=":140_w0" function="walkingarea">
        <lane id=":140_w0_0" index="0" allow="pedestrian" speed="2.78" length="6.35" width="4.00" shape="520.94,670.34 522.14,671.94 528.10,675.36 530.04,674.89 529.14,672.08 528.00,670.10 526.60,668.93 524.96,668.58 523.07,669.05"/>
    </edge>
    <edge id=":140_w1" function="walkingarea">
        <lane id=":140_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.36" width="4.00" shape="539.37,672.63 541.32,672.16 542.82,670.56 543.16,668.59 541.67,668.46 540.53,668.66 539.73,669.17 539.27,670.00 539.15,671.16"/>
    </edge>
    <edge id=":140_w2" function="walkingarea">
        <lane id=":140_w2_0" index="0" allow="pedestrian" speed="2.78" length="5.58" width="4.00" shape="544.79,659.13 545.13,657.16 539.86,654.42 538.23,653.26 537.58,654.59 537.63,655.79 538.37,656.84 539.81,657.74 541.95,658.51"/>
    </edge>
    <edge id=":140_w3" function="walkingarea">
        <lane id=":140_w3_0" index="0" allow="pedestrian" speed="2.78" length="14.02" width="4.00" shape="530.40,647.70 528.77,646.54 515.89,663.63 517.10,665.23 520.69,662.25 523.04,659.74 524.66,657.35 526.07,654.76 527.81,651.65"/>
    </edge>
    <edge id=":1400_w0" function="walkingarea">
        <lane id=":1400_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.80" width="2.00" shape="423.05,827.91 421.33,828.93 435.75,820.31 434.03,821.33"/>
    </edge>
    <edge id=":1412_w0" function="walkingarea">
        <lane id=":1412_w0_0" index="0" allow="pedestrian" speed="2.78" length="11.60" width="2.00" shape="814.61,231.87 816.22,233.05 805.27,224.98 806.88,226.17"/>
    </edge>
    <edge id=":150_0" function="internal">
        <lane id=":150_0_0" index="0" disallow="pedestrian" speed="10.08" length="8.87" shape="782.95,533.06 781.64,530.29 779.65,528.02 777.33,526.48"/>
    </edge>
    <edge id=":150_1" function="internal">
        <lane id=":150_1_0" index="0" disallow="pedestrian" speed="13.89" length="23.03" shape="782.95,533.06 781.12,526.29 780.79,521.41 781.76,516.52 783.80,509.71"/>
        <lane id=":150_1_1" index="1" disallow="pedestrian" speed="13.89" length="23.03" shape="786.00,532.09 784.33,525.87 784.06,521.38 784.97,516.89 786.87,510.63"/>
    </edge>
    <edge id=":150_3" function="internal">
        <lane id=":150_3_0" index="0" disallow="pedestrian" speed="8.02" length="4.82" shape="786.00,532.09 785.30,527.46 785.35,527.34"/>
    </edge>
    <edge id=":150_15" function="internal">
        <lane id=":150_15_0" index="0" disallow="pedestrian" speed="10.08" length="4.04" shape="777.33,526.48 776.97,526.24 773.60,524.96"/>
    </edge>
    <edge id=":150_16" function="internal">
        <lane id=":150_16_0" index="0" disallow="pedestrian" speed="8.02" length="12.53" shape="785.35,527.34 786.56,524.11 789.79,522.03 794.97,521.25"/>
    </edge>
    <edge id=":150_4" function="internal">
        <lane id=":150_4_0" index="0" disallow="pedestrian" speed="6.52" length="6.63" shape="795.05,524.44 791.65,524.93 789.52,526.21 789.24,526.86"/>
    </edge>
    <edge id=":150_5" function="internal">
        <lane id=":150_5_0" index="0" disallow="pedestrian" speed="13.89" length="21.27" shape="795.05,524.44 788.93,525.03 784.45,525.87 779.91,526.12 773.60,524.96"/>
        <lane id=":150_5_1" index="1" disallow="pedestrian" speed="13.89" length="21.27" shape="795.05,524.44 789.02,524.53 784.75,524.29 780.49,523.48 774.46,521.88"/>
    </edge>
    <edge id=":150_7" function="internal">
        <lane id=":150_7_0" index="0" disallow="pedestrian" speed="8.48" length="4.47" shape="795.05,524.44 790.62,523.80"/>
    </edge>
    <edge id=":150_17" function="internal">
        <lane id=":150_17_0" index="0" disallow="pedestrian" speed="6.52" length="4.41" shape="789.24,526.86 788.65,528.27 789.05,531.12"/>
    </edge>
    <edge id=":150_18" function="internal">
        <lane id=":150_18_0" index="0" disallow="pedestrian" speed="8.48" length="15.47" shape="790.62,523.80 789.89,523.69 786.80,521.14 785.80,516.79 786.87,510.63"/>
    </edge>
    <edge id=":150_8" function="internal">
        <lane id=":150_8_0" index="0" disallow="pedestrian" speed="6.24" length="5.93" shape="789.93,511.55 789.49,514.45 790.18,516.51 790.87,516.97"/>
    </edge>
    <edge id=":150_9" function="internal">
        <lane id=":150_9_0" index="0" disallow="pedestrian" speed="13.89" length="20.13" shape="789.93,511.55 788.19,517.25 787.32,521.35 787.54,525.44 789.05,531.12"/>
    </edge>
    <edge id=":150_10" function="internal">
        <lane id=":150_10_0" index="0" disallow="pedestrian" speed="9.71" length="6.07" shape="789.93,511.55 787.51,517.12"/>
    </edge>
    <edge id=":150_19" function="internal">
        <lane id=":150_19_0" index="0" disallow="pedestrian" speed="6.24" length="4.27" shape="790.87,516.97 791.98,517.70 794.89,518.05"/>
    </edge>
    <edge id=":150_20" function="internal">
        <lane id=":150_20_0" index="0" disallow="pedestrian" speed="9.71" length="15.01" shape="787.51,517.12 787.45,517.26 784.04,520.88 779.71,522.42 774.46,521.88"/>
    </edge>
    <edge id=":150_11" function="internal">
        <lane id=":150_11_0" index="0" disallow="pedestrian" speed="7.93" length="9.70" shape="775.31,518.79 777.84,518.78 780.10,517.26 782.09,514.24 782.38,513.46"/>
    </edge>
    <edge id=":150_12" function="internal">
        <lane id=":150_12_0" index="0" disallow="pedestrian" speed="13.89" length="19.87" shape="775.31,518.79 780.98,519.82 784.97,519.49 789.03,518.63 794.89,518.05"/>
        <lane id=":150_12_1" index="1" disallow="pedestrian" speed="13.89" length="19.87" shape="775.31,518.79 781.02,520.33 785.01,521.10 789.06,521.34 794.97,521.25"/>
    </edge>
    <edge id=":150_14" function="internal">
        <lane id=":150_14_0" index="0" disallow="pedestrian" speed="12.23" length="5.59" shape="775.31,518.79 780.21,520.68 780.49,520.88"/>
    </edge>
    <edge id=":150_21" function="internal">
        <lane id=":150_21_0" index="0" disallow="pedestrian" speed="7.93" length="4.01" shape="782.38,513.46 783.80,509.71"/>
    </edge>
    <edge id=":150_22" function="internal">
        <lane id=":150_22_0" index="0" disallow="pedestrian" speed="12.23" length="13.68" shape="780.49,520.88 784.13,523.37 787.07,526.85 789.05,531.12"/>
    </edge>
    <edge id=":150_c0" function="crossing" crossingEdges="264 -264">
        <lane id=":150_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="789.97,528.73 780.82,531.64" outlineShape="790.57,530.63 781.43,533.55 780.74,531.90 779.77,530.45 779.35,530.01 780.21,529.74 789.36,526.82 791.66,526.81 790.99,527.26 790.44,528.15 790.30,529.27"/>
    </edge>
    <edge id=":150_c1" function="crossing" crossingEdges="266 -266">
        <lane id=":150_c1_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="792.86,516.49 793.09,526.09" outlineShape="794.86,516.45 795.09,526.04 793.31,526.21 791.95,526.62 791.11,527.18 791.09,526.14 790.86,516.54 791.24,514.52 791.63,515.39 792.37,516.00 793.44,516.36"/>
    </edge>
    <edge id=":150_c2" function="crossing" crossingEdges="282 -282">
        <lane id=":150_c2_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="781.69,511.17 790.89,513.92" outlineShape="782.27,509.26 791.47,512.01 791.18,513.39 791.24,514.52 791.63,515.39 792.37,516.00 790.32,515.84 781.12,513.09 780.87,513.01 781.33,511.99"/>
    </edge>
    <edge id=":150_c3" function="crossing" crossingEdges="-151 151">
        <lane id=":150_c3_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="775.10,527.04 777.67,517.79" outlineShape="773.18,526.50 775.74,517.25 776.98,517.32 778.16,516.83 779.28,515.78 779.60,518.32 777.03,527.57 776.90,528.04 775.23,527.21"/>
    </edge>
    <edge id=":150_w0" function="walkingarea">
        <lane id=":150_w0_0" index="0" allow="pedestrian" speed="2.78" length="6.56" width="4.00" shape="773.18,526.50 772.64,528.43 779.52,534.16 781.43,533.55 780.74,531.90 779.77,530.45 778.53,529.18 777.02,528.10 775.23,527.21"/>
    </edge>
    <edge id=":150_w1" function="walkingarea">
        <lane id=":150_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.89" width="4.00" shape="790.57,530.63 792.48,530.03 795.13,528.04 795.09,526.04 793.31,526.21 791.95,526.62 790.99,527.26 790.44,528.15 790.30,529.27"/>
    </edge>
    <edge id=":150_w2" function="walkingarea">
        <lane id=":150_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.35" width="4.00" shape="794.86,516.45 794.81,514.45 793.38,512.58 791.47,512.01 791.18,513.39 791.24,514.52 791.63,515.39 792.37,516.00 793.44,516.36"/>
    </edge>
    <edge id=":150_w3" function="walkingarea">
        <lane id=":150_w3_0" index="0" allow="pedestrian" speed="2.78" length="6.41" width="4.00" shape="782.27,509.26 780.35,508.68 776.28,515.33 775.74,517.25 776.98,517.32 778.16,516.83 779.28,515.78 780.34,514.17 781.33,511.99"/>
    </edge>
    <edge id=":152_0" function="internal">
        <lane id=":152_0_0" index="0" disallow="pedestrian" speed="7.57" length="6.25" shape="645.19,404.30 644.57,402.12 643.12,400.41 641.59,399.57"/>
    </edge>
    <edge id=":152_1" function="internal">
        <lane id=":152_1_0" index="0" disallow="pedestrian" speed="13.89" length="14.55" shape="645.19,404.30 644.23,389.78"/>
    </edge>
    <edge id=":152_6" function="internal">
        <lane id=":152_6_0" index="0" disallow="pedestrian" speed="7.57" length="4.06" shape="641.59,399.57 640.84,399.16 637.72,398.38"/>
    </edge>
    <edge id=":152_2" function="internal">
        <lane id=":152_2_0" index="0" disallow="pedestrian" speed="13.89" length="14.89" shape="650.62,389.43 650.35,393.79 649.42,396.74 648.53,399.68 648.38,404.03"/>
    </edge>
    <edge id=":152_3" function="internal">
        <lane id=":152_3_0" index="0" disallow="pedestrian" speed="7.84" length="4.35" shape="647.42,389.60 647.04,393.93"/>
    </edge>
    <edge id=":152_7" function="internal">
        <lane id=":152_7_0" index="0" disallow="pedestrian" speed="7.84" length="11.41" shape="647.04,393.93 647.03,394.04 645.28,396.98 642.18,398.43 637.72,398.38"/>
    </edge>
    <edge id=":152_4" function="internal">
        <lane id=":152_4_0" index="0" disallow="pedestrian" speed="6.31" length="9.77" shape="638.21,395.22 640.98,395.25 642.90,394.35 643.98,392.53 644.23,389.78"/>
    </edge>
    <edge id=":152_5" function="internal">
        <lane id=":152_5_0" index="0" disallow="pedestrian" speed="8.91" length="14.62" shape="638.21,395.22 642.43,396.33 645.53,398.16 647.51,400.73 648.38,404.03"/>
    </edge>
    <edge id=":152_c0" function="crossing" crossingEdges="-153 153">
        <lane id=":152_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="649.81,401.91 643.43,402.44" outlineShape="650.07,403.89 643.49,404.44 643.34,403.32 642.78,402.35 641.92,401.53 640.74,400.86 640.26,400.69 650.12,399.88 649.95,400.79"/>
    </edge>
    <edge id=":152_c1" function="crossing" crossingEdges="-260 260">
        <lane id=":152_c1_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="642.74,391.86 652.32,391.34" outlineShape="642.63,389.86 652.22,389.35 653.59,393.28 654.21,389.24 652.32,389.34 652.43,393.34 642.85,393.86 640.77,393.55 640.88,393.52 641.71,393.04 642.27,392.27 642.58,391.21"/>
    </edge>
    <edge id=":152_c2" function="crossing" crossingEdges="283 -283">
        <lane id=":152_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="639.45,400.27 640.43,393.95" outlineShape="637.48,399.96 638.46,393.64 638.47,393.54 639.80,393.72 640.88,393.52 641.71,393.04 642.27,392.27 642.31,392.16 642.41,394.25 641.43,400.58 641.33,401.20 640.74,400.86 639.26,400.34"/>
    </edge>
    <edge id=":152_w0" function="walkingarea">
        <lane id=":152_w0_0" index="0" allow="pedestrian" speed="2.78" length="4.49" width="4.00" shape="637.48,399.96 637.17,401.94 641.60,404.59 643.59,404.43 643.34,403.32 642.78,402.35 641.92,401.53 640.74,400.86 639.26,400.34"/>
    </edge>
    <edge id=":152_w1" function="walkingarea">
        <lane id=":152_w1_0" index="0" allow="pedestrian" speed="2.78" length="9.28" width="4.00" shape="649.97,403.90 651.97,403.74 654.21,389.24 652.22,389.35 652.15,392.47 651.68,394.76 651.02,396.63 650.37,398.50 649.95,400.79"/>
    </edge>
    <edge id=":152_w2" function="walkingarea">
        <lane id=":152_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.34" width="4.00" shape="642.63,389.86 640.63,389.97 638.76,391.66 638.46,393.64 639.80,393.72 640.88,393.52 641.71,393.04 642.27,392.27 642.58,391.21"/>
    </edge>
    <edge id=":16_0" function="internal">
        <lane id=":16_0_0" index="0" disallow="pedestrian" speed="6.57" length="7.31" shape="541.00,383.40 539.06,383.35 537.42,383.87 536.09,384.96 535.07,386.60"/>
    </edge>
    <edge id=":16_1" function="internal">
        <lane id=":16_1_0" index="0" disallow="pedestrian" speed="8.43" length="11.14" shape="541.00,383.40 538.09,382.59 535.81,381.18 534.16,379.15 533.14,376.51"/>
    </edge>
    <edge id=":16_2" function="internal">
        <lane id=":16_2_0" index="0" disallow="pedestrian" speed="6.96" length="3.09" shape="536.25,375.76 536.92,377.47 537.72,378.43"/>
    </edge>
    <edge id=":16_3" function="internal">
        <lane id=":16_3_0" index="0" disallow="pedestrian" speed="12.61" length="11.26" shape="536.25,375.76 536.92,378.99 536.98,381.31 536.38,383.56 535.07,386.60"/>
    </edge>
    <edge id=":16_7" function="internal">
        <lane id=":16_7_0" index="0" disallow="pedestrian" speed="6.96" length="4.26" shape="537.72,378.43 538.02,378.78 539.54,379.70 541.49,380.23"/>
    </edge>
    <edge id=":16_4" function="internal">
        <lane id=":16_4_0" index="0" disallow="pedestrian" speed="10.00" length="8.04" shape="529.24,383.96 530.06,382.08 530.45,380.69 530.43,379.26 530.02,377.26"/>
        <lane id=":16_4_1" index="1" disallow="pedestrian" speed="11.38" length="8.04" shape="532.15,385.28 533.22,382.82 533.72,381.00 533.67,379.13 533.14,376.51"/>
    </edge>
    <edge id=":16_6" function="internal">
        <lane id=":16_6_0" index="0" disallow="pedestrian" speed="8.09" length="3.47" shape="532.15,385.28 533.77,382.69 534.09,382.43"/>
    </edge>
    <edge id=":16_8" function="internal">
        <lane id=":16_8_0" index="0" disallow="pedestrian" speed="8.09" length="8.04" shape="534.09,382.43 535.86,380.99 538.44,380.17 541.49,380.23"/>
    </edge>
    <edge id=":16_c0" function="crossing" crossingEdges="-283 283">
        <lane id=":16_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="539.76,378.35 538.78,384.67" outlineShape="541.73,378.65 540.75,384.98 539.81,384.91 538.96,385.03 538.21,385.32 537.55,385.79 536.99,386.44 536.91,386.57 536.80,384.36 537.78,378.04 538.07,376.17 538.53,376.98 539.12,377.58 539.85,378.06 540.72,378.42"/>
    </edge>
    <edge id=":16_c1" function="crossing" crossingEdges="-17 17">
        <lane id=":16_c1_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="528.94,379.58 538.27,377.33" outlineShape="528.47,377.64 537.80,375.39 537.90,375.36 537.80,375.39 538.10,376.24 538.53,376.98 539.12,377.58 539.85,378.06 540.72,378.42 541.52,378.60 528.45,381.76 528.63,381.29 528.82,380.53 528.85,379.76 528.73,378.84"/>
    </edge>
    <edge id=":16_c2" function="crossing" crossingEdges="40 -40">
        <lane id=":16_c2_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="537.35,385.44 528.61,381.48" outlineShape="536.52,387.26 527.78,383.30 527.69,383.26 527.78,383.30 528.29,382.17 528.63,381.29 528.82,380.53 528.85,379.76 528.80,379.37 529.43,379.66 538.18,383.62 539.97,384.92 539.81,384.91 538.96,385.03 538.21,385.32 537.55,385.79 536.99,386.44"/>
    </edge>
    <edge id=":16_w0" function="walkingarea">
        <lane id=":16_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.71" width="4.00" shape="536.52,387.26 538.35,388.09 540.45,386.95 540.75,384.98 539.81,384.91 538.96,385.03 538.21,385.32 537.55,385.79 536.99,386.44"/>
    </edge>
    <edge id=":16_w1" function="walkingarea">
        <lane id=":16_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.87" width="4.00" shape="541.73,378.65 542.04,376.68 539.75,374.92 537.80,375.39 538.10,376.24 538.53,376.98 539.12,377.58 539.85,378.06 540.72,378.42"/>
    </edge>
    <edge id=":16_w2" function="walkingarea">
        <lane id=":16_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.19" width="4.00" shape="528.47,377.64 526.53,378.11 525.96,382.47 527.78,383.30 528.29,382.17 528.63,381.29 528.82,380.53 528.85,379.76 528.73,378.84"/>
    </edge>
    <edge id=":2_0" function="internal">
        <lane id=":2_0_0" index="0" disallow="pedestrian" speed="7.18" length="2.03" shape="566.69,183.00 565.14,183.57 564.82,183.79"/>
    </edge>
    <edge id=":2_1" function="internal">
        <lane id=":2_1_0" index="0" disallow="pedestrian" speed="13.85" length="16.05" shape="565.92,179.89 561.35,180.71 558.09,180.45 554.96,179.16 550.78,176.90"/>
    </edge>
    <edge id=":2_8" function="internal">
        <lane id=":2_8_0" index="0" disallow="pedestrian" speed="7.18" length="4.34" shape="564.82,183.79 563.87,184.45 562.90,185.63 562.20,187.13"/>
    </edge>
    <edge id=":2_2" function="internal">
        <lane id=":2_2_0" index="0" disallow="pedestrian" speed="11.68" length="12.49" shape="553.80,171.25 556.74,172.90 558.91,173.91 561.19,174.21 564.39,173.68"/>
        <lane id=":2_2_1" index="1" disallow="pedestrian" speed="12.81" length="12.49" shape="552.29,174.08 555.85,176.03 558.50,177.18 561.27,177.46 565.16,176.79"/>
    </edge>
    <edge id=":2_4" function="internal">
        <lane id=":2_4_0" index="0" disallow="pedestrian" speed="8.81" length="5.22" shape="552.29,174.08 556.19,176.68 556.54,177.09"/>
    </edge>
    <edge id=":2_9" function="internal">
        <lane id=":2_9_0" index="0" disallow="pedestrian" speed="8.81" length="9.98" shape="556.54,177.09 558.64,179.56 559.63,182.70 559.17,186.11"/>
    </edge>
    <edge id=":2_5" function="internal">
        <lane id=":2_5_0" index="0" disallow="pedestrian" speed="6.66" length="3.71" shape="553.10,184.06 553.59,181.73 553.44,180.41"/>
    </edge>
    <edge id=":2_6" function="internal">
        <lane id=":2_6_0" index="0" disallow="pedestrian" speed="11.10" length="12.02" shape="553.10,184.06 554.85,180.30 557.32,177.32 560.50,175.11 560.61,175.07"/>
        <lane id=":2_6_1" index="1" disallow="pedestrian" speed="9.96" length="8.75" shape="556.13,185.09 557.53,182.08 559.50,179.70 561.42,178.36"/>
    </edge>
    <edge id=":2_10" function="internal">
        <lane id=":2_10_0" index="0" disallow="pedestrian" speed="6.66" length="4.59" shape="553.44,180.41 553.37,179.76 552.43,178.15 550.78,176.90"/>
    </edge>
    <edge id=":2_11" function="internal">
        <lane id=":2_11_0" index="0" disallow="pedestrian" speed="11.10" length="4.03" shape="560.61,175.07 564.39,173.68"/>
        <lane id=":2_11_1" index="1" disallow="pedestrian" speed="9.96" length="4.07" shape="561.42,178.36 562.05,177.93 565.16,176.79"/>
    </edge>
    <edge id=":2_c0" function="crossing" crossingEdges="1057 -1057">
        <lane id=":2_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="562.07,172.60 565.13,185.03" outlineShape="564.01,172.12 567.07,184.55 566.27,184.81 565.57,185.17 564.97,185.63 564.46,186.20 564.04,186.87 563.77,187.50 563.18,185.51 560.12,173.08 559.97,172.46 560.41,172.56 561.97,172.52"/>
    </edge>
    <edge id=":2_c1" function="crossing" crossingEdges="-743 743">
        <lane id=":2_c1_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="551.79,179.25 556.32,170.79" outlineShape="550.03,178.31 554.56,169.84 556.42,170.89 557.86,171.71 558.05,171.80 553.56,180.20 551.93,181.91 551.97,181.31 551.82,180.37 551.45,179.56 550.85,178.87"/>
    </edge>
    <edge id=":2_c2" function="crossing" crossingEdges="-3 3">
        <lane id=":2_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="564.35,185.74 552.22,181.66" outlineShape="563.71,187.64 551.58,183.55 551.89,182.37 551.97,181.31 551.82,180.37 551.45,179.56 551.12,179.18 552.86,179.76 564.99,183.85 566.92,184.60 566.27,184.81 565.57,185.17 564.97,185.63 564.46,186.20 564.04,186.87"/>
    </edge>
    <edge id=":2_w0" function="walkingarea">
        <lane id=":2_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.51" width="4.00" shape="563.71,187.64 565.61,188.28 567.55,186.50 567.07,184.55 566.27,184.81 565.57,185.17 564.97,185.63 564.46,186.20 564.04,186.87"/>
    </edge>
    <edge id=":2_w1" function="walkingarea">
        <lane id=":2_w1_0" index="0" allow="pedestrian" speed="2.78" length="5.82" width="4.00" shape="564.01,172.12 563.53,170.18 555.50,168.08 554.56,169.84 556.42,170.89 557.86,171.71 559.12,172.28 560.41,172.56 561.97,172.52"/>
    </edge>
    <edge id=":2_w2" function="walkingarea">
        <lane id=":2_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.15" width="4.00" shape="550.03,178.31 549.08,180.07 549.69,182.92 551.58,183.55 551.89,182.37 551.97,181.31 551.82,180.37 551.45,179.56 550.85,178.87"/>
    </edge>
    <edge id=":263_0" function="internal">
        <lane id=":263_0_0" index="0" disallow="pedestrian" speed="9.45" length="11.61" shape="823.72,652.06 822.37,649.50 819.72,647.57 815.77,646.28 814.50,646.12"/>
    </edge>
    <edge id=":263_1" function="internal">
        <lane id=":263_1_0" index="0" disallow="pedestrian" speed="13.89" length="17.78" shape="823.72,652.06 818.79,634.98"/>
    </edge>
    <edge id=":263_2" function="internal">
        <lane id=":263_2_0" index="0" disallow="pedestrian" speed="8.02" length="3.84" shape="823.72,652.06 823.34,648.23"/>
    </edge>
    <edge id=":263_12" function="internal">
        <lane id=":263_12_0" index="0" disallow="pedestrian" speed="9.45" length="4.01" shape="814.50,646.12 810.52,645.62"/>
    </edge>
    <edge id=":263_13" function="internal">
        <lane id=":263_13_0" index="0" disallow="pedestrian" speed="8.02" length="10.21" shape="823.34,648.23 824.27,645.19 826.51,642.91 830.04,641.42"/>
    </edge>
    <edge id=":263_3" function="internal">
        <lane id=":263_3_0" index="0" disallow="pedestrian" speed="6.53" length="8.97" shape="830.86,644.51 828.61,645.46 827.18,646.91 826.59,648.86 826.83,651.30"/>
    </edge>
    <edge id=":263_4" function="internal">
        <lane id=":263_4_0" index="0" disallow="pedestrian" speed="13.89" length="20.53" shape="830.86,644.51 825.01,645.84 820.81,646.24 816.55,646.05 810.52,645.62"/>
    </edge>
    <edge id=":263_5" function="internal">
        <lane id=":263_5_0" index="0" disallow="pedestrian" speed="8.92" length="17.22" shape="830.86,644.51 826.98,644.74 823.68,643.23 820.94,639.97 818.79,634.98"/>
    </edge>
    <edge id=":263_6" function="internal">
        <lane id=":263_6_0" index="0" disallow="pedestrian" speed="7.62" length="7.63" shape="821.84,634.00 823.40,637.78 825.30,640.28 825.66,640.47"/>
    </edge>
    <edge id=":263_7" function="internal">
        <lane id=":263_7_0" index="0" disallow="pedestrian" speed="13.89" length="18.00" shape="821.84,634.00 826.83,651.30"/>
    </edge>
    <edge id=":263_8" function="internal">
        <lane id=":263_8_0" index="0" disallow="pedestrian" speed="8.47" length="5.19" shape="821.84,634.00 822.58,639.14"/>
    </edge>
    <edge id=":263_14" function="internal">
        <lane id=":263_14_0" index="0" disallow="pedestrian" speed="7.62" length="4.65" shape="825.66,640.47 827.51,641.49 830.04,641.42"/>
    </edge>
    <edge id=":263_15" function="internal">
        <lane id=":263_15_0" index="0" disallow="pedestrian" speed="8.47" length="15.35" shape="822.58,639.14 822.62,639.42 821.00,643.16 816.97,645.23 810.52,645.62"/>
    </edge>
    <edge id=":263_9" function="internal">
        <lane id=":263_9_0" index="0" disallow="pedestrian" speed="6.22" length="10.43" shape="810.71,642.42 813.73,642.18 815.58,641.02 816.25,638.94 815.74,635.95"/>
    </edge>
    <edge id=":263_10" function="internal">
        <lane id=":263_10_0" index="0" disallow="pedestrian" speed="13.89" length="19.52" shape="810.71,642.42 816.49,642.85 820.49,643.06 824.43,642.70 830.04,641.42"/>
    </edge>
    <edge id=":263_11" function="internal">
        <lane id=":263_11_0" index="0" disallow="pedestrian" speed="10.56" length="19.68" shape="810.71,642.42 817.02,643.29 821.82,645.06 825.08,647.73 826.83,651.30"/>
    </edge>
    <edge id=":263_c0" function="crossing" crossingEdges="492 -492">
        <lane id=":263_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="827.91,648.98 821.69,650.49" outlineShape="828.38,650.92 822.17,652.44 821.53,651.01 820.36,649.81 819.08,649.07 830.94,646.18 830.13,646.47 829.25,647.05 828.64,647.78 828.29,648.67 828.20,649.71"/>
    </edge>
    <edge id=":263_c1" function="crossing" crossingEdges="504 -504">
        <lane id=":263_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="827.70,640.38 829.34,646.57" outlineShape="829.63,639.87 831.27,646.06 830.13,646.47 829.25,647.05 828.64,647.78 828.29,648.67 828.26,649.04 827.41,647.08 825.77,640.89 825.86,638.49 826.11,638.80 827.20,639.62 828.37,639.98"/>
    </edge>
    <edge id=":263_c2" function="crossing" crossingEdges="-264 264">
        <lane id=":263_c2_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="814.82,638.34 823.97,635.42" outlineShape="814.12,636.46 823.46,633.49 824.19,635.75 824.95,637.21 824.57,637.33 815.43,640.24 813.36,640.47 814.11,639.87 814.50,639.00 814.53,637.86 814.21,636.43"/>
    </edge>
    <edge id=":263_c3" function="crossing" crossingEdges="490 -490">
        <lane id=":263_c3_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="812.42,647.33 812.80,640.94" outlineShape="810.43,647.22 810.80,640.83 810.81,640.73 812.26,640.78 813.36,640.47 814.11,639.87 814.50,639.00 814.79,641.06 814.42,647.45 814.41,647.67 813.70,647.53"/>
    </edge>
    <edge id=":263_w0" function="walkingarea">
        <lane id=":263_w0_0" index="0" allow="pedestrian" speed="2.78" length="7.97" width="4.00" shape="810.43,647.22 810.31,649.21 820.22,652.91 822.17,652.44 821.53,651.01 820.36,649.81 818.67,648.83 816.45,648.07 813.70,647.53"/>
    </edge>
    <edge id=":263_w1" function="walkingarea">
        <lane id=":263_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.29" width="4.00" shape="828.38,650.92 830.33,650.44 831.78,647.99 831.27,646.06 830.13,646.47 829.25,647.05 828.64,647.78 828.29,648.67 828.20,649.71"/>
    </edge>
    <edge id=":263_w2" function="walkingarea">
        <lane id=":263_w2_0" index="0" allow="pedestrian" speed="2.78" length="5.44" width="4.00" shape="829.63,639.87 829.12,637.94 825.27,632.91 823.36,633.52 824.19,635.75 825.10,637.51 826.11,638.80 827.20,639.62 828.37,639.98"/>
    </edge>
    <edge id=":263_w3" function="walkingarea">
        <lane id=":263_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.36" width="4.00" shape="814.21,636.43 812.31,637.04 810.92,638.83 810.80,640.83 812.26,640.78 813.36,640.47 814.11,639.87 814.50,639.00 814.53,637.86"/>
    </edge>
    <edge id=":265_0" function="internal">
        <lane id=":265_0_0" index="0" disallow="pedestrian" speed="6.41" length="7.99" shape="888.28,526.99 887.70,524.91 886.60,523.44 884.98,522.58 882.83,522.34"/>
    </edge>
    <edge id=":265_1" function="internal">
        <lane id=":265_1_0" index="0" disallow="pedestrian" speed="9.20" length="17.52" shape="882.68,515.94 887.38,516.48 890.94,518.36 893.36,521.59 894.63,526.15"/>
    </edge>
    <edge id=":265_c0" function="crossing" crossingEdges="-695 695">
        <lane id=":265_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="895.95,523.95 886.43,525.22" outlineShape="896.21,525.93 886.60,527.22 886.47,526.18 886.07,525.35 885.52,524.71 884.80,524.26 884.03,524.04 886.17,523.24 895.68,521.97 895.26,522.03 895.40,522.31"/>
    </edge>
    <edge id=":265_w0" function="walkingarea">
        <lane id=":265_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.16" width="4.00" shape="882.87,523.94 882.92,525.94 884.72,527.47 886.70,527.21 886.47,526.18 886.07,525.35 885.52,524.71 884.80,524.26 883.92,524.00"/>
    </edge>
    <edge id=":265_w1" function="walkingarea">
        <lane id=":265_w1_0" index="0" allow="pedestrian" speed="2.78" length="12.82" width="4.00" shape="896.21,525.93 898.20,525.67 897.26,521.50 895.65,518.12 893.38,515.51 890.45,513.67 886.85,512.62 882.59,512.34 882.64,514.34 886.35,514.58 889.48,515.50 892.03,517.09 894.00,519.36 895.40,522.31"/>
    </edge>
    <edge id=":281_0" function="internal">
        <lane id=":281_0_0" index="0" disallow="pedestrian" speed="9.67" length="10.80" shape="809.06,422.75 811.33,426.03 812.85,428.71 813.62,430.80 813.63,432.30"/>
    </edge>
    <edge id=":281_1" function="internal">
        <lane id=":281_1_0" index="0" disallow="pedestrian" speed="7.42" length="1.83" shape="807.50,430.47 807.79,428.92 807.78,428.67"/>
    </edge>
    <edge id=":281_2" function="internal">
        <lane id=":281_2_0" index="0" disallow="pedestrian" speed="7.42" length="4.30" shape="807.78,428.67 807.72,427.43 807.29,426.01 806.49,424.65"/>
    </edge>
    <edge id=":281_c0" function="crossing" crossingEdges="1388 -1388">
        <lane id=":281_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="806.39,427.21 811.53,423.40" outlineShape="805.20,425.60 810.34,421.80 814.20,423.92 813.86,423.35 811.95,420.61 810.42,421.74 812.72,425.01 807.58,428.82 805.97,430.01 806.15,429.22 806.20,428.45 806.14,427.71 805.95,426.99 805.63,426.28"/>
    </edge>
    <edge id=":281_w0" function="walkingarea">
        <lane id=":281_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.59" width="4.00" shape="815.17,432.76 817.08,433.33 817.28,431.83 817.06,430.08 816.42,428.09 815.35,425.84 813.86,423.35 811.95,420.61 810.34,421.80 812.08,424.27 813.44,426.48 814.44,428.44 815.05,430.13 815.30,431.57"/>
    </edge>
    <edge id=":281_w1" function="walkingarea">
        <lane id=":281_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.89" width="4.00" shape="805.20,425.60 803.59,426.79 804.05,429.43 805.97,430.01 806.15,429.22 806.20,428.45 806.14,427.71 805.95,426.99 805.63,426.28"/>
    </edge>
    <edge id=":284_0" function="internal">
        <lane id=":284_0_0" index="0" disallow="pedestrian" speed="13.89" length="20.43" shape="462.78,712.05 457.93,715.60 454.37,717.83 450.58,719.66 445.04,721.99"/>
    </edge>
    <edge id=":284_1" function="internal">
        <lane id=":284_1_0" index="0" disallow="pedestrian" speed="10.24" length="19.40" shape="462.78,712.05 458.49,714.37 454.09,714.94 449.59,713.79 444.98,710.89"/>
    </edge>
    <edge id=":284_2" function="internal">
        <lane id=":284_2_0" index="0" disallow="pedestrian" speed="8.53" length="8.46" shape="449.00,705.91 452.75,708.56 455.97,710.04 456.29,710.08"/>
    </edge>
    <edge id=":284_3" function="internal">
        <lane id=":284_3_0" index="0" disallow="pedestrian" speed="7.79" length="18.49" shape="446.99,708.40 450.79,712.41 451.73,716.02 449.81,719.21 445.04,721.99"/>
    </edge>
    <edge id=":284_6" function="internal">
        <lane id=":284_6_0" index="0" disallow="pedestrian" speed="8.53" length="4.74" shape="456.29,710.08 458.67,710.35 460.85,709.49"/>
    </edge>
    <edge id=":284_4" function="internal">
        <lane id=":284_4_0" index="0" disallow="pedestrian" speed="6.18" length="11.09" shape="443.81,719.04 446.67,717.37 447.82,715.45 447.26,713.29 444.98,710.89"/>
    </edge>
    <edge id=":284_5" function="internal">
        <lane id=":284_5_0" index="0" disallow="pedestrian" speed="13.89" length="19.63" shape="443.81,719.04 449.18,716.79 452.79,715.06 456.17,712.93 460.85,709.49"/>
    </edge>
    <edge id=":284_c0" function="crossing" crossingEdges="-285 285">
        <lane id=":284_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="458.29,709.42 462.14,714.53" outlineShape="459.89,708.21 463.74,713.33 460.53,715.71 454.51,707.71 456.00,708.40 457.53,708.77 458.83,708.71"/>
    </edge>
    <edge id=":284_c1" function="crossing" crossingEdges="-1356 1356">
        <lane id=":284_c1_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="445.53,713.39 451.56,705.92" outlineShape="443.98,712.13 450.01,704.67 452.24,706.34 453.27,706.99 453.12,707.18 447.09,714.65 445.48,716.04 445.87,715.17 445.74,714.23 445.11,713.22"/>
    </edge>
    <edge id=":284_c2" function="crossing" crossingEdges="1256 -1256">
        <lane id=":284_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="447.50,722.70 445.04,716.79" outlineShape="445.66,723.47 443.20,717.56 444.59,716.84 445.48,716.04 445.87,715.17 445.74,714.23 446.89,716.02 449.35,721.93"/>
    </edge>
    <edge id=":284_w0" function="walkingarea">
        <lane id=":284_w0_0" index="0" allow="pedestrian" speed="2.78" length="13.33" width="4.00" shape="445.66,723.47 446.43,725.32 450.45,723.63 453.55,722.25 456.15,720.93 458.64,719.44 461.43,717.52 464.94,714.93 463.74,713.33 460.19,715.97 457.49,717.84 455.18,719.24 452.76,720.45 449.74,721.77"/>
    </edge>
    <edge id=":284_w1" function="walkingarea">
        <lane id=":284_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.45" width="4.00" shape="459.89,708.21 458.69,706.61 451.26,703.11 450.01,704.67 452.24,706.34 454.24,707.59 456.00,708.40 457.53,708.77 458.83,708.71"/>
    </edge>
    <edge id=":284_w2" function="walkingarea">
        <lane id=":284_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.36" width="4.00" shape="443.98,712.13 442.72,713.69 442.43,715.71 443.20,717.56 444.59,716.84 445.48,716.04 445.87,715.17 445.74,714.23 445.11,713.22"/>
    </edge>
    <edge id=":286_0" function="internal">
        <lane id=":286_0_0" index="0" disallow="pedestrian" speed="8.49" length="18.05" shape="571.38,789.85 566.48,791.11 562.58,790.38 559.69,787.67 557.81,782.97"/>
    </edge>
    <edge id=":286_1" function="internal">
        <lane id=":286_1_0" index="0" disallow="pedestrian" speed="5.36" length="6.50" shape="564.03,781.47 564.71,783.16 565.75,784.13 567.15,784.40 568.92,783.94"/>
        <lane id=":286_1_1" index="1" disallow="pedestrian" speed="7.10" length="8.12" shape="560.92,782.22 562.20,785.41 564.17,787.26 566.12,787.62"/>
    </edge>
    <edge id=":286_3" function="internal">
        <lane id=":286_3_0" index="0" disallow="pedestrian" speed="7.10" length="4.15" shape="566.12,787.62 566.81,787.75 570.15,786.90"/>
    </edge>
    <edge id=":286_c0" function="crossing" crossingEdges="609 -609">
        <lane id=":286_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="566.46,783.24 570.15,792.10" outlineShape="568.30,782.47 572.00,791.33 568.93,794.38 572.77,793.17 572.03,791.42 568.30,792.87 564.61,784.00 565.73,781.51 565.82,781.76 566.13,782.25 566.54,782.57 567.04,782.71 567.63,782.68"/>
    </edge>
    <edge id=":286_w0" function="walkingarea">
        <lane id=":286_w0_0" index="0" allow="pedestrian" speed="2.78" length="12.85" width="4.00" shape="556.26,783.35 554.31,783.81 555.87,788.38 558.03,791.74 560.80,793.90 564.18,794.86 568.17,794.62 572.77,793.17 572.00,791.33 568.07,792.56 564.67,792.76 561.79,791.95 559.43,790.10 557.58,787.24"/>
    </edge>
    <edge id=":286_w1" function="walkingarea">
        <lane id=":286_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.05" width="4.00" shape="568.30,782.47 567.53,780.62 565.59,781.09 565.82,781.76 566.13,782.25 566.54,782.57 567.04,782.71 567.63,782.68"/>
    </edge>
    <edge id=":350_0" function="internal">
        <lane id=":350_0_0" index="0" disallow="pedestrian" speed="12.60" length="13.44" shape="669.69,681.94 666.92,684.53 665.80,686.97 665.41,689.88 664.85,693.87"/>
    </edge>
    <edge id=":350_1" function="internal">
        <lane id=":350_1_0" index="0" disallow="pedestrian" speed="12.67" length="2.48" shape="669.69,681.94 667.45,683.01"/>
    </edge>
    <edge id=":350_7" function="internal">
        <lane id=":350_7_0" index="0" disallow="pedestrian" speed="12.67" length="12.94" shape="667.45,683.01 667.27,683.09 663.95,683.64 659.73,683.58 654.62,682.92"/>
    </edge>
    <edge id=":350_2" function="internal">
        <lane id=":350_2_0" index="0" disallow="pedestrian" speed="11.61" length="12.87" shape="655.16,679.77 659.62,680.38 663.21,680.51 665.94,680.18 667.80,679.37"/>
    </edge>
    <edge id=":350_3" function="internal">
        <lane id=":350_3_0" index="0" disallow="pedestrian" speed="9.24" length="19.63" shape="655.16,679.77 660.30,681.43 663.62,684.34 665.14,688.48 664.85,693.87"/>
    </edge>
    <edge id=":350_4" function="internal">
        <lane id=":350_4_0" index="0" disallow="pedestrian" speed="6.48" length="4.83" shape="658.57,692.63 658.71,690.12 658.00,688.20 657.80,688.02"/>
        <lane id=":350_4_1" index="1" disallow="pedestrian" speed="7.98" length="10.32" shape="661.71,693.25 661.93,689.30 660.81,686.27 658.45,684.21"/>
    </edge>
    <edge id=":350_6" function="internal">
        <lane id=":350_6_0" index="0" disallow="pedestrian" speed="13.64" length="15.81" shape="661.71,693.25 662.43,688.58 663.02,685.20 664.48,682.38 667.80,679.37"/>
    </edge>
    <edge id=":350_8" function="internal">
        <lane id=":350_8_0" index="0" disallow="pedestrian" speed="6.48" length="4.28" shape="657.80,688.02 656.46,686.85 654.07,686.08"/>
        <lane id=":350_8_1" index="1" disallow="pedestrian" speed="7.98" length="4.06" shape="658.45,684.21 658.38,684.14 654.62,682.92"/>
    </edge>
    <edge id=":350_c0" function="crossing" crossingEdges="473 -473">
        <lane id=":350_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="665.24,679.26 669.03,684.42" outlineShape="666.85,678.08 670.64,683.23 670.70,683.31 670.64,683.23 668.77,684.85 667.83,686.16 662.52,678.94 662.85,678.95 664.56,678.84 665.89,678.55"/>
    </edge>
    <edge id=":350_c1" function="crossing" crossingEdges="-351 351">
        <lane id=":350_c1_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="655.77,687.99 657.40,678.53" outlineShape="653.80,687.65 655.43,678.19 658.28,678.63 659.40,678.74 659.37,678.87 657.74,688.33 657.04,690.35 657.00,690.03 656.60,689.16 655.93,688.48 655.00,687.97"/>
    </edge>
    <edge id=":350_c2" function="crossing" crossingEdges="471 -471">
        <lane id=":350_c2_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="666.81,692.22 657.39,690.35" outlineShape="666.42,694.19 657.01,692.32 657.14,691.08 657.00,690.03 656.60,689.16 655.93,688.48 655.65,688.33 657.78,688.39 667.20,690.26 666.92,690.21 666.80,691.62"/>
    </edge>
    <edge id=":350_w0" function="walkingarea">
        <lane id=":350_w0_0" index="0" allow="pedestrian" speed="2.78" length="7.17" width="4.00" shape="666.42,694.19 668.38,694.57 671.82,684.84 670.64,683.23 668.77,684.85 667.70,686.34 667.19,687.85 666.97,689.56 666.80,691.62"/>
    </edge>
    <edge id=":350_w1" function="walkingarea">
        <lane id=":350_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.96" width="4.00" shape="666.85,678.08 665.66,676.46 655.77,676.22 655.43,678.19 658.28,678.63 660.75,678.88 662.85,678.95 664.56,678.84 665.89,678.55"/>
    </edge>
    <edge id=":350_w2" function="walkingarea">
        <lane id=":350_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.31" width="4.00" shape="653.80,687.65 653.46,689.63 655.04,691.93 657.01,692.32 657.14,691.08 657.00,690.03 656.60,689.16 655.93,688.48 655.00,687.97"/>
    </edge>
    <edge id=":362_0" function="internal">
        <lane id=":362_0_0" index="0" disallow="pedestrian" speed="8.64" length="8.17" shape="367.76,314.44 365.28,313.45 362.58,313.45 359.94,314.35"/>
    </edge>
    <edge id=":362_1" function="internal">
        <lane id=":362_1_0" index="0" disallow="pedestrian" speed="13.89" length="22.31" shape="367.76,314.44 362.15,310.81 358.45,308.10 354.95,305.12 349.95,300.66"/>
        <lane id=":362_1_1" index="1" disallow="pedestrian" speed="13.89" length="22.31" shape="369.47,311.73 363.99,308.18 360.37,305.54 356.96,302.63 352.08,298.27"/>
    </edge>
    <edge id=":362_3" function="internal">
        <lane id=":362_3_0" index="0" disallow="pedestrian" speed="9.84" length="4.69" shape="369.47,311.73 365.95,308.64"/>
    </edge>
    <edge id=":362_16" function="internal">
        <lane id=":362_16_0" index="0" disallow="pedestrian" speed="8.64" length="4.03" shape="359.94,314.35 359.66,314.45 356.51,316.45"/>
    </edge>
    <edge id=":362_17" function="internal">
        <lane id=":362_17_0" index="0" disallow="pedestrian" speed="9.84" length="14.15" shape="365.95,308.64 364.05,304.84 363.78,300.34 365.15,295.13"/>
    </edge>
    <edge id=":362_4" function="internal">
        <lane id=":362_4_0" index="0" disallow="pedestrian" speed="7.28" length="5.43" shape="371.11,297.46 370.31,300.34 370.34,302.78"/>
    </edge>
    <edge id=":362_5" function="internal">
        <lane id=":362_5_0" index="0" disallow="pedestrian" speed="13.89" length="23.61" shape="371.11,297.46 368.32,304.11 365.73,308.41 362.18,311.98 356.51,316.45"/>
        <lane id=":362_5_1" index="1" disallow="pedestrian" speed="13.89" length="23.61" shape="368.13,296.30 365.54,302.46 363.13,306.45 359.83,309.76 354.56,313.91"/>
    </edge>
    <edge id=":362_7" function="internal">
        <lane id=":362_7_0" index="0" disallow="pedestrian" speed="8.48" length="5.15" shape="368.13,296.30 365.49,300.71"/>
    </edge>
    <edge id=":362_18" function="internal">
        <lane id=":362_18_0" index="0" disallow="pedestrian" speed="7.28" length="4.46" shape="370.34,302.78 371.20,304.77 372.89,306.32"/>
    </edge>
    <edge id=":362_19" function="internal">
        <lane id=":362_19_0" index="0" disallow="pedestrian" speed="8.48" length="15.22" shape="365.49,300.71 365.36,300.93 361.76,302.81 357.33,301.92 352.08,298.27"/>
    </edge>
    <edge id=":362_8" function="internal">
        <lane id=":362_8_0" index="0" disallow="pedestrian" speed="6.22" length="6.11" shape="354.20,295.87 356.71,297.54 358.87,297.77 359.64,297.27"/>
    </edge>
    <edge id=":362_9" function="internal">
        <lane id=":362_9_0" index="0" disallow="pedestrian" speed="13.89" length="21.51" shape="354.20,295.87 359.00,299.50 362.95,301.45 367.20,303.21 372.89,306.32"/>
        <lane id=":362_9_1" index="1" disallow="pedestrian" speed="13.89" length="21.51" shape="354.20,295.87 358.73,299.92 362.09,302.79 365.75,305.49 371.18,309.03"/>
    </edge>
    <edge id=":362_11" function="internal">
        <lane id=":362_11_0" index="0" disallow="pedestrian" speed="9.14" length="5.58" shape="354.20,295.87 357.86,300.09"/>
    </edge>
    <edge id=":362_20" function="internal">
        <lane id=":362_20_0" index="0" disallow="pedestrian" speed="6.22" length="4.26" shape="359.64,297.27 360.69,296.58 362.17,293.96"/>
    </edge>
    <edge id=":362_21" function="internal">
        <lane id=":362_21_0" index="0" disallow="pedestrian" speed="9.14" length="16.02" shape="357.86,300.09 358.38,300.69 359.83,305.30 358.56,309.71 354.56,313.91"/>
    </edge>
    <edge id=":362_12" function="internal">
        <lane id=":362_12_0" index="0" disallow="pedestrian" speed="7.19" length="8.88" shape="352.61,311.37 354.34,309.25 354.47,306.76 353.01,303.90 352.71,303.58"/>
    </edge>
    <edge id=":362_13" function="internal">
        <lane id=":362_13_0" index="0" disallow="pedestrian" speed="13.89" length="20.66" shape="352.61,311.37 356.92,307.40 358.99,303.87 360.26,299.73 362.17,293.96"/>
        <lane id=":362_13_1" index="1" disallow="pedestrian" speed="13.89" length="20.66" shape="352.61,311.37 357.39,307.61 360.45,304.55 362.73,300.84 365.15,295.13"/>
    </edge>
    <edge id=":362_15" function="internal">
        <lane id=":362_15_0" index="0" disallow="pedestrian" speed="10.94" length="5.79" shape="352.61,311.37 357.55,308.34"/>
    </edge>
    <edge id=":362_22" function="internal">
        <lane id=":362_22_0" index="0" disallow="pedestrian" speed="7.19" length="4.02" shape="352.71,303.58 349.95,300.66"/>
    </edge>
    <edge id=":362_23" function="internal">
        <lane id=":362_23_0" index="0" disallow="pedestrian" speed="10.94" length="14.23" shape="357.55,308.34 362.28,306.93 366.83,307.16 371.18,309.03"/>
    </edge>
    <edge id=":362_c0" function="crossing" crossingEdges="-363 363">
        <lane id=":362_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="372.05,303.90 365.22,314.73" outlineShape="373.74,304.97 366.91,315.79 366.86,315.88 366.91,315.79 365.60,315.18 364.18,314.95 362.66,315.08 371.98,300.25 371.86,301.03 371.91,302.26 372.24,303.33 372.85,304.23"/>
    </edge>
    <edge id=":362_c1" function="crossing" crossingEdges="489 -489">
        <lane id=":362_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="359.95,295.24 371.87,299.91" outlineShape="360.68,293.38 372.60,298.05 372.09,299.62 371.86,301.03 371.90,302.07 371.14,301.77 359.22,297.10 357.48,295.97 358.44,295.97 359.29,295.54 360.04,294.67"/>
    </edge>
    <edge id=":362_c2" function="crossing" crossingEdges="479 -479">
        <lane id=":362_c2_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="350.39,303.18 356.76,296.01" outlineShape="348.89,301.86 355.26,294.68 356.43,295.54 357.48,295.97 358.44,295.97 359.29,295.54 358.26,297.33 351.88,304.51 351.63,304.80 350.71,303.63"/>
    </edge>
    <edge id=":362_c3" function="crossing" crossingEdges="481 -481">
        <lane id=":362_c3_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="359.07,316.51 353.23,308.89" outlineShape="357.54,317.80 351.64,310.10 352.54,309.13 352.90,307.99 352.71,306.70 352.64,306.56 354.81,307.67 360.66,315.29 360.93,315.64 359.31,316.47"/>
    </edge>
    <edge id=":362_w0" function="walkingarea">
        <lane id=":362_w0_0" index="0" allow="pedestrian" speed="2.78" length="5.79" width="4.00" shape="357.48,317.72 358.70,319.31 365.84,317.49 366.91,315.79 365.60,315.18 364.18,314.95 362.66,315.08 361.03,315.59 359.31,316.47"/>
    </edge>
    <edge id=":362_w1" function="walkingarea">
        <lane id=":362_w1_0" index="0" allow="pedestrian" speed="2.78" length="4.13" width="4.00" shape="373.74,304.97 374.81,303.28 374.46,298.78 372.60,298.05 372.09,299.62 371.86,301.03 371.91,302.26 372.24,303.33 372.85,304.23"/>
    </edge>
    <edge id=":362_w2" function="walkingarea">
        <lane id=":362_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.36" width="4.00" shape="360.68,293.38 358.82,292.65 356.59,293.18 355.26,294.68 356.43,295.54 357.48,295.97 358.44,295.97 359.29,295.54 360.04,294.67"/>
    </edge>
    <edge id=":362_w3" function="walkingarea">
        <lane id=":362_w3_0" index="0" allow="pedestrian" speed="2.78" length="5.38" width="4.00" shape="348.89,301.86 347.56,303.35 350.42,308.52 351.64,310.10 352.54,309.13 352.90,307.99 352.71,306.70 351.98,305.24 350.71,303.63"/>
    </edge>
    <edge id=":39_0" function="internal">
        <lane id=":39_0_0" index="0" disallow="pedestrian" speed="7.56" length="8.59" shape="486.33,509.58 484.17,508.26 481.63,508.30 478.72,509.70 478.50,509.88"/>
    </edge>
    <edge id=":39_1" function="internal">
        <lane id=":39_1_0" index="0" disallow="pedestrian" speed="13.89" length="21.20" shape="486.33,509.58 482.00,505.45 478.58,503.10 474.66,501.58 468.87,499.94"/>
        <lane id=":39_1_1" index="1" disallow="pedestrian" speed="13.89" length="21.20" shape="488.61,507.34 483.93,502.86 480.24,500.30 476.01,498.64 469.73,496.85"/>
    </edge>
    <edge id=":39_3" function="internal">
        <lane id=":39_3_0" index="0" disallow="pedestrian" speed="10.83" length="4.94" shape="488.61,507.34 485.58,503.45"/>
    </edge>
    <edge id=":39_16" function="internal">
        <lane id=":39_16_0" index="0" disallow="pedestrian" speed="7.56" length="4.01" shape="478.50,509.88 475.42,512.46"/>
    </edge>
    <edge id=":39_17" function="internal">
        <lane id=":39_17_0" index="0" disallow="pedestrian" speed="10.83" length="14.34" shape="485.58,503.45 485.35,503.15 483.62,498.82 483.44,494.34 484.80,489.72"/>
    </edge>
    <edge id=":39_4" function="internal">
        <lane id=":39_4_0" index="0" disallow="pedestrian" speed="9.20" length="9.68" shape="487.71,491.04 487.33,493.38 488.11,496.13 490.06,499.29 490.55,499.84"/>
    </edge>
    <edge id=":39_5" function="internal">
        <lane id=":39_5_0" index="0" disallow="pedestrian" speed="13.89" length="24.61" shape="487.71,491.04 485.29,497.01 483.31,501.91 480.47,506.73 475.42,512.46"/>
        <lane id=":39_5_1" index="1" disallow="pedestrian" speed="13.89" length="24.61" shape="487.71,491.04 484.90,496.68 482.10,500.86 478.47,504.91 473.17,510.19"/>
    </edge>
    <edge id=":39_7" function="internal">
        <lane id=":39_7_0" index="0" disallow="pedestrian" speed="10.16" length="4.85" shape="487.71,491.04 484.95,495.02"/>
    </edge>
    <edge id=":39_18" function="internal">
        <lane id=":39_18_0" index="0" disallow="pedestrian" speed="9.20" length="4.01" shape="490.55,499.84 493.18,502.86"/>
    </edge>
    <edge id=":39_19" function="internal">
        <lane id=":39_19_0" index="0" disallow="pedestrian" speed="10.16" length="15.97" shape="484.95,495.02 481.03,497.31 475.96,497.93 469.73,496.85"/>
    </edge>
    <edge id=":39_8" function="internal">
        <lane id=":39_8_0" index="0" disallow="pedestrian" speed="7.73" length="7.03" shape="471.47,490.69 475.24,491.43 478.23,491.29 478.40,491.21"/>
    </edge>
    <edge id=":39_9" function="internal">
        <lane id=":39_9_0" index="0" disallow="pedestrian" speed="13.89" length="24.56" shape="471.47,490.69 478.69,492.77 483.55,494.71 487.80,497.69 493.18,502.86"/>
        <lane id=":39_9_1" index="1" disallow="pedestrian" speed="13.89" length="24.56" shape="470.60,493.77 477.35,495.70 481.89,497.51 485.87,500.27 490.90,505.10"/>
    </edge>
    <edge id=":39_11" function="internal">
        <lane id=":39_11_0" index="0" disallow="pedestrian" speed="8.50" length="4.86" shape="470.60,493.77 475.03,495.78"/>
    </edge>
    <edge id=":39_20" function="internal">
        <lane id=":39_20_0" index="0" disallow="pedestrian" speed="7.73" length="4.61" shape="478.40,491.21 480.44,490.28 481.88,488.40"/>
    </edge>
    <edge id=":39_21" function="internal">
        <lane id=":39_21_0" index="0" disallow="pedestrian" speed="8.50" length="17.65" shape="475.03,495.78 476.36,496.38 478.71,499.98 477.65,504.58 473.17,510.19"/>
    </edge>
    <edge id=":39_12" function="internal">
        <lane id=":39_12_0" index="0" disallow="pedestrian" speed="6.18" length="7.01" shape="470.92,507.91 472.98,505.25 473.32,503.04 472.46,501.93"/>
    </edge>
    <edge id=":39_13" function="internal">
        <lane id=":39_13_0" index="0" disallow="pedestrian" speed="13.89" length="22.85" shape="470.92,507.91 474.99,503.33 477.34,499.34 479.22,494.76 481.88,488.40"/>
        <lane id=":39_13_1" index="1" disallow="pedestrian" speed="13.89" length="22.85" shape="470.92,507.91 475.43,503.57 478.76,500.08 481.64,495.97 484.80,489.72"/>
    </edge>
    <edge id=":39_15" function="internal">
        <lane id=":39_15_0" index="0" disallow="pedestrian" speed="10.01" length="6.46" shape="470.92,507.91 475.97,503.88"/>
    </edge>
    <edge id=":39_22" function="internal">
        <lane id=":39_22_0" index="0" disallow="pedestrian" speed="6.18" length="4.19" shape="472.46,501.93 471.95,501.27 468.87,499.94"/>
    </edge>
    <edge id=":39_23" function="internal">
        <lane id=":39_23_0" index="0" disallow="pedestrian" speed="10.01" length="16.41" shape="475.97,503.88 476.50,503.46 481.69,501.50 486.49,502.05 490.90,505.10"/>
    </edge>
    <edge id=":39_c0" function="crossing" crossingEdges="46 -46">
        <lane id=":39_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="492.92,500.31 483.78,509.27" outlineShape="494.32,501.74 485.18,510.70 484.16,509.99 482.98,509.75 481.62,510.00 481.37,510.12 482.38,507.85 491.52,498.89 491.68,498.74 492.34,499.58"/>
    </edge>
    <edge id=":39_c1" function="crossing" crossingEdges="-40 40">
        <lane id=":39_c1_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="479.60,489.56 488.34,493.52" outlineShape="480.43,487.73 489.17,491.70 488.90,492.89 489.08,494.27 489.72,495.85 490.14,496.53 475.29,489.80 475.95,489.87 477.53,489.78 478.80,489.40 479.76,488.71"/>
    </edge>
    <edge id=":39_c2" function="crossing" crossingEdges="124 -124">
        <lane id=":39_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="470.36,502.02 473.82,489.70" outlineShape="468.43,501.48 471.90,489.15 474.08,489.66 475.86,489.86 475.75,490.24 472.28,502.56 471.37,504.47 471.39,503.54 470.91,502.72 469.93,502.03"/>
    </edge>
    <edge id=":39_c3" function="crossing" crossingEdges="48 -48">
        <lane id=":39_c3_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="477.97,512.19 471.22,505.37" outlineShape="476.55,513.60 469.80,506.77 470.84,505.56 471.37,504.48 471.39,503.54 470.92,502.73 472.65,503.96 479.39,510.79 479.64,511.04 478.41,511.92"/>
    </edge>
    <edge id=":39_w0" function="walkingarea">
        <lane id=":39_w0_0" index="0" allow="pedestrian" speed="2.78" length="5.59" width="4.00" shape="476.55,513.60 477.95,515.02 483.75,512.10 485.18,510.70 484.16,509.99 482.98,509.75 481.62,510.00 480.10,510.72 478.41,511.92"/>
    </edge>
    <edge id=":39_w1" function="walkingarea">
        <lane id=":39_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.94" width="4.00" shape="494.32,501.74 495.75,500.34 490.99,492.52 489.17,491.70 488.90,492.89 489.08,494.27 489.72,495.85 490.80,497.62 492.34,499.58"/>
    </edge>
    <edge id=":39_w2" function="walkingarea">
        <lane id=":39_w2_0" index="0" allow="pedestrian" speed="2.78" length="5.23" width="4.00" shape="480.43,487.73 478.61,486.91 472.44,487.23 471.90,489.15 474.08,489.66 475.95,489.87 477.53,489.78 478.80,489.40 479.76,488.71"/>
    </edge>
    <edge id=":39_w3" function="walkingarea">
        <lane id=":39_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.36" width="4.00" shape="468.43,501.48 467.89,503.40 468.39,505.35 469.80,506.77 470.84,505.56 471.37,504.48 471.39,503.54 470.91,502.72 469.93,502.03"/>
    </edge>
    <edge id=":4_0" function="internal">
        <lane id=":4_0_0" index="0" disallow="pedestrian" speed="6.89" length="6.64" shape="639.41,300.79 638.82,297.93 637.40,296.02 636.17,295.49"/>
    </edge>
    <edge id=":4_1" function="internal">
        <lane id=":4_1_0" index="0" disallow="pedestrian" speed="13.89" length="21.01" shape="639.41,300.79 638.58,294.79 637.32,290.55 636.28,286.20 636.08,279.88"/>
        <lane id=":4_1_1" index="1" disallow="pedestrian" speed="13.89" length="21.01" shape="639.41,300.79 639.08,294.79 638.93,290.56 638.98,286.26 639.27,280.05"/>
    </edge>
    <edge id=":4_3" function="internal">
        <lane id=":4_3_0" index="0" disallow="pedestrian" speed="8.48" length="4.49" shape="639.41,300.79 639.88,296.32"/>
    </edge>
    <edge id=":4_16" function="internal">
        <lane id=":4_16_0" index="0" disallow="pedestrian" speed="6.89" length="4.18" shape="636.17,295.49 635.15,295.05 632.07,295.03"/>
    </edge>
    <edge id=":4_17" function="internal">
        <lane id=":4_17_0" index="0" disallow="pedestrian" speed="8.48" length="16.85" shape="639.88,296.32 640.01,295.00 642.59,291.72 647.14,290.94 653.65,292.67"/>
    </edge>
    <edge id=":4_4" function="internal">
        <lane id=":4_4_0" index="0" disallow="pedestrian" speed="6.19" length="6.51" shape="652.47,295.64 649.40,294.89 647.26,295.43 646.64,296.39"/>
    </edge>
    <edge id=":4_5" function="internal">
        <lane id=":4_5_0" index="0" disallow="pedestrian" speed="13.89" length="21.19" shape="652.47,295.64 646.79,293.81 642.58,293.46 638.22,294.06 632.07,295.03"/>
        <lane id=":4_5_1" index="1" disallow="pedestrian" speed="13.89" length="21.19" shape="652.47,295.64 646.78,293.30 642.52,291.86 638.03,291.36 631.67,291.85"/>
    </edge>
    <edge id=":4_7" function="internal">
        <lane id=":4_7_0" index="0" disallow="pedestrian" speed="11.24" length="7.11" shape="652.47,295.64 646.49,292.62 646.18,292.36"/>
    </edge>
    <edge id=":4_18" function="internal">
        <lane id=":4_18_0" index="0" disallow="pedestrian" speed="6.19" length="4.23" shape="646.64,296.39 646.06,297.29 645.80,300.44"/>
    </edge>
    <edge id=":4_19" function="internal">
        <lane id=":4_19_0" index="0" disallow="pedestrian" speed="11.24" length="14.77" shape="646.18,292.36 642.30,289.02 639.89,284.83 639.27,280.05"/>
    </edge>
    <edge id=":4_8" function="internal">
        <lane id=":4_8_0" index="0" disallow="pedestrian" speed="9.05" length="9.87" shape="645.66,280.40 646.12,283.06 647.81,285.49 650.71,287.70 651.22,287.95"/>
    </edge>
    <edge id=":4_9" function="internal">
        <lane id=":4_9_0" index="0" disallow="pedestrian" speed="13.89" length="20.23" shape="645.66,280.40 645.38,286.35 645.32,290.42 645.47,294.50 645.80,300.44"/>
        <lane id=":4_9_1" index="1" disallow="pedestrian" speed="13.89" length="20.23" shape="642.47,280.23 642.18,286.28 642.12,290.42 642.27,294.57 642.60,300.61"/>
    </edge>
    <edge id=":4_11" function="internal">
        <lane id=":4_11_0" index="0" disallow="pedestrian" speed="9.47" length="4.68" shape="642.47,280.23 641.58,284.82"/>
    </edge>
    <edge id=":4_20" function="internal">
        <lane id=":4_20_0" index="0" disallow="pedestrian" speed="9.05" length="4.01" shape="651.22,287.95 654.83,289.69"/>
    </edge>
    <edge id=":4_21" function="internal">
        <lane id=":4_21_0" index="0" disallow="pedestrian" speed="9.47" length="12.78" shape="641.58,284.82 639.49,288.29 636.18,290.63 631.67,291.85"/>
    </edge>
    <edge id=":4_12" function="internal">
        <lane id=":4_12_0" index="0" disallow="pedestrian" speed="6.76" length="4.22" shape="630.85,285.51 633.03,284.92 634.63,283.78"/>
    </edge>
    <edge id=":4_13" function="internal">
        <lane id=":4_13_0" index="0" disallow="pedestrian" speed="13.89" length="24.01" shape="630.85,285.51 638.10,284.87 643.13,285.33 648.01,286.93 654.83,289.69"/>
        <lane id=":4_13_1" index="1" disallow="pedestrian" speed="13.89" length="24.01" shape="631.26,288.68 638.03,288.10 642.72,288.56 647.28,290.07 653.65,292.67"/>
    </edge>
    <edge id=":4_15" function="internal">
        <lane id=":4_15_0" index="0" disallow="pedestrian" speed="8.95" length="4.70" shape="631.26,288.68 635.95,288.91"/>
    </edge>
    <edge id=":4_22" function="internal">
        <lane id=":4_22_0" index="0" disallow="pedestrian" speed="6.76" length="4.22" shape="634.63,283.78 635.65,282.10 636.08,279.88"/>
    </edge>
    <edge id=":4_23" function="internal">
        <lane id=":4_23_0" index="0" disallow="pedestrian" speed="8.95" length="14.33" shape="635.95,288.91 639.41,290.98 641.63,294.88 642.60,300.61"/>
    </edge>
    <edge id=":4_c0" function="crossing" crossingEdges="260 -260">
        <lane id=":4_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="647.29,298.36 637.70,298.88" outlineShape="647.40,300.35 637.81,300.87 637.58,299.38 637.08,298.21 636.29,297.34 635.62,296.99 637.60,296.88 647.18,296.36 649.27,296.65 648.38,296.99 647.77,297.72 647.45,298.84"/>
    </edge>
    <edge id=":4_c1" function="crossing" crossingEdges="1362 -1362">
        <lane id=":4_c1_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="653.57,287.47 650.02,296.39" outlineShape="655.42,288.21 651.88,297.13 650.44,296.69 649.27,296.65 648.38,296.99 647.77,297.72 648.17,295.65 651.71,286.73 651.81,286.46 652.86,287.06"/>
    </edge>
    <edge id=":4_c2" function="crossing" crossingEdges="882 -882">
        <lane id=":4_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="634.37,281.79 647.15,282.49" outlineShape="634.48,279.79 647.26,280.49 647.36,280.50 647.42,281.92 648.06,283.29 649.18,284.60 631.81,283.65 632.69,283.25 633.42,282.65 633.97,281.88 634.32,280.92"/>
    </edge>
    <edge id=":4_c3" function="crossing" crossingEdges="-5 5">
        <lane id=":4_c3_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="634.26,296.36 632.63,283.66" outlineShape="632.28,296.61 630.65,283.92 631.76,283.67 632.69,283.25 633.42,282.65 633.97,281.88 634.30,280.97 636.42,297.48 636.29,297.34 635.23,296.79 633.89,296.54"/>
    </edge>
    <edge id=":4_w0" function="walkingarea">
        <lane id=":4_w0_0" index="0" allow="pedestrian" speed="2.78" length="4.16" width="4.00" shape="632.28,296.61 632.53,298.60 635.81,300.98 637.81,300.87 637.58,299.38 637.08,298.21 636.29,297.34 635.23,296.79 633.89,296.54"/>
    </edge>
    <edge id=":4_w1" function="walkingarea">
        <lane id=":4_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.36" width="4.00" shape="647.40,300.35 649.39,300.25 651.15,298.99 651.88,297.13 650.44,296.69 649.27,296.65 648.38,296.99 647.77,297.72 647.45,298.84"/>
    </edge>
    <edge id=":4_w2" function="walkingarea">
        <lane id=":4_w2_0" index="0" allow="pedestrian" speed="2.78" length="6.88" width="4.00" shape="655.42,288.21 656.16,286.35 649.26,280.60 647.26,280.49 647.42,281.92 648.06,283.29 649.18,284.61 650.78,285.87 652.86,287.06"/>
    </edge>
    <edge id=":4_w3" function="walkingarea">
        <lane id=":4_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.24" width="4.00" shape="634.48,279.79 632.48,279.68 630.39,281.94 630.65,283.92 631.76,283.67 632.69,283.25 633.42,282.65 633.97,281.88 634.32,280.92"/>
    </edge>
    <edge id=":45_0" function="internal">
        <lane id=":45_0_0" index="0" disallow="pedestrian" speed="13.89" length="21.00" shape="584.43,585.57 572.21,602.64"/>
    </edge>
    <edge id=":45_1" function="internal">
        <lane id=":45_1_0" index="0" disallow="pedestrian" speed="9.14" length="4.88" shape="584.43,585.57 581.04,589.08"/>
    </edge>
    <edge id=":45_7" function="internal">
        <lane id=":45_7_0" index="0" disallow="pedestrian" speed="9.14" length="16.42" shape="581.04,589.08 580.27,589.88 575.92,591.54 571.36,590.56 566.60,586.92"/>
    </edge>
    <edge id=":45_2" function="internal">
        <lane id=":45_2_0" index="0" disallow="pedestrian" speed="6.34" length="5.34" shape="571.17,582.44 573.32,584.09 575.38,584.53 575.88,584.34"/>
    </edge>
    <edge id=":45_3" function="internal">
        <lane id=":45_3_0" index="0" disallow="pedestrian" speed="10.09" length="15.99" shape="568.89,584.68 572.59,589.37 574.38,593.93 574.25,598.35 573.95,598.98"/>
    </edge>
    <edge id=":45_8" function="internal">
        <lane id=":45_8_0" index="0" disallow="pedestrian" speed="6.34" length="4.29" shape="575.88,584.34 577.35,583.78 579.23,581.83"/>
    </edge>
    <edge id=":45_9" function="internal">
        <lane id=":45_9_0" index="0" disallow="pedestrian" speed="10.09" length="4.06" shape="573.95,598.98 572.21,602.64"/>
    </edge>
    <edge id=":45_4" function="internal">
        <lane id=":45_4_0" index="0" disallow="pedestrian" speed="7.62" length="7.01" shape="566.99,598.94 567.91,596.80 567.77,594.45 566.78,592.35"/>
    </edge>
    <edge id=":45_5" function="internal">
        <lane id=":45_5_0" index="0" disallow="pedestrian" speed="13.89" length="21.03" shape="566.99,598.94 579.23,581.83"/>
        <lane id=":45_5_1" index="1" disallow="pedestrian" speed="13.89" length="21.03" shape="569.60,600.79 581.83,583.70"/>
    </edge>
    <edge id=":45_10" function="internal">
        <lane id=":45_10_0" index="0" disallow="pedestrian" speed="7.62" length="4.04" shape="566.78,592.35 566.57,591.91 564.31,589.16"/>
    </edge>
    <edge id=":45_c0" function="crossing" crossingEdges="131 -131">
        <lane id=":45_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="576.77,582.52 584.56,588.13" outlineShape="577.93,580.90 585.73,586.50 583.39,589.75 575.60,584.14 574.16,582.60 574.30,582.66 575.25,582.78 576.17,582.52 577.07,581.89"/>
    </edge>
    <edge id=":45_c1" function="crossing" crossingEdges="-46 46">
        <lane id=":45_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="564.57,591.71 573.71,582.75" outlineShape="563.17,590.28 572.31,581.32 573.32,582.18 574.30,582.66 575.25,582.78 576.17,582.52 576.30,582.43 575.11,584.18 565.97,593.14 565.62,593.48 565.51,593.25 564.53,591.81"/>
    </edge>
    <edge id=":45_c2" function="crossing" crossingEdges="141 -141">
        <lane id=":45_c2_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="574.67,601.94 566.85,596.38" outlineShape="573.51,603.57 565.69,598.01 566.21,596.97 566.35,595.82 566.12,594.58 565.51,593.25 565.16,592.73 575.83,600.31 573.60,603.63 575.15,604.73 587.35,587.67 585.73,586.50 583.39,589.75 575.83,600.31"/>
    </edge>
    <edge id=":45_w0" function="walkingarea">
        <lane id=":45_w0_0" index="0" allow="pedestrian" speed="2.78" length="13.41" width="4.00" shape="575.83,600.31 573.51,603.57 575.15,604.73 587.35,587.67 585.73,586.50 583.39,589.75"/>
    </edge>
    <edge id=":45_w1" function="walkingarea">
        <lane id=":45_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.34" width="4.00" shape="577.93,580.90 576.31,579.73 573.74,579.92 572.31,581.32 573.32,582.18 574.30,582.66 575.25,582.78 576.17,582.52 577.07,581.89"/>
    </edge>
    <edge id=":45_w2" function="walkingarea">
        <lane id=":45_w2_0" index="0" allow="pedestrian" speed="2.78" length="4.87" width="4.00" shape="563.17,590.28 561.74,591.68 564.06,596.85 565.69,598.01 566.21,596.97 566.35,595.82 566.12,594.58 565.51,593.25 564.53,591.81"/>
    </edge>
    <edge id=":47_0" function="internal">
        <lane id=":47_0_0" index="0" disallow="pedestrian" speed="11.92" length="13.13" shape="397.80,589.16 395.68,591.79 394.95,594.07 394.93,596.66 394.93,600.24"/>
        <lane id=":47_0_1" index="1" disallow="pedestrian" speed="13.01" length="13.13" shape="395.55,586.89 392.95,590.02 391.95,592.72 391.80,595.80 391.74,600.07"/>
    </edge>
    <edge id=":47_2" function="internal">
        <lane id=":47_2_0" index="0" disallow="pedestrian" speed="11.85" length="3.11" shape="395.55,586.89 393.20,588.70 393.07,588.76"/>
    </edge>
    <edge id=":47_7" function="internal">
        <lane id=":47_7_0" index="0" disallow="pedestrian" speed="11.85" length="10.21" shape="393.07,588.76 390.35,589.97 387.02,590.70 383.20,590.88"/>
    </edge>
    <edge id=":47_3" function="internal">
        <lane id=":47_3_0" index="0" disallow="pedestrian" speed="10.69" length="10.77" shape="383.27,587.68 386.44,587.54 389.17,586.99 391.45,586.01 393.30,584.61"/>
    </edge>
    <edge id=":47_4" function="internal">
        <lane id=":47_4_0" index="0" disallow="pedestrian" speed="8.64" length="17.12" shape="383.27,587.68 387.21,588.53 389.94,590.88 391.45,594.72 391.74,600.07"/>
    </edge>
    <edge id=":47_5" function="internal">
        <lane id=":47_5_0" index="0" disallow="pedestrian" speed="6.47" length="4.85" shape="388.54,599.91 388.31,597.40 387.34,595.60 387.10,595.44"/>
    </edge>
    <edge id=":47_6" function="internal">
        <lane id=":47_6_0" index="0" disallow="pedestrian" speed="13.89" length="16.69" shape="388.54,599.91 388.66,594.93 388.94,591.37 390.21,588.25 393.30,584.61"/>
    </edge>
    <edge id=":47_8" function="internal">
        <lane id=":47_8_0" index="0" disallow="pedestrian" speed="6.47" length="4.29" shape="387.10,595.44 385.61,594.49 383.13,594.08"/>
    </edge>
    <edge id=":47_c0" function="crossing" crossingEdges="-48 48">
        <lane id=":47_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="390.76,584.88 397.50,591.71" outlineShape="392.18,583.47 398.93,590.30 399.00,590.37 397.49,591.94 396.74,593.36 396.67,593.70 388.56,585.50 389.96,584.98 391.16,584.30"/>
    </edge>
    <edge id=":47_c1" function="crossing" crossingEdges="776 -776">
        <lane id=":47_c1_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="385.09,595.72 385.30,586.12" outlineShape="383.09,595.68 383.30,586.08 385.24,586.04 387.00,585.85 387.31,585.78 387.30,586.17 387.09,595.76 386.69,597.86 386.61,597.56 386.09,596.76 385.33,596.18 384.33,595.82"/>
    </edge>
    <edge id=":47_c2" function="crossing" crossingEdges="778 -778">
        <lane id=":47_c2_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="396.63,598.33 387.05,597.83" outlineShape="396.53,600.32 386.94,599.82 386.89,598.58 386.61,597.56 386.09,596.76 385.33,596.18 385.03,596.07 387.15,595.83 396.74,596.33 396.46,596.31 396.55,598.05"/>
    </edge>
    <edge id=":47_w0" function="walkingarea">
        <lane id=":47_w0_0" index="0" allow="pedestrian" speed="2.78" length="6.22" width="4.00" shape="396.53,600.32 398.53,600.43 400.33,591.72 398.93,590.30 397.49,591.94 396.74,593.36 396.45,594.74 396.46,596.24 396.55,598.05"/>
    </edge>
    <edge id=":47_w1" function="walkingarea">
        <lane id=":47_w1_0" index="0" allow="pedestrian" speed="2.78" length="5.50" width="4.00" shape="392.18,583.47 390.77,582.05 383.34,584.08 383.30,586.08 385.24,586.04 387.00,585.85 388.57,585.49 389.96,584.98 391.16,584.30"/>
    </edge>
    <edge id=":47_w2" function="walkingarea">
        <lane id=":47_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.31" width="4.00" shape="383.09,595.68 383.05,597.68 384.95,599.72 386.94,599.82 386.89,598.58 386.61,597.56 386.09,596.76 385.33,596.18 384.33,595.82"/>
    </edge>
    <edge id=":470_0" function="internal">
        <lane id=":470_0_0" index="0" disallow="pedestrian" speed="6.98" length="6.39" shape="661.09,760.39 658.62,760.68 656.78,761.93 655.97,763.40"/>
    </edge>
    <edge id=":470_1" function="internal">
        <lane id=":470_1_0" index="0" disallow="pedestrian" speed="13.89" length="22.75" shape="661.09,760.39 654.18,759.73 649.18,759.35 644.54,759.83 638.73,761.78"/>
    </edge>
    <edge id=":470_2" function="internal">
        <lane id=":470_2_0" index="0" disallow="pedestrian" speed="8.35" length="5.82" shape="661.31,757.20 656.13,756.23 655.66,755.95"/>
    </edge>
    <edge id=":470_14" function="internal">
        <lane id=":470_14_0" index="0" disallow="pedestrian" speed="6.98" length="4.10" shape="655.97,763.40 655.56,764.15 654.97,767.33"/>
    </edge>
    <edge id=":470_15" function="internal">
        <lane id=":470_15_0" index="0" disallow="pedestrian" speed="8.35" length="11.24" shape="655.66,755.95 652.69,754.18 651.01,751.04 651.08,746.82"/>
    </edge>
    <edge id=":470_3" function="internal">
        <lane id=":470_3_0" index="0" disallow="pedestrian" speed="6.94" length="7.39" shape="654.22,747.44 654.23,750.09 655.46,752.07 657.58,753.21"/>
    </edge>
    <edge id=":470_4" function="internal">
        <lane id=":470_4_0" index="0" disallow="pedestrian" speed="13.89" length="19.92" shape="654.22,747.44 653.62,753.27 654.15,757.33 654.90,761.41 654.97,767.33"/>
        <lane id=":470_4_1" index="1" disallow="pedestrian" speed="13.89" length="19.92" shape="654.22,747.44 653.13,753.22 652.56,757.20 652.21,761.22 651.78,767.09"/>
    </edge>
    <edge id=":470_6" function="internal">
        <lane id=":470_6_0" index="0" disallow="pedestrian" speed="13.12" length="3.87" shape="654.22,747.44 652.81,751.04"/>
    </edge>
    <edge id=":470_16" function="internal">
        <lane id=":470_16_0" index="0" disallow="pedestrian" speed="6.94" length="4.05" shape="657.58,753.21 657.89,753.37 661.54,754.00"/>
    </edge>
    <edge id=":470_17" function="internal">
        <lane id=":470_17_0" index="0" disallow="pedestrian" speed="13.12" length="18.04" shape="652.81,751.04 652.61,751.56 649.49,755.32 644.87,758.72 638.73,761.78"/>
    </edge>
    <edge id=":470_7" function="internal">
        <lane id=":470_7_0" index="0" disallow="pedestrian" speed="11.15" length="11.38" shape="636.27,755.87 640.98,753.60 644.50,751.23 645.80,749.85"/>
    </edge>
    <edge id=":470_8" function="internal">
        <lane id=":470_8_0" index="0" disallow="pedestrian" speed="13.89" length="25.75" shape="636.27,755.87 643.74,753.42 649.55,752.85 655.02,753.32 661.54,754.00"/>
    </edge>
    <edge id=":470_9" function="internal">
        <lane id=":470_9_0" index="0" disallow="pedestrian" speed="8.48" length="8.26" shape="637.50,758.82 644.17,756.93 645.48,757.14"/>
    </edge>
    <edge id=":470_18" function="internal">
        <lane id=":470_18_0" index="0" disallow="pedestrian" speed="11.15" length="4.29" shape="645.80,749.85 646.82,748.76 647.94,746.19"/>
    </edge>
    <edge id=":470_19" function="internal">
        <lane id=":470_19_0" index="0" disallow="pedestrian" speed="8.48" length="13.61" shape="645.48,757.14 648.77,757.68 651.31,761.06 651.78,767.09"/>
    </edge>
    <edge id=":470_10" function="internal">
        <lane id=":470_10_0" index="0" disallow="pedestrian" speed="6.18" length="6.73" shape="645.40,766.60 645.20,763.35 644.03,761.47 642.81,761.17"/>
    </edge>
    <edge id=":470_11" function="internal">
        <lane id=":470_11_0" index="0" disallow="pedestrian" speed="13.89" length="20.39" shape="645.40,766.60 645.84,760.50 646.21,756.33 646.81,752.20 647.94,746.19"/>
        <lane id=":470_11_1" index="1" disallow="pedestrian" speed="13.89" length="20.39" shape="648.59,766.84 649.03,760.86 649.39,756.77 649.97,752.71 651.08,746.82"/>
    </edge>
    <edge id=":470_13" function="internal">
        <lane id=":470_13_0" index="0" disallow="pedestrian" speed="9.59" length="5.58" shape="648.59,766.84 649.70,761.37"/>
    </edge>
    <edge id=":470_20" function="internal">
        <lane id=":470_20_0" index="0" disallow="pedestrian" speed="6.18" length="4.22" shape="642.81,761.17 641.87,760.94 638.73,761.78"/>
    </edge>
    <edge id=":470_21" function="internal">
        <lane id=":470_21_0" index="0" disallow="pedestrian" speed="9.59" length="15.15" shape="649.70,761.37 649.79,760.91 652.35,756.80 656.26,754.49 661.54,754.00"/>
    </edge>
    <edge id=":470_c0" function="crossing" crossingEdges="-766 766">
        <lane id=":470_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="659.65,752.27 658.99,761.84" outlineShape="661.65,752.41 660.98,761.98 659.75,762.06 658.72,762.47 657.89,763.21 657.41,764.03 656.99,761.71 657.66,752.13 657.70,751.50 658.02,751.68 659.63,752.15"/>
    </edge>
    <edge id=":470_c1" function="crossing" crossingEdges="-471 471">
        <lane id=":470_c1_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="645.98,747.84 655.40,749.71" outlineShape="646.37,745.88 655.79,747.75 655.72,749.04 656.07,750.13 656.84,751.01 657.39,751.32 655.01,751.68 645.59,749.81 644.03,749.50 644.79,748.79 645.83,747.34"/>
    </edge>
    <edge id=":470_c2" function="crossing" crossingEdges="-609 609">
        <lane id=":470_c2_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="641.19,762.48 637.50,753.62" outlineShape="639.34,763.25 635.65,754.39 635.61,754.30 635.65,754.39 638.68,753.01 639.27,752.69 639.34,752.85 643.04,761.71 643.48,763.78 642.89,763.04 642.00,762.71 640.82,762.78"/>
    </edge>
    <edge id=":470_c3" function="crossing" crossingEdges="1330 -1330">
        <lane id=":470_c3_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="656.72,765.46 643.95,764.48" outlineShape="656.56,767.46 643.80,766.48 643.79,764.93 643.48,763.78 642.89,763.04 642.00,762.71 644.11,762.49 656.87,763.47 657.70,763.53 657.25,764.29 656.81,765.71"/>
    </edge>
    <edge id=":470_w0" function="walkingarea">
        <lane id=":470_w0_0" index="0" allow="pedestrian" speed="2.78" length="4.19" width="4.00" shape="656.56,767.46 658.56,767.61 660.84,763.98 660.98,761.98 659.75,762.06 658.72,762.47 657.89,763.21 657.25,764.29 656.81,765.71"/>
    </edge>
    <edge id=":470_w1" function="walkingarea">
        <lane id=":470_w1_0" index="0" allow="pedestrian" speed="2.78" length="4.54" width="4.00" shape="661.65,752.41 661.79,750.41 657.75,748.14 655.79,747.75 655.72,749.04 656.07,750.13 656.84,751.01 658.02,751.68 659.63,752.15"/>
    </edge>
    <edge id=":470_w2" function="walkingarea">
        <lane id=":470_w2_0" index="0" allow="pedestrian" speed="2.78" length="8.47" width="4.00" shape="646.37,745.88 644.41,745.49 634.88,752.55 635.65,754.39 638.68,753.01 641.22,751.62 643.25,750.21 644.79,748.79 645.83,747.34"/>
    </edge>
    <edge id=":470_w3" function="walkingarea">
        <lane id=":470_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.36" width="4.00" shape="639.34,763.25 640.11,765.10 641.81,766.32 643.80,766.48 643.79,764.93 643.48,763.78 642.89,763.04 642.00,762.71 640.82,762.78"/>
    </edge>
    <edge id=":472_0" function="internal">
        <lane id=":472_0_0" index="0" disallow="pedestrian" speed="6.06" length="2.53" shape="727.13,640.74 726.39,640.71 725.87,640.79 725.40,641.01 724.79,641.43"/>
    </edge>
    <edge id=":472_1" function="internal">
        <lane id=":472_1_0" index="0" disallow="pedestrian" speed="8.09" length="4.78" shape="722.89,638.85 724.04,638.05 724.94,637.63 725.91,637.50 727.32,637.54"/>
    </edge>
    <edge id=":472_c0" function="crossing" crossingEdges="-490 490">
        <lane id=":472_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="725.41,635.83 725.04,642.22" outlineShape="727.41,635.95 727.04,642.33 725.73,642.72 726.92,644.33 727.03,642.43 723.04,642.10 723.42,635.71 723.37,636.59 723.75,636.36 724.47,636.06 725.24,635.92 726.18,635.89"/>
    </edge>
    <edge id=":472_w0" function="walkingarea">
        <lane id=":472_w0_0" index="0" allow="pedestrian" speed="2.78" length="1.58" width="4.00" shape="725.73,642.72 726.92,644.33 727.04,642.33 726.74,642.32 726.52,642.33 726.34,642.36 726.16,642.43 725.97,642.55"/>
    </edge>
    <edge id=":472_w1" function="walkingarea">
        <lane id=":472_w1_0" index="0" allow="pedestrian" speed="2.78" length="4.26" width="4.00" shape="727.41,635.95 727.53,633.95 726.00,633.88 724.84,633.91 723.89,634.09 722.99,634.46 722.00,635.06 720.76,635.95 721.94,637.56 722.95,636.85 723.75,636.36 724.47,636.06 725.24,635.92 726.18,635.89"/>
    </edge>
    <edge id=":478_w0" function="walkingarea">
        <lane id=":478_w0_0" index="0" allow="pedestrian" speed="2.78" length="11.60" width="2.00" shape="301.12,246.62 302.45,245.12 293.42,255.29 294.75,253.80"/>
    </edge>
    <edge id=":480_0" function="internal">
        <lane id=":480_0_0" index="0" disallow="pedestrian" speed="6.97" length="5.90" shape="253.55,398.92 252.39,395.92 250.80,393.97 250.65,393.90"/>
    </edge>
    <edge id=":480_1" function="internal">
        <lane id=":480_1_0" index="0" disallow="pedestrian" speed="11.03" length="15.55" shape="253.55,398.92 253.02,394.26 254.02,389.88 256.54,385.77 257.66,384.71"/>
    </edge>
    <edge id=":480_6" function="internal">
        <lane id=":480_6_0" index="0" disallow="pedestrian" speed="6.97" length="4.48" shape="250.65,393.90 248.79,393.06 246.35,393.20"/>
    </edge>
    <edge id=":480_7" function="internal">
        <lane id=":480_7_0" index="0" disallow="pedestrian" speed="11.03" length="4.02" shape="257.66,384.71 260.58,381.95"/>
    </edge>
    <edge id=":480_2" function="internal">
        <lane id=":480_2_0" index="0" disallow="pedestrian" speed="9.44" length="9.41" shape="264.48,387.03 260.63,390.30 258.04,393.23 257.83,393.63"/>
    </edge>
    <edge id=":480_3" function="internal">
        <lane id=":480_3_0" index="0" disallow="pedestrian" speed="13.89" length="18.61" shape="262.53,384.49 258.18,387.89 255.05,390.10 251.62,391.68 246.35,393.20"/>
    </edge>
    <edge id=":480_8" function="internal">
        <lane id=":480_8_0" index="0" disallow="pedestrian" speed="9.44" length="4.74" shape="257.83,393.63 256.71,395.83 256.64,398.09"/>
    </edge>
    <edge id=":480_4" function="internal">
        <lane id=":480_4_0" index="0" disallow="pedestrian" speed="13.89" length="16.83" shape="244.80,386.99 249.73,386.06 253.24,385.61 256.47,384.58 260.58,381.95"/>
    </edge>
    <edge id=":480_5" function="internal">
        <lane id=":480_5_0" index="0" disallow="pedestrian" speed="8.38" length="3.50" shape="245.58,390.09 249.07,389.83"/>
    </edge>
    <edge id=":480_9" function="internal">
        <lane id=":480_9_0" index="0" disallow="pedestrian" speed="8.38" length="11.96" shape="249.07,389.83 249.40,389.81 252.52,391.05 254.93,393.81 256.64,398.09"/>
    </edge>
    <edge id=":480_c0" function="crossing" crossingEdges="619 -619">
        <lane id=":480_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="257.67,395.74 251.49,397.41" outlineShape="258.19,397.67 252.01,399.34 251.45,397.67 250.76,396.37 250.17,395.69 260.27,392.97 259.58,393.75 258.62,395.23 258.15,396.54"/>
    </edge>
    <edge id=":480_c1" function="crossing" crossingEdges="-481 481">
        <lane id=":480_c1_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="258.02,381.90 263.86,389.51" outlineShape="259.61,380.68 265.45,388.30 262.99,390.29 262.38,390.86 256.24,382.86 256.83,382.58"/>
    </edge>
    <edge id=":480_c2" function="crossing" crossingEdges="623 -623">
        <lane id=":480_c2_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="248.68,394.26 246.35,384.95" outlineShape="246.74,394.75 244.41,385.44 247.78,384.75 248.35,384.68 248.29,384.47 250.62,393.78 250.59,396.17 249.94,395.42 249.00,394.84 247.94,394.61"/>
    </edge>
    <edge id=":480_w0" function="walkingarea">
        <lane id=":480_w0_0" index="0" allow="pedestrian" speed="2.78" length="4.16" width="4.00" shape="246.74,394.75 247.23,396.69 250.07,399.86 252.01,399.34 251.45,397.67 250.76,396.37 249.94,395.42 249.00,394.84 247.94,394.61"/>
    </edge>
    <edge id=":480_w1" function="walkingarea">
        <lane id=":480_w1_0" index="0" allow="pedestrian" speed="2.78" length="7.33" width="4.00" shape="258.19,397.67 260.12,397.15 266.67,389.88 265.45,388.30 262.99,390.29 261.04,392.10 259.58,393.75 258.62,395.23 258.15,396.54"/>
    </edge>
    <edge id=":480_w2" function="walkingarea">
        <lane id=":480_w2_0" index="0" allow="pedestrian" speed="2.78" length="9.96" width="4.00" shape="259.61,380.68 258.39,379.09 243.93,383.50 244.41,385.44 247.78,384.75 250.38,384.42 252.54,384.15 254.58,383.64 256.83,382.58"/>
    </edge>
    <edge id=":488_0" function="internal">
        <lane id=":488_0_0" index="0" disallow="pedestrian" speed="6.66" length="2.75" shape="408.69,202.87 408.26,203.22 408.00,203.51 407.80,203.85 407.59,204.37"/>
        <lane id=":488_0_1" index="1" disallow="pedestrian" speed="8.94" length="2.75" shape="406.70,200.37 405.88,201.04 405.38,201.58 405.01,202.22 404.61,203.20"/>
    </edge>
    <edge id=":488_2" function="internal">
        <lane id=":488_2_0" index="0" disallow="pedestrian" speed="12.29" length="6.13" shape="398.65,200.86 399.43,198.96 400.14,197.72 401.12,196.68 402.70,195.37"/>
        <lane id=":488_2_1" index="1" disallow="pedestrian" speed="10.74" length="6.13" shape="401.63,202.03 402.22,200.59 402.76,199.65 403.50,198.86 404.70,197.87"/>
    </edge>
    <edge id=":488_c0" function="crossing" crossingEdges="625 -625">
        <lane id=":488_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="400.14,195.36 408.13,205.36" outlineShape="401.70,194.12 409.69,204.12 409.08,204.95 410.94,205.68 409.69,204.12 406.57,206.61 398.58,196.61 398.77,196.86 398.83,196.76 399.51,195.98 400.43,195.15"/>
    </edge>
    <edge id=":488_w0" function="walkingarea">
        <lane id=":488_w0_0" index="0" allow="pedestrian" speed="2.78" length="1.54" width="4.00" shape="409.08,204.95 410.94,205.68 409.69,204.12 409.52,204.26 409.40,204.37 409.30,204.47 409.23,204.59 409.16,204.74"/>
    </edge>
    <edge id=":488_w1" function="walkingarea">
        <lane id=":488_w1_0" index="0" allow="pedestrian" speed="2.78" length="5.47" width="4.00" shape="401.70,194.12 400.46,192.55 399.00,193.73 397.96,194.67 397.20,195.55 396.59,196.54 396.00,197.81 395.30,199.55 397.16,200.28 397.77,198.75 398.29,197.63 398.83,196.76 399.51,195.98 400.43,195.15"/>
    </edge>
    <edge id=":491_0" function="internal">
        <lane id=":491_0_0" index="0" disallow="pedestrian" speed="7.16" length="6.11" shape="860.74,779.72 858.37,779.84 856.43,780.89 855.51,782.11"/>
    </edge>
    <edge id=":491_1" function="internal">
        <lane id=":491_1_0" index="0" disallow="pedestrian" speed="13.89" length="17.87" shape="860.74,779.72 843.05,777.62"/>
        <lane id=":491_1_1" index="1" disallow="pedestrian" speed="13.89" length="17.87" shape="861.18,776.55 843.39,774.44"/>
    </edge>
    <edge id=":491_3" function="internal">
        <lane id=":491_3_0" index="0" disallow="pedestrian" speed="9.89" length="3.52" shape="861.18,776.55 857.83,775.48"/>
    </edge>
    <edge id=":491_13" function="internal">
        <lane id=":491_13_0" index="0" disallow="pedestrian" speed="7.16" length="4.09" shape="855.51,782.11 854.92,782.88 853.84,785.82"/>
    </edge>
    <edge id=":491_14" function="internal">
        <lane id=":491_14_0" index="0" disallow="pedestrian" speed="9.89" length="12.33" shape="857.83,775.48 855.08,773.25 852.93,769.87 851.38,765.34"/>
    </edge>
    <edge id=":491_4" function="internal">
        <lane id=":491_4_0" index="0" disallow="pedestrian" speed="8.68" length="7.67" shape="854.49,764.58 855.68,768.17 857.26,770.83 857.86,771.35"/>
    </edge>
    <edge id=":491_5" function="internal">
        <lane id=":491_5_0" index="0" disallow="pedestrian" speed="13.89" length="21.59" shape="854.49,764.58 855.74,770.64 855.98,775.21 855.32,779.78 853.84,785.82"/>
    </edge>
    <edge id=":491_6" function="internal">
        <lane id=":491_6_0" index="0" disallow="pedestrian" speed="8.14" length="5.36" shape="854.49,764.58 854.84,769.46 854.62,769.88"/>
    </edge>
    <edge id=":491_15" function="internal">
        <lane id=":491_15_0" index="0" disallow="pedestrian" speed="8.68" length="4.35" shape="857.86,771.35 859.24,772.57 861.62,773.38"/>
    </edge>
    <edge id=":491_16" function="internal">
        <lane id=":491_16_0" index="0" disallow="pedestrian" speed="8.14" length="13.28" shape="854.62,769.88 853.10,772.73 849.29,774.39 843.39,774.44"/>
    </edge>
    <edge id=":491_7" function="internal">
        <lane id=":491_7_0" index="0" disallow="pedestrian" speed="6.66" length="7.54" shape="843.74,771.26 847.72,771.27 850.32,770.29 850.73,769.62"/>
    </edge>
    <edge id=":491_8" function="internal">
        <lane id=":491_8_0" index="0" disallow="pedestrian" speed="13.89" length="18.00" shape="843.74,771.26 861.62,773.38"/>
    </edge>
    <edge id=":491_9" function="internal">
        <lane id=":491_9_0" index="0" disallow="pedestrian" speed="9.15" length="5.32" shape="843.74,771.26 848.89,772.58"/>
    </edge>
    <edge id=":491_17" function="internal">
        <lane id=":491_17_0" index="0" disallow="pedestrian" speed="6.66" length="4.51" shape="850.73,769.62 851.54,768.31 851.38,765.34"/>
    </edge>
    <edge id=":491_18" function="internal">
        <lane id=":491_18_0" index="0" disallow="pedestrian" speed="9.15" length="15.61" shape="848.89,772.58 849.41,772.72 852.98,775.63 854.46,780.00 853.84,785.82"/>
    </edge>
    <edge id=":491_10" function="internal">
        <lane id=":491_10_0" index="0" disallow="pedestrian" speed="6.36" length="5.23" shape="847.64,784.24 847.92,781.59 847.25,779.61 846.89,779.31"/>
    </edge>
    <edge id=":491_11" function="internal">
        <lane id=":491_11_0" index="0" disallow="pedestrian" speed="13.89" length="19.71" shape="847.64,784.24 849.55,778.66 851.26,774.80 852.10,770.93 851.38,765.34"/>
    </edge>
    <edge id=":491_12" function="internal">
        <lane id=":491_12_0" index="0" disallow="pedestrian" speed="9.21" length="6.24" shape="850.74,785.03 852.63,779.54 852.87,779.17"/>
    </edge>
    <edge id=":491_19" function="internal">
        <lane id=":491_19_0" index="0" disallow="pedestrian" speed="6.36" length="4.29" shape="846.89,779.31 845.62,778.28 843.05,777.62"/>
    </edge>
    <edge id=":491_20" function="internal">
        <lane id=":491_20_0" index="0" disallow="pedestrian" speed="9.21" length="11.25" shape="852.87,779.17 855.08,775.77 858.07,773.72 861.62,773.38"/>
    </edge>
    <edge id=":491_c0" function="crossing" crossingEdges="644 -644">
        <lane id=":491_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="859.85,771.53 858.54,781.04" outlineShape="861.84,771.80 860.51,781.41 859.34,781.30 858.29,781.62 857.37,782.28 856.58,783.26 856.08,784.25 858.14,769.29 858.35,769.62 859.38,770.70 860.54,771.43"/>
    </edge>
    <edge id=":491_c1" function="crossing" crossingEdges="-492 492">
        <lane id=":491_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="850.30,767.66 856.52,766.15" outlineShape="849.83,765.72 856.04,764.20 856.68,766.37 857.38,768.00 856.99,768.09 850.78,769.61 848.49,769.25 848.92,769.06 849.68,768.25 849.98,767.14"/>
    </edge>
    <edge id=":491_c2" function="crossing" crossingEdges="694 -694">
        <lane id=":491_c2_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="844.86,779.43 845.90,769.88" outlineShape="842.87,779.21 843.91,769.67 846.04,769.77 847.71,769.57 847.96,769.47 847.89,770.10 846.85,779.64 846.22,781.67 846.20,781.48 845.82,780.60 845.13,779.93 844.15,779.47"/>
    </edge>
    <edge id=":491_c3" function="crossing" crossingEdges="630 -630">
        <lane id=":491_c3_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="855.89,784.27 846.58,781.91" outlineShape="855.49,786.24 845.99,783.82 846.30,782.56 846.20,781.48 845.82,780.60 845.13,779.93 844.96,779.85 847.08,779.97 856.38,782.33 857.16,782.53 856.58,783.26 855.92,784.57"/>
    </edge>
    <edge id=":491_w0" function="walkingarea">
        <lane id=":491_w0_0" index="0" allow="pedestrian" speed="2.78" length="4.20" width="4.00" shape="855.40,786.21 857.33,786.70 860.25,783.29 860.53,781.31 859.34,781.30 858.29,781.62 857.37,782.28 856.58,783.26 855.92,784.57"/>
    </edge>
    <edge id=":491_w1" function="walkingarea">
        <lane id=":491_w1_0" index="0" allow="pedestrian" speed="2.78" length="5.75" width="4.00" shape="861.84,771.80 862.11,769.82 857.99,763.73 856.04,764.20 856.68,766.37 857.45,768.17 858.35,769.62 859.38,770.70 860.54,771.43"/>
    </edge>
    <edge id=":491_w2" function="walkingarea">
        <lane id=":491_w2_0" index="0" allow="pedestrian" speed="2.78" length="4.37" width="4.00" shape="849.83,765.72 847.88,766.20 844.13,767.68 843.91,769.67 846.04,769.77 847.71,769.57 848.92,769.06 849.68,768.25 849.98,767.14"/>
    </edge>
    <edge id=":491_w3" function="walkingarea">
        <lane id=":491_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.33" width="4.00" shape="842.87,779.21 842.66,781.20 844.15,783.35 846.09,783.85 846.30,782.56 846.20,781.48 845.82,780.60 845.13,779.93 844.15,779.47"/>
    </edge>
    <edge id=":503_0" function="internal">
        <lane id=":503_0_0" index="0" disallow="pedestrian" speed="7.28" length="8.29" shape="905.93,632.62 904.89,629.40 903.03,627.40 900.95,626.78"/>
    </edge>
    <edge id=":503_1" function="internal">
        <lane id=":503_1_0" index="0" disallow="pedestrian" speed="13.89" length="21.60" shape="905.93,632.62 904.46,626.73 902.70,622.57 900.98,618.25 899.62,611.86"/>
        <lane id=":503_1_1" index="1" disallow="pedestrian" speed="13.89" length="21.60" shape="905.93,632.62 902.79,611.43"/>
    </edge>
    <edge id=":503_3" function="internal">
        <lane id=":503_3_0" index="0" disallow="pedestrian" speed="9.73" length="5.11" shape="905.93,632.62 905.78,627.71 905.84,627.52"/>
    </edge>
    <edge id=":503_14" function="internal">
        <lane id=":503_14_0" index="0" disallow="pedestrian" speed="7.28" length="4.12" shape="900.95,626.78 900.36,626.60 896.88,627.03"/>
    </edge>
    <edge id=":503_15" function="internal">
        <lane id=":503_15_0" index="0" disallow="pedestrian" speed="9.73" length="13.11" shape="905.84,627.52 907.08,623.66 909.86,620.48 914.09,618.15"/>
    </edge>
    <edge id=":503_4" function="internal">
        <lane id=":503_4_0" index="0" disallow="pedestrian" speed="7.89" length="7.07" shape="916.37,624.14 912.88,625.79 910.50,627.67 910.41,627.82"/>
    </edge>
    <edge id=":503_5" function="internal">
        <lane id=":503_5_0" index="0" disallow="pedestrian" speed="13.89" length="19.81" shape="916.37,624.14 910.78,625.71 906.74,625.95 902.65,626.01 896.88,627.03"/>
    </edge>
    <edge id=":503_6" function="internal">
        <lane id=":503_6_0" index="0" disallow="pedestrian" speed="8.51" length="4.17" shape="915.23,621.14 911.13,621.93"/>
    </edge>
    <edge id=":503_16" function="internal">
        <lane id=":503_16_0" index="0" disallow="pedestrian" speed="7.89" length="4.60" shape="910.41,627.82 909.24,629.77 909.09,632.10"/>
    </edge>
    <edge id=":503_17" function="internal">
        <lane id=":503_17_0" index="0" disallow="pedestrian" speed="8.51" length="14.87" shape="911.13,621.93 910.48,622.05 906.82,620.74 904.26,617.20 902.79,611.43"/>
    </edge>
    <edge id=":503_7" function="internal">
        <lane id=":503_7_0" index="0" disallow="pedestrian" speed="6.29" length="5.58" shape="905.97,611.01 906.73,613.70 908.15,615.29 908.77,615.44"/>
    </edge>
    <edge id=":503_8" function="internal">
        <lane id=":503_8_0" index="0" disallow="pedestrian" speed="13.89" length="21.32" shape="905.97,611.01 909.09,632.10"/>
    </edge>
    <edge id=":503_9" function="internal">
        <lane id=":503_9_0" index="0" disallow="pedestrian" speed="9.97" length="5.39" shape="905.97,611.01 906.05,616.40"/>
    </edge>
    <edge id=":503_18" function="internal">
        <lane id=":503_18_0" index="0" disallow="pedestrian" speed="6.29" length="4.28" shape="908.77,615.44 910.22,615.78 912.95,615.16"/>
    </edge>
    <edge id=":503_19" function="internal">
        <lane id=":503_19_0" index="0" disallow="pedestrian" speed="9.97" length="15.05" shape="906.05,616.40 906.06,616.94 904.57,621.59 901.51,624.95 896.88,627.03"/>
    </edge>
    <edge id=":503_10" function="internal">
        <lane id=":503_10_0" index="0" disallow="pedestrian" speed="8.23" length="9.63" shape="896.06,623.93 898.16,622.68 899.45,620.25 899.94,616.64 899.89,615.86"/>
    </edge>
    <edge id=":503_11" function="internal">
        <lane id=":503_11_0" index="0" disallow="pedestrian" speed="13.89" length="19.04" shape="896.06,623.93 901.33,622.01 904.62,619.91 907.85,617.62 912.95,615.16"/>
        <lane id=":503_11_1" index="1" disallow="pedestrian" speed="13.89" length="19.04" shape="896.06,623.93 901.49,622.48 905.19,621.40 908.83,620.14 914.09,618.15"/>
    </edge>
    <edge id=":503_13" function="internal">
        <lane id=":503_13_0" index="0" disallow="pedestrian" speed="8.64" length="5.78" shape="896.06,623.93 901.07,623.33 901.77,623.55"/>
    </edge>
    <edge id=":503_20" function="internal">
        <lane id=":503_20_0" index="0" disallow="pedestrian" speed="8.23" length="4.01" shape="899.89,615.86 899.62,611.86"/>
    </edge>
    <edge id=":503_21" function="internal">
        <lane id=":503_21_0" index="0" disallow="pedestrian" speed="8.64" length="12.15" shape="901.77,623.55 904.91,624.49 907.58,627.42 909.09,632.10"/>
    </edge>
    <edge id=":503_c0" function="crossing" crossingEdges="703 -703">
        <lane id=":503_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="910.34,629.86 904.02,630.91" outlineShape="910.67,631.84 904.35,632.88 903.88,631.12 903.13,629.77 902.43,629.15 913.49,627.31 913.19,627.48 911.94,628.49 911.10,629.55 910.67,630.67"/>
    </edge>
    <edge id=":503_c1" function="crossing" crossingEdges="711 -711">
        <lane id=":503_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="910.51,614.38 915.07,626.34" outlineShape="912.38,613.67 916.94,625.63 914.86,626.53 913.33,627.40 913.20,627.05 908.64,615.09 908.31,613.03 909.06,613.76 909.96,614.07 911.07,614.04"/>
    </edge>
    <edge id=":503_c2" function="crossing" crossingEdges="695 -695">
        <lane id=":503_c2_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="898.30,614.05 907.82,612.78" outlineShape="898.04,612.07 907.55,610.80 907.65,610.78 907.55,610.80 907.85,612.12 908.35,613.11 909.06,613.76 909.96,614.07 908.08,614.76 898.57,616.03 898.32,616.06 898.32,614.95"/>
    </edge>
    <edge id=":503_c3" function="crossing" crossingEdges="-504 504">
        <lane id=":503_c3_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="899.22,628.06 897.58,621.88" outlineShape="897.29,628.57 895.65,622.39 896.73,621.83 897.53,620.81 898.06,619.33 899.52,621.36 901.15,627.55 901.43,628.59 900.78,628.34 899.17,628.25"/>
    </edge>
    <edge id=":503_w0" function="walkingarea">
        <lane id=":503_w0_0" index="0" allow="pedestrian" speed="2.78" length="4.99" width="4.00" shape="897.29,628.57 897.80,630.51 902.38,633.21 904.35,632.88 903.88,631.12 903.13,629.77 902.09,628.85 900.78,628.34 899.17,628.25"/>
    </edge>
    <edge id=":503_w1" function="walkingarea">
        <lane id=":503_w1_0" index="0" allow="pedestrian" speed="2.78" length="5.34" width="4.00" shape="910.67,631.84 912.64,631.51 917.65,627.50 916.94,625.63 914.86,626.53 913.19,627.48 911.94,628.49 911.10,629.55 910.67,630.67"/>
    </edge>
    <edge id=":503_w2" function="walkingarea">
        <lane id=":503_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.35" width="4.00" shape="912.38,613.67 911.67,611.80 909.53,610.53 907.55,610.80 907.85,612.12 908.35,613.11 909.06,613.76 909.96,614.07 911.07,614.04"/>
    </edge>
    <edge id=":503_w3" function="walkingarea">
        <lane id=":503_w3_0" index="0" allow="pedestrian" speed="2.78" length="6.55" width="4.00" shape="898.04,612.07 896.05,612.33 895.14,620.45 895.65,622.39 896.73,621.83 897.53,620.81 898.06,619.33 898.33,617.37 898.32,614.95"/>
    </edge>
    <edge id=":6_0" function="internal">
        <lane id=":6_0_0" index="0" disallow="pedestrian" speed="13.89" length="18.83" shape="460.58,358.75 456.45,362.29 453.83,364.95 451.56,367.94 448.51,372.45"/>
        <lane id=":6_0_1" index="1" disallow="pedestrian" speed="13.89" length="18.83" shape="458.53,356.29 454.20,360.01 451.44,362.80 449.06,365.93 445.85,370.66"/>
    </edge>
    <edge id=":6_2" function="internal">
        <lane id=":6_2_0" index="0" disallow="pedestrian" speed="10.53" length="4.44" shape="458.53,356.29 454.74,358.61"/>
    </edge>
    <edge id=":6_7" function="internal">
        <lane id=":6_7_0" index="0" disallow="pedestrian" speed="10.53" length="14.86" shape="454.74,358.61 454.44,358.79 450.09,359.67 445.48,358.94 440.61,356.60"/>
    </edge>
    <edge id=":6_3" function="internal">
        <lane id=":6_3_0" index="0" disallow="pedestrian" speed="8.86" length="8.72" shape="444.03,351.19 448.14,353.46 451.59,354.65 451.96,354.67"/>
    </edge>
    <edge id=":6_4" function="internal">
        <lane id=":6_4_0" index="0" disallow="pedestrian" speed="9.23" length="15.64" shape="442.32,353.89 446.44,357.40 448.41,361.37 448.21,365.79 447.61,367.02"/>
    </edge>
    <edge id=":6_8" function="internal">
        <lane id=":6_8_0" index="0" disallow="pedestrian" speed="8.86" length="4.72" shape="451.96,354.67 454.37,354.78 456.47,353.83"/>
    </edge>
    <edge id=":6_9" function="internal">
        <lane id=":6_9_0" index="0" disallow="pedestrian" speed="9.23" length="4.04" shape="447.61,367.02 445.85,370.66"/>
    </edge>
    <edge id=":6_5" function="internal">
        <lane id=":6_5_0" index="0" disallow="pedestrian" speed="6.47" length="4.85" shape="440.54,367.09 441.64,364.82 441.73,362.77 441.61,362.52"/>
    </edge>
    <edge id=":6_6" function="internal">
        <lane id=":6_6_0" index="0" disallow="pedestrian" speed="13.89" length="20.18" shape="443.20,368.87 446.56,363.92 449.06,360.64 451.95,357.72 456.47,353.83"/>
    </edge>
    <edge id=":6_10" function="internal">
        <lane id=":6_10_0" index="0" disallow="pedestrian" speed="6.47" length="4.29" shape="441.61,362.52 440.82,360.93 438.91,359.31"/>
    </edge>
    <edge id=":6_c0" function="crossing" crossingEdges="-7 7">
        <lane id=":6_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="453.91,353.89 460.07,361.26" outlineShape="455.45,352.61 461.60,359.97 458.71,362.43 458.56,362.57 450.21,352.58 451.48,353.02 453.09,353.28 454.42,353.15"/>
    </edge>
    <edge id=":6_c1" function="crossing" crossingEdges="363 -363">
        <lane id=":6_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="439.74,361.73 446.57,350.90" outlineShape="438.05,360.66 444.88,349.83 444.93,349.75 444.88,349.83 447.37,351.30 448.38,351.78 448.26,351.97 441.43,362.79 440.01,364.39 440.10,364.08 440.06,363.13 439.71,362.24 439.04,361.41"/>
    </edge>
    <edge id=":6_c2" function="crossing" crossingEdges="128 -128">
        <lane id=":6_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="450.95,371.69 440.34,364.53" outlineShape="449.83,373.34 439.22,366.19 439.82,365.10 440.10,364.08 440.06,363.13 439.71,362.24 439.51,361.99 441.45,362.88 452.07,370.03 451.96,370.19"/>
    </edge>
    <edge id=":6_w0" function="walkingarea">
        <lane id=":6_w0_0" index="0" allow="pedestrian" speed="2.78" length="11.23" width="4.00" shape="449.83,373.34 451.49,374.46 462.89,361.51 461.60,359.97 458.71,362.43 456.62,364.34 455.02,366.03 453.58,367.86 451.96,370.19"/>
    </edge>
    <edge id=":6_w1" function="walkingarea">
        <lane id=":6_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.72" width="4.00" shape="455.45,352.61 454.17,351.07 445.95,348.14 444.88,349.83 447.37,351.30 449.57,352.36 451.48,353.02 453.09,353.28 454.42,353.15"/>
    </edge>
    <edge id=":6_w2" function="walkingarea">
        <lane id=":6_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.31" width="4.00" shape="438.05,360.66 436.98,362.35 437.56,365.08 439.22,366.19 439.82,365.10 440.10,364.08 440.06,363.13 439.71,362.24 439.04,361.41"/>
    </edge>
    <edge id=":618_0" function="internal">
        <lane id=":618_0_0" index="0" disallow="pedestrian" speed="13.89" length="20.94" shape="275.78,495.20 274.84,489.02 274.91,484.62 274.93,480.31 273.87,474.42"/>
    </edge>
    <edge id=":618_1" function="internal">
        <lane id=":618_1_0" index="0" disallow="pedestrian" speed="8.59" length="5.51" shape="278.89,494.47 278.23,489.00"/>
    </edge>
    <edge id=":618_6" function="internal">
        <lane id=":618_6_0" index="0" disallow="pedestrian" speed="8.59" length="12.13" shape="278.23,489.00 279.14,484.90 281.60,482.16 285.62,480.79"/>
    </edge>
    <edge id=":618_2" function="internal">
        <lane id=":618_2_0" index="0" disallow="pedestrian" speed="6.41" length="5.04" shape="286.53,487.12 284.04,487.85 282.46,489.20 282.34,489.55"/>
    </edge>
    <edge id=":618_3" function="internal">
        <lane id=":618_3_0" index="0" disallow="pedestrian" speed="9.16" length="13.17" shape="286.08,483.96 281.83,483.86 278.38,482.24 275.73,479.09 275.36,478.16"/>
    </edge>
    <edge id=":618_7" function="internal">
        <lane id=":618_7_0" index="0" disallow="pedestrian" speed="6.41" length="4.29" shape="282.34,489.55 281.79,491.16 282.01,493.74"/>
    </edge>
    <edge id=":618_8" function="internal">
        <lane id=":618_8_0" index="0" disallow="pedestrian" speed="9.16" length="4.03" shape="275.36,478.16 273.87,474.42"/>
    </edge>
    <edge id=":618_4" function="internal">
        <lane id=":618_4_0" index="0" disallow="pedestrian" speed="7.16" length="6.03" shape="276.96,473.59 277.98,475.72 279.69,477.10 281.11,477.48"/>
    </edge>
    <edge id=":618_5" function="internal">
        <lane id=":618_5_0" index="0" disallow="pedestrian" speed="13.89" length="20.77" shape="276.96,473.59 282.01,493.74"/>
    </edge>
    <edge id=":618_9" function="internal">
        <lane id=":618_9_0" index="0" disallow="pedestrian" speed="7.16" length="4.10" shape="281.11,477.48 282.08,477.74 285.17,477.62"/>
    </edge>
    <edge id=":618_c0" function="crossing" crossingEdges="730 -730">
        <lane id=":618_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="283.11,491.43 273.76,493.61" outlineShape="283.57,493.37 274.22,495.56 271.91,491.99 272.27,496.02 274.22,495.56 273.31,491.67 282.66,489.48 284.78,489.38 284.56,489.49 283.89,490.17 283.50,491.04 283.39,492.11"/>
    </edge>
    <edge id=":618_c1" function="crossing" crossingEdges="-719 719">
        <lane id=":618_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="282.96,476.32 284.78,488.99" outlineShape="284.94,476.04 286.76,488.71 285.52,489.00 284.56,489.49 283.89,490.17 283.50,491.04 283.47,491.29 282.80,489.27 280.98,476.60 280.87,475.79 281.80,476.07 283.25,476.17"/>
    </edge>
    <edge id=":618_c2" function="crossing" crossingEdges="-619 619">
        <lane id=":618_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="272.84,476.77 279.02,475.11" outlineShape="272.33,474.84 278.51,473.18 278.96,474.27 279.66,475.11 280.60,475.71 281.80,476.07 282.86,476.15 273.15,478.76"/>
    </edge>
    <edge id=":618_w0" function="walkingarea">
        <lane id=":618_w0_0" index="0" allow="pedestrian" speed="2.78" length="13.30" width="4.00" shape="272.33,474.84 270.39,475.36 272.27,496.02 274.22,495.56 273.44,491.21 273.28,487.92 273.40,485.17 273.49,482.43 273.24,479.16"/>
    </edge>
    <edge id=":618_w1" function="walkingarea">
        <lane id=":618_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.32" width="4.00" shape="283.57,493.37 285.51,492.92 287.04,490.69 286.76,488.71 285.52,489.00 284.56,489.49 283.89,490.17 283.50,491.04 283.39,492.11"/>
    </edge>
    <edge id=":618_w2" function="walkingarea">
        <lane id=":618_w2_0" index="0" allow="pedestrian" speed="2.78" length="4.16" width="4.00" shape="284.94,476.04 284.66,474.06 280.44,472.66 278.51,473.18 278.96,474.27 279.66,475.11 280.60,475.71 281.80,476.07 283.25,476.17"/>
    </edge>
    <edge id=":622_0" function="internal">
        <lane id=":622_0_0" index="0" disallow="pedestrian" speed="7.87" length="8.03" shape="122.25,430.50 120.89,427.99 118.77,426.40 116.31,425.81"/>
    </edge>
    <edge id=":622_1" function="internal">
        <lane id=":622_1_0" index="0" disallow="pedestrian" speed="13.89" length="19.43" shape="122.25,430.50 120.39,425.04 118.98,421.35 117.41,417.73 115.07,412.45"/>
    </edge>
    <edge id=":622_2" function="internal">
        <lane id=":622_2_0" index="0" disallow="pedestrian" speed="7.93" length="4.08" shape="122.25,430.50 121.53,426.48"/>
    </edge>
    <edge id=":622_13" function="internal">
        <lane id=":622_13_0" index="0" disallow="pedestrian" speed="7.87" length="4.05" shape="116.31,425.81 115.90,425.71 112.28,425.93"/>
    </edge>
    <edge id=":622_14" function="internal">
        <lane id=":622_14_0" index="0" disallow="pedestrian" speed="7.93" length="10.66" shape="121.53,426.48 122.31,423.29 124.59,420.92 128.37,419.37"/>
    </edge>
    <edge id=":622_3" function="internal">
        <lane id=":622_3_0" index="0" disallow="pedestrian" speed="6.43" length="5.00" shape="129.14,422.48 126.76,423.45 125.32,424.94 125.24,425.29"/>
    </edge>
    <edge id=":622_4" function="internal">
        <lane id=":622_4_0" index="0" disallow="pedestrian" speed="13.89" length="17.21" shape="129.14,422.48 112.28,425.93"/>
    </edge>
    <edge id=":622_5" function="internal">
        <lane id=":622_5_0" index="0" disallow="pedestrian" speed="9.79" length="4.14" shape="129.14,422.48 125.00,422.67"/>
    </edge>
    <edge id=":622_15" function="internal">
        <lane id=":622_15_0" index="0" disallow="pedestrian" speed="6.43" length="4.29" shape="125.24,425.29 124.83,426.96 125.29,429.49"/>
    </edge>
    <edge id=":622_16" function="internal">
        <lane id=":622_16_0" index="0" disallow="pedestrian" speed="9.79" length="14.76" shape="125.00,422.67 121.28,421.06 117.97,417.65 115.07,412.45"/>
    </edge>
    <edge id=":622_6" function="internal">
        <lane id=":622_6_0" index="0" disallow="pedestrian" speed="7.89" length="7.80" shape="117.99,411.16 119.71,414.02 121.89,415.82 123.47,416.27"/>
    </edge>
    <edge id=":622_7" function="internal">
        <lane id=":622_7_0" index="0" disallow="pedestrian" speed="13.89" length="19.74" shape="117.99,411.16 120.38,416.52 121.97,420.20 123.40,423.95 125.29,429.49"/>
    </edge>
    <edge id=":622_8" function="internal">
        <lane id=":622_8_0" index="0" disallow="pedestrian" speed="8.50" length="5.85" shape="117.99,411.16 119.72,416.75"/>
    </edge>
    <edge id=":622_17" function="internal">
        <lane id=":622_17_0" index="0" disallow="pedestrian" speed="7.89" length="4.18" shape="123.47,416.27 124.51,416.57 127.59,416.27"/>
    </edge>
    <edge id=":622_18" function="internal">
        <lane id=":622_18_0" index="0" disallow="pedestrian" speed="8.50" length="13.36" shape="119.72,416.75 119.76,416.90 119.40,421.28 116.91,424.29 112.28,425.93"/>
    </edge>
    <edge id=":622_9" function="internal">
        <lane id=":622_9_0" index="0" disallow="pedestrian" speed="6.28" length="5.64" shape="111.21,419.62 113.90,418.76 115.44,417.28 115.56,416.61"/>
    </edge>
    <edge id=":622_10" function="internal">
        <lane id=":622_10_0" index="0" disallow="pedestrian" speed="13.89" length="16.84" shape="111.21,419.62 127.59,416.27"/>
        <lane id=":622_10_1" index="1" disallow="pedestrian" speed="13.89" length="16.84" shape="111.74,422.78 128.37,419.37"/>
    </edge>
    <edge id=":622_12" function="internal">
        <lane id=":622_12_0" index="0" disallow="pedestrian" speed="9.15" length="4.75" shape="111.74,422.78 116.48,422.52"/>
    </edge>
    <edge id=":622_19" function="internal">
        <lane id=":622_19_0" index="0" disallow="pedestrian" speed="6.28" length="4.28" shape="115.56,416.61 115.83,415.18 115.07,412.45"/>
    </edge>
    <edge id=":622_20" function="internal">
        <lane id=":622_20_0" index="0" disallow="pedestrian" speed="9.15" length="11.94" shape="116.48,422.52 116.61,422.52 120.49,423.55 123.38,425.87 125.29,429.49"/>
    </edge>
    <edge id=":622_c0" function="crossing" crossingEdges="734 -734">
        <lane id=":622_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="126.18,427.09 120.10,429.10" outlineShape="126.81,428.98 120.73,431.00 120.64,431.03 120.08,429.62 119.14,428.56 117.92,427.82 117.76,427.77 119.47,427.21 125.55,425.19 127.66,424.89 127.43,425.03 126.83,425.77 126.53,426.68 126.52,427.75"/>
    </edge>
    <edge id=":622_c1" function="crossing" crossingEdges="-623 623">
        <lane id=":622_c1_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="125.26,415.20 127.59,424.51" outlineShape="127.20,414.72 129.53,424.03 128.33,424.45 127.43,425.03 126.83,425.77 126.53,426.68 126.52,426.94 125.65,425.00 123.32,415.69 123.02,414.48 123.98,414.84 125.51,414.97"/>
    </edge>
    <edge id=":622_c2" function="crossing" crossingEdges="742 -742">
        <lane id=":622_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="114.41,414.93 120.27,412.35" outlineShape="113.60,413.10 119.46,410.52 120.35,412.17 121.40,413.44 121.91,413.81 121.07,414.18 115.22,416.76 113.18,417.19 113.86,416.43 114.13,415.51 114.04,414.40"/>
    </edge>
    <edge id=":622_c3" function="crossing" crossingEdges="738 -738">
        <lane id=":622_c3_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="114.52,427.18 112.92,417.71" outlineShape="112.55,427.51 110.94,418.04 112.27,417.70 113.24,417.16 113.86,416.43 114.13,415.51 114.89,417.38 116.49,426.84 116.59,427.45 116.41,427.40 114.62,427.29"/>
    </edge>
    <edge id=":622_w0" function="walkingarea">
        <lane id=":622_w0_0" index="0" allow="pedestrian" speed="2.78" length="5.35" width="4.00" shape="112.55,427.51 112.88,429.48 118.84,431.63 120.73,431.00 120.08,429.62 119.14,428.56 117.92,427.82 116.41,427.40 114.62,427.29"/>
    </edge>
    <edge id=":622_w1" function="walkingarea">
        <lane id=":622_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.32" width="4.00" shape="126.81,428.98 128.70,428.35 130.01,425.97 129.53,424.03 128.33,424.45 127.43,425.03 126.83,425.77 126.53,426.68 126.52,427.75"/>
    </edge>
    <edge id=":622_w2" function="walkingarea">
        <lane id=":622_w2_0" index="0" allow="pedestrian" speed="2.78" length="5.27" width="4.00" shape="127.20,414.72 126.72,412.78 121.29,409.71 119.46,410.52 120.35,412.17 121.40,413.44 122.61,414.33 123.98,414.84 125.51,414.97"/>
    </edge>
    <edge id=":622_w3" function="walkingarea">
        <lane id=":622_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.35" width="4.00" shape="113.60,413.10 111.77,413.91 110.61,416.07 110.94,418.04 112.27,417.70 113.24,417.16 113.86,416.43 114.13,415.51 114.04,414.40"/>
    </edge>
    <edge id=":624_0" function="internal">
        <lane id=":624_0_0" index="0" disallow="pedestrian" speed="9.75" length="10.89" shape="489.45,144.09 487.01,143.54 483.96,144.18 480.33,146.01 479.35,146.70"/>
    </edge>
    <edge id=":624_1" function="internal">
        <lane id=":624_1_0" index="0" disallow="pedestrian" speed="13.89" length="21.45" shape="489.45,144.09 483.85,141.53 479.55,139.94 475.49,137.77 470.59,133.52"/>
        <lane id=":624_1_1" index="1" disallow="pedestrian" speed="13.89" length="21.45" shape="489.45,144.09 484.17,141.15 480.60,138.73 477.32,135.78 472.88,131.29"/>
    </edge>
    <edge id=":624_3" function="internal">
        <lane id=":624_3_0" index="0" disallow="pedestrian" speed="9.54" length="4.88" shape="489.45,144.09 485.53,141.18"/>
    </edge>
    <edge id=":624_15" function="internal">
        <lane id=":624_15_0" index="0" disallow="pedestrian" speed="9.75" length="4.01" shape="479.35,146.70 476.09,149.03"/>
    </edge>
    <edge id=":624_16" function="internal">
        <lane id=":624_16_0" index="0" disallow="pedestrian" speed="9.54" length="13.76" shape="485.53,141.18 483.33,137.57 482.83,133.25 484.04,128.22"/>
    </edge>
    <edge id=":624_4" function="internal">
        <lane id=":624_4_0" index="0" disallow="pedestrian" speed="6.88" length="4.82" shape="490.01,130.51 489.38,133.07 489.57,135.24"/>
    </edge>
    <edge id=":624_5" function="internal">
        <lane id=":624_5_0" index="0" disallow="pedestrian" speed="13.89" length="22.81" shape="490.01,130.51 487.36,136.95 484.89,141.12 481.50,144.61 476.09,149.03"/>
        <lane id=":624_5_1" index="1" disallow="pedestrian" speed="13.89" length="22.81" shape="487.02,129.36 484.56,135.34 482.27,139.20 479.12,142.43 474.09,146.53"/>
    </edge>
    <edge id=":624_7" function="internal">
        <lane id=":624_7_0" index="0" disallow="pedestrian" speed="7.95" length="5.82" shape="487.02,129.36 484.45,133.90 483.92,134.20"/>
    </edge>
    <edge id=":624_17" function="internal">
        <lane id=":624_17_0" index="0" disallow="pedestrian" speed="6.88" length="4.41" shape="489.57,135.24 490.60,137.03 492.47,138.45"/>
    </edge>
    <edge id=":624_18" function="internal">
        <lane id=":624_18_0" index="0" disallow="pedestrian" speed="7.95" length="12.79" shape="483.92,134.20 481.23,135.74 477.38,134.86 472.88,131.29"/>
    </edge>
    <edge id=":624_8" function="internal">
        <lane id=":624_8_0" index="0" disallow="pedestrian" speed="6.40" length="7.24" shape="475.17,129.05 478.03,131.36 480.46,131.99 481.40,131.49"/>
    </edge>
    <edge id=":624_9" function="internal">
        <lane id=":624_9_0" index="0" disallow="pedestrian" speed="13.89" length="20.00" shape="475.17,129.05 479.56,132.84 483.15,134.65 487.07,136.01 492.47,138.45"/>
        <lane id=":624_9_1" index="1" disallow="pedestrian" speed="13.89" length="20.00" shape="475.17,129.05 479.34,133.31 482.38,136.07 485.76,138.38 490.96,141.27"/>
    </edge>
    <edge id=":624_11" function="internal">
        <lane id=":624_11_0" index="0" disallow="pedestrian" speed="9.18" length="4.81" shape="475.17,129.05 478.01,132.94"/>
    </edge>
    <edge id=":624_19" function="internal">
        <lane id=":624_19_0" index="0" disallow="pedestrian" speed="6.40" length="4.34" shape="481.40,131.49 482.46,130.94 484.04,128.22"/>
    </edge>
    <edge id=":624_20" function="internal">
        <lane id=":624_20_0" index="0" disallow="pedestrian" speed="9.18" length="15.65" shape="478.01,132.94 478.52,133.64 479.46,138.09 477.98,142.38 474.09,146.53"/>
    </edge>
    <edge id=":624_12" function="internal">
        <lane id=":624_12_0" index="0" disallow="pedestrian" speed="6.40" length="5.08" shape="470.10,141.53 471.88,139.63 472.56,137.66 472.48,137.28"/>
    </edge>
    <edge id=":624_13" function="internal">
        <lane id=":624_13_0" index="0" disallow="pedestrian" speed="13.89" length="19.76" shape="470.10,141.53 474.97,138.18 478.60,135.99 481.46,133.25 484.04,128.22"/>
    </edge>
    <edge id=":624_14" function="internal">
        <lane id=":624_14_0" index="0" disallow="pedestrian" speed="11.31" length="5.69" shape="472.10,144.03 476.89,140.97"/>
    </edge>
    <edge id=":624_21" function="internal">
        <lane id=":624_21_0" index="0" disallow="pedestrian" speed="6.40" length="4.29" shape="472.48,137.28 472.13,135.63 470.59,133.52"/>
    </edge>
    <edge id=":624_22" function="internal">
        <lane id=":624_22_0" index="0" disallow="pedestrian" speed="11.31" length="14.59" shape="476.89,140.97 481.63,139.49 486.32,139.59 490.96,141.27"/>
    </edge>
    <edge id=":624_c0" function="crossing" crossingEdges="743 -743">
        <lane id=":624_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="491.46,136.09 486.93,144.56" outlineShape="493.22,137.03 488.70,145.50 488.65,145.59 487.44,145.13 485.91,145.23 484.11,145.79 483.96,145.87 491.10,132.53 490.99,133.60 491.14,134.66 491.56,135.58 492.25,136.38"/>
    </edge>
    <edge id=":624_c1" function="crossing" crossingEdges="759 -759">
        <lane id=":624_c1_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="481.83,129.51 490.79,132.95" outlineShape="482.54,127.65 491.51,131.08 491.60,131.12 491.11,132.41 490.99,133.60 491.14,134.66 491.45,135.34 490.07,134.82 481.11,131.38 479.37,129.98 480.07,130.11 481.04,129.80 481.86,128.98"/>
    </edge>
    <edge id=":624_c2" function="crossing" crossingEdges="749 -749">
        <lane id=":624_c2_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="470.85,136.07 477.71,129.36" outlineShape="469.45,134.64 476.32,127.93 477.71,129.17 478.96,129.90 479.85,130.07 479.11,130.79 472.24,137.50 470.47,138.69 470.60,138.49 470.83,137.56 470.72,136.61 470.26,135.63"/>
    </edge>
    <edge id=":624_c3" function="crossing" crossingEdges="-625 625">
        <lane id=":624_c3_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="478.65,149.03 470.66,139.03" outlineShape="477.15,150.36 469.04,140.20 470.02,139.39 470.60,138.49 470.83,137.56 470.72,136.61 470.62,136.39 472.23,137.78 480.21,147.79 480.32,147.92 479.70,148.32"/>
    </edge>
    <edge id=":624_w0" function="walkingarea">
        <lane id=":624_w0_0" index="0" allow="pedestrian" speed="2.78" length="7.77" width="4.00" shape="477.09,150.28 478.34,151.84 487.75,147.26 488.70,145.50 487.44,145.13 485.91,145.23 484.11,145.79 482.04,146.82 479.70,148.32"/>
    </edge>
    <edge id=":624_w1" function="walkingarea">
        <lane id=":624_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.61" width="4.00" shape="493.22,137.03 494.17,135.27 493.37,131.80 491.51,131.08 491.11,132.41 490.99,133.60 491.14,134.66 491.56,135.58 492.25,136.38"/>
    </edge>
    <edge id=":624_w2" function="walkingarea">
        <lane id=":624_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.81" width="4.00" shape="482.54,127.65 480.67,126.93 477.75,126.54 476.32,127.93 477.71,129.17 478.96,129.90 480.07,130.11 481.04,129.80 481.86,128.98"/>
    </edge>
    <edge id=":624_w3" function="walkingarea">
        <lane id=":624_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.32" width="4.00" shape="469.45,134.64 468.02,136.04 467.85,138.72 469.10,140.28 470.02,139.39 470.60,138.49 470.83,137.56 470.72,136.61 470.26,135.63"/>
    </edge>
    <edge id=":629_0" function="internal">
        <lane id=":629_0_0" index="0" disallow="pedestrian" speed="7.63" length="10.49" shape="831.56,895.48 829.76,894.45 827.56,894.33 824.93,895.12 821.89,896.81"/>
    </edge>
    <edge id=":629_1" function="internal">
        <lane id=":629_1_0" index="0" disallow="pedestrian" speed="11.03" length="17.22" shape="831.56,895.48 828.55,891.99 826.73,888.23 826.09,884.19 826.63,879.88"/>
    </edge>
    <edge id=":629_2" function="internal">
        <lane id=":629_2_0" index="0" disallow="pedestrian" speed="9.38" length="8.27" shape="829.73,880.67 829.78,882.62 830.83,884.96 832.88,887.69 833.12,887.94"/>
    </edge>
    <edge id=":629_3" function="internal">
        <lane id=":629_3_0" index="0" disallow="pedestrian" speed="13.89" length="17.20" shape="829.73,880.67 828.34,885.51 826.75,888.70 824.26,891.24 820.13,894.14"/>
    </edge>
    <edge id=":629_7" function="internal">
        <lane id=":629_7_0" index="0" disallow="pedestrian" speed="9.38" length="4.00" shape="833.12,887.94 835.92,890.80"/>
    </edge>
    <edge id=":629_4" function="internal">
        <lane id=":629_4_0" index="0" disallow="pedestrian" speed="12.89" length="14.41" shape="818.37,891.46 821.30,888.89 822.43,886.33 822.81,883.25 823.53,879.09"/>
        <lane id=":629_4_1" index="1" disallow="pedestrian" speed="13.23" length="14.41" shape="818.37,891.46 821.92,888.97 824.07,886.79 825.43,884.05 826.63,879.88"/>
    </edge>
    <edge id=":629_6" function="internal">
        <lane id=":629_6_0" index="0" disallow="pedestrian" speed="9.53" length="4.18" shape="818.37,891.46 822.15,889.68"/>
    </edge>
    <edge id=":629_8" function="internal">
        <lane id=":629_8_0" index="0" disallow="pedestrian" speed="9.53" length="12.67" shape="822.15,889.68 822.31,889.60 826.19,889.26 830.00,890.44 833.74,893.14"/>
    </edge>
    <edge id=":629_c0" function="crossing" crossingEdges="764 -764">
        <lane id=":629_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="835.55,888.26 829.00,895.28" outlineShape="837.01,889.63 830.47,896.65 829.63,896.11 828.61,895.88 827.42,895.97 826.44,896.27 827.54,893.92 834.09,886.90 834.21,886.77 835.08,887.73"/>
    </edge>
    <edge id=":629_c1" function="crossing" crossingEdges="-630 630">
        <lane id=":629_c1_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="821.48,880.64 830.79,883.00" outlineShape="821.98,878.70 831.28,881.06 831.25,882.02 831.62,883.17 832.38,884.50 833.29,885.70 821.36,882.67 821.47,881.38"/>
    </edge>
    <edge id=":629_c2" function="crossing" crossingEdges="762 -762">
        <lane id=":629_c2_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="824.44,897.04 819.16,889.03" outlineShape="822.77,898.14 817.49,890.13 819.50,888.52 820.39,887.27 826.35,896.29 826.05,896.38 824.50,897.10"/>
    </edge>
    <edge id=":629_w0" function="walkingarea">
        <lane id=":629_w0_0" index="0" allow="pedestrian" speed="2.78" length="4.69" width="4.00" shape="822.77,898.14 823.87,899.81 829.10,898.11 830.47,896.65 829.63,896.11 828.61,895.88 827.42,895.97 826.05,896.38 824.50,897.10"/>
    </edge>
    <edge id=":629_w1" function="walkingarea">
        <lane id=":629_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.28" width="4.00" shape="837.01,889.63 838.38,888.16 833.22,881.56 831.28,881.06 831.25,882.02 831.62,883.17 832.38,884.50 833.53,886.03 835.08,887.73"/>
    </edge>
    <edge id=":629_w2" function="walkingarea">
        <lane id=":629_w2_0" index="0" allow="pedestrian" speed="2.78" length="7.55" width="4.00" shape="821.98,878.70 820.04,878.20 816.39,888.46 817.49,890.13 819.50,888.52 820.59,886.99 821.09,885.38 821.28,883.56 821.47,881.38"/>
    </edge>
    <edge id=":643_0" function="internal">
        <lane id=":643_0_0" index="0" disallow="pedestrian" speed="7.55" length="6.01" shape="972.00,797.58 971.07,796.35 969.95,795.40 968.64,794.75 967.14,794.38"/>
        <lane id=":643_0_1" index="1" disallow="pedestrian" speed="8.52" length="7.79" shape="972.00,797.58 971.23,796.24 969.97,794.13 968.62,792.15 967.58,791.21"/>
    </edge>
    <edge id=":643_2" function="internal">
        <lane id=":643_2_0" index="0" disallow="pedestrian" speed="9.82" length="10.52" shape="968.02,788.04 969.24,788.65 970.77,790.16 972.60,792.59 974.73,795.93"/>
    </edge>
    <edge id=":643_c0" function="crossing" crossingEdges="1382 -1382">
        <lane id=":643_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="975.07,793.39 969.59,796.69" outlineShape="976.10,795.10 970.63,798.41 970.17,797.75 969.65,797.20 969.07,796.75 968.42,796.39 967.70,796.13 966.92,795.97 968.56,794.98 974.04,791.67 973.92,791.75 974.50,792.57"/>
    </edge>
    <edge id=":643_w0" function="walkingarea">
        <lane id=":643_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.87" width="4.00" shape="966.92,795.97 966.65,797.95 968.91,799.44 970.63,798.41 970.17,797.75 969.65,797.20 969.07,796.75 968.42,796.39 967.70,796.13"/>
    </edge>
    <edge id=":643_w1" function="walkingarea">
        <lane id=":643_w1_0" index="0" allow="pedestrian" speed="2.78" length="8.38" width="4.00" shape="976.10,795.10 977.82,794.07 976.04,791.28 974.35,788.97 972.76,787.14 971.25,785.78 969.83,784.89 968.51,784.48 968.24,786.46 969.26,786.81 970.40,787.60 971.65,788.82 973.02,790.48 974.50,792.57"/>
    </edge>
    <edge id=":693_0" function="internal">
        <lane id=":693_0_0" index="0" disallow="pedestrian" speed="13.89" length="3.86" shape="728.63,765.17 724.85,764.83"/>
        <lane id=":693_0_1" index="1" disallow="pedestrian" speed="13.89" length="3.86" shape="728.98,761.99 725.07,761.64"/>
    </edge>
    <edge id=":693_2" function="internal">
        <lane id=":693_2_0" index="0" disallow="pedestrian" speed="13.89" length="4.05" shape="725.29,758.45 729.32,758.81"/>
    </edge>
    <edge id=":693_c0" function="crossing" crossingEdges="-694 694">
        <lane id=":693_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="727.51,757.00 726.47,766.55" outlineShape="729.50,757.22 728.46,766.76 724.48,766.33 725.52,756.79 729.50,757.22 729.51,757.12"/>
    </edge>
    <edge id=":693_w0" function="walkingarea">
        <lane id=":693_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.65" width="4.00" shape="724.73,766.43 724.60,768.42 728.24,768.75 728.46,766.76 724.48,766.33"/>
    </edge>
    <edge id=":693_w1" function="walkingarea">
        <lane id=":693_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.91" width="4.00" shape="725.52,756.79 729.50,757.22 729.71,755.23 725.54,754.86 725.40,756.85"/>
    </edge>
    <edge id=":702_w0" function="walkingarea">
        <lane id=":702_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.40" width="2.00" shape="916.65,706.99 914.68,707.32 924.94,705.62 922.97,705.95"/>
    </edge>
    <edge id=":710_w0" function="walkingarea">
        <lane id=":710_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.80" width="2.00" shape="1012.85,589.07 1013.56,590.94 1007.58,575.24 1008.29,577.11"/>
    </edge>
    <edge id=":729_0" function="internal">
        <lane id=":729_0_0" index="0" disallow="pedestrian" speed="6.83" length="9.86" shape="307.24,601.12 305.25,598.57 302.86,598.12 300.05,599.78 299.45,600.49"/>
    </edge>
    <edge id=":729_1" function="internal">
        <lane id=":729_1_0" index="0" disallow="pedestrian" speed="13.82" length="20.98" shape="307.24,601.12 304.28,597.20 299.70,594.12 293.49,591.87 289.60,591.18"/>
    </edge>
    <edge id=":729_2" function="internal">
        <lane id=":729_2_0" index="0" disallow="pedestrian" speed="13.89" length="25.53" shape="307.24,601.12 303.91,595.54 300.68,591.08 297.73,585.95 295.25,578.38"/>
        <lane id=":729_2_1" index="1" disallow="pedestrian" speed="13.89" length="25.53" shape="307.24,601.12 304.38,595.38 302.21,590.60 300.33,585.21 298.36,577.65"/>
    </edge>
    <edge id=":729_4" function="internal">
        <lane id=":729_4_0" index="0" disallow="pedestrian" speed="8.51" length="18.06" shape="307.24,601.12 304.88,594.47 305.31,589.77 308.55,587.02 310.57,586.74"/>
    </edge>
    <edge id=":729_23" function="internal">
        <lane id=":729_23_0" index="0" disallow="pedestrian" speed="6.83" length="4.02" shape="299.45,600.49 296.84,603.55"/>
    </edge>
    <edge id=":729_24" function="internal">
        <lane id=":729_24_0" index="0" disallow="pedestrian" speed="13.82" length="4.01" shape="289.60,591.18 285.66,590.47"/>
    </edge>
    <edge id=":729_25" function="internal">
        <lane id=":729_25_0" index="0" disallow="pedestrian" speed="8.51" length="4.05" shape="310.57,586.74 314.59,586.20"/>
    </edge>
    <edge id=":729_5" function="internal">
        <lane id=":729_5_0" index="0" disallow="pedestrian" speed="6.21" length="6.93" shape="314.45,592.60 311.20,592.98 309.40,594.29 309.17,595.70"/>
    </edge>
    <edge id=":729_6" function="internal">
        <lane id=":729_6_0" index="0" disallow="pedestrian" speed="13.07" length="17.56" shape="314.45,592.60 309.71,593.21 305.20,595.23 300.91,598.68 299.41,600.47"/>
    </edge>
    <edge id=":729_7" function="internal">
        <lane id=":729_7_0" index="0" disallow="pedestrian" speed="13.89" length="28.74" shape="314.45,592.60 305.88,592.37 300.02,592.03 294.18,591.45 285.66,590.47"/>
        <lane id=":729_7_1" index="1" disallow="pedestrian" speed="13.89" length="28.74" shape="314.52,589.40 306.03,589.17 300.24,588.84 294.45,588.26 286.02,587.29"/>
    </edge>
    <edge id=":729_9" function="internal">
        <lane id=":729_9_0" index="0" disallow="pedestrian" speed="10.83" length="6.12" shape="314.52,589.40 308.46,588.56"/>
    </edge>
    <edge id=":729_26" function="internal">
        <lane id=":729_26_0" index="0" disallow="pedestrian" speed="6.21" length="4.19" shape="309.17,595.70 309.03,596.53 310.11,599.70"/>
    </edge>
    <edge id=":729_27" function="internal">
        <lane id=":729_27_0" index="0" disallow="pedestrian" speed="13.07" length="4.01" shape="299.41,600.47 296.84,603.55"/>
    </edge>
    <edge id=":729_28" function="internal">
        <lane id=":729_28_0" index="0" disallow="pedestrian" speed="10.83" length="15.59" shape="308.46,588.56 303.74,586.32 300.38,582.68 298.36,577.65"/>
    </edge>
    <edge id=":729_10" function="internal">
        <lane id=":729_10_0" index="0" disallow="pedestrian" speed="9.75" length="13.42" shape="301.48,576.92 303.09,580.89 305.81,583.77 309.65,585.53 310.60,585.66"/>
    </edge>
    <edge id=":729_11" function="internal">
        <lane id=":729_11_0" index="0" disallow="pedestrian" speed="13.89" length="24.43" shape="301.48,576.92 303.17,583.33 304.99,588.60 307.21,593.73 310.11,599.70"/>
    </edge>
    <edge id=":729_12" function="internal">
        <lane id=":729_12_0" index="0" disallow="pedestrian" speed="13.89" length="22.55" shape="301.48,576.92 301.99,582.58 300.95,588.59 298.36,594.96 296.33,598.28"/>
    </edge>
    <edge id=":729_13" function="internal">
        <lane id=":729_13_0" index="0" disallow="pedestrian" speed="8.99" length="5.58" shape="301.48,576.92 301.61,582.25 301.45,582.46"/>
    </edge>
    <edge id=":729_29" function="internal">
        <lane id=":729_29_0" index="0" disallow="pedestrian" speed="9.75" length="4.03" shape="310.60,585.66 314.59,586.20"/>
    </edge>
    <edge id=":729_30" function="internal">
        <lane id=":729_30_0" index="0" disallow="pedestrian" speed="13.89" length="4.01" shape="296.33,598.28 294.23,601.69"/>
    </edge>
    <edge id=":729_31" function="internal">
        <lane id=":729_31_0" index="0" disallow="pedestrian" speed="8.99" length="17.38" shape="301.45,582.46 299.07,585.75 293.88,587.43 286.02,587.29"/>
    </edge>
    <edge id=":729_14" function="internal">
        <lane id=":729_14_0" index="0" disallow="pedestrian" speed="6.90" length="8.29" shape="286.38,584.11 290.87,584.20 293.84,583.28 294.26,582.72"/>
    </edge>
    <edge id=":729_15" function="internal">
        <lane id=":729_15_0" index="0" disallow="pedestrian" speed="13.89" length="28.29" shape="286.38,584.11 293.57,584.88 300.46,585.50 307.36,585.95 314.59,586.20"/>
    </edge>
    <edge id=":729_16" function="internal">
        <lane id=":729_16_0" index="0" disallow="pedestrian" speed="13.89" length="7.14" shape="286.38,584.11 293.36,585.62"/>
    </edge>
    <edge id=":729_17" function="internal">
        <lane id=":729_17_0" index="0" disallow="pedestrian" speed="9.13" length="5.35" shape="286.38,584.11 291.57,585.42"/>
    </edge>
    <edge id=":729_32" function="internal">
        <lane id=":729_32_0" index="0" disallow="pedestrian" speed="6.90" length="4.69" shape="294.26,582.72 295.30,581.34 295.25,578.38"/>
    </edge>
    <edge id=":729_33" function="internal">
        <lane id=":729_33_0" index="0" disallow="pedestrian" speed="13.89" length="22.51" shape="293.36,585.62 294.23,585.81 300.81,588.98 306.10,593.61 310.11,599.70"/>
    </edge>
    <edge id=":729_34" function="internal">
        <lane id=":729_34_0" index="0" disallow="pedestrian" speed="9.13" length="20.66" shape="291.57,585.42 293.93,586.01 297.75,589.58 297.85,594.81 294.23,601.69"/>
    </edge>
    <edge id=":729_18" function="internal">
        <lane id=":729_18_0" index="0" disallow="pedestrian" speed="6.18" length="6.92" shape="289.01,597.99 290.56,595.04 290.52,592.81 289.52,591.88"/>
    </edge>
    <edge id=":729_19" function="internal">
        <lane id=":729_19_0" index="0" disallow="pedestrian" speed="13.89" length="17.09" shape="289.01,597.99 292.45,592.46 294.64,587.35 295.57,582.66 295.55,582.42"/>
        <lane id=":729_19_1" index="1" disallow="pedestrian" speed="13.89" length="19.80" shape="291.62,599.84 295.41,593.71 297.79,587.97 298.78,582.62 298.70,581.68"/>
    </edge>
    <edge id=":729_21" function="internal">
        <lane id=":729_21_0" index="0" disallow="pedestrian" speed="13.89" length="4.65" shape="291.62,599.84 294.62,596.29"/>
    </edge>
    <edge id=":729_22" function="internal">
        <lane id=":729_22_0" index="0" disallow="pedestrian" speed="8.95" length="3.81" shape="291.62,599.84 294.18,597.02"/>
    </edge>
    <edge id=":729_35" function="internal">
        <lane id=":729_35_0" index="0" disallow="pedestrian" speed="6.18" length="4.20" shape="289.52,591.88 288.88,591.28 285.66,590.47"/>
    </edge>
    <edge id=":729_36" function="internal">
        <lane id=":729_36_0" index="0" disallow="pedestrian" speed="13.89" length="4.05" shape="295.55,582.42 295.25,578.38"/>
        <lane id=":729_36_1" index="1" disallow="pedestrian" speed="13.89" length="4.04" shape="298.70,581.68 298.36,577.65"/>
    </edge>
    <edge id=":729_37" function="internal">
        <lane id=":729_37_0" index="0" disallow="pedestrian" speed="13.89" length="23.16" shape="294.62,596.29 296.76,593.77 302.30,589.47 308.25,586.95 314.59,586.20"/>
    </edge>
    <edge id=":729_38" function="internal">
        <lane id=":729_38_0" index="0" disallow="pedestrian" speed="8.95" length="20.98" shape="294.18,597.02 296.88,594.05 301.72,592.10 306.12,593.98 310.11,599.70"/>
    </edge>
    <edge id=":729_c0" function="crossing" crossingEdges="1183 -1183">
        <lane id=":729_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="310.65,597.20 304.92,600.03" outlineShape="311.54,598.99 305.80,601.82 305.71,601.87 305.80,601.82 304.93,600.56 303.90,599.98 302.70,600.09 304.03,598.24 309.77,595.40 311.73,594.69 311.05,595.34 310.78,596.28 310.95,597.50"/>
    </edge>
    <edge id=":729_c1" function="crossing" crossingEdges="-776 776">
        <lane id=":729_c1_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="312.62,584.56 312.42,594.16" outlineShape="314.62,584.60 314.41,594.20 312.86,594.30 311.74,594.68 311.05,595.34 310.80,596.23 310.42,594.12 310.62,584.52 310.63,584.06 311.59,584.32"/>
    </edge>
    <edge id=":729_c2" function="crossing" crossingEdges="-730 730">
        <lane id=":729_c2_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="294.14,580.69 303.49,578.51" outlineShape="293.69,578.75 303.04,576.56 303.13,576.54 303.04,576.56 303.87,578.96 304.71,580.27 303.95,580.45 294.60,582.64 292.32,582.09 292.46,582.05 293.39,581.26 293.80,580.16"/>
    </edge>
    <edge id=":729_c3" function="crossing" crossingEdges="1165 -1165">
        <lane id=":729_c3_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="287.46,592.28 288.55,582.75" outlineShape="285.47,592.06 286.56,582.52 286.58,582.42 286.56,582.52 289.05,582.68 290.59,582.55 290.54,582.97 289.45,592.51 288.84,594.55 288.71,593.61 288.10,592.88 287.02,592.37"/>
    </edge>
    <edge id=":729_c4" function="crossing" crossingEdges="1235 -1235">
        <lane id=":729_c4_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="299.30,602.84 288.86,595.43" outlineShape="298.22,604.53 287.62,597.00 288.51,595.70 288.84,594.55 288.71,593.61 288.10,592.88 290.02,593.80 300.46,601.21 300.76,601.43 299.82,602.33"/>
    </edge>
    <edge id=":729_w0" function="walkingarea">
        <lane id=":729_w0_0" index="0" allow="pedestrian" speed="2.78" length="5.12" width="4.00" shape="298.14,604.47 299.77,605.63 304.01,602.71 305.80,601.82 304.93,600.56 303.90,599.98 302.70,600.09 301.34,600.87 299.82,602.33"/>
    </edge>
    <edge id=":729_w1" function="walkingarea">
        <lane id=":729_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.41" width="4.00" shape="311.54,598.99 313.33,598.11 314.37,596.20 314.41,594.20 312.86,594.30 311.74,594.68 311.05,595.34 310.78,596.28 310.95,597.50"/>
    </edge>
    <edge id=":729_w2" function="walkingarea">
        <lane id=":729_w2_0" index="0" allow="pedestrian" speed="2.78" length="8.75" width="4.00" shape="314.62,584.60 314.66,582.60 304.98,576.10 303.04,576.56 303.87,578.96 305.14,580.94 306.85,582.49 309.00,583.62 311.59,584.32"/>
    </edge>
    <edge id=":729_w3" function="walkingarea">
        <lane id=":729_w3_0" index="0" allow="pedestrian" speed="2.78" length="5.02" width="4.00" shape="293.69,578.75 291.74,579.20 286.79,580.53 286.56,582.52 289.05,582.68 291.01,582.52 292.46,582.05 293.39,581.26 293.80,580.16"/>
    </edge>
    <edge id=":729_w4" function="walkingarea">
        <lane id=":729_w4_0" index="0" allow="pedestrian" speed="2.78" length="3.36" width="4.00" shape="285.47,592.06 285.25,594.04 286.08,595.90 287.71,597.06 288.51,595.70 288.84,594.55 288.71,593.61 288.10,592.88 287.02,592.37"/>
    </edge>
    <edge id=":733_0" function="internal">
        <lane id=":733_0_0" index="0" disallow="pedestrian" speed="6.24" length="5.91" shape="148.36,499.63 146.29,497.56 144.24,496.89 143.47,497.16"/>
    </edge>
    <edge id=":733_1" function="internal">
        <lane id=":733_1_0" index="0" disallow="pedestrian" speed="13.89" length="14.23" shape="148.36,499.63 145.77,496.30 144.02,493.95 142.65,491.41 141.19,487.48"/>
    </edge>
    <edge id=":733_6" function="internal">
        <lane id=":733_6_0" index="0" disallow="pedestrian" speed="6.24" length="4.27" shape="143.47,497.16 142.20,497.61 140.19,499.74"/>
    </edge>
    <edge id=":733_2" function="internal">
        <lane id=":733_2_0" index="0" disallow="pedestrian" speed="13.89" length="13.20" shape="144.23,486.47 145.59,490.11 146.87,492.46 148.51,494.62 150.92,497.72"/>
    </edge>
    <edge id=":733_3" function="internal">
        <lane id=":733_3_0" index="0" disallow="pedestrian" speed="10.99" length="2.95" shape="144.23,486.47 144.62,489.24 144.59,489.40"/>
    </edge>
    <edge id=":733_7" function="internal">
        <lane id=":733_7_0" index="0" disallow="pedestrian" speed="10.99" length="11.38" shape="144.59,489.40 144.08,492.38 142.60,495.87 140.19,499.74"/>
    </edge>
    <edge id=":733_4" function="internal">
        <lane id=":733_4_0" index="0" disallow="pedestrian" speed="9.82" length="11.34" shape="137.58,497.88 139.61,494.69 140.89,491.90 141.42,489.49 141.19,487.48"/>
    </edge>
    <edge id=":733_5" function="internal">
        <lane id=":733_5_0" index="0" disallow="pedestrian" speed="7.80" length="16.61" shape="137.58,497.88 140.87,494.42 144.19,493.23 147.54,494.33 150.92,497.72"/>
    </edge>
    <edge id=":733_c0" function="crossing" crossingEdges="937 -937">
        <lane id=":733_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="151.00,495.16 145.88,498.99" outlineShape="152.20,496.76 147.08,500.59 147.00,500.65 146.14,499.54 145.20,498.92 144.26,498.72 143.33,498.94 144.68,497.39 149.80,493.56 152.20,496.76 153.80,495.56 147.64,485.34 145.74,485.97 146.65,488.49 147.46,490.30 148.30,491.71 149.29,493.05 149.74,493.60"/>
    </edge>
    <edge id=":733_c1" function="crossing" crossingEdges="-734 734">
        <lane id=":733_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="140.30,489.89 146.37,487.87" outlineShape="139.67,487.99 145.74,485.97 146.65,488.49 147.19,489.70 138.94,492.44 139.30,491.66 139.72,490.26 139.84,489.03"/>
    </edge>
    <edge id=":733_c2" function="crossing" crossingEdges="895 -895">
        <lane id=":733_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="142.65,499.04 137.44,495.33" outlineShape="141.49,500.67 136.28,496.95 137.58,495.01 138.40,493.56 138.60,493.70 143.81,497.41 145.20,498.92 144.26,498.72 143.33,498.94 142.41,499.59"/>
    </edge>
    <edge id=":733_w0" function="walkingarea">
        <lane id=":733_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.35" width="4.00" shape="141.49,500.67 143.12,501.82 145.48,501.79 147.08,500.59 146.14,499.54 145.20,498.92 144.26,498.72 143.33,498.94 142.41,499.59"/>
    </edge>
    <edge id=":733_w1" function="walkingarea">
        <lane id=":733_w1_0" index="0" allow="pedestrian" speed="2.78" length="7.73" width="4.00" shape="152.20,496.76 153.80,495.56 147.64,485.34 145.74,485.97 146.65,488.49 147.46,490.30 148.30,491.71 149.29,493.05 150.55,494.62"/>
    </edge>
    <edge id=":733_w2" function="walkingarea">
        <lane id=":733_w2_0" index="0" allow="pedestrian" speed="2.78" length="5.76" width="4.00" shape="139.67,487.99 137.77,488.62 134.65,495.80 136.28,496.95 137.58,495.01 138.58,493.24 139.30,491.66 139.72,490.26 139.84,489.03"/>
    </edge>
    <edge id=":737_w0" function="walkingarea">
        <lane id=":737_w0_0" index="0" allow="pedestrian" speed="2.78" length="11.60" width="2.00" shape="-1.07,437.01 -1.40,435.04 0.87,448.45 0.53,446.48"/>
    </edge>
    <edge id=":741_w0" function="walkingarea">
        <lane id=":741_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.40" width="2.00" shape="84.96,332.38 86.79,331.57 77.27,335.77 79.10,334.96"/>
    </edge>
    <edge id=":748_w0" function="walkingarea">
        <lane id=":748_w0_0" index="0" allow="pedestrian" speed="2.78" length="11.60" width="2.00" shape="417.52,67.73 418.95,66.34 409.22,75.84 410.65,74.44"/>
    </edge>
    <edge id=":758_0" function="internal">
        <lane id=":758_0_0" index="0" disallow="pedestrian" speed="9.48" length="14.98" shape="514.51,44.12 517.14,47.06 518.59,50.29 518.85,53.82 517.92,57.66"/>
        <lane id=":758_0_1" index="1" disallow="pedestrian" speed="8.91" length="13.14" shape="514.51,44.12 515.99,46.15 516.56,48.89 516.20,52.35 514.93,56.51"/>
    </edge>
    <edge id=":758_2" function="internal">
        <lane id=":758_2_0" index="0" disallow="pedestrian" speed="6.69" length="2.64" shape="511.94,55.37 512.38,53.56 512.33,52.78"/>
        <lane id=":758_2_1" index="1" disallow="pedestrian" speed="7.56" length="3.54" shape="511.94,55.37 512.97,52.22 513.01,51.99"/>
    </edge>
    <edge id=":758_4" function="internal">
        <lane id=":758_4_0" index="0" disallow="pedestrian" speed="6.69" length="4.44" shape="512.33,52.78 512.26,51.89 511.58,50.36 510.33,48.97"/>
        <lane id=":758_4_1" index="1" disallow="pedestrian" speed="7.56" length="5.72" shape="513.01,51.99 513.39,49.69 513.21,47.80 512.42,46.55"/>
    </edge>
    <edge id=":758_c0" function="crossing" crossingEdges="1374 -1374">
        <lane id=":758_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="510.80,51.49 517.06,44.21" outlineShape="509.29,50.19 515.55,42.91 519.60,44.33 519.31,43.89 516.85,41.39 515.61,42.83 518.58,45.52 512.32,52.80 510.62,54.20 510.71,53.91 510.78,53.08 510.68,52.29 510.40,51.54 509.93,50.84"/>
    </edge>
    <edge id=":758_w0" function="walkingarea">
        <lane id=":758_w0_0" index="0" allow="pedestrian" speed="2.78" length="11.31" width="4.00" shape="519.41,58.23 521.28,58.95 522.26,55.59 522.55,52.40 522.15,49.39 521.07,46.55 519.31,43.89 516.85,41.39 515.55,42.91 517.69,45.09 519.23,47.41 520.18,49.89 520.52,52.52 520.27,55.30"/>
    </edge>
    <edge id=":758_w1" function="walkingarea">
        <lane id=":758_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.02" width="4.00" shape="509.29,50.19 507.98,51.70 508.58,54.08 510.45,54.80 510.71,53.91 510.78,53.08 510.68,52.29 510.40,51.54 509.93,50.84"/>
    </edge>
    <edge id=":761_w0" function="walkingarea">
        <lane id=":761_w0_0" index="0" allow="pedestrian" speed="2.78" length="11.60" width="2.00" shape="758.63,928.95 757.53,927.28 765.01,938.63 763.91,936.96"/>
    </edge>
    <edge id=":763_w0" function="walkingarea">
        <lane id=":763_w0_0" index="0" allow="pedestrian" speed="2.78" length="11.60" width="2.00" shape="887.95,950.23 886.58,951.69 895.86,941.75 894.49,943.21"/>
    </edge>
    <edge id=":777_0" function="internal">
        <lane id=":777_0_0" index="0" disallow="pedestrian" speed="6.21" length="6.19" shape="393.36,669.21 390.76,667.64 388.58,667.51 387.80,668.10"/>
    </edge>
    <edge id=":777_1" function="internal">
        <lane id=":777_1_0" index="0" disallow="pedestrian" speed="13.89" length="20.63" shape="393.36,669.21 389.87,665.34 387.50,660.28 386.24,654.02 386.18,650.58"/>
    </edge>
    <edge id=":777_6" function="internal">
        <lane id=":777_6_0" index="0" disallow="pedestrian" speed="6.21" length="4.26" shape="387.80,668.10 386.83,668.82 385.51,671.56"/>
    </edge>
    <edge id=":777_7" function="internal">
        <lane id=":777_7_0" index="0" disallow="pedestrian" speed="13.89" length="4.01" shape="386.18,650.58 386.10,646.57"/>
    </edge>
    <edge id=":777_2" function="internal">
        <lane id=":777_2_0" index="0" disallow="pedestrian" speed="12.43" length="14.50" shape="392.49,646.90 392.55,652.80 393.38,657.65 394.82,661.04"/>
    </edge>
    <edge id=":777_3" function="internal">
        <lane id=":777_3_0" index="0" disallow="pedestrian" speed="13.89" length="25.22" shape="389.30,646.74 388.86,654.57 388.30,660.28 387.29,665.43 385.51,671.56"/>
    </edge>
    <edge id=":777_8" function="internal">
        <lane id=":777_8_0" index="0" disallow="pedestrian" speed="12.43" length="4.11" shape="394.82,661.04 394.99,661.46 397.39,664.23"/>
    </edge>
    <edge id=":777_4" function="internal">
        <lane id=":777_4_0" index="0" disallow="pedestrian" speed="13.89" length="24.12" shape="379.41,669.62 381.92,662.60 383.93,657.55 385.35,652.78 386.10,646.57"/>
    </edge>
    <edge id=":777_5" function="internal">
        <lane id=":777_5_0" index="0" disallow="pedestrian" speed="7.79" length="4.32" shape="382.46,670.59 384.33,666.70"/>
    </edge>
    <edge id=":777_9" function="internal">
        <lane id=":777_9_0" index="0" disallow="pedestrian" speed="7.79" length="12.87" shape="384.33,666.70 384.63,666.08 387.50,663.94 391.08,664.15 395.38,666.72"/>
    </edge>
    <edge id=":777_c0" function="crossing" crossingEdges="1356 -1356">
        <lane id=":777_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="396.83,661.73 390.80,669.20" outlineShape="398.39,662.98 392.36,670.45 391.15,669.64 390.07,669.25 389.11,669.30 388.29,669.79 389.25,667.94 395.28,660.47 395.89,659.72 396.90,661.43"/>
    </edge>
    <edge id=":777_c1" function="crossing" crossingEdges="-778 778">
        <lane id=":777_c1_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="384.40,648.48 393.99,648.98" outlineShape="384.50,646.49 394.09,646.99 394.03,650.77 394.05,650.99 384.14,650.47"/>
    </edge>
    <edge id=":777_c2" function="crossing" crossingEdges="1355 -1355">
        <lane id=":777_c2_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="387.64,670.14 378.49,667.23" outlineShape="387.03,672.05 377.89,669.14 379.23,665.36 379.10,665.32 388.25,668.24 390.07,669.25 389.11,669.30 388.29,669.79 387.60,670.70"/>
    </edge>
    <edge id=":777_w0" function="walkingarea">
        <lane id=":777_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.36" width="4.00" shape="387.03,672.05 388.94,672.66 391.10,672.01 392.36,670.45 391.15,669.64 390.07,669.25 389.11,669.30 388.29,669.79 387.60,670.70"/>
    </edge>
    <edge id=":777_w1" function="walkingarea">
        <lane id=":777_w1_0" index="0" allow="pedestrian" speed="2.78" length="10.36" width="4.00" shape="398.39,662.98 399.65,661.43 396.09,647.09 394.09,646.99 394.03,650.77 394.29,654.10 394.85,656.99 395.72,659.44 396.90,661.43"/>
    </edge>
    <edge id=":777_w2" function="walkingarea">
        <lane id=":777_w2_0" index="0" allow="pedestrian" speed="2.78" length="15.09" width="4.00" shape="384.50,646.49 382.51,646.38 375.98,668.53 377.89,669.14 379.58,664.37 381.06,660.89 382.31,658.01 383.31,655.10 384.05,651.47"/>
    </edge>
    <edge id=":881_0" function="internal">
        <lane id=":881_0_0" index="0" disallow="pedestrian" speed="6.96" length="7.06" shape="657.90,164.43 655.31,164.58 653.40,165.86 652.40,167.78"/>
    </edge>
    <edge id=":881_1" function="internal">
        <lane id=":881_1_0" index="0" disallow="pedestrian" speed="13.89" length="23.08" shape="657.90,164.43 651.31,163.66 646.73,163.66 642.20,164.43 635.73,166.01"/>
        <lane id=":881_1_1" index="1" disallow="pedestrian" speed="13.89" length="23.08" shape="658.34,161.26 651.39,160.45 646.56,160.43 641.78,161.24 634.97,162.90"/>
    </edge>
    <edge id=":881_3" function="internal">
        <lane id=":881_3_0" index="0" disallow="pedestrian" speed="8.68" length="4.12" shape="658.34,161.26 654.39,160.08"/>
    </edge>
    <edge id=":881_16" function="internal">
        <lane id=":881_16_0" index="0" disallow="pedestrian" speed="6.96" length="4.06" shape="652.40,167.78 652.16,168.24 651.60,171.74"/>
    </edge>
    <edge id=":881_17" function="internal">
        <lane id=":881_17_0" index="0" disallow="pedestrian" speed="8.68" length="16.35" shape="654.39,160.08 652.96,159.65 649.94,156.63 649.27,152.19 650.96,146.34"/>
    </edge>
    <edge id=":881_4" function="internal">
        <lane id=":881_4_0" index="0" disallow="pedestrian" speed="6.54" length="6.95" shape="653.89,147.62 653.21,150.40 653.87,152.54 655.34,153.65"/>
    </edge>
    <edge id=":881_5" function="internal">
        <lane id=":881_5_0" index="0" disallow="pedestrian" speed="13.89" length="24.62" shape="653.89,147.62 651.94,153.56 651.50,158.58 651.68,164.16 651.60,171.74"/>
        <lane id=":881_5_1" index="1" disallow="pedestrian" speed="13.89" length="24.62" shape="653.89,147.62 651.44,153.50 649.90,158.43 648.99,163.94 648.41,171.57"/>
    </edge>
    <edge id=":881_7" function="internal">
        <lane id=":881_7_0" index="0" disallow="pedestrian" speed="13.89" length="5.58" shape="653.89,147.62 651.10,152.45"/>
    </edge>
    <edge id=":881_18" function="internal">
        <lane id=":881_18_0" index="0" disallow="pedestrian" speed="6.54" length="4.11" shape="655.34,153.65 655.87,154.05 659.21,154.92"/>
    </edge>
    <edge id=":881_19" function="internal">
        <lane id=":881_19_0" index="0" disallow="pedestrian" speed="13.89" length="19.64" shape="651.10,152.45 650.76,153.04 646.56,157.39 641.30,160.68 634.97,162.90"/>
    </edge>
    <edge id=":881_8" function="internal">
        <lane id=":881_8_0" index="0" disallow="pedestrian" speed="12.91" length="15.32" shape="633.44,156.69 638.34,154.98 642.41,152.47 645.64,149.16 646.01,148.54"/>
    </edge>
    <edge id=":881_9" function="internal">
        <lane id=":881_9_0" index="0" disallow="pedestrian" speed="13.89" length="25.51" shape="633.44,156.69 640.96,154.86 646.23,153.99 651.55,154.02 659.21,154.92"/>
        <lane id=":881_9_1" index="1" disallow="pedestrian" speed="13.89" length="25.51" shape="634.20,159.79 641.37,158.05 646.40,157.21 651.47,157.23 658.77,158.09"/>
    </edge>
    <edge id=":881_11" function="internal">
        <lane id=":881_11_0" index="0" disallow="pedestrian" speed="9.10" length="5.10" shape="634.20,159.79 639.28,159.29"/>
    </edge>
    <edge id=":881_20" function="internal">
        <lane id=":881_20_0" index="0" disallow="pedestrian" speed="12.91" length="4.03" shape="646.01,148.54 648.03,145.06"/>
    </edge>
    <edge id=":881_21" function="internal">
        <lane id=":881_21_0" index="0" disallow="pedestrian" speed="9.10" length="17.77" shape="639.28,159.29 640.73,159.14 645.28,160.89 647.84,165.03 648.41,171.57"/>
    </edge>
    <edge id=":881_12" function="internal">
        <lane id=":881_12_0" index="0" disallow="pedestrian" speed="6.25" length="5.85" shape="642.02,171.22 641.77,168.33 640.63,166.49 639.90,166.21"/>
    </edge>
    <edge id=":881_13" function="internal">
        <lane id=":881_13_0" index="0" disallow="pedestrian" speed="13.89" length="26.53" shape="642.02,171.22 642.51,163.21 643.28,157.72 644.93,152.45 648.03,145.06"/>
        <lane id=":881_13_1" index="1" disallow="pedestrian" speed="13.89" length="26.53" shape="645.21,171.40 645.68,163.72 646.42,158.47 647.99,153.42 650.96,146.34"/>
    </edge>
    <edge id=":881_15" function="internal">
        <lane id=":881_15_0" index="0" disallow="pedestrian" speed="9.57" length="6.58" shape="645.21,171.40 646.37,164.92"/>
    </edge>
    <edge id=":881_22" function="internal">
        <lane id=":881_22_0" index="0" disallow="pedestrian" speed="6.25" length="4.27" shape="639.90,166.21 638.62,165.72 635.73,166.01"/>
    </edge>
    <edge id=":881_23" function="internal">
        <lane id=":881_23_0" index="0" disallow="pedestrian" speed="9.57" length="15.46" shape="646.37,164.92 649.01,160.54 653.15,158.26 658.77,158.09"/>
    </edge>
    <edge id=":881_c0" function="crossing" crossingEdges="1059 -1059">
        <lane id=":881_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="657.44,153.06 655.70,165.74" outlineShape="659.42,153.33 657.68,166.01 656.41,166.02 655.35,166.41 654.50,167.18 654.14,167.83 653.72,165.47 655.46,152.79 655.60,151.79 656.34,152.41 657.67,152.96"/>
    </edge>
    <edge id=":881_c1" function="crossing" crossingEdges="1061 -1061">
        <lane id=":881_c1_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="645.76,146.25 654.56,150.10" outlineShape="646.56,144.42 655.36,148.26 654.96,149.59 654.98,150.72 655.45,151.66 656.06,152.17 653.76,151.93 644.96,148.08 644.52,147.89 645.18,147.02"/>
    </edge>
    <edge id=":881_c2" function="crossing" crossingEdges="-1057 1057">
        <lane id=":881_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="638.06,167.08 635.00,154.66" outlineShape="636.11,167.56 633.05,155.13 636.18,154.16 636.86,153.84 636.94,154.18 640.00,166.61 640.06,168.67 639.47,167.89 638.62,167.46 637.50,167.35"/>
    </edge>
    <edge id=":881_c3" function="crossing" crossingEdges="-882 882">
        <lane id=":881_c3_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="653.31,169.83 640.53,169.14" outlineShape="653.20,171.83 640.32,171.13 640.37,169.73 640.06,168.65 639.47,167.89 638.62,167.46 640.64,167.14 653.42,167.84 654.12,167.88 653.86,168.35 653.42,169.90"/>
    </edge>
    <edge id=":881_w0" function="walkingarea">
        <lane id=":881_w0_0" index="0" allow="pedestrian" speed="2.78" length="4.43" width="4.00" shape="653.20,171.83 655.20,171.94 657.41,167.99 657.68,166.01 656.41,166.02 655.35,166.41 654.50,167.18 653.86,168.35 653.42,169.90"/>
    </edge>
    <edge id=":881_w1" function="walkingarea">
        <lane id=":881_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.93" width="4.00" shape="659.42,153.33 659.70,151.35 657.19,149.06 655.36,148.26 654.96,149.59 654.98,150.72 655.45,151.66 656.34,152.41 657.67,152.96"/>
    </edge>
    <edge id=":881_w2" function="walkingarea">
        <lane id=":881_w2_0" index="0" allow="pedestrian" speed="2.78" length="10.79" width="4.00" shape="646.56,144.42 644.73,143.62 632.58,153.19 633.05,155.13 636.18,154.16 638.95,152.86 641.38,151.24 643.45,149.29 645.18,147.02"/>
    </edge>
    <edge id=":881_w3" function="walkingarea">
        <lane id=":881_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.35" width="4.00" shape="636.11,167.56 636.59,169.50 638.42,171.02 640.42,171.13 640.37,169.73 640.06,168.65 639.47,167.89 638.62,167.46 637.50,167.35"/>
    </edge>
    <edge id=":894_w0" function="walkingarea">
        <lane id=":894_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.40" width="2.00" shape="97.38,551.62 95.75,550.47 104.23,556.49 102.60,555.34"/>
    </edge>
    <edge id=":936_0" function="internal">
        <lane id=":936_0_0" index="0" disallow="pedestrian" speed="10.17" length="9.93" shape="211.39,581.98 210.45,581.47 209.02,580.10 207.10,577.86 204.70,574.76"/>
    </edge>
    <edge id=":936_1" function="internal">
        <lane id=":936_1_0" index="0" disallow="pedestrian" speed="7.86" length="5.76" shape="207.26,572.84 208.25,573.93 209.39,574.75 210.68,575.32 212.12,575.62"/>
    </edge>
    <edge id=":936_c0" function="crossing" crossingEdges="-1165 1165">
        <lane id=":936_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="210.31,573.81 209.22,583.35" outlineShape="212.30,574.04 211.21,583.57 207.22,583.23 208.66,584.45 209.91,585.23 210.98,585.56 211.20,583.67 207.24,583.12 208.33,573.58 208.68,571.77 208.54,571.88 209.03,572.46 209.58,572.96 210.19,573.36 210.84,573.68 211.54,573.90"/>
    </edge>
    <edge id=":936_w0" function="walkingarea">
        <lane id=":936_w0_0" index="0" allow="pedestrian" speed="2.78" length="7.90" width="4.00" shape="203.42,575.72 201.82,576.92 203.80,579.47 205.60,581.57 207.22,583.23 208.66,584.45 209.91,585.23 210.98,585.56 211.21,583.57 210.42,583.29 209.42,582.59 208.22,581.49 206.82,579.98 205.22,578.05"/>
    </edge>
    <edge id=":936_w1" function="walkingarea">
        <lane id=":936_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.83" width="4.00" shape="212.30,574.04 212.53,572.05 210.14,570.68 208.54,571.88 209.03,572.46 209.58,572.96 210.19,573.36 210.84,573.68 211.54,573.90"/>
    </edge>

    <edge id="-1057" from="881" to="2" priority="-1">
        <lane id="-1057_0" index="0" allow="pedestrian" speed="13.89" length="71.11" width="2.00" shape="636.35,168.53 567.31,185.52"/>
        <lane id="-1057_1" index="1" disallow="pedestrian" speed="13.89" length="71.11" shape="635.73,166.01 566.69,183.00"/>
        <lane id="-1057_2" index="2" disallow="pedestrian" speed="13.89" length="71.11" shape="634.97,162.90 565.92,179.89"/>
    </edge>
    <edge id="-1059" from="1058" to="881" priority="-1">
        <lane id="-1059_0" index="0" allow="pedestrian" speed="13.89" length="67.10" width="2.00" shape="724.02,176.13 657.55,167.00"/>
        <lane id="-1059_1" index="1" disallow="pedestrian" speed="13.89" length="67.10" shape="724.38,173.56 657.90,164.43"/>
        <lane id="-1059_2" index="2" disallow="pedestrian" speed="13.89" length="67.10" shape="724.81,170.39 658.34,161.26"/>
    </edge>
    <edge id="-1061" from="1060" to="881" priority="-1">
        <lane id="-1061_0" index="0" allow="pedestrian" speed="13.89" length="64.90" width="2.00" shape="682.28,89.20 656.28,148.66"/>
        <lane id="-1061_1" index="1" disallow="pedestrian" speed="13.89" length="64.90" shape="679.90,88.16 653.89,147.62"/>
    </edge>
    <edge id="-1165" from="936" to="729" priority="-1">
        <lane id="-1165_0" index="0" allow="pedestrian" speed="13.89" length="74.75" width="2.00" shape="212.41,573.04 286.68,581.53"/>
        <lane id="-1165_1" index="1" disallow="pedestrian" speed="13.89" length="74.75" shape="212.12,575.62 286.38,584.11"/>
    </edge>
    <edge id="-1183" from="1182" to="729" priority="-1">
        <lane id="-1183_0" index="0" allow="pedestrian" speed="13.89" length="124.68" width="2.00" shape="360.08,714.07 304.90,602.27"/>
        <lane id="-1183_1" index="1" disallow="pedestrian" speed="13.89" length="124.68" shape="362.42,712.92 307.24,601.12"/>
    </edge>
    <edge id="-1235" from="1234" to="729" priority="-1">
        <lane id="-1235_0" index="0" allow="pedestrian" speed="13.89" length="81.56" width="2.00" shape="239.66,662.97 286.89,596.48"/>
        <lane id="-1235_1" index="1" disallow="pedestrian" speed="13.89" length="81.56" shape="241.78,664.48 289.01,597.99"/>
        <lane id="-1235_2" index="2" disallow="pedestrian" speed="13.89" length="81.56" shape="244.39,666.33 291.62,599.84"/>
    </edge>
    <edge id="-124" from="123" to="39" priority="-1">
        <lane id="-124_0" index="0" allow="pedestrian" speed="13.89" length="82.64" width="2.00" shape="392.62,465.81 472.17,488.19"/>
        <lane id="-124_1" index="1" disallow="pedestrian" speed="13.89" length="82.64" shape="391.92,468.32 471.47,490.69"/>
        <lane id="-124_2" index="2" disallow="pedestrian" speed="13.89" length="82.64" shape="391.05,471.40 470.60,493.77"/>
    </edge>
    <edge id="-1256" from="1255" to="284" priority="-1">
        <lane id="-1256_0" index="0" allow="pedestrian" speed="13.89" length="56.53" width="2.00" shape="390.62,738.36 442.81,716.64"/>
        <lane id="-1256_1" index="1" disallow="pedestrian" speed="13.89" length="56.53" shape="391.62,740.76 443.81,719.04"/>
    </edge>
    <edge id="-128" from="123" to="6" priority="-1">
        <lane id="-128_0" index="0" allow="pedestrian" speed="13.89" length="106.33" width="2.00" shape="378.98,453.82 438.39,365.63"/>
        <lane id="-128_1" index="1" disallow="pedestrian" speed="13.89" length="106.33" shape="381.14,455.28 440.54,367.09"/>
        <lane id="-128_2" index="2" disallow="pedestrian" speed="13.89" length="106.33" shape="383.79,457.06 443.20,368.87"/>
    </edge>
    <edge id="-131" from="130" to="45" priority="-1">
        <lane id="-131_0" index="0" allow="pedestrian" speed="13.89" length="112.14" width="2.00" shape="652.03,496.06 586.54,587.09"/>
        <lane id="-131_1" index="1" disallow="pedestrian" speed="13.89" length="112.14" shape="649.92,494.54 584.43,585.57"/>
    </edge>
    <edge id="-1330" from="1329" to="470" priority="-1">
        <lane id="-1330_0" index="0" allow="pedestrian" speed="13.89" length="82.09" width="2.00" shape="636.51,848.24 642.80,766.40"/>
        <lane id="-1330_1" index="1" disallow="pedestrian" speed="13.89" length="82.09" shape="639.10,848.44 645.40,766.60"/>
        <lane id="-1330_2" index="2" disallow="pedestrian" speed="13.89" length="82.09" shape="642.29,848.69 648.59,766.84"/>
    </edge>
    <edge id="-1355" from="1354" to="777" priority="-1">
        <lane id="-1355_0" index="0" allow="pedestrian" speed="13.89" length="66.34" width="2.00" shape="356.80,732.04 376.93,668.83"/>
        <lane id="-1355_1" index="1" disallow="pedestrian" speed="13.89" length="66.34" shape="359.27,732.83 379.41,669.62"/>
        <lane id="-1355_2" index="2" disallow="pedestrian" speed="13.89" length="66.34" shape="362.32,733.80 382.46,670.59"/>
    </edge>
    <edge id="-1356" from="284" to="777" priority="-1">
        <lane id="-1356_0" index="0" allow="pedestrian" speed="13.89" length="66.34" width="2.00" shape="443.35,712.91 391.73,671.23"/>
        <lane id="-1356_1" index="1" disallow="pedestrian" speed="13.89" length="66.34" shape="444.98,710.89 393.36,669.21"/>
    </edge>
    <edge id="-1362" from="1361" to="4" priority="-1">
        <lane id="-1362_0" index="0" allow="pedestrian" speed="13.89" length="84.97" width="2.00" shape="730.49,329.40 651.51,298.06"/>
        <lane id="-1362_1" index="1" disallow="pedestrian" speed="13.89" length="84.97" shape="731.45,326.99 652.47,295.64"/>
    </edge>
    <edge id="-1374" from="1373" to="758" priority="-1">
        <lane id="-1374_0" index="0" allow="pedestrian" speed="13.89" length="69.50" width="2.00" shape="463.52,-3.18 516.20,42.15"/>
        <lane id="-1374_1" index="1" disallow="pedestrian" speed="13.89" length="69.50" shape="461.82,-1.21 514.51,44.12"/>
    </edge>
    <edge id="-1382" from="1381" to="643" priority="-1">
        <lane id="-1382_0" index="0" allow="pedestrian" speed="13.89" length="122.57" width="2.00" shape="1033.11,903.86 969.77,798.92"/>
        <lane id="-1382_1" index="1" disallow="pedestrian" speed="13.89" length="122.57" shape="1035.34,902.52 972.00,797.58"/>
    </edge>
    <edge id="-1388" from="1361" to="281" priority="-1">
        <lane id="-1388_0" index="0" allow="pedestrian" speed="13.89" length="111.33" width="2.00" shape="744.92,331.71 811.15,421.20"/>
        <lane id="-1388_1" index="1" disallow="pedestrian" speed="13.89" length="111.33" shape="742.83,333.25 809.06,422.75"/>
    </edge>
    <edge id="-1393" from="1392" to="1255" priority="-1">
        <lane id="-1393_0" index="0" allow="pedestrian" speed="13.89" length="104.35" width="2.00" shape="275.11,807.77 362.34,750.51"/>
        <lane id="-1393_1" index="1" disallow="pedestrian" speed="13.89" length="104.35" shape="276.54,809.95 363.77,752.69"/>
        <lane id="-1393_2" index="2" disallow="pedestrian" speed="13.89" length="104.35" shape="278.29,812.62 365.53,755.36"/>
    </edge>
    <edge id="-1401" from="1400" to="1255" priority="-1">
        <lane id="-1401_0" index="0" allow="pedestrian" speed="13.89" length="80.20" width="2.00" shape="422.19,828.42 381.02,759.59"/>
        <lane id="-1401_1" index="1" disallow="pedestrian" speed="13.89" length="80.20" shape="424.42,827.08 383.25,758.26"/>
        <lane id="-1401_2" index="2" disallow="pedestrian" speed="13.89" length="80.20" shape="427.17,825.44 386.00,756.61"/>
    </edge>
    <edge id="-1406" from="1234" to="1354" priority="-1">
        <lane id="-1406_0" index="0" allow="pedestrian" speed="13.89" length="117.72" width="2.00" shape="252.02,672.98 353.01,733.47"/>
        <lane id="-1406_1" index="1" disallow="pedestrian" speed="13.89" length="117.72" shape="250.69,675.21 351.67,735.70"/>
        <lane id="-1406_2" index="2" disallow="pedestrian" speed="13.89" length="117.72" shape="249.04,677.95 350.03,738.45"/>
    </edge>
    <edge id="-141" from="140" to="45" priority="-1">
        <lane id="-141_0" index="0" allow="pedestrian" speed="13.89" length="60.94" width="2.00" shape="529.59,647.12 564.87,597.43"/>
        <lane id="-141_1" index="1" disallow="pedestrian" speed="13.89" length="60.94" shape="531.71,648.63 566.99,598.94"/>
        <lane id="-141_2" index="2" disallow="pedestrian" speed="13.89" length="60.94" shape="534.31,650.48 569.60,600.79"/>
    </edge>
    <edge id="-1413" from="1412" to="1361" priority="-1">
        <lane id="-1413_0" index="0" allow="pedestrian" speed="13.89" length="114.35" width="2.00" shape="815.42,232.46 747.57,324.51"/>
        <lane id="-1413_1" index="1" disallow="pedestrian" speed="13.89" length="114.35" shape="813.32,230.92 745.48,322.97"/>
        <lane id="-1413_2" index="2" disallow="pedestrian" speed="13.89" length="114.35" shape="810.75,229.02 742.90,321.07"/>
    </edge>
    <edge id="-151" from="150" to="130" priority="-1">
        <lane id="-151_0" index="0" allow="pedestrian" speed="13.89" length="120.74" width="2.00" shape="772.91,527.47 656.57,495.18"/>
        <lane id="-151_1" index="1" disallow="pedestrian" speed="13.89" length="120.74" shape="773.60,524.96 657.26,492.68"/>
        <lane id="-151_2" index="2" disallow="pedestrian" speed="13.89" length="120.74" shape="774.46,521.88 658.12,489.59"/>
    </edge>
    <edge id="-153" from="152" to="130" priority="-1">
        <lane id="-153_0" index="0" allow="pedestrian" speed="13.89" length="74.45" width="2.00" shape="650.97,403.82 657.11,478.01"/>
        <lane id="-153_1" index="1" disallow="pedestrian" speed="13.89" length="74.45" shape="648.38,404.03 654.52,478.23"/>
    </edge>
    <edge id="-17" from="16" to="1" priority="-1">
        <lane id="-17_0" index="0" allow="pedestrian" speed="13.89" length="57.74" width="2.00" shape="527.50,377.87 513.94,321.75"/>
        <lane id="-17_1" index="1" disallow="pedestrian" speed="13.89" length="57.74" shape="530.02,377.26 516.47,321.14"/>
        <lane id="-17_2" index="2" disallow="pedestrian" speed="13.89" length="57.74" shape="533.14,376.51 519.58,320.39"/>
    </edge>
    <edge id="-260" from="152" to="4" priority="-1">
        <lane id="-260_0" index="0" allow="pedestrian" speed="13.89" length="89.12" width="2.00" shape="641.63,389.92 636.81,300.93"/>
        <lane id="-260_1" index="1" disallow="pedestrian" speed="13.89" length="89.12" shape="644.23,389.78 639.41,300.79"/>
    </edge>
    <edge id="-264" from="263" to="150" priority="-1">
        <lane id="-264_0" index="0" allow="pedestrian" speed="13.89" length="107.98" width="2.00" shape="813.26,636.74 780.47,533.85"/>
        <lane id="-264_1" index="1" disallow="pedestrian" speed="13.89" length="107.98" shape="815.74,635.95 782.95,533.06"/>
        <lane id="-264_2" index="2" disallow="pedestrian" speed="13.89" length="107.98" shape="818.79,634.98 786.00,532.09"/>
    </edge>
    <edge id="-266" from="265" to="150" priority="-1">
        <lane id="-266_0" index="0" allow="pedestrian" speed="13.89" length="87.81" width="2.00" shape="882.89,524.94 795.11,527.04"/>
        <lane id="-266_1" index="1" disallow="pedestrian" speed="13.89" length="87.81" shape="882.83,522.34 795.05,524.44"/>
    </edge>
    <edge id="-282" from="281" to="150" priority="-1">
        <lane id="-282_0" index="0" allow="pedestrian" speed="13.89" length="82.72" width="2.00" shape="816.13,433.05 792.42,512.29"/>
        <lane id="-282_1" index="1" disallow="pedestrian" speed="13.89" length="82.72" shape="813.63,432.30 789.93,511.55"/>
    </edge>
    <edge id="-283" from="16" to="152" priority="-1">
        <lane id="-283_0" index="0" allow="pedestrian" speed="13.89" length="97.88" width="2.00" shape="541.89,377.66 638.61,392.65"/>
        <lane id="-283_1" index="1" disallow="pedestrian" speed="13.89" length="97.88" shape="541.49,380.23 638.21,395.22"/>
    </edge>
    <edge id="-285" from="284" to="140" priority="-1">
        <lane id="-285_0" index="0" allow="pedestrian" speed="13.89" length="71.55" width="2.00" shape="459.29,707.41 516.49,664.43"/>
        <lane id="-285_1" index="1" disallow="pedestrian" speed="13.89" length="71.55" shape="460.85,709.49 518.06,666.50"/>
    </edge>
    <edge id="-287" from="286" to="140" priority="-1">
        <lane id="-287_0" index="0" allow="pedestrian" speed="13.89" length="111.58" width="2.00" shape="555.29,783.58 529.07,675.12"/>
        <lane id="-287_1" index="1" disallow="pedestrian" speed="13.89" length="111.58" shape="557.81,782.97 531.60,674.51"/>
    </edge>
    <edge id="-3" from="2" to="1" priority="-1">
        <lane id="-3_0" index="0" allow="pedestrian" speed="13.89" length="110.48" width="2.00" shape="564.66,187.96 529.42,292.66"/>
        <lane id="-3_1" index="1" disallow="pedestrian" speed="13.89" length="110.48" shape="562.20,187.13 526.96,291.83"/>
        <lane id="-3_2" index="2" disallow="pedestrian" speed="13.89" length="110.48" shape="559.17,186.11 523.93,290.81"/>
    </edge>
    <edge id="-351" from="350" to="140" priority="-1">
        <lane id="-351_0" index="0" allow="pedestrian" speed="13.89" length="112.27" width="2.00" shape="653.63,688.64 542.99,669.57"/>
        <lane id="-351_1" index="1" disallow="pedestrian" speed="13.89" length="112.27" shape="654.07,686.08 543.43,667.01"/>
        <lane id="-351_2" index="2" disallow="pedestrian" speed="13.89" length="112.27" shape="654.62,682.92 543.97,663.86"/>
    </edge>
    <edge id="-363" from="362" to="6" priority="-1">
        <lane id="-363_0" index="0" allow="pedestrian" speed="13.89" length="84.11" width="2.00" shape="374.27,304.12 445.41,348.99"/>
        <lane id="-363_1" index="1" disallow="pedestrian" speed="13.89" length="84.11" shape="372.89,306.32 444.03,351.19"/>
        <lane id="-363_2" index="2" disallow="pedestrian" speed="13.89" length="84.11" shape="371.18,309.03 442.32,353.89"/>
    </edge>
    <edge id="-40" from="39" to="16" priority="-1">
        <lane id="-40_0" index="0" allow="pedestrian" speed="13.89" length="114.67" width="2.00" shape="479.52,487.32 526.87,382.89"/>
        <lane id="-40_1" index="1" disallow="pedestrian" speed="13.89" length="114.67" shape="481.88,488.40 529.24,383.96"/>
        <lane id="-40_2" index="2" disallow="pedestrian" speed="13.89" length="114.67" shape="484.80,489.72 532.15,385.28"/>
    </edge>
    <edge id="-46" from="45" to="39" priority="-1">
        <lane id="-46_0" index="0" allow="pedestrian" speed="13.89" length="111.42" width="2.00" shape="562.46,590.98 484.47,511.40"/>
        <lane id="-46_1" index="1" disallow="pedestrian" speed="13.89" length="111.42" shape="564.31,589.16 486.33,509.58"/>
        <lane id="-46_2" index="2" disallow="pedestrian" speed="13.89" length="111.42" shape="566.60,586.92 488.61,507.34"/>
    </edge>
    <edge id="-471" from="470" to="350" priority="-1">
        <lane id="-471_0" index="0" allow="pedestrian" speed="13.89" length="54.61" width="2.00" shape="645.39,745.69 656.02,692.12"/>
        <lane id="-471_1" index="1" disallow="pedestrian" speed="13.89" length="54.61" shape="647.94,746.19 658.57,692.63"/>
        <lane id="-471_2" index="2" disallow="pedestrian" speed="13.89" length="54.61" shape="651.08,746.82 661.71,693.25"/>
    </edge>
    <edge id="-473" from="472" to="350" priority="-1">
        <lane id="-473_0" index="0" allow="pedestrian" speed="13.89" length="68.39" width="2.00" shape="726.33,643.53 671.23,684.04"/>
        <lane id="-473_1" index="1" disallow="pedestrian" speed="13.89" length="68.39" shape="724.79,641.43 669.69,681.94"/>
    </edge>
    <edge id="-479" from="478" to="362" priority="-1">
        <lane id="-479_0" index="0" allow="pedestrian" speed="13.89" length="72.39" width="2.00" shape="301.79,245.87 355.93,293.93"/>
        <lane id="-479_1" index="1" disallow="pedestrian" speed="13.89" length="72.39" shape="300.06,247.81 354.20,295.87"/>
    </edge>
    <edge id="-48" from="47" to="39" priority="-1">
        <lane id="-48_0" index="0" allow="pedestrian" speed="13.89" length="109.12" width="2.00" shape="391.48,582.76 469.10,506.06"/>
        <lane id="-48_1" index="1" disallow="pedestrian" speed="13.89" length="109.12" shape="393.30,584.61 470.92,507.91"/>
    </edge>
    <edge id="-481" from="480" to="362" priority="-1">
        <lane id="-481_0" index="0" allow="pedestrian" speed="13.89" length="115.98" width="2.00" shape="259.00,379.88 351.03,309.31"/>
        <lane id="-481_1" index="1" disallow="pedestrian" speed="13.89" length="115.98" shape="260.58,381.95 352.61,311.37"/>
    </edge>
    <edge id="-489" from="488" to="362" priority="-1">
        <lane id="-489_0" index="0" allow="pedestrian" speed="13.89" length="99.99" width="2.00" shape="410.01,205.31 373.53,298.41"/>
        <lane id="-489_1" index="1" disallow="pedestrian" speed="13.89" length="99.99" shape="407.59,204.37 371.11,297.46"/>
        <lane id="-489_2" index="2" disallow="pedestrian" speed="13.89" length="99.99" shape="404.61,203.20 368.13,296.30"/>
    </edge>
    <edge id="-490" from="472" to="263" priority="-1">
        <lane id="-490_0" index="0" allow="pedestrian" speed="13.89" length="83.53" width="2.00" shape="727.47,634.95 810.86,639.83"/>
        <lane id="-490_1" index="1" disallow="pedestrian" speed="13.89" length="83.53" shape="727.32,637.54 810.71,642.42"/>
    </edge>
    <edge id="-492" from="491" to="263" priority="-1">
        <lane id="-492_0" index="0" allow="pedestrian" speed="13.89" length="116.61" width="2.00" shape="848.86,765.96 821.19,652.67"/>
        <lane id="-492_1" index="1" disallow="pedestrian" speed="13.89" length="116.61" shape="851.38,765.34 823.72,652.06"/>
    </edge>
    <edge id="-5" from="4" to="1" priority="-1">
        <lane id="-5_0" index="0" allow="pedestrian" speed="13.89" length="99.49" width="2.00" shape="632.41,297.61 533.73,310.29"/>
        <lane id="-5_1" index="1" disallow="pedestrian" speed="13.89" length="99.49" shape="632.07,295.03 533.40,307.71"/>
        <lane id="-5_2" index="2" disallow="pedestrian" speed="13.89" length="99.49" shape="631.67,291.85 532.99,304.54"/>
    </edge>
    <edge id="-504" from="503" to="263" priority="-1">
        <lane id="-504_0" index="0" allow="pedestrian" speed="13.89" length="68.29" width="2.00" shape="897.54,629.54 831.53,647.02"/>
        <lane id="-504_1" index="1" disallow="pedestrian" speed="13.89" length="68.29" shape="896.88,627.03 830.86,644.51"/>
    </edge>
    <edge id="-609" from="470" to="286" priority="-1">
        <lane id="-609_0" index="0" allow="pedestrian" speed="13.89" length="72.96" width="2.00" shape="639.73,764.17 572.38,792.25"/>
        <lane id="-609_1" index="1" disallow="pedestrian" speed="13.89" length="72.96" shape="638.73,761.78 571.38,789.85"/>
    </edge>
    <edge id="-619" from="618" to="480" priority="-1">
        <lane id="-619_0" index="0" allow="pedestrian" speed="13.89" length="78.19" width="2.00" shape="271.36,475.10 251.04,399.60"/>
        <lane id="-619_1" index="1" disallow="pedestrian" speed="13.89" length="78.19" shape="273.87,474.42 253.55,398.92"/>
    </edge>
    <edge id="-623" from="622" to="480" priority="-1">
        <lane id="-623_0" index="0" allow="pedestrian" speed="13.89" length="120.81" width="2.00" shape="126.96,413.75 244.17,384.47"/>
        <lane id="-623_1" index="1" disallow="pedestrian" speed="13.89" length="120.81" shape="127.59,416.27 244.80,386.99"/>
        <lane id="-623_2" index="2" disallow="pedestrian" speed="13.89" length="120.81" shape="128.37,419.37 245.58,390.09"/>
    </edge>
    <edge id="-625" from="624" to="488" priority="-1">
        <lane id="-625_0" index="0" allow="pedestrian" speed="13.89" length="86.26" width="2.00" shape="477.71,151.06 410.32,204.90"/>
        <lane id="-625_1" index="1" disallow="pedestrian" speed="13.89" length="86.26" shape="476.09,149.03 408.69,202.87"/>
        <lane id="-625_2" index="2" disallow="pedestrian" speed="13.89" length="86.26" shape="474.09,146.53 406.70,200.37"/>
    </edge>
    <edge id="-630" from="629" to="491" priority="-1">
        <lane id="-630_0" index="0" allow="pedestrian" speed="13.89" length="97.87" width="2.00" shape="821.01,878.45 845.12,783.60"/>
        <lane id="-630_1" index="1" disallow="pedestrian" speed="13.89" length="97.87" shape="823.53,879.09 847.64,784.24"/>
        <lane id="-630_2" index="2" disallow="pedestrian" speed="13.89" length="97.87" shape="826.63,879.88 850.74,785.03"/>
    </edge>
    <edge id="-644" from="643" to="491" priority="-1">
        <lane id="-644_0" index="0" allow="pedestrian" speed="13.89" length="107.41" width="2.00" shape="966.79,796.96 860.39,782.30"/>
        <lane id="-644_1" index="1" disallow="pedestrian" speed="13.89" length="107.41" shape="967.14,794.38 860.74,779.72"/>
        <lane id="-644_2" index="2" disallow="pedestrian" speed="13.89" length="107.41" shape="967.58,791.21 861.18,776.55"/>
    </edge>
    <edge id="-694" from="693" to="491" priority="-1">
        <lane id="-694_0" index="0" allow="pedestrian" speed="13.89" length="115.09" width="2.00" shape="729.60,756.22 844.02,768.67"/>
        <lane id="-694_1" index="1" disallow="pedestrian" speed="13.89" length="115.09" shape="729.32,758.81 843.74,771.26"/>
    </edge>
    <edge id="-695" from="265" to="503" priority="-1">
        <lane id="-695_0" index="0" allow="pedestrian" speed="13.89" length="85.62" width="2.00" shape="897.20,525.80 908.54,610.66"/>
        <lane id="-695_1" index="1" disallow="pedestrian" speed="13.89" length="85.62" shape="894.63,526.15 905.97,611.01"/>
    </edge>
    <edge id="-7" from="6" to="1" priority="-1">
        <lane id="-7_0" index="0" allow="pedestrian" speed="13.89" length="62.66" width="2.00" shape="454.81,351.84 502.88,311.65"/>
        <lane id="-7_1" index="1" disallow="pedestrian" speed="13.89" length="62.66" shape="456.47,353.83 504.55,313.65"/>
    </edge>
    <edge id="-703" from="702" to="503" priority="-1">
        <lane id="-703_0" index="0" allow="pedestrian" speed="13.89" length="75.12" width="2.00" shape="915.67,707.16 903.37,633.05"/>
        <lane id="-703_1" index="1" disallow="pedestrian" speed="13.89" length="75.12" shape="918.23,706.73 905.93,632.62"/>
    </edge>
    <edge id="-711" from="710" to="503" priority="-1">
        <lane id="-711_0" index="0" allow="pedestrian" speed="13.89" length="102.64" width="2.00" shape="1013.21,590.00 917.30,626.56"/>
        <lane id="-711_1" index="1" disallow="pedestrian" speed="13.89" length="102.64" shape="1012.28,587.58 916.37,624.14"/>
        <lane id="-711_2" index="2" disallow="pedestrian" speed="13.89" length="102.64" shape="1011.14,584.59 915.23,621.14"/>
    </edge>
    <edge id="-719" from="618" to="123" priority="-1">
        <lane id="-719_0" index="0" allow="pedestrian" speed="13.89" length="86.87" width="2.00" shape="284.80,475.05 370.79,462.74"/>
        <lane id="-719_1" index="1" disallow="pedestrian" speed="13.89" length="86.87" shape="285.17,477.62 371.16,465.31"/>
        <lane id="-719_2" index="2" disallow="pedestrian" speed="13.89" length="86.87" shape="285.62,480.79 371.61,468.48"/>
    </edge>
    <edge id="-730" from="729" to="618" priority="-1">
        <lane id="-730_0" index="0" allow="pedestrian" speed="13.89" length="85.43" width="2.00" shape="292.72,578.97 273.25,495.79"/>
        <lane id="-730_1" index="1" disallow="pedestrian" speed="13.89" length="85.43" shape="295.25,578.38 275.78,495.20"/>
        <lane id="-730_2" index="2" disallow="pedestrian" speed="13.89" length="85.43" shape="298.36,577.65 278.89,494.47"/>
    </edge>
    <edge id="-734" from="733" to="622" priority="-1">
        <lane id="-734_0" index="0" allow="pedestrian" speed="13.89" length="60.05" width="2.00" shape="138.72,488.30 119.78,431.32"/>
        <lane id="-734_1" index="1" disallow="pedestrian" speed="13.89" length="60.05" shape="141.19,487.48 122.25,430.50"/>
    </edge>
    <edge id="-738" from="737" to="622" priority="-1">
        <lane id="-738_0" index="0" allow="pedestrian" speed="13.89" length="113.61" width="2.00" shape="-1.24,436.02 110.78,417.06"/>
        <lane id="-738_1" index="1" disallow="pedestrian" speed="13.89" length="113.61" shape="-0.80,438.59 111.21,419.62"/>
        <lane id="-738_2" index="2" disallow="pedestrian" speed="13.89" length="113.61" shape="-0.27,441.74 111.74,422.78"/>
    </edge>
    <edge id="-742" from="741" to="622" priority="-1">
        <lane id="-742_0" index="0" allow="pedestrian" speed="13.89" length="85.42" width="2.00" shape="85.87,331.97 120.37,410.11"/>
        <lane id="-742_1" index="1" disallow="pedestrian" speed="13.89" length="85.42" shape="83.49,333.02 117.99,411.16"/>
    </edge>
    <edge id="-743" from="2" to="624" priority="-1">
        <lane id="-743_0" index="0" allow="pedestrian" speed="13.89" length="69.56" width="2.00" shape="549.56,179.19 488.22,146.38"/>
        <lane id="-743_1" index="1" disallow="pedestrian" speed="13.89" length="69.56" shape="550.78,176.90 489.45,144.09"/>
    </edge>
    <edge id="-749" from="748" to="624" priority="-1">
        <lane id="-749_0" index="0" allow="pedestrian" speed="13.89" length="84.15" width="2.00" shape="418.23,67.04 477.03,127.23"/>
        <lane id="-749_1" index="1" disallow="pedestrian" speed="13.89" length="84.15" shape="416.37,68.85 475.17,129.05"/>
    </edge>
    <edge id="-759" from="758" to="624" priority="-1">
        <lane id="-759_0" index="0" allow="pedestrian" speed="13.89" length="78.01" width="2.00" shape="520.35,58.59 492.44,131.44"/>
        <lane id="-759_1" index="1" disallow="pedestrian" speed="13.89" length="78.01" shape="517.92,57.66 490.01,130.51"/>
        <lane id="-759_2" index="2" disallow="pedestrian" speed="13.89" length="78.01" shape="514.93,56.51 487.02,129.36"/>
    </edge>
    <edge id="-762" from="761" to="629" priority="-1">
        <lane id="-762_0" index="0" allow="pedestrian" speed="13.89" length="70.51" width="2.00" shape="758.08,928.11 816.94,889.29"/>
        <lane id="-762_1" index="1" disallow="pedestrian" speed="13.89" length="70.51" shape="759.51,930.28 818.37,891.46"/>
    </edge>
    <edge id="-764" from="763" to="629" priority="-1">
        <lane id="-764_0" index="0" allow="pedestrian" speed="13.89" length="78.58" width="2.00" shape="887.27,950.96 829.78,897.38"/>
        <lane id="-764_1" index="1" disallow="pedestrian" speed="13.89" length="78.58" shape="889.04,949.06 831.56,895.48"/>
    </edge>
    <edge id="-766" from="470" to="693" priority="-1">
        <lane id="-766_0" index="0" allow="pedestrian" speed="13.89" length="63.91" width="2.00" shape="661.72,751.41 725.47,755.85"/>
        <lane id="-766_1" index="1" disallow="pedestrian" speed="13.89" length="63.91" shape="661.54,754.00 725.29,758.45"/>
    </edge>
    <edge id="-776" from="729" to="47" priority="-1">
        <lane id="-776_0" index="0" allow="pedestrian" speed="13.89" length="68.69" width="2.00" shape="314.64,583.60 383.32,585.08"/>
        <lane id="-776_1" index="1" disallow="pedestrian" speed="13.89" length="68.69" shape="314.59,586.20 383.27,587.68"/>
    </edge>
    <edge id="-778" from="777" to="47" priority="-1">
        <lane id="-778_0" index="0" allow="pedestrian" speed="13.89" length="46.73" width="2.00" shape="383.50,646.43 385.94,599.77"/>
        <lane id="-778_1" index="1" disallow="pedestrian" speed="13.89" length="46.73" shape="386.10,646.57 388.54,599.91"/>
    </edge>
    <edge id="-882" from="881" to="4" priority="-1">
        <lane id="-882_0" index="0" allow="pedestrian" speed="13.89" length="108.82" width="2.00" shape="654.20,171.89 648.26,280.55"/>
        <lane id="-882_1" index="1" disallow="pedestrian" speed="13.89" length="108.82" shape="651.60,171.74 645.66,280.40"/>
        <lane id="-882_2" index="2" disallow="pedestrian" speed="13.89" length="108.82" shape="648.41,171.57 642.47,280.23"/>
    </edge>
    <edge id="-895" from="894" to="733" priority="-1">
        <lane id="-895_0" index="0" allow="pedestrian" speed="13.89" length="67.09" width="2.00" shape="96.57,551.05 135.46,496.38"/>
        <lane id="-895_1" index="1" disallow="pedestrian" speed="13.89" length="67.09" shape="98.69,552.55 137.58,497.88"/>
    </edge>
    <edge id="-937" from="936" to="733" priority="-1">
        <lane id="-937_0" index="0" allow="pedestrian" speed="13.89" length="93.90" width="2.00" shape="202.62,576.32 146.28,501.19"/>
        <lane id="-937_1" index="1" disallow="pedestrian" speed="13.89" length="93.90" shape="204.70,574.76 148.36,499.63"/>
    </edge>
    <edge id="1057" from="2" to="881" priority="-1">
        <lane id="1057_0" index="0" allow="pedestrian" speed="13.89" length="71.11" width="2.00" shape="563.77,171.15 632.82,154.16"/>
        <lane id="1057_1" index="1" disallow="pedestrian" speed="13.89" length="71.11" shape="564.39,173.68 633.44,156.69"/>
        <lane id="1057_2" index="2" disallow="pedestrian" speed="13.89" length="71.11" shape="565.16,176.79 634.20,159.79"/>
    </edge>
    <edge id="1059" from="881" to="1058" priority="-1">
        <lane id="1059_0" index="0" allow="pedestrian" speed="13.89" length="67.10" width="2.00" shape="659.56,152.34 726.04,161.47"/>
        <lane id="1059_1" index="1" disallow="pedestrian" speed="13.89" length="67.10" shape="659.21,154.92 725.68,164.04"/>
        <lane id="1059_2" index="2" disallow="pedestrian" speed="13.89" length="67.10" shape="658.77,158.09 725.25,167.21"/>
    </edge>
    <edge id="1061" from="881" to="1060" priority="-1">
        <lane id="1061_0" index="0" allow="pedestrian" speed="13.89" length="64.90" width="2.00" shape="645.65,144.02 671.65,84.56"/>
        <lane id="1061_1" index="1" disallow="pedestrian" speed="13.89" length="64.90" shape="648.03,145.06 674.03,85.60"/>
        <lane id="1061_2" index="2" disallow="pedestrian" speed="13.89" length="64.90" shape="650.96,146.34 676.96,86.88"/>
    </edge>
    <edge id="1165" from="729" to="936" priority="-1">
        <lane id="1165_0" index="0" allow="pedestrian" speed="13.89" length="74.75" width="2.00" shape="285.36,593.05 211.10,584.57"/>
        <lane id="1165_1" index="1" disallow="pedestrian" speed="13.89" length="74.75" shape="285.66,590.47 211.39,581.98"/>
        <lane id="1165_2" index="2" disallow="pedestrian" speed="13.89" length="74.75" shape="286.02,587.29 211.75,578.80"/>
    </edge>
    <edge id="1183" from="729" to="1182" priority="-1">
        <lane id="1183_0" index="0" allow="pedestrian" speed="13.89" length="124.68" width="2.00" shape="312.44,598.55 367.62,710.35"/>
        <lane id="1183_1" index="1" disallow="pedestrian" speed="13.89" length="124.68" shape="310.11,599.70 365.28,711.50"/>
    </edge>
    <edge id="1235" from="729" to="1234" priority="-1">
        <lane id="1235_0" index="0" allow="pedestrian" speed="13.89" length="81.56" width="2.00" shape="298.96,605.05 251.72,671.54"/>
        <lane id="1235_1" index="1" disallow="pedestrian" speed="13.89" length="81.56" shape="296.84,603.55 249.60,670.04"/>
        <lane id="1235_2" index="2" disallow="pedestrian" speed="13.89" length="81.56" shape="294.23,601.69 246.99,668.18"/>
    </edge>
    <edge id="124" from="39" to="123" priority="-1">
        <lane id="124_0" index="0" allow="pedestrian" speed="13.89" length="82.64" width="2.00" shape="468.16,502.44 388.61,480.06"/>
        <lane id="124_1" index="1" disallow="pedestrian" speed="13.89" length="82.64" shape="468.87,499.94 389.32,477.56"/>
        <lane id="124_2" index="2" disallow="pedestrian" speed="13.89" length="82.64" shape="469.73,496.85 390.18,474.48"/>
    </edge>
    <edge id="1256" from="284" to="1255" priority="-1">
        <lane id="1256_0" index="0" allow="pedestrian" speed="13.89" length="56.53" width="2.00" shape="446.04,724.39 393.85,746.12"/>
        <lane id="1256_1" index="1" disallow="pedestrian" speed="13.89" length="56.53" shape="445.04,721.99 392.85,743.72"/>
    </edge>
    <edge id="128" from="6" to="123" priority="-1">
        <lane id="128_0" index="0" allow="pedestrian" speed="13.89" length="106.33" width="2.00" shape="450.66,373.90 391.25,462.09"/>
        <lane id="128_1" index="1" disallow="pedestrian" speed="13.89" length="106.33" shape="448.51,372.45 389.10,460.64"/>
        <lane id="128_2" index="2" disallow="pedestrian" speed="13.89" length="106.33" shape="445.85,370.66 386.44,458.85"/>
    </edge>
    <edge id="131" from="45" to="130" priority="-1">
        <lane id="131_0" index="0" allow="pedestrian" speed="13.89" length="112.14" width="2.00" shape="577.12,580.31 642.62,489.29"/>
        <lane id="131_1" index="1" disallow="pedestrian" speed="13.89" length="112.14" shape="579.23,581.83 644.73,490.81"/>
        <lane id="131_2" index="2" disallow="pedestrian" speed="13.89" length="112.14" shape="581.83,583.70 647.33,492.67"/>
    </edge>
    <edge id="1330" from="470" to="1329" priority="-1">
        <lane id="1330_0" index="0" allow="pedestrian" speed="13.89" length="82.09" width="2.00" shape="657.56,767.53 651.27,849.38"/>
        <lane id="1330_1" index="1" disallow="pedestrian" speed="13.89" length="82.09" shape="654.97,767.33 648.68,849.18"/>
        <lane id="1330_2" index="2" disallow="pedestrian" speed="13.89" length="82.09" shape="651.78,767.09 645.49,848.93"/>
    </edge>
    <edge id="1355" from="777" to="1354" priority="-1">
        <lane id="1355_0" index="0" allow="pedestrian" speed="13.89" length="66.34" width="2.00" shape="387.99,672.35 367.85,735.56"/>
        <lane id="1355_1" index="1" disallow="pedestrian" speed="13.89" length="66.34" shape="385.51,671.56 365.37,734.77"/>
    </edge>
    <edge id="1356" from="777" to="284" priority="-1">
        <lane id="1356_0" index="0" allow="pedestrian" speed="13.89" length="66.34" width="2.00" shape="399.02,662.21 450.64,703.89"/>
        <lane id="1356_1" index="1" disallow="pedestrian" speed="13.89" length="66.34" shape="397.39,664.23 449.00,705.91"/>
        <lane id="1356_2" index="2" disallow="pedestrian" speed="13.89" length="66.34" shape="395.38,666.72 446.99,708.40"/>
    </edge>
    <edge id="1362" from="4" to="1361" priority="-1">
        <lane id="1362_0" index="0" allow="pedestrian" speed="13.89" length="84.97" width="2.00" shape="655.79,287.28 734.77,318.62"/>
        <lane id="1362_1" index="1" disallow="pedestrian" speed="13.89" length="84.97" shape="654.83,289.69 733.81,321.04"/>
        <lane id="1362_2" index="2" disallow="pedestrian" speed="13.89" length="84.97" shape="653.65,292.67 732.63,324.01"/>
    </edge>
    <edge id="1374" from="758" to="1373" priority="-1">
        <lane id="1374_0" index="0" allow="pedestrian" speed="13.89" length="69.50" width="2.00" shape="508.63,50.94 455.95,5.61"/>
        <lane id="1374_1" index="1" disallow="pedestrian" speed="13.89" length="69.50" shape="510.33,48.97 457.65,3.64"/>
        <lane id="1374_2" index="2" disallow="pedestrian" speed="13.89" length="69.50" shape="512.42,46.55 459.74,1.21"/>
    </edge>
    <edge id="1382" from="643" to="1381" priority="-1">
        <lane id="1382_0" index="0" allow="pedestrian" speed="13.89" length="122.57" width="2.00" shape="976.96,794.58 1040.31,899.52"/>
        <lane id="1382_1" index="1" disallow="pedestrian" speed="13.89" length="122.57" shape="974.73,795.93 1038.08,900.86"/>
    </edge>
    <edge id="1388" from="281" to="1361" priority="-1">
        <lane id="1388_0" index="0" allow="pedestrian" speed="13.89" length="111.33" width="2.00" shape="804.40,426.20 738.17,336.70"/>
        <lane id="1388_1" index="1" disallow="pedestrian" speed="13.89" length="111.33" shape="806.49,424.65 740.26,335.16"/>
    </edge>
    <edge id="1393" from="1255" to="1392" priority="-1">
        <lane id="1393_0" index="0" allow="pedestrian" speed="13.89" length="104.35" width="2.00" shape="370.47,762.88 283.23,820.15"/>
        <lane id="1393_1" index="1" disallow="pedestrian" speed="13.89" length="104.35" shape="369.04,760.71 281.80,817.97"/>
        <lane id="1393_2" index="2" disallow="pedestrian" speed="13.89" length="104.35" shape="367.28,758.04 280.05,815.30"/>
    </edge>
    <edge id="1401" from="1255" to="1400" priority="-1">
        <lane id="1401_0" index="0" allow="pedestrian" speed="13.89" length="80.20" width="2.00" shape="393.72,751.99 434.89,820.82"/>
        <lane id="1401_1" index="1" disallow="pedestrian" speed="13.89" length="80.20" shape="391.49,753.33 432.66,822.16"/>
        <lane id="1401_2" index="2" disallow="pedestrian" speed="13.89" length="80.20" shape="388.75,754.97 429.91,823.80"/>
    </edge>
    <edge id="1406" from="1354" to="1234" priority="-1">
        <lane id="1406_0" index="0" allow="pedestrian" speed="13.89" length="117.72" width="2.00" shape="345.40,746.17 244.42,685.68"/>
        <lane id="1406_1" index="1" disallow="pedestrian" speed="13.89" length="117.72" shape="346.74,743.94 245.75,683.44"/>
        <lane id="1406_2" index="2" disallow="pedestrian" speed="13.89" length="117.72" shape="348.38,741.19 247.40,680.70"/>
    </edge>
    <edge id="141" from="45" to="140" priority="-1">
        <lane id="141_0" index="0" allow="pedestrian" speed="13.89" length="60.94" width="2.00" shape="574.33,604.15 539.04,653.84"/>
        <lane id="141_1" index="1" disallow="pedestrian" speed="13.89" length="60.94" shape="572.21,602.64 536.92,652.33"/>
    </edge>
    <edge id="1413" from="1361" to="1412" priority="-1">
        <lane id="1413_0" index="0" allow="pedestrian" speed="13.89" length="114.35" width="2.00" shape="738.23,317.63 806.08,225.58"/>
        <lane id="1413_1" index="1" disallow="pedestrian" speed="13.89" length="114.35" shape="740.32,319.17 808.17,227.12"/>
    </edge>
    <edge id="151" from="130" to="150" priority="-1">
        <lane id="151_0" index="0" allow="pedestrian" speed="13.89" length="120.74" width="2.00" shape="659.67,484.00 776.01,516.29"/>
        <lane id="151_1" index="1" disallow="pedestrian" speed="13.89" length="120.74" shape="658.98,486.51 775.31,518.79"/>
    </edge>
    <edge id="153" from="130" to="152" priority="-1">
        <lane id="153_0" index="0" allow="pedestrian" speed="13.89" length="74.45" width="2.00" shape="648.74,478.71 642.60,404.51"/>
        <lane id="153_1" index="1" disallow="pedestrian" speed="13.89" length="74.45" shape="651.33,478.49 645.19,404.30"/>
    </edge>
    <edge id="17" from="1" to="16" priority="-1">
        <lane id="17_0" index="0" allow="pedestrian" speed="13.89" length="57.74" width="2.00" shape="525.22,319.02 538.77,375.15"/>
        <lane id="17_1" index="1" disallow="pedestrian" speed="13.89" length="57.74" shape="522.69,319.64 536.25,375.76"/>
    </edge>
    <edge id="260" from="4" to="152" priority="-1">
        <lane id="260_0" index="0" allow="pedestrian" speed="13.89" length="89.12" width="2.00" shape="648.40,300.30 653.21,389.29"/>
        <lane id="260_1" index="1" disallow="pedestrian" speed="13.89" length="89.12" shape="645.80,300.44 650.62,389.43"/>
        <lane id="260_2" index="2" disallow="pedestrian" speed="13.89" length="89.12" shape="642.60,300.61 647.42,389.60"/>
    </edge>
    <edge id="264" from="150" to="263" priority="-1">
        <lane id="264_0" index="0" allow="pedestrian" speed="13.89" length="107.98" width="2.00" shape="791.53,530.33 824.31,633.21"/>
        <lane id="264_1" index="1" disallow="pedestrian" speed="13.89" length="107.98" shape="789.05,531.12 821.84,634.00"/>
    </edge>
    <edge id="266" from="150" to="265" priority="-1">
        <lane id="266_0" index="0" allow="pedestrian" speed="13.89" length="87.81" width="2.00" shape="794.83,515.45 882.62,513.34"/>
        <lane id="266_1" index="1" disallow="pedestrian" speed="13.89" length="87.81" shape="794.89,518.05 882.68,515.94"/>
        <lane id="266_2" index="2" disallow="pedestrian" speed="13.89" length="87.81" shape="794.97,521.25 882.76,519.14"/>
    </edge>
    <edge id="282" from="150" to="281" priority="-1">
        <lane id="282_0" index="0" allow="pedestrian" speed="13.89" length="82.72" width="2.00" shape="781.31,508.97 805.01,429.72"/>
        <lane id="282_1" index="1" disallow="pedestrian" speed="13.89" length="82.72" shape="783.80,509.71 807.50,430.47"/>
        <lane id="282_2" index="2" disallow="pedestrian" speed="13.89" length="82.72" shape="786.87,510.63 810.57,431.38"/>
    </edge>
    <edge id="283" from="152" to="16" priority="-1">
        <lane id="283_0" index="0" allow="pedestrian" speed="13.89" length="97.88" width="2.00" shape="637.33,400.95 540.60,385.96"/>
        <lane id="283_1" index="1" disallow="pedestrian" speed="13.89" length="97.88" shape="637.72,398.38 541.00,383.40"/>
    </edge>
    <edge id="285" from="140" to="284" priority="-1">
        <lane id="285_0" index="0" allow="pedestrian" speed="13.89" length="71.55" width="2.00" shape="521.54,671.14 464.34,714.13"/>
        <lane id="285_1" index="1" disallow="pedestrian" speed="13.89" length="71.55" shape="519.98,669.06 462.78,712.05"/>
    </edge>
    <edge id="287" from="140" to="286" priority="-1">
        <lane id="287_0" index="0" allow="pedestrian" speed="13.89" length="111.58" width="2.00" shape="540.35,672.40 566.56,780.85"/>
        <lane id="287_1" index="1" disallow="pedestrian" speed="13.89" length="111.58" shape="537.82,673.01 564.03,781.47"/>
        <lane id="287_2" index="2" disallow="pedestrian" speed="13.89" length="111.58" shape="534.71,673.76 560.92,782.22"/>
    </edge>
    <edge id="3" from="1" to="2" priority="-1">
        <lane id="3_0" index="0" allow="pedestrian" speed="13.89" length="110.48" width="2.00" shape="515.40,287.94 550.64,183.24"/>
        <lane id="3_1" index="1" disallow="pedestrian" speed="13.89" length="110.48" shape="517.86,288.77 553.10,184.06"/>
        <lane id="3_2" index="2" disallow="pedestrian" speed="13.89" length="110.48" shape="520.89,289.79 556.13,185.09"/>
    </edge>
    <edge id="351" from="140" to="350" priority="-1">
        <lane id="351_0" index="0" allow="pedestrian" speed="13.89" length="112.27" width="2.00" shape="544.96,658.14 655.60,677.21"/>
        <lane id="351_1" index="1" disallow="pedestrian" speed="13.89" length="112.27" shape="544.52,660.70 655.16,679.77"/>
    </edge>
    <edge id="363" from="6" to="362" priority="-1">
        <lane id="363_0" index="0" allow="pedestrian" speed="13.89" length="84.11" width="2.00" shape="437.52,361.50 366.38,316.64"/>
        <lane id="363_1" index="1" disallow="pedestrian" speed="13.89" length="84.11" shape="438.91,359.31 367.76,314.44"/>
        <lane id="363_2" index="2" disallow="pedestrian" speed="13.89" length="84.11" shape="440.61,356.60 369.47,311.73"/>
    </edge>
    <edge id="40" from="16" to="39" priority="-1">
        <lane id="40_0" index="0" allow="pedestrian" speed="13.89" length="114.67" width="2.00" shape="537.44,387.68 490.08,492.11"/>
        <lane id="40_1" index="1" disallow="pedestrian" speed="13.89" length="114.67" shape="535.07,386.60 487.71,491.04"/>
    </edge>
    <edge id="46" from="39" to="45" priority="-1">
        <lane id="46_0" index="0" allow="pedestrian" speed="13.89" length="111.42" width="2.00" shape="495.04,501.04 573.03,580.62"/>
        <lane id="46_1" index="1" disallow="pedestrian" speed="13.89" length="111.42" shape="493.18,502.86 571.17,582.44"/>
        <lane id="46_2" index="2" disallow="pedestrian" speed="13.89" length="111.42" shape="490.90,505.10 568.89,584.68"/>
    </edge>
    <edge id="471" from="350" to="470" priority="-1">
        <lane id="471_0" index="0" allow="pedestrian" speed="13.89" length="54.61" width="2.00" shape="667.40,694.38 656.77,747.95"/>
        <lane id="471_1" index="1" disallow="pedestrian" speed="13.89" length="54.61" shape="664.85,693.87 654.22,747.44"/>
    </edge>
    <edge id="473" from="350" to="472" priority="-1">
        <lane id="473_0" index="0" allow="pedestrian" speed="13.89" length="68.39" width="2.00" shape="666.26,677.27 721.35,636.76"/>
        <lane id="473_1" index="1" disallow="pedestrian" speed="13.89" length="68.39" shape="667.80,679.37 722.89,638.85"/>
    </edge>
    <edge id="479" from="362" to="478" priority="-1">
        <lane id="479_0" index="0" allow="pedestrian" speed="13.89" length="72.39" width="2.00" shape="348.23,302.60 294.09,254.54"/>
        <lane id="479_1" index="1" disallow="pedestrian" speed="13.89" length="72.39" shape="349.95,300.66 295.81,252.60"/>
        <lane id="479_2" index="2" disallow="pedestrian" speed="13.89" length="72.39" shape="352.08,298.27 297.94,250.21"/>
    </edge>
    <edge id="48" from="39" to="47" priority="-1">
        <lane id="48_0" index="0" allow="pedestrian" speed="13.89" length="109.12" width="2.00" shape="477.25,514.31 399.63,591.01"/>
        <lane id="48_1" index="1" disallow="pedestrian" speed="13.89" length="109.12" shape="475.42,512.46 397.80,589.16"/>
        <lane id="48_2" index="2" disallow="pedestrian" speed="13.89" length="109.12" shape="473.17,510.19 395.55,586.89"/>
    </edge>
    <edge id="481" from="362" to="480" priority="-1">
        <lane id="481_0" index="0" allow="pedestrian" speed="13.89" length="115.98" width="2.00" shape="358.09,318.52 266.06,389.09"/>
        <lane id="481_1" index="1" disallow="pedestrian" speed="13.89" length="115.98" shape="356.51,316.45 264.48,387.03"/>
        <lane id="481_2" index="2" disallow="pedestrian" speed="13.89" length="115.98" shape="354.56,313.91 262.53,384.49"/>
    </edge>
    <edge id="489" from="362" to="488" priority="-1">
        <lane id="489_0" index="0" allow="pedestrian" speed="13.89" length="99.99" width="2.00" shape="359.75,293.01 396.23,199.91"/>
        <lane id="489_1" index="1" disallow="pedestrian" speed="13.89" length="99.99" shape="362.17,293.96 398.65,200.86"/>
        <lane id="489_2" index="2" disallow="pedestrian" speed="13.89" length="99.99" shape="365.15,295.13 401.63,202.03"/>
    </edge>
    <edge id="490" from="263" to="472" priority="-1">
        <lane id="490_0" index="0" allow="pedestrian" speed="13.89" length="83.53" width="2.00" shape="810.37,648.21 726.98,643.33"/>
        <lane id="490_1" index="1" disallow="pedestrian" speed="13.89" length="83.53" shape="810.52,645.62 727.13,640.74"/>
    </edge>
    <edge id="492" from="263" to="491" priority="-1">
        <lane id="492_0" index="0" allow="pedestrian" speed="13.89" length="116.61" width="2.00" shape="829.35,650.68 857.02,763.97"/>
        <lane id="492_1" index="1" disallow="pedestrian" speed="13.89" length="116.61" shape="826.83,651.30 854.49,764.58"/>
    </edge>
    <edge id="5" from="1" to="4" priority="-1">
        <lane id="5_0" index="0" allow="pedestrian" speed="13.89" length="99.49" width="2.00" shape="531.84,295.61 630.52,282.93"/>
        <lane id="5_1" index="1" disallow="pedestrian" speed="13.89" length="99.49" shape="532.18,298.19 630.85,285.51"/>
        <lane id="5_2" index="2" disallow="pedestrian" speed="13.89" length="99.49" shape="532.58,301.37 631.26,288.68"/>
    </edge>
    <edge id="504" from="263" to="503" priority="-1">
        <lane id="504_0" index="0" allow="pedestrian" speed="13.89" length="68.29" width="2.00" shape="829.38,638.90 895.39,621.42"/>
        <lane id="504_1" index="1" disallow="pedestrian" speed="13.89" length="68.29" shape="830.04,641.42 896.06,623.93"/>
    </edge>
    <edge id="609" from="286" to="470" priority="-1">
        <lane id="609_0" index="0" allow="pedestrian" speed="13.89" length="72.96" width="2.00" shape="567.92,781.54 635.26,753.47"/>
        <lane id="609_1" index="1" disallow="pedestrian" speed="13.89" length="72.96" shape="568.92,783.94 636.27,755.87"/>
        <lane id="609_2" index="2" disallow="pedestrian" speed="13.89" length="72.96" shape="570.15,786.90 637.50,758.82"/>
    </edge>
    <edge id="619" from="480" to="618" priority="-1">
        <lane id="619_0" index="0" allow="pedestrian" speed="13.89" length="78.19" width="2.00" shape="259.15,397.41 279.47,472.92"/>
        <lane id="619_1" index="1" disallow="pedestrian" speed="13.89" length="78.19" shape="256.64,398.09 276.96,473.59"/>
    </edge>
    <edge id="623" from="480" to="622" priority="-1">
        <lane id="623_0" index="0" allow="pedestrian" speed="13.89" length="120.81" width="2.00" shape="246.98,395.72 129.77,425.00"/>
        <lane id="623_1" index="1" disallow="pedestrian" speed="13.89" length="120.81" shape="246.35,393.20 129.14,422.48"/>
    </edge>
    <edge id="625" from="488" to="624" priority="-1">
        <lane id="625_0" index="0" allow="pedestrian" speed="13.89" length="86.26" width="2.00" shape="401.08,193.33 468.48,139.50"/>
        <lane id="625_1" index="1" disallow="pedestrian" speed="13.89" length="86.26" shape="402.70,195.37 470.10,141.53"/>
        <lane id="625_2" index="2" disallow="pedestrian" speed="13.89" length="86.26" shape="404.70,197.87 472.10,144.03"/>
    </edge>
    <edge id="630" from="491" to="629" priority="-1">
        <lane id="630_0" index="0" allow="pedestrian" speed="13.89" length="97.87" width="2.00" shape="856.36,786.46 832.25,881.31"/>
        <lane id="630_1" index="1" disallow="pedestrian" speed="13.89" length="97.87" shape="853.84,785.82 829.73,880.67"/>
    </edge>
    <edge id="644" from="491" to="643" priority="-1">
        <lane id="644_0" index="0" allow="pedestrian" speed="13.89" length="107.41" width="2.00" shape="861.97,770.81 968.37,785.47"/>
        <lane id="644_1" index="1" disallow="pedestrian" speed="13.89" length="107.41" shape="861.62,773.38 968.02,788.04"/>
    </edge>
    <edge id="694" from="491" to="693" priority="-1">
        <lane id="694_0" index="0" allow="pedestrian" speed="13.89" length="115.09" width="2.00" shape="842.77,780.20 728.35,767.76"/>
        <lane id="694_1" index="1" disallow="pedestrian" speed="13.89" length="115.09" shape="843.05,777.62 728.63,765.17"/>
        <lane id="694_2" index="2" disallow="pedestrian" speed="13.89" length="115.09" shape="843.39,774.44 728.98,761.99"/>
    </edge>
    <edge id="695" from="503" to="265" priority="-1">
        <lane id="695_0" index="0" allow="pedestrian" speed="13.89" length="85.62" width="2.00" shape="897.05,612.20 885.71,527.34"/>
        <lane id="695_1" index="1" disallow="pedestrian" speed="13.89" length="85.62" shape="899.62,611.86 888.28,526.99"/>
        <lane id="695_2" index="2" disallow="pedestrian" speed="13.89" length="85.62" shape="902.79,611.43 891.46,526.57"/>
    </edge>
    <edge id="7" from="1" to="6" priority="-1">
        <lane id="7_0" index="0" allow="pedestrian" speed="13.89" length="62.66" width="2.00" shape="510.32,320.55 462.25,360.74"/>
        <lane id="7_1" index="1" disallow="pedestrian" speed="13.89" length="62.66" shape="508.66,318.56 460.58,358.75"/>
        <lane id="7_2" index="2" disallow="pedestrian" speed="13.89" length="62.66" shape="506.60,316.10 458.53,356.29"/>
    </edge>
    <edge id="703" from="503" to="702" priority="-1">
        <lane id="703_0" index="0" allow="pedestrian" speed="13.89" length="75.12" width="2.00" shape="911.65,631.67 923.95,705.78"/>
        <lane id="703_1" index="1" disallow="pedestrian" speed="13.89" length="75.12" shape="909.09,632.10 921.39,706.21"/>
    </edge>
    <edge id="711" from="503" to="710" priority="-1">
        <lane id="711_0" index="0" allow="pedestrian" speed="13.89" length="102.64" width="2.00" shape="912.02,612.74 1007.93,576.18"/>
        <lane id="711_1" index="1" disallow="pedestrian" speed="13.89" length="102.64" shape="912.95,615.16 1008.86,578.60"/>
        <lane id="711_2" index="2" disallow="pedestrian" speed="13.89" length="102.64" shape="914.09,618.15 1010.00,581.59"/>
    </edge>
    <edge id="719" from="123" to="618" priority="-1">
        <lane id="719_0" index="0" allow="pedestrian" speed="13.89" length="86.87" width="2.00" shape="372.89,477.39 286.90,489.70"/>
        <lane id="719_1" index="1" disallow="pedestrian" speed="13.89" length="86.87" shape="372.52,474.81 286.53,487.12"/>
        <lane id="719_2" index="2" disallow="pedestrian" speed="13.89" length="86.87" shape="372.06,471.65 286.08,483.96"/>
    </edge>
    <edge id="730" from="618" to="729" priority="-1">
        <lane id="730_0" index="0" allow="pedestrian" speed="13.89" length="85.43" width="2.00" shape="284.54,493.15 304.01,576.33"/>
        <lane id="730_1" index="1" disallow="pedestrian" speed="13.89" length="85.43" shape="282.01,493.74 301.48,576.92"/>
    </edge>
    <edge id="734" from="622" to="733" priority="-1">
        <lane id="734_0" index="0" allow="pedestrian" speed="13.89" length="60.05" width="2.00" shape="127.76,428.67 146.69,485.65"/>
        <lane id="734_1" index="1" disallow="pedestrian" speed="13.89" length="60.05" shape="125.29,429.49 144.23,486.47"/>
    </edge>
    <edge id="738" from="622" to="737" priority="-1">
        <lane id="738_0" index="0" allow="pedestrian" speed="13.89" length="113.61" width="2.00" shape="112.71,428.50 0.70,447.46"/>
        <lane id="738_1" index="1" disallow="pedestrian" speed="13.89" length="113.61" shape="112.28,425.93 0.27,444.90"/>
    </edge>
    <edge id="742" from="622" to="741" priority="-1">
        <lane id="742_0" index="0" allow="pedestrian" speed="13.89" length="85.42" width="2.00" shape="112.69,413.51 78.19,335.37"/>
        <lane id="742_1" index="1" disallow="pedestrian" speed="13.89" length="85.42" shape="115.07,412.45 80.57,334.32"/>
    </edge>
    <edge id="743" from="624" to="2" priority="-1">
        <lane id="743_0" index="0" allow="pedestrian" speed="13.89" length="69.56" width="2.00" shape="493.70,136.15 555.03,168.96"/>
        <lane id="743_1" index="1" disallow="pedestrian" speed="13.89" length="69.56" shape="492.47,138.45 553.80,171.25"/>
        <lane id="743_2" index="2" disallow="pedestrian" speed="13.89" length="69.56" shape="490.96,141.27 552.29,174.08"/>
    </edge>
    <edge id="749" from="624" to="748" priority="-1">
        <lane id="749_0" index="0" allow="pedestrian" speed="13.89" length="84.15" width="2.00" shape="468.73,135.34 409.94,75.14"/>
        <lane id="749_1" index="1" disallow="pedestrian" speed="13.89" length="84.15" shape="470.59,133.52 411.80,73.32"/>
        <lane id="749_2" index="2" disallow="pedestrian" speed="13.89" length="84.15" shape="472.88,131.29 414.09,71.09"/>
    </edge>
    <edge id="759" from="624" to="758" priority="-1">
        <lane id="759_0" index="0" allow="pedestrian" speed="13.89" length="78.01" width="2.00" shape="481.61,127.29 509.52,54.44"/>
        <lane id="759_1" index="1" disallow="pedestrian" speed="13.89" length="78.01" shape="484.04,128.22 511.94,55.37"/>
    </edge>
    <edge id="762" from="629" to="761" priority="-1">
        <lane id="762_0" index="0" allow="pedestrian" speed="13.89" length="70.51" width="2.00" shape="823.32,898.98 764.46,937.80"/>
        <lane id="762_1" index="1" disallow="pedestrian" speed="13.89" length="70.51" shape="821.89,896.81 763.03,935.63"/>
        <lane id="762_2" index="2" disallow="pedestrian" speed="13.89" length="70.51" shape="820.13,894.14 761.27,932.96"/>
    </edge>
    <edge id="764" from="629" to="763" priority="-1">
        <lane id="764_0" index="0" allow="pedestrian" speed="13.89" length="78.58" width="2.00" shape="837.69,888.89 895.18,942.48"/>
        <lane id="764_1" index="1" disallow="pedestrian" speed="13.89" length="78.58" shape="835.92,890.80 893.40,944.38"/>
        <lane id="764_2" index="2" disallow="pedestrian" speed="13.89" length="78.58" shape="833.74,893.14 891.22,946.72"/>
    </edge>
    <edge id="766" from="693" to="470" priority="-1">
        <lane id="766_0" index="0" allow="pedestrian" speed="13.89" length="63.91" width="2.00" shape="724.67,767.43 660.91,762.98"/>
        <lane id="766_1" index="1" disallow="pedestrian" speed="13.89" length="63.91" shape="724.85,764.83 661.09,760.39"/>
        <lane id="766_2" index="2" disallow="pedestrian" speed="13.89" length="63.91" shape="725.07,761.64 661.31,757.20"/>
    </edge>
    <edge id="776" from="47" to="729" priority="-1">
        <lane id="776_0" index="0" allow="pedestrian" speed="13.89" length="68.69" width="2.00" shape="383.07,596.68 314.39,595.20"/>
        <lane id="776_1" index="1" disallow="pedestrian" speed="13.89" length="68.69" shape="383.13,594.08 314.45,592.60"/>
        <lane id="776_2" index="2" disallow="pedestrian" speed="13.89" length="68.69" shape="383.20,590.88 314.52,589.40"/>
    </edge>
    <edge id="778" from="47" to="777" priority="-1">
        <lane id="778_0" index="0" allow="pedestrian" speed="13.89" length="46.73" width="2.00" shape="397.53,600.38 395.09,647.04"/>
        <lane id="778_1" index="1" disallow="pedestrian" speed="13.89" length="46.73" shape="394.93,600.24 392.49,646.90"/>
        <lane id="778_2" index="2" disallow="pedestrian" speed="13.89" length="46.73" shape="391.74,600.07 389.30,646.74"/>
    </edge>
    <edge id="882" from="4" to="881" priority="-1">
        <lane id="882_0" index="0" allow="pedestrian" speed="13.89" length="108.82" width="2.00" shape="633.48,279.74 639.42,171.08"/>
        <lane id="882_1" index="1" disallow="pedestrian" speed="13.89" length="108.82" shape="636.08,279.88 642.02,171.22"/>
        <lane id="882_2" index="2" disallow="pedestrian" speed="13.89" length="108.82" shape="639.27,280.05 645.21,171.40"/>
    </edge>
    <edge id="895" from="733" to="894" priority="-1">
        <lane id="895_0" index="0" allow="pedestrian" speed="13.89" length="67.09" width="2.00" shape="142.31,501.24 103.41,555.91"/>
        <lane id="895_1" index="1" disallow="pedestrian" speed="13.89" length="67.09" shape="140.19,499.74 101.29,554.41"/>
    </edge>
    <edge id="937" from="733" to="936" priority="-1">
        <lane id="937_0" index="0" allow="pedestrian" speed="13.89" length="93.90" width="2.00" shape="153.00,496.16 209.34,571.28"/>
        <lane id="937_1" index="1" disallow="pedestrian" speed="13.89" length="93.90" shape="150.92,497.72 207.26,572.84"/>
    </edge>

    <tlLogic id="1" type="static" programID="0" offset="0">
        <phase duration="18" state="rrrrrrrrgGGGrrrrrGrr"/>
        <phase duration="5"  state="rrrrrrrrgGGGrrrrrrrr"/>
        <phase duration="3"  state="rrrrrrrryyyyrrrrrrrr"/>
        <phase duration="19" state="rrrrgGGgrrrrGGGgGrrr"/>
        <phase duration="5"  state="rrrrgGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="rrrryyyyrrrryyyyrrrr"/>
        <phase duration="19" state="gGGgrrrrrrrrrrrrrGrG"/>
        <phase duration="5"  state="gGGgrrrrrrrrrrrrrrrr"/>
        <phase duration="3"  state="yyyyrrrrrrrrrrrrrrrr"/>
        <phase duration="5"  state="rrrrrrrrrrrrrrrrGGGG"/>
        <phase duration="5"  state="rrrrrrrrrrrrrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="123" type="static" programID="0" offset="0">
        <phase duration="37" state="GGgrrgGGrGr"/>
        <phase duration="5"  state="GGgrrgGGrrr"/>
        <phase duration="3"  state="yyyrryyyrrr"/>
        <phase duration="37" state="rrrggrrrGrG"/>
        <phase duration="5"  state="rrrggrrrrrr"/>
        <phase duration="3"  state="rrryyrrrrrr"/>
    </tlLogic>
    <tlLogic id="1255" type="static" programID="0" offset="0">
        <phase duration="33" state="rrrgGGGgGrr"/>
        <phase duration="5"  state="rrrgGGGgrrr"/>
        <phase duration="3"  state="rrryyyGgrrr"/>
        <phase duration="6"  state="rrrrrrGGrrr"/>
        <phase duration="3"  state="rrrrrryyrrr"/>
        <phase duration="32" state="gggrrrrrrGG"/>
        <phase duration="5"  state="gggrrrrrrrr"/>
        <phase duration="3"  state="yyyrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="130" type="static" programID="0" offset="0">
        <phase duration="33" state="rrgGGgGrr"/>
        <phase duration="5"  state="rrgGGgrrr"/>
        <phase duration="3"  state="rryyGgrrr"/>
        <phase duration="6"  state="rrrrGGrrr"/>
        <phase duration="3"  state="rrrryyrrr"/>
        <phase duration="32" state="ggrrrrrGG"/>
        <phase duration="5"  state="ggrrrrrrr"/>
        <phase duration="3"  state="yyrrrrrrr"/>
    </tlLogic>
    <tlLogic id="1361" type="static" programID="0" offset="0">
        <phase duration="37" state="GgrrgGrGr"/>
        <phase duration="5"  state="GgrrgGrrr"/>
        <phase duration="3"  state="yyrryyrrr"/>
        <phase duration="37" state="rrggrrGrG"/>
        <phase duration="5"  state="rrggrrrrr"/>
        <phase duration="3"  state="rryyrrrrr"/>
    </tlLogic>
    <tlLogic id="140" type="static" programID="0" offset="0">
        <phase duration="24" state="rrrrrrGGGGGggrrrr"/>
        <phase duration="3"  state="rrrrrryyyGGggrrrr"/>
        <phase duration="6"  state="rrrrrrrrrGGGGrrrr"/>
        <phase duration="3"  state="rrrrrrrrryyyyrrrr"/>
        <phase duration="19" state="rrrgGgrrrrrrrGrGr"/>
        <phase duration="5"  state="rrrgGgrrrrrrrrrrr"/>
        <phase duration="3"  state="rrryyyrrrrrrrrrrr"/>
        <phase duration="19" state="gGgrrrrrrrrrrrGrG"/>
        <phase duration="5"  state="gGgrrrrrrrrrrrrrr"/>
        <phase duration="3"  state="yyyrrrrrrrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="150" type="static" programID="0" offset="0">
        <phase duration="37" state="gGGgrrrrgGgrrrrrGrG"/>
        <phase duration="5"  state="gGGgrrrrgGgrrrrrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyrrrrrrrr"/>
        <phase duration="37" state="rrrrgGGgrrrgGGgGrGr"/>
        <phase duration="5"  state="rrrrgGGgrrrgGGgrrrr"/>
        <phase duration="3"  state="rrrryyyyrrryyyyrrrr"/>
    </tlLogic>
    <tlLogic id="2" type="static" programID="0" offset="0">
        <phase duration="37" state="gGGGgrrrrrG"/>
        <phase duration="5"  state="gGGGgrrrrrr"/>
        <phase duration="3"  state="yyyyyrrrrrr"/>
        <phase duration="37" state="rrrrrgggGGr"/>
        <phase duration="5"  state="rrrrrgggrrr"/>
        <phase duration="3"  state="rrrrryyyrrr"/>
    </tlLogic>
    <tlLogic id="362" type="static" programID="0" offset="0">
        <phase duration="37" state="gGGgrrrrgGGgrrrrrGrG"/>
        <phase duration="5"  state="gGGgrrrrgGGgrrrrrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrrrrrr"/>
        <phase duration="37" state="rrrrgGGgrrrrgGGgGrGr"/>
        <phase duration="5"  state="rrrrgGGgrrrrgGGgrrrr"/>
        <phase duration="3"  state="rrrryyyyrrrryyyyrrrr"/>
    </tlLogic>
    <tlLogic id="39" type="static" programID="0" offset="0">
        <phase duration="37" state="gGGgrrrrgGGgrrrrrGrG"/>
        <phase duration="5"  state="gGGgrrrrgGGgrrrrrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrrrrrr"/>
        <phase duration="37" state="rrrrgGGgrrrrgGGgGrGr"/>
        <phase duration="5"  state="rrrrgGGgrrrrgGGgrrrr"/>
        <phase duration="3"  state="rrrryyyyrrrryyyyrrrr"/>
    </tlLogic>
    <tlLogic id="4" type="static" programID="0" offset="0">
        <phase duration="37" state="gGGgrrrrgGGgrrrrrGrG"/>
        <phase duration="5"  state="gGGgrrrrgGGgrrrrrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrrrrrr"/>
        <phase duration="37" state="rrrrgGGgrrrrgGGgGrGr"/>
        <phase duration="5"  state="rrrrgGGgrrrrgGGgrrrr"/>
        <phase duration="3"  state="rrrryyyyrrrryyyyrrrr"/>
    </tlLogic>
    <tlLogic id="45" type="static" programID="0" offset="0">
        <phase duration="37" state="GgrrgGGrGr"/>
        <phase duration="5"  state="GgrrgGGrrr"/>
        <phase duration="3"  state="yyrryyyrrr"/>
        <phase duration="37" state="rrggrrrGrG"/>
        <phase duration="5"  state="rrggrrrrrr"/>
        <phase duration="3"  state="rryyrrrrrr"/>
    </tlLogic>
    <tlLogic id="470" type="static" programID="0" offset="0">
        <phase duration="33" state="gGgrrrrgGgrrrrrGrG"/>
        <phase duration="5"  state="gGgrrrrgGgrrrrrrrr"/>
        <phase duration="3"  state="yygrrrryygrrrrrrrr"/>
        <phase duration="6"  state="rrGrrrrrrGrrrrrrrr"/>
        <phase duration="3"  state="rryrrrrrryrrrrrrrr"/>
        <phase duration="32" state="rrrgGGgrrrgGGgGrGr"/>
        <phase duration="5"  state="rrrgGGgrrrgGGgrrrr"/>
        <phase duration="3"  state="rrryyyyrrryyyyrrrr"/>
    </tlLogic>
    <tlLogic id="480" type="static" programID="0" offset="0">
        <phase duration="33" state="rrgGGgGrr"/>
        <phase duration="5"  state="rrgGGgrrr"/>
        <phase duration="3"  state="rryyGgrrr"/>
        <phase duration="6"  state="rrrrGGrrr"/>
        <phase duration="3"  state="rrrryyrrr"/>
        <phase duration="32" state="ggrrrrrGG"/>
        <phase duration="5"  state="ggrrrrrrr"/>
        <phase duration="3"  state="yyrrrrrrr"/>
    </tlLogic>
    <tlLogic id="491" type="static" programID="0" offset="0">
        <phase duration="33" state="gGGgrrrgGgrrrrGrG"/>
        <phase duration="5"  state="gGGgrrrgGgrrrrrrr"/>
        <phase duration="3"  state="yyyyrrryyyrrrrrrr"/>
        <phase duration="32" state="rrrrgGgrrrgGgGrGr"/>
        <phase duration="5"  state="rrrrgGgrrrgGgrrrr"/>
        <phase duration="3"  state="rrrryygrrryygrrrr"/>
        <phase duration="6"  state="rrrrrrGrrrrrGrrrr"/>
        <phase duration="3"  state="rrrrrryrrrrryrrrr"/>
    </tlLogic>
    <tlLogic id="503" type="static" programID="0" offset="0">
        <phase duration="33" state="rrrrgGgrrrgGGgGrGr"/>
        <phase duration="5"  state="rrrrgGgrrrgGGgrrrr"/>
        <phase duration="3"  state="rrrryygrrryyygrrrr"/>
        <phase duration="6"  state="rrrrrrGrrrrrrGrrrr"/>
        <phase duration="3"  state="rrrrrryrrrrrryrrrr"/>
        <phase duration="32" state="gGGgrrrgGgrrrrrGrG"/>
        <phase duration="5"  state="gGGgrrrgGgrrrrrrrr"/>
        <phase duration="3"  state="yyyyrrryyyrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="6" type="static" programID="0" offset="0">
        <phase duration="37" state="GGgrrgGrGr"/>
        <phase duration="5"  state="GGgrrgGrrr"/>
        <phase duration="3"  state="yyyrryyrrr"/>
        <phase duration="37" state="rrrggrrGrG"/>
        <phase duration="5"  state="rrrggrrrrr"/>
        <phase duration="3"  state="rrryyrrrrr"/>
    </tlLogic>
    <tlLogic id="618" type="static" programID="0" offset="0">
        <phase duration="33" state="GgrrgGrGr"/>
        <phase duration="5"  state="GgrrgGrrr"/>
        <phase duration="3"  state="Ggrryyrrr"/>
        <phase duration="6"  state="GGrrrrrrr"/>
        <phase duration="3"  state="yyrrrrrrr"/>
        <phase duration="32" state="rrggrrGrG"/>
        <phase duration="5"  state="rrggrrrrr"/>
        <phase duration="3"  state="rryyrrrrr"/>
    </tlLogic>
    <tlLogic id="622" type="static" programID="0" offset="0">
        <phase duration="37" state="rrrgGgrrrgGGgGrGr"/>
        <phase duration="5"  state="rrrgGgrrrgGGgrrrr"/>
        <phase duration="3"  state="rrryyyrrryyyyrrrr"/>
        <phase duration="37" state="gGgrrrgGgrrrrrGrG"/>
        <phase duration="5"  state="gGgrrrgGgrrrrrrrr"/>
        <phase duration="3"  state="yyyrrryyyrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="624" type="static" programID="0" offset="0">
        <phase duration="33" state="rrrrgGGgrrrrgGgGrGr"/>
        <phase duration="5"  state="rrrrgGGgrrrrgGgrrrr"/>
        <phase duration="3"  state="rrrryyygrrrryygrrrr"/>
        <phase duration="6"  state="rrrrrrrGrrrrrrGrrrr"/>
        <phase duration="3"  state="rrrrrrryrrrrrryrrrr"/>
        <phase duration="32" state="gGGgrrrrgGGgrrrrGrG"/>
        <phase duration="5"  state="gGGgrrrrgGGgrrrrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrrrrr"/>
    </tlLogic>
    <tlLogic id="729" type="static" programID="0" offset="0">
        <phase duration="18" state="rrrrrGGGGgrrrrgGggrrrrrrrGrr"/>
        <phase duration="5"  state="rrrrrGGGGgrrrrgGggrrrrrrrrrr"/>
        <phase duration="3"  state="rrrrryyyyyrrrryyyyrrrrrrrrrr"/>
        <phase duration="19" state="rrrrrrrrrrGGGgrrrrgGGggrrrGr"/>
        <phase duration="5"  state="rrrrrrrrrrGGGgrrrrgGGggrrrrr"/>
        <phase duration="3"  state="rrrrrrrrrryyyyrrrryyyyyrrrrr"/>
        <phase duration="19" state="gGGGgrrrrrrrrrrrrrrrrrrrGrrG"/>
        <phase duration="5"  state="gGGGgrrrrrrrrrrrrrrrrrrrrrrr"/>
        <phase duration="3"  state="yyyyyrrrrrrrrrrrrrrrrrrrrrrr"/>
        <phase duration="5"  state="rrrrrrrrrrrrrrrrrrrrrrrGGGGG"/>
        <phase duration="5"  state="rrrrrrrrrrrrrrrrrrrrrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="777" type="static" programID="0" offset="0">
        <phase duration="33" state="rrgGGgGrr"/>
        <phase duration="5"  state="rrgGGgrrr"/>
        <phase duration="3"  state="rryyGgrrr"/>
        <phase duration="6"  state="rrrrGGrrr"/>
        <phase duration="3"  state="rrrryyrrr"/>
        <phase duration="32" state="ggrrrrrGG"/>
        <phase duration="5"  state="ggrrrrrrr"/>
        <phase duration="3"  state="yyrrrrrrr"/>
    </tlLogic>
    <tlLogic id="881" type="static" programID="0" offset="0">
        <phase duration="37" state="gGGgrrrrgGGgrrrrrGrG"/>
        <phase duration="5"  state="gGGgrrrrgGGgrrrrrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrrrrrr"/>
        <phase duration="37" state="rrrrgGGgrrrrgGGgGrGr"/>
        <phase duration="5"  state="rrrrgGGgrrrrgGGgrrrr"/>
        <phase duration="3"  state="rrrryyyyrrrryyyyrrrr"/>
    </tlLogic>

    <junction id="1" type="traffic_light" x="517.49" y="304.92" incLanes="-17_0 -17_1 -17_2 -5_0 -5_1 -5_2 -3_0 -3_1 -3_2 -7_0 -7_1 :1_w1_0 :1_w2_0 :1_w3_0 :1_w0_0" intLanes=":1_16_0 :1_1_0 :1_1_1 :1_17_0 :1_18_0 :1_5_0 :1_5_1 :1_19_0 :1_20_0 :1_21_0 :1_10_0 :1_10_1 :1_22_0 :1_13_0 :1_13_1 :1_23_0 :1_c0_0 :1_c1_0 :1_c2_0 :1_c3_0" shape="512.97,321.98 526.19,318.79 526.36,315.15 527.34,313.75 528.92,312.64 531.09,311.82 533.86,311.28 531.72,294.62 530.69,294.55 530.39,294.34 530.24,294.01 530.23,293.55 530.37,292.98 514.45,287.62 512.79,293.08 511.66,297.31 510.55,300.76 508.96,303.88 506.36,307.10 502.24,310.89 510.97,321.32 511.87,320.82 512.23,320.85 512.54,321.05 512.78,321.42">
        <request index="0"  response="10010000110000000000" foes="10010000110001100000" cont="1"/>
        <request index="1"  response="01011001000000000000" foes="01011111110011100000" cont="0"/>
        <request index="2"  response="01011000000010000000" foes="01011111110011100000" cont="0"/>
        <request index="3"  response="00111000001010000000" foes="00111110001011100000" cont="1"/>
        <request index="4"  response="00110000001000000000" foes="00111000001000000000" cont="1"/>
        <request index="5"  response="10100000111000001111" foes="10101000111000001111" cont="0"/>
        <request index="6"  response="10100000111000001111" foes="10101000111000001111" cont="0"/>
        <request index="7"  response="01100110111000001110" foes="01100110111000001110" cont="1"/>
        <request index="8"  response="01100000000000000000" foes="01100110000000000000" cont="1"/>
        <request index="9"  response="01011000000010011000" foes="01011110000011111000" cont="1"/>
        <request index="10" response="11001000000010000111" foes="11001110000011100111" cont="0"/>
        <request index="11" response="11001000000010000110" foes="11001110000011100111" cont="0"/>
        <request index="12" response="11000000000000000110" foes="11000000000000000110" cont="1"/>
        <request index="13" response="10100000111100001110" foes="10100000111110001110" cont="0"/>
        <request index="14" response="10100000111100001110" foes="10100000111110001110" cont="0"/>
        <request index="15" response="10010000111001111110" foes="10010000111001111110" cont="1"/>
        <request index="16" response="00000000000000000000" foes="00001000001000011111" cont="0"/>
        <request index="17" response="00000000000000000000" foes="00000110000111111000" cont="0"/>
        <request index="18" response="00000000000000000000" foes="00000001111110000110" cont="0"/>
        <request index="19" response="00000000000000000000" foes="00001111110001100001" cont="0"/>
    </junction>
    <junction id="1058" type="dead_end" x="725.03" y="168.80" incLanes="1059_0 1059_1 1059_2" intLanes="" shape="725.03,168.80 726.17,160.48 725.03,168.80"/>
    <junction id="1060" type="dead_end" x="678.43" y="87.52" incLanes="1061_0 1061_1 1061_2" intLanes="" shape="678.43,87.52 670.73,84.15 678.43,87.52"/>
    <junction id="1182" type="dead_end" x="363.85" y="712.21" incLanes="1183_0 1183_1" intLanes="" shape="363.85,712.21 368.51,709.91 363.85,712.21"/>
    <junction id="123" type="traffic_light" x="377.51" y="469.25" incLanes="124_0 124_1 124_2 128_0 128_1 128_2 -719_0 -719_1 -719_2 :123_w1_0 :123_w2_0 :123_w0_0" intLanes=":123_0_0 :123_0_1 :123_8_0 :123_9_0 :123_10_0 :123_11_0 :123_6_0 :123_6_1 :123_c0_0 :123_c1_0 :123_c2_0" shape="388.34,481.02 392.89,464.85 391.95,464.37 391.73,464.03 391.68,463.63 391.80,463.17 392.08,462.65 378.15,453.26 376.41,455.78 374.86,457.85 373.51,459.48 372.36,460.68 371.41,461.43 370.65,461.75 373.03,478.38 376.31,478.04 378.76,478.11 380.76,478.50 382.76,479.16 385.14,480.02">
        <request index="0"  response="10100000000" foes="10100010000" cont="0"/>
        <request index="1"  response="10100010000" foes="10100010000" cont="0"/>
        <request index="2"  response="01111010000" foes="01111010000" cont="1"/>
        <request index="3"  response="01111000000" foes="01111000000" cont="1"/>
        <request index="4"  response="11011000111" foes="11011000111" cont="1"/>
        <request index="5"  response="11000000000" foes="11000000000" cont="1"/>
        <request index="6"  response="10100011000" foes="10100011100" cont="0"/>
        <request index="7"  response="10100010000" foes="10100011100" cont="0"/>
        <request index="8"  response="00000000000" foes="00011001111" cont="0"/>
        <request index="9"  response="00000000000" foes="00000111100" cont="0"/>
        <request index="10" response="00000000000" foes="00011110011" cont="0"/>
    </junction>
    <junction id="1234" type="priority_stop" x="240.43" y="674.66" incLanes="1406_0 1406_1 1406_2 1235_0 1235_1 1235_2 :1234_w1_0" intLanes=":1234_0_0 :1234_0_1 :1234_2_0 :1234_4_0 :1234_c0_0" shape="243.90,686.53 252.54,672.12 238.84,662.39 236.06,667.18 234.73,671.65 234.85,675.83 236.42,679.70 239.44,683.27">
        <request index="0" response="00000" foes="10000" cont="0"/>
        <request index="1" response="00000" foes="10000" cont="0"/>
        <request index="2" response="10000" foes="10000" cont="0"/>
        <request index="3" response="10000" foes="10000" cont="1"/>
        <request index="4" response="00011" foes="01111" cont="0"/>
    </junction>
    <junction id="1255" type="traffic_light" x="381.85" y="746.56" incLanes="-1401_0 -1401_1 -1401_2 1256_0 1256_1 -1393_0 -1393_1 -1393_2 :1255_w1_0 :1255_w2_0 :1255_w0_0" intLanes=":1255_8_0 :1255_8_1 :1255_9_0 :1255_10_0 :1255_4_0 :1255_4_1 :1255_6_0 :1255_11_0 :1255_c0_0 :1255_c1_0 :1255_c2_0" shape="380.16,760.11 394.58,751.48 393.57,749.36 393.40,748.53 393.45,747.87 393.73,747.38 394.23,747.04 390.23,737.44 384.06,739.82 379.39,741.37 375.51,742.60 371.74,744.05 367.40,746.23 361.80,749.68 371.01,763.72 373.53,762.14 375.64,760.95 377.36,760.15 378.69,759.74 379.62,759.73">
        <request index="0"  response="10100110000" foes="10100110000" cont="1"/>
        <request index="1"  response="10100110000" foes="10100110000" cont="1"/>
        <request index="2"  response="01111110000" foes="01111110000" cont="1"/>
        <request index="3"  response="01100000000" foes="01100000000" cont="1"/>
        <request index="4"  response="11000000111" foes="11010000111" cont="0"/>
        <request index="5"  response="11000000110" foes="11010000111" cont="0"/>
        <request index="6"  response="11000000100" foes="11000000100" cont="0"/>
        <request index="7"  response="10100110100" foes="10100110100" cont="1"/>
        <request index="8"  response="00000000000" foes="00010001111" cont="0"/>
        <request index="9"  response="00000000000" foes="00001111100" cont="0"/>
        <request index="10" response="00000000000" foes="00011110011" cont="0"/>
    </junction>
    <junction id="130" type="traffic_light" x="653.61" y="486.68" incLanes="-151_0 -151_1 -151_2 -153_0 -153_1 131_0 131_1 131_2 :130_w1_0 :130_w2_0 :130_w0_0" intLanes=":130_6_0 :130_7_0 :130_8_0 :130_3_0 :130_4_0 :130_9_0 :130_c0_0 :130_c1_0 :130_c2_0" shape="656.30,496.14 659.94,483.04 659.09,482.29 658.76,481.56 658.48,480.59 658.26,479.38 658.10,477.93 647.74,478.79 647.70,481.20 647.16,482.88 646.22,484.15 644.95,485.33 643.45,486.74 641.81,488.70 652.85,496.65 653.62,496.05 654.15,495.91 654.77,495.88 655.49,495.96">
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
    <junction id="1329" type="dead_end" x="643.89" y="848.81" incLanes="1330_0 1330_1 1330_2" intLanes="" shape="643.89,848.81 652.27,849.45 643.89,848.81"/>
    <junction id="1354" type="priority_stop" x="360.02" y="746.30" incLanes="1355_0 1355_1 -1406_0 -1406_1 -1406_2 :1354_w1_0" intLanes=":1354_0_0 :1354_0_1 :1354_4_0 :1354_4_1 :1354_c0_0" shape="368.80,735.87 355.84,731.74 355.32,732.68 354.96,732.91 354.54,732.97 354.06,732.88 353.52,732.61 344.89,747.03 350.30,749.56 355.14,750.34 359.41,749.36 363.11,746.62 366.24,742.12">
        <request index="0" response="00000" foes="10000" cont="0"/>
        <request index="1" response="00000" foes="10000" cont="0"/>
        <request index="2" response="10000" foes="10000" cont="1"/>
        <request index="3" response="10000" foes="10000" cont="1"/>
        <request index="4" response="00011" foes="01111" cont="0"/>
    </junction>
    <junction id="1361" type="traffic_light" x="736.38" y="327.22" incLanes="1388_0 1388_1 -1413_0 -1413_1 -1413_2 1362_0 1362_1 1362_2 :1361_w1_0 :1361_w2_0 :1361_w0_0" intLanes=":1361_0_0 :1361_6_0 :1361_7_0 :1361_8_0 :1361_9_0 :1361_5_0 :1361_c0_0 :1361_c1_0 :1361_c2_0" shape="737.37,337.30 745.73,331.11 745.63,329.91 745.94,329.01 746.51,327.91 747.32,326.61 748.37,325.11 737.43,317.04 736.78,317.65 736.41,317.80 736.01,317.86 735.59,317.83 735.14,317.69 730.12,330.33 732.08,331.21 733.41,332.06 734.38,333.00 735.20,334.11 736.12,335.51">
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
    <junction id="1373" type="dead_end" x="460.78" y="0.00" incLanes="1374_0 1374_1 1374_2" intLanes="" shape="460.78,0.00 455.30,6.37 460.78,0.00"/>
    <junction id="1381" type="dead_end" x="1036.71" y="901.69" incLanes="1382_0 1382_1" intLanes="" shape="1036.71,901.69 1041.16,899.00 1036.71,901.69"/>
    <junction id="1392" type="dead_end" x="279.17" y="813.96" incLanes="1393_0 1393_1 1393_2" intLanes="" shape="279.17,813.96 283.78,820.98 279.17,813.96"/>
    <junction id="140" type="traffic_light" x="529.68" y="659.77" incLanes="-287_0 -287_1 -351_0 -351_1 -351_2 141_0 141_1 -285_0 -285_1 :140_w1_0 :140_w2_0 :140_w3_0 :140_w0_0" intLanes=":140_13_0 :140_14_0 :140_15_0 :140_16_0 :140_17_0 :140_18_0 :140_19_0 :140_20_0 :140_8_0 :140_9_0 :140_9_1 :140_21_0 :140_22_0 :140_c0_0 :140_c1_0 :140_c2_0 :140_c3_0" shape="528.10,675.36 541.32,672.16 541.28,671.12 541.46,670.79 541.78,670.59 542.23,670.51 542.82,670.56 545.13,657.16 541.69,656.36 540.60,655.92 539.93,655.45 539.68,654.95 539.86,654.42 528.77,646.54 526.26,650.39 524.58,653.42 523.22,655.95 521.66,658.28 519.39,660.74 515.89,663.63 522.14,671.94 524.73,670.87 525.80,671.16 526.72,672.01 527.48,673.41">
        <request index="0"  response="10010000100010000" foes="10010000100010000" cont="1"/>
        <request index="1"  response="01011111100110000" foes="01011111100110000" cont="1"/>
        <request index="2"  response="00111100011110000" foes="00111100011110000" cont="1"/>
        <request index="3"  response="00110000000000000" foes="00110000000000000" cont="1"/>
        <request index="4"  response="10101000110000111" foes="10101000110000111" cont="1"/>
        <request index="5"  response="01100111110000110" foes="01100111110000110" cont="1"/>
        <request index="6"  response="01100000000000100" foes="01100100000000100" cont="1"/>
        <request index="7"  response="01010000000110100" foes="01011100000110100" cont="1"/>
        <request index="8"  response="11000000000110011" foes="11001100000110011" cont="0"/>
        <request index="9"  response="11000000000000000" foes="11000000000100010" cont="0"/>
        <request index="10" response="11000000000100010" foes="11000000000100010" cont="0"/>
        <request index="11" response="10100000111100110" foes="10100000111100110" cont="1"/>
        <request index="12" response="10010000110010110" foes="10010000110010110" cont="1"/>
        <request index="13" response="00000000000000000" foes="00001000010001111" cont="0"/>
        <request index="14" response="00000000000000000" foes="00000100001111100" cont="0"/>
        <request index="15" response="00000000000000000" foes="00000011111100010" cont="0"/>
        <request index="16" response="00000000000000000" foes="00001111100010001" cont="0"/>
    </junction>
    <junction id="1400" type="dead_end" x="428.54" y="824.62" incLanes="1401_0 1401_1 1401_2" intLanes="" shape="428.54,824.62 435.75,820.31 428.54,824.62"/>
    <junction id="1412" type="dead_end" x="809.46" y="228.07" incLanes="1413_0 1413_1" intLanes="" shape="809.46,228.07 805.27,224.98 809.46,228.07"/>
    <junction id="150" type="traffic_light" x="784.81" y="523.09" incLanes="-264_0 -264_1 -264_2 -266_0 -266_1 -282_0 -282_1 151_0 151_1 :150_w1_0 :150_w2_0 :150_w3_0 :150_w0_0" intLanes=":150_15_0 :150_1_0 :150_1_1 :150_16_0 :150_17_0 :150_5_0 :150_5_1 :150_18_0 :150_19_0 :150_9_0 :150_20_0 :150_21_0 :150_12_0 :150_12_1 :150_22_0 :150_c0_0 :150_c1_0 :150_c2_0 :150_c3_0" shape="779.52,534.16 792.48,530.03 792.50,528.96 792.84,528.58 793.39,528.30 794.15,528.12 795.13,528.04 794.81,514.45 793.76,514.26 793.45,514.00 793.29,513.64 793.26,513.16 793.38,512.58 780.35,508.68 779.64,510.86 778.94,512.61 778.26,513.93 777.59,514.83 776.93,515.29 776.28,515.33 772.64,528.43 775.87,529.75 777.13,530.63 778.16,531.66 778.96,532.83">
        <request index="0"  response="1001000000000000000" foes="1001000000001100000" cont="1"/>
        <request index="1"  response="0101100100000000000" foes="0101111110011100000" cont="0"/>
        <request index="2"  response="0101100000010000000" foes="0101111110011100000" cont="0"/>
        <request index="3"  response="0011100001010000000" foes="0011111001011100000" cont="1"/>
        <request index="4"  response="0011000001000000000" foes="0011100001000000000" cont="1"/>
        <request index="5"  response="1010000011000001111" foes="1010100011000001111" cont="0"/>
        <request index="6"  response="1010000011000001111" foes="1010100011000001111" cont="0"/>
        <request index="7"  response="0110011011000001110" foes="0110011011000001110" cont="1"/>
        <request index="8"  response="0110000000000000000" foes="0110011000000000000" cont="1"/>
        <request index="9"  response="0101100000010010000" foes="0101111000011111000" cont="0"/>
        <request index="10" response="1100100000010000110" foes="1100111000011100110" cont="1"/>
        <request index="11" response="1100000000000000110" foes="1100000000000000110" cont="1"/>
        <request index="12" response="1010000011100001110" foes="1010000011110001110" cont="0"/>
        <request index="13" response="1010000011100001110" foes="1010000011110001110" cont="0"/>
        <request index="14" response="1001000011001111110" foes="1001000011001111110" cont="1"/>
        <request index="15" response="0000000000000000000" foes="0000100001000011111" cont="0"/>
        <request index="16" response="0000000000000000000" foes="0000011000111111000" cont="0"/>
        <request index="17" response="0000000000000000000" foes="0000000111110000110" cont="0"/>
        <request index="18" response="0000000000000000000" foes="0000111110001100001" cont="0"/>
    </junction>
    <junction id="152" type="priority_stop" x="646.28" y="398.09" incLanes="153_0 153_1 260_0 260_1 260_2 -283_0 -283_1 :152_w1_0 :152_w2_0 :152_w0_0" intLanes=":152_6_0 :152_1_0 :152_2_0 :152_7_0 :152_4_0 :152_5_0 :152_c0_0 :152_c1_0 :152_c2_0" shape="641.60,404.59 651.97,403.74 651.95,400.63 652.37,398.36 653.01,396.49 653.67,394.63 654.14,392.35 654.21,389.24 640.63,389.97 640.47,391.05 640.22,391.39 639.85,391.61 639.37,391.70 638.76,391.66 637.17,401.94 639.56,402.53 640.41,402.93 641.04,403.41 641.43,403.97">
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
    <junction id="16" type="priority_stop" x="535.86" y="380.98" incLanes="283_0 283_1 17_0 17_1 -40_0 -40_1 -40_2 :16_w1_0 :16_w2_0 :16_w0_0" intLanes=":16_0_0 :16_1_0 :16_7_0 :16_3_0 :16_4_0 :16_4_1 :16_8_0 :16_c0_0 :16_c1_0 :16_c2_0" shape="540.45,386.95 542.04,376.68 540.92,376.35 540.49,376.09 540.16,375.76 539.91,375.37 539.75,374.92 526.53,378.11 526.81,379.75 526.78,380.34 526.62,380.93 526.35,381.60 525.96,382.47 538.35,388.09 538.85,387.36 539.18,387.12 539.56,386.98 539.98,386.92">
        <request index="0" response="1000001000" foes="1010001000" cont="0"/>
        <request index="1" response="0101111000" foes="0111111000" cont="0"/>
        <request index="2" response="0010000000" foes="0111000000" cont="1"/>
        <request index="3" response="0000000000" foes="1101000011" cont="0"/>
        <request index="4" response="0000000000" foes="1100000010" cont="0"/>
        <request index="5" response="0000000000" foes="1100000010" cont="0"/>
        <request index="6" response="0010001100" foes="1010001110" cont="1"/>
        <request index="7" response="0000000011" foes="0001000111" cont="0"/>
        <request index="8" response="0000111100" foes="0000111110" cont="0"/>
        <request index="9" response="0001111000" foes="0001111001" cont="0"/>
    </junction>
    <junction id="2" type="traffic_light" x="559.60" y="179.80" incLanes="-1057_0 -1057_1 -1057_2 743_0 743_1 743_2 3_0 3_1 3_2 :2_w1_0 :2_w2_0 :2_w0_0" intLanes=":2_8_0 :2_1_0 :2_2_0 :2_2_1 :2_9_0 :2_10_0 :2_11_0 :2_11_1 :2_c0_0 :2_c1_0 :2_c2_0" shape="567.55,186.50 563.53,170.18 560.47,170.51 559.38,170.24 558.31,169.72 557.09,168.98 555.50,168.08 549.08,180.07 549.74,180.70 549.90,181.14 549.94,181.65 549.87,182.24 549.69,182.92 565.61,188.28 566.04,187.45 566.33,187.12 566.68,186.85 567.09,186.64">
        <request index="0"  response="10100000000" foes="10100000000" cont="1"/>
        <request index="1"  response="01111100000" foes="01111110000" cont="0"/>
        <request index="2"  response="01101000000" foes="01111000000" cont="0"/>
        <request index="3"  response="01111000000" foes="01111000000" cont="0"/>
        <request index="4"  response="11011000010" foes="11011000010" cont="1"/>
        <request index="5"  response="11000000010" foes="11000000010" cont="1"/>
        <request index="6"  response="10100011110" foes="10100011110" cont="1"/>
        <request index="7"  response="10100011110" foes="10100011110" cont="1"/>
        <request index="8"  response="00000000000" foes="00011001111" cont="0"/>
        <request index="9"  response="00000000000" foes="00000111110" cont="0"/>
        <request index="10" response="00000000000" foes="00011110001" cont="0"/>
    </junction>
    <junction id="263" type="priority_stop" x="823.59" y="644.78" incLanes="-492_0 -492_1 -504_0 -504_1 264_0 264_1 -490_0 -490_1 :263_w1_0 :263_w2_0 :263_w3_0 :263_w0_0" intLanes=":263_12_0 :263_1_0 :263_13_0 :263_3_0 :263_4_0 :263_5_0 :263_14_0 :263_7_0 :263_15_0 :263_9_0 :263_10_0 :263_11_0 :263_c0_0 :263_c1_0 :263_c2_0 :263_c3_0" shape="820.22,652.91 830.33,650.44 830.28,649.31 830.45,648.86 830.76,648.49 831.21,648.20 831.78,647.99 829.12,637.94 827.77,637.62 827.12,636.96 826.48,635.95 825.87,634.60 825.27,632.91 812.31,637.04 812.42,638.09 812.26,638.44 811.96,638.68 811.51,638.81 810.92,638.83 810.31,649.21 813.12,649.46 815.47,649.86 817.36,650.40 818.78,651.09 819.73,651.93">
        <request index="0"  response="1000000000000000" foes="1001000100010000" cont="1"/>
        <request index="1"  response="0000000000000000" foes="0101110100110000" cont="0"/>
        <request index="2"  response="0010000011000000" foes="0011110011110000" cont="1"/>
        <request index="3"  response="0001000010000000" foes="0011100010000000" cont="0"/>
        <request index="4"  response="0000000110000111" foes="1010100110000111" cont="0"/>
        <request index="5"  response="0100010110000110" foes="0110010110000110" cont="0"/>
        <request index="6"  response="0010000000000000" foes="0110010000000100" cont="1"/>
        <request index="7"  response="0000000000000000" foes="0101110000111100" cont="0"/>
        <request index="8"  response="1000000000000011" foes="1100110000110011" cont="1"/>
        <request index="9"  response="0100000000000000" foes="1100000000000000" cont="0"/>
        <request index="10" response="0000000111000110" foes="1010000111100110" cont="0"/>
        <request index="11" response="0001000110011110" foes="1001000110011110" cont="0"/>
        <request index="12" response="0000000010000111" foes="0000100010001111" cont="0"/>
        <request index="13" response="0000010000111000" foes="0000010001111100" cont="0"/>
        <request index="14" response="0000000111000010" foes="0000001111100010" cont="0"/>
        <request index="15" response="0000111000010000" foes="0000111100010001" cont="0"/>
    </junction>
    <junction id="265" type="priority_stop" x="892.26" y="520.51" incLanes="695_0 695_1 695_2 266_0 266_1 266_2 :265_w1_0" intLanes=":265_0_0 :265_1_0 :265_c0_0" shape="884.72,527.47 898.20,525.67 897.26,521.50 895.65,518.12 893.38,515.51 890.45,513.67 886.85,512.62 882.59,512.34 882.92,525.94 883.82,526.09 884.16,526.30 884.42,526.60 884.61,526.99">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="100" foes="100" cont="0"/>
        <request index="2" response="001" foes="011" cont="0"/>
    </junction>
    <junction id="281" type="priority_stop" x="812.59" y="430.21" incLanes="-1388_0 -1388_1 282_0 282_1 282_2 :281_w1_0" intLanes=":281_0_0 :281_2_0 :281_c0_0" shape="811.95,420.61 803.59,426.79 804.04,427.62 804.15,428.06 804.19,428.50 804.16,428.96 804.05,429.43 817.08,433.33 817.06,430.08 816.42,428.09 815.35,425.84 813.86,423.35">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="100" foes="100" cont="1"/>
        <request index="2" response="001" foes="011" cont="0"/>
    </junction>
    <junction id="284" type="priority_stop" x="454.34" y="716.39" incLanes="285_0 285_1 1356_0 1356_1 1356_2 -1256_0 -1256_1 :284_w1_0 :284_w2_0 :284_w0_0" intLanes=":284_0_0 :284_1_0 :284_6_0 :284_3_0 :284_4_0 :284_5_0 :284_c0_0 :284_c1_0 :284_c2_0" shape="464.94,714.93 458.69,706.61 457.16,706.76 456.04,706.34 454.68,705.59 453.09,704.51 451.26,703.11 442.72,713.69 443.38,714.47 443.42,714.82 443.28,715.15 442.95,715.45 442.43,715.71 446.43,725.32 450.61,723.57 453.70,722.23 456.18,720.98 458.55,719.55 461.30,717.63">
        <request index="0" response="000001000" foes="101001000" cont="0"/>
        <request index="1" response="010111000" foes="011111000" cont="0"/>
        <request index="2" response="001000000" foes="011100000" cont="1"/>
        <request index="3" response="100000000" foes="110100011" cont="0"/>
        <request index="4" response="010000000" foes="110000010" cont="0"/>
        <request index="5" response="000001100" foes="101001110" cont="0"/>
        <request index="6" response="000100011" foes="000100111" cont="0"/>
        <request index="7" response="000001100" foes="000011110" cont="0"/>
        <request index="8" response="000110001" foes="000111001" cont="0"/>
    </junction>
    <junction id="286" type="priority_stop" x="561.68" y="792.16" incLanes="-609_0 -609_1 287_0 287_1 287_2 :286_w1_0" intLanes=":286_0_0 :286_1_0 :286_3_0 :286_c0_0" shape="572.77,793.17 567.53,780.62 554.31,783.81 555.87,788.38 558.03,791.74 560.80,793.90 564.18,794.86 568.17,794.62">
        <request index="0" response="0000" foes="1000" cont="0"/>
        <request index="1" response="1000" foes="1000" cont="0"/>
        <request index="2" response="1000" foes="1000" cont="1"/>
        <request index="3" response="0001" foes="0111" cont="0"/>
    </junction>
    <junction id="350" type="priority_stop" x="665.35" y="683.15" incLanes="-473_0 -473_1 351_0 351_1 -471_0 -471_1 -471_2 :350_w1_0 :350_w2_0 :350_w0_0" intLanes=":350_0_0 :350_7_0 :350_2_0 :350_3_0 :350_8_0 :350_8_1 :350_6_0 :350_c0_0 :350_c1_0 :350_c2_0" shape="671.82,684.84 665.66,676.46 663.85,676.96 662.39,677.00 660.55,676.88 658.35,676.63 655.77,676.22 653.46,689.63 654.51,690.03 654.84,690.37 655.04,690.80 655.11,691.32 655.04,691.93 668.38,694.57 668.70,692.31 668.80,690.48 668.92,688.96 669.31,687.60 670.20,686.27">
        <request index="0" response="0000000000" foes="1010001000" cont="0"/>
        <request index="1" response="0101110000" foes="0111111000" cont="1"/>
        <request index="2" response="0011000000" foes="0111000000" cont="0"/>
        <request index="3" response="1001000011" foes="1101000011" cont="0"/>
        <request index="4" response="0100000000" foes="1100000010" cont="1"/>
        <request index="5" response="0100000000" foes="1100000010" cont="1"/>
        <request index="6" response="0000000000" foes="1010001110" cont="0"/>
        <request index="7" response="0001000011" foes="0001000111" cont="0"/>
        <request index="8" response="0000001100" foes="0000111110" cont="0"/>
        <request index="9" response="0001110001" foes="0001111001" cont="0"/>
    </junction>
    <junction id="362" type="traffic_light" x="362.76" y="305.61" incLanes="363_0 363_1 363_2 -489_0 -489_1 -489_2 -479_0 -479_1 -481_0 -481_1 :362_w1_0 :362_w2_0 :362_w3_0 :362_w0_0" intLanes=":362_16_0 :362_1_0 :362_1_1 :362_17_0 :362_18_0 :362_5_0 :362_5_1 :362_19_0 :362_20_0 :362_9_0 :362_9_1 :362_21_0 :362_22_0 :362_13_0 :362_13_1 :362_23_0 :362_c0_0 :362_c1_0 :362_c2_0 :362_c3_0" shape="365.84,317.49 374.81,303.28 374.02,302.30 373.87,301.62 373.90,300.80 374.10,299.86 374.46,298.78 358.82,292.65 358.25,293.53 357.90,293.71 357.50,293.71 357.07,293.54 356.59,293.18 347.56,303.35 349.86,305.68 350.50,306.62 350.81,307.40 350.79,308.04 350.42,308.52 358.70,319.31 361.51,317.56 362.75,317.12 363.89,316.96 364.92,317.08">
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
    <junction id="39" type="traffic_light" x="482.45" y="498.77" incLanes="-46_0 -46_1 -46_2 40_0 40_1 -124_0 -124_1 -124_2 -48_0 -48_1 :39_w1_0 :39_w2_0 :39_w3_0 :39_w0_0" intLanes=":39_16_0 :39_1_0 :39_1_1 :39_17_0 :39_18_0 :39_5_0 :39_5_1 :39_19_0 :39_20_0 :39_9_0 :39_9_1 :39_21_0 :39_22_0 :39_13_0 :39_13_1 :39_23_0 :39_c0_0 :39_c1_0 :39_c2_0 :39_c3_0" shape="483.75,512.10 495.75,500.34 494.04,498.52 492.70,496.90 491.72,495.49 491.11,494.29 490.87,493.30 490.99,492.52 478.61,486.91 477.55,487.75 476.65,487.90 475.50,487.86 474.10,487.64 472.44,487.23 467.89,503.40 468.80,503.86 468.98,504.16 468.97,504.51 468.78,504.90 468.39,505.35 477.95,515.02 480.55,512.76 481.60,512.12 482.49,511.79 483.20,511.79">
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
    <junction id="4" type="traffic_light" x="640.38" y="289.12" incLanes="-260_0 -260_1 -1362_0 -1362_1 -882_0 -882_1 -882_2 5_0 5_1 5_2 :4_w1_0 :4_w2_0 :4_w3_0 :4_w0_0" intLanes=":4_16_0 :4_1_0 :4_1_1 :4_17_0 :4_18_0 :4_5_0 :4_5_1 :4_19_0 :4_20_0 :4_9_0 :4_9_1 :4_21_0 :4_22_0 :4_13_0 :4_13_1 :4_23_0 :4_c0_0 :4_c1_0 :4_c2_0 :4_c3_0" shape="635.81,300.98 649.39,300.25 649.54,299.22 649.78,298.93 650.12,298.80 650.58,298.82 651.15,298.99 656.16,286.35 654.01,285.41 652.26,284.46 650.90,283.51 649.95,282.55 649.41,281.58 649.26,280.60 632.48,279.68 632.20,280.82 631.91,281.24 631.50,281.57 631.00,281.80 630.39,281.94 632.53,298.60 634.29,298.68 634.92,298.99 635.38,299.48 635.68,300.14">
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
    <junction id="45" type="traffic_light" x="576.13" y="594.36" incLanes="-131_0 -131_1 46_0 46_1 46_2 -141_0 -141_1 -141_2 :45_w1_0 :45_w2_0 :45_w0_0" intLanes=":45_0_0 :45_7_0 :45_8_0 :45_9_0 :45_10_0 :45_5_0 :45_5_1 :45_c0_0 :45_c1_0 :45_c2_0" shape="587.35,587.67 576.31,579.73 575.51,580.47 575.08,580.59 574.65,580.54 574.20,580.31 573.74,579.92 561.74,591.68 563.54,593.83 564.06,594.75 564.31,595.55 564.31,596.26 564.06,596.85 575.15,604.73">
        <request index="0" response="1010001000" foes="1010001000" cont="0"/>
        <request index="1" response="0111101000" foes="0111101000" cont="1"/>
        <request index="2" response="0111100000" foes="0111100000" cont="1"/>
        <request index="3" response="1101100011" foes="1101100011" cont="1"/>
        <request index="4" response="1100000000" foes="1100000000" cont="1"/>
        <request index="5" response="1010001100" foes="1010001110" cont="0"/>
        <request index="6" response="1010001000" foes="1010001110" cont="0"/>
        <request index="7" response="0000000000" foes="0001100111" cont="0"/>
        <request index="8" response="0000000000" foes="0000011110" cont="0"/>
        <request index="9" response="0000000000" foes="0001111001" cont="0"/>
    </junction>
    <junction id="47" type="priority_stop" x="390.69" y="589.44" incLanes="48_0 48_1 48_2 -776_0 -776_1 -778_0 -778_1 :47_w1_0 :47_w2_0 :47_w0_0" intLanes=":47_0_0 :47_0_1 :47_7_0 :47_3_0 :47_4_0 :47_8_0 :47_6_0 :47_c0_0 :47_c1_0 :47_c2_0" shape="400.33,591.72 390.77,582.05 388.98,583.23 387.83,583.63 386.51,583.91 385.01,584.06 383.34,584.08 383.05,597.68 384.15,597.92 384.52,598.21 384.78,598.60 384.92,599.11 384.95,599.72 398.53,600.43 398.40,596.89 398.33,595.58 398.51,594.38 399.12,593.14">
        <request index="0" response="0000000000" foes="1010010000" cont="0"/>
        <request index="1" response="0000000000" foes="1010010000" cont="0"/>
        <request index="2" response="0101000000" foes="0111010000" cont="1"/>
        <request index="3" response="0011000000" foes="0111000000" cont="0"/>
        <request index="4" response="1001000111" foes="1101000111" cont="0"/>
        <request index="5" response="0100000000" foes="1100000000" cont="1"/>
        <request index="6" response="0000000000" foes="1010011100" cont="0"/>
        <request index="7" response="0001000111" foes="0001001111" cont="0"/>
        <request index="8" response="0000011000" foes="0000111100" cont="0"/>
        <request index="9" response="0001100011" foes="0001110011" cont="0"/>
    </junction>
    <junction id="470" type="traffic_light" x="651.11" y="754.88" incLanes="766_0 766_1 766_2 471_0 471_1 609_0 609_1 609_2 -1330_0 -1330_1 -1330_2 :470_w1_0 :470_w2_0 :470_w3_0 :470_w0_0" intLanes=":470_14_0 :470_1_0 :470_15_0 :470_16_0 :470_4_0 :470_4_1 :470_17_0 :470_18_0 :470_8_0 :470_19_0 :470_20_0 :470_11_0 :470_11_1 :470_21_0 :470_c0_0 :470_c1_0 :470_c2_0 :470_c3_0" shape="660.84,763.98 661.79,750.41 659.37,750.02 658.56,749.69 658.02,749.27 657.75,748.75 657.75,748.14 644.41,745.49 643.05,747.77 641.69,748.93 639.88,750.12 637.61,751.32 634.88,752.55 640.11,765.10 641.12,764.89 641.46,765.02 641.69,765.30 641.80,765.73 641.81,766.32 658.56,767.61 658.94,765.53 659.27,764.82 659.70,764.32 660.22,764.04">
        <request index="0"  response="100100000000000000" foes="100100000000110000" cont="1"/>
        <request index="1"  response="010110010001000000" foes="010111111001110000" cont="0"/>
        <request index="2"  response="001110000101000000" foes="001111100101110000" cont="1"/>
        <request index="3"  response="001100000100000000" foes="001110000100000000" cont="1"/>
        <request index="4"  response="101000001100000111" foes="101010001100000111" cont="0"/>
        <request index="5"  response="101000001100000111" foes="101010001100000111" cont="0"/>
        <request index="6"  response="011001111100000110" foes="011001111100000110" cont="1"/>
        <request index="7"  response="011000000000000000" foes="011001100000000000" cont="1"/>
        <request index="8"  response="010110000001001000" foes="010111100001111100" cont="0"/>
        <request index="9"  response="110010000001000010" foes="110011100001110010" cont="1"/>
        <request index="10" response="110000000000000010" foes="110000000001000010" cont="1"/>
        <request index="11" response="101000001110000110" foes="101000001111000110" cont="0"/>
        <request index="12" response="101000001110000110" foes="101000001111000110" cont="0"/>
        <request index="13" response="100100001100111110" foes="100100001100111110" cont="1"/>
        <request index="14" response="000000000000000000" foes="000010000100001111" cont="0"/>
        <request index="15" response="000000000000000000" foes="000001100011111100" cont="0"/>
        <request index="16" response="000000000000000000" foes="000000011111000010" cont="0"/>
        <request index="17" response="000000000000000000" foes="000011111000110001" cont="0"/>
    </junction>
    <junction id="472" type="priority_stop" x="725.35" y="639.03" incLanes="490_0 490_1 473_0 473_1 :472_w1_0" intLanes=":472_0_0 :472_1_0 :472_c0_0" shape="726.92,644.33 727.53,633.95 724.84,633.91 723.89,634.09 722.99,634.46 722.00,635.06 720.76,635.95">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="000" foes="100" cont="0"/>
        <request index="2" response="011" foes="011" cont="0"/>
    </junction>
    <junction id="478" type="dead_end" x="299.00" y="249.01" incLanes="479_0 479_1 479_2" intLanes="" shape="299.00,249.01 293.42,255.29 299.00,249.01"/>
    <junction id="480" type="traffic_light" x="252.79" y="389.94" incLanes="-619_0 -619_1 481_0 481_1 481_2 -623_0 -623_1 -623_2 :480_w1_0 :480_w2_0 :480_w0_0" intLanes=":480_6_0 :480_7_0 :480_8_0 :480_3_0 :480_4_0 :480_9_0 :480_c0_0 :480_c1_0 :480_c2_0" shape="250.07,399.86 260.12,397.15 260.62,395.52 261.50,394.41 262.81,393.09 264.53,391.59 266.67,389.88 258.39,379.09 255.75,380.89 253.61,381.87 251.66,382.33 249.61,382.56 247.13,382.85 243.93,383.50 247.23,396.69 248.37,396.83 248.87,397.25 249.32,397.89 249.72,398.76">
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
    <junction id="488" type="priority_stop" x="403.94" y="200.52" incLanes="-625_0 -625_1 -625_2 489_0 489_1 489_2 :488_w1_0" intLanes=":488_0_0 :488_0_1 :488_2_0 :488_2_1 :488_c0_0" shape="410.94,205.68 400.46,192.55 397.96,194.67 397.20,195.55 396.59,196.54 396.00,197.81 395.30,199.55">
        <request index="0" response="00000" foes="10000" cont="0"/>
        <request index="1" response="00000" foes="10000" cont="0"/>
        <request index="2" response="00000" foes="10000" cont="0"/>
        <request index="3" response="00000" foes="10000" cont="0"/>
        <request index="4" response="01111" foes="01111" cont="0"/>
    </junction>
    <junction id="491" type="traffic_light" x="855.17" y="774.11" incLanes="-644_0 -644_1 -644_2 492_0 492_1 -694_0 -694_1 -630_0 -630_1 -630_2 :491_w1_0 :491_w2_0 :491_w3_0 :491_w0_0" intLanes=":491_13_0 :491_1_0 :491_1_1 :491_14_0 :491_15_0 :491_5_0 :491_16_0 :491_17_0 :491_8_0 :491_18_0 :491_19_0 :491_11_0 :491_20_0 :491_c0_0 :491_c1_0 :491_c2_0 :491_c3_0" shape="860.25,783.29 862.11,769.82 860.44,768.97 859.72,768.11 859.07,766.94 858.49,765.48 857.99,763.73 847.88,766.20 847.68,767.22 847.18,767.54 846.43,767.72 845.41,767.76 844.13,767.68 842.66,781.20 843.71,781.53 844.03,781.85 844.21,782.25 844.25,782.75 844.15,783.35 857.33,786.70 858.07,784.69 858.53,784.01 859.05,783.55 859.62,783.31">
        <request index="0"  response="10010000000000000" foes="10010001000100000" cont="1"/>
        <request index="1"  response="01011010000000000" foes="01011111001100000" cont="0"/>
        <request index="2"  response="01011000001000000" foes="01011111001100000" cont="0"/>
        <request index="3"  response="00111000111000000" foes="00111100111100000" cont="1"/>
        <request index="4"  response="00110000100000000" foes="00111000100000000" cont="1"/>
        <request index="5"  response="10100001100001111" foes="10101001100001111" cont="0"/>
        <request index="6"  response="01100101100001110" foes="01100101100001110" cont="1"/>
        <request index="7"  response="01100000000000000" foes="01100100000001000" cont="1"/>
        <request index="8"  response="01011000001010000" foes="01011100001111000" cont="0"/>
        <request index="9"  response="11001000001000111" foes="11001100001100111" cont="1"/>
        <request index="10" response="11000000000000110" foes="11000000000000110" cont="1"/>
        <request index="11" response="10100001110001110" foes="10100001111001110" cont="0"/>
        <request index="12" response="10010001100111110" foes="10010001100111110" cont="1"/>
        <request index="13" response="00000000000000000" foes="00001000100011111" cont="0"/>
        <request index="14" response="00000000000000000" foes="00000100011111000" cont="0"/>
        <request index="15" response="00000000000000000" foes="00000011111000110" cont="0"/>
        <request index="16" response="00000000000000000" foes="00001111000100001" cont="0"/>
    </junction>
    <junction id="503" type="traffic_light" x="905.95" y="622.97" incLanes="-703_0 -703_1 -711_0 -711_1 -711_2 -695_0 -695_1 504_0 504_1 :503_w1_0 :503_w2_0 :503_w3_0 :503_w0_0" intLanes=":503_14_0 :503_1_0 :503_1_1 :503_15_0 :503_16_0 :503_5_0 :503_17_0 :503_18_0 :503_8_0 :503_19_0 :503_20_0 :503_11_0 :503_11_1 :503_21_0 :503_c0_0 :503_c1_0 :503_c2_0 :503_c3_0" shape="902.38,633.21 912.64,631.51 913.05,630.19 913.73,629.52 914.72,628.85 916.03,628.18 917.65,627.50 911.67,611.80 910.60,611.98 910.20,611.84 909.89,611.55 909.67,611.12 909.53,610.53 896.05,612.33 896.31,614.67 896.40,616.62 896.33,618.17 896.10,619.32 895.70,620.09 895.14,620.45 897.80,630.51 900.07,630.34 900.92,630.66 901.59,631.24 902.08,632.09">
        <request index="0"  response="100100000000100000" foes="100100001000100000" cont="1"/>
        <request index="1"  response="010111110001100000" foes="010111111001100000" cont="0"/>
        <request index="2"  response="010111110001100000" foes="010111111001100000" cont="0"/>
        <request index="3"  response="001111100101100000" foes="001111100101100000" cont="1"/>
        <request index="4"  response="001100000000000000" foes="001110000100000000" cont="1"/>
        <request index="5"  response="101000001000001001" foes="101010001100001111" cont="0"/>
        <request index="6"  response="011001101000001000" foes="011001101100001110" cont="1"/>
        <request index="7"  response="011001100000000000" foes="011001100000000000" cont="1"/>
        <request index="8"  response="010111100001110000" foes="010111100001111000" cont="0"/>
        <request index="9"  response="110011100001100111" foes="110011100001100111" cont="1"/>
        <request index="10" response="110000000000000000" foes="110000000000000110" cont="1"/>
        <request index="11" response="101000001010000000" foes="101000001111001110" cont="0"/>
        <request index="12" response="101000001000001000" foes="101000001111001110" cont="0"/>
        <request index="13" response="100100001000111000" foes="100100001100111110" cont="1"/>
        <request index="14" response="000000000000000000" foes="000010000100011111" cont="0"/>
        <request index="15" response="000000000000000000" foes="000001100011111000" cont="0"/>
        <request index="16" response="000000000000000000" foes="000000011111000110" cont="0"/>
        <request index="17" response="000000000000000000" foes="000011111000100001" cont="0"/>
    </junction>
    <junction id="6" type="traffic_light" x="450.48" y="360.93" incLanes="7_0 7_1 7_2 -363_0 -363_1 -363_2 -128_0 -128_1 -128_2 :6_w1_0 :6_w2_0 :6_w0_0" intLanes=":6_0_0 :6_0_1 :6_7_0 :6_8_0 :6_9_0 :6_10_0 :6_6_0 :6_c0_0 :6_c1_0 :6_c2_0" shape="462.89,361.51 454.17,351.07 452.57,351.32 451.34,350.98 449.83,350.34 448.03,349.39 445.95,348.14 436.98,362.35 437.80,363.13 437.97,363.56 437.99,364.04 437.85,364.54 437.56,365.08 451.49,374.46 453.55,371.40 455.12,369.15 456.51,367.38 458.06,365.74 460.08,363.89">
        <request index="0" response="1010000000" foes="1010010000" cont="0"/>
        <request index="1" response="1010010000" foes="1010010000" cont="0"/>
        <request index="2" response="0111010000" foes="0111010000" cont="1"/>
        <request index="3" response="0111000000" foes="0111000000" cont="1"/>
        <request index="4" response="1101000111" foes="1101000111" cont="1"/>
        <request index="5" response="1100000000" foes="1100000000" cont="1"/>
        <request index="6" response="1010011000" foes="1010011100" cont="0"/>
        <request index="7" response="0000000000" foes="0001001111" cont="0"/>
        <request index="8" response="0000000000" foes="0000111100" cont="0"/>
        <request index="9" response="0000000000" foes="0001110011" cont="0"/>
    </junction>
    <junction id="618" type="traffic_light" x="277.97" y="483.50" incLanes="-730_0 -730_1 -730_2 719_0 719_1 719_2 619_0 619_1 :618_w1_0 :618_w2_0 :618_w0_0" intLanes=":618_0_0 :618_6_0 :618_7_0 :618_8_0 :618_9_0 :618_5_0 :618_c0_0 :618_c1_0 :618_c2_0" shape="272.27,496.02 285.51,492.92 285.48,491.80 285.67,491.39 285.99,491.06 286.45,490.83 287.04,490.69 284.66,474.06 282.54,474.14 281.75,473.97 281.14,473.67 280.70,473.23 280.44,472.66 270.39,475.36 271.30,479.67 271.55,482.92 271.46,485.66 271.33,488.40 271.50,491.68">
        <request index="0" response="101001000" foes="101001000" cont="0"/>
        <request index="1" response="011101000" foes="011101000" cont="1"/>
        <request index="2" response="011100000" foes="011100000" cont="1"/>
        <request index="3" response="110100011" foes="110100011" cont="1"/>
        <request index="4" response="110000000" foes="110000000" cont="1"/>
        <request index="5" response="101001100" foes="101001110" cont="0"/>
        <request index="6" response="000000000" foes="000100111" cont="0"/>
        <request index="7" response="000000000" foes="000011110" cont="0"/>
        <request index="8" response="000000000" foes="000111001" cont="0"/>
    </junction>
    <junction id="622" type="traffic_light" x="121.37" y="422.77" incLanes="-734_0 -734_1 623_0 623_1 -742_0 -742_1 -738_0 -738_1 -738_2 :622_w1_0 :622_w2_0 :622_w3_0 :622_w0_0" intLanes=":622_13_0 :622_1_0 :622_14_0 :622_15_0 :622_4_0 :622_16_0 :622_17_0 :622_7_0 :622_18_0 :622_19_0 :622_10_0 :622_10_1 :622_20_0 :622_c0_0 :622_c1_0 :622_c2_0 :622_c3_0" shape="118.84,431.63 128.70,428.35 128.57,427.24 128.72,426.81 129.01,426.45 129.44,426.17 130.01,425.97 126.72,412.78 124.48,412.84 123.52,412.47 122.67,411.82 121.93,410.90 121.29,409.71 111.77,413.91 112.00,414.96 111.89,415.36 111.61,415.68 111.19,415.92 110.61,416.07 112.88,429.48 115.75,429.35 116.85,429.60 117.73,430.06 118.39,430.74">
        <request index="0"  response="10010000000010000" foes="10010000100010000" cont="1"/>
        <request index="1"  response="01011111000110000" foes="01011111100110000" cont="0"/>
        <request index="2"  response="00111110010110000" foes="00111110010110000" cont="1"/>
        <request index="3"  response="00110000000000000" foes="00111000010000000" cont="1"/>
        <request index="4"  response="10100000100000101" foes="10101000110000111" cont="0"/>
        <request index="5"  response="01100111100000100" foes="01100111110000110" cont="1"/>
        <request index="6"  response="01100110000000000" foes="01100110000000000" cont="1"/>
        <request index="7"  response="01011110000111000" foes="01011110000111100" cont="0"/>
        <request index="8"  response="11001110000110011" foes="11001110000110011" cont="1"/>
        <request index="9"  response="11000000000000000" foes="11000000000100010" cont="1"/>
        <request index="10" response="10100000101000000" foes="10100000111100110" cont="0"/>
        <request index="11" response="10100000100000100" foes="10100000111100110" cont="0"/>
        <request index="12" response="10010000100011100" foes="10010000110011110" cont="1"/>
        <request index="13" response="00000000000000000" foes="00001000010001111" cont="0"/>
        <request index="14" response="00000000000000000" foes="00000110001111100" cont="0"/>
        <request index="15" response="00000000000000000" foes="00000001111100010" cont="0"/>
        <request index="16" response="00000000000000000" foes="00001111100010001" cont="0"/>
    </junction>
    <junction id="624" type="traffic_light" x="481.91" y="138.24" incLanes="-743_0 -743_1 -759_0 -759_1 -759_2 -749_0 -749_1 625_0 625_1 625_2 :624_w1_0 :624_w2_0 :624_w3_0 :624_w0_0" intLanes=":624_15_0 :624_1_0 :624_1_1 :624_16_0 :624_17_0 :624_5_0 :624_5_1 :624_18_0 :624_19_0 :624_9_0 :624_9_1 :624_20_0 :624_21_0 :624_13_0 :624_22_0 :624_c0_0 :624_c1_0 :624_c2_0 :624_c3_0" shape="487.75,147.26 494.17,135.27 493.30,134.47 493.09,133.93 493.03,133.31 493.13,132.60 493.37,131.80 480.67,126.93 480.03,127.72 479.58,127.77 479.06,127.59 478.44,127.18 477.75,126.54 468.02,136.04 468.62,136.97 468.68,137.42 468.57,137.87 468.29,138.30 467.85,138.72 478.34,151.84 480.60,150.12 482.59,148.78 484.30,147.82 485.73,147.25 486.88,147.06">
        <request index="0"  response="1001000000001100000" foes="1001000000001100000" cont="1"/>
        <request index="1"  response="0101111000011100000" foes="0101111100011100000" cont="0"/>
        <request index="2"  response="0101111000011100000" foes="0101111100011100000" cont="0"/>
        <request index="3"  response="0011110011111100000" foes="0011110011111100000" cont="1"/>
        <request index="4"  response="0011000000000000000" foes="0011000011000000000" cont="1"/>
        <request index="5"  response="1010000000000001001" foes="1010100111000001111" cont="0"/>
        <request index="6"  response="1010000100000001000" foes="1010100111000001111" cont="0"/>
        <request index="7"  response="0110010100000001000" foes="0110010111000001110" cont="1"/>
        <request index="8"  response="0110010000000000000" foes="0110010000000001000" cont="1"/>
        <request index="9"  response="0101110000011110000" foes="0101110000011111000" cont="0"/>
        <request index="10" response="0101110000011110000" foes="0101110000011111000" cont="0"/>
        <request index="11" response="1100110000011100110" foes="1100110000011100110" cont="1"/>
        <request index="12" response="1100000000000000000" foes="1100000000000000110" cont="1"/>
        <request index="13" response="1010000100100001000" foes="1010000111110001110" cont="0"/>
        <request index="14" response="1001000100001101000" foes="1001000111001101110" cont="1"/>
        <request index="15" response="0000000000000000000" foes="0000100011000011111" cont="0"/>
        <request index="16" response="0000000000000000000" foes="0000010000111111000" cont="0"/>
        <request index="17" response="0000000000000000000" foes="0000001111110000110" cont="0"/>
        <request index="18" response="0000000000000000000" foes="0000111100001100001" cont="0"/>
    </junction>
    <junction id="629" type="priority_stop" x="826.15" y="888.25" incLanes="-764_0 -764_1 630_0 630_1 -762_0 -762_1 :629_w1_0 :629_w2_0 :629_w0_0" intLanes=":629_0_0 :629_1_0 :629_7_0 :629_3_0 :629_4_0 :629_4_1 :629_8_0 :629_c0_0 :629_c1_0 :629_c2_0" shape="829.10,898.11 838.38,888.16 836.70,886.55 835.35,885.14 834.32,883.93 833.63,882.94 833.26,882.14 833.22,881.56 820.04,878.20 819.62,880.59 819.50,882.54 819.41,884.19 819.05,885.64 818.14,887.03 816.39,888.46 823.87,899.81 826.29,898.41 827.25,898.03 828.03,897.85 828.65,897.87">
        <request index="0" response="1000000000" foes="1010000000" cont="0"/>
        <request index="1" response="0101111000" foes="0111111000" cont="0"/>
        <request index="2" response="0010000000" foes="0110000000" cont="1"/>
        <request index="3" response="0000000000" foes="1101000010" cont="0"/>
        <request index="4" response="0000000000" foes="1100000010" cont="0"/>
        <request index="5" response="0000000000" foes="1100000010" cont="0"/>
        <request index="6" response="0010001000" foes="1010001010" cont="1"/>
        <request index="7" response="0000000011" foes="0001000111" cont="0"/>
        <request index="8" response="0000111100" foes="0000111110" cont="0"/>
        <request index="9" response="0001111000" foes="0001111001" cont="0"/>
    </junction>
    <junction id="643" type="priority_stop" x="969.18" y="789.82" incLanes="-1382_0 -1382_1 644_0 644_1 :643_w1_0" intLanes=":643_0_0 :643_0_1 :643_2_0 :643_c0_0" shape="968.91,799.44 977.82,794.07 976.04,791.28 974.35,788.97 972.76,787.14 971.25,785.78 969.83,784.89 968.51,784.48 966.65,797.95 967.56,798.21 967.96,798.43 968.32,798.70 968.63,799.04">
        <request index="0" response="0000" foes="1000" cont="0"/>
        <request index="1" response="0000" foes="1000" cont="0"/>
        <request index="2" response="1000" foes="1000" cont="0"/>
        <request index="3" response="0011" foes="0111" cont="0"/>
    </junction>
    <junction id="693" type="priority_stop" x="727.13" y="760.18" incLanes="694_0 694_1 694_2 -766_0 -766_1 :693_w1_0" intLanes=":693_0_0 :693_0_1 :693_2_0 :693_c0_0" shape="728.24,768.75 729.71,755.23 725.54,754.86 724.60,768.42">
        <request index="0" response="0000" foes="1000" cont="0"/>
        <request index="1" response="0000" foes="1000" cont="0"/>
        <request index="2" response="0000" foes="1000" cont="0"/>
        <request index="3" response="0111" foes="0111" cont="0"/>
    </junction>
    <junction id="702" type="dead_end" x="919.81" y="706.47" incLanes="703_0 703_1" intLanes="" shape="919.81,706.47 924.94,705.62 919.81,706.47"/>
    <junction id="710" type="dead_end" x="1010.57" y="583.09" incLanes="711_0 711_1 711_2" intLanes="" shape="1010.57,583.09 1007.58,575.24 1010.57,583.09"/>
    <junction id="729" type="traffic_light" x="302.32" y="587.54" incLanes="-1183_0 -1183_1 776_0 776_1 776_2 730_0 730_1 -1165_0 -1165_1 -1235_0 -1235_1 -1235_2 :729_w1_0 :729_w2_0 :729_w3_0 :729_w4_0 :729_w0_0" intLanes=":729_23_0 :729_24_0 :729_2_0 :729_2_1 :729_25_0 :729_26_0 :729_27_0 :729_7_0 :729_7_1 :729_28_0 :729_29_0 :729_11_0 :729_30_0 :729_31_0 :729_32_0 :729_15_0 :729_33_0 :729_34_0 :729_35_0 :729_36_0 :729_36_1 :729_37_0 :729_38_0 :729_c0_0 :729_c1_0 :729_c2_0 :729_c3_0 :729_c4_0" shape="304.01,602.71 313.33,598.11 313.02,597.03 313.11,596.66 313.37,596.39 313.79,596.24 314.37,596.20 314.66,582.60 312.12,582.37 309.94,581.80 308.14,580.89 306.72,579.64 305.66,578.04 304.98,576.10 291.74,579.20 291.39,580.22 290.73,580.51 289.74,580.66 288.43,580.67 286.79,580.53 285.25,594.04 286.22,594.35 286.45,594.62 286.50,594.97 286.37,595.40 286.08,595.90 299.77,605.63 301.73,603.21 302.51,602.54 303.14,602.24 303.64,602.29">
        <request index="0"  response="1000100000000000000001000000" foes="1000100000000000000001000000" cont="1"/>
        <request index="1"  response="0100111111100001000111000000" foes="0100111111100001000111000000" cont="1"/>
        <request index="2"  response="0010111110011111001111000000" foes="0010111110011111001111000000" cont="0"/>
        <request index="3"  response="0010111100011111001111000000" foes="0010111110011111001111000000" cont="0"/>
        <request index="4"  response="0001111000011000111111000000" foes="0001111000011000111111000000" cont="1"/>
        <request index="5"  response="0001110000000000000000000000" foes="0001110000010000100000000000" cont="1"/>
        <request index="6"  response="1001010000000000000000010011" foes="1001010000010000100000011111" cont="1"/>
        <request index="7"  response="0101001111000001000000010010" foes="0101001111110011100000011110" cont="0"/>
        <request index="8"  response="0101001110000011000000010000" foes="0101001111110011100000011110" cont="0"/>
        <request index="9"  response="0011001100001011000000010000" foes="0011001110001011100000011100" cont="1"/>
        <request index="10" response="0011000000001000000000010000" foes="0011001000001000000000010000" cont="1"/>
        <request index="11" response="0010100000011000001111110000" foes="0010111000011000001111110000" cont="0"/>
        <request index="12" response="1010000000111000001110001110" foes="1010011000111000001110001110" cont="1"/>
        <request index="13" response="0110000110111000001110001100" foes="0110000110111000001110001100" cont="1"/>
        <request index="14" response="0110000010000000000000000000" foes="0110000110000000000000001100" cont="1"/>
        <request index="15" response="0101001110000011010000010000" foes="0101001110000011111000011100" cont="0"/>
        <request index="16" response="0100111110000011000111110000" foes="0100111110000011100111111100" cont="1"/>
        <request index="17" response="1100011110000011000110000010" foes="1100011110000011000110000010" cont="1"/>
        <request index="18" response="1100000000000000000110000010" foes="1100000000000000000110000010" cont="1"/>
        <request index="19" response="1010000000111100001110001110" foes="1010000000111110001110001110" cont="1"/>
        <request index="20" response="1010000000111100001110001110" foes="1010000000111110001110001110" cont="1"/>
        <request index="21" response="1001000000111001111110011110" foes="1001000000111001111110011110" cont="1"/>
        <request index="22" response="1000100000110001100001111110" foes="1000100000110001100001111110" cont="1"/>
        <request index="23" response="0000000000000000000000000000" foes="0000010000010000100000111111" cont="0"/>
        <request index="24" response="0000000000000000000000000000" foes="0000001000001000011111110000" cont="0"/>
        <request index="25" response="0000000000000000000000000000" foes="0000000110000111111000001100" cont="0"/>
        <request index="26" response="0000000000000000000000000000" foes="0000000001111110000110000010" cont="0"/>
        <request index="27" response="0000000000000000000000000000" foes="0000011111100001000001000001" cont="0"/>
    </junction>
    <junction id="733" type="priority_stop" x="144.17" y="491.38" incLanes="-937_0 -937_1 734_0 734_1 -895_0 -895_1 :733_w1_0 :733_w2_0 :733_w0_0" intLanes=":733_6_0 :733_1_0 :733_2_0 :733_7_0 :733_4_0 :733_5_0 :733_c0_0 :733_c1_0 :733_c2_0" shape="145.48,501.79 153.80,495.56 152.23,493.53 151.03,492.04 150.08,490.78 149.28,489.44 148.50,487.73 147.64,485.34 137.77,488.62 137.71,490.26 137.31,491.36 136.66,492.65 135.78,494.13 134.65,495.80 143.12,501.82 143.90,501.10 144.29,501.00 144.69,501.09 145.08,501.35">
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
    <junction id="737" type="dead_end" x="0.00" y="443.32" incLanes="738_0 738_1" intLanes="" shape="-0.00,443.32 0.87,448.45 -0.00,443.32"/>
    <junction id="741" type="dead_end" x="82.03" y="333.67" incLanes="742_0 742_1" intLanes="" shape="82.03,333.67 77.27,335.77 82.03,333.67"/>
    <junction id="748" type="dead_end" x="415.23" y="69.97" incLanes="749_0 749_1 749_2" intLanes="" shape="415.23,69.97 409.22,75.84 415.23,69.97"/>
    <junction id="758" type="priority_stop" x="516.50" y="47.95" incLanes="-1374_0 -1374_1 759_0 759_1 :758_w1_0" intLanes=":758_0_0 :758_0_1 :758_4_0 :758_4_1 :758_c0_0" shape="516.85,41.39 507.98,51.70 508.55,52.40 508.70,52.79 508.75,53.19 508.71,53.63 508.58,54.08 521.28,58.95 522.26,55.59 522.55,52.40 522.15,49.39 521.07,46.55 519.31,43.89">
        <request index="0" response="00000" foes="10000" cont="0"/>
        <request index="1" response="00000" foes="10000" cont="0"/>
        <request index="2" response="10000" foes="10000" cont="1"/>
        <request index="3" response="10000" foes="10000" cont="1"/>
        <request index="4" response="00011" foes="01111" cont="0"/>
    </junction>
    <junction id="761" type="dead_end" x="760.39" y="931.62" incLanes="762_0 762_1 762_2" intLanes="" shape="760.39,931.62 765.01,938.63 760.39,931.62"/>
    <junction id="763" type="dead_end" x="890.13" y="947.89" incLanes="764_0 764_1 764_2" intLanes="" shape="890.13,947.89 895.86,941.75 890.13,947.89"/>
    <junction id="777" type="traffic_light" x="386.90" y="661.93" incLanes="-1356_0 -1356_1 778_0 778_1 778_2 -1355_0 -1355_1 -1355_2 :777_w1_0 :777_w2_0 :777_w0_0" intLanes=":777_6_0 :777_7_0 :777_8_0 :777_3_0 :777_4_0 :777_9_0 :777_c0_0 :777_c1_0 :777_c2_0" shape="391.10,672.01 399.65,661.43 397.41,658.35 396.69,656.17 396.23,653.57 396.03,650.54 396.09,647.09 382.51,646.38 382.06,651.26 381.33,654.80 380.33,657.65 379.10,660.46 377.64,663.87 375.98,668.53 388.94,672.66 389.45,671.74 389.78,671.54 390.17,671.52 390.61,671.68">
        <request index="0" response="101001000" foes="101001000" cont="1"/>
        <request index="1" response="011111000" foes="011111000" cont="1"/>
        <request index="2" response="011000000" foes="011000000" cont="1"/>
        <request index="3" response="110000011" foes="110100011" cont="0"/>
        <request index="4" response="110000010" foes="110000010" cont="0"/>
        <request index="5" response="101001010" foes="101001010" cont="1"/>
        <request index="6" response="000000000" foes="000100111" cont="0"/>
        <request index="7" response="000000000" foes="000011110" cont="0"/>
        <request index="8" response="000000000" foes="000111001" cont="0"/>
    </junction>
    <junction id="881" type="traffic_light" x="647.54" y="158.16" incLanes="-1059_0 -1059_1 -1059_2 -1061_0 -1061_1 1057_0 1057_1 1057_2 882_0 882_1 882_2 :881_w1_0 :881_w2_0 :881_w3_0 :881_w0_0" intLanes=":881_16_0 :881_1_0 :881_1_1 :881_17_0 :881_18_0 :881_5_0 :881_5_1 :881_19_0 :881_20_0 :881_9_0 :881_9_1 :881_21_0 :881_22_0 :881_13_0 :881_13_1 :881_23_0 :881_c0_0 :881_c1_0 :881_c2_0 :881_c3_0" shape="657.41,167.99 659.70,151.35 657.95,150.89 657.42,150.55 657.11,150.13 657.04,149.64 657.19,149.06 644.73,143.62 643.50,145.93 641.95,147.96 640.08,149.70 637.90,151.15 635.39,152.32 632.58,153.19 636.59,169.50 637.66,169.46 638.02,169.65 638.27,169.97 638.40,170.43 638.42,171.02 655.20,171.94 655.55,169.63 655.87,168.84 656.28,168.31 656.80,168.03">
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
    <junction id="894" type="dead_end" x="99.99" y="553.48" incLanes="895_0 895_1" intLanes="" shape="99.99,553.48 104.23,556.49 99.99,553.48"/>
    <junction id="936" type="priority_stop" x="208.22" y="576.79" incLanes="1165_0 1165_1 1165_2 937_0 937_1 :936_w1_0" intLanes=":936_0_0 :936_1_0 :936_c0_0" shape="210.98,585.56 212.53,572.05 211.60,571.82 211.18,571.62 210.80,571.36 210.45,571.05 210.14,570.68 201.82,576.92 203.80,579.47 205.60,581.57 207.22,583.23 208.66,584.45 209.91,585.23">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="100" foes="100" cont="0"/>
        <request index="2" response="001" foes="011" cont="0"/>
    </junction>

    <junction id=":1_16_0" type="internal" x="512.38" y="316.78" incLanes=":1_0_0" intLanes=":1_5_0 :1_5_1 :1_10_0 :1_10_1 :1_c0_0 :1_c3_0"/>
    <junction id=":1_17_0" type="internal" x="528.69" y="302.45" incLanes=":1_3_0" intLanes=":1_5_0 :1_5_1 :1_7_0 :1_8_0 :1_9_0 :1_13_0 :1_13_1 :1_15_0 :1_c0_0 :1_c1_0"/>
    <junction id=":1_18_0" type="internal" x="522.46" y="315.58" incLanes=":1_4_0" intLanes=":1_9_0 :1_15_0 :1_c0_0 :1_c1_0"/>
    <junction id=":1_19_0" type="internal" x="529.35" y="304.51" incLanes=":1_7_0 -7_1" intLanes=":1_1_0 :1_1_1 :1_3_0 :1_9_0 :1_10_0 :1_10_1 :1_12_0 :1_13_0 :1_13_1 :1_c1_0 :1_c2_0"/>
    <junction id=":1_20_0" type="internal" x="528.08" y="297.68" incLanes=":1_8_0" intLanes=":1_3_0 :1_13_0 :1_13_1 :1_c1_0 :1_c2_0"/>
    <junction id=":1_21_0" type="internal" x="522.11" y="315.66" incLanes=":1_9_0" intLanes=":1_3_0 :1_4_0 :1_5_0 :1_5_1 :1_7_0 :1_13_0 :1_13_1 :1_15_0 :1_c0_0 :1_c2_0"/>
    <junction id=":1_22_0" type="internal" x="516.59" y="292.56" incLanes=":1_12_0" intLanes=":1_1_0 :1_1_1 :1_7_0 :1_c2_0 :1_c3_0"/>
    <junction id=":1_23_0" type="internal" x="509.69" y="310.43" incLanes=":1_15_0 -5_1 -5_2" intLanes=":1_1_0 :1_1_1 :1_3_0 :1_4_0 :1_5_0 :1_5_1 :1_9_0 :1_10_0 :1_10_1 :1_c0_0 :1_c3_0"/>
    <junction id=":123_8_0" type="internal" x="384.40" y="471.93" incLanes=":123_2_0 -719_1 -719_2" intLanes=":123_4_0 :123_6_0 :123_6_1 :123_c0_0 :123_c1_0"/>
    <junction id=":123_9_0" type="internal" x="388.38" y="466.10" incLanes=":123_3_0" intLanes=":123_6_0 :123_6_1 :123_c0_0 :123_c1_0"/>
    <junction id=":123_10_0" type="internal" x="375.89" y="470.12" incLanes=":123_4_0" intLanes=":123_0_0 :123_0_1 :123_2_0 :123_6_0 :123_6_1 :123_c1_0 :123_c2_0"/>
    <junction id=":123_11_0" type="internal" x="378.79" y="458.52" incLanes=":123_5_0" intLanes=":123_c1_0 :123_c2_0"/>
    <junction id=":1234_4_0" type="internal" x="246.11" y="675.06" incLanes=":1234_2_1" intLanes=":1234_c0_0"/>
    <junction id=":1255_8_0" type="internal" x="372.52" y="758.72" incLanes=":1255_0_0" intLanes=":1255_4_0 :1255_4_1 :1255_c0_0 :1255_c2_0"/>
    <junction id=":1255_8_1" type="internal" x="370.80" y="756.10" incLanes=":1255_0_1" intLanes=":1255_4_0 :1255_4_1 :1255_c0_0 :1255_c2_0"/>
    <junction id=":1255_9_0" type="internal" x="388.14" y="742.81" incLanes=":1255_2_0" intLanes=":1255_4_0 :1255_4_1 :1255_6_0 :1255_7_0 :1255_c0_0 :1255_c1_0"/>
    <junction id=":1255_10_0" type="internal" x="389.91" y="749.62" incLanes=":1255_3_0" intLanes=":1255_c0_0 :1255_c1_0"/>
    <junction id=":1255_11_0" type="internal" x="373.12" y="751.28" incLanes=":1255_7_0 1256_1" intLanes=":1255_2_0 :1255_4_0 :1255_4_1 :1255_c0_0 :1255_c2_0"/>
    <junction id=":130_6_0" type="internal" x="653.76" y="492.38" incLanes=":130_0_0" intLanes=":130_3_0 :130_c0_0 :130_c2_0"/>
    <junction id=":130_7_0" type="internal" x="652.00" y="482.45" incLanes=":130_1_0" intLanes=":130_3_0 :130_4_0 :130_5_0 :130_c0_0 :130_c1_0"/>
    <junction id=":130_8_0" type="internal" x="655.71" y="483.32" incLanes=":130_2_0" intLanes=":130_5_0 :130_c0_0 :130_c1_0"/>
    <junction id=":130_9_0" type="internal" x="650.66" y="488.98" incLanes=":130_5_0 -153_1" intLanes=":130_1_0 :130_2_0 :130_3_0 :130_c0_0 :130_c2_0"/>
    <junction id=":1354_4_0" type="internal" x="356.89" y="736.27" incLanes=":1354_2_0" intLanes=":1354_c0_0"/>
    <junction id=":1354_4_1" type="internal" x="360.56" y="737.44" incLanes=":1354_2_1" intLanes=":1354_c0_0"/>
    <junction id=":1361_6_0" type="internal" x="738.01" y="330.87" incLanes=":1361_1_0 1362_1 1362_2" intLanes=":1361_3_0 :1361_4_0 :1361_5_0 :1361_c0_0 :1361_c1_0"/>
    <junction id=":1361_7_0" type="internal" x="742.44" y="328.57" incLanes=":1361_2_0" intLanes=":1361_5_0 :1361_c0_0 :1361_c1_0"/>
    <junction id=":1361_8_0" type="internal" x="735.76" y="326.98" incLanes=":1361_3_0" intLanes=":1361_0_0 :1361_1_0 :1361_5_0 :1361_c1_0 :1361_c2_0"/>
    <junction id=":1361_9_0" type="internal" x="736.64" y="321.43" incLanes=":1361_4_0" intLanes=":1361_1_0 :1361_c1_0 :1361_c2_0"/>
    <junction id=":140_13_0" type="internal" x="523.56" y="667.17" incLanes=":140_0_0" intLanes=":140_4_0 :140_8_0 :140_c0_0 :140_c3_0"/>
    <junction id=":140_14_0" type="internal" x="532.44" y="654.05" incLanes=":140_1_0" intLanes=":140_4_0 :140_5_0 :140_8_0 :140_9_0 :140_9_1 :140_11_0 :140_12_0 :140_c0_0 :140_c2_0"/>
    <junction id=":140_15_0" type="internal" x="540.48" y="660.57" incLanes=":140_2_0" intLanes=":140_4_0 :140_5_0 :140_6_0 :140_7_0 :140_11_0 :140_12_0 :140_c0_0 :140_c1_0"/>
    <junction id=":140_16_0" type="internal" x="537.94" y="668.86" incLanes=":140_3_0" intLanes=":140_7_0 :140_12_0 :140_c0_0 :140_c1_0"/>
    <junction id=":140_17_0" type="internal" x="523.61" y="667.23" incLanes=":140_4_0" intLanes=":140_0_0 :140_1_0 :140_2_0 :140_7_0 :140_8_0 :140_12_0 :140_c1_0 :140_c3_0"/>
    <junction id=":140_18_0" type="internal" x="532.62" y="654.18" incLanes=":140_5_0" intLanes=":140_1_0 :140_2_0 :140_7_0 :140_8_0 :140_9_0 :140_9_1 :140_11_0 :140_c1_0 :140_c2_0"/>
    <junction id=":140_19_0" type="internal" x="540.63" y="659.69" incLanes=":140_6_0" intLanes=":140_2_0 :140_11_0 :140_c1_0 :140_c2_0"/>
    <junction id=":140_20_0" type="internal" x="534.03" y="669.81" incLanes=":140_7_0" intLanes=":140_2_0 :140_3_0 :140_4_0 :140_5_0 :140_11_0 :140_12_0 :140_c0_0 :140_c2_0"/>
    <junction id=":140_21_0" type="internal" x="523.37" y="663.31" incLanes=":140_11_0 141_1" intLanes=":140_1_0 :140_2_0 :140_5_0 :140_6_0 :140_7_0 :140_8_0 :140_c1_0 :140_c3_0"/>
    <junction id=":140_22_0" type="internal" x="521.94" y="664.42" incLanes=":140_12_0 141_1" intLanes=":140_1_0 :140_2_0 :140_3_0 :140_4_0 :140_7_0 :140_8_0 :140_c0_0 :140_c3_0"/>
    <junction id=":150_15_0" type="internal" x="777.33" y="526.48" incLanes=":150_0_0" intLanes=":150_5_0 :150_5_1 :150_10_0 :150_c0_0 :150_c3_0"/>
    <junction id=":150_16_0" type="internal" x="785.35" y="527.34" incLanes=":150_3_0 -282_1" intLanes=":150_5_0 :150_5_1 :150_7_0 :150_8_0 :150_9_0 :150_12_0 :150_12_1 :150_14_0 :150_c0_0 :150_c1_0"/>
    <junction id=":150_17_0" type="internal" x="789.24" y="526.86" incLanes=":150_4_0" intLanes=":150_9_0 :150_14_0 :150_c0_0 :150_c1_0"/>
    <junction id=":150_18_0" type="internal" x="790.62" y="523.80" incLanes=":150_7_0 151_1" intLanes=":150_1_0 :150_1_1 :150_3_0 :150_9_0 :150_10_0 :150_11_0 :150_12_0 :150_12_1 :150_c1_0 :150_c2_0"/>
    <junction id=":150_19_0" type="internal" x="790.87" y="516.97" incLanes=":150_8_0" intLanes=":150_3_0 :150_12_0 :150_12_1 :150_c1_0 :150_c2_0"/>
    <junction id=":150_20_0" type="internal" x="787.51" y="517.12" incLanes=":150_10_0 -264_1 -264_2" intLanes=":150_0_0 :150_1_0 :150_1_1 :150_5_0 :150_5_1 :150_7_0 :150_12_0 :150_12_1 :150_14_0 :150_c2_0 :150_c3_0"/>
    <junction id=":150_21_0" type="internal" x="782.38" y="513.46" incLanes=":150_11_0" intLanes=":150_1_0 :150_1_1 :150_7_0 :150_c2_0 :150_c3_0"/>
    <junction id=":150_22_0" type="internal" x="780.49" y="520.88" incLanes=":150_14_0 -266_1" intLanes=":150_1_0 :150_1_1 :150_3_0 :150_4_0 :150_5_0 :150_5_1 :150_9_0 :150_10_0 :150_c0_0 :150_c3_0"/>
    <junction id=":152_6_0" type="internal" x="641.59" y="399.57" incLanes=":152_0_0" intLanes=":152_3_0 :152_c0_0 :152_c2_0"/>
    <junction id=":152_7_0" type="internal" x="647.04" y="393.93" incLanes=":152_3_0 153_1" intLanes=":152_0_0 :152_1_0 :152_5_0 :152_c1_0 :152_c2_0"/>
    <junction id=":16_7_0" type="internal" x="537.72" y="378.43" incLanes=":16_2_0" intLanes=":16_6_0 :16_c0_0 :16_c1_0"/>
    <junction id=":16_8_0" type="internal" x="534.09" y="382.43" incLanes=":16_6_0 17_1" intLanes=":16_1_0 :16_2_0 :16_3_0 :16_c0_0 :16_c2_0"/>
    <junction id=":2_8_0" type="internal" x="564.82" y="183.79" incLanes=":2_0_0" intLanes=":2_c0_0 :2_c2_0"/>
    <junction id=":2_9_0" type="internal" x="556.54" y="177.09" incLanes=":2_4_0 -1057_2" intLanes=":2_1_0 :2_6_0 :2_6_1 :2_c1_0 :2_c2_0"/>
    <junction id=":2_10_0" type="internal" x="553.44" y="180.41" incLanes=":2_5_0" intLanes=":2_1_0 :2_c1_0 :2_c2_0"/>
    <junction id=":2_11_0" type="internal" x="560.61" y="175.07" incLanes=":2_6_0" intLanes=":2_1_0 :2_2_0 :2_2_1 :2_4_0 :2_c0_0 :2_c2_0"/>
    <junction id=":2_11_1" type="internal" x="561.42" y="178.36" incLanes=":2_6_1" intLanes=":2_1_0 :2_2_0 :2_2_1 :2_4_0 :2_c0_0 :2_c2_0"/>
    <junction id=":263_12_0" type="internal" x="814.50" y="646.12" incLanes=":263_0_0" intLanes=":263_4_0 :263_8_0 :263_c0_0 :263_c3_0"/>
    <junction id=":263_13_0" type="internal" x="823.34" y="648.23" incLanes=":263_2_0 264_1" intLanes=":263_4_0 :263_5_0 :263_6_0 :263_7_0 :263_10_0 :263_11_0 :263_c0_0 :263_c1_0"/>
    <junction id=":263_14_0" type="internal" x="825.66" y="640.47" incLanes=":263_6_0" intLanes=":263_2_0 :263_10_0 :263_c1_0 :263_c2_0"/>
    <junction id=":263_15_0" type="internal" x="822.58" y="639.14" incLanes=":263_8_0 -492_1" intLanes=":263_0_0 :263_1_0 :263_4_0 :263_5_0 :263_10_0 :263_11_0 :263_c2_0 :263_c3_0"/>
    <junction id=":281_2_0" type="internal" x="807.78" y="428.67" incLanes=":281_1_0" intLanes=":281_c0_0"/>
    <junction id=":284_6_0" type="internal" x="456.29" y="710.08" incLanes=":284_2_0" intLanes=":284_5_0 :284_c0_0 :284_c1_0"/>
    <junction id=":286_3_0" type="internal" x="566.12" y="787.62" incLanes=":286_1_1" intLanes=":286_c0_0"/>
    <junction id=":350_7_0" type="internal" x="667.45" y="683.01" incLanes=":350_1_0 -471_1 -471_2" intLanes=":350_3_0 :350_4_0 :350_4_1 :350_6_0 :350_c0_0 :350_c1_0"/>
    <junction id=":350_8_0" type="internal" x="657.80" y="688.02" incLanes=":350_4_0" intLanes=":350_1_0 :350_c1_0 :350_c2_0"/>
    <junction id=":350_8_1" type="internal" x="658.45" y="684.21" incLanes=":350_4_1" intLanes=":350_1_0 :350_c1_0 :350_c2_0"/>
    <junction id=":362_16_0" type="internal" x="359.94" y="314.35" incLanes=":362_0_0" intLanes=":362_5_0 :362_5_1 :362_11_0 :362_c0_0 :362_c3_0"/>
    <junction id=":362_17_0" type="internal" x="365.95" y="308.64" incLanes=":362_3_0 -479_1" intLanes=":362_5_0 :362_5_1 :362_7_0 :362_8_0 :362_9_0 :362_9_1 :362_13_0 :362_13_1 :362_15_0 :362_c0_0 :362_c1_0"/>
    <junction id=":362_18_0" type="internal" x="370.34" y="302.78" incLanes=":362_4_0" intLanes=":362_9_0 :362_9_1 :362_15_0 :362_c0_0 :362_c1_0"/>
    <junction id=":362_19_0" type="internal" x="365.49" y="300.71" incLanes=":362_7_0 -481_1" intLanes=":362_1_0 :362_1_1 :362_3_0 :362_9_0 :362_9_1 :362_11_0 :362_12_0 :362_13_0 :362_13_1 :362_c1_0 :362_c2_0"/>
    <junction id=":362_20_0" type="internal" x="359.64" y="297.27" incLanes=":362_8_0" intLanes=":362_3_0 :362_13_0 :362_13_1 :362_c1_0 :362_c2_0"/>
    <junction id=":362_21_0" type="internal" x="357.86" y="300.09" incLanes=":362_11_0 363_1 363_2" intLanes=":362_0_0 :362_1_0 :362_1_1 :362_5_0 :362_5_1 :362_7_0 :362_13_0 :362_13_1 :362_15_0 :362_c2_0 :362_c3_0"/>
    <junction id=":362_22_0" type="internal" x="352.71" y="303.58" incLanes=":362_12_0" intLanes=":362_1_0 :362_1_1 :362_7_0 :362_c2_0 :362_c3_0"/>
    <junction id=":362_23_0" type="internal" x="357.55" y="308.34" incLanes=":362_15_0 -489_1 -489_2" intLanes=":362_1_0 :362_1_1 :362_3_0 :362_4_0 :362_5_0 :362_5_1 :362_9_0 :362_9_1 :362_11_0 :362_c0_0 :362_c3_0"/>
    <junction id=":39_16_0" type="internal" x="478.50" y="509.88" incLanes=":39_0_0" intLanes=":39_5_0 :39_5_1 :39_11_0 :39_c0_0 :39_c3_0"/>
    <junction id=":39_17_0" type="internal" x="485.58" y="503.45" incLanes=":39_3_0 -124_1 -124_2" intLanes=":39_5_0 :39_5_1 :39_7_0 :39_8_0 :39_9_0 :39_9_1 :39_13_0 :39_13_1 :39_15_0 :39_c0_0 :39_c1_0"/>
    <junction id=":39_18_0" type="internal" x="490.55" y="499.84" incLanes=":39_4_0" intLanes=":39_9_0 :39_9_1 :39_15_0 :39_c0_0 :39_c1_0"/>
    <junction id=":39_19_0" type="internal" x="484.95" y="495.02" incLanes=":39_7_0 -48_1" intLanes=":39_1_0 :39_1_1 :39_3_0 :39_9_0 :39_9_1 :39_11_0 :39_12_0 :39_13_0 :39_13_1 :39_c1_0 :39_c2_0"/>
    <junction id=":39_20_0" type="internal" x="478.40" y="491.21" incLanes=":39_8_0" intLanes=":39_3_0 :39_13_0 :39_13_1 :39_c1_0 :39_c2_0"/>
    <junction id=":39_21_0" type="internal" x="475.03" y="495.78" incLanes=":39_11_0 -46_1 -46_2" intLanes=":39_0_0 :39_1_0 :39_1_1 :39_5_0 :39_5_1 :39_7_0 :39_13_0 :39_13_1 :39_15_0 :39_c2_0 :39_c3_0"/>
    <junction id=":39_22_0" type="internal" x="472.46" y="501.93" incLanes=":39_12_0" intLanes=":39_1_0 :39_1_1 :39_7_0 :39_c2_0 :39_c3_0"/>
    <junction id=":39_23_0" type="internal" x="475.97" y="503.88" incLanes=":39_15_0 40_1" intLanes=":39_1_0 :39_1_1 :39_3_0 :39_4_0 :39_5_0 :39_5_1 :39_9_0 :39_9_1 :39_11_0 :39_c0_0 :39_c3_0"/>
    <junction id=":4_16_0" type="internal" x="636.17" y="295.49" incLanes=":4_0_0" intLanes=":4_5_0 :4_5_1 :4_11_0 :4_c0_0 :4_c3_0"/>
    <junction id=":4_17_0" type="internal" x="639.88" y="296.32" incLanes=":4_3_0 -882_1 -882_2" intLanes=":4_5_0 :4_5_1 :4_7_0 :4_8_0 :4_9_0 :4_9_1 :4_13_0 :4_13_1 :4_15_0 :4_c0_0 :4_c1_0"/>
    <junction id=":4_18_0" type="internal" x="646.64" y="296.39" incLanes=":4_4_0" intLanes=":4_9_0 :4_9_1 :4_15_0 :4_c0_0 :4_c1_0"/>
    <junction id=":4_19_0" type="internal" x="646.18" y="292.36" incLanes=":4_7_0 5_1 5_2" intLanes=":4_1_0 :4_1_1 :4_3_0 :4_9_0 :4_9_1 :4_11_0 :4_12_0 :4_13_0 :4_13_1 :4_c1_0 :4_c2_0"/>
    <junction id=":4_20_0" type="internal" x="651.22" y="287.95" incLanes=":4_8_0" intLanes=":4_3_0 :4_13_0 :4_13_1 :4_c1_0 :4_c2_0"/>
    <junction id=":4_21_0" type="internal" x="641.58" y="284.82" incLanes=":4_11_0 -260_1" intLanes=":4_0_0 :4_1_0 :4_1_1 :4_5_0 :4_5_1 :4_7_0 :4_13_0 :4_13_1 :4_15_0 :4_c2_0 :4_c3_0"/>
    <junction id=":4_22_0" type="internal" x="634.63" y="283.78" incLanes=":4_12_0" intLanes=":4_1_0 :4_1_1 :4_7_0 :4_c2_0 :4_c3_0"/>
    <junction id=":4_23_0" type="internal" x="635.95" y="288.91" incLanes=":4_15_0 -1362_1" intLanes=":4_1_0 :4_1_1 :4_3_0 :4_4_0 :4_5_0 :4_5_1 :4_9_0 :4_9_1 :4_11_0 :4_c0_0 :4_c3_0"/>
    <junction id=":45_7_0" type="internal" x="581.04" y="589.08" incLanes=":45_1_0 -141_1 -141_2" intLanes=":45_3_0 :45_5_0 :45_5_1 :45_c0_0 :45_c1_0"/>
    <junction id=":45_8_0" type="internal" x="575.88" y="584.34" incLanes=":45_2_0" intLanes=":45_5_0 :45_5_1 :45_c0_0 :45_c1_0"/>
    <junction id=":45_9_0" type="internal" x="573.95" y="598.98" incLanes=":45_3_0" intLanes=":45_0_0 :45_1_0 :45_5_0 :45_5_1 :45_c1_0 :45_c2_0"/>
    <junction id=":45_10_0" type="internal" x="566.78" y="592.35" incLanes=":45_4_0" intLanes=":45_c1_0 :45_c2_0"/>
    <junction id=":47_7_0" type="internal" x="393.07" y="588.76" incLanes=":47_2_0 -778_1" intLanes=":47_4_0 :47_6_0 :47_c0_0 :47_c1_0"/>
    <junction id=":47_8_0" type="internal" x="387.10" y="595.44" incLanes=":47_5_0" intLanes=":47_c1_0 :47_c2_0"/>
    <junction id=":470_14_0" type="internal" x="655.97" y="763.40" incLanes=":470_0_0" intLanes=":470_4_0 :470_4_1 :470_9_0 :470_c0_0 :470_c3_0"/>
    <junction id=":470_15_0" type="internal" x="655.66" y="755.95" incLanes=":470_2_0 609_1" intLanes=":470_4_0 :470_4_1 :470_6_0 :470_7_0 :470_8_0 :470_11_0 :470_11_1 :470_13_0 :470_c0_0 :470_c1_0"/>
    <junction id=":470_16_0" type="internal" x="657.58" y="753.21" incLanes=":470_3_0" intLanes=":470_8_0 :470_13_0 :470_c0_0 :470_c1_0"/>
    <junction id=":470_17_0" type="internal" x="652.81" y="751.04" incLanes=":470_6_0 -1330_1 -1330_2" intLanes=":470_1_0 :470_2_0 :470_8_0 :470_9_0 :470_10_0 :470_11_0 :470_11_1 :470_c1_0 :470_c2_0"/>
    <junction id=":470_18_0" type="internal" x="645.80" y="749.85" incLanes=":470_7_0" intLanes=":470_2_0 :470_11_0 :470_11_1 :470_c1_0 :470_c2_0"/>
    <junction id=":470_19_0" type="internal" x="645.48" y="757.14" incLanes=":470_9_0 766_1" intLanes=":470_0_0 :470_1_0 :470_4_0 :470_4_1 :470_6_0 :470_11_0 :470_11_1 :470_13_0 :470_c2_0 :470_c3_0"/>
    <junction id=":470_20_0" type="internal" x="642.81" y="761.17" incLanes=":470_10_0" intLanes=":470_1_0 :470_6_0 :470_c2_0 :470_c3_0"/>
    <junction id=":470_21_0" type="internal" x="649.70" y="761.37" incLanes=":470_13_0 471_1" intLanes=":470_1_0 :470_2_0 :470_3_0 :470_4_0 :470_4_1 :470_8_0 :470_9_0 :470_c0_0 :470_c3_0"/>
    <junction id=":480_6_0" type="internal" x="250.65" y="393.90" incLanes=":480_0_0" intLanes=":480_3_0 :480_c0_0 :480_c2_0"/>
    <junction id=":480_7_0" type="internal" x="257.66" y="384.71" incLanes=":480_1_0" intLanes=":480_3_0 :480_4_0 :480_5_0 :480_c0_0 :480_c1_0"/>
    <junction id=":480_8_0" type="internal" x="257.83" y="393.63" incLanes=":480_2_0" intLanes=":480_5_0 :480_c0_0 :480_c1_0"/>
    <junction id=":480_9_0" type="internal" x="249.07" y="389.83" incLanes=":480_5_0 481_1 481_2" intLanes=":480_1_0 :480_2_0 :480_3_0 :480_c0_0 :480_c2_0"/>
    <junction id=":491_13_0" type="internal" x="855.51" y="782.11" incLanes=":491_0_0" intLanes=":491_5_0 :491_9_0 :491_c0_0 :491_c3_0"/>
    <junction id=":491_14_0" type="internal" x="857.83" y="775.48" incLanes=":491_3_0 -694_1" intLanes=":491_5_0 :491_6_0 :491_7_0 :491_8_0 :491_11_0 :491_12_0 :491_c0_0 :491_c1_0"/>
    <junction id=":491_15_0" type="internal" x="857.86" y="771.35" incLanes=":491_4_0" intLanes=":491_8_0 :491_12_0 :491_c0_0 :491_c1_0"/>
    <junction id=":491_16_0" type="internal" x="854.62" y="769.88" incLanes=":491_6_0 -630_1" intLanes=":491_1_0 :491_1_1 :491_3_0 :491_8_0 :491_9_0 :491_10_0 :491_11_0 :491_c1_0 :491_c2_0"/>
    <junction id=":491_17_0" type="internal" x="850.73" y="769.62" incLanes=":491_7_0" intLanes=":491_3_0 :491_11_0 :491_c1_0 :491_c2_0"/>
    <junction id=":491_18_0" type="internal" x="848.89" y="772.58" incLanes=":491_9_0 -644_1 -644_2" intLanes=":491_0_0 :491_1_0 :491_1_1 :491_5_0 :491_6_0 :491_11_0 :491_12_0 :491_c2_0 :491_c3_0"/>
    <junction id=":491_19_0" type="internal" x="846.89" y="779.31" incLanes=":491_10_0" intLanes=":491_1_0 :491_1_1 :491_6_0 :491_c2_0 :491_c3_0"/>
    <junction id=":491_20_0" type="internal" x="852.87" y="779.17" incLanes=":491_12_0 492_1" intLanes=":491_1_0 :491_1_1 :491_3_0 :491_4_0 :491_5_0 :491_8_0 :491_9_0 :491_c0_0 :491_c3_0"/>
    <junction id=":503_14_0" type="internal" x="900.95" y="626.78" incLanes=":503_0_0" intLanes=":503_5_0 :503_9_0 :503_c0_0 :503_c3_0"/>
    <junction id=":503_15_0" type="internal" x="905.84" y="627.52" incLanes=":503_3_0 -695_1" intLanes=":503_5_0 :503_6_0 :503_7_0 :503_8_0 :503_11_0 :503_11_1 :503_13_0 :503_c0_0 :503_c1_0"/>
    <junction id=":503_16_0" type="internal" x="910.41" y="627.82" incLanes=":503_4_0" intLanes=":503_8_0 :503_13_0 :503_c0_0 :503_c1_0"/>
    <junction id=":503_17_0" type="internal" x="911.13" y="621.93" incLanes=":503_6_0 504_1" intLanes=":503_1_0 :503_1_1 :503_3_0 :503_8_0 :503_9_0 :503_10_0 :503_11_0 :503_11_1 :503_c1_0 :503_c2_0"/>
    <junction id=":503_18_0" type="internal" x="908.77" y="615.44" incLanes=":503_7_0" intLanes=":503_3_0 :503_11_0 :503_11_1 :503_c1_0 :503_c2_0"/>
    <junction id=":503_19_0" type="internal" x="906.05" y="616.40" incLanes=":503_9_0 -703_1" intLanes=":503_0_0 :503_1_0 :503_1_1 :503_5_0 :503_6_0 :503_11_0 :503_11_1 :503_13_0 :503_c2_0 :503_c3_0"/>
    <junction id=":503_20_0" type="internal" x="899.89" y="615.86" incLanes=":503_10_0" intLanes=":503_1_0 :503_1_1 :503_6_0 :503_c2_0 :503_c3_0"/>
    <junction id=":503_21_0" type="internal" x="901.77" y="623.55" incLanes=":503_13_0 -711_1" intLanes=":503_1_0 :503_1_1 :503_3_0 :503_4_0 :503_5_0 :503_8_0 :503_9_0 :503_c0_0 :503_c3_0"/>
    <junction id=":6_7_0" type="internal" x="454.74" y="358.61" incLanes=":6_2_0 -128_2" intLanes=":6_4_0 :6_6_0 :6_c0_0 :6_c1_0"/>
    <junction id=":6_8_0" type="internal" x="451.96" y="354.67" incLanes=":6_3_0" intLanes=":6_6_0 :6_c0_0 :6_c1_0"/>
    <junction id=":6_9_0" type="internal" x="447.61" y="367.02" incLanes=":6_4_0" intLanes=":6_0_0 :6_0_1 :6_2_0 :6_6_0 :6_c1_0 :6_c2_0"/>
    <junction id=":6_10_0" type="internal" x="441.61" y="362.52" incLanes=":6_5_0" intLanes=":6_c1_0 :6_c2_0"/>
    <junction id=":618_6_0" type="internal" x="278.23" y="489.00" incLanes=":618_1_0 619_1" intLanes=":618_3_0 :618_5_0 :618_c0_0 :618_c1_0"/>
    <junction id=":618_7_0" type="internal" x="282.34" y="489.55" incLanes=":618_2_0" intLanes=":618_5_0 :618_c0_0 :618_c1_0"/>
    <junction id=":618_8_0" type="internal" x="275.36" y="478.16" incLanes=":618_3_0" intLanes=":618_0_0 :618_1_0 :618_5_0 :618_c1_0 :618_c2_0"/>
    <junction id=":618_9_0" type="internal" x="281.11" y="477.48" incLanes=":618_4_0" intLanes=":618_c1_0 :618_c2_0"/>
    <junction id=":622_13_0" type="internal" x="116.31" y="425.81" incLanes=":622_0_0" intLanes=":622_4_0 :622_8_0 :622_c0_0 :622_c3_0"/>
    <junction id=":622_14_0" type="internal" x="121.53" y="426.48" incLanes=":622_2_0 -742_1" intLanes=":622_4_0 :622_5_0 :622_6_0 :622_7_0 :622_10_0 :622_10_1 :622_12_0 :622_c0_0 :622_c1_0"/>
    <junction id=":622_15_0" type="internal" x="125.24" y="425.29" incLanes=":622_3_0" intLanes=":622_7_0 :622_12_0 :622_c0_0 :622_c1_0"/>
    <junction id=":622_16_0" type="internal" x="125.00" y="422.67" incLanes=":622_5_0 -738_1 -738_2" intLanes=":622_1_0 :622_2_0 :622_7_0 :622_8_0 :622_9_0 :622_10_0 :622_10_1 :622_c1_0 :622_c2_0"/>
    <junction id=":622_17_0" type="internal" x="123.47" y="416.27" incLanes=":622_6_0" intLanes=":622_2_0 :622_10_0 :622_10_1 :622_c1_0 :622_c2_0"/>
    <junction id=":622_18_0" type="internal" x="119.72" y="416.75" incLanes=":622_8_0 -734_1" intLanes=":622_0_0 :622_1_0 :622_4_0 :622_5_0 :622_10_0 :622_10_1 :622_12_0 :622_c2_0 :622_c3_0"/>
    <junction id=":622_19_0" type="internal" x="115.56" y="416.61" incLanes=":622_9_0" intLanes=":622_1_0 :622_5_0 :622_c2_0 :622_c3_0"/>
    <junction id=":622_20_0" type="internal" x="116.48" y="422.52" incLanes=":622_12_0 623_1" intLanes=":622_1_0 :622_2_0 :622_3_0 :622_4_0 :622_7_0 :622_8_0 :622_c0_0 :622_c3_0"/>
    <junction id=":624_15_0" type="internal" x="479.35" y="146.70" incLanes=":624_0_0" intLanes=":624_5_0 :624_5_1 :624_11_0 :624_c0_0 :624_c3_0"/>
    <junction id=":624_16_0" type="internal" x="485.53" y="141.18" incLanes=":624_3_0 -749_1" intLanes=":624_5_0 :624_5_1 :624_7_0 :624_8_0 :624_9_0 :624_9_1 :624_13_0 :624_14_0 :624_c0_0 :624_c1_0"/>
    <junction id=":624_17_0" type="internal" x="489.57" y="135.24" incLanes=":624_4_0" intLanes=":624_9_0 :624_9_1 :624_14_0 :624_c0_0 :624_c1_0"/>
    <junction id=":624_18_0" type="internal" x="483.92" y="134.20" incLanes=":624_7_0 625_1" intLanes=":624_1_0 :624_1_1 :624_3_0 :624_9_0 :624_9_1 :624_11_0 :624_12_0 :624_13_0 :624_c1_0 :624_c2_0"/>
    <junction id=":624_19_0" type="internal" x="481.40" y="131.49" incLanes=":624_8_0" intLanes=":624_3_0 :624_13_0 :624_c1_0 :624_c2_0"/>
    <junction id=":624_20_0" type="internal" x="478.01" y="132.94" incLanes=":624_11_0 -743_1" intLanes=":624_0_0 :624_1_0 :624_1_1 :624_5_0 :624_5_1 :624_7_0 :624_13_0 :624_14_0 :624_c2_0 :624_c3_0"/>
    <junction id=":624_21_0" type="internal" x="472.48" y="137.28" incLanes=":624_12_0" intLanes=":624_1_0 :624_1_1 :624_7_0 :624_c2_0 :624_c3_0"/>
    <junction id=":624_22_0" type="internal" x="476.89" y="140.97" incLanes=":624_14_0 -759_1 -759_2" intLanes=":624_1_0 :624_1_1 :624_3_0 :624_4_0 :624_5_0 :624_5_1 :624_9_0 :624_9_1 :624_11_0 :624_c0_0 :624_c3_0"/>
    <junction id=":629_7_0" type="internal" x="833.12" y="887.94" incLanes=":629_2_0" intLanes=":629_c0_0 :629_c1_0"/>
    <junction id=":629_8_0" type="internal" x="822.15" y="889.68" incLanes=":629_6_0 630_1" intLanes=":629_1_0 :629_3_0 :629_c0_0 :629_c2_0"/>
    <junction id=":729_23_0" type="internal" x="299.45" y="600.49" incLanes=":729_0_0" intLanes=":729_6_0 :729_12_0 :729_17_0 :729_c0_0 :729_c4_0"/>
    <junction id=":729_24_0" type="internal" x="289.60" y="591.18" incLanes=":729_1_0" intLanes=":729_6_0 :729_7_0 :729_7_1 :729_12_0 :729_13_0 :729_17_0 :729_18_0 :729_19_0 :729_19_1 :729_21_0 :729_22_0 :729_c0_0 :729_c3_0"/>
    <junction id=":729_25_0" type="internal" x="310.57" y="586.74" incLanes=":729_4_0" intLanes=":729_6_0 :729_7_0 :729_7_1 :729_9_0 :729_10_0 :729_11_0 :729_15_0 :729_16_0 :729_21_0 :729_22_0 :729_c0_0 :729_c1_0"/>
    <junction id=":729_26_0" type="internal" x="309.17" y="595.70" incLanes=":729_5_0" intLanes=":729_11_0 :729_16_0 :729_22_0 :729_c0_0 :729_c1_0"/>
    <junction id=":729_27_0" type="internal" x="299.41" y="600.47" incLanes=":729_6_0" intLanes=":729_0_0 :729_1_0 :729_2_0 :729_2_1 :729_4_0 :729_11_0 :729_12_0 :729_16_0 :729_17_0 :729_22_0 :729_c1_0 :729_c4_0"/>
    <junction id=":729_28_0" type="internal" x="308.46" y="588.56" incLanes=":729_9_0 -1165_1" intLanes=":729_2_0 :729_2_1 :729_4_0 :729_11_0 :729_12_0 :729_13_0 :729_14_0 :729_15_0 :729_19_0 :729_19_1 :729_21_0 :729_c1_0 :729_c2_0"/>
    <junction id=":729_29_0" type="internal" x="310.60" y="585.66" incLanes=":729_10_0" intLanes=":729_4_0 :729_15_0 :729_21_0 :729_c1_0 :729_c2_0"/>
    <junction id=":729_30_0" type="internal" x="296.33" y="598.28" incLanes=":729_12_0" intLanes=":729_0_0 :729_1_0 :729_2_0 :729_2_1 :729_6_0 :729_7_0 :729_7_1 :729_9_0 :729_15_0 :729_16_0 :729_17_0 :729_21_0 :729_22_0 :729_c2_0 :729_c4_0"/>
    <junction id=":729_31_0" type="internal" x="301.45" y="582.46" incLanes=":729_13_0 -1235_1 -1235_2" intLanes=":729_1_0 :729_2_0 :729_2_1 :729_7_0 :729_7_1 :729_9_0 :729_15_0 :729_16_0 :729_17_0 :729_18_0 :729_19_0 :729_19_1 :729_c2_0 :729_c3_0"/>
    <junction id=":729_32_0" type="internal" x="294.26" y="582.72" incLanes=":729_14_0" intLanes=":729_2_0 :729_2_1 :729_9_0 :729_19_0 :729_19_1 :729_c2_0 :729_c3_0"/>
    <junction id=":729_33_0" type="internal" x="293.36" y="585.62" incLanes=":729_16_0 776_1 776_2" intLanes=":729_2_0 :729_2_1 :729_4_0 :729_5_0 :729_6_0 :729_7_0 :729_7_1 :729_11_0 :729_12_0 :729_13_0 :729_19_0 :729_19_1 :729_21_0 :729_22_0 :729_c0_0 :729_c3_0"/>
    <junction id=":729_34_0" type="internal" x="291.57" y="585.42" incLanes=":729_17_0 776_1 776_2" intLanes=":729_0_0 :729_1_0 :729_6_0 :729_7_0 :729_7_1 :729_12_0 :729_13_0 :729_19_0 :729_19_1 :729_21_0 :729_22_0 :729_c3_0 :729_c4_0"/>
    <junction id=":729_35_0" type="internal" x="289.52" y="591.88" incLanes=":729_18_0" intLanes=":729_1_0 :729_7_0 :729_7_1 :729_13_0 :729_c3_0 :729_c4_0"/>
    <junction id=":729_36_0" type="internal" x="295.55" y="582.42" incLanes=":729_19_0" intLanes=":729_1_0 :729_2_0 :729_2_1 :729_7_0 :729_7_1 :729_9_0 :729_13_0 :729_14_0 :729_15_0 :729_16_0 :729_17_0 :729_c2_0 :729_c4_0"/>
    <junction id=":729_36_1" type="internal" x="298.70" y="581.68" incLanes=":729_19_1" intLanes=":729_1_0 :729_2_0 :729_2_1 :729_7_0 :729_7_1 :729_9_0 :729_13_0 :729_14_0 :729_15_0 :729_16_0 :729_17_0 :729_c2_0 :729_c4_0"/>
    <junction id=":729_37_0" type="internal" x="294.62" y="596.29" incLanes=":729_21_0 730_1" intLanes=":729_1_0 :729_2_0 :729_2_1 :729_4_0 :729_7_0 :729_7_1 :729_9_0 :729_10_0 :729_11_0 :729_12_0 :729_15_0 :729_16_0 :729_17_0 :729_c1_0 :729_c4_0"/>
    <junction id=":729_38_0" type="internal" x="294.18" y="597.02" incLanes=":729_22_0 730_1" intLanes=":729_1_0 :729_2_0 :729_2_1 :729_4_0 :729_5_0 :729_6_0 :729_11_0 :729_12_0 :729_16_0 :729_17_0 :729_c0_0 :729_c4_0"/>
    <junction id=":733_6_0" type="internal" x="143.47" y="497.16" incLanes=":733_0_0" intLanes=":733_3_0 :733_c0_0 :733_c2_0"/>
    <junction id=":733_7_0" type="internal" x="144.59" y="489.40" incLanes=":733_3_0 -937_1" intLanes=":733_0_0 :733_1_0 :733_5_0 :733_c1_0 :733_c2_0"/>
    <junction id=":758_4_0" type="internal" x="512.33" y="52.78" incLanes=":758_2_0" intLanes=":758_c0_0"/>
    <junction id=":758_4_1" type="internal" x="513.01" y="51.99" incLanes=":758_2_1" intLanes=":758_c0_0"/>
    <junction id=":777_6_0" type="internal" x="387.80" y="668.10" incLanes=":777_0_0" intLanes=":777_3_0 :777_c0_0 :777_c2_0"/>
    <junction id=":777_7_0" type="internal" x="386.18" y="650.58" incLanes=":777_1_0" intLanes=":777_3_0 :777_4_0 :777_5_0 :777_c0_0 :777_c1_0"/>
    <junction id=":777_8_0" type="internal" x="394.82" y="661.04" incLanes=":777_2_0" intLanes=":777_c0_0 :777_c1_0"/>
    <junction id=":777_9_0" type="internal" x="384.33" y="666.70" incLanes=":777_5_0 778_2" intLanes=":777_1_0 :777_3_0 :777_c0_0 :777_c2_0"/>
    <junction id=":881_16_0" type="internal" x="652.40" y="167.78" incLanes=":881_0_0" intLanes=":881_5_0 :881_5_1 :881_11_0 :881_c0_0 :881_c3_0"/>
    <junction id=":881_17_0" type="internal" x="654.39" y="160.08" incLanes=":881_3_0 1057_1 1057_2" intLanes=":881_5_0 :881_5_1 :881_7_0 :881_8_0 :881_9_0 :881_9_1 :881_13_0 :881_13_1 :881_15_0 :881_c0_0 :881_c1_0"/>
    <junction id=":881_18_0" type="internal" x="655.34" y="153.65" incLanes=":881_4_0" intLanes=":881_9_0 :881_9_1 :881_15_0 :881_c0_0 :881_c1_0"/>
    <junction id=":881_19_0" type="internal" x="651.10" y="152.45" incLanes=":881_7_0 882_1 882_2" intLanes=":881_1_0 :881_1_1 :881_3_0 :881_9_0 :881_9_1 :881_11_0 :881_12_0 :881_13_0 :881_13_1 :881_c1_0 :881_c2_0"/>
    <junction id=":881_20_0" type="internal" x="646.01" y="148.54" incLanes=":881_8_0" intLanes=":881_3_0 :881_13_0 :881_13_1 :881_c1_0 :881_c2_0"/>
    <junction id=":881_21_0" type="internal" x="639.28" y="159.29" incLanes=":881_11_0 -1059_1 -1059_2" intLanes=":881_0_0 :881_1_0 :881_1_1 :881_5_0 :881_5_1 :881_7_0 :881_13_0 :881_13_1 :881_15_0 :881_c2_0 :881_c3_0"/>
    <junction id=":881_22_0" type="internal" x="639.90" y="166.21" incLanes=":881_12_0" intLanes=":881_1_0 :881_1_1 :881_7_0 :881_c2_0 :881_c3_0"/>
    <junction id=":881_23_0" type="internal" x="646.37" y="164.92" incLanes=":881_15_0 -1061_1" intLanes=":881_1_0 :881_1_1 :881_3_0 :881_4_0 :881_5_0 :881_5_1 :881_9_0 :881_9_1 :881_11_0 :881_c0_0 :881_c3_0"/>

    <connection from="-1057" to="-3" fromLane="1" toLane="1" via=":2_0_0" tl="2" linkIndex="0" dir="r" state="o"/>
    <connection from="-1057" to="-743" fromLane="2" toLane="1" via=":2_1_0" tl="2" linkIndex="1" dir="s" state="o"/>
    <connection from="-1059" to="-882" fromLane="1" toLane="1" via=":881_0_0" tl="881" linkIndex="0" dir="r" state="o"/>
    <connection from="-1059" to="-1057" fromLane="1" toLane="1" via=":881_1_0" tl="881" linkIndex="1" dir="s" state="o"/>
    <connection from="-1059" to="-1057" fromLane="2" toLane="2" via=":881_1_1" tl="881" linkIndex="2" dir="s" state="o"/>
    <connection from="-1059" to="1061" fromLane="2" toLane="2" via=":881_3_0" tl="881" linkIndex="3" dir="l" state="o"/>
    <connection from="-1061" to="1059" fromLane="1" toLane="1" via=":881_4_0" tl="881" linkIndex="4" dir="r" state="o"/>
    <connection from="-1061" to="-882" fromLane="1" toLane="1" via=":881_5_0" tl="881" linkIndex="5" dir="s" state="o"/>
    <connection from="-1061" to="-882" fromLane="1" toLane="2" via=":881_5_1" tl="881" linkIndex="6" dir="s" state="o"/>
    <connection from="-1061" to="-1057" fromLane="1" toLane="2" via=":881_7_0" tl="881" linkIndex="7" dir="l" state="o"/>
    <connection from="-1165" to="-730" fromLane="1" toLane="1" via=":729_14_0" tl="729" linkIndex="14" dir="r" state="o"/>
    <connection from="-1165" to="-776" fromLane="1" toLane="1" via=":729_15_0" tl="729" linkIndex="15" dir="s" state="o"/>
    <connection from="-1165" to="1183" fromLane="1" toLane="1" via=":729_16_0" tl="729" linkIndex="16" dir="L" state="o"/>
    <connection from="-1165" to="1235" fromLane="1" toLane="2" via=":729_17_0" tl="729" linkIndex="17" dir="l" state="o"/>
    <connection from="-1183" to="1235" fromLane="1" toLane="1" via=":729_0_0" tl="729" linkIndex="0" dir="r" state="o"/>
    <connection from="-1183" to="1165" fromLane="1" toLane="1" via=":729_1_0" tl="729" linkIndex="1" dir="R" state="o"/>
    <connection from="-1183" to="-730" fromLane="1" toLane="1" via=":729_2_0" tl="729" linkIndex="2" dir="s" state="o"/>
    <connection from="-1183" to="-730" fromLane="1" toLane="2" via=":729_2_1" tl="729" linkIndex="3" dir="s" state="o"/>
    <connection from="-1183" to="-776" fromLane="1" toLane="1" via=":729_4_0" tl="729" linkIndex="4" dir="l" state="o"/>
    <connection from="-1235" to="1165" fromLane="1" toLane="1" via=":729_18_0" tl="729" linkIndex="18" dir="r" state="o"/>
    <connection from="-1235" to="-730" fromLane="1" toLane="1" via=":729_19_0" tl="729" linkIndex="19" dir="R" state="o"/>
    <connection from="-1235" to="-730" fromLane="2" toLane="2" via=":729_19_1" tl="729" linkIndex="20" dir="R" state="o"/>
    <connection from="-1235" to="-776" fromLane="2" toLane="1" via=":729_21_0" tl="729" linkIndex="21" dir="L" state="o"/>
    <connection from="-1235" to="1183" fromLane="2" toLane="1" via=":729_22_0" tl="729" linkIndex="22" dir="l" state="o"/>
    <connection from="-124" to="-40" fromLane="1" toLane="1" via=":39_8_0" tl="39" linkIndex="8" dir="r" state="o"/>
    <connection from="-124" to="46" fromLane="1" toLane="1" via=":39_9_0" tl="39" linkIndex="9" dir="s" state="o"/>
    <connection from="-124" to="46" fromLane="2" toLane="2" via=":39_9_1" tl="39" linkIndex="10" dir="s" state="o"/>
    <connection from="-124" to="48" fromLane="2" toLane="2" via=":39_11_0" tl="39" linkIndex="11" dir="l" state="o"/>
    <connection from="-1256" to="-1356" fromLane="1" toLane="1" via=":284_4_0" dir="r" state="s"/>
    <connection from="-1256" to="-285" fromLane="1" toLane="1" via=":284_5_0" dir="s" state="s"/>
    <connection from="-128" to="363" fromLane="1" toLane="1" via=":6_5_0" tl="6" linkIndex="5" dir="r" state="o"/>
    <connection from="-128" to="-7" fromLane="2" toLane="1" via=":6_6_0" tl="6" linkIndex="6" dir="s" state="o"/>
    <connection from="-131" to="141" fromLane="1" toLane="1" via=":45_0_0" tl="45" linkIndex="0" dir="s" state="o"/>
    <connection from="-131" to="-46" fromLane="1" toLane="2" via=":45_1_0" tl="45" linkIndex="1" dir="l" state="o"/>
    <connection from="-1330" to="-609" fromLane="1" toLane="1" via=":470_10_0" tl="470" linkIndex="10" dir="r" state="o"/>
    <connection from="-1330" to="-471" fromLane="1" toLane="1" via=":470_11_0" tl="470" linkIndex="11" dir="s" state="o"/>
    <connection from="-1330" to="-471" fromLane="2" toLane="2" via=":470_11_1" tl="470" linkIndex="12" dir="s" state="o"/>
    <connection from="-1330" to="-766" fromLane="2" toLane="1" via=":470_13_0" tl="470" linkIndex="13" dir="l" state="o"/>
    <connection from="-1355" to="-778" fromLane="1" toLane="1" via=":777_4_0" tl="777" linkIndex="4" dir="s" state="o"/>
    <connection from="-1355" to="1356" fromLane="2" toLane="2" via=":777_5_0" tl="777" linkIndex="5" dir="l" state="o"/>
    <connection from="-1356" to="1355" fromLane="1" toLane="1" via=":777_0_0" tl="777" linkIndex="0" dir="r" state="o"/>
    <connection from="-1356" to="-778" fromLane="1" toLane="1" via=":777_1_0" tl="777" linkIndex="1" dir="l" state="o"/>
    <connection from="-1362" to="260" fromLane="1" toLane="1" via=":4_4_0" tl="4" linkIndex="4" dir="r" state="o"/>
    <connection from="-1362" to="-5" fromLane="1" toLane="1" via=":4_5_0" tl="4" linkIndex="5" dir="s" state="o"/>
    <connection from="-1362" to="-5" fromLane="1" toLane="2" via=":4_5_1" tl="4" linkIndex="6" dir="s" state="o"/>
    <connection from="-1362" to="882" fromLane="1" toLane="2" via=":4_7_0" tl="4" linkIndex="7" dir="l" state="o"/>
    <connection from="-1374" to="-759" fromLane="1" toLane="1" via=":758_0_0" dir="l" state="M"/>
    <connection from="-1374" to="-759" fromLane="1" toLane="2" via=":758_0_1" dir="l" state="M"/>
    <connection from="-1382" to="-644" fromLane="1" toLane="1" via=":643_0_0" dir="r" state="M"/>
    <connection from="-1382" to="-644" fromLane="1" toLane="2" via=":643_0_1" dir="r" state="M"/>
    <connection from="-1388" to="-282" fromLane="1" toLane="1" via=":281_0_0" dir="l" state="M"/>
    <connection from="-1393" to="-1256" fromLane="1" toLane="1" via=":1255_6_0" tl="1255" linkIndex="6" dir="s" state="o"/>
    <connection from="-1393" to="1401" fromLane="2" toLane="2" via=":1255_7_0" tl="1255" linkIndex="7" dir="l" state="o"/>
    <connection from="-1401" to="1393" fromLane="1" toLane="1" via=":1255_0_0" tl="1255" linkIndex="0" dir="r" state="o"/>
    <connection from="-1401" to="1393" fromLane="2" toLane="2" via=":1255_0_1" tl="1255" linkIndex="1" dir="r" state="o"/>
    <connection from="-1401" to="-1256" fromLane="2" toLane="1" via=":1255_2_0" tl="1255" linkIndex="2" dir="l" state="o"/>
    <connection from="-1406" to="-1355" fromLane="1" toLane="1" via=":1354_2_0" dir="r" state="m"/>
    <connection from="-1406" to="-1355" fromLane="2" toLane="2" via=":1354_2_1" dir="r" state="m"/>
    <connection from="-141" to="-46" fromLane="1" toLane="1" via=":45_4_0" tl="45" linkIndex="4" dir="r" state="o"/>
    <connection from="-141" to="131" fromLane="1" toLane="1" via=":45_5_0" tl="45" linkIndex="5" dir="s" state="o"/>
    <connection from="-141" to="131" fromLane="2" toLane="2" via=":45_5_1" tl="45" linkIndex="6" dir="s" state="o"/>
    <connection from="-1413" to="-1388" fromLane="1" toLane="1" via=":1361_2_0" tl="1361" linkIndex="2" dir="r" state="o"/>
    <connection from="-1413" to="-1362" fromLane="2" toLane="1" via=":1361_3_0" tl="1361" linkIndex="3" dir="l" state="o"/>
    <connection from="-151" to="-131" fromLane="1" toLane="1" via=":130_0_0" tl="130" linkIndex="0" dir="r" state="o"/>
    <connection from="-151" to="153" fromLane="2" toLane="1" via=":130_1_0" tl="130" linkIndex="1" dir="l" state="o"/>
    <connection from="-153" to="151" fromLane="1" toLane="1" via=":130_2_0" tl="130" linkIndex="2" dir="r" state="o"/>
    <connection from="-153" to="-131" fromLane="1" toLane="1" via=":130_3_0" tl="130" linkIndex="3" dir="s" state="o"/>
    <connection from="-17" to="7" fromLane="1" toLane="1" via=":1_0_0" tl="1" linkIndex="0" dir="r" state="o"/>
    <connection from="-17" to="3" fromLane="1" toLane="1" via=":1_1_0" tl="1" linkIndex="1" dir="s" state="o"/>
    <connection from="-17" to="3" fromLane="2" toLane="2" via=":1_1_1" tl="1" linkIndex="2" dir="s" state="o"/>
    <connection from="-17" to="5" fromLane="2" toLane="2" via=":1_3_0" tl="1" linkIndex="3" dir="l" state="o"/>
    <connection from="-260" to="-5" fromLane="1" toLane="1" via=":4_0_0" tl="4" linkIndex="0" dir="r" state="o"/>
    <connection from="-260" to="882" fromLane="1" toLane="1" via=":4_1_0" tl="4" linkIndex="1" dir="s" state="o"/>
    <connection from="-260" to="882" fromLane="1" toLane="2" via=":4_1_1" tl="4" linkIndex="2" dir="s" state="o"/>
    <connection from="-260" to="1362" fromLane="1" toLane="2" via=":4_3_0" tl="4" linkIndex="3" dir="l" state="o"/>
    <connection from="-264" to="-151" fromLane="1" toLane="1" via=":150_0_0" tl="150" linkIndex="0" dir="r" state="o"/>
    <connection from="-264" to="282" fromLane="1" toLane="1" via=":150_1_0" tl="150" linkIndex="1" dir="s" state="o"/>
    <connection from="-264" to="282" fromLane="2" toLane="2" via=":150_1_1" tl="150" linkIndex="2" dir="s" state="o"/>
    <connection from="-264" to="266" fromLane="2" toLane="2" via=":150_3_0" tl="150" linkIndex="3" dir="l" state="o"/>
    <connection from="-266" to="264" fromLane="1" toLane="1" via=":150_4_0" tl="150" linkIndex="4" dir="r" state="o"/>
    <connection from="-266" to="-151" fromLane="1" toLane="1" via=":150_5_0" tl="150" linkIndex="5" dir="s" state="o"/>
    <connection from="-266" to="-151" fromLane="1" toLane="2" via=":150_5_1" tl="150" linkIndex="6" dir="s" state="o"/>
    <connection from="-266" to="282" fromLane="1" toLane="2" via=":150_7_0" tl="150" linkIndex="7" dir="l" state="o"/>
    <connection from="-282" to="266" fromLane="1" toLane="1" via=":150_8_0" tl="150" linkIndex="8" dir="r" state="o"/>
    <connection from="-282" to="264" fromLane="1" toLane="1" via=":150_9_0" tl="150" linkIndex="9" dir="s" state="o"/>
    <connection from="-282" to="-151" fromLane="1" toLane="2" via=":150_10_0" tl="150" linkIndex="10" dir="l" state="o"/>
    <connection from="-283" to="-260" fromLane="1" toLane="1" via=":152_4_0" dir="r" state="s"/>
    <connection from="-283" to="-153" fromLane="1" toLane="1" via=":152_5_0" dir="l" state="s"/>
    <connection from="-285" to="-141" fromLane="1" toLane="1" via=":140_9_0" tl="140" linkIndex="9" dir="s" state="o"/>
    <connection from="-285" to="-141" fromLane="1" toLane="2" via=":140_9_1" tl="140" linkIndex="10" dir="s" state="o"/>
    <connection from="-285" to="351" fromLane="1" toLane="1" via=":140_11_0" tl="140" linkIndex="11" dir="L" state="o"/>
    <connection from="-285" to="287" fromLane="1" toLane="2" via=":140_12_0" tl="140" linkIndex="12" dir="l" state="o"/>
    <connection from="-287" to="285" fromLane="1" toLane="1" via=":140_0_0" tl="140" linkIndex="0" dir="r" state="o"/>
    <connection from="-287" to="-141" fromLane="1" toLane="2" via=":140_1_0" tl="140" linkIndex="1" dir="L" state="o"/>
    <connection from="-287" to="351" fromLane="1" toLane="1" via=":140_2_0" tl="140" linkIndex="2" dir="l" state="o"/>
    <connection from="-3" to="5" fromLane="1" toLane="1" via=":1_8_0" tl="1" linkIndex="8" dir="r" state="o"/>
    <connection from="-3" to="17" fromLane="1" toLane="1" via=":1_9_0" tl="1" linkIndex="9" dir="R" state="o"/>
    <connection from="-3" to="7" fromLane="1" toLane="1" via=":1_10_0" tl="1" linkIndex="10" dir="s" state="o"/>
    <connection from="-3" to="7" fromLane="2" toLane="2" via=":1_10_1" tl="1" linkIndex="11" dir="s" state="o"/>
    <connection from="-351" to="287" fromLane="1" toLane="1" via=":140_3_0" tl="140" linkIndex="3" dir="r" state="o"/>
    <connection from="-351" to="285" fromLane="1" toLane="1" via=":140_4_0" tl="140" linkIndex="4" dir="R" state="o"/>
    <connection from="-351" to="-141" fromLane="2" toLane="2" via=":140_5_0" tl="140" linkIndex="5" dir="l" state="o"/>
    <connection from="-363" to="-7" fromLane="1" toLane="1" via=":6_3_0" tl="6" linkIndex="3" dir="r" state="o"/>
    <connection from="-363" to="128" fromLane="2" toLane="2" via=":6_4_0" tl="6" linkIndex="4" dir="l" state="o"/>
    <connection from="-40" to="-17" fromLane="1" toLane="1" via=":16_4_0" dir="s" state="M"/>
    <connection from="-40" to="-17" fromLane="2" toLane="2" via=":16_4_1" dir="s" state="M"/>
    <connection from="-40" to="-283" fromLane="2" toLane="1" via=":16_6_0" dir="l" state="m"/>
    <connection from="-46" to="48" fromLane="1" toLane="1" via=":39_0_0" tl="39" linkIndex="0" dir="r" state="o"/>
    <connection from="-46" to="124" fromLane="1" toLane="1" via=":39_1_0" tl="39" linkIndex="1" dir="s" state="o"/>
    <connection from="-46" to="124" fromLane="2" toLane="2" via=":39_1_1" tl="39" linkIndex="2" dir="s" state="o"/>
    <connection from="-46" to="-40" fromLane="2" toLane="2" via=":39_3_0" tl="39" linkIndex="3" dir="l" state="o"/>
    <connection from="-471" to="-351" fromLane="1" toLane="1" via=":350_4_0" dir="r" state="m"/>
    <connection from="-471" to="-351" fromLane="2" toLane="2" via=":350_4_1" dir="r" state="m"/>
    <connection from="-471" to="473" fromLane="2" toLane="1" via=":350_6_0" dir="s" state="M"/>
    <connection from="-473" to="471" fromLane="1" toLane="1" via=":350_0_0" dir="s" state="M"/>
    <connection from="-473" to="-351" fromLane="1" toLane="2" via=":350_1_0" dir="l" state="m"/>
    <connection from="-479" to="489" fromLane="1" toLane="1" via=":362_8_0" tl="362" linkIndex="8" dir="r" state="o"/>
    <connection from="-479" to="-363" fromLane="1" toLane="1" via=":362_9_0" tl="362" linkIndex="9" dir="s" state="o"/>
    <connection from="-479" to="-363" fromLane="1" toLane="2" via=":362_9_1" tl="362" linkIndex="10" dir="s" state="o"/>
    <connection from="-479" to="481" fromLane="1" toLane="2" via=":362_11_0" tl="362" linkIndex="11" dir="l" state="o"/>
    <connection from="-48" to="124" fromLane="1" toLane="1" via=":39_12_0" tl="39" linkIndex="12" dir="r" state="o"/>
    <connection from="-48" to="-40" fromLane="1" toLane="1" via=":39_13_0" tl="39" linkIndex="13" dir="s" state="o"/>
    <connection from="-48" to="-40" fromLane="1" toLane="2" via=":39_13_1" tl="39" linkIndex="14" dir="s" state="o"/>
    <connection from="-48" to="46" fromLane="1" toLane="2" via=":39_15_0" tl="39" linkIndex="15" dir="l" state="o"/>
    <connection from="-481" to="479" fromLane="1" toLane="1" via=":362_12_0" tl="362" linkIndex="12" dir="r" state="o"/>
    <connection from="-481" to="489" fromLane="1" toLane="1" via=":362_13_0" tl="362" linkIndex="13" dir="s" state="o"/>
    <connection from="-481" to="489" fromLane="1" toLane="2" via=":362_13_1" tl="362" linkIndex="14" dir="s" state="o"/>
    <connection from="-481" to="-363" fromLane="1" toLane="2" via=":362_15_0" tl="362" linkIndex="15" dir="l" state="o"/>
    <connection from="-489" to="-363" fromLane="1" toLane="1" via=":362_4_0" tl="362" linkIndex="4" dir="r" state="o"/>
    <connection from="-489" to="481" fromLane="1" toLane="1" via=":362_5_0" tl="362" linkIndex="5" dir="s" state="o"/>
    <connection from="-489" to="481" fromLane="2" toLane="2" via=":362_5_1" tl="362" linkIndex="6" dir="s" state="o"/>
    <connection from="-489" to="479" fromLane="2" toLane="2" via=":362_7_0" tl="362" linkIndex="7" dir="l" state="o"/>
    <connection from="-490" to="-264" fromLane="1" toLane="1" via=":263_9_0" dir="r" state="s"/>
    <connection from="-490" to="504" fromLane="1" toLane="1" via=":263_10_0" dir="s" state="s"/>
    <connection from="-490" to="492" fromLane="1" toLane="1" via=":263_11_0" dir="l" state="s"/>
    <connection from="-492" to="490" fromLane="1" toLane="1" via=":263_0_0" dir="r" state="m"/>
    <connection from="-492" to="-264" fromLane="1" toLane="2" via=":263_1_0" dir="s" state="M"/>
    <connection from="-492" to="504" fromLane="1" toLane="1" via=":263_2_0" dir="l" state="m"/>
    <connection from="-5" to="17" fromLane="1" toLane="1" via=":1_4_0" tl="1" linkIndex="4" dir="r" state="o"/>
    <connection from="-5" to="7" fromLane="1" toLane="1" via=":1_5_0" tl="1" linkIndex="5" dir="s" state="o"/>
    <connection from="-5" to="7" fromLane="2" toLane="2" via=":1_5_1" tl="1" linkIndex="6" dir="s" state="o"/>
    <connection from="-5" to="3" fromLane="2" toLane="2" via=":1_7_0" tl="1" linkIndex="7" dir="l" state="o"/>
    <connection from="-504" to="492" fromLane="1" toLane="1" via=":263_3_0" dir="r" state="s"/>
    <connection from="-504" to="490" fromLane="1" toLane="1" via=":263_4_0" dir="s" state="s"/>
    <connection from="-504" to="-264" fromLane="1" toLane="2" via=":263_5_0" dir="l" state="s"/>
    <connection from="-609" to="-287" fromLane="1" toLane="1" via=":286_0_0" dir="l" state="M"/>
    <connection from="-619" to="623" fromLane="1" toLane="1" via=":480_0_0" tl="480" linkIndex="0" dir="r" state="o"/>
    <connection from="-619" to="-481" fromLane="1" toLane="1" via=":480_1_0" tl="480" linkIndex="1" dir="l" state="o"/>
    <connection from="-623" to="-481" fromLane="1" toLane="1" via=":480_4_0" tl="480" linkIndex="4" dir="s" state="o"/>
    <connection from="-623" to="619" fromLane="2" toLane="1" via=":480_5_0" tl="480" linkIndex="5" dir="l" state="o"/>
    <connection from="-625" to="-489" fromLane="1" toLane="1" via=":488_0_0" dir="s" state="M"/>
    <connection from="-625" to="-489" fromLane="2" toLane="2" via=":488_0_1" dir="s" state="M"/>
    <connection from="-630" to="694" fromLane="1" toLane="1" via=":491_10_0" tl="491" linkIndex="10" dir="r" state="o"/>
    <connection from="-630" to="-492" fromLane="1" toLane="1" via=":491_11_0" tl="491" linkIndex="11" dir="s" state="o"/>
    <connection from="-630" to="644" fromLane="2" toLane="1" via=":491_12_0" tl="491" linkIndex="12" dir="l" state="o"/>
    <connection from="-644" to="630" fromLane="1" toLane="1" via=":491_0_0" tl="491" linkIndex="0" dir="r" state="o"/>
    <connection from="-644" to="694" fromLane="1" toLane="1" via=":491_1_0" tl="491" linkIndex="1" dir="s" state="o"/>
    <connection from="-644" to="694" fromLane="2" toLane="2" via=":491_1_1" tl="491" linkIndex="2" dir="s" state="o"/>
    <connection from="-644" to="-492" fromLane="2" toLane="1" via=":491_3_0" tl="491" linkIndex="3" dir="l" state="o"/>
    <connection from="-694" to="-492" fromLane="1" toLane="1" via=":491_7_0" tl="491" linkIndex="7" dir="r" state="o"/>
    <connection from="-694" to="644" fromLane="1" toLane="1" via=":491_8_0" tl="491" linkIndex="8" dir="s" state="o"/>
    <connection from="-694" to="630" fromLane="1" toLane="1" via=":491_9_0" tl="491" linkIndex="9" dir="l" state="o"/>
    <connection from="-695" to="711" fromLane="1" toLane="1" via=":503_7_0" tl="503" linkIndex="7" dir="r" state="o"/>
    <connection from="-695" to="703" fromLane="1" toLane="1" via=":503_8_0" tl="503" linkIndex="8" dir="s" state="o"/>
    <connection from="-695" to="-504" fromLane="1" toLane="1" via=":503_9_0" tl="503" linkIndex="9" dir="l" state="o"/>
    <connection from="-7" to="3" fromLane="1" toLane="1" via=":1_12_0" tl="1" linkIndex="12" dir="R" state="o"/>
    <connection from="-7" to="5" fromLane="1" toLane="1" via=":1_13_0" tl="1" linkIndex="13" dir="s" state="o"/>
    <connection from="-7" to="5" fromLane="1" toLane="2" via=":1_13_1" tl="1" linkIndex="14" dir="s" state="o"/>
    <connection from="-7" to="17" fromLane="1" toLane="1" via=":1_15_0" tl="1" linkIndex="15" dir="l" state="o"/>
    <connection from="-703" to="-504" fromLane="1" toLane="1" via=":503_0_0" tl="503" linkIndex="0" dir="r" state="o"/>
    <connection from="-703" to="695" fromLane="1" toLane="1" via=":503_1_0" tl="503" linkIndex="1" dir="s" state="o"/>
    <connection from="-703" to="695" fromLane="1" toLane="2" via=":503_1_1" tl="503" linkIndex="2" dir="s" state="o"/>
    <connection from="-703" to="711" fromLane="1" toLane="2" via=":503_3_0" tl="503" linkIndex="3" dir="l" state="o"/>
    <connection from="-711" to="703" fromLane="1" toLane="1" via=":503_4_0" tl="503" linkIndex="4" dir="r" state="o"/>
    <connection from="-711" to="-504" fromLane="1" toLane="1" via=":503_5_0" tl="503" linkIndex="5" dir="s" state="o"/>
    <connection from="-711" to="695" fromLane="2" toLane="2" via=":503_6_0" tl="503" linkIndex="6" dir="l" state="o"/>
    <connection from="-719" to="-128" fromLane="1" toLane="1" via=":123_5_0" tl="123" linkIndex="5" dir="r" state="o"/>
    <connection from="-719" to="-124" fromLane="1" toLane="1" via=":123_6_0" tl="123" linkIndex="6" dir="s" state="o"/>
    <connection from="-719" to="-124" fromLane="2" toLane="2" via=":123_6_1" tl="123" linkIndex="7" dir="s" state="o"/>
    <connection from="-730" to="-619" fromLane="1" toLane="1" via=":618_0_0" tl="618" linkIndex="0" dir="s" state="o"/>
    <connection from="-730" to="-719" fromLane="2" toLane="2" via=":618_1_0" tl="618" linkIndex="1" dir="l" state="o"/>
    <connection from="-734" to="738" fromLane="1" toLane="1" via=":622_0_0" tl="622" linkIndex="0" dir="r" state="o"/>
    <connection from="-734" to="742" fromLane="1" toLane="1" via=":622_1_0" tl="622" linkIndex="1" dir="s" state="o"/>
    <connection from="-734" to="-623" fromLane="1" toLane="2" via=":622_2_0" tl="622" linkIndex="2" dir="l" state="o"/>
    <connection from="-738" to="742" fromLane="1" toLane="1" via=":622_9_0" tl="622" linkIndex="9" dir="r" state="o"/>
    <connection from="-738" to="-623" fromLane="1" toLane="1" via=":622_10_0" tl="622" linkIndex="10" dir="s" state="o"/>
    <connection from="-738" to="-623" fromLane="2" toLane="2" via=":622_10_1" tl="622" linkIndex="11" dir="s" state="o"/>
    <connection from="-738" to="734" fromLane="2" toLane="1" via=":622_12_0" tl="622" linkIndex="12" dir="l" state="o"/>
    <connection from="-742" to="-623" fromLane="1" toLane="1" via=":622_6_0" tl="622" linkIndex="6" dir="r" state="o"/>
    <connection from="-742" to="734" fromLane="1" toLane="1" via=":622_7_0" tl="622" linkIndex="7" dir="s" state="o"/>
    <connection from="-742" to="738" fromLane="1" toLane="1" via=":622_8_0" tl="622" linkIndex="8" dir="l" state="o"/>
    <connection from="-743" to="-625" fromLane="1" toLane="1" via=":624_0_0" tl="624" linkIndex="0" dir="r" state="o"/>
    <connection from="-743" to="749" fromLane="1" toLane="1" via=":624_1_0" tl="624" linkIndex="1" dir="s" state="o"/>
    <connection from="-743" to="749" fromLane="1" toLane="2" via=":624_1_1" tl="624" linkIndex="2" dir="s" state="o"/>
    <connection from="-743" to="759" fromLane="1" toLane="1" via=":624_3_0" tl="624" linkIndex="3" dir="l" state="o"/>
    <connection from="-749" to="759" fromLane="1" toLane="1" via=":624_8_0" tl="624" linkIndex="8" dir="r" state="o"/>
    <connection from="-749" to="743" fromLane="1" toLane="1" via=":624_9_0" tl="624" linkIndex="9" dir="s" state="o"/>
    <connection from="-749" to="743" fromLane="1" toLane="2" via=":624_9_1" tl="624" linkIndex="10" dir="s" state="o"/>
    <connection from="-749" to="-625" fromLane="1" toLane="2" via=":624_11_0" tl="624" linkIndex="11" dir="l" state="o"/>
    <connection from="-759" to="743" fromLane="1" toLane="1" via=":624_4_0" tl="624" linkIndex="4" dir="r" state="o"/>
    <connection from="-759" to="-625" fromLane="1" toLane="1" via=":624_5_0" tl="624" linkIndex="5" dir="s" state="o"/>
    <connection from="-759" to="-625" fromLane="2" toLane="2" via=":624_5_1" tl="624" linkIndex="6" dir="s" state="o"/>
    <connection from="-759" to="749" fromLane="2" toLane="2" via=":624_7_0" tl="624" linkIndex="7" dir="l" state="o"/>
    <connection from="-762" to="-630" fromLane="1" toLane="1" via=":629_4_0" dir="s" state="M"/>
    <connection from="-762" to="-630" fromLane="1" toLane="2" via=":629_4_1" dir="s" state="M"/>
    <connection from="-762" to="764" fromLane="1" toLane="2" via=":629_6_0" dir="l" state="m"/>
    <connection from="-764" to="762" fromLane="1" toLane="1" via=":629_0_0" dir="r" state="s"/>
    <connection from="-764" to="-630" fromLane="1" toLane="2" via=":629_1_0" dir="l" state="s"/>
    <connection from="-766" to="-694" fromLane="1" toLane="1" via=":693_2_0" dir="s" state="M"/>
    <connection from="-776" to="-48" fromLane="1" toLane="1" via=":47_3_0" dir="r" state="s"/>
    <connection from="-776" to="778" fromLane="1" toLane="2" via=":47_4_0" dir="l" state="s"/>
    <connection from="-778" to="776" fromLane="1" toLane="1" via=":47_5_0" dir="r" state="m"/>
    <connection from="-778" to="-48" fromLane="1" toLane="1" via=":47_6_0" dir="s" state="M"/>
    <connection from="-882" to="1362" fromLane="1" toLane="1" via=":4_8_0" tl="4" linkIndex="8" dir="r" state="o"/>
    <connection from="-882" to="260" fromLane="1" toLane="1" via=":4_9_0" tl="4" linkIndex="9" dir="s" state="o"/>
    <connection from="-882" to="260" fromLane="2" toLane="2" via=":4_9_1" tl="4" linkIndex="10" dir="s" state="o"/>
    <connection from="-882" to="-5" fromLane="2" toLane="2" via=":4_11_0" tl="4" linkIndex="11" dir="l" state="o"/>
    <connection from="-895" to="-734" fromLane="1" toLane="1" via=":733_4_0" dir="r" state="s"/>
    <connection from="-895" to="937" fromLane="1" toLane="1" via=":733_5_0" dir="l" state="s"/>
    <connection from="-937" to="895" fromLane="1" toLane="1" via=":733_0_0" dir="r" state="m"/>
    <connection from="-937" to="-734" fromLane="1" toLane="1" via=":733_1_0" dir="s" state="M"/>
    <connection from="1057" to="1061" fromLane="1" toLane="1" via=":881_8_0" tl="881" linkIndex="8" dir="r" state="o"/>
    <connection from="1057" to="1059" fromLane="1" toLane="1" via=":881_9_0" tl="881" linkIndex="9" dir="s" state="o"/>
    <connection from="1057" to="1059" fromLane="2" toLane="2" via=":881_9_1" tl="881" linkIndex="10" dir="s" state="o"/>
    <connection from="1057" to="-882" fromLane="2" toLane="2" via=":881_11_0" tl="881" linkIndex="11" dir="l" state="o"/>
    <connection from="1165" to="-937" fromLane="1" toLane="1" via=":936_0_0" dir="l" state="M"/>
    <connection from="1235" to="-1406" fromLane="1" toLane="1" via=":1234_2_0" dir="r" state="m"/>
    <connection from="1235" to="-1406" fromLane="2" toLane="2" via=":1234_2_1" dir="r" state="m"/>
    <connection from="124" to="719" fromLane="1" toLane="1" via=":123_0_0" tl="123" linkIndex="0" dir="s" state="o"/>
    <connection from="124" to="719" fromLane="2" toLane="2" via=":123_0_1" tl="123" linkIndex="1" dir="s" state="o"/>
    <connection from="124" to="-128" fromLane="2" toLane="2" via=":123_2_0" tl="123" linkIndex="2" dir="l" state="o"/>
    <connection from="1256" to="1401" fromLane="1" toLane="1" via=":1255_3_0" tl="1255" linkIndex="3" dir="r" state="o"/>
    <connection from="1256" to="1393" fromLane="1" toLane="1" via=":1255_4_0" tl="1255" linkIndex="4" dir="s" state="o"/>
    <connection from="1256" to="1393" fromLane="1" toLane="2" via=":1255_4_1" tl="1255" linkIndex="5" dir="s" state="o"/>
    <connection from="128" to="-124" fromLane="1" toLane="1" via=":123_3_0" tl="123" linkIndex="3" dir="r" state="o"/>
    <connection from="128" to="719" fromLane="2" toLane="2" via=":123_4_0" tl="123" linkIndex="4" dir="l" state="o"/>
    <connection from="131" to="153" fromLane="1" toLane="1" via=":130_4_0" tl="130" linkIndex="4" dir="s" state="o"/>
    <connection from="131" to="151" fromLane="2" toLane="1" via=":130_5_0" tl="130" linkIndex="5" dir="l" state="o"/>
    <connection from="1355" to="1406" fromLane="1" toLane="1" via=":1354_0_0" dir="l" state="M"/>
    <connection from="1355" to="1406" fromLane="1" toLane="2" via=":1354_0_1" dir="l" state="M"/>
    <connection from="1356" to="-285" fromLane="1" toLane="1" via=":284_2_0" dir="r" state="m"/>
    <connection from="1356" to="1256" fromLane="2" toLane="1" via=":284_3_0" dir="l" state="m"/>
    <connection from="1362" to="1413" fromLane="1" toLane="1" via=":1361_4_0" tl="1361" linkIndex="4" dir="r" state="o"/>
    <connection from="1362" to="-1388" fromLane="2" toLane="1" via=":1361_5_0" tl="1361" linkIndex="5" dir="s" state="o"/>
    <connection from="1388" to="-1362" fromLane="1" toLane="1" via=":1361_0_0" tl="1361" linkIndex="0" dir="s" state="o"/>
    <connection from="1388" to="1413" fromLane="1" toLane="1" via=":1361_1_0" tl="1361" linkIndex="1" dir="l" state="o"/>
    <connection from="1406" to="-1235" fromLane="1" toLane="1" via=":1234_0_0" dir="l" state="M"/>
    <connection from="1406" to="-1235" fromLane="2" toLane="2" via=":1234_0_1" dir="l" state="M"/>
    <connection from="141" to="351" fromLane="1" toLane="1" via=":140_6_0" tl="140" linkIndex="6" dir="r" state="o"/>
    <connection from="141" to="287" fromLane="1" toLane="2" via=":140_7_0" tl="140" linkIndex="7" dir="R" state="o"/>
    <connection from="141" to="285" fromLane="1" toLane="1" via=":140_8_0" tl="140" linkIndex="8" dir="s" state="o"/>
    <connection from="151" to="282" fromLane="1" toLane="1" via=":150_11_0" tl="150" linkIndex="11" dir="r" state="o"/>
    <connection from="151" to="266" fromLane="1" toLane="1" via=":150_12_0" tl="150" linkIndex="12" dir="s" state="o"/>
    <connection from="151" to="266" fromLane="1" toLane="2" via=":150_12_1" tl="150" linkIndex="13" dir="s" state="o"/>
    <connection from="151" to="264" fromLane="1" toLane="1" via=":150_14_0" tl="150" linkIndex="14" dir="l" state="o"/>
    <connection from="153" to="283" fromLane="1" toLane="1" via=":152_0_0" dir="r" state="m"/>
    <connection from="153" to="-260" fromLane="1" toLane="1" via=":152_1_0" dir="s" state="M"/>
    <connection from="17" to="-283" fromLane="1" toLane="1" via=":16_2_0" dir="r" state="m"/>
    <connection from="17" to="40" fromLane="1" toLane="1" via=":16_3_0" dir="s" state="M"/>
    <connection from="260" to="-153" fromLane="1" toLane="1" via=":152_2_0" dir="s" state="M"/>
    <connection from="260" to="283" fromLane="2" toLane="1" via=":152_3_0" dir="l" state="m"/>
    <connection from="264" to="504" fromLane="1" toLane="1" via=":263_6_0" dir="r" state="m"/>
    <connection from="264" to="492" fromLane="1" toLane="1" via=":263_7_0" dir="s" state="M"/>
    <connection from="264" to="490" fromLane="1" toLane="1" via=":263_8_0" dir="l" state="m"/>
    <connection from="266" to="-695" fromLane="1" toLane="1" via=":265_1_0" dir="l" state="m"/>
    <connection from="282" to="1388" fromLane="1" toLane="1" via=":281_1_0" dir="r" state="m"/>
    <connection from="283" to="40" fromLane="1" toLane="1" via=":16_0_0" dir="r" state="s"/>
    <connection from="283" to="-17" fromLane="1" toLane="2" via=":16_1_0" dir="l" state="s"/>
    <connection from="285" to="1256" fromLane="1" toLane="1" via=":284_0_0" dir="s" state="s"/>
    <connection from="285" to="-1356" fromLane="1" toLane="1" via=":284_1_0" dir="l" state="s"/>
    <connection from="287" to="609" fromLane="1" toLane="1" via=":286_1_0" dir="r" state="m"/>
    <connection from="287" to="609" fromLane="2" toLane="2" via=":286_1_1" dir="r" state="m"/>
    <connection from="3" to="-743" fromLane="1" toLane="1" via=":2_5_0" tl="2" linkIndex="5" dir="r" state="o"/>
    <connection from="3" to="1057" fromLane="1" toLane="1" via=":2_6_0" tl="2" linkIndex="6" dir="l" state="o"/>
    <connection from="3" to="1057" fromLane="2" toLane="2" via=":2_6_1" tl="2" linkIndex="7" dir="l" state="o"/>
    <connection from="351" to="473" fromLane="1" toLane="1" via=":350_2_0" dir="r" state="s"/>
    <connection from="351" to="471" fromLane="1" toLane="1" via=":350_3_0" dir="l" state="s"/>
    <connection from="363" to="481" fromLane="1" toLane="1" via=":362_0_0" tl="362" linkIndex="0" dir="r" state="o"/>
    <connection from="363" to="479" fromLane="1" toLane="1" via=":362_1_0" tl="362" linkIndex="1" dir="s" state="o"/>
    <connection from="363" to="479" fromLane="2" toLane="2" via=":362_1_1" tl="362" linkIndex="2" dir="s" state="o"/>
    <connection from="363" to="489" fromLane="2" toLane="2" via=":362_3_0" tl="362" linkIndex="3" dir="l" state="o"/>
    <connection from="40" to="46" fromLane="1" toLane="1" via=":39_4_0" tl="39" linkIndex="4" dir="r" state="o"/>
    <connection from="40" to="48" fromLane="1" toLane="1" via=":39_5_0" tl="39" linkIndex="5" dir="s" state="o"/>
    <connection from="40" to="48" fromLane="1" toLane="2" via=":39_5_1" tl="39" linkIndex="6" dir="s" state="o"/>
    <connection from="40" to="124" fromLane="1" toLane="2" via=":39_7_0" tl="39" linkIndex="7" dir="l" state="o"/>
    <connection from="46" to="131" fromLane="1" toLane="1" via=":45_2_0" tl="45" linkIndex="2" dir="r" state="o"/>
    <connection from="46" to="141" fromLane="2" toLane="1" via=":45_3_0" tl="45" linkIndex="3" dir="l" state="o"/>
    <connection from="471" to="-766" fromLane="1" toLane="1" via=":470_3_0" tl="470" linkIndex="3" dir="r" state="o"/>
    <connection from="471" to="1330" fromLane="1" toLane="1" via=":470_4_0" tl="470" linkIndex="4" dir="s" state="o"/>
    <connection from="471" to="1330" fromLane="1" toLane="2" via=":470_4_1" tl="470" linkIndex="5" dir="s" state="o"/>
    <connection from="471" to="-609" fromLane="1" toLane="1" via=":470_6_0" tl="470" linkIndex="6" dir="l" state="o"/>
    <connection from="473" to="-490" fromLane="1" toLane="1" via=":472_1_0" dir="s" state="M"/>
    <connection from="48" to="778" fromLane="1" toLane="1" via=":47_0_0" dir="s" state="M"/>
    <connection from="48" to="778" fromLane="2" toLane="2" via=":47_0_1" dir="s" state="M"/>
    <connection from="48" to="776" fromLane="2" toLane="2" via=":47_2_0" dir="l" state="m"/>
    <connection from="481" to="619" fromLane="1" toLane="1" via=":480_2_0" tl="480" linkIndex="2" dir="r" state="o"/>
    <connection from="481" to="623" fromLane="2" toLane="1" via=":480_3_0" tl="480" linkIndex="3" dir="s" state="o"/>
    <connection from="489" to="625" fromLane="1" toLane="1" via=":488_2_0" dir="s" state="M"/>
    <connection from="489" to="625" fromLane="2" toLane="2" via=":488_2_1" dir="s" state="M"/>
    <connection from="490" to="-473" fromLane="1" toLane="1" via=":472_0_0" dir="s" state="M"/>
    <connection from="492" to="644" fromLane="1" toLane="1" via=":491_4_0" tl="491" linkIndex="4" dir="r" state="o"/>
    <connection from="492" to="630" fromLane="1" toLane="1" via=":491_5_0" tl="491" linkIndex="5" dir="s" state="o"/>
    <connection from="492" to="694" fromLane="1" toLane="2" via=":491_6_0" tl="491" linkIndex="6" dir="l" state="o"/>
    <connection from="5" to="882" fromLane="1" toLane="1" via=":4_12_0" tl="4" linkIndex="12" dir="r" state="o"/>
    <connection from="5" to="1362" fromLane="1" toLane="1" via=":4_13_0" tl="4" linkIndex="13" dir="s" state="o"/>
    <connection from="5" to="1362" fromLane="2" toLane="2" via=":4_13_1" tl="4" linkIndex="14" dir="s" state="o"/>
    <connection from="5" to="260" fromLane="2" toLane="2" via=":4_15_0" tl="4" linkIndex="15" dir="l" state="o"/>
    <connection from="504" to="695" fromLane="1" toLane="1" via=":503_10_0" tl="503" linkIndex="10" dir="r" state="o"/>
    <connection from="504" to="711" fromLane="1" toLane="1" via=":503_11_0" tl="503" linkIndex="11" dir="s" state="o"/>
    <connection from="504" to="711" fromLane="1" toLane="2" via=":503_11_1" tl="503" linkIndex="12" dir="s" state="o"/>
    <connection from="504" to="703" fromLane="1" toLane="1" via=":503_13_0" tl="503" linkIndex="13" dir="l" state="o"/>
    <connection from="609" to="-471" fromLane="1" toLane="1" via=":470_7_0" tl="470" linkIndex="7" dir="r" state="o"/>
    <connection from="609" to="-766" fromLane="1" toLane="1" via=":470_8_0" tl="470" linkIndex="8" dir="s" state="o"/>
    <connection from="609" to="1330" fromLane="2" toLane="2" via=":470_9_0" tl="470" linkIndex="9" dir="l" state="o"/>
    <connection from="619" to="-719" fromLane="1" toLane="1" via=":618_4_0" tl="618" linkIndex="4" dir="r" state="o"/>
    <connection from="619" to="730" fromLane="1" toLane="1" via=":618_5_0" tl="618" linkIndex="5" dir="s" state="o"/>
    <connection from="623" to="734" fromLane="1" toLane="1" via=":622_3_0" tl="622" linkIndex="3" dir="r" state="o"/>
    <connection from="623" to="738" fromLane="1" toLane="1" via=":622_4_0" tl="622" linkIndex="4" dir="s" state="o"/>
    <connection from="623" to="742" fromLane="1" toLane="1" via=":622_5_0" tl="622" linkIndex="5" dir="l" state="o"/>
    <connection from="625" to="749" fromLane="1" toLane="1" via=":624_12_0" tl="624" linkIndex="12" dir="r" state="o"/>
    <connection from="625" to="759" fromLane="1" toLane="1" via=":624_13_0" tl="624" linkIndex="13" dir="s" state="o"/>
    <connection from="625" to="743" fromLane="2" toLane="2" via=":624_14_0" tl="624" linkIndex="14" dir="l" state="o"/>
    <connection from="630" to="764" fromLane="1" toLane="1" via=":629_2_0" dir="r" state="m"/>
    <connection from="630" to="762" fromLane="1" toLane="2" via=":629_3_0" dir="s" state="M"/>
    <connection from="644" to="1382" fromLane="1" toLane="1" via=":643_2_0" dir="l" state="m"/>
    <connection from="694" to="766" fromLane="1" toLane="1" via=":693_0_0" dir="s" state="M"/>
    <connection from="694" to="766" fromLane="2" toLane="2" via=":693_0_1" dir="s" state="M"/>
    <connection from="695" to="-266" fromLane="1" toLane="1" via=":265_0_0" dir="r" state="M"/>
    <connection from="7" to="128" fromLane="1" toLane="1" via=":6_0_0" tl="6" linkIndex="0" dir="s" state="o"/>
    <connection from="7" to="128" fromLane="2" toLane="2" via=":6_0_1" tl="6" linkIndex="1" dir="s" state="o"/>
    <connection from="7" to="363" fromLane="2" toLane="2" via=":6_2_0" tl="6" linkIndex="2" dir="l" state="o"/>
    <connection from="719" to="730" fromLane="1" toLane="1" via=":618_2_0" tl="618" linkIndex="2" dir="r" state="o"/>
    <connection from="719" to="-619" fromLane="2" toLane="1" via=":618_3_0" tl="618" linkIndex="3" dir="l" state="o"/>
    <connection from="730" to="-776" fromLane="1" toLane="1" via=":729_10_0" tl="729" linkIndex="10" dir="r" state="o"/>
    <connection from="730" to="1183" fromLane="1" toLane="1" via=":729_11_0" tl="729" linkIndex="11" dir="s" state="o"/>
    <connection from="730" to="1235" fromLane="1" toLane="2" via=":729_12_0" tl="729" linkIndex="12" dir="L" state="o"/>
    <connection from="730" to="1165" fromLane="1" toLane="2" via=":729_13_0" tl="729" linkIndex="13" dir="l" state="o"/>
    <connection from="734" to="937" fromLane="1" toLane="1" via=":733_2_0" dir="s" state="M"/>
    <connection from="734" to="895" fromLane="1" toLane="1" via=":733_3_0" dir="l" state="m"/>
    <connection from="743" to="1057" fromLane="1" toLane="1" via=":2_2_0" tl="2" linkIndex="2" dir="s" state="o"/>
    <connection from="743" to="1057" fromLane="2" toLane="2" via=":2_2_1" tl="2" linkIndex="3" dir="s" state="o"/>
    <connection from="743" to="-3" fromLane="2" toLane="2" via=":2_4_0" tl="2" linkIndex="4" dir="l" state="o"/>
    <connection from="759" to="1374" fromLane="1" toLane="1" via=":758_2_0" dir="r" state="m"/>
    <connection from="759" to="1374" fromLane="1" toLane="2" via=":758_2_1" dir="r" state="m"/>
    <connection from="766" to="1330" fromLane="1" toLane="1" via=":470_0_0" tl="470" linkIndex="0" dir="r" state="o"/>
    <connection from="766" to="-609" fromLane="1" toLane="1" via=":470_1_0" tl="470" linkIndex="1" dir="s" state="o"/>
    <connection from="766" to="-471" fromLane="2" toLane="2" via=":470_2_0" tl="470" linkIndex="2" dir="l" state="o"/>
    <connection from="776" to="1183" fromLane="1" toLane="1" via=":729_5_0" tl="729" linkIndex="5" dir="r" state="o"/>
    <connection from="776" to="1235" fromLane="1" toLane="1" via=":729_6_0" tl="729" linkIndex="6" dir="R" state="o"/>
    <connection from="776" to="1165" fromLane="1" toLane="1" via=":729_7_0" tl="729" linkIndex="7" dir="s" state="o"/>
    <connection from="776" to="1165" fromLane="2" toLane="2" via=":729_7_1" tl="729" linkIndex="8" dir="s" state="o"/>
    <connection from="776" to="-730" fromLane="2" toLane="2" via=":729_9_0" tl="729" linkIndex="9" dir="l" state="o"/>
    <connection from="778" to="1356" fromLane="1" toLane="1" via=":777_2_0" tl="777" linkIndex="2" dir="r" state="o"/>
    <connection from="778" to="1355" fromLane="2" toLane="1" via=":777_3_0" tl="777" linkIndex="3" dir="s" state="o"/>
    <connection from="882" to="-1057" fromLane="1" toLane="1" via=":881_12_0" tl="881" linkIndex="12" dir="r" state="o"/>
    <connection from="882" to="1061" fromLane="1" toLane="1" via=":881_13_0" tl="881" linkIndex="13" dir="s" state="o"/>
    <connection from="882" to="1061" fromLane="2" toLane="2" via=":881_13_1" tl="881" linkIndex="14" dir="s" state="o"/>
    <connection from="882" to="1059" fromLane="2" toLane="2" via=":881_15_0" tl="881" linkIndex="15" dir="l" state="o"/>
    <connection from="937" to="-1165" fromLane="1" toLane="1" via=":936_1_0" dir="r" state="s"/>

    <connection from=":1_0" to="7" fromLane="0" toLane="1" via=":1_16_0" dir="r" state="m"/>
    <connection from=":1_16" to="7" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":1_1" to="3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1_1" to="3" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1_3" to="5" fromLane="0" toLane="2" via=":1_17_0" dir="l" state="m"/>
    <connection from=":1_17" to="5" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":1_4" to="17" fromLane="0" toLane="1" via=":1_18_0" dir="r" state="m"/>
    <connection from=":1_18" to="17" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":1_5" to="7" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1_5" to="7" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1_7" to="3" fromLane="0" toLane="2" via=":1_19_0" dir="l" state="m"/>
    <connection from=":1_19" to="3" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":1_8" to="5" fromLane="0" toLane="1" via=":1_20_0" dir="r" state="m"/>
    <connection from=":1_20" to="5" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":1_9" to="17" fromLane="0" toLane="1" via=":1_21_0" dir="R" state="m"/>
    <connection from=":1_21" to="17" fromLane="0" toLane="1" dir="R" state="m"/>
    <connection from=":1_10" to="7" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1_10" to="7" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1_12" to="3" fromLane="0" toLane="1" via=":1_22_0" dir="R" state="m"/>
    <connection from=":1_22" to="3" fromLane="0" toLane="1" dir="R" state="m"/>
    <connection from=":1_13" to="5" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1_13" to="5" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1_15" to="17" fromLane="0" toLane="1" via=":1_23_0" dir="l" state="m"/>
    <connection from=":1_23" to="17" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":123_0" to="719" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":123_0" to="719" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":123_2" to="-128" fromLane="0" toLane="2" via=":123_8_0" dir="l" state="m"/>
    <connection from=":123_8" to="-128" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":123_3" to="-124" fromLane="0" toLane="1" via=":123_9_0" dir="r" state="m"/>
    <connection from=":123_9" to="-124" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":123_4" to="719" fromLane="0" toLane="2" via=":123_10_0" dir="l" state="m"/>
    <connection from=":123_10" to="719" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":123_5" to="-128" fromLane="0" toLane="1" via=":123_11_0" dir="r" state="m"/>
    <connection from=":123_11" to="-128" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":123_6" to="-124" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":123_6" to="-124" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1234_0" to="-1235" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":1234_0" to="-1235" fromLane="1" toLane="2" dir="l" state="M"/>
    <connection from=":1234_2" to="-1406" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":1234_2" to="-1406" fromLane="1" toLane="2" via=":1234_4_0" dir="r" state="m"/>
    <connection from=":1234_4" to="-1406" fromLane="0" toLane="2" dir="r" state="m"/>
    <connection from=":1255_0" to="1393" fromLane="0" toLane="1" via=":1255_8_0" dir="r" state="m"/>
    <connection from=":1255_8" to="1393" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":1255_0" to="1393" fromLane="1" toLane="2" via=":1255_8_1" dir="r" state="m"/>
    <connection from=":1255_8" to="1393" fromLane="1" toLane="2" dir="r" state="m"/>
    <connection from=":1255_2" to="-1256" fromLane="0" toLane="1" via=":1255_9_0" dir="l" state="m"/>
    <connection from=":1255_9" to="-1256" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":1255_3" to="1401" fromLane="0" toLane="1" via=":1255_10_0" dir="r" state="m"/>
    <connection from=":1255_10" to="1401" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":1255_4" to="1393" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1255_4" to="1393" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1255_6" to="-1256" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1255_7" to="1401" fromLane="0" toLane="2" via=":1255_11_0" dir="l" state="m"/>
    <connection from=":1255_11" to="1401" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":130_0" to="-131" fromLane="0" toLane="1" via=":130_6_0" dir="r" state="m"/>
    <connection from=":130_6" to="-131" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":130_1" to="153" fromLane="0" toLane="1" via=":130_7_0" dir="l" state="m"/>
    <connection from=":130_7" to="153" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":130_2" to="151" fromLane="0" toLane="1" via=":130_8_0" dir="r" state="m"/>
    <connection from=":130_8" to="151" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":130_3" to="-131" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":130_4" to="153" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":130_5" to="151" fromLane="0" toLane="1" via=":130_9_0" dir="l" state="m"/>
    <connection from=":130_9" to="151" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":1354_0" to="1406" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":1354_0" to="1406" fromLane="1" toLane="2" dir="l" state="M"/>
    <connection from=":1354_2" to="-1355" fromLane="0" toLane="1" via=":1354_4_0" dir="r" state="m"/>
    <connection from=":1354_4" to="-1355" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":1354_2" to="-1355" fromLane="1" toLane="2" via=":1354_4_1" dir="r" state="m"/>
    <connection from=":1354_4" to="-1355" fromLane="1" toLane="2" dir="r" state="m"/>
    <connection from=":1361_0" to="-1362" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1361_1" to="1413" fromLane="0" toLane="1" via=":1361_6_0" dir="l" state="m"/>
    <connection from=":1361_6" to="1413" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":1361_2" to="-1388" fromLane="0" toLane="1" via=":1361_7_0" dir="r" state="m"/>
    <connection from=":1361_7" to="-1388" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":1361_3" to="-1362" fromLane="0" toLane="1" via=":1361_8_0" dir="l" state="m"/>
    <connection from=":1361_8" to="-1362" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":1361_4" to="1413" fromLane="0" toLane="1" via=":1361_9_0" dir="r" state="m"/>
    <connection from=":1361_9" to="1413" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":1361_5" to="-1388" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":140_0" to="285" fromLane="0" toLane="1" via=":140_13_0" dir="r" state="m"/>
    <connection from=":140_13" to="285" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":140_1" to="-141" fromLane="0" toLane="2" via=":140_14_0" dir="L" state="m"/>
    <connection from=":140_14" to="-141" fromLane="0" toLane="2" dir="L" state="m"/>
    <connection from=":140_2" to="351" fromLane="0" toLane="1" via=":140_15_0" dir="l" state="m"/>
    <connection from=":140_15" to="351" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":140_3" to="287" fromLane="0" toLane="1" via=":140_16_0" dir="r" state="m"/>
    <connection from=":140_16" to="287" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":140_4" to="285" fromLane="0" toLane="1" via=":140_17_0" dir="R" state="m"/>
    <connection from=":140_17" to="285" fromLane="0" toLane="1" dir="R" state="m"/>
    <connection from=":140_5" to="-141" fromLane="0" toLane="2" via=":140_18_0" dir="l" state="m"/>
    <connection from=":140_18" to="-141" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":140_6" to="351" fromLane="0" toLane="1" via=":140_19_0" dir="r" state="m"/>
    <connection from=":140_19" to="351" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":140_7" to="287" fromLane="0" toLane="2" via=":140_20_0" dir="R" state="m"/>
    <connection from=":140_20" to="287" fromLane="0" toLane="2" dir="R" state="m"/>
    <connection from=":140_8" to="285" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":140_9" to="-141" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":140_9" to="-141" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":140_11" to="351" fromLane="0" toLane="1" via=":140_21_0" dir="L" state="m"/>
    <connection from=":140_21" to="351" fromLane="0" toLane="1" dir="L" state="m"/>
    <connection from=":140_12" to="287" fromLane="0" toLane="2" via=":140_22_0" dir="l" state="m"/>
    <connection from=":140_22" to="287" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":150_0" to="-151" fromLane="0" toLane="1" via=":150_15_0" dir="r" state="m"/>
    <connection from=":150_15" to="-151" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":150_1" to="282" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":150_1" to="282" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":150_3" to="266" fromLane="0" toLane="2" via=":150_16_0" dir="l" state="m"/>
    <connection from=":150_16" to="266" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":150_4" to="264" fromLane="0" toLane="1" via=":150_17_0" dir="r" state="m"/>
    <connection from=":150_17" to="264" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":150_5" to="-151" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":150_5" to="-151" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":150_7" to="282" fromLane="0" toLane="2" via=":150_18_0" dir="l" state="m"/>
    <connection from=":150_18" to="282" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":150_8" to="266" fromLane="0" toLane="1" via=":150_19_0" dir="r" state="m"/>
    <connection from=":150_19" to="266" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":150_9" to="264" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":150_10" to="-151" fromLane="0" toLane="2" via=":150_20_0" dir="l" state="m"/>
    <connection from=":150_20" to="-151" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":150_11" to="282" fromLane="0" toLane="1" via=":150_21_0" dir="r" state="m"/>
    <connection from=":150_21" to="282" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":150_12" to="266" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":150_12" to="266" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":150_14" to="264" fromLane="0" toLane="1" via=":150_22_0" dir="l" state="m"/>
    <connection from=":150_22" to="264" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":152_0" to="283" fromLane="0" toLane="1" via=":152_6_0" dir="r" state="m"/>
    <connection from=":152_6" to="283" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":152_1" to="-260" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":152_2" to="-153" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":152_3" to="283" fromLane="0" toLane="1" via=":152_7_0" dir="l" state="m"/>
    <connection from=":152_7" to="283" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":152_4" to="-260" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":152_5" to="-153" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":16_0" to="40" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":16_1" to="-17" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":16_2" to="-283" fromLane="0" toLane="1" via=":16_7_0" dir="r" state="m"/>
    <connection from=":16_7" to="-283" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":16_3" to="40" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":16_4" to="-17" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":16_4" to="-17" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":16_6" to="-283" fromLane="0" toLane="1" via=":16_8_0" dir="l" state="m"/>
    <connection from=":16_8" to="-283" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":2_0" to="-3" fromLane="0" toLane="1" via=":2_8_0" dir="r" state="m"/>
    <connection from=":2_8" to="-3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":2_1" to="-743" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":2_2" to="1057" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":2_2" to="1057" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":2_4" to="-3" fromLane="0" toLane="2" via=":2_9_0" dir="l" state="m"/>
    <connection from=":2_9" to="-3" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":2_5" to="-743" fromLane="0" toLane="1" via=":2_10_0" dir="r" state="m"/>
    <connection from=":2_10" to="-743" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":2_6" to="1057" fromLane="0" toLane="1" via=":2_11_0" dir="l" state="m"/>
    <connection from=":2_11" to="1057" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":2_6" to="1057" fromLane="1" toLane="2" via=":2_11_1" dir="l" state="m"/>
    <connection from=":2_11" to="1057" fromLane="1" toLane="2" dir="l" state="m"/>
    <connection from=":263_0" to="490" fromLane="0" toLane="1" via=":263_12_0" dir="r" state="m"/>
    <connection from=":263_12" to="490" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":263_1" to="-264" fromLane="0" toLane="2" dir="s" state="M"/>
    <connection from=":263_2" to="504" fromLane="0" toLane="1" via=":263_13_0" dir="l" state="m"/>
    <connection from=":263_13" to="504" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":263_3" to="492" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":263_4" to="490" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":263_5" to="-264" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":263_6" to="504" fromLane="0" toLane="1" via=":263_14_0" dir="r" state="m"/>
    <connection from=":263_14" to="504" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":263_7" to="492" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":263_8" to="490" fromLane="0" toLane="1" via=":263_15_0" dir="l" state="m"/>
    <connection from=":263_15" to="490" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":263_9" to="-264" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":263_10" to="504" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":263_11" to="492" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":265_0" to="-266" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":265_1" to="-695" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":281_0" to="-282" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":281_1" to="1388" fromLane="0" toLane="1" via=":281_2_0" dir="r" state="m"/>
    <connection from=":281_2" to="1388" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":284_0" to="1256" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":284_1" to="-1356" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":284_2" to="-285" fromLane="0" toLane="1" via=":284_6_0" dir="r" state="m"/>
    <connection from=":284_6" to="-285" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":284_3" to="1256" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":284_4" to="-1356" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":284_5" to="-285" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":286_0" to="-287" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":286_1" to="609" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":286_1" to="609" fromLane="1" toLane="2" via=":286_3_0" dir="r" state="m"/>
    <connection from=":286_3" to="609" fromLane="0" toLane="2" dir="r" state="m"/>
    <connection from=":350_0" to="471" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":350_1" to="-351" fromLane="0" toLane="2" via=":350_7_0" dir="l" state="m"/>
    <connection from=":350_7" to="-351" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":350_2" to="473" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":350_3" to="471" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":350_4" to="-351" fromLane="0" toLane="1" via=":350_8_0" dir="r" state="m"/>
    <connection from=":350_8" to="-351" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":350_4" to="-351" fromLane="1" toLane="2" via=":350_8_1" dir="r" state="m"/>
    <connection from=":350_8" to="-351" fromLane="1" toLane="2" dir="r" state="m"/>
    <connection from=":350_6" to="473" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":362_0" to="481" fromLane="0" toLane="1" via=":362_16_0" dir="r" state="m"/>
    <connection from=":362_16" to="481" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":362_1" to="479" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":362_1" to="479" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":362_3" to="489" fromLane="0" toLane="2" via=":362_17_0" dir="l" state="m"/>
    <connection from=":362_17" to="489" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":362_4" to="-363" fromLane="0" toLane="1" via=":362_18_0" dir="r" state="m"/>
    <connection from=":362_18" to="-363" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":362_5" to="481" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":362_5" to="481" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":362_7" to="479" fromLane="0" toLane="2" via=":362_19_0" dir="l" state="m"/>
    <connection from=":362_19" to="479" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":362_8" to="489" fromLane="0" toLane="1" via=":362_20_0" dir="r" state="m"/>
    <connection from=":362_20" to="489" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":362_9" to="-363" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":362_9" to="-363" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":362_11" to="481" fromLane="0" toLane="2" via=":362_21_0" dir="l" state="m"/>
    <connection from=":362_21" to="481" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":362_12" to="479" fromLane="0" toLane="1" via=":362_22_0" dir="r" state="m"/>
    <connection from=":362_22" to="479" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":362_13" to="489" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":362_13" to="489" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":362_15" to="-363" fromLane="0" toLane="2" via=":362_23_0" dir="l" state="m"/>
    <connection from=":362_23" to="-363" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":39_0" to="48" fromLane="0" toLane="1" via=":39_16_0" dir="r" state="m"/>
    <connection from=":39_16" to="48" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":39_1" to="124" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":39_1" to="124" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":39_3" to="-40" fromLane="0" toLane="2" via=":39_17_0" dir="l" state="m"/>
    <connection from=":39_17" to="-40" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":39_4" to="46" fromLane="0" toLane="1" via=":39_18_0" dir="r" state="m"/>
    <connection from=":39_18" to="46" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":39_5" to="48" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":39_5" to="48" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":39_7" to="124" fromLane="0" toLane="2" via=":39_19_0" dir="l" state="m"/>
    <connection from=":39_19" to="124" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":39_8" to="-40" fromLane="0" toLane="1" via=":39_20_0" dir="r" state="m"/>
    <connection from=":39_20" to="-40" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":39_9" to="46" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":39_9" to="46" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":39_11" to="48" fromLane="0" toLane="2" via=":39_21_0" dir="l" state="m"/>
    <connection from=":39_21" to="48" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":39_12" to="124" fromLane="0" toLane="1" via=":39_22_0" dir="r" state="m"/>
    <connection from=":39_22" to="124" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":39_13" to="-40" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":39_13" to="-40" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":39_15" to="46" fromLane="0" toLane="2" via=":39_23_0" dir="l" state="m"/>
    <connection from=":39_23" to="46" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":4_0" to="-5" fromLane="0" toLane="1" via=":4_16_0" dir="r" state="m"/>
    <connection from=":4_16" to="-5" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":4_1" to="882" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":4_1" to="882" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":4_3" to="1362" fromLane="0" toLane="2" via=":4_17_0" dir="l" state="m"/>
    <connection from=":4_17" to="1362" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":4_4" to="260" fromLane="0" toLane="1" via=":4_18_0" dir="r" state="m"/>
    <connection from=":4_18" to="260" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":4_5" to="-5" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":4_5" to="-5" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":4_7" to="882" fromLane="0" toLane="2" via=":4_19_0" dir="l" state="m"/>
    <connection from=":4_19" to="882" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":4_8" to="1362" fromLane="0" toLane="1" via=":4_20_0" dir="r" state="m"/>
    <connection from=":4_20" to="1362" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":4_9" to="260" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":4_9" to="260" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":4_11" to="-5" fromLane="0" toLane="2" via=":4_21_0" dir="l" state="m"/>
    <connection from=":4_21" to="-5" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":4_12" to="882" fromLane="0" toLane="1" via=":4_22_0" dir="r" state="m"/>
    <connection from=":4_22" to="882" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":4_13" to="1362" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":4_13" to="1362" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":4_15" to="260" fromLane="0" toLane="2" via=":4_23_0" dir="l" state="m"/>
    <connection from=":4_23" to="260" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":45_0" to="141" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":45_1" to="-46" fromLane="0" toLane="2" via=":45_7_0" dir="l" state="m"/>
    <connection from=":45_7" to="-46" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":45_2" to="131" fromLane="0" toLane="1" via=":45_8_0" dir="r" state="m"/>
    <connection from=":45_8" to="131" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":45_3" to="141" fromLane="0" toLane="1" via=":45_9_0" dir="l" state="m"/>
    <connection from=":45_9" to="141" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":45_4" to="-46" fromLane="0" toLane="1" via=":45_10_0" dir="r" state="m"/>
    <connection from=":45_10" to="-46" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":45_5" to="131" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":45_5" to="131" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":47_0" to="778" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":47_0" to="778" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":47_2" to="776" fromLane="0" toLane="2" via=":47_7_0" dir="l" state="m"/>
    <connection from=":47_7" to="776" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":47_3" to="-48" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":47_4" to="778" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":47_5" to="776" fromLane="0" toLane="1" via=":47_8_0" dir="r" state="m"/>
    <connection from=":47_8" to="776" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":47_6" to="-48" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":470_0" to="1330" fromLane="0" toLane="1" via=":470_14_0" dir="r" state="m"/>
    <connection from=":470_14" to="1330" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":470_1" to="-609" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":470_2" to="-471" fromLane="0" toLane="2" via=":470_15_0" dir="l" state="m"/>
    <connection from=":470_15" to="-471" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":470_3" to="-766" fromLane="0" toLane="1" via=":470_16_0" dir="r" state="m"/>
    <connection from=":470_16" to="-766" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":470_4" to="1330" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":470_4" to="1330" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":470_6" to="-609" fromLane="0" toLane="1" via=":470_17_0" dir="l" state="m"/>
    <connection from=":470_17" to="-609" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":470_7" to="-471" fromLane="0" toLane="1" via=":470_18_0" dir="r" state="m"/>
    <connection from=":470_18" to="-471" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":470_8" to="-766" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":470_9" to="1330" fromLane="0" toLane="2" via=":470_19_0" dir="l" state="m"/>
    <connection from=":470_19" to="1330" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":470_10" to="-609" fromLane="0" toLane="1" via=":470_20_0" dir="r" state="m"/>
    <connection from=":470_20" to="-609" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":470_11" to="-471" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":470_11" to="-471" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":470_13" to="-766" fromLane="0" toLane="1" via=":470_21_0" dir="l" state="m"/>
    <connection from=":470_21" to="-766" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":472_0" to="-473" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":472_1" to="-490" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":480_0" to="623" fromLane="0" toLane="1" via=":480_6_0" dir="r" state="m"/>
    <connection from=":480_6" to="623" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":480_1" to="-481" fromLane="0" toLane="1" via=":480_7_0" dir="l" state="m"/>
    <connection from=":480_7" to="-481" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":480_2" to="619" fromLane="0" toLane="1" via=":480_8_0" dir="r" state="m"/>
    <connection from=":480_8" to="619" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":480_3" to="623" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":480_4" to="-481" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":480_5" to="619" fromLane="0" toLane="1" via=":480_9_0" dir="l" state="m"/>
    <connection from=":480_9" to="619" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":488_0" to="-489" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":488_0" to="-489" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":488_2" to="625" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":488_2" to="625" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":491_0" to="630" fromLane="0" toLane="1" via=":491_13_0" dir="r" state="m"/>
    <connection from=":491_13" to="630" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":491_1" to="694" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":491_1" to="694" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":491_3" to="-492" fromLane="0" toLane="1" via=":491_14_0" dir="l" state="m"/>
    <connection from=":491_14" to="-492" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":491_4" to="644" fromLane="0" toLane="1" via=":491_15_0" dir="r" state="m"/>
    <connection from=":491_15" to="644" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":491_5" to="630" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":491_6" to="694" fromLane="0" toLane="2" via=":491_16_0" dir="l" state="m"/>
    <connection from=":491_16" to="694" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":491_7" to="-492" fromLane="0" toLane="1" via=":491_17_0" dir="r" state="m"/>
    <connection from=":491_17" to="-492" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":491_8" to="644" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":491_9" to="630" fromLane="0" toLane="1" via=":491_18_0" dir="l" state="m"/>
    <connection from=":491_18" to="630" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":491_10" to="694" fromLane="0" toLane="1" via=":491_19_0" dir="r" state="m"/>
    <connection from=":491_19" to="694" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":491_11" to="-492" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":491_12" to="644" fromLane="0" toLane="1" via=":491_20_0" dir="l" state="m"/>
    <connection from=":491_20" to="644" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":503_0" to="-504" fromLane="0" toLane="1" via=":503_14_0" dir="r" state="m"/>
    <connection from=":503_14" to="-504" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":503_1" to="695" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":503_1" to="695" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":503_3" to="711" fromLane="0" toLane="2" via=":503_15_0" dir="l" state="m"/>
    <connection from=":503_15" to="711" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":503_4" to="703" fromLane="0" toLane="1" via=":503_16_0" dir="r" state="m"/>
    <connection from=":503_16" to="703" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":503_5" to="-504" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":503_6" to="695" fromLane="0" toLane="2" via=":503_17_0" dir="l" state="m"/>
    <connection from=":503_17" to="695" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":503_7" to="711" fromLane="0" toLane="1" via=":503_18_0" dir="r" state="m"/>
    <connection from=":503_18" to="711" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":503_8" to="703" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":503_9" to="-504" fromLane="0" toLane="1" via=":503_19_0" dir="l" state="m"/>
    <connection from=":503_19" to="-504" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":503_10" to="695" fromLane="0" toLane="1" via=":503_20_0" dir="r" state="m"/>
    <connection from=":503_20" to="695" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":503_11" to="711" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":503_11" to="711" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":503_13" to="703" fromLane="0" toLane="1" via=":503_21_0" dir="l" state="m"/>
    <connection from=":503_21" to="703" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":6_0" to="128" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":6_0" to="128" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":6_2" to="363" fromLane="0" toLane="2" via=":6_7_0" dir="l" state="m"/>
    <connection from=":6_7" to="363" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":6_3" to="-7" fromLane="0" toLane="1" via=":6_8_0" dir="r" state="m"/>
    <connection from=":6_8" to="-7" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":6_4" to="128" fromLane="0" toLane="2" via=":6_9_0" dir="l" state="m"/>
    <connection from=":6_9" to="128" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":6_5" to="363" fromLane="0" toLane="1" via=":6_10_0" dir="r" state="m"/>
    <connection from=":6_10" to="363" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":6_6" to="-7" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":618_0" to="-619" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":618_1" to="-719" fromLane="0" toLane="2" via=":618_6_0" dir="l" state="m"/>
    <connection from=":618_6" to="-719" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":618_2" to="730" fromLane="0" toLane="1" via=":618_7_0" dir="r" state="m"/>
    <connection from=":618_7" to="730" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":618_3" to="-619" fromLane="0" toLane="1" via=":618_8_0" dir="l" state="m"/>
    <connection from=":618_8" to="-619" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":618_4" to="-719" fromLane="0" toLane="1" via=":618_9_0" dir="r" state="m"/>
    <connection from=":618_9" to="-719" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":618_5" to="730" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":622_0" to="738" fromLane="0" toLane="1" via=":622_13_0" dir="r" state="m"/>
    <connection from=":622_13" to="738" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":622_1" to="742" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":622_2" to="-623" fromLane="0" toLane="2" via=":622_14_0" dir="l" state="m"/>
    <connection from=":622_14" to="-623" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":622_3" to="734" fromLane="0" toLane="1" via=":622_15_0" dir="r" state="m"/>
    <connection from=":622_15" to="734" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":622_4" to="738" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":622_5" to="742" fromLane="0" toLane="1" via=":622_16_0" dir="l" state="m"/>
    <connection from=":622_16" to="742" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":622_6" to="-623" fromLane="0" toLane="1" via=":622_17_0" dir="r" state="m"/>
    <connection from=":622_17" to="-623" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":622_7" to="734" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":622_8" to="738" fromLane="0" toLane="1" via=":622_18_0" dir="l" state="m"/>
    <connection from=":622_18" to="738" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":622_9" to="742" fromLane="0" toLane="1" via=":622_19_0" dir="r" state="m"/>
    <connection from=":622_19" to="742" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":622_10" to="-623" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":622_10" to="-623" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":622_12" to="734" fromLane="0" toLane="1" via=":622_20_0" dir="l" state="m"/>
    <connection from=":622_20" to="734" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":624_0" to="-625" fromLane="0" toLane="1" via=":624_15_0" dir="r" state="m"/>
    <connection from=":624_15" to="-625" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":624_1" to="749" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":624_1" to="749" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":624_3" to="759" fromLane="0" toLane="1" via=":624_16_0" dir="l" state="m"/>
    <connection from=":624_16" to="759" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":624_4" to="743" fromLane="0" toLane="1" via=":624_17_0" dir="r" state="m"/>
    <connection from=":624_17" to="743" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":624_5" to="-625" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":624_5" to="-625" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":624_7" to="749" fromLane="0" toLane="2" via=":624_18_0" dir="l" state="m"/>
    <connection from=":624_18" to="749" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":624_8" to="759" fromLane="0" toLane="1" via=":624_19_0" dir="r" state="m"/>
    <connection from=":624_19" to="759" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":624_9" to="743" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":624_9" to="743" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":624_11" to="-625" fromLane="0" toLane="2" via=":624_20_0" dir="l" state="m"/>
    <connection from=":624_20" to="-625" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":624_12" to="749" fromLane="0" toLane="1" via=":624_21_0" dir="r" state="m"/>
    <connection from=":624_21" to="749" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":624_13" to="759" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":624_14" to="743" fromLane="0" toLane="2" via=":624_22_0" dir="l" state="m"/>
    <connection from=":624_22" to="743" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":629_0" to="762" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":629_1" to="-630" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":629_2" to="764" fromLane="0" toLane="1" via=":629_7_0" dir="r" state="m"/>
    <connection from=":629_7" to="764" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":629_3" to="762" fromLane="0" toLane="2" dir="s" state="M"/>
    <connection from=":629_4" to="-630" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":629_4" to="-630" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":629_6" to="764" fromLane="0" toLane="2" via=":629_8_0" dir="l" state="m"/>
    <connection from=":629_8" to="764" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":643_0" to="-644" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":643_0" to="-644" fromLane="1" toLane="2" dir="r" state="M"/>
    <connection from=":643_2" to="1382" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":693_0" to="766" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":693_0" to="766" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":693_2" to="-694" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":729_0" to="1235" fromLane="0" toLane="1" via=":729_23_0" dir="r" state="m"/>
    <connection from=":729_23" to="1235" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":729_1" to="1165" fromLane="0" toLane="1" via=":729_24_0" dir="R" state="m"/>
    <connection from=":729_24" to="1165" fromLane="0" toLane="1" dir="R" state="m"/>
    <connection from=":729_2" to="-730" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":729_2" to="-730" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":729_4" to="-776" fromLane="0" toLane="1" via=":729_25_0" dir="l" state="m"/>
    <connection from=":729_25" to="-776" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":729_5" to="1183" fromLane="0" toLane="1" via=":729_26_0" dir="r" state="m"/>
    <connection from=":729_26" to="1183" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":729_6" to="1235" fromLane="0" toLane="1" via=":729_27_0" dir="R" state="m"/>
    <connection from=":729_27" to="1235" fromLane="0" toLane="1" dir="R" state="m"/>
    <connection from=":729_7" to="1165" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":729_7" to="1165" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":729_9" to="-730" fromLane="0" toLane="2" via=":729_28_0" dir="l" state="m"/>
    <connection from=":729_28" to="-730" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":729_10" to="-776" fromLane="0" toLane="1" via=":729_29_0" dir="r" state="m"/>
    <connection from=":729_29" to="-776" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":729_11" to="1183" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":729_12" to="1235" fromLane="0" toLane="2" via=":729_30_0" dir="L" state="m"/>
    <connection from=":729_30" to="1235" fromLane="0" toLane="2" dir="L" state="m"/>
    <connection from=":729_13" to="1165" fromLane="0" toLane="2" via=":729_31_0" dir="l" state="m"/>
    <connection from=":729_31" to="1165" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":729_14" to="-730" fromLane="0" toLane="1" via=":729_32_0" dir="r" state="m"/>
    <connection from=":729_32" to="-730" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":729_15" to="-776" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":729_16" to="1183" fromLane="0" toLane="1" via=":729_33_0" dir="L" state="m"/>
    <connection from=":729_33" to="1183" fromLane="0" toLane="1" dir="L" state="m"/>
    <connection from=":729_17" to="1235" fromLane="0" toLane="2" via=":729_34_0" dir="l" state="m"/>
    <connection from=":729_34" to="1235" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":729_18" to="1165" fromLane="0" toLane="1" via=":729_35_0" dir="r" state="m"/>
    <connection from=":729_35" to="1165" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":729_19" to="-730" fromLane="0" toLane="1" via=":729_36_0" dir="R" state="m"/>
    <connection from=":729_36" to="-730" fromLane="0" toLane="1" dir="R" state="m"/>
    <connection from=":729_19" to="-730" fromLane="1" toLane="2" via=":729_36_1" dir="R" state="m"/>
    <connection from=":729_36" to="-730" fromLane="1" toLane="2" dir="R" state="m"/>
    <connection from=":729_21" to="-776" fromLane="0" toLane="1" via=":729_37_0" dir="L" state="m"/>
    <connection from=":729_37" to="-776" fromLane="0" toLane="1" dir="L" state="m"/>
    <connection from=":729_22" to="1183" fromLane="0" toLane="1" via=":729_38_0" dir="l" state="m"/>
    <connection from=":729_38" to="1183" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":733_0" to="895" fromLane="0" toLane="1" via=":733_6_0" dir="r" state="m"/>
    <connection from=":733_6" to="895" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":733_1" to="-734" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":733_2" to="937" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":733_3" to="895" fromLane="0" toLane="1" via=":733_7_0" dir="l" state="m"/>
    <connection from=":733_7" to="895" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":733_4" to="-734" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":733_5" to="937" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":758_0" to="-759" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":758_0" to="-759" fromLane="1" toLane="2" dir="l" state="M"/>
    <connection from=":758_2" to="1374" fromLane="0" toLane="1" via=":758_4_0" dir="r" state="m"/>
    <connection from=":758_4" to="1374" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":758_2" to="1374" fromLane="1" toLane="2" via=":758_4_1" dir="r" state="m"/>
    <connection from=":758_4" to="1374" fromLane="1" toLane="2" dir="r" state="m"/>
    <connection from=":777_0" to="1355" fromLane="0" toLane="1" via=":777_6_0" dir="r" state="m"/>
    <connection from=":777_6" to="1355" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":777_1" to="-778" fromLane="0" toLane="1" via=":777_7_0" dir="l" state="m"/>
    <connection from=":777_7" to="-778" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":777_2" to="1356" fromLane="0" toLane="1" via=":777_8_0" dir="r" state="m"/>
    <connection from=":777_8" to="1356" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":777_3" to="1355" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":777_4" to="-778" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":777_5" to="1356" fromLane="0" toLane="2" via=":777_9_0" dir="l" state="m"/>
    <connection from=":777_9" to="1356" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":881_0" to="-882" fromLane="0" toLane="1" via=":881_16_0" dir="r" state="m"/>
    <connection from=":881_16" to="-882" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":881_1" to="-1057" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":881_1" to="-1057" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":881_3" to="1061" fromLane="0" toLane="2" via=":881_17_0" dir="l" state="m"/>
    <connection from=":881_17" to="1061" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":881_4" to="1059" fromLane="0" toLane="1" via=":881_18_0" dir="r" state="m"/>
    <connection from=":881_18" to="1059" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":881_5" to="-882" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":881_5" to="-882" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":881_7" to="-1057" fromLane="0" toLane="2" via=":881_19_0" dir="l" state="m"/>
    <connection from=":881_19" to="-1057" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":881_8" to="1061" fromLane="0" toLane="1" via=":881_20_0" dir="r" state="m"/>
    <connection from=":881_20" to="1061" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":881_9" to="1059" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":881_9" to="1059" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":881_11" to="-882" fromLane="0" toLane="2" via=":881_21_0" dir="l" state="m"/>
    <connection from=":881_21" to="-882" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":881_12" to="-1057" fromLane="0" toLane="1" via=":881_22_0" dir="r" state="m"/>
    <connection from=":881_22" to="-1057" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":881_13" to="1061" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":881_13" to="1061" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":881_15" to="1059" fromLane="0" toLane="2" via=":881_23_0" dir="l" state="m"/>
    <connection from=":881_23" to="1059" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":936_0" to="-937" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":936_1" to="-1165" fromLane="0" toLane="1" dir="r" state="M"/>

    <connection from=":1_c0" to=":1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1_c1" to=":1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1_c2" to=":1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1_c3" to=":1_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1_w0" to=":1_c3" fromLane="0" toLane="0" tl="1" linkIndex="19" dir="s" state="M"/>
    <connection from=":1_w0" to="7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-17" to=":1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1_w1" to=":1_c0" fromLane="0" toLane="0" tl="1" linkIndex="16" dir="s" state="M"/>
    <connection from=":1_w1" to="17" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-5" to=":1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1_w2" to=":1_c1" fromLane="0" toLane="0" tl="1" linkIndex="17" dir="s" state="M"/>
    <connection from=":1_w2" to="5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-3" to=":1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1_w3" to=":1_c2" fromLane="0" toLane="0" tl="1" linkIndex="18" dir="s" state="M"/>
    <connection from=":1_w3" to="3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-7" to=":1_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1058_w0" to="-1059" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1059" to=":1058_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1060_w0" to="-1061" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1061" to=":1060_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1182_w0" to="-1183" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1183" to=":1182_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":123_c0" to=":123_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":123_c1" to=":123_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":123_c2" to=":123_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":123_w0" to=":123_c2" fromLane="0" toLane="0" tl="123" linkIndex="10" dir="s" state="M"/>
    <connection from=":123_w0" to="719" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="124" to=":123_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":123_w1" to=":123_c0" fromLane="0" toLane="0" tl="123" linkIndex="8" dir="s" state="M"/>
    <connection from=":123_w1" to="-124" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="128" to=":123_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":123_w2" to=":123_c1" fromLane="0" toLane="0" tl="123" linkIndex="9" dir="s" state="M"/>
    <connection from=":123_w2" to="-128" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-719" to=":123_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1234_c0" to=":1234_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1234_w0" to="-1235" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1406" to=":1234_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1234_w1" to=":1234_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1234_w1" to="-1406" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1235" to=":1234_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1255_c0" to=":1255_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1255_c1" to=":1255_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1255_c2" to=":1255_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1255_w0" to=":1255_c2" fromLane="0" toLane="0" tl="1255" linkIndex="10" dir="s" state="M"/>
    <connection from=":1255_w0" to="1393" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1401" to=":1255_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1255_w1" to=":1255_c0" fromLane="0" toLane="0" tl="1255" linkIndex="8" dir="s" state="M"/>
    <connection from=":1255_w1" to="1401" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1256" to=":1255_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1255_w2" to=":1255_c1" fromLane="0" toLane="0" tl="1255" linkIndex="9" dir="s" state="M"/>
    <connection from=":1255_w2" to="-1256" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1393" to=":1255_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":130_c0" to=":130_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":130_c1" to=":130_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":130_c2" to=":130_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":130_w0" to=":130_c2" fromLane="0" toLane="0" tl="130" linkIndex="8" dir="s" state="M"/>
    <connection from=":130_w0" to="-131" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-151" to=":130_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":130_w1" to=":130_c0" fromLane="0" toLane="0" tl="130" linkIndex="6" dir="s" state="M"/>
    <connection from=":130_w1" to="151" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-153" to=":130_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":130_w2" to=":130_c1" fromLane="0" toLane="0" tl="130" linkIndex="7" dir="s" state="M"/>
    <connection from=":130_w2" to="153" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="131" to=":130_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1329_w0" to="-1330" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1330" to=":1329_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1354_c0" to=":1354_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1354_w0" to="1406" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1355" to=":1354_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1354_w1" to=":1354_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1354_w1" to="-1355" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1406" to=":1354_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1361_c0" to=":1361_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1361_c1" to=":1361_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1361_c2" to=":1361_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1361_w0" to=":1361_c2" fromLane="0" toLane="0" tl="1361" linkIndex="8" dir="s" state="M"/>
    <connection from=":1361_w0" to="-1362" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1388" to=":1361_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1361_w1" to=":1361_c0" fromLane="0" toLane="0" tl="1361" linkIndex="6" dir="s" state="M"/>
    <connection from=":1361_w1" to="-1388" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1413" to=":1361_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1361_w2" to=":1361_c1" fromLane="0" toLane="0" tl="1361" linkIndex="7" dir="s" state="M"/>
    <connection from=":1361_w2" to="1413" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1362" to=":1361_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1373_w0" to="-1374" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1374" to=":1373_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1381_w0" to="-1382" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1382" to=":1381_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1392_w0" to="-1393" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1393" to=":1392_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":140_c0" to=":140_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":140_c1" to=":140_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":140_c2" to=":140_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":140_c3" to=":140_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":140_w0" to=":140_c3" fromLane="0" toLane="0" tl="140" linkIndex="16" dir="s" state="M"/>
    <connection from=":140_w0" to="285" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-287" to=":140_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":140_w1" to=":140_c0" fromLane="0" toLane="0" tl="140" linkIndex="13" dir="s" state="M"/>
    <connection from=":140_w1" to="287" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-351" to=":140_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":140_w2" to=":140_c1" fromLane="0" toLane="0" tl="140" linkIndex="14" dir="s" state="M"/>
    <connection from=":140_w2" to="351" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="141" to=":140_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":140_w3" to=":140_c2" fromLane="0" toLane="0" tl="140" linkIndex="15" dir="s" state="M"/>
    <connection from=":140_w3" to="-141" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-285" to=":140_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1400_w0" to="-1401" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1401" to=":1400_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1412_w0" to="-1413" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1413" to=":1412_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":150_c0" to=":150_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":150_c1" to=":150_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":150_c2" to=":150_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":150_c3" to=":150_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":150_w0" to=":150_c3" fromLane="0" toLane="0" tl="150" linkIndex="18" dir="s" state="M"/>
    <connection from=":150_w0" to="-151" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-264" to=":150_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":150_w1" to=":150_c0" fromLane="0" toLane="0" tl="150" linkIndex="15" dir="s" state="M"/>
    <connection from=":150_w1" to="264" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-266" to=":150_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":150_w2" to=":150_c1" fromLane="0" toLane="0" tl="150" linkIndex="16" dir="s" state="M"/>
    <connection from=":150_w2" to="266" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-282" to=":150_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":150_w3" to=":150_c2" fromLane="0" toLane="0" tl="150" linkIndex="17" dir="s" state="M"/>
    <connection from=":150_w3" to="282" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="151" to=":150_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":152_c0" to=":152_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":152_c1" to=":152_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":152_c2" to=":152_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":152_w0" to=":152_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":152_w0" to="283" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="153" to=":152_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":152_w1" to=":152_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":152_w1" to="-153" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="260" to=":152_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":152_w2" to=":152_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":152_w2" to="-260" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-283" to=":152_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":16_c0" to=":16_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":16_c1" to=":16_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":16_c2" to=":16_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":16_w0" to=":16_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":16_w0" to="40" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="283" to=":16_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":16_w1" to=":16_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":16_w1" to="-283" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="17" to=":16_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":16_w2" to=":16_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":16_w2" to="-17" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-40" to=":16_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2_c0" to=":2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2_c1" to=":2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2_c2" to=":2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2_w0" to=":2_c2" fromLane="0" toLane="0" tl="2" linkIndex="10" dir="s" state="M"/>
    <connection from=":2_w0" to="-3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1057" to=":2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2_w1" to=":2_c0" fromLane="0" toLane="0" tl="2" linkIndex="8" dir="s" state="M"/>
    <connection from=":2_w1" to="1057" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="743" to=":2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2_w2" to=":2_c1" fromLane="0" toLane="0" tl="2" linkIndex="9" dir="s" state="M"/>
    <connection from=":2_w2" to="-743" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="3" to=":2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":263_c0" to=":263_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":263_c1" to=":263_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":263_c2" to=":263_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":263_c3" to=":263_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":263_w0" to=":263_c3" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":263_w0" to="490" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-492" to=":263_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":263_w1" to=":263_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":263_w1" to="492" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-504" to=":263_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":263_w2" to=":263_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":263_w2" to="504" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="264" to=":263_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":263_w3" to=":263_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":263_w3" to="-264" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-490" to=":263_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":265_c0" to=":265_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":265_w0" to="-266" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="695" to=":265_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":265_w1" to=":265_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":265_w1" to="-695" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="266" to=":265_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":281_c0" to=":281_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":281_w0" to="-282" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1388" to=":281_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":281_w1" to=":281_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":281_w1" to="1388" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="282" to=":281_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":284_c0" to=":284_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":284_c1" to=":284_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":284_c2" to=":284_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":284_w0" to=":284_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":284_w0" to="1256" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="285" to=":284_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":284_w1" to=":284_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":284_w1" to="-285" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1356" to=":284_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":284_w2" to=":284_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":284_w2" to="-1356" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1256" to=":284_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":286_c0" to=":286_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":286_w0" to="-287" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-609" to=":286_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":286_w1" to=":286_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":286_w1" to="609" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="287" to=":286_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":350_c0" to=":350_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":350_c1" to=":350_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":350_c2" to=":350_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":350_w0" to=":350_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":350_w0" to="471" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-473" to=":350_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":350_w1" to=":350_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":350_w1" to="473" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="351" to=":350_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":350_w2" to=":350_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":350_w2" to="-351" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-471" to=":350_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":362_c0" to=":362_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":362_c1" to=":362_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":362_c2" to=":362_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":362_c3" to=":362_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":362_w0" to=":362_c3" fromLane="0" toLane="0" tl="362" linkIndex="19" dir="s" state="M"/>
    <connection from=":362_w0" to="481" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="363" to=":362_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":362_w1" to=":362_c0" fromLane="0" toLane="0" tl="362" linkIndex="16" dir="s" state="M"/>
    <connection from=":362_w1" to="-363" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-489" to=":362_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":362_w2" to=":362_c1" fromLane="0" toLane="0" tl="362" linkIndex="17" dir="s" state="M"/>
    <connection from=":362_w2" to="489" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-479" to=":362_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":362_w3" to=":362_c2" fromLane="0" toLane="0" tl="362" linkIndex="18" dir="s" state="M"/>
    <connection from=":362_w3" to="479" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-481" to=":362_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":39_c0" to=":39_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":39_c1" to=":39_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":39_c2" to=":39_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":39_c3" to=":39_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":39_w0" to=":39_c3" fromLane="0" toLane="0" tl="39" linkIndex="19" dir="s" state="M"/>
    <connection from=":39_w0" to="48" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-46" to=":39_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":39_w1" to=":39_c0" fromLane="0" toLane="0" tl="39" linkIndex="16" dir="s" state="M"/>
    <connection from=":39_w1" to="46" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="40" to=":39_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":39_w2" to=":39_c1" fromLane="0" toLane="0" tl="39" linkIndex="17" dir="s" state="M"/>
    <connection from=":39_w2" to="-40" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-124" to=":39_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":39_w3" to=":39_c2" fromLane="0" toLane="0" tl="39" linkIndex="18" dir="s" state="M"/>
    <connection from=":39_w3" to="124" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-48" to=":39_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":4_c0" to=":4_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":4_c1" to=":4_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":4_c2" to=":4_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":4_c3" to=":4_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":4_w0" to=":4_c3" fromLane="0" toLane="0" tl="4" linkIndex="19" dir="s" state="M"/>
    <connection from=":4_w0" to="-5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-260" to=":4_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":4_w1" to=":4_c0" fromLane="0" toLane="0" tl="4" linkIndex="16" dir="s" state="M"/>
    <connection from=":4_w1" to="260" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1362" to=":4_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":4_w2" to=":4_c1" fromLane="0" toLane="0" tl="4" linkIndex="17" dir="s" state="M"/>
    <connection from=":4_w2" to="1362" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-882" to=":4_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":4_w3" to=":4_c2" fromLane="0" toLane="0" tl="4" linkIndex="18" dir="s" state="M"/>
    <connection from=":4_w3" to="882" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="5" to=":4_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":45_c0" to=":45_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":45_c1" to=":45_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":45_c2" to=":45_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":45_w0" to=":45_c2" fromLane="0" toLane="0" tl="45" linkIndex="9" dir="s" state="M"/>
    <connection from=":45_w0" to="141" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-131" to=":45_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":45_w1" to=":45_c0" fromLane="0" toLane="0" tl="45" linkIndex="7" dir="s" state="M"/>
    <connection from=":45_w1" to="131" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="46" to=":45_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":45_w2" to=":45_c1" fromLane="0" toLane="0" tl="45" linkIndex="8" dir="s" state="M"/>
    <connection from=":45_w2" to="-46" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-141" to=":45_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":47_c0" to=":47_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":47_c1" to=":47_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":47_c2" to=":47_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":47_w0" to=":47_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":47_w0" to="778" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="48" to=":47_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":47_w1" to=":47_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":47_w1" to="-48" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-776" to=":47_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":47_w2" to=":47_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":47_w2" to="776" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-778" to=":47_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":470_c0" to=":470_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":470_c1" to=":470_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":470_c2" to=":470_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":470_c3" to=":470_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":470_w0" to=":470_c3" fromLane="0" toLane="0" tl="470" linkIndex="17" dir="s" state="M"/>
    <connection from=":470_w0" to="1330" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="766" to=":470_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":470_w1" to=":470_c0" fromLane="0" toLane="0" tl="470" linkIndex="14" dir="s" state="M"/>
    <connection from=":470_w1" to="-766" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="471" to=":470_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":470_w2" to=":470_c1" fromLane="0" toLane="0" tl="470" linkIndex="15" dir="s" state="M"/>
    <connection from=":470_w2" to="-471" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="609" to=":470_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":470_w3" to=":470_c2" fromLane="0" toLane="0" tl="470" linkIndex="16" dir="s" state="M"/>
    <connection from=":470_w3" to="-609" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1330" to=":470_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":472_c0" to=":472_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":472_w0" to="-473" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="490" to=":472_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":472_w1" to=":472_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":472_w1" to="-490" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="473" to=":472_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":478_w0" to="-479" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="479" to=":478_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":480_c0" to=":480_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":480_c1" to=":480_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":480_c2" to=":480_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":480_w0" to=":480_c2" fromLane="0" toLane="0" tl="480" linkIndex="8" dir="s" state="M"/>
    <connection from=":480_w0" to="623" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-619" to=":480_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":480_w1" to=":480_c0" fromLane="0" toLane="0" tl="480" linkIndex="6" dir="s" state="M"/>
    <connection from=":480_w1" to="619" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="481" to=":480_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":480_w2" to=":480_c1" fromLane="0" toLane="0" tl="480" linkIndex="7" dir="s" state="M"/>
    <connection from=":480_w2" to="-481" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-623" to=":480_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":488_c0" to=":488_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":488_w0" to="-489" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-625" to=":488_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":488_w1" to=":488_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":488_w1" to="625" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="489" to=":488_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":491_c0" to=":491_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":491_c1" to=":491_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":491_c2" to=":491_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":491_c3" to=":491_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":491_w0" to=":491_c3" fromLane="0" toLane="0" tl="491" linkIndex="16" dir="s" state="M"/>
    <connection from=":491_w0" to="630" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-644" to=":491_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":491_w1" to=":491_c0" fromLane="0" toLane="0" tl="491" linkIndex="13" dir="s" state="M"/>
    <connection from=":491_w1" to="644" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="492" to=":491_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":491_w2" to=":491_c1" fromLane="0" toLane="0" tl="491" linkIndex="14" dir="s" state="M"/>
    <connection from=":491_w2" to="-492" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-694" to=":491_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":491_w3" to=":491_c2" fromLane="0" toLane="0" tl="491" linkIndex="15" dir="s" state="M"/>
    <connection from=":491_w3" to="694" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-630" to=":491_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":503_c0" to=":503_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":503_c1" to=":503_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":503_c2" to=":503_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":503_c3" to=":503_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":503_w0" to=":503_c3" fromLane="0" toLane="0" tl="503" linkIndex="17" dir="s" state="M"/>
    <connection from=":503_w0" to="-504" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-703" to=":503_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":503_w1" to=":503_c0" fromLane="0" toLane="0" tl="503" linkIndex="14" dir="s" state="M"/>
    <connection from=":503_w1" to="703" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-711" to=":503_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":503_w2" to=":503_c1" fromLane="0" toLane="0" tl="503" linkIndex="15" dir="s" state="M"/>
    <connection from=":503_w2" to="711" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-695" to=":503_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":503_w3" to=":503_c2" fromLane="0" toLane="0" tl="503" linkIndex="16" dir="s" state="M"/>
    <connection from=":503_w3" to="695" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="504" to=":503_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":6_c0" to=":6_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":6_c1" to=":6_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":6_c2" to=":6_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":6_w0" to=":6_c2" fromLane="0" toLane="0" tl="6" linkIndex="9" dir="s" state="M"/>
    <connection from=":6_w0" to="128" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="7" to=":6_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":6_w1" to=":6_c0" fromLane="0" toLane="0" tl="6" linkIndex="7" dir="s" state="M"/>
    <connection from=":6_w1" to="-7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-363" to=":6_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":6_w2" to=":6_c1" fromLane="0" toLane="0" tl="6" linkIndex="8" dir="s" state="M"/>
    <connection from=":6_w2" to="363" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-128" to=":6_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":618_c0" to=":618_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":618_c1" to=":618_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":618_c2" to=":618_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":618_w0" to=":618_c2" fromLane="0" toLane="0" tl="618" linkIndex="8" dir="s" state="M"/>
    <connection from=":618_w0" to="-619" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-730" to=":618_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":618_w1" to=":618_c0" fromLane="0" toLane="0" tl="618" linkIndex="6" dir="s" state="M"/>
    <connection from=":618_w1" to="730" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="719" to=":618_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":618_w2" to=":618_c1" fromLane="0" toLane="0" tl="618" linkIndex="7" dir="s" state="M"/>
    <connection from=":618_w2" to="-719" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="619" to=":618_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":622_c0" to=":622_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":622_c1" to=":622_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":622_c2" to=":622_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":622_c3" to=":622_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":622_w0" to=":622_c3" fromLane="0" toLane="0" tl="622" linkIndex="16" dir="s" state="M"/>
    <connection from=":622_w0" to="738" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-734" to=":622_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":622_w1" to=":622_c0" fromLane="0" toLane="0" tl="622" linkIndex="13" dir="s" state="M"/>
    <connection from=":622_w1" to="734" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="623" to=":622_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":622_w2" to=":622_c1" fromLane="0" toLane="0" tl="622" linkIndex="14" dir="s" state="M"/>
    <connection from=":622_w2" to="-623" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-742" to=":622_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":622_w3" to=":622_c2" fromLane="0" toLane="0" tl="622" linkIndex="15" dir="s" state="M"/>
    <connection from=":622_w3" to="742" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-738" to=":622_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":624_c0" to=":624_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":624_c1" to=":624_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":624_c2" to=":624_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":624_c3" to=":624_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":624_w0" to=":624_c3" fromLane="0" toLane="0" tl="624" linkIndex="18" dir="s" state="M"/>
    <connection from=":624_w0" to="-625" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-743" to=":624_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":624_w1" to=":624_c0" fromLane="0" toLane="0" tl="624" linkIndex="15" dir="s" state="M"/>
    <connection from=":624_w1" to="743" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-759" to=":624_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":624_w2" to=":624_c1" fromLane="0" toLane="0" tl="624" linkIndex="16" dir="s" state="M"/>
    <connection from=":624_w2" to="759" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-749" to=":624_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":624_w3" to=":624_c2" fromLane="0" toLane="0" tl="624" linkIndex="17" dir="s" state="M"/>
    <connection from=":624_w3" to="749" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="625" to=":624_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":629_c0" to=":629_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":629_c1" to=":629_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":629_c2" to=":629_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":629_w0" to=":629_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":629_w0" to="762" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-764" to=":629_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":629_w1" to=":629_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":629_w1" to="764" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="630" to=":629_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":629_w2" to=":629_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":629_w2" to="-630" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-762" to=":629_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":643_c0" to=":643_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":643_w0" to="-644" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1382" to=":643_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":643_w1" to=":643_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":643_w1" to="1382" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="644" to=":643_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":693_c0" to=":693_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":693_w0" to="766" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="694" to=":693_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":693_w1" to=":693_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":693_w1" to="-694" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-766" to=":693_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":702_w0" to="-703" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="703" to=":702_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":710_w0" to="-711" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="711" to=":710_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":729_c0" to=":729_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":729_c1" to=":729_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":729_c2" to=":729_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":729_c3" to=":729_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":729_c4" to=":729_w4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":729_w0" to=":729_c4" fromLane="0" toLane="0" tl="729" linkIndex="27" dir="s" state="M"/>
    <connection from=":729_w0" to="1235" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1183" to=":729_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":729_w1" to=":729_c0" fromLane="0" toLane="0" tl="729" linkIndex="23" dir="s" state="M"/>
    <connection from=":729_w1" to="1183" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="776" to=":729_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":729_w2" to=":729_c1" fromLane="0" toLane="0" tl="729" linkIndex="24" dir="s" state="M"/>
    <connection from=":729_w2" to="-776" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="730" to=":729_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":729_w3" to=":729_c2" fromLane="0" toLane="0" tl="729" linkIndex="25" dir="s" state="M"/>
    <connection from=":729_w3" to="-730" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1165" to=":729_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":729_w4" to=":729_c3" fromLane="0" toLane="0" tl="729" linkIndex="26" dir="s" state="M"/>
    <connection from=":729_w4" to="1165" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1235" to=":729_w4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":733_c0" to=":733_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":733_c1" to=":733_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":733_c2" to=":733_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":733_w0" to=":733_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":733_w0" to="895" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-937" to=":733_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":733_w1" to=":733_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":733_w1" to="937" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="734" to=":733_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":733_w2" to=":733_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":733_w2" to="-734" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-895" to=":733_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":737_w0" to="-738" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="738" to=":737_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":741_w0" to="-742" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="742" to=":741_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":748_w0" to="-749" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="749" to=":748_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":758_c0" to=":758_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":758_w0" to="-759" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1374" to=":758_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":758_w1" to=":758_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":758_w1" to="1374" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="759" to=":758_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":761_w0" to="-762" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="762" to=":761_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":763_w0" to="-764" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="764" to=":763_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":777_c0" to=":777_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":777_c1" to=":777_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":777_c2" to=":777_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":777_w0" to=":777_c2" fromLane="0" toLane="0" tl="777" linkIndex="8" dir="s" state="M"/>
    <connection from=":777_w0" to="1355" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1356" to=":777_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":777_w1" to=":777_c0" fromLane="0" toLane="0" tl="777" linkIndex="6" dir="s" state="M"/>
    <connection from=":777_w1" to="1356" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="778" to=":777_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":777_w2" to=":777_c1" fromLane="0" toLane="0" tl="777" linkIndex="7" dir="s" state="M"/>
    <connection from=":777_w2" to="-778" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1355" to=":777_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":881_c0" to=":881_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":881_c1" to=":881_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":881_c2" to=":881_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":881_c3" to=":881_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":881_w0" to=":881_c3" fromLane="0" toLane="0" tl="881" linkIndex="19" dir="s" state="M"/>
    <connection from=":881_w0" to="-882" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1059" to=":881_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":881_w1" to=":881_c0" fromLane="0" toLane="0" tl="881" linkIndex="16" dir="s" state="M"/>
    <connection from=":881_w1" to="1059" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1061" to=":881_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":881_w2" to=":881_c1" fromLane="0" toLane="0" tl="881" linkIndex="17" dir="s" state="M"/>
    <connection from=":881_w2" to="1061" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1057" to=":881_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":881_w3" to=":881_c2" fromLane="0" toLane="0" tl="881" linkIndex="18" dir="s" state="M"/>
    <connection from=":881_w3" to="-1057" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="882" to=":881_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":894_w0" to="-895" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="895" to=":894_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":936_c0" to=":936_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":936_w0" to="-937" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1165" to=":936_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":936_w1" to=":936_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":936_w1" to="-1165" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="937" to=":936_w1" fromLane="0" toLane="0" dir="s" state="M"/>
</net>
