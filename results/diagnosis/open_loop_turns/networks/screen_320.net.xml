<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-21T02:10:17.988867+00:00 by Eclipse SUMO netgenerate 1.28.0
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
        <output-file value="results/diagnosis/open_loop_turns/networks/screen_320.net.xml"/>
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
        <seed value="320"/>
    </random_number>

</netgenerateConfiguration>
-->

<net version="1.20" junctionCornerDetail="5" walkingareas="true" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="529.29,444.18" convBoundary="0.00,0.00,1118.37,879.26" origBoundary="-529.29,-444.18,589.08,435.08" projParameter="!"/>

    <edge id=":1_0" function="internal">
        <lane id=":1_0_0" index="0" disallow="pedestrian" speed="6.57" length="4.59" shape="528.89,455.25 527.62,453.20 525.99,452.00 525.84,451.98"/>
    </edge>
    <edge id=":1_1" function="internal">
        <lane id=":1_1_0" index="0" disallow="pedestrian" speed="13.89" length="23.64" shape="528.89,455.25 526.16,448.64 524.79,443.90 524.20,438.98 523.80,431.82"/>
        <lane id=":1_1_1" index="1" disallow="pedestrian" speed="13.89" length="23.64" shape="531.82,453.97 529.23,447.67 527.93,443.16 527.37,438.47 526.99,431.64"/>
    </edge>
    <edge id=":1_3" function="internal">
        <lane id=":1_3_0" index="0" disallow="pedestrian" speed="10.66" length="5.51" shape="531.82,453.97 530.67,448.88 530.74,448.59"/>
    </edge>
    <edge id=":1_14" function="internal">
        <lane id=":1_14_0" index="0" disallow="pedestrian" speed="6.57" length="4.28" shape="525.84,451.98 524.00,451.67 521.65,452.20"/>
    </edge>
    <edge id=":1_15" function="internal">
        <lane id=":1_15_0" index="0" disallow="pedestrian" speed="10.66" length="17.46" shape="530.74,448.59 531.77,444.04 535.11,439.43 540.70,435.06"/>
    </edge>
    <edge id=":1_4" function="internal">
        <lane id=":1_4_0" index="0" disallow="pedestrian" speed="9.09" length="11.43" shape="544.13,440.46 539.22,443.96 536.02,447.17 535.63,447.94"/>
    </edge>
    <edge id=":1_5" function="internal">
        <lane id=":1_5_0" index="0" disallow="pedestrian" speed="13.89" length="25.12" shape="544.13,440.46 537.76,444.53 533.32,447.19 528.66,449.43 521.65,452.20"/>
        <lane id=":1_5_1" index="1" disallow="pedestrian" speed="13.89" length="25.12" shape="542.42,437.76 536.22,441.72 531.89,444.32 527.35,446.50 520.52,449.20"/>
    </edge>
    <edge id=":1_7" function="internal">
        <lane id=":1_7_0" index="0" disallow="pedestrian" speed="8.49" length="8.28" shape="542.42,437.76 535.99,440.84 534.83,440.84"/>
    </edge>
    <edge id=":1_16" function="internal">
        <lane id=":1_16_0" index="0" disallow="pedestrian" speed="9.09" length="5.02" shape="535.63,447.94 534.53,450.08 534.75,452.69"/>
    </edge>
    <edge id=":1_17" function="internal">
        <lane id=":1_17_0" index="0" disallow="pedestrian" speed="8.49" length="14.12" shape="534.83,440.84 531.27,440.85 528.28,437.78 526.99,431.64"/>
    </edge>
    <edge id=":1_8" function="internal">
        <lane id=":1_8_0" index="0" disallow="pedestrian" speed="6.18" length="6.96" shape="533.38,431.29 534.01,434.57 535.44,436.29 536.81,436.39"/>
    </edge>
    <edge id=":1_9" function="internal">
        <lane id=":1_9_0" index="0" disallow="pedestrian" speed="13.89" length="21.71" shape="533.38,431.29 533.28,437.86 532.79,442.57 532.93,446.98 534.75,452.69"/>
    </edge>
    <edge id=":1_10" function="internal">
        <lane id=":1_10_0" index="0" disallow="pedestrian" speed="11.12" length="6.29" shape="530.19,431.46 529.87,437.75"/>
    </edge>
    <edge id=":1_18" function="internal">
        <lane id=":1_18_0" index="0" disallow="pedestrian" speed="6.18" length="4.20" shape="536.81,436.39 537.67,436.45 540.70,435.06"/>
    </edge>
    <edge id=":1_19" function="internal">
        <lane id=":1_19_0" index="0" disallow="pedestrian" speed="11.12" length="15.47" shape="529.87,437.75 528.15,442.80 525.03,446.62 520.52,449.20"/>
    </edge>
    <edge id=":1_11" function="internal">
        <lane id=":1_11_0" index="0" disallow="pedestrian" speed="8.89" length="9.60" shape="518.26,443.22 520.87,441.65 522.66,439.22 523.64,435.95 523.64,435.83"/>
    </edge>
    <edge id=":1_12" function="internal">
        <lane id=":1_12_0" index="0" disallow="pedestrian" speed="13.89" length="23.98" shape="518.26,443.22 525.29,440.91 530.50,439.56 535.20,437.99 540.70,435.06"/>
    </edge>
    <edge id=":1_13" function="internal">
        <lane id=":1_13_0" index="0" disallow="pedestrian" speed="9.31" length="4.57" shape="519.39,446.21 523.85,445.21"/>
    </edge>
    <edge id=":1_20" function="internal">
        <lane id=":1_20_0" index="0" disallow="pedestrian" speed="8.89" length="4.02" shape="523.64,435.83 523.80,431.82"/>
    </edge>
    <edge id=":1_21" function="internal">
        <lane id=":1_21_0" index="0" disallow="pedestrian" speed="9.31" length="14.24" shape="523.85,445.21 524.38,445.09 528.61,445.80 532.07,448.33 534.75,452.69"/>
    </edge>
    <edge id=":1_c0" function="crossing" crossingEdges="11 -11">
        <lane id=":1_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="535.42,450.21 526.62,454.06" outlineShape="536.22,452.05 527.42,455.89 526.84,454.84 526.15,454.06 525.34,453.55 524.41,453.33 524.00,453.34 525.82,452.22 534.62,448.38 537.27,448.15 536.48,449.28 536.02,450.74"/>
    </edge>
    <edge id=":1_c1" function="crossing" crossingEdges="3 -3">
        <lane id=":1_c1_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="538.16,434.77 543.30,442.88" outlineShape="539.85,433.70 544.98,441.81 545.04,441.90 544.98,441.81 541.86,443.92 541.68,444.07 541.61,443.95 536.47,435.84 535.66,433.88 536.35,434.52 537.28,434.71 538.44,434.44"/>
    </edge>
    <edge id=":1_c2" function="crossing" crossingEdges="7 -7">
        <lane id=":1_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="522.31,433.90 535.09,433.20" outlineShape="522.20,431.91 534.98,431.20 535.08,431.19 535.20,432.77 535.65,433.88 536.35,434.52 537.27,434.71 535.20,435.19 522.42,435.90 521.98,435.93 522.20,434.39"/>
    </edge>
    <edge id=":1_c3" function="crossing" crossingEdges="27 -27">
        <lane id=":1_c3_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="524.08,452.99 519.56,441.01" outlineShape="522.21,453.69 517.69,441.72 519.19,440.93 520.39,439.80 520.92,438.94 527.08,455.27 526.84,454.84 526.15,454.06 525.34,453.55 524.41,453.33 523.37,453.37"/>
    </edge>
    <edge id=":1_w0" function="walkingarea">
        <lane id=":1_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.28" width="4.00" shape="522.21,453.69 522.92,455.56 525.59,456.69 527.42,455.89 526.84,454.84 526.15,454.06 525.34,453.55 524.41,453.33 523.37,453.37"/>
    </edge>
    <edge id=":1_w1" function="walkingarea">
        <lane id=":1_w1_0" index="0" allow="pedestrian" speed="2.78" length="8.48" width="4.00" shape="536.22,452.05 538.05,451.25 546.06,443.50 544.98,441.81 541.86,443.92 539.40,445.87 537.61,447.66 536.48,449.28 536.02,450.74"/>
    </edge>
    <edge id=":1_w2" function="walkingarea">
        <lane id=":1_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.36" width="4.00" shape="539.85,433.70 538.78,432.01 536.98,431.09 534.98,431.20 535.20,432.77 535.65,433.88 536.35,434.52 537.28,434.71 538.44,434.44"/>
    </edge>
    <edge id=":1_w3" function="walkingarea">
        <lane id=":1_w3_0" index="0" allow="pedestrian" speed="2.78" length="6.57" width="4.00" shape="522.20,431.91 520.20,432.02 516.98,439.85 517.69,441.72 519.19,440.93 520.39,439.80 521.29,438.33 521.89,436.53 522.20,434.39"/>
    </edge>
    <edge id=":10_0" function="internal">
        <lane id=":10_0_0" index="0" disallow="pedestrian" speed="6.45" length="4.93" shape="557.59,518.76 556.02,516.76 554.20,515.78 553.88,515.79"/>
    </edge>
    <edge id=":10_1" function="internal">
        <lane id=":10_1_0" index="0" disallow="pedestrian" speed="13.89" length="13.88" shape="557.59,518.76 555.51,515.15 554.12,512.65 552.87,510.08 551.17,506.27"/>
        <lane id=":10_1_1" index="1" disallow="pedestrian" speed="13.89" length="13.88" shape="560.36,517.17 558.33,513.64 556.98,511.20 555.76,508.70 554.11,504.99"/>
    </edge>
    <edge id=":10_7" function="internal">
        <lane id=":10_7_0" index="0" disallow="pedestrian" speed="6.45" length="4.29" shape="553.88,515.79 552.14,515.83 549.83,516.91"/>
    </edge>
    <edge id=":10_3" function="internal">
        <lane id=":10_3_0" index="0" disallow="pedestrian" speed="13.89" length="13.35" shape="557.04,503.71 558.65,507.33 559.84,509.76 561.15,512.14 563.14,515.57"/>
    </edge>
    <edge id=":10_4" function="internal">
        <lane id=":10_4_0" index="0" disallow="pedestrian" speed="9.12" length="3.16" shape="557.04,503.71 557.63,506.81"/>
    </edge>
    <edge id=":10_8" function="internal">
        <lane id=":10_8_0" index="0" disallow="pedestrian" speed="9.12" length="13.23" shape="557.63,506.81 557.67,507.01 556.68,510.31 554.07,513.61 549.83,516.91"/>
    </edge>
    <edge id=":10_5" function="internal">
        <lane id=":10_5_0" index="0" disallow="pedestrian" speed="7.05" length="9.40" shape="548.08,514.23 550.19,512.48 551.41,510.57 551.74,508.50 551.17,506.27"/>
    </edge>
    <edge id=":10_6" function="internal">
        <lane id=":10_6_0" index="0" disallow="pedestrian" speed="8.62" length="17.34" shape="548.08,514.23 552.92,511.77 557.04,511.18 560.44,512.44 563.14,515.57"/>
    </edge>
    <edge id=":10_c0" function="crossing" crossingEdges="776 -776">
        <lane id=":10_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="563.52,513.04 555.21,517.83" outlineShape="564.52,514.77 556.21,519.56 555.48,518.54 554.68,517.83 553.80,517.45 552.85,517.39 552.57,517.47 554.21,516.10 562.53,511.30 563.12,512.34"/>
    </edge>
    <edge id=":10_c1" function="crossing" crossingEdges="-11 11">
        <lane id=":10_c1_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="550.51,508.74 559.31,504.90" outlineShape="549.71,506.91 558.51,503.07 559.64,505.63 560.14,506.72 548.62,511.75 549.25,511.07 549.82,510.09 550.09,509.08 550.05,508.01"/>
    </edge>
    <edge id=":10_c2" function="crossing" crossingEdges="83 -83">
        <lane id=":10_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="552.38,517.15 548.89,511.79" outlineShape="550.71,518.25 547.21,512.89 547.16,512.80 547.21,512.89 548.38,512.00 549.25,511.07 549.82,510.09 549.92,509.72 550.56,510.70 554.06,516.06 554.90,518.02 554.68,517.83 553.80,517.45 552.85,517.39 551.82,517.66"/>
    </edge>
    <edge id=":10_w0" function="walkingarea">
        <lane id=":10_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.31" width="4.00" shape="550.71,518.25 551.80,519.92 554.47,520.56 556.21,519.56 555.48,518.54 554.68,517.83 553.80,517.45 552.85,517.39 551.82,517.66"/>
    </edge>
    <edge id=":10_w1" function="walkingarea">
        <lane id=":10_w1_0" index="0" allow="pedestrian" speed="2.78" length="8.17" width="4.00" shape="564.52,514.77 566.26,513.77 560.34,502.26 558.51,503.07 559.64,505.63 560.51,507.51 561.27,509.04 562.09,510.54 563.12,512.34"/>
    </edge>
    <edge id=":10_w2" function="walkingarea">
        <lane id=":10_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.78" width="4.00" shape="549.71,506.91 547.88,507.71 546.12,511.21 547.21,512.89 548.38,512.00 549.25,511.07 549.82,510.09 550.09,509.08 550.05,508.01"/>
    </edge>
    <edge id=":1030_w0" function="walkingarea">
        <lane id=":1030_w0_0" index="0" allow="pedestrian" speed="2.78" length="11.60" width="2.00" shape="401.09,873.09 400.56,871.16 404.14,884.28 403.61,882.35"/>
    </edge>
    <edge id=":1141_w0" function="walkingarea">
        <lane id=":1141_w0_0" index="0" allow="pedestrian" speed="2.78" length="11.60" width="2.00" shape="99.42,244.10 101.31,243.43 88.49,247.98 90.37,247.31"/>
    </edge>
    <edge id=":1147_w0" function="walkingarea">
        <lane id=":1147_w0_0" index="0" allow="pedestrian" speed="2.78" length="11.60" width="2.00" shape="0.77,339.19 1.01,337.20 -0.63,350.70 -0.39,348.72"/>
    </edge>
    <edge id=":1161_0" function="internal">
        <lane id=":1161_0_0" index="0" disallow="pedestrian" speed="8.75" length="12.41" shape="196.26,486.54 194.58,485.05 192.08,484.31 188.74,484.29 184.58,485.02"/>
    </edge>
    <edge id=":1161_1" function="internal">
        <lane id=":1161_1_0" index="0" disallow="pedestrian" speed="13.89" length="21.04" shape="196.26,486.54 192.88,481.46 190.59,477.68 188.52,473.78 185.79,468.32"/>
    </edge>
    <edge id=":1161_2" function="internal">
        <lane id=":1161_2_0" index="0" disallow="pedestrian" speed="13.89" length="20.61" shape="188.65,466.89 191.35,472.29 193.34,476.07 195.56,479.72 198.90,484.74"/>
    </edge>
    <edge id=":1161_3" function="internal">
        <lane id=":1161_3_0" index="0" disallow="pedestrian" speed="8.51" length="19.02" shape="188.65,466.89 190.67,472.47 190.54,476.84 188.27,479.98 183.84,481.91"/>
    </edge>
    <edge id=":1161_4" function="internal">
        <lane id=":1161_4_0" index="0" disallow="pedestrian" speed="6.29" length="5.57" shape="182.35,475.68 184.95,474.65 186.39,473.08 186.47,472.45"/>
    </edge>
    <edge id=":1161_5" function="internal">
        <lane id=":1161_5_0" index="0" disallow="pedestrian" speed="10.46" length="18.07" shape="183.10,478.79 187.88,478.26 192.11,479.07 195.78,481.23 198.90,484.74"/>
    </edge>
    <edge id=":1161_6" function="internal">
        <lane id=":1161_6_0" index="0" disallow="pedestrian" speed="6.29" length="4.28" shape="186.47,472.45 186.67,470.97 185.79,468.32"/>
    </edge>
    <edge id=":1161_c0" function="crossing" crossingEdges="-1443 1443">
        <lane id=":1161_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="199.10,482.19 193.81,485.79" outlineShape="200.22,483.84 194.85,487.50 194.13,486.64 192.98,486.10 191.49,485.83 190.21,485.82 197.99,480.52"/>
    </edge>
    <edge id=":1161_c1" function="crossing" crossingEdges="-1162 1162">
        <lane id=":1161_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="185.25,470.82 190.98,467.96" outlineShape="184.27,469.08 190.17,466.13 191.86,469.75 186.14,472.61 184.12,473.14 184.77,472.33 184.99,471.40 184.85,470.30"/>
    </edge>
    <edge id=":1161_c2" function="crossing" crossingEdges="1454 -1454">
        <lane id=":1161_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="186.90,486.11 183.93,473.66" outlineShape="184.96,486.58 181.98,474.13 183.27,473.69 184.20,473.09 184.77,472.33 184.99,471.40 185.87,473.20 188.85,485.65 188.91,485.90 187.48,486.06"/>
    </edge>
    <edge id=":1161_w0" function="walkingarea">
        <lane id=":1161_w0_0" index="0" allow="pedestrian" speed="2.78" length="6.09" width="4.00" shape="184.96,486.58 185.42,488.52 193.28,488.56 194.93,487.44 194.13,486.64 192.98,486.10 191.49,485.83 189.65,485.81 187.48,486.06"/>
    </edge>
    <edge id=":1161_w1" function="walkingarea">
        <lane id=":1161_w1_0" index="0" allow="pedestrian" speed="2.78" length="12.96" width="4.00" shape="200.22,483.84 201.88,482.71 191.87,465.28 190.08,466.17 192.02,470.06 193.46,472.93 194.71,475.26 196.06,477.54 197.80,480.24"/>
    </edge>
    <edge id=":1161_w2" function="walkingarea">
        <lane id=":1161_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.35" width="4.00" shape="184.36,469.03 182.57,469.93 181.52,472.18 181.98,474.13 183.27,473.69 184.20,473.09 184.77,472.33 184.99,471.40 184.85,470.30"/>
    </edge>
    <edge id=":1165_0" function="internal">
        <lane id=":1165_0_0" index="0" disallow="pedestrian" speed="5.38" length="5.37" shape="468.72,199.48 467.54,198.64 466.35,198.33 465.14,198.56 463.91,199.34"/>
        <lane id=":1165_0_1" index="1" disallow="pedestrian" speed="7.13" length="10.14" shape="470.93,197.17 468.70,195.57 466.45,194.99 464.16,195.43 461.84,196.90"/>
    </edge>
    <edge id=":1165_2" function="internal">
        <lane id=":1165_2_0" index="0" disallow="pedestrian" speed="8.52" length="14.91" shape="459.78,194.45 463.18,192.30 466.54,191.65 469.86,192.50 473.14,194.85"/>
    </edge>
    <edge id=":1165_c0" function="crossing" crossingEdges="1687 -1687">
        <lane id=":1165_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="472.79,192.31 466.17,199.26" outlineShape="474.24,193.69 467.61,200.64 464.94,200.56 466.23,202.09 467.61,200.64 464.72,197.88 471.34,190.93 470.97,191.32 471.71,191.68"/>
    </edge>
    <edge id=":1165_w0" function="walkingarea">
        <lane id=":1165_w0_0" index="0" allow="pedestrian" speed="2.78" length="1.91" width="4.00" shape="464.94,200.56 466.23,202.09 467.61,200.64 467.18,200.29 466.74,200.08 466.30,200.00 465.85,200.05 465.40,200.24"/>
    </edge>
    <edge id=":1165_w1" function="walkingarea">
        <lane id=":1165_w1_0" index="0" allow="pedestrian" speed="2.78" length="11.26" width="4.00" shape="474.24,193.69 475.62,192.24 472.66,189.89 469.67,188.44 466.66,187.89 463.61,188.26 460.55,189.53 457.45,191.70 458.74,193.23 461.38,191.37 464.00,190.29 466.59,189.98 469.17,190.44 471.71,191.68"/>
    </edge>
    <edge id=":1219_0" function="internal">
        <lane id=":1219_0_0" index="0" disallow="pedestrian" speed="7.00" length="9.64" shape="343.84,181.24 342.42,178.58 340.76,176.85 338.85,176.07 336.69,176.23"/>
    </edge>
    <edge id=":1219_1" function="internal">
        <lane id=":1219_1_0" index="0" disallow="pedestrian" speed="11.69" length="12.91" shape="343.84,181.24 342.48,177.38 341.77,174.01 341.71,171.12 342.32,168.71"/>
    </edge>
    <edge id=":1219_2" function="internal">
        <lane id=":1219_2_0" index="0" disallow="pedestrian" speed="9.87" length="4.71" shape="348.19,171.25 347.15,174.02 346.73,175.72"/>
    </edge>
    <edge id=":1219_3" function="internal">
        <lane id=":1219_3_0" index="0" disallow="pedestrian" speed="9.99" length="10.95" shape="345.26,169.98 344.01,172.02 342.17,173.75 339.73,175.15 336.69,176.23"/>
    </edge>
    <edge id=":1219_6" function="internal">
        <lane id=":1219_6_0" index="0" disallow="pedestrian" speed="9.87" length="4.36" shape="346.73,175.72 346.56,176.41 346.45,178.41 346.80,180.02"/>
    </edge>
    <edge id=":1219_4" function="internal">
        <lane id=":1219_4_0" index="0" disallow="pedestrian" speed="8.66" length="8.10" shape="335.84,173.15 338.19,172.33 340.05,171.32 341.43,170.12 342.32,168.71"/>
    </edge>
    <edge id=":1219_5" function="internal">
        <lane id=":1219_5_0" index="0" disallow="pedestrian" speed="8.42" length="14.34" shape="335.84,173.15 339.26,172.82 342.22,173.86 344.74,176.26 346.80,180.02"/>
    </edge>
    <edge id=":1219_c0" function="crossing" crossingEdges="-1220 1220">
        <lane id=":1219_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="347.52,177.56 341.60,180.01" outlineShape="348.28,179.41 342.36,181.85 341.65,180.36 340.87,179.19 340.13,178.45 348.52,174.98 348.49,175.08 348.17,176.43 348.03,177.59 348.06,178.59"/>
    </edge>
    <edge id=":1219_c1" function="crossing" crossingEdges="1559 -1559">
        <lane id=":1219_c1_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="340.06,169.92 348.87,173.72" outlineShape="340.85,168.08 349.66,171.88 348.99,173.57 348.49,175.08 348.35,175.67 337.36,170.93 337.99,170.67 338.99,170.11 339.80,169.49 340.42,168.82"/>
    </edge>
    <edge id=":1219_c2" function="crossing" crossingEdges="1557 -1557">
        <lane id=":1219_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="339.05,177.24 337.34,171.07" outlineShape="337.12,177.78 335.41,171.61 336.80,171.17 337.99,170.67 338.99,170.11 339.12,170.01 339.27,170.54 340.98,176.71 340.87,179.19 340.03,178.35 339.12,177.84 338.15,177.64"/>
    </edge>
    <edge id=":1219_w0" function="walkingarea">
        <lane id=":1219_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.92" width="4.00" shape="337.12,177.78 337.66,179.70 340.52,182.62 342.36,181.85 341.65,180.36 340.87,179.19 340.03,178.35 339.12,177.84 338.15,177.64"/>
    </edge>
    <edge id=":1219_w1" function="walkingarea">
        <lane id=":1219_w1_0" index="0" allow="pedestrian" speed="2.78" length="4.48" width="4.00" shape="348.28,179.41 350.13,178.65 351.50,172.67 349.66,171.88 348.99,173.57 348.49,175.08 348.17,176.43 348.03,177.59 348.06,178.59"/>
    </edge>
    <edge id=":1219_w2" function="walkingarea">
        <lane id=":1219_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.71" width="4.00" shape="340.85,168.08 339.01,167.29 334.88,169.68 335.41,171.61 336.80,171.17 337.99,170.67 338.99,170.11 339.80,169.49 340.42,168.82"/>
    </edge>
    <edge id=":1453_0" function="internal">
        <lane id=":1453_0_0" index="0" disallow="pedestrian" speed="6.51" length="6.68" shape="111.72,509.51 111.00,506.77 109.44,505.19 107.83,504.91"/>
    </edge>
    <edge id=":1453_1" function="internal">
        <lane id=":1453_1_0" index="0" disallow="pedestrian" speed="13.89" length="20.82" shape="111.72,509.51 111.05,503.42 109.92,499.23 107.55,495.66 103.22,491.41"/>
    </edge>
    <edge id=":1453_2" function="internal">
        <lane id=":1453_2_0" index="0" disallow="pedestrian" speed="9.99" length="4.89" shape="111.72,509.51 111.81,504.62"/>
    </edge>
    <edge id=":1453_15" function="internal">
        <lane id=":1453_15_0" index="0" disallow="pedestrian" speed="6.51" length="4.13" shape="107.83,504.91 107.04,504.77 103.80,505.51"/>
    </edge>
    <edge id=":1453_16" function="internal">
        <lane id=":1453_16_0" index="0" disallow="pedestrian" speed="9.99" length="15.32" shape="111.81,504.62 111.84,503.50 113.40,498.86 116.41,495.58 120.87,493.66"/>
    </edge>
    <edge id=":1453_3" function="internal">
        <lane id=":1453_3_0" index="0" disallow="pedestrian" speed="7.50" length="6.93" shape="122.36,499.89 120.22,500.90 118.80,502.74 118.23,504.90"/>
    </edge>
    <edge id=":1453_4" function="internal">
        <lane id=":1453_4_0" index="0" disallow="pedestrian" speed="13.89" length="19.59" shape="122.36,499.89 116.76,501.25 112.96,502.31 109.22,503.56 103.80,505.51"/>
        <lane id=":1453_4_1" index="1" disallow="pedestrian" speed="13.89" length="19.59" shape="121.61,496.77 115.92,498.17 112.05,499.24 108.24,500.51 102.71,502.50"/>
    </edge>
    <edge id=":1453_6" function="internal">
        <lane id=":1453_6_0" index="0" disallow="pedestrian" speed="12.65" length="5.02" shape="121.61,496.77 116.78,497.32 116.62,497.30"/>
    </edge>
    <edge id=":1453_17" function="internal">
        <lane id=":1453_17_0" index="0" disallow="pedestrian" speed="7.50" length="4.05" shape="118.23,504.90 118.09,505.42 118.09,508.93"/>
    </edge>
    <edge id=":1453_18" function="internal">
        <lane id=":1453_18_0" index="0" disallow="pedestrian" speed="12.65" length="14.94" shape="116.62,497.30 112.10,496.61 107.58,494.64 103.22,491.41"/>
    </edge>
    <edge id=":1453_7" function="internal">
        <lane id=":1453_7_0" index="0" disallow="pedestrian" speed="11.15" length="11.37" shape="105.36,489.03 107.94,490.62 111.26,491.40 115.33,491.38 116.18,491.23"/>
    </edge>
    <edge id=":1453_8" function="internal">
        <lane id=":1453_8_0" index="0" disallow="pedestrian" speed="13.89" length="23.86" shape="105.36,489.03 110.33,493.31 114.11,497.08 116.70,501.80 118.09,508.93"/>
        <lane id=":1453_8_1" index="1" disallow="pedestrian" speed="13.89" length="23.86" shape="105.36,489.03 109.84,493.44 112.54,497.46 114.03,502.31 114.90,509.22"/>
    </edge>
    <edge id=":1453_10" function="internal">
        <lane id=":1453_10_0" index="0" disallow="pedestrian" speed="7.79" length="5.66" shape="105.36,489.03 108.92,493.22 108.95,493.38"/>
    </edge>
    <edge id=":1453_19" function="internal">
        <lane id=":1453_19_0" index="0" disallow="pedestrian" speed="11.15" length="4.01" shape="116.18,491.23 120.13,490.55"/>
    </edge>
    <edge id=":1453_20" function="internal">
        <lane id=":1453_20_0" index="0" disallow="pedestrian" speed="7.79" length="12.78" shape="108.95,493.38 109.66,496.87 107.59,499.96 102.71,502.50"/>
    </edge>
    <edge id=":1453_11" function="internal">
        <lane id=":1453_11_0" index="0" disallow="pedestrian" speed="6.18" length="6.85" shape="101.63,499.49 104.56,497.96 105.80,496.11 105.53,494.81"/>
    </edge>
    <edge id=":1453_12" function="internal">
        <lane id=":1453_12_0" index="0" disallow="pedestrian" speed="13.89" length="20.38" shape="101.63,499.49 107.09,497.00 110.66,494.64 114.34,492.48 120.13,490.55"/>
        <lane id=":1453_12_1" index="1" disallow="pedestrian" speed="13.89" length="20.38" shape="101.63,499.49 107.23,497.47 111.11,496.18 115.06,495.08 120.87,493.66"/>
    </edge>
    <edge id=":1453_14" function="internal">
        <lane id=":1453_14_0" index="0" disallow="pedestrian" speed="8.66" length="4.55" shape="101.63,499.49 106.10,498.64"/>
    </edge>
    <edge id=":1453_21" function="internal">
        <lane id=":1453_21_0" index="0" disallow="pedestrian" speed="6.18" length="4.21" shape="105.53,494.81 105.35,493.92 103.22,491.41"/>
    </edge>
    <edge id=":1453_22" function="internal">
        <lane id=":1453_22_0" index="0" disallow="pedestrian" speed="8.66" length="15.55" shape="106.10,498.64 106.96,498.47 110.95,499.76 113.60,503.34 114.90,509.22"/>
    </edge>
    <edge id=":1453_c0" function="crossing" crossingEdges="1589 -1589">
        <lane id=":1453_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="119.50,506.80 109.94,507.66" outlineShape="119.68,508.79 110.12,509.65 109.85,508.31 109.30,507.33 108.47,506.71 107.62,506.50 109.76,505.67 119.33,504.81 119.86,504.76 119.76,505.09 119.61,506.79"/>
    </edge>
    <edge id=":1453_c1" function="crossing" crossingEdges="-1454 1454">
        <lane id=":1453_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="117.81,489.46 120.78,501.91" outlineShape="119.75,488.99 122.73,501.44 121.64,501.89 120.78,502.64 120.15,503.71 119.76,505.09 119.69,505.92 115.81,489.69 116.74,489.59"/>
    </edge>
    <edge id=":1453_c2" function="crossing" crossingEdges="1595 -1595">
        <lane id=":1453_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="103.63,493.93 107.91,489.18" outlineShape="102.15,492.60 106.49,487.77 107.85,488.82 109.60,489.49 110.23,489.60 109.40,490.52 105.12,495.27 103.44,496.58 103.87,495.73 103.79,494.78 103.22,493.74"/>
    </edge>
    <edge id=":1453_c3" function="crossing" crossingEdges="1679 -1679">
        <lane id=":1453_c3_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="106.22,506.33 102.97,497.30" outlineShape="104.34,507.01 101.09,497.98 102.51,497.33 103.44,496.58 103.87,495.73 103.79,494.78 104.85,496.63 108.10,505.66 108.49,506.72 107.37,506.45 105.99,506.55"/>
    </edge>
    <edge id=":1453_w0" function="walkingarea">
        <lane id=":1453_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.83" width="4.00" shape="104.34,507.01 105.02,508.89 108.13,509.83 110.12,509.65 109.85,508.31 109.30,507.33 108.47,506.71 107.37,506.45 105.99,506.55"/>
    </edge>
    <edge id=":1453_w1" function="walkingarea">
        <lane id=":1453_w1_0" index="0" allow="pedestrian" speed="2.78" length="4.76" width="4.00" shape="119.68,508.79 121.68,508.61 123.19,503.39 122.73,501.44 121.64,501.89 120.78,502.64 120.15,503.71 119.76,505.09 119.61,506.79"/>
    </edge>
    <edge id=":1453_w2" function="walkingarea">
        <lane id=":1453_w2_0" index="0" allow="pedestrian" speed="2.78" length="8.24" width="4.00" shape="119.75,488.99 119.29,487.05 107.77,486.35 106.43,487.84 107.85,488.82 109.60,489.49 111.66,489.84 114.04,489.88 116.74,489.59"/>
    </edge>
    <edge id=":1453_w3" function="walkingarea">
        <lane id=":1453_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.36" width="4.00" shape="102.15,492.60 100.81,494.08 100.41,496.10 101.09,497.98 102.51,497.33 103.44,496.58 103.87,495.73 103.79,494.78 103.22,493.74"/>
    </edge>
    <edge id=":1558_0" function="internal">
        <lane id=":1558_0_0" index="0" disallow="pedestrian" speed="9.18" length="8.96" shape="399.63,61.41 397.59,62.01 395.55,63.78 393.52,66.72 393.27,67.22"/>
    </edge>
    <edge id=":1558_1" function="internal">
        <lane id=":1558_1_0" index="0" disallow="pedestrian" speed="13.89" length="15.66" shape="399.63,61.41 394.99,61.46 391.77,61.24 388.71,60.36 384.54,58.40"/>
    </edge>
    <edge id=":1558_7" function="internal">
        <lane id=":1558_7_0" index="0" disallow="pedestrian" speed="9.18" length="4.01" shape="393.27,67.22 391.50,70.82"/>
    </edge>
    <edge id=":1558_2" function="internal">
        <lane id=":1558_2_0" index="0" disallow="pedestrian" speed="13.89" length="13.34" shape="387.45,52.70 390.79,54.25 393.26,54.93 395.85,55.07 399.57,55.01"/>
        <lane id=":1558_2_1" index="1" disallow="pedestrian" speed="13.89" length="13.34" shape="385.99,55.55 389.75,57.30 392.51,58.09 395.42,58.27 399.60,58.21"/>
    </edge>
    <edge id=":1558_4" function="internal">
        <lane id=":1558_4_0" index="0" disallow="pedestrian" speed="8.64" length="3.14" shape="385.99,55.55 388.46,57.50"/>
    </edge>
    <edge id=":1558_8" function="internal">
        <lane id=":1558_8_0" index="0" disallow="pedestrian" speed="8.64" length="12.74" shape="388.46,57.50 388.80,57.77 390.16,60.85 390.08,64.77 388.56,69.55"/>
    </edge>
    <edge id=":1558_5" function="internal">
        <lane id=":1558_5_0" index="0" disallow="pedestrian" speed="6.45" length="8.41" shape="385.62,68.28 386.22,66.08 386.00,64.17 384.95,62.56 383.08,61.25"/>
    </edge>
    <edge id=":1558_6" function="internal">
        <lane id=":1558_6_0" index="0" disallow="pedestrian" speed="10.83" length="18.31" shape="385.62,68.28 388.11,63.91 391.27,60.77 395.10,58.87 399.60,58.21"/>
    </edge>
    <edge id=":1558_c0" function="crossing" crossingEdges="1698 -1698">
        <lane id=":1558_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="397.56,53.43 397.64,63.03" outlineShape="399.56,53.41 399.64,63.01 398.61,63.25 397.55,63.96 396.45,65.13 395.67,66.26 395.56,53.46 397.06,53.45"/>
    </edge>
    <edge id=":1558_c1" function="crossing" crossingEdges="1696 -1696">
        <lane id=":1558_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="384.14,63.58 389.96,52.18" outlineShape="382.36,62.67 388.17,51.27 390.41,52.35 391.84,52.90 391.74,53.09 385.92,64.49 384.53,66.23 384.59,65.62 384.42,64.74 383.99,63.96 383.30,63.27"/>
    </edge>
    <edge id=":1558_c2" function="crossing" crossingEdges="-1559 1559">
        <lane id=":1558_c2_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="393.76,69.61 384.94,65.81" outlineShape="392.97,71.45 384.15,67.65 384.06,67.61 384.15,67.65 384.50,66.59 384.59,65.62 384.42,64.74 383.99,63.96 383.56,63.52 385.73,63.98 394.55,67.78 394.72,67.85 394.16,68.88"/>
    </edge>
    <edge id=":1558_w0" function="walkingarea">
        <lane id=":1558_w0_0" index="0" allow="pedestrian" speed="2.78" length="6.59" width="4.00" shape="392.97,71.45 394.80,72.24 399.66,65.01 399.64,63.01 398.61,63.25 397.55,63.96 396.45,65.13 395.32,66.77 394.16,68.88"/>
    </edge>
    <edge id=":1558_w1" function="walkingarea">
        <lane id=":1558_w1_0" index="0" allow="pedestrian" speed="2.78" length="7.05" width="4.00" shape="399.56,53.41 399.54,51.41 389.08,49.49 388.17,51.27 390.41,52.35 392.13,53.01 393.63,53.35 395.18,53.47 397.06,53.45"/>
    </edge>
    <edge id=":1558_w2" function="walkingarea">
        <lane id=":1558_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.05" width="4.00" shape="382.36,62.67 381.45,64.46 382.31,66.86 384.15,67.65 384.50,66.59 384.59,65.62 384.42,64.74 383.99,63.96 383.30,63.27"/>
    </edge>
    <edge id=":1564_w0" function="walkingarea">
        <lane id=":1564_w0_0" index="0" allow="pedestrian" speed="2.78" length="11.60" width="2.00" shape="165.42,154.95 166.55,153.31 158.83,164.51 159.97,162.86"/>
    </edge>
    <edge id=":1588_w0" function="walkingarea">
        <lane id=":1588_w0_0" index="0" allow="pedestrian" speed="2.78" length="11.60" width="2.00" shape="119.12,609.61 117.13,609.79 130.68,608.57 128.68,608.75"/>
    </edge>
    <edge id=":1594_w0" function="walkingarea">
        <lane id=":1594_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.40" width="2.00" shape="49.67,436.74 51.01,435.26 44.05,442.98 45.39,441.50"/>
    </edge>
    <edge id=":1678_w0" function="walkingarea">
        <lane id=":1678_w0_0" index="0" allow="pedestrian" speed="2.78" length="11.60" width="2.00" shape="15.24,528.89 14.56,527.01 19.17,539.80 18.49,537.92"/>
    </edge>
    <edge id=":1686_w0" function="walkingarea">
        <lane id=":1686_w0_0" index="0" allow="pedestrian" speed="2.78" length="11.60" width="2.00" shape="513.35,244.25 511.97,245.70 521.36,235.86 519.98,237.30"/>
    </edge>
    <edge id=":1695_w0" function="walkingarea">
        <lane id=":1695_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.80" width="2.00" shape="276.52,-5.70 277.43,-7.48 269.79,7.48 270.70,5.70"/>
    </edge>
    <edge id=":1697_w0" function="walkingarea">
        <lane id=":1697_w0_0" index="0" allow="pedestrian" speed="2.78" length="11.60" width="2.00" shape="496.60,62.13 496.62,64.13 496.49,50.53 496.51,52.53"/>
    </edge>
    <edge id=":175_0" function="internal">
        <lane id=":175_0_0" index="0" disallow="pedestrian" speed="13.89" length="11.97" shape="703.02,433.22 700.55,430.95 698.08,430.42 695.34,430.16 692.06,428.70"/>
        <lane id=":175_0_1" index="1" disallow="pedestrian" speed="13.89" length="11.97" shape="703.02,433.22 700.85,430.58 698.98,429.12 696.85,427.93 693.89,426.08"/>
    </edge>
    <edge id=":175_2" function="internal">
        <lane id=":175_2_0" index="0" disallow="pedestrian" speed="11.54" length="1.90" shape="703.02,433.22 702.53,431.38"/>
    </edge>
    <edge id=":175_8" function="internal">
        <lane id=":175_8_0" index="0" disallow="pedestrian" speed="11.54" length="13.52" shape="702.53,431.38 702.74,428.27 703.66,423.87 705.29,418.20"/>
    </edge>
    <edge id=":175_3" function="internal">
        <lane id=":175_3_0" index="0" disallow="pedestrian" speed="9.68" length="10.68" shape="708.35,419.15 707.48,422.53 707.18,425.39 707.43,427.72 708.24,429.53"/>
    </edge>
    <edge id=":175_4" function="internal">
        <lane id=":175_4_0" index="0" disallow="pedestrian" speed="8.48" length="19.83" shape="708.35,419.15 705.80,424.82 702.54,427.86 698.57,428.28 693.89,426.08"/>
    </edge>
    <edge id=":175_5" function="internal">
        <lane id=":175_5_0" index="0" disallow="pedestrian" speed="6.25" length="5.89" shape="697.56,420.83 700.17,422.15 702.32,422.15 702.96,421.66"/>
    </edge>
    <edge id=":175_6" function="internal">
        <lane id=":175_6_0" index="0" disallow="pedestrian" speed="13.89" length="13.37" shape="697.56,420.83 701.05,423.06 703.53,424.55 705.69,426.35 708.24,429.53"/>
        <lane id=":175_6_1" index="1" disallow="pedestrian" speed="13.89" length="13.37" shape="695.73,423.45 698.95,425.50 701.26,426.83 703.27,428.46 705.63,431.37"/>
    </edge>
    <edge id=":175_9" function="internal">
        <lane id=":175_9_0" index="0" disallow="pedestrian" speed="6.25" length="4.27" shape="702.96,421.66 704.03,420.83 705.29,418.20"/>
    </edge>
    <edge id=":175_c0" function="crossing" crossingEdges="187 -187">
        <lane id=":175_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="708.40,426.97 700.56,432.51" outlineShape="709.55,428.60 701.71,434.15 700.12,432.46 698.55,431.74 698.24,431.70 708.86,424.19 708.77,425.14 708.82,426.52 709.08,427.67"/>
    </edge>
    <edge id=":175_c1" function="crossing" crossingEdges="183 -183">
        <lane id=":175_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="703.17,419.62 709.27,421.54" outlineShape="703.77,417.72 709.87,419.63 709.29,421.70 708.93,423.53 708.67,423.45 702.57,421.53 700.77,420.52 701.74,420.42 702.55,419.92 703.23,419.02"/>
    </edge>
    <edge id=":175_c2" function="crossing" crossingEdges="-176 176">
        <lane id=":175_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="692.78,431.16 700.11,420.66" outlineShape="691.15,430.01 698.47,419.52 699.70,420.22 700.79,420.52 701.74,420.42 702.55,419.92 701.75,421.81 694.42,432.30 695.01,431.46 693.32,431.13"/>
    </edge>
    <edge id=":175_w0" function="walkingarea">
        <lane id=":175_w0_0" index="0" allow="pedestrian" speed="2.78" length="7.06" width="4.00" shape="691.15,430.01 690.00,431.65 700.08,435.30 701.71,434.15 700.12,432.46 698.55,431.74 696.95,431.56 695.22,431.50 693.32,431.13"/>
    </edge>
    <edge id=":175_w1" function="walkingarea">
        <lane id=":175_w1_0" index="0" allow="pedestrian" speed="2.78" length="5.35" width="4.00" shape="709.55,428.60 711.18,427.45 711.78,420.23 709.87,419.63 709.29,421.70 708.93,423.53 708.77,425.14 708.82,426.52 709.08,427.67"/>
    </edge>
    <edge id=":175_w2" function="walkingarea">
        <lane id=":175_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.35" width="4.00" shape="703.77,417.72 701.86,417.12 699.62,417.88 698.47,419.52 699.70,420.22 700.79,420.52 701.74,420.42 702.55,419.92 703.23,419.02"/>
    </edge>
    <edge id=":182_0" function="internal">
        <lane id=":182_0_0" index="0" disallow="pedestrian" speed="6.18" length="6.67" shape="738.95,345.04 736.34,343.14 734.15,342.85 733.16,343.57"/>
    </edge>
    <edge id=":182_1" function="internal">
        <lane id=":182_1_0" index="0" disallow="pedestrian" speed="9.48" length="16.67" shape="741.17,342.73 737.42,338.07 735.98,333.51 736.86,329.04 737.66,327.95"/>
    </edge>
    <edge id=":182_6" function="internal">
        <lane id=":182_6_0" index="0" disallow="pedestrian" speed="6.18" length="4.22" shape="733.16,343.57 732.36,344.16 730.99,347.08"/>
    </edge>
    <edge id=":182_7" function="internal">
        <lane id=":182_7_0" index="0" disallow="pedestrian" speed="9.48" length="4.05" shape="737.66,327.95 740.05,324.68"/>
    </edge>
    <edge id=":182_2" function="internal">
        <lane id=":182_2_0" index="0" disallow="pedestrian" speed="6.82" length="6.10" shape="744.56,329.23 743.11,331.28 742.80,333.45 743.27,334.76"/>
    </edge>
    <edge id=":182_3" function="internal">
        <lane id=":182_3_0" index="0" disallow="pedestrian" speed="13.89" length="23.47" shape="742.30,326.95 737.50,332.19 734.69,336.49 732.86,341.05 730.99,347.08"/>
    </edge>
    <edge id=":182_8" function="internal">
        <lane id=":182_8_0" index="0" disallow="pedestrian" speed="6.82" length="4.13" shape="743.27,334.76 743.63,335.73 745.60,338.11"/>
    </edge>
    <edge id=":182_4" function="internal">
        <lane id=":182_4_0" index="0" disallow="pedestrian" speed="13.89" length="24.94" shape="727.93,346.12 730.09,339.74 732.45,334.46 735.58,329.66 740.05,324.68"/>
    </edge>
    <edge id=":182_5" function="internal">
        <lane id=":182_5_0" index="0" disallow="pedestrian" speed="8.48" length="5.87" shape="727.93,346.12 730.34,340.77"/>
    </edge>
    <edge id=":182_9" function="internal">
        <lane id=":182_9_0" index="0" disallow="pedestrian" speed="8.48" length="15.85" shape="730.34,340.77 730.76,339.85 734.27,336.81 738.48,337.00 743.38,340.42"/>
    </edge>
    <edge id=":182_c0" function="crossing" crossingEdges="217 -217">
        <lane id=":182_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="745.26,335.57 736.40,344.81" outlineShape="746.78,336.88 737.78,346.27 736.65,345.23 735.58,344.74 734.63,344.73 733.80,345.19 734.96,343.42 743.82,334.19 744.51,333.47 744.86,334.56 745.60,335.73"/>
    </edge>
    <edge id=":182_c1" function="crossing" crossingEdges="372 -372">
        <lane id=":182_c1_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="737.51,324.95 744.26,331.77" outlineShape="738.93,323.54 745.75,330.43 745.82,330.50 745.68,330.36 744.91,331.34 744.52,332.36 744.50,333.44 744.81,334.42 742.84,333.18 736.08,326.36"/>
    </edge>
    <edge id=":182_c2" function="crossing" crossingEdges="-183 183">
        <lane id=":182_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="733.11,345.65 727.01,343.73" outlineShape="732.51,347.56 726.41,345.64 725.77,341.25 724.50,345.04 726.41,345.64 727.60,341.83 733.71,343.74 735.58,344.74 734.63,344.73 733.80,345.19 733.09,346.14"/>
    </edge>
    <edge id=":182_w0" function="walkingarea">
        <lane id=":182_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.36" width="4.00" shape="732.51,347.56 734.42,348.16 736.46,347.64 737.85,346.19 736.65,345.23 735.58,344.74 734.63,344.73 733.80,345.19 733.09,346.14"/>
    </edge>
    <edge id=":182_w1" function="walkingarea">
        <lane id=":182_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.96" width="4.00" shape="746.71,336.96 748.09,335.51 747.09,331.78 745.68,330.36 744.91,331.34 744.52,332.36 744.50,333.44 744.86,334.56 745.60,335.73"/>
    </edge>
    <edge id=":182_w2" function="walkingarea">
        <lane id=":182_w2_0" index="0" allow="pedestrian" speed="2.78" length="16.55" width="4.00" shape="738.93,323.54 737.52,322.12 734.30,325.60 731.65,329.08 729.47,332.65 727.63,336.43 726.01,340.52 724.50,345.04 726.41,345.64 728.03,340.42 729.34,336.52 730.71,333.40 732.52,330.55 735.13,327.44"/>
    </edge>
    <edge id=":186_0" function="internal">
        <lane id=":186_0_0" index="0" disallow="pedestrian" speed="6.19" length="6.47" shape="752.80,504.79 750.81,502.34 748.78,501.49 747.73,501.87"/>
    </edge>
    <edge id=":186_1" function="internal">
        <lane id=":186_1_0" index="0" disallow="pedestrian" speed="13.89" length="18.97" shape="752.80,504.79 742.43,488.91"/>
    </edge>
    <edge id=":186_2" function="internal">
        <lane id=":186_2_0" index="0" disallow="pedestrian" speed="10.28" length="5.92" shape="752.80,504.79 750.79,500.01 750.77,499.27"/>
    </edge>
    <edge id=":186_12" function="internal">
        <lane id=":186_12_0" index="0" disallow="pedestrian" speed="6.19" length="4.24" shape="747.73,501.87 746.71,502.23 744.59,504.56"/>
    </edge>
    <edge id=":186_13" function="internal">
        <lane id=":186_13_0" index="0" disallow="pedestrian" speed="10.28" length="14.38" shape="750.77,499.27 750.66,495.37 752.40,490.88 756.02,486.53"/>
    </edge>
    <edge id=":186_3" function="internal">
        <lane id=":186_3_0" index="0" disallow="pedestrian" speed="9.15" length="11.88" shape="758.21,488.87 755.34,492.30 753.93,495.82 754.00,499.43"/>
    </edge>
    <edge id=":186_4" function="internal">
        <lane id=":186_4_0" index="0" disallow="pedestrian" speed="13.89" length="20.86" shape="758.21,488.87 753.80,493.04 750.78,496.18 748.07,499.59 744.59,504.56"/>
    </edge>
    <edge id=":186_5" function="internal">
        <lane id=":186_5_0" index="0" disallow="pedestrian" speed="8.66" length="6.64" shape="758.21,488.87 753.66,492.21 752.71,492.47"/>
    </edge>
    <edge id=":186_14" function="internal">
        <lane id=":186_14_0" index="0" disallow="pedestrian" speed="9.15" length="4.01" shape="754.00,499.43 755.54,503.12"/>
    </edge>
    <edge id=":186_15" function="internal">
        <lane id=":186_15_0" index="0" disallow="pedestrian" speed="8.66" length="11.93" shape="752.71,492.47 749.51,493.34 745.77,492.24 742.43,488.91"/>
    </edge>
    <edge id=":186_6" function="internal">
        <lane id=":186_6_0" index="0" disallow="pedestrian" speed="6.51" length="5.64" shape="747.65,485.21 749.64,487.36 751.69,488.30 752.14,488.24"/>
    </edge>
    <edge id=":186_7" function="internal">
        <lane id=":186_7_0" index="0" disallow="pedestrian" speed="13.89" length="19.66" shape="747.65,485.21 750.55,490.21 751.81,494.03 752.96,497.92 755.54,503.12"/>
    </edge>
    <edge id=":186_8" function="internal">
        <lane id=":186_8_0" index="0" disallow="pedestrian" speed="10.60" length="5.14" shape="745.04,487.06 747.21,491.26 747.27,491.68"/>
    </edge>
    <edge id=":186_16" function="internal">
        <lane id=":186_16_0" index="0" disallow="pedestrian" speed="6.51" length="4.35" shape="752.14,488.24 753.82,488.02 756.02,486.53"/>
    </edge>
    <edge id=":186_17" function="internal">
        <lane id=":186_17_0" index="0" disallow="pedestrian" speed="10.60" length="13.61" shape="747.27,491.68 747.86,495.58 746.98,500.01 744.59,504.56"/>
    </edge>
    <edge id=":186_9" function="internal">
        <lane id=":186_9_0" index="0" disallow="pedestrian" speed="8.93" length="8.42" shape="739.31,500.94 741.65,497.06 742.95,493.76 742.98,493.42"/>
    </edge>
    <edge id=":186_10" function="internal">
        <lane id=":186_10_0" index="0" disallow="pedestrian" speed="13.89" length="22.23" shape="739.31,500.94 743.52,495.81 747.27,492.89 751.21,490.39 756.02,486.53"/>
    </edge>
    <edge id=":186_11" function="internal">
        <lane id=":186_11_0" index="0" disallow="pedestrian" speed="7.78" length="5.21" shape="741.95,502.75 745.45,498.90"/>
    </edge>
    <edge id=":186_18" function="internal">
        <lane id=":186_18_0" index="0" disallow="pedestrian" speed="8.93" length="4.66" shape="742.98,493.42 743.21,491.04 742.43,488.91"/>
    </edge>
    <edge id=":186_19" function="internal">
        <lane id=":186_19_0" index="0" disallow="pedestrian" speed="7.78" length="12.50" shape="745.45,498.90 748.89,497.67 752.25,499.08 755.54,503.12"/>
    </edge>
    <edge id=":186_c0" function="crossing" crossingEdges="211 -211">
        <lane id=":186_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="755.87,500.58 750.40,503.91" outlineShape="756.91,502.29 751.43,505.62 750.55,504.40 749.64,503.66 748.73,503.40 747.80,503.61 749.36,502.20 754.83,498.88 755.53,498.45 755.90,500.18"/>
    </edge>
    <edge id=":186_c1" function="crossing" crossingEdges="199 -199">
        <lane id=":186_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="753.47,486.73 757.85,491.40" outlineShape="754.93,485.37 759.31,490.03 757.50,492.01 756.77,493.18 756.39,492.77 752.01,488.10 750.88,486.19 751.87,486.57 752.87,486.55 753.89,486.15"/>
    </edge>
    <edge id=":186_c2" function="crossing" crossingEdges="-187 187">
        <lane id=":186_c2_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="742.28,491.47 750.11,485.92" outlineShape="741.12,489.84 748.96,484.29 749.91,485.43 750.88,486.19 751.87,486.57 752.68,486.55 740.87,494.91 741.32,493.77 741.64,492.20 741.58,490.89"/>
    </edge>
    <edge id=":186_c3" function="crossing" crossingEdges="201 -201">
        <lane id=":186_c3_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="747.04,503.81 739.12,498.39" outlineShape="745.91,505.46 737.99,500.04 737.90,499.98 737.99,500.04 739.49,497.69 740.06,496.61 740.25,496.74 748.17,502.16 749.64,503.66 748.73,503.40 747.80,503.61 746.86,504.30"/>
    </edge>
    <edge id=":186_w0" function="walkingarea">
        <lane id=":186_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.36" width="4.00" shape="745.91,505.46 747.56,506.60 749.73,506.65 751.43,505.62 750.55,504.40 749.64,503.66 748.73,503.40 747.80,503.61 746.86,504.30"/>
    </edge>
    <edge id=":186_w1" function="walkingarea">
        <lane id=":186_w1_0" index="0" allow="pedestrian" speed="2.78" length="7.69" width="4.00" shape="756.91,502.29 758.61,501.26 760.68,491.49 759.31,490.03 757.50,492.01 756.25,494.01 755.57,496.04 755.45,498.10 755.90,500.18"/>
    </edge>
    <edge id=":186_w2" function="walkingarea">
        <lane id=":186_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.60" width="4.00" shape="754.93,485.37 753.56,483.91 750.59,483.13 748.96,484.29 749.91,485.43 750.88,486.19 751.87,486.57 752.87,486.55 753.89,486.15"/>
    </edge>
    <edge id=":186_w3" function="walkingarea">
        <lane id=":186_w3_0" index="0" allow="pedestrian" speed="2.78" length="6.54" width="4.00" shape="741.12,489.84 739.49,490.99 736.34,498.91 737.99,500.04 739.49,497.69 740.60,495.60 741.32,493.77 741.64,492.20 741.58,490.89"/>
    </edge>
    <edge id=":198_0" function="internal">
        <lane id=":198_0_0" index="0" disallow="pedestrian" speed="13.89" length="22.19" shape="834.49,414.30 830.79,419.37 827.77,423.12 824.48,426.63 819.95,430.98"/>
    </edge>
    <edge id=":198_1" function="internal">
        <lane id=":198_1_0" index="0" disallow="pedestrian" speed="8.56" length="18.16" shape="834.49,414.30 830.70,418.51 826.92,420.49 823.17,420.25 819.44,417.80"/>
    </edge>
    <edge id=":198_2" function="internal">
        <lane id=":198_2_0" index="0" disallow="pedestrian" speed="6.36" length="5.24" shape="823.87,413.18 826.03,414.73 828.09,415.12 828.53,414.95"/>
    </edge>
    <edge id=":198_3" function="internal">
        <lane id=":198_3_0" index="0" disallow="pedestrian" speed="8.76" length="17.93" shape="821.65,415.49 824.29,419.09 824.89,422.87 823.44,426.84 819.95,430.98"/>
    </edge>
    <edge id=":198_6" function="internal">
        <lane id=":198_6_0" index="0" disallow="pedestrian" speed="6.36" length="4.29" shape="828.53,414.95 830.05,414.36 831.89,412.44"/>
    </edge>
    <edge id=":198_4" function="internal">
        <lane id=":198_4_0" index="0" disallow="pedestrian" speed="6.65" length="9.86" shape="817.76,428.64 819.31,426.62 819.74,424.53 819.04,422.35 817.22,420.11"/>
    </edge>
    <edge id=":198_5" function="internal">
        <lane id=":198_5_0" index="0" disallow="pedestrian" speed="13.89" length="21.56" shape="817.76,428.64 822.23,424.37 825.38,421.02 828.25,417.44 831.89,412.44"/>
    </edge>
    <edge id=":198_c0" function="crossing" crossingEdges="220 -220">
        <lane id=":198_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="829.43,413.13 834.63,416.86" outlineShape="830.59,411.50 835.79,415.23 835.07,419.63 837.42,416.40 835.79,415.23 833.46,418.48 828.26,414.76 826.81,413.21 826.98,413.29 827.93,413.38 828.85,413.12 829.74,412.49"/>
    </edge>
    <edge id=":198_c1" function="crossing" crossingEdges="-217 217">
        <lane id=":198_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="817.56,422.65 826.42,413.41" outlineShape="816.04,421.33 825.04,411.95 825.99,412.84 826.98,413.29 827.93,413.38 828.85,413.12 829.00,413.01 827.86,414.79 819.00,424.03 817.97,425.10 818.03,424.52 817.75,423.46 817.11,422.38"/>
    </edge>
    <edge id=":198_c2" function="crossing" crossingEdges="-199 199">
        <lane id=":198_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="822.50,430.78 818.12,426.11" outlineShape="821.04,432.14 816.66,427.48 817.48,426.52 817.94,425.54 818.03,424.52 817.75,423.46 819.58,424.74 823.96,429.41"/>
    </edge>
    <edge id=":198_w0" function="walkingarea">
        <lane id=":198_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.45" width="4.00" shape="821.04,432.14 822.41,433.60 825.65,430.52 828.25,427.91 830.47,425.48 832.56,422.95 834.79,420.02 837.42,416.40 835.79,415.23 833.00,419.12 830.88,421.96 829.04,424.23 827.05,426.38 824.52,428.86"/>
    </edge>
    <edge id=":198_w1" function="walkingarea">
        <lane id=":198_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.33" width="4.00" shape="830.59,411.50 828.97,410.34 826.36,410.58 824.97,412.02 825.99,412.84 826.98,413.29 827.93,413.38 828.85,413.12 829.74,412.49"/>
    </edge>
    <edge id=":198_w2" function="walkingarea">
        <lane id=":198_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.68" width="4.00" shape="816.11,421.26 814.73,422.70 815.30,426.02 816.66,427.48 817.48,426.52 817.94,425.54 818.03,424.52 817.75,423.46 817.11,422.38"/>
    </edge>
    <edge id=":2_0" function="internal">
        <lane id=":2_0_0" index="0" disallow="pedestrian" speed="6.79" length="6.91" shape="633.72,387.96 632.12,387.11 630.51,386.80 628.88,387.04 627.24,387.81"/>
        <lane id=":2_0_1" index="1" disallow="pedestrian" speed="8.30" length="10.69" shape="635.56,385.33 633.08,384.02 630.58,383.55 628.06,383.91 625.53,385.11"/>
    </edge>
    <edge id=":2_2" function="internal">
        <lane id=":2_2_0" index="0" disallow="pedestrian" speed="10.18" length="16.47" shape="623.81,382.40 628.46,379.93 632.58,378.71 636.16,378.77 639.22,380.08"/>
        <lane id=":2_2_1" index="1" disallow="pedestrian" speed="9.57" length="14.47" shape="623.81,382.40 627.25,380.79 630.65,380.30 634.03,380.94 637.39,382.71"/>
    </edge>
    <edge id=":2_c0" function="crossing" crossingEdges="176 -176">
        <lane id=":2_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="638.50,377.63 631.17,388.12" outlineShape="640.14,378.77 632.81,389.27 632.03,388.81 631.25,388.53 630.47,388.43 629.68,388.50 628.89,388.74 628.55,388.92 629.53,386.98 636.86,376.48 636.33,377.24 637.87,377.58"/>
    </edge>
    <edge id=":2_w0" function="walkingarea">
        <lane id=":2_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.00" width="4.00" shape="628.10,389.16 629.17,390.85 631.66,390.91 632.81,389.27 632.03,388.81 631.25,388.53 630.47,388.43 629.68,388.50 628.89,388.74"/>
    </edge>
    <edge id=":2_w1" function="walkingarea">
        <lane id=":2_w1_0" index="0" allow="pedestrian" speed="2.78" length="12.31" width="4.00" shape="640.14,378.77 641.28,377.13 638.65,375.73 635.77,375.04 632.66,375.05 629.31,375.78 625.72,377.22 621.89,379.36 622.96,381.05 626.41,379.10 629.63,377.78 632.61,377.09 635.36,377.02 637.87,377.58"/>
    </edge>
    <edge id=":200_w0" function="walkingarea">
        <lane id=":200_w0_0" index="0" allow="pedestrian" speed="2.78" length="11.60" width="2.00" shape="696.79,560.18 695.14,559.05 706.36,566.74 704.71,565.61"/>
    </edge>
    <edge id=":210_0" function="internal">
        <lane id=":210_0_0" index="0" disallow="pedestrian" speed="13.89" length="12.56" shape="808.24,592.65 804.75,592.24 802.33,592.40 799.92,592.95 796.45,593.76"/>
        <lane id=":210_0_1" index="1" disallow="pedestrian" speed="13.89" length="12.56" shape="808.77,589.49 804.94,589.03 802.28,589.17 799.63,589.75 795.82,590.62"/>
    </edge>
    <edge id=":210_2" function="internal">
        <lane id=":210_2_0" index="0" disallow="pedestrian" speed="11.71" length="2.87" shape="808.77,589.49 806.24,588.58 806.10,588.48"/>
    </edge>
    <edge id=":210_7" function="internal">
        <lane id=":210_7_0" index="0" disallow="pedestrian" speed="11.71" length="11.52" shape="806.10,588.48 803.68,586.69 801.09,583.83 798.47,579.98"/>
    </edge>
    <edge id=":210_3" function="internal">
        <lane id=":210_3_0" index="0" disallow="pedestrian" speed="10.58" length="11.66" shape="801.21,578.32 803.40,581.60 805.48,584.03 807.45,585.61 809.30,586.34"/>
    </edge>
    <edge id=":210_4" function="internal">
        <lane id=":210_4_0" index="0" disallow="pedestrian" speed="7.79" length="16.95" shape="801.21,578.32 803.14,582.83 802.89,586.39 800.45,588.99 795.82,590.62"/>
    </edge>
    <edge id=":210_5" function="internal">
        <lane id=":210_5_0" index="0" disallow="pedestrian" speed="6.23" length="6.08" shape="795.19,587.49 798.01,586.49 799.50,584.90 799.56,584.00"/>
    </edge>
    <edge id=":210_6" function="internal">
        <lane id=":210_6_0" index="0" disallow="pedestrian" speed="13.89" length="14.32" shape="795.19,587.49 799.34,586.55 802.23,585.95 805.13,585.82 809.30,586.34"/>
    </edge>
    <edge id=":210_8" function="internal">
        <lane id=":210_8_0" index="0" disallow="pedestrian" speed="6.23" length="4.26" shape="799.56,584.00 799.65,582.74 798.47,579.98"/>
    </edge>
    <edge id=":210_c0" function="crossing" crossingEdges="745 -745">
        <lane id=":210_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="807.60,584.43 806.00,593.90" outlineShape="809.57,584.76 807.98,594.23 807.96,594.33 807.98,594.23 805.60,593.91 803.98,593.85 805.95,582.20 806.38,582.70 807.51,583.74 808.58,584.42"/>
    </edge>
    <edge id=":210_c1" function="crossing" crossingEdges="-211 211">
        <lane id=":210_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="798.14,582.52 803.61,579.20" outlineShape="797.10,580.81 802.57,577.49 803.91,579.58 804.81,580.81 804.65,580.91 799.18,584.23 797.23,584.92 797.80,584.16 797.97,583.22 797.74,582.11"/>
    </edge>
    <edge id=":210_c2" function="crossing" crossingEdges="743 -743">
        <lane id=":210_c2_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="798.73,594.93 796.83,585.52" outlineShape="796.77,595.33 794.87,585.92 796.25,585.51 797.23,584.92 797.80,584.16 797.97,583.22 798.79,585.12 800.69,594.53 800.66,594.40 799.13,594.79"/>
    </edge>
    <edge id=":210_w0" function="walkingarea">
        <lane id=":210_w0_0" index="0" allow="pedestrian" speed="2.78" length="6.86" width="4.00" shape="796.77,595.33 797.17,597.29 807.64,596.20 807.98,594.23 805.60,593.91 803.83,593.85 802.36,594.01 800.89,594.34 799.13,594.79"/>
    </edge>
    <edge id=":210_w1" function="walkingarea">
        <lane id=":210_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.09" width="4.00" shape="809.57,584.76 809.90,582.79 804.28,576.45 802.57,577.49 803.91,579.58 805.18,581.31 806.38,582.70 807.51,583.74 808.58,584.42"/>
    </edge>
    <edge id=":210_w2" function="walkingarea">
        <lane id=":210_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.36" width="4.00" shape="797.10,580.81 795.39,581.85 794.47,583.96 794.87,585.92 796.25,585.51 797.23,584.92 797.80,584.16 797.97,583.22 797.74,582.11"/>
    </edge>
    <edge id=":219_0" function="internal">
        <lane id=":219_0_0" index="0" disallow="pedestrian" speed="7.63" length="10.05" shape="910.35,330.46 906.42,326.31 903.05,324.12 902.75,324.09"/>
    </edge>
    <edge id=":219_1" function="internal">
        <lane id=":219_1_0" index="0" disallow="pedestrian" speed="13.89" length="21.99" shape="910.35,330.46 906.44,325.57 903.42,321.89 900.10,318.52 895.30,314.54"/>
    </edge>
    <edge id=":219_7" function="internal">
        <lane id=":219_7_0" index="0" disallow="pedestrian" speed="7.63" length="5.33" shape="902.75,324.09 900.25,323.89 898.02,325.63"/>
    </edge>
    <edge id=":219_2" function="internal">
        <lane id=":219_2_0" index="0" disallow="pedestrian" speed="13.89" length="22.96" shape="897.26,312.00 902.39,315.58 906.50,318.15 910.50,321.25 915.30,326.40"/>
        <lane id=":219_2_1" index="1" disallow="pedestrian" speed="13.89" length="22.96" shape="897.26,312.00 902.02,315.92 905.32,319.23 908.48,323.04 912.83,328.43"/>
    </edge>
    <edge id=":219_4" function="internal">
        <lane id=":219_4_0" index="0" disallow="pedestrian" speed="8.42" length="4.02" shape="897.26,312.00 899.85,314.82 899.90,315.01"/>
    </edge>
    <edge id=":219_8" function="internal">
        <lane id=":219_8_0" index="0" disallow="pedestrian" speed="8.42" length="11.38" shape="899.90,315.01 900.83,318.03 900.23,321.63 898.02,325.63"/>
    </edge>
    <edge id=":219_5" function="internal">
        <lane id=":219_5_0" index="0" disallow="pedestrian" speed="7.02" length="10.38" shape="895.42,323.76 896.99,320.98 897.50,318.52 896.93,316.37 895.30,314.54"/>
    </edge>
    <edge id=":219_6" function="internal">
        <lane id=":219_6_0" index="0" disallow="pedestrian" speed="8.92" length="21.46" shape="895.42,323.76 898.88,320.74 902.93,320.52 907.58,323.08 912.83,328.43"/>
    </edge>
    <edge id=":219_c0" function="crossing" crossingEdges="232 -232">
        <lane id=":219_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="915.27,323.84 907.85,329.93" outlineShape="916.54,325.39 909.12,331.48 906.87,328.93 906.42,328.52 913.89,322.39"/>
    </edge>
    <edge id=":219_c1" function="crossing" crossingEdges="234 -234">
        <lane id=":219_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="895.91,317.03 899.82,311.96" outlineShape="894.32,315.80 898.24,310.74 901.48,313.09 901.40,313.19 897.49,318.25 895.66,319.73 895.83,318.76 895.68,317.65 895.18,316.66"/>
    </edge>
    <edge id=":219_c2" function="crossing" crossingEdges="-220 220">
        <lane id=":219_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="900.49,324.93 895.28,321.20" outlineShape="899.32,326.56 894.12,322.83 895.04,321.35 895.61,319.99 895.77,319.09 896.45,319.58 901.65,323.31 902.85,325.83 901.60,325.44 900.34,325.65"/>
    </edge>
    <edge id=":219_w0" function="walkingarea">
        <lane id=":219_w0_0" index="0" allow="pedestrian" speed="2.78" length="6.97" width="4.00" shape="899.32,326.56 900.95,327.72 907.57,332.75 909.12,331.48 906.87,328.93 904.87,327.08 903.11,325.92 901.60,325.44 900.34,325.65"/>
    </edge>
    <edge id=":219_w1" function="walkingarea">
        <lane id=":219_w1_0" index="0" allow="pedestrian" speed="2.78" length="15.13" width="4.00" shape="916.54,325.39 918.08,324.12 915.05,320.75 912.19,318.16 909.36,316.03 906.40,314.04 903.15,311.85 899.46,309.16 898.24,310.74 902.30,313.68 905.45,315.71 908.08,317.35 910.55,319.16 913.24,321.65"/>
    </edge>
    <edge id=":219_w2" function="walkingarea">
        <lane id=":219_w2_0" index="0" allow="pedestrian" speed="2.78" length="4.18" width="4.00" shape="894.32,315.80 893.10,317.38 892.49,321.67 894.12,322.83 895.04,321.35 895.61,319.99 895.83,318.76 895.68,317.65 895.18,316.66"/>
    </edge>
    <edge id=":225_0" function="internal">
        <lane id=":225_0_0" index="0" disallow="pedestrian" speed="11.28" length="11.38" shape="575.62,750.91 573.37,752.26 571.27,754.80 569.31,758.54 568.88,759.70"/>
    </edge>
    <edge id=":225_1" function="internal">
        <lane id=":225_1_0" index="0" disallow="pedestrian" speed="13.89" length="20.02" shape="575.62,750.91 569.96,752.71 566.03,753.76 562.02,754.45 556.13,755.22"/>
    </edge>
    <edge id=":225_2" function="internal">
        <lane id=":225_2_0" index="0" disallow="pedestrian" speed="9.65" length="4.97" shape="575.62,750.91 570.73,751.80"/>
    </edge>
    <edge id=":225_13" function="internal">
        <lane id=":225_13_0" index="0" disallow="pedestrian" speed="11.28" length="4.00" shape="568.88,759.70 567.49,763.46"/>
    </edge>
    <edge id=":225_14" function="internal">
        <lane id=":225_14_0" index="0" disallow="pedestrian" speed="9.65" length="13.43" shape="570.73,751.80 566.52,751.06 562.99,748.69 560.14,744.70"/>
    </edge>
    <edge id=":225_3" function="internal">
        <lane id=":225_3_0" index="0" disallow="pedestrian" speed="7.79" length="7.07" shape="565.81,741.73 567.87,745.00 570.03,747.11 570.20,747.19"/>
    </edge>
    <edge id=":225_4" function="internal">
        <lane id=":225_4_0" index="0" disallow="pedestrian" speed="13.89" length="18.35" shape="565.81,741.73 567.91,746.91 568.89,752.25 568.76,757.77 568.36,759.54"/>
        <lane id=":225_4_1" index="1" disallow="pedestrian" speed="13.89" length="15.83" shape="562.97,743.22 564.83,747.80 565.70,752.54 565.57,757.44 565.31,758.58"/>
    </edge>
    <edge id=":225_6" function="internal">
        <lane id=":225_6_0" index="0" disallow="pedestrian" speed="7.89" length="5.94" shape="562.97,743.22 564.60,747.89 564.43,748.87"/>
    </edge>
    <edge id=":225_15" function="internal">
        <lane id=":225_15_0" index="0" disallow="pedestrian" speed="7.79" length="4.61" shape="570.20,747.19 572.28,748.07 574.63,747.87"/>
    </edge>
    <edge id=":225_16" function="internal">
        <lane id=":225_16_0" index="0" disallow="pedestrian" speed="13.89" length="4.02" shape="568.36,759.54 567.49,763.46"/>
        <lane id=":225_16_1" index="1" disallow="pedestrian" speed="13.89" length="4.02" shape="565.31,758.58 564.44,762.50"/>
    </edge>
    <edge id=":225_17" function="internal">
        <lane id=":225_17_0" index="0" disallow="pedestrian" speed="7.89" length="11.56" shape="564.43,748.87 564.00,751.44 561.17,753.89 556.13,755.22"/>
    </edge>
    <edge id=":225_7" function="internal">
        <lane id=":225_7_0" index="0" disallow="pedestrian" speed="6.34" length="6.53" shape="555.73,752.04 558.91,751.22 560.70,749.72 560.87,748.84"/>
    </edge>
    <edge id=":225_8" function="internal">
        <lane id=":225_8_0" index="0" disallow="pedestrian" speed="13.89" length="19.41" shape="555.73,752.04 561.44,751.30 565.33,750.63 569.14,749.61 574.63,747.87"/>
    </edge>
    <edge id=":225_9" function="internal">
        <lane id=":225_9_0" index="0" disallow="pedestrian" speed="7.78" length="5.02" shape="555.73,752.04 560.74,752.11"/>
    </edge>
    <edge id=":225_18" function="internal">
        <lane id=":225_18_0" index="0" disallow="pedestrian" speed="6.34" length="4.32" shape="560.87,748.84 561.11,747.55 560.14,744.70"/>
    </edge>
    <edge id=":225_19" function="internal">
        <lane id=":225_19_0" index="0" disallow="pedestrian" speed="7.78" length="12.76" shape="560.74,752.11 560.96,752.11 564.16,753.87 565.32,757.33 564.44,762.50"/>
    </edge>
    <edge id=":225_10" function="internal">
        <lane id=":225_10_0" index="0" disallow="pedestrian" speed="6.19" length="6.50" shape="561.39,761.53 561.92,758.41 561.22,756.32 560.23,755.77"/>
    </edge>
    <edge id=":225_11" function="internal">
        <lane id=":225_11_0" index="0" disallow="pedestrian" speed="13.62" length="13.30" shape="561.39,761.53 562.38,757.10 562.50,752.82 561.75,748.69 561.65,748.43"/>
    </edge>
    <edge id=":225_12" function="internal">
        <lane id=":225_12_0" index="0" disallow="pedestrian" speed="12.74" length="3.74" shape="561.39,761.53 562.87,758.10"/>
    </edge>
    <edge id=":225_20" function="internal">
        <lane id=":225_20_0" index="0" disallow="pedestrian" speed="6.19" length="4.23" shape="560.23,755.77 559.29,755.26 556.13,755.22"/>
    </edge>
    <edge id=":225_21" function="internal">
        <lane id=":225_21_0" index="0" disallow="pedestrian" speed="13.62" length="4.02" shape="561.65,748.43 560.14,744.70"/>
    </edge>
    <edge id=":225_22" function="internal">
        <lane id=":225_22_0" index="0" disallow="pedestrian" speed="12.74" length="16.05" shape="562.87,758.10 563.45,756.77 566.35,752.90 570.07,749.94 574.63,747.87"/>
    </edge>
    <edge id=":225_c0" function="crossing" crossingEdges="240 -240">
        <lane id=":225_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="572.23,746.97 574.21,753.05" outlineShape="574.14,746.35 576.11,752.43 574.85,753.10 573.61,754.27 572.85,755.33 569.18,744.04 569.51,744.47 570.65,745.58 571.81,746.26 572.97,746.52"/>
    </edge>
    <edge id=":225_c1" function="crossing" crossingEdges="-226 226">
        <lane id=":225_c1_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="559.65,747.22 568.15,742.76" outlineShape="558.72,745.45 567.23,740.99 568.36,742.95 569.42,744.36 569.08,744.54 560.58,748.99 558.40,749.50 559.06,748.86 559.37,747.92 559.26,746.79"/>
    </edge>
    <edge id=":225_c2" function="crossing" crossingEdges="264 -264">
        <lane id=":225_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="558.31,756.56 557.51,750.21" outlineShape="556.33,756.81 555.53,750.46 555.51,750.36 557.13,750.13 558.31,749.60 559.06,748.86 559.28,748.21 559.50,749.96 560.29,756.31 560.16,758.41 559.75,757.55 558.98,756.99 557.83,756.75"/>
    </edge>
    <edge id=":225_c3" function="crossing" crossingEdges="242 -242">
        <lane id=":225_c3_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="569.62,762.03 560.47,759.14" outlineShape="569.02,763.94 559.86,761.05 560.19,759.58 560.16,758.41 559.75,757.55 558.98,756.99 561.07,757.24 570.22,760.13 570.37,760.17 570.12,760.77"/>
    </edge>
    <edge id=":225_w0" function="walkingarea">
        <lane id=":225_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.36" width="4.00" shape="569.02,763.94 570.93,764.54 576.73,754.34 576.11,752.43 574.85,753.10 573.61,754.27 572.41,755.94 571.25,758.11 570.12,760.77"/>
    </edge>
    <edge id=":225_w1" function="walkingarea">
        <lane id=":225_w1_0" index="0" allow="pedestrian" speed="2.78" length="5.29" width="4.00" shape="574.14,746.35 573.52,744.44 569.00,740.06 567.23,740.99 568.36,742.95 569.51,744.47 570.65,745.58 571.81,746.26 572.97,746.52"/>
    </edge>
    <edge id=":225_w2" function="walkingarea">
        <lane id=":225_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.60" width="4.00" shape="558.72,745.45 556.95,746.37 555.28,748.47 555.53,750.46 557.13,750.13 558.31,749.60 559.06,748.86 559.37,747.92 559.26,746.79"/>
    </edge>
    <edge id=":225_w3" function="walkingarea">
        <lane id=":225_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.36" width="4.00" shape="556.33,756.81 556.58,758.79 557.96,760.45 559.86,761.05 560.19,759.58 560.16,758.41 559.75,757.55 558.98,756.99 557.83,756.75"/>
    </edge>
    <edge id=":231_0" function="internal">
        <lane id=":231_0_0" index="0" disallow="pedestrian" speed="8.76" length="7.54" shape="995.67,421.72 991.59,421.77 988.41,422.37 988.21,422.47"/>
    </edge>
    <edge id=":231_1" function="internal">
        <lane id=":231_1_0" index="0" disallow="pedestrian" speed="13.89" length="20.70" shape="995.67,421.72 990.32,420.74 985.11,418.34 980.03,414.53 977.85,412.22"/>
    </edge>
    <edge id=":231_2" function="internal">
        <lane id=":231_2_0" index="0" disallow="pedestrian" speed="8.43" length="8.41" shape="995.67,421.72 990.64,420.49 988.62,417.97"/>
    </edge>
    <edge id=":231_13" function="internal">
        <lane id=":231_13_0" index="0" disallow="pedestrian" speed="8.76" length="4.56" shape="988.21,422.47 986.12,423.53 984.73,425.25"/>
    </edge>
    <edge id=":231_14" function="internal">
        <lane id=":231_14_0" index="0" disallow="pedestrian" speed="13.89" length="4.01" shape="977.85,412.22 975.10,409.31"/>
    </edge>
    <edge id=":231_15" function="internal">
        <lane id=":231_15_0" index="0" disallow="pedestrian" speed="8.43" length="12.73" shape="988.62,417.97 988.20,417.44 988.33,412.59 991.04,405.92"/>
    </edge>
    <edge id=":231_3" function="internal">
        <lane id=":231_3_0" index="0" disallow="pedestrian" speed="7.01" length="9.36" shape="993.87,407.41 991.87,412.13 991.53,415.55 991.95,416.23"/>
    </edge>
    <edge id=":231_4" function="internal">
        <lane id=":231_4_0" index="0" disallow="pedestrian" speed="13.89" length="20.04" shape="993.87,407.41 984.73,425.25"/>
    </edge>
    <edge id=":231_5" function="internal">
        <lane id=":231_5_0" index="0" disallow="pedestrian" speed="9.10" length="4.71" shape="993.87,407.41 991.11,411.24"/>
    </edge>
    <edge id=":231_16" function="internal">
        <lane id=":231_16_0" index="0" disallow="pedestrian" speed="7.01" length="4.81" shape="991.95,416.23 992.85,417.68 995.84,418.53"/>
    </edge>
    <edge id=":231_17" function="internal">
        <lane id=":231_17_0" index="0" disallow="pedestrian" speed="9.10" length="19.58" shape="991.11,411.24 989.71,413.18 985.20,415.42 980.33,414.13 975.10,409.31"/>
    </edge>
    <edge id=":231_6" function="internal">
        <lane id=":231_6_0" index="0" disallow="pedestrian" speed="6.20" length="6.33" shape="980.04,405.25 982.32,407.34 984.44,407.91 985.37,407.44"/>
    </edge>
    <edge id=":231_7" function="internal">
        <lane id=":231_7_0" index="0" disallow="pedestrian" speed="13.89" length="16.69" shape="980.04,405.25 985.04,410.96 989.34,415.07 991.92,416.88"/>
    </edge>
    <edge id=":231_8" function="internal">
        <lane id=":231_8_0" index="0" disallow="pedestrian" speed="11.51" length="5.74" shape="977.57,407.28 980.98,411.90"/>
    </edge>
    <edge id=":231_18" function="internal">
        <lane id=":231_18_0" index="0" disallow="pedestrian" speed="6.20" length="4.25" shape="985.37,407.44 986.40,406.93 988.21,404.42"/>
    </edge>
    <edge id=":231_19" function="internal">
        <lane id=":231_19_0" index="0" disallow="pedestrian" speed="13.89" length="4.29" shape="991.92,416.88 992.94,417.60 995.84,418.53"/>
    </edge>
    <edge id=":231_20" function="internal">
        <lane id=":231_20_0" index="0" disallow="pedestrian" speed="11.51" length="14.42" shape="980.98,411.90 981.74,412.93 984.32,417.81 985.32,421.92 984.73,425.25"/>
    </edge>
    <edge id=":231_9" function="internal">
        <lane id=":231_9_0" index="0" disallow="pedestrian" speed="9.82" length="10.47" shape="978.94,422.52 979.66,419.66 979.26,416.51 977.74,413.05 977.41,412.59"/>
    </edge>
    <edge id=":231_10" function="internal">
        <lane id=":231_10_0" index="0" disallow="pedestrian" speed="13.89" length="20.26" shape="978.94,422.52 988.21,404.42"/>
        <lane id=":231_10_1" index="1" disallow="pedestrian" speed="13.89" length="20.26" shape="981.83,423.89 991.04,405.92"/>
    </edge>
    <edge id=":231_12" function="internal">
        <lane id=":231_12_0" index="0" disallow="pedestrian" speed="9.96" length="3.39" shape="981.83,423.89 983.76,421.32 983.92,421.23"/>
    </edge>
    <edge id=":231_21" function="internal">
        <lane id=":231_21_0" index="0" disallow="pedestrian" speed="9.82" length="4.01" shape="977.41,412.59 975.10,409.31"/>
    </edge>
    <edge id=":231_22" function="internal">
        <lane id=":231_22_0" index="0" disallow="pedestrian" speed="9.96" length="12.47" shape="983.92,421.23 986.73,419.58 990.76,418.64 995.84,418.53"/>
    </edge>
    <edge id=":231_c0" function="crossing" crossingEdges="387 -387">
        <lane id=":231_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="993.92,416.82 993.59,423.22" outlineShape="995.92,416.93 995.59,423.32 993.11,423.28 991.58,423.38 991.59,423.11 991.92,416.72 993.20,414.60 993.57,415.84 994.48,416.61"/>
    </edge>
    <edge id=":231_c1" function="crossing" crossingEdges="411 -411">
        <lane id=":231_c1_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="985.86,405.44 994.35,409.93" outlineShape="986.71,403.63 995.29,408.16 994.06,410.77 993.70,411.85 993.42,411.70 984.93,407.21 983.31,405.89 984.25,406.03 985.15,405.70 986.00,404.92"/>
    </edge>
    <edge id=":231_c2" function="crossing" crossingEdges="-232 232">
        <lane id=":231_c2_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="975.13,411.87 982.55,405.78" outlineShape="973.86,410.32 981.28,404.23 982.32,405.29 983.31,405.89 984.25,406.03 985.15,405.70 983.82,407.32 976.40,413.41 976.16,413.61 975.56,412.59"/>
    </edge>
    <edge id=":231_c3" function="crossing" crossingEdges="381 -381">
        <lane id=":231_c3_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="987.03,424.12 978.34,420.03" outlineShape="986.18,425.93 977.40,421.80 977.98,420.27 978.03,418.56 977.83,417.58 990.46,423.53 989.24,423.77 987.85,424.30 986.83,425.02"/>
    </edge>
    <edge id=":231_w0" function="walkingarea">
        <lane id=":231_w0_0" index="0" allow="pedestrian" speed="2.78" length="5.92" width="4.00" shape="986.18,425.93 987.99,426.78 995.49,425.32 995.59,423.32 993.11,423.28 990.99,423.43 989.24,423.77 987.85,424.30 986.83,425.02"/>
    </edge>
    <edge id=":231_w1" function="walkingarea">
        <lane id=":231_w1_0" index="0" allow="pedestrian" speed="2.78" length="5.57" width="4.00" shape="995.92,416.93 996.02,414.93 997.05,409.10 995.29,408.16 994.06,410.77 993.36,412.91 993.20,414.60 993.57,415.84 994.48,416.61"/>
    </edge>
    <edge id=":231_w2" function="walkingarea">
        <lane id=":231_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.36" width="4.00" shape="986.80,403.67 985.03,402.74 982.83,402.96 981.28,404.23 982.32,405.29 983.31,405.89 984.25,406.03 985.15,405.70 986.00,404.92"/>
    </edge>
    <edge id=":231_w3" function="walkingarea">
        <lane id=":231_w3_0" index="0" allow="pedestrian" speed="2.78" length="7.40" width="4.00" shape="973.86,410.32 972.32,411.59 975.68,420.99 977.49,421.84 977.98,420.27 978.03,418.56 977.65,416.71 976.82,414.72 975.56,412.59"/>
    </edge>
    <edge id=":233_0" function="internal">
        <lane id=":233_0_0" index="0" disallow="pedestrian" speed="8.84" length="11.78" shape="824.60,259.88 821.61,258.47 818.30,258.63 814.66,260.36 813.80,261.08"/>
    </edge>
    <edge id=":233_1" function="internal">
        <lane id=":233_1_0" index="0" disallow="pedestrian" speed="13.89" length="21.69" shape="824.60,259.88 819.55,256.60 815.41,254.99 810.96,253.61 804.94,251.02"/>
        <lane id=":233_1_1" index="1" disallow="pedestrian" speed="13.89" length="21.69" shape="824.60,259.88 819.78,256.16 816.15,253.58 812.20,251.22 806.40,248.17"/>
    </edge>
    <edge id=":233_3" function="internal">
        <lane id=":233_3_0" index="0" disallow="pedestrian" speed="8.51" length="7.03" shape="824.60,259.88 820.37,255.74 819.92,254.73"/>
    </edge>
    <edge id=":233_14" function="internal">
        <lane id=":233_14_0" index="0" disallow="pedestrian" speed="8.84" length="4.01" shape="813.80,261.08 810.71,263.65"/>
    </edge>
    <edge id=":233_15" function="internal">
        <lane id=":233_15_0" index="0" disallow="pedestrian" speed="8.51" length="11.93" shape="819.92,254.73 818.58,251.76 819.25,247.94 822.36,244.29"/>
    </edge>
    <edge id=":233_4" function="internal">
        <lane id=":233_4_0" index="0" disallow="pedestrian" speed="6.30" length="5.54" shape="826.43,249.23 824.56,251.29 823.95,253.33 824.15,253.93"/>
    </edge>
    <edge id=":233_5" function="internal">
        <lane id=":233_5_0" index="0" disallow="pedestrian" speed="13.89" length="21.50" shape="826.43,249.23 821.57,253.29 818.33,256.17 815.21,259.18 810.71,263.65"/>
        <lane id=":233_5_1" index="1" disallow="pedestrian" speed="13.89" length="21.50" shape="824.40,246.76 819.47,250.87 816.18,253.79 813.02,256.85 808.46,261.38"/>
    </edge>
    <edge id=":233_7" function="internal">
        <lane id=":233_7_0" index="0" disallow="pedestrian" speed="11.04" length="4.83" shape="824.40,246.76 820.30,249.30"/>
    </edge>
    <edge id=":233_16" function="internal">
        <lane id=":233_16_0" index="0" disallow="pedestrian" speed="6.30" length="4.28" shape="824.15,253.93 824.62,255.35 826.56,257.35"/>
    </edge>
    <edge id=":233_17" function="internal">
        <lane id=":233_17_0" index="0" disallow="pedestrian" speed="11.04" length="14.38" shape="820.30,249.30 815.93,250.38 811.30,250.01 806.40,248.17"/>
    </edge>
    <edge id=":233_8" function="internal">
        <lane id=":233_8_0" index="0" disallow="pedestrian" speed="9.43" length="9.25" shape="809.31,242.47 813.66,244.39 817.29,245.33 818.03,245.32"/>
    </edge>
    <edge id=":233_9" function="internal">
        <lane id=":233_9_0" index="0" disallow="pedestrian" speed="13.89" length="22.92" shape="809.31,242.47 815.17,246.12 818.77,249.56 821.95,253.17 826.56,257.35"/>
    </edge>
    <edge id=":233_10" function="internal">
        <lane id=":233_10_0" index="0" disallow="pedestrian" speed="8.48" length="4.56" shape="807.85,245.32 811.51,248.04"/>
    </edge>
    <edge id=":233_18" function="internal">
        <lane id=":233_18_0" index="0" disallow="pedestrian" speed="9.43" length="4.55" shape="818.03,245.32 820.19,245.30 822.36,244.29"/>
    </edge>
    <edge id=":233_19" function="internal">
        <lane id=":233_19_0" index="0" disallow="pedestrian" speed="8.48" length="15.42" shape="811.51,248.04 812.05,248.45 813.55,252.16 812.35,256.47 808.46,261.38"/>
    </edge>
    <edge id=":233_11" function="internal">
        <lane id=":233_11_0" index="0" disallow="pedestrian" speed="6.24" length="5.95" shape="806.21,259.10 807.98,256.76 808.37,254.63 807.97,253.89"/>
    </edge>
    <edge id=":233_12" function="internal">
        <lane id=":233_12_0" index="0" disallow="pedestrian" speed="13.89" length="21.94" shape="806.21,259.10 810.64,254.71 814.05,251.44 817.58,248.30 822.36,244.29"/>
    </edge>
    <edge id=":233_13" function="internal">
        <lane id=":233_13_0" index="0" disallow="pedestrian" speed="10.50" length="5.38" shape="806.21,259.10 810.48,255.85"/>
    </edge>
    <edge id=":233_20" function="internal">
        <lane id=":233_20_0" index="0" disallow="pedestrian" speed="6.24" length="4.27" shape="807.97,253.89 807.35,252.72 804.94,251.02"/>
    </edge>
    <edge id=":233_21" function="internal">
        <lane id=":233_21_0" index="0" disallow="pedestrian" speed="10.50" length="17.30" shape="810.48,255.85 811.20,255.31 816.25,253.75 821.37,254.43 826.56,257.35"/>
    </edge>
    <edge id=":233_c0" function="crossing" crossingEdges="-234 234">
        <lane id=":233_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="825.96,254.86 822.04,259.92" outlineShape="827.54,256.08 823.63,261.15 822.03,260.27 820.29,259.98 819.35,260.14 820.46,258.70 824.37,253.64 825.97,252.28 825.74,253.30 825.95,254.23 826.55,255.16"/>
    </edge>
    <edge id=":233_c1" function="crossing" crossingEdges="443 -443">
        <lane id=":233_c1_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="819.80,244.33 825.91,251.73" outlineShape="821.35,243.05 827.45,250.46 827.52,250.54 827.45,250.46 826.49,251.41 825.92,252.36 825.74,253.30 825.95,254.23 824.37,253.01 818.26,245.60 817.08,243.71 818.84,243.86 820.25,243.64"/>
    </edge>
    <edge id=":233_c2" function="crossing" crossingEdges="421 -421">
        <lane id=":233_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="806.00,253.36 811.81,241.95" outlineShape="804.22,252.45 810.03,241.05 812.71,242.30 813.69,242.68 813.60,242.86 807.78,254.27 806.49,255.86 806.56,254.91 806.20,254.02 805.42,253.20"/>
    </edge>
    <edge id=":233_c3" function="crossing" crossingEdges="-372 372">
        <lane id=":233_c3_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="813.26,263.38 806.50,256.56" outlineShape="811.84,264.79 805.08,257.97 805.01,257.90 805.08,257.97 806.00,256.88 806.49,255.86 806.56,254.91 806.20,254.02 807.92,255.15 814.68,261.97 814.90,262.20 814.17,262.69"/>
    </edge>
    <edge id=":233_w0" function="walkingarea">
        <lane id=":233_w0_0" index="0" allow="pedestrian" speed="2.78" length="7.64" width="4.00" shape="811.84,264.79 813.25,266.21 822.40,262.73 823.63,261.15 822.03,260.27 820.29,259.98 818.40,260.29 816.36,261.20 814.17,262.69"/>
    </edge>
    <edge id=":233_w1" function="walkingarea">
        <lane id=":233_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.34" width="4.00" shape="827.54,256.08 828.76,254.50 828.72,252.01 827.45,250.46 826.49,251.41 825.92,252.36 825.74,253.30 825.95,254.23 826.55,255.16"/>
    </edge>
    <edge id=":233_w2" function="walkingarea">
        <lane id=":233_w2_0" index="0" allow="pedestrian" speed="2.78" length="7.06" width="4.00" shape="821.35,243.05 820.08,241.51 810.94,239.26 810.03,241.05 812.71,242.30 815.07,243.19 817.11,243.71 818.84,243.86 820.25,243.64"/>
    </edge>
    <edge id=":233_w3" function="walkingarea">
        <lane id=":233_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.35" width="4.00" shape="804.22,252.45 803.31,254.23 803.67,256.55 805.08,257.97 806.00,256.88 806.49,255.86 806.56,254.91 806.20,254.02 805.42,253.20"/>
    </edge>
    <edge id=":239_0" function="internal">
        <lane id=":239_0_0" index="0" disallow="pedestrian" speed="6.23" length="6.05" shape="665.32,731.18 662.44,730.37 660.31,730.81 659.74,731.50"/>
    </edge>
    <edge id=":239_1" function="internal">
        <lane id=":239_1_0" index="0" disallow="pedestrian" speed="13.89" length="17.68" shape="665.32,731.18 660.60,728.74 657.20,726.88 653.75,726.15 648.87,727.10"/>
    </edge>
    <edge id=":239_2" function="internal">
        <lane id=":239_2_0" index="0" disallow="pedestrian" speed="9.54" length="4.69" shape="666.60,728.25 662.58,725.82"/>
    </edge>
    <edge id=":239_14" function="internal">
        <lane id=":239_14_0" index="0" disallow="pedestrian" speed="6.23" length="4.26" shape="659.74,731.50 658.93,732.49 658.31,735.41"/>
    </edge>
    <edge id=":239_15" function="internal">
        <lane id=":239_15_0" index="0" disallow="pedestrian" speed="9.54" length="14.36" shape="662.58,725.82 662.02,725.49 659.24,722.02 658.25,717.84 659.06,712.94"/>
    </edge>
    <edge id=":239_3" function="internal">
        <lane id=":239_3_0" index="0" disallow="pedestrian" speed="6.88" length="5.30" shape="665.15,714.91 664.79,717.25 665.34,719.28 665.88,719.91"/>
    </edge>
    <edge id=":239_4" function="internal">
        <lane id=":239_4_0" index="0" disallow="pedestrian" speed="13.89" length="21.75" shape="665.15,714.91 662.77,721.05 660.75,725.28 659.21,729.45 658.31,735.41"/>
    </edge>
    <edge id=":239_5" function="internal">
        <lane id=":239_5_0" index="0" disallow="pedestrian" speed="12.69" length="5.09" shape="662.11,713.92 660.07,718.47 660.00,718.56"/>
    </edge>
    <edge id=":239_16" function="internal">
        <lane id=":239_16_0" index="0" disallow="pedestrian" speed="6.88" length="4.16" shape="665.88,719.91 666.80,720.99 669.16,722.38"/>
    </edge>
    <edge id=":239_17" function="internal">
        <lane id=":239_17_0" index="0" disallow="pedestrian" speed="12.69" length="14.32" shape="660.00,718.56 657.19,722.18 653.45,725.05 648.87,727.10"/>
    </edge>
    <edge id=":239_6" function="internal">
        <lane id=":239_6_0" index="0" disallow="pedestrian" speed="11.21" length="11.02" shape="647.88,724.05 650.15,722.72 652.27,720.26 654.22,716.67 654.59,715.69"/>
    </edge>
    <edge id=":239_7" function="internal">
        <lane id=":239_7_0" index="0" disallow="pedestrian" speed="13.89" length="21.51" shape="647.88,724.05 653.84,721.89 658.42,720.45 663.05,720.40 669.16,722.38"/>
        <lane id=":239_7_1" index="1" disallow="pedestrian" speed="13.89" length="21.51" shape="647.88,724.05 653.72,722.38 658.00,722.02 662.22,722.99 667.88,725.31"/>
    </edge>
    <edge id=":239_9" function="internal">
        <lane id=":239_9_0" index="0" disallow="pedestrian" speed="8.24" length="5.45" shape="647.88,724.05 652.85,723.36 653.23,723.55"/>
    </edge>
    <edge id=":239_18" function="internal">
        <lane id=":239_18_0" index="0" disallow="pedestrian" speed="11.21" length="4.00" shape="654.59,715.69 656.02,711.95"/>
    </edge>
    <edge id=":239_19" function="internal">
        <lane id=":239_19_0" index="0" disallow="pedestrian" speed="8.24" length="14.13" shape="653.23,723.55 656.24,725.02 658.06,729.04 658.31,735.41"/>
    </edge>
    <edge id=":239_10" function="internal">
        <lane id=":239_10_0" index="0" disallow="pedestrian" speed="6.78" length="8.22" shape="655.12,735.18 655.00,730.79 653.92,727.98 653.23,727.56"/>
    </edge>
    <edge id=":239_11" function="internal">
        <lane id=":239_11_0" index="0" disallow="pedestrian" speed="13.89" length="23.06" shape="655.12,735.18 655.05,728.90 654.49,723.97 654.46,718.84 656.02,711.95"/>
        <lane id=":239_11_1" index="1" disallow="pedestrian" speed="13.89" length="23.06" shape="655.12,735.18 655.54,729.01 656.05,724.35 657.08,719.54 659.06,712.94"/>
    </edge>
    <edge id=":239_13" function="internal">
        <lane id=":239_13_0" index="0" disallow="pedestrian" speed="8.48" length="7.70" shape="655.12,735.18 656.31,728.95 657.07,727.83"/>
    </edge>
    <edge id=":239_20" function="internal">
        <lane id=":239_20_0" index="0" disallow="pedestrian" speed="6.78" length="4.60" shape="653.23,727.56 651.88,726.75 648.87,727.10"/>
    </edge>
    <edge id=":239_21" function="internal">
        <lane id=":239_21_0" index="0" disallow="pedestrian" speed="8.48" length="12.54" shape="657.07,727.83 658.84,725.22 662.70,724.01 667.88,725.31"/>
    </edge>
    <edge id=":239_c0" function="crossing" crossingEdges="562 -562">
        <lane id=":239_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="667.97,720.11 662.84,731.84" outlineShape="669.85,720.82 664.67,732.64 663.31,732.18 662.18,732.10 661.27,732.39 660.59,733.06 661.01,731.04 666.14,719.31 666.67,718.09 666.87,718.60 667.54,719.47 668.52,720.24"/>
    </edge>
    <edge id=":239_c1" function="crossing" crossingEdges="558 -558">
        <lane id=":239_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="653.88,713.36 666.05,717.31" outlineShape="654.50,711.46 666.67,715.40 666.43,716.56 666.50,717.63 666.87,718.60 667.54,719.47 668.46,720.19 653.10,715.21 653.42,714.49"/>
    </edge>
    <edge id=":239_c2" function="crossing" crossingEdges="-240 240">
        <lane id=":239_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="651.26,728.00 649.29,721.91" outlineShape="649.36,728.62 647.38,722.53 648.67,721.87 649.92,720.73 650.68,719.73 651.19,721.30 653.17,727.38 652.85,729.67 652.77,729.46 651.93,728.65 650.79,728.37"/>
    </edge>
    <edge id=":239_c3" function="crossing" crossingEdges="584 -584">
        <lane id=":239_c3_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="660.05,733.53 653.66,733.07" outlineShape="659.90,735.53 653.52,735.07 653.42,735.06 653.56,732.67 653.34,731.05 653.80,731.08 660.19,731.54 662.18,732.10 661.27,732.39 660.59,733.06 660.13,734.11"/>
    </edge>
    <edge id=":239_w0" function="walkingarea">
        <lane id=":239_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.36" width="4.00" shape="659.90,735.53 661.90,735.67 663.87,734.47 664.67,732.64 663.31,732.18 662.18,732.10 661.27,732.39 660.59,733.06 660.13,734.11"/>
    </edge>
    <edge id=":239_w1" function="walkingarea">
        <lane id=":239_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.71" width="4.00" shape="669.81,720.92 670.61,719.08 668.57,716.02 666.67,715.40 666.43,716.56 666.50,717.63 666.87,718.60 667.54,719.47 668.52,720.24"/>
    </edge>
    <edge id=":239_w2" function="walkingarea">
        <lane id=":239_w2_0" index="0" allow="pedestrian" speed="2.78" length="8.12" width="4.00" shape="654.50,711.46 652.59,710.84 646.77,720.63 647.38,722.53 648.67,721.87 649.92,720.73 651.13,719.12 652.29,717.04 653.42,714.49"/>
    </edge>
    <edge id=":239_w3" function="walkingarea">
        <lane id=":239_w3_0" index="0" allow="pedestrian" speed="2.78" length="4.77" width="4.00" shape="649.36,728.62 649.98,730.52 651.52,734.93 653.52,735.07 653.56,732.67 653.31,730.80 652.77,729.46 651.93,728.65 650.79,728.37"/>
    </edge>
    <edge id=":241_0" function="internal">
        <lane id=":241_0_0" index="0" disallow="pedestrian" speed="13.89" length="17.47" shape="552.45,846.05 547.31,845.86 543.75,844.87 540.23,844.17 535.24,844.82"/>
    </edge>
    <edge id=":241_1" function="internal">
        <lane id=":241_1_0" index="0" disallow="pedestrian" speed="9.10" length="6.52" shape="552.17,842.86 545.66,842.53"/>
    </edge>
    <edge id=":241_7" function="internal">
        <lane id=":241_7_0" index="0" disallow="pedestrian" speed="9.10" length="17.73" shape="545.66,842.53 545.09,842.50 540.76,839.93 539.19,835.15 540.36,828.16"/>
    </edge>
    <edge id=":241_2" function="internal">
        <lane id=":241_2_0" index="0" disallow="pedestrian" speed="6.20" length="6.31" shape="546.47,830.08 545.95,833.13 546.64,835.21 547.53,835.74"/>
    </edge>
    <edge id=":241_3" function="internal">
        <lane id=":241_3_0" index="0" disallow="pedestrian" speed="11.79" length="13.24" shape="543.42,829.12 541.16,835.63 539.05,840.42 538.44,841.36"/>
    </edge>
    <edge id=":241_8" function="internal">
        <lane id=":241_8_0" index="0" disallow="pedestrian" speed="6.20" length="4.25" shape="547.53,835.74 548.52,836.33 551.61,836.48"/>
    </edge>
    <edge id=":241_9" function="internal">
        <lane id=":241_9_0" index="0" disallow="pedestrian" speed="11.79" length="4.80" shape="538.44,841.36 537.07,843.48 535.24,844.82"/>
    </edge>
    <edge id=":241_4" function="internal">
        <lane id=":241_4_0" index="0" disallow="pedestrian" speed="10.03" length="8.89" shape="533.56,838.65 535.42,837.60 537.17,835.51 538.82,832.36 538.98,831.92"/>
    </edge>
    <edge id=":241_5" function="internal">
        <lane id=":241_5_0" index="0" disallow="pedestrian" speed="13.89" length="17.95" shape="533.56,838.65 538.80,837.42 542.48,836.97 546.20,836.82 551.61,836.48"/>
        <lane id=":241_5_1" index="1" disallow="pedestrian" speed="13.89" length="17.95" shape="534.40,841.74 539.48,840.55 543.04,840.13 546.65,840.00 551.89,839.67"/>
    </edge>
    <edge id=":241_10" function="internal">
        <lane id=":241_10_0" index="0" disallow="pedestrian" speed="10.03" length="4.00" shape="538.98,831.92 540.36,828.16"/>
    </edge>
    <edge id=":241_c0" function="crossing" crossingEdges="-768 768">
        <lane id=":241_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="549.48,835.07 550.60,847.82" outlineShape="551.47,834.89 552.60,847.64 548.73,849.31 552.77,849.63 552.60,847.74 548.61,847.99 547.48,835.24 547.71,833.16 548.11,834.03 548.87,834.60 549.99,834.89"/>
    </edge>
    <edge id=":241_c1" function="crossing" crossingEdges="-242 242">
        <lane id=":241_c1_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="538.24,829.58 547.39,832.47" outlineShape="538.84,827.68 548.09,830.59 547.67,832.01 547.71,833.16 548.11,834.03 548.87,834.60 546.79,834.38 537.63,831.49 537.46,831.44 537.92,830.33"/>
    </edge>
    <edge id=":241_c2" function="crossing" crossingEdges="1031 -1031">
        <lane id=":241_c2_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="537.59,845.84 535.07,836.58" outlineShape="535.66,846.37 533.14,837.11 534.12,836.62 535.10,835.70 536.05,834.34 536.37,833.75 539.64,845.76 539.17,845.74"/>
    </edge>
    <edge id=":241_w0" function="walkingarea">
        <lane id=":241_w0_0" index="0" allow="pedestrian" speed="2.78" length="10.75" width="4.00" shape="535.66,846.37 536.19,848.30 552.77,849.63 552.60,847.64 548.97,847.65 546.27,847.15 544.03,846.45 541.81,845.87 539.17,845.74"/>
    </edge>
    <edge id=":241_w1" function="walkingarea">
        <lane id=":241_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.36" width="4.00" shape="551.47,834.89 551.29,832.90 549.90,831.17 547.99,830.56 547.67,832.01 547.71,833.16 548.11,834.03 548.87,834.60 549.99,834.89"/>
    </edge>
    <edge id=":241_w2" function="walkingarea">
        <lane id=":241_w2_0" index="0" allow="pedestrian" speed="2.78" length="6.73" width="4.00" shape="538.84,827.68 536.93,827.07 532.61,835.18 533.14,837.11 534.12,836.62 535.10,835.70 536.05,834.34 537.00,832.55 537.92,830.33"/>
    </edge>
    <edge id=":26_0" function="internal">
        <lane id=":26_0_0" index="0" disallow="pedestrian" speed="13.89" length="20.43" shape="433.35,493.28 429.89,488.36 427.35,485.00 424.50,481.91 420.13,477.80"/>
    </edge>
    <edge id=":26_1" function="internal">
        <lane id=":26_1_0" index="0" disallow="pedestrian" speed="8.50" length="19.29" shape="433.35,493.28 430.46,487.98 429.96,483.62 431.83,480.17 436.08,477.66"/>
    </edge>
    <edge id=":26_2" function="internal">
        <lane id=":26_2_0" index="0" disallow="pedestrian" speed="6.28" length="5.67" shape="438.34,483.64 435.86,485.01 434.63,486.77 434.64,487.46"/>
    </edge>
    <edge id=":26_3" function="internal">
        <lane id=":26_3_0" index="0" disallow="pedestrian" speed="11.15" length="18.29" shape="437.21,480.65 432.45,481.87 428.01,481.80 423.91,480.44 420.13,477.80"/>
    </edge>
    <edge id=":26_6" function="internal">
        <lane id=":26_6_0" index="0" disallow="pedestrian" speed="6.28" length="4.28" shape="434.64,487.46 434.67,488.90 435.96,491.43"/>
    </edge>
    <edge id=":26_4" function="internal">
        <lane id=":26_4_0" index="0" disallow="pedestrian" speed="9.54" length="13.19" shape="422.29,475.43 424.25,476.45 427.01,476.66 430.58,476.06 434.95,474.66"/>
    </edge>
    <edge id=":26_5" function="internal">
        <lane id=":26_5_0" index="0" disallow="pedestrian" speed="13.89" length="21.11" shape="422.29,475.43 426.73,479.63 429.73,482.90 432.43,486.43 435.96,491.43"/>
    </edge>
    <edge id=":26_c0" function="crossing" crossingEdges="85 -85">
        <lane id=":26_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="436.11,488.87 430.89,492.57" outlineShape="437.27,490.51 432.04,494.20 429.74,490.93 434.96,487.24 436.87,486.42 436.35,487.29 436.27,488.24 436.58,489.32"/>
    </edge>
    <edge id=":26_c1" function="crossing" crossingEdges="-27 27">
        <lane id=":26_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="432.52,473.87 437.04,485.85" outlineShape="434.39,473.16 438.91,485.14 437.67,485.74 436.82,486.46 436.35,487.29 436.27,488.24 435.17,486.55 430.65,474.58 430.58,474.40 431.68,474.10"/>
    </edge>
    <edge id=":26_c2" function="crossing" crossingEdges="371 -371">
        <lane id=":26_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="420.53,480.33 424.84,475.60" outlineShape="418.99,479.06 423.43,474.18 424.34,474.83 425.65,475.10 427.31,475.07 428.16,474.93 421.99,481.70"/>
    </edge>
    <edge id=":26_w0" function="walkingarea">
        <lane id=":26_w0_0" index="0" allow="pedestrian" speed="2.78" length="12.70" width="4.00" shape="419.06,478.98 417.71,480.46 430.41,495.36 432.04,494.20 429.59,490.71 427.75,488.13 426.16,486.06 424.43,484.11 422.18,481.88"/>
    </edge>
    <edge id=":26_w1" function="walkingarea">
        <lane id=":26_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.35" width="4.00" shape="437.27,490.51 438.90,489.35 439.61,487.01 438.91,485.14 437.67,485.74 436.82,486.46 436.35,487.29 436.27,488.24 436.58,489.32"/>
    </edge>
    <edge id=":26_w2" function="walkingarea">
        <lane id=":26_w2_0" index="0" allow="pedestrian" speed="2.78" length="6.78" width="4.00" shape="434.39,473.16 433.68,471.29 424.71,472.77 423.37,474.25 424.34,474.83 425.65,475.10 427.31,475.07 429.32,474.73 431.68,474.10"/>
    </edge>
    <edge id=":263_w0" function="walkingarea">
        <lane id=":263_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.40" width="2.00" shape="467.69,761.51 467.44,759.52 468.74,769.84 468.49,767.85"/>
    </edge>
    <edge id=":370_0" function="internal">
        <lane id=":370_0_0" index="0" disallow="pedestrian" speed="6.39" length="5.76" shape="346.28,410.50 343.99,408.97 341.86,408.71 341.09,409.10"/>
    </edge>
    <edge id=":370_1" function="internal">
        <lane id=":370_1_0" index="0" disallow="pedestrian" speed="13.89" length="17.71" shape="346.28,410.50 342.06,407.33 338.72,405.74 335.41,404.13 331.28,400.87"/>
        <lane id=":370_1_1" index="1" disallow="pedestrian" speed="13.89" length="17.71" shape="346.28,410.50 333.49,398.55"/>
    </edge>
    <edge id=":370_3" function="internal">
        <lane id=":370_3_0" index="0" disallow="pedestrian" speed="9.94" length="4.96" shape="346.28,410.50 343.57,406.95 343.46,406.47"/>
    </edge>
    <edge id=":370_13" function="internal">
        <lane id=":370_13_0" index="0" disallow="pedestrian" speed="6.39" length="4.23" shape="341.09,409.10 339.90,409.71 338.09,411.97"/>
    </edge>
    <edge id=":370_14" function="internal">
        <lane id=":370_14_0" index="0" disallow="pedestrian" speed="9.94" length="14.33" shape="343.46,406.47 342.61,402.83 343.41,398.15 345.95,392.89"/>
    </edge>
    <edge id=":370_4" function="internal">
        <lane id=":370_4_0" index="0" disallow="pedestrian" speed="8.77" length="10.55" shape="348.67,394.57 346.62,398.73 345.89,402.37 346.31,404.53"/>
    </edge>
    <edge id=":370_5" function="internal">
        <lane id=":370_5_0" index="0" disallow="pedestrian" speed="13.89" length="20.36" shape="348.67,394.57 338.09,411.97"/>
    </edge>
    <edge id=":370_6" function="internal">
        <lane id=":370_6_0" index="0" disallow="pedestrian" speed="8.52" length="7.37" shape="348.67,394.57 345.03,399.18 343.74,399.94"/>
    </edge>
    <edge id=":370_15" function="internal">
        <lane id=":370_15_0" index="0" disallow="pedestrian" speed="8.77" length="4.26" shape="346.31,404.53 346.50,405.51 348.43,408.14"/>
    </edge>
    <edge id=":370_16" function="internal">
        <lane id=":370_16_0" index="0" disallow="pedestrian" speed="8.52" length="11.45" shape="343.74,399.94 341.29,401.38 337.44,401.17 333.49,398.55"/>
    </edge>
    <edge id=":370_7" function="internal">
        <lane id=":370_7_0" index="0" disallow="pedestrian" speed="6.31" length="5.49" shape="337.91,393.92 340.16,395.53 342.25,395.89 342.79,395.64"/>
    </edge>
    <edge id=":370_8" function="internal">
        <lane id=":370_8_0" index="0" disallow="pedestrian" speed="13.89" length="17.78" shape="337.91,393.92 341.33,397.88 343.12,401.09 344.93,404.26 348.43,408.14"/>
    </edge>
    <edge id=":370_9" function="internal">
        <lane id=":370_9_0" index="0" disallow="pedestrian" speed="9.62" length="4.72" shape="335.70,396.24 338.66,399.91"/>
    </edge>
    <edge id=":370_17" function="internal">
        <lane id=":370_17_0" index="0" disallow="pedestrian" speed="6.31" length="4.29" shape="342.79,395.64 344.18,395.01 345.95,392.89"/>
    </edge>
    <edge id=":370_18" function="internal">
        <lane id=":370_18_0" index="0" disallow="pedestrian" speed="9.62" length="12.66" shape="338.66,399.91 340.05,403.75 339.86,407.77 338.09,411.97"/>
    </edge>
    <edge id=":370_10" function="internal">
        <lane id=":370_10_0" index="0" disallow="pedestrian" speed="6.95" length="4.47" shape="332.60,408.69 333.45,406.63 333.51,404.64 333.42,404.41"/>
    </edge>
    <edge id=":370_11" function="internal">
        <lane id=":370_11_0" index="0" disallow="pedestrian" speed="13.89" length="20.77" shape="332.60,408.69 336.18,403.67 339.29,400.65 342.39,397.70 345.95,392.89"/>
    </edge>
    <edge id=":370_12" function="internal">
        <lane id=":370_12_0" index="0" disallow="pedestrian" speed="7.90" length="4.58" shape="335.35,410.33 338.21,406.76"/>
    </edge>
    <edge id=":370_19" function="internal">
        <lane id=":370_19_0" index="0" disallow="pedestrian" speed="6.95" length="4.20" shape="333.42,404.41 332.79,402.72 331.28,400.87"/>
    </edge>
    <edge id=":370_20" function="internal">
        <lane id=":370_20_0" index="0" disallow="pedestrian" speed="7.90" length="11.37" shape="338.21,406.76 341.34,405.20 344.75,405.66 348.43,408.14"/>
    </edge>
    <edge id=":370_c0" function="crossing" crossingEdges="-371 371">
        <lane id=":370_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="348.03,405.61 343.72,410.34" outlineShape="349.58,406.88 345.13,411.76 344.13,410.88 343.10,410.47 342.12,410.46 341.19,410.84 342.24,408.99 346.56,404.26 347.62,403.09 347.69,403.96 348.35,405.56"/>
    </edge>
    <edge id=":370_c1" function="crossing" crossingEdges="715 -715">
        <lane id=":370_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="343.54,393.75 348.99,397.12" outlineShape="344.59,392.05 350.04,395.42 350.12,395.47 350.04,395.42 348.70,397.87 348.27,399.03 347.93,398.82 342.49,395.46 340.96,394.01 341.07,394.06 342.02,394.13 342.93,393.82 343.78,393.13"/>
    </edge>
    <edge id=":370_c2" function="crossing" crossingEdges="693 -693">
        <lane id=":370_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="331.62,403.41 340.46,394.15" outlineShape="330.17,402.02 339.01,392.77 339.08,392.70 339.01,392.77 340.06,393.61 341.07,394.06 342.02,394.13 342.93,393.82 343.01,393.75 341.90,395.53 333.06,404.79 331.89,406.02 331.92,405.85 331.88,404.87 331.57,403.90 331.00,402.95"/>
    </edge>
    <edge id=":370_c3" function="crossing" crossingEdges="691 -691">
        <lane id=":370_c3_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="340.49,411.07 332.25,406.15" outlineShape="339.47,412.79 331.22,407.87 331.14,407.82 331.22,407.87 331.70,406.85 331.92,405.85 331.88,404.87 331.57,403.90 331.13,403.16 344.00,410.83 343.10,410.47 342.12,410.46 341.19,410.84 340.31,411.62"/>
    </edge>
    <edge id=":370_w0" function="walkingarea">
        <lane id=":370_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.47" width="4.00" shape="339.47,412.79 341.19,413.81 343.85,413.16 345.20,411.68 344.13,410.88 343.10,410.47 342.12,410.46 341.19,410.84 340.31,411.62"/>
    </edge>
    <edge id=":370_w1" function="walkingarea">
        <lane id=":370_w1_0" index="0" allow="pedestrian" speed="2.78" length="7.09" width="4.00" shape="349.51,406.95 350.86,405.47 351.74,396.47 350.04,395.42 348.70,397.87 347.87,400.11 347.53,402.14 347.69,403.96 348.35,405.56"/>
    </edge>
    <edge id=":370_w2" function="walkingarea">
        <lane id=":370_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.34" width="4.00" shape="344.59,392.05 342.89,391.00 340.39,391.32 339.01,392.77 340.06,393.61 341.07,394.06 342.02,394.13 342.93,393.82 343.78,393.13"/>
    </edge>
    <edge id=":370_w3" function="walkingarea">
        <lane id=":370_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.42" width="4.00" shape="330.17,402.02 328.79,403.47 329.50,406.85 331.22,407.87 331.70,406.85 331.92,405.85 331.88,404.87 331.57,403.90 331.00,402.95"/>
    </edge>
    <edge id=":380_0" function="internal">
        <lane id=":380_0_0" index="0" disallow="pedestrian" speed="13.89" length="20.66" shape="940.30,526.63 939.13,520.51 937.93,516.05 937.77,511.68 939.69,505.87"/>
        <lane id=":380_0_1" index="1" disallow="pedestrian" speed="13.89" length="20.66" shape="940.30,526.63 939.63,520.75 939.49,516.61 940.33,512.63 942.58,507.24"/>
    </edge>
    <edge id=":380_2" function="internal">
        <lane id=":380_2_0" index="0" disallow="pedestrian" speed="8.47" length="4.27" shape="940.30,526.63 940.52,522.36"/>
    </edge>
    <edge id=":380_7" function="internal">
        <lane id=":380_7_0" index="0" disallow="pedestrian" speed="8.47" length="16.92" shape="940.52,522.36 940.60,520.89 942.98,517.48 947.46,516.42 954.02,517.70"/>
    </edge>
    <edge id=":380_3" function="internal">
        <lane id=":380_3_0" index="0" disallow="pedestrian" speed="6.20" length="10.68" shape="953.04,520.75 949.95,520.20 947.85,520.89 946.76,522.80 946.67,525.94"/>
    </edge>
    <edge id=":380_4" function="internal">
        <lane id=":380_4_0" index="0" disallow="pedestrian" speed="8.94" length="19.72" shape="953.04,520.75 946.91,518.14 943.12,515.02 941.68,511.38 942.58,507.24"/>
    </edge>
    <edge id=":380_5" function="internal">
        <lane id=":380_5_0" index="0" disallow="pedestrian" speed="7.65" length="10.15" shape="945.48,508.60 945.04,511.24 946.32,513.63 949.31,515.79 950.30,516.19"/>
    </edge>
    <edge id=":380_6" function="internal">
        <lane id=":380_6_0" index="0" disallow="pedestrian" speed="13.89" length="18.20" shape="945.48,508.60 943.43,513.52 942.70,517.14 942.86,520.92 943.49,526.28"/>
    </edge>
    <edge id=":380_8" function="internal">
        <lane id=":380_8_0" index="0" disallow="pedestrian" speed="7.65" length="4.01" shape="950.30,516.19 954.02,517.70"/>
    </edge>
    <edge id=":380_c0" function="crossing" crossingEdges="720 -720">
        <lane id=":380_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="948.04,523.78 938.50,524.81" outlineShape="948.26,525.77 938.71,526.80 938.07,522.85 938.28,522.83 947.83,521.79 949.92,521.97 949.06,522.37 948.49,523.13 948.22,524.27"/>
    </edge>
    <edge id=":380_c1" function="crossing" crossingEdges="724 -724">
        <lane id=":380_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="952.61,515.57 950.64,521.66" outlineShape="954.51,516.18 952.55,522.27 952.52,522.37 952.55,522.27 951.08,521.94 949.92,521.97 949.06,522.37 948.49,523.13 948.74,521.04 950.70,514.95 950.78,514.70 951.69,515.15"/>
    </edge>
    <edge id=":380_c2" function="crossing" crossingEdges="-381 381">
        <lane id=":380_c2_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="937.39,507.00 946.07,511.09" outlineShape="938.24,505.19 947.02,509.33 947.11,509.37 946.93,509.28 946.63,510.55 946.96,511.77 947.91,512.94 945.22,512.90 936.54,508.81 936.79,508.93"/>
    </edge>
    <edge id=":380_w0" function="walkingarea">
        <lane id=":380_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.08" width="4.00" shape="938.24,505.19 936.43,504.34 934.90,508.47 934.38,512.03 934.58,515.34 935.22,518.73 936.03,522.51 936.73,527.02 938.71,526.80 937.95,522.15 937.05,518.60 936.31,515.63 936.06,512.75 936.60,509.44"/>
    </edge>
    <edge id=":380_w1" function="walkingarea">
        <lane id=":380_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.36" width="4.00" shape="948.26,525.77 950.25,525.55 951.93,524.17 952.55,522.27 951.08,521.94 949.92,521.97 949.06,522.37 948.49,523.13 948.22,524.27"/>
    </edge>
    <edge id=":380_w2" function="walkingarea">
        <lane id=":380_w2_0" index="0" allow="pedestrian" speed="2.78" length="6.42" width="4.00" shape="954.51,516.18 955.12,514.28 948.74,510.13 946.93,509.28 946.63,510.55 946.96,511.77 947.91,512.94 949.49,514.07 951.69,515.15"/>
    </edge>
    <edge id=":386_w0" function="walkingarea">
        <lane id=":386_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.40" width="2.00" shape="1118.21,429.65 1118.10,431.64 1118.64,421.26 1118.53,423.25"/>
    </edge>
    <edge id=":410_0" function="internal">
        <lane id=":410_0_0" index="0" disallow="pedestrian" speed="10.43" length="15.23" shape="1023.85,340.22 1024.86,342.89 1024.85,346.19 1023.81,350.12 1021.74,354.68"/>
    </edge>
    <edge id=":410_1" function="internal">
        <lane id=":410_1_0" index="0" disallow="pedestrian" speed="7.03" length="2.19" shape="1016.09,351.69 1016.70,350.10 1016.75,349.62"/>
        <lane id=":410_1_1" index="1" disallow="pedestrian" speed="8.53" length="5.84" shape="1018.91,353.19 1019.85,350.77 1020.09,348.39 1019.93,347.55"/>
    </edge>
    <edge id=":410_3" function="internal">
        <lane id=":410_3_0" index="0" disallow="pedestrian" speed="7.03" length="4.37" shape="1016.75,349.62 1016.86,348.54 1016.56,346.99 1015.80,345.46"/>
        <lane id=":410_3_1" index="1" disallow="pedestrian" speed="8.53" length="4.13" shape="1019.93,347.55 1019.64,346.04 1018.48,343.72"/>
    </edge>
    <edge id=":410_c0" function="crossing" crossingEdges="917 -917">
        <lane id=":410_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="1015.55,348.01 1026.28,341.02" outlineShape="1014.38,346.39 1025.27,339.29 1028.30,342.09 1027.98,340.56 1026.86,338.26 1025.19,339.35 1027.37,342.70 1016.64,349.69 1014.78,350.70 1015.01,350.16 1015.20,349.38 1015.24,348.61 1015.13,347.84 1014.87,347.09"/>
    </edge>
    <edge id=":410_w0" function="walkingarea">
        <lane id=":410_w0_0" index="0" allow="pedestrian" speed="2.78" length="11.50" width="4.00" shape="1023.16,355.43 1024.93,356.37 1026.69,352.63 1027.88,349.18 1028.49,346.02 1028.52,343.15 1027.98,340.56 1026.86,338.26 1025.19,339.35 1026.12,341.32 1026.55,343.57 1026.47,346.11 1025.87,348.93 1024.77,352.04"/>
    </edge>
    <edge id=":410_w1" function="walkingarea">
        <lane id=":410_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.96" width="4.00" shape="1014.46,346.34 1012.79,347.43 1012.90,350.01 1014.67,350.94 1015.01,350.16 1015.20,349.38 1015.24,348.61 1015.13,347.84 1014.87,347.09"/>
    </edge>
    <edge id=":420_w0" function="walkingarea">
        <lane id=":420_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.80" width="2.00" shape="731.65,201.08 732.56,199.30 724.92,214.26 725.83,212.48"/>
    </edge>
    <edge id=":442_0" function="internal">
        <lane id=":442_0_0" index="0" disallow="pedestrian" speed="6.29" length="5.61" shape="919.84,180.55 918.28,178.21 916.43,177.14 915.77,177.20"/>
    </edge>
    <edge id=":442_1" function="internal">
        <lane id=":442_1_0" index="0" disallow="pedestrian" speed="13.89" length="25.29" shape="919.84,180.55 909.40,157.43"/>
        <lane id=":442_1_1" index="1" disallow="pedestrian" speed="13.89" length="25.29" shape="922.73,179.16 912.34,156.18"/>
    </edge>
    <edge id=":442_3" function="internal">
        <lane id=":442_3_0" index="0" disallow="pedestrian" speed="10.83" length="7.22" shape="922.73,179.16 920.76,173.12 920.80,172.25"/>
    </edge>
    <edge id=":442_15" function="internal">
        <lane id=":442_15_0" index="0" disallow="pedestrian" speed="6.29" length="4.28" shape="915.77,177.20 914.30,177.34 911.90,178.80"/>
    </edge>
    <edge id=":442_16" function="internal">
        <lane id=":442_16_0" index="0" disallow="pedestrian" speed="10.83" length="16.24" shape="920.80,172.25 920.97,167.67 923.35,162.80 927.89,158.53"/>
    </edge>
    <edge id=":442_4" function="internal">
        <lane id=":442_4_0" index="0" disallow="pedestrian" speed="9.77" length="14.87" shape="929.74,161.14 926.09,164.58 924.18,168.50 924.02,172.90 924.36,173.94"/>
    </edge>
    <edge id=":442_5" function="internal">
        <lane id=":442_5_0" index="0" disallow="pedestrian" speed="13.89" length="25.08" shape="929.74,161.14 924.87,165.22 921.39,169.14 917.62,173.49 911.90,178.80"/>
        <lane id=":442_5_1" index="1" disallow="pedestrian" speed="13.89" length="25.08" shape="929.74,161.14 909.86,176.33"/>
    </edge>
    <edge id=":442_7" function="internal">
        <lane id=":442_7_0" index="0" disallow="pedestrian" speed="9.12" length="3.97" shape="929.74,161.14 926.20,162.95"/>
    </edge>
    <edge id=":442_17" function="internal">
        <lane id=":442_17_0" index="0" disallow="pedestrian" speed="9.77" length="4.04" shape="924.36,173.94 925.61,177.78"/>
    </edge>
    <edge id=":442_18" function="internal">
        <lane id=":442_18_0" index="0" disallow="pedestrian" speed="9.12" length="17.86" shape="926.20,162.95 924.23,163.95 919.50,164.06 915.54,161.47 912.34,156.18"/>
    </edge>
    <edge id=":442_8" function="internal">
        <lane id=":442_8_0" index="0" disallow="pedestrian" speed="6.30" length="5.51" shape="918.24,153.69 919.67,156.06 921.45,157.23 922.06,157.21"/>
    </edge>
    <edge id=":442_9" function="internal">
        <lane id=":442_9_0" index="0" disallow="pedestrian" speed="13.89" length="25.24" shape="918.24,153.69 920.85,161.08 922.14,166.70 923.32,171.84 925.61,177.78"/>
    </edge>
    <edge id=":442_10" function="internal">
        <lane id=":442_10_0" index="0" disallow="pedestrian" speed="11.54" length="4.52" shape="915.29,154.94 916.48,159.30"/>
    </edge>
    <edge id=":442_19" function="internal">
        <lane id=":442_19_0" index="0" disallow="pedestrian" speed="6.30" length="4.29" shape="922.06,157.21 923.57,157.18 926.04,155.92"/>
    </edge>
    <edge id=":442_20" function="internal">
        <lane id=":442_20_0" index="0" disallow="pedestrian" speed="11.54" length="19.35" shape="916.48,159.30 916.94,160.98 916.59,166.56 914.23,171.68 909.86,176.33"/>
    </edge>
    <edge id=":442_11" function="internal">
        <lane id=":442_11_0" index="0" disallow="pedestrian" speed="10.01" length="13.73" shape="907.83,173.86 910.30,170.88 911.38,167.15 911.08,162.67 910.63,161.25"/>
    </edge>
    <edge id=":442_12" function="internal">
        <lane id=":442_12_0" index="0" disallow="pedestrian" speed="13.89" length="25.44" shape="907.83,173.86 912.46,169.41 915.91,165.27 919.88,160.94 926.04,155.92"/>
        <lane id=":442_12_1" index="1" disallow="pedestrian" speed="13.89" length="25.44" shape="907.83,173.86 927.89,158.53"/>
    </edge>
    <edge id=":442_14" function="internal">
        <lane id=":442_14_0" index="0" disallow="pedestrian" speed="9.11" length="6.30" shape="907.83,173.86 913.21,170.59"/>
    </edge>
    <edge id=":442_21" function="internal">
        <lane id=":442_21_0" index="0" disallow="pedestrian" speed="10.01" length="4.02" shape="910.63,161.25 909.40,157.43"/>
    </edge>
    <edge id=":442_22" function="internal">
        <lane id=":442_22_0" index="0" disallow="pedestrian" speed="9.11" length="15.86" shape="913.21,170.59 917.97,170.15 922.10,172.54 925.61,177.78"/>
    </edge>
    <edge id=":442_c0" function="crossing" crossingEdges="729 -729">
        <lane id=":442_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="926.19,175.28 917.53,179.44" outlineShape="927.05,177.08 918.40,181.24 917.70,180.07 916.92,179.29 916.04,178.89 915.09,178.88 916.67,177.64 925.32,173.48 925.81,173.25 925.95,174.17"/>
    </edge>
    <edge id=":442_c1" function="crossing" crossingEdges="731 -731">
        <lane id=":442_c1_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="923.49,155.76 929.03,163.61" outlineShape="925.12,154.61 930.66,162.45 928.35,164.42 927.73,165.24 927.39,164.76 921.85,156.92 921.02,155.00 921.09,155.07 921.94,155.52 922.89,155.59 923.95,155.29"/>
    </edge>
    <edge id=":442_c2" function="crossing" crossingEdges="741 -741">
        <lane id=":442_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="908.70,159.90 920.49,154.91" outlineShape="907.92,158.05 919.71,153.07 920.35,154.26 921.09,155.07 921.94,155.52 922.89,155.59 923.00,155.56 921.27,156.75 909.48,161.74 909.21,161.85 909.08,161.27"/>
    </edge>
    <edge id=":442_c3" function="crossing" crossingEdges="-443 443">
        <lane id=":442_c3_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="914.46,178.76 908.36,171.36" outlineShape="912.92,180.04 906.81,172.63 906.75,172.55 906.81,172.63 908.34,170.99 909.22,169.26 909.90,170.08 916.00,177.49 916.97,179.34 916.04,178.89 915.09,178.88 914.04,179.27"/>
    </edge>
    <edge id=":442_w0" function="walkingarea">
        <lane id=":442_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.35" width="4.00" shape="912.92,180.04 914.19,181.58 916.60,182.11 918.40,181.24 917.70,180.07 916.92,179.29 916.04,178.89 915.09,178.88 914.04,179.27"/>
    </edge>
    <edge id=":442_w1" function="walkingarea">
        <lane id=":442_w1_0" index="0" allow="pedestrian" speed="2.78" length="9.40" width="4.00" shape="927.05,177.08 928.86,176.22 931.81,164.09 930.66,162.45 928.35,164.42 926.73,166.57 925.79,168.92 925.53,171.45 925.95,174.17"/>
    </edge>
    <edge id=":442_w2" function="walkingarea">
        <lane id=":442_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.34" width="4.00" shape="925.12,154.61 923.97,152.98 921.55,152.29 919.71,153.07 920.35,154.26 921.09,155.07 921.94,155.52 922.89,155.59 923.95,155.29"/>
    </edge>
    <edge id=":442_w3" function="walkingarea">
        <lane id=":442_w3_0" index="0" allow="pedestrian" speed="2.78" length="9.10" width="4.00" shape="907.92,158.05 906.08,158.83 905.54,171.08 906.81,172.63 908.34,170.99 909.33,169.03 909.79,166.76 909.70,164.17 909.08,161.27"/>
    </edge>
    <edge id=":557_0" function="internal">
        <lane id=":557_0_0" index="0" disallow="pedestrian" speed="11.97" length="16.05" shape="709.87,611.27 704.47,612.91 700.18,615.44 696.99,618.87 696.66,619.54"/>
    </edge>
    <edge id=":557_1" function="internal">
        <lane id=":557_1_0" index="0" disallow="pedestrian" speed="13.89" length="28.49" shape="709.87,611.27 701.46,612.94 695.63,613.79 689.75,613.93 681.20,613.48"/>
        <lane id=":557_1_1" index="1" disallow="pedestrian" speed="13.89" length="28.49" shape="709.23,608.13 701.07,609.76 695.41,610.58 689.70,610.72 681.40,610.29"/>
    </edge>
    <edge id=":557_7" function="internal">
        <lane id=":557_7_0" index="0" disallow="pedestrian" speed="11.97" length="4.04" shape="696.66,619.54 694.90,623.18"/>
    </edge>
    <edge id=":557_3" function="internal">
        <lane id=":557_3_0" index="0" disallow="pedestrian" speed="13.89" length="26.92" shape="681.82,603.90 690.27,604.72 696.55,605.52 702.16,605.78 708.60,604.99"/>
    </edge>
    <edge id=":557_4" function="internal">
        <lane id=":557_4_0" index="0" disallow="pedestrian" speed="9.11" length="4.60" shape="681.61,607.09 686.11,608.04"/>
    </edge>
    <edge id=":557_8" function="internal">
        <lane id=":557_8_0" index="0" disallow="pedestrian" speed="9.11" length="17.66" shape="686.11,608.04 687.81,608.40 691.58,611.35 692.93,615.95 691.85,622.19"/>
    </edge>
    <edge id=":557_5" function="internal">
        <lane id=":557_5_0" index="0" disallow="pedestrian" speed="6.28" length="5.65" shape="685.77,620.21 686.25,617.43 685.65,615.38 685.11,614.96"/>
    </edge>
    <edge id=":557_6" function="internal">
        <lane id=":557_6_0" index="0" disallow="pedestrian" speed="13.79" length="22.86" shape="688.81,621.20 691.64,615.29 695.88,610.62 701.53,607.18 704.76,606.18"/>
    </edge>
    <edge id=":557_9" function="internal">
        <lane id=":557_9_0" index="0" disallow="pedestrian" speed="6.28" length="4.28" shape="685.11,614.96 683.96,614.06 681.20,613.48"/>
    </edge>
    <edge id=":557_10" function="internal">
        <lane id=":557_10_0" index="0" disallow="pedestrian" speed="13.79" length="4.02" shape="704.76,606.18 708.60,604.99"/>
    </edge>
    <edge id=":557_c0" function="crossing" crossingEdges="-743 743">
        <lane id=":557_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="706.32,603.82 708.22,613.23" outlineShape="708.28,603.42 710.19,612.83 706.76,613.75 706.33,613.93 704.33,604.06"/>
    </edge>
    <edge id=":557_c1" function="crossing" crossingEdges="766 -766">
        <lane id=":557_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="683.09,615.21 683.92,602.43" outlineShape="681.09,615.08 681.92,602.30 681.93,602.20 685.91,602.70 685.92,602.56 685.08,615.34 684.52,617.34 684.16,616.39 683.47,615.72 682.45,615.29"/>
    </edge>
    <edge id=":557_c2" function="crossing" crossingEdges="-558 558">
        <lane id=":557_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="697.04,621.77 684.86,617.82" outlineShape="696.42,623.67 684.24,619.72 684.55,618.38 684.52,617.27 684.16,616.39 683.47,615.72 685.48,615.92 697.65,619.86 698.22,620.05 697.58,620.97"/>
    </edge>
    <edge id=":557_w0" function="walkingarea">
        <lane id=":557_w0_0" index="0" allow="pedestrian" speed="2.78" length="10.98" width="4.00" shape="696.42,623.67 698.32,624.29 710.58,614.79 710.19,612.83 706.76,613.75 703.78,615.02 701.26,616.65 699.19,618.64 697.58,620.97"/>
    </edge>
    <edge id=":557_w1" function="walkingarea">
        <lane id=":557_w1_0" index="0" allow="pedestrian" speed="2.78" length="16.94" width="4.00" shape="708.28,603.42 707.89,601.46 682.05,600.31 681.92,602.30 687.55,602.86 691.73,603.55 695.19,604.16 698.63,604.49 702.75,604.31"/>
    </edge>
    <edge id=":557_w2" function="walkingarea">
        <lane id=":557_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.35" width="4.00" shape="681.09,615.08 680.96,617.07 682.34,619.10 684.24,619.72 684.55,618.38 684.52,617.27 684.16,616.39 683.47,615.72 682.45,615.29"/>
    </edge>
    <edge id=":561_w0" function="walkingarea">
        <lane id=":561_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.80" width="2.00" shape="760.27,774.47 759.47,776.31 766.21,760.91 765.41,762.75"/>
    </edge>
    <edge id=":583_0" function="internal">
        <lane id=":583_0_0" index="0" disallow="pedestrian" speed="9.32" length="17.22" shape="652.01,823.59 651.19,829.63 649.71,834.03 647.58,836.78 644.79,837.88"/>
        <lane id=":583_0_1" index="1" disallow="pedestrian" speed="8.63" length="14.66" shape="652.01,823.59 651.26,828.22 649.76,831.62 647.51,833.77 644.51,834.69"/>
    </edge>
    <edge id=":583_2" function="internal">
        <lane id=":583_2_0" index="0" disallow="pedestrian" speed="6.41" length="3.19" shape="643.94,828.32 645.95,827.86 646.90,827.23"/>
    </edge>
    <edge id=":583_3" function="internal">
        <lane id=":583_3_0" index="0" disallow="pedestrian" speed="6.41" length="4.49" shape="646.90,827.23 647.44,826.88 648.39,825.38 648.82,823.36"/>
    </edge>
    <edge id=":583_c0" function="crossing" crossingEdges="-584 584">
        <lane id=":583_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="647.08,825.24 653.46,825.69" outlineShape="647.22,823.24 653.61,823.70 655.12,827.82 655.60,823.84 653.70,823.71 653.32,827.69 646.94,827.23 644.78,826.55 645.60,826.21 646.25,825.71 646.74,825.05 647.06,824.23"/>
    </edge>
    <edge id=":583_w0" function="walkingarea">
        <lane id=":583_w0_0" index="0" allow="pedestrian" speed="2.78" length="12.84" width="4.00" shape="644.93,839.47 645.11,841.46 647.98,840.75 650.40,839.14 652.38,836.65 653.90,833.27 654.98,829.00 655.60,823.84 653.61,823.70 653.06,828.33 652.16,832.16 650.90,835.19 649.27,837.42 647.28,838.85"/>
    </edge>
    <edge id=":583_w1" function="walkingarea">
        <lane id=":583_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.07" width="4.00" shape="647.22,823.24 645.23,823.10 643.63,824.73 643.80,826.72 644.78,826.55 645.60,826.21 646.25,825.71 646.74,825.05 647.06,824.23"/>
    </edge>
    <edge id=":6_0" function="internal">
        <lane id=":6_0_0" index="0" disallow="pedestrian" speed="6.76" length="6.96" shape="519.27,350.27 518.95,348.48 518.18,347.01 516.98,345.88 515.33,345.08"/>
    </edge>
    <edge id=":6_1" function="internal">
        <lane id=":6_1_0" index="0" disallow="pedestrian" speed="9.71" length="15.13" shape="516.36,342.05 521.76,344.10 525.64,346.06 528.00,347.94 528.86,349.74"/>
        <lane id=":6_1_1" index="1" disallow="pedestrian" speed="8.98" length="12.84" shape="516.36,342.05 520.33,343.70 523.21,345.55 524.98,347.63 525.66,349.92"/>
    </edge>
    <edge id=":6_c0" function="crossing" crossingEdges="-7 7">
        <lane id=":6_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="530.35,347.66 517.57,348.36" outlineShape="530.46,349.65 517.58,350.37 517.55,349.47 517.29,348.68 516.88,348.00 516.34,347.42 515.65,346.96 515.31,346.81 517.45,346.37 530.23,345.66 527.82,345.79 528.83,346.60 530.01,348.12"/>
    </edge>
    <edge id=":6_w0" function="walkingarea">
        <lane id=":6_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.01" width="4.00" shape="514.82,346.60 514.18,348.49 515.68,350.47 517.68,350.36 517.55,349.47 517.29,348.68 516.88,348.00 516.34,347.42 515.65,346.96"/>
    </edge>
    <edge id=":6_w1" function="walkingarea">
        <lane id=":6_w1_0" index="0" allow="pedestrian" speed="2.78" length="11.69" width="4.00" shape="530.46,349.65 532.45,349.54 531.95,347.59 530.65,345.69 528.56,343.85 525.67,342.06 521.99,340.33 517.52,338.64 516.88,340.54 520.96,342.05 524.31,343.56 526.93,345.08 528.83,346.60 530.01,348.12"/>
    </edge>
    <edge id=":690_0" function="internal">
        <lane id=":690_0_0" index="0" disallow="pedestrian" speed="6.18" length="10.94" shape="302.85,490.67 300.82,488.14 298.78,487.28 296.71,488.09 294.62,490.58"/>
    </edge>
    <edge id=":690_1" function="internal">
        <lane id=":690_1_0" index="0" disallow="pedestrian" speed="11.62" length="19.35" shape="302.85,490.67 299.67,484.71 297.85,479.71 297.37,475.67 298.25,472.59"/>
    </edge>
    <edge id=":690_2" function="internal">
        <lane id=":690_2_0" index="0" disallow="pedestrian" speed="10.59" length="11.97" shape="301.00,474.22 300.49,476.49 301.09,479.71 302.79,483.89 303.68,485.52"/>
    </edge>
    <edge id=":690_3" function="internal">
        <lane id=":690_3_0" index="0" disallow="pedestrian" speed="13.89" length="17.23" shape="301.00,474.22 291.92,488.87"/>
    </edge>
    <edge id=":690_7" function="internal">
        <lane id=":690_7_0" index="0" disallow="pedestrian" speed="10.59" length="4.00" shape="303.68,485.52 305.60,489.03"/>
    </edge>
    <edge id=":690_4" function="internal">
        <lane id=":690_4_0" index="0" disallow="pedestrian" speed="13.89" length="17.11" shape="286.50,485.46 295.50,470.95"/>
        <lane id=":690_4_1" index="1" disallow="pedestrian" speed="13.89" length="17.11" shape="289.21,487.16 298.25,472.59"/>
    </edge>
    <edge id=":690_6" function="internal">
        <lane id=":690_6_0" index="0" disallow="pedestrian" speed="8.48" length="4.41" shape="289.21,487.16 292.11,483.84"/>
    </edge>
    <edge id=":690_8" function="internal">
        <lane id=":690_8_0" index="0" disallow="pedestrian" speed="8.48" length="17.43" shape="292.11,483.84 293.17,482.62 297.22,481.42 301.37,483.55 305.60,489.03"/>
    </edge>
    <edge id=":690_c0" function="crossing" crossingEdges="778 -778">
        <lane id=":690_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="305.94,486.49 300.45,489.78" outlineShape="306.97,488.21 301.48,491.50 300.58,490.24 299.67,489.48 298.75,489.22 297.83,489.46 299.42,488.06 304.92,484.78 305.11,484.95"/>
    </edge>
    <edge id=":690_c1" function="crossing" crossingEdges="-691 691">
        <lane id=":690_c1_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="293.10,471.85 301.35,476.76" outlineShape="294.12,470.13 302.37,475.04 302.46,475.09 302.05,476.17 302.16,477.73 302.70,479.71 302.81,479.96 292.08,473.57 294.04,470.08 292.41,469.11 283.46,483.54 285.15,484.60 287.28,481.22 292.08,473.57"/>
    </edge>
    <edge id=":690_c2" function="crossing" crossingEdges="780 -780">
        <lane id=":690_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="297.04,489.74 286.21,482.91" outlineShape="295.98,491.43 285.15,484.60 287.28,481.22 298.11,488.05 299.67,489.48 298.75,489.22 297.83,489.46 296.91,490.20"/>
    </edge>
    <edge id=":690_w0" function="walkingarea">
        <lane id=":690_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.36" width="4.00" shape="295.98,491.43 297.67,492.50 299.76,492.52 301.48,491.50 300.58,490.24 299.67,489.48 298.75,489.22 297.83,489.46 296.91,490.20"/>
    </edge>
    <edge id=":690_w1" function="walkingarea">
        <lane id=":690_w1_0" index="0" allow="pedestrian" speed="2.78" length="8.70" width="4.00" shape="306.97,488.21 308.69,487.18 304.09,476.07 302.37,475.04 302.05,476.17 302.16,477.73 302.70,479.71 303.69,482.11 305.11,484.95"/>
    </edge>
    <edge id=":690_w2" function="walkingarea">
        <lane id=":690_w2_0" index="0" allow="pedestrian" speed="2.78" length="10.77" width="4.00" shape="292.08,473.57 294.12,470.13 292.41,469.11 283.46,483.54 285.15,484.60 287.28,481.22"/>
    </edge>
    <edge id=":692_0" function="internal">
        <lane id=":692_0_0" index="0" disallow="pedestrian" speed="10.98" length="12.68" shape="264.93,337.50 260.95,334.25 257.12,332.23 253.98,331.55"/>
    </edge>
    <edge id=":692_1" function="internal">
        <lane id=":692_1_0" index="0" disallow="pedestrian" speed="13.89" length="24.16" shape="264.93,337.50 259.48,332.41 255.93,328.57 253.53,324.07 251.54,317.03"/>
        <lane id=":692_1_1" index="1" disallow="pedestrian" speed="13.89" length="24.16" shape="267.14,335.19 262.09,330.49 258.77,326.96 256.51,322.82 254.66,316.32"/>
    </edge>
    <edge id=":692_3" function="internal">
        <lane id=":692_3_0" index="0" disallow="pedestrian" speed="9.09" length="4.69" shape="267.14,335.19 264.23,331.51"/>
    </edge>
    <edge id=":692_15" function="internal">
        <lane id=":692_15_0" index="0" disallow="pedestrian" speed="10.98" length="4.12" shape="253.98,331.55 253.44,331.43 249.90,331.87"/>
    </edge>
    <edge id=":692_16" function="internal">
        <lane id=":692_16_0" index="0" disallow="pedestrian" speed="9.09" length="18.92" shape="264.23,331.51 262.90,329.81 261.96,324.95 264.31,320.58 269.96,316.72"/>
    </edge>
    <edge id=":692_4" function="internal">
        <lane id=":692_4_0" index="0" disallow="pedestrian" speed="6.22" length="6.09" shape="272.80,322.46 270.32,324.15 269.28,326.07 269.46,326.96"/>
    </edge>
    <edge id=":692_5" function="internal">
        <lane id=":692_5_0" index="0" disallow="pedestrian" speed="13.89" length="24.54" shape="272.80,322.46 266.20,325.74 261.63,327.87 256.91,329.65 249.90,331.87"/>
        <lane id=":692_5_1" index="1" disallow="pedestrian" speed="13.89" length="24.54" shape="271.38,319.59 264.92,322.80 260.45,324.89 255.83,326.64 248.97,328.81"/>
    </edge>
    <edge id=":692_7" function="internal">
        <lane id=":692_7_0" index="0" disallow="pedestrian" speed="8.75" length="7.01" shape="271.38,319.59 264.94,322.05 264.82,322.06"/>
    </edge>
    <edge id=":692_17" function="internal">
        <lane id=":692_17_0" index="0" disallow="pedestrian" speed="6.22" length="4.26" shape="269.46,326.96 269.70,328.20 271.56,330.56"/>
    </edge>
    <edge id=":692_18" function="internal">
        <lane id=":692_18_0" index="0" disallow="pedestrian" speed="8.75" length="13.26" shape="264.82,322.06 260.01,322.33 256.59,320.42 254.66,316.32"/>
    </edge>
    <edge id=":692_8" function="internal">
        <lane id=":692_8_0" index="0" disallow="pedestrian" speed="7.43" length="10.25" shape="257.78,315.62 259.09,318.09 261.55,319.10 265.17,318.64 266.24,318.22"/>
    </edge>
    <edge id=":692_9" function="internal">
        <lane id=":692_9_0" index="0" disallow="pedestrian" speed="13.89" length="21.14" shape="257.78,315.62 259.83,321.08 262.74,324.11 266.62,326.63 271.56,330.56"/>
        <lane id=":692_9_1" index="1" disallow="pedestrian" speed="13.89" length="21.14" shape="257.78,315.62 259.46,321.42 261.58,325.21 264.68,328.52 269.35,332.87"/>
    </edge>
    <edge id=":692_11" function="internal">
        <lane id=":692_11_0" index="0" disallow="pedestrian" speed="9.14" length="3.36" shape="257.78,315.62 257.99,318.97"/>
    </edge>
    <edge id=":692_19" function="internal">
        <lane id=":692_19_0" index="0" disallow="pedestrian" speed="7.43" length="4.01" shape="266.24,318.22 269.96,316.72"/>
    </edge>
    <edge id=":692_20" function="internal">
        <lane id=":692_20_0" index="0" disallow="pedestrian" speed="9.14" length="14.44" shape="257.99,318.97 258.07,320.13 256.69,323.84 253.66,326.73 248.97,328.81"/>
    </edge>
    <edge id=":692_12" function="internal">
        <lane id=":692_12_0" index="0" disallow="pedestrian" speed="7.14" length="6.40" shape="248.04,325.74 250.18,324.62 251.48,322.79 251.78,321.08"/>
    </edge>
    <edge id=":692_13" function="internal">
        <lane id=":692_13_0" index="0" disallow="pedestrian" speed="13.89" length="23.74" shape="248.04,325.74 254.24,323.73 259.23,321.81 264.10,319.59 269.96,316.72"/>
    </edge>
    <edge id=":692_14" function="internal">
        <lane id=":692_14_0" index="0" disallow="pedestrian" speed="12.94" length="4.34" shape="248.04,325.74 252.34,325.13"/>
    </edge>
    <edge id=":692_21" function="internal">
        <lane id=":692_21_0" index="0" disallow="pedestrian" speed="7.14" length="4.08" shape="251.78,321.08 251.93,320.26 251.54,317.03"/>
    </edge>
    <edge id=":692_22" function="internal">
        <lane id=":692_22_0" index="0" disallow="pedestrian" speed="12.94" length="19.22" shape="252.34,325.13 253.31,324.99 258.62,325.93 263.97,328.56 269.35,332.87"/>
    </edge>
    <edge id=":692_c0" function="crossing" crossingEdges="-693 693">
        <lane id=":692_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="271.22,328.02 262.38,337.27" outlineShape="272.66,329.40 263.82,338.66 263.75,338.73 263.82,338.66 261.39,336.54 260.74,336.10 260.93,335.89 269.77,326.64 271.48,325.46 271.12,326.35 271.20,327.30 271.71,328.31"/>
    </edge>
    <edge id=":692_c1" function="crossing" crossingEdges="786 -786">
        <lane id=":692_c1_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="267.46,316.17 271.71,324.78" outlineShape="269.25,315.29 273.50,323.89 272.27,324.64 271.48,325.46 271.12,326.35 271.20,327.30 269.92,325.67 265.66,317.06 265.54,316.81 266.50,316.51"/>
    </edge>
    <edge id=":692_c2" function="crossing" crossingEdges="810 -810">
        <lane id=":692_c2_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="250.42,319.33 259.78,317.21" outlineShape="249.98,317.38 259.34,315.26 259.90,316.49 260.89,317.23 262.32,317.48 260.22,319.16 250.86,321.28 250.13,321.45 250.29,320.68 250.27,319.16"/>
    </edge>
    <edge id=":692_c3" function="crossing" crossingEdges="784 -784">
        <lane id=":692_c3_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="252.28,332.82 249.49,323.63" outlineShape="250.36,333.40 247.58,324.21 248.67,323.71 249.49,322.96 250.02,321.95 250.29,320.68 250.27,319.32 254.47,333.17 252.41,333.04"/>
    </edge>
    <edge id=":692_w0" function="walkingarea">
        <lane id=":692_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.95" width="4.00" shape="250.36,333.40 250.94,335.31 262.44,340.10 263.82,338.66 261.39,336.54 259.03,334.92 256.75,333.80 254.54,333.17 252.41,333.04"/>
    </edge>
    <edge id=":692_w1" function="walkingarea">
        <lane id=":692_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.36" width="4.00" shape="272.66,329.40 274.04,327.95 274.39,325.69 273.50,323.89 272.27,324.64 271.48,325.46 271.12,326.35 271.20,327.30 271.71,328.31"/>
    </edge>
    <edge id=":692_w2" function="walkingarea">
        <lane id=":692_w2_0" index="0" allow="pedestrian" speed="2.78" length="6.24" width="4.00" shape="269.25,315.29 268.36,313.49 261.29,314.82 259.34,315.26 259.90,316.49 260.89,317.23 262.32,317.48 264.19,317.24 266.50,316.51"/>
    </edge>
    <edge id=":692_w3" function="walkingarea">
        <lane id=":692_w3_0" index="0" allow="pedestrian" speed="2.78" length="4.31" width="4.00" shape="249.98,317.38 248.03,317.82 247.00,322.30 247.58,324.21 248.67,323.71 249.49,322.96 250.02,321.95 250.29,320.68 250.27,319.16"/>
    </edge>
    <edge id=":714_0" function="internal">
        <lane id=":714_0_0" index="0" disallow="pedestrian" speed="5.41" length="4.90" shape="405.57,307.79 404.28,307.54 403.15,307.71 402.17,308.29 401.35,309.30"/>
    </edge>
    <edge id=":714_1" function="internal">
        <lane id=":714_1_0" index="0" disallow="pedestrian" speed="7.17" length="9.25" shape="398.62,307.62 400.19,305.72 402.04,304.60 404.17,304.28 406.60,304.76"/>
    </edge>
    <edge id=":714_c0" function="crossing" crossingEdges="-747 747">
        <lane id=":714_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="405.22,302.60 403.16,308.66" outlineShape="407.11,303.24 405.02,309.40 402.71,310.14 404.41,311.20 405.05,309.30 401.26,308.02 403.32,301.96 403.07,302.71 403.20,302.68 405.08,302.74"/>
    </edge>
    <edge id=":714_w0" function="walkingarea">
        <lane id=":714_w0_0" index="0" allow="pedestrian" speed="2.78" length="1.84" width="4.00" shape="402.71,310.14 404.41,311.20 405.05,309.30 404.57,309.18 404.12,309.17 403.71,309.26 403.34,309.45 403.00,309.74"/>
    </edge>
    <edge id=":714_w1" function="walkingarea">
        <lane id=":714_w1_0" index="0" allow="pedestrian" speed="2.78" length="7.83" width="4.00" shape="407.11,303.24 407.75,301.35 405.24,300.73 402.91,300.65 400.78,301.11 398.85,302.11 397.11,303.65 395.56,305.73 397.26,306.78 398.51,305.10 399.92,303.86 401.48,303.05 403.20,302.68 405.08,302.74"/>
    </edge>
    <edge id=":719_w0" function="walkingarea">
        <lane id=":719_w0_0" index="0" allow="pedestrian" speed="2.78" length="11.60" width="2.00" shape="945.98,593.71 943.99,593.92 957.51,592.45 955.52,592.67"/>
    </edge>
    <edge id=":723_w0" function="walkingarea">
        <lane id=":723_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.40" width="2.00" shape="1048.27,553.11 1047.66,555.01 1050.84,545.11 1050.23,547.01"/>
    </edge>
    <edge id=":728_0" function="internal">
        <lane id=":728_0_0" index="0" disallow="pedestrian" speed="13.89" length="7.47" shape="954.22,250.93 952.98,249.01 952.18,247.67 951.45,246.29 950.46,244.24"/>
        <lane id=":728_0_1" index="1" disallow="pedestrian" speed="13.89" length="7.47" shape="956.90,249.18 955.73,247.37 954.97,246.10 954.29,244.79 953.35,242.85"/>
    </edge>
    <edge id=":728_2" function="internal">
        <lane id=":728_2_0" index="0" disallow="pedestrian" speed="13.89" length="7.22" shape="956.23,241.47 957.56,243.09 959.09,243.66 960.70,244.19 962.26,245.69"/>
        <lane id=":728_2_1" index="1" disallow="pedestrian" speed="13.89" length="7.22" shape="956.23,241.47 957.12,243.30 957.76,244.53 958.48,245.72 959.58,247.43"/>
    </edge>
    <edge id=":728_c0" function="crossing" crossingEdges="-917 917">
        <lane id=":728_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="962.51,243.14 951.79,250.12" outlineShape="963.60,244.81 952.88,251.80 952.79,251.85 951.96,250.39 951.30,249.34 950.78,248.46 959.62,242.63 960.49,242.88 961.54,243.15 962.59,243.69"/>
    </edge>
    <edge id=":728_w0" function="walkingarea">
        <lane id=":728_w0_0" index="0" allow="pedestrian" speed="2.78" length="5.42" width="4.00" shape="949.02,244.93 947.22,245.80 947.97,247.36 948.54,248.51 949.04,249.44 949.57,250.35 950.26,251.44 951.20,252.89 952.88,251.80 951.96,250.39 951.30,249.34 950.78,248.46 950.30,247.56 949.75,246.45"/>
    </edge>
    <edge id=":728_w1" function="walkingarea">
        <lane id=":728_w1_0" index="0" allow="pedestrian" speed="2.78" length="4.71" width="4.00" shape="963.60,244.81 965.28,243.72 959.47,239.91 957.67,240.77 958.51,241.99 959.46,242.59 960.49,242.88 961.54,243.15 962.59,243.69"/>
    </edge>
    <edge id=":730_w0" function="walkingarea">
        <lane id=":730_w0_0" index="0" allow="pedestrian" speed="2.78" length="11.60" width="2.00" shape="981.50,126.54 982.65,128.18 974.80,117.07 975.96,118.70"/>
    </edge>
    <edge id=":740_w0" function="walkingarea">
        <lane id=":740_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.80" width="2.00" shape="884.91,70.78 886.76,70.00 871.28,76.54 873.13,75.76"/>
    </edge>
    <edge id=":744_w0" function="walkingarea">
        <lane id=":744_w0_0" index="0" allow="pedestrian" speed="2.78" length="11.60" width="2.00" shape="938.31,616.16 937.98,618.13 940.23,604.72 939.90,606.69"/>
    </edge>
    <edge id=":765_0" function="internal">
        <lane id=":765_0_0" index="0" disallow="pedestrian" speed="10.66" length="14.33" shape="614.20,609.12 611.81,608.41 609.34,606.57 606.78,603.62 604.15,599.54"/>
        <lane id=":765_0_1" index="1" disallow="pedestrian" speed="9.49" length="11.23" shape="614.41,605.93 612.82,605.35 611.04,603.83 609.08,601.36 606.92,597.95"/>
    </edge>
    <edge id=":765_2" function="internal">
        <lane id=":765_2_0" index="0" disallow="pedestrian" speed="7.24" length="6.30" shape="609.70,596.35 610.66,597.66 611.84,598.63 613.22,599.26 614.83,599.54"/>
        <lane id=":765_2_1" index="1" disallow="pedestrian" speed="8.17" length="8.17" shape="609.70,596.35 611.37,599.11 612.74,601.09 613.83,602.30 614.62,602.73"/>
    </edge>
    <edge id=":765_c0" function="crossing" crossingEdges="-766 766">
        <lane id=":765_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="612.94,597.81 612.10,610.59" outlineShape="614.93,597.94 614.10,610.72 610.04,611.47 611.77,612.28 613.97,612.71 614.09,610.82 610.11,610.46 610.94,597.68 611.14,595.64 611.55,596.23 612.08,596.80 612.69,597.26 613.36,597.60 614.11,597.83"/>
    </edge>
    <edge id=":765_w0" function="walkingarea">
        <lane id=":765_w0_0" index="0" allow="pedestrian" speed="2.78" length="10.88" width="4.00" shape="602.77,600.34 601.03,601.34 603.14,604.70 605.27,607.47 607.42,609.65 609.59,611.26 611.77,612.28 613.97,612.71 614.10,610.72 612.24,610.33 610.37,609.40 608.48,607.94 606.59,605.94 604.68,603.41"/>
    </edge>
    <edge id=":765_w1" function="walkingarea">
        <lane id=":765_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.92" width="4.00" shape="614.93,597.94 615.06,595.95 612.82,594.55 611.08,595.55 611.55,596.23 612.08,596.80 612.69,597.26 613.36,597.60 614.11,597.83"/>
    </edge>
    <edge id=":774_w0" function="walkingarea">
        <lane id=":774_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.40" width="2.00" shape="610.02,606.30 610.57,608.22 607.71,598.22 608.26,600.14"/>
    </edge>
    <edge id=":777_w0" function="walkingarea">
        <lane id=":777_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.40" width="2.00" shape="359.78,588.99 358.07,590.02 366.99,584.68 365.28,585.71"/>
    </edge>
    <edge id=":779_0" function="internal">
        <lane id=":779_0_0" index="0" disallow="pedestrian" speed="9.12" length="24.63" shape="256.72,550.69 252.50,555.31 247.93,556.32 243.01,553.72 237.74,547.52"/>
    </edge>
    <edge id=":779_1" function="internal">
        <lane id=":779_1_0" index="0" disallow="pedestrian" speed="6.20" length="10.64" shape="240.39,545.72 242.48,548.03 244.55,548.78 246.59,547.96 248.60,545.57"/>
        <lane id=":779_1_1" index="1" disallow="pedestrian" speed="7.05" length="14.16" shape="240.39,545.72 243.39,549.22 246.21,550.65 248.85,550.00 251.31,547.28"/>
    </edge>
    <edge id=":779_c0" function="crossing" crossingEdges="-780 780">
        <lane id=":779_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="246.18,546.41 257.01,553.24" outlineShape="247.25,544.72 258.08,551.55 256.62,555.35 259.77,552.61 258.16,551.60 255.94,554.93 245.12,548.10 243.59,546.66 244.52,546.88 245.44,546.63 246.35,545.91"/>
    </edge>
    <edge id=":779_w0" function="walkingarea">
        <lane id=":779_w0_0" index="0" allow="pedestrian" speed="2.78" length="15.87" width="4.00" shape="236.42,548.42 234.77,549.54 237.95,552.67 242.35,555.00 247.36,556.35 252.35,556.52 256.69,555.33 259.77,552.61 258.08,551.55 255.41,553.88 251.65,554.82 247.33,554.56 242.99,553.28 239.18,551.17"/>
    </edge>
    <edge id=":779_w1" function="walkingarea">
        <lane id=":779_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.45" width="4.00" shape="247.25,544.72 245.56,543.65 243.37,543.69 241.71,544.82 242.66,545.98 243.59,546.66 244.52,546.88 245.44,546.63 246.35,545.91"/>
    </edge>
    <edge id=":783_0" function="internal">
        <lane id=":783_0_0" index="0" disallow="pedestrian" speed="12.48" length="15.90" shape="138.06,372.80 135.31,368.59 131.76,365.39 127.42,363.20 126.22,362.92"/>
    </edge>
    <edge id=":783_1" function="internal">
        <lane id=":783_1_0" index="0" disallow="pedestrian" speed="13.89" length="25.55" shape="138.06,372.80 135.10,366.67 132.71,361.20 130.53,355.65 128.21,349.25"/>
    </edge>
    <edge id=":783_2" function="internal">
        <lane id=":783_2_0" index="0" disallow="pedestrian" speed="8.77" length="6.59" shape="138.06,372.80 136.18,367.37 136.24,366.53"/>
    </edge>
    <edge id=":783_12" function="internal">
        <lane id=":783_12_0" index="0" disallow="pedestrian" speed="12.48" length="4.02" shape="126.22,362.92 122.30,362.02"/>
    </edge>
    <edge id=":783_13" function="internal">
        <lane id=":783_13_0" index="0" disallow="pedestrian" speed="8.77" length="12.90" shape="136.24,366.53 136.48,363.00 138.98,359.67 143.66,357.40"/>
    </edge>
    <edge id=":783_3" function="internal">
        <lane id=":783_3_0" index="0" disallow="pedestrian" speed="6.67" length="6.33" shape="145.51,363.52 142.45,364.85 140.67,366.61 140.56,367.08"/>
    </edge>
    <edge id=":783_4" function="internal">
        <lane id=":783_4_0" index="0" disallow="pedestrian" speed="13.89" length="23.64" shape="145.51,363.52 138.59,364.88 133.45,364.49 128.55,363.24 122.30,362.02"/>
    </edge>
    <edge id=":783_5" function="internal">
        <lane id=":783_5_0" index="0" disallow="pedestrian" speed="10.07" length="5.55" shape="144.58,360.46 139.36,361.03 139.08,360.93"/>
    </edge>
    <edge id=":783_14" function="internal">
        <lane id=":783_14_0" index="0" disallow="pedestrian" speed="6.67" length="4.45" shape="140.56,367.08 140.16,368.78 140.92,371.37"/>
    </edge>
    <edge id=":783_15" function="internal">
        <lane id=":783_15_0" index="0" disallow="pedestrian" speed="10.07" length="16.73" shape="139.08,360.93 134.90,359.35 131.18,355.43 128.21,349.25"/>
    </edge>
    <edge id=":783_6" function="internal">
        <lane id=":783_6_0" index="0" disallow="pedestrian" speed="8.39" length="10.01" shape="134.25,347.11 136.41,352.20 138.70,355.61 139.00,355.83"/>
    </edge>
    <edge id=":783_7" function="internal">
        <lane id=":783_7_0" index="0" disallow="pedestrian" speed="13.89" length="25.23" shape="134.25,347.11 136.43,354.64 137.48,360.33 138.58,365.47 140.92,371.37"/>
    </edge>
    <edge id=":783_8" function="internal">
        <lane id=":783_8_0" index="0" disallow="pedestrian" speed="8.48" length="5.64" shape="131.23,348.18 132.47,353.68"/>
    </edge>
    <edge id=":783_16" function="internal">
        <lane id=":783_16_0" index="0" disallow="pedestrian" speed="8.39" length="5.14" shape="139.00,355.83 141.12,357.35 143.66,357.40"/>
    </edge>
    <edge id=":783_17" function="internal">
        <lane id=":783_17_0" index="0" disallow="pedestrian" speed="8.48" length="16.10" shape="132.47,353.68 132.75,354.89 131.76,359.44 128.28,361.82 122.30,362.02"/>
    </edge>
    <edge id=":783_9" function="internal">
        <lane id=":783_9_0" index="0" disallow="pedestrian" speed="6.18" length="6.67" shape="123.07,355.67 126.30,355.62 128.23,354.53 128.59,353.36"/>
    </edge>
    <edge id=":783_10" function="internal">
        <lane id=":783_10_0" index="0" disallow="pedestrian" speed="13.89" length="21.00" shape="123.07,355.67 129.27,356.87 133.62,358.09 137.84,358.53 143.66,357.40"/>
    </edge>
    <edge id=":783_11" function="internal">
        <lane id=":783_11_0" index="0" disallow="pedestrian" speed="13.40" length="8.03" shape="122.68,358.84 128.61,360.21 130.35,361.09"/>
    </edge>
    <edge id=":783_18" function="internal">
        <lane id=":783_18_0" index="0" disallow="pedestrian" speed="6.18" length="4.22" shape="128.59,353.36 128.87,352.41 128.21,349.25"/>
    </edge>
    <edge id=":783_19" function="internal">
        <lane id=":783_19_0" index="0" disallow="pedestrian" speed="13.40" length="15.06" shape="130.35,361.09 133.62,362.75 137.72,366.47 140.92,371.37"/>
    </edge>
    <edge id=":783_c0" function="crossing" crossingEdges="1162 -1162">
        <lane id=":783_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="141.46,368.87 135.73,371.73" outlineShape="142.44,370.61 136.54,373.56 135.02,370.83 134.43,370.14 134.84,369.94 140.56,367.08 142.87,366.67 142.28,367.30 141.89,368.30 141.91,369.41"/>
    </edge>
    <edge id=":783_c1" function="crossing" crossingEdges="-784 784">
        <lane id=":783_c1_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="141.28,356.45 144.06,365.63" outlineShape="143.19,355.87 145.98,365.05 144.33,365.68 143.10,366.43 142.43,367.14 142.15,366.21 139.36,357.03 139.62,354.27 140.70,355.34 141.95,355.92"/>
    </edge>
    <edge id=":783_c2" function="crossing" crossingEdges="1142 -1142">
        <lane id=":783_c2_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="127.37,351.67 136.42,348.46" outlineShape="126.71,349.78 135.75,346.57 136.99,349.73 137.26,350.28 137.09,350.34 128.04,353.55 125.95,353.88 126.72,353.32 127.10,352.45 127.10,351.27"/>
    </edge>
    <edge id=":783_c3" function="crossing" crossingEdges="1148 -1148">
        <lane id=":783_c3_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="124.09,363.85 125.25,354.32" outlineShape="122.10,363.61 123.26,354.08 123.27,353.98 123.26,354.08 124.80,354.14 125.95,353.88 126.72,353.32 127.10,352.45 127.23,354.56 126.07,364.09 126.03,364.47 125.34,364.23"/>
    </edge>
    <edge id=":783_w0" function="walkingarea">
        <lane id=":783_w0_0" index="0" allow="pedestrian" speed="2.78" length="11.01" width="4.00" shape="122.10,363.61 121.86,365.60 134.84,374.41 136.63,373.52 135.02,370.83 133.09,368.56 130.83,366.71 128.25,365.26 125.34,364.23"/>
    </edge>
    <edge id=":783_w1" function="walkingarea">
        <lane id=":783_w1_0" index="0" allow="pedestrian" speed="2.78" length="4.01" width="4.00" shape="142.35,370.65 144.14,369.76 146.56,366.97 145.98,365.05 144.33,365.68 143.10,366.43 142.28,367.30 141.89,368.30 141.91,369.41"/>
    </edge>
    <edge id=":783_w2" function="walkingarea">
        <lane id=":783_w2_0" index="0" allow="pedestrian" speed="2.78" length="7.47" width="4.00" shape="143.19,355.87 142.61,353.95 137.64,345.91 135.75,346.57 136.99,349.73 138.22,352.24 139.46,354.11 140.70,355.34 141.95,355.92"/>
    </edge>
    <edge id=":783_w3" function="walkingarea">
        <lane id=":783_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.36" width="4.00" shape="126.71,349.78 124.82,350.45 123.50,352.09 123.26,354.08 124.80,354.14 125.95,353.88 126.72,353.32 127.10,352.45 127.10,351.27"/>
    </edge>
    <edge id=":785_0" function="internal">
        <lane id=":785_0_0" index="0" disallow="pedestrian" speed="13.89" length="16.73" shape="389.90,261.95 386.03,265.23 383.28,267.38 380.32,269.21 375.81,271.52"/>
        <lane id=":785_0_1" index="1" disallow="pedestrian" speed="13.89" length="16.73" shape="387.83,259.51 384.14,262.64 381.52,264.70 378.69,266.44 374.39,268.65"/>
    </edge>
    <edge id=":785_2" function="internal">
        <lane id=":785_2_0" index="0" disallow="pedestrian" speed="7.80" length="4.67" shape="387.83,259.51 383.88,261.99"/>
    </edge>
    <edge id=":785_7" function="internal">
        <lane id=":785_7_0" index="0" disallow="pedestrian" speed="7.80" length="11.96" shape="383.88,261.99 383.78,262.05 380.27,262.37 377.30,260.47 374.87,256.35"/>
    </edge>
    <edge id=":785_3" function="internal">
        <lane id=":785_3_0" index="0" disallow="pedestrian" speed="6.24" length="10.18" shape="377.82,255.13 379.31,257.66 381.13,258.82 383.28,258.62 385.77,257.06"/>
    </edge>
    <edge id=":785_4" function="internal">
        <lane id=":785_4_0" index="0" disallow="pedestrian" speed="8.58" length="15.63" shape="377.82,255.13 379.13,259.66 378.99,263.42 377.41,266.42 374.39,268.65"/>
    </edge>
    <edge id=":785_5" function="internal">
        <lane id=":785_5_0" index="0" disallow="pedestrian" speed="7.21" length="6.67" shape="372.97,265.79 374.89,264.31 375.85,262.24 375.84,260.28"/>
    </edge>
    <edge id=":785_6" function="internal">
        <lane id=":785_6_0" index="0" disallow="pedestrian" speed="13.89" length="15.56" shape="372.97,265.79 377.07,263.68 379.75,262.01 382.25,260.05 385.77,257.06"/>
    </edge>
    <edge id=":785_8" function="internal">
        <lane id=":785_8_0" index="0" disallow="pedestrian" speed="7.21" length="4.07" shape="375.84,260.28 375.84,259.59 374.87,256.35"/>
    </edge>
    <edge id=":785_c0" function="crossing" crossingEdges="1166 -1166">
        <lane id=":785_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="383.21,257.13 389.41,264.46" outlineShape="384.73,255.84 390.93,263.17 388.10,265.58 387.88,265.76 381.68,258.42 380.71,256.61 381.57,257.04 382.52,257.06 383.58,256.65"/>
    </edge>
    <edge id=":785_c1" function="crossing" crossingEdges="1220 -1220">
        <lane id=":785_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="374.15,258.81 380.07,256.37" outlineShape="373.39,256.96 379.30,254.52 379.96,255.77 380.71,256.62 381.57,257.04 382.52,257.06 380.83,258.22 374.91,260.66 374.29,260.92 374.30,260.31 374.01,258.74"/>
    </edge>
    <edge id=":785_c2" function="crossing" crossingEdges="-786 786">
        <lane id=":785_c2_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="378.31,272.07 374.05,263.47" outlineShape="376.52,272.96 372.26,264.35 373.26,263.67 373.93,262.77 374.28,261.65 374.29,260.77 375.85,262.58 380.10,271.18 379.83,271.28"/>
    </edge>
    <edge id=":785_w0" function="walkingarea">
        <lane id=":785_w0_0" index="0" allow="pedestrian" speed="2.78" length="11.13" width="4.00" shape="376.52,272.96 377.40,274.75 380.81,273.03 383.29,271.67 385.26,270.40 387.13,268.99 389.31,267.17 392.23,264.70 390.93,263.17 388.10,265.58 385.98,267.35 384.16,268.73 382.25,269.95 379.83,271.28"/>
    </edge>
    <edge id=":785_w1" function="walkingarea">
        <lane id=":785_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.35" width="4.00" shape="384.73,255.84 383.44,254.31 381.15,253.76 379.30,254.52 379.96,255.77 380.71,256.62 381.57,257.04 382.52,257.06 383.58,256.65"/>
    </edge>
    <edge id=":785_w2" function="walkingarea">
        <lane id=":785_w2_0" index="0" allow="pedestrian" speed="2.78" length="4.47" width="4.00" shape="373.39,256.96 371.54,257.73 371.38,262.56 372.26,264.35 373.26,263.67 373.93,262.77 374.28,261.65 374.30,260.31 374.01,258.74"/>
    </edge>
    <edge id=":809_0" function="internal">
        <lane id=":809_0_0" index="0" disallow="pedestrian" speed="9.71" length="9.11" shape="227.67,211.58 227.18,209.29 226.66,207.70 225.72,206.40 223.94,204.98"/>
        <lane id=":809_0_1" index="1" disallow="pedestrian" speed="11.04" length="9.11" shape="230.79,210.88 230.12,207.90 229.39,205.85 228.11,204.19 225.76,202.35"/>
    </edge>
    <edge id=":809_2" function="internal">
        <lane id=":809_2_0" index="0" disallow="pedestrian" speed="7.97" length="3.89" shape="230.79,210.88 230.49,207.20 230.55,207.01"/>
    </edge>
    <edge id=":809_7" function="internal">
        <lane id=":809_7_0" index="0" disallow="pedestrian" speed="7.97" length="9.66" shape="230.55,207.01 231.42,204.25 233.57,202.04 236.96,200.57"/>
    </edge>
    <edge id=":809_3" function="internal">
        <lane id=":809_3_0" index="0" disallow="pedestrian" speed="6.46" length="8.57" shape="237.81,203.65 235.67,204.59 234.31,205.98 233.72,207.84 233.91,210.17"/>
    </edge>
    <edge id=":809_4" function="internal">
        <lane id=":809_4_0" index="0" disallow="pedestrian" speed="10.81" length="12.52" shape="237.81,203.65 234.34,204.32 231.18,204.33 228.31,203.67 225.76,202.35"/>
    </edge>
    <edge id=":809_5" function="internal">
        <lane id=":809_5_0" index="0" disallow="pedestrian" speed="9.58" length="5.67" shape="227.57,199.71 229.50,200.69 231.71,201.16 232.96,201.14"/>
    </edge>
    <edge id=":809_6" function="internal">
        <lane id=":809_6_0" index="0" disallow="pedestrian" speed="12.22" length="12.73" shape="227.57,199.71 230.50,201.97 232.13,204.00 233.06,206.51 233.91,210.17"/>
    </edge>
    <edge id=":809_8" function="internal">
        <lane id=":809_8_0" index="0" disallow="pedestrian" speed="9.58" length="4.05" shape="232.96,201.14 234.19,201.12 236.96,200.57"/>
    </edge>
    <edge id=":809_c0" function="crossing" crossingEdges="-810 810">
        <lane id=":809_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="235.03,207.87 225.67,209.98" outlineShape="235.48,209.82 226.11,211.94 225.82,210.56 225.59,209.49 225.30,208.63 224.98,208.09 225.23,208.03 234.59,205.91 236.79,205.85 236.34,206.15 235.76,206.85 235.42,207.69 235.32,208.68"/>
    </edge>
    <edge id=":809_c1" function="crossing" crossingEdges="-1557 1557">
        <lane id=":809_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="234.60,199.56 236.31,205.73" outlineShape="236.53,199.03 238.24,205.19 237.17,205.60 236.34,206.15 235.76,206.85 235.42,207.69 235.37,208.23 234.38,206.26 232.67,200.10 232.53,199.58 233.37,199.58 234.89,199.40"/>
    </edge>
    <edge id=":809_c2" function="crossing" crossingEdges="1565 -1565">
        <lane id=":809_c2_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="224.68,207.43 230.13,199.53" outlineShape="223.03,206.30 228.48,198.39 228.54,198.31 228.48,198.39 229.53,198.98 230.69,199.37 231.97,199.57 232.52,199.58 225.61,209.61 225.59,209.49 225.30,208.63 224.85,207.87 224.13,207.13"/>
    </edge>
    <edge id=":809_w0" function="walkingarea">
        <lane id=":809_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.66" width="4.00" shape="223.03,206.30 221.90,207.95 224.16,212.38 226.11,211.94 225.82,210.56 225.59,209.49 225.30,208.63 224.85,207.87 224.13,207.13"/>
    </edge>
    <edge id=":809_w1" function="walkingarea">
        <lane id=":809_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.12" width="4.00" shape="235.48,209.82 237.43,209.37 238.77,207.12 238.24,205.19 237.17,205.60 236.34,206.15 235.76,206.85 235.42,207.69 235.32,208.68"/>
    </edge>
    <edge id=":809_w2" function="walkingarea">
        <lane id=":809_w2_0" index="0" allow="pedestrian" speed="2.78" length="4.73" width="4.00" shape="236.53,199.03 235.99,197.10 229.61,196.75 228.48,198.39 229.53,198.98 230.69,199.37 231.97,199.57 233.37,199.58 234.89,199.40"/>
    </edge>
    <edge id=":82_0" function="internal">
        <lane id=":82_0_0" index="0" disallow="pedestrian" speed="13.89" length="16.26" shape="478.73,565.14 477.61,560.42 476.99,557.10 475.93,553.99 473.46,549.93"/>
    </edge>
    <edge id=":82_1" function="internal">
        <lane id=":82_1_0" index="0" disallow="pedestrian" speed="9.01" length="2.70" shape="481.80,564.24 481.62,561.54"/>
    </edge>
    <edge id=":82_6" function="internal">
        <lane id=":82_6_0" index="0" disallow="pedestrian" speed="9.01" length="11.45" shape="481.62,561.54 481.61,561.40 482.70,558.57 485.07,555.76 488.72,552.95"/>
    </edge>
    <edge id=":82_2" function="internal">
        <lane id=":82_2_0" index="0" disallow="pedestrian" speed="6.85" length="7.85" shape="490.47,555.63 488.89,556.99 487.94,558.57 487.63,560.39 487.95,562.45"/>
    </edge>
    <edge id=":82_3" function="internal">
        <lane id=":82_3_0" index="0" disallow="pedestrian" speed="9.58" length="20.18" shape="490.47,555.63 486.08,557.45 481.78,557.10 477.57,554.60 473.46,549.93"/>
    </edge>
    <edge id=":82_4" function="internal">
        <lane id=":82_4_0" index="0" disallow="pedestrian" speed="8.37" length="10.90" shape="476.07,548.08 479.24,551.75 482.41,553.79 484.67,554.08"/>
    </edge>
    <edge id=":82_5" function="internal">
        <lane id=":82_5_0" index="0" disallow="pedestrian" speed="13.89" length="17.78" shape="476.07,548.08 479.25,552.31 481.46,555.24 483.17,558.40 484.87,563.34"/>
    </edge>
    <edge id=":82_7" function="internal">
        <lane id=":82_7_0" index="0" disallow="pedestrian" speed="8.37" length="4.28" shape="484.67,554.08 485.57,554.19 488.72,552.95"/>
    </edge>
    <edge id=":82_c0" function="crossing" crossingEdges="90 -90">
        <lane id=":82_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="488.92,560.08 476.63,563.66" outlineShape="489.48,562.00 477.19,565.58 476.38,562.34 476.26,561.69 490.70,557.48 490.51,557.62 489.89,558.34 489.48,559.14 489.27,560.02 489.27,560.97"/>
    </edge>
    <edge id=":82_c1" function="crossing" crossingEdges="-83 83">
        <lane id=":82_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="486.17,552.71 489.67,558.07" outlineShape="487.84,551.61 491.34,556.97 490.51,557.62 489.89,558.34 489.48,559.14 489.27,560.02 489.27,560.97 489.32,561.20 483.54,552.34 484.46,552.57 486.16,552.40"/>
    </edge>
    <edge id=":82_c2" function="crossing" crossingEdges="-85 85">
        <lane id=":82_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="473.31,552.49 478.53,548.79" outlineShape="472.15,550.86 477.38,547.16 479.19,549.43 480.01,550.19 474.24,554.28 473.94,553.63"/>
    </edge>
    <edge id=":82_w0" function="walkingarea">
        <lane id=":82_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.73" width="4.00" shape="472.15,550.86 470.52,552.01 475.27,566.14 477.19,565.58 476.38,562.34 475.92,559.86 475.54,557.80 474.97,555.84 473.94,553.63"/>
    </edge>
    <edge id=":82_w1" function="walkingarea">
        <lane id=":82_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.04" width="4.00" shape="489.48,562.00 491.40,561.44 492.43,558.65 491.34,556.97 490.51,557.62 489.89,558.34 489.48,559.14 489.27,560.02 489.27,560.97"/>
    </edge>
    <edge id=":82_w2" function="walkingarea">
        <lane id=":82_w2_0" index="0" allow="pedestrian" speed="2.78" length="7.02" width="4.00" shape="487.84,551.61 486.75,549.94 479.01,546.00 477.38,547.16 479.19,549.43 480.97,551.08 482.73,552.13 484.46,552.57 486.16,552.40"/>
    </edge>
    <edge id=":89_0" function="internal">
        <lane id=":89_0_0" index="0" disallow="pedestrian" speed="13.89" length="16.87" shape="506.44,642.16 503.64,637.89 501.15,635.26 498.97,632.51 497.05,627.89"/>
        <lane id=":89_0_1" index="1" disallow="pedestrian" speed="13.89" length="16.87" shape="506.44,642.16 504.17,637.83 502.71,634.81 501.54,631.66 500.12,626.99"/>
    </edge>
    <edge id=":89_2" function="internal">
        <lane id=":89_2_0" index="0" disallow="pedestrian" speed="8.52" length="4.03" shape="506.44,642.16 505.23,638.32"/>
    </edge>
    <edge id=":89_8" function="internal">
        <lane id=":89_8_0" index="0" disallow="pedestrian" speed="8.52" length="14.73" shape="505.23,638.32 505.02,637.66 505.88,633.91 509.01,630.91 514.42,628.67"/>
    </edge>
    <edge id=":89_3" function="internal">
        <lane id=":89_3_0" index="0" disallow="pedestrian" speed="6.31" length="9.75" shape="515.30,631.74 512.79,632.87 511.42,634.49 511.19,636.60 512.11,639.20"/>
    </edge>
    <edge id=":89_4" function="internal">
        <lane id=":89_4_0" index="0" disallow="pedestrian" speed="8.94" length="17.90" shape="515.30,631.74 509.58,632.81 505.14,632.38 501.99,630.44 500.12,626.99"/>
    </edge>
    <edge id=":89_5" function="internal">
        <lane id=":89_5_0" index="0" disallow="pedestrian" speed="6.85" length="5.94" shape="506.26,625.20 507.36,627.42 509.08,628.74 510.35,628.96"/>
    </edge>
    <edge id=":89_6" function="internal">
        <lane id=":89_6_0" index="0" disallow="pedestrian" speed="13.89" length="15.54" shape="506.26,625.20 507.58,629.51 508.66,632.41 510.01,635.20 512.11,639.20"/>
        <lane id=":89_6_1" index="1" disallow="pedestrian" speed="13.89" length="15.54" shape="503.19,626.09 504.56,630.59 505.69,633.61 507.09,636.51 509.27,640.68"/>
    </edge>
    <edge id=":89_9" function="internal">
        <lane id=":89_9_0" index="0" disallow="pedestrian" speed="6.85" length="4.13" shape="510.35,628.96 511.44,629.16 514.42,628.67"/>
    </edge>
    <edge id=":89_c0" function="crossing" crossingEdges="226 -226">
        <lane id=":89_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="512.60,636.68 504.09,641.14" outlineShape="513.53,638.45 505.02,642.91 503.08,639.73 502.90,639.50 503.17,639.36 511.67,634.91 513.69,634.33 513.59,634.40 513.05,635.19 512.85,636.12 513.01,637.21"/>
    </edge>
    <edge id=":89_c1" function="crossing" crossingEdges="775 -775">
        <lane id=":89_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="512.06,627.68 513.82,633.83" outlineShape="513.98,627.13 515.74,633.28 514.49,633.76 513.59,634.40 513.05,635.19 512.85,636.12 512.87,636.24 511.90,634.38 510.14,628.23 509.85,627.22 511.04,627.51 512.40,627.46"/>
    </edge>
    <edge id=":89_c2" function="crossing" crossingEdges="-90 90">
        <lane id=":89_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="496.07,630.25 508.36,626.67" outlineShape="495.51,628.33 507.80,624.75 508.28,625.88 508.98,626.71 509.90,627.26 510.96,627.49 508.92,628.59 496.63,632.17 496.96,632.08 496.78,631.78"/>
    </edge>
    <edge id=":89_w0" function="walkingarea">
        <lane id=":89_w0_0" index="0" allow="pedestrian" speed="2.78" length="11.12" width="4.00" shape="495.51,628.33 493.59,628.89 494.89,632.42 496.29,634.81 497.81,636.61 499.47,638.36 501.27,640.58 503.25,643.83 505.02,642.91 503.08,639.73 501.30,637.56 499.67,635.86 498.16,634.11 496.78,631.78"/>
    </edge>
    <edge id=":89_w1" function="walkingarea">
        <lane id=":89_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.34" width="4.00" shape="513.53,638.45 515.30,637.53 516.29,635.20 515.74,633.28 514.49,633.76 513.59,634.40 513.05,635.19 512.85,636.12 513.01,637.21"/>
    </edge>
    <edge id=":89_w2" function="walkingarea">
        <lane id=":89_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.92" width="4.00" shape="513.98,627.13 513.43,625.20 509.72,624.19 507.80,624.75 508.28,625.88 508.98,626.71 509.90,627.26 511.04,627.51 512.40,627.46"/>
    </edge>

    <edge id="-1031" from="1030" to="241" priority="-1">
        <lane id="-1031_0" index="0" allow="pedestrian" speed="13.89" length="136.86" width="2.00" shape="400.82,872.12 532.87,836.14"/>
        <lane id="-1031_1" index="1" disallow="pedestrian" speed="13.89" length="136.86" shape="401.51,874.63 533.56,838.65"/>
        <lane id="-1031_2" index="2" disallow="pedestrian" speed="13.89" length="136.86" shape="402.35,877.72 534.40,841.74"/>
    </edge>
    <edge id="-11" from="10" to="1" priority="-1">
        <lane id="-11_0" index="0" allow="pedestrian" speed="13.89" length="55.67" width="2.00" shape="548.79,507.31 526.51,456.29"/>
        <lane id="-11_1" index="1" disallow="pedestrian" speed="13.89" length="55.67" shape="551.17,506.27 528.89,455.25"/>
        <lane id="-11_2" index="2" disallow="pedestrian" speed="13.89" length="55.67" shape="554.11,504.99 531.82,453.97"/>
    </edge>
    <edge id="-1142" from="1141" to="783" priority="-1">
        <lane id="-1142_0" index="0" allow="pedestrian" speed="13.89" length="108.72" width="2.00" shape="100.36,243.77 136.70,346.24"/>
        <lane id="-1142_1" index="1" disallow="pedestrian" speed="13.89" length="108.72" shape="97.91,244.64 134.25,347.11"/>
        <lane id="-1142_2" index="2" disallow="pedestrian" speed="13.89" length="108.72" shape="94.90,245.71 131.23,348.18"/>
    </edge>
    <edge id="-1148" from="1147" to="783" priority="-1">
        <lane id="-1148_0" index="0" allow="pedestrian" speed="13.89" length="123.39" width="2.00" shape="0.89,338.19 123.38,353.09"/>
        <lane id="-1148_1" index="1" disallow="pedestrian" speed="13.89" length="123.39" shape="0.58,340.78 123.07,355.67"/>
        <lane id="-1148_2" index="2" disallow="pedestrian" speed="13.89" length="123.39" shape="0.19,343.95 122.68,358.84"/>
    </edge>
    <edge id="-1162" from="1161" to="783" priority="-1">
        <lane id="-1162_0" index="0" allow="pedestrian" speed="13.89" length="106.78" width="2.00" shape="183.46,469.48 135.73,373.96"/>
        <lane id="-1162_1" index="1" disallow="pedestrian" speed="13.89" length="106.78" shape="185.79,468.32 138.06,372.80"/>
    </edge>
    <edge id="-1166" from="1165" to="785" priority="-1">
        <lane id="-1166_0" index="0" allow="pedestrian" speed="13.89" length="96.94" width="2.00" shape="465.59,201.32 391.58,263.93"/>
        <lane id="-1166_1" index="1" disallow="pedestrian" speed="13.89" length="96.94" shape="463.91,199.34 389.90,261.95"/>
        <lane id="-1166_2" index="2" disallow="pedestrian" speed="13.89" length="96.94" shape="461.84,196.90 387.83,259.51"/>
    </edge>
    <edge id="-1220" from="1219" to="785" priority="-1">
        <lane id="-1220_0" index="0" allow="pedestrian" speed="13.89" length="81.26" width="2.00" shape="349.20,179.03 380.23,254.14"/>
        <lane id="-1220_1" index="1" disallow="pedestrian" speed="13.89" length="81.26" shape="346.80,180.02 377.82,255.13"/>
    </edge>
    <edge id="-1443" from="1161" to="779" priority="-1">
        <lane id="-1443_0" index="0" allow="pedestrian" speed="13.89" length="73.75" width="2.00" shape="201.05,483.28 242.54,544.26"/>
        <lane id="-1443_1" index="1" disallow="pedestrian" speed="13.89" length="73.75" shape="198.90,484.74 240.39,545.72"/>
    </edge>
    <edge id="-1454" from="1453" to="1161" priority="-1">
        <lane id="-1454_0" index="0" allow="pedestrian" speed="13.89" length="63.98" width="2.00" shape="119.52,488.02 181.75,473.15"/>
        <lane id="-1454_1" index="1" disallow="pedestrian" speed="13.89" length="63.98" shape="120.13,490.55 182.35,475.68"/>
        <lane id="-1454_2" index="2" disallow="pedestrian" speed="13.89" length="63.98" shape="120.87,493.66 183.10,478.79"/>
    </edge>
    <edge id="-1557" from="809" to="1219" priority="-1">
        <lane id="-1557_0" index="0" allow="pedestrian" speed="13.89" length="102.61" width="2.00" shape="236.26,198.06 335.14,170.65"/>
        <lane id="-1557_1" index="1" disallow="pedestrian" speed="13.89" length="102.61" shape="236.96,200.57 335.84,173.15"/>
    </edge>
    <edge id="-1559" from="1558" to="1219" priority="-1">
        <lane id="-1559_0" index="0" allow="pedestrian" speed="13.89" length="109.37" width="2.00" shape="393.88,71.85 350.58,172.28"/>
        <lane id="-1559_1" index="1" disallow="pedestrian" speed="13.89" length="109.37" shape="391.50,70.82 348.19,171.25"/>
        <lane id="-1559_2" index="2" disallow="pedestrian" speed="13.89" length="109.37" shape="388.56,69.55 345.26,169.98"/>
    </edge>
    <edge id="-1565" from="1564" to="809" priority="-1">
        <lane id="-1565_0" index="0" allow="pedestrian" speed="13.89" length="76.58" width="2.00" shape="165.98,154.13 229.05,197.57"/>
        <lane id="-1565_1" index="1" disallow="pedestrian" speed="13.89" length="76.58" shape="164.51,156.27 227.57,199.71"/>
    </edge>
    <edge id="-1589" from="1588" to="1453" priority="-1">
        <lane id="-1589_0" index="0" allow="pedestrian" speed="13.89" length="100.36" width="2.00" shape="118.13,609.70 109.13,509.74"/>
        <lane id="-1589_1" index="1" disallow="pedestrian" speed="13.89" length="100.36" shape="120.72,609.46 111.72,509.51"/>
    </edge>
    <edge id="-1595" from="1594" to="1453" priority="-1">
        <lane id="-1595_0" index="0" allow="pedestrian" speed="13.89" length="76.37" width="2.00" shape="50.34,436.00 107.10,487.10"/>
        <lane id="-1595_1" index="1" disallow="pedestrian" speed="13.89" length="76.37" shape="48.60,437.93 105.36,489.03"/>
    </edge>
    <edge id="-1679" from="1678" to="1453" priority="-1">
        <lane id="-1679_0" index="0" allow="pedestrian" speed="13.89" length="91.25" width="2.00" shape="14.90,527.95 100.75,497.04"/>
        <lane id="-1679_1" index="1" disallow="pedestrian" speed="13.89" length="91.25" shape="15.78,530.39 101.63,499.49"/>
    </edge>
    <edge id="-1687" from="1686" to="1165" priority="-1">
        <lane id="-1687_0" index="0" allow="pedestrian" speed="13.89" length="63.20" width="2.00" shape="512.66,244.98 466.92,201.36"/>
        <lane id="-1687_1" index="1" disallow="pedestrian" speed="13.89" length="63.20" shape="514.46,243.09 468.72,199.48"/>
        <lane id="-1687_2" index="2" disallow="pedestrian" speed="13.89" length="63.20" shape="516.67,240.78 470.93,197.17"/>
    </edge>
    <edge id="-1696" from="1695" to="1558" priority="-1">
        <lane id="-1696_0" index="0" allow="pedestrian" speed="13.89" length="125.35" width="2.00" shape="276.97,-6.59 388.63,50.38"/>
        <lane id="-1696_1" index="1" disallow="pedestrian" speed="13.89" length="125.35" shape="275.79,-4.28 387.45,52.70"/>
        <lane id="-1696_2" index="2" disallow="pedestrian" speed="13.89" length="125.35" shape="274.34,-1.43 385.99,55.55"/>
    </edge>
    <edge id="-1698" from="1697" to="1558" priority="-1">
        <lane id="-1698_0" index="0" allow="pedestrian" speed="13.89" length="96.96" width="2.00" shape="496.61,63.13 399.65,64.01"/>
        <lane id="-1698_1" index="1" disallow="pedestrian" speed="13.89" length="96.96" shape="496.58,60.53 399.63,61.41"/>
    </edge>
    <edge id="-176" from="175" to="2" priority="-1">
        <lane id="-176_0" index="0" allow="pedestrian" speed="13.89" length="71.16" width="2.00" shape="690.57,430.83 632.24,390.09"/>
        <lane id="-176_1" index="1" disallow="pedestrian" speed="13.89" length="71.16" shape="692.06,428.70 633.72,387.96"/>
        <lane id="-176_2" index="2" disallow="pedestrian" speed="13.89" length="71.16" shape="693.89,426.08 635.56,385.33"/>
    </edge>
    <edge id="-183" from="182" to="175" priority="-1">
        <lane id="-183_0" index="0" allow="pedestrian" speed="13.89" length="75.55" width="2.00" shape="733.47,347.86 710.83,419.93"/>
        <lane id="-183_1" index="1" disallow="pedestrian" speed="13.89" length="75.55" shape="730.99,347.08 708.35,419.15"/>
    </edge>
    <edge id="-187" from="186" to="175" priority="-1">
        <lane id="-187_0" index="0" allow="pedestrian" speed="13.89" length="68.22" width="2.00" shape="740.30,490.41 700.90,434.72"/>
        <lane id="-187_1" index="1" disallow="pedestrian" speed="13.89" length="68.22" shape="742.43,488.91 703.02,433.22"/>
    </edge>
    <edge id="-199" from="198" to="186" priority="-1">
        <lane id="-199_0" index="0" allow="pedestrian" speed="13.89" length="84.63" width="2.00" shape="821.73,432.87 759.99,490.76"/>
        <lane id="-199_1" index="1" disallow="pedestrian" speed="13.89" length="84.63" shape="819.95,430.98 758.21,488.87"/>
    </edge>
    <edge id="-201" from="200" to="186" priority="-1">
        <lane id="-201_0" index="0" allow="pedestrian" speed="13.89" length="72.90" width="2.00" shape="695.96,559.62 737.16,499.47"/>
        <lane id="-201_1" index="1" disallow="pedestrian" speed="13.89" length="72.90" shape="698.11,561.09 739.31,500.94"/>
        <lane id="-201_2" index="2" disallow="pedestrian" speed="13.89" length="72.90" shape="700.75,562.90 741.95,502.75"/>
    </edge>
    <edge id="-211" from="210" to="186" priority="-1">
        <lane id="-211_0" index="0" allow="pedestrian" speed="13.89" length="87.98" width="2.00" shape="796.25,581.33 750.58,506.14"/>
        <lane id="-211_1" index="1" disallow="pedestrian" speed="13.89" length="87.98" shape="798.47,579.98 752.80,504.79"/>
    </edge>
    <edge id="-217" from="198" to="182" priority="-1">
        <lane id="-217_0" index="0" allow="pedestrian" speed="13.89" length="108.45" width="2.00" shape="815.42,421.98 737.15,346.91"/>
        <lane id="-217_1" index="1" disallow="pedestrian" speed="13.89" length="108.45" shape="817.22,420.11 738.95,345.04"/>
        <lane id="-217_2" index="2" disallow="pedestrian" speed="13.89" length="108.45" shape="819.44,417.80 741.17,342.73"/>
    </edge>
    <edge id="-220" from="219" to="198" priority="-1">
        <lane id="-220_0" index="0" allow="pedestrian" speed="13.89" length="109.08" width="2.00" shape="900.13,327.14 836.61,415.81"/>
        <lane id="-220_1" index="1" disallow="pedestrian" speed="13.89" length="109.08" shape="898.02,325.63 834.49,414.30"/>
    </edge>
    <edge id="-226" from="225" to="89" priority="-1">
        <lane id="-226_0" index="0" allow="pedestrian" speed="13.89" length="115.75" width="2.00" shape="557.84,745.91 504.14,643.37"/>
        <lane id="-226_1" index="1" disallow="pedestrian" speed="13.89" length="115.75" shape="560.14,744.70 506.44,642.16"/>
    </edge>
    <edge id="-232" from="231" to="219" priority="-1">
        <lane id="-232_0" index="0" allow="pedestrian" speed="13.89" length="102.02" width="2.00" shape="973.09,410.96 908.35,332.11"/>
        <lane id="-232_1" index="1" disallow="pedestrian" speed="13.89" length="102.02" shape="975.10,409.31 910.35,330.46"/>
    </edge>
    <edge id="-234" from="233" to="219" priority="-1">
        <lane id="-234_0" index="0" allow="pedestrian" speed="13.89" length="89.36" width="2.00" shape="828.15,255.29 898.85,309.95"/>
        <lane id="-234_1" index="1" disallow="pedestrian" speed="13.89" length="89.36" shape="826.56,257.35 897.26,312.00"/>
    </edge>
    <edge id="-240" from="239" to="225" priority="-1">
        <lane id="-240_0" index="0" allow="pedestrian" speed="13.89" length="77.02" width="2.00" shape="649.67,729.57 576.42,753.38"/>
        <lane id="-240_1" index="1" disallow="pedestrian" speed="13.89" length="77.02" shape="648.87,727.10 575.62,750.91"/>
    </edge>
    <edge id="-242" from="241" to="225" priority="-1">
        <lane id="-242_0" index="0" allow="pedestrian" speed="13.89" length="69.86" width="2.00" shape="537.89,827.37 558.91,760.75"/>
        <lane id="-242_1" index="1" disallow="pedestrian" speed="13.89" length="69.86" shape="540.36,828.16 561.39,761.53"/>
    </edge>
    <edge id="-264" from="263" to="225" priority="-1">
        <lane id="-264_0" index="0" allow="pedestrian" speed="13.89" length="88.53" width="2.00" shape="467.57,760.51 555.40,749.46"/>
        <lane id="-264_1" index="1" disallow="pedestrian" speed="13.89" length="88.53" shape="467.89,763.09 555.73,752.04"/>
    </edge>
    <edge id="-27" from="26" to="1" priority="-1">
        <lane id="-27_0" index="0" allow="pedestrian" speed="13.89" length="89.04" width="2.00" shape="434.03,472.23 517.34,440.78"/>
        <lane id="-27_1" index="1" disallow="pedestrian" speed="13.89" length="89.04" shape="434.95,474.66 518.26,443.22"/>
        <lane id="-27_2" index="2" disallow="pedestrian" speed="13.89" length="89.04" shape="436.08,477.66 519.39,446.21"/>
    </edge>
    <edge id="-3" from="2" to="1" priority="-1">
        <lane id="-3_0" index="0" allow="pedestrian" speed="13.89" length="98.39" width="2.00" shape="628.63,390.01 545.52,442.66"/>
        <lane id="-3_1" index="1" disallow="pedestrian" speed="13.89" length="98.39" shape="627.24,387.81 544.13,440.46"/>
        <lane id="-3_2" index="2" disallow="pedestrian" speed="13.89" length="98.39" shape="625.53,385.11 542.42,437.76"/>
    </edge>
    <edge id="-371" from="370" to="26" priority="-1">
        <lane id="-371_0" index="0" allow="pedestrian" speed="13.89" length="99.92" width="2.00" shape="350.19,406.21 424.04,473.51"/>
        <lane id="-371_1" index="1" disallow="pedestrian" speed="13.89" length="99.92" shape="348.43,408.14 422.29,475.43"/>
    </edge>
    <edge id="-372" from="233" to="182" priority="-1">
        <lane id="-372_0" index="0" allow="pedestrian" speed="13.89" length="93.15" width="2.00" shape="812.54,265.50 746.39,331.07"/>
        <lane id="-372_1" index="1" disallow="pedestrian" speed="13.89" length="93.15" shape="810.71,263.65 744.56,329.23"/>
        <lane id="-372_2" index="2" disallow="pedestrian" speed="13.89" length="93.15" shape="808.46,261.38 742.30,326.95"/>
    </edge>
    <edge id="-381" from="380" to="231" priority="-1">
        <lane id="-381_0" index="0" allow="pedestrian" speed="13.89" length="92.13" width="2.00" shape="937.34,504.77 976.59,421.41"/>
        <lane id="-381_1" index="1" disallow="pedestrian" speed="13.89" length="92.13" shape="939.69,505.87 978.94,422.52"/>
        <lane id="-381_2" index="2" disallow="pedestrian" speed="13.89" length="92.13" shape="942.58,507.24 981.83,423.89"/>
    </edge>
    <edge id="-387" from="386" to="231" priority="-1">
        <lane id="-387_0" index="0" allow="pedestrian" speed="13.89" length="122.78" width="2.00" shape="1118.15,430.64 995.54,424.32"/>
        <lane id="-387_1" index="1" disallow="pedestrian" speed="13.89" length="122.78" shape="1118.29,428.05 995.67,421.72"/>
    </edge>
    <edge id="-411" from="410" to="231" priority="-1">
        <lane id="-411_0" index="0" allow="pedestrian" speed="13.89" length="59.64" width="2.00" shape="1024.04,355.90 996.17,408.63"/>
        <lane id="-411_1" index="1" disallow="pedestrian" speed="13.89" length="59.64" shape="1021.74,354.68 993.87,407.41"/>
    </edge>
    <edge id="-421" from="420" to="233" priority="-1">
        <lane id="-421_0" index="0" allow="pedestrian" speed="13.89" length="87.99" width="2.00" shape="732.10,200.19 810.49,240.15"/>
        <lane id="-421_1" index="1" disallow="pedestrian" speed="13.89" length="87.99" shape="730.92,202.50 809.31,242.47"/>
        <lane id="-421_2" index="2" disallow="pedestrian" speed="13.89" length="87.99" shape="729.47,205.35 807.85,245.32"/>
    </edge>
    <edge id="-443" from="442" to="233" priority="-1">
        <lane id="-443_0" index="0" allow="pedestrian" speed="13.89" length="110.74" width="2.00" shape="913.55,180.81 828.09,251.23"/>
        <lane id="-443_1" index="1" disallow="pedestrian" speed="13.89" length="110.74" shape="911.90,178.80 826.43,249.23"/>
        <lane id="-443_2" index="2" disallow="pedestrian" speed="13.89" length="110.74" shape="909.86,176.33 824.40,246.76"/>
    </edge>
    <edge id="-558" from="557" to="239" priority="-1">
        <lane id="-558_0" index="0" allow="pedestrian" speed="13.89" length="96.44" width="2.00" shape="697.37,623.98 667.62,715.71"/>
        <lane id="-558_1" index="1" disallow="pedestrian" speed="13.89" length="96.44" shape="694.90,623.18 665.15,714.91"/>
        <lane id="-558_2" index="2" disallow="pedestrian" speed="13.89" length="96.44" shape="691.85,622.19 662.11,713.92"/>
    </edge>
    <edge id="-562" from="561" to="239" priority="-1">
        <lane id="-562_0" index="0" allow="pedestrian" speed="13.89" length="104.35" width="2.00" shape="759.87,775.39 664.27,733.56"/>
        <lane id="-562_1" index="1" disallow="pedestrian" speed="13.89" length="104.35" shape="760.92,773.01 665.32,731.18"/>
        <lane id="-562_2" index="2" disallow="pedestrian" speed="13.89" length="104.35" shape="762.20,770.08 666.60,728.25"/>
    </edge>
    <edge id="-584" from="583" to="239" priority="-1">
        <lane id="-584_0" index="0" allow="pedestrian" speed="13.89" length="88.40" width="2.00" shape="646.22,823.17 652.52,735.00"/>
        <lane id="-584_1" index="1" disallow="pedestrian" speed="13.89" length="88.40" shape="648.82,823.36 655.12,735.18"/>
    </edge>
    <edge id="-691" from="690" to="370" priority="-1">
        <lane id="-691_0" index="0" allow="pedestrian" speed="13.89" length="72.47" width="2.00" shape="293.27,469.62 330.36,407.36"/>
        <lane id="-691_1" index="1" disallow="pedestrian" speed="13.89" length="72.47" shape="295.50,470.95 332.60,408.69"/>
        <lane id="-691_2" index="2" disallow="pedestrian" speed="13.89" length="72.47" shape="298.25,472.59 335.35,410.33"/>
    </edge>
    <edge id="-693" from="692" to="370" priority="-1">
        <lane id="-693_0" index="0" allow="pedestrian" speed="13.89" length="91.75" width="2.00" shape="273.35,328.68 339.70,392.04"/>
        <lane id="-693_1" index="1" disallow="pedestrian" speed="13.89" length="91.75" shape="271.56,330.56 337.91,393.92"/>
        <lane id="-693_2" index="2" disallow="pedestrian" speed="13.89" length="91.75" shape="269.35,332.87 335.70,396.24"/>
    </edge>
    <edge id="-7" from="6" to="1" priority="-1">
        <lane id="-7_0" index="0" allow="pedestrian" speed="13.89" length="81.67" width="2.00" shape="531.45,349.60 535.98,431.14"/>
        <lane id="-7_1" index="1" disallow="pedestrian" speed="13.89" length="81.67" shape="528.86,349.74 533.38,431.29"/>
        <lane id="-7_2" index="2" disallow="pedestrian" speed="13.89" length="81.67" shape="525.66,349.92 530.19,431.46"/>
    </edge>
    <edge id="-715" from="714" to="370" priority="-1">
        <lane id="-715_0" index="0" allow="pedestrian" speed="13.89" length="100.23" width="2.00" shape="403.56,310.67 350.89,395.94"/>
        <lane id="-715_1" index="1" disallow="pedestrian" speed="13.89" length="100.23" shape="401.35,309.30 348.67,394.57"/>
    </edge>
    <edge id="-720" from="719" to="380" priority="-1">
        <lane id="-720_0" index="0" allow="pedestrian" speed="13.89" length="67.30" width="2.00" shape="944.98,593.81 937.72,526.91"/>
        <lane id="-720_1" index="1" disallow="pedestrian" speed="13.89" length="67.30" shape="947.57,593.53 940.30,526.63"/>
    </edge>
    <edge id="-724" from="723" to="380" priority="-1">
        <lane id="-724_0" index="0" allow="pedestrian" speed="13.89" length="100.57" width="2.00" shape="1047.96,554.06 952.24,523.22"/>
        <lane id="-724_1" index="1" disallow="pedestrian" speed="13.89" length="100.57" shape="1048.76,551.58 953.04,520.75"/>
    </edge>
    <edge id="-729" from="728" to="442" priority="-1">
        <lane id="-729_0" index="0" allow="pedestrian" speed="13.89" length="70.67" width="2.00" shape="948.12,245.37 917.50,181.68"/>
        <lane id="-729_1" index="1" disallow="pedestrian" speed="13.89" length="70.67" shape="950.46,244.24 919.84,180.55"/>
        <lane id="-729_2" index="2" disallow="pedestrian" speed="13.89" length="70.67" shape="953.35,242.85 922.73,179.16"/>
    </edge>
    <edge id="-731" from="730" to="442" priority="-1">
        <lane id="-731_0" index="0" allow="pedestrian" speed="13.89" length="62.24" width="2.00" shape="982.07,127.36 931.24,163.27"/>
        <lane id="-731_1" index="1" disallow="pedestrian" speed="13.89" length="62.24" shape="980.57,125.24 929.74,161.14"/>
    </edge>
    <edge id="-741" from="740" to="442" priority="-1">
        <lane id="-741_0" index="0" allow="pedestrian" speed="13.89" length="89.35" width="2.00" shape="885.84,70.39 920.63,152.68"/>
        <lane id="-741_1" index="1" disallow="pedestrian" speed="13.89" length="89.35" shape="883.44,71.40 918.24,153.69"/>
        <lane id="-741_2" index="2" disallow="pedestrian" speed="13.89" length="89.35" shape="880.49,72.65 915.29,154.94"/>
    </edge>
    <edge id="-743" from="557" to="210" priority="-1">
        <lane id="-743_0" index="0" allow="pedestrian" speed="13.89" length="88.34" width="2.00" shape="708.08,602.44 794.67,584.94"/>
        <lane id="-743_1" index="1" disallow="pedestrian" speed="13.89" length="88.34" shape="708.60,604.99 795.19,587.49"/>
    </edge>
    <edge id="-745" from="744" to="210" priority="-1">
        <lane id="-745_0" index="0" allow="pedestrian" speed="13.89" length="132.16" width="2.00" shape="938.14,617.15 807.81,595.21"/>
        <lane id="-745_1" index="1" disallow="pedestrian" speed="13.89" length="132.16" shape="938.57,614.58 808.24,592.65"/>
        <lane id="-745_2" index="2" disallow="pedestrian" speed="13.89" length="132.16" shape="939.10,611.43 808.77,589.49"/>
    </edge>
    <edge id="-747" from="714" to="6" priority="-1">
        <lane id="-747_0" index="0" allow="pedestrian" speed="13.89" length="115.93" width="2.00" shape="407.43,302.30 517.20,339.59"/>
        <lane id="-747_1" index="1" disallow="pedestrian" speed="13.89" length="115.93" shape="406.60,304.76 516.36,342.05"/>
    </edge>
    <edge id="-766" from="765" to="557" priority="-1">
        <lane id="-766_0" index="0" allow="pedestrian" speed="13.89" length="67.13" width="2.00" shape="615.00,596.95 681.99,601.30"/>
        <lane id="-766_1" index="1" disallow="pedestrian" speed="13.89" length="67.13" shape="614.83,599.54 681.82,603.90"/>
        <lane id="-766_2" index="2" disallow="pedestrian" speed="13.89" length="67.13" shape="614.62,602.73 681.61,607.09"/>
    </edge>
    <edge id="-768" from="241" to="583" priority="-1">
        <lane id="-768_0" index="0" allow="pedestrian" speed="13.89" length="92.69" width="2.00" shape="551.38,833.89 643.71,825.73"/>
        <lane id="-768_1" index="1" disallow="pedestrian" speed="13.89" length="92.69" shape="551.61,836.48 643.94,828.32"/>
        <lane id="-768_2" index="2" disallow="pedestrian" speed="13.89" length="92.69" shape="551.89,839.67 644.22,831.50"/>
    </edge>
    <edge id="-775" from="774" to="89" priority="-1">
        <lane id="-775_0" index="0" allow="pedestrian" speed="13.89" length="98.06" width="2.00" shape="610.30,607.26 516.02,634.24"/>
        <lane id="-775_1" index="1" disallow="pedestrian" speed="13.89" length="98.06" shape="609.58,604.76 515.30,631.74"/>
    </edge>
    <edge id="-776" from="765" to="10" priority="-1">
        <lane id="-776_0" index="0" allow="pedestrian" speed="13.89" length="93.24" width="2.00" shape="601.90,600.84 555.34,520.06"/>
        <lane id="-776_1" index="1" disallow="pedestrian" speed="13.89" length="93.24" shape="604.15,599.54 557.59,518.76"/>
        <lane id="-776_2" index="2" disallow="pedestrian" speed="13.89" length="93.24" shape="606.92,597.95 560.36,517.17"/>
    </edge>
    <edge id="-778" from="777" to="690" priority="-1">
        <lane id="-778_0" index="0" allow="pedestrian" speed="13.89" length="113.60" width="2.00" shape="358.93,589.51 300.62,492.01"/>
        <lane id="-778_1" index="1" disallow="pedestrian" speed="13.89" length="113.60" shape="361.16,588.17 302.85,490.67"/>
    </edge>
    <edge id="-780" from="779" to="690" priority="-1">
        <lane id="-780_0" index="0" allow="pedestrian" speed="13.89" length="71.07" width="2.00" shape="246.40,544.19 284.30,484.07"/>
        <lane id="-780_1" index="1" disallow="pedestrian" speed="13.89" length="71.07" shape="248.60,545.57 286.50,485.46"/>
        <lane id="-780_2" index="2" disallow="pedestrian" speed="13.89" length="71.07" shape="251.31,547.28 289.21,487.16"/>
    </edge>
    <edge id="-784" from="783" to="692" priority="-1">
        <lane id="-784_0" index="0" allow="pedestrian" speed="13.89" length="109.08" width="2.00" shape="142.90,354.91 247.29,323.26"/>
        <lane id="-784_1" index="1" disallow="pedestrian" speed="13.89" length="109.08" shape="143.66,357.40 248.04,325.74"/>
    </edge>
    <edge id="-786" from="785" to="692" priority="-1">
        <lane id="-786_0" index="0" allow="pedestrian" speed="13.89" length="114.92" width="2.00" shape="376.96,273.85 273.95,324.79"/>
        <lane id="-786_1" index="1" disallow="pedestrian" speed="13.89" length="114.92" shape="375.81,271.52 272.80,322.46"/>
        <lane id="-786_2" index="2" disallow="pedestrian" speed="13.89" length="114.92" shape="374.39,268.65 271.38,319.59"/>
    </edge>
    <edge id="-810" from="809" to="692" priority="-1">
        <lane id="-810_0" index="0" allow="pedestrian" speed="13.89" length="108.11" width="2.00" shape="236.45,209.60 260.32,315.04"/>
        <lane id="-810_1" index="1" disallow="pedestrian" speed="13.89" length="108.11" shape="233.91,210.17 257.78,315.62"/>
    </edge>
    <edge id="-83" from="82" to="10" priority="-1">
        <lane id="-83_0" index="0" allow="pedestrian" speed="13.89" length="70.88" width="2.00" shape="487.30,550.78 546.66,512.05"/>
        <lane id="-83_1" index="1" disallow="pedestrian" speed="13.89" length="70.88" shape="488.72,552.95 548.08,514.23"/>
    </edge>
    <edge id="-85" from="82" to="26" priority="-1">
        <lane id="-85_0" index="0" allow="pedestrian" speed="13.89" length="69.41" width="2.00" shape="471.34,551.43 431.23,494.78"/>
        <lane id="-85_1" index="1" disallow="pedestrian" speed="13.89" length="69.41" shape="473.46,549.93 433.35,493.28"/>
    </edge>
    <edge id="-90" from="89" to="82" priority="-1">
        <lane id="-90_0" index="0" allow="pedestrian" speed="13.89" length="65.37" width="2.00" shape="494.55,628.61 476.23,565.86"/>
        <lane id="-90_1" index="1" disallow="pedestrian" speed="13.89" length="65.37" shape="497.05,627.89 478.73,565.14"/>
        <lane id="-90_2" index="2" disallow="pedestrian" speed="13.89" length="65.37" shape="500.12,626.99 481.80,564.24"/>
    </edge>
    <edge id="-917" from="728" to="410" priority="-1">
        <lane id="-917_0" index="0" allow="pedestrian" speed="13.89" length="112.83" width="2.00" shape="964.44,244.27 1026.02,338.80"/>
        <lane id="-917_1" index="1" disallow="pedestrian" speed="13.89" length="112.83" shape="962.26,245.69 1023.85,340.22"/>
        <lane id="-917_2" index="2" disallow="pedestrian" speed="13.89" length="112.83" shape="959.58,247.43 1021.16,341.97"/>
    </edge>
    <edge id="1031" from="241" to="1030" priority="-1">
        <lane id="1031_0" index="0" allow="pedestrian" speed="13.89" length="136.86" width="2.00" shape="535.92,847.33 403.87,883.31"/>
        <lane id="1031_1" index="1" disallow="pedestrian" speed="13.89" length="136.86" shape="535.24,844.82 403.19,880.80"/>
    </edge>
    <edge id="11" from="1" to="10" priority="-1">
        <lane id="11_0" index="0" allow="pedestrian" speed="13.89" length="55.67" width="2.00" shape="537.14,451.65 559.42,502.67"/>
        <lane id="11_1" index="1" disallow="pedestrian" speed="13.89" length="55.67" shape="534.75,452.69 557.04,503.71"/>
    </edge>
    <edge id="1142" from="783" to="1141" priority="-1">
        <lane id="1142_0" index="0" allow="pedestrian" speed="13.89" length="108.72" width="2.00" shape="125.76,350.12 89.43,247.64"/>
        <lane id="1142_1" index="1" disallow="pedestrian" speed="13.89" length="108.72" shape="128.21,349.25 91.88,246.77"/>
    </edge>
    <edge id="1148" from="783" to="1147" priority="-1">
        <lane id="1148_0" index="0" allow="pedestrian" speed="13.89" length="123.39" width="2.00" shape="121.98,364.60 -0.51,349.71"/>
        <lane id="1148_1" index="1" disallow="pedestrian" speed="13.89" length="123.39" shape="122.30,362.02 -0.19,347.13"/>
    </edge>
    <edge id="1162" from="783" to="1161" priority="-1">
        <lane id="1162_0" index="0" allow="pedestrian" speed="13.89" length="106.78" width="2.00" shape="143.25,370.21 190.98,465.72"/>
        <lane id="1162_1" index="1" disallow="pedestrian" speed="13.89" length="106.78" shape="140.92,371.37 188.65,466.89"/>
    </edge>
    <edge id="1166" from="785" to="1165" priority="-1">
        <lane id="1166_0" index="0" allow="pedestrian" speed="13.89" length="96.94" width="2.00" shape="384.09,255.08 458.10,192.47"/>
        <lane id="1166_1" index="1" disallow="pedestrian" speed="13.89" length="96.94" shape="385.77,257.06 459.78,194.45"/>
    </edge>
    <edge id="1220" from="785" to="1219" priority="-1">
        <lane id="1220_0" index="0" allow="pedestrian" speed="13.89" length="81.26" width="2.00" shape="372.46,257.35 341.44,182.24"/>
        <lane id="1220_1" index="1" disallow="pedestrian" speed="13.89" length="81.26" shape="374.87,256.35 343.84,181.24"/>
    </edge>
    <edge id="1443" from="779" to="1161" priority="-1">
        <lane id="1443_0" index="0" allow="pedestrian" speed="13.89" length="73.75" width="2.00" shape="235.59,548.98 194.11,488.00"/>
        <lane id="1443_1" index="1" disallow="pedestrian" speed="13.89" length="73.75" shape="237.74,547.52 196.26,486.54"/>
    </edge>
    <edge id="1454" from="1161" to="1453" priority="-1">
        <lane id="1454_0" index="0" allow="pedestrian" speed="13.89" length="63.98" width="2.00" shape="185.19,487.55 122.96,502.41"/>
        <lane id="1454_1" index="1" disallow="pedestrian" speed="13.89" length="63.98" shape="184.58,485.02 122.36,499.89"/>
        <lane id="1454_2" index="2" disallow="pedestrian" speed="13.89" length="63.98" shape="183.84,481.91 121.61,496.77"/>
    </edge>
    <edge id="1557" from="1219" to="809" priority="-1">
        <lane id="1557_0" index="0" allow="pedestrian" speed="13.89" length="102.61" width="2.00" shape="337.39,178.74 238.51,206.16"/>
        <lane id="1557_1" index="1" disallow="pedestrian" speed="13.89" length="102.61" shape="336.69,176.23 237.81,203.65"/>
    </edge>
    <edge id="1559" from="1219" to="1558" priority="-1">
        <lane id="1559_0" index="0" allow="pedestrian" speed="13.89" length="109.37" width="2.00" shape="339.93,167.68 383.23,67.25"/>
        <lane id="1559_1" index="1" disallow="pedestrian" speed="13.89" length="109.37" shape="342.32,168.71 385.62,68.28"/>
    </edge>
    <edge id="1565" from="809" to="1564" priority="-1">
        <lane id="1565_0" index="0" allow="pedestrian" speed="13.89" length="76.58" width="2.00" shape="222.47,207.12 159.40,163.68"/>
        <lane id="1565_1" index="1" disallow="pedestrian" speed="13.89" length="76.58" shape="223.94,204.98 160.88,161.54"/>
        <lane id="1565_2" index="2" disallow="pedestrian" speed="13.89" length="76.58" shape="225.76,202.35 162.69,158.91"/>
    </edge>
    <edge id="1589" from="1453" to="1588" priority="-1">
        <lane id="1589_0" index="0" allow="pedestrian" speed="13.89" length="100.36" width="2.00" shape="120.68,508.70 129.68,608.66"/>
        <lane id="1589_1" index="1" disallow="pedestrian" speed="13.89" length="100.36" shape="118.09,508.93 127.09,608.89"/>
        <lane id="1589_2" index="2" disallow="pedestrian" speed="13.89" length="100.36" shape="114.90,509.22 123.90,609.18"/>
    </edge>
    <edge id="1595" from="1453" to="1594" priority="-1">
        <lane id="1595_0" index="0" allow="pedestrian" speed="13.89" length="76.37" width="2.00" shape="101.48,493.34 44.72,442.24"/>
        <lane id="1595_1" index="1" disallow="pedestrian" speed="13.89" length="76.37" shape="103.22,491.41 46.46,440.31"/>
    </edge>
    <edge id="1679" from="1453" to="1678" priority="-1">
        <lane id="1679_0" index="0" allow="pedestrian" speed="13.89" length="91.25" width="2.00" shape="104.68,507.95 18.83,538.86"/>
        <lane id="1679_1" index="1" disallow="pedestrian" speed="13.89" length="91.25" shape="103.80,505.51 17.95,536.42"/>
        <lane id="1679_2" index="2" disallow="pedestrian" speed="13.89" length="91.25" shape="102.71,502.50 16.86,533.41"/>
    </edge>
    <edge id="1687" from="1165" to="1686" priority="-1">
        <lane id="1687_0" index="0" allow="pedestrian" speed="13.89" length="63.20" width="2.00" shape="474.93,192.97 520.67,236.58"/>
        <lane id="1687_1" index="1" disallow="pedestrian" speed="13.89" length="63.20" shape="473.14,194.85 518.87,238.46"/>
    </edge>
    <edge id="1696" from="1558" to="1695" priority="-1">
        <lane id="1696_0" index="0" allow="pedestrian" speed="13.89" length="125.35" width="2.00" shape="381.90,63.57 270.25,6.59"/>
        <lane id="1696_1" index="1" disallow="pedestrian" speed="13.89" length="125.35" shape="383.08,61.25 271.43,4.28"/>
        <lane id="1696_2" index="2" disallow="pedestrian" speed="13.89" length="125.35" shape="384.54,58.40 272.88,1.43"/>
    </edge>
    <edge id="1698" from="1558" to="1697" priority="-1">
        <lane id="1698_0" index="0" allow="pedestrian" speed="13.89" length="96.96" width="2.00" shape="399.55,52.41 496.50,51.53"/>
        <lane id="1698_1" index="1" disallow="pedestrian" speed="13.89" length="96.96" shape="399.57,55.01 496.53,54.13"/>
        <lane id="1698_2" index="2" disallow="pedestrian" speed="13.89" length="96.96" shape="399.60,58.21 496.56,57.33"/>
    </edge>
    <edge id="176" from="2" to="175" priority="-1">
        <lane id="176_0" index="0" allow="pedestrian" speed="13.89" length="71.16" width="2.00" shape="640.71,377.95 699.05,418.70"/>
        <lane id="176_1" index="1" disallow="pedestrian" speed="13.89" length="71.16" shape="639.22,380.08 697.56,420.83"/>
        <lane id="176_2" index="2" disallow="pedestrian" speed="13.89" length="71.16" shape="637.39,382.71 695.73,423.45"/>
    </edge>
    <edge id="183" from="175" to="182" priority="-1">
        <lane id="183_0" index="0" allow="pedestrian" speed="13.89" length="75.55" width="2.00" shape="702.81,417.42 725.45,345.34"/>
        <lane id="183_1" index="1" disallow="pedestrian" speed="13.89" length="75.55" shape="705.29,418.20 727.93,346.12"/>
    </edge>
    <edge id="187" from="175" to="186" priority="-1">
        <lane id="187_0" index="0" allow="pedestrian" speed="13.89" length="68.22" width="2.00" shape="710.37,428.02 749.77,483.71"/>
        <lane id="187_1" index="1" disallow="pedestrian" speed="13.89" length="68.22" shape="708.24,429.53 747.65,485.21"/>
        <lane id="187_2" index="2" disallow="pedestrian" speed="13.89" length="68.22" shape="705.63,431.37 745.04,487.06"/>
    </edge>
    <edge id="199" from="186" to="198" priority="-1">
        <lane id="199_0" index="0" allow="pedestrian" speed="13.89" length="84.63" width="2.00" shape="754.25,484.64 815.98,426.75"/>
        <lane id="199_1" index="1" disallow="pedestrian" speed="13.89" length="84.63" shape="756.02,486.53 817.76,428.64"/>
    </edge>
    <edge id="201" from="186" to="200" priority="-1">
        <lane id="201_0" index="0" allow="pedestrian" speed="13.89" length="72.90" width="2.00" shape="746.73,506.03 705.54,566.17"/>
        <lane id="201_1" index="1" disallow="pedestrian" speed="13.89" length="72.90" shape="744.59,504.56 703.39,564.70"/>
    </edge>
    <edge id="211" from="186" to="210" priority="-1">
        <lane id="211_0" index="0" allow="pedestrian" speed="13.89" length="87.98" width="2.00" shape="757.76,501.78 803.43,576.97"/>
        <lane id="211_1" index="1" disallow="pedestrian" speed="13.89" length="87.98" shape="755.54,503.12 801.21,578.32"/>
    </edge>
    <edge id="217" from="182" to="198" priority="-1">
        <lane id="217_0" index="0" allow="pedestrian" speed="13.89" length="108.45" width="2.00" shape="747.40,336.23 825.67,411.30"/>
        <lane id="217_1" index="1" disallow="pedestrian" speed="13.89" length="108.45" shape="745.60,338.11 823.87,413.18"/>
        <lane id="217_2" index="2" disallow="pedestrian" speed="13.89" length="108.45" shape="743.38,340.42 821.65,415.49"/>
    </edge>
    <edge id="220" from="198" to="219" priority="-1">
        <lane id="220_0" index="0" allow="pedestrian" speed="13.89" length="109.08" width="2.00" shape="829.78,410.92 893.30,322.25"/>
        <lane id="220_1" index="1" disallow="pedestrian" speed="13.89" length="109.08" shape="831.89,412.44 895.42,323.76"/>
    </edge>
    <edge id="226" from="89" to="225" priority="-1">
        <lane id="226_0" index="0" allow="pedestrian" speed="13.89" length="115.75" width="2.00" shape="514.41,637.99 568.11,740.53"/>
        <lane id="226_1" index="1" disallow="pedestrian" speed="13.89" length="115.75" shape="512.11,639.20 565.81,741.73"/>
        <lane id="226_2" index="2" disallow="pedestrian" speed="13.89" length="115.75" shape="509.27,640.68 562.97,743.22"/>
    </edge>
    <edge id="232" from="219" to="231" priority="-1">
        <lane id="232_0" index="0" allow="pedestrian" speed="13.89" length="102.02" width="2.00" shape="917.31,324.75 982.05,403.60"/>
        <lane id="232_1" index="1" disallow="pedestrian" speed="13.89" length="102.02" shape="915.30,326.40 980.04,405.25"/>
        <lane id="232_2" index="2" disallow="pedestrian" speed="13.89" length="102.02" shape="912.83,328.43 977.57,407.28"/>
    </edge>
    <edge id="234" from="219" to="233" priority="-1">
        <lane id="234_0" index="0" allow="pedestrian" speed="13.89" length="89.36" width="2.00" shape="893.71,316.59 823.01,261.94"/>
        <lane id="234_1" index="1" disallow="pedestrian" speed="13.89" length="89.36" shape="895.30,314.54 824.60,259.88"/>
    </edge>
    <edge id="240" from="225" to="239" priority="-1">
        <lane id="240_0" index="0" allow="pedestrian" speed="13.89" length="77.02" width="2.00" shape="573.83,745.40 647.07,721.58"/>
        <lane id="240_1" index="1" disallow="pedestrian" speed="13.89" length="77.02" shape="574.63,747.87 647.88,724.05"/>
    </edge>
    <edge id="242" from="225" to="241" priority="-1">
        <lane id="242_0" index="0" allow="pedestrian" speed="13.89" length="69.86" width="2.00" shape="569.97,764.24 548.95,830.87"/>
        <lane id="242_1" index="1" disallow="pedestrian" speed="13.89" length="69.86" shape="567.49,763.46 546.47,830.08"/>
        <lane id="242_2" index="2" disallow="pedestrian" speed="13.89" length="69.86" shape="564.44,762.50 543.42,829.12"/>
    </edge>
    <edge id="264" from="225" to="263" priority="-1">
        <lane id="264_0" index="0" allow="pedestrian" speed="13.89" length="88.53" width="2.00" shape="556.45,757.80 468.61,768.85"/>
        <lane id="264_1" index="1" disallow="pedestrian" speed="13.89" length="88.53" shape="556.13,755.22 468.29,766.27"/>
    </edge>
    <edge id="27" from="1" to="26" priority="-1">
        <lane id="27_0" index="0" allow="pedestrian" speed="13.89" length="89.04" width="2.00" shape="522.56,454.63 439.26,486.08"/>
        <lane id="27_1" index="1" disallow="pedestrian" speed="13.89" length="89.04" shape="521.65,452.20 438.34,483.64"/>
        <lane id="27_2" index="2" disallow="pedestrian" speed="13.89" length="89.04" shape="520.52,449.20 437.21,480.65"/>
    </edge>
    <edge id="3" from="1" to="2" priority="-1">
        <lane id="3_0" index="0" allow="pedestrian" speed="13.89" length="98.39" width="2.00" shape="539.31,432.86 622.42,380.21"/>
        <lane id="3_1" index="1" disallow="pedestrian" speed="13.89" length="98.39" shape="540.70,435.06 623.81,382.40"/>
    </edge>
    <edge id="371" from="26" to="370" priority="-1">
        <lane id="371_0" index="0" allow="pedestrian" speed="13.89" length="99.92" width="2.00" shape="418.38,479.72 344.53,412.42"/>
        <lane id="371_1" index="1" disallow="pedestrian" speed="13.89" length="99.92" shape="420.13,477.80 346.28,410.50"/>
    </edge>
    <edge id="372" from="182" to="233" priority="-1">
        <lane id="372_0" index="0" allow="pedestrian" speed="13.89" length="93.15" width="2.00" shape="738.22,322.83 804.38,257.26"/>
        <lane id="372_1" index="1" disallow="pedestrian" speed="13.89" length="93.15" shape="740.05,324.68 806.21,259.10"/>
    </edge>
    <edge id="381" from="231" to="380" priority="-1">
        <lane id="381_0" index="0" allow="pedestrian" speed="13.89" length="92.13" width="2.00" shape="987.08,426.36 947.83,509.71"/>
        <lane id="381_1" index="1" disallow="pedestrian" speed="13.89" length="92.13" shape="984.73,425.25 945.48,508.60"/>
    </edge>
    <edge id="387" from="231" to="386" priority="-1">
        <lane id="387_0" index="0" allow="pedestrian" speed="13.89" length="122.78" width="2.00" shape="995.97,415.93 1118.59,422.26"/>
        <lane id="387_1" index="1" disallow="pedestrian" speed="13.89" length="122.78" shape="995.84,418.53 1118.45,424.85"/>
    </edge>
    <edge id="411" from="231" to="410" priority="-1">
        <lane id="411_0" index="0" allow="pedestrian" speed="13.89" length="59.64" width="2.00" shape="985.91,403.21 1013.79,350.48"/>
        <lane id="411_1" index="1" disallow="pedestrian" speed="13.89" length="59.64" shape="988.21,404.42 1016.09,351.69"/>
        <lane id="411_2" index="2" disallow="pedestrian" speed="13.89" length="59.64" shape="991.04,405.92 1018.91,353.19"/>
    </edge>
    <edge id="421" from="233" to="420" priority="-1">
        <lane id="421_0" index="0" allow="pedestrian" speed="13.89" length="87.99" width="2.00" shape="803.76,253.34 725.38,213.37"/>
        <lane id="421_1" index="1" disallow="pedestrian" speed="13.89" length="87.99" shape="804.94,251.02 726.56,211.06"/>
        <lane id="421_2" index="2" disallow="pedestrian" speed="13.89" length="87.99" shape="806.40,248.17 728.01,208.21"/>
    </edge>
    <edge id="443" from="233" to="442" priority="-1">
        <lane id="443_0" index="0" allow="pedestrian" speed="13.89" length="110.74" width="2.00" shape="820.71,242.28 906.18,171.86"/>
        <lane id="443_1" index="1" disallow="pedestrian" speed="13.89" length="110.74" shape="822.36,244.29 907.83,173.86"/>
    </edge>
    <edge id="558" from="239" to="557" priority="-1">
        <lane id="558_0" index="0" allow="pedestrian" speed="13.89" length="96.44" width="2.00" shape="653.54,711.15 683.29,619.41"/>
        <lane id="558_1" index="1" disallow="pedestrian" speed="13.89" length="96.44" shape="656.02,711.95 685.77,620.21"/>
        <lane id="558_2" index="2" disallow="pedestrian" speed="13.89" length="96.44" shape="659.06,712.94 688.81,621.20"/>
    </edge>
    <edge id="562" from="239" to="561" priority="-1">
        <lane id="562_0" index="0" allow="pedestrian" speed="13.89" length="104.35" width="2.00" shape="670.21,720.00 765.81,761.83"/>
        <lane id="562_1" index="1" disallow="pedestrian" speed="13.89" length="104.35" shape="669.16,722.38 764.76,764.21"/>
        <lane id="562_2" index="2" disallow="pedestrian" speed="13.89" length="104.35" shape="667.88,725.31 763.48,767.14"/>
    </edge>
    <edge id="584" from="239" to="583" priority="-1">
        <lane id="584_0" index="0" allow="pedestrian" speed="13.89" length="88.40" width="2.00" shape="660.90,735.60 654.60,823.77"/>
        <lane id="584_1" index="1" disallow="pedestrian" speed="13.89" length="88.40" shape="658.31,735.41 652.01,823.59"/>
    </edge>
    <edge id="691" from="370" to="690" priority="-1">
        <lane id="691_0" index="0" allow="pedestrian" speed="13.89" length="72.47" width="2.00" shape="340.33,413.30 303.23,475.56"/>
        <lane id="691_1" index="1" disallow="pedestrian" speed="13.89" length="72.47" shape="338.09,411.97 301.00,474.22"/>
    </edge>
    <edge id="693" from="370" to="692" priority="-1">
        <lane id="693_0" index="0" allow="pedestrian" speed="13.89" length="91.75" width="2.00" shape="329.48,402.75 263.13,339.38"/>
        <lane id="693_1" index="1" disallow="pedestrian" speed="13.89" length="91.75" shape="331.28,400.87 264.93,337.50"/>
        <lane id="693_2" index="2" disallow="pedestrian" speed="13.89" length="91.75" shape="333.49,398.55 267.14,335.19"/>
    </edge>
    <edge id="7" from="1" to="6" priority="-1">
        <lane id="7_0" index="0" allow="pedestrian" speed="13.89" length="81.67" width="2.00" shape="521.20,431.96 516.68,350.42"/>
        <lane id="7_1" index="1" disallow="pedestrian" speed="13.89" length="81.67" shape="523.80,431.82 519.27,350.27"/>
        <lane id="7_2" index="2" disallow="pedestrian" speed="13.89" length="81.67" shape="526.99,431.64 522.47,350.10"/>
    </edge>
    <edge id="715" from="370" to="714" priority="-1">
        <lane id="715_0" index="0" allow="pedestrian" speed="13.89" length="100.23" width="2.00" shape="343.74,391.53 396.41,306.26"/>
        <lane id="715_1" index="1" disallow="pedestrian" speed="13.89" length="100.23" shape="345.95,392.89 398.62,307.62"/>
    </edge>
    <edge id="720" from="380" to="719" priority="-1">
        <lane id="720_0" index="0" allow="pedestrian" speed="13.89" length="67.30" width="2.00" shape="949.25,525.66 956.52,592.56"/>
        <lane id="720_1" index="1" disallow="pedestrian" speed="13.89" length="67.30" shape="946.67,525.94 953.93,592.84"/>
        <lane id="720_2" index="2" disallow="pedestrian" speed="13.89" length="67.30" shape="943.49,526.28 950.75,593.19"/>
    </edge>
    <edge id="724" from="380" to="723" priority="-1">
        <lane id="724_0" index="0" allow="pedestrian" speed="13.89" length="100.57" width="2.00" shape="954.82,515.23 1050.54,546.06"/>
        <lane id="724_1" index="1" disallow="pedestrian" speed="13.89" length="100.57" shape="954.02,517.70 1049.74,548.54"/>
    </edge>
    <edge id="729" from="442" to="728" priority="-1">
        <lane id="729_0" index="0" allow="pedestrian" speed="13.89" length="70.67" width="2.00" shape="927.95,176.65 958.57,240.34"/>
        <lane id="729_1" index="1" disallow="pedestrian" speed="13.89" length="70.67" shape="925.61,177.78 956.23,241.47"/>
    </edge>
    <edge id="731" from="442" to="730" priority="-1">
        <lane id="731_0" index="0" allow="pedestrian" speed="13.89" length="62.24" width="2.00" shape="924.54,153.79 975.38,117.89"/>
        <lane id="731_1" index="1" disallow="pedestrian" speed="13.89" length="62.24" shape="926.04,155.92 976.88,120.01"/>
        <lane id="731_2" index="2" disallow="pedestrian" speed="13.89" length="62.24" shape="927.89,158.53 978.73,122.62"/>
    </edge>
    <edge id="741" from="442" to="740" priority="-1">
        <lane id="741_0" index="0" allow="pedestrian" speed="13.89" length="89.35" width="2.00" shape="907.00,158.44 872.20,76.15"/>
        <lane id="741_1" index="1" disallow="pedestrian" speed="13.89" length="89.35" shape="909.40,157.43 874.60,75.14"/>
        <lane id="741_2" index="2" disallow="pedestrian" speed="13.89" length="89.35" shape="912.34,156.18 877.55,73.89"/>
    </edge>
    <edge id="743" from="210" to="557" priority="-1">
        <lane id="743_0" index="0" allow="pedestrian" speed="13.89" length="88.34" width="2.00" shape="796.97,596.31 710.38,613.81"/>
        <lane id="743_1" index="1" disallow="pedestrian" speed="13.89" length="88.34" shape="796.45,593.76 709.87,611.27"/>
        <lane id="743_2" index="2" disallow="pedestrian" speed="13.89" length="88.34" shape="795.82,590.62 709.23,608.13"/>
    </edge>
    <edge id="745" from="210" to="744" priority="-1">
        <lane id="745_0" index="0" allow="pedestrian" speed="13.89" length="132.16" width="2.00" shape="809.74,583.78 940.07,605.71"/>
        <lane id="745_1" index="1" disallow="pedestrian" speed="13.89" length="132.16" shape="809.30,586.34 939.64,608.27"/>
    </edge>
    <edge id="747" from="6" to="714" priority="-1">
        <lane id="747_0" index="0" allow="pedestrian" speed="13.89" length="115.93" width="2.00" shape="514.50,347.54 404.73,310.25"/>
        <lane id="747_1" index="1" disallow="pedestrian" speed="13.89" length="115.93" shape="515.33,345.08 405.57,307.79"/>
    </edge>
    <edge id="766" from="557" to="765" priority="-1">
        <lane id="766_0" index="0" allow="pedestrian" speed="13.89" length="67.13" width="2.00" shape="681.03,616.07 614.04,611.71"/>
        <lane id="766_1" index="1" disallow="pedestrian" speed="13.89" length="67.13" shape="681.20,613.48 614.20,609.12"/>
        <lane id="766_2" index="2" disallow="pedestrian" speed="13.89" length="67.13" shape="681.40,610.29 614.41,605.93"/>
    </edge>
    <edge id="768" from="583" to="241" priority="-1">
        <lane id="768_0" index="0" allow="pedestrian" speed="13.89" length="92.69" width="2.00" shape="645.02,840.47 552.68,848.64"/>
        <lane id="768_1" index="1" disallow="pedestrian" speed="13.89" length="92.69" shape="644.79,837.88 552.45,846.05"/>
        <lane id="768_2" index="2" disallow="pedestrian" speed="13.89" length="92.69" shape="644.51,834.69 552.17,842.86"/>
    </edge>
    <edge id="775" from="89" to="774" priority="-1">
        <lane id="775_0" index="0" allow="pedestrian" speed="13.89" length="98.06" width="2.00" shape="513.71,626.17 607.98,599.18"/>
        <lane id="775_1" index="1" disallow="pedestrian" speed="13.89" length="98.06" shape="514.42,628.67 608.70,601.68"/>
    </edge>
    <edge id="776" from="10" to="765" priority="-1">
        <lane id="776_0" index="0" allow="pedestrian" speed="13.89" length="93.24" width="2.00" shape="565.39,514.27 611.95,595.05"/>
        <lane id="776_1" index="1" disallow="pedestrian" speed="13.89" length="93.24" shape="563.14,515.57 609.70,596.35"/>
    </edge>
    <edge id="778" from="690" to="777" priority="-1">
        <lane id="778_0" index="0" allow="pedestrian" speed="13.89" length="113.60" width="2.00" shape="307.83,487.70 366.13,585.19"/>
        <lane id="778_1" index="1" disallow="pedestrian" speed="13.89" length="113.60" shape="305.60,489.03 363.90,586.53"/>
    </edge>
    <edge id="780" from="690" to="779" priority="-1">
        <lane id="780_0" index="0" allow="pedestrian" speed="13.89" length="71.07" width="2.00" shape="296.82,491.96 258.92,552.08"/>
        <lane id="780_1" index="1" disallow="pedestrian" speed="13.89" length="71.07" shape="294.62,490.58 256.72,550.69"/>
        <lane id="780_2" index="2" disallow="pedestrian" speed="13.89" length="71.07" shape="291.92,488.87 254.02,548.99"/>
    </edge>
    <edge id="784" from="692" to="783" priority="-1">
        <lane id="784_0" index="0" allow="pedestrian" speed="13.89" length="109.08" width="2.00" shape="250.65,334.36 146.27,366.01"/>
        <lane id="784_1" index="1" disallow="pedestrian" speed="13.89" length="109.08" shape="249.90,331.87 145.51,363.52"/>
        <lane id="784_2" index="2" disallow="pedestrian" speed="13.89" length="109.08" shape="248.97,328.81 144.58,360.46"/>
    </edge>
    <edge id="786" from="692" to="785" priority="-1">
        <lane id="786_0" index="0" allow="pedestrian" speed="13.89" length="114.92" width="2.00" shape="268.81,314.39 371.82,263.46"/>
        <lane id="786_1" index="1" disallow="pedestrian" speed="13.89" length="114.92" shape="269.96,316.72 372.97,265.79"/>
    </edge>
    <edge id="810" from="692" to="809" priority="-1">
        <lane id="810_0" index="0" allow="pedestrian" speed="13.89" length="108.11" width="2.00" shape="249.00,317.60 225.14,212.16"/>
        <lane id="810_1" index="1" disallow="pedestrian" speed="13.89" length="108.11" shape="251.54,317.03 227.67,211.58"/>
        <lane id="810_2" index="2" disallow="pedestrian" speed="13.89" length="108.11" shape="254.66,316.32 230.79,210.88"/>
    </edge>
    <edge id="83" from="10" to="82" priority="-1">
        <lane id="83_0" index="0" allow="pedestrian" speed="13.89" length="70.88" width="2.00" shape="551.25,519.08 491.89,557.81"/>
        <lane id="83_1" index="1" disallow="pedestrian" speed="13.89" length="70.88" shape="549.83,516.91 490.47,555.63"/>
    </edge>
    <edge id="85" from="26" to="82" priority="-1">
        <lane id="85_0" index="0" allow="pedestrian" speed="13.89" length="69.41" width="2.00" shape="438.08,489.93 478.19,546.58"/>
        <lane id="85_1" index="1" disallow="pedestrian" speed="13.89" length="69.41" shape="435.96,491.43 476.07,548.08"/>
    </edge>
    <edge id="90" from="82" to="89" priority="-1">
        <lane id="90_0" index="0" allow="pedestrian" speed="13.89" length="65.37" width="2.00" shape="490.44,561.72 508.76,624.47"/>
        <lane id="90_1" index="1" disallow="pedestrian" speed="13.89" length="65.37" shape="487.95,562.45 506.26,625.20"/>
        <lane id="90_2" index="2" disallow="pedestrian" speed="13.89" length="65.37" shape="484.87,563.34 503.19,626.09"/>
    </edge>
    <edge id="917" from="410" to="728" priority="-1">
        <lane id="917_0" index="0" allow="pedestrian" speed="13.89" length="112.83" width="2.00" shape="1013.62,346.88 952.04,252.34"/>
        <lane id="917_1" index="1" disallow="pedestrian" speed="13.89" length="112.83" shape="1015.80,345.46 954.22,250.93"/>
        <lane id="917_2" index="2" disallow="pedestrian" speed="13.89" length="112.83" shape="1018.48,343.72 956.90,249.18"/>
    </edge>

    <tlLogic id="1" type="static" programID="0" offset="0">
        <phase duration="28" state="rrrrgGGgrrrgGgGrGr"/>
        <phase duration="5"  state="rrrrgGGgrrrgGgrrrr"/>
        <phase duration="3"  state="rrrryyygrrryygrrrr"/>
        <phase duration="6"  state="rrrrrrrGrrrrrGrrrr"/>
        <phase duration="3"  state="rrrrrrryrrrrryrrrr"/>
        <phase duration="28" state="gGGgrrrrgGgrrrrGrG"/>
        <phase duration="5"  state="gGGgrrrrgGgrrrrrrr"/>
        <phase duration="3"  state="yyygrrrryygrrrrrrr"/>
        <phase duration="6"  state="rrrGrrrrrrGrrrrrrr"/>
        <phase duration="3"  state="rrryrrrrrryrrrrrrr"/>
    </tlLogic>
    <tlLogic id="1453" type="static" programID="0" offset="0">
        <phase duration="37" state="rrrgGGgrrrrgGGgGrGr"/>
        <phase duration="5"  state="rrrgGGgrrrrgGGgrrrr"/>
        <phase duration="3"  state="rrryyyyrrrryyyyrrrr"/>
        <phase duration="37" state="gGgrrrrgGGgrrrrrGrG"/>
        <phase duration="5"  state="gGgrrrrgGGgrrrrrrrr"/>
        <phase duration="3"  state="yyyrrrryyyyrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="182" type="static" programID="0" offset="0">
        <phase duration="37" state="rrgGGgGrr"/>
        <phase duration="5"  state="rrgGGgrrr"/>
        <phase duration="3"  state="rryyyyrrr"/>
        <phase duration="37" state="ggrrrrrGG"/>
        <phase duration="5"  state="ggrrrrrrr"/>
        <phase duration="3"  state="yyrrrrrrr"/>
    </tlLogic>
    <tlLogic id="186" type="static" programID="0" offset="0">
        <phase duration="28" state="gGgrrrgGgrrrrGrG"/>
        <phase duration="5"  state="gGgrrrgGgrrrrrrr"/>
        <phase duration="3"  state="yygrrryygrrrrrrr"/>
        <phase duration="6"  state="rrGrrrrrGrrrrrrr"/>
        <phase duration="3"  state="rryrrrrryrrrrrrr"/>
        <phase duration="28" state="rrrgGgrrrgGgGrGr"/>
        <phase duration="5"  state="rrrgGgrrrgGgrrrr"/>
        <phase duration="3"  state="rrryygrrryygrrrr"/>
        <phase duration="6"  state="rrrrrGrrrrrGrrrr"/>
        <phase duration="3"  state="rrrrryrrrrryrrrr"/>
    </tlLogic>
    <tlLogic id="225" type="static" programID="0" offset="0">
        <phase duration="37" state="gGgrrrrgGgrrrrGrG"/>
        <phase duration="5"  state="gGgrrrrgGgrrrrrrr"/>
        <phase duration="3"  state="yyyrrrryyyrrrrrrr"/>
        <phase duration="37" state="rrrgGGgrrrgGgGrGr"/>
        <phase duration="5"  state="rrrgGGgrrrgGgrrrr"/>
        <phase duration="3"  state="rrryyyyrrryyyrrrr"/>
    </tlLogic>
    <tlLogic id="231" type="static" programID="0" offset="0">
        <phase duration="33" state="rrrgGgrrrgGGgGrGr"/>
        <phase duration="5"  state="rrrgGgrrrgGGgrrrr"/>
        <phase duration="3"  state="rrryyyrrryyyyrrrr"/>
        <phase duration="32" state="gGgrrrgGgrrrrrGrG"/>
        <phase duration="5"  state="gGgrrrgGgrrrrrrrr"/>
        <phase duration="3"  state="yygrrryygrrrrrrrr"/>
        <phase duration="6"  state="rrGrrrrrGrrrrrrrr"/>
        <phase duration="3"  state="rryrrrrryrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="233" type="static" programID="0" offset="0">
        <phase duration="33" state="rrrrgGGgrrrgGgGrGr"/>
        <phase duration="5"  state="rrrrgGGgrrrgGgrrrr"/>
        <phase duration="3"  state="rrrryyyyrrryyyrrrr"/>
        <phase duration="32" state="gGGgrrrrgGgrrrrGrG"/>
        <phase duration="5"  state="gGGgrrrrgGgrrrrrrr"/>
        <phase duration="3"  state="yyygrrrryygrrrrrrr"/>
        <phase duration="6"  state="rrrGrrrrrrGrrrrrrr"/>
        <phase duration="3"  state="rrryrrrrrryrrrrrrr"/>
    </tlLogic>
    <tlLogic id="239" type="static" programID="0" offset="0">
        <phase duration="28" state="rrrgGgrrrrgGGgGrGr"/>
        <phase duration="5"  state="rrrgGgrrrrgGGgrrrr"/>
        <phase duration="3"  state="rrryygrrrryyygrrrr"/>
        <phase duration="6"  state="rrrrrGrrrrrrrGrrrr"/>
        <phase duration="3"  state="rrrrryrrrrrrryrrrr"/>
        <phase duration="28" state="gGgrrrgGGgrrrrrGrG"/>
        <phase duration="5"  state="gGgrrrgGGgrrrrrrrr"/>
        <phase duration="3"  state="yygrrryyygrrrrrrrr"/>
        <phase duration="6"  state="rrGrrrrrrGrrrrrrrr"/>
        <phase duration="3"  state="rryrrrrrryrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="241" type="static" programID="0" offset="0">
        <phase duration="33" state="GgrrgGGrGr"/>
        <phase duration="5"  state="GgrrgGGrrr"/>
        <phase duration="3"  state="Ggrryyyrrr"/>
        <phase duration="6"  state="GGrrrrrrrr"/>
        <phase duration="3"  state="yyrrrrrrrr"/>
        <phase duration="32" state="rrggrrrGrG"/>
        <phase duration="5"  state="rrggrrrrrr"/>
        <phase duration="3"  state="rryyrrrrrr"/>
    </tlLogic>
    <tlLogic id="370" type="static" programID="0" offset="0">
        <phase duration="28" state="rrrrgGgrrrgGgGrGr"/>
        <phase duration="5"  state="rrrrgGgrrrgGgrrrr"/>
        <phase duration="3"  state="rrrryygrrryygrrrr"/>
        <phase duration="6"  state="rrrrrrGrrrrrGrrrr"/>
        <phase duration="3"  state="rrrrrryrrrrryrrrr"/>
        <phase duration="28" state="gGGgrrrgGgrrrrGrG"/>
        <phase duration="5"  state="gGGgrrrgGgrrrrrrr"/>
        <phase duration="3"  state="yyygrrryygrrrrrrr"/>
        <phase duration="6"  state="rrrGrrrrrGrrrrrrr"/>
        <phase duration="3"  state="rrryrrrrryrrrrrrr"/>
    </tlLogic>
    <tlLogic id="442" type="static" programID="0" offset="0">
        <phase duration="33" state="gGGgrrrrgGgrrrrrGrG"/>
        <phase duration="5"  state="gGGgrrrrgGgrrrrrrrr"/>
        <phase duration="3"  state="yyygrrrryygrrrrrrrr"/>
        <phase duration="6"  state="rrrGrrrrrrGrrrrrrrr"/>
        <phase duration="3"  state="rrryrrrrrryrrrrrrrr"/>
        <phase duration="32" state="rrrrgGGgrrrgGGgGrGr"/>
        <phase duration="5"  state="rrrrgGGgrrrgGGgrrrr"/>
        <phase duration="3"  state="rrrryyyyrrryyyyrrrr"/>
    </tlLogic>
    <tlLogic id="557" type="static" programID="0" offset="0">
        <phase duration="33" state="gGGGgrrrrG"/>
        <phase duration="5"  state="gGGGgrrrrr"/>
        <phase duration="3"  state="yyyGgrrrrr"/>
        <phase duration="6"  state="rrrGGrrrrr"/>
        <phase duration="3"  state="rrryyrrrrr"/>
        <phase duration="32" state="rrrrrggGGr"/>
        <phase duration="5"  state="rrrrrggrrr"/>
        <phase duration="3"  state="rrrrryyrrr"/>
    </tlLogic>
    <tlLogic id="692" type="static" programID="0" offset="0">
        <phase duration="37" state="rrrrgGGgrrrrgGgGrGr"/>
        <phase duration="5"  state="rrrrgGGgrrrrgGgrrrr"/>
        <phase duration="3"  state="rrrryyyyrrrryyyrrrr"/>
        <phase duration="37" state="gGGgrrrrgGGgrrrrGrG"/>
        <phase duration="5"  state="gGGgrrrrgGGgrrrrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrrrrr"/>
    </tlLogic>
    <tlLogic id="783" type="static" programID="0" offset="0">
        <phase duration="28" state="rrrgGgrrrgGgGrGr"/>
        <phase duration="5"  state="rrrgGgrrrgGgrrrr"/>
        <phase duration="3"  state="rrryygrrryygrrrr"/>
        <phase duration="6"  state="rrrrrGrrrrrGrrrr"/>
        <phase duration="3"  state="rrrrryrrrrryrrrr"/>
        <phase duration="28" state="gGgrrrgGgrrrrGrG"/>
        <phase duration="5"  state="gGgrrrgGgrrrrrrr"/>
        <phase duration="3"  state="yygrrryygrrrrrrr"/>
        <phase duration="6"  state="rrGrrrrrGrrrrrrr"/>
        <phase duration="3"  state="rryrrrrryrrrrrrr"/>
    </tlLogic>

    <junction id="1" type="traffic_light" x="529.29" y="444.18" incLanes="-11_0 -11_1 -11_2 -3_0 -3_1 -3_2 -7_0 -7_1 -7_2 -27_0 -27_1 -27_2 :1_w1_0 :1_w2_0 :1_w3_0 :1_w0_0" intLanes=":1_14_0 :1_1_0 :1_1_1 :1_15_0 :1_16_0 :1_5_0 :1_5_1 :1_17_0 :1_18_0 :1_9_0 :1_19_0 :1_20_0 :1_12_0 :1_21_0 :1_c0_0 :1_c1_0 :1_c2_0 :1_c3_0" shape="525.59,456.69 538.05,451.25 538.53,449.46 539.60,448.26 541.20,446.87 543.36,445.29 546.06,443.50 538.78,432.01 537.83,432.39 537.48,432.32 537.23,432.08 537.06,431.67 536.98,431.09 520.20,432.02 520.21,434.04 520.00,435.77 519.58,437.21 518.93,438.38 518.07,439.25 516.98,439.85 522.92,455.56 524.05,455.38 524.52,455.49 524.94,455.75 525.29,456.15">
        <request index="0"  response="100100000001100000" foes="100100000001100000" cont="1"/>
        <request index="1"  response="010111100011100000" foes="010111110011100000" cont="0"/>
        <request index="2"  response="010111100011100000" foes="010111110011100000" cont="0"/>
        <request index="3"  response="001111001111100000" foes="001111001111100000" cont="1"/>
        <request index="4"  response="001100000000000000" foes="001110001000000000" cont="1"/>
        <request index="5"  response="101000000000001001" foes="101010011000001111" cont="0"/>
        <request index="6"  response="101000010000001000" foes="101010011000001111" cont="0"/>
        <request index="7"  response="011001010000001000" foes="011001011000001110" cont="1"/>
        <request index="8"  response="011001000000000000" foes="011001000000001000" cont="1"/>
        <request index="9"  response="010111000011110000" foes="010111000011111000" cont="0"/>
        <request index="10" response="110011000011100110" foes="110011000011100110" cont="1"/>
        <request index="11" response="110000000000000000" foes="110000000000000110" cont="1"/>
        <request index="12" response="101000010100001000" foes="101000011110001110" cont="0"/>
        <request index="13" response="100100010001111000" foes="100100011001111110" cont="1"/>
        <request index="14" response="000000000000000000" foes="000010001000011111" cont="0"/>
        <request index="15" response="000000000000000000" foes="000001000111111000" cont="0"/>
        <request index="16" response="000000000000000000" foes="000000111110000110" cont="0"/>
        <request index="17" response="000000000000000000" foes="000011110001100001" cont="0"/>
    </junction>
    <junction id="10" type="priority_stop" x="557.92" y="509.72" incLanes="-776_0 -776_1 -776_2 11_0 11_1 -83_0 -83_1 :10_w1_0 :10_w2_0 :10_w0_0" intLanes=":10_7_0 :10_1_0 :10_1_1 :10_3_0 :10_8_0 :10_5_0 :10_6_0 :10_c0_0 :10_c1_0 :10_c2_0" shape="554.47,520.56 566.26,513.77 564.88,511.38 563.86,509.61 563.06,508.14 562.31,506.64 561.45,504.79 560.34,502.26 547.88,507.71 548.04,508.91 547.84,509.50 547.45,510.08 546.88,510.65 546.12,511.21 551.80,519.92 552.84,519.51 553.31,519.53 553.73,519.72 554.12,520.06">
        <request index="0" response="1000000000" foes="1010010000" cont="1"/>
        <request index="1" response="0000000000" foes="0111110000" cont="0"/>
        <request index="2" response="0000000000" foes="0111110000" cont="0"/>
        <request index="3" response="0000000000" foes="0111000000" cont="0"/>
        <request index="4" response="1000000111" foes="1101000111" cont="1"/>
        <request index="5" response="0100000110" foes="1100000110" cont="0"/>
        <request index="6" response="0010011110" foes="1010011110" cont="0"/>
        <request index="7" response="0000001111" foes="0001001111" cont="0"/>
        <request index="8" response="0000011110" foes="0000111110" cont="0"/>
        <request index="9" response="0001100000" foes="0001110001" cont="0"/>
    </junction>
    <junction id="1030" type="dead_end" x="402.77" y="879.26" incLanes="1031_0 1031_1" intLanes="" shape="402.77,879.26 404.14,884.28 402.77,879.26"/>
    <junction id="1141" type="dead_end" x="93.39" y="246.24" incLanes="1142_0 1142_1" intLanes="" shape="93.39,246.24 88.49,247.98 93.39,246.24"/>
    <junction id="1147" type="dead_end" x="0.00" y="345.54" incLanes="1148_0 1148_1" intLanes="" shape="0.00,345.54 -0.63,350.70 0.00,345.54"/>
    <junction id="1161" type="priority_stop" x="192.51" y="478.19" incLanes="1443_0 1443_1 1162_0 1162_1 -1454_0 -1454_1 -1454_2 :1161_w1_0 :1161_w2_0 :1161_w0_0" intLanes=":1161_0_0 :1161_1_0 :1161_2_0 :1161_3_0 :1161_6_0 :1161_5_0 :1161_c0_0 :1161_c1_0 :1161_c2_0" shape="193.28,488.56 201.88,482.71 199.49,479.16 197.77,476.50 196.44,474.25 195.21,471.95 193.78,469.11 191.87,465.28 182.57,469.93 182.85,470.97 182.75,471.38 182.50,471.72 182.09,471.99 181.52,472.18 185.42,488.52 187.51,488.07 189.29,487.81 190.75,487.73 191.91,487.83 192.75,488.10">
        <request index="0" response="100000000" foes="101000000" cont="0"/>
        <request index="1" response="000110000" foes="011111000" cont="0"/>
        <request index="2" response="000100000" foes="011100000" cont="0"/>
        <request index="3" response="100100010" foes="110100010" cont="0"/>
        <request index="4" response="010000000" foes="110000010" cont="1"/>
        <request index="5" response="001000000" foes="101001110" cont="0"/>
        <request index="6" response="000000111" foes="000100111" cont="0"/>
        <request index="7" response="000001110" foes="000011110" cont="0"/>
        <request index="8" response="000110000" foes="000111001" cont="0"/>
    </junction>
    <junction id="1165" type="priority_stop" x="466.57" y="190.80" incLanes="-1687_0 -1687_1 -1687_2 1166_0 1166_1 :1165_w1_0" intLanes=":1165_0_0 :1165_0_1 :1165_2_0 :1165_c0_0" shape="466.23,202.09 475.62,192.24 472.66,189.89 469.67,188.44 466.66,187.89 463.61,188.26 460.55,189.53 457.45,191.70">
        <request index="0" response="0000" foes="1000" cont="0"/>
        <request index="1" response="0000" foes="1000" cont="0"/>
        <request index="2" response="1000" foes="1000" cont="0"/>
        <request index="3" response="0011" foes="0111" cont="0"/>
    </junction>
    <junction id="1219" type="priority_stop" x="342.19" y="173.05" incLanes="1220_0 1220_1 -1559_0 -1559_1 -1559_2 -1557_0 -1557_1 :1219_w1_0 :1219_w2_0 :1219_w0_0" intLanes=":1219_0_0 :1219_1_0 :1219_6_0 :1219_3_0 :1219_4_0 :1219_5_0 :1219_c0_0 :1219_c1_0 :1219_c2_0" shape="340.52,182.62 350.13,178.65 350.02,177.35 350.18,176.44 350.48,175.36 350.92,174.10 351.50,172.67 339.01,167.29 338.28,168.18 337.67,168.59 336.90,168.98 335.97,169.34 334.88,169.68 337.66,179.70 338.63,179.84 339.11,180.23 339.59,180.82 340.05,181.61">
        <request index="0" response="100001000" foes="101001000" cont="0"/>
        <request index="1" response="010111000" foes="011111000" cont="0"/>
        <request index="2" response="001000000" foes="011100000" cont="1"/>
        <request index="3" response="100000000" foes="110100011" cont="0"/>
        <request index="4" response="010000000" foes="110000010" cont="0"/>
        <request index="5" response="001001100" foes="101001110" cont="0"/>
        <request index="6" response="000000011" foes="000100111" cont="0"/>
        <request index="7" response="000001100" foes="000011110" cont="0"/>
        <request index="8" response="000110000" foes="000111001" cont="0"/>
    </junction>
    <junction id="1453" type="traffic_light" x="112.23" y="497.37" incLanes="-1589_0 -1589_1 1454_0 1454_1 1454_2 -1595_0 -1595_1 -1679_0 -1679_1 :1453_w1_0 :1453_w2_0 :1453_w3_0 :1453_w0_0" intLanes=":1453_15_0 :1453_1_0 :1453_16_0 :1453_17_0 :1453_4_0 :1453_4_1 :1453_18_0 :1453_19_0 :1453_8_0 :1453_8_1 :1453_20_0 :1453_21_0 :1453_12_0 :1453_12_1 :1453_22_0 :1453_c0_0 :1453_c1_0 :1453_c2_0 :1453_c3_0" shape="108.13,509.83 121.68,508.61 121.65,505.92 121.84,504.93 122.16,504.17 122.61,503.66 123.19,503.39 119.29,487.05 116.61,487.59 114.23,487.87 112.16,487.89 110.39,487.64 108.93,487.13 107.77,486.35 100.81,494.08 101.42,494.90 101.45,495.26 101.29,495.57 100.95,495.85 100.41,496.10 105.02,508.89 106.67,508.53 107.26,508.60 107.71,508.84 107.99,509.25">
        <request index="0"  response="1001000000000110000" foes="1001000000000110000" cont="1"/>
        <request index="1"  response="0101111100001110000" foes="0101111110001110000" cont="0"/>
        <request index="2"  response="0011111001101110000" foes="0011111001101110000" cont="1"/>
        <request index="3"  response="0011000000000000000" foes="0011000001100000000" cont="1"/>
        <request index="4"  response="1010000000000000101" foes="1010100011100000111" cont="0"/>
        <request index="5"  response="1010000010000000100" foes="1010100011100000111" cont="0"/>
        <request index="6"  response="0110011110000000100" foes="0110011111100000110" cont="1"/>
        <request index="7"  response="0110011000000000000" foes="0110011000000000000" cont="1"/>
        <request index="8"  response="0101111000001111000" foes="0101111000001111100" cont="0"/>
        <request index="9"  response="0101111000001111000" foes="0101111000001111100" cont="0"/>
        <request index="10" response="1100111000001110010" foes="1100111000001110010" cont="1"/>
        <request index="11" response="1100000000000000000" foes="1100000000001000010" cont="1"/>
        <request index="12" response="1010000010010000000" foes="1010000011111000110" cont="0"/>
        <request index="13" response="1010000010000000100" foes="1010000011111000110" cont="0"/>
        <request index="14" response="1001000010000110100" foes="1001000011100110110" cont="1"/>
        <request index="15" response="0000000000000000000" foes="0000100001100001111" cont="0"/>
        <request index="16" response="0000000000000000000" foes="0000011000011111100" cont="0"/>
        <request index="17" response="0000000000000000000" foes="0000000111111000010" cont="0"/>
        <request index="18" response="0000000000000000000" foes="0000111110000110001" cont="0"/>
    </junction>
    <junction id="1558" type="priority_stop" x="390.98" y="59.89" incLanes="-1698_0 -1698_1 -1696_0 -1696_1 -1696_2 1559_0 1559_1 :1558_w1_0 :1558_w2_0 :1558_w0_0" intLanes=":1558_7_0 :1558_1_0 :1558_2_0 :1558_2_1 :1558_8_0 :1558_5_0 :1558_6_0 :1558_c0_0 :1558_c1_0 :1558_c2_0" shape="399.66,65.01 399.54,51.41 397.25,51.45 395.52,51.47 394.09,51.38 392.72,51.07 391.13,50.48 389.08,49.49 381.45,64.46 382.24,65.08 382.44,65.45 382.52,65.88 382.48,66.34 382.31,66.86 394.80,72.24 395.80,70.04 396.72,68.23 397.57,66.83 398.34,65.82 399.04,65.22">
        <request index="0" response="1000000000" foes="1010000000" cont="1"/>
        <request index="1" response="0000000000" foes="0111010000" cont="0"/>
        <request index="2" response="0000000000" foes="0111000000" cont="0"/>
        <request index="3" response="0000000000" foes="0111000000" cont="0"/>
        <request index="4" response="1000000010" foes="1101000010" cont="1"/>
        <request index="5" response="0100000000" foes="1100000000" cont="0"/>
        <request index="6" response="0010011110" foes="1010011110" cont="0"/>
        <request index="7" response="0000001111" foes="0001001111" cont="0"/>
        <request index="8" response="0000011110" foes="0000111110" cont="0"/>
        <request index="9" response="0001100000" foes="0001110001" cont="0"/>
    </junction>
    <junction id="1564" type="dead_end" x="163.60" y="157.59" incLanes="1565_0 1565_1 1565_2" intLanes="" shape="163.60,157.59 158.83,164.51 163.60,157.59"/>
    <junction id="1588" type="dead_end" x="122.31" y="609.32" incLanes="1589_0 1589_1 1589_2" intLanes="" shape="122.31,609.32 130.68,608.57 122.31,609.32"/>
    <junction id="1594" type="dead_end" x="47.53" y="439.12" incLanes="1595_0 1595_1" intLanes="" shape="47.53,439.12 44.05,442.98 47.53,439.12"/>
    <junction id="1678" type="dead_end" x="16.32" y="531.90" incLanes="1679_0 1679_1 1679_2" intLanes="" shape="16.32,531.90 19.17,539.80 16.32,531.90"/>
    <junction id="1686" type="dead_end" x="517.77" y="239.62" incLanes="1687_0 1687_1" intLanes="" shape="517.77,239.62 521.36,235.86 517.77,239.62"/>
    <junction id="1695" type="dead_end" x="273.61" y="0.00" incLanes="1696_0 1696_1 1696_2" intLanes="" shape="273.61,0.00 269.79,7.48 273.61,0.00"/>
    <junction id="1697" type="dead_end" x="496.57" y="58.93" incLanes="1698_0 1698_1 1698_2" intLanes="" shape="496.57,58.93 496.49,50.53 496.57,58.93"/>
    <junction id="175" type="priority_stop" x="703.09" y="430.55" incLanes="-187_0 -187_1 -183_0 -183_1 176_0 176_1 176_2 :175_w1_0 :175_w2_0 :175_w0_0" intLanes=":175_0_0 :175_0_1 :175_8_0 :175_3_0 :175_4_0 :175_9_0 :175_6_0 :175_6_1 :175_c0_0 :175_c1_0 :175_c2_0" shape="700.08,435.30 711.18,427.45 710.74,425.92 710.76,424.83 710.94,423.51 711.28,421.98 711.78,420.23 701.86,417.12 701.34,418.05 701.00,418.26 700.60,418.30 700.14,418.18 699.62,417.88 690.00,431.65 692.06,432.69 693.88,432.99 695.53,432.99 697.07,433.09 698.57,433.72">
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
    <junction id="182" type="traffic_light" x="733.64" y="333.29" incLanes="-217_0 -217_1 -217_2 -372_0 -372_1 -372_2 183_0 183_1 :182_w1_0 :182_w2_0 :182_w0_0" intLanes=":182_6_0 :182_7_0 :182_8_0 :182_3_0 :182_4_0 :182_9_0 :182_c0_0 :182_c1_0 :182_c2_0" shape="736.46,347.64 748.09,335.51 746.91,334.07 746.63,333.42 746.57,332.82 746.73,332.28 747.09,331.78 737.52,322.12 733.58,326.17 730.86,329.40 728.98,332.35 727.55,335.57 726.18,339.62 724.50,345.04 734.42,348.16 734.91,347.25 735.23,347.08 735.59,347.08 736.00,347.27">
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
    <junction id="186" type="traffic_light" x="748.95" y="495.36" incLanes="-211_0 -211_1 -199_0 -199_1 187_0 187_1 187_2 -201_0 -201_1 -201_2 :186_w1_0 :186_w2_0 :186_w3_0 :186_w0_0" intLanes=":186_12_0 :186_1_0 :186_13_0 :186_14_0 :186_4_0 :186_15_0 :186_16_0 :186_7_0 :186_17_0 :186_18_0 :186_10_0 :186_19_0 :186_c0_0 :186_c1_0 :186_c2_0 :186_c3_0" shape="749.73,506.65 758.61,501.26 757.50,497.95 757.62,496.32 758.18,494.70 759.20,493.09 760.68,491.49 753.56,483.91 752.58,484.43 752.09,484.40 751.59,484.17 751.09,483.75 750.59,483.13 739.49,490.99 739.65,492.60 739.28,493.79 738.60,495.24 737.62,496.94 736.34,498.91 747.56,506.60 748.30,505.87 748.66,505.78 749.02,505.89 749.38,506.18">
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
    <junction id="198" type="priority_stop" x="826.65" y="422.50" incLanes="-220_0 -220_1 217_0 217_1 217_2 199_0 199_1 :198_w1_0 :198_w2_0 :198_w0_0" intLanes=":198_0_0 :198_1_0 :198_6_0 :198_3_0 :198_4_0 :198_5_0 :198_c0_0 :198_c1_0 :198_c2_0" shape="837.42,416.40 828.97,410.34 828.16,411.09 827.73,411.21 827.29,411.17 826.83,410.96 826.36,410.58 814.73,422.70 815.69,423.94 815.88,424.51 815.88,425.04 815.69,425.55 815.30,426.02 822.41,433.60 825.95,430.26 828.53,427.73 830.55,425.55 832.42,423.25 834.58,420.35">
        <request index="0" response="000001000" foes="101001000" cont="0"/>
        <request index="1" response="010101000" foes="011101000" cont="0"/>
        <request index="2" response="001000000" foes="011100000" cont="1"/>
        <request index="3" response="100000000" foes="110100011" cont="0"/>
        <request index="4" response="010000000" foes="110000000" cont="0"/>
        <request index="5" response="000001100" foes="101001110" cont="0"/>
        <request index="6" response="000100011" foes="000100111" cont="0"/>
        <request index="7" response="000001100" foes="000011110" cont="0"/>
        <request index="8" response="000110001" foes="000111001" cont="0"/>
    </junction>
    <junction id="2" type="priority_stop" x="630.66" y="379.96" incLanes="-176_0 -176_1 -176_2 3_0 3_1 :2_w1_0" intLanes=":2_0_0 :2_0_1 :2_2_0 :2_2_1 :2_c0_0" shape="631.66,390.91 641.28,377.13 638.65,375.73 635.77,375.04 632.66,375.05 629.31,375.78 625.72,377.22 621.89,379.36 629.17,390.85 630.01,390.50 630.42,390.46 630.84,390.52 631.25,390.67">
        <request index="0" response="00000" foes="10000" cont="0"/>
        <request index="1" response="00000" foes="10000" cont="0"/>
        <request index="2" response="10000" foes="10000" cont="0"/>
        <request index="3" response="10000" foes="10000" cont="0"/>
        <request index="4" response="00011" foes="01111" cont="0"/>
    </junction>
    <junction id="200" type="dead_end" x="702.07" y="563.80" incLanes="201_0 201_1" intLanes="" shape="702.07,563.80 706.36,566.74 702.07,563.80"/>
    <junction id="210" type="priority_stop" x="804.72" y="587.19" incLanes="-745_0 -745_1 -745_2 211_0 211_1 -743_0 -743_1 :210_w1_0 :210_w2_0 :210_w0_0" intLanes=":210_0_0 :210_0_1 :210_7_0 :210_3_0 :210_4_0 :210_8_0 :210_6_0 :210_c0_0 :210_c1_0 :210_c2_0" shape="807.64,596.20 809.90,582.79 808.40,581.94 807.51,581.04 806.53,579.83 805.45,578.30 804.28,576.45 795.39,581.85 795.75,582.84 795.68,583.23 795.45,583.55 795.04,583.79 794.47,583.96 797.17,597.29 799.37,596.78 801.02,596.35 802.39,596.02 803.77,595.86 805.42,595.90">
        <request index="0" response="0000000000" foes="1010010000" cont="0"/>
        <request index="1" response="0000000000" foes="1010010000" cont="0"/>
        <request index="2" response="0101100000" foes="0111110000" cont="1"/>
        <request index="3" response="0011000000" foes="0111000000" cont="0"/>
        <request index="4" response="1001000111" foes="1101000111" cont="0"/>
        <request index="5" response="0100000000" foes="1100000100" cont="1"/>
        <request index="6" response="0000000000" foes="1010011100" cont="0"/>
        <request index="7" response="0001000111" foes="0001001111" cont="0"/>
        <request index="8" response="0000011000" foes="0000111100" cont="0"/>
        <request index="9" response="0001100011" foes="0001110011" cont="0"/>
    </junction>
    <junction id="219" type="priority_stop" x="901.83" y="317.56" incLanes="-232_0 -232_1 -234_0 -234_1 220_0 220_1 :219_w1_0 :219_w2_0 :219_w0_0" intLanes=":219_7_0 :219_1_0 :219_2_0 :219_2_1 :219_8_0 :219_5_0 :219_6_0 :219_c0_0 :219_c1_0 :219_c2_0" shape="907.57,332.75 918.08,324.12 914.73,320.31 911.99,317.76 909.47,315.91 906.80,314.23 903.60,312.16 899.46,309.16 893.10,317.38 893.74,318.40 893.74,319.07 893.53,319.83 893.12,320.70 892.49,321.67 900.95,327.72 902.20,327.56 903.19,328.17 904.41,329.23 905.87,330.76">
        <request index="0" response="1000000000" foes="1010010000" cont="1"/>
        <request index="1" response="0000000000" foes="0111110000" cont="0"/>
        <request index="2" response="0000000000" foes="0111000000" cont="0"/>
        <request index="3" response="0000000000" foes="0111000000" cont="0"/>
        <request index="4" response="1000000011" foes="1101000011" cont="1"/>
        <request index="5" response="0100000010" foes="1100000010" cont="0"/>
        <request index="6" response="0010011110" foes="1010011110" cont="0"/>
        <request index="7" response="0000001111" foes="0001001111" cont="0"/>
        <request index="8" response="0000011110" foes="0000111110" cont="0"/>
        <request index="9" response="0001100000" foes="0001110001" cont="0"/>
    </junction>
    <junction id="225" type="traffic_light" x="565.96" y="752.37" incLanes="-240_0 -240_1 226_0 226_1 226_2 -264_0 -264_1 -242_0 -242_1 :225_w1_0 :225_w2_0 :225_w3_0 :225_w0_0" intLanes=":225_13_0 :225_1_0 :225_14_0 :225_15_0 :225_16_0 :225_16_1 :225_17_0 :225_18_0 :225_8_0 :225_19_0 :225_20_0 :225_21_0 :225_22_0 :225_c0_0 :225_c1_0 :225_c2_0 :225_c3_0" shape="576.73,754.34 573.52,744.44 572.17,744.23 571.44,743.66 570.66,742.77 569.85,741.57 569.00,740.06 556.95,746.37 557.18,747.39 557.00,747.78 556.62,748.09 556.05,748.32 555.28,748.47 556.58,758.79 557.61,758.86 557.91,759.08 558.07,759.42 558.09,759.87 557.96,760.45 570.93,764.54 571.90,761.68 572.87,759.29 573.84,757.36 574.81,755.89 575.77,754.88">
        <request index="0"  response="10010000000010000" foes="10010000000110000" cont="1"/>
        <request index="1"  response="01011110001110000" foes="01011111001110000" cont="0"/>
        <request index="2"  response="00111100111110000" foes="00111100111110000" cont="1"/>
        <request index="3"  response="00110000100000000" foes="00111000100000000" cont="1"/>
        <request index="4"  response="10100001100000111" foes="10101001100000111" cont="1"/>
        <request index="5"  response="10100001100000111" foes="10101001100000111" cont="1"/>
        <request index="6"  response="01100111100000110" foes="01100111100000110" cont="1"/>
        <request index="7"  response="01100100000000000" foes="01100100000000100" cont="1"/>
        <request index="8"  response="01011100001111000" foes="01011100001111100" cont="0"/>
        <request index="9"  response="11001100001100010" foes="11001100001110010" cont="1"/>
        <request index="10" response="11000000000000010" foes="11000000001000010" cont="1"/>
        <request index="11" response="10100001110000110" foes="10100001111000110" cont="1"/>
        <request index="12" response="10010001100111110" foes="10010001100111110" cont="1"/>
        <request index="13" response="00000000000000000" foes="00001000100001111" cont="0"/>
        <request index="14" response="00000000000000000" foes="00000100011111100" cont="0"/>
        <request index="15" response="00000000000000000" foes="00000011111000010" cont="0"/>
        <request index="16" response="00000000000000000" foes="00001111000110001" cont="0"/>
    </junction>
    <junction id="231" type="traffic_light" x="985.62" y="419.60" incLanes="-387_0 -387_1 -411_0 -411_1 232_0 232_1 232_2 -381_0 -381_1 -381_2 :231_w1_0 :231_w2_0 :231_w3_0 :231_w0_0" intLanes=":231_13_0 :231_14_0 :231_15_0 :231_16_0 :231_4_0 :231_17_0 :231_18_0 :231_19_0 :231_20_0 :231_21_0 :231_10_0 :231_10_1 :231_22_0 :231_c0_0 :231_c1_0 :231_c2_0 :231_c3_0" shape="995.49,425.32 996.02,414.93 995.25,414.24 995.28,413.42 995.59,412.29 996.18,410.85 997.05,409.10 985.03,402.74 984.37,403.55 984.01,403.68 983.64,403.62 983.24,403.39 982.83,402.96 972.32,411.59 973.79,413.53 974.89,415.32 975.63,416.96 976.01,418.45 976.03,419.79 975.68,420.99 987.99,426.78 989.20,425.82 990.29,425.51 991.70,425.33 993.43,425.26">
        <request index="0"  response="10010000000010000" foes="10010000100010000" cont="1"/>
        <request index="1"  response="01011111000110000" foes="01011111100110000" cont="1"/>
        <request index="2"  response="00111110010110000" foes="00111110010110000" cont="1"/>
        <request index="3"  response="00110000010000000" foes="00111000010000000" cont="1"/>
        <request index="4"  response="10100000110000111" foes="10101000110000111" cont="0"/>
        <request index="5"  response="01100111110000110" foes="01100111110000110" cont="1"/>
        <request index="6"  response="01100110000000000" foes="01100110000000000" cont="1"/>
        <request index="7"  response="01011110000111000" foes="01011110000111100" cont="1"/>
        <request index="8"  response="11001110000110011" foes="11001110000110011" cont="1"/>
        <request index="9"  response="11000000000000010" foes="11000000000100010" cont="1"/>
        <request index="10" response="10100000111000010" foes="10100000111100110" cont="0"/>
        <request index="11" response="10100000110000110" foes="10100000111100110" cont="0"/>
        <request index="12" response="10010000110011110" foes="10010000110011110" cont="1"/>
        <request index="13" response="00000000000000000" foes="00001000010001111" cont="0"/>
        <request index="14" response="00000000000000000" foes="00000110001111100" cont="0"/>
        <request index="15" response="00000000000000000" foes="00000001111100010" cont="0"/>
        <request index="16" response="00000000000000000" foes="00001111100010001" cont="0"/>
    </junction>
    <junction id="233" type="traffic_light" x="816.25" y="251.40" incLanes="234_0 234_1 -443_0 -443_1 -443_2 -421_0 -421_1 -421_2 372_0 372_1 :233_w1_0 :233_w2_0 :233_w3_0 :233_w0_0" intLanes=":233_14_0 :233_1_0 :233_1_1 :233_15_0 :233_16_0 :233_5_0 :233_5_1 :233_17_0 :233_18_0 :233_9_0 :233_19_0 :233_20_0 :233_12_0 :233_21_0 :233_c0_0 :233_c1_0 :233_c2_0 :233_c3_0" shape="822.40,262.73 828.76,254.50 828.06,253.68 827.96,253.27 828.04,252.85 828.30,252.43 828.72,252.01 820.08,241.51 818.26,241.92 816.89,241.69 815.21,241.17 813.23,240.36 810.94,239.26 803.31,254.23 804.14,254.89 804.29,255.26 804.26,255.66 804.06,256.09 803.67,256.55 813.25,266.21 815.16,264.46 816.92,263.18 818.53,262.37 819.97,262.02 821.27,262.14">
        <request index="0"  response="100100000001100000" foes="100100000001100000" cont="1"/>
        <request index="1"  response="010111100011100000" foes="010111110011100000" cont="0"/>
        <request index="2"  response="010111100011100000" foes="010111110011100000" cont="0"/>
        <request index="3"  response="001111001111100000" foes="001111001111100000" cont="1"/>
        <request index="4"  response="001100000000000000" foes="001110001000000000" cont="1"/>
        <request index="5"  response="101000000000001001" foes="101010011000001111" cont="0"/>
        <request index="6"  response="101000010000001000" foes="101010011000001111" cont="0"/>
        <request index="7"  response="011001010000001000" foes="011001011000001110" cont="1"/>
        <request index="8"  response="011001000000000000" foes="011001000000001000" cont="1"/>
        <request index="9"  response="010111000011110000" foes="010111000011111000" cont="0"/>
        <request index="10" response="110011000011100110" foes="110011000011100110" cont="1"/>
        <request index="11" response="110000000000000000" foes="110000000000000110" cont="1"/>
        <request index="12" response="101000010100001000" foes="101000011110001110" cont="0"/>
        <request index="13" response="100100010001111000" foes="100100011001111110" cont="1"/>
        <request index="14" response="000000000000000000" foes="000010001000011111" cont="0"/>
        <request index="15" response="000000000000000000" foes="000001000111111000" cont="0"/>
        <request index="16" response="000000000000000000" foes="000000111110000110" cont="0"/>
        <request index="17" response="000000000000000000" foes="000011110001100001" cont="0"/>
    </junction>
    <junction id="239" type="traffic_light" x="657.62" y="722.57" incLanes="-562_0 -562_1 -562_2 -558_0 -558_1 -558_2 240_0 240_1 -584_0 -584_1 :239_w1_0 :239_w2_0 :239_w3_0 :239_w0_0" intLanes=":239_14_0 :239_1_0 :239_15_0 :239_16_0 :239_4_0 :239_17_0 :239_18_0 :239_7_0 :239_7_1 :239_19_0 :239_20_0 :239_11_0 :239_11_1 :239_21_0 :239_c0_0 :239_c1_0 :239_c2_0 :239_c3_0" shape="663.87,734.47 670.61,719.08 669.20,718.23 668.77,717.74 668.53,717.21 668.46,716.64 668.57,716.02 652.59,710.84 651.64,713.56 650.67,715.85 649.71,717.70 648.73,719.11 647.75,720.09 646.77,720.63 649.98,730.52 651.00,730.74 651.32,731.31 651.51,732.20 651.58,733.41 651.52,734.93 661.90,735.67 662.18,734.65 662.46,734.37 662.84,734.25 663.31,734.29">
        <request index="0"  response="100100000000010000" foes="100100001000010000" cont="1"/>
        <request index="1"  response="010111110000110000" foes="010111111000110000" cont="0"/>
        <request index="2"  response="001111100110110000" foes="001111100110110000" cont="1"/>
        <request index="3"  response="001100000000000000" foes="001100000110000000" cont="1"/>
        <request index="4"  response="101000001000000101" foes="101010001110000111" cont="0"/>
        <request index="5"  response="011001111000000100" foes="011001111110000110" cont="1"/>
        <request index="6"  response="011001100000000000" foes="011001100000000000" cont="1"/>
        <request index="7"  response="010111100000111000" foes="010111100000111100" cont="0"/>
        <request index="8"  response="010111100000111000" foes="010111100000111100" cont="0"/>
        <request index="9"  response="110011100000110011" foes="110011100000110011" cont="1"/>
        <request index="10" response="110000000000000000" foes="110000000000100010" cont="1"/>
        <request index="11" response="101000001001000000" foes="101000001111100110" cont="0"/>
        <request index="12" response="101000001000000100" foes="101000001111100110" cont="0"/>
        <request index="13" response="100100001000010100" foes="100100001110010110" cont="1"/>
        <request index="14" response="000000000000000000" foes="000010000110001111" cont="0"/>
        <request index="15" response="000000000000000000" foes="000001100001111100" cont="0"/>
        <request index="16" response="000000000000000000" foes="000000011111100010" cont="0"/>
        <request index="17" response="000000000000000000" foes="000011111000010001" cont="0"/>
    </junction>
    <junction id="241" type="traffic_light" x="537.50" y="842.55" incLanes="768_0 768_1 768_2 242_0 242_1 242_2 -1031_0 -1031_1 -1031_2 :241_w1_0 :241_w2_0 :241_w0_0" intLanes=":241_0_0 :241_7_0 :241_8_0 :241_9_0 :241_10_0 :241_5_0 :241_5_1 :241_c0_0 :241_c1_0 :241_c2_0" shape="552.77,849.63 551.29,832.90 550.25,832.78 549.95,832.55 549.79,832.21 549.77,831.74 549.90,831.17 536.93,827.07 536.15,829.40 535.39,831.34 534.66,832.89 533.95,834.04 533.27,834.80 532.61,835.18 536.19,848.30 539.63,847.69 542.21,847.83 544.38,848.42 546.57,849.13 549.22,849.64">
        <request index="0" response="1010001000" foes="1010001000" cont="0"/>
        <request index="1" response="0111111000" foes="0111111000" cont="1"/>
        <request index="2" response="0111100000" foes="0111100000" cont="1"/>
        <request index="3" response="1101100011" foes="1101100011" cont="1"/>
        <request index="4" response="1100000000" foes="1100000010" cont="1"/>
        <request index="5" response="1010001100" foes="1010001110" cont="0"/>
        <request index="6" response="1010001000" foes="1010001110" cont="0"/>
        <request index="7" response="0000000000" foes="0001100111" cont="0"/>
        <request index="8" response="0000000000" foes="0000011110" cont="0"/>
        <request index="9" response="0000000000" foes="0001111001" cont="0"/>
    </junction>
    <junction id="26" type="priority_stop" x="427.70" y="482.53" incLanes="-85_0 -85_1 27_0 27_1 27_2 -371_0 -371_1 :26_w1_0 :26_w2_0 :26_w0_0" intLanes=":26_0_0 :26_1_0 :26_6_0 :26_3_0 :26_4_0 :26_5_0 :26_c0_0 :26_c1_0 :26_c2_0" shape="430.41,495.36 438.90,489.35 438.47,488.36 438.50,487.95 438.70,487.58 439.08,487.27 439.61,487.01 433.68,471.29 431.35,472.12 429.36,472.71 427.69,473.08 426.37,473.21 425.37,473.11 424.71,472.77 417.71,480.46 420.77,483.30 422.96,485.48 424.65,487.39 426.21,489.41 428.01,491.94">
        <request index="0" response="000001000" foes="101001000" cont="0"/>
        <request index="1" response="010101000" foes="011101000" cont="0"/>
        <request index="2" response="001000000" foes="011100000" cont="1"/>
        <request index="3" response="100000000" foes="110100011" cont="0"/>
        <request index="4" response="010000000" foes="110000000" cont="0"/>
        <request index="5" response="000001100" foes="101001110" cont="0"/>
        <request index="6" response="000100011" foes="000100111" cont="0"/>
        <request index="7" response="000001100" foes="000011110" cont="0"/>
        <request index="8" response="000110001" foes="000111001" cont="0"/>
    </junction>
    <junction id="263" type="dead_end" x="468.09" y="764.68" incLanes="264_0 264_1" intLanes="" shape="468.09,764.68 468.74,769.84 468.09,764.68"/>
    <junction id="370" type="traffic_light" x="341.17" y="403.68" incLanes="371_0 371_1 -715_0 -715_1 -693_0 -693_1 -693_2 -691_0 -691_1 -691_2 :370_w1_0 :370_w2_0 :370_w3_0 :370_w0_0" intLanes=":370_13_0 :370_1_0 :370_1_1 :370_14_0 :370_15_0 :370_5_0 :370_16_0 :370_17_0 :370_8_0 :370_18_0 :370_19_0 :370_11_0 :370_20_0 :370_c0_0 :370_c1_0 :370_c2_0 :370_c3_0" shape="343.85,413.16 350.86,405.47 349.62,403.26 349.58,401.86 349.92,400.26 350.64,398.46 351.74,396.47 342.89,391.00 342.14,391.79 341.74,391.93 341.31,391.90 340.86,391.70 340.39,391.32 328.79,403.47 329.64,404.58 329.84,405.15 329.88,405.71 329.77,406.28 329.50,406.85 341.19,413.81 342.01,412.85 342.45,412.65 342.90,412.63 343.37,412.81">
        <request index="0"  response="10010000000100000" foes="10010001000100000" cont="1"/>
        <request index="1"  response="01011110001100000" foes="01011111001100000" cont="0"/>
        <request index="2"  response="01011110001100000" foes="01011111001100000" cont="0"/>
        <request index="3"  response="00111100111100000" foes="00111100111100000" cont="1"/>
        <request index="4"  response="00110000000000000" foes="00111000100000000" cont="1"/>
        <request index="5"  response="10100001000001001" foes="10101001100001111" cont="0"/>
        <request index="6"  response="01100101000001000" foes="01100101100001110" cont="1"/>
        <request index="7"  response="01100100000000000" foes="01100100000001000" cont="1"/>
        <request index="8"  response="01011100001110000" foes="01011100001111000" cont="0"/>
        <request index="9"  response="11001100001100111" foes="11001100001100111" cont="1"/>
        <request index="10" response="11000000000000000" foes="11000000000000110" cont="1"/>
        <request index="11" response="10100001010001000" foes="10100001111001110" cont="0"/>
        <request index="12" response="10010001000111000" foes="10010001100111110" cont="1"/>
        <request index="13" response="00000000000000000" foes="00001000100011111" cont="0"/>
        <request index="14" response="00000000000000000" foes="00000100011111000" cont="0"/>
        <request index="15" response="00000000000000000" foes="00000011111000110" cont="0"/>
        <request index="16" response="00000000000000000" foes="00001111000100001" cont="0"/>
    </junction>
    <junction id="380" type="priority_stop" x="940.66" y="515.08" incLanes="-720_0 -720_1 -724_0 -724_1 381_0 381_1 :380_w1_0 :380_w2_0 :380_w0_0" intLanes=":380_0_0 :380_0_1 :380_7_0 :380_3_0 :380_4_0 :380_8_0 :380_6_0 :380_c0_0 :380_c1_0 :380_c2_0" shape="936.73,527.02 950.25,525.55 950.34,524.51 950.56,524.21 950.90,524.06 951.36,524.04 951.93,524.17 955.12,514.28 952.93,513.51 951.20,512.78 949.91,512.07 949.07,511.40 948.68,510.75 948.74,510.13 936.43,504.34 934.69,508.80 934.09,512.27 934.31,515.30 935.03,518.41 935.94,522.14">
        <request index="0" response="0000000000" foes="1010010000" cont="0"/>
        <request index="1" response="0000000000" foes="1010010000" cont="0"/>
        <request index="2" response="0101100000" foes="0111110000" cont="1"/>
        <request index="3" response="0010000000" foes="0110000000" cont="0"/>
        <request index="4" response="1001000111" foes="1101000111" cont="0"/>
        <request index="5" response="0100000000" foes="1100000100" cont="1"/>
        <request index="6" response="0000000000" foes="1010010100" cont="0"/>
        <request index="7" response="0001000111" foes="0001001111" cont="0"/>
        <request index="8" response="0000011000" foes="0000111100" cont="0"/>
        <request index="9" response="0001100011" foes="0001110011" cont="0"/>
    </junction>
    <junction id="386" type="dead_end" x="1118.37" y="426.45" incLanes="387_0 387_1" intLanes="" shape="1118.37,426.45 1118.64,421.26 1118.37,426.45"/>
    <junction id="410" type="priority_stop" x="1023.34" y="348.24" incLanes="-917_0 -917_1 -917_2 411_0 411_1 411_2 :410_w1_0" intLanes=":410_0_0 :410_3_0 :410_3_1 :410_c0_0" shape="1026.86,338.26 1012.79,347.43 1013.16,348.27 1013.22,348.70 1013.20,349.13 1013.09,349.57 1012.90,350.01 1024.93,356.37 1026.69,352.63 1027.88,349.18 1028.49,346.02 1028.52,343.15 1027.98,340.56">
        <request index="0" response="0000" foes="1000" cont="0"/>
        <request index="1" response="1000" foes="1000" cont="1"/>
        <request index="2" response="1000" foes="1000" cont="1"/>
        <request index="3" response="0001" foes="0111" cont="0"/>
    </junction>
    <junction id="420" type="dead_end" x="728.74" y="206.78" incLanes="421_0 421_1 421_2" intLanes="" shape="728.74,206.78 724.92,214.26 728.74,206.78"/>
    <junction id="442" type="traffic_light" x="918.66" y="167.01" incLanes="-729_0 -729_1 -729_2 -731_0 -731_1 -741_0 -741_1 -741_2 443_0 443_1 :442_w1_0 :442_w2_0 :442_w3_0 :442_w0_0" intLanes=":442_15_0 :442_1_0 :442_1_1 :442_16_0 :442_17_0 :442_5_0 :442_5_1 :442_18_0 :442_19_0 :442_9_0 :442_20_0 :442_21_0 :442_12_0 :442_12_1 :442_22_0 :442_c0_0 :442_c1_0 :442_c2_0 :442_c3_0" shape="916.60,182.11 928.86,176.22 927.94,173.80 927.58,171.54 927.79,169.44 928.57,167.49 929.91,165.71 931.81,164.09 923.97,152.98 922.97,153.41 922.55,153.38 922.17,153.18 921.84,152.82 921.55,152.29 906.08,158.83 907.09,161.60 907.67,164.08 907.80,166.27 907.49,168.17 906.73,169.77 905.54,171.08 914.19,181.58 915.14,181.07 915.56,181.08 915.95,181.25 916.29,181.59">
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
    <junction id="557" type="traffic_light" x="694.28" y="609.52" incLanes="743_0 743_1 743_2 -766_0 -766_1 -766_2 558_0 558_1 558_2 :557_w1_0 :557_w2_0 :557_w0_0" intLanes=":557_7_0 :557_1_0 :557_1_1 :557_3_0 :557_8_0 :557_9_0 :557_10_0 :557_c0_0 :557_c1_0 :557_c2_0" shape="710.58,614.79 707.89,601.46 702.47,602.33 698.42,602.49 695.06,602.16 691.67,601.55 687.57,600.86 682.05,600.31 680.96,617.07 682.00,617.35 682.31,617.64 682.46,618.03 682.47,618.52 682.34,619.10 698.32,624.29 699.34,621.94 700.77,619.90 702.60,618.16 704.85,616.73 707.51,615.61">
        <request index="0" response="1010000000" foes="1010000000" cont="1"/>
        <request index="1" response="0111100000" foes="0111110000" cont="0"/>
        <request index="2" response="0111000000" foes="0111110000" cont="0"/>
        <request index="3" response="0111000000" foes="0111000000" cont="0"/>
        <request index="4" response="1101000110" foes="1101000110" cont="1"/>
        <request index="5" response="1100000110" foes="1100000110" cont="1"/>
        <request index="6" response="1010011110" foes="1010011110" cont="1"/>
        <request index="7" response="0000000000" foes="0001001111" cont="0"/>
        <request index="8" response="0000000000" foes="0000111110" cont="0"/>
        <request index="9" response="0000000000" foes="0001110001" cont="0"/>
    </junction>
    <junction id="561" type="dead_end" x="762.84" y="768.61" incLanes="562_0 562_1 562_2" intLanes="" shape="762.84,768.61 766.21,760.91 762.84,768.61"/>
    <junction id="583" type="priority_stop" x="649.76" y="832.62" incLanes="584_0 584_1 -768_0 -768_1 -768_2 :583_w1_0" intLanes=":583_0_0 :583_0_1 :583_3_0 :583_c0_0" shape="655.60,823.84 645.23,823.10 645.00,823.95 644.77,824.26 644.47,824.49 644.09,824.65 643.63,824.73 645.11,841.46 647.98,840.75 650.40,839.14 652.38,836.65 653.90,833.27 654.98,829.00">
        <request index="0" response="0000" foes="1000" cont="0"/>
        <request index="1" response="0000" foes="1000" cont="0"/>
        <request index="2" response="1000" foes="1000" cont="1"/>
        <request index="3" response="0011" foes="0111" cont="0"/>
    </junction>
    <junction id="6" type="priority_stop" x="523.86" y="346.29" incLanes="7_0 7_1 7_2 -747_0 -747_1 :6_w1_0" intLanes=":6_0_0 :6_1_0 :6_1_1 :6_c0_0" shape="515.68,350.47 532.45,349.54 531.95,347.59 530.65,345.69 528.56,343.85 525.67,342.06 521.99,340.33 517.52,338.64 514.18,348.49 514.97,348.93 515.26,349.23 515.48,349.59 515.61,350.00">
        <request index="0" response="0000" foes="1000" cont="0"/>
        <request index="1" response="1000" foes="1000" cont="0"/>
        <request index="2" response="1000" foes="1000" cont="0"/>
        <request index="3" response="0001" foes="0111" cont="0"/>
    </junction>
    <junction id="690" type="priority_stop" x="297.01" y="477.79" incLanes="-778_0 -778_1 691_0 691_1 -780_0 -780_1 -780_2 :690_w1_0 :690_w2_0 :690_w0_0" intLanes=":690_0_0 :690_1_0 :690_7_0 :690_3_0 :690_4_0 :690_4_1 :690_8_0 :690_c0_0 :690_c1_0 :690_c2_0" shape="299.76,492.52 308.69,487.18 307.00,484.26 305.68,481.77 304.73,479.71 304.15,478.07 303.93,476.85 304.09,476.07 292.41,469.11 283.46,483.54 297.67,492.50 298.37,491.75 298.72,491.66 299.07,491.76 299.42,492.04">
        <request index="0" response="1000000000" foes="1010000000" cont="0"/>
        <request index="1" response="0101111000" foes="0111111000" cont="0"/>
        <request index="2" response="0010000000" foes="0111000000" cont="1"/>
        <request index="3" response="0000000000" foes="1101000010" cont="0"/>
        <request index="4" response="0000000000" foes="1100000010" cont="0"/>
        <request index="5" response="0000000000" foes="1100000010" cont="0"/>
        <request index="6" response="0010001100" foes="1010001110" cont="1"/>
        <request index="7" response="0000000011" foes="0001000111" cont="0"/>
        <request index="8" response="0000111100" foes="0000111110" cont="0"/>
        <request index="9" response="0001111000" foes="0001111001" cont="0"/>
    </junction>
    <junction id="692" type="traffic_light" x="258.12" y="324.36" incLanes="693_0 693_1 693_2 -786_0 -786_1 -786_2 -810_0 -810_1 -784_0 -784_1 :692_w1_0 :692_w2_0 :692_w3_0 :692_w0_0" intLanes=":692_15_0 :692_1_0 :692_1_1 :692_16_0 :692_17_0 :692_5_0 :692_5_1 :692_18_0 :692_19_0 :692_9_0 :692_9_1 :692_20_0 :692_21_0 :692_13_0 :692_22_0 :692_c0_0 :692_c1_0 :692_c2_0 :692_c3_0" shape="262.44,340.10 274.04,327.95 273.44,327.09 273.41,326.70 273.56,326.33 273.88,325.99 274.39,325.69 268.36,313.49 266.33,314.44 264.63,315.10 263.28,315.46 262.27,315.54 261.61,315.33 261.29,314.82 248.03,317.82 248.31,320.05 248.21,320.89 247.96,321.54 247.56,322.01 247.00,322.30 250.94,335.31 254.41,335.18 256.28,335.77 258.24,336.78 260.29,338.22">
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
    <junction id="714" type="priority_stop" x="402.16" y="304.94" incLanes="747_0 747_1 715_0 715_1 :714_w1_0" intLanes=":714_0_0 :714_1_0 :714_c0_0" shape="404.41,311.20 407.75,301.35 405.24,300.73 402.91,300.65 400.78,301.11 398.85,302.11 397.11,303.65 395.56,305.73">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="100" foes="100" cont="0"/>
        <request index="2" response="001" foes="011" cont="0"/>
    </junction>
    <junction id="719" type="dead_end" x="949.16" y="593.36" incLanes="720_0 720_1 720_2" intLanes="" shape="949.16,593.36 957.51,592.45 949.16,593.36"/>
    <junction id="723" type="dead_end" x="1049.25" y="550.06" incLanes="724_0 724_1" intLanes="" shape="1049.25,550.06 1050.84,545.11 1049.25,550.06"/>
    <junction id="728" type="priority_stop" x="956.34" y="245.39" incLanes="917_0 917_1 917_2 729_0 729_1 :728_w1_0" intLanes=":728_0_0 :728_0_1 :728_2_0 :728_2_1 :728_c0_0" shape="951.20,252.89 965.28,243.72 963.27,242.13 962.23,241.90 961.23,241.64 960.29,241.07 959.47,239.91 947.22,245.80 948.54,248.51 949.04,249.44 949.57,250.35 950.26,251.44">
        <request index="0" response="00000" foes="10000" cont="0"/>
        <request index="1" response="00000" foes="10000" cont="0"/>
        <request index="2" response="00000" foes="10000" cont="0"/>
        <request index="3" response="00000" foes="10000" cont="0"/>
        <request index="4" response="01111" foes="01111" cont="0"/>
    </junction>
    <junction id="730" type="dead_end" x="979.65" y="123.93" incLanes="731_0 731_1 731_2" intLanes="" shape="979.65,123.93 974.80,117.07 979.65,123.93"/>
    <junction id="740" type="dead_end" x="879.02" y="73.27" incLanes="741_0 741_1 741_2" intLanes="" shape="879.02,73.27 871.28,76.54 879.02,73.27"/>
    <junction id="744" type="dead_end" x="939.37" y="609.85" incLanes="745_0 745_1" intLanes="" shape="939.37,609.85 940.23,604.72 939.37,609.85"/>
    <junction id="765" type="priority_stop" x="612.37" y="604.19" incLanes="766_0 766_1 766_2 776_0 776_1 :765_w1_0" intLanes=":765_0_0 :765_0_1 :765_2_0 :765_2_1 :765_c0_0" shape="613.97,612.71 615.06,595.95 614.15,595.75 613.75,595.55 613.40,595.28 613.09,594.95 612.82,594.55 601.03,601.34 603.14,604.70 605.27,607.47 607.42,609.65 609.59,611.26 611.77,612.28">
        <request index="0" response="00000" foes="10000" cont="0"/>
        <request index="1" response="00000" foes="10000" cont="0"/>
        <request index="2" response="10000" foes="10000" cont="0"/>
        <request index="3" response="10000" foes="10000" cont="0"/>
        <request index="4" response="00011" foes="01111" cont="0"/>
    </junction>
    <junction id="774" type="dead_end" x="609.14" y="603.22" incLanes="775_0 775_1" intLanes="" shape="609.14,603.22 607.71,598.22 609.14,603.22"/>
    <junction id="777" type="dead_end" x="362.53" y="587.35" incLanes="778_0 778_1" intLanes="" shape="362.53,587.35 366.99,584.68 362.53,587.35"/>
    <junction id="779" type="priority_stop" x="246.62" y="557.72" incLanes="780_0 780_1 780_2 -1443_0 -1443_1 :779_w1_0" intLanes=":779_0_0 :779_1_0 :779_1_1 :779_c0_0" shape="259.77,552.61 245.56,543.65 244.84,544.41 244.48,544.51 244.11,544.42 243.74,544.15 243.37,543.69 234.77,549.54 239.35,555.34 243.76,559.02 248.01,560.59 252.09,560.04 256.01,557.38">
        <request index="0" response="0000" foes="1000" cont="0"/>
        <request index="1" response="1000" foes="1000" cont="0"/>
        <request index="2" response="1000" foes="1000" cont="0"/>
        <request index="3" response="0001" foes="0111" cont="0"/>
    </junction>
    <junction id="783" type="traffic_light" x="134.39" y="361.88" incLanes="-1162_0 -1162_1 784_0 784_1 784_2 -1142_0 -1142_1 -1142_2 -1148_0 -1148_1 -1148_2 :783_w1_0 :783_w2_0 :783_w3_0 :783_w0_0" intLanes=":783_12_0 :783_1_0 :783_13_0 :783_14_0 :783_4_0 :783_15_0 :783_16_0 :783_7_0 :783_17_0 :783_18_0 :783_10_0 :783_19_0 :783_c0_0 :783_c1_0 :783_c2_0 :783_c3_0" shape="134.84,374.41 144.14,369.76 144.01,368.66 144.30,368.17 144.82,367.72 145.57,367.32 146.56,366.97 142.61,353.95 141.21,353.32 140.41,352.23 139.55,350.63 138.63,348.53 137.64,345.91 124.82,350.45 124.97,351.47 124.83,351.80 124.53,352.02 124.09,352.12 123.50,352.09 121.86,365.60 124.76,366.15 127.36,367.07 129.67,368.35 131.69,370.01 133.41,372.02">
        <request index="0"  response="1001000000010000" foes="1001000100010000" cont="1"/>
        <request index="1"  response="0101111000110000" foes="0101111100110000" cont="0"/>
        <request index="2"  response="0011110011110000" foes="0011110011110000" cont="1"/>
        <request index="3"  response="0011000000000000" foes="0011100010000000" cont="1"/>
        <request index="4"  response="1010000100000101" foes="1010100110000111" cont="0"/>
        <request index="5"  response="0110011100000100" foes="0110011110000110" cont="1"/>
        <request index="6"  response="0110010000000000" foes="0110010000000100" cont="1"/>
        <request index="7"  response="0101110000111000" foes="0101110000111100" cont="0"/>
        <request index="8"  response="1100110000110011" foes="1100110000110011" cont="1"/>
        <request index="9"  response="1100000000000000" foes="1100000000100010" cont="1"/>
        <request index="10" response="1010000101000100" foes="1010000111100110" cont="0"/>
        <request index="11" response="1001000100011100" foes="1001000110011110" cont="1"/>
        <request index="12" response="0000000000000000" foes="0000100010001111" cont="0"/>
        <request index="13" response="0000000000000000" foes="0000010001111100" cont="0"/>
        <request index="14" response="0000000000000000" foes="0000001111100010" cont="0"/>
        <request index="15" response="0000000000000000" foes="0000111100010001" cont="0"/>
    </junction>
    <junction id="785" type="priority_stop" x="379.83" y="264.18" incLanes="-1166_0 -1166_1 -1166_2 -1220_0 -1220_1 786_0 786_1 :785_w1_0 :785_w2_0 :785_w0_0" intLanes=":785_0_0 :785_0_1 :785_7_0 :785_3_0 :785_4_0 :785_8_0 :785_6_0 :785_c0_0 :785_c1_0 :785_c2_0" shape="392.23,264.70 383.44,254.31 382.51,254.83 382.11,254.82 381.74,254.64 381.43,254.29 381.15,253.76 371.54,257.73 372.24,260.02 372.31,260.91 372.19,261.63 371.88,262.18 371.38,262.56 377.40,274.75 380.81,273.03 383.29,271.67 385.26,270.40 387.13,268.99 389.31,267.17">
        <request index="0" response="0000000000" foes="1010010000" cont="0"/>
        <request index="1" response="0000000000" foes="1010010000" cont="0"/>
        <request index="2" response="0101100000" foes="0111110000" cont="1"/>
        <request index="3" response="0011000000" foes="0111000000" cont="0"/>
        <request index="4" response="1001000111" foes="1101000111" cont="0"/>
        <request index="5" response="0100000000" foes="1100000100" cont="1"/>
        <request index="6" response="0000000000" foes="1010011100" cont="0"/>
        <request index="7" response="0001000111" foes="0001001111" cont="0"/>
        <request index="8" response="0000011000" foes="0000111100" cont="0"/>
        <request index="9" response="0001100011" foes="0001110011" cont="0"/>
    </junction>
    <junction id="809" type="priority_stop" x="230.86" y="203.92" incLanes="810_0 810_1 810_2 1557_0 1557_1 -1565_0 -1565_1 :809_w1_0 :809_w2_0 :809_w0_0" intLanes=":809_0_0 :809_0_1 :809_7_0 :809_3_0 :809_4_0 :809_8_0 :809_6_0 :809_c0_0 :809_c1_0 :809_c2_0" shape="224.16,212.38 237.43,209.37 237.40,208.34 237.56,207.93 237.85,207.59 238.25,207.32 238.77,207.12 235.99,197.10 233.43,197.58 232.31,197.59 231.30,197.46 230.40,197.18 229.61,196.75 221.90,207.95 223.27,209.18 223.59,209.78 223.79,210.46 223.95,211.30">
        <request index="0" response="0000000000" foes="1010010000" cont="0"/>
        <request index="1" response="0000000000" foes="1010010000" cont="0"/>
        <request index="2" response="0101100000" foes="0111110000" cont="1"/>
        <request index="3" response="0011000000" foes="0111000000" cont="0"/>
        <request index="4" response="1001000111" foes="1101000111" cont="0"/>
        <request index="5" response="0100000000" foes="1100000100" cont="1"/>
        <request index="6" response="0000000000" foes="1010011100" cont="0"/>
        <request index="7" response="0001000111" foes="0001001111" cont="0"/>
        <request index="8" response="0000011000" foes="0000111100" cont="0"/>
        <request index="9" response="0001100011" foes="0001110011" cont="0"/>
    </junction>
    <junction id="82" type="priority_stop" x="482.01" y="559.24" incLanes="-90_0 -90_1 -90_2 83_0 83_1 85_0 85_1 :82_w1_0 :82_w2_0 :82_w0_0" intLanes=":82_0_0 :82_6_0 :82_2_0 :82_3_0 :82_7_0 :82_5_0 :82_c0_0 :82_c1_0 :82_c2_0" shape="475.27,566.14 491.40,561.44 491.29,560.34 491.40,559.85 491.63,559.41 491.97,559.01 492.43,558.65 486.75,549.94 484.38,550.48 483.12,550.06 481.80,549.17 480.43,547.82 479.01,546.00 470.52,552.01 472.22,554.67 473.20,556.79 473.73,558.68 474.07,560.65 474.50,563.03">
        <request index="0" response="000000000" foes="101001000" cont="0"/>
        <request index="1" response="010110000" foes="011111000" cont="1"/>
        <request index="2" response="001000000" foes="011000000" cont="0"/>
        <request index="3" response="100100011" foes="110100011" cont="0"/>
        <request index="4" response="010000000" foes="110000010" cont="1"/>
        <request index="5" response="000000000" foes="101001010" cont="0"/>
        <request index="6" response="000100011" foes="000100111" cont="0"/>
        <request index="7" response="000001100" foes="000011110" cont="0"/>
        <request index="8" response="000110001" foes="000111001" cont="0"/>
    </junction>
    <junction id="89" type="priority_stop" x="503.66" y="633.41" incLanes="-226_0 -226_1 -775_0 -775_1 90_0 90_1 90_2 :89_w1_0 :89_w2_0 :89_w0_0" intLanes=":89_0_0 :89_0_1 :89_8_0 :89_3_0 :89_4_0 :89_9_0 :89_6_0 :89_6_1 :89_c0_0 :89_c1_0 :89_c2_0" shape="503.25,643.83 515.30,637.53 515.00,636.48 515.08,636.06 515.33,635.71 515.73,635.42 516.29,635.20 513.43,625.20 511.62,625.49 510.93,625.40 510.38,625.15 509.98,624.75 509.72,624.19 493.59,628.89 494.89,632.42 496.29,634.81 497.81,636.61 499.47,638.36 501.27,640.58">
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

    <junction id=":1_14_0" type="internal" x="525.84" y="451.98" incLanes=":1_0_0" intLanes=":1_5_0 :1_5_1 :1_10_0 :1_c0_0 :1_c3_0"/>
    <junction id=":1_15_0" type="internal" x="530.74" y="448.59" incLanes=":1_3_0 -7_1" intLanes=":1_5_0 :1_5_1 :1_7_0 :1_8_0 :1_9_0 :1_12_0 :1_13_0 :1_c0_0 :1_c1_0"/>
    <junction id=":1_16_0" type="internal" x="535.63" y="447.94" incLanes=":1_4_0" intLanes=":1_9_0 :1_13_0 :1_c0_0 :1_c1_0"/>
    <junction id=":1_17_0" type="internal" x="534.83" y="440.84" incLanes=":1_7_0 -27_1" intLanes=":1_1_0 :1_1_1 :1_3_0 :1_9_0 :1_10_0 :1_11_0 :1_12_0 :1_c1_0 :1_c2_0"/>
    <junction id=":1_18_0" type="internal" x="536.81" y="436.39" incLanes=":1_8_0" intLanes=":1_3_0 :1_12_0 :1_c1_0 :1_c2_0"/>
    <junction id=":1_19_0" type="internal" x="529.87" y="437.75" incLanes=":1_10_0 -11_1 -11_2" intLanes=":1_0_0 :1_1_0 :1_1_1 :1_5_0 :1_5_1 :1_7_0 :1_12_0 :1_13_0 :1_c2_0 :1_c3_0"/>
    <junction id=":1_20_0" type="internal" x="523.64" y="435.83" incLanes=":1_11_0" intLanes=":1_1_0 :1_1_1 :1_7_0 :1_c2_0 :1_c3_0"/>
    <junction id=":1_21_0" type="internal" x="523.85" y="445.21" incLanes=":1_13_0 -3_1 -3_2" intLanes=":1_1_0 :1_1_1 :1_3_0 :1_4_0 :1_5_0 :1_5_1 :1_9_0 :1_10_0 :1_c0_0 :1_c3_0"/>
    <junction id=":10_7_0" type="internal" x="553.88" y="515.79" incLanes=":10_0_0" intLanes=":10_4_0 :10_c0_0 :10_c2_0"/>
    <junction id=":10_8_0" type="internal" x="557.63" y="506.81" incLanes=":10_4_0 -776_1 -776_2" intLanes=":10_0_0 :10_1_0 :10_1_1 :10_6_0 :10_c1_0 :10_c2_0"/>
    <junction id=":1161_6_0" type="internal" x="186.47" y="472.45" incLanes=":1161_4_0" intLanes=":1161_1_0 :1161_c1_0 :1161_c2_0"/>
    <junction id=":1219_6_0" type="internal" x="346.73" y="175.72" incLanes=":1219_2_0" intLanes=":1219_5_0 :1219_c0_0 :1219_c1_0"/>
    <junction id=":1453_15_0" type="internal" x="107.83" y="504.91" incLanes=":1453_0_0" intLanes=":1453_4_0 :1453_4_1 :1453_10_0 :1453_c0_0 :1453_c3_0"/>
    <junction id=":1453_16_0" type="internal" x="111.81" y="504.62" incLanes=":1453_2_0 -1595_1" intLanes=":1453_4_0 :1453_4_1 :1453_6_0 :1453_7_0 :1453_8_0 :1453_8_1 :1453_12_0 :1453_12_1 :1453_14_0 :1453_c0_0 :1453_c1_0"/>
    <junction id=":1453_17_0" type="internal" x="118.23" y="504.90" incLanes=":1453_3_0" intLanes=":1453_8_0 :1453_8_1 :1453_14_0 :1453_c0_0 :1453_c1_0"/>
    <junction id=":1453_18_0" type="internal" x="116.62" y="497.30" incLanes=":1453_6_0 -1679_1" intLanes=":1453_1_0 :1453_2_0 :1453_8_0 :1453_8_1 :1453_10_0 :1453_11_0 :1453_12_0 :1453_12_1 :1453_c1_0 :1453_c2_0"/>
    <junction id=":1453_19_0" type="internal" x="116.18" y="491.23" incLanes=":1453_7_0" intLanes=":1453_2_0 :1453_12_0 :1453_12_1 :1453_c1_0 :1453_c2_0"/>
    <junction id=":1453_20_0" type="internal" x="108.95" y="493.38" incLanes=":1453_10_0 -1589_1" intLanes=":1453_0_0 :1453_1_0 :1453_4_0 :1453_4_1 :1453_6_0 :1453_12_0 :1453_12_1 :1453_14_0 :1453_c2_0 :1453_c3_0"/>
    <junction id=":1453_21_0" type="internal" x="105.53" y="494.81" incLanes=":1453_11_0" intLanes=":1453_1_0 :1453_6_0 :1453_c2_0 :1453_c3_0"/>
    <junction id=":1453_22_0" type="internal" x="106.10" y="498.64" incLanes=":1453_14_0 1454_1 1454_2" intLanes=":1453_1_0 :1453_2_0 :1453_3_0 :1453_4_0 :1453_4_1 :1453_8_0 :1453_8_1 :1453_10_0 :1453_c0_0 :1453_c3_0"/>
    <junction id=":1558_7_0" type="internal" x="393.27" y="67.22" incLanes=":1558_0_0" intLanes=":1558_c0_0 :1558_c2_0"/>
    <junction id=":1558_8_0" type="internal" x="388.46" y="57.50" incLanes=":1558_4_0 -1698_1" intLanes=":1558_1_0 :1558_6_0 :1558_c1_0 :1558_c2_0"/>
    <junction id=":175_8_0" type="internal" x="702.53" y="431.38" incLanes=":175_2_0 176_1 176_2" intLanes=":175_4_0 :175_5_0 :175_6_0 :175_6_1 :175_c0_0 :175_c1_0"/>
    <junction id=":175_9_0" type="internal" x="702.96" y="421.66" incLanes=":175_5_0" intLanes=":175_2_0 :175_c1_0 :175_c2_0"/>
    <junction id=":182_6_0" type="internal" x="733.16" y="343.57" incLanes=":182_0_0" intLanes=":182_3_0 :182_c0_0 :182_c2_0"/>
    <junction id=":182_7_0" type="internal" x="737.66" y="327.95" incLanes=":182_1_0" intLanes=":182_3_0 :182_4_0 :182_5_0 :182_c0_0 :182_c1_0"/>
    <junction id=":182_8_0" type="internal" x="743.27" y="334.76" incLanes=":182_2_0" intLanes=":182_c0_0 :182_c1_0"/>
    <junction id=":182_9_0" type="internal" x="730.34" y="340.77" incLanes=":182_5_0 -372_2" intLanes=":182_1_0 :182_3_0 :182_c0_0 :182_c2_0"/>
    <junction id=":186_12_0" type="internal" x="747.73" y="501.87" incLanes=":186_0_0" intLanes=":186_4_0 :186_8_0 :186_c0_0 :186_c3_0"/>
    <junction id=":186_13_0" type="internal" x="750.77" y="499.27" incLanes=":186_2_0 187_1" intLanes=":186_4_0 :186_5_0 :186_6_0 :186_7_0 :186_10_0 :186_11_0 :186_c0_0 :186_c1_0"/>
    <junction id=":186_14_0" type="internal" x="754.00" y="499.43" incLanes=":186_3_0" intLanes=":186_7_0 :186_11_0 :186_c0_0 :186_c1_0"/>
    <junction id=":186_15_0" type="internal" x="752.71" y="492.47" incLanes=":186_5_0 -201_1" intLanes=":186_1_0 :186_2_0 :186_7_0 :186_8_0 :186_9_0 :186_10_0 :186_c1_0 :186_c2_0"/>
    <junction id=":186_16_0" type="internal" x="752.14" y="488.24" incLanes=":186_6_0" intLanes=":186_2_0 :186_10_0 :186_c1_0 :186_c2_0"/>
    <junction id=":186_17_0" type="internal" x="747.27" y="491.68" incLanes=":186_8_0 -211_1" intLanes=":186_0_0 :186_1_0 :186_4_0 :186_5_0 :186_10_0 :186_11_0 :186_c2_0 :186_c3_0"/>
    <junction id=":186_18_0" type="internal" x="742.98" y="493.42" incLanes=":186_9_0" intLanes=":186_1_0 :186_5_0 :186_c2_0 :186_c3_0"/>
    <junction id=":186_19_0" type="internal" x="745.45" y="498.90" incLanes=":186_11_0 -199_1" intLanes=":186_1_0 :186_2_0 :186_3_0 :186_4_0 :186_7_0 :186_8_0 :186_c0_0 :186_c3_0"/>
    <junction id=":198_6_0" type="internal" x="828.53" y="414.95" incLanes=":198_2_0" intLanes=":198_5_0 :198_c0_0 :198_c1_0"/>
    <junction id=":210_7_0" type="internal" x="806.10" y="588.48" incLanes=":210_2_0 -743_1" intLanes=":210_4_0 :210_5_0 :210_6_0 :210_c0_0 :210_c1_0"/>
    <junction id=":210_8_0" type="internal" x="799.56" y="584.00" incLanes=":210_5_0" intLanes=":210_2_0 :210_c1_0 :210_c2_0"/>
    <junction id=":219_7_0" type="internal" x="902.75" y="324.09" incLanes=":219_0_0" intLanes=":219_4_0 :219_c0_0 :219_c2_0"/>
    <junction id=":219_8_0" type="internal" x="899.90" y="315.01" incLanes=":219_4_0 -232_1" intLanes=":219_0_0 :219_1_0 :219_6_0 :219_c1_0 :219_c2_0"/>
    <junction id=":225_13_0" type="internal" x="568.88" y="759.70" incLanes=":225_0_0" intLanes=":225_4_0 :225_4_1 :225_9_0 :225_c0_0 :225_c3_0"/>
    <junction id=":225_14_0" type="internal" x="570.73" y="751.80" incLanes=":225_2_0 -264_1" intLanes=":225_4_0 :225_4_1 :225_6_0 :225_7_0 :225_8_0 :225_11_0 :225_12_0 :225_c0_0 :225_c1_0"/>
    <junction id=":225_15_0" type="internal" x="570.20" y="747.19" incLanes=":225_3_0" intLanes=":225_8_0 :225_12_0 :225_c0_0 :225_c1_0"/>
    <junction id=":225_16_0" type="internal" x="568.36" y="759.54" incLanes=":225_4_0" intLanes=":225_0_0 :225_1_0 :225_2_0 :225_8_0 :225_9_0 :225_12_0 :225_c1_0 :225_c3_0"/>
    <junction id=":225_16_1" type="internal" x="565.31" y="758.58" incLanes=":225_4_1" intLanes=":225_0_0 :225_1_0 :225_2_0 :225_8_0 :225_9_0 :225_12_0 :225_c1_0 :225_c3_0"/>
    <junction id=":225_17_0" type="internal" x="564.43" y="748.87" incLanes=":225_6_0 -242_1" intLanes=":225_1_0 :225_2_0 :225_8_0 :225_9_0 :225_10_0 :225_11_0 :225_c1_0 :225_c2_0"/>
    <junction id=":225_18_0" type="internal" x="560.87" y="748.84" incLanes=":225_7_0" intLanes=":225_2_0 :225_11_0 :225_c1_0 :225_c2_0"/>
    <junction id=":225_19_0" type="internal" x="560.74" y="752.11" incLanes=":225_9_0 -240_1" intLanes=":225_0_0 :225_1_0 :225_4_0 :225_4_1 :225_6_0 :225_11_0 :225_12_0 :225_c2_0 :225_c3_0"/>
    <junction id=":225_20_0" type="internal" x="560.23" y="755.77" incLanes=":225_10_0" intLanes=":225_1_0 :225_6_0 :225_c2_0 :225_c3_0"/>
    <junction id=":225_21_0" type="internal" x="561.65" y="748.43" incLanes=":225_11_0" intLanes=":225_1_0 :225_2_0 :225_6_0 :225_7_0 :225_8_0 :225_9_0 :225_c1_0 :225_c3_0"/>
    <junction id=":225_22_0" type="internal" x="562.87" y="758.10" incLanes=":225_12_0 226_1 226_2" intLanes=":225_1_0 :225_2_0 :225_3_0 :225_4_0 :225_4_1 :225_8_0 :225_9_0 :225_c0_0 :225_c3_0"/>
    <junction id=":231_13_0" type="internal" x="988.21" y="422.47" incLanes=":231_0_0" intLanes=":231_4_0 :231_8_0 :231_c0_0 :231_c3_0"/>
    <junction id=":231_14_0" type="internal" x="977.85" y="412.22" incLanes=":231_1_0" intLanes=":231_4_0 :231_5_0 :231_8_0 :231_9_0 :231_10_0 :231_10_1 :231_12_0 :231_c0_0 :231_c2_0"/>
    <junction id=":231_15_0" type="internal" x="988.62" y="417.97" incLanes=":231_2_0 232_1" intLanes=":231_4_0 :231_5_0 :231_6_0 :231_7_0 :231_10_0 :231_10_1 :231_12_0 :231_c0_0 :231_c1_0"/>
    <junction id=":231_16_0" type="internal" x="991.95" y="416.23" incLanes=":231_3_0" intLanes=":231_7_0 :231_12_0 :231_c0_0 :231_c1_0"/>
    <junction id=":231_17_0" type="internal" x="991.11" y="411.24" incLanes=":231_5_0 -381_1 -381_2" intLanes=":231_1_0 :231_2_0 :231_7_0 :231_8_0 :231_9_0 :231_10_0 :231_10_1 :231_c1_0 :231_c2_0"/>
    <junction id=":231_18_0" type="internal" x="985.37" y="407.44" incLanes=":231_6_0" intLanes=":231_2_0 :231_10_0 :231_10_1 :231_c1_0 :231_c2_0"/>
    <junction id=":231_19_0" type="internal" x="991.92" y="416.88" incLanes=":231_7_0" intLanes=":231_2_0 :231_3_0 :231_4_0 :231_5_0 :231_10_0 :231_10_1 :231_12_0 :231_c0_0 :231_c2_0"/>
    <junction id=":231_20_0" type="internal" x="980.98" y="411.90" incLanes=":231_8_0 -387_1" intLanes=":231_0_0 :231_1_0 :231_4_0 :231_5_0 :231_10_0 :231_10_1 :231_12_0 :231_c2_0 :231_c3_0"/>
    <junction id=":231_21_0" type="internal" x="977.41" y="412.59" incLanes=":231_9_0" intLanes=":231_1_0 :231_5_0 :231_c2_0 :231_c3_0"/>
    <junction id=":231_22_0" type="internal" x="983.92" y="421.23" incLanes=":231_12_0 -411_1" intLanes=":231_1_0 :231_2_0 :231_3_0 :231_4_0 :231_7_0 :231_8_0 :231_c0_0 :231_c3_0"/>
    <junction id=":233_14_0" type="internal" x="813.80" y="261.08" incLanes=":233_0_0" intLanes=":233_5_0 :233_5_1 :233_10_0 :233_c0_0 :233_c3_0"/>
    <junction id=":233_15_0" type="internal" x="819.92" y="254.73" incLanes=":233_3_0 -421_1" intLanes=":233_5_0 :233_5_1 :233_7_0 :233_8_0 :233_9_0 :233_12_0 :233_13_0 :233_c0_0 :233_c1_0"/>
    <junction id=":233_16_0" type="internal" x="824.15" y="253.93" incLanes=":233_4_0" intLanes=":233_9_0 :233_13_0 :233_c0_0 :233_c1_0"/>
    <junction id=":233_17_0" type="internal" x="820.30" y="249.30" incLanes=":233_7_0 372_1" intLanes=":233_1_0 :233_1_1 :233_3_0 :233_9_0 :233_10_0 :233_11_0 :233_12_0 :233_c1_0 :233_c2_0"/>
    <junction id=":233_18_0" type="internal" x="818.03" y="245.32" incLanes=":233_8_0" intLanes=":233_3_0 :233_12_0 :233_c1_0 :233_c2_0"/>
    <junction id=":233_19_0" type="internal" x="811.51" y="248.04" incLanes=":233_10_0 234_1" intLanes=":233_0_0 :233_1_0 :233_1_1 :233_5_0 :233_5_1 :233_7_0 :233_12_0 :233_13_0 :233_c2_0 :233_c3_0"/>
    <junction id=":233_20_0" type="internal" x="807.97" y="253.89" incLanes=":233_11_0" intLanes=":233_1_0 :233_1_1 :233_7_0 :233_c2_0 :233_c3_0"/>
    <junction id=":233_21_0" type="internal" x="810.48" y="255.85" incLanes=":233_13_0 -443_1 -443_2" intLanes=":233_1_0 :233_1_1 :233_3_0 :233_4_0 :233_5_0 :233_5_1 :233_9_0 :233_10_0 :233_c0_0 :233_c3_0"/>
    <junction id=":239_14_0" type="internal" x="659.74" y="731.50" incLanes=":239_0_0" intLanes=":239_4_0 :239_9_0 :239_c0_0 :239_c3_0"/>
    <junction id=":239_15_0" type="internal" x="662.58" y="725.82" incLanes=":239_2_0 240_1" intLanes=":239_4_0 :239_5_0 :239_6_0 :239_7_0 :239_7_1 :239_11_0 :239_11_1 :239_13_0 :239_c0_0 :239_c1_0"/>
    <junction id=":239_16_0" type="internal" x="665.88" y="719.91" incLanes=":239_3_0" intLanes=":239_7_0 :239_7_1 :239_13_0 :239_c0_0 :239_c1_0"/>
    <junction id=":239_17_0" type="internal" x="660.00" y="718.56" incLanes=":239_5_0 -584_1" intLanes=":239_1_0 :239_2_0 :239_7_0 :239_7_1 :239_9_0 :239_10_0 :239_11_0 :239_11_1 :239_c1_0 :239_c2_0"/>
    <junction id=":239_18_0" type="internal" x="654.59" y="715.69" incLanes=":239_6_0" intLanes=":239_2_0 :239_11_0 :239_11_1 :239_c1_0 :239_c2_0"/>
    <junction id=":239_19_0" type="internal" x="653.23" y="723.55" incLanes=":239_9_0 -562_1" intLanes=":239_0_0 :239_1_0 :239_4_0 :239_5_0 :239_11_0 :239_11_1 :239_13_0 :239_c2_0 :239_c3_0"/>
    <junction id=":239_20_0" type="internal" x="653.23" y="727.56" incLanes=":239_10_0" intLanes=":239_1_0 :239_5_0 :239_c2_0 :239_c3_0"/>
    <junction id=":239_21_0" type="internal" x="657.07" y="727.83" incLanes=":239_13_0 -558_1" intLanes=":239_1_0 :239_2_0 :239_3_0 :239_4_0 :239_7_0 :239_7_1 :239_9_0 :239_c0_0 :239_c3_0"/>
    <junction id=":241_7_0" type="internal" x="545.66" y="842.53" incLanes=":241_1_0 -1031_1 -1031_2" intLanes=":241_3_0 :241_4_0 :241_5_0 :241_5_1 :241_c0_0 :241_c1_0"/>
    <junction id=":241_8_0" type="internal" x="547.53" y="835.74" incLanes=":241_2_0" intLanes=":241_5_0 :241_5_1 :241_c0_0 :241_c1_0"/>
    <junction id=":241_9_0" type="internal" x="538.44" y="841.36" incLanes=":241_3_0" intLanes=":241_0_0 :241_1_0 :241_5_0 :241_5_1 :241_c1_0 :241_c2_0"/>
    <junction id=":241_10_0" type="internal" x="538.98" y="831.92" incLanes=":241_4_0" intLanes=":241_1_0 :241_c1_0 :241_c2_0"/>
    <junction id=":26_6_0" type="internal" x="434.64" y="487.46" incLanes=":26_2_0" intLanes=":26_5_0 :26_c0_0 :26_c1_0"/>
    <junction id=":370_13_0" type="internal" x="341.09" y="409.10" incLanes=":370_0_0" intLanes=":370_5_0 :370_9_0 :370_c0_0 :370_c3_0"/>
    <junction id=":370_14_0" type="internal" x="343.46" y="406.47" incLanes=":370_3_0 -693_1" intLanes=":370_5_0 :370_6_0 :370_7_0 :370_8_0 :370_11_0 :370_12_0 :370_c0_0 :370_c1_0"/>
    <junction id=":370_15_0" type="internal" x="346.31" y="404.53" incLanes=":370_4_0" intLanes=":370_8_0 :370_12_0 :370_c0_0 :370_c1_0"/>
    <junction id=":370_16_0" type="internal" x="343.74" y="399.94" incLanes=":370_6_0 -691_1" intLanes=":370_1_0 :370_1_1 :370_3_0 :370_8_0 :370_9_0 :370_10_0 :370_11_0 :370_c1_0 :370_c2_0"/>
    <junction id=":370_17_0" type="internal" x="342.79" y="395.64" incLanes=":370_7_0" intLanes=":370_3_0 :370_11_0 :370_c1_0 :370_c2_0"/>
    <junction id=":370_18_0" type="internal" x="338.66" y="399.91" incLanes=":370_9_0 371_1" intLanes=":370_0_0 :370_1_0 :370_1_1 :370_5_0 :370_6_0 :370_11_0 :370_12_0 :370_c2_0 :370_c3_0"/>
    <junction id=":370_19_0" type="internal" x="333.42" y="404.41" incLanes=":370_10_0" intLanes=":370_1_0 :370_1_1 :370_6_0 :370_c2_0 :370_c3_0"/>
    <junction id=":370_20_0" type="internal" x="338.21" y="406.76" incLanes=":370_12_0 -715_1" intLanes=":370_1_0 :370_1_1 :370_3_0 :370_4_0 :370_5_0 :370_8_0 :370_9_0 :370_c0_0 :370_c3_0"/>
    <junction id=":380_7_0" type="internal" x="940.52" y="522.36" incLanes=":380_2_0 381_1" intLanes=":380_4_0 :380_5_0 :380_6_0 :380_c0_0 :380_c1_0"/>
    <junction id=":380_8_0" type="internal" x="950.30" y="516.19" incLanes=":380_5_0" intLanes=":380_2_0 :380_c1_0 :380_c2_0"/>
    <junction id=":410_3_0" type="internal" x="1016.75" y="349.62" incLanes=":410_1_0" intLanes=":410_c0_0"/>
    <junction id=":410_3_1" type="internal" x="1019.93" y="347.55" incLanes=":410_1_1" intLanes=":410_c0_0"/>
    <junction id=":442_15_0" type="internal" x="915.77" y="177.20" incLanes=":442_0_0" intLanes=":442_5_0 :442_5_1 :442_10_0 :442_c0_0 :442_c3_0"/>
    <junction id=":442_16_0" type="internal" x="920.80" y="172.25" incLanes=":442_3_0 -741_1" intLanes=":442_5_0 :442_5_1 :442_7_0 :442_8_0 :442_9_0 :442_12_0 :442_12_1 :442_14_0 :442_c0_0 :442_c1_0"/>
    <junction id=":442_17_0" type="internal" x="924.36" y="173.94" incLanes=":442_4_0" intLanes=":442_9_0 :442_14_0 :442_c0_0 :442_c1_0"/>
    <junction id=":442_18_0" type="internal" x="926.20" y="162.95" incLanes=":442_7_0 443_1" intLanes=":442_1_0 :442_1_1 :442_3_0 :442_9_0 :442_10_0 :442_11_0 :442_12_0 :442_12_1 :442_c1_0 :442_c2_0"/>
    <junction id=":442_19_0" type="internal" x="922.06" y="157.21" incLanes=":442_8_0" intLanes=":442_3_0 :442_12_0 :442_12_1 :442_c1_0 :442_c2_0"/>
    <junction id=":442_20_0" type="internal" x="916.48" y="159.30" incLanes=":442_10_0 -729_1 -729_2" intLanes=":442_0_0 :442_1_0 :442_1_1 :442_5_0 :442_5_1 :442_7_0 :442_12_0 :442_12_1 :442_14_0 :442_c2_0 :442_c3_0"/>
    <junction id=":442_21_0" type="internal" x="910.63" y="161.25" incLanes=":442_11_0" intLanes=":442_1_0 :442_1_1 :442_7_0 :442_c2_0 :442_c3_0"/>
    <junction id=":442_22_0" type="internal" x="913.21" y="170.59" incLanes=":442_14_0 -731_1" intLanes=":442_1_0 :442_1_1 :442_3_0 :442_4_0 :442_5_0 :442_5_1 :442_9_0 :442_10_0 :442_c0_0 :442_c3_0"/>
    <junction id=":557_7_0" type="internal" x="696.66" y="619.54" incLanes=":557_0_0" intLanes=":557_c0_0 :557_c2_0"/>
    <junction id=":557_8_0" type="internal" x="686.11" y="608.04" incLanes=":557_4_0 743_1 743_2" intLanes=":557_1_0 :557_1_1 :557_6_0 :557_c1_0 :557_c2_0"/>
    <junction id=":557_9_0" type="internal" x="685.11" y="614.96" incLanes=":557_5_0" intLanes=":557_1_0 :557_1_1 :557_c1_0 :557_c2_0"/>
    <junction id=":557_10_0" type="internal" x="704.76" y="606.18" incLanes=":557_6_0" intLanes=":557_1_0 :557_1_1 :557_3_0 :557_4_0 :557_c0_0 :557_c2_0"/>
    <junction id=":583_3_0" type="internal" x="646.90" y="827.23" incLanes=":583_2_0" intLanes=":583_c0_0"/>
    <junction id=":690_7_0" type="internal" x="303.68" y="485.52" incLanes=":690_2_0" intLanes=":690_6_0 :690_c0_0 :690_c1_0"/>
    <junction id=":690_8_0" type="internal" x="292.11" y="483.84" incLanes=":690_6_0 691_1" intLanes=":690_1_0 :690_2_0 :690_3_0 :690_c0_0 :690_c2_0"/>
    <junction id=":692_15_0" type="internal" x="253.98" y="331.55" incLanes=":692_0_0" intLanes=":692_5_0 :692_5_1 :692_11_0 :692_c0_0 :692_c3_0"/>
    <junction id=":692_16_0" type="internal" x="264.23" y="331.51" incLanes=":692_3_0 -810_1" intLanes=":692_5_0 :692_5_1 :692_7_0 :692_8_0 :692_9_0 :692_9_1 :692_13_0 :692_14_0 :692_c0_0 :692_c1_0"/>
    <junction id=":692_17_0" type="internal" x="269.46" y="326.96" incLanes=":692_4_0" intLanes=":692_9_0 :692_9_1 :692_14_0 :692_c0_0 :692_c1_0"/>
    <junction id=":692_18_0" type="internal" x="264.82" y="322.06" incLanes=":692_7_0 -784_1" intLanes=":692_1_0 :692_1_1 :692_3_0 :692_9_0 :692_9_1 :692_11_0 :692_12_0 :692_13_0 :692_c1_0 :692_c2_0"/>
    <junction id=":692_19_0" type="internal" x="266.24" y="318.22" incLanes=":692_8_0" intLanes=":692_3_0 :692_13_0 :692_c1_0 :692_c2_0"/>
    <junction id=":692_20_0" type="internal" x="257.99" y="318.97" incLanes=":692_11_0 693_1 693_2" intLanes=":692_0_0 :692_1_0 :692_1_1 :692_5_0 :692_5_1 :692_7_0 :692_13_0 :692_14_0 :692_c2_0 :692_c3_0"/>
    <junction id=":692_21_0" type="internal" x="251.78" y="321.08" incLanes=":692_12_0" intLanes=":692_1_0 :692_1_1 :692_7_0 :692_c2_0 :692_c3_0"/>
    <junction id=":692_22_0" type="internal" x="252.34" y="325.13" incLanes=":692_14_0 -786_1 -786_2" intLanes=":692_1_0 :692_1_1 :692_3_0 :692_4_0 :692_5_0 :692_5_1 :692_9_0 :692_9_1 :692_11_0 :692_c0_0 :692_c3_0"/>
    <junction id=":783_12_0" type="internal" x="126.22" y="362.92" incLanes=":783_0_0" intLanes=":783_4_0 :783_8_0 :783_c0_0 :783_c3_0"/>
    <junction id=":783_13_0" type="internal" x="136.24" y="366.53" incLanes=":783_2_0 -1142_1" intLanes=":783_4_0 :783_5_0 :783_6_0 :783_7_0 :783_10_0 :783_11_0 :783_c0_0 :783_c1_0"/>
    <junction id=":783_14_0" type="internal" x="140.56" y="367.08" incLanes=":783_3_0" intLanes=":783_7_0 :783_11_0 :783_c0_0 :783_c1_0"/>
    <junction id=":783_15_0" type="internal" x="139.08" y="360.93" incLanes=":783_5_0 -1148_1" intLanes=":783_1_0 :783_2_0 :783_7_0 :783_8_0 :783_9_0 :783_10_0 :783_c1_0 :783_c2_0"/>
    <junction id=":783_16_0" type="internal" x="139.00" y="355.83" incLanes=":783_6_0" intLanes=":783_2_0 :783_10_0 :783_c1_0 :783_c2_0"/>
    <junction id=":783_17_0" type="internal" x="132.47" y="353.68" incLanes=":783_8_0 -1162_1" intLanes=":783_0_0 :783_1_0 :783_4_0 :783_5_0 :783_10_0 :783_11_0 :783_c2_0 :783_c3_0"/>
    <junction id=":783_18_0" type="internal" x="128.59" y="353.36" incLanes=":783_9_0" intLanes=":783_1_0 :783_5_0 :783_c2_0 :783_c3_0"/>
    <junction id=":783_19_0" type="internal" x="130.35" y="361.09" incLanes=":783_11_0 784_1" intLanes=":783_1_0 :783_2_0 :783_3_0 :783_4_0 :783_7_0 :783_8_0 :783_c0_0 :783_c3_0"/>
    <junction id=":785_7_0" type="internal" x="383.88" y="261.99" incLanes=":785_2_0 786_1" intLanes=":785_4_0 :785_5_0 :785_6_0 :785_c0_0 :785_c1_0"/>
    <junction id=":785_8_0" type="internal" x="375.84" y="260.28" incLanes=":785_5_0" intLanes=":785_2_0 :785_c1_0 :785_c2_0"/>
    <junction id=":809_7_0" type="internal" x="230.55" y="207.01" incLanes=":809_2_0 -1565_1" intLanes=":809_4_0 :809_5_0 :809_6_0 :809_c0_0 :809_c1_0"/>
    <junction id=":809_8_0" type="internal" x="232.96" y="201.14" incLanes=":809_5_0" intLanes=":809_2_0 :809_c1_0 :809_c2_0"/>
    <junction id=":82_6_0" type="internal" x="481.62" y="561.54" incLanes=":82_1_0 85_1" intLanes=":82_3_0 :82_4_0 :82_5_0 :82_c0_0 :82_c1_0"/>
    <junction id=":82_7_0" type="internal" x="484.67" y="554.08" incLanes=":82_4_0" intLanes=":82_1_0 :82_c1_0 :82_c2_0"/>
    <junction id=":89_8_0" type="internal" x="505.23" y="638.32" incLanes=":89_2_0 90_1 90_2" intLanes=":89_4_0 :89_5_0 :89_6_0 :89_6_1 :89_c0_0 :89_c1_0"/>
    <junction id=":89_9_0" type="internal" x="510.35" y="628.96" incLanes=":89_5_0" intLanes=":89_2_0 :89_c1_0 :89_c2_0"/>

    <connection from="-1031" to="-242" fromLane="1" toLane="1" via=":241_4_0" tl="241" linkIndex="4" dir="r" state="o"/>
    <connection from="-1031" to="-768" fromLane="1" toLane="1" via=":241_5_0" tl="241" linkIndex="5" dir="s" state="o"/>
    <connection from="-1031" to="-768" fromLane="2" toLane="2" via=":241_5_1" tl="241" linkIndex="6" dir="s" state="o"/>
    <connection from="-11" to="27" fromLane="1" toLane="1" via=":1_0_0" tl="1" linkIndex="0" dir="r" state="o"/>
    <connection from="-11" to="7" fromLane="1" toLane="1" via=":1_1_0" tl="1" linkIndex="1" dir="s" state="o"/>
    <connection from="-11" to="7" fromLane="2" toLane="2" via=":1_1_1" tl="1" linkIndex="2" dir="s" state="o"/>
    <connection from="-11" to="3" fromLane="2" toLane="1" via=":1_3_0" tl="1" linkIndex="3" dir="l" state="o"/>
    <connection from="-1142" to="-784" fromLane="1" toLane="1" via=":783_6_0" tl="783" linkIndex="6" dir="r" state="o"/>
    <connection from="-1142" to="1162" fromLane="1" toLane="1" via=":783_7_0" tl="783" linkIndex="7" dir="s" state="o"/>
    <connection from="-1142" to="1148" fromLane="2" toLane="1" via=":783_8_0" tl="783" linkIndex="8" dir="l" state="o"/>
    <connection from="-1148" to="1142" fromLane="1" toLane="1" via=":783_9_0" tl="783" linkIndex="9" dir="r" state="o"/>
    <connection from="-1148" to="-784" fromLane="1" toLane="1" via=":783_10_0" tl="783" linkIndex="10" dir="s" state="o"/>
    <connection from="-1148" to="1162" fromLane="2" toLane="1" via=":783_11_0" tl="783" linkIndex="11" dir="l" state="o"/>
    <connection from="-1162" to="1148" fromLane="1" toLane="1" via=":783_0_0" tl="783" linkIndex="0" dir="r" state="o"/>
    <connection from="-1162" to="1142" fromLane="1" toLane="1" via=":783_1_0" tl="783" linkIndex="1" dir="s" state="o"/>
    <connection from="-1162" to="-784" fromLane="1" toLane="1" via=":783_2_0" tl="783" linkIndex="2" dir="l" state="o"/>
    <connection from="-1166" to="-786" fromLane="1" toLane="1" via=":785_0_0" dir="s" state="M"/>
    <connection from="-1166" to="-786" fromLane="2" toLane="2" via=":785_0_1" dir="s" state="M"/>
    <connection from="-1166" to="1220" fromLane="2" toLane="1" via=":785_2_0" dir="l" state="m"/>
    <connection from="-1220" to="1166" fromLane="1" toLane="1" via=":785_3_0" dir="r" state="s"/>
    <connection from="-1220" to="-786" fromLane="1" toLane="2" via=":785_4_0" dir="l" state="s"/>
    <connection from="-1443" to="-780" fromLane="1" toLane="1" via=":779_1_0" dir="r" state="s"/>
    <connection from="-1443" to="-780" fromLane="1" toLane="2" via=":779_1_1" dir="r" state="s"/>
    <connection from="-1454" to="-1162" fromLane="1" toLane="1" via=":1161_4_0" dir="r" state="m"/>
    <connection from="-1454" to="-1443" fromLane="2" toLane="1" via=":1161_5_0" dir="l" state="m"/>
    <connection from="-1557" to="1559" fromLane="1" toLane="1" via=":1219_4_0" dir="r" state="s"/>
    <connection from="-1557" to="-1220" fromLane="1" toLane="1" via=":1219_5_0" dir="l" state="s"/>
    <connection from="-1559" to="-1220" fromLane="1" toLane="1" via=":1219_2_0" dir="r" state="m"/>
    <connection from="-1559" to="1557" fromLane="2" toLane="1" via=":1219_3_0" dir="l" state="m"/>
    <connection from="-1565" to="-1557" fromLane="1" toLane="1" via=":809_5_0" dir="r" state="m"/>
    <connection from="-1565" to="-810" fromLane="1" toLane="1" via=":809_6_0" dir="s" state="M"/>
    <connection from="-1589" to="1679" fromLane="1" toLane="1" via=":1453_0_0" tl="1453" linkIndex="0" dir="r" state="o"/>
    <connection from="-1589" to="1595" fromLane="1" toLane="1" via=":1453_1_0" tl="1453" linkIndex="1" dir="s" state="o"/>
    <connection from="-1589" to="-1454" fromLane="1" toLane="2" via=":1453_2_0" tl="1453" linkIndex="2" dir="l" state="o"/>
    <connection from="-1595" to="-1454" fromLane="1" toLane="1" via=":1453_7_0" tl="1453" linkIndex="7" dir="r" state="o"/>
    <connection from="-1595" to="1589" fromLane="1" toLane="1" via=":1453_8_0" tl="1453" linkIndex="8" dir="s" state="o"/>
    <connection from="-1595" to="1589" fromLane="1" toLane="2" via=":1453_8_1" tl="1453" linkIndex="9" dir="s" state="o"/>
    <connection from="-1595" to="1679" fromLane="1" toLane="2" via=":1453_10_0" tl="1453" linkIndex="10" dir="l" state="o"/>
    <connection from="-1679" to="1595" fromLane="1" toLane="1" via=":1453_11_0" tl="1453" linkIndex="11" dir="r" state="o"/>
    <connection from="-1679" to="-1454" fromLane="1" toLane="1" via=":1453_12_0" tl="1453" linkIndex="12" dir="s" state="o"/>
    <connection from="-1679" to="-1454" fromLane="1" toLane="2" via=":1453_12_1" tl="1453" linkIndex="13" dir="s" state="o"/>
    <connection from="-1679" to="1589" fromLane="1" toLane="2" via=":1453_14_0" tl="1453" linkIndex="14" dir="l" state="o"/>
    <connection from="-1687" to="-1166" fromLane="1" toLane="1" via=":1165_0_0" dir="r" state="M"/>
    <connection from="-1687" to="-1166" fromLane="2" toLane="2" via=":1165_0_1" dir="r" state="M"/>
    <connection from="-1696" to="1698" fromLane="1" toLane="1" via=":1558_2_0" dir="s" state="M"/>
    <connection from="-1696" to="1698" fromLane="2" toLane="2" via=":1558_2_1" dir="s" state="M"/>
    <connection from="-1696" to="-1559" fromLane="2" toLane="2" via=":1558_4_0" dir="l" state="m"/>
    <connection from="-1698" to="-1559" fromLane="1" toLane="1" via=":1558_0_0" dir="r" state="m"/>
    <connection from="-1698" to="1696" fromLane="1" toLane="2" via=":1558_1_0" dir="s" state="M"/>
    <connection from="-176" to="-3" fromLane="1" toLane="1" via=":2_0_0" dir="r" state="M"/>
    <connection from="-176" to="-3" fromLane="2" toLane="2" via=":2_0_1" dir="r" state="M"/>
    <connection from="-183" to="187" fromLane="1" toLane="1" via=":175_3_0" dir="r" state="s"/>
    <connection from="-183" to="-176" fromLane="1" toLane="2" via=":175_4_0" dir="l" state="s"/>
    <connection from="-187" to="-176" fromLane="1" toLane="1" via=":175_0_0" dir="s" state="M"/>
    <connection from="-187" to="-176" fromLane="1" toLane="2" via=":175_0_1" dir="s" state="M"/>
    <connection from="-187" to="183" fromLane="1" toLane="1" via=":175_2_0" dir="l" state="m"/>
    <connection from="-199" to="211" fromLane="1" toLane="1" via=":186_3_0" tl="186" linkIndex="3" dir="r" state="o"/>
    <connection from="-199" to="201" fromLane="1" toLane="1" via=":186_4_0" tl="186" linkIndex="4" dir="s" state="o"/>
    <connection from="-199" to="-187" fromLane="1" toLane="1" via=":186_5_0" tl="186" linkIndex="5" dir="l" state="o"/>
    <connection from="-201" to="-187" fromLane="1" toLane="1" via=":186_9_0" tl="186" linkIndex="9" dir="r" state="o"/>
    <connection from="-201" to="199" fromLane="1" toLane="1" via=":186_10_0" tl="186" linkIndex="10" dir="s" state="o"/>
    <connection from="-201" to="211" fromLane="2" toLane="1" via=":186_11_0" tl="186" linkIndex="11" dir="l" state="o"/>
    <connection from="-211" to="201" fromLane="1" toLane="1" via=":186_0_0" tl="186" linkIndex="0" dir="r" state="o"/>
    <connection from="-211" to="-187" fromLane="1" toLane="1" via=":186_1_0" tl="186" linkIndex="1" dir="s" state="o"/>
    <connection from="-211" to="199" fromLane="1" toLane="1" via=":186_2_0" tl="186" linkIndex="2" dir="l" state="o"/>
    <connection from="-217" to="-183" fromLane="1" toLane="1" via=":182_0_0" tl="182" linkIndex="0" dir="r" state="o"/>
    <connection from="-217" to="372" fromLane="2" toLane="1" via=":182_1_0" tl="182" linkIndex="1" dir="l" state="o"/>
    <connection from="-220" to="-199" fromLane="1" toLane="1" via=":198_0_0" dir="s" state="s"/>
    <connection from="-220" to="-217" fromLane="1" toLane="2" via=":198_1_0" dir="l" state="s"/>
    <connection from="-226" to="-90" fromLane="1" toLane="1" via=":89_0_0" dir="s" state="M"/>
    <connection from="-226" to="-90" fromLane="1" toLane="2" via=":89_0_1" dir="s" state="M"/>
    <connection from="-226" to="775" fromLane="1" toLane="1" via=":89_2_0" dir="l" state="m"/>
    <connection from="-232" to="-220" fromLane="1" toLane="1" via=":219_0_0" dir="r" state="m"/>
    <connection from="-232" to="234" fromLane="1" toLane="1" via=":219_1_0" dir="s" state="M"/>
    <connection from="-234" to="232" fromLane="1" toLane="1" via=":219_2_0" dir="s" state="M"/>
    <connection from="-234" to="232" fromLane="1" toLane="2" via=":219_2_1" dir="s" state="M"/>
    <connection from="-234" to="-220" fromLane="1" toLane="1" via=":219_4_0" dir="l" state="m"/>
    <connection from="-240" to="242" fromLane="1" toLane="1" via=":225_0_0" tl="225" linkIndex="0" dir="r" state="o"/>
    <connection from="-240" to="264" fromLane="1" toLane="1" via=":225_1_0" tl="225" linkIndex="1" dir="s" state="o"/>
    <connection from="-240" to="-226" fromLane="1" toLane="1" via=":225_2_0" tl="225" linkIndex="2" dir="l" state="o"/>
    <connection from="-242" to="264" fromLane="1" toLane="1" via=":225_10_0" tl="225" linkIndex="10" dir="r" state="o"/>
    <connection from="-242" to="-226" fromLane="1" toLane="1" via=":225_11_0" tl="225" linkIndex="11" dir="R" state="o"/>
    <connection from="-242" to="240" fromLane="1" toLane="1" via=":225_12_0" tl="225" linkIndex="12" dir="l" state="o"/>
    <connection from="-264" to="-226" fromLane="1" toLane="1" via=":225_7_0" tl="225" linkIndex="7" dir="r" state="o"/>
    <connection from="-264" to="240" fromLane="1" toLane="1" via=":225_8_0" tl="225" linkIndex="8" dir="s" state="o"/>
    <connection from="-264" to="242" fromLane="1" toLane="2" via=":225_9_0" tl="225" linkIndex="9" dir="l" state="o"/>
    <connection from="-27" to="7" fromLane="1" toLane="1" via=":1_11_0" tl="1" linkIndex="11" dir="r" state="o"/>
    <connection from="-27" to="3" fromLane="1" toLane="1" via=":1_12_0" tl="1" linkIndex="12" dir="s" state="o"/>
    <connection from="-27" to="11" fromLane="2" toLane="1" via=":1_13_0" tl="1" linkIndex="13" dir="l" state="o"/>
    <connection from="-3" to="11" fromLane="1" toLane="1" via=":1_4_0" tl="1" linkIndex="4" dir="r" state="o"/>
    <connection from="-3" to="27" fromLane="1" toLane="1" via=":1_5_0" tl="1" linkIndex="5" dir="s" state="o"/>
    <connection from="-3" to="27" fromLane="2" toLane="2" via=":1_5_1" tl="1" linkIndex="6" dir="s" state="o"/>
    <connection from="-3" to="7" fromLane="2" toLane="2" via=":1_7_0" tl="1" linkIndex="7" dir="l" state="o"/>
    <connection from="-371" to="-27" fromLane="1" toLane="1" via=":26_4_0" dir="r" state="s"/>
    <connection from="-371" to="85" fromLane="1" toLane="1" via=":26_5_0" dir="s" state="s"/>
    <connection from="-372" to="217" fromLane="1" toLane="1" via=":182_2_0" tl="182" linkIndex="2" dir="r" state="o"/>
    <connection from="-372" to="-183" fromLane="2" toLane="1" via=":182_3_0" tl="182" linkIndex="3" dir="s" state="o"/>
    <connection from="-381" to="-232" fromLane="1" toLane="1" via=":231_9_0" tl="231" linkIndex="9" dir="r" state="o"/>
    <connection from="-381" to="411" fromLane="1" toLane="1" via=":231_10_0" tl="231" linkIndex="10" dir="s" state="o"/>
    <connection from="-381" to="411" fromLane="2" toLane="2" via=":231_10_1" tl="231" linkIndex="11" dir="s" state="o"/>
    <connection from="-381" to="387" fromLane="2" toLane="1" via=":231_12_0" tl="231" linkIndex="12" dir="l" state="o"/>
    <connection from="-387" to="381" fromLane="1" toLane="1" via=":231_0_0" tl="231" linkIndex="0" dir="r" state="o"/>
    <connection from="-387" to="-232" fromLane="1" toLane="1" via=":231_1_0" tl="231" linkIndex="1" dir="L" state="o"/>
    <connection from="-387" to="411" fromLane="1" toLane="2" via=":231_2_0" tl="231" linkIndex="2" dir="l" state="o"/>
    <connection from="-411" to="387" fromLane="1" toLane="1" via=":231_3_0" tl="231" linkIndex="3" dir="r" state="o"/>
    <connection from="-411" to="381" fromLane="1" toLane="1" via=":231_4_0" tl="231" linkIndex="4" dir="s" state="o"/>
    <connection from="-411" to="-232" fromLane="1" toLane="1" via=":231_5_0" tl="231" linkIndex="5" dir="l" state="o"/>
    <connection from="-421" to="443" fromLane="1" toLane="1" via=":233_8_0" tl="233" linkIndex="8" dir="r" state="o"/>
    <connection from="-421" to="-234" fromLane="1" toLane="1" via=":233_9_0" tl="233" linkIndex="9" dir="s" state="o"/>
    <connection from="-421" to="-372" fromLane="2" toLane="2" via=":233_10_0" tl="233" linkIndex="10" dir="l" state="o"/>
    <connection from="-443" to="-234" fromLane="1" toLane="1" via=":233_4_0" tl="233" linkIndex="4" dir="r" state="o"/>
    <connection from="-443" to="-372" fromLane="1" toLane="1" via=":233_5_0" tl="233" linkIndex="5" dir="s" state="o"/>
    <connection from="-443" to="-372" fromLane="2" toLane="2" via=":233_5_1" tl="233" linkIndex="6" dir="s" state="o"/>
    <connection from="-443" to="421" fromLane="2" toLane="2" via=":233_7_0" tl="233" linkIndex="7" dir="l" state="o"/>
    <connection from="-558" to="562" fromLane="1" toLane="1" via=":239_3_0" tl="239" linkIndex="3" dir="r" state="o"/>
    <connection from="-558" to="584" fromLane="1" toLane="1" via=":239_4_0" tl="239" linkIndex="4" dir="s" state="o"/>
    <connection from="-558" to="-240" fromLane="2" toLane="1" via=":239_5_0" tl="239" linkIndex="5" dir="l" state="o"/>
    <connection from="-562" to="584" fromLane="1" toLane="1" via=":239_0_0" tl="239" linkIndex="0" dir="r" state="o"/>
    <connection from="-562" to="-240" fromLane="1" toLane="1" via=":239_1_0" tl="239" linkIndex="1" dir="s" state="o"/>
    <connection from="-562" to="558" fromLane="2" toLane="2" via=":239_2_0" tl="239" linkIndex="2" dir="l" state="o"/>
    <connection from="-584" to="-240" fromLane="1" toLane="1" via=":239_10_0" tl="239" linkIndex="10" dir="r" state="o"/>
    <connection from="-584" to="558" fromLane="1" toLane="1" via=":239_11_0" tl="239" linkIndex="11" dir="s" state="o"/>
    <connection from="-584" to="558" fromLane="1" toLane="2" via=":239_11_1" tl="239" linkIndex="12" dir="s" state="o"/>
    <connection from="-584" to="562" fromLane="1" toLane="2" via=":239_13_0" tl="239" linkIndex="13" dir="l" state="o"/>
    <connection from="-691" to="693" fromLane="1" toLane="1" via=":370_10_0" tl="370" linkIndex="10" dir="r" state="o"/>
    <connection from="-691" to="715" fromLane="1" toLane="1" via=":370_11_0" tl="370" linkIndex="11" dir="s" state="o"/>
    <connection from="-691" to="-371" fromLane="2" toLane="1" via=":370_12_0" tl="370" linkIndex="12" dir="l" state="o"/>
    <connection from="-693" to="715" fromLane="1" toLane="1" via=":370_7_0" tl="370" linkIndex="7" dir="r" state="o"/>
    <connection from="-693" to="-371" fromLane="1" toLane="1" via=":370_8_0" tl="370" linkIndex="8" dir="s" state="o"/>
    <connection from="-693" to="691" fromLane="2" toLane="1" via=":370_9_0" tl="370" linkIndex="9" dir="l" state="o"/>
    <connection from="-7" to="3" fromLane="1" toLane="1" via=":1_8_0" tl="1" linkIndex="8" dir="r" state="o"/>
    <connection from="-7" to="11" fromLane="1" toLane="1" via=":1_9_0" tl="1" linkIndex="9" dir="s" state="o"/>
    <connection from="-7" to="27" fromLane="2" toLane="2" via=":1_10_0" tl="1" linkIndex="10" dir="l" state="o"/>
    <connection from="-715" to="-371" fromLane="1" toLane="1" via=":370_4_0" tl="370" linkIndex="4" dir="r" state="o"/>
    <connection from="-715" to="691" fromLane="1" toLane="1" via=":370_5_0" tl="370" linkIndex="5" dir="s" state="o"/>
    <connection from="-715" to="693" fromLane="1" toLane="2" via=":370_6_0" tl="370" linkIndex="6" dir="l" state="o"/>
    <connection from="-720" to="-381" fromLane="1" toLane="1" via=":380_0_0" dir="s" state="M"/>
    <connection from="-720" to="-381" fromLane="1" toLane="2" via=":380_0_1" dir="s" state="M"/>
    <connection from="-720" to="724" fromLane="1" toLane="1" via=":380_2_0" dir="l" state="m"/>
    <connection from="-724" to="720" fromLane="1" toLane="1" via=":380_3_0" dir="r" state="s"/>
    <connection from="-724" to="-381" fromLane="1" toLane="2" via=":380_4_0" dir="l" state="s"/>
    <connection from="-729" to="-443" fromLane="1" toLane="1" via=":442_0_0" tl="442" linkIndex="0" dir="r" state="o"/>
    <connection from="-729" to="741" fromLane="1" toLane="1" via=":442_1_0" tl="442" linkIndex="1" dir="s" state="o"/>
    <connection from="-729" to="741" fromLane="2" toLane="2" via=":442_1_1" tl="442" linkIndex="2" dir="s" state="o"/>
    <connection from="-729" to="731" fromLane="2" toLane="2" via=":442_3_0" tl="442" linkIndex="3" dir="l" state="o"/>
    <connection from="-731" to="729" fromLane="1" toLane="1" via=":442_4_0" tl="442" linkIndex="4" dir="r" state="o"/>
    <connection from="-731" to="-443" fromLane="1" toLane="1" via=":442_5_0" tl="442" linkIndex="5" dir="s" state="o"/>
    <connection from="-731" to="-443" fromLane="1" toLane="2" via=":442_5_1" tl="442" linkIndex="6" dir="s" state="o"/>
    <connection from="-731" to="741" fromLane="1" toLane="2" via=":442_7_0" tl="442" linkIndex="7" dir="l" state="o"/>
    <connection from="-741" to="731" fromLane="1" toLane="1" via=":442_8_0" tl="442" linkIndex="8" dir="r" state="o"/>
    <connection from="-741" to="729" fromLane="1" toLane="1" via=":442_9_0" tl="442" linkIndex="9" dir="s" state="o"/>
    <connection from="-741" to="-443" fromLane="2" toLane="2" via=":442_10_0" tl="442" linkIndex="10" dir="l" state="o"/>
    <connection from="-743" to="-211" fromLane="1" toLane="1" via=":210_5_0" dir="r" state="m"/>
    <connection from="-743" to="745" fromLane="1" toLane="1" via=":210_6_0" dir="s" state="M"/>
    <connection from="-745" to="743" fromLane="1" toLane="1" via=":210_0_0" dir="s" state="M"/>
    <connection from="-745" to="743" fromLane="2" toLane="2" via=":210_0_1" dir="s" state="M"/>
    <connection from="-745" to="-211" fromLane="2" toLane="1" via=":210_2_0" dir="l" state="m"/>
    <connection from="-747" to="-7" fromLane="1" toLane="1" via=":6_1_0" dir="l" state="s"/>
    <connection from="-747" to="-7" fromLane="1" toLane="2" via=":6_1_1" dir="l" state="s"/>
    <connection from="-766" to="-743" fromLane="1" toLane="1" via=":557_3_0" tl="557" linkIndex="3" dir="s" state="o"/>
    <connection from="-766" to="-558" fromLane="2" toLane="2" via=":557_4_0" tl="557" linkIndex="4" dir="l" state="o"/>
    <connection from="-768" to="-584" fromLane="1" toLane="1" via=":583_2_0" dir="r" state="m"/>
    <connection from="-775" to="226" fromLane="1" toLane="1" via=":89_3_0" dir="r" state="s"/>
    <connection from="-775" to="-90" fromLane="1" toLane="2" via=":89_4_0" dir="l" state="s"/>
    <connection from="-776" to="83" fromLane="1" toLane="1" via=":10_0_0" dir="r" state="m"/>
    <connection from="-776" to="-11" fromLane="1" toLane="1" via=":10_1_0" dir="s" state="M"/>
    <connection from="-776" to="-11" fromLane="2" toLane="2" via=":10_1_1" dir="s" state="M"/>
    <connection from="-778" to="780" fromLane="1" toLane="1" via=":690_0_0" dir="r" state="s"/>
    <connection from="-778" to="-691" fromLane="1" toLane="2" via=":690_1_0" dir="l" state="s"/>
    <connection from="-780" to="-691" fromLane="1" toLane="1" via=":690_4_0" dir="s" state="M"/>
    <connection from="-780" to="-691" fromLane="2" toLane="2" via=":690_4_1" dir="s" state="M"/>
    <connection from="-780" to="778" fromLane="2" toLane="1" via=":690_6_0" dir="l" state="m"/>
    <connection from="-784" to="810" fromLane="1" toLane="1" via=":692_12_0" tl="692" linkIndex="12" dir="r" state="o"/>
    <connection from="-784" to="786" fromLane="1" toLane="1" via=":692_13_0" tl="692" linkIndex="13" dir="s" state="o"/>
    <connection from="-784" to="-693" fromLane="1" toLane="2" via=":692_14_0" tl="692" linkIndex="14" dir="l" state="o"/>
    <connection from="-786" to="-693" fromLane="1" toLane="1" via=":692_4_0" tl="692" linkIndex="4" dir="r" state="o"/>
    <connection from="-786" to="784" fromLane="1" toLane="1" via=":692_5_0" tl="692" linkIndex="5" dir="s" state="o"/>
    <connection from="-786" to="784" fromLane="2" toLane="2" via=":692_5_1" tl="692" linkIndex="6" dir="s" state="o"/>
    <connection from="-786" to="810" fromLane="2" toLane="2" via=":692_7_0" tl="692" linkIndex="7" dir="l" state="o"/>
    <connection from="-810" to="786" fromLane="1" toLane="1" via=":692_8_0" tl="692" linkIndex="8" dir="r" state="o"/>
    <connection from="-810" to="-693" fromLane="1" toLane="1" via=":692_9_0" tl="692" linkIndex="9" dir="s" state="o"/>
    <connection from="-810" to="-693" fromLane="1" toLane="2" via=":692_9_1" tl="692" linkIndex="10" dir="s" state="o"/>
    <connection from="-810" to="784" fromLane="1" toLane="2" via=":692_11_0" tl="692" linkIndex="11" dir="l" state="o"/>
    <connection from="-83" to="-11" fromLane="1" toLane="1" via=":10_5_0" dir="r" state="s"/>
    <connection from="-83" to="776" fromLane="1" toLane="1" via=":10_6_0" dir="l" state="s"/>
    <connection from="-85" to="371" fromLane="1" toLane="1" via=":26_0_0" dir="s" state="s"/>
    <connection from="-85" to="-27" fromLane="1" toLane="2" via=":26_1_0" dir="l" state="s"/>
    <connection from="-90" to="-85" fromLane="1" toLane="1" via=":82_0_0" dir="s" state="M"/>
    <connection from="-90" to="-83" fromLane="2" toLane="1" via=":82_1_0" dir="l" state="m"/>
    <connection from="-917" to="-411" fromLane="1" toLane="1" via=":410_0_0" dir="l" state="M"/>
    <connection from="11" to="776" fromLane="1" toLane="1" via=":10_3_0" dir="s" state="M"/>
    <connection from="11" to="83" fromLane="1" toLane="1" via=":10_4_0" dir="l" state="m"/>
    <connection from="1162" to="-1443" fromLane="1" toLane="1" via=":1161_2_0" dir="s" state="s"/>
    <connection from="1162" to="1454" fromLane="1" toLane="2" via=":1161_3_0" dir="l" state="s"/>
    <connection from="1166" to="1687" fromLane="1" toLane="1" via=":1165_2_0" dir="l" state="s"/>
    <connection from="1220" to="1557" fromLane="1" toLane="1" via=":1219_0_0" dir="r" state="s"/>
    <connection from="1220" to="1559" fromLane="1" toLane="1" via=":1219_1_0" dir="l" state="s"/>
    <connection from="1443" to="1454" fromLane="1" toLane="1" via=":1161_0_0" dir="r" state="s"/>
    <connection from="1443" to="-1162" fromLane="1" toLane="1" via=":1161_1_0" dir="s" state="s"/>
    <connection from="1454" to="1589" fromLane="1" toLane="1" via=":1453_3_0" tl="1453" linkIndex="3" dir="r" state="o"/>
    <connection from="1454" to="1679" fromLane="1" toLane="1" via=":1453_4_0" tl="1453" linkIndex="4" dir="s" state="o"/>
    <connection from="1454" to="1679" fromLane="2" toLane="2" via=":1453_4_1" tl="1453" linkIndex="5" dir="s" state="o"/>
    <connection from="1454" to="1595" fromLane="2" toLane="1" via=":1453_6_0" tl="1453" linkIndex="6" dir="l" state="o"/>
    <connection from="1557" to="-810" fromLane="1" toLane="1" via=":809_3_0" dir="r" state="s"/>
    <connection from="1557" to="1565" fromLane="1" toLane="2" via=":809_4_0" dir="l" state="s"/>
    <connection from="1559" to="1696" fromLane="1" toLane="1" via=":1558_5_0" dir="r" state="s"/>
    <connection from="1559" to="1698" fromLane="1" toLane="2" via=":1558_6_0" dir="l" state="s"/>
    <connection from="176" to="183" fromLane="1" toLane="1" via=":175_5_0" dir="r" state="m"/>
    <connection from="176" to="187" fromLane="1" toLane="1" via=":175_6_0" dir="s" state="M"/>
    <connection from="176" to="187" fromLane="2" toLane="2" via=":175_6_1" dir="s" state="M"/>
    <connection from="183" to="372" fromLane="1" toLane="1" via=":182_4_0" tl="182" linkIndex="4" dir="s" state="o"/>
    <connection from="183" to="217" fromLane="1" toLane="2" via=":182_5_0" tl="182" linkIndex="5" dir="l" state="o"/>
    <connection from="187" to="199" fromLane="1" toLane="1" via=":186_6_0" tl="186" linkIndex="6" dir="r" state="o"/>
    <connection from="187" to="211" fromLane="1" toLane="1" via=":186_7_0" tl="186" linkIndex="7" dir="s" state="o"/>
    <connection from="187" to="201" fromLane="2" toLane="1" via=":186_8_0" tl="186" linkIndex="8" dir="l" state="o"/>
    <connection from="199" to="-217" fromLane="1" toLane="1" via=":198_4_0" dir="r" state="s"/>
    <connection from="199" to="220" fromLane="1" toLane="1" via=":198_5_0" dir="s" state="s"/>
    <connection from="211" to="745" fromLane="1" toLane="1" via=":210_3_0" dir="r" state="s"/>
    <connection from="211" to="743" fromLane="1" toLane="2" via=":210_4_0" dir="l" state="s"/>
    <connection from="217" to="220" fromLane="1" toLane="1" via=":198_2_0" dir="r" state="m"/>
    <connection from="217" to="-199" fromLane="2" toLane="1" via=":198_3_0" dir="l" state="m"/>
    <connection from="220" to="234" fromLane="1" toLane="1" via=":219_5_0" dir="r" state="s"/>
    <connection from="220" to="232" fromLane="1" toLane="2" via=":219_6_0" dir="l" state="s"/>
    <connection from="226" to="240" fromLane="1" toLane="1" via=":225_3_0" tl="225" linkIndex="3" dir="r" state="o"/>
    <connection from="226" to="242" fromLane="1" toLane="1" via=":225_4_0" tl="225" linkIndex="4" dir="L" state="o"/>
    <connection from="226" to="242" fromLane="2" toLane="2" via=":225_4_1" tl="225" linkIndex="5" dir="L" state="o"/>
    <connection from="226" to="264" fromLane="2" toLane="1" via=":225_6_0" tl="225" linkIndex="6" dir="l" state="o"/>
    <connection from="232" to="411" fromLane="1" toLane="1" via=":231_6_0" tl="231" linkIndex="6" dir="r" state="o"/>
    <connection from="232" to="387" fromLane="1" toLane="1" via=":231_7_0" tl="231" linkIndex="7" dir="R" state="o"/>
    <connection from="232" to="381" fromLane="2" toLane="1" via=":231_8_0" tl="231" linkIndex="8" dir="l" state="o"/>
    <connection from="234" to="-372" fromLane="1" toLane="1" via=":233_0_0" tl="233" linkIndex="0" dir="r" state="o"/>
    <connection from="234" to="421" fromLane="1" toLane="1" via=":233_1_0" tl="233" linkIndex="1" dir="s" state="o"/>
    <connection from="234" to="421" fromLane="1" toLane="2" via=":233_1_1" tl="233" linkIndex="2" dir="s" state="o"/>
    <connection from="234" to="443" fromLane="1" toLane="1" via=":233_3_0" tl="233" linkIndex="3" dir="l" state="o"/>
    <connection from="240" to="558" fromLane="1" toLane="1" via=":239_6_0" tl="239" linkIndex="6" dir="r" state="o"/>
    <connection from="240" to="562" fromLane="1" toLane="1" via=":239_7_0" tl="239" linkIndex="7" dir="s" state="o"/>
    <connection from="240" to="562" fromLane="1" toLane="2" via=":239_7_1" tl="239" linkIndex="8" dir="s" state="o"/>
    <connection from="240" to="584" fromLane="1" toLane="1" via=":239_9_0" tl="239" linkIndex="9" dir="l" state="o"/>
    <connection from="242" to="-768" fromLane="1" toLane="1" via=":241_2_0" tl="241" linkIndex="2" dir="r" state="o"/>
    <connection from="242" to="1031" fromLane="2" toLane="1" via=":241_3_0" tl="241" linkIndex="3" dir="l" state="o"/>
    <connection from="27" to="85" fromLane="1" toLane="1" via=":26_2_0" dir="r" state="m"/>
    <connection from="27" to="371" fromLane="2" toLane="1" via=":26_3_0" dir="l" state="m"/>
    <connection from="3" to="176" fromLane="1" toLane="1" via=":2_2_0" dir="l" state="s"/>
    <connection from="3" to="176" fromLane="1" toLane="2" via=":2_2_1" dir="l" state="s"/>
    <connection from="371" to="691" fromLane="1" toLane="1" via=":370_0_0" tl="370" linkIndex="0" dir="r" state="o"/>
    <connection from="371" to="693" fromLane="1" toLane="1" via=":370_1_0" tl="370" linkIndex="1" dir="s" state="o"/>
    <connection from="371" to="693" fromLane="1" toLane="2" via=":370_1_1" tl="370" linkIndex="2" dir="s" state="o"/>
    <connection from="371" to="715" fromLane="1" toLane="1" via=":370_3_0" tl="370" linkIndex="3" dir="l" state="o"/>
    <connection from="372" to="421" fromLane="1" toLane="1" via=":233_11_0" tl="233" linkIndex="11" dir="r" state="o"/>
    <connection from="372" to="443" fromLane="1" toLane="1" via=":233_12_0" tl="233" linkIndex="12" dir="s" state="o"/>
    <connection from="372" to="-234" fromLane="1" toLane="1" via=":233_13_0" tl="233" linkIndex="13" dir="l" state="o"/>
    <connection from="381" to="724" fromLane="1" toLane="1" via=":380_5_0" dir="r" state="m"/>
    <connection from="381" to="720" fromLane="1" toLane="2" via=":380_6_0" dir="s" state="M"/>
    <connection from="411" to="917" fromLane="1" toLane="1" via=":410_1_0" dir="r" state="m"/>
    <connection from="411" to="917" fromLane="2" toLane="2" via=":410_1_1" dir="r" state="m"/>
    <connection from="443" to="741" fromLane="1" toLane="1" via=":442_11_0" tl="442" linkIndex="11" dir="r" state="o"/>
    <connection from="443" to="731" fromLane="1" toLane="1" via=":442_12_0" tl="442" linkIndex="12" dir="s" state="o"/>
    <connection from="443" to="731" fromLane="1" toLane="2" via=":442_12_1" tl="442" linkIndex="13" dir="s" state="o"/>
    <connection from="443" to="729" fromLane="1" toLane="1" via=":442_14_0" tl="442" linkIndex="14" dir="l" state="o"/>
    <connection from="558" to="766" fromLane="1" toLane="1" via=":557_5_0" tl="557" linkIndex="5" dir="r" state="o"/>
    <connection from="558" to="-743" fromLane="2" toLane="1" via=":557_6_0" tl="557" linkIndex="6" dir="l" state="o"/>
    <connection from="584" to="768" fromLane="1" toLane="1" via=":583_0_0" dir="l" state="M"/>
    <connection from="584" to="768" fromLane="1" toLane="2" via=":583_0_1" dir="l" state="M"/>
    <connection from="691" to="778" fromLane="1" toLane="1" via=":690_2_0" dir="r" state="m"/>
    <connection from="691" to="780" fromLane="1" toLane="2" via=":690_3_0" dir="s" state="M"/>
    <connection from="693" to="784" fromLane="1" toLane="1" via=":692_0_0" tl="692" linkIndex="0" dir="r" state="o"/>
    <connection from="693" to="810" fromLane="1" toLane="1" via=":692_1_0" tl="692" linkIndex="1" dir="s" state="o"/>
    <connection from="693" to="810" fromLane="2" toLane="2" via=":692_1_1" tl="692" linkIndex="2" dir="s" state="o"/>
    <connection from="693" to="786" fromLane="2" toLane="1" via=":692_3_0" tl="692" linkIndex="3" dir="l" state="o"/>
    <connection from="7" to="747" fromLane="1" toLane="1" via=":6_0_0" dir="r" state="M"/>
    <connection from="715" to="-747" fromLane="1" toLane="1" via=":714_1_0" dir="l" state="m"/>
    <connection from="729" to="-917" fromLane="1" toLane="1" via=":728_2_0" dir="s" state="M"/>
    <connection from="729" to="-917" fromLane="1" toLane="2" via=":728_2_1" dir="s" state="M"/>
    <connection from="743" to="-558" fromLane="1" toLane="1" via=":557_0_0" tl="557" linkIndex="0" dir="r" state="o"/>
    <connection from="743" to="766" fromLane="1" toLane="1" via=":557_1_0" tl="557" linkIndex="1" dir="s" state="o"/>
    <connection from="743" to="766" fromLane="2" toLane="2" via=":557_1_1" tl="557" linkIndex="2" dir="s" state="o"/>
    <connection from="747" to="-715" fromLane="1" toLane="1" via=":714_0_0" dir="r" state="M"/>
    <connection from="766" to="-776" fromLane="1" toLane="1" via=":765_0_0" dir="l" state="M"/>
    <connection from="766" to="-776" fromLane="2" toLane="2" via=":765_0_1" dir="l" state="M"/>
    <connection from="768" to="1031" fromLane="1" toLane="1" via=":241_0_0" tl="241" linkIndex="0" dir="s" state="o"/>
    <connection from="768" to="-242" fromLane="2" toLane="1" via=":241_1_0" tl="241" linkIndex="1" dir="l" state="o"/>
    <connection from="776" to="-766" fromLane="1" toLane="1" via=":765_2_0" dir="r" state="s"/>
    <connection from="776" to="-766" fromLane="1" toLane="2" via=":765_2_1" dir="r" state="s"/>
    <connection from="780" to="1443" fromLane="1" toLane="1" via=":779_0_0" dir="l" state="M"/>
    <connection from="784" to="1162" fromLane="1" toLane="1" via=":783_3_0" tl="783" linkIndex="3" dir="r" state="o"/>
    <connection from="784" to="1148" fromLane="1" toLane="1" via=":783_4_0" tl="783" linkIndex="4" dir="s" state="o"/>
    <connection from="784" to="1142" fromLane="2" toLane="1" via=":783_5_0" tl="783" linkIndex="5" dir="l" state="o"/>
    <connection from="786" to="1220" fromLane="1" toLane="1" via=":785_5_0" dir="r" state="m"/>
    <connection from="786" to="1166" fromLane="1" toLane="1" via=":785_6_0" dir="s" state="M"/>
    <connection from="810" to="1565" fromLane="1" toLane="1" via=":809_0_0" dir="s" state="M"/>
    <connection from="810" to="1565" fromLane="2" toLane="2" via=":809_0_1" dir="s" state="M"/>
    <connection from="810" to="-1557" fromLane="2" toLane="1" via=":809_2_0" dir="l" state="m"/>
    <connection from="83" to="90" fromLane="1" toLane="1" via=":82_2_0" dir="r" state="s"/>
    <connection from="83" to="-85" fromLane="1" toLane="1" via=":82_3_0" dir="l" state="s"/>
    <connection from="85" to="-83" fromLane="1" toLane="1" via=":82_4_0" dir="r" state="m"/>
    <connection from="85" to="90" fromLane="1" toLane="2" via=":82_5_0" dir="s" state="M"/>
    <connection from="90" to="775" fromLane="1" toLane="1" via=":89_5_0" dir="r" state="m"/>
    <connection from="90" to="226" fromLane="1" toLane="1" via=":89_6_0" dir="s" state="M"/>
    <connection from="90" to="226" fromLane="2" toLane="2" via=":89_6_1" dir="s" state="M"/>
    <connection from="917" to="-729" fromLane="1" toLane="1" via=":728_0_0" dir="s" state="M"/>
    <connection from="917" to="-729" fromLane="2" toLane="2" via=":728_0_1" dir="s" state="M"/>

    <connection from=":1_0" to="27" fromLane="0" toLane="1" via=":1_14_0" dir="r" state="m"/>
    <connection from=":1_14" to="27" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":1_1" to="7" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1_1" to="7" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1_3" to="3" fromLane="0" toLane="1" via=":1_15_0" dir="l" state="m"/>
    <connection from=":1_15" to="3" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":1_4" to="11" fromLane="0" toLane="1" via=":1_16_0" dir="r" state="m"/>
    <connection from=":1_16" to="11" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":1_5" to="27" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1_5" to="27" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1_7" to="7" fromLane="0" toLane="2" via=":1_17_0" dir="l" state="m"/>
    <connection from=":1_17" to="7" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":1_8" to="3" fromLane="0" toLane="1" via=":1_18_0" dir="r" state="m"/>
    <connection from=":1_18" to="3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":1_9" to="11" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1_10" to="27" fromLane="0" toLane="2" via=":1_19_0" dir="l" state="m"/>
    <connection from=":1_19" to="27" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":1_11" to="7" fromLane="0" toLane="1" via=":1_20_0" dir="r" state="m"/>
    <connection from=":1_20" to="7" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":1_12" to="3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1_13" to="11" fromLane="0" toLane="1" via=":1_21_0" dir="l" state="m"/>
    <connection from=":1_21" to="11" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":10_0" to="83" fromLane="0" toLane="1" via=":10_7_0" dir="r" state="m"/>
    <connection from=":10_7" to="83" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":10_1" to="-11" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":10_1" to="-11" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":10_3" to="776" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":10_4" to="83" fromLane="0" toLane="1" via=":10_8_0" dir="l" state="m"/>
    <connection from=":10_8" to="83" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":10_5" to="-11" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":10_6" to="776" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":1161_0" to="1454" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":1161_1" to="-1162" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1161_2" to="-1443" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1161_3" to="1454" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":1161_4" to="-1162" fromLane="0" toLane="1" via=":1161_6_0" dir="r" state="m"/>
    <connection from=":1161_6" to="-1162" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":1161_5" to="-1443" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":1165_0" to="-1166" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":1165_0" to="-1166" fromLane="1" toLane="2" dir="r" state="M"/>
    <connection from=":1165_2" to="1687" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":1219_0" to="1557" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":1219_1" to="1559" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":1219_2" to="-1220" fromLane="0" toLane="1" via=":1219_6_0" dir="r" state="m"/>
    <connection from=":1219_6" to="-1220" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":1219_3" to="1557" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":1219_4" to="1559" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":1219_5" to="-1220" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":1453_0" to="1679" fromLane="0" toLane="1" via=":1453_15_0" dir="r" state="m"/>
    <connection from=":1453_15" to="1679" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":1453_1" to="1595" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1453_2" to="-1454" fromLane="0" toLane="2" via=":1453_16_0" dir="l" state="m"/>
    <connection from=":1453_16" to="-1454" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":1453_3" to="1589" fromLane="0" toLane="1" via=":1453_17_0" dir="r" state="m"/>
    <connection from=":1453_17" to="1589" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":1453_4" to="1679" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1453_4" to="1679" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1453_6" to="1595" fromLane="0" toLane="1" via=":1453_18_0" dir="l" state="m"/>
    <connection from=":1453_18" to="1595" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":1453_7" to="-1454" fromLane="0" toLane="1" via=":1453_19_0" dir="r" state="m"/>
    <connection from=":1453_19" to="-1454" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":1453_8" to="1589" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1453_8" to="1589" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1453_10" to="1679" fromLane="0" toLane="2" via=":1453_20_0" dir="l" state="m"/>
    <connection from=":1453_20" to="1679" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":1453_11" to="1595" fromLane="0" toLane="1" via=":1453_21_0" dir="r" state="m"/>
    <connection from=":1453_21" to="1595" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":1453_12" to="-1454" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1453_12" to="-1454" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1453_14" to="1589" fromLane="0" toLane="2" via=":1453_22_0" dir="l" state="m"/>
    <connection from=":1453_22" to="1589" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":1558_0" to="-1559" fromLane="0" toLane="1" via=":1558_7_0" dir="r" state="m"/>
    <connection from=":1558_7" to="-1559" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":1558_1" to="1696" fromLane="0" toLane="2" dir="s" state="M"/>
    <connection from=":1558_2" to="1698" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1558_2" to="1698" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1558_4" to="-1559" fromLane="0" toLane="2" via=":1558_8_0" dir="l" state="m"/>
    <connection from=":1558_8" to="-1559" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":1558_5" to="1696" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":1558_6" to="1698" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":175_0" to="-176" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":175_0" to="-176" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":175_2" to="183" fromLane="0" toLane="1" via=":175_8_0" dir="l" state="m"/>
    <connection from=":175_8" to="183" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":175_3" to="187" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":175_4" to="-176" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":175_5" to="183" fromLane="0" toLane="1" via=":175_9_0" dir="r" state="m"/>
    <connection from=":175_9" to="183" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":175_6" to="187" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":175_6" to="187" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":182_0" to="-183" fromLane="0" toLane="1" via=":182_6_0" dir="r" state="m"/>
    <connection from=":182_6" to="-183" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":182_1" to="372" fromLane="0" toLane="1" via=":182_7_0" dir="l" state="m"/>
    <connection from=":182_7" to="372" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":182_2" to="217" fromLane="0" toLane="1" via=":182_8_0" dir="r" state="m"/>
    <connection from=":182_8" to="217" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":182_3" to="-183" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":182_4" to="372" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":182_5" to="217" fromLane="0" toLane="2" via=":182_9_0" dir="l" state="m"/>
    <connection from=":182_9" to="217" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":186_0" to="201" fromLane="0" toLane="1" via=":186_12_0" dir="r" state="m"/>
    <connection from=":186_12" to="201" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":186_1" to="-187" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":186_2" to="199" fromLane="0" toLane="1" via=":186_13_0" dir="l" state="m"/>
    <connection from=":186_13" to="199" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":186_3" to="211" fromLane="0" toLane="1" via=":186_14_0" dir="r" state="m"/>
    <connection from=":186_14" to="211" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":186_4" to="201" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":186_5" to="-187" fromLane="0" toLane="1" via=":186_15_0" dir="l" state="m"/>
    <connection from=":186_15" to="-187" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":186_6" to="199" fromLane="0" toLane="1" via=":186_16_0" dir="r" state="m"/>
    <connection from=":186_16" to="199" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":186_7" to="211" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":186_8" to="201" fromLane="0" toLane="1" via=":186_17_0" dir="l" state="m"/>
    <connection from=":186_17" to="201" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":186_9" to="-187" fromLane="0" toLane="1" via=":186_18_0" dir="r" state="m"/>
    <connection from=":186_18" to="-187" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":186_10" to="199" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":186_11" to="211" fromLane="0" toLane="1" via=":186_19_0" dir="l" state="m"/>
    <connection from=":186_19" to="211" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":198_0" to="-199" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":198_1" to="-217" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":198_2" to="220" fromLane="0" toLane="1" via=":198_6_0" dir="r" state="m"/>
    <connection from=":198_6" to="220" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":198_3" to="-199" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":198_4" to="-217" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":198_5" to="220" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":2_0" to="-3" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":2_0" to="-3" fromLane="1" toLane="2" dir="r" state="M"/>
    <connection from=":2_2" to="176" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":2_2" to="176" fromLane="1" toLane="2" dir="l" state="M"/>
    <connection from=":210_0" to="743" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":210_0" to="743" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":210_2" to="-211" fromLane="0" toLane="1" via=":210_7_0" dir="l" state="m"/>
    <connection from=":210_7" to="-211" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":210_3" to="745" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":210_4" to="743" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":210_5" to="-211" fromLane="0" toLane="1" via=":210_8_0" dir="r" state="m"/>
    <connection from=":210_8" to="-211" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":210_6" to="745" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":219_0" to="-220" fromLane="0" toLane="1" via=":219_7_0" dir="r" state="m"/>
    <connection from=":219_7" to="-220" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":219_1" to="234" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":219_2" to="232" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":219_2" to="232" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":219_4" to="-220" fromLane="0" toLane="1" via=":219_8_0" dir="l" state="m"/>
    <connection from=":219_8" to="-220" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":219_5" to="234" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":219_6" to="232" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":225_0" to="242" fromLane="0" toLane="1" via=":225_13_0" dir="r" state="m"/>
    <connection from=":225_13" to="242" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":225_1" to="264" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":225_2" to="-226" fromLane="0" toLane="1" via=":225_14_0" dir="l" state="m"/>
    <connection from=":225_14" to="-226" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":225_3" to="240" fromLane="0" toLane="1" via=":225_15_0" dir="r" state="m"/>
    <connection from=":225_15" to="240" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":225_4" to="242" fromLane="0" toLane="1" via=":225_16_0" dir="L" state="m"/>
    <connection from=":225_16" to="242" fromLane="0" toLane="1" dir="L" state="m"/>
    <connection from=":225_4" to="242" fromLane="1" toLane="2" via=":225_16_1" dir="L" state="m"/>
    <connection from=":225_16" to="242" fromLane="1" toLane="2" dir="L" state="m"/>
    <connection from=":225_6" to="264" fromLane="0" toLane="1" via=":225_17_0" dir="l" state="m"/>
    <connection from=":225_17" to="264" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":225_7" to="-226" fromLane="0" toLane="1" via=":225_18_0" dir="r" state="m"/>
    <connection from=":225_18" to="-226" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":225_8" to="240" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":225_9" to="242" fromLane="0" toLane="2" via=":225_19_0" dir="l" state="m"/>
    <connection from=":225_19" to="242" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":225_10" to="264" fromLane="0" toLane="1" via=":225_20_0" dir="r" state="m"/>
    <connection from=":225_20" to="264" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":225_11" to="-226" fromLane="0" toLane="1" via=":225_21_0" dir="R" state="m"/>
    <connection from=":225_21" to="-226" fromLane="0" toLane="1" dir="R" state="m"/>
    <connection from=":225_12" to="240" fromLane="0" toLane="1" via=":225_22_0" dir="l" state="m"/>
    <connection from=":225_22" to="240" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":231_0" to="381" fromLane="0" toLane="1" via=":231_13_0" dir="r" state="m"/>
    <connection from=":231_13" to="381" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":231_1" to="-232" fromLane="0" toLane="1" via=":231_14_0" dir="L" state="m"/>
    <connection from=":231_14" to="-232" fromLane="0" toLane="1" dir="L" state="m"/>
    <connection from=":231_2" to="411" fromLane="0" toLane="2" via=":231_15_0" dir="l" state="m"/>
    <connection from=":231_15" to="411" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":231_3" to="387" fromLane="0" toLane="1" via=":231_16_0" dir="r" state="m"/>
    <connection from=":231_16" to="387" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":231_4" to="381" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":231_5" to="-232" fromLane="0" toLane="1" via=":231_17_0" dir="l" state="m"/>
    <connection from=":231_17" to="-232" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":231_6" to="411" fromLane="0" toLane="1" via=":231_18_0" dir="r" state="m"/>
    <connection from=":231_18" to="411" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":231_7" to="387" fromLane="0" toLane="1" via=":231_19_0" dir="R" state="m"/>
    <connection from=":231_19" to="387" fromLane="0" toLane="1" dir="R" state="m"/>
    <connection from=":231_8" to="381" fromLane="0" toLane="1" via=":231_20_0" dir="l" state="m"/>
    <connection from=":231_20" to="381" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":231_9" to="-232" fromLane="0" toLane="1" via=":231_21_0" dir="r" state="m"/>
    <connection from=":231_21" to="-232" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":231_10" to="411" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":231_10" to="411" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":231_12" to="387" fromLane="0" toLane="1" via=":231_22_0" dir="l" state="m"/>
    <connection from=":231_22" to="387" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":233_0" to="-372" fromLane="0" toLane="1" via=":233_14_0" dir="r" state="m"/>
    <connection from=":233_14" to="-372" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":233_1" to="421" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":233_1" to="421" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":233_3" to="443" fromLane="0" toLane="1" via=":233_15_0" dir="l" state="m"/>
    <connection from=":233_15" to="443" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":233_4" to="-234" fromLane="0" toLane="1" via=":233_16_0" dir="r" state="m"/>
    <connection from=":233_16" to="-234" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":233_5" to="-372" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":233_5" to="-372" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":233_7" to="421" fromLane="0" toLane="2" via=":233_17_0" dir="l" state="m"/>
    <connection from=":233_17" to="421" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":233_8" to="443" fromLane="0" toLane="1" via=":233_18_0" dir="r" state="m"/>
    <connection from=":233_18" to="443" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":233_9" to="-234" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":233_10" to="-372" fromLane="0" toLane="2" via=":233_19_0" dir="l" state="m"/>
    <connection from=":233_19" to="-372" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":233_11" to="421" fromLane="0" toLane="1" via=":233_20_0" dir="r" state="m"/>
    <connection from=":233_20" to="421" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":233_12" to="443" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":233_13" to="-234" fromLane="0" toLane="1" via=":233_21_0" dir="l" state="m"/>
    <connection from=":233_21" to="-234" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":239_0" to="584" fromLane="0" toLane="1" via=":239_14_0" dir="r" state="m"/>
    <connection from=":239_14" to="584" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":239_1" to="-240" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":239_2" to="558" fromLane="0" toLane="2" via=":239_15_0" dir="l" state="m"/>
    <connection from=":239_15" to="558" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":239_3" to="562" fromLane="0" toLane="1" via=":239_16_0" dir="r" state="m"/>
    <connection from=":239_16" to="562" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":239_4" to="584" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":239_5" to="-240" fromLane="0" toLane="1" via=":239_17_0" dir="l" state="m"/>
    <connection from=":239_17" to="-240" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":239_6" to="558" fromLane="0" toLane="1" via=":239_18_0" dir="r" state="m"/>
    <connection from=":239_18" to="558" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":239_7" to="562" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":239_7" to="562" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":239_9" to="584" fromLane="0" toLane="1" via=":239_19_0" dir="l" state="m"/>
    <connection from=":239_19" to="584" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":239_10" to="-240" fromLane="0" toLane="1" via=":239_20_0" dir="r" state="m"/>
    <connection from=":239_20" to="-240" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":239_11" to="558" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":239_11" to="558" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":239_13" to="562" fromLane="0" toLane="2" via=":239_21_0" dir="l" state="m"/>
    <connection from=":239_21" to="562" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":241_0" to="1031" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":241_1" to="-242" fromLane="0" toLane="1" via=":241_7_0" dir="l" state="m"/>
    <connection from=":241_7" to="-242" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":241_2" to="-768" fromLane="0" toLane="1" via=":241_8_0" dir="r" state="m"/>
    <connection from=":241_8" to="-768" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":241_3" to="1031" fromLane="0" toLane="1" via=":241_9_0" dir="l" state="m"/>
    <connection from=":241_9" to="1031" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":241_4" to="-242" fromLane="0" toLane="1" via=":241_10_0" dir="r" state="m"/>
    <connection from=":241_10" to="-242" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":241_5" to="-768" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":241_5" to="-768" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":26_0" to="371" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":26_1" to="-27" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":26_2" to="85" fromLane="0" toLane="1" via=":26_6_0" dir="r" state="m"/>
    <connection from=":26_6" to="85" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":26_3" to="371" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":26_4" to="-27" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":26_5" to="85" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":370_0" to="691" fromLane="0" toLane="1" via=":370_13_0" dir="r" state="m"/>
    <connection from=":370_13" to="691" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":370_1" to="693" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":370_1" to="693" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":370_3" to="715" fromLane="0" toLane="1" via=":370_14_0" dir="l" state="m"/>
    <connection from=":370_14" to="715" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":370_4" to="-371" fromLane="0" toLane="1" via=":370_15_0" dir="r" state="m"/>
    <connection from=":370_15" to="-371" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":370_5" to="691" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":370_6" to="693" fromLane="0" toLane="2" via=":370_16_0" dir="l" state="m"/>
    <connection from=":370_16" to="693" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":370_7" to="715" fromLane="0" toLane="1" via=":370_17_0" dir="r" state="m"/>
    <connection from=":370_17" to="715" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":370_8" to="-371" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":370_9" to="691" fromLane="0" toLane="1" via=":370_18_0" dir="l" state="m"/>
    <connection from=":370_18" to="691" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":370_10" to="693" fromLane="0" toLane="1" via=":370_19_0" dir="r" state="m"/>
    <connection from=":370_19" to="693" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":370_11" to="715" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":370_12" to="-371" fromLane="0" toLane="1" via=":370_20_0" dir="l" state="m"/>
    <connection from=":370_20" to="-371" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":380_0" to="-381" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":380_0" to="-381" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":380_2" to="724" fromLane="0" toLane="1" via=":380_7_0" dir="l" state="m"/>
    <connection from=":380_7" to="724" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":380_3" to="720" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":380_4" to="-381" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":380_5" to="724" fromLane="0" toLane="1" via=":380_8_0" dir="r" state="m"/>
    <connection from=":380_8" to="724" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":380_6" to="720" fromLane="0" toLane="2" dir="s" state="M"/>
    <connection from=":410_0" to="-411" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":410_1" to="917" fromLane="0" toLane="1" via=":410_3_0" dir="r" state="m"/>
    <connection from=":410_3" to="917" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":410_1" to="917" fromLane="1" toLane="2" via=":410_3_1" dir="r" state="m"/>
    <connection from=":410_3" to="917" fromLane="1" toLane="2" dir="r" state="m"/>
    <connection from=":442_0" to="-443" fromLane="0" toLane="1" via=":442_15_0" dir="r" state="m"/>
    <connection from=":442_15" to="-443" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":442_1" to="741" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":442_1" to="741" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":442_3" to="731" fromLane="0" toLane="2" via=":442_16_0" dir="l" state="m"/>
    <connection from=":442_16" to="731" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":442_4" to="729" fromLane="0" toLane="1" via=":442_17_0" dir="r" state="m"/>
    <connection from=":442_17" to="729" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":442_5" to="-443" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":442_5" to="-443" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":442_7" to="741" fromLane="0" toLane="2" via=":442_18_0" dir="l" state="m"/>
    <connection from=":442_18" to="741" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":442_8" to="731" fromLane="0" toLane="1" via=":442_19_0" dir="r" state="m"/>
    <connection from=":442_19" to="731" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":442_9" to="729" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":442_10" to="-443" fromLane="0" toLane="2" via=":442_20_0" dir="l" state="m"/>
    <connection from=":442_20" to="-443" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":442_11" to="741" fromLane="0" toLane="1" via=":442_21_0" dir="r" state="m"/>
    <connection from=":442_21" to="741" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":442_12" to="731" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":442_12" to="731" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":442_14" to="729" fromLane="0" toLane="1" via=":442_22_0" dir="l" state="m"/>
    <connection from=":442_22" to="729" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":557_0" to="-558" fromLane="0" toLane="1" via=":557_7_0" dir="r" state="m"/>
    <connection from=":557_7" to="-558" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":557_1" to="766" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":557_1" to="766" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":557_3" to="-743" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":557_4" to="-558" fromLane="0" toLane="2" via=":557_8_0" dir="l" state="m"/>
    <connection from=":557_8" to="-558" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":557_5" to="766" fromLane="0" toLane="1" via=":557_9_0" dir="r" state="m"/>
    <connection from=":557_9" to="766" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":557_6" to="-743" fromLane="0" toLane="1" via=":557_10_0" dir="l" state="m"/>
    <connection from=":557_10" to="-743" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":583_0" to="768" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":583_0" to="768" fromLane="1" toLane="2" dir="l" state="M"/>
    <connection from=":583_2" to="-584" fromLane="0" toLane="1" via=":583_3_0" dir="r" state="m"/>
    <connection from=":583_3" to="-584" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":6_0" to="747" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":6_1" to="-7" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":6_1" to="-7" fromLane="1" toLane="2" dir="l" state="M"/>
    <connection from=":690_0" to="780" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":690_1" to="-691" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":690_2" to="778" fromLane="0" toLane="1" via=":690_7_0" dir="r" state="m"/>
    <connection from=":690_7" to="778" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":690_3" to="780" fromLane="0" toLane="2" dir="s" state="M"/>
    <connection from=":690_4" to="-691" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":690_4" to="-691" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":690_6" to="778" fromLane="0" toLane="1" via=":690_8_0" dir="l" state="m"/>
    <connection from=":690_8" to="778" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":692_0" to="784" fromLane="0" toLane="1" via=":692_15_0" dir="r" state="m"/>
    <connection from=":692_15" to="784" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":692_1" to="810" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":692_1" to="810" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":692_3" to="786" fromLane="0" toLane="1" via=":692_16_0" dir="l" state="m"/>
    <connection from=":692_16" to="786" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":692_4" to="-693" fromLane="0" toLane="1" via=":692_17_0" dir="r" state="m"/>
    <connection from=":692_17" to="-693" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":692_5" to="784" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":692_5" to="784" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":692_7" to="810" fromLane="0" toLane="2" via=":692_18_0" dir="l" state="m"/>
    <connection from=":692_18" to="810" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":692_8" to="786" fromLane="0" toLane="1" via=":692_19_0" dir="r" state="m"/>
    <connection from=":692_19" to="786" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":692_9" to="-693" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":692_9" to="-693" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":692_11" to="784" fromLane="0" toLane="2" via=":692_20_0" dir="l" state="m"/>
    <connection from=":692_20" to="784" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":692_12" to="810" fromLane="0" toLane="1" via=":692_21_0" dir="r" state="m"/>
    <connection from=":692_21" to="810" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":692_13" to="786" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":692_14" to="-693" fromLane="0" toLane="2" via=":692_22_0" dir="l" state="m"/>
    <connection from=":692_22" to="-693" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":714_0" to="-715" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":714_1" to="-747" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":728_0" to="-729" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":728_0" to="-729" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":728_2" to="-917" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":728_2" to="-917" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":765_0" to="-776" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":765_0" to="-776" fromLane="1" toLane="2" dir="l" state="M"/>
    <connection from=":765_2" to="-766" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":765_2" to="-766" fromLane="1" toLane="2" dir="r" state="M"/>
    <connection from=":779_0" to="1443" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":779_1" to="-780" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":779_1" to="-780" fromLane="1" toLane="2" dir="r" state="M"/>
    <connection from=":783_0" to="1148" fromLane="0" toLane="1" via=":783_12_0" dir="r" state="m"/>
    <connection from=":783_12" to="1148" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":783_1" to="1142" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":783_2" to="-784" fromLane="0" toLane="1" via=":783_13_0" dir="l" state="m"/>
    <connection from=":783_13" to="-784" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":783_3" to="1162" fromLane="0" toLane="1" via=":783_14_0" dir="r" state="m"/>
    <connection from=":783_14" to="1162" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":783_4" to="1148" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":783_5" to="1142" fromLane="0" toLane="1" via=":783_15_0" dir="l" state="m"/>
    <connection from=":783_15" to="1142" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":783_6" to="-784" fromLane="0" toLane="1" via=":783_16_0" dir="r" state="m"/>
    <connection from=":783_16" to="-784" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":783_7" to="1162" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":783_8" to="1148" fromLane="0" toLane="1" via=":783_17_0" dir="l" state="m"/>
    <connection from=":783_17" to="1148" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":783_9" to="1142" fromLane="0" toLane="1" via=":783_18_0" dir="r" state="m"/>
    <connection from=":783_18" to="1142" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":783_10" to="-784" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":783_11" to="1162" fromLane="0" toLane="1" via=":783_19_0" dir="l" state="m"/>
    <connection from=":783_19" to="1162" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":785_0" to="-786" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":785_0" to="-786" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":785_2" to="1220" fromLane="0" toLane="1" via=":785_7_0" dir="l" state="m"/>
    <connection from=":785_7" to="1220" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":785_3" to="1166" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":785_4" to="-786" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":785_5" to="1220" fromLane="0" toLane="1" via=":785_8_0" dir="r" state="m"/>
    <connection from=":785_8" to="1220" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":785_6" to="1166" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":809_0" to="1565" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":809_0" to="1565" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":809_2" to="-1557" fromLane="0" toLane="1" via=":809_7_0" dir="l" state="m"/>
    <connection from=":809_7" to="-1557" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":809_3" to="-810" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":809_4" to="1565" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":809_5" to="-1557" fromLane="0" toLane="1" via=":809_8_0" dir="r" state="m"/>
    <connection from=":809_8" to="-1557" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":809_6" to="-810" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":82_0" to="-85" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":82_1" to="-83" fromLane="0" toLane="1" via=":82_6_0" dir="l" state="m"/>
    <connection from=":82_6" to="-83" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":82_2" to="90" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":82_3" to="-85" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":82_4" to="-83" fromLane="0" toLane="1" via=":82_7_0" dir="r" state="m"/>
    <connection from=":82_7" to="-83" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":82_5" to="90" fromLane="0" toLane="2" dir="s" state="M"/>
    <connection from=":89_0" to="-90" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":89_0" to="-90" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":89_2" to="775" fromLane="0" toLane="1" via=":89_8_0" dir="l" state="m"/>
    <connection from=":89_8" to="775" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":89_3" to="226" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":89_4" to="-90" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":89_5" to="775" fromLane="0" toLane="1" via=":89_9_0" dir="r" state="m"/>
    <connection from=":89_9" to="775" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":89_6" to="226" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":89_6" to="226" fromLane="1" toLane="2" dir="s" state="M"/>

    <connection from=":1_c0" to=":1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1_c1" to=":1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1_c2" to=":1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1_c3" to=":1_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1_w0" to=":1_c3" fromLane="0" toLane="0" tl="1" linkIndex="17" dir="s" state="M"/>
    <connection from=":1_w0" to="27" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-11" to=":1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1_w1" to=":1_c0" fromLane="0" toLane="0" tl="1" linkIndex="14" dir="s" state="M"/>
    <connection from=":1_w1" to="11" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-3" to=":1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1_w2" to=":1_c1" fromLane="0" toLane="0" tl="1" linkIndex="15" dir="s" state="M"/>
    <connection from=":1_w2" to="3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-7" to=":1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1_w3" to=":1_c2" fromLane="0" toLane="0" tl="1" linkIndex="16" dir="s" state="M"/>
    <connection from=":1_w3" to="7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-27" to=":1_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":10_c0" to=":10_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":10_c1" to=":10_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":10_c2" to=":10_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":10_w0" to=":10_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":10_w0" to="83" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-776" to=":10_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":10_w1" to=":10_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":10_w1" to="776" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="11" to=":10_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":10_w2" to=":10_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":10_w2" to="-11" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-83" to=":10_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1030_w0" to="-1031" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1031" to=":1030_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1141_w0" to="-1142" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1142" to=":1141_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1147_w0" to="-1148" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1148" to=":1147_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1161_c0" to=":1161_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1161_c1" to=":1161_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1161_c2" to=":1161_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1161_w0" to=":1161_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1161_w0" to="1454" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1443" to=":1161_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1161_w1" to=":1161_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1161_w1" to="-1443" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1162" to=":1161_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1161_w2" to=":1161_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1161_w2" to="-1162" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1454" to=":1161_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1165_c0" to=":1165_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1165_w0" to="-1166" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1687" to=":1165_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1165_w1" to=":1165_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1165_w1" to="1687" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1166" to=":1165_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1219_c0" to=":1219_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1219_c1" to=":1219_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1219_c2" to=":1219_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1219_w0" to=":1219_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1219_w0" to="1557" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1220" to=":1219_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1219_w1" to=":1219_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1219_w1" to="-1220" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1559" to=":1219_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1219_w2" to=":1219_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1219_w2" to="1559" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1557" to=":1219_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1453_c0" to=":1453_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1453_c1" to=":1453_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1453_c2" to=":1453_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1453_c3" to=":1453_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1453_w0" to=":1453_c3" fromLane="0" toLane="0" tl="1453" linkIndex="18" dir="s" state="M"/>
    <connection from=":1453_w0" to="1679" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1589" to=":1453_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1453_w1" to=":1453_c0" fromLane="0" toLane="0" tl="1453" linkIndex="15" dir="s" state="M"/>
    <connection from=":1453_w1" to="1589" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1454" to=":1453_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1453_w2" to=":1453_c1" fromLane="0" toLane="0" tl="1453" linkIndex="16" dir="s" state="M"/>
    <connection from=":1453_w2" to="-1454" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1595" to=":1453_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1453_w3" to=":1453_c2" fromLane="0" toLane="0" tl="1453" linkIndex="17" dir="s" state="M"/>
    <connection from=":1453_w3" to="1595" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1679" to=":1453_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1558_c0" to=":1558_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1558_c1" to=":1558_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1558_c2" to=":1558_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1558_w0" to=":1558_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1558_w0" to="-1559" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1698" to=":1558_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1558_w1" to=":1558_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1558_w1" to="1698" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1696" to=":1558_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1558_w2" to=":1558_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1558_w2" to="1696" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1559" to=":1558_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1564_w0" to="-1565" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1565" to=":1564_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1588_w0" to="-1589" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1589" to=":1588_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1594_w0" to="-1595" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1595" to=":1594_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1678_w0" to="-1679" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1679" to=":1678_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1686_w0" to="-1687" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1687" to=":1686_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1695_w0" to="-1696" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1696" to=":1695_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1697_w0" to="-1698" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1698" to=":1697_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":175_c0" to=":175_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":175_c1" to=":175_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":175_c2" to=":175_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":175_w0" to=":175_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":175_w0" to="-176" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-187" to=":175_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":175_w1" to=":175_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":175_w1" to="187" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-183" to=":175_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":175_w2" to=":175_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":175_w2" to="183" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="176" to=":175_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":182_c0" to=":182_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":182_c1" to=":182_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":182_c2" to=":182_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":182_w0" to=":182_c2" fromLane="0" toLane="0" tl="182" linkIndex="8" dir="s" state="M"/>
    <connection from=":182_w0" to="-183" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-217" to=":182_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":182_w1" to=":182_c0" fromLane="0" toLane="0" tl="182" linkIndex="6" dir="s" state="M"/>
    <connection from=":182_w1" to="217" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-372" to=":182_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":182_w2" to=":182_c1" fromLane="0" toLane="0" tl="182" linkIndex="7" dir="s" state="M"/>
    <connection from=":182_w2" to="372" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="183" to=":182_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":186_c0" to=":186_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":186_c1" to=":186_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":186_c2" to=":186_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":186_c3" to=":186_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":186_w0" to=":186_c3" fromLane="0" toLane="0" tl="186" linkIndex="15" dir="s" state="M"/>
    <connection from=":186_w0" to="201" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-211" to=":186_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":186_w1" to=":186_c0" fromLane="0" toLane="0" tl="186" linkIndex="12" dir="s" state="M"/>
    <connection from=":186_w1" to="211" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-199" to=":186_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":186_w2" to=":186_c1" fromLane="0" toLane="0" tl="186" linkIndex="13" dir="s" state="M"/>
    <connection from=":186_w2" to="199" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="187" to=":186_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":186_w3" to=":186_c2" fromLane="0" toLane="0" tl="186" linkIndex="14" dir="s" state="M"/>
    <connection from=":186_w3" to="-187" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-201" to=":186_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":198_c0" to=":198_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":198_c1" to=":198_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":198_c2" to=":198_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":198_w0" to=":198_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":198_w0" to="-199" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-220" to=":198_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":198_w1" to=":198_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":198_w1" to="220" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="217" to=":198_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":198_w2" to=":198_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":198_w2" to="-217" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="199" to=":198_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2_c0" to=":2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2_w0" to="-3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-176" to=":2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2_w1" to=":2_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":2_w1" to="176" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="3" to=":2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":200_w0" to="-201" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="201" to=":200_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":210_c0" to=":210_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":210_c1" to=":210_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":210_c2" to=":210_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":210_w0" to=":210_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":210_w0" to="743" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-745" to=":210_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":210_w1" to=":210_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":210_w1" to="745" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="211" to=":210_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":210_w2" to=":210_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":210_w2" to="-211" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-743" to=":210_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":219_c0" to=":219_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":219_c1" to=":219_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":219_c2" to=":219_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":219_w0" to=":219_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":219_w0" to="-220" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-232" to=":219_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":219_w1" to=":219_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":219_w1" to="232" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-234" to=":219_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":219_w2" to=":219_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":219_w2" to="234" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="220" to=":219_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":225_c0" to=":225_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":225_c1" to=":225_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":225_c2" to=":225_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":225_c3" to=":225_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":225_w0" to=":225_c3" fromLane="0" toLane="0" tl="225" linkIndex="16" dir="s" state="M"/>
    <connection from=":225_w0" to="242" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-240" to=":225_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":225_w1" to=":225_c0" fromLane="0" toLane="0" tl="225" linkIndex="13" dir="s" state="M"/>
    <connection from=":225_w1" to="240" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="226" to=":225_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":225_w2" to=":225_c1" fromLane="0" toLane="0" tl="225" linkIndex="14" dir="s" state="M"/>
    <connection from=":225_w2" to="-226" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-264" to=":225_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":225_w3" to=":225_c2" fromLane="0" toLane="0" tl="225" linkIndex="15" dir="s" state="M"/>
    <connection from=":225_w3" to="264" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-242" to=":225_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":231_c0" to=":231_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":231_c1" to=":231_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":231_c2" to=":231_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":231_c3" to=":231_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":231_w0" to=":231_c3" fromLane="0" toLane="0" tl="231" linkIndex="16" dir="s" state="M"/>
    <connection from=":231_w0" to="381" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-387" to=":231_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":231_w1" to=":231_c0" fromLane="0" toLane="0" tl="231" linkIndex="13" dir="s" state="M"/>
    <connection from=":231_w1" to="387" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-411" to=":231_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":231_w2" to=":231_c1" fromLane="0" toLane="0" tl="231" linkIndex="14" dir="s" state="M"/>
    <connection from=":231_w2" to="411" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="232" to=":231_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":231_w3" to=":231_c2" fromLane="0" toLane="0" tl="231" linkIndex="15" dir="s" state="M"/>
    <connection from=":231_w3" to="-232" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-381" to=":231_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":233_c0" to=":233_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":233_c1" to=":233_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":233_c2" to=":233_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":233_c3" to=":233_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":233_w0" to=":233_c3" fromLane="0" toLane="0" tl="233" linkIndex="17" dir="s" state="M"/>
    <connection from=":233_w0" to="-372" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="234" to=":233_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":233_w1" to=":233_c0" fromLane="0" toLane="0" tl="233" linkIndex="14" dir="s" state="M"/>
    <connection from=":233_w1" to="-234" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-443" to=":233_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":233_w2" to=":233_c1" fromLane="0" toLane="0" tl="233" linkIndex="15" dir="s" state="M"/>
    <connection from=":233_w2" to="443" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-421" to=":233_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":233_w3" to=":233_c2" fromLane="0" toLane="0" tl="233" linkIndex="16" dir="s" state="M"/>
    <connection from=":233_w3" to="421" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="372" to=":233_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":239_c0" to=":239_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":239_c1" to=":239_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":239_c2" to=":239_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":239_c3" to=":239_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":239_w0" to=":239_c3" fromLane="0" toLane="0" tl="239" linkIndex="17" dir="s" state="M"/>
    <connection from=":239_w0" to="584" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-562" to=":239_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":239_w1" to=":239_c0" fromLane="0" toLane="0" tl="239" linkIndex="14" dir="s" state="M"/>
    <connection from=":239_w1" to="562" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-558" to=":239_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":239_w2" to=":239_c1" fromLane="0" toLane="0" tl="239" linkIndex="15" dir="s" state="M"/>
    <connection from=":239_w2" to="558" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="240" to=":239_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":239_w3" to=":239_c2" fromLane="0" toLane="0" tl="239" linkIndex="16" dir="s" state="M"/>
    <connection from=":239_w3" to="-240" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-584" to=":239_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":241_c0" to=":241_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":241_c1" to=":241_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":241_c2" to=":241_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":241_w0" to=":241_c2" fromLane="0" toLane="0" tl="241" linkIndex="9" dir="s" state="M"/>
    <connection from=":241_w0" to="1031" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="768" to=":241_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":241_w1" to=":241_c0" fromLane="0" toLane="0" tl="241" linkIndex="7" dir="s" state="M"/>
    <connection from=":241_w1" to="-768" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="242" to=":241_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":241_w2" to=":241_c1" fromLane="0" toLane="0" tl="241" linkIndex="8" dir="s" state="M"/>
    <connection from=":241_w2" to="-242" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1031" to=":241_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":26_c0" to=":26_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":26_c1" to=":26_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":26_c2" to=":26_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":26_w0" to=":26_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":26_w0" to="371" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-85" to=":26_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":26_w1" to=":26_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":26_w1" to="85" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="27" to=":26_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":26_w2" to=":26_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":26_w2" to="-27" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-371" to=":26_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":263_w0" to="-264" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="264" to=":263_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":370_c0" to=":370_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":370_c1" to=":370_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":370_c2" to=":370_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":370_c3" to=":370_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":370_w0" to=":370_c3" fromLane="0" toLane="0" tl="370" linkIndex="16" dir="s" state="M"/>
    <connection from=":370_w0" to="691" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="371" to=":370_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":370_w1" to=":370_c0" fromLane="0" toLane="0" tl="370" linkIndex="13" dir="s" state="M"/>
    <connection from=":370_w1" to="-371" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-715" to=":370_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":370_w2" to=":370_c1" fromLane="0" toLane="0" tl="370" linkIndex="14" dir="s" state="M"/>
    <connection from=":370_w2" to="715" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-693" to=":370_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":370_w3" to=":370_c2" fromLane="0" toLane="0" tl="370" linkIndex="15" dir="s" state="M"/>
    <connection from=":370_w3" to="693" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-691" to=":370_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":380_c0" to=":380_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":380_c1" to=":380_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":380_c2" to=":380_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":380_w0" to=":380_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":380_w0" to="-381" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-720" to=":380_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":380_w1" to=":380_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":380_w1" to="720" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-724" to=":380_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":380_w2" to=":380_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":380_w2" to="724" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="381" to=":380_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":386_w0" to="-387" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="387" to=":386_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":410_c0" to=":410_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":410_w0" to="-411" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-917" to=":410_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":410_w1" to=":410_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":410_w1" to="917" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="411" to=":410_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":420_w0" to="-421" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="421" to=":420_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":442_c0" to=":442_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":442_c1" to=":442_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":442_c2" to=":442_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":442_c3" to=":442_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":442_w0" to=":442_c3" fromLane="0" toLane="0" tl="442" linkIndex="18" dir="s" state="M"/>
    <connection from=":442_w0" to="-443" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-729" to=":442_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":442_w1" to=":442_c0" fromLane="0" toLane="0" tl="442" linkIndex="15" dir="s" state="M"/>
    <connection from=":442_w1" to="729" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-731" to=":442_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":442_w2" to=":442_c1" fromLane="0" toLane="0" tl="442" linkIndex="16" dir="s" state="M"/>
    <connection from=":442_w2" to="731" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-741" to=":442_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":442_w3" to=":442_c2" fromLane="0" toLane="0" tl="442" linkIndex="17" dir="s" state="M"/>
    <connection from=":442_w3" to="741" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="443" to=":442_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":557_c0" to=":557_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":557_c1" to=":557_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":557_c2" to=":557_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":557_w0" to=":557_c2" fromLane="0" toLane="0" tl="557" linkIndex="9" dir="s" state="M"/>
    <connection from=":557_w0" to="-558" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="743" to=":557_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":557_w1" to=":557_c0" fromLane="0" toLane="0" tl="557" linkIndex="7" dir="s" state="M"/>
    <connection from=":557_w1" to="-743" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-766" to=":557_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":557_w2" to=":557_c1" fromLane="0" toLane="0" tl="557" linkIndex="8" dir="s" state="M"/>
    <connection from=":557_w2" to="766" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="558" to=":557_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":561_w0" to="-562" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="562" to=":561_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":583_c0" to=":583_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":583_w0" to="768" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="584" to=":583_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":583_w1" to=":583_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":583_w1" to="-584" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-768" to=":583_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":6_c0" to=":6_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":6_w0" to="747" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="7" to=":6_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":6_w1" to=":6_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":6_w1" to="-7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-747" to=":6_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":690_c0" to=":690_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":690_c1" to=":690_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":690_c2" to=":690_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":690_w0" to=":690_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":690_w0" to="780" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-778" to=":690_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":690_w1" to=":690_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":690_w1" to="778" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="691" to=":690_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":690_w2" to=":690_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":690_w2" to="-691" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-780" to=":690_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":692_c0" to=":692_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":692_c1" to=":692_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":692_c2" to=":692_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":692_c3" to=":692_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":692_w0" to=":692_c3" fromLane="0" toLane="0" tl="692" linkIndex="18" dir="s" state="M"/>
    <connection from=":692_w0" to="784" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="693" to=":692_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":692_w1" to=":692_c0" fromLane="0" toLane="0" tl="692" linkIndex="15" dir="s" state="M"/>
    <connection from=":692_w1" to="-693" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-786" to=":692_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":692_w2" to=":692_c1" fromLane="0" toLane="0" tl="692" linkIndex="16" dir="s" state="M"/>
    <connection from=":692_w2" to="786" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-810" to=":692_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":692_w3" to=":692_c2" fromLane="0" toLane="0" tl="692" linkIndex="17" dir="s" state="M"/>
    <connection from=":692_w3" to="810" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-784" to=":692_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":714_c0" to=":714_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":714_w0" to="-715" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="747" to=":714_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":714_w1" to=":714_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":714_w1" to="-747" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="715" to=":714_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":719_w0" to="-720" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="720" to=":719_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":723_w0" to="-724" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="724" to=":723_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":728_c0" to=":728_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":728_w0" to="-729" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="917" to=":728_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":728_w1" to=":728_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":728_w1" to="-917" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="729" to=":728_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":730_w0" to="-731" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="731" to=":730_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":740_w0" to="-741" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="741" to=":740_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":744_w0" to="-745" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="745" to=":744_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":765_c0" to=":765_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":765_w0" to="-776" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="766" to=":765_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":765_w1" to=":765_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":765_w1" to="-766" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="776" to=":765_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":774_w0" to="-775" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="775" to=":774_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":777_w0" to="-778" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="778" to=":777_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":779_c0" to=":779_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":779_w0" to="1443" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="780" to=":779_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":779_w1" to=":779_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":779_w1" to="-780" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1443" to=":779_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":783_c0" to=":783_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":783_c1" to=":783_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":783_c2" to=":783_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":783_c3" to=":783_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":783_w0" to=":783_c3" fromLane="0" toLane="0" tl="783" linkIndex="15" dir="s" state="M"/>
    <connection from=":783_w0" to="1148" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1162" to=":783_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":783_w1" to=":783_c0" fromLane="0" toLane="0" tl="783" linkIndex="12" dir="s" state="M"/>
    <connection from=":783_w1" to="1162" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="784" to=":783_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":783_w2" to=":783_c1" fromLane="0" toLane="0" tl="783" linkIndex="13" dir="s" state="M"/>
    <connection from=":783_w2" to="-784" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1142" to=":783_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":783_w3" to=":783_c2" fromLane="0" toLane="0" tl="783" linkIndex="14" dir="s" state="M"/>
    <connection from=":783_w3" to="1142" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1148" to=":783_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":785_c0" to=":785_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":785_c1" to=":785_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":785_c2" to=":785_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":785_w0" to=":785_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":785_w0" to="-786" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1166" to=":785_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":785_w1" to=":785_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":785_w1" to="1166" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1220" to=":785_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":785_w2" to=":785_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":785_w2" to="1220" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="786" to=":785_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":809_c0" to=":809_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":809_c1" to=":809_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":809_c2" to=":809_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":809_w0" to=":809_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":809_w0" to="1565" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="810" to=":809_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":809_w1" to=":809_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":809_w1" to="-810" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1557" to=":809_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":809_w2" to=":809_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":809_w2" to="-1557" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1565" to=":809_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":82_c0" to=":82_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":82_c1" to=":82_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":82_c2" to=":82_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":82_w0" to=":82_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":82_w0" to="-85" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-90" to=":82_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":82_w1" to=":82_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":82_w1" to="90" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="83" to=":82_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":82_w2" to=":82_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":82_w2" to="-83" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="85" to=":82_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":89_c0" to=":89_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":89_c1" to=":89_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":89_c2" to=":89_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":89_w0" to=":89_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":89_w0" to="-90" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-226" to=":89_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":89_w1" to=":89_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":89_w1" to="226" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-775" to=":89_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":89_w2" to=":89_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":89_w2" to="775" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="90" to=":89_w2" fromLane="0" toLane="0" dir="s" state="M"/>
</net>
