<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-21T02:10:23.736399+00:00 by Eclipse SUMO netgenerate 1.28.0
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
        <output-file value="results/diagnosis/open_loop_turns/networks/screen_322.net.xml"/>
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
        <seed value="322"/>
    </random_number>

</netgenerateConfiguration>
-->

<net version="1.20" junctionCornerDetail="5" walkingareas="true" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="470.00,328.57" convBoundary="0.00,0.00,942.01,1093.27" origBoundary="-470.00,-328.57,472.01,764.70" projParameter="!"/>

    <edge id=":1_0" function="internal">
        <lane id=":1_0_0" index="0" disallow="pedestrian" speed="6.24" length="5.94" shape="476.85,337.57 474.07,336.58 471.93,336.86 471.34,337.46"/>
    </edge>
    <edge id=":1_1" function="internal">
        <lane id=":1_1_0" index="0" disallow="pedestrian" speed="13.89" length="21.44" shape="476.85,337.57 457.88,327.55"/>
        <lane id=":1_1_1" index="1" disallow="pedestrian" speed="13.89" length="21.44" shape="478.33,334.73 459.38,324.72"/>
    </edge>
    <edge id=":1_3" function="internal">
        <lane id=":1_3_0" index="0" disallow="pedestrian" speed="9.71" length="4.86" shape="478.33,334.73 474.41,331.86"/>
    </edge>
    <edge id=":1_15" function="internal">
        <lane id=":1_15_0" index="0" disallow="pedestrian" speed="6.24" length="4.27" shape="471.34,337.46 470.42,338.41 469.53,341.22"/>
    </edge>
    <edge id=":1_16" function="internal">
        <lane id=":1_16_0" index="0" disallow="pedestrian" speed="9.71" length="15.22" shape="474.41,331.86 474.10,331.63 471.78,327.75 471.38,323.09 472.89,317.66"/>
    </edge>
    <edge id=":1_4" function="internal">
        <lane id=":1_4_0" index="0" disallow="pedestrian" speed="7.12" length="6.04" shape="478.79,320.16 477.95,323.04 478.10,325.49 478.38,326.00"/>
    </edge>
    <edge id=":1_5" function="internal">
        <lane id=":1_5_0" index="0" disallow="pedestrian" speed="13.89" length="23.13" shape="478.79,320.16 475.67,326.53 473.09,330.96 471.03,335.25 469.53,341.22"/>
    </edge>
    <edge id=":1_6" function="internal">
        <lane id=":1_6_0" index="0" disallow="pedestrian" speed="9.19" length="4.65" shape="475.84,318.91 473.43,322.89"/>
    </edge>
    <edge id=":1_17" function="internal">
        <lane id=":1_17_0" index="0" disallow="pedestrian" speed="7.12" length="4.32" shape="478.38,326.00 479.21,327.49 481.30,329.06"/>
    </edge>
    <edge id=":1_18" function="internal">
        <lane id=":1_18_0" index="0" disallow="pedestrian" speed="9.19" length="15.68" shape="473.43,322.89 472.92,323.73 469.20,326.31 464.69,326.64 459.38,324.72"/>
    </edge>
    <edge id=":1_7" function="internal">
        <lane id=":1_7_0" index="0" disallow="pedestrian" speed="6.41" length="5.04" shape="462.40,319.08 464.83,319.96 466.90,319.80 467.21,319.59"/>
    </edge>
    <edge id=":1_8" function="internal">
        <lane id=":1_8_0" index="0" disallow="pedestrian" speed="13.89" length="21.39" shape="462.40,319.08 481.30,329.06"/>
        <lane id=":1_8_1" index="1" disallow="pedestrian" speed="13.89" length="21.39" shape="460.89,321.90 479.81,331.89"/>
    </edge>
    <edge id=":1_10" function="internal">
        <lane id=":1_10_0" index="0" disallow="pedestrian" speed="11.48" length="4.87" shape="460.89,321.90 464.82,324.78"/>
    </edge>
    <edge id=":1_19" function="internal">
        <lane id=":1_19_0" index="0" disallow="pedestrian" speed="6.41" length="4.29" shape="467.21,319.59 468.61,318.62 469.95,316.41"/>
    </edge>
    <edge id=":1_20" function="internal">
        <lane id=":1_20_0" index="0" disallow="pedestrian" speed="11.48" length="17.88" shape="464.82,324.78 465.51,325.28 468.49,329.63 469.83,334.94 469.53,341.22"/>
    </edge>
    <edge id=":1_11" function="internal">
        <lane id=":1_11_0" index="0" disallow="pedestrian" speed="9.32" length="10.63" shape="463.22,340.17 463.44,336.01 462.63,332.52 461.04,330.12"/>
    </edge>
    <edge id=":1_12" function="internal">
        <lane id=":1_12_0" index="0" disallow="pedestrian" speed="13.89" length="24.43" shape="463.22,340.17 464.44,332.92 465.53,327.98 467.14,323.20 469.95,316.41"/>
        <lane id=":1_12_1" index="1" disallow="pedestrian" speed="13.89" length="24.43" shape="466.38,340.69 467.56,333.66 468.61,328.88 470.18,324.24 472.89,317.66"/>
    </edge>
    <edge id=":1_14" function="internal">
        <lane id=":1_14_0" index="0" disallow="pedestrian" speed="8.48" length="7.61" shape="466.38,340.69 468.12,334.68 468.97,333.63"/>
    </edge>
    <edge id=":1_21" function="internal">
        <lane id=":1_21_0" index="0" disallow="pedestrian" speed="9.32" length="4.10" shape="461.04,330.12 460.77,329.70 457.88,327.55"/>
    </edge>
    <edge id=":1_22" function="internal">
        <lane id=":1_22_0" index="0" disallow="pedestrian" speed="8.48" length="12.36" shape="468.97,333.63 470.94,331.21 474.84,330.28 479.81,331.89"/>
    </edge>
    <edge id=":1_c0" function="crossing" crossingEdges="7 -7">
        <lane id=":1_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="480.26,326.71 474.34,338.06" outlineShape="482.04,327.64 476.11,338.98 474.80,338.44 473.68,338.28 472.75,338.50 472.01,339.11 472.56,337.13 478.49,325.79 479.57,324.00 479.67,324.92 480.13,325.99 480.92,326.89"/>
    </edge>
    <edge id=":1_c1" function="crossing" crossingEdges="3 -3">
        <lane id=":1_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="467.69,317.62 479.48,322.62" outlineShape="468.48,315.78 480.26,320.78 480.35,320.82 479.74,322.32 479.54,323.70 479.67,324.88 478.70,324.47 466.91,319.46 465.14,318.29 465.38,318.33 466.33,318.18 467.16,317.70 467.87,316.90"/>
    </edge>
    <edge id=":1_c2" function="crossing" crossingEdges="9 -9">
        <lane id=":1_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="458.89,329.90 464.91,318.61" outlineShape="457.08,329.05 463.15,317.67 464.32,318.16 465.38,318.33 466.33,318.18 467.16,317.70 467.32,317.52 466.68,319.55 460.66,330.84 460.24,331.61 458.87,330.13"/>
    </edge>
    <edge id=":1_c3" function="crossing" crossingEdges="5 -5">
        <lane id=":1_c3_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="471.44,339.50 461.97,337.94" outlineShape="471.11,341.48 461.64,339.91 461.87,337.43 461.76,335.88 462.29,335.97 471.76,337.53 473.68,338.28 472.75,338.50 472.01,339.11 471.47,340.10"/>
    </edge>
    <edge id=":1_w0" function="walkingarea">
        <lane id=":1_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.35" width="4.00" shape="471.11,341.48 473.08,341.80 475.18,340.76 476.11,338.98 474.80,338.44 473.68,338.28 472.75,338.50 472.01,339.11 471.47,340.10"/>
    </edge>
    <edge id=":1_w1" function="walkingarea">
        <lane id=":1_w1_0" index="0" allow="pedestrian" speed="2.78" length="4.18" width="4.00" shape="482.04,327.64 482.96,325.87 482.10,321.56 480.26,320.78 479.74,322.32 479.54,323.70 479.67,324.92 480.13,325.99 480.92,326.89"/>
    </edge>
    <edge id=":1_w2" function="walkingarea">
        <lane id=":1_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.32" width="4.00" shape="468.48,315.78 466.64,315.00 464.09,315.90 463.15,317.67 464.32,318.16 465.38,318.33 466.33,318.18 467.16,317.70 467.87,316.90"/>
    </edge>
    <edge id=":1_w3" function="walkingarea">
        <lane id=":1_w3_0" index="0" allow="pedestrian" speed="2.78" length="7.24" width="4.00" shape="457.13,328.96 456.19,330.73 459.67,339.59 461.64,339.91 461.87,337.43 461.71,335.20 461.16,333.25 460.21,331.55 458.87,330.13"/>
    </edge>
    <edge id=":1001_w0" function="walkingarea">
        <lane id=":1001_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.80" width="2.00" shape="247.79,816.37 245.80,816.54 262.54,815.10 260.55,815.27"/>
    </edge>
    <edge id=":1004_0" function="internal">
        <lane id=":1004_0_0" index="0" disallow="pedestrian" speed="13.89" length="14.51" shape="809.98,148.32 806.37,149.62 803.51,148.74 800.43,147.30 796.17,146.91"/>
    </edge>
    <edge id=":1004_1" function="internal">
        <lane id=":1004_1_0" index="0" disallow="pedestrian" speed="13.89" length="10.28" shape="795.75,143.74 798.56,143.33 800.46,142.83 802.22,141.94 804.59,140.38"/>
        <lane id=":1004_1_1" index="1" disallow="pedestrian" speed="13.89" length="10.28" shape="795.75,143.74 799.03,143.76 801.40,144.25 803.61,144.31 806.39,143.03"/>
    </edge>
    <edge id=":1004_c0" function="crossing" crossingEdges="1356 -1356">
        <lane id=":1004_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="802.03,140.18 809.23,150.77" outlineShape="803.69,139.06 810.88,149.64 810.94,149.73 810.88,149.64 808.22,150.91 806.93,150.94 800.26,141.14 800.94,140.82 802.13,140.10"/>
    </edge>
    <edge id=":1004_w0" function="walkingarea">
        <lane id=":1004_w0_0" index="0" allow="pedestrian" speed="2.78" length="10.00" width="4.00" shape="796.38,148.50 796.64,150.48 799.98,150.50 802.60,151.21 804.80,152.14 806.89,152.79 809.19,152.67 812.01,151.30 810.88,149.64 808.22,150.91 806.05,150.96 804.08,150.25 802.01,149.29 799.54,148.54"/>
    </edge>
    <edge id=":1004_w1" function="walkingarea">
        <lane id=":1004_w1_0" index="0" allow="pedestrian" speed="2.78" length="5.72" width="4.00" shape="803.69,139.06 802.56,137.41 795.29,140.17 795.55,142.16 797.40,141.90 798.78,141.65 799.89,141.31 800.94,140.82 802.13,140.10"/>
    </edge>
    <edge id=":1022_w0" function="walkingarea">
        <lane id=":1022_w0_0" index="0" allow="pedestrian" speed="2.78" length="11.60" width="2.00" shape="724.18,32.76 726.15,33.10 712.75,30.79 714.72,31.13"/>
    </edge>
    <edge id=":1048_0" function="internal">
        <lane id=":1048_0_0" index="0" disallow="pedestrian" speed="6.66" length="6.21" shape="835.88,273.54 833.54,271.25 831.28,270.28 830.81,270.35"/>
    </edge>
    <edge id=":1048_1" function="internal">
        <lane id=":1048_1_0" index="0" disallow="pedestrian" speed="13.89" length="22.51" shape="835.88,273.54 821.28,256.41"/>
    </edge>
    <edge id=":1048_2" function="internal">
        <lane id=":1048_2_0" index="0" disallow="pedestrian" speed="9.11" length="4.23" shape="835.88,273.54 833.72,269.90"/>
    </edge>
    <edge id=":1048_15" function="internal">
        <lane id=":1048_15_0" index="0" disallow="pedestrian" speed="6.66" length="4.43" shape="830.81,270.35 829.08,270.61 826.97,272.26"/>
    </edge>
    <edge id=":1048_16" function="internal">
        <lane id=":1048_16_0" index="0" disallow="pedestrian" speed="9.11" length="17.88" shape="833.72,269.90 832.67,268.14 832.27,263.38 834.69,259.27 839.93,255.80"/>
    </edge>
    <edge id=":1048_3" function="internal">
        <lane id=":1048_3_0" index="0" disallow="pedestrian" speed="6.29" length="5.60" shape="842.67,261.58 840.33,263.14 839.25,264.97 839.30,265.63"/>
    </edge>
    <edge id=":1048_4" function="internal">
        <lane id=":1048_4_0" index="0" disallow="pedestrian" speed="13.89" length="19.86" shape="842.67,261.58 837.49,263.98 833.99,265.80 830.90,268.19 826.97,272.26"/>
        <lane id=":1048_4_1" index="1" disallow="pedestrian" speed="13.89" length="19.86" shape="841.30,258.69 835.78,261.25 832.06,263.21 828.78,265.77 824.59,270.12"/>
    </edge>
    <edge id=":1048_6" function="internal">
        <lane id=":1048_6_0" index="0" disallow="pedestrian" speed="11.07" length="6.44" shape="841.30,258.69 835.35,260.77 835.22,260.78"/>
    </edge>
    <edge id=":1048_17" function="internal">
        <lane id=":1048_17_0" index="0" disallow="pedestrian" speed="6.29" length="4.28" shape="839.30,265.63 839.42,267.10 840.86,269.51"/>
    </edge>
    <edge id=":1048_18" function="internal">
        <lane id=":1048_18_0" index="0" disallow="pedestrian" speed="11.07" length="15.29" shape="835.22,260.78 830.03,261.09 825.34,259.63 821.28,256.41"/>
    </edge>
    <edge id=":1048_7" function="internal">
        <lane id=":1048_7_0" index="0" disallow="pedestrian" speed="8.83" length="9.51" shape="826.01,252.10 828.41,253.92 831.30,254.66 834.69,254.32 834.79,254.28"/>
    </edge>
    <edge id=":1048_8" function="internal">
        <lane id=":1048_8_0" index="0" disallow="pedestrian" speed="13.89" length="22.79" shape="826.01,252.10 840.86,269.51"/>
        <lane id=":1048_8_1" index="1" disallow="pedestrian" speed="13.89" length="22.79" shape="823.64,254.25 838.37,271.52"/>
    </edge>
    <edge id=":1048_10" function="internal">
        <lane id=":1048_10_0" index="0" disallow="pedestrian" speed="9.22" length="5.55" shape="823.64,254.25 826.58,258.40 826.71,258.85"/>
    </edge>
    <edge id=":1048_19" function="internal">
        <lane id=":1048_19_0" index="0" disallow="pedestrian" speed="8.83" length="4.02" shape="834.79,254.28 838.56,252.91"/>
    </edge>
    <edge id=":1048_20" function="internal">
        <lane id=":1048_20_0" index="0" disallow="pedestrian" speed="9.22" length="12.20" shape="826.71,258.85 827.72,262.43 827.05,266.33 824.59,270.12"/>
    </edge>
    <edge id=":1048_11" function="internal">
        <lane id=":1048_11_0" index="0" disallow="pedestrian" speed="7.24" length="6.09" shape="819.84,265.83 821.80,263.17 822.70,260.71 822.68,260.55"/>
    </edge>
    <edge id=":1048_12" function="internal">
        <lane id=":1048_12_0" index="0" disallow="pedestrian" speed="13.89" length="22.39" shape="819.84,265.83 824.53,260.93 828.20,258.03 832.37,255.79 838.56,252.91"/>
        <lane id=":1048_12_1" index="1" disallow="pedestrian" speed="13.89" length="22.39" shape="822.21,267.98 826.66,263.35 830.13,260.62 834.08,258.52 839.93,255.80"/>
    </edge>
    <edge id=":1048_14" function="internal">
        <lane id=":1048_14_0" index="0" disallow="pedestrian" speed="8.79" length="4.27" shape="822.21,267.98 825.64,265.44"/>
    </edge>
    <edge id=":1048_21" function="internal">
        <lane id=":1048_21_0" index="0" disallow="pedestrian" speed="7.24" length="4.49" shape="822.68,260.55 822.52,258.46 821.28,256.41"/>
    </edge>
    <edge id=":1048_22" function="internal">
        <lane id=":1048_22_0" index="0" disallow="pedestrian" speed="8.79" length="15.14" shape="825.64,265.44 825.85,265.28 829.76,264.98 833.93,267.06 838.37,271.52"/>
    </edge>
    <edge id=":1048_c0" function="crossing" crossingEdges="1502 -1502">
        <lane id=":1048_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="840.85,266.95 833.38,272.99" outlineShape="842.18,268.44 834.56,274.60 833.46,273.28 832.33,272.44 831.34,272.07 832.12,271.43 839.59,265.40 841.45,264.45 840.99,265.37 840.98,266.33 841.35,267.37"/>
    </edge>
    <edge id=":1048_c1" function="crossing" crossingEdges="1466 -1466">
        <lane id=":1048_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="836.07,252.32 841.55,263.89" outlineShape="837.88,251.46 843.36,263.03 843.40,263.12 843.36,263.03 842.18,263.72 841.39,264.50 840.99,265.37 840.98,266.33 839.74,264.74 834.26,253.17 834.08,252.78 835.59,252.39"/>
    </edge>
    <edge id=":1048_c2" function="crossing" crossingEdges="-1049 1049">
        <lane id=":1048_c2_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="821.45,258.97 828.54,252.49" outlineShape="820.10,257.49 827.19,251.02 828.46,252.10 829.94,252.78 831.01,252.95 820.00,263.00 820.60,261.97 821.02,260.72 821.08,259.55 820.77,258.47"/>
    </edge>
    <edge id=":1048_c3" function="crossing" crossingEdges="-1106 1106">
        <lane id=":1048_c3_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="829.49,271.85 819.99,263.28" outlineShape="828.15,273.34 818.58,264.69 819.81,263.32 820.60,261.97 820.82,261.33 821.33,261.79 830.83,270.37 832.08,272.35 831.23,272.03 830.17,272.04 829.14,272.48"/>
    </edge>
    <edge id=":1048_w0" function="walkingarea">
        <lane id=":1048_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.95" width="4.00" shape="828.15,273.34 829.64,274.68 833.08,275.80 834.64,274.54 833.46,273.28 832.33,272.44 831.23,272.03 830.17,272.04 829.14,272.48"/>
    </edge>
    <edge id=":1048_w1" function="walkingarea">
        <lane id=":1048_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.35" width="4.00" shape="842.11,268.51 843.66,267.25 844.21,264.84 843.36,263.03 842.18,263.72 841.39,264.50 840.99,265.37 840.98,266.33 841.35,267.37"/>
    </edge>
    <edge id=":1048_w2" function="walkingarea">
        <lane id=":1048_w2_0" index="0" allow="pedestrian" speed="2.78" length="6.51" width="4.00" shape="837.88,251.46 837.02,249.65 828.67,249.67 827.19,251.02 828.46,252.10 829.94,252.78 831.62,253.05 833.50,252.92 835.59,252.39"/>
    </edge>
    <edge id=":1048_w3" function="walkingarea">
        <lane id=":1048_w3_0" index="0" allow="pedestrian" speed="2.78" length="4.42" width="4.00" shape="820.10,257.49 818.62,258.84 817.17,263.42 818.65,264.76 819.81,263.32 820.60,261.97 821.02,260.72 821.08,259.55 820.77,258.47"/>
    </edge>
    <edge id=":1062_0" function="internal">
        <lane id=":1062_0_0" index="0" disallow="pedestrian" speed="6.62" length="7.21" shape="872.92,130.93 871.50,129.66 869.95,128.98 868.25,128.89 866.42,129.41"/>
    </edge>
    <edge id=":1062_1" function="internal">
        <lane id=":1062_1_0" index="0" disallow="pedestrian" speed="9.05" length="10.49" shape="872.92,130.93 871.25,128.56 870.28,126.15 870.01,123.70 870.44,121.21"/>
    </edge>
    <edge id=":1062_2" function="internal">
        <lane id=":1062_2_0" index="0" disallow="pedestrian" speed="7.62" length="3.13" shape="873.49,122.15 873.23,123.82 873.41,125.25"/>
    </edge>
    <edge id=":1062_3" function="internal">
        <lane id=":1062_3_0" index="0" disallow="pedestrian" speed="9.96" length="10.46" shape="873.49,122.15 872.49,124.43 870.97,126.41 868.95,128.06 866.42,129.41"/>
    </edge>
    <edge id=":1062_6" function="internal">
        <lane id=":1062_6_0" index="0" disallow="pedestrian" speed="7.62" length="4.13" shape="873.41,125.25 873.45,125.49 874.15,127.17 875.35,128.85"/>
    </edge>
    <edge id=":1062_4" function="internal">
        <lane id=":1062_4_0" index="0" disallow="pedestrian" speed="8.61" length="3.43" shape="865.16,126.47 867.07,125.46 868.07,124.67"/>
    </edge>
    <edge id=":1062_5" function="internal">
        <lane id=":1062_5_0" index="0" disallow="pedestrian" speed="8.14" length="2.99" shape="865.16,126.47 868.04,125.66"/>
    </edge>
    <edge id=":1062_7" function="internal">
        <lane id=":1062_7_0" index="0" disallow="pedestrian" speed="8.61" length="4.25" shape="868.07,124.67 868.58,124.25 869.71,122.84 870.44,121.21"/>
    </edge>
    <edge id=":1062_8" function="internal">
        <lane id=":1062_8_0" index="0" disallow="pedestrian" speed="8.14" length="8.31" shape="868.04,125.66 870.69,125.79 873.13,126.85 875.35,128.85"/>
    </edge>
    <edge id=":1062_c0" function="crossing" crossingEdges="1503 -1503">
        <lane id=":1062_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="875.27,126.29 870.40,130.45" outlineShape="876.57,127.81 871.70,131.97 871.63,132.04 871.04,131.31 870.33,130.85 869.57,130.57 868.78,130.48 867.93,130.59 867.72,130.66 869.10,128.93 873.97,124.77 874.85,124.01 874.85,124.30 875.03,125.16 875.37,126.03 875.88,126.92"/>
    </edge>
    <edge id=":1062_c1" function="crossing" crossingEdges="1505 -1505">
        <lane id=":1062_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="868.32,122.65 874.43,124.53" outlineShape="868.91,120.74 875.01,122.62 875.10,122.65 874.85,123.46 874.85,124.30 875.03,125.16 875.37,126.03 875.88,126.92 876.04,127.12 866.21,124.09 866.59,123.85 867.39,123.18 868.04,122.43 868.55,121.62"/>
    </edge>
    <edge id=":1062_c2" function="crossing" crossingEdges="-1063 1063">
        <lane id=":1062_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="868.88,130.10 866.37,124.21" outlineShape="867.04,130.88 864.53,124.99 864.49,124.90 864.53,124.99 865.63,124.46 866.59,123.85 867.39,123.18 867.87,122.63 868.21,123.42 870.72,129.31 871.19,131.47 871.04,131.31 870.33,130.85 869.57,130.57 868.78,130.48 867.93,130.59"/>
    </edge>
    <edge id=":1062_w0" function="walkingarea">
        <lane id=":1062_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.69" width="4.00" shape="867.04,130.88 867.83,132.72 870.18,133.27 871.70,131.97 871.04,131.31 870.33,130.85 869.57,130.57 868.78,130.48 867.93,130.59"/>
    </edge>
    <edge id=":1062_w1" function="walkingarea">
        <lane id=":1062_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.04" width="4.00" shape="876.57,127.81 878.09,126.51 876.93,123.21 875.02,122.62 874.85,123.46 874.85,124.30 875.03,125.16 875.37,126.03 875.88,126.92"/>
    </edge>
    <edge id=":1062_w2" function="walkingarea">
        <lane id=":1062_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.45" width="4.00" shape="868.91,120.74 867.00,120.15 863.75,123.15 864.53,124.99 865.63,124.46 866.59,123.85 867.39,123.18 868.04,122.43 868.55,121.62"/>
    </edge>
    <edge id=":1069_w0" function="walkingarea">
        <lane id=":1069_w0_0" index="0" allow="pedestrian" speed="2.78" length="11.60" width="2.00" shape="715.21,747.74 713.60,748.93 724.56,740.88 722.95,742.06"/>
    </edge>
    <edge id=":1073_0" function="internal">
        <lane id=":1073_0_0" index="0" disallow="pedestrian" speed="12.33" length="8.66" shape="623.84,761.09 622.72,763.42 622.30,765.37 621.60,766.97 619.65,768.25"/>
    </edge>
    <edge id=":1073_1" function="internal">
        <lane id=":1073_1_0" index="0" disallow="pedestrian" speed="9.53" length="5.07" shape="617.33,762.28 618.71,761.71 619.61,761.18 620.34,760.44 621.23,759.24"/>
    </edge>
    <edge id=":1073_c0" function="crossing" crossingEdges="-1074 1074">
        <lane id=":1073_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="618.77,759.95 624.00,763.64" outlineShape="619.92,758.31 625.15,762.01 624.16,763.77 623.65,765.31 623.53,765.76 622.84,765.28 617.61,761.58 616.53,760.21 616.75,760.79 617.56,760.47 618.15,760.19 618.61,759.90 619.00,759.53 619.42,759.02"/>
    </edge>
    <edge id=":1073_w0" function="walkingarea">
        <lane id=":1073_w0_0" index="0" allow="pedestrian" speed="2.78" length="6.58" width="4.00" shape="620.23,769.74 620.96,771.60 622.84,770.62 623.93,769.52 624.55,768.26 625.02,766.80 625.66,765.11 626.78,763.16 625.15,762.01 624.16,763.77 623.65,765.31 623.30,766.65 622.82,767.83 621.90,768.85"/>
    </edge>
    <edge id=":1073_w1" function="walkingarea">
        <lane id=":1073_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.69" width="4.00" shape="619.92,758.31 618.29,757.16 616.03,758.93 616.75,760.79 617.56,760.47 618.15,760.19 618.61,759.90 619.00,759.53 619.42,759.02"/>
    </edge>
    <edge id=":1103_0" function="internal">
        <lane id=":1103_0_0" index="0" disallow="pedestrian" speed="6.48" length="5.18" shape="770.11,637.89 768.56,635.84 766.72,634.85 766.19,634.87"/>
    </edge>
    <edge id=":1103_1" function="internal">
        <lane id=":1103_1_0" index="0" disallow="pedestrian" speed="13.89" length="25.99" shape="770.11,637.89 766.37,631.24 763.55,626.84 760.40,622.66 755.67,616.66"/>
        <lane id=":1103_1_1" index="1" disallow="pedestrian" speed="13.89" length="25.99" shape="772.91,636.35 769.10,629.57 766.22,625.08 763.01,620.80 758.19,614.69"/>
    </edge>
    <edge id=":1103_3" function="internal">
        <lane id=":1103_3_0" index="0" disallow="pedestrian" speed="13.89" length="6.37" shape="772.91,636.35 770.87,630.89 770.83,630.36"/>
    </edge>
    <edge id=":1103_4" function="internal">
        <lane id=":1103_4_0" index="0" disallow="pedestrian" speed="8.37" length="5.40" shape="772.91,636.35 771.19,631.24"/>
    </edge>
    <edge id=":1103_24" function="internal">
        <lane id=":1103_24_0" index="0" disallow="pedestrian" speed="6.48" length="4.25" shape="766.19,634.87 764.59,634.91 762.18,636.03"/>
    </edge>
    <edge id=":1103_25" function="internal">
        <lane id=":1103_25_0" index="0" disallow="pedestrian" speed="13.89" length="19.76" shape="770.83,630.36 770.42,624.88 771.56,618.32 774.29,611.22"/>
    </edge>
    <edge id=":1103_26" function="internal">
        <lane id=":1103_26_0" index="0" disallow="pedestrian" speed="8.37" length="16.37" shape="771.19,631.24 771.14,631.09 772.42,627.37 776.76,625.19 784.15,624.56"/>
    </edge>
    <edge id=":1103_5" function="internal">
        <lane id=":1103_5_0" index="0" disallow="pedestrian" speed="6.90" length="9.71" shape="784.10,627.76 778.95,628.12 775.83,629.42 775.33,630.47"/>
    </edge>
    <edge id=":1103_6" function="internal">
        <lane id=":1103_6_0" index="0" disallow="pedestrian" speed="13.89" length="23.96" shape="784.10,627.76 777.85,628.09 773.09,629.46 768.36,632.04 762.18,636.03"/>
    </edge>
    <edge id=":1103_7" function="internal">
        <lane id=":1103_7_0" index="0" disallow="pedestrian" speed="13.89" length="26.01" shape="784.10,627.76 776.54,626.85 769.69,624.36 763.58,620.31 760.97,617.59"/>
    </edge>
    <edge id=":1103_8" function="internal">
        <lane id=":1103_8_0" index="0" disallow="pedestrian" speed="9.15" length="21.08" shape="784.10,627.76 776.89,626.62 772.85,623.48 771.98,618.35 773.05,615.06"/>
    </edge>
    <edge id=":1103_27" function="internal">
        <lane id=":1103_27_0" index="0" disallow="pedestrian" speed="6.90" length="4.62" shape="775.33,630.47 774.76,631.66 775.72,634.82"/>
    </edge>
    <edge id=":1103_28" function="internal">
        <lane id=":1103_28_0" index="0" disallow="pedestrian" speed="13.89" length="4.02" shape="760.97,617.59 758.19,614.69"/>
    </edge>
    <edge id=":1103_29" function="internal">
        <lane id=":1103_29_0" index="0" disallow="pedestrian" speed="9.15" length="4.04" shape="773.05,615.06 774.29,611.22"/>
    </edge>
    <edge id=":1103_9" function="internal">
        <lane id=":1103_9_0" index="0" disallow="pedestrian" speed="6.27" length="6.77" shape="780.06,613.98 779.02,617.16 779.36,619.45 780.22,620.15"/>
    </edge>
    <edge id=":1103_10" function="internal">
        <lane id=":1103_10_0" index="0" disallow="pedestrian" speed="13.41" length="17.59" shape="780.06,613.98 777.04,621.04 775.31,626.86 774.94,630.68"/>
    </edge>
    <edge id=":1103_11" function="internal">
        <lane id=":1103_11_0" index="0" disallow="pedestrian" speed="13.89" length="28.15" shape="780.06,613.98 776.36,621.75 773.30,626.93 769.15,631.15 762.18,636.03"/>
        <lane id=":1103_11_1" index="1" disallow="pedestrian" speed="13.89" length="28.15" shape="777.17,612.60 773.71,619.90 770.86,624.77 766.98,628.75 760.45,633.34"/>
    </edge>
    <edge id=":1103_13" function="internal">
        <lane id=":1103_13_0" index="0" disallow="pedestrian" speed="9.11" length="5.06" shape="777.17,612.60 774.39,616.83"/>
    </edge>
    <edge id=":1103_30" function="internal">
        <lane id=":1103_30_0" index="0" disallow="pedestrian" speed="6.27" length="4.27" shape="780.22,620.15 781.09,620.85 784.20,621.36"/>
    </edge>
    <edge id=":1103_31" function="internal">
        <lane id=":1103_31_0" index="0" disallow="pedestrian" speed="13.41" length="4.24" shape="774.94,630.68 774.87,631.46 775.72,634.82"/>
    </edge>
    <edge id=":1103_32" function="internal">
        <lane id=":1103_32_0" index="0" disallow="pedestrian" speed="9.11" length="20.21" shape="774.39,616.83 773.06,618.86 768.52,621.29 763.56,619.90 758.19,614.69"/>
    </edge>
    <edge id=":1103_14" function="internal">
        <lane id=":1103_14_0" index="0" disallow="pedestrian" speed="6.18" length="6.66" shape="763.22,610.74 765.54,612.98 767.67,613.58 768.75,613.00"/>
    </edge>
    <edge id=":1103_15" function="internal">
        <lane id=":1103_15_0" index="0" disallow="pedestrian" speed="13.89" length="20.31" shape="763.22,610.74 767.60,615.31 772.55,618.60 778.09,620.62 780.21,620.87"/>
    </edge>
    <edge id=":1103_16" function="internal">
        <lane id=":1103_16_0" index="0" disallow="pedestrian" speed="13.89" length="27.23" shape="763.22,610.74 768.03,617.77 770.81,623.49 772.92,628.85 775.72,634.82"/>
    </edge>
    <edge id=":1103_17" function="internal">
        <lane id=":1103_17_0" index="0" disallow="pedestrian" speed="9.90" length="6.40" shape="760.70,612.71 764.09,618.14"/>
    </edge>
    <edge id=":1103_33" function="internal">
        <lane id=":1103_33_0" index="0" disallow="pedestrian" speed="6.18" length="4.22" shape="768.75,613.00 769.63,612.53 771.40,609.84"/>
    </edge>
    <edge id=":1103_34" function="internal">
        <lane id=":1103_34_0" index="0" disallow="pedestrian" speed="13.89" length="4.02" shape="780.21,620.87 784.20,621.36"/>
    </edge>
    <edge id=":1103_35" function="internal">
        <lane id=":1103_35_0" index="0" disallow="pedestrian" speed="9.90" length="17.48" shape="764.09,618.14 764.69,619.10 765.98,624.67 764.56,629.41 760.45,633.34"/>
    </edge>
    <edge id=":1103_18" function="internal">
        <lane id=":1103_18_0" index="0" disallow="pedestrian" speed="7.42" length="8.92" shape="756.99,627.95 758.79,626.04 759.17,623.52 758.13,620.39 757.88,620.01"/>
    </edge>
    <edge id=":1103_19" function="internal">
        <lane id=":1103_19_0" index="0" disallow="pedestrian" speed="13.89" length="19.69" shape="756.99,627.95 762.65,623.95 765.97,620.46 768.41,616.19 769.70,613.46"/>
        <lane id=":1103_19_1" index="1" disallow="pedestrian" speed="13.89" length="21.47" shape="758.72,630.65 764.82,626.35 768.42,622.62 771.06,618.04 772.58,614.84"/>
    </edge>
    <edge id=":1103_21" function="internal">
        <lane id=":1103_21_0" index="0" disallow="pedestrian" speed="13.89" length="27.34" shape="758.72,630.65 765.61,626.07 770.66,623.17 776.11,621.69 784.20,621.36"/>
        <lane id=":1103_21_1" index="1" disallow="pedestrian" speed="13.89" length="27.34" shape="758.72,630.65 765.50,626.68 770.66,624.87 776.21,624.43 784.15,624.56"/>
    </edge>
    <edge id=":1103_23" function="internal">
        <lane id=":1103_23_0" index="0" disallow="pedestrian" speed="9.24" length="3.94" shape="758.72,630.65 762.30,629.00"/>
    </edge>
    <edge id=":1103_36" function="internal">
        <lane id=":1103_36_0" index="0" disallow="pedestrian" speed="7.42" length="4.01" shape="757.88,620.01 755.67,616.66"/>
    </edge>
    <edge id=":1103_37" function="internal">
        <lane id=":1103_37_0" index="0" disallow="pedestrian" speed="13.89" length="4.00" shape="769.70,613.46 771.40,609.84"/>
        <lane id=":1103_37_1" index="1" disallow="pedestrian" speed="13.89" length="4.00" shape="772.58,614.84 774.29,611.22"/>
    </edge>
    <edge id=":1103_38" function="internal">
        <lane id=":1103_38_0" index="0" disallow="pedestrian" speed="9.24" length="16.36" shape="762.30,629.00 763.87,628.28 768.42,628.19 772.37,630.37 775.72,634.82"/>
    </edge>
    <edge id=":1103_c0" function="crossing" crossingEdges="1644 -1644">
        <lane id=":1103_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="776.17,632.29 767.74,636.90" outlineShape="777.13,634.05 768.70,638.66 767.99,637.61 767.19,636.90 766.29,636.52 765.31,636.47 765.14,636.51 766.78,635.15 775.21,630.54 777.54,630.45 776.72,631.37 776.58,632.57"/>
    </edge>
    <edge id=":1103_c1" function="crossing" crossingEdges="1614 -1614">
        <lane id=":1103_c1_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="782.23,619.73 782.08,629.32" outlineShape="784.23,619.76 784.08,629.36 784.08,629.46 784.08,629.36 781.22,629.44 780.07,629.64 780.08,629.29 780.23,619.69 780.77,617.57 780.99,618.45 781.65,619.16 782.73,619.59"/>
    </edge>
    <edge id=":1103_c2" function="crossing" crossingEdges="1660 -1660">
        <lane id=":1103_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="769.09,610.95 780.64,616.47" outlineShape="769.96,609.15 781.50,614.67 781.59,614.71 780.92,616.20 780.74,617.46 780.99,618.45 781.61,619.11 779.78,618.28 768.23,612.76 766.52,611.51 767.46,611.65 768.35,611.31 769.18,610.47"/>
    </edge>
    <edge id=":1103_c3" function="crossing" crossingEdges="1610 -1610">
        <lane id=":1103_c3_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="755.64,619.22 765.72,611.32" outlineShape="754.41,617.65 764.48,609.75 765.53,610.87 766.52,611.51 767.46,611.65 768.35,611.31 766.95,612.90 756.88,620.80 756.60,621.01 755.91,619.76"/>
    </edge>
    <edge id=":1103_c4" function="crossing" crossingEdges="-1104 1104">
        <lane id=":1103_c4_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="764.73,636.29 757.81,625.53" outlineShape="763.05,637.37 756.13,626.61 757.06,625.73 757.50,624.60 757.46,623.23 757.41,623.09 759.49,624.44 766.41,635.21 767.36,637.05 767.19,636.90 766.29,636.52 765.31,636.47 764.22,636.76"/>
    </edge>
    <edge id=":1103_w0" function="walkingarea">
        <lane id=":1103_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.41" width="4.00" shape="763.05,637.37 764.13,639.06 766.95,639.62 768.70,638.66 767.99,637.61 767.19,636.90 766.29,636.52 765.31,636.47 764.22,636.76"/>
    </edge>
    <edge id=":1103_w1" function="walkingarea">
        <lane id=":1103_w1_0" index="0" allow="pedestrian" speed="2.78" length="5.33" width="4.00" shape="777.13,634.05 778.88,633.09 784.05,631.36 784.08,629.36 781.22,629.44 779.04,629.81 777.54,630.45 776.72,631.37 776.58,632.57"/>
    </edge>
    <edge id=":1103_w2" function="walkingarea">
        <lane id=":1103_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.51" width="4.00" shape="784.23,619.76 784.26,617.76 783.31,615.53 781.50,614.67 780.92,616.20 780.74,617.46 780.99,618.45 781.65,619.16 782.73,619.59"/>
    </edge>
    <edge id=":1103_w3" function="walkingarea">
        <lane id=":1103_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.36" width="4.00" shape="769.96,609.15 768.15,608.29 766.06,608.52 764.48,609.75 765.53,610.87 766.52,611.51 767.46,611.65 768.35,611.31 769.18,610.47"/>
    </edge>
    <edge id=":1103_w4" function="walkingarea">
        <lane id=":1103_w4_0" index="0" allow="pedestrian" speed="2.78" length="5.64" width="4.00" shape="754.41,617.65 752.84,618.88 755.04,624.93 756.13,626.61 757.06,625.73 757.50,624.60 757.46,623.23 756.93,621.62 755.91,619.76"/>
    </edge>
    <edge id=":1117_0" function="internal">
        <lane id=":1117_0_0" index="0" disallow="pedestrian" speed="8.55" length="18.30" shape="514.21,900.45 512.18,904.50 509.03,906.58 504.75,906.71 499.34,904.87"/>
    </edge>
    <edge id=":1117_1" function="internal">
        <lane id=":1117_1_0" index="0" disallow="pedestrian" speed="6.35" length="5.29" shape="500.71,901.98 503.27,902.77 505.36,902.48 505.74,902.15"/>
        <lane id=":1117_1_1" index="1" disallow="pedestrian" speed="7.18" length="8.05" shape="500.71,901.98 504.57,903.34 507.59,903.39 508.40,902.93"/>
    </edge>
    <edge id=":1117_3" function="internal">
        <lane id=":1117_3_0" index="0" disallow="pedestrian" speed="6.35" length="4.29" shape="505.74,902.15 506.95,901.11 508.07,898.66"/>
        <lane id=":1117_3_1" index="1" disallow="pedestrian" speed="7.18" length="4.50" shape="508.40,902.93 509.78,902.13 511.14,899.56"/>
    </edge>
    <edge id=":1117_c0" function="crossing" crossingEdges="-1118 1118">
        <lane id=":1117_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="505.97,900.14 515.19,902.82" outlineShape="506.44,898.19 515.84,900.93 516.13,905.18 517.67,901.46 515.75,900.90 514.63,904.74 505.41,902.06 503.54,901.08 503.71,901.10 504.64,900.88 505.42,900.33 506.05,899.44"/>
    </edge>
    <edge id=":1117_w0" function="walkingarea">
        <lane id=":1117_w0_0" index="0" allow="pedestrian" speed="2.78" length="13.06" width="4.00" shape="498.66,906.32 497.80,908.13 502.73,910.01 507.01,910.69 510.65,910.18 513.63,908.47 515.97,905.56 517.67,901.46 515.75,900.90 514.31,904.34 512.31,906.77 509.75,908.18 506.62,908.58 502.92,907.96"/>
    </edge>
    <edge id=":1117_w1" function="walkingarea">
        <lane id=":1117_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.51" width="4.00" shape="506.53,898.22 504.61,897.66 502.24,898.72 501.39,900.53 502.62,900.98 503.71,901.10 504.64,900.88 505.42,900.33 506.05,899.44"/>
    </edge>
    <edge id=":116_0" function="internal">
        <lane id=":116_0_0" index="0" disallow="pedestrian" speed="8.48" length="4.42" shape="419.07,472.87 417.41,473.28 415.80,474.26 415.22,474.85"/>
    </edge>
    <edge id=":116_1" function="internal">
        <lane id=":116_1_0" index="0" disallow="pedestrian" speed="13.00" length="13.26" shape="419.07,472.87 415.12,472.65 411.24,471.46 407.43,469.30 406.76,468.74"/>
        <lane id=":116_1_1" index="1" disallow="pedestrian" speed="11.98" length="10.58" shape="418.85,469.68 415.60,469.48 412.36,468.45 409.13,466.58 408.99,466.46"/>
    </edge>
    <edge id=":116_7" function="internal">
        <lane id=":116_7_0" index="0" disallow="pedestrian" speed="8.48" length="4.04" shape="415.22,474.85 414.23,475.84 412.70,477.99"/>
    </edge>
    <edge id=":116_8" function="internal">
        <lane id=":116_8_0" index="0" disallow="pedestrian" speed="13.00" length="4.01" shape="406.76,468.74 403.68,466.17"/>
        <lane id=":116_8_1" index="1" disallow="pedestrian" speed="11.98" length="4.01" shape="408.99,466.46 405.92,463.87"/>
    </edge>
    <edge id=":116_3" function="internal">
        <lane id=":116_3_0" index="0" disallow="pedestrian" speed="10.86" length="7.77" shape="408.15,461.58 410.83,463.85 413.47,465.43 414.59,465.81"/>
    </edge>
    <edge id=":116_4" function="internal">
        <lane id=":116_4_0" index="0" disallow="pedestrian" speed="9.29" length="12.19" shape="408.15,461.58 410.82,464.99 412.01,468.58 411.73,472.36 411.61,472.63"/>
    </edge>
    <edge id=":116_9" function="internal">
        <lane id=":116_9_0" index="0" disallow="pedestrian" speed="10.86" length="4.14" shape="414.59,465.81 416.07,466.31 418.64,466.49"/>
    </edge>
    <edge id=":116_10" function="internal">
        <lane id=":116_10_0" index="0" disallow="pedestrian" speed="9.29" length="4.04" shape="411.61,472.63 409.97,476.32"/>
    </edge>
    <edge id=":116_5" function="internal">
        <lane id=":116_5_0" index="0" disallow="pedestrian" speed="6.49" length="3.00" shape="404.53,472.96 405.34,471.13 405.41,470.13"/>
    </edge>
    <edge id=":116_6" function="internal">
        <lane id=":116_6_0" index="0" disallow="pedestrian" speed="10.97" length="10.44" shape="407.25,474.64 409.74,471.24 412.47,468.74 414.70,467.55"/>
    </edge>
    <edge id=":116_11" function="internal">
        <lane id=":116_11_0" index="0" disallow="pedestrian" speed="6.49" length="4.48" shape="405.41,470.13 405.47,469.39 404.92,467.74 403.68,466.17"/>
    </edge>
    <edge id=":116_12" function="internal">
        <lane id=":116_12_0" index="0" disallow="pedestrian" speed="10.97" length="4.11" shape="414.70,467.55 415.44,467.16 418.64,466.49"/>
    </edge>
    <edge id=":116_c0" function="crossing" crossingEdges="167 -167">
        <lane id=":116_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="416.54,465.02 417.18,474.60" outlineShape="418.54,464.89 419.17,474.47 418.33,474.64 417.48,475.03 416.63,475.64 415.78,476.48 415.33,477.03 414.47,464.10 415.55,464.52 417.06,464.85"/>
    </edge>
    <edge id=":116_c1" function="crossing" crossingEdges="-117 117">
        <lane id=":116_c1_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="404.00,468.71 410.70,461.83" outlineShape="402.57,467.31 409.27,460.44 410.88,461.88 412.38,462.98 412.13,463.23 405.43,470.10 403.57,471.30 403.82,470.41 403.83,469.60 403.62,468.81 403.20,468.05"/>
    </edge>
    <edge id=":116_c2" function="crossing" crossingEdges="163 -163">
        <lane id=":116_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="415.11,477.13 404.21,470.42" outlineShape="414.06,478.83 403.16,472.12 403.60,471.25 403.82,470.41 403.83,469.60 403.62,468.81 403.20,468.05 405.26,468.71 416.16,475.43 416.58,475.69 415.78,476.48 414.92,477.55"/>
    </edge>
    <edge id=":116_w0" function="walkingarea">
        <lane id=":116_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.88" width="4.00" shape="414.06,478.83 415.76,479.88 419.31,476.46 419.17,474.47 418.33,474.64 417.48,475.03 416.63,475.64 415.78,476.48 414.92,477.55"/>
    </edge>
    <edge id=":116_w1" function="walkingarea">
        <lane id=":116_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.18" width="4.00" shape="418.54,464.89 418.40,462.89 410.66,459.00 409.27,460.44 410.88,461.88 412.46,463.04 414.02,463.92 415.55,464.52 417.06,464.85"/>
    </edge>
    <edge id=":116_w2" function="walkingarea">
        <lane id=":116_w2_0" index="0" allow="pedestrian" speed="2.78" length="2.75" width="4.00" shape="402.57,467.31 401.17,468.75 401.46,471.07 403.16,472.12 403.60,471.25 403.82,470.41 403.83,469.60 403.62,468.81 403.20,468.05"/>
    </edge>
    <edge id=":120_0" function="internal">
        <lane id=":120_0_0" index="0" disallow="pedestrian" speed="9.10" length="8.57" shape="627.55,274.09 626.39,269.64 624.94,266.34 624.71,266.06"/>
    </edge>
    <edge id=":120_1" function="internal">
        <lane id=":120_1_0" index="0" disallow="pedestrian" speed="13.89" length="25.29" shape="627.55,274.09 626.93,265.24 628.67,258.61 631.97,252.99 633.71,250.49"/>
    </edge>
    <edge id=":120_2" function="internal">
        <lane id=":120_2_0" index="0" disallow="pedestrian" speed="8.82" length="7.73" shape="630.69,273.46 630.32,266.84 630.80,265.86"/>
    </edge>
    <edge id=":120_14" function="internal">
        <lane id=":120_14_0" index="0" disallow="pedestrian" speed="9.10" length="4.65" shape="624.71,266.06 623.20,264.21 621.16,263.22"/>
    </edge>
    <edge id=":120_15" function="internal">
        <lane id=":120_15_0" index="0" disallow="pedestrian" speed="13.89" length="4.00" shape="633.71,250.49 635.99,247.20"/>
    </edge>
    <edge id=":120_16" function="internal">
        <lane id=":120_16_0" index="0" disallow="pedestrian" speed="8.82" length="15.33" shape="630.80,265.86 632.37,262.62 636.84,260.82 643.72,261.43"/>
    </edge>
    <edge id=":120_3" function="internal">
        <lane id=":120_3_0" index="0" disallow="pedestrian" speed="6.69" length="8.16" shape="642.33,267.67 638.05,267.16 635.21,267.84 634.65,268.58"/>
    </edge>
    <edge id=":120_4" function="internal">
        <lane id=":120_4_0" index="0" disallow="pedestrian" speed="13.89" length="21.68" shape="642.33,267.67 621.16,263.22"/>
        <lane id=":120_4_1" index="1" disallow="pedestrian" speed="13.89" length="21.68" shape="643.02,264.55 621.75,260.08"/>
    </edge>
    <edge id=":120_6" function="internal">
        <lane id=":120_6_0" index="0" disallow="pedestrian" speed="9.09" length="4.65" shape="643.02,264.55 638.67,262.91"/>
    </edge>
    <edge id=":120_17" function="internal">
        <lane id=":120_17_0" index="0" disallow="pedestrian" speed="6.69" length="4.53" shape="634.65,268.58 633.80,269.73 633.83,272.83"/>
    </edge>
    <edge id=":120_18" function="internal">
        <lane id=":120_18_0" index="0" disallow="pedestrian" speed="9.09" length="19.09" shape="638.67,262.91 636.57,262.12 633.25,258.42 633.05,253.45 635.99,247.20"/>
    </edge>
    <edge id=":120_7" function="internal">
        <lane id=":120_7_0" index="0" disallow="pedestrian" speed="6.22" length="6.14" shape="641.34,250.71 640.06,253.44 640.14,255.62 640.77,256.32"/>
    </edge>
    <edge id=":120_8" function="internal">
        <lane id=":120_8_0" index="0" disallow="pedestrian" speed="13.89" length="20.25" shape="641.34,250.71 637.19,256.91 634.44,261.76 633.27,266.61 633.47,268.82"/>
    </edge>
    <edge id=":120_9" function="internal">
        <lane id=":120_9_0" index="0" disallow="pedestrian" speed="11.55" length="8.08" shape="638.67,248.96 634.49,254.42 633.58,255.21"/>
    </edge>
    <edge id=":120_19" function="internal">
        <lane id=":120_19_0" index="0" disallow="pedestrian" speed="6.22" length="4.26" shape="640.77,256.32 641.60,257.24 644.42,258.30"/>
    </edge>
    <edge id=":120_20" function="internal">
        <lane id=":120_20_0" index="0" disallow="pedestrian" speed="13.89" length="4.02" shape="633.47,268.82 633.83,272.83"/>
    </edge>
    <edge id=":120_21" function="internal">
        <lane id=":120_21_0" index="0" disallow="pedestrian" speed="11.55" length="13.31" shape="633.58,255.21 630.28,258.09 626.03,259.98 621.75,260.08"/>
    </edge>
    <edge id=":120_10" function="internal">
        <lane id=":120_10_0" index="0" disallow="pedestrian" speed="9.92" length="11.56" shape="622.91,253.78 626.66,253.92 630.09,252.86 633.20,250.63 633.45,250.32"/>
    </edge>
    <edge id=":120_11" function="internal">
        <lane id=":120_11_0" index="0" disallow="pedestrian" speed="13.89" length="21.92" shape="622.91,253.78 644.42,258.30"/>
        <lane id=":120_11_1" index="1" disallow="pedestrian" speed="13.89" length="21.92" shape="622.33,256.93 643.72,261.43"/>
    </edge>
    <edge id=":120_13" function="internal">
        <lane id=":120_13_0" index="0" disallow="pedestrian" speed="11.30" length="4.08" shape="622.33,256.93 626.11,258.45"/>
    </edge>
    <edge id=":120_22" function="internal">
        <lane id=":120_22_0" index="0" disallow="pedestrian" speed="9.92" length="4.02" shape="633.45,250.32 635.99,247.20"/>
    </edge>
    <edge id=":120_23" function="internal">
        <lane id=":120_23_0" index="0" disallow="pedestrian" speed="11.30" length="16.72" shape="626.11,258.45 626.28,258.52 629.51,261.70 632.03,266.47 633.83,272.83"/>
    </edge>
    <edge id=":120_c0" function="crossing" crossingEdges="-123 123">
        <lane id=":120_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="635.00,270.55 625.59,272.45" outlineShape="635.39,272.51 625.98,274.41 625.34,271.64 624.99,270.53 625.19,270.49 634.60,268.59 636.82,269.13 636.54,269.20 635.68,269.94 635.30,271.04"/>
    </edge>
    <edge id=":120_c1" function="crossing" crossingEdges="352 -352">
        <lane id=":120_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="642.82,256.31 640.02,268.80" outlineShape="644.77,256.74 641.98,269.23 639.69,268.85 637.96,268.84 638.07,268.36 640.87,255.87 641.72,253.98 641.87,254.92 642.42,255.70 643.39,256.30"/>
    </edge>
    <edge id=":120_c2" function="crossing" crossingEdges="310 -310">
        <lane id=":120_c2_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="633.55,248.00 641.59,253.26" outlineShape="634.65,246.33 642.68,251.59 642.00,252.86 641.72,253.98 641.87,254.92 642.42,255.70 640.49,254.93 632.46,249.67 632.06,249.42 633.03,248.47"/>
    </edge>
    <edge id=":120_c3" function="crossing" crossingEdges="-121 121">
        <lane id=":120_c3_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="622.84,265.16 625.17,252.57" outlineShape="620.87,264.80 623.20,252.21 625.40,252.40 627.28,252.14 624.25,268.53 623.80,267.51 622.91,266.14 621.93,265.23"/>
    </edge>
    <edge id=":120_w0" function="walkingarea">
        <lane id=":120_w0_0" index="0" allow="pedestrian" speed="2.78" length="6.67" width="4.00" shape="620.87,264.80 620.51,266.76 624.02,274.80 625.98,274.41 625.34,271.64 624.61,269.34 623.80,267.51 622.91,266.14 621.93,265.23"/>
    </edge>
    <edge id=":120_w1" function="walkingarea">
        <lane id=":120_w1_0" index="0" allow="pedestrian" speed="2.78" length="4.57" width="4.00" shape="635.39,272.51 637.35,272.12 641.54,271.19 641.98,269.23 639.69,268.85 637.87,268.84 636.54,269.20 635.68,269.94 635.30,271.04"/>
    </edge>
    <edge id=":120_w2" function="walkingarea">
        <lane id=":120_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.36" width="4.00" shape="644.77,256.74 645.21,254.79 644.35,252.68 642.68,251.59 642.00,252.86 641.72,253.98 641.87,254.92 642.42,255.70 643.39,256.30"/>
    </edge>
    <edge id=":120_w3" function="walkingarea">
        <lane id=":120_w3_0" index="0" allow="pedestrian" speed="2.78" length="7.91" width="4.00" shape="634.65,246.33 632.98,245.23 623.56,250.24 623.20,252.21 625.40,252.40 627.48,252.11 629.45,251.37 631.30,250.15 633.03,248.47"/>
    </edge>
    <edge id=":1219_w0" function="walkingarea">
        <lane id=":1219_w0_0" index="0" allow="pedestrian" speed="2.78" length="11.60" width="2.00" shape="599.83,865.01 598.39,866.40 608.20,856.98 606.76,858.36"/>
    </edge>
    <edge id=":1224_0" function="internal">
        <lane id=":1224_0_0" index="0" disallow="pedestrian" speed="6.39" length="3.38" shape="382.03,998.15 380.08,997.32 378.81,997.27"/>
    </edge>
    <edge id=":1224_1" function="internal">
        <lane id=":1224_1_0" index="0" disallow="pedestrian" speed="9.51" length="9.12" shape="383.68,995.40 379.97,992.85 377.39,990.31 376.89,989.44"/>
    </edge>
    <edge id=":1224_8" function="internal">
        <lane id=":1224_8_0" index="0" disallow="pedestrian" speed="6.39" length="4.47" shape="378.81,997.27 378.27,997.25 376.60,997.95 375.08,999.42"/>
    </edge>
    <edge id=":1224_9" function="internal">
        <lane id=":1224_9_0" index="0" disallow="pedestrian" speed="9.51" length="4.42" shape="376.89,989.44 375.95,987.79 375.62,985.30"/>
    </edge>
    <edge id=":1224_2" function="internal">
        <lane id=":1224_2_0" index="0" disallow="pedestrian" speed="7.42" length="3.72" shape="381.99,985.92 382.04,988.02 382.52,989.56"/>
    </edge>
    <edge id=":1224_3" function="internal">
        <lane id=":1224_3_0" index="0" disallow="pedestrian" speed="13.89" length="14.65" shape="381.99,985.92 381.26,990.37 380.02,993.26 378.03,995.86 375.08,999.42"/>
        <lane id=":1224_3_1" index="1" disallow="pedestrian" speed="13.89" length="14.65" shape="378.81,985.61 378.14,989.53 376.99,992.05 375.19,994.31 372.56,997.45"/>
    </edge>
    <edge id=":1224_10" function="internal">
        <lane id=":1224_10_0" index="0" disallow="pedestrian" speed="7.42" length="4.25" shape="382.52,989.56 382.61,989.84 383.70,991.39 385.32,992.66"/>
    </edge>
    <edge id=":1224_5" function="internal">
        <lane id=":1224_5_0" index="0" disallow="pedestrian" speed="13.62" length="11.00" shape="367.53,993.50 369.51,991.22 370.94,989.63 371.90,987.84 372.44,984.99"/>
        <lane id=":1224_5_1" index="1" disallow="pedestrian" speed="13.89" length="11.00" shape="370.05,995.47 372.35,992.77 373.97,990.84 375.02,988.68 375.62,985.30"/>
    </edge>
    <edge id=":1224_7" function="internal">
        <lane id=":1224_7_0" index="0" disallow="pedestrian" speed="9.20" length="4.96" shape="370.05,995.47 373.40,992.24 373.67,992.12"/>
    </edge>
    <edge id=":1224_11" function="internal">
        <lane id=":1224_11_0" index="0" disallow="pedestrian" speed="9.20" length="12.32" shape="373.67,992.12 377.06,990.69 381.04,990.83 385.32,992.66"/>
    </edge>
    <edge id=":1224_c0" function="crossing" crossingEdges="1681 -1681">
        <lane id=":1224_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="384.44,990.26 379.49,998.49" outlineShape="386.15,991.29 381.20,999.52 381.15,999.60 381.20,999.52 380.28,999.07 379.40,998.86 378.57,998.89 377.78,999.16 377.07,999.65 377.77,997.46 382.72,989.23 383.64,987.70 383.72,988.20 384.06,989.11 384.57,989.94 385.27,990.66"/>
    </edge>
    <edge id=":1224_c1" function="crossing" crossingEdges="-1225 1225">
        <lane id=":1224_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="370.65,986.82 383.39,988.06" outlineShape="370.75,984.82 383.59,986.07 383.56,987.18 383.72,988.20 384.06,989.11 384.57,989.94 384.84,990.21 369.62,988.73 370.08,988.02 370.55,986.70"/>
    </edge>
    <edge id=":1224_c2" function="crossing" crossingEdges="1677 -1677">
        <lane id=":1224_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="377.57,998.84 367.50,990.94" outlineShape="376.34,1000.41 366.27,992.51 367.54,991.03 368.59,989.94 368.96,989.54 368.74,989.36 378.81,997.27 380.25,999.06 379.40,998.86 378.57,998.89 377.78,999.16 377.04,999.67"/>
    </edge>
    <edge id=":1224_w0" function="walkingarea">
        <lane id=":1224_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.83" width="4.00" shape="376.34,1000.41 377.91,1001.65 380.17,1001.23 381.20,999.52 380.28,999.07 379.40,998.86 378.57,998.89 377.78,999.16 377.04,999.67"/>
    </edge>
    <edge id=":1224_w1" function="walkingarea">
        <lane id=":1224_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="386.15,991.29 387.18,989.58 385.58,986.27 383.59,986.07 383.56,987.18 383.72,988.20 384.06,989.11 384.57,989.94 385.27,990.66"/>
    </edge>
    <edge id=":1224_w2" function="walkingarea">
        <lane id=":1224_w2_0" index="0" allow="pedestrian" speed="2.78" length="5.32" width="4.00" shape="370.85,984.83 368.86,984.64 364.70,991.27 366.27,992.51 367.54,991.03 368.59,989.94 369.43,989.02 370.08,988.02 370.55,986.70"/>
    </edge>
    <edge id=":1230_w0" function="walkingarea">
        <lane id=":1230_w0_0" index="0" allow="pedestrian" speed="2.78" length="11.60" width="2.00" shape="1.40,681.19 1.84,679.23 -1.14,692.50 -0.70,690.55"/>
    </edge>
    <edge id=":1240_w0" function="walkingarea">
        <lane id=":1240_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.40" width="2.00" shape="149.80,823.10 147.88,823.65 157.88,820.81 155.96,821.36"/>
    </edge>
    <edge id=":1250_w0" function="walkingarea">
        <lane id=":1250_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.40" width="2.00" shape="114.72,591.03 116.71,590.85 106.35,591.77 108.34,591.59"/>
    </edge>
    <edge id=":126_0" function="internal">
        <lane id=":126_0_0" index="0" disallow="pedestrian" speed="13.89" length="24.74" shape="675.81,473.53 670.61,477.33 666.50,480.73 661.73,483.77 654.54,486.45"/>
        <lane id=":126_0_1" index="1" disallow="pedestrian" speed="13.89" length="24.74" shape="675.81,473.53 670.43,476.86 665.95,479.23 660.87,481.21 653.68,483.37"/>
    </edge>
    <edge id=":126_2" function="internal">
        <lane id=":126_2_0" index="0" disallow="pedestrian" speed="8.48" length="5.15" shape="675.81,473.53 671.08,475.57"/>
    </edge>
    <edge id=":126_7" function="internal">
        <lane id=":126_7_0" index="0" disallow="pedestrian" speed="8.48" length="16.68" shape="671.08,475.57 670.28,475.92 666.11,475.26 663.29,471.55 661.83,464.78"/>
    </edge>
    <edge id=":126_3" function="internal">
        <lane id=":126_3_0" index="0" disallow="pedestrian" speed="6.18" length="10.93" shape="665.01,464.48 665.75,467.64 667.23,469.30 669.44,469.46 672.40,468.11"/>
    </edge>
    <edge id=":126_4" function="internal">
        <lane id=":126_4_0" index="0" disallow="pedestrian" speed="11.05" length="24.22" shape="665.01,464.48 664.85,471.41 662.90,476.86 659.18,480.85 653.68,483.37"/>
    </edge>
    <edge id=":126_5" function="internal">
        <lane id=":126_5_0" index="0" disallow="pedestrian" speed="10.01" length="15.68" shape="652.82,480.28 657.21,478.25 660.17,474.99 661.71,470.50 661.75,468.81"/>
    </edge>
    <edge id=":126_6" function="internal">
        <lane id=":126_6_0" index="0" disallow="pedestrian" speed="13.89" length="23.43" shape="652.82,480.28 658.82,478.55 663.38,476.88 667.98,474.54 674.11,470.82"/>
    </edge>
    <edge id=":126_8" function="internal">
        <lane id=":126_8_0" index="0" disallow="pedestrian" speed="10.01" length="4.03" shape="661.75,468.81 661.83,464.78"/>
    </edge>
    <edge id=":126_c0" function="crossing" crossingEdges="273 -273">
        <lane id=":126_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="669.85,467.83 674.98,475.95" outlineShape="671.55,466.76 676.67,474.88 673.37,477.15 673.28,477.01 668.16,468.89 667.38,466.93 668.09,467.56 669.02,467.74 670.17,467.47"/>
    </edge>
    <edge id=":126_c1" function="crossing" crossingEdges="-127 127">
        <lane id=":126_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="660.42,466.92 666.80,466.32" outlineShape="660.24,464.93 666.61,464.33 666.88,465.85 667.38,466.93 668.09,467.56 669.02,467.74 666.98,468.31 660.61,468.92 660.24,468.95 660.31,468.46"/>
    </edge>
    <edge id=":126_c2" function="crossing" crossingEdges="281 -281">
        <lane id=":126_c2_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="656.89,487.45 654.31,478.21" outlineShape="654.97,487.99 652.36,478.65 655.08,477.67 656.04,476.96 658.77,486.73"/>
    </edge>
    <edge id=":126_w0" function="walkingarea">
        <lane id=":126_w0_0" index="0" allow="pedestrian" speed="2.78" length="16.44" width="4.00" shape="654.97,487.99 655.50,489.92 659.91,488.37 663.67,486.45 667.06,484.24 670.35,481.81 673.82,479.23 677.73,476.57 676.67,474.88 672.18,477.96 668.99,480.53 666.38,482.69 663.64,484.58 660.07,486.31"/>
    </edge>
    <edge id=":126_w1" function="walkingarea">
        <lane id=":126_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.36" width="4.00" shape="671.55,466.76 670.48,465.07 668.60,464.14 666.61,464.33 666.88,465.85 667.38,466.93 668.09,467.56 669.02,467.74 670.17,467.47"/>
    </edge>
    <edge id=":126_w2" function="walkingarea">
        <lane id=":126_w2_0" index="0" allow="pedestrian" speed="2.78" length="9.94" width="4.00" shape="660.24,464.93 658.24,465.12 651.85,476.82 652.39,478.74 655.08,477.67 657.22,476.10 658.81,474.05 659.84,471.50 660.31,468.46"/>
    </edge>
    <edge id=":1355_w0" function="walkingarea">
        <lane id=":1355_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.80" width="2.00" shape="873.16,107.30 874.28,108.96 864.84,95.06 865.96,96.72"/>
    </edge>
    <edge id=":1465_0" function="internal">
        <lane id=":1465_0_0" index="0" disallow="pedestrian" speed="9.14" length="22.64" shape="935.35,199.00 939.62,205.17 941.04,210.34 939.61,214.53 935.32,217.73"/>
        <lane id=":1465_0_1" index="1" disallow="pedestrian" speed="8.50" length="19.40" shape="935.35,199.00 938.73,204.04 939.62,208.36 938.03,211.96 933.95,214.83"/>
    </edge>
    <edge id=":1465_2" function="internal">
        <lane id=":1465_2_0" index="0" disallow="pedestrian" speed="6.27" length="5.72" shape="931.21,209.05 933.59,207.48 934.67,205.62 934.60,204.91"/>
    </edge>
    <edge id=":1465_3" function="internal">
        <lane id=":1465_3_0" index="0" disallow="pedestrian" speed="6.27" length="4.28" shape="934.60,204.91 934.45,203.49 932.92,201.08"/>
    </edge>
    <edge id=":1465_c0" function="crossing" crossingEdges="-1503 1503">
        <lane id=":1465_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="933.00,203.64 937.87,199.48" outlineShape="931.63,202.19 936.64,197.90 940.19,200.12 938.09,196.66 936.57,197.96 939.17,201.00 934.30,205.16 932.48,206.15 932.91,205.25 932.90,204.29 932.50,203.25"/>
    </edge>
    <edge id=":1465_w0" function="walkingarea">
        <lane id=":1465_w0_0" index="0" allow="pedestrian" speed="2.78" length="15.22" width="4.00" shape="936.01,219.17 936.86,220.98 939.87,218.40 941.61,214.50 942.20,209.83 941.74,204.94 940.34,200.36 938.09,196.66 936.57,197.96 940.09,202.69 942.17,206.94 942.80,210.72 941.98,214.02 939.72,216.83"/>
    </edge>
    <edge id=":1465_w1" function="walkingarea">
        <lane id=":1465_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.49" width="4.00" shape="931.70,202.12 930.18,203.42 929.67,205.80 930.53,207.60 931.72,206.90 932.51,206.12 932.91,205.25 932.90,204.29 932.50,203.25"/>
    </edge>
    <edge id=":1501_w0" function="walkingarea">
        <lane id=":1501_w0_0" index="0" allow="pedestrian" speed="2.78" length="11.60" width="2.00" shape="914.01,372.76 912.46,374.02 923.03,365.47 921.48,366.73"/>
    </edge>
    <edge id=":1504_w0" function="walkingarea">
        <lane id=":1504_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.40" width="2.00" shape="912.53,0.94 914.44,1.53 904.50,-1.53 906.41,-0.94"/>
    </edge>
    <edge id=":152_0" function="internal">
        <lane id=":152_0_0" index="0" disallow="pedestrian" speed="13.89" length="25.35" shape="776.76,327.88 771.07,333.13 766.10,335.96 761.08,337.98 755.24,340.80"/>
    </edge>
    <edge id=":152_1" function="internal">
        <lane id=":152_1_0" index="0" disallow="pedestrian" speed="9.69" length="4.78" shape="774.38,325.74 770.64,328.71"/>
    </edge>
    <edge id=":152_7" function="internal">
        <lane id=":152_7_0" index="0" disallow="pedestrian" speed="9.69" length="17.17" shape="770.64,328.71 769.99,329.22 765.35,330.24 760.45,328.79 755.29,324.87"/>
    </edge>
    <edge id=":152_2" function="internal">
        <lane id=":152_2_0" index="0" disallow="pedestrian" speed="7.84" length="9.90" shape="757.53,322.58 760.50,324.67 763.50,325.17 766.55,324.10"/>
    </edge>
    <edge id=":152_3" function="internal">
        <lane id=":152_3_0" index="0" disallow="pedestrian" speed="9.10" length="18.55" shape="757.53,322.58 761.47,327.70 762.40,332.44 760.33,336.81 758.42,338.30"/>
    </edge>
    <edge id=":152_8" function="internal">
        <lane id=":152_8_0" index="0" disallow="pedestrian" speed="7.84" length="4.07" shape="766.55,324.10 769.63,321.45"/>
    </edge>
    <edge id=":152_9" function="internal">
        <lane id=":152_9_0" index="0" disallow="pedestrian" speed="9.10" length="4.04" shape="758.42,338.30 755.24,340.80"/>
    </edge>
    <edge id=":152_4" function="internal">
        <lane id=":152_4_0" index="0" disallow="pedestrian" speed="6.26" length="5.76" shape="752.05,335.25 754.30,333.48 755.23,331.54 755.08,330.82"/>
    </edge>
    <edge id=":152_5" function="internal">
        <lane id=":152_5_0" index="0" disallow="pedestrian" speed="13.89" length="23.03" shape="752.05,335.25 757.82,331.91 761.66,329.37 765.09,326.32 769.63,321.45"/>
        <lane id=":152_5_1" index="1" disallow="pedestrian" speed="13.89" length="23.03" shape="753.64,338.03 759.68,334.53 763.68,331.87 767.26,328.69 772.01,323.60"/>
    </edge>
    <edge id=":152_10" function="internal">
        <lane id=":152_10_0" index="0" disallow="pedestrian" speed="6.26" length="4.28" shape="755.08,330.82 754.81,329.44 753.06,327.16"/>
    </edge>
    <edge id=":152_c0" function="crossing" crossingEdges="1106 -1106">
        <lane id=":152_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="767.10,321.86 776.60,330.44" outlineShape="768.44,320.38 778.02,329.02 775.11,331.79 765.26,322.90 766.76,321.98"/>
    </edge>
    <edge id=":152_c1" function="crossing" crossingEdges="-679 679">
        <lane id=":152_c1_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="753.38,329.70 760.08,322.83" outlineShape="751.94,328.31 758.65,321.43 758.72,321.36 758.65,321.43 760.22,322.68 761.83,323.36 762.33,323.39 761.51,324.23 754.81,331.10 753.08,332.25 753.43,331.32 753.34,330.37 752.85,329.36"/>
    </edge>
    <edge id=":152_c2" function="crossing" crossingEdges="-153 153">
        <lane id=":152_c2_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="757.77,341.19 752.98,332.87" outlineShape="756.04,342.18 751.20,333.78 752.38,333.07 753.11,332.22 753.43,331.32 753.34,330.37 754.71,331.87 759.51,340.19 759.59,340.34"/>
    </edge>
    <edge id=":152_w0" function="walkingarea">
        <lane id=":152_w0_0" index="0" allow="pedestrian" speed="2.78" length="16.61" width="4.00" shape="756.04,342.18 757.04,343.92 761.24,341.69 765.21,339.82 768.97,338.02 772.57,336.02 776.05,333.54 779.43,330.30 777.94,328.96 774.12,332.79 770.92,335.19 767.93,336.74 764.74,338.03 760.92,339.65"/>
    </edge>
    <edge id=":152_w1" function="walkingarea">
        <lane id=":152_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.01" width="4.00" shape="768.44,320.38 766.96,319.04 760.04,320.00 758.65,321.43 760.22,322.68 761.83,323.36 763.45,323.46 765.09,323.00 766.76,321.98"/>
    </edge>
    <edge id=":152_w2" function="walkingarea">
        <lane id=":152_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.35" width="4.00" shape="751.94,328.31 750.55,329.74 750.25,332.14 751.25,333.87 752.38,333.07 753.11,332.22 753.43,331.32 753.34,330.37 752.85,329.36"/>
    </edge>
    <edge id=":1613_w0" function="walkingarea">
        <lane id=":1613_w0_0" index="0" allow="pedestrian" speed="2.78" length="11.60" width="2.00" shape="874.43,630.77 874.40,632.77 874.61,619.17 874.58,621.17"/>
    </edge>
    <edge id=":162_0" function="internal">
        <lane id=":162_0_0" index="0" disallow="pedestrian" speed="13.89" length="16.60" shape="372.61,542.67 370.32,538.40 368.17,535.81 365.43,533.71 361.38,530.90"/>
    </edge>
    <edge id=":162_1" function="internal">
        <lane id=":162_1_0" index="0" disallow="pedestrian" speed="11.77" length="3.32" shape="372.61,542.67 371.72,539.47"/>
    </edge>
    <edge id=":162_8" function="internal">
        <lane id=":162_8_0" index="0" disallow="pedestrian" speed="11.77" length="14.49" shape="371.72,539.47 371.62,539.11 371.80,535.11 373.17,530.68 375.70,525.83"/>
    </edge>
    <edge id=":162_2" function="internal">
        <lane id=":162_2_0" index="0" disallow="pedestrian" speed="9.53" length="7.08" shape="381.15,529.19 379.32,532.56 378.25,535.47 378.23,535.61"/>
        <lane id=":162_2_1" index="1" disallow="pedestrian" speed="10.71" length="10.42" shape="378.43,527.51 376.24,531.62 375.03,535.29 374.88,537.18"/>
    </edge>
    <edge id=":162_4" function="internal">
        <lane id=":162_4_0" index="0" disallow="pedestrian" speed="9.20" length="16.12" shape="378.43,527.51 374.85,531.80 370.82,533.79 366.33,533.49 364.96,532.77"/>
    </edge>
    <edge id=":162_9" function="internal">
        <lane id=":162_9_0" index="0" disallow="pedestrian" speed="9.53" length="4.41" shape="378.23,535.61 377.94,537.94 378.40,539.95"/>
        <lane id=":162_9_1" index="1" disallow="pedestrian" speed="10.71" length="4.22" shape="374.88,537.18 374.78,538.52 375.51,541.31"/>
    </edge>
    <edge id=":162_10" function="internal">
        <lane id=":162_10_0" index="0" disallow="pedestrian" speed="9.20" length="4.04" shape="364.96,532.77 361.38,530.90"/>
    </edge>
    <edge id=":162_5" function="internal">
        <lane id=":162_5_0" index="0" disallow="pedestrian" speed="6.43" length="4.99" shape="365.13,525.71 367.41,526.90 369.47,527.04 369.79,526.89"/>
    </edge>
    <edge id=":162_6" function="internal">
        <lane id=":162_6_0" index="0" disallow="pedestrian" speed="13.89" length="19.03" shape="365.13,525.71 369.95,529.10 373.17,531.67 375.69,534.81 378.40,539.95"/>
        <lane id=":162_6_1" index="1" disallow="pedestrian" speed="13.89" length="19.03" shape="363.26,528.30 367.69,531.41 370.67,533.74 373.01,536.61 375.51,541.31"/>
    </edge>
    <edge id=":162_11" function="internal">
        <lane id=":162_11_0" index="0" disallow="pedestrian" speed="6.43" length="4.29" shape="369.79,526.89 371.33,526.12 372.98,524.15"/>
    </edge>
    <edge id=":162_c0" function="crossing" crossingEdges="290 -290">
        <lane id=":162_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="379.00,537.46 370.31,541.55" outlineShape="379.94,539.22 371.16,543.36 369.66,540.41 369.27,539.82 380.17,534.70 379.86,535.56 379.56,537.00 379.56,538.24"/>
    </edge>
    <edge id=":162_c1" function="crossing" crossingEdges="-163 163">
        <lane id=":162_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="370.57,525.01 381.46,531.73" outlineShape="371.61,523.31 382.51,530.03 382.60,530.08 382.51,530.03 381.33,532.08 380.62,533.56 380.41,533.43 369.52,526.72 367.93,525.30 368.18,525.37 369.14,525.36 370.03,525.01 370.86,524.32"/>
    </edge>
    <edge id=":162_c2" function="crossing" crossingEdges="288 -288">
        <lane id=":162_c2_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="362.07,533.37 367.69,525.59" outlineShape="360.45,532.19 366.07,524.41 367.16,525.06 368.18,525.37 369.14,525.36 370.03,525.01 370.24,524.84 369.31,526.76 363.69,534.54 363.19,534.11"/>
    </edge>
    <edge id=":162_w0" function="walkingarea">
        <lane id=":162_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.63" width="4.00" shape="360.45,532.19 359.27,533.82 369.35,544.21 371.16,543.36 369.66,540.41 368.31,538.36 366.92,536.85 365.28,535.55 363.19,534.11"/>
    </edge>
    <edge id=":162_w1" function="walkingarea">
        <lane id=":162_w1_0" index="0" allow="pedestrian" speed="2.78" length="5.79" width="4.00" shape="379.85,539.27 381.66,538.42 384.21,531.08 382.51,530.03 381.33,532.08 380.45,533.92 379.86,535.56 379.56,537.00 379.56,538.24"/>
    </edge>
    <edge id=":162_w2" function="walkingarea">
        <lane id=":162_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.32" width="4.00" shape="371.61,523.31 369.91,522.26 367.24,522.79 366.07,524.41 367.16,525.06 368.18,525.37 369.14,525.36 370.03,525.01 370.86,524.32"/>
    </edge>
    <edge id=":1643_w0" function="walkingarea">
        <lane id=":1643_w0_0" index="0" allow="pedestrian" speed="2.78" length="11.60" width="2.00" shape="814.15,721.71 812.39,722.67 824.32,716.14 822.57,717.10"/>
    </edge>
    <edge id=":1659_w0" function="walkingarea">
        <lane id=":1659_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.80" width="2.00" shape="819.90,534.38 821.71,535.24 806.55,528.00 808.36,528.86"/>
    </edge>
    <edge id=":166_0" function="internal">
        <lane id=":166_0_0" index="0" disallow="pedestrian" speed="13.89" length="16.99" shape="527.91,455.31 527.08,460.28 526.68,463.71 526.46,467.16 526.19,472.20"/>
    </edge>
    <edge id=":166_1" function="internal">
        <lane id=":166_1_0" index="0" disallow="pedestrian" speed="8.91" length="3.39" shape="527.91,455.31 526.75,458.50"/>
    </edge>
    <edge id=":166_6" function="internal">
        <lane id=":166_6_0" index="0" disallow="pedestrian" speed="8.91" length="11.12" shape="526.75,458.50 524.55,460.86 521.33,462.41 517.07,463.14"/>
    </edge>
    <edge id=":166_2" function="internal">
        <lane id=":166_2_0" index="0" disallow="pedestrian" speed="7.57" length="10.24" shape="516.86,459.95 520.00,459.44 522.36,458.41 523.95,456.84 524.76,454.74"/>
    </edge>
    <edge id=":166_3" function="internal">
        <lane id=":166_3_0" index="0" disallow="pedestrian" speed="8.57" length="18.01" shape="516.86,459.95 521.23,460.46 524.25,462.67 525.90,466.58 526.19,472.20"/>
    </edge>
    <edge id=":166_4" function="internal">
        <lane id=":166_4_0" index="0" disallow="pedestrian" speed="6.38" length="5.18" shape="522.99,472.00 522.77,469.37 521.75,467.55 521.36,467.33"/>
    </edge>
    <edge id=":166_5" function="internal">
        <lane id=":166_5_0" index="0" disallow="pedestrian" speed="13.89" length="17.37" shape="522.99,472.00 523.27,466.85 523.50,463.33 523.91,459.82 524.76,454.74"/>
    </edge>
    <edge id=":166_7" function="internal">
        <lane id=":166_7_0" index="0" disallow="pedestrian" speed="6.38" length="4.29" shape="521.36,467.33 519.92,466.53 517.29,466.33"/>
    </edge>
    <edge id=":166_c0" function="crossing" crossingEdges="291 -291">
        <lane id=":166_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="522.83,456.43 529.13,457.57" outlineShape="523.19,454.46 529.49,455.60 529.59,455.62 529.49,455.60 528.88,459.12 528.82,459.54 519.57,457.87 520.05,457.75 521.26,457.18 522.19,456.45 522.84,455.54"/>
    </edge>
    <edge id=":166_c1" function="crossing" crossingEdges="-167 167">
        <lane id=":166_c1_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="519.39,467.80 518.75,458.22" outlineShape="517.39,467.93 516.75,458.35 518.54,458.13 520.05,457.75 520.70,457.44 520.75,458.08 521.38,467.66 521.12,469.77 521.07,469.57 520.52,468.78 519.73,468.24 518.69,467.96"/>
    </edge>
    <edge id=":166_c2" function="crossing" crossingEdges="305 -305">
        <lane id=":166_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="527.91,470.30 521.52,469.91" outlineShape="527.78,472.29 521.40,471.91 521.36,470.61 521.07,469.57 520.52,468.78 519.73,468.24 519.53,468.19 521.64,467.91 528.03,468.30 527.98,468.72"/>
    </edge>
    <edge id=":166_w0" function="walkingarea">
        <lane id=":166_w0_0" index="0" allow="pedestrian" speed="2.78" length="10.58" width="4.00" shape="527.78,472.29 529.78,472.41 531.46,455.96 529.49,455.60 528.88,459.12 528.49,461.74 528.27,463.90 528.12,466.08 527.98,468.72"/>
    </edge>
    <edge id=":166_w1" function="walkingarea">
        <lane id=":166_w1_0" index="0" allow="pedestrian" speed="2.78" length="4.45" width="4.00" shape="523.19,454.46 521.22,454.10 516.62,456.35 516.75,458.35 518.54,458.13 520.05,457.75 521.26,457.18 522.19,456.45 522.84,455.54"/>
    </edge>
    <edge id=":166_w2" function="walkingarea">
        <lane id=":166_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.33" width="4.00" shape="517.39,467.93 517.52,469.92 519.40,471.79 521.40,471.91 521.36,470.61 521.07,469.57 520.52,468.78 519.73,468.24 518.69,467.96"/>
    </edge>
    <edge id=":1671_0" function="internal">
        <lane id=":1671_0_0" index="0" disallow="pedestrian" speed="7.15" length="14.00" shape="153.12,442.74 149.29,441.42 147.25,439.28 147.01,436.35 148.57,432.60"/>
    </edge>
    <edge id=":1671_1" function="internal">
        <lane id=":1671_1_0" index="0" disallow="pedestrian" speed="5.39" length="7.41" shape="151.32,434.23 150.50,436.22 150.62,437.77 151.70,438.90 153.73,439.60"/>
    </edge>
    <edge id=":1671_c0" function="crossing" crossingEdges="-1672 1672">
        <lane id=":1671_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="152.07,437.65 150.85,443.93" outlineShape="154.06,437.93 152.81,444.31 148.57,445.16 152.43,446.28 152.79,444.40 148.88,443.55 150.11,437.27 152.34,435.81 152.21,436.47 152.31,437.02 152.65,437.46 153.23,437.80"/>
    </edge>
    <edge id=":1671_w0" function="walkingarea">
        <lane id=":1671_w0_0" index="0" allow="pedestrian" speed="2.78" length="10.34" width="4.00" shape="147.19,431.79 145.47,430.77 143.58,434.72 142.91,438.13 143.45,440.99 145.22,443.30 148.21,445.06 152.43,446.28 152.81,444.31 149.41,443.33 146.99,441.91 145.56,440.04 145.12,437.73 145.66,434.98"/>
    </edge>
    <edge id=":1671_w1" function="walkingarea">
        <lane id=":1671_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.14" width="4.00" shape="154.04,438.03 154.42,436.07 152.70,435.05 152.34,435.81 152.21,436.47 152.31,437.02 152.65,437.46 153.23,437.80"/>
    </edge>
    <edge id=":1676_w0" function="walkingarea">
        <lane id=":1676_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.80" width="2.00" shape="290.28,1089.32 288.70,1088.08 301.92,1098.46 300.34,1097.22"/>
    </edge>
    <edge id=":1680_w0" function="walkingarea">
        <lane id=":1680_w0_0" index="0" allow="pedestrian" speed="2.78" length="11.60" width="2.00" shape="451.54,1041.82 450.51,1043.54 457.52,1031.88 456.49,1033.60"/>
    </edge>
    <edge id=":19_0" function="internal">
        <lane id=":19_0_0" index="0" disallow="pedestrian" speed="6.46" length="8.55" shape="223.54,247.10 221.21,247.09 219.41,247.81 218.12,249.27 217.35,251.46"/>
        <lane id=":19_0_1" index="1" disallow="pedestrian" speed="7.29" length="11.16" shape="223.54,247.10 219.83,246.87 217.04,247.42 215.16,248.74 214.21,250.83"/>
    </edge>
    <edge id=":19_2" function="internal">
        <lane id=":19_2_0" index="0" disallow="pedestrian" speed="9.23" length="18.49" shape="211.07,250.20 212.74,245.46 215.53,242.30 219.44,240.74 224.48,240.77"/>
        <lane id=":19_2_1" index="1" disallow="pedestrian" speed="8.64" length="16.09" shape="211.07,250.20 212.47,246.83 215.10,244.66 218.94,243.70 224.01,243.93"/>
    </edge>
    <edge id=":19_c0" function="crossing" crossingEdges="-20 20">
        <lane id=":19_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="222.73,238.89 221.33,248.39" outlineShape="224.71,239.19 223.31,248.68 223.29,248.78 223.31,248.68 222.17,248.62 221.19,248.79 220.38,249.18 219.73,249.82 219.45,250.30 219.35,248.10 220.75,238.60 220.70,238.97"/>
    </edge>
    <edge id=":19_w0" function="walkingarea">
        <lane id=":19_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.36" width="4.00" shape="218.91,251.77 220.88,252.17 223.01,250.66 223.31,248.68 222.17,248.62 221.19,248.79 220.38,249.18 219.73,249.82 219.24,250.68"/>
    </edge>
    <edge id=":19_w1" function="walkingarea">
        <lane id=":19_w1_0" index="0" allow="pedestrian" speed="2.78" length="13.36" width="4.00" shape="224.71,239.19 225.00,237.21 220.47,236.95 216.59,237.61 213.35,239.20 210.76,241.71 208.83,245.14 207.54,249.50 209.50,249.89 210.62,246.10 212.31,243.11 214.56,240.92 217.38,239.54 220.76,238.96"/>
    </edge>
    <edge id=":2_0" function="internal">
        <lane id=":2_0_0" index="0" disallow="pedestrian" speed="6.82" length="4.06" shape="516.36,243.86 514.14,243.75 512.38,244.29"/>
    </edge>
    <edge id=":2_1" function="internal">
        <lane id=":2_1_0" index="0" disallow="pedestrian" speed="13.89" length="19.73" shape="516.94,240.71 511.20,239.60 507.30,238.66 503.47,237.45 497.94,235.53"/>
    </edge>
    <edge id=":2_7" function="internal">
        <lane id=":2_7_0" index="0" disallow="pedestrian" speed="6.82" length="4.28" shape="512.38,244.29 512.28,244.32 510.78,245.56 509.64,247.47"/>
    </edge>
    <edge id=":2_2" function="internal">
        <lane id=":2_2_0" index="0" disallow="pedestrian" speed="13.89" length="19.28" shape="498.99,232.51 504.48,233.89 508.41,233.99 512.41,233.83 518.10,234.42"/>
        <lane id=":2_2_1" index="1" disallow="pedestrian" speed="13.89" length="19.28" shape="498.99,232.51 504.39,234.38 508.12,235.56 511.92,236.48 517.52,237.56"/>
    </edge>
    <edge id=":2_4" function="internal">
        <lane id=":2_4_0" index="0" disallow="pedestrian" speed="8.78" length="5.46" shape="498.99,232.51 503.89,234.90"/>
    </edge>
    <edge id=":2_8" function="internal">
        <lane id=":2_8_0" index="0" disallow="pedestrian" speed="8.78" length="12.72" shape="503.89,234.90 506.81,237.98 507.75,241.75 506.70,246.22"/>
    </edge>
    <edge id=":2_5" function="internal">
        <lane id=":2_5_0" index="0" disallow="pedestrian" speed="6.67" length="5.64" shape="500.81,243.72 501.63,240.85 501.42,238.54 501.23,238.26"/>
    </edge>
    <edge id=":2_6" function="internal">
        <lane id=":2_6_0" index="0" disallow="pedestrian" speed="9.52" length="13.06" shape="503.75,244.97 506.08,241.05 509.15,238.50 512.97,237.34 513.49,237.37"/>
    </edge>
    <edge id=":2_9" function="internal">
        <lane id=":2_9_0" index="0" disallow="pedestrian" speed="6.67" length="4.39" shape="501.23,238.26 500.19,236.76 497.94,235.53"/>
    </edge>
    <edge id=":2_10" function="internal">
        <lane id=":2_10_0" index="0" disallow="pedestrian" speed="9.52" length="4.04" shape="513.49,237.37 517.52,237.56"/>
    </edge>
    <edge id=":2_c0" function="crossing" crossingEdges="121 -121">
        <lane id=":2_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="516.43,232.48 514.10,245.07" outlineShape="518.40,232.84 516.07,245.43 514.95,245.32 513.94,245.44 513.06,245.77 512.29,246.32 511.71,247.02 514.42,232.33"/>
    </edge>
    <edge id=":2_c1" function="crossing" crossingEdges="-118 118">
        <lane id=":2_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="499.31,237.70 501.41,231.65" outlineShape="497.42,237.04 499.52,230.99 503.37,232.09 503.30,232.31 501.20,238.35 500.00,240.32 499.85,239.23 499.37,238.32 498.56,237.58"/>
    </edge>
    <edge id=":2_c2" function="crossing" crossingEdges="-3 3">
        <lane id=":2_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="511.90,246.25 500.12,241.25" outlineShape="511.12,248.09 499.24,243.05 499.83,241.62 500.01,240.33 499.85,239.23 499.67,238.89 514.85,245.33 513.94,245.44 513.06,245.77 512.29,246.32 511.65,247.10"/>
    </edge>
    <edge id=":2_w0" function="walkingarea">
        <lane id=":2_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.22" width="4.00" shape="511.12,248.09 512.96,248.88 515.71,247.40 516.07,245.43 514.95,245.32 513.94,245.44 513.06,245.77 512.29,246.32 511.65,247.10"/>
    </edge>
    <edge id=":2_w1" function="walkingarea">
        <lane id=":2_w1_0" index="0" allow="pedestrian" speed="2.78" length="12.04" width="4.00" shape="518.40,232.84 518.76,230.88 500.17,229.10 499.52,230.99 503.38,232.09 506.32,232.47 508.82,232.44 511.35,232.29 514.38,232.32"/>
    </edge>
    <edge id=":2_w2" function="walkingarea">
        <lane id=":2_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.76" width="4.00" shape="497.42,237.04 496.76,238.93 497.49,242.31 499.33,243.09 499.83,241.62 500.01,240.33 499.85,239.23 499.37,238.32 498.56,237.58"/>
    </edge>
    <edge id=":25_w0" function="walkingarea">
        <lane id=":25_w0_0" index="0" allow="pedestrian" speed="2.78" length="11.60" width="2.00" shape="336.81,174.20 338.79,173.86 325.38,176.16 327.35,175.82"/>
    </edge>
    <edge id=":27_0" function="internal">
        <lane id=":27_0_0" index="0" disallow="pedestrian" speed="6.81" length="8.08" shape="322.66,387.26 320.25,385.71 317.90,385.79 315.59,387.50"/>
    </edge>
    <edge id=":27_1" function="internal">
        <lane id=":27_1_0" index="0" disallow="pedestrian" speed="13.89" length="21.89" shape="322.66,387.26 318.08,383.38 314.26,381.60 309.92,380.99 303.76,380.60"/>
        <lane id=":27_1_1" index="1" disallow="pedestrian" speed="13.89" length="21.89" shape="324.89,384.97 319.83,380.64 315.62,378.61 310.82,377.87 304.01,377.41"/>
    </edge>
    <edge id=":27_3" function="internal">
        <lane id=":27_3_0" index="0" disallow="pedestrian" speed="11.58" length="5.38" shape="324.89,384.97 321.68,381.08 321.53,380.77"/>
    </edge>
    <edge id=":27_14" function="internal">
        <lane id=":27_14_0" index="0" disallow="pedestrian" speed="6.81" length="4.03" shape="315.59,387.50 313.34,390.84"/>
    </edge>
    <edge id=":27_15" function="internal">
        <lane id=":27_15_0" index="0" disallow="pedestrian" speed="11.58" length="13.39" shape="321.53,380.77 319.75,376.94 319.10,372.53 319.73,367.87"/>
    </edge>
    <edge id=":27_4" function="internal">
        <lane id=":27_4_0" index="0" disallow="pedestrian" speed="9.98" length="9.47" shape="325.92,369.51 325.04,373.90 324.95,377.56 325.26,378.85"/>
    </edge>
    <edge id=":27_5" function="internal">
        <lane id=":27_5_0" index="0" disallow="pedestrian" speed="13.89" length="24.96" shape="325.92,369.51 323.28,376.65 320.21,381.36 316.85,385.47 313.34,390.84"/>
    </edge>
    <edge id=":27_6" function="internal">
        <lane id=":27_6_0" index="0" disallow="pedestrian" speed="10.71" length="3.84" shape="322.83,368.69 321.09,372.12"/>
    </edge>
    <edge id=":27_16" function="internal">
        <lane id=":27_16_0" index="0" disallow="pedestrian" speed="9.98" length="4.32" shape="325.26,378.85 325.65,380.49 327.12,382.67"/>
    </edge>
    <edge id=":27_17" function="internal">
        <lane id=":27_17_0" index="0" disallow="pedestrian" speed="10.71" length="18.76" shape="321.09,372.12 320.66,372.98 316.80,375.86 311.25,377.34 304.01,377.41"/>
    </edge>
    <edge id=":27_7" function="internal">
        <lane id=":27_7_0" index="0" disallow="pedestrian" speed="8.44" length="8.86" shape="304.50,371.03 309.33,371.10 312.96,370.46 313.27,370.29"/>
    </edge>
    <edge id=":27_8" function="internal">
        <lane id=":27_8_0" index="0" disallow="pedestrian" speed="13.89" length="26.23" shape="304.50,371.03 312.38,372.28 317.88,374.61 322.35,378.05 327.12,382.67"/>
    </edge>
    <edge id=":27_9" function="internal">
        <lane id=":27_9_0" index="0" disallow="pedestrian" speed="9.10" length="4.79" shape="304.26,374.22 308.93,375.24"/>
    </edge>
    <edge id=":27_18" function="internal">
        <lane id=":27_18_0" index="0" disallow="pedestrian" speed="8.44" length="4.84" shape="313.27,370.29 315.40,369.10 316.64,367.04"/>
    </edge>
    <edge id=":27_19" function="internal">
        <lane id=":27_19_0" index="0" disallow="pedestrian" speed="9.10" length="19.79" shape="308.93,375.24 311.31,375.76 315.17,379.05 315.85,384.07 313.34,390.84"/>
    </edge>
    <edge id=":27_10" function="internal">
        <lane id=":27_10_0" index="0" disallow="pedestrian" speed="6.20" length="6.42" shape="307.70,387.81 308.79,384.88 308.49,382.70 307.66,381.99"/>
    </edge>
    <edge id=":27_11" function="internal">
        <lane id=":27_11_0" index="0" disallow="pedestrian" speed="13.89" length="23.08" shape="307.70,387.81 310.95,381.90 313.09,377.79 314.77,373.50 316.64,367.04"/>
        <lane id=":27_11_1" index="1" disallow="pedestrian" speed="13.89" length="23.08" shape="310.52,389.32 313.87,383.22 316.07,378.97 317.81,374.53 319.73,367.87"/>
    </edge>
    <edge id=":27_13" function="internal">
        <lane id=":27_13_0" index="0" disallow="pedestrian" speed="8.91" length="9.81" shape="310.52,389.32 314.57,383.29 316.60,381.76"/>
    </edge>
    <edge id=":27_20" function="internal">
        <lane id=":27_20_0" index="0" disallow="pedestrian" speed="6.20" length="4.24" shape="307.66,381.99 306.82,381.27 303.76,380.60"/>
    </edge>
    <edge id=":27_21" function="internal">
        <lane id=":27_21_0" index="0" disallow="pedestrian" speed="8.91" length="11.85" shape="316.60,381.76 318.69,380.17 322.87,379.97 327.12,382.67"/>
    </edge>
    <edge id=":27_c0" function="crossing" crossingEdges="117 -117">
        <lane id=":27_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="326.80,380.13 320.11,387.01" outlineShape="328.24,381.53 321.54,388.41 320.42,387.59 319.30,387.32 318.17,387.58 317.83,387.82 318.67,385.62 325.37,378.74 326.57,377.51 326.79,378.91 327.36,380.38"/>
    </edge>
    <edge id=":27_c1" function="crossing" crossingEdges="-28 28">
        <lane id=":27_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="314.58,368.57 326.95,371.85" outlineShape="315.09,366.63 327.46,369.92 327.56,369.94 327.46,369.92 326.85,372.64 326.69,373.85 326.44,373.78 314.07,370.50 311.98,369.11 313.51,368.52 314.54,367.70"/>
    </edge>
    <edge id=":27_c2" function="crossing" crossingEdges="65 -65">
        <lane id=":27_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="305.63,382.35 306.62,369.59" outlineShape="303.64,382.20 304.63,369.44 307.56,369.56 308.63,369.52 308.62,369.75 307.62,382.51 307.06,384.53 306.83,383.61 306.18,382.91 305.11,382.44"/>
    </edge>
    <edge id=":27_c3" function="crossing" crossingEdges="63 -63">
        <lane id=":27_c3_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="315.69,389.83 307.24,385.29" outlineShape="314.75,391.60 306.29,387.05 306.20,387.01 306.29,387.05 306.88,385.68 307.06,384.53 306.83,383.61 306.18,382.91 308.18,383.53 316.64,388.07 317.12,388.33 315.90,389.72"/>
    </edge>
    <edge id=":27_w0" function="walkingarea">
        <lane id=":27_w0_0" index="0" allow="pedestrian" speed="2.78" length="4.61" width="4.00" shape="314.75,391.60 316.51,392.54 320.14,389.84 321.54,388.41 320.42,387.59 319.30,387.32 318.17,387.58 317.04,388.38 315.90,389.72"/>
    </edge>
    <edge id=":27_w1" function="walkingarea">
        <lane id=":27_w1_0" index="0" allow="pedestrian" speed="2.78" length="7.11" width="4.00" shape="328.24,381.53 329.63,380.10 329.40,370.43 327.46,369.92 326.85,372.64 326.53,375.04 326.51,377.13 326.79,378.91 327.36,380.38"/>
    </edge>
    <edge id=":27_w2" function="walkingarea">
        <lane id=":27_w2_0" index="0" allow="pedestrian" speed="2.78" length="6.70" width="4.00" shape="315.09,366.63 313.16,366.12 304.78,367.44 304.63,369.44 307.56,369.56 310.02,369.45 312.01,369.11 313.51,368.52 314.54,367.70"/>
    </edge>
    <edge id=":27_w3" function="walkingarea">
        <lane id=":27_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.36" width="4.00" shape="303.64,382.20 303.48,384.19 304.53,386.11 306.29,387.05 306.88,385.68 307.06,384.53 306.83,383.61 306.18,382.91 305.11,382.44"/>
    </edge>
    <edge id=":272_w0" function="walkingarea">
        <lane id=":272_w0_0" index="0" allow="pedestrian" speed="2.78" length="11.60" width="2.00" shape="755.10,425.41 756.16,427.10 748.91,415.60 749.98,417.29"/>
    </edge>
    <edge id=":280_0" function="internal">
        <lane id=":280_0_0" index="0" disallow="pedestrian" speed="8.49" length="17.08" shape="534.10,524.60 533.11,519.97 533.90,516.25 536.46,513.43 540.80,511.52"/>
    </edge>
    <edge id=":280_1" function="internal">
        <lane id=":280_1_0" index="0" disallow="pedestrian" speed="5.36" length="6.15" shape="542.52,517.69 540.96,518.38 540.03,519.39 539.75,520.73 540.10,522.40"/>
        <lane id=":280_1_1" index="1" disallow="pedestrian" speed="7.10" length="7.44" shape="541.66,514.61 538.71,515.90 536.97,517.82 536.63,519.41"/>
    </edge>
    <edge id=":280_3" function="internal">
        <lane id=":280_3_0" index="0" disallow="pedestrian" speed="7.10" length="4.18" shape="536.63,519.41 536.43,520.35 537.10,523.50"/>
    </edge>
    <edge id=":280_c0" function="crossing" crossingEdges="460 -460">
        <lane id=":280_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="540.92,519.97 531.91,523.28" outlineShape="541.61,521.85 532.60,525.16 529.68,521.97 530.72,525.85 532.50,525.19 531.22,521.40 540.23,518.09 542.82,519.28 542.33,519.46 541.87,519.78 541.57,520.17 541.42,520.65 541.44,521.21"/>
    </edge>
    <edge id=":280_w0" function="walkingarea">
        <lane id=":280_w0_0" index="0" allow="pedestrian" speed="2.78" length="12.40" width="4.00" shape="540.37,509.98 539.83,508.06 535.63,509.65 532.51,511.79 530.45,514.48 529.47,517.72 529.56,521.51 530.72,525.85 532.60,525.16 531.61,521.46 531.53,518.23 532.37,515.46 534.12,513.17 536.79,511.34"/>
    </edge>
    <edge id=":280_w1" function="walkingarea">
        <lane id=":280_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.01" width="4.00" shape="541.61,521.85 543.48,521.16 542.95,519.23 542.33,519.46 541.87,519.78 541.57,520.17 541.42,520.65 541.44,521.21"/>
    </edge>
    <edge id=":289_0" function="internal">
        <lane id=":289_0_0" index="0" disallow="pedestrian" speed="6.71" length="4.28" shape="419.49,631.83 417.33,630.37 415.72,629.92"/>
    </edge>
    <edge id=":289_1" function="internal">
        <lane id=":289_1_0" index="0" disallow="pedestrian" speed="13.89" length="16.46" shape="419.49,631.83 415.71,628.73 413.15,626.49 411.08,623.87 408.83,619.60"/>
    </edge>
    <edge id=":289_6" function="internal">
        <lane id=":289_6_0" index="0" disallow="pedestrian" speed="6.71" length="4.58" shape="415.72,629.92 415.28,629.79 413.35,630.10 411.54,631.30"/>
    </edge>
    <edge id=":289_2" function="internal">
        <lane id=":289_2_0" index="0" disallow="pedestrian" speed="13.89" length="14.57" shape="414.62,616.88 416.23,620.91 417.20,623.82 418.62,626.39 421.58,629.40"/>
    </edge>
    <edge id=":289_3" function="internal">
        <lane id=":289_3_0" index="0" disallow="pedestrian" speed="8.34" length="3.23" shape="411.72,618.24 412.62,621.13 412.61,621.34"/>
    </edge>
    <edge id=":289_7" function="internal">
        <lane id=":289_7_0" index="0" disallow="pedestrian" speed="8.34" length="8.60" shape="412.61,621.34 412.52,623.88 411.43,626.49 409.36,628.96"/>
    </edge>
    <edge id=":289_4" function="internal">
        <lane id=":289_4_0" index="0" disallow="pedestrian" speed="6.87" length="7.77" shape="407.17,626.62 408.57,624.98 409.31,623.26 409.39,621.47 408.83,619.60"/>
    </edge>
    <edge id=":289_5" function="internal">
        <lane id=":289_5_0" index="0" disallow="pedestrian" speed="8.86" length="16.14" shape="407.17,626.62 410.08,624.93 413.44,624.82 417.28,626.32 421.58,629.40"/>
    </edge>
    <edge id=":289_c0" function="crossing" crossingEdges="570 -570">
        <lane id=":289_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="421.10,626.89 416.93,631.75" outlineShape="422.62,628.19 418.45,633.05 417.36,632.23 416.31,631.70 415.32,631.46 414.51,631.51 419.85,625.27 420.53,626.19"/>
    </edge>
    <edge id=":289_c1" function="crossing" crossingEdges="-290 290">
        <lane id=":289_c1_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="408.23,622.09 416.92,618.01" outlineShape="407.38,620.28 416.06,616.20 417.20,618.92 417.53,619.93 406.30,625.21 406.84,624.64 407.38,623.80 407.70,622.95 407.81,622.08 407.70,621.19"/>
    </edge>
    <edge id=":289_c2" function="crossing" crossingEdges="574 -574">
        <lane id=":289_c2_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="414.09,631.10 407.54,624.09" outlineShape="412.63,632.47 406.08,625.45 406.84,624.64 407.38,623.80 407.70,622.95 407.81,622.08 407.72,621.35 409.00,622.72 415.56,629.74 416.59,631.85 416.31,631.70 415.32,631.46 414.37,631.51 413.48,631.85"/>
    </edge>
    <edge id=":289_w0" function="walkingarea">
        <lane id=":289_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.40" width="4.00" shape="412.63,632.47 414.00,633.93 417.15,634.57 418.45,633.05 417.36,632.23 416.31,631.70 415.32,631.46 414.37,631.51 413.48,631.85"/>
    </edge>
    <edge id=":289_w1" function="walkingarea">
        <lane id=":289_w1_0" index="0" allow="pedestrian" speed="2.78" length="8.46" width="4.00" shape="422.62,628.19 423.92,626.67 417.87,615.34 416.06,616.20 417.20,618.92 417.90,621.07 418.49,622.84 419.26,624.48 420.53,626.19"/>
    </edge>
    <edge id=":289_w2" function="walkingarea">
        <lane id=":289_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.02" width="4.00" shape="407.38,620.28 405.57,621.14 404.71,623.99 406.08,625.45 406.84,624.64 407.38,623.80 407.70,622.95 407.81,622.08 407.70,621.19"/>
    </edge>
    <edge id=":304_w0" function="walkingarea">
        <lane id=":304_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.40" width="2.00" shape="516.04,560.90 514.04,560.78 524.42,561.40 522.42,561.28"/>
    </edge>
    <edge id=":309_0" function="internal">
        <lane id=":309_0_0" index="0" disallow="pedestrian" speed="10.61" length="11.79" shape="708.55,158.36 705.14,159.05 702.31,160.15 700.05,161.66 698.37,163.58"/>
    </edge>
    <edge id=":309_1" function="internal">
        <lane id=":309_1_0" index="0" disallow="pedestrian" speed="8.48" length="19.78" shape="708.55,158.36 702.35,158.43 698.23,156.77 696.16,153.36 696.17,148.21"/>
    </edge>
    <edge id=":309_2" function="internal">
        <lane id=":309_2_0" index="0" disallow="pedestrian" speed="6.25" length="5.87" shape="702.48,149.29 702.39,152.21 703.31,154.16 704.01,154.53"/>
    </edge>
    <edge id=":309_3" function="internal">
        <lane id=":309_3_0" index="0" disallow="pedestrian" speed="13.89" length="14.42" shape="702.48,149.29 701.87,153.74 701.48,156.85 700.55,159.76 698.37,163.58"/>
        <lane id=":309_3_1" index="1" disallow="pedestrian" speed="13.89" length="14.42" shape="699.32,148.75 698.79,152.82 698.47,155.67 697.67,158.33 695.69,161.83"/>
    </edge>
    <edge id=":309_7" function="internal">
        <lane id=":309_7_0" index="0" disallow="pedestrian" speed="6.25" length="4.27" shape="704.01,154.53 705.22,155.15 708.13,155.19"/>
    </edge>
    <edge id=":309_5" function="internal">
        <lane id=":309_5_0" index="0" disallow="pedestrian" speed="13.89" length="12.46" shape="693.02,160.08 694.78,156.91 695.46,154.49 695.71,151.89 696.17,148.21"/>
    </edge>
    <edge id=":309_6" function="internal">
        <lane id=":309_6_0" index="0" disallow="pedestrian" speed="12.36" length="2.19" shape="693.02,160.08 694.67,158.64"/>
    </edge>
    <edge id=":309_8" function="internal">
        <lane id=":309_8_0" index="0" disallow="pedestrian" speed="12.36" length="13.98" shape="694.67,158.64 694.74,158.58 697.84,157.26 702.30,156.13 708.13,155.19"/>
    </edge>
    <edge id=":309_c0" function="crossing" crossingEdges="1005 -1005">
        <lane id=":309_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="705.94,153.86 706.77,160.21" outlineShape="707.93,153.60 708.76,159.95 706.65,160.31 704.84,160.82 704.79,160.46 703.96,154.12 704.12,152.06 704.62,152.90 705.42,153.42 706.52,153.66"/>
    </edge>
    <edge id=":309_c1" function="crossing" crossingEdges="1023 -1023">
        <lane id=":309_c1_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="694.25,149.91 703.71,151.54" outlineShape="694.59,147.94 704.05,149.57 703.94,150.97 704.13,152.08 704.62,152.90 705.42,153.42 703.37,153.51 693.91,151.88 694.14,151.92 694.25,150.42"/>
    </edge>
    <edge id=":309_c2" function="crossing" crossingEdges="-310 310">
        <lane id=":309_c2_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="700.80,162.79 692.77,157.53" outlineShape="699.71,164.46 691.68,159.20 692.93,157.08 693.53,155.63 702.82,161.72 701.77,162.34 700.62,163.32"/>
    </edge>
    <edge id=":309_w0" function="walkingarea">
        <lane id=":309_w0_0" index="0" allow="pedestrian" speed="2.78" length="6.07" width="4.00" shape="699.71,164.46 701.38,165.56 709.01,161.93 708.76,159.95 706.65,160.31 704.79,160.83 703.16,161.51 701.77,162.34 700.62,163.32"/>
    </edge>
    <edge id=":309_w1" function="walkingarea">
        <lane id=":309_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.35" width="4.00" shape="707.93,153.60 707.67,151.62 706.02,149.91 704.05,149.57 703.94,150.97 704.13,152.08 704.62,152.90 705.42,153.42 706.52,153.66"/>
    </edge>
    <edge id=":309_w2" function="walkingarea">
        <lane id=":309_w2_0" index="0" allow="pedestrian" speed="2.78" length="7.11" width="4.00" shape="694.59,147.94 692.62,147.60 690.00,158.11 691.68,159.20 692.93,157.08 693.63,155.39 693.96,153.89 694.11,152.32 694.25,150.42"/>
    </edge>
    <edge id=":351_0" function="internal">
        <lane id=":351_0_0" index="0" disallow="pedestrian" speed="13.89" length="14.98" shape="711.97,287.10 708.94,284.26 706.58,282.59 703.88,281.54 699.85,280.56"/>
        <lane id=":351_0_1" index="1" disallow="pedestrian" speed="13.89" length="14.98" shape="714.20,284.81 710.79,281.61 708.13,279.73 705.09,278.54 700.55,277.44"/>
    </edge>
    <edge id=":351_2" function="internal">
        <lane id=":351_2_0" index="0" disallow="pedestrian" speed="10.25" length="4.44" shape="714.20,284.81 711.44,281.33"/>
    </edge>
    <edge id=":351_7" function="internal">
        <lane id=":351_7_0" index="0" disallow="pedestrian" speed="10.25" length="12.54" shape="711.44,281.33 710.00,277.58 709.87,273.54 711.05,269.22"/>
    </edge>
    <edge id=":351_3" function="internal">
        <lane id=":351_3_0" index="0" disallow="pedestrian" speed="8.49" length="6.62" shape="716.97,271.66 715.68,275.38 715.23,278.02"/>
    </edge>
    <edge id=":351_4" function="internal">
        <lane id=":351_4_0" index="0" disallow="pedestrian" speed="9.23" length="12.69" shape="714.01,270.44 711.75,274.31 708.75,276.77 705.02,277.81 704.57,277.78"/>
    </edge>
    <edge id=":351_8" function="internal">
        <lane id=":351_8_0" index="0" disallow="pedestrian" speed="8.49" length="4.79" shape="715.23,278.02 715.16,278.43 715.41,280.81 716.44,282.51"/>
    </edge>
    <edge id=":351_9" function="internal">
        <lane id=":351_9_0" index="0" disallow="pedestrian" speed="9.23" length="4.04" shape="704.57,277.78 700.55,277.44"/>
    </edge>
    <edge id=":351_5" function="internal">
        <lane id=":351_5_0" index="0" disallow="pedestrian" speed="6.43" length="3.16" shape="701.95,271.19 703.99,271.36 705.05,271.07"/>
    </edge>
    <edge id=":351_6" function="internal">
        <lane id=":351_6_0" index="0" disallow="pedestrian" speed="13.89" length="17.66" shape="701.25,274.32 706.31,275.54 709.68,276.86 712.64,278.96 716.44,282.51"/>
    </edge>
    <edge id=":351_10" function="internal">
        <lane id=":351_10_0" index="0" disallow="pedestrian" speed="6.43" length="4.48" shape="705.05,271.07 705.69,270.89 707.06,269.77 708.10,268.00"/>
    </edge>
    <edge id=":351_c0" function="crossing" crossingEdges="679 -679">
        <lane id=":351_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="716.12,279.97 709.42,286.85" outlineShape="717.56,281.37 710.85,288.24 710.78,288.31 708.85,286.32 707.91,285.53 717.16,276.05 717.04,276.44 716.76,278.10 716.75,279.47 717.01,280.56"/>
    </edge>
    <edge id=":351_c1" function="crossing" crossingEdges="920 -920">
        <lane id=":351_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="705.85,269.23 717.68,274.12" outlineShape="706.62,267.39 718.45,272.27 718.54,272.31 718.45,272.27 717.61,274.50 717.15,276.07 716.92,275.97 705.09,271.08 703.28,269.76 704.16,269.69 704.93,269.42 705.60,268.94 706.16,268.26"/>
    </edge>
    <edge id=":351_c2" function="crossing" crossingEdges="-352 352">
        <lane id=":351_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="701.45,282.56 704.25,270.07" outlineShape="699.50,282.12 702.30,269.63 703.28,269.76 704.16,269.69 704.93,269.42 705.60,268.94 706.16,268.26 706.20,270.51 703.40,283.00 702.20,282.75"/>
    </edge>
    <edge id=":351_w0" function="walkingarea">
        <lane id=":351_w0_0" index="0" allow="pedestrian" speed="2.78" length="7.92" width="4.00" shape="699.50,282.12 699.06,284.07 709.46,289.67 710.85,288.24 708.85,286.32 707.26,284.97 705.80,284.02 704.21,283.33 702.20,282.75"/>
    </edge>
    <edge id=":351_w1" function="walkingarea">
        <lane id=":351_w1_0" index="0" allow="pedestrian" speed="2.78" length="5.53" width="4.00" shape="717.56,281.37 718.95,279.94 720.30,273.04 718.45,272.27 717.61,274.50 717.04,276.44 716.76,278.10 716.75,279.47 717.01,280.56"/>
    </edge>
    <edge id=":351_w2" function="walkingarea">
        <lane id=":351_w2_0" index="0" allow="pedestrian" speed="2.78" length="2.77" width="4.00" shape="706.62,267.39 704.77,266.62 702.73,267.68 702.30,269.63 703.28,269.76 704.16,269.69 704.93,269.42 705.60,268.94 706.16,268.26"/>
    </edge>
    <edge id=":4_w0" function="walkingarea">
        <lane id=":4_w0_0" index="0" allow="pedestrian" speed="2.78" length="11.60" width="2.00" shape="443.56,449.38 441.58,449.05 455.00,451.27 453.03,450.94"/>
    </edge>
    <edge id=":459_0" function="internal">
        <lane id=":459_0_0" index="0" disallow="pedestrian" speed="6.78" length="7.13" shape="570.39,599.81 568.54,599.72 566.92,600.16 565.52,601.13 564.35,602.63"/>
    </edge>
    <edge id=":459_1" function="internal">
        <lane id=":459_1_0" index="0" disallow="pedestrian" speed="10.56" length="15.18" shape="570.39,599.81 566.18,598.65 562.81,596.86 560.29,594.43 558.62,591.35"/>
    </edge>
    <edge id=":459_2" function="internal">
        <lane id=":459_2_0" index="0" disallow="pedestrian" speed="8.03" length="4.46" shape="564.63,589.15 565.52,590.67 566.97,591.91 567.68,592.25"/>
    </edge>
    <edge id=":459_3" function="internal">
        <lane id=":459_3_0" index="0" disallow="pedestrian" speed="11.21" length="13.94" shape="564.63,589.15 565.72,593.02 566.04,596.56 565.59,599.76 564.35,602.63"/>
        <lane id=":459_3_1" index="1" disallow="pedestrian" speed="10.04" length="11.08" shape="561.62,590.25 562.54,593.41 562.84,596.26 562.53,598.78 561.61,600.98"/>
    </edge>
    <edge id=":459_7" function="internal">
        <lane id=":459_7_0" index="0" disallow="pedestrian" speed="8.03" length="4.06" shape="567.68,592.25 568.97,592.85 571.52,593.51"/>
    </edge>
    <edge id=":459_5" function="internal">
        <lane id=":459_5_0" index="0" disallow="pedestrian" speed="8.71" length="8.22" shape="558.87,599.33 559.48,597.79 559.64,595.95 559.35,593.80 558.62,591.35"/>
    </edge>
    <edge id=":459_6" function="internal">
        <lane id=":459_6_0" index="0" disallow="pedestrian" speed="8.98" length="13.09" shape="558.87,599.33 560.61,597.52 563.20,596.48 566.65,596.19 570.95,596.66"/>
    </edge>
    <edge id=":459_c0" function="crossing" crossingEdges="696 -696">
        <lane id=":459_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="569.83,591.58 568.14,601.03" outlineShape="571.80,591.93 570.11,601.38 570.09,601.48 570.11,601.38 569.20,601.30 568.36,601.39 567.59,601.65 566.90,602.08 566.27,602.68 566.14,602.87 566.17,600.68 567.87,591.23 567.97,590.65 569.06,591.18 570.32,591.60"/>
    </edge>
    <edge id=":459_c1" function="crossing" crossingEdges="-460 460">
        <lane id=":459_c1_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="557.81,593.78 566.82,590.47" outlineShape="557.12,591.90 566.13,588.59 566.22,588.56 566.54,589.38 567.17,590.07 568.00,590.67 569.06,591.18 569.91,591.47 558.04,595.83 557.89,594.63 557.59,593.33"/>
    </edge>
    <edge id=":459_c2" function="crossing" crossingEdges="682 -682">
        <lane id=":459_c2_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="566.75,601.74 558.53,596.79" outlineShape="565.72,603.45 557.50,598.50 557.41,598.45 557.50,598.50 557.84,597.73 558.02,596.83 558.04,595.80 557.89,594.63 557.74,593.97 570.02,601.37 569.20,601.30 568.36,601.39 567.59,601.65 566.90,602.08 566.27,602.68"/>
    </edge>
    <edge id=":459_w0" function="walkingarea">
        <lane id=":459_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.72" width="4.00" shape="565.72,603.45 567.43,604.49 569.75,603.35 570.11,601.38 569.20,601.30 568.36,601.39 567.59,601.65 566.90,602.08 566.27,602.68"/>
    </edge>
    <edge id=":459_w1" function="walkingarea">
        <lane id=":459_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.80" width="4.00" shape="571.80,591.93 572.16,589.96 568.01,587.90 566.13,588.59 566.54,589.38 567.17,590.07 568.00,590.67 569.06,591.18 570.32,591.60"/>
    </edge>
    <edge id=":459_w2" function="walkingarea">
        <lane id=":459_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.80" width="4.00" shape="557.12,591.90 555.24,592.59 555.78,597.47 557.50,598.50 557.84,597.73 558.02,596.83 558.04,595.80 557.89,594.63 557.59,593.33"/>
    </edge>
    <edge id=":47_0" function="internal">
        <lane id=":47_0_0" index="0" disallow="pedestrian" speed="5.67" length="3.30" shape="432.54,212.81 431.72,212.62 430.92,212.62 430.14,212.81 429.39,213.20"/>
    </edge>
    <edge id=":47_1" function="internal">
        <lane id=":47_1_0" index="0" disallow="pedestrian" speed="7.54" length="6.23" shape="427.63,210.53 429.05,209.79 430.52,209.42 432.03,209.42 433.59,209.79"/>
    </edge>
    <edge id=":47_c0" function="crossing" crossingEdges="118 -118">
        <lane id=":47_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="432.23,207.62 430.13,213.67" outlineShape="434.12,208.28 431.99,214.42 430.26,214.54 431.36,216.21 432.02,214.32 428.24,213.01 430.34,206.96 430.02,207.89 430.32,207.83 431.56,207.78 432.83,207.93"/>
    </edge>
    <edge id=":47_w0" function="walkingarea">
        <lane id=":47_w0_0" index="0" allow="pedestrian" speed="2.78" length="1.65" width="4.00" shape="430.26,214.54 431.36,216.21 432.02,214.32 431.71,214.24 431.41,214.20 431.11,214.22 430.83,214.28 430.54,214.38"/>
    </edge>
    <edge id=":47_w1" function="walkingarea">
        <lane id=":47_w1_0" index="0" allow="pedestrian" speed="2.78" length="5.54" width="4.00" shape="434.12,208.28 434.77,206.39 433.18,205.95 431.61,205.77 430.08,205.83 428.57,206.14 427.10,206.70 425.66,207.52 426.75,209.19 427.92,208.53 429.11,208.08 430.32,207.83 431.56,207.78 432.83,207.93"/>
    </edge>
    <edge id=":53_0" function="internal">
        <lane id=":53_0_0" index="0" disallow="pedestrian" speed="10.37" length="14.08" shape="656.18,404.81 655.06,402.60 652.13,400.47 647.39,398.44 644.68,397.63"/>
    </edge>
    <edge id=":53_1" function="internal">
        <lane id=":53_1_0" index="0" disallow="pedestrian" speed="13.89" length="24.32" shape="656.18,404.81 655.03,398.65 653.23,393.90 651.15,388.79 649.18,381.52"/>
        <lane id=":53_1_1" index="1" disallow="pedestrian" speed="13.89" length="24.32" shape="656.18,404.81 655.51,398.54 654.79,393.57 653.80,388.24 652.32,380.89"/>
    </edge>
    <edge id=":53_3" function="internal">
        <lane id=":53_3_0" index="0" disallow="pedestrian" speed="11.14" length="4.64" shape="656.18,404.81 656.37,400.18"/>
    </edge>
    <edge id=":53_14" function="internal">
        <lane id=":53_14_0" index="0" disallow="pedestrian" speed="10.37" length="4.00" shape="644.68,397.63 640.84,396.49"/>
    </edge>
    <edge id=":53_15" function="internal">
        <lane id=":53_15_0" index="0" disallow="pedestrian" speed="11.14" length="14.50" shape="656.37,400.18 656.38,400.06 657.92,395.86 660.81,392.21 665.05,389.10"/>
    </edge>
    <edge id=":53_4" function="internal">
        <lane id=":53_4_0" index="0" disallow="pedestrian" speed="10.05" length="11.41" shape="666.65,391.88 663.18,394.40 660.81,397.35 659.63,400.47"/>
    </edge>
    <edge id=":53_5" function="internal">
        <lane id=":53_5_0" index="0" disallow="pedestrian" speed="13.89" length="21.96" shape="666.65,391.88 660.79,394.66 655.45,395.67 649.45,395.16 645.54,394.27"/>
    </edge>
    <edge id=":53_6" function="internal">
        <lane id=":53_6_0" index="0" disallow="pedestrian" speed="8.90" length="5.05" shape="666.65,391.88 661.87,393.48"/>
    </edge>
    <edge id=":53_16" function="internal">
        <lane id=":53_16_0" index="0" disallow="pedestrian" speed="10.05" length="4.06" shape="659.63,400.47 659.54,400.72 659.36,404.51"/>
    </edge>
    <edge id=":53_17" function="internal">
        <lane id=":53_17_0" index="0" disallow="pedestrian" speed="13.89" length="4.00" shape="645.54,394.27 641.63,393.39"/>
    </edge>
    <edge id=":53_18" function="internal">
        <lane id=":53_18_0" index="0" disallow="pedestrian" speed="8.90" length="17.16" shape="661.87,393.48 661.68,393.54 657.64,392.26 654.52,388.05 652.32,380.89"/>
    </edge>
    <edge id=":53_7" function="internal">
        <lane id=":53_7_0" index="0" disallow="pedestrian" speed="6.78" length="7.77" shape="655.46,380.26 656.68,384.23 658.42,386.56 659.09,386.77"/>
    </edge>
    <edge id=":53_8" function="internal">
        <lane id=":53_8_0" index="0" disallow="pedestrian" speed="13.89" length="24.58" shape="655.46,380.26 656.77,386.78 657.80,392.33 658.63,397.90 659.36,404.51"/>
    </edge>
    <edge id=":53_9" function="internal">
        <lane id=":53_9_0" index="0" disallow="pedestrian" speed="9.11" length="5.21" shape="655.46,380.26 655.78,385.46"/>
    </edge>
    <edge id=":53_19" function="internal">
        <lane id=":53_19_0" index="0" disallow="pedestrian" speed="6.78" length="4.59" shape="659.09,386.77 660.68,387.27 663.45,386.33"/>
    </edge>
    <edge id=":53_20" function="internal">
        <lane id=":53_20_0" index="0" disallow="pedestrian" speed="9.11" length="19.89" shape="655.78,385.46 655.92,387.67 653.77,392.32 649.01,394.23 641.63,393.39"/>
    </edge>
    <edge id=":53_10" function="internal">
        <lane id=":53_10_0" index="0" disallow="pedestrian" speed="6.19" length="6.60" shape="643.22,387.19 646.40,387.55 648.45,386.73 648.95,385.65"/>
    </edge>
    <edge id=":53_11" function="internal">
        <lane id=":53_11_0" index="0" disallow="pedestrian" speed="13.89" length="17.15" shape="643.22,387.19 649.29,388.82 653.73,389.60 657.97,388.95 659.83,388.06"/>
        <lane id=":53_11_1" index="1" disallow="pedestrian" speed="13.89" length="19.66" shape="642.43,390.29 649.21,392.08 654.18,392.87 658.92,392.07 661.44,390.85"/>
    </edge>
    <edge id=":53_13" function="internal">
        <lane id=":53_13_0" index="0" disallow="pedestrian" speed="11.78" length="6.58" shape="642.43,390.29 648.65,392.42"/>
    </edge>
    <edge id=":53_21" function="internal">
        <lane id=":53_21_0" index="0" disallow="pedestrian" speed="6.19" length="4.23" shape="648.95,385.65 649.38,384.72 649.18,381.52"/>
    </edge>
    <edge id=":53_22" function="internal">
        <lane id=":53_22_0" index="0" disallow="pedestrian" speed="13.89" length="4.01" shape="659.83,388.06 663.45,386.33"/>
        <lane id=":53_22_1" index="1" disallow="pedestrian" speed="13.89" length="4.01" shape="661.44,390.85 665.05,389.10"/>
    </edge>
    <edge id=":53_23" function="internal">
        <lane id=":53_23_0" index="0" disallow="pedestrian" speed="11.78" length="16.98" shape="648.65,392.42 649.48,392.71 654.65,395.88 657.95,399.82 659.36,404.51"/>
    </edge>
    <edge id=":53_c0" function="crossing" crossingEdges="127 -127">
        <lane id=":53_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="660.77,402.37 654.40,402.97" outlineShape="660.96,404.36 654.58,404.96 654.10,403.83 652.87,402.68 650.89,401.53 650.42,401.33 661.33,400.31 660.95,402.11"/>
    </edge>
    <edge id=":53_c1" function="crossing" crossingEdges="153 -153">
        <lane id=":53_c1_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="660.92,385.94 665.72,394.26" outlineShape="662.66,384.95 667.45,393.26 665.28,394.72 664.23,395.69 663.98,395.26 659.19,386.94 658.96,384.61 659.18,384.89 660.19,385.45 661.35,385.47"/>
    </edge>
    <edge id=":53_c2" function="crossing" crossingEdges="123 -123">
        <lane id=":53_c2_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="648.01,383.80 657.42,381.90" outlineShape="647.61,381.84 657.02,379.94 657.12,379.92 657.02,379.94 657.59,382.14 658.30,383.77 657.81,383.86 648.40,385.76 646.29,385.78 647.12,385.33 647.62,384.52 647.79,383.36"/>
    </edge>
    <edge id=":53_c3" function="crossing" crossingEdges="-54 54">
        <lane id=":53_c3_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="642.38,398.53 645.55,386.13" outlineShape="640.42,398.14 643.64,385.54 645.12,385.89 646.29,385.78 647.12,385.33 647.62,384.52 647.49,386.63 644.32,399.03"/>
    </edge>
    <edge id=":53_w0" function="walkingarea">
        <lane id=":53_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.94" width="4.00" shape="640.45,398.04 639.95,399.98 652.59,405.15 654.58,404.96 654.10,403.83 652.87,402.68 650.89,401.53 648.16,400.38 644.68,399.21"/>
    </edge>
    <edge id=":53_w1" function="walkingarea">
        <lane id=":53_w1_0" index="0" allow="pedestrian" speed="2.78" length="7.89" width="4.00" shape="660.96,404.36 662.95,404.17 668.45,395.00 667.45,393.26 665.28,394.72 663.55,396.33 662.25,398.10 661.39,400.03 660.95,402.11"/>
    </edge>
    <edge id=":53_w2" function="walkingarea">
        <lane id=":53_w2_0" index="0" allow="pedestrian" speed="2.78" length="4.65" width="4.00" shape="662.66,384.95 661.66,383.21 658.98,379.55 657.02,379.94 657.59,382.14 658.31,383.78 659.18,384.89 660.19,385.45 661.35,385.47"/>
    </edge>
    <edge id=":53_w3" function="walkingarea">
        <lane id=":53_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.36" width="4.00" shape="647.61,381.84 645.65,382.23 644.11,383.70 643.61,385.64 645.12,385.89 646.29,385.78 647.12,385.33 647.62,384.52 647.79,383.36"/>
    </edge>
    <edge id=":569_0" function="internal">
        <lane id=":569_0_0" index="0" disallow="pedestrian" speed="13.89" length="15.51" shape="508.87,694.73 506.46,698.72 504.74,701.41 502.88,704.00 500.02,707.68"/>
        <lane id=":569_0_1" index="1" disallow="pedestrian" speed="13.89" length="15.51" shape="506.12,693.08 503.78,696.97 502.10,699.59 500.29,702.12 497.50,705.71"/>
    </edge>
    <edge id=":569_2" function="internal">
        <lane id=":569_2_0" index="0" disallow="pedestrian" speed="7.87" length="4.33" shape="506.12,693.08 503.38,696.43"/>
    </edge>
    <edge id=":569_7" function="internal">
        <lane id=":569_7_0" index="0" disallow="pedestrian" speed="7.87" length="11.09" shape="503.38,696.43 500.33,697.89 496.98,697.46 493.32,695.14"/>
    </edge>
    <edge id=":569_3" function="internal">
        <lane id=":569_3_0" index="0" disallow="pedestrian" speed="6.34" length="9.61" shape="495.41,692.71 497.69,694.16 499.78,694.43 501.67,693.52 503.38,691.43"/>
    </edge>
    <edge id=":569_4" function="internal">
        <lane id=":569_4_0" index="0" disallow="pedestrian" speed="8.30" length="14.85" shape="495.41,692.71 498.29,695.89 499.60,699.11 499.34,702.38 497.50,705.71"/>
    </edge>
    <edge id=":569_5" function="internal">
        <lane id=":569_5_0" index="0" disallow="pedestrian" speed="6.87" length="5.72" shape="494.99,703.73 496.14,701.59 496.25,699.44 495.80,698.40"/>
    </edge>
    <edge id=":569_6" function="internal">
        <lane id=":569_6_0" index="0" disallow="pedestrian" speed="13.89" length="14.92" shape="494.99,703.73 497.70,700.23 499.47,697.77 501.10,695.22 503.38,691.43"/>
    </edge>
    <edge id=":569_8" function="internal">
        <lane id=":569_8_0" index="0" disallow="pedestrian" speed="6.87" length="4.14" shape="495.80,698.40 495.31,697.29 493.32,695.14"/>
    </edge>
    <edge id=":569_c0" function="crossing" crossingEdges="-682 682">
        <lane id=":569_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="500.98,692.31 509.20,697.27" outlineShape="502.01,690.60 510.24,695.55 509.88,700.01 510.18,699.53 511.95,696.59 510.32,695.61 508.17,698.98 499.95,694.03 498.39,692.60 498.54,692.66 499.50,692.69 500.39,692.36 501.23,691.66"/>
    </edge>
    <edge id=":569_c1" function="crossing" crossingEdges="-570 570">
        <lane id=":569_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="493.80,697.66 497.97,692.80" outlineShape="492.28,696.36 496.45,691.50 497.52,692.26 498.54,692.66 499.50,692.69 500.39,692.36 500.52,692.26 499.48,694.10 495.32,698.96 494.59,699.81 494.57,699.61 494.16,698.54 493.39,697.45"/>
    </edge>
    <edge id=":569_c2" function="crossing" crossingEdges="804 -804">
        <lane id=":569_c2_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="502.51,707.10 494.96,701.17" outlineShape="501.28,708.67 493.73,702.75 494.36,701.71 494.64,700.67 494.57,699.61 494.16,698.54 493.39,697.45 493.14,697.20 503.73,705.51 503.36,706.00"/>
    </edge>
    <edge id=":569_w0" function="walkingarea">
        <lane id=":569_w0_0" index="0" allow="pedestrian" speed="2.78" length="10.05" width="4.00" shape="501.28,708.67 502.85,709.90 504.97,707.19 506.50,705.17 507.71,703.46 508.85,701.70 510.18,699.53 511.95,696.59 510.24,695.55 508.49,698.45 507.18,700.59 506.06,702.32 504.87,704.00 503.36,706.00"/>
    </edge>
    <edge id=":569_w1" function="walkingarea">
        <lane id=":569_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.34" width="4.00" shape="502.01,690.60 500.30,689.57 497.75,689.98 496.45,691.50 497.52,692.26 498.54,692.66 499.50,692.69 500.39,692.36 501.23,691.66"/>
    </edge>
    <edge id=":569_w2" function="walkingarea">
        <lane id=":569_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.86" width="4.00" shape="492.28,696.36 490.98,697.87 492.15,701.51 493.73,702.75 494.36,701.71 494.64,700.67 494.57,699.61 494.16,698.54 493.39,697.45"/>
    </edge>
    <edge id=":573_0" function="internal">
        <lane id=":573_0_0" index="0" disallow="pedestrian" speed="13.89" length="14.36" shape="354.38,694.26 351.02,691.57 348.66,689.55 346.06,688.31 342.01,687.97"/>
    </edge>
    <edge id=":573_1" function="internal">
        <lane id=":573_1_0" index="0" disallow="pedestrian" speed="8.52" length="14.79" shape="354.38,694.26 349.97,690.36 347.97,686.50 348.40,682.66 348.82,682.11"/>
    </edge>
    <edge id=":573_6" function="internal">
        <lane id=":573_6_0" index="0" disallow="pedestrian" speed="8.52" length="4.06" shape="348.82,682.11 351.25,678.86"/>
    </edge>
    <edge id=":573_2" function="internal">
        <lane id=":573_2_0" index="0" disallow="pedestrian" speed="6.31" length="5.50" shape="355.62,683.53 353.89,685.69 353.41,687.76 353.63,688.33"/>
    </edge>
    <edge id=":573_3" function="internal">
        <lane id=":573_3_0" index="0" disallow="pedestrian" speed="13.04" length="13.83" shape="353.44,681.19 350.54,684.14 348.39,686.21 345.91,687.47 342.01,687.97"/>
    </edge>
    <edge id=":573_7" function="internal">
        <lane id=":573_7_0" index="0" disallow="pedestrian" speed="6.31" length="4.29" shape="353.63,688.33 354.18,689.74 356.21,691.63"/>
    </edge>
    <edge id=":573_4" function="internal">
        <lane id=":573_4_0" index="0" disallow="pedestrian" speed="11.26" length="6.12" shape="341.81,681.58 344.85,681.56 347.03,681.42 347.87,681.09"/>
    </edge>
    <edge id=":573_5" function="internal">
        <lane id=":573_5_0" index="0" disallow="pedestrian" speed="13.89" length="16.39" shape="341.91,684.77 346.57,685.11 349.59,686.41 352.34,688.61 356.21,691.63"/>
    </edge>
    <edge id=":573_8" function="internal">
        <lane id=":573_8_0" index="0" disallow="pedestrian" speed="11.26" length="4.09" shape="347.87,681.09 348.95,680.67 351.25,678.86"/>
    </edge>
    <edge id=":573_c0" function="crossing" crossingEdges="805 -805">
        <lane id=":573_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="355.48,689.17 351.83,694.43" outlineShape="357.12,690.31 353.41,695.65 351.23,693.84 350.36,693.04 350.18,693.29 353.83,688.03 355.35,686.59 355.30,686.68 355.18,687.63 355.44,688.55 356.09,689.45"/>
    </edge>
    <edge id=":573_c1" function="crossing" crossingEdges="-574 574">
        <lane id=":573_c1_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="348.70,679.05 355.25,686.07" outlineShape="350.16,677.69 356.71,684.70 355.82,685.71 355.30,686.68 355.18,687.63 355.44,688.55 355.50,688.64 353.79,687.43 347.24,680.42 346.68,679.82 347.54,679.57 348.74,678.88"/>
    </edge>
    <edge id=":573_c2" function="crossing" crossingEdges="809 -809">
        <lane id=":573_c2_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="344.05,689.51 343.76,679.92" outlineShape="342.05,689.57 341.76,679.98 341.76,679.88 343.67,679.97 345.17,679.98 345.76,679.94 346.07,690.05 344.77,689.69"/>
    </edge>
    <edge id=":573_w0" function="walkingarea">
        <lane id=":573_w0_0" index="0" allow="pedestrian" speed="2.78" length="7.94" width="4.00" shape="342.05,689.57 342.11,691.57 352.33,697.21 353.47,695.57 351.23,693.84 349.59,692.34 348.19,691.12 346.70,690.22 344.77,689.69"/>
    </edge>
    <edge id=":573_w1" function="walkingarea">
        <lane id=":573_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.34" width="4.00" shape="357.12,690.31 358.26,688.67 358.08,686.16 356.71,684.70 355.82,685.71 355.30,686.68 355.18,687.63 355.44,688.55 356.09,689.45"/>
    </edge>
    <edge id=":573_w2" function="walkingarea">
        <lane id=":573_w2_0" index="0" allow="pedestrian" speed="2.78" length="5.15" width="4.00" shape="350.16,677.69 348.80,676.23 341.70,677.98 341.76,679.98 343.67,679.97 345.17,679.98 346.40,679.90 347.54,679.57 348.74,678.88"/>
    </edge>
    <edge id=":6_0" function="internal">
        <lane id=":6_0_0" index="0" disallow="pedestrian" speed="6.43" length="4.98" shape="548.76,372.97 546.21,372.70 544.24,373.33 544.00,373.59"/>
    </edge>
    <edge id=":6_1" function="internal">
        <lane id=":6_1_0" index="0" disallow="pedestrian" speed="13.89" length="13.35" shape="548.76,372.97 544.81,371.99 542.11,371.24 539.52,370.22 535.88,368.41"/>
        <lane id=":6_1_1" index="1" disallow="pedestrian" speed="13.89" length="13.35" shape="549.55,369.87 545.81,368.95 543.26,368.25 540.80,367.28 537.36,365.57"/>
    </edge>
    <edge id=":6_8" function="internal">
        <lane id=":6_8_0" index="0" disallow="pedestrian" speed="6.43" length="4.29" shape="544.00,373.59 542.84,374.86 542.03,377.29"/>
    </edge>
    <edge id=":6_3" function="internal">
        <lane id=":6_3_0" index="0" disallow="pedestrian" speed="13.89" length="11.87" shape="540.33,359.90 543.37,361.41 545.55,362.25 547.82,362.86 551.14,363.67"/>
        <lane id=":6_3_1" index="1" disallow="pedestrian" speed="13.89" length="11.87" shape="538.84,362.74 542.09,364.35 544.40,365.25 546.82,365.90 550.34,366.77"/>
    </edge>
    <edge id=":6_5" function="internal">
        <lane id=":6_5_0" index="0" disallow="pedestrian" speed="9.54" length="2.75" shape="538.84,362.74 540.90,364.56"/>
    </edge>
    <edge id=":6_9" function="internal">
        <lane id=":6_9_0" index="0" disallow="pedestrian" speed="9.54" length="13.09" shape="540.90,364.56 541.04,364.69 542.30,367.77 542.63,371.97 542.03,377.29"/>
    </edge>
    <edge id=":6_6" function="internal">
        <lane id=":6_6_0" index="0" disallow="pedestrian" speed="7.51" length="5.21" shape="538.88,376.72 539.11,373.89 538.69,371.56"/>
    </edge>
    <edge id=":6_7" function="internal">
        <lane id=":6_7_0" index="0" disallow="pedestrian" speed="8.61" length="13.42" shape="538.88,376.72 540.44,371.49 542.86,368.08 546.17,366.51 546.28,366.52"/>
    </edge>
    <edge id=":6_10" function="internal">
        <lane id=":6_10_0" index="0" disallow="pedestrian" speed="7.51" length="4.30" shape="538.69,371.56 537.61,369.74 535.88,368.41"/>
    </edge>
    <edge id=":6_11" function="internal">
        <lane id=":6_11_0" index="0" disallow="pedestrian" speed="8.61" length="4.07" shape="546.28,366.52 550.34,366.77"/>
    </edge>
    <edge id=":6_c0" function="crossing" crossingEdges="54 -54">
        <lane id=":6_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="549.59,361.63 546.43,374.03" outlineShape="551.53,362.12 548.34,374.62 547.12,374.32 546.05,374.41 545.17,374.77 544.46,375.43 544.33,375.66 544.49,373.53 547.66,361.13 549.23,361.55"/>
    </edge>
    <edge id=":6_c1" function="crossing" crossingEdges="-7 7">
        <lane id=":6_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="536.91,370.75 542.84,359.41" outlineShape="535.14,369.83 541.07,358.48 541.11,358.39 541.07,358.48 543.17,359.55 544.67,360.22 537.48,373.98 537.47,373.48 537.22,372.28 536.75,371.28 536.05,370.46"/>
    </edge>
    <edge id=":6_c2" function="crossing" crossingEdges="-291 291">
        <lane id=":6_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="543.96,375.61 537.67,374.47" outlineShape="543.61,377.58 537.31,376.44 537.21,376.42 537.31,376.44 537.50,374.87 537.47,373.48 537.24,372.36 538.02,372.50 544.32,373.64 546.32,374.39 546.05,374.41 545.17,374.77 544.46,375.43 543.94,376.36"/>
    </edge>
    <edge id=":6_w0" function="walkingarea">
        <lane id=":6_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.32" width="4.00" shape="543.61,377.58 545.58,377.93 547.87,376.46 548.36,374.52 547.12,374.32 546.05,374.41 545.17,374.77 544.46,375.43 543.94,376.36"/>
    </edge>
    <edge id=":6_w1" function="walkingarea">
        <lane id=":6_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.76" width="4.00" shape="551.53,362.12 552.03,360.18 541.99,356.71 541.07,358.48 543.17,359.55 544.77,360.26 546.13,360.75 547.52,361.14 549.23,361.55"/>
    </edge>
    <edge id=":6_w2" function="walkingarea">
        <lane id=":6_w2_0" index="0" allow="pedestrian" speed="2.78" length="4.07" width="4.00" shape="535.14,369.83 534.21,371.60 535.34,376.08 537.31,376.44 537.50,374.87 537.47,373.48 537.22,372.28 536.75,371.28 536.05,370.46"/>
    </edge>
    <edge id=":62_0" function="internal">
        <lane id=":62_0_0" index="0" disallow="pedestrian" speed="13.89" length="13.50" shape="275.67,468.94 272.37,466.74 269.87,465.61 267.16,464.98 263.22,464.26"/>
    </edge>
    <edge id=":62_1" function="internal">
        <lane id=":62_1_0" index="0" disallow="pedestrian" speed="8.60" length="3.01" shape="275.67,468.94 273.64,466.71"/>
    </edge>
    <edge id=":62_6" function="internal">
        <lane id=":62_6_0" index="0" disallow="pedestrian" speed="8.60" length="11.87" shape="273.64,466.71 273.49,466.55 272.66,463.50 273.18,459.79 275.03,455.42"/>
    </edge>
    <edge id=":62_2" function="internal">
        <lane id=":62_2_0" index="0" disallow="pedestrian" speed="6.38" length="7.77" shape="277.85,456.93 277.12,458.89 277.14,460.69 277.91,462.31 279.42,463.75"/>
    </edge>
    <edge id=":62_3" function="internal">
        <lane id=":62_3_0" index="0" disallow="pedestrian" speed="10.03" length="17.66" shape="277.85,456.93 275.08,460.85 271.72,463.37 267.76,464.51 263.22,464.26"/>
    </edge>
    <edge id=":62_4" function="internal">
        <lane id=":62_4_0" index="0" disallow="pedestrian" speed="8.26" length="7.65" shape="263.83,461.11 265.89,460.96 267.97,459.71 270.07,457.36"/>
    </edge>
    <edge id=":62_5" function="internal">
        <lane id=":62_5_0" index="0" disallow="pedestrian" speed="13.89" length="14.89" shape="263.83,461.11 268.18,461.92 271.16,462.65 273.91,463.91 277.54,466.35"/>
    </edge>
    <edge id=":62_7" function="internal">
        <lane id=":62_7_0" index="0" disallow="pedestrian" speed="8.26" length="4.06" shape="270.07,457.36 272.21,453.90"/>
    </edge>
    <edge id=":62_c0" function="crossing" crossingEdges="-288 288">
        <lane id=":62_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="278.73,461.28 273.11,469.07" outlineShape="280.36,462.46 274.73,470.24 272.51,468.71 271.37,468.06 271.49,467.89 277.11,460.11 278.86,458.62 278.70,459.49 278.76,460.31 279.06,461.08 279.59,461.80"/>
    </edge>
    <edge id=":62_c1" function="crossing" crossingEdges="-63 63">
        <lane id=":62_c1_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="269.85,454.91 278.31,459.45" outlineShape="270.80,453.15 279.26,457.69 278.86,458.62 278.70,459.49 278.76,460.31 279.06,461.08 279.59,461.80 277.37,461.21 268.91,456.67 268.68,456.55 269.58,455.26"/>
    </edge>
    <edge id=":62_c2" function="crossing" crossingEdges="1672 -1672">
        <lane id=":62_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="264.88,466.21 266.10,459.93" outlineShape="262.91,465.83 264.14,459.54 264.16,459.45 264.14,459.54 265.14,459.52 266.18,459.09 267.27,458.23 267.73,457.71 268.07,460.31 266.84,466.59 265.58,466.32"/>
    </edge>
    <edge id=":62_w0" function="walkingarea">
        <lane id=":62_w0_0" index="0" allow="pedestrian" speed="2.78" length="7.74" width="4.00" shape="262.91,465.83 262.53,467.79 273.56,471.86 274.73,470.24 272.51,468.71 270.77,467.72 269.23,467.10 267.59,466.69 265.58,466.32"/>
    </edge>
    <edge id=":62_w1" function="walkingarea">
        <lane id=":62_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.80" width="4.00" shape="280.36,462.46 281.53,460.84 281.02,458.64 279.26,457.69 278.86,458.62 278.70,459.49 278.76,460.31 279.06,461.08 279.59,461.80"/>
    </edge>
    <edge id=":62_w2" function="walkingarea">
        <lane id=":62_w2_0" index="0" allow="pedestrian" speed="2.78" length="5.61" width="4.00" shape="270.80,453.15 269.04,452.20 264.52,457.58 264.14,459.54 265.14,459.52 266.18,459.09 267.27,458.23 268.40,456.95 269.58,455.26"/>
    </edge>
    <edge id=":64_0" function="internal">
        <lane id=":64_0_0" index="0" disallow="pedestrian" speed="10.05" length="10.25" shape="200.43,372.57 195.04,372.38 190.88,372.78 190.24,372.99"/>
    </edge>
    <edge id=":64_1" function="internal">
        <lane id=":64_1_0" index="0" disallow="pedestrian" speed="9.17" length="16.65" shape="200.68,369.37 195.05,368.11 191.41,365.35 189.74,361.09 189.83,359.36"/>
    </edge>
    <edge id=":64_6" function="internal">
        <lane id=":64_6_0" index="0" disallow="pedestrian" speed="10.05" length="4.70" shape="190.24,372.99 187.96,373.74 186.26,375.28"/>
    </edge>
    <edge id=":64_7" function="internal">
        <lane id=":64_7_0" index="0" disallow="pedestrian" speed="9.17" length="4.04" shape="189.83,359.36 190.05,355.33"/>
    </edge>
    <edge id=":64_2" function="internal">
        <lane id=":64_2_0" index="0" disallow="pedestrian" speed="6.38" length="5.15" shape="196.33,356.58 196.18,359.21 196.95,361.16 197.29,361.42"/>
    </edge>
    <edge id=":64_3" function="internal">
        <lane id=":64_3_0" index="0" disallow="pedestrian" speed="13.89" length="20.70" shape="193.19,355.96 191.97,362.01 190.88,366.17 189.21,370.05 186.26,375.28"/>
    </edge>
    <edge id=":64_8" function="internal">
        <lane id=":64_8_0" index="0" disallow="pedestrian" speed="6.38" length="4.29" shape="197.29,361.42 198.61,362.42 201.18,362.99"/>
    </edge>
    <edge id=":64_4" function="internal">
        <lane id=":64_4_0" index="0" disallow="pedestrian" speed="13.89" length="19.63" shape="183.51,373.65 186.35,368.60 187.92,364.93 188.92,361.04 190.05,355.33"/>
    </edge>
    <edge id=":64_5" function="internal">
        <lane id=":64_5_0" index="0" disallow="pedestrian" speed="11.56" length="4.18" shape="183.51,373.65 186.15,370.41"/>
    </edge>
    <edge id=":64_9" function="internal">
        <lane id=":64_9_0" index="0" disallow="pedestrian" speed="11.56" length="15.85" shape="186.15,370.41 186.47,370.02 190.36,367.57 195.18,366.29 200.93,366.18"/>
    </edge>
    <edge id=":64_c0" function="crossing" crossingEdges="-65 65">
        <lane id=":64_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="199.31,361.24 198.32,374.01" outlineShape="201.30,361.40 200.31,374.16 200.30,374.26 196.90,373.98 196.31,373.98 196.32,373.85 197.31,361.09 197.87,359.04 197.90,359.25 198.33,360.11 199.04,360.75 200.03,361.18"/>
    </edge>
    <edge id=":64_c1" function="crossing" crossingEdges="158 -158">
        <lane id=":64_c1_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="188.09,356.98 197.50,358.86" outlineShape="188.48,355.01 197.89,356.90 197.76,358.18 197.90,359.25 198.33,360.11 199.04,360.75 199.23,360.84 197.11,360.82 187.70,358.94"/>
    </edge>
    <edge id=":64_c2" function="crossing" crossingEdges="1673 -1673">
        <lane id=":64_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="188.65,374.37 183.15,371.11" outlineShape="187.64,376.09 182.13,372.83 184.13,369.37 192.22,374.16 191.63,374.22 189.78,374.64 188.45,375.27"/>
    </edge>
    <edge id=":64_w0" function="walkingarea">
        <lane id=":64_w0_0" index="0" allow="pedestrian" speed="2.78" length="7.95" width="4.00" shape="187.64,376.09 189.36,377.11 200.16,376.15 200.31,374.16 196.90,373.98 194.00,373.99 191.63,374.22 189.78,374.64 188.45,375.27"/>
    </edge>
    <edge id=":64_w1" function="walkingarea">
        <lane id=":64_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.33" width="4.00" shape="201.30,361.40 201.46,359.40 199.86,357.29 197.89,356.90 197.76,358.18 197.90,359.25 198.33,360.11 199.04,360.75 200.03,361.18"/>
    </edge>
    <edge id=":64_w2" function="walkingarea">
        <lane id=":64_w2_0" index="0" allow="pedestrian" speed="2.78" length="11.95" width="4.00" shape="188.48,355.01 186.52,354.62 180.41,371.81 182.13,372.83 184.15,369.33 185.51,366.66 186.42,364.35 187.08,361.95 187.70,358.99"/>
    </edge>
    <edge id=":695_0" function="internal">
        <lane id=":695_0_0" index="0" disallow="pedestrian" speed="8.82" length="9.49" shape="640.72,615.28 639.70,613.85 638.00,612.65 635.64,611.69 632.62,610.97"/>
    </edge>
    <edge id=":695_1" function="internal">
        <lane id=":695_1_0" index="0" disallow="pedestrian" speed="10.78" length="13.01" shape="640.72,615.28 640.08,612.78 640.21,609.88 641.11,606.56 642.78,602.83"/>
    </edge>
    <edge id=":695_2" function="internal">
        <lane id=":695_2_0" index="0" disallow="pedestrian" speed="8.88" length="8.66" shape="645.62,604.31 645.11,605.91 645.10,607.84 645.59,610.09 646.57,612.67"/>
    </edge>
    <edge id=":695_3" function="internal">
        <lane id=":695_3_0" index="0" disallow="pedestrian" speed="9.52" length="15.76" shape="645.62,604.31 643.19,607.81 640.22,610.09 636.70,611.14 632.62,610.97"/>
    </edge>
    <edge id=":695_4" function="internal">
        <lane id=":695_4_0" index="0" disallow="pedestrian" speed="6.77" length="3.30" shape="633.75,604.67 635.67,604.74 636.99,604.32"/>
    </edge>
    <edge id=":695_5" function="internal">
        <lane id=":695_5_0" index="0" disallow="pedestrian" speed="11.22" length="15.70" shape="633.75,604.67 638.32,605.85 641.98,607.57 644.73,609.85 646.57,612.67"/>
        <lane id=":695_5_1" index="1" disallow="pedestrian" speed="10.09" length="12.59" shape="633.18,607.82 636.98,608.77 639.99,610.11 642.21,611.85 643.65,613.98"/>
    </edge>
    <edge id=":695_7" function="internal">
        <lane id=":695_7_0" index="0" disallow="pedestrian" speed="6.77" length="4.28" shape="636.99,604.32 637.34,604.21 638.76,603.08 639.94,601.35"/>
    </edge>
    <edge id=":695_c0" function="crossing" crossingEdges="925 -925">
        <lane id=":695_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="647.21,610.19 638.45,614.11" outlineShape="648.03,612.02 639.26,615.94 638.78,615.19 638.03,614.52 637.01,613.92 635.72,613.39 635.38,613.29 646.78,608.20 646.97,609.12 647.41,610.50"/>
    </edge>
    <edge id=":695_c1" function="crossing" crossingEdges="955 -955">
        <lane id=":695_c1_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="637.60,602.38 646.11,606.83" outlineShape="638.53,600.61 647.04,605.05 647.12,605.10 646.75,605.86 646.64,606.80 646.71,607.89 646.97,609.12 647.13,609.61 634.76,603.16 634.97,603.17 635.83,603.05 636.62,602.74 637.33,602.22 637.96,601.52"/>
    </edge>
    <edge id=":695_c2" function="crossing" crossingEdges="-696 696">
        <lane id=":695_c2_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="634.30,612.90 636.00,603.45" outlineShape="632.34,612.55 634.03,603.10 634.05,603.00 634.03,603.10 634.97,603.17 635.83,603.05 636.62,602.74 637.33,602.22 637.96,601.52 637.97,603.80 636.27,613.25 636.21,613.59 635.72,613.39 634.16,612.93"/>
    </edge>
    <edge id=":695_w0" function="walkingarea">
        <lane id=":695_w0_0" index="0" allow="pedestrian" speed="2.78" length="4.54" width="4.00" shape="632.34,612.55 631.98,614.51 637.44,616.75 639.26,615.94 638.78,615.19 638.03,614.52 637.01,613.92 635.72,613.39 634.16,612.93"/>
    </edge>
    <edge id=":695_w1" function="walkingarea">
        <lane id=":695_w1_0" index="0" allow="pedestrian" speed="2.78" length="4.08" width="4.00" shape="648.03,612.02 649.85,611.20 648.81,605.98 647.04,605.05 646.75,605.86 646.64,606.80 646.71,607.89 646.97,609.12 647.41,610.50"/>
    </edge>
    <edge id=":695_w2" function="walkingarea">
        <lane id=":695_w2_0" index="0" allow="pedestrian" speed="2.78" length="2.91" width="4.00" shape="638.53,600.61 636.75,599.68 634.38,601.13 634.03,603.10 634.97,603.17 635.83,603.05 636.62,602.74 637.33,602.22 637.96,601.52"/>
    </edge>
    <edge id=":8_0" function="internal">
        <lane id=":8_0_0" index="0" disallow="pedestrian" speed="6.29" length="5.57" shape="357.82,274.21 355.19,273.26 353.07,273.48 352.58,273.91"/>
    </edge>
    <edge id=":8_1" function="internal">
        <lane id=":8_1_0" index="0" disallow="pedestrian" speed="13.89" length="25.09" shape="357.82,274.21 351.05,270.30 346.14,267.28 341.43,265.09 335.28,263.64"/>
    </edge>
    <edge id=":8_2" function="internal">
        <lane id=":8_2_0" index="0" disallow="pedestrian" speed="13.89" length="5.72" shape="359.32,271.39 354.60,268.16"/>
    </edge>
    <edge id=":8_3" function="internal">
        <lane id=":8_3_0" index="0" disallow="pedestrian" speed="8.50" length="4.35" shape="359.32,271.39 355.83,268.78"/>
    </edge>
    <edge id=":8_22" function="internal">
        <lane id=":8_22_0" index="0" disallow="pedestrian" speed="6.29" length="4.28" shape="352.58,273.91 351.46,274.88 350.37,277.46"/>
    </edge>
    <edge id=":8_23" function="internal">
        <lane id=":8_23_0" index="0" disallow="pedestrian" speed="13.89" length="20.11" shape="354.60,268.16 354.01,267.75 349.86,263.12 346.89,257.52 345.09,250.92"/>
    </edge>
    <edge id=":8_24" function="internal">
        <lane id=":8_24_0" index="0" disallow="pedestrian" speed="8.50" length="17.97" shape="355.83,268.78 354.31,267.65 352.78,263.64 354.72,259.36 360.14,254.80"/>
    </edge>
    <edge id=":8_4" function="internal">
        <lane id=":8_4_0" index="0" disallow="pedestrian" speed="6.19" length="6.97" shape="361.89,257.48 359.39,259.66 358.63,261.76 359.24,263.03"/>
    </edge>
    <edge id=":8_5" function="internal">
        <lane id=":8_5_0" index="0" disallow="pedestrian" speed="13.89" length="23.87" shape="361.89,257.48 356.98,261.35 354.10,265.34 352.24,270.40 350.37,277.46"/>
    </edge>
    <edge id=":8_6" function="internal">
        <lane id=":8_6_0" index="0" disallow="pedestrian" speed="13.89" length="23.94" shape="361.89,257.48 355.60,260.96 349.16,263.17 342.44,264.07 339.29,263.88"/>
    </edge>
    <edge id=":8_7" function="internal">
        <lane id=":8_7_0" index="0" disallow="pedestrian" speed="8.89" length="19.31" shape="361.89,257.48 355.56,260.54 350.64,260.46 347.15,257.26 346.34,254.77"/>
    </edge>
    <edge id=":8_25" function="internal">
        <lane id=":8_25_0" index="0" disallow="pedestrian" speed="6.19" length="4.19" shape="359.24,263.03 359.61,263.79 362.33,265.74"/>
    </edge>
    <edge id=":8_26" function="internal">
        <lane id=":8_26_0" index="0" disallow="pedestrian" speed="13.89" length="4.02" shape="339.29,263.88 335.28,263.64"/>
    </edge>
    <edge id=":8_27" function="internal">
        <lane id=":8_27_0" index="0" disallow="pedestrian" speed="8.89" length="4.04" shape="346.34,254.77 345.09,250.92"/>
    </edge>
    <edge id=":8_8" function="internal">
        <lane id=":8_8_0" index="0" disallow="pedestrian" speed="7.54" length="12.39" shape="348.24,250.38 349.69,254.78 352.16,256.98 355.64,256.99 356.51,256.57"/>
    </edge>
    <edge id=":8_9" function="internal">
        <lane id=":8_9_0" index="0" disallow="pedestrian" speed="13.66" length="17.52" shape="348.24,250.38 349.68,254.58 352.50,258.54 356.72,262.26 358.93,263.63"/>
    </edge>
    <edge id=":8_10" function="internal">
        <lane id=":8_10_0" index="0" disallow="pedestrian" speed="13.89" length="26.57" shape="348.24,250.38 349.28,256.86 349.66,262.44 349.08,268.56 347.27,276.63"/>
    </edge>
    <edge id=":8_11" function="internal">
        <lane id=":8_11_0" index="0" disallow="pedestrian" speed="9.10" length="5.37" shape="348.24,250.38 348.40,255.75"/>
    </edge>
    <edge id=":8_28" function="internal">
        <lane id=":8_28_0" index="0" disallow="pedestrian" speed="7.54" length="4.03" shape="356.51,256.57 360.14,254.80"/>
    </edge>
    <edge id=":8_29" function="internal">
        <lane id=":8_29_0" index="0" disallow="pedestrian" speed="13.66" length="4.01" shape="358.93,263.63 362.33,265.74"/>
    </edge>
    <edge id=":8_30" function="internal">
        <lane id=":8_30_0" index="0" disallow="pedestrian" speed="9.10" length="17.78" shape="348.40,255.75 348.43,257.05 346.34,261.48 341.95,263.68 335.28,263.64"/>
    </edge>
    <edge id=":8_12" function="internal">
        <lane id=":8_12_0" index="0" disallow="pedestrian" speed="6.24" length="5.94" shape="336.22,257.31 339.16,257.33 341.09,256.36 341.45,255.60"/>
    </edge>
    <edge id=":8_13" function="internal">
        <lane id=":8_13_0" index="0" disallow="pedestrian" speed="13.89" length="20.83" shape="336.22,257.31 343.80,258.43 349.50,258.77 354.55,257.76 356.59,256.68"/>
    </edge>
    <edge id=":8_14" function="internal">
        <lane id=":8_14_0" index="0" disallow="pedestrian" speed="13.89" length="27.14" shape="336.22,257.31 344.32,258.57 349.82,259.86 355.05,261.98 362.33,265.74"/>
        <lane id=":8_14_1" index="1" disallow="pedestrian" speed="13.89" length="27.14" shape="335.75,260.48 343.53,261.68 348.82,262.92 353.84,264.96 360.83,268.56"/>
    </edge>
    <edge id=":8_16" function="internal">
        <lane id=":8_16_0" index="0" disallow="pedestrian" speed="9.71" length="7.71" shape="335.75,260.48 342.18,262.33 342.97,262.98"/>
    </edge>
    <edge id=":8_31" function="internal">
        <lane id=":8_31_0" index="0" disallow="pedestrian" speed="6.24" length="4.27" shape="341.45,255.60 342.02,254.40 341.93,251.46"/>
    </edge>
    <edge id=":8_32" function="internal">
        <lane id=":8_32_0" index="0" disallow="pedestrian" speed="13.89" length="4.02" shape="356.59,256.68 360.14,254.80"/>
    </edge>
    <edge id=":8_33" function="internal">
        <lane id=":8_33_0" index="0" disallow="pedestrian" speed="9.71" length="15.54" shape="342.97,262.98 346.24,265.64 347.94,270.41 347.27,276.63"/>
    </edge>
    <edge id=":8_17" function="internal">
        <lane id=":8_17_0" index="0" disallow="pedestrian" speed="7.87" length="10.74" shape="341.09,274.99 341.73,270.50 340.98,267.11 339.11,265.12"/>
    </edge>
    <edge id=":8_18" function="internal">
        <lane id=":8_18_0" index="0" disallow="pedestrian" speed="13.89" length="24.56" shape="341.09,274.99 342.77,268.15 343.39,263.31 343.07,258.43 341.93,251.46"/>
        <lane id=":8_18_1" index="1" disallow="pedestrian" speed="13.89" length="24.56" shape="344.18,275.81 345.97,268.57 346.62,263.46 346.28,258.30 345.09,250.92"/>
    </edge>
    <edge id=":8_20" function="internal">
        <lane id=":8_20_0" index="0" disallow="pedestrian" speed="13.89" length="6.17" shape="344.18,275.81 346.21,269.98"/>
    </edge>
    <edge id=":8_21" function="internal">
        <lane id=":8_21_0" index="0" disallow="pedestrian" speed="9.11" length="3.94" shape="344.18,275.81 345.72,272.18"/>
    </edge>
    <edge id=":8_34" function="internal">
        <lane id=":8_34_0" index="0" disallow="pedestrian" speed="7.87" length="4.14" shape="339.11,265.12 338.83,264.82 335.28,263.64"/>
    </edge>
    <edge id=":8_35" function="internal">
        <lane id=":8_35_0" index="0" disallow="pedestrian" speed="13.89" length="21.07" shape="346.21,269.98 346.93,267.92 350.29,262.58 354.59,258.61 360.14,254.80"/>
    </edge>
    <edge id=":8_36" function="internal">
        <lane id=":8_36_0" index="0" disallow="pedestrian" speed="9.11" length="18.07" shape="345.72,272.18 346.63,270.06 350.22,266.94 354.95,266.44 360.83,268.56"/>
    </edge>
    <edge id=":8_c0" function="crossing" crossingEdges="-9 9">
        <lane id=":8_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="361.32,263.39 355.30,274.68" outlineShape="363.13,264.24 357.06,275.62 357.02,275.71 357.06,275.62 355.81,275.09 354.72,274.93 353.78,275.12 353.00,275.67 353.53,273.74 359.56,262.45 360.81,260.75 360.60,261.67 360.91,262.58 361.74,263.46"/>
    </edge>
    <edge id=":8_c1" function="crossing" crossingEdges="48 -48">
        <lane id=":8_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="357.59,254.56 361.10,259.91" outlineShape="359.26,253.47 362.77,258.82 361.53,259.79 360.81,260.74 360.60,261.67 360.91,262.55 359.43,261.01 355.92,255.66 355.59,255.16 356.78,254.83"/>
    </edge>
    <edge id=":8_c2" function="crossing" crossingEdges="26 -26">
        <lane id=":8_c2_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="340.69,253.71 350.16,252.08" outlineShape="340.26,251.75 349.92,250.10 350.49,252.59 351.29,253.92 350.49,254.06 341.03,255.68 338.98,255.59 339.78,255.08 340.28,254.26 340.47,253.15"/>
    </edge>
    <edge id=":8_c3" function="crossing" crossingEdges="20 -20">
        <lane id=":8_c3_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="337.02,265.52 338.43,256.02" outlineShape="335.05,265.23 336.47,255.63 337.87,255.81 338.98,255.59 339.78,255.08 340.28,254.26 340.41,256.31 339.00,265.81 338.81,267.09 338.53,266.71 337.04,265.76"/>
    </edge>
    <edge id=":8_c4" function="crossing" crossingEdges="28 -28">
        <lane id=":8_c4_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="352.43,275.93 340.05,272.65" outlineShape="351.91,277.87 339.54,274.58 339.44,274.56 339.54,274.58 340.03,272.00 340.03,270.57 340.57,270.71 352.94,274.00 354.81,274.94 353.78,275.12 353.00,275.67 352.38,276.59"/>
    </edge>
    <edge id=":8_w0" function="walkingarea">
        <lane id=":8_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.35" width="4.00" shape="351.91,277.87 353.85,278.38 356.12,277.39 357.06,275.62 355.81,275.09 354.72,274.93 353.78,275.12 353.00,275.67 352.38,276.59"/>
    </edge>
    <edge id=":8_w1" function="walkingarea">
        <lane id=":8_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.38" width="4.00" shape="363.09,264.33 364.03,262.56 363.87,260.49 362.77,258.82 361.53,259.79 360.81,260.74 360.60,261.67 360.91,262.58 361.74,263.46"/>
    </edge>
    <edge id=":8_w2" function="walkingarea">
        <lane id=":8_w2_0" index="0" allow="pedestrian" speed="2.78" length="6.24" width="4.00" shape="359.26,253.47 358.16,251.79 351.79,249.78 349.82,250.11 350.49,252.59 351.52,254.30 352.91,255.24 354.67,255.42 356.78,254.83"/>
    </edge>
    <edge id=":8_w3" function="walkingarea">
        <lane id=":8_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.35" width="4.00" shape="340.36,251.73 338.39,252.07 336.74,253.75 336.45,255.73 337.87,255.81 338.98,255.59 339.78,255.08 340.28,254.26 340.47,253.15"/>
    </edge>
    <edge id=":8_w4" function="walkingarea">
        <lane id=":8_w4_0" index="0" allow="pedestrian" speed="2.78" length="6.38" width="4.00" shape="335.05,265.23 334.75,267.20 337.61,274.07 339.54,274.58 340.03,272.00 340.03,269.82 339.53,268.06 338.53,266.71 337.04,265.76"/>
    </edge>
    <edge id=":803_0" function="internal">
        <lane id=":803_0_0" index="0" disallow="pedestrian" speed="8.39" length="8.82" shape="464.24,766.83 460.48,765.77 457.27,765.79 455.70,766.43"/>
    </edge>
    <edge id=":803_1" function="internal">
        <lane id=":803_1_0" index="0" disallow="pedestrian" speed="13.89" length="20.72" shape="464.24,766.83 458.59,764.64 454.59,763.01 450.79,761.00 445.74,757.68"/>
    </edge>
    <edge id=":803_2" function="internal">
        <lane id=":803_2_0" index="0" disallow="pedestrian" speed="9.10" length="4.64" shape="464.24,766.83 460.21,764.52"/>
    </edge>
    <edge id=":803_14" function="internal">
        <lane id=":803_14_0" index="0" disallow="pedestrian" speed="8.39" length="4.24" shape="455.70,766.43 454.60,766.89 452.46,769.07"/>
    </edge>
    <edge id=":803_15" function="internal">
        <lane id=":803_15_0" index="0" disallow="pedestrian" speed="9.10" length="18.10" shape="460.21,764.52 458.59,763.59 455.90,759.54 456.19,754.70 459.44,749.05"/>
    </edge>
    <edge id=":803_3" function="internal">
        <lane id=":803_3_0" index="0" disallow="pedestrian" speed="6.26" length="5.81" shape="464.48,753.00 463.04,755.51 462.91,757.65 463.33,758.29"/>
    </edge>
    <edge id=":803_4" function="internal">
        <lane id=":803_4_0" index="0" disallow="pedestrian" speed="13.89" length="20.17" shape="464.48,753.00 452.46,769.07"/>
        <lane id=":803_4_1" index="1" disallow="pedestrian" speed="13.89" length="20.17" shape="461.96,751.03 449.82,767.27"/>
    </edge>
    <edge id=":803_6" function="internal">
        <lane id=":803_6_0" index="0" disallow="pedestrian" speed="9.47" length="6.50" shape="461.96,751.03 457.54,755.79"/>
    </edge>
    <edge id=":803_16" function="internal">
        <lane id=":803_16_0" index="0" disallow="pedestrian" speed="6.26" length="4.28" shape="463.33,758.29 464.10,759.44 466.61,760.88"/>
    </edge>
    <edge id=":803_17" function="internal">
        <lane id=":803_17_0" index="0" disallow="pedestrian" speed="9.47" length="12.91" shape="457.54,755.79 453.36,758.49 449.43,759.12 445.74,757.68"/>
    </edge>
    <edge id=":803_7" function="internal">
        <lane id=":803_7_0" index="0" disallow="pedestrian" speed="8.27" length="10.54" shape="447.57,755.05 450.05,755.89 452.86,755.16 455.99,752.89 456.76,752.03"/>
    </edge>
    <edge id=":803_8" function="internal">
        <lane id=":803_8_0" index="0" disallow="pedestrian" speed="13.89" length="20.05" shape="447.57,755.05 452.69,757.84 456.69,758.72 460.88,759.22 466.61,760.88"/>
        <lane id=":803_8_1" index="1" disallow="pedestrian" speed="13.89" length="20.05" shape="447.57,755.05 452.51,758.30 456.09,760.20 459.88,761.73 465.42,763.86"/>
    </edge>
    <edge id=":803_10" function="internal">
        <lane id=":803_10_0" index="0" disallow="pedestrian" speed="8.01" length="3.87" shape="447.57,755.05 450.41,757.69"/>
    </edge>
    <edge id=":803_18" function="internal">
        <lane id=":803_18_0" index="0" disallow="pedestrian" speed="8.27" length="4.01" shape="456.76,752.03 459.44,749.05"/>
    </edge>
    <edge id=":803_19" function="internal">
        <lane id=":803_19_0" index="0" disallow="pedestrian" speed="8.01" length="10.27" shape="450.41,757.69 451.73,760.60 451.53,763.79 449.82,767.27"/>
    </edge>
    <edge id=":803_11" function="internal">
        <lane id=":803_11_0" index="0" disallow="pedestrian" speed="6.52" length="4.72" shape="447.18,765.46 448.27,763.25 448.39,761.21 448.30,761.01"/>
    </edge>
    <edge id=":803_12" function="internal">
        <lane id=":803_12_0" index="0" disallow="pedestrian" speed="13.89" length="20.49" shape="447.18,765.46 459.44,749.05"/>
    </edge>
    <edge id=":803_13" function="internal">
        <lane id=":803_13_0" index="0" disallow="pedestrian" speed="10.21" length="3.83" shape="447.18,765.46 449.99,762.85"/>
    </edge>
    <edge id=":803_20" function="internal">
        <lane id=":803_20_0" index="0" disallow="pedestrian" speed="6.52" length="4.28" shape="448.30,761.01 447.55,759.36 445.74,757.68"/>
    </edge>
    <edge id=":803_21" function="internal">
        <lane id=":803_21_0" index="0" disallow="pedestrian" speed="10.21" length="15.95" shape="449.99,762.85 450.11,762.75 454.12,761.57 459.23,761.94 465.42,763.86"/>
    </edge>
    <edge id=":803_c0" function="crossing" crossingEdges="964 -964">
        <lane id=":803_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="465.34,758.66 461.79,767.58" outlineShape="467.20,759.40 463.65,768.31 463.61,768.41 463.65,768.31 461.47,767.60 459.74,767.32 459.93,766.84 463.48,757.92 464.63,756.20 464.66,757.18 465.11,758.03 465.95,758.77"/>
    </edge>
    <edge id=":803_c1" function="crossing" crossingEdges="-804 804">
        <lane id=":803_c1_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="456.95,749.64 464.51,755.56" outlineShape="458.19,748.07 465.74,753.99 464.98,755.16 464.62,756.22 464.66,757.18 465.11,758.03 463.27,757.14 455.72,751.21 455.53,751.07 456.17,750.45"/>
    </edge>
    <edge id=":803_c2" function="crossing" crossingEdges="-805 805">
        <lane id=":803_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="446.48,760.14 450.13,754.88" outlineShape="444.83,758.99 448.54,753.66 449.70,754.24 451.07,754.16 452.55,753.53 451.77,756.02 448.12,761.28 446.64,762.82 446.74,762.48 446.73,761.52 446.40,760.62 445.77,759.78"/>
    </edge>
    <edge id=":803_c3" function="crossing" crossingEdges="986 -986">
        <lane id=":803_c3_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="454.91,768.32 446.99,762.91" outlineShape="453.79,769.97 445.78,764.50 446.45,763.49 446.74,762.48 446.73,761.52 446.40,760.62 445.77,759.78 444.95,759.09 457.27,767.51 456.21,767.84 454.89,768.71"/>
    </edge>
    <edge id=":803_w0" function="walkingarea">
        <lane id=":803_w0_0" index="0" allow="pedestrian" speed="2.78" length="6.06" width="4.00" shape="453.79,769.97 455.44,771.10 462.91,770.17 463.65,768.31 461.47,767.60 459.50,767.29 457.75,767.36 456.21,767.84 454.89,768.71"/>
    </edge>
    <edge id=":803_w1" function="walkingarea">
        <lane id=":803_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.35" width="4.00" shape="467.20,759.40 467.94,757.54 467.31,755.22 465.74,753.99 464.98,755.16 464.62,756.22 464.66,757.18 465.11,758.03 465.95,758.77"/>
    </edge>
    <edge id=":803_w2" function="walkingarea">
        <lane id=":803_w2_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="458.19,748.07 456.61,746.83 449.62,752.09 448.48,753.74 449.70,754.24 451.07,754.16 452.61,753.50 454.31,752.27 456.17,750.45"/>
    </edge>
    <edge id=":803_w3" function="walkingarea">
        <lane id=":803_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="444.83,758.99 443.69,760.64 444.21,763.43 445.86,764.56 446.45,763.49 446.74,762.48 446.73,761.52 446.40,760.62 445.77,759.78"/>
    </edge>
    <edge id=":808_0" function="internal">
        <lane id=":808_0_0" index="0" disallow="pedestrian" speed="6.38" length="5.16" shape="239.48,701.24 238.89,698.67 237.61,697.02 237.20,696.86"/>
    </edge>
    <edge id=":808_1" function="internal">
        <lane id=":808_1_0" index="0" disallow="pedestrian" speed="11.68" length="32.75" shape="239.48,701.24 240.38,693.97 244.50,688.67 251.85,685.34 262.41,683.99"/>
        <lane id=":808_1_1" index="1" disallow="pedestrian" speed="10.72" length="27.43" shape="242.67,700.97 243.49,695.18 247.06,690.95 253.40,688.29 262.50,687.19"/>
    </edge>
    <edge id=":808_9" function="internal">
        <lane id=":808_9_0" index="0" disallow="pedestrian" speed="6.38" length="4.29" shape="237.20,696.86 235.65,696.28 233.02,696.45"/>
    </edge>
    <edge id=":808_3" function="internal">
        <lane id=":808_3_0" index="0" disallow="pedestrian" speed="9.05" length="19.23" shape="262.60,690.38 256.36,691.17 252.02,693.11 249.59,696.19 249.05,700.42"/>
    </edge>
    <edge id=":808_4" function="internal">
        <lane id=":808_4_0" index="0" disallow="pedestrian" speed="13.89" length="30.35" shape="262.60,690.38 255.83,691.02 249.57,692.36 242.43,694.23 233.02,696.45"/>
        <lane id=":808_4_1" index="1" disallow="pedestrian" speed="13.89" length="30.35" shape="262.60,690.38 255.72,690.53 249.24,690.80 241.87,691.59 232.36,693.32"/>
    </edge>
    <edge id=":808_6" function="internal">
        <lane id=":808_6_0" index="0" disallow="pedestrian" speed="13.89" length="31.21" shape="231.70,690.19 238.51,688.41 245.10,686.48 252.66,684.86 262.41,683.99"/>
        <lane id=":808_6_1" index="1" disallow="pedestrian" speed="13.89" length="31.21" shape="231.70,690.19 238.53,688.91 245.15,688.08 252.74,687.56 262.50,687.19"/>
    </edge>
    <edge id=":808_8" function="internal">
        <lane id=":808_8_0" index="0" disallow="pedestrian" speed="9.17" length="20.72" shape="231.70,690.19 237.47,689.81 241.75,691.43 244.55,695.06 245.86,700.69"/>
    </edge>
    <edge id=":808_c0" function="crossing" crossingEdges="1002 -1002">
        <lane id=":808_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="250.47,698.29 237.72,699.39" outlineShape="250.64,700.28 237.89,701.38 237.79,701.39 237.89,701.38 237.66,700.10 237.22,699.12 236.57,698.41 235.71,698.00 235.50,697.97 237.55,697.39 250.30,696.29 251.52,696.19 250.79,697.85"/>
    </edge>
    <edge id=":808_c1" function="crossing" crossingEdges="-809 809">
        <lane id=":808_c1_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="260.36,682.45 260.65,692.04" outlineShape="262.36,682.39 262.65,691.98 262.65,692.08 258.79,692.32 258.66,692.35 258.36,682.63"/>
    </edge>
    <edge id=":808_c2" function="crossing" crossingEdges="988 -988">
        <lane id=":808_c2_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="235.31,697.60 233.32,688.21" outlineShape="233.38,698.11 231.37,688.62 235.26,687.69 235.28,687.79 237.27,697.19 237.31,699.31 237.22,699.12 236.57,698.41 235.71,698.00 234.64,697.86"/>
    </edge>
    <edge id=":808_w0" function="walkingarea">
        <lane id=":808_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.33" width="4.00" shape="233.36,698.01 233.77,699.97 235.90,701.55 237.89,701.38 237.66,700.10 237.22,699.12 236.57,698.41 235.71,698.00 234.64,697.86"/>
    </edge>
    <edge id=":808_w1" function="walkingarea">
        <lane id=":808_w1_0" index="0" allow="pedestrian" speed="2.78" length="9.18" width="4.00" shape="250.64,700.28 252.64,700.11 262.71,693.98 262.65,691.98 258.79,692.32 255.68,693.08 253.30,694.25 251.67,695.84 250.79,697.85"/>
    </edge>
    <edge id=":808_w2" function="walkingarea">
        <lane id=":808_w2_0" index="0" allow="pedestrian" speed="2.78" length="20.56" width="4.00" shape="262.36,682.39 262.30,680.39 257.19,680.81 251.90,681.69 246.55,682.86 241.20,684.19 235.98,685.50 230.95,686.67 231.37,688.62 237.93,687.06 242.76,685.66 246.74,684.46 250.74,683.49 255.65,682.79"/>
    </edge>
    <edge id=":919_0" function="internal">
        <lane id=":919_0_0" index="0" disallow="pedestrian" speed="6.19" length="10.78" shape="758.99,188.16 756.54,186.13 754.38,185.69 752.50,186.84 750.89,189.59"/>
    </edge>
    <edge id=":919_1" function="internal">
        <lane id=":919_1_0" index="0" disallow="pedestrian" speed="8.93" length="22.53" shape="758.99,188.16 755.14,182.63 754.35,177.84 756.64,173.80 761.99,170.49"/>
    </edge>
    <edge id=":919_2" function="internal">
        <lane id=":919_2_0" index="0" disallow="pedestrian" speed="6.87" length="8.80" shape="763.25,173.43 760.84,175.12 760.11,177.42 761.07,180.33 761.30,180.64"/>
    </edge>
    <edge id=":919_3" function="internal">
        <lane id=":919_3_0" index="0" disallow="pedestrian" speed="13.89" length="18.28" shape="763.25,173.43 757.55,176.03 753.67,178.66 750.76,182.41 749.65,184.75"/>
    </edge>
    <edge id=":919_6" function="internal">
        <lane id=":919_6_0" index="0" disallow="pedestrian" speed="6.87" length="4.02" shape="761.30,180.64 763.72,183.85"/>
    </edge>
    <edge id=":919_7" function="internal">
        <lane id=":919_7_0" index="0" disallow="pedestrian" speed="13.89" length="4.01" shape="749.65,184.75 747.93,188.36"/>
    </edge>
    <edge id=":919_4" function="internal">
        <lane id=":919_4_0" index="0" disallow="pedestrian" speed="13.89" length="26.29" shape="742.02,185.92 745.88,179.14 750.36,175.30 755.67,172.91 761.99,170.49"/>
    </edge>
    <edge id=":919_5" function="internal">
        <lane id=":919_5_0" index="0" disallow="pedestrian" speed="8.48" length="5.86" shape="744.98,187.14 748.03,182.15"/>
    </edge>
    <edge id=":919_8" function="internal">
        <lane id=":919_8_0" index="0" disallow="pedestrian" speed="8.48" length="15.58" shape="748.03,182.15 751.78,180.29 756.22,181.58 761.35,186.01"/>
    </edge>
    <edge id=":919_c0" function="crossing" crossingEdges="1049 -1049">
        <lane id=":919_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="763.55,181.29 756.46,187.77" outlineShape="764.90,182.77 757.81,189.24 756.69,188.21 755.66,187.66 754.71,187.58 753.85,187.98 755.11,186.29 762.20,179.82 762.53,179.52 763.35,180.89"/>
    </edge>
    <edge id=":919_c1" function="crossing" crossingEdges="1063 -1063">
        <lane id=":919_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="759.52,169.80 762.03,175.69" outlineShape="761.36,169.02 763.87,174.90 763.91,174.99 763.87,174.90 762.67,175.65 762.02,176.62 761.91,177.81 761.97,178.00 760.19,176.47 757.68,170.59"/>
    </edge>
    <edge id=":919_c2" function="crossing" crossingEdges="-920 920">
        <lane id=":919_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="753.13,188.35 741.30,183.46" outlineShape="752.37,190.20 740.54,185.31 740.62,181.01 738.69,184.55 740.45,185.27 742.07,181.61 753.90,186.50 755.66,187.66 754.71,187.58 753.85,187.98 753.07,188.85"/>
    </edge>
    <edge id=":919_w0" function="walkingarea">
        <lane id=":919_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.36" width="4.00" shape="752.37,190.20 754.22,190.96 756.33,190.59 757.81,189.24 756.69,188.21 755.66,187.66 754.71,187.58 753.85,187.98 753.07,188.85"/>
    </edge>
    <edge id=":919_w1" function="walkingarea">
        <lane id=":919_w1_0" index="0" allow="pedestrian" speed="2.78" length="4.93" width="4.00" shape="764.90,182.77 766.38,181.42 764.66,176.74 763.87,174.90 762.67,175.65 762.02,176.62 761.91,177.81 762.36,179.24 763.35,180.89"/>
    </edge>
    <edge id=":919_w2" function="walkingarea">
        <lane id=":919_w2_0" index="0" allow="pedestrian" speed="2.78" length="17.40" width="4.00" shape="761.36,169.02 760.58,167.18 756.03,169.18 751.66,171.37 747.62,173.87 744.02,176.81 741.00,180.32 738.69,184.55 740.54,185.31 742.99,180.22 745.48,176.81 748.28,174.53 751.68,172.83 755.95,171.18"/>
    </edge>
    <edge id=":924_0" function="internal">
        <lane id=":924_0_0" index="0" disallow="pedestrian" speed="6.58" length="7.08" shape="679.61,696.51 677.10,693.80 674.73,692.67 673.99,692.83"/>
    </edge>
    <edge id=":924_1" function="internal">
        <lane id=":924_1_0" index="0" disallow="pedestrian" speed="13.89" length="22.98" shape="679.61,696.51 675.90,691.29 673.20,686.98 670.84,682.47 668.16,676.65"/>
    </edge>
    <edge id=":924_2" function="internal">
        <lane id=":924_2_0" index="0" disallow="pedestrian" speed="9.35" length="4.93" shape="679.61,696.51 677.33,692.14"/>
    </edge>
    <edge id=":924_14" function="internal">
        <lane id=":924_14_0" index="0" disallow="pedestrian" speed="6.58" length="4.45" shape="673.99,692.83 672.50,693.14 670.41,695.20"/>
    </edge>
    <edge id=":924_15" function="internal">
        <lane id=":924_15_0" index="0" disallow="pedestrian" speed="9.35" length="15.77" shape="677.33,692.14 677.05,691.60 676.84,687.05 678.98,682.86 683.47,679.04"/>
    </edge>
    <edge id=":924_3" function="internal">
        <lane id=":924_3_0" index="0" disallow="pedestrian" speed="6.65" length="5.54" shape="686.93,684.42 684.69,686.29 683.58,688.30 683.59,688.63"/>
    </edge>
    <edge id=":924_4" function="internal">
        <lane id=":924_4_0" index="0" disallow="pedestrian" speed="13.89" length="20.05" shape="686.93,684.42 681.65,687.22 677.70,688.79 674.23,690.87 670.41,695.20"/>
    </edge>
    <edge id=":924_5" function="internal">
        <lane id=":924_5_0" index="0" disallow="pedestrian" speed="9.15" length="4.81" shape="685.20,681.73 680.83,683.72"/>
    </edge>
    <edge id=":924_16" function="internal">
        <lane id=":924_16_0" index="0" disallow="pedestrian" speed="6.65" length="4.37" shape="683.59,688.63 683.61,690.44 684.77,692.73"/>
    </edge>
    <edge id=":924_17" function="internal">
        <lane id=":924_17_0" index="0" disallow="pedestrian" speed="9.15" length="16.24" shape="680.83,683.72 679.83,684.18 675.21,684.15 671.32,681.64 668.16,676.65"/>
    </edge>
    <edge id=":924_6" function="internal">
        <lane id=":924_6_0" index="0" disallow="pedestrian" speed="6.36" length="5.27" shape="674.01,674.04 675.44,676.30 677.20,677.44 677.69,677.45"/>
    </edge>
    <edge id=":924_7" function="internal">
        <lane id=":924_7_0" index="0" disallow="pedestrian" speed="13.89" length="21.98" shape="674.01,674.04 676.65,679.89 678.65,683.81 681.01,687.52 684.77,692.73"/>
        <lane id=":924_7_1" index="1" disallow="pedestrian" speed="13.89" length="21.98" shape="671.08,675.35 673.81,681.38 675.87,685.43 678.32,689.25 682.19,694.62"/>
    </edge>
    <edge id=":924_9" function="internal">
        <lane id=":924_9_0" index="0" disallow="pedestrian" speed="12.34" length="6.12" shape="671.08,675.35 672.98,680.93 673.01,681.16"/>
    </edge>
    <edge id=":924_18" function="internal">
        <lane id=":924_18_0" index="0" disallow="pedestrian" speed="6.36" length="4.29" shape="677.69,677.45 679.30,677.46 681.74,676.34"/>
    </edge>
    <edge id=":924_19" function="internal">
        <lane id=":924_19_0" index="0" disallow="pedestrian" speed="12.34" length="14.69" shape="673.01,681.16 673.51,686.10 672.65,690.86 670.41,695.20"/>
    </edge>
    <edge id=":924_10" function="internal">
        <lane id=":924_10_0" index="0" disallow="pedestrian" speed="11.35" length="13.48" shape="667.80,693.36 669.62,689.77 670.29,685.79 669.80,681.42 669.47,680.45"/>
    </edge>
    <edge id=":924_11" function="internal">
        <lane id=":924_11_0" index="0" disallow="pedestrian" speed="13.89" length="21.87" shape="667.80,693.36 671.11,688.09 673.47,684.02 676.47,680.36 681.74,676.34"/>
        <lane id=":924_11_1" index="1" disallow="pedestrian" speed="13.89" length="21.87" shape="667.80,693.36 671.43,688.48 674.45,685.29 678.07,682.55 683.47,679.04"/>
    </edge>
    <edge id=":924_13" function="internal">
        <lane id=":924_13_0" index="0" disallow="pedestrian" speed="8.07" length="5.33" shape="667.80,693.36 671.18,689.93 671.68,689.80"/>
    </edge>
    <edge id=":924_20" function="internal">
        <lane id=":924_20_0" index="0" disallow="pedestrian" speed="11.35" length="4.02" shape="669.47,680.45 668.16,676.65"/>
    </edge>
    <edge id=":924_21" function="internal">
        <lane id=":924_21_0" index="0" disallow="pedestrian" speed="8.07" length="12.68" shape="671.68,689.80 674.70,689.00 678.37,690.56 682.19,694.62"/>
    </edge>
    <edge id=":924_c0" function="crossing" crossingEdges="1070 -1070">
        <lane id=":924_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="684.87,690.17 677.13,695.85" outlineShape="686.06,691.78 678.32,697.46 677.07,695.97 675.88,694.98 675.27,694.73 675.95,694.23 683.69,688.55 685.75,687.63 685.27,688.61 685.17,689.63 685.43,690.69"/>
    </edge>
    <edge id=":924_c1" function="crossing" crossingEdges="1104 -1104">
        <lane id=":924_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="679.19,676.08 686.11,686.85" outlineShape="680.87,675.00 687.80,685.76 686.59,686.68 685.75,687.63 685.27,688.61 685.22,689.15 684.43,687.93 677.51,677.16 676.73,675.19 676.85,675.32 677.70,675.77 678.65,675.86 679.71,675.60"/>
    </edge>
    <edge id=":924_c2" function="crossing" crossingEdges="-925 925">
        <lane id=":924_c2_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="667.52,679.13 676.28,675.21" outlineShape="666.70,677.31 675.47,673.39 676.11,674.53 676.85,675.32 677.70,675.77 678.65,675.86 678.83,675.82 677.10,677.04 668.34,680.96 668.03,681.10 667.83,680.25"/>
    </edge>
    <edge id=":924_c3" function="crossing" crossingEdges="1074 -1074">
        <lane id=":924_c3_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="672.88,694.49 667.65,690.80" outlineShape="671.72,696.13 666.49,692.43 666.41,692.37 666.49,692.43 667.69,690.33 668.20,688.74 668.80,689.17 674.03,692.86 675.35,694.76 674.75,694.51 673.68,694.54 672.67,695.08"/>
    </edge>
    <edge id=":924_w0" function="walkingarea">
        <lane id=":924_w0_0" index="0" allow="pedestrian" speed="2.78" length="4.10" width="4.00" shape="671.72,696.13 673.35,697.28 676.70,698.64 678.32,697.46 677.07,695.97 675.88,694.98 674.75,694.51 673.68,694.54 672.67,695.08"/>
    </edge>
    <edge id=":924_w1" function="walkingarea">
        <lane id=":924_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.70" width="4.00" shape="686.06,691.78 687.67,690.60 688.88,687.45 687.80,685.76 686.59,686.68 685.75,687.63 685.27,688.61 685.17,689.63 685.43,690.69"/>
    </edge>
    <edge id=":924_w2" function="walkingarea">
        <lane id=":924_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.33" width="4.00" shape="680.87,675.00 679.79,673.32 677.29,672.57 675.47,673.39 676.11,674.53 676.85,675.32 677.70,675.77 678.65,675.86 679.71,675.60"/>
    </edge>
    <edge id=":924_w3" function="walkingarea">
        <lane id=":924_w3_0" index="0" allow="pedestrian" speed="2.78" length="9.39" width="4.00" shape="666.70,677.31 664.88,678.12 664.86,691.28 666.49,692.43 667.69,690.33 668.42,688.07 668.68,685.63 668.48,683.03 667.83,680.25"/>
    </edge>
    <edge id=":954_0" function="internal">
        <lane id=":954_0_0" index="0" disallow="pedestrian" speed="6.19" length="10.71" shape="690.42,533.46 688.16,531.27 686.04,530.67 684.06,531.65 682.24,534.22"/>
    </edge>
    <edge id=":954_1" function="internal">
        <lane id=":954_1_0" index="0" disallow="pedestrian" speed="9.55" length="27.37" shape="676.56,531.25 681.22,524.82 686.57,521.82 692.27,522.61 697.97,527.54"/>
        <lane id=":954_1_1" index="1" disallow="pedestrian" speed="8.47" length="21.25" shape="679.40,532.73 683.19,527.20 687.13,524.82 691.22,525.59 695.46,529.51"/>
    </edge>
    <edge id=":954_c0" function="crossing" crossingEdges="-1610 1610">
        <lane id=":954_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="698.00,524.98 687.93,532.88" outlineShape="699.23,526.55 689.16,534.45 688.13,533.35 687.15,532.72 686.21,532.57 685.32,532.89 686.69,531.30 696.76,523.40 695.88,524.10"/>
    </edge>
    <edge id=":954_w0" function="walkingarea">
        <lane id=":954_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.44" width="4.00" shape="683.65,534.96 685.43,535.88 687.59,535.68 689.16,534.45 688.13,533.35 687.15,532.72 686.21,532.57 685.32,532.89 684.46,533.69"/>
    </edge>
    <edge id=":954_w1" function="walkingarea">
        <lane id=":954_w1_0" index="0" allow="pedestrian" speed="2.78" length="17.53" width="4.00" shape="699.23,526.55 700.81,525.32 697.16,522.66 692.17,521.56 686.58,521.87 681.10,523.42 676.45,526.05 673.37,529.59 675.15,530.51 677.89,527.27 681.95,524.86 686.72,523.43 691.59,523.13 695.97,524.12"/>
    </edge>
    <edge id=":963_0" function="internal">
        <lane id=":963_0_0" index="0" disallow="pedestrian" speed="6.17" length="7.04" shape="548.29,808.99 545.66,806.88 543.45,806.51 542.31,807.37"/>
    </edge>
    <edge id=":963_1" function="internal">
        <lane id=":963_1_0" index="0" disallow="pedestrian" speed="13.89" length="21.59" shape="548.29,808.99 544.12,803.97 541.40,800.11 538.31,797.00 533.04,794.21"/>
    </edge>
    <edge id=":963_2" function="internal">
        <lane id=":963_2_0" index="0" disallow="pedestrian" speed="8.24" length="7.49" shape="550.60,806.77 546.70,801.69 546.42,800.65"/>
    </edge>
    <edge id=":963_13" function="internal">
        <lane id=":963_13_0" index="0" disallow="pedestrian" speed="6.17" length="4.19" shape="542.31,807.37 541.66,807.86 540.30,810.95"/>
    </edge>
    <edge id=":963_14" function="internal">
        <lane id=":963_14_0" index="0" disallow="pedestrian" speed="8.24" length="12.17" shape="546.42,800.65 545.53,797.42 547.10,793.98 551.41,791.36"/>
    </edge>
    <edge id=":963_3" function="internal">
        <lane id=":963_3_0" index="0" disallow="pedestrian" speed="6.78" length="8.84" shape="552.58,794.34 550.01,795.99 549.21,798.24 550.18,801.09 550.42,801.40"/>
    </edge>
    <edge id=":963_4" function="internal">
        <lane id=":963_4_0" index="0" disallow="pedestrian" speed="13.56" length="17.35" shape="552.58,794.34 548.66,796.60 545.31,800.13 542.52,804.91 541.68,807.19"/>
    </edge>
    <edge id=":963_5" function="internal">
        <lane id=":963_5_0" index="0" disallow="pedestrian" speed="13.89" length="20.34" shape="552.58,794.34 546.96,796.32 542.80,796.96 538.64,796.25 533.04,794.21"/>
    </edge>
    <edge id=":963_15" function="internal">
        <lane id=":963_15_0" index="0" disallow="pedestrian" speed="6.78" length="4.02" shape="550.42,801.40 552.91,804.56"/>
    </edge>
    <edge id=":963_16" function="internal">
        <lane id=":963_16_0" index="0" disallow="pedestrian" speed="13.56" length="4.01" shape="541.68,807.19 540.30,810.95"/>
    </edge>
    <edge id=":963_6" function="internal">
        <lane id=":963_6_0" index="0" disallow="pedestrian" speed="13.37" length="11.46" shape="535.41,788.26 539.66,789.82 542.82,790.36 545.99,789.88 546.48,789.71"/>
    </edge>
    <edge id=":963_7" function="internal">
        <lane id=":963_7_0" index="0" disallow="pedestrian" speed="13.89" length="24.32" shape="535.41,788.26 541.86,791.66 545.73,795.36 548.82,799.59 552.91,804.56"/>
    </edge>
    <edge id=":963_8" function="internal">
        <lane id=":963_8_0" index="0" disallow="pedestrian" speed="10.40" length="5.45" shape="534.22,791.24 538.57,794.05 538.71,794.28"/>
    </edge>
    <edge id=":963_17" function="internal">
        <lane id=":963_17_0" index="0" disallow="pedestrian" speed="13.37" length="4.00" shape="546.48,789.71 550.25,788.38"/>
    </edge>
    <edge id=":963_18" function="internal">
        <lane id=":963_18_0" index="0" disallow="pedestrian" speed="10.40" length="17.45" shape="538.71,794.28 541.04,798.27 541.61,803.91 540.30,810.95"/>
    </edge>
    <edge id=":963_9" function="internal">
        <lane id=":963_9_0" index="0" disallow="pedestrian" speed="8.79" length="10.86" shape="534.15,809.16 535.50,803.35 535.77,798.92 535.65,798.48"/>
    </edge>
    <edge id=":963_10" function="internal">
        <lane id=":963_10_0" index="0" disallow="pedestrian" speed="13.89" length="12.14" shape="534.15,809.16 536.95,801.72 539.13,798.14"/>
        <lane id=":963_10_1" index="1" disallow="pedestrian" speed="13.89" length="12.56" shape="537.22,810.05 539.74,803.31 542.49,798.70"/>
    </edge>
    <edge id=":963_12" function="internal">
        <lane id=":963_12_0" index="0" disallow="pedestrian" speed="8.50" length="8.18" shape="537.22,810.05 540.04,803.43 540.77,802.78"/>
    </edge>
    <edge id=":963_19" function="internal">
        <lane id=":963_19_0" index="0" disallow="pedestrian" speed="8.79" length="5.23" shape="535.65,798.48 534.95,795.88 533.04,794.21"/>
    </edge>
    <edge id=":963_20" function="internal">
        <lane id=":963_20_0" index="0" disallow="pedestrian" speed="13.89" length="15.07" shape="539.13,798.14 540.56,795.78 545.00,791.33 550.25,788.38"/>
        <lane id=":963_20_1" index="1" disallow="pedestrian" speed="13.89" length="11.72" shape="542.49,798.70 542.94,797.95 546.83,793.97 551.41,791.36"/>
    </edge>
    <edge id=":963_21" function="internal">
        <lane id=":963_21_0" index="0" disallow="pedestrian" speed="8.50" length="14.41" shape="540.77,802.78 543.59,800.30 547.88,800.68 552.91,804.56"/>
    </edge>
    <edge id=":963_c0" function="crossing" crossingEdges="1220 -1220">
        <lane id=":963_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="552.68,802.00 545.76,808.65" outlineShape="554.07,803.45 547.14,810.09 547.07,810.16 545.94,809.04 544.87,808.49 543.92,808.45 543.11,808.92 544.37,807.21 551.30,800.56 551.63,800.24 552.50,801.62"/>
    </edge>
    <edge id=":963_c1" function="crossing" crossingEdges="1112 -1112">
        <lane id=":963_c1_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="547.81,787.61 551.29,796.56" outlineShape="549.67,786.89 553.16,795.83 551.89,796.55 551.19,797.48 551.05,798.64 551.12,798.84 549.43,797.28 545.95,788.34 545.89,788.19 546.89,787.91"/>
    </edge>
    <edge id=":963_c2" function="crossing" crossingEdges="-964 964">
        <lane id=":963_c2_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="534.31,796.44 537.86,787.52" outlineShape="532.45,795.70 536.00,786.78 538.78,787.84 539.77,788.13 539.72,788.26 536.17,797.18 534.21,799.18 534.04,797.77 533.44,796.45"/>
    </edge>
    <edge id=":963_c3" function="crossing" crossingEdges="1118 -1118">
        <lane id=":963_c3_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="542.39,809.48 533.18,806.79" outlineShape="541.93,811.42 532.52,808.68 533.55,805.13 533.60,804.83 533.74,804.87 542.95,807.56 544.86,808.49 543.92,808.45 543.10,808.92 542.40,809.90"/>
    </edge>
    <edge id=":963_w0" function="walkingarea">
        <lane id=":963_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.36" width="4.00" shape="541.83,811.40 543.75,811.96 545.70,811.48 547.14,810.09 545.94,809.04 544.87,808.49 543.92,808.45 543.10,808.92 542.40,809.90"/>
    </edge>
    <edge id=":963_w1" function="walkingarea">
        <lane id=":963_w1_0" index="0" allow="pedestrian" speed="2.78" length="4.77" width="4.00" shape="554.07,803.45 555.51,802.06 553.88,797.70 553.16,795.83 551.89,796.55 551.19,797.48 551.05,798.64 551.49,800.02 552.50,801.62"/>
    </edge>
    <edge id=":963_w2" function="walkingarea">
        <lane id=":963_w2_0" index="0" allow="pedestrian" speed="2.78" length="8.42" width="4.00" shape="549.67,786.89 548.95,785.02 536.74,784.92 536.00,786.78 538.78,787.84 540.95,788.48 542.83,788.71 544.71,788.52 546.89,787.91"/>
    </edge>
    <edge id=":963_w3" function="walkingarea">
        <lane id=":963_w3_0" index="0" allow="pedestrian" speed="2.78" length="8.20" width="4.00" shape="532.45,795.70 531.71,797.56 530.70,808.15 532.62,808.71 533.55,805.13 534.10,802.11 534.27,799.66 534.04,797.77 533.44,796.45"/>
    </edge>
    <edge id=":985_0" function="internal">
        <lane id=":985_0_0" index="0" disallow="pedestrian" speed="6.23" length="6.06" shape="401.13,858.53 398.27,857.65 396.13,858.03 395.54,858.71"/>
    </edge>
    <edge id=":985_1" function="internal">
        <lane id=":985_1_0" index="0" disallow="pedestrian" speed="8.80" length="15.42" shape="401.13,858.53 395.70,855.25 392.66,851.68 392.03,847.80 392.20,847.38"/>
    </edge>
    <edge id=":985_7" function="internal">
        <lane id=":985_7_0" index="0" disallow="pedestrian" speed="6.23" length="4.26" shape="395.54,858.71 394.71,859.67 394.01,862.58"/>
    </edge>
    <edge id=":985_8" function="internal">
        <lane id=":985_8_0" index="0" disallow="pedestrian" speed="8.80" length="4.08" shape="392.20,847.38 393.78,843.62"/>
    </edge>
    <edge id=":985_2" function="internal">
        <lane id=":985_2_0" index="0" disallow="pedestrian" speed="6.68" length="6.61" shape="399.07,847.23 397.97,849.68 398.17,851.90 399.20,853.25"/>
    </edge>
    <edge id=":985_3" function="internal">
        <lane id=":985_3_0" index="0" disallow="pedestrian" speed="13.89" length="17.28" shape="399.07,847.23 396.47,851.31 395.12,854.39 394.49,857.72 394.01,862.58"/>
        <lane id=":985_3_1" index="1" disallow="pedestrian" speed="13.89" length="17.28" shape="396.43,845.42 393.56,849.91 392.07,853.28 391.36,856.94 390.82,862.27"/>
    </edge>
    <edge id=":985_9" function="internal">
        <lane id=":985_9_0" index="0" disallow="pedestrian" speed="6.68" length="4.11" shape="399.20,853.25 399.68,853.89 402.49,855.64"/>
    </edge>
    <edge id=":985_5" function="internal">
        <lane id=":985_5_0" index="0" disallow="pedestrian" speed="13.89" length="20.73" shape="384.45,861.65 385.53,855.73 387.37,851.94 390.09,848.50 393.78,843.62"/>
    </edge>
    <edge id=":985_6" function="internal">
        <lane id=":985_6_0" index="0" disallow="pedestrian" speed="8.48" length="4.38" shape="387.64,861.96 388.78,857.72"/>
    </edge>
    <edge id=":985_10" function="internal">
        <lane id=":985_10_0" index="0" disallow="pedestrian" speed="8.48" length="15.89" shape="388.78,857.72 389.03,856.78 391.97,854.01 396.46,853.62 402.49,855.64"/>
    </edge>
    <edge id=":985_c0" function="crossing" crossingEdges="1221 -1221">
        <lane id=":985_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="401.37,853.34 398.64,859.13" outlineShape="403.18,854.19 400.45,859.98 400.40,860.07 400.45,859.98 399.10,859.48 397.96,859.37 397.05,859.63 396.35,860.28 396.83,858.27 399.56,852.48 399.97,851.60 400.54,852.42 401.64,853.34"/>
    </edge>
    <edge id=":985_c1" function="crossing" crossingEdges="-986 986">
        <lane id=":985_c1_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="391.34,844.37 399.26,849.78" outlineShape="392.46,842.72 400.47,848.19 399.79,849.30 399.61,850.40 399.86,851.44 400.36,852.16 398.13,851.44 390.21,846.02 390.09,845.94"/>
    </edge>
    <edge id=":985_c2" function="crossing" crossingEdges="1225 -1225">
        <lane id=":985_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="395.79,860.74 383.05,859.50" outlineShape="395.70,862.74 382.86,861.49 381.49,857.34 380.87,861.30 382.86,861.49 383.25,857.51 395.99,858.75 397.96,859.37 397.05,859.63 396.35,860.28 395.86,861.32"/>
    </edge>
    <edge id=":985_w0" function="walkingarea">
        <lane id=":985_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.36" width="4.00" shape="395.60,862.73 397.59,862.92 399.59,861.79 400.45,859.98 399.10,859.48 397.96,859.37 397.05,859.63 396.35,860.28 395.86,861.32"/>
    </edge>
    <edge id=":985_w1" function="walkingarea">
        <lane id=":985_w1_0" index="0" allow="pedestrian" speed="2.78" length="4.00" width="4.00" shape="403.18,854.19 404.03,852.38 402.04,849.26 400.39,848.13 399.79,849.30 399.61,850.40 399.86,851.44 400.54,852.42 401.64,853.34"/>
    </edge>
    <edge id=":985_w2" function="walkingarea">
        <lane id=":985_w2_0" index="0" allow="pedestrian" speed="2.78" length="13.69" width="4.00" shape="392.46,842.72 390.81,841.59 388.18,845.22 385.94,848.16 384.09,850.81 382.62,853.60 381.55,856.95 380.87,861.30 382.86,861.49 383.51,857.06 384.48,853.89 385.81,851.43 387.56,849.12 389.76,846.40"/>
    </edge>
    <edge id=":987_0" function="internal">
        <lane id=":987_0_0" index="0" disallow="pedestrian" speed="10.99" length="13.17" shape="123.92,725.75 122.19,721.49 119.67,718.16 116.37,715.76 116.07,715.65"/>
    </edge>
    <edge id=":987_1" function="internal">
        <lane id=":987_1_0" index="0" disallow="pedestrian" speed="13.89" length="23.50" shape="123.92,725.75 122.26,719.48 121.19,714.33 120.46,709.11 119.83,702.66"/>
    </edge>
    <edge id=":987_2" function="internal">
        <lane id=":987_2_0" index="0" disallow="pedestrian" speed="8.63" length="5.79" shape="123.92,725.75 123.02,720.37 123.08,720.04"/>
    </edge>
    <edge id=":987_12" function="internal">
        <lane id=":987_12_0" index="0" disallow="pedestrian" speed="10.99" length="4.03" shape="116.07,715.65 112.28,714.29"/>
    </edge>
    <edge id=":987_13" function="internal">
        <lane id=":987_13_0" index="0" disallow="pedestrian" speed="8.63" length="11.73" shape="123.08,720.04 123.72,716.24 126.01,713.37 129.89,711.75"/>
    </edge>
    <edge id=":987_3" function="internal">
        <lane id=":987_3_0" index="0" disallow="pedestrian" speed="6.46" length="5.03" shape="131.22,718.02 128.78,718.91 127.26,720.35 127.16,720.67"/>
    </edge>
    <edge id=":987_4" function="internal">
        <lane id=":987_4_0" index="0" disallow="pedestrian" speed="13.89" length="19.67" shape="131.22,718.02 125.60,718.57 121.74,717.69 117.88,716.04 112.28,714.29"/>
    </edge>
    <edge id=":987_5" function="internal">
        <lane id=":987_5_0" index="0" disallow="pedestrian" speed="8.77" length="4.51" shape="130.56,714.89 126.34,714.87 126.09,714.71"/>
    </edge>
    <edge id=":987_14" function="internal">
        <lane id=":987_14_0" index="0" disallow="pedestrian" speed="6.46" length="4.30" shape="127.16,720.67 126.67,722.34 127.00,724.88"/>
    </edge>
    <edge id=":987_15" function="internal">
        <lane id=":987_15_0" index="0" disallow="pedestrian" speed="8.77" length="14.32" shape="126.09,714.71 123.14,712.83 120.98,708.76 119.83,702.66"/>
    </edge>
    <edge id=":987_6" function="internal">
        <lane id=":987_6_0" index="0" disallow="pedestrian" speed="7.45" length="8.39" shape="123.02,702.37 123.80,706.95 125.21,710.04 125.49,710.26"/>
    </edge>
    <edge id=":987_7" function="internal">
        <lane id=":987_7_0" index="0" disallow="pedestrian" speed="13.89" length="22.90" shape="123.02,702.37 123.63,708.74 124.32,713.75 125.35,718.70 127.00,724.88"/>
    </edge>
    <edge id=":987_8" function="internal">
        <lane id=":987_8_0" index="0" disallow="pedestrian" speed="8.48" length="5.59" shape="123.02,702.37 122.85,707.96"/>
    </edge>
    <edge id=":987_16" function="internal">
        <lane id=":987_16_0" index="0" disallow="pedestrian" speed="7.45" length="4.89" shape="125.49,710.26 127.24,711.64 129.89,711.75"/>
    </edge>
    <edge id=":987_17" function="internal">
        <lane id=":987_17_0" index="0" disallow="pedestrian" speed="8.48" length="14.29" shape="122.85,707.96 122.83,708.60 120.98,712.66 117.46,714.56 112.28,714.29"/>
    </edge>
    <edge id=":987_9" function="internal">
        <lane id=":987_9_0" index="0" disallow="pedestrian" speed="6.24" length="5.91" shape="113.68,708.04 116.60,708.28 118.60,707.46 119.01,706.75"/>
    </edge>
    <edge id=":987_10" function="internal">
        <lane id=":987_10_0" index="0" disallow="pedestrian" speed="13.89" length="16.98" shape="113.68,708.04 118.49,709.63 121.78,711.23 125.07,712.16 129.89,711.75"/>
    </edge>
    <edge id=":987_11" function="internal">
        <lane id=":987_11_0" index="0" disallow="pedestrian" speed="12.01" length="6.79" shape="112.98,711.17 117.92,712.93 119.17,713.84"/>
    </edge>
    <edge id=":987_18" function="internal">
        <lane id=":987_18_0" index="0" disallow="pedestrian" speed="6.24" length="4.27" shape="119.01,706.75 119.68,705.58 119.83,702.66"/>
    </edge>
    <edge id=":987_19" function="internal">
        <lane id=":987_19_0" index="0" disallow="pedestrian" speed="12.01" length="13.86" shape="119.17,713.84 121.90,715.81 124.93,719.79 127.00,724.88"/>
    </edge>
    <edge id=":987_c0" function="crossing" crossingEdges="1241 -1241">
        <lane id=":987_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="128.00,722.52 121.84,724.26" outlineShape="128.54,724.44 122.38,726.18 121.42,723.53 120.83,722.46 121.29,722.33 127.45,720.59 129.58,720.39 129.38,720.51 128.73,721.23 128.37,722.13 128.31,723.20"/>
    </edge>
    <edge id=":987_c1" function="crossing" crossingEdges="-988 988">
        <lane id=":987_c1_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="127.60,710.60 129.59,720.00" outlineShape="129.56,710.19 131.55,719.58 131.57,719.68 131.55,719.58 130.32,719.96 129.38,720.51 128.73,721.23 128.37,722.13 128.36,722.38 127.64,720.41 125.65,711.02 126.23,708.61 127.16,709.70 128.27,710.21"/>
    </edge>
    <edge id=":987_c2" function="crossing" crossingEdges="1251 -1251">
        <lane id=":987_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="118.41,704.79 124.79,704.22" outlineShape="118.24,702.80 124.61,702.23 124.97,704.91 125.29,706.19 124.97,706.22 118.59,706.78 116.55,706.54 117.40,706.08 117.96,705.31 118.24,704.21"/>
    </edge>
    <edge id=":987_c3" function="crossing" crossingEdges="1231 -1231">
        <lane id=":987_c3_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="113.88,716.29 115.98,706.92" outlineShape="111.93,715.85 114.03,706.48 114.05,706.38 114.03,706.48 115.43,706.67 116.55,706.53 117.40,706.08 117.96,705.31 117.93,707.36 115.83,716.73 115.70,717.29 114.45,716.64"/>
    </edge>
    <edge id=":987_w0" function="walkingarea">
        <lane id=":987_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.11" width="4.00" shape="111.93,715.85 111.49,717.80 120.46,726.73 122.38,726.18 121.42,723.53 120.15,721.24 118.56,719.33 116.66,717.80 114.45,716.64"/>
    </edge>
    <edge id=":987_w1" function="walkingarea">
        <lane id=":987_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.35" width="4.00" shape="128.54,724.44 130.46,723.90 131.96,721.54 131.55,719.58 130.32,719.96 129.38,720.51 128.73,721.23 128.37,722.13 128.31,723.20"/>
    </edge>
    <edge id=":987_w2" function="walkingarea">
        <lane id=":987_w2_0" index="0" allow="pedestrian" speed="2.78" length="5.82" width="4.00" shape="129.56,710.19 129.15,708.23 126.60,702.06 124.61,702.23 124.97,704.91 125.51,707.04 126.24,708.64 127.16,709.70 128.27,710.21"/>
    </edge>
    <edge id=":987_w3" function="walkingarea">
        <lane id=":987_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.35" width="4.00" shape="118.24,702.80 116.24,702.98 114.47,704.53 114.03,706.48 115.43,706.67 116.55,706.53 117.40,706.08 117.96,705.31 118.24,704.21"/>
    </edge>

    <edge id="-1002" from="1001" to="808" priority="-1">
        <lane id="-1002_0" index="0" allow="pedestrian" speed="13.89" length="115.42" width="2.00" shape="246.80,816.45 236.89,701.46"/>
        <lane id="-1002_1" index="1" disallow="pedestrian" speed="13.89" length="115.42" shape="249.39,816.23 239.48,701.24"/>
        <lane id="-1002_2" index="2" disallow="pedestrian" speed="13.89" length="115.42" shape="252.58,815.96 242.67,700.97"/>
    </edge>
    <edge id="-1005" from="1004" to="309" priority="-1">
        <lane id="-1005_0" index="0" allow="pedestrian" speed="13.89" length="88.37" width="2.00" shape="796.51,149.49 708.88,160.94"/>
        <lane id="-1005_1" index="1" disallow="pedestrian" speed="13.89" length="88.37" shape="796.17,146.91 708.55,158.36"/>
    </edge>
    <edge id="-1023" from="1022" to="309" priority="-1">
        <lane id="-1023_0" index="0" allow="pedestrian" speed="13.89" length="118.53" width="2.00" shape="725.16,32.93 705.04,149.74"/>
        <lane id="-1023_1" index="1" disallow="pedestrian" speed="13.89" length="118.53" shape="722.60,32.48 702.48,149.29"/>
        <lane id="-1023_2" index="2" disallow="pedestrian" speed="13.89" length="118.53" shape="719.45,31.94 699.32,148.75"/>
    </edge>
    <edge id="-1049" from="1048" to="919" priority="-1">
        <lane id="-1049_0" index="0" allow="pedestrian" speed="13.89" length="92.40" width="2.00" shape="819.36,258.16 757.07,189.92"/>
        <lane id="-1049_1" index="1" disallow="pedestrian" speed="13.89" length="92.40" shape="821.28,256.41 758.99,188.16"/>
    </edge>
    <edge id="-1063" from="1062" to="919" priority="-1">
        <lane id="-1063_0" index="0" allow="pedestrian" speed="13.89" length="112.17" width="2.00" shape="867.44,131.80 764.27,175.82"/>
        <lane id="-1063_1" index="1" disallow="pedestrian" speed="13.89" length="112.17" shape="866.42,129.41 763.25,173.43"/>
    </edge>
    <edge id="-1070" from="1069" to="924" priority="-1">
        <lane id="-1070_0" index="0" allow="pedestrian" speed="13.89" length="62.37" width="2.00" shape="714.40,748.33 677.51,698.05"/>
        <lane id="-1070_1" index="1" disallow="pedestrian" speed="13.89" length="62.37" shape="716.50,746.80 679.61,696.51"/>
    </edge>
    <edge id="-1074" from="1073" to="924" priority="-1">
        <lane id="-1074_0" index="0" allow="pedestrian" speed="13.89" length="80.68" width="2.00" shape="619.11,757.74 665.68,691.85"/>
        <lane id="-1074_1" index="1" disallow="pedestrian" speed="13.89" length="80.68" shape="621.23,759.24 667.80,693.36"/>
    </edge>
    <edge id="-1104" from="1103" to="924" priority="-1">
        <lane id="-1104_0" index="0" allow="pedestrian" speed="13.89" length="89.47" width="2.00" shape="763.59,638.22 688.34,686.61"/>
        <lane id="-1104_1" index="1" disallow="pedestrian" speed="13.89" length="89.47" shape="762.18,636.03 686.93,684.42"/>
        <lane id="-1104_2" index="2" disallow="pedestrian" speed="13.89" length="89.47" shape="760.45,633.34 685.20,681.73"/>
    </edge>
    <edge id="-1106" from="1048" to="152" priority="-1">
        <lane id="-1106_0" index="0" allow="pedestrian" speed="13.89" length="74.93" width="2.00" shape="828.90,274.01 778.69,329.63"/>
        <lane id="-1106_1" index="1" disallow="pedestrian" speed="13.89" length="74.93" shape="826.97,272.26 776.76,327.88"/>
        <lane id="-1106_2" index="2" disallow="pedestrian" speed="13.89" length="74.93" shape="824.59,270.12 774.38,325.74"/>
    </edge>
    <edge id="-1112" from="1073" to="963" priority="-1">
        <lane id="-1112_0" index="0" allow="pedestrian" speed="13.89" length="71.97" width="2.00" shape="620.59,770.67 553.52,796.76"/>
        <lane id="-1112_1" index="1" disallow="pedestrian" speed="13.89" length="71.97" shape="619.65,768.25 552.58,794.34"/>
    </edge>
    <edge id="-1118" from="1117" to="963" priority="-1">
        <lane id="-1118_0" index="0" allow="pedestrian" speed="13.89" length="93.23" width="2.00" shape="505.57,897.94 531.66,808.43"/>
        <lane id="-1118_1" index="1" disallow="pedestrian" speed="13.89" length="93.23" shape="508.07,898.66 534.15,809.16"/>
        <lane id="-1118_2" index="2" disallow="pedestrian" speed="13.89" length="93.23" shape="511.14,899.56 537.22,810.05"/>
    </edge>
    <edge id="-117" from="116" to="27" priority="-1">
        <lane id="-117_0" index="0" allow="pedestrian" speed="13.89" length="113.10" width="2.00" shape="401.87,468.03 320.84,389.12"/>
        <lane id="-117_1" index="1" disallow="pedestrian" speed="13.89" length="113.10" shape="403.68,466.17 322.66,387.26"/>
        <lane id="-117_2" index="2" disallow="pedestrian" speed="13.89" length="113.10" shape="405.92,463.87 324.89,384.97"/>
    </edge>
    <edge id="-118" from="2" to="47" priority="-1">
        <lane id="-118_0" index="0" allow="pedestrian" speed="13.89" length="69.23" width="2.00" shape="497.09,237.98 431.69,215.27"/>
        <lane id="-118_1" index="1" disallow="pedestrian" speed="13.89" length="69.23" shape="497.94,235.53 432.54,212.81"/>
    </edge>
    <edge id="-121" from="120" to="2" priority="-1">
        <lane id="-121_0" index="0" allow="pedestrian" speed="13.89" length="106.58" width="2.00" shape="620.69,265.78 515.89,246.41"/>
        <lane id="-121_1" index="1" disallow="pedestrian" speed="13.89" length="106.58" shape="621.16,263.22 516.36,243.86"/>
        <lane id="-121_2" index="2" disallow="pedestrian" speed="13.89" length="106.58" shape="621.75,260.08 516.94,240.71"/>
    </edge>
    <edge id="-1220" from="1219" to="963" priority="-1">
        <lane id="-1220_0" index="0" allow="pedestrian" speed="13.89" length="76.11" width="2.00" shape="599.11,865.70 546.42,810.79"/>
        <lane id="-1220_1" index="1" disallow="pedestrian" speed="13.89" length="76.11" shape="600.99,863.90 548.29,808.99"/>
        <lane id="-1220_2" index="2" disallow="pedestrian" speed="13.89" length="76.11" shape="603.30,861.69 550.60,806.77"/>
    </edge>
    <edge id="-1221" from="1117" to="985" priority="-1">
        <lane id="-1221_0" index="0" allow="pedestrian" speed="13.89" length="108.60" width="2.00" shape="498.23,907.22 400.02,860.88"/>
        <lane id="-1221_1" index="1" disallow="pedestrian" speed="13.89" length="108.60" shape="499.34,904.87 401.13,858.53"/>
    </edge>
    <edge id="-1225" from="1224" to="985" priority="-1">
        <lane id="-1225_0" index="0" allow="pedestrian" speed="13.89" length="123.93" width="2.00" shape="369.85,984.74 381.86,861.39"/>
        <lane id="-1225_1" index="1" disallow="pedestrian" speed="13.89" length="123.93" shape="372.44,984.99 384.45,861.65"/>
        <lane id="-1225_2" index="2" disallow="pedestrian" speed="13.89" length="123.93" shape="375.62,985.30 387.64,861.96"/>
    </edge>
    <edge id="-123" from="120" to="53" priority="-1">
        <lane id="-123_0" index="0" allow="pedestrian" speed="13.89" length="109.58" width="2.00" shape="636.37,272.32 658.00,379.75"/>
        <lane id="-123_1" index="1" disallow="pedestrian" speed="13.89" length="109.58" shape="633.83,272.83 655.46,380.26"/>
    </edge>
    <edge id="-1231" from="1230" to="987" priority="-1">
        <lane id="-1231_0" index="0" allow="pedestrian" speed="13.89" length="115.44" width="2.00" shape="1.62,680.21 114.25,705.51"/>
        <lane id="-1231_1" index="1" disallow="pedestrian" speed="13.89" length="115.44" shape="1.05,682.75 113.68,708.04"/>
        <lane id="-1231_2" index="2" disallow="pedestrian" speed="13.89" length="115.44" shape="0.35,685.87 112.98,711.17"/>
    </edge>
    <edge id="-1241" from="1240" to="987" priority="-1">
        <lane id="-1241_0" index="0" allow="pedestrian" speed="13.89" length="100.72" width="2.00" shape="148.84,823.37 121.42,726.45"/>
        <lane id="-1241_1" index="1" disallow="pedestrian" speed="13.89" length="100.72" shape="151.34,822.67 123.92,725.75"/>
    </edge>
    <edge id="-1251" from="1250" to="987" priority="-1">
        <lane id="-1251_0" index="0" allow="pedestrian" speed="13.89" length="111.65" width="2.00" shape="115.71,590.94 125.61,702.14"/>
        <lane id="-1251_1" index="1" disallow="pedestrian" speed="13.89" length="111.65" shape="113.12,591.17 123.02,702.37"/>
    </edge>
    <edge id="-127" from="126" to="53" priority="-1">
        <lane id="-127_0" index="0" allow="pedestrian" speed="13.89" length="60.24" width="2.00" shape="659.24,465.03 653.59,405.05"/>
        <lane id="-127_1" index="1" disallow="pedestrian" speed="13.89" length="60.24" shape="661.83,464.78 656.18,404.81"/>
    </edge>
    <edge id="-1356" from="1355" to="1004" priority="-1">
        <lane id="-1356_0" index="0" allow="pedestrian" speed="13.89" length="75.31" width="2.00" shape="873.72,108.13 811.45,150.47"/>
        <lane id="-1356_1" index="1" disallow="pedestrian" speed="13.89" length="75.31" shape="872.26,105.98 809.98,148.32"/>
        <lane id="-1356_2" index="2" disallow="pedestrian" speed="13.89" length="75.31" shape="870.46,103.33 808.19,145.67"/>
    </edge>
    <edge id="-1466" from="1465" to="1048" priority="-1">
        <lane id="-1466_0" index="0" allow="pedestrian" speed="13.89" length="102.51" width="2.00" shape="936.43,220.08 843.78,263.93"/>
        <lane id="-1466_1" index="1" disallow="pedestrian" speed="13.89" length="102.51" shape="935.32,217.73 842.67,261.58"/>
        <lane id="-1466_2" index="2" disallow="pedestrian" speed="13.89" length="102.51" shape="933.95,214.83 841.30,258.69"/>
    </edge>
    <edge id="-1502" from="1501" to="1048" priority="-1">
        <lane id="-1502_0" index="0" allow="pedestrian" speed="13.89" length="126.28" width="2.00" shape="913.23,373.39 833.86,275.17"/>
        <lane id="-1502_1" index="1" disallow="pedestrian" speed="13.89" length="126.28" shape="915.26,371.76 835.88,273.54"/>
    </edge>
    <edge id="-1503" from="1465" to="1062" priority="-1">
        <lane id="-1503_0" index="0" allow="pedestrian" speed="13.89" length="92.31" width="2.00" shape="930.94,202.77 870.94,132.62"/>
        <lane id="-1503_1" index="1" disallow="pedestrian" speed="13.89" length="92.31" shape="932.92,201.08 872.92,130.93"/>
    </edge>
    <edge id="-1505" from="1504" to="1062" priority="-1">
        <lane id="-1505_0" index="0" allow="pedestrian" speed="13.89" length="127.33" width="2.00" shape="913.48,1.24 875.98,122.92"/>
        <lane id="-1505_1" index="1" disallow="pedestrian" speed="13.89" length="127.33" shape="911.00,0.47 873.49,122.15"/>
    </edge>
    <edge id="-153" from="152" to="53" priority="-1">
        <lane id="-153_0" index="0" allow="pedestrian" speed="13.89" length="102.26" width="2.00" shape="756.54,343.05 667.95,394.13"/>
        <lane id="-153_1" index="1" disallow="pedestrian" speed="13.89" length="102.26" shape="755.24,340.80 666.65,391.88"/>
    </edge>
    <edge id="-158" from="19" to="64" priority="-1">
        <lane id="-158_0" index="0" allow="pedestrian" speed="13.89" length="107.20" width="2.00" shape="219.89,251.97 198.88,357.09"/>
        <lane id="-158_1" index="1" disallow="pedestrian" speed="13.89" length="107.20" shape="217.35,251.46 196.33,356.58"/>
        <lane id="-158_2" index="2" disallow="pedestrian" speed="13.89" length="107.20" shape="214.21,250.83 193.19,355.96"/>
    </edge>
    <edge id="-1610" from="954" to="1103" priority="-1">
        <lane id="-1610_0" index="0" allow="pedestrian" speed="13.89" length="105.73" width="2.00" shape="700.02,525.93 765.27,609.13"/>
        <lane id="-1610_1" index="1" disallow="pedestrian" speed="13.89" length="105.73" shape="697.97,527.54 763.22,610.74"/>
        <lane id="-1610_2" index="2" disallow="pedestrian" speed="13.89" length="105.73" shape="695.46,529.51 760.70,612.71"/>
    </edge>
    <edge id="-1614" from="1613" to="1103" priority="-1">
        <lane id="-1614_0" index="0" allow="pedestrian" speed="13.89" length="90.36" width="2.00" shape="874.41,631.77 784.06,630.36"/>
        <lane id="-1614_1" index="1" disallow="pedestrian" speed="13.89" length="90.36" shape="874.45,629.17 784.10,627.76"/>
    </edge>
    <edge id="-163" from="162" to="116" priority="-1">
        <lane id="-163_0" index="0" allow="pedestrian" speed="13.89" length="60.13" width="2.00" shape="370.76,522.79 402.31,471.59"/>
        <lane id="-163_1" index="1" disallow="pedestrian" speed="13.89" length="60.13" shape="372.98,524.15 404.53,472.96"/>
        <lane id="-163_2" index="2" disallow="pedestrian" speed="13.89" length="60.13" shape="375.70,525.83 407.25,474.64"/>
    </edge>
    <edge id="-1644" from="1643" to="1103" priority="-1">
        <lane id="-1644_0" index="0" allow="pedestrian" speed="13.89" length="94.67" width="2.00" shape="813.27,722.19 767.83,639.14"/>
        <lane id="-1644_1" index="1" disallow="pedestrian" speed="13.89" length="94.67" shape="815.55,720.94 770.11,637.89"/>
        <lane id="-1644_2" index="2" disallow="pedestrian" speed="13.89" length="94.67" shape="818.36,719.41 772.91,636.35"/>
    </edge>
    <edge id="-1660" from="1659" to="1103" priority="-1">
        <lane id="-1660_0" index="0" allow="pedestrian" speed="13.89" length="89.00" width="2.00" shape="820.81,534.81 782.41,615.10"/>
        <lane id="-1660_1" index="1" disallow="pedestrian" speed="13.89" length="89.00" shape="818.46,533.69 780.06,613.98"/>
        <lane id="-1660_2" index="2" disallow="pedestrian" speed="13.89" length="89.00" shape="815.57,532.31 777.17,612.60"/>
    </edge>
    <edge id="-167" from="166" to="116" priority="-1">
        <lane id="-167_0" index="0" allow="pedestrian" speed="13.89" length="98.44" width="2.00" shape="517.46,468.93 419.24,475.47"/>
        <lane id="-167_1" index="1" disallow="pedestrian" speed="13.89" length="98.44" shape="517.29,466.33 419.07,472.87"/>
        <lane id="-167_2" index="2" disallow="pedestrian" speed="13.89" length="98.44" shape="517.07,463.14 418.85,469.68"/>
    </edge>
    <edge id="-1672" from="1671" to="62" priority="-1">
        <lane id="-1672_0" index="0" allow="pedestrian" speed="13.89" length="112.18" width="2.00" shape="154.23,437.05 264.33,458.56"/>
        <lane id="-1672_1" index="1" disallow="pedestrian" speed="13.89" length="112.18" shape="153.73,439.60 263.83,461.11"/>
    </edge>
    <edge id="-1673" from="1671" to="64" priority="-1">
        <lane id="-1673_0" index="0" allow="pedestrian" speed="13.89" length="68.53" width="2.00" shape="146.33,431.28 181.27,372.32"/>
        <lane id="-1673_1" index="1" disallow="pedestrian" speed="13.89" length="68.53" shape="148.57,432.60 183.51,373.65"/>
    </edge>
    <edge id="-1677" from="1676" to="1224" priority="-1">
        <lane id="-1677_0" index="0" allow="pedestrian" speed="13.89" length="123.07" width="2.00" shape="289.49,1088.70 365.48,991.89"/>
        <lane id="-1677_1" index="1" disallow="pedestrian" speed="13.89" length="123.07" shape="291.53,1090.31 367.53,993.50"/>
        <lane id="-1677_2" index="2" disallow="pedestrian" speed="13.89" length="123.07" shape="294.05,1092.28 370.05,995.47"/>
    </edge>
    <edge id="-1681" from="1680" to="1224" priority="-1">
        <lane id="-1681_0" index="0" allow="pedestrian" speed="13.89" length="82.08" width="2.00" shape="451.03,1042.68 380.69,1000.37"/>
        <lane id="-1681_1" index="1" disallow="pedestrian" speed="13.89" length="82.08" shape="452.37,1040.45 382.03,998.15"/>
        <lane id="-1681_2" index="2" disallow="pedestrian" speed="13.89" length="82.08" shape="454.02,1037.71 383.68,995.40"/>
    </edge>
    <edge id="-20" from="19" to="8" priority="-1">
        <lane id="-20_0" index="0" allow="pedestrian" speed="13.89" length="112.96" width="2.00" shape="224.86,238.20 336.60,254.74"/>
        <lane id="-20_1" index="1" disallow="pedestrian" speed="13.89" length="112.96" shape="224.48,240.77 336.22,257.31"/>
        <lane id="-20_2" index="2" disallow="pedestrian" speed="13.89" length="112.96" shape="224.01,243.93 335.75,260.48"/>
    </edge>
    <edge id="-26" from="25" to="8" priority="-1">
        <lane id="-26_0" index="0" allow="pedestrian" speed="13.89" length="77.02" width="2.00" shape="337.80,174.03 350.80,249.94"/>
        <lane id="-26_1" index="1" disallow="pedestrian" speed="13.89" length="77.02" shape="335.24,174.47 348.24,250.38"/>
    </edge>
    <edge id="-273" from="272" to="126" priority="-1">
        <lane id="-273_0" index="0" allow="pedestrian" speed="13.89" length="92.73" width="2.00" shape="755.63,426.25 677.20,475.73"/>
        <lane id="-273_1" index="1" disallow="pedestrian" speed="13.89" length="92.73" shape="754.24,424.05 675.81,473.53"/>
    </edge>
    <edge id="-28" from="27" to="8" priority="-1">
        <lane id="-28_0" index="0" allow="pedestrian" speed="13.89" length="95.24" width="2.00" shape="314.13,366.38 338.57,274.32"/>
        <lane id="-28_1" index="1" disallow="pedestrian" speed="13.89" length="95.24" shape="316.64,367.04 341.09,274.99"/>
        <lane id="-28_2" index="2" disallow="pedestrian" speed="13.89" length="95.24" shape="319.73,367.87 344.18,275.81"/>
    </edge>
    <edge id="-281" from="280" to="126" priority="-1">
        <lane id="-281_0" index="0" allow="pedestrian" speed="13.89" length="116.29" width="2.00" shape="540.10,509.02 652.12,477.78"/>
        <lane id="-281_1" index="1" disallow="pedestrian" speed="13.89" length="116.29" shape="540.80,511.52 652.82,480.28"/>
    </edge>
    <edge id="-288" from="62" to="162" priority="-1">
        <lane id="-288_0" index="0" allow="pedestrian" speed="13.89" length="105.76" width="2.00" shape="280.94,461.65 366.66,523.60"/>
        <lane id="-288_1" index="1" disallow="pedestrian" speed="13.89" length="105.76" shape="279.42,463.75 365.13,525.71"/>
        <lane id="-288_2" index="2" disallow="pedestrian" speed="13.89" length="105.76" shape="277.54,466.35 363.26,528.30"/>
    </edge>
    <edge id="-290" from="289" to="162" priority="-1">
        <lane id="-290_0" index="0" allow="pedestrian" speed="13.89" length="85.03" width="2.00" shape="406.47,620.71 370.26,543.78"/>
        <lane id="-290_1" index="1" disallow="pedestrian" speed="13.89" length="85.03" shape="408.83,619.60 372.61,542.67"/>
    </edge>
    <edge id="-291" from="6" to="166" priority="-1">
        <lane id="-291_0" index="0" allow="pedestrian" speed="13.89" length="79.29" width="2.00" shape="544.59,377.76 530.47,455.78"/>
        <lane id="-291_1" index="1" disallow="pedestrian" speed="13.89" length="79.29" shape="542.03,377.29 527.91,455.31"/>
    </edge>
    <edge id="-3" from="2" to="1" priority="-1">
        <lane id="-3_0" index="0" allow="pedestrian" speed="13.89" length="78.97" width="2.00" shape="512.04,248.48 481.18,321.17"/>
        <lane id="-3_1" index="1" disallow="pedestrian" speed="13.89" length="78.97" shape="509.64,247.47 478.79,320.16"/>
        <lane id="-3_2" index="2" disallow="pedestrian" speed="13.89" length="78.97" shape="506.70,246.22 475.84,318.91"/>
    </edge>
    <edge id="-305" from="304" to="166" priority="-1">
        <lane id="-305_0" index="0" allow="pedestrian" speed="13.89" length="89.15" width="2.00" shape="515.04,560.84 520.40,471.85"/>
        <lane id="-305_1" index="1" disallow="pedestrian" speed="13.89" length="89.15" shape="517.63,560.99 522.99,472.00"/>
    </edge>
    <edge id="-310" from="309" to="120" priority="-1">
        <lane id="-310_0" index="0" allow="pedestrian" speed="13.89" length="104.13" width="2.00" shape="700.55,165.01 643.52,252.13"/>
        <lane id="-310_1" index="1" disallow="pedestrian" speed="13.89" length="104.13" shape="698.37,163.58 641.34,250.71"/>
        <lane id="-310_2" index="2" disallow="pedestrian" speed="13.89" length="104.13" shape="695.69,161.83 638.67,248.96"/>
    </edge>
    <edge id="-352" from="351" to="120" priority="-1">
        <lane id="-352_0" index="0" allow="pedestrian" speed="13.89" length="58.95" width="2.00" shape="699.28,283.10 641.76,270.21"/>
        <lane id="-352_1" index="1" disallow="pedestrian" speed="13.89" length="58.95" shape="699.85,280.56 642.33,267.67"/>
        <lane id="-352_2" index="2" disallow="pedestrian" speed="13.89" length="58.95" shape="700.55,277.44 643.02,264.55"/>
    </edge>
    <edge id="-460" from="459" to="280" priority="-1">
        <lane id="-460_0" index="0" allow="pedestrian" speed="13.89" length="71.11" width="2.00" shape="556.18,592.25 531.66,525.50"/>
        <lane id="-460_1" index="1" disallow="pedestrian" speed="13.89" length="71.11" shape="558.62,591.35 534.10,524.60"/>
    </edge>
    <edge id="-48" from="47" to="8" priority="-1">
        <lane id="-48_0" index="0" allow="pedestrian" speed="13.89" length="80.72" width="2.00" shape="430.81,215.38 363.32,259.65"/>
        <lane id="-48_1" index="1" disallow="pedestrian" speed="13.89" length="80.72" shape="429.39,213.20 361.89,257.48"/>
    </edge>
    <edge id="-5" from="4" to="1" priority="-1">
        <lane id="-5_0" index="0" allow="pedestrian" speed="13.89" length="110.95" width="2.00" shape="442.57,449.21 460.65,339.75"/>
        <lane id="-5_1" index="1" disallow="pedestrian" speed="13.89" length="110.95" shape="445.13,449.64 463.22,340.17"/>
        <lane id="-5_2" index="2" disallow="pedestrian" speed="13.89" length="110.95" shape="448.29,450.16 466.38,340.69"/>
    </edge>
    <edge id="-54" from="53" to="6" priority="-1">
        <lane id="-54_0" index="0" allow="pedestrian" speed="13.89" length="95.04" width="2.00" shape="640.20,399.01 548.12,375.49"/>
        <lane id="-54_1" index="1" disallow="pedestrian" speed="13.89" length="95.04" shape="640.84,396.49 548.76,372.97"/>
        <lane id="-54_2" index="2" disallow="pedestrian" speed="13.89" length="95.04" shape="641.63,393.39 549.55,369.87"/>
    </edge>
    <edge id="-570" from="569" to="289" priority="-1">
        <lane id="-570_0" index="0" allow="pedestrian" speed="13.89" length="97.25" width="2.00" shape="491.63,697.11 417.80,633.81"/>
        <lane id="-570_1" index="1" disallow="pedestrian" speed="13.89" length="97.25" shape="493.32,695.14 419.49,631.83"/>
    </edge>
    <edge id="-574" from="573" to="289" priority="-1">
        <lane id="-574_0" index="0" allow="pedestrian" speed="13.89" length="76.52" width="2.00" shape="349.48,676.96 405.40,624.72"/>
        <lane id="-574_1" index="1" disallow="pedestrian" speed="13.89" length="76.52" shape="351.25,678.86 407.17,626.62"/>
    </edge>
    <edge id="-63" from="62" to="27" priority="-1">
        <lane id="-63_0" index="0" allow="pedestrian" speed="13.89" length="75.02" width="2.00" shape="269.92,452.67 305.41,386.58"/>
        <lane id="-63_1" index="1" disallow="pedestrian" speed="13.89" length="75.02" shape="272.21,453.90 307.70,387.81"/>
        <lane id="-63_2" index="2" disallow="pedestrian" speed="13.89" length="75.02" shape="275.03,455.42 310.52,389.32"/>
    </edge>
    <edge id="-65" from="64" to="27" priority="-1">
        <lane id="-65_0" index="0" allow="pedestrian" speed="13.89" length="103.64" width="2.00" shape="201.38,360.40 304.71,368.44"/>
        <lane id="-65_1" index="1" disallow="pedestrian" speed="13.89" length="103.64" shape="201.18,362.99 304.50,371.03"/>
        <lane id="-65_2" index="2" disallow="pedestrian" speed="13.89" length="103.64" shape="200.93,366.18 304.26,374.22"/>
    </edge>
    <edge id="-679" from="152" to="351" priority="-1">
        <lane id="-679_0" index="0" allow="pedestrian" speed="13.89" length="57.39" width="2.00" shape="751.25,329.02 710.16,288.96"/>
        <lane id="-679_1" index="1" disallow="pedestrian" speed="13.89" length="57.39" shape="753.06,327.16 711.97,287.10"/>
        <lane id="-679_2" index="2" disallow="pedestrian" speed="13.89" length="57.39" shape="755.29,324.87 714.20,284.81"/>
    </edge>
    <edge id="-682" from="569" to="459" priority="-1">
        <lane id="-682_0" index="0" allow="pedestrian" speed="13.89" length="107.52" width="2.00" shape="501.16,690.08 556.64,597.98"/>
        <lane id="-682_1" index="1" disallow="pedestrian" speed="13.89" length="107.52" shape="503.38,691.43 558.87,599.33"/>
    </edge>
    <edge id="-696" from="695" to="459" priority="-1">
        <lane id="-696_0" index="0" allow="pedestrian" speed="13.89" length="63.22" width="2.00" shape="632.16,613.53 569.93,602.37"/>
        <lane id="-696_1" index="1" disallow="pedestrian" speed="13.89" length="63.22" shape="632.62,610.97 570.39,599.81"/>
    </edge>
    <edge id="-7" from="6" to="1" priority="-1">
        <lane id="-7_0" index="0" allow="pedestrian" speed="13.89" length="66.60" width="2.00" shape="534.68,370.71 475.65,339.87"/>
        <lane id="-7_1" index="1" disallow="pedestrian" speed="13.89" length="66.60" shape="535.88,368.41 476.85,337.57"/>
        <lane id="-7_2" index="2" disallow="pedestrian" speed="13.89" length="66.60" shape="537.36,365.57 478.33,334.73"/>
    </edge>
    <edge id="-804" from="803" to="569" priority="-1">
        <lane id="-804_0" index="0" allow="pedestrian" speed="13.89" length="57.59" width="2.00" shape="457.40,747.45 492.94,702.13"/>
        <lane id="-804_1" index="1" disallow="pedestrian" speed="13.89" length="57.59" shape="459.44,749.05 494.99,703.73"/>
    </edge>
    <edge id="-805" from="803" to="573" priority="-1">
        <lane id="-805_0" index="0" allow="pedestrian" speed="13.89" length="111.22" width="2.00" shape="444.26,759.82 352.90,696.39"/>
        <lane id="-805_1" index="1" disallow="pedestrian" speed="13.89" length="111.22" shape="445.74,757.68 354.38,694.26"/>
    </edge>
    <edge id="-809" from="808" to="573" priority="-1">
        <lane id="-809_0" index="0" allow="pedestrian" speed="13.89" length="79.44" width="2.00" shape="262.33,681.39 341.73,678.98"/>
        <lane id="-809_1" index="1" disallow="pedestrian" speed="13.89" length="79.44" shape="262.41,683.99 341.81,681.58"/>
        <lane id="-809_2" index="2" disallow="pedestrian" speed="13.89" length="79.44" shape="262.50,687.19 341.91,684.77"/>
    </edge>
    <edge id="-9" from="8" to="1" priority="-1">
        <lane id="-9_0" index="0" allow="pedestrian" speed="13.89" length="113.39" width="2.00" shape="363.56,263.44 463.62,316.78"/>
        <lane id="-9_1" index="1" disallow="pedestrian" speed="13.89" length="113.39" shape="362.33,265.74 462.40,319.08"/>
        <lane id="-9_2" index="2" disallow="pedestrian" speed="13.89" length="113.39" shape="360.83,268.56 460.89,321.90"/>
    </edge>
    <edge id="-920" from="919" to="351" priority="-1">
        <lane id="-920_0" index="0" allow="pedestrian" speed="13.89" length="88.81" width="2.00" shape="753.29,190.58 719.37,272.66"/>
        <lane id="-920_1" index="1" disallow="pedestrian" speed="13.89" length="88.81" shape="750.89,189.59 716.97,271.66"/>
        <lane id="-920_2" index="2" disallow="pedestrian" speed="13.89" length="88.81" shape="747.93,188.36 714.01,270.44"/>
    </edge>
    <edge id="-925" from="924" to="695" priority="-1">
        <lane id="-925_0" index="0" allow="pedestrian" speed="13.89" length="67.23" width="2.00" shape="665.79,677.71 638.35,616.34"/>
        <lane id="-925_1" index="1" disallow="pedestrian" speed="13.89" length="67.23" shape="668.16,676.65 640.72,615.28"/>
    </edge>
    <edge id="-955" from="954" to="695" priority="-1">
        <lane id="-955_0" index="0" allow="pedestrian" speed="13.89" length="79.09" width="2.00" shape="684.54,535.42 647.92,605.52"/>
        <lane id="-955_1" index="1" disallow="pedestrian" speed="13.89" length="79.09" shape="682.24,534.22 645.62,604.31"/>
    </edge>
    <edge id="-964" from="963" to="803" priority="-1">
        <lane id="-964_0" index="0" allow="pedestrian" speed="13.89" length="74.05" width="2.00" shape="532.08,796.63 463.28,769.24"/>
        <lane id="-964_1" index="1" disallow="pedestrian" speed="13.89" length="74.05" shape="533.04,794.21 464.24,766.83"/>
    </edge>
    <edge id="-986" from="985" to="803" priority="-1">
        <lane id="-986_0" index="0" allow="pedestrian" speed="13.89" length="94.66" width="2.00" shape="391.64,842.15 445.03,763.99"/>
        <lane id="-986_1" index="1" disallow="pedestrian" speed="13.89" length="94.66" shape="393.78,843.62 447.18,765.46"/>
    </edge>
    <edge id="-988" from="987" to="808" priority="-1">
        <lane id="-988_0" index="0" allow="pedestrian" speed="13.89" length="104.06" width="2.00" shape="129.35,709.21 231.16,687.64"/>
        <lane id="-988_1" index="1" disallow="pedestrian" speed="13.89" length="104.06" shape="129.89,711.75 231.70,690.19"/>
    </edge>
    <edge id="1002" from="808" to="1001" priority="-1">
        <lane id="1002_0" index="0" allow="pedestrian" speed="13.89" length="115.42" width="2.00" shape="251.64,700.19 261.54,815.19"/>
        <lane id="1002_1" index="1" disallow="pedestrian" speed="13.89" length="115.42" shape="249.05,700.42 258.95,815.41"/>
        <lane id="1002_2" index="2" disallow="pedestrian" speed="13.89" length="115.42" shape="245.86,700.69 255.76,815.68"/>
    </edge>
    <edge id="1005" from="309" to="1004" priority="-1">
        <lane id="1005_0" index="0" allow="pedestrian" speed="13.89" length="88.37" width="2.00" shape="707.80,152.61 795.42,141.16"/>
        <lane id="1005_1" index="1" disallow="pedestrian" speed="13.89" length="88.37" shape="708.13,155.19 795.75,143.74"/>
    </edge>
    <edge id="1023" from="309" to="1022" priority="-1">
        <lane id="1023_0" index="0" allow="pedestrian" speed="13.89" length="118.53" width="2.00" shape="693.61,147.77 713.73,30.96"/>
        <lane id="1023_1" index="1" disallow="pedestrian" speed="13.89" length="118.53" shape="696.17,148.21 716.29,31.40"/>
    </edge>
    <edge id="1049" from="919" to="1048" priority="-1">
        <lane id="1049_0" index="0" allow="pedestrian" speed="13.89" length="92.40" width="2.00" shape="765.64,182.10 827.93,250.34"/>
        <lane id="1049_1" index="1" disallow="pedestrian" speed="13.89" length="92.40" shape="763.72,183.85 826.01,252.10"/>
        <lane id="1049_2" index="2" disallow="pedestrian" speed="13.89" length="92.40" shape="761.35,186.01 823.64,254.25"/>
    </edge>
    <edge id="1063" from="919" to="1062" priority="-1">
        <lane id="1063_0" index="0" allow="pedestrian" speed="13.89" length="112.17" width="2.00" shape="760.97,168.10 864.14,124.07"/>
        <lane id="1063_1" index="1" disallow="pedestrian" speed="13.89" length="112.17" shape="761.99,170.49 865.16,126.47"/>
    </edge>
    <edge id="1070" from="924" to="1069" priority="-1">
        <lane id="1070_0" index="0" allow="pedestrian" speed="13.89" length="62.37" width="2.00" shape="686.86,691.19 723.76,741.47"/>
        <lane id="1070_1" index="1" disallow="pedestrian" speed="13.89" length="62.37" shape="684.77,692.73 721.66,743.01"/>
        <lane id="1070_2" index="2" disallow="pedestrian" speed="13.89" length="62.37" shape="682.19,694.62 719.08,744.90"/>
    </edge>
    <edge id="1074" from="924" to="1073" priority="-1">
        <lane id="1074_0" index="0" allow="pedestrian" speed="13.89" length="80.68" width="2.00" shape="672.54,696.70 625.97,762.59"/>
        <lane id="1074_1" index="1" disallow="pedestrian" speed="13.89" length="80.68" shape="670.41,695.20 623.84,761.09"/>
    </edge>
    <edge id="1104" from="924" to="1103" priority="-1">
        <lane id="1104_0" index="0" allow="pedestrian" speed="13.89" length="89.47" width="2.00" shape="680.33,674.16 755.59,625.77"/>
        <lane id="1104_1" index="1" disallow="pedestrian" speed="13.89" length="89.47" shape="681.74,676.34 756.99,627.95"/>
        <lane id="1104_2" index="2" disallow="pedestrian" speed="13.89" length="89.47" shape="683.47,679.04 758.72,630.65"/>
    </edge>
    <edge id="1106" from="152" to="1048" priority="-1">
        <lane id="1106_0" index="0" allow="pedestrian" speed="13.89" length="74.93" width="2.00" shape="767.70,319.71 817.91,264.09"/>
        <lane id="1106_1" index="1" disallow="pedestrian" speed="13.89" length="74.93" shape="769.63,321.45 819.84,265.83"/>
        <lane id="1106_2" index="2" disallow="pedestrian" speed="13.89" length="74.93" shape="772.01,323.60 822.21,267.98"/>
    </edge>
    <edge id="1112" from="963" to="1073" priority="-1">
        <lane id="1112_0" index="0" allow="pedestrian" speed="13.89" length="71.97" width="2.00" shape="549.31,785.95 616.39,759.86"/>
        <lane id="1112_1" index="1" disallow="pedestrian" speed="13.89" length="71.97" shape="550.25,788.38 617.33,762.28"/>
        <lane id="1112_2" index="2" disallow="pedestrian" speed="13.89" length="71.97" shape="551.41,791.36 618.49,765.27"/>
    </edge>
    <edge id="1118" from="963" to="1117" priority="-1">
        <lane id="1118_0" index="0" allow="pedestrian" speed="13.89" length="93.23" width="2.00" shape="542.79,811.68 516.71,901.18"/>
        <lane id="1118_1" index="1" disallow="pedestrian" speed="13.89" length="93.23" shape="540.30,810.95 514.21,900.45"/>
    </edge>
    <edge id="117" from="27" to="116" priority="-1">
        <lane id="117_0" index="0" allow="pedestrian" speed="13.89" length="113.10" width="2.00" shape="328.93,380.81 409.96,459.72"/>
        <lane id="117_1" index="1" disallow="pedestrian" speed="13.89" length="113.10" shape="327.12,382.67 408.15,461.58"/>
    </edge>
    <edge id="118" from="47" to="2" priority="-1">
        <lane id="118_0" index="0" allow="pedestrian" speed="13.89" length="69.23" width="2.00" shape="434.45,207.33 499.85,230.05"/>
        <lane id="118_1" index="1" disallow="pedestrian" speed="13.89" length="69.23" shape="433.59,209.79 498.99,232.51"/>
    </edge>
    <edge id="121" from="2" to="120" priority="-1">
        <lane id="121_0" index="0" allow="pedestrian" speed="13.89" length="106.58" width="2.00" shape="518.58,231.86 623.38,251.23"/>
        <lane id="121_1" index="1" disallow="pedestrian" speed="13.89" length="106.58" shape="518.10,234.42 622.91,253.78"/>
        <lane id="121_2" index="2" disallow="pedestrian" speed="13.89" length="106.58" shape="517.52,237.56 622.33,256.93"/>
    </edge>
    <edge id="1220" from="963" to="1219" priority="-1">
        <lane id="1220_0" index="0" allow="pedestrian" speed="13.89" length="76.11" width="2.00" shape="554.79,802.76 607.48,857.67"/>
        <lane id="1220_1" index="1" disallow="pedestrian" speed="13.89" length="76.11" shape="552.91,804.56 605.60,859.47"/>
    </edge>
    <edge id="1221" from="985" to="1117" priority="-1">
        <lane id="1221_0" index="0" allow="pedestrian" speed="13.89" length="108.60" width="2.00" shape="403.60,853.29 501.82,899.63"/>
        <lane id="1221_1" index="1" disallow="pedestrian" speed="13.89" length="108.60" shape="402.49,855.64 500.71,901.98"/>
    </edge>
    <edge id="1225" from="985" to="1224" priority="-1">
        <lane id="1225_0" index="0" allow="pedestrian" speed="13.89" length="123.93" width="2.00" shape="396.59,862.83 384.58,986.17"/>
        <lane id="1225_1" index="1" disallow="pedestrian" speed="13.89" length="123.93" shape="394.01,862.58 381.99,985.92"/>
        <lane id="1225_2" index="2" disallow="pedestrian" speed="13.89" length="123.93" shape="390.82,862.27 378.81,985.61"/>
    </edge>
    <edge id="123" from="53" to="120" priority="-1">
        <lane id="123_0" index="0" allow="pedestrian" speed="13.89" length="109.58" width="2.00" shape="646.63,382.04 625.00,274.61"/>
        <lane id="123_1" index="1" disallow="pedestrian" speed="13.89" length="109.58" shape="649.18,381.52 627.55,274.09"/>
        <lane id="123_2" index="2" disallow="pedestrian" speed="13.89" length="109.58" shape="652.32,380.89 630.69,273.46"/>
    </edge>
    <edge id="1231" from="987" to="1230" priority="-1">
        <lane id="1231_0" index="0" allow="pedestrian" speed="13.89" length="115.44" width="2.00" shape="111.71,716.82 -0.92,691.53"/>
        <lane id="1231_1" index="1" disallow="pedestrian" speed="13.89" length="115.44" shape="112.28,714.29 -0.35,688.99"/>
    </edge>
    <edge id="1241" from="987" to="1240" priority="-1">
        <lane id="1241_0" index="0" allow="pedestrian" speed="13.89" length="100.72" width="2.00" shape="129.50,724.17 156.92,821.09"/>
        <lane id="1241_1" index="1" disallow="pedestrian" speed="13.89" length="100.72" shape="127.00,724.88 154.42,821.79"/>
    </edge>
    <edge id="1251" from="987" to="1250" priority="-1">
        <lane id="1251_0" index="0" allow="pedestrian" speed="13.89" length="111.65" width="2.00" shape="117.24,702.89 107.35,591.68"/>
        <lane id="1251_1" index="1" disallow="pedestrian" speed="13.89" length="111.65" shape="119.83,702.66 109.94,591.45"/>
    </edge>
    <edge id="127" from="53" to="126" priority="-1">
        <lane id="127_0" index="0" allow="pedestrian" speed="13.89" length="60.24" width="2.00" shape="661.95,404.27 667.60,464.24"/>
        <lane id="127_1" index="1" disallow="pedestrian" speed="13.89" length="60.24" shape="659.36,404.51 665.01,464.48"/>
    </edge>
    <edge id="1356" from="1004" to="1355" priority="-1">
        <lane id="1356_0" index="0" allow="pedestrian" speed="13.89" length="75.31" width="2.00" shape="803.13,138.23 865.40,95.89"/>
        <lane id="1356_1" index="1" disallow="pedestrian" speed="13.89" length="75.31" shape="804.59,140.38 866.86,98.04"/>
        <lane id="1356_2" index="2" disallow="pedestrian" speed="13.89" length="75.31" shape="806.39,143.03 868.66,100.69"/>
    </edge>
    <edge id="1466" from="1048" to="1465" priority="-1">
        <lane id="1466_0" index="0" allow="pedestrian" speed="13.89" length="102.51" width="2.00" shape="837.45,250.56 930.10,206.70"/>
        <lane id="1466_1" index="1" disallow="pedestrian" speed="13.89" length="102.51" shape="838.56,252.91 931.21,209.05"/>
        <lane id="1466_2" index="2" disallow="pedestrian" speed="13.89" length="102.51" shape="839.93,255.80 932.58,211.94"/>
    </edge>
    <edge id="1502" from="1048" to="1501" priority="-1">
        <lane id="1502_0" index="0" allow="pedestrian" speed="13.89" length="126.28" width="2.00" shape="842.88,267.88 922.26,366.10"/>
        <lane id="1502_1" index="1" disallow="pedestrian" speed="13.89" length="126.28" shape="840.86,269.51 920.23,367.73"/>
        <lane id="1502_2" index="2" disallow="pedestrian" speed="13.89" length="126.28" shape="838.37,271.52 917.74,369.74"/>
    </edge>
    <edge id="1503" from="1062" to="1465" priority="-1">
        <lane id="1503_0" index="0" allow="pedestrian" speed="13.89" length="92.31" width="2.00" shape="877.33,127.16 937.33,197.31"/>
        <lane id="1503_1" index="1" disallow="pedestrian" speed="13.89" length="92.31" shape="875.35,128.85 935.35,199.00"/>
    </edge>
    <edge id="1505" from="1062" to="1504" priority="-1">
        <lane id="1505_0" index="0" allow="pedestrian" speed="13.89" length="127.33" width="2.00" shape="867.95,120.44 905.46,-1.24"/>
        <lane id="1505_1" index="1" disallow="pedestrian" speed="13.89" length="127.33" shape="870.44,121.21 907.94,-0.47"/>
    </edge>
    <edge id="153" from="53" to="152" priority="-1">
        <lane id="153_0" index="0" allow="pedestrian" speed="13.89" length="102.26" width="2.00" shape="662.16,384.08 750.75,333.00"/>
        <lane id="153_1" index="1" disallow="pedestrian" speed="13.89" length="102.26" shape="663.45,386.33 752.05,335.25"/>
        <lane id="153_2" index="2" disallow="pedestrian" speed="13.89" length="102.26" shape="665.05,389.10 753.64,338.03"/>
    </edge>
    <edge id="158" from="64" to="19" priority="-1">
        <lane id="158_0" index="0" allow="pedestrian" speed="13.89" length="107.20" width="2.00" shape="187.50,354.82 208.52,249.70"/>
        <lane id="158_1" index="1" disallow="pedestrian" speed="13.89" length="107.20" shape="190.05,355.33 211.07,250.20"/>
    </edge>
    <edge id="1610" from="1103" to="954" priority="-1">
        <lane id="1610_0" index="0" allow="pedestrian" speed="13.89" length="105.73" width="2.00" shape="753.62,618.27 688.37,535.07"/>
        <lane id="1610_1" index="1" disallow="pedestrian" speed="13.89" length="105.73" shape="755.67,616.66 690.42,533.46"/>
        <lane id="1610_2" index="2" disallow="pedestrian" speed="13.89" length="105.73" shape="758.19,614.69 692.94,531.49"/>
    </edge>
    <edge id="1614" from="1103" to="1613" priority="-1">
        <lane id="1614_0" index="0" allow="pedestrian" speed="13.89" length="90.36" width="2.00" shape="784.24,618.76 874.60,620.17"/>
        <lane id="1614_1" index="1" disallow="pedestrian" speed="13.89" length="90.36" shape="784.20,621.36 874.56,622.77"/>
        <lane id="1614_2" index="2" disallow="pedestrian" speed="13.89" length="90.36" shape="784.15,624.56 874.51,625.97"/>
    </edge>
    <edge id="163" from="116" to="162" priority="-1">
        <lane id="163_0" index="0" allow="pedestrian" speed="13.89" length="60.13" width="2.00" shape="414.91,479.36 383.36,530.55"/>
        <lane id="163_1" index="1" disallow="pedestrian" speed="13.89" length="60.13" shape="412.70,477.99 381.15,529.19"/>
        <lane id="163_2" index="2" disallow="pedestrian" speed="13.89" length="60.13" shape="409.97,476.32 378.43,527.51"/>
    </edge>
    <edge id="1644" from="1103" to="1643" priority="-1">
        <lane id="1644_0" index="0" allow="pedestrian" speed="13.89" length="94.67" width="2.00" shape="778.00,633.57 823.44,716.62"/>
        <lane id="1644_1" index="1" disallow="pedestrian" speed="13.89" length="94.67" shape="775.72,634.82 821.16,717.87"/>
    </edge>
    <edge id="1660" from="1103" to="1659" priority="-1">
        <lane id="1660_0" index="0" allow="pedestrian" speed="13.89" length="89.00" width="2.00" shape="769.05,608.72 807.45,528.43"/>
        <lane id="1660_1" index="1" disallow="pedestrian" speed="13.89" length="89.00" shape="771.40,609.84 809.80,529.55"/>
        <lane id="1660_2" index="2" disallow="pedestrian" speed="13.89" length="89.00" shape="774.29,611.22 812.69,530.93"/>
    </edge>
    <edge id="167" from="116" to="166" priority="-1">
        <lane id="167_0" index="0" allow="pedestrian" speed="13.89" length="98.44" width="2.00" shape="418.47,463.89 516.69,457.35"/>
        <lane id="167_1" index="1" disallow="pedestrian" speed="13.89" length="98.44" shape="418.64,466.49 516.86,459.95"/>
    </edge>
    <edge id="1672" from="62" to="1671" priority="-1">
        <lane id="1672_0" index="0" allow="pedestrian" speed="13.89" length="112.18" width="2.00" shape="262.72,466.81 152.62,445.30"/>
        <lane id="1672_1" index="1" disallow="pedestrian" speed="13.89" length="112.18" shape="263.22,464.26 153.12,442.74"/>
    </edge>
    <edge id="1673" from="64" to="1671" priority="-1">
        <lane id="1673_0" index="0" allow="pedestrian" speed="13.89" length="68.53" width="2.00" shape="188.50,376.60 153.56,435.56"/>
        <lane id="1673_1" index="1" disallow="pedestrian" speed="13.89" length="68.53" shape="186.26,375.28 151.32,434.23"/>
    </edge>
    <edge id="1677" from="1224" to="1676" priority="-1">
        <lane id="1677_0" index="0" allow="pedestrian" speed="13.89" length="123.07" width="2.00" shape="377.12,1001.03 301.13,1097.84"/>
        <lane id="1677_1" index="1" disallow="pedestrian" speed="13.89" length="123.07" shape="375.08,999.42 299.09,1096.23"/>
        <lane id="1677_2" index="2" disallow="pedestrian" speed="13.89" length="123.07" shape="372.56,997.45 296.57,1094.26"/>
    </edge>
    <edge id="1681" from="1224" to="1680" priority="-1">
        <lane id="1681_0" index="0" allow="pedestrian" speed="13.89" length="82.08" width="2.00" shape="386.66,990.43 457.00,1032.74"/>
        <lane id="1681_1" index="1" disallow="pedestrian" speed="13.89" length="82.08" shape="385.32,992.66 455.66,1034.97"/>
    </edge>
    <edge id="20" from="8" to="19" priority="-1">
        <lane id="20_0" index="0" allow="pedestrian" speed="13.89" length="112.96" width="2.00" shape="334.90,266.21 223.16,249.67"/>
        <lane id="20_1" index="1" disallow="pedestrian" speed="13.89" length="112.96" shape="335.28,263.64 223.54,247.10"/>
    </edge>
    <edge id="26" from="8" to="25" priority="-1">
        <lane id="26_0" index="0" allow="pedestrian" speed="13.89" length="77.02" width="2.00" shape="339.37,251.90 326.37,175.99"/>
        <lane id="26_1" index="1" disallow="pedestrian" speed="13.89" length="77.02" shape="341.93,251.46 328.93,175.55"/>
        <lane id="26_2" index="2" disallow="pedestrian" speed="13.89" length="77.02" shape="345.09,250.92 332.08,175.01"/>
    </edge>
    <edge id="273" from="126" to="272" priority="-1">
        <lane id="273_0" index="0" allow="pedestrian" speed="13.89" length="92.73" width="2.00" shape="671.01,465.91 749.44,416.44"/>
        <lane id="273_1" index="1" disallow="pedestrian" speed="13.89" length="92.73" shape="672.40,468.11 750.83,418.64"/>
        <lane id="273_2" index="2" disallow="pedestrian" speed="13.89" length="92.73" shape="674.11,470.82 752.54,421.35"/>
    </edge>
    <edge id="28" from="8" to="27" priority="-1">
        <lane id="28_0" index="0" allow="pedestrian" speed="13.89" length="95.24" width="2.00" shape="352.88,278.12 328.43,370.18"/>
        <lane id="28_1" index="1" disallow="pedestrian" speed="13.89" length="95.24" shape="350.37,277.46 325.92,369.51"/>
        <lane id="28_2" index="2" disallow="pedestrian" speed="13.89" length="95.24" shape="347.27,276.63 322.83,368.69"/>
    </edge>
    <edge id="281" from="126" to="280" priority="-1">
        <lane id="281_0" index="0" allow="pedestrian" speed="13.89" length="116.29" width="2.00" shape="655.24,488.95 543.21,520.19"/>
        <lane id="281_1" index="1" disallow="pedestrian" speed="13.89" length="116.29" shape="654.54,486.45 542.52,517.69"/>
        <lane id="281_2" index="2" disallow="pedestrian" speed="13.89" length="116.29" shape="653.68,483.37 541.66,514.61"/>
    </edge>
    <edge id="288" from="162" to="62" priority="-1">
        <lane id="288_0" index="0" allow="pedestrian" speed="13.89" length="105.76" width="2.00" shape="359.86,533.01 274.15,471.05"/>
        <lane id="288_1" index="1" disallow="pedestrian" speed="13.89" length="105.76" shape="361.38,530.90 275.67,468.94"/>
    </edge>
    <edge id="290" from="162" to="289" priority="-1">
        <lane id="290_0" index="0" allow="pedestrian" speed="13.89" length="85.03" width="2.00" shape="380.75,538.84 416.97,615.77"/>
        <lane id="290_1" index="1" disallow="pedestrian" speed="13.89" length="85.03" shape="378.40,539.95 414.62,616.88"/>
        <lane id="290_2" index="2" disallow="pedestrian" speed="13.89" length="85.03" shape="375.51,541.31 411.72,618.24"/>
    </edge>
    <edge id="291" from="166" to="6" priority="-1">
        <lane id="291_0" index="0" allow="pedestrian" speed="13.89" length="79.29" width="2.00" shape="522.21,454.28 536.33,376.26"/>
        <lane id="291_1" index="1" disallow="pedestrian" speed="13.89" length="79.29" shape="524.76,454.74 538.88,376.72"/>
    </edge>
    <edge id="3" from="1" to="2" priority="-1">
        <lane id="3_0" index="0" allow="pedestrian" speed="13.89" length="78.97" width="2.00" shape="467.56,315.39 498.41,242.70"/>
        <lane id="3_1" index="1" disallow="pedestrian" speed="13.89" length="78.97" shape="469.95,316.41 500.81,243.72"/>
        <lane id="3_2" index="2" disallow="pedestrian" speed="13.89" length="78.97" shape="472.89,317.66 503.75,244.97"/>
    </edge>
    <edge id="305" from="166" to="304" priority="-1">
        <lane id="305_0" index="0" allow="pedestrian" speed="13.89" length="89.15" width="2.00" shape="528.78,472.35 523.42,561.34"/>
        <lane id="305_1" index="1" disallow="pedestrian" speed="13.89" length="89.15" shape="526.19,472.20 520.83,561.19"/>
    </edge>
    <edge id="310" from="120" to="309" priority="-1">
        <lane id="310_0" index="0" allow="pedestrian" speed="13.89" length="104.13" width="2.00" shape="633.81,245.78 690.84,158.66"/>
        <lane id="310_1" index="1" disallow="pedestrian" speed="13.89" length="104.13" shape="635.99,247.20 693.02,160.08"/>
    </edge>
    <edge id="352" from="120" to="351" priority="-1">
        <lane id="352_0" index="0" allow="pedestrian" speed="13.89" length="58.95" width="2.00" shape="644.99,255.77 702.52,268.66"/>
        <lane id="352_1" index="1" disallow="pedestrian" speed="13.89" length="58.95" shape="644.42,258.30 701.95,271.19"/>
        <lane id="352_2" index="2" disallow="pedestrian" speed="13.89" length="58.95" shape="643.72,261.43 701.25,274.32"/>
    </edge>
    <edge id="460" from="280" to="459" priority="-1">
        <lane id="460_0" index="0" allow="pedestrian" speed="13.89" length="71.11" width="2.00" shape="542.54,521.50 567.07,588.25"/>
        <lane id="460_1" index="1" disallow="pedestrian" speed="13.89" length="71.11" shape="540.10,522.40 564.63,589.15"/>
        <lane id="460_2" index="2" disallow="pedestrian" speed="13.89" length="71.11" shape="537.10,523.50 561.62,590.25"/>
    </edge>
    <edge id="48" from="8" to="47" priority="-1">
        <lane id="48_0" index="0" allow="pedestrian" speed="13.89" length="80.72" width="2.00" shape="358.71,252.63 426.21,208.35"/>
        <lane id="48_1" index="1" disallow="pedestrian" speed="13.89" length="80.72" shape="360.14,254.80 427.63,210.53"/>
    </edge>
    <edge id="5" from="1" to="4" priority="-1">
        <lane id="5_0" index="0" allow="pedestrian" speed="13.89" length="110.95" width="2.00" shape="472.10,341.64 454.01,451.10"/>
        <lane id="5_1" index="1" disallow="pedestrian" speed="13.89" length="110.95" shape="469.53,341.22 451.45,450.68"/>
    </edge>
    <edge id="54" from="6" to="53" priority="-1">
        <lane id="54_0" index="0" allow="pedestrian" speed="13.89" length="95.04" width="2.00" shape="551.78,361.15 643.86,384.67"/>
        <lane id="54_1" index="1" disallow="pedestrian" speed="13.89" length="95.04" shape="551.14,363.67 643.22,387.19"/>
        <lane id="54_2" index="2" disallow="pedestrian" speed="13.89" length="95.04" shape="550.34,366.77 642.43,390.29"/>
    </edge>
    <edge id="570" from="289" to="569" priority="-1">
        <lane id="570_0" index="0" allow="pedestrian" speed="13.89" length="97.25" width="2.00" shape="423.27,627.43 497.10,690.74"/>
        <lane id="570_1" index="1" disallow="pedestrian" speed="13.89" length="97.25" shape="421.58,629.40 495.41,692.71"/>
    </edge>
    <edge id="574" from="289" to="573" priority="-1">
        <lane id="574_0" index="0" allow="pedestrian" speed="13.89" length="76.52" width="2.00" shape="413.32,633.20 357.40,685.43"/>
        <lane id="574_1" index="1" disallow="pedestrian" speed="13.89" length="76.52" shape="411.54,631.30 355.62,683.53"/>
        <lane id="574_2" index="2" disallow="pedestrian" speed="13.89" length="76.52" shape="409.36,628.96 353.44,681.19"/>
    </edge>
    <edge id="63" from="27" to="62" priority="-1">
        <lane id="63_0" index="0" allow="pedestrian" speed="13.89" length="75.02" width="2.00" shape="315.63,392.07 280.14,458.16"/>
        <lane id="63_1" index="1" disallow="pedestrian" speed="13.89" length="75.02" shape="313.34,390.84 277.85,456.93"/>
    </edge>
    <edge id="65" from="27" to="64" priority="-1">
        <lane id="65_0" index="0" allow="pedestrian" speed="13.89" length="103.64" width="2.00" shape="303.56,383.19 200.23,375.16"/>
        <lane id="65_1" index="1" disallow="pedestrian" speed="13.89" length="103.64" shape="303.76,380.60 200.43,372.57"/>
        <lane id="65_2" index="2" disallow="pedestrian" speed="13.89" length="103.64" shape="304.01,377.41 200.68,369.37"/>
    </edge>
    <edge id="679" from="351" to="152" priority="-1">
        <lane id="679_0" index="0" allow="pedestrian" speed="13.89" length="57.39" width="2.00" shape="718.25,280.65 759.34,320.72"/>
        <lane id="679_1" index="1" disallow="pedestrian" speed="13.89" length="57.39" shape="716.44,282.51 757.53,322.58"/>
    </edge>
    <edge id="682" from="459" to="569" priority="-1">
        <lane id="682_0" index="0" allow="pedestrian" speed="13.89" length="107.52" width="2.00" shape="566.58,603.97 511.09,696.07"/>
        <lane id="682_1" index="1" disallow="pedestrian" speed="13.89" length="107.52" shape="564.35,602.63 508.87,694.73"/>
        <lane id="682_2" index="2" disallow="pedestrian" speed="13.89" length="107.52" shape="561.61,600.98 506.12,693.08"/>
    </edge>
    <edge id="696" from="459" to="695" priority="-1">
        <lane id="696_0" index="0" allow="pedestrian" speed="13.89" length="63.22" width="2.00" shape="571.98,590.95 634.21,602.11"/>
        <lane id="696_1" index="1" disallow="pedestrian" speed="13.89" length="63.22" shape="571.52,593.51 633.75,604.67"/>
        <lane id="696_2" index="2" disallow="pedestrian" speed="13.89" length="63.22" shape="570.95,596.66 633.18,607.82"/>
    </edge>
    <edge id="7" from="1" to="6" priority="-1">
        <lane id="7_0" index="0" allow="pedestrian" speed="13.89" length="66.60" width="2.00" shape="482.50,326.75 541.53,357.60"/>
        <lane id="7_1" index="1" disallow="pedestrian" speed="13.89" length="66.60" shape="481.30,329.06 540.33,359.90"/>
        <lane id="7_2" index="2" disallow="pedestrian" speed="13.89" length="66.60" shape="479.81,331.89 538.84,362.74"/>
    </edge>
    <edge id="804" from="569" to="803" priority="-1">
        <lane id="804_0" index="0" allow="pedestrian" speed="13.89" length="57.59" width="2.00" shape="502.07,709.29 466.53,754.61"/>
        <lane id="804_1" index="1" disallow="pedestrian" speed="13.89" length="57.59" shape="500.02,707.68 464.48,753.00"/>
        <lane id="804_2" index="2" disallow="pedestrian" speed="13.89" length="57.59" shape="497.50,705.71 461.96,751.03"/>
    </edge>
    <edge id="805" from="573" to="803" priority="-1">
        <lane id="805_0" index="0" allow="pedestrian" speed="13.89" length="111.22" width="2.00" shape="357.69,689.49 449.05,752.92"/>
        <lane id="805_1" index="1" disallow="pedestrian" speed="13.89" length="111.22" shape="356.21,691.63 447.57,755.05"/>
    </edge>
    <edge id="809" from="573" to="808" priority="-1">
        <lane id="809_0" index="0" allow="pedestrian" speed="13.89" length="79.44" width="2.00" shape="342.08,690.57 262.68,692.98"/>
        <lane id="809_1" index="1" disallow="pedestrian" speed="13.89" length="79.44" shape="342.01,687.97 262.60,690.38"/>
    </edge>
    <edge id="9" from="1" to="8" priority="-1">
        <lane id="9_0" index="0" allow="pedestrian" speed="13.89" length="113.39" width="2.00" shape="456.66,329.84 356.59,276.51"/>
        <lane id="9_1" index="1" disallow="pedestrian" speed="13.89" length="113.39" shape="457.88,327.55 357.82,274.21"/>
        <lane id="9_2" index="2" disallow="pedestrian" speed="13.89" length="113.39" shape="459.38,324.72 359.32,271.39"/>
    </edge>
    <edge id="920" from="351" to="919" priority="-1">
        <lane id="920_0" index="0" allow="pedestrian" speed="13.89" length="88.81" width="2.00" shape="705.69,267.00 739.62,184.93"/>
        <lane id="920_1" index="1" disallow="pedestrian" speed="13.89" length="88.81" shape="708.10,268.00 742.02,185.92"/>
        <lane id="920_2" index="2" disallow="pedestrian" speed="13.89" length="88.81" shape="711.05,269.22 744.98,187.14"/>
    </edge>
    <edge id="925" from="695" to="924" priority="-1">
        <lane id="925_0" index="0" allow="pedestrian" speed="13.89" length="67.23" width="2.00" shape="648.94,611.61 676.38,672.98"/>
        <lane id="925_1" index="1" disallow="pedestrian" speed="13.89" length="67.23" shape="646.57,612.67 674.01,674.04"/>
        <lane id="925_2" index="2" disallow="pedestrian" speed="13.89" length="67.23" shape="643.65,613.98 671.08,675.35"/>
    </edge>
    <edge id="955" from="695" to="954" priority="-1">
        <lane id="955_0" index="0" allow="pedestrian" speed="13.89" length="79.09" width="2.00" shape="637.64,600.15 674.26,530.05"/>
        <lane id="955_1" index="1" disallow="pedestrian" speed="13.89" length="79.09" shape="639.94,601.35 676.56,531.25"/>
        <lane id="955_2" index="2" disallow="pedestrian" speed="13.89" length="79.09" shape="642.78,602.83 679.40,532.73"/>
    </edge>
    <edge id="964" from="803" to="963" priority="-1">
        <lane id="964_0" index="0" allow="pedestrian" speed="13.89" length="74.05" width="2.00" shape="467.57,758.47 536.37,785.85"/>
        <lane id="964_1" index="1" disallow="pedestrian" speed="13.89" length="74.05" shape="466.61,760.88 535.41,788.26"/>
        <lane id="964_2" index="2" disallow="pedestrian" speed="13.89" length="74.05" shape="465.42,763.86 534.22,791.24"/>
    </edge>
    <edge id="986" from="803" to="985" priority="-1">
        <lane id="986_0" index="0" allow="pedestrian" speed="13.89" length="94.66" width="2.00" shape="454.61,770.54 401.22,848.70"/>
        <lane id="986_1" index="1" disallow="pedestrian" speed="13.89" length="94.66" shape="452.46,769.07 399.07,847.23"/>
        <lane id="986_2" index="2" disallow="pedestrian" speed="13.89" length="94.66" shape="449.82,767.27 396.43,845.42"/>
    </edge>
    <edge id="988" from="808" to="987" priority="-1">
        <lane id="988_0" index="0" allow="pedestrian" speed="13.89" length="104.06" width="2.00" shape="233.56,698.99 131.76,720.56"/>
        <lane id="988_1" index="1" disallow="pedestrian" speed="13.89" length="104.06" shape="233.02,696.45 131.22,718.02"/>
        <lane id="988_2" index="2" disallow="pedestrian" speed="13.89" length="104.06" shape="232.36,693.32 130.56,714.89"/>
    </edge>

    <tlLogic id="1" type="static" programID="0" offset="0">
        <phase duration="33" state="gGGgrrrgGGgrrrrrGrG"/>
        <phase duration="5"  state="gGGgrrrgGGgrrrrrrrr"/>
        <phase duration="3"  state="yyyyrrryyyyrrrrrrrr"/>
        <phase duration="32" state="rrrrgGgrrrrgGGgGrGr"/>
        <phase duration="5"  state="rrrrgGgrrrrgGGgrrrr"/>
        <phase duration="3"  state="rrrryygrrrryyygrrrr"/>
        <phase duration="6"  state="rrrrrrGrrrrrrrGrrrr"/>
        <phase duration="3"  state="rrrrrryrrrrrrryrrrr"/>
    </tlLogic>
    <tlLogic id="1048" type="static" programID="0" offset="0">
        <phase duration="37" state="rrrgGGgrrrrgGGgGrGr"/>
        <phase duration="5"  state="rrrgGGgrrrrgGGgrrrr"/>
        <phase duration="3"  state="rrryyyyrrrryyyyrrrr"/>
        <phase duration="37" state="gGgrrrrgGGgrrrrrGrG"/>
        <phase duration="5"  state="gGgrrrrgGGgrrrrrrrr"/>
        <phase duration="3"  state="yyyrrrryyyyrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="1103" type="static" programID="0" offset="0">
        <phase duration="12" state="gGGggrrrrrrrrrGGGgrrrrrrrrrrG"/>
        <phase duration="5"  state="gGGggrrrrrrrrrGGGgrrrrrrrrrrr"/>
        <phase duration="3"  state="yyyggrrrrrrrrryyygrrrrrrrrrrr"/>
        <phase duration="6"  state="rrrGGrrrrrrrrrrrrGrrrrrrrrrrr"/>
        <phase duration="3"  state="rrryyrrrrrrrrrrrryrrrrrrrrrrr"/>
        <phase duration="13" state="rrrrrrrrrggGGgrrrrgGGgggrrrGr"/>
        <phase duration="5"  state="rrrrrrrrrggGGgrrrrgGGgggrrrrr"/>
        <phase duration="3"  state="rrrrrrrrrggyygrrrryyygggrrrrr"/>
        <phase duration="6"  state="rrrrrrrrrggrrGrrrrrrrGGgrrrrr"/>
        <phase duration="3"  state="rrrrrrrrryyrryrrrrrrryyyrrrrr"/>
        <phase duration="13" state="rrrrrgGGgrrrrrrrrrrrrrrrGrGrr"/>
        <phase duration="5"  state="rrrrrgGGgrrrrrrrrrrrrrrrrrrrr"/>
        <phase duration="3"  state="rrrrryyyyrrrrrrrrrrrrrrrrrrrr"/>
        <phase duration="5"  state="rrrrrrrrrrrrrrrrrrrrrrrrGGGGG"/>
        <phase duration="5"  state="rrrrrrrrrrrrrrrrrrrrrrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="116" type="static" programID="0" offset="0">
        <phase duration="22" state="gggrrrrrGG"/>
        <phase duration="5"  state="gggrrrrrrr"/>
        <phase duration="3"  state="yyyrrrrrrr"/>
        <phase duration="22" state="rrrrrggGGr"/>
        <phase duration="5"  state="rrrrrggrrr"/>
        <phase duration="3"  state="rrrrryyrrr"/>
        <phase duration="22" state="rrrggrrGrG"/>
        <phase duration="5"  state="rrrggrrrrr"/>
        <phase duration="3"  state="rrryyrrrrr"/>
    </tlLogic>
    <tlLogic id="120" type="static" programID="0" offset="0">
        <phase duration="33" state="rrrgGGgrrrgGGgGrGr"/>
        <phase duration="5"  state="rrrgGGgrrrgGGgrrrr"/>
        <phase duration="3"  state="rrryyyyrrryyyyrrrr"/>
        <phase duration="32" state="gGgrrrrgGgrrrrrGrG"/>
        <phase duration="5"  state="gGgrrrrgGgrrrrrrrr"/>
        <phase duration="3"  state="yygrrrryygrrrrrrrr"/>
        <phase duration="6"  state="rrGrrrrrrGrrrrrrrr"/>
        <phase duration="3"  state="rryrrrrrryrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="1224" type="static" programID="0" offset="0">
        <phase duration="37" state="rrgGGGGgGrr"/>
        <phase duration="5"  state="rrgGGGGgrrr"/>
        <phase duration="3"  state="rryyyyyyrrr"/>
        <phase duration="37" state="ggrrrrrrrGG"/>
        <phase duration="5"  state="ggrrrrrrrrr"/>
        <phase duration="3"  state="yyrrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="152" type="static" programID="0" offset="0">
        <phase duration="33" state="GgrrgGGrGr"/>
        <phase duration="5"  state="GgrrgGGrrr"/>
        <phase duration="3"  state="Ggrryyyrrr"/>
        <phase duration="6"  state="GGrrrrrrrr"/>
        <phase duration="3"  state="yyrrrrrrrr"/>
        <phase duration="32" state="rrggrrrGrG"/>
        <phase duration="5"  state="rrggrrrrrr"/>
        <phase duration="3"  state="rryyrrrrrr"/>
    </tlLogic>
    <tlLogic id="162" type="static" programID="0" offset="0">
        <phase duration="37" state="GgrrrgGGrGr"/>
        <phase duration="5"  state="GgrrrgGGrrr"/>
        <phase duration="3"  state="yyrrryyyrrr"/>
        <phase duration="37" state="rrgggrrrGrG"/>
        <phase duration="5"  state="rrgggrrrrrr"/>
        <phase duration="3"  state="rryyyrrrrrr"/>
    </tlLogic>
    <tlLogic id="2" type="static" programID="0" offset="0">
        <phase duration="37" state="gGGGgrrrrG"/>
        <phase duration="5"  state="gGGGgrrrrr"/>
        <phase duration="3"  state="yyyyyrrrrr"/>
        <phase duration="37" state="rrrrrggGGr"/>
        <phase duration="5"  state="rrrrrggrrr"/>
        <phase duration="3"  state="rrrrryyrrr"/>
    </tlLogic>
    <tlLogic id="27" type="static" programID="0" offset="0">
        <phase duration="28" state="rrrrgGgrrrgGGgGrGr"/>
        <phase duration="5"  state="rrrrgGgrrrgGGgrrrr"/>
        <phase duration="3"  state="rrrryygrrryyygrrrr"/>
        <phase duration="6"  state="rrrrrrGrrrrrrGrrrr"/>
        <phase duration="3"  state="rrrrrryrrrrrryrrrr"/>
        <phase duration="28" state="gGGgrrrgGgrrrrrGrG"/>
        <phase duration="5"  state="gGGgrrrgGgrrrrrrrr"/>
        <phase duration="3"  state="yyygrrryygrrrrrrrr"/>
        <phase duration="6"  state="rrrGrrrrrGrrrrrrrr"/>
        <phase duration="3"  state="rrryrrrrryrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="351" type="static" programID="0" offset="0">
        <phase duration="37" state="GGgrrgGrGr"/>
        <phase duration="5"  state="GGgrrgGrrr"/>
        <phase duration="3"  state="yyyrryyrrr"/>
        <phase duration="37" state="rrrggrrGrG"/>
        <phase duration="5"  state="rrrggrrrrr"/>
        <phase duration="3"  state="rrryyrrrrr"/>
    </tlLogic>
    <tlLogic id="53" type="static" programID="0" offset="0">
        <phase duration="37" state="gGGgrrrgGgrrrrrGrG"/>
        <phase duration="5"  state="gGGgrrrgGgrrrrrrrr"/>
        <phase duration="3"  state="yyyyrrryyyrrrrrrrr"/>
        <phase duration="37" state="rrrrgGgrrrgGGgGrGr"/>
        <phase duration="5"  state="rrrrgGgrrrgGGgrrrr"/>
        <phase duration="3"  state="rrrryyyrrryyyyrrrr"/>
    </tlLogic>
    <tlLogic id="573" type="static" programID="0" offset="0">
        <phase duration="33" state="rrgGGgrrr"/>
        <phase duration="3"  state="rrgyygrrr"/>
        <phase duration="6"  state="rrgrrGrrr"/>
        <phase duration="3"  state="rryrryrrr"/>
        <phase duration="27" state="GgrrrrrGr"/>
        <phase duration="5"  state="Ggrrrrrrr"/>
        <phase duration="3"  state="yyrrrrrrr"/>
        <phase duration="5"  state="rrrrrrGGG"/>
        <phase duration="5"  state="rrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="6" type="static" programID="0" offset="0">
        <phase duration="37" state="gGGGGgrrrrG"/>
        <phase duration="5"  state="gGGGGgrrrrr"/>
        <phase duration="3"  state="yyyyyyrrrrr"/>
        <phase duration="37" state="rrrrrrggGGr"/>
        <phase duration="5"  state="rrrrrrggrrr"/>
        <phase duration="3"  state="rrrrrryyrrr"/>
    </tlLogic>
    <tlLogic id="64" type="static" programID="0" offset="0">
        <phase duration="37" state="rrgGGgGrr"/>
        <phase duration="5"  state="rrgGGgrrr"/>
        <phase duration="3"  state="rryyyyrrr"/>
        <phase duration="37" state="ggrrrrrGG"/>
        <phase duration="5"  state="ggrrrrrrr"/>
        <phase duration="3"  state="yyrrrrrrr"/>
    </tlLogic>
    <tlLogic id="8" type="static" programID="0" offset="0">
        <phase duration="12" state="gGggrrrrrrrrGGGGgrrrrrrrrrG"/>
        <phase duration="5"  state="gGggrrrrrrrrGGGGgrrrrrrrrrr"/>
        <phase duration="3"  state="yyggrrrrrrrryyyygrrrrrrrrrr"/>
        <phase duration="6"  state="rrGGrrrrrrrrrrrrGrrrrrrrrrr"/>
        <phase duration="3"  state="rryyrrrrrrrrrrrryrrrrrrrrrr"/>
        <phase duration="13" state="rrrrrrrrGGGgrrrrrgGGggrrrGr"/>
        <phase duration="5"  state="rrrrrrrrGGGgrrrrrgGGggrrrrr"/>
        <phase duration="3"  state="rrrrrrrryyygrrrrryyyggrrrrr"/>
        <phase duration="6"  state="rrrrrrrrrrrGrrrrrrrrGGrrrrr"/>
        <phase duration="3"  state="rrrrrrrrrrryrrrrrrrryyrrrrr"/>
        <phase duration="13" state="rrrrgGGgrrrrrrrrrrrrrrGrGrr"/>
        <phase duration="5"  state="rrrrgGGgrrrrrrrrrrrrrrrrrrr"/>
        <phase duration="3"  state="rrrryyyyrrrrrrrrrrrrrrrrrrr"/>
        <phase duration="5"  state="rrrrrrrrrrrrrrrrrrrrrrGGGGG"/>
        <phase duration="5"  state="rrrrrrrrrrrrrrrrrrrrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="803" type="static" programID="0" offset="0">
        <phase duration="37" state="rrrgGGgrrrrgGgGrGr"/>
        <phase duration="5"  state="rrrgGGgrrrrgGgrrrr"/>
        <phase duration="3"  state="rrryyyyrrrryyyrrrr"/>
        <phase duration="37" state="gGgrrrrgGGgrrrrGrG"/>
        <phase duration="5"  state="gGgrrrrgGGgrrrrrrr"/>
        <phase duration="3"  state="yyyrrrryyyyrrrrrrr"/>
    </tlLogic>
    <tlLogic id="924" type="static" programID="0" offset="0">
        <phase duration="33" state="gGgrrrgGGgrrrrrGrG"/>
        <phase duration="5"  state="gGgrrrgGGgrrrrrrrr"/>
        <phase duration="3"  state="yyyrrryyyyrrrrrrrr"/>
        <phase duration="32" state="rrrgGgrrrrgGGgGrGr"/>
        <phase duration="5"  state="rrrgGgrrrrgGGgrrrr"/>
        <phase duration="3"  state="rrryygrrrryyygrrrr"/>
        <phase duration="6"  state="rrrrrGrrrrrrrGrrrr"/>
        <phase duration="3"  state="rrrrryrrrrrrryrrrr"/>
    </tlLogic>
    <tlLogic id="963" type="static" programID="0" offset="0">
        <phase duration="28" state="gGgrrrGGgrrrrrrrG"/>
        <phase duration="5"  state="gGgrrrGGgrrrrrrrr"/>
        <phase duration="3"  state="yygrrryygrrrrrrrr"/>
        <phase duration="6"  state="rrGrrrrrGrrrrrrrr"/>
        <phase duration="3"  state="rryrrrrryrrrrrrrr"/>
        <phase duration="27" state="rrrgGGrrrggggGrrr"/>
        <phase duration="5"  state="rrrgGGrrrggggrrrr"/>
        <phase duration="3"  state="rrryyyrrryyyyrrrr"/>
        <phase duration="5"  state="rrrrrrrrrrrrrGGGG"/>
        <phase duration="5"  state="rrrrrrrrrrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="985" type="static" programID="0" offset="0">
        <phase duration="33" state="rrgGGGgGrr"/>
        <phase duration="5"  state="rrgGGGgrrr"/>
        <phase duration="3"  state="rryyyGgrrr"/>
        <phase duration="6"  state="rrrrrGGrrr"/>
        <phase duration="3"  state="rrrrryyrrr"/>
        <phase duration="32" state="ggrrrrrrGG"/>
        <phase duration="5"  state="ggrrrrrrrr"/>
        <phase duration="3"  state="yyrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="987" type="static" programID="0" offset="0">
        <phase duration="33" state="rrrgGgrrrgGgGrGr"/>
        <phase duration="5"  state="rrrgGgrrrgGgrrrr"/>
        <phase duration="3"  state="rrryygrrryygrrrr"/>
        <phase duration="6"  state="rrrrrGrrrrrGrrrr"/>
        <phase duration="3"  state="rrrrryrrrrryrrrr"/>
        <phase duration="32" state="gGgrrrgGgrrrrGrG"/>
        <phase duration="5"  state="gGgrrrgGgrrrrrrr"/>
        <phase duration="3"  state="yyyrrryyyrrrrrrr"/>
    </tlLogic>

    <junction id="1" type="traffic_light" x="470.00" y="328.57" incLanes="-7_0 -7_1 -7_2 -3_0 -3_1 -3_2 -9_0 -9_1 -9_2 -5_0 -5_1 -5_2 :1_w1_0 :1_w2_0 :1_w3_0 :1_w0_0" intLanes=":1_15_0 :1_1_0 :1_1_1 :1_16_0 :1_17_0 :1_5_0 :1_18_0 :1_19_0 :1_8_0 :1_8_1 :1_20_0 :1_21_0 :1_12_0 :1_12_1 :1_22_0 :1_c0_0 :1_c1_0 :1_c2_0 :1_c3_0" shape="475.18,340.76 482.96,325.87 481.89,324.88 481.65,324.22 481.60,323.44 481.75,322.56 482.10,321.56 466.64,315.00 466.00,315.92 465.61,316.15 465.16,316.22 464.65,316.14 464.09,315.90 456.19,330.73 458.59,332.79 459.33,334.15 459.75,335.74 459.87,337.55 459.67,339.59 473.08,341.80 473.46,340.81 473.77,340.55 474.16,340.46 474.63,340.53">
        <request index="0"  response="1001000000000000000" foes="1001000010000100000" cont="1"/>
        <request index="1"  response="0101100100000000000" foes="0101111110001100000" cont="0"/>
        <request index="2"  response="0101100000001000000" foes="0101111110001100000" cont="0"/>
        <request index="3"  response="0011100001101000000" foes="0011111001101100000" cont="1"/>
        <request index="4"  response="0011000001100000000" foes="0011000001100000000" cont="1"/>
        <request index="5"  response="1010000011100001111" foes="1010100011100001111" cont="0"/>
        <request index="6"  response="0110011011100001110" foes="0110011011100001110" cont="1"/>
        <request index="7"  response="0110000000000000000" foes="0110011000000000000" cont="1"/>
        <request index="8"  response="0101000000001010000" foes="0101111000001111000" cont="0"/>
        <request index="9"  response="0101100000001000000" foes="0101111000001111000" cont="0"/>
        <request index="10" response="1100100000001000111" foes="1100111000001100111" cont="1"/>
        <request index="11" response="1100000000000000110" foes="1100000000000000110" cont="1"/>
        <request index="12" response="1010000011110001110" foes="1010000011111001110" cont="0"/>
        <request index="13" response="1010000011110001110" foes="1010000011111001110" cont="0"/>
        <request index="14" response="1001000011100101110" foes="1001000011100101110" cont="1"/>
        <request index="15" response="0000000000000000000" foes="0000100001100011111" cont="0"/>
        <request index="16" response="0000000000000000000" foes="0000011000011111000" cont="0"/>
        <request index="17" response="0000000000000000000" foes="0000000111111000110" cont="0"/>
        <request index="18" response="0000000000000000000" foes="0000111110000100001" cont="0"/>
    </junction>
    <junction id="1001" type="dead_end" x="254.17" y="815.82" incLanes="1002_0 1002_1 1002_2" intLanes="" shape="254.17,815.82 262.54,815.10 254.17,815.82"/>
    <junction id="1004" type="priority_stop" x="808.20" y="143.73" incLanes="-1356_0 -1356_1 -1356_2 1005_0 1005_1 :1004_w1_0" intLanes=":1004_0_0 :1004_1_0 :1004_1_1 :1004_c0_0" shape="812.01,151.30 802.56,137.41 800.10,138.98 799.17,139.42 798.17,139.72 796.94,139.94 795.29,140.17 796.64,150.48 799.98,150.50 802.60,151.21 804.80,152.14 806.89,152.79 809.19,152.67">
        <request index="0" response="0000" foes="1000" cont="0"/>
        <request index="1" response="0000" foes="1000" cont="0"/>
        <request index="2" response="0000" foes="1000" cont="0"/>
        <request index="3" response="0111" foes="0111" cont="0"/>
    </junction>
    <junction id="1022" type="dead_end" x="717.87" y="31.67" incLanes="1023_0 1023_1" intLanes="" shape="717.87,31.67 712.75,30.79 717.87,31.67"/>
    <junction id="1048" type="traffic_light" x="829.16" y="262.67" incLanes="-1502_0 -1502_1 -1466_0 -1466_1 -1466_2 1049_0 1049_1 1049_2 1106_0 1106_1 1106_2 :1048_w1_0 :1048_w2_0 :1048_w3_0 :1048_w0_0" intLanes=":1048_15_0 :1048_1_0 :1048_16_0 :1048_17_0 :1048_4_0 :1048_4_1 :1048_18_0 :1048_19_0 :1048_8_0 :1048_8_1 :1048_20_0 :1048_21_0 :1048_12_0 :1048_12_1 :1048_22_0 :1048_c0_0 :1048_c1_0 :1048_c2_0 :1048_c3_0" shape="833.08,275.80 843.66,267.25 843.16,266.29 843.17,265.87 843.35,265.49 843.69,265.14 844.21,264.84 837.02,249.65 835.17,250.42 833.50,250.89 832.01,251.04 830.71,250.89 829.60,250.43 828.67,249.67 818.62,258.84 819.06,260.00 818.93,260.72 818.57,261.53 817.99,262.43 817.17,263.42 829.64,274.68 830.62,274.14 831.17,274.21 831.76,274.52 832.40,275.04">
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
    <junction id="1062" type="priority_stop" x="870.68" y="125.85" incLanes="-1503_0 -1503_1 -1505_0 -1505_1 1063_0 1063_1 :1062_w1_0 :1062_w2_0 :1062_w0_0" intLanes=":1062_0_0 :1062_1_0 :1062_6_0 :1062_3_0 :1062_7_0 :1062_8_0 :1062_c0_0 :1062_c1_0 :1062_c2_0" shape="870.18,133.27 878.09,126.51 877.25,125.32 877.00,124.75 876.87,124.22 876.84,123.70 876.93,123.21 867.00,120.15 866.38,121.31 865.90,121.83 865.30,122.31 864.58,122.75 863.75,123.15 867.83,132.72 868.70,132.52 869.11,132.56 869.49,132.70 869.85,132.94">
        <request index="0" response="100001000" foes="101001000" cont="0"/>
        <request index="1" response="010111000" foes="011111000" cont="0"/>
        <request index="2" response="001000000" foes="011100000" cont="1"/>
        <request index="3" response="100000000" foes="110100011" cont="0"/>
        <request index="4" response="010000000" foes="110000010" cont="1"/>
        <request index="5" response="001001100" foes="101001110" cont="1"/>
        <request index="6" response="000000011" foes="000100111" cont="0"/>
        <request index="7" response="000001100" foes="000011110" cont="0"/>
        <request index="8" response="000110000" foes="000111001" cont="0"/>
    </junction>
    <junction id="1069" type="dead_end" x="717.79" y="745.85" incLanes="1070_0 1070_1 1070_2" intLanes="" shape="717.79,745.85 724.56,740.88 717.79,745.85"/>
    <junction id="1073" type="priority_stop" x="617.42" y="767.40" incLanes="1074_0 1074_1 1112_0 1112_1 1112_2 :1073_w1_0" intLanes=":1073_0_0 :1073_1_0 :1073_c0_0" shape="626.78,763.16 618.29,757.16 617.63,758.02 617.35,758.29 617.02,758.50 616.60,758.70 616.03,758.93 620.96,771.60 622.84,770.62 623.93,769.52 624.55,768.26 625.02,766.80 625.66,765.11">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="000" foes="100" cont="0"/>
        <request index="2" response="011" foes="011" cont="0"/>
    </junction>
    <junction id="1103" type="traffic_light" x="769.03" y="625.92" incLanes="-1644_0 -1644_1 -1644_2 -1614_0 -1614_1 -1660_0 -1660_1 -1660_2 -1610_0 -1610_1 -1610_2 1104_0 1104_1 1104_2 :1103_w1_0 :1103_w2_0 :1103_w3_0 :1103_w4_0 :1103_w0_0" intLanes=":1103_24_0 :1103_1_0 :1103_1_1 :1103_25_0 :1103_26_0 :1103_27_0 :1103_6_0 :1103_28_0 :1103_29_0 :1103_30_0 :1103_31_0 :1103_11_0 :1103_11_1 :1103_32_0 :1103_33_0 :1103_34_0 :1103_16_0 :1103_35_0 :1103_36_0 :1103_37_0 :1103_37_1 :1103_21_0 :1103_21_1 :1103_38_0 :1103_c0_0 :1103_c1_0 :1103_c2_0 :1103_c3_0 :1103_c4_0" shape="766.95,639.62 778.88,633.09 779.01,632.08 779.67,631.74 780.73,631.51 782.19,631.38 784.05,631.36 784.26,617.76 783.27,617.50 783.02,617.19 782.95,616.76 783.04,616.20 783.31,615.53 768.15,608.29 767.54,609.11 767.20,609.24 766.84,609.19 766.46,608.95 766.06,608.52 752.84,618.88 754.81,621.76 755.33,622.87 755.55,623.77 755.45,624.46 755.04,624.93 764.13,639.06 765.27,638.59 765.76,638.60 766.21,638.77 766.60,639.11">
        <request index="0"  response="10001000000000000000000000000" foes="10001000000000001100001000000" cont="1"/>
        <request index="1"  response="01001100111000000000000000000" foes="01001111111100011100011000000" cont="0"/>
        <request index="2"  response="01001100110000010000010000000" foes="01001111111100011100011000000" cont="0"/>
        <request index="3"  response="00101100100011010000110000000" foes="00101111110011011100111000000" cont="1"/>
        <request index="4"  response="00011100000010000010110000000" foes="00011111000010000010111000000" cont="1"/>
        <request index="5"  response="00011100000010000010000000000" foes="00011100000010000010000000000" cont="1"/>
        <request index="6"  response="10010100000010000010000011111" foes="10010100000010001110000011111" cont="0"/>
        <request index="7"  response="01010011110110011110000011110" foes="01010011110110011110000011110" cont="1"/>
        <request index="8"  response="00110011110001011110000011000" foes="00110011110001011110000011000" cont="1"/>
        <request index="9"  response="00110011000001000000000000000" foes="00110011000001000000000000000" cont="1"/>
        <request index="10" response="00101011000011000000111110000" foes="00101111000011000000111110000" cont="1"/>
        <request index="11" response="10100000000111000000111001111" foes="10100111000111000000111001111" cont="0"/>
        <request index="12" response="10100000000111000000111001111" foes="10100111000111000000111001111" cont="0"/>
        <request index="13" response="01100000110111000000110001110" foes="01100000110111000000110001110" cont="1"/>
        <request index="14" response="01100000010000000000000000000" foes="01100000110000000000000000000" cont="1"/>
        <request index="15" response="01010000110000010011100000000" foes="01010011110000011111100001000" cont="1"/>
        <request index="16" response="01001100110000010010010100000" foes="01001111110000011110011111000" cont="0"/>
        <request index="17" response="11000100110000010000010000110" foes="11000111110000011100010000110" cont="1"/>
        <request index="18" response="11000000000000000000000000110" foes="11000000000000000000000000110" cont="1"/>
        <request index="19" response="10100000000111100000010001110" foes="10100000000111110000110001110" cont="1"/>
        <request index="20" response="10100000000111100000110001110" foes="10100000000111110000110001110" cont="1"/>
        <request index="21" response="10010000000111001100110011110" foes="10010000000111001111110011110" cont="0"/>
        <request index="22" response="10010000000111001100110011110" foes="10010000000111001111110011110" cont="0"/>
        <request index="23" response="10001000000110001110001111110" foes="10001000000110001110001111110" cont="1"/>
        <request index="24" response="00000000000000000000000000000" foes="00000100000010000010000111111" cont="0"/>
        <request index="25" response="00000000000000000000000000000" foes="00000011000001000001111110000" cont="0"/>
        <request index="26" response="00000000000000000000000000000" foes="00000000110000111111100001000" cont="0"/>
        <request index="27" response="00000000000000000000000000000" foes="00000000001111110000010000110" cont="0"/>
        <request index="28" response="00000000000000000000000000000" foes="00000111111100001100001000001" cont="0"/>
    </junction>
    <junction id="1117" type="priority_stop" x="510.27" y="908.26" incLanes="1118_0 1118_1 1221_0 1221_1 :1117_w1_0" intLanes=":1117_0_0 :1117_3_0 :1117_3_1 :1117_c0_0" shape="517.67,901.46 504.61,897.66 504.10,898.63 503.74,898.88 503.31,898.98 502.81,898.93 502.24,898.72 497.80,908.13 502.73,910.01 507.01,910.69 510.65,910.18 513.63,908.47 515.97,905.56">
        <request index="0" response="0000" foes="1000" cont="0"/>
        <request index="1" response="1000" foes="1000" cont="1"/>
        <request index="2" response="1000" foes="1000" cont="1"/>
        <request index="3" response="0001" foes="0111" cont="0"/>
    </junction>
    <junction id="116" type="traffic_light" x="412.93" y="468.47" incLanes="-167_0 -167_1 -167_2 117_0 117_1 -163_0 -163_1 -163_2 :116_w1_0 :116_w2_0 :116_w0_0" intLanes=":116_7_0 :116_8_0 :116_8_1 :116_9_0 :116_10_0 :116_11_0 :116_12_0 :116_c0_0 :116_c1_0 :116_c2_0" shape="419.31,476.46 418.40,462.89 415.98,462.57 414.71,462.04 413.40,461.27 412.05,460.26 410.66,459.00 401.17,468.75 401.68,469.47 401.78,469.85 401.78,470.24 401.67,470.65 401.46,471.07 415.76,479.88 417.07,478.03 417.67,477.37 418.25,476.89 418.79,476.59">
        <request index="0" response="1010000000" foes="1010000000" cont="1"/>
        <request index="1" response="0111110000" foes="0111110000" cont="1"/>
        <request index="2" response="0111110000" foes="0111110000" cont="1"/>
        <request index="3" response="0111000000" foes="0111000000" cont="1"/>
        <request index="4" response="1101000110" foes="1101000110" cont="1"/>
        <request index="5" response="1100000010" foes="1100000110" cont="1"/>
        <request index="6" response="1010011110" foes="1010011110" cont="1"/>
        <request index="7" response="0000000000" foes="0001001111" cont="0"/>
        <request index="8" response="0000000000" foes="0000111110" cont="0"/>
        <request index="9" response="0000000000" foes="0001110001" cont="0"/>
    </junction>
    <junction id="120" type="traffic_light" x="629.59" y="259.90" incLanes="123_0 123_1 123_2 -352_0 -352_1 -352_2 -310_0 -310_1 -310_2 121_0 121_1 121_2 :120_w1_0 :120_w2_0 :120_w3_0 :120_w0_0" intLanes=":120_14_0 :120_15_0 :120_16_0 :120_17_0 :120_4_0 :120_4_1 :120_18_0 :120_19_0 :120_20_0 :120_21_0 :120_22_0 :120_11_0 :120_11_1 :120_23_0 :120_c0_0 :120_c1_0 :120_c2_0 :120_c3_0" shape="624.02,274.80 637.35,272.12 637.64,271.14 638.20,270.91 639.04,270.83 640.15,270.93 641.54,271.19 645.21,254.79 644.25,254.36 644.02,254.05 643.96,253.66 644.07,253.20 644.35,252.68 632.98,245.23 631.62,247.04 630.18,248.47 628.65,249.50 627.04,250.14 625.34,250.39 623.56,250.24 620.51,266.76 621.77,267.82 622.37,268.96 622.95,270.50 623.50,272.45">
        <request index="0"  response="100100000000110000" foes="100100000000110000" cont="1"/>
        <request index="1"  response="010111110001110000" foes="010111111001110000" cont="1"/>
        <request index="2"  response="001111100101110000" foes="001111100101110000" cont="1"/>
        <request index="3"  response="001100000100000000" foes="001110000100000000" cont="1"/>
        <request index="4"  response="101000000100000111" foes="101010001100000111" cont="0"/>
        <request index="5"  response="101000001100000110" foes="101010001100000111" cont="0"/>
        <request index="6"  response="011001111100000110" foes="011001111100000110" cont="1"/>
        <request index="7"  response="011001100000000000" foes="011001100000000000" cont="1"/>
        <request index="8"  response="010111100001111000" foes="010111100001111100" cont="1"/>
        <request index="9"  response="110011100001110010" foes="110011100001110010" cont="1"/>
        <request index="10" response="110000000000000010" foes="110000000001000010" cont="1"/>
        <request index="11" response="101000001110000010" foes="101000001111000110" cont="0"/>
        <request index="12" response="101000001100000110" foes="101000001111000110" cont="0"/>
        <request index="13" response="100100001100111110" foes="100100001100111110" cont="1"/>
        <request index="14" response="000000000000000000" foes="000010000100001111" cont="0"/>
        <request index="15" response="000000000000000000" foes="000001100011111100" cont="0"/>
        <request index="16" response="000000000000000000" foes="000000011111000010" cont="0"/>
        <request index="17" response="000000000000000000" foes="000011111000110001" cont="0"/>
    </junction>
    <junction id="1219" type="dead_end" x="604.45" y="860.58" incLanes="1220_0 1220_1" intLanes="" shape="604.45,860.58 608.20,856.98 604.45,860.58"/>
    <junction id="1224" type="traffic_light" x="376.83" y="989.42" incLanes="-1681_0 -1681_1 -1681_2 1225_0 1225_1 1225_2 -1677_0 -1677_1 -1677_2 :1224_w1_0 :1224_w2_0 :1224_w0_0" intLanes=":1224_8_0 :1224_9_0 :1224_10_0 :1224_3_0 :1224_3_1 :1224_5_0 :1224_5_1 :1224_11_0 :1224_c0_0 :1224_c1_0 :1224_c2_0" shape="380.17,1001.23 387.18,989.58 386.19,988.72 385.87,988.20 385.66,987.62 385.56,986.97 385.58,986.27 368.86,984.64 368.15,987.41 367.54,988.26 366.76,989.05 365.82,989.98 364.70,991.27 377.91,1001.65 378.58,1001.07 378.95,1000.94 379.34,1000.93 379.74,1001.02">
        <request index="0"  response="10100011000" foes="10100011000" cont="1"/>
        <request index="1"  response="01111111000" foes="01111111000" cont="1"/>
        <request index="2"  response="01100000000" foes="01110000000" cont="1"/>
        <request index="3"  response="11000000011" foes="11010000011" cont="0"/>
        <request index="4"  response="11000000010" foes="11010000011" cont="0"/>
        <request index="5"  response="11000000000" foes="11000000010" cont="0"/>
        <request index="6"  response="11000000010" foes="11000000010" cont="0"/>
        <request index="7"  response="10100011110" foes="10100011110" cont="1"/>
        <request index="8"  response="00000000000" foes="00010000111" cont="0"/>
        <request index="9"  response="00000000000" foes="00001111110" cont="0"/>
        <request index="10" response="00000000000" foes="00011111001" cont="0"/>
    </junction>
    <junction id="1230" type="dead_end" x="0.00" y="687.43" incLanes="1231_0 1231_1" intLanes="" shape="-0.00,687.43 -1.14,692.50 -0.00,687.43"/>
    <junction id="1240" type="dead_end" x="152.88" y="822.23" incLanes="1241_0 1241_1" intLanes="" shape="152.88,822.23 157.88,820.81 152.88,822.23"/>
    <junction id="1250" type="dead_end" x="111.53" y="591.31" incLanes="1251_0 1251_1" intLanes="" shape="111.53,591.31 106.35,591.77 111.53,591.31"/>
    <junction id="126" type="priority_stop" x="664.74" y="478.62" incLanes="-273_0 -273_1 127_0 127_1 -281_0 -281_1 :126_w1_0 :126_w2_0 :126_w0_0" intLanes=":126_0_0 :126_0_1 :126_7_0 :126_3_0 :126_4_0 :126_8_0 :126_6_0 :126_c0_0 :126_c1_0 :126_c2_0" shape="677.73,476.57 670.48,465.07 669.52,465.44 669.16,465.37 668.89,465.13 668.70,464.72 668.60,464.14 658.24,465.12 658.32,468.13 657.94,470.71 657.10,472.87 655.81,474.61 654.06,475.93 651.85,476.82 655.50,489.92 660.72,488.20 664.38,486.45 667.19,484.53 669.87,482.33 673.15,479.72">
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
    <junction id="1355" type="dead_end" x="869.56" y="102.01" incLanes="1356_0 1356_1 1356_2" intLanes="" shape="869.56,102.01 864.84,95.06 869.56,102.01"/>
    <junction id="1465" type="priority_stop" x="942.01" y="209.25" incLanes="1503_0 1503_1 1466_0 1466_1 1466_2 :1465_w1_0" intLanes=":1465_0_0 :1465_0_1 :1465_3_0 :1465_c0_0" shape="938.09,196.66 930.18,203.42 930.70,204.36 930.70,204.77 930.53,205.15 930.19,205.49 929.67,205.80 936.86,220.98 941.25,218.24 943.97,214.98 945.01,211.19 944.37,206.87 942.07,202.03">
        <request index="0" response="0000" foes="1000" cont="0"/>
        <request index="1" response="0000" foes="1000" cont="0"/>
        <request index="2" response="1000" foes="1000" cont="1"/>
        <request index="3" response="0011" foes="0111" cont="0"/>
    </junction>
    <junction id="1501" type="dead_end" x="916.50" y="370.75" incLanes="1502_0 1502_1 1502_2" intLanes="" shape="916.50,370.75 923.03,365.47 916.50,370.75"/>
    <junction id="1504" type="dead_end" x="909.47" y="0.00" incLanes="1505_0 1505_1" intLanes="" shape="909.47,0.00 904.50,-1.53 909.47,0.00"/>
    <junction id="152" type="traffic_light" x="765.79" y="332.87" incLanes="-1106_0 -1106_1 -1106_2 679_0 679_1 153_0 153_1 153_2 :152_w1_0 :152_w2_0 :152_w0_0" intLanes=":152_0_0 :152_7_0 :152_8_0 :152_9_0 :152_10_0 :152_5_0 :152_5_1 :152_c0_0 :152_c1_0 :152_c2_0" shape="779.43,330.30 766.96,319.04 764.55,320.97 763.38,321.33 762.24,321.29 761.13,320.85 760.04,320.00 750.55,329.74 751.15,330.63 751.19,331.04 751.05,331.43 750.74,331.79 750.25,332.14 757.04,343.92 762.03,341.31 765.94,339.64 769.20,338.30 772.24,336.70 775.51,334.23">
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
    <junction id="1613" type="dead_end" x="874.48" y="627.57" incLanes="1614_0 1614_1 1614_2" intLanes="" shape="874.48,627.57 874.61,619.17 874.48,627.57"/>
    <junction id="162" type="traffic_light" x="371.27" y="536.07" incLanes="-290_0 -290_1 163_0 163_1 163_2 -288_0 -288_1 -288_2 :162_w1_0 :162_w2_0 :162_w0_0" intLanes=":162_0_0 :162_8_0 :162_9_0 :162_9_1 :162_10_0 :162_11_0 :162_6_0 :162_6_1 :162_c0_0 :162_c1_0 :162_c2_0" shape="369.35,544.21 381.66,538.42 381.56,536.80 381.87,535.68 382.42,534.35 383.20,532.82 384.21,531.08 369.91,522.26 369.15,523.08 368.72,523.25 368.26,523.26 367.77,523.10 367.24,522.79 359.27,533.82 361.84,535.60 363.81,536.94 365.36,538.15 366.67,539.55 367.94,541.46">
        <request index="0"  response="10100010000" foes="10100010000" cont="0"/>
        <request index="1"  response="01111010000" foes="01111010000" cont="1"/>
        <request index="2"  response="01111000000" foes="01111000000" cont="1"/>
        <request index="3"  response="01111000000" foes="01111000000" cont="1"/>
        <request index="4"  response="11011000011" foes="11011000011" cont="1"/>
        <request index="5"  response="11000000000" foes="11000000000" cont="1"/>
        <request index="6"  response="10100011100" foes="10100011110" cont="0"/>
        <request index="7"  response="10100011000" foes="10100011110" cont="0"/>
        <request index="8"  response="00000000000" foes="00011001111" cont="0"/>
        <request index="9"  response="00000000000" foes="00000111110" cont="0"/>
        <request index="10" response="00000000000" foes="00011110001" cont="0"/>
    </junction>
    <junction id="1643" type="dead_end" x="819.76" y="718.64" incLanes="1644_0 1644_1" intLanes="" shape="819.76,718.64 824.32,716.14 819.76,718.64"/>
    <junction id="1659" type="dead_end" x="814.13" y="531.62" incLanes="1660_0 1660_1 1660_2" intLanes="" shape="814.13,531.62 806.55,528.00 814.13,531.62"/>
    <junction id="166" type="priority_stop" x="525.26" y="460.99" incLanes="-291_0 -291_1 167_0 167_1 -305_0 -305_1 :166_w1_0 :166_w2_0 :166_w0_0" intLanes=":166_0_0 :166_6_0 :166_2_0 :166_3_0 :166_7_0 :166_5_0 :166_c0_0 :166_c1_0 :166_c2_0" shape="531.46,455.96 521.22,454.10 520.55,455.23 519.89,455.65 519.02,455.98 517.93,456.21 516.62,456.35 517.52,469.92 518.62,470.07 518.99,470.32 519.25,470.69 519.38,471.18 519.40,471.79 529.78,472.41 529.98,468.89 530.11,466.29 530.25,464.14 530.48,462.00 530.85,459.43">
        <request index="0" response="000000000" foes="101001000" cont="0"/>
        <request index="1" response="010100000" foes="011101000" cont="1"/>
        <request index="2" response="001100000" foes="011100000" cont="0"/>
        <request index="3" response="100100011" foes="110100011" cont="0"/>
        <request index="4" response="010000000" foes="110000000" cont="1"/>
        <request index="5" response="000000000" foes="101001110" cont="0"/>
        <request index="6" response="000100011" foes="000100111" cont="0"/>
        <request index="7" response="000001100" foes="000011110" cont="0"/>
        <request index="8" response="000110001" foes="000111001" cont="0"/>
    </junction>
    <junction id="1671" type="priority_stop" x="146.19" y="439.76" incLanes="1672_0 1672_1 1673_0 1673_1 :1671_w1_0" intLanes=":1671_0_0 :1671_1_0 :1671_c0_0" shape="152.43,446.28 154.42,436.07 145.47,430.77 143.58,434.72 142.91,438.13 143.45,440.99 145.22,443.30 148.21,445.06">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="100" foes="100" cont="0"/>
        <request index="2" response="001" foes="011" cont="0"/>
    </junction>
    <junction id="1676" type="dead_end" x="295.31" y="1093.27" incLanes="1677_0 1677_1 1677_2" intLanes="" shape="295.31,1093.27 301.92,1098.46 295.31,1093.27"/>
    <junction id="1680" type="dead_end" x="454.84" y="1036.34" incLanes="1681_0 1681_1" intLanes="" shape="454.84,1036.34 457.52,1031.88 454.84,1036.34"/>
    <junction id="19" type="priority_stop" x="213.93" y="244.06" incLanes="20_0 20_1 158_0 158_1 :19_w1_0" intLanes=":19_0_0 :19_0_1 :19_2_0 :19_2_1 :19_c0_0" shape="223.01,250.66 225.00,237.21 220.47,236.95 216.59,237.61 213.35,239.20 210.76,241.71 208.83,245.14 207.54,249.50 220.88,252.17 221.27,251.21 221.59,250.91 221.98,250.71 222.46,250.63">
        <request index="0" response="00000" foes="10000" cont="0"/>
        <request index="1" response="00000" foes="10000" cont="0"/>
        <request index="2" response="10000" foes="10000" cont="0"/>
        <request index="3" response="10000" foes="10000" cont="0"/>
        <request index="4" response="00011" foes="01111" cont="0"/>
    </junction>
    <junction id="2" type="traffic_light" x="508.64" y="237.55" incLanes="-121_0 -121_1 -121_2 118_0 118_1 3_0 3_1 3_2 :2_w1_0 :2_w2_0 :2_w0_0" intLanes=":2_7_0 :2_1_0 :2_2_0 :2_2_1 :2_8_0 :2_9_0 :2_10_0 :2_c0_0 :2_c1_0 :2_c2_0" shape="515.71,247.40 518.76,230.88 514.81,230.37 511.82,230.34 509.33,230.50 506.87,230.55 503.97,230.18 500.17,229.10 496.76,238.93 497.68,239.60 497.89,240.10 497.93,240.72 497.79,241.46 497.49,242.31 512.96,248.88 513.61,247.89 514.04,247.59 514.53,247.40 515.08,247.34">
        <request index="0" response="1010000000" foes="1010000000" cont="1"/>
        <request index="1" response="0111100000" foes="0111110000" cont="0"/>
        <request index="2" response="0110000000" foes="0111000000" cont="0"/>
        <request index="3" response="0111000000" foes="0111000000" cont="0"/>
        <request index="4" response="1101000010" foes="1101000010" cont="1"/>
        <request index="5" response="1100000010" foes="1100000010" cont="1"/>
        <request index="6" response="1010011110" foes="1010011110" cont="1"/>
        <request index="7" response="0000000000" foes="0001001111" cont="0"/>
        <request index="8" response="0000000000" foes="0000111110" cont="0"/>
        <request index="9" response="0000000000" foes="0001110001" cont="0"/>
    </junction>
    <junction id="25" type="dead_end" x="333.66" y="174.74" incLanes="26_0 26_1 26_2" intLanes="" shape="333.66,174.74 325.38,176.16 333.66,174.74"/>
    <junction id="27" type="traffic_light" x="318.97" y="376.97" incLanes="-117_0 -117_1 -117_2 28_0 28_1 28_2 -65_0 -65_1 -65_2 -63_0 -63_1 -63_2 :27_w1_0 :27_w2_0 :27_w3_0 :27_w0_0" intLanes=":27_14_0 :27_1_0 :27_1_1 :27_15_0 :27_16_0 :27_5_0 :27_17_0 :27_18_0 :27_8_0 :27_19_0 :27_20_0 :27_11_0 :27_11_1 :27_21_0 :27_c0_0 :27_c1_0 :27_c2_0 :27_c3_0" shape="320.14,389.84 329.63,380.10 328.62,378.06 328.46,376.60 328.54,374.84 328.85,372.78 329.40,370.43 313.16,366.12 312.00,367.13 310.81,367.42 309.21,367.57 307.20,367.57 304.78,367.44 303.48,384.19 304.48,384.47 304.74,384.75 304.83,385.11 304.76,385.57 304.53,386.11 316.51,392.54 317.89,390.42 318.52,389.82 319.10,389.52 319.65,389.53">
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
    <junction id="272" type="dead_end" x="753.39" y="422.70" incLanes="273_0 273_1 273_2" intLanes="" shape="753.39,422.70 748.91,415.60 753.39,422.70"/>
    <junction id="280" type="priority_stop" x="532.46" y="515.51" incLanes="-460_0 -460_1 281_0 281_1 281_2 :280_w1_0" intLanes=":280_0_0 :280_1_0 :280_3_0 :280_c0_0" shape="530.72,525.85 543.48,521.16 539.83,508.06 535.63,509.65 532.51,511.79 530.45,514.48 529.47,517.72 529.56,521.51">
        <request index="0" response="0000" foes="1000" cont="0"/>
        <request index="1" response="1000" foes="1000" cont="0"/>
        <request index="2" response="1000" foes="1000" cont="1"/>
        <request index="3" response="0001" foes="0111" cont="0"/>
    </junction>
    <junction id="289" type="priority_stop" x="412.56" y="623.78" incLanes="-570_0 -570_1 290_0 290_1 290_2 -574_0 -574_1 :289_w1_0 :289_w2_0 :289_w0_0" intLanes=":289_6_0 :289_1_0 :289_2_0 :289_7_0 :289_4_0 :289_5_0 :289_c0_0 :289_c1_0 :289_c2_0" shape="417.15,634.57 423.92,626.67 421.97,624.79 420.79,623.17 420.09,621.62 419.57,619.93 418.93,617.91 417.87,615.34 405.57,621.14 405.77,622.09 405.69,622.57 405.49,623.04 405.16,623.52 404.71,623.99 414.00,633.93 414.86,633.52 415.36,633.55 415.91,633.73 416.51,634.07">
        <request index="0" response="100000000" foes="101000000" cont="1"/>
        <request index="1" response="000000000" foes="011111000" cont="0"/>
        <request index="2" response="000000000" foes="011100000" cont="0"/>
        <request index="3" response="100000010" foes="110100010" cont="1"/>
        <request index="4" response="010000010" foes="110000010" cont="0"/>
        <request index="5" response="001001110" foes="101001110" cont="0"/>
        <request index="6" response="000000111" foes="000100111" cont="0"/>
        <request index="7" response="000001110" foes="000011110" cont="0"/>
        <request index="8" response="000110000" foes="000111001" cont="0"/>
    </junction>
    <junction id="304" type="dead_end" x="519.23" y="561.09" incLanes="305_0 305_1" intLanes="" shape="519.23,561.09 524.42,561.40 519.23,561.09"/>
    <junction id="309" type="priority_stop" x="696.04" y="158.38" incLanes="-1005_0 -1005_1 -1023_0 -1023_1 -1023_2 310_0 310_1 :309_w1_0 :309_w2_0 :309_w0_0" intLanes=":309_0_0 :309_1_0 :309_7_0 :309_3_0 :309_3_1 :309_5_0 :309_8_0 :309_c0_0 :309_c1_0 :309_c2_0" shape="709.01,161.93 707.67,151.62 706.60,151.54 706.26,151.32 706.06,150.97 705.98,150.50 706.02,149.91 692.62,147.60 692.31,149.91 692.19,151.69 692.08,153.15 691.80,154.55 691.16,156.13 690.00,158.11 701.38,165.56 703.07,163.88 704.23,163.21 705.61,162.67 707.21,162.24">
        <request index="0" response="1000011000" foes="1010011000" cont="0"/>
        <request index="1" response="0101111000" foes="0111111000" cont="0"/>
        <request index="2" response="0010000000" foes="0111000000" cont="1"/>
        <request index="3" response="0000000000" foes="1101000011" cont="0"/>
        <request index="4" response="0000000000" foes="1101000011" cont="0"/>
        <request index="5" response="0000000000" foes="1100000010" cont="0"/>
        <request index="6" response="0010011100" foes="1010011110" cont="1"/>
        <request index="7" response="0000000011" foes="0001000111" cont="0"/>
        <request index="8" response="0000111100" foes="0000111110" cont="0"/>
        <request index="9" response="0001111000" foes="0001111001" cont="0"/>
    </junction>
    <junction id="351" type="traffic_light" x="709.26" y="277.75" incLanes="-679_0 -679_1 -679_2 -920_0 -920_1 -920_2 352_0 352_1 352_2 :351_w1_0 :351_w2_0 :351_w0_0" intLanes=":351_0_0 :351_0_1 :351_7_0 :351_8_0 :351_9_0 :351_10_0 :351_6_0 :351_c0_0 :351_c1_0 :351_c2_0" shape="709.46,289.67 718.95,279.94 718.62,278.71 718.75,277.69 719.07,276.41 719.59,274.86 720.30,273.04 704.77,266.62 704.29,267.35 703.97,267.58 703.61,267.71 703.20,267.74 702.73,267.68 699.06,284.07 701.54,284.65 703.38,285.18 704.83,285.81 706.16,286.68 707.62,287.92">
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
    <junction id="4" type="dead_end" x="449.87" y="450.42" incLanes="5_0 5_1" intLanes="" shape="449.87,450.42 455.00,451.27 449.87,450.42"/>
    <junction id="459" type="priority_stop" x="562.30" y="596.73" incLanes="-696_0 -696_1 460_0 460_1 460_2 -682_0 -682_1 :459_w1_0 :459_w2_0 :459_w0_0" intLanes=":459_0_0 :459_1_0 :459_7_0 :459_3_0 :459_3_1 :459_5_0 :459_6_0 :459_c0_0 :459_c1_0 :459_c2_0" shape="569.75,603.35 572.16,589.96 570.08,589.45 569.30,589.12 568.70,588.76 568.27,588.35 568.01,587.90 555.24,592.59 555.89,594.73 556.04,595.61 556.07,596.35 555.98,596.98 555.78,597.47 567.43,604.49 568.07,603.74 568.44,603.50 568.84,603.36 569.28,603.31">
        <request index="0" response="1000011000" foes="1010011000" cont="0"/>
        <request index="1" response="0101111000" foes="0111111000" cont="0"/>
        <request index="2" response="0010000000" foes="0110000000" cont="1"/>
        <request index="3" response="1000000000" foes="1101000011" cont="0"/>
        <request index="4" response="1000000000" foes="1101000011" cont="0"/>
        <request index="5" response="0100000000" foes="1100000010" cont="0"/>
        <request index="6" response="0010011000" foes="1010011010" cont="0"/>
        <request index="7" response="0000000011" foes="0001000111" cont="0"/>
        <request index="8" response="0000011100" foes="0000111110" cont="0"/>
        <request index="9" response="0001100000" foes="0001111001" cont="0"/>
    </junction>
    <junction id="47" type="priority_stop" x="430.65" y="210.46" incLanes="-118_0 -118_1 48_0 48_1 :47_w1_0" intLanes=":47_0_0 :47_1_0 :47_c0_0" shape="431.36,216.21 434.77,206.39 431.61,205.77 430.08,205.83 428.57,206.14 427.10,206.70 425.66,207.52">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="100" foes="100" cont="0"/>
        <request index="2" response="001" foes="011" cont="0"/>
    </junction>
    <junction id="53" type="traffic_light" x="656.92" y="395.64" incLanes="-127_0 -127_1 -153_0 -153_1 -123_0 -123_1 54_0 54_1 54_2 :53_w1_0 :53_w2_0 :53_w3_0 :53_w0_0" intLanes=":53_14_0 :53_1_0 :53_1_1 :53_15_0 :53_16_0 :53_17_0 :53_18_0 :53_19_0 :53_8_0 :53_20_0 :53_21_0 :53_22_0 :53_22_1 :53_23_0 :53_c0_0 :53_c1_0 :53_c2_0 :53_c3_0" shape="652.59,405.15 662.95,404.17 663.32,400.62 664.05,399.03 665.15,397.56 666.62,396.22 668.45,395.00 661.66,383.21 660.59,383.25 660.12,382.80 659.70,382.03 659.32,380.95 658.98,379.55 645.65,382.23 645.66,383.27 645.46,383.58 645.14,383.76 644.69,383.80 644.11,383.70 639.95,399.98 643.76,401.00 646.89,401.96 649.34,402.86 651.11,403.69 652.19,404.45">
        <request index="0"  response="100100000000000000" foes="100100000000000000" cont="1"/>
        <request index="1"  response="010111110000100000" foes="010111111001100000" cont="0"/>
        <request index="2"  response="010111100001100000" foes="010111111001100000" cont="0"/>
        <request index="3"  response="001111000101100000" foes="001111100101100000" cont="1"/>
        <request index="4"  response="001100000100000000" foes="001110000100000000" cont="1"/>
        <request index="5"  response="101000001100001110" foes="101010001100001110" cont="1"/>
        <request index="6"  response="011001101100001110" foes="011001101100001110" cont="1"/>
        <request index="7"  response="011000100000000000" foes="011001100000000000" cont="1"/>
        <request index="8"  response="010111100001110000" foes="010111100001111000" cont="0"/>
        <request index="9"  response="110011100001100110" foes="110011100001100110" cont="1"/>
        <request index="10" response="110000000000000110" foes="110000000000000110" cont="1"/>
        <request index="11" response="101000001110001110" foes="101000001111001110" cont="1"/>
        <request index="12" response="101000001110001110" foes="101000001111001110" cont="1"/>
        <request index="13" response="100100001100111110" foes="100100001100111110" cont="1"/>
        <request index="14" response="000000000000000000" foes="000010000100011111" cont="0"/>
        <request index="15" response="000000000000000000" foes="000001100011111000" cont="0"/>
        <request index="16" response="000000000000000000" foes="000000011111000110" cont="0"/>
        <request index="17" response="000000000000000000" foes="000011111000100001" cont="0"/>
    </junction>
    <junction id="569" type="priority_stop" x="500.55" y="699.23" incLanes="682_0 682_1 682_2 570_0 570_1 -804_0 -804_1 :569_w1_0 :569_w2_0 :569_w0_0" intLanes=":569_0_0 :569_0_1 :569_7_0 :569_3_0 :569_4_0 :569_8_0 :569_6_0 :569_c0_0 :569_c1_0 :569_c2_0" shape="511.95,696.59 500.30,689.57 499.56,690.37 499.15,690.53 498.71,690.51 498.24,690.33 497.75,689.98 490.98,697.87 492.18,699.20 492.48,699.82 492.57,700.41 492.46,700.97 492.15,701.51 502.85,709.90 504.97,707.19 506.50,705.17 507.71,703.46 508.85,701.70 510.18,699.53">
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
    <junction id="573" type="traffic_light" x="345.67" y="686.26" incLanes="-805_0 -805_1 574_0 574_1 574_2 -809_0 -809_1 -809_2 :573_w1_0 :573_w2_0 :573_w0_0" intLanes=":573_0_0 :573_6_0 :573_7_0 :573_3_0 :573_8_0 :573_5_0 :573_c0_0 :573_c1_0 :573_c2_0" shape="352.33,697.21 358.26,688.67 357.51,687.88 357.39,687.47 357.45,687.05 357.68,686.61 358.08,686.16 348.80,676.23 346.58,677.76 345.62,677.99 344.57,678.03 343.31,677.98 341.70,677.98 342.11,691.57 344.56,691.70 346.29,692.22 347.61,693.08 348.85,694.23 350.31,695.63">
        <request index="0" response="101001000" foes="101001000" cont="0"/>
        <request index="1" response="011111000" foes="011111000" cont="1"/>
        <request index="2" response="011100000" foes="011100000" cont="1"/>
        <request index="3" response="110000010" foes="110100011" cont="0"/>
        <request index="4" response="110000010" foes="110000010" cont="1"/>
        <request index="5" response="101001010" foes="101001110" cont="0"/>
        <request index="6" response="000000000" foes="000100111" cont="0"/>
        <request index="7" response="000000000" foes="000011110" cont="0"/>
        <request index="8" response="000000000" foes="000111001" cont="0"/>
    </junction>
    <junction id="6" type="traffic_light" x="542.38" y="366.39" incLanes="-54_0 -54_1 -54_2 7_0 7_1 7_2 291_0 291_1 :6_w1_0 :6_w2_0 :6_w0_0" intLanes=":6_8_0 :6_1_0 :6_1_1 :6_3_0 :6_3_1 :6_9_0 :6_10_0 :6_11_0 :6_c0_0 :6_c1_0 :6_c2_0" shape="547.87,376.46 552.03,360.18 549.82,359.64 548.18,359.25 546.84,358.88 545.54,358.41 544.01,357.73 541.99,356.71 534.21,371.60 535.13,372.51 535.38,373.18 535.50,374.00 535.49,374.97 535.34,376.08 545.58,377.93 545.99,376.90 546.33,376.58 546.75,376.41 547.27,376.36">
        <request index="0"  response="10100000000" foes="10100100000" cont="1"/>
        <request index="1"  response="01111000000" foes="01111100000" cont="0"/>
        <request index="2"  response="01110000000" foes="01111100000" cont="0"/>
        <request index="3"  response="01100000000" foes="01110000000" cont="0"/>
        <request index="4"  response="01110000000" foes="01110000000" cont="0"/>
        <request index="5"  response="11010000111" foes="11010000111" cont="1"/>
        <request index="6"  response="11000000110" foes="11000000110" cont="1"/>
        <request index="7"  response="10100111110" foes="10100111110" cont="1"/>
        <request index="8"  response="00000000000" foes="00010011111" cont="0"/>
        <request index="9"  response="00000000000" foes="00001111110" cont="0"/>
        <request index="10" response="00000000000" foes="00011100001" cont="0"/>
    </junction>
    <junction id="62" type="priority_stop" x="272.05" y="464.35" incLanes="288_0 288_1 63_0 63_1 -1672_0 -1672_1 :62_w1_0 :62_w2_0 :62_w0_0" intLanes=":62_0_0 :62_6_0 :62_2_0 :62_3_0 :62_7_0 :62_5_0 :62_c0_0 :62_c1_0 :62_c2_0" shape="273.56,471.86 281.53,460.84 280.93,460.20 280.79,459.85 280.76,459.47 280.84,459.06 281.02,458.64 269.04,452.20 267.18,455.32 266.39,456.38 265.68,457.11 265.06,457.51 264.52,457.58 262.53,467.79 265.02,468.24 266.89,468.58 268.42,468.95 269.86,469.52 271.49,470.44">
        <request index="0" response="000000000" foes="101001000" cont="0"/>
        <request index="1" response="010100000" foes="011101000" cont="1"/>
        <request index="2" response="001000000" foes="011000000" cont="0"/>
        <request index="3" response="100100011" foes="110100011" cont="0"/>
        <request index="4" response="010000000" foes="110000000" cont="1"/>
        <request index="5" response="000000000" foes="101001010" cont="0"/>
        <request index="6" response="000100011" foes="000100111" cont="0"/>
        <request index="7" response="000001100" foes="000011110" cont="0"/>
        <request index="8" response="000110001" foes="000111001" cont="0"/>
    </junction>
    <junction id="64" type="traffic_light" x="189.37" y="366.89" incLanes="65_0 65_1 65_2 -158_0 -158_1 -158_2 -1673_0 -1673_1 :64_w1_0 :64_w2_0 :64_w0_0" intLanes=":64_6_0 :64_7_0 :64_8_0 :64_3_0 :64_4_0 :64_9_0 :64_c0_0 :64_c1_0 :64_c2_0" shape="200.16,376.15 201.46,359.40 200.39,359.10 200.06,358.80 199.86,358.40 199.79,357.89 199.86,357.29 186.52,354.62 185.77,358.46 185.17,361.31 184.54,363.63 183.66,365.86 182.35,368.44 180.41,371.81 189.36,377.11 191.01,376.24 192.57,376.01 194.61,375.92 197.14,375.97">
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
    <junction id="695" type="priority_stop" x="640.45" y="610.75" incLanes="-925_0 -925_1 -955_0 -955_1 696_0 696_1 696_2 :695_w1_0 :695_w2_0 :695_w0_0" intLanes=":695_0_0 :695_1_0 :695_2_0 :695_3_0 :695_7_0 :695_5_0 :695_5_1 :695_c0_0 :695_c1_0 :695_c2_0" shape="637.44,616.75 649.85,611.20 648.96,608.89 648.72,607.95 648.62,607.15 648.64,606.50 648.81,605.98 636.75,599.68 636.09,600.60 635.72,600.90 635.30,601.09 634.86,601.16 634.38,601.13 631.98,614.51 634.74,615.15 635.77,615.51 636.56,615.89 637.12,616.31">
        <request index="0" response="1000000000" foes="1010001000" cont="0"/>
        <request index="1" response="0101100000" foes="0111101000" cont="0"/>
        <request index="2" response="0011100000" foes="0111100000" cont="0"/>
        <request index="3" response="1001100011" foes="1101100011" cont="0"/>
        <request index="4" response="0100000000" foes="1100000000" cont="1"/>
        <request index="5" response="0010000000" foes="1010001110" cont="0"/>
        <request index="6" response="0010000000" foes="1010001110" cont="0"/>
        <request index="7" response="0000000011" foes="0001100111" cont="0"/>
        <request index="8" response="0000001100" foes="0000011110" cont="0"/>
        <request index="9" response="0001110000" foes="0001111001" cont="0"/>
    </junction>
    <junction id="8" type="traffic_light" x="348.96" y="264.05" incLanes="9_0 9_1 9_2 -48_0 -48_1 -26_0 -26_1 -20_0 -20_1 -20_2 -28_0 -28_1 -28_2 :8_w1_0 :8_w2_0 :8_w3_0 :8_w4_0 :8_w0_0" intLanes=":8_22_0 :8_1_0 :8_23_0 :8_24_0 :8_25_0 :8_5_0 :8_26_0 :8_27_0 :8_28_0 :8_29_0 :8_10_0 :8_30_0 :8_31_0 :8_32_0 :8_14_0 :8_14_1 :8_33_0 :8_34_0 :8_18_0 :8_18_1 :8_35_0 :8_36_0 :8_c0_0 :8_c1_0 :8_c2_0 :8_c3_0 :8_c4_0" shape="356.12,277.39 364.03,262.56 363.20,261.90 363.07,261.56 363.14,261.21 363.41,260.85 363.87,260.49 358.16,251.79 355.05,253.15 353.86,253.07 352.92,252.48 352.23,251.38 351.79,249.78 338.39,252.07 338.35,253.13 338.14,253.48 337.81,253.69 337.34,253.78 336.74,253.75 334.75,267.20 337.07,268.26 337.72,269.25 338.02,270.55 337.99,272.16 337.61,274.07 353.85,278.38 354.33,277.41 354.67,277.17 355.09,277.08 355.57,277.15">
        <request index="0"  response="100010000000000000000000000" foes="100010000000000000000100000" cont="1"/>
        <request index="1"  response="010011100100000100001000000" foes="010011111110000110001100000" cont="0"/>
        <request index="2"  response="001011100001110100011000000" foes="001011111001110110011100000" cont="1"/>
        <request index="3"  response="000111100001110001111000000" foes="000111100001110001111100000" cont="1"/>
        <request index="4"  response="000110000001100001000000000" foes="000110000001100001000000000" cont="1"/>
        <request index="5"  response="100101000001100001000001111" foes="100101000001100001000001111" cont="0"/>
        <request index="6"  response="010100111111100111000001110" foes="010100111111100111000001110" cont="1"/>
        <request index="7"  response="001100111000010111000001100" foes="001100111000010111000001100" cont="1"/>
        <request index="8"  response="001100000000010000000001000" foes="001100100000010000000001000" cont="1"/>
        <request index="9"  response="001010000001110000011111000" foes="001010100001110000011111000" cont="1"/>
        <request index="10" response="101000000011110000011000110" foes="101001100011110000011000110" cont="0"/>
        <request index="11" response="011000011111110000011000110" foes="011000011111110000011000110" cont="1"/>
        <request index="12" response="011000000000000000000000000" foes="011000011000000000000000000" cont="1"/>
        <request index="13" response="010100100000000101110000000" foes="010100111000000111110001100" cont="1"/>
        <request index="14" response="010010100000000101001010000" foes="010011111000000111001111100" cont="0"/>
        <request index="15" response="010011100000000100001000000" foes="010011111000000111001111100" cont="0"/>
        <request index="16" response="110001100000000100001000010" foes="110001111000000110001000010" cont="1"/>
        <request index="17" response="110000000000000000001000010" foes="110000000000000100001000010" cont="1"/>
        <request index="18" response="101000000011111000001000110" foes="101000000011111100011000110" cont="0"/>
        <request index="19" response="101000000011111000011000110" foes="101000000011111100011000110" cont="0"/>
        <request index="20" response="100100000011110011111001110" foes="100100000011110011111001110" cont="1"/>
        <request index="21" response="100010000011100010000101110" foes="100010000011100010000101110" cont="1"/>
        <request index="22" response="000000000000000000000000000" foes="000001000001100001000011111" cont="0"/>
        <request index="23" response="000000000000000000000000000" foes="000000100000010000111111000" cont="0"/>
        <request index="24" response="000000000000000000000000000" foes="000000011000001111110000100" cont="0"/>
        <request index="25" response="000000000000000000000000000" foes="000000000111111100001000010" cont="0"/>
        <request index="26" response="000000000000000000000000000" foes="000001111110000010000100001" cont="0"/>
    </junction>
    <junction id="803" type="traffic_light" x="452.54" y="760.45" incLanes="-964_0 -964_1 804_0 804_1 804_2 805_0 805_1 -986_0 -986_1 :803_w1_0 :803_w2_0 :803_w3_0 :803_w0_0" intLanes=":803_14_0 :803_1_0 :803_15_0 :803_16_0 :803_4_0 :803_4_1 :803_17_0 :803_18_0 :803_8_0 :803_8_1 :803_19_0 :803_20_0 :803_12_0 :803_21_0 :803_c0_0 :803_c1_0 :803_c2_0 :803_c3_0" shape="462.91,770.17 467.94,757.54 467.04,756.95 466.85,756.59 466.83,756.18 466.99,755.73 467.31,755.22 456.61,746.83 454.99,748.80 453.55,750.33 452.30,751.42 451.22,752.08 450.33,752.31 449.62,752.09 443.69,760.64 444.48,761.45 444.64,761.91 444.65,762.39 444.51,762.89 444.21,763.43 455.44,771.10 457.20,769.63 458.35,769.34 459.69,769.33 461.21,769.60">
        <request index="0"  response="100100000000110000" foes="100100000000110000" cont="1"/>
        <request index="1"  response="010111100001110000" foes="010111110001110000" cont="0"/>
        <request index="2"  response="001111001111110000" foes="001111001111110000" cont="1"/>
        <request index="3"  response="001100000000000000" foes="001100001100000000" cont="1"/>
        <request index="4"  response="101000000000000101" foes="101010011100000111" cont="0"/>
        <request index="5"  response="101000010000000100" foes="101010011100000111" cont="0"/>
        <request index="6"  response="011001110000000100" foes="011001111100000110" cont="1"/>
        <request index="7"  response="011001000000000000" foes="011001000000000100" cont="1"/>
        <request index="8"  response="010111000001111000" foes="010111000001111100" cont="0"/>
        <request index="9"  response="010111000001111000" foes="010111000001111100" cont="0"/>
        <request index="10" response="110011000001110010" foes="110011000001110010" cont="1"/>
        <request index="11" response="110000000000000000" foes="110000000001000010" cont="1"/>
        <request index="12" response="101000010010000100" foes="101000011111000110" cont="0"/>
        <request index="13" response="100100010000110100" foes="100100011100110110" cont="1"/>
        <request index="14" response="000000000000000000" foes="000010001100001111" cont="0"/>
        <request index="15" response="000000000000000000" foes="000001000011111100" cont="0"/>
        <request index="16" response="000000000000000000" foes="000000111111000010" cont="0"/>
        <request index="17" response="000000000000000000" foes="000011110000110001" cont="0"/>
    </junction>
    <junction id="808" type="priority_stop" x="243.28" y="689.37" incLanes="-1002_0 -1002_1 -1002_2 809_0 809_1 -988_0 -988_1 :808_w1_0 :808_w2_0 :808_w0_0" intLanes=":808_9_0 :808_1_0 :808_1_1 :808_3_0 :808_4_0 :808_4_1 :808_6_0 :808_6_1 :808_8_0 :808_c0_0 :808_c1_0 :808_c2_0" shape="235.90,701.55 252.64,700.11 253.53,696.85 254.90,695.67 256.89,694.81 259.49,694.24 262.71,693.98 262.30,680.39 255.51,680.79 250.55,681.50 246.50,682.47 242.48,683.67 237.59,685.08 230.95,686.67 233.77,699.97 234.88,699.96 235.28,700.16 235.59,700.49 235.79,700.95">
        <request index="0"  response="100000000000" foes="101000110000" cont="1"/>
        <request index="1"  response="010000000000" foes="011111110000" cont="0"/>
        <request index="2"  response="010000000000" foes="011111110000" cont="0"/>
        <request index="3"  response="001000000000" foes="011000000000" cont="0"/>
        <request index="4"  response="000000000111" foes="110100000111" cont="0"/>
        <request index="5"  response="000000000111" foes="110100000111" cont="0"/>
        <request index="6"  response="000000000110" foes="110000000110" cont="0"/>
        <request index="7"  response="000000000110" foes="110000000110" cont="0"/>
        <request index="8"  response="001000110110" foes="101000110110" cont="0"/>
        <request index="9"  response="000000000111" foes="000100001111" cont="0"/>
        <request index="10" response="000011111000" foes="000011111110" cont="0"/>
        <request index="11" response="000111110000" foes="000111110001" cont="0"/>
    </junction>
    <junction id="919" type="priority_stop" x="750.92" y="176.95" incLanes="-1049_0 -1049_1 -1063_0 -1063_1 920_0 920_1 920_2 :919_w1_0 :919_w2_0 :919_w0_0" intLanes=":919_0_0 :919_1_0 :919_6_0 :919_7_0 :919_4_0 :919_8_0 :919_c0_0 :919_c1_0 :919_c2_0" shape="756.33,190.59 766.38,181.42 764.60,179.17 764.17,178.30 764.03,177.61 764.20,177.09 764.66,176.74 760.58,167.18 754.86,169.47 750.38,171.25 746.82,173.07 743.88,175.52 741.27,179.16 738.69,184.55 754.22,190.96 754.79,190.10 755.13,189.95 755.50,189.98 755.90,190.19">
        <request index="0" response="100000000" foes="101000000" cont="0"/>
        <request index="1" response="010111000" foes="011111000" cont="0"/>
        <request index="2" response="001000000" foes="011000000" cont="1"/>
        <request index="3" response="000000000" foes="110100010" cont="1"/>
        <request index="4" response="000000000" foes="110000010" cont="0"/>
        <request index="5" response="001001000" foes="101001010" cont="1"/>
        <request index="6" response="000000011" foes="000100111" cont="0"/>
        <request index="7" response="000011100" foes="000011110" cont="0"/>
        <request index="8" response="000111000" foes="000111001" cont="0"/>
    </junction>
    <junction id="924" type="traffic_light" x="674.43" y="686.75" incLanes="-1070_0 -1070_1 -1104_0 -1104_1 -1104_2 925_0 925_1 925_2 -1074_0 -1074_1 :924_w1_0 :924_w2_0 :924_w3_0 :924_w0_0" intLanes=":924_14_0 :924_1_0 :924_15_0 :924_16_0 :924_4_0 :924_17_0 :924_18_0 :924_7_0 :924_7_1 :924_19_0 :924_20_0 :924_11_0 :924_11_1 :924_21_0 :924_c0_0 :924_c1_0 :924_c2_0 :924_c3_0" shape="676.70,698.64 687.67,690.60 687.28,689.53 687.38,689.00 687.68,688.48 688.18,687.96 688.88,687.45 679.79,673.32 678.77,673.71 678.33,673.67 677.93,673.47 677.59,673.10 677.29,672.57 664.88,678.12 665.88,680.72 666.47,683.16 666.67,685.43 666.47,687.54 665.87,689.49 664.86,691.28 673.35,697.28 674.24,696.71 674.77,696.80 675.36,697.16 676.00,697.77">
        <request index="0"  response="100100000000000000" foes="100100001000010000" cont="1"/>
        <request index="1"  response="010110010000100000" foes="010111111000110000" cont="0"/>
        <request index="2"  response="001110000110100000" foes="001111100110110000" cont="1"/>
        <request index="3"  response="001100000110000000" foes="001100000110000000" cont="1"/>
        <request index="4"  response="101000001110000111" foes="101010001110000111" cont="0"/>
        <request index="5"  response="011001111110000110" foes="011001111110000110" cont="1"/>
        <request index="6"  response="011000000000000000" foes="011001100000000000" cont="1"/>
        <request index="7"  response="010100000000101000" foes="010111100000111100" cont="0"/>
        <request index="8"  response="010110000000100000" foes="010111100000111100" cont="0"/>
        <request index="9"  response="110010000000100011" foes="110011100000110011" cont="1"/>
        <request index="10" response="110000000000000010" foes="110000000000100010" cont="1"/>
        <request index="11" response="101000001111000110" foes="101000001111100110" cont="0"/>
        <request index="12" response="101000001111000110" foes="101000001111100110" cont="0"/>
        <request index="13" response="100100001110010110" foes="100100001110010110" cont="1"/>
        <request index="14" response="000000000000000000" foes="000010000110001111" cont="0"/>
        <request index="15" response="000000000000000000" foes="000001100001111100" cont="0"/>
        <request index="16" response="000000000000000000" foes="000000011111100010" cont="0"/>
        <request index="17" response="000000000000000000" foes="000011111000010001" cont="0"/>
    </junction>
    <junction id="954" type="priority_stop" x="687.10" y="521.45" incLanes="1610_0 1610_1 1610_2 955_0 955_1 955_2 :954_w1_0" intLanes=":954_0_0 :954_1_0 :954_1_1 :954_c0_0" shape="687.59,535.68 700.81,525.32 695.84,520.08 691.04,517.22 686.38,516.74 681.89,518.64 677.55,522.92 673.37,529.59 685.43,535.88 686.08,535.07 686.43,534.95 686.80,535.01 687.18,535.25">
        <request index="0" response="0000" foes="1000" cont="0"/>
        <request index="1" response="1000" foes="1000" cont="0"/>
        <request index="2" response="1000" foes="1000" cont="0"/>
        <request index="3" response="0001" foes="0111" cont="0"/>
    </junction>
    <junction id="963" type="traffic_light" x="542.87" y="796.40" incLanes="-1220_0 -1220_1 -1220_2 -1112_0 -1112_1 964_0 964_1 964_2 -1118_0 -1118_1 -1118_2 :963_w1_0 :963_w2_0 :963_w3_0 :963_w0_0" intLanes=":963_13_0 :963_1_0 :963_14_0 :963_15_0 :963_16_0 :963_5_0 :963_17_0 :963_7_0 :963_18_0 :963_19_0 :963_20_0 :963_20_1 :963_21_0 :963_c0_0 :963_c1_0 :963_c2_0 :963_c3_0" shape="545.70,811.48 555.51,802.06 553.78,799.96 553.36,799.15 553.23,798.50 553.41,798.02 553.88,797.70 548.95,785.02 546.46,785.94 544.52,786.48 542.84,786.65 541.16,786.44 539.22,785.86 536.74,784.92 531.71,797.56 532.42,799.06 532.39,800.57 532.09,802.59 531.52,805.12 530.70,808.15 543.75,811.96 544.22,811.05 544.52,810.88 544.87,810.89 545.26,811.09">
        <request index="0"  response="10010000000010000" foes="10010000100010000" cont="1"/>
        <request index="1"  response="01011111000010000" foes="01011111100110000" cont="0"/>
        <request index="2"  response="00111100010010000" foes="00111110010110000" cont="1"/>
        <request index="3"  response="00110000010000000" foes="00111000010000000" cont="1"/>
        <request index="4"  response="10100000110000111" foes="10101000110000111" cont="1"/>
        <request index="5"  response="01100000110000110" foes="01100111110000110" cont="0"/>
        <request index="6"  response="01100010000000000" foes="01100110000000000" cont="1"/>
        <request index="7"  response="01011110000011000" foes="01011110000111100" cont="0"/>
        <request index="8"  response="11001110000010011" foes="11001110000110011" cont="1"/>
        <request index="9"  response="11000000000100010" foes="11000000000100010" cont="1"/>
        <request index="10" response="10100000111100110" foes="10100000111100110" cont="1"/>
        <request index="11" response="10100000111100110" foes="10100000111100110" cont="1"/>
        <request index="12" response="10010000110011110" foes="10010000110011110" cont="1"/>
        <request index="13" response="00000000000000000" foes="00001000010001111" cont="0"/>
        <request index="14" response="00000000000000000" foes="00000110001111100" cont="0"/>
        <request index="15" response="00000000000000000" foes="00000001111100010" cont="0"/>
        <request index="16" response="00000000000000000" foes="00001111100010001" cont="0"/>
    </junction>
    <junction id="985" type="traffic_light" x="390.25" y="851.63" incLanes="-1221_0 -1221_1 986_0 986_1 986_2 -1225_0 -1225_1 -1225_2 :985_w1_0 :985_w2_0 :985_w0_0" intLanes=":985_7_0 :985_8_0 :985_9_0 :985_3_0 :985_3_1 :985_5_0 :985_10_0 :985_c0_0 :985_c1_0 :985_c2_0" shape="399.59,861.79 404.03,852.38 402.42,851.38 401.97,850.87 401.76,850.34 401.78,849.81 402.04,849.26 390.81,841.59 387.99,845.45 385.70,848.31 383.91,850.74 382.54,853.33 381.54,856.66 380.87,861.30 397.59,862.92 397.90,861.91 398.19,861.65 398.57,861.53 399.03,861.58">
        <request index="0" response="1010011000" foes="1010011000" cont="1"/>
        <request index="1" response="0111111000" foes="0111111000" cont="1"/>
        <request index="2" response="0110000000" foes="0111000000" cont="1"/>
        <request index="3" response="1100000011" foes="1101000011" cont="0"/>
        <request index="4" response="1100000010" foes="1101000011" cont="0"/>
        <request index="5" response="1100000010" foes="1100000010" cont="0"/>
        <request index="6" response="1010011110" foes="1010011110" cont="1"/>
        <request index="7" response="0000000000" foes="0001000111" cont="0"/>
        <request index="8" response="0000000000" foes="0000111110" cont="0"/>
        <request index="9" response="0000000000" foes="0001111001" cont="0"/>
    </junction>
    <junction id="987" type="traffic_light" x="122.53" y="714.95" incLanes="-1241_0 -1241_1 988_0 988_1 988_2 -1251_0 -1251_1 -1231_0 -1231_1 -1231_2 :987_w1_0 :987_w2_0 :987_w3_0 :987_w0_0" intLanes=":987_12_0 :987_1_0 :987_13_0 :987_14_0 :987_4_0 :987_15_0 :987_16_0 :987_7_0 :987_17_0 :987_18_0 :987_10_0 :987_19_0 :987_c0_0 :987_c1_0 :987_c2_0 :987_c3_0" shape="120.46,726.73 130.46,723.90 130.39,722.78 130.57,722.34 130.89,721.99 131.36,721.72 131.96,721.54 129.15,708.23 127.99,707.73 127.53,706.90 127.15,705.67 126.84,704.06 126.60,702.06 116.24,702.98 116.13,704.03 115.89,704.36 115.53,704.55 115.06,704.61 114.47,704.53 111.49,717.80 113.65,718.48 115.54,719.48 117.17,720.80 118.53,722.45 119.63,724.43">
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

    <junction id=":1_15_0" type="internal" x="471.34" y="337.46" incLanes=":1_0_0" intLanes=":1_5_0 :1_10_0 :1_c0_0 :1_c3_0"/>
    <junction id=":1_16_0" type="internal" x="474.41" y="331.86" incLanes=":1_3_0 -9_1 -9_2" intLanes=":1_5_0 :1_6_0 :1_7_0 :1_8_0 :1_8_1 :1_12_0 :1_12_1 :1_14_0 :1_c0_0 :1_c1_0"/>
    <junction id=":1_17_0" type="internal" x="478.38" y="326.00" incLanes=":1_4_0" intLanes=":1_8_0 :1_8_1 :1_14_0 :1_c0_0 :1_c1_0"/>
    <junction id=":1_18_0" type="internal" x="473.43" y="322.89" incLanes=":1_6_0 -5_1 -5_2" intLanes=":1_1_0 :1_1_1 :1_3_0 :1_8_0 :1_8_1 :1_10_0 :1_11_0 :1_12_0 :1_12_1 :1_c1_0 :1_c2_0"/>
    <junction id=":1_19_0" type="internal" x="467.21" y="319.59" incLanes=":1_7_0" intLanes=":1_3_0 :1_12_0 :1_12_1 :1_c1_0 :1_c2_0"/>
    <junction id=":1_20_0" type="internal" x="464.82" y="324.78" incLanes=":1_10_0 -7_1 -7_2" intLanes=":1_0_0 :1_1_0 :1_1_1 :1_5_0 :1_6_0 :1_12_0 :1_12_1 :1_14_0 :1_c2_0 :1_c3_0"/>
    <junction id=":1_21_0" type="internal" x="461.04" y="330.12" incLanes=":1_11_0" intLanes=":1_1_0 :1_1_1 :1_6_0 :1_c2_0 :1_c3_0"/>
    <junction id=":1_22_0" type="internal" x="468.97" y="333.63" incLanes=":1_14_0 -3_1" intLanes=":1_1_0 :1_1_1 :1_3_0 :1_4_0 :1_5_0 :1_8_0 :1_8_1 :1_10_0 :1_c0_0 :1_c3_0"/>
    <junction id=":1048_15_0" type="internal" x="830.81" y="270.35" incLanes=":1048_0_0" intLanes=":1048_4_0 :1048_4_1 :1048_10_0 :1048_c0_0 :1048_c3_0"/>
    <junction id=":1048_16_0" type="internal" x="833.72" y="269.90" incLanes=":1048_2_0 1049_1 1049_2" intLanes=":1048_4_0 :1048_4_1 :1048_6_0 :1048_7_0 :1048_8_0 :1048_8_1 :1048_12_0 :1048_12_1 :1048_14_0 :1048_c0_0 :1048_c1_0"/>
    <junction id=":1048_17_0" type="internal" x="839.30" y="265.63" incLanes=":1048_3_0" intLanes=":1048_8_0 :1048_8_1 :1048_14_0 :1048_c0_0 :1048_c1_0"/>
    <junction id=":1048_18_0" type="internal" x="835.22" y="260.78" incLanes=":1048_6_0 1106_1 1106_2" intLanes=":1048_1_0 :1048_2_0 :1048_8_0 :1048_8_1 :1048_10_0 :1048_11_0 :1048_12_0 :1048_12_1 :1048_c1_0 :1048_c2_0"/>
    <junction id=":1048_19_0" type="internal" x="834.79" y="254.28" incLanes=":1048_7_0" intLanes=":1048_2_0 :1048_12_0 :1048_12_1 :1048_c1_0 :1048_c2_0"/>
    <junction id=":1048_20_0" type="internal" x="826.71" y="258.85" incLanes=":1048_10_0 -1502_1" intLanes=":1048_0_0 :1048_1_0 :1048_4_0 :1048_4_1 :1048_6_0 :1048_12_0 :1048_12_1 :1048_14_0 :1048_c2_0 :1048_c3_0"/>
    <junction id=":1048_21_0" type="internal" x="822.68" y="260.55" incLanes=":1048_11_0" intLanes=":1048_1_0 :1048_6_0 :1048_c2_0 :1048_c3_0"/>
    <junction id=":1048_22_0" type="internal" x="825.64" y="265.44" incLanes=":1048_14_0 -1466_1 -1466_2" intLanes=":1048_1_0 :1048_2_0 :1048_3_0 :1048_4_0 :1048_4_1 :1048_8_0 :1048_8_1 :1048_10_0 :1048_c0_0 :1048_c3_0"/>
    <junction id=":1062_6_0" type="internal" x="873.41" y="125.25" incLanes=":1062_2_0" intLanes=":1062_5_0 :1062_c0_0 :1062_c1_0"/>
    <junction id=":1062_7_0" type="internal" x="868.07" y="124.67" incLanes=":1062_4_0" intLanes=":1062_1_0 :1062_c1_0 :1062_c2_0"/>
    <junction id=":1062_8_0" type="internal" x="868.04" y="125.66" incLanes=":1062_5_0 -1505_1" intLanes=":1062_1_0 :1062_2_0 :1062_3_0 :1062_c0_0 :1062_c2_0"/>
    <junction id=":1103_24_0" type="internal" x="766.19" y="634.87" incLanes=":1103_0_0" intLanes=":1103_6_0 :1103_11_0 :1103_11_1 :1103_17_0 :1103_c0_0 :1103_c4_0"/>
    <junction id=":1103_25_0" type="internal" x="770.83" y="630.36" incLanes=":1103_3_0 -1610_1" intLanes=":1103_6_0 :1103_7_0 :1103_8_0 :1103_11_0 :1103_11_1 :1103_13_0 :1103_14_0 :1103_15_0 :1103_16_0 :1103_19_0 :1103_19_1 :1103_21_0 :1103_21_1 :1103_23_0 :1103_c0_0 :1103_c2_0"/>
    <junction id=":1103_26_0" type="internal" x="771.19" y="631.24" incLanes=":1103_4_0 -1610_1" intLanes=":1103_6_0 :1103_7_0 :1103_8_0 :1103_9_0 :1103_10_0 :1103_15_0 :1103_16_0 :1103_21_0 :1103_21_1 :1103_23_0 :1103_c0_0 :1103_c1_0"/>
    <junction id=":1103_27_0" type="internal" x="775.33" y="630.47" incLanes=":1103_5_0" intLanes=":1103_10_0 :1103_16_0 :1103_23_0 :1103_c0_0 :1103_c1_0"/>
    <junction id=":1103_28_0" type="internal" x="760.97" y="617.59" incLanes=":1103_7_0" intLanes=":1103_1_0 :1103_1_1 :1103_3_0 :1103_4_0 :1103_10_0 :1103_11_0 :1103_11_1 :1103_13_0 :1103_16_0 :1103_17_0 :1103_18_0 :1103_19_0 :1103_19_1 :1103_21_0 :1103_21_1 :1103_c1_0 :1103_c3_0"/>
    <junction id=":1103_29_0" type="internal" x="773.05" y="615.06" incLanes=":1103_8_0" intLanes=":1103_3_0 :1103_4_0 :1103_10_0 :1103_11_0 :1103_11_1 :1103_13_0 :1103_14_0 :1103_15_0 :1103_19_0 :1103_19_1 :1103_21_0 :1103_21_1 :1103_c1_0 :1103_c2_0"/>
    <junction id=":1103_30_0" type="internal" x="780.22" y="620.15" incLanes=":1103_9_0" intLanes=":1103_4_0 :1103_15_0 :1103_21_0 :1103_21_1 :1103_c1_0 :1103_c2_0"/>
    <junction id=":1103_31_0" type="internal" x="774.94" y="630.68" incLanes=":1103_10_0" intLanes=":1103_4_0 :1103_5_0 :1103_6_0 :1103_7_0 :1103_8_0 :1103_15_0 :1103_16_0 :1103_21_0 :1103_21_1 :1103_23_0 :1103_c0_0 :1103_c2_0"/>
    <junction id=":1103_32_0" type="internal" x="774.39" y="616.83" incLanes=":1103_13_0 1104_1 1104_2" intLanes=":1103_1_0 :1103_1_1 :1103_3_0 :1103_7_0 :1103_8_0 :1103_15_0 :1103_16_0 :1103_17_0 :1103_18_0 :1103_19_0 :1103_19_1 :1103_c2_0 :1103_c3_0"/>
    <junction id=":1103_33_0" type="internal" x="768.75" y="613.00" incLanes=":1103_14_0" intLanes=":1103_3_0 :1103_8_0 :1103_19_0 :1103_19_1 :1103_c2_0 :1103_c3_0"/>
    <junction id=":1103_34_0" type="internal" x="780.21" y="620.87" incLanes=":1103_15_0" intLanes=":1103_3_0 :1103_4_0 :1103_8_0 :1103_9_0 :1103_10_0 :1103_11_0 :1103_11_1 :1103_13_0 :1103_19_0 :1103_19_1 :1103_21_0 :1103_21_1 :1103_c1_0 :1103_c3_0"/>
    <junction id=":1103_35_0" type="internal" x="764.09" y="618.14" incLanes=":1103_17_0 -1644_1 -1644_2" intLanes=":1103_0_0 :1103_1_0 :1103_1_1 :1103_6_0 :1103_7_0 :1103_11_0 :1103_11_1 :1103_13_0 :1103_19_0 :1103_19_1 :1103_21_0 :1103_21_1 :1103_23_0 :1103_c3_0 :1103_c4_0"/>
    <junction id=":1103_36_0" type="internal" x="757.88" y="620.01" incLanes=":1103_18_0" intLanes=":1103_1_0 :1103_1_1 :1103_7_0 :1103_13_0 :1103_c3_0 :1103_c4_0"/>
    <junction id=":1103_37_0" type="internal" x="769.70" y="613.46" incLanes=":1103_19_0" intLanes=":1103_1_0 :1103_1_1 :1103_3_0 :1103_7_0 :1103_8_0 :1103_13_0 :1103_14_0 :1103_15_0 :1103_16_0 :1103_17_0 :1103_c2_0 :1103_c4_0"/>
    <junction id=":1103_37_1" type="internal" x="772.58" y="614.84" incLanes=":1103_19_1" intLanes=":1103_1_0 :1103_1_1 :1103_3_0 :1103_7_0 :1103_8_0 :1103_13_0 :1103_14_0 :1103_15_0 :1103_16_0 :1103_17_0 :1103_c2_0 :1103_c4_0"/>
    <junction id=":1103_38_0" type="internal" x="762.30" y="629.00" incLanes=":1103_23_0 -1660_1 -1660_2" intLanes=":1103_1_0 :1103_1_1 :1103_3_0 :1103_4_0 :1103_5_0 :1103_6_0 :1103_10_0 :1103_11_0 :1103_11_1 :1103_16_0 :1103_17_0 :1103_c0_0 :1103_c4_0"/>
    <junction id=":1117_3_0" type="internal" x="505.74" y="902.15" incLanes=":1117_1_0" intLanes=":1117_c0_0"/>
    <junction id=":1117_3_1" type="internal" x="508.40" y="902.93" incLanes=":1117_1_1" intLanes=":1117_c0_0"/>
    <junction id=":116_7_0" type="internal" x="415.22" y="474.85" incLanes=":116_0_0" intLanes=":116_c0_0 :116_c2_0"/>
    <junction id=":116_8_0" type="internal" x="406.76" y="468.74" incLanes=":116_1_0" intLanes=":116_4_0 :116_5_0 :116_6_0 :116_c0_0 :116_c1_0"/>
    <junction id=":116_8_1" type="internal" x="408.99" y="466.46" incLanes=":116_1_1" intLanes=":116_4_0 :116_5_0 :116_6_0 :116_c0_0 :116_c1_0"/>
    <junction id=":116_9_0" type="internal" x="414.59" y="465.81" incLanes=":116_3_0" intLanes=":116_6_0 :116_c0_0 :116_c1_0"/>
    <junction id=":116_10_0" type="internal" x="411.61" y="472.63" incLanes=":116_4_0" intLanes=":116_1_0 :116_1_1 :116_6_0 :116_c1_0 :116_c2_0"/>
    <junction id=":116_11_0" type="internal" x="405.41" y="470.13" incLanes=":116_5_0" intLanes=":116_1_0 :116_1_1 :116_c1_0 :116_c2_0"/>
    <junction id=":116_12_0" type="internal" x="414.70" y="467.55" incLanes=":116_6_0" intLanes=":116_1_0 :116_1_1 :116_3_0 :116_4_0 :116_c0_0 :116_c2_0"/>
    <junction id=":120_14_0" type="internal" x="624.71" y="266.06" incLanes=":120_0_0" intLanes=":120_4_0 :120_4_1 :120_9_0 :120_c0_0 :120_c3_0"/>
    <junction id=":120_15_0" type="internal" x="633.71" y="250.49" incLanes=":120_1_0" intLanes=":120_4_0 :120_4_1 :120_6_0 :120_9_0 :120_10_0 :120_11_0 :120_11_1 :120_13_0 :120_c0_0 :120_c2_0"/>
    <junction id=":120_16_0" type="internal" x="630.80" y="265.86" incLanes=":120_2_0 -310_1" intLanes=":120_4_0 :120_4_1 :120_6_0 :120_7_0 :120_8_0 :120_11_0 :120_11_1 :120_13_0 :120_c0_0 :120_c1_0"/>
    <junction id=":120_17_0" type="internal" x="634.65" y="268.58" incLanes=":120_3_0" intLanes=":120_8_0 :120_13_0 :120_c0_0 :120_c1_0"/>
    <junction id=":120_18_0" type="internal" x="638.67" y="262.91" incLanes=":120_6_0 121_1 121_2" intLanes=":120_1_0 :120_2_0 :120_8_0 :120_9_0 :120_10_0 :120_11_0 :120_11_1 :120_c1_0 :120_c2_0"/>
    <junction id=":120_19_0" type="internal" x="640.77" y="256.32" incLanes=":120_7_0" intLanes=":120_2_0 :120_11_0 :120_11_1 :120_c1_0 :120_c2_0"/>
    <junction id=":120_20_0" type="internal" x="633.47" y="268.82" incLanes=":120_8_0" intLanes=":120_2_0 :120_3_0 :120_4_0 :120_4_1 :120_6_0 :120_11_0 :120_11_1 :120_13_0 :120_c0_0 :120_c2_0"/>
    <junction id=":120_21_0" type="internal" x="633.58" y="255.21" incLanes=":120_9_0 123_1" intLanes=":120_0_0 :120_1_0 :120_4_0 :120_4_1 :120_6_0 :120_11_0 :120_11_1 :120_13_0 :120_c2_0 :120_c3_0"/>
    <junction id=":120_22_0" type="internal" x="633.45" y="250.32" incLanes=":120_10_0" intLanes=":120_1_0 :120_6_0 :120_c2_0 :120_c3_0"/>
    <junction id=":120_23_0" type="internal" x="626.11" y="258.45" incLanes=":120_13_0 -352_1 -352_2" intLanes=":120_1_0 :120_2_0 :120_3_0 :120_4_0 :120_4_1 :120_8_0 :120_9_0 :120_c0_0 :120_c3_0"/>
    <junction id=":1224_8_0" type="internal" x="378.81" y="997.27" incLanes=":1224_0_0" intLanes=":1224_3_0 :1224_3_1 :1224_c0_0 :1224_c2_0"/>
    <junction id=":1224_9_0" type="internal" x="376.89" y="989.44" incLanes=":1224_1_0" intLanes=":1224_3_0 :1224_3_1 :1224_5_0 :1224_5_1 :1224_7_0 :1224_c0_0 :1224_c1_0"/>
    <junction id=":1224_10_0" type="internal" x="382.52" y="989.56" incLanes=":1224_2_0" intLanes=":1224_7_0 :1224_c0_0 :1224_c1_0"/>
    <junction id=":1224_11_0" type="internal" x="373.67" y="992.12" incLanes=":1224_7_0 1225_1 1225_2" intLanes=":1224_1_0 :1224_2_0 :1224_3_0 :1224_3_1 :1224_c0_0 :1224_c2_0"/>
    <junction id=":126_7_0" type="internal" x="671.08" y="475.57" incLanes=":126_2_0 -281_1" intLanes=":126_4_0 :126_5_0 :126_6_0 :126_c0_0 :126_c1_0"/>
    <junction id=":126_8_0" type="internal" x="661.75" y="468.81" incLanes=":126_5_0" intLanes=":126_2_0 :126_c1_0 :126_c2_0"/>
    <junction id=":1465_3_0" type="internal" x="934.60" y="204.91" incLanes=":1465_2_0" intLanes=":1465_c0_0"/>
    <junction id=":152_7_0" type="internal" x="770.64" y="328.71" incLanes=":152_1_0 153_1 153_2" intLanes=":152_3_0 :152_5_0 :152_5_1 :152_c0_0 :152_c1_0"/>
    <junction id=":152_8_0" type="internal" x="766.55" y="324.10" incLanes=":152_2_0" intLanes=":152_5_0 :152_5_1 :152_c0_0 :152_c1_0"/>
    <junction id=":152_9_0" type="internal" x="758.42" y="338.30" incLanes=":152_3_0" intLanes=":152_0_0 :152_1_0 :152_5_0 :152_5_1 :152_c1_0 :152_c2_0"/>
    <junction id=":152_10_0" type="internal" x="755.08" y="330.82" incLanes=":152_4_0" intLanes=":152_c1_0 :152_c2_0"/>
    <junction id=":162_8_0" type="internal" x="371.72" y="539.47" incLanes=":162_1_0 -288_1 -288_2" intLanes=":162_4_0 :162_6_0 :162_6_1 :162_c0_0 :162_c1_0"/>
    <junction id=":162_9_0" type="internal" x="378.23" y="535.61" incLanes=":162_2_0" intLanes=":162_6_0 :162_6_1 :162_c0_0 :162_c1_0"/>
    <junction id=":162_9_1" type="internal" x="374.88" y="537.18" incLanes=":162_2_1" intLanes=":162_6_0 :162_6_1 :162_c0_0 :162_c1_0"/>
    <junction id=":162_10_0" type="internal" x="364.96" y="532.77" incLanes=":162_4_0" intLanes=":162_0_0 :162_1_0 :162_6_0 :162_6_1 :162_c1_0 :162_c2_0"/>
    <junction id=":162_11_0" type="internal" x="369.79" y="526.89" incLanes=":162_5_0" intLanes=":162_c1_0 :162_c2_0"/>
    <junction id=":166_6_0" type="internal" x="526.75" y="458.50" incLanes=":166_1_0 -305_1" intLanes=":166_3_0 :166_5_0 :166_c0_0 :166_c1_0"/>
    <junction id=":166_7_0" type="internal" x="521.36" y="467.33" incLanes=":166_4_0" intLanes=":166_c1_0 :166_c2_0"/>
    <junction id=":2_7_0" type="internal" x="512.38" y="244.29" incLanes=":2_0_0" intLanes=":2_c0_0 :2_c2_0"/>
    <junction id=":2_8_0" type="internal" x="503.89" y="234.90" incLanes=":2_4_0 -121_2" intLanes=":2_1_0 :2_6_0 :2_c1_0 :2_c2_0"/>
    <junction id=":2_9_0" type="internal" x="501.23" y="238.26" incLanes=":2_5_0" intLanes=":2_1_0 :2_c1_0 :2_c2_0"/>
    <junction id=":2_10_0" type="internal" x="513.49" y="237.37" incLanes=":2_6_0" intLanes=":2_1_0 :2_2_0 :2_2_1 :2_4_0 :2_c0_0 :2_c2_0"/>
    <junction id=":27_14_0" type="internal" x="315.59" y="387.50" incLanes=":27_0_0" intLanes=":27_5_0 :27_9_0 :27_c0_0 :27_c3_0"/>
    <junction id=":27_15_0" type="internal" x="321.53" y="380.77" incLanes=":27_3_0 -65_1" intLanes=":27_5_0 :27_6_0 :27_7_0 :27_8_0 :27_11_0 :27_11_1 :27_13_0 :27_c0_0 :27_c1_0"/>
    <junction id=":27_16_0" type="internal" x="325.26" y="378.85" incLanes=":27_4_0" intLanes=":27_8_0 :27_13_0 :27_c0_0 :27_c1_0"/>
    <junction id=":27_17_0" type="internal" x="321.09" y="372.12" incLanes=":27_6_0 -63_1 -63_2" intLanes=":27_1_0 :27_1_1 :27_3_0 :27_8_0 :27_9_0 :27_10_0 :27_11_0 :27_11_1 :27_c1_0 :27_c2_0"/>
    <junction id=":27_18_0" type="internal" x="313.27" y="370.29" incLanes=":27_7_0" intLanes=":27_3_0 :27_11_0 :27_11_1 :27_c1_0 :27_c2_0"/>
    <junction id=":27_19_0" type="internal" x="308.93" y="375.24" incLanes=":27_9_0 -117_1 -117_2" intLanes=":27_0_0 :27_1_0 :27_1_1 :27_5_0 :27_6_0 :27_11_0 :27_11_1 :27_13_0 :27_c2_0 :27_c3_0"/>
    <junction id=":27_20_0" type="internal" x="307.66" y="381.99" incLanes=":27_10_0" intLanes=":27_1_0 :27_1_1 :27_6_0 :27_c2_0 :27_c3_0"/>
    <junction id=":27_21_0" type="internal" x="316.60" y="381.76" incLanes=":27_13_0 28_1" intLanes=":27_1_0 :27_1_1 :27_3_0 :27_4_0 :27_5_0 :27_8_0 :27_9_0 :27_c0_0 :27_c3_0"/>
    <junction id=":280_3_0" type="internal" x="536.63" y="519.41" incLanes=":280_1_1" intLanes=":280_c0_0"/>
    <junction id=":289_6_0" type="internal" x="415.72" y="629.92" incLanes=":289_0_0" intLanes=":289_c0_0 :289_c2_0"/>
    <junction id=":289_7_0" type="internal" x="412.61" y="621.34" incLanes=":289_3_0 -570_1" intLanes=":289_1_0 :289_5_0 :289_c1_0 :289_c2_0"/>
    <junction id=":309_7_0" type="internal" x="704.01" y="154.53" incLanes=":309_2_0" intLanes=":309_6_0 :309_c0_0 :309_c1_0"/>
    <junction id=":309_8_0" type="internal" x="694.67" y="158.64" incLanes=":309_6_0 -1023_1 -1023_2" intLanes=":309_1_0 :309_2_0 :309_3_0 :309_3_1 :309_c0_0 :309_c2_0"/>
    <junction id=":351_7_0" type="internal" x="711.44" y="281.33" incLanes=":351_2_0 352_2" intLanes=":351_4_0 :351_6_0 :351_c0_0 :351_c1_0"/>
    <junction id=":351_8_0" type="internal" x="715.23" y="278.02" incLanes=":351_3_0" intLanes=":351_6_0 :351_c0_0 :351_c1_0"/>
    <junction id=":351_9_0" type="internal" x="704.57" y="277.78" incLanes=":351_4_0" intLanes=":351_0_0 :351_0_1 :351_2_0 :351_6_0 :351_c1_0 :351_c2_0"/>
    <junction id=":351_10_0" type="internal" x="705.05" y="271.07" incLanes=":351_5_0" intLanes=":351_c1_0 :351_c2_0"/>
    <junction id=":459_7_0" type="internal" x="567.68" y="592.25" incLanes=":459_2_0" intLanes=":459_c0_0 :459_c1_0"/>
    <junction id=":53_14_0" type="internal" x="644.68" y="397.63" incLanes=":53_0_0" intLanes=":53_5_0 :53_9_0 :53_c0_0 :53_c3_0"/>
    <junction id=":53_15_0" type="internal" x="656.37" y="400.18" incLanes=":53_3_0 -123_1" intLanes=":53_5_0 :53_6_0 :53_7_0 :53_8_0 :53_11_0 :53_11_1 :53_13_0 :53_c0_0 :53_c1_0"/>
    <junction id=":53_16_0" type="internal" x="659.63" y="400.47" incLanes=":53_4_0" intLanes=":53_8_0 :53_13_0 :53_c0_0 :53_c1_0"/>
    <junction id=":53_17_0" type="internal" x="645.54" y="394.27" incLanes=":53_5_0" intLanes=":53_0_0 :53_1_0 :53_1_1 :53_3_0 :53_8_0 :53_9_0 :53_13_0 :53_c1_0 :53_c3_0"/>
    <junction id=":53_18_0" type="internal" x="661.87" y="393.48" incLanes=":53_6_0 54_1 54_2" intLanes=":53_1_0 :53_1_1 :53_3_0 :53_8_0 :53_9_0 :53_10_0 :53_11_0 :53_11_1 :53_c1_0 :53_c2_0"/>
    <junction id=":53_19_0" type="internal" x="659.09" y="386.77" incLanes=":53_7_0" intLanes=":53_3_0 :53_11_0 :53_11_1 :53_c1_0 :53_c2_0"/>
    <junction id=":53_20_0" type="internal" x="655.78" y="385.46" incLanes=":53_9_0 -127_1" intLanes=":53_0_0 :53_1_0 :53_1_1 :53_5_0 :53_6_0 :53_11_0 :53_11_1 :53_13_0 :53_c2_0 :53_c3_0"/>
    <junction id=":53_21_0" type="internal" x="648.95" y="385.65" incLanes=":53_10_0" intLanes=":53_1_0 :53_1_1 :53_6_0 :53_c2_0 :53_c3_0"/>
    <junction id=":53_22_0" type="internal" x="659.83" y="388.06" incLanes=":53_11_0" intLanes=":53_1_0 :53_1_1 :53_3_0 :53_6_0 :53_7_0 :53_8_0 :53_9_0 :53_c1_0 :53_c3_0"/>
    <junction id=":53_22_1" type="internal" x="661.44" y="390.85" incLanes=":53_11_1" intLanes=":53_1_0 :53_1_1 :53_3_0 :53_6_0 :53_7_0 :53_8_0 :53_9_0 :53_c1_0 :53_c3_0"/>
    <junction id=":53_23_0" type="internal" x="648.65" y="392.42" incLanes=":53_13_0 -153_1" intLanes=":53_1_0 :53_1_1 :53_3_0 :53_4_0 :53_5_0 :53_8_0 :53_9_0 :53_c0_0 :53_c3_0"/>
    <junction id=":569_7_0" type="internal" x="503.38" y="696.43" incLanes=":569_2_0 -804_1" intLanes=":569_4_0 :569_5_0 :569_6_0 :569_c0_0 :569_c1_0"/>
    <junction id=":569_8_0" type="internal" x="495.80" y="698.40" incLanes=":569_5_0" intLanes=":569_2_0 :569_c1_0 :569_c2_0"/>
    <junction id=":573_6_0" type="internal" x="348.82" y="682.11" incLanes=":573_1_0" intLanes=":573_3_0 :573_4_0 :573_5_0 :573_c0_0 :573_c1_0"/>
    <junction id=":573_7_0" type="internal" x="353.63" y="688.33" incLanes=":573_2_0" intLanes=":573_5_0 :573_c0_0 :573_c1_0"/>
    <junction id=":573_8_0" type="internal" x="347.87" y="681.09" incLanes=":573_4_0" intLanes=":573_1_0 :573_c1_0 :573_c2_0"/>
    <junction id=":6_8_0" type="internal" x="544.00" y="373.59" incLanes=":6_0_0" intLanes=":6_5_0 :6_c0_0 :6_c2_0"/>
    <junction id=":6_9_0" type="internal" x="540.90" y="364.56" incLanes=":6_5_0 -54_1 -54_2" intLanes=":6_0_0 :6_1_0 :6_1_1 :6_7_0 :6_c1_0 :6_c2_0"/>
    <junction id=":6_10_0" type="internal" x="538.69" y="371.56" incLanes=":6_6_0" intLanes=":6_1_0 :6_1_1 :6_c1_0 :6_c2_0"/>
    <junction id=":6_11_0" type="internal" x="546.28" y="366.52" incLanes=":6_7_0" intLanes=":6_1_0 :6_1_1 :6_3_0 :6_3_1 :6_5_0 :6_c0_0 :6_c2_0"/>
    <junction id=":62_6_0" type="internal" x="273.64" y="466.71" incLanes=":62_1_0 -1672_1" intLanes=":62_3_0 :62_5_0 :62_c0_0 :62_c1_0"/>
    <junction id=":62_7_0" type="internal" x="270.07" y="457.36" incLanes=":62_4_0" intLanes=":62_c1_0 :62_c2_0"/>
    <junction id=":64_6_0" type="internal" x="190.24" y="372.99" incLanes=":64_0_0" intLanes=":64_3_0 :64_c0_0 :64_c2_0"/>
    <junction id=":64_7_0" type="internal" x="189.83" y="359.36" incLanes=":64_1_0" intLanes=":64_3_0 :64_4_0 :64_5_0 :64_c0_0 :64_c1_0"/>
    <junction id=":64_8_0" type="internal" x="197.29" y="361.42" incLanes=":64_2_0" intLanes=":64_c0_0 :64_c1_0"/>
    <junction id=":64_9_0" type="internal" x="186.15" y="370.41" incLanes=":64_5_0 -158_2" intLanes=":64_1_0 :64_3_0 :64_c0_0 :64_c2_0"/>
    <junction id=":695_7_0" type="internal" x="636.99" y="604.32" incLanes=":695_4_0" intLanes=":695_c1_0 :695_c2_0"/>
    <junction id=":8_22_0" type="internal" x="352.58" y="273.91" incLanes=":8_0_0" intLanes=":8_5_0 :8_10_0 :8_16_0 :8_c0_0 :8_c4_0"/>
    <junction id=":8_23_0" type="internal" x="354.60" y="268.16" incLanes=":8_2_0 -20_1 -20_2" intLanes=":8_5_0 :8_6_0 :8_7_0 :8_10_0 :8_11_0 :8_12_0 :8_13_0 :8_14_0 :8_14_1 :8_18_0 :8_18_1 :8_20_0 :8_21_0 :8_c0_0 :8_c2_0"/>
    <junction id=":8_24_0" type="internal" x="355.83" y="268.78" incLanes=":8_3_0 -20_1 -20_2" intLanes=":8_5_0 :8_6_0 :8_7_0 :8_8_0 :8_9_0 :8_13_0 :8_14_0 :8_14_1 :8_20_0 :8_21_0 :8_c0_0 :8_c1_0"/>
    <junction id=":8_25_0" type="internal" x="359.24" y="263.03" incLanes=":8_4_0" intLanes=":8_9_0 :8_14_0 :8_14_1 :8_21_0 :8_c0_0 :8_c1_0"/>
    <junction id=":8_26_0" type="internal" x="339.29" y="263.88" incLanes=":8_6_0" intLanes=":8_1_0 :8_2_0 :8_3_0 :8_9_0 :8_10_0 :8_11_0 :8_14_0 :8_14_1 :8_16_0 :8_17_0 :8_18_0 :8_18_1 :8_20_0 :8_c1_0 :8_c3_0"/>
    <junction id=":8_27_0" type="internal" x="346.34" y="254.77" incLanes=":8_7_0" intLanes=":8_2_0 :8_3_0 :8_9_0 :8_10_0 :8_11_0 :8_12_0 :8_13_0 :8_18_0 :8_18_1 :8_20_0 :8_c1_0 :8_c2_0"/>
    <junction id=":8_28_0" type="internal" x="356.51" y="256.57" incLanes=":8_8_0" intLanes=":8_3_0 :8_13_0 :8_20_0 :8_c1_0 :8_c2_0"/>
    <junction id=":8_29_0" type="internal" x="358.93" y="263.63" incLanes=":8_9_0" intLanes=":8_3_0 :8_4_0 :8_5_0 :8_6_0 :8_7_0 :8_13_0 :8_14_0 :8_14_1 :8_20_0 :8_21_0 :8_c0_0 :8_c2_0"/>
    <junction id=":8_30_0" type="internal" x="348.40" y="255.75" incLanes=":8_11_0 -28_1 -28_2" intLanes=":8_1_0 :8_2_0 :8_6_0 :8_7_0 :8_13_0 :8_14_0 :8_14_1 :8_16_0 :8_17_0 :8_18_0 :8_18_1 :8_c2_0 :8_c3_0"/>
    <junction id=":8_31_0" type="internal" x="341.45" y="255.60" incLanes=":8_12_0" intLanes=":8_2_0 :8_7_0 :8_18_0 :8_18_1 :8_c2_0 :8_c3_0"/>
    <junction id=":8_32_0" type="internal" x="356.59" y="256.68" incLanes=":8_13_0" intLanes=":8_2_0 :8_3_0 :8_7_0 :8_8_0 :8_9_0 :8_10_0 :8_11_0 :8_18_0 :8_18_1 :8_20_0 :8_c1_0 :8_c3_0"/>
    <junction id=":8_33_0" type="internal" x="342.97" y="262.98" incLanes=":8_16_0 9_1" intLanes=":8_0_0 :8_1_0 :8_5_0 :8_6_0 :8_10_0 :8_11_0 :8_18_0 :8_18_1 :8_20_0 :8_21_0 :8_c3_0 :8_c4_0"/>
    <junction id=":8_34_0" type="internal" x="339.11" y="265.12" incLanes=":8_17_0" intLanes=":8_1_0 :8_6_0 :8_11_0 :8_c3_0 :8_c4_0"/>
    <junction id=":8_35_0" type="internal" x="346.21" y="269.98" incLanes=":8_20_0 -26_1" intLanes=":8_1_0 :8_2_0 :8_3_0 :8_6_0 :8_7_0 :8_8_0 :8_9_0 :8_10_0 :8_13_0 :8_14_0 :8_14_1 :8_16_0 :8_c1_0 :8_c4_0"/>
    <junction id=":8_36_0" type="internal" x="345.72" y="272.18" incLanes=":8_21_0 -26_1" intLanes=":8_1_0 :8_2_0 :8_3_0 :8_4_0 :8_5_0 :8_9_0 :8_10_0 :8_14_0 :8_14_1 :8_16_0 :8_c0_0 :8_c4_0"/>
    <junction id=":803_14_0" type="internal" x="455.70" y="766.43" incLanes=":803_0_0" intLanes=":803_4_0 :803_4_1 :803_10_0 :803_c0_0 :803_c3_0"/>
    <junction id=":803_15_0" type="internal" x="460.21" y="764.52" incLanes=":803_2_0 805_1" intLanes=":803_4_0 :803_4_1 :803_6_0 :803_7_0 :803_8_0 :803_8_1 :803_12_0 :803_13_0 :803_c0_0 :803_c1_0"/>
    <junction id=":803_16_0" type="internal" x="463.33" y="758.29" incLanes=":803_3_0" intLanes=":803_8_0 :803_8_1 :803_13_0 :803_c0_0 :803_c1_0"/>
    <junction id=":803_17_0" type="internal" x="457.54" y="755.79" incLanes=":803_6_0 -986_1" intLanes=":803_1_0 :803_2_0 :803_8_0 :803_8_1 :803_10_0 :803_11_0 :803_12_0 :803_c1_0 :803_c2_0"/>
    <junction id=":803_18_0" type="internal" x="456.76" y="752.03" incLanes=":803_7_0" intLanes=":803_2_0 :803_12_0 :803_c1_0 :803_c2_0"/>
    <junction id=":803_19_0" type="internal" x="450.41" y="757.69" incLanes=":803_10_0 -964_1" intLanes=":803_0_0 :803_1_0 :803_4_0 :803_4_1 :803_6_0 :803_12_0 :803_13_0 :803_c2_0 :803_c3_0"/>
    <junction id=":803_20_0" type="internal" x="448.30" y="761.01" incLanes=":803_11_0" intLanes=":803_1_0 :803_6_0 :803_c2_0 :803_c3_0"/>
    <junction id=":803_21_0" type="internal" x="449.99" y="762.85" incLanes=":803_13_0 804_1 804_2" intLanes=":803_1_0 :803_2_0 :803_3_0 :803_4_0 :803_4_1 :803_8_0 :803_8_1 :803_10_0 :803_c0_0 :803_c3_0"/>
    <junction id=":808_9_0" type="internal" x="237.20" y="696.86" incLanes=":808_0_0" intLanes=":808_4_0 :808_4_1 :808_c0_0 :808_c2_0"/>
    <junction id=":919_6_0" type="internal" x="761.30" y="180.64" incLanes=":919_2_0" intLanes=":919_c0_0 :919_c1_0"/>
    <junction id=":919_7_0" type="internal" x="749.65" y="184.75" incLanes=":919_3_0" intLanes=":919_1_0 :919_5_0 :919_c1_0 :919_c2_0"/>
    <junction id=":919_8_0" type="internal" x="748.03" y="182.15" incLanes=":919_5_0 -1063_1" intLanes=":919_1_0 :919_3_0 :919_c0_0 :919_c2_0"/>
    <junction id=":924_14_0" type="internal" x="673.99" y="692.83" incLanes=":924_0_0" intLanes=":924_4_0 :924_9_0 :924_c0_0 :924_c3_0"/>
    <junction id=":924_15_0" type="internal" x="677.33" y="692.14" incLanes=":924_2_0 925_1 925_2" intLanes=":924_4_0 :924_5_0 :924_6_0 :924_7_0 :924_7_1 :924_11_0 :924_11_1 :924_13_0 :924_c0_0 :924_c1_0"/>
    <junction id=":924_16_0" type="internal" x="683.59" y="688.63" incLanes=":924_3_0" intLanes=":924_7_0 :924_7_1 :924_13_0 :924_c0_0 :924_c1_0"/>
    <junction id=":924_17_0" type="internal" x="680.83" y="683.72" incLanes=":924_5_0 -1074_1" intLanes=":924_1_0 :924_2_0 :924_7_0 :924_7_1 :924_9_0 :924_10_0 :924_11_0 :924_11_1 :924_c1_0 :924_c2_0"/>
    <junction id=":924_18_0" type="internal" x="677.69" y="677.45" incLanes=":924_6_0" intLanes=":924_2_0 :924_11_0 :924_11_1 :924_c1_0 :924_c2_0"/>
    <junction id=":924_19_0" type="internal" x="673.01" y="681.16" incLanes=":924_9_0 -1070_1" intLanes=":924_0_0 :924_1_0 :924_4_0 :924_5_0 :924_11_0 :924_11_1 :924_13_0 :924_c2_0 :924_c3_0"/>
    <junction id=":924_20_0" type="internal" x="669.47" y="680.45" incLanes=":924_10_0" intLanes=":924_1_0 :924_5_0 :924_c2_0 :924_c3_0"/>
    <junction id=":924_21_0" type="internal" x="671.68" y="689.80" incLanes=":924_13_0 -1104_1" intLanes=":924_1_0 :924_2_0 :924_3_0 :924_4_0 :924_7_0 :924_7_1 :924_9_0 :924_c0_0 :924_c3_0"/>
    <junction id=":963_13_0" type="internal" x="542.31" y="807.37" incLanes=":963_0_0" intLanes=":963_4_0 :963_8_0 :963_c0_0 :963_c3_0"/>
    <junction id=":963_14_0" type="internal" x="546.42" y="800.65" incLanes=":963_2_0 964_1" intLanes=":963_4_0 :963_5_0 :963_6_0 :963_7_0 :963_10_0 :963_10_1 :963_12_0 :963_c0_0 :963_c1_0"/>
    <junction id=":963_15_0" type="internal" x="550.42" y="801.40" incLanes=":963_3_0" intLanes=":963_7_0 :963_12_0 :963_c0_0 :963_c1_0"/>
    <junction id=":963_16_0" type="internal" x="541.68" y="807.19" incLanes=":963_4_0" intLanes=":963_0_0 :963_1_0 :963_2_0 :963_7_0 :963_8_0 :963_12_0 :963_c1_0 :963_c3_0"/>
    <junction id=":963_17_0" type="internal" x="546.48" y="789.71" incLanes=":963_6_0" intLanes=":963_2_0 :963_10_0 :963_10_1 :963_c1_0 :963_c2_0"/>
    <junction id=":963_18_0" type="internal" x="538.71" y="794.28" incLanes=":963_8_0 -1220_1" intLanes=":963_0_0 :963_1_0 :963_4_0 :963_5_0 :963_10_0 :963_10_1 :963_12_0 :963_c2_0 :963_c3_0"/>
    <junction id=":963_19_0" type="internal" x="535.65" y="798.48" incLanes=":963_9_0" intLanes=":963_1_0 :963_5_0 :963_c2_0 :963_c3_0"/>
    <junction id=":963_20_0" type="internal" x="539.13" y="798.14" incLanes=":963_10_0 -1112_1" intLanes=":963_1_0 :963_2_0 :963_5_0 :963_6_0 :963_7_0 :963_8_0 :963_c1_0 :963_c3_0"/>
    <junction id=":963_20_1" type="internal" x="542.49" y="798.70" incLanes=":963_10_1 -1112_1" intLanes=":963_1_0 :963_2_0 :963_5_0 :963_6_0 :963_7_0 :963_8_0 :963_c1_0 :963_c3_0"/>
    <junction id=":963_21_0" type="internal" x="540.77" y="802.78" incLanes=":963_12_0 -1112_1" intLanes=":963_1_0 :963_2_0 :963_3_0 :963_4_0 :963_7_0 :963_8_0 :963_c0_0 :963_c3_0"/>
    <junction id=":985_7_0" type="internal" x="395.54" y="858.71" incLanes=":985_0_0" intLanes=":985_3_0 :985_3_1 :985_c0_0 :985_c2_0"/>
    <junction id=":985_8_0" type="internal" x="392.20" y="847.38" incLanes=":985_1_0" intLanes=":985_3_0 :985_3_1 :985_5_0 :985_6_0 :985_c0_0 :985_c1_0"/>
    <junction id=":985_9_0" type="internal" x="399.20" y="853.25" incLanes=":985_2_0" intLanes=":985_6_0 :985_c0_0 :985_c1_0"/>
    <junction id=":985_10_0" type="internal" x="388.78" y="857.72" incLanes=":985_6_0 986_1 986_2" intLanes=":985_1_0 :985_2_0 :985_3_0 :985_3_1 :985_c0_0 :985_c2_0"/>
    <junction id=":987_12_0" type="internal" x="116.07" y="715.65" incLanes=":987_0_0" intLanes=":987_4_0 :987_8_0 :987_c0_0 :987_c3_0"/>
    <junction id=":987_13_0" type="internal" x="123.08" y="720.04" incLanes=":987_2_0 -1251_1" intLanes=":987_4_0 :987_5_0 :987_6_0 :987_7_0 :987_10_0 :987_11_0 :987_c0_0 :987_c1_0"/>
    <junction id=":987_14_0" type="internal" x="127.16" y="720.67" incLanes=":987_3_0" intLanes=":987_7_0 :987_11_0 :987_c0_0 :987_c1_0"/>
    <junction id=":987_15_0" type="internal" x="126.09" y="714.71" incLanes=":987_5_0 -1231_1" intLanes=":987_1_0 :987_2_0 :987_7_0 :987_8_0 :987_9_0 :987_10_0 :987_c1_0 :987_c2_0"/>
    <junction id=":987_16_0" type="internal" x="125.49" y="710.26" incLanes=":987_6_0" intLanes=":987_2_0 :987_10_0 :987_c1_0 :987_c2_0"/>
    <junction id=":987_17_0" type="internal" x="122.85" y="707.96" incLanes=":987_8_0 -1241_1" intLanes=":987_0_0 :987_1_0 :987_4_0 :987_5_0 :987_10_0 :987_11_0 :987_c2_0 :987_c3_0"/>
    <junction id=":987_18_0" type="internal" x="119.01" y="706.75" incLanes=":987_9_0" intLanes=":987_1_0 :987_5_0 :987_c2_0 :987_c3_0"/>
    <junction id=":987_19_0" type="internal" x="119.17" y="713.84" incLanes=":987_11_0 988_1" intLanes=":987_1_0 :987_2_0 :987_3_0 :987_4_0 :987_7_0 :987_8_0 :987_c0_0 :987_c3_0"/>

    <connection from="-1002" to="988" fromLane="1" toLane="1" via=":808_0_0" dir="r" state="m"/>
    <connection from="-1002" to="-809" fromLane="1" toLane="1" via=":808_1_0" dir="l" state="m"/>
    <connection from="-1002" to="-809" fromLane="2" toLane="2" via=":808_1_1" dir="l" state="m"/>
    <connection from="-1005" to="-310" fromLane="1" toLane="1" via=":309_0_0" dir="r" state="s"/>
    <connection from="-1005" to="1023" fromLane="1" toLane="1" via=":309_1_0" dir="l" state="s"/>
    <connection from="-1023" to="1005" fromLane="1" toLane="1" via=":309_2_0" dir="r" state="m"/>
    <connection from="-1023" to="-310" fromLane="1" toLane="1" via=":309_3_0" dir="s" state="M"/>
    <connection from="-1023" to="-310" fromLane="2" toLane="2" via=":309_3_1" dir="s" state="M"/>
    <connection from="-1049" to="-920" fromLane="1" toLane="1" via=":919_0_0" dir="r" state="s"/>
    <connection from="-1049" to="1063" fromLane="1" toLane="1" via=":919_1_0" dir="l" state="s"/>
    <connection from="-1063" to="1049" fromLane="1" toLane="1" via=":919_2_0" dir="r" state="m"/>
    <connection from="-1063" to="-920" fromLane="1" toLane="2" via=":919_3_0" dir="R" state="M"/>
    <connection from="-1070" to="1074" fromLane="1" toLane="1" via=":924_0_0" tl="924" linkIndex="0" dir="r" state="o"/>
    <connection from="-1070" to="-925" fromLane="1" toLane="1" via=":924_1_0" tl="924" linkIndex="1" dir="s" state="o"/>
    <connection from="-1070" to="1104" fromLane="1" toLane="2" via=":924_2_0" tl="924" linkIndex="2" dir="l" state="o"/>
    <connection from="-1074" to="-925" fromLane="1" toLane="1" via=":924_10_0" tl="924" linkIndex="10" dir="r" state="o"/>
    <connection from="-1074" to="1104" fromLane="1" toLane="1" via=":924_11_0" tl="924" linkIndex="11" dir="s" state="o"/>
    <connection from="-1074" to="1104" fromLane="1" toLane="2" via=":924_11_1" tl="924" linkIndex="12" dir="s" state="o"/>
    <connection from="-1074" to="1070" fromLane="1" toLane="2" via=":924_13_0" tl="924" linkIndex="13" dir="l" state="o"/>
    <connection from="-1104" to="1070" fromLane="1" toLane="1" via=":924_3_0" tl="924" linkIndex="3" dir="r" state="o"/>
    <connection from="-1104" to="1074" fromLane="1" toLane="1" via=":924_4_0" tl="924" linkIndex="4" dir="s" state="o"/>
    <connection from="-1104" to="-925" fromLane="2" toLane="1" via=":924_5_0" tl="924" linkIndex="5" dir="l" state="o"/>
    <connection from="-1106" to="-153" fromLane="1" toLane="1" via=":152_0_0" tl="152" linkIndex="0" dir="s" state="o"/>
    <connection from="-1106" to="-679" fromLane="2" toLane="2" via=":152_1_0" tl="152" linkIndex="1" dir="l" state="o"/>
    <connection from="-1112" to="1220" fromLane="1" toLane="1" via=":963_3_0" tl="963" linkIndex="3" dir="r" state="o"/>
    <connection from="-1112" to="1118" fromLane="1" toLane="1" via=":963_4_0" tl="963" linkIndex="4" dir="R" state="o"/>
    <connection from="-1112" to="-964" fromLane="1" toLane="1" via=":963_5_0" tl="963" linkIndex="5" dir="s" state="o"/>
    <connection from="-1118" to="-964" fromLane="1" toLane="1" via=":963_9_0" tl="963" linkIndex="9" dir="r" state="o"/>
    <connection from="-1118" to="1112" fromLane="1" toLane="1" via=":963_10_0" tl="963" linkIndex="10" dir="L" state="o"/>
    <connection from="-1118" to="1112" fromLane="2" toLane="2" via=":963_10_1" tl="963" linkIndex="11" dir="L" state="o"/>
    <connection from="-1118" to="1220" fromLane="2" toLane="1" via=":963_12_0" tl="963" linkIndex="12" dir="l" state="o"/>
    <connection from="-117" to="63" fromLane="1" toLane="1" via=":27_0_0" tl="27" linkIndex="0" dir="r" state="o"/>
    <connection from="-117" to="65" fromLane="1" toLane="1" via=":27_1_0" tl="27" linkIndex="1" dir="s" state="o"/>
    <connection from="-117" to="65" fromLane="2" toLane="2" via=":27_1_1" tl="27" linkIndex="2" dir="s" state="o"/>
    <connection from="-117" to="-28" fromLane="2" toLane="2" via=":27_3_0" tl="27" linkIndex="3" dir="l" state="o"/>
    <connection from="-118" to="-48" fromLane="1" toLane="1" via=":47_0_0" dir="r" state="M"/>
    <connection from="-121" to="-3" fromLane="1" toLane="1" via=":2_0_0" tl="2" linkIndex="0" dir="r" state="o"/>
    <connection from="-121" to="-118" fromLane="2" toLane="1" via=":2_1_0" tl="2" linkIndex="1" dir="s" state="o"/>
    <connection from="-1220" to="1118" fromLane="1" toLane="1" via=":963_0_0" tl="963" linkIndex="0" dir="r" state="o"/>
    <connection from="-1220" to="-964" fromLane="1" toLane="1" via=":963_1_0" tl="963" linkIndex="1" dir="s" state="o"/>
    <connection from="-1220" to="1112" fromLane="2" toLane="2" via=":963_2_0" tl="963" linkIndex="2" dir="l" state="o"/>
    <connection from="-1221" to="1225" fromLane="1" toLane="1" via=":985_0_0" tl="985" linkIndex="0" dir="r" state="o"/>
    <connection from="-1221" to="-986" fromLane="1" toLane="1" via=":985_1_0" tl="985" linkIndex="1" dir="l" state="o"/>
    <connection from="-1225" to="-986" fromLane="1" toLane="1" via=":985_5_0" tl="985" linkIndex="5" dir="s" state="o"/>
    <connection from="-1225" to="1221" fromLane="2" toLane="1" via=":985_6_0" tl="985" linkIndex="6" dir="l" state="o"/>
    <connection from="-123" to="153" fromLane="1" toLane="1" via=":53_7_0" tl="53" linkIndex="7" dir="r" state="o"/>
    <connection from="-123" to="127" fromLane="1" toLane="1" via=":53_8_0" tl="53" linkIndex="8" dir="s" state="o"/>
    <connection from="-123" to="-54" fromLane="1" toLane="2" via=":53_9_0" tl="53" linkIndex="9" dir="l" state="o"/>
    <connection from="-1231" to="1251" fromLane="1" toLane="1" via=":987_9_0" tl="987" linkIndex="9" dir="r" state="o"/>
    <connection from="-1231" to="-988" fromLane="1" toLane="1" via=":987_10_0" tl="987" linkIndex="10" dir="s" state="o"/>
    <connection from="-1231" to="1241" fromLane="2" toLane="1" via=":987_11_0" tl="987" linkIndex="11" dir="l" state="o"/>
    <connection from="-1241" to="1231" fromLane="1" toLane="1" via=":987_0_0" tl="987" linkIndex="0" dir="r" state="o"/>
    <connection from="-1241" to="1251" fromLane="1" toLane="1" via=":987_1_0" tl="987" linkIndex="1" dir="s" state="o"/>
    <connection from="-1241" to="-988" fromLane="1" toLane="1" via=":987_2_0" tl="987" linkIndex="2" dir="l" state="o"/>
    <connection from="-1251" to="-988" fromLane="1" toLane="1" via=":987_6_0" tl="987" linkIndex="6" dir="r" state="o"/>
    <connection from="-1251" to="1241" fromLane="1" toLane="1" via=":987_7_0" tl="987" linkIndex="7" dir="s" state="o"/>
    <connection from="-1251" to="1231" fromLane="1" toLane="1" via=":987_8_0" tl="987" linkIndex="8" dir="l" state="o"/>
    <connection from="-127" to="-54" fromLane="1" toLane="1" via=":53_0_0" tl="53" linkIndex="0" dir="r" state="o"/>
    <connection from="-127" to="123" fromLane="1" toLane="1" via=":53_1_0" tl="53" linkIndex="1" dir="s" state="o"/>
    <connection from="-127" to="123" fromLane="1" toLane="2" via=":53_1_1" tl="53" linkIndex="2" dir="s" state="o"/>
    <connection from="-127" to="153" fromLane="1" toLane="2" via=":53_3_0" tl="53" linkIndex="3" dir="l" state="o"/>
    <connection from="-1356" to="-1005" fromLane="1" toLane="1" via=":1004_0_0" dir="s" state="M"/>
    <connection from="-1466" to="1502" fromLane="1" toLane="1" via=":1048_3_0" tl="1048" linkIndex="3" dir="r" state="o"/>
    <connection from="-1466" to="-1106" fromLane="1" toLane="1" via=":1048_4_0" tl="1048" linkIndex="4" dir="s" state="o"/>
    <connection from="-1466" to="-1106" fromLane="2" toLane="2" via=":1048_4_1" tl="1048" linkIndex="5" dir="s" state="o"/>
    <connection from="-1466" to="-1049" fromLane="2" toLane="1" via=":1048_6_0" tl="1048" linkIndex="6" dir="l" state="o"/>
    <connection from="-1502" to="-1106" fromLane="1" toLane="1" via=":1048_0_0" tl="1048" linkIndex="0" dir="r" state="o"/>
    <connection from="-1502" to="-1049" fromLane="1" toLane="1" via=":1048_1_0" tl="1048" linkIndex="1" dir="s" state="o"/>
    <connection from="-1502" to="1466" fromLane="1" toLane="2" via=":1048_2_0" tl="1048" linkIndex="2" dir="l" state="o"/>
    <connection from="-1503" to="-1063" fromLane="1" toLane="1" via=":1062_0_0" dir="r" state="s"/>
    <connection from="-1503" to="1505" fromLane="1" toLane="1" via=":1062_1_0" dir="l" state="s"/>
    <connection from="-1505" to="1503" fromLane="1" toLane="1" via=":1062_2_0" dir="r" state="m"/>
    <connection from="-1505" to="-1063" fromLane="1" toLane="1" via=":1062_3_0" dir="l" state="m"/>
    <connection from="-153" to="127" fromLane="1" toLane="1" via=":53_4_0" tl="53" linkIndex="4" dir="r" state="o"/>
    <connection from="-153" to="-54" fromLane="1" toLane="2" via=":53_5_0" tl="53" linkIndex="5" dir="L" state="o"/>
    <connection from="-153" to="123" fromLane="1" toLane="2" via=":53_6_0" tl="53" linkIndex="6" dir="l" state="o"/>
    <connection from="-158" to="-65" fromLane="1" toLane="1" via=":64_2_0" tl="64" linkIndex="2" dir="r" state="o"/>
    <connection from="-158" to="1673" fromLane="2" toLane="1" via=":64_3_0" tl="64" linkIndex="3" dir="s" state="o"/>
    <connection from="-1610" to="1660" fromLane="1" toLane="1" via=":1103_14_0" tl="1103" linkIndex="14" dir="r" state="o"/>
    <connection from="-1610" to="1614" fromLane="1" toLane="1" via=":1103_15_0" tl="1103" linkIndex="15" dir="R" state="o"/>
    <connection from="-1610" to="1644" fromLane="1" toLane="1" via=":1103_16_0" tl="1103" linkIndex="16" dir="s" state="o"/>
    <connection from="-1610" to="-1104" fromLane="2" toLane="2" via=":1103_17_0" tl="1103" linkIndex="17" dir="l" state="o"/>
    <connection from="-1614" to="1644" fromLane="1" toLane="1" via=":1103_5_0" tl="1103" linkIndex="5" dir="r" state="o"/>
    <connection from="-1614" to="-1104" fromLane="1" toLane="1" via=":1103_6_0" tl="1103" linkIndex="6" dir="s" state="o"/>
    <connection from="-1614" to="1610" fromLane="1" toLane="2" via=":1103_7_0" tl="1103" linkIndex="7" dir="L" state="o"/>
    <connection from="-1614" to="1660" fromLane="1" toLane="2" via=":1103_8_0" tl="1103" linkIndex="8" dir="l" state="o"/>
    <connection from="-163" to="-117" fromLane="1" toLane="1" via=":116_5_0" tl="116" linkIndex="5" dir="r" state="o"/>
    <connection from="-163" to="167" fromLane="2" toLane="1" via=":116_6_0" tl="116" linkIndex="6" dir="l" state="o"/>
    <connection from="-1644" to="-1104" fromLane="1" toLane="1" via=":1103_0_0" tl="1103" linkIndex="0" dir="r" state="o"/>
    <connection from="-1644" to="1610" fromLane="1" toLane="1" via=":1103_1_0" tl="1103" linkIndex="1" dir="s" state="o"/>
    <connection from="-1644" to="1610" fromLane="2" toLane="2" via=":1103_1_1" tl="1103" linkIndex="2" dir="s" state="o"/>
    <connection from="-1644" to="1660" fromLane="2" toLane="2" via=":1103_3_0" tl="1103" linkIndex="3" dir="L" state="o"/>
    <connection from="-1644" to="1614" fromLane="2" toLane="2" via=":1103_4_0" tl="1103" linkIndex="4" dir="l" state="o"/>
    <connection from="-1660" to="1614" fromLane="1" toLane="1" via=":1103_9_0" tl="1103" linkIndex="9" dir="r" state="o"/>
    <connection from="-1660" to="1644" fromLane="1" toLane="1" via=":1103_10_0" tl="1103" linkIndex="10" dir="R" state="o"/>
    <connection from="-1660" to="-1104" fromLane="1" toLane="1" via=":1103_11_0" tl="1103" linkIndex="11" dir="s" state="o"/>
    <connection from="-1660" to="-1104" fromLane="2" toLane="2" via=":1103_11_1" tl="1103" linkIndex="12" dir="s" state="o"/>
    <connection from="-1660" to="1610" fromLane="2" toLane="2" via=":1103_13_0" tl="1103" linkIndex="13" dir="l" state="o"/>
    <connection from="-167" to="163" fromLane="1" toLane="1" via=":116_0_0" tl="116" linkIndex="0" dir="r" state="o"/>
    <connection from="-167" to="-117" fromLane="1" toLane="1" via=":116_1_0" tl="116" linkIndex="1" dir="l" state="o"/>
    <connection from="-167" to="-117" fromLane="2" toLane="2" via=":116_1_1" tl="116" linkIndex="2" dir="l" state="o"/>
    <connection from="-1672" to="-63" fromLane="1" toLane="1" via=":62_4_0" dir="r" state="m"/>
    <connection from="-1672" to="-288" fromLane="1" toLane="2" via=":62_5_0" dir="s" state="M"/>
    <connection from="-1673" to="158" fromLane="1" toLane="1" via=":64_4_0" tl="64" linkIndex="4" dir="s" state="o"/>
    <connection from="-1673" to="-65" fromLane="1" toLane="2" via=":64_5_0" tl="64" linkIndex="5" dir="l" state="o"/>
    <connection from="-1677" to="-1225" fromLane="1" toLane="1" via=":1224_5_0" tl="1224" linkIndex="5" dir="s" state="o"/>
    <connection from="-1677" to="-1225" fromLane="2" toLane="2" via=":1224_5_1" tl="1224" linkIndex="6" dir="s" state="o"/>
    <connection from="-1677" to="1681" fromLane="2" toLane="1" via=":1224_7_0" tl="1224" linkIndex="7" dir="l" state="o"/>
    <connection from="-1681" to="1677" fromLane="1" toLane="1" via=":1224_0_0" tl="1224" linkIndex="0" dir="r" state="o"/>
    <connection from="-1681" to="-1225" fromLane="2" toLane="2" via=":1224_1_0" tl="1224" linkIndex="1" dir="l" state="o"/>
    <connection from="-20" to="26" fromLane="1" toLane="1" via=":8_12_0" tl="8" linkIndex="12" dir="r" state="o"/>
    <connection from="-20" to="48" fromLane="1" toLane="1" via=":8_13_0" tl="8" linkIndex="13" dir="R" state="o"/>
    <connection from="-20" to="-9" fromLane="1" toLane="1" via=":8_14_0" tl="8" linkIndex="14" dir="s" state="o"/>
    <connection from="-20" to="-9" fromLane="2" toLane="2" via=":8_14_1" tl="8" linkIndex="15" dir="s" state="o"/>
    <connection from="-20" to="28" fromLane="2" toLane="2" via=":8_16_0" tl="8" linkIndex="16" dir="l" state="o"/>
    <connection from="-26" to="48" fromLane="1" toLane="1" via=":8_8_0" tl="8" linkIndex="8" dir="r" state="o"/>
    <connection from="-26" to="-9" fromLane="1" toLane="1" via=":8_9_0" tl="8" linkIndex="9" dir="R" state="o"/>
    <connection from="-26" to="28" fromLane="1" toLane="2" via=":8_10_0" tl="8" linkIndex="10" dir="s" state="o"/>
    <connection from="-26" to="20" fromLane="1" toLane="1" via=":8_11_0" tl="8" linkIndex="11" dir="l" state="o"/>
    <connection from="-273" to="281" fromLane="1" toLane="1" via=":126_0_0" dir="s" state="M"/>
    <connection from="-273" to="281" fromLane="1" toLane="2" via=":126_0_1" dir="s" state="M"/>
    <connection from="-273" to="-127" fromLane="1" toLane="1" via=":126_2_0" dir="l" state="m"/>
    <connection from="-28" to="20" fromLane="1" toLane="1" via=":8_17_0" tl="8" linkIndex="17" dir="r" state="o"/>
    <connection from="-28" to="26" fromLane="1" toLane="1" via=":8_18_0" tl="8" linkIndex="18" dir="s" state="o"/>
    <connection from="-28" to="26" fromLane="2" toLane="2" via=":8_18_1" tl="8" linkIndex="19" dir="s" state="o"/>
    <connection from="-28" to="48" fromLane="2" toLane="1" via=":8_20_0" tl="8" linkIndex="20" dir="L" state="o"/>
    <connection from="-28" to="-9" fromLane="2" toLane="2" via=":8_21_0" tl="8" linkIndex="21" dir="l" state="o"/>
    <connection from="-281" to="-127" fromLane="1" toLane="1" via=":126_5_0" dir="r" state="m"/>
    <connection from="-281" to="273" fromLane="1" toLane="2" via=":126_6_0" dir="s" state="M"/>
    <connection from="-288" to="-163" fromLane="1" toLane="1" via=":162_5_0" tl="162" linkIndex="5" dir="r" state="o"/>
    <connection from="-288" to="290" fromLane="1" toLane="1" via=":162_6_0" tl="162" linkIndex="6" dir="s" state="o"/>
    <connection from="-288" to="290" fromLane="2" toLane="2" via=":162_6_1" tl="162" linkIndex="7" dir="s" state="o"/>
    <connection from="-290" to="288" fromLane="1" toLane="1" via=":162_0_0" tl="162" linkIndex="0" dir="s" state="o"/>
    <connection from="-290" to="-163" fromLane="1" toLane="2" via=":162_1_0" tl="162" linkIndex="1" dir="l" state="o"/>
    <connection from="-291" to="305" fromLane="1" toLane="1" via=":166_0_0" dir="s" state="M"/>
    <connection from="-291" to="-167" fromLane="1" toLane="2" via=":166_1_0" dir="l" state="m"/>
    <connection from="-3" to="7" fromLane="1" toLane="1" via=":1_4_0" tl="1" linkIndex="4" dir="r" state="o"/>
    <connection from="-3" to="5" fromLane="1" toLane="1" via=":1_5_0" tl="1" linkIndex="5" dir="s" state="o"/>
    <connection from="-3" to="9" fromLane="2" toLane="2" via=":1_6_0" tl="1" linkIndex="6" dir="l" state="o"/>
    <connection from="-305" to="-167" fromLane="1" toLane="1" via=":166_4_0" dir="r" state="m"/>
    <connection from="-305" to="291" fromLane="1" toLane="1" via=":166_5_0" dir="s" state="M"/>
    <connection from="-310" to="352" fromLane="1" toLane="1" via=":120_7_0" tl="120" linkIndex="7" dir="r" state="o"/>
    <connection from="-310" to="-123" fromLane="1" toLane="1" via=":120_8_0" tl="120" linkIndex="8" dir="R" state="o"/>
    <connection from="-310" to="-121" fromLane="2" toLane="2" via=":120_9_0" tl="120" linkIndex="9" dir="l" state="o"/>
    <connection from="-352" to="-123" fromLane="1" toLane="1" via=":120_3_0" tl="120" linkIndex="3" dir="r" state="o"/>
    <connection from="-352" to="-121" fromLane="1" toLane="1" via=":120_4_0" tl="120" linkIndex="4" dir="s" state="o"/>
    <connection from="-352" to="-121" fromLane="2" toLane="2" via=":120_4_1" tl="120" linkIndex="5" dir="s" state="o"/>
    <connection from="-352" to="310" fromLane="2" toLane="1" via=":120_6_0" tl="120" linkIndex="6" dir="l" state="o"/>
    <connection from="-460" to="-281" fromLane="1" toLane="1" via=":280_0_0" dir="l" state="M"/>
    <connection from="-48" to="-9" fromLane="1" toLane="1" via=":8_4_0" tl="8" linkIndex="4" dir="r" state="o"/>
    <connection from="-48" to="28" fromLane="1" toLane="1" via=":8_5_0" tl="8" linkIndex="5" dir="s" state="o"/>
    <connection from="-48" to="20" fromLane="1" toLane="1" via=":8_6_0" tl="8" linkIndex="6" dir="L" state="o"/>
    <connection from="-48" to="26" fromLane="1" toLane="2" via=":8_7_0" tl="8" linkIndex="7" dir="l" state="o"/>
    <connection from="-5" to="9" fromLane="1" toLane="1" via=":1_11_0" tl="1" linkIndex="11" dir="r" state="o"/>
    <connection from="-5" to="3" fromLane="1" toLane="1" via=":1_12_0" tl="1" linkIndex="12" dir="s" state="o"/>
    <connection from="-5" to="3" fromLane="2" toLane="2" via=":1_12_1" tl="1" linkIndex="13" dir="s" state="o"/>
    <connection from="-5" to="7" fromLane="2" toLane="2" via=":1_14_0" tl="1" linkIndex="14" dir="l" state="o"/>
    <connection from="-54" to="-291" fromLane="1" toLane="1" via=":6_0_0" tl="6" linkIndex="0" dir="r" state="o"/>
    <connection from="-54" to="-7" fromLane="1" toLane="1" via=":6_1_0" tl="6" linkIndex="1" dir="s" state="o"/>
    <connection from="-54" to="-7" fromLane="2" toLane="2" via=":6_1_1" tl="6" linkIndex="2" dir="s" state="o"/>
    <connection from="-570" to="574" fromLane="1" toLane="1" via=":289_0_0" dir="r" state="m"/>
    <connection from="-570" to="-290" fromLane="1" toLane="1" via=":289_1_0" dir="s" state="M"/>
    <connection from="-574" to="-290" fromLane="1" toLane="1" via=":289_4_0" dir="r" state="s"/>
    <connection from="-574" to="570" fromLane="1" toLane="1" via=":289_5_0" dir="l" state="s"/>
    <connection from="-63" to="65" fromLane="1" toLane="1" via=":27_10_0" tl="27" linkIndex="10" dir="r" state="o"/>
    <connection from="-63" to="-28" fromLane="1" toLane="1" via=":27_11_0" tl="27" linkIndex="11" dir="s" state="o"/>
    <connection from="-63" to="-28" fromLane="2" toLane="2" via=":27_11_1" tl="27" linkIndex="12" dir="s" state="o"/>
    <connection from="-63" to="117" fromLane="2" toLane="1" via=":27_13_0" tl="27" linkIndex="13" dir="l" state="o"/>
    <connection from="-65" to="-28" fromLane="1" toLane="1" via=":27_7_0" tl="27" linkIndex="7" dir="r" state="o"/>
    <connection from="-65" to="117" fromLane="1" toLane="1" via=":27_8_0" tl="27" linkIndex="8" dir="s" state="o"/>
    <connection from="-65" to="63" fromLane="2" toLane="1" via=":27_9_0" tl="27" linkIndex="9" dir="l" state="o"/>
    <connection from="-679" to="-352" fromLane="1" toLane="1" via=":351_0_0" tl="351" linkIndex="0" dir="s" state="o"/>
    <connection from="-679" to="-352" fromLane="2" toLane="2" via=":351_0_1" tl="351" linkIndex="1" dir="s" state="o"/>
    <connection from="-679" to="920" fromLane="2" toLane="2" via=":351_2_0" tl="351" linkIndex="2" dir="l" state="o"/>
    <connection from="-682" to="-460" fromLane="1" toLane="1" via=":459_5_0" dir="r" state="s"/>
    <connection from="-682" to="696" fromLane="1" toLane="2" via=":459_6_0" dir="l" state="s"/>
    <connection from="-696" to="682" fromLane="1" toLane="1" via=":459_0_0" dir="r" state="s"/>
    <connection from="-696" to="-460" fromLane="1" toLane="1" via=":459_1_0" dir="l" state="s"/>
    <connection from="-7" to="5" fromLane="1" toLane="1" via=":1_0_0" tl="1" linkIndex="0" dir="r" state="o"/>
    <connection from="-7" to="9" fromLane="1" toLane="1" via=":1_1_0" tl="1" linkIndex="1" dir="s" state="o"/>
    <connection from="-7" to="9" fromLane="2" toLane="2" via=":1_1_1" tl="1" linkIndex="2" dir="s" state="o"/>
    <connection from="-7" to="3" fromLane="2" toLane="2" via=":1_3_0" tl="1" linkIndex="3" dir="l" state="o"/>
    <connection from="-804" to="-570" fromLane="1" toLane="1" via=":569_5_0" dir="r" state="m"/>
    <connection from="-804" to="-682" fromLane="1" toLane="1" via=":569_6_0" dir="s" state="M"/>
    <connection from="-805" to="809" fromLane="1" toLane="1" via=":573_0_0" tl="573" linkIndex="0" dir="s" state="o"/>
    <connection from="-805" to="-574" fromLane="1" toLane="1" via=":573_1_0" tl="573" linkIndex="1" dir="l" state="o"/>
    <connection from="-809" to="-574" fromLane="1" toLane="1" via=":573_4_0" tl="573" linkIndex="4" dir="R" state="o"/>
    <connection from="-809" to="805" fromLane="2" toLane="1" via=":573_5_0" tl="573" linkIndex="5" dir="s" state="o"/>
    <connection from="-9" to="3" fromLane="1" toLane="1" via=":1_7_0" tl="1" linkIndex="7" dir="r" state="o"/>
    <connection from="-9" to="7" fromLane="1" toLane="1" via=":1_8_0" tl="1" linkIndex="8" dir="s" state="o"/>
    <connection from="-9" to="7" fromLane="2" toLane="2" via=":1_8_1" tl="1" linkIndex="9" dir="s" state="o"/>
    <connection from="-9" to="5" fromLane="2" toLane="1" via=":1_10_0" tl="1" linkIndex="10" dir="l" state="o"/>
    <connection from="-920" to="679" fromLane="1" toLane="1" via=":351_3_0" tl="351" linkIndex="3" dir="r" state="o"/>
    <connection from="-920" to="-352" fromLane="2" toLane="2" via=":351_4_0" tl="351" linkIndex="4" dir="l" state="o"/>
    <connection from="-925" to="-696" fromLane="1" toLane="1" via=":695_0_0" dir="r" state="s"/>
    <connection from="-925" to="955" fromLane="1" toLane="2" via=":695_1_0" dir="l" state="s"/>
    <connection from="-955" to="925" fromLane="1" toLane="1" via=":695_2_0" dir="r" state="s"/>
    <connection from="-955" to="-696" fromLane="1" toLane="1" via=":695_3_0" dir="l" state="s"/>
    <connection from="-964" to="986" fromLane="1" toLane="1" via=":803_0_0" tl="803" linkIndex="0" dir="r" state="o"/>
    <connection from="-964" to="-805" fromLane="1" toLane="1" via=":803_1_0" tl="803" linkIndex="1" dir="s" state="o"/>
    <connection from="-964" to="-804" fromLane="1" toLane="1" via=":803_2_0" tl="803" linkIndex="2" dir="l" state="o"/>
    <connection from="-986" to="-805" fromLane="1" toLane="1" via=":803_11_0" tl="803" linkIndex="11" dir="r" state="o"/>
    <connection from="-986" to="-804" fromLane="1" toLane="1" via=":803_12_0" tl="803" linkIndex="12" dir="s" state="o"/>
    <connection from="-986" to="964" fromLane="1" toLane="2" via=":803_13_0" tl="803" linkIndex="13" dir="l" state="o"/>
    <connection from="-988" to="-809" fromLane="1" toLane="1" via=":808_6_0" dir="s" state="s"/>
    <connection from="-988" to="-809" fromLane="1" toLane="2" via=":808_6_1" dir="s" state="s"/>
    <connection from="-988" to="1002" fromLane="1" toLane="2" via=":808_8_0" dir="l" state="s"/>
    <connection from="1005" to="1356" fromLane="1" toLane="1" via=":1004_1_0" dir="s" state="M"/>
    <connection from="1005" to="1356" fromLane="1" toLane="2" via=":1004_1_1" dir="s" state="M"/>
    <connection from="1049" to="1466" fromLane="1" toLane="1" via=":1048_7_0" tl="1048" linkIndex="7" dir="r" state="o"/>
    <connection from="1049" to="1502" fromLane="1" toLane="1" via=":1048_8_0" tl="1048" linkIndex="8" dir="s" state="o"/>
    <connection from="1049" to="1502" fromLane="2" toLane="2" via=":1048_8_1" tl="1048" linkIndex="9" dir="s" state="o"/>
    <connection from="1049" to="-1106" fromLane="2" toLane="2" via=":1048_10_0" tl="1048" linkIndex="10" dir="l" state="o"/>
    <connection from="1063" to="1505" fromLane="1" toLane="1" via=":1062_4_0" dir="r" state="m"/>
    <connection from="1063" to="1503" fromLane="1" toLane="1" via=":1062_5_0" dir="l" state="m"/>
    <connection from="1074" to="-1112" fromLane="1" toLane="1" via=":1073_0_0" dir="s" state="M"/>
    <connection from="1104" to="1610" fromLane="1" toLane="1" via=":1103_18_0" tl="1103" linkIndex="18" dir="r" state="o"/>
    <connection from="1104" to="1660" fromLane="1" toLane="1" via=":1103_19_0" tl="1103" linkIndex="19" dir="R" state="o"/>
    <connection from="1104" to="1660" fromLane="2" toLane="2" via=":1103_19_1" tl="1103" linkIndex="20" dir="R" state="o"/>
    <connection from="1104" to="1614" fromLane="2" toLane="1" via=":1103_21_0" tl="1103" linkIndex="21" dir="s" state="o"/>
    <connection from="1104" to="1614" fromLane="2" toLane="2" via=":1103_21_1" tl="1103" linkIndex="22" dir="s" state="o"/>
    <connection from="1104" to="1644" fromLane="2" toLane="1" via=":1103_23_0" tl="1103" linkIndex="23" dir="l" state="o"/>
    <connection from="1106" to="-1049" fromLane="1" toLane="1" via=":1048_11_0" tl="1048" linkIndex="11" dir="r" state="o"/>
    <connection from="1106" to="1466" fromLane="1" toLane="1" via=":1048_12_0" tl="1048" linkIndex="12" dir="s" state="o"/>
    <connection from="1106" to="1466" fromLane="2" toLane="2" via=":1048_12_1" tl="1048" linkIndex="13" dir="s" state="o"/>
    <connection from="1106" to="1502" fromLane="2" toLane="2" via=":1048_14_0" tl="1048" linkIndex="14" dir="l" state="o"/>
    <connection from="1112" to="-1074" fromLane="1" toLane="1" via=":1073_1_0" dir="s" state="M"/>
    <connection from="1118" to="-1221" fromLane="1" toLane="1" via=":1117_0_0" dir="l" state="M"/>
    <connection from="117" to="167" fromLane="1" toLane="1" via=":116_3_0" tl="116" linkIndex="3" dir="r" state="o"/>
    <connection from="117" to="163" fromLane="1" toLane="2" via=":116_4_0" tl="116" linkIndex="4" dir="l" state="o"/>
    <connection from="118" to="121" fromLane="1" toLane="1" via=":2_2_0" tl="2" linkIndex="2" dir="s" state="o"/>
    <connection from="118" to="121" fromLane="1" toLane="2" via=":2_2_1" tl="2" linkIndex="3" dir="s" state="o"/>
    <connection from="118" to="-3" fromLane="1" toLane="2" via=":2_4_0" tl="2" linkIndex="4" dir="l" state="o"/>
    <connection from="121" to="310" fromLane="1" toLane="1" via=":120_10_0" tl="120" linkIndex="10" dir="r" state="o"/>
    <connection from="121" to="352" fromLane="1" toLane="1" via=":120_11_0" tl="120" linkIndex="11" dir="s" state="o"/>
    <connection from="121" to="352" fromLane="2" toLane="2" via=":120_11_1" tl="120" linkIndex="12" dir="s" state="o"/>
    <connection from="121" to="-123" fromLane="2" toLane="1" via=":120_13_0" tl="120" linkIndex="13" dir="l" state="o"/>
    <connection from="1221" to="-1118" fromLane="1" toLane="1" via=":1117_1_0" dir="r" state="m"/>
    <connection from="1221" to="-1118" fromLane="1" toLane="2" via=":1117_1_1" dir="r" state="m"/>
    <connection from="1225" to="1681" fromLane="1" toLane="1" via=":1224_2_0" tl="1224" linkIndex="2" dir="r" state="o"/>
    <connection from="1225" to="1677" fromLane="1" toLane="1" via=":1224_3_0" tl="1224" linkIndex="3" dir="s" state="o"/>
    <connection from="1225" to="1677" fromLane="2" toLane="2" via=":1224_3_1" tl="1224" linkIndex="4" dir="s" state="o"/>
    <connection from="123" to="-121" fromLane="1" toLane="1" via=":120_0_0" tl="120" linkIndex="0" dir="r" state="o"/>
    <connection from="123" to="310" fromLane="1" toLane="1" via=":120_1_0" tl="120" linkIndex="1" dir="L" state="o"/>
    <connection from="123" to="352" fromLane="2" toLane="2" via=":120_2_0" tl="120" linkIndex="2" dir="l" state="o"/>
    <connection from="127" to="273" fromLane="1" toLane="1" via=":126_3_0" dir="r" state="s"/>
    <connection from="127" to="281" fromLane="1" toLane="2" via=":126_4_0" dir="l" state="s"/>
    <connection from="1466" to="-1503" fromLane="1" toLane="1" via=":1465_2_0" dir="r" state="m"/>
    <connection from="1503" to="-1466" fromLane="1" toLane="1" via=":1465_0_0" dir="l" state="M"/>
    <connection from="1503" to="-1466" fromLane="1" toLane="2" via=":1465_0_1" dir="l" state="M"/>
    <connection from="153" to="-679" fromLane="1" toLane="1" via=":152_4_0" tl="152" linkIndex="4" dir="r" state="o"/>
    <connection from="153" to="1106" fromLane="1" toLane="1" via=":152_5_0" tl="152" linkIndex="5" dir="s" state="o"/>
    <connection from="153" to="1106" fromLane="2" toLane="2" via=":152_5_1" tl="152" linkIndex="6" dir="s" state="o"/>
    <connection from="158" to="-20" fromLane="1" toLane="1" via=":19_2_0" dir="l" state="m"/>
    <connection from="158" to="-20" fromLane="1" toLane="2" via=":19_2_1" dir="l" state="m"/>
    <connection from="1610" to="-955" fromLane="1" toLane="1" via=":954_0_0" dir="r" state="M"/>
    <connection from="163" to="290" fromLane="1" toLane="1" via=":162_2_0" tl="162" linkIndex="2" dir="r" state="o"/>
    <connection from="163" to="290" fromLane="2" toLane="2" via=":162_2_1" tl="162" linkIndex="3" dir="r" state="o"/>
    <connection from="163" to="288" fromLane="2" toLane="1" via=":162_4_0" tl="162" linkIndex="4" dir="l" state="o"/>
    <connection from="167" to="291" fromLane="1" toLane="1" via=":166_2_0" dir="r" state="s"/>
    <connection from="167" to="305" fromLane="1" toLane="1" via=":166_3_0" dir="l" state="s"/>
    <connection from="1672" to="-1673" fromLane="1" toLane="1" via=":1671_0_0" dir="l" state="M"/>
    <connection from="1673" to="-1672" fromLane="1" toLane="1" via=":1671_1_0" dir="r" state="m"/>
    <connection from="20" to="-158" fromLane="1" toLane="1" via=":19_0_0" dir="r" state="M"/>
    <connection from="20" to="-158" fromLane="1" toLane="2" via=":19_0_1" dir="r" state="M"/>
    <connection from="28" to="117" fromLane="1" toLane="1" via=":27_4_0" tl="27" linkIndex="4" dir="r" state="o"/>
    <connection from="28" to="63" fromLane="1" toLane="1" via=":27_5_0" tl="27" linkIndex="5" dir="s" state="o"/>
    <connection from="28" to="65" fromLane="2" toLane="2" via=":27_6_0" tl="27" linkIndex="6" dir="l" state="o"/>
    <connection from="281" to="460" fromLane="1" toLane="1" via=":280_1_0" dir="r" state="m"/>
    <connection from="281" to="460" fromLane="2" toLane="2" via=":280_1_1" dir="r" state="m"/>
    <connection from="288" to="1672" fromLane="1" toLane="1" via=":62_0_0" dir="s" state="M"/>
    <connection from="288" to="-63" fromLane="1" toLane="2" via=":62_1_0" dir="l" state="m"/>
    <connection from="290" to="570" fromLane="1" toLane="1" via=":289_2_0" dir="s" state="M"/>
    <connection from="290" to="574" fromLane="2" toLane="2" via=":289_3_0" dir="l" state="m"/>
    <connection from="291" to="-7" fromLane="1" toLane="1" via=":6_6_0" tl="6" linkIndex="6" dir="r" state="o"/>
    <connection from="291" to="54" fromLane="1" toLane="2" via=":6_7_0" tl="6" linkIndex="7" dir="l" state="o"/>
    <connection from="3" to="-118" fromLane="1" toLane="1" via=":2_5_0" tl="2" linkIndex="5" dir="r" state="o"/>
    <connection from="3" to="121" fromLane="2" toLane="2" via=":2_6_0" tl="2" linkIndex="6" dir="l" state="o"/>
    <connection from="310" to="1023" fromLane="1" toLane="1" via=":309_5_0" dir="s" state="M"/>
    <connection from="310" to="1005" fromLane="1" toLane="1" via=":309_6_0" dir="l" state="m"/>
    <connection from="352" to="920" fromLane="1" toLane="1" via=":351_5_0" tl="351" linkIndex="5" dir="r" state="o"/>
    <connection from="352" to="679" fromLane="2" toLane="1" via=":351_6_0" tl="351" linkIndex="6" dir="s" state="o"/>
    <connection from="460" to="696" fromLane="1" toLane="1" via=":459_2_0" dir="r" state="m"/>
    <connection from="460" to="682" fromLane="1" toLane="1" via=":459_3_0" dir="l" state="m"/>
    <connection from="460" to="682" fromLane="2" toLane="2" via=":459_3_1" dir="l" state="m"/>
    <connection from="48" to="118" fromLane="1" toLane="1" via=":47_1_0" dir="l" state="m"/>
    <connection from="54" to="123" fromLane="1" toLane="1" via=":53_10_0" tl="53" linkIndex="10" dir="r" state="o"/>
    <connection from="54" to="153" fromLane="1" toLane="1" via=":53_11_0" tl="53" linkIndex="11" dir="R" state="o"/>
    <connection from="54" to="153" fromLane="2" toLane="2" via=":53_11_1" tl="53" linkIndex="12" dir="R" state="o"/>
    <connection from="54" to="127" fromLane="2" toLane="1" via=":53_13_0" tl="53" linkIndex="13" dir="l" state="o"/>
    <connection from="570" to="-682" fromLane="1" toLane="1" via=":569_3_0" dir="r" state="s"/>
    <connection from="570" to="804" fromLane="1" toLane="2" via=":569_4_0" dir="l" state="s"/>
    <connection from="574" to="805" fromLane="1" toLane="1" via=":573_2_0" tl="573" linkIndex="2" dir="r" state="o"/>
    <connection from="574" to="809" fromLane="2" toLane="1" via=":573_3_0" tl="573" linkIndex="3" dir="s" state="o"/>
    <connection from="63" to="-288" fromLane="1" toLane="1" via=":62_2_0" dir="r" state="s"/>
    <connection from="63" to="1672" fromLane="1" toLane="1" via=":62_3_0" dir="l" state="s"/>
    <connection from="65" to="1673" fromLane="1" toLane="1" via=":64_0_0" tl="64" linkIndex="0" dir="r" state="o"/>
    <connection from="65" to="158" fromLane="2" toLane="1" via=":64_1_0" tl="64" linkIndex="1" dir="l" state="o"/>
    <connection from="679" to="1106" fromLane="1" toLane="1" via=":152_2_0" tl="152" linkIndex="2" dir="r" state="o"/>
    <connection from="679" to="-153" fromLane="1" toLane="1" via=":152_3_0" tl="152" linkIndex="3" dir="l" state="o"/>
    <connection from="682" to="804" fromLane="1" toLane="1" via=":569_0_0" dir="s" state="M"/>
    <connection from="682" to="804" fromLane="2" toLane="2" via=":569_0_1" dir="s" state="M"/>
    <connection from="682" to="-570" fromLane="2" toLane="1" via=":569_2_0" dir="l" state="m"/>
    <connection from="696" to="955" fromLane="1" toLane="1" via=":695_4_0" dir="r" state="m"/>
    <connection from="696" to="925" fromLane="1" toLane="1" via=":695_5_0" dir="l" state="m"/>
    <connection from="696" to="925" fromLane="2" toLane="2" via=":695_5_1" dir="l" state="m"/>
    <connection from="7" to="54" fromLane="1" toLane="1" via=":6_3_0" tl="6" linkIndex="3" dir="s" state="o"/>
    <connection from="7" to="54" fromLane="2" toLane="2" via=":6_3_1" tl="6" linkIndex="4" dir="s" state="o"/>
    <connection from="7" to="-291" fromLane="2" toLane="1" via=":6_5_0" tl="6" linkIndex="5" dir="l" state="o"/>
    <connection from="804" to="964" fromLane="1" toLane="1" via=":803_3_0" tl="803" linkIndex="3" dir="r" state="o"/>
    <connection from="804" to="986" fromLane="1" toLane="1" via=":803_4_0" tl="803" linkIndex="4" dir="s" state="o"/>
    <connection from="804" to="986" fromLane="2" toLane="2" via=":803_4_1" tl="803" linkIndex="5" dir="s" state="o"/>
    <connection from="804" to="-805" fromLane="2" toLane="1" via=":803_6_0" tl="803" linkIndex="6" dir="l" state="o"/>
    <connection from="805" to="-804" fromLane="1" toLane="1" via=":803_7_0" tl="803" linkIndex="7" dir="r" state="o"/>
    <connection from="805" to="964" fromLane="1" toLane="1" via=":803_8_0" tl="803" linkIndex="8" dir="s" state="o"/>
    <connection from="805" to="964" fromLane="1" toLane="2" via=":803_8_1" tl="803" linkIndex="9" dir="s" state="o"/>
    <connection from="805" to="986" fromLane="1" toLane="2" via=":803_10_0" tl="803" linkIndex="10" dir="l" state="o"/>
    <connection from="809" to="1002" fromLane="1" toLane="1" via=":808_3_0" dir="r" state="s"/>
    <connection from="809" to="988" fromLane="1" toLane="1" via=":808_4_0" dir="s" state="s"/>
    <connection from="809" to="988" fromLane="1" toLane="2" via=":808_4_1" dir="s" state="s"/>
    <connection from="9" to="28" fromLane="1" toLane="1" via=":8_0_0" tl="8" linkIndex="0" dir="r" state="o"/>
    <connection from="9" to="20" fromLane="1" toLane="1" via=":8_1_0" tl="8" linkIndex="1" dir="s" state="o"/>
    <connection from="9" to="26" fromLane="2" toLane="2" via=":8_2_0" tl="8" linkIndex="2" dir="L" state="o"/>
    <connection from="9" to="48" fromLane="2" toLane="1" via=":8_3_0" tl="8" linkIndex="3" dir="l" state="o"/>
    <connection from="920" to="1063" fromLane="1" toLane="1" via=":919_4_0" dir="L" state="M"/>
    <connection from="920" to="1049" fromLane="2" toLane="2" via=":919_5_0" dir="l" state="m"/>
    <connection from="925" to="1104" fromLane="1" toLane="1" via=":924_6_0" tl="924" linkIndex="6" dir="r" state="o"/>
    <connection from="925" to="1070" fromLane="1" toLane="1" via=":924_7_0" tl="924" linkIndex="7" dir="s" state="o"/>
    <connection from="925" to="1070" fromLane="2" toLane="2" via=":924_7_1" tl="924" linkIndex="8" dir="s" state="o"/>
    <connection from="925" to="1074" fromLane="2" toLane="1" via=":924_9_0" tl="924" linkIndex="9" dir="l" state="o"/>
    <connection from="955" to="-1610" fromLane="1" toLane="1" via=":954_1_0" dir="l" state="m"/>
    <connection from="955" to="-1610" fromLane="2" toLane="2" via=":954_1_1" dir="l" state="m"/>
    <connection from="964" to="1112" fromLane="1" toLane="1" via=":963_6_0" tl="963" linkIndex="6" dir="R" state="o"/>
    <connection from="964" to="1220" fromLane="1" toLane="1" via=":963_7_0" tl="963" linkIndex="7" dir="s" state="o"/>
    <connection from="964" to="1118" fromLane="2" toLane="1" via=":963_8_0" tl="963" linkIndex="8" dir="l" state="o"/>
    <connection from="986" to="1221" fromLane="1" toLane="1" via=":985_2_0" tl="985" linkIndex="2" dir="r" state="o"/>
    <connection from="986" to="1225" fromLane="1" toLane="1" via=":985_3_0" tl="985" linkIndex="3" dir="s" state="o"/>
    <connection from="986" to="1225" fromLane="2" toLane="2" via=":985_3_1" tl="985" linkIndex="4" dir="s" state="o"/>
    <connection from="988" to="1241" fromLane="1" toLane="1" via=":987_3_0" tl="987" linkIndex="3" dir="r" state="o"/>
    <connection from="988" to="1231" fromLane="1" toLane="1" via=":987_4_0" tl="987" linkIndex="4" dir="s" state="o"/>
    <connection from="988" to="1251" fromLane="2" toLane="1" via=":987_5_0" tl="987" linkIndex="5" dir="l" state="o"/>

    <connection from=":1_0" to="5" fromLane="0" toLane="1" via=":1_15_0" dir="r" state="m"/>
    <connection from=":1_15" to="5" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":1_1" to="9" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1_1" to="9" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1_3" to="3" fromLane="0" toLane="2" via=":1_16_0" dir="l" state="m"/>
    <connection from=":1_16" to="3" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":1_4" to="7" fromLane="0" toLane="1" via=":1_17_0" dir="r" state="m"/>
    <connection from=":1_17" to="7" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":1_5" to="5" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1_6" to="9" fromLane="0" toLane="2" via=":1_18_0" dir="l" state="m"/>
    <connection from=":1_18" to="9" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":1_7" to="3" fromLane="0" toLane="1" via=":1_19_0" dir="r" state="m"/>
    <connection from=":1_19" to="3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":1_8" to="7" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1_8" to="7" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1_10" to="5" fromLane="0" toLane="1" via=":1_20_0" dir="l" state="m"/>
    <connection from=":1_20" to="5" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":1_11" to="9" fromLane="0" toLane="1" via=":1_21_0" dir="r" state="m"/>
    <connection from=":1_21" to="9" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":1_12" to="3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1_12" to="3" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1_14" to="7" fromLane="0" toLane="2" via=":1_22_0" dir="l" state="m"/>
    <connection from=":1_22" to="7" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":1004_0" to="-1005" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1004_1" to="1356" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1004_1" to="1356" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1048_0" to="-1106" fromLane="0" toLane="1" via=":1048_15_0" dir="r" state="m"/>
    <connection from=":1048_15" to="-1106" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":1048_1" to="-1049" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1048_2" to="1466" fromLane="0" toLane="2" via=":1048_16_0" dir="l" state="m"/>
    <connection from=":1048_16" to="1466" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":1048_3" to="1502" fromLane="0" toLane="1" via=":1048_17_0" dir="r" state="m"/>
    <connection from=":1048_17" to="1502" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":1048_4" to="-1106" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1048_4" to="-1106" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1048_6" to="-1049" fromLane="0" toLane="1" via=":1048_18_0" dir="l" state="m"/>
    <connection from=":1048_18" to="-1049" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":1048_7" to="1466" fromLane="0" toLane="1" via=":1048_19_0" dir="r" state="m"/>
    <connection from=":1048_19" to="1466" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":1048_8" to="1502" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1048_8" to="1502" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1048_10" to="-1106" fromLane="0" toLane="2" via=":1048_20_0" dir="l" state="m"/>
    <connection from=":1048_20" to="-1106" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":1048_11" to="-1049" fromLane="0" toLane="1" via=":1048_21_0" dir="r" state="m"/>
    <connection from=":1048_21" to="-1049" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":1048_12" to="1466" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1048_12" to="1466" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1048_14" to="1502" fromLane="0" toLane="2" via=":1048_22_0" dir="l" state="m"/>
    <connection from=":1048_22" to="1502" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":1062_0" to="-1063" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":1062_1" to="1505" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":1062_2" to="1503" fromLane="0" toLane="1" via=":1062_6_0" dir="r" state="m"/>
    <connection from=":1062_6" to="1503" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":1062_3" to="-1063" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":1062_4" to="1505" fromLane="0" toLane="1" via=":1062_7_0" dir="r" state="m"/>
    <connection from=":1062_7" to="1505" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":1062_5" to="1503" fromLane="0" toLane="1" via=":1062_8_0" dir="l" state="m"/>
    <connection from=":1062_8" to="1503" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":1073_0" to="-1112" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1073_1" to="-1074" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1103_0" to="-1104" fromLane="0" toLane="1" via=":1103_24_0" dir="r" state="m"/>
    <connection from=":1103_24" to="-1104" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":1103_1" to="1610" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1103_1" to="1610" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1103_3" to="1660" fromLane="0" toLane="2" via=":1103_25_0" dir="L" state="m"/>
    <connection from=":1103_25" to="1660" fromLane="0" toLane="2" dir="L" state="m"/>
    <connection from=":1103_4" to="1614" fromLane="0" toLane="2" via=":1103_26_0" dir="l" state="m"/>
    <connection from=":1103_26" to="1614" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":1103_5" to="1644" fromLane="0" toLane="1" via=":1103_27_0" dir="r" state="m"/>
    <connection from=":1103_27" to="1644" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":1103_6" to="-1104" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1103_7" to="1610" fromLane="0" toLane="2" via=":1103_28_0" dir="L" state="m"/>
    <connection from=":1103_28" to="1610" fromLane="0" toLane="2" dir="L" state="m"/>
    <connection from=":1103_8" to="1660" fromLane="0" toLane="2" via=":1103_29_0" dir="l" state="m"/>
    <connection from=":1103_29" to="1660" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":1103_9" to="1614" fromLane="0" toLane="1" via=":1103_30_0" dir="r" state="m"/>
    <connection from=":1103_30" to="1614" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":1103_10" to="1644" fromLane="0" toLane="1" via=":1103_31_0" dir="R" state="m"/>
    <connection from=":1103_31" to="1644" fromLane="0" toLane="1" dir="R" state="m"/>
    <connection from=":1103_11" to="-1104" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1103_11" to="-1104" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1103_13" to="1610" fromLane="0" toLane="2" via=":1103_32_0" dir="l" state="m"/>
    <connection from=":1103_32" to="1610" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":1103_14" to="1660" fromLane="0" toLane="1" via=":1103_33_0" dir="r" state="m"/>
    <connection from=":1103_33" to="1660" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":1103_15" to="1614" fromLane="0" toLane="1" via=":1103_34_0" dir="R" state="m"/>
    <connection from=":1103_34" to="1614" fromLane="0" toLane="1" dir="R" state="m"/>
    <connection from=":1103_16" to="1644" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1103_17" to="-1104" fromLane="0" toLane="2" via=":1103_35_0" dir="l" state="m"/>
    <connection from=":1103_35" to="-1104" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":1103_18" to="1610" fromLane="0" toLane="1" via=":1103_36_0" dir="r" state="m"/>
    <connection from=":1103_36" to="1610" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":1103_19" to="1660" fromLane="0" toLane="1" via=":1103_37_0" dir="R" state="m"/>
    <connection from=":1103_37" to="1660" fromLane="0" toLane="1" dir="R" state="m"/>
    <connection from=":1103_19" to="1660" fromLane="1" toLane="2" via=":1103_37_1" dir="R" state="m"/>
    <connection from=":1103_37" to="1660" fromLane="1" toLane="2" dir="R" state="m"/>
    <connection from=":1103_21" to="1614" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1103_21" to="1614" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1103_23" to="1644" fromLane="0" toLane="1" via=":1103_38_0" dir="l" state="m"/>
    <connection from=":1103_38" to="1644" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":1117_0" to="-1221" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":1117_1" to="-1118" fromLane="0" toLane="1" via=":1117_3_0" dir="r" state="m"/>
    <connection from=":1117_3" to="-1118" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":1117_1" to="-1118" fromLane="1" toLane="2" via=":1117_3_1" dir="r" state="m"/>
    <connection from=":1117_3" to="-1118" fromLane="1" toLane="2" dir="r" state="m"/>
    <connection from=":116_0" to="163" fromLane="0" toLane="1" via=":116_7_0" dir="r" state="m"/>
    <connection from=":116_7" to="163" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":116_1" to="-117" fromLane="0" toLane="1" via=":116_8_0" dir="l" state="m"/>
    <connection from=":116_8" to="-117" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":116_1" to="-117" fromLane="1" toLane="2" via=":116_8_1" dir="l" state="m"/>
    <connection from=":116_8" to="-117" fromLane="1" toLane="2" dir="l" state="m"/>
    <connection from=":116_3" to="167" fromLane="0" toLane="1" via=":116_9_0" dir="r" state="m"/>
    <connection from=":116_9" to="167" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":116_4" to="163" fromLane="0" toLane="2" via=":116_10_0" dir="l" state="m"/>
    <connection from=":116_10" to="163" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":116_5" to="-117" fromLane="0" toLane="1" via=":116_11_0" dir="r" state="m"/>
    <connection from=":116_11" to="-117" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":116_6" to="167" fromLane="0" toLane="1" via=":116_12_0" dir="l" state="m"/>
    <connection from=":116_12" to="167" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":120_0" to="-121" fromLane="0" toLane="1" via=":120_14_0" dir="r" state="m"/>
    <connection from=":120_14" to="-121" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":120_1" to="310" fromLane="0" toLane="1" via=":120_15_0" dir="L" state="m"/>
    <connection from=":120_15" to="310" fromLane="0" toLane="1" dir="L" state="m"/>
    <connection from=":120_2" to="352" fromLane="0" toLane="2" via=":120_16_0" dir="l" state="m"/>
    <connection from=":120_16" to="352" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":120_3" to="-123" fromLane="0" toLane="1" via=":120_17_0" dir="r" state="m"/>
    <connection from=":120_17" to="-123" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":120_4" to="-121" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":120_4" to="-121" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":120_6" to="310" fromLane="0" toLane="1" via=":120_18_0" dir="l" state="m"/>
    <connection from=":120_18" to="310" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":120_7" to="352" fromLane="0" toLane="1" via=":120_19_0" dir="r" state="m"/>
    <connection from=":120_19" to="352" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":120_8" to="-123" fromLane="0" toLane="1" via=":120_20_0" dir="R" state="m"/>
    <connection from=":120_20" to="-123" fromLane="0" toLane="1" dir="R" state="m"/>
    <connection from=":120_9" to="-121" fromLane="0" toLane="2" via=":120_21_0" dir="l" state="m"/>
    <connection from=":120_21" to="-121" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":120_10" to="310" fromLane="0" toLane="1" via=":120_22_0" dir="r" state="m"/>
    <connection from=":120_22" to="310" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":120_11" to="352" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":120_11" to="352" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":120_13" to="-123" fromLane="0" toLane="1" via=":120_23_0" dir="l" state="m"/>
    <connection from=":120_23" to="-123" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":1224_0" to="1677" fromLane="0" toLane="1" via=":1224_8_0" dir="r" state="m"/>
    <connection from=":1224_8" to="1677" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":1224_1" to="-1225" fromLane="0" toLane="2" via=":1224_9_0" dir="l" state="m"/>
    <connection from=":1224_9" to="-1225" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":1224_2" to="1681" fromLane="0" toLane="1" via=":1224_10_0" dir="r" state="m"/>
    <connection from=":1224_10" to="1681" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":1224_3" to="1677" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1224_3" to="1677" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1224_5" to="-1225" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1224_5" to="-1225" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1224_7" to="1681" fromLane="0" toLane="1" via=":1224_11_0" dir="l" state="m"/>
    <connection from=":1224_11" to="1681" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":126_0" to="281" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":126_0" to="281" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":126_2" to="-127" fromLane="0" toLane="1" via=":126_7_0" dir="l" state="m"/>
    <connection from=":126_7" to="-127" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":126_3" to="273" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":126_4" to="281" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":126_5" to="-127" fromLane="0" toLane="1" via=":126_8_0" dir="r" state="m"/>
    <connection from=":126_8" to="-127" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":126_6" to="273" fromLane="0" toLane="2" dir="s" state="M"/>
    <connection from=":1465_0" to="-1466" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":1465_0" to="-1466" fromLane="1" toLane="2" dir="l" state="M"/>
    <connection from=":1465_2" to="-1503" fromLane="0" toLane="1" via=":1465_3_0" dir="r" state="m"/>
    <connection from=":1465_3" to="-1503" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":152_0" to="-153" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":152_1" to="-679" fromLane="0" toLane="2" via=":152_7_0" dir="l" state="m"/>
    <connection from=":152_7" to="-679" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":152_2" to="1106" fromLane="0" toLane="1" via=":152_8_0" dir="r" state="m"/>
    <connection from=":152_8" to="1106" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":152_3" to="-153" fromLane="0" toLane="1" via=":152_9_0" dir="l" state="m"/>
    <connection from=":152_9" to="-153" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":152_4" to="-679" fromLane="0" toLane="1" via=":152_10_0" dir="r" state="m"/>
    <connection from=":152_10" to="-679" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":152_5" to="1106" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":152_5" to="1106" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":162_0" to="288" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":162_1" to="-163" fromLane="0" toLane="2" via=":162_8_0" dir="l" state="m"/>
    <connection from=":162_8" to="-163" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":162_2" to="290" fromLane="0" toLane="1" via=":162_9_0" dir="r" state="m"/>
    <connection from=":162_9" to="290" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":162_2" to="290" fromLane="1" toLane="2" via=":162_9_1" dir="r" state="m"/>
    <connection from=":162_9" to="290" fromLane="1" toLane="2" dir="r" state="m"/>
    <connection from=":162_4" to="288" fromLane="0" toLane="1" via=":162_10_0" dir="l" state="m"/>
    <connection from=":162_10" to="288" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":162_5" to="-163" fromLane="0" toLane="1" via=":162_11_0" dir="r" state="m"/>
    <connection from=":162_11" to="-163" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":162_6" to="290" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":162_6" to="290" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":166_0" to="305" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":166_1" to="-167" fromLane="0" toLane="2" via=":166_6_0" dir="l" state="m"/>
    <connection from=":166_6" to="-167" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":166_2" to="291" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":166_3" to="305" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":166_4" to="-167" fromLane="0" toLane="1" via=":166_7_0" dir="r" state="m"/>
    <connection from=":166_7" to="-167" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":166_5" to="291" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1671_0" to="-1673" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":1671_1" to="-1672" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":19_0" to="-158" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":19_0" to="-158" fromLane="1" toLane="2" dir="r" state="M"/>
    <connection from=":19_2" to="-20" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":19_2" to="-20" fromLane="1" toLane="2" dir="l" state="M"/>
    <connection from=":2_0" to="-3" fromLane="0" toLane="1" via=":2_7_0" dir="r" state="m"/>
    <connection from=":2_7" to="-3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":2_1" to="-118" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":2_2" to="121" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":2_2" to="121" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":2_4" to="-3" fromLane="0" toLane="2" via=":2_8_0" dir="l" state="m"/>
    <connection from=":2_8" to="-3" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":2_5" to="-118" fromLane="0" toLane="1" via=":2_9_0" dir="r" state="m"/>
    <connection from=":2_9" to="-118" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":2_6" to="121" fromLane="0" toLane="2" via=":2_10_0" dir="l" state="m"/>
    <connection from=":2_10" to="121" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":27_0" to="63" fromLane="0" toLane="1" via=":27_14_0" dir="r" state="m"/>
    <connection from=":27_14" to="63" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":27_1" to="65" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":27_1" to="65" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":27_3" to="-28" fromLane="0" toLane="2" via=":27_15_0" dir="l" state="m"/>
    <connection from=":27_15" to="-28" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":27_4" to="117" fromLane="0" toLane="1" via=":27_16_0" dir="r" state="m"/>
    <connection from=":27_16" to="117" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":27_5" to="63" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":27_6" to="65" fromLane="0" toLane="2" via=":27_17_0" dir="l" state="m"/>
    <connection from=":27_17" to="65" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":27_7" to="-28" fromLane="0" toLane="1" via=":27_18_0" dir="r" state="m"/>
    <connection from=":27_18" to="-28" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":27_8" to="117" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":27_9" to="63" fromLane="0" toLane="1" via=":27_19_0" dir="l" state="m"/>
    <connection from=":27_19" to="63" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":27_10" to="65" fromLane="0" toLane="1" via=":27_20_0" dir="r" state="m"/>
    <connection from=":27_20" to="65" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":27_11" to="-28" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":27_11" to="-28" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":27_13" to="117" fromLane="0" toLane="1" via=":27_21_0" dir="l" state="m"/>
    <connection from=":27_21" to="117" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":280_0" to="-281" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":280_1" to="460" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":280_1" to="460" fromLane="1" toLane="2" via=":280_3_0" dir="r" state="m"/>
    <connection from=":280_3" to="460" fromLane="0" toLane="2" dir="r" state="m"/>
    <connection from=":289_0" to="574" fromLane="0" toLane="1" via=":289_6_0" dir="r" state="m"/>
    <connection from=":289_6" to="574" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":289_1" to="-290" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":289_2" to="570" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":289_3" to="574" fromLane="0" toLane="2" via=":289_7_0" dir="l" state="m"/>
    <connection from=":289_7" to="574" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":289_4" to="-290" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":289_5" to="570" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":309_0" to="-310" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":309_1" to="1023" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":309_2" to="1005" fromLane="0" toLane="1" via=":309_7_0" dir="r" state="m"/>
    <connection from=":309_7" to="1005" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":309_3" to="-310" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":309_3" to="-310" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":309_5" to="1023" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":309_6" to="1005" fromLane="0" toLane="1" via=":309_8_0" dir="l" state="m"/>
    <connection from=":309_8" to="1005" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":351_0" to="-352" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":351_0" to="-352" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":351_2" to="920" fromLane="0" toLane="2" via=":351_7_0" dir="l" state="m"/>
    <connection from=":351_7" to="920" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":351_3" to="679" fromLane="0" toLane="1" via=":351_8_0" dir="r" state="m"/>
    <connection from=":351_8" to="679" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":351_4" to="-352" fromLane="0" toLane="2" via=":351_9_0" dir="l" state="m"/>
    <connection from=":351_9" to="-352" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":351_5" to="920" fromLane="0" toLane="1" via=":351_10_0" dir="r" state="m"/>
    <connection from=":351_10" to="920" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":351_6" to="679" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":459_0" to="682" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":459_1" to="-460" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":459_2" to="696" fromLane="0" toLane="1" via=":459_7_0" dir="r" state="m"/>
    <connection from=":459_7" to="696" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":459_3" to="682" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":459_3" to="682" fromLane="1" toLane="2" dir="l" state="M"/>
    <connection from=":459_5" to="-460" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":459_6" to="696" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":47_0" to="-48" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":47_1" to="118" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":53_0" to="-54" fromLane="0" toLane="1" via=":53_14_0" dir="r" state="m"/>
    <connection from=":53_14" to="-54" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":53_1" to="123" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":53_1" to="123" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":53_3" to="153" fromLane="0" toLane="2" via=":53_15_0" dir="l" state="m"/>
    <connection from=":53_15" to="153" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":53_4" to="127" fromLane="0" toLane="1" via=":53_16_0" dir="r" state="m"/>
    <connection from=":53_16" to="127" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":53_5" to="-54" fromLane="0" toLane="2" via=":53_17_0" dir="L" state="m"/>
    <connection from=":53_17" to="-54" fromLane="0" toLane="2" dir="L" state="m"/>
    <connection from=":53_6" to="123" fromLane="0" toLane="2" via=":53_18_0" dir="l" state="m"/>
    <connection from=":53_18" to="123" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":53_7" to="153" fromLane="0" toLane="1" via=":53_19_0" dir="r" state="m"/>
    <connection from=":53_19" to="153" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":53_8" to="127" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":53_9" to="-54" fromLane="0" toLane="2" via=":53_20_0" dir="l" state="m"/>
    <connection from=":53_20" to="-54" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":53_10" to="123" fromLane="0" toLane="1" via=":53_21_0" dir="r" state="m"/>
    <connection from=":53_21" to="123" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":53_11" to="153" fromLane="0" toLane="1" via=":53_22_0" dir="R" state="m"/>
    <connection from=":53_22" to="153" fromLane="0" toLane="1" dir="R" state="m"/>
    <connection from=":53_11" to="153" fromLane="1" toLane="2" via=":53_22_1" dir="R" state="m"/>
    <connection from=":53_22" to="153" fromLane="1" toLane="2" dir="R" state="m"/>
    <connection from=":53_13" to="127" fromLane="0" toLane="1" via=":53_23_0" dir="l" state="m"/>
    <connection from=":53_23" to="127" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":569_0" to="804" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":569_0" to="804" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":569_2" to="-570" fromLane="0" toLane="1" via=":569_7_0" dir="l" state="m"/>
    <connection from=":569_7" to="-570" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":569_3" to="-682" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":569_4" to="804" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":569_5" to="-570" fromLane="0" toLane="1" via=":569_8_0" dir="r" state="m"/>
    <connection from=":569_8" to="-570" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":569_6" to="-682" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":573_0" to="809" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":573_1" to="-574" fromLane="0" toLane="1" via=":573_6_0" dir="l" state="m"/>
    <connection from=":573_6" to="-574" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":573_2" to="805" fromLane="0" toLane="1" via=":573_7_0" dir="r" state="m"/>
    <connection from=":573_7" to="805" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":573_3" to="809" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":573_4" to="-574" fromLane="0" toLane="1" via=":573_8_0" dir="R" state="m"/>
    <connection from=":573_8" to="-574" fromLane="0" toLane="1" dir="R" state="m"/>
    <connection from=":573_5" to="805" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":6_0" to="-291" fromLane="0" toLane="1" via=":6_8_0" dir="r" state="m"/>
    <connection from=":6_8" to="-291" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":6_1" to="-7" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":6_1" to="-7" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":6_3" to="54" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":6_3" to="54" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":6_5" to="-291" fromLane="0" toLane="1" via=":6_9_0" dir="l" state="m"/>
    <connection from=":6_9" to="-291" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":6_6" to="-7" fromLane="0" toLane="1" via=":6_10_0" dir="r" state="m"/>
    <connection from=":6_10" to="-7" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":6_7" to="54" fromLane="0" toLane="2" via=":6_11_0" dir="l" state="m"/>
    <connection from=":6_11" to="54" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":62_0" to="1672" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":62_1" to="-63" fromLane="0" toLane="2" via=":62_6_0" dir="l" state="m"/>
    <connection from=":62_6" to="-63" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":62_2" to="-288" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":62_3" to="1672" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":62_4" to="-63" fromLane="0" toLane="1" via=":62_7_0" dir="r" state="m"/>
    <connection from=":62_7" to="-63" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":62_5" to="-288" fromLane="0" toLane="2" dir="s" state="M"/>
    <connection from=":64_0" to="1673" fromLane="0" toLane="1" via=":64_6_0" dir="r" state="m"/>
    <connection from=":64_6" to="1673" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":64_1" to="158" fromLane="0" toLane="1" via=":64_7_0" dir="l" state="m"/>
    <connection from=":64_7" to="158" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":64_2" to="-65" fromLane="0" toLane="1" via=":64_8_0" dir="r" state="m"/>
    <connection from=":64_8" to="-65" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":64_3" to="1673" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":64_4" to="158" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":64_5" to="-65" fromLane="0" toLane="2" via=":64_9_0" dir="l" state="m"/>
    <connection from=":64_9" to="-65" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":695_0" to="-696" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":695_1" to="955" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":695_2" to="925" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":695_3" to="-696" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":695_4" to="955" fromLane="0" toLane="1" via=":695_7_0" dir="r" state="m"/>
    <connection from=":695_7" to="955" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":695_5" to="925" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":695_5" to="925" fromLane="1" toLane="2" dir="l" state="M"/>
    <connection from=":8_0" to="28" fromLane="0" toLane="1" via=":8_22_0" dir="r" state="m"/>
    <connection from=":8_22" to="28" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":8_1" to="20" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":8_2" to="26" fromLane="0" toLane="2" via=":8_23_0" dir="L" state="m"/>
    <connection from=":8_23" to="26" fromLane="0" toLane="2" dir="L" state="m"/>
    <connection from=":8_3" to="48" fromLane="0" toLane="1" via=":8_24_0" dir="l" state="m"/>
    <connection from=":8_24" to="48" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":8_4" to="-9" fromLane="0" toLane="1" via=":8_25_0" dir="r" state="m"/>
    <connection from=":8_25" to="-9" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":8_5" to="28" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":8_6" to="20" fromLane="0" toLane="1" via=":8_26_0" dir="L" state="m"/>
    <connection from=":8_26" to="20" fromLane="0" toLane="1" dir="L" state="m"/>
    <connection from=":8_7" to="26" fromLane="0" toLane="2" via=":8_27_0" dir="l" state="m"/>
    <connection from=":8_27" to="26" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":8_8" to="48" fromLane="0" toLane="1" via=":8_28_0" dir="r" state="m"/>
    <connection from=":8_28" to="48" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":8_9" to="-9" fromLane="0" toLane="1" via=":8_29_0" dir="R" state="m"/>
    <connection from=":8_29" to="-9" fromLane="0" toLane="1" dir="R" state="m"/>
    <connection from=":8_10" to="28" fromLane="0" toLane="2" dir="s" state="M"/>
    <connection from=":8_11" to="20" fromLane="0" toLane="1" via=":8_30_0" dir="l" state="m"/>
    <connection from=":8_30" to="20" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":8_12" to="26" fromLane="0" toLane="1" via=":8_31_0" dir="r" state="m"/>
    <connection from=":8_31" to="26" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":8_13" to="48" fromLane="0" toLane="1" via=":8_32_0" dir="R" state="m"/>
    <connection from=":8_32" to="48" fromLane="0" toLane="1" dir="R" state="m"/>
    <connection from=":8_14" to="-9" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":8_14" to="-9" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":8_16" to="28" fromLane="0" toLane="2" via=":8_33_0" dir="l" state="m"/>
    <connection from=":8_33" to="28" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":8_17" to="20" fromLane="0" toLane="1" via=":8_34_0" dir="r" state="m"/>
    <connection from=":8_34" to="20" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":8_18" to="26" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":8_18" to="26" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":8_20" to="48" fromLane="0" toLane="1" via=":8_35_0" dir="L" state="m"/>
    <connection from=":8_35" to="48" fromLane="0" toLane="1" dir="L" state="m"/>
    <connection from=":8_21" to="-9" fromLane="0" toLane="2" via=":8_36_0" dir="l" state="m"/>
    <connection from=":8_36" to="-9" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":803_0" to="986" fromLane="0" toLane="1" via=":803_14_0" dir="r" state="m"/>
    <connection from=":803_14" to="986" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":803_1" to="-805" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":803_2" to="-804" fromLane="0" toLane="1" via=":803_15_0" dir="l" state="m"/>
    <connection from=":803_15" to="-804" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":803_3" to="964" fromLane="0" toLane="1" via=":803_16_0" dir="r" state="m"/>
    <connection from=":803_16" to="964" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":803_4" to="986" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":803_4" to="986" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":803_6" to="-805" fromLane="0" toLane="1" via=":803_17_0" dir="l" state="m"/>
    <connection from=":803_17" to="-805" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":803_7" to="-804" fromLane="0" toLane="1" via=":803_18_0" dir="r" state="m"/>
    <connection from=":803_18" to="-804" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":803_8" to="964" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":803_8" to="964" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":803_10" to="986" fromLane="0" toLane="2" via=":803_19_0" dir="l" state="m"/>
    <connection from=":803_19" to="986" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":803_11" to="-805" fromLane="0" toLane="1" via=":803_20_0" dir="r" state="m"/>
    <connection from=":803_20" to="-805" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":803_12" to="-804" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":803_13" to="964" fromLane="0" toLane="2" via=":803_21_0" dir="l" state="m"/>
    <connection from=":803_21" to="964" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":808_0" to="988" fromLane="0" toLane="1" via=":808_9_0" dir="r" state="m"/>
    <connection from=":808_9" to="988" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":808_1" to="-809" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":808_1" to="-809" fromLane="1" toLane="2" dir="l" state="M"/>
    <connection from=":808_3" to="1002" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":808_4" to="988" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":808_4" to="988" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":808_6" to="-809" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":808_6" to="-809" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":808_8" to="1002" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":919_0" to="-920" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":919_1" to="1063" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":919_2" to="1049" fromLane="0" toLane="1" via=":919_6_0" dir="r" state="m"/>
    <connection from=":919_6" to="1049" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":919_3" to="-920" fromLane="0" toLane="2" via=":919_7_0" dir="R" state="m"/>
    <connection from=":919_7" to="-920" fromLane="0" toLane="2" dir="R" state="m"/>
    <connection from=":919_4" to="1063" fromLane="0" toLane="1" dir="L" state="M"/>
    <connection from=":919_5" to="1049" fromLane="0" toLane="2" via=":919_8_0" dir="l" state="m"/>
    <connection from=":919_8" to="1049" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":924_0" to="1074" fromLane="0" toLane="1" via=":924_14_0" dir="r" state="m"/>
    <connection from=":924_14" to="1074" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":924_1" to="-925" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":924_2" to="1104" fromLane="0" toLane="2" via=":924_15_0" dir="l" state="m"/>
    <connection from=":924_15" to="1104" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":924_3" to="1070" fromLane="0" toLane="1" via=":924_16_0" dir="r" state="m"/>
    <connection from=":924_16" to="1070" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":924_4" to="1074" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":924_5" to="-925" fromLane="0" toLane="1" via=":924_17_0" dir="l" state="m"/>
    <connection from=":924_17" to="-925" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":924_6" to="1104" fromLane="0" toLane="1" via=":924_18_0" dir="r" state="m"/>
    <connection from=":924_18" to="1104" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":924_7" to="1070" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":924_7" to="1070" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":924_9" to="1074" fromLane="0" toLane="1" via=":924_19_0" dir="l" state="m"/>
    <connection from=":924_19" to="1074" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":924_10" to="-925" fromLane="0" toLane="1" via=":924_20_0" dir="r" state="m"/>
    <connection from=":924_20" to="-925" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":924_11" to="1104" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":924_11" to="1104" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":924_13" to="1070" fromLane="0" toLane="2" via=":924_21_0" dir="l" state="m"/>
    <connection from=":924_21" to="1070" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":954_0" to="-955" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":954_1" to="-1610" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":954_1" to="-1610" fromLane="1" toLane="2" dir="l" state="M"/>
    <connection from=":963_0" to="1118" fromLane="0" toLane="1" via=":963_13_0" dir="r" state="m"/>
    <connection from=":963_13" to="1118" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":963_1" to="-964" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":963_2" to="1112" fromLane="0" toLane="2" via=":963_14_0" dir="l" state="m"/>
    <connection from=":963_14" to="1112" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":963_3" to="1220" fromLane="0" toLane="1" via=":963_15_0" dir="r" state="m"/>
    <connection from=":963_15" to="1220" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":963_4" to="1118" fromLane="0" toLane="1" via=":963_16_0" dir="R" state="m"/>
    <connection from=":963_16" to="1118" fromLane="0" toLane="1" dir="R" state="m"/>
    <connection from=":963_5" to="-964" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":963_6" to="1112" fromLane="0" toLane="1" via=":963_17_0" dir="R" state="m"/>
    <connection from=":963_17" to="1112" fromLane="0" toLane="1" dir="R" state="m"/>
    <connection from=":963_7" to="1220" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":963_8" to="1118" fromLane="0" toLane="1" via=":963_18_0" dir="l" state="m"/>
    <connection from=":963_18" to="1118" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":963_9" to="-964" fromLane="0" toLane="1" via=":963_19_0" dir="r" state="m"/>
    <connection from=":963_19" to="-964" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":963_10" to="1112" fromLane="0" toLane="1" via=":963_20_0" dir="L" state="m"/>
    <connection from=":963_20" to="1112" fromLane="0" toLane="1" dir="L" state="m"/>
    <connection from=":963_10" to="1112" fromLane="1" toLane="2" via=":963_20_1" dir="L" state="m"/>
    <connection from=":963_20" to="1112" fromLane="1" toLane="2" dir="L" state="m"/>
    <connection from=":963_12" to="1220" fromLane="0" toLane="1" via=":963_21_0" dir="l" state="m"/>
    <connection from=":963_21" to="1220" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":985_0" to="1225" fromLane="0" toLane="1" via=":985_7_0" dir="r" state="m"/>
    <connection from=":985_7" to="1225" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":985_1" to="-986" fromLane="0" toLane="1" via=":985_8_0" dir="l" state="m"/>
    <connection from=":985_8" to="-986" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":985_2" to="1221" fromLane="0" toLane="1" via=":985_9_0" dir="r" state="m"/>
    <connection from=":985_9" to="1221" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":985_3" to="1225" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":985_3" to="1225" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":985_5" to="-986" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":985_6" to="1221" fromLane="0" toLane="1" via=":985_10_0" dir="l" state="m"/>
    <connection from=":985_10" to="1221" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":987_0" to="1231" fromLane="0" toLane="1" via=":987_12_0" dir="r" state="m"/>
    <connection from=":987_12" to="1231" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":987_1" to="1251" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":987_2" to="-988" fromLane="0" toLane="1" via=":987_13_0" dir="l" state="m"/>
    <connection from=":987_13" to="-988" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":987_3" to="1241" fromLane="0" toLane="1" via=":987_14_0" dir="r" state="m"/>
    <connection from=":987_14" to="1241" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":987_4" to="1231" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":987_5" to="1251" fromLane="0" toLane="1" via=":987_15_0" dir="l" state="m"/>
    <connection from=":987_15" to="1251" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":987_6" to="-988" fromLane="0" toLane="1" via=":987_16_0" dir="r" state="m"/>
    <connection from=":987_16" to="-988" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":987_7" to="1241" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":987_8" to="1231" fromLane="0" toLane="1" via=":987_17_0" dir="l" state="m"/>
    <connection from=":987_17" to="1231" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":987_9" to="1251" fromLane="0" toLane="1" via=":987_18_0" dir="r" state="m"/>
    <connection from=":987_18" to="1251" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":987_10" to="-988" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":987_11" to="1241" fromLane="0" toLane="1" via=":987_19_0" dir="l" state="m"/>
    <connection from=":987_19" to="1241" fromLane="0" toLane="1" dir="l" state="m"/>

    <connection from=":1_c0" to=":1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1_c1" to=":1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1_c2" to=":1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1_c3" to=":1_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1_w0" to=":1_c3" fromLane="0" toLane="0" tl="1" linkIndex="18" dir="s" state="M"/>
    <connection from=":1_w0" to="5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-7" to=":1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1_w1" to=":1_c0" fromLane="0" toLane="0" tl="1" linkIndex="15" dir="s" state="M"/>
    <connection from=":1_w1" to="7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-3" to=":1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1_w2" to=":1_c1" fromLane="0" toLane="0" tl="1" linkIndex="16" dir="s" state="M"/>
    <connection from=":1_w2" to="3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-9" to=":1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1_w3" to=":1_c2" fromLane="0" toLane="0" tl="1" linkIndex="17" dir="s" state="M"/>
    <connection from=":1_w3" to="9" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-5" to=":1_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1001_w0" to="-1002" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1002" to=":1001_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1004_c0" to=":1004_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1004_w0" to="-1005" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1356" to=":1004_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1004_w1" to=":1004_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1004_w1" to="1356" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1005" to=":1004_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1022_w0" to="-1023" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1023" to=":1022_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1048_c0" to=":1048_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1048_c1" to=":1048_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1048_c2" to=":1048_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1048_c3" to=":1048_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1048_w0" to=":1048_c3" fromLane="0" toLane="0" tl="1048" linkIndex="18" dir="s" state="M"/>
    <connection from=":1048_w0" to="-1106" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1502" to=":1048_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1048_w1" to=":1048_c0" fromLane="0" toLane="0" tl="1048" linkIndex="15" dir="s" state="M"/>
    <connection from=":1048_w1" to="1502" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1466" to=":1048_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1048_w2" to=":1048_c1" fromLane="0" toLane="0" tl="1048" linkIndex="16" dir="s" state="M"/>
    <connection from=":1048_w2" to="1466" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1049" to=":1048_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1048_w3" to=":1048_c2" fromLane="0" toLane="0" tl="1048" linkIndex="17" dir="s" state="M"/>
    <connection from=":1048_w3" to="-1049" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1106" to=":1048_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1062_c0" to=":1062_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1062_c1" to=":1062_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1062_c2" to=":1062_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1062_w0" to=":1062_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1062_w0" to="-1063" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1503" to=":1062_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1062_w1" to=":1062_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1062_w1" to="1503" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1505" to=":1062_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1062_w2" to=":1062_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1062_w2" to="1505" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1063" to=":1062_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1069_w0" to="-1070" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1070" to=":1069_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1073_c0" to=":1073_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1073_w0" to="-1112" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1074" to=":1073_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1073_w1" to=":1073_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1073_w1" to="-1074" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1112" to=":1073_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1103_c0" to=":1103_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1103_c1" to=":1103_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1103_c2" to=":1103_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1103_c3" to=":1103_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1103_c4" to=":1103_w4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1103_w0" to=":1103_c4" fromLane="0" toLane="0" tl="1103" linkIndex="28" dir="s" state="M"/>
    <connection from=":1103_w0" to="-1104" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1644" to=":1103_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1103_w1" to=":1103_c0" fromLane="0" toLane="0" tl="1103" linkIndex="24" dir="s" state="M"/>
    <connection from=":1103_w1" to="1644" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1614" to=":1103_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1103_w2" to=":1103_c1" fromLane="0" toLane="0" tl="1103" linkIndex="25" dir="s" state="M"/>
    <connection from=":1103_w2" to="1614" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1660" to=":1103_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1103_w3" to=":1103_c2" fromLane="0" toLane="0" tl="1103" linkIndex="26" dir="s" state="M"/>
    <connection from=":1103_w3" to="1660" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1610" to=":1103_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1103_w4" to=":1103_c3" fromLane="0" toLane="0" tl="1103" linkIndex="27" dir="s" state="M"/>
    <connection from=":1103_w4" to="1610" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1104" to=":1103_w4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1117_c0" to=":1117_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1117_w0" to="-1221" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1118" to=":1117_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1117_w1" to=":1117_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1117_w1" to="-1118" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1221" to=":1117_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":116_c0" to=":116_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":116_c1" to=":116_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":116_c2" to=":116_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":116_w0" to=":116_c2" fromLane="0" toLane="0" tl="116" linkIndex="9" dir="s" state="M"/>
    <connection from=":116_w0" to="163" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-167" to=":116_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":116_w1" to=":116_c0" fromLane="0" toLane="0" tl="116" linkIndex="7" dir="s" state="M"/>
    <connection from=":116_w1" to="167" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="117" to=":116_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":116_w2" to=":116_c1" fromLane="0" toLane="0" tl="116" linkIndex="8" dir="s" state="M"/>
    <connection from=":116_w2" to="-117" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-163" to=":116_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":120_c0" to=":120_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":120_c1" to=":120_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":120_c2" to=":120_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":120_c3" to=":120_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":120_w0" to=":120_c3" fromLane="0" toLane="0" tl="120" linkIndex="17" dir="s" state="M"/>
    <connection from=":120_w0" to="-121" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="123" to=":120_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":120_w1" to=":120_c0" fromLane="0" toLane="0" tl="120" linkIndex="14" dir="s" state="M"/>
    <connection from=":120_w1" to="-123" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-352" to=":120_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":120_w2" to=":120_c1" fromLane="0" toLane="0" tl="120" linkIndex="15" dir="s" state="M"/>
    <connection from=":120_w2" to="352" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-310" to=":120_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":120_w3" to=":120_c2" fromLane="0" toLane="0" tl="120" linkIndex="16" dir="s" state="M"/>
    <connection from=":120_w3" to="310" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="121" to=":120_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1219_w0" to="-1220" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1220" to=":1219_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1224_c0" to=":1224_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1224_c1" to=":1224_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1224_c2" to=":1224_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1224_w0" to=":1224_c2" fromLane="0" toLane="0" tl="1224" linkIndex="10" dir="s" state="M"/>
    <connection from=":1224_w0" to="1677" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1681" to=":1224_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1224_w1" to=":1224_c0" fromLane="0" toLane="0" tl="1224" linkIndex="8" dir="s" state="M"/>
    <connection from=":1224_w1" to="1681" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1225" to=":1224_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1224_w2" to=":1224_c1" fromLane="0" toLane="0" tl="1224" linkIndex="9" dir="s" state="M"/>
    <connection from=":1224_w2" to="-1225" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1677" to=":1224_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1230_w0" to="-1231" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1231" to=":1230_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1240_w0" to="-1241" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1241" to=":1240_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1250_w0" to="-1251" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1251" to=":1250_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":126_c0" to=":126_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":126_c1" to=":126_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":126_c2" to=":126_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":126_w0" to=":126_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":126_w0" to="281" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-273" to=":126_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":126_w1" to=":126_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":126_w1" to="273" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="127" to=":126_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":126_w2" to=":126_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":126_w2" to="-127" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-281" to=":126_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1355_w0" to="-1356" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1356" to=":1355_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1465_c0" to=":1465_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1465_w0" to="-1466" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1503" to=":1465_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1465_w1" to=":1465_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1465_w1" to="-1503" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1466" to=":1465_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1501_w0" to="-1502" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1502" to=":1501_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1504_w0" to="-1505" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1505" to=":1504_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":152_c0" to=":152_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":152_c1" to=":152_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":152_c2" to=":152_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":152_w0" to=":152_c2" fromLane="0" toLane="0" tl="152" linkIndex="9" dir="s" state="M"/>
    <connection from=":152_w0" to="-153" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1106" to=":152_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":152_w1" to=":152_c0" fromLane="0" toLane="0" tl="152" linkIndex="7" dir="s" state="M"/>
    <connection from=":152_w1" to="1106" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="679" to=":152_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":152_w2" to=":152_c1" fromLane="0" toLane="0" tl="152" linkIndex="8" dir="s" state="M"/>
    <connection from=":152_w2" to="-679" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="153" to=":152_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1613_w0" to="-1614" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1614" to=":1613_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":162_c0" to=":162_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":162_c1" to=":162_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":162_c2" to=":162_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":162_w0" to=":162_c2" fromLane="0" toLane="0" tl="162" linkIndex="10" dir="s" state="M"/>
    <connection from=":162_w0" to="288" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-290" to=":162_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":162_w1" to=":162_c0" fromLane="0" toLane="0" tl="162" linkIndex="8" dir="s" state="M"/>
    <connection from=":162_w1" to="290" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="163" to=":162_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":162_w2" to=":162_c1" fromLane="0" toLane="0" tl="162" linkIndex="9" dir="s" state="M"/>
    <connection from=":162_w2" to="-163" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-288" to=":162_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1643_w0" to="-1644" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1644" to=":1643_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1659_w0" to="-1660" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1660" to=":1659_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":166_c0" to=":166_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":166_c1" to=":166_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":166_c2" to=":166_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":166_w0" to=":166_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":166_w0" to="305" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-291" to=":166_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":166_w1" to=":166_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":166_w1" to="291" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="167" to=":166_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":166_w2" to=":166_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":166_w2" to="-167" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-305" to=":166_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1671_c0" to=":1671_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1671_w0" to="-1673" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1672" to=":1671_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1671_w1" to=":1671_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1671_w1" to="-1672" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1673" to=":1671_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1676_w0" to="-1677" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1677" to=":1676_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1680_w0" to="-1681" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1681" to=":1680_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":19_c0" to=":19_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":19_w0" to="-158" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="20" to=":19_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":19_w1" to=":19_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":19_w1" to="-20" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="158" to=":19_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2_c0" to=":2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2_c1" to=":2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2_c2" to=":2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2_w0" to=":2_c2" fromLane="0" toLane="0" tl="2" linkIndex="9" dir="s" state="M"/>
    <connection from=":2_w0" to="-3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-121" to=":2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2_w1" to=":2_c0" fromLane="0" toLane="0" tl="2" linkIndex="7" dir="s" state="M"/>
    <connection from=":2_w1" to="121" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="118" to=":2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2_w2" to=":2_c1" fromLane="0" toLane="0" tl="2" linkIndex="8" dir="s" state="M"/>
    <connection from=":2_w2" to="-118" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="3" to=":2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":25_w0" to="-26" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="26" to=":25_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":27_c0" to=":27_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":27_c1" to=":27_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":27_c2" to=":27_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":27_c3" to=":27_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":27_w0" to=":27_c3" fromLane="0" toLane="0" tl="27" linkIndex="17" dir="s" state="M"/>
    <connection from=":27_w0" to="63" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-117" to=":27_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":27_w1" to=":27_c0" fromLane="0" toLane="0" tl="27" linkIndex="14" dir="s" state="M"/>
    <connection from=":27_w1" to="117" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="28" to=":27_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":27_w2" to=":27_c1" fromLane="0" toLane="0" tl="27" linkIndex="15" dir="s" state="M"/>
    <connection from=":27_w2" to="-28" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-65" to=":27_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":27_w3" to=":27_c2" fromLane="0" toLane="0" tl="27" linkIndex="16" dir="s" state="M"/>
    <connection from=":27_w3" to="65" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-63" to=":27_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":272_w0" to="-273" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="273" to=":272_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":280_c0" to=":280_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":280_w0" to="-281" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-460" to=":280_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":280_w1" to=":280_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":280_w1" to="460" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="281" to=":280_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":289_c0" to=":289_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":289_c1" to=":289_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":289_c2" to=":289_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":289_w0" to=":289_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":289_w0" to="574" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-570" to=":289_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":289_w1" to=":289_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":289_w1" to="570" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="290" to=":289_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":289_w2" to=":289_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":289_w2" to="-290" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-574" to=":289_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":304_w0" to="-305" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="305" to=":304_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":309_c0" to=":309_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":309_c1" to=":309_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":309_c2" to=":309_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":309_w0" to=":309_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":309_w0" to="-310" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1005" to=":309_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":309_w1" to=":309_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":309_w1" to="1005" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1023" to=":309_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":309_w2" to=":309_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":309_w2" to="1023" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="310" to=":309_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":351_c0" to=":351_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":351_c1" to=":351_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":351_c2" to=":351_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":351_w0" to=":351_c2" fromLane="0" toLane="0" tl="351" linkIndex="9" dir="s" state="M"/>
    <connection from=":351_w0" to="-352" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-679" to=":351_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":351_w1" to=":351_c0" fromLane="0" toLane="0" tl="351" linkIndex="7" dir="s" state="M"/>
    <connection from=":351_w1" to="679" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-920" to=":351_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":351_w2" to=":351_c1" fromLane="0" toLane="0" tl="351" linkIndex="8" dir="s" state="M"/>
    <connection from=":351_w2" to="920" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="352" to=":351_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":4_w0" to="-5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="5" to=":4_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":459_c0" to=":459_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":459_c1" to=":459_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":459_c2" to=":459_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":459_w0" to=":459_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":459_w0" to="682" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-696" to=":459_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":459_w1" to=":459_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":459_w1" to="696" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="460" to=":459_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":459_w2" to=":459_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":459_w2" to="-460" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-682" to=":459_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":47_c0" to=":47_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":47_w0" to="-48" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-118" to=":47_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":47_w1" to=":47_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":47_w1" to="118" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="48" to=":47_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":53_c0" to=":53_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":53_c1" to=":53_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":53_c2" to=":53_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":53_c3" to=":53_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":53_w0" to=":53_c3" fromLane="0" toLane="0" tl="53" linkIndex="17" dir="s" state="M"/>
    <connection from=":53_w0" to="-54" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-127" to=":53_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":53_w1" to=":53_c0" fromLane="0" toLane="0" tl="53" linkIndex="14" dir="s" state="M"/>
    <connection from=":53_w1" to="127" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-153" to=":53_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":53_w2" to=":53_c1" fromLane="0" toLane="0" tl="53" linkIndex="15" dir="s" state="M"/>
    <connection from=":53_w2" to="153" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-123" to=":53_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":53_w3" to=":53_c2" fromLane="0" toLane="0" tl="53" linkIndex="16" dir="s" state="M"/>
    <connection from=":53_w3" to="123" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="54" to=":53_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":569_c0" to=":569_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":569_c1" to=":569_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":569_c2" to=":569_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":569_w0" to=":569_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":569_w0" to="804" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="682" to=":569_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":569_w1" to=":569_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":569_w1" to="-682" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="570" to=":569_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":569_w2" to=":569_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":569_w2" to="-570" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-804" to=":569_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":573_c0" to=":573_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":573_c1" to=":573_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":573_c2" to=":573_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":573_w0" to=":573_c2" fromLane="0" toLane="0" tl="573" linkIndex="8" dir="s" state="M"/>
    <connection from=":573_w0" to="809" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-805" to=":573_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":573_w1" to=":573_c0" fromLane="0" toLane="0" tl="573" linkIndex="6" dir="s" state="M"/>
    <connection from=":573_w1" to="805" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="574" to=":573_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":573_w2" to=":573_c1" fromLane="0" toLane="0" tl="573" linkIndex="7" dir="s" state="M"/>
    <connection from=":573_w2" to="-574" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-809" to=":573_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":6_c0" to=":6_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":6_c1" to=":6_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":6_c2" to=":6_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":6_w0" to=":6_c2" fromLane="0" toLane="0" tl="6" linkIndex="10" dir="s" state="M"/>
    <connection from=":6_w0" to="-291" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-54" to=":6_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":6_w1" to=":6_c0" fromLane="0" toLane="0" tl="6" linkIndex="8" dir="s" state="M"/>
    <connection from=":6_w1" to="54" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="7" to=":6_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":6_w2" to=":6_c1" fromLane="0" toLane="0" tl="6" linkIndex="9" dir="s" state="M"/>
    <connection from=":6_w2" to="-7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="291" to=":6_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":62_c0" to=":62_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":62_c1" to=":62_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":62_c2" to=":62_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":62_w0" to=":62_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":62_w0" to="1672" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="288" to=":62_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":62_w1" to=":62_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":62_w1" to="-288" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="63" to=":62_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":62_w2" to=":62_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":62_w2" to="-63" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1672" to=":62_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":64_c0" to=":64_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":64_c1" to=":64_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":64_c2" to=":64_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":64_w0" to=":64_c2" fromLane="0" toLane="0" tl="64" linkIndex="8" dir="s" state="M"/>
    <connection from=":64_w0" to="1673" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="65" to=":64_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":64_w1" to=":64_c0" fromLane="0" toLane="0" tl="64" linkIndex="6" dir="s" state="M"/>
    <connection from=":64_w1" to="-65" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-158" to=":64_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":64_w2" to=":64_c1" fromLane="0" toLane="0" tl="64" linkIndex="7" dir="s" state="M"/>
    <connection from=":64_w2" to="158" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1673" to=":64_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":695_c0" to=":695_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":695_c1" to=":695_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":695_c2" to=":695_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":695_w0" to=":695_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":695_w0" to="-696" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-925" to=":695_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":695_w1" to=":695_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":695_w1" to="925" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-955" to=":695_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":695_w2" to=":695_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":695_w2" to="955" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="696" to=":695_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":8_c0" to=":8_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":8_c1" to=":8_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":8_c2" to=":8_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":8_c3" to=":8_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":8_c4" to=":8_w4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":8_w0" to=":8_c4" fromLane="0" toLane="0" tl="8" linkIndex="26" dir="s" state="M"/>
    <connection from=":8_w0" to="28" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="9" to=":8_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":8_w1" to=":8_c0" fromLane="0" toLane="0" tl="8" linkIndex="22" dir="s" state="M"/>
    <connection from=":8_w1" to="-9" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-48" to=":8_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":8_w2" to=":8_c1" fromLane="0" toLane="0" tl="8" linkIndex="23" dir="s" state="M"/>
    <connection from=":8_w2" to="48" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-26" to=":8_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":8_w3" to=":8_c2" fromLane="0" toLane="0" tl="8" linkIndex="24" dir="s" state="M"/>
    <connection from=":8_w3" to="26" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-20" to=":8_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":8_w4" to=":8_c3" fromLane="0" toLane="0" tl="8" linkIndex="25" dir="s" state="M"/>
    <connection from=":8_w4" to="20" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-28" to=":8_w4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":803_c0" to=":803_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":803_c1" to=":803_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":803_c2" to=":803_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":803_c3" to=":803_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":803_w0" to=":803_c3" fromLane="0" toLane="0" tl="803" linkIndex="17" dir="s" state="M"/>
    <connection from=":803_w0" to="986" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-964" to=":803_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":803_w1" to=":803_c0" fromLane="0" toLane="0" tl="803" linkIndex="14" dir="s" state="M"/>
    <connection from=":803_w1" to="964" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="804" to=":803_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":803_w2" to=":803_c1" fromLane="0" toLane="0" tl="803" linkIndex="15" dir="s" state="M"/>
    <connection from=":803_w2" to="-804" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="805" to=":803_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":803_w3" to=":803_c2" fromLane="0" toLane="0" tl="803" linkIndex="16" dir="s" state="M"/>
    <connection from=":803_w3" to="-805" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-986" to=":803_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":808_c0" to=":808_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":808_c1" to=":808_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":808_c2" to=":808_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":808_w0" to=":808_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":808_w0" to="988" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1002" to=":808_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":808_w1" to=":808_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":808_w1" to="1002" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="809" to=":808_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":808_w2" to=":808_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":808_w2" to="-809" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-988" to=":808_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":919_c0" to=":919_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":919_c1" to=":919_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":919_c2" to=":919_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":919_w0" to=":919_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":919_w0" to="-920" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1049" to=":919_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":919_w1" to=":919_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":919_w1" to="1049" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1063" to=":919_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":919_w2" to=":919_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":919_w2" to="1063" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="920" to=":919_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":924_c0" to=":924_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":924_c1" to=":924_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":924_c2" to=":924_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":924_c3" to=":924_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":924_w0" to=":924_c3" fromLane="0" toLane="0" tl="924" linkIndex="17" dir="s" state="M"/>
    <connection from=":924_w0" to="1074" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1070" to=":924_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":924_w1" to=":924_c0" fromLane="0" toLane="0" tl="924" linkIndex="14" dir="s" state="M"/>
    <connection from=":924_w1" to="1070" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1104" to=":924_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":924_w2" to=":924_c1" fromLane="0" toLane="0" tl="924" linkIndex="15" dir="s" state="M"/>
    <connection from=":924_w2" to="1104" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="925" to=":924_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":924_w3" to=":924_c2" fromLane="0" toLane="0" tl="924" linkIndex="16" dir="s" state="M"/>
    <connection from=":924_w3" to="-925" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1074" to=":924_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":954_c0" to=":954_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":954_w0" to="-955" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1610" to=":954_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":954_w1" to=":954_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":954_w1" to="-1610" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="955" to=":954_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":963_c0" to=":963_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":963_c1" to=":963_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":963_c2" to=":963_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":963_c3" to=":963_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":963_w0" to=":963_c3" fromLane="0" toLane="0" tl="963" linkIndex="16" dir="s" state="M"/>
    <connection from=":963_w0" to="1118" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1220" to=":963_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":963_w1" to=":963_c0" fromLane="0" toLane="0" tl="963" linkIndex="13" dir="s" state="M"/>
    <connection from=":963_w1" to="1220" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1112" to=":963_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":963_w2" to=":963_c1" fromLane="0" toLane="0" tl="963" linkIndex="14" dir="s" state="M"/>
    <connection from=":963_w2" to="1112" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="964" to=":963_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":963_w3" to=":963_c2" fromLane="0" toLane="0" tl="963" linkIndex="15" dir="s" state="M"/>
    <connection from=":963_w3" to="-964" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1118" to=":963_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":985_c0" to=":985_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":985_c1" to=":985_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":985_c2" to=":985_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":985_w0" to=":985_c2" fromLane="0" toLane="0" tl="985" linkIndex="9" dir="s" state="M"/>
    <connection from=":985_w0" to="1225" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1221" to=":985_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":985_w1" to=":985_c0" fromLane="0" toLane="0" tl="985" linkIndex="7" dir="s" state="M"/>
    <connection from=":985_w1" to="1221" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="986" to=":985_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":985_w2" to=":985_c1" fromLane="0" toLane="0" tl="985" linkIndex="8" dir="s" state="M"/>
    <connection from=":985_w2" to="-986" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1225" to=":985_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":987_c0" to=":987_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":987_c1" to=":987_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":987_c2" to=":987_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":987_c3" to=":987_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":987_w0" to=":987_c3" fromLane="0" toLane="0" tl="987" linkIndex="15" dir="s" state="M"/>
    <connection from=":987_w0" to="1231" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1241" to=":987_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":987_w1" to=":987_c0" fromLane="0" toLane="0" tl="987" linkIndex="12" dir="s" state="M"/>
    <connection from=":987_w1" to="1241" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="988" to=":987_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":987_w2" to=":987_c1" fromLane="0" toLane="0" tl="987" linkIndex="13" dir="s" state="M"/>
    <connection from=":987_w2" to="-988" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1251" to=":987_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":987_w3" to=":987_c2" fromLane="0" toLane="0" tl="987" linkIndex="14" dir="s" state="M"/>
    <connection from=":987_w3" to="1251" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1231" to=":987_w3" fromLane="0" toLane="0" dir="s" state="M"/>
</net>
