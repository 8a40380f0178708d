<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-20T20:43:12.392771+00:00 by Eclipse SUMO netgenerate 1.28.0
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
        <output-file value="results/unseen_screen/networks/screen_301.net.xml"/>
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
        <seed value="301"/>
    </random_number>

</netgenerateConfiguration>
-->

<net version="1.20" junctionCornerDetail="5" walkingareas="true" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="509.21,470.83" convBoundary="0.00,0.00,937.67,908.00" origBoundary="-509.21,-470.83,428.46,437.17" projParameter="!"/>

    <edge id=":1_0" function="internal">
        <lane id=":1_0_0" index="0" disallow="pedestrian" speed="6.65" length="8.17" shape="516.84,483.79 513.33,481.32 510.53,480.61 509.64,481.06"/>
    </edge>
    <edge id=":1_1" function="internal">
        <lane id=":1_1_0" index="0" disallow="pedestrian" speed="13.89" length="22.65" shape="516.84,483.79 511.54,479.36 507.94,476.19 504.99,472.51 501.62,466.56"/>
        <lane id=":1_1_1" index="1" disallow="pedestrian" speed="13.89" length="22.65" shape="518.94,481.37 513.90,477.18 510.48,474.19 507.67,470.72 504.46,465.10"/>
    </edge>
    <edge id=":1_3" function="internal">
        <lane id=":1_3_0" index="0" disallow="pedestrian" speed="9.09" length="4.50" shape="518.94,481.37 515.98,477.98"/>
    </edge>
    <edge id=":1_15" function="internal">
        <lane id=":1_15_0" index="0" disallow="pedestrian" speed="6.65" length="4.50" shape="509.64,481.06 508.43,481.67 507.04,484.48"/>
    </edge>
    <edge id=":1_16" function="internal">
        <lane id=":1_16_0" index="0" disallow="pedestrian" speed="9.09" length="19.39" shape="515.98,477.98 514.37,476.13 513.20,471.28 515.42,466.81 521.05,462.73"/>
    </edge>
    <edge id=":1_4" function="internal">
        <lane id=":1_4_0" index="0" disallow="pedestrian" speed="6.21" length="6.19" shape="524.05,468.38 521.59,470.17 520.62,472.12 520.84,473.06"/>
    </edge>
    <edge id=":1_5" function="internal">
        <lane id=":1_5_0" index="0" disallow="pedestrian" speed="13.89" length="19.91" shape="524.05,468.38 517.48,472.31 512.46,476.31 508.97,480.36 508.76,480.81"/>
    </edge>
    <edge id=":1_6" function="internal">
        <lane id=":1_6_0" index="0" disallow="pedestrian" speed="9.41" length="4.12" shape="522.55,465.56 518.77,467.19"/>
    </edge>
    <edge id=":1_17" function="internal">
        <lane id=":1_17_0" index="0" disallow="pedestrian" speed="6.21" length="4.26" shape="520.84,473.06 521.13,474.24 523.13,476.53"/>
    </edge>
    <edge id=":1_18" function="internal">
        <lane id=":1_18_0" index="0" disallow="pedestrian" speed="13.89" length="4.06" shape="508.76,480.81 507.04,484.48"/>
    </edge>
    <edge id=":1_19" function="internal">
        <lane id=":1_19_0" index="0" disallow="pedestrian" speed="9.41" length="16.10" shape="518.77,467.19 516.16,468.32 511.02,469.17 507.12,468.09 504.46,465.10"/>
    </edge>
    <edge id=":1_7" function="internal">
        <lane id=":1_7_0" index="0" disallow="pedestrian" speed="8.20" length="11.12" shape="507.31,463.63 509.14,465.46 512.04,465.92 516.01,465.01 517.40,464.38"/>
    </edge>
    <edge id=":1_8" function="internal">
        <lane id=":1_8_0" index="0" disallow="pedestrian" speed="13.89" length="20.79" shape="507.31,463.63 510.62,468.46 514.04,470.91 518.04,472.95 523.13,476.53"/>
        <lane id=":1_8_1" index="1" disallow="pedestrian" speed="13.89" length="20.79" shape="507.31,463.63 510.29,468.83 512.97,472.10 516.25,474.97 521.03,478.95"/>
    </edge>
    <edge id=":1_10" function="internal">
        <lane id=":1_10_0" index="0" disallow="pedestrian" speed="13.89" length="5.18" shape="507.31,463.63 509.24,468.44"/>
    </edge>
    <edge id=":1_20" function="internal">
        <lane id=":1_20_0" index="0" disallow="pedestrian" speed="8.20" length="4.01" shape="517.40,464.38 521.05,462.73"/>
    </edge>
    <edge id=":1_21" function="internal">
        <lane id=":1_21_0" index="0" disallow="pedestrian" speed="13.89" length="16.50" shape="509.24,468.44 509.58,469.29 509.90,473.78 508.86,478.41 507.04,484.48"/>
    </edge>
    <edge id=":1_11" function="internal">
        <lane id=":1_11_0" index="0" disallow="pedestrian" speed="13.89" length="18.12" shape="500.87,482.75 502.44,477.94 503.46,474.43 503.37,471.03 501.62,466.56"/>
        <lane id=":1_11_1" index="1" disallow="pedestrian" speed="13.89" length="18.12" shape="503.95,483.61 505.69,478.12 506.74,474.10 506.52,470.21 504.46,465.10"/>
    </edge>
    <edge id=":1_13" function="internal">
        <lane id=":1_13_0" index="0" disallow="pedestrian" speed="13.89" length="23.72" shape="503.95,483.61 506.49,477.11 510.18,471.46 515.03,466.66 517.69,464.93"/>
    </edge>
    <edge id=":1_14" function="internal">
        <lane id=":1_14_0" index="0" disallow="pedestrian" speed="8.80" length="10.89" shape="503.95,483.61 506.67,477.46 509.99,474.95"/>
    </edge>
    <edge id=":1_22" function="internal">
        <lane id=":1_22_0" index="0" disallow="pedestrian" speed="13.89" length="4.02" shape="517.69,464.93 521.05,462.73"/>
    </edge>
    <edge id=":1_23" function="internal">
        <lane id=":1_23_0" index="0" disallow="pedestrian" speed="8.80" length="12.32" shape="509.99,474.95 510.42,474.63 515.21,475.12 521.03,478.95"/>
    </edge>
    <edge id=":1_c0" function="crossing" crossingEdges="3 -3">
        <lane id=":1_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="522.66,474.01 514.28,483.69" outlineShape="524.18,475.32 515.80,485.00 515.73,485.07 515.80,485.00 513.98,483.60 512.44,482.77 512.77,482.38 521.15,472.70 522.80,471.44 522.47,472.33 522.59,473.28 523.16,474.27"/>
    </edge>
    <edge id=":1_c1" function="crossing" crossingEdges="27 -27">
        <lane id=":1_c1_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="518.53,462.26 523.03,470.74" outlineShape="520.30,461.32 524.80,469.80 524.85,469.89 523.58,470.59 522.80,471.44 522.47,472.33 522.59,473.28 521.27,471.67 516.77,463.19 516.68,463.03 517.28,462.80"/>
    </edge>
    <edge id=":1_c2" function="crossing" crossingEdges="5 -5">
        <lane id=":1_c2_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="501.11,469.07 509.65,464.68" outlineShape="500.11,467.34 508.82,462.86 509.56,463.85 510.84,464.32 512.32,464.30 510.56,466.46 502.02,470.85 501.64,471.05 501.47,470.22"/>
    </edge>
    <edge id=":1_c3" function="crossing" crossingEdges="7 -7">
        <lane id=":1_c3_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="509.12,482.99 499.88,480.39" outlineShape="508.58,484.91 499.33,482.31 499.24,482.29 499.33,482.31 500.34,479.15 500.57,478.51 500.42,478.46 509.66,481.06 511.38,482.52 511.08,482.45 510.00,482.72 509.16,483.54"/>
    </edge>
    <edge id=":1_w0" function="walkingarea">
        <lane id=":1_w0_0" index="0" allow="pedestrian" speed="2.78" length="4.49" width="4.00" shape="508.58,484.91 510.50,485.45 514.49,486.51 515.80,485.00 513.98,483.60 512.40,482.75 511.08,482.45 510.00,482.72 509.16,483.54"/>
    </edge>
    <edge id=":1_w1" function="walkingarea">
        <lane id=":1_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.36" width="4.00" shape="524.18,475.32 525.48,473.81 525.74,471.56 524.80,469.80 523.58,470.59 522.80,471.44 522.47,472.33 522.59,473.28 523.16,474.27"/>
    </edge>
    <edge id=":1_w2" function="walkingarea">
        <lane id=":1_w2_0" index="0" allow="pedestrian" speed="2.78" length="7.34" width="4.00" shape="520.30,461.32 519.36,459.55 510.51,461.99 508.73,462.90 509.56,463.85 510.84,464.32 512.54,464.30 514.69,463.79 517.28,462.80"/>
    </edge>
    <edge id=":1_w3" function="walkingarea">
        <lane id=":1_w3_0" index="0" allow="pedestrian" speed="2.78" length="9.35" width="4.00" shape="500.19,467.29 498.42,468.21 497.41,481.77 499.33,482.31 500.34,479.15 501.23,476.69 501.82,474.60 501.95,472.55 501.47,470.22"/>
    </edge>
    <edge id=":1165_0" function="internal">
        <lane id=":1165_0_0" index="0" disallow="pedestrian" speed="6.48" length="6.78" shape="818.20,782.97 815.13,781.35 812.66,781.16 811.96,781.62"/>
    </edge>
    <edge id=":1165_1" function="internal">
        <lane id=":1165_1_0" index="0" disallow="pedestrian" speed="13.89" length="23.33" shape="818.20,782.97 812.89,779.84 808.40,778.28 803.38,777.18 796.50,775.42"/>
        <lane id=":1165_1_1" index="1" disallow="pedestrian" speed="13.89" length="23.33" shape="818.20,782.97 813.06,779.37 808.92,776.77 804.23,774.61 797.42,772.35"/>
    </edge>
    <edge id=":1165_3" function="internal">
        <lane id=":1165_3_0" index="0" disallow="pedestrian" speed="8.48" length="7.65" shape="818.20,782.97 813.11,778.45 812.77,777.67"/>
    </edge>
    <edge id=":1165_14" function="internal">
        <lane id=":1165_14_0" index="0" disallow="pedestrian" speed="6.48" length="4.37" shape="811.96,781.62 810.78,782.40 809.50,785.07"/>
    </edge>
    <edge id=":1165_15" function="internal">
        <lane id=":1165_15_0" index="0" disallow="pedestrian" speed="8.48" length="13.86" shape="812.77,777.67 811.26,774.21 812.63,770.25 817.23,766.57"/>
    </edge>
    <edge id=":1165_4" function="internal">
        <lane id=":1165_4_0" index="0" disallow="pedestrian" speed="6.19" length="6.58" shape="820.40,772.13 817.86,774.07 816.96,776.09 817.34,777.20"/>
    </edge>
    <edge id=":1165_5" function="internal">
        <lane id=":1165_5_0" index="0" disallow="pedestrian" speed="13.89" length="13.65" shape="820.40,772.13 815.93,774.78 813.08,777.12 811.17,780.21 810.80,781.28"/>
        <lane id=":1165_5_1" index="1" disallow="pedestrian" speed="13.89" length="16.15" shape="818.82,769.35 813.72,772.38 810.49,775.07 808.33,778.61 807.72,780.38"/>
    </edge>
    <edge id=":1165_7" function="internal">
        <lane id=":1165_7_0" index="0" disallow="pedestrian" speed="13.89" length="7.77" shape="818.82,769.35 813.42,771.85 811.65,772.29"/>
    </edge>
    <edge id=":1165_16" function="internal">
        <lane id=":1165_16_0" index="0" disallow="pedestrian" speed="6.19" length="4.23" shape="817.34,777.20 817.68,778.18 820.02,780.35"/>
    </edge>
    <edge id=":1165_17" function="internal">
        <lane id=":1165_17_0" index="0" disallow="pedestrian" speed="13.89" length="4.00" shape="810.80,781.28 809.50,785.07"/>
        <lane id=":1165_17_1" index="1" disallow="pedestrian" speed="13.89" length="4.00" shape="807.72,780.38 806.43,784.17"/>
    </edge>
    <edge id=":1165_18" function="internal">
        <lane id=":1165_18_0" index="0" disallow="pedestrian" speed="13.89" length="14.43" shape="811.65,772.29 808.06,773.18 802.72,773.35 797.42,772.35"/>
    </edge>
    <edge id=":1165_8" function="internal">
        <lane id=":1165_8_0" index="0" disallow="pedestrian" speed="13.78" length="14.30" shape="799.25,766.22 804.95,767.61 809.85,768.13 813.35,767.83"/>
    </edge>
    <edge id=":1165_9" function="internal">
        <lane id=":1165_9_0" index="0" disallow="pedestrian" speed="13.89" length="25.39" shape="799.25,766.22 806.42,769.14 811.07,772.49 815.01,776.23 820.02,780.35"/>
    </edge>
    <edge id=":1165_10" function="internal">
        <lane id=":1165_10_0" index="0" disallow="pedestrian" speed="9.26" length="5.39" shape="798.34,769.28 803.13,771.50 803.21,771.57"/>
    </edge>
    <edge id=":1165_19" function="internal">
        <lane id=":1165_19_0" index="0" disallow="pedestrian" speed="13.78" length="4.10" shape="813.35,767.83 813.94,767.78 817.23,766.57"/>
    </edge>
    <edge id=":1165_20" function="internal">
        <lane id=":1165_20_0" index="0" disallow="pedestrian" speed="9.26" length="13.91" shape="803.21,771.57 806.08,774.71 807.18,778.94 806.43,784.17"/>
    </edge>
    <edge id=":1165_11" function="internal">
        <lane id=":1165_11_0" index="0" disallow="pedestrian" speed="6.51" length="4.73" shape="800.28,782.37 800.64,779.93 800.12,777.95 799.97,777.79"/>
    </edge>
    <edge id=":1165_12" function="internal">
        <lane id=":1165_12_0" index="0" disallow="pedestrian" speed="13.89" length="20.17" shape="800.28,782.37 803.08,775.91 806.72,772.15 811.38,769.56 813.67,768.39"/>
    </edge>
    <edge id=":1165_13" function="internal">
        <lane id=":1165_13_0" index="0" disallow="pedestrian" speed="8.67" length="5.04" shape="803.35,783.27 805.62,778.76"/>
    </edge>
    <edge id=":1165_21" function="internal">
        <lane id=":1165_21_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="799.97,777.79 798.75,776.45 796.50,775.42"/>
    </edge>
    <edge id=":1165_22" function="internal">
        <lane id=":1165_22_0" index="0" disallow="pedestrian" speed="13.89" length="4.00" shape="813.67,768.39 817.23,766.57"/>
    </edge>
    <edge id=":1165_23" function="internal">
        <lane id=":1165_23_0" index="0" disallow="pedestrian" speed="8.67" length="15.95" shape="805.62,778.76 805.72,778.56 809.29,776.50 814.06,777.10 820.02,780.35"/>
    </edge>
    <edge id=":1165_c0" function="crossing" crossingEdges="1669 -1669">
        <lane id=":1165_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="819.30,777.89 815.64,783.14" outlineShape="820.94,779.03 817.28,784.29 817.22,784.37 815.75,783.37 814.41,782.91 813.38,782.89 814.00,782.00 817.66,776.75 819.17,775.27 818.88,776.18 819.08,777.11 819.77,778.06"/>
    </edge>
    <edge id=":1165_c1" function="crossing" crossingEdges="1607 -1607">
        <lane id=":1165_c1_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="814.70,766.17 819.45,774.51" outlineShape="816.44,765.18 821.19,773.52 821.24,773.61 819.94,774.39 819.17,775.27 818.88,776.18 819.08,777.11 817.71,775.50 812.96,767.16 812.53,766.39 814.54,765.99"/>
    </edge>
    <edge id=":1165_c2" function="crossing" crossingEdges="-1166 1166">
        <lane id=":1165_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="797.96,777.52 801.63,765.26" outlineShape="796.05,776.95 799.71,764.68 803.38,765.66 803.58,765.69 798.77,781.81 798.98,780.72 798.95,779.67 798.63,778.76 798.05,778.01 797.18,777.40"/>
    </edge>
    <edge id=":1165_c3" function="crossing" crossingEdges="1599 -1599">
        <lane id=":1165_c3_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="811.59,783.60 799.31,780.00" outlineShape="811.03,785.52 798.75,781.92 798.98,780.72 798.95,779.67 798.63,778.76 798.05,778.01 797.75,777.80 799.87,778.08 812.16,781.68 814.07,782.90 813.27,782.89 812.33,783.32 811.58,784.19"/>
    </edge>
    <edge id=":1165_w0" function="walkingarea">
        <lane id=":1165_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.86" width="4.00" shape="811.03,785.52 812.95,786.08 816.14,785.93 817.28,784.29 815.75,783.37 814.41,782.91 813.27,782.89 812.33,783.32 811.58,784.19"/>
    </edge>
    <edge id=":1165_w1" function="walkingarea">
        <lane id=":1165_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.36" width="4.00" shape="820.94,779.03 822.08,777.39 822.18,775.26 821.19,773.52 819.94,774.39 819.17,775.27 818.88,776.18 819.08,777.11 819.77,778.06"/>
    </edge>
    <edge id=":1165_w2" function="walkingarea">
        <lane id=":1165_w2_0" index="0" allow="pedestrian" speed="2.78" length="10.47" width="4.00" shape="816.44,765.18 815.45,763.44 800.28,762.77 799.71,764.68 803.38,765.66 806.70,766.27 809.66,766.53 812.28,766.44 814.54,765.99"/>
    </edge>
    <edge id=":1165_w3" function="walkingarea">
        <lane id=":1165_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="796.05,776.95 795.47,778.87 796.83,781.36 798.75,781.92 798.98,780.72 798.95,779.67 798.63,778.76 798.05,778.01 797.18,777.40"/>
    </edge>
    <edge id=":1179_0" function="internal">
        <lane id=":1179_0_0" index="0" disallow="pedestrian" speed="13.89" length="20.81" shape="661.51,807.40 659.04,812.74 658.48,816.86 658.73,821.26 658.66,827.44"/>
        <lane id=":1179_0_1" index="1" disallow="pedestrian" speed="13.89" length="20.81" shape="661.51,807.40 658.54,812.67 656.90,816.65 656.05,820.95 655.47,827.18"/>
    </edge>
    <edge id=":1179_2" function="internal">
        <lane id=":1179_2_0" index="0" disallow="pedestrian" speed="12.65" length="5.48" shape="661.51,807.40 658.40,811.73 658.28,811.83"/>
    </edge>
    <edge id=":1179_7" function="internal">
        <lane id=":1179_7_0" index="0" disallow="pedestrian" speed="12.65" length="13.87" shape="658.28,811.83 654.81,814.95 650.75,817.06 646.23,818.05"/>
    </edge>
    <edge id=":1179_3" function="internal">
        <lane id=":1179_3_0" index="0" disallow="pedestrian" speed="11.20" length="15.05" shape="645.93,814.87 648.05,814.06 650.43,812.00 653.08,808.70 656.00,804.15"/>
    </edge>
    <edge id=":1179_4" function="internal">
        <lane id=":1179_4_0" index="0" disallow="pedestrian" speed="8.54" length="18.46" shape="645.93,814.87 650.50,815.27 653.62,817.45 655.27,821.42 655.47,827.18"/>
    </edge>
    <edge id=":1179_5" function="internal">
        <lane id=":1179_5_0" index="0" disallow="pedestrian" speed="6.34" length="5.35" shape="652.28,826.92 652.11,824.22 651.09,822.37 650.62,822.12"/>
    </edge>
    <edge id=":1179_6" function="internal">
        <lane id=":1179_6_0" index="0" disallow="pedestrian" speed="13.89" length="22.44" shape="652.28,826.92 652.84,820.75 653.71,816.18 655.49,811.69 658.75,805.77"/>
    </edge>
    <edge id=":1179_8" function="internal">
        <lane id=":1179_8_0" index="0" disallow="pedestrian" speed="6.34" length="4.29" shape="650.62,822.12 649.23,821.38 646.52,821.24"/>
    </edge>
    <edge id=":1179_c0" function="crossing" crossingEdges="-1180 1180">
        <lane id=":1179_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="653.60,805.06 661.87,809.93" outlineShape="654.62,803.34 662.89,808.21 661.08,811.78 652.49,806.73 652.79,806.29"/>
    </edge>
    <edge id=":1179_c1" function="crossing" crossingEdges="1671 -1671">
        <lane id=":1179_c1_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="648.66,822.65 647.77,813.09" outlineShape="646.67,822.83 645.78,813.27 646.90,812.92 648.17,812.04 649.44,810.77 649.77,812.90 650.66,822.46 650.43,824.56 650.39,824.41 649.86,823.62 649.06,823.09 648.00,822.83"/>
    </edge>
    <edge id=":1179_c2" function="crossing" crossingEdges="1677 -1677">
        <lane id=":1179_c2_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="660.41,825.57 650.84,824.80" outlineShape="660.25,827.56 650.58,826.79 650.48,826.78 650.68,826.79 650.67,825.47 650.39,824.41 649.86,823.62 649.06,823.09 648.91,823.06 651.00,822.81 660.57,823.58 660.37,823.56"/>
    </edge>
    <edge id=":1179_w0" function="walkingarea">
        <lane id=":1179_w0_0" index="0" allow="pedestrian" speed="2.78" length="12.36" width="4.00" shape="660.25,827.56 662.24,827.72 664.61,809.22 662.89,808.21 661.03,811.89 660.18,814.80 660.00,817.39 660.18,820.09 660.37,823.33"/>
    </edge>
    <edge id=":1179_w1" function="walkingarea">
        <lane id=":1179_w1_0" index="0" allow="pedestrian" speed="2.78" length="8.23" width="4.00" shape="654.62,803.34 652.89,802.32 645.60,811.28 645.78,813.27 646.90,812.92 648.17,812.04 649.57,810.64 651.11,808.73 652.79,806.29"/>
    </edge>
    <edge id=":1179_w2" function="walkingarea">
        <lane id=":1179_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.34" width="4.00" shape="646.67,822.83 646.86,824.82 648.69,826.63 650.68,826.79 650.67,825.47 650.39,824.41 649.86,823.62 649.06,823.09 648.00,822.83"/>
    </edge>
    <edge id=":1203_0" function="internal">
        <lane id=":1203_0_0" index="0" disallow="pedestrian" speed="5.67" length="3.31" shape="721.40,657.72 720.67,658.15 720.08,658.70 719.65,659.38 719.37,660.18"/>
    </edge>
    <edge id=":1203_1" function="internal">
        <lane id=":1203_1_0" index="0" disallow="pedestrian" speed="9.02" length="9.21" shape="713.14,658.72 713.92,656.48 715.12,654.60 716.75,653.06 718.80,651.88"/>
        <lane id=":1203_1_1" index="1" disallow="pedestrian" speed="7.53" length="6.26" shape="716.25,659.45 716.78,657.93 717.60,656.65 718.71,655.60 720.10,654.80"/>
    </edge>
    <edge id=":1203_c0" function="crossing" crossingEdges="2170 -2170">
        <lane id=":1203_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="716.32,651.23 720.23,660.00" outlineShape="718.10,650.32 722.06,659.18 720.92,660.55 722.87,661.01 722.06,659.18 718.40,660.81 714.49,652.05 713.90,650.72 713.74,650.84 712.33,652.29 711.17,653.94 710.28,655.81 709.63,657.89 711.58,658.35 712.13,656.58 712.89,654.98 713.88,653.57 715.08,652.34 716.50,651.29"/>
    </edge>
    <edge id=":1203_w0" function="walkingarea">
        <lane id=":1203_w0_0" index="0" allow="pedestrian" speed="2.78" length="1.66" width="4.00" shape="720.92,660.55 722.87,661.01 722.06,659.18 721.77,659.33 721.53,659.51 721.32,659.73 721.15,659.97 721.02,660.24"/>
    </edge>
    <edge id=":1203_w1" function="walkingarea">
        <lane id=":1203_w1_0" index="0" allow="pedestrian" speed="2.78" length="7.46" width="4.00" shape="718.14,650.42 717.33,648.59 715.41,649.61 713.74,650.84 712.33,652.29 711.17,653.94 710.28,655.81 709.63,657.89 711.58,658.35 712.13,656.58 712.89,654.98 713.88,653.57 715.08,652.34 716.50,651.29"/>
    </edge>
    <edge id=":1310_0" function="internal">
        <lane id=":1310_0_0" index="0" disallow="pedestrian" speed="8.53" length="14.50" shape="827.05,601.18 827.59,605.04 826.84,608.31 824.81,610.97 821.50,613.03"/>
    </edge>
    <edge id=":1310_1" function="internal">
        <lane id=":1310_1_0" index="0" disallow="pedestrian" speed="5.39" length="5.22" shape="818.90,607.19 820.09,606.45 820.82,605.49 821.09,604.31 820.89,602.92"/>
        <lane id=":1310_1_1" index="1" disallow="pedestrian" speed="7.14" length="5.64" shape="820.20,610.11 822.45,608.71 823.83,606.90 823.99,606.20"/>
    </edge>
    <edge id=":1310_3" function="internal">
        <lane id=":1310_3_0" index="0" disallow="pedestrian" speed="7.14" length="4.22" shape="823.99,606.20 824.34,604.68 823.97,602.05"/>
    </edge>
    <edge id=":1310_c0" function="crossing" crossingEdges="-1311 1311">
        <lane id=":1310_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="819.90,605.28 829.13,602.67" outlineShape="819.26,603.39 828.59,600.74 831.18,604.17 831.19,603.79 830.51,600.20 828.59,600.74 829.68,604.59 820.44,607.21 818.24,605.73 818.71,605.47 819.07,605.15 819.31,604.78 819.44,604.36 819.45,603.89"/>
    </edge>
    <edge id=":1310_w0" function="walkingarea">
        <lane id=":1310_w0_0" index="0" allow="pedestrian" speed="2.78" length="11.02" width="4.00" shape="822.16,614.50 822.97,616.32 826.17,614.54 828.59,612.40 830.23,609.89 831.10,607.02 831.19,603.79 830.51,600.20 828.59,600.74 829.17,603.81 829.09,606.56 828.35,609.01 826.95,611.15 824.88,612.98"/>
    </edge>
    <edge id=":1310_w1" function="walkingarea">
        <lane id=":1310_w1_0" index="0" allow="pedestrian" speed="2.78" length="1.89" width="4.00" shape="819.35,603.36 817.43,603.90 818.24,605.73 818.71,605.47 819.07,605.15 819.31,604.78 819.44,604.36 819.45,603.89"/>
    </edge>
    <edge id=":1356_w0" function="walkingarea">
        <lane id=":1356_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.40" width="2.00" shape="911.00,478.98 911.01,480.98 910.97,470.58 910.98,472.58"/>
    </edge>
    <edge id=":1360_0" function="internal">
        <lane id=":1360_0_0" index="0" disallow="pedestrian" speed="13.89" length="23.87" shape="675.16,209.23 667.98,208.42 663.01,206.73 658.47,204.51 652.61,202.09"/>
    </edge>
    <edge id=":1360_1" function="internal">
        <lane id=":1360_1_0" index="0" disallow="pedestrian" speed="10.41" length="4.79" shape="675.25,206.03 670.54,205.16"/>
    </edge>
    <edge id=":1360_7" function="internal">
        <lane id=":1360_7_0" index="0" disallow="pedestrian" speed="10.41" length="18.21" shape="670.54,205.16 669.43,204.95 665.15,202.10 662.39,197.45 661.17,191.03"/>
    </edge>
    <edge id=":1360_2" function="internal">
        <lane id=":1360_2_0" index="0" disallow="pedestrian" speed="8.70" length="11.76" shape="664.36,190.83 665.25,194.57 667.39,197.28 670.79,198.97 671.45,199.07"/>
    </edge>
    <edge id=":1360_3" function="internal">
        <lane id=":1360_3_0" index="0" disallow="pedestrian" speed="8.47" length="16.73" shape="664.36,190.83 663.99,197.36 661.91,201.42 658.12,203.00 656.61,202.75"/>
    </edge>
    <edge id=":1360_8" function="internal">
        <lane id=":1360_8_0" index="0" disallow="pedestrian" speed="8.70" length="4.03" shape="671.45,199.07 675.43,199.64"/>
    </edge>
    <edge id=":1360_9" function="internal">
        <lane id=":1360_9_0" index="0" disallow="pedestrian" speed="8.47" length="4.05" shape="656.61,202.75 652.61,202.09"/>
    </edge>
    <edge id=":1360_4" function="internal">
        <lane id=":1360_4_0" index="0" disallow="pedestrian" speed="6.21" length="6.28" shape="654.65,196.03 657.68,196.60 659.77,195.95 660.31,195.09"/>
    </edge>
    <edge id=":1360_5" function="internal">
        <lane id=":1360_5_0" index="0" disallow="pedestrian" speed="13.89" length="21.71" shape="654.65,196.03 660.63,197.97 664.84,198.98 669.14,199.42 675.43,199.64"/>
        <lane id=":1360_5_1" index="1" disallow="pedestrian" speed="13.89" length="21.71" shape="653.63,199.06 659.88,201.09 664.27,202.15 668.77,202.61 675.34,202.83"/>
    </edge>
    <edge id=":1360_10" function="internal">
        <lane id=":1360_10_0" index="0" disallow="pedestrian" speed="6.21" length="4.25" shape="660.31,195.09 660.93,194.10 661.17,191.03"/>
    </edge>
    <edge id=":1360_c0" function="crossing" crossingEdges="-1361 1361">
        <lane id=":1360_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="673.48,197.98 673.11,210.77" outlineShape="675.48,198.04 675.11,210.83 671.12,210.53 671.49,197.42 672.69,197.76"/>
    </edge>
    <edge id=":1360_c1" function="crossing" crossingEdges="1941 -1941">
        <lane id=":1360_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="659.69,193.13 666.08,192.73" outlineShape="659.57,191.13 665.96,190.73 666.34,192.89 667.20,194.66 666.21,194.72 659.82,195.12 657.75,194.84 658.62,194.46 659.22,193.72 659.53,192.61"/>
    </edge>
    <edge id=":1360_c2" function="crossing" crossingEdges="1885 -1885">
        <lane id=":1360_c2_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="654.00,204.25 657.06,195.15" outlineShape="652.10,203.61 655.16,194.51 655.20,194.42 655.16,194.51 656.60,194.86 657.75,194.84 658.62,194.46 659.22,193.72 658.96,195.79 655.89,204.89 655.84,205.04"/>
    </edge>
    <edge id=":1360_w0" function="walkingarea">
        <lane id=":1360_w0_0" index="0" allow="pedestrian" speed="2.78" length="15.62" width="4.00" shape="652.10,203.61 651.46,205.51 655.81,207.14 659.57,208.76 663.07,210.26 666.60,211.51 670.50,212.41 675.06,212.83 675.11,210.83 670.02,210.44 666.33,209.66 663.37,208.53 660.47,207.12 656.94,205.46"/>
    </edge>
    <edge id=":1360_w1" function="walkingarea">
        <lane id=":1360_w1_0" index="0" allow="pedestrian" speed="2.78" length="7.40" width="4.00" shape="675.48,198.04 675.54,196.04 667.95,190.61 665.96,190.73 666.34,192.89 667.21,194.67 668.56,196.08 670.38,197.11 672.69,197.76"/>
    </edge>
    <edge id=":1360_w2" function="walkingarea">
        <lane id=":1360_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.36" width="4.00" shape="659.57,191.13 657.57,191.26 655.80,192.62 655.16,194.51 656.60,194.86 657.75,194.84 658.62,194.46 659.22,193.72 659.53,192.61"/>
    </edge>
    <edge id=":1364_0" function="internal">
        <lane id=":1364_0_0" index="0" disallow="pedestrian" speed="6.41" length="5.06" shape="823.18,151.91 821.36,150.07 819.42,149.32 819.04,149.38"/>
    </edge>
    <edge id=":1364_1" function="internal">
        <lane id=":1364_1_0" index="0" disallow="pedestrian" speed="13.89" length="17.38" shape="823.18,151.91 813.08,137.66"/>
        <lane id=":1364_1_1" index="1" disallow="pedestrian" speed="13.89" length="17.38" shape="825.75,150.01 815.76,135.91"/>
    </edge>
    <edge id=":1364_3" function="internal">
        <lane id=":1364_3_0" index="0" disallow="pedestrian" speed="8.02" length="7.64" shape="825.75,150.01 822.95,145.04 822.78,143.11"/>
    </edge>
    <edge id=":1364_14" function="internal">
        <lane id=":1364_14_0" index="0" disallow="pedestrian" speed="6.41" length="4.29" shape="819.04,149.38 817.37,149.66 815.21,151.09"/>
    </edge>
    <edge id=":1364_15" function="internal">
        <lane id=":1364_15_0" index="0" disallow="pedestrian" speed="8.02" length="10.74" shape="822.78,143.11 822.60,141.05 824.71,138.05 829.29,136.01"/>
    </edge>
    <edge id=":1364_4" function="internal">
        <lane id=":1364_4_0" index="0" disallow="pedestrian" speed="6.51" length="7.57" shape="830.11,139.11 827.35,140.37 826.14,142.29 826.42,144.54"/>
    </edge>
    <edge id=":1364_5" function="internal">
        <lane id=":1364_5_0" index="0" disallow="pedestrian" speed="13.89" length="19.71" shape="830.11,139.11 824.88,141.12 821.87,143.63 819.24,146.88 815.21,151.09"/>
        <lane id=":1364_5_1" index="1" disallow="pedestrian" speed="13.89" length="19.71" shape="830.11,139.11 824.49,140.75 820.78,142.41 817.48,144.81 813.07,148.71"/>
    </edge>
    <edge id=":1364_7" function="internal">
        <lane id=":1364_7_0" index="0" disallow="pedestrian" speed="9.58" length="5.21" shape="830.11,139.11 825.29,139.95 824.97,139.93"/>
    </edge>
    <edge id=":1364_16" function="internal">
        <lane id=":1364_16_0" index="0" disallow="pedestrian" speed="6.51" length="4.07" shape="826.42,144.54 826.46,144.87 828.33,148.11"/>
    </edge>
    <edge id=":1364_17" function="internal">
        <lane id=":1364_17_0" index="0" disallow="pedestrian" speed="9.58" length="10.53" shape="824.97,139.93 821.30,139.70 818.12,138.35 815.76,135.91"/>
    </edge>
    <edge id=":1364_8" function="internal">
        <lane id=":1364_8_0" index="0" disallow="pedestrian" speed="7.60" length="5.36" shape="821.12,132.41 822.84,134.48 824.77,135.77 825.10,135.85"/>
    </edge>
    <edge id=":1364_9" function="internal">
        <lane id=":1364_9_0" index="0" disallow="pedestrian" speed="13.89" length="17.36" shape="821.12,132.41 823.52,136.94 824.57,140.37 825.70,143.74 828.33,148.11"/>
    </edge>
    <edge id=":1364_10" function="internal">
        <lane id=":1364_10_0" index="0" disallow="pedestrian" speed="9.21" length="2.76" shape="818.44,134.16 819.39,136.75"/>
    </edge>
    <edge id=":1364_18" function="internal">
        <lane id=":1364_18_0" index="0" disallow="pedestrian" speed="7.60" length="4.25" shape="825.10,135.85 826.92,136.28 829.29,136.01"/>
    </edge>
    <edge id=":1364_19" function="internal">
        <lane id=":1364_19_0" index="0" disallow="pedestrian" speed="9.21" length="14.15" shape="819.39,136.75 819.61,137.38 819.11,140.87 816.93,144.65 813.07,148.71"/>
    </edge>
    <edge id=":1364_11" function="internal">
        <lane id=":1364_11_0" index="0" disallow="pedestrian" speed="7.15" length="5.36" shape="810.94,146.32 812.92,144.13 813.94,141.96"/>
    </edge>
    <edge id=":1364_12" function="internal">
        <lane id=":1364_12_0" index="0" disallow="pedestrian" speed="13.89" length="21.37" shape="810.94,146.32 815.59,142.26 819.29,139.63 823.39,137.77 829.29,136.01"/>
    </edge>
    <edge id=":1364_13" function="internal">
        <lane id=":1364_13_0" index="0" disallow="pedestrian" speed="9.18" length="5.17" shape="810.94,146.32 815.25,143.46"/>
    </edge>
    <edge id=":1364_20" function="internal">
        <lane id=":1364_20_0" index="0" disallow="pedestrian" speed="7.15" length="4.49" shape="813.94,141.96 813.99,139.80 813.08,137.66"/>
    </edge>
    <edge id=":1364_21" function="internal">
        <lane id=":1364_21_0" index="0" disallow="pedestrian" speed="9.18" length="15.21" shape="815.25,143.46 815.65,143.19 820.12,142.45 824.35,144.08 828.33,148.11"/>
    </edge>
    <edge id=":1364_c0" function="crossing" crossingEdges="2354 -2354">
        <lane id=":1364_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="828.42,145.55 820.71,151.26" outlineShape="829.69,147.09 821.90,152.86 821.05,151.91 820.16,151.30 819.24,151.03 818.29,151.11 818.06,151.20 819.52,149.65 827.23,143.94 827.94,143.41 827.99,144.11 828.56,145.52"/>
    </edge>
    <edge id=":1364_c1" function="crossing" crossingEdges="2368 -2368">
        <lane id=":1364_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="826.94,134.98 828.59,141.17" outlineShape="828.88,134.47 830.52,140.65 829.17,141.19 828.30,141.94 827.90,142.91 827.95,143.55 826.65,141.68 825.01,135.50 824.55,133.75 825.35,134.24 826.46,134.59 827.63,134.67"/>
    </edge>
    <edge id=":1364_c2" function="crossing" crossingEdges="2344 -2344">
        <lane id=":1364_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="812.84,140.21 823.55,133.21" outlineShape="811.66,138.59 822.46,131.53 823.36,132.71 824.32,133.62 825.35,134.24 825.54,134.30 811.27,143.62 811.82,142.85 812.29,141.74 812.44,140.65 812.25,139.58"/>
    </edge>
    <edge id=":1364_c3" function="crossing" crossingEdges="-1365 1365">
        <lane id=":1364_c3_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="817.77,150.95 811.37,143.80" outlineShape="816.27,152.29 809.88,145.13 811.01,143.98 811.82,142.85 812.26,141.80 812.86,142.46 819.26,149.62 820.36,151.44 820.16,151.30 819.24,151.03 818.29,151.11 817.30,151.53"/>
    </edge>
    <edge id=":1364_w0" function="walkingarea">
        <lane id=":1364_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.32" width="4.00" shape="816.27,152.29 817.61,153.78 820.29,154.05 821.90,152.86 821.05,151.91 820.16,151.30 819.24,151.03 818.29,151.11 817.30,151.53"/>
    </edge>
    <edge id=":1364_w1" function="walkingarea">
        <lane id=":1364_w1_0" index="0" allow="pedestrian" speed="2.78" length="4.01" width="4.00" shape="829.61,147.15 831.22,145.96 831.03,142.59 830.52,140.65 829.17,141.19 828.30,141.94 827.90,142.91 827.99,144.11 828.56,145.52"/>
    </edge>
    <edge id=":1364_w2" function="walkingarea">
        <lane id=":1364_w2_0" index="0" allow="pedestrian" speed="2.78" length="4.11" width="4.00" shape="828.88,134.47 828.36,132.53 824.14,130.44 822.46,131.53 823.36,132.71 824.32,133.62 825.35,134.24 826.46,134.59 827.63,134.67"/>
    </edge>
    <edge id=":1364_w3" function="walkingarea">
        <lane id=":1364_w3_0" index="0" allow="pedestrian" speed="2.78" length="4.03" width="4.00" shape="811.74,138.53 810.07,139.62 808.54,143.64 809.88,145.13 811.01,143.98 811.82,142.85 812.29,141.74 812.44,140.65 812.25,139.58"/>
    </edge>
    <edge id=":1480_0" function="internal">
        <lane id=":1480_0_0" index="0" disallow="pedestrian" speed="7.80" length="6.16" shape="89.06,582.95 87.91,579.74 86.41,577.44"/>
    </edge>
    <edge id=":1480_1" function="internal">
        <lane id=":1480_1_0" index="0" disallow="pedestrian" speed="13.89" length="21.84" shape="89.06,582.95 87.51,576.87 86.81,572.22 87.17,567.58 88.77,561.59"/>
    </edge>
    <edge id=":1480_2" function="internal">
        <lane id=":1480_2_0" index="0" disallow="pedestrian" speed="8.49" length="5.91" shape="89.06,582.95 88.23,577.10"/>
    </edge>
    <edge id=":1480_13" function="internal">
        <lane id=":1480_13_0" index="0" disallow="pedestrian" speed="7.80" length="4.56" shape="86.41,577.44 84.56,576.05 82.36,575.58"/>
    </edge>
    <edge id=":1480_14" function="internal">
        <lane id=":1480_14_0" index="0" disallow="pedestrian" speed="8.49" length="13.51" shape="88.23,577.10 88.20,576.94 89.28,572.66 92.28,570.11 97.21,569.30"/>
    </edge>
    <edge id=":1480_3" function="internal">
        <lane id=":1480_3_0" index="0" disallow="pedestrian" speed="6.27" length="5.73" shape="97.15,575.70 94.32,576.08 92.54,577.28 92.30,577.96"/>
    </edge>
    <edge id=":1480_4" function="internal">
        <lane id=":1480_4_0" index="0" disallow="pedestrian" speed="13.89" length="14.80" shape="97.15,575.70 82.36,575.58"/>
        <lane id=":1480_4_1" index="1" disallow="pedestrian" speed="13.89" length="14.80" shape="97.18,572.50 82.38,572.38"/>
    </edge>
    <edge id=":1480_6" function="internal">
        <lane id=":1480_6_0" index="0" disallow="pedestrian" speed="7.93" length="7.02" shape="97.18,572.50 92.21,571.77 90.55,570.66"/>
    </edge>
    <edge id=":1480_15" function="internal">
        <lane id=":1480_15_0" index="0" disallow="pedestrian" speed="6.27" length="4.28" shape="92.30,577.96 91.82,579.29 92.15,582.13"/>
    </edge>
    <edge id=":1480_16" function="internal">
        <lane id=":1480_16_0" index="0" disallow="pedestrian" speed="7.93" length="10.07" shape="90.55,570.66 89.15,569.72 88.00,566.32 88.77,561.59"/>
    </edge>
    <edge id=":1480_7" function="internal">
        <lane id=":1480_7_0" index="0" disallow="pedestrian" speed="6.40" length="6.52" shape="91.82,562.56 91.35,565.48 92.10,567.58 93.22,568.31"/>
    </edge>
    <edge id=":1480_8" function="internal">
        <lane id=":1480_8_0" index="0" disallow="pedestrian" speed="13.89" length="20.06" shape="91.82,562.56 90.26,568.22 89.93,572.29 90.62,576.39 92.15,582.13"/>
    </edge>
    <edge id=":1480_9" function="internal">
        <lane id=":1480_9_0" index="0" disallow="pedestrian" speed="9.17" length="4.89" shape="91.82,562.56 90.05,566.87 89.91,567.06"/>
    </edge>
    <edge id=":1480_17" function="internal">
        <lane id=":1480_17_0" index="0" disallow="pedestrian" speed="6.40" length="4.18" shape="93.22,568.31 94.05,568.85 97.21,569.30"/>
    </edge>
    <edge id=":1480_18" function="internal">
        <lane id=":1480_18_0" index="0" disallow="pedestrian" speed="9.17" length="9.68" shape="89.91,567.06 87.88,569.94 85.33,571.78 82.38,572.38"/>
    </edge>
    <edge id=":1480_10" function="internal">
        <lane id=":1480_10_0" index="0" disallow="pedestrian" speed="7.07" length="4.03" shape="82.41,565.98 84.66,565.72 86.27,564.99"/>
    </edge>
    <edge id=":1480_11" function="internal">
        <lane id=":1480_11_0" index="0" disallow="pedestrian" speed="13.89" length="15.27" shape="82.41,565.98 86.86,566.51 89.81,567.63 92.77,568.76 97.21,569.30"/>
    </edge>
    <edge id=":1480_12" function="internal">
        <lane id=":1480_12_0" index="0" disallow="pedestrian" speed="9.76" length="2.83" shape="82.40,569.18 85.12,569.93"/>
    </edge>
    <edge id=":1480_19" function="internal">
        <lane id=":1480_19_0" index="0" disallow="pedestrian" speed="7.07" length="4.31" shape="86.27,564.99 86.47,564.90 87.84,563.52 88.77,561.59"/>
    </edge>
    <edge id=":1480_20" function="internal">
        <lane id=":1480_20_0" index="0" disallow="pedestrian" speed="9.76" length="14.44" shape="85.12,569.93 85.38,570.00 88.00,572.44 90.26,576.48 92.15,582.13"/>
    </edge>
    <edge id=":1480_c0" function="crossing" crossingEdges="2055 -2055">
        <lane id=":1480_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="93.19,579.79 87.00,581.43" outlineShape="93.70,581.72 87.51,583.36 86.92,581.48 86.21,579.94 86.00,579.62 86.49,579.49 92.68,577.86 94.75,577.75 93.97,578.38 93.56,579.25 93.47,580.36"/>
    </edge>
    <edge id=":1480_c1" function="crossing" crossingEdges="-1481 1481">
        <lane id=":1480_c1_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="95.22,567.68 95.14,577.28" outlineShape="97.23,567.60 97.14,577.40 95.76,577.41 94.70,577.77 93.97,578.38 93.56,579.25 93.14,577.26 93.22,567.66 93.24,565.85 93.58,566.51 94.41,567.16 95.63,567.55"/>
    </edge>
    <edge id=":1480_c2" function="crossing" crossingEdges="2059 -2059">
        <lane id=":1480_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="86.64,563.00 92.73,564.95" outlineShape="87.24,561.10 93.34,563.05 93.04,564.45 93.12,565.61 93.58,566.51 94.32,567.09 92.12,566.86 86.03,564.91 84.09,564.17 84.63,564.03 85.51,563.57 86.24,562.93 86.82,562.11"/>
    </edge>
    <edge id=":1480_c3" function="crossing" crossingEdges="2053 -2053">
        <lane id=":1480_c3_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="84.35,577.19 84.42,564.39" outlineShape="82.35,577.28 82.42,564.38 83.60,564.30 84.63,564.03 85.51,563.57 86.24,562.93 86.43,562.66 86.33,580.20 86.21,579.94 85.41,578.74 84.49,577.88 83.48,577.36"/>
    </edge>
    <edge id=":1480_w0" function="walkingarea">
        <lane id=":1480_w0_0" index="0" allow="pedestrian" speed="2.78" length="4.80" width="4.00" shape="82.35,577.18 82.34,579.18 85.58,583.87 87.51,583.36 86.92,581.48 86.21,579.94 85.41,578.74 84.49,577.88 83.48,577.36"/>
    </edge>
    <edge id=":1480_w1" function="walkingarea">
        <lane id=":1480_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.35" width="4.00" shape="93.70,581.72 95.63,581.21 97.12,579.30 97.14,577.30 95.76,577.41 94.70,577.77 93.97,578.38 93.56,579.25 93.47,580.36"/>
    </edge>
    <edge id=":1480_w2" function="walkingarea">
        <lane id=":1480_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.65" width="4.00" shape="97.22,567.70 97.24,565.70 95.25,563.66 93.34,563.05 93.04,564.45 93.12,565.61 93.58,566.51 94.41,567.16 95.63,567.55"/>
    </edge>
    <edge id=":1480_w3" function="walkingarea">
        <lane id=":1480_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.34" width="4.00" shape="87.24,561.10 85.34,560.49 82.43,562.38 82.42,564.38 83.60,564.30 84.63,564.03 85.51,563.57 86.24,562.93 86.82,562.11"/>
    </edge>
    <edge id=":1484_w0" function="walkingarea">
        <lane id=":1484_w0_0" index="0" allow="pedestrian" speed="2.78" length="11.60" width="2.00" shape="506.16,820.89 504.21,821.35 517.44,818.19 515.49,818.66"/>
    </edge>
    <edge id=":1494_0" function="internal">
        <lane id=":1494_0_0" index="0" disallow="pedestrian" speed="11.24" length="12.45" shape="396.48,784.54 396.17,784.02 394.08,783.34 390.23,782.50 384.61,781.51"/>
    </edge>
    <edge id=":1494_1" function="internal">
        <lane id=":1494_1_0" index="0" disallow="pedestrian" speed="7.82" length="5.80" shape="385.12,778.35 386.60,778.45 388.00,778.25 389.33,777.76 390.58,776.96"/>
        <lane id=":1494_1_1" index="1" disallow="pedestrian" speed="8.85" length="7.56" shape="385.12,778.35 386.59,778.69 388.91,779.21 391.19,779.59 392.55,779.49"/>
    </edge>
    <edge id=":1494_c0" function="crossing" crossingEdges="-1495 1495">
        <lane id=":1494_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="388.02,776.93 395.88,787.03" outlineShape="389.60,775.70 397.46,785.80 393.18,786.82 394.75,787.09 397.40,787.43 398.69,787.38 397.52,785.88 394.30,788.26 386.44,778.16 385.41,776.61 385.38,776.77 386.15,776.85 386.89,776.83 387.61,776.70 388.30,776.47 388.96,776.14"/>
    </edge>
    <edge id=":1494_w0" function="walkingarea">
        <lane id=":1494_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.47" width="4.00" shape="384.35,783.09 384.02,785.06 385.40,785.33 388.09,785.87 391.43,786.51 394.75,787.09 397.40,787.43 398.69,787.38 397.46,785.80 396.28,785.83 393.93,785.41 390.98,784.74 388.01,784.00 385.61,783.39"/>
    </edge>
    <edge id=":1494_w1" function="walkingarea">
        <lane id=":1494_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.84" width="4.00" shape="389.60,775.70 388.37,774.12 385.71,774.80 385.38,776.77 386.15,776.85 386.89,776.83 387.61,776.70 388.30,776.47 388.96,776.14"/>
    </edge>
    <edge id=":1598_0" function="internal">
        <lane id=":1598_0_0" index="0" disallow="pedestrian" speed="9.29" length="17.76" shape="774.74,903.76 773.03,906.50 769.83,908.12 765.13,908.61 758.95,907.99"/>
    </edge>
    <edge id=":1598_1" function="internal">
        <lane id=":1598_1_0" index="0" disallow="pedestrian" speed="6.40" length="7.93" shape="759.49,904.83 761.63,904.90 763.35,904.29 764.65,903.01 765.53,901.06"/>
        <lane id=":1598_1_1" index="1" disallow="pedestrian" speed="7.25" length="10.45" shape="759.49,904.83 763.01,905.16 765.70,904.79 767.57,903.72 768.60,901.96"/>
    </edge>
    <edge id=":1598_c0" function="crossing" crossingEdges="-1599 1599">
        <lane id=":1598_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="763.43,902.53 775.72,906.13" outlineShape="764.00,900.61 776.28,904.21 776.18,908.34 776.86,907.65 778.20,904.77 776.28,904.21 775.16,908.05 762.87,904.45 760.87,903.33 761.69,903.21 762.47,902.88 763.11,902.33 763.62,901.58"/>
    </edge>
    <edge id=":1598_w0" function="walkingarea">
        <lane id=":1598_w0_0" index="0" allow="pedestrian" speed="2.78" length="13.23" width="4.00" shape="758.68,909.56 758.34,911.54 763.62,912.16 768.11,912.08 771.82,911.30 774.73,909.82 776.86,907.65 778.20,904.77 776.28,904.21 775.14,906.57 773.29,908.35 770.71,909.53 767.42,910.13 763.41,910.14"/>
    </edge>
    <edge id=":1598_w1" function="walkingarea">
        <lane id=":1598_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.14" width="4.00" shape="764.00,900.61 762.08,900.05 760.09,901.28 759.76,903.26 760.79,903.34 761.69,903.21 762.47,902.88 763.11,902.33 763.62,901.58"/>
    </edge>
    <edge id=":1606_w0" function="walkingarea">
        <lane id=":1606_w0_0" index="0" allow="pedestrian" speed="2.78" length="11.60" width="2.00" shape="884.98,737.21 885.97,738.95 879.24,727.13 880.23,728.87"/>
    </edge>
    <edge id=":1668_w0" function="walkingarea">
        <lane id=":1668_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.40" width="2.00" shape="875.73,825.01 874.59,826.65 880.53,818.11 879.39,819.75"/>
    </edge>
    <edge id=":1670_w0" function="walkingarea">
        <lane id=":1670_w0_0" index="0" allow="pedestrian" speed="2.78" length="11.60" width="2.00" shape="530.89,823.96 530.71,821.97 531.97,835.51 531.78,833.52"/>
    </edge>
    <edge id=":1676_0" function="internal">
        <lane id=":1676_0_0" index="0" disallow="pedestrian" speed="8.62" length="15.52" shape="658.22,890.73 653.47,889.44 650.17,887.44 648.31,884.72 647.90,881.29"/>
    </edge>
    <edge id=":1676_1" function="internal">
        <lane id=":1676_1_0" index="0" disallow="pedestrian" speed="6.42" length="3.78" shape="654.28,881.81 654.41,884.02 655.07,885.44"/>
    </edge>
    <edge id=":1676_2" function="internal">
        <lane id=":1676_2_0" index="0" disallow="pedestrian" speed="6.42" length="4.40" shape="655.07,885.44 655.20,885.72 656.65,886.90 658.76,887.58"/>
    </edge>
    <edge id=":1676_c0" function="crossing" crossingEdges="2168 -2168">
        <lane id=":1676_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="657.06,885.66 655.98,891.97" outlineShape="659.03,886.00 657.95,892.31 653.71,893.34 657.61,894.28 657.93,892.41 654.01,891.63 655.09,885.33 655.93,883.23 656.10,883.93 656.52,884.69 657.15,885.29 657.99,885.72"/>
    </edge>
    <edge id=":1676_w0" function="walkingarea">
        <lane id=":1676_w0_0" index="0" allow="pedestrian" speed="2.78" length="11.64" width="4.00" shape="646.30,881.17 644.31,881.01 644.44,884.39 645.40,887.30 647.20,889.75 649.83,891.73 653.30,893.24 657.61,894.28 657.95,892.31 654.19,891.41 651.15,890.13 648.85,888.46 647.27,886.41 646.42,883.98"/>
    </edge>
    <edge id=":1676_w1" function="walkingarea">
        <lane id=":1676_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.23" width="4.00" shape="659.03,886.00 659.37,884.03 657.86,882.10 655.87,881.94 655.88,883.02 656.10,883.93 656.52,884.69 657.15,885.29 657.99,885.72"/>
    </edge>
    <edge id=":1940_0" function="internal">
        <lane id=":1940_0_0" index="0" disallow="pedestrian" speed="6.26" length="5.81" shape="657.37,130.59 656.78,127.76 655.44,126.07 654.70,125.88"/>
    </edge>
    <edge id=":1940_1" function="internal">
        <lane id=":1940_1_0" index="0" disallow="pedestrian" speed="13.89" length="22.68" shape="657.37,130.59 656.47,124.50 655.05,119.99 653.57,115.22 652.50,108.37"/>
        <lane id=":1940_1_1" index="1" disallow="pedestrian" speed="13.89" length="22.68" shape="657.37,130.59 655.69,108.10"/>
    </edge>
    <edge id=":1940_3" function="internal">
        <lane id=":1940_3_0" index="0" disallow="pedestrian" speed="11.56" length="4.44" shape="657.37,130.59 657.75,126.17"/>
    </edge>
    <edge id=":1940_14" function="internal">
        <lane id=":1940_14_0" index="0" disallow="pedestrian" speed="6.26" length="4.28" shape="654.70,125.88 653.36,125.53 650.53,126.13"/>
    </edge>
    <edge id=":1940_15" function="internal">
        <lane id=":1940_15_0" index="0" disallow="pedestrian" speed="11.56" length="15.79" shape="657.75,126.17 657.78,125.86 659.64,121.60 662.95,117.81 667.71,114.49"/>
    </edge>
    <edge id=":1940_4" function="internal">
        <lane id=":1940_4_0" index="0" disallow="pedestrian" speed="10.05" length="10.44" shape="670.84,120.08 666.24,122.94 662.99,125.62 662.50,126.26"/>
    </edge>
    <edge id=":1940_5" function="internal">
        <lane id=":1940_5_0" index="0" disallow="pedestrian" speed="13.89" length="21.30" shape="670.84,120.08 665.09,122.73 660.74,123.76 656.37,124.46 650.53,126.13"/>
    </edge>
    <edge id=":1940_6" function="internal">
        <lane id=":1940_6_0" index="0" disallow="pedestrian" speed="8.48" length="4.48" shape="669.27,117.29 665.07,118.83"/>
    </edge>
    <edge id=":1940_16" function="internal">
        <lane id=":1940_16_0" index="0" disallow="pedestrian" speed="10.05" length="4.66" shape="662.50,126.26 661.10,128.10 660.56,130.39"/>
    </edge>
    <edge id=":1940_17" function="internal">
        <lane id=":1940_17_0" index="0" disallow="pedestrian" speed="8.48" length="16.83" shape="665.07,118.83 663.82,119.29 659.75,118.43 657.04,114.70 655.69,108.10"/>
    </edge>
    <edge id=":1940_7" function="internal">
        <lane id=":1940_7_0" index="0" disallow="pedestrian" speed="6.19" length="6.50" shape="658.88,107.84 659.57,110.93 661.01,112.60 662.13,112.73"/>
    </edge>
    <edge id=":1940_8" function="internal">
        <lane id=":1940_8_0" index="0" disallow="pedestrian" speed="13.89" length="22.61" shape="658.88,107.84 660.56,130.39"/>
    </edge>
    <edge id=":1940_9" function="internal">
        <lane id=":1940_9_0" index="0" disallow="pedestrian" speed="10.91" length="7.03" shape="658.88,107.84 658.81,114.53 658.73,114.86"/>
    </edge>
    <edge id=":1940_18" function="internal">
        <lane id=":1940_18_0" index="0" disallow="pedestrian" speed="6.19" length="4.24" shape="662.13,112.73 663.20,112.86 666.14,111.70"/>
    </edge>
    <edge id=":1940_19" function="internal">
        <lane id=":1940_19_0" index="0" disallow="pedestrian" speed="10.91" length="14.66" shape="658.73,114.86 657.40,119.81 654.64,123.68 650.53,126.13"/>
    </edge>
    <edge id=":1940_10" function="internal">
        <lane id=":1940_10_0" index="0" disallow="pedestrian" speed="8.65" length="9.32" shape="648.34,120.12 650.46,118.70 651.87,116.27 652.55,112.82 652.54,112.38"/>
    </edge>
    <edge id=":1940_11" function="internal">
        <lane id=":1940_11_0" index="0" disallow="pedestrian" speed="13.89" length="19.99" shape="648.34,120.12 653.81,118.05 657.49,116.45 661.04,114.58 666.14,111.70"/>
        <lane id=":1940_11_1" index="1" disallow="pedestrian" speed="13.89" length="19.99" shape="649.43,123.12 655.05,121.01 658.82,119.36 662.47,117.44 667.71,114.49"/>
    </edge>
    <edge id=":1940_13" function="internal">
        <lane id=":1940_13_0" index="0" disallow="pedestrian" speed="7.81" length="5.25" shape="649.43,123.12 654.04,122.15 654.56,122.28"/>
    </edge>
    <edge id=":1940_20" function="internal">
        <lane id=":1940_20_0" index="0" disallow="pedestrian" speed="8.65" length="4.01" shape="652.54,112.38 652.50,108.37"/>
    </edge>
    <edge id=":1940_21" function="internal">
        <lane id=":1940_21_0" index="0" disallow="pedestrian" speed="7.81" length="11.18" shape="654.56,122.28 657.43,123.04 659.60,125.78 660.56,130.39"/>
    </edge>
    <edge id=":1940_c0" function="crossing" crossingEdges="-1941 1941">
        <lane id=":1940_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="662.03,128.30 655.64,128.70" outlineShape="662.16,130.29 655.77,130.69 655.56,129.31 655.12,128.28 654.45,127.59 653.56,127.26 655.52,126.70 661.90,126.30 664.29,126.53 663.11,127.81 662.36,129.11"/>
    </edge>
    <edge id=":1940_c1" function="crossing" crossingEdges="2343 -2343">
        <lane id=":1940_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="663.61,111.29 669.88,122.45" outlineShape="665.36,110.31 671.62,121.47 668.67,123.22 668.20,123.55 668.13,123.43 661.87,112.27 661.20,110.27 661.91,110.91 662.83,111.13 663.98,110.93"/>
    </edge>
    <edge id=":1940_c2" function="crossing" crossingEdges="2313 -2313">
        <lane id=":1940_c2_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="651.07,110.49 660.64,109.71" outlineShape="650.91,108.50 660.48,107.71 660.73,109.20 661.20,110.27 661.91,110.91 662.83,111.13 660.80,111.70 651.24,112.48 650.94,112.51 651.02,111.20"/>
    </edge>
    <edge id=":1940_c3" function="crossing" crossingEdges="2305 -2305">
        <lane id=":1940_c3_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="652.96,126.95 649.66,117.93" outlineShape="651.08,127.63 647.75,118.52 648.94,117.94 649.84,116.87 650.49,115.38 651.54,117.24 654.84,126.26 655.13,128.31 654.45,127.59 653.56,127.26 652.43,127.27"/>
    </edge>
    <edge id=":1940_w0" function="walkingarea">
        <lane id=":1940_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.35" width="4.00" shape="651.08,127.63 651.77,129.51 653.77,130.82 655.77,130.69 655.56,129.31 655.12,128.28 654.45,127.59 653.56,127.26 652.43,127.27"/>
    </edge>
    <edge id=":1940_w1" function="walkingarea">
        <lane id=":1940_w1_0" index="0" allow="pedestrian" speed="2.78" length="8.03" width="4.00" shape="662.16,130.29 664.15,130.17 672.60,123.22 671.62,121.47 668.67,123.22 666.27,124.86 664.42,126.39 663.11,127.81 662.36,129.11"/>
    </edge>
    <edge id=":1940_w2" function="walkingarea">
        <lane id=":1940_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.36" width="4.00" shape="665.36,110.31 664.38,108.56 662.47,107.55 660.48,107.71 660.73,109.20 661.20,110.27 661.91,110.91 662.83,111.13 663.98,110.93"/>
    </edge>
    <edge id=":1940_w3" function="walkingarea">
        <lane id=":1940_w3_0" index="0" allow="pedestrian" speed="2.78" length="6.48" width="4.00" shape="650.91,108.50 648.92,108.66 647.10,116.74 647.79,118.62 648.94,117.94 649.84,116.87 650.49,115.38 650.88,113.49 651.02,111.20"/>
    </edge>
    <edge id=":2_0" function="internal">
        <lane id=":2_0_0" index="0" disallow="pedestrian" speed="12.22" length="15.24" shape="588.31,532.63 584.76,533.50 581.52,535.16 578.59,537.59 575.97,540.80"/>
    </edge>
    <edge id=":2_1" function="internal">
        <lane id=":2_1_0" index="0" disallow="pedestrian" speed="11.91" length="14.56" shape="588.31,532.63 584.13,532.87 580.44,532.42 577.24,531.30 574.51,529.49"/>
    </edge>
    <edge id=":2_2" function="internal">
        <lane id=":2_2_0" index="0" disallow="pedestrian" speed="10.21" length="6.17" shape="578.70,524.65 581.54,526.91 583.70,528.27"/>
    </edge>
    <edge id=":2_3" function="internal">
        <lane id=":2_3_0" index="0" disallow="pedestrian" speed="8.61" length="15.17" shape="576.61,527.07 578.63,529.72 579.20,532.89 578.31,536.58 575.97,540.80"/>
    </edge>
    <edge id=":2_6" function="internal">
        <lane id=":2_6_0" index="0" disallow="pedestrian" speed="10.21" length="4.42" shape="583.70,528.27 584.01,528.46 586.13,529.31 587.89,529.45"/>
    </edge>
    <edge id=":2_4" function="internal">
        <lane id=":2_4_0" index="0" disallow="pedestrian" speed="6.40" length="7.95" shape="573.33,538.99 574.29,537.07 574.45,535.25 573.83,533.53 572.42,531.91"/>
    </edge>
    <edge id=":2_5" function="internal">
        <lane id=":2_5_0" index="0" disallow="pedestrian" speed="13.23" length="17.92" shape="573.33,538.99 576.39,535.25 579.84,532.42 583.67,530.49 587.89,529.45"/>
    </edge>
    <edge id=":2_c0" function="crossing" crossingEdges="412 -412">
        <lane id=":2_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="585.70,528.13 586.53,534.47" outlineShape="587.68,527.87 588.51,534.21 586.34,534.67 584.62,535.31 583.43,526.27 584.47,526.92 585.71,527.52 586.78,527.83"/>
    </edge>
    <edge id=":2_c1" function="crossing" crossingEdges="-3 3">
        <lane id=":2_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="572.88,534.43 581.26,524.75" outlineShape="571.37,533.12 579.75,523.44 579.81,523.37 579.75,523.44 581.49,524.89 582.90,525.92 582.77,526.06 574.39,535.74 572.55,537.09 572.78,536.30 572.80,535.46 572.57,534.65 572.09,533.87"/>
    </edge>
    <edge id=":2_c2" function="crossing" crossingEdges="408 -408">
        <lane id=":2_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="578.42,540.05 573.14,536.44" outlineShape="577.29,541.70 572.01,538.09 572.52,537.18 572.78,536.30 572.80,535.46 572.57,534.65 572.14,533.95 574.27,534.79 579.55,538.40 579.88,538.62 578.86,539.66"/>
    </edge>
    <edge id=":2_w0" function="walkingarea">
        <lane id=":2_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.29" width="4.00" shape="577.29,541.70 578.94,542.83 588.78,536.20 588.51,534.21 586.34,534.67 584.29,535.44 582.36,536.53 580.55,537.93 578.86,539.66"/>
    </edge>
    <edge id=":2_w1" function="walkingarea">
        <lane id=":2_w1_0" index="0" allow="pedestrian" speed="2.78" length="5.42" width="4.00" shape="587.68,527.87 587.42,525.89 581.06,521.93 579.75,523.44 581.49,524.89 583.07,526.05 584.47,526.92 585.71,527.52 586.78,527.83"/>
    </edge>
    <edge id=":2_w2" function="walkingarea">
        <lane id=":2_w2_0" index="0" allow="pedestrian" speed="2.78" length="2.87" width="4.00" shape="571.37,533.12 570.06,534.63 570.36,536.96 572.01,538.09 572.52,537.18 572.78,536.30 572.80,535.46 572.57,534.65 572.09,533.87"/>
    </edge>
    <edge id=":2052_w0" function="walkingarea">
        <lane id=":2052_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.80" width="2.00" shape="0.04,563.92 0.05,561.92 -0.05,578.72 -0.04,576.72"/>
    </edge>
    <edge id=":2054_w0" function="walkingarea">
        <lane id=":2054_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.40" width="2.00" shape="104.42,647.21 102.48,647.72 112.54,645.06 110.60,645.57"/>
    </edge>
    <edge id=":2058_w0" function="walkingarea">
        <lane id=":2058_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.40" width="2.00" shape="120.80,477.13 122.70,477.74 112.80,474.58 114.70,475.19"/>
    </edge>
    <edge id=":210_0" function="internal">
        <lane id=":210_0_0" index="0" disallow="pedestrian" speed="6.48" length="7.83" shape="370.05,542.74 369.32,538.81 367.84,536.59 366.71,536.33"/>
    </edge>
    <edge id=":210_1" function="internal">
        <lane id=":210_1_0" index="0" disallow="pedestrian" speed="13.89" length="21.54" shape="370.05,542.74 369.80,536.61 369.62,532.12 368.71,527.70 366.27,521.78"/>
    </edge>
    <edge id=":210_2" function="internal">
        <lane id=":210_2_0" index="0" disallow="pedestrian" speed="9.12" length="21.57" shape="370.05,542.74 370.52,535.14 373.27,530.75 378.32,529.57 381.77,530.53"/>
    </edge>
    <edge id=":210_14" function="internal">
        <lane id=":210_14_0" index="0" disallow="pedestrian" speed="6.48" length="4.37" shape="366.71,536.33 365.60,536.08 362.60,537.29"/>
    </edge>
    <edge id=":210_15" function="internal">
        <lane id=":210_15_0" index="0" disallow="pedestrian" speed="9.12" length="4.04" shape="381.77,530.53 385.66,531.61"/>
    </edge>
    <edge id=":210_3" function="internal">
        <lane id=":210_3_0" index="0" disallow="pedestrian" speed="6.18" length="6.78" shape="383.14,537.49 379.99,536.62 377.82,537.12 377.14,538.21"/>
    </edge>
    <edge id=":210_4" function="internal">
        <lane id=":210_4_0" index="0" disallow="pedestrian" speed="13.68" length="18.95" shape="383.14,537.49 375.80,534.75 369.65,533.35 364.84,533.29"/>
    </edge>
    <edge id=":210_5" function="internal">
        <lane id=":210_5_0" index="0" disallow="pedestrian" speed="13.89" length="24.22" shape="383.14,537.49 376.07,534.77 371.05,532.65 367.13,529.37 363.39,523.17"/>
        <lane id=":210_5_1" index="1" disallow="pedestrian" speed="13.89" length="24.22" shape="384.40,534.55 377.95,532.11 373.32,530.27 369.70,527.38 366.27,521.78"/>
    </edge>
    <edge id=":210_16" function="internal">
        <lane id=":210_16_0" index="0" disallow="pedestrian" speed="6.18" length="4.21" shape="377.14,538.21 376.64,539.01 376.44,542.27"/>
    </edge>
    <edge id=":210_17" function="internal">
        <lane id=":210_17_0" index="0" disallow="pedestrian" speed="13.68" length="4.12" shape="364.84,533.29 364.70,533.29 360.93,534.56"/>
    </edge>
    <edge id=":210_7" function="internal">
        <lane id=":210_7_0" index="0" disallow="pedestrian" speed="13.89" length="14.49" shape="372.04,519.01 374.84,523.40 377.87,525.52 381.70,526.81 383.15,527.32"/>
    </edge>
    <edge id=":210_8" function="internal">
        <lane id=":210_8_0" index="0" disallow="pedestrian" speed="13.89" length="23.35" shape="372.04,519.01 374.77,525.48 375.84,530.21 376.10,535.15 376.44,542.27"/>
        <lane id=":210_8_1" index="1" disallow="pedestrian" speed="13.89" length="23.35" shape="369.16,520.39 371.74,526.55 372.72,531.04 372.94,535.75 373.25,542.51"/>
    </edge>
    <edge id=":210_10" function="internal">
        <lane id=":210_10_0" index="0" disallow="pedestrian" speed="9.29" length="13.98" shape="369.16,520.39 369.91,523.92 368.80,527.46 365.80,531.00 364.17,532.19"/>
    </edge>
    <edge id=":210_18" function="internal">
        <lane id=":210_18_0" index="0" disallow="pedestrian" speed="13.89" length="4.01" shape="383.15,527.32 386.93,528.67"/>
    </edge>
    <edge id=":210_19" function="internal">
        <lane id=":210_19_0" index="0" disallow="pedestrian" speed="9.29" length="4.01" shape="364.17,532.19 360.93,534.56"/>
    </edge>
    <edge id=":210_11" function="internal">
        <lane id=":210_11_0" index="0" disallow="pedestrian" speed="7.27" length="6.14" shape="359.26,531.83 361.92,529.82 363.50,527.70 363.53,527.54"/>
    </edge>
    <edge id=":210_12" function="internal">
        <lane id=":210_12_0" index="0" disallow="pedestrian" speed="13.89" length="23.43" shape="359.26,531.83 365.07,529.27 371.41,528.38 378.27,529.16 381.85,530.35"/>
    </edge>
    <edge id=":210_13" function="internal">
        <lane id=":210_13_0" index="0" disallow="pedestrian" speed="8.71" length="19.17" shape="359.26,531.83 364.87,529.60 369.07,530.63 371.86,534.93 372.52,538.55"/>
    </edge>
    <edge id=":210_20" function="internal">
        <lane id=":210_20_0" index="0" disallow="pedestrian" speed="7.27" length="4.50" shape="363.53,527.54 363.99,525.49 363.39,523.17"/>
    </edge>
    <edge id=":210_21" function="internal">
        <lane id=":210_21_0" index="0" disallow="pedestrian" speed="13.89" length="4.01" shape="381.85,530.35 385.66,531.61"/>
    </edge>
    <edge id=":210_22" function="internal">
        <lane id=":210_22_0" index="0" disallow="pedestrian" speed="8.71" length="4.02" shape="372.52,538.55 373.25,542.51"/>
    </edge>
    <edge id=":210_c0" function="crossing" crossingEdges="267 -267">
        <lane id=":210_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="377.88,540.16 368.31,540.87" outlineShape="378.03,542.15 368.46,542.86 368.36,542.87 368.46,542.86 368.18,540.81 367.67,539.30 367.40,538.93 368.16,538.87 377.74,538.16 379.85,538.39 378.96,538.71 378.36,539.45 378.05,540.60"/>
    </edge>
    <edge id=":210_c1" function="crossing" crossingEdges="-211 211">
        <lane id=":210_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="385.72,526.41 380.67,538.17" outlineShape="387.56,527.20 382.51,538.96 382.47,539.05 382.51,538.96 381.03,538.47 379.85,538.39 378.96,538.71 378.36,539.45 378.83,537.38 383.88,525.62 383.79,525.83 384.11,525.92"/>
    </edge>
    <edge id=":210_c2" function="crossing" crossingEdges="239 -239">
        <lane id=":210_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="362.82,525.67 374.35,520.11" outlineShape="361.95,523.86 373.48,518.31 375.25,521.35 375.61,521.73 360.27,529.11 361.12,528.32 361.89,527.23 362.29,526.12 362.31,525.00"/>
    </edge>
    <edge id=":210_c3" function="crossing" crossingEdges="241 -241">
        <lane id=":210_c3_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="365.15,537.61 360.13,529.42" outlineShape="363.44,538.65 358.42,530.47 358.37,530.38 359.96,529.40 361.12,528.32 361.48,527.81 361.83,528.38 366.85,536.56 367.26,538.74 366.95,538.32 366.00,537.89 364.83,538.00"/>
    </edge>
    <edge id=":210_w0" function="walkingarea">
        <lane id=":210_w0_0" index="0" allow="pedestrian" speed="2.78" length="4.05" width="4.00" shape="363.44,538.65 364.49,540.36 366.46,543.01 368.46,542.86 368.18,540.81 367.67,539.30 366.95,538.32 366.00,537.89 364.83,538.00"/>
    </edge>
    <edge id=":210_w1" function="walkingarea">
        <lane id=":210_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.36" width="4.00" shape="378.03,542.15 380.03,542.00 381.72,540.80 382.51,538.96 381.03,538.47 379.85,538.39 378.96,538.71 378.36,539.45 378.05,540.60"/>
    </edge>
    <edge id=":210_w2" function="walkingarea">
        <lane id=":210_w2_0" index="0" allow="pedestrian" speed="2.78" length="10.43" width="4.00" shape="387.56,527.20 388.35,525.36 375.28,517.44 373.48,518.31 375.25,521.35 377.04,523.22 379.01,524.34 381.31,525.10 384.11,525.92"/>
    </edge>
    <edge id=":210_w3" function="walkingarea">
        <lane id=":210_w3_0" index="0" allow="pedestrian" speed="2.78" length="4.46" width="4.00" shape="361.95,523.86 360.15,524.73 357.38,528.76 358.42,530.47 359.96,529.40 361.12,528.32 361.89,527.23 362.29,526.12 362.31,525.00"/>
    </edge>
    <edge id=":220_0" function="internal">
        <lane id=":220_0_0" index="0" disallow="pedestrian" speed="6.49" length="7.30" shape="326.87,447.31 325.14,444.87 323.06,444.00 321.09,444.57"/>
    </edge>
    <edge id=":220_1" function="internal">
        <lane id=":220_1_0" index="0" disallow="pedestrian" speed="13.89" length="21.31" shape="326.87,447.31 323.14,440.63 319.07,435.40 314.67,431.62 313.57,431.08"/>
    </edge>
    <edge id=":220_2" function="internal">
        <lane id=":220_2_0" index="0" disallow="pedestrian" speed="13.89" length="22.96" shape="329.76,445.92 326.71,439.64 324.86,434.93 324.13,430.26 324.49,424.08"/>
    </edge>
    <edge id=":220_14" function="internal">
        <lane id=":220_14_0" index="0" disallow="pedestrian" speed="6.49" length="4.09" shape="321.09,444.57 320.63,444.71 317.84,446.99"/>
    </edge>
    <edge id=":220_15" function="internal">
        <lane id=":220_15_0" index="0" disallow="pedestrian" speed="13.89" length="4.04" shape="313.57,431.08 309.94,429.29"/>
    </edge>
    <edge id=":220_3" function="internal">
        <lane id=":220_3_0" index="0" disallow="pedestrian" speed="13.89" length="15.38" shape="330.84,424.83 330.53,430.45 331.23,434.31 332.91,438.01 333.71,439.58"/>
        <lane id=":220_3_1" index="1" disallow="pedestrian" speed="13.89" length="17.20" shape="327.67,424.45 327.30,430.62 328.02,434.85 329.80,438.91 330.84,440.96"/>
    </edge>
    <edge id=":220_5" function="internal">
        <lane id=":220_5_0" index="0" disallow="pedestrian" speed="13.89" length="24.90" shape="327.67,424.45 326.72,431.88 325.41,436.98 322.77,441.45 317.84,446.99"/>
        <lane id=":220_5_1" index="1" disallow="pedestrian" speed="13.89" length="24.90" shape="327.67,424.45 326.34,431.39 324.16,435.82 320.70,439.65 315.54,444.76"/>
    </edge>
    <edge id=":220_7" function="internal">
        <lane id=":220_7_0" index="0" disallow="pedestrian" speed="9.09" length="17.41" shape="327.67,424.45 326.11,428.59 322.63,430.78 317.24,431.01 313.85,430.21"/>
    </edge>
    <edge id=":220_16" function="internal">
        <lane id=":220_16_0" index="0" disallow="pedestrian" speed="13.89" length="4.00" shape="333.71,439.58 335.52,443.15"/>
        <lane id=":220_16_1" index="1" disallow="pedestrian" speed="13.89" length="4.00" shape="330.84,440.96 332.64,444.54"/>
    </edge>
    <edge id=":220_17" function="internal">
        <lane id=":220_17_0" index="0" disallow="pedestrian" speed="9.09" length="4.01" shape="313.85,430.21 309.94,429.29"/>
    </edge>
    <edge id=":220_8" function="internal">
        <lane id=":220_8_0" index="0" disallow="pedestrian" speed="7.84" length="10.23" shape="310.94,426.25 316.58,427.68 320.73,427.80 320.96,427.69"/>
    </edge>
    <edge id=":220_9" function="internal">
        <lane id=":220_9_0" index="0" disallow="pedestrian" speed="13.89" length="25.15" shape="310.94,426.25 318.03,429.27 324.02,433.32 328.89,438.41 330.54,441.11"/>
    </edge>
    <edge id=":220_10" function="internal">
        <lane id=":220_10_0" index="0" disallow="pedestrian" speed="9.11" length="21.12" shape="310.94,426.25 317.63,429.50 320.63,433.67 319.93,438.76 317.92,441.51"/>
    </edge>
    <edge id=":220_18" function="internal">
        <lane id=":220_18_0" index="0" disallow="pedestrian" speed="7.84" length="5.40" shape="320.96,427.69 323.36,426.60 324.49,424.08"/>
    </edge>
    <edge id=":220_19" function="internal">
        <lane id=":220_19_0" index="0" disallow="pedestrian" speed="13.89" length="4.02" shape="330.54,441.11 332.64,444.54"/>
    </edge>
    <edge id=":220_20" function="internal">
        <lane id=":220_20_0" index="0" disallow="pedestrian" speed="9.11" length="4.04" shape="317.92,441.51 315.54,444.76"/>
    </edge>
    <edge id=":220_11" function="internal">
        <lane id=":220_11_0" index="0" disallow="pedestrian" speed="6.19" length="6.62" shape="310.93,440.32 312.83,437.73 313.13,435.53 312.43,434.56"/>
    </edge>
    <edge id=":220_12" function="internal">
        <lane id=":220_12_0" index="0" disallow="pedestrian" speed="13.89" length="21.92" shape="310.93,440.32 315.99,435.97 320.03,433.07 322.91,429.74 324.49,424.08"/>
    </edge>
    <edge id=":220_13" function="internal">
        <lane id=":220_13_0" index="0" disallow="pedestrian" speed="9.27" length="20.62" shape="313.23,442.54 319.06,437.89 324.24,436.67 328.77,438.88 330.35,441.20"/>
    </edge>
    <edge id=":220_21" function="internal">
        <lane id=":220_21_0" index="0" disallow="pedestrian" speed="6.19" length="4.23" shape="312.43,434.56 311.84,433.74 308.95,432.34"/>
    </edge>
    <edge id=":220_22" function="internal">
        <lane id=":220_22_0" index="0" disallow="pedestrian" speed="9.27" length="4.05" shape="330.35,441.20 332.64,444.54"/>
    </edge>
    <edge id=":220_c0" function="crossing" crossingEdges="-239 239">
        <lane id=":220_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="336.10,440.65 324.56,446.20" outlineShape="336.97,442.45 325.43,448.01 324.67,446.79 323.78,446.07 322.76,445.83 322.06,446.00 323.70,444.40 335.23,438.85"/>
    </edge>
    <edge id=":220_c1" function="crossing" crossingEdges="-221 221">
        <lane id=":220_c1_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="322.66,425.88 332.20,427.00" outlineShape="322.90,423.89 332.43,425.02 332.53,425.03 332.43,425.02 332.13,428.85 332.14,429.01 331.96,428.99 322.43,427.87 320.13,426.23 321.39,425.95 322.44,425.14"/>
    </edge>
    <edge id=":220_c2" function="crossing" crossingEdges="282 -282">
        <lane id=":220_c2_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="310.35,434.48 313.33,425.35" outlineShape="308.45,433.86 311.43,424.73 311.46,424.64 311.43,424.73 314.79,425.70 315.29,425.80 315.23,425.97 312.25,435.10 311.24,436.95 311.25,436.00 310.80,435.17 309.86,434.45"/>
    </edge>
    <edge id=":220_c3" function="crossing" crossingEdges="364 -364">
        <lane id=":220_c3_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="320.38,446.66 311.17,437.77" outlineShape="318.99,448.10 309.78,439.21 310.75,438.02 311.24,436.95 311.25,436.00 310.80,435.17 312.56,436.33 321.77,445.22 322.47,445.90 321.63,446.10 320.37,446.85"/>
    </edge>
    <edge id=":220_w0" function="walkingarea">
        <lane id=":220_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.92" width="4.00" shape="318.99,448.10 320.43,449.49 323.63,448.87 325.43,448.01 324.67,446.79 323.78,446.07 322.76,445.83 321.63,446.10 320.37,446.85"/>
    </edge>
    <edge id=":220_w1" function="walkingarea">
        <lane id=":220_w1_0" index="0" allow="pedestrian" speed="2.78" length="11.32" width="4.00" shape="336.97,442.45 338.77,441.59 334.42,425.25 332.43,425.02 332.13,428.85 332.27,431.71 332.84,434.05 333.82,436.31 335.20,438.96"/>
    </edge>
    <edge id=":220_w2" function="walkingarea">
        <lane id=":220_w2_0" index="0" allow="pedestrian" speed="2.78" length="7.30" width="4.00" shape="322.90,423.89 320.91,423.66 312.05,422.83 311.43,424.73 314.79,425.70 317.57,426.23 319.77,426.31 321.39,425.95 322.44,425.14"/>
    </edge>
    <edge id=":220_w3" function="walkingarea">
        <lane id=":220_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.36" width="4.00" shape="308.45,433.86 307.83,435.76 308.34,437.82 309.78,439.21 310.75,438.02 311.24,436.95 311.25,436.00 310.80,435.17 309.86,434.45"/>
    </edge>
    <edge id=":2303_0" function="internal">
        <lane id=":2303_0_0" index="0" disallow="pedestrian" speed="5.75" length="3.05" shape="532.65,169.22 531.95,169.56 531.36,170.01 530.89,170.59 530.54,171.29"/>
    </edge>
    <edge id=":2303_1" function="internal">
        <lane id=":2303_1_0" index="0" disallow="pedestrian" speed="9.17" length="8.48" shape="524.58,168.95 525.56,167.02 526.87,165.42 528.50,164.15 530.45,163.21"/>
        <lane id=":2303_1_1" index="1" disallow="pedestrian" speed="7.65" length="5.76" shape="527.56,170.12 528.22,168.81 529.11,167.72 530.22,166.85 531.55,166.21"/>
    </edge>
    <edge id=":2303_c0" function="crossing" crossingEdges="-2305 2305">
        <lane id=":2303_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="528.03,162.39 531.32,171.41" outlineShape="529.91,161.70 533.24,170.81 532.03,171.87 533.89,172.60 533.20,170.72 529.44,172.09 526.15,163.08 526.39,163.73 526.96,163.24 528.35,162.39"/>
    </edge>
    <edge id=":2303_w0" function="walkingarea">
        <lane id=":2303_w0_0" index="0" allow="pedestrian" speed="2.78" length="1.63" width="4.00" shape="532.03,171.87 533.89,172.60 533.20,170.72 532.93,170.84 532.69,170.99 532.48,171.16 532.30,171.37 532.15,171.60"/>
    </edge>
    <edge id=":2303_w1" function="walkingarea">
        <lane id=":2303_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.91" width="4.00" shape="529.91,161.70 529.22,159.83 527.40,160.63 525.77,161.63 524.34,162.83 523.11,164.23 522.07,165.84 521.22,167.64 523.09,168.37 523.80,166.83 524.69,165.46 525.74,164.27 526.96,163.24 528.35,162.39"/>
    </edge>
    <edge id=":2312_w0" function="walkingarea">
        <lane id=":2312_w0_0" index="0" allow="pedestrian" speed="2.78" length="11.60" width="2.00" shape="651.63,-0.26 653.62,-0.42 640.07,0.69 642.06,0.52"/>
    </edge>
    <edge id=":2342_0" function="internal">
        <lane id=":2342_0_0" index="0" disallow="pedestrian" speed="5.37" length="5.53" shape="768.39,69.19 767.41,68.06 766.28,67.49 765.02,67.48 763.62,68.02"/>
        <lane id=":2342_0_1" index="1" disallow="pedestrian" speed="7.12" length="10.44" shape="771.07,67.44 769.21,65.31 767.08,64.23 764.70,64.20 762.05,65.23"/>
    </edge>
    <edge id=":2342_2" function="internal">
        <lane id=":2342_2_0" index="0" disallow="pedestrian" speed="9.70" length="20.27" shape="758.92,59.65 764.05,57.65 768.68,57.70 772.81,59.80 776.43,63.94"/>
        <lane id=":2342_2_1" index="1" disallow="pedestrian" speed="8.51" length="15.36" shape="760.49,62.44 764.37,60.93 767.88,60.96 771.01,62.55 773.75,65.69"/>
    </edge>
    <edge id=":2342_c0" function="crossing" crossingEdges="-2344 2344">
        <lane id=":2342_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="776.68,61.40 765.96,68.39" outlineShape="777.77,63.07 767.05,70.07 764.40,69.42 765.38,71.16 767.05,70.07 764.87,66.72 775.59,59.72 775.28,59.92"/>
    </edge>
    <edge id=":2342_w0" function="walkingarea">
        <lane id=":2342_w0_0" index="0" allow="pedestrian" speed="2.78" length="1.93" width="4.00" shape="764.40,69.42 765.38,71.16 767.05,70.07 766.70,69.61 766.31,69.30 765.88,69.12 765.42,69.08 764.93,69.18"/>
    </edge>
    <edge id=":2342_w1" function="walkingarea">
        <lane id=":2342_w1_0" index="0" allow="pedestrian" speed="2.78" length="14.42" width="4.00" shape="777.77,63.07 779.45,61.98 776.44,58.17 773.15,55.52 769.58,54.03 765.73,53.70 761.58,54.52 757.16,56.51 758.14,58.25 762.04,56.50 765.68,55.78 769.08,56.07 772.23,57.38 775.13,59.72"/>
    </edge>
    <edge id=":2353_w0" function="walkingarea">
        <lane id=":2353_w0_0" index="0" allow="pedestrian" speed="2.78" length="11.60" width="2.00" shape="891.75,247.30 890.15,248.49 901.08,240.40 899.47,241.59"/>
    </edge>
    <edge id=":236_0" function="internal">
        <lane id=":236_0_0" index="0" disallow="pedestrian" speed="9.03" length="8.71" shape="414.74,256.60 412.51,256.69 410.12,257.88 407.55,260.18 407.32,260.46"/>
    </edge>
    <edge id=":236_1" function="internal">
        <lane id=":236_1_0" index="0" disallow="pedestrian" speed="13.89" length="16.06" shape="414.74,256.60 410.07,255.63 406.85,255.11 403.61,254.73 398.87,254.21"/>
    </edge>
    <edge id=":236_7" function="internal">
        <lane id=":236_7_0" index="0" disallow="pedestrian" speed="9.03" length="4.01" shape="407.32,260.46 404.81,263.59"/>
    </edge>
    <edge id=":236_2" function="internal">
        <lane id=":236_2_0" index="0" disallow="pedestrian" speed="13.89" length="16.55" shape="399.61,247.85 404.54,248.40 407.92,248.79 411.26,249.34 416.12,250.35"/>
        <lane id=":236_2_1" index="1" disallow="pedestrian" speed="13.89" length="16.55" shape="399.24,251.03 404.07,251.56 407.38,251.95 410.67,252.49 415.43,253.48"/>
    </edge>
    <edge id=":236_4" function="internal">
        <lane id=":236_4_0" index="0" disallow="pedestrian" speed="7.79" length="5.09" shape="399.24,251.03 404.17,252.29"/>
    </edge>
    <edge id=":236_8" function="internal">
        <lane id=":236_8_0" index="0" disallow="pedestrian" speed="7.79" length="13.46" shape="404.17,252.29 404.61,252.40 407.33,254.95 407.40,258.68 404.81,263.59"/>
    </edge>
    <edge id=":236_5" function="internal">
        <lane id=":236_5_0" index="0" disallow="pedestrian" speed="6.18" length="11.12" shape="402.21,261.73 403.76,258.79 403.72,256.56 402.09,255.03 398.87,254.21"/>
    </edge>
    <edge id=":236_6" function="internal">
        <lane id=":236_6_0" index="0" disallow="pedestrian" speed="10.20" length="16.44" shape="402.21,261.73 405.61,257.60 408.95,254.84 412.22,253.47 415.43,253.48"/>
    </edge>
    <edge id=":236_c0" function="crossing" crossingEdges="-272 272">
        <lane id=":236_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="414.51,248.36 412.44,257.74" outlineShape="416.46,248.79 414.39,258.17 414.37,258.26 414.39,258.17 413.26,258.14 412.03,258.55 410.70,259.40 409.86,260.15 412.55,247.96 412.95,248.04"/>
    </edge>
    <edge id=":236_c1" function="crossing" crossingEdges="366 -366">
        <lane id=":236_c1_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="400.67,256.03 401.78,246.49" outlineShape="398.68,255.80 399.80,246.26 399.81,246.16 399.80,246.26 403.37,246.66 403.77,246.71 402.65,256.26 402.04,258.30 401.91,257.36 401.30,256.63 400.23,256.11"/>
    </edge>
    <edge id=":236_c2" function="crossing" crossingEdges="-237 237">
        <lane id=":236_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="407.28,262.89 402.06,259.17" outlineShape="406.12,264.52 400.90,260.80 400.82,260.75 400.90,260.80 401.71,259.45 402.04,258.30 401.91,257.36 401.30,256.63 403.22,257.54 408.44,261.26 408.63,261.39 407.75,262.38"/>
    </edge>
    <edge id=":236_w0" function="walkingarea">
        <lane id=":236_w0_0" index="0" allow="pedestrian" speed="2.78" length="6.36" width="4.00" shape="406.12,264.52 407.75,265.68 413.96,260.12 414.39,258.17 413.26,258.14 412.03,258.55 410.70,259.40 409.27,260.67 407.75,262.38"/>
    </edge>
    <edge id=":236_w1" function="walkingarea">
        <lane id=":236_w1_0" index="0" allow="pedestrian" speed="2.78" length="10.69" width="4.00" shape="416.46,248.79 416.89,246.84 413.34,246.08 410.70,245.58 408.51,245.24 406.31,244.97 403.64,244.68 400.03,244.27 399.80,246.26 403.37,246.66 406.01,246.95 408.18,247.21 410.34,247.55 412.95,248.04"/>
    </edge>
    <edge id=":236_w2" function="walkingarea">
        <lane id=":236_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.36" width="4.00" shape="398.68,255.80 398.45,257.78 399.28,259.64 400.90,260.80 401.71,259.45 402.04,258.30 401.91,257.36 401.30,256.63 400.23,256.11"/>
    </edge>
    <edge id=":2367_w0" function="walkingarea">
        <lane id=":2367_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.40" width="2.00" shape="938.49,111.94 939.01,113.88 936.33,103.82 936.85,105.76"/>
    </edge>
    <edge id=":240_w0" function="walkingarea">
        <lane id=":240_w0_0" index="0" allow="pedestrian" speed="2.78" length="11.60" width="2.00" shape="302.31,564.86 301.26,563.16 308.37,574.75 307.32,573.05"/>
    </edge>
    <edge id=":26_0" function="internal">
        <lane id=":26_0_0" index="0" disallow="pedestrian" speed="8.63" length="15.75" shape="617.71,405.95 619.26,410.68 619.38,414.58 618.08,417.66 615.35,419.90"/>
        <lane id=":26_0_1" index="1" disallow="pedestrian" speed="7.95" length="13.22" shape="617.71,405.95 618.68,409.41 618.36,412.41 616.75,414.97 613.85,417.07"/>
    </edge>
    <edge id=":26_2" function="internal">
        <lane id=":26_2_0" index="0" disallow="pedestrian" speed="6.44" length="3.96" shape="612.35,414.25 614.18,412.92 615.08,411.48"/>
    </edge>
    <edge id=":26_3" function="internal">
        <lane id=":26_3_0" index="0" disallow="pedestrian" speed="6.44" length="4.36" shape="615.08,411.48 615.19,411.31 615.39,409.42 614.78,407.24"/>
    </edge>
    <edge id=":26_c0" function="crossing" crossingEdges="-38 38">
        <lane id=":26_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="614.12,409.72 619.98,407.14" outlineShape="613.31,407.89 619.17,405.31 622.36,408.28 621.00,404.50 619.26,405.27 620.78,408.97 614.93,411.55 612.74,412.01 613.19,411.54 613.60,410.76 613.76,409.89 613.67,408.93"/>
    </edge>
    <edge id=":26_w0" function="walkingarea">
        <lane id=":26_w0_0" index="0" allow="pedestrian" speed="2.78" length="11.77" width="4.00" shape="616.10,421.31 617.04,423.08 619.88,421.11 621.85,418.69 622.95,415.82 623.17,412.50 622.52,408.73 621.00,404.50 619.17,405.31 620.51,408.99 621.11,412.26 620.97,415.13 620.09,417.60 618.46,419.66"/>
    </edge>
    <edge id=":26_w1" function="walkingarea">
        <lane id=":26_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.28" width="4.00" shape="613.31,407.89 611.48,408.69 610.66,411.07 611.60,412.83 612.52,412.23 613.19,411.54 613.60,410.76 613.76,409.89 613.67,408.93"/>
    </edge>
    <edge id=":266_0" function="internal">
        <lane id=":266_0_0" index="0" disallow="pedestrian" speed="8.33" length="3.49" shape="383.58,650.39 381.46,649.34 380.38,649.03"/>
    </edge>
    <edge id=":266_1" function="internal">
        <lane id=":266_1_0" index="0" disallow="pedestrian" speed="11.03" length="10.95" shape="383.58,650.39 381.00,648.31 379.05,645.47 377.75,641.88 377.69,641.51"/>
    </edge>
    <edge id=":266_7" function="internal">
        <lane id=":266_7_0" index="0" disallow="pedestrian" speed="8.33" length="4.39" shape="380.38,649.03 379.51,648.78 377.71,648.70 376.07,649.11"/>
    </edge>
    <edge id=":266_8" function="internal">
        <lane id=":266_8_0" index="0" disallow="pedestrian" speed="11.03" length="4.01" shape="377.69,641.51 377.08,637.54"/>
    </edge>
    <edge id=":266_2" function="internal">
        <lane id=":266_2_0" index="0" disallow="pedestrian" speed="8.56" length="4.33" shape="383.46,637.07 383.84,639.84 384.29,641.30"/>
        <lane id=":266_2_1" index="1" disallow="pedestrian" speed="9.87" length="7.68" shape="380.27,637.31 380.79,640.86 381.79,643.77 382.34,644.61"/>
    </edge>
    <edge id=":266_4" function="internal">
        <lane id=":266_4_0" index="0" disallow="pedestrian" speed="8.87" length="8.87" shape="380.27,637.31 380.28,641.70 379.58,645.13 379.10,645.98"/>
    </edge>
    <edge id=":266_9" function="internal">
        <lane id=":266_9_0" index="0" disallow="pedestrian" speed="8.56" length="4.48" shape="384.29,641.30 384.53,642.07 385.52,643.75 386.83,644.88"/>
        <lane id=":266_9_1" index="1" disallow="pedestrian" speed="9.87" length="4.21" shape="382.34,644.61 383.26,646.03 385.20,647.63"/>
    </edge>
    <edge id=":266_10" function="internal">
        <lane id=":266_10_0" index="0" disallow="pedestrian" speed="8.87" length="4.46" shape="379.10,645.98 378.18,647.60 376.07,649.11"/>
    </edge>
    <edge id=":266_5" function="internal">
        <lane id=":266_5_0" index="0" disallow="pedestrian" speed="6.65" length="2.70" shape="373.60,643.20 375.24,642.26 375.78,641.65"/>
    </edge>
    <edge id=":266_6" function="internal">
        <lane id=":266_6_0" index="0" disallow="pedestrian" speed="9.69" length="6.81" shape="374.84,646.16 377.21,645.53 379.73,645.57 381.50,646.03"/>
    </edge>
    <edge id=":266_11" function="internal">
        <lane id=":266_11_0" index="0" disallow="pedestrian" speed="6.65" length="4.45" shape="375.78,641.65 376.36,641.00 376.97,639.43 377.08,637.54"/>
    </edge>
    <edge id=":266_12" function="internal">
        <lane id=":266_12_0" index="0" disallow="pedestrian" speed="9.69" length="4.04" shape="381.50,646.03 382.39,646.27 385.20,647.63"/>
    </edge>
    <edge id=":266_c0" function="crossing" crossingEdges="670 -670">
        <lane id=":266_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="385.92,642.48 381.04,650.76" outlineShape="387.64,643.50 382.77,651.77 382.71,651.86 382.77,651.77 381.57,651.13 380.45,650.67 379.40,650.38 378.97,650.34 385.40,639.42 385.52,640.01 385.90,641.22 386.38,642.20 386.96,642.96"/>
    </edge>
    <edge id=":266_c1" function="crossing" crossingEdges="-267 267">
        <lane id=":266_c1_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="375.63,639.65 385.20,638.95" outlineShape="375.48,637.66 385.06,636.95 385.16,636.94 385.06,636.95 385.24,638.59 385.52,640.01 385.80,640.91 385.35,640.94 375.78,641.65 373.58,641.42 373.81,641.30 374.47,640.77 374.97,640.14 375.30,639.42 375.47,638.59"/>
    </edge>
    <edge id=":266_c2" function="crossing" crossingEdges="664 -664">
        <lane id=":266_c2_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="378.54,649.81 374.83,640.96" outlineShape="376.69,650.58 372.99,641.73 372.95,641.64 372.99,641.73 373.81,641.30 374.47,640.77 374.97,640.14 375.30,639.42 375.47,638.59 375.48,638.34 376.68,640.18 380.38,649.04 381.13,650.95 380.45,650.67 379.40,650.38 378.42,650.27 377.52,650.34"/>
    </edge>
    <edge id=":266_w0" function="walkingarea">
        <lane id=":266_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.53" width="4.00" shape="376.69,650.58 377.46,652.43 381.75,653.49 382.77,651.77 381.57,651.13 380.45,650.67 379.40,650.38 378.42,650.27 377.52,650.34"/>
    </edge>
    <edge id=":266_w1" function="walkingarea">
        <lane id=":266_w1_0" index="0" allow="pedestrian" speed="2.78" length="4.09" width="4.00" shape="387.64,643.50 388.65,641.78 387.05,636.80 385.06,636.95 385.24,638.59 385.52,640.01 385.90,641.22 386.38,642.20 386.96,642.96"/>
    </edge>
    <edge id=":266_w2" function="walkingarea">
        <lane id=":266_w2_0" index="0" allow="pedestrian" speed="2.78" length="2.68" width="4.00" shape="375.48,637.66 373.49,637.81 372.21,639.88 372.99,641.73 373.81,641.30 374.47,640.77 374.97,640.14 375.30,639.42 375.47,638.59"/>
    </edge>
    <edge id=":281_0" function="internal">
        <lane id=":281_0_0" index="0" disallow="pedestrian" speed="9.13" length="21.55" shape="237.55,409.03 232.10,406.33 229.19,402.65 228.82,397.96 230.99,392.28"/>
    </edge>
    <edge id=":281_1" function="internal">
        <lane id=":281_1_0" index="0" disallow="pedestrian" speed="6.32" length="5.42" shape="236.58,395.40 235.61,397.96 235.77,400.07 236.12,400.51"/>
    </edge>
    <edge id=":281_2" function="internal">
        <lane id=":281_2_0" index="0" disallow="pedestrian" speed="6.32" length="4.29" shape="236.12,400.51 237.08,401.73 239.54,402.94"/>
    </edge>
    <edge id=":281_c0" function="crossing" crossingEdges="-282 282">
        <lane id=":281_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="238.13,400.80 235.15,409.93" outlineShape="240.07,401.33 237.06,410.55 232.75,410.86 236.44,412.45 237.06,410.55 233.25,409.30 236.23,400.18 237.27,398.35 237.25,398.48 237.42,399.42 237.94,400.23 238.81,400.89"/>
    </edge>
    <edge id=":281_w0" function="walkingarea">
        <lane id=":281_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.73" width="4.00" shape="229.60,391.50 227.85,390.53 225.58,395.63 224.80,400.15 225.49,404.10 227.66,407.46 231.31,410.24 236.44,412.45 237.06,410.55 232.60,408.63 229.43,406.21 227.55,403.29 226.94,399.86 227.63,395.94"/>
    </edge>
    <edge id=":281_w1" function="walkingarea">
        <lane id=":281_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.51" width="4.00" shape="240.04,401.42 240.66,399.52 239.73,397.15 237.98,396.18 237.44,397.40 237.25,398.48 237.42,399.42 237.94,400.23 238.81,400.89"/>
    </edge>
    <edge id=":29_0" function="internal">
        <lane id=":29_0_0" index="0" disallow="pedestrian" speed="6.93" length="8.36" shape="577.79,323.20 576.03,320.56 573.75,319.49 571.11,319.96"/>
    </edge>
    <edge id=":29_1" function="internal">
        <lane id=":29_1_0" index="0" disallow="pedestrian" speed="13.89" length="20.66" shape="577.79,323.20 574.70,317.29 571.14,312.92 566.64,309.47 564.26,308.21"/>
    </edge>
    <edge id=":29_2" function="internal">
        <lane id=":29_2_0" index="0" disallow="pedestrian" speed="13.89" length="25.46" shape="577.79,323.20 575.34,316.85 573.98,311.07 573.66,305.15 574.30,298.39"/>
    </edge>
    <edge id=":29_3" function="internal">
        <lane id=":29_3_0" index="0" disallow="pedestrian" speed="8.48" length="6.60" shape="577.79,323.20 575.93,317.09 575.95,316.87"/>
    </edge>
    <edge id=":29_20" function="internal">
        <lane id=":29_20_0" index="0" disallow="pedestrian" speed="6.93" length="4.04" shape="571.11,319.96 570.96,319.98 567.65,322.03"/>
    </edge>
    <edge id=":29_21" function="internal">
        <lane id=":29_21_0" index="0" disallow="pedestrian" speed="13.89" length="4.00" shape="564.26,308.21 560.72,306.34"/>
    </edge>
    <edge id=":29_22" function="internal">
        <lane id=":29_22_0" index="0" disallow="pedestrian" speed="8.48" length="13.74" shape="575.95,316.87 576.43,312.60 579.31,309.75 584.55,308.52"/>
    </edge>
    <edge id=":29_4" function="internal">
        <lane id=":29_4_0" index="0" disallow="pedestrian" speed="6.22" length="6.09" shape="584.97,314.90 582.03,315.51 580.34,316.89 580.16,317.78"/>
    </edge>
    <edge id=":29_5" function="internal">
        <lane id=":29_5_0" index="0" disallow="pedestrian" speed="13.89" length="15.24" shape="584.97,314.90 579.35,315.45 575.56,316.51 572.14,318.55 570.81,319.58"/>
    </edge>
    <edge id=":29_6" function="internal">
        <lane id=":29_6_0" index="0" disallow="pedestrian" speed="13.89" length="26.26" shape="584.97,314.90 577.04,314.51 571.43,312.52 566.53,309.58 560.72,306.34"/>
    </edge>
    <edge id=":29_7" function="internal">
        <lane id=":29_7_0" index="0" disallow="pedestrian" speed="8.84" length="5.99" shape="584.76,311.71 579.40,311.18 578.90,310.85"/>
    </edge>
    <edge id=":29_23" function="internal">
        <lane id=":29_23_0" index="0" disallow="pedestrian" speed="6.22" length="4.26" shape="580.16,317.78 579.90,319.02 580.72,321.91"/>
    </edge>
    <edge id=":29_24" function="internal">
        <lane id=":29_24_0" index="0" disallow="pedestrian" speed="13.89" length="4.00" shape="570.81,319.58 567.65,322.03"/>
    </edge>
    <edge id=":29_25" function="internal">
        <lane id=":29_25_0" index="0" disallow="pedestrian" speed="8.84" length="14.39" shape="578.90,310.85 575.87,308.79 574.17,304.52 574.30,298.39"/>
    </edge>
    <edge id=":29_8" function="internal">
        <lane id=":29_8_0" index="0" disallow="pedestrian" speed="7.51" length="10.22" shape="577.47,298.86 577.34,303.29 578.48,306.38 580.50,307.84"/>
    </edge>
    <edge id=":29_9" function="internal">
        <lane id=":29_9_0" index="0" disallow="pedestrian" speed="13.89" length="23.70" shape="577.47,298.86 576.79,305.35 577.03,310.66 578.30,315.83 580.72,321.91"/>
    </edge>
    <edge id=":29_10" function="internal">
        <lane id=":29_10_0" index="0" disallow="pedestrian" speed="13.89" length="6.86" shape="577.47,298.86 576.31,305.22 576.18,305.59"/>
    </edge>
    <edge id=":29_11" function="internal">
        <lane id=":29_11_0" index="0" disallow="pedestrian" speed="9.07" length="3.41" shape="577.47,298.86 576.44,302.11"/>
    </edge>
    <edge id=":29_26" function="internal">
        <lane id=":29_26_0" index="0" disallow="pedestrian" speed="7.51" length="4.16" shape="580.50,307.84 580.89,308.12 584.55,308.52"/>
    </edge>
    <edge id=":29_27" function="internal">
        <lane id=":29_27_0" index="0" disallow="pedestrian" speed="13.89" length="17.81" shape="576.18,305.59 574.51,310.13 571.23,314.57 565.66,319.53"/>
    </edge>
    <edge id=":29_28" function="internal">
        <lane id=":29_28_0" index="0" disallow="pedestrian" speed="9.07" length="19.23" shape="576.44,302.11 575.63,304.69 572.22,307.88 567.25,308.43 560.72,306.34"/>
    </edge>
    <edge id=":29_12" function="internal">
        <lane id=":29_12_0" index="0" disallow="pedestrian" speed="7.09" length="8.50" shape="563.42,300.54 567.80,302.13 571.08,302.30 571.56,302.03"/>
    </edge>
    <edge id=":29_13" function="internal">
        <lane id=":29_13_0" index="0" disallow="pedestrian" speed="13.89" length="23.03" shape="563.42,300.54 569.64,303.89 574.08,306.56 578.48,308.21 584.55,308.52"/>
    </edge>
    <edge id=":29_14" function="internal">
        <lane id=":29_14_0" index="0" disallow="pedestrian" speed="13.89" length="13.43" shape="562.07,303.44 569.43,307.38 573.39,310.56"/>
    </edge>
    <edge id=":29_15" function="internal">
        <lane id=":29_15_0" index="0" disallow="pedestrian" speed="8.48" length="7.56" shape="562.07,303.44 567.93,307.07 568.29,307.63"/>
    </edge>
    <edge id=":29_29" function="internal">
        <lane id=":29_29_0" index="0" disallow="pedestrian" speed="7.09" length="4.81" shape="571.56,302.03 573.25,301.06 574.30,298.39"/>
    </edge>
    <edge id=":29_30" function="internal">
        <lane id=":29_30_0" index="0" disallow="pedestrian" speed="13.89" length="13.62" shape="573.39,310.56 574.34,311.32 577.78,315.94 580.72,321.91"/>
    </edge>
    <edge id=":29_31" function="internal">
        <lane id=":29_31_0" index="0" disallow="pedestrian" speed="8.48" length="14.21" shape="568.29,307.63 570.48,310.96 569.73,315.11 565.66,319.53"/>
    </edge>
    <edge id=":29_16" function="internal">
        <lane id=":29_16_0" index="0" disallow="pedestrian" speed="6.18" length="6.69" shape="561.68,314.51 563.92,312.18 564.51,310.04 563.91,308.96"/>
    </edge>
    <edge id=":29_17" function="internal">
        <lane id=":29_17_0" index="0" disallow="pedestrian" speed="13.89" length="17.33" shape="561.68,314.51 566.83,310.70 570.45,307.77 572.84,304.19 573.32,302.29"/>
    </edge>
    <edge id=":29_18" function="internal">
        <lane id=":29_18_0" index="0" disallow="pedestrian" speed="13.89" length="24.29" shape="561.68,314.51 567.76,310.57 572.85,309.00 578.07,308.69 584.55,308.52"/>
    </edge>
    <edge id=":29_19" function="internal">
        <lane id=":29_19_0" index="0" disallow="pedestrian" speed="8.97" length="17.64" shape="563.67,317.02 568.88,314.04 573.45,313.86 577.40,316.48 578.61,318.46"/>
    </edge>
    <edge id=":29_32" function="internal">
        <lane id=":29_32_0" index="0" disallow="pedestrian" speed="6.18" length="4.22" shape="563.91,308.96 563.44,308.09 560.72,306.34"/>
    </edge>
    <edge id=":29_33" function="internal">
        <lane id=":29_33_0" index="0" disallow="pedestrian" speed="13.89" length="4.02" shape="573.32,302.29 574.30,298.39"/>
    </edge>
    <edge id=":29_34" function="internal">
        <lane id=":29_34_0" index="0" disallow="pedestrian" speed="8.97" length="4.04" shape="578.61,318.46 580.72,321.91"/>
    </edge>
    <edge id=":29_c0" function="crossing" crossingEdges="38 -38">
        <lane id=":29_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="581.37,319.43 575.52,322.01" outlineShape="582.18,321.26 576.32,323.84 575.51,322.46 574.51,321.59 573.32,321.24 572.92,321.29 574.71,320.18 580.57,317.60 582.60,317.17 581.92,317.85 581.63,318.76 581.72,319.89"/>
    </edge>
    <edge id=":29_c1" function="crossing" crossingEdges="96 -96">
        <lane id=":29_c1_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="582.45,307.05 583.08,316.63" outlineShape="584.45,306.92 585.08,316.60 583.64,316.72 582.60,317.17 581.92,317.85 581.63,318.76 581.08,316.76 580.46,307.18 580.36,305.73 580.91,306.24 582.46,306.82"/>
    </edge>
    <edge id=":29_c2" function="crossing" crossingEdges="40 -40">
        <lane id=":29_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="572.42,300.13 578.76,301.07" outlineShape="572.62,298.14 579.05,299.09 578.86,301.60 579.04,303.14 578.46,303.05 572.13,302.11 570.20,300.70 571.45,300.32 572.29,299.47"/>
    </edge>
    <edge id=":29_c3" function="crossing" crossingEdges="62 -62">
        <lane id=":29_c3_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="561.86,308.64 565.91,299.93" outlineShape="560.04,307.79 564.10,299.09 566.54,300.09 567.88,300.44 567.72,300.78 563.67,309.48 562.44,311.21 562.58,310.27 562.22,309.38 561.38,308.56"/>
    </edge>
    <edge id=":29_c4" function="crossing" crossingEdges="-30 30">
        <lane id=":29_c4_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="570.21,322.04 562.25,312.02" outlineShape="568.65,323.28 560.69,313.26 561.81,312.20 562.44,311.21 562.58,310.27 562.22,309.38 563.82,310.77 571.78,320.80 572.23,321.37 571.95,321.40 570.39,322.09"/>
    </edge>
    <edge id=":29_w0" function="walkingarea">
        <lane id=":29_w0_0" index="0" allow="pedestrian" speed="2.78" length="4.69" width="4.00" shape="568.65,323.28 569.89,324.85 574.49,324.65 576.32,323.84 575.51,322.46 574.51,321.59 573.32,321.24 571.95,321.40 570.39,322.09"/>
    </edge>
    <edge id=":29_w1" function="walkingarea">
        <lane id=":29_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.36" width="4.00" shape="582.18,321.26 584.01,320.46 585.20,318.50 585.07,316.50 583.64,316.72 582.60,317.17 581.92,317.85 581.63,318.76 581.72,319.89"/>
    </edge>
    <edge id=":29_w2" function="walkingarea">
        <lane id=":29_w2_0" index="0" allow="pedestrian" speed="2.78" length="5.85" width="4.00" shape="584.45,306.92 584.32,304.92 581.03,299.39 579.05,299.09 578.86,301.60 579.11,303.63 579.79,305.18 580.91,306.24 582.46,306.82"/>
    </edge>
    <edge id=":29_w3" function="walkingarea">
        <lane id=":29_w3_0" index="0" allow="pedestrian" speed="2.78" length="5.41" width="4.00" shape="572.72,298.16 570.74,297.86 564.94,297.28 564.10,299.09 566.54,300.09 568.58,300.63 570.22,300.70 571.45,300.32 572.29,299.47"/>
    </edge>
    <edge id=":29_w4" function="walkingarea">
        <lane id=":29_w4_0" index="0" allow="pedestrian" speed="2.78" length="3.36" width="4.00" shape="560.04,307.79 559.20,309.61 559.44,311.69 560.69,313.26 561.81,312.20 562.44,311.21 562.58,310.27 562.22,309.38 561.38,308.56"/>
    </edge>
    <edge id=":31_0" function="internal">
        <lane id=":31_0_0" index="0" disallow="pedestrian" speed="6.38" length="5.15" shape="343.55,368.30 340.93,368.05 338.96,368.73 338.69,369.07"/>
        <lane id=":31_0_1" index="1" disallow="pedestrian" speed="7.90" length="11.02" shape="344.30,365.18 340.12,364.79 336.97,365.88 334.86,368.46 334.82,368.61"/>
    </edge>
    <edge id=":31_2" function="internal">
        <lane id=":31_2_0" index="0" disallow="pedestrian" speed="8.05" length="18.59" shape="344.30,365.18 338.86,363.15 335.97,360.30 335.63,356.62 337.85,352.12"/>
    </edge>
    <edge id=":31_8" function="internal">
        <lane id=":31_8_0" index="0" disallow="pedestrian" speed="6.38" length="4.29" shape="338.69,369.07 337.63,370.35 336.96,372.89"/>
        <lane id=":31_8_1" index="1" disallow="pedestrian" speed="7.90" length="4.04" shape="334.82,368.61 333.78,372.52"/>
    </edge>
    <edge id=":31_3" function="internal">
        <lane id=":31_3_0" index="0" disallow="pedestrian" speed="6.55" length="11.82" shape="340.46,353.97 339.15,356.72 339.48,358.98 341.45,360.77 345.05,362.07"/>
    </edge>
    <edge id=":31_4" function="internal">
        <lane id=":31_4_0" index="0" disallow="pedestrian" speed="13.89" length="19.89" shape="340.46,353.97 337.71,358.89 337.04,362.79 337.19,367.01 336.96,372.89"/>
        <lane id=":31_4_1" index="1" disallow="pedestrian" speed="13.89" length="19.89" shape="340.46,353.97 337.16,358.88 335.41,362.58 334.50,366.62 333.78,372.52"/>
    </edge>
    <edge id=":31_6" function="internal">
        <lane id=":31_6_0" index="0" disallow="pedestrian" speed="13.89" length="21.67" shape="330.60,372.14 331.41,365.97 332.49,361.46 334.43,357.28 337.85,352.12"/>
    </edge>
    <edge id=":31_7" function="internal">
        <lane id=":31_7_0" index="0" disallow="pedestrian" speed="9.17" length="20.69" shape="330.60,372.14 332.09,366.57 334.99,363.04 339.31,361.54 345.05,362.07"/>
    </edge>
    <edge id=":31_c0" function="crossing" crossingEdges="-32 32">
        <lane id=":31_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="343.49,360.05 341.23,369.38" outlineShape="345.43,360.52 343.18,369.85 341.90,369.66 340.83,369.77 339.95,370.16 339.28,370.84 339.19,371.03 339.29,368.91 341.54,359.58 341.73,358.81 342.11,359.19 343.51,359.92"/>
    </edge>
    <edge id=":31_c1" function="crossing" crossingEdges="237 -237">
        <lane id=":31_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="335.39,352.82 340.60,356.53" outlineShape="336.55,351.19 341.84,354.96 341.92,355.02 341.76,354.90 341.06,356.18 340.89,357.32 341.24,358.32 341.65,358.73 339.44,358.16 334.23,354.45"/>
    </edge>
    <edge id=":31_c2" function="crossing" crossingEdges="221 -221">
        <lane id=":31_c2_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="338.78,371.09 329.25,369.97" outlineShape="338.55,373.08 329.01,371.96 327.54,367.76 327.02,371.72 328.91,371.94 329.48,367.98 339.01,369.11 341.04,369.75 340.83,369.77 339.95,370.16 339.28,370.84 338.81,371.82"/>
    </edge>
    <edge id=":31_w0" function="walkingarea">
        <lane id=":31_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.33" width="4.00" shape="338.55,373.08 340.53,373.31 342.71,371.80 343.18,369.85 341.90,369.66 340.83,369.77 339.95,370.16 339.28,370.84 338.81,371.82"/>
    </edge>
    <edge id=":31_w1" function="walkingarea">
        <lane id=":31_w1_0" index="0" allow="pedestrian" speed="2.78" length="4.11" width="4.00" shape="345.43,360.52 345.90,358.57 343.39,356.06 341.76,354.90 341.06,356.18 340.89,357.32 341.24,358.32 342.11,359.19 343.51,359.92"/>
    </edge>
    <edge id=":31_w2" function="walkingarea">
        <lane id=":31_w2_0" index="0" allow="pedestrian" speed="2.78" length="14.35" width="4.00" shape="336.55,351.19 334.92,350.03 332.40,353.77 330.55,357.07 329.23,360.21 328.30,363.49 327.61,367.23 327.02,371.72 329.01,371.96 329.57,367.23 330.11,363.70 330.86,360.83 332.03,358.13 333.85,355.09"/>
    </edge>
    <edge id=":33_w0" function="walkingarea">
        <lane id=":33_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.80" width="2.00" shape="407.38,469.09 405.76,467.92 419.38,477.74 417.76,476.57"/>
    </edge>
    <edge id=":363_0" function="internal">
        <lane id=":363_0_0" index="0" disallow="pedestrian" speed="13.89" length="6.34" shape="261.40,505.42 260.15,506.72 259.33,507.65 258.57,508.63 257.53,510.11"/>
        <lane id=":363_0_1" index="1" disallow="pedestrian" speed="13.89" length="6.34" shape="259.10,503.20 257.74,504.61 256.85,505.61 256.03,506.68 254.91,508.28"/>
    </edge>
    <edge id=":363_2" function="internal">
        <lane id=":363_2_0" index="0" disallow="pedestrian" speed="13.89" length="7.67" shape="252.28,506.45 253.20,504.26 253.20,502.45 253.30,500.71 254.50,498.75"/>
        <lane id=":363_2_1" index="1" disallow="pedestrian" speed="13.89" length="7.67" shape="252.28,506.45 253.50,504.72 254.38,503.58 255.34,502.50 256.80,500.98"/>
    </edge>
    <edge id=":363_c0" function="crossing" crossingEdges="-364 364">
        <lane id=":363_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="251.95,499.08 261.16,507.97" outlineShape="253.34,497.64 262.55,506.53 261.69,507.43 261.06,508.10 260.56,508.67 260.10,509.26 259.90,509.53 251.98,501.88 251.97,501.43 251.98,500.25 252.34,499.02"/>
    </edge>
    <edge id=":363_w0" function="walkingarea">
        <lane id=":363_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.94" width="4.00" shape="258.84,511.02 260.49,512.17 263.99,507.92 262.55,506.53 261.69,507.43 261.06,508.10 260.56,508.67 260.10,509.26 259.56,510.01"/>
    </edge>
    <edge id=":363_w1" function="walkingarea">
        <lane id=":363_w1_0" index="0" allow="pedestrian" speed="2.78" length="5.59" width="4.00" shape="253.34,497.64 251.91,496.25 250.85,497.68 250.46,498.95 250.42,500.16 250.42,501.41 250.16,502.78 249.33,504.39 250.97,505.53 251.76,503.98 252.00,502.64 251.97,501.43 251.98,500.25 252.34,499.02"/>
    </edge>
    <edge id=":365_0" function="internal">
        <lane id=":365_0_0" index="0" disallow="pedestrian" speed="9.88" length="9.97" shape="333.14,246.52 330.64,246.81 328.01,248.24 325.26,250.81 324.84,251.36"/>
    </edge>
    <edge id=":365_1" function="internal">
        <lane id=":365_1_0" index="0" disallow="pedestrian" speed="13.89" length="22.11" shape="333.14,246.52 326.92,245.74 322.20,244.98 317.50,244.03 311.39,242.67"/>
    </edge>
    <edge id=":365_2" function="internal">
        <lane id=":365_2_0" index="0" disallow="pedestrian" speed="9.98" length="4.25" shape="333.14,246.52 329.07,245.30"/>
    </edge>
    <edge id=":365_15" function="internal">
        <lane id=":365_15_0" index="0" disallow="pedestrian" speed="9.88" length="4.01" shape="324.84,251.36 322.39,254.53"/>
    </edge>
    <edge id=":365_16" function="internal">
        <lane id=":365_16_0" index="0" disallow="pedestrian" speed="9.98" length="16.43" shape="329.07,245.30 328.40,245.10 325.01,242.10 322.99,237.52 322.32,231.36"/>
    </edge>
    <edge id=":365_3" function="internal">
        <lane id=":365_3_0" index="0" disallow="pedestrian" speed="7.49" length="6.66" shape="328.72,231.37 329.04,234.99 330.01,237.66 330.13,237.80"/>
    </edge>
    <edge id=":365_4" function="internal">
        <lane id=":365_4_0" index="0" disallow="pedestrian" speed="13.89" length="23.69" shape="328.72,231.37 328.68,238.66 328.09,243.74 326.24,248.42 322.39,254.53"/>
        <lane id=":365_4_1" index="1" disallow="pedestrian" speed="13.89" length="23.69" shape="325.52,231.37 325.49,238.09 324.97,242.77 323.28,247.09 319.75,252.72"/>
    </edge>
    <edge id=":365_6" function="internal">
        <lane id=":365_6_0" index="0" disallow="pedestrian" speed="9.12" length="5.07" shape="325.52,231.37 324.79,236.38"/>
    </edge>
    <edge id=":365_17" function="internal">
        <lane id=":365_17_0" index="0" disallow="pedestrian" speed="7.49" length="4.57" shape="330.13,237.80 331.62,239.39 333.88,240.16"/>
    </edge>
    <edge id=":365_18" function="internal">
        <lane id=":365_18_0" index="0" disallow="pedestrian" speed="9.12" length="16.80" shape="324.79,236.38 324.63,237.50 321.98,241.42 317.56,243.15 311.39,242.67"/>
    </edge>
    <edge id=":365_7" function="internal">
        <lane id=":365_7_0" index="0" disallow="pedestrian" speed="6.30" length="5.52" shape="312.78,236.42 315.55,236.64 317.53,235.86 317.88,235.35"/>
    </edge>
    <edge id=":365_8" function="internal">
        <lane id=":365_8_0" index="0" disallow="pedestrian" speed="13.89" length="21.61" shape="312.78,236.42 318.99,237.82 323.26,238.70 327.57,239.38 333.88,240.16"/>
        <lane id=":365_8_1" index="1" disallow="pedestrian" speed="13.89" length="21.61" shape="312.08,239.55 318.39,240.96 322.73,241.86 327.10,242.55 333.51,243.34"/>
    </edge>
    <edge id=":365_10" function="internal">
        <lane id=":365_10_0" index="0" disallow="pedestrian" speed="8.21" length="6.11" shape="312.08,239.55 317.86,241.54"/>
    </edge>
    <edge id=":365_19" function="internal">
        <lane id=":365_19_0" index="0" disallow="pedestrian" speed="6.30" length="4.29" shape="317.88,235.35 318.72,234.10 319.12,231.35"/>
    </edge>
    <edge id=":365_20" function="internal">
        <lane id=":365_20_0" index="0" disallow="pedestrian" speed="8.21" length="13.24" shape="317.86,241.54 317.99,241.58 321.24,244.46 321.82,248.17 319.75,252.72"/>
    </edge>
    <edge id=":365_11" function="internal">
        <lane id=":365_11_0" index="0" disallow="pedestrian" speed="6.74" length="8.58" shape="317.11,250.91 318.30,248.13 317.75,245.83 315.44,244.01 315.20,243.93"/>
    </edge>
    <edge id=":365_12" function="internal">
        <lane id=":365_12_0" index="0" disallow="pedestrian" speed="13.89" length="20.53" shape="317.11,250.91 319.76,245.82 320.19,241.78 319.58,237.42 319.12,231.35"/>
        <lane id=":365_12_1" index="1" disallow="pedestrian" speed="13.89" length="20.53" shape="317.11,250.91 320.30,245.80 321.83,241.84 322.30,237.52 322.32,231.36"/>
    </edge>
    <edge id=":365_14" function="internal">
        <lane id=":365_14_0" index="0" disallow="pedestrian" speed="11.47" length="4.56" shape="317.11,250.91 320.11,247.47"/>
    </edge>
    <edge id=":365_21" function="internal">
        <lane id=":365_21_0" index="0" disallow="pedestrian" speed="6.74" length="4.02" shape="315.20,243.93 311.39,242.67"/>
    </edge>
    <edge id=":365_22" function="internal">
        <lane id=":365_22_0" index="0" disallow="pedestrian" speed="11.47" length="14.49" shape="320.11,247.47 320.39,247.15 324.22,244.63 328.59,243.36 333.51,243.34"/>
    </edge>
    <edge id=":365_c0" function="crossing" crossingEdges="-366 366">
        <lane id=":365_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="332.08,238.34 330.97,247.88" outlineShape="334.07,238.58 332.95,248.11 332.94,248.21 332.95,248.11 331.61,248.19 330.19,248.72 328.74,249.67 330.56,234.14 330.73,235.18 331.25,236.56 331.98,237.58 332.92,238.25"/>
    </edge>
    <edge id=":365_c1" function="crossing" crossingEdges="381 -381">
        <lane id=":365_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="317.52,233.35 330.32,233.38" outlineShape="317.42,231.35 330.32,231.38 330.42,233.45 330.73,235.18 330.81,235.38 330.32,235.38 317.52,235.35 315.47,234.92 315.57,234.91 316.42,234.47 317.03,233.74 317.40,232.70"/>
    </edge>
    <edge id=":365_c2" function="crossing" crossingEdges="389 -389">
        <lane id=":365_c2_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="312.99,244.67 315.08,235.30" outlineShape="311.04,244.23 313.13,234.86 314.47,235.04 315.57,234.91 316.42,234.47 317.03,233.74 317.07,233.64 317.04,235.74 314.94,245.10 314.83,245.58 313.27,244.86"/>
    </edge>
    <edge id=":365_c3" function="crossing" crossingEdges="401 -401">
        <lane id=":365_c3_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="324.84,253.78 316.92,248.36" outlineShape="323.71,255.43 315.79,250.01 316.43,248.71 316.50,247.55 316.00,246.52 315.77,246.33 318.05,246.71 325.97,252.13 326.15,252.26 325.45,253.07"/>
    </edge>
    <edge id=":365_w0" function="walkingarea">
        <lane id=":365_w0_0" index="0" allow="pedestrian" speed="2.78" length="7.23" width="4.00" shape="323.71,255.43 325.36,256.56 332.72,250.10 332.95,248.11 331.61,248.19 330.19,248.72 328.68,249.71 327.10,251.16 325.45,253.07"/>
    </edge>
    <edge id=":365_w1" function="walkingarea">
        <lane id=":365_w1_0" index="0" allow="pedestrian" speed="2.78" length="4.88" width="4.00" shape="334.07,238.58 334.30,236.59 332.32,231.38 330.32,231.38 330.42,233.45 330.73,235.18 331.25,236.56 331.98,237.58 332.92,238.25"/>
    </edge>
    <edge id=":365_w2" function="walkingarea">
        <lane id=":365_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.34" width="4.00" shape="317.52,231.35 315.52,231.35 313.57,232.91 313.13,234.86 314.47,235.04 315.57,234.91 316.42,234.47 317.03,233.74 317.40,232.70"/>
    </edge>
    <edge id=":365_w3" function="walkingarea">
        <lane id=":365_w3_0" index="0" allow="pedestrian" speed="2.78" length="4.64" width="4.00" shape="311.04,244.23 310.60,246.18 314.14,248.88 315.79,250.01 316.43,248.71 316.50,247.55 316.00,246.52 314.92,245.62 313.27,244.86"/>
    </edge>
    <edge id=":380_w0" function="walkingarea">
        <lane id=":380_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.80" width="2.00" shape="330.46,162.90 332.46,162.91 315.66,162.87 317.66,162.88"/>
    </edge>
    <edge id=":388_w0" function="walkingarea">
        <lane id=":388_w0_0" index="0" allow="pedestrian" speed="2.78" length="11.60" width="2.00" shape="228.56,215.93 228.99,213.98 226.02,227.25 226.46,225.30"/>
    </edge>
    <edge id=":39_0" function="internal">
        <lane id=":39_0_0" index="0" disallow="pedestrian" speed="6.33" length="9.65" shape="600.66,184.61 597.99,184.12 595.95,184.66 594.54,186.23 593.76,188.83"/>
    </edge>
    <edge id=":39_1" function="internal">
        <lane id=":39_1_0" index="0" disallow="pedestrian" speed="8.53" length="18.50" shape="590.59,188.36 592.09,182.79 594.60,179.29 598.14,177.88 602.70,178.54"/>
        <lane id=":39_1_1" index="1" disallow="pedestrian" speed="7.86" length="15.51" shape="590.59,188.36 591.84,184.18 594.11,181.66 597.38,180.79 601.68,181.57"/>
    </edge>
    <edge id=":39_c0" function="crossing" crossingEdges="-1885 1885">
        <lane id=":39_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="601.31,176.39 598.25,185.49" outlineShape="603.21,177.03 600.15,186.12 600.11,186.22 598.86,185.82 597.76,185.83 596.86,186.16 596.16,186.81 596.09,186.94 596.36,184.85 599.42,175.75 599.25,176.23 599.49,176.22"/>
    </edge>
    <edge id=":39_w0" function="walkingarea">
        <lane id=":39_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.51" width="4.00" shape="595.34,189.07 597.32,189.36 599.51,188.02 600.15,186.12 598.86,185.82 597.76,185.83 596.86,186.16 596.16,186.81 595.65,187.78"/>
    </edge>
    <edge id=":39_w1" function="walkingarea">
        <lane id=":39_w1_0" index="0" allow="pedestrian" speed="2.78" length="13.14" width="4.00" shape="603.21,177.03 603.85,175.13 599.43,174.15 595.66,174.41 592.53,175.91 590.05,178.65 588.22,182.62 587.03,187.84 589.01,188.13 590.03,183.62 591.58,180.17 593.68,177.79 596.32,176.47 599.49,176.22"/>
    </edge>
    <edge id=":4_0" function="internal">
        <lane id=":4_0_0" index="0" disallow="pedestrian" speed="6.18" length="6.73" shape="472.50,409.92 470.64,407.26 468.65,406.27 467.46,406.65"/>
    </edge>
    <edge id=":4_1" function="internal">
        <lane id=":4_1_0" index="0" disallow="pedestrian" speed="13.89" length="20.20" shape="472.50,409.92 469.05,404.49 464.88,400.19 459.98,397.04 458.15,396.38"/>
        <lane id=":4_1_1" index="1" disallow="pedestrian" speed="13.89" length="22.95" shape="475.35,408.46 471.52,402.43 466.87,397.67 461.40,394.16 458.90,393.27"/>
    </edge>
    <edge id=":4_3" function="internal">
        <lane id=":4_3_0" index="0" disallow="pedestrian" speed="10.37" length="4.71" shape="475.35,408.46 473.44,404.16"/>
    </edge>
    <edge id=":4_15" function="internal">
        <lane id=":4_15_0" index="0" disallow="pedestrian" speed="6.18" length="4.22" shape="467.46,406.65 466.54,406.95 464.30,409.31"/>
    </edge>
    <edge id=":4_16" function="internal">
        <lane id=":4_16_0" index="0" disallow="pedestrian" speed="13.89" length="4.02" shape="458.15,396.38 454.36,395.02"/>
        <lane id=":4_16_1" index="1" disallow="pedestrian" speed="13.89" length="4.02" shape="458.90,393.27 455.11,391.91"/>
    </edge>
    <edge id=":4_17" function="internal">
        <lane id=":4_17_0" index="0" disallow="pedestrian" speed="10.37" length="16.16" shape="473.44,404.16 472.28,401.57 470.87,396.03 471.11,391.84 473.01,389.00"/>
    </edge>
    <edge id=":4_4" function="internal">
        <lane id=":4_4_0" index="0" disallow="pedestrian" speed="8.56" length="9.94" shape="476.99,394.02 475.61,395.98 475.35,398.80 476.21,402.47 476.58,403.33"/>
    </edge>
    <edge id=":4_5" function="internal">
        <lane id=":4_5_0" index="0" disallow="pedestrian" speed="13.89" length="20.44" shape="476.99,394.02 472.54,397.88 469.90,400.96 467.64,404.39 464.30,409.31"/>
        <lane id=":4_5_1" index="1" disallow="pedestrian" speed="13.89" length="20.44" shape="475.00,391.51 470.34,395.54 467.58,398.74 465.20,402.31 461.70,407.44"/>
    </edge>
    <edge id=":4_7" function="internal">
        <lane id=":4_7_0" index="0" disallow="pedestrian" speed="13.35" length="2.84" shape="475.00,391.51 472.45,392.75"/>
    </edge>
    <edge id=":4_18" function="internal">
        <lane id=":4_18_0" index="0" disallow="pedestrian" speed="8.56" length="4.01" shape="476.58,403.33 478.19,407.00"/>
    </edge>
    <edge id=":4_19" function="internal">
        <lane id=":4_19_0" index="0" disallow="pedestrian" speed="13.35" length="17.58" shape="472.45,392.75 471.87,393.03 467.51,393.61 461.93,393.23 455.11,391.91"/>
    </edge>
    <edge id=":4_8" function="internal">
        <lane id=":4_8_0" index="0" disallow="pedestrian" speed="11.81" length="11.80" shape="455.86,388.80 460.33,389.51 464.35,389.36 467.48,388.48"/>
    </edge>
    <edge id=":4_9" function="internal">
        <lane id=":4_9_0" index="0" disallow="pedestrian" speed="13.89" length="25.71" shape="455.86,388.80 462.81,391.28 468.85,395.14 473.98,400.38 476.04,403.61"/>
    </edge>
    <edge id=":4_10" function="internal">
        <lane id=":4_10_0" index="0" disallow="pedestrian" speed="9.25" length="7.67" shape="455.86,388.80 462.38,391.45 462.77,391.94"/>
    </edge>
    <edge id=":4_20" function="internal">
        <lane id=":4_20_0" index="0" disallow="pedestrian" speed="11.81" length="4.07" shape="467.48,388.48 467.91,388.36 471.02,386.50"/>
    </edge>
    <edge id=":4_21" function="internal">
        <lane id=":4_21_0" index="0" disallow="pedestrian" speed="13.89" length="4.02" shape="476.04,403.61 478.19,407.00"/>
    </edge>
    <edge id=":4_22" function="internal">
        <lane id=":4_22_0" index="0" disallow="pedestrian" speed="9.25" length="17.36" shape="462.77,391.94 465.53,395.44 465.30,400.77 461.70,407.44"/>
    </edge>
    <edge id=":4_11" function="internal">
        <lane id=":4_11_0" index="0" disallow="pedestrian" speed="6.43" length="7.04" shape="456.51,403.69 458.25,400.55 458.48,398.05 457.93,397.28"/>
    </edge>
    <edge id=":4_12" function="internal">
        <lane id=":4_12_0" index="0" disallow="pedestrian" speed="13.89" length="22.20" shape="456.51,403.69 460.31,398.14 462.93,394.30 465.96,390.85 471.02,386.50"/>
        <lane id=":4_12_1" index="1" disallow="pedestrian" speed="13.89" length="22.20" shape="459.11,405.56 462.75,400.22 465.25,396.52 468.15,393.19 473.01,389.00"/>
    </edge>
    <edge id=":4_14" function="internal">
        <lane id=":4_14_0" index="0" disallow="pedestrian" speed="9.11" length="4.40" shape="459.11,405.56 462.14,402.37"/>
    </edge>
    <edge id=":4_23" function="internal">
        <lane id=":4_23_0" index="0" disallow="pedestrian" speed="6.43" length="4.36" shape="457.93,397.28 457.18,396.21 454.36,395.02"/>
    </edge>
    <edge id=":4_24" function="internal">
        <lane id=":4_24_0" index="0" disallow="pedestrian" speed="9.11" length="21.06" shape="462.14,402.37 464.32,400.08 469.23,398.49 473.86,400.80 478.19,407.00"/>
    </edge>
    <edge id=":4_c0" function="crossing" crossingEdges="-5 5">
        <lane id=":4_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="478.70,404.49 470.16,408.88" outlineShape="479.62,406.27 471.08,410.66 470.26,409.34 469.40,408.53 468.50,408.21 467.57,408.39 469.25,407.10 477.79,402.71 477.98,402.61 478.32,403.54"/>
    </edge>
    <edge id=":4_c1" function="crossing" crossingEdges="30 -30">
        <lane id=":4_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="468.46,386.49 476.41,396.51" outlineShape="470.02,385.25 477.98,395.27 477.23,396.20 476.89,397.50 476.96,399.15 474.85,397.76 466.89,387.73 466.45,387.18 468.21,386.44"/>
    </edge>
    <edge id=":4_c2" function="crossing" crossingEdges="32 -32">
        <lane id=":4_c2_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="455.93,397.05 458.18,387.72" outlineShape="453.99,396.58 456.24,387.25 459.02,387.77 460.20,387.85 460.12,388.19 457.87,397.52 456.69,399.44 456.71,398.71 456.27,397.78 455.36,397.08"/>
    </edge>
    <edge id=":4_c3" function="crossing" crossingEdges="34 -34">
        <lane id=":4_c3_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="466.76,408.62 456.38,401.13" outlineShape="465.59,410.24 455.21,402.76 455.13,402.70 456.18,401.19 456.68,399.84 456.71,398.90 457.55,399.51 467.93,407.00 469.40,408.53 468.50,408.21 467.57,408.39 466.60,409.07"/>
    </edge>
    <edge id=":4_w0" function="walkingarea">
        <lane id=":4_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.36" width="4.00" shape="465.59,410.24 467.22,411.41 469.30,411.57 471.08,410.66 470.26,409.34 469.40,408.53 468.50,408.21 467.57,408.39 466.60,409.07"/>
    </edge>
    <edge id=":4_w1" function="walkingarea">
        <lane id=":4_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.88" width="4.00" shape="479.62,406.27 481.40,405.35 479.22,396.84 477.98,395.27 477.23,396.20 476.89,397.50 476.96,399.15 477.44,401.16 478.32,403.54"/>
    </edge>
    <edge id=":4_w2" function="walkingarea">
        <lane id=":4_w2_0" index="0" allow="pedestrian" speed="2.78" length="8.59" width="4.00" shape="470.02,385.25 468.78,383.68 456.71,385.30 456.24,387.25 459.02,387.77 461.61,387.95 464.00,387.79 466.20,387.28 468.21,386.44"/>
    </edge>
    <edge id=":4_w3" function="walkingarea">
        <lane id=":4_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.84" width="4.00" shape="453.99,396.58 453.52,398.52 453.59,401.59 455.21,402.76 456.18,401.19 456.68,399.84 456.71,398.71 456.27,397.78 455.36,397.08"/>
    </edge>
    <edge id=":400_0" function="internal">
        <lane id=":400_0_0" index="0" disallow="pedestrian" speed="13.89" length="0.48" shape="283.39,311.44 283.33,311.52 283.30,311.58 283.26,311.64 283.21,311.73"/>
        <lane id=":400_0_1" index="1" disallow="pedestrian" speed="13.89" length="0.48" shape="280.75,309.63 280.64,309.79 280.57,309.90 280.51,310.01 280.42,310.17"/>
    </edge>
    <edge id=":400_2" function="internal">
        <lane id=":400_2_0" index="0" disallow="pedestrian" speed="13.89" length="0.92" shape="277.62,308.61 277.76,308.37 277.85,308.21 277.96,308.05 278.11,307.83"/>
    </edge>
    <edge id=":400_c0" function="crossing" crossingEdges="-401 401">
        <lane id=":400_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="275.66,308.57 283.58,314.00" outlineShape="276.79,306.92 284.71,312.35 286.04,313.30 286.36,313.48 284.79,312.40 282.45,315.65 274.53,310.22 274.48,306.86 276.23,307.83 276.34,307.63 276.42,307.49 276.49,307.37 276.57,307.25 276.66,307.11"/>
    </edge>
    <edge id=":400_w0" function="walkingarea">
        <lane id=":400_w0_0" index="0" allow="pedestrian" speed="2.78" length="1.49" width="4.00" shape="284.61,312.50 286.36,313.48 284.71,312.35 284.69,312.38 284.67,312.40 284.66,312.42 284.65,312.44 284.63,312.47"/>
    </edge>
    <edge id=":400_w1" function="walkingarea">
        <lane id=":400_w1_0" index="0" allow="pedestrian" speed="2.78" length="1.55" width="4.00" shape="276.79,306.92 275.14,305.79 274.99,306.01 274.88,306.18 274.79,306.31 274.71,306.45 274.61,306.62 274.48,306.86 276.23,307.83 276.34,307.63 276.42,307.49 276.49,307.37 276.57,307.25 276.66,307.11"/>
    </edge>
    <edge id=":407_0" function="internal">
        <lane id=":407_0_0" index="0" disallow="pedestrian" speed="7.19" length="3.94" shape="534.42,607.13 532.45,605.49 531.21,604.90"/>
    </edge>
    <edge id=":407_1" function="internal">
        <lane id=":407_1_0" index="0" disallow="pedestrian" speed="8.91" length="11.24" shape="536.70,604.88 534.89,602.11 534.47,598.87 535.43,595.14 535.82,594.44"/>
    </edge>
    <edge id=":407_6" function="internal">
        <lane id=":407_6_0" index="0" disallow="pedestrian" speed="7.19" length="4.62" shape="531.21,604.90 530.51,604.57 528.62,604.40 526.76,604.95"/>
    </edge>
    <edge id=":407_7" function="internal">
        <lane id=":407_7_0" index="0" disallow="pedestrian" speed="8.91" length="4.02" shape="535.82,594.44 537.78,590.93"/>
    </edge>
    <edge id=":407_2" function="internal">
        <lane id=":407_2_0" index="0" disallow="pedestrian" speed="7.59" length="5.89" shape="540.42,592.74 538.61,595.87 537.93,598.04"/>
    </edge>
    <edge id=":407_3" function="internal">
        <lane id=":407_3_0" index="0" disallow="pedestrian" speed="13.89" length="18.68" shape="540.42,592.74 537.26,597.26 534.72,600.14 531.62,602.37 526.76,604.95"/>
    </edge>
    <edge id=":407_8" function="internal">
        <lane id=":407_8_0" index="0" disallow="pedestrian" speed="7.59" length="4.93" shape="537.93,598.04 537.76,598.57 537.88,600.82 538.97,602.63"/>
    </edge>
    <edge id=":407_4" function="internal">
        <lane id=":407_4_0" index="0" disallow="pedestrian" speed="13.89" length="16.58" shape="523.88,599.24 528.46,597.34 531.83,596.22 534.70,594.53 537.78,590.93"/>
    </edge>
    <edge id=":407_5" function="internal">
        <lane id=":407_5_0" index="0" disallow="pedestrian" speed="9.24" length="4.91" shape="525.32,602.09 529.46,600.48 529.92,600.42"/>
    </edge>
    <edge id=":407_9" function="internal">
        <lane id=":407_9_0" index="0" disallow="pedestrian" speed="9.24" length="9.76" shape="529.92,600.42 533.11,600.03 536.28,600.74 538.97,602.63"/>
    </edge>
    <edge id=":407_c0" function="crossing" crossingEdges="435 -435">
        <lane id=":407_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="538.70,600.09 531.88,606.84" outlineShape="540.11,601.51 533.29,608.26 532.24,607.32 531.23,606.63 530.25,606.19 529.79,606.10 530.47,605.42 537.30,598.66 539.68,597.56 539.41,598.42 539.31,599.64 539.54,600.67"/>
    </edge>
    <edge id=":407_c1" function="crossing" crossingEdges="-408 408">
        <lane id=":407_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="535.33,591.68 540.61,595.29" outlineShape="536.46,590.03 541.74,593.64 541.83,593.70 541.74,593.64 540.63,595.42 539.85,597.02 539.81,597.16 533.84,593.08 534.44,592.57"/>
    </edge>
    <edge id=":407_c2" function="crossing" crossingEdges="429 -429">
        <lane id=":407_c2_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="529.26,605.48 524.95,596.91" outlineShape="527.48,606.38 523.16,597.81 526.24,596.47 526.86,596.26 532.58,607.62 532.24,607.32 531.23,606.63 530.25,606.19 529.30,606.00 528.37,606.07"/>
    </edge>
    <edge id=":407_w0" function="walkingarea">
        <lane id=":407_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.52" width="4.00" shape="527.48,606.38 528.38,608.17 531.87,609.67 533.29,608.26 532.24,607.32 531.23,606.63 530.25,606.19 529.30,606.00 528.37,606.07"/>
    </edge>
    <edge id=":407_w1" function="walkingarea">
        <lane id=":407_w1_0" index="0" allow="pedestrian" speed="2.78" length="4.84" width="4.00" shape="540.11,601.51 541.53,600.10 543.39,594.77 541.74,593.64 540.63,595.42 539.85,597.02 539.41,598.42 539.31,599.64 539.54,600.67"/>
    </edge>
    <edge id=":407_w2" function="walkingarea">
        <lane id=":407_w2_0" index="0" allow="pedestrian" speed="2.78" length="9.62" width="4.00" shape="536.46,590.03 534.81,588.90 522.26,596.02 523.16,597.81 526.24,596.47 528.70,595.66 530.76,595.00 532.61,594.10 534.44,592.57"/>
    </edge>
    <edge id=":411_0" function="internal">
        <lane id=":411_0_0" index="0" disallow="pedestrian" speed="13.89" length="19.86" shape="727.01,513.89 721.67,516.06 717.70,516.59 713.54,516.52 707.63,516.91"/>
    </edge>
    <edge id=":411_1" function="internal">
        <lane id=":411_1_0" index="0" disallow="pedestrian" speed="8.87" length="4.65" shape="725.56,511.04 721.14,512.49"/>
    </edge>
    <edge id=":411_6" function="internal">
        <lane id=":411_6_0" index="0" disallow="pedestrian" speed="8.87" length="14.68" shape="721.14,512.49 720.64,512.65 716.50,512.07 713.13,509.30 710.52,504.33"/>
    </edge>
    <edge id=":411_2" function="internal">
        <lane id=":411_2_0" index="0" disallow="pedestrian" speed="6.81" length="10.92" shape="713.53,503.23 714.88,505.50 716.85,506.61 719.44,506.56 722.64,505.34"/>
    </edge>
    <edge id=":411_3" function="internal">
        <lane id=":411_3_0" index="0" disallow="pedestrian" speed="8.29" length="17.88" shape="713.53,503.23 714.85,508.70 714.30,512.80 711.90,515.54 707.63,516.91"/>
    </edge>
    <edge id=":411_4" function="internal">
        <lane id=":411_4_0" index="0" disallow="pedestrian" speed="6.87" length="7.85" shape="707.22,513.73 709.84,512.83 711.26,510.96 711.48,508.24"/>
    </edge>
    <edge id=":411_5" function="internal">
        <lane id=":411_5_0" index="0" disallow="pedestrian" speed="13.89" length="17.93" shape="707.22,513.73 712.46,512.95 715.99,512.04 719.36,510.60 724.10,508.19"/>
    </edge>
    <edge id=":411_7" function="internal">
        <lane id=":411_7_0" index="0" disallow="pedestrian" speed="6.87" length="4.03" shape="711.48,508.24 711.49,508.13 710.52,504.33"/>
    </edge>
    <edge id=":411_c0" function="crossing" crossingEdges="696 -696">
        <lane id=":411_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="720.13,504.83 725.96,516.22" outlineShape="721.91,503.91 727.74,515.31 724.09,516.94 717.98,505.00 718.74,505.01 720.22,504.65"/>
    </edge>
    <edge id=":411_c1" function="crossing" crossingEdges="690 -690">
        <lane id=":411_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="709.71,506.76 715.72,504.56" outlineShape="709.02,504.88 715.03,502.68 715.63,503.83 716.45,504.60 717.48,504.99 718.29,505.00 716.41,506.44 710.40,508.64 709.86,508.83 709.88,508.66 709.64,506.94"/>
    </edge>
    <edge id=":411_c2" function="crossing" crossingEdges="-412 412">
        <lane id=":411_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="709.83,518.23 708.99,511.88" outlineShape="707.84,518.49 707.01,512.15 708.30,511.78 709.21,511.08 709.74,510.04 709.79,509.54 710.97,511.62 711.81,517.97 711.83,518.15"/>
    </edge>
    <edge id=":411_w0" function="walkingarea">
        <lane id=":411_w0_0" index="0" allow="pedestrian" speed="2.78" length="13.00" width="4.00" shape="707.84,518.49 708.10,520.47 712.45,520.09 715.86,520.03 718.76,520.00 721.57,519.70 724.73,518.83 728.65,517.09 727.74,515.31 723.85,517.05 720.82,517.88 718.17,518.13 715.45,518.10 712.16,518.12"/>
    </edge>
    <edge id=":411_w1" function="walkingarea">
        <lane id=":411_w1_0" index="0" allow="pedestrian" speed="2.78" length="4.20" width="4.00" shape="721.91,503.91 721.00,502.13 716.91,502.00 715.03,502.68 715.63,503.83 716.45,504.60 717.48,504.99 718.74,505.01 720.22,504.65"/>
    </edge>
    <edge id=":411_w2" function="walkingarea">
        <lane id=":411_w2_0" index="0" allow="pedestrian" speed="2.78" length="4.61" width="4.00" shape="709.02,504.88 707.14,505.57 706.74,510.16 707.01,512.15 708.30,511.78 709.21,511.08 709.74,510.04 709.88,508.66 709.64,506.94"/>
    </edge>
    <edge id=":428_w0" function="walkingarea">
        <lane id=":428_w0_0" index="0" allow="pedestrian" speed="2.78" length="11.60" width="2.00" shape="413.77,652.83 412.88,651.05 418.99,663.20 418.09,661.41"/>
    </edge>
    <edge id=":434_0" function="internal">
        <lane id=":434_0_0" index="0" disallow="pedestrian" speed="12.11" length="17.75" shape="607.28,675.17 605.04,674.45 601.42,674.58 596.40,675.56 590.00,677.39"/>
    </edge>
    <edge id=":434_1" function="internal">
        <lane id=":434_1_0" index="0" disallow="pedestrian" speed="13.89" length="28.74" shape="607.28,675.17 601.75,671.35 596.64,668.00 591.13,663.85 584.41,657.63"/>
        <lane id=":434_1_1" index="1" disallow="pedestrian" speed="13.89" length="28.74" shape="607.28,675.17 602.09,670.99 597.74,666.84 593.01,661.92 586.68,655.38"/>
    </edge>
    <edge id=":434_3" function="internal">
        <lane id=":434_3_0" index="0" disallow="pedestrian" speed="13.89" length="28.02" shape="588.96,653.13 593.81,657.60 598.48,661.13 603.92,664.89 611.10,670.04"/>
        <lane id=":434_3_1" index="1" disallow="pedestrian" speed="13.89" length="28.02" shape="588.96,653.13 593.50,657.99 597.49,662.39 602.27,667.02 609.19,672.60"/>
    </edge>
    <edge id=":434_5" function="internal">
        <lane id=":434_5_0" index="0" disallow="pedestrian" speed="9.97" length="30.76" shape="588.96,653.13 594.93,660.39 597.86,667.32 596.59,673.22 590.00,677.39"/>
    </edge>
    <edge id=":434_6" function="internal">
        <lane id=":434_6_0" index="0" disallow="pedestrian" speed="7.59" length="13.20" shape="588.06,671.30 590.64,669.55 590.90,666.68 588.82,662.71 587.04,660.66"/>
    </edge>
    <edge id=":434_7" function="internal">
        <lane id=":434_7_0" index="0" disallow="pedestrian" speed="13.89" length="23.71" shape="588.06,671.30 595.99,669.15 602.48,668.22 607.51,668.52 611.10,670.04"/>
        <lane id=":434_7_1" index="1" disallow="pedestrian" speed="13.06" length="20.72" shape="589.03,674.34 596.20,672.35 601.95,671.40 606.28,671.48 609.19,672.60"/>
    </edge>
    <edge id=":434_9" function="internal">
        <lane id=":434_9_0" index="0" disallow="pedestrian" speed="7.59" length="4.01" shape="587.04,660.66 584.41,657.63"/>
    </edge>
    <edge id=":434_c0" function="crossing" crossingEdges="682 -682">
        <lane id=":434_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="610.45,667.56 604.72,675.26" outlineShape="612.06,668.75 606.32,676.45 605.21,676.02 603.49,675.92 601.59,676.12 608.80,666.43"/>
    </edge>
    <edge id=":434_c1" function="crossing" crossingEdges="-435 435">
        <lane id=":434_c1_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="584.68,660.18 591.50,653.43" outlineShape="583.20,658.83 590.16,651.94 592.97,654.78 585.99,661.70 583.27,658.76"/>
    </edge>
    <edge id=":434_c2" function="crossing" crossingEdges="674 -674">
        <lane id=":434_c2_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="592.39,678.31 589.48,669.16" outlineShape="590.48,678.92 587.57,669.77 588.84,669.02 589.32,667.84 589.15,666.97 591.38,668.56 594.29,677.70"/>
    </edge>
    <edge id=":434_w0" function="walkingarea">
        <lane id=":434_w0_0" index="0" allow="pedestrian" speed="2.78" length="10.07" width="4.00" shape="590.48,678.92 591.09,680.82 605.13,678.06 606.32,676.45 605.21,676.02 603.49,675.92 601.15,676.17 598.20,676.75 594.65,677.66"/>
    </edge>
    <edge id=":434_w1" function="walkingarea">
        <lane id=":434_w1_0" index="0" allow="pedestrian" speed="2.78" length="17.79" width="4.00" shape="612.06,668.75 613.25,667.15 591.51,650.60 590.09,652.01 594.32,656.08 597.64,658.88 600.56,660.97 603.60,662.93 607.26,665.33"/>
    </edge>
    <edge id=":434_w2" function="walkingarea">
        <lane id=":434_w2_0" index="0" allow="pedestrian" speed="2.78" length="7.68" width="4.00" shape="583.27,658.76 581.85,660.17 586.96,667.87 587.57,669.77 588.84,669.02 589.32,667.84 589.00,666.22 587.89,664.17 585.98,661.68"/>
    </edge>
    <edge id=":6_0" function="internal">
        <lane id=":6_0_0" index="0" disallow="pedestrian" speed="9.74" length="23.71" shape="484.90,563.25 482.13,569.92 478.34,573.90 473.52,575.20 467.68,573.81"/>
        <lane id=":6_0_1" index="1" disallow="pedestrian" speed="9.16" length="20.83" shape="484.90,563.25 482.54,568.57 479.09,571.61 474.56,572.38 468.94,570.87"/>
    </edge>
    <edge id=":6_2" function="internal">
        <lane id=":6_2_0" index="0" disallow="pedestrian" speed="6.37" length="5.20" shape="471.47,564.99 474.03,565.67 476.09,565.32 476.43,565.02"/>
        <lane id=":6_2_1" index="1" disallow="pedestrian" speed="7.89" length="11.11" shape="470.21,567.93 474.29,569.03 477.59,568.47 480.10,566.25 480.18,566.08"/>
    </edge>
    <edge id=":6_4" function="internal">
        <lane id=":6_4_0" index="0" disallow="pedestrian" speed="6.37" length="4.29" shape="476.43,565.02 477.66,563.94 478.73,561.52"/>
        <lane id=":6_4_1" index="1" disallow="pedestrian" speed="7.89" length="4.04" shape="480.18,566.08 481.81,562.38"/>
    </edge>
    <edge id=":6_c0" function="crossing" crossingEdges="-7 7">
        <lane id=":6_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="476.65,563.01 485.89,565.61" outlineShape="477.19,561.08 486.44,563.68 486.98,567.99 488.36,564.22 486.44,563.68 485.35,567.53 476.11,564.93 474.22,563.98 474.42,564.00 475.34,563.75 476.11,563.19 476.73,562.30"/>
    </edge>
    <edge id=":6_w0" function="walkingarea">
        <lane id=":6_w0_0" index="0" allow="pedestrian" speed="2.78" length="16.10" width="4.00" shape="467.05,575.28 466.26,577.12 471.45,578.72 476.04,578.83 480.03,577.43 483.41,574.53 486.19,570.13 488.36,564.22 486.44,563.68 484.51,568.94 482.06,572.87 479.09,575.47 475.60,576.74 471.58,576.67"/>
    </edge>
    <edge id=":6_w1" function="walkingarea">
        <lane id=":6_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.52" width="4.00" shape="477.19,561.08 475.27,560.54 472.89,561.68 472.10,563.52 473.33,563.92 474.42,564.00 475.34,563.75 476.11,563.19 476.73,562.30"/>
    </edge>
    <edge id=":61_0" function="internal">
        <lane id=":61_0_0" index="0" disallow="pedestrian" speed="13.89" length="14.99" shape="494.76,275.63 490.71,273.82 487.84,272.78 484.88,272.04 480.53,271.10"/>
    </edge>
    <edge id=":61_1" function="internal">
        <lane id=":61_1_0" index="0" disallow="pedestrian" speed="8.64" length="3.38" shape="494.76,275.63 492.04,273.63"/>
    </edge>
    <edge id=":61_7" function="internal">
        <lane id=":61_7_0" index="0" disallow="pedestrian" speed="8.64" length="12.53" shape="492.04,273.63 491.87,273.50 490.40,270.47 490.34,266.54 491.70,261.71"/>
    </edge>
    <edge id=":61_2" function="internal">
        <lane id=":61_2_0" index="0" disallow="pedestrian" speed="6.45" length="8.43" shape="494.68,262.87 494.15,265.10 494.44,267.00 495.54,268.58 497.46,269.83"/>
    </edge>
    <edge id=":61_3" function="internal">
        <lane id=":61_3_0" index="0" disallow="pedestrian" speed="9.52" length="18.08" shape="494.68,262.87 492.26,267.30 489.10,270.15 485.19,271.42 480.53,271.10"/>
    </edge>
    <edge id=":61_4" function="internal">
        <lane id=":61_4_0" index="0" disallow="pedestrian" speed="6.84" length="4.73" shape="481.91,264.85 484.10,264.97 485.97,264.29 486.36,263.91"/>
    </edge>
    <edge id=":61_5" function="internal">
        <lane id=":61_5_0" index="0" disallow="pedestrian" speed="13.89" length="16.05" shape="481.91,264.85 486.66,265.88 489.90,266.70 493.03,267.84 497.46,269.83"/>
        <lane id=":61_5_1" index="1" disallow="pedestrian" speed="13.89" length="16.05" shape="481.22,267.97 485.77,268.96 488.87,269.74 491.87,270.83 496.11,272.73"/>
    </edge>
    <edge id=":61_8" function="internal">
        <lane id=":61_8_0" index="0" disallow="pedestrian" speed="6.84" length="4.16" shape="486.36,263.91 487.51,262.82 488.72,260.54"/>
    </edge>
    <edge id=":61_c0" function="crossing" crossingEdges="-62 62">
        <lane id=":61_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="496.33,267.53 492.27,276.24" outlineShape="498.14,268.38 494.09,277.08 494.05,277.17 494.09,277.08 491.26,275.79 490.43,275.45 494.51,266.69 495.83,264.90 495.80,265.51 496.00,266.38 496.46,267.15 497.17,267.81"/>
    </edge>
    <edge id=":61_c1" function="crossing" crossingEdges="2304 -2304">
        <lane id=":61_c1_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="486.50,261.82 495.44,265.32" outlineShape="487.23,259.96 496.17,263.46 495.86,264.53 495.80,265.51 496.00,266.38 496.46,267.15 496.90,267.56 494.71,267.18 485.77,263.68 484.47,263.17 485.19,262.83 485.97,262.14 486.65,261.18"/>
    </edge>
    <edge id=":61_c2" function="crossing" crossingEdges="272 -272">
        <lane id=":61_c2_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="482.14,273.09 484.20,263.72" outlineShape="480.18,272.66 482.25,263.29 482.27,263.19 482.25,263.29 483.33,263.40 484.31,263.25 485.19,262.83 485.97,262.14 486.65,261.18 486.95,260.55 484.09,273.51 483.23,273.32"/>
    </edge>
    <edge id=":61_w0" function="walkingarea">
        <lane id=":61_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.09" width="4.00" shape="480.18,272.66 479.75,274.62 493.24,278.89 494.09,277.08 491.26,275.79 489.13,274.91 487.33,274.30 485.48,273.82 483.23,273.32"/>
    </edge>
    <edge id=":61_w1" function="walkingarea">
        <lane id=":61_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.06" width="4.00" shape="498.14,268.38 498.98,266.56 498.03,264.19 496.17,263.46 495.86,264.53 495.80,265.51 496.00,266.38 496.46,267.15 497.17,267.81"/>
    </edge>
    <edge id=":61_w2" function="walkingarea">
        <lane id=":61_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.47" width="4.00" shape="487.23,259.96 485.37,259.23 482.68,261.33 482.25,263.29 483.33,263.40 484.31,263.25 485.19,262.83 485.97,262.14 486.65,261.18"/>
    </edge>
    <edge id=":663_0" function="internal">
        <lane id=":663_0_0" index="0" disallow="pedestrian" speed="6.23" length="6.03" shape="265.68,703.55 264.29,700.92 262.51,699.68 261.63,699.74"/>
    </edge>
    <edge id=":663_1" function="internal">
        <lane id=":663_1_0" index="0" disallow="pedestrian" speed="13.89" length="19.44" shape="265.68,703.55 258.33,685.56"/>
    </edge>
    <edge id=":663_2" function="internal">
        <lane id=":663_2_0" index="0" disallow="pedestrian" speed="9.21" length="3.73" shape="265.68,703.55 264.96,699.89"/>
    </edge>
    <edge id=":663_14" function="internal">
        <lane id=":663_14_0" index="0" disallow="pedestrian" speed="6.23" length="4.27" shape="261.63,699.74 260.34,699.83 257.79,701.36"/>
    </edge>
    <edge id=":663_15" function="internal">
        <lane id=":663_15_0" index="0" disallow="pedestrian" speed="9.21" length="14.68" shape="264.96,699.89 264.74,698.81 265.61,694.78 268.29,691.46 272.77,688.85"/>
    </edge>
    <edge id=":663_3" function="internal">
        <lane id=":663_3_0" index="0" disallow="pedestrian" speed="7.25" length="6.96" shape="274.00,691.80 271.98,693.18 270.93,695.24 270.85,697.44"/>
    </edge>
    <edge id=":663_4" function="internal">
        <lane id=":663_4_0" index="0" disallow="pedestrian" speed="13.89" length="18.94" shape="274.00,691.80 268.83,693.99 265.38,695.72 262.19,697.88 257.79,701.36"/>
    </edge>
    <edge id=":663_5" function="internal">
        <lane id=":663_5_0" index="0" disallow="pedestrian" speed="9.30" length="4.83" shape="274.00,691.80 269.33,693.01"/>
    </edge>
    <edge id=":663_16" function="internal">
        <lane id=":663_16_0" index="0" disallow="pedestrian" speed="7.25" length="4.05" shape="270.85,697.44 270.83,697.97 271.70,701.38"/>
    </edge>
    <edge id=":663_17" function="internal">
        <lane id=":663_17_0" index="0" disallow="pedestrian" speed="9.30" length="14.28" shape="269.33,693.01 268.97,693.10 264.69,692.50 261.14,689.98 258.33,685.56"/>
    </edge>
    <edge id=":663_6" function="internal">
        <lane id=":663_6_0" index="0" disallow="pedestrian" speed="7.38" length="7.62" shape="261.25,684.24 262.74,686.22 264.95,687.16 267.68,687.06"/>
    </edge>
    <edge id=":663_7" function="internal">
        <lane id=":663_7_0" index="0" disallow="pedestrian" speed="13.89" length="19.93" shape="261.25,684.24 264.14,689.43 266.74,692.69 269.21,696.00 271.70,701.38"/>
        <lane id=":663_7_1" index="1" disallow="pedestrian" speed="13.89" length="19.93" shape="261.25,684.24 268.69,702.47"/>
    </edge>
    <edge id=":663_9" function="internal">
        <lane id=":663_9_0" index="0" disallow="pedestrian" speed="10.18" length="5.78" shape="261.25,684.24 262.81,689.23 262.80,689.78"/>
    </edge>
    <edge id=":663_18" function="internal">
        <lane id=":663_18_0" index="0" disallow="pedestrian" speed="7.38" length="4.03" shape="267.68,687.06 267.88,687.05 271.53,685.89"/>
    </edge>
    <edge id=":663_19" function="internal">
        <lane id=":663_19_0" index="0" disallow="pedestrian" speed="10.18" length="13.20" shape="262.80,689.78 262.75,693.75 261.08,697.80 257.79,701.36"/>
    </edge>
    <edge id=":663_10" function="internal">
        <lane id=":663_10_0" index="0" disallow="pedestrian" speed="8.41" length="8.30" shape="253.76,696.40 256.64,693.61 258.37,690.87 258.58,689.84"/>
    </edge>
    <edge id=":663_11" function="internal">
        <lane id=":663_11_0" index="0" disallow="pedestrian" speed="13.89" length="20.32" shape="253.76,696.40 258.57,692.57 262.08,690.20 265.86,688.30 271.53,685.89"/>
        <lane id=":663_11_1" index="1" disallow="pedestrian" speed="13.89" length="20.32" shape="255.78,698.88 260.38,695.22 263.73,692.96 267.35,691.15 272.77,688.85"/>
    </edge>
    <edge id=":663_13" function="internal">
        <lane id=":663_13_0" index="0" disallow="pedestrian" speed="7.79" length="4.88" shape="255.78,698.88 259.95,696.37"/>
    </edge>
    <edge id=":663_20" function="internal">
        <lane id=":663_20_0" index="0" disallow="pedestrian" speed="8.41" length="4.38" shape="258.58,689.84 258.93,688.19 258.33,685.56"/>
    </edge>
    <edge id=":663_21" function="internal">
        <lane id=":663_21_0" index="0" disallow="pedestrian" speed="7.79" length="11.98" shape="259.95,696.37 263.50,696.13 266.41,698.16 268.69,702.47"/>
    </edge>
    <edge id=":663_c0" function="crossing" crossingEdges="947 -947">
        <lane id=":663_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="272.53,698.96 263.50,702.22" outlineShape="273.30,700.80 264.08,704.13 263.57,702.80 262.85,701.92 262.02,701.46 261.06,701.42 262.82,700.34 271.85,697.07 272.42,696.87 272.39,697.31 272.64,698.94"/>
    </edge>
    <edge id=":663_c1" function="crossing" crossingEdges="-664 664">
        <lane id=":663_c1_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="269.07,685.19 272.78,694.05" outlineShape="270.92,684.42 274.62,693.27 274.66,693.37 274.62,693.27 273.58,693.90 272.86,694.78 272.47,695.92 272.42,696.70 270.93,694.82 267.23,685.96 267.05,685.55 268.86,685.16"/>
    </edge>
    <edge id=":663_c2" function="crossing" crossingEdges="957 -957">
        <lane id=":663_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="257.70,688.04 263.53,685.40" outlineShape="256.88,686.22 262.71,683.58 262.80,683.54 263.39,684.60 264.34,685.27 265.57,685.59 266.16,685.57 264.36,687.22 258.53,689.86 256.66,690.67 256.77,690.49 257.24,689.03 257.27,687.60"/>
    </edge>
    <edge id=":663_c3" function="crossing" crossingEdges="951 -951">
        <lane id=":663_c3_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="260.36,701.34 254.30,693.90" outlineShape="258.80,702.61 252.75,695.16 254.52,693.56 255.59,692.32 255.85,692.63 261.91,700.08 262.85,701.92 262.02,701.46 261.06,701.42 259.99,701.80"/>
    </edge>
    <edge id=":663_w0" function="walkingarea">
        <lane id=":663_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.36" width="4.00" shape="258.80,702.61 260.07,704.16 262.30,704.78 264.18,704.10 263.57,702.80 262.85,701.92 262.02,701.46 261.06,701.42 259.99,701.80"/>
    </edge>
    <edge id=":663_w1" function="walkingarea">
        <lane id=":663_w1_0" index="0" allow="pedestrian" speed="2.78" length="4.62" width="4.00" shape="273.21,700.84 275.09,700.16 275.39,695.12 274.62,693.27 273.58,693.90 272.86,694.78 272.47,695.92 272.39,697.31 272.64,698.94"/>
    </edge>
    <edge id=":663_w2" function="walkingarea">
        <lane id=":663_w2_0" index="0" allow="pedestrian" speed="2.78" length="5.00" width="4.00" shape="270.92,684.42 270.14,682.57 264.53,682.76 262.71,683.58 263.39,684.60 264.34,685.27 265.57,685.59 267.08,685.55 268.86,685.16"/>
    </edge>
    <edge id=":663_w3" function="walkingarea">
        <lane id=":663_w3_0" index="0" allow="pedestrian" speed="2.78" length="5.97" width="4.00" shape="256.88,686.22 255.05,687.05 251.49,693.61 252.75,695.16 254.52,693.56 255.86,692.01 256.77,690.49 257.24,689.03 257.27,687.60"/>
    </edge>
    <edge id=":669_0" function="internal">
        <lane id=":669_0_0" index="0" disallow="pedestrian" speed="6.19" length="6.48" shape="484.77,724.60 483.62,721.66 481.95,720.23 480.83,720.26"/>
    </edge>
    <edge id=":669_1" function="internal">
        <lane id=":669_1_0" index="0" disallow="pedestrian" speed="13.89" length="20.13" shape="484.77,724.60 482.57,716.92 480.01,710.86 477.10,706.41 476.92,706.25"/>
    </edge>
    <edge id=":669_2" function="internal">
        <lane id=":669_2_0" index="0" disallow="pedestrian" speed="9.86" length="5.73" shape="487.88,723.85 486.95,718.20"/>
    </edge>
    <edge id=":669_14" function="internal">
        <lane id=":669_14_0" index="0" disallow="pedestrian" speed="6.19" length="4.24" shape="480.83,720.26 479.75,720.30 477.02,721.88"/>
    </edge>
    <edge id=":669_15" function="internal">
        <lane id=":669_15_0" index="0" disallow="pedestrian" speed="13.89" length="4.07" shape="476.92,706.25 473.85,703.58"/>
    </edge>
    <edge id=":669_16" function="internal">
        <lane id=":669_16_0" index="0" disallow="pedestrian" speed="9.86" length="15.11" shape="486.95,718.20 486.70,716.66 486.98,711.16 488.74,707.36 491.96,705.25"/>
    </edge>
    <edge id=":669_3" function="internal">
        <lane id=":669_3_0" index="0" disallow="pedestrian" speed="8.72" length="12.07" shape="492.93,708.30 490.90,709.84 489.90,712.81 489.93,717.24 490.28,719.17"/>
    </edge>
    <edge id=":669_4" function="internal">
        <lane id=":669_4_0" index="0" disallow="pedestrian" speed="13.89" length="21.24" shape="492.93,708.30 487.59,710.80 484.50,713.82 481.65,717.47 477.02,721.88"/>
        <lane id=":669_4_1" index="1" disallow="pedestrian" speed="13.89" length="21.24" shape="492.93,708.30 487.29,710.40 483.53,712.54 480.00,715.33 475.05,719.35"/>
    </edge>
    <edge id=":669_6" function="internal">
        <lane id=":669_6_0" index="0" disallow="pedestrian" speed="13.89" length="3.46" shape="492.93,708.30 489.51,708.80"/>
    </edge>
    <edge id=":669_17" function="internal">
        <lane id=":669_17_0" index="0" disallow="pedestrian" speed="8.72" length="4.01" shape="490.28,719.17 491.00,723.11"/>
    </edge>
    <edge id=":669_18" function="internal">
        <lane id=":669_18_0" index="0" disallow="pedestrian" speed="13.89" length="16.72" shape="489.51,708.80 489.05,708.87 484.57,708.27 479.50,706.51 473.85,703.58"/>
    </edge>
    <edge id=":669_7" function="internal">
        <lane id=":669_7_0" index="0" disallow="pedestrian" speed="12.05" length="10.57" shape="477.10,698.07 481.50,700.41 485.29,701.88 486.78,702.16"/>
    </edge>
    <edge id=":669_8" function="internal">
        <lane id=":669_8_0" index="0" disallow="pedestrian" speed="13.89" length="25.30" shape="477.10,698.07 481.42,701.67 485.17,707.04 488.37,714.19 489.86,719.27"/>
    </edge>
    <edge id=":669_9" function="internal">
        <lane id=":669_9_0" index="0" disallow="pedestrian" speed="9.02" length="10.46" shape="475.47,700.82 480.44,704.92 481.78,708.71"/>
    </edge>
    <edge id=":669_19" function="internal">
        <lane id=":669_19_0" index="0" disallow="pedestrian" speed="12.05" length="4.26" shape="486.78,702.16 488.45,702.48 490.99,702.20"/>
    </edge>
    <edge id=":669_20" function="internal">
        <lane id=":669_20_0" index="0" disallow="pedestrian" speed="13.89" length="4.01" shape="489.86,719.27 491.00,723.11"/>
    </edge>
    <edge id=":669_21" function="internal">
        <lane id=":669_21_0" index="0" disallow="pedestrian" speed="9.02" length="13.15" shape="481.78,708.71 482.02,709.38 480.23,714.19 475.05,719.35"/>
    </edge>
    <edge id=":669_10" function="internal">
        <lane id=":669_10_0" index="0" disallow="pedestrian" speed="7.00" length="8.87" shape="471.12,714.30 474.67,711.00 476.31,708.11 476.23,707.41"/>
    </edge>
    <edge id=":669_11" function="internal">
        <lane id=":669_11_0" index="0" disallow="pedestrian" speed="13.89" length="22.93" shape="471.12,714.30 476.54,709.89 480.34,706.90 484.50,704.58 490.99,702.20"/>
        <lane id=":669_11_1" index="1" disallow="pedestrian" speed="13.89" length="22.93" shape="473.08,716.82 478.24,712.62 481.84,709.75 485.79,707.52 491.96,705.25"/>
    </edge>
    <edge id=":669_13" function="internal">
        <lane id=":669_13_0" index="0" disallow="pedestrian" speed="9.10" length="4.51" shape="473.08,716.82 476.99,714.57"/>
    </edge>
    <edge id=":669_22" function="internal">
        <lane id=":669_22_0" index="0" disallow="pedestrian" speed="7.00" length="4.79" shape="476.23,707.41 476.03,705.64 473.85,703.58"/>
    </edge>
    <edge id=":669_23" function="internal">
        <lane id=":669_23_0" index="0" disallow="pedestrian" speed="9.10" length="20.24" shape="476.99,714.57 479.39,713.18 484.48,713.01 488.35,716.32 491.00,723.11"/>
    </edge>
    <edge id=":669_c0" function="crossing" crossingEdges="1485 -1485">
        <lane id=":669_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="492.09,720.79 482.75,723.02" outlineShape="492.55,722.74 483.21,724.97 482.74,723.54 482.11,722.56 481.32,722.03 480.37,721.95 482.28,721.08 491.62,718.85 491.76,718.81 491.80,719.12"/>
    </edge>
    <edge id=":669_c1" function="crossing" crossingEdges="-674 674">
        <lane id=":669_c1_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="488.60,701.29 491.51,710.43" outlineShape="490.51,700.68 493.42,709.83 492.37,710.51 491.69,711.78 491.45,713.16 489.61,711.04 486.70,701.89 486.25,700.48 487.43,700.77 489.11,700.90"/>
    </edge>
    <edge id=":669_c2" function="crossing" crossingEdges="-670 670">
        <lane id=":669_c2_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="474.76,705.97 479.63,697.70" outlineShape="473.03,704.96 477.91,696.69 480.71,698.24 481.43,698.59 481.35,698.72 476.48,706.99 474.44,708.23 474.60,706.97 474.14,705.88"/>
    </edge>
    <edge id=":669_c3" function="crossing" crossingEdges="1495 -1495">
        <lane id=":669_c3_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="479.58,721.91 471.72,711.81" outlineShape="478.00,723.14 470.14,713.04 472.21,711.27 473.07,710.30 473.29,710.58 481.15,720.68 482.11,722.56 481.32,722.03 480.37,721.95 479.26,722.32"/>
    </edge>
    <edge id=":669_w0" function="walkingarea">
        <lane id=":669_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.36" width="4.00" shape="478.00,723.14 479.23,724.72 481.27,725.43 483.21,724.97 482.74,723.54 482.11,722.56 481.32,722.03 480.37,721.95 479.26,722.32"/>
    </edge>
    <edge id=":669_w1" function="walkingarea">
        <lane id=":669_w1_0" index="0" allow="pedestrian" speed="2.78" length="8.16" width="4.00" shape="492.55,722.74 494.50,722.27 494.03,711.73 493.42,709.83 492.37,710.51 491.69,711.78 491.36,713.64 491.40,716.08 491.80,719.12"/>
    </edge>
    <edge id=":669_w2" function="walkingarea">
        <lane id=":669_w2_0" index="0" allow="pedestrian" speed="2.78" length="8.14" width="4.00" shape="490.51,700.68 489.90,698.77 478.92,694.97 477.91,696.69 480.71,698.24 483.23,699.44 485.47,700.28 487.43,700.77 489.11,700.90"/>
    </edge>
    <edge id=":669_w3" function="walkingarea">
        <lane id=":669_w3_0" index="0" allow="pedestrian" speed="2.78" length="5.39" width="4.00" shape="473.03,704.96 472.02,706.68 468.91,711.46 470.14,713.04 472.21,711.27 473.64,709.66 474.44,708.23 474.60,706.97 474.14,705.88"/>
    </edge>
    <edge id=":681_0" function="internal">
        <lane id=":681_0_0" index="0" disallow="pedestrian" speed="7.31" length="5.16" shape="703.72,747.70 700.94,747.18 698.62,747.40"/>
    </edge>
    <edge id=":681_1" function="internal">
        <lane id=":681_1_0" index="0" disallow="pedestrian" speed="13.89" length="23.10" shape="703.72,747.70 697.45,744.97 693.70,741.68 690.48,737.89 685.84,733.63"/>
    </edge>
    <edge id=":681_2" function="internal">
        <lane id=":681_2_0" index="0" disallow="pedestrian" speed="9.72" length="3.21" shape="704.63,744.63 701.91,742.92"/>
    </edge>
    <edge id=":681_14" function="internal">
        <lane id=":681_14_0" index="0" disallow="pedestrian" speed="7.31" length="4.35" shape="698.62,747.40 696.73,748.36 695.28,750.06"/>
    </edge>
    <edge id=":681_15" function="internal">
        <lane id=":681_15_0" index="0" disallow="pedestrian" speed="9.72" length="17.28" shape="701.91,742.92 701.42,742.61 699.66,738.90 699.35,733.50 700.49,726.42"/>
    </edge>
    <edge id=":681_3" function="internal">
        <lane id=":681_3_0" index="0" disallow="pedestrian" speed="7.82" length="8.09" shape="703.61,727.15 702.92,731.54 703.17,734.89 703.29,735.14"/>
    </edge>
    <edge id=":681_4" function="internal">
        <lane id=":681_4_0" index="0" disallow="pedestrian" speed="13.89" length="24.50" shape="703.61,727.15 702.05,733.62 700.49,739.03 698.40,744.22 695.28,750.06"/>
    </edge>
    <edge id=":681_5" function="internal">
        <lane id=":681_5_0" index="0" disallow="pedestrian" speed="9.10" length="4.83" shape="703.61,727.15 701.86,731.65"/>
    </edge>
    <edge id=":681_16" function="internal">
        <lane id=":681_16_0" index="0" disallow="pedestrian" speed="7.82" length="4.80" shape="703.29,735.14 704.35,737.21 706.47,738.50"/>
    </edge>
    <edge id=":681_17" function="internal">
        <lane id=":681_17_0" index="0" disallow="pedestrian" speed="9.10" length="19.64" shape="701.86,731.65 701.02,733.84 697.19,737.15 692.13,737.08 685.84,733.63"/>
    </edge>
    <edge id=":681_6" function="internal">
        <lane id=":681_6_0" index="0" disallow="pedestrian" speed="6.20" length="6.39" shape="689.66,728.50 692.39,730.00 694.59,730.03 695.40,729.33"/>
    </edge>
    <edge id=":681_7" function="internal">
        <lane id=":681_7_0" index="0" disallow="pedestrian" speed="13.89" length="20.31" shape="689.66,728.50 694.28,732.13 697.49,734.64 700.99,736.58 706.47,738.50"/>
        <lane id=":681_7_1" index="1" disallow="pedestrian" speed="13.89" length="20.31" shape="687.75,731.07 692.64,734.89 696.05,737.52 699.76,739.55 705.55,741.57"/>
    </edge>
    <edge id=":681_9" function="internal">
        <lane id=":681_9_0" index="0" disallow="pedestrian" speed="10.38" length="12.32" shape="687.75,731.07 693.10,735.89 695.85,740.20"/>
    </edge>
    <edge id=":681_18" function="internal">
        <lane id=":681_18_0" index="0" disallow="pedestrian" speed="6.20" length="4.24" shape="695.40,729.33 696.25,728.59 697.38,725.68"/>
    </edge>
    <edge id=":681_19" function="internal">
        <lane id=":681_19_0" index="0" disallow="pedestrian" speed="10.38" length="10.27" shape="695.85,740.20 696.14,740.66 696.87,745.39 695.28,750.06"/>
    </edge>
    <edge id=":681_10" function="internal">
        <lane id=":681_10_0" index="0" disallow="pedestrian" speed="8.63" length="11.28" shape="689.77,746.82 691.10,743.32 690.89,739.95 689.13,736.73 688.77,736.39"/>
    </edge>
    <edge id=":681_11" function="internal">
        <lane id=":681_11_0" index="0" disallow="pedestrian" speed="13.89" length="23.10" shape="689.77,746.82 693.00,740.97 694.75,736.72 695.90,732.24 697.38,725.68"/>
        <lane id=":681_11_1" index="1" disallow="pedestrian" speed="13.89" length="23.10" shape="692.53,748.44 695.90,742.34 697.73,737.92 698.95,733.25 700.49,726.42"/>
    </edge>
    <edge id=":681_13" function="internal">
        <lane id=":681_13_0" index="0" disallow="pedestrian" speed="9.32" length="4.79" shape="692.53,748.44 695.36,744.58"/>
    </edge>
    <edge id=":681_20" function="internal">
        <lane id=":681_20_0" index="0" disallow="pedestrian" speed="8.63" length="4.03" shape="688.77,736.39 685.84,733.63"/>
    </edge>
    <edge id=":681_21" function="internal">
        <lane id=":681_21_0" index="0" disallow="pedestrian" speed="9.32" length="11.19" shape="695.36,744.58 698.48,742.15 701.87,741.14 705.55,741.57"/>
    </edge>
    <edge id=":681_c0" function="crossing" crossingEdges="1166 -1166">
        <lane id=":681_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="705.01,736.40 701.34,748.66" outlineShape="706.92,736.97 703.26,749.23 701.75,748.88 700.40,748.78 699.22,748.93 699.43,748.09 703.09,735.82 704.61,733.84 704.62,734.05 705.07,735.42 705.84,736.40"/>
    </edge>
    <edge id=":681_c1" function="crossing" crossingEdges="1204 -1204">
        <lane id=":681_c1_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="695.36,727.26 704.71,729.46" outlineShape="695.82,725.32 705.16,727.52 705.26,727.54 705.16,727.52 704.67,730.10 704.55,731.48 704.25,731.41 694.90,729.21 692.99,728.34 693.94,728.25 694.73,727.71 695.35,726.73"/>
    </edge>
    <edge id=":681_c2" function="crossing" crossingEdges="-682 682">
        <lane id=":681_c2_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="686.49,736.11 692.22,728.41" outlineShape="684.88,734.92 690.62,727.22 691.88,728.00 692.99,728.34 693.94,728.25 694.73,727.71 693.82,729.60 688.09,737.31 687.78,737.73 686.92,736.67"/>
    </edge>
    <edge id=":681_c3" function="crossing" crossingEdges="1180 -1180">
        <lane id=":681_c3_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="697.68,749.15 689.41,744.28" outlineShape="696.66,750.88 688.39,746.00 688.30,745.95 688.39,746.00 689.26,744.06 689.54,742.15 689.52,742.03 701.07,748.83 700.40,748.78 699.22,748.93 698.20,749.33 697.35,749.98"/>
    </edge>
    <edge id=":681_w0" function="walkingarea">
        <lane id=":681_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.97" width="4.00" shape="696.66,750.88 698.39,751.89 702.69,751.15 703.26,749.23 701.75,748.88 700.40,748.78 699.22,748.93 698.20,749.33 697.35,749.98"/>
    </edge>
    <edge id=":681_w1" function="walkingarea">
        <lane id=":681_w1_0" index="0" allow="pedestrian" speed="2.78" length="5.91" width="4.00" shape="706.92,736.97 707.50,735.05 707.11,727.97 705.16,727.52 704.67,730.10 704.49,732.27 704.62,734.05 705.07,735.42 705.84,736.40"/>
    </edge>
    <edge id=":681_w2" function="walkingarea">
        <lane id=":681_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.36" width="4.00" shape="695.82,725.32 693.87,724.86 691.81,725.61 690.62,727.22 691.88,728.00 692.99,728.34 693.94,728.25 694.73,727.71 695.35,726.73"/>
    </edge>
    <edge id=":681_w3" function="walkingarea">
        <lane id=":681_w3_0" index="0" allow="pedestrian" speed="2.78" length="7.14" width="4.00" shape="684.88,734.92 683.69,736.52 686.67,744.99 688.39,746.00 689.26,744.06 689.54,742.15 689.25,740.29 688.38,738.46 686.92,736.67"/>
    </edge>
    <edge id=":689_0" function="internal">
        <lane id=":689_0_0" index="0" disallow="pedestrian" speed="11.51" length="9.22" shape="672.30,399.81 670.97,397.37 669.63,395.73 668.82,394.08 669.09,391.61"/>
    </edge>
    <edge id=":689_1" function="internal">
        <lane id=":689_1_0" index="0" disallow="pedestrian" speed="8.85" length="5.33" shape="675.19,393.55 674.76,395.05 674.62,396.14 674.80,397.23 675.30,398.71"/>
    </edge>
    <edge id=":689_c0" function="crossing" crossingEdges="-690 690">
        <lane id=":689_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="676.12,396.28 670.11,398.48" outlineShape="676.81,398.16 670.80,400.36 669.87,398.40 668.88,396.96 668.79,396.83 669.42,396.60 675.43,394.40 677.17,394.17 676.72,394.03 676.46,394.89 676.31,395.55 676.26,396.11 676.33,396.67 676.51,397.32"/>
    </edge>
    <edge id=":689_w0" function="walkingarea">
        <lane id=":689_w0_0" index="0" allow="pedestrian" speed="2.78" length="7.02" width="4.00" shape="667.57,391.12 665.66,390.52 665.19,392.76 665.34,394.43 665.96,395.81 666.86,397.18 667.90,398.83 668.92,401.05 670.80,400.36 669.87,398.40 668.88,396.96 668.00,395.77 667.37,394.57 667.18,393.11"/>
    </edge>
    <edge id=":689_w1" function="walkingarea">
        <lane id=":689_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.74" width="4.00" shape="676.81,398.16 678.69,397.47 678.62,394.64 676.72,394.03 676.46,394.89 676.31,395.55 676.26,396.11 676.33,396.67 676.51,397.32"/>
    </edge>
    <edge id=":695_0" function="internal">
        <lane id=":695_0_0" index="0" disallow="pedestrian" speed="6.32" length="5.44" shape="788.75,489.35 787.63,486.84 786.02,485.46 785.45,485.40"/>
    </edge>
    <edge id=":695_1" function="internal">
        <lane id=":695_1_0" index="0" disallow="pedestrian" speed="13.89" length="23.47" shape="788.75,489.35 786.82,482.41 785.97,477.45 786.34,472.49 788.03,465.55"/>
        <lane id=":695_1_1" index="1" disallow="pedestrian" speed="13.89" length="23.47" shape="791.82,488.48 790.03,482.04 789.23,477.45 789.55,472.85 791.12,466.41"/>
    </edge>
    <edge id=":695_3" function="internal">
        <lane id=":695_3_0" index="0" disallow="pedestrian" speed="8.86" length="6.68" shape="791.82,488.48 791.01,482.43 791.20,481.88"/>
    </edge>
    <edge id=":695_14" function="internal">
        <lane id=":695_14_0" index="0" disallow="pedestrian" speed="6.32" length="4.29" shape="785.45,485.40 783.91,485.22 781.32,486.11"/>
    </edge>
    <edge id=":695_15" function="internal">
        <lane id=":695_15_0" index="0" disallow="pedestrian" speed="8.86" length="14.62" shape="791.20,481.88 792.47,478.11 796.21,475.50 802.23,474.61"/>
    </edge>
    <edge id=":695_4" function="internal">
        <lane id=":695_4_0" index="0" disallow="pedestrian" speed="7.53" length="11.00" shape="802.24,477.81 797.99,478.44 795.36,480.28 794.33,483.33 794.36,483.60"/>
    </edge>
    <edge id=":695_5" function="internal">
        <lane id=":695_5_0" index="0" disallow="pedestrian" speed="13.89" length="23.13" shape="802.24,477.81 796.16,478.40 791.78,480.05 787.41,482.66 781.32,486.11"/>
        <lane id=":695_5_1" index="1" disallow="pedestrian" speed="13.89" length="23.13" shape="802.24,477.81 795.96,477.94 791.14,478.58 786.28,480.20 779.86,483.26"/>
    </edge>
    <edge id=":695_7" function="internal">
        <lane id=":695_7_0" index="0" disallow="pedestrian" speed="8.49" length="6.68" shape="802.24,477.81 796.17,477.12 795.67,476.84"/>
    </edge>
    <edge id=":695_16" function="internal">
        <lane id=":695_16_0" index="0" disallow="pedestrian" speed="7.53" length="4.04" shape="794.36,483.60 794.90,487.60"/>
    </edge>
    <edge id=":695_17" function="internal">
        <lane id=":695_17_0" index="0" disallow="pedestrian" speed="8.49" length="12.83" shape="795.67,476.84 792.30,474.99 790.61,471.42 791.12,466.41"/>
    </edge>
    <edge id=":695_8" function="internal">
        <lane id=":695_8_0" index="0" disallow="pedestrian" speed="6.26" length="5.76" shape="797.28,468.13 796.91,470.97 797.61,473.00 798.22,473.42"/>
    </edge>
    <edge id=":695_9" function="internal">
        <lane id=":695_9_0" index="0" disallow="pedestrian" speed="13.89" length="20.11" shape="797.28,468.13 795.42,473.83 794.10,477.87 793.78,481.91 794.90,487.60"/>
    </edge>
    <edge id=":695_10" function="internal">
        <lane id=":695_10_0" index="0" disallow="pedestrian" speed="13.89" length="4.77" shape="794.20,467.27 792.40,471.68"/>
    </edge>
    <edge id=":695_18" function="internal">
        <lane id=":695_18_0" index="0" disallow="pedestrian" speed="6.26" length="4.28" shape="798.22,473.42 799.38,474.22 802.23,474.61"/>
    </edge>
    <edge id=":695_19" function="internal">
        <lane id=":695_19_0" index="0" disallow="pedestrian" speed="13.89" length="17.33" shape="792.40,471.68 792.25,472.05 789.21,476.31 785.08,480.05 779.86,483.26"/>
    </edge>
    <edge id=":695_11" function="internal">
        <lane id=":695_11_0" index="0" disallow="pedestrian" speed="12.97" length="12.77" shape="776.94,477.56 781.02,475.08 784.23,472.25 786.43,469.25"/>
    </edge>
    <edge id=":695_12" function="internal">
        <lane id=":695_12_0" index="0" disallow="pedestrian" speed="13.89" length="25.90" shape="776.94,477.56 784.27,474.66 790.08,473.93 795.65,474.27 802.23,474.61"/>
    </edge>
    <edge id=":695_13" function="internal">
        <lane id=":695_13_0" index="0" disallow="pedestrian" speed="9.13" length="5.95" shape="778.40,480.41 784.03,478.49"/>
    </edge>
    <edge id=":695_20" function="internal">
        <lane id=":695_20_0" index="0" disallow="pedestrian" speed="12.97" length="4.04" shape="786.43,469.25 786.57,469.07 788.03,465.55"/>
    </edge>
    <edge id=":695_21" function="internal">
        <lane id=":695_21_0" index="0" disallow="pedestrian" speed="9.13" length="15.66" shape="784.03,478.49 784.17,478.44 788.85,478.98 792.42,482.03 794.90,487.60"/>
    </edge>
    <edge id=":695_c0" function="crossing" crossingEdges="1311 -1311">
        <lane id=":695_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="795.90,485.24 786.66,487.86" outlineShape="796.44,487.17 787.21,489.78 787.11,489.81 787.21,489.78 786.73,488.53 786.10,487.63 785.31,487.08 784.38,486.88 784.25,486.90 786.12,485.93 795.35,483.32 796.10,483.11 796.00,484.81"/>
    </edge>
    <edge id=":695_c1" function="crossing" crossingEdges="1357 -1357">
        <lane id=":695_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="800.22,473.02 800.24,479.42" outlineShape="802.22,472.91 802.25,479.51 799.86,479.64 798.25,480.22 798.24,479.43 798.22,473.03 798.64,471.00 799.05,471.91 799.78,472.52 800.83,472.89"/>
    </edge>
    <edge id=":695_c2" function="crossing" crossingEdges="1307 -1307">
        <lane id=":695_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="785.96,467.04 798.29,470.48" outlineShape="786.49,465.12 798.82,468.56 798.57,469.92 798.65,471.04 799.05,471.91 799.78,472.52 797.75,472.41 785.42,468.97 784.82,468.80 785.69,467.29"/>
    </edge>
    <edge id=":695_c3" function="crossing" crossingEdges="-696 696">
        <lane id=":695_c3_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="783.83,486.62 778.00,475.23" outlineShape="782.05,487.53 776.22,476.14 776.17,476.05 776.22,476.14 778.84,474.64 779.64,474.05 779.78,474.32 785.61,485.71 786.17,487.74 786.10,487.63 785.31,487.08 784.38,486.88 783.29,487.03"/>
    </edge>
    <edge id=":695_w0" function="walkingarea">
        <lane id=":695_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.34" width="4.00" shape="782.05,487.53 782.96,489.31 785.28,490.33 787.21,489.78 786.73,488.53 786.10,487.63 785.31,487.08 784.38,486.88 783.29,487.03"/>
    </edge>
    <edge id=":695_w1" function="walkingarea">
        <lane id=":695_w1_0" index="0" allow="pedestrian" speed="2.78" length="5.97" width="4.00" shape="796.44,487.17 798.37,486.62 802.25,481.41 802.24,479.41 799.86,479.64 798.05,480.29 796.80,481.37 796.12,482.87 796.00,484.81"/>
    </edge>
    <edge id=":695_w2" function="walkingarea">
        <lane id=":695_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.35" width="4.00" shape="802.22,473.01 802.21,471.01 800.75,469.09 798.82,468.56 798.57,469.92 798.65,471.04 799.05,471.91 799.78,472.52 800.83,472.89"/>
    </edge>
    <edge id=":695_w3" function="walkingarea">
        <lane id=":695_w3_0" index="0" allow="pedestrian" speed="2.78" length="9.34" width="4.00" shape="786.49,465.12 784.57,464.58 775.31,474.36 776.22,476.14 778.84,474.64 781.09,473.00 782.99,471.23 784.52,469.33 785.69,467.29"/>
    </edge>
    <edge id=":801_0" function="internal">
        <lane id=":801_0_0" index="0" disallow="pedestrian" speed="13.89" length="22.43" shape="755.79,204.21 750.60,208.64 746.90,211.84 743.93,215.35 740.92,220.67"/>
    </edge>
    <edge id=":801_1" function="internal">
        <lane id=":801_1_0" index="0" disallow="pedestrian" speed="13.89" length="5.79" shape="753.66,201.83 749.06,205.33"/>
    </edge>
    <edge id=":801_6" function="internal">
        <lane id=":801_6_0" index="0" disallow="pedestrian" speed="13.89" length="18.61" shape="749.06,205.33 748.09,206.07 743.45,207.77 738.25,207.95 731.01,207.62"/>
    </edge>
    <edge id=":801_2" function="internal">
        <lane id=":801_2_0" index="0" disallow="pedestrian" speed="13.89" length="21.41" shape="731.19,201.22 737.62,202.01 742.39,202.94 746.64,202.57 751.53,199.44"/>
    </edge>
    <edge id=":801_3" function="internal">
        <lane id=":801_3_0" index="0" disallow="pedestrian" speed="9.10" length="20.71" shape="731.10,204.42 738.28,205.62 742.31,208.73 743.19,213.75 742.18,216.83"/>
    </edge>
    <edge id=":801_7" function="internal">
        <lane id=":801_7_0" index="0" disallow="pedestrian" speed="9.10" length="4.04" shape="742.18,216.83 740.92,220.67"/>
    </edge>
    <edge id=":801_4" function="internal">
        <lane id=":801_4_0" index="0" disallow="pedestrian" speed="6.19" length="6.48" shape="735.17,217.85 736.15,214.86 735.77,212.69 734.88,212.00"/>
    </edge>
    <edge id=":801_5" function="internal">
        <lane id=":801_5_0" index="0" disallow="pedestrian" speed="13.89" length="24.20" shape="738.04,219.26 741.32,212.56 743.96,207.81 747.02,203.84 751.53,199.44"/>
    </edge>
    <edge id=":801_8" function="internal">
        <lane id=":801_8_0" index="0" disallow="pedestrian" speed="6.19" length="4.24" shape="734.88,212.00 734.03,211.34 730.92,210.82"/>
    </edge>
    <edge id=":801_c0" function="crossing" crossingEdges="1365 -1365">
        <lane id=":801_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="748.97,199.58 755.37,206.74" outlineShape="750.46,198.25 756.86,205.41 753.81,208.00 747.20,200.60"/>
    </edge>
    <edge id=":801_c1" function="crossing" crossingEdges="1361 -1361">
        <lane id=":801_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="732.87,212.48 733.23,199.68" outlineShape="730.87,212.42 731.24,199.62 735.23,200.03 735.23,199.74 734.87,212.53 734.41,214.59 734.14,213.67 733.46,213.01 732.37,212.59"/>
    </edge>
    <edge id=":801_c2" function="crossing" crossingEdges="-802 802">
        <lane id=":801_c2_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="743.23,219.57 734.61,215.35" outlineShape="742.35,221.37 733.73,217.15 734.27,215.75 734.41,214.59 734.14,213.67 733.46,213.01 735.49,213.56 744.11,217.78 744.24,217.84"/>
    </edge>
    <edge id=":801_w0" function="walkingarea">
        <lane id=":801_w0_0" index="0" allow="pedestrian" speed="2.78" length="13.71" width="4.00" shape="742.35,221.37 744.15,222.25 758.19,206.90 756.86,205.41 753.32,208.41 750.58,210.59 748.37,212.45 746.43,214.52 744.52,217.32"/>
    </edge>
    <edge id=":801_w1" function="walkingarea">
        <lane id=":801_w1_0" index="0" allow="pedestrian" speed="2.78" length="12.20" width="4.00" shape="750.46,198.25 749.13,196.76 731.29,197.63 731.24,199.62 735.51,200.06 738.91,200.82 741.77,201.45 744.42,201.52 747.21,200.60"/>
    </edge>
    <edge id=":801_w2" function="walkingarea">
        <lane id=":801_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.36" width="4.00" shape="730.87,212.42 730.81,214.42 731.93,216.27 733.73,217.15 734.27,215.75 734.41,214.59 734.14,213.67 733.46,213.01 732.37,212.59"/>
    </edge>
    <edge id=":835_0" function="internal">
        <lane id=":835_0_0" index="0" disallow="pedestrian" speed="9.79" length="17.64" shape="815.93,364.20 819.65,367.05 821.92,370.50 822.73,374.55 822.08,379.19"/>
        <lane id=":835_0_1" index="1" disallow="pedestrian" speed="8.59" length="13.36" shape="814.34,366.97 817.16,369.13 818.88,371.75 819.49,374.81 819.00,378.33"/>
    </edge>
    <edge id=":835_2" function="internal">
        <lane id=":835_2_0" index="0" disallow="pedestrian" speed="5.42" length="4.81" shape="812.83,376.61 813.01,375.35 812.79,374.24 812.17,373.30 811.15,372.52"/>
        <lane id=":835_2_1" index="1" disallow="pedestrian" speed="7.18" length="4.87" shape="815.91,377.47 816.25,375.08 815.83,372.99 815.65,372.72"/>
    </edge>
    <edge id=":835_4" function="internal">
        <lane id=":835_4_0" index="0" disallow="pedestrian" speed="7.18" length="4.22" shape="815.65,372.72 814.66,371.22 812.75,369.75"/>
    </edge>
    <edge id=":835_c0" function="crossing" crossingEdges="-836 836">
        <lane id=":835_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="812.09,374.91 818.46,363.80" outlineShape="810.36,373.91 816.73,362.81 821.02,363.36 817.72,361.07 816.78,362.72 820.20,364.80 813.83,375.90 811.29,376.18 811.38,375.71 811.37,375.27 811.27,374.87 811.06,374.51 810.76,374.19"/>
    </edge>
    <edge id=":835_w0" function="walkingarea">
        <lane id=":835_w0_0" index="0" allow="pedestrian" speed="2.78" length="12.95" width="4.00" shape="823.62,379.62 825.55,380.16 826.30,376.13 826.24,372.44 825.34,369.09 823.63,366.08 821.09,363.41 817.72,361.07 816.73,362.81 819.69,364.87 821.93,367.22 823.44,369.87 824.23,372.83 824.29,376.08"/>
    </edge>
    <edge id=":835_w1" function="walkingarea">
        <lane id=":835_w1_0" index="0" allow="pedestrian" speed="2.78" length="1.83" width="4.00" shape="810.36,373.91 809.36,375.65 811.29,376.18 811.38,375.71 811.37,375.27 811.27,374.87 811.06,374.51 810.76,374.19"/>
    </edge>
    <edge id=":946_0" function="internal">
        <lane id=":946_0_0" index="0" disallow="pedestrian" speed="9.26" length="11.84" shape="297.15,767.15 293.12,766.28 290.06,765.17 287.97,763.80 286.86,762.18"/>
    </edge>
    <edge id=":946_1" function="internal">
        <lane id=":946_1_0" index="0" disallow="pedestrian" speed="7.03" length="2.19" shape="292.88,760.01 293.64,761.53 293.96,761.89"/>
    </edge>
    <edge id=":946_2" function="internal">
        <lane id=":946_2_0" index="0" disallow="pedestrian" speed="7.03" length="4.37" shape="293.96,761.89 294.69,762.70 296.03,763.52 297.67,763.99"/>
    </edge>
    <edge id=":946_c0" function="crossing" crossingEdges="-2061 2061">
        <lane id=":946_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="295.95,762.09 294.92,768.41" outlineShape="297.93,762.41 296.87,768.83 292.65,769.85 293.11,769.99 296.57,770.70 296.89,768.73 292.94,768.08 293.98,761.77 294.49,759.71 294.73,760.25 295.18,760.91 295.72,761.46 296.36,761.89 297.10,762.21"/>
    </edge>
    <edge id=":946_w0" function="walkingarea">
        <lane id=":946_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.34" width="4.00" shape="285.35,762.73 283.47,763.41 284.38,765.13 285.80,766.65 287.73,767.97 290.17,769.08 293.11,769.99 296.57,770.70 296.89,768.73 293.80,768.11 291.18,767.34 289.02,766.41 287.33,765.33 286.11,764.11"/>
    </edge>
    <edge id=":946_w1" function="walkingarea">
        <lane id=":946_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.96" width="4.00" shape="297.93,762.41 298.25,760.44 296.26,758.79 294.38,759.47 294.73,760.25 295.18,760.91 295.72,761.46 296.36,761.89 297.10,762.21"/>
    </edge>
    <edge id=":95_0" function="internal">
        <lane id=":95_0_0" index="0" disallow="pedestrian" speed="6.44" length="6.09" shape="707.39,313.03 704.80,312.04 702.65,312.31 701.79,313.07"/>
    </edge>
    <edge id=":95_1" function="internal">
        <lane id=":95_1_0" index="0" disallow="pedestrian" speed="13.89" length="20.97" shape="707.39,313.03 702.23,310.13 698.41,308.55 694.35,307.99 688.48,308.18"/>
        <lane id=":95_1_1" index="1" disallow="pedestrian" speed="13.89" length="20.97" shape="708.98,310.25 703.34,307.09 699.15,305.37 694.70,304.77 688.27,304.99"/>
    </edge>
    <edge id=":95_3" function="internal">
        <lane id=":95_3_0" index="0" disallow="pedestrian" speed="9.85" length="4.89" shape="708.98,310.25 705.05,307.34"/>
    </edge>
    <edge id=":95_16" function="internal">
        <lane id=":95_16_0" index="0" disallow="pedestrian" speed="6.44" length="4.19" shape="701.79,313.07 700.93,313.82 699.64,316.58"/>
    </edge>
    <edge id=":95_17" function="internal">
        <lane id=":95_17_0" index="0" disallow="pedestrian" speed="9.85" length="16.06" shape="705.05,307.34 704.02,306.58 701.20,302.46 700.53,297.92 702.00,292.94"/>
    </edge>
    <edge id=":95_4" function="internal">
        <lane id=":95_4_0" index="0" disallow="pedestrian" speed="8.10" length="9.83" shape="704.88,294.34 704.45,296.80 705.52,299.34 708.09,301.98 708.83,302.47"/>
    </edge>
    <edge id=":95_5" function="internal">
        <lane id=":95_5_0" index="0" disallow="pedestrian" speed="13.89" length="22.90" shape="704.88,294.34 702.69,300.07 701.90,304.75 701.29,309.77 699.64,316.58"/>
        <lane id=":95_5_1" index="1" disallow="pedestrian" speed="13.89" length="22.90" shape="704.88,294.34 702.21,299.92 700.38,304.27 698.72,308.96 696.59,315.61"/>
    </edge>
    <edge id=":95_7" function="internal">
        <lane id=":95_7_0" index="0" disallow="pedestrian" speed="12.20" length="5.22" shape="704.88,294.34 702.02,298.71"/>
    </edge>
    <edge id=":95_18" function="internal">
        <lane id=":95_18_0" index="0" disallow="pedestrian" speed="8.10" length="4.01" shape="708.83,302.47 712.17,304.70"/>
    </edge>
    <edge id=":95_19" function="internal">
        <lane id=":95_19_0" index="0" disallow="pedestrian" speed="12.20" length="15.50" shape="702.02,298.71 698.31,301.95 693.72,304.04 688.27,304.99"/>
    </edge>
    <edge id=":95_8" function="internal">
        <lane id=":95_8_0" index="0" disallow="pedestrian" speed="10.68" length="11.74" shape="688.07,301.80 691.10,301.00 693.95,299.03 696.63,295.87 697.12,295.00"/>
    </edge>
    <edge id=":95_9" function="internal">
        <lane id=":95_9_0" index="0" disallow="pedestrian" speed="13.89" length="24.31" shape="688.07,301.80 694.56,301.13 699.91,300.74 705.36,301.61 712.17,304.70"/>
        <lane id=":95_9_1" index="1" disallow="pedestrian" speed="13.89" length="24.31" shape="688.07,301.80 694.38,301.60 699.29,302.23 704.21,304.06 710.57,307.48"/>
    </edge>
    <edge id=":95_11" function="internal">
        <lane id=":95_11_0" index="0" disallow="pedestrian" speed="8.47" length="5.27" shape="688.07,301.80 693.31,302.32"/>
    </edge>
    <edge id=":95_20" function="internal">
        <lane id=":95_20_0" index="0" disallow="pedestrian" speed="10.68" length="4.01" shape="697.12,295.00 699.13,291.53"/>
    </edge>
    <edge id=":95_21" function="internal">
        <lane id=":95_21_0" index="0" disallow="pedestrian" speed="8.47" length="15.34" shape="693.31,302.32 693.54,302.34 696.78,304.82 697.80,309.25 696.59,315.61"/>
    </edge>
    <edge id=":95_12" function="internal">
        <lane id=":95_12_0" index="0" disallow="pedestrian" speed="6.21" length="6.20" shape="693.54,314.64 694.04,311.64 693.37,309.56 692.55,309.05"/>
    </edge>
    <edge id=":95_13" function="internal">
        <lane id=":95_13_0" index="0" disallow="pedestrian" speed="13.89" length="23.61" shape="693.54,314.64 694.95,308.51 695.51,303.52 696.47,298.31 699.13,291.53"/>
        <lane id=":95_13_1" index="1" disallow="pedestrian" speed="13.89" length="23.61" shape="693.54,314.64 695.42,308.70 696.98,304.14 698.94,299.40 702.00,292.94"/>
    </edge>
    <edge id=":95_15" function="internal">
        <lane id=":95_15_0" index="0" disallow="pedestrian" speed="9.22" length="5.31" shape="693.54,314.64 695.82,309.85"/>
    </edge>
    <edge id=":95_22" function="internal">
        <lane id=":95_22_0" index="0" disallow="pedestrian" speed="6.21" length="4.26" shape="692.55,309.05 691.52,308.41 688.48,308.18"/>
    </edge>
    <edge id=":95_23" function="internal">
        <lane id=":95_23_0" index="0" disallow="pedestrian" speed="9.22" length="16.98" shape="695.82,309.85 696.31,308.82 700.07,305.69 704.83,305.24 710.57,307.48"/>
    </edge>
    <edge id=":95_c0" function="crossing" crossingEdges="836 -836">
        <lane id=":95_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="711.23,302.32 704.86,313.42" outlineShape="712.96,303.31 706.59,314.42 705.36,313.87 704.26,313.72 703.29,313.96 702.46,314.60 703.12,312.43 709.49,301.32 709.61,301.11 710.46,301.75"/>
    </edge>
    <edge id=":95_c1" function="crossing" crossingEdges="802 -802">
        <lane id=":95_c1_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="696.81,292.62 705.43,296.84" outlineShape="697.69,290.83 706.31,295.04 706.02,296.24 706.29,297.51 707.12,298.85 704.55,298.64 695.93,294.42 695.71,294.31 696.19,293.59"/>
    </edge>
    <edge id=":95_c2" function="crossing" crossingEdges="-96 96">
        <lane id=":95_c2_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="690.58,309.65 689.96,300.07" outlineShape="688.58,309.78 687.96,300.20 689.71,299.84 691.40,299.01 691.87,298.63 691.95,299.94 692.58,309.52 692.29,311.58 691.90,310.72 691.15,310.12 690.05,309.81"/>
    </edge>
    <edge id=":95_c3" function="crossing" crossingEdges="800 -800">
        <lane id=":95_c3_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="701.77,315.16 692.62,312.25" outlineShape="701.16,317.06 692.01,314.16 691.92,314.13 692.01,314.16 692.33,312.73 692.29,311.58 691.90,310.72 691.15,310.12 693.22,310.35 702.37,313.25 704.03,313.78 703.29,313.96 702.45,314.60 701.74,315.64"/>
    </edge>
    <edge id=":95_w0" function="walkingarea">
        <lane id=":95_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.61" width="4.00" shape="701.16,317.06 703.07,317.67 705.60,316.15 706.59,314.42 705.36,313.87 704.26,313.72 703.29,313.96 702.45,314.60 701.74,315.64"/>
    </edge>
    <edge id=":95_w1" function="walkingarea">
        <lane id=":95_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.58" width="4.00" shape="712.96,303.31 713.96,301.58 708.11,295.92 706.31,295.04 706.02,296.24 706.29,297.51 707.12,298.85 708.51,300.27 710.46,301.75"/>
    </edge>
    <edge id=":95_w2" function="walkingarea">
        <lane id=":95_w2_0" index="0" allow="pedestrian" speed="2.78" length="8.34" width="4.00" shape="697.69,290.83 695.89,289.95 687.83,298.20 687.96,300.20 689.71,299.84 691.40,299.01 693.05,297.68 694.64,295.88 696.19,293.59"/>
    </edge>
    <edge id=":95_w3" function="walkingarea">
        <lane id=":95_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.36" width="4.00" shape="688.58,309.78 688.71,311.78 690.10,313.55 692.01,314.16 692.33,312.73 692.29,311.58 691.90,310.72 691.15,310.12 690.05,309.81"/>
    </edge>
    <edge id=":950_w0" function="walkingarea">
        <lane id=":950_w0_0" index="0" allow="pedestrian" speed="2.78" length="11.60" width="2.00" shape="166.38,765.38 165.12,763.83 173.70,774.38 172.44,772.83"/>
    </edge>
    <edge id=":956_0" function="internal">
        <lane id=":956_0_0" index="0" disallow="pedestrian" speed="7.23" length="7.61" shape="210.60,580.15 209.62,578.64 208.24,577.55 206.48,576.89 204.32,576.65"/>
    </edge>
    <edge id=":956_1" function="internal">
        <lane id=":956_1_0" index="0" disallow="pedestrian" speed="9.93" length="13.22" shape="210.60,580.15 209.11,576.20 208.47,572.77 208.67,569.87 209.72,567.49"/>
    </edge>
    <edge id=":956_2" function="internal">
        <lane id=":956_2_0" index="0" disallow="pedestrian" speed="7.92" length="3.76" shape="214.97,571.15 213.76,573.25 213.34,574.52"/>
    </edge>
    <edge id=":956_3" function="internal">
        <lane id=":956_3_0" index="0" disallow="pedestrian" speed="10.06" length="12.49" shape="214.97,571.15 212.86,573.58 210.37,575.31 207.53,576.33 204.32,576.65"/>
        <lane id=":956_3_1" index="1" disallow="pedestrian" speed="8.78" length="9.38" shape="212.35,569.32 210.76,571.15 208.90,572.44 206.76,573.21 204.35,573.45"/>
    </edge>
    <edge id=":956_7" function="internal">
        <lane id=":956_7_0" index="0" disallow="pedestrian" speed="7.92" length="4.42" shape="213.34,574.52 213.11,575.22 213.03,577.09 213.51,578.83"/>
    </edge>
    <edge id=":956_5" function="internal">
        <lane id=":956_5_0" index="0" disallow="pedestrian" speed="7.28" length="6.27" shape="204.38,570.25 205.99,570.09 207.42,569.58 208.66,568.71 209.72,567.49"/>
    </edge>
    <edge id=":956_6" function="internal">
        <lane id=":956_6_0" index="0" disallow="pedestrian" speed="9.34" length="13.18" shape="204.38,570.25 206.93,570.81 209.30,572.42 211.49,575.10 213.51,578.83"/>
    </edge>
    <edge id=":956_c0" function="crossing" crossingEdges="-957 957">
        <lane id=":956_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="214.14,576.35 208.31,578.99" outlineShape="214.97,578.17 209.14,580.81 209.05,580.86 209.14,580.81 208.69,580.04 208.09,579.41 207.36,578.91 206.48,578.55 205.47,578.33 205.00,578.30 215.39,573.59 215.04,574.33 214.72,575.37 214.60,576.36 214.68,577.30"/>
    </edge>
    <edge id=":956_c1" function="crossing" crossingEdges="-1368 1368">
        <lane id=":956_c1_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="207.27,568.22 215.14,573.71" outlineShape="208.41,566.58 216.29,572.07 215.56,573.22 215.04,574.33 214.72,575.37 214.67,575.82 214.00,575.35 206.12,569.86 204.48,568.65 205.22,568.60 205.98,568.43 206.68,568.15 207.32,567.74 207.89,567.22"/>
    </edge>
    <edge id=":956_c2" function="crossing" crossingEdges="1481 -1481">
        <lane id=":956_c2_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="206.31,578.27 206.40,568.67" outlineShape="204.31,578.25 204.40,568.65 205.22,568.60 205.98,568.43 206.68,568.15 207.32,567.74 207.89,567.22 208.41,566.58 208.40,568.69 208.31,578.29 208.30,579.62 208.09,579.41 207.36,578.91 206.48,578.55 205.47,578.33"/>
    </edge>
    <edge id=":956_w0" function="walkingarea">
        <lane id=":956_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.09" width="4.00" shape="204.31,578.25 204.29,580.25 207.32,581.64 209.14,580.81 208.69,580.04 208.09,579.41 207.36,578.91 206.48,578.55 205.47,578.33"/>
    </edge>
    <edge id=":956_w1" function="walkingarea">
        <lane id=":956_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.57" width="4.00" shape="214.97,578.17 216.79,577.35 217.93,573.21 216.29,572.07 215.56,573.22 215.04,574.33 214.72,575.37 214.60,576.36 214.68,577.30"/>
    </edge>
    <edge id=":956_w2" function="walkingarea">
        <lane id=":956_w2_0" index="0" allow="pedestrian" speed="2.78" length="2.48" width="4.00" shape="208.41,566.58 206.77,565.44 204.41,566.65 204.40,568.65 205.22,568.60 205.98,568.43 206.68,568.15 207.32,567.74 207.89,567.22"/>
    </edge>

    <edge id="-1166" from="1165" to="681" priority="-1">
        <lane id="-1166_0" index="0" allow="pedestrian" speed="13.89" length="96.84" width="2.00" shape="795.76,777.91 702.97,750.19"/>
        <lane id="-1166_1" index="1" disallow="pedestrian" speed="13.89" length="96.84" shape="796.50,775.42 703.72,747.70"/>
        <lane id="-1166_2" index="2" disallow="pedestrian" speed="13.89" length="96.84" shape="797.42,772.35 704.63,744.63"/>
    </edge>
    <edge id="-1180" from="1179" to="681" priority="-1">
        <lane id="-1180_0" index="0" allow="pedestrian" speed="13.89" length="66.54" width="2.00" shape="653.75,802.83 687.53,745.50"/>
        <lane id="-1180_1" index="1" disallow="pedestrian" speed="13.89" length="66.54" shape="656.00,804.15 689.77,746.82"/>
        <lane id="-1180_2" index="2" disallow="pedestrian" speed="13.89" length="66.54" shape="658.75,805.77 692.53,748.44"/>
    </edge>
    <edge id="-1204" from="1203" to="681" priority="-1">
        <lane id="-1204_0" index="0" allow="pedestrian" speed="13.89" length="68.80" width="2.00" shape="721.90,660.78 706.14,727.74"/>
        <lane id="-1204_1" index="1" disallow="pedestrian" speed="13.89" length="68.80" shape="719.37,660.18 703.61,727.15"/>
    </edge>
    <edge id="-1307" from="835" to="695" priority="-1">
        <lane id="-1307_0" index="0" allow="pedestrian" speed="13.89" length="92.33" width="2.00" shape="824.58,379.89 799.79,468.82"/>
        <lane id="-1307_1" index="1" disallow="pedestrian" speed="13.89" length="92.33" shape="822.08,379.19 797.28,468.13"/>
        <lane id="-1307_2" index="2" disallow="pedestrian" speed="13.89" length="92.33" shape="819.00,378.33 794.20,467.27"/>
    </edge>
    <edge id="-1311" from="1310" to="695" priority="-1">
        <lane id="-1311_0" index="0" allow="pedestrian" speed="13.89" length="118.04" width="2.00" shape="818.39,603.63 786.24,490.05"/>
        <lane id="-1311_1" index="1" disallow="pedestrian" speed="13.89" length="118.04" shape="820.89,602.92 788.75,489.35"/>
        <lane id="-1311_2" index="2" disallow="pedestrian" speed="13.89" length="118.04" shape="823.97,602.05 791.82,488.48"/>
    </edge>
    <edge id="-1357" from="1356" to="695" priority="-1">
        <lane id="-1357_0" index="0" allow="pedestrian" speed="13.89" length="108.76" width="2.00" shape="911.01,479.98 802.25,480.41"/>
        <lane id="-1357_1" index="1" disallow="pedestrian" speed="13.89" length="108.76" shape="911.00,477.38 802.24,477.81"/>
    </edge>
    <edge id="-1361" from="1360" to="801" priority="-1">
        <lane id="-1361_0" index="0" allow="pedestrian" speed="13.89" length="55.78" width="2.00" shape="675.51,197.04 731.26,198.62"/>
        <lane id="-1361_1" index="1" disallow="pedestrian" speed="13.89" length="55.78" shape="675.43,199.64 731.19,201.22"/>
        <lane id="-1361_2" index="2" disallow="pedestrian" speed="13.89" length="55.78" shape="675.34,202.83 731.10,204.42"/>
    </edge>
    <edge id="-1365" from="1364" to="801" priority="-1">
        <lane id="-1365_0" index="0" allow="pedestrian" speed="13.89" length="79.70" width="2.00" shape="816.94,153.03 757.53,206.15"/>
        <lane id="-1365_1" index="1" disallow="pedestrian" speed="13.89" length="79.70" shape="815.21,151.09 755.79,204.21"/>
        <lane id="-1365_2" index="2" disallow="pedestrian" speed="13.89" length="79.70" shape="813.07,148.71 753.66,201.83"/>
    </edge>
    <edge id="-1368" from="956" to="363" priority="-1">
        <lane id="-1368_0" index="0" allow="pedestrian" speed="13.89" length="74.42" width="2.00" shape="207.59,566.01 250.15,504.96"/>
        <lane id="-1368_1" index="1" disallow="pedestrian" speed="13.89" length="74.42" shape="209.72,567.49 252.28,506.45"/>
    </edge>
    <edge id="-1481" from="1480" to="956" priority="-1">
        <lane id="-1481_0" index="0" allow="pedestrian" speed="13.89" length="107.18" width="2.00" shape="97.23,566.70 204.40,567.65"/>
        <lane id="-1481_1" index="1" disallow="pedestrian" speed="13.89" length="107.18" shape="97.21,569.30 204.38,570.25"/>
    </edge>
    <edge id="-1485" from="1484" to="669" priority="-1">
        <lane id="-1485_0" index="0" allow="pedestrian" speed="13.89" length="98.62" width="2.00" shape="505.18,821.12 482.24,725.20"/>
        <lane id="-1485_1" index="1" disallow="pedestrian" speed="13.89" length="98.62" shape="507.71,820.52 484.77,724.60"/>
        <lane id="-1485_2" index="2" disallow="pedestrian" speed="13.89" length="98.62" shape="510.82,819.77 487.88,723.85"/>
    </edge>
    <edge id="-1495" from="1494" to="669" priority="-1">
        <lane id="-1495_0" index="0" allow="pedestrian" speed="13.89" length="102.05" width="2.00" shape="388.99,774.91 469.52,712.25"/>
        <lane id="-1495_1" index="1" disallow="pedestrian" speed="13.89" length="102.05" shape="390.58,776.96 471.12,714.30"/>
        <lane id="-1495_2" index="2" disallow="pedestrian" speed="13.89" length="102.05" shape="392.55,779.49 473.08,716.82"/>
    </edge>
    <edge id="-1599" from="1598" to="1165" priority="-1">
        <lane id="-1599_0" index="0" allow="pedestrian" speed="13.89" length="123.67" width="2.00" shape="763.04,900.33 797.79,781.64"/>
        <lane id="-1599_1" index="1" disallow="pedestrian" speed="13.89" length="123.67" shape="765.53,901.06 800.28,782.37"/>
        <lane id="-1599_2" index="2" disallow="pedestrian" speed="13.89" length="123.67" shape="768.60,901.96 803.35,783.27"/>
    </edge>
    <edge id="-1607" from="1606" to="1165" priority="-1">
        <lane id="-1607_0" index="0" allow="pedestrian" speed="13.89" length="73.40" width="2.00" shape="885.47,738.08 821.68,774.39"/>
        <lane id="-1607_1" index="1" disallow="pedestrian" speed="13.89" length="73.40" shape="884.18,735.82 820.40,772.13"/>
        <lane id="-1607_2" index="2" disallow="pedestrian" speed="13.89" length="73.40" shape="882.60,733.04 818.82,769.35"/>
    </edge>
    <edge id="-1669" from="1668" to="1165" priority="-1">
        <lane id="-1669_0" index="0" allow="pedestrian" speed="13.89" length="71.24" width="2.00" shape="875.16,825.83 816.71,785.11"/>
        <lane id="-1669_1" index="1" disallow="pedestrian" speed="13.89" length="71.24" shape="876.65,823.69 818.20,782.97"/>
    </edge>
    <edge id="-1671" from="1670" to="1179" priority="-1">
        <lane id="-1671_0" index="0" allow="pedestrian" speed="13.89" length="115.39" width="2.00" shape="530.80,822.97 645.69,812.28"/>
        <lane id="-1671_1" index="1" disallow="pedestrian" speed="13.89" length="115.39" shape="531.04,825.56 645.93,814.87"/>
    </edge>
    <edge id="-1677" from="1676" to="1179" priority="-1">
        <lane id="-1677_0" index="0" allow="pedestrian" speed="13.89" length="54.55" width="2.00" shape="645.31,881.09 649.69,826.71"/>
        <lane id="-1677_1" index="1" disallow="pedestrian" speed="13.89" length="54.55" shape="647.90,881.29 652.28,826.92"/>
    </edge>
    <edge id="-1885" from="39" to="1360" priority="-1">
        <lane id="-1885_0" index="0" allow="pedestrian" speed="13.89" length="54.82" width="2.00" shape="603.53,176.08 655.48,193.56"/>
        <lane id="-1885_1" index="1" disallow="pedestrian" speed="13.89" length="54.82" shape="602.70,178.54 654.65,196.03"/>
        <lane id="-1885_2" index="2" disallow="pedestrian" speed="13.89" length="54.82" shape="601.68,181.57 653.63,199.06"/>
    </edge>
    <edge id="-1941" from="1940" to="1360" priority="-1">
        <lane id="-1941_0" index="0" allow="pedestrian" speed="13.89" length="60.56" width="2.00" shape="663.15,130.23 666.95,190.67"/>
        <lane id="-1941_1" index="1" disallow="pedestrian" speed="13.89" length="60.56" shape="660.56,130.39 664.36,190.83"/>
    </edge>
    <edge id="-2053" from="2052" to="1480" priority="-1">
        <lane id="-2053_0" index="0" allow="pedestrian" speed="13.89" length="82.39" width="2.00" shape="0.04,562.92 82.43,563.38"/>
        <lane id="-2053_1" index="1" disallow="pedestrian" speed="13.89" length="82.39" shape="0.03,565.52 82.41,565.98"/>
        <lane id="-2053_2" index="2" disallow="pedestrian" speed="13.89" length="82.39" shape="0.01,568.72 82.40,569.18"/>
    </edge>
    <edge id="-2055" from="2054" to="1480" priority="-1">
        <lane id="-2055_0" index="0" allow="pedestrian" speed="13.89" length="66.05" width="2.00" shape="103.45,647.46 86.55,583.62"/>
        <lane id="-2055_1" index="1" disallow="pedestrian" speed="13.89" length="66.05" shape="105.96,646.80 89.06,582.95"/>
    </edge>
    <edge id="-2059" from="2058" to="1480" priority="-1">
        <lane id="-2059_0" index="0" allow="pedestrian" speed="13.89" length="90.19" width="2.00" shape="121.75,477.44 94.29,563.35"/>
        <lane id="-2059_1" index="1" disallow="pedestrian" speed="13.89" length="90.19" shape="119.27,476.65 91.82,562.56"/>
    </edge>
    <edge id="-2061" from="946" to="1494" priority="-1">
        <lane id="-2061_0" index="0" allow="pedestrian" speed="13.89" length="88.63" width="2.00" shape="298.09,761.43 385.55,775.79"/>
        <lane id="-2061_1" index="1" disallow="pedestrian" speed="13.89" length="88.63" shape="297.67,763.99 385.12,778.35"/>
    </edge>
    <edge id="-211" from="210" to="6" priority="-1">
        <lane id="-211_0" index="0" allow="pedestrian" speed="13.89" length="92.01" width="2.00" shape="387.95,526.28 472.49,562.60"/>
        <lane id="-211_1" index="1" disallow="pedestrian" speed="13.89" length="92.01" shape="386.93,528.67 471.47,564.99"/>
        <lane id="-211_2" index="2" disallow="pedestrian" speed="13.89" length="92.01" shape="385.66,531.61 470.21,567.93"/>
    </edge>
    <edge id="-2168" from="1598" to="1676" priority="-1">
        <lane id="-2168_0" index="0" allow="pedestrian" speed="13.89" length="102.20" width="2.00" shape="758.51,910.55 657.78,893.29"/>
        <lane id="-2168_1" index="1" disallow="pedestrian" speed="13.89" length="102.20" shape="758.95,907.99 658.22,890.73"/>
    </edge>
    <edge id="-2170" from="1310" to="1203" priority="-1">
        <lane id="-2170_0" index="0" allow="pedestrian" speed="13.89" length="109.62" width="2.00" shape="822.56,615.41 722.46,660.10"/>
        <lane id="-2170_1" index="1" disallow="pedestrian" speed="13.89" length="109.62" shape="821.50,613.03 721.40,657.72"/>
    </edge>
    <edge id="-221" from="220" to="31" priority="-1">
        <lane id="-221_0" index="0" allow="pedestrian" speed="13.89" length="52.30" width="2.00" shape="321.90,423.78 328.02,371.84"/>
        <lane id="-221_1" index="1" disallow="pedestrian" speed="13.89" length="52.30" shape="324.49,424.08 330.60,372.14"/>
    </edge>
    <edge id="-2304" from="2303" to="61" priority="-1">
        <lane id="-2304_0" index="0" allow="pedestrian" speed="13.89" length="98.36" width="2.00" shape="532.96,172.23 497.10,263.82"/>
        <lane id="-2304_1" index="1" disallow="pedestrian" speed="13.89" length="98.36" shape="530.54,171.29 494.68,262.87"/>
    </edge>
    <edge id="-2305" from="2303" to="1940" priority="-1">
        <lane id="-2305_0" index="0" allow="pedestrian" speed="13.89" length="125.51" width="2.00" shape="529.56,160.76 647.44,117.68"/>
        <lane id="-2305_1" index="1" disallow="pedestrian" speed="13.89" length="125.51" shape="530.45,163.21 648.34,120.12"/>
        <lane id="-2305_2" index="2" disallow="pedestrian" speed="13.89" length="125.51" shape="531.55,166.21 649.43,123.12"/>
    </edge>
    <edge id="-2313" from="2312" to="1940" priority="-1">
        <lane id="-2313_0" index="0" allow="pedestrian" speed="13.89" length="108.34" width="2.00" shape="652.63,-0.34 661.47,107.63"/>
        <lane id="-2313_1" index="1" disallow="pedestrian" speed="13.89" length="108.34" shape="650.03,-0.13 658.88,107.84"/>
    </edge>
    <edge id="-2343" from="2342" to="1940" priority="-1">
        <lane id="-2343_0" index="0" allow="pedestrian" speed="13.89" length="106.39" width="2.00" shape="764.89,70.29 672.11,122.34"/>
        <lane id="-2343_1" index="1" disallow="pedestrian" speed="13.89" length="106.39" shape="763.62,68.02 670.84,120.08"/>
        <lane id="-2343_2" index="2" disallow="pedestrian" speed="13.89" length="106.39" shape="762.05,65.23 669.27,117.29"/>
    </edge>
    <edge id="-2344" from="2342" to="1364" priority="-1">
        <lane id="-2344_0" index="0" allow="pedestrian" speed="13.89" length="81.76" width="2.00" shape="778.61,62.52 823.30,130.99"/>
        <lane id="-2344_1" index="1" disallow="pedestrian" speed="13.89" length="81.76" shape="776.43,63.94 821.12,132.41"/>
        <lane id="-2344_2" index="2" disallow="pedestrian" speed="13.89" length="81.76" shape="773.75,65.69 818.44,134.16"/>
    </edge>
    <edge id="-2354" from="2353" to="1364" priority="-1">
        <lane id="-2354_0" index="0" allow="pedestrian" speed="13.89" length="117.46" width="2.00" shape="890.95,247.89 821.09,153.46"/>
        <lane id="-2354_1" index="1" disallow="pedestrian" speed="13.89" length="117.46" shape="893.04,246.34 823.18,151.91"/>
        <lane id="-2354_2" index="2" disallow="pedestrian" speed="13.89" length="117.46" shape="895.61,244.44 825.75,150.01"/>
    </edge>
    <edge id="-2368" from="2367" to="1364" priority="-1">
        <lane id="-2368_0" index="0" allow="pedestrian" speed="13.89" length="111.72" width="2.00" shape="938.75,112.91 830.78,141.62"/>
        <lane id="-2368_1" index="1" disallow="pedestrian" speed="13.89" length="111.72" shape="938.08,110.40 830.11,139.11"/>
    </edge>
    <edge id="-237" from="236" to="31" priority="-1">
        <lane id="-237_0" index="0" allow="pedestrian" speed="13.89" length="110.96" width="2.00" shape="406.93,265.10 342.57,355.48"/>
        <lane id="-237_1" index="1" disallow="pedestrian" speed="13.89" length="110.96" shape="404.81,263.59 340.46,353.97"/>
    </edge>
    <edge id="-239" from="220" to="210" priority="-1">
        <lane id="-239_0" index="0" allow="pedestrian" speed="13.89" length="84.19" width="2.00" shape="337.87,442.02 374.38,517.88"/>
        <lane id="-239_1" index="1" disallow="pedestrian" speed="13.89" length="84.19" shape="335.52,443.15 372.04,519.01"/>
        <lane id="-239_2" index="2" disallow="pedestrian" speed="13.89" length="84.19" shape="332.64,444.54 369.16,520.39"/>
    </edge>
    <edge id="-241" from="240" to="210" priority="-1">
        <lane id="-241_0" index="0" allow="pedestrian" speed="13.89" length="65.82" width="2.00" shape="301.79,564.01 357.90,529.61"/>
        <lane id="-241_1" index="1" disallow="pedestrian" speed="13.89" length="65.82" shape="303.14,566.23 359.26,531.83"/>
    </edge>
    <edge id="-267" from="266" to="210" priority="-1">
        <lane id="-267_0" index="0" allow="pedestrian" speed="13.89" length="95.06" width="2.00" shape="374.48,637.73 367.46,542.94"/>
        <lane id="-267_1" index="1" disallow="pedestrian" speed="13.89" length="95.06" shape="377.08,637.54 370.05,542.74"/>
    </edge>
    <edge id="-27" from="26" to="1" priority="-1">
        <lane id="-27_0" index="0" allow="pedestrian" speed="13.89" length="103.37" width="2.00" shape="616.57,422.20 525.27,470.68"/>
        <lane id="-27_1" index="1" disallow="pedestrian" speed="13.89" length="103.37" shape="615.35,419.90 524.05,468.38"/>
        <lane id="-27_2" index="2" disallow="pedestrian" speed="13.89" length="103.37" shape="613.85,417.07 522.55,465.56"/>
    </edge>
    <edge id="-272" from="236" to="61" priority="-1">
        <lane id="-272_0" index="0" allow="pedestrian" speed="13.89" length="67.37" width="2.00" shape="416.67,247.81 482.46,262.31"/>
        <lane id="-272_1" index="1" disallow="pedestrian" speed="13.89" length="67.37" shape="416.12,250.35 481.91,264.85"/>
        <lane id="-272_2" index="2" disallow="pedestrian" speed="13.89" length="67.37" shape="415.43,253.48 481.22,267.97"/>
    </edge>
    <edge id="-282" from="281" to="220" priority="-1">
        <lane id="-282_0" index="0" allow="pedestrian" speed="13.89" length="75.11" width="2.00" shape="240.35,400.47 311.74,423.78"/>
        <lane id="-282_1" index="1" disallow="pedestrian" speed="13.89" length="75.11" shape="239.54,402.94 310.94,426.25"/>
    </edge>
    <edge id="-3" from="2" to="1" priority="-1">
        <lane id="-3_0" index="0" allow="pedestrian" speed="13.89" length="73.51" width="2.00" shape="570.72,533.88 515.14,485.75"/>
        <lane id="-3_1" index="1" disallow="pedestrian" speed="13.89" length="73.51" shape="572.42,531.91 516.84,483.79"/>
        <lane id="-3_2" index="2" disallow="pedestrian" speed="13.89" length="73.51" shape="574.51,529.49 518.94,481.37"/>
    </edge>
    <edge id="-30" from="29" to="4" priority="-1">
        <lane id="-30_0" index="0" allow="pedestrian" speed="13.89" length="115.77" width="2.00" shape="569.27,324.07 478.60,396.05"/>
        <lane id="-30_1" index="1" disallow="pedestrian" speed="13.89" length="115.77" shape="567.65,322.03 476.99,394.02"/>
        <lane id="-30_2" index="2" disallow="pedestrian" speed="13.89" length="115.77" shape="565.66,319.53 475.00,391.51"/>
    </edge>
    <edge id="-32" from="31" to="4" priority="-1">
        <lane id="-32_0" index="0" allow="pedestrian" speed="13.89" length="113.98" width="2.00" shape="345.66,359.55 456.47,386.27"/>
        <lane id="-32_1" index="1" disallow="pedestrian" speed="13.89" length="113.98" shape="345.05,362.07 455.86,388.80"/>
    </edge>
    <edge id="-34" from="33" to="4" priority="-1">
        <lane id="-34_0" index="0" allow="pedestrian" speed="13.89" length="81.78" width="2.00" shape="406.57,468.50 454.40,402.17"/>
        <lane id="-34_1" index="1" disallow="pedestrian" speed="13.89" length="81.78" shape="408.68,470.02 456.51,403.69"/>
        <lane id="-34_2" index="2" disallow="pedestrian" speed="13.89" length="81.78" shape="411.27,471.89 459.11,405.56"/>
    </edge>
    <edge id="-364" from="363" to="220" priority="-1">
        <lane id="-364_0" index="0" allow="pedestrian" speed="13.89" length="81.24" width="2.00" shape="252.62,496.95 309.06,438.51"/>
        <lane id="-364_1" index="1" disallow="pedestrian" speed="13.89" length="81.24" shape="254.50,498.75 310.93,440.32"/>
        <lane id="-364_2" index="2" disallow="pedestrian" speed="13.89" length="81.24" shape="256.80,500.98 313.23,442.54"/>
    </edge>
    <edge id="-366" from="365" to="236" priority="-1">
        <lane id="-366_0" index="0" allow="pedestrian" speed="13.89" length="66.18" width="2.00" shape="334.19,237.58 399.91,245.27"/>
        <lane id="-366_1" index="1" disallow="pedestrian" speed="13.89" length="66.18" shape="333.88,240.16 399.61,247.85"/>
        <lane id="-366_2" index="2" disallow="pedestrian" speed="13.89" length="66.18" shape="333.51,243.34 399.24,251.03"/>
    </edge>
    <edge id="-38" from="26" to="29" priority="-1">
        <lane id="-38_0" index="0" allow="pedestrian" speed="13.89" length="91.83" width="2.00" shape="612.40,408.29 575.41,324.24"/>
        <lane id="-38_1" index="1" disallow="pedestrian" speed="13.89" length="91.83" shape="614.78,407.24 577.79,323.20"/>
    </edge>
    <edge id="-381" from="380" to="365" priority="-1">
        <lane id="-381_0" index="0" allow="pedestrian" speed="13.89" length="68.47" width="2.00" shape="331.46,162.90 331.32,231.38"/>
        <lane id="-381_1" index="1" disallow="pedestrian" speed="13.89" length="68.47" shape="328.86,162.90 328.72,231.37"/>
        <lane id="-381_2" index="2" disallow="pedestrian" speed="13.89" length="68.47" shape="325.66,162.89 325.52,231.37"/>
    </edge>
    <edge id="-389" from="388" to="365" priority="-1">
        <lane id="-389_0" index="0" allow="pedestrian" speed="13.89" length="86.67" width="2.00" shape="228.78,214.96 313.35,233.89"/>
        <lane id="-389_1" index="1" disallow="pedestrian" speed="13.89" length="86.67" shape="228.21,217.50 312.78,236.42"/>
        <lane id="-389_2" index="2" disallow="pedestrian" speed="13.89" length="86.67" shape="227.51,220.62 312.08,239.55"/>
    </edge>
    <edge id="-40" from="39" to="29" priority="-1">
        <lane id="-40_0" index="0" allow="pedestrian" speed="13.89" length="111.23" width="2.00" shape="596.33,189.21 580.04,299.24"/>
        <lane id="-40_1" index="1" disallow="pedestrian" speed="13.89" length="111.23" shape="593.76,188.83 577.47,298.86"/>
    </edge>
    <edge id="-401" from="400" to="365" priority="-1">
        <lane id="-401_0" index="0" allow="pedestrian" speed="13.89" length="68.99" width="2.00" shape="275.96,306.36 314.96,249.44"/>
        <lane id="-401_1" index="1" disallow="pedestrian" speed="13.89" length="68.99" shape="278.11,307.83 317.11,250.91"/>
    </edge>
    <edge id="-408" from="407" to="2" priority="-1">
        <lane id="-408_0" index="0" allow="pedestrian" speed="13.89" length="62.94" width="2.00" shape="535.64,589.46 571.19,537.52"/>
        <lane id="-408_1" index="1" disallow="pedestrian" speed="13.89" length="62.94" shape="537.78,590.93 573.33,538.99"/>
    </edge>
    <edge id="-412" from="411" to="2" priority="-1">
        <lane id="-412_0" index="0" allow="pedestrian" speed="13.89" length="120.36" width="2.00" shape="707.97,519.48 588.64,535.20"/>
        <lane id="-412_1" index="1" disallow="pedestrian" speed="13.89" length="120.36" shape="707.63,516.91 588.31,532.63"/>
    </edge>
    <edge id="-421" from="281" to="400" priority="-1">
        <lane id="-421_0" index="0" allow="pedestrian" speed="13.89" length="95.79" width="2.00" shape="228.72,391.02 275.35,307.34"/>
        <lane id="-421_1" index="1" disallow="pedestrian" speed="13.89" length="95.79" shape="230.99,392.28 277.62,308.61"/>
    </edge>
    <edge id="-429" from="428" to="407" priority="-1">
        <lane id="-429_0" index="0" allow="pedestrian" speed="13.89" length="122.45" width="2.00" shape="413.32,651.94 522.71,596.91"/>
        <lane id="-429_1" index="1" disallow="pedestrian" speed="13.89" length="122.45" shape="414.49,654.26 523.88,599.24"/>
        <lane id="-429_2" index="2" disallow="pedestrian" speed="13.89" length="122.45" shape="415.93,657.12 525.32,602.09"/>
    </edge>
    <edge id="-435" from="434" to="407" priority="-1">
        <lane id="-435_0" index="0" allow="pedestrian" speed="13.89" length="71.05" width="2.00" shape="582.56,659.46 532.58,608.96"/>
        <lane id="-435_1" index="1" disallow="pedestrian" speed="13.89" length="71.05" shape="584.41,657.63 534.42,607.13"/>
        <lane id="-435_2" index="2" disallow="pedestrian" speed="13.89" length="71.05" shape="586.68,655.38 536.70,604.88"/>
    </edge>
    <edge id="-5" from="4" to="1" priority="-1">
        <lane id="-5_0" index="0" allow="pedestrian" speed="13.89" length="63.68" width="2.00" shape="480.51,405.81 509.62,462.44"/>
        <lane id="-5_1" index="1" disallow="pedestrian" speed="13.89" length="63.68" shape="478.19,407.00 507.31,463.63"/>
    </edge>
    <edge id="-62" from="61" to="29" priority="-1">
        <lane id="-62_0" index="0" allow="pedestrian" speed="13.89" length="72.76" width="2.00" shape="498.56,267.47 564.52,298.18"/>
        <lane id="-62_1" index="1" disallow="pedestrian" speed="13.89" length="72.76" shape="497.46,269.83 563.42,300.54"/>
        <lane id="-62_2" index="2" disallow="pedestrian" speed="13.89" length="72.76" shape="496.11,272.73 562.07,303.44"/>
    </edge>
    <edge id="-664" from="663" to="266" priority="-1">
        <lane id="-664_0" index="0" allow="pedestrian" speed="13.89" length="110.64" width="2.00" shape="270.53,683.50 372.60,640.81"/>
        <lane id="-664_1" index="1" disallow="pedestrian" speed="13.89" length="110.64" shape="271.53,685.89 373.60,643.20"/>
        <lane id="-664_2" index="2" disallow="pedestrian" speed="13.89" length="110.64" shape="272.77,688.85 374.84,646.16"/>
    </edge>
    <edge id="-670" from="669" to="266" priority="-1">
        <lane id="-670_0" index="0" allow="pedestrian" speed="13.89" length="104.77" width="2.00" shape="472.53,705.82 382.26,652.63"/>
        <lane id="-670_1" index="1" disallow="pedestrian" speed="13.89" length="104.77" shape="473.85,703.58 383.58,650.39"/>
    </edge>
    <edge id="-674" from="669" to="434" priority="-1">
        <lane id="-674_0" index="0" allow="pedestrian" speed="13.89" length="101.87" width="2.00" shape="490.20,699.73 587.27,668.82"/>
        <lane id="-674_1" index="1" disallow="pedestrian" speed="13.89" length="101.87" shape="490.99,702.20 588.06,671.30"/>
        <lane id="-674_2" index="2" disallow="pedestrian" speed="13.89" length="101.87" shape="491.96,705.25 589.03,674.34"/>
    </edge>
    <edge id="-682" from="681" to="434" priority="-1">
        <lane id="-682_0" index="0" allow="pedestrian" speed="13.89" length="97.93" width="2.00" shape="684.29,735.72 605.73,677.26"/>
        <lane id="-682_1" index="1" disallow="pedestrian" speed="13.89" length="97.93" shape="685.84,733.63 607.28,675.17"/>
    </edge>
    <edge id="-690" from="689" to="411" priority="-1">
        <lane id="-690_0" index="0" allow="pedestrian" speed="13.89" length="111.29" width="2.00" shape="677.75,397.82 715.97,502.34"/>
        <lane id="-690_1" index="1" disallow="pedestrian" speed="13.89" length="111.29" shape="675.30,398.71 713.53,503.23"/>
    </edge>
    <edge id="-696" from="695" to="411" priority="-1">
        <lane id="-696_0" index="0" allow="pedestrian" speed="13.89" length="60.99" width="2.00" shape="782.50,488.42 728.20,516.20"/>
        <lane id="-696_1" index="1" disallow="pedestrian" speed="13.89" length="60.99" shape="781.32,486.11 727.01,513.89"/>
        <lane id="-696_2" index="2" disallow="pedestrian" speed="13.89" length="60.99" shape="779.86,483.26 725.56,511.04"/>
    </edge>
    <edge id="-7" from="6" to="1" priority="-1">
        <lane id="-7_0" index="0" allow="pedestrian" speed="13.89" length="81.82" width="2.00" shape="476.23,560.81 498.37,482.04"/>
        <lane id="-7_1" index="1" disallow="pedestrian" speed="13.89" length="81.82" shape="478.73,561.52 500.87,482.75"/>
        <lane id="-7_2" index="2" disallow="pedestrian" speed="13.89" length="81.82" shape="481.81,562.38 503.95,483.61"/>
    </edge>
    <edge id="-800" from="689" to="95" priority="-1">
        <lane id="-800_0" index="0" allow="pedestrian" speed="13.89" length="80.75" width="2.00" shape="666.62,390.82 691.06,313.86"/>
        <lane id="-800_1" index="1" disallow="pedestrian" speed="13.89" length="80.75" shape="669.09,391.61 693.54,314.64"/>
    </edge>
    <edge id="-802" from="801" to="95" priority="-1">
        <lane id="-802_0" index="0" allow="pedestrian" speed="13.89" length="82.02" width="2.00" shape="743.25,221.81 707.21,295.48"/>
        <lane id="-802_1" index="1" disallow="pedestrian" speed="13.89" length="82.02" shape="740.92,220.67 704.88,294.34"/>
    </edge>
    <edge id="-836" from="835" to="95" priority="-1">
        <lane id="-836_0" index="0" allow="pedestrian" speed="13.89" length="119.61" width="2.00" shape="809.86,374.78 706.10,315.28"/>
        <lane id="-836_1" index="1" disallow="pedestrian" speed="13.89" length="119.61" shape="811.15,372.52 707.39,313.03"/>
        <lane id="-836_2" index="2" disallow="pedestrian" speed="13.89" length="119.61" shape="812.75,369.75 708.98,310.25"/>
    </edge>
    <edge id="-947" from="946" to="663" priority="-1">
        <lane id="-947_0" index="0" allow="pedestrian" speed="13.89" length="62.34" width="2.00" shape="284.41,763.07 263.24,704.44"/>
        <lane id="-947_1" index="1" disallow="pedestrian" speed="13.89" length="62.34" shape="286.86,762.18 265.68,703.55"/>
    </edge>
    <edge id="-951" from="950" to="663" priority="-1">
        <lane id="-951_0" index="0" allow="pedestrian" speed="13.89" length="111.31" width="2.00" shape="165.75,764.61 252.12,694.38"/>
        <lane id="-951_1" index="1" disallow="pedestrian" speed="13.89" length="111.31" shape="167.39,766.63 253.76,696.40"/>
        <lane id="-951_2" index="2" disallow="pedestrian" speed="13.89" length="111.31" shape="169.41,769.11 255.78,698.88"/>
    </edge>
    <edge id="-957" from="956" to="663" priority="-1">
        <lane id="-957_0" index="0" allow="pedestrian" speed="13.89" length="115.71" width="2.00" shape="215.88,577.76 263.62,683.17"/>
        <lane id="-957_1" index="1" disallow="pedestrian" speed="13.89" length="115.71" shape="213.51,578.83 261.25,684.24"/>
    </edge>
    <edge id="-96" from="95" to="29" priority="-1">
        <lane id="-96_0" index="0" allow="pedestrian" speed="13.89" length="103.73" width="2.00" shape="688.65,310.78 585.14,317.50"/>
        <lane id="-96_1" index="1" disallow="pedestrian" speed="13.89" length="103.73" shape="688.48,308.18 584.97,314.90"/>
        <lane id="-96_2" index="2" disallow="pedestrian" speed="13.89" length="103.73" shape="688.27,304.99 584.76,311.71"/>
    </edge>
    <edge id="1166" from="681" to="1165" priority="-1">
        <lane id="1166_0" index="0" allow="pedestrian" speed="13.89" length="96.84" width="2.00" shape="707.21,736.01 800.00,763.73"/>
        <lane id="1166_1" index="1" disallow="pedestrian" speed="13.89" length="96.84" shape="706.47,738.50 799.25,766.22"/>
        <lane id="1166_2" index="2" disallow="pedestrian" speed="13.89" length="96.84" shape="705.55,741.57 798.34,769.28"/>
    </edge>
    <edge id="1180" from="681" to="1179" priority="-1">
        <lane id="1180_0" index="0" allow="pedestrian" speed="13.89" length="66.54" width="2.00" shape="697.52,751.38 663.75,808.72"/>
        <lane id="1180_1" index="1" disallow="pedestrian" speed="13.89" length="66.54" shape="695.28,750.06 661.51,807.40"/>
    </edge>
    <edge id="1204" from="681" to="1203" priority="-1">
        <lane id="1204_0" index="0" allow="pedestrian" speed="13.89" length="68.80" width="2.00" shape="694.85,725.09 710.61,658.12"/>
        <lane id="1204_1" index="1" disallow="pedestrian" speed="13.89" length="68.80" shape="697.38,725.68 713.14,658.72"/>
        <lane id="1204_2" index="2" disallow="pedestrian" speed="13.89" length="68.80" shape="700.49,726.42 716.25,659.45"/>
    </edge>
    <edge id="1307" from="695" to="835" priority="-1">
        <lane id="1307_0" index="0" allow="pedestrian" speed="13.89" length="92.33" width="2.00" shape="785.53,464.85 810.33,375.92"/>
        <lane id="1307_1" index="1" disallow="pedestrian" speed="13.89" length="92.33" shape="788.03,465.55 812.83,376.61"/>
        <lane id="1307_2" index="2" disallow="pedestrian" speed="13.89" length="92.33" shape="791.12,466.41 815.91,377.47"/>
    </edge>
    <edge id="1311" from="695" to="1310" priority="-1">
        <lane id="1311_0" index="0" allow="pedestrian" speed="13.89" length="118.04" width="2.00" shape="797.41,486.90 829.55,600.47"/>
        <lane id="1311_1" index="1" disallow="pedestrian" speed="13.89" length="118.04" shape="794.90,487.60 827.05,601.18"/>
    </edge>
    <edge id="1357" from="695" to="1356" priority="-1">
        <lane id="1357_0" index="0" allow="pedestrian" speed="13.89" length="108.76" width="2.00" shape="802.22,472.01 910.97,471.58"/>
        <lane id="1357_1" index="1" disallow="pedestrian" speed="13.89" length="108.76" shape="802.23,474.61 910.98,474.18"/>
    </edge>
    <edge id="1361" from="801" to="1360" priority="-1">
        <lane id="1361_0" index="0" allow="pedestrian" speed="13.89" length="55.78" width="2.00" shape="730.84,213.42 675.09,211.83"/>
        <lane id="1361_1" index="1" disallow="pedestrian" speed="13.89" length="55.78" shape="730.92,210.82 675.16,209.23"/>
        <lane id="1361_2" index="2" disallow="pedestrian" speed="13.89" length="55.78" shape="731.01,207.62 675.25,206.03"/>
    </edge>
    <edge id="1365" from="801" to="1364" priority="-1">
        <lane id="1365_0" index="0" allow="pedestrian" speed="13.89" length="79.70" width="2.00" shape="749.80,197.50 809.21,144.38"/>
        <lane id="1365_1" index="1" disallow="pedestrian" speed="13.89" length="79.70" shape="751.53,199.44 810.94,146.32"/>
    </edge>
    <edge id="1368" from="363" to="956" priority="-1">
        <lane id="1368_0" index="0" allow="pedestrian" speed="13.89" length="74.42" width="2.00" shape="259.66,511.59 217.11,572.64"/>
        <lane id="1368_1" index="1" disallow="pedestrian" speed="13.89" length="74.42" shape="257.53,510.11 214.97,571.15"/>
        <lane id="1368_2" index="2" disallow="pedestrian" speed="13.89" length="74.42" shape="254.91,508.28 212.35,569.32"/>
    </edge>
    <edge id="1481" from="956" to="1480" priority="-1">
        <lane id="1481_0" index="0" allow="pedestrian" speed="13.89" length="107.18" width="2.00" shape="204.30,579.25 97.13,578.30"/>
        <lane id="1481_1" index="1" disallow="pedestrian" speed="13.89" length="107.18" shape="204.32,576.65 97.15,575.70"/>
        <lane id="1481_2" index="2" disallow="pedestrian" speed="13.89" length="107.18" shape="204.35,573.45 97.18,572.50"/>
    </edge>
    <edge id="1485" from="669" to="1484" priority="-1">
        <lane id="1485_0" index="0" allow="pedestrian" speed="13.89" length="98.62" width="2.00" shape="493.52,722.50 516.46,818.42"/>
        <lane id="1485_1" index="1" disallow="pedestrian" speed="13.89" length="98.62" shape="491.00,723.11 513.94,819.03"/>
    </edge>
    <edge id="1495" from="669" to="1494" priority="-1">
        <lane id="1495_0" index="0" allow="pedestrian" speed="13.89" length="102.05" width="2.00" shape="478.61,723.93 398.07,786.59"/>
        <lane id="1495_1" index="1" disallow="pedestrian" speed="13.89" length="102.05" shape="477.02,721.88 396.48,784.54"/>
        <lane id="1495_2" index="2" disallow="pedestrian" speed="13.89" length="102.05" shape="475.05,719.35 394.51,782.02"/>
    </edge>
    <edge id="1599" from="1165" to="1598" priority="-1">
        <lane id="1599_0" index="0" allow="pedestrian" speed="13.89" length="123.67" width="2.00" shape="811.99,785.80 777.24,904.49"/>
        <lane id="1599_1" index="1" disallow="pedestrian" speed="13.89" length="123.67" shape="809.50,785.07 774.74,903.76"/>
        <lane id="1599_2" index="2" disallow="pedestrian" speed="13.89" length="123.67" shape="806.43,784.17 771.67,902.86"/>
    </edge>
    <edge id="1607" from="1165" to="1606" priority="-1">
        <lane id="1607_0" index="0" allow="pedestrian" speed="13.89" length="73.40" width="2.00" shape="815.95,764.31 879.73,728.00"/>
        <lane id="1607_1" index="1" disallow="pedestrian" speed="13.89" length="73.40" shape="817.23,766.57 881.02,730.26"/>
    </edge>
    <edge id="1669" from="1165" to="1668" priority="-1">
        <lane id="1669_0" index="0" allow="pedestrian" speed="13.89" length="71.24" width="2.00" shape="821.51,778.21 879.96,818.93"/>
        <lane id="1669_1" index="1" disallow="pedestrian" speed="13.89" length="71.24" shape="820.02,780.35 878.47,821.07"/>
    </edge>
    <edge id="1671" from="1179" to="1670" priority="-1">
        <lane id="1671_0" index="0" allow="pedestrian" speed="13.89" length="115.39" width="2.00" shape="646.77,823.83 531.88,834.52"/>
        <lane id="1671_1" index="1" disallow="pedestrian" speed="13.89" length="115.39" shape="646.52,821.24 531.63,831.93"/>
        <lane id="1671_2" index="2" disallow="pedestrian" speed="13.89" length="115.39" shape="646.23,818.05 531.34,828.74"/>
    </edge>
    <edge id="1677" from="1179" to="1676" priority="-1">
        <lane id="1677_0" index="0" allow="pedestrian" speed="13.89" length="54.55" width="2.00" shape="661.25,827.64 656.87,882.02"/>
        <lane id="1677_1" index="1" disallow="pedestrian" speed="13.89" length="54.55" shape="658.66,827.44 654.28,881.81"/>
        <lane id="1677_2" index="2" disallow="pedestrian" speed="13.89" length="54.55" shape="655.47,827.18 651.09,881.55"/>
    </edge>
    <edge id="1885" from="1360" to="39" priority="-1">
        <lane id="1885_0" index="0" allow="pedestrian" speed="13.89" length="54.82" width="2.00" shape="651.78,204.56 599.83,187.07"/>
        <lane id="1885_1" index="1" disallow="pedestrian" speed="13.89" length="54.82" shape="652.61,202.09 600.66,184.61"/>
    </edge>
    <edge id="1941" from="1360" to="1940" priority="-1">
        <lane id="1941_0" index="0" allow="pedestrian" speed="13.89" length="60.56" width="2.00" shape="658.57,191.20 654.77,130.76"/>
        <lane id="1941_1" index="1" disallow="pedestrian" speed="13.89" length="60.56" shape="661.17,191.03 657.37,130.59"/>
    </edge>
    <edge id="2053" from="1480" to="2052" priority="-1">
        <lane id="2053_0" index="0" allow="pedestrian" speed="13.89" length="82.39" width="2.00" shape="82.35,578.18 -0.04,577.72"/>
        <lane id="2053_1" index="1" disallow="pedestrian" speed="13.89" length="82.39" shape="82.36,575.58 -0.03,575.12"/>
        <lane id="2053_2" index="2" disallow="pedestrian" speed="13.89" length="82.39" shape="82.38,572.38 -0.01,571.92"/>
    </edge>
    <edge id="2055" from="1480" to="2054" priority="-1">
        <lane id="2055_0" index="0" allow="pedestrian" speed="13.89" length="66.05" width="2.00" shape="94.67,581.47 111.57,645.32"/>
        <lane id="2055_1" index="1" disallow="pedestrian" speed="13.89" length="66.05" shape="92.15,582.13 109.06,645.98"/>
    </edge>
    <edge id="2059" from="1480" to="2058" priority="-1">
        <lane id="2059_0" index="0" allow="pedestrian" speed="13.89" length="90.19" width="2.00" shape="86.29,560.79 113.75,474.88"/>
        <lane id="2059_1" index="1" disallow="pedestrian" speed="13.89" length="90.19" shape="88.77,561.59 116.23,475.67"/>
    </edge>
    <edge id="2061" from="1494" to="946" priority="-1">
        <lane id="2061_0" index="0" allow="pedestrian" speed="13.89" length="88.63" width="2.00" shape="384.18,784.08 296.73,769.72"/>
        <lane id="2061_1" index="1" disallow="pedestrian" speed="13.89" length="88.63" shape="384.61,781.51 297.15,767.15"/>
    </edge>
    <edge id="211" from="6" to="210" priority="-1">
        <lane id="211_0" index="0" allow="pedestrian" speed="13.89" length="92.01" width="2.00" shape="466.65,576.20 382.11,539.88"/>
        <lane id="211_1" index="1" disallow="pedestrian" speed="13.89" length="92.01" shape="467.68,573.81 383.14,537.49"/>
        <lane id="211_2" index="2" disallow="pedestrian" speed="13.89" length="92.01" shape="468.94,570.87 384.40,534.55"/>
    </edge>
    <edge id="2168" from="1676" to="1598" priority="-1">
        <lane id="2168_0" index="0" allow="pedestrian" speed="13.89" length="102.20" width="2.00" shape="659.20,885.02 759.93,902.27"/>
        <lane id="2168_1" index="1" disallow="pedestrian" speed="13.89" length="102.20" shape="658.76,887.58 759.49,904.83"/>
    </edge>
    <edge id="2170" from="1203" to="1310" priority="-1">
        <lane id="2170_0" index="0" allow="pedestrian" speed="13.89" length="109.62" width="2.00" shape="717.74,649.50 817.84,604.82"/>
        <lane id="2170_1" index="1" disallow="pedestrian" speed="13.89" length="109.62" shape="718.80,651.88 818.90,607.19"/>
        <lane id="2170_2" index="2" disallow="pedestrian" speed="13.89" length="109.62" shape="720.10,654.80 820.20,610.11"/>
    </edge>
    <edge id="221" from="31" to="220" priority="-1">
        <lane id="221_0" index="0" allow="pedestrian" speed="13.89" length="52.30" width="2.00" shape="339.54,373.20 333.43,425.13"/>
        <lane id="221_1" index="1" disallow="pedestrian" speed="13.89" length="52.30" shape="336.96,372.89 330.84,424.83"/>
        <lane id="221_2" index="2" disallow="pedestrian" speed="13.89" length="52.30" shape="333.78,372.52 327.67,424.45"/>
    </edge>
    <edge id="2304" from="61" to="2303" priority="-1">
        <lane id="2304_0" index="0" allow="pedestrian" speed="13.89" length="98.36" width="2.00" shape="486.30,259.59 522.15,168.01"/>
        <lane id="2304_1" index="1" disallow="pedestrian" speed="13.89" length="98.36" shape="488.72,260.54 524.58,168.95"/>
        <lane id="2304_2" index="2" disallow="pedestrian" speed="13.89" length="98.36" shape="491.70,261.71 527.56,170.12"/>
    </edge>
    <edge id="2305" from="1940" to="2303" priority="-1">
        <lane id="2305_0" index="0" allow="pedestrian" speed="13.89" length="125.51" width="2.00" shape="651.43,128.57 533.54,171.66"/>
        <lane id="2305_1" index="1" disallow="pedestrian" speed="13.89" length="125.51" shape="650.53,126.13 532.65,169.22"/>
    </edge>
    <edge id="2313" from="1940" to="2312" priority="-1">
        <lane id="2313_0" index="0" allow="pedestrian" speed="13.89" length="108.34" width="2.00" shape="649.91,108.58 641.06,0.60"/>
        <lane id="2313_1" index="1" disallow="pedestrian" speed="13.89" length="108.34" shape="652.50,108.37 643.66,0.39"/>
        <lane id="2313_2" index="2" disallow="pedestrian" speed="13.89" length="108.34" shape="655.69,108.10 646.85,0.13"/>
    </edge>
    <edge id="2343" from="1940" to="2342" priority="-1">
        <lane id="2343_0" index="0" allow="pedestrian" speed="13.89" length="106.39" width="2.00" shape="664.87,109.44 757.65,57.38"/>
        <lane id="2343_1" index="1" disallow="pedestrian" speed="13.89" length="106.39" shape="666.14,111.70 758.92,59.65"/>
        <lane id="2343_2" index="2" disallow="pedestrian" speed="13.89" length="106.39" shape="667.71,114.49 760.49,62.44"/>
    </edge>
    <edge id="2344" from="1364" to="2342" priority="-1">
        <lane id="2344_0" index="0" allow="pedestrian" speed="13.89" length="81.76" width="2.00" shape="810.90,139.08 766.22,70.61"/>
        <lane id="2344_1" index="1" disallow="pedestrian" speed="13.89" length="81.76" shape="813.08,137.66 768.39,69.19"/>
        <lane id="2344_2" index="2" disallow="pedestrian" speed="13.89" length="81.76" shape="815.76,135.91 771.07,67.44"/>
    </edge>
    <edge id="2354" from="1364" to="2353" priority="-1">
        <lane id="2354_0" index="0" allow="pedestrian" speed="13.89" length="117.46" width="2.00" shape="830.42,146.56 900.28,240.99"/>
        <lane id="2354_1" index="1" disallow="pedestrian" speed="13.89" length="117.46" shape="828.33,148.11 898.19,242.54"/>
    </edge>
    <edge id="2368" from="1364" to="2367" priority="-1">
        <lane id="2368_0" index="0" allow="pedestrian" speed="13.89" length="111.72" width="2.00" shape="828.62,133.50 936.59,104.79"/>
        <lane id="2368_1" index="1" disallow="pedestrian" speed="13.89" length="111.72" shape="829.29,136.01 937.26,107.30"/>
    </edge>
    <edge id="237" from="31" to="236" priority="-1">
        <lane id="237_0" index="0" allow="pedestrian" speed="13.89" length="110.96" width="2.00" shape="335.73,350.61 400.09,260.22"/>
        <lane id="237_1" index="1" disallow="pedestrian" speed="13.89" length="110.96" shape="337.85,352.12 402.21,261.73"/>
    </edge>
    <edge id="239" from="210" to="220" priority="-1">
        <lane id="239_0" index="0" allow="pedestrian" speed="13.89" length="84.19" width="2.00" shape="361.05,524.30 324.53,448.44"/>
        <lane id="239_1" index="1" disallow="pedestrian" speed="13.89" length="84.19" shape="363.39,523.17 326.87,447.31"/>
        <lane id="239_2" index="2" disallow="pedestrian" speed="13.89" length="84.19" shape="366.27,521.78 329.76,445.92"/>
    </edge>
    <edge id="241" from="210" to="240" priority="-1">
        <lane id="241_0" index="0" allow="pedestrian" speed="13.89" length="65.82" width="2.00" shape="363.96,539.50 307.85,573.90"/>
        <lane id="241_1" index="1" disallow="pedestrian" speed="13.89" length="65.82" shape="362.60,537.29 306.49,571.68"/>
        <lane id="241_2" index="2" disallow="pedestrian" speed="13.89" length="65.82" shape="360.93,534.56 304.82,568.95"/>
    </edge>
    <edge id="267" from="210" to="266" priority="-1">
        <lane id="267_0" index="0" allow="pedestrian" speed="13.89" length="95.06" width="2.00" shape="379.03,542.08 386.05,636.88"/>
        <lane id="267_1" index="1" disallow="pedestrian" speed="13.89" length="95.06" shape="376.44,542.27 383.46,637.07"/>
        <lane id="267_2" index="2" disallow="pedestrian" speed="13.89" length="95.06" shape="373.25,542.51 380.27,637.31"/>
    </edge>
    <edge id="27" from="1" to="26" priority="-1">
        <lane id="27_0" index="0" allow="pedestrian" speed="13.89" length="103.37" width="2.00" shape="519.83,460.44 611.13,411.95"/>
        <lane id="27_1" index="1" disallow="pedestrian" speed="13.89" length="103.37" shape="521.05,462.73 612.35,414.25"/>
    </edge>
    <edge id="272" from="61" to="236" priority="-1">
        <lane id="272_0" index="0" allow="pedestrian" speed="13.89" length="67.37" width="2.00" shape="479.97,273.64 414.18,259.14"/>
        <lane id="272_1" index="1" disallow="pedestrian" speed="13.89" length="67.37" shape="480.53,271.10 414.74,256.60"/>
    </edge>
    <edge id="282" from="220" to="281" priority="-1">
        <lane id="282_0" index="0" allow="pedestrian" speed="13.89" length="75.11" width="2.00" shape="308.14,434.81 236.75,411.50"/>
        <lane id="282_1" index="1" disallow="pedestrian" speed="13.89" length="75.11" shape="308.95,432.34 237.55,409.03"/>
        <lane id="282_2" index="2" disallow="pedestrian" speed="13.89" length="75.11" shape="309.94,429.29 238.55,405.98"/>
    </edge>
    <edge id="3" from="1" to="2" priority="-1">
        <lane id="3_0" index="0" allow="pedestrian" speed="13.89" length="73.51" width="2.00" shape="524.83,474.57 580.40,522.69"/>
        <lane id="3_1" index="1" disallow="pedestrian" speed="13.89" length="73.51" shape="523.13,476.53 578.70,524.65"/>
        <lane id="3_2" index="2" disallow="pedestrian" speed="13.89" length="73.51" shape="521.03,478.95 576.61,527.07"/>
    </edge>
    <edge id="30" from="4" to="29" priority="-1">
        <lane id="30_0" index="0" allow="pedestrian" speed="13.89" length="115.77" width="2.00" shape="469.40,384.46 560.07,312.48"/>
        <lane id="30_1" index="1" disallow="pedestrian" speed="13.89" length="115.77" shape="471.02,386.50 561.68,314.51"/>
        <lane id="30_2" index="2" disallow="pedestrian" speed="13.89" length="115.77" shape="473.01,389.00 563.67,317.02"/>
    </edge>
    <edge id="32" from="4" to="31" priority="-1">
        <lane id="32_0" index="0" allow="pedestrian" speed="13.89" length="113.98" width="2.00" shape="453.75,397.55 342.94,370.82"/>
        <lane id="32_1" index="1" disallow="pedestrian" speed="13.89" length="113.98" shape="454.36,395.02 343.55,368.30"/>
        <lane id="32_2" index="2" disallow="pedestrian" speed="13.89" length="113.98" shape="455.11,391.91 344.30,365.18"/>
    </edge>
    <edge id="34" from="4" to="33" priority="-1">
        <lane id="34_0" index="0" allow="pedestrian" speed="13.89" length="81.78" width="2.00" shape="466.41,410.83 418.57,477.16"/>
        <lane id="34_1" index="1" disallow="pedestrian" speed="13.89" length="81.78" shape="464.30,409.31 416.46,475.64"/>
        <lane id="34_2" index="2" disallow="pedestrian" speed="13.89" length="81.78" shape="461.70,407.44 413.87,473.77"/>
    </edge>
    <edge id="364" from="220" to="363" priority="-1">
        <lane id="364_0" index="0" allow="pedestrian" speed="13.89" length="81.24" width="2.00" shape="319.71,448.79 263.27,507.23"/>
        <lane id="364_1" index="1" disallow="pedestrian" speed="13.89" length="81.24" shape="317.84,446.99 261.40,505.42"/>
        <lane id="364_2" index="2" disallow="pedestrian" speed="13.89" length="81.24" shape="315.54,444.76 259.10,503.20"/>
    </edge>
    <edge id="366" from="236" to="365" priority="-1">
        <lane id="366_0" index="0" allow="pedestrian" speed="13.89" length="66.18" width="2.00" shape="398.57,256.79 332.84,249.10"/>
        <lane id="366_1" index="1" disallow="pedestrian" speed="13.89" length="66.18" shape="398.87,254.21 333.14,246.52"/>
    </edge>
    <edge id="38" from="29" to="26" priority="-1">
        <lane id="38_0" index="0" allow="pedestrian" speed="13.89" length="91.83" width="2.00" shape="583.10,320.86 620.09,404.91"/>
        <lane id="38_1" index="1" disallow="pedestrian" speed="13.89" length="91.83" shape="580.72,321.91 617.71,405.95"/>
    </edge>
    <edge id="381" from="365" to="380" priority="-1">
        <lane id="381_0" index="0" allow="pedestrian" speed="13.89" length="68.47" width="2.00" shape="316.52,231.35 316.66,162.88"/>
        <lane id="381_1" index="1" disallow="pedestrian" speed="13.89" length="68.47" shape="319.12,231.35 319.26,162.88"/>
        <lane id="381_2" index="2" disallow="pedestrian" speed="13.89" length="68.47" shape="322.32,231.36 322.46,162.89"/>
    </edge>
    <edge id="389" from="365" to="388" priority="-1">
        <lane id="389_0" index="0" allow="pedestrian" speed="13.89" length="86.67" width="2.00" shape="310.82,245.21 226.24,226.28"/>
        <lane id="389_1" index="1" disallow="pedestrian" speed="13.89" length="86.67" shape="311.39,242.67 226.81,223.74"/>
    </edge>
    <edge id="40" from="29" to="39" priority="-1">
        <lane id="40_0" index="0" allow="pedestrian" speed="13.89" length="111.23" width="2.00" shape="571.73,298.01 588.02,187.98"/>
        <lane id="40_1" index="1" disallow="pedestrian" speed="13.89" length="111.23" shape="574.30,298.39 590.59,188.36"/>
    </edge>
    <edge id="401" from="365" to="400" priority="-1">
        <lane id="401_0" index="0" allow="pedestrian" speed="13.89" length="68.99" width="2.00" shape="324.53,256.00 285.53,312.91"/>
        <lane id="401_1" index="1" disallow="pedestrian" speed="13.89" length="68.99" shape="322.39,254.53 283.39,311.44"/>
        <lane id="401_2" index="2" disallow="pedestrian" speed="13.89" length="68.99" shape="319.75,252.72 280.75,309.63"/>
    </edge>
    <edge id="408" from="2" to="407" priority="-1">
        <lane id="408_0" index="0" allow="pedestrian" speed="13.89" length="62.94" width="2.00" shape="578.12,542.27 542.57,594.21"/>
        <lane id="408_1" index="1" disallow="pedestrian" speed="13.89" length="62.94" shape="575.97,540.80 540.42,592.74"/>
    </edge>
    <edge id="412" from="2" to="411" priority="-1">
        <lane id="412_0" index="0" allow="pedestrian" speed="13.89" length="120.36" width="2.00" shape="587.55,526.88 706.88,511.15"/>
        <lane id="412_1" index="1" disallow="pedestrian" speed="13.89" length="120.36" shape="587.89,529.45 707.22,513.73"/>
    </edge>
    <edge id="421" from="400" to="281" priority="-1">
        <lane id="421_0" index="0" allow="pedestrian" speed="13.89" length="95.79" width="2.00" shape="285.49,312.99 238.86,396.66"/>
        <lane id="421_1" index="1" disallow="pedestrian" speed="13.89" length="95.79" shape="283.21,311.73 236.58,395.40"/>
        <lane id="421_2" index="2" disallow="pedestrian" speed="13.89" length="95.79" shape="280.42,310.17 233.79,393.84"/>
    </edge>
    <edge id="429" from="407" to="428" priority="-1">
        <lane id="429_0" index="0" allow="pedestrian" speed="13.89" length="122.45" width="2.00" shape="527.93,607.28 418.54,662.30"/>
        <lane id="429_1" index="1" disallow="pedestrian" speed="13.89" length="122.45" shape="526.76,604.95 417.37,659.98"/>
    </edge>
    <edge id="435" from="407" to="434" priority="-1">
        <lane id="435_0" index="0" allow="pedestrian" speed="13.89" length="71.05" width="2.00" shape="540.82,600.80 590.80,651.30"/>
        <lane id="435_1" index="1" disallow="pedestrian" speed="13.89" length="71.05" shape="538.97,602.63 588.96,653.13"/>
    </edge>
    <edge id="5" from="1" to="4" priority="-1">
        <lane id="5_0" index="0" allow="pedestrian" speed="13.89" length="63.68" width="2.00" shape="499.30,467.75 470.19,411.11"/>
        <lane id="5_1" index="1" disallow="pedestrian" speed="13.89" length="63.68" shape="501.62,466.56 472.50,409.92"/>
        <lane id="5_2" index="2" disallow="pedestrian" speed="13.89" length="63.68" shape="504.46,465.10 475.35,408.46"/>
    </edge>
    <edge id="62" from="29" to="61" priority="-1">
        <lane id="62_0" index="0" allow="pedestrian" speed="13.89" length="72.76" width="2.00" shape="559.62,308.70 493.67,277.99"/>
        <lane id="62_1" index="1" disallow="pedestrian" speed="13.89" length="72.76" shape="560.72,306.34 494.76,275.63"/>
    </edge>
    <edge id="664" from="266" to="663" priority="-1">
        <lane id="664_0" index="0" allow="pedestrian" speed="13.89" length="110.64" width="2.00" shape="377.08,651.51 275.01,694.20"/>
        <lane id="664_1" index="1" disallow="pedestrian" speed="13.89" length="110.64" shape="376.07,649.11 274.00,691.80"/>
    </edge>
    <edge id="670" from="266" to="669" priority="-1">
        <lane id="670_0" index="0" allow="pedestrian" speed="13.89" length="104.77" width="2.00" shape="388.15,642.64 478.42,695.83"/>
        <lane id="670_1" index="1" disallow="pedestrian" speed="13.89" length="104.77" shape="386.83,644.88 477.10,698.07"/>
        <lane id="670_2" index="2" disallow="pedestrian" speed="13.89" length="104.77" shape="385.20,647.63 475.47,700.82"/>
    </edge>
    <edge id="674" from="434" to="669" priority="-1">
        <lane id="674_0" index="0" allow="pedestrian" speed="13.89" length="101.87" width="2.00" shape="590.79,679.87 493.72,710.78"/>
        <lane id="674_1" index="1" disallow="pedestrian" speed="13.89" length="101.87" shape="590.00,677.39 492.93,708.30"/>
    </edge>
    <edge id="682" from="434" to="681" priority="-1">
        <lane id="682_0" index="0" allow="pedestrian" speed="13.89" length="97.93" width="2.00" shape="612.65,667.95 691.21,726.41"/>
        <lane id="682_1" index="1" disallow="pedestrian" speed="13.89" length="97.93" shape="611.10,670.04 689.66,728.50"/>
        <lane id="682_2" index="2" disallow="pedestrian" speed="13.89" length="97.93" shape="609.19,672.60 687.75,731.07"/>
    </edge>
    <edge id="690" from="411" to="689" priority="-1">
        <lane id="690_0" index="0" allow="pedestrian" speed="13.89" length="111.29" width="2.00" shape="708.08,505.23 669.86,400.70"/>
        <lane id="690_1" index="1" disallow="pedestrian" speed="13.89" length="111.29" shape="710.52,504.33 672.30,399.81"/>
    </edge>
    <edge id="696" from="411" to="695" priority="-1">
        <lane id="696_0" index="0" allow="pedestrian" speed="13.89" length="60.99" width="2.00" shape="721.46,503.02 775.76,475.25"/>
        <lane id="696_1" index="1" disallow="pedestrian" speed="13.89" length="60.99" shape="722.64,505.34 776.94,477.56"/>
        <lane id="696_2" index="2" disallow="pedestrian" speed="13.89" length="60.99" shape="724.10,508.19 778.40,480.41"/>
    </edge>
    <edge id="7" from="1" to="6" priority="-1">
        <lane id="7_0" index="0" allow="pedestrian" speed="13.89" length="81.82" width="2.00" shape="509.54,485.18 487.40,563.95"/>
        <lane id="7_1" index="1" disallow="pedestrian" speed="13.89" length="81.82" shape="507.04,484.48 484.90,563.25"/>
    </edge>
    <edge id="800" from="95" to="689" priority="-1">
        <lane id="800_0" index="0" allow="pedestrian" speed="13.89" length="80.75" width="2.00" shape="702.11,317.37 677.67,394.33"/>
        <lane id="800_1" index="1" disallow="pedestrian" speed="13.89" length="80.75" shape="699.64,316.58 675.19,393.55"/>
        <lane id="800_2" index="2" disallow="pedestrian" speed="13.89" length="80.75" shape="696.59,315.61 672.14,392.58"/>
    </edge>
    <edge id="802" from="95" to="801" priority="-1">
        <lane id="802_0" index="0" allow="pedestrian" speed="13.89" length="82.02" width="2.00" shape="696.79,290.39 732.83,216.71"/>
        <lane id="802_1" index="1" disallow="pedestrian" speed="13.89" length="82.02" shape="699.13,291.53 735.17,217.85"/>
        <lane id="802_2" index="2" disallow="pedestrian" speed="13.89" length="82.02" shape="702.00,292.94 738.04,219.26"/>
    </edge>
    <edge id="836" from="95" to="835" priority="-1">
        <lane id="836_0" index="0" allow="pedestrian" speed="13.89" length="119.61" width="2.00" shape="713.46,302.44 817.22,361.94"/>
        <lane id="836_1" index="1" disallow="pedestrian" speed="13.89" length="119.61" shape="712.17,304.70 815.93,364.20"/>
        <lane id="836_2" index="2" disallow="pedestrian" speed="13.89" length="119.61" shape="710.57,307.48 814.34,366.97"/>
    </edge>
    <edge id="947" from="663" to="946" priority="-1">
        <lane id="947_0" index="0" allow="pedestrian" speed="13.89" length="62.34" width="2.00" shape="274.15,700.50 295.32,759.13"/>
        <lane id="947_1" index="1" disallow="pedestrian" speed="13.89" length="62.34" shape="271.70,701.38 292.88,760.01"/>
        <lane id="947_2" index="2" disallow="pedestrian" speed="13.89" length="62.34" shape="268.69,702.47 289.87,761.10"/>
    </edge>
    <edge id="951" from="663" to="950" priority="-1">
        <lane id="951_0" index="0" allow="pedestrian" speed="13.89" length="111.31" width="2.00" shape="259.43,703.38 173.07,773.61"/>
        <lane id="951_1" index="1" disallow="pedestrian" speed="13.89" length="111.31" shape="257.79,701.36 171.43,771.59"/>
    </edge>
    <edge id="957" from="663" to="956" priority="-1">
        <lane id="957_0" index="0" allow="pedestrian" speed="13.89" length="115.71" width="2.00" shape="255.96,686.63 208.23,581.23"/>
        <lane id="957_1" index="1" disallow="pedestrian" speed="13.89" length="115.71" shape="258.33,685.56 210.60,580.15"/>
    </edge>
    <edge id="96" from="29" to="95" priority="-1">
        <lane id="96_0" index="0" allow="pedestrian" speed="13.89" length="103.73" width="2.00" shape="584.39,305.92 687.90,299.20"/>
        <lane id="96_1" index="1" disallow="pedestrian" speed="13.89" length="103.73" shape="584.55,308.52 688.07,301.80"/>
    </edge>

    <tlLogic id="1" type="static" programID="0" offset="0">
        <phase duration="28" state="GGGgrrrgGGgrrrrrGrr"/>
        <phase duration="5"  state="GGGgrrrgGGgrrrrrrrr"/>
        <phase duration="3"  state="yyyyrrryyyyrrrrrrrr"/>
        <phase duration="27" state="rrrrgGgrrrrGGGgGrrr"/>
        <phase duration="5"  state="rrrrgGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="rrrryygrrrryyygrrrr"/>
        <phase duration="6"  state="rrrrrrGrrrrrrrGrrrr"/>
        <phase duration="3"  state="rrrrrryrrrrrrryrrrr"/>
        <phase duration="5"  state="rrrrrrrrrrrrrrrGGGG"/>
        <phase duration="5"  state="rrrrrrrrrrrrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="1165" type="static" programID="0" offset="0">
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
    <tlLogic id="1360" type="static" programID="0" offset="0">
        <phase duration="33" state="GgrrgGGrGr"/>
        <phase duration="5"  state="GgrrgGGrrr"/>
        <phase duration="3"  state="Ggrryyyrrr"/>
        <phase duration="6"  state="GGrrrrrrrr"/>
        <phase duration="3"  state="yyrrrrrrrr"/>
        <phase duration="32" state="rrggrrrGrG"/>
        <phase duration="5"  state="rrggrrrrrr"/>
        <phase duration="3"  state="rryyrrrrrr"/>
    </tlLogic>
    <tlLogic id="1364" type="static" programID="0" offset="0">
        <phase duration="33" state="gGGgrrrrgGgrrrrGrG"/>
        <phase duration="5"  state="gGGgrrrrgGgrrrrrrr"/>
        <phase duration="3"  state="yyygrrrryygrrrrrrr"/>
        <phase duration="6"  state="rrrGrrrrrrGrrrrrrr"/>
        <phase duration="3"  state="rrryrrrrrryrrrrrrr"/>
        <phase duration="32" state="rrrrgGGgrrrgGgGrGr"/>
        <phase duration="5"  state="rrrrgGGgrrrgGgrrrr"/>
        <phase duration="3"  state="rrrryyyyrrryyyrrrr"/>
    </tlLogic>
    <tlLogic id="1480" type="static" programID="0" offset="0">
        <phase duration="33" state="rrrgGGgrrrgGgGrGr"/>
        <phase duration="5"  state="rrrgGGgrrrgGgrrrr"/>
        <phase duration="3"  state="rrryyygrrryygrrrr"/>
        <phase duration="6"  state="rrrrrrGrrrrrGrrrr"/>
        <phase duration="3"  state="rrrrrryrrrrryrrrr"/>
        <phase duration="32" state="gGgrrrrgGgrrrrGrG"/>
        <phase duration="5"  state="gGgrrrrgGgrrrrrrr"/>
        <phase duration="3"  state="yyyrrrryyyrrrrrrr"/>
    </tlLogic>
    <tlLogic id="1940" type="static" programID="0" offset="0">
        <phase duration="33" state="rrrrgGgrrrgGGgGrGr"/>
        <phase duration="5"  state="rrrrgGgrrrgGGgrrrr"/>
        <phase duration="3"  state="rrrryygrrryyygrrrr"/>
        <phase duration="6"  state="rrrrrrGrrrrrrGrrrr"/>
        <phase duration="3"  state="rrrrrryrrrrrryrrrr"/>
        <phase duration="32" state="gGGgrrrgGgrrrrrGrG"/>
        <phase duration="5"  state="gGGgrrrgGgrrrrrrrr"/>
        <phase duration="3"  state="yyyyrrryyyrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="210" type="static" programID="0" offset="0">
        <phase duration="13" state="rrrgGGGrrrrrrrGrrr"/>
        <phase duration="5"  state="rrrgGGGrrrrrrrrrrr"/>
        <phase duration="3"  state="rrryyyyrrrrrrrrrrr"/>
        <phase duration="15" state="gGgrrrrrrrrrrrrGrG"/>
        <phase duration="5"  state="gGgrrrrrrrrrrrrrrr"/>
        <phase duration="3"  state="yyyrrrrrrrrrrrrrrr"/>
        <phase duration="15" state="rrrrrrrGGGgrrrrrrG"/>
        <phase duration="5"  state="rrrrrrrGGGgrrrrrrr"/>
        <phase duration="3"  state="rrrrrrryyyyrrrrrrr"/>
        <phase duration="15" state="rrrrrrrrrrrgGgGrGr"/>
        <phase duration="5"  state="rrrrrrrrrrrgGgrrrr"/>
        <phase duration="3"  state="rrrrrrrrrrryyyrrrr"/>
    </tlLogic>
    <tlLogic id="220" type="static" programID="0" offset="0">
        <phase duration="13" state="gGGrrrrrrrrrrrrrrG"/>
        <phase duration="5"  state="gGGrrrrrrrrrrrrrrr"/>
        <phase duration="3"  state="yyyrrrrrrrrrrrrrrr"/>
        <phase duration="15" state="rrrrrrrrrrrgGgGrGr"/>
        <phase duration="5"  state="rrrrrrrrrrrgGgrrrr"/>
        <phase duration="3"  state="rrrrrrrrrrryyyrrrr"/>
        <phase duration="15" state="rrrGGGGgrrrrrrrrGr"/>
        <phase duration="5"  state="rrrGGGGgrrrrrrrrrr"/>
        <phase duration="3"  state="rrryyyyyrrrrrrrrrr"/>
        <phase duration="15" state="rrrrrrrrgGgrrrrGrG"/>
        <phase duration="5"  state="rrrrrrrrgGgrrrrrrr"/>
        <phase duration="3"  state="rrrrrrrryyyrrrrrrr"/>
    </tlLogic>
    <tlLogic id="266" type="static" programID="0" offset="0">
        <phase duration="22" state="rrgggrrGrG"/>
        <phase duration="5"  state="rrgggrrrrr"/>
        <phase duration="3"  state="rryyyrrrrr"/>
        <phase duration="22" state="rrrrrggGGr"/>
        <phase duration="5"  state="rrrrrggrrr"/>
        <phase duration="3"  state="rrrrryyrrr"/>
        <phase duration="22" state="ggrrrrrrGG"/>
        <phase duration="5"  state="ggrrrrrrrr"/>
        <phase duration="3"  state="yyrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="29" type="static" programID="0" offset="0">
        <phase duration="15" state="rrrrGGGgrrrrgGggrrrrrrGrr"/>
        <phase duration="5"  state="rrrrGGGgrrrrgGggrrrrrrrrr"/>
        <phase duration="3"  state="rrrryyygrrrryyggrrrrrrrrr"/>
        <phase duration="6"  state="rrrrrrrGrrrrrrGGrrrrrrrrr"/>
        <phase duration="3"  state="rrrrrrryrrrrrryyrrrrrrrrr"/>
        <phase duration="16" state="GGGgrrrrgGggrrrrrrrrrGrrr"/>
        <phase duration="5"  state="GGGgrrrrgGggrrrrrrrrrrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrrrrrrrrrrr"/>
        <phase duration="16" state="rrrrrrrrrrrrrrrrgGGgGrrGr"/>
        <phase duration="5"  state="rrrrrrrrrrrrrrrrgGGgrrrrr"/>
        <phase duration="3"  state="rrrrrrrrrrrrrrrryyyyrrrrr"/>
        <phase duration="5"  state="rrrrrrrrrrrrrrrrrrrrGGGGG"/>
        <phase duration="5"  state="rrrrrrrrrrrrrrrrrrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="365" type="static" programID="0" offset="0">
        <phase duration="37" state="gGgrrrrgGGgrrrrrGrG"/>
        <phase duration="5"  state="gGgrrrrgGGgrrrrrrrr"/>
        <phase duration="3"  state="yyyrrrryyyyrrrrrrrr"/>
        <phase duration="37" state="rrrgGGgrrrrgGGgGrGr"/>
        <phase duration="5"  state="rrrgGGgrrrrgGGgrrrr"/>
        <phase duration="3"  state="rrryyyyrrrryyyyrrrr"/>
    </tlLogic>
    <tlLogic id="4" type="static" programID="0" offset="0">
        <phase duration="37" state="rrrrgGGgrrrgGGgGrGr"/>
        <phase duration="5"  state="rrrrgGGgrrrgGGgrrrr"/>
        <phase duration="3"  state="rrrryyyyrrryyyyrrrr"/>
        <phase duration="37" state="gGGgrrrrgGgrrrrrGrG"/>
        <phase duration="5"  state="gGGgrrrrgGgrrrrrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="407" type="static" programID="0" offset="0">
        <phase duration="33" state="rrgGGgGrr"/>
        <phase duration="5"  state="rrgGGgrrr"/>
        <phase duration="3"  state="rryyGgrrr"/>
        <phase duration="6"  state="rrrrGGrrr"/>
        <phase duration="3"  state="rrrryyrrr"/>
        <phase duration="32" state="ggrrrrrGG"/>
        <phase duration="5"  state="ggrrrrrrr"/>
        <phase duration="3"  state="yyrrrrrrr"/>
    </tlLogic>
    <tlLogic id="663" type="static" programID="0" offset="0">
        <phase duration="37" state="rrrgGgrrrrgGGgGrGr"/>
        <phase duration="5"  state="rrrgGgrrrrgGGgrrrr"/>
        <phase duration="3"  state="rrryyyrrrryyyyrrrr"/>
        <phase duration="37" state="gGgrrrgGGgrrrrrGrG"/>
        <phase duration="5"  state="gGgrrrgGGgrrrrrrrr"/>
        <phase duration="3"  state="yyyrrryyyyrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="669" type="static" programID="0" offset="0">
        <phase duration="33" state="rrrgGGgrrrgGGgGrGr"/>
        <phase duration="5"  state="rrrgGGgrrrgGGgrrrr"/>
        <phase duration="3"  state="rrryyyyrrryyyyrrrr"/>
        <phase duration="32" state="gGgrrrrgGgrrrrrGrG"/>
        <phase duration="5"  state="gGgrrrrgGgrrrrrrrr"/>
        <phase duration="3"  state="yygrrrryygrrrrrrrr"/>
        <phase duration="6"  state="rrGrrrrrrGrrrrrrrr"/>
        <phase duration="3"  state="rryrrrrrryrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="681" type="static" programID="0" offset="0">
        <phase duration="33" state="gGgrrrgGGgrrrrrGrG"/>
        <phase duration="5"  state="gGgrrrgGGgrrrrrrrr"/>
        <phase duration="3"  state="yygrrryyygrrrrrrrr"/>
        <phase duration="6"  state="rrGrrrrrrGrrrrrrrr"/>
        <phase duration="3"  state="rryrrrrrryrrrrrrrr"/>
        <phase duration="32" state="rrrgGgrrrrgGGgGrGr"/>
        <phase duration="5"  state="rrrgGgrrrrgGGgrrrr"/>
        <phase duration="3"  state="rrryyyrrrryyyyrrrr"/>
    </tlLogic>
    <tlLogic id="695" type="static" programID="0" offset="0">
        <phase duration="28" state="gGGgrrrrgGgrrrrGrG"/>
        <phase duration="5"  state="gGGgrrrrgGgrrrrrrr"/>
        <phase duration="3"  state="yyygrrrryygrrrrrrr"/>
        <phase duration="6"  state="rrrGrrrrrrGrrrrrrr"/>
        <phase duration="3"  state="rrryrrrrrryrrrrrrr"/>
        <phase duration="28" state="rrrrgGGgrrrgGgGrGr"/>
        <phase duration="5"  state="rrrrgGGgrrrgGgrrrr"/>
        <phase duration="3"  state="rrrryyygrrryygrrrr"/>
        <phase duration="6"  state="rrrrrrrGrrrrrGrrrr"/>
        <phase duration="3"  state="rrrrrrryrrrrryrrrr"/>
    </tlLogic>
    <tlLogic id="801" type="static" programID="0" offset="0">
        <phase duration="33" state="GgrrGGrrr"/>
        <phase duration="3"  state="Ggrryyrrr"/>
        <phase duration="6"  state="GGrrrrrrr"/>
        <phase duration="3"  state="yyrrrrrrr"/>
        <phase duration="27" state="rrGgrrrrG"/>
        <phase duration="5"  state="rrGgrrrrr"/>
        <phase duration="3"  state="rryyrrrrr"/>
        <phase duration="5"  state="rrrrrrGGG"/>
        <phase duration="5"  state="rrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="95" type="static" programID="0" offset="0">
        <phase duration="37" state="gGGgrrrrgGGgrrrrrGrG"/>
        <phase duration="5"  state="gGGgrrrrgGGgrrrrrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrrrrrr"/>
        <phase duration="37" state="rrrrgGGgrrrrgGGgGrGr"/>
        <phase duration="5"  state="rrrrgGGgrrrrgGGgrrrr"/>
        <phase duration="3"  state="rrrryyyyrrrryyyyrrrr"/>
    </tlLogic>

    <junction id="1" type="traffic_light" x="509.21" y="470.83" incLanes="-3_0 -3_1 -3_2 -27_0 -27_1 -27_2 -5_0 -5_1 -7_0 -7_1 -7_2 :1_w1_0 :1_w2_0 :1_w3_0 :1_w0_0" intLanes=":1_15_0 :1_1_0 :1_1_1 :1_16_0 :1_17_0 :1_18_0 :1_19_0 :1_20_0 :1_8_0 :1_8_1 :1_21_0 :1_11_0 :1_11_1 :1_22_0 :1_23_0 :1_c0_0 :1_c1_0 :1_c2_0 :1_c3_0" shape="514.49,486.51 525.48,473.81 524.84,472.98 524.79,472.59 524.93,472.23 525.24,471.89 525.74,471.56 519.36,459.55 516.91,460.79 514.85,461.70 513.18,462.27 511.90,462.51 511.01,462.41 510.51,461.99 498.42,468.21 499.55,470.86 499.95,472.96 499.77,474.80 499.18,476.69 498.34,478.91 497.41,481.77 510.50,485.45 511.18,484.72 511.77,484.76 512.51,485.07 513.42,485.65">
        <request index="0"  response="1001000000000100000" foes="1001000010000100000" cont="1"/>
        <request index="1"  response="0101110000000100000" foes="0101111110001100000" cont="0"/>
        <request index="2"  response="0101110000001100000" foes="0101111110001100000" cont="0"/>
        <request index="3"  response="0011110001111100000" foes="0011110001111100000" cont="1"/>
        <request index="4"  response="0011000001100000000" foes="0011000001100000000" cont="1"/>
        <request index="5"  response="1010000011100001111" foes="1010100011100001111" cont="1"/>
        <request index="6"  response="0110011111100001110" foes="0110011111100001110" cont="1"/>
        <request index="7"  response="0110010000000000000" foes="0110010000000001000" cont="1"/>
        <request index="8"  response="0101010000001110000" foes="0101110000001111000" cont="0"/>
        <request index="9"  response="0101110000001100000" foes="0101110000001111000" cont="0"/>
        <request index="10" response="1100110000001100111" foes="1100110000001100111" cont="1"/>
        <request index="11" response="1100000000000000110" foes="1100000000001000110" cont="0"/>
        <request index="12" response="1100000000000000110" foes="1100000000001000110" cont="0"/>
        <request index="13" response="1010000011110001110" foes="1010000011111001110" cont="1"/>
        <request index="14" response="1001000011100101110" foes="1001000011100101110" cont="1"/>
        <request index="15" response="0000000000000000000" foes="0000100001100011111" cont="0"/>
        <request index="16" response="0000000000000000000" foes="0000010000011111000" cont="0"/>
        <request index="17" response="0000000000000000000" foes="0000001111111000110" cont="0"/>
        <request index="18" response="0000000000000000000" foes="0000111110000100001" cont="0"/>
    </junction>
    <junction id="1165" type="traffic_light" x="807.80" y="773.78" incLanes="-1669_0 -1669_1 -1607_0 -1607_1 -1607_2 1166_0 1166_1 1166_2 -1599_0 -1599_1 -1599_2 :1165_w1_0 :1165_w2_0 :1165_w3_0 :1165_w0_0" intLanes=":1165_14_0 :1165_1_0 :1165_1_1 :1165_15_0 :1165_16_0 :1165_17_0 :1165_17_1 :1165_18_0 :1165_19_0 :1165_9_0 :1165_20_0 :1165_21_0 :1165_22_0 :1165_23_0 :1165_c0_0 :1165_c1_0 :1165_c2_0 :1165_c3_0" shape="816.14,785.93 822.08,777.39 821.36,776.65 821.29,776.29 821.40,775.94 821.69,775.59 822.18,775.26 815.45,763.44 811.79,764.49 809.44,764.54 806.73,764.27 803.68,763.68 800.28,762.77 795.47,778.87 796.48,779.40 796.77,779.77 796.93,780.23 796.95,780.75 796.83,781.36 812.95,786.08 813.56,785.19 814.04,785.06 814.62,785.14 815.32,785.43">
        <request index="0"  response="100100000001100000" foes="100100000001100000" cont="1"/>
        <request index="1"  response="010111100011100000" foes="010111110011100000" cont="0"/>
        <request index="2"  response="010111100011100000" foes="010111110011100000" cont="0"/>
        <request index="3"  response="001111001111100000" foes="001111001111100000" cont="1"/>
        <request index="4"  response="001100000000000000" foes="001110001000000000" cont="1"/>
        <request index="5"  response="101000000000001001" foes="101010011000001111" cont="1"/>
        <request index="6"  response="101000010000001000" foes="101010011000001111" cont="1"/>
        <request index="7"  response="011001010000001000" foes="011001011000001110" cont="1"/>
        <request index="8"  response="011001000000000000" foes="011001000000001000" cont="1"/>
        <request index="9"  response="010111000011110000" foes="010111000011111000" cont="0"/>
        <request index="10" response="110011000011100110" foes="110011000011100110" cont="1"/>
        <request index="11" response="110000000000000000" foes="110000000000000110" cont="1"/>
        <request index="12" response="101000010100001000" foes="101000011110001110" cont="1"/>
        <request index="13" response="100100010001111000" foes="100100011001111110" cont="1"/>
        <request index="14" response="000000000000000000" foes="000010001000011111" cont="0"/>
        <request index="15" response="000000000000000000" foes="000001000111111000" cont="0"/>
        <request index="16" response="000000000000000000" foes="000000111110000110" cont="0"/>
        <request index="17" response="000000000000000000" foes="000011110001100001" cont="0"/>
    </junction>
    <junction id="1179" type="priority_stop" x="654.79" y="815.65" incLanes="1180_0 1180_1 -1671_0 -1671_1 -1677_0 -1677_1 :1179_w1_0 :1179_w2_0 :1179_w0_0" intLanes=":1179_0_0 :1179_0_1 :1179_7_0 :1179_3_0 :1179_4_0 :1179_8_0 :1179_6_0 :1179_c0_0 :1179_c1_0 :1179_c2_0" shape="664.61,809.22 652.89,802.32 651.26,805.00 649.79,807.21 648.49,808.94 647.36,810.20 646.39,810.98 645.60,811.28 646.86,824.82 647.95,824.94 648.31,825.18 648.56,825.55 648.68,826.03 648.69,826.63 662.24,827.72 662.35,823.68 662.14,820.58 661.93,818.00 662.06,815.53 662.84,812.74">
        <request index="0" response="0000000000" foes="1010010000" cont="0"/>
        <request index="1" response="0000000000" foes="1010010000" cont="0"/>
        <request index="2" response="0101000000" foes="0111010000" cont="1"/>
        <request index="3" response="0010000000" foes="0110000000" cont="0"/>
        <request index="4" response="1001000111" foes="1101000111" cont="0"/>
        <request index="5" response="0100000000" foes="1100000000" cont="1"/>
        <request index="6" response="0000000000" foes="1010010100" cont="0"/>
        <request index="7" response="0001000111" foes="0001001111" cont="0"/>
        <request index="8" response="0000011000" foes="0000111100" cont="0"/>
        <request index="9" response="0001100011" foes="0001110011" cont="0"/>
    </junction>
    <junction id="1203" type="priority_stop" x="718.40" y="657.31" incLanes="-2170_0 -2170_1 1204_0 1204_1 1204_2 :1203_w1_0" intLanes=":1203_0_0 :1203_1_0 :1203_1_1 :1203_c0_0" shape="722.87,661.01 717.33,648.59 715.41,649.61 713.74,650.84 712.33,652.29 711.17,653.94 710.28,655.81 709.63,657.89">
        <request index="0" response="0000" foes="1000" cont="0"/>
        <request index="1" response="1000" foes="1000" cont="0"/>
        <request index="2" response="1000" foes="1000" cont="0"/>
        <request index="3" response="0001" foes="0111" cont="0"/>
    </junction>
    <junction id="1310" type="priority_stop" x="827.49" y="608.61" incLanes="1311_0 1311_1 2170_0 2170_1 2170_2 :1310_w1_0" intLanes=":1310_0_0 :1310_1_0 :1310_3_0 :1310_c0_0" shape="830.51,600.20 817.43,603.90 822.97,616.32 826.17,614.54 828.59,612.40 830.23,609.89 831.10,607.02 831.19,603.79">
        <request index="0" response="0000" foes="1000" cont="0"/>
        <request index="1" response="1000" foes="1000" cont="0"/>
        <request index="2" response="1000" foes="1000" cont="1"/>
        <request index="3" response="0001" foes="0111" cont="0"/>
    </junction>
    <junction id="1356" type="dead_end" x="910.99" y="475.78" incLanes="1357_0 1357_1" intLanes="" shape="910.99,475.78 910.97,470.58 910.99,475.78"/>
    <junction id="1360" type="traffic_light" x="663.59" y="204.10" incLanes="1361_0 1361_1 1361_2 -1941_0 -1941_1 -1885_0 -1885_1 -1885_2 :1360_w1_0 :1360_w2_0 :1360_w0_0" intLanes=":1360_0_0 :1360_7_0 :1360_8_0 :1360_9_0 :1360_10_0 :1360_5_0 :1360_5_1 :1360_c0_0 :1360_c1_0 :1360_c2_0" shape="675.06,212.83 675.54,196.04 673.31,195.83 671.47,195.34 670.01,194.58 668.94,193.53 668.25,192.21 667.95,190.61 657.57,191.26 657.43,192.30 657.19,192.60 656.84,192.75 656.38,192.76 655.80,192.62 651.46,205.51 656.42,207.39 660.04,209.08 663.02,210.51 666.05,211.65 669.84,212.44">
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
    <junction id="1364" type="traffic_light" x="820.37" y="140.04" incLanes="-2354_0 -2354_1 -2354_2 -2368_0 -2368_1 -2344_0 -2344_1 -2344_2 1365_0 1365_1 :1364_w1_0 :1364_w2_0 :1364_w3_0 :1364_w0_0" intLanes=":1364_14_0 :1364_1_0 :1364_1_1 :1364_15_0 :1364_16_0 :1364_5_0 :1364_5_1 :1364_17_0 :1364_18_0 :1364_9_0 :1364_19_0 :1364_20_0 :1364_12_0 :1364_21_0 :1364_c0_0 :1364_c1_0 :1364_c2_0 :1364_c3_0" shape="820.29,154.05 831.22,145.96 830.26,144.32 830.11,143.69 830.20,143.19 830.50,142.82 831.03,142.59 828.36,132.53 826.81,132.59 826.09,132.33 825.40,131.89 824.75,131.26 824.14,130.44 810.07,139.62 810.38,140.81 810.23,141.46 809.88,142.15 809.31,142.88 808.54,143.64 817.61,153.78 818.57,153.22 819.02,153.18 819.46,153.31 819.88,153.60">
        <request index="0"  response="100100000000000000" foes="100100000001100000" cont="1"/>
        <request index="1"  response="010110100000000000" foes="010111110011100000" cont="0"/>
        <request index="2"  response="010110000010000000" foes="010111110011100000" cont="0"/>
        <request index="3"  response="001110001110000000" foes="001111001111100000" cont="1"/>
        <request index="4"  response="001100001000000000" foes="001110001000000000" cont="1"/>
        <request index="5"  response="101000011000001111" foes="101010011000001111" cont="0"/>
        <request index="6"  response="101000011000001111" foes="101010011000001111" cont="0"/>
        <request index="7"  response="011001011000001110" foes="011001011000001110" cont="1"/>
        <request index="8"  response="011000000000000000" foes="011001000000001000" cont="1"/>
        <request index="9"  response="010110000010010000" foes="010111000011111000" cont="0"/>
        <request index="10" response="110010000010000110" foes="110011000011100110" cont="1"/>
        <request index="11" response="110000000000000110" foes="110000000000000110" cont="1"/>
        <request index="12" response="101000011100001110" foes="101000011110001110" cont="0"/>
        <request index="13" response="100100011001111110" foes="100100011001111110" cont="1"/>
        <request index="14" response="000000000000000000" foes="000010001000011111" cont="0"/>
        <request index="15" response="000000000000000000" foes="000001000111111000" cont="0"/>
        <request index="16" response="000000000000000000" foes="000000111110000110" cont="0"/>
        <request index="17" response="000000000000000000" foes="000011110001100001" cont="0"/>
    </junction>
    <junction id="1480" type="traffic_light" x="87.50" y="570.81" incLanes="-2055_0 -2055_1 1481_0 1481_1 1481_2 -2059_0 -2059_1 -2053_0 -2053_1 -2053_2 :1480_w1_0 :1480_w2_0 :1480_w3_0 :1480_w0_0" intLanes=":1480_13_0 :1480_1_0 :1480_14_0 :1480_15_0 :1480_4_0 :1480_4_1 :1480_16_0 :1480_17_0 :1480_8_0 :1480_18_0 :1480_19_0 :1480_11_0 :1480_20_0 :1480_c0_0 :1480_c1_0 :1480_c2_0 :1480_c3_0" shape="85.58,583.87 95.63,581.21 95.57,580.14 95.75,579.77 96.07,579.50 96.52,579.34 97.12,579.30 97.24,565.70 95.85,565.46 95.42,565.17 95.18,564.78 95.12,564.27 95.25,563.66 85.34,560.49 84.75,561.55 84.31,561.91 83.78,562.18 83.15,562.33 82.43,562.38 82.34,579.18 83.59,579.71 84.15,580.36 84.67,581.27 85.15,582.44">
        <request index="0"  response="10010000000110000" foes="10010000000110000" cont="1"/>
        <request index="1"  response="01011110001110000" foes="01011111001110000" cont="0"/>
        <request index="2"  response="00111100111110000" foes="00111100111110000" cont="1"/>
        <request index="3"  response="00110000000000000" foes="00111000100000000" cont="1"/>
        <request index="4"  response="10100000000000101" foes="10101001100000111" cont="0"/>
        <request index="5"  response="10100001000000100" foes="10101001100000111" cont="0"/>
        <request index="6"  response="01100111000000100" foes="01100111100000110" cont="1"/>
        <request index="7"  response="01100100000000000" foes="01100100000000100" cont="1"/>
        <request index="8"  response="01011100001111000" foes="01011100001111100" cont="0"/>
        <request index="9"  response="11001100001110010" foes="11001100001110010" cont="1"/>
        <request index="10" response="11000000000000000" foes="11000000001000010" cont="1"/>
        <request index="11" response="10100001010000100" foes="10100001111000110" cont="0"/>
        <request index="12" response="10010001000111100" foes="10010001100111110" cont="1"/>
        <request index="13" response="00000000000000000" foes="00001000100001111" cont="0"/>
        <request index="14" response="00000000000000000" foes="00000100011111100" cont="0"/>
        <request index="15" response="00000000000000000" foes="00000011111000010" cont="0"/>
        <request index="16" response="00000000000000000" foes="00001111000110001" cont="0"/>
    </junction>
    <junction id="1484" type="dead_end" x="512.38" y="819.40" incLanes="1485_0 1485_1" intLanes="" shape="512.38,819.40 517.44,818.19 512.38,819.40"/>
    <junction id="1494" type="priority_stop" x="392.89" y="781.25" incLanes="1495_0 1495_1 1495_2 -2061_0 -2061_1 :1494_w1_0" intLanes=":1494_0_0 :1494_1_0 :1494_1_1 :1494_c0_0" shape="398.69,787.38 388.37,774.12 387.55,774.61 387.11,774.75 386.66,774.83 386.19,774.85 385.71,774.80 384.02,785.06 388.09,785.87 391.43,786.51 394.75,787.09 397.40,787.43">
        <request index="0" response="0000" foes="1000" cont="0"/>
        <request index="1" response="1000" foes="1000" cont="0"/>
        <request index="2" response="1000" foes="1000" cont="0"/>
        <request index="3" response="0001" foes="0111" cont="0"/>
    </junction>
    <junction id="1598" type="priority_stop" x="768.50" y="908.00" incLanes="1599_0 1599_1 1599_2 2168_0 2168_1 :1598_w1_0" intLanes=":1598_0_0 :1598_1_0 :1598_1_1 :1598_c0_0" shape="778.20,904.77 762.08,900.05 761.66,900.85 761.36,901.11 761.00,901.26 760.58,901.32 760.09,901.28 758.34,911.54 763.62,912.16 768.11,912.08 771.82,911.30 774.73,909.82 776.86,907.65">
        <request index="0" response="0000" foes="1000" cont="0"/>
        <request index="1" response="1000" foes="1000" cont="0"/>
        <request index="2" response="1000" foes="1000" cont="0"/>
        <request index="3" response="0001" foes="0111" cont="0"/>
    </junction>
    <junction id="1606" type="dead_end" x="881.81" y="731.65" incLanes="1607_0 1607_1" intLanes="" shape="881.81,731.65 879.24,727.13 881.81,731.65"/>
    <junction id="1668" type="dead_end" x="877.56" y="822.38" incLanes="1669_0 1669_1" intLanes="" shape="877.56,822.38 880.53,818.11 877.56,822.38"/>
    <junction id="1670" type="dead_end" x="531.19" y="827.15" incLanes="1671_0 1671_1 1671_2" intLanes="" shape="531.19,827.15 531.97,835.51 531.19,827.15"/>
    <junction id="1676" type="priority_stop" x="649.00" y="887.53" incLanes="-2168_0 -2168_1 1677_0 1677_1 1677_2 :1676_w1_0" intLanes=":1676_0_0 :1676_2_0 :1676_c0_0" shape="657.61,894.28 659.37,884.03 658.47,883.69 658.17,883.41 657.97,883.05 657.87,882.61 657.86,882.10 644.31,881.01 644.44,884.39 645.40,887.30 647.20,889.75 649.83,891.73 653.30,893.24">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="100" foes="100" cont="1"/>
        <request index="2" response="001" foes="011" cont="0"/>
    </junction>
    <junction id="1940" type="traffic_light" x="658.40" y="121.55" incLanes="1941_0 1941_1 -2343_0 -2343_1 -2343_2 -2313_0 -2313_1 -2305_0 -2305_1 -2305_2 :1940_w1_0 :1940_w2_0 :1940_w3_0 :1940_w0_0" intLanes=":1940_14_0 :1940_1_0 :1940_1_1 :1940_15_0 :1940_16_0 :1940_5_0 :1940_17_0 :1940_18_0 :1940_8_0 :1940_19_0 :1940_20_0 :1940_11_0 :1940_11_1 :1940_21_0 :1940_c0_0 :1940_c1_0 :1940_c2_0 :1940_c3_0" shape="653.77,130.82 664.15,130.17 665.03,128.44 666.20,127.36 667.85,126.13 669.98,124.75 672.60,123.22 664.38,108.56 663.39,108.89 663.03,108.80 662.75,108.55 662.57,108.13 662.47,107.55 648.92,108.66 649.03,110.88 648.98,112.76 648.76,114.28 648.37,115.45 647.82,116.27 647.10,116.74 651.77,129.51 652.83,129.35 653.21,129.49 653.49,129.79 653.68,130.23">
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
    <junction id="2" type="priority_stop" x="579.98" y="532.11" incLanes="-412_0 -412_1 3_0 3_1 3_2 -408_0 -408_1 :2_w1_0 :2_w2_0 :2_w0_0" intLanes=":2_0_0 :2_1_0 :2_6_0 :2_3_0 :2_4_0 :2_5_0 :2_c0_0 :2_c1_0 :2_c2_0" shape="588.78,536.20 587.42,525.89 586.02,525.54 585.05,525.00 583.90,524.22 582.57,523.20 581.06,521.93 570.06,534.63 570.62,535.35 570.73,535.73 570.72,536.12 570.60,536.53 570.36,536.96 578.94,542.83 580.33,541.02 581.82,539.49 583.41,538.24 585.10,537.27 586.89,536.59">
        <request index="0" response="100001000" foes="101001000" cont="0"/>
        <request index="1" response="010101000" foes="011101000" cont="0"/>
        <request index="2" response="001000000" foes="011100000" cont="1"/>
        <request index="3" response="100000000" foes="110100011" cont="0"/>
        <request index="4" response="010000000" foes="110000000" cont="0"/>
        <request index="5" response="001001100" foes="101001110" cont="0"/>
        <request index="6" response="000000011" foes="000100111" cont="0"/>
        <request index="7" response="000001100" foes="000011110" cont="0"/>
        <request index="8" response="000110000" foes="000111001" cont="0"/>
    </junction>
    <junction id="2052" type="dead_end" x="0.00" y="570.32" incLanes="2053_0 2053_1 2053_2" intLanes="" shape="0.00,570.32 -0.05,578.72 0.00,570.32"/>
    <junction id="2054" type="dead_end" x="107.51" y="646.39" incLanes="2055_0 2055_1" intLanes="" shape="107.51,646.39 112.54,645.06 107.51,646.39"/>
    <junction id="2058" type="dead_end" x="117.75" y="476.16" incLanes="2059_0 2059_1" intLanes="" shape="117.75,476.16 112.80,474.58 117.75,476.16"/>
    <junction id="210" type="traffic_light" x="370.48" y="526.83" incLanes="-267_0 -267_1 211_0 211_1 211_2 -239_0 -239_1 -239_2 -241_0 -241_1 :210_w1_0 :210_w2_0 :210_w3_0 :210_w0_0" intLanes=":210_14_0 :210_1_0 :210_15_0 :210_16_0 :210_17_0 :210_5_0 :210_5_1 :210_18_0 :210_8_0 :210_8_1 :210_19_0 :210_20_0 :210_21_0 :210_22_0 :210_c0_0 :210_c1_0 :210_c2_0 :210_c3_0" shape="366.46,543.01 380.03,542.00 380.15,540.98 380.38,540.71 380.71,540.58 381.16,540.61 381.72,540.80 388.35,525.36 385.17,524.21 382.58,523.50 380.43,522.85 378.58,521.89 376.91,520.21 375.28,517.44 360.15,524.73 360.22,525.98 359.89,526.64 359.30,527.32 358.47,528.03 357.38,528.76 364.49,540.36 365.46,540.19 365.83,540.50 366.12,541.07 366.33,541.91">
        <request index="0"  response="100100000000000000" foes="100100000000000000" cont="1"/>
        <request index="1"  response="010111010001110000" foes="010111010001110000" cont="0"/>
        <request index="2"  response="001111001101110000" foes="001111001101110000" cont="1"/>
        <request index="3"  response="001100001100000000" foes="001100001100000000" cont="1"/>
        <request index="4"  response="101010011100000100" foes="101010011100000110" cont="1"/>
        <request index="5"  response="011001110000000100" foes="011001111100000110" cont="0"/>
        <request index="6"  response="011001010000000100" foes="011001111100000110" cont="0"/>
        <request index="7"  response="011000000000000000" foes="011000000000000000" cont="1"/>
        <request index="8"  response="010101000001111100" foes="010111000001111100" cont="0"/>
        <request index="9"  response="010111000001110100" foes="010111000001111100" cont="0"/>
        <request index="10" response="110011000001110000" foes="110011000001110010" cont="1"/>
        <request index="11" response="110000000001100000" foes="110000000001100000" cont="1"/>
        <request index="12" response="101000011101100110" foes="101000011101100110" cont="1"/>
        <request index="13" response="100100011100010110" foes="100100011100010110" cont="1"/>
        <request index="14" response="000000000000000000" foes="000010001100001111" cont="0"/>
        <request index="15" response="000000000000000000" foes="000001000011111100" cont="0"/>
        <request index="16" response="000000000000000000" foes="000000111111100010" cont="0"/>
        <request index="17" response="000000000000000000" foes="000011110000010001" cont="0"/>
    </junction>
    <junction id="220" type="traffic_light" x="325.10" y="432.56" incLanes="239_0 239_1 239_2 221_0 221_1 221_2 -282_0 -282_1 -364_0 -364_1 -364_2 :220_w1_0 :220_w2_0 :220_w3_0 :220_w0_0" intLanes=":220_14_0 :220_15_0 :220_2_0 :220_16_0 :220_16_1 :220_5_0 :220_5_1 :220_17_0 :220_18_0 :220_19_0 :220_20_0 :220_21_0 :220_12_0 :220_22_0 :220_c0_0 :220_c1_0 :220_c2_0 :220_c3_0" shape="323.63,448.87 338.77,441.59 337.10,438.31 335.79,435.83 334.85,433.71 334.29,431.52 334.14,428.85 334.42,425.25 320.91,423.66 319.82,424.45 318.58,424.45 316.87,424.17 314.69,423.64 312.05,422.83 307.83,435.76 308.73,436.26 308.91,436.58 308.90,436.95 308.72,437.36 308.34,437.82 320.43,449.49 321.82,448.35 322.40,448.13 322.89,448.14 323.30,448.39">
        <request index="0"  response="100100000001100000" foes="100100000001100000" cont="1"/>
        <request index="1"  response="010110010011100000" foes="010111010011100000" cont="1"/>
        <request index="2"  response="001110001110000000" foes="001111001111100000" cont="0"/>
        <request index="3"  response="001100000000000000" foes="001110001000000000" cont="1"/>
        <request index="4"  response="001110001000000000" foes="001110001000000000" cont="1"/>
        <request index="5"  response="101010001000000111" foes="101010011000000111" cont="0"/>
        <request index="6"  response="101010011000000110" foes="101010011000000111" cont="0"/>
        <request index="7"  response="011000011000000110" foes="011001011000000110" cont="1"/>
        <request index="8"  response="011001000000000100" foes="011001000000000100" cont="1"/>
        <request index="9"  response="010111000011111100" foes="010111000011111100" cont="1"/>
        <request index="10" response="110011000011100010" foes="110011000011100010" cont="1"/>
        <request index="11" response="110000000000000000" foes="110000000000000000" cont="1"/>
        <request index="12" response="101000011110000110" foes="101000011110000110" cont="0"/>
        <request index="13" response="100100011001111110" foes="100100011001111110" cont="1"/>
        <request index="14" response="000000000000000000" foes="000010001000011111" cont="0"/>
        <request index="15" response="000000000000000000" foes="000001000111111100" cont="0"/>
        <request index="16" response="000000000000000000" foes="000000111110000010" cont="0"/>
        <request index="17" response="000000000000000000" foes="000011110001100001" cont="0"/>
    </junction>
    <junction id="2303" type="priority_stop" x="529.90" y="168.52" incLanes="2305_0 2305_1 2304_0 2304_1 2304_2 :2303_w1_0" intLanes=":2303_0_0 :2303_1_0 :2303_1_1 :2303_c0_0" shape="533.89,172.60 529.22,159.83 525.77,161.63 524.34,162.83 523.11,164.23 522.07,165.84 521.22,167.64">
        <request index="0" response="0000" foes="1000" cont="0"/>
        <request index="1" response="1000" foes="1000" cont="0"/>
        <request index="2" response="1000" foes="1000" cont="0"/>
        <request index="3" response="0001" foes="0111" cont="0"/>
    </junction>
    <junction id="2312" type="dead_end" x="648.44" y="0.00" incLanes="2313_0 2313_1 2313_2" intLanes="" shape="648.44,-0.00 640.07,0.69 648.44,-0.00"/>
    <junction id="2342" type="priority_stop" x="768.12" y="59.99" incLanes="2344_0 2344_1 2344_2 2343_0 2343_1 2343_2 :2342_w1_0" intLanes=":2342_0_0 :2342_0_1 :2342_2_0 :2342_2_1 :2342_c0_0" shape="765.38,71.16 779.45,61.98 776.44,58.17 773.15,55.52 769.58,54.03 765.73,53.70 761.58,54.52 757.16,56.51">
        <request index="0" response="00000" foes="10000" cont="0"/>
        <request index="1" response="00000" foes="10000" cont="0"/>
        <request index="2" response="10000" foes="10000" cont="0"/>
        <request index="3" response="10000" foes="10000" cont="0"/>
        <request index="4" response="00011" foes="01111" cont="0"/>
    </junction>
    <junction id="2353" type="dead_end" x="896.90" y="243.49" incLanes="2354_0 2354_1" intLanes="" shape="896.90,243.49 901.08,240.40 896.90,243.49"/>
    <junction id="236" type="priority_stop" x="409.77" y="253.87" incLanes="272_0 272_1 -366_0 -366_1 -366_2 237_0 237_1 :236_w1_0 :236_w2_0 :236_w0_0" intLanes=":236_7_0 :236_1_0 :236_2_0 :236_2_1 :236_8_0 :236_5_0 :236_6_0 :236_c0_0 :236_c1_0 :236_c2_0" shape="413.96,260.12 416.89,246.84 413.34,246.08 410.70,245.58 408.51,245.24 406.31,244.97 403.64,244.68 400.03,244.27 398.45,257.78 399.42,258.09 399.65,258.36 399.70,258.71 399.57,259.14 399.28,259.64 407.75,265.68 409.10,263.86 410.33,262.40 411.43,261.29 412.40,260.54 413.25,260.15">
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
    <junction id="2367" type="dead_end" x="937.67" y="108.85" incLanes="2368_0 2368_1" intLanes="" shape="937.67,108.85 936.33,103.82 937.67,108.85"/>
    <junction id="240" type="dead_end" x="303.98" y="567.59" incLanes="241_0 241_1 241_2" intLanes="" shape="303.98,567.59 308.37,574.75 303.98,567.59"/>
    <junction id="26" type="priority_stop" x="618.88" y="412.59" incLanes="38_0 38_1 27_0 27_1 :26_w1_0" intLanes=":26_0_0 :26_0_1 :26_3_0 :26_c0_0" shape="621.00,404.50 611.48,408.69 611.70,409.65 611.62,410.07 611.42,410.45 611.10,410.78 610.66,411.07 617.04,423.08 619.88,421.11 621.85,418.69 622.95,415.82 623.17,412.50 622.52,408.73">
        <request index="0" response="0000" foes="1000" cont="0"/>
        <request index="1" response="0000" foes="1000" cont="0"/>
        <request index="2" response="1000" foes="1000" cont="1"/>
        <request index="3" response="0011" foes="0111" cont="0"/>
    </junction>
    <junction id="266" type="traffic_light" x="379.31" y="646.02" incLanes="-670_0 -670_1 267_0 267_1 267_2 -664_0 -664_1 -664_2 :266_w1_0 :266_w2_0 :266_w0_0" intLanes=":266_7_0 :266_8_0 :266_9_0 :266_9_1 :266_10_0 :266_11_0 :266_12_0 :266_c0_0 :266_c1_0 :266_c2_0" shape="381.75,653.49 388.65,641.78 387.90,640.89 387.61,640.15 387.37,639.23 387.18,638.11 387.05,636.80 373.49,637.81 373.40,638.70 373.22,639.07 372.97,639.39 372.63,639.66 372.21,639.88 377.46,652.43 378.58,652.28 379.26,652.39 380.01,652.63 380.84,653.00">
        <request index="0" response="1010010000" foes="1010010000" cont="1"/>
        <request index="1" response="0111110000" foes="0111110000" cont="1"/>
        <request index="2" response="0110000000" foes="0111000000" cont="1"/>
        <request index="3" response="0111000000" foes="0111000000" cont="1"/>
        <request index="4" response="1101000011" foes="1101000011" cont="1"/>
        <request index="5" response="1100000010" foes="1100000010" cont="1"/>
        <request index="6" response="1010011110" foes="1010011110" cont="1"/>
        <request index="7" response="0000000000" foes="0001001111" cont="0"/>
        <request index="8" response="0000000000" foes="0000111110" cont="0"/>
        <request index="9" response="0000000000" foes="0001110001" cont="0"/>
    </junction>
    <junction id="281" type="priority_stop" x="228.04" y="400.87" incLanes="282_0 282_1 282_2 421_0 421_1 421_2 :281_w1_0" intLanes=":281_0_0 :281_2_0 :281_c0_0" shape="236.44,412.45 240.66,399.52 239.71,398.98 239.47,398.62 239.40,398.19 239.48,397.70 239.73,397.15 227.85,390.53 225.58,395.63 224.80,400.15 225.49,404.10 227.66,407.46 231.31,410.24">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="100" foes="100" cont="1"/>
        <request index="2" response="001" foes="011" cont="0"/>
    </junction>
    <junction id="29" type="traffic_light" x="574.08" y="310.80" incLanes="-38_0 -38_1 -96_0 -96_1 -96_2 -40_0 -40_1 -62_0 -62_1 -62_2 30_0 30_1 30_2 :29_w1_0 :29_w2_0 :29_w3_0 :29_w4_0 :29_w0_0" intLanes=":29_20_0 :29_21_0 :29_2_0 :29_22_0 :29_23_0 :29_24_0 :29_6_0 :29_25_0 :29_26_0 :29_9_0 :29_27_0 :29_28_0 :29_29_0 :29_13_0 :29_30_0 :29_31_0 :29_32_0 :29_33_0 :29_18_0 :29_34_0 :29_c0_0 :29_c1_0 :29_c2_0 :29_c3_0 :29_c4_0" shape="574.49,324.65 584.01,320.46 583.79,319.42 583.91,319.05 584.18,318.77 584.61,318.59 585.20,318.50 584.32,304.92 582.11,304.43 581.42,303.67 581.01,302.58 580.88,301.15 581.03,299.39 570.74,297.86 569.96,298.68 569.14,298.71 568.03,298.48 566.63,298.01 564.94,297.28 559.20,309.61 560.03,310.21 560.17,310.55 560.11,310.91 559.87,311.29 559.44,311.69 569.89,324.85 571.95,323.60 572.78,323.42 573.48,323.53 574.05,323.94">
        <request index="0"  response="1000100000000000000100000" foes="1000100000000000000100000" cont="1"/>
        <request index="1"  response="0100111111000000001100000" foes="0100111111000110001100000" cont="1"/>
        <request index="2"  response="0010111100111000011100000" foes="0010111100111110011100000" cont="0"/>
        <request index="3"  response="0001111000110001111100000" foes="0001111000110001111100000" cont="1"/>
        <request index="4"  response="0001110000000000000000000" foes="0001110000100001000000000" cont="1"/>
        <request index="5"  response="1001010000000000000001011" foes="1001010000100001000001111" cont="1"/>
        <request index="6"  response="0101000110000110000001010" foes="0101001111100111000001110" cont="0"/>
        <request index="7"  response="0011000100011110000001000" foes="0011001100011111000001100" cont="1"/>
        <request index="8"  response="0011001000010000000000000" foes="0011001000010000000001000" cont="1"/>
        <request index="9"  response="0010110000110000011110000" foes="0010111000110000011111000" cont="0"/>
        <request index="10" response="1010011001110000011000110" foes="1010011001110000011000110" cont="1"/>
        <request index="11" response="0110000111110000011000110" foes="0110000111110000011000110" cont="1"/>
        <request index="12" response="0110000100000000000000000" foes="0110000100000000010000100" cont="1"/>
        <request index="13" response="0101000100000110100001000" foes="0101001100000111110001100" cont="0"/>
        <request index="14" response="0100110100000110001111000" foes="0100111100000111001111100" cont="1"/>
        <request index="15" response="1100010100000110001000010" foes="1100011100000110001000010" cont="1"/>
        <request index="16" response="1100000000000100001000010" foes="1100000000000100001000010" cont="1"/>
        <request index="17" response="1010000001111100011000110" foes="1010000001111100011000110" cont="1"/>
        <request index="18" response="1001000001110011111001010" foes="1001000001110011111001110" cont="0"/>
        <request index="19" response="1000100001100011000111110" foes="1000100001100011000111110" cont="1"/>
        <request index="20" response="0000000000000000000000000" foes="0000010000100001000011111" cont="0"/>
        <request index="21" response="0000000000000000000000000" foes="0000001000010000111111000" cont="0"/>
        <request index="22" response="0000000000000000000000000" foes="0000000100001111110000100" cont="0"/>
        <request index="23" response="0000000000000000000000000" foes="0000000011111100001000010" cont="0"/>
        <request index="24" response="0000000000000000000000000" foes="0000011111000010000100001" cont="0"/>
    </junction>
    <junction id="31" type="priority_stop" x="333.53" y="360.94" incLanes="32_0 32_1 32_2 -237_0 -237_1 -221_0 -221_1 :31_w1_0 :31_w2_0 :31_w0_0" intLanes=":31_8_0 :31_8_1 :31_2_0 :31_3_0 :31_4_0 :31_4_1 :31_6_0 :31_7_0 :31_c0_0 :31_c1_0 :31_c2_0" shape="342.71,371.80 345.90,358.57 343.99,357.90 343.44,357.50 343.15,357.06 343.14,356.58 343.39,356.06 334.92,350.03 332.10,354.10 330.19,357.28 328.97,360.10 328.18,363.09 327.61,366.79 327.02,371.72 340.53,373.31 340.88,372.26 341.19,371.94 341.60,371.76 342.11,371.71">
        <request index="0"  response="10000000000" foes="10100110000" cont="1"/>
        <request index="1"  response="10000000000" foes="10100110000" cont="1"/>
        <request index="2"  response="01000000000" foes="01111110000" cont="0"/>
        <request index="3"  response="00100000000" foes="01110000000" cont="0"/>
        <request index="4"  response="00000000111" foes="11010000111" cont="0"/>
        <request index="5"  response="00000000111" foes="11010000111" cont="0"/>
        <request index="6"  response="00000000100" foes="11000000100" cont="0"/>
        <request index="7"  response="00100111100" foes="10100111100" cont="0"/>
        <request index="8"  response="00000000111" foes="00010001111" cont="0"/>
        <request index="9"  response="00001111000" foes="00001111100" cont="0"/>
        <request index="10" response="00011110000" foes="00011110011" cont="0"/>
    </junction>
    <junction id="33" type="dead_end" x="412.57" y="472.83" incLanes="34_0 34_1 34_2" intLanes="" shape="412.57,472.83 419.38,477.74 412.57,472.83"/>
    <junction id="363" type="priority_stop" x="255.52" y="504.60" incLanes="364_0 364_1 364_2 -1368_0 -1368_1 :363_w1_0" intLanes=":363_0_0 :363_0_1 :363_2_0 :363_2_1 :363_c0_0" shape="263.99,507.92 251.91,496.25 250.46,498.95 250.42,500.16 250.42,501.41 250.16,502.78 249.33,504.39 260.49,512.17 261.67,510.50 262.11,509.94 262.58,509.40 263.18,508.77">
        <request index="0" response="00000" foes="10000" cont="0"/>
        <request index="1" response="00000" foes="10000" cont="0"/>
        <request index="2" response="00000" foes="10000" cont="0"/>
        <request index="3" response="00000" foes="10000" cont="0"/>
        <request index="4" response="01111" foes="01111" cont="0"/>
    </junction>
    <junction id="365" type="traffic_light" x="323.90" y="243.83" incLanes="366_0 366_1 -381_0 -381_1 -381_2 -389_0 -389_1 -389_2 -401_0 -401_1 :365_w1_0 :365_w2_0 :365_w3_0 :365_w0_0" intLanes=":365_15_0 :365_1_0 :365_16_0 :365_17_0 :365_4_0 :365_4_1 :365_18_0 :365_19_0 :365_8_0 :365_8_1 :365_20_0 :365_21_0 :365_12_0 :365_12_1 :365_22_0 :365_c0_0 :365_c1_0 :365_c2_0 :365_c3_0" shape="332.72,250.10 334.30,236.59 333.20,235.91 332.81,235.17 332.54,234.17 332.38,232.91 332.32,231.38 315.52,231.35 315.31,232.41 315.03,232.74 314.65,232.93 314.17,232.99 313.57,232.91 310.60,246.18 313.07,246.95 313.82,247.38 314.25,247.84 314.35,248.34 314.14,248.88 325.36,256.56 326.85,254.50 328.24,252.83 329.52,251.55 330.70,250.67 331.76,250.19">
        <request index="0"  response="1001000000000000000" foes="1001000000000110000" cont="1"/>
        <request index="1"  response="0101100100001000000" foes="0101111110001110000" cont="0"/>
        <request index="2"  response="0011100001101000000" foes="0011111001101110000" cont="1"/>
        <request index="3"  response="0011000001100000000" foes="0011000001100000000" cont="1"/>
        <request index="4"  response="1010000011100000111" foes="1010100011100000111" cont="0"/>
        <request index="5"  response="1010000011100000111" foes="1010100011100000111" cont="0"/>
        <request index="6"  response="0110011111100000110" foes="0110011111100000110" cont="1"/>
        <request index="7"  response="0110000000000000000" foes="0110011000000000000" cont="1"/>
        <request index="8"  response="0101000000001001000" foes="0101111000001111100" cont="0"/>
        <request index="9"  response="0101100000001000000" foes="0101111000001111100" cont="0"/>
        <request index="10" response="1100100000001000010" foes="1100111000001110010" cont="1"/>
        <request index="11" response="1100000000000000010" foes="1100000000001000010" cont="1"/>
        <request index="12" response="1010000011110000110" foes="1010000011111000110" cont="0"/>
        <request index="13" response="1010000011110000110" foes="1010000011111000110" cont="0"/>
        <request index="14" response="1001000011100110110" foes="1001000011100110110" cont="1"/>
        <request index="15" response="0000000000000000000" foes="0000100001100001111" cont="0"/>
        <request index="16" response="0000000000000000000" foes="0000011000011111100" cont="0"/>
        <request index="17" response="0000000000000000000" foes="0000000111111000010" cont="0"/>
        <request index="18" response="0000000000000000000" foes="0000111110000110001" cont="0"/>
    </junction>
    <junction id="380" type="dead_end" x="324.06" y="162.89" incLanes="381_0 381_1 381_2" intLanes="" shape="324.06,162.89 315.66,162.87 324.06,162.89"/>
    <junction id="388" type="dead_end" x="227.16" y="222.18" incLanes="389_0 389_1" intLanes="" shape="227.16,222.18 226.02,227.25 227.16,222.18"/>
    <junction id="39" type="priority_stop" x="593.38" y="180.47" incLanes="1885_0 1885_1 40_0 40_1 :39_w1_0" intLanes=":39_0_0 :39_1_0 :39_1_1 :39_c0_0" shape="599.51,188.02 603.85,175.13 599.43,174.15 595.66,174.41 592.53,175.91 590.05,178.65 588.22,182.62 587.03,187.84 597.32,189.36 597.69,188.33 598.01,188.04 598.42,187.88 598.92,187.88">
        <request index="0" response="0000" foes="1000" cont="0"/>
        <request index="1" response="1000" foes="1000" cont="0"/>
        <request index="2" response="1000" foes="1000" cont="0"/>
        <request index="3" response="0001" foes="0111" cont="0"/>
    </junction>
    <junction id="4" type="traffic_light" x="469.59" y="393.76" incLanes="5_0 5_1 5_2 -30_0 -30_1 -30_2 -32_0 -32_1 -34_0 -34_1 -34_2 :4_w1_0 :4_w2_0 :4_w3_0 :4_w0_0" intLanes=":4_15_0 :4_16_0 :4_16_1 :4_17_0 :4_18_0 :4_5_0 :4_5_1 :4_19_0 :4_20_0 :4_21_0 :4_22_0 :4_23_0 :4_12_0 :4_12_1 :4_24_0 :4_c0_0 :4_c1_0 :4_c2_0 :4_c3_0" shape="469.30,411.57 481.40,405.35 480.30,403.10 479.49,401.17 478.98,399.59 478.77,398.34 478.85,397.42 479.22,396.84 468.78,383.68 465.49,385.41 463.57,385.82 461.46,385.95 459.18,385.77 456.71,385.30 453.52,398.52 454.39,399.07 454.51,399.52 454.41,400.09 454.11,400.78 453.59,401.59 467.22,411.41 467.97,410.71 468.32,410.64 468.66,410.76 468.99,411.07">
        <request index="0"  response="1001000000001100000" foes="1001000000001100000" cont="1"/>
        <request index="1"  response="0101111100011100000" foes="0101111110011100000" cont="1"/>
        <request index="2"  response="0101111100011100000" foes="0101111110011100000" cont="1"/>
        <request index="3"  response="0011111001011100000" foes="0011111001011100000" cont="1"/>
        <request index="4"  response="0011000001000000000" foes="0011100001000000000" cont="1"/>
        <request index="5"  response="1010000001000001111" foes="1010100011000001111" cont="0"/>
        <request index="6"  response="1010000011000001110" foes="1010100011000001111" cont="0"/>
        <request index="7"  response="0110011011000001100" foes="0110011011000001110" cont="1"/>
        <request index="8"  response="0110011000000000000" foes="0110011000000000000" cont="1"/>
        <request index="9"  response="0101111000011110000" foes="0101111000011111000" cont="1"/>
        <request index="10" response="1100111000011100110" foes="1100111000011100110" cont="1"/>
        <request index="11" response="1100000000000000010" foes="1100000000000000110" cont="1"/>
        <request index="12" response="1010000011100000110" foes="1010000011110001110" cont="0"/>
        <request index="13" response="1010000011000001110" foes="1010000011110001110" cont="0"/>
        <request index="14" response="1001000011001111110" foes="1001000011001111110" cont="1"/>
        <request index="15" response="0000000000000000000" foes="0000100001000011111" cont="0"/>
        <request index="16" response="0000000000000000000" foes="0000011000111111000" cont="0"/>
        <request index="17" response="0000000000000000000" foes="0000000111110000110" cont="0"/>
        <request index="18" response="0000000000000000000" foes="0000111110001100001" cont="0"/>
    </junction>
    <junction id="400" type="priority_stop" x="279.21" y="309.05" incLanes="401_0 401_1 401_2 -421_0 -421_1 :400_w1_0" intLanes=":400_0_0 :400_0_1 :400_2_0 :400_c0_0" shape="286.36,313.48 275.14,305.79 274.88,306.18 274.79,306.31 274.71,306.45 274.48,306.86">
        <request index="0" response="0000" foes="1000" cont="0"/>
        <request index="1" response="0000" foes="1000" cont="0"/>
        <request index="2" response="0000" foes="1000" cont="0"/>
        <request index="3" response="0111" foes="0111" cont="0"/>
    </junction>
    <junction id="407" type="traffic_light" x="533.76" y="599.64" incLanes="-435_0 -435_1 -435_2 408_0 408_1 -429_0 -429_1 -429_2 :407_w1_0 :407_w2_0 :407_w0_0" intLanes=":407_6_0 :407_7_0 :407_8_0 :407_3_0 :407_4_0 :407_9_0 :407_c0_0 :407_c1_0 :407_c2_0" shape="531.87,609.67 541.53,600.10 541.27,599.03 541.47,598.23 541.89,597.26 542.53,596.10 543.39,594.77 534.81,588.90 532.92,591.27 531.18,592.67 529.43,593.47 527.48,594.05 525.15,594.78 522.26,596.02 528.38,608.17 529.36,608.04 529.92,608.21 530.52,608.54 531.17,609.02">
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
    <junction id="411" type="priority_stop" x="715.84" y="514.21" incLanes="-696_0 -696_1 -696_2 -690_0 -690_1 412_0 412_1 :411_w1_0 :411_w2_0 :411_w0_0" intLanes=":411_0_0 :411_6_0 :411_2_0 :411_3_0 :411_7_0 :411_5_0 :411_c0_0 :411_c1_0 :411_c2_0" shape="728.65,517.09 721.00,502.13 719.03,502.89 718.28,502.97 717.67,502.85 717.22,502.52 716.91,502.00 707.14,505.57 707.80,508.01 707.84,508.88 707.67,509.54 707.31,509.96 706.74,510.16 708.10,520.47 712.57,520.08 715.96,520.05 718.77,520.05 721.50,519.77 724.63,518.89">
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
    <junction id="428" type="dead_end" x="416.65" y="658.55" incLanes="429_0 429_1" intLanes="" shape="416.65,658.55 418.99,663.20 416.65,658.55"/>
    <junction id="434" type="priority_stop" x="604.49" y="671.10" incLanes="-682_0 -682_1 435_0 435_1 -674_0 -674_1 -674_2 :434_w1_0 :434_w2_0 :434_w0_0" intLanes=":434_0_0 :434_1_0 :434_1_1 :434_3_0 :434_3_1 :434_5_0 :434_9_0 :434_7_0 :434_7_1 :434_c0_0 :434_c1_0 :434_c2_0" shape="605.13,678.06 613.25,667.15 608.50,663.76 604.88,661.39 601.88,659.46 598.98,657.39 595.70,654.63 591.51,650.60 581.85,660.17 583.94,662.35 585.54,664.17 586.64,665.64 587.24,666.74 587.35,667.48 586.96,667.87 591.09,680.82 594.93,679.65 598.18,678.76 600.82,678.15 602.86,677.83 604.29,677.80">
        <request index="0"  response="100000000000" foes="101000100000" cont="0"/>
        <request index="1"  response="000111000000" foes="011111100000" cont="0"/>
        <request index="2"  response="000111000000" foes="011111100000" cont="0"/>
        <request index="3"  response="000110000000" foes="011110000000" cont="0"/>
        <request index="4"  response="000110000000" foes="011110000000" cont="0"/>
        <request index="5"  response="100110000111" foes="110110000111" cont="0"/>
        <request index="6"  response="010000000000" foes="110000000110" cont="1"/>
        <request index="7"  response="001000000000" foes="101000111110" cont="0"/>
        <request index="8"  response="001000000000" foes="101000111110" cont="0"/>
        <request index="9"  response="000000011111" foes="000110011111" cont="0"/>
        <request index="10" response="000000111110" foes="000001111110" cont="0"/>
        <request index="11" response="000111000000" foes="000111100001" cont="0"/>
    </junction>
    <junction id="6" type="priority_stop" x="480.22" y="573.97" incLanes="7_0 7_1 -211_0 -211_1 -211_2 :6_w1_0" intLanes=":6_0_0 :6_0_1 :6_4_0 :6_4_1 :6_c0_0" shape="488.36,564.22 475.27,560.54 474.76,561.52 474.40,561.79 473.97,561.90 473.47,561.87 472.89,561.68 466.26,577.12 471.45,578.72 476.04,578.83 480.03,577.43 483.41,574.53 486.19,570.13">
        <request index="0" response="00000" foes="10000" cont="0"/>
        <request index="1" response="00000" foes="10000" cont="0"/>
        <request index="2" response="10000" foes="10000" cont="1"/>
        <request index="3" response="10000" foes="10000" cont="1"/>
        <request index="4" response="00011" foes="01111" cont="0"/>
    </junction>
    <junction id="61" type="priority_stop" x="489.60" y="271.46" incLanes="62_0 62_1 -2304_0 -2304_1 -272_0 -272_1 -272_2 :61_w1_0 :61_w2_0 :61_w0_0" intLanes=":61_0_0 :61_7_0 :61_2_0 :61_3_0 :61_8_0 :61_5_0 :61_5_1 :61_c0_0 :61_c1_0 :61_c2_0" shape="493.24,278.89 498.98,266.56 498.17,265.97 497.95,265.60 497.85,265.18 497.88,264.71 498.03,264.19 485.37,259.23 484.64,260.57 484.21,261.00 483.74,261.27 483.23,261.38 482.68,261.33 479.75,274.62 482.71,275.25 484.90,275.74 486.68,276.20 488.43,276.79 490.50,277.64">
        <request index="0" response="0000000000" foes="1010001000" cont="0"/>
        <request index="1" response="0101100000" foes="0111101000" cont="1"/>
        <request index="2" response="0011100000" foes="0111100000" cont="0"/>
        <request index="3" response="1001100011" foes="1101100011" cont="0"/>
        <request index="4" response="0100000000" foes="1100000000" cont="1"/>
        <request index="5" response="0000000000" foes="1010001110" cont="0"/>
        <request index="6" response="0000000000" foes="1010001110" cont="0"/>
        <request index="7" response="0001100011" foes="0001100111" cont="0"/>
        <request index="8" response="0000001100" foes="0000011110" cont="0"/>
        <request index="9" response="0001110001" foes="0001111001" cont="0"/>
    </junction>
    <junction id="663" type="traffic_light" x="264.02" y="694.24" incLanes="-947_0 -947_1 664_0 664_1 -957_0 -957_1 -951_0 -951_1 -951_2 :663_w1_0 :663_w2_0 :663_w3_0 :663_w0_0" intLanes=":663_14_0 :663_1_0 :663_15_0 :663_16_0 :663_4_0 :663_17_0 :663_18_0 :663_7_0 :663_7_1 :663_19_0 :663_20_0 :663_11_0 :663_11_1 :663_21_0 :663_c0_0 :663_c1_0 :663_c2_0 :663_c3_0" shape="262.30,704.78 275.09,700.16 274.44,697.70 274.39,696.77 274.54,696.02 274.87,695.47 275.39,695.12 270.14,682.57 267.39,683.48 266.34,683.62 265.52,683.55 264.91,683.26 264.53,682.76 255.05,687.05 255.20,688.96 254.77,690.02 254.01,691.15 252.91,692.34 251.49,693.61 260.07,704.16 261.00,703.67 261.40,703.68 261.75,703.87 262.05,704.24">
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
    <junction id="669" type="traffic_light" x="485.94" y="708.85" incLanes="-1485_0 -1485_1 -1485_2 674_0 674_1 670_0 670_1 670_2 -1495_0 -1495_1 -1495_2 :669_w1_0 :669_w2_0 :669_w3_0 :669_w0_0" intLanes=":669_14_0 :669_15_0 :669_16_0 :669_17_0 :669_4_0 :669_4_1 :669_18_0 :669_19_0 :669_20_0 :669_21_0 :669_22_0 :669_11_0 :669_11_1 :669_23_0 :669_c0_0 :669_c1_0 :669_c2_0 :669_c3_0" shape="481.27,725.43 494.50,722.27 493.82,719.22 493.39,716.69 493.19,714.67 493.23,713.17 493.51,712.19 494.03,711.73 489.90,698.77 487.38,698.77 485.69,698.29 483.72,697.50 481.46,696.39 478.92,694.97 472.02,706.68 472.44,707.66 472.10,708.38 471.40,709.26 470.34,710.28 468.91,711.46 479.23,724.72 480.15,724.25 480.53,724.28 480.84,724.49 481.08,724.87">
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
    <junction id="681" type="traffic_light" x="698.66" y="741.18" incLanes="-1166_0 -1166_1 -1166_2 -1204_0 -1204_1 682_0 682_1 682_2 -1180_0 -1180_1 -1180_2 :681_w1_0 :681_w2_0 :681_w3_0 :681_w0_0" intLanes=":681_14_0 :681_1_0 :681_15_0 :681_16_0 :681_4_0 :681_17_0 :681_18_0 :681_7_0 :681_7_1 :681_19_0 :681_20_0 :681_11_0 :681_11_1 :681_21_0 :681_c0_0 :681_c1_0 :681_c2_0 :681_c3_0" shape="702.69,751.15 707.50,735.05 706.60,734.01 706.44,733.00 706.47,731.65 706.70,729.98 707.11,727.97 693.87,724.86 693.44,725.81 693.13,726.02 692.75,726.06 692.31,725.92 691.81,725.61 683.69,736.52 685.31,737.90 686.48,739.29 687.20,740.70 687.47,742.12 687.30,743.55 686.67,744.99 698.39,751.89 699.31,751.04 699.97,750.84 700.75,750.80 701.65,750.90">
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
    <junction id="689" type="priority_stop" x="670.88" y="391.27" incLanes="690_0 690_1 800_0 800_1 800_2 :689_w1_0" intLanes=":689_0_0 :689_1_0 :689_c0_0" shape="668.92,401.05 678.69,397.47 678.36,396.45 678.31,396.06 678.34,395.68 678.45,395.22 678.62,394.64 665.66,390.52 665.19,392.76 665.34,394.43 665.96,395.81 666.86,397.18 667.90,398.83">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="000" foes="100" cont="0"/>
        <request index="2" response="011" foes="011" cont="0"/>
    </junction>
    <junction id="695" type="traffic_light" x="790.03" y="476.26" incLanes="-1311_0 -1311_1 -1311_2 -1357_0 -1357_1 -1307_0 -1307_1 -1307_2 696_0 696_1 696_2 :695_w1_0 :695_w2_0 :695_w3_0 :695_w0_0" intLanes=":695_14_0 :695_1_0 :695_1_1 :695_15_0 :695_16_0 :695_5_0 :695_5_1 :695_17_0 :695_18_0 :695_9_0 :695_19_0 :695_20_0 :695_12_0 :695_21_0 :695_c0_0 :695_c1_0 :695_c2_0 :695_c3_0" shape="785.28,490.33 798.37,486.62 798.15,483.74 798.60,482.73 799.44,482.00 800.66,481.56 802.25,481.41 802.21,471.01 801.16,470.80 800.85,470.54 800.67,470.16 800.64,469.68 800.75,469.09 784.57,464.58 783.85,466.48 782.81,468.28 781.43,469.96 779.72,471.54 777.68,473.00 775.31,474.36 782.96,489.31 784.01,489.02 784.43,489.11 784.78,489.36 785.07,489.76">
        <request index="0"  response="100100000000000000" foes="100100000001100000" cont="1"/>
        <request index="1"  response="010110100000000000" foes="010111110011100000" cont="0"/>
        <request index="2"  response="010110000010000000" foes="010111110011100000" cont="0"/>
        <request index="3"  response="001110001110000000" foes="001111001111100000" cont="1"/>
        <request index="4"  response="001100001000000000" foes="001110001000000000" cont="1"/>
        <request index="5"  response="101000011000001111" foes="101010011000001111" cont="0"/>
        <request index="6"  response="101000011000001111" foes="101010011000001111" cont="0"/>
        <request index="7"  response="011001011000001110" foes="011001011000001110" cont="1"/>
        <request index="8"  response="011000000000000000" foes="011001000000001000" cont="1"/>
        <request index="9"  response="010110000010010000" foes="010111000011111000" cont="0"/>
        <request index="10" response="110010000010000110" foes="110011000011100110" cont="1"/>
        <request index="11" response="110000000000000110" foes="110000000000000110" cont="1"/>
        <request index="12" response="101000011100001110" foes="101000011110001110" cont="0"/>
        <request index="13" response="100100011001111110" foes="100100011001111110" cont="1"/>
        <request index="14" response="000000000000000000" foes="000010001000011111" cont="0"/>
        <request index="15" response="000000000000000000" foes="000001000111111000" cont="0"/>
        <request index="16" response="000000000000000000" foes="000000111110000110" cont="0"/>
        <request index="17" response="000000000000000000" foes="000011110001100001" cont="0"/>
    </junction>
    <junction id="801" type="traffic_light" x="746.09" y="206.45" incLanes="-1365_0 -1365_1 -1365_2 -1361_0 -1361_1 -1361_2 802_0 802_1 802_2 :801_w1_0 :801_w2_0 :801_w0_0" intLanes=":801_0_0 :801_6_0 :801_2_0 :801_7_0 :801_8_0 :801_5_0 :801_c0_0 :801_c1_0 :801_c2_0" shape="758.19,206.90 749.13,196.76 746.12,198.91 743.53,199.68 741.06,199.52 738.40,198.84 735.25,198.06 731.29,197.63 730.81,214.42 731.83,214.65 732.09,214.91 732.20,215.27 732.15,215.72 731.93,216.27 744.15,222.25 746.24,218.35 748.10,215.66 749.98,213.67 752.12,211.88 754.78,209.79">
        <request index="0" response="101001000" foes="101001000" cont="0"/>
        <request index="1" response="011101000" foes="011101000" cont="1"/>
        <request index="2" response="011100000" foes="011100000" cont="0"/>
        <request index="3" response="110100011" foes="110100011" cont="1"/>
        <request index="4" response="110000000" foes="110000000" cont="1"/>
        <request index="5" response="101001000" foes="101001110" cont="0"/>
        <request index="6" response="000000000" foes="000100111" cont="0"/>
        <request index="7" response="000000000" foes="000011110" cont="0"/>
        <request index="8" response="000000000" foes="000111001" cont="0"/>
    </junction>
    <junction id="835" type="priority_stop" x="819.21" y="371.61" incLanes="836_0 836_1 836_2 1307_0 1307_1 1307_2 :835_w1_0" intLanes=":835_0_0 :835_0_1 :835_2_0 :835_4_0 :835_c0_0" shape="817.72,361.07 809.36,375.65 825.55,380.16 826.30,376.13 826.24,372.44 825.34,369.09 823.63,366.08 821.09,363.41">
        <request index="0" response="00000" foes="10000" cont="0"/>
        <request index="1" response="00000" foes="10000" cont="0"/>
        <request index="2" response="10000" foes="10000" cont="0"/>
        <request index="3" response="10000" foes="10000" cont="1"/>
        <request index="4" response="00011" foes="01111" cont="0"/>
    </junction>
    <junction id="946" type="priority_stop" x="289.30" y="764.24" incLanes="2061_0 2061_1 947_0 947_1 947_2 :946_w1_0" intLanes=":946_0_0 :946_2_0 :946_c0_0" shape="296.57,770.70 298.25,760.44 297.37,760.15 297.01,759.91 296.71,759.60 296.46,759.22 296.26,758.79 283.47,763.41 285.80,766.65 287.73,767.97 290.17,769.08 293.11,769.99">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="100" foes="100" cont="1"/>
        <request index="2" response="001" foes="011" cont="0"/>
    </junction>
    <junction id="95" type="traffic_light" x="699.01" y="302.69" incLanes="-836_0 -836_1 -836_2 -802_0 -802_1 96_0 96_1 -800_0 -800_1 :95_w1_0 :95_w2_0 :95_w3_0 :95_w0_0" intLanes=":95_16_0 :95_1_0 :95_1_1 :95_17_0 :95_18_0 :95_5_0 :95_5_1 :95_19_0 :95_20_0 :95_9_0 :95_9_1 :95_21_0 :95_22_0 :95_13_0 :95_13_1 :95_23_0 :95_c0_0 :95_c1_0 :95_c2_0 :95_c3_0" shape="705.60,316.15 713.96,301.58 711.93,300.35 710.32,299.23 709.13,298.24 708.37,297.35 708.03,296.58 708.11,295.92 695.89,289.95 694.58,292.40 693.26,294.42 691.92,296.01 690.57,297.17 689.21,297.90 687.83,298.20 688.71,311.78 689.76,311.92 690.06,312.16 690.22,312.51 690.23,312.97 690.10,313.55 703.07,317.67 703.70,316.38 704.10,316.03 704.55,315.88 705.05,315.92">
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
    <junction id="950" type="dead_end" x="170.42" y="770.35" incLanes="951_0 951_1" intLanes="" shape="170.42,770.35 173.70,774.38 170.42,770.35"/>
    <junction id="956" type="priority_stop" x="208.61" y="571.89" incLanes="957_0 957_1 1368_0 1368_1 1368_2 -1481_0 -1481_1 :956_w1_0 :956_w2_0 :956_w0_0" intLanes=":956_0_0 :956_1_0 :956_7_0 :956_3_0 :956_3_1 :956_5_0 :956_6_0 :956_c0_0 :956_c1_0 :956_c2_0" shape="207.32,581.64 216.79,577.35 216.61,576.21 216.73,575.56 216.99,574.84 217.39,574.05 217.93,573.21 206.77,565.44 206.13,566.12 205.75,566.35 205.34,566.52 204.90,566.62 204.41,566.65 204.29,580.25 205.70,580.42 206.25,580.61 206.71,580.88 207.06,581.22">
        <request index="0" response="1000011000" foes="1010011000" cont="0"/>
        <request index="1" response="0101111000" foes="0111111000" cont="0"/>
        <request index="2" response="0010000000" foes="0111000000" cont="1"/>
        <request index="3" response="1000000000" foes="1101000011" cont="0"/>
        <request index="4" response="1000000000" foes="1101000011" cont="0"/>
        <request index="5" response="0100000000" foes="1100000010" cont="0"/>
        <request index="6" response="0010011100" foes="1010011110" cont="0"/>
        <request index="7" response="0000000011" foes="0001000111" cont="0"/>
        <request index="8" response="0000011100" foes="0000111110" cont="0"/>
        <request index="9" response="0001100000" foes="0001111001" cont="0"/>
    </junction>

    <junction id=":1_15_0" type="internal" x="509.64" y="481.06" incLanes=":1_0_0" intLanes=":1_5_0 :1_10_0 :1_c0_0 :1_c3_0"/>
    <junction id=":1_16_0" type="internal" x="515.98" y="477.98" incLanes=":1_3_0 -5_1" intLanes=":1_5_0 :1_6_0 :1_7_0 :1_8_0 :1_8_1 :1_13_0 :1_14_0 :1_c0_0 :1_c1_0"/>
    <junction id=":1_17_0" type="internal" x="520.84" y="473.06" incLanes=":1_4_0" intLanes=":1_8_0 :1_8_1 :1_14_0 :1_c0_0 :1_c1_0"/>
    <junction id=":1_18_0" type="internal" x="508.76" y="480.81" incLanes=":1_5_0" intLanes=":1_0_0 :1_1_0 :1_1_1 :1_3_0 :1_8_0 :1_8_1 :1_10_0 :1_14_0 :1_c1_0 :1_c3_0"/>
    <junction id=":1_19_0" type="internal" x="518.77" y="467.19" incLanes=":1_6_0 -7_1 -7_2" intLanes=":1_1_0 :1_1_1 :1_3_0 :1_8_0 :1_8_1 :1_10_0 :1_11_0 :1_11_1 :1_13_0 :1_c1_0 :1_c2_0"/>
    <junction id=":1_20_0" type="internal" x="517.40" y="464.38" incLanes=":1_7_0" intLanes=":1_3_0 :1_13_0 :1_c1_0 :1_c2_0"/>
    <junction id=":1_21_0" type="internal" x="509.24" y="468.44" incLanes=":1_10_0 -3_1 -3_2" intLanes=":1_0_0 :1_1_0 :1_1_1 :1_5_0 :1_6_0 :1_13_0 :1_14_0 :1_c2_0 :1_c3_0"/>
    <junction id=":1_22_0" type="internal" x="517.69" y="464.93" incLanes=":1_13_0" intLanes=":1_1_0 :1_1_1 :1_3_0 :1_6_0 :1_7_0 :1_8_0 :1_8_1 :1_10_0 :1_c1_0 :1_c3_0"/>
    <junction id=":1_23_0" type="internal" x="509.99" y="474.95" incLanes=":1_14_0 -27_1" intLanes=":1_1_0 :1_1_1 :1_3_0 :1_4_0 :1_5_0 :1_8_0 :1_8_1 :1_10_0 :1_c0_0 :1_c3_0"/>
    <junction id=":1165_14_0" type="internal" x="811.96" y="781.62" incLanes=":1165_0_0" intLanes=":1165_5_0 :1165_5_1 :1165_10_0 :1165_c0_0 :1165_c3_0"/>
    <junction id=":1165_15_0" type="internal" x="812.77" y="777.67" incLanes=":1165_3_0 1166_1" intLanes=":1165_5_0 :1165_5_1 :1165_7_0 :1165_8_0 :1165_9_0 :1165_12_0 :1165_13_0 :1165_c0_0 :1165_c1_0"/>
    <junction id=":1165_16_0" type="internal" x="817.34" y="777.20" incLanes=":1165_4_0" intLanes=":1165_9_0 :1165_13_0 :1165_c0_0 :1165_c1_0"/>
    <junction id=":1165_17_0" type="internal" x="810.80" y="781.28" incLanes=":1165_5_0" intLanes=":1165_0_0 :1165_1_0 :1165_1_1 :1165_3_0 :1165_9_0 :1165_10_0 :1165_13_0 :1165_c1_0 :1165_c3_0"/>
    <junction id=":1165_17_1" type="internal" x="807.72" y="780.38" incLanes=":1165_5_1" intLanes=":1165_0_0 :1165_1_0 :1165_1_1 :1165_3_0 :1165_9_0 :1165_10_0 :1165_13_0 :1165_c1_0 :1165_c3_0"/>
    <junction id=":1165_18_0" type="internal" x="811.65" y="772.29" incLanes=":1165_7_0 -1599_1" intLanes=":1165_1_0 :1165_1_1 :1165_3_0 :1165_9_0 :1165_10_0 :1165_11_0 :1165_12_0 :1165_c1_0 :1165_c2_0"/>
    <junction id=":1165_19_0" type="internal" x="813.35" y="767.83" incLanes=":1165_8_0" intLanes=":1165_3_0 :1165_12_0 :1165_c1_0 :1165_c2_0"/>
    <junction id=":1165_20_0" type="internal" x="803.21" y="771.57" incLanes=":1165_10_0 -1669_1" intLanes=":1165_0_0 :1165_1_0 :1165_1_1 :1165_5_0 :1165_5_1 :1165_7_0 :1165_12_0 :1165_13_0 :1165_c2_0 :1165_c3_0"/>
    <junction id=":1165_21_0" type="internal" x="799.97" y="777.79" incLanes=":1165_11_0" intLanes=":1165_1_0 :1165_1_1 :1165_7_0 :1165_c2_0 :1165_c3_0"/>
    <junction id=":1165_22_0" type="internal" x="813.67" y="768.39" incLanes=":1165_12_0" intLanes=":1165_1_0 :1165_1_1 :1165_3_0 :1165_7_0 :1165_8_0 :1165_9_0 :1165_10_0 :1165_c1_0 :1165_c3_0"/>
    <junction id=":1165_23_0" type="internal" x="805.62" y="778.76" incLanes=":1165_13_0 -1607_1 -1607_2" intLanes=":1165_1_0 :1165_1_1 :1165_3_0 :1165_4_0 :1165_5_0 :1165_5_1 :1165_9_0 :1165_10_0 :1165_c0_0 :1165_c3_0"/>
    <junction id=":1179_7_0" type="internal" x="658.28" y="811.83" incLanes=":1179_2_0 -1677_1" intLanes=":1179_4_0 :1179_6_0 :1179_c0_0 :1179_c1_0"/>
    <junction id=":1179_8_0" type="internal" x="650.62" y="822.12" incLanes=":1179_5_0" intLanes=":1179_c1_0 :1179_c2_0"/>
    <junction id=":1310_3_0" type="internal" x="823.99" y="606.20" incLanes=":1310_1_1" intLanes=":1310_c0_0"/>
    <junction id=":1360_7_0" type="internal" x="670.54" y="205.16" incLanes=":1360_1_0 -1885_1 -1885_2" intLanes=":1360_3_0 :1360_4_0 :1360_5_0 :1360_5_1 :1360_c0_0 :1360_c1_0"/>
    <junction id=":1360_8_0" type="internal" x="671.45" y="199.07" incLanes=":1360_2_0" intLanes=":1360_5_0 :1360_5_1 :1360_c0_0 :1360_c1_0"/>
    <junction id=":1360_9_0" type="internal" x="656.61" y="202.75" incLanes=":1360_3_0" intLanes=":1360_0_0 :1360_1_0 :1360_5_0 :1360_5_1 :1360_c1_0 :1360_c2_0"/>
    <junction id=":1360_10_0" type="internal" x="660.31" y="195.09" incLanes=":1360_4_0" intLanes=":1360_1_0 :1360_c1_0 :1360_c2_0"/>
    <junction id=":1364_14_0" type="internal" x="819.04" y="149.38" incLanes=":1364_0_0" intLanes=":1364_5_0 :1364_5_1 :1364_10_0 :1364_c0_0 :1364_c3_0"/>
    <junction id=":1364_15_0" type="internal" x="822.78" y="143.11" incLanes=":1364_3_0 -2344_1" intLanes=":1364_5_0 :1364_5_1 :1364_7_0 :1364_8_0 :1364_9_0 :1364_12_0 :1364_13_0 :1364_c0_0 :1364_c1_0"/>
    <junction id=":1364_16_0" type="internal" x="826.42" y="144.54" incLanes=":1364_4_0" intLanes=":1364_9_0 :1364_13_0 :1364_c0_0 :1364_c1_0"/>
    <junction id=":1364_17_0" type="internal" x="824.97" y="139.93" incLanes=":1364_7_0 1365_1" intLanes=":1364_1_0 :1364_1_1 :1364_3_0 :1364_9_0 :1364_10_0 :1364_11_0 :1364_12_0 :1364_c1_0 :1364_c2_0"/>
    <junction id=":1364_18_0" type="internal" x="825.10" y="135.85" incLanes=":1364_8_0" intLanes=":1364_3_0 :1364_12_0 :1364_c1_0 :1364_c2_0"/>
    <junction id=":1364_19_0" type="internal" x="819.39" y="136.75" incLanes=":1364_10_0 -2354_1 -2354_2" intLanes=":1364_0_0 :1364_1_0 :1364_1_1 :1364_5_0 :1364_5_1 :1364_7_0 :1364_12_0 :1364_13_0 :1364_c2_0 :1364_c3_0"/>
    <junction id=":1364_20_0" type="internal" x="813.94" y="141.96" incLanes=":1364_11_0" intLanes=":1364_1_0 :1364_1_1 :1364_7_0 :1364_c2_0 :1364_c3_0"/>
    <junction id=":1364_21_0" type="internal" x="815.25" y="143.46" incLanes=":1364_13_0 -2368_1" intLanes=":1364_1_0 :1364_1_1 :1364_3_0 :1364_4_0 :1364_5_0 :1364_5_1 :1364_9_0 :1364_10_0 :1364_c0_0 :1364_c3_0"/>
    <junction id=":1480_13_0" type="internal" x="86.41" y="577.44" incLanes=":1480_0_0" intLanes=":1480_4_0 :1480_4_1 :1480_9_0 :1480_c0_0 :1480_c3_0"/>
    <junction id=":1480_14_0" type="internal" x="88.23" y="577.10" incLanes=":1480_2_0 -2059_1" intLanes=":1480_4_0 :1480_4_1 :1480_6_0 :1480_7_0 :1480_8_0 :1480_11_0 :1480_12_0 :1480_c0_0 :1480_c1_0"/>
    <junction id=":1480_15_0" type="internal" x="92.30" y="577.96" incLanes=":1480_3_0" intLanes=":1480_8_0 :1480_12_0 :1480_c0_0 :1480_c1_0"/>
    <junction id=":1480_16_0" type="internal" x="90.55" y="570.66" incLanes=":1480_6_0 -2053_1" intLanes=":1480_1_0 :1480_2_0 :1480_8_0 :1480_9_0 :1480_10_0 :1480_11_0 :1480_c1_0 :1480_c2_0"/>
    <junction id=":1480_17_0" type="internal" x="93.22" y="568.31" incLanes=":1480_7_0" intLanes=":1480_2_0 :1480_11_0 :1480_c1_0 :1480_c2_0"/>
    <junction id=":1480_18_0" type="internal" x="89.91" y="567.06" incLanes=":1480_9_0 -2055_1" intLanes=":1480_0_0 :1480_1_0 :1480_4_0 :1480_4_1 :1480_6_0 :1480_11_0 :1480_12_0 :1480_c2_0 :1480_c3_0"/>
    <junction id=":1480_19_0" type="internal" x="86.27" y="564.99" incLanes=":1480_10_0" intLanes=":1480_1_0 :1480_6_0 :1480_c2_0 :1480_c3_0"/>
    <junction id=":1480_20_0" type="internal" x="85.12" y="569.93" incLanes=":1480_12_0 1481_1 1481_2" intLanes=":1480_1_0 :1480_2_0 :1480_3_0 :1480_4_0 :1480_4_1 :1480_8_0 :1480_9_0 :1480_c0_0 :1480_c3_0"/>
    <junction id=":1676_2_0" type="internal" x="655.07" y="885.44" incLanes=":1676_1_0" intLanes=":1676_c0_0"/>
    <junction id=":1940_14_0" type="internal" x="654.70" y="125.88" incLanes=":1940_0_0" intLanes=":1940_5_0 :1940_9_0 :1940_c0_0 :1940_c3_0"/>
    <junction id=":1940_15_0" type="internal" x="657.75" y="126.17" incLanes=":1940_3_0 -2313_1" intLanes=":1940_5_0 :1940_6_0 :1940_7_0 :1940_8_0 :1940_11_0 :1940_11_1 :1940_13_0 :1940_c0_0 :1940_c1_0"/>
    <junction id=":1940_16_0" type="internal" x="662.50" y="126.26" incLanes=":1940_4_0" intLanes=":1940_8_0 :1940_13_0 :1940_c0_0 :1940_c1_0"/>
    <junction id=":1940_17_0" type="internal" x="665.07" y="118.83" incLanes=":1940_6_0 -2305_1 -2305_2" intLanes=":1940_1_0 :1940_1_1 :1940_3_0 :1940_8_0 :1940_9_0 :1940_10_0 :1940_11_0 :1940_11_1 :1940_c1_0 :1940_c2_0"/>
    <junction id=":1940_18_0" type="internal" x="662.13" y="112.73" incLanes=":1940_7_0" intLanes=":1940_3_0 :1940_11_0 :1940_11_1 :1940_c1_0 :1940_c2_0"/>
    <junction id=":1940_19_0" type="internal" x="658.73" y="114.86" incLanes=":1940_9_0 1941_1" intLanes=":1940_0_0 :1940_1_0 :1940_1_1 :1940_5_0 :1940_6_0 :1940_11_0 :1940_11_1 :1940_13_0 :1940_c2_0 :1940_c3_0"/>
    <junction id=":1940_20_0" type="internal" x="652.54" y="112.38" incLanes=":1940_10_0" intLanes=":1940_1_0 :1940_1_1 :1940_6_0 :1940_c2_0 :1940_c3_0"/>
    <junction id=":1940_21_0" type="internal" x="654.56" y="122.28" incLanes=":1940_13_0 -2343_1" intLanes=":1940_1_0 :1940_1_1 :1940_3_0 :1940_4_0 :1940_5_0 :1940_8_0 :1940_9_0 :1940_c0_0 :1940_c3_0"/>
    <junction id=":2_6_0" type="internal" x="583.70" y="528.27" incLanes=":2_2_0" intLanes=":2_5_0 :2_c0_0 :2_c1_0"/>
    <junction id=":210_14_0" type="internal" x="366.71" y="536.33" incLanes=":210_0_0" intLanes=":210_4_0 :210_10_0 :210_c0_0 :210_c3_0"/>
    <junction id=":210_15_0" type="internal" x="381.77" y="530.53" incLanes=":210_2_0" intLanes=":210_4_0 :210_5_0 :210_5_1 :210_7_0 :210_8_0 :210_8_1 :210_12_0 :210_13_0 :210_c0_0 :210_c1_0"/>
    <junction id=":210_16_0" type="internal" x="377.14" y="538.21" incLanes=":210_3_0" intLanes=":210_8_0 :210_8_1 :210_13_0 :210_c0_0 :210_c1_0"/>
    <junction id=":210_17_0" type="internal" x="364.84" y="533.29" incLanes=":210_4_0" intLanes=":210_0_0 :210_1_0 :210_2_0 :210_8_0 :210_8_1 :210_10_0 :210_13_0 :210_c1_0 :210_c3_0"/>
    <junction id=":210_18_0" type="internal" x="383.15" y="527.32" incLanes=":210_7_0" intLanes=":210_2_0 :210_12_0 :210_c1_0 :210_c2_0"/>
    <junction id=":210_19_0" type="internal" x="364.17" y="532.19" incLanes=":210_10_0" intLanes=":210_0_0 :210_1_0 :210_4_0 :210_5_0 :210_5_1 :210_12_0 :210_13_0 :210_c2_0 :210_c3_0"/>
    <junction id=":210_20_0" type="internal" x="363.53" y="527.54" incLanes=":210_11_0" intLanes=":210_1_0 :210_5_0 :210_5_1 :210_c2_0 :210_c3_0"/>
    <junction id=":210_21_0" type="internal" x="381.85" y="530.35" incLanes=":210_12_0" intLanes=":210_1_0 :210_2_0 :210_5_0 :210_5_1 :210_7_0 :210_8_0 :210_8_1 :210_10_0 :210_c1_0 :210_c3_0"/>
    <junction id=":210_22_0" type="internal" x="372.52" y="538.55" incLanes=":210_13_0" intLanes=":210_1_0 :210_2_0 :210_3_0 :210_4_0 :210_8_0 :210_8_1 :210_10_0 :210_c0_0 :210_c3_0"/>
    <junction id=":220_14_0" type="internal" x="321.09" y="444.57" incLanes=":220_0_0" intLanes=":220_5_0 :220_5_1 :220_10_0 :220_c0_0 :220_c3_0"/>
    <junction id=":220_15_0" type="internal" x="313.57" y="431.08" incLanes=":220_1_0" intLanes=":220_5_0 :220_5_1 :220_7_0 :220_10_0 :220_11_0 :220_12_0 :220_13_0 :220_c0_0 :220_c2_0"/>
    <junction id=":220_16_0" type="internal" x="333.71" y="439.58" incLanes=":220_3_0" intLanes=":220_9_0 :220_13_0 :220_c0_0 :220_c1_0"/>
    <junction id=":220_16_1" type="internal" x="330.84" y="440.96" incLanes=":220_3_1" intLanes=":220_9_0 :220_13_0 :220_c0_0 :220_c1_0"/>
    <junction id=":220_17_0" type="internal" x="313.85" y="430.21" incLanes=":220_7_0" intLanes=":220_1_0 :220_2_0 :220_9_0 :220_10_0 :220_11_0 :220_12_0 :220_c1_0 :220_c2_0"/>
    <junction id=":220_18_0" type="internal" x="320.96" y="427.69" incLanes=":220_8_0" intLanes=":220_2_0 :220_12_0 :220_c1_0 :220_c2_0"/>
    <junction id=":220_19_0" type="internal" x="330.54" y="441.11" incLanes=":220_9_0" intLanes=":220_2_0 :220_3_0 :220_3_1 :220_5_0 :220_5_1 :220_7_0 :220_12_0 :220_13_0 :220_c0_0 :220_c2_0"/>
    <junction id=":220_20_0" type="internal" x="317.92" y="441.51" incLanes=":220_10_0" intLanes=":220_0_0 :220_1_0 :220_5_0 :220_5_1 :220_7_0 :220_12_0 :220_13_0 :220_c2_0 :220_c3_0"/>
    <junction id=":220_21_0" type="internal" x="312.43" y="434.56" incLanes=":220_11_0" intLanes=":220_1_0 :220_7_0 :220_c2_0 :220_c3_0"/>
    <junction id=":220_22_0" type="internal" x="330.35" y="441.20" incLanes=":220_13_0" intLanes=":220_1_0 :220_2_0 :220_3_0 :220_3_1 :220_5_0 :220_5_1 :220_9_0 :220_10_0 :220_c0_0 :220_c3_0"/>
    <junction id=":236_7_0" type="internal" x="407.32" y="260.46" incLanes=":236_0_0" intLanes=":236_4_0 :236_c0_0 :236_c2_0"/>
    <junction id=":236_8_0" type="internal" x="404.17" y="252.29" incLanes=":236_4_0 272_1" intLanes=":236_0_0 :236_1_0 :236_6_0 :236_c1_0 :236_c2_0"/>
    <junction id=":26_3_0" type="internal" x="615.08" y="411.48" incLanes=":26_2_0" intLanes=":26_c0_0"/>
    <junction id=":266_7_0" type="internal" x="380.38" y="649.03" incLanes=":266_0_0" intLanes=":266_4_0 :266_c0_0 :266_c2_0"/>
    <junction id=":266_8_0" type="internal" x="377.69" y="641.51" incLanes=":266_1_0" intLanes=":266_4_0 :266_5_0 :266_6_0 :266_c0_0 :266_c1_0"/>
    <junction id=":266_9_0" type="internal" x="384.29" y="641.30" incLanes=":266_2_0" intLanes=":266_6_0 :266_c0_0 :266_c1_0"/>
    <junction id=":266_9_1" type="internal" x="382.34" y="644.61" incLanes=":266_2_1" intLanes=":266_6_0 :266_c0_0 :266_c1_0"/>
    <junction id=":266_10_0" type="internal" x="379.10" y="645.98" incLanes=":266_4_0" intLanes=":266_0_0 :266_1_0 :266_6_0 :266_c1_0 :266_c2_0"/>
    <junction id=":266_11_0" type="internal" x="375.78" y="641.65" incLanes=":266_5_0" intLanes=":266_1_0 :266_c1_0 :266_c2_0"/>
    <junction id=":266_12_0" type="internal" x="381.50" y="646.03" incLanes=":266_6_0" intLanes=":266_1_0 :266_2_0 :266_2_1 :266_4_0 :266_c0_0 :266_c2_0"/>
    <junction id=":281_2_0" type="internal" x="236.12" y="400.51" incLanes=":281_1_0" intLanes=":281_c0_0"/>
    <junction id=":29_20_0" type="internal" x="571.11" y="319.96" incLanes=":29_0_0" intLanes=":29_5_0 :29_10_0 :29_15_0 :29_c0_0 :29_c4_0"/>
    <junction id=":29_21_0" type="internal" x="564.26" y="308.21" incLanes=":29_1_0" intLanes=":29_5_0 :29_6_0 :29_10_0 :29_11_0 :29_15_0 :29_16_0 :29_17_0 :29_18_0 :29_19_0 :29_c0_0 :29_c3_0"/>
    <junction id=":29_22_0" type="internal" x="575.95" y="316.87" incLanes=":29_3_0 -40_1" intLanes=":29_5_0 :29_6_0 :29_7_0 :29_8_0 :29_9_0 :29_13_0 :29_14_0 :29_18_0 :29_19_0 :29_c0_0 :29_c1_0"/>
    <junction id=":29_23_0" type="internal" x="580.16" y="317.78" incLanes=":29_4_0" intLanes=":29_9_0 :29_14_0 :29_19_0 :29_c0_0 :29_c1_0"/>
    <junction id=":29_24_0" type="internal" x="570.81" y="319.58" incLanes=":29_5_0" intLanes=":29_0_0 :29_1_0 :29_2_0 :29_3_0 :29_9_0 :29_10_0 :29_14_0 :29_15_0 :29_19_0 :29_c1_0 :29_c4_0"/>
    <junction id=":29_25_0" type="internal" x="578.90" y="310.85" incLanes=":29_7_0 -62_1" intLanes=":29_2_0 :29_3_0 :29_9_0 :29_10_0 :29_11_0 :29_12_0 :29_13_0 :29_17_0 :29_18_0 :29_c1_0 :29_c2_0"/>
    <junction id=":29_26_0" type="internal" x="580.50" y="307.84" incLanes=":29_8_0" intLanes=":29_3_0 :29_13_0 :29_18_0 :29_c1_0 :29_c2_0"/>
    <junction id=":29_27_0" type="internal" x="576.18" y="305.59" incLanes=":29_10_0 -38_1" intLanes=":29_0_0 :29_1_0 :29_2_0 :29_5_0 :29_6_0 :29_7_0 :29_13_0 :29_14_0 :29_15_0 :29_18_0 :29_19_0 :29_c2_0 :29_c4_0"/>
    <junction id=":29_28_0" type="internal" x="576.44" y="302.11" incLanes=":29_11_0 -38_1" intLanes=":29_1_0 :29_2_0 :29_6_0 :29_7_0 :29_13_0 :29_14_0 :29_15_0 :29_16_0 :29_17_0 :29_c2_0 :29_c3_0"/>
    <junction id=":29_29_0" type="internal" x="571.56" y="302.03" incLanes=":29_12_0" intLanes=":29_2_0 :29_7_0 :29_17_0 :29_c2_0 :29_c3_0"/>
    <junction id=":29_30_0" type="internal" x="573.39" y="310.56" incLanes=":29_14_0 -96_1" intLanes=":29_2_0 :29_3_0 :29_4_0 :29_5_0 :29_6_0 :29_9_0 :29_10_0 :29_11_0 :29_17_0 :29_18_0 :29_19_0 :29_c0_0 :29_c3_0"/>
    <junction id=":29_31_0" type="internal" x="568.29" y="307.63" incLanes=":29_15_0 -96_1" intLanes=":29_0_0 :29_1_0 :29_5_0 :29_6_0 :29_10_0 :29_11_0 :29_17_0 :29_18_0 :29_19_0 :29_c3_0 :29_c4_0"/>
    <junction id=":29_32_0" type="internal" x="563.91" y="308.96" incLanes=":29_16_0" intLanes=":29_1_0 :29_6_0 :29_11_0 :29_c3_0 :29_c4_0"/>
    <junction id=":29_33_0" type="internal" x="573.32" y="302.29" incLanes=":29_17_0" intLanes=":29_1_0 :29_2_0 :29_6_0 :29_7_0 :29_11_0 :29_12_0 :29_13_0 :29_14_0 :29_15_0 :29_c2_0 :29_c4_0"/>
    <junction id=":29_34_0" type="internal" x="578.61" y="318.46" incLanes=":29_19_0" intLanes=":29_1_0 :29_2_0 :29_3_0 :29_4_0 :29_5_0 :29_9_0 :29_10_0 :29_14_0 :29_15_0 :29_c0_0 :29_c4_0"/>
    <junction id=":31_8_0" type="internal" x="338.69" y="369.07" incLanes=":31_0_0" intLanes=":31_4_0 :31_4_1 :31_c0_0 :31_c2_0"/>
    <junction id=":31_8_1" type="internal" x="334.82" y="368.61" incLanes=":31_0_1" intLanes=":31_4_0 :31_4_1 :31_c0_0 :31_c2_0"/>
    <junction id=":365_15_0" type="internal" x="324.84" y="251.36" incLanes=":365_0_0" intLanes=":365_4_0 :365_4_1 :365_10_0 :365_c0_0 :365_c3_0"/>
    <junction id=":365_16_0" type="internal" x="329.07" y="245.30" incLanes=":365_2_0 -389_1 -389_2" intLanes=":365_4_0 :365_4_1 :365_6_0 :365_7_0 :365_8_0 :365_8_1 :365_12_0 :365_12_1 :365_14_0 :365_c0_0 :365_c1_0"/>
    <junction id=":365_17_0" type="internal" x="330.13" y="237.80" incLanes=":365_3_0" intLanes=":365_8_0 :365_8_1 :365_14_0 :365_c0_0 :365_c1_0"/>
    <junction id=":365_18_0" type="internal" x="324.79" y="236.38" incLanes=":365_6_0 -401_1" intLanes=":365_1_0 :365_2_0 :365_8_0 :365_8_1 :365_10_0 :365_11_0 :365_12_0 :365_12_1 :365_c1_0 :365_c2_0"/>
    <junction id=":365_19_0" type="internal" x="317.88" y="235.35" incLanes=":365_7_0" intLanes=":365_2_0 :365_12_0 :365_12_1 :365_c1_0 :365_c2_0"/>
    <junction id=":365_20_0" type="internal" x="317.86" y="241.54" incLanes=":365_10_0 366_1" intLanes=":365_0_0 :365_1_0 :365_4_0 :365_4_1 :365_6_0 :365_12_0 :365_12_1 :365_14_0 :365_c2_0 :365_c3_0"/>
    <junction id=":365_21_0" type="internal" x="315.20" y="243.93" incLanes=":365_11_0" intLanes=":365_1_0 :365_6_0 :365_c2_0 :365_c3_0"/>
    <junction id=":365_22_0" type="internal" x="320.11" y="247.47" incLanes=":365_14_0 -381_1 -381_2" intLanes=":365_1_0 :365_2_0 :365_3_0 :365_4_0 :365_4_1 :365_8_0 :365_8_1 :365_10_0 :365_c0_0 :365_c3_0"/>
    <junction id=":4_15_0" type="internal" x="467.46" y="406.65" incLanes=":4_0_0" intLanes=":4_5_0 :4_5_1 :4_10_0 :4_c0_0 :4_c3_0"/>
    <junction id=":4_16_0" type="internal" x="458.15" y="396.38" incLanes=":4_1_0" intLanes=":4_5_0 :4_5_1 :4_7_0 :4_10_0 :4_11_0 :4_12_0 :4_12_1 :4_14_0 :4_c0_0 :4_c2_0"/>
    <junction id=":4_16_1" type="internal" x="458.90" y="393.27" incLanes=":4_1_1" intLanes=":4_5_0 :4_5_1 :4_7_0 :4_10_0 :4_11_0 :4_12_0 :4_12_1 :4_14_0 :4_c0_0 :4_c2_0"/>
    <junction id=":4_17_0" type="internal" x="473.44" y="404.16" incLanes=":4_3_0 -32_1" intLanes=":4_5_0 :4_5_1 :4_7_0 :4_8_0 :4_9_0 :4_12_0 :4_12_1 :4_14_0 :4_c0_0 :4_c1_0"/>
    <junction id=":4_18_0" type="internal" x="476.58" y="403.33" incLanes=":4_4_0" intLanes=":4_9_0 :4_14_0 :4_c0_0 :4_c1_0"/>
    <junction id=":4_19_0" type="internal" x="472.45" y="392.75" incLanes=":4_7_0 -34_1 -34_2" intLanes=":4_1_0 :4_1_1 :4_3_0 :4_9_0 :4_10_0 :4_11_0 :4_12_0 :4_12_1 :4_c1_0 :4_c2_0"/>
    <junction id=":4_20_0" type="internal" x="467.48" y="388.48" incLanes=":4_8_0" intLanes=":4_3_0 :4_12_0 :4_12_1 :4_c1_0 :4_c2_0"/>
    <junction id=":4_21_0" type="internal" x="476.04" y="403.61" incLanes=":4_9_0" intLanes=":4_3_0 :4_4_0 :4_5_0 :4_5_1 :4_7_0 :4_12_0 :4_12_1 :4_14_0 :4_c0_0 :4_c2_0"/>
    <junction id=":4_22_0" type="internal" x="462.77" y="391.94" incLanes=":4_10_0 5_1 5_2" intLanes=":4_0_0 :4_1_0 :4_1_1 :4_5_0 :4_5_1 :4_7_0 :4_12_0 :4_12_1 :4_14_0 :4_c2_0 :4_c3_0"/>
    <junction id=":4_23_0" type="internal" x="457.93" y="397.28" incLanes=":4_11_0" intLanes=":4_1_0 :4_1_1 :4_7_0 :4_c2_0 :4_c3_0"/>
    <junction id=":4_24_0" type="internal" x="462.14" y="402.37" incLanes=":4_14_0 -30_1 -30_2" intLanes=":4_1_0 :4_1_1 :4_3_0 :4_4_0 :4_5_0 :4_5_1 :4_9_0 :4_10_0 :4_c0_0 :4_c3_0"/>
    <junction id=":407_6_0" type="internal" x="531.21" y="604.90" incLanes=":407_0_0" intLanes=":407_3_0 :407_c0_0 :407_c2_0"/>
    <junction id=":407_7_0" type="internal" x="535.82" y="594.44" incLanes=":407_1_0" intLanes=":407_3_0 :407_4_0 :407_5_0 :407_c0_0 :407_c1_0"/>
    <junction id=":407_8_0" type="internal" x="537.93" y="598.04" incLanes=":407_2_0" intLanes=":407_5_0 :407_c0_0 :407_c1_0"/>
    <junction id=":407_9_0" type="internal" x="529.92" y="600.42" incLanes=":407_5_0 408_1" intLanes=":407_1_0 :407_2_0 :407_3_0 :407_c0_0 :407_c2_0"/>
    <junction id=":411_6_0" type="internal" x="721.14" y="512.49" incLanes=":411_1_0 412_1" intLanes=":411_3_0 :411_4_0 :411_5_0 :411_c0_0 :411_c1_0"/>
    <junction id=":411_7_0" type="internal" x="711.48" y="508.24" incLanes=":411_4_0" intLanes=":411_1_0 :411_c1_0 :411_c2_0"/>
    <junction id=":434_9_0" type="internal" x="587.04" y="660.66" incLanes=":434_6_0" intLanes=":434_1_0 :434_1_1 :434_c1_0 :434_c2_0"/>
    <junction id=":6_4_0" type="internal" x="476.43" y="565.02" incLanes=":6_2_0" intLanes=":6_c0_0"/>
    <junction id=":6_4_1" type="internal" x="480.18" y="566.08" incLanes=":6_2_1" intLanes=":6_c0_0"/>
    <junction id=":61_7_0" type="internal" x="492.04" y="273.63" incLanes=":61_1_0 -272_1 -272_2" intLanes=":61_3_0 :61_5_0 :61_5_1 :61_c0_0 :61_c1_0"/>
    <junction id=":61_8_0" type="internal" x="486.36" y="263.91" incLanes=":61_4_0" intLanes=":61_c1_0 :61_c2_0"/>
    <junction id=":663_14_0" type="internal" x="261.63" y="699.74" incLanes=":663_0_0" intLanes=":663_4_0 :663_9_0 :663_c0_0 :663_c3_0"/>
    <junction id=":663_15_0" type="internal" x="264.96" y="699.89" incLanes=":663_2_0 -957_1" intLanes=":663_4_0 :663_5_0 :663_6_0 :663_7_0 :663_7_1 :663_11_0 :663_11_1 :663_13_0 :663_c0_0 :663_c1_0"/>
    <junction id=":663_16_0" type="internal" x="270.85" y="697.44" incLanes=":663_3_0" intLanes=":663_7_0 :663_7_1 :663_13_0 :663_c0_0 :663_c1_0"/>
    <junction id=":663_17_0" type="internal" x="269.33" y="693.01" incLanes=":663_5_0 -951_1 -951_2" intLanes=":663_1_0 :663_2_0 :663_7_0 :663_7_1 :663_9_0 :663_10_0 :663_11_0 :663_11_1 :663_c1_0 :663_c2_0"/>
    <junction id=":663_18_0" type="internal" x="267.68" y="687.06" incLanes=":663_6_0" intLanes=":663_2_0 :663_11_0 :663_11_1 :663_c1_0 :663_c2_0"/>
    <junction id=":663_19_0" type="internal" x="262.80" y="689.78" incLanes=":663_9_0 -947_1" intLanes=":663_0_0 :663_1_0 :663_4_0 :663_5_0 :663_11_0 :663_11_1 :663_13_0 :663_c2_0 :663_c3_0"/>
    <junction id=":663_20_0" type="internal" x="258.58" y="689.84" incLanes=":663_10_0" intLanes=":663_1_0 :663_5_0 :663_c2_0 :663_c3_0"/>
    <junction id=":663_21_0" type="internal" x="259.95" y="696.37" incLanes=":663_13_0 664_1" intLanes=":663_1_0 :663_2_0 :663_3_0 :663_4_0 :663_7_0 :663_7_1 :663_9_0 :663_c0_0 :663_c3_0"/>
    <junction id=":669_14_0" type="internal" x="480.83" y="720.26" incLanes=":669_0_0" intLanes=":669_4_0 :669_4_1 :669_9_0 :669_c0_0 :669_c3_0"/>
    <junction id=":669_15_0" type="internal" x="476.92" y="706.25" incLanes=":669_1_0" intLanes=":669_4_0 :669_4_1 :669_6_0 :669_9_0 :669_10_0 :669_11_0 :669_11_1 :669_13_0 :669_c0_0 :669_c2_0"/>
    <junction id=":669_16_0" type="internal" x="486.95" y="718.20" incLanes=":669_2_0 670_1" intLanes=":669_4_0 :669_4_1 :669_6_0 :669_7_0 :669_8_0 :669_11_0 :669_11_1 :669_13_0 :669_c0_0 :669_c1_0"/>
    <junction id=":669_17_0" type="internal" x="490.28" y="719.17" incLanes=":669_3_0" intLanes=":669_8_0 :669_13_0 :669_c0_0 :669_c1_0"/>
    <junction id=":669_18_0" type="internal" x="489.51" y="708.80" incLanes=":669_6_0 -1495_1 -1495_2" intLanes=":669_1_0 :669_2_0 :669_8_0 :669_9_0 :669_10_0 :669_11_0 :669_11_1 :669_c1_0 :669_c2_0"/>
    <junction id=":669_19_0" type="internal" x="486.78" y="702.16" incLanes=":669_7_0" intLanes=":669_2_0 :669_11_0 :669_11_1 :669_c1_0 :669_c2_0"/>
    <junction id=":669_20_0" type="internal" x="489.86" y="719.27" incLanes=":669_8_0" intLanes=":669_2_0 :669_3_0 :669_4_0 :669_4_1 :669_6_0 :669_11_0 :669_11_1 :669_13_0 :669_c0_0 :669_c2_0"/>
    <junction id=":669_21_0" type="internal" x="481.78" y="708.71" incLanes=":669_9_0 -1485_1" intLanes=":669_0_0 :669_1_0 :669_4_0 :669_4_1 :669_6_0 :669_11_0 :669_11_1 :669_13_0 :669_c2_0 :669_c3_0"/>
    <junction id=":669_22_0" type="internal" x="476.23" y="707.41" incLanes=":669_10_0" intLanes=":669_1_0 :669_6_0 :669_c2_0 :669_c3_0"/>
    <junction id=":669_23_0" type="internal" x="476.99" y="714.57" incLanes=":669_13_0 674_1" intLanes=":669_1_0 :669_2_0 :669_3_0 :669_4_0 :669_4_1 :669_8_0 :669_9_0 :669_c0_0 :669_c3_0"/>
    <junction id=":681_14_0" type="internal" x="698.62" y="747.40" incLanes=":681_0_0" intLanes=":681_4_0 :681_9_0 :681_c0_0 :681_c3_0"/>
    <junction id=":681_15_0" type="internal" x="701.91" y="742.92" incLanes=":681_2_0 682_1 682_2" intLanes=":681_4_0 :681_5_0 :681_6_0 :681_7_0 :681_7_1 :681_11_0 :681_11_1 :681_13_0 :681_c0_0 :681_c1_0"/>
    <junction id=":681_16_0" type="internal" x="703.29" y="735.14" incLanes=":681_3_0" intLanes=":681_7_0 :681_7_1 :681_13_0 :681_c0_0 :681_c1_0"/>
    <junction id=":681_17_0" type="internal" x="701.86" y="731.65" incLanes=":681_5_0 -1180_1 -1180_2" intLanes=":681_1_0 :681_2_0 :681_7_0 :681_7_1 :681_9_0 :681_10_0 :681_11_0 :681_11_1 :681_c1_0 :681_c2_0"/>
    <junction id=":681_18_0" type="internal" x="695.40" y="729.33" incLanes=":681_6_0" intLanes=":681_2_0 :681_11_0 :681_11_1 :681_c1_0 :681_c2_0"/>
    <junction id=":681_19_0" type="internal" x="695.85" y="740.20" incLanes=":681_9_0 -1166_1" intLanes=":681_0_0 :681_1_0 :681_4_0 :681_5_0 :681_11_0 :681_11_1 :681_13_0 :681_c2_0 :681_c3_0"/>
    <junction id=":681_20_0" type="internal" x="688.77" y="736.39" incLanes=":681_10_0" intLanes=":681_1_0 :681_5_0 :681_c2_0 :681_c3_0"/>
    <junction id=":681_21_0" type="internal" x="695.36" y="744.58" incLanes=":681_13_0 -1204_1" intLanes=":681_1_0 :681_2_0 :681_3_0 :681_4_0 :681_7_0 :681_7_1 :681_9_0 :681_c0_0 :681_c3_0"/>
    <junction id=":695_14_0" type="internal" x="785.45" y="485.40" incLanes=":695_0_0" intLanes=":695_5_0 :695_5_1 :695_10_0 :695_c0_0 :695_c3_0"/>
    <junction id=":695_15_0" type="internal" x="791.20" y="481.88" incLanes=":695_3_0 -1307_1" intLanes=":695_5_0 :695_5_1 :695_7_0 :695_8_0 :695_9_0 :695_12_0 :695_13_0 :695_c0_0 :695_c1_0"/>
    <junction id=":695_16_0" type="internal" x="794.36" y="483.60" incLanes=":695_4_0" intLanes=":695_9_0 :695_13_0 :695_c0_0 :695_c1_0"/>
    <junction id=":695_17_0" type="internal" x="795.67" y="476.84" incLanes=":695_7_0 696_1" intLanes=":695_1_0 :695_1_1 :695_3_0 :695_9_0 :695_10_0 :695_11_0 :695_12_0 :695_c1_0 :695_c2_0"/>
    <junction id=":695_18_0" type="internal" x="798.22" y="473.42" incLanes=":695_8_0" intLanes=":695_3_0 :695_12_0 :695_c1_0 :695_c2_0"/>
    <junction id=":695_19_0" type="internal" x="792.40" y="471.68" incLanes=":695_10_0 -1311_1 -1311_2" intLanes=":695_0_0 :695_1_0 :695_1_1 :695_5_0 :695_5_1 :695_7_0 :695_12_0 :695_13_0 :695_c2_0 :695_c3_0"/>
    <junction id=":695_20_0" type="internal" x="786.43" y="469.25" incLanes=":695_11_0" intLanes=":695_1_0 :695_1_1 :695_7_0 :695_c2_0 :695_c3_0"/>
    <junction id=":695_21_0" type="internal" x="784.03" y="478.49" incLanes=":695_13_0 -1357_1" intLanes=":695_1_0 :695_1_1 :695_3_0 :695_4_0 :695_5_0 :695_5_1 :695_9_0 :695_10_0 :695_c0_0 :695_c3_0"/>
    <junction id=":801_6_0" type="internal" x="749.06" y="205.33" incLanes=":801_1_0 802_2" intLanes=":801_3_0 :801_5_0 :801_c0_0 :801_c1_0"/>
    <junction id=":801_7_0" type="internal" x="742.18" y="216.83" incLanes=":801_3_0" intLanes=":801_0_0 :801_1_0 :801_5_0 :801_c1_0 :801_c2_0"/>
    <junction id=":801_8_0" type="internal" x="734.88" y="212.00" incLanes=":801_4_0" intLanes=":801_c1_0 :801_c2_0"/>
    <junction id=":835_4_0" type="internal" x="815.65" y="372.72" incLanes=":835_2_1" intLanes=":835_c0_0"/>
    <junction id=":946_2_0" type="internal" x="293.96" y="761.89" incLanes=":946_1_0" intLanes=":946_c0_0"/>
    <junction id=":95_16_0" type="internal" x="701.79" y="313.07" incLanes=":95_0_0" intLanes=":95_5_0 :95_5_1 :95_11_0 :95_c0_0 :95_c3_0"/>
    <junction id=":95_17_0" type="internal" x="705.05" y="307.34" incLanes=":95_3_0 96_1" intLanes=":95_5_0 :95_5_1 :95_7_0 :95_8_0 :95_9_0 :95_9_1 :95_13_0 :95_13_1 :95_15_0 :95_c0_0 :95_c1_0"/>
    <junction id=":95_18_0" type="internal" x="708.83" y="302.47" incLanes=":95_4_0" intLanes=":95_9_0 :95_9_1 :95_15_0 :95_c0_0 :95_c1_0"/>
    <junction id=":95_19_0" type="internal" x="702.02" y="298.71" incLanes=":95_7_0 -800_1" intLanes=":95_1_0 :95_1_1 :95_3_0 :95_9_0 :95_9_1 :95_11_0 :95_12_0 :95_13_0 :95_13_1 :95_c1_0 :95_c2_0"/>
    <junction id=":95_20_0" type="internal" x="697.12" y="295.00" incLanes=":95_8_0" intLanes=":95_3_0 :95_13_0 :95_13_1 :95_c1_0 :95_c2_0"/>
    <junction id=":95_21_0" type="internal" x="693.31" y="302.32" incLanes=":95_11_0 -836_1 -836_2" intLanes=":95_0_0 :95_1_0 :95_1_1 :95_5_0 :95_5_1 :95_7_0 :95_13_0 :95_13_1 :95_15_0 :95_c2_0 :95_c3_0"/>
    <junction id=":95_22_0" type="internal" x="692.55" y="309.05" incLanes=":95_12_0" intLanes=":95_1_0 :95_1_1 :95_7_0 :95_c2_0 :95_c3_0"/>
    <junction id=":95_23_0" type="internal" x="695.82" y="309.85" incLanes=":95_15_0 -802_1" intLanes=":95_1_0 :95_1_1 :95_3_0 :95_4_0 :95_5_0 :95_5_1 :95_9_0 :95_9_1 :95_11_0 :95_c0_0 :95_c3_0"/>
    <junction id=":956_7_0" type="internal" x="213.34" y="574.52" incLanes=":956_2_0" intLanes=":956_6_0 :956_c0_0 :956_c1_0"/>

    <connection from="-1166" to="1180" fromLane="1" toLane="1" via=":681_0_0" tl="681" linkIndex="0" dir="r" state="o"/>
    <connection from="-1166" to="-682" fromLane="1" toLane="1" via=":681_1_0" tl="681" linkIndex="1" dir="s" state="o"/>
    <connection from="-1166" to="1204" fromLane="2" toLane="2" via=":681_2_0" tl="681" linkIndex="2" dir="l" state="o"/>
    <connection from="-1180" to="-682" fromLane="1" toLane="1" via=":681_10_0" tl="681" linkIndex="10" dir="r" state="o"/>
    <connection from="-1180" to="1204" fromLane="1" toLane="1" via=":681_11_0" tl="681" linkIndex="11" dir="s" state="o"/>
    <connection from="-1180" to="1204" fromLane="2" toLane="2" via=":681_11_1" tl="681" linkIndex="12" dir="s" state="o"/>
    <connection from="-1180" to="1166" fromLane="2" toLane="2" via=":681_13_0" tl="681" linkIndex="13" dir="l" state="o"/>
    <connection from="-1204" to="1166" fromLane="1" toLane="1" via=":681_3_0" tl="681" linkIndex="3" dir="r" state="o"/>
    <connection from="-1204" to="1180" fromLane="1" toLane="1" via=":681_4_0" tl="681" linkIndex="4" dir="s" state="o"/>
    <connection from="-1204" to="-682" fromLane="1" toLane="1" via=":681_5_0" tl="681" linkIndex="5" dir="l" state="o"/>
    <connection from="-1307" to="1357" fromLane="1" toLane="1" via=":695_8_0" tl="695" linkIndex="8" dir="r" state="o"/>
    <connection from="-1307" to="1311" fromLane="1" toLane="1" via=":695_9_0" tl="695" linkIndex="9" dir="s" state="o"/>
    <connection from="-1307" to="-696" fromLane="2" toLane="2" via=":695_10_0" tl="695" linkIndex="10" dir="l" state="o"/>
    <connection from="-1311" to="-696" fromLane="1" toLane="1" via=":695_0_0" tl="695" linkIndex="0" dir="r" state="o"/>
    <connection from="-1311" to="1307" fromLane="1" toLane="1" via=":695_1_0" tl="695" linkIndex="1" dir="s" state="o"/>
    <connection from="-1311" to="1307" fromLane="2" toLane="2" via=":695_1_1" tl="695" linkIndex="2" dir="s" state="o"/>
    <connection from="-1311" to="1357" fromLane="2" toLane="1" via=":695_3_0" tl="695" linkIndex="3" dir="l" state="o"/>
    <connection from="-1357" to="1311" fromLane="1" toLane="1" via=":695_4_0" tl="695" linkIndex="4" dir="r" state="o"/>
    <connection from="-1357" to="-696" fromLane="1" toLane="1" via=":695_5_0" tl="695" linkIndex="5" dir="s" state="o"/>
    <connection from="-1357" to="-696" fromLane="1" toLane="2" via=":695_5_1" tl="695" linkIndex="6" dir="s" state="o"/>
    <connection from="-1357" to="1307" fromLane="1" toLane="2" via=":695_7_0" tl="695" linkIndex="7" dir="l" state="o"/>
    <connection from="-1361" to="1365" fromLane="1" toLane="1" via=":801_2_0" tl="801" linkIndex="2" dir="s" state="o"/>
    <connection from="-1361" to="-802" fromLane="2" toLane="1" via=":801_3_0" tl="801" linkIndex="3" dir="l" state="o"/>
    <connection from="-1365" to="-802" fromLane="1" toLane="1" via=":801_0_0" tl="801" linkIndex="0" dir="s" state="o"/>
    <connection from="-1365" to="1361" fromLane="2" toLane="2" via=":801_1_0" tl="801" linkIndex="1" dir="L" state="o"/>
    <connection from="-1368" to="-364" fromLane="1" toLane="1" via=":363_2_0" dir="s" state="M"/>
    <connection from="-1368" to="-364" fromLane="1" toLane="2" via=":363_2_1" dir="s" state="M"/>
    <connection from="-1481" to="-1368" fromLane="1" toLane="1" via=":956_5_0" dir="r" state="s"/>
    <connection from="-1481" to="-957" fromLane="1" toLane="1" via=":956_6_0" dir="l" state="s"/>
    <connection from="-1485" to="1495" fromLane="1" toLane="1" via=":669_0_0" tl="669" linkIndex="0" dir="r" state="o"/>
    <connection from="-1485" to="-670" fromLane="1" toLane="1" via=":669_1_0" tl="669" linkIndex="1" dir="R" state="o"/>
    <connection from="-1485" to="-674" fromLane="2" toLane="2" via=":669_2_0" tl="669" linkIndex="2" dir="l" state="o"/>
    <connection from="-1495" to="-670" fromLane="1" toLane="1" via=":669_10_0" tl="669" linkIndex="10" dir="r" state="o"/>
    <connection from="-1495" to="-674" fromLane="1" toLane="1" via=":669_11_0" tl="669" linkIndex="11" dir="s" state="o"/>
    <connection from="-1495" to="-674" fromLane="2" toLane="2" via=":669_11_1" tl="669" linkIndex="12" dir="s" state="o"/>
    <connection from="-1495" to="1485" fromLane="2" toLane="1" via=":669_13_0" tl="669" linkIndex="13" dir="l" state="o"/>
    <connection from="-1599" to="-1166" fromLane="1" toLane="1" via=":1165_11_0" tl="1165" linkIndex="11" dir="r" state="o"/>
    <connection from="-1599" to="1607" fromLane="1" toLane="1" via=":1165_12_0" tl="1165" linkIndex="12" dir="L" state="o"/>
    <connection from="-1599" to="1669" fromLane="2" toLane="1" via=":1165_13_0" tl="1165" linkIndex="13" dir="l" state="o"/>
    <connection from="-1607" to="1669" fromLane="1" toLane="1" via=":1165_4_0" tl="1165" linkIndex="4" dir="r" state="o"/>
    <connection from="-1607" to="1599" fromLane="1" toLane="1" via=":1165_5_0" tl="1165" linkIndex="5" dir="R" state="o"/>
    <connection from="-1607" to="1599" fromLane="2" toLane="2" via=":1165_5_1" tl="1165" linkIndex="6" dir="R" state="o"/>
    <connection from="-1607" to="-1166" fromLane="2" toLane="2" via=":1165_7_0" tl="1165" linkIndex="7" dir="l" state="o"/>
    <connection from="-1669" to="1599" fromLane="1" toLane="1" via=":1165_0_0" tl="1165" linkIndex="0" dir="r" state="o"/>
    <connection from="-1669" to="-1166" fromLane="1" toLane="1" via=":1165_1_0" tl="1165" linkIndex="1" dir="s" state="o"/>
    <connection from="-1669" to="-1166" fromLane="1" toLane="2" via=":1165_1_1" tl="1165" linkIndex="2" dir="s" state="o"/>
    <connection from="-1669" to="1607" fromLane="1" toLane="1" via=":1165_3_0" tl="1165" linkIndex="3" dir="l" state="o"/>
    <connection from="-1671" to="-1180" fromLane="1" toLane="1" via=":1179_3_0" dir="r" state="s"/>
    <connection from="-1671" to="1677" fromLane="1" toLane="2" via=":1179_4_0" dir="l" state="s"/>
    <connection from="-1677" to="1671" fromLane="1" toLane="1" via=":1179_5_0" dir="r" state="m"/>
    <connection from="-1677" to="-1180" fromLane="1" toLane="2" via=":1179_6_0" dir="s" state="M"/>
    <connection from="-1885" to="1941" fromLane="1" toLane="1" via=":1360_4_0" tl="1360" linkIndex="4" dir="r" state="o"/>
    <connection from="-1885" to="-1361" fromLane="1" toLane="1" via=":1360_5_0" tl="1360" linkIndex="5" dir="s" state="o"/>
    <connection from="-1885" to="-1361" fromLane="2" toLane="2" via=":1360_5_1" tl="1360" linkIndex="6" dir="s" state="o"/>
    <connection from="-1941" to="-1361" fromLane="1" toLane="1" via=":1360_2_0" tl="1360" linkIndex="2" dir="r" state="o"/>
    <connection from="-1941" to="1885" fromLane="1" toLane="1" via=":1360_3_0" tl="1360" linkIndex="3" dir="l" state="o"/>
    <connection from="-2053" to="2059" fromLane="1" toLane="1" via=":1480_10_0" tl="1480" linkIndex="10" dir="r" state="o"/>
    <connection from="-2053" to="-1481" fromLane="1" toLane="1" via=":1480_11_0" tl="1480" linkIndex="11" dir="s" state="o"/>
    <connection from="-2053" to="2055" fromLane="2" toLane="1" via=":1480_12_0" tl="1480" linkIndex="12" dir="l" state="o"/>
    <connection from="-2055" to="2053" fromLane="1" toLane="1" via=":1480_0_0" tl="1480" linkIndex="0" dir="r" state="o"/>
    <connection from="-2055" to="2059" fromLane="1" toLane="1" via=":1480_1_0" tl="1480" linkIndex="1" dir="s" state="o"/>
    <connection from="-2055" to="-1481" fromLane="1" toLane="1" via=":1480_2_0" tl="1480" linkIndex="2" dir="l" state="o"/>
    <connection from="-2059" to="-1481" fromLane="1" toLane="1" via=":1480_7_0" tl="1480" linkIndex="7" dir="r" state="o"/>
    <connection from="-2059" to="2055" fromLane="1" toLane="1" via=":1480_8_0" tl="1480" linkIndex="8" dir="s" state="o"/>
    <connection from="-2059" to="2053" fromLane="1" toLane="2" via=":1480_9_0" tl="1480" linkIndex="9" dir="l" state="o"/>
    <connection from="-2061" to="-1495" fromLane="1" toLane="1" via=":1494_1_0" dir="r" state="s"/>
    <connection from="-2061" to="-1495" fromLane="1" toLane="2" via=":1494_1_1" dir="r" state="s"/>
    <connection from="-211" to="-7" fromLane="1" toLane="1" via=":6_2_0" dir="r" state="m"/>
    <connection from="-211" to="-7" fromLane="2" toLane="2" via=":6_2_1" dir="r" state="m"/>
    <connection from="-2168" to="-1677" fromLane="1" toLane="1" via=":1676_0_0" dir="l" state="M"/>
    <connection from="-2170" to="-1204" fromLane="1" toLane="1" via=":1203_0_0" dir="r" state="M"/>
    <connection from="-221" to="237" fromLane="1" toLane="1" via=":31_6_0" dir="s" state="s"/>
    <connection from="-221" to="-32" fromLane="1" toLane="1" via=":31_7_0" dir="l" state="s"/>
    <connection from="-2304" to="-62" fromLane="1" toLane="1" via=":61_2_0" dir="r" state="s"/>
    <connection from="-2304" to="272" fromLane="1" toLane="1" via=":61_3_0" dir="l" state="s"/>
    <connection from="-2305" to="2313" fromLane="1" toLane="1" via=":1940_10_0" tl="1940" linkIndex="10" dir="r" state="o"/>
    <connection from="-2305" to="2343" fromLane="1" toLane="1" via=":1940_11_0" tl="1940" linkIndex="11" dir="s" state="o"/>
    <connection from="-2305" to="2343" fromLane="2" toLane="2" via=":1940_11_1" tl="1940" linkIndex="12" dir="s" state="o"/>
    <connection from="-2305" to="-1941" fromLane="2" toLane="1" via=":1940_13_0" tl="1940" linkIndex="13" dir="l" state="o"/>
    <connection from="-2313" to="2343" fromLane="1" toLane="1" via=":1940_7_0" tl="1940" linkIndex="7" dir="r" state="o"/>
    <connection from="-2313" to="-1941" fromLane="1" toLane="1" via=":1940_8_0" tl="1940" linkIndex="8" dir="s" state="o"/>
    <connection from="-2313" to="2305" fromLane="1" toLane="1" via=":1940_9_0" tl="1940" linkIndex="9" dir="l" state="o"/>
    <connection from="-2343" to="-1941" fromLane="1" toLane="1" via=":1940_4_0" tl="1940" linkIndex="4" dir="r" state="o"/>
    <connection from="-2343" to="2305" fromLane="1" toLane="1" via=":1940_5_0" tl="1940" linkIndex="5" dir="s" state="o"/>
    <connection from="-2343" to="2313" fromLane="2" toLane="2" via=":1940_6_0" tl="1940" linkIndex="6" dir="l" state="o"/>
    <connection from="-2344" to="2368" fromLane="1" toLane="1" via=":1364_8_0" tl="1364" linkIndex="8" dir="r" state="o"/>
    <connection from="-2344" to="2354" fromLane="1" toLane="1" via=":1364_9_0" tl="1364" linkIndex="9" dir="s" state="o"/>
    <connection from="-2344" to="-1365" fromLane="2" toLane="2" via=":1364_10_0" tl="1364" linkIndex="10" dir="l" state="o"/>
    <connection from="-2354" to="-1365" fromLane="1" toLane="1" via=":1364_0_0" tl="1364" linkIndex="0" dir="r" state="o"/>
    <connection from="-2354" to="2344" fromLane="1" toLane="1" via=":1364_1_0" tl="1364" linkIndex="1" dir="s" state="o"/>
    <connection from="-2354" to="2344" fromLane="2" toLane="2" via=":1364_1_1" tl="1364" linkIndex="2" dir="s" state="o"/>
    <connection from="-2354" to="2368" fromLane="2" toLane="1" via=":1364_3_0" tl="1364" linkIndex="3" dir="l" state="o"/>
    <connection from="-2368" to="2354" fromLane="1" toLane="1" via=":1364_4_0" tl="1364" linkIndex="4" dir="r" state="o"/>
    <connection from="-2368" to="-1365" fromLane="1" toLane="1" via=":1364_5_0" tl="1364" linkIndex="5" dir="s" state="o"/>
    <connection from="-2368" to="-1365" fromLane="1" toLane="2" via=":1364_5_1" tl="1364" linkIndex="6" dir="s" state="o"/>
    <connection from="-2368" to="2344" fromLane="1" toLane="2" via=":1364_7_0" tl="1364" linkIndex="7" dir="l" state="o"/>
    <connection from="-237" to="-32" fromLane="1" toLane="1" via=":31_3_0" dir="r" state="s"/>
    <connection from="-237" to="221" fromLane="1" toLane="1" via=":31_4_0" dir="s" state="s"/>
    <connection from="-237" to="221" fromLane="1" toLane="2" via=":31_4_1" dir="s" state="s"/>
    <connection from="-239" to="-211" fromLane="1" toLane="1" via=":210_7_0" tl="210" linkIndex="7" dir="R" state="o"/>
    <connection from="-239" to="267" fromLane="1" toLane="1" via=":210_8_0" tl="210" linkIndex="8" dir="s" state="o"/>
    <connection from="-239" to="267" fromLane="2" toLane="2" via=":210_8_1" tl="210" linkIndex="9" dir="s" state="o"/>
    <connection from="-239" to="241" fromLane="2" toLane="2" via=":210_10_0" tl="210" linkIndex="10" dir="l" state="o"/>
    <connection from="-241" to="239" fromLane="1" toLane="1" via=":210_11_0" tl="210" linkIndex="11" dir="r" state="o"/>
    <connection from="-241" to="-211" fromLane="1" toLane="2" via=":210_12_0" tl="210" linkIndex="12" dir="L" state="o"/>
    <connection from="-241" to="267" fromLane="1" toLane="2" via=":210_13_0" tl="210" linkIndex="13" dir="l" state="o"/>
    <connection from="-267" to="241" fromLane="1" toLane="1" via=":210_0_0" tl="210" linkIndex="0" dir="r" state="o"/>
    <connection from="-267" to="239" fromLane="1" toLane="2" via=":210_1_0" tl="210" linkIndex="1" dir="s" state="o"/>
    <connection from="-267" to="-211" fromLane="1" toLane="2" via=":210_2_0" tl="210" linkIndex="2" dir="l" state="o"/>
    <connection from="-27" to="3" fromLane="1" toLane="1" via=":1_4_0" tl="1" linkIndex="4" dir="r" state="o"/>
    <connection from="-27" to="7" fromLane="1" toLane="1" via=":1_5_0" tl="1" linkIndex="5" dir="R" state="o"/>
    <connection from="-27" to="5" fromLane="2" toLane="2" via=":1_6_0" tl="1" linkIndex="6" dir="l" state="o"/>
    <connection from="-272" to="2304" fromLane="1" toLane="1" via=":61_4_0" dir="r" state="m"/>
    <connection from="-272" to="-62" fromLane="1" toLane="1" via=":61_5_0" dir="s" state="M"/>
    <connection from="-272" to="-62" fromLane="2" toLane="2" via=":61_5_1" dir="s" state="M"/>
    <connection from="-282" to="-221" fromLane="1" toLane="1" via=":220_8_0" tl="220" linkIndex="8" dir="r" state="o"/>
    <connection from="-282" to="-239" fromLane="1" toLane="2" via=":220_9_0" tl="220" linkIndex="9" dir="L" state="o"/>
    <connection from="-282" to="364" fromLane="1" toLane="2" via=":220_10_0" tl="220" linkIndex="10" dir="l" state="o"/>
    <connection from="-3" to="7" fromLane="1" toLane="1" via=":1_0_0" tl="1" linkIndex="0" dir="r" state="o"/>
    <connection from="-3" to="5" fromLane="1" toLane="1" via=":1_1_0" tl="1" linkIndex="1" dir="s" state="o"/>
    <connection from="-3" to="5" fromLane="2" toLane="2" via=":1_1_1" tl="1" linkIndex="2" dir="s" state="o"/>
    <connection from="-3" to="27" fromLane="2" toLane="1" via=":1_3_0" tl="1" linkIndex="3" dir="l" state="o"/>
    <connection from="-30" to="-5" fromLane="1" toLane="1" via=":4_4_0" tl="4" linkIndex="4" dir="r" state="o"/>
    <connection from="-30" to="34" fromLane="1" toLane="1" via=":4_5_0" tl="4" linkIndex="5" dir="s" state="o"/>
    <connection from="-30" to="34" fromLane="2" toLane="2" via=":4_5_1" tl="4" linkIndex="6" dir="s" state="o"/>
    <connection from="-30" to="32" fromLane="2" toLane="2" via=":4_7_0" tl="4" linkIndex="7" dir="l" state="o"/>
    <connection from="-32" to="30" fromLane="1" toLane="1" via=":4_8_0" tl="4" linkIndex="8" dir="r" state="o"/>
    <connection from="-32" to="-5" fromLane="1" toLane="1" via=":4_9_0" tl="4" linkIndex="9" dir="L" state="o"/>
    <connection from="-32" to="34" fromLane="1" toLane="2" via=":4_10_0" tl="4" linkIndex="10" dir="l" state="o"/>
    <connection from="-34" to="32" fromLane="1" toLane="1" via=":4_11_0" tl="4" linkIndex="11" dir="r" state="o"/>
    <connection from="-34" to="30" fromLane="1" toLane="1" via=":4_12_0" tl="4" linkIndex="12" dir="s" state="o"/>
    <connection from="-34" to="30" fromLane="2" toLane="2" via=":4_12_1" tl="4" linkIndex="13" dir="s" state="o"/>
    <connection from="-34" to="-5" fromLane="2" toLane="1" via=":4_14_0" tl="4" linkIndex="14" dir="l" state="o"/>
    <connection from="-364" to="282" fromLane="1" toLane="1" via=":220_11_0" tl="220" linkIndex="11" dir="r" state="o"/>
    <connection from="-364" to="-221" fromLane="1" toLane="1" via=":220_12_0" tl="220" linkIndex="12" dir="s" state="o"/>
    <connection from="-364" to="-239" fromLane="2" toLane="2" via=":220_13_0" tl="220" linkIndex="13" dir="l" state="o"/>
    <connection from="-366" to="-272" fromLane="1" toLane="1" via=":236_2_0" dir="s" state="M"/>
    <connection from="-366" to="-272" fromLane="2" toLane="2" via=":236_2_1" dir="s" state="M"/>
    <connection from="-366" to="-237" fromLane="2" toLane="1" via=":236_4_0" dir="l" state="m"/>
    <connection from="-38" to="-30" fromLane="1" toLane="1" via=":29_0_0" tl="29" linkIndex="0" dir="r" state="o"/>
    <connection from="-38" to="62" fromLane="1" toLane="1" via=":29_1_0" tl="29" linkIndex="1" dir="R" state="o"/>
    <connection from="-38" to="40" fromLane="1" toLane="1" via=":29_2_0" tl="29" linkIndex="2" dir="s" state="o"/>
    <connection from="-38" to="96" fromLane="1" toLane="1" via=":29_3_0" tl="29" linkIndex="3" dir="l" state="o"/>
    <connection from="-381" to="-366" fromLane="1" toLane="1" via=":365_3_0" tl="365" linkIndex="3" dir="r" state="o"/>
    <connection from="-381" to="401" fromLane="1" toLane="1" via=":365_4_0" tl="365" linkIndex="4" dir="s" state="o"/>
    <connection from="-381" to="401" fromLane="2" toLane="2" via=":365_4_1" tl="365" linkIndex="5" dir="s" state="o"/>
    <connection from="-381" to="389" fromLane="2" toLane="1" via=":365_6_0" tl="365" linkIndex="6" dir="l" state="o"/>
    <connection from="-389" to="381" fromLane="1" toLane="1" via=":365_7_0" tl="365" linkIndex="7" dir="r" state="o"/>
    <connection from="-389" to="-366" fromLane="1" toLane="1" via=":365_8_0" tl="365" linkIndex="8" dir="s" state="o"/>
    <connection from="-389" to="-366" fromLane="2" toLane="2" via=":365_8_1" tl="365" linkIndex="9" dir="s" state="o"/>
    <connection from="-389" to="401" fromLane="2" toLane="2" via=":365_10_0" tl="365" linkIndex="10" dir="l" state="o"/>
    <connection from="-40" to="96" fromLane="1" toLane="1" via=":29_8_0" tl="29" linkIndex="8" dir="r" state="o"/>
    <connection from="-40" to="38" fromLane="1" toLane="1" via=":29_9_0" tl="29" linkIndex="9" dir="s" state="o"/>
    <connection from="-40" to="-30" fromLane="1" toLane="2" via=":29_10_0" tl="29" linkIndex="10" dir="L" state="o"/>
    <connection from="-40" to="62" fromLane="1" toLane="1" via=":29_11_0" tl="29" linkIndex="11" dir="l" state="o"/>
    <connection from="-401" to="389" fromLane="1" toLane="1" via=":365_11_0" tl="365" linkIndex="11" dir="r" state="o"/>
    <connection from="-401" to="381" fromLane="1" toLane="1" via=":365_12_0" tl="365" linkIndex="12" dir="s" state="o"/>
    <connection from="-401" to="381" fromLane="1" toLane="2" via=":365_12_1" tl="365" linkIndex="13" dir="s" state="o"/>
    <connection from="-401" to="-366" fromLane="1" toLane="2" via=":365_14_0" tl="365" linkIndex="14" dir="l" state="o"/>
    <connection from="-408" to="-3" fromLane="1" toLane="1" via=":2_4_0" dir="r" state="s"/>
    <connection from="-408" to="412" fromLane="1" toLane="1" via=":2_5_0" dir="l" state="s"/>
    <connection from="-412" to="408" fromLane="1" toLane="1" via=":2_0_0" dir="r" state="s"/>
    <connection from="-412" to="-3" fromLane="1" toLane="2" via=":2_1_0" dir="l" state="s"/>
    <connection from="-421" to="-401" fromLane="1" toLane="1" via=":400_2_0" dir="s" state="M"/>
    <connection from="-429" to="-408" fromLane="1" toLane="1" via=":407_4_0" tl="407" linkIndex="4" dir="s" state="o"/>
    <connection from="-429" to="435" fromLane="2" toLane="1" via=":407_5_0" tl="407" linkIndex="5" dir="l" state="o"/>
    <connection from="-435" to="429" fromLane="1" toLane="1" via=":407_0_0" tl="407" linkIndex="0" dir="r" state="o"/>
    <connection from="-435" to="-408" fromLane="2" toLane="1" via=":407_1_0" tl="407" linkIndex="1" dir="l" state="o"/>
    <connection from="-5" to="27" fromLane="1" toLane="1" via=":1_7_0" tl="1" linkIndex="7" dir="r" state="o"/>
    <connection from="-5" to="3" fromLane="1" toLane="1" via=":1_8_0" tl="1" linkIndex="8" dir="s" state="o"/>
    <connection from="-5" to="3" fromLane="1" toLane="2" via=":1_8_1" tl="1" linkIndex="9" dir="s" state="o"/>
    <connection from="-5" to="7" fromLane="1" toLane="1" via=":1_10_0" tl="1" linkIndex="10" dir="L" state="o"/>
    <connection from="-62" to="40" fromLane="1" toLane="1" via=":29_12_0" tl="29" linkIndex="12" dir="r" state="o"/>
    <connection from="-62" to="96" fromLane="1" toLane="1" via=":29_13_0" tl="29" linkIndex="13" dir="s" state="o"/>
    <connection from="-62" to="38" fromLane="2" toLane="1" via=":29_14_0" tl="29" linkIndex="14" dir="L" state="o"/>
    <connection from="-62" to="-30" fromLane="2" toLane="2" via=":29_15_0" tl="29" linkIndex="15" dir="l" state="o"/>
    <connection from="-664" to="-267" fromLane="1" toLane="1" via=":266_5_0" tl="266" linkIndex="5" dir="r" state="o"/>
    <connection from="-664" to="670" fromLane="2" toLane="2" via=":266_6_0" tl="266" linkIndex="6" dir="l" state="o"/>
    <connection from="-670" to="664" fromLane="1" toLane="1" via=":266_0_0" tl="266" linkIndex="0" dir="r" state="o"/>
    <connection from="-670" to="-267" fromLane="1" toLane="1" via=":266_1_0" tl="266" linkIndex="1" dir="l" state="o"/>
    <connection from="-674" to="-435" fromLane="1" toLane="1" via=":434_6_0" dir="r" state="m"/>
    <connection from="-674" to="682" fromLane="1" toLane="1" via=":434_7_0" dir="l" state="m"/>
    <connection from="-674" to="682" fromLane="2" toLane="2" via=":434_7_1" dir="l" state="m"/>
    <connection from="-682" to="674" fromLane="1" toLane="1" via=":434_0_0" dir="r" state="s"/>
    <connection from="-682" to="-435" fromLane="1" toLane="1" via=":434_1_0" dir="s" state="s"/>
    <connection from="-682" to="-435" fromLane="1" toLane="2" via=":434_1_1" dir="s" state="s"/>
    <connection from="-690" to="696" fromLane="1" toLane="1" via=":411_2_0" dir="r" state="s"/>
    <connection from="-690" to="-412" fromLane="1" toLane="1" via=":411_3_0" dir="l" state="s"/>
    <connection from="-696" to="-412" fromLane="1" toLane="1" via=":411_0_0" dir="s" state="M"/>
    <connection from="-696" to="690" fromLane="2" toLane="1" via=":411_1_0" dir="l" state="m"/>
    <connection from="-7" to="5" fromLane="1" toLane="1" via=":1_11_0" tl="1" linkIndex="11" dir="s" state="o"/>
    <connection from="-7" to="5" fromLane="2" toLane="2" via=":1_11_1" tl="1" linkIndex="12" dir="s" state="o"/>
    <connection from="-7" to="27" fromLane="2" toLane="1" via=":1_13_0" tl="1" linkIndex="13" dir="L" state="o"/>
    <connection from="-7" to="3" fromLane="2" toLane="2" via=":1_14_0" tl="1" linkIndex="14" dir="l" state="o"/>
    <connection from="-800" to="-96" fromLane="1" toLane="1" via=":95_12_0" tl="95" linkIndex="12" dir="r" state="o"/>
    <connection from="-800" to="802" fromLane="1" toLane="1" via=":95_13_0" tl="95" linkIndex="13" dir="s" state="o"/>
    <connection from="-800" to="802" fromLane="1" toLane="2" via=":95_13_1" tl="95" linkIndex="14" dir="s" state="o"/>
    <connection from="-800" to="836" fromLane="1" toLane="2" via=":95_15_0" tl="95" linkIndex="15" dir="l" state="o"/>
    <connection from="-802" to="836" fromLane="1" toLane="1" via=":95_4_0" tl="95" linkIndex="4" dir="r" state="o"/>
    <connection from="-802" to="800" fromLane="1" toLane="1" via=":95_5_0" tl="95" linkIndex="5" dir="s" state="o"/>
    <connection from="-802" to="800" fromLane="1" toLane="2" via=":95_5_1" tl="95" linkIndex="6" dir="s" state="o"/>
    <connection from="-802" to="-96" fromLane="1" toLane="2" via=":95_7_0" tl="95" linkIndex="7" dir="l" state="o"/>
    <connection from="-836" to="800" fromLane="1" toLane="1" via=":95_0_0" tl="95" linkIndex="0" dir="r" state="o"/>
    <connection from="-836" to="-96" fromLane="1" toLane="1" via=":95_1_0" tl="95" linkIndex="1" dir="s" state="o"/>
    <connection from="-836" to="-96" fromLane="2" toLane="2" via=":95_1_1" tl="95" linkIndex="2" dir="s" state="o"/>
    <connection from="-836" to="802" fromLane="2" toLane="2" via=":95_3_0" tl="95" linkIndex="3" dir="l" state="o"/>
    <connection from="-947" to="951" fromLane="1" toLane="1" via=":663_0_0" tl="663" linkIndex="0" dir="r" state="o"/>
    <connection from="-947" to="957" fromLane="1" toLane="1" via=":663_1_0" tl="663" linkIndex="1" dir="s" state="o"/>
    <connection from="-947" to="-664" fromLane="1" toLane="2" via=":663_2_0" tl="663" linkIndex="2" dir="l" state="o"/>
    <connection from="-951" to="957" fromLane="1" toLane="1" via=":663_10_0" tl="663" linkIndex="10" dir="r" state="o"/>
    <connection from="-951" to="-664" fromLane="1" toLane="1" via=":663_11_0" tl="663" linkIndex="11" dir="s" state="o"/>
    <connection from="-951" to="-664" fromLane="2" toLane="2" via=":663_11_1" tl="663" linkIndex="12" dir="s" state="o"/>
    <connection from="-951" to="947" fromLane="2" toLane="2" via=":663_13_0" tl="663" linkIndex="13" dir="l" state="o"/>
    <connection from="-957" to="-664" fromLane="1" toLane="1" via=":663_6_0" tl="663" linkIndex="6" dir="r" state="o"/>
    <connection from="-957" to="947" fromLane="1" toLane="1" via=":663_7_0" tl="663" linkIndex="7" dir="s" state="o"/>
    <connection from="-957" to="947" fromLane="1" toLane="2" via=":663_7_1" tl="663" linkIndex="8" dir="s" state="o"/>
    <connection from="-957" to="951" fromLane="1" toLane="1" via=":663_9_0" tl="663" linkIndex="9" dir="l" state="o"/>
    <connection from="-96" to="38" fromLane="1" toLane="1" via=":29_4_0" tl="29" linkIndex="4" dir="r" state="o"/>
    <connection from="-96" to="-30" fromLane="1" toLane="1" via=":29_5_0" tl="29" linkIndex="5" dir="R" state="o"/>
    <connection from="-96" to="62" fromLane="1" toLane="1" via=":29_6_0" tl="29" linkIndex="6" dir="s" state="o"/>
    <connection from="-96" to="40" fromLane="2" toLane="1" via=":29_7_0" tl="29" linkIndex="7" dir="l" state="o"/>
    <connection from="1166" to="1607" fromLane="1" toLane="1" via=":1165_8_0" tl="1165" linkIndex="8" dir="r" state="o"/>
    <connection from="1166" to="1669" fromLane="1" toLane="1" via=":1165_9_0" tl="1165" linkIndex="9" dir="s" state="o"/>
    <connection from="1166" to="1599" fromLane="2" toLane="2" via=":1165_10_0" tl="1165" linkIndex="10" dir="l" state="o"/>
    <connection from="1180" to="1677" fromLane="1" toLane="1" via=":1179_0_0" dir="s" state="M"/>
    <connection from="1180" to="1677" fromLane="1" toLane="2" via=":1179_0_1" dir="s" state="M"/>
    <connection from="1180" to="1671" fromLane="1" toLane="2" via=":1179_2_0" dir="l" state="m"/>
    <connection from="1204" to="2170" fromLane="1" toLane="1" via=":1203_1_0" dir="l" state="m"/>
    <connection from="1204" to="2170" fromLane="2" toLane="2" via=":1203_1_1" dir="l" state="m"/>
    <connection from="1307" to="-836" fromLane="1" toLane="1" via=":835_2_0" dir="r" state="m"/>
    <connection from="1307" to="-836" fromLane="2" toLane="2" via=":835_2_1" dir="r" state="m"/>
    <connection from="1311" to="-2170" fromLane="1" toLane="1" via=":1310_0_0" dir="l" state="M"/>
    <connection from="1361" to="1885" fromLane="1" toLane="1" via=":1360_0_0" tl="1360" linkIndex="0" dir="s" state="o"/>
    <connection from="1361" to="1941" fromLane="2" toLane="1" via=":1360_1_0" tl="1360" linkIndex="1" dir="l" state="o"/>
    <connection from="1365" to="2344" fromLane="1" toLane="1" via=":1364_11_0" tl="1364" linkIndex="11" dir="r" state="o"/>
    <connection from="1365" to="2368" fromLane="1" toLane="1" via=":1364_12_0" tl="1364" linkIndex="12" dir="s" state="o"/>
    <connection from="1365" to="2354" fromLane="1" toLane="1" via=":1364_13_0" tl="1364" linkIndex="13" dir="l" state="o"/>
    <connection from="1368" to="-957" fromLane="1" toLane="1" via=":956_2_0" dir="r" state="m"/>
    <connection from="1368" to="1481" fromLane="1" toLane="1" via=":956_3_0" dir="l" state="m"/>
    <connection from="1368" to="1481" fromLane="2" toLane="2" via=":956_3_1" dir="l" state="m"/>
    <connection from="1481" to="2055" fromLane="1" toLane="1" via=":1480_3_0" tl="1480" linkIndex="3" dir="r" state="o"/>
    <connection from="1481" to="2053" fromLane="1" toLane="1" via=":1480_4_0" tl="1480" linkIndex="4" dir="s" state="o"/>
    <connection from="1481" to="2053" fromLane="2" toLane="2" via=":1480_4_1" tl="1480" linkIndex="5" dir="s" state="o"/>
    <connection from="1481" to="2059" fromLane="2" toLane="1" via=":1480_6_0" tl="1480" linkIndex="6" dir="l" state="o"/>
    <connection from="1495" to="2061" fromLane="1" toLane="1" via=":1494_0_0" dir="l" state="M"/>
    <connection from="1599" to="-2168" fromLane="1" toLane="1" via=":1598_0_0" dir="l" state="M"/>
    <connection from="1677" to="2168" fromLane="1" toLane="1" via=":1676_1_0" dir="r" state="m"/>
    <connection from="1885" to="-40" fromLane="1" toLane="1" via=":39_0_0" dir="r" state="M"/>
    <connection from="1941" to="2305" fromLane="1" toLane="1" via=":1940_0_0" tl="1940" linkIndex="0" dir="r" state="o"/>
    <connection from="1941" to="2313" fromLane="1" toLane="1" via=":1940_1_0" tl="1940" linkIndex="1" dir="s" state="o"/>
    <connection from="1941" to="2313" fromLane="1" toLane="2" via=":1940_1_1" tl="1940" linkIndex="2" dir="s" state="o"/>
    <connection from="1941" to="2343" fromLane="1" toLane="2" via=":1940_3_0" tl="1940" linkIndex="3" dir="l" state="o"/>
    <connection from="2061" to="-947" fromLane="1" toLane="1" via=":946_0_0" dir="l" state="M"/>
    <connection from="211" to="267" fromLane="1" toLane="1" via=":210_3_0" tl="210" linkIndex="3" dir="r" state="o"/>
    <connection from="211" to="241" fromLane="1" toLane="2" via=":210_4_0" tl="210" linkIndex="4" dir="R" state="o"/>
    <connection from="211" to="239" fromLane="1" toLane="1" via=":210_5_0" tl="210" linkIndex="5" dir="s" state="o"/>
    <connection from="211" to="239" fromLane="2" toLane="2" via=":210_5_1" tl="210" linkIndex="6" dir="s" state="o"/>
    <connection from="2168" to="-1599" fromLane="1" toLane="1" via=":1598_1_0" dir="r" state="s"/>
    <connection from="2168" to="-1599" fromLane="1" toLane="2" via=":1598_1_1" dir="r" state="s"/>
    <connection from="2170" to="-1311" fromLane="1" toLane="1" via=":1310_1_0" dir="r" state="m"/>
    <connection from="2170" to="-1311" fromLane="2" toLane="2" via=":1310_1_1" dir="r" state="m"/>
    <connection from="221" to="-239" fromLane="1" toLane="1" via=":220_3_0" tl="220" linkIndex="3" dir="R" state="o"/>
    <connection from="221" to="-239" fromLane="2" toLane="2" via=":220_3_1" tl="220" linkIndex="4" dir="R" state="o"/>
    <connection from="221" to="364" fromLane="2" toLane="1" via=":220_5_0" tl="220" linkIndex="5" dir="s" state="o"/>
    <connection from="221" to="364" fromLane="2" toLane="2" via=":220_5_1" tl="220" linkIndex="6" dir="s" state="o"/>
    <connection from="221" to="282" fromLane="2" toLane="2" via=":220_7_0" tl="220" linkIndex="7" dir="l" state="o"/>
    <connection from="2304" to="-2305" fromLane="1" toLane="1" via=":2303_1_0" dir="l" state="m"/>
    <connection from="2304" to="-2305" fromLane="2" toLane="2" via=":2303_1_1" dir="l" state="m"/>
    <connection from="2305" to="-2304" fromLane="1" toLane="1" via=":2303_0_0" dir="r" state="M"/>
    <connection from="2343" to="-2344" fromLane="1" toLane="1" via=":2342_2_0" dir="l" state="m"/>
    <connection from="2343" to="-2344" fromLane="2" toLane="2" via=":2342_2_1" dir="l" state="m"/>
    <connection from="2344" to="-2343" fromLane="1" toLane="1" via=":2342_0_0" dir="r" state="M"/>
    <connection from="2344" to="-2343" fromLane="2" toLane="2" via=":2342_0_1" dir="r" state="M"/>
    <connection from="237" to="366" fromLane="1" toLane="1" via=":236_5_0" dir="r" state="s"/>
    <connection from="237" to="-272" fromLane="1" toLane="2" via=":236_6_0" dir="l" state="s"/>
    <connection from="239" to="364" fromLane="1" toLane="1" via=":220_0_0" tl="220" linkIndex="0" dir="r" state="o"/>
    <connection from="239" to="282" fromLane="1" toLane="2" via=":220_1_0" tl="220" linkIndex="1" dir="R" state="o"/>
    <connection from="239" to="-221" fromLane="2" toLane="1" via=":220_2_0" tl="220" linkIndex="2" dir="s" state="o"/>
    <connection from="267" to="670" fromLane="1" toLane="1" via=":266_2_0" tl="266" linkIndex="2" dir="r" state="o"/>
    <connection from="267" to="670" fromLane="2" toLane="2" via=":266_2_1" tl="266" linkIndex="3" dir="r" state="o"/>
    <connection from="267" to="664" fromLane="2" toLane="1" via=":266_4_0" tl="266" linkIndex="4" dir="l" state="o"/>
    <connection from="27" to="-38" fromLane="1" toLane="1" via=":26_2_0" dir="r" state="m"/>
    <connection from="272" to="-237" fromLane="1" toLane="1" via=":236_0_0" dir="r" state="m"/>
    <connection from="272" to="366" fromLane="1" toLane="1" via=":236_1_0" dir="s" state="M"/>
    <connection from="282" to="-421" fromLane="1" toLane="1" via=":281_0_0" dir="l" state="M"/>
    <connection from="3" to="412" fromLane="1" toLane="1" via=":2_2_0" dir="r" state="m"/>
    <connection from="3" to="408" fromLane="2" toLane="1" via=":2_3_0" dir="l" state="m"/>
    <connection from="30" to="62" fromLane="1" toLane="1" via=":29_16_0" tl="29" linkIndex="16" dir="r" state="o"/>
    <connection from="30" to="40" fromLane="1" toLane="1" via=":29_17_0" tl="29" linkIndex="17" dir="R" state="o"/>
    <connection from="30" to="96" fromLane="1" toLane="1" via=":29_18_0" tl="29" linkIndex="18" dir="s" state="o"/>
    <connection from="30" to="38" fromLane="2" toLane="1" via=":29_19_0" tl="29" linkIndex="19" dir="l" state="o"/>
    <connection from="32" to="221" fromLane="1" toLane="1" via=":31_0_0" dir="r" state="m"/>
    <connection from="32" to="221" fromLane="2" toLane="2" via=":31_0_1" dir="r" state="m"/>
    <connection from="32" to="237" fromLane="2" toLane="1" via=":31_2_0" dir="l" state="m"/>
    <connection from="364" to="1368" fromLane="1" toLane="1" via=":363_0_0" dir="s" state="M"/>
    <connection from="364" to="1368" fromLane="2" toLane="2" via=":363_0_1" dir="s" state="M"/>
    <connection from="366" to="401" fromLane="1" toLane="1" via=":365_0_0" tl="365" linkIndex="0" dir="r" state="o"/>
    <connection from="366" to="389" fromLane="1" toLane="1" via=":365_1_0" tl="365" linkIndex="1" dir="s" state="o"/>
    <connection from="366" to="381" fromLane="1" toLane="2" via=":365_2_0" tl="365" linkIndex="2" dir="l" state="o"/>
    <connection from="38" to="-27" fromLane="1" toLane="1" via=":26_0_0" dir="l" state="M"/>
    <connection from="38" to="-27" fromLane="1" toLane="2" via=":26_0_1" dir="l" state="M"/>
    <connection from="40" to="-1885" fromLane="1" toLane="1" via=":39_1_0" dir="l" state="m"/>
    <connection from="40" to="-1885" fromLane="1" toLane="2" via=":39_1_1" dir="l" state="m"/>
    <connection from="401" to="421" fromLane="1" toLane="1" via=":400_0_0" dir="s" state="M"/>
    <connection from="401" to="421" fromLane="2" toLane="2" via=":400_0_1" dir="s" state="M"/>
    <connection from="408" to="435" fromLane="1" toLane="1" via=":407_2_0" tl="407" linkIndex="2" dir="r" state="o"/>
    <connection from="408" to="429" fromLane="1" toLane="1" via=":407_3_0" tl="407" linkIndex="3" dir="s" state="o"/>
    <connection from="412" to="690" fromLane="1" toLane="1" via=":411_4_0" dir="r" state="m"/>
    <connection from="412" to="696" fromLane="1" toLane="2" via=":411_5_0" dir="s" state="M"/>
    <connection from="421" to="-282" fromLane="1" toLane="1" via=":281_1_0" dir="r" state="m"/>
    <connection from="435" to="682" fromLane="1" toLane="1" via=":434_3_0" dir="s" state="s"/>
    <connection from="435" to="682" fromLane="1" toLane="2" via=":434_3_1" dir="s" state="s"/>
    <connection from="435" to="674" fromLane="1" toLane="1" via=":434_5_0" dir="l" state="s"/>
    <connection from="5" to="34" fromLane="1" toLane="1" via=":4_0_0" tl="4" linkIndex="0" dir="r" state="o"/>
    <connection from="5" to="32" fromLane="1" toLane="1" via=":4_1_0" tl="4" linkIndex="1" dir="R" state="o"/>
    <connection from="5" to="32" fromLane="2" toLane="2" via=":4_1_1" tl="4" linkIndex="2" dir="R" state="o"/>
    <connection from="5" to="30" fromLane="2" toLane="2" via=":4_3_0" tl="4" linkIndex="3" dir="l" state="o"/>
    <connection from="62" to="272" fromLane="1" toLane="1" via=":61_0_0" dir="s" state="M"/>
    <connection from="62" to="2304" fromLane="1" toLane="2" via=":61_1_0" dir="l" state="m"/>
    <connection from="664" to="947" fromLane="1" toLane="1" via=":663_3_0" tl="663" linkIndex="3" dir="r" state="o"/>
    <connection from="664" to="951" fromLane="1" toLane="1" via=":663_4_0" tl="663" linkIndex="4" dir="s" state="o"/>
    <connection from="664" to="957" fromLane="1" toLane="1" via=":663_5_0" tl="663" linkIndex="5" dir="l" state="o"/>
    <connection from="670" to="-674" fromLane="1" toLane="1" via=":669_7_0" tl="669" linkIndex="7" dir="r" state="o"/>
    <connection from="670" to="1485" fromLane="1" toLane="1" via=":669_8_0" tl="669" linkIndex="8" dir="L" state="o"/>
    <connection from="670" to="1495" fromLane="2" toLane="2" via=":669_9_0" tl="669" linkIndex="9" dir="l" state="o"/>
    <connection from="674" to="1485" fromLane="1" toLane="1" via=":669_3_0" tl="669" linkIndex="3" dir="r" state="o"/>
    <connection from="674" to="1495" fromLane="1" toLane="1" via=":669_4_0" tl="669" linkIndex="4" dir="s" state="o"/>
    <connection from="674" to="1495" fromLane="1" toLane="2" via=":669_4_1" tl="669" linkIndex="5" dir="s" state="o"/>
    <connection from="674" to="-670" fromLane="1" toLane="1" via=":669_6_0" tl="669" linkIndex="6" dir="l" state="o"/>
    <connection from="682" to="1204" fromLane="1" toLane="1" via=":681_6_0" tl="681" linkIndex="6" dir="r" state="o"/>
    <connection from="682" to="1166" fromLane="1" toLane="1" via=":681_7_0" tl="681" linkIndex="7" dir="s" state="o"/>
    <connection from="682" to="1166" fromLane="2" toLane="2" via=":681_7_1" tl="681" linkIndex="8" dir="s" state="o"/>
    <connection from="682" to="1180" fromLane="2" toLane="1" via=":681_9_0" tl="681" linkIndex="9" dir="l" state="o"/>
    <connection from="690" to="-800" fromLane="1" toLane="1" via=":689_0_0" dir="s" state="M"/>
    <connection from="696" to="1307" fromLane="1" toLane="1" via=":695_11_0" tl="695" linkIndex="11" dir="r" state="o"/>
    <connection from="696" to="1357" fromLane="1" toLane="1" via=":695_12_0" tl="695" linkIndex="12" dir="s" state="o"/>
    <connection from="696" to="1311" fromLane="2" toLane="1" via=":695_13_0" tl="695" linkIndex="13" dir="l" state="o"/>
    <connection from="7" to="211" fromLane="1" toLane="1" via=":6_0_0" dir="l" state="M"/>
    <connection from="7" to="211" fromLane="1" toLane="2" via=":6_0_1" dir="l" state="M"/>
    <connection from="800" to="-690" fromLane="1" toLane="1" via=":689_1_0" dir="s" state="M"/>
    <connection from="802" to="1361" fromLane="1" toLane="1" via=":801_4_0" tl="801" linkIndex="4" dir="r" state="o"/>
    <connection from="802" to="1365" fromLane="2" toLane="1" via=":801_5_0" tl="801" linkIndex="5" dir="s" state="o"/>
    <connection from="836" to="-1307" fromLane="1" toLane="1" via=":835_0_0" dir="l" state="M"/>
    <connection from="836" to="-1307" fromLane="2" toLane="2" via=":835_0_1" dir="l" state="M"/>
    <connection from="947" to="-2061" fromLane="1" toLane="1" via=":946_1_0" dir="r" state="m"/>
    <connection from="957" to="1481" fromLane="1" toLane="1" via=":956_0_0" dir="r" state="s"/>
    <connection from="957" to="-1368" fromLane="1" toLane="1" via=":956_1_0" dir="l" state="s"/>
    <connection from="96" to="802" fromLane="1" toLane="1" via=":95_8_0" tl="95" linkIndex="8" dir="r" state="o"/>
    <connection from="96" to="836" fromLane="1" toLane="1" via=":95_9_0" tl="95" linkIndex="9" dir="s" state="o"/>
    <connection from="96" to="836" fromLane="1" toLane="2" via=":95_9_1" tl="95" linkIndex="10" dir="s" state="o"/>
    <connection from="96" to="800" fromLane="1" toLane="2" via=":95_11_0" tl="95" linkIndex="11" dir="l" state="o"/>

    <connection from=":1_0" to="7" fromLane="0" toLane="1" via=":1_15_0" dir="r" state="m"/>
    <connection from=":1_15" to="7" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":1_1" to="5" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1_1" to="5" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1_3" to="27" fromLane="0" toLane="1" via=":1_16_0" dir="l" state="m"/>
    <connection from=":1_16" to="27" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":1_4" to="3" fromLane="0" toLane="1" via=":1_17_0" dir="r" state="m"/>
    <connection from=":1_17" to="3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":1_5" to="7" fromLane="0" toLane="1" via=":1_18_0" dir="R" state="m"/>
    <connection from=":1_18" to="7" fromLane="0" toLane="1" dir="R" state="m"/>
    <connection from=":1_6" to="5" fromLane="0" toLane="2" via=":1_19_0" dir="l" state="m"/>
    <connection from=":1_19" to="5" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":1_7" to="27" fromLane="0" toLane="1" via=":1_20_0" dir="r" state="m"/>
    <connection from=":1_20" to="27" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":1_8" to="3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1_8" to="3" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1_10" to="7" fromLane="0" toLane="1" via=":1_21_0" dir="L" state="m"/>
    <connection from=":1_21" to="7" fromLane="0" toLane="1" dir="L" state="m"/>
    <connection from=":1_11" to="5" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1_11" to="5" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1_13" to="27" fromLane="0" toLane="1" via=":1_22_0" dir="L" state="m"/>
    <connection from=":1_22" to="27" fromLane="0" toLane="1" dir="L" state="m"/>
    <connection from=":1_14" to="3" fromLane="0" toLane="2" via=":1_23_0" dir="l" state="m"/>
    <connection from=":1_23" to="3" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":1165_0" to="1599" fromLane="0" toLane="1" via=":1165_14_0" dir="r" state="m"/>
    <connection from=":1165_14" to="1599" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":1165_1" to="-1166" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1165_1" to="-1166" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1165_3" to="1607" fromLane="0" toLane="1" via=":1165_15_0" dir="l" state="m"/>
    <connection from=":1165_15" to="1607" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":1165_4" to="1669" fromLane="0" toLane="1" via=":1165_16_0" dir="r" state="m"/>
    <connection from=":1165_16" to="1669" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":1165_5" to="1599" fromLane="0" toLane="1" via=":1165_17_0" dir="R" state="m"/>
    <connection from=":1165_17" to="1599" fromLane="0" toLane="1" dir="R" state="m"/>
    <connection from=":1165_5" to="1599" fromLane="1" toLane="2" via=":1165_17_1" dir="R" state="m"/>
    <connection from=":1165_17" to="1599" fromLane="1" toLane="2" dir="R" state="m"/>
    <connection from=":1165_7" to="-1166" fromLane="0" toLane="2" via=":1165_18_0" dir="l" state="m"/>
    <connection from=":1165_18" to="-1166" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":1165_8" to="1607" fromLane="0" toLane="1" via=":1165_19_0" dir="r" state="m"/>
    <connection from=":1165_19" to="1607" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":1165_9" to="1669" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1165_10" to="1599" fromLane="0" toLane="2" via=":1165_20_0" dir="l" state="m"/>
    <connection from=":1165_20" to="1599" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":1165_11" to="-1166" fromLane="0" toLane="1" via=":1165_21_0" dir="r" state="m"/>
    <connection from=":1165_21" to="-1166" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":1165_12" to="1607" fromLane="0" toLane="1" via=":1165_22_0" dir="L" state="m"/>
    <connection from=":1165_22" to="1607" fromLane="0" toLane="1" dir="L" state="m"/>
    <connection from=":1165_13" to="1669" fromLane="0" toLane="1" via=":1165_23_0" dir="l" state="m"/>
    <connection from=":1165_23" to="1669" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":1179_0" to="1677" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1179_0" to="1677" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1179_2" to="1671" fromLane="0" toLane="2" via=":1179_7_0" dir="l" state="m"/>
    <connection from=":1179_7" to="1671" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":1179_3" to="-1180" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":1179_4" to="1677" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":1179_5" to="1671" fromLane="0" toLane="1" via=":1179_8_0" dir="r" state="m"/>
    <connection from=":1179_8" to="1671" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":1179_6" to="-1180" fromLane="0" toLane="2" dir="s" state="M"/>
    <connection from=":1203_0" to="-1204" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":1203_1" to="2170" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":1203_1" to="2170" fromLane="1" toLane="2" dir="l" state="M"/>
    <connection from=":1310_0" to="-2170" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":1310_1" to="-1311" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":1310_1" to="-1311" fromLane="1" toLane="2" via=":1310_3_0" dir="r" state="m"/>
    <connection from=":1310_3" to="-1311" fromLane="0" toLane="2" dir="r" state="m"/>
    <connection from=":1360_0" to="1885" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1360_1" to="1941" fromLane="0" toLane="1" via=":1360_7_0" dir="l" state="m"/>
    <connection from=":1360_7" to="1941" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":1360_2" to="-1361" fromLane="0" toLane="1" via=":1360_8_0" dir="r" state="m"/>
    <connection from=":1360_8" to="-1361" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":1360_3" to="1885" fromLane="0" toLane="1" via=":1360_9_0" dir="l" state="m"/>
    <connection from=":1360_9" to="1885" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":1360_4" to="1941" fromLane="0" toLane="1" via=":1360_10_0" dir="r" state="m"/>
    <connection from=":1360_10" to="1941" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":1360_5" to="-1361" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1360_5" to="-1361" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1364_0" to="-1365" fromLane="0" toLane="1" via=":1364_14_0" dir="r" state="m"/>
    <connection from=":1364_14" to="-1365" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":1364_1" to="2344" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1364_1" to="2344" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1364_3" to="2368" fromLane="0" toLane="1" via=":1364_15_0" dir="l" state="m"/>
    <connection from=":1364_15" to="2368" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":1364_4" to="2354" fromLane="0" toLane="1" via=":1364_16_0" dir="r" state="m"/>
    <connection from=":1364_16" to="2354" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":1364_5" to="-1365" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1364_5" to="-1365" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1364_7" to="2344" fromLane="0" toLane="2" via=":1364_17_0" dir="l" state="m"/>
    <connection from=":1364_17" to="2344" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":1364_8" to="2368" fromLane="0" toLane="1" via=":1364_18_0" dir="r" state="m"/>
    <connection from=":1364_18" to="2368" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":1364_9" to="2354" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1364_10" to="-1365" fromLane="0" toLane="2" via=":1364_19_0" dir="l" state="m"/>
    <connection from=":1364_19" to="-1365" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":1364_11" to="2344" fromLane="0" toLane="1" via=":1364_20_0" dir="r" state="m"/>
    <connection from=":1364_20" to="2344" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":1364_12" to="2368" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1364_13" to="2354" fromLane="0" toLane="1" via=":1364_21_0" dir="l" state="m"/>
    <connection from=":1364_21" to="2354" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":1480_0" to="2053" fromLane="0" toLane="1" via=":1480_13_0" dir="r" state="m"/>
    <connection from=":1480_13" to="2053" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":1480_1" to="2059" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1480_2" to="-1481" fromLane="0" toLane="1" via=":1480_14_0" dir="l" state="m"/>
    <connection from=":1480_14" to="-1481" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":1480_3" to="2055" fromLane="0" toLane="1" via=":1480_15_0" dir="r" state="m"/>
    <connection from=":1480_15" to="2055" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":1480_4" to="2053" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1480_4" to="2053" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1480_6" to="2059" fromLane="0" toLane="1" via=":1480_16_0" dir="l" state="m"/>
    <connection from=":1480_16" to="2059" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":1480_7" to="-1481" fromLane="0" toLane="1" via=":1480_17_0" dir="r" state="m"/>
    <connection from=":1480_17" to="-1481" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":1480_8" to="2055" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1480_9" to="2053" fromLane="0" toLane="2" via=":1480_18_0" dir="l" state="m"/>
    <connection from=":1480_18" to="2053" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":1480_10" to="2059" fromLane="0" toLane="1" via=":1480_19_0" dir="r" state="m"/>
    <connection from=":1480_19" to="2059" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":1480_11" to="-1481" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1480_12" to="2055" fromLane="0" toLane="1" via=":1480_20_0" dir="l" state="m"/>
    <connection from=":1480_20" to="2055" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":1494_0" to="2061" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":1494_1" to="-1495" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":1494_1" to="-1495" fromLane="1" toLane="2" dir="r" state="M"/>
    <connection from=":1598_0" to="-2168" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":1598_1" to="-1599" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":1598_1" to="-1599" fromLane="1" toLane="2" dir="r" state="M"/>
    <connection from=":1676_0" to="-1677" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":1676_1" to="2168" fromLane="0" toLane="1" via=":1676_2_0" dir="r" state="m"/>
    <connection from=":1676_2" to="2168" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":1940_0" to="2305" fromLane="0" toLane="1" via=":1940_14_0" dir="r" state="m"/>
    <connection from=":1940_14" to="2305" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":1940_1" to="2313" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1940_1" to="2313" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1940_3" to="2343" fromLane="0" toLane="2" via=":1940_15_0" dir="l" state="m"/>
    <connection from=":1940_15" to="2343" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":1940_4" to="-1941" fromLane="0" toLane="1" via=":1940_16_0" dir="r" state="m"/>
    <connection from=":1940_16" to="-1941" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":1940_5" to="2305" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1940_6" to="2313" fromLane="0" toLane="2" via=":1940_17_0" dir="l" state="m"/>
    <connection from=":1940_17" to="2313" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":1940_7" to="2343" fromLane="0" toLane="1" via=":1940_18_0" dir="r" state="m"/>
    <connection from=":1940_18" to="2343" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":1940_8" to="-1941" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1940_9" to="2305" fromLane="0" toLane="1" via=":1940_19_0" dir="l" state="m"/>
    <connection from=":1940_19" to="2305" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":1940_10" to="2313" fromLane="0" toLane="1" via=":1940_20_0" dir="r" state="m"/>
    <connection from=":1940_20" to="2313" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":1940_11" to="2343" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1940_11" to="2343" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1940_13" to="-1941" fromLane="0" toLane="1" via=":1940_21_0" dir="l" state="m"/>
    <connection from=":1940_21" to="-1941" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":2_0" to="408" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":2_1" to="-3" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":2_2" to="412" fromLane="0" toLane="1" via=":2_6_0" dir="r" state="m"/>
    <connection from=":2_6" to="412" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":2_3" to="408" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":2_4" to="-3" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":2_5" to="412" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":210_0" to="241" fromLane="0" toLane="1" via=":210_14_0" dir="r" state="m"/>
    <connection from=":210_14" to="241" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":210_1" to="239" fromLane="0" toLane="2" dir="s" state="M"/>
    <connection from=":210_2" to="-211" fromLane="0" toLane="2" via=":210_15_0" dir="l" state="m"/>
    <connection from=":210_15" to="-211" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":210_3" to="267" fromLane="0" toLane="1" via=":210_16_0" dir="r" state="m"/>
    <connection from=":210_16" to="267" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":210_4" to="241" fromLane="0" toLane="2" via=":210_17_0" dir="R" state="m"/>
    <connection from=":210_17" to="241" fromLane="0" toLane="2" dir="R" state="m"/>
    <connection from=":210_5" to="239" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":210_5" to="239" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":210_7" to="-211" fromLane="0" toLane="1" via=":210_18_0" dir="R" state="m"/>
    <connection from=":210_18" to="-211" fromLane="0" toLane="1" dir="R" state="m"/>
    <connection from=":210_8" to="267" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":210_8" to="267" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":210_10" to="241" fromLane="0" toLane="2" via=":210_19_0" dir="l" state="m"/>
    <connection from=":210_19" to="241" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":210_11" to="239" fromLane="0" toLane="1" via=":210_20_0" dir="r" state="m"/>
    <connection from=":210_20" to="239" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":210_12" to="-211" fromLane="0" toLane="2" via=":210_21_0" dir="L" state="m"/>
    <connection from=":210_21" to="-211" fromLane="0" toLane="2" dir="L" state="m"/>
    <connection from=":210_13" to="267" fromLane="0" toLane="2" via=":210_22_0" dir="l" state="m"/>
    <connection from=":210_22" to="267" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":220_0" to="364" fromLane="0" toLane="1" via=":220_14_0" dir="r" state="m"/>
    <connection from=":220_14" to="364" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":220_1" to="282" fromLane="0" toLane="2" via=":220_15_0" dir="R" state="m"/>
    <connection from=":220_15" to="282" fromLane="0" toLane="2" dir="R" state="m"/>
    <connection from=":220_2" to="-221" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":220_3" to="-239" fromLane="0" toLane="1" via=":220_16_0" dir="R" state="m"/>
    <connection from=":220_16" to="-239" fromLane="0" toLane="1" dir="R" state="m"/>
    <connection from=":220_3" to="-239" fromLane="1" toLane="2" via=":220_16_1" dir="R" state="m"/>
    <connection from=":220_16" to="-239" fromLane="1" toLane="2" dir="R" state="m"/>
    <connection from=":220_5" to="364" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":220_5" to="364" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":220_7" to="282" fromLane="0" toLane="2" via=":220_17_0" dir="l" state="m"/>
    <connection from=":220_17" to="282" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":220_8" to="-221" fromLane="0" toLane="1" via=":220_18_0" dir="r" state="m"/>
    <connection from=":220_18" to="-221" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":220_9" to="-239" fromLane="0" toLane="2" via=":220_19_0" dir="L" state="m"/>
    <connection from=":220_19" to="-239" fromLane="0" toLane="2" dir="L" state="m"/>
    <connection from=":220_10" to="364" fromLane="0" toLane="2" via=":220_20_0" dir="l" state="m"/>
    <connection from=":220_20" to="364" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":220_11" to="282" fromLane="0" toLane="1" via=":220_21_0" dir="r" state="m"/>
    <connection from=":220_21" to="282" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":220_12" to="-221" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":220_13" to="-239" fromLane="0" toLane="2" via=":220_22_0" dir="l" state="m"/>
    <connection from=":220_22" to="-239" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":2303_0" to="-2304" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":2303_1" to="-2305" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":2303_1" to="-2305" fromLane="1" toLane="2" dir="l" state="M"/>
    <connection from=":2342_0" to="-2343" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":2342_0" to="-2343" fromLane="1" toLane="2" dir="r" state="M"/>
    <connection from=":2342_2" to="-2344" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":2342_2" to="-2344" fromLane="1" toLane="2" dir="l" state="M"/>
    <connection from=":236_0" to="-237" fromLane="0" toLane="1" via=":236_7_0" dir="r" state="m"/>
    <connection from=":236_7" to="-237" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":236_1" to="366" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":236_2" to="-272" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":236_2" to="-272" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":236_4" to="-237" fromLane="0" toLane="1" via=":236_8_0" dir="l" state="m"/>
    <connection from=":236_8" to="-237" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":236_5" to="366" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":236_6" to="-272" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":26_0" to="-27" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":26_0" to="-27" fromLane="1" toLane="2" dir="l" state="M"/>
    <connection from=":26_2" to="-38" fromLane="0" toLane="1" via=":26_3_0" dir="r" state="m"/>
    <connection from=":26_3" to="-38" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":266_0" to="664" fromLane="0" toLane="1" via=":266_7_0" dir="r" state="m"/>
    <connection from=":266_7" to="664" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":266_1" to="-267" fromLane="0" toLane="1" via=":266_8_0" dir="l" state="m"/>
    <connection from=":266_8" to="-267" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":266_2" to="670" fromLane="0" toLane="1" via=":266_9_0" dir="r" state="m"/>
    <connection from=":266_9" to="670" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":266_2" to="670" fromLane="1" toLane="2" via=":266_9_1" dir="r" state="m"/>
    <connection from=":266_9" to="670" fromLane="1" toLane="2" dir="r" state="m"/>
    <connection from=":266_4" to="664" fromLane="0" toLane="1" via=":266_10_0" dir="l" state="m"/>
    <connection from=":266_10" to="664" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":266_5" to="-267" fromLane="0" toLane="1" via=":266_11_0" dir="r" state="m"/>
    <connection from=":266_11" to="-267" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":266_6" to="670" fromLane="0" toLane="2" via=":266_12_0" dir="l" state="m"/>
    <connection from=":266_12" to="670" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":281_0" to="-421" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":281_1" to="-282" fromLane="0" toLane="1" via=":281_2_0" dir="r" state="m"/>
    <connection from=":281_2" to="-282" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":29_0" to="-30" fromLane="0" toLane="1" via=":29_20_0" dir="r" state="m"/>
    <connection from=":29_20" to="-30" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":29_1" to="62" fromLane="0" toLane="1" via=":29_21_0" dir="R" state="m"/>
    <connection from=":29_21" to="62" fromLane="0" toLane="1" dir="R" state="m"/>
    <connection from=":29_2" to="40" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":29_3" to="96" fromLane="0" toLane="1" via=":29_22_0" dir="l" state="m"/>
    <connection from=":29_22" to="96" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":29_4" to="38" fromLane="0" toLane="1" via=":29_23_0" dir="r" state="m"/>
    <connection from=":29_23" to="38" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":29_5" to="-30" fromLane="0" toLane="1" via=":29_24_0" dir="R" state="m"/>
    <connection from=":29_24" to="-30" fromLane="0" toLane="1" dir="R" state="m"/>
    <connection from=":29_6" to="62" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":29_7" to="40" fromLane="0" toLane="1" via=":29_25_0" dir="l" state="m"/>
    <connection from=":29_25" to="40" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":29_8" to="96" fromLane="0" toLane="1" via=":29_26_0" dir="r" state="m"/>
    <connection from=":29_26" to="96" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":29_9" to="38" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":29_10" to="-30" fromLane="0" toLane="2" via=":29_27_0" dir="L" state="m"/>
    <connection from=":29_27" to="-30" fromLane="0" toLane="2" dir="L" state="m"/>
    <connection from=":29_11" to="62" fromLane="0" toLane="1" via=":29_28_0" dir="l" state="m"/>
    <connection from=":29_28" to="62" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":29_12" to="40" fromLane="0" toLane="1" via=":29_29_0" dir="r" state="m"/>
    <connection from=":29_29" to="40" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":29_13" to="96" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":29_14" to="38" fromLane="0" toLane="1" via=":29_30_0" dir="L" state="m"/>
    <connection from=":29_30" to="38" fromLane="0" toLane="1" dir="L" state="m"/>
    <connection from=":29_15" to="-30" fromLane="0" toLane="2" via=":29_31_0" dir="l" state="m"/>
    <connection from=":29_31" to="-30" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":29_16" to="62" fromLane="0" toLane="1" via=":29_32_0" dir="r" state="m"/>
    <connection from=":29_32" to="62" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":29_17" to="40" fromLane="0" toLane="1" via=":29_33_0" dir="R" state="m"/>
    <connection from=":29_33" to="40" fromLane="0" toLane="1" dir="R" state="m"/>
    <connection from=":29_18" to="96" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":29_19" to="38" fromLane="0" toLane="1" via=":29_34_0" dir="l" state="m"/>
    <connection from=":29_34" to="38" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":31_0" to="221" fromLane="0" toLane="1" via=":31_8_0" dir="r" state="m"/>
    <connection from=":31_8" to="221" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":31_0" to="221" fromLane="1" toLane="2" via=":31_8_1" dir="r" state="m"/>
    <connection from=":31_8" to="221" fromLane="1" toLane="2" dir="r" state="m"/>
    <connection from=":31_2" to="237" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":31_3" to="-32" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":31_4" to="221" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":31_4" to="221" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":31_6" to="237" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":31_7" to="-32" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":363_0" to="1368" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":363_0" to="1368" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":363_2" to="-364" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":363_2" to="-364" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":365_0" to="401" fromLane="0" toLane="1" via=":365_15_0" dir="r" state="m"/>
    <connection from=":365_15" to="401" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":365_1" to="389" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":365_2" to="381" fromLane="0" toLane="2" via=":365_16_0" dir="l" state="m"/>
    <connection from=":365_16" to="381" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":365_3" to="-366" fromLane="0" toLane="1" via=":365_17_0" dir="r" state="m"/>
    <connection from=":365_17" to="-366" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":365_4" to="401" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":365_4" to="401" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":365_6" to="389" fromLane="0" toLane="1" via=":365_18_0" dir="l" state="m"/>
    <connection from=":365_18" to="389" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":365_7" to="381" fromLane="0" toLane="1" via=":365_19_0" dir="r" state="m"/>
    <connection from=":365_19" to="381" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":365_8" to="-366" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":365_8" to="-366" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":365_10" to="401" fromLane="0" toLane="2" via=":365_20_0" dir="l" state="m"/>
    <connection from=":365_20" to="401" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":365_11" to="389" fromLane="0" toLane="1" via=":365_21_0" dir="r" state="m"/>
    <connection from=":365_21" to="389" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":365_12" to="381" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":365_12" to="381" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":365_14" to="-366" fromLane="0" toLane="2" via=":365_22_0" dir="l" state="m"/>
    <connection from=":365_22" to="-366" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":39_0" to="-40" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":39_1" to="-1885" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":39_1" to="-1885" fromLane="1" toLane="2" dir="l" state="M"/>
    <connection from=":4_0" to="34" fromLane="0" toLane="1" via=":4_15_0" dir="r" state="m"/>
    <connection from=":4_15" to="34" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":4_1" to="32" fromLane="0" toLane="1" via=":4_16_0" dir="R" state="m"/>
    <connection from=":4_16" to="32" fromLane="0" toLane="1" dir="R" state="m"/>
    <connection from=":4_1" to="32" fromLane="1" toLane="2" via=":4_16_1" dir="R" state="m"/>
    <connection from=":4_16" to="32" fromLane="1" toLane="2" dir="R" state="m"/>
    <connection from=":4_3" to="30" fromLane="0" toLane="2" via=":4_17_0" dir="l" state="m"/>
    <connection from=":4_17" to="30" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":4_4" to="-5" fromLane="0" toLane="1" via=":4_18_0" dir="r" state="m"/>
    <connection from=":4_18" to="-5" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":4_5" to="34" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":4_5" to="34" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":4_7" to="32" fromLane="0" toLane="2" via=":4_19_0" dir="l" state="m"/>
    <connection from=":4_19" to="32" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":4_8" to="30" fromLane="0" toLane="1" via=":4_20_0" dir="r" state="m"/>
    <connection from=":4_20" to="30" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":4_9" to="-5" fromLane="0" toLane="1" via=":4_21_0" dir="L" state="m"/>
    <connection from=":4_21" to="-5" fromLane="0" toLane="1" dir="L" state="m"/>
    <connection from=":4_10" to="34" fromLane="0" toLane="2" via=":4_22_0" dir="l" state="m"/>
    <connection from=":4_22" to="34" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":4_11" to="32" fromLane="0" toLane="1" via=":4_23_0" dir="r" state="m"/>
    <connection from=":4_23" to="32" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":4_12" to="30" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":4_12" to="30" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":4_14" to="-5" fromLane="0" toLane="1" via=":4_24_0" dir="l" state="m"/>
    <connection from=":4_24" to="-5" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":400_0" to="421" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":400_0" to="421" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":400_2" to="-401" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":407_0" to="429" fromLane="0" toLane="1" via=":407_6_0" dir="r" state="m"/>
    <connection from=":407_6" to="429" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":407_1" to="-408" fromLane="0" toLane="1" via=":407_7_0" dir="l" state="m"/>
    <connection from=":407_7" to="-408" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":407_2" to="435" fromLane="0" toLane="1" via=":407_8_0" dir="r" state="m"/>
    <connection from=":407_8" to="435" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":407_3" to="429" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":407_4" to="-408" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":407_5" to="435" fromLane="0" toLane="1" via=":407_9_0" dir="l" state="m"/>
    <connection from=":407_9" to="435" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":411_0" to="-412" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":411_1" to="690" fromLane="0" toLane="1" via=":411_6_0" dir="l" state="m"/>
    <connection from=":411_6" to="690" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":411_2" to="696" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":411_3" to="-412" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":411_4" to="690" fromLane="0" toLane="1" via=":411_7_0" dir="r" state="m"/>
    <connection from=":411_7" to="690" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":411_5" to="696" fromLane="0" toLane="2" dir="s" state="M"/>
    <connection from=":434_0" to="674" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":434_1" to="-435" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":434_1" to="-435" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":434_3" to="682" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":434_3" to="682" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":434_5" to="674" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":434_6" to="-435" fromLane="0" toLane="1" via=":434_9_0" dir="r" state="m"/>
    <connection from=":434_9" to="-435" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":434_7" to="682" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":434_7" to="682" fromLane="1" toLane="2" dir="l" state="M"/>
    <connection from=":6_0" to="211" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":6_0" to="211" fromLane="1" toLane="2" dir="l" state="M"/>
    <connection from=":6_2" to="-7" fromLane="0" toLane="1" via=":6_4_0" dir="r" state="m"/>
    <connection from=":6_4" to="-7" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":6_2" to="-7" fromLane="1" toLane="2" via=":6_4_1" dir="r" state="m"/>
    <connection from=":6_4" to="-7" fromLane="1" toLane="2" dir="r" state="m"/>
    <connection from=":61_0" to="272" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":61_1" to="2304" fromLane="0" toLane="2" via=":61_7_0" dir="l" state="m"/>
    <connection from=":61_7" to="2304" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":61_2" to="-62" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":61_3" to="272" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":61_4" to="2304" fromLane="0" toLane="1" via=":61_8_0" dir="r" state="m"/>
    <connection from=":61_8" to="2304" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":61_5" to="-62" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":61_5" to="-62" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":663_0" to="951" fromLane="0" toLane="1" via=":663_14_0" dir="r" state="m"/>
    <connection from=":663_14" to="951" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":663_1" to="957" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":663_2" to="-664" fromLane="0" toLane="2" via=":663_15_0" dir="l" state="m"/>
    <connection from=":663_15" to="-664" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":663_3" to="947" fromLane="0" toLane="1" via=":663_16_0" dir="r" state="m"/>
    <connection from=":663_16" to="947" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":663_4" to="951" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":663_5" to="957" fromLane="0" toLane="1" via=":663_17_0" dir="l" state="m"/>
    <connection from=":663_17" to="957" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":663_6" to="-664" fromLane="0" toLane="1" via=":663_18_0" dir="r" state="m"/>
    <connection from=":663_18" to="-664" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":663_7" to="947" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":663_7" to="947" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":663_9" to="951" fromLane="0" toLane="1" via=":663_19_0" dir="l" state="m"/>
    <connection from=":663_19" to="951" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":663_10" to="957" fromLane="0" toLane="1" via=":663_20_0" dir="r" state="m"/>
    <connection from=":663_20" to="957" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":663_11" to="-664" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":663_11" to="-664" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":663_13" to="947" fromLane="0" toLane="2" via=":663_21_0" dir="l" state="m"/>
    <connection from=":663_21" to="947" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":669_0" to="1495" fromLane="0" toLane="1" via=":669_14_0" dir="r" state="m"/>
    <connection from=":669_14" to="1495" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":669_1" to="-670" fromLane="0" toLane="1" via=":669_15_0" dir="R" state="m"/>
    <connection from=":669_15" to="-670" fromLane="0" toLane="1" dir="R" state="m"/>
    <connection from=":669_2" to="-674" fromLane="0" toLane="2" via=":669_16_0" dir="l" state="m"/>
    <connection from=":669_16" to="-674" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":669_3" to="1485" fromLane="0" toLane="1" via=":669_17_0" dir="r" state="m"/>
    <connection from=":669_17" to="1485" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":669_4" to="1495" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":669_4" to="1495" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":669_6" to="-670" fromLane="0" toLane="1" via=":669_18_0" dir="l" state="m"/>
    <connection from=":669_18" to="-670" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":669_7" to="-674" fromLane="0" toLane="1" via=":669_19_0" dir="r" state="m"/>
    <connection from=":669_19" to="-674" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":669_8" to="1485" fromLane="0" toLane="1" via=":669_20_0" dir="L" state="m"/>
    <connection from=":669_20" to="1485" fromLane="0" toLane="1" dir="L" state="m"/>
    <connection from=":669_9" to="1495" fromLane="0" toLane="2" via=":669_21_0" dir="l" state="m"/>
    <connection from=":669_21" to="1495" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":669_10" to="-670" fromLane="0" toLane="1" via=":669_22_0" dir="r" state="m"/>
    <connection from=":669_22" to="-670" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":669_11" to="-674" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":669_11" to="-674" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":669_13" to="1485" fromLane="0" toLane="1" via=":669_23_0" dir="l" state="m"/>
    <connection from=":669_23" to="1485" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":681_0" to="1180" fromLane="0" toLane="1" via=":681_14_0" dir="r" state="m"/>
    <connection from=":681_14" to="1180" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":681_1" to="-682" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":681_2" to="1204" fromLane="0" toLane="2" via=":681_15_0" dir="l" state="m"/>
    <connection from=":681_15" to="1204" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":681_3" to="1166" fromLane="0" toLane="1" via=":681_16_0" dir="r" state="m"/>
    <connection from=":681_16" to="1166" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":681_4" to="1180" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":681_5" to="-682" fromLane="0" toLane="1" via=":681_17_0" dir="l" state="m"/>
    <connection from=":681_17" to="-682" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":681_6" to="1204" fromLane="0" toLane="1" via=":681_18_0" dir="r" state="m"/>
    <connection from=":681_18" to="1204" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":681_7" to="1166" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":681_7" to="1166" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":681_9" to="1180" fromLane="0" toLane="1" via=":681_19_0" dir="l" state="m"/>
    <connection from=":681_19" to="1180" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":681_10" to="-682" fromLane="0" toLane="1" via=":681_20_0" dir="r" state="m"/>
    <connection from=":681_20" to="-682" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":681_11" to="1204" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":681_11" to="1204" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":681_13" to="1166" fromLane="0" toLane="2" via=":681_21_0" dir="l" state="m"/>
    <connection from=":681_21" to="1166" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":689_0" to="-800" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":689_1" to="-690" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":695_0" to="-696" fromLane="0" toLane="1" via=":695_14_0" dir="r" state="m"/>
    <connection from=":695_14" to="-696" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":695_1" to="1307" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":695_1" to="1307" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":695_3" to="1357" fromLane="0" toLane="1" via=":695_15_0" dir="l" state="m"/>
    <connection from=":695_15" to="1357" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":695_4" to="1311" fromLane="0" toLane="1" via=":695_16_0" dir="r" state="m"/>
    <connection from=":695_16" to="1311" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":695_5" to="-696" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":695_5" to="-696" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":695_7" to="1307" fromLane="0" toLane="2" via=":695_17_0" dir="l" state="m"/>
    <connection from=":695_17" to="1307" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":695_8" to="1357" fromLane="0" toLane="1" via=":695_18_0" dir="r" state="m"/>
    <connection from=":695_18" to="1357" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":695_9" to="1311" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":695_10" to="-696" fromLane="0" toLane="2" via=":695_19_0" dir="l" state="m"/>
    <connection from=":695_19" to="-696" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":695_11" to="1307" fromLane="0" toLane="1" via=":695_20_0" dir="r" state="m"/>
    <connection from=":695_20" to="1307" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":695_12" to="1357" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":695_13" to="1311" fromLane="0" toLane="1" via=":695_21_0" dir="l" state="m"/>
    <connection from=":695_21" to="1311" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":801_0" to="-802" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":801_1" to="1361" fromLane="0" toLane="2" via=":801_6_0" dir="L" state="m"/>
    <connection from=":801_6" to="1361" fromLane="0" toLane="2" dir="L" state="m"/>
    <connection from=":801_2" to="1365" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":801_3" to="-802" fromLane="0" toLane="1" via=":801_7_0" dir="l" state="m"/>
    <connection from=":801_7" to="-802" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":801_4" to="1361" fromLane="0" toLane="1" via=":801_8_0" dir="r" state="m"/>
    <connection from=":801_8" to="1361" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":801_5" to="1365" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":835_0" to="-1307" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":835_0" to="-1307" fromLane="1" toLane="2" dir="l" state="M"/>
    <connection from=":835_2" to="-836" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":835_2" to="-836" fromLane="1" toLane="2" via=":835_4_0" dir="r" state="m"/>
    <connection from=":835_4" to="-836" fromLane="0" toLane="2" dir="r" state="m"/>
    <connection from=":946_0" to="-947" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":946_1" to="-2061" fromLane="0" toLane="1" via=":946_2_0" dir="r" state="m"/>
    <connection from=":946_2" to="-2061" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":95_0" to="800" fromLane="0" toLane="1" via=":95_16_0" dir="r" state="m"/>
    <connection from=":95_16" to="800" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":95_1" to="-96" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":95_1" to="-96" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":95_3" to="802" fromLane="0" toLane="2" via=":95_17_0" dir="l" state="m"/>
    <connection from=":95_17" to="802" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":95_4" to="836" fromLane="0" toLane="1" via=":95_18_0" dir="r" state="m"/>
    <connection from=":95_18" to="836" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":95_5" to="800" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":95_5" to="800" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":95_7" to="-96" fromLane="0" toLane="2" via=":95_19_0" dir="l" state="m"/>
    <connection from=":95_19" to="-96" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":95_8" to="802" fromLane="0" toLane="1" via=":95_20_0" dir="r" state="m"/>
    <connection from=":95_20" to="802" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":95_9" to="836" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":95_9" to="836" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":95_11" to="800" fromLane="0" toLane="2" via=":95_21_0" dir="l" state="m"/>
    <connection from=":95_21" to="800" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":95_12" to="-96" fromLane="0" toLane="1" via=":95_22_0" dir="r" state="m"/>
    <connection from=":95_22" to="-96" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":95_13" to="802" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":95_13" to="802" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":95_15" to="836" fromLane="0" toLane="2" via=":95_23_0" dir="l" state="m"/>
    <connection from=":95_23" to="836" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":956_0" to="1481" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":956_1" to="-1368" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":956_2" to="-957" fromLane="0" toLane="1" via=":956_7_0" dir="r" state="m"/>
    <connection from=":956_7" to="-957" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":956_3" to="1481" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":956_3" to="1481" fromLane="1" toLane="2" dir="l" state="M"/>
    <connection from=":956_5" to="-1368" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":956_6" to="-957" fromLane="0" toLane="1" dir="l" state="M"/>

    <connection from=":1_c0" to=":1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1_c1" to=":1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1_c2" to=":1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1_c3" to=":1_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1_w0" to=":1_c3" fromLane="0" toLane="0" tl="1" linkIndex="18" dir="s" state="M"/>
    <connection from=":1_w0" to="7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-3" to=":1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1_w1" to=":1_c0" fromLane="0" toLane="0" tl="1" linkIndex="15" dir="s" state="M"/>
    <connection from=":1_w1" to="3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-27" to=":1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1_w2" to=":1_c1" fromLane="0" toLane="0" tl="1" linkIndex="16" dir="s" state="M"/>
    <connection from=":1_w2" to="27" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-5" to=":1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1_w3" to=":1_c2" fromLane="0" toLane="0" tl="1" linkIndex="17" dir="s" state="M"/>
    <connection from=":1_w3" to="5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-7" to=":1_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1165_c0" to=":1165_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1165_c1" to=":1165_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1165_c2" to=":1165_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1165_c3" to=":1165_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1165_w0" to=":1165_c3" fromLane="0" toLane="0" tl="1165" linkIndex="17" dir="s" state="M"/>
    <connection from=":1165_w0" to="1599" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1669" to=":1165_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1165_w1" to=":1165_c0" fromLane="0" toLane="0" tl="1165" linkIndex="14" dir="s" state="M"/>
    <connection from=":1165_w1" to="1669" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1607" to=":1165_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1165_w2" to=":1165_c1" fromLane="0" toLane="0" tl="1165" linkIndex="15" dir="s" state="M"/>
    <connection from=":1165_w2" to="1607" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1166" to=":1165_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1165_w3" to=":1165_c2" fromLane="0" toLane="0" tl="1165" linkIndex="16" dir="s" state="M"/>
    <connection from=":1165_w3" to="-1166" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1599" to=":1165_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1179_c0" to=":1179_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1179_c1" to=":1179_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1179_c2" to=":1179_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1179_w0" to=":1179_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1179_w0" to="1677" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1180" to=":1179_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1179_w1" to=":1179_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1179_w1" to="-1180" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1671" to=":1179_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1179_w2" to=":1179_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1179_w2" to="1671" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1677" to=":1179_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1203_c0" to=":1203_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1203_w0" to="-1204" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-2170" to=":1203_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1203_w1" to=":1203_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1203_w1" to="2170" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1204" to=":1203_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1310_c0" to=":1310_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1310_w0" to="-2170" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1311" to=":1310_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1310_w1" to=":1310_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1310_w1" to="-1311" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="2170" to=":1310_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1356_w0" to="-1357" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1357" to=":1356_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1360_c0" to=":1360_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1360_c1" to=":1360_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1360_c2" to=":1360_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1360_w0" to=":1360_c2" fromLane="0" toLane="0" tl="1360" linkIndex="9" dir="s" state="M"/>
    <connection from=":1360_w0" to="1885" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1361" to=":1360_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1360_w1" to=":1360_c0" fromLane="0" toLane="0" tl="1360" linkIndex="7" dir="s" state="M"/>
    <connection from=":1360_w1" to="-1361" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1941" to=":1360_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1360_w2" to=":1360_c1" fromLane="0" toLane="0" tl="1360" linkIndex="8" dir="s" state="M"/>
    <connection from=":1360_w2" to="1941" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1885" to=":1360_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1364_c0" to=":1364_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1364_c1" to=":1364_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1364_c2" to=":1364_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1364_c3" to=":1364_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1364_w0" to=":1364_c3" fromLane="0" toLane="0" tl="1364" linkIndex="17" dir="s" state="M"/>
    <connection from=":1364_w0" to="-1365" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-2354" to=":1364_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1364_w1" to=":1364_c0" fromLane="0" toLane="0" tl="1364" linkIndex="14" dir="s" state="M"/>
    <connection from=":1364_w1" to="2354" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-2368" to=":1364_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1364_w2" to=":1364_c1" fromLane="0" toLane="0" tl="1364" linkIndex="15" dir="s" state="M"/>
    <connection from=":1364_w2" to="2368" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-2344" to=":1364_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1364_w3" to=":1364_c2" fromLane="0" toLane="0" tl="1364" linkIndex="16" dir="s" state="M"/>
    <connection from=":1364_w3" to="2344" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1365" to=":1364_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1480_c0" to=":1480_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1480_c1" to=":1480_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1480_c2" to=":1480_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1480_c3" to=":1480_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1480_w0" to=":1480_c3" fromLane="0" toLane="0" tl="1480" linkIndex="16" dir="s" state="M"/>
    <connection from=":1480_w0" to="2053" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-2055" to=":1480_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1480_w1" to=":1480_c0" fromLane="0" toLane="0" tl="1480" linkIndex="13" dir="s" state="M"/>
    <connection from=":1480_w1" to="2055" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1481" to=":1480_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1480_w2" to=":1480_c1" fromLane="0" toLane="0" tl="1480" linkIndex="14" dir="s" state="M"/>
    <connection from=":1480_w2" to="-1481" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-2059" to=":1480_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1480_w3" to=":1480_c2" fromLane="0" toLane="0" tl="1480" linkIndex="15" dir="s" state="M"/>
    <connection from=":1480_w3" to="2059" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-2053" to=":1480_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1484_w0" to="-1485" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1485" to=":1484_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1494_c0" to=":1494_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1494_w0" to="2061" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1495" to=":1494_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1494_w1" to=":1494_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1494_w1" to="-1495" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-2061" to=":1494_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1598_c0" to=":1598_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1598_w0" to="-2168" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1599" to=":1598_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1598_w1" to=":1598_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1598_w1" to="-1599" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="2168" to=":1598_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1606_w0" to="-1607" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1607" to=":1606_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1668_w0" to="-1669" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1669" to=":1668_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1670_w0" to="-1671" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1671" to=":1670_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1676_c0" to=":1676_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1676_w0" to="-1677" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-2168" to=":1676_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1676_w1" to=":1676_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1676_w1" to="2168" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1677" to=":1676_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1940_c0" to=":1940_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1940_c1" to=":1940_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1940_c2" to=":1940_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1940_c3" to=":1940_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1940_w0" to=":1940_c3" fromLane="0" toLane="0" tl="1940" linkIndex="17" dir="s" state="M"/>
    <connection from=":1940_w0" to="2305" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1941" to=":1940_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1940_w1" to=":1940_c0" fromLane="0" toLane="0" tl="1940" linkIndex="14" dir="s" state="M"/>
    <connection from=":1940_w1" to="-1941" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-2343" to=":1940_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1940_w2" to=":1940_c1" fromLane="0" toLane="0" tl="1940" linkIndex="15" dir="s" state="M"/>
    <connection from=":1940_w2" to="2343" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-2313" to=":1940_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1940_w3" to=":1940_c2" fromLane="0" toLane="0" tl="1940" linkIndex="16" dir="s" state="M"/>
    <connection from=":1940_w3" to="2313" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-2305" to=":1940_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2_c0" to=":2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2_c1" to=":2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2_c2" to=":2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2_w0" to=":2_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":2_w0" to="408" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-412" to=":2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2_w1" to=":2_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":2_w1" to="412" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="3" to=":2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2_w2" to=":2_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":2_w2" to="-3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-408" to=":2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2052_w0" to="-2053" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="2053" to=":2052_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2054_w0" to="-2055" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="2055" to=":2054_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2058_w0" to="-2059" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="2059" to=":2058_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":210_c0" to=":210_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":210_c1" to=":210_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":210_c2" to=":210_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":210_c3" to=":210_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":210_w0" to=":210_c3" fromLane="0" toLane="0" tl="210" linkIndex="17" dir="s" state="M"/>
    <connection from=":210_w0" to="241" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-267" to=":210_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":210_w1" to=":210_c0" fromLane="0" toLane="0" tl="210" linkIndex="14" dir="s" state="M"/>
    <connection from=":210_w1" to="267" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="211" to=":210_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":210_w2" to=":210_c1" fromLane="0" toLane="0" tl="210" linkIndex="15" dir="s" state="M"/>
    <connection from=":210_w2" to="-211" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-239" to=":210_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":210_w3" to=":210_c2" fromLane="0" toLane="0" tl="210" linkIndex="16" dir="s" state="M"/>
    <connection from=":210_w3" to="239" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-241" to=":210_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":220_c0" to=":220_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":220_c1" to=":220_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":220_c2" to=":220_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":220_c3" to=":220_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":220_w0" to=":220_c3" fromLane="0" toLane="0" tl="220" linkIndex="17" dir="s" state="M"/>
    <connection from=":220_w0" to="364" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="239" to=":220_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":220_w1" to=":220_c0" fromLane="0" toLane="0" tl="220" linkIndex="14" dir="s" state="M"/>
    <connection from=":220_w1" to="-239" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="221" to=":220_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":220_w2" to=":220_c1" fromLane="0" toLane="0" tl="220" linkIndex="15" dir="s" state="M"/>
    <connection from=":220_w2" to="-221" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-282" to=":220_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":220_w3" to=":220_c2" fromLane="0" toLane="0" tl="220" linkIndex="16" dir="s" state="M"/>
    <connection from=":220_w3" to="282" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-364" to=":220_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2303_c0" to=":2303_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2303_w0" to="-2304" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="2305" to=":2303_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2303_w1" to=":2303_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":2303_w1" to="-2305" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="2304" to=":2303_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2312_w0" to="-2313" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="2313" to=":2312_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2342_c0" to=":2342_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2342_w0" to="-2343" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="2344" to=":2342_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2342_w1" to=":2342_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":2342_w1" to="-2344" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="2343" to=":2342_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2353_w0" to="-2354" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="2354" to=":2353_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":236_c0" to=":236_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":236_c1" to=":236_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":236_c2" to=":236_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":236_w0" to=":236_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":236_w0" to="-237" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="272" to=":236_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":236_w1" to=":236_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":236_w1" to="-272" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-366" to=":236_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":236_w2" to=":236_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":236_w2" to="366" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="237" to=":236_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2367_w0" to="-2368" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="2368" to=":2367_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":240_w0" to="-241" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="241" to=":240_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":26_c0" to=":26_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":26_w0" to="-27" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="38" to=":26_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":26_w1" to=":26_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":26_w1" to="-38" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="27" to=":26_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":266_c0" to=":266_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":266_c1" to=":266_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":266_c2" to=":266_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":266_w0" to=":266_c2" fromLane="0" toLane="0" tl="266" linkIndex="9" dir="s" state="M"/>
    <connection from=":266_w0" to="664" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-670" to=":266_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":266_w1" to=":266_c0" fromLane="0" toLane="0" tl="266" linkIndex="7" dir="s" state="M"/>
    <connection from=":266_w1" to="670" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="267" to=":266_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":266_w2" to=":266_c1" fromLane="0" toLane="0" tl="266" linkIndex="8" dir="s" state="M"/>
    <connection from=":266_w2" to="-267" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-664" to=":266_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":281_c0" to=":281_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":281_w0" to="-421" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="282" to=":281_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":281_w1" to=":281_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":281_w1" to="-282" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="421" to=":281_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":29_c0" to=":29_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":29_c1" to=":29_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":29_c2" to=":29_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":29_c3" to=":29_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":29_c4" to=":29_w4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":29_w0" to=":29_c4" fromLane="0" toLane="0" tl="29" linkIndex="24" dir="s" state="M"/>
    <connection from=":29_w0" to="-30" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-38" to=":29_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":29_w1" to=":29_c0" fromLane="0" toLane="0" tl="29" linkIndex="20" dir="s" state="M"/>
    <connection from=":29_w1" to="38" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-96" to=":29_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":29_w2" to=":29_c1" fromLane="0" toLane="0" tl="29" linkIndex="21" dir="s" state="M"/>
    <connection from=":29_w2" to="96" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-40" to=":29_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":29_w3" to=":29_c2" fromLane="0" toLane="0" tl="29" linkIndex="22" dir="s" state="M"/>
    <connection from=":29_w3" to="40" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-62" to=":29_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":29_w4" to=":29_c3" fromLane="0" toLane="0" tl="29" linkIndex="23" dir="s" state="M"/>
    <connection from=":29_w4" to="62" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="30" to=":29_w4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":31_c0" to=":31_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":31_c1" to=":31_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":31_c2" to=":31_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":31_w0" to=":31_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":31_w0" to="221" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="32" to=":31_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":31_w1" to=":31_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":31_w1" to="-32" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-237" to=":31_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":31_w2" to=":31_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":31_w2" to="237" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-221" to=":31_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":33_w0" to="-34" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="34" to=":33_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":363_c0" to=":363_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":363_w0" to="1368" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="364" to=":363_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":363_w1" to=":363_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":363_w1" to="-364" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1368" to=":363_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":365_c0" to=":365_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":365_c1" to=":365_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":365_c2" to=":365_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":365_c3" to=":365_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":365_w0" to=":365_c3" fromLane="0" toLane="0" tl="365" linkIndex="18" dir="s" state="M"/>
    <connection from=":365_w0" to="401" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="366" to=":365_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":365_w1" to=":365_c0" fromLane="0" toLane="0" tl="365" linkIndex="15" dir="s" state="M"/>
    <connection from=":365_w1" to="-366" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-381" to=":365_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":365_w2" to=":365_c1" fromLane="0" toLane="0" tl="365" linkIndex="16" dir="s" state="M"/>
    <connection from=":365_w2" to="381" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-389" to=":365_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":365_w3" to=":365_c2" fromLane="0" toLane="0" tl="365" linkIndex="17" dir="s" state="M"/>
    <connection from=":365_w3" to="389" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-401" to=":365_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":380_w0" to="-381" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="381" to=":380_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":388_w0" to="-389" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="389" to=":388_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":39_c0" to=":39_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":39_w0" to="-40" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1885" to=":39_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":39_w1" to=":39_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":39_w1" to="-1885" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="40" to=":39_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":4_c0" to=":4_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":4_c1" to=":4_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":4_c2" to=":4_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":4_c3" to=":4_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":4_w0" to=":4_c3" fromLane="0" toLane="0" tl="4" linkIndex="18" dir="s" state="M"/>
    <connection from=":4_w0" to="34" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="5" to=":4_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":4_w1" to=":4_c0" fromLane="0" toLane="0" tl="4" linkIndex="15" dir="s" state="M"/>
    <connection from=":4_w1" to="-5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-30" to=":4_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":4_w2" to=":4_c1" fromLane="0" toLane="0" tl="4" linkIndex="16" dir="s" state="M"/>
    <connection from=":4_w2" to="30" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-32" to=":4_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":4_w3" to=":4_c2" fromLane="0" toLane="0" tl="4" linkIndex="17" dir="s" state="M"/>
    <connection from=":4_w3" to="32" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-34" to=":4_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":400_c0" to=":400_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":400_w0" to="421" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="401" to=":400_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":400_w1" to=":400_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":400_w1" to="-401" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-421" to=":400_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":407_c0" to=":407_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":407_c1" to=":407_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":407_c2" to=":407_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":407_w0" to=":407_c2" fromLane="0" toLane="0" tl="407" linkIndex="8" dir="s" state="M"/>
    <connection from=":407_w0" to="429" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-435" to=":407_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":407_w1" to=":407_c0" fromLane="0" toLane="0" tl="407" linkIndex="6" dir="s" state="M"/>
    <connection from=":407_w1" to="435" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="408" to=":407_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":407_w2" to=":407_c1" fromLane="0" toLane="0" tl="407" linkIndex="7" dir="s" state="M"/>
    <connection from=":407_w2" to="-408" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-429" to=":407_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":411_c0" to=":411_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":411_c1" to=":411_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":411_c2" to=":411_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":411_w0" to=":411_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":411_w0" to="-412" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-696" to=":411_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":411_w1" to=":411_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":411_w1" to="696" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-690" to=":411_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":411_w2" to=":411_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":411_w2" to="690" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="412" to=":411_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":428_w0" to="-429" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="429" to=":428_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":434_c0" to=":434_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":434_c1" to=":434_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":434_c2" to=":434_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":434_w0" to=":434_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":434_w0" to="674" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-682" to=":434_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":434_w1" to=":434_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":434_w1" to="682" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="435" to=":434_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":434_w2" to=":434_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":434_w2" to="-435" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-674" to=":434_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":6_c0" to=":6_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":6_w0" to="211" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="7" to=":6_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":6_w1" to=":6_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":6_w1" to="-7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-211" to=":6_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":61_c0" to=":61_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":61_c1" to=":61_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":61_c2" to=":61_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":61_w0" to=":61_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":61_w0" to="272" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="62" to=":61_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":61_w1" to=":61_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":61_w1" to="-62" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-2304" to=":61_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":61_w2" to=":61_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":61_w2" to="2304" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-272" to=":61_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":663_c0" to=":663_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":663_c1" to=":663_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":663_c2" to=":663_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":663_c3" to=":663_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":663_w0" to=":663_c3" fromLane="0" toLane="0" tl="663" linkIndex="17" dir="s" state="M"/>
    <connection from=":663_w0" to="951" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-947" to=":663_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":663_w1" to=":663_c0" fromLane="0" toLane="0" tl="663" linkIndex="14" dir="s" state="M"/>
    <connection from=":663_w1" to="947" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="664" to=":663_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":663_w2" to=":663_c1" fromLane="0" toLane="0" tl="663" linkIndex="15" dir="s" state="M"/>
    <connection from=":663_w2" to="-664" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-957" to=":663_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":663_w3" to=":663_c2" fromLane="0" toLane="0" tl="663" linkIndex="16" dir="s" state="M"/>
    <connection from=":663_w3" to="957" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-951" to=":663_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":669_c0" to=":669_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":669_c1" to=":669_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":669_c2" to=":669_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":669_c3" to=":669_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":669_w0" to=":669_c3" fromLane="0" toLane="0" tl="669" linkIndex="17" dir="s" state="M"/>
    <connection from=":669_w0" to="1495" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1485" to=":669_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":669_w1" to=":669_c0" fromLane="0" toLane="0" tl="669" linkIndex="14" dir="s" state="M"/>
    <connection from=":669_w1" to="1485" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="674" to=":669_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":669_w2" to=":669_c1" fromLane="0" toLane="0" tl="669" linkIndex="15" dir="s" state="M"/>
    <connection from=":669_w2" to="-674" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="670" to=":669_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":669_w3" to=":669_c2" fromLane="0" toLane="0" tl="669" linkIndex="16" dir="s" state="M"/>
    <connection from=":669_w3" to="-670" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1495" to=":669_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":681_c0" to=":681_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":681_c1" to=":681_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":681_c2" to=":681_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":681_c3" to=":681_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":681_w0" to=":681_c3" fromLane="0" toLane="0" tl="681" linkIndex="17" dir="s" state="M"/>
    <connection from=":681_w0" to="1180" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1166" to=":681_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":681_w1" to=":681_c0" fromLane="0" toLane="0" tl="681" linkIndex="14" dir="s" state="M"/>
    <connection from=":681_w1" to="1166" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1204" to=":681_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":681_w2" to=":681_c1" fromLane="0" toLane="0" tl="681" linkIndex="15" dir="s" state="M"/>
    <connection from=":681_w2" to="1204" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="682" to=":681_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":681_w3" to=":681_c2" fromLane="0" toLane="0" tl="681" linkIndex="16" dir="s" state="M"/>
    <connection from=":681_w3" to="-682" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1180" to=":681_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":689_c0" to=":689_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":689_w0" to="-800" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="690" to=":689_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":689_w1" to=":689_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":689_w1" to="-690" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="800" to=":689_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":695_c0" to=":695_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":695_c1" to=":695_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":695_c2" to=":695_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":695_c3" to=":695_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":695_w0" to=":695_c3" fromLane="0" toLane="0" tl="695" linkIndex="17" dir="s" state="M"/>
    <connection from=":695_w0" to="-696" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1311" to=":695_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":695_w1" to=":695_c0" fromLane="0" toLane="0" tl="695" linkIndex="14" dir="s" state="M"/>
    <connection from=":695_w1" to="1311" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1357" to=":695_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":695_w2" to=":695_c1" fromLane="0" toLane="0" tl="695" linkIndex="15" dir="s" state="M"/>
    <connection from=":695_w2" to="1357" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1307" to=":695_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":695_w3" to=":695_c2" fromLane="0" toLane="0" tl="695" linkIndex="16" dir="s" state="M"/>
    <connection from=":695_w3" to="1307" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="696" to=":695_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":801_c0" to=":801_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":801_c1" to=":801_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":801_c2" to=":801_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":801_w0" to=":801_c2" fromLane="0" toLane="0" tl="801" linkIndex="8" dir="s" state="M"/>
    <connection from=":801_w0" to="-802" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1365" to=":801_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":801_w1" to=":801_c0" fromLane="0" toLane="0" tl="801" linkIndex="6" dir="s" state="M"/>
    <connection from=":801_w1" to="1365" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1361" to=":801_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":801_w2" to=":801_c1" fromLane="0" toLane="0" tl="801" linkIndex="7" dir="s" state="M"/>
    <connection from=":801_w2" to="1361" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="802" to=":801_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":835_c0" to=":835_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":835_w0" to="-1307" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="836" to=":835_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":835_w1" to=":835_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":835_w1" to="-836" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1307" to=":835_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":946_c0" to=":946_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":946_w0" to="-947" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="2061" to=":946_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":946_w1" to=":946_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":946_w1" to="-2061" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="947" to=":946_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":95_c0" to=":95_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":95_c1" to=":95_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":95_c2" to=":95_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":95_c3" to=":95_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":95_w0" to=":95_c3" fromLane="0" toLane="0" tl="95" linkIndex="19" dir="s" state="M"/>
    <connection from=":95_w0" to="800" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-836" to=":95_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":95_w1" to=":95_c0" fromLane="0" toLane="0" tl="95" linkIndex="16" dir="s" state="M"/>
    <connection from=":95_w1" to="836" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-802" to=":95_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":95_w2" to=":95_c1" fromLane="0" toLane="0" tl="95" linkIndex="17" dir="s" state="M"/>
    <connection from=":95_w2" to="802" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="96" to=":95_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":95_w3" to=":95_c2" fromLane="0" toLane="0" tl="95" linkIndex="18" dir="s" state="M"/>
    <connection from=":95_w3" to="-96" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-800" to=":95_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":950_w0" to="-951" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="951" to=":950_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":956_c0" to=":956_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":956_c1" to=":956_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":956_c2" to=":956_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":956_w0" to=":956_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":956_w0" to="1481" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="957" to=":956_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":956_w1" to=":956_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":956_w1" to="-957" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1368" to=":956_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":956_w2" to=":956_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":956_w2" to="-1368" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1481" to=":956_w2" fromLane="0" toLane="0" dir="s" state="M"/>
</net>
