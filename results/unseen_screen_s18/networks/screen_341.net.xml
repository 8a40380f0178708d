<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-21T11:45:58.500070+00:00 by Eclipse SUMO netgenerate 1.28.0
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
        <output-file value="results/unseen_screen_s18/networks/screen_341.net.xml"/>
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
        <seed value="341"/>
    </random_number>

</netgenerateConfiguration>
-->

<net version="1.20" junctionCornerDetail="5" walkingareas="true" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="592.28,242.42" convBoundary="0.00,0.00,1117.72,886.81" origBoundary="-592.28,-242.42,525.44,644.39" projParameter="!"/>

    <edge id=":1_0" function="internal">
        <lane id=":1_0_0" index="0" disallow="pedestrian" speed="6.24" length="5.96" shape="599.56,254.92 597.06,253.34 594.91,253.14 594.20,253.60"/>
    </edge>
    <edge id=":1_1" function="internal">
        <lane id=":1_1_0" index="0" disallow="pedestrian" speed="13.89" length="25.34" shape="599.56,254.92 593.95,250.27 589.77,247.45 585.13,245.50 578.15,243.42"/>
        <lane id=":1_1_1" index="1" disallow="pedestrian" speed="13.89" length="25.34" shape="601.63,252.49 595.71,247.57 591.29,244.60 586.39,242.54 579.01,240.34"/>
    </edge>
    <edge id=":1_3" function="internal">
        <lane id=":1_3_0" index="0" disallow="pedestrian" speed="13.89" length="21.33" shape="601.63,252.49 596.01,247.58 592.55,243.56 590.55,238.76 589.97,235.44"/>
    </edge>
    <edge id=":1_15" function="internal">
        <lane id=":1_15_0" index="0" disallow="pedestrian" speed="6.24" length="4.27" shape="594.20,253.60 593.09,254.32 591.61,256.87"/>
    </edge>
    <edge id=":1_16" function="internal">
        <lane id=":1_16_0" index="0" disallow="pedestrian" speed="13.89" length="4.00" shape="589.97,235.44 589.28,231.50"/>
    </edge>
    <edge id=":1_4" function="internal">
        <lane id=":1_4_0" index="0" disallow="pedestrian" speed="13.89" length="17.79" shape="595.63,230.69 596.38,237.19 597.31,241.84 599.42,245.75 600.87,247.21"/>
    </edge>
    <edge id=":1_5" function="internal">
        <lane id=":1_5_0" index="0" disallow="pedestrian" speed="13.89" length="26.19" shape="595.63,230.69 596.40,238.60 596.11,244.10 594.57,249.45 591.61,256.87"/>
        <lane id=":1_5_1" index="1" disallow="pedestrian" speed="13.89" length="26.19" shape="592.45,231.09 593.18,238.52 592.89,243.69 591.43,248.70 588.65,255.67"/>
    </edge>
    <edge id=":1_7" function="internal">
        <lane id=":1_7_0" index="0" disallow="pedestrian" speed="8.47" length="16.93" shape="592.45,231.09 592.26,236.74 589.95,240.17 585.54,241.37 582.99,240.97"/>
    </edge>
    <edge id=":1_17" function="internal">
        <lane id=":1_17_0" index="0" disallow="pedestrian" speed="13.89" length="4.01" shape="600.87,247.21 603.71,250.05"/>
    </edge>
    <edge id=":1_18" function="internal">
        <lane id=":1_18_0" index="0" disallow="pedestrian" speed="8.47" length="4.03" shape="582.99,240.97 579.01,240.34"/>
    </edge>
    <edge id=":1_8" function="internal">
        <lane id=":1_8_0" index="0" disallow="pedestrian" speed="6.20" length="6.35" shape="579.88,237.26 582.96,237.68 585.02,236.93 585.52,236.01"/>
    </edge>
    <edge id=":1_9" function="internal">
        <lane id=":1_9_0" index="0" disallow="pedestrian" speed="13.89" length="27.27" shape="579.88,237.26 586.60,239.49 592.55,242.24 598.13,245.70 603.71,250.05"/>
    </edge>
    <edge id=":1_10" function="internal">
        <lane id=":1_10_0" index="0" disallow="pedestrian" speed="9.85" length="19.84" shape="579.88,237.26 585.89,239.95 589.35,243.92 590.27,249.16 589.62,251.75"/>
    </edge>
    <edge id=":1_19" function="internal">
        <lane id=":1_19_0" index="0" disallow="pedestrian" speed="6.20" length="4.25" shape="585.52,236.01 586.07,235.00 586.10,231.90"/>
    </edge>
    <edge id=":1_20" function="internal">
        <lane id=":1_20_0" index="0" disallow="pedestrian" speed="9.85" length="4.04" shape="589.62,251.75 588.65,255.67"/>
    </edge>
    <edge id=":1_11" function="internal">
        <lane id=":1_11_0" index="0" disallow="pedestrian" speed="8.05" length="11.54" shape="585.68,254.47 586.42,250.78 585.42,247.70 582.66,245.25 581.88,244.93"/>
    </edge>
    <edge id=":1_12" function="internal">
        <lane id=":1_12_0" index="0" disallow="pedestrian" speed="13.89" length="23.33" shape="585.68,254.47 587.53,248.61 587.83,243.91 587.17,238.85 586.10,231.90"/>
        <lane id=":1_12_1" index="1" disallow="pedestrian" speed="13.89" length="23.33" shape="585.68,254.47 588.03,248.59 589.44,243.83 589.86,238.65 589.28,231.50"/>
    </edge>
    <edge id=":1_14" function="internal">
        <lane id=":1_14_0" index="0" disallow="pedestrian" speed="9.09" length="19.17" shape="585.68,254.47 589.04,248.68 593.16,246.01 598.05,246.47 600.29,247.89"/>
    </edge>
    <edge id=":1_21" function="internal">
        <lane id=":1_21_0" index="0" disallow="pedestrian" speed="8.05" length="4.02" shape="581.88,244.93 578.15,243.42"/>
    </edge>
    <edge id=":1_22" function="internal">
        <lane id=":1_22_0" index="0" disallow="pedestrian" speed="9.09" length="4.04" shape="600.29,247.89 603.71,250.05"/>
    </edge>
    <edge id=":1_c0" function="crossing" crossingEdges="23 -23">
        <lane id=":1_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="603.22,247.54 597.00,254.84" outlineShape="604.74,248.83 598.52,256.14 597.36,255.32 596.30,254.91 595.35,254.93 594.49,255.36 595.47,253.55 601.70,246.24 601.83,246.09"/>
    </edge>
    <edge id=":1_c1" function="crossing" crossingEdges="5 -5">
        <lane id=":1_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="584.77,234.09 597.47,232.47" outlineShape="584.52,232.10 597.21,230.49 597.64,234.47 585.02,236.07 582.93,235.93 583.78,235.50 584.33,234.72 584.58,233.59"/>
    </edge>
    <edge id=":1_c2" function="crossing" crossingEdges="41 -41">
        <lane id=":1_c2_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="579.64,245.50 582.24,236.27" outlineShape="577.71,244.96 580.32,235.72 581.78,236.00 582.93,235.93 583.78,235.50 584.33,234.72 584.17,236.81 581.56,246.05 581.43,246.50 580.41,245.92"/>
    </edge>
    <edge id=":1_c3" function="crossing" crossingEdges="3 -3">
        <lane id=":1_c3_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="593.85,255.62 584.95,252.02" outlineShape="593.10,257.47 584.20,253.87 584.10,253.83 584.20,253.87 584.73,251.86 584.62,250.06 584.42,249.65 585.70,250.16 594.60,253.76 596.30,254.91 595.35,254.93 594.49,255.36 593.74,256.20"/>
    </edge>
    <edge id=":1_w0" function="walkingarea">
        <lane id=":1_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.35" width="4.00" shape="593.10,257.47 594.95,258.22 597.22,257.66 598.52,256.14 597.36,255.32 596.30,254.91 595.35,254.93 594.49,255.36 593.74,256.20"/>
    </edge>
    <edge id=":1_w1" function="walkingarea">
        <lane id=":1_w1_0" index="0" allow="pedestrian" speed="2.78" length="12.52" width="4.00" shape="604.74,248.83 606.04,247.31 599.20,230.24 597.21,230.49 597.68,234.82 598.05,238.19 598.62,240.94 599.72,243.41 601.65,245.93"/>
    </edge>
    <edge id=":1_w2" function="walkingarea">
        <lane id=":1_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.36" width="4.00" shape="584.52,232.10 582.53,232.36 580.86,233.80 580.32,235.72 581.78,236.00 582.93,235.93 583.78,235.50 584.33,234.72 584.58,233.59"/>
    </edge>
    <edge id=":1_w3" function="walkingarea">
        <lane id=":1_w3_0" index="0" allow="pedestrian" speed="2.78" length="6.81" width="4.00" shape="577.71,244.96 577.17,246.89 582.34,253.12 584.20,253.87 584.73,251.86 584.62,250.06 583.86,248.47 582.46,247.09 580.41,245.92"/>
    </edge>
    <edge id=":102_0" function="internal">
        <lane id=":102_0_0" index="0" disallow="pedestrian" speed="7.18" length="14.82" shape="614.71,404.18 611.70,407.33 608.80,408.29 606.01,407.06 603.32,403.63"/>
    </edge>
    <edge id=":102_1" function="internal">
        <lane id=":102_1_0" index="0" disallow="pedestrian" speed="5.42" length="7.84" shape="606.08,402.02 607.51,403.83 608.99,404.49 610.52,403.98 612.11,402.31"/>
    </edge>
    <edge id=":102_c0" function="crossing" crossingEdges="-115 115">
        <lane id=":102_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="609.65,403.00 614.84,406.74" outlineShape="610.82,401.38 616.01,405.12 614.07,408.66 615.36,408.21 617.63,406.29 616.01,405.12 613.67,408.37 608.48,404.62 608.07,402.02 608.53,402.41 609.08,402.58 609.64,402.47 610.22,402.07"/>
    </edge>
    <edge id=":102_w0" function="walkingarea">
        <lane id=":102_w0_0" index="0" allow="pedestrian" speed="2.78" length="10.63" width="4.00" shape="601.94,404.44 600.21,405.44 602.28,407.58 605.27,408.94 608.74,409.52 612.25,409.28 615.36,408.21 617.63,406.29 616.01,405.12 613.52,408.01 611.08,409.70 608.71,410.19 606.39,409.48 604.13,407.56"/>
    </edge>
    <edge id=":102_w1" function="walkingarea">
        <lane id=":102_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.18" width="4.00" shape="610.82,401.38 609.19,400.21 607.47,401.21 607.99,401.96 608.53,402.41 609.08,402.58 609.64,402.47 610.22,402.07"/>
    </edge>
    <edge id=":1026_w0" function="walkingarea">
        <lane id=":1026_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.80" width="2.00" shape="938.10,687.63 936.73,689.08 948.25,676.86 946.88,678.31"/>
    </edge>
    <edge id=":111_0" function="internal">
        <lane id=":111_0_0" index="0" disallow="pedestrian" speed="6.47" length="3.06" shape="709.82,143.89 709.21,141.97 708.57,141.14"/>
    </edge>
    <edge id=":111_1" function="internal">
        <lane id=":111_1_0" index="0" disallow="pedestrian" speed="8.66" length="10.51" shape="712.97,143.35 712.79,140.52 713.30,138.02 714.48,135.83 716.34,133.96"/>
    </edge>
    <edge id=":111_6" function="internal">
        <lane id=":111_6_0" index="0" disallow="pedestrian" speed="6.47" length="4.48" shape="708.57,141.14 708.14,140.58 706.61,139.71 704.62,139.38"/>
    </edge>
    <edge id=":111_2" function="internal">
        <lane id=":111_2_0" index="0" disallow="pedestrian" speed="7.19" length="7.04" shape="718.31,136.49 717.09,137.72 716.32,139.19 716.00,140.88 716.12,142.80"/>
    </edge>
    <edge id=":111_3" function="internal">
        <lane id=":111_3_0" index="0" disallow="pedestrian" speed="13.78" length="14.50" shape="718.31,136.49 714.82,138.78 712.02,139.62 708.94,139.62 704.62,139.38"/>
    </edge>
    <edge id=":111_4" function="internal">
        <lane id=":111_4_0" index="0" disallow="pedestrian" speed="12.70" length="12.27" shape="704.72,136.18 708.38,136.42 711.00,136.50 713.39,135.87 716.34,133.96"/>
    </edge>
    <edge id=":111_5" function="internal">
        <lane id=":111_5_0" index="0" disallow="pedestrian" speed="8.69" length="14.31" shape="704.72,136.18 709.30,136.72 712.73,138.00 715.00,140.03 716.12,142.80"/>
    </edge>
    <edge id=":111_c0" function="crossing" crossingEdges="415 -415">
        <lane id=":111_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="717.36,140.56 707.90,142.19" outlineShape="717.70,142.53 708.24,144.16 707.99,143.22 707.59,142.44 707.06,141.82 706.37,141.38 705.55,141.09 707.56,140.22 717.02,138.59 718.70,138.30 718.17,139.02 717.83,139.77 717.64,140.61 717.59,141.53"/>
    </edge>
    <edge id=":111_c1" function="crossing" crossingEdges="423 -423">
        <lane id=":111_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="713.78,133.93 717.71,138.98" outlineShape="715.36,132.70 719.29,137.75 718.65,138.34 718.17,139.02 717.83,139.77 717.64,140.61 717.59,141.53 717.66,142.17 711.85,134.70 713.48,134.00"/>
    </edge>
    <edge id=":111_c2" function="crossing" crossingEdges="-112 112">
        <lane id=":111_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="706.57,141.04 706.77,134.64" outlineShape="704.58,140.98 704.77,134.58 707.13,134.73 708.77,134.88 708.77,134.71 708.57,141.10 707.99,143.24 707.59,142.44 707.06,141.82 706.37,141.38 705.55,141.09"/>
    </edge>
    <edge id=":111_w0" function="walkingarea">
        <lane id=":111_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.76" width="4.00" shape="704.58,140.98 704.51,142.98 706.27,144.50 708.24,144.16 707.99,143.22 707.59,142.44 707.06,141.82 706.37,141.38 705.55,141.09"/>
    </edge>
    <edge id=":111_w1" function="walkingarea">
        <lane id=":111_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.81" width="4.00" shape="717.70,142.53 719.67,142.19 720.52,139.33 719.29,137.75 718.65,138.34 718.17,139.02 717.83,139.77 717.64,140.61 717.59,141.53"/>
    </edge>
    <edge id=":111_w2" function="walkingarea">
        <lane id=":111_w2_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="715.36,132.70 714.13,131.12 704.84,132.58 704.77,134.58 707.13,134.73 708.96,134.90 710.49,134.94 711.92,134.69 713.48,134.00"/>
    </edge>
    <edge id=":113_w0" function="walkingarea">
        <lane id=":113_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.80" width="2.00" shape="571.94,-0.61 573.93,-0.81 557.21,0.81 559.20,0.61"/>
    </edge>
    <edge id=":116_0" function="internal">
        <lane id=":116_0_0" index="0" disallow="pedestrian" speed="13.89" length="17.53" shape="768.39,326.13 763.73,322.54 759.53,321.58 754.71,321.88 752.21,321.97"/>
    </edge>
    <edge id=":116_1" function="internal">
        <lane id=":116_1_0" index="0" disallow="pedestrian" speed="13.89" length="25.55" shape="768.39,326.13 763.65,321.60 759.74,317.67 756.38,312.81 753.29,305.47"/>
        <lane id=":116_1_1" index="1" disallow="pedestrian" speed="13.89" length="25.55" shape="768.39,326.13 764.11,321.39 761.21,317.03 758.89,311.80 756.33,304.46"/>
    </edge>
    <edge id=":116_3" function="internal">
        <lane id=":116_3_0" index="0" disallow="pedestrian" speed="9.91" length="5.20" shape="768.39,326.13 765.44,321.85"/>
    </edge>
    <edge id=":116_14" function="internal">
        <lane id=":116_14_0" index="0" disallow="pedestrian" speed="13.89" length="4.01" shape="752.21,321.97 748.20,322.10"/>
    </edge>
    <edge id=":116_15" function="internal">
        <lane id=":116_15_0" index="0" disallow="pedestrian" speed="9.91" length="16.04" shape="765.44,321.85 764.69,317.27 766.15,312.41 769.81,307.25"/>
    </edge>
    <edge id=":116_4" function="internal">
        <lane id=":116_4_0" index="0" disallow="pedestrian" speed="8.18" length="9.16" shape="774.57,311.53 771.46,315.50 769.77,318.88 769.74,319.21"/>
    </edge>
    <edge id=":116_5" function="internal">
        <lane id=":116_5_0" index="0" disallow="pedestrian" speed="13.89" length="25.34" shape="774.57,311.53 769.17,316.37 762.97,319.75 755.98,321.66 752.21,321.88"/>
        <lane id=":116_5_1" index="1" disallow="pedestrian" speed="13.89" length="22.54" shape="772.19,309.39 767.32,313.75 761.71,316.79 755.38,318.51 752.33,318.68"/>
    </edge>
    <edge id=":116_7" function="internal">
        <lane id=":116_7_0" index="0" disallow="pedestrian" speed="8.50" length="10.07" shape="772.19,309.39 767.31,313.41 763.59,313.86"/>
    </edge>
    <edge id=":116_16" function="internal">
        <lane id=":116_16_0" index="0" disallow="pedestrian" speed="8.18" length="4.98" shape="769.74,319.21 769.51,321.68 770.68,323.89"/>
    </edge>
    <edge id=":116_17" function="internal">
        <lane id=":116_17_0" index="0" disallow="pedestrian" speed="13.89" length="4.02" shape="752.21,321.88 748.20,322.10"/>
        <lane id=":116_17_1" index="1" disallow="pedestrian" speed="13.89" length="4.02" shape="752.33,318.68 748.32,318.91"/>
    </edge>
    <edge id=":116_18" function="internal">
        <lane id=":116_18_0" index="0" disallow="pedestrian" speed="8.50" length="12.44" shape="763.59,313.86 763.05,313.92 759.38,310.94 756.33,304.46"/>
    </edge>
    <edge id=":116_8" function="internal">
        <lane id=":116_8_0" index="0" disallow="pedestrian" speed="6.18" length="7.00" shape="759.36,303.44 760.84,306.46 762.68,307.74 764.05,307.46"/>
    </edge>
    <edge id=":116_9" function="internal">
        <lane id=":116_9_0" index="0" disallow="pedestrian" speed="13.89" length="23.66" shape="759.36,303.44 761.48,309.63 763.59,314.55 766.40,319.02 770.68,323.89"/>
    </edge>
    <edge id=":116_10" function="internal">
        <lane id=":116_10_0" index="0" disallow="pedestrian" speed="9.16" length="4.80" shape="759.36,303.44 760.26,308.16"/>
    </edge>
    <edge id=":116_19" function="internal">
        <lane id=":116_19_0" index="0" disallow="pedestrian" speed="6.18" length="4.19" shape="764.05,307.46 764.87,307.29 767.43,305.11"/>
    </edge>
    <edge id=":116_20" function="internal">
        <lane id=":116_20_0" index="0" disallow="pedestrian" speed="9.16" length="19.30" shape="760.26,308.16 760.68,310.43 759.28,315.33 755.16,318.16 748.32,318.91"/>
    </edge>
    <edge id=":116_11" function="internal">
        <lane id=":116_11_0" index="0" disallow="pedestrian" speed="6.32" length="6.58" shape="748.54,312.51 751.54,312.17 753.33,310.88 753.67,309.56"/>
    </edge>
    <edge id=":116_12" function="internal">
        <lane id=":116_12_0" index="0" disallow="pedestrian" speed="13.89" length="18.35" shape="748.54,312.51 755.88,312.40 761.87,311.48 766.52,309.77"/>
    </edge>
    <edge id=":116_13" function="internal">
        <lane id=":116_13_0" index="0" disallow="pedestrian" speed="13.89" length="24.57" shape="748.43,315.71 755.92,316.16 761.37,317.28 765.92,319.66 770.68,323.89"/>
    </edge>
    <edge id=":116_21" function="internal">
        <lane id=":116_21_0" index="0" disallow="pedestrian" speed="6.32" length="4.18" shape="753.67,309.56 753.91,308.65 753.29,305.47"/>
    </edge>
    <edge id=":116_22" function="internal">
        <lane id=":116_22_0" index="0" disallow="pedestrian" speed="13.89" length="4.14" shape="766.52,309.77 769.81,307.25"/>
    </edge>
    <edge id=":116_c0" function="crossing" crossingEdges="243 -243">
        <lane id=":116_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="770.42,321.34 765.85,325.82" outlineShape="771.89,322.70 767.25,327.25 764.20,324.64 764.45,324.39 769.02,319.92 771.45,318.84 771.05,320.41 771.18,321.72"/>
    </edge>
    <edge id=":116_c1" function="crossing" crossingEdges="249 -249">
        <lane id=":116_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="764.90,305.53 774.43,314.08" outlineShape="766.24,304.04 775.76,312.59 773.80,314.94 773.26,315.72 773.09,315.57 763.56,307.02 762.25,305.35 763.08,305.79 764.03,305.72 765.08,305.14"/>
    </edge>
    <edge id=":116_c2" function="crossing" crossingEdges="279 -279">
        <lane id=":116_c2_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="752.41,307.88 761.51,304.83" outlineShape="751.78,305.98 760.88,302.93 761.51,304.40 762.24,305.35 763.08,305.79 764.02,305.72 762.15,306.73 753.04,309.77 751.17,310.40 751.84,309.77 752.18,308.80 752.16,307.53"/>
    </edge>
    <edge id=":116_c3" function="crossing" crossingEdges="-117 117">
        <lane id=":116_c3_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="750.14,323.77 750.60,310.98" outlineShape="748.15,323.70 748.60,310.91 750.05,310.82 751.12,310.44 751.84,309.77 752.16,308.87 752.60,311.05 752.14,323.85 752.15,323.61"/>
    </edge>
    <edge id=":116_w0" function="walkingarea">
        <lane id=":116_w0_0" index="0" allow="pedestrian" speed="2.78" length="12.29" width="4.00" shape="748.15,323.70 748.07,325.70 765.82,328.65 767.25,327.25 764.15,324.60 761.43,323.32 758.79,323.00 755.90,323.23 752.46,323.60"/>
    </edge>
    <edge id=":116_w1" function="walkingarea">
        <lane id=":116_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.79" width="4.00" shape="771.82,322.77 773.25,321.37 777.25,313.93 775.76,312.59 773.80,314.94 772.37,317.02 771.45,318.84 771.05,320.41 771.18,321.72"/>
    </edge>
    <edge id=":116_w2" function="walkingarea">
        <lane id=":116_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.36" width="4.00" shape="766.24,304.04 764.75,302.71 762.78,302.30 760.88,302.93 761.51,304.40 762.24,305.35 763.08,305.79 764.03,305.72 765.08,305.14"/>
    </edge>
    <edge id=":116_w3" function="walkingarea">
        <lane id=":116_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.55" width="4.00" shape="751.78,305.98 749.88,306.61 748.67,308.91 748.60,310.91 750.05,310.82 751.12,310.44 751.84,309.77 752.18,308.80 752.16,307.53"/>
    </edge>
    <edge id=":119_0" function="internal">
        <lane id=":119_0_0" index="0" disallow="pedestrian" speed="6.48" length="4.82" shape="264.60,257.86 263.64,255.55 262.18,254.11 261.92,254.04"/>
    </edge>
    <edge id=":119_1" function="internal">
        <lane id=":119_1_0" index="0" disallow="pedestrian" speed="13.89" length="20.95" shape="264.60,257.86 263.58,251.76 263.79,247.41 264.37,243.09 264.43,237.04"/>
    </edge>
    <edge id=":119_2" function="internal">
        <lane id=":119_2_0" index="0" disallow="pedestrian" speed="8.09" length="6.28" shape="267.70,257.08 267.05,251.70 267.31,250.88"/>
    </edge>
    <edge id=":119_14" function="internal">
        <lane id=":119_14_0" index="0" disallow="pedestrian" speed="6.48" length="4.28" shape="261.92,254.04 260.20,253.56 257.72,253.88"/>
    </edge>
    <edge id=":119_15" function="internal">
        <lane id=":119_15_0" index="0" disallow="pedestrian" speed="8.09" length="11.66" shape="267.31,250.88 268.23,247.95 271.27,245.84 276.14,245.36"/>
    </edge>
    <edge id=":119_3" function="internal">
        <lane id=":119_3_0" index="0" disallow="pedestrian" speed="6.60" length="7.42" shape="275.95,248.56 272.92,248.88 271.05,250.28 270.49,252.24"/>
    </edge>
    <edge id=":119_4" function="internal">
        <lane id=":119_4_0" index="0" disallow="pedestrian" speed="13.89" length="19.31" shape="275.95,248.56 270.39,248.80 266.71,250.05 263.10,251.90 257.72,253.88"/>
        <lane id=":119_4_1" index="1" disallow="pedestrian" speed="13.89" length="19.31" shape="275.95,248.56 270.22,248.31 266.28,248.50 262.40,249.28 256.86,250.80"/>
    </edge>
    <edge id=":119_6" function="internal">
        <lane id=":119_6_0" index="0" disallow="pedestrian" speed="9.40" length="4.63" shape="275.95,248.56 271.41,247.65"/>
    </edge>
    <edge id=":119_16" function="internal">
        <lane id=":119_16_0" index="0" disallow="pedestrian" speed="6.60" length="4.10" shape="270.49,252.24 270.35,252.75 270.80,256.29"/>
    </edge>
    <edge id=":119_17" function="internal">
        <lane id=":119_17_0" index="0" disallow="pedestrian" speed="9.40" length="13.48" shape="271.41,247.65 271.17,247.60 267.66,245.36 265.41,241.84 264.43,237.04"/>
    </edge>
    <edge id=":119_7" function="internal">
        <lane id=":119_7_0" index="0" disallow="pedestrian" speed="6.69" length="4.37" shape="270.81,236.63 271.29,238.94 272.36,240.63"/>
    </edge>
    <edge id=":119_8" function="internal">
        <lane id=":119_8_0" index="0" disallow="pedestrian" speed="13.89" length="19.79" shape="270.81,236.63 270.74,242.50 270.14,246.56 269.87,250.58 270.80,256.29"/>
    </edge>
    <edge id=":119_9" function="internal">
        <lane id=":119_9_0" index="0" disallow="pedestrian" speed="10.04" length="5.56" shape="267.62,236.83 267.21,241.75 266.93,242.32"/>
    </edge>
    <edge id=":119_18" function="internal">
        <lane id=":119_18_0" index="0" disallow="pedestrian" speed="6.69" length="4.33" shape="272.36,240.63 274.04,241.71 276.33,242.17"/>
    </edge>
    <edge id=":119_19" function="internal">
        <lane id=":119_19_0" index="0" disallow="pedestrian" speed="10.04" length="13.74" shape="266.93,242.32 265.28,245.71 261.83,248.73 256.86,250.80"/>
    </edge>
    <edge id=":119_10" function="internal">
        <lane id=":119_10_0" index="0" disallow="pedestrian" speed="8.29" length="8.15" shape="255.14,244.64 259.32,243.16 262.26,241.40 262.45,241.18"/>
    </edge>
    <edge id=":119_11" function="internal">
        <lane id=":119_11_0" index="0" disallow="pedestrian" speed="13.89" length="20.98" shape="255.14,244.64 261.29,242.95 265.59,242.09 269.97,241.89 276.33,242.17"/>
        <lane id=":119_11_1" index="1" disallow="pedestrian" speed="13.89" length="20.98" shape="256.00,247.72 261.84,246.12 265.94,245.30 270.10,245.10 276.14,245.36"/>
    </edge>
    <edge id=":119_13" function="internal">
        <lane id=":119_13_0" index="0" disallow="pedestrian" speed="9.24" length="5.16" shape="256.00,247.72 261.11,247.05"/>
    </edge>
    <edge id=":119_20" function="internal">
        <lane id=":119_20_0" index="0" disallow="pedestrian" speed="8.29" length="4.73" shape="262.45,241.18 263.97,239.36 264.43,237.04"/>
    </edge>
    <edge id=":119_21" function="internal">
        <lane id=":119_21_0" index="0" disallow="pedestrian" speed="9.24" length="14.45" shape="261.11,247.05 261.35,247.02 265.59,248.22 268.75,251.31 270.80,256.29"/>
    </edge>
    <edge id=":119_c0" function="crossing" crossingEdges="298 -298">
        <lane id=":119_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="271.86,253.96 262.55,256.32" outlineShape="272.35,255.90 263.05,258.26 262.63,257.09 262.06,256.20 261.32,255.59 260.43,255.25 260.10,255.24 262.06,254.38 271.37,252.02 272.35,251.77 272.06,252.58 272.02,254.06"/>
    </edge>
    <edge id=":119_c1" function="crossing" crossingEdges="-120 120">
        <lane id=":119_c1_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="274.42,240.46 273.86,250.04" outlineShape="276.42,240.57 275.86,250.16 274.36,250.23 273.23,250.66 272.46,251.44 272.23,252.09 271.86,249.92 272.43,240.34 272.80,238.24 272.97,238.67 273.54,239.45 274.30,240.02 275.26,240.40"/>
    </edge>
    <edge id=":119_c2" function="crossing" crossingEdges="282 -282">
        <lane id=":119_c2_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="262.96,239.14 272.54,238.52" outlineShape="262.83,237.15 272.41,236.52 272.59,237.70 272.97,238.67 273.54,239.45 274.30,240.02 275.15,240.35 259.35,241.38 260.92,240.44 262.03,239.42 262.67,238.32"/>
    </edge>
    <edge id=":119_c3" function="crossing" crossingEdges="294 -294">
        <lane id=":119_c3_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="260.08,254.89 256.64,242.56" outlineShape="258.15,255.42 254.71,243.09 257.26,242.28 258.49,241.75 258.56,242.02 262.00,254.35 262.24,256.47 262.06,256.20 261.32,255.59 260.43,255.25 259.37,255.20"/>
    </edge>
    <edge id=":119_w0" function="walkingarea">
        <lane id=":119_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="258.15,255.42 258.69,257.35 261.11,258.75 263.05,258.26 262.63,257.09 262.06,256.20 261.32,255.59 260.43,255.25 259.37,255.20"/>
    </edge>
    <edge id=":119_w1" function="walkingarea">
        <lane id=":119_w1_0" index="0" allow="pedestrian" speed="2.78" length="4.08" width="4.00" shape="272.35,255.90 274.29,255.40 275.74,252.15 275.86,250.16 274.36,250.23 273.23,250.66 272.46,251.44 272.06,252.58 272.02,254.06"/>
    </edge>
    <edge id=":119_w2" function="walkingarea">
        <lane id=":119_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.29" width="4.00" shape="276.42,240.57 276.54,238.58 274.40,236.39 272.41,236.52 272.59,237.70 272.97,238.67 273.54,239.45 274.30,240.02 275.26,240.40"/>
    </edge>
    <edge id=":119_w3" function="walkingarea">
        <lane id=":119_w3_0" index="0" allow="pedestrian" speed="2.78" length="6.17" width="4.00" shape="262.83,237.15 260.83,237.28 254.17,241.17 254.71,243.09 257.26,242.28 259.33,241.40 260.92,240.44 262.03,239.42 262.67,238.32"/>
    </edge>
    <edge id=":123_0" function="internal">
        <lane id=":123_0_0" index="0" disallow="pedestrian" speed="7.50" length="9.53" shape="383.25,359.67 380.81,358.58 378.25,359.15 375.57,361.36 375.12,361.97"/>
    </edge>
    <edge id=":123_1" function="internal">
        <lane id=":123_1_0" index="0" disallow="pedestrian" speed="13.89" length="25.33" shape="383.25,359.67 377.51,355.56 372.94,353.68 367.88,353.12 360.68,352.93"/>
        <lane id=":123_1_1" index="1" disallow="pedestrian" speed="13.89" length="25.33" shape="385.25,357.17 379.03,352.69 374.08,350.61 368.60,349.95 360.79,349.73"/>
    </edge>
    <edge id=":123_3" function="internal">
        <lane id=":123_3_0" index="0" disallow="pedestrian" speed="13.15" length="4.02" shape="385.25,357.17 382.30,354.44"/>
    </edge>
    <edge id=":123_14" function="internal">
        <lane id=":123_14_0" index="0" disallow="pedestrian" speed="7.50" length="4.01" shape="375.12,361.97 372.75,365.21"/>
    </edge>
    <edge id=":123_15" function="internal">
        <lane id=":123_15_0" index="0" disallow="pedestrian" speed="13.15" length="15.14" shape="382.30,354.44 381.06,353.29 378.06,349.35 376.25,345.35 375.63,341.30"/>
    </edge>
    <edge id=":123_4" function="internal">
        <lane id=":123_4_0" index="0" disallow="pedestrian" speed="12.16" length="12.32" shape="378.83,341.28 379.37,344.61 380.95,347.95 383.58,351.31 384.31,351.97"/>
    </edge>
    <edge id=":123_5" function="internal">
        <lane id=":123_5_0" index="0" disallow="pedestrian" speed="13.89" length="24.81" shape="378.83,341.28 378.81,347.76 378.24,353.05 376.44,358.44 372.75,365.21"/>
        <lane id=":123_5_1" index="1" disallow="pedestrian" speed="13.89" length="24.81" shape="378.83,341.28 378.36,347.54 376.80,352.33 374.06,357.16 370.03,363.54"/>
    </edge>
    <edge id=":123_7" function="internal">
        <lane id=":123_7_0" index="0" disallow="pedestrian" speed="9.74" length="4.09" shape="378.83,341.28 377.72,345.21"/>
    </edge>
    <edge id=":123_16" function="internal">
        <lane id=":123_16_0" index="0" disallow="pedestrian" speed="12.16" length="4.01" shape="384.31,351.97 387.26,354.68"/>
    </edge>
    <edge id=":123_17" function="internal">
        <lane id=":123_17_0" index="0" disallow="pedestrian" speed="9.74" length="18.09" shape="377.72,345.21 374.34,347.93 368.70,349.44 360.79,349.73"/>
    </edge>
    <edge id=":123_8" function="internal">
        <lane id=":123_8_0" index="0" disallow="pedestrian" speed="8.59" length="11.46" shape="360.90,346.53 367.36,346.40 371.96,345.48 372.23,345.32"/>
    </edge>
    <edge id=":123_9" function="internal">
        <lane id=":123_9_0" index="0" disallow="pedestrian" speed="13.89" length="28.09" shape="360.90,346.53 368.14,347.07 374.91,348.39 381.26,350.81 387.26,354.68"/>
    </edge>
    <edge id=":123_10" function="internal">
        <lane id=":123_10_0" index="0" disallow="pedestrian" speed="9.14" length="5.12" shape="360.90,346.53 365.95,347.39"/>
    </edge>
    <edge id=":123_18" function="internal">
        <lane id=":123_18_0" index="0" disallow="pedestrian" speed="8.59" length="5.57" shape="372.23,345.32 374.72,343.78 375.63,341.30"/>
    </edge>
    <edge id=":123_19" function="internal">
        <lane id=":123_19_0" index="0" disallow="pedestrian" speed="9.14" length="21.12" shape="365.95,347.39 368.66,347.84 372.77,351.12 373.22,356.35 370.03,363.54"/>
    </edge>
    <edge id=":123_11" function="internal">
        <lane id=":123_11_0" index="0" disallow="pedestrian" speed="6.18" length="7.00" shape="364.58,360.19 365.94,357.12 365.75,354.89 364.65,354.01"/>
    </edge>
    <edge id=":123_12" function="internal">
        <lane id=":123_12_0" index="0" disallow="pedestrian" speed="13.89" length="22.49" shape="364.58,360.19 368.73,354.71 372.27,350.99 374.73,347.15 375.63,341.30"/>
    </edge>
    <edge id=":123_13" function="internal">
        <lane id=":123_13_0" index="0" disallow="pedestrian" speed="9.96" length="7.63" shape="367.30,361.86 371.96,355.81"/>
    </edge>
    <edge id=":123_20" function="internal">
        <lane id=":123_20_0" index="0" disallow="pedestrian" speed="6.18" length="4.19" shape="364.65,354.01 363.99,353.49 360.68,352.93"/>
    </edge>
    <edge id=":123_21" function="internal">
        <lane id=":123_21_0" index="0" disallow="pedestrian" speed="9.96" length="17.08" shape="371.96,355.81 372.13,355.58 377.07,352.29 382.11,351.99 387.26,354.68"/>
    </edge>
    <edge id=":123_c0" function="crossing" crossingEdges="299 -299">
        <lane id=":123_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="386.70,352.18 380.69,359.66" outlineShape="388.26,353.43 382.25,360.91 381.10,360.31 379.86,360.30 378.55,360.86 379.13,358.41 385.15,350.93 385.30,350.74 385.88,351.35"/>
    </edge>
    <edge id=":123_c1" function="crossing" crossingEdges="-124 124">
        <lane id=":123_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="374.04,343.30 380.44,343.27" outlineShape="373.93,341.31 380.53,341.27 380.65,343.24 381.31,345.24 380.45,345.27 374.05,345.30 371.50,343.96 372.59,343.52 373.67,342.54"/>
    </edge>
    <edge id=":123_c2" function="crossing" crossingEdges="300 -300">
        <lane id=":123_c2_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="362.63,354.60 362.96,345.00" outlineShape="360.63,354.53 360.96,344.93 364.96,344.96 364.96,345.07 364.62,354.67 364.19,356.75 363.99,355.83 363.33,355.15 362.21,354.71"/>
    </edge>
    <edge id=":123_c3" function="crossing" crossingEdges="310 -310">
        <lane id=":123_c3_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="375.16,364.35 364.26,357.64" outlineShape="374.12,366.05 363.21,359.35 363.13,359.30 363.21,359.35 363.93,357.93 364.19,356.75 363.99,355.83 363.33,355.15 365.31,355.94 376.21,362.64 376.47,362.80 375.68,363.74"/>
    </edge>
    <edge id=":123_w0" function="walkingarea">
        <lane id=":123_w0_0" index="0" allow="pedestrian" speed="2.78" length="5.99" width="4.00" shape="374.12,366.05 375.82,367.10 380.99,362.47 382.25,360.91 381.10,360.31 379.86,360.30 378.55,360.86 377.15,362.01 375.68,363.74"/>
    </edge>
    <edge id=":123_w1" function="walkingarea">
        <lane id=":123_w1_0" index="0" allow="pedestrian" speed="2.78" length="8.96" width="4.00" shape="388.26,353.43 389.52,351.87 382.43,341.26 380.43,341.27 380.65,343.24 381.31,345.24 382.40,347.26 383.92,349.29 385.88,351.35"/>
    </edge>
    <edge id=":123_w2" function="walkingarea">
        <lane id=":123_w2_0" index="0" allow="pedestrian" speed="2.78" length="8.63" width="4.00" shape="374.03,341.30 372.03,341.32 361.03,342.94 360.96,344.93 364.96,344.96 368.23,344.73 370.77,344.25 372.59,343.52 373.67,342.54"/>
    </edge>
    <edge id=":123_w3" function="walkingarea">
        <lane id=":123_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.36" width="4.00" shape="360.63,354.53 360.56,356.53 361.51,358.30 363.21,359.35 363.93,357.93 364.19,356.75 363.99,355.83 363.33,355.15 362.21,354.71"/>
    </edge>
    <edge id=":1235_w0" function="walkingarea">
        <lane id=":1235_w0_0" index="0" allow="pedestrian" speed="2.78" length="11.60" width="2.00" shape="1079.39,490.89 1079.26,492.88 1080.10,479.31 1079.98,481.31"/>
    </edge>
    <edge id=":1249_w0" function="walkingarea">
        <lane id=":1249_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.80" width="2.00" shape="917.89,530.69 916.63,529.14 927.21,542.18 925.95,540.63"/>
    </edge>
    <edge id=":1262_w0" function="walkingarea">
        <lane id=":1262_w0_0" index="0" allow="pedestrian" speed="2.78" length="11.60" width="2.00" shape="156.49,366.96 154.57,366.40 167.62,370.20 165.70,369.64"/>
    </edge>
    <edge id=":137_0" function="internal">
        <lane id=":137_0_0" index="0" disallow="pedestrian" speed="13.89" length="11.38" shape="473.48,433.74 471.52,431.16 470.02,429.52 468.32,428.06 465.78,426.04"/>
        <lane id=":137_0_1" index="1" disallow="pedestrian" speed="13.89" length="11.38" shape="476.07,431.85 473.95,429.07 472.34,427.30 470.52,425.73 467.78,423.54"/>
    </edge>
    <edge id=":137_2" function="internal">
        <lane id=":137_2_0" index="0" disallow="pedestrian" speed="8.97" length="3.05" shape="476.07,431.85 474.82,429.07"/>
    </edge>
    <edge id=":137_7" function="internal">
        <lane id=":137_7_0" index="0" disallow="pedestrian" speed="8.97" length="11.65" shape="474.82,429.07 474.90,425.93 476.29,422.42 478.99,418.55"/>
    </edge>
    <edge id=":137_3" function="internal">
        <lane id=":137_3_0" index="0" disallow="pedestrian" speed="6.82" length="8.15" shape="481.46,420.59 480.30,422.43 479.88,424.29 480.19,426.17 481.23,428.07"/>
    </edge>
    <edge id=":137_4" function="internal">
        <lane id=":137_4_0" index="0" disallow="pedestrian" speed="8.47" length="15.84" shape="481.46,420.59 478.00,423.91 474.57,425.51 471.16,425.39 467.78,423.54"/>
    </edge>
    <edge id=":137_5" function="internal">
        <lane id=":137_5_0" index="0" disallow="pedestrian" speed="7.08" length="6.68" shape="469.79,421.05 471.97,422.18 474.23,422.14 475.97,421.24"/>
    </edge>
    <edge id=":137_6" function="internal">
        <lane id=":137_6_0" index="0" disallow="pedestrian" speed="13.89" length="12.63" shape="469.79,421.05 472.72,423.39 474.66,425.08 476.39,426.98 478.65,429.96"/>
    </edge>
    <edge id=":137_8" function="internal">
        <lane id=":137_8_0" index="0" disallow="pedestrian" speed="7.08" length="4.07" shape="475.97,421.24 476.57,420.93 478.99,418.55"/>
    </edge>
    <edge id=":137_c0" function="crossing" crossingEdges="597 -597">
        <lane id=":137_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="481.34,425.51 471.01,433.08" outlineShape="482.60,427.07 472.19,434.69 470.85,432.90 469.80,431.62 469.72,431.54 482.07,422.50 481.68,423.42 481.53,424.34 481.62,425.26 481.95,426.19"/>
    </edge>
    <edge id=":137_c1" function="crossing" crossingEdges="-138 138">
        <lane id=":137_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="476.48,419.06 481.41,423.15" outlineShape="477.76,417.52 482.69,421.61 482.76,421.67 482.06,422.51 481.68,423.42 481.53,424.34 481.62,425.26 481.95,426.19 474.67,420.16 475.24,419.88 476.48,418.90"/>
    </edge>
    <edge id=":137_c2" function="crossing" crossingEdges="-299 299">
        <lane id=":137_c2_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="466.34,428.54 472.35,421.05" outlineShape="464.78,427.28 470.79,419.80 471.83,420.42 472.92,420.64 474.06,420.46 474.84,420.08 473.91,422.31 467.89,429.79 466.53,428.68"/>
    </edge>
    <edge id=":137_w0" function="walkingarea">
        <lane id=":137_w0_0" index="0" allow="pedestrian" speed="2.78" length="6.36" width="4.00" shape="464.78,427.28 463.52,428.84 470.58,435.87 472.19,434.69 470.85,432.90 469.80,431.62 468.86,430.63 467.83,429.72 466.53,428.68"/>
    </edge>
    <edge id=":137_w1" function="walkingarea">
        <lane id=":137_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.15" width="4.00" shape="482.52,427.13 484.13,425.94 484.23,422.89 482.69,421.61 482.06,422.51 481.68,423.42 481.53,424.34 481.62,425.26 481.95,426.19"/>
    </edge>
    <edge id=":137_w2" function="walkingarea">
        <lane id=":137_w2_0" index="0" allow="pedestrian" speed="2.78" length="4.39" width="4.00" shape="477.76,417.52 476.22,416.25 472.05,418.24 470.79,419.80 471.83,420.42 472.92,420.64 474.06,420.46 475.24,419.88 476.48,418.90"/>
    </edge>
    <edge id=":2_0" function="internal">
        <lane id=":2_0_0" index="0" disallow="pedestrian" speed="6.22" length="10.36" shape="562.44,333.48 560.58,331.12 558.60,330.22 556.50,330.78 554.27,332.81"/>
    </edge>
    <edge id=":2_1" function="internal">
        <lane id=":2_1_0" index="0" disallow="pedestrian" speed="10.71" length="13.04" shape="562.44,333.48 560.27,329.41 558.92,326.02 558.37,323.33 558.64,321.32"/>
    </edge>
    <edge id=":2_2" function="internal">
        <lane id=":2_2_0" index="0" disallow="pedestrian" speed="8.72" length="4.36" shape="564.57,323.72 563.98,325.79 563.89,327.84 563.92,327.99"/>
    </edge>
    <edge id=":2_3" function="internal">
        <lane id=":2_3_0" index="0" disallow="pedestrian" speed="13.89" length="12.74" shape="561.61,322.52 560.03,325.91 558.56,328.03 556.79,329.97 554.27,332.81"/>
    </edge>
    <edge id=":2_6" function="internal">
        <lane id=":2_6_0" index="0" disallow="pedestrian" speed="8.72" length="4.11" shape="563.92,327.99 564.30,329.87 565.20,331.87"/>
    </edge>
    <edge id=":2_4" function="internal">
        <lane id=":2_4_0" index="0" disallow="pedestrian" speed="13.89" length="11.75" shape="551.81,330.76 554.14,328.15 555.80,326.38 557.17,324.44 558.64,321.32"/>
    </edge>
    <edge id=":2_5" function="internal">
        <lane id=":2_5_0" index="0" disallow="pedestrian" speed="7.79" length="5.10" shape="551.81,330.76 555.46,327.45 555.62,327.40"/>
    </edge>
    <edge id=":2_7" function="internal">
        <lane id=":2_7_0" index="0" disallow="pedestrian" speed="7.79" length="11.89" shape="555.62,327.40 558.90,326.53 562.15,328.00 565.20,331.87"/>
    </edge>
    <edge id=":2_c0" function="crossing" crossingEdges="103 -103">
        <lane id=":2_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="565.58,329.34 560.05,332.56" outlineShape="566.59,331.06 561.06,334.29 560.22,333.11 559.35,332.37 558.45,332.07 557.50,332.22 559.04,330.83 564.57,327.61 565.49,327.07 565.49,327.73 565.67,328.85 566.04,329.96"/>
    </edge>
    <edge id=":2_c1" function="crossing" crossingEdges="-3 3">
        <lane id=":2_c1_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="556.41,322.57 565.31,326.17" outlineShape="557.16,320.72 566.06,324.32 566.15,324.35 566.06,324.32 565.68,325.46 565.50,326.60 565.49,327.73 565.61,328.45 555.37,324.31 556.19,322.88"/>
    </edge>
    <edge id=":2_c2" function="crossing" crossingEdges="138 -138">
        <lane id=":2_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="556.78,332.29 551.86,328.20" outlineShape="555.51,333.83 550.50,329.68 552.16,327.94 553.27,326.78 553.13,326.66 558.06,330.75 559.35,332.37 558.45,332.07 557.50,332.22 556.52,332.80"/>
    </edge>
    <edge id=":2_w0" function="walkingarea">
        <lane id=":2_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.36" width="4.00" shape="555.51,333.83 557.05,335.10 559.33,335.29 561.06,334.29 560.22,333.11 559.35,332.37 558.45,332.07 557.50,332.22 556.52,332.80"/>
    </edge>
    <edge id=":2_w1" function="walkingarea">
        <lane id=":2_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.88" width="4.00" shape="566.59,331.06 568.32,330.06 567.91,325.07 566.06,324.32 565.68,325.46 565.50,326.60 565.49,327.73 565.67,328.85 566.04,329.96"/>
    </edge>
    <edge id=":2_w2" function="walkingarea">
        <lane id=":2_w2_0" index="0" allow="pedestrian" speed="2.78" length="6.81" width="4.00" shape="557.16,320.72 555.30,319.97 549.04,328.46 550.58,329.74 552.16,327.94 553.40,326.64 554.42,325.56 555.31,324.40 556.19,322.88"/>
    </edge>
    <edge id=":22_0" function="internal">
        <lane id=":22_0_0" index="0" disallow="pedestrian" speed="8.06" length="3.85" shape="679.38,319.65 677.61,319.85 675.94,320.57 675.74,320.72"/>
    </edge>
    <edge id=":22_1" function="internal">
        <lane id=":22_1_0" index="0" disallow="pedestrian" speed="13.89" length="13.11" shape="679.38,319.65 675.37,319.10 672.84,317.80 670.61,315.72 667.52,312.81"/>
        <lane id=":22_1_1" index="1" disallow="pedestrian" speed="12.91" length="13.11" shape="679.49,316.45 676.12,315.94 674.02,314.75 672.19,312.89 669.60,310.38"/>
    </edge>
    <edge id=":22_8" function="internal">
        <lane id=":22_8_0" index="0" disallow="pedestrian" speed="8.06" length="4.08" shape="675.74,320.72 674.35,321.81 672.85,323.57"/>
    </edge>
    <edge id=":22_3" function="internal">
        <lane id=":22_3_0" index="0" disallow="pedestrian" speed="10.98" length="9.27" shape="671.67,307.94 673.68,309.39 675.32,309.95 677.15,310.04 679.72,310.06"/>
        <lane id=":22_3_1" index="1" disallow="pedestrian" speed="11.75" length="9.27" shape="671.67,307.94 673.77,310.05 675.21,311.69 676.86,312.79 679.61,313.25"/>
    </edge>
    <edge id=":22_5" function="internal">
        <lane id=":22_5_0" index="0" disallow="pedestrian" speed="9.11" length="5.04" shape="671.67,307.94 674.64,311.38 674.79,311.86"/>
    </edge>
    <edge id=":22_9" function="internal">
        <lane id=":22_9_0" index="0" disallow="pedestrian" speed="9.11" length="12.52" shape="674.79,311.86 675.82,315.13 675.22,319.20 672.85,323.57"/>
    </edge>
    <edge id=":22_6" function="internal">
        <lane id=":22_6_0" index="0" disallow="pedestrian" speed="7.12" length="10.33" shape="670.25,321.70 671.18,319.62 671.03,317.45 669.81,315.18 667.52,312.81"/>
    </edge>
    <edge id=":22_7" function="internal">
        <lane id=":22_7_0" index="0" disallow="pedestrian" speed="10.15" length="12.90" shape="670.25,321.70 673.15,317.96 675.68,315.31 677.83,313.74 679.61,313.25"/>
    </edge>
    <edge id=":22_c0" function="crossing" crossingEdges="117 -117">
        <lane id=":22_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="677.78,308.39 677.32,321.18" outlineShape="679.78,308.46 679.32,321.25 678.41,321.31 677.52,321.57 676.65,322.01 675.79,322.65 675.25,323.20 675.78,308.39 675.92,308.43 676.94,308.47 678.18,308.45"/>
    </edge>
    <edge id=":22_c1" function="crossing" crossingEdges="-23 23">
        <lane id=":22_c1_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="668.01,315.33 674.23,308.02" outlineShape="666.48,314.03 672.71,306.72 673.94,307.66 674.96,308.19 675.92,308.43 676.49,308.45 669.10,317.13 668.77,316.50 667.81,315.29"/>
    </edge>
    <edge id=":22_c2" function="crossing" crossingEdges="115 -115">
        <lane id=":22_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="675.31,322.88 670.12,319.14" outlineShape="674.14,324.51 668.87,320.70 669.46,319.78 669.60,318.74 669.37,317.65 668.90,316.75 671.29,317.52 676.48,321.26 677.16,321.75 676.65,322.01 675.79,322.65 674.96,323.48"/>
    </edge>
    <edge id=":22_w0" function="walkingarea">
        <lane id=":22_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.48" width="4.00" shape="674.14,324.51 675.77,325.68 679.25,323.25 679.32,321.25 678.41,321.31 677.52,321.57 676.65,322.01 675.79,322.65 674.96,323.48"/>
    </edge>
    <edge id=":22_w1" function="walkingarea">
        <lane id=":22_w1_0" index="0" allow="pedestrian" speed="2.78" length="4.22" width="4.00" shape="679.78,308.46 679.85,306.46 674.00,305.20 672.71,306.72 673.94,307.66 674.96,308.19 675.92,308.43 676.94,308.47 678.18,308.45"/>
    </edge>
    <edge id=":22_w2" function="walkingarea">
        <lane id=":22_w2_0" index="0" allow="pedestrian" speed="2.78" length="4.28" width="4.00" shape="666.48,314.03 665.19,315.55 667.33,319.59 668.95,320.76 669.46,319.78 669.60,318.74 669.37,317.65 668.77,316.50 667.81,315.29"/>
    </edge>
    <edge id=":242_0" function="internal">
        <lane id=":242_0_0" index="0" disallow="pedestrian" speed="6.57" length="4.59" shape="820.27,377.55 817.94,376.94 815.94,377.20 815.81,377.29"/>
    </edge>
    <edge id=":242_1" function="internal">
        <lane id=":242_1_0" index="0" disallow="pedestrian" speed="13.89" length="21.79" shape="820.27,377.55 814.62,374.54 811.30,371.40 808.53,367.70 804.51,362.99"/>
    </edge>
    <edge id=":242_2" function="internal">
        <lane id=":242_2_0" index="0" disallow="pedestrian" speed="7.80" length="5.17" shape="821.50,374.59 817.05,371.97"/>
    </edge>
    <edge id=":242_14" function="internal">
        <lane id=":242_14_0" index="0" disallow="pedestrian" speed="6.57" length="4.28" shape="815.81,377.29 814.27,378.34 812.93,380.35"/>
    </edge>
    <edge id=":242_15" function="internal">
        <lane id=":242_15_0" index="0" disallow="pedestrian" speed="7.80" length="12.41" shape="817.05,371.97 815.13,368.87 815.75,365.29 818.91,361.24"/>
    </edge>
    <edge id=":242_3" function="internal">
        <lane id=":242_3_0" index="0" disallow="pedestrian" speed="6.21" length="6.44" shape="821.13,363.54 819.22,365.99 818.85,368.16 819.45,369.12"/>
    </edge>
    <edge id=":242_4" function="internal">
        <lane id=":242_4_0" index="0" disallow="pedestrian" speed="13.89" length="19.07" shape="821.13,363.54 817.59,367.73 816.03,371.22 814.97,375.08 812.93,380.35"/>
        <lane id=":242_4_1" index="1" disallow="pedestrian" speed="13.89" length="19.07" shape="821.13,363.54 817.10,367.53 814.57,370.52 812.55,373.87 810.05,378.97"/>
    </edge>
    <edge id=":242_6" function="internal">
        <lane id=":242_6_0" index="0" disallow="pedestrian" speed="9.18" length="4.50" shape="821.13,363.54 817.48,366.16"/>
    </edge>
    <edge id=":242_16" function="internal">
        <lane id=":242_16_0" index="0" disallow="pedestrian" speed="6.21" length="4.23" shape="819.45,369.12 820.02,370.04 822.73,371.64"/>
    </edge>
    <edge id=":242_17" function="internal">
        <lane id=":242_17_0" index="0" disallow="pedestrian" speed="9.18" length="14.45" shape="817.48,366.16 817.00,366.50 812.85,367.40 808.69,366.23 804.51,362.99"/>
    </edge>
    <edge id=":242_7" function="internal">
        <lane id=":242_7_0" index="0" disallow="pedestrian" speed="7.22" length="7.27" shape="806.79,360.75 808.88,362.13 811.22,362.29 813.47,361.37"/>
    </edge>
    <edge id=":242_8" function="internal">
        <lane id=":242_8_0" index="0" disallow="pedestrian" speed="13.89" length="19.54" shape="806.79,360.75 810.88,364.84 813.96,367.39 817.43,369.34 822.73,371.64"/>
    </edge>
    <edge id=":242_9" function="internal">
        <lane id=":242_9_0" index="0" disallow="pedestrian" speed="10.87" length="6.33" shape="806.79,360.75 810.01,364.97 810.37,365.94"/>
    </edge>
    <edge id=":242_18" function="internal">
        <lane id=":242_18_0" index="0" disallow="pedestrian" speed="7.22" length="4.04" shape="813.47,361.37 813.82,361.23 816.68,358.94"/>
    </edge>
    <edge id=":242_19" function="internal">
        <lane id=":242_19_0" index="0" disallow="pedestrian" speed="10.87" length="13.51" shape="810.37,365.94 811.63,369.41 811.64,374.08 810.05,378.97"/>
    </edge>
    <edge id=":242_10" function="internal">
        <lane id=":242_10_0" index="0" disallow="pedestrian" speed="9.77" length="11.87" shape="807.16,377.59 808.43,373.68 808.41,369.94 807.10,366.38 806.96,366.19"/>
    </edge>
    <edge id=":242_11" function="internal">
        <lane id=":242_11_0" index="0" disallow="pedestrian" speed="13.89" length="20.76" shape="807.16,377.59 809.41,371.89 810.72,367.61 812.63,363.66 816.68,358.94"/>
        <lane id=":242_11_1" index="1" disallow="pedestrian" speed="13.89" length="20.76" shape="807.16,377.59 809.80,372.21 811.94,368.66 814.63,365.48 818.91,361.24"/>
    </edge>
    <edge id=":242_13" function="internal">
        <lane id=":242_13_0" index="0" disallow="pedestrian" speed="9.31" length="5.12" shape="807.16,377.59 809.99,373.33"/>
    </edge>
    <edge id=":242_20" function="internal">
        <lane id=":242_20_0" index="0" disallow="pedestrian" speed="9.77" length="4.03" shape="806.96,366.19 804.51,362.99"/>
    </edge>
    <edge id=":242_21" function="internal">
        <lane id=":242_21_0" index="0" disallow="pedestrian" speed="9.31" length="13.68" shape="809.99,373.33 813.53,370.92 817.78,370.35 822.73,371.64"/>
    </edge>
    <edge id=":242_c0" function="crossing" crossingEdges="932 -932">
        <lane id=":242_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="821.50,369.39 817.81,378.25" outlineShape="823.35,370.16 819.66,379.02 818.51,378.66 817.47,378.58 816.54,378.78 815.71,379.25 815.43,379.55 815.97,377.48 819.66,368.62 820.76,366.85 820.71,367.81 821.13,368.68 822.01,369.46"/>
    </edge>
    <edge id=":242_c1" function="crossing" crossingEdges="455 -455">
        <lane id=":242_c1_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="814.13,359.19 820.81,366.08" outlineShape="815.57,357.79 822.25,364.69 821.27,365.81 820.76,366.85 820.71,367.81 821.13,368.68 819.37,367.47 812.69,360.58 812.31,360.18 812.57,360.08 814.01,359.15"/>
    </edge>
    <edge id=":242_c2" function="crossing" crossingEdges="-243 243">
        <lane id=":242_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="804.77,365.54 809.34,361.06" outlineShape="803.37,364.11 807.94,359.63 808.92,360.37 810.03,360.69 811.24,360.60 811.88,360.35 810.74,362.49 806.17,366.97 805.74,367.38 805.01,366.08"/>
    </edge>
    <edge id=":242_c3" function="crossing" crossingEdges="501 -501">
        <lane id=":242_c3_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="815.24,379.24 806.58,375.09" outlineShape="814.38,381.04 805.72,376.89 806.58,374.60 806.84,373.00 818.98,378.81 818.51,378.66 817.47,378.58 816.54,378.78 815.71,379.25 814.99,380.01"/>
    </edge>
    <edge id=":242_w0" function="walkingarea">
        <lane id=":242_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.28" width="4.00" shape="814.38,381.04 816.18,381.90 818.89,380.87 819.66,379.02 818.51,378.66 817.47,378.58 816.54,378.78 815.71,379.25 814.99,380.01"/>
    </edge>
    <edge id=":242_w1" function="walkingarea">
        <lane id=":242_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.38" width="4.00" shape="823.35,370.16 824.12,368.31 823.64,366.12 822.25,364.69 821.27,365.81 820.76,366.85 820.71,367.81 821.13,368.68 822.01,369.46"/>
    </edge>
    <edge id=":242_w2" function="walkingarea">
        <lane id=":242_w2_0" index="0" allow="pedestrian" speed="2.78" length="4.74" width="4.00" shape="815.57,357.79 814.18,356.36 809.37,358.23 807.94,359.63 808.92,360.37 810.03,360.69 811.24,360.60 812.57,360.08 814.01,359.15"/>
    </edge>
    <edge id=":242_w3" function="walkingarea">
        <lane id=":242_w3_0" index="0" allow="pedestrian" speed="2.78" length="7.99" width="4.00" shape="803.37,364.11 801.94,365.51 803.91,376.03 805.72,376.89 806.58,374.60 806.94,372.37 806.80,370.21 806.16,368.11 805.01,366.08"/>
    </edge>
    <edge id=":248_0" function="internal">
        <lane id=":248_0_0" index="0" disallow="pedestrian" speed="6.22" length="6.09" shape="841.92,246.54 840.15,244.12 838.20,243.14 837.31,243.34"/>
    </edge>
    <edge id=":248_1" function="internal">
        <lane id=":248_1_0" index="0" disallow="pedestrian" speed="13.89" length="21.91" shape="841.92,246.54 831.39,227.32"/>
    </edge>
    <edge id=":248_2" function="internal">
        <lane id=":248_2_0" index="0" disallow="pedestrian" speed="8.88" length="4.79" shape="841.92,246.54 840.26,242.05"/>
    </edge>
    <edge id=":248_15" function="internal">
        <lane id=":248_15_0" index="0" disallow="pedestrian" speed="6.22" length="4.26" shape="837.31,243.34 836.08,243.62 833.78,245.55"/>
    </edge>
    <edge id=":248_16" function="internal">
        <lane id=":248_16_0" index="0" disallow="pedestrian" speed="8.88" length="17.00" shape="840.26,242.05 839.72,240.58 840.20,235.92 843.35,232.58 849.16,230.55"/>
    </edge>
    <edge id=":248_3" function="internal">
        <lane id=":248_3_0" index="0" disallow="pedestrian" speed="6.82" length="8.29" shape="849.77,233.69 847.10,234.79 845.84,236.80 845.99,239.71 846.04,239.81"/>
    </edge>
    <edge id=":248_4" function="internal">
        <lane id=":248_4_0" index="0" disallow="pedestrian" speed="13.89" length="20.99" shape="849.77,233.69 844.08,235.29 840.60,237.55 837.71,240.84 833.78,245.55"/>
        <lane id=":248_4_1" index="1" disallow="pedestrian" speed="13.89" length="20.99" shape="849.77,233.69 843.73,234.92 839.50,236.36 835.82,238.90 831.40,243.42"/>
    </edge>
    <edge id=":248_6" function="internal">
        <lane id=":248_6_0" index="0" disallow="pedestrian" speed="11.01" length="6.16" shape="849.77,233.69 843.63,234.25"/>
    </edge>
    <edge id=":248_17" function="internal">
        <lane id=":248_17_0" index="0" disallow="pedestrian" speed="6.82" length="4.02" shape="846.04,239.81 847.56,243.53"/>
    </edge>
    <edge id=":248_18" function="internal">
        <lane id=":248_18_0" index="0" disallow="pedestrian" speed="11.01" length="14.70" shape="843.63,234.25 838.52,233.38 834.44,231.07 831.39,227.32"/>
    </edge>
    <edge id=":248_7" function="internal">
        <lane id=":248_7_0" index="0" disallow="pedestrian" speed="8.75" length="8.82" shape="836.95,224.16 838.73,226.21 841.26,227.44 844.53,227.84"/>
    </edge>
    <edge id=":248_8" function="internal">
        <lane id=":248_8_0" index="0" disallow="pedestrian" speed="13.89" length="22.04" shape="836.95,224.16 847.56,243.53"/>
        <lane id=":248_8_1" index="1" disallow="pedestrian" speed="13.89" length="22.04" shape="834.17,225.74 844.74,245.04"/>
    </edge>
    <edge id=":248_10" function="internal">
        <lane id=":248_10_0" index="0" disallow="pedestrian" speed="10.57" length="4.78" shape="834.17,225.74 835.90,230.19"/>
    </edge>
    <edge id=":248_19" function="internal">
        <lane id=":248_19_0" index="0" disallow="pedestrian" speed="8.75" length="4.05" shape="844.53,227.84 848.56,227.40"/>
    </edge>
    <edge id=":248_20" function="internal">
        <lane id=":248_20_0" index="0" disallow="pedestrian" speed="10.57" length="14.47" shape="835.90,230.19 836.02,234.62 834.52,239.03 831.40,243.42"/>
    </edge>
    <edge id=":248_11" function="internal">
        <lane id=":248_11_0" index="0" disallow="pedestrian" speed="8.90" length="8.72" shape="826.64,239.14 829.57,235.47 831.34,232.27 831.42,231.91"/>
    </edge>
    <edge id=":248_12" function="internal">
        <lane id=":248_12_0" index="0" disallow="pedestrian" speed="13.89" length="24.59" shape="826.64,239.14 831.85,233.73 836.13,230.68 841.15,228.93 848.56,227.40"/>
        <lane id=":248_12_1" index="1" disallow="pedestrian" speed="13.89" length="24.59" shape="829.02,241.28 833.81,236.32 837.75,233.54 842.36,231.94 849.16,230.55"/>
    </edge>
    <edge id=":248_14" function="internal">
        <lane id=":248_14_0" index="0" disallow="pedestrian" speed="8.48" length="5.25" shape="829.02,241.28 833.12,238.00"/>
    </edge>
    <edge id=":248_21" function="internal">
        <lane id=":248_21_0" index="0" disallow="pedestrian" speed="8.90" length="4.71" shape="831.42,231.91 831.95,229.56 831.39,227.32"/>
    </edge>
    <edge id=":248_22" function="internal">
        <lane id=":248_22_0" index="0" disallow="pedestrian" speed="8.48" length="15.08" shape="833.12,238.00 833.23,237.92 837.25,237.42 841.09,239.80 844.74,245.04"/>
    </edge>
    <edge id=":248_c0" function="crossing" crossingEdges="442 -442">
        <lane id=":248_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="848.04,241.01 839.56,245.53" outlineShape="849.06,242.73 840.50,247.29 839.72,246.08 838.87,245.31 837.98,244.98 837.03,245.09 838.62,243.76 847.09,239.25 847.53,239.02 848.02,240.73"/>
    </edge>
    <edge id=":248_c1" function="crossing" crossingEdges="621 -621">
        <lane id=":248_c1_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="846.29,226.21 848.11,235.64" outlineShape="848.26,225.83 850.07,235.26 850.09,235.36 850.07,235.26 848.75,235.72 847.89,236.49 847.48,237.58 847.49,237.95 846.14,236.02 844.33,226.59 844.25,226.21 845.85,226.17"/>
    </edge>
    <edge id=":248_c2" function="crossing" crossingEdges="-542 542">
        <lane id=":248_c2_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="830.99,229.85 839.33,225.11" outlineShape="830.00,228.11 838.34,223.37 839.24,224.53 840.44,225.39 841.91,225.94 829.08,233.24 829.71,232.10 830.25,230.55 830.35,229.22"/>
    </edge>
    <edge id=":248_c3" function="crossing" crossingEdges="-249 249">
        <lane id=":248_c3_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="836.31,245.13 826.78,236.58" outlineShape="834.97,246.62 825.45,238.07 827.31,235.86 827.96,234.95 828.12,235.10 837.65,243.65 838.87,245.31 837.98,244.98 837.03,245.09 836.03,245.64"/>
    </edge>
    <edge id=":248_w0" function="walkingarea">
        <lane id=":248_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.36" width="4.00" shape="834.97,246.62 836.46,247.96 838.74,248.23 840.50,247.29 839.72,246.08 838.87,245.31 837.98,244.98 837.03,245.09 836.03,245.64"/>
    </edge>
    <edge id=":248_w1" function="walkingarea">
        <lane id=":248_w1_0" index="0" allow="pedestrian" speed="2.78" length="4.68" width="4.00" shape="848.98,242.78 850.74,241.84 850.45,237.22 850.07,235.26 848.75,235.72 847.89,236.49 847.48,237.58 847.53,239.00 848.02,240.73"/>
    </edge>
    <edge id=":248_w2" function="walkingarea">
        <lane id=":248_w2_0" index="0" allow="pedestrian" speed="2.78" length="6.19" width="4.00" shape="848.26,225.83 847.88,223.87 840.08,222.38 838.34,223.37 839.24,224.53 840.44,225.39 841.94,225.95 843.75,226.22 845.85,226.17"/>
    </edge>
    <edge id=":248_w3" function="walkingarea">
        <lane id=":248_w3_0" index="0" allow="pedestrian" speed="2.78" length="6.73" width="4.00" shape="830.00,228.11 828.26,229.10 823.96,236.74 825.45,238.07 827.31,235.86 828.73,233.87 829.71,232.10 830.25,230.55 830.35,229.22"/>
    </edge>
    <edge id=":278_0" function="internal">
        <lane id=":278_0_0" index="0" disallow="pedestrian" speed="13.89" length="16.16" shape="723.18,215.41 721.69,210.78 720.84,207.56 720.22,204.28 719.41,199.48"/>
        <lane id=":278_0_1" index="1" disallow="pedestrian" speed="13.89" length="16.16" shape="726.21,214.39 724.77,209.90 723.95,206.77 723.35,203.59 722.56,198.93"/>
    </edge>
    <edge id=":278_2" function="internal">
        <lane id=":278_2_0" index="0" disallow="pedestrian" speed="9.03" length="3.51" shape="726.21,214.39 725.74,210.91"/>
    </edge>
    <edge id=":278_7" function="internal">
        <lane id=":278_7_0" index="0" disallow="pedestrian" speed="9.03" length="12.09" shape="725.74,210.91 726.74,207.67 729.20,204.66 733.12,201.88"/>
    </edge>
    <edge id=":278_3" function="internal">
        <lane id=":278_3_0" index="0" disallow="pedestrian" speed="7.72" length="11.17" shape="734.71,204.66 731.73,206.71 729.83,208.85 729.00,211.07 729.25,213.38"/>
    </edge>
    <edge id=":278_4" function="internal">
        <lane id=":278_4_0" index="0" disallow="pedestrian" speed="7.79" length="16.96" shape="734.71,204.66 730.14,206.48 726.59,206.13 724.07,203.61 722.56,198.93"/>
    </edge>
    <edge id=":278_5" function="internal">
        <lane id=":278_5_0" index="0" disallow="pedestrian" speed="6.22" length="6.08" shape="725.72,198.39 726.63,201.24 728.17,202.78 729.08,202.87"/>
    </edge>
    <edge id=":278_6" function="internal">
        <lane id=":278_6_0" index="0" disallow="pedestrian" speed="13.89" length="15.43" shape="725.72,198.39 726.48,202.91 727.06,205.99 727.85,209.02 729.25,213.38"/>
    </edge>
    <edge id=":278_8" function="internal">
        <lane id=":278_8_0" index="0" disallow="pedestrian" speed="6.22" length="4.26" shape="729.08,202.87 730.34,202.99 733.12,201.88"/>
    </edge>
    <edge id=":278_c0" function="crossing" crossingEdges="-279 279">
        <lane id=":278_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="730.13,210.97 721.02,214.02" outlineShape="730.76,212.87 721.66,215.92 720.56,212.55 720.43,212.11 732.74,207.99 732.36,208.31 731.37,209.44 730.78,210.58 730.57,211.72"/>
    </edge>
    <edge id=":278_c1" function="crossing" crossingEdges="533 -533">
        <lane id=":278_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="730.59,201.49 733.77,207.04" outlineShape="732.33,200.49 735.50,206.05 733.73,207.18 732.36,208.31 732.25,208.43 732.03,208.04 728.86,202.48 728.22,200.51 728.96,201.10 729.90,201.30 731.02,201.10"/>
    </edge>
    <edge id=":278_c2" function="crossing" crossingEdges="-415 415">
        <lane id=":278_c2_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="718.17,201.72 727.63,200.09" outlineShape="717.83,199.75 727.29,198.12 727.66,199.51 728.22,200.51 728.96,201.10 729.90,201.30 727.97,202.06 718.51,203.69 718.42,203.24"/>
    </edge>
    <edge id=":278_w0" function="walkingarea">
        <lane id=":278_w0_0" index="0" allow="pedestrian" speed="2.78" length="10.55" width="4.00" shape="717.83,199.75 715.86,200.09 716.46,203.65 716.92,206.28 717.35,208.44 717.88,210.57 718.64,213.12 719.76,216.55 721.66,215.92 720.56,212.55 719.81,210.04 719.29,207.95 718.87,205.83 718.42,203.24"/>
    </edge>
    <edge id=":278_w1" function="walkingarea">
        <lane id=":278_w1_0" index="0" allow="pedestrian" speed="2.78" length="4.99" width="4.00" shape="730.76,212.87 732.66,212.24 736.49,207.79 735.50,206.05 733.73,207.18 732.36,208.31 731.37,209.44 730.78,210.58 730.57,211.72"/>
    </edge>
    <edge id=":278_w2" function="walkingarea">
        <lane id=":278_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.36" width="4.00" shape="732.33,200.49 731.34,198.76 729.26,197.78 727.29,198.12 727.66,199.51 728.22,200.51 728.96,201.10 729.90,201.30 731.02,201.10"/>
    </edge>
    <edge id=":281_w0" function="walkingarea">
        <lane id=":281_w0_0" index="0" allow="pedestrian" speed="2.78" length="11.60" width="2.00" shape="268.41,175.12 270.40,174.99 256.83,175.88 258.83,175.75"/>
    </edge>
    <edge id=":293_0" function="internal">
        <lane id=":293_0_0" index="0" disallow="pedestrian" speed="9.33" length="7.31" shape="196.31,271.02 194.48,271.99 192.84,273.81 191.51,276.27"/>
    </edge>
    <edge id=":293_1" function="internal">
        <lane id=":293_1_0" index="0" disallow="pedestrian" speed="13.89" length="16.03" shape="196.31,271.02 191.52,272.23 188.12,272.62 184.69,272.31 179.81,271.40"/>
        <lane id=":293_1_1" index="1" disallow="pedestrian" speed="13.89" length="16.03" shape="195.45,267.94 191.08,269.04 187.98,269.39 184.85,269.09 180.40,268.26"/>
    </edge>
    <edge id=":293_8" function="internal">
        <lane id=":293_8_0" index="0" disallow="pedestrian" speed="9.33" length="4.01" shape="191.51,276.27 191.39,276.49 190.14,280.03"/>
    </edge>
    <edge id=":293_3" function="internal">
        <lane id=":293_3_0" index="0" disallow="pedestrian" speed="13.89" length="13.06" shape="181.60,261.97 185.19,262.65 187.71,262.91 190.21,262.65 193.73,261.77"/>
        <lane id=":293_3_1" index="1" disallow="pedestrian" speed="13.89" length="13.06" shape="181.00,265.12 185.02,265.87 187.84,266.15 190.64,265.85 194.59,264.86"/>
    </edge>
    <edge id=":293_5" function="internal">
        <lane id=":293_5_0" index="0" disallow="pedestrian" speed="8.59" length="3.79" shape="181.00,265.12 184.54,266.50"/>
    </edge>
    <edge id=":293_9" function="internal">
        <lane id=":293_9_0" index="0" disallow="pedestrian" speed="8.59" length="13.92" shape="184.54,266.50 184.99,266.68 187.33,269.54 188.02,273.69 187.07,279.14"/>
    </edge>
    <edge id=":293_6" function="internal">
        <lane id=":293_6_0" index="0" disallow="pedestrian" speed="6.41" length="5.07" shape="184.00,278.24 184.36,275.67 183.78,273.67 183.50,273.41"/>
    </edge>
    <edge id=":293_7" function="internal">
        <lane id=":293_7_0" index="0" disallow="pedestrian" speed="11.59" length="13.70" shape="184.00,278.24 185.90,273.15 188.30,269.22 190.95,266.69"/>
    </edge>
    <edge id=":293_10" function="internal">
        <lane id=":293_10_0" index="0" disallow="pedestrian" speed="6.41" length="4.29" shape="183.50,273.41 182.26,272.25 179.81,271.40"/>
    </edge>
    <edge id=":293_11" function="internal">
        <lane id=":293_11_0" index="0" disallow="pedestrian" speed="11.59" length="4.09" shape="190.95,266.69 191.19,266.45 194.59,264.86"/>
    </edge>
    <edge id=":293_c0" function="crossing" crossingEdges="-294 294">
        <lane id=":293_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="191.37,260.77 194.81,273.10" outlineShape="193.27,260.14 196.74,272.56 195.76,273.01 194.84,273.81 193.97,274.96 193.50,275.83 189.40,261.15 190.94,260.85"/>
    </edge>
    <edge id=":293_c1" function="crossing" crossingEdges="753 -753">
        <lane id=":293_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="181.47,273.35 183.87,260.78" outlineShape="179.51,272.98 181.90,260.40 184.31,260.87 185.83,261.12 183.44,273.72 182.66,275.71 182.65,275.47 182.31,274.57 181.67,273.86 180.74,273.33"/>
    </edge>
    <edge id=":293_c2" function="crossing" crossingEdges="1263 -1263">
        <lane id=":293_c2_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="192.24,278.56 183.02,275.87" outlineShape="191.68,280.48 182.46,277.79 182.70,276.54 182.65,275.47 182.31,274.57 181.67,273.86 181.46,273.74 183.58,273.95 192.79,276.64 193.05,276.71 192.39,278.29"/>
    </edge>
    <edge id=":293_w0" function="walkingarea">
        <lane id=":293_w0_0" index="0" allow="pedestrian" speed="2.78" length="5.64" width="4.00" shape="191.68,280.48 193.60,281.04 197.27,274.49 196.74,272.56 195.76,273.01 194.84,273.81 193.97,274.96 193.16,276.45 192.39,278.29"/>
    </edge>
    <edge id=":293_w1" function="walkingarea">
        <lane id=":293_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.93" width="4.00" shape="193.30,260.23 192.76,258.31 182.27,258.44 181.90,260.40 184.31,260.87 186.12,261.17 187.64,261.29 189.15,261.19 190.94,260.85"/>
    </edge>
    <edge id=":293_w2" function="walkingarea">
        <lane id=":293_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.32" width="4.00" shape="179.51,272.98 179.13,274.94 180.54,277.24 182.46,277.79 182.70,276.54 182.65,275.47 182.31,274.57 181.67,273.86 180.74,273.33"/>
    </edge>
    <edge id=":297_0" function="internal">
        <lane id=":297_0_0" index="0" disallow="pedestrian" speed="7.99" length="4.15" shape="297.90,350.76 296.18,350.99 294.52,351.80 294.10,352.17"/>
        <lane id=":297_0_1" index="1" disallow="pedestrian" speed="9.36" length="7.43" shape="298.01,347.56 295.44,347.86 293.04,348.93 291.33,350.34"/>
    </edge>
    <edge id=":297_2" function="internal">
        <lane id=":297_2_0" index="0" disallow="pedestrian" speed="8.33" length="12.13" shape="298.01,347.56 294.67,347.05 292.06,345.77 290.16,343.72 288.99,340.91"/>
    </edge>
    <edge id=":297_7" function="internal">
        <lane id=":297_7_0" index="0" disallow="pedestrian" speed="7.99" length="4.06" shape="294.10,352.17 292.92,353.20 291.39,355.17"/>
        <lane id=":297_7_1" index="1" disallow="pedestrian" speed="9.36" length="4.04" shape="291.33,350.34 290.80,350.78 288.72,353.41"/>
    </edge>
    <edge id=":297_3" function="internal">
        <lane id=":297_3_0" index="0" disallow="pedestrian" speed="6.87" length="7.98" shape="292.09,340.12 292.86,341.91 294.12,343.22 295.87,344.04 298.12,344.37"/>
    </edge>
    <edge id=":297_4" function="internal">
        <lane id=":297_4_0" index="0" disallow="pedestrian" speed="11.83" length="14.10" shape="292.09,340.12 292.44,343.17 292.00,346.40 290.76,349.82 288.72,353.41"/>
    </edge>
    <edge id=":297_5" function="internal">
        <lane id=":297_5_0" index="0" disallow="pedestrian" speed="10.11" length="10.16" shape="286.05,351.64 286.68,350.05 286.86,347.87 286.60,345.08 285.89,341.70"/>
    </edge>
    <edge id=":297_6" function="internal">
        <lane id=":297_6_0" index="0" disallow="pedestrian" speed="10.55" length="14.74" shape="286.05,351.64 288.67,348.37 291.56,346.06 294.71,344.73 298.12,344.37"/>
    </edge>
    <edge id=":297_c0" function="crossing" crossingEdges="-300 300">
        <lane id=":297_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="296.18,342.70 295.85,352.29" outlineShape="298.18,342.77 297.85,352.36 296.98,352.44 296.11,352.73 295.26,353.24 294.41,353.96 293.77,354.68 294.24,341.01 294.47,341.36 295.15,341.94 295.99,342.37 297.00,342.65"/>
    </edge>
    <edge id=":297_c1" function="crossing" crossingEdges="-298 298">
        <lane id=":297_c1_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="284.83,344.03 294.13,341.66" outlineShape="284.34,342.09 293.64,339.73 293.97,340.62 294.47,341.36 295.15,341.94 295.99,342.37 297.00,342.65 298.00,342.75 285.13,346.01 284.82,344.19"/>
    </edge>
    <edge id=":297_c2" function="crossing" crossingEdges="493 -493">
        <lane id=":297_c2_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="293.83,354.39 285.82,349.09" outlineShape="292.81,356.11 284.63,350.70 285.07,349.97 285.26,348.91 285.28,347.60 285.15,346.25 295.50,353.10 295.26,353.24 294.41,353.96 293.56,354.90"/>
    </edge>
    <edge id=":297_w0" function="walkingarea">
        <lane id=":297_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.62" width="4.00" shape="292.72,356.06 294.39,357.16 297.78,354.36 297.85,352.36 296.98,352.44 296.11,352.73 295.26,353.24 294.41,353.96 293.56,354.90"/>
    </edge>
    <edge id=":297_w1" function="walkingarea">
        <lane id=":297_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.12" width="4.00" shape="298.18,342.77 298.25,340.77 295.58,339.23 293.64,339.73 293.97,340.62 294.47,341.36 295.15,341.94 295.99,342.37 297.00,342.65"/>
    </edge>
    <edge id=":297_w2" function="walkingarea">
        <lane id=":297_w2_0" index="0" allow="pedestrian" speed="2.78" length="5.16" width="4.00" shape="284.34,342.09 282.40,342.58 283.05,349.66 284.72,350.76 285.07,349.97 285.26,348.91 285.28,347.60 285.13,346.02 284.82,344.19"/>
    </edge>
    <edge id=":309_w0" function="walkingarea">
        <lane id=":309_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.80" width="2.00" shape="312.93,441.16 311.22,440.11 325.54,448.91 323.83,447.86"/>
    </edge>
    <edge id=":4_0" function="internal">
        <lane id=":4_0_0" index="0" disallow="pedestrian" speed="9.81" length="11.26" shape="574.80,143.01 573.81,139.03 571.94,135.87 569.28,133.61"/>
    </edge>
    <edge id=":4_1" function="internal">
        <lane id=":4_1_0" index="0" disallow="pedestrian" speed="13.89" length="19.43" shape="574.80,143.01 572.67,123.64"/>
        <lane id=":4_1_1" index="1" disallow="pedestrian" speed="13.89" length="19.43" shape="577.98,142.60 575.86,123.33"/>
    </edge>
    <edge id=":4_3" function="internal">
        <lane id=":4_3_0" index="0" disallow="pedestrian" speed="8.55" length="4.30" shape="577.98,142.60 578.21,138.30"/>
    </edge>
    <edge id=":4_14" function="internal">
        <lane id=":4_14_0" index="0" disallow="pedestrian" speed="9.81" length="4.04" shape="569.28,133.61 569.19,133.53 565.56,132.01"/>
    </edge>
    <edge id=":4_15" function="internal">
        <lane id=":4_15_0" index="0" disallow="pedestrian" speed="8.55" length="14.00" shape="578.21,138.30 578.22,138.08 580.29,134.91 584.16,133.09 589.85,132.62"/>
    </edge>
    <edge id=":4_4" function="internal">
        <lane id=":4_4_0" index="0" disallow="pedestrian" speed="6.35" length="5.29" shape="589.76,135.82 587.09,136.12 585.29,137.22 585.07,137.67"/>
    </edge>
    <edge id=":4_5" function="internal">
        <lane id=":4_5_0" index="0" disallow="pedestrian" speed="13.89" length="24.56" shape="589.76,135.82 583.12,135.46 577.53,134.79 572.01,133.67 565.56,132.01"/>
    </edge>
    <edge id=":4_6" function="internal">
        <lane id=":4_6_0" index="0" disallow="pedestrian" speed="10.05" length="5.72" shape="589.76,135.82 584.11,134.89"/>
    </edge>
    <edge id=":4_16" function="internal">
        <lane id=":4_16_0" index="0" disallow="pedestrian" speed="6.35" length="4.29" shape="585.07,137.67 584.37,139.11 584.33,141.79"/>
    </edge>
    <edge id=":4_17" function="internal">
        <lane id=":4_17_0" index="0" disallow="pedestrian" speed="10.05" length="15.04" shape="584.11,134.89 579.91,132.50 577.16,128.65 575.86,123.33"/>
    </edge>
    <edge id=":4_7" function="internal">
        <lane id=":4_7_0" index="0" disallow="pedestrian" speed="8.28" length="9.46" shape="582.23,122.72 583.05,126.97 584.60,130.04 585.90,131.12"/>
    </edge>
    <edge id=":4_8" function="internal">
        <lane id=":4_8_0" index="0" disallow="pedestrian" speed="13.89" length="19.24" shape="582.23,122.72 584.33,141.79"/>
        <lane id=":4_8_1" index="1" disallow="pedestrian" speed="13.89" length="19.24" shape="579.04,123.03 581.15,142.20"/>
    </edge>
    <edge id=":4_10" function="internal">
        <lane id=":4_10_0" index="0" disallow="pedestrian" speed="8.47" length="4.03" shape="579.04,123.03 578.77,127.05"/>
    </edge>
    <edge id=":4_18" function="internal">
        <lane id=":4_18_0" index="0" disallow="pedestrian" speed="8.28" length="4.33" shape="585.90,131.12 586.87,131.93 589.85,132.62"/>
    </edge>
    <edge id=":4_19" function="internal">
        <lane id=":4_19_0" index="0" disallow="pedestrian" speed="8.47" length="16.45" shape="578.77,127.05 578.67,128.46 576.30,131.77 571.93,132.96 565.56,132.01"/>
    </edge>
    <edge id=":4_11" function="internal">
        <lane id=":4_11_0" index="0" disallow="pedestrian" speed="6.22" length="6.15" shape="566.40,128.93 569.41,129.31 571.45,128.55 571.92,127.73"/>
    </edge>
    <edge id=":4_12" function="internal">
        <lane id=":4_12_0" index="0" disallow="pedestrian" speed="13.89" length="23.82" shape="566.40,128.93 572.73,130.57 578.00,131.64 583.33,132.28 589.85,132.62"/>
    </edge>
    <edge id=":4_13" function="internal">
        <lane id=":4_13_0" index="0" disallow="pedestrian" speed="11.44" length="6.50" shape="566.40,128.93 572.40,131.14 572.49,131.19"/>
    </edge>
    <edge id=":4_20" function="internal">
        <lane id=":4_20_0" index="0" disallow="pedestrian" speed="6.22" length="4.26" shape="571.92,127.73 572.54,126.66 572.67,123.64"/>
    </edge>
    <edge id=":4_21" function="internal">
        <lane id=":4_21_0" index="0" disallow="pedestrian" speed="11.44" length="14.57" shape="572.49,131.19 576.86,134.08 579.77,137.77 581.15,142.20"/>
    </edge>
    <edge id=":4_c0" function="crossing" crossingEdges="-5 5">
        <lane id=":4_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="585.66,139.61 572.96,141.22" outlineShape="585.91,141.59 573.22,143.21 572.72,140.79 572.13,139.31 572.71,139.24 585.41,137.62 587.52,137.77 587.36,137.82 586.59,138.40 586.09,139.21 585.87,140.28"/>
    </edge>
    <edge id=":4_c1" function="crossing" crossingEdges="112 -112">
        <lane id=":4_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="587.91,130.96 587.71,137.36" outlineShape="589.90,131.02 589.71,137.42 588.40,137.50 587.36,137.82 586.59,138.40 586.09,139.21 586.06,139.38 585.71,137.30 585.91,130.90 585.96,129.06 586.88,130.01 588.27,130.74"/>
    </edge>
    <edge id=":4_c2" function="crossing" crossingEdges="114 -114">
        <lane id=":4_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="571.27,125.79 584.01,124.56" outlineShape="570.98,123.80 583.82,122.57 584.21,125.10 584.64,126.51 584.20,126.55 571.46,127.78 569.40,127.55 570.25,127.13 570.81,126.36 571.09,125.25"/>
    </edge>
    <edge id=":4_c3" function="crossing" crossingEdges="57 -57">
        <lane id=":4_c3_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="567.07,134.08 568.75,127.91" outlineShape="565.14,133.56 566.85,127.29 566.88,127.19 566.82,127.38 568.26,127.64 569.40,127.55 570.25,127.13 570.81,126.36 570.68,128.43 569.00,134.61 568.83,135.26 567.34,134.36"/>
    </edge>
    <edge id=":4_w0" function="walkingarea">
        <lane id=":4_w0_0" index="0" allow="pedestrian" speed="2.78" length="7.71" width="4.00" shape="565.14,133.56 564.62,135.49 571.23,143.46 573.22,143.21 572.72,140.79 571.88,138.70 570.71,136.93 569.19,135.49 567.34,134.36"/>
    </edge>
    <edge id=":4_w1" function="walkingarea">
        <lane id=":4_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.33" width="4.00" shape="585.91,141.59 587.90,141.34 589.64,139.42 589.71,137.42 588.40,137.50 587.36,137.82 586.59,138.40 586.09,139.21 585.87,140.28"/>
    </edge>
    <edge id=":4_w2" function="walkingarea">
        <lane id=":4_w2_0" index="0" allow="pedestrian" speed="2.78" length="6.36" width="4.00" shape="589.90,131.02 589.97,129.02 585.81,122.37 583.82,122.57 584.21,125.10 584.85,127.19 585.74,128.83 586.88,130.01 588.27,130.74"/>
    </edge>
    <edge id=":4_w3" function="walkingarea">
        <lane id=":4_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.36" width="4.00" shape="571.08,123.79 569.09,123.99 567.35,125.45 566.82,127.38 568.26,127.64 569.40,127.55 570.25,127.13 570.81,126.36 571.09,125.25"/>
    </edge>
    <edge id=":40_0" function="internal">
        <lane id=":40_0_0" index="0" disallow="pedestrian" speed="6.33" length="5.37" shape="523.11,227.90 520.41,227.55 518.40,228.19 518.06,228.61"/>
    </edge>
    <edge id=":40_1" function="internal">
        <lane id=":40_1_0" index="0" disallow="pedestrian" speed="13.89" length="17.36" shape="523.11,227.90 518.09,226.53 514.65,225.59 511.27,224.49 506.41,222.63"/>
        <lane id=":40_1_1" index="1" disallow="pedestrian" speed="13.89" length="17.36" shape="523.98,224.82 519.05,223.48 515.68,222.56 512.36,221.48 507.59,219.66"/>
    </edge>
    <edge id=":40_7" function="internal">
        <lane id=":40_7_0" index="0" disallow="pedestrian" speed="6.33" length="4.29" shape="518.06,228.61 517.08,229.83 516.43,232.48"/>
    </edge>
    <edge id=":40_3" function="internal">
        <lane id=":40_3_0" index="0" disallow="pedestrian" speed="13.89" length="16.86" shape="508.78,216.69 513.45,218.47 516.71,219.53 520.02,220.43 524.85,221.74"/>
    </edge>
    <edge id=":40_4" function="internal">
        <lane id=":40_4_0" index="0" disallow="pedestrian" speed="9.81" length="2.67" shape="508.78,216.69 510.91,218.29"/>
    </edge>
    <edge id=":40_8" function="internal">
        <lane id=":40_8_0" index="0" disallow="pedestrian" speed="9.81" length="14.45" shape="510.91,218.29 511.20,218.51 512.76,221.70 513.44,226.25 513.25,232.17"/>
    </edge>
    <edge id=":40_5" function="internal">
        <lane id=":40_5_0" index="0" disallow="pedestrian" speed="7.85" length="10.66" shape="510.06,231.87 510.10,228.48 509.51,225.81 508.28,223.86 506.41,222.63"/>
    </edge>
    <edge id=":40_6" function="internal">
        <lane id=":40_6_0" index="0" disallow="pedestrian" speed="9.13" length="21.40" shape="510.06,231.87 511.48,226.02 514.42,222.38 518.88,220.95 524.85,221.74"/>
    </edge>
    <edge id=":40_c0" function="crossing" crossingEdges="-41 41">
        <lane id=":40_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="523.36,219.66 520.75,228.90" outlineShape="525.28,220.20 522.67,229.44 522.65,229.54 522.67,229.44 521.37,229.20 520.28,229.27 519.40,229.64 518.73,230.33 518.67,230.46 518.82,228.36 521.43,219.12 521.85,219.26"/>
    </edge>
    <edge id=":40_c1" function="crossing" crossingEdges="46 -46">
        <lane id=":40_c1_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="507.68,224.86 511.23,215.94" outlineShape="505.82,224.12 509.37,215.20 512.68,216.48 513.10,216.63 508.46,228.30 508.44,228.07 508.11,226.67 507.56,225.54 506.80,224.69"/>
    </edge>
    <edge id=":40_c2" function="crossing" crossingEdges="93 -93">
        <lane id=":40_c2_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="518.22,230.64 508.66,229.73" outlineShape="518.13,232.64 508.47,231.72 508.56,229.75 508.44,228.07 508.35,227.69 508.85,227.73 518.41,228.65 520.42,229.26 520.28,229.27 519.40,229.64 518.73,230.33 518.27,231.32"/>
    </edge>
    <edge id=":40_w0" function="walkingarea">
        <lane id=":40_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.34" width="4.00" shape="518.03,232.63 520.02,232.82 522.13,231.37 522.67,229.44 521.37,229.20 520.28,229.27 519.40,229.64 518.73,230.33 518.27,231.32"/>
    </edge>
    <edge id=":40_w1" function="walkingarea">
        <lane id=":40_w1_0" index="0" allow="pedestrian" speed="2.78" length="10.51" width="4.00" shape="525.28,220.20 525.82,218.28 510.11,213.34 509.37,215.20 512.68,216.48 515.15,217.36 517.22,218.01 519.31,218.59 521.85,219.26"/>
    </edge>
    <edge id=":40_w2" function="walkingarea">
        <lane id=":40_w2_0" index="0" allow="pedestrian" speed="2.78" length="4.79" width="4.00" shape="505.82,224.12 505.08,225.98 506.48,231.53 508.47,231.72 508.56,229.75 508.44,228.07 508.11,226.67 507.56,225.54 506.80,224.69"/>
    </edge>
    <edge id=":422_0" function="internal">
        <lane id=":422_0_0" index="0" disallow="pedestrian" speed="5.42" length="7.90" shape="779.91,95.02 779.06,92.85 777.83,91.80 776.21,91.85 774.20,93.01"/>
    </edge>
    <edge id=":422_1" function="internal">
        <lane id=":422_1_0" index="0" disallow="pedestrian" speed="7.19" length="14.91" shape="772.23,90.49 776.03,88.29 779.10,88.19 781.43,90.19 783.02,94.28"/>
    </edge>
    <edge id=":422_c0" function="crossing" crossingEdges="515 -515">
        <lane id=":422_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="784.11,91.96 777.89,93.45" outlineShape="784.58,93.91 778.35,95.39 778.06,94.52 777.68,93.92 777.20,93.60 776.62,93.55 776.07,93.74 777.42,91.50 783.65,90.02 783.27,90.11 783.37,90.25"/>
    </edge>
    <edge id=":422_w0" function="walkingarea">
        <lane id=":422_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.19" width="4.00" shape="775.18,94.28 776.41,95.85 778.35,95.39 778.06,94.52 777.68,93.92 777.20,93.60 776.62,93.55 775.95,93.78"/>
    </edge>
    <edge id=":422_w1" function="walkingarea">
        <lane id=":422_w1_0" index="0" allow="pedestrian" speed="2.78" length="10.66" width="4.00" shape="784.58,93.91 786.52,93.44 785.15,90.80 782.67,88.62 779.49,87.08 776.04,86.30 772.75,86.44 770.02,87.65 771.25,89.22 774.48,87.13 777.31,86.18 779.73,86.39 781.75,87.74 783.37,90.25"/>
    </edge>
    <edge id=":441_0" function="internal">
        <lane id=":441_0_0" index="0" disallow="pedestrian" speed="13.89" length="16.25" shape="888.41,305.52 884.14,307.69 880.81,308.54 877.66,309.61 873.90,312.42"/>
    </edge>
    <edge id=":441_1" function="internal">
        <lane id=":441_1_0" index="0" disallow="pedestrian" speed="9.18" length="5.44" shape="886.64,302.86 881.73,305.20"/>
    </edge>
    <edge id=":441_7" function="internal">
        <lane id=":441_7_0" index="0" disallow="pedestrian" speed="9.18" length="15.01" shape="881.73,305.20 881.51,305.31 876.97,305.41 873.02,303.17 869.65,298.59"/>
    </edge>
    <edge id=":441_2" function="internal">
        <lane id=":441_2_0" index="0" disallow="pedestrian" speed="6.40" length="5.08" shape="875.30,295.58 876.84,297.68 878.65,298.71 879.05,298.70"/>
    </edge>
    <edge id=":441_3" function="internal">
        <lane id=":441_3_0" index="0" disallow="pedestrian" speed="9.59" length="11.95" shape="872.48,297.09 874.77,302.17 875.77,306.43 875.60,308.42"/>
    </edge>
    <edge id=":441_8" function="internal">
        <lane id=":441_8_0" index="0" disallow="pedestrian" speed="6.40" length="4.29" shape="879.05,298.70 880.73,298.66 883.08,297.53"/>
    </edge>
    <edge id=":441_9" function="internal">
        <lane id=":441_9_0" index="0" disallow="pedestrian" speed="9.59" length="4.44" shape="875.60,308.42 875.48,309.84 873.90,312.42"/>
    </edge>
    <edge id=":441_4" function="internal">
        <lane id=":441_4_0" index="0" disallow="pedestrian" speed="7.59" length="5.87" shape="869.44,307.82 870.72,306.01 871.19,303.87 870.98,302.42"/>
    </edge>
    <edge id=":441_5" function="internal">
        <lane id=":441_5_0" index="0" disallow="pedestrian" speed="13.89" length="16.84" shape="869.44,307.82 873.16,304.37 875.90,302.23 878.82,300.31 883.08,297.53"/>
        <lane id=":441_5_1" index="1" disallow="pedestrian" speed="13.89" length="16.84" shape="871.67,310.12 875.27,306.79 877.91,304.72 880.74,302.87 884.86,300.20"/>
    </edge>
    <edge id=":441_10" function="internal">
        <lane id=":441_10_0" index="0" disallow="pedestrian" speed="7.59" length="4.07" shape="870.98,302.42 870.83,301.40 869.65,298.59"/>
    </edge>
    <edge id=":441_c0" function="crossing" crossingEdges="458 -458">
        <lane id=":441_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="880.53,297.32 887.64,307.96" outlineShape="882.19,296.20 889.30,306.85 886.74,310.21 890.41,308.51 889.30,306.85 885.98,309.07 878.87,298.43 878.03,296.47 878.20,296.63 879.07,297.03 880.03,297.09 881.07,296.82"/>
    </edge>
    <edge id=":441_c1" function="crossing" crossingEdges="-442 442">
        <lane id=":441_c1_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="869.18,301.11 877.65,296.59" outlineShape="868.24,299.34 876.71,294.83 877.42,295.90 878.20,296.63 879.07,297.03 880.03,297.09 880.26,297.03 878.60,298.36 870.12,302.87 869.51,303.20 869.41,302.33 868.97,300.90"/>
    </edge>
    <edge id=":441_c2" function="crossing" crossingEdges="-455 455">
        <lane id=":441_c2_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="876.45,312.17 869.77,305.28" outlineShape="875.01,313.56 868.33,306.67 869.03,305.79 869.44,304.77 869.57,303.62 869.41,302.33 869.28,301.90 878.23,311.14 877.58,311.46"/>
    </edge>
    <edge id=":441_w0" function="walkingarea">
        <lane id=":441_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.95" width="4.00" shape="875.01,313.56 876.40,315.00 890.41,308.51 889.30,306.85 886.36,308.49 883.94,309.32 881.82,309.79 879.78,310.36 877.58,311.46"/>
    </edge>
    <edge id=":441_w1" function="walkingarea">
        <lane id=":441_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.32" width="4.00" shape="882.19,296.20 881.08,294.54 878.48,293.89 876.71,294.83 877.42,295.90 878.20,296.63 879.07,297.03 880.03,297.09 881.07,296.82"/>
    </edge>
    <edge id=":441_w2" function="walkingarea">
        <lane id=":441_w2_0" index="0" allow="pedestrian" speed="2.78" length="4.31" width="4.00" shape="868.24,299.34 866.48,300.28 866.94,305.23 868.33,306.67 869.03,305.79 869.44,304.77 869.57,303.62 869.41,302.33 868.97,300.90"/>
    </edge>
    <edge id=":45_0" function="internal">
        <lane id=":45_0_0" index="0" disallow="pedestrian" speed="9.46" length="9.89" shape="444.06,197.82 439.07,196.12 435.08,195.38 434.51,195.42"/>
    </edge>
    <edge id=":45_1" function="internal">
        <lane id=":45_1_0" index="0" disallow="pedestrian" speed="8.52" length="14.76" shape="445.24,194.85 440.06,192.06 437.25,188.75 436.79,184.93 437.06,184.30"/>
    </edge>
    <edge id=":45_6" function="internal">
        <lane id=":45_6_0" index="0" disallow="pedestrian" speed="9.46" length="4.78" shape="434.51,195.42 432.07,195.60 430.06,196.78"/>
    </edge>
    <edge id=":45_7" function="internal">
        <lane id=":45_7_0" index="0" disallow="pedestrian" speed="8.52" length="4.06" shape="437.06,184.30 438.69,180.58"/>
    </edge>
    <edge id=":45_2" function="internal">
        <lane id=":45_2_0" index="0" disallow="pedestrian" speed="6.31" length="5.49" shape="444.01,184.13 442.82,186.63 442.82,188.75 443.16,189.25"/>
    </edge>
    <edge id=":45_3" function="internal">
        <lane id=":45_3_0" index="0" disallow="pedestrian" speed="13.89" length="18.35" shape="441.35,182.35 438.31,186.87 436.11,189.88 433.72,192.74 430.06,196.78"/>
    </edge>
    <edge id=":45_8" function="internal">
        <lane id=":45_8_0" index="0" disallow="pedestrian" speed="6.31" length="4.29" shape="443.16,189.25 444.02,190.50 446.42,191.88"/>
    </edge>
    <edge id=":45_4" function="internal">
        <lane id=":45_4_0" index="0" disallow="pedestrian" speed="13.89" length="18.00" shape="425.34,192.46 429.27,188.87 432.41,186.83 435.36,184.64 438.69,180.58"/>
    </edge>
    <edge id=":45_5" function="internal">
        <lane id=":45_5_0" index="0" disallow="pedestrian" speed="11.03" length="4.42" shape="427.70,194.62 431.15,191.87"/>
    </edge>
    <edge id=":45_9" function="internal">
        <lane id=":45_9_0" index="0" disallow="pedestrian" speed="11.03" length="15.80" shape="431.15,191.87 431.43,191.65 435.79,190.20 440.79,190.27 446.42,191.88"/>
    </edge>
    <edge id=":45_c0" function="crossing" crossingEdges="-46 46">
        <lane id=":45_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="445.15,189.65 441.61,198.57" outlineShape="447.05,190.30 443.43,199.40 440.36,198.17 439.69,197.98 439.75,197.83 443.30,188.91 444.45,187.16 444.42,187.27 444.52,188.22 444.98,189.06 445.81,189.78"/>
    </edge>
    <edge id=":45_c1" function="crossing" crossingEdges="52 -52">
        <lane id=":45_c1_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="436.25,181.35 444.23,186.68" outlineShape="437.36,179.69 445.34,185.02 444.70,186.20 444.42,187.27 444.52,188.22 444.98,189.06 445.06,189.13 443.12,188.35 435.14,183.01 434.88,182.84 435.09,182.65"/>
    </edge>
    <edge id=":45_c2" function="crossing" crossingEdges="54 -54">
        <lane id=":45_c2_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="432.59,196.38 425.50,189.91" outlineShape="431.25,197.86 424.16,191.38 426.86,188.77 427.06,188.62 436.41,197.15 435.44,196.97 433.62,196.91 432.22,197.20"/>
    </edge>
    <edge id=":45_w0" function="walkingarea">
        <lane id=":45_w0_0" index="0" allow="pedestrian" speed="2.78" length="7.63" width="4.00" shape="431.25,197.86 432.72,199.20 442.72,201.17 443.46,199.31 440.36,198.17 437.69,197.39 435.44,196.97 433.62,196.91 432.22,197.20"/>
    </edge>
    <edge id=":45_w1" function="walkingarea">
        <lane id=":45_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.34" width="4.00" shape="447.01,190.39 447.75,188.53 447.01,186.13 445.34,185.02 444.70,186.20 444.42,187.27 444.52,188.22 444.98,189.06 445.81,189.78"/>
    </edge>
    <edge id=":45_w2" function="walkingarea">
        <lane id=":45_w2_0" index="0" allow="pedestrian" speed="2.78" length="11.17" width="4.00" shape="437.36,179.69 435.70,178.58 422.68,190.04 424.16,191.38 426.86,188.77 429.13,187.09 431.15,185.84 433.08,184.53 435.09,182.65"/>
    </edge>
    <edge id=":457_0" function="internal">
        <lane id=":457_0_0" index="0" disallow="pedestrian" speed="6.43" length="3.86" shape="963.11,261.63 961.49,260.08 959.98,259.48"/>
    </edge>
    <edge id=":457_1" function="internal">
        <lane id=":457_1_0" index="0" disallow="pedestrian" speed="11.11" length="14.70" shape="965.61,259.64 963.07,255.47 961.91,251.15 962.13,246.68 962.42,245.86"/>
    </edge>
    <edge id=":457_7" function="internal">
        <lane id=":457_7_0" index="0" disallow="pedestrian" speed="6.43" length="4.38" shape="959.98,259.48 959.74,259.38 957.85,259.51 955.84,260.49"/>
    </edge>
    <edge id=":457_8" function="internal">
        <lane id=":457_8_0" index="0" disallow="pedestrian" speed="11.11" length="4.03" shape="962.42,245.86 963.75,242.06"/>
    </edge>
    <edge id=":457_2" function="internal">
        <lane id=":457_2_0" index="0" disallow="pedestrian" speed="9.47" length="9.00" shape="969.49,244.88 967.76,249.04 966.95,252.55 966.99,253.44"/>
    </edge>
    <edge id=":457_3" function="internal">
        <lane id=":457_3_0" index="0" disallow="pedestrian" speed="13.89" length="20.32" shape="969.49,244.88 966.64,250.44 964.18,254.01 960.97,256.93 955.84,260.49"/>
        <lane id=":457_3_1" index="1" disallow="pedestrian" speed="13.89" length="20.32" shape="966.62,243.47 964.00,248.58 961.74,251.87 958.78,254.55 954.06,257.82"/>
    </edge>
    <edge id=":457_9" function="internal">
        <lane id=":457_9_0" index="0" disallow="pedestrian" speed="9.47" length="4.44" shape="966.99,253.44 967.07,255.42 968.12,257.65"/>
    </edge>
    <edge id=":457_5" function="internal">
        <lane id=":457_5_0" index="0" disallow="pedestrian" speed="13.89" length="17.29" shape="950.51,252.50 955.01,249.96 958.36,248.36 961.10,246.22 963.75,242.06"/>
    </edge>
    <edge id=":457_6" function="internal">
        <lane id=":457_6_0" index="0" disallow="pedestrian" speed="9.22" length="4.52" shape="952.29,255.16 956.36,253.20"/>
    </edge>
    <edge id=":457_10" function="internal">
        <lane id=":457_10_0" index="0" disallow="pedestrian" speed="9.22" length="13.44" shape="956.36,253.20 956.67,253.05 960.78,252.76 964.59,254.29 968.12,257.65"/>
    </edge>
    <edge id=":457_c0" function="crossing" crossingEdges="606 -606">
        <lane id=":457_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="968.13,255.09 960.61,261.05" outlineShape="969.37,256.65 961.85,262.62 961.10,261.83 960.31,261.30 959.48,261.04 958.60,261.03 957.94,261.22 959.37,259.49 966.89,253.52 968.58,252.30 968.48,254.08 968.75,255.51"/>
    </edge>
    <edge id=":457_c1" function="crossing" crossingEdges="742 -742">
        <lane id=":457_c1_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="961.43,243.15 970.05,247.38" outlineShape="962.32,241.35 970.93,245.59 969.79,248.13 969.39,249.29 960.17,244.75 960.61,244.27"/>
    </edge>
    <edge id=":457_c2" function="crossing" crossingEdges="-458 458">
        <lane id=":457_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="958.39,260.70 951.28,250.06" outlineShape="956.73,261.82 949.62,251.17 952.63,249.40 953.10,249.18 952.95,248.95 960.05,259.59 960.88,261.68 960.31,261.30 959.48,261.04 958.60,261.03 957.69,261.29"/>
    </edge>
    <edge id=":457_w0" function="walkingarea">
        <lane id=":457_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.99" width="4.00" shape="956.73,261.82 957.84,263.48 960.29,263.86 961.85,262.62 961.10,261.83 960.31,261.30 959.48,261.04 958.60,261.03 957.69,261.29"/>
    </edge>
    <edge id=":457_w1" function="walkingarea">
        <lane id=":457_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.83" width="4.00" shape="969.37,256.65 970.94,255.41 972.73,246.47 970.93,245.59 969.79,248.13 969.00,250.39 968.56,252.38 968.48,254.08 968.75,255.51"/>
    </edge>
    <edge id=":457_w2" function="walkingarea">
        <lane id=":457_w2_0" index="0" allow="pedestrian" speed="2.78" length="10.04" width="4.00" shape="962.32,241.35 960.52,240.47 948.51,249.51 949.62,251.17 952.63,249.40 955.09,248.25 957.14,247.29 958.93,246.11 960.61,244.27"/>
    </edge>
    <edge id=":492_w0" function="walkingarea">
        <lane id=":492_w0_0" index="0" allow="pedestrian" speed="2.78" length="11.60" width="2.00" shape="215.62,455.16 213.95,454.06 225.29,461.57 223.63,460.46"/>
    </edge>
    <edge id=":500_0" function="internal">
        <lane id=":500_0_0" index="0" disallow="pedestrian" speed="7.09" length="7.55" shape="775.83,455.06 774.55,451.15 772.82,448.69 772.43,448.51"/>
    </edge>
    <edge id=":500_1" function="internal">
        <lane id=":500_1_0" index="0" disallow="pedestrian" speed="13.89" length="25.29" shape="775.83,455.06 774.97,447.56 776.02,442.04 778.39,437.07 781.48,431.22"/>
    </edge>
    <edge id=":500_2" function="internal">
        <lane id=":500_2_0" index="0" disallow="pedestrian" speed="9.16" length="6.30" shape="778.95,454.35 778.59,448.43 778.75,448.10"/>
    </edge>
    <edge id=":500_12" function="internal">
        <lane id=":500_12_0" index="0" disallow="pedestrian" speed="7.09" length="4.69" shape="772.43,448.51 770.62,447.67 767.96,448.10"/>
    </edge>
    <edge id=":500_13" function="internal">
        <lane id=":500_13_0" index="0" disallow="pedestrian" speed="9.16" length="16.00" shape="778.75,448.10 780.58,444.23 784.91,441.74 791.59,440.97"/>
    </edge>
    <edge id=":500_3" function="internal">
        <lane id=":500_3_0" index="0" disallow="pedestrian" speed="7.21" length="8.50" shape="791.53,447.37 786.85,447.71 783.71,448.88 783.42,449.24"/>
    </edge>
    <edge id=":500_4" function="internal">
        <lane id=":500_4_0" index="0" disallow="pedestrian" speed="13.89" length="23.85" shape="791.53,447.37 784.18,446.91 778.81,446.30 773.91,446.40 767.96,448.10"/>
    </edge>
    <edge id=":500_5" function="internal">
        <lane id=":500_5_0" index="0" disallow="pedestrian" speed="8.48" length="7.43" shape="791.56,444.17 784.86,443.29 784.29,442.94"/>
    </edge>
    <edge id=":500_14" function="internal">
        <lane id=":500_14_0" index="0" disallow="pedestrian" speed="7.21" length="4.87" shape="783.42,449.24 782.12,450.85 782.08,453.64"/>
    </edge>
    <edge id=":500_15" function="internal">
        <lane id=":500_15_0" index="0" disallow="pedestrian" speed="8.48" length="13.97" shape="784.29,442.94 780.94,440.84 779.81,436.82 781.48,431.22"/>
    </edge>
    <edge id=":500_6" function="internal">
        <lane id=":500_6_0" index="0" disallow="pedestrian" speed="6.19" length="6.53" shape="787.25,433.99 786.28,437.01 786.68,439.18 787.61,439.87"/>
    </edge>
    <edge id=":500_7" function="internal">
        <lane id=":500_7_0" index="0" disallow="pedestrian" speed="13.89" length="17.02" shape="787.25,433.99 784.28,439.55 782.19,443.60 781.33,447.75 781.57,449.66"/>
    </edge>
    <edge id=":500_8" function="internal">
        <lane id=":500_8_0" index="0" disallow="pedestrian" speed="13.89" length="23.40" shape="784.36,432.60 781.05,438.80 777.82,442.78 773.76,445.55 767.96,448.10"/>
    </edge>
    <edge id=":500_16" function="internal">
        <lane id=":500_16_0" index="0" disallow="pedestrian" speed="6.19" length="4.23" shape="787.61,439.87 788.46,440.50 791.59,440.97"/>
    </edge>
    <edge id=":500_17" function="internal">
        <lane id=":500_17_0" index="0" disallow="pedestrian" speed="13.89" length="4.02" shape="781.57,449.66 782.08,453.64"/>
    </edge>
    <edge id=":500_9" function="internal">
        <lane id=":500_9_0" index="0" disallow="pedestrian" speed="13.89" length="16.10" shape="765.59,442.15 771.27,440.16 775.33,438.61 778.50,436.10 779.38,434.65"/>
    </edge>
    <edge id=":500_10" function="internal">
        <lane id=":500_10_0" index="0" disallow="pedestrian" speed="13.89" length="26.39" shape="765.59,442.15 773.35,439.92 779.38,439.71 785.01,440.43 791.59,440.97"/>
    </edge>
    <edge id=":500_11" function="internal">
        <lane id=":500_11_0" index="0" disallow="pedestrian" speed="9.07" length="6.38" shape="766.78,445.13 772.33,443.83 772.99,443.97"/>
    </edge>
    <edge id=":500_18" function="internal">
        <lane id=":500_18_0" index="0" disallow="pedestrian" speed="13.89" length="4.02" shape="779.38,434.65 781.48,431.22"/>
    </edge>
    <edge id=":500_19" function="internal">
        <lane id=":500_19_0" index="0" disallow="pedestrian" speed="9.07" length="14.38" shape="772.99,443.97 776.73,444.81 779.98,448.09 782.08,453.64"/>
    </edge>
    <edge id=":500_c0" function="crossing" crossingEdges="523 -523">
        <lane id=":500_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="783.19,451.34 773.83,453.46" outlineShape="783.64,453.29 774.27,455.41 773.65,453.19 772.95,451.61 773.39,451.51 782.75,449.39 785.10,450.00 784.07,450.85 783.58,451.94"/>
    </edge>
    <edge id=":500_c1" function="crossing" crossingEdges="529 -529">
        <lane id=":500_c1_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="789.61,439.34 789.51,448.94" outlineShape="791.61,439.37 791.51,448.97 788.83,449.06 787.51,449.27 787.51,448.92 787.61,439.32 788.03,437.26 788.31,438.17 789.00,438.82 790.10,439.22"/>
    </edge>
    <edge id=":500_c2" function="crossing" crossingEdges="-501 501">
        <lane id=":500_c2_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="779.17,432.34 787.83,436.48" outlineShape="780.03,430.53 788.69,434.68 788.78,434.72 788.16,436.09 788.03,437.26 788.31,438.17 789.00,438.82 786.97,438.29 778.31,434.14 778.04,434.01 778.15,433.89"/>
    </edge>
    <edge id=":500_c3" function="crossing" crossingEdges="519 -519">
        <lane id=":500_c3_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="770.41,448.84 766.86,439.93" outlineShape="768.56,449.58 765.00,440.67 764.96,440.57 765.00,440.67 768.77,439.32 768.72,439.19 772.27,448.10 772.22,450.54 772.00,450.24 770.98,449.52 769.83,449.30"/>
    </edge>
    <edge id=":500_w0" function="walkingarea">
        <lane id=":500_w0_0" index="0" allow="pedestrian" speed="2.78" length="5.01" width="4.00" shape="768.56,449.58 769.30,451.44 772.32,455.86 774.27,455.41 773.65,453.19 772.89,451.46 772.00,450.24 770.98,449.52 769.83,449.30"/>
    </edge>
    <edge id=":500_w1" function="walkingarea">
        <lane id=":500_w1_0" index="0" allow="pedestrian" speed="2.78" length="5.60" width="4.00" shape="783.64,453.29 785.59,452.85 791.49,450.97 791.51,448.97 788.83,449.06 786.69,449.40 785.10,450.00 784.07,450.85 783.58,451.94"/>
    </edge>
    <edge id=":500_w2" function="walkingarea">
        <lane id=":500_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.36" width="4.00" shape="791.61,439.37 791.63,437.37 790.50,435.54 788.69,434.68 788.16,436.09 788.03,437.26 788.31,438.17 789.00,438.82 790.10,439.22"/>
    </edge>
    <edge id=":500_w3" function="walkingarea">
        <lane id=":500_w3_0" index="0" allow="pedestrian" speed="2.78" length="11.40" width="4.00" shape="780.03,430.53 778.23,429.67 764.26,438.81 765.00,440.67 768.77,439.32 771.77,438.36 774.21,437.41 776.27,436.05 778.15,433.89"/>
    </edge>
    <edge id=":51_0" function="internal">
        <lane id=":51_0_0" index="0" disallow="pedestrian" speed="6.65" length="7.15" shape="496.11,113.12 494.25,112.86 492.59,113.16 491.14,114.02 489.90,115.44"/>
        <lane id=":51_0_1" index="1" disallow="pedestrian" speed="7.52" length="9.35" shape="496.11,113.12 492.86,112.42 490.29,112.27 488.42,112.69 487.23,113.67"/>
    </edge>
    <edge id=":51_2" function="internal">
        <lane id=":51_2_0" index="0" disallow="pedestrian" speed="8.87" length="13.32" shape="484.57,111.89 486.46,110.11 489.15,109.21 492.65,109.18 496.95,110.03"/>
    </edge>
    <edge id=":51_c0" function="crossing" crossingEdges="-57 57">
        <lane id=":51_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="495.44,107.96 493.76,114.14" outlineShape="497.37,108.48 495.69,114.66 495.67,114.76 495.69,114.66 494.78,114.49 493.94,114.50 493.16,114.69 492.45,115.06 491.80,115.61 491.64,115.81 491.83,113.61 493.52,107.43 493.44,107.70 494.06,107.76"/>
    </edge>
    <edge id=":51_w0" function="walkingarea">
        <lane id=":51_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.03" width="4.00" shape="491.23,116.33 492.89,117.44 495.17,116.59 495.69,114.66 494.78,114.49 493.94,114.50 493.16,114.69 492.45,115.06 491.80,115.61"/>
    </edge>
    <edge id=":51_w1" function="walkingarea">
        <lane id=":51_w1_0" index="0" allow="pedestrian" speed="2.78" length="10.34" width="4.00" shape="497.37,108.48 497.90,106.55 494.13,105.75 490.79,105.48 487.86,105.77 485.35,106.59 483.25,107.97 481.58,109.89 483.24,111.00 484.63,109.44 486.41,108.33 488.57,107.68 491.12,107.49 494.06,107.76"/>
    </edge>
    <edge id=":514_0" function="internal">
        <lane id=":514_0_0" index="0" disallow="pedestrian" speed="7.13" length="6.52" shape="801.94,175.55 799.90,172.67 797.75,171.00 797.49,170.95"/>
    </edge>
    <edge id=":514_1" function="internal">
        <lane id=":514_1_0" index="0" disallow="pedestrian" speed="13.89" length="23.08" shape="801.94,175.55 798.94,169.88 796.98,165.17 795.50,160.25 793.97,154.01"/>
    </edge>
    <edge id=":514_2" function="internal">
        <lane id=":514_2_0" index="0" disallow="pedestrian" speed="9.61" length="4.99" shape="801.94,175.55 800.18,170.89"/>
    </edge>
    <edge id=":514_14" function="internal">
        <lane id=":514_14_0" index="0" disallow="pedestrian" speed="7.13" length="4.55" shape="797.49,170.95 795.48,170.56 793.10,171.34"/>
    </edge>
    <edge id=":514_15" function="internal">
        <lane id=":514_15_0" index="0" disallow="pedestrian" speed="9.61" length="14.44" shape="800.18,170.89 800.37,166.54 802.50,162.51 806.60,158.79"/>
    </edge>
    <edge id=":514_3" function="internal">
        <lane id=":514_3_0" index="0" disallow="pedestrian" speed="6.99" length="5.42" shape="810.27,164.03 808.09,165.97 806.90,168.00 806.88,168.14"/>
    </edge>
    <edge id=":514_4" function="internal">
        <lane id=":514_4_0" index="0" disallow="pedestrian" speed="13.89" length="18.75" shape="810.27,164.03 805.51,166.78 801.86,167.96 798.13,169.00 793.10,171.34"/>
    </edge>
    <edge id=":514_5" function="internal">
        <lane id=":514_5_0" index="0" disallow="pedestrian" speed="8.47" length="4.32" shape="808.43,161.41 804.54,163.29"/>
    </edge>
    <edge id=":514_16" function="internal">
        <lane id=":514_16_0" index="0" disallow="pedestrian" speed="6.99" length="4.39" shape="806.88,168.14 806.70,170.14 807.51,172.39"/>
    </edge>
    <edge id=":514_17" function="internal">
        <lane id=":514_17_0" index="0" disallow="pedestrian" speed="8.47" length="16.35" shape="804.54,163.29 803.45,163.81 799.38,163.38 796.22,160.11 793.97,154.01"/>
    </edge>
    <edge id=":514_6" function="internal">
        <lane id=":514_6_0" index="0" disallow="pedestrian" speed="6.21" length="6.23" shape="797.09,153.26 798.20,156.11 799.85,157.54 800.84,157.55"/>
    </edge>
    <edge id=":514_7" function="internal">
        <lane id=":514_7_0" index="0" disallow="pedestrian" speed="13.89" length="22.07" shape="797.09,153.26 798.94,159.03 801.15,162.92 803.93,166.77 807.51,172.39"/>
        <lane id=":514_7_1" index="1" disallow="pedestrian" speed="13.89" length="22.07" shape="797.09,153.26 798.49,159.25 799.73,163.67 801.56,168.05 804.73,173.97"/>
    </edge>
    <edge id=":514_9" function="internal">
        <lane id=":514_9_0" index="0" disallow="pedestrian" speed="10.53" length="6.83" shape="797.09,153.26 798.08,159.61 798.06,160.02"/>
    </edge>
    <edge id=":514_18" function="internal">
        <lane id=":514_18_0" index="0" disallow="pedestrian" speed="6.21" length="4.25" shape="800.84,157.55 802.04,157.56 804.76,156.17"/>
    </edge>
    <edge id=":514_19" function="internal">
        <lane id=":514_19_0" index="0" disallow="pedestrian" speed="10.53" length="13.00" shape="798.06,160.02 797.75,164.74 796.09,168.65 793.10,171.34"/>
    </edge>
    <edge id=":514_10" function="internal">
        <lane id=":514_10_0" index="0" disallow="pedestrian" speed="9.42" length="11.71" shape="791.52,168.56 793.63,166.54 794.74,163.43 794.86,159.26 794.64,157.96"/>
    </edge>
    <edge id=":514_11" function="internal">
        <lane id=":514_11_0" index="0" disallow="pedestrian" speed="13.89" length="18.11" shape="791.52,168.56 795.86,165.46 798.31,162.64 800.67,159.67 804.76,156.17"/>
        <lane id=":514_11_1" index="1" disallow="pedestrian" speed="13.89" length="18.11" shape="791.52,168.56 796.13,165.88 799.23,163.94 802.24,161.87 806.60,158.79"/>
    </edge>
    <edge id=":514_13" function="internal">
        <lane id=":514_13_0" index="0" disallow="pedestrian" speed="8.51" length="4.32" shape="791.52,168.56 795.21,167.26 795.61,167.32"/>
    </edge>
    <edge id=":514_20" function="internal">
        <lane id=":514_20_0" index="0" disallow="pedestrian" speed="9.42" length="4.01" shape="794.64,157.96 793.97,154.01"/>
    </edge>
    <edge id=":514_21" function="internal">
        <lane id=":514_21_0" index="0" disallow="pedestrian" speed="8.51" length="11.89" shape="795.61,167.32 798.65,167.73 801.82,169.97 804.73,173.97"/>
    </edge>
    <edge id=":514_c0" function="crossing" crossingEdges="542 -542">
        <lane id=":514_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="807.91,169.86 799.57,174.60" outlineShape="808.90,171.59 800.55,176.34 799.49,174.69 798.40,173.45 798.03,173.18 809.87,166.44 809.08,167.34 808.53,168.37 808.31,169.42 808.44,170.50"/>
    </edge>
    <edge id=":514_c1" function="crossing" crossingEdges="544 -544">
        <lane id=":514_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="802.20,156.01 809.55,166.49" outlineShape="803.84,154.86 811.19,165.34 809.97,166.33 809.08,167.34 808.53,168.37 808.51,168.48 807.92,167.64 800.56,157.16 799.73,155.25 800.52,155.79 801.46,155.91 802.57,155.60"/>
    </edge>
    <edge id=":514_c2" function="crossing" crossingEdges="-515 515">
        <lane id=":514_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="792.88,156.32 799.11,154.84" outlineShape="792.42,154.38 798.64,152.89 798.74,152.87 798.64,152.89 799.11,154.28 799.73,155.25 800.52,155.79 801.46,155.91 799.57,156.78 793.35,158.27 793.13,158.32 793.06,157.63"/>
    </edge>
    <edge id=":514_c3" function="crossing" crossingEdges="-533 533">
        <lane id=":514_c3_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="795.63,171.74 792.46,166.18" outlineShape="793.90,172.73 790.72,167.17 791.93,166.16 792.77,164.69 793.08,163.42 794.20,165.19 797.37,170.75 797.91,173.09 797.30,172.64 796.18,172.25 795.05,172.28"/>
    </edge>
    <edge id=":514_w0" function="walkingarea">
        <lane id=":514_w0_0" index="0" allow="pedestrian" speed="2.78" length="4.55" width="4.00" shape="793.90,172.73 794.89,174.47 798.82,177.33 800.55,176.34 799.49,174.69 798.40,173.45 797.30,172.64 796.18,172.25 795.05,172.28"/>
    </edge>
    <edge id=":514_w1" function="walkingarea">
        <lane id=":514_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.92" width="4.00" shape="808.90,171.59 810.64,170.61 812.34,166.98 811.19,165.34 809.97,166.33 809.08,167.34 808.53,168.37 808.31,169.42 808.44,170.50"/>
    </edge>
    <edge id=":514_w2" function="walkingarea">
        <lane id=":514_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.36" width="4.00" shape="803.84,154.86 802.69,153.23 800.59,152.43 798.64,152.89 799.11,154.28 799.73,155.25 800.52,155.79 801.46,155.91 802.57,155.60"/>
    </edge>
    <edge id=":514_w3" function="walkingarea">
        <lane id=":514_w3_0" index="0" allow="pedestrian" speed="2.78" length="8.01" width="4.00" shape="792.42,154.38 790.47,154.84 789.73,165.44 790.72,167.17 791.93,166.16 792.77,164.69 793.24,162.78 793.33,160.43 793.06,157.63"/>
    </edge>
    <edge id=":518_0" function="internal">
        <lane id=":518_0_0" index="0" disallow="pedestrian" speed="9.24" length="16.46" shape="667.96,493.20 666.41,491.11 663.37,489.84 658.85,489.41 652.85,489.81"/>
    </edge>
    <edge id=":518_1" function="internal">
        <lane id=":518_1_0" index="0" disallow="pedestrian" speed="7.96" length="13.30" shape="667.96,493.20 667.35,489.64 667.98,486.67 669.86,484.29 673.00,482.50"/>
    </edge>
    <edge id=":518_2" function="internal">
        <lane id=":518_2_0" index="0" disallow="pedestrian" speed="6.44" length="4.04" shape="674.18,485.47 672.21,486.60 671.11,487.98"/>
    </edge>
    <edge id=":518_3" function="internal">
        <lane id=":518_3_0" index="0" disallow="pedestrian" speed="13.89" length="21.88" shape="674.18,485.47 668.33,487.54 663.76,488.58 659.06,489.14 652.85,489.81"/>
    </edge>
    <edge id=":518_7" function="internal">
        <lane id=":518_7_0" index="0" disallow="pedestrian" speed="6.44" length="4.35" shape="671.11,487.98 671.02,488.10 670.62,489.98 671.01,492.22"/>
    </edge>
    <edge id=":518_4" function="internal">
        <lane id=":518_4_0" index="0" disallow="pedestrian" speed="13.89" length="20.90" shape="652.46,486.63 658.33,485.55 662.27,484.06 666.15,482.08 671.82,479.53"/>
        <lane id=":518_4_1" index="1" disallow="pedestrian" speed="13.89" length="20.90" shape="652.46,486.63 658.49,486.02 662.81,485.57 667.08,484.61 673.00,482.50"/>
    </edge>
    <edge id=":518_6" function="internal">
        <lane id=":518_6_0" index="0" disallow="pedestrian" speed="10.34" length="8.30" shape="652.46,486.63 659.67,486.25 660.74,486.41"/>
    </edge>
    <edge id=":518_8" function="internal">
        <lane id=":518_8_0" index="0" disallow="pedestrian" speed="10.34" length="12.52" shape="660.74,486.41 665.16,487.05 668.94,489.05 671.01,492.22"/>
    </edge>
    <edge id=":518_c0" function="crossing" crossingEdges="862 -862">
        <lane id=":518_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="671.92,489.83 665.83,491.79" outlineShape="672.63,491.70 666.44,493.70 665.73,492.58 664.41,491.76 663.07,491.39 665.21,489.89 671.30,487.92 673.52,487.68 673.04,488.08 672.54,488.82 672.29,489.67 672.29,490.64"/>
    </edge>
    <edge id=":518_c1" function="crossing" crossingEdges="-519 519">
        <lane id=":518_c1_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="669.37,478.78 672.92,487.70" outlineShape="671.22,478.04 674.78,486.96 674.81,487.05 674.78,486.96 673.78,487.46 673.04,488.08 672.54,488.82 672.29,489.67 672.29,490.30 671.06,488.44 667.51,479.52 667.56,479.64"/>
    </edge>
    <edge id=":518_c2" function="crossing" crossingEdges="-729 729">
        <lane id=":518_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="655.03,491.16 654.26,484.80" outlineShape="653.04,491.40 652.27,485.04 656.22,484.41 657.03,491.05 656.80,491.05"/>
    </edge>
    <edge id=":518_w0" function="walkingarea">
        <lane id=":518_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.54" width="4.00" shape="653.04,491.40 653.28,493.38 664.54,494.31 666.44,493.70 665.73,492.58 664.41,491.76 662.48,491.23 659.94,491.00 656.80,491.05"/>
    </edge>
    <edge id=":518_w1" function="walkingarea">
        <lane id=":518_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.04" width="4.00" shape="672.53,491.73 674.44,491.12 675.52,488.82 674.78,486.96 673.78,487.46 673.04,488.08 672.54,488.82 672.29,489.67 672.29,490.64"/>
    </edge>
    <edge id=":518_w2" function="walkingarea">
        <lane id=":518_w2_0" index="0" allow="pedestrian" speed="2.78" length="12.83" width="4.00" shape="671.22,478.04 670.48,476.18 652.03,483.06 652.27,485.04 656.51,484.36 659.56,483.52 661.99,482.49 664.37,481.25 667.26,479.77"/>
    </edge>
    <edge id=":522_0" function="internal">
        <lane id=":522_0_0" index="0" disallow="pedestrian" speed="6.42" length="9.31" shape="800.90,535.76 799.04,533.97 797.09,533.27 795.05,533.65 792.92,535.11"/>
    </edge>
    <edge id=":522_1" function="internal">
        <lane id=":522_1_0" index="0" disallow="pedestrian" speed="13.89" length="19.31" shape="800.90,535.76 797.04,531.30 794.22,528.26 792.12,524.88 790.42,519.40"/>
        <lane id=":522_1_1" index="1" disallow="pedestrian" speed="13.89" length="19.31" shape="800.90,535.76 797.63,531.28 795.85,527.88 794.75,524.15 793.54,518.69"/>
    </edge>
    <edge id=":522_3" function="internal">
        <lane id=":522_3_0" index="0" disallow="pedestrian" speed="13.89" length="17.20" shape="796.66,517.99 798.17,522.65 800.07,525.49 802.59,528.03 805.95,531.82"/>
        <lane id=":522_3_1" index="1" disallow="pedestrian" speed="13.89" length="17.20" shape="796.66,517.99 797.78,523.04 798.77,526.49 800.40,529.64 803.42,533.79"/>
    </edge>
    <edge id=":522_5" function="internal">
        <lane id=":522_5_0" index="0" disallow="pedestrian" speed="11.52" length="18.37" shape="796.66,517.99 797.39,523.30 797.01,527.92 795.52,531.86 792.92,535.11"/>
    </edge>
    <edge id=":522_6" function="internal">
        <lane id=":522_6_0" index="0" disallow="pedestrian" speed="9.26" length="7.63" shape="788.59,530.40 790.04,528.48 790.83,526.00 790.94,523.38"/>
        <lane id=":522_6_1" index="1" disallow="pedestrian" speed="10.45" length="10.99" shape="790.76,532.75 792.78,530.17 793.92,526.96 794.17,523.14 794.11,522.67"/>
    </edge>
    <edge id=":522_8" function="internal">
        <lane id=":522_8_0" index="0" disallow="pedestrian" speed="7.93" length="14.78" shape="790.76,532.75 794.13,530.43 797.37,529.83 800.47,530.95 803.42,533.79"/>
    </edge>
    <edge id=":522_9" function="internal">
        <lane id=":522_9_0" index="0" disallow="pedestrian" speed="9.26" length="4.02" shape="790.94,523.38 790.96,522.98 790.42,519.40"/>
        <lane id=":522_9_1" index="1" disallow="pedestrian" speed="10.45" length="4.01" shape="794.11,522.67 793.54,518.69"/>
    </edge>
    <edge id=":522_c0" function="crossing" crossingEdges="-987 987">
        <lane id=":522_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="805.98,529.26 798.41,535.17" outlineShape="807.21,530.83 799.64,536.74 798.77,535.82 797.88,535.23 796.95,534.98 796.00,535.08 795.76,535.18 797.18,533.59 804.75,527.68 804.57,527.82 804.96,528.21"/>
    </edge>
    <edge id=":522_c1" function="crossing" crossingEdges="-523 523">
        <lane id=":522_c1_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="789.30,521.71 798.66,519.58" outlineShape="788.86,519.76 798.22,517.63 799.16,520.88 799.44,521.46 789.39,523.74 789.25,521.91"/>
    </edge>
    <edge id=":522_c2" function="crossing" crossingEdges="736 -736">
        <lane id=":522_c2_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="795.48,534.93 788.97,527.87" outlineShape="794.08,536.36 787.50,529.22 788.35,528.22 788.94,526.98 789.29,525.52 789.31,525.28 790.44,526.51 796.95,533.57 798.09,535.37 797.88,535.23 796.95,534.98 796.00,535.08 795.02,535.51"/>
    </edge>
    <edge id=":522_w0" function="walkingarea">
        <lane id=":522_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.32" width="4.00" shape="794.01,536.28 795.36,537.75 798.07,537.97 799.64,536.74 798.77,535.82 797.88,535.23 796.95,534.98 796.00,535.08 795.02,535.51"/>
    </edge>
    <edge id=":522_w1" function="walkingarea">
        <lane id=":522_w1_0" index="0" allow="pedestrian" speed="2.78" length="9.99" width="4.00" shape="807.21,530.83 808.78,529.60 800.17,517.19 798.22,517.63 799.16,520.88 800.24,523.12 801.53,524.79 803.09,526.34 804.96,528.21"/>
    </edge>
    <edge id=":522_w2" function="walkingarea">
        <lane id=":522_w2_0" index="0" allow="pedestrian" speed="2.78" length="5.73" width="4.00" shape="788.86,519.76 786.91,520.20 786.15,527.75 787.50,529.22 788.35,528.22 788.94,526.98 789.29,525.52 789.39,523.83 789.25,521.91"/>
    </edge>
    <edge id=":528_w0" function="walkingarea">
        <lane id=":528_w0_0" index="0" allow="pedestrian" speed="2.78" length="11.60" width="2.00" shape="899.67,450.12 899.65,452.12 899.80,438.52 899.77,440.52"/>
    </edge>
    <edge id=":53_0" function="internal">
        <lane id=":53_0_0" index="0" disallow="pedestrian" speed="6.45" length="8.41" shape="375.15,259.50 374.82,257.23 373.85,255.58 372.24,254.52 370.00,254.07"/>
    </edge>
    <edge id=":53_1" function="internal">
        <lane id=":53_1_0" index="0" disallow="pedestrian" speed="13.19" length="14.07" shape="375.15,259.50 374.75,255.02 374.28,251.74 374.72,248.80 377.04,245.37"/>
        <lane id=":53_1_1" index="1" disallow="pedestrian" speed="12.44" length="14.07" shape="375.15,259.50 375.20,255.61 375.66,252.89 376.93,250.49 379.41,247.53"/>
    </edge>
    <edge id=":53_3" function="internal">
        <lane id=":53_3_0" index="0" disallow="pedestrian" speed="11.27" length="10.79" shape="381.77,249.69 379.76,252.10 378.74,254.07 378.38,256.30 378.35,259.48"/>
    </edge>
    <edge id=":53_4" function="internal">
        <lane id=":53_4_0" index="0" disallow="pedestrian" speed="10.87" length="12.99" shape="381.77,249.69 379.39,251.77 376.63,253.19 373.50,253.96 370.00,254.07"/>
    </edge>
    <edge id=":53_5" function="internal">
        <lane id=":53_5_0" index="0" disallow="pedestrian" speed="8.26" length="3.00" shape="370.38,247.68 372.42,247.63 373.35,247.42"/>
        <lane id=":53_5_1" index="1" disallow="pedestrian" speed="9.66" length="6.01" shape="370.19,250.88 372.96,250.79 375.42,250.21 376.06,249.89"/>
    </edge>
    <edge id=":53_7" function="internal">
        <lane id=":53_7_0" index="0" disallow="pedestrian" speed="7.96" length="13.34" shape="370.19,250.88 373.74,251.59 376.29,253.26 377.82,255.89 378.35,259.48"/>
    </edge>
    <edge id=":53_8" function="internal">
        <lane id=":53_8_0" index="0" disallow="pedestrian" speed="8.26" length="4.29" shape="373.35,247.42 374.21,247.23 375.75,246.48 377.04,245.37"/>
        <lane id=":53_8_1" index="1" disallow="pedestrian" speed="9.66" length="4.13" shape="376.06,249.89 377.57,249.12 379.41,247.53"/>
    </edge>
    <edge id=":53_c0" function="crossing" crossingEdges="124 -124">
        <lane id=":53_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="379.94,257.47 373.54,257.50" outlineShape="380.05,259.47 373.45,259.51 373.44,258.39 373.13,257.47 372.63,256.73 371.92,256.19 371.35,255.96 373.53,255.50 379.93,255.47 380.12,255.47 380.03,255.92 379.95,257.46"/>
    </edge>
    <edge id=":53_c1" function="crossing" crossingEdges="-54 54">
        <lane id=":53_c1_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="374.51,245.77 381.60,252.24" outlineShape="375.79,244.23 382.95,250.77 381.65,252.27 380.79,253.51 380.57,254.01 371.87,246.06 372.66,245.98 373.60,245.74 374.45,245.38 375.21,244.90"/>
    </edge>
    <edge id=":53_c2" function="crossing" crossingEdges="120 -120">
        <lane id=":53_c2_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="371.90,255.78 372.47,246.20" outlineShape="369.91,255.67 370.47,246.08 371.61,246.09 372.66,245.98 373.60,245.74 374.45,245.38 374.46,246.32 373.90,255.90 373.33,258.05 373.13,257.47 372.63,256.73 371.92,256.19 371.01,255.83"/>
    </edge>
    <edge id=":53_w0" function="walkingarea">
        <lane id=":53_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.05" width="4.00" shape="369.91,255.67 369.79,257.66 371.55,259.52 373.55,259.50 373.44,258.39 373.13,257.47 372.63,256.73 371.92,256.19 371.01,255.83"/>
    </edge>
    <edge id=":53_w1" function="walkingarea">
        <lane id=":53_w1_0" index="0" allow="pedestrian" speed="2.78" length="5.46" width="4.00" shape="379.95,259.47 381.95,259.46 384.43,252.12 382.95,250.77 381.65,252.27 380.79,253.51 380.28,254.67 380.03,255.92 379.95,257.46"/>
    </edge>
    <edge id=":53_w2" function="walkingarea">
        <lane id=":53_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.19" width="4.00" shape="375.86,244.30 374.38,242.95 370.59,244.09 370.47,246.08 371.61,246.09 372.66,245.98 373.60,245.74 374.45,245.38 375.21,244.90"/>
    </edge>
    <edge id=":543_w0" function="walkingarea">
        <lane id=":543_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.80" width="2.00" shape="877.90,118.53 879.05,120.17 869.39,106.41 870.54,108.05"/>
    </edge>
    <edge id=":596_0" function="internal">
        <lane id=":596_0_0" index="0" disallow="pedestrian" speed="10.05" length="14.00" shape="538.52,503.62 532.88,504.20 528.69,504.40 525.96,504.21 524.68,503.64"/>
        <lane id=":596_0_1" index="1" disallow="pedestrian" speed="9.27" length="11.82" shape="538.52,503.62 534.41,503.92 531.16,503.70 528.78,502.98 527.26,501.75"/>
    </edge>
    <edge id=":596_2" function="internal">
        <lane id=":596_2_0" index="0" disallow="pedestrian" speed="7.04" length="2.18" shape="532.42,497.97 533.58,499.22 533.98,499.47"/>
    </edge>
    <edge id=":596_3" function="internal">
        <lane id=":596_3_0" index="0" disallow="pedestrian" speed="7.04" length="4.37" shape="533.98,499.47 534.91,500.04 536.43,500.45 538.13,500.45"/>
    </edge>
    <edge id=":596_c0" function="crossing" crossingEdges="729 -729">
        <lane id=":596_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="535.95,499.10 536.72,505.45" outlineShape="537.94,498.86 538.71,505.21 534.97,507.59 538.95,507.20 538.71,505.21 534.74,505.69 533.97,499.34 533.88,497.22 534.27,497.67 534.88,498.19 535.56,498.56 536.29,498.80 537.09,498.90"/>
    </edge>
    <edge id=":596_w0" function="walkingarea">
        <lane id=":596_w0_0" index="0" allow="pedestrian" speed="2.78" length="10.89" width="4.00" shape="523.38,504.59 521.77,505.77 522.90,506.70 524.73,507.36 527.24,507.74 530.45,507.83 534.35,507.65 538.95,507.20 538.71,505.21 534.49,505.65 530.94,505.88 528.05,505.88 525.83,505.67 524.27,505.24"/>
    </edge>
    <edge id=":596_w1" function="walkingarea">
        <lane id=":596_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.95" width="4.00" shape="537.94,498.86 537.70,496.87 535.32,495.84 533.71,497.02 534.27,497.67 534.88,498.19 535.56,498.56 536.29,498.80 537.09,498.90"/>
    </edge>
    <edge id=":605_0" function="internal">
        <lane id=":605_0_0" index="0" disallow="pedestrian" speed="8.66" length="7.87" shape="1022.90,322.78 1020.70,322.71 1018.37,323.65 1015.90,325.61"/>
    </edge>
    <edge id=":605_1" function="internal">
        <lane id=":605_1_0" index="0" disallow="pedestrian" speed="13.89" length="23.66" shape="1022.90,322.78 1016.66,321.16 1011.79,319.45 1007.36,316.51 1002.43,311.18"/>
        <lane id=":605_1_1" index="1" disallow="pedestrian" speed="13.89" length="23.66" shape="1022.90,322.78 1017.01,320.79 1012.93,318.31 1009.34,314.67 1004.94,309.19"/>
    </edge>
    <edge id=":605_3" function="internal">
        <lane id=":605_3_0" index="0" disallow="pedestrian" speed="8.50" length="4.68" shape="1022.90,322.78 1018.67,320.77"/>
    </edge>
    <edge id=":605_15" function="internal">
        <lane id=":605_15_0" index="0" disallow="pedestrian" speed="8.66" length="3.95" shape="1015.90,325.61 1013.30,328.59"/>
    </edge>
    <edge id=":605_16" function="internal">
        <lane id=":605_16_0" index="0" disallow="pedestrian" speed="8.50" length="13.98" shape="1018.67,320.77 1016.53,317.61 1016.47,313.29 1018.48,307.81"/>
    </edge>
    <edge id=":605_4" function="internal">
        <lane id=":605_4_0" index="0" disallow="pedestrian" speed="7.12" length="8.24" shape="1021.34,309.25 1019.86,313.13 1019.77,316.17 1020.30,317.07"/>
    </edge>
    <edge id=":605_5" function="internal">
        <lane id=":605_5_0" index="0" disallow="pedestrian" speed="13.89" length="20.75" shape="1021.34,309.25 1019.08,314.87 1018.02,319.15 1016.61,323.32 1013.30,328.59"/>
        <lane id=":605_5_1" index="1" disallow="pedestrian" speed="13.89" length="20.75" shape="1021.34,309.25 1018.65,314.60 1016.68,318.27 1014.39,321.77 1010.76,326.65"/>
    </edge>
    <edge id=":605_7" function="internal">
        <lane id=":605_7_0" index="0" disallow="pedestrian" speed="8.48" length="4.45" shape="1021.34,309.25 1018.73,312.86"/>
    </edge>
    <edge id=":605_17" function="internal">
        <lane id=":605_17_0" index="0" disallow="pedestrian" speed="7.12" length="4.48" shape="1020.30,317.07 1021.06,318.35 1023.74,319.69"/>
    </edge>
    <edge id=":605_18" function="internal">
        <lane id=":605_18_0" index="0" disallow="pedestrian" speed="8.48" length="16.90" shape="1018.73,312.86 1017.93,313.97 1014.06,315.53 1009.73,313.94 1004.94,309.19"/>
    </edge>
    <edge id=":605_8" function="internal">
        <lane id=":605_8_0" index="0" disallow="pedestrian" speed="6.19" length="6.51" shape="1007.45,307.20 1009.74,309.39 1011.86,309.98 1012.88,309.46"/>
    </edge>
    <edge id=":605_9" function="internal">
        <lane id=":605_9_0" index="0" disallow="pedestrian" speed="13.89" length="21.13" shape="1007.45,307.20 1011.26,312.09 1014.30,315.40 1017.99,317.74 1023.74,319.69"/>
    </edge>
    <edge id=":605_10" function="internal">
        <lane id=":605_10_0" index="0" disallow="pedestrian" speed="10.72" length="6.82" shape="1007.45,307.20 1011.13,312.79 1011.17,312.91"/>
    </edge>
    <edge id=":605_19" function="internal">
        <lane id=":605_19_0" index="0" disallow="pedestrian" speed="6.19" length="4.23" shape="1012.88,309.46 1013.83,308.97 1015.63,306.37"/>
    </edge>
    <edge id=":605_20" function="internal">
        <lane id=":605_20_0" index="0" disallow="pedestrian" speed="10.72" length="14.50" shape="1011.17,312.91 1012.91,317.90 1012.78,322.52 1010.76,326.65"/>
    </edge>
    <edge id=":605_11" function="internal">
        <lane id=":605_11_0" index="0" disallow="pedestrian" speed="8.42" length="8.83" shape="1005.68,322.76 1006.57,320.61 1006.33,317.96 1004.95,314.82 1004.71,314.48"/>
    </edge>
    <edge id=":605_12" function="internal">
        <lane id=":605_12_0" index="0" disallow="pedestrian" speed="13.89" length="19.52" shape="1005.68,322.76 1009.08,318.19 1011.21,314.92 1013.07,311.47 1015.63,306.37"/>
        <lane id=":605_12_1" index="1" disallow="pedestrian" speed="13.89" length="19.52" shape="1008.22,324.71 1011.73,319.99 1013.93,316.62 1015.84,313.07 1018.48,307.81"/>
    </edge>
    <edge id=":605_14" function="internal">
        <lane id=":605_14_0" index="0" disallow="pedestrian" speed="10.40" length="4.48" shape="1008.22,324.71 1011.38,321.53"/>
    </edge>
    <edge id=":605_21" function="internal">
        <lane id=":605_21_0" index="0" disallow="pedestrian" speed="8.42" length="4.01" shape="1004.71,314.48 1002.43,311.18"/>
    </edge>
    <edge id=":605_22" function="internal">
        <lane id=":605_22_0" index="0" disallow="pedestrian" speed="10.40" length="12.91" shape="1011.38,321.53 1015.02,319.63 1019.14,319.02 1023.74,319.69"/>
    </edge>
    <edge id=":605_c0" function="crossing" crossingEdges="887 -887">
        <lane id=":605_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="1022.23,317.62 1020.55,323.80" outlineShape="1024.16,318.15 1022.48,324.32 1021.36,324.23 1020.17,324.52 1018.89,325.20 1018.39,325.59 1018.62,323.27 1020.30,317.10 1021.38,315.17 1021.38,315.44 1021.85,316.65 1022.77,317.55"/>
    </edge>
    <edge id=":605_c1" function="crossing" crossingEdges="899 -899">
        <lane id=":605_c1_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="1013.30,307.43 1021.87,311.76" outlineShape="1014.20,305.65 1022.77,309.97 1021.84,312.11 1021.42,313.78 1020.96,313.54 1012.39,309.22 1010.73,307.93 1011.67,308.07 1012.56,307.74 1013.40,306.93"/>
    </edge>
    <edge id=":605_c2" function="crossing" crossingEdges="-606 606">
        <lane id=":605_c2_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="1002.42,313.74 1009.94,307.77" outlineShape="1001.18,312.18 1008.70,306.21 1009.74,307.31 1010.73,307.93 1011.67,308.07 1012.56,307.74 1011.19,309.34 1003.67,315.31 1003.46,315.47 1002.77,314.33"/>
    </edge>
    <edge id=":605_c3" function="crossing" crossingEdges="883 -883">
        <lane id=":605_c3_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="1015.79,327.98 1005.62,320.20" outlineShape="1014.58,329.56 1004.41,321.79 1004.33,321.73 1004.41,321.79 1004.92,320.74 1005.01,319.47 1004.68,317.97 1004.02,316.46 1017.24,326.56 1016.09,327.72"/>
    </edge>
    <edge id=":605_w0" function="walkingarea">
        <lane id=":605_w0_0" index="0" allow="pedestrian" speed="2.78" length="5.73" width="4.00" shape="1014.58,329.56 1016.16,330.78 1021.96,326.25 1022.48,324.32 1021.36,324.23 1020.17,324.52 1018.89,325.20 1017.53,326.26 1016.09,327.72"/>
    </edge>
    <edge id=":605_w1" function="walkingarea">
        <lane id=":605_w1_0" index="0" allow="pedestrian" speed="2.78" length="5.08" width="4.00" shape="1024.16,318.15 1024.68,316.22 1024.55,310.88 1022.77,309.97 1021.84,312.11 1021.38,313.93 1021.38,315.44 1021.85,316.65 1022.77,317.55"/>
    </edge>
    <edge id=":605_w2" function="walkingarea">
        <lane id=":605_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.36" width="4.00" shape="1014.20,305.65 1012.41,304.75 1010.27,304.96 1008.70,306.21 1009.74,307.31 1010.73,307.93 1011.67,308.07 1012.56,307.74 1013.40,306.93"/>
    </edge>
    <edge id=":605_w3" function="walkingarea">
        <lane id=":605_w3_0" index="0" allow="pedestrian" speed="2.78" length="6.21" width="4.00" shape="1001.18,312.18 999.61,313.42 1002.82,320.58 1004.41,321.79 1004.92,320.74 1005.01,319.47 1004.68,317.97 1003.93,316.26 1002.77,314.33"/>
    </edge>
    <edge id=":620_w0" function="walkingarea">
        <lane id=":620_w0_0" index="0" allow="pedestrian" speed="2.78" length="11.60" width="2.00" shape="960.77,213.96 961.15,215.93 958.58,202.57 958.96,204.54"/>
    </edge>
    <edge id=":735_0" function="internal">
        <lane id=":735_0_0" index="0" disallow="pedestrian" speed="13.89" length="15.64" shape="711.14,620.18 707.58,617.64 704.76,616.44 701.65,616.04 697.21,615.94"/>
        <lane id=":735_0_1" index="1" disallow="pedestrian" speed="13.89" length="15.64" shape="711.14,620.18 707.48,616.99 704.85,614.71 701.90,613.30 697.29,612.74"/>
    </edge>
    <edge id=":735_2" function="internal">
        <lane id=":735_2_0" index="0" disallow="pedestrian" speed="13.89" length="9.97" shape="711.14,620.18 706.32,615.17 705.17,612.39"/>
    </edge>
    <edge id=":735_3" function="internal">
        <lane id=":735_3_0" index="0" disallow="pedestrian" speed="8.52" length="3.06" shape="713.13,617.67 711.13,615.34"/>
    </edge>
    <edge id=":735_13" function="internal">
        <lane id=":735_13_0" index="0" disallow="pedestrian" speed="13.89" length="13.88" shape="705.17,612.39 704.35,610.42 703.49,605.23 702.06,598.90"/>
    </edge>
    <edge id=":735_14" function="internal">
        <lane id=":735_14_0" index="0" disallow="pedestrian" speed="8.52" length="15.10" shape="711.13,615.34 710.33,614.40 709.74,610.75 711.37,606.74 715.22,602.36"/>
    </edge>
    <edge id=":735_4" function="internal">
        <lane id=":735_4_0" index="0" disallow="pedestrian" speed="7.14" length="7.71" shape="717.39,604.71 714.56,607.84 713.24,610.62 713.27,611.04"/>
    </edge>
    <edge id=":735_5" function="internal">
        <lane id=":735_5_0" index="0" disallow="pedestrian" speed="13.89" length="18.53" shape="717.39,604.71 712.67,608.86 708.64,611.37 703.96,612.55 701.29,612.63"/>
    </edge>
    <edge id=":735_6" function="internal">
        <lane id=":735_6_0" index="0" disallow="pedestrian" speed="8.48" length="17.32" shape="717.39,604.71 712.54,607.93 708.37,608.04 704.87,605.03 703.74,602.56"/>
    </edge>
    <edge id=":735_15" function="internal">
        <lane id=":735_15_0" index="0" disallow="pedestrian" speed="7.14" length="4.72" shape="713.27,611.04 713.42,613.06 715.11,615.16"/>
    </edge>
    <edge id=":735_16" function="internal">
        <lane id=":735_16_0" index="0" disallow="pedestrian" speed="13.89" length="4.01" shape="701.29,612.63 697.29,612.74"/>
    </edge>
    <edge id=":735_17" function="internal">
        <lane id=":735_17_0" index="0" disallow="pedestrian" speed="8.48" length="4.03" shape="703.74,602.56 702.06,598.90"/>
    </edge>
    <edge id=":735_7" function="internal">
        <lane id=":735_7_0" index="0" disallow="pedestrian" speed="6.19" length="6.51" shape="705.10,597.92 706.48,600.77 708.26,602.07 709.39,601.94"/>
    </edge>
    <edge id=":735_8" function="internal">
        <lane id=":735_8_0" index="0" disallow="pedestrian" speed="13.89" length="20.48" shape="705.10,597.92 706.86,603.74 708.32,607.78 710.68,611.19 715.11,615.16"/>
    </edge>
    <edge id=":735_9" function="internal">
        <lane id=":735_9_0" index="0" disallow="pedestrian" speed="8.62" length="16.84" shape="705.10,597.92 706.44,604.52 705.59,609.19 702.54,611.93 701.30,612.12"/>
    </edge>
    <edge id=":735_18" function="internal">
        <lane id=":735_18_0" index="0" disallow="pedestrian" speed="6.19" length="4.23" shape="709.39,601.94 710.45,601.81 713.05,600.01"/>
    </edge>
    <edge id=":735_19" function="internal">
        <lane id=":735_19_0" index="0" disallow="pedestrian" speed="8.62" length="4.06" shape="701.30,612.12 697.29,612.74"/>
    </edge>
    <edge id=":735_10" function="internal">
        <lane id=":735_10_0" index="0" disallow="pedestrian" speed="6.41" length="6.85" shape="697.44,606.34 700.38,605.94 702.13,604.57 702.52,602.95"/>
    </edge>
    <edge id=":735_11" function="internal">
        <lane id=":735_11_0" index="0" disallow="pedestrian" speed="13.89" length="15.03" shape="697.44,606.34 703.12,606.68 707.23,606.75 710.90,605.62 712.01,604.78"/>
    </edge>
    <edge id=":735_12" function="internal">
        <lane id=":735_12_0" index="0" disallow="pedestrian" speed="13.89" length="19.19" shape="697.36,609.54 703.04,609.71 706.99,610.27 710.57,611.88 715.11,615.16"/>
    </edge>
    <edge id=":735_20" function="internal">
        <lane id=":735_20_0" index="0" disallow="pedestrian" speed="6.41" length="4.13" shape="702.52,602.95 702.69,602.22 702.06,598.90"/>
    </edge>
    <edge id=":735_21" function="internal">
        <lane id=":735_21_0" index="0" disallow="pedestrian" speed="13.89" length="4.02" shape="712.01,604.78 715.22,602.36"/>
    </edge>
    <edge id=":735_c0" function="crossing" crossingEdges="864 -864">
        <lane id=":735_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="714.53,612.67 708.58,620.20" outlineShape="716.10,613.91 710.15,621.44 707.81,619.70 706.86,619.15 707.01,618.96 712.96,611.43 715.12,610.28 714.99,610.55 714.85,611.82 715.22,612.93"/>
    </edge>
    <edge id=":735_c1" function="crossing" crossingEdges="-736 736">
        <lane id=":735_c1_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="710.50,600.18 717.00,607.24" outlineShape="711.90,598.76 718.47,605.89 716.80,607.59 715.82,608.91 715.53,608.60 709.03,601.54 707.92,599.75 708.75,600.21 709.70,600.22 710.77,599.75"/>
    </edge>
    <edge id=":735_c2" function="crossing" crossingEdges="-862 862">
        <lane id=":735_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="701.15,601.29 707.24,599.33" outlineShape="700.44,599.42 706.62,597.42 707.21,598.82 707.92,599.75 708.75,600.21 709.70,600.22 707.85,601.23 701.76,603.20 700.54,603.59 700.65,603.47 700.98,602.42 700.94,601.06"/>
    </edge>
    <edge id=":735_c3" function="crossing" crossingEdges="874 -874">
        <lane id=":735_c3_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="699.17,617.59 699.48,604.79" outlineShape="697.17,617.54 697.48,604.75 698.90,604.63 699.96,604.20 700.65,603.47 700.91,602.65 701.48,604.84 701.17,617.64 700.11,617.60"/>
    </edge>
    <edge id=":735_w0" function="walkingarea">
        <lane id=":735_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.35" width="4.00" shape="697.17,617.54 697.12,619.54 708.91,623.01 710.15,621.44 707.81,619.70 705.93,618.60 704.21,617.98 702.36,617.69 700.11,617.60"/>
    </edge>
    <edge id=":735_w1" function="walkingarea">
        <lane id=":735_w1_0" index="0" allow="pedestrian" speed="2.78" length="5.14" width="4.00" shape="716.10,613.91 717.34,612.34 719.83,607.36 718.47,605.89 716.80,607.59 715.64,609.15 714.99,610.55 714.85,611.82 715.22,612.93"/>
    </edge>
    <edge id=":735_w2" function="walkingarea">
        <lane id=":735_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.36" width="4.00" shape="711.97,598.83 710.61,597.36 708.53,596.81 706.62,597.42 707.21,598.82 707.92,599.75 708.75,600.21 709.70,600.22 710.77,599.75"/>
    </edge>
    <edge id=":735_w3" function="walkingarea">
        <lane id=":735_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.73" width="4.00" shape="700.53,599.39 698.63,600.00 697.53,602.75 697.48,604.75 698.90,604.63 699.96,604.20 700.65,603.47 700.98,602.42 700.94,601.06"/>
    </edge>
    <edge id=":741_w0" function="walkingarea">
        <lane id=":741_w0_0" index="0" allow="pedestrian" speed="2.78" length="11.60" width="2.00" shape="1027.60,130.32 1029.40,131.21 1017.19,125.21 1018.99,126.09"/>
    </edge>
    <edge id=":752_0" function="internal">
        <lane id=":752_0_0" index="0" disallow="pedestrian" speed="6.34" length="5.33" shape="96.28,255.51 93.59,255.39 91.64,256.20 91.35,256.63"/>
    </edge>
    <edge id=":752_1" function="internal">
        <lane id=":752_1_0" index="0" disallow="pedestrian" speed="13.89" length="19.33" shape="96.28,255.51 90.41,254.20 86.49,252.52 83.31,249.68 79.63,244.91"/>
        <lane id=":752_1_1" index="1" disallow="pedestrian" speed="13.89" length="19.33" shape="96.88,252.37 91.71,251.21 88.26,249.73 85.46,247.24 82.22,243.04"/>
    </edge>
    <edge id=":752_7" function="internal">
        <lane id=":752_7_0" index="0" disallow="pedestrian" speed="6.34" length="4.29" shape="91.35,256.63 90.45,257.93 90.01,260.60"/>
    </edge>
    <edge id=":752_3" function="internal">
        <lane id=":752_3_0" index="0" disallow="pedestrian" speed="13.01" length="10.80" shape="84.82,241.16 87.66,244.16 90.40,245.27 93.66,245.56 94.10,245.61"/>
    </edge>
    <edge id=":752_4" function="internal">
        <lane id=":752_4_0" index="0" disallow="pedestrian" speed="13.89" length="20.74" shape="84.82,241.16 88.13,246.21 89.69,250.17 90.11,254.48 90.01,260.60"/>
    </edge>
    <edge id=":752_8" function="internal">
        <lane id=":752_8_0" index="0" disallow="pedestrian" speed="13.01" length="4.01" shape="94.10,245.61 98.08,246.08"/>
    </edge>
    <edge id=":752_5" function="internal">
        <lane id=":752_5_0" index="0" disallow="pedestrian" speed="13.89" length="17.76" shape="86.81,260.53 86.47,255.45 85.18,252.11 82.90,249.08 79.63,244.91"/>
    </edge>
    <edge id=":752_6" function="internal">
        <lane id=":752_6_0" index="0" disallow="pedestrian" speed="8.54" length="18.40" shape="86.81,260.53 87.58,254.84 89.61,251.06 92.91,249.19 97.48,249.22"/>
    </edge>
    <edge id=":752_c0" function="crossing" crossingEdges="-753 753">
        <lane id=":752_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="96.41,244.13 94.02,256.71" outlineShape="98.40,244.41 95.97,257.18 94.67,256.95 93.59,257.11 92.74,257.56 92.13,258.30 92.08,258.45 92.05,256.33 94.45,243.76 94.39,244.08 95.52,244.13"/>
    </edge>
    <edge id=":752_c1" function="crossing" crossingEdges="907 -907">
        <lane id=":752_c1_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="79.51,247.47 87.29,241.84" outlineShape="78.34,245.85 86.11,240.22 87.90,242.28 89.04,243.04 80.80,249.01 80.50,248.65"/>
    </edge>
    <edge id=":752_c2" function="crossing" crossingEdges="909 -909">
        <lane id=":752_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="91.65,258.63 85.25,258.50" outlineShape="91.61,260.63 85.21,260.50 85.08,257.06 84.96,256.49 85.29,256.50 91.69,256.63 93.75,257.09 93.59,257.11 92.74,257.56 92.13,258.30 91.75,259.32"/>
    </edge>
    <edge id=":752_w0" function="walkingarea">
        <lane id=":752_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.34" width="4.00" shape="91.61,260.63 93.60,260.67 95.61,259.05 95.98,257.08 94.67,256.95 93.59,257.11 92.74,257.56 92.13,258.30 91.75,259.32"/>
    </edge>
    <edge id=":752_w1" function="walkingarea">
        <lane id=":752_w1_0" index="0" allow="pedestrian" speed="2.78" length="8.01" width="4.00" shape="98.38,244.51 98.75,242.54 87.73,239.05 86.11,240.22 87.90,242.28 89.57,243.40 91.28,243.88 93.21,244.03 95.52,244.13"/>
    </edge>
    <edge id=":752_w2" function="walkingarea">
        <lane id=":752_w2_0" index="0" allow="pedestrian" speed="2.78" length="10.10" width="4.00" shape="78.34,245.85 76.72,247.03 83.21,260.46 85.21,260.50 85.08,257.06 84.55,254.56 83.61,252.60 82.26,250.77 80.50,248.65"/>
    </edge>
    <edge id=":863_0" function="internal">
        <lane id=":863_0_0" index="0" disallow="pedestrian" speed="13.89" length="15.10" shape="791.19,680.89 788.13,677.81 785.28,676.55 782.18,675.55 778.31,673.25"/>
        <lane id=":863_0_1" index="1" disallow="pedestrian" speed="13.89" length="15.10" shape="791.19,680.89 788.44,677.43 786.27,675.30 783.84,673.43 780.29,670.74"/>
    </edge>
    <edge id=":863_2" function="internal">
        <lane id=":863_2_0" index="0" disallow="pedestrian" speed="9.09" length="2.90" shape="791.19,680.89 790.00,678.25"/>
    </edge>
    <edge id=":863_7" function="internal">
        <lane id=":863_7_0" index="0" disallow="pedestrian" speed="9.09" length="11.48" shape="790.00,678.25 790.04,675.17 791.28,671.65 793.75,667.69"/>
    </edge>
    <edge id=":863_3" function="internal">
        <lane id=":863_3_0" index="0" disallow="pedestrian" speed="6.96" length="8.09" shape="796.32,669.59 795.29,671.46 794.95,673.34 795.30,675.21 796.34,677.08"/>
    </edge>
    <edge id=":863_4" function="internal">
        <lane id=":863_4_0" index="0" disallow="pedestrian" speed="8.94" length="18.45" shape="796.32,669.59 792.91,672.94 789.10,674.24 784.90,673.51 780.29,670.74"/>
    </edge>
    <edge id=":863_5" function="internal">
        <lane id=":863_5_0" index="0" disallow="pedestrian" speed="6.90" length="6.44" shape="782.28,668.22 784.52,669.40 786.75,669.39 788.22,668.59"/>
    </edge>
    <edge id=":863_6" function="internal">
        <lane id=":863_6_0" index="0" disallow="pedestrian" speed="13.89" length="15.83" shape="782.28,668.22 786.02,671.07 788.58,673.06 790.86,675.32 793.76,678.99"/>
    </edge>
    <edge id=":863_8" function="internal">
        <lane id=":863_8_0" index="0" disallow="pedestrian" speed="6.90" length="4.10" shape="788.22,668.59 788.96,668.19 791.17,665.80"/>
    </edge>
    <edge id=":863_c0" function="crossing" crossingEdges="924 -924">
        <lane id=":863_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="796.43,674.52 788.72,680.24" outlineShape="797.62,676.13 789.91,681.84 787.86,679.58 787.01,679.01 796.98,671.63 796.70,672.40 796.58,673.34 796.70,674.27 797.05,675.20"/>
    </edge>
    <edge id=":863_c1" function="crossing" crossingEdges="928 -928">
        <lane id=":863_c1_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="788.70,666.46 796.43,672.15" outlineShape="789.80,664.79 797.69,670.60 797.04,671.47 796.70,672.40 796.58,673.34 796.70,674.27 796.99,675.04 786.81,667.55 787.63,667.15 788.75,666.20"/>
    </edge>
    <edge id=":863_c2" function="crossing" crossingEdges="-864 864">
        <lane id=":863_c2_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="778.89,675.74 784.84,668.21" outlineShape="777.32,674.50 783.27,666.97 784.34,667.61 785.42,667.85 786.52,667.70 787.35,667.28 786.41,669.45 780.46,676.98 780.79,676.56 779.94,676.21"/>
    </edge>
    <edge id=":863_w0" function="walkingarea">
        <lane id=":863_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.13" width="4.00" shape="777.32,674.50 776.08,676.07 788.30,683.03 789.91,681.84 787.86,679.58 785.99,678.34 784.13,677.67 782.16,677.11 779.94,676.21"/>
    </edge>
    <edge id=":863_w1" function="walkingarea">
        <lane id=":863_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.19" width="4.00" shape="797.62,676.13 799.23,674.94 799.22,671.72 797.61,670.54 797.04,671.47 796.70,672.40 796.58,673.34 796.70,674.27 797.05,675.20"/>
    </edge>
    <edge id=":863_w2" function="walkingarea">
        <lane id=":863_w2_0" index="0" allow="pedestrian" speed="2.78" length="4.14" width="4.00" shape="789.88,664.85 788.27,663.66 784.51,665.40 783.27,666.97 784.34,667.61 785.42,667.85 786.52,667.70 787.63,667.15 788.75,666.20"/>
    </edge>
    <edge id=":873_w0" function="walkingarea">
        <lane id=":873_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.80" width="2.00" shape="613.16,602.67 613.21,600.67 612.79,617.47 612.84,615.47"/>
    </edge>
    <edge id=":882_0" function="internal">
        <lane id=":882_0_0" index="0" disallow="pedestrian" speed="6.25" length="5.85" shape="942.42,433.85 940.15,432.04 938.04,431.60 937.32,431.94"/>
    </edge>
    <edge id=":882_1" function="internal">
        <lane id=":882_1_0" index="0" disallow="pedestrian" speed="13.89" length="23.29" shape="942.42,433.85 937.80,429.00 934.34,425.92 930.38,423.55 924.28,420.85"/>
        <lane id=":882_1_1" index="1" disallow="pedestrian" speed="13.89" length="23.29" shape="944.75,431.65 939.85,426.51 936.18,423.26 931.98,420.76 925.51,417.90"/>
    </edge>
    <edge id=":882_3" function="internal">
        <lane id=":882_3_0" index="0" disallow="pedestrian" speed="10.32" length="5.81" shape="944.75,431.65 941.19,427.05"/>
    </edge>
    <edge id=":882_16" function="internal">
        <lane id=":882_16_0" index="0" disallow="pedestrian" speed="6.25" length="4.27" shape="937.32,431.94 936.09,432.53 934.31,434.83"/>
    </edge>
    <edge id=":882_17" function="internal">
        <lane id=":882_17_0" index="0" disallow="pedestrian" speed="10.32" length="15.50" shape="941.19,427.05 940.73,426.45 938.76,421.54 938.86,416.92 941.02,412.60"/>
    </edge>
    <edge id=":882_4" function="internal">
        <lane id=":882_4_0" index="0" disallow="pedestrian" speed="7.94" length="8.21" shape="946.11,416.49 945.16,418.67 945.39,421.19 946.81,424.05 946.88,424.14"/>
    </edge>
    <edge id=":882_5" function="internal">
        <lane id=":882_5_0" index="0" disallow="pedestrian" speed="13.89" length="22.05" shape="946.11,416.49 942.23,421.68 939.75,425.35 937.50,429.18 934.31,434.83"/>
        <lane id=":882_5_1" index="1" disallow="pedestrian" speed="13.89" length="22.05" shape="943.56,414.55 939.61,419.84 937.08,423.58 934.78,427.49 931.53,433.24"/>
    </edge>
    <edge id=":882_7" function="internal">
        <lane id=":882_7_0" index="0" disallow="pedestrian" speed="10.42" length="4.19" shape="943.56,414.55 940.52,417.43"/>
    </edge>
    <edge id=":882_18" function="internal">
        <lane id=":882_18_0" index="0" disallow="pedestrian" speed="7.94" length="4.01" shape="946.88,424.14 949.40,427.26"/>
    </edge>
    <edge id=":882_19" function="internal">
        <lane id=":882_19_0" index="0" disallow="pedestrian" speed="10.42" length="15.73" shape="940.52,417.43 940.07,417.85 935.90,419.51 931.05,419.52 925.51,417.90"/>
    </edge>
    <edge id=":882_8" function="internal">
        <lane id=":882_8_0" index="0" disallow="pedestrian" speed="8.68" length="9.58" shape="926.74,414.94 929.88,415.68 932.89,415.21 935.75,413.54"/>
    </edge>
    <edge id=":882_9" function="internal">
        <lane id=":882_9_0" index="0" disallow="pedestrian" speed="13.89" length="25.70" shape="926.74,414.94 932.93,417.17 938.21,419.03 943.42,421.92 949.40,427.26"/>
        <lane id=":882_9_1" index="1" disallow="pedestrian" speed="13.89" length="25.70" shape="926.74,414.94 932.61,417.56 937.16,420.24 941.58,423.90 947.07,429.45"/>
    </edge>
    <edge id=":882_11" function="internal">
        <lane id=":882_11_0" index="0" disallow="pedestrian" speed="9.47" length="5.00" shape="926.74,414.94 930.99,417.59"/>
    </edge>
    <edge id=":882_20" function="internal">
        <lane id=":882_20_0" index="0" disallow="pedestrian" speed="8.68" length="3.96" shape="935.75,413.54 938.48,410.66"/>
    </edge>
    <edge id=":882_21" function="internal">
        <lane id=":882_21_0" index="0" disallow="pedestrian" speed="9.47" length="17.19" shape="930.99,417.59 931.65,418.01 934.08,422.08 934.04,427.16 931.53,433.24"/>
    </edge>
    <edge id=":882_12" function="internal">
        <lane id=":882_12_0" index="0" disallow="pedestrian" speed="6.82" length="6.45" shape="925.97,430.08 927.33,426.92 927.51,424.33 927.32,423.96"/>
    </edge>
    <edge id=":882_13" function="internal">
        <lane id=":882_13_0" index="0" disallow="pedestrian" speed="13.89" length="22.92" shape="925.97,430.08 929.34,424.10 931.73,420.05 934.37,416.15 938.48,410.66"/>
        <lane id=":882_13_1" index="1" disallow="pedestrian" speed="13.89" length="22.92" shape="928.75,431.66 932.06,425.79 934.40,421.81 936.99,418.00 941.02,412.60"/>
    </edge>
    <edge id=":882_15" function="internal">
        <lane id=":882_15_0" index="0" disallow="pedestrian" speed="9.10" length="4.92" shape="928.75,431.66 931.76,427.77"/>
    </edge>
    <edge id=":882_22" function="internal">
        <lane id=":882_22_0" index="0" disallow="pedestrian" speed="6.82" length="4.49" shape="927.32,423.96 926.49,422.30 924.28,420.85"/>
    </edge>
    <edge id=":882_23" function="internal">
        <lane id=":882_23_0" index="0" disallow="pedestrian" speed="9.10" length="17.97" shape="931.76,427.77 932.77,426.46 937.16,424.36 941.93,425.36 947.07,429.45"/>
    </edge>
    <edge id=":882_c0" function="crossing" crossingEdges="942 -942">
        <lane id=":882_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="949.19,424.70 939.89,433.49" outlineShape="950.56,426.16 941.26,434.95 940.21,434.01 939.21,433.50 938.25,433.40 937.35,433.72 938.51,432.04 947.82,423.25 948.06,423.02 948.97,424.32"/>
    </edge>
    <edge id=":882_c1" function="crossing" crossingEdges="-883 883">
        <lane id=":882_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="935.99,411.28 946.16,419.05" outlineShape="937.21,409.69 947.38,417.46 947.46,417.52 947.38,417.46 946.84,418.52 946.73,419.74 947.05,421.11 947.80,422.63 948.07,423.02 934.35,412.54 935.67,411.45"/>
    </edge>
    <edge id=":882_c2" function="crossing" crossingEdges="-932 932">
        <lane id=":882_c2_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="925.51,423.10 929.20,414.24" outlineShape="923.67,422.33 927.36,413.47 929.10,413.97 930.80,414.02 931.53,413.85 931.05,415.00 927.36,423.87 925.83,425.69 925.86,424.89 925.52,423.83 924.79,422.98"/>
    </edge>
    <edge id=":882_c3" function="crossing" crossingEdges="936 -936">
        <lane id=":882_c3_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="936.69,433.88 925.56,427.55" outlineShape="935.70,435.62 924.58,429.29 925.39,427.62 925.82,426.15 925.84,425.41 926.55,425.81 937.68,432.14 939.22,433.51 938.25,433.40 937.35,433.72 936.50,434.46"/>
    </edge>
    <edge id=":882_w0" function="walkingarea">
        <lane id=":882_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.35" width="4.00" shape="935.70,435.62 937.44,436.60 939.80,436.32 941.26,434.95 940.21,434.01 939.21,433.50 938.25,433.40 937.35,433.72 936.50,434.46"/>
    </edge>
    <edge id=":882_w1" function="walkingarea">
        <lane id=":882_w1_0" index="0" allow="pedestrian" speed="2.78" length="5.64" width="4.00" shape="950.56,426.16 952.02,424.78 948.97,418.68 947.38,417.46 946.84,418.52 946.73,419.74 947.05,421.11 947.80,422.63 948.97,424.32"/>
    </edge>
    <edge id=":882_w2" function="walkingarea">
        <lane id=":882_w2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="937.21,409.69 935.62,408.47 928.13,411.62 927.36,413.47 929.10,413.97 930.80,414.02 932.46,413.62 934.08,412.77 935.67,411.45"/>
    </edge>
    <edge id=":882_w3" function="walkingarea">
        <lane id=":882_w3_0" index="0" allow="pedestrian" speed="2.78" length="4.22" width="4.00" shape="923.67,422.33 922.90,424.18 922.84,428.30 924.58,429.29 925.39,427.62 925.82,426.15 925.86,424.89 925.52,423.83 924.79,422.98"/>
    </edge>
    <edge id=":886_w0" function="walkingarea">
        <lane id=":886_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.40" width="2.00" shape="1116.88,349.95 1116.36,351.88 1119.08,341.84 1118.56,343.77"/>
    </edge>
    <edge id=":898_w0" function="walkingarea">
        <lane id=":898_w0_0" index="0" allow="pedestrian" speed="2.78" length="11.60" width="2.00" shape="1054.86,246.42 1056.64,247.32 1044.50,241.19 1046.29,242.10"/>
    </edge>
    <edge id=":906_0" function="internal">
        <lane id=":906_0_0" index="0" disallow="pedestrian" speed="13.89" length="21.04" shape="34.51,182.59 30.96,177.32 29.03,173.39 27.69,169.17 25.91,163.01"/>
        <lane id=":906_0_1" index="1" disallow="pedestrian" speed="13.89" length="21.04" shape="37.10,180.72 33.73,175.70 31.91,171.96 30.65,167.94 28.97,162.08"/>
    </edge>
    <edge id=":906_2" function="internal">
        <lane id=":906_2_0" index="0" disallow="pedestrian" speed="8.90" length="3.84" shape="37.10,180.72 35.53,177.22"/>
    </edge>
    <edge id=":906_7" function="internal">
        <lane id=":906_7_0" index="0" disallow="pedestrian" speed="8.90" length="13.37" shape="35.53,177.22 35.80,173.62 37.91,169.91 41.86,166.10"/>
    </edge>
    <edge id=":906_3" function="internal">
        <lane id=":906_3_0" index="0" disallow="pedestrian" speed="7.59" length="12.25" shape="43.85,168.61 40.83,171.43 39.14,174.08 38.76,176.55 39.70,178.84"/>
    </edge>
    <edge id=":906_4" function="internal">
        <lane id=":906_4_0" index="0" disallow="pedestrian" speed="8.47" length="20.65" shape="43.85,168.61 39.02,171.29 34.94,171.09 31.59,168.02 28.97,162.08"/>
    </edge>
    <edge id=":906_5" function="internal">
        <lane id=":906_5_0" index="0" disallow="pedestrian" speed="6.21" length="6.22" shape="32.04,161.15 33.32,163.92 35.05,165.25 36.03,165.20"/>
    </edge>
    <edge id=":906_6" function="internal">
        <lane id=":906_6_0" index="0" disallow="pedestrian" speed="13.89" length="19.45" shape="32.04,161.15 33.62,166.71 34.80,170.53 36.51,174.08 39.70,178.84"/>
    </edge>
    <edge id=":906_8" function="internal">
        <lane id=":906_8_0" index="0" disallow="pedestrian" speed="6.21" length="4.25" shape="36.03,165.20 37.24,165.14 39.87,163.59"/>
    </edge>
    <edge id=":906_c0" function="crossing" crossingEdges="-907 907">
        <lane id=":906_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="39.82,176.28 32.04,181.91" outlineShape="40.99,177.90 33.22,183.53 29.34,181.40 31.60,184.71 33.14,183.59 30.87,180.29 38.65,174.66 41.02,173.97 40.81,174.31 40.40,175.60 40.46,176.80"/>
    </edge>
    <edge id=":906_c1" function="crossing" crossingEdges="950 -950">
        <lane id=":906_c1_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="37.31,163.58 43.27,171.10" outlineShape="38.87,162.34 44.84,169.86 43.03,171.44 41.94,172.64 41.71,172.35 35.74,164.83 34.79,162.97 35.61,163.46 36.56,163.52 37.65,163.15"/>
    </edge>
    <edge id=":906_c2" function="crossing" crossingEdges="954 -954">
        <lane id=":906_c2_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="24.96,165.39 34.15,162.60" outlineShape="24.38,163.48 33.57,160.68 33.66,160.65 34.11,162.04 34.79,162.97 35.61,163.46 36.56,163.52 34.73,164.51 25.55,167.30"/>
    </edge>
    <edge id=":906_w0" function="walkingarea">
        <lane id=":906_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.16" width="4.00" shape="24.38,163.48 22.47,164.06 23.75,168.35 24.82,171.86 25.92,174.93 27.27,177.88 29.09,181.03 31.60,184.71 33.22,183.53 30.55,179.69 28.78,176.72 27.58,174.11 26.66,171.36 25.70,167.99"/>
    </edge>
    <edge id=":906_w1" function="walkingarea">
        <lane id=":906_w1_0" index="0" allow="pedestrian" speed="2.78" length="5.45" width="4.00" shape="40.99,177.90 42.61,176.73 46.08,171.43 44.84,169.86 43.03,171.44 41.68,172.92 40.81,174.31 40.40,175.60 40.46,176.80"/>
    </edge>
    <edge id=":906_w2" function="walkingarea">
        <lane id=":906_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.36" width="4.00" shape="38.87,162.34 37.63,160.77 35.48,160.10 33.57,160.68 34.11,162.04 34.79,162.97 35.61,163.46 36.56,163.52 37.65,163.15"/>
    </edge>
    <edge id=":908_w0" function="walkingarea">
        <lane id=":908_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.40" width="2.00" shape="83.27,354.72 81.27,354.68 91.67,354.90 89.67,354.86"/>
    </edge>
    <edge id=":92_w0" function="walkingarea">
        <lane id=":92_w0_0" index="0" allow="pedestrian" speed="2.78" length="11.60" width="2.00" shape="499.26,328.29 497.27,328.10 510.81,329.39 508.82,329.20"/>
    </edge>
    <edge id=":923_0" function="internal">
        <lane id=":923_0_0" index="0" disallow="pedestrian" speed="7.82" length="9.31" shape="867.01,774.74 864.49,774.95 862.40,776.58 860.72,779.63 860.54,780.25"/>
    </edge>
    <edge id=":923_1" function="internal">
        <lane id=":923_1_0" index="0" disallow="pedestrian" speed="13.89" length="24.00" shape="867.01,774.74 860.23,773.74 855.50,773.80 850.79,774.78 844.10,776.53"/>
        <lane id=":923_1_1" index="1" disallow="pedestrian" speed="13.89" length="24.00" shape="867.59,771.59 860.41,770.53 855.40,770.57 850.41,771.58 843.32,773.43"/>
    </edge>
    <edge id=":923_3" function="internal">
        <lane id=":923_3_0" index="0" disallow="pedestrian" speed="13.89" length="16.63" shape="867.59,771.59 861.67,770.33 857.70,768.73 854.45,765.97 853.18,764.38"/>
    </edge>
    <edge id=":923_13" function="internal">
        <lane id=":923_13_0" index="0" disallow="pedestrian" speed="7.82" length="4.01" shape="860.54,780.25 859.46,784.12"/>
    </edge>
    <edge id=":923_14" function="internal">
        <lane id=":923_14_0" index="0" disallow="pedestrian" speed="13.89" length="4.00" shape="853.18,764.38 850.69,761.25"/>
    </edge>
    <edge id=":923_4" function="internal">
        <lane id=":923_4_0" index="0" disallow="pedestrian" speed="13.89" length="17.27" shape="855.83,757.44 858.69,761.75 860.80,764.87 863.51,767.02 868.17,768.44"/>
    </edge>
    <edge id=":923_5" function="internal">
        <lane id=":923_5_0" index="0" disallow="pedestrian" speed="13.89" length="21.00" shape="853.26,759.34 855.79,764.01 857.15,769.59 857.32,776.08 856.86,779.51"/>
    </edge>
    <edge id=":923_6" function="internal">
        <lane id=":923_6_0" index="0" disallow="pedestrian" speed="8.62" length="17.58" shape="853.26,759.34 855.35,763.89 854.40,767.75 850.38,770.93 847.11,772.09"/>
    </edge>
    <edge id=":923_15" function="internal">
        <lane id=":923_15_0" index="0" disallow="pedestrian" speed="13.89" length="4.01" shape="856.86,779.51 856.32,783.48"/>
    </edge>
    <edge id=":923_16" function="internal">
        <lane id=":923_16_0" index="0" disallow="pedestrian" speed="8.62" length="4.02" shape="847.11,772.09 843.32,773.43"/>
    </edge>
    <edge id=":923_7" function="internal">
        <lane id=":923_7_0" index="0" disallow="pedestrian" speed="7.25" length="9.81" shape="842.54,770.33 847.75,768.58 850.85,766.48 851.06,765.95"/>
    </edge>
    <edge id=":923_8" function="internal">
        <lane id=":923_8_0" index="0" disallow="pedestrian" speed="13.89" length="25.94" shape="842.54,770.33 849.26,768.75 855.31,767.79 861.38,767.63 868.17,768.44"/>
    </edge>
    <edge id=":923_9" function="internal">
        <lane id=":923_9_0" index="0" disallow="pedestrian" speed="9.11" length="21.01" shape="842.54,770.33 849.90,769.52 854.65,771.44 856.79,776.10 856.58,779.45"/>
    </edge>
    <edge id=":923_17" function="internal">
        <lane id=":923_17_0" index="0" disallow="pedestrian" speed="7.25" length="5.07" shape="851.06,765.95 851.83,764.04 850.69,761.25"/>
    </edge>
    <edge id=":923_18" function="internal">
        <lane id=":923_18_0" index="0" disallow="pedestrian" speed="9.11" length="4.04" shape="856.58,779.45 856.32,783.48"/>
    </edge>
    <edge id=":923_10" function="internal">
        <lane id=":923_10_0" index="0" disallow="pedestrian" speed="6.19" length="6.58" shape="850.05,782.21 850.25,779.03 849.33,777.02 848.24,776.57"/>
    </edge>
    <edge id=":923_11" function="internal">
        <lane id=":923_11_0" index="0" disallow="pedestrian" speed="13.89" length="16.94" shape="850.05,782.21 851.39,774.47 851.94,768.40 851.78,765.41"/>
    </edge>
    <edge id=":923_12" function="internal">
        <lane id=":923_12_0" index="0" disallow="pedestrian" speed="10.20" length="19.33" shape="853.19,782.85 855.38,775.74 858.61,770.97 862.87,768.54 864.09,768.52"/>
    </edge>
    <edge id=":923_19" function="internal">
        <lane id=":923_19_0" index="0" disallow="pedestrian" speed="6.19" length="4.23" shape="848.24,776.57 847.28,776.19 844.10,776.53"/>
    </edge>
    <edge id=":923_20" function="internal">
        <lane id=":923_20_0" index="0" disallow="pedestrian" speed="13.89" length="4.35" shape="851.78,765.41 851.71,763.99 850.69,761.25"/>
    </edge>
    <edge id=":923_21" function="internal">
        <lane id=":923_21_0" index="0" disallow="pedestrian" speed="10.20" length="4.08" shape="864.09,768.52 868.17,768.44"/>
    </edge>
    <edge id=":923_c0" function="crossing" crossingEdges="966 -966">
        <lane id=":923_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="866.50,766.51 864.75,775.95" outlineShape="868.48,766.77 866.70,776.41 865.47,776.34 864.35,776.89 863.34,777.98 862.78,775.58 864.53,766.14 864.62,765.68 865.32,766.05"/>
    </edge>
    <edge id=":923_c1" function="crossing" crossingEdges="-924 924">
        <lane id=":923_c1_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="850.59,763.81 858.31,758.10" outlineShape="849.40,762.20 857.12,756.49 859.02,759.31 859.33,759.82 859.50,759.70 851.78,765.42 849.10,765.81 849.92,764.71 850.03,763.50"/>
    </edge>
    <edge id=":923_c2" function="crossing" crossingEdges="986 -986">
        <lane id=":923_c2_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="846.43,777.60 844.09,768.29" outlineShape="844.52,778.18 842.13,768.68 845.19,767.88 845.97,767.55 846.03,767.80 848.37,777.11 848.49,779.22 848.00,778.41 847.16,777.95 845.99,777.84"/>
    </edge>
    <edge id=":923_c3" function="crossing" crossingEdges="968 -968">
        <lane id=":923_c3_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="861.42,782.47 848.88,779.94" outlineShape="861.03,784.43 848.48,781.90 848.66,780.38 848.49,779.22 848.00,778.41 847.16,777.95 849.27,777.98 861.82,780.51 862.11,780.57 861.68,781.75"/>
    </edge>
    <edge id=":923_w0" function="walkingarea">
        <lane id=":923_w0_0" index="0" allow="pedestrian" speed="2.78" length="6.13" width="4.00" shape="861.03,784.43 862.99,784.83 866.35,778.28 866.72,776.31 865.47,776.34 864.35,776.89 863.34,777.98 862.45,779.60 861.68,781.75"/>
    </edge>
    <edge id=":923_w1" function="walkingarea">
        <lane id=":923_w1_0" index="0" allow="pedestrian" speed="2.78" length="9.58" width="4.00" shape="868.46,766.87 868.83,764.90 858.73,755.30 857.12,756.49 859.02,759.31 860.41,761.62 861.67,763.47 863.18,764.93 865.32,766.05"/>
    </edge>
    <edge id=":923_w2" function="walkingarea">
        <lane id=":923_w2_0" index="0" allow="pedestrian" speed="2.78" length="6.23" width="4.00" shape="849.40,762.20 847.80,763.39 841.67,766.84 842.15,768.78 845.19,767.88 847.50,766.90 849.08,765.85 849.92,764.71 850.03,763.50"/>
    </edge>
    <edge id=":923_w3" function="walkingarea">
        <lane id=":923_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.36" width="4.00" shape="844.49,778.09 844.98,780.03 846.52,781.50 848.48,781.90 848.66,780.38 848.49,779.22 848.00,778.41 847.16,777.95 845.99,777.84"/>
    </edge>
    <edge id=":927_0" function="internal">
        <lane id=":927_0_0" index="0" disallow="pedestrian" speed="8.02" length="10.22" shape="857.19,609.13 852.74,605.45 849.04,603.52 848.77,603.50"/>
    </edge>
    <edge id=":927_1" function="internal">
        <lane id=":927_1_0" index="0" disallow="pedestrian" speed="13.89" length="25.40" shape="857.19,609.13 851.84,603.39 848.58,598.62 845.89,594.00 842.26,588.70"/>
    </edge>
    <edge id=":927_2" function="internal">
        <lane id=":927_2_0" index="0" disallow="pedestrian" speed="9.11" length="5.01" shape="859.39,606.80 856.24,602.91"/>
    </edge>
    <edge id=":927_13" function="internal">
        <lane id=":927_13_0" index="0" disallow="pedestrian" speed="8.02" length="5.35" shape="848.77,603.50 846.11,603.34 843.93,604.91"/>
    </edge>
    <edge id=":927_14" function="internal">
        <lane id=":927_14_0" index="0" disallow="pedestrian" speed="9.11" length="20.21" shape="856.24,602.91 854.70,600.99 853.76,595.94 856.58,591.63 863.16,588.09"/>
    </edge>
    <edge id=":927_3" function="internal">
        <lane id=":927_3_0" index="0" disallow="pedestrian" speed="6.19" length="6.64" shape="865.40,594.08 862.57,595.61 861.35,597.46 861.57,598.65"/>
    </edge>
    <edge id=":927_4" function="internal">
        <lane id=":927_4_0" index="0" disallow="pedestrian" speed="13.89" length="24.59" shape="865.40,594.08 858.13,596.42 852.67,598.06 848.20,600.41 843.93,604.91"/>
    </edge>
    <edge id=":927_5" function="internal">
        <lane id=":927_5_0" index="0" disallow="pedestrian" speed="11.59" length="10.09" shape="864.28,591.09 857.05,593.13 854.47,593.25"/>
    </edge>
    <edge id=":927_15" function="internal">
        <lane id=":927_15_0" index="0" disallow="pedestrian" speed="6.19" length="4.22" shape="861.57,598.65 861.76,599.64 863.78,602.15"/>
    </edge>
    <edge id=":927_16" function="internal">
        <lane id=":927_16_0" index="0" disallow="pedestrian" speed="11.59" length="13.63" shape="854.47,593.25 850.97,593.41 846.04,591.94 842.26,588.70"/>
    </edge>
    <edge id=":927_6" function="internal">
        <lane id=":927_6_0" index="0" disallow="pedestrian" speed="10.00" length="13.44" shape="847.30,584.76 850.39,587.66 854.06,589.18 858.32,589.32 859.26,589.08"/>
    </edge>
    <edge id=":927_7" function="internal">
        <lane id=":927_7_0" index="0" disallow="pedestrian" speed="13.89" length="24.24" shape="847.30,584.76 851.76,590.31 855.03,593.91 858.56,597.29 863.78,602.15"/>
        <lane id=":927_7_1" index="1" disallow="pedestrian" speed="13.89" length="24.24" shape="844.78,586.73 849.33,592.39 852.67,596.07 856.26,599.52 861.58,604.48"/>
    </edge>
    <edge id=":927_9" function="internal">
        <lane id=":927_9_0" index="0" disallow="pedestrian" speed="10.44" length="5.29" shape="844.78,586.73 847.14,590.97 847.21,591.40"/>
    </edge>
    <edge id=":927_17" function="internal">
        <lane id=":927_17_0" index="0" disallow="pedestrian" speed="10.00" length="4.02" shape="859.26,589.08 863.16,588.09"/>
    </edge>
    <edge id=":927_18" function="internal">
        <lane id=":927_18_0" index="0" disallow="pedestrian" speed="10.44" length="14.41" shape="847.21,591.40 847.79,595.41 846.72,600.05 843.93,604.91"/>
    </edge>
    <edge id=":927_10" function="internal">
        <lane id=":927_10_0" index="0" disallow="pedestrian" speed="8.77" length="8.89" shape="838.78,601.11 841.39,597.08 842.84,593.67 842.88,593.29"/>
    </edge>
    <edge id=":927_11" function="internal">
        <lane id=":927_11_0" index="0" disallow="pedestrian" speed="13.89" length="28.36" shape="838.78,601.11 844.72,594.88 850.53,591.74 856.55,590.04 863.16,588.09"/>
    </edge>
    <edge id=":927_12" function="internal">
        <lane id=":927_12_0" index="0" disallow="pedestrian" speed="9.76" length="5.94" shape="841.35,603.01 845.49,599.20 845.80,599.14"/>
    </edge>
    <edge id=":927_19" function="internal">
        <lane id=":927_19_0" index="0" disallow="pedestrian" speed="8.77" length="4.77" shape="842.88,593.29 843.13,590.88 842.26,588.70"/>
    </edge>
    <edge id=":927_20" function="internal">
        <lane id=":927_20_0" index="0" disallow="pedestrian" speed="9.76" length="17.69" shape="845.80,599.14 850.23,598.18 855.60,599.94 861.58,604.48"/>
    </edge>
    <edge id=":927_c0" function="crossing" crossingEdges="1027 -1027">
        <lane id=":927_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="863.42,599.61 854.64,608.92" outlineShape="864.87,600.98 856.09,610.30 853.47,607.99 853.06,607.68 853.18,607.55 861.96,598.24 863.67,596.99 863.25,597.85 863.31,598.80 863.85,599.84"/>
    </edge>
    <edge id=":927_c1" function="crossing" crossingEdges="999 -999">
        <lane id=":927_c1_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="860.72,587.29 864.09,596.28" outlineShape="862.59,586.59 865.96,595.58 864.58,596.24 863.67,596.99 863.25,597.85 863.31,598.80 862.22,596.99 858.85,588.00 858.70,587.59 859.66,587.47"/>
    </edge>
    <edge id=":927_c2" function="crossing" crossingEdges="987 -987">
        <lane id=":927_c2_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="842.23,591.26 849.79,585.35" outlineShape="840.99,589.69 848.56,583.78 850.30,585.59 851.64,586.45 840.62,595.06 841.20,593.69 841.57,592.08 841.50,590.75"/>
    </edge>
    <edge id=":927_c3" function="crossing" crossingEdges="-928 928">
        <lane id=":927_c3_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="846.40,604.24 838.67,598.55" outlineShape="845.30,605.91 837.41,600.11 839.16,597.73 839.69,596.82 839.86,596.94 847.59,602.63 848.85,605.16 847.55,604.82 846.22,605.03"/>
    </edge>
    <edge id=":927_w0" function="walkingarea">
        <lane id=":927_w0_0" index="0" allow="pedestrian" speed="2.78" length="7.44" width="4.00" shape="845.22,605.85 846.83,607.04 854.72,611.75 856.09,610.30 853.47,607.99 851.17,606.30 849.20,605.25 847.55,604.82 846.22,605.03"/>
    </edge>
    <edge id=":927_w1" function="walkingarea">
        <lane id=":927_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.36" width="4.00" shape="864.87,600.98 866.25,599.53 866.66,597.46 865.96,595.58 864.58,596.24 863.67,596.99 863.25,597.85 863.31,598.80 863.85,599.84"/>
    </edge>
    <edge id=":927_w2" function="walkingarea">
        <lane id=":927_w2_0" index="0" allow="pedestrian" speed="2.78" length="8.88" width="4.00" shape="862.59,586.59 861.89,584.72 850.14,582.55 848.56,583.78 850.30,585.59 852.29,586.87 854.51,587.60 856.97,587.80 859.66,587.47"/>
    </edge>
    <edge id=":927_w3" function="walkingarea">
        <lane id=":927_w3_0" index="0" allow="pedestrian" speed="2.78" length="6.81" width="4.00" shape="840.99,589.69 839.42,590.92 835.88,598.98 837.49,600.16 839.16,597.73 840.40,595.58 841.20,593.69 841.57,592.08 841.50,590.75"/>
    </edge>
    <edge id=":935_w0" function="walkingarea">
        <lane id=":935_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.80" width="2.00" shape="896.28,479.09 894.54,478.10 909.14,486.40 907.40,485.41"/>
    </edge>
    <edge id=":941_0" function="internal">
        <lane id=":941_0_0" index="0" disallow="pedestrian" speed="13.52" length="11.60" shape="1000.14,484.39 995.62,484.37 992.53,485.13 989.74,486.86 989.27,487.24"/>
        <lane id=":941_0_1" index="1" disallow="pedestrian" speed="13.89" length="14.01" shape="1000.34,481.20 995.11,481.15 991.52,481.99 988.29,483.95 987.26,484.77"/>
    </edge>
    <edge id=":941_2" function="internal">
        <lane id=":941_2_0" index="0" disallow="pedestrian" speed="13.89" length="21.09" shape="1000.34,481.20 993.88,480.92 989.27,480.36 985.27,478.50 980.64,474.32"/>
        <lane id=":941_2_1" index="1" disallow="pedestrian" speed="13.89" length="21.09" shape="1000.34,481.20 994.45,480.52 990.51,479.10 987.14,476.46 982.96,472.12"/>
    </edge>
    <edge id=":941_8" function="internal">
        <lane id=":941_8_0" index="0" disallow="pedestrian" speed="13.52" length="4.00" shape="989.27,487.24 986.15,489.75"/>
        <lane id=":941_8_1" index="1" disallow="pedestrian" speed="13.89" length="4.00" shape="987.26,484.77 984.14,487.27"/>
    </edge>
    <edge id=":941_4" function="internal">
        <lane id=":941_4_0" index="0" disallow="pedestrian" speed="13.89" length="17.30" shape="987.62,467.72 990.87,471.79 993.11,474.92 995.84,477.03 1000.54,478.00"/>
    </edge>
    <edge id=":941_5" function="internal">
        <lane id=":941_5_0" index="0" disallow="pedestrian" speed="9.20" length="16.14" shape="985.29,469.92 988.51,474.49 989.39,478.91 987.93,483.16 986.88,484.30"/>
    </edge>
    <edge id=":941_9" function="internal">
        <lane id=":941_9_0" index="0" disallow="pedestrian" speed="9.20" length="4.04" shape="986.88,484.30 984.14,487.27"/>
    </edge>
    <edge id=":941_6" function="internal">
        <lane id=":941_6_0" index="0" disallow="pedestrian" speed="6.43" length="5.00" shape="980.11,482.30 981.85,480.41 982.52,478.45 982.45,478.10"/>
    </edge>
    <edge id=":941_7" function="internal">
        <lane id=":941_7_0" index="0" disallow="pedestrian" speed="13.89" length="20.43" shape="982.12,484.78 986.84,481.03 990.52,478.85 994.60,477.94 1000.54,478.00"/>
    </edge>
    <edge id=":941_10" function="internal">
        <lane id=":941_10_0" index="0" disallow="pedestrian" speed="6.43" length="4.29" shape="982.45,478.10 982.12,476.42 980.64,474.32"/>
    </edge>
    <edge id=":941_c0" function="crossing" crossingEdges="1236 -1236">
        <lane id=":941_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="998.64,476.28 998.05,485.86" outlineShape="1000.64,476.40 1000.05,485.99 1000.04,486.09 1000.05,485.99 997.07,485.91 996.04,486.01 996.68,475.54 997.46,475.90"/>
    </edge>
    <edge id=":941_c1" function="crossing" crossingEdges="-942 942">
        <lane id=":941_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="980.85,476.87 990.15,468.08" outlineShape="979.47,475.41 988.78,466.63 990.96,469.26 991.29,469.75 991.53,469.53 982.22,478.32 980.44,479.49 980.58,479.26 980.81,478.34 980.70,477.38 980.26,476.41"/>
    </edge>
    <edge id=":941_c2" function="crossing" crossingEdges="1250 -1250">
        <lane id=":941_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="988.71,489.74 980.65,479.79" outlineShape="987.16,491.00 979.10,481.05 980.01,480.17 980.58,479.26 980.81,478.34 980.70,477.38 980.59,477.14 982.21,478.53 990.27,488.48 989.50,489.08"/>
    </edge>
    <edge id=":941_w0" function="walkingarea">
        <lane id=":941_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.52" width="4.00" shape="987.16,491.00 988.42,492.55 999.92,487.98 1000.05,485.99 997.07,485.91 994.83,486.13 993.03,486.70 991.35,487.67 989.50,489.08"/>
    </edge>
    <edge id=":941_w1" function="walkingarea">
        <lane id=":941_w1_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="1000.64,476.40 1000.76,474.41 990.23,465.25 988.78,466.63 990.96,469.26 992.49,471.54 993.81,473.43 995.33,474.90 997.46,475.90"/>
    </edge>
    <edge id=":941_w2" function="walkingarea">
        <lane id=":941_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.32" width="4.00" shape="979.47,475.41 978.02,476.79 977.84,479.50 979.10,481.05 980.01,480.17 980.58,479.26 980.81,478.34 980.70,477.38 980.26,476.41"/>
    </edge>
    <edge id=":949_w0" function="walkingarea">
        <lane id=":949_w0_0" index="0" allow="pedestrian" speed="2.78" length="11.60" width="2.00" shape="119.26,110.80 120.50,112.36 112.05,101.71 113.29,103.28"/>
    </edge>
    <edge id=":953_w0" function="walkingarea">
        <lane id=":953_w0_0" index="0" allow="pedestrian" speed="2.78" length="11.60" width="2.00" shape="3.06,60.34 4.98,59.76 -8.04,63.71 -6.12,63.13"/>
    </edge>
    <edge id=":965_w0" function="walkingarea">
        <lane id=":965_w0_0" index="0" allow="pedestrian" speed="2.78" length="11.60" width="2.00" shape="991.81,799.46 991.44,801.43 993.92,788.06 993.55,790.02"/>
    </edge>
    <edge id=":967_w0" function="walkingarea">
        <lane id=":967_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.80" width="2.00" shape="827.53,885.54 825.57,885.15 842.03,888.47 840.07,888.08"/>
    </edge>
    <edge id=":985_w0" function="walkingarea">
        <lane id=":985_w0_0" index="0" allow="pedestrian" speed="2.78" length="11.60" width="2.00" shape="780.59,784.23 780.10,782.29 783.41,795.48 782.93,793.54"/>
    </edge>
    <edge id=":998_w0" function="walkingarea">
        <lane id=":998_w0_0" index="0" allow="pedestrian" speed="2.78" length="11.60" width="2.00" shape="919.11,575.67 919.81,577.55 915.04,564.81 915.74,566.68"/>
    </edge>

    <edge id="-1027" from="1026" to="927" priority="-1">
        <lane id="-1027_0" index="0" allow="pedestrian" speed="13.89" length="112.72" width="2.00" shape="937.41,688.35 855.41,611.02"/>
        <lane id="-1027_1" index="1" disallow="pedestrian" speed="13.89" length="112.72" shape="939.20,686.46 857.19,609.13"/>
        <lane id="-1027_2" index="2" disallow="pedestrian" speed="13.89" length="112.72" shape="941.39,684.13 859.39,606.80"/>
    </edge>
    <edge id="-103" from="102" to="2" priority="-1">
        <lane id="-103_0" index="0" allow="pedestrian" speed="13.89" length="81.19" width="2.00" shape="601.07,404.94 560.19,334.79"/>
        <lane id="-103_1" index="1" disallow="pedestrian" speed="13.89" length="81.19" shape="603.32,403.63 562.44,333.48"/>
    </edge>
    <edge id="-112" from="111" to="4" priority="-1">
        <lane id="-112_0" index="0" allow="pedestrian" speed="13.89" length="114.92" width="2.00" shape="704.54,141.98 589.68,138.42"/>
        <lane id="-112_1" index="1" disallow="pedestrian" speed="13.89" length="114.92" shape="704.62,139.38 589.76,135.82"/>
    </edge>
    <edge id="-114" from="113" to="4" priority="-1">
        <lane id="-114_0" index="0" allow="pedestrian" speed="13.89" length="123.75" width="2.00" shape="572.94,-0.71 584.81,122.47"/>
        <lane id="-114_1" index="1" disallow="pedestrian" speed="13.89" length="123.75" shape="570.35,-0.46 582.23,122.72"/>
        <lane id="-114_2" index="2" disallow="pedestrian" speed="13.89" length="123.75" shape="567.16,-0.15 579.04,123.03"/>
    </edge>
    <edge id="-115" from="102" to="22" priority="-1">
        <lane id="-115_0" index="0" allow="pedestrian" speed="13.89" length="99.39" width="2.00" shape="610.00,400.79 668.14,320.18"/>
        <lane id="-115_1" index="1" disallow="pedestrian" speed="13.89" length="99.39" shape="612.11,402.31 670.25,321.70"/>
    </edge>
    <edge id="-117" from="116" to="22" priority="-1">
        <lane id="-117_0" index="0" allow="pedestrian" speed="13.89" length="68.87" width="2.00" shape="748.11,324.70 679.28,322.25"/>
        <lane id="-117_1" index="1" disallow="pedestrian" speed="13.89" length="68.87" shape="748.20,322.10 679.38,319.65"/>
        <lane id="-117_2" index="2" disallow="pedestrian" speed="13.89" length="68.87" shape="748.32,318.91 679.49,316.45"/>
    </edge>
    <edge id="-120" from="119" to="53" priority="-1">
        <lane id="-120_0" index="0" allow="pedestrian" speed="13.89" length="94.21" width="2.00" shape="276.48,239.57 370.53,245.09"/>
        <lane id="-120_1" index="1" disallow="pedestrian" speed="13.89" length="94.21" shape="276.33,242.17 370.38,247.68"/>
        <lane id="-120_2" index="2" disallow="pedestrian" speed="13.89" length="94.21" shape="276.14,245.36 370.19,250.88"/>
    </edge>
    <edge id="-1236" from="1235" to="941" priority="-1">
        <lane id="-1236_0" index="0" allow="pedestrian" speed="13.89" length="79.49" width="2.00" shape="1079.32,491.89 999.98,486.98"/>
        <lane id="-1236_1" index="1" disallow="pedestrian" speed="13.89" length="79.49" shape="1079.48,489.29 1000.14,484.39"/>
        <lane id="-1236_2" index="2" disallow="pedestrian" speed="13.89" length="79.49" shape="1079.68,486.10 1000.34,481.20"/>
    </edge>
    <edge id="-124" from="123" to="53" priority="-1">
        <lane id="-124_0" index="0" allow="pedestrian" speed="13.89" length="81.80" width="2.00" shape="373.03,341.31 372.55,259.51"/>
        <lane id="-124_1" index="1" disallow="pedestrian" speed="13.89" length="81.80" shape="375.63,341.30 375.15,259.50"/>
    </edge>
    <edge id="-1250" from="1249" to="941" priority="-1">
        <lane id="-1250_0" index="0" allow="pedestrian" speed="13.89" length="78.81" width="2.00" shape="917.26,529.91 978.47,480.28"/>
        <lane id="-1250_1" index="1" disallow="pedestrian" speed="13.89" length="78.81" shape="918.90,531.93 980.11,482.30"/>
        <lane id="-1250_2" index="2" disallow="pedestrian" speed="13.89" length="78.81" shape="920.91,534.42 982.12,484.78"/>
    </edge>
    <edge id="-1263" from="1262" to="293" priority="-1">
        <lane id="-1263_0" index="0" allow="pedestrian" speed="13.89" length="92.87" width="2.00" shape="155.53,366.68 181.50,277.51"/>
        <lane id="-1263_1" index="1" disallow="pedestrian" speed="13.89" length="92.87" shape="158.02,367.40 184.00,278.24"/>
    </edge>
    <edge id="-138" from="137" to="2" priority="-1">
        <lane id="-138_0" index="0" allow="pedestrian" speed="13.89" length="114.05" width="2.00" shape="476.99,416.89 549.81,329.10"/>
        <lane id="-138_1" index="1" disallow="pedestrian" speed="13.89" length="114.05" shape="478.99,418.55 551.81,330.76"/>
    </edge>
    <edge id="-23" from="22" to="1" priority="-1">
        <lane id="-23_0" index="0" allow="pedestrian" speed="13.89" length="89.28" width="2.00" shape="665.83,314.79 597.87,256.90"/>
        <lane id="-23_1" index="1" disallow="pedestrian" speed="13.89" length="89.28" shape="667.52,312.81 599.56,254.92"/>
        <lane id="-23_2" index="2" disallow="pedestrian" speed="13.89" length="89.28" shape="669.60,310.38 601.63,252.49"/>
    </edge>
    <edge id="-243" from="242" to="116" priority="-1">
        <lane id="-243_0" index="0" allow="pedestrian" speed="13.89" length="51.60" width="2.00" shape="802.65,364.81 766.54,327.95"/>
        <lane id="-243_1" index="1" disallow="pedestrian" speed="13.89" length="51.60" shape="804.51,362.99 768.39,326.13"/>
    </edge>
    <edge id="-249" from="248" to="116" priority="-1">
        <lane id="-249_0" index="0" allow="pedestrian" speed="13.89" length="88.65" width="2.00" shape="835.72,247.29 776.51,313.26"/>
        <lane id="-249_1" index="1" disallow="pedestrian" speed="13.89" length="88.65" shape="833.78,245.55 774.57,311.53"/>
        <lane id="-249_2" index="2" disallow="pedestrian" speed="13.89" length="88.65" shape="831.40,243.42 772.19,309.39"/>
    </edge>
    <edge id="-279" from="278" to="116" priority="-1">
        <lane id="-279_0" index="0" allow="pedestrian" speed="13.89" length="94.97" width="2.00" shape="731.71,212.55 761.83,302.62"/>
        <lane id="-279_1" index="1" disallow="pedestrian" speed="13.89" length="94.97" shape="729.25,213.38 759.36,303.44"/>
    </edge>
    <edge id="-282" from="281" to="119" priority="-1">
        <lane id="-282_0" index="0" allow="pedestrian" speed="13.89" length="61.53" width="2.00" shape="269.40,175.06 273.41,236.46"/>
        <lane id="-282_1" index="1" disallow="pedestrian" speed="13.89" length="61.53" shape="266.81,175.23 270.81,236.63"/>
        <lane id="-282_2" index="2" disallow="pedestrian" speed="13.89" length="61.53" shape="263.62,175.44 267.62,236.83"/>
    </edge>
    <edge id="-294" from="293" to="119" priority="-1">
        <lane id="-294_0" index="0" allow="pedestrian" speed="13.89" length="63.76" width="2.00" shape="193.03,259.27 254.44,242.13"/>
        <lane id="-294_1" index="1" disallow="pedestrian" speed="13.89" length="63.76" shape="193.73,261.77 255.14,244.64"/>
        <lane id="-294_2" index="2" disallow="pedestrian" speed="13.89" length="63.76" shape="194.59,264.86 256.00,247.72"/>
    </edge>
    <edge id="-298" from="297" to="119" priority="-1">
        <lane id="-298_0" index="0" allow="pedestrian" speed="13.89" length="86.49" width="2.00" shape="283.37,342.34 262.08,258.50"/>
        <lane id="-298_1" index="1" disallow="pedestrian" speed="13.89" length="86.49" shape="285.89,341.70 264.60,257.86"/>
        <lane id="-298_2" index="2" disallow="pedestrian" speed="13.89" length="86.49" shape="288.99,340.91 267.70,257.08"/>
    </edge>
    <edge id="-299" from="137" to="123" priority="-1">
        <lane id="-299_0" index="0" allow="pedestrian" speed="13.89" length="105.91" width="2.00" shape="464.15,428.06 381.62,361.69"/>
        <lane id="-299_1" index="1" disallow="pedestrian" speed="13.89" length="105.91" shape="465.78,426.04 383.25,359.67"/>
        <lane id="-299_2" index="2" disallow="pedestrian" speed="13.89" length="105.91" shape="467.78,423.54 385.25,357.17"/>
    </edge>
    <edge id="-3" from="2" to="1" priority="-1">
        <lane id="-3_0" index="0" allow="pedestrian" speed="13.89" length="72.11" width="2.00" shape="556.23,320.34 583.27,253.50"/>
        <lane id="-3_1" index="1" disallow="pedestrian" speed="13.89" length="72.11" shape="558.64,321.32 585.68,254.47"/>
    </edge>
    <edge id="-300" from="297" to="123" priority="-1">
        <lane id="-300_0" index="0" allow="pedestrian" speed="13.89" length="62.82" width="2.00" shape="298.21,341.77 360.99,343.94"/>
        <lane id="-300_1" index="1" disallow="pedestrian" speed="13.89" length="62.82" shape="298.12,344.37 360.90,346.53"/>
    </edge>
    <edge id="-310" from="309" to="123" priority="-1">
        <lane id="-310_0" index="0" allow="pedestrian" speed="13.89" length="96.03" width="2.00" shape="312.08,440.64 362.36,358.82"/>
        <lane id="-310_1" index="1" disallow="pedestrian" speed="13.89" length="96.03" shape="314.29,442.00 364.58,360.19"/>
        <lane id="-310_2" index="2" disallow="pedestrian" speed="13.89" length="96.03" shape="317.02,443.67 367.30,361.86"/>
    </edge>
    <edge id="-41" from="40" to="1" priority="-1">
        <lane id="-41_0" index="0" allow="pedestrian" speed="13.89" length="57.18" width="2.00" shape="525.55,219.24 580.59,234.76"/>
        <lane id="-41_1" index="1" disallow="pedestrian" speed="13.89" length="57.18" shape="524.85,221.74 579.88,237.26"/>
    </edge>
    <edge id="-415" from="278" to="111" priority="-1">
        <lane id="-415_0" index="0" allow="pedestrian" speed="13.89" length="56.41" width="2.00" shape="716.85,199.92 707.25,144.33"/>
        <lane id="-415_1" index="1" disallow="pedestrian" speed="13.89" length="56.41" shape="719.41,199.48 709.82,143.89"/>
        <lane id="-415_2" index="2" disallow="pedestrian" speed="13.89" length="56.41" shape="722.56,198.93 712.97,143.35"/>
    </edge>
    <edge id="-423" from="422" to="111" priority="-1">
        <lane id="-423_0" index="0" allow="pedestrian" speed="13.89" length="70.80" width="2.00" shape="775.79,95.07 719.90,138.54"/>
        <lane id="-423_1" index="1" disallow="pedestrian" speed="13.89" length="70.80" shape="774.20,93.01 718.31,136.49"/>
    </edge>
    <edge id="-442" from="441" to="248" priority="-1">
        <lane id="-442_0" index="0" allow="pedestrian" speed="13.89" length="58.98" width="2.00" shape="867.36,299.81 839.62,247.76"/>
        <lane id="-442_1" index="1" disallow="pedestrian" speed="13.89" length="58.98" shape="869.65,298.59 841.92,246.54"/>
    </edge>
    <edge id="-455" from="441" to="242" priority="-1">
        <lane id="-455_0" index="0" allow="pedestrian" speed="13.89" length="73.47" width="2.00" shape="875.71,314.28 822.94,365.41"/>
        <lane id="-455_1" index="1" disallow="pedestrian" speed="13.89" length="73.47" shape="873.90,312.42 821.13,363.54"/>
    </edge>
    <edge id="-458" from="457" to="441" priority="-1">
        <lane id="-458_0" index="0" allow="pedestrian" speed="13.89" length="81.08" width="2.00" shape="957.28,262.65 889.86,307.68"/>
        <lane id="-458_1" index="1" disallow="pedestrian" speed="13.89" length="81.08" shape="955.84,260.49 888.41,305.52"/>
        <lane id="-458_2" index="2" disallow="pedestrian" speed="13.89" length="81.08" shape="954.06,257.82 886.64,302.86"/>
    </edge>
    <edge id="-46" from="45" to="40" priority="-1">
        <lane id="-46_0" index="0" allow="pedestrian" speed="13.89" length="67.11" width="2.00" shape="447.38,189.46 509.74,214.27"/>
        <lane id="-46_1" index="1" disallow="pedestrian" speed="13.89" length="67.11" shape="446.42,191.88 508.78,216.69"/>
    </edge>
    <edge id="-493" from="492" to="297" priority="-1">
        <lane id="-493_0" index="0" allow="pedestrian" speed="13.89" length="125.20" width="2.00" shape="214.79,454.61 283.88,350.21"/>
        <lane id="-493_1" index="1" disallow="pedestrian" speed="13.89" length="125.20" shape="216.96,456.05 286.05,351.64"/>
    </edge>
    <edge id="-5" from="4" to="1" priority="-1">
        <lane id="-5_0" index="0" allow="pedestrian" speed="13.89" length="89.61" width="2.00" shape="586.91,141.47 598.21,230.36"/>
        <lane id="-5_1" index="1" disallow="pedestrian" speed="13.89" length="89.61" shape="584.33,141.79 595.63,230.69"/>
        <lane id="-5_2" index="2" disallow="pedestrian" speed="13.89" length="89.61" shape="581.15,142.20 592.45,231.09"/>
    </edge>
    <edge id="-501" from="500" to="242" priority="-1">
        <lane id="-501_0" index="0" allow="pedestrian" speed="13.89" length="59.47" width="2.00" shape="779.13,430.10 804.81,376.46"/>
        <lane id="-501_1" index="1" disallow="pedestrian" speed="13.89" length="59.47" shape="781.48,431.22 807.16,377.59"/>
    </edge>
    <edge id="-515" from="514" to="422" priority="-1">
        <lane id="-515_0" index="0" allow="pedestrian" speed="13.89" length="60.64" width="2.00" shape="791.45,154.61 777.38,95.62"/>
        <lane id="-515_1" index="1" disallow="pedestrian" speed="13.89" length="60.64" shape="793.97,154.01 779.91,95.02"/>
    </edge>
    <edge id="-519" from="518" to="500" priority="-1">
        <lane id="-519_0" index="0" allow="pedestrian" speed="13.89" length="100.95" width="2.00" shape="670.85,477.11 764.63,439.74"/>
        <lane id="-519_1" index="1" disallow="pedestrian" speed="13.89" length="100.95" shape="671.82,479.53 765.59,442.15"/>
        <lane id="-519_2" index="2" disallow="pedestrian" speed="13.89" length="100.95" shape="673.00,482.50 766.78,445.13"/>
    </edge>
    <edge id="-52" from="51" to="45" priority="-1">
        <lane id="-52_0" index="0" allow="pedestrian" speed="13.89" length="82.60" width="2.00" shape="492.06,116.89 446.17,185.58"/>
        <lane id="-52_1" index="1" disallow="pedestrian" speed="13.89" length="82.60" shape="489.90,115.44 444.01,184.13"/>
        <lane id="-52_2" index="2" disallow="pedestrian" speed="13.89" length="82.60" shape="487.23,113.67 441.35,182.35"/>
    </edge>
    <edge id="-523" from="522" to="500" priority="-1">
        <lane id="-523_0" index="0" allow="pedestrian" speed="13.89" length="65.98" width="2.00" shape="787.88,519.98 773.30,455.63"/>
        <lane id="-523_1" index="1" disallow="pedestrian" speed="13.89" length="65.98" shape="790.42,519.40 775.83,455.06"/>
        <lane id="-523_2" index="2" disallow="pedestrian" speed="13.89" length="65.98" shape="793.54,518.69 778.95,454.35"/>
    </edge>
    <edge id="-529" from="528" to="500" priority="-1">
        <lane id="-529_0" index="0" allow="pedestrian" speed="13.89" length="108.17" width="2.00" shape="899.66,451.12 791.50,449.97"/>
        <lane id="-529_1" index="1" disallow="pedestrian" speed="13.89" length="108.17" shape="899.69,448.52 791.53,447.37"/>
        <lane id="-529_2" index="2" disallow="pedestrian" speed="13.89" length="108.17" shape="899.72,445.32 791.56,444.17"/>
    </edge>
    <edge id="-533" from="514" to="278" priority="-1">
        <lane id="-533_0" index="0" allow="pedestrian" speed="13.89" length="67.23" width="2.00" shape="794.39,173.60 736.00,206.92"/>
        <lane id="-533_1" index="1" disallow="pedestrian" speed="13.89" length="67.23" shape="793.10,171.34 734.71,204.66"/>
    </edge>
    <edge id="-54" from="53" to="45" priority="-1">
        <lane id="-54_0" index="0" allow="pedestrian" speed="13.89" length="71.64" width="2.00" shape="375.12,243.62 423.42,190.71"/>
        <lane id="-54_1" index="1" disallow="pedestrian" speed="13.89" length="71.64" shape="377.04,245.37 425.34,192.46"/>
        <lane id="-54_2" index="2" disallow="pedestrian" speed="13.89" length="71.64" shape="379.41,247.53 427.70,194.62"/>
    </edge>
    <edge id="-542" from="248" to="514" priority="-1">
        <lane id="-542_0" index="0" allow="pedestrian" speed="13.89" length="59.56" width="2.00" shape="829.13,228.61 799.68,176.84"/>
        <lane id="-542_1" index="1" disallow="pedestrian" speed="13.89" length="59.56" shape="831.39,227.32 801.94,175.55"/>
    </edge>
    <edge id="-544" from="543" to="514" priority="-1">
        <lane id="-544_0" index="0" allow="pedestrian" speed="13.89" length="81.49" width="2.00" shape="878.47,119.35 811.77,166.16"/>
        <lane id="-544_1" index="1" disallow="pedestrian" speed="13.89" length="81.49" shape="876.98,117.22 810.27,164.03"/>
        <lane id="-544_2" index="2" disallow="pedestrian" speed="13.89" length="81.49" shape="875.14,114.60 808.43,161.41"/>
    </edge>
    <edge id="-57" from="51" to="4" priority="-1">
        <lane id="-57_0" index="0" allow="pedestrian" speed="13.89" length="71.98" width="2.00" shape="497.64,107.52 567.09,126.42"/>
        <lane id="-57_1" index="1" disallow="pedestrian" speed="13.89" length="71.98" shape="496.95,110.03 566.40,128.93"/>
    </edge>
    <edge id="-597" from="596" to="137" priority="-1">
        <lane id="-597_0" index="0" allow="pedestrian" speed="13.89" length="86.64" width="2.00" shape="522.58,505.18 471.39,435.28"/>
        <lane id="-597_1" index="1" disallow="pedestrian" speed="13.89" length="86.64" shape="524.68,503.64 473.48,433.74"/>
        <lane id="-597_2" index="2" disallow="pedestrian" speed="13.89" length="86.64" shape="527.26,501.75 476.07,431.85"/>
    </edge>
    <edge id="-606" from="605" to="457" priority="-1">
        <lane id="-606_0" index="0" allow="pedestrian" speed="13.89" length="63.26" width="2.00" shape="1000.40,312.80 961.07,263.24"/>
        <lane id="-606_1" index="1" disallow="pedestrian" speed="13.89" length="63.26" shape="1002.43,311.18 963.11,261.63"/>
        <lane id="-606_2" index="2" disallow="pedestrian" speed="13.89" length="63.26" shape="1004.94,309.19 965.61,259.64"/>
    </edge>
    <edge id="-621" from="620" to="248" priority="-1">
        <lane id="-621_0" index="0" allow="pedestrian" speed="13.89" length="112.74" width="2.00" shape="960.96,214.94 850.26,236.24"/>
        <lane id="-621_1" index="1" disallow="pedestrian" speed="13.89" length="112.74" shape="960.47,212.39 849.77,233.69"/>
    </edge>
    <edge id="-729" from="518" to="596" priority="-1">
        <lane id="-729_0" index="0" allow="pedestrian" speed="13.89" length="115.16" width="2.00" shape="653.16,492.39 538.83,506.20"/>
        <lane id="-729_1" index="1" disallow="pedestrian" speed="13.89" length="115.16" shape="652.85,489.81 538.52,503.62"/>
    </edge>
    <edge id="-736" from="735" to="522" priority="-1">
        <lane id="-736_0" index="0" allow="pedestrian" speed="13.89" length="102.72" width="2.00" shape="711.29,598.09 786.83,528.49"/>
        <lane id="-736_1" index="1" disallow="pedestrian" speed="13.89" length="102.72" shape="713.05,600.01 788.59,530.40"/>
        <lane id="-736_2" index="2" disallow="pedestrian" speed="13.89" length="102.72" shape="715.22,602.36 790.76,532.75"/>
    </edge>
    <edge id="-742" from="741" to="457" priority="-1">
        <lane id="-742_0" index="0" allow="pedestrian" speed="13.89" length="128.44" width="2.00" shape="1028.50,130.77 971.83,246.03"/>
        <lane id="-742_1" index="1" disallow="pedestrian" speed="13.89" length="128.44" shape="1026.17,129.62 969.49,244.88"/>
        <lane id="-742_2" index="2" disallow="pedestrian" speed="13.89" length="128.44" shape="1023.30,128.21 966.62,243.47"/>
    </edge>
    <edge id="-753" from="752" to="293" priority="-1">
        <lane id="-753_0" index="0" allow="pedestrian" speed="13.89" length="85.02" width="2.00" shape="98.56,243.53 182.09,259.42"/>
        <lane id="-753_1" index="1" disallow="pedestrian" speed="13.89" length="85.02" shape="98.08,246.08 181.60,261.97"/>
        <lane id="-753_2" index="2" disallow="pedestrian" speed="13.89" length="85.02" shape="97.48,249.22 181.00,265.12"/>
    </edge>
    <edge id="-862" from="735" to="518" priority="-1">
        <lane id="-862_0" index="0" allow="pedestrian" speed="13.89" length="111.06" width="2.00" shape="699.58,599.70 665.49,494.00"/>
        <lane id="-862_1" index="1" disallow="pedestrian" speed="13.89" length="111.06" shape="702.06,598.90 667.96,493.20"/>
    </edge>
    <edge id="-864" from="863" to="735" priority="-1">
        <lane id="-864_0" index="0" allow="pedestrian" speed="13.89" length="85.60" width="2.00" shape="776.70,675.29 709.53,622.22"/>
        <lane id="-864_1" index="1" disallow="pedestrian" speed="13.89" length="85.60" shape="778.31,673.25 711.14,620.18"/>
        <lane id="-864_2" index="2" disallow="pedestrian" speed="13.89" length="85.60" shape="780.29,670.74 713.13,617.67"/>
    </edge>
    <edge id="-874" from="873" to="735" priority="-1">
        <lane id="-874_0" index="0" allow="pedestrian" speed="13.89" length="84.35" width="2.00" shape="613.18,601.67 697.51,603.75"/>
        <lane id="-874_1" index="1" disallow="pedestrian" speed="13.89" length="84.35" shape="613.12,604.27 697.44,606.34"/>
        <lane id="-874_2" index="2" disallow="pedestrian" speed="13.89" length="84.35" shape="613.04,607.47 697.36,609.54"/>
    </edge>
    <edge id="-883" from="882" to="605" priority="-1">
        <lane id="-883_0" index="0" allow="pedestrian" speed="13.89" length="110.64" width="2.00" shape="936.41,409.08 1003.61,321.18"/>
        <lane id="-883_1" index="1" disallow="pedestrian" speed="13.89" length="110.64" shape="938.48,410.66 1005.68,322.76"/>
        <lane id="-883_2" index="2" disallow="pedestrian" speed="13.89" length="110.64" shape="941.02,412.60 1008.22,324.71"/>
    </edge>
    <edge id="-887" from="886" to="605" priority="-1">
        <lane id="-887_0" index="0" allow="pedestrian" speed="13.89" length="97.82" width="2.00" shape="1116.62,350.91 1022.22,325.29"/>
        <lane id="-887_1" index="1" disallow="pedestrian" speed="13.89" length="97.82" shape="1117.30,348.40 1022.90,322.78"/>
    </edge>
    <edge id="-899" from="898" to="605" priority="-1">
        <lane id="-899_0" index="0" allow="pedestrian" speed="13.89" length="71.19" width="2.00" shape="1055.75,246.87 1023.66,310.42"/>
        <lane id="-899_1" index="1" disallow="pedestrian" speed="13.89" length="71.19" shape="1053.43,245.70 1021.34,309.25"/>
    </edge>
    <edge id="-907" from="906" to="752" priority="-1">
        <lane id="-907_0" index="0" allow="pedestrian" speed="13.89" length="76.94" width="2.00" shape="41.80,177.32 86.92,239.64"/>
        <lane id="-907_1" index="1" disallow="pedestrian" speed="13.89" length="76.94" shape="39.70,178.84 84.82,241.16"/>
    </edge>
    <edge id="-909" from="908" to="752" priority="-1">
        <lane id="-909_0" index="0" allow="pedestrian" speed="13.89" length="94.24" width="2.00" shape="82.27,354.70 84.21,260.48"/>
        <lane id="-909_1" index="1" disallow="pedestrian" speed="13.89" length="94.24" shape="84.87,354.76 86.81,260.53"/>
    </edge>
    <edge id="-924" from="923" to="863" priority="-1">
        <lane id="-924_0" index="0" allow="pedestrian" speed="13.89" length="99.99" width="2.00" shape="848.60,762.80 789.10,682.44"/>
        <lane id="-924_1" index="1" disallow="pedestrian" speed="13.89" length="99.99" shape="850.69,761.25 791.19,680.89"/>
    </edge>
    <edge id="-928" from="927" to="863" priority="-1">
        <lane id="-928_0" index="0" allow="pedestrian" speed="13.89" length="80.31" width="2.00" shape="846.02,606.45 798.42,671.13"/>
        <lane id="-928_1" index="1" disallow="pedestrian" speed="13.89" length="80.31" shape="843.93,604.91 796.32,669.59"/>
    </edge>
    <edge id="-93" from="92" to="40" priority="-1">
        <lane id="-93_0" index="0" allow="pedestrian" speed="13.89" length="97.01" width="2.00" shape="498.27,328.19 507.47,231.62"/>
        <lane id="-93_1" index="1" disallow="pedestrian" speed="13.89" length="97.01" shape="500.86,328.44 510.06,231.87"/>
    </edge>
    <edge id="-932" from="882" to="242" priority="-1">
        <lane id="-932_0" index="0" allow="pedestrian" speed="13.89" length="112.67" width="2.00" shape="923.28,423.25 819.27,379.95"/>
        <lane id="-932_1" index="1" disallow="pedestrian" speed="13.89" length="112.67" shape="924.28,420.85 820.27,377.55"/>
        <lane id="-932_2" index="2" disallow="pedestrian" speed="13.89" length="112.67" shape="925.51,417.90 821.50,374.59"/>
    </edge>
    <edge id="-936" from="935" to="882" priority="-1">
        <lane id="-936_0" index="0" allow="pedestrian" speed="13.89" length="57.28" width="2.00" shape="895.41,478.59 923.71,428.80"/>
        <lane id="-936_1" index="1" disallow="pedestrian" speed="13.89" length="57.28" shape="897.67,479.88 925.97,430.08"/>
        <lane id="-936_2" index="2" disallow="pedestrian" speed="13.89" length="57.28" shape="900.45,481.46 928.75,431.66"/>
    </edge>
    <edge id="-942" from="941" to="882" priority="-1">
        <lane id="-942_0" index="0" allow="pedestrian" speed="13.89" length="55.66" width="2.00" shape="978.75,476.10 940.53,435.63"/>
        <lane id="-942_1" index="1" disallow="pedestrian" speed="13.89" length="55.66" shape="980.64,474.32 942.42,433.85"/>
        <lane id="-942_2" index="2" disallow="pedestrian" speed="13.89" length="55.66" shape="982.96,472.12 944.75,431.65"/>
    </edge>
    <edge id="-950" from="949" to="906" priority="-1">
        <lane id="-950_0" index="0" allow="pedestrian" speed="13.89" length="95.01" width="2.00" shape="119.88,111.58 45.46,170.64"/>
        <lane id="-950_1" index="1" disallow="pedestrian" speed="13.89" length="95.01" shape="118.26,109.54 43.85,168.61"/>
    </edge>
    <edge id="-954" from="953" to="906" priority="-1">
        <lane id="-954_0" index="0" allow="pedestrian" speed="13.89" length="104.88" width="2.00" shape="4.02,60.05 34.52,160.39"/>
        <lane id="-954_1" index="1" disallow="pedestrian" speed="13.89" length="104.88" shape="1.53,60.80 32.04,161.15"/>
    </edge>
    <edge id="-966" from="965" to="923" priority="-1">
        <lane id="-966_0" index="0" allow="pedestrian" speed="13.89" length="127.21" width="2.00" shape="991.62,800.45 866.53,777.29"/>
        <lane id="-966_1" index="1" disallow="pedestrian" speed="13.89" length="127.21" shape="992.10,797.89 867.01,774.74"/>
        <lane id="-966_2" index="2" disallow="pedestrian" speed="13.89" length="127.21" shape="992.68,794.74 867.59,771.59"/>
    </edge>
    <edge id="-968" from="967" to="923" priority="-1">
        <lane id="-968_0" index="0" allow="pedestrian" speed="13.89" length="105.74" width="2.00" shape="826.55,885.34 847.50,781.70"/>
        <lane id="-968_1" index="1" disallow="pedestrian" speed="13.89" length="105.74" shape="829.10,885.86 850.05,782.21"/>
        <lane id="-968_2" index="2" disallow="pedestrian" speed="13.89" length="105.74" shape="832.23,886.49 853.19,782.85"/>
    </edge>
    <edge id="-986" from="985" to="923" priority="-1">
        <lane id="-986_0" index="0" allow="pedestrian" speed="13.89" length="63.47" width="2.00" shape="780.35,783.26 841.91,767.81"/>
        <lane id="-986_1" index="1" disallow="pedestrian" speed="13.89" length="63.47" shape="780.98,785.78 842.54,770.33"/>
    </edge>
    <edge id="-987" from="522" to="927" priority="-1">
        <lane id="-987_0" index="0" allow="pedestrian" speed="13.89" length="67.18" width="2.00" shape="808.00,530.22 849.35,583.16"/>
        <lane id="-987_1" index="1" disallow="pedestrian" speed="13.89" length="67.18" shape="805.95,531.82 847.30,584.76"/>
        <lane id="-987_2" index="2" disallow="pedestrian" speed="13.89" length="67.18" shape="803.42,533.79 844.78,586.73"/>
    </edge>
    <edge id="-999" from="998" to="927" priority="-1">
        <lane id="-999_0" index="0" allow="pedestrian" speed="13.89" length="56.75" width="2.00" shape="919.46,576.61 866.31,596.52"/>
        <lane id="-999_1" index="1" disallow="pedestrian" speed="13.89" length="56.75" shape="918.54,574.17 865.40,594.08"/>
        <lane id="-999_2" index="2" disallow="pedestrian" speed="13.89" length="56.75" shape="917.42,571.18 864.28,591.09"/>
    </edge>
    <edge id="1027" from="927" to="1026" priority="-1">
        <lane id="1027_0" index="0" allow="pedestrian" speed="13.89" length="112.72" width="2.00" shape="865.56,600.26 947.57,677.59"/>
        <lane id="1027_1" index="1" disallow="pedestrian" speed="13.89" length="112.72" shape="863.78,602.15 945.78,679.48"/>
        <lane id="1027_2" index="2" disallow="pedestrian" speed="13.89" length="112.72" shape="861.58,604.48 943.59,681.81"/>
    </edge>
    <edge id="103" from="2" to="102" priority="-1">
        <lane id="103_0" index="0" allow="pedestrian" speed="13.89" length="81.19" width="2.00" shape="567.45,330.56 608.33,400.71"/>
        <lane id="103_1" index="1" disallow="pedestrian" speed="13.89" length="81.19" shape="565.20,331.87 606.08,402.02"/>
    </edge>
    <edge id="112" from="4" to="111" priority="-1">
        <lane id="112_0" index="0" allow="pedestrian" speed="13.89" length="114.92" width="2.00" shape="589.94,130.02 704.80,133.58"/>
        <lane id="112_1" index="1" disallow="pedestrian" speed="13.89" length="114.92" shape="589.85,132.62 704.72,136.18"/>
    </edge>
    <edge id="114" from="4" to="113" priority="-1">
        <lane id="114_0" index="0" allow="pedestrian" speed="13.89" length="123.75" width="2.00" shape="570.08,123.89 558.20,0.71"/>
        <lane id="114_1" index="1" disallow="pedestrian" speed="13.89" length="123.75" shape="572.67,123.64 560.79,0.46"/>
        <lane id="114_2" index="2" disallow="pedestrian" speed="13.89" length="123.75" shape="575.86,123.33 563.98,0.15"/>
    </edge>
    <edge id="115" from="22" to="102" priority="-1">
        <lane id="115_0" index="0" allow="pedestrian" speed="13.89" length="99.39" width="2.00" shape="674.95,325.09 616.82,405.71"/>
        <lane id="115_1" index="1" disallow="pedestrian" speed="13.89" length="99.39" shape="672.85,323.57 614.71,404.18"/>
    </edge>
    <edge id="117" from="22" to="116" priority="-1">
        <lane id="117_0" index="0" allow="pedestrian" speed="13.89" length="68.87" width="2.00" shape="679.81,307.46 748.64,309.91"/>
        <lane id="117_1" index="1" disallow="pedestrian" speed="13.89" length="68.87" shape="679.72,310.06 748.54,312.51"/>
        <lane id="117_2" index="2" disallow="pedestrian" speed="13.89" length="68.87" shape="679.61,313.25 748.43,315.71"/>
    </edge>
    <edge id="120" from="53" to="119" priority="-1">
        <lane id="120_0" index="0" allow="pedestrian" speed="13.89" length="94.21" width="2.00" shape="369.85,256.67 275.80,251.15"/>
        <lane id="120_1" index="1" disallow="pedestrian" speed="13.89" length="94.21" shape="370.00,254.07 275.95,248.56"/>
    </edge>
    <edge id="1236" from="941" to="1235" priority="-1">
        <lane id="1236_0" index="0" allow="pedestrian" speed="13.89" length="79.49" width="2.00" shape="1000.70,475.41 1080.04,480.31"/>
        <lane id="1236_1" index="1" disallow="pedestrian" speed="13.89" length="79.49" shape="1000.54,478.00 1079.88,482.90"/>
    </edge>
    <edge id="124" from="53" to="123" priority="-1">
        <lane id="124_0" index="0" allow="pedestrian" speed="13.89" length="81.80" width="2.00" shape="380.95,259.46 381.43,341.26"/>
        <lane id="124_1" index="1" disallow="pedestrian" speed="13.89" length="81.80" shape="378.35,259.48 378.83,341.28"/>
    </edge>
    <edge id="1250" from="941" to="1249" priority="-1">
        <lane id="1250_0" index="0" allow="pedestrian" speed="13.89" length="78.81" width="2.00" shape="987.79,491.77 926.58,541.41"/>
        <lane id="1250_1" index="1" disallow="pedestrian" speed="13.89" length="78.81" shape="986.15,489.75 924.94,539.39"/>
        <lane id="1250_2" index="2" disallow="pedestrian" speed="13.89" length="78.81" shape="984.14,487.27 922.93,536.90"/>
    </edge>
    <edge id="1263" from="293" to="1262" priority="-1">
        <lane id="1263_0" index="0" allow="pedestrian" speed="13.89" length="92.87" width="2.00" shape="192.64,280.76 166.66,369.92"/>
        <lane id="1263_1" index="1" disallow="pedestrian" speed="13.89" length="92.87" shape="190.14,280.03 164.17,369.19"/>
        <lane id="1263_2" index="2" disallow="pedestrian" speed="13.89" length="92.87" shape="187.07,279.14 161.10,368.30"/>
    </edge>
    <edge id="138" from="2" to="137" priority="-1">
        <lane id="138_0" index="0" allow="pedestrian" speed="13.89" length="114.05" width="2.00" shape="556.28,334.47 483.46,422.25"/>
        <lane id="138_1" index="1" disallow="pedestrian" speed="13.89" length="114.05" shape="554.27,332.81 481.46,420.59"/>
    </edge>
    <edge id="23" from="1" to="22" priority="-1">
        <lane id="23_0" index="0" allow="pedestrian" speed="13.89" length="89.28" width="2.00" shape="605.39,248.07 673.36,305.96"/>
        <lane id="23_1" index="1" disallow="pedestrian" speed="13.89" length="89.28" shape="603.71,250.05 671.67,307.94"/>
    </edge>
    <edge id="243" from="116" to="242" priority="-1">
        <lane id="243_0" index="0" allow="pedestrian" speed="13.89" length="51.60" width="2.00" shape="772.54,322.07 808.65,358.93"/>
        <lane id="243_1" index="1" disallow="pedestrian" speed="13.89" length="51.60" shape="770.68,323.89 806.79,360.75"/>
    </edge>
    <edge id="249" from="116" to="248" priority="-1">
        <lane id="249_0" index="0" allow="pedestrian" speed="13.89" length="88.65" width="2.00" shape="765.49,303.38 824.70,237.40"/>
        <lane id="249_1" index="1" disallow="pedestrian" speed="13.89" length="88.65" shape="767.43,305.11 826.64,239.14"/>
        <lane id="249_2" index="2" disallow="pedestrian" speed="13.89" length="88.65" shape="769.81,307.25 829.02,241.28"/>
    </edge>
    <edge id="279" from="116" to="278" priority="-1">
        <lane id="279_0" index="0" allow="pedestrian" speed="13.89" length="94.97" width="2.00" shape="750.83,306.30 720.71,216.23"/>
        <lane id="279_1" index="1" disallow="pedestrian" speed="13.89" length="94.97" shape="753.29,305.47 723.18,215.41"/>
        <lane id="279_2" index="2" disallow="pedestrian" speed="13.89" length="94.97" shape="756.33,304.46 726.21,214.39"/>
    </edge>
    <edge id="282" from="119" to="281" priority="-1">
        <lane id="282_0" index="0" allow="pedestrian" speed="13.89" length="61.53" width="2.00" shape="261.83,237.21 257.83,175.81"/>
        <lane id="282_1" index="1" disallow="pedestrian" speed="13.89" length="61.53" shape="264.43,237.04 260.42,175.64"/>
    </edge>
    <edge id="294" from="119" to="293" priority="-1">
        <lane id="294_0" index="0" allow="pedestrian" speed="13.89" length="63.76" width="2.00" shape="258.42,256.39 197.01,273.52"/>
        <lane id="294_1" index="1" disallow="pedestrian" speed="13.89" length="63.76" shape="257.72,253.88 196.31,271.02"/>
        <lane id="294_2" index="2" disallow="pedestrian" speed="13.89" length="63.76" shape="256.86,250.80 195.45,267.94"/>
    </edge>
    <edge id="298" from="119" to="297" priority="-1">
        <lane id="298_0" index="0" allow="pedestrian" speed="13.89" length="86.49" width="2.00" shape="273.32,255.65 294.61,339.48"/>
        <lane id="298_1" index="1" disallow="pedestrian" speed="13.89" length="86.49" shape="270.80,256.29 292.09,340.12"/>
    </edge>
    <edge id="299" from="123" to="137" priority="-1">
        <lane id="299_0" index="0" allow="pedestrian" speed="13.89" length="105.91" width="2.00" shape="388.89,352.65 471.42,419.02"/>
        <lane id="299_1" index="1" disallow="pedestrian" speed="13.89" length="105.91" shape="387.26,354.68 469.79,421.05"/>
    </edge>
    <edge id="3" from="1" to="2" priority="-1">
        <lane id="3_0" index="0" allow="pedestrian" speed="13.89" length="72.11" width="2.00" shape="594.02,257.85 566.98,324.69"/>
        <lane id="3_1" index="1" disallow="pedestrian" speed="13.89" length="72.11" shape="591.61,256.87 564.57,323.72"/>
        <lane id="3_2" index="2" disallow="pedestrian" speed="13.89" length="72.11" shape="588.65,255.67 561.61,322.52"/>
    </edge>
    <edge id="300" from="123" to="297" priority="-1">
        <lane id="300_0" index="0" allow="pedestrian" speed="13.89" length="62.82" width="2.00" shape="360.59,355.53 297.81,353.36"/>
        <lane id="300_1" index="1" disallow="pedestrian" speed="13.89" length="62.82" shape="360.68,352.93 297.90,350.76"/>
        <lane id="300_2" index="2" disallow="pedestrian" speed="13.89" length="62.82" shape="360.79,349.73 298.01,347.56"/>
    </edge>
    <edge id="310" from="123" to="309" priority="-1">
        <lane id="310_0" index="0" allow="pedestrian" speed="13.89" length="96.03" width="2.00" shape="374.97,366.57 324.68,448.38"/>
        <lane id="310_1" index="1" disallow="pedestrian" speed="13.89" length="96.03" shape="372.75,365.21 322.47,447.02"/>
        <lane id="310_2" index="2" disallow="pedestrian" speed="13.89" length="96.03" shape="370.03,363.54 319.74,445.35"/>
    </edge>
    <edge id="41" from="1" to="40" priority="-1">
        <lane id="41_0" index="0" allow="pedestrian" speed="13.89" length="57.18" width="2.00" shape="577.44,245.92 522.40,230.41"/>
        <lane id="41_1" index="1" disallow="pedestrian" speed="13.89" length="57.18" shape="578.15,243.42 523.11,227.90"/>
        <lane id="41_2" index="2" disallow="pedestrian" speed="13.89" length="57.18" shape="579.01,240.34 523.98,224.82"/>
    </edge>
    <edge id="415" from="111" to="278" priority="-1">
        <lane id="415_0" index="0" allow="pedestrian" speed="13.89" length="56.41" width="2.00" shape="718.68,142.36 728.28,197.95"/>
        <lane id="415_1" index="1" disallow="pedestrian" speed="13.89" length="56.41" shape="716.12,142.80 725.72,198.39"/>
    </edge>
    <edge id="423" from="111" to="422" priority="-1">
        <lane id="423_0" index="0" allow="pedestrian" speed="13.89" length="70.80" width="2.00" shape="714.75,131.91 770.63,88.44"/>
        <lane id="423_1" index="1" disallow="pedestrian" speed="13.89" length="70.80" shape="716.34,133.96 772.23,90.49"/>
    </edge>
    <edge id="442" from="248" to="441" priority="-1">
        <lane id="442_0" index="0" allow="pedestrian" speed="13.89" length="58.98" width="2.00" shape="849.86,242.31 877.60,294.36"/>
        <lane id="442_1" index="1" disallow="pedestrian" speed="13.89" length="58.98" shape="847.56,243.53 875.30,295.58"/>
        <lane id="442_2" index="2" disallow="pedestrian" speed="13.89" length="58.98" shape="844.74,245.04 872.48,297.09"/>
    </edge>
    <edge id="455" from="242" to="441" priority="-1">
        <lane id="455_0" index="0" allow="pedestrian" speed="13.89" length="73.47" width="2.00" shape="814.87,357.08 867.63,305.95"/>
        <lane id="455_1" index="1" disallow="pedestrian" speed="13.89" length="73.47" shape="816.68,358.94 869.44,307.82"/>
        <lane id="455_2" index="2" disallow="pedestrian" speed="13.89" length="73.47" shape="818.91,361.24 871.67,310.12"/>
    </edge>
    <edge id="458" from="441" to="457" priority="-1">
        <lane id="458_0" index="0" allow="pedestrian" speed="13.89" length="81.08" width="2.00" shape="881.64,295.37 949.06,250.34"/>
        <lane id="458_1" index="1" disallow="pedestrian" speed="13.89" length="81.08" shape="883.08,297.53 950.51,252.50"/>
        <lane id="458_2" index="2" disallow="pedestrian" speed="13.89" length="81.08" shape="884.86,300.20 952.29,255.16"/>
    </edge>
    <edge id="46" from="40" to="45" priority="-1">
        <lane id="46_0" index="0" allow="pedestrian" speed="13.89" length="67.11" width="2.00" shape="505.45,225.05 443.09,200.24"/>
        <lane id="46_1" index="1" disallow="pedestrian" speed="13.89" length="67.11" shape="506.41,222.63 444.06,197.82"/>
        <lane id="46_2" index="2" disallow="pedestrian" speed="13.89" length="67.11" shape="507.59,219.66 445.24,194.85"/>
    </edge>
    <edge id="493" from="297" to="492" priority="-1">
        <lane id="493_0" index="0" allow="pedestrian" speed="13.89" length="125.20" width="2.00" shape="293.56,356.61 224.46,461.01"/>
        <lane id="493_1" index="1" disallow="pedestrian" speed="13.89" length="125.20" shape="291.39,355.17 222.29,459.58"/>
        <lane id="493_2" index="2" disallow="pedestrian" speed="13.89" length="125.20" shape="288.72,353.41 219.62,457.81"/>
    </edge>
    <edge id="5" from="1" to="4" priority="-1">
        <lane id="5_0" index="0" allow="pedestrian" speed="13.89" length="89.61" width="2.00" shape="583.52,232.23 572.22,143.33"/>
        <lane id="5_1" index="1" disallow="pedestrian" speed="13.89" length="89.61" shape="586.10,231.90 574.80,143.01"/>
        <lane id="5_2" index="2" disallow="pedestrian" speed="13.89" length="89.61" shape="589.28,231.50 577.98,142.60"/>
    </edge>
    <edge id="501" from="242" to="500" priority="-1">
        <lane id="501_0" index="0" allow="pedestrian" speed="13.89" length="59.47" width="2.00" shape="815.28,381.47 789.59,435.11"/>
        <lane id="501_1" index="1" disallow="pedestrian" speed="13.89" length="59.47" shape="812.93,380.35 787.25,433.99"/>
        <lane id="501_2" index="2" disallow="pedestrian" speed="13.89" length="59.47" shape="810.05,378.97 784.36,432.60"/>
    </edge>
    <edge id="515" from="422" to="514" priority="-1">
        <lane id="515_0" index="0" allow="pedestrian" speed="13.89" length="60.64" width="2.00" shape="785.55,93.67 799.62,152.66"/>
        <lane id="515_1" index="1" disallow="pedestrian" speed="13.89" length="60.64" shape="783.02,94.28 797.09,153.26"/>
    </edge>
    <edge id="519" from="500" to="518" priority="-1">
        <lane id="519_0" index="0" allow="pedestrian" speed="13.89" length="100.95" width="2.00" shape="768.93,450.51 675.15,487.89"/>
        <lane id="519_1" index="1" disallow="pedestrian" speed="13.89" length="100.95" shape="767.96,448.10 674.18,485.47"/>
    </edge>
    <edge id="52" from="45" to="51" priority="-1">
        <lane id="52_0" index="0" allow="pedestrian" speed="13.89" length="82.60" width="2.00" shape="436.53,179.13 482.41,110.44"/>
        <lane id="52_1" index="1" disallow="pedestrian" speed="13.89" length="82.60" shape="438.69,180.58 484.57,111.89"/>
    </edge>
    <edge id="523" from="500" to="522" priority="-1">
        <lane id="523_0" index="0" allow="pedestrian" speed="13.89" length="65.98" width="2.00" shape="784.61,453.07 799.20,517.41"/>
        <lane id="523_1" index="1" disallow="pedestrian" speed="13.89" length="65.98" shape="782.08,453.64 796.66,517.99"/>
    </edge>
    <edge id="529" from="500" to="528" priority="-1">
        <lane id="529_0" index="0" allow="pedestrian" speed="13.89" length="108.17" width="2.00" shape="791.62,438.37 899.78,439.52"/>
        <lane id="529_1" index="1" disallow="pedestrian" speed="13.89" length="108.17" shape="791.59,440.97 899.76,442.12"/>
    </edge>
    <edge id="533" from="278" to="514" priority="-1">
        <lane id="533_0" index="0" allow="pedestrian" speed="13.89" length="67.23" width="2.00" shape="731.84,199.63 790.23,166.30"/>
        <lane id="533_1" index="1" disallow="pedestrian" speed="13.89" length="67.23" shape="733.12,201.88 791.52,168.56"/>
    </edge>
    <edge id="54" from="45" to="53" priority="-1">
        <lane id="54_0" index="0" allow="pedestrian" speed="13.89" length="71.64" width="2.00" shape="431.98,198.53 383.69,251.44"/>
        <lane id="54_1" index="1" disallow="pedestrian" speed="13.89" length="71.64" shape="430.06,196.78 381.77,249.69"/>
    </edge>
    <edge id="542" from="514" to="248" priority="-1">
        <lane id="542_0" index="0" allow="pedestrian" speed="13.89" length="59.56" width="2.00" shape="809.77,171.10 839.21,222.87"/>
        <lane id="542_1" index="1" disallow="pedestrian" speed="13.89" length="59.56" shape="807.51,172.39 836.95,224.16"/>
        <lane id="542_2" index="2" disallow="pedestrian" speed="13.89" length="59.56" shape="804.73,173.97 834.17,225.74"/>
    </edge>
    <edge id="544" from="514" to="543" priority="-1">
        <lane id="544_0" index="0" allow="pedestrian" speed="13.89" length="81.49" width="2.00" shape="803.26,154.04 869.97,107.23"/>
        <lane id="544_1" index="1" disallow="pedestrian" speed="13.89" length="81.49" shape="804.76,156.17 871.46,109.36"/>
        <lane id="544_2" index="2" disallow="pedestrian" speed="13.89" length="81.49" shape="806.60,158.79 873.30,111.98"/>
    </edge>
    <edge id="57" from="4" to="51" priority="-1">
        <lane id="57_0" index="0" allow="pedestrian" speed="13.89" length="71.98" width="2.00" shape="564.88,134.52 495.43,115.63"/>
        <lane id="57_1" index="1" disallow="pedestrian" speed="13.89" length="71.98" shape="565.56,132.01 496.11,113.12"/>
    </edge>
    <edge id="597" from="137" to="596" priority="-1">
        <lane id="597_0" index="0" allow="pedestrian" speed="13.89" length="86.64" width="2.00" shape="483.33,426.54 534.52,496.43"/>
        <lane id="597_1" index="1" disallow="pedestrian" speed="13.89" length="86.64" shape="481.23,428.07 532.42,497.97"/>
        <lane id="597_2" index="2" disallow="pedestrian" speed="13.89" length="86.64" shape="478.65,429.96 529.84,499.86"/>
    </edge>
    <edge id="606" from="457" to="605" priority="-1">
        <lane id="606_0" index="0" allow="pedestrian" speed="13.89" length="63.26" width="2.00" shape="970.16,256.03 1009.48,305.59"/>
        <lane id="606_1" index="1" disallow="pedestrian" speed="13.89" length="63.26" shape="968.12,257.65 1007.45,307.20"/>
    </edge>
    <edge id="621" from="248" to="620" priority="-1">
        <lane id="621_0" index="0" allow="pedestrian" speed="13.89" length="112.74" width="2.00" shape="848.07,224.85 958.77,203.55"/>
        <lane id="621_1" index="1" disallow="pedestrian" speed="13.89" length="112.74" shape="848.56,227.40 959.26,206.11"/>
        <lane id="621_2" index="2" disallow="pedestrian" speed="13.89" length="112.74" shape="849.16,230.55 959.87,209.25"/>
    </edge>
    <edge id="729" from="596" to="518" priority="-1">
        <lane id="729_0" index="0" allow="pedestrian" speed="13.89" length="115.16" width="2.00" shape="537.82,497.86 652.15,484.05"/>
        <lane id="729_1" index="1" disallow="pedestrian" speed="13.89" length="115.16" shape="538.13,500.45 652.46,486.63"/>
    </edge>
    <edge id="736" from="522" to="735" priority="-1">
        <lane id="736_0" index="0" allow="pedestrian" speed="13.89" length="102.72" width="2.00" shape="794.69,537.02 719.15,606.62"/>
        <lane id="736_1" index="1" disallow="pedestrian" speed="13.89" length="102.72" shape="792.92,535.11 717.39,604.71"/>
    </edge>
    <edge id="742" from="457" to="741" priority="-1">
        <lane id="742_0" index="0" allow="pedestrian" speed="13.89" length="128.44" width="2.00" shape="961.42,240.91 1018.09,125.65"/>
        <lane id="742_1" index="1" disallow="pedestrian" speed="13.89" length="128.44" shape="963.75,242.06 1020.42,126.79"/>
    </edge>
    <edge id="753" from="293" to="752" priority="-1">
        <lane id="753_0" index="0" allow="pedestrian" speed="13.89" length="85.02" width="2.00" shape="179.32,273.96 95.80,258.06"/>
        <lane id="753_1" index="1" disallow="pedestrian" speed="13.89" length="85.02" shape="179.81,271.40 96.28,255.51"/>
        <lane id="753_2" index="2" disallow="pedestrian" speed="13.89" length="85.02" shape="180.40,268.26 96.88,252.37"/>
    </edge>
    <edge id="862" from="518" to="735" priority="-1">
        <lane id="862_0" index="0" allow="pedestrian" speed="13.89" length="111.06" width="2.00" shape="673.48,491.42 707.58,597.12"/>
        <lane id="862_1" index="1" disallow="pedestrian" speed="13.89" length="111.06" shape="671.01,492.22 705.10,597.92"/>
    </edge>
    <edge id="864" from="735" to="863" priority="-1">
        <lane id="864_0" index="0" allow="pedestrian" speed="13.89" length="85.60" width="2.00" shape="716.72,613.12 783.89,666.18"/>
        <lane id="864_1" index="1" disallow="pedestrian" speed="13.89" length="85.60" shape="715.11,615.16 782.28,668.22"/>
    </edge>
    <edge id="874" from="735" to="873" priority="-1">
        <lane id="874_0" index="0" allow="pedestrian" speed="13.89" length="84.35" width="2.00" shape="697.14,618.54 612.82,616.47"/>
        <lane id="874_1" index="1" disallow="pedestrian" speed="13.89" length="84.35" shape="697.21,615.94 612.88,613.87"/>
        <lane id="874_2" index="2" disallow="pedestrian" speed="13.89" length="84.35" shape="697.29,612.74 612.96,610.67"/>
    </edge>
    <edge id="883" from="605" to="882" priority="-1">
        <lane id="883_0" index="0" allow="pedestrian" speed="13.89" length="110.64" width="2.00" shape="1015.37,330.17 948.17,418.07"/>
        <lane id="883_1" index="1" disallow="pedestrian" speed="13.89" length="110.64" shape="1013.30,328.59 946.11,416.49"/>
        <lane id="883_2" index="2" disallow="pedestrian" speed="13.89" length="110.64" shape="1010.76,326.65 943.56,414.55"/>
    </edge>
    <edge id="887" from="605" to="886" priority="-1">
        <lane id="887_0" index="0" allow="pedestrian" speed="13.89" length="97.82" width="2.00" shape="1024.42,317.18 1118.82,342.81"/>
        <lane id="887_1" index="1" disallow="pedestrian" speed="13.89" length="97.82" shape="1023.74,319.69 1118.14,345.32"/>
    </edge>
    <edge id="899" from="605" to="898" priority="-1">
        <lane id="899_0" index="0" allow="pedestrian" speed="13.89" length="71.19" width="2.00" shape="1013.30,305.20 1045.39,241.64"/>
        <lane id="899_1" index="1" disallow="pedestrian" speed="13.89" length="71.19" shape="1015.63,306.37 1047.72,242.82"/>
        <lane id="899_2" index="2" disallow="pedestrian" speed="13.89" length="71.19" shape="1018.48,307.81 1050.57,244.26"/>
    </edge>
    <edge id="907" from="752" to="906" priority="-1">
        <lane id="907_0" index="0" allow="pedestrian" speed="13.89" length="76.94" width="2.00" shape="77.53,246.44 32.41,184.12"/>
        <lane id="907_1" index="1" disallow="pedestrian" speed="13.89" length="76.94" shape="79.63,244.91 34.51,182.59"/>
        <lane id="907_2" index="2" disallow="pedestrian" speed="13.89" length="76.94" shape="82.22,243.04 37.10,180.72"/>
    </edge>
    <edge id="909" from="752" to="908" priority="-1">
        <lane id="909_0" index="0" allow="pedestrian" speed="13.89" length="94.24" width="2.00" shape="92.60,260.65 90.67,354.88"/>
        <lane id="909_1" index="1" disallow="pedestrian" speed="13.89" length="94.24" shape="90.01,260.60 88.07,354.82"/>
    </edge>
    <edge id="924" from="863" to="923" priority="-1">
        <lane id="924_0" index="0" allow="pedestrian" speed="13.89" length="99.99" width="2.00" shape="798.42,675.54 857.92,755.89"/>
        <lane id="924_1" index="1" disallow="pedestrian" speed="13.89" length="99.99" shape="796.34,677.08 855.83,757.44"/>
        <lane id="924_2" index="2" disallow="pedestrian" speed="13.89" length="99.99" shape="793.76,678.99 853.26,759.34"/>
    </edge>
    <edge id="928" from="863" to="927" priority="-1">
        <lane id="928_0" index="0" allow="pedestrian" speed="13.89" length="80.31" width="2.00" shape="789.08,664.25 836.68,599.57"/>
        <lane id="928_1" index="1" disallow="pedestrian" speed="13.89" length="80.31" shape="791.17,665.80 838.78,601.11"/>
        <lane id="928_2" index="2" disallow="pedestrian" speed="13.89" length="80.31" shape="793.75,667.69 841.35,603.01"/>
    </edge>
    <edge id="93" from="40" to="92" priority="-1">
        <lane id="93_0" index="0" allow="pedestrian" speed="13.89" length="97.01" width="2.00" shape="519.02,232.72 509.82,329.29"/>
        <lane id="93_1" index="1" disallow="pedestrian" speed="13.89" length="97.01" shape="516.43,232.48 507.23,329.05"/>
        <lane id="93_2" index="2" disallow="pedestrian" speed="13.89" length="97.01" shape="513.25,232.17 504.04,328.74"/>
    </edge>
    <edge id="932" from="242" to="882" priority="-1">
        <lane id="932_0" index="0" allow="pedestrian" speed="13.89" length="112.67" width="2.00" shape="823.73,369.24 927.74,412.54"/>
        <lane id="932_1" index="1" disallow="pedestrian" speed="13.89" length="112.67" shape="822.73,371.64 926.74,414.94"/>
    </edge>
    <edge id="936" from="882" to="935" priority="-1">
        <lane id="936_0" index="0" allow="pedestrian" speed="13.89" length="57.28" width="2.00" shape="936.57,436.11 908.27,485.91"/>
        <lane id="936_1" index="1" disallow="pedestrian" speed="13.89" length="57.28" shape="934.31,434.83 906.01,484.62"/>
        <lane id="936_2" index="2" disallow="pedestrian" speed="13.89" length="57.28" shape="931.53,433.24 903.23,483.04"/>
    </edge>
    <edge id="942" from="882" to="941" priority="-1">
        <lane id="942_0" index="0" allow="pedestrian" speed="13.89" length="55.66" width="2.00" shape="951.29,425.47 989.51,465.94"/>
        <lane id="942_1" index="1" disallow="pedestrian" speed="13.89" length="55.66" shape="949.40,427.26 987.62,467.72"/>
        <lane id="942_2" index="2" disallow="pedestrian" speed="13.89" length="55.66" shape="947.07,429.45 985.29,469.92"/>
    </edge>
    <edge id="950" from="906" to="949" priority="-1">
        <lane id="950_0" index="0" allow="pedestrian" speed="13.89" length="95.01" width="2.00" shape="38.25,161.56 112.67,102.49"/>
        <lane id="950_1" index="1" disallow="pedestrian" speed="13.89" length="95.01" shape="39.87,163.59 114.29,104.53"/>
        <lane id="950_2" index="2" disallow="pedestrian" speed="13.89" length="95.01" shape="41.86,166.10 116.28,107.04"/>
    </edge>
    <edge id="954" from="906" to="953" priority="-1">
        <lane id="954_0" index="0" allow="pedestrian" speed="13.89" length="104.88" width="2.00" shape="23.43,163.77 -7.08,63.42"/>
        <lane id="954_1" index="1" disallow="pedestrian" speed="13.89" length="104.88" shape="25.91,163.01 -4.59,62.67"/>
        <lane id="954_2" index="2" disallow="pedestrian" speed="13.89" length="104.88" shape="28.97,162.08 -1.53,61.74"/>
    </edge>
    <edge id="966" from="923" to="965" priority="-1">
        <lane id="966_0" index="0" allow="pedestrian" speed="13.89" length="127.21" width="2.00" shape="868.65,765.89 993.73,789.04"/>
        <lane id="966_1" index="1" disallow="pedestrian" speed="13.89" length="127.21" shape="868.17,768.44 993.26,791.60"/>
    </edge>
    <edge id="968" from="923" to="967" priority="-1">
        <lane id="968_0" index="0" allow="pedestrian" speed="13.89" length="105.74" width="2.00" shape="862.01,784.63 841.05,888.28"/>
        <lane id="968_1" index="1" disallow="pedestrian" speed="13.89" length="105.74" shape="859.46,784.12 838.50,887.76"/>
        <lane id="968_2" index="2" disallow="pedestrian" speed="13.89" length="105.74" shape="856.32,783.48 835.37,887.13"/>
    </edge>
    <edge id="986" from="923" to="985" priority="-1">
        <lane id="986_0" index="0" allow="pedestrian" speed="13.89" length="63.47" width="2.00" shape="844.73,779.06 783.17,794.51"/>
        <lane id="986_1" index="1" disallow="pedestrian" speed="13.89" length="63.47" shape="844.10,776.53 782.54,791.99"/>
        <lane id="986_2" index="2" disallow="pedestrian" speed="13.89" length="63.47" shape="843.32,773.43 781.76,788.88"/>
    </edge>
    <edge id="987" from="927" to="522" priority="-1">
        <lane id="987_0" index="0" allow="pedestrian" speed="13.89" length="67.18" width="2.00" shape="840.21,590.30 798.85,537.36"/>
        <lane id="987_1" index="1" disallow="pedestrian" speed="13.89" length="67.18" shape="842.26,588.70 800.90,535.76"/>
    </edge>
    <edge id="999" from="927" to="998" priority="-1">
        <lane id="999_0" index="0" allow="pedestrian" speed="13.89" length="56.75" width="2.00" shape="862.24,585.66 915.39,565.75"/>
        <lane id="999_1" index="1" disallow="pedestrian" speed="13.89" length="56.75" shape="863.16,588.09 916.30,568.18"/>
    </edge>

    <tlLogic id="1" type="static" programID="0" offset="0">
        <phase duration="13" state="rrrrGGGgrrrrrrrrrGr"/>
        <phase duration="5"  state="rrrrGGGgrrrrrrrrrrr"/>
        <phase duration="3"  state="rrrryyyyrrrrrrrrrrr"/>
        <phase duration="15" state="gGGGrrrrrrrrrrrrrrG"/>
        <phase duration="5"  state="gGGGrrrrrrrrrrrrrrr"/>
        <phase duration="3"  state="yyyyrrrrrrrrrrrrrrr"/>
        <phase duration="15" state="rrrrrrrrgGgrrrrrGrG"/>
        <phase duration="5"  state="rrrrrrrrgGgrrrrrrrr"/>
        <phase duration="3"  state="rrrrrrrryyyrrrrrrrr"/>
        <phase duration="15" state="rrrrrrrrrrrgGGgGrGr"/>
        <phase duration="5"  state="rrrrrrrrrrrgGGgrrrr"/>
        <phase duration="3"  state="rrrrrrrrrrryyyyrrrr"/>
    </tlLogic>
    <tlLogic id="116" type="static" programID="0" offset="0">
        <phase duration="32" state="rrrrGGGgrrrgGgrrGr"/>
        <phase duration="5"  state="rrrrGGGgrrrgGgrrrr"/>
        <phase duration="3"  state="rrrryyyyrrryyyrrrr"/>
        <phase duration="32" state="GGGgrrrrgGgrrrrGrr"/>
        <phase duration="5"  state="GGGgrrrrgGgrrrrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyrrrrrrr"/>
        <phase duration="5"  state="rrrrrrrrrrrrrrGGGG"/>
        <phase duration="5"  state="rrrrrrrrrrrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="119" type="static" programID="0" offset="0">
        <phase duration="33" state="gGgrrrrgGgrrrrrGrG"/>
        <phase duration="5"  state="gGgrrrrgGgrrrrrrrr"/>
        <phase duration="3"  state="yygrrrryygrrrrrrrr"/>
        <phase duration="6"  state="rrGrrrrrrGrrrrrrrr"/>
        <phase duration="3"  state="rryrrrrrryrrrrrrrr"/>
        <phase duration="32" state="rrrgGGgrrrgGGgGrGr"/>
        <phase duration="5"  state="rrrgGGgrrrgGGgrrrr"/>
        <phase duration="3"  state="rrryyyyrrryyyyrrrr"/>
    </tlLogic>
    <tlLogic id="123" type="static" programID="0" offset="0">
        <phase duration="33" state="rrrrgGGgrrrgGgGrGr"/>
        <phase duration="5"  state="rrrrgGGgrrrgGgrrrr"/>
        <phase duration="3"  state="rrrryyygrrryygrrrr"/>
        <phase duration="6"  state="rrrrrrrGrrrrrGrrrr"/>
        <phase duration="3"  state="rrrrrrryrrrrryrrrr"/>
        <phase duration="32" state="gGGgrrrrgGgrrrrGrG"/>
        <phase duration="5"  state="gGGgrrrrgGgrrrrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyrrrrrrr"/>
    </tlLogic>
    <tlLogic id="242" type="static" programID="0" offset="0">
        <phase duration="33" state="gGgrrrrgGgrrrrrGrG"/>
        <phase duration="5"  state="gGgrrrrgGgrrrrrrrr"/>
        <phase duration="3"  state="yygrrrryygrrrrrrrr"/>
        <phase duration="6"  state="rrGrrrrrrGrrrrrrrr"/>
        <phase duration="3"  state="rryrrrrrryrrrrrrrr"/>
        <phase duration="32" state="rrrgGGgrrrgGGgGrGr"/>
        <phase duration="5"  state="rrrgGGgrrrgGGgrrrr"/>
        <phase duration="3"  state="rrryyyyrrryyyyrrrr"/>
    </tlLogic>
    <tlLogic id="248" type="static" programID="0" offset="0">
        <phase duration="37" state="gGgrrrrgGGgrrrrrGrG"/>
        <phase duration="5"  state="gGgrrrrgGGgrrrrrrrr"/>
        <phase duration="3"  state="yyyrrrryyyyrrrrrrrr"/>
        <phase duration="37" state="rrrgGGgrrrrgGGgGrGr"/>
        <phase duration="5"  state="rrrgGGgrrrrgGGgrrrr"/>
        <phase duration="3"  state="rrryyyyrrrryyyyrrrr"/>
    </tlLogic>
    <tlLogic id="293" type="static" programID="0" offset="0">
        <phase duration="37" state="gGGGGgrrrrG"/>
        <phase duration="5"  state="gGGGGgrrrrr"/>
        <phase duration="3"  state="yyyyyyrrrrr"/>
        <phase duration="37" state="rrrrrrggGGr"/>
        <phase duration="5"  state="rrrrrrggrrr"/>
        <phase duration="3"  state="rrrrrryyrrr"/>
    </tlLogic>
    <tlLogic id="4" type="static" programID="0" offset="0">
        <phase duration="37" state="gGGgrrrgGGgrrrrGrG"/>
        <phase duration="5"  state="gGGgrrrgGGgrrrrrrr"/>
        <phase duration="3"  state="yyyyrrryyyyrrrrrrr"/>
        <phase duration="37" state="rrrrgGgrrrrgGgGrGr"/>
        <phase duration="5"  state="rrrrgGgrrrrgGgrrrr"/>
        <phase duration="3"  state="rrrryyyrrrryyyrrrr"/>
    </tlLogic>
    <tlLogic id="441" type="static" programID="0" offset="0">
        <phase duration="33" state="GgrrgGGrGr"/>
        <phase duration="5"  state="GgrrgGGrrr"/>
        <phase duration="3"  state="Ggrryyyrrr"/>
        <phase duration="6"  state="GGrrrrrrrr"/>
        <phase duration="3"  state="yyrrrrrrrr"/>
        <phase duration="32" state="rrggrrrGrG"/>
        <phase duration="5"  state="rrggrrrrrr"/>
        <phase duration="3"  state="rryyrrrrrr"/>
    </tlLogic>
    <tlLogic id="45" type="static" programID="0" offset="0">
        <phase duration="33" state="rrgGGgGrr"/>
        <phase duration="5"  state="rrgGGgrrr"/>
        <phase duration="3"  state="rryyGgrrr"/>
        <phase duration="6"  state="rrrrGGrrr"/>
        <phase duration="3"  state="rrrryyrrr"/>
        <phase duration="32" state="ggrrrrrGG"/>
        <phase duration="5"  state="ggrrrrrrr"/>
        <phase duration="3"  state="yyrrrrrrr"/>
    </tlLogic>
    <tlLogic id="457" type="static" programID="0" offset="0">
        <phase duration="33" state="rrgGGGgGrr"/>
        <phase duration="5"  state="rrgGGGgrrr"/>
        <phase duration="3"  state="rryyyGgrrr"/>
        <phase duration="6"  state="rrrrrGGrrr"/>
        <phase duration="3"  state="rrrrryyrrr"/>
        <phase duration="32" state="ggrrrrrrGG"/>
        <phase duration="5"  state="ggrrrrrrrr"/>
        <phase duration="3"  state="yyrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="500" type="static" programID="0" offset="0">
        <phase duration="23" state="rrrgGgrrrGGgGrrr"/>
        <phase duration="5"  state="rrrgGgrrrGGgrrrr"/>
        <phase duration="3"  state="rrryygrrryygrrrr"/>
        <phase duration="6"  state="rrrrrGrrrrrGrrrr"/>
        <phase duration="3"  state="rrrrryrrrrryrrrr"/>
        <phase duration="23" state="gGgrrrgGgrrrrGrr"/>
        <phase duration="5"  state="gGgrrrgGgrrrrrrr"/>
        <phase duration="3"  state="gygrrryygrrrrrrr"/>
        <phase duration="6"  state="grGrrrrrGrrrrrrr"/>
        <phase duration="3"  state="yryrrrrryrrrrrrr"/>
        <phase duration="5"  state="rrrrrrrrrrrrGGGG"/>
        <phase duration="5"  state="rrrrrrrrrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="514" type="static" programID="0" offset="0">
        <phase duration="33" state="rrrgGgrrrrgGGgGrGr"/>
        <phase duration="5"  state="rrrgGgrrrrgGGgrrrr"/>
        <phase duration="3"  state="rrryygrrrryyygrrrr"/>
        <phase duration="6"  state="rrrrrGrrrrrrrGrrrr"/>
        <phase duration="3"  state="rrrrryrrrrrrryrrrr"/>
        <phase duration="32" state="gGgrrrgGGgrrrrrGrG"/>
        <phase duration="5"  state="gGgrrrgGGgrrrrrrrr"/>
        <phase duration="3"  state="yyyrrryyyyrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="605" type="static" programID="0" offset="0">
        <phase duration="37" state="rrrrgGGgrrrgGGgGrGr"/>
        <phase duration="5"  state="rrrrgGGgrrrgGGgrrrr"/>
        <phase duration="3"  state="rrrryyyyrrryyyyrrrr"/>
        <phase duration="37" state="gGGgrrrrgGgrrrrrGrG"/>
        <phase duration="5"  state="gGGgrrrrgGgrrrrrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="735" type="static" programID="0" offset="0">
        <phase duration="24" state="GGggrrrrrrGGGrrrr"/>
        <phase duration="3"  state="GGggrrrrrryyyrrrr"/>
        <phase duration="6"  state="GGGGrrrrrrrrrrrrr"/>
        <phase duration="3"  state="yyyyrrrrrrrrrrrrr"/>
        <phase duration="19" state="rrrrrrrgGgrrrrGrG"/>
        <phase duration="5"  state="rrrrrrrgGgrrrrrrr"/>
        <phase duration="3"  state="rrrrrrryyyrrrrrrr"/>
        <phase duration="19" state="rrrrgGgrrrrrrGrGr"/>
        <phase duration="5"  state="rrrrgGgrrrrrrrrrr"/>
        <phase duration="3"  state="rrrryyyrrrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="882" type="static" programID="0" offset="0">
        <phase duration="37" state="rrrrgGGgrrrrgGGgGrGr"/>
        <phase duration="5"  state="rrrrgGGgrrrrgGGgrrrr"/>
        <phase duration="3"  state="rrrryyyyrrrryyyyrrrr"/>
        <phase duration="37" state="gGGgrrrrgGGgrrrrrGrG"/>
        <phase duration="5"  state="gGGgrrrrgGGgrrrrrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="923" type="static" programID="0" offset="0">
        <phase duration="13" state="rrrrGGgrrrrrrrrGr"/>
        <phase duration="5"  state="rrrrGGgrrrrrrrrrr"/>
        <phase duration="3"  state="rrrryyyrrrrrrrrrr"/>
        <phase duration="15" state="rrrrrrrgGgrrrrGrG"/>
        <phase duration="5"  state="rrrrrrrgGgrrrrrrr"/>
        <phase duration="3"  state="rrrrrrryyyrrrrrrr"/>
        <phase duration="15" state="gGGGrrrrrrrrrrrrG"/>
        <phase duration="5"  state="gGGGrrrrrrrrrrrrr"/>
        <phase duration="3"  state="yyyyrrrrrrrrrrrrr"/>
        <phase duration="15" state="rrrrrrrrrrgGgGrGr"/>
        <phase duration="5"  state="rrrrrrrrrrgGgrrrr"/>
        <phase duration="3"  state="rrrrrrrrrryyyrrrr"/>
    </tlLogic>
    <tlLogic id="927" type="static" programID="0" offset="0">
        <phase duration="28" state="gGgrrrgGGgrrrrGrG"/>
        <phase duration="5"  state="gGgrrrgGGgrrrrrrr"/>
        <phase duration="3"  state="yygrrryyygrrrrrrr"/>
        <phase duration="6"  state="rrGrrrrrrGrrrrrrr"/>
        <phase duration="3"  state="rryrrrrrryrrrrrrr"/>
        <phase duration="28" state="rrrgGgrrrrgGgGrGr"/>
        <phase duration="5"  state="rrrgGgrrrrgGgrrrr"/>
        <phase duration="3"  state="rrryygrrrryygrrrr"/>
        <phase duration="6"  state="rrrrrGrrrrrrGrrrr"/>
        <phase duration="3"  state="rrrrryrrrrrryrrrr"/>
    </tlLogic>
    <tlLogic id="941" type="static" programID="0" offset="0">
        <phase duration="33" state="GGggrrgGrrr"/>
        <phase duration="3"  state="yyggrrgyrrr"/>
        <phase duration="6"  state="rrGGrrgrrrr"/>
        <phase duration="3"  state="rryyrryrrrr"/>
        <phase duration="27" state="rrrrGgrrrrG"/>
        <phase duration="5"  state="rrrrGgrrrrr"/>
        <phase duration="3"  state="rrrryyrrrrr"/>
        <phase duration="5"  state="rrrrrrrrGGG"/>
        <phase duration="5"  state="rrrrrrrrrrr"/>
    </tlLogic>

    <junction id="1" type="traffic_light" x="592.28" y="242.42" incLanes="-23_0 -23_1 -23_2 -5_0 -5_1 -5_2 -41_0 -41_1 -3_0 -3_1 :1_w1_0 :1_w2_0 :1_w3_0 :1_w0_0" intLanes=":1_15_0 :1_1_0 :1_1_1 :1_16_0 :1_17_0 :1_5_0 :1_5_1 :1_18_0 :1_19_0 :1_9_0 :1_20_0 :1_21_0 :1_12_0 :1_12_1 :1_22_0 :1_c0_0 :1_c1_0 :1_c2_0 :1_c3_0" shape="597.22,257.66 606.04,247.31 603.18,244.61 601.41,242.26 600.43,239.96 599.93,237.39 599.62,234.26 599.20,230.24 582.53,232.36 582.46,233.40 582.24,233.71 581.90,233.88 581.44,233.91 580.86,233.80 577.17,246.89 579.23,247.60 580.81,248.45 581.92,249.42 582.54,250.52 582.68,251.76 582.34,253.12 594.95,258.22 595.54,257.34 595.89,257.15 596.29,257.15 596.74,257.32">
        <request index="0"  response="1001000000001100000" foes="1001000000001100000" cont="1"/>
        <request index="1"  response="0101100110000000000" foes="0101111110011100000" cont="0"/>
        <request index="2"  response="0101100010010000000" foes="0101111110011100000" cont="0"/>
        <request index="3"  response="0011100000011100000" foes="0011111001011100000" cont="1"/>
        <request index="4"  response="0011100000000000000" foes="0011100001000000000" cont="1"/>
        <request index="5"  response="1010100000000001111" foes="1010100011000001111" cont="0"/>
        <request index="6"  response="1010100010000001110" foes="1010100011000001111" cont="0"/>
        <request index="7"  response="0110000010000001110" foes="0110011011000001110" cont="1"/>
        <request index="8"  response="0110011000000000000" foes="0110011000000000000" cont="1"/>
        <request index="9"  response="0101100000011111000" foes="0101111000011111000" cont="0"/>
        <request index="10" response="1100111000011100110" foes="1100111000011100110" cont="1"/>
        <request index="11" response="1100000000000000110" foes="1100000000000000110" cont="1"/>
        <request index="12" response="1010000011110001110" foes="1010000011110001110" cont="0"/>
        <request index="13" response="1010000011010001110" foes="1010000011110001110" cont="0"/>
        <request index="14" response="1001000011001111110" foes="1001000011001111110" cont="1"/>
        <request index="15" response="0000000000000000000" foes="0000100001000011111" cont="0"/>
        <request index="16" response="0000000000000000000" foes="0000011000111111000" cont="0"/>
        <request index="17" response="0000000000000000000" foes="0000000111110000110" cont="0"/>
        <request index="18" response="0000000000000000000" foes="0000111110001100001" cont="0"/>
    </junction>
    <junction id="102" type="priority_stop" x="608.73" y="409.74" incLanes="115_0 115_1 103_0 103_1 :102_w1_0" intLanes=":102_0_0 :102_1_0 :102_c0_0" shape="617.63,406.29 609.19,400.21 600.21,405.44 602.93,409.31 605.73,411.68 608.59,412.57 611.53,411.97 614.54,409.87">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="100" foes="100" cont="0"/>
        <request index="2" response="001" foes="011" cont="0"/>
    </junction>
    <junction id="1026" type="dead_end" x="942.49" y="682.97" incLanes="1027_0 1027_1 1027_2" intLanes="" shape="942.49,682.97 948.25,676.86 942.49,682.97"/>
    <junction id="111" type="priority_stop" x="713.68" y="138.06" incLanes="-415_0 -415_1 -415_2 -423_0 -423_1 112_0 112_1 :111_w1_0 :111_w2_0 :111_w0_0" intLanes=":111_6_0 :111_1_0 :111_2_0 :111_3_0 :111_4_0 :111_5_0 :111_c0_0 :111_c1_0 :111_c2_0" shape="706.27,144.50 719.67,142.19 719.62,141.01 719.71,140.50 719.90,140.06 720.17,139.66 720.52,139.33 714.13,131.12 711.12,132.82 709.86,132.99 708.51,132.91 706.90,132.73 704.84,132.58 704.51,142.98 705.37,143.17 705.70,143.38 705.96,143.68 706.15,144.05">
        <request index="0" response="100000000" foes="101001000" cont="1"/>
        <request index="1" response="010000000" foes="011111000" cont="0"/>
        <request index="2" response="001000000" foes="011100000" cont="0"/>
        <request index="3" response="000000011" foes="110100011" cont="0"/>
        <request index="4" response="000000010" foes="110000010" cont="0"/>
        <request index="5" response="001001110" foes="101001110" cont="0"/>
        <request index="6" response="000000011" foes="000100111" cont="0"/>
        <request index="7" response="000011100" foes="000011110" cont="0"/>
        <request index="8" response="000111000" foes="000111001" cont="0"/>
    </junction>
    <junction id="113" type="dead_end" x="565.57" y="0.00" incLanes="114_0 114_1 114_2" intLanes="" shape="565.57,0.00 557.21,0.81 565.57,0.00"/>
    <junction id="116" type="traffic_light" x="762.48" y="317.81" incLanes="-243_0 -243_1 -249_0 -249_1 -249_2 -279_0 -279_1 117_0 117_1 117_2 :116_w1_0 :116_w2_0 :116_w3_0 :116_w0_0" intLanes=":116_14_0 :116_1_0 :116_1_1 :116_15_0 :116_16_0 :116_17_0 :116_17_1 :116_18_0 :116_19_0 :116_9_0 :116_20_0 :116_21_0 :116_22_0 :116_13_0 :116_c0_0 :116_c1_0 :116_c2_0 :116_c3_0" shape="765.82,328.65 773.25,321.37 773.07,319.91 773.55,318.80 774.41,317.43 775.64,315.81 777.25,313.93 764.75,302.71 763.93,303.32 763.59,303.35 763.28,303.19 763.01,302.84 762.78,302.30 749.88,306.61 750.10,307.92 749.97,308.37 749.69,308.69 749.26,308.87 748.67,308.91 748.07,325.70 752.07,325.59 755.27,325.18 757.96,324.89 760.42,325.10 762.95,326.22">
        <request index="0"  response="100100000001100000" foes="100100000001100000" cont="1"/>
        <request index="1"  response="010111100011100000" foes="010111110011100000" cont="0"/>
        <request index="2"  response="010111100011100000" foes="010111110011100000" cont="0"/>
        <request index="3"  response="001111001011100000" foes="001111001011100000" cont="1"/>
        <request index="4"  response="001100000000000000" foes="001110001000000000" cont="1"/>
        <request index="5"  response="101000000000001001" foes="101010011000001111" cont="1"/>
        <request index="6"  response="101000010000001000" foes="101010011000001111" cont="1"/>
        <request index="7"  response="011001010000001000" foes="011001011000001110" cont="1"/>
        <request index="8"  response="011000000000000000" foes="011000000000000000" cont="1"/>
        <request index="9"  response="010111000011110000" foes="010111000011111000" cont="0"/>
        <request index="10" response="110011000011100110" foes="110011000011100110" cont="1"/>
        <request index="11" response="110000000000000000" foes="110000000000000110" cont="1"/>
        <request index="12" response="101000010000001000" foes="101000011010001110" cont="1"/>
        <request index="13" response="100100010001111000" foes="100100011001111110" cont="0"/>
        <request index="14" response="000000000000000000" foes="000010001000011111" cont="0"/>
        <request index="15" response="000000000000000000" foes="000001000111111000" cont="0"/>
        <request index="16" response="000000000000000000" foes="000000111110000110" cont="0"/>
        <request index="17" response="000000000000000000" foes="000011110001100001" cont="0"/>
    </junction>
    <junction id="119" type="traffic_light" x="266.64" y="246.41" incLanes="-298_0 -298_1 -298_2 120_0 120_1 -282_0 -282_1 -282_2 -294_0 -294_1 -294_2 :119_w1_0 :119_w2_0 :119_w3_0 :119_w0_0" intLanes=":119_14_0 :119_1_0 :119_15_0 :119_16_0 :119_4_0 :119_4_1 :119_17_0 :119_18_0 :119_8_0 :119_19_0 :119_20_0 :119_11_0 :119_11_1 :119_21_0 :119_c0_0 :119_c1_0 :119_c2_0 :119_c3_0" shape="261.11,258.75 274.29,255.40 274.07,253.54 274.22,252.90 274.55,252.45 275.06,252.20 275.74,252.15 276.54,238.58 275.41,238.28 275.00,237.97 274.70,237.55 274.50,237.03 274.40,236.39 260.83,237.28 260.15,238.60 259.23,239.25 257.93,239.89 256.24,240.53 254.17,241.17 258.69,257.35 259.81,257.27 260.26,257.43 260.62,257.73 260.90,258.17">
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
    <junction id="123" type="traffic_light" x="377.27" y="348.70" incLanes="-299_0 -299_1 -299_2 124_0 124_1 -300_0 -300_1 -310_0 -310_1 -310_2 :123_w1_0 :123_w2_0 :123_w3_0 :123_w0_0" intLanes=":123_14_0 :123_1_0 :123_1_1 :123_15_0 :123_16_0 :123_5_0 :123_5_1 :123_17_0 :123_18_0 :123_9_0 :123_19_0 :123_20_0 :123_12_0 :123_21_0 :123_c0_0 :123_c1_0 :123_c2_0 :123_c3_0" shape="380.99,362.47 389.52,351.87 387.36,350.00 385.59,348.17 384.21,346.38 383.23,344.63 382.63,342.92 382.43,341.26 372.03,341.32 370.81,342.39 369.28,342.72 367.14,342.92 364.39,343.00 361.03,342.94 360.56,356.53 361.55,356.76 361.79,357.01 361.87,357.35 361.77,357.78 361.51,358.30 375.82,367.10 376.97,365.34 378.00,363.97 378.92,363.00 379.73,362.43 380.42,362.25">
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
    <junction id="1235" type="dead_end" x="1079.78" y="484.50" incLanes="1236_0 1236_1" intLanes="" shape="1079.78,484.50 1080.10,479.31 1079.78,484.50"/>
    <junction id="1249" type="dead_end" x="921.92" y="535.66" incLanes="1250_0 1250_1 1250_2" intLanes="" shape="921.92,535.66 927.21,542.18 921.92,535.66"/>
    <junction id="1262" type="dead_end" x="159.56" y="367.85" incLanes="1263_0 1263_1 1263_2" intLanes="" shape="159.56,367.85 167.62,370.20 159.56,367.85"/>
    <junction id="137" type="priority_stop" x="474.29" y="426.72" incLanes="-597_0 -597_1 -597_2 138_0 138_1 299_0 299_1 :137_w1_0 :137_w2_0 :137_w0_0" intLanes=":137_0_0 :137_0_1 :137_7_0 :137_3_0 :137_4_0 :137_8_0 :137_6_0 :137_c0_0 :137_c1_0 :137_c2_0" shape="470.58,435.87 484.13,425.94 483.63,424.91 483.58,424.40 483.67,423.89 483.88,423.39 484.23,422.89 476.22,416.25 474.57,417.90 473.85,418.35 473.18,418.56 472.58,418.52 472.05,418.24 463.52,428.84 465.19,430.17 466.42,431.16 467.40,432.02 468.31,432.96 469.31,434.17">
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
    <junction id="2" type="priority_stop" x="559.07" y="324.52" incLanes="-103_0 -103_1 3_0 3_1 3_2 -138_0 -138_1 :2_w1_0 :2_w2_0 :2_w0_0" intLanes=":2_0_0 :2_1_0 :2_6_0 :2_3_0 :2_4_0 :2_7_0 :2_c0_0 :2_c1_0 :2_c2_0" shape="559.33,335.29 568.32,330.06 567.63,328.41 567.50,327.58 567.50,326.75 567.64,325.91 567.91,325.07 555.30,319.97 554.39,322.01 553.55,323.44 552.69,324.53 551.72,325.54 550.54,326.76 549.04,328.46 557.05,335.10 557.87,334.44 558.26,334.38 558.63,334.50 558.99,334.81">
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
    <junction id="22" type="priority_stop" x="677.22" y="314.77" incLanes="-117_0 -117_1 -117_2 23_0 23_1 -115_0 -115_1 :22_w1_0 :22_w2_0 :22_w0_0" intLanes=":22_8_0 :22_1_0 :22_1_1 :22_3_0 :22_3_1 :22_9_0 :22_6_0 :22_7_0 :22_c0_0 :22_c1_0 :22_c2_0" shape="679.25,323.25 679.85,306.46 677.51,306.52 676.66,306.52 675.87,306.36 675.02,305.96 674.00,305.20 665.19,315.55 666.82,317.19 667.29,317.90 667.53,318.53 667.55,319.10 667.33,319.59 675.77,325.68 676.95,324.30 677.53,323.82 678.11,323.49 678.68,323.30">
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
    <junction id="242" type="traffic_light" x="812.91" y="369.28" incLanes="-932_0 -932_1 -932_2 -455_0 -455_1 243_0 243_1 -501_0 -501_1 :242_w1_0 :242_w2_0 :242_w3_0 :242_w0_0" intLanes=":242_14_0 :242_1_0 :242_15_0 :242_16_0 :242_4_0 :242_4_1 :242_17_0 :242_18_0 :242_8_0 :242_19_0 :242_20_0 :242_11_0 :242_11_1 :242_21_0 :242_c0_0 :242_c1_0 :242_c2_0 :242_c3_0" shape="818.89,380.87 824.12,368.31 823.21,367.72 823.04,367.37 823.05,366.99 823.25,366.57 823.64,366.12 814.18,356.36 812.13,358.03 811.27,358.48 810.52,358.66 809.89,358.58 809.37,358.23 801.94,365.51 803.30,367.14 804.25,368.82 804.79,370.54 804.91,372.32 804.62,374.15 803.91,376.03 816.18,381.90 816.86,380.99 817.29,380.74 817.77,380.64 818.30,380.68">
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
    <junction id="248" type="traffic_light" x="837.29" y="234.46" incLanes="-442_0 -442_1 -621_0 -621_1 542_0 542_1 542_2 249_0 249_1 249_2 :248_w1_0 :248_w2_0 :248_w3_0 :248_w0_0" intLanes=":248_15_0 :248_1_0 :248_16_0 :248_17_0 :248_4_0 :248_4_1 :248_18_0 :248_19_0 :248_8_0 :248_8_1 :248_20_0 :248_21_0 :248_12_0 :248_12_1 :248_22_0 :248_c0_0 :248_c1_0 :248_c2_0 :248_c3_0" shape="838.74,248.23 850.74,241.84 849.70,239.44 849.54,238.57 849.61,237.90 849.91,237.46 850.45,237.22 847.88,223.87 844.23,224.24 842.80,224.10 841.63,223.74 840.73,223.17 840.08,222.38 828.26,229.10 828.22,230.72 827.68,231.88 826.79,233.27 825.55,234.89 823.96,236.74 836.46,247.96 837.31,247.33 837.70,247.28 838.07,247.42 838.41,247.74">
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
    <junction id="278" type="priority_stop" x="725.74" y="207.94" incLanes="279_0 279_1 279_2 -533_0 -533_1 415_0 415_1 :278_w1_0 :278_w2_0 :278_w0_0" intLanes=":278_0_0 :278_0_1 :278_7_0 :278_3_0 :278_4_0 :278_8_0 :278_6_0 :278_c0_0 :278_c1_0 :278_c2_0" shape="719.76,216.55 732.66,212.24 732.80,210.90 733.30,210.18 734.08,209.42 735.15,208.62 736.49,207.79 731.34,198.76 730.34,199.09 729.95,199.01 729.64,198.76 729.42,198.35 729.26,197.78 715.86,200.09 716.46,203.65 716.92,206.28 717.35,208.44 717.88,210.57 718.64,213.12">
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
    <junction id="281" type="dead_end" x="262.02" y="175.54" incLanes="282_0 282_1" intLanes="" shape="262.02,175.54 256.83,175.88 262.02,175.54"/>
    <junction id="293" type="traffic_light" x="188.59" y="268.19" incLanes="294_0 294_1 294_2 -753_0 -753_1 -753_2 -1263_0 -1263_1 :293_w1_0 :293_w2_0 :293_w0_0" intLanes=":293_8_0 :293_1_0 :293_1_1 :293_3_0 :293_3_1 :293_9_0 :293_10_0 :293_11_0 :293_c0_0 :293_c1_0 :293_c2_0" shape="197.27,274.49 192.76,258.31 190.59,258.87 188.94,259.18 187.55,259.27 186.16,259.15 184.49,258.87 182.27,258.44 179.13,274.94 180.16,275.36 180.47,275.70 180.63,276.13 180.66,276.64 180.54,277.24 193.60,281.04 194.78,277.64 195.39,276.39 196.01,275.45 196.64,274.82">
        <request index="0"  response="10100000000" foes="10100000000" cont="1"/>
        <request index="1"  response="01111000000" foes="01111100000" cont="0"/>
        <request index="2"  response="01110000000" foes="01111100000" cont="0"/>
        <request index="3"  response="01100000000" foes="01110000000" cont="0"/>
        <request index="4"  response="01110000000" foes="01110000000" cont="0"/>
        <request index="5"  response="11010000110" foes="11010000110" cont="1"/>
        <request index="6"  response="11000000110" foes="11000000110" cont="1"/>
        <request index="7"  response="10100111110" foes="10100111110" cont="1"/>
        <request index="8"  response="00000000000" foes="00010011111" cont="0"/>
        <request index="9"  response="00000000000" foes="00001111110" cont="0"/>
        <request index="10" response="00000000000" foes="00011100001" cont="0"/>
    </junction>
    <junction id="297" type="priority_stop" x="291.87" y="345.75" incLanes="300_0 300_1 300_2 298_0 298_1 -493_0 -493_1 :297_w1_0 :297_w2_0 :297_w0_0" intLanes=":297_7_0 :297_7_1 :297_2_0 :297_3_0 :297_4_0 :297_5_0 :297_6_0 :297_c0_0 :297_c1_0 :297_c2_0" shape="297.78,354.36 298.25,340.77 296.93,340.56 296.43,340.34 296.04,340.05 295.76,339.68 295.58,339.23 282.40,342.58 283.13,345.96 283.30,347.26 283.35,348.31 283.26,349.11 283.05,349.66 294.39,357.16 295.61,355.58 296.18,355.03 296.74,354.65 297.27,354.42">
        <request index="0" response="1000000000" foes="1010010000" cont="1"/>
        <request index="1" response="1000000000" foes="1010010000" cont="1"/>
        <request index="2" response="0100000000" foes="0111010000" cont="0"/>
        <request index="3" response="0010000000" foes="0111000000" cont="0"/>
        <request index="4" response="1000000111" foes="1101000111" cont="0"/>
        <request index="5" response="0100000000" foes="1100000000" cont="0"/>
        <request index="6" response="0010011100" foes="1010011100" cont="0"/>
        <request index="7" response="0000000111" foes="0001001111" cont="0"/>
        <request index="8" response="0000011000" foes="0000111100" cont="0"/>
        <request index="9" response="0001100000" foes="0001110011" cont="0"/>
    </junction>
    <junction id="309" type="dead_end" x="318.38" y="444.51" incLanes="310_0 310_1 310_2" intLanes="" shape="318.38,444.51 325.54,448.91 318.38,444.51"/>
    <junction id="4" type="traffic_light" x="578.48" y="133.87" incLanes="5_0 5_1 5_2 -112_0 -112_1 -114_0 -114_1 -114_2 -57_0 -57_1 :4_w1_0 :4_w2_0 :4_w3_0 :4_w0_0" intLanes=":4_14_0 :4_1_0 :4_1_1 :4_15_0 :4_16_0 :4_5_0 :4_17_0 :4_18_0 :4_8_0 :4_8_1 :4_19_0 :4_20_0 :4_12_0 :4_21_0 :4_c0_0 :4_c1_0 :4_c2_0 :4_c3_0" shape="571.23,143.46 587.90,141.34 587.98,140.25 588.21,139.87 588.56,139.60 589.04,139.45 589.64,139.42 589.97,129.02 587.94,128.24 587.16,127.31 586.55,126.02 586.10,124.38 585.81,122.37 569.09,123.99 568.98,125.03 568.75,125.35 568.40,125.52 567.93,125.56 567.35,125.45 564.62,135.49 567.93,137.07 569.17,138.27 570.14,139.73 570.82,141.46">
        <request index="0"  response="100100000000000000" foes="100100010000100000" cont="1"/>
        <request index="1"  response="010110100000000000" foes="010111110001100000" cont="0"/>
        <request index="2"  response="010110000001000000" foes="010111110001100000" cont="0"/>
        <request index="3"  response="001110001111000000" foes="001111001111100000" cont="1"/>
        <request index="4"  response="001100001100000000" foes="001100001100000000" cont="1"/>
        <request index="5"  response="101000011100001111" foes="101010011100001111" cont="0"/>
        <request index="6"  response="011001011100001110" foes="011001011100001110" cont="1"/>
        <request index="7"  response="011000000000000000" foes="011001000000001000" cont="1"/>
        <request index="8"  response="010100000001010000" foes="010111000001111000" cont="0"/>
        <request index="9"  response="010110000001000000" foes="010111000001111000" cont="0"/>
        <request index="10" response="110010000001000111" foes="110011000001100111" cont="1"/>
        <request index="11" response="110000000000000110" foes="110000000000000110" cont="1"/>
        <request index="12" response="101000011110001110" foes="101000011111001110" cont="0"/>
        <request index="13" response="100100011100101110" foes="100100011100101110" cont="1"/>
        <request index="14" response="000000000000000000" foes="000010001100011111" cont="0"/>
        <request index="15" response="000000000000000000" foes="000001000011111000" cont="0"/>
        <request index="16" response="000000000000000000" foes="000000111111000110" cont="0"/>
        <request index="17" response="000000000000000000" foes="000011110000100001" cont="0"/>
    </junction>
    <junction id="40" type="priority_stop" x="512.80" y="220.01" incLanes="41_0 41_1 41_2 -46_0 -46_1 -93_0 -93_1 :40_w1_0 :40_w2_0 :40_w0_0" intLanes=":40_7_0 :40_1_0 :40_1_1 :40_3_0 :40_8_0 :40_5_0 :40_6_0 :40_c0_0 :40_c1_0 :40_c2_0" shape="522.13,231.37 525.82,218.28 522.44,217.35 519.93,216.68 517.86,216.11 515.82,215.48 513.38,214.61 510.11,213.34 505.08,225.98 506.06,226.92 506.36,227.74 506.53,228.77 506.57,230.04 506.48,231.53 520.02,232.82 520.34,231.77 520.64,231.46 521.04,231.29 521.54,231.26">
        <request index="0" response="1000000000" foes="1010000000" cont="1"/>
        <request index="1" response="0000000000" foes="0111110000" cont="0"/>
        <request index="2" response="0000000000" foes="0111110000" cont="0"/>
        <request index="3" response="0000000000" foes="0111000000" cont="0"/>
        <request index="4" response="1000000110" foes="1101000110" cont="1"/>
        <request index="5" response="0100000110" foes="1100000110" cont="0"/>
        <request index="6" response="0010011110" foes="1010011110" cont="0"/>
        <request index="7" response="0000001111" foes="0001001111" cont="0"/>
        <request index="8" response="0000011110" foes="0000111110" cont="0"/>
        <request index="9" response="0001100000" foes="0001110001" cont="0"/>
    </junction>
    <junction id="422" type="priority_stop" x="779.59" y="86.79" incLanes="-515_0 -515_1 423_0 423_1 :422_w1_0" intLanes=":422_0_0 :422_1_0 :422_c0_0" shape="776.41,95.85 786.52,93.44 785.02,88.92 783.02,85.81 780.52,84.13 777.52,83.88 774.02,85.05 770.02,87.65">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="100" foes="100" cont="0"/>
        <request index="2" response="001" foes="011" cont="0"/>
    </junction>
    <junction id="441" type="traffic_light" x="876.37" y="307.79" incLanes="-458_0 -458_1 -458_2 442_0 442_1 442_2 455_0 455_1 455_2 :441_w1_0 :441_w2_0 :441_w0_0" intLanes=":441_0_0 :441_7_0 :441_8_0 :441_9_0 :441_10_0 :441_5_0 :441_5_1 :441_c0_0 :441_c1_0 :441_c2_0" shape="890.41,308.51 881.08,294.54 880.05,294.96 879.60,294.93 879.19,294.74 878.81,294.40 878.48,293.89 866.48,300.28 867.37,302.41 867.54,303.30 867.52,304.06 867.32,304.71 866.94,305.23 876.40,315.00 878.92,312.95 881.07,311.88 883.08,311.35 885.16,310.91 887.53,310.11">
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
    <junction id="45" type="traffic_light" x="434.96" y="189.04" incLanes="46_0 46_1 46_2 -52_0 -52_1 -52_2 -54_0 -54_1 -54_2 :45_w1_0 :45_w2_0 :45_w0_0" intLanes=":45_6_0 :45_7_0 :45_8_0 :45_3_0 :45_4_0 :45_9_0 :45_c0_0 :45_c1_0 :45_c2_0" shape="442.72,201.17 447.75,188.53 446.84,187.94 446.64,187.56 446.59,187.14 446.72,186.66 447.01,186.13 435.70,178.58 433.47,181.48 431.48,183.33 429.57,184.61 427.58,185.82 425.34,187.46 422.68,190.04 432.72,199.20 434.43,198.77 435.90,198.96 437.77,199.42 440.04,200.16">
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
    <junction id="457" type="traffic_light" x="961.01" y="251.26" incLanes="-606_0 -606_1 -606_2 -742_0 -742_1 -742_2 458_0 458_1 458_2 :457_w1_0 :457_w2_0 :457_w0_0" intLanes=":457_7_0 :457_8_0 :457_9_0 :457_3_0 :457_3_1 :457_5_0 :457_10_0 :457_c0_0 :457_c1_0 :457_c2_0" shape="960.29,263.86 970.94,255.41 970.42,253.51 970.58,252.16 971.02,250.53 971.73,248.64 972.73,246.47 960.52,240.47 958.91,243.19 957.32,244.88 955.61,245.95 953.66,246.81 951.34,247.86 948.51,249.51 957.84,263.48 958.73,263.11 959.15,263.11 959.55,263.23 959.93,263.49">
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
    <junction id="492" type="dead_end" x="218.29" y="456.93" incLanes="493_0 493_1 493_2" intLanes="" shape="218.29,456.93 225.29,461.57 218.29,456.93"/>
    <junction id="500" type="traffic_light" x="777.89" y="442.42" incLanes="-523_0 -523_1 -523_2 -529_0 -529_1 -529_2 501_0 501_1 501_2 -519_0 -519_1 -519_2 :500_w1_0 :500_w2_0 :500_w3_0 :500_w0_0" intLanes=":500_12_0 :500_1_0 :500_13_0 :500_14_0 :500_4_0 :500_15_0 :500_16_0 :500_17_0 :500_8_0 :500_18_0 :500_10_0 :500_19_0 :500_c0_0 :500_c1_0 :500_c2_0 :500_c3_0" shape="772.32,455.86 785.59,452.85 786.05,451.77 786.84,451.40 788.01,451.14 789.56,451.00 791.49,450.97 791.63,437.37 790.62,437.15 790.35,436.90 790.24,436.55 790.29,436.09 790.50,435.54 778.23,429.67 776.48,432.74 774.73,434.70 772.80,435.90 770.53,436.74 767.74,437.58 764.26,438.81 769.30,451.44 770.46,451.60 770.98,452.18 771.47,453.07 771.91,454.30">
        <request index="0"  response="1001000100010000" foes="1001000100010000" cont="1"/>
        <request index="1"  response="0101111000110000" foes="0101111100110000" cont="0"/>
        <request index="2"  response="0011110011110000" foes="0011110011110000" cont="1"/>
        <request index="3"  response="0011000010000000" foes="0011100010000000" cont="1"/>
        <request index="4"  response="1010000010000101" foes="1010100110000111" cont="0"/>
        <request index="5"  response="0110011010000100" foes="0110011110000110" cont="1"/>
        <request index="6"  response="0110010000000000" foes="0110010000000100" cont="1"/>
        <request index="7"  response="0101110000111000" foes="0101110000111100" cont="1"/>
        <request index="8"  response="1100110000110010" foes="1100110000110011" cont="0"/>
        <request index="9"  response="1100000000000000" foes="1100000000100010" cont="1"/>
        <request index="10" response="1010000011000100" foes="1010000111100110" cont="0"/>
        <request index="11" response="1001000010011100" foes="1001000110011110" cont="1"/>
        <request index="12" response="0000000000000000" foes="0000100010001111" cont="0"/>
        <request index="13" response="0000000000000000" foes="0000010001111100" cont="0"/>
        <request index="14" response="0000000000000000" foes="0000001111100010" cont="0"/>
        <request index="15" response="0000000000000000" foes="0000111100010001" cont="0"/>
    </junction>
    <junction id="51" type="priority_stop" x="488.22" y="109.31" incLanes="57_0 57_1 52_0 52_1 :51_w1_0" intLanes=":51_0_0 :51_0_1 :51_2_0 :51_c0_0" shape="495.17,116.59 497.90,106.55 494.13,105.75 490.79,105.48 487.86,105.77 485.35,106.59 483.25,107.97 481.58,109.89 492.89,117.44 493.51,116.79 493.88,116.61 494.27,116.51 494.70,116.50">
        <request index="0" response="0000" foes="1000" cont="0"/>
        <request index="1" response="0000" foes="1000" cont="0"/>
        <request index="2" response="1000" foes="1000" cont="0"/>
        <request index="3" response="0011" foes="0111" cont="0"/>
    </junction>
    <junction id="514" type="traffic_light" x="798.57" y="166.38" incLanes="-542_0 -542_1 -544_0 -544_1 -544_2 515_0 515_1 533_0 533_1 :514_w1_0 :514_w2_0 :514_w3_0 :514_w0_0" intLanes=":514_14_0 :514_1_0 :514_15_0 :514_16_0 :514_4_0 :514_17_0 :514_18_0 :514_7_0 :514_7_1 :514_19_0 :514_20_0 :514_11_0 :514_11_1 :514_21_0 :514_c0_0 :514_c1_0 :514_c2_0 :514_c3_0" shape="798.82,177.33 810.64,170.61 810.39,169.43 810.57,168.83 810.95,168.22 811.55,167.60 812.34,166.98 802.69,153.23 801.73,153.65 801.35,153.60 801.03,153.38 800.78,152.99 800.59,152.43 790.47,154.84 791.05,157.62 791.34,160.00 791.36,161.97 791.09,163.53 790.55,164.69 789.73,165.44 794.89,174.47 796.10,174.35 796.74,174.69 797.41,175.30 798.10,176.18">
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
    <junction id="518" type="priority_stop" x="667.46" y="486.43" incLanes="-862_0 -862_1 519_0 519_1 729_0 729_1 :518_w1_0 :518_w2_0 :518_w0_0" intLanes=":518_0_0 :518_1_0 :518_7_0 :518_3_0 :518_4_0 :518_4_1 :518_8_0 :518_c0_0 :518_c1_0 :518_c2_0" shape="664.54,494.31 674.44,491.12 674.32,490.12 674.44,489.71 674.68,489.36 675.04,489.06 675.52,488.82 670.48,476.18 666.62,477.88 663.81,479.32 661.49,480.54 659.13,481.56 656.16,482.39 652.03,483.06 653.28,493.38 656.52,493.05 659.22,492.92 661.37,492.98 662.97,493.23 664.03,493.67">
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
    <junction id="522" type="priority_stop" x="797.46" y="528.75" incLanes="987_0 987_1 523_0 523_1 -736_0 -736_1 -736_2 :522_w1_0 :522_w2_0 :522_w0_0" intLanes=":522_0_0 :522_1_0 :522_1_1 :522_3_0 :522_3_1 :522_5_0 :522_9_0 :522_9_1 :522_8_0 :522_c0_0 :522_c1_0 :522_c2_0" shape="798.07,537.97 808.78,529.60 806.65,527.13 804.86,525.38 803.36,523.93 802.11,522.36 801.07,520.25 800.17,517.19 786.91,520.20 787.39,523.56 787.36,524.92 787.14,526.07 786.74,527.02 786.15,527.75 795.36,537.75 796.32,537.17 796.77,537.13 797.22,537.25 797.65,537.53">
        <request index="0"  response="100000000000" foes="101000100000" cont="0"/>
        <request index="1"  response="000111000000" foes="011111100000" cont="0"/>
        <request index="2"  response="000111000000" foes="011111100000" cont="0"/>
        <request index="3"  response="000100000000" foes="011100000000" cont="0"/>
        <request index="4"  response="000100000000" foes="011100000000" cont="0"/>
        <request index="5"  response="100100000111" foes="110100000111" cont="0"/>
        <request index="6"  response="010000000000" foes="110000000110" cont="1"/>
        <request index="7"  response="010000000000" foes="110000000110" cont="1"/>
        <request index="8"  response="001000000000" foes="101000111110" cont="0"/>
        <request index="9"  response="000000011111" foes="000100011111" cont="0"/>
        <request index="10" response="000000111110" foes="000011111110" cont="0"/>
        <request index="11" response="000111000000" foes="000111100001" cont="0"/>
    </junction>
    <junction id="528" type="dead_end" x="899.74" y="443.72" incLanes="529_0 529_1" intLanes="" shape="899.74,443.72 899.80,438.52 899.74,443.72"/>
    <junction id="53" type="priority_stop" x="376.71" y="252.86" incLanes="-124_0 -124_1 54_0 54_1 -120_0 -120_1 -120_2 :53_w1_0 :53_w2_0 :53_w0_0" intLanes=":53_0_0 :53_1_0 :53_1_1 :53_3_0 :53_4_0 :53_8_0 :53_8_1 :53_7_0 :53_c0_0 :53_c1_0 :53_c2_0" shape="371.55,259.52 381.95,259.46 382.00,256.47 382.20,255.41 382.62,254.43 383.34,253.38 384.43,252.12 374.38,242.95 373.44,243.65 372.85,243.88 372.17,244.03 371.42,244.10 370.59,244.09 369.79,257.66 370.76,257.91 371.10,258.18 371.35,258.53 371.50,258.98">
        <request index="0"  response="10000000000" foes="10100010000" cont="0"/>
        <request index="1"  response="00011100000" foes="01111110000" cont="0"/>
        <request index="2"  response="00011100000" foes="01111110000" cont="0"/>
        <request index="3"  response="00010000000" foes="01110000000" cont="0"/>
        <request index="4"  response="10010000111" foes="11010000111" cont="0"/>
        <request index="5"  response="01000000000" foes="11000000110" cont="1"/>
        <request index="6"  response="01000000000" foes="11000000110" cont="1"/>
        <request index="7"  response="00100000000" foes="10100011110" cont="0"/>
        <request index="8"  response="00000001111" foes="00010001111" cont="0"/>
        <request index="9"  response="00000011110" foes="00001111110" cont="0"/>
        <request index="10" response="00011100000" foes="00011110001" cont="0"/>
    </junction>
    <junction id="543" type="dead_end" x="874.22" y="113.29" incLanes="544_0 544_1 544_2" intLanes="" shape="874.22,113.29 869.39,106.41 874.22,113.29"/>
    <junction id="596" type="priority_stop" x="530.17" y="503.02" incLanes="-729_0 -729_1 597_0 597_1 597_2 :596_w1_0" intLanes=":596_0_0 :596_0_1 :596_3_0 :596_c0_0" shape="538.95,507.20 537.70,496.87 536.77,496.84 536.36,496.70 535.98,496.49 535.64,496.21 535.32,495.84 521.77,505.77 524.73,507.36 527.24,507.74 530.45,507.83 534.35,507.65">
        <request index="0" response="0000" foes="1000" cont="0"/>
        <request index="1" response="0000" foes="1000" cont="0"/>
        <request index="2" response="1000" foes="1000" cont="1"/>
        <request index="3" response="0011" foes="0111" cont="0"/>
    </junction>
    <junction id="605" type="traffic_light" x="1014.68" y="318.89" incLanes="-887_0 -887_1 -899_0 -899_1 606_0 606_1 -883_0 -883_1 -883_2 :605_w1_0 :605_w2_0 :605_w3_0 :605_w0_0" intLanes=":605_15_0 :605_1_0 :605_1_1 :605_16_0 :605_17_0 :605_5_0 :605_5_1 :605_18_0 :605_19_0 :605_9_0 :605_20_0 :605_21_0 :605_12_0 :605_12_1 :605_22_0 :605_c0_0 :605_c1_0 :605_c2_0 :605_c3_0" shape="1021.96,326.25 1024.68,316.22 1023.56,315.32 1023.41,314.54 1023.52,313.54 1023.90,312.32 1024.55,310.88 1012.41,304.75 1011.77,305.56 1011.43,305.69 1011.06,305.64 1010.67,305.39 1010.27,304.96 999.61,313.42 1000.93,315.16 1001.93,316.69 1002.62,317.99 1003.00,319.07 1003.07,319.94 1002.82,320.58 1016.16,330.78 1018.52,328.03 1019.54,327.12 1020.45,326.52 1021.26,326.23">
        <request index="0"  response="1001000000001100000" foes="1001000000001100000" cont="1"/>
        <request index="1"  response="0101111100011100000" foes="0101111110011100000" cont="0"/>
        <request index="2"  response="0101111100011100000" foes="0101111110011100000" cont="0"/>
        <request index="3"  response="0011111001011100000" foes="0011111001011100000" cont="1"/>
        <request index="4"  response="0011000000000000000" foes="0011100001000000000" cont="1"/>
        <request index="5"  response="1010000000000001001" foes="1010100011000001111" cont="0"/>
        <request index="6"  response="1010000010000001000" foes="1010100011000001111" cont="0"/>
        <request index="7"  response="0110011010000001000" foes="0110011011000001110" cont="1"/>
        <request index="8"  response="0110011000000000000" foes="0110011000000000000" cont="1"/>
        <request index="9"  response="0101111000011110000" foes="0101111000011111000" cont="0"/>
        <request index="10" response="1100111000011100110" foes="1100111000011100110" cont="1"/>
        <request index="11" response="1100000000000000000" foes="1100000000000000110" cont="1"/>
        <request index="12" response="1010000010100000000" foes="1010000011110001110" cont="0"/>
        <request index="13" response="1010000010000001000" foes="1010000011110001110" cont="0"/>
        <request index="14" response="1001000010001111000" foes="1001000011001111110" cont="1"/>
        <request index="15" response="0000000000000000000" foes="0000100001000011111" cont="0"/>
        <request index="16" response="0000000000000000000" foes="0000011000111111000" cont="0"/>
        <request index="17" response="0000000000000000000" foes="0000000111110000110" cont="0"/>
        <request index="18" response="0000000000000000000" foes="0000111110001100001" cont="0"/>
    </junction>
    <junction id="620" type="dead_end" x="960.17" y="210.82" incLanes="621_0 621_1 621_2" intLanes="" shape="960.17,210.82 958.58,202.57 960.17,210.82"/>
    <junction id="735" type="traffic_light" x="707.77" y="611.40" incLanes="-864_0 -864_1 -864_2 736_0 736_1 862_0 862_1 -874_0 -874_1 -874_2 :735_w1_0 :735_w2_0 :735_w3_0 :735_w0_0" intLanes=":735_0_0 :735_0_1 :735_13_0 :735_14_0 :735_15_0 :735_16_0 :735_17_0 :735_18_0 :735_8_0 :735_19_0 :735_20_0 :735_21_0 :735_12_0 :735_c0_0 :735_c1_0 :735_c2_0 :735_c3_0" shape="708.91,623.01 717.34,612.34 716.92,611.23 717.18,610.47 717.75,609.57 718.63,608.54 719.83,607.36 710.61,597.36 709.73,597.90 709.36,597.90 709.03,597.72 708.76,597.35 708.53,596.81 698.63,600.00 698.91,601.55 698.81,602.08 698.54,602.46 698.12,602.68 697.53,602.75 697.12,619.54 699.79,619.59 701.84,619.66 703.51,619.90 705.08,620.45 706.79,621.44">
        <request index="0"  response="10010000000000000" foes="10010001000100000" cont="0"/>
        <request index="1"  response="10010001000100000" foes="10010001000100000" cont="0"/>
        <request index="2"  response="01011111001100000" foes="01011111001100000" cont="1"/>
        <request index="3"  response="00111100001100000" foes="00111100101100000" cont="1"/>
        <request index="4"  response="00111000100000000" foes="00111000100000000" cont="1"/>
        <request index="5"  response="10101001100001111" foes="10101001100001111" cont="1"/>
        <request index="6"  response="01100111100001100" foes="01100111100001100" cont="1"/>
        <request index="7"  response="01100000000000000" foes="01100000000000000" cont="1"/>
        <request index="8"  response="01011100001111000" foes="01011100001111000" cont="0"/>
        <request index="9"  response="11001100001100111" foes="11001100001100111" cont="1"/>
        <request index="10" response="11000000001000000" foes="11000000001000100" cont="1"/>
        <request index="11" response="10100001001000000" foes="10100001101001100" cont="1"/>
        <request index="12" response="10010001000110000" foes="10010001100111100" cont="0"/>
        <request index="13" response="00000000000000000" foes="00001000100011111" cont="0"/>
        <request index="14" response="00000000000000000" foes="00000100011111000" cont="0"/>
        <request index="15" response="00000000000000000" foes="00000011111000100" cont="0"/>
        <request index="16" response="00000000000000000" foes="00001111000100011" cont="0"/>
    </junction>
    <junction id="741" type="dead_end" x="1021.86" y="127.50" incLanes="742_0 742_1" intLanes="" shape="1021.86,127.50 1017.19,125.21 1021.86,127.50"/>
    <junction id="752" type="priority_stop" x="88.64" y="249.17" incLanes="753_0 753_1 753_2 -907_0 -907_1 -909_0 -909_1 :752_w1_0 :752_w2_0 :752_w0_0" intLanes=":752_7_0 :752_1_0 :752_1_1 :752_8_0 :752_4_0 :752_5_0 :752_6_0 :752_c0_0 :752_c1_0 :752_c2_0" shape="95.61,259.05 98.75,242.54 96.20,242.23 94.12,242.20 92.38,242.15 90.83,241.80 89.33,240.86 87.73,239.05 76.72,247.03 78.73,249.60 80.38,251.54 81.66,253.21 82.56,255.00 83.08,257.29 83.21,260.46 93.60,260.67 93.85,259.60 94.13,259.27 94.51,259.06 95.01,258.99">
        <request index="0" response="1000010000" foes="1010010000" cont="1"/>
        <request index="1" response="0000000000" foes="0111110000" cont="0"/>
        <request index="2" response="0000000000" foes="0111110000" cont="0"/>
        <request index="3" response="0000000000" foes="0110000000" cont="1"/>
        <request index="4" response="0000000110" foes="1101000111" cont="0"/>
        <request index="5" response="0000000110" foes="1100000110" cont="0"/>
        <request index="6" response="0010010110" foes="1010010110" cont="0"/>
        <request index="7" response="0000001111" foes="0001001111" cont="0"/>
        <request index="8" response="0000111110" foes="0000111110" cont="0"/>
        <request index="9" response="0001110000" foes="0001110001" cont="0"/>
    </junction>
    <junction id="863" type="priority_stop" x="789.59" y="676.04" incLanes="-924_0 -924_1 -928_0 -928_1 864_0 864_1 :863_w1_0 :863_w2_0 :863_w0_0" intLanes=":863_0_0 :863_0_1 :863_7_0 :863_3_0 :863_4_0 :863_8_0 :863_6_0 :863_c0_0 :863_c1_0 :863_c2_0" shape="788.30,683.03 799.23,674.94 798.70,673.87 798.63,673.33 798.70,672.80 798.89,672.26 799.22,671.72 788.27,663.66 786.88,665.18 786.23,665.58 785.63,665.76 785.05,665.70 784.51,665.40 776.08,676.07 778.61,677.71 780.77,678.56 782.69,679.07 784.50,679.69 786.32,680.86">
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
    <junction id="873" type="dead_end" x="613.00" y="609.07" incLanes="874_0 874_1 874_2" intLanes="" shape="613.00,609.07 612.79,617.47 613.00,609.07"/>
    <junction id="882" type="traffic_light" x="936.74" y="420.84" incLanes="-942_0 -942_1 -942_2 883_0 883_1 883_2 932_0 932_1 -936_0 -936_1 -936_2 :882_w1_0 :882_w2_0 :882_w3_0 :882_w0_0" intLanes=":882_16_0 :882_1_0 :882_1_1 :882_17_0 :882_18_0 :882_5_0 :882_5_1 :882_19_0 :882_20_0 :882_9_0 :882_9_1 :882_21_0 :882_22_0 :882_13_0 :882_13_1 :882_23_0 :882_c0_0 :882_c1_0 :882_c2_0 :882_c3_0" shape="939.80,436.32 952.02,424.78 949.78,422.10 949.12,421.00 948.77,420.06 948.71,419.29 948.97,418.68 935.62,408.47 933.17,410.94 931.93,411.64 930.67,411.99 929.41,411.98 928.13,411.62 922.90,424.18 923.71,424.98 923.81,425.59 923.69,426.35 923.37,427.26 922.84,428.30 937.44,436.60 938.14,435.80 938.53,435.66 938.93,435.70 939.36,435.92">
        <request index="0"  response="10010000000001100000" foes="10010000000001100000" cont="1"/>
        <request index="1"  response="01011111000011100000" foes="01011111100011100000" cont="0"/>
        <request index="2"  response="01011111000011100000" foes="01011111100011100000" cont="0"/>
        <request index="3"  response="00111110011011100000" foes="00111110011011100000" cont="1"/>
        <request index="4"  response="00110000000000000000" foes="00110000011000000000" cont="1"/>
        <request index="5"  response="10100000000000001001" foes="10101000111000001111" cont="0"/>
        <request index="6"  response="10100000100000001000" foes="10101000111000001111" cont="0"/>
        <request index="7"  response="01100110100000001000" foes="01100110111000001110" cont="1"/>
        <request index="8"  response="01100110000000000000" foes="01100110000000000000" cont="1"/>
        <request index="9"  response="01011110000011110000" foes="01011110000011111000" cont="0"/>
        <request index="10" response="01011110000011110000" foes="01011110000011111000" cont="0"/>
        <request index="11" response="11001110000011100110" foes="11001110000011100110" cont="1"/>
        <request index="12" response="11000000000000000000" foes="11000000000000000110" cont="1"/>
        <request index="13" response="10100000100100000000" foes="10100000111110001110" cont="0"/>
        <request index="14" response="10100000100000001000" foes="10100000111110001110" cont="0"/>
        <request index="15" response="10010000100001101000" foes="10010000111001101110" cont="1"/>
        <request index="16" response="00000000000000000000" foes="00001000011000011111" cont="0"/>
        <request index="17" response="00000000000000000000" foes="00000110000111111000" cont="0"/>
        <request index="18" response="00000000000000000000" foes="00000001111110000110" cont="0"/>
        <request index="19" response="00000000000000000000" foes="00001111100001100001" cont="0"/>
    </junction>
    <junction id="886" type="dead_end" x="1117.72" y="346.86" incLanes="887_0 887_1" intLanes="" shape="1117.72,346.86 1119.08,341.84 1117.72,346.86"/>
    <junction id="898" type="dead_end" x="1052.00" y="244.98" incLanes="899_0 899_1 899_2" intLanes="" shape="1052.00,244.98 1044.50,241.19 1052.00,244.98"/>
    <junction id="906" type="priority_stop" x="34.31" y="174.13" incLanes="907_0 907_1 907_2 -950_0 -950_1 -954_0 -954_1 :906_w1_0 :906_w2_0 :906_w0_0" intLanes=":906_0_0 :906_0_1 :906_7_0 :906_3_0 :906_4_0 :906_8_0 :906_6_0 :906_c0_0 :906_c1_0 :906_c2_0" shape="31.60,184.71 42.61,176.73 42.48,175.42 42.89,174.59 43.63,173.65 44.70,172.60 46.08,171.43 37.63,160.77 36.69,161.25 36.31,161.23 35.98,161.03 35.70,160.65 35.48,160.10 22.47,164.06 23.82,168.70 24.82,172.18 25.78,175.00 27.02,177.69 28.85,180.75">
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
    <junction id="908" type="dead_end" x="86.47" y="354.79" incLanes="909_0 909_1" intLanes="" shape="86.47,354.79 91.67,354.90 86.47,354.79"/>
    <junction id="92" type="dead_end" x="502.45" y="328.59" incLanes="93_0 93_1 93_2" intLanes="" shape="502.45,328.59 510.81,329.39 502.45,328.59"/>
    <junction id="923" type="traffic_light" x="857.79" y="768.15" incLanes="-966_0 -966_1 -966_2 924_0 924_1 924_2 -986_0 -986_1 -968_0 -968_1 -968_2 :923_w1_0 :923_w2_0 :923_w3_0 :923_w0_0" intLanes=":923_13_0 :923_1_0 :923_1_1 :923_14_0 :923_4_0 :923_15_0 :923_16_0 :923_17_0 :923_8_0 :923_18_0 :923_19_0 :923_20_0 :923_21_0 :923_c0_0 :923_c1_0 :923_c2_0 :923_c3_0" shape="866.35,778.28 868.83,764.90 865.99,764.14 864.08,763.10 862.76,761.73 861.67,760.00 860.44,757.87 858.73,755.30 847.80,763.39 847.64,764.49 846.86,765.06 845.60,765.64 843.87,766.23 841.67,766.84 844.98,780.03 846.01,779.97 846.33,780.15 846.53,780.46 846.59,780.91 846.52,781.50 862.99,784.83 863.47,782.73 863.98,781.03 864.53,779.73 865.10,778.84 865.71,778.36">
        <request index="0"  response="10010000000000000" foes="10010000000000000" cont="1"/>
        <request index="1"  response="01011111000100000" foes="01011111001100000" cont="0"/>
        <request index="2"  response="01011101001100000" foes="01011111001100000" cont="0"/>
        <request index="3"  response="00111100011100000" foes="00111100111100000" cont="1"/>
        <request index="4"  response="00111000000000000" foes="00111000100000000" cont="0"/>
        <request index="5"  response="10101001000001110" foes="10101001100001110" cont="1"/>
        <request index="6"  response="01100101000001110" foes="01100101100001110" cont="1"/>
        <request index="7"  response="01100100000001000" foes="01100100000001000" cont="1"/>
        <request index="8"  response="01011100001111000" foes="01011100001111000" cont="0"/>
        <request index="9"  response="11001100001100110" foes="11001100001100110" cont="1"/>
        <request index="10" response="11000000000000110" foes="11000000000000110" cont="1"/>
        <request index="11" response="10100001111001110" foes="10100001111001110" cont="1"/>
        <request index="12" response="10010001100111110" foes="10010001100111110" cont="1"/>
        <request index="13" response="00000000000000000" foes="00001000100011111" cont="0"/>
        <request index="14" response="00000000000000000" foes="00000100011111000" cont="0"/>
        <request index="15" response="00000000000000000" foes="00000011111000110" cont="0"/>
        <request index="16" response="00000000000000000" foes="00001111000100001" cont="0"/>
    </junction>
    <junction id="927" type="traffic_light" x="849.22" y="595.02" incLanes="-1027_0 -1027_1 -1027_2 -999_0 -999_1 -999_2 -987_0 -987_1 -987_2 928_0 928_1 928_2 :927_w1_0 :927_w2_0 :927_w3_0 :927_w0_0" intLanes=":927_13_0 :927_1_0 :927_14_0 :927_15_0 :927_4_0 :927_16_0 :927_17_0 :927_7_0 :927_7_1 :927_18_0 :927_19_0 :927_11_0 :927_20_0 :927_c0_0 :927_c1_0 :927_c2_0 :927_c3_0" shape="854.72,611.75 866.25,599.53 865.65,598.69 865.62,598.32 865.78,598.00 866.13,597.71 866.66,597.46 861.89,584.72 859.40,585.47 857.13,585.77 855.06,585.63 853.21,585.05 851.57,584.02 850.14,582.55 839.42,590.92 839.57,592.51 839.15,593.72 838.39,595.20 837.30,596.95 835.88,598.98 846.83,607.04 848.23,606.85 849.40,607.41 850.86,608.42 852.64,609.86">
        <request index="0"  response="10010000000000000" foes="10010001000010000" cont="1"/>
        <request index="1"  response="01011010000100000" foes="01011111000110000" cont="0"/>
        <request index="2"  response="00111000111100000" foes="00111100111110000" cont="1"/>
        <request index="3"  response="00110000110000000" foes="00110000110000000" cont="1"/>
        <request index="4"  response="10100001110000111" foes="10101001110000111" cont="0"/>
        <request index="5"  response="01100111110000110" foes="01100111110000110" cont="1"/>
        <request index="6"  response="01100000000000000" foes="01100100000000100" cont="1"/>
        <request index="7"  response="01010000000101000" foes="01011100000111100" cont="0"/>
        <request index="8"  response="01011000000100000" foes="01011100000111100" cont="0"/>
        <request index="9"  response="11001000000100011" foes="11001100000110011" cont="1"/>
        <request index="10" response="11000000000000010" foes="11000000000100010" cont="1"/>
        <request index="11" response="10100001111000110" foes="10100001111100110" cont="0"/>
        <request index="12" response="10010001110010110" foes="10010001110010110" cont="1"/>
        <request index="13" response="00000000000000000" foes="00001000110001111" cont="0"/>
        <request index="14" response="00000000000000000" foes="00000100001111100" cont="0"/>
        <request index="15" response="00000000000000000" foes="00000011111100010" cont="0"/>
        <request index="16" response="00000000000000000" foes="00001111000010001" cont="0"/>
    </junction>
    <junction id="935" type="dead_end" x="901.84" y="482.25" incLanes="936_0 936_1 936_2" intLanes="" shape="901.84,482.25 909.14,486.40 901.84,482.25"/>
    <junction id="941" type="traffic_light" x="991.72" y="479.06" incLanes="-1236_0 -1236_1 -1236_2 942_0 942_1 942_2 -1250_0 -1250_1 -1250_2 :941_w1_0 :941_w2_0 :941_w0_0" intLanes=":941_8_0 :941_8_1 :941_2_0 :941_2_1 :941_4_0 :941_9_0 :941_10_0 :941_7_0 :941_c0_0 :941_c1_0 :941_c2_0" shape="999.92,487.98 1000.76,474.41 997.90,473.93 996.00,472.97 994.68,471.57 992.19,467.66 990.23,465.25 978.02,476.79 978.61,477.73 978.66,478.19 978.55,478.64 978.28,479.08 977.84,479.50 988.42,492.55 990.51,490.83 992.17,489.55 993.66,488.66 995.26,488.13 997.26,487.92">
        <request index="0"  response="10100000000" foes="10100100000" cont="1"/>
        <request index="1"  response="10100100000" foes="10100100000" cont="1"/>
        <request index="2"  response="01110100000" foes="01111100000" cont="0"/>
        <request index="3"  response="01110100000" foes="01111100000" cont="0"/>
        <request index="4"  response="01110000000" foes="01110000000" cont="0"/>
        <request index="5"  response="11010001111" foes="11010001111" cont="1"/>
        <request index="6"  response="11000001100" foes="11000001100" cont="1"/>
        <request index="7"  response="10100100000" foes="10100111100" cont="0"/>
        <request index="8"  response="00000000000" foes="00010011111" cont="0"/>
        <request index="9"  response="00000000000" foes="00001111100" cont="0"/>
        <request index="10" response="00000000000" foes="00011100011" cont="0"/>
    </junction>
    <junction id="949" type="dead_end" x="117.27" y="108.29" incLanes="950_0 950_1 950_2" intLanes="" shape="117.27,108.29 112.05,101.71 117.27,108.29"/>
    <junction id="953" type="dead_end" x="0.00" y="61.27" incLanes="954_0 954_1 954_2" intLanes="" shape="0.00,61.27 -8.04,63.71 0.00,61.27"/>
    <junction id="965" type="dead_end" x="992.97" y="793.17" incLanes="966_0 966_1" intLanes="" shape="992.97,793.17 993.92,788.06 992.97,793.17"/>
    <junction id="967" type="dead_end" x="833.80" y="886.81" incLanes="968_0 968_1 968_2" intLanes="" shape="833.80,886.81 842.03,888.47 833.80,886.81"/>
    <junction id="985" type="dead_end" x="781.37" y="787.33" incLanes="986_0 986_1 986_2" intLanes="" shape="781.37,787.33 783.41,795.48 781.37,787.33"/>
    <junction id="998" type="dead_end" x="916.86" y="569.68" incLanes="999_0 999_1" intLanes="" shape="916.86,569.68 915.04,564.81 916.86,569.68"/>

    <junction id=":1_15_0" type="internal" x="594.20" y="253.60" incLanes=":1_0_0" intLanes=":1_5_0 :1_5_1 :1_10_0 :1_c0_0 :1_c3_0"/>
    <junction id=":1_16_0" type="internal" x="589.97" y="235.44" incLanes=":1_3_0" intLanes=":1_5_0 :1_5_1 :1_7_0 :1_8_0 :1_9_0 :1_12_0 :1_12_1 :1_14_0 :1_c0_0 :1_c1_0"/>
    <junction id=":1_17_0" type="internal" x="600.87" y="247.21" incLanes=":1_4_0" intLanes=":1_9_0 :1_14_0 :1_c0_0 :1_c1_0"/>
    <junction id=":1_18_0" type="internal" x="582.99" y="240.97" incLanes=":1_7_0" intLanes=":1_1_0 :1_1_1 :1_3_0 :1_9_0 :1_10_0 :1_11_0 :1_12_0 :1_12_1 :1_c1_0 :1_c2_0"/>
    <junction id=":1_19_0" type="internal" x="585.52" y="236.01" incLanes=":1_8_0" intLanes=":1_3_0 :1_12_0 :1_12_1 :1_c1_0 :1_c2_0"/>
    <junction id=":1_20_0" type="internal" x="589.62" y="251.75" incLanes=":1_10_0" intLanes=":1_0_0 :1_1_0 :1_1_1 :1_5_0 :1_5_1 :1_7_0 :1_12_0 :1_12_1 :1_14_0 :1_c2_0 :1_c3_0"/>
    <junction id=":1_21_0" type="internal" x="581.88" y="244.93" incLanes=":1_11_0" intLanes=":1_1_0 :1_1_1 :1_7_0 :1_c2_0 :1_c3_0"/>
    <junction id=":1_22_0" type="internal" x="600.29" y="247.89" incLanes=":1_14_0" intLanes=":1_1_0 :1_1_1 :1_3_0 :1_4_0 :1_5_0 :1_5_1 :1_9_0 :1_10_0 :1_c0_0 :1_c3_0"/>
    <junction id=":111_6_0" type="internal" x="708.57" y="141.14" incLanes=":111_0_0" intLanes=":111_3_0 :111_c0_0 :111_c2_0"/>
    <junction id=":116_14_0" type="internal" x="752.21" y="321.97" incLanes=":116_0_0" intLanes=":116_5_0 :116_5_1 :116_10_0 :116_c0_0 :116_c3_0"/>
    <junction id=":116_15_0" type="internal" x="765.44" y="321.85" incLanes=":116_3_0 -279_1" intLanes=":116_5_0 :116_5_1 :116_7_0 :116_8_0 :116_9_0 :116_12_0 :116_13_0 :116_c0_0 :116_c1_0"/>
    <junction id=":116_16_0" type="internal" x="769.74" y="319.21" incLanes=":116_4_0" intLanes=":116_9_0 :116_13_0 :116_c0_0 :116_c1_0"/>
    <junction id=":116_17_0" type="internal" x="752.21" y="321.88" incLanes=":116_5_0" intLanes=":116_0_0 :116_1_0 :116_1_1 :116_3_0 :116_9_0 :116_10_0 :116_13_0 :116_c1_0 :116_c3_0"/>
    <junction id=":116_17_1" type="internal" x="752.33" y="318.68" incLanes=":116_5_1" intLanes=":116_0_0 :116_1_0 :116_1_1 :116_3_0 :116_9_0 :116_10_0 :116_13_0 :116_c1_0 :116_c3_0"/>
    <junction id=":116_18_0" type="internal" x="763.59" y="313.86" incLanes=":116_7_0 117_1" intLanes=":116_1_0 :116_1_1 :116_3_0 :116_9_0 :116_10_0 :116_11_0 :116_12_0 :116_c1_0 :116_c2_0"/>
    <junction id=":116_19_0" type="internal" x="764.05" y="307.46" incLanes=":116_8_0" intLanes=":116_3_0 :116_12_0 :116_c1_0 :116_c2_0"/>
    <junction id=":116_20_0" type="internal" x="760.26" y="308.16" incLanes=":116_10_0 -243_1" intLanes=":116_0_0 :116_1_0 :116_1_1 :116_5_0 :116_5_1 :116_7_0 :116_12_0 :116_13_0 :116_c2_0 :116_c3_0"/>
    <junction id=":116_21_0" type="internal" x="753.67" y="309.56" incLanes=":116_11_0" intLanes=":116_1_0 :116_1_1 :116_7_0 :116_c2_0 :116_c3_0"/>
    <junction id=":116_22_0" type="internal" x="766.52" y="309.77" incLanes=":116_12_0" intLanes=":116_1_0 :116_1_1 :116_3_0 :116_7_0 :116_8_0 :116_9_0 :116_10_0 :116_c1_0 :116_c3_0"/>
    <junction id=":119_14_0" type="internal" x="261.92" y="254.04" incLanes=":119_0_0" intLanes=":119_4_0 :119_4_1 :119_9_0 :119_c0_0 :119_c3_0"/>
    <junction id=":119_15_0" type="internal" x="267.31" y="250.88" incLanes=":119_2_0 -282_1" intLanes=":119_4_0 :119_4_1 :119_6_0 :119_7_0 :119_8_0 :119_11_0 :119_11_1 :119_13_0 :119_c0_0 :119_c1_0"/>
    <junction id=":119_16_0" type="internal" x="270.49" y="252.24" incLanes=":119_3_0" intLanes=":119_8_0 :119_13_0 :119_c0_0 :119_c1_0"/>
    <junction id=":119_17_0" type="internal" x="271.41" y="247.65" incLanes=":119_6_0 -294_1 -294_2" intLanes=":119_1_0 :119_2_0 :119_8_0 :119_9_0 :119_10_0 :119_11_0 :119_11_1 :119_c1_0 :119_c2_0"/>
    <junction id=":119_18_0" type="internal" x="272.36" y="240.63" incLanes=":119_7_0" intLanes=":119_2_0 :119_11_0 :119_11_1 :119_c1_0 :119_c2_0"/>
    <junction id=":119_19_0" type="internal" x="266.93" y="242.32" incLanes=":119_9_0 -298_1" intLanes=":119_0_0 :119_1_0 :119_4_0 :119_4_1 :119_6_0 :119_11_0 :119_11_1 :119_13_0 :119_c2_0 :119_c3_0"/>
    <junction id=":119_20_0" type="internal" x="262.45" y="241.18" incLanes=":119_10_0" intLanes=":119_1_0 :119_6_0 :119_c2_0 :119_c3_0"/>
    <junction id=":119_21_0" type="internal" x="261.11" y="247.05" incLanes=":119_13_0 120_1" intLanes=":119_1_0 :119_2_0 :119_3_0 :119_4_0 :119_4_1 :119_8_0 :119_9_0 :119_c0_0 :119_c3_0"/>
    <junction id=":123_14_0" type="internal" x="375.12" y="361.97" incLanes=":123_0_0" intLanes=":123_5_0 :123_5_1 :123_10_0 :123_c0_0 :123_c3_0"/>
    <junction id=":123_15_0" type="internal" x="382.30" y="354.44" incLanes=":123_3_0 -300_1" intLanes=":123_5_0 :123_5_1 :123_7_0 :123_8_0 :123_9_0 :123_12_0 :123_13_0 :123_c0_0 :123_c1_0"/>
    <junction id=":123_16_0" type="internal" x="384.31" y="351.97" incLanes=":123_4_0" intLanes=":123_9_0 :123_13_0 :123_c0_0 :123_c1_0"/>
    <junction id=":123_17_0" type="internal" x="377.72" y="345.21" incLanes=":123_7_0 -310_1" intLanes=":123_1_0 :123_1_1 :123_3_0 :123_9_0 :123_10_0 :123_11_0 :123_12_0 :123_c1_0 :123_c2_0"/>
    <junction id=":123_18_0" type="internal" x="372.23" y="345.32" incLanes=":123_8_0" intLanes=":123_3_0 :123_12_0 :123_c1_0 :123_c2_0"/>
    <junction id=":123_19_0" type="internal" x="365.95" y="347.39" incLanes=":123_10_0 -299_1 -299_2" intLanes=":123_0_0 :123_1_0 :123_1_1 :123_5_0 :123_5_1 :123_7_0 :123_12_0 :123_13_0 :123_c2_0 :123_c3_0"/>
    <junction id=":123_20_0" type="internal" x="364.65" y="354.01" incLanes=":123_11_0" intLanes=":123_1_0 :123_1_1 :123_7_0 :123_c2_0 :123_c3_0"/>
    <junction id=":123_21_0" type="internal" x="371.96" y="355.81" incLanes=":123_13_0 124_1" intLanes=":123_1_0 :123_1_1 :123_3_0 :123_4_0 :123_5_0 :123_5_1 :123_9_0 :123_10_0 :123_c0_0 :123_c3_0"/>
    <junction id=":137_7_0" type="internal" x="474.82" y="429.07" incLanes=":137_2_0 299_1" intLanes=":137_4_0 :137_5_0 :137_6_0 :137_c0_0 :137_c1_0"/>
    <junction id=":137_8_0" type="internal" x="475.97" y="421.24" incLanes=":137_5_0" intLanes=":137_2_0 :137_c1_0 :137_c2_0"/>
    <junction id=":2_6_0" type="internal" x="563.92" y="327.99" incLanes=":2_2_0" intLanes=":2_5_0 :2_c0_0 :2_c1_0"/>
    <junction id=":2_7_0" type="internal" x="555.62" y="327.40" incLanes=":2_5_0 3_1 3_2" intLanes=":2_1_0 :2_2_0 :2_3_0 :2_c0_0 :2_c2_0"/>
    <junction id=":22_8_0" type="internal" x="675.74" y="320.72" incLanes=":22_0_0" intLanes=":22_5_0 :22_c0_0 :22_c2_0"/>
    <junction id=":22_9_0" type="internal" x="674.79" y="311.86" incLanes=":22_5_0 -117_1 -117_2" intLanes=":22_0_0 :22_1_0 :22_1_1 :22_7_0 :22_c1_0 :22_c2_0"/>
    <junction id=":242_14_0" type="internal" x="815.81" y="377.29" incLanes=":242_0_0" intLanes=":242_4_0 :242_4_1 :242_9_0 :242_c0_0 :242_c3_0"/>
    <junction id=":242_15_0" type="internal" x="817.05" y="371.97" incLanes=":242_2_0 243_1" intLanes=":242_4_0 :242_4_1 :242_6_0 :242_7_0 :242_8_0 :242_11_0 :242_11_1 :242_13_0 :242_c0_0 :242_c1_0"/>
    <junction id=":242_16_0" type="internal" x="819.45" y="369.12" incLanes=":242_3_0" intLanes=":242_8_0 :242_13_0 :242_c0_0 :242_c1_0"/>
    <junction id=":242_17_0" type="internal" x="817.48" y="366.16" incLanes=":242_6_0 -501_1" intLanes=":242_1_0 :242_2_0 :242_8_0 :242_9_0 :242_10_0 :242_11_0 :242_11_1 :242_c1_0 :242_c2_0"/>
    <junction id=":242_18_0" type="internal" x="813.47" y="361.37" incLanes=":242_7_0" intLanes=":242_2_0 :242_11_0 :242_11_1 :242_c1_0 :242_c2_0"/>
    <junction id=":242_19_0" type="internal" x="810.37" y="365.94" incLanes=":242_9_0 -932_1" intLanes=":242_0_0 :242_1_0 :242_4_0 :242_4_1 :242_6_0 :242_11_0 :242_11_1 :242_13_0 :242_c2_0 :242_c3_0"/>
    <junction id=":242_20_0" type="internal" x="806.96" y="366.19" incLanes=":242_10_0" intLanes=":242_1_0 :242_6_0 :242_c2_0 :242_c3_0"/>
    <junction id=":242_21_0" type="internal" x="809.99" y="373.33" incLanes=":242_13_0 -455_1" intLanes=":242_1_0 :242_2_0 :242_3_0 :242_4_0 :242_4_1 :242_8_0 :242_9_0 :242_c0_0 :242_c3_0"/>
    <junction id=":248_15_0" type="internal" x="837.31" y="243.34" incLanes=":248_0_0" intLanes=":248_4_0 :248_4_1 :248_10_0 :248_c0_0 :248_c3_0"/>
    <junction id=":248_16_0" type="internal" x="840.26" y="242.05" incLanes=":248_2_0 542_1 542_2" intLanes=":248_4_0 :248_4_1 :248_6_0 :248_7_0 :248_8_0 :248_8_1 :248_12_0 :248_12_1 :248_14_0 :248_c0_0 :248_c1_0"/>
    <junction id=":248_17_0" type="internal" x="846.04" y="239.81" incLanes=":248_3_0" intLanes=":248_8_0 :248_8_1 :248_14_0 :248_c0_0 :248_c1_0"/>
    <junction id=":248_18_0" type="internal" x="843.63" y="234.25" incLanes=":248_6_0 249_1 249_2" intLanes=":248_1_0 :248_2_0 :248_8_0 :248_8_1 :248_10_0 :248_11_0 :248_12_0 :248_12_1 :248_c1_0 :248_c2_0"/>
    <junction id=":248_19_0" type="internal" x="844.53" y="227.84" incLanes=":248_7_0" intLanes=":248_2_0 :248_12_0 :248_12_1 :248_c1_0 :248_c2_0"/>
    <junction id=":248_20_0" type="internal" x="835.90" y="230.19" incLanes=":248_10_0 -442_1" intLanes=":248_0_0 :248_1_0 :248_4_0 :248_4_1 :248_6_0 :248_12_0 :248_12_1 :248_14_0 :248_c2_0 :248_c3_0"/>
    <junction id=":248_21_0" type="internal" x="831.42" y="231.91" incLanes=":248_11_0" intLanes=":248_1_0 :248_6_0 :248_c2_0 :248_c3_0"/>
    <junction id=":248_22_0" type="internal" x="833.12" y="238.00" incLanes=":248_14_0 -621_1" intLanes=":248_1_0 :248_2_0 :248_3_0 :248_4_0 :248_4_1 :248_8_0 :248_8_1 :248_10_0 :248_c0_0 :248_c3_0"/>
    <junction id=":278_7_0" type="internal" x="725.74" y="210.91" incLanes=":278_2_0 415_1" intLanes=":278_4_0 :278_5_0 :278_6_0 :278_c0_0 :278_c1_0"/>
    <junction id=":278_8_0" type="internal" x="729.08" y="202.87" incLanes=":278_5_0" intLanes=":278_2_0 :278_c1_0 :278_c2_0"/>
    <junction id=":293_8_0" type="internal" x="191.51" y="276.27" incLanes=":293_0_0" intLanes=":293_c0_0 :293_c2_0"/>
    <junction id=":293_9_0" type="internal" x="184.54" y="266.50" incLanes=":293_5_0 294_1 294_2" intLanes=":293_1_0 :293_1_1 :293_7_0 :293_c1_0 :293_c2_0"/>
    <junction id=":293_10_0" type="internal" x="183.50" y="273.41" incLanes=":293_6_0" intLanes=":293_1_0 :293_1_1 :293_c1_0 :293_c2_0"/>
    <junction id=":293_11_0" type="internal" x="190.95" y="266.69" incLanes=":293_7_0" intLanes=":293_1_0 :293_1_1 :293_3_0 :293_3_1 :293_5_0 :293_c0_0 :293_c2_0"/>
    <junction id=":297_7_0" type="internal" x="294.10" y="352.17" incLanes=":297_0_0" intLanes=":297_4_0 :297_c0_0 :297_c2_0"/>
    <junction id=":297_7_1" type="internal" x="291.33" y="350.34" incLanes=":297_0_1" intLanes=":297_4_0 :297_c0_0 :297_c2_0"/>
    <junction id=":4_14_0" type="internal" x="569.28" y="133.61" incLanes=":4_0_0" intLanes=":4_5_0 :4_10_0 :4_c0_0 :4_c3_0"/>
    <junction id=":4_15_0" type="internal" x="578.21" y="138.30" incLanes=":4_3_0 -114_1 -114_2" intLanes=":4_5_0 :4_6_0 :4_7_0 :4_8_0 :4_8_1 :4_12_0 :4_13_0 :4_c0_0 :4_c1_0"/>
    <junction id=":4_16_0" type="internal" x="585.07" y="137.67" incLanes=":4_4_0" intLanes=":4_8_0 :4_8_1 :4_13_0 :4_c0_0 :4_c1_0"/>
    <junction id=":4_17_0" type="internal" x="584.11" y="134.89" incLanes=":4_6_0 -57_1" intLanes=":4_1_0 :4_1_1 :4_3_0 :4_8_0 :4_8_1 :4_10_0 :4_11_0 :4_12_0 :4_c1_0 :4_c2_0"/>
    <junction id=":4_18_0" type="internal" x="585.90" y="131.12" incLanes=":4_7_0" intLanes=":4_3_0 :4_12_0 :4_c1_0 :4_c2_0"/>
    <junction id=":4_19_0" type="internal" x="578.77" y="127.05" incLanes=":4_10_0 5_1 5_2" intLanes=":4_0_0 :4_1_0 :4_1_1 :4_5_0 :4_6_0 :4_12_0 :4_13_0 :4_c2_0 :4_c3_0"/>
    <junction id=":4_20_0" type="internal" x="571.92" y="127.73" incLanes=":4_11_0" intLanes=":4_1_0 :4_1_1 :4_6_0 :4_c2_0 :4_c3_0"/>
    <junction id=":4_21_0" type="internal" x="572.49" y="131.19" incLanes=":4_13_0 -112_1" intLanes=":4_1_0 :4_1_1 :4_3_0 :4_4_0 :4_5_0 :4_8_0 :4_8_1 :4_10_0 :4_c0_0 :4_c3_0"/>
    <junction id=":40_7_0" type="internal" x="518.06" y="228.61" incLanes=":40_0_0" intLanes=":40_c0_0 :40_c2_0"/>
    <junction id=":40_8_0" type="internal" x="510.91" y="218.29" incLanes=":40_4_0 41_1 41_2" intLanes=":40_1_0 :40_1_1 :40_6_0 :40_c1_0 :40_c2_0"/>
    <junction id=":441_7_0" type="internal" x="881.73" y="305.20" incLanes=":441_1_0 455_1 455_2" intLanes=":441_3_0 :441_4_0 :441_5_0 :441_5_1 :441_c0_0 :441_c1_0"/>
    <junction id=":441_8_0" type="internal" x="879.05" y="298.70" incLanes=":441_2_0" intLanes=":441_5_0 :441_5_1 :441_c0_0 :441_c1_0"/>
    <junction id=":441_9_0" type="internal" x="875.60" y="308.42" incLanes=":441_3_0" intLanes=":441_0_0 :441_1_0 :441_5_0 :441_5_1 :441_c1_0 :441_c2_0"/>
    <junction id=":441_10_0" type="internal" x="870.98" y="302.42" incLanes=":441_4_0" intLanes=":441_1_0 :441_c1_0 :441_c2_0"/>
    <junction id=":45_6_0" type="internal" x="434.51" y="195.42" incLanes=":45_0_0" intLanes=":45_3_0 :45_c0_0 :45_c2_0"/>
    <junction id=":45_7_0" type="internal" x="437.06" y="184.30" incLanes=":45_1_0" intLanes=":45_3_0 :45_4_0 :45_5_0 :45_c0_0 :45_c1_0"/>
    <junction id=":45_8_0" type="internal" x="443.16" y="189.25" incLanes=":45_2_0" intLanes=":45_5_0 :45_c0_0 :45_c1_0"/>
    <junction id=":45_9_0" type="internal" x="431.15" y="191.87" incLanes=":45_5_0 -52_1 -52_2" intLanes=":45_1_0 :45_2_0 :45_3_0 :45_c0_0 :45_c2_0"/>
    <junction id=":457_7_0" type="internal" x="959.98" y="259.48" incLanes=":457_0_0" intLanes=":457_3_0 :457_3_1 :457_c0_0 :457_c2_0"/>
    <junction id=":457_8_0" type="internal" x="962.42" y="245.86" incLanes=":457_1_0" intLanes=":457_3_0 :457_3_1 :457_5_0 :457_6_0 :457_c0_0 :457_c1_0"/>
    <junction id=":457_9_0" type="internal" x="966.99" y="253.44" incLanes=":457_2_0" intLanes=":457_6_0 :457_c0_0 :457_c1_0"/>
    <junction id=":457_10_0" type="internal" x="956.36" y="253.20" incLanes=":457_6_0 -742_1 -742_2" intLanes=":457_1_0 :457_2_0 :457_3_0 :457_3_1 :457_c0_0 :457_c2_0"/>
    <junction id=":500_12_0" type="internal" x="772.43" y="448.51" incLanes=":500_0_0" intLanes=":500_4_0 :500_8_0 :500_c0_0 :500_c3_0"/>
    <junction id=":500_13_0" type="internal" x="778.75" y="448.10" incLanes=":500_2_0 501_1" intLanes=":500_4_0 :500_5_0 :500_6_0 :500_7_0 :500_10_0 :500_11_0 :500_c0_0 :500_c1_0"/>
    <junction id=":500_14_0" type="internal" x="783.42" y="449.24" incLanes=":500_3_0" intLanes=":500_7_0 :500_11_0 :500_c0_0 :500_c1_0"/>
    <junction id=":500_15_0" type="internal" x="784.29" y="442.94" incLanes=":500_5_0 -519_1" intLanes=":500_1_0 :500_2_0 :500_7_0 :500_8_0 :500_9_0 :500_10_0 :500_c1_0 :500_c2_0"/>
    <junction id=":500_16_0" type="internal" x="787.61" y="439.87" incLanes=":500_6_0" intLanes=":500_2_0 :500_10_0 :500_c1_0 :500_c2_0"/>
    <junction id=":500_17_0" type="internal" x="781.57" y="449.66" incLanes=":500_7_0" intLanes=":500_2_0 :500_3_0 :500_4_0 :500_5_0 :500_10_0 :500_11_0 :500_c0_0 :500_c2_0"/>
    <junction id=":500_18_0" type="internal" x="779.38" y="434.65" incLanes=":500_9_0" intLanes=":500_1_0 :500_5_0 :500_c2_0 :500_c3_0"/>
    <junction id=":500_19_0" type="internal" x="772.99" y="443.97" incLanes=":500_11_0 -529_1" intLanes=":500_1_0 :500_2_0 :500_3_0 :500_4_0 :500_7_0 :500_8_0 :500_c0_0 :500_c3_0"/>
    <junction id=":514_14_0" type="internal" x="797.49" y="170.95" incLanes=":514_0_0" intLanes=":514_4_0 :514_9_0 :514_c0_0 :514_c3_0"/>
    <junction id=":514_15_0" type="internal" x="800.18" y="170.89" incLanes=":514_2_0 515_1" intLanes=":514_4_0 :514_5_0 :514_6_0 :514_7_0 :514_7_1 :514_11_0 :514_11_1 :514_13_0 :514_c0_0 :514_c1_0"/>
    <junction id=":514_16_0" type="internal" x="806.88" y="168.14" incLanes=":514_3_0" intLanes=":514_7_0 :514_7_1 :514_13_0 :514_c0_0 :514_c1_0"/>
    <junction id=":514_17_0" type="internal" x="804.54" y="163.29" incLanes=":514_5_0 533_1" intLanes=":514_1_0 :514_2_0 :514_7_0 :514_7_1 :514_9_0 :514_10_0 :514_11_0 :514_11_1 :514_c1_0 :514_c2_0"/>
    <junction id=":514_18_0" type="internal" x="800.84" y="157.55" incLanes=":514_6_0" intLanes=":514_2_0 :514_11_0 :514_11_1 :514_c1_0 :514_c2_0"/>
    <junction id=":514_19_0" type="internal" x="798.06" y="160.02" incLanes=":514_9_0 -542_1" intLanes=":514_0_0 :514_1_0 :514_4_0 :514_5_0 :514_11_0 :514_11_1 :514_13_0 :514_c2_0 :514_c3_0"/>
    <junction id=":514_20_0" type="internal" x="794.64" y="157.96" incLanes=":514_10_0" intLanes=":514_1_0 :514_5_0 :514_c2_0 :514_c3_0"/>
    <junction id=":514_21_0" type="internal" x="795.61" y="167.32" incLanes=":514_13_0 -544_1" intLanes=":514_1_0 :514_2_0 :514_3_0 :514_4_0 :514_7_0 :514_7_1 :514_9_0 :514_c0_0 :514_c3_0"/>
    <junction id=":518_7_0" type="internal" x="671.11" y="487.98" incLanes=":518_2_0" intLanes=":518_6_0 :518_c0_0 :518_c1_0"/>
    <junction id=":518_8_0" type="internal" x="660.74" y="486.41" incLanes=":518_6_0 519_1" intLanes=":518_1_0 :518_2_0 :518_3_0 :518_c0_0 :518_c2_0"/>
    <junction id=":522_9_0" type="internal" x="790.94" y="523.38" incLanes=":522_6_0" intLanes=":522_1_0 :522_1_1 :522_c1_0 :522_c2_0"/>
    <junction id=":522_9_1" type="internal" x="794.11" y="522.67" incLanes=":522_6_1" intLanes=":522_1_0 :522_1_1 :522_c1_0 :522_c2_0"/>
    <junction id=":53_8_0" type="internal" x="373.35" y="247.42" incLanes=":53_5_0" intLanes=":53_1_0 :53_1_1 :53_c1_0 :53_c2_0"/>
    <junction id=":53_8_1" type="internal" x="376.06" y="249.89" incLanes=":53_5_1" intLanes=":53_1_0 :53_1_1 :53_c1_0 :53_c2_0"/>
    <junction id=":596_3_0" type="internal" x="533.98" y="499.47" incLanes=":596_2_0" intLanes=":596_c0_0"/>
    <junction id=":605_15_0" type="internal" x="1015.90" y="325.61" incLanes=":605_0_0" intLanes=":605_5_0 :605_5_1 :605_10_0 :605_c0_0 :605_c3_0"/>
    <junction id=":605_16_0" type="internal" x="1018.67" y="320.77" incLanes=":605_3_0 606_1" intLanes=":605_5_0 :605_5_1 :605_7_0 :605_8_0 :605_9_0 :605_12_0 :605_12_1 :605_14_0 :605_c0_0 :605_c1_0"/>
    <junction id=":605_17_0" type="internal" x="1020.30" y="317.07" incLanes=":605_4_0" intLanes=":605_9_0 :605_14_0 :605_c0_0 :605_c1_0"/>
    <junction id=":605_18_0" type="internal" x="1018.73" y="312.86" incLanes=":605_7_0 -883_1 -883_2" intLanes=":605_1_0 :605_1_1 :605_3_0 :605_9_0 :605_10_0 :605_11_0 :605_12_0 :605_12_1 :605_c1_0 :605_c2_0"/>
    <junction id=":605_19_0" type="internal" x="1012.88" y="309.46" incLanes=":605_8_0" intLanes=":605_3_0 :605_12_0 :605_12_1 :605_c1_0 :605_c2_0"/>
    <junction id=":605_20_0" type="internal" x="1011.17" y="312.91" incLanes=":605_10_0 -887_1" intLanes=":605_0_0 :605_1_0 :605_1_1 :605_5_0 :605_5_1 :605_7_0 :605_12_0 :605_12_1 :605_14_0 :605_c2_0 :605_c3_0"/>
    <junction id=":605_21_0" type="internal" x="1004.71" y="314.48" incLanes=":605_11_0" intLanes=":605_1_0 :605_1_1 :605_7_0 :605_c2_0 :605_c3_0"/>
    <junction id=":605_22_0" type="internal" x="1011.38" y="321.53" incLanes=":605_14_0 -899_1" intLanes=":605_1_0 :605_1_1 :605_3_0 :605_4_0 :605_5_0 :605_5_1 :605_9_0 :605_10_0 :605_c0_0 :605_c3_0"/>
    <junction id=":735_13_0" type="internal" x="705.17" y="612.39" incLanes=":735_2_0 -874_1 -874_2" intLanes=":735_5_0 :735_6_0 :735_9_0 :735_10_0 :735_11_0 :735_12_0 :735_c0_0 :735_c2_0"/>
    <junction id=":735_14_0" type="internal" x="711.13" y="615.34" incLanes=":735_3_0 -874_1 -874_2" intLanes=":735_5_0 :735_6_0 :735_7_0 :735_8_0 :735_11_0 :735_12_0 :735_c0_0 :735_c1_0"/>
    <junction id=":735_15_0" type="internal" x="713.27" y="611.04" incLanes=":735_4_0" intLanes=":735_8_0 :735_12_0 :735_c0_0 :735_c1_0"/>
    <junction id=":735_16_0" type="internal" x="701.29" y="612.63" incLanes=":735_5_0" intLanes=":735_0_0 :735_0_1 :735_2_0 :735_3_0 :735_8_0 :735_9_0 :735_12_0 :735_c1_0 :735_c3_0"/>
    <junction id=":735_17_0" type="internal" x="703.74" y="602.56" incLanes=":735_6_0" intLanes=":735_2_0 :735_3_0 :735_8_0 :735_9_0 :735_10_0 :735_11_0 :735_c1_0 :735_c2_0"/>
    <junction id=":735_18_0" type="internal" x="709.39" y="601.94" incLanes=":735_7_0" intLanes=":735_3_0 :735_11_0 :735_c1_0 :735_c2_0"/>
    <junction id=":735_19_0" type="internal" x="701.30" y="612.12" incLanes=":735_9_0" intLanes=":735_0_0 :735_0_1 :735_2_0 :735_5_0 :735_6_0 :735_11_0 :735_12_0 :735_c2_0 :735_c3_0"/>
    <junction id=":735_20_0" type="internal" x="702.52" y="602.95" incLanes=":735_10_0" intLanes=":735_2_0 :735_6_0 :735_c2_0 :735_c3_0"/>
    <junction id=":735_21_0" type="internal" x="712.01" y="604.78" incLanes=":735_11_0" intLanes=":735_2_0 :735_3_0 :735_6_0 :735_7_0 :735_8_0 :735_9_0 :735_c1_0 :735_c3_0"/>
    <junction id=":752_7_0" type="internal" x="91.35" y="256.63" incLanes=":752_0_0 -907_1" intLanes=":752_4_0 :752_c0_0 :752_c2_0"/>
    <junction id=":752_8_0" type="internal" x="94.10" y="245.61" incLanes=":752_3_0" intLanes=":752_c0_0 :752_c1_0"/>
    <junction id=":863_7_0" type="internal" x="790.00" y="678.25" incLanes=":863_2_0 864_1" intLanes=":863_4_0 :863_6_0 :863_c0_0 :863_c1_0"/>
    <junction id=":863_8_0" type="internal" x="788.22" y="668.59" incLanes=":863_5_0" intLanes=":863_c1_0 :863_c2_0"/>
    <junction id=":882_16_0" type="internal" x="937.32" y="431.94" incLanes=":882_0_0" intLanes=":882_5_0 :882_5_1 :882_11_0 :882_c0_0 :882_c3_0"/>
    <junction id=":882_17_0" type="internal" x="941.19" y="427.05" incLanes=":882_3_0 932_1" intLanes=":882_5_0 :882_5_1 :882_7_0 :882_8_0 :882_9_0 :882_9_1 :882_13_0 :882_13_1 :882_15_0 :882_c0_0 :882_c1_0"/>
    <junction id=":882_18_0" type="internal" x="946.88" y="424.14" incLanes=":882_4_0" intLanes=":882_9_0 :882_9_1 :882_15_0 :882_c0_0 :882_c1_0"/>
    <junction id=":882_19_0" type="internal" x="940.52" y="417.43" incLanes=":882_7_0 -936_1 -936_2" intLanes=":882_1_0 :882_1_1 :882_3_0 :882_9_0 :882_9_1 :882_11_0 :882_12_0 :882_13_0 :882_13_1 :882_c1_0 :882_c2_0"/>
    <junction id=":882_20_0" type="internal" x="935.75" y="413.54" incLanes=":882_8_0" intLanes=":882_3_0 :882_13_0 :882_13_1 :882_c1_0 :882_c2_0"/>
    <junction id=":882_21_0" type="internal" x="930.99" y="417.59" incLanes=":882_11_0 -942_1 -942_2" intLanes=":882_0_0 :882_1_0 :882_1_1 :882_5_0 :882_5_1 :882_7_0 :882_13_0 :882_13_1 :882_15_0 :882_c2_0 :882_c3_0"/>
    <junction id=":882_22_0" type="internal" x="927.32" y="423.96" incLanes=":882_12_0" intLanes=":882_1_0 :882_1_1 :882_7_0 :882_c2_0 :882_c3_0"/>
    <junction id=":882_23_0" type="internal" x="931.76" y="427.77" incLanes=":882_15_0 883_1 883_2" intLanes=":882_1_0 :882_1_1 :882_3_0 :882_4_0 :882_5_0 :882_5_1 :882_9_0 :882_9_1 :882_11_0 :882_c0_0 :882_c3_0"/>
    <junction id=":906_7_0" type="internal" x="35.53" y="177.22" incLanes=":906_2_0 -954_1" intLanes=":906_4_0 :906_6_0 :906_c0_0 :906_c1_0"/>
    <junction id=":906_8_0" type="internal" x="36.03" y="165.20" incLanes=":906_5_0" intLanes=":906_c1_0 :906_c2_0"/>
    <junction id=":923_13_0" type="internal" x="860.54" y="780.25" incLanes=":923_0_0" intLanes=":923_5_0 :923_9_0 :923_c0_0 :923_c3_0"/>
    <junction id=":923_14_0" type="internal" x="853.18" y="764.38" incLanes=":923_3_0" intLanes=":923_5_0 :923_6_0 :923_7_0 :923_8_0 :923_11_0 :923_12_0 :923_c0_0 :923_c1_0"/>
    <junction id=":923_15_0" type="internal" x="856.86" y="779.51" incLanes=":923_5_0" intLanes=":923_0_0 :923_1_0 :923_1_1 :923_3_0 :923_8_0 :923_9_0 :923_12_0 :923_c1_0 :923_c3_0"/>
    <junction id=":923_16_0" type="internal" x="847.11" y="772.09" incLanes=":923_6_0" intLanes=":923_1_0 :923_1_1 :923_3_0 :923_8_0 :923_9_0 :923_10_0 :923_11_0 :923_c1_0 :923_c2_0"/>
    <junction id=":923_17_0" type="internal" x="851.06" y="765.95" incLanes=":923_7_0" intLanes=":923_3_0 :923_11_0 :923_c1_0 :923_c2_0"/>
    <junction id=":923_18_0" type="internal" x="856.58" y="779.45" incLanes=":923_9_0" intLanes=":923_0_0 :923_1_0 :923_1_1 :923_5_0 :923_6_0 :923_11_0 :923_12_0 :923_c2_0 :923_c3_0"/>
    <junction id=":923_19_0" type="internal" x="848.24" y="776.57" incLanes=":923_10_0" intLanes=":923_1_0 :923_1_1 :923_6_0 :923_c2_0 :923_c3_0"/>
    <junction id=":923_20_0" type="internal" x="851.78" y="765.41" incLanes=":923_11_0" intLanes=":923_1_0 :923_1_1 :923_3_0 :923_6_0 :923_7_0 :923_8_0 :923_9_0 :923_c1_0 :923_c3_0"/>
    <junction id=":923_21_0" type="internal" x="864.09" y="768.52" incLanes=":923_12_0" intLanes=":923_1_0 :923_1_1 :923_3_0 :923_4_0 :923_5_0 :923_8_0 :923_9_0 :923_c0_0 :923_c3_0"/>
    <junction id=":927_13_0" type="internal" x="848.77" y="603.50" incLanes=":927_0_0" intLanes=":927_4_0 :927_9_0 :927_c0_0 :927_c3_0"/>
    <junction id=":927_14_0" type="internal" x="856.24" y="602.91" incLanes=":927_2_0 -987_1 -987_2" intLanes=":927_4_0 :927_5_0 :927_6_0 :927_7_0 :927_7_1 :927_11_0 :927_12_0 :927_c0_0 :927_c1_0"/>
    <junction id=":927_15_0" type="internal" x="861.57" y="598.65" incLanes=":927_3_0" intLanes=":927_7_0 :927_7_1 :927_12_0 :927_c0_0 :927_c1_0"/>
    <junction id=":927_16_0" type="internal" x="854.47" y="593.25" incLanes=":927_5_0 928_1" intLanes=":927_1_0 :927_2_0 :927_7_0 :927_7_1 :927_9_0 :927_10_0 :927_11_0 :927_c1_0 :927_c2_0"/>
    <junction id=":927_17_0" type="internal" x="859.26" y="589.08" incLanes=":927_6_0" intLanes=":927_2_0 :927_11_0 :927_c1_0 :927_c2_0"/>
    <junction id=":927_18_0" type="internal" x="847.21" y="591.40" incLanes=":927_9_0 -1027_1" intLanes=":927_0_0 :927_1_0 :927_4_0 :927_5_0 :927_11_0 :927_12_0 :927_c2_0 :927_c3_0"/>
    <junction id=":927_19_0" type="internal" x="842.88" y="593.29" incLanes=":927_10_0" intLanes=":927_1_0 :927_5_0 :927_c2_0 :927_c3_0"/>
    <junction id=":927_20_0" type="internal" x="845.80" y="599.14" incLanes=":927_12_0 -999_1" intLanes=":927_1_0 :927_2_0 :927_3_0 :927_4_0 :927_7_0 :927_7_1 :927_9_0 :927_c0_0 :927_c3_0"/>
    <junction id=":941_8_0" type="internal" x="989.27" y="487.24" incLanes=":941_0_0" intLanes=":941_5_0 :941_c0_0 :941_c2_0"/>
    <junction id=":941_8_1" type="internal" x="987.26" y="484.77" incLanes=":941_0_1" intLanes=":941_5_0 :941_c0_0 :941_c2_0"/>
    <junction id=":941_9_0" type="internal" x="986.88" y="484.30" incLanes=":941_5_0" intLanes=":941_0_0 :941_0_1 :941_2_0 :941_2_1 :941_7_0 :941_c1_0 :941_c2_0"/>
    <junction id=":941_10_0" type="internal" x="982.45" y="478.10" incLanes=":941_6_0" intLanes=":941_2_0 :941_2_1 :941_c1_0 :941_c2_0"/>

    <connection from="-1027" to="-928" fromLane="1" toLane="1" via=":927_0_0" tl="927" linkIndex="0" dir="r" state="o"/>
    <connection from="-1027" to="987" fromLane="1" toLane="1" via=":927_1_0" tl="927" linkIndex="1" dir="s" state="o"/>
    <connection from="-1027" to="999" fromLane="2" toLane="1" via=":927_2_0" tl="927" linkIndex="2" dir="l" state="o"/>
    <connection from="-103" to="138" fromLane="1" toLane="1" via=":2_0_0" dir="r" state="s"/>
    <connection from="-103" to="-3" fromLane="1" toLane="1" via=":2_1_0" dir="l" state="s"/>
    <connection from="-112" to="-5" fromLane="1" toLane="1" via=":4_4_0" tl="4" linkIndex="4" dir="r" state="o"/>
    <connection from="-112" to="57" fromLane="1" toLane="1" via=":4_5_0" tl="4" linkIndex="5" dir="s" state="o"/>
    <connection from="-112" to="114" fromLane="1" toLane="2" via=":4_6_0" tl="4" linkIndex="6" dir="l" state="o"/>
    <connection from="-114" to="112" fromLane="1" toLane="1" via=":4_7_0" tl="4" linkIndex="7" dir="r" state="o"/>
    <connection from="-114" to="-5" fromLane="1" toLane="1" via=":4_8_0" tl="4" linkIndex="8" dir="s" state="o"/>
    <connection from="-114" to="-5" fromLane="2" toLane="2" via=":4_8_1" tl="4" linkIndex="9" dir="s" state="o"/>
    <connection from="-114" to="57" fromLane="2" toLane="1" via=":4_10_0" tl="4" linkIndex="10" dir="l" state="o"/>
    <connection from="-115" to="-23" fromLane="1" toLane="1" via=":22_6_0" dir="r" state="s"/>
    <connection from="-115" to="117" fromLane="1" toLane="2" via=":22_7_0" dir="l" state="s"/>
    <connection from="-117" to="115" fromLane="1" toLane="1" via=":22_0_0" dir="r" state="m"/>
    <connection from="-117" to="-23" fromLane="1" toLane="1" via=":22_1_0" dir="s" state="M"/>
    <connection from="-117" to="-23" fromLane="2" toLane="2" via=":22_1_1" dir="s" state="M"/>
    <connection from="-120" to="-54" fromLane="1" toLane="1" via=":53_5_0" dir="r" state="m"/>
    <connection from="-120" to="-54" fromLane="2" toLane="2" via=":53_5_1" dir="r" state="m"/>
    <connection from="-120" to="124" fromLane="2" toLane="1" via=":53_7_0" dir="l" state="m"/>
    <connection from="-1236" to="1250" fromLane="1" toLane="1" via=":941_0_0" tl="941" linkIndex="0" dir="R" state="o"/>
    <connection from="-1236" to="1250" fromLane="2" toLane="2" via=":941_0_1" tl="941" linkIndex="1" dir="R" state="o"/>
    <connection from="-1236" to="-942" fromLane="2" toLane="1" via=":941_2_0" tl="941" linkIndex="2" dir="s" state="o"/>
    <connection from="-1236" to="-942" fromLane="2" toLane="2" via=":941_2_1" tl="941" linkIndex="3" dir="s" state="o"/>
    <connection from="-124" to="120" fromLane="1" toLane="1" via=":53_0_0" dir="r" state="s"/>
    <connection from="-124" to="-54" fromLane="1" toLane="1" via=":53_1_0" dir="s" state="s"/>
    <connection from="-124" to="-54" fromLane="1" toLane="2" via=":53_1_1" dir="s" state="s"/>
    <connection from="-1250" to="-942" fromLane="1" toLane="1" via=":941_6_0" tl="941" linkIndex="6" dir="r" state="o"/>
    <connection from="-1250" to="1236" fromLane="2" toLane="1" via=":941_7_0" tl="941" linkIndex="7" dir="s" state="o"/>
    <connection from="-1263" to="753" fromLane="1" toLane="1" via=":293_6_0" tl="293" linkIndex="6" dir="r" state="o"/>
    <connection from="-1263" to="-294" fromLane="1" toLane="2" via=":293_7_0" tl="293" linkIndex="7" dir="l" state="o"/>
    <connection from="-138" to="-3" fromLane="1" toLane="1" via=":2_4_0" dir="s" state="M"/>
    <connection from="-138" to="103" fromLane="1" toLane="1" via=":2_5_0" dir="l" state="m"/>
    <connection from="-23" to="3" fromLane="1" toLane="1" via=":1_0_0" tl="1" linkIndex="0" dir="r" state="o"/>
    <connection from="-23" to="41" fromLane="1" toLane="1" via=":1_1_0" tl="1" linkIndex="1" dir="s" state="o"/>
    <connection from="-23" to="41" fromLane="2" toLane="2" via=":1_1_1" tl="1" linkIndex="2" dir="s" state="o"/>
    <connection from="-23" to="5" fromLane="2" toLane="2" via=":1_3_0" tl="1" linkIndex="3" dir="L" state="o"/>
    <connection from="-243" to="-117" fromLane="1" toLane="1" via=":116_0_0" tl="116" linkIndex="0" dir="R" state="o"/>
    <connection from="-243" to="279" fromLane="1" toLane="1" via=":116_1_0" tl="116" linkIndex="1" dir="s" state="o"/>
    <connection from="-243" to="279" fromLane="1" toLane="2" via=":116_1_1" tl="116" linkIndex="2" dir="s" state="o"/>
    <connection from="-243" to="249" fromLane="1" toLane="2" via=":116_3_0" tl="116" linkIndex="3" dir="l" state="o"/>
    <connection from="-249" to="243" fromLane="1" toLane="1" via=":116_4_0" tl="116" linkIndex="4" dir="r" state="o"/>
    <connection from="-249" to="-117" fromLane="1" toLane="1" via=":116_5_0" tl="116" linkIndex="5" dir="L" state="o"/>
    <connection from="-249" to="-117" fromLane="2" toLane="2" via=":116_5_1" tl="116" linkIndex="6" dir="L" state="o"/>
    <connection from="-249" to="279" fromLane="2" toLane="2" via=":116_7_0" tl="116" linkIndex="7" dir="l" state="o"/>
    <connection from="-279" to="249" fromLane="1" toLane="1" via=":116_8_0" tl="116" linkIndex="8" dir="r" state="o"/>
    <connection from="-279" to="243" fromLane="1" toLane="1" via=":116_9_0" tl="116" linkIndex="9" dir="s" state="o"/>
    <connection from="-279" to="-117" fromLane="1" toLane="2" via=":116_10_0" tl="116" linkIndex="10" dir="l" state="o"/>
    <connection from="-282" to="-120" fromLane="1" toLane="1" via=":119_7_0" tl="119" linkIndex="7" dir="r" state="o"/>
    <connection from="-282" to="298" fromLane="1" toLane="1" via=":119_8_0" tl="119" linkIndex="8" dir="s" state="o"/>
    <connection from="-282" to="294" fromLane="2" toLane="2" via=":119_9_0" tl="119" linkIndex="9" dir="l" state="o"/>
    <connection from="-294" to="282" fromLane="1" toLane="1" via=":119_10_0" tl="119" linkIndex="10" dir="r" state="o"/>
    <connection from="-294" to="-120" fromLane="1" toLane="1" via=":119_11_0" tl="119" linkIndex="11" dir="s" state="o"/>
    <connection from="-294" to="-120" fromLane="2" toLane="2" via=":119_11_1" tl="119" linkIndex="12" dir="s" state="o"/>
    <connection from="-294" to="298" fromLane="2" toLane="1" via=":119_13_0" tl="119" linkIndex="13" dir="l" state="o"/>
    <connection from="-298" to="294" fromLane="1" toLane="1" via=":119_0_0" tl="119" linkIndex="0" dir="r" state="o"/>
    <connection from="-298" to="282" fromLane="1" toLane="1" via=":119_1_0" tl="119" linkIndex="1" dir="s" state="o"/>
    <connection from="-298" to="-120" fromLane="2" toLane="2" via=":119_2_0" tl="119" linkIndex="2" dir="l" state="o"/>
    <connection from="-299" to="310" fromLane="1" toLane="1" via=":123_0_0" tl="123" linkIndex="0" dir="r" state="o"/>
    <connection from="-299" to="300" fromLane="1" toLane="1" via=":123_1_0" tl="123" linkIndex="1" dir="s" state="o"/>
    <connection from="-299" to="300" fromLane="2" toLane="2" via=":123_1_1" tl="123" linkIndex="2" dir="s" state="o"/>
    <connection from="-299" to="-124" fromLane="2" toLane="1" via=":123_3_0" tl="123" linkIndex="3" dir="l" state="o"/>
    <connection from="-3" to="41" fromLane="1" toLane="1" via=":1_11_0" tl="1" linkIndex="11" dir="r" state="o"/>
    <connection from="-3" to="5" fromLane="1" toLane="1" via=":1_12_0" tl="1" linkIndex="12" dir="s" state="o"/>
    <connection from="-3" to="5" fromLane="1" toLane="2" via=":1_12_1" tl="1" linkIndex="13" dir="s" state="o"/>
    <connection from="-3" to="23" fromLane="1" toLane="1" via=":1_14_0" tl="1" linkIndex="14" dir="l" state="o"/>
    <connection from="-300" to="-124" fromLane="1" toLane="1" via=":123_8_0" tl="123" linkIndex="8" dir="r" state="o"/>
    <connection from="-300" to="299" fromLane="1" toLane="1" via=":123_9_0" tl="123" linkIndex="9" dir="s" state="o"/>
    <connection from="-300" to="310" fromLane="1" toLane="2" via=":123_10_0" tl="123" linkIndex="10" dir="l" state="o"/>
    <connection from="-310" to="300" fromLane="1" toLane="1" via=":123_11_0" tl="123" linkIndex="11" dir="r" state="o"/>
    <connection from="-310" to="-124" fromLane="1" toLane="1" via=":123_12_0" tl="123" linkIndex="12" dir="s" state="o"/>
    <connection from="-310" to="299" fromLane="2" toLane="1" via=":123_13_0" tl="123" linkIndex="13" dir="l" state="o"/>
    <connection from="-41" to="5" fromLane="1" toLane="1" via=":1_8_0" tl="1" linkIndex="8" dir="r" state="o"/>
    <connection from="-41" to="23" fromLane="1" toLane="1" via=":1_9_0" tl="1" linkIndex="9" dir="s" state="o"/>
    <connection from="-41" to="3" fromLane="1" toLane="2" via=":1_10_0" tl="1" linkIndex="10" dir="l" state="o"/>
    <connection from="-415" to="-112" fromLane="1" toLane="1" via=":111_0_0" dir="r" state="m"/>
    <connection from="-415" to="423" fromLane="2" toLane="1" via=":111_1_0" dir="l" state="m"/>
    <connection from="-423" to="415" fromLane="1" toLane="1" via=":111_2_0" dir="r" state="s"/>
    <connection from="-423" to="-112" fromLane="1" toLane="1" via=":111_3_0" dir="s" state="s"/>
    <connection from="-442" to="-249" fromLane="1" toLane="1" via=":248_0_0" tl="248" linkIndex="0" dir="r" state="o"/>
    <connection from="-442" to="-542" fromLane="1" toLane="1" via=":248_1_0" tl="248" linkIndex="1" dir="s" state="o"/>
    <connection from="-442" to="621" fromLane="1" toLane="2" via=":248_2_0" tl="248" linkIndex="2" dir="l" state="o"/>
    <connection from="-455" to="932" fromLane="1" toLane="1" via=":242_3_0" tl="242" linkIndex="3" dir="r" state="o"/>
    <connection from="-455" to="501" fromLane="1" toLane="1" via=":242_4_0" tl="242" linkIndex="4" dir="s" state="o"/>
    <connection from="-455" to="501" fromLane="1" toLane="2" via=":242_4_1" tl="242" linkIndex="5" dir="s" state="o"/>
    <connection from="-455" to="-243" fromLane="1" toLane="1" via=":242_6_0" tl="242" linkIndex="6" dir="l" state="o"/>
    <connection from="-458" to="-455" fromLane="1" toLane="1" via=":441_0_0" tl="441" linkIndex="0" dir="s" state="o"/>
    <connection from="-458" to="-442" fromLane="2" toLane="1" via=":441_1_0" tl="441" linkIndex="1" dir="l" state="o"/>
    <connection from="-46" to="-41" fromLane="1" toLane="1" via=":40_3_0" dir="s" state="M"/>
    <connection from="-46" to="93" fromLane="1" toLane="2" via=":40_4_0" dir="l" state="m"/>
    <connection from="-493" to="-298" fromLane="1" toLane="1" via=":297_5_0" dir="r" state="s"/>
    <connection from="-493" to="-300" fromLane="1" toLane="1" via=":297_6_0" dir="l" state="s"/>
    <connection from="-5" to="23" fromLane="1" toLane="1" via=":1_4_0" tl="1" linkIndex="4" dir="R" state="o"/>
    <connection from="-5" to="3" fromLane="1" toLane="1" via=":1_5_0" tl="1" linkIndex="5" dir="s" state="o"/>
    <connection from="-5" to="3" fromLane="2" toLane="2" via=":1_5_1" tl="1" linkIndex="6" dir="s" state="o"/>
    <connection from="-5" to="41" fromLane="2" toLane="2" via=":1_7_0" tl="1" linkIndex="7" dir="l" state="o"/>
    <connection from="-501" to="-243" fromLane="1" toLane="1" via=":242_10_0" tl="242" linkIndex="10" dir="r" state="o"/>
    <connection from="-501" to="455" fromLane="1" toLane="1" via=":242_11_0" tl="242" linkIndex="11" dir="s" state="o"/>
    <connection from="-501" to="455" fromLane="1" toLane="2" via=":242_11_1" tl="242" linkIndex="12" dir="s" state="o"/>
    <connection from="-501" to="932" fromLane="1" toLane="1" via=":242_13_0" tl="242" linkIndex="13" dir="l" state="o"/>
    <connection from="-515" to="-423" fromLane="1" toLane="1" via=":422_0_0" dir="r" state="M"/>
    <connection from="-519" to="-501" fromLane="1" toLane="1" via=":500_9_0" tl="500" linkIndex="9" dir="R" state="o"/>
    <connection from="-519" to="529" fromLane="1" toLane="1" via=":500_10_0" tl="500" linkIndex="10" dir="s" state="o"/>
    <connection from="-519" to="523" fromLane="2" toLane="1" via=":500_11_0" tl="500" linkIndex="11" dir="l" state="o"/>
    <connection from="-52" to="-46" fromLane="1" toLane="1" via=":45_2_0" tl="45" linkIndex="2" dir="r" state="o"/>
    <connection from="-52" to="54" fromLane="2" toLane="1" via=":45_3_0" tl="45" linkIndex="3" dir="s" state="o"/>
    <connection from="-523" to="519" fromLane="1" toLane="1" via=":500_0_0" tl="500" linkIndex="0" dir="r" state="o"/>
    <connection from="-523" to="-501" fromLane="1" toLane="1" via=":500_1_0" tl="500" linkIndex="1" dir="s" state="o"/>
    <connection from="-523" to="529" fromLane="2" toLane="1" via=":500_2_0" tl="500" linkIndex="2" dir="l" state="o"/>
    <connection from="-529" to="523" fromLane="1" toLane="1" via=":500_3_0" tl="500" linkIndex="3" dir="r" state="o"/>
    <connection from="-529" to="519" fromLane="1" toLane="1" via=":500_4_0" tl="500" linkIndex="4" dir="s" state="o"/>
    <connection from="-529" to="-501" fromLane="2" toLane="1" via=":500_5_0" tl="500" linkIndex="5" dir="l" state="o"/>
    <connection from="-533" to="-279" fromLane="1" toLane="1" via=":278_3_0" dir="r" state="s"/>
    <connection from="-533" to="-415" fromLane="1" toLane="2" via=":278_4_0" dir="l" state="s"/>
    <connection from="-54" to="52" fromLane="1" toLane="1" via=":45_4_0" tl="45" linkIndex="4" dir="s" state="o"/>
    <connection from="-54" to="-46" fromLane="2" toLane="1" via=":45_5_0" tl="45" linkIndex="5" dir="l" state="o"/>
    <connection from="-542" to="-533" fromLane="1" toLane="1" via=":514_0_0" tl="514" linkIndex="0" dir="r" state="o"/>
    <connection from="-542" to="-515" fromLane="1" toLane="1" via=":514_1_0" tl="514" linkIndex="1" dir="s" state="o"/>
    <connection from="-542" to="544" fromLane="1" toLane="2" via=":514_2_0" tl="514" linkIndex="2" dir="l" state="o"/>
    <connection from="-544" to="542" fromLane="1" toLane="1" via=":514_3_0" tl="514" linkIndex="3" dir="r" state="o"/>
    <connection from="-544" to="-533" fromLane="1" toLane="1" via=":514_4_0" tl="514" linkIndex="4" dir="s" state="o"/>
    <connection from="-544" to="-515" fromLane="2" toLane="1" via=":514_5_0" tl="514" linkIndex="5" dir="l" state="o"/>
    <connection from="-57" to="114" fromLane="1" toLane="1" via=":4_11_0" tl="4" linkIndex="11" dir="r" state="o"/>
    <connection from="-57" to="112" fromLane="1" toLane="1" via=":4_12_0" tl="4" linkIndex="12" dir="s" state="o"/>
    <connection from="-57" to="-5" fromLane="1" toLane="2" via=":4_13_0" tl="4" linkIndex="13" dir="l" state="o"/>
    <connection from="-597" to="-299" fromLane="1" toLane="1" via=":137_0_0" dir="s" state="M"/>
    <connection from="-597" to="-299" fromLane="2" toLane="2" via=":137_0_1" dir="s" state="M"/>
    <connection from="-597" to="-138" fromLane="2" toLane="1" via=":137_2_0" dir="l" state="m"/>
    <connection from="-606" to="-458" fromLane="1" toLane="1" via=":457_0_0" tl="457" linkIndex="0" dir="r" state="o"/>
    <connection from="-606" to="742" fromLane="2" toLane="1" via=":457_1_0" tl="457" linkIndex="1" dir="l" state="o"/>
    <connection from="-621" to="442" fromLane="1" toLane="1" via=":248_3_0" tl="248" linkIndex="3" dir="r" state="o"/>
    <connection from="-621" to="-249" fromLane="1" toLane="1" via=":248_4_0" tl="248" linkIndex="4" dir="s" state="o"/>
    <connection from="-621" to="-249" fromLane="1" toLane="2" via=":248_4_1" tl="248" linkIndex="5" dir="s" state="o"/>
    <connection from="-621" to="-542" fromLane="1" toLane="1" via=":248_6_0" tl="248" linkIndex="6" dir="l" state="o"/>
    <connection from="-729" to="-597" fromLane="1" toLane="1" via=":596_0_0" dir="l" state="M"/>
    <connection from="-729" to="-597" fromLane="1" toLane="2" via=":596_0_1" dir="l" state="M"/>
    <connection from="-736" to="-523" fromLane="1" toLane="1" via=":522_6_0" dir="r" state="m"/>
    <connection from="-736" to="-523" fromLane="2" toLane="2" via=":522_6_1" dir="r" state="m"/>
    <connection from="-736" to="-987" fromLane="2" toLane="2" via=":522_8_0" dir="l" state="m"/>
    <connection from="-742" to="606" fromLane="1" toLane="1" via=":457_2_0" tl="457" linkIndex="2" dir="r" state="o"/>
    <connection from="-742" to="-458" fromLane="1" toLane="1" via=":457_3_0" tl="457" linkIndex="3" dir="s" state="o"/>
    <connection from="-742" to="-458" fromLane="2" toLane="2" via=":457_3_1" tl="457" linkIndex="4" dir="s" state="o"/>
    <connection from="-753" to="-294" fromLane="1" toLane="1" via=":293_3_0" tl="293" linkIndex="3" dir="s" state="o"/>
    <connection from="-753" to="-294" fromLane="2" toLane="2" via=":293_3_1" tl="293" linkIndex="4" dir="s" state="o"/>
    <connection from="-753" to="1263" fromLane="2" toLane="2" via=":293_5_0" tl="293" linkIndex="5" dir="l" state="o"/>
    <connection from="-862" to="-729" fromLane="1" toLane="1" via=":518_0_0" dir="r" state="s"/>
    <connection from="-862" to="-519" fromLane="1" toLane="2" via=":518_1_0" dir="l" state="s"/>
    <connection from="-864" to="874" fromLane="1" toLane="1" via=":735_0_0" tl="735" linkIndex="0" dir="s" state="o"/>
    <connection from="-864" to="874" fromLane="1" toLane="2" via=":735_0_1" tl="735" linkIndex="1" dir="s" state="o"/>
    <connection from="-864" to="-862" fromLane="1" toLane="1" via=":735_2_0" tl="735" linkIndex="2" dir="L" state="o"/>
    <connection from="-864" to="-736" fromLane="2" toLane="2" via=":735_3_0" tl="735" linkIndex="3" dir="l" state="o"/>
    <connection from="-874" to="-862" fromLane="1" toLane="1" via=":735_10_0" tl="735" linkIndex="10" dir="r" state="o"/>
    <connection from="-874" to="-736" fromLane="1" toLane="2" via=":735_11_0" tl="735" linkIndex="11" dir="R" state="o"/>
    <connection from="-874" to="864" fromLane="2" toLane="1" via=":735_12_0" tl="735" linkIndex="12" dir="s" state="o"/>
    <connection from="-883" to="-606" fromLane="1" toLane="1" via=":605_11_0" tl="605" linkIndex="11" dir="r" state="o"/>
    <connection from="-883" to="899" fromLane="1" toLane="1" via=":605_12_0" tl="605" linkIndex="12" dir="s" state="o"/>
    <connection from="-883" to="899" fromLane="2" toLane="2" via=":605_12_1" tl="605" linkIndex="13" dir="s" state="o"/>
    <connection from="-883" to="887" fromLane="2" toLane="1" via=":605_14_0" tl="605" linkIndex="14" dir="l" state="o"/>
    <connection from="-887" to="883" fromLane="1" toLane="1" via=":605_0_0" tl="605" linkIndex="0" dir="r" state="o"/>
    <connection from="-887" to="-606" fromLane="1" toLane="1" via=":605_1_0" tl="605" linkIndex="1" dir="s" state="o"/>
    <connection from="-887" to="-606" fromLane="1" toLane="2" via=":605_1_1" tl="605" linkIndex="2" dir="s" state="o"/>
    <connection from="-887" to="899" fromLane="1" toLane="2" via=":605_3_0" tl="605" linkIndex="3" dir="l" state="o"/>
    <connection from="-899" to="887" fromLane="1" toLane="1" via=":605_4_0" tl="605" linkIndex="4" dir="r" state="o"/>
    <connection from="-899" to="883" fromLane="1" toLane="1" via=":605_5_0" tl="605" linkIndex="5" dir="s" state="o"/>
    <connection from="-899" to="883" fromLane="1" toLane="2" via=":605_5_1" tl="605" linkIndex="6" dir="s" state="o"/>
    <connection from="-899" to="-606" fromLane="1" toLane="2" via=":605_7_0" tl="605" linkIndex="7" dir="l" state="o"/>
    <connection from="-907" to="-753" fromLane="1" toLane="1" via=":752_3_0" dir="R" state="M"/>
    <connection from="-907" to="909" fromLane="1" toLane="1" via=":752_4_0" dir="s" state="m"/>
    <connection from="-909" to="907" fromLane="1" toLane="1" via=":752_5_0" dir="s" state="s"/>
    <connection from="-909" to="-753" fromLane="1" toLane="2" via=":752_6_0" dir="l" state="s"/>
    <connection from="-924" to="-864" fromLane="1" toLane="1" via=":863_0_0" dir="s" state="M"/>
    <connection from="-924" to="-864" fromLane="1" toLane="2" via=":863_0_1" dir="s" state="M"/>
    <connection from="-924" to="928" fromLane="1" toLane="2" via=":863_2_0" dir="l" state="m"/>
    <connection from="-928" to="924" fromLane="1" toLane="1" via=":863_3_0" dir="r" state="s"/>
    <connection from="-928" to="-864" fromLane="1" toLane="2" via=":863_4_0" dir="l" state="s"/>
    <connection from="-93" to="46" fromLane="1" toLane="1" via=":40_5_0" dir="r" state="s"/>
    <connection from="-93" to="-41" fromLane="1" toLane="1" via=":40_6_0" dir="l" state="s"/>
    <connection from="-932" to="501" fromLane="1" toLane="1" via=":242_0_0" tl="242" linkIndex="0" dir="r" state="o"/>
    <connection from="-932" to="-243" fromLane="1" toLane="1" via=":242_1_0" tl="242" linkIndex="1" dir="s" state="o"/>
    <connection from="-932" to="455" fromLane="2" toLane="2" via=":242_2_0" tl="242" linkIndex="2" dir="l" state="o"/>
    <connection from="-936" to="-932" fromLane="1" toLane="1" via=":882_12_0" tl="882" linkIndex="12" dir="r" state="o"/>
    <connection from="-936" to="-883" fromLane="1" toLane="1" via=":882_13_0" tl="882" linkIndex="13" dir="s" state="o"/>
    <connection from="-936" to="-883" fromLane="2" toLane="2" via=":882_13_1" tl="882" linkIndex="14" dir="s" state="o"/>
    <connection from="-936" to="942" fromLane="2" toLane="2" via=":882_15_0" tl="882" linkIndex="15" dir="l" state="o"/>
    <connection from="-942" to="936" fromLane="1" toLane="1" via=":882_0_0" tl="882" linkIndex="0" dir="r" state="o"/>
    <connection from="-942" to="-932" fromLane="1" toLane="1" via=":882_1_0" tl="882" linkIndex="1" dir="s" state="o"/>
    <connection from="-942" to="-932" fromLane="2" toLane="2" via=":882_1_1" tl="882" linkIndex="2" dir="s" state="o"/>
    <connection from="-942" to="-883" fromLane="2" toLane="2" via=":882_3_0" tl="882" linkIndex="3" dir="l" state="o"/>
    <connection from="-950" to="-907" fromLane="1" toLane="1" via=":906_3_0" dir="r" state="s"/>
    <connection from="-950" to="954" fromLane="1" toLane="2" via=":906_4_0" dir="l" state="s"/>
    <connection from="-954" to="950" fromLane="1" toLane="1" via=":906_5_0" dir="r" state="m"/>
    <connection from="-954" to="-907" fromLane="1" toLane="1" via=":906_6_0" dir="s" state="M"/>
    <connection from="-966" to="968" fromLane="1" toLane="1" via=":923_0_0" tl="923" linkIndex="0" dir="r" state="o"/>
    <connection from="-966" to="986" fromLane="1" toLane="1" via=":923_1_0" tl="923" linkIndex="1" dir="s" state="o"/>
    <connection from="-966" to="986" fromLane="2" toLane="2" via=":923_1_1" tl="923" linkIndex="2" dir="s" state="o"/>
    <connection from="-966" to="-924" fromLane="2" toLane="1" via=":923_3_0" tl="923" linkIndex="3" dir="L" state="o"/>
    <connection from="-968" to="986" fromLane="1" toLane="1" via=":923_10_0" tl="923" linkIndex="10" dir="r" state="o"/>
    <connection from="-968" to="-924" fromLane="1" toLane="1" via=":923_11_0" tl="923" linkIndex="11" dir="R" state="o"/>
    <connection from="-968" to="966" fromLane="2" toLane="1" via=":923_12_0" tl="923" linkIndex="12" dir="l" state="o"/>
    <connection from="-986" to="-924" fromLane="1" toLane="1" via=":923_7_0" tl="923" linkIndex="7" dir="r" state="o"/>
    <connection from="-986" to="966" fromLane="1" toLane="1" via=":923_8_0" tl="923" linkIndex="8" dir="s" state="o"/>
    <connection from="-986" to="968" fromLane="1" toLane="2" via=":923_9_0" tl="923" linkIndex="9" dir="l" state="o"/>
    <connection from="-987" to="999" fromLane="1" toLane="1" via=":927_6_0" tl="927" linkIndex="6" dir="r" state="o"/>
    <connection from="-987" to="1027" fromLane="1" toLane="1" via=":927_7_0" tl="927" linkIndex="7" dir="s" state="o"/>
    <connection from="-987" to="1027" fromLane="2" toLane="2" via=":927_7_1" tl="927" linkIndex="8" dir="s" state="o"/>
    <connection from="-987" to="-928" fromLane="2" toLane="1" via=":927_9_0" tl="927" linkIndex="9" dir="l" state="o"/>
    <connection from="-999" to="1027" fromLane="1" toLane="1" via=":927_3_0" tl="927" linkIndex="3" dir="r" state="o"/>
    <connection from="-999" to="-928" fromLane="1" toLane="1" via=":927_4_0" tl="927" linkIndex="4" dir="s" state="o"/>
    <connection from="-999" to="987" fromLane="2" toLane="1" via=":927_5_0" tl="927" linkIndex="5" dir="l" state="o"/>
    <connection from="103" to="-115" fromLane="1" toLane="1" via=":102_1_0" dir="r" state="m"/>
    <connection from="112" to="423" fromLane="1" toLane="1" via=":111_4_0" dir="s" state="s"/>
    <connection from="112" to="415" fromLane="1" toLane="1" via=":111_5_0" dir="l" state="s"/>
    <connection from="115" to="-103" fromLane="1" toLane="1" via=":102_0_0" dir="l" state="M"/>
    <connection from="117" to="279" fromLane="1" toLane="1" via=":116_11_0" tl="116" linkIndex="11" dir="r" state="o"/>
    <connection from="117" to="249" fromLane="1" toLane="2" via=":116_12_0" tl="116" linkIndex="12" dir="R" state="o"/>
    <connection from="117" to="243" fromLane="2" toLane="1" via=":116_13_0" tl="116" linkIndex="13" dir="s" state="o"/>
    <connection from="120" to="298" fromLane="1" toLane="1" via=":119_3_0" tl="119" linkIndex="3" dir="r" state="o"/>
    <connection from="120" to="294" fromLane="1" toLane="1" via=":119_4_0" tl="119" linkIndex="4" dir="s" state="o"/>
    <connection from="120" to="294" fromLane="1" toLane="2" via=":119_4_1" tl="119" linkIndex="5" dir="s" state="o"/>
    <connection from="120" to="282" fromLane="1" toLane="1" via=":119_6_0" tl="119" linkIndex="6" dir="l" state="o"/>
    <connection from="124" to="299" fromLane="1" toLane="1" via=":123_4_0" tl="123" linkIndex="4" dir="r" state="o"/>
    <connection from="124" to="310" fromLane="1" toLane="1" via=":123_5_0" tl="123" linkIndex="5" dir="s" state="o"/>
    <connection from="124" to="310" fromLane="1" toLane="2" via=":123_5_1" tl="123" linkIndex="6" dir="s" state="o"/>
    <connection from="124" to="300" fromLane="1" toLane="2" via=":123_7_0" tl="123" linkIndex="7" dir="l" state="o"/>
    <connection from="138" to="597" fromLane="1" toLane="1" via=":137_3_0" dir="r" state="s"/>
    <connection from="138" to="-299" fromLane="1" toLane="2" via=":137_4_0" dir="l" state="s"/>
    <connection from="23" to="117" fromLane="1" toLane="1" via=":22_3_0" dir="s" state="M"/>
    <connection from="23" to="117" fromLane="1" toLane="2" via=":22_3_1" dir="s" state="M"/>
    <connection from="23" to="115" fromLane="1" toLane="1" via=":22_5_0" dir="l" state="m"/>
    <connection from="243" to="455" fromLane="1" toLane="1" via=":242_7_0" tl="242" linkIndex="7" dir="r" state="o"/>
    <connection from="243" to="932" fromLane="1" toLane="1" via=":242_8_0" tl="242" linkIndex="8" dir="s" state="o"/>
    <connection from="243" to="501" fromLane="1" toLane="2" via=":242_9_0" tl="242" linkIndex="9" dir="l" state="o"/>
    <connection from="249" to="-542" fromLane="1" toLane="1" via=":248_11_0" tl="248" linkIndex="11" dir="r" state="o"/>
    <connection from="249" to="621" fromLane="1" toLane="1" via=":248_12_0" tl="248" linkIndex="12" dir="s" state="o"/>
    <connection from="249" to="621" fromLane="2" toLane="2" via=":248_12_1" tl="248" linkIndex="13" dir="s" state="o"/>
    <connection from="249" to="442" fromLane="2" toLane="2" via=":248_14_0" tl="248" linkIndex="14" dir="l" state="o"/>
    <connection from="279" to="-415" fromLane="1" toLane="1" via=":278_0_0" dir="s" state="M"/>
    <connection from="279" to="-415" fromLane="2" toLane="2" via=":278_0_1" dir="s" state="M"/>
    <connection from="279" to="533" fromLane="2" toLane="1" via=":278_2_0" dir="l" state="m"/>
    <connection from="294" to="1263" fromLane="1" toLane="1" via=":293_0_0" tl="293" linkIndex="0" dir="r" state="o"/>
    <connection from="294" to="753" fromLane="1" toLane="1" via=":293_1_0" tl="293" linkIndex="1" dir="s" state="o"/>
    <connection from="294" to="753" fromLane="2" toLane="2" via=":293_1_1" tl="293" linkIndex="2" dir="s" state="o"/>
    <connection from="298" to="-300" fromLane="1" toLane="1" via=":297_3_0" dir="r" state="s"/>
    <connection from="298" to="493" fromLane="1" toLane="2" via=":297_4_0" dir="l" state="s"/>
    <connection from="299" to="-138" fromLane="1" toLane="1" via=":137_5_0" dir="r" state="m"/>
    <connection from="299" to="597" fromLane="1" toLane="2" via=":137_6_0" dir="s" state="M"/>
    <connection from="3" to="103" fromLane="1" toLane="1" via=":2_2_0" dir="r" state="m"/>
    <connection from="3" to="138" fromLane="2" toLane="1" via=":2_3_0" dir="s" state="M"/>
    <connection from="300" to="493" fromLane="1" toLane="1" via=":297_0_0" dir="r" state="m"/>
    <connection from="300" to="493" fromLane="2" toLane="2" via=":297_0_1" dir="r" state="m"/>
    <connection from="300" to="-298" fromLane="2" toLane="2" via=":297_2_0" dir="l" state="m"/>
    <connection from="41" to="93" fromLane="1" toLane="1" via=":40_0_0" dir="r" state="m"/>
    <connection from="41" to="46" fromLane="1" toLane="1" via=":40_1_0" dir="s" state="M"/>
    <connection from="41" to="46" fromLane="2" toLane="2" via=":40_1_1" dir="s" state="M"/>
    <connection from="415" to="533" fromLane="1" toLane="1" via=":278_5_0" dir="r" state="m"/>
    <connection from="415" to="-279" fromLane="1" toLane="1" via=":278_6_0" dir="s" state="M"/>
    <connection from="423" to="515" fromLane="1" toLane="1" via=":422_1_0" dir="l" state="m"/>
    <connection from="442" to="458" fromLane="1" toLane="1" via=":441_2_0" tl="441" linkIndex="2" dir="r" state="o"/>
    <connection from="442" to="-455" fromLane="2" toLane="1" via=":441_3_0" tl="441" linkIndex="3" dir="l" state="o"/>
    <connection from="455" to="-442" fromLane="1" toLane="1" via=":441_4_0" tl="441" linkIndex="4" dir="r" state="o"/>
    <connection from="455" to="458" fromLane="1" toLane="1" via=":441_5_0" tl="441" linkIndex="5" dir="s" state="o"/>
    <connection from="455" to="458" fromLane="2" toLane="2" via=":441_5_1" tl="441" linkIndex="6" dir="s" state="o"/>
    <connection from="458" to="742" fromLane="1" toLane="1" via=":457_5_0" tl="457" linkIndex="5" dir="s" state="o"/>
    <connection from="458" to="606" fromLane="2" toLane="1" via=":457_6_0" tl="457" linkIndex="6" dir="l" state="o"/>
    <connection from="46" to="54" fromLane="1" toLane="1" via=":45_0_0" tl="45" linkIndex="0" dir="r" state="o"/>
    <connection from="46" to="52" fromLane="2" toLane="1" via=":45_1_0" tl="45" linkIndex="1" dir="l" state="o"/>
    <connection from="5" to="57" fromLane="1" toLane="1" via=":4_0_0" tl="4" linkIndex="0" dir="r" state="o"/>
    <connection from="5" to="114" fromLane="1" toLane="1" via=":4_1_0" tl="4" linkIndex="1" dir="s" state="o"/>
    <connection from="5" to="114" fromLane="2" toLane="2" via=":4_1_1" tl="4" linkIndex="2" dir="s" state="o"/>
    <connection from="5" to="112" fromLane="2" toLane="1" via=":4_3_0" tl="4" linkIndex="3" dir="l" state="o"/>
    <connection from="501" to="529" fromLane="1" toLane="1" via=":500_6_0" tl="500" linkIndex="6" dir="r" state="o"/>
    <connection from="501" to="523" fromLane="1" toLane="1" via=":500_7_0" tl="500" linkIndex="7" dir="R" state="o"/>
    <connection from="501" to="519" fromLane="2" toLane="1" via=":500_8_0" tl="500" linkIndex="8" dir="s" state="o"/>
    <connection from="515" to="544" fromLane="1" toLane="1" via=":514_6_0" tl="514" linkIndex="6" dir="r" state="o"/>
    <connection from="515" to="542" fromLane="1" toLane="1" via=":514_7_0" tl="514" linkIndex="7" dir="s" state="o"/>
    <connection from="515" to="542" fromLane="1" toLane="2" via=":514_7_1" tl="514" linkIndex="8" dir="s" state="o"/>
    <connection from="515" to="-533" fromLane="1" toLane="1" via=":514_9_0" tl="514" linkIndex="9" dir="l" state="o"/>
    <connection from="519" to="862" fromLane="1" toLane="1" via=":518_2_0" dir="r" state="m"/>
    <connection from="519" to="-729" fromLane="1" toLane="1" via=":518_3_0" dir="s" state="M"/>
    <connection from="52" to="-57" fromLane="1" toLane="1" via=":51_2_0" dir="l" state="m"/>
    <connection from="523" to="-987" fromLane="1" toLane="1" via=":522_3_0" dir="s" state="s"/>
    <connection from="523" to="-987" fromLane="1" toLane="2" via=":522_3_1" dir="s" state="s"/>
    <connection from="523" to="736" fromLane="1" toLane="1" via=":522_5_0" dir="l" state="s"/>
    <connection from="533" to="-515" fromLane="1" toLane="1" via=":514_10_0" tl="514" linkIndex="10" dir="r" state="o"/>
    <connection from="533" to="544" fromLane="1" toLane="1" via=":514_11_0" tl="514" linkIndex="11" dir="s" state="o"/>
    <connection from="533" to="544" fromLane="1" toLane="2" via=":514_11_1" tl="514" linkIndex="12" dir="s" state="o"/>
    <connection from="533" to="542" fromLane="1" toLane="2" via=":514_13_0" tl="514" linkIndex="13" dir="l" state="o"/>
    <connection from="54" to="124" fromLane="1" toLane="1" via=":53_3_0" dir="s" state="s"/>
    <connection from="54" to="120" fromLane="1" toLane="1" via=":53_4_0" dir="l" state="s"/>
    <connection from="542" to="621" fromLane="1" toLane="1" via=":248_7_0" tl="248" linkIndex="7" dir="r" state="o"/>
    <connection from="542" to="442" fromLane="1" toLane="1" via=":248_8_0" tl="248" linkIndex="8" dir="s" state="o"/>
    <connection from="542" to="442" fromLane="2" toLane="2" via=":248_8_1" tl="248" linkIndex="9" dir="s" state="o"/>
    <connection from="542" to="-249" fromLane="2" toLane="2" via=":248_10_0" tl="248" linkIndex="10" dir="l" state="o"/>
    <connection from="57" to="-52" fromLane="1" toLane="1" via=":51_0_0" dir="r" state="M"/>
    <connection from="57" to="-52" fromLane="1" toLane="2" via=":51_0_1" dir="r" state="M"/>
    <connection from="597" to="729" fromLane="1" toLane="1" via=":596_2_0" dir="r" state="m"/>
    <connection from="606" to="899" fromLane="1" toLane="1" via=":605_8_0" tl="605" linkIndex="8" dir="r" state="o"/>
    <connection from="606" to="887" fromLane="1" toLane="1" via=":605_9_0" tl="605" linkIndex="9" dir="s" state="o"/>
    <connection from="606" to="883" fromLane="1" toLane="2" via=":605_10_0" tl="605" linkIndex="10" dir="l" state="o"/>
    <connection from="729" to="-519" fromLane="1" toLane="1" via=":518_4_0" dir="s" state="M"/>
    <connection from="729" to="-519" fromLane="1" toLane="2" via=":518_4_1" dir="s" state="M"/>
    <connection from="729" to="862" fromLane="1" toLane="1" via=":518_6_0" dir="l" state="m"/>
    <connection from="736" to="864" fromLane="1" toLane="1" via=":735_4_0" tl="735" linkIndex="4" dir="r" state="o"/>
    <connection from="736" to="874" fromLane="1" toLane="2" via=":735_5_0" tl="735" linkIndex="5" dir="L" state="o"/>
    <connection from="736" to="-862" fromLane="1" toLane="1" via=":735_6_0" tl="735" linkIndex="6" dir="l" state="o"/>
    <connection from="753" to="909" fromLane="1" toLane="1" via=":752_0_0" dir="r" state="m"/>
    <connection from="753" to="907" fromLane="1" toLane="1" via=":752_1_0" dir="s" state="M"/>
    <connection from="753" to="907" fromLane="2" toLane="2" via=":752_1_1" dir="s" state="M"/>
    <connection from="862" to="-736" fromLane="1" toLane="1" via=":735_7_0" tl="735" linkIndex="7" dir="r" state="o"/>
    <connection from="862" to="864" fromLane="1" toLane="1" via=":735_8_0" tl="735" linkIndex="8" dir="s" state="o"/>
    <connection from="862" to="874" fromLane="1" toLane="2" via=":735_9_0" tl="735" linkIndex="9" dir="l" state="o"/>
    <connection from="864" to="928" fromLane="1" toLane="1" via=":863_5_0" dir="r" state="m"/>
    <connection from="864" to="924" fromLane="1" toLane="2" via=":863_6_0" dir="s" state="M"/>
    <connection from="883" to="942" fromLane="1" toLane="1" via=":882_4_0" tl="882" linkIndex="4" dir="r" state="o"/>
    <connection from="883" to="936" fromLane="1" toLane="1" via=":882_5_0" tl="882" linkIndex="5" dir="s" state="o"/>
    <connection from="883" to="936" fromLane="2" toLane="2" via=":882_5_1" tl="882" linkIndex="6" dir="s" state="o"/>
    <connection from="883" to="-932" fromLane="2" toLane="2" via=":882_7_0" tl="882" linkIndex="7" dir="l" state="o"/>
    <connection from="907" to="954" fromLane="1" toLane="1" via=":906_0_0" dir="s" state="M"/>
    <connection from="907" to="954" fromLane="2" toLane="2" via=":906_0_1" dir="s" state="M"/>
    <connection from="907" to="950" fromLane="2" toLane="2" via=":906_2_0" dir="l" state="m"/>
    <connection from="924" to="966" fromLane="1" toLane="1" via=":923_4_0" tl="923" linkIndex="4" dir="s" state="o"/>
    <connection from="924" to="968" fromLane="2" toLane="2" via=":923_5_0" tl="923" linkIndex="5" dir="L" state="o"/>
    <connection from="924" to="986" fromLane="2" toLane="2" via=":923_6_0" tl="923" linkIndex="6" dir="l" state="o"/>
    <connection from="928" to="987" fromLane="1" toLane="1" via=":927_10_0" tl="927" linkIndex="10" dir="r" state="o"/>
    <connection from="928" to="999" fromLane="1" toLane="1" via=":927_11_0" tl="927" linkIndex="11" dir="s" state="o"/>
    <connection from="928" to="1027" fromLane="2" toLane="2" via=":927_12_0" tl="927" linkIndex="12" dir="l" state="o"/>
    <connection from="932" to="-883" fromLane="1" toLane="1" via=":882_8_0" tl="882" linkIndex="8" dir="r" state="o"/>
    <connection from="932" to="942" fromLane="1" toLane="1" via=":882_9_0" tl="882" linkIndex="9" dir="s" state="o"/>
    <connection from="932" to="942" fromLane="1" toLane="2" via=":882_9_1" tl="882" linkIndex="10" dir="s" state="o"/>
    <connection from="932" to="936" fromLane="1" toLane="2" via=":882_11_0" tl="882" linkIndex="11" dir="l" state="o"/>
    <connection from="942" to="1236" fromLane="1" toLane="1" via=":941_4_0" tl="941" linkIndex="4" dir="s" state="o"/>
    <connection from="942" to="1250" fromLane="2" toLane="2" via=":941_5_0" tl="941" linkIndex="5" dir="l" state="o"/>
    <connection from="987" to="736" fromLane="1" toLane="1" via=":522_0_0" dir="r" state="s"/>
    <connection from="987" to="-523" fromLane="1" toLane="1" via=":522_1_0" dir="s" state="s"/>
    <connection from="987" to="-523" fromLane="1" toLane="2" via=":522_1_1" dir="s" state="s"/>

    <connection from=":1_0" to="3" fromLane="0" toLane="1" via=":1_15_0" dir="r" state="m"/>
    <connection from=":1_15" to="3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":1_1" to="41" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1_1" to="41" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1_3" to="5" fromLane="0" toLane="2" via=":1_16_0" dir="L" state="m"/>
    <connection from=":1_16" to="5" fromLane="0" toLane="2" dir="L" state="m"/>
    <connection from=":1_4" to="23" fromLane="0" toLane="1" via=":1_17_0" dir="R" state="m"/>
    <connection from=":1_17" to="23" fromLane="0" toLane="1" dir="R" state="m"/>
    <connection from=":1_5" to="3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1_5" to="3" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1_7" to="41" fromLane="0" toLane="2" via=":1_18_0" dir="l" state="m"/>
    <connection from=":1_18" to="41" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":1_8" to="5" fromLane="0" toLane="1" via=":1_19_0" dir="r" state="m"/>
    <connection from=":1_19" to="5" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":1_9" to="23" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1_10" to="3" fromLane="0" toLane="2" via=":1_20_0" dir="l" state="m"/>
    <connection from=":1_20" to="3" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":1_11" to="41" fromLane="0" toLane="1" via=":1_21_0" dir="r" state="m"/>
    <connection from=":1_21" to="41" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":1_12" to="5" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1_12" to="5" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1_14" to="23" fromLane="0" toLane="1" via=":1_22_0" dir="l" state="m"/>
    <connection from=":1_22" to="23" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":102_0" to="-103" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":102_1" to="-115" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":111_0" to="-112" fromLane="0" toLane="1" via=":111_6_0" dir="r" state="m"/>
    <connection from=":111_6" to="-112" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":111_1" to="423" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":111_2" to="415" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":111_3" to="-112" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":111_4" to="423" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":111_5" to="415" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":116_0" to="-117" fromLane="0" toLane="1" via=":116_14_0" dir="R" state="m"/>
    <connection from=":116_14" to="-117" fromLane="0" toLane="1" dir="R" state="m"/>
    <connection from=":116_1" to="279" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":116_1" to="279" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":116_3" to="249" fromLane="0" toLane="2" via=":116_15_0" dir="l" state="m"/>
    <connection from=":116_15" to="249" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":116_4" to="243" fromLane="0" toLane="1" via=":116_16_0" dir="r" state="m"/>
    <connection from=":116_16" to="243" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":116_5" to="-117" fromLane="0" toLane="1" via=":116_17_0" dir="L" state="m"/>
    <connection from=":116_17" to="-117" fromLane="0" toLane="1" dir="L" state="m"/>
    <connection from=":116_5" to="-117" fromLane="1" toLane="2" via=":116_17_1" dir="L" state="m"/>
    <connection from=":116_17" to="-117" fromLane="1" toLane="2" dir="L" state="m"/>
    <connection from=":116_7" to="279" fromLane="0" toLane="2" via=":116_18_0" dir="l" state="m"/>
    <connection from=":116_18" to="279" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":116_8" to="249" fromLane="0" toLane="1" via=":116_19_0" dir="r" state="m"/>
    <connection from=":116_19" to="249" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":116_9" to="243" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":116_10" to="-117" fromLane="0" toLane="2" via=":116_20_0" dir="l" state="m"/>
    <connection from=":116_20" to="-117" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":116_11" to="279" fromLane="0" toLane="1" via=":116_21_0" dir="r" state="m"/>
    <connection from=":116_21" to="279" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":116_12" to="249" fromLane="0" toLane="2" via=":116_22_0" dir="R" state="m"/>
    <connection from=":116_22" to="249" fromLane="0" toLane="2" dir="R" state="m"/>
    <connection from=":116_13" to="243" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":119_0" to="294" fromLane="0" toLane="1" via=":119_14_0" dir="r" state="m"/>
    <connection from=":119_14" to="294" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":119_1" to="282" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":119_2" to="-120" fromLane="0" toLane="2" via=":119_15_0" dir="l" state="m"/>
    <connection from=":119_15" to="-120" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":119_3" to="298" fromLane="0" toLane="1" via=":119_16_0" dir="r" state="m"/>
    <connection from=":119_16" to="298" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":119_4" to="294" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":119_4" to="294" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":119_6" to="282" fromLane="0" toLane="1" via=":119_17_0" dir="l" state="m"/>
    <connection from=":119_17" to="282" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":119_7" to="-120" fromLane="0" toLane="1" via=":119_18_0" dir="r" state="m"/>
    <connection from=":119_18" to="-120" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":119_8" to="298" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":119_9" to="294" fromLane="0" toLane="2" via=":119_19_0" dir="l" state="m"/>
    <connection from=":119_19" to="294" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":119_10" to="282" fromLane="0" toLane="1" via=":119_20_0" dir="r" state="m"/>
    <connection from=":119_20" to="282" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":119_11" to="-120" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":119_11" to="-120" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":119_13" to="298" fromLane="0" toLane="1" via=":119_21_0" dir="l" state="m"/>
    <connection from=":119_21" to="298" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":123_0" to="310" fromLane="0" toLane="1" via=":123_14_0" dir="r" state="m"/>
    <connection from=":123_14" to="310" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":123_1" to="300" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":123_1" to="300" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":123_3" to="-124" fromLane="0" toLane="1" via=":123_15_0" dir="l" state="m"/>
    <connection from=":123_15" to="-124" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":123_4" to="299" fromLane="0" toLane="1" via=":123_16_0" dir="r" state="m"/>
    <connection from=":123_16" to="299" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":123_5" to="310" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":123_5" to="310" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":123_7" to="300" fromLane="0" toLane="2" via=":123_17_0" dir="l" state="m"/>
    <connection from=":123_17" to="300" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":123_8" to="-124" fromLane="0" toLane="1" via=":123_18_0" dir="r" state="m"/>
    <connection from=":123_18" to="-124" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":123_9" to="299" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":123_10" to="310" fromLane="0" toLane="2" via=":123_19_0" dir="l" state="m"/>
    <connection from=":123_19" to="310" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":123_11" to="300" fromLane="0" toLane="1" via=":123_20_0" dir="r" state="m"/>
    <connection from=":123_20" to="300" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":123_12" to="-124" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":123_13" to="299" fromLane="0" toLane="1" via=":123_21_0" dir="l" state="m"/>
    <connection from=":123_21" to="299" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":137_0" to="-299" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":137_0" to="-299" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":137_2" to="-138" fromLane="0" toLane="1" via=":137_7_0" dir="l" state="m"/>
    <connection from=":137_7" to="-138" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":137_3" to="597" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":137_4" to="-299" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":137_5" to="-138" fromLane="0" toLane="1" via=":137_8_0" dir="r" state="m"/>
    <connection from=":137_8" to="-138" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":137_6" to="597" fromLane="0" toLane="2" dir="s" state="M"/>
    <connection from=":2_0" to="138" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":2_1" to="-3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":2_2" to="103" fromLane="0" toLane="1" via=":2_6_0" dir="r" state="m"/>
    <connection from=":2_6" to="103" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":2_3" to="138" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":2_4" to="-3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":2_5" to="103" fromLane="0" toLane="1" via=":2_7_0" dir="l" state="m"/>
    <connection from=":2_7" to="103" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":22_0" to="115" fromLane="0" toLane="1" via=":22_8_0" dir="r" state="m"/>
    <connection from=":22_8" to="115" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":22_1" to="-23" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":22_1" to="-23" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":22_3" to="117" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":22_3" to="117" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":22_5" to="115" fromLane="0" toLane="1" via=":22_9_0" dir="l" state="m"/>
    <connection from=":22_9" to="115" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":22_6" to="-23" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":22_7" to="117" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":242_0" to="501" fromLane="0" toLane="1" via=":242_14_0" dir="r" state="m"/>
    <connection from=":242_14" to="501" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":242_1" to="-243" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":242_2" to="455" fromLane="0" toLane="2" via=":242_15_0" dir="l" state="m"/>
    <connection from=":242_15" to="455" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":242_3" to="932" fromLane="0" toLane="1" via=":242_16_0" dir="r" state="m"/>
    <connection from=":242_16" to="932" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":242_4" to="501" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":242_4" to="501" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":242_6" to="-243" fromLane="0" toLane="1" via=":242_17_0" dir="l" state="m"/>
    <connection from=":242_17" to="-243" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":242_7" to="455" fromLane="0" toLane="1" via=":242_18_0" dir="r" state="m"/>
    <connection from=":242_18" to="455" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":242_8" to="932" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":242_9" to="501" fromLane="0" toLane="2" via=":242_19_0" dir="l" state="m"/>
    <connection from=":242_19" to="501" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":242_10" to="-243" fromLane="0" toLane="1" via=":242_20_0" dir="r" state="m"/>
    <connection from=":242_20" to="-243" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":242_11" to="455" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":242_11" to="455" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":242_13" to="932" fromLane="0" toLane="1" via=":242_21_0" dir="l" state="m"/>
    <connection from=":242_21" to="932" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":248_0" to="-249" fromLane="0" toLane="1" via=":248_15_0" dir="r" state="m"/>
    <connection from=":248_15" to="-249" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":248_1" to="-542" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":248_2" to="621" fromLane="0" toLane="2" via=":248_16_0" dir="l" state="m"/>
    <connection from=":248_16" to="621" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":248_3" to="442" fromLane="0" toLane="1" via=":248_17_0" dir="r" state="m"/>
    <connection from=":248_17" to="442" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":248_4" to="-249" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":248_4" to="-249" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":248_6" to="-542" fromLane="0" toLane="1" via=":248_18_0" dir="l" state="m"/>
    <connection from=":248_18" to="-542" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":248_7" to="621" fromLane="0" toLane="1" via=":248_19_0" dir="r" state="m"/>
    <connection from=":248_19" to="621" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":248_8" to="442" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":248_8" to="442" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":248_10" to="-249" fromLane="0" toLane="2" via=":248_20_0" dir="l" state="m"/>
    <connection from=":248_20" to="-249" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":248_11" to="-542" fromLane="0" toLane="1" via=":248_21_0" dir="r" state="m"/>
    <connection from=":248_21" to="-542" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":248_12" to="621" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":248_12" to="621" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":248_14" to="442" fromLane="0" toLane="2" via=":248_22_0" dir="l" state="m"/>
    <connection from=":248_22" to="442" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":278_0" to="-415" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":278_0" to="-415" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":278_2" to="533" fromLane="0" toLane="1" via=":278_7_0" dir="l" state="m"/>
    <connection from=":278_7" to="533" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":278_3" to="-279" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":278_4" to="-415" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":278_5" to="533" fromLane="0" toLane="1" via=":278_8_0" dir="r" state="m"/>
    <connection from=":278_8" to="533" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":278_6" to="-279" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":293_0" to="1263" fromLane="0" toLane="1" via=":293_8_0" dir="r" state="m"/>
    <connection from=":293_8" to="1263" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":293_1" to="753" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":293_1" to="753" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":293_3" to="-294" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":293_3" to="-294" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":293_5" to="1263" fromLane="0" toLane="2" via=":293_9_0" dir="l" state="m"/>
    <connection from=":293_9" to="1263" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":293_6" to="753" fromLane="0" toLane="1" via=":293_10_0" dir="r" state="m"/>
    <connection from=":293_10" to="753" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":293_7" to="-294" fromLane="0" toLane="2" via=":293_11_0" dir="l" state="m"/>
    <connection from=":293_11" to="-294" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":297_0" to="493" fromLane="0" toLane="1" via=":297_7_0" dir="r" state="m"/>
    <connection from=":297_7" to="493" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":297_0" to="493" fromLane="1" toLane="2" via=":297_7_1" dir="r" state="m"/>
    <connection from=":297_7" to="493" fromLane="1" toLane="2" dir="r" state="m"/>
    <connection from=":297_2" to="-298" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":297_3" to="-300" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":297_4" to="493" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":297_5" to="-298" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":297_6" to="-300" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":4_0" to="57" fromLane="0" toLane="1" via=":4_14_0" dir="r" state="m"/>
    <connection from=":4_14" to="57" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":4_1" to="114" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":4_1" to="114" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":4_3" to="112" fromLane="0" toLane="1" via=":4_15_0" dir="l" state="m"/>
    <connection from=":4_15" to="112" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":4_4" to="-5" fromLane="0" toLane="1" via=":4_16_0" dir="r" state="m"/>
    <connection from=":4_16" to="-5" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":4_5" to="57" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":4_6" to="114" fromLane="0" toLane="2" via=":4_17_0" dir="l" state="m"/>
    <connection from=":4_17" to="114" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":4_7" to="112" fromLane="0" toLane="1" via=":4_18_0" dir="r" state="m"/>
    <connection from=":4_18" to="112" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":4_8" to="-5" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":4_8" to="-5" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":4_10" to="57" fromLane="0" toLane="1" via=":4_19_0" dir="l" state="m"/>
    <connection from=":4_19" to="57" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":4_11" to="114" fromLane="0" toLane="1" via=":4_20_0" dir="r" state="m"/>
    <connection from=":4_20" to="114" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":4_12" to="112" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":4_13" to="-5" fromLane="0" toLane="2" via=":4_21_0" dir="l" state="m"/>
    <connection from=":4_21" to="-5" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":40_0" to="93" fromLane="0" toLane="1" via=":40_7_0" dir="r" state="m"/>
    <connection from=":40_7" to="93" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":40_1" to="46" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":40_1" to="46" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":40_3" to="-41" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":40_4" to="93" fromLane="0" toLane="2" via=":40_8_0" dir="l" state="m"/>
    <connection from=":40_8" to="93" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":40_5" to="46" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":40_6" to="-41" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":422_0" to="-423" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":422_1" to="515" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":441_0" to="-455" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":441_1" to="-442" fromLane="0" toLane="1" via=":441_7_0" dir="l" state="m"/>
    <connection from=":441_7" to="-442" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":441_2" to="458" fromLane="0" toLane="1" via=":441_8_0" dir="r" state="m"/>
    <connection from=":441_8" to="458" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":441_3" to="-455" fromLane="0" toLane="1" via=":441_9_0" dir="l" state="m"/>
    <connection from=":441_9" to="-455" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":441_4" to="-442" fromLane="0" toLane="1" via=":441_10_0" dir="r" state="m"/>
    <connection from=":441_10" to="-442" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":441_5" to="458" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":441_5" to="458" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":45_0" to="54" fromLane="0" toLane="1" via=":45_6_0" dir="r" state="m"/>
    <connection from=":45_6" to="54" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":45_1" to="52" fromLane="0" toLane="1" via=":45_7_0" dir="l" state="m"/>
    <connection from=":45_7" to="52" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":45_2" to="-46" fromLane="0" toLane="1" via=":45_8_0" dir="r" state="m"/>
    <connection from=":45_8" to="-46" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":45_3" to="54" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":45_4" to="52" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":45_5" to="-46" fromLane="0" toLane="1" via=":45_9_0" dir="l" state="m"/>
    <connection from=":45_9" to="-46" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":457_0" to="-458" fromLane="0" toLane="1" via=":457_7_0" dir="r" state="m"/>
    <connection from=":457_7" to="-458" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":457_1" to="742" fromLane="0" toLane="1" via=":457_8_0" dir="l" state="m"/>
    <connection from=":457_8" to="742" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":457_2" to="606" fromLane="0" toLane="1" via=":457_9_0" dir="r" state="m"/>
    <connection from=":457_9" to="606" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":457_3" to="-458" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":457_3" to="-458" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":457_5" to="742" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":457_6" to="606" fromLane="0" toLane="1" via=":457_10_0" dir="l" state="m"/>
    <connection from=":457_10" to="606" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":500_0" to="519" fromLane="0" toLane="1" via=":500_12_0" dir="r" state="m"/>
    <connection from=":500_12" to="519" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":500_1" to="-501" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":500_2" to="529" fromLane="0" toLane="1" via=":500_13_0" dir="l" state="m"/>
    <connection from=":500_13" to="529" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":500_3" to="523" fromLane="0" toLane="1" via=":500_14_0" dir="r" state="m"/>
    <connection from=":500_14" to="523" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":500_4" to="519" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":500_5" to="-501" fromLane="0" toLane="1" via=":500_15_0" dir="l" state="m"/>
    <connection from=":500_15" to="-501" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":500_6" to="529" fromLane="0" toLane="1" via=":500_16_0" dir="r" state="m"/>
    <connection from=":500_16" to="529" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":500_7" to="523" fromLane="0" toLane="1" via=":500_17_0" dir="R" state="m"/>
    <connection from=":500_17" to="523" fromLane="0" toLane="1" dir="R" state="m"/>
    <connection from=":500_8" to="519" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":500_9" to="-501" fromLane="0" toLane="1" via=":500_18_0" dir="R" state="m"/>
    <connection from=":500_18" to="-501" fromLane="0" toLane="1" dir="R" state="m"/>
    <connection from=":500_10" to="529" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":500_11" to="523" fromLane="0" toLane="1" via=":500_19_0" dir="l" state="m"/>
    <connection from=":500_19" to="523" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":51_0" to="-52" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":51_0" to="-52" fromLane="1" toLane="2" dir="r" state="M"/>
    <connection from=":51_2" to="-57" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":514_0" to="-533" fromLane="0" toLane="1" via=":514_14_0" dir="r" state="m"/>
    <connection from=":514_14" to="-533" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":514_1" to="-515" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":514_2" to="544" fromLane="0" toLane="2" via=":514_15_0" dir="l" state="m"/>
    <connection from=":514_15" to="544" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":514_3" to="542" fromLane="0" toLane="1" via=":514_16_0" dir="r" state="m"/>
    <connection from=":514_16" to="542" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":514_4" to="-533" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":514_5" to="-515" fromLane="0" toLane="1" via=":514_17_0" dir="l" state="m"/>
    <connection from=":514_17" to="-515" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":514_6" to="544" fromLane="0" toLane="1" via=":514_18_0" dir="r" state="m"/>
    <connection from=":514_18" to="544" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":514_7" to="542" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":514_7" to="542" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":514_9" to="-533" fromLane="0" toLane="1" via=":514_19_0" dir="l" state="m"/>
    <connection from=":514_19" to="-533" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":514_10" to="-515" fromLane="0" toLane="1" via=":514_20_0" dir="r" state="m"/>
    <connection from=":514_20" to="-515" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":514_11" to="544" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":514_11" to="544" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":514_13" to="542" fromLane="0" toLane="2" via=":514_21_0" dir="l" state="m"/>
    <connection from=":514_21" to="542" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":518_0" to="-729" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":518_1" to="-519" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":518_2" to="862" fromLane="0" toLane="1" via=":518_7_0" dir="r" state="m"/>
    <connection from=":518_7" to="862" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":518_3" to="-729" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":518_4" to="-519" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":518_4" to="-519" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":518_6" to="862" fromLane="0" toLane="1" via=":518_8_0" dir="l" state="m"/>
    <connection from=":518_8" to="862" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":522_0" to="736" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":522_1" to="-523" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":522_1" to="-523" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":522_3" to="-987" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":522_3" to="-987" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":522_5" to="736" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":522_6" to="-523" fromLane="0" toLane="1" via=":522_9_0" dir="r" state="m"/>
    <connection from=":522_9" to="-523" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":522_6" to="-523" fromLane="1" toLane="2" via=":522_9_1" dir="r" state="m"/>
    <connection from=":522_9" to="-523" fromLane="1" toLane="2" dir="r" state="m"/>
    <connection from=":522_8" to="-987" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":53_0" to="120" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":53_1" to="-54" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":53_1" to="-54" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":53_3" to="124" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":53_4" to="120" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":53_5" to="-54" fromLane="0" toLane="1" via=":53_8_0" dir="r" state="m"/>
    <connection from=":53_8" to="-54" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":53_5" to="-54" fromLane="1" toLane="2" via=":53_8_1" dir="r" state="m"/>
    <connection from=":53_8" to="-54" fromLane="1" toLane="2" dir="r" state="m"/>
    <connection from=":53_7" to="124" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":596_0" to="-597" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":596_0" to="-597" fromLane="1" toLane="2" dir="l" state="M"/>
    <connection from=":596_2" to="729" fromLane="0" toLane="1" via=":596_3_0" dir="r" state="m"/>
    <connection from=":596_3" to="729" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":605_0" to="883" fromLane="0" toLane="1" via=":605_15_0" dir="r" state="m"/>
    <connection from=":605_15" to="883" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":605_1" to="-606" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":605_1" to="-606" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":605_3" to="899" fromLane="0" toLane="2" via=":605_16_0" dir="l" state="m"/>
    <connection from=":605_16" to="899" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":605_4" to="887" fromLane="0" toLane="1" via=":605_17_0" dir="r" state="m"/>
    <connection from=":605_17" to="887" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":605_5" to="883" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":605_5" to="883" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":605_7" to="-606" fromLane="0" toLane="2" via=":605_18_0" dir="l" state="m"/>
    <connection from=":605_18" to="-606" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":605_8" to="899" fromLane="0" toLane="1" via=":605_19_0" dir="r" state="m"/>
    <connection from=":605_19" to="899" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":605_9" to="887" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":605_10" to="883" fromLane="0" toLane="2" via=":605_20_0" dir="l" state="m"/>
    <connection from=":605_20" to="883" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":605_11" to="-606" fromLane="0" toLane="1" via=":605_21_0" dir="r" state="m"/>
    <connection from=":605_21" to="-606" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":605_12" to="899" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":605_12" to="899" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":605_14" to="887" fromLane="0" toLane="1" via=":605_22_0" dir="l" state="m"/>
    <connection from=":605_22" to="887" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":735_0" to="874" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":735_0" to="874" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":735_2" to="-862" fromLane="0" toLane="1" via=":735_13_0" dir="L" state="m"/>
    <connection from=":735_13" to="-862" fromLane="0" toLane="1" dir="L" state="m"/>
    <connection from=":735_3" to="-736" fromLane="0" toLane="2" via=":735_14_0" dir="l" state="m"/>
    <connection from=":735_14" to="-736" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":735_4" to="864" fromLane="0" toLane="1" via=":735_15_0" dir="r" state="m"/>
    <connection from=":735_15" to="864" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":735_5" to="874" fromLane="0" toLane="2" via=":735_16_0" dir="L" state="m"/>
    <connection from=":735_16" to="874" fromLane="0" toLane="2" dir="L" state="m"/>
    <connection from=":735_6" to="-862" fromLane="0" toLane="1" via=":735_17_0" dir="l" state="m"/>
    <connection from=":735_17" to="-862" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":735_7" to="-736" fromLane="0" toLane="1" via=":735_18_0" dir="r" state="m"/>
    <connection from=":735_18" to="-736" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":735_8" to="864" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":735_9" to="874" fromLane="0" toLane="2" via=":735_19_0" dir="l" state="m"/>
    <connection from=":735_19" to="874" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":735_10" to="-862" fromLane="0" toLane="1" via=":735_20_0" dir="r" state="m"/>
    <connection from=":735_20" to="-862" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":735_11" to="-736" fromLane="0" toLane="2" via=":735_21_0" dir="R" state="m"/>
    <connection from=":735_21" to="-736" fromLane="0" toLane="2" dir="R" state="m"/>
    <connection from=":735_12" to="864" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":752_0" to="909" fromLane="0" toLane="1" via=":752_7_0" dir="r" state="m"/>
    <connection from=":752_7" to="909" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":752_1" to="907" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":752_1" to="907" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":752_3" to="-753" fromLane="0" toLane="1" via=":752_8_0" dir="R" state="m"/>
    <connection from=":752_8" to="-753" fromLane="0" toLane="1" dir="R" state="m"/>
    <connection from=":752_4" to="909" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":752_5" to="907" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":752_6" to="-753" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":863_0" to="-864" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":863_0" to="-864" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":863_2" to="928" fromLane="0" toLane="2" via=":863_7_0" dir="l" state="m"/>
    <connection from=":863_7" to="928" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":863_3" to="924" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":863_4" to="-864" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":863_5" to="928" fromLane="0" toLane="1" via=":863_8_0" dir="r" state="m"/>
    <connection from=":863_8" to="928" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":863_6" to="924" fromLane="0" toLane="2" dir="s" state="M"/>
    <connection from=":882_0" to="936" fromLane="0" toLane="1" via=":882_16_0" dir="r" state="m"/>
    <connection from=":882_16" to="936" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":882_1" to="-932" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":882_1" to="-932" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":882_3" to="-883" fromLane="0" toLane="2" via=":882_17_0" dir="l" state="m"/>
    <connection from=":882_17" to="-883" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":882_4" to="942" fromLane="0" toLane="1" via=":882_18_0" dir="r" state="m"/>
    <connection from=":882_18" to="942" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":882_5" to="936" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":882_5" to="936" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":882_7" to="-932" fromLane="0" toLane="2" via=":882_19_0" dir="l" state="m"/>
    <connection from=":882_19" to="-932" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":882_8" to="-883" fromLane="0" toLane="1" via=":882_20_0" dir="r" state="m"/>
    <connection from=":882_20" to="-883" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":882_9" to="942" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":882_9" to="942" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":882_11" to="936" fromLane="0" toLane="2" via=":882_21_0" dir="l" state="m"/>
    <connection from=":882_21" to="936" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":882_12" to="-932" fromLane="0" toLane="1" via=":882_22_0" dir="r" state="m"/>
    <connection from=":882_22" to="-932" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":882_13" to="-883" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":882_13" to="-883" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":882_15" to="942" fromLane="0" toLane="2" via=":882_23_0" dir="l" state="m"/>
    <connection from=":882_23" to="942" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":906_0" to="954" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":906_0" to="954" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":906_2" to="950" fromLane="0" toLane="2" via=":906_7_0" dir="l" state="m"/>
    <connection from=":906_7" to="950" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":906_3" to="-907" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":906_4" to="954" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":906_5" to="950" fromLane="0" toLane="1" via=":906_8_0" dir="r" state="m"/>
    <connection from=":906_8" to="950" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":906_6" to="-907" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":923_0" to="968" fromLane="0" toLane="1" via=":923_13_0" dir="r" state="m"/>
    <connection from=":923_13" to="968" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":923_1" to="986" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":923_1" to="986" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":923_3" to="-924" fromLane="0" toLane="1" via=":923_14_0" dir="L" state="m"/>
    <connection from=":923_14" to="-924" fromLane="0" toLane="1" dir="L" state="m"/>
    <connection from=":923_4" to="966" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":923_5" to="968" fromLane="0" toLane="2" via=":923_15_0" dir="L" state="m"/>
    <connection from=":923_15" to="968" fromLane="0" toLane="2" dir="L" state="m"/>
    <connection from=":923_6" to="986" fromLane="0" toLane="2" via=":923_16_0" dir="l" state="m"/>
    <connection from=":923_16" to="986" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":923_7" to="-924" fromLane="0" toLane="1" via=":923_17_0" dir="r" state="m"/>
    <connection from=":923_17" to="-924" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":923_8" to="966" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":923_9" to="968" fromLane="0" toLane="2" via=":923_18_0" dir="l" state="m"/>
    <connection from=":923_18" to="968" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":923_10" to="986" fromLane="0" toLane="1" via=":923_19_0" dir="r" state="m"/>
    <connection from=":923_19" to="986" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":923_11" to="-924" fromLane="0" toLane="1" via=":923_20_0" dir="R" state="m"/>
    <connection from=":923_20" to="-924" fromLane="0" toLane="1" dir="R" state="m"/>
    <connection from=":923_12" to="966" fromLane="0" toLane="1" via=":923_21_0" dir="l" state="m"/>
    <connection from=":923_21" to="966" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":927_0" to="-928" fromLane="0" toLane="1" via=":927_13_0" dir="r" state="m"/>
    <connection from=":927_13" to="-928" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":927_1" to="987" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":927_2" to="999" fromLane="0" toLane="1" via=":927_14_0" dir="l" state="m"/>
    <connection from=":927_14" to="999" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":927_3" to="1027" fromLane="0" toLane="1" via=":927_15_0" dir="r" state="m"/>
    <connection from=":927_15" to="1027" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":927_4" to="-928" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":927_5" to="987" fromLane="0" toLane="1" via=":927_16_0" dir="l" state="m"/>
    <connection from=":927_16" to="987" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":927_6" to="999" fromLane="0" toLane="1" via=":927_17_0" dir="r" state="m"/>
    <connection from=":927_17" to="999" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":927_7" to="1027" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":927_7" to="1027" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":927_9" to="-928" fromLane="0" toLane="1" via=":927_18_0" dir="l" state="m"/>
    <connection from=":927_18" to="-928" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":927_10" to="987" fromLane="0" toLane="1" via=":927_19_0" dir="r" state="m"/>
    <connection from=":927_19" to="987" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":927_11" to="999" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":927_12" to="1027" fromLane="0" toLane="2" via=":927_20_0" dir="l" state="m"/>
    <connection from=":927_20" to="1027" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":941_0" to="1250" fromLane="0" toLane="1" via=":941_8_0" dir="R" state="m"/>
    <connection from=":941_8" to="1250" fromLane="0" toLane="1" dir="R" state="m"/>
    <connection from=":941_0" to="1250" fromLane="1" toLane="2" via=":941_8_1" dir="R" state="m"/>
    <connection from=":941_8" to="1250" fromLane="1" toLane="2" dir="R" state="m"/>
    <connection from=":941_2" to="-942" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":941_2" to="-942" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":941_4" to="1236" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":941_5" to="1250" fromLane="0" toLane="2" via=":941_9_0" dir="l" state="m"/>
    <connection from=":941_9" to="1250" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":941_6" to="-942" fromLane="0" toLane="1" via=":941_10_0" dir="r" state="m"/>
    <connection from=":941_10" to="-942" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":941_7" to="1236" fromLane="0" toLane="1" dir="s" state="M"/>

    <connection from=":1_c0" to=":1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1_c1" to=":1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1_c2" to=":1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1_c3" to=":1_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1_w0" to=":1_c3" fromLane="0" toLane="0" tl="1" linkIndex="18" dir="s" state="M"/>
    <connection from=":1_w0" to="3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-23" to=":1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1_w1" to=":1_c0" fromLane="0" toLane="0" tl="1" linkIndex="15" dir="s" state="M"/>
    <connection from=":1_w1" to="23" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-5" to=":1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1_w2" to=":1_c1" fromLane="0" toLane="0" tl="1" linkIndex="16" dir="s" state="M"/>
    <connection from=":1_w2" to="5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-41" to=":1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1_w3" to=":1_c2" fromLane="0" toLane="0" tl="1" linkIndex="17" dir="s" state="M"/>
    <connection from=":1_w3" to="41" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-3" to=":1_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":102_c0" to=":102_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":102_w0" to="-103" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="115" to=":102_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":102_w1" to=":102_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":102_w1" to="-115" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="103" to=":102_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1026_w0" to="-1027" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1027" to=":1026_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":111_c0" to=":111_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":111_c1" to=":111_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":111_c2" to=":111_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":111_w0" to=":111_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":111_w0" to="-112" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-415" to=":111_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":111_w1" to=":111_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":111_w1" to="415" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-423" to=":111_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":111_w2" to=":111_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":111_w2" to="423" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="112" to=":111_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":113_w0" to="-114" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="114" to=":113_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":116_c0" to=":116_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":116_c1" to=":116_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":116_c2" to=":116_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":116_c3" to=":116_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":116_w0" to=":116_c3" fromLane="0" toLane="0" tl="116" linkIndex="17" dir="s" state="M"/>
    <connection from=":116_w0" to="-117" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-243" to=":116_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":116_w1" to=":116_c0" fromLane="0" toLane="0" tl="116" linkIndex="14" dir="s" state="M"/>
    <connection from=":116_w1" to="243" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-249" to=":116_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":116_w2" to=":116_c1" fromLane="0" toLane="0" tl="116" linkIndex="15" dir="s" state="M"/>
    <connection from=":116_w2" to="249" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-279" to=":116_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":116_w3" to=":116_c2" fromLane="0" toLane="0" tl="116" linkIndex="16" dir="s" state="M"/>
    <connection from=":116_w3" to="279" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="117" to=":116_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":119_c0" to=":119_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":119_c1" to=":119_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":119_c2" to=":119_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":119_c3" to=":119_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":119_w0" to=":119_c3" fromLane="0" toLane="0" tl="119" linkIndex="17" dir="s" state="M"/>
    <connection from=":119_w0" to="294" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-298" to=":119_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":119_w1" to=":119_c0" fromLane="0" toLane="0" tl="119" linkIndex="14" dir="s" state="M"/>
    <connection from=":119_w1" to="298" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="120" to=":119_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":119_w2" to=":119_c1" fromLane="0" toLane="0" tl="119" linkIndex="15" dir="s" state="M"/>
    <connection from=":119_w2" to="-120" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-282" to=":119_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":119_w3" to=":119_c2" fromLane="0" toLane="0" tl="119" linkIndex="16" dir="s" state="M"/>
    <connection from=":119_w3" to="282" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-294" to=":119_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":123_c0" to=":123_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":123_c1" to=":123_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":123_c2" to=":123_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":123_c3" to=":123_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":123_w0" to=":123_c3" fromLane="0" toLane="0" tl="123" linkIndex="17" dir="s" state="M"/>
    <connection from=":123_w0" to="310" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-299" to=":123_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":123_w1" to=":123_c0" fromLane="0" toLane="0" tl="123" linkIndex="14" dir="s" state="M"/>
    <connection from=":123_w1" to="299" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="124" to=":123_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":123_w2" to=":123_c1" fromLane="0" toLane="0" tl="123" linkIndex="15" dir="s" state="M"/>
    <connection from=":123_w2" to="-124" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-300" to=":123_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":123_w3" to=":123_c2" fromLane="0" toLane="0" tl="123" linkIndex="16" dir="s" state="M"/>
    <connection from=":123_w3" to="300" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-310" to=":123_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1235_w0" to="-1236" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1236" to=":1235_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1249_w0" to="-1250" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1250" to=":1249_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1262_w0" to="-1263" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1263" to=":1262_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":137_c0" to=":137_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":137_c1" to=":137_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":137_c2" to=":137_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":137_w0" to=":137_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":137_w0" to="-299" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-597" to=":137_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":137_w1" to=":137_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":137_w1" to="597" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="138" to=":137_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":137_w2" to=":137_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":137_w2" to="-138" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="299" to=":137_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2_c0" to=":2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2_c1" to=":2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2_c2" to=":2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2_w0" to=":2_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":2_w0" to="138" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-103" to=":2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2_w1" to=":2_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":2_w1" to="103" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="3" to=":2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2_w2" to=":2_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":2_w2" to="-3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-138" to=":2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":22_c0" to=":22_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":22_c1" to=":22_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":22_c2" to=":22_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":22_w0" to=":22_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":22_w0" to="115" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-117" to=":22_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":22_w1" to=":22_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":22_w1" to="117" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="23" to=":22_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":22_w2" to=":22_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":22_w2" to="-23" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-115" to=":22_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":242_c0" to=":242_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":242_c1" to=":242_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":242_c2" to=":242_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":242_c3" to=":242_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":242_w0" to=":242_c3" fromLane="0" toLane="0" tl="242" linkIndex="17" dir="s" state="M"/>
    <connection from=":242_w0" to="501" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-932" to=":242_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":242_w1" to=":242_c0" fromLane="0" toLane="0" tl="242" linkIndex="14" dir="s" state="M"/>
    <connection from=":242_w1" to="932" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-455" to=":242_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":242_w2" to=":242_c1" fromLane="0" toLane="0" tl="242" linkIndex="15" dir="s" state="M"/>
    <connection from=":242_w2" to="455" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="243" to=":242_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":242_w3" to=":242_c2" fromLane="0" toLane="0" tl="242" linkIndex="16" dir="s" state="M"/>
    <connection from=":242_w3" to="-243" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-501" to=":242_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":248_c0" to=":248_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":248_c1" to=":248_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":248_c2" to=":248_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":248_c3" to=":248_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":248_w0" to=":248_c3" fromLane="0" toLane="0" tl="248" linkIndex="18" dir="s" state="M"/>
    <connection from=":248_w0" to="-249" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-442" to=":248_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":248_w1" to=":248_c0" fromLane="0" toLane="0" tl="248" linkIndex="15" dir="s" state="M"/>
    <connection from=":248_w1" to="442" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-621" to=":248_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":248_w2" to=":248_c1" fromLane="0" toLane="0" tl="248" linkIndex="16" dir="s" state="M"/>
    <connection from=":248_w2" to="621" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="542" to=":248_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":248_w3" to=":248_c2" fromLane="0" toLane="0" tl="248" linkIndex="17" dir="s" state="M"/>
    <connection from=":248_w3" to="-542" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="249" to=":248_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":278_c0" to=":278_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":278_c1" to=":278_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":278_c2" to=":278_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":278_w0" to=":278_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":278_w0" to="-415" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="279" to=":278_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":278_w1" to=":278_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":278_w1" to="-279" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-533" to=":278_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":278_w2" to=":278_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":278_w2" to="533" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="415" to=":278_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":281_w0" to="-282" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="282" to=":281_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":293_c0" to=":293_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":293_c1" to=":293_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":293_c2" to=":293_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":293_w0" to=":293_c2" fromLane="0" toLane="0" tl="293" linkIndex="10" dir="s" state="M"/>
    <connection from=":293_w0" to="1263" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="294" to=":293_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":293_w1" to=":293_c0" fromLane="0" toLane="0" tl="293" linkIndex="8" dir="s" state="M"/>
    <connection from=":293_w1" to="-294" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-753" to=":293_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":293_w2" to=":293_c1" fromLane="0" toLane="0" tl="293" linkIndex="9" dir="s" state="M"/>
    <connection from=":293_w2" to="753" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1263" to=":293_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":297_c0" to=":297_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":297_c1" to=":297_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":297_c2" to=":297_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":297_w0" to=":297_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":297_w0" to="493" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="300" to=":297_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":297_w1" to=":297_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":297_w1" to="-300" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="298" to=":297_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":297_w2" to=":297_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":297_w2" to="-298" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-493" to=":297_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":309_w0" to="-310" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="310" to=":309_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":4_c0" to=":4_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":4_c1" to=":4_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":4_c2" to=":4_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":4_c3" to=":4_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":4_w0" to=":4_c3" fromLane="0" toLane="0" tl="4" linkIndex="17" dir="s" state="M"/>
    <connection from=":4_w0" to="57" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="5" to=":4_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":4_w1" to=":4_c0" fromLane="0" toLane="0" tl="4" linkIndex="14" dir="s" state="M"/>
    <connection from=":4_w1" to="-5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-112" to=":4_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":4_w2" to=":4_c1" fromLane="0" toLane="0" tl="4" linkIndex="15" dir="s" state="M"/>
    <connection from=":4_w2" to="112" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-114" to=":4_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":4_w3" to=":4_c2" fromLane="0" toLane="0" tl="4" linkIndex="16" dir="s" state="M"/>
    <connection from=":4_w3" to="114" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-57" to=":4_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":40_c0" to=":40_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":40_c1" to=":40_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":40_c2" to=":40_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":40_w0" to=":40_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":40_w0" to="93" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="41" to=":40_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":40_w1" to=":40_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":40_w1" to="-41" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-46" to=":40_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":40_w2" to=":40_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":40_w2" to="46" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-93" to=":40_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":422_c0" to=":422_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":422_w0" to="-423" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-515" to=":422_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":422_w1" to=":422_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":422_w1" to="515" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="423" to=":422_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":441_c0" to=":441_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":441_c1" to=":441_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":441_c2" to=":441_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":441_w0" to=":441_c2" fromLane="0" toLane="0" tl="441" linkIndex="9" dir="s" state="M"/>
    <connection from=":441_w0" to="-455" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-458" to=":441_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":441_w1" to=":441_c0" fromLane="0" toLane="0" tl="441" linkIndex="7" dir="s" state="M"/>
    <connection from=":441_w1" to="458" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="442" to=":441_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":441_w2" to=":441_c1" fromLane="0" toLane="0" tl="441" linkIndex="8" dir="s" state="M"/>
    <connection from=":441_w2" to="-442" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="455" to=":441_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":45_c0" to=":45_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":45_c1" to=":45_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":45_c2" to=":45_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":45_w0" to=":45_c2" fromLane="0" toLane="0" tl="45" linkIndex="8" dir="s" state="M"/>
    <connection from=":45_w0" to="54" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="46" to=":45_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":45_w1" to=":45_c0" fromLane="0" toLane="0" tl="45" linkIndex="6" dir="s" state="M"/>
    <connection from=":45_w1" to="-46" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-52" to=":45_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":45_w2" to=":45_c1" fromLane="0" toLane="0" tl="45" linkIndex="7" dir="s" state="M"/>
    <connection from=":45_w2" to="52" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-54" to=":45_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":457_c0" to=":457_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":457_c1" to=":457_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":457_c2" to=":457_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":457_w0" to=":457_c2" fromLane="0" toLane="0" tl="457" linkIndex="9" dir="s" state="M"/>
    <connection from=":457_w0" to="-458" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-606" to=":457_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":457_w1" to=":457_c0" fromLane="0" toLane="0" tl="457" linkIndex="7" dir="s" state="M"/>
    <connection from=":457_w1" to="606" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-742" to=":457_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":457_w2" to=":457_c1" fromLane="0" toLane="0" tl="457" linkIndex="8" dir="s" state="M"/>
    <connection from=":457_w2" to="742" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="458" to=":457_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":492_w0" to="-493" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="493" to=":492_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":500_c0" to=":500_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":500_c1" to=":500_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":500_c2" to=":500_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":500_c3" to=":500_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":500_w0" to=":500_c3" fromLane="0" toLane="0" tl="500" linkIndex="15" dir="s" state="M"/>
    <connection from=":500_w0" to="519" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-523" to=":500_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":500_w1" to=":500_c0" fromLane="0" toLane="0" tl="500" linkIndex="12" dir="s" state="M"/>
    <connection from=":500_w1" to="523" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-529" to=":500_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":500_w2" to=":500_c1" fromLane="0" toLane="0" tl="500" linkIndex="13" dir="s" state="M"/>
    <connection from=":500_w2" to="529" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="501" to=":500_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":500_w3" to=":500_c2" fromLane="0" toLane="0" tl="500" linkIndex="14" dir="s" state="M"/>
    <connection from=":500_w3" to="-501" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-519" to=":500_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":51_c0" to=":51_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":51_w0" to="-52" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="57" to=":51_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":51_w1" to=":51_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":51_w1" to="-57" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="52" to=":51_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":514_c0" to=":514_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":514_c1" to=":514_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":514_c2" to=":514_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":514_c3" to=":514_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":514_w0" to=":514_c3" fromLane="0" toLane="0" tl="514" linkIndex="17" dir="s" state="M"/>
    <connection from=":514_w0" to="-533" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-542" to=":514_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":514_w1" to=":514_c0" fromLane="0" toLane="0" tl="514" linkIndex="14" dir="s" state="M"/>
    <connection from=":514_w1" to="542" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-544" to=":514_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":514_w2" to=":514_c1" fromLane="0" toLane="0" tl="514" linkIndex="15" dir="s" state="M"/>
    <connection from=":514_w2" to="544" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="515" to=":514_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":514_w3" to=":514_c2" fromLane="0" toLane="0" tl="514" linkIndex="16" dir="s" state="M"/>
    <connection from=":514_w3" to="-515" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="533" to=":514_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":518_c0" to=":518_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":518_c1" to=":518_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":518_c2" to=":518_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":518_w0" to=":518_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":518_w0" to="-729" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-862" to=":518_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":518_w1" to=":518_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":518_w1" to="862" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="519" to=":518_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":518_w2" to=":518_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":518_w2" to="-519" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="729" to=":518_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":522_c0" to=":522_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":522_c1" to=":522_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":522_c2" to=":522_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":522_w0" to=":522_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":522_w0" to="736" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="987" to=":522_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":522_w1" to=":522_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":522_w1" to="-987" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="523" to=":522_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":522_w2" to=":522_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":522_w2" to="-523" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-736" to=":522_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":528_w0" to="-529" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="529" to=":528_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":53_c0" to=":53_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":53_c1" to=":53_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":53_c2" to=":53_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":53_w0" to=":53_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":53_w0" to="120" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-124" to=":53_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":53_w1" to=":53_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":53_w1" to="124" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="54" to=":53_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":53_w2" to=":53_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":53_w2" to="-54" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-120" to=":53_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":543_w0" to="-544" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="544" to=":543_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":596_c0" to=":596_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":596_w0" to="-597" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-729" to=":596_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":596_w1" to=":596_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":596_w1" to="729" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="597" to=":596_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":605_c0" to=":605_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":605_c1" to=":605_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":605_c2" to=":605_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":605_c3" to=":605_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":605_w0" to=":605_c3" fromLane="0" toLane="0" tl="605" linkIndex="18" dir="s" state="M"/>
    <connection from=":605_w0" to="883" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-887" to=":605_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":605_w1" to=":605_c0" fromLane="0" toLane="0" tl="605" linkIndex="15" dir="s" state="M"/>
    <connection from=":605_w1" to="887" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-899" to=":605_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":605_w2" to=":605_c1" fromLane="0" toLane="0" tl="605" linkIndex="16" dir="s" state="M"/>
    <connection from=":605_w2" to="899" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="606" to=":605_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":605_w3" to=":605_c2" fromLane="0" toLane="0" tl="605" linkIndex="17" dir="s" state="M"/>
    <connection from=":605_w3" to="-606" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-883" to=":605_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":620_w0" to="-621" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="621" to=":620_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":735_c0" to=":735_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":735_c1" to=":735_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":735_c2" to=":735_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":735_c3" to=":735_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":735_w0" to=":735_c3" fromLane="0" toLane="0" tl="735" linkIndex="16" dir="s" state="M"/>
    <connection from=":735_w0" to="874" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-864" to=":735_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":735_w1" to=":735_c0" fromLane="0" toLane="0" tl="735" linkIndex="13" dir="s" state="M"/>
    <connection from=":735_w1" to="864" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="736" to=":735_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":735_w2" to=":735_c1" fromLane="0" toLane="0" tl="735" linkIndex="14" dir="s" state="M"/>
    <connection from=":735_w2" to="-736" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="862" to=":735_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":735_w3" to=":735_c2" fromLane="0" toLane="0" tl="735" linkIndex="15" dir="s" state="M"/>
    <connection from=":735_w3" to="-862" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-874" to=":735_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":741_w0" to="-742" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="742" to=":741_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":752_c0" to=":752_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":752_c1" to=":752_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":752_c2" to=":752_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":752_w0" to=":752_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":752_w0" to="909" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="753" to=":752_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":752_w1" to=":752_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":752_w1" to="-753" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-907" to=":752_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":752_w2" to=":752_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":752_w2" to="907" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-909" to=":752_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":863_c0" to=":863_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":863_c1" to=":863_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":863_c2" to=":863_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":863_w0" to=":863_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":863_w0" to="-864" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-924" to=":863_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":863_w1" to=":863_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":863_w1" to="924" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-928" to=":863_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":863_w2" to=":863_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":863_w2" to="928" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="864" to=":863_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":873_w0" to="-874" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="874" to=":873_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":882_c0" to=":882_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":882_c1" to=":882_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":882_c2" to=":882_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":882_c3" to=":882_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":882_w0" to=":882_c3" fromLane="0" toLane="0" tl="882" linkIndex="19" dir="s" state="M"/>
    <connection from=":882_w0" to="936" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-942" to=":882_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":882_w1" to=":882_c0" fromLane="0" toLane="0" tl="882" linkIndex="16" dir="s" state="M"/>
    <connection from=":882_w1" to="942" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="883" to=":882_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":882_w2" to=":882_c1" fromLane="0" toLane="0" tl="882" linkIndex="17" dir="s" state="M"/>
    <connection from=":882_w2" to="-883" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="932" to=":882_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":882_w3" to=":882_c2" fromLane="0" toLane="0" tl="882" linkIndex="18" dir="s" state="M"/>
    <connection from=":882_w3" to="-932" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-936" to=":882_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":886_w0" to="-887" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="887" to=":886_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":898_w0" to="-899" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="899" to=":898_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":906_c0" to=":906_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":906_c1" to=":906_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":906_c2" to=":906_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":906_w0" to=":906_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":906_w0" to="954" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="907" to=":906_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":906_w1" to=":906_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":906_w1" to="-907" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-950" to=":906_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":906_w2" to=":906_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":906_w2" to="950" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-954" to=":906_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":908_w0" to="-909" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="909" to=":908_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":92_w0" to="-93" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="93" to=":92_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":923_c0" to=":923_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":923_c1" to=":923_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":923_c2" to=":923_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":923_c3" to=":923_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":923_w0" to=":923_c3" fromLane="0" toLane="0" tl="923" linkIndex="16" dir="s" state="M"/>
    <connection from=":923_w0" to="968" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-966" to=":923_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":923_w1" to=":923_c0" fromLane="0" toLane="0" tl="923" linkIndex="13" dir="s" state="M"/>
    <connection from=":923_w1" to="966" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="924" to=":923_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":923_w2" to=":923_c1" fromLane="0" toLane="0" tl="923" linkIndex="14" dir="s" state="M"/>
    <connection from=":923_w2" to="-924" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-986" to=":923_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":923_w3" to=":923_c2" fromLane="0" toLane="0" tl="923" linkIndex="15" dir="s" state="M"/>
    <connection from=":923_w3" to="986" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-968" to=":923_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":927_c0" to=":927_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":927_c1" to=":927_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":927_c2" to=":927_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":927_c3" to=":927_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":927_w0" to=":927_c3" fromLane="0" toLane="0" tl="927" linkIndex="16" dir="s" state="M"/>
    <connection from=":927_w0" to="-928" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1027" to=":927_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":927_w1" to=":927_c0" fromLane="0" toLane="0" tl="927" linkIndex="13" dir="s" state="M"/>
    <connection from=":927_w1" to="1027" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-999" to=":927_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":927_w2" to=":927_c1" fromLane="0" toLane="0" tl="927" linkIndex="14" dir="s" state="M"/>
    <connection from=":927_w2" to="999" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-987" to=":927_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":927_w3" to=":927_c2" fromLane="0" toLane="0" tl="927" linkIndex="15" dir="s" state="M"/>
    <connection from=":927_w3" to="987" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="928" to=":927_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":935_w0" to="-936" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="936" to=":935_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":941_c0" to=":941_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":941_c1" to=":941_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":941_c2" to=":941_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":941_w0" to=":941_c2" fromLane="0" toLane="0" tl="941" linkIndex="10" dir="s" state="M"/>
    <connection from=":941_w0" to="1250" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1236" to=":941_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":941_w1" to=":941_c0" fromLane="0" toLane="0" tl="941" linkIndex="8" dir="s" state="M"/>
    <connection from=":941_w1" to="1236" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="942" to=":941_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":941_w2" to=":941_c1" fromLane="0" toLane="0" tl="941" linkIndex="9" dir="s" state="M"/>
    <connection from=":941_w2" to="-942" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1250" to=":941_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":949_w0" to="-950" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="950" to=":949_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":953_w0" to="-954" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="954" to=":953_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":965_w0" to="-966" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="966" to=":965_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":967_w0" to="-968" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="968" to=":967_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":985_w0" to="-986" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="986" to=":985_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":998_w0" to="-999" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="999" to=":998_w0" fromLane="0" toLane="0" dir="s" state="M"/>
</net>
