<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-21T02:10:26.451792+00:00 by Eclipse SUMO netgenerate 1.28.0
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
        <output-file value="results/diagnosis/open_loop_turns/networks/screen_323.net.xml"/>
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
        <seed value="323"/>
    </random_number>

</netgenerateConfiguration>
-->

<net version="1.20" junctionCornerDetail="5" walkingareas="true" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="497.22,665.72" convBoundary="0.00,0.00,981.33,856.39" origBoundary="-497.22,-665.72,484.11,190.67" projParameter="!"/>

    <edge id=":1_0" function="internal">
        <lane id=":1_0_0" index="0" disallow="pedestrian" speed="7.03" length="8.65" shape="507.67,674.20 503.46,672.03 500.21,671.47 499.65,671.73"/>
    </edge>
    <edge id=":1_1" function="internal">
        <lane id=":1_1_0" index="0" disallow="pedestrian" speed="13.89" length="23.46" shape="507.67,674.20 502.20,670.70 497.92,667.66 493.95,664.23 489.45,659.58"/>
    </edge>
    <edge id=":1_2" function="internal">
        <lane id=":1_2_0" index="0" disallow="pedestrian" speed="8.47" length="6.13" shape="507.67,674.20 502.91,670.34"/>
    </edge>
    <edge id=":1_13" function="internal">
        <lane id=":1_13_0" index="0" disallow="pedestrian" speed="7.03" length="4.80" shape="499.65,671.73 497.95,672.50 496.66,675.13"/>
    </edge>
    <edge id=":1_14" function="internal">
        <lane id=":1_14_0" index="0" disallow="pedestrian" speed="8.47" length="14.86" shape="502.91,670.34 502.53,670.03 500.47,665.94 501.48,661.94 505.57,658.01"/>
    </edge>
    <edge id=":1_3" function="internal">
        <lane id=":1_3_0" index="0" disallow="pedestrian" speed="6.20" length="6.36" shape="509.20,663.28 506.91,665.38 506.18,667.45 506.58,668.43"/>
    </edge>
    <edge id=":1_4" function="internal">
        <lane id=":1_4_0" index="0" disallow="pedestrian" speed="13.89" length="18.05" shape="509.20,663.28 504.52,666.02 501.01,667.89 498.45,670.43 496.66,675.13"/>
    </edge>
    <edge id=":1_5" function="internal">
        <lane id=":1_5_0" index="0" disallow="pedestrian" speed="9.89" length="5.16" shape="507.39,660.65 502.81,663.04"/>
    </edge>
    <edge id=":1_15" function="internal">
        <lane id=":1_15_0" index="0" disallow="pedestrian" speed="6.20" length="4.24" shape="506.58,668.43 507.00,669.49 509.38,671.49"/>
    </edge>
    <edge id=":1_16" function="internal">
        <lane id=":1_16_0" index="0" disallow="pedestrian" speed="9.89" length="14.75" shape="502.81,663.04 502.36,663.27 497.70,663.97 493.40,662.74 489.45,659.58"/>
    </edge>
    <edge id=":1_6" function="internal">
        <lane id=":1_6_0" index="0" disallow="pedestrian" speed="8.12" length="9.12" shape="491.82,657.43 493.86,658.72 496.53,658.81 499.83,657.70 500.30,657.42"/>
    </edge>
    <edge id=":1_7" function="internal">
        <lane id=":1_7_0" index="0" disallow="pedestrian" speed="13.89" length="22.60" shape="491.82,657.43 496.21,661.99 499.95,665.23 504.01,668.08 509.38,671.49"/>
    </edge>
    <edge id=":1_8" function="internal">
        <lane id=":1_8_0" index="0" disallow="pedestrian" speed="12.37" length="5.03" shape="491.82,657.43 494.80,661.47"/>
    </edge>
    <edge id=":1_17" function="internal">
        <lane id=":1_17_0" index="0" disallow="pedestrian" speed="8.12" length="4.01" shape="500.30,657.42 503.75,655.38"/>
    </edge>
    <edge id=":1_18" function="internal">
        <lane id=":1_18_0" index="0" disallow="pedestrian" speed="12.37" length="14.10" shape="494.80,661.47 496.60,665.77 497.22,670.33 496.66,675.13"/>
    </edge>
    <edge id=":1_9" function="internal">
        <lane id=":1_9_0" index="0" disallow="pedestrian" speed="11.35" length="12.00" shape="493.54,674.40 494.01,670.39 493.48,666.58 491.96,662.98 491.84,662.82"/>
    </edge>
    <edge id=":1_10" function="internal">
        <lane id=":1_10_0" index="0" disallow="pedestrian" speed="13.89" length="21.79" shape="493.54,674.40 494.85,668.19 496.17,663.54 498.73,659.57 503.75,655.38"/>
        <lane id=":1_10_1" index="1" disallow="pedestrian" speed="13.89" length="21.79" shape="493.54,674.40 495.21,668.55 497.27,664.72 500.48,661.64 505.57,658.01"/>
    </edge>
    <edge id=":1_12" function="internal">
        <lane id=":1_12_0" index="0" disallow="pedestrian" speed="8.44" length="5.19" shape="493.54,674.40 495.52,670.01 495.83,669.82"/>
    </edge>
    <edge id=":1_19" function="internal">
        <lane id=":1_19_0" index="0" disallow="pedestrian" speed="11.35" length="4.02" shape="491.84,662.82 489.45,659.58"/>
    </edge>
    <edge id=":1_20" function="internal">
        <lane id=":1_20_0" index="0" disallow="pedestrian" speed="8.44" length="14.74" shape="495.83,669.82 498.82,668.06 503.44,668.55 509.38,671.49"/>
    </edge>
    <edge id=":1_c0" function="crossing" crossingEdges="25 -25">
        <lane id=":1_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="508.54,669.07 505.13,674.48" outlineShape="510.23,670.14 506.82,675.55 504.49,674.24 503.24,673.73 503.43,673.42 506.85,668.00 508.29,666.48 508.07,667.41 508.33,668.33 509.04,669.24"/>
    </edge>
    <edge id=":1_c1" function="crossing" crossingEdges="5 -5">
        <lane id=":1_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="501.20,655.20 508.47,665.73" outlineShape="502.79,653.98 510.17,664.68 508.97,665.54 508.29,666.48 508.07,667.41 508.33,668.33 506.82,666.87 499.55,656.33 499.39,656.11 500.54,655.53"/>
    </edge>
    <edge id=":1_c2" function="crossing" crossingEdges="3 -3">
        <lane id=":1_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="489.62,662.14 494.35,657.82" outlineShape="488.27,660.66 493.00,656.35 493.97,657.05 495.21,657.32 496.72,657.16 496.89,657.10 495.70,659.30 490.97,663.62 490.61,663.94 489.89,662.69"/>
    </edge>
    <edge id=":1_c3" function="crossing" crossingEdges="7 -7">
        <lane id=":1_c3_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="498.67,673.55 492.44,672.09" outlineShape="498.21,675.50 491.98,674.04 491.89,674.02 492.36,671.61 492.35,670.02 492.90,670.14 499.13,671.60 500.91,673.17 499.66,673.43 498.76,674.20"/>
    </edge>
    <edge id=":1_w0" function="walkingarea">
        <lane id=":1_w0_0" index="0" allow="pedestrian" speed="2.78" length="5.39" width="4.00" shape="498.21,675.50 500.16,675.96 505.75,677.24 506.82,675.55 504.49,674.24 502.53,673.44 500.91,673.17 499.66,673.43 498.76,674.20"/>
    </edge>
    <edge id=":1_w1" function="walkingarea">
        <lane id=":1_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.36" width="4.00" shape="510.23,670.14 511.30,668.44 511.25,666.24 510.11,664.60 508.97,665.54 508.29,666.48 508.07,667.41 508.33,668.33 509.04,669.24"/>
    </edge>
    <edge id=":1_w2" function="walkingarea">
        <lane id=":1_w2_0" index="0" allow="pedestrian" speed="2.78" length="6.22" width="4.00" shape="502.84,654.06 501.71,652.42 494.48,655.00 493.00,656.35 493.97,657.05 495.21,657.32 496.72,657.16 498.50,656.56 500.54,655.53"/>
    </edge>
    <edge id=":1_w3" function="walkingarea">
        <lane id=":1_w3_0" index="0" allow="pedestrian" speed="2.78" length="8.56" width="4.00" shape="488.27,660.66 486.79,662.01 490.04,673.58 491.98,674.04 492.36,671.61 492.34,669.26 491.92,666.99 491.11,664.80 489.89,662.69"/>
    </edge>
    <edge id=":1004_w0" function="walkingarea">
        <lane id=":1004_w0_0" index="0" allow="pedestrian" speed="2.78" length="11.60" width="2.00" shape="130.32,497.45 129.46,495.65 135.32,507.92 134.46,506.11"/>
    </edge>
    <edge id=":1114_0" function="internal">
        <lane id=":1114_0_0" index="0" disallow="pedestrian" speed="8.67" length="6.47" shape="79.34,578.15 78.41,575.70 76.89,573.73 75.78,572.94"/>
    </edge>
    <edge id=":1114_1" function="internal">
        <lane id=":1114_1_0" index="0" disallow="pedestrian" speed="13.89" length="15.50" shape="79.34,578.15 78.16,573.37 77.64,569.92 78.13,566.58 79.94,562.12"/>
        <lane id=":1114_1_1" index="1" disallow="pedestrian" speed="13.89" length="15.50" shape="82.45,577.41 81.41,573.26 80.91,570.27 81.28,567.37 82.83,563.50"/>
    </edge>
    <edge id=":1114_7" function="internal">
        <lane id=":1114_7_0" index="0" disallow="pedestrian" speed="8.67" length="4.10" shape="75.78,572.94 74.78,572.24 72.09,571.23"/>
    </edge>
    <edge id=":1114_3" function="internal">
        <lane id=":1114_3_0" index="0" disallow="pedestrian" speed="12.34" length="11.25" shape="88.60,566.26 86.97,569.21 85.74,571.32 85.18,573.50 85.57,576.66"/>
    </edge>
    <edge id=":1114_4" function="internal">
        <lane id=":1114_4_0" index="0" disallow="pedestrian" speed="8.68" length="2.67" shape="85.72,564.88 84.09,566.99"/>
    </edge>
    <edge id=":1114_8" function="internal">
        <lane id=":1114_8_0" index="0" disallow="pedestrian" speed="8.68" length="11.71" shape="84.09,566.99 83.87,567.27 81.12,568.61 77.46,568.90 72.90,568.13"/>
    </edge>
    <edge id=":1114_5" function="internal">
        <lane id=":1114_5_0" index="0" disallow="pedestrian" speed="6.46" length="3.09" shape="73.70,565.03 75.71,565.27 76.74,565.02"/>
    </edge>
    <edge id=":1114_6" function="internal">
        <lane id=":1114_6_0" index="0" disallow="pedestrian" speed="11.03" length="13.49" shape="73.70,565.03 78.07,566.69 81.51,569.19 84.00,572.51 84.15,572.89"/>
    </edge>
    <edge id=":1114_9" function="internal">
        <lane id=":1114_9_0" index="0" disallow="pedestrian" speed="6.46" length="4.48" shape="76.74,565.02 77.42,564.86 78.83,563.81 79.94,562.12"/>
    </edge>
    <edge id=":1114_10" function="internal">
        <lane id=":1114_10_0" index="0" disallow="pedestrian" speed="11.03" length="4.03" shape="84.15,572.89 85.57,576.66"/>
    </edge>
    <edge id=":1114_c0" function="crossing" crossingEdges="1468 -1468">
        <lane id=":1114_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="86.66,574.35 77.32,576.58" outlineShape="87.12,576.29 77.78,578.52 77.69,578.55 77.78,578.52 77.32,577.13 76.64,575.91 75.76,574.90 87.11,572.18 86.91,572.73 86.80,574.25"/>
    </edge>
    <edge id=":1114_c1" function="crossing" crossingEdges="-1115 1115">
        <lane id=":1114_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="77.64,563.23 89.19,568.75" outlineShape="78.50,561.43 90.05,566.95 89.02,568.84 88.10,570.28 88.02,570.41 88.32,570.56 76.77,565.04 75.06,563.64 75.94,563.60 76.72,563.36 77.41,562.92 78.00,562.27"/>
    </edge>
    <edge id=":1114_c2" function="crossing" crossingEdges="1474 -1474">
        <lane id=":1114_c2_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="73.63,573.27 76.03,563.98" outlineShape="71.69,572.77 74.10,563.48 75.06,563.64 75.94,563.60 76.72,563.36 77.41,562.92 78.00,562.27 77.97,564.48 75.57,573.78 75.36,574.58 74.61,573.99 73.26,573.29"/>
    </edge>
    <edge id=":1114_w0" function="walkingarea">
        <lane id=":1114_w0_0" index="0" allow="pedestrian" speed="2.78" length="4.94" width="4.00" shape="71.69,572.77 71.19,574.71 75.84,578.99 77.78,578.52 77.32,577.13 76.64,575.91 75.73,574.86 74.61,573.99 73.26,573.29"/>
    </edge>
    <edge id=":1114_w1" function="walkingarea">
        <lane id=":1114_w1_0" index="0" allow="pedestrian" speed="2.78" length="5.89" width="4.00" shape="87.12,576.29 89.07,575.83 91.85,567.81 90.05,566.95 89.02,568.84 88.10,570.28 87.37,571.49 86.91,572.73 86.80,574.25"/>
    </edge>
    <edge id=":1114_w2" function="walkingarea">
        <lane id=":1114_w2_0" index="0" allow="pedestrian" speed="2.78" length="2.76" width="4.00" shape="78.50,561.43 76.70,560.57 74.60,561.54 74.10,563.48 75.06,563.64 75.94,563.60 76.72,563.36 77.41,562.92 78.00,562.27"/>
    </edge>
    <edge id=":1116_w0" function="walkingarea">
        <lane id=":1116_w0_0" index="0" allow="pedestrian" speed="2.78" length="11.60" width="2.00" shape="27.38,393.81 28.54,392.18 20.64,403.25 21.80,401.62"/>
    </edge>
    <edge id=":1330_0" function="internal">
        <lane id=":1330_0_0" index="0" disallow="pedestrian" speed="6.20" length="6.34" shape="935.79,141.29 934.31,138.57 932.48,137.36 931.44,137.50"/>
    </edge>
    <edge id=":1330_1" function="internal">
        <lane id=":1330_1_0" index="0" disallow="pedestrian" speed="13.89" length="20.79" shape="935.79,141.29 933.21,135.35 931.34,131.15 930.55,126.86 931.22,120.65"/>
        <lane id=":1330_1_1" index="1" disallow="pedestrian" speed="13.89" length="20.79" shape="938.78,140.15 936.38,134.71 934.59,130.88 933.79,126.95 934.36,121.26"/>
    </edge>
    <edge id=":1330_9" function="internal">
        <lane id=":1330_9_0" index="0" disallow="pedestrian" speed="6.20" length="4.25" shape="931.44,137.50 930.30,137.66 927.79,139.46"/>
    </edge>
    <edge id=":1330_3" function="internal">
        <lane id=":1330_3_0" index="0" disallow="pedestrian" speed="13.89" length="12.37" shape="940.64,122.49 940.25,127.15 941.07,130.33 942.72,133.44 943.09,134.25"/>
        <lane id=":1330_3_1" index="1" disallow="pedestrian" speed="13.89" length="14.13" shape="937.50,121.88 937.02,127.05 937.83,130.60 939.55,134.08 940.13,135.37"/>
    </edge>
    <edge id=":1330_5" function="internal">
        <lane id=":1330_5_0" index="0" disallow="pedestrian" speed="13.89" length="20.33" shape="937.50,121.88 936.19,127.81 934.65,131.77 932.10,135.18 927.79,139.46"/>
        <lane id=":1330_5_1" index="1" disallow="pedestrian" speed="13.89" length="20.33" shape="937.50,121.88 935.84,127.33 933.47,130.57 930.14,133.28 925.58,137.15"/>
    </edge>
    <edge id=":1330_10" function="internal">
        <lane id=":1330_10_0" index="0" disallow="pedestrian" speed="13.89" length="4.01" shape="943.09,134.25 944.77,137.89"/>
        <lane id=":1330_10_1" index="1" disallow="pedestrian" speed="13.89" length="4.01" shape="940.13,135.37 941.78,139.02"/>
    </edge>
    <edge id=":1330_7" function="internal">
        <lane id=":1330_7_0" index="0" disallow="pedestrian" speed="13.89" length="16.67" shape="923.37,134.83 926.86,131.37 928.92,128.63 930.16,125.43 931.22,120.65"/>
    </edge>
    <edge id=":1330_8" function="internal">
        <lane id=":1330_8_0" index="0" disallow="pedestrian" speed="9.10" length="20.29" shape="923.37,134.83 929.16,130.68 934.15,129.99 938.36,132.77 939.84,135.48"/>
    </edge>
    <edge id=":1330_11" function="internal">
        <lane id=":1330_11_0" index="0" disallow="pedestrian" speed="9.10" length="4.04" shape="939.84,135.48 941.78,139.02"/>
    </edge>
    <edge id=":1330_c0" function="crossing" crossingEdges="1714 -1714">
        <lane id=":1330_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="945.56,135.45 933.59,139.98" outlineShape="946.27,137.32 934.30,141.85 933.65,140.52 932.91,139.63 932.06,139.20 931.10,139.22 932.88,138.11 944.85,133.58 944.59,133.68 944.94,134.31"/>
    </edge>
    <edge id=":1330_c1" function="crossing" crossingEdges="1706 -1706">
        <lane id=":1330_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="929.27,122.30 941.83,124.76" outlineShape="929.65,120.34 942.21,122.80 941.83,125.95 941.90,126.81 928.79,124.25 928.98,123.56"/>
    </edge>
    <edge id=":1330_c2" function="crossing" crossingEdges="-1331 1331">
        <lane id=":1330_c2_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="930.34,139.24 923.72,132.29" outlineShape="928.89,140.62 922.20,133.60 924.63,131.38 925.11,130.85 931.79,137.86 932.91,139.63 932.06,139.20 931.10,139.22 930.05,139.70"/>
    </edge>
    <edge id=":1330_w0" function="walkingarea">
        <lane id=":1330_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.36" width="4.00" shape="928.89,140.62 930.27,142.07 932.43,142.56 934.30,141.85 933.65,140.52 932.91,139.63 932.06,139.20 931.10,139.22 930.05,139.70"/>
    </edge>
    <edge id=":1330_w1" function="walkingarea">
        <lane id=":1330_w1_0" index="0" allow="pedestrian" speed="2.78" length="9.39" width="4.00" shape="946.27,137.32 948.14,136.61 944.18,123.18 942.21,122.80 941.83,125.95 942.03,128.28 942.70,130.19 943.71,132.07 944.94,134.31"/>
    </edge>
    <edge id=":1330_w2" function="walkingarea">
        <lane id=":1330_w2_0" index="0" allow="pedestrian" speed="2.78" length="9.46" width="4.00" shape="929.65,120.34 927.69,119.96 920.89,132.22 922.27,133.67 924.63,131.38 926.31,129.54 927.48,127.84 928.31,125.95 928.98,123.56"/>
    </edge>
    <edge id=":1332_w0" function="walkingarea">
        <lane id=":1332_w0_0" index="0" allow="pedestrian" speed="2.78" length="11.60" width="2.00" shape="857.49,324.35 855.55,324.80 868.80,321.74 866.85,322.19"/>
    </edge>
    <edge id=":1346_w0" function="walkingarea">
        <lane id=":1346_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.40" width="2.00" shape="757.60,136.29 758.96,134.83 751.86,142.43 753.22,140.97"/>
    </edge>
    <edge id=":1456_w0" function="walkingarea">
        <lane id=":1456_w0_0" index="0" allow="pedestrian" speed="2.78" length="11.60" width="2.00" shape="635.71,858.71 634.33,860.16 643.70,850.30 642.32,851.75"/>
    </edge>
    <edge id=":1463_w0" function="walkingarea">
        <lane id=":1463_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.40" width="2.00" shape="195.88,780.80 193.99,780.14 203.81,783.58 201.92,782.92"/>
    </edge>
    <edge id=":1473_w0" function="walkingarea">
        <lane id=":1473_w0_0" index="0" allow="pedestrian" speed="2.78" length="11.60" width="2.00" shape="0.80,544.54 1.30,542.61 -2.10,555.77 -1.60,553.84"/>
    </edge>
    <edge id=":1593_w0" function="walkingarea">
        <lane id=":1593_w0_0" index="0" allow="pedestrian" speed="2.78" length="11.60" width="2.00" shape="148.96,165.20 150.37,163.78 140.75,173.39 142.17,171.98"/>
    </edge>
    <edge id=":1705_w0" function="walkingarea">
        <lane id=":1705_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.80" width="2.00" shape="962.75,17.74 964.71,18.12 948.23,14.90 950.19,15.28"/>
    </edge>
    <edge id=":1713_w0" function="walkingarea">
        <lane id=":1713_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.80" width="2.00" shape="975.34,250.25 973.47,250.95 989.19,245.01 987.32,245.71"/>
    </edge>
    <edge id=":180_0" function="internal">
        <lane id=":180_0_0" index="0" disallow="pedestrian" speed="13.89" length="2.07" shape="226.83,706.23 226.80,706.84 226.75,707.26 226.64,707.67 226.45,708.25"/>
    </edge>
    <edge id=":180_1" function="internal">
        <lane id=":180_1_0" index="0" disallow="pedestrian" speed="12.20" length="1.10" shape="223.43,707.19 223.53,706.88 223.59,706.67 223.61,706.44 223.63,706.12"/>
    </edge>
    <edge id=":180_c0" function="crossing" crossingEdges="-181 181">
        <lane id=":180_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="221.96,708.06 228.36,708.28" outlineShape="222.03,706.07 228.53,706.29 229.84,709.44 230.06,708.81 230.21,708.33 230.31,707.93 230.37,707.52 230.40,707.02 230.42,706.35 228.63,706.29 228.29,710.28 221.89,710.06 221.16,706.39 221.92,706.66 221.96,706.54 222.01,706.37 222.02,706.19"/>
    </edge>
    <edge id=":180_w0" function="walkingarea">
        <lane id=":180_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.02" width="4.00" shape="227.96,708.78 229.84,709.44 230.06,708.81 230.21,708.33 230.31,707.93 230.37,707.52 230.40,707.02 230.42,706.35 228.43,706.28 228.40,706.83 228.38,707.23 228.33,707.56 228.25,707.88 228.13,708.27"/>
    </edge>
    <edge id=":180_w1" function="walkingarea">
        <lane id=":180_w1_0" index="0" allow="pedestrian" speed="2.78" length="1.51" width="4.00" shape="222.03,706.07 220.03,706.00 221.92,706.66 221.96,706.54 221.99,706.45 222.01,706.37 222.02,706.29 222.02,706.19"/>
    </edge>
    <edge id=":188_0" function="internal">
        <lane id=":188_0_0" index="0" disallow="pedestrian" speed="13.89" length="20.70" shape="684.35,430.81 679.30,434.57 675.71,436.99 671.84,438.87 665.95,441.01"/>
        <lane id=":188_0_1" index="1" disallow="pedestrian" speed="13.89" length="20.70" shape="682.45,428.24 677.64,431.82 674.22,434.13 670.53,435.94 664.92,437.97"/>
    </edge>
    <edge id=":188_2" function="internal">
        <lane id=":188_2_0" index="0" disallow="pedestrian" speed="8.84" length="4.99" shape="682.45,428.24 678.06,430.62"/>
    </edge>
    <edge id=":188_8" function="internal">
        <lane id=":188_8_0" index="0" disallow="pedestrian" speed="8.84" length="15.21" shape="678.06,430.62 677.33,431.02 672.89,431.33 669.12,429.17 666.03,424.52"/>
    </edge>
    <edge id=":188_3" function="internal">
        <lane id=":188_3_0" index="0" disallow="pedestrian" speed="6.77" length="6.83" shape="671.82,421.81 673.71,424.92 675.80,426.59 676.31,426.65"/>
    </edge>
    <edge id=":188_4" function="internal">
        <lane id=":188_4_0" index="0" disallow="pedestrian" speed="9.75" length="19.39" shape="671.82,421.81 674.07,428.58 673.83,434.04 671.13,438.18 669.51,439.06"/>
        <lane id=":188_4_1" index="1" disallow="pedestrian" speed="8.58" length="13.80" shape="668.92,423.16 670.72,428.45 670.65,432.68 668.71,435.85 668.47,435.99"/>
    </edge>
    <edge id=":188_9" function="internal">
        <lane id=":188_9_0" index="0" disallow="pedestrian" speed="6.77" length="4.52" shape="676.31,426.65 678.08,426.84 680.55,425.66"/>
    </edge>
    <edge id=":188_10" function="internal">
        <lane id=":188_10_0" index="0" disallow="pedestrian" speed="9.75" length="4.06" shape="669.51,439.06 665.95,441.01"/>
        <lane id=":188_10_1" index="1" disallow="pedestrian" speed="8.58" length="4.07" shape="668.47,435.99 664.92,437.97"/>
    </edge>
    <edge id=":188_6" function="internal">
        <lane id=":188_6_0" index="0" disallow="pedestrian" speed="6.39" length="5.13" shape="662.87,431.91 665.21,430.73 666.52,429.10 666.57,428.68"/>
    </edge>
    <edge id=":188_7" function="internal">
        <lane id=":188_7_0" index="0" disallow="pedestrian" speed="13.89" length="19.21" shape="663.90,434.94 669.23,433.00 672.73,431.28 675.98,429.07 680.55,425.66"/>
    </edge>
    <edge id=":188_11" function="internal">
        <lane id=":188_11_0" index="0" disallow="pedestrian" speed="6.39" length="4.29" shape="666.57,428.68 666.79,427.03 666.03,424.52"/>
    </edge>
    <edge id=":188_c0" function="crossing" crossingEdges="207 -207">
        <lane id=":188_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="677.99,425.56 683.69,433.29" outlineShape="679.60,424.37 685.30,432.10 683.27,436.08 686.49,433.71 685.30,432.10 682.08,434.47 676.38,426.75 675.69,424.48 676.23,424.88 677.31,425.18 678.43,425.02"/>
    </edge>
    <edge id=":188_c1" function="crossing" crossingEdges="205 -205">
        <lane id=":188_c1_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="665.43,427.01 674.12,422.94" outlineShape="664.58,425.20 673.27,421.13 673.36,421.08 674.21,422.85 675.20,424.10 675.64,424.43 674.97,424.75 666.28,428.82 664.22,429.35 664.39,429.21 664.92,428.42 665.13,427.48 665.02,426.41"/>
    </edge>
    <edge id=":188_c2" function="crossing" crossingEdges="-189 189">
        <lane id=":188_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="668.35,441.88 664.26,429.75" outlineShape="666.46,442.52 662.36,430.39 663.54,429.87 664.39,429.21 664.92,428.42 665.13,427.48 665.11,427.26 666.15,429.11 670.25,441.24"/>
    </edge>
    <edge id=":188_w0" function="walkingarea">
        <lane id=":188_w0_0" index="0" allow="pedestrian" speed="2.78" length="13.89" width="4.00" shape="666.46,442.52 667.10,444.42 671.26,442.92 674.55,441.54 677.33,440.09 679.99,438.41 682.91,436.34 686.49,433.71 685.30,432.10 681.60,434.85 678.83,436.88 676.45,438.41 673.95,439.71 670.79,441.00"/>
    </edge>
    <edge id=":188_w1" function="walkingarea">
        <lane id=":188_w1_0" index="0" allow="pedestrian" speed="2.78" length="4.31" width="4.00" shape="679.60,424.37 678.41,422.76 675.08,420.28 673.27,421.13 674.21,422.85 675.20,424.10 676.23,424.88 677.31,425.18 678.43,425.02"/>
    </edge>
    <edge id=":188_w2" function="walkingarea">
        <lane id=":188_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.33" width="4.00" shape="664.58,425.20 662.77,426.05 661.72,428.50 662.36,430.39 663.54,429.87 664.39,429.21 664.92,428.42 665.13,427.48 665.02,426.41"/>
    </edge>
    <edge id=":2_0" function="internal">
        <lane id=":2_0_0" index="0" disallow="pedestrian" speed="13.89" length="13.96" shape="406.29,568.45 403.37,565.63 400.94,564.20 398.15,563.31 394.16,562.15"/>
    </edge>
    <edge id=":2_1" function="internal">
        <lane id=":2_1_0" index="0" disallow="pedestrian" speed="9.15" length="3.03" shape="406.29,568.45 404.69,566.08 404.65,565.92"/>
    </edge>
    <edge id=":2_6" function="internal">
        <lane id=":2_6_0" index="0" disallow="pedestrian" speed="9.15" length="9.15" shape="404.65,565.92 403.94,563.38 404.02,560.35 404.95,556.99"/>
    </edge>
    <edge id=":2_2" function="internal">
        <lane id=":2_2_0" index="0" disallow="pedestrian" speed="7.79" length="8.63" shape="407.94,558.14 407.24,560.59 407.12,562.77 407.59,564.67 408.65,566.29"/>
    </edge>
    <edge id=":2_3" function="internal">
        <lane id=":2_3_0" index="0" disallow="pedestrian" speed="8.64" length="16.05" shape="407.94,558.14 405.99,561.21 403.05,562.91 399.11,563.22 394.16,562.15"/>
    </edge>
    <edge id=":2_4" function="internal">
        <lane id=":2_4_0" index="0" disallow="pedestrian" speed="6.46" length="4.26" shape="395.15,559.11 397.43,559.50 399.33,559.09"/>
    </edge>
    <edge id=":2_5" function="internal">
        <lane id=":2_5_0" index="0" disallow="pedestrian" speed="13.89" length="15.63" shape="395.15,559.11 399.60,560.43 402.70,561.46 405.39,563.12 408.65,566.29"/>
    </edge>
    <edge id=":2_7" function="internal">
        <lane id=":2_7_0" index="0" disallow="pedestrian" speed="6.46" length="4.26" shape="399.33,559.09 400.84,557.87 401.96,555.85"/>
    </edge>
    <edge id=":2_c0" function="crossing" crossingEdges="-3 3">
        <lane id=":2_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="408.49,563.74 403.76,568.05" outlineShape="409.83,565.22 405.11,569.53 403.18,567.59 402.17,566.80 408.87,560.68 408.75,561.33 408.71,562.47 408.88,563.50 409.26,564.41"/>
    </edge>
    <edge id=":2_c1" function="crossing" crossingEdges="45 -45">
        <lane id=":2_c1_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="399.75,557.14 408.72,560.58" outlineShape="400.47,555.27 409.43,558.71 408.99,560.08 408.75,561.33 408.71,562.47 408.76,562.73 408.00,562.44 399.04,559.01 397.17,557.83 397.73,557.83 398.60,557.57 399.34,557.06 399.97,556.29"/>
    </edge>
    <edge id=":2_c2" function="crossing" crossingEdges="31 -31">
        <lane id=":2_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="395.57,564.29 397.54,558.20" outlineShape="393.67,563.67 395.64,557.58 395.67,557.49 395.64,557.58 396.75,557.83 397.73,557.83 398.60,557.57 399.34,557.06 399.70,556.62 399.44,558.81 397.48,564.90 397.52,564.78 396.34,564.46"/>
    </edge>
    <edge id=":2_w0" function="walkingarea">
        <lane id=":2_w0_0" index="0" allow="pedestrian" speed="2.78" length="7.89" width="4.00" shape="393.67,563.67 393.06,565.58 403.63,570.88 405.11,569.53 403.18,567.59 401.58,566.34 400.06,565.56 398.39,565.02 396.34,564.46"/>
    </edge>
    <edge id=":2_w1" function="walkingarea">
        <lane id=":2_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.76" width="4.00" shape="409.83,565.22 411.31,563.87 411.30,559.42 409.43,558.71 408.99,560.08 408.75,561.33 408.71,562.47 408.88,563.50 409.26,564.41"/>
    </edge>
    <edge id=":2_w2" function="walkingarea">
        <lane id=":2_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.10" width="4.00" shape="400.47,555.27 398.60,554.56 396.25,555.68 395.64,557.58 396.75,557.83 397.73,557.83 398.60,557.57 399.34,557.06 399.97,556.29"/>
    </edge>
    <edge id=":204_0" function="internal">
        <lane id=":204_0_0" index="0" disallow="pedestrian" speed="8.42" length="9.18" shape="626.21,339.55 624.68,337.75 622.14,336.79 618.61,336.67 618.04,336.76"/>
    </edge>
    <edge id=":204_1" function="internal">
        <lane id=":204_1_0" index="0" disallow="pedestrian" speed="13.89" length="15.17" shape="626.21,339.55 619.96,325.73"/>
    </edge>
    <edge id=":204_7" function="internal">
        <lane id=":204_7_0" index="0" disallow="pedestrian" speed="8.42" length="4.01" shape="618.04,336.76 614.08,337.38"/>
    </edge>
    <edge id=":204_2" function="internal">
        <lane id=":204_2_0" index="0" disallow="pedestrian" speed="13.89" length="15.30" shape="622.88,324.44 625.16,328.36 627.39,330.66 629.64,332.95 632.01,336.84"/>
        <lane id=":204_2_1" index="1" disallow="pedestrian" speed="13.89" length="15.30" shape="622.88,324.44 629.11,338.19"/>
    </edge>
    <edge id=":204_4" function="internal">
        <lane id=":204_4_0" index="0" disallow="pedestrian" speed="8.53" length="3.84" shape="622.88,324.44 623.79,328.17"/>
    </edge>
    <edge id=":204_8" function="internal">
        <lane id=":204_8_0" index="0" disallow="pedestrian" speed="8.53" length="14.83" shape="623.79,328.17 623.99,328.99 622.89,332.66 619.58,335.46 614.08,337.38"/>
    </edge>
    <edge id=":204_5" function="internal">
        <lane id=":204_5_0" index="0" disallow="pedestrian" speed="6.32" length="9.72" shape="613.38,334.26 615.94,333.28 617.41,331.75 617.77,329.66 617.03,327.02"/>
    </edge>
    <edge id=":204_6" function="internal">
        <lane id=":204_6_0" index="0" disallow="pedestrian" speed="9.63" length="17.52" shape="613.38,334.26 619.07,333.44 623.59,333.83 626.94,335.41 629.11,338.19"/>
    </edge>
    <edge id=":204_c0" function="crossing" crossingEdges="-205 205">
        <lane id=":204_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="632.61,334.35 623.91,338.42" outlineShape="633.46,336.16 624.76,340.23 624.67,340.27 624.05,339.29 622.93,338.64 621.41,338.27 619.65,338.21 631.38,332.71 631.87,333.31"/>
    </edge>
    <edge id=":204_c1" function="crossing" crossingEdges="223 -223">
        <lane id=":204_c1_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="616.37,329.50 625.15,325.62" outlineShape="615.56,327.67 624.35,323.79 624.44,323.75 624.35,323.79 625.87,326.66 626.35,327.28 625.96,327.45 617.18,331.33 615.13,331.77 615.23,331.70 615.83,330.95 616.08,330.03 615.99,328.93"/>
    </edge>
    <edge id=":204_c2" function="crossing" crossingEdges="235 -235">
        <lane id=":204_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="616.38,338.50 614.98,332.26" outlineShape="614.43,338.94 613.03,332.69 613.01,332.60 614.30,332.29 615.23,331.70 615.83,330.95 616.08,330.03 616.07,329.90 616.93,331.82 618.33,338.06 618.39,338.31 617.16,338.43"/>
    </edge>
    <edge id=":204_w0" function="walkingarea">
        <lane id=":204_w0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="614.43,338.94 614.87,340.89 622.95,341.08 624.76,340.23 624.05,339.29 622.93,338.64 621.41,338.27 619.49,338.21 617.16,338.43"/>
    </edge>
    <edge id=":204_w1" function="walkingarea">
        <lane id=":204_w1_0" index="0" allow="pedestrian" speed="2.78" length="9.69" width="4.00" shape="633.46,336.16 635.27,335.31 626.18,322.98 624.35,323.79 625.87,326.66 627.36,328.57 628.84,330.00 630.34,331.42 631.87,333.31"/>
    </edge>
    <edge id=":204_w2" function="walkingarea">
        <lane id=":204_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.34" width="4.00" shape="615.56,327.67 613.74,328.48 612.59,330.74 613.03,332.69 614.30,332.29 615.23,331.70 615.83,330.95 616.08,330.03 615.99,328.93"/>
    </edge>
    <edge id=":206_0" function="internal">
        <lane id=":206_0_0" index="0" disallow="pedestrian" speed="6.24" length="5.93" shape="762.44,381.41 761.13,378.78 759.39,377.49 758.56,377.51"/>
    </edge>
    <edge id=":206_1" function="internal">
        <lane id=":206_1_0" index="0" disallow="pedestrian" speed="13.89" length="20.12" shape="762.44,381.41 761.10,375.60 760.87,371.40 760.34,367.34 758.06,361.94"/>
    </edge>
    <edge id=":206_2" function="internal">
        <lane id=":206_2_0" index="0" disallow="pedestrian" speed="8.55" length="8.59" shape="765.47,380.39 764.09,373.84 764.46,371.98"/>
    </edge>
    <edge id=":206_14" function="internal">
        <lane id=":206_14_0" index="0" disallow="pedestrian" speed="6.24" length="4.27" shape="758.56,377.51 757.23,377.55 754.64,378.94"/>
    </edge>
    <edge id=":206_15" function="internal">
        <lane id=":206_15_0" index="0" disallow="pedestrian" speed="8.55" length="12.38" shape="764.46,371.98 764.99,369.24 768.15,366.61 773.59,365.94"/>
    </edge>
    <edge id=":206_3" function="internal">
        <lane id=":206_3_0" index="0" disallow="pedestrian" speed="6.32" length="6.66" shape="773.29,372.33 770.27,372.64 768.47,373.92 768.11,375.30"/>
    </edge>
    <edge id=":206_4" function="internal">
        <lane id=":206_4_0" index="0" disallow="pedestrian" speed="13.89" length="21.58" shape="773.29,372.33 767.33,372.34 763.25,373.26 759.53,375.36 754.64,378.94"/>
        <lane id=":206_4_1" index="1" disallow="pedestrian" speed="13.89" length="21.58" shape="773.44,369.14 766.83,369.13 762.29,370.12 758.16,372.42 752.74,376.37"/>
    </edge>
    <edge id=":206_6" function="internal">
        <lane id=":206_6_0" index="0" disallow="pedestrian" speed="11.53" length="4.94" shape="773.44,369.14 768.53,368.53"/>
    </edge>
    <edge id=":206_16" function="internal">
        <lane id=":206_16_0" index="0" disallow="pedestrian" speed="6.32" length="4.17" shape="768.11,375.30 767.88,376.17 768.51,379.38"/>
    </edge>
    <edge id=":206_17" function="internal">
        <lane id=":206_17_0" index="0" disallow="pedestrian" speed="11.53" length="12.76" shape="768.53,368.53 768.09,368.48 763.74,367.06 760.40,364.88 758.06,361.94"/>
    </edge>
    <edge id=":206_7" function="internal">
        <lane id=":206_7_0" index="0" disallow="pedestrian" speed="9.26" length="7.19" shape="763.66,358.85 765.02,360.41 767.15,361.58 769.75,362.27"/>
    </edge>
    <edge id=":206_8" function="internal">
        <lane id=":206_8_0" index="0" disallow="pedestrian" speed="13.89" length="21.26" shape="763.66,358.85 766.13,364.62 766.81,369.02 767.13,373.47 768.51,379.38"/>
    </edge>
    <edge id=":206_9" function="internal">
        <lane id=":206_9_0" index="0" disallow="pedestrian" speed="9.78" length="3.78" shape="760.86,360.40 761.82,364.05"/>
    </edge>
    <edge id=":206_18" function="internal">
        <lane id=":206_18_0" index="0" disallow="pedestrian" speed="9.26" length="4.01" shape="769.75,362.27 770.06,362.36 773.74,362.74"/>
    </edge>
    <edge id=":206_19" function="internal">
        <lane id=":206_19_0" index="0" disallow="pedestrian" speed="9.78" length="15.74" shape="761.82,364.05 760.79,367.93 757.76,372.04 752.74,376.37"/>
    </edge>
    <edge id=":206_10" function="internal">
        <lane id=":206_10_0" index="0" disallow="pedestrian" speed="8.61" length="9.98" shape="750.84,373.79 754.96,370.34 757.54,367.22 757.73,366.70"/>
    </edge>
    <edge id=":206_11" function="internal">
        <lane id=":206_11_0" index="0" disallow="pedestrian" speed="13.89" length="25.55" shape="750.84,373.79 756.03,369.48 760.55,365.82 765.94,363.38 773.74,362.74"/>
        <lane id=":206_11_1" index="1" disallow="pedestrian" speed="13.89" length="25.55" shape="750.84,373.79 756.10,369.98 760.73,367.43 766.10,366.09 773.59,365.94"/>
    </edge>
    <edge id=":206_13" function="internal">
        <lane id=":206_13_0" index="0" disallow="pedestrian" speed="9.10" length="5.24" shape="750.84,373.79 755.46,371.30"/>
    </edge>
    <edge id=":206_20" function="internal">
        <lane id=":206_20_0" index="0" disallow="pedestrian" speed="8.61" length="4.95" shape="757.73,366.70 758.57,364.42 758.06,361.94"/>
    </edge>
    <edge id=":206_21" function="internal">
        <lane id=":206_21_0" index="0" disallow="pedestrian" speed="9.10" length="17.86" shape="755.46,371.30 756.70,370.63 761.60,370.51 765.53,373.43 768.51,379.38"/>
    </edge>
    <edge id=":206_c0" function="crossing" crossingEdges="241 -241">
        <lane id=":206_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="769.39,376.98 760.29,380.02" outlineShape="770.03,378.87 760.92,381.91 760.83,381.94 760.92,381.91 760.36,380.61 759.66,379.72 758.84,379.24 757.88,379.16 759.65,378.12 768.76,375.08 770.57,374.47 769.96,375.05 769.61,376.02 769.64,377.30"/>
    </edge>
    <edge id=":206_c1" function="crossing" crossingEdges="261 -261">
        <lane id=":206_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="771.81,361.05 771.21,373.84" outlineShape="773.81,361.14 773.21,373.93 771.76,374.00 770.68,374.38 769.96,375.05 769.65,375.93 769.22,373.74 769.82,360.96 769.83,360.69 771.56,360.96"/>
    </edge>
    <edge id=":206_c2" function="crossing" crossingEdges="237 -237">
        <lane id=":206_c2_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="757.63,364.47 766.03,359.83" outlineShape="756.66,362.72 765.06,358.08 765.73,358.92 766.71,359.63 768.01,360.21 768.80,360.43 767.00,361.58 758.60,366.22 755.99,366.72 756.75,365.32 757.00,363.93"/>
    </edge>
    <edge id=":206_c3" function="crossing" crossingEdges="-207 207">
        <lane id=":206_c3_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="757.20,379.04 751.50,371.32" outlineShape="755.59,380.23 749.89,372.50 749.83,372.42 749.89,372.50 752.48,370.46 753.00,369.98 753.11,370.13 758.81,377.85 759.66,379.72 758.84,379.24 757.88,379.16 756.80,379.49"/>
    </edge>
    <edge id=":206_w0" function="walkingarea">
        <lane id=":206_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.35" width="4.00" shape="755.59,380.23 756.78,381.84 759.02,382.55 760.92,381.91 760.36,380.61 759.66,379.72 758.84,379.24 757.88,379.16 756.80,379.49"/>
    </edge>
    <edge id=":206_w1" function="walkingarea">
        <lane id=":206_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.56" width="4.00" shape="770.03,378.87 771.92,378.24 773.12,375.93 773.21,373.93 771.76,374.00 770.68,374.38 769.96,375.05 769.61,376.02 769.64,377.30"/>
    </edge>
    <edge id=":206_w2" function="walkingarea">
        <lane id=":206_w2_0" index="0" allow="pedestrian" speed="2.78" length="5.56" width="4.00" shape="773.81,361.14 773.91,359.15 766.82,357.11 765.06,358.08 765.73,358.92 766.71,359.63 768.01,360.21 769.62,360.65 771.56,360.96"/>
    </edge>
    <edge id=":206_w3" function="walkingarea">
        <lane id=":206_w3_0" index="0" allow="pedestrian" speed="2.78" length="7.43" width="4.00" shape="756.66,362.72 754.91,363.68 748.71,370.89 749.89,372.50 752.48,370.46 754.49,368.58 755.91,366.87 756.75,365.32 757.00,363.93"/>
    </edge>
    <edge id=":219_0" function="internal">
        <lane id=":219_0_0" index="0" disallow="pedestrian" speed="9.91" length="10.34" shape="330.94,317.53 328.43,319.08 326.49,321.59 325.12,325.06 325.04,325.54"/>
    </edge>
    <edge id=":219_1" function="internal">
        <lane id=":219_1_0" index="0" disallow="pedestrian" speed="13.89" length="19.84" shape="330.94,317.53 325.40,319.91 321.56,321.64 317.59,322.62 311.69,322.73"/>
        <lane id=":219_1_1" index="1" disallow="pedestrian" speed="13.89" length="19.84" shape="330.94,317.53 325.52,319.35 321.63,319.99 317.61,319.90 311.85,319.53"/>
    </edge>
    <edge id=":219_3" function="internal">
        <lane id=":219_3_0" index="0" disallow="pedestrian" speed="9.53" length="4.04" shape="330.94,317.53 327.08,317.97 326.94,317.90"/>
    </edge>
    <edge id=":219_13" function="internal">
        <lane id=":219_13_0" index="0" disallow="pedestrian" speed="9.91" length="4.01" shape="325.04,325.54 324.33,329.49"/>
    </edge>
    <edge id=":219_14" function="internal">
        <lane id=":219_14_0" index="0" disallow="pedestrian" speed="9.53" length="15.83" shape="326.94,317.90 323.44,316.26 320.03,312.39 316.85,306.37"/>
    </edge>
    <edge id=":219_4" function="internal">
        <lane id=":219_4_0" index="0" disallow="pedestrian" speed="8.34" length="9.86" shape="319.79,305.10 322.26,309.96 324.75,313.15 325.06,313.34"/>
    </edge>
    <edge id=":219_5" function="internal">
        <lane id=":219_5_0" index="0" disallow="pedestrian" speed="13.89" length="25.15" shape="319.79,305.10 322.32,311.39 323.93,317.01 324.61,322.77 324.33,329.49"/>
    </edge>
    <edge id=":219_6" function="internal">
        <lane id=":219_6_0" index="0" disallow="pedestrian" speed="8.48" length="8.33" shape="319.79,305.10 321.75,311.68 321.54,313.13"/>
    </edge>
    <edge id=":219_15" function="internal">
        <lane id=":219_15_0" index="0" disallow="pedestrian" speed="8.34" length="5.12" shape="325.06,313.34 327.26,314.68 329.80,314.54"/>
    </edge>
    <edge id=":219_16" function="internal">
        <lane id=":219_16_0" index="0" disallow="pedestrian" speed="8.48" length="13.36" shape="321.54,313.13 321.08,316.28 317.78,318.90 311.85,319.53"/>
    </edge>
    <edge id=":219_7" function="internal">
        <lane id=":219_7_0" index="0" disallow="pedestrian" speed="6.19" length="6.65" shape="312.16,313.14 315.37,312.86 317.22,311.64 317.49,310.45"/>
    </edge>
    <edge id=":219_8" function="internal">
        <lane id=":219_8_0" index="0" disallow="pedestrian" speed="13.89" length="18.06" shape="312.16,313.14 317.48,313.98 321.19,315.18 324.80,315.71 329.80,314.54"/>
    </edge>
    <edge id=":219_9" function="internal">
        <lane id=":219_9_0" index="0" disallow="pedestrian" speed="9.40" length="5.85" shape="312.01,316.33 317.77,317.39"/>
    </edge>
    <edge id=":219_17" function="internal">
        <lane id=":219_17_0" index="0" disallow="pedestrian" speed="6.19" length="4.22" shape="317.49,310.45 317.72,309.48 316.85,306.37"/>
    </edge>
    <edge id=":219_18" function="internal">
        <lane id=":219_18_0" index="0" disallow="pedestrian" speed="9.40" length="14.94" shape="317.77,317.39 317.88,317.41 321.89,319.96 324.04,323.98 324.33,329.49"/>
    </edge>
    <edge id=":219_10" function="internal">
        <lane id=":219_10_0" index="0" disallow="pedestrian" speed="6.72" length="5.93" shape="317.96,328.83 317.79,326.29 316.69,324.42 315.64,323.81"/>
    </edge>
    <edge id=":219_11" function="internal">
        <lane id=":219_11_0" index="0" disallow="pedestrian" speed="13.89" length="22.90" shape="317.96,328.83 318.83,321.90 319.33,316.85 318.86,312.18 316.85,306.37"/>
    </edge>
    <edge id=":219_12" function="internal">
        <lane id=":219_12_0" index="0" disallow="pedestrian" speed="11.01" length="4.94" shape="321.15,329.16 322.05,324.30"/>
    </edge>
    <edge id=":219_19" function="internal">
        <lane id=":219_19_0" index="0" disallow="pedestrian" speed="6.72" length="4.15" shape="315.64,323.81 314.66,323.23 311.69,322.73"/>
    </edge>
    <edge id=":219_20" function="internal">
        <lane id=":219_20_0" index="0" disallow="pedestrian" speed="11.01" length="12.94" shape="322.05,324.30 322.14,323.83 323.92,319.61 326.47,316.52 329.80,314.54"/>
    </edge>
    <edge id=":219_c0" function="crossing" crossingEdges="286 -286">
        <lane id=":219_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="327.36,313.76 329.64,319.74" outlineShape="329.23,313.04 331.51,319.02 331.54,319.12 330.05,319.81 328.81,321.00 328.28,321.79 327.77,320.45 325.49,314.47 325.54,311.71 326.72,312.71 327.99,313.19"/>
    </edge>
    <edge id=":219_c1" function="crossing" crossingEdges="280 -280">
        <lane id=":219_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="316.18,308.85 322.05,306.30" outlineShape="315.38,307.01 321.25,304.47 322.67,307.48 323.02,308.06 322.84,308.14 316.97,310.68 314.91,311.15 315.63,310.54 315.95,309.64 315.87,308.47"/>
    </edge>
    <edge id=":219_c2" function="crossing" crossingEdges="270 -270">
        <lane id=":219_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="313.61,324.42 314.24,311.64" outlineShape="311.61,324.32 312.24,311.54 312.25,311.44 312.24,311.54 313.78,311.48 314.91,311.15 315.63,310.54 315.95,309.64 316.24,311.74 315.61,324.52 315.55,325.74 315.39,325.54 314.44,324.92 313.18,324.52"/>
    </edge>
    <edge id=":219_c3" function="crossing" crossingEdges="-220 220">
        <lane id=":219_c3_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="326.13,327.66 316.58,326.68" outlineShape="325.92,329.65 316.37,328.67 316.36,327.41 316.03,326.37 315.39,325.54 314.49,324.95 316.78,324.69 326.33,325.67 326.64,325.70 326.33,326.90"/>
    </edge>
    <edge id=":219_w0" function="walkingarea">
        <lane id=":219_w0_0" index="0" allow="pedestrian" speed="2.78" length="7.35" width="4.00" shape="325.92,329.65 327.91,329.86 332.22,320.89 331.51,319.02 330.05,319.81 328.81,321.00 327.77,322.57 326.95,324.54 326.33,326.90"/>
    </edge>
    <edge id=":219_w1" function="walkingarea">
        <lane id=":219_w1_0" index="0" allow="pedestrian" speed="2.78" length="7.34" width="4.00" shape="329.23,313.04 328.51,311.17 323.09,303.67 321.25,304.47 322.67,307.48 324.06,309.85 325.41,311.60 326.72,312.71 327.99,313.19"/>
    </edge>
    <edge id=":219_w2" function="walkingarea">
        <lane id=":219_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.36" width="4.00" shape="315.38,307.01 313.55,307.80 312.34,309.54 312.24,311.54 313.78,311.48 314.91,311.15 315.63,310.54 315.95,309.64 315.87,308.47"/>
    </edge>
    <edge id=":219_w3" function="walkingarea">
        <lane id=":219_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.82" width="4.00" shape="311.61,324.32 311.51,326.32 314.38,328.46 316.37,328.67 316.36,327.41 316.03,326.37 315.39,325.54 314.44,324.92 313.18,324.52"/>
    </edge>
    <edge id=":222_0" function="internal">
        <lane id=":222_0_0" index="0" disallow="pedestrian" speed="6.18" length="6.80" shape="576.62,235.53 574.90,232.74 572.97,231.63 571.72,231.97"/>
    </edge>
    <edge id=":222_1" function="internal">
        <lane id=":222_1_0" index="0" disallow="pedestrian" speed="12.13" length="13.07" shape="579.55,234.24 577.40,228.71 576.25,224.08 576.15,221.71"/>
    </edge>
    <edge id=":222_7" function="internal">
        <lane id=":222_7_0" index="0" disallow="pedestrian" speed="6.18" length="4.21" shape="571.72,231.97 570.82,232.21 568.46,234.48"/>
    </edge>
    <edge id=":222_8" function="internal">
        <lane id=":222_8_0" index="0" disallow="pedestrian" speed="12.13" length="4.28" shape="576.15,221.71 576.09,220.37 576.93,217.56"/>
    </edge>
    <edge id=":222_2" function="internal">
        <lane id=":222_2_0" index="0" disallow="pedestrian" speed="11.09" length="10.40" shape="579.71,219.13 579.18,221.24 579.47,224.24 580.56,228.14 580.99,229.22"/>
    </edge>
    <edge id=":222_3" function="internal">
        <lane id=":222_3_0" index="0" disallow="pedestrian" speed="13.89" length="19.07" shape="579.71,219.13 576.81,223.98 574.55,227.12 572.05,230.10 568.46,234.48"/>
    </edge>
    <edge id=":222_9" function="internal">
        <lane id=":222_9_0" index="0" disallow="pedestrian" speed="11.09" length="4.00" shape="580.99,229.22 582.47,232.94"/>
    </edge>
    <edge id=":222_4" function="internal">
        <lane id=":222_4_0" index="0" disallow="pedestrian" speed="13.89" length="18.32" shape="563.45,230.49 566.86,226.35 569.23,223.54 571.39,220.57 574.14,215.98"/>
        <lane id=":222_4_1" index="1" disallow="pedestrian" speed="13.89" length="18.32" shape="565.95,232.49 569.46,228.23 571.89,225.33 574.10,222.27 576.93,217.56"/>
    </edge>
    <edge id=":222_6" function="internal">
        <lane id=":222_6_0" index="0" disallow="pedestrian" speed="8.49" length="6.83" shape="565.95,232.49 570.81,227.68"/>
    </edge>
    <edge id=":222_10" function="internal">
        <lane id=":222_10_0" index="0" disallow="pedestrian" speed="8.49" length="15.20" shape="570.81,227.68 570.92,227.57 575.33,226.00 579.18,227.80 582.47,232.94"/>
    </edge>
    <edge id=":222_c0" function="crossing" crossingEdges="-223 223">
        <lane id=":222_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="583.13,230.47 574.35,234.35" outlineShape="583.94,232.30 575.16,236.18 574.41,234.81 573.60,233.94 572.72,233.57 571.78,233.71 573.54,232.52 582.32,228.64 582.43,228.59 582.66,229.24"/>
    </edge>
    <edge id=":222_c1" function="crossing" crossingEdges="303 -303">
        <lane id=":222_c1_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="571.76,216.94 580.12,221.66" outlineShape="572.75,215.20 581.10,219.92 581.19,219.97 581.10,219.92 580.77,220.99 580.76,222.46 581.07,224.32 581.13,224.53 570.71,218.64 570.83,218.46"/>
    </edge>
    <edge id=":222_c2" function="crossing" crossingEdges="293 -293">
        <lane id=":222_c2_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="570.95,233.91 563.44,227.93" outlineShape="569.71,235.47 562.19,229.50 564.59,226.56 564.73,226.40 572.20,232.34 573.60,233.94 572.72,233.57 571.78,233.71 570.78,234.34"/>
    </edge>
    <edge id=":222_w0" function="walkingarea">
        <lane id=":222_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.36" width="4.00" shape="569.71,235.47 571.27,236.72 573.33,236.98 575.16,236.18 574.41,234.81 573.60,233.94 572.72,233.57 571.78,233.71 570.78,234.34"/>
    </edge>
    <edge id=":222_w1" function="walkingarea">
        <lane id=":222_w1_0" index="0" allow="pedestrian" speed="2.78" length="7.83" width="4.00" shape="583.94,232.30 585.77,231.49 582.85,220.91 581.10,219.92 580.77,220.99 580.76,222.46 581.07,224.32 581.71,226.58 582.66,229.24"/>
    </edge>
    <edge id=":222_w2" function="walkingarea">
        <lane id=":222_w2_0" index="0" allow="pedestrian" speed="2.78" length="11.23" width="4.00" shape="572.75,215.20 571.01,214.21 560.63,228.25 562.19,229.50 564.59,226.56 566.42,224.42 567.91,222.64 569.30,220.80 570.83,218.46"/>
    </edge>
    <edge id=":234_0" function="internal">
        <lane id=":234_0_0" index="0" disallow="pedestrian" speed="9.95" length="10.27" shape="517.05,359.14 513.18,359.92 510.21,360.32 508.12,360.34 506.93,359.98"/>
        <lane id=":234_0_1" index="1" disallow="pedestrian" speed="9.17" length="8.66" shape="517.05,359.14 514.85,359.41 512.74,359.21 510.74,358.54 508.84,357.40"/>
    </edge>
    <edge id=":234_2" function="internal">
        <lane id=":234_2_0" index="0" disallow="pedestrian" speed="7.67" length="1.64" shape="510.75,354.83 512.04,355.61 512.16,355.65"/>
    </edge>
    <edge id=":234_3" function="internal">
        <lane id=":234_3_0" index="0" disallow="pedestrian" speed="7.67" length="4.27" shape="512.16,355.65 513.41,356.07 514.84,356.20 516.35,356.02"/>
    </edge>
    <edge id=":234_c0" function="crossing" crossingEdges="-235 235">
        <lane id=":234_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="514.04,354.90 515.44,361.14" outlineShape="516.00,354.46 517.40,360.70 513.90,363.40 514.63,363.30 517.83,362.65 517.42,360.80 513.49,361.58 512.09,355.33 511.76,353.46 511.70,353.55 512.36,353.97 513.04,354.29 513.74,354.50 514.47,354.59 515.22,354.58"/>
    </edge>
    <edge id=":234_w0" function="walkingarea">
        <lane id=":234_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.19" width="4.00" shape="505.98,361.26 504.79,362.87 505.93,363.44 507.49,363.77 509.46,363.86 511.84,363.70 514.63,363.30 517.83,362.65 517.40,360.70 514.48,361.30 511.98,361.70 509.87,361.89 508.17,361.88 506.87,361.67"/>
    </edge>
    <edge id=":234_w1" function="walkingarea">
        <lane id=":234_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.86" width="4.00" shape="516.00,354.46 515.56,352.51 512.89,351.94 511.70,353.55 512.36,353.97 513.04,354.29 513.74,354.50 514.47,354.59 515.22,354.58"/>
    </edge>
    <edge id=":236_0" function="internal">
        <lane id=":236_0_0" index="0" disallow="pedestrian" speed="13.89" length="18.91" shape="715.35,284.64 712.81,279.68 711.54,276.05 710.96,272.20 710.49,266.62"/>
    </edge>
    <edge id=":236_1" function="internal">
        <lane id=":236_1_0" index="0" disallow="pedestrian" speed="9.03" length="3.80" shape="715.35,284.64 714.29,280.99"/>
    </edge>
    <edge id=":236_7" function="internal">
        <lane id=":236_7_0" index="0" disallow="pedestrian" speed="9.03" length="15.43" shape="714.29,280.99 714.18,280.63 715.23,276.88 718.50,273.38 723.98,270.12"/>
    </edge>
    <edge id=":236_2" function="internal">
        <lane id=":236_2_0" index="0" disallow="pedestrian" speed="6.97" length="11.01" shape="725.35,273.01 722.37,274.83 720.65,276.86 720.17,279.09 720.96,281.54"/>
    </edge>
    <edge id=":236_3" function="internal">
        <lane id=":236_3_0" index="0" disallow="pedestrian" speed="8.47" length="20.41" shape="725.35,273.01 719.28,275.06 714.77,274.67 711.85,271.86 710.49,266.62"/>
    </edge>
    <edge id=":236_4" function="internal">
        <lane id=":236_4_0" index="0" disallow="pedestrian" speed="6.22" length="6.12" shape="716.86,266.05 717.55,268.99 718.96,270.65 719.87,270.81"/>
    </edge>
    <edge id=":236_5" function="internal">
        <lane id=":236_5_0" index="0" disallow="pedestrian" speed="13.89" length="16.90" shape="716.86,266.05 717.26,270.85 717.72,274.16 718.78,277.28 720.96,281.54"/>
        <lane id=":236_5_1" index="1" disallow="pedestrian" speed="13.89" length="16.90" shape="713.68,266.33 714.11,271.53 714.63,275.10 715.79,278.48 718.16,283.09"/>
    </edge>
    <edge id=":236_8" function="internal">
        <lane id=":236_8_0" index="0" disallow="pedestrian" speed="6.22" length="4.26" shape="719.87,270.81 721.10,271.02 723.98,270.12"/>
    </edge>
    <edge id=":236_c0" function="crossing" crossingEdges="-237 237">
        <lane id=":236_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="721.39,279.02 712.99,283.66" outlineShape="722.36,280.77 713.95,285.41 710.33,282.84 712.20,286.38 713.87,285.46 712.02,281.91 720.42,277.27 722.77,276.78 722.28,277.38 721.88,278.46 721.91,279.59"/>
    </edge>
    <edge id=":236_c1" function="crossing" crossingEdges="887 -887">
        <lane id=":236_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="721.48,269.54 724.23,275.32" outlineShape="723.25,268.59 726.08,274.55 724.36,275.38 723.11,276.36 722.73,276.82 722.42,276.18 719.68,270.39 719.19,268.38 719.88,269.03 720.80,269.30 721.93,269.18"/>
    </edge>
    <edge id=":236_c2" function="crossing" crossingEdges="879 -879">
        <lane id=":236_c2_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="709.07,268.75 718.63,267.91" outlineShape="708.80,266.76 718.46,265.91 718.71,267.34 719.19,268.38 719.88,269.03 720.80,269.30 718.81,269.90 709.25,270.74"/>
    </edge>
    <edge id=":236_w0" function="walkingarea">
        <lane id=":236_w0_0" index="0" allow="pedestrian" speed="2.78" length="12.47" width="4.00" shape="708.90,266.76 706.90,266.93 707.27,271.22 707.59,274.45 708.07,277.11 708.88,279.66 710.19,282.59 712.20,286.38 713.95,285.41 712.02,281.76 710.75,278.95 709.99,276.52 709.55,273.99 709.24,270.89"/>
    </edge>
    <edge id=":236_w1" function="walkingarea">
        <lane id=":236_w1_0" index="0" allow="pedestrian" speed="2.78" length="4.39" width="4.00" shape="722.36,280.77 724.11,279.80 726.90,276.27 726.04,274.46 724.36,275.38 723.11,276.36 722.28,277.38 721.88,278.46 721.91,279.59"/>
    </edge>
    <edge id=":236_w2" function="walkingarea">
        <lane id=":236_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.36" width="4.00" shape="723.29,268.68 722.43,266.87 720.45,265.74 718.46,265.91 718.71,267.34 719.19,268.38 719.88,269.03 720.80,269.30 721.93,269.18"/>
    </edge>
    <edge id=":24_0" function="internal">
        <lane id=":24_0_0" index="0" disallow="pedestrian" speed="9.89" length="14.49" shape="563.18,705.40 567.92,708.56 571.27,711.19 573.22,713.29 573.78,714.86"/>
        <lane id=":24_0_1" index="1" disallow="pedestrian" speed="9.13" length="12.27" shape="563.18,705.40 566.59,707.83 568.97,710.16 570.30,712.39 570.60,714.51"/>
    </edge>
    <edge id=":24_2" function="internal">
        <lane id=":24_2_0" index="0" disallow="pedestrian" speed="6.91" length="2.33" shape="564.24,713.83 564.21,712.07 564.05,711.52"/>
    </edge>
    <edge id=":24_3" function="internal">
        <lane id=":24_3_0" index="0" disallow="pedestrian" speed="6.91" length="4.39" shape="564.05,711.52 563.75,710.53 562.83,709.21 561.47,708.10"/>
    </edge>
    <edge id=":24_c0" function="crossing" crossingEdges="-25 25">
        <lane id=":24_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="562.31,710.52 565.72,705.11" outlineShape="560.62,709.46 564.03,704.04 568.42,704.57 565.09,702.35 564.03,704.04 567.41,706.18 564.00,711.59 562.66,713.27 562.67,712.78 562.55,711.97 562.29,711.24 561.87,710.58 561.32,709.98"/>
    </edge>
    <edge id=":24_w0" function="walkingarea">
        <lane id=":24_w0_0" index="0" allow="pedestrian" speed="2.78" length="11.22" width="4.00" shape="575.37,715.03 577.36,715.24 577.16,713.54 576.23,711.66 574.55,709.60 572.14,707.37 568.99,704.95 565.09,702.35 564.03,704.04 567.60,706.40 570.50,708.55 572.73,710.49 574.28,712.21 575.16,713.72"/>
    </edge>
    <edge id=":24_w1" function="walkingarea">
        <lane id=":24_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.98" width="4.00" shape="560.62,709.46 559.55,711.15 560.66,713.44 562.65,713.66 562.67,712.78 562.55,711.97 562.29,711.24 561.87,710.58 561.32,709.98"/>
    </edge>
    <edge id=":240_w0" function="walkingarea">
        <lane id=":240_w0_0" index="0" allow="pedestrian" speed="2.78" length="11.60" width="2.00" shape="796.17,487.50 794.27,488.13 807.17,483.82 805.28,484.46"/>
    </edge>
    <edge id=":260_w0" function="walkingarea">
        <lane id=":260_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.80" width="2.00" shape="848.81,377.47 848.72,379.47 849.50,362.69 849.41,364.69"/>
    </edge>
    <edge id=":269_0" function="internal">
        <lane id=":269_0_0" index="0" disallow="pedestrian" speed="12.20" length="9.39" shape="185.16,324.61 184.56,320.61 184.15,317.67 183.12,315.53"/>
        <lane id=":269_0_1" index="1" disallow="pedestrian" speed="13.24" length="11.91" shape="188.29,323.93 187.51,319.23 186.88,315.81 185.35,313.00 184.99,312.70"/>
    </edge>
    <edge id=":269_2" function="internal">
        <lane id=":269_2_0" index="0" disallow="pedestrian" speed="8.50" length="15.30" shape="188.29,323.93 187.72,317.91 188.98,313.69 192.08,311.27 192.98,311.16"/>
    </edge>
    <edge id=":269_9" function="internal">
        <lane id=":269_9_0" index="0" disallow="pedestrian" speed="12.20" length="4.07" shape="183.12,315.53 182.99,315.25 180.14,312.79"/>
        <lane id=":269_9_1" index="1" disallow="pedestrian" speed="13.24" length="4.03" shape="184.99,312.70 181.90,310.12"/>
    </edge>
    <edge id=":269_10" function="internal">
        <lane id=":269_10_0" index="0" disallow="pedestrian" speed="8.50" length="4.06" shape="192.98,311.16 197.01,310.66"/>
    </edge>
    <edge id=":269_3" function="internal">
        <lane id=":269_3_0" index="0" disallow="pedestrian" speed="6.27" length="5.70" shape="196.69,317.05 193.86,317.31 192.03,318.44 191.76,319.09"/>
    </edge>
    <edge id=":269_4" function="internal">
        <lane id=":269_4_0" index="0" disallow="pedestrian" speed="13.89" length="16.61" shape="196.69,317.05 191.51,316.87 187.89,316.53 184.53,315.39 180.14,312.79"/>
        <lane id=":269_4_1" index="1" disallow="pedestrian" speed="13.89" length="16.61" shape="196.85,313.85 192.17,313.71 188.90,313.44 185.87,312.44 181.90,310.12"/>
    </edge>
    <edge id=":269_11" function="internal">
        <lane id=":269_11_0" index="0" disallow="pedestrian" speed="6.27" length="4.28" shape="191.76,319.09 191.22,320.42 191.42,323.26"/>
    </edge>
    <edge id=":269_6" function="internal">
        <lane id=":269_6_0" index="0" disallow="pedestrian" speed="13.89" length="14.00" shape="183.66,307.45 187.20,308.98 190.00,308.73 193.00,307.84 197.17,307.46"/>
        <lane id=":269_6_1" index="1" disallow="pedestrian" speed="13.89" length="14.00" shape="183.66,307.45 187.20,309.50 189.91,310.35 192.84,310.55 197.01,310.66"/>
    </edge>
    <edge id=":269_8" function="internal">
        <lane id=":269_8_0" index="0" disallow="pedestrian" speed="13.89" length="4.49" shape="183.66,307.45 187.15,310.30"/>
    </edge>
    <edge id=":269_12" function="internal">
        <lane id=":269_12_0" index="0" disallow="pedestrian" speed="13.89" length="13.93" shape="187.15,310.30 187.71,310.76 189.60,313.95 190.46,317.84 191.42,323.26"/>
    </edge>
    <edge id=":269_c0" function="crossing" crossingEdges="433 -433">
        <lane id=":269_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="192.56,320.97 183.18,322.99" outlineShape="192.98,322.92 183.60,324.94 183.50,324.97 183.60,324.94 183.19,322.39 183.06,320.97 182.76,321.03 192.14,319.01 194.22,319.01 193.41,319.60 192.96,320.45 192.82,321.55"/>
    </edge>
    <edge id=":269_c1" function="crossing" crossingEdges="-270 270">
        <lane id=":269_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="195.25,305.76 194.62,318.55" outlineShape="197.25,305.86 196.61,318.65 196.61,318.75 196.61,318.65 195.24,318.70 194.17,319.02 193.41,319.60 192.96,320.45 192.62,318.45 193.25,305.67 193.22,306.34 194.47,306.02"/>
    </edge>
    <edge id=":269_c2" function="crossing" crossingEdges="419 -419">
        <lane id=":269_c2_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="180.92,315.23 186.22,307.22" outlineShape="179.25,314.13 184.60,306.04 184.66,305.95 184.55,306.12 186.89,307.29 188.43,307.49 182.17,316.97 181.18,315.65"/>
    </edge>
    <edge id=":269_w0" function="walkingarea">
        <lane id=":269_w0_0" index="0" allow="pedestrian" speed="2.78" length="7.12" width="4.00" shape="179.25,314.13 178.15,315.80 181.64,325.37 183.60,324.94 183.19,322.39 183.01,320.32 182.79,318.60 182.27,317.09 181.18,315.65"/>
    </edge>
    <edge id=":269_w1" function="walkingarea">
        <lane id=":269_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.35" width="4.00" shape="192.98,322.92 194.94,322.50 196.52,320.64 196.61,318.65 195.24,318.70 194.17,319.02 193.41,319.60 192.96,320.45 192.82,321.55"/>
    </edge>
    <edge id=":269_w2" function="walkingarea">
        <lane id=":269_w2_0" index="0" allow="pedestrian" speed="2.78" length="7.89" width="4.00" shape="197.25,305.86 197.34,303.87 185.65,304.45 184.55,306.12 186.89,307.29 188.78,307.54 190.50,307.19 192.31,306.57 194.47,306.02"/>
    </edge>
    <edge id=":279_0" function="internal">
        <lane id=":279_0_0" index="0" disallow="pedestrian" speed="6.92" length="6.01" shape="271.54,201.71 270.20,199.71 268.31,198.66 266.87,198.59"/>
    </edge>
    <edge id=":279_1" function="internal">
        <lane id=":279_1_0" index="0" disallow="pedestrian" speed="13.89" length="14.83" shape="271.54,201.71 269.59,197.73 268.21,194.86 267.71,191.92 268.43,187.76"/>
    </edge>
    <edge id=":279_6" function="internal">
        <lane id=":279_6_0" index="0" disallow="pedestrian" speed="6.92" length="4.11" shape="266.87,198.59 265.87,198.54 262.88,199.38"/>
    </edge>
    <edge id=":279_2" function="internal">
        <lane id=":279_2_0" index="0" disallow="pedestrian" speed="13.10" length="12.66" shape="271.51,188.61 270.95,192.15 271.48,194.63 272.76,197.06 274.48,200.44"/>
    </edge>
    <edge id=":279_3" function="internal">
        <lane id=":279_3_0" index="0" disallow="pedestrian" speed="10.59" length="2.37" shape="271.51,188.61 270.45,190.73"/>
    </edge>
    <edge id=":279_7" function="internal">
        <lane id=":279_7_0" index="0" disallow="pedestrian" speed="10.59" length="10.54" shape="270.45,190.73 268.46,192.73 265.54,194.63 261.69,196.40"/>
    </edge>
    <edge id=":279_4" function="internal">
        <lane id=":279_4_0" index="0" disallow="pedestrian" speed="8.64" length="8.41" shape="260.51,193.43 262.09,192.51 263.42,191.12 264.51,189.25 265.35,186.90"/>
    </edge>
    <edge id=":279_5" function="internal">
        <lane id=":279_5_0" index="0" disallow="pedestrian" speed="8.96" length="17.69" shape="260.51,193.43 264.88,192.47 268.66,193.32 271.86,195.98 274.48,200.44"/>
    </edge>
    <edge id=":279_c0" function="crossing" crossingEdges="-280 280">
        <lane id=":279_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="275.15,197.97 269.28,200.51" outlineShape="275.95,199.81 270.07,202.35 269.47,201.33 268.66,200.62 267.66,200.22 266.60,200.14 268.48,198.68 274.36,196.14 274.07,196.26 274.86,197.61"/>
    </edge>
    <edge id=":279_c1" function="crossing" crossingEdges="441 -441">
        <lane id=":279_c1_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="263.27,188.41 272.52,190.96" outlineShape="263.80,186.48 273.06,189.04 272.60,191.34 272.65,193.07 262.12,190.16 262.22,190.04 262.83,189.04 263.36,187.85"/>
    </edge>
    <edge id=":279_c2" function="crossing" crossingEdges="439 -439">
        <lane id=":279_c2_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="265.33,200.12 261.77,191.20" outlineShape="263.47,200.86 259.91,191.95 259.88,191.85 259.91,191.95 260.76,191.50 261.53,190.86 262.22,190.04 262.83,189.04 262.95,188.77 267.52,200.21 266.46,200.13 265.07,200.34"/>
    </edge>
    <edge id=":279_w0" function="walkingarea">
        <lane id=":279_w0_0" index="0" allow="pedestrian" speed="2.78" length="4.01" width="4.00" shape="263.47,200.86 264.22,202.72 268.24,203.14 270.07,202.35 269.47,201.33 268.66,200.62 267.66,200.22 266.46,200.13 265.07,200.34"/>
    </edge>
    <edge id=":279_w1" function="walkingarea">
        <lane id=":279_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.78" width="4.00" shape="275.95,199.81 277.78,199.01 274.98,189.57 273.06,189.04 272.60,191.34 272.65,193.08 273.11,194.52 273.88,195.93 274.86,197.61"/>
    </edge>
    <edge id=":279_w2" function="walkingarea">
        <lane id=":279_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.86" width="4.00" shape="263.80,186.48 261.88,185.94 259.17,190.09 259.91,191.95 260.76,191.50 261.53,190.86 262.22,190.04 262.83,189.04 263.36,187.85"/>
    </edge>
    <edge id=":285_0" function="internal">
        <lane id=":285_0_0" index="0" disallow="pedestrian" speed="9.58" length="7.34" shape="416.34,292.82 413.04,290.63 410.15,289.27 409.97,289.24"/>
    </edge>
    <edge id=":285_1" function="internal">
        <lane id=":285_1_0" index="0" disallow="pedestrian" speed="7.94" length="14.68" shape="418.24,290.25 415.36,287.39 414.16,284.34 414.64,281.10 416.81,277.66"/>
    </edge>
    <edge id=":285_6" function="internal">
        <lane id=":285_6_0" index="0" disallow="pedestrian" speed="9.58" length="4.43" shape="409.97,289.24 407.67,288.74 405.61,289.04"/>
    </edge>
    <edge id=":285_2" function="internal">
        <lane id=":285_2_0" index="0" disallow="pedestrian" speed="6.43" length="9.26" shape="419.24,279.74 417.88,281.91 417.57,283.95 418.33,285.88 420.15,287.68"/>
    </edge>
    <edge id=":285_3" function="internal">
        <lane id=":285_3_0" index="0" disallow="pedestrian" speed="13.89" length="16.81" shape="419.24,279.74 415.94,283.43 413.31,285.64 410.24,287.23 405.61,289.04"/>
    </edge>
    <edge id=":285_4" function="internal">
        <lane id=":285_4_0" index="0" disallow="pedestrian" speed="13.89" length="15.20" shape="404.47,286.05 408.66,284.41 411.44,282.99 413.82,281.00 416.81,277.66"/>
    </edge>
    <edge id=":285_5" function="internal">
        <lane id=":285_5_0" index="0" disallow="pedestrian" speed="11.26" length="16.47" shape="404.47,286.05 408.79,284.88 412.84,284.76 416.63,285.69 420.15,287.68"/>
    </edge>
    <edge id=":285_c0" function="crossing" crossingEdges="-304 304">
        <lane id=":285_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="419.50,285.20 413.78,292.91" outlineShape="421.10,286.39 415.33,294.19 413.38,292.71 412.03,291.91 412.17,291.72 417.89,284.01 419.44,282.55 419.34,282.80 419.28,283.76 419.55,284.67 420.16,285.55"/>
    </edge>
    <edge id=":285_c1" function="crossing" crossingEdges="465 -465">
        <lane id=":285_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="414.29,278.15 419.16,282.30" outlineShape="415.51,276.56 420.46,280.78 420.54,280.84 420.46,280.78 419.73,281.81 419.34,282.80 419.28,283.76 419.55,284.67 419.71,284.90 417.87,283.82 412.99,279.67 412.90,279.59 413.59,278.91"/>
    </edge>
    <edge id=":285_c2" function="crossing" crossingEdges="-286 286">
        <lane id=":285_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="408.05,289.82 405.77,283.84" outlineShape="406.18,290.53 403.90,284.55 403.87,284.46 406.74,283.46 407.62,283.09 410.74,291.25 409.93,290.87 408.49,290.44 407.24,290.32"/>
    </edge>
    <edge id=":285_w0" function="walkingarea">
        <lane id=":285_w0_0" index="0" allow="pedestrian" speed="2.78" length="5.96" width="4.00" shape="406.18,290.53 406.90,292.40 414.19,295.71 415.39,294.11 413.38,292.71 411.56,291.63 409.93,290.87 408.49,290.44 407.24,290.32"/>
    </edge>
    <edge id=":285_w1" function="walkingarea">
        <lane id=":285_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.32" width="4.00" shape="421.10,286.39 422.29,284.79 421.98,282.07 420.46,280.78 419.73,281.81 419.34,282.80 419.28,283.76 419.55,284.67 420.16,285.55"/>
    </edge>
    <edge id=":285_w2" function="walkingarea">
        <lane id=":285_w2_0" index="0" allow="pedestrian" speed="2.78" length="8.73" width="4.00" shape="415.59,276.63 414.07,275.33 403.19,282.68 403.90,284.55 406.74,283.46 408.85,282.57 410.50,281.66 411.99,280.51 413.59,278.91"/>
    </edge>
    <edge id=":292_w0" function="walkingarea">
        <lane id=":292_w0_0" index="0" allow="pedestrian" speed="2.78" length="11.60" width="2.00" shape="490.29,319.90 488.73,318.65 499.37,327.12 497.80,325.87"/>
    </edge>
    <edge id=":30_0" function="internal">
        <lane id=":30_0_0" index="0" disallow="pedestrian" speed="8.34" length="9.06" shape="294.41,529.93 291.72,529.67 289.12,530.66 286.63,532.91 286.51,533.09"/>
    </edge>
    <edge id=":30_1" function="internal">
        <lane id=":30_1_0" index="0" disallow="pedestrian" speed="13.89" length="22.97" shape="294.41,529.93 288.33,528.40 283.49,527.60 278.59,526.23 272.32,523.04"/>
        <lane id=":30_1_1" index="1" disallow="pedestrian" speed="13.89" length="22.97" shape="294.41,529.93 288.55,527.96 284.24,526.18 279.90,523.87 273.99,520.31"/>
    </edge>
    <edge id=":30_3" function="internal">
        <lane id=":30_3_0" index="0" disallow="pedestrian" speed="9.14" length="5.26" shape="294.41,529.93 289.65,527.66"/>
    </edge>
    <edge id=":30_15" function="internal">
        <lane id=":30_15_0" index="0" disallow="pedestrian" speed="8.34" length="4.01" shape="286.51,533.09 284.24,536.40"/>
    </edge>
    <edge id=":30_16" function="internal">
        <lane id=":30_16_0" index="0" disallow="pedestrian" speed="9.14" length="13.37" shape="289.65,527.66 286.73,524.53 285.62,520.52 286.34,515.65"/>
    </edge>
    <edge id=":30_4" function="internal">
        <lane id=":30_4_0" index="0" disallow="pedestrian" speed="7.16" length="6.49" shape="292.46,517.53 291.76,520.98 292.02,523.69 292.15,523.90"/>
    </edge>
    <edge id=":30_5" function="internal">
        <lane id=":30_5_0" index="0" disallow="pedestrian" speed="13.89" length="20.31" shape="292.46,517.53 290.61,523.37 289.12,527.30 287.24,531.06 284.24,536.40"/>
        <lane id=":30_5_1" index="1" disallow="pedestrian" speed="13.89" length="20.31" shape="289.40,516.59 287.62,522.23 286.18,526.03 284.36,529.66 281.46,534.82"/>
    </edge>
    <edge id=":30_7" function="internal">
        <lane id=":30_7_0" index="0" disallow="pedestrian" speed="8.50" length="4.31" shape="289.40,516.59 287.44,520.43"/>
    </edge>
    <edge id=":30_17" function="internal">
        <lane id=":30_17_0" index="0" disallow="pedestrian" speed="7.16" length="4.54" shape="292.15,523.90 293.23,525.66 295.39,526.88"/>
    </edge>
    <edge id=":30_18" function="internal">
        <lane id=":30_18_0" index="0" disallow="pedestrian" speed="8.50" length="14.95" shape="287.44,520.43 287.16,520.98 283.85,523.06 279.46,522.84 273.99,520.31"/>
    </edge>
    <edge id=":30_8" function="internal">
        <lane id=":30_8_0" index="0" disallow="pedestrian" speed="6.28" length="5.66" shape="275.67,517.58 278.27,518.71 280.40,518.60 280.94,518.17"/>
    </edge>
    <edge id=":30_9" function="internal">
        <lane id=":30_9_0" index="0" disallow="pedestrian" speed="13.89" length="21.89" shape="275.67,517.58 281.01,520.81 285.16,523.04 289.49,524.87 295.39,526.88"/>
    </edge>
    <edge id=":30_10" function="internal">
        <lane id=":30_10_0" index="0" disallow="pedestrian" speed="9.64" length="5.46" shape="275.67,517.58 279.94,520.98"/>
    </edge>
    <edge id=":30_19" function="internal">
        <lane id=":30_19_0" index="0" disallow="pedestrian" speed="6.28" length="4.28" shape="280.94,518.17 282.08,517.27 283.28,514.71"/>
    </edge>
    <edge id=":30_20" function="internal">
        <lane id=":30_20_0" index="0" disallow="pedestrian" speed="9.64" length="15.09" shape="279.94,520.98 280.36,521.32 282.89,525.44 283.26,529.94 281.46,534.82"/>
    </edge>
    <edge id=":30_11" function="internal">
        <lane id=":30_11_0" index="0" disallow="pedestrian" speed="7.05" length="6.41" shape="275.89,531.66 276.69,529.33 276.35,527.12 275.37,525.71"/>
    </edge>
    <edge id=":30_12" function="internal">
        <lane id=":30_12_0" index="0" disallow="pedestrian" speed="13.89" length="18.91" shape="275.89,531.66 278.59,526.86 280.28,523.48 281.63,519.95 283.28,514.71"/>
        <lane id=":30_12_1" index="1" disallow="pedestrian" speed="13.89" length="18.91" shape="278.68,533.24 281.48,528.26 283.23,524.76 284.62,521.09 286.34,515.65"/>
    </edge>
    <edge id=":30_14" function="internal">
        <lane id=":30_14_0" index="0" disallow="pedestrian" speed="10.10" length="5.02" shape="278.68,533.24 281.73,529.26"/>
    </edge>
    <edge id=":30_21" function="internal">
        <lane id=":30_21_0" index="0" disallow="pedestrian" speed="7.05" length="4.09" shape="275.37,525.71 274.90,525.02 272.32,523.04"/>
    </edge>
    <edge id=":30_22" function="internal">
        <lane id=":30_22_0" index="0" disallow="pedestrian" speed="10.10" length="14.58" shape="281.73,529.26 281.84,529.12 285.68,526.68 290.19,525.94 295.39,526.88"/>
    </edge>
    <edge id=":30_c0" function="crossing" crossingEdges="-31 31">
        <lane id=":30_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="293.98,524.74 292.01,530.83" outlineShape="295.88,525.36 293.91,531.45 292.51,531.23 291.11,531.48 289.72,532.20 289.63,532.28 290.11,530.22 292.07,524.13 293.43,522.14 293.52,522.91 293.99,524.00 294.78,524.82"/>
    </edge>
    <edge id=":30_c1" function="crossing" crossingEdges="58 -58">
        <lane id=":30_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="281.17,516.15 293.40,519.91" outlineShape="281.75,514.24 293.99,518.00 293.52,519.91 293.36,521.55 293.41,522.01 292.81,521.82 280.58,518.06 278.76,517.05 279.77,516.92 280.57,516.40 281.23,515.51"/>
    </edge>
    <edge id=":30_c2" function="crossing" crossingEdges="50 -50">
        <lane id=":30_c2_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="273.19,525.45 278.21,517.27" outlineShape="271.48,524.40 276.50,516.22 277.73,516.83 278.82,517.06 279.77,516.92 280.57,516.40 279.91,518.31 274.89,526.49 274.48,527.17 274.02,526.47 272.95,525.43"/>
    </edge>
    <edge id=":30_c3" function="crossing" crossingEdges="52 -52">
        <lane id=":30_c3_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="286.62,535.46 275.49,529.13" outlineShape="285.63,537.19 274.50,530.87 274.96,529.74 275.03,528.63 274.72,527.54 274.21,526.75 276.48,527.39 287.61,533.72 287.93,533.90 286.98,535.06"/>
    </edge>
    <edge id=":30_w0" function="walkingarea">
        <lane id=":30_w0_0" index="0" allow="pedestrian" speed="2.78" length="6.14" width="4.00" shape="285.63,537.19 287.37,538.18 293.30,533.35 293.91,531.45 292.51,531.23 291.11,531.48 289.72,532.20 288.35,533.39 286.98,535.06"/>
    </edge>
    <edge id=":30_w1" function="walkingarea">
        <lane id=":30_w1_0" index="0" allow="pedestrian" speed="2.78" length="4.57" width="4.00" shape="295.88,525.36 296.50,523.46 295.90,518.59 293.99,518.00 293.52,519.91 293.36,521.55 293.52,522.91 293.99,524.00 294.78,524.82"/>
    </edge>
    <edge id=":30_w2" function="walkingarea">
        <lane id=":30_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.35" width="4.00" shape="281.75,514.24 279.84,513.65 277.55,514.51 276.50,516.22 277.73,516.83 278.82,517.06 279.77,516.92 280.57,516.40 281.23,515.51"/>
    </edge>
    <edge id=":30_w3" function="walkingarea">
        <lane id=":30_w3_0" index="0" allow="pedestrian" speed="2.78" length="4.25" width="4.00" shape="271.48,524.40 270.44,526.11 272.76,529.88 274.50,530.87 274.96,529.74 275.03,528.63 274.72,527.54 274.02,526.47 272.95,525.43"/>
    </edge>
    <edge id=":302_0" function="internal">
        <lane id=":302_0_0" index="0" disallow="pedestrian" speed="6.48" length="4.84" shape="644.44,116.20 642.13,115.23 640.08,115.24 639.83,115.37"/>
    </edge>
    <edge id=":302_1" function="internal">
        <lane id=":302_1_0" index="0" disallow="pedestrian" speed="13.89" length="18.57" shape="644.44,116.20 639.93,113.03 637.03,110.48 633.96,108.30 628.95,106.22"/>
    </edge>
    <edge id=":302_2" function="internal">
        <lane id=":302_2_0" index="0" disallow="pedestrian" speed="10.46" length="4.01" shape="646.09,113.46 642.99,110.93"/>
    </edge>
    <edge id=":302_14" function="internal">
        <lane id=":302_14_0" index="0" disallow="pedestrian" speed="6.48" length="4.29" shape="639.83,115.37 638.28,116.23 636.75,118.22"/>
    </edge>
    <edge id=":302_15" function="internal">
        <lane id=":302_15_0" index="0" disallow="pedestrian" speed="10.46" length="12.60" shape="642.99,110.93 640.92,107.68 639.89,103.73 639.89,99.07"/>
    </edge>
    <edge id=":302_3" function="internal">
        <lane id=":302_3_0" index="0" disallow="pedestrian" speed="7.97" length="5.12" shape="646.26,99.73 646.22,102.49 646.73,104.78"/>
    </edge>
    <edge id=":302_4" function="internal">
        <lane id=":302_4_0" index="0" disallow="pedestrian" speed="13.89" length="21.15" shape="646.26,99.73 645.01,105.76 642.95,109.59 640.16,113.11 636.75,118.22"/>
    </edge>
    <edge id=":302_5" function="internal">
        <lane id=":302_5_0" index="0" disallow="pedestrian" speed="8.52" length="4.50" shape="643.08,99.40 641.83,103.72"/>
    </edge>
    <edge id=":302_16" function="internal">
        <lane id=":302_16_0" index="0" disallow="pedestrian" speed="7.97" length="4.23" shape="646.73,104.78 647.79,106.62 649.40,107.98"/>
    </edge>
    <edge id=":302_17" function="internal">
        <lane id=":302_17_0" index="0" disallow="pedestrian" speed="8.52" length="14.28" shape="641.83,103.72 641.77,103.94 638.98,106.59 634.70,107.35 628.95,106.22"/>
    </edge>
    <edge id=":302_6" function="internal">
        <lane id=":302_6_0" index="0" disallow="pedestrian" speed="6.31" length="5.47" shape="629.92,103.17 632.64,103.63 634.68,103.04 635.06,102.59"/>
    </edge>
    <edge id=":302_7" function="internal">
        <lane id=":302_7_0" index="0" disallow="pedestrian" speed="13.89" length="19.85" shape="629.92,103.17 635.78,104.48 640.01,104.78 644.07,105.47 649.40,107.98"/>
        <lane id=":302_7_1" index="1" disallow="pedestrian" speed="13.89" length="19.85" shape="629.92,103.17 635.43,104.89 639.19,106.18 642.76,107.85 647.75,110.72"/>
    </edge>
    <edge id=":302_9" function="internal">
        <lane id=":302_9_0" index="0" disallow="pedestrian" speed="8.75" length="7.15" shape="629.92,103.17 635.22,105.67 636.07,106.65"/>
    </edge>
    <edge id=":302_18" function="internal">
        <lane id=":302_18_0" index="0" disallow="pedestrian" speed="6.31" length="4.29" shape="635.06,102.59 636.04,101.41 636.71,98.74"/>
    </edge>
    <edge id=":302_19" function="internal">
        <lane id=":302_19_0" index="0" disallow="pedestrian" speed="8.75" length="12.71" shape="636.07,106.65 638.12,109.01 638.63,113.20 636.75,118.22"/>
    </edge>
    <edge id=":302_10" function="internal">
        <lane id=":302_10_0" index="0" disallow="pedestrian" speed="6.64" length="6.48" shape="631.18,115.07 632.50,111.94 632.57,109.41 632.28,108.95"/>
    </edge>
    <edge id=":302_11" function="internal">
        <lane id=":302_11_0" index="0" disallow="pedestrian" speed="13.89" length="18.13" shape="631.18,115.07 633.71,110.56 635.20,107.31 636.07,103.85 636.71,98.74"/>
        <lane id=":302_11_1" index="1" disallow="pedestrian" speed="13.89" length="18.13" shape="633.97,116.65 636.68,111.79 638.28,108.29 639.21,104.57 639.89,99.07"/>
    </edge>
    <edge id=":302_13" function="internal">
        <lane id=":302_13_0" index="0" disallow="pedestrian" speed="8.64" length="6.78" shape="633.97,116.65 637.08,112.30 638.23,111.45"/>
    </edge>
    <edge id=":302_20" function="internal">
        <lane id=":302_20_0" index="0" disallow="pedestrian" speed="6.64" length="4.45" shape="632.28,108.95 631.39,107.51 628.95,106.22"/>
    </edge>
    <edge id=":302_21" function="internal">
        <lane id=":302_21_0" index="0" disallow="pedestrian" speed="8.64" length="10.32" shape="638.23,111.45 640.41,109.86 643.97,109.33 647.75,110.72"/>
    </edge>
    <edge id=":302_c0" function="crossing" crossingEdges="471 -471">
        <lane id=":302_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="648.52,105.58 641.90,116.54" outlineShape="650.23,106.61 643.61,117.57 642.50,117.03 641.46,116.80 640.51,116.88 639.64,117.28 639.40,117.49 640.19,115.51 646.80,104.55 647.88,102.83 648.19,104.06 648.68,105.09 649.36,105.94"/>
    </edge>
    <edge id=":302_c1" function="crossing" crossingEdges="473 -473">
        <lane id=":302_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="634.91,100.56 647.64,101.88" outlineShape="635.12,98.57 647.85,99.89 647.77,101.46 647.89,102.85 648.16,103.94 647.44,103.87 634.71,102.55 632.71,101.92 632.82,101.91 633.71,101.56 634.39,100.89 634.86,99.89"/>
    </edge>
    <edge id=":302_c2" function="crossing" crossingEdges="477 -477">
        <lane id=":302_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="630.37,108.36 632.31,102.26" outlineShape="628.46,107.75 630.41,101.65 631.72,101.94 632.82,101.91 633.71,101.56 634.39,100.89 634.44,100.78 634.22,102.87 632.27,108.96 630.93,110.88 630.92,110.06 630.50,109.08 629.68,108.31"/>
    </edge>
    <edge id=":302_c3" function="crossing" crossingEdges="-303 303">
        <lane id=":302_c3_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="639.13,117.27 630.77,112.55" outlineShape="638.14,119.01 629.79,114.29 629.70,114.24 629.79,114.29 630.56,112.67 630.94,111.26 630.92,110.33 631.75,110.80 640.11,115.53 641.77,116.87 641.46,116.80 640.51,116.88 639.64,117.28 638.85,117.99"/>
    </edge>
    <edge id=":302_w0" function="walkingarea">
        <lane id=":302_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.31" width="4.00" shape="638.14,119.01 639.88,119.99 642.58,119.29 643.61,117.57 642.50,117.03 641.46,116.80 640.51,116.88 639.64,117.28 638.85,117.99"/>
    </edge>
    <edge id=":302_w1" function="walkingarea">
        <lane id=":302_w1_0" index="0" allow="pedestrian" speed="2.78" length="4.15" width="4.00" shape="650.23,106.61 651.26,104.90 649.84,100.10 647.85,99.89 647.77,101.46 647.89,102.85 648.19,104.06 648.68,105.09 649.36,105.94"/>
    </edge>
    <edge id=":302_w2" function="walkingarea">
        <lane id=":302_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.34" width="4.00" shape="635.12,98.57 633.13,98.36 631.02,99.75 630.41,101.65 631.72,101.94 632.82,101.91 633.71,101.56 634.39,100.89 634.86,99.89"/>
    </edge>
    <edge id=":302_w3" function="walkingarea">
        <lane id=":302_w3_0" index="0" allow="pedestrian" speed="2.78" length="4.02" width="4.00" shape="628.46,107.75 627.85,109.65 628.05,113.30 629.79,114.29 630.56,112.67 630.94,111.26 630.92,110.06 630.50,109.08 629.68,108.31"/>
    </edge>
    <edge id=":4_0" function="internal">
        <lane id=":4_0_0" index="0" disallow="pedestrian" speed="10.06" length="17.22" shape="585.02,597.13 586.05,602.46 585.90,606.88 584.57,610.39 582.06,612.99"/>
        <lane id=":4_0_1" index="1" disallow="pedestrian" speed="8.88" length="13.26" shape="581.94,597.99 582.82,602.28 582.83,605.77 581.97,608.46 580.24,610.35"/>
    </edge>
    <edge id=":4_2" function="internal">
        <lane id=":4_2_0" index="0" disallow="pedestrian" speed="6.67" length="2.68" shape="576.61,605.09 578.00,603.83 578.40,603.14"/>
    </edge>
    <edge id=":4_3" function="internal">
        <lane id=":4_3_0" index="0" disallow="pedestrian" speed="6.67" length="4.44" shape="578.40,603.14 578.84,602.37 579.13,600.71 578.86,598.86"/>
    </edge>
    <edge id=":4_c0" function="crossing" crossingEdges="-183 183">
        <lane id=":4_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="577.86,601.21 587.10,598.62" outlineShape="577.32,599.29 586.56,596.69 589.34,600.07 588.49,596.15 586.56,596.69 587.64,600.55 578.40,603.14 576.21,603.35 576.41,603.18 576.95,602.53 577.31,601.82 577.49,601.04 577.49,600.20"/>
    </edge>
    <edge id=":4_w0" function="walkingarea">
        <lane id=":4_w0_0" index="0" allow="pedestrian" speed="2.78" length="12.75" width="4.00" shape="582.97,614.30 584.11,615.95 586.54,613.80 588.29,611.20 589.36,608.13 589.75,604.60 589.46,600.61 588.49,596.15 586.56,596.69 587.45,600.71 587.74,604.29 587.44,607.44 586.55,610.16 585.05,612.44"/>
    </edge>
    <edge id=":4_w1" function="walkingarea">
        <lane id=":4_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.02" width="4.00" shape="577.32,599.29 575.39,599.83 574.56,602.12 575.70,603.77 576.41,603.18 576.95,602.53 577.31,601.82 577.49,601.04 577.49,600.20"/>
    </edge>
    <edge id=":418_0" function="internal">
        <lane id=":418_0_0" index="0" disallow="pedestrian" speed="7.78" length="7.41" shape="127.63,278.10 125.12,277.00 122.57,276.99 120.62,277.81"/>
    </edge>
    <edge id=":418_1" function="internal">
        <lane id=":418_1_0" index="0" disallow="pedestrian" speed="13.89" length="22.91" shape="127.63,278.10 121.97,273.96 118.08,270.73 114.21,268.06 108.59,265.58"/>
    </edge>
    <edge id=":418_2" function="internal">
        <lane id=":418_2_0" index="0" disallow="pedestrian" speed="7.78" length="5.52" shape="129.39,275.43 125.51,272.01 125.39,271.69"/>
    </edge>
    <edge id=":418_14" function="internal">
        <lane id=":418_14_0" index="0" disallow="pedestrian" speed="7.78" length="4.07" shape="120.62,277.81 120.00,278.07 117.38,280.25"/>
    </edge>
    <edge id=":418_15" function="internal">
        <lane id=":418_15_0" index="0" disallow="pedestrian" speed="7.78" length="12.09" shape="125.39,271.69 124.23,268.61 125.55,265.23 129.47,261.85"/>
    </edge>
    <edge id=":418_3" function="internal">
        <lane id=":418_3_0" index="0" disallow="pedestrian" speed="6.20" length="6.41" shape="131.20,264.54 128.83,266.58 128.03,268.63 128.42,269.65"/>
    </edge>
    <edge id=":418_4" function="internal">
        <lane id=":418_4_0" index="0" disallow="pedestrian" speed="13.89" length="21.09" shape="131.20,264.54 126.52,268.23 123.87,271.61 121.43,275.38 117.38,280.25"/>
        <lane id=":418_4_1" index="1" disallow="pedestrian" speed="13.89" length="21.09" shape="131.20,264.54 126.16,267.87 122.73,270.48 119.50,273.49 115.08,278.03"/>
    </edge>
    <edge id=":418_6" function="internal">
        <lane id=":418_6_0" index="0" disallow="pedestrian" speed="13.89" length="4.90" shape="131.20,264.54 126.77,266.62"/>
    </edge>
    <edge id=":418_16" function="internal">
        <lane id=":418_16_0" index="0" disallow="pedestrian" speed="6.20" length="4.24" shape="128.42,269.65 128.81,270.69 131.16,272.76"/>
    </edge>
    <edge id=":418_17" function="internal">
        <lane id=":418_17_0" index="0" disallow="pedestrian" speed="13.89" length="18.54" shape="126.77,266.62 126.40,266.79 121.03,267.72 115.09,267.31 108.59,265.58"/>
    </edge>
    <edge id=":418_7" function="internal">
        <lane id=":418_7_0" index="0" disallow="pedestrian" speed="12.38" length="13.54" shape="110.72,259.55 115.76,260.93 120.28,261.32 124.01,260.77"/>
    </edge>
    <edge id=":418_8" function="internal">
        <lane id=":418_8_0" index="0" disallow="pedestrian" speed="13.89" length="24.49" shape="110.72,259.55 117.58,262.54 122.11,265.60 126.06,268.94 131.16,272.76"/>
    </edge>
    <edge id=":418_9" function="internal">
        <lane id=":418_9_0" index="0" disallow="pedestrian" speed="8.48" length="7.96" shape="109.65,262.56 115.69,265.54 116.47,266.49"/>
    </edge>
    <edge id=":418_18" function="internal">
        <lane id=":418_18_0" index="0" disallow="pedestrian" speed="12.38" length="4.06" shape="124.01,260.77 124.27,260.74 127.73,259.16"/>
    </edge>
    <edge id=":418_19" function="internal">
        <lane id=":418_19_0" index="0" disallow="pedestrian" speed="8.48" length="13.35" shape="116.47,266.49 118.60,269.11 118.40,273.27 115.08,278.03"/>
    </edge>
    <edge id=":418_10" function="internal">
        <lane id=":418_10_0" index="0" disallow="pedestrian" speed="6.19" length="6.49" shape="110.48,273.58 112.34,271.03 112.65,268.85 112.01,267.92"/>
    </edge>
    <edge id=":418_11" function="internal">
        <lane id=":418_11_0" index="0" disallow="pedestrian" speed="13.89" length="22.21" shape="110.48,273.58 115.14,268.77 118.49,265.63 122.15,262.85 127.73,259.16"/>
        <lane id=":418_11_1" index="1" disallow="pedestrian" speed="13.89" length="22.21" shape="112.78,275.80 117.29,271.15 120.53,268.11 124.07,265.42 129.47,261.85"/>
    </edge>
    <edge id=":418_13" function="internal">
        <lane id=":418_13_0" index="0" disallow="pedestrian" speed="10.22" length="5.81" shape="112.78,275.80 117.29,272.14"/>
    </edge>
    <edge id=":418_20" function="internal">
        <lane id=":418_20_0" index="0" disallow="pedestrian" speed="6.19" length="4.24" shape="112.01,267.92 111.40,267.03 108.59,265.58"/>
    </edge>
    <edge id=":418_21" function="internal">
        <lane id=":418_21_0" index="0" disallow="pedestrian" speed="10.22" length="14.66" shape="117.29,272.14 121.85,270.41 126.47,270.61 131.16,272.76"/>
    </edge>
    <edge id=":418_c0" function="crossing" crossingEdges="-419 419">
        <lane id=":418_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="130.37,270.32 125.08,278.33" outlineShape="132.04,271.42 126.75,279.43 126.69,279.52 126.75,279.43 125.44,278.78 124.11,278.51 122.75,278.63 122.39,278.77 123.41,277.23 128.70,269.22 130.17,267.72 129.93,268.64 130.16,269.57 130.87,270.49"/>
    </edge>
    <edge id=":418_c1" function="crossing" crossingEdges="593 -593">
        <lane id=":418_c1_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="125.18,258.90 130.39,266.97" outlineShape="126.87,257.82 132.07,265.89 132.12,265.97 130.89,266.80 130.17,267.72 129.93,268.64 130.16,269.57 128.71,268.06 123.50,259.99 123.09,259.35 124.84,258.85"/>
    </edge>
    <edge id=":418_c2" function="crossing" crossingEdges="609 -609">
        <lane id=":418_c2_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="109.94,267.76 113.14,258.70" outlineShape="108.06,267.09 111.25,258.04 114.43,259.00 115.11,259.13 115.02,259.37 111.83,268.42 110.76,270.24 110.79,269.29 110.34,268.44 109.43,267.71"/>
    </edge>
    <edge id=":418_c3" function="crossing" crossingEdges="599 -599">
        <lane id=":418_c3_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="119.92,279.92 110.72,271.03" outlineShape="118.53,281.36 109.33,272.47 110.28,271.30 110.76,270.24 110.79,269.29 110.34,268.44 112.11,269.59 121.31,278.48 121.83,278.98 121.37,279.15 119.97,280.06"/>
    </edge>
    <edge id=":418_w0" function="walkingarea">
        <lane id=":418_w0_0" index="0" allow="pedestrian" speed="2.78" length="5.04" width="4.00" shape="118.53,281.36 119.97,282.75 125.64,281.10 126.75,279.43 125.44,278.78 124.11,278.51 122.75,278.63 121.37,279.15 119.97,280.06"/>
    </edge>
    <edge id=":418_w1" function="walkingarea">
        <lane id=":418_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.36" width="4.00" shape="132.04,271.42 133.14,269.76 133.15,267.57 132.07,265.89 130.89,266.80 130.17,267.72 129.93,268.64 130.16,269.57 130.87,270.49"/>
    </edge>
    <edge id=":418_w2" function="walkingarea">
        <lane id=":418_w2_0" index="0" allow="pedestrian" speed="2.78" length="9.71" width="4.00" shape="126.87,257.82 125.78,256.14 111.91,256.15 111.25,258.04 114.43,259.00 117.38,259.56 120.09,259.72 122.58,259.49 124.84,258.85"/>
    </edge>
    <edge id=":418_w3" function="walkingarea">
        <lane id=":418_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.36" width="4.00" shape="108.06,267.09 107.39,268.98 107.89,271.08 109.33,272.47 110.28,271.30 110.76,270.24 110.79,269.29 110.34,268.44 109.43,267.71"/>
    </edge>
    <edge id=":432_0" function="internal">
        <lane id=":432_0_0" index="0" disallow="pedestrian" speed="11.82" length="8.78" shape="217.90,421.42 214.36,421.16 211.98,422.07 209.88,423.74"/>
    </edge>
    <edge id=":432_1" function="internal">
        <lane id=":432_1_0" index="0" disallow="pedestrian" speed="10.36" length="4.31" shape="217.90,421.42 213.83,420.00"/>
    </edge>
    <edge id=":432_7" function="internal">
        <lane id=":432_7_0" index="0" disallow="pedestrian" speed="11.82" length="4.01" shape="209.88,423.74 209.75,423.84 206.68,426.15"/>
    </edge>
    <edge id=":432_8" function="internal">
        <lane id=":432_8_0" index="0" disallow="pedestrian" speed="10.36" length="12.31" shape="213.83,420.00 210.64,417.68 208.33,414.45 206.90,410.30"/>
    </edge>
    <edge id=":432_2" function="internal">
        <lane id=":432_2_0" index="0" disallow="pedestrian" speed="8.60" length="11.23" shape="210.03,409.63 210.91,411.38 212.73,412.88 215.51,414.14 219.23,415.16"/>
    </edge>
    <edge id=":432_3" function="internal">
        <lane id=":432_3_0" index="0" disallow="pedestrian" speed="9.79" length="15.77" shape="210.03,409.63 210.46,413.97 209.76,417.72 207.92,420.88 204.95,423.45"/>
    </edge>
    <edge id=":432_4" function="internal">
        <lane id=":432_4_0" index="0" disallow="pedestrian" speed="7.11" length="3.84" shape="201.48,418.07 202.88,416.82 203.73,415.22 203.76,415.07"/>
    </edge>
    <edge id=":432_5" function="internal">
        <lane id=":432_5_0" index="0" disallow="pedestrian" speed="13.89" length="18.80" shape="201.48,418.07 206.21,415.30 209.89,414.09 213.81,414.14 219.23,415.16"/>
        <lane id=":432_5_1" index="1" disallow="pedestrian" speed="13.28" length="16.25" shape="203.21,420.76 207.30,418.37 210.49,417.34 213.88,417.40 218.57,418.29"/>
    </edge>
    <edge id=":432_9" function="internal">
        <lane id=":432_9_0" index="0" disallow="pedestrian" speed="7.11" length="4.13" shape="203.76,415.07 204.03,413.27 203.77,410.98"/>
    </edge>
    <edge id=":432_c0" function="crossing" crossingEdges="610 -610">
        <lane id=":432_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="217.61,413.18 215.61,422.57" outlineShape="219.57,413.59 217.57,422.98 215.28,422.71 213.61,422.98 213.47,423.06 215.71,412.52 217.29,413.04"/>
    </edge>
    <edge id=":432_c1" function="crossing" crossingEdges="-433 433">
        <lane id=":432_c1_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="202.63,413.27 212.02,411.25" outlineShape="202.21,411.31 211.59,409.29 211.69,409.27 211.59,409.29 211.98,410.17 212.74,410.98 213.88,411.73 215.40,412.42 215.67,412.50 201.83,415.49 202.23,414.59 202.40,413.63 202.40,412.53"/>
    </edge>
    <edge id=":432_c2" function="crossing" crossingEdges="628 -628">
        <lane id=":432_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="209.22,426.41 202.30,415.65" outlineShape="207.54,427.49 200.61,416.73 201.33,416.14 201.87,415.43 202.23,414.59 202.40,413.63 202.40,412.53 202.31,411.97 210.70,425.01 209.52,426.04"/>
    </edge>
    <edge id=":432_w0" function="walkingarea">
        <lane id=":432_w0_0" index="0" allow="pedestrian" speed="2.78" length="6.69" width="4.00" shape="207.54,427.49 208.63,429.17 217.15,424.94 217.57,422.98 215.28,422.71 213.61,422.98 212.27,423.69 211.00,424.75 209.52,426.04"/>
    </edge>
    <edge id=":432_w1" function="walkingarea">
        <lane id=":432_w1_0" index="0" allow="pedestrian" speed="2.78" length="5.46" width="4.00" shape="219.57,413.59 219.98,411.64 213.55,408.87 211.59,409.29 211.98,410.17 212.74,410.98 213.88,411.73 215.40,412.42 217.29,413.04"/>
    </edge>
    <edge id=":432_w2" function="walkingarea">
        <lane id=":432_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.22" width="4.00" shape="202.21,411.31 200.25,411.73 199.53,415.05 200.61,416.73 201.33,416.14 201.87,415.43 202.23,414.59 202.40,413.63 202.40,412.53"/>
    </edge>
    <edge id=":438_0" function="internal">
        <lane id=":438_0_0" index="0" disallow="pedestrian" speed="13.89" length="17.76" shape="205.74,222.20 200.69,223.71 197.02,224.21 193.49,224.98 188.88,227.34"/>
    </edge>
    <edge id=":438_1" function="internal">
        <lane id=":438_1_0" index="0" disallow="pedestrian" speed="11.29" length="4.43" shape="204.55,219.23 200.23,220.22"/>
    </edge>
    <edge id=":438_6" function="internal">
        <lane id=":438_6_0" index="0" disallow="pedestrian" speed="11.29" length="15.81" shape="200.23,220.22 199.94,220.28 195.35,219.74 190.80,217.61 186.27,213.89"/>
    </edge>
    <edge id=":438_2" function="internal">
        <lane id=":438_2_0" index="0" disallow="pedestrian" speed="9.75" length="10.15" shape="190.80,209.37 194.77,212.99 198.19,215.35 198.78,215.57"/>
    </edge>
    <edge id=":438_3" function="internal">
        <lane id=":438_3_0" index="0" disallow="pedestrian" speed="8.52" length="14.78" shape="188.54,211.63 192.19,216.25 193.46,220.40 192.36,224.10 191.85,224.57"/>
    </edge>
    <edge id=":438_7" function="internal">
        <lane id=":438_7_0" index="0" disallow="pedestrian" speed="9.75" length="4.75" shape="198.78,215.57 201.05,216.44 203.36,216.26"/>
    </edge>
    <edge id=":438_8" function="internal">
        <lane id=":438_8_0" index="0" disallow="pedestrian" speed="8.52" length="4.06" shape="191.85,224.57 188.88,227.34"/>
    </edge>
    <edge id=":438_4" function="internal">
        <lane id=":438_4_0" index="0" disallow="pedestrian" speed="6.31" length="5.50" shape="185.41,221.96 187.50,220.15 188.34,218.20 188.22,217.60"/>
    </edge>
    <edge id=":438_5" function="internal">
        <lane id=":438_5_0" index="0" disallow="pedestrian" speed="13.89" length="18.31" shape="187.14,224.65 191.72,221.73 194.95,219.87 198.33,218.30 203.36,216.26"/>
    </edge>
    <edge id=":438_9" function="internal">
        <lane id=":438_9_0" index="0" disallow="pedestrian" speed="6.31" length="4.29" shape="188.22,217.60 187.93,216.11 186.27,213.89"/>
    </edge>
    <edge id=":438_c0" function="crossing" crossingEdges="-439 439">
        <lane id=":438_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="200.91,215.51 204.47,224.43" outlineShape="202.77,214.77 206.33,223.69 202.81,224.85 202.51,224.91 197.88,213.31 198.52,213.76 200.19,214.59 201.61,214.93"/>
    </edge>
    <edge id=":438_c1" function="crossing" crossingEdges="1594 -1594">
        <lane id=":438_c1_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="186.55,216.44 193.35,209.66" outlineShape="185.07,215.10 191.94,208.24 194.39,210.58 194.86,210.97 194.76,211.07 187.97,217.86 186.21,219.00 186.28,218.92 186.57,218.01 186.48,217.05 186.00,216.06"/>
    </edge>
    <edge id=":438_c2" function="crossing" crossingEdges="-593 593">
        <lane id=":438_c2_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="191.43,227.60 186.22,219.53" outlineShape="189.80,228.77 184.49,220.53 184.54,220.62 185.60,219.79 186.28,218.92 186.57,218.01 186.48,217.05 186.43,216.95 187.90,218.45 193.11,226.52 193.28,226.79 192.94,226.91"/>
    </edge>
    <edge id=":438_w0" function="walkingarea">
        <lane id=":438_w0_0" index="0" allow="pedestrian" speed="2.78" length="10.94" width="4.00" shape="189.75,228.69 190.83,230.37 207.07,225.55 206.33,223.69 202.81,224.85 200.07,225.37 197.75,225.63 195.49,226.02 192.94,226.91"/>
    </edge>
    <edge id=":438_w1" function="walkingarea">
        <lane id=":438_w1_0" index="0" allow="pedestrian" speed="2.78" length="7.85" width="4.00" shape="202.77,214.77 202.03,212.92 193.35,206.83 191.94,208.24 194.39,210.58 196.58,212.42 198.52,213.76 200.19,214.59 201.61,214.93"/>
    </edge>
    <edge id=":438_w2" function="walkingarea">
        <lane id=":438_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.34" width="4.00" shape="185.14,215.02 183.73,216.44 183.46,218.94 184.54,220.62 185.60,219.79 186.28,218.92 186.57,218.01 186.48,217.05 186.00,216.06"/>
    </edge>
    <edge id=":44_0" function="internal">
        <lane id=":44_0_0" index="0" disallow="pedestrian" speed="7.96" length="9.82" shape="441.92,480.81 439.84,481.25 438.02,482.45 436.45,484.41 435.14,487.12"/>
    </edge>
    <edge id=":44_1" function="internal">
        <lane id=":44_1_0" index="0" disallow="pedestrian" speed="13.89" length="16.67" shape="441.92,480.81 437.01,480.76 433.66,480.25 430.39,479.22 425.70,477.64"/>
    </edge>
    <edge id=":44_2" function="internal">
        <lane id=":44_2_0" index="0" disallow="pedestrian" speed="13.89" length="15.60" shape="426.67,474.59 431.06,476.08 434.11,477.06 437.24,477.56 441.83,477.61"/>
    </edge>
    <edge id=":44_3" function="internal">
        <lane id=":44_3_0" index="0" disallow="pedestrian" speed="8.62" length="17.37" shape="426.67,474.59 431.64,476.78 434.70,479.60 435.87,483.05 435.14,487.12"/>
    </edge>
    <edge id=":44_4" function="internal">
        <lane id=":44_4_0" index="0" disallow="pedestrian" speed="6.44" length="4.94" shape="429.16,484.83 429.73,482.35 429.34,480.32 429.13,480.07"/>
    </edge>
    <edge id=":44_5" function="internal">
        <lane id=":44_5_0" index="0" disallow="pedestrian" speed="9.28" length="13.60" shape="432.15,485.98 433.93,482.38 436.14,479.79 438.77,478.20 441.83,477.61"/>
    </edge>
    <edge id=":44_6" function="internal">
        <lane id=":44_6_0" index="0" disallow="pedestrian" speed="6.44" length="4.29" shape="429.13,480.07 428.00,478.75 425.70,477.64"/>
    </edge>
    <edge id=":44_c0" function="crossing" crossingEdges="67 -67">
        <lane id=":44_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="439.79,476.07 439.96,482.47" outlineShape="441.78,475.91 441.96,482.51 440.88,482.58 439.88,483.04 438.96,483.78 438.11,484.80 438.03,484.94 437.78,475.96 438.61,476.02"/>
    </edge>
    <edge id=":44_c1" function="crossing" crossingEdges="59 -59">
        <lane id=":44_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="427.12,479.77 429.06,473.67" outlineShape="425.22,479.17 427.18,472.97 430.19,474.08 430.94,474.35 429.03,480.38 428.04,482.27 428.05,481.98 427.79,481.06 427.23,480.29 426.38,479.65"/>
    </edge>
    <edge id=":44_c2" function="crossing" crossingEdges="-45 45">
        <lane id=":44_c2_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="437.35,485.83 428.38,482.39" outlineShape="436.63,487.69 427.67,484.26 428.01,483.05 428.05,481.98 427.79,481.06 427.23,480.29 427.01,480.12 429.10,480.53 438.06,483.96 438.63,484.18 438.11,484.80 437.33,486.11"/>
    </edge>
    <edge id=":44_w0" function="walkingarea">
        <lane id=":44_w0_0" index="0" allow="pedestrian" speed="2.78" length="4.41" width="4.00" shape="436.63,487.69 438.50,488.41 442.01,484.41 441.96,482.41 440.88,482.58 439.88,483.04 438.96,483.78 438.11,484.80 437.33,486.11"/>
    </edge>
    <edge id=":44_w1" function="walkingarea">
        <lane id=":44_w1_0" index="0" allow="pedestrian" speed="2.78" length="9.30" width="4.00" shape="441.79,476.01 441.73,474.01 427.76,471.16 427.15,473.07 430.19,474.08 432.45,474.88 434.34,475.46 436.26,475.84 438.61,476.02"/>
    </edge>
    <edge id=":44_w2" function="walkingarea">
        <lane id=":44_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.31" width="4.00" shape="425.22,479.17 424.61,481.07 425.80,483.55 427.67,484.26 428.01,483.05 428.05,481.98 427.79,481.06 427.23,480.29 426.38,479.65"/>
    </edge>
    <edge id=":440_0" function="internal">
        <lane id=":440_0_0" index="0" disallow="pedestrian" speed="6.19" length="6.47" shape="297.66,119.95 294.98,118.29 292.78,118.14 291.91,118.84"/>
    </edge>
    <edge id=":440_1" function="internal">
        <lane id=":440_1_0" index="0" disallow="pedestrian" speed="13.89" length="20.94" shape="297.66,119.95 292.74,116.52 288.79,114.73 284.72,112.95 279.43,109.53"/>
        <lane id=":440_1_1" index="1" disallow="pedestrian" speed="13.89" length="20.94" shape="297.66,119.95 281.37,106.99"/>
    </edge>
    <edge id=":440_3" function="internal">
        <lane id=":440_3_0" index="0" disallow="pedestrian" speed="11.91" length="4.09" shape="297.66,119.95 294.95,116.89"/>
    </edge>
    <edge id=":440_14" function="internal">
        <lane id=":440_14_0" index="0" disallow="pedestrian" speed="6.19" length="4.24" shape="291.91,118.84 291.06,119.52 289.81,122.41"/>
    </edge>
    <edge id=":440_15" function="internal">
        <lane id=":440_15_0" index="0" disallow="pedestrian" speed="11.91" length="18.34" shape="294.95,116.89 294.17,116.00 292.24,111.25 291.86,105.69 293.05,99.34"/>
    </edge>
    <edge id=":440_4" function="internal">
        <lane id=":440_4_0" index="0" disallow="pedestrian" speed="9.81" length="10.83" shape="299.19,101.13 298.32,105.55 298.45,109.35 299.31,111.71"/>
    </edge>
    <edge id=":440_5" function="internal">
        <lane id=":440_5_0" index="0" disallow="pedestrian" speed="13.89" length="23.32" shape="299.19,101.13 296.73,107.81 294.29,112.34 291.95,116.59 289.81,122.41"/>
    </edge>
    <edge id=":440_6" function="internal">
        <lane id=":440_6_0" index="0" disallow="pedestrian" speed="8.47" length="7.59" shape="296.12,100.23 293.59,106.18 292.78,106.95"/>
    </edge>
    <edge id=":440_16" function="internal">
        <lane id=":440_16_0" index="0" disallow="pedestrian" speed="9.81" length="4.16" shape="299.31,111.71 299.60,112.51 301.75,115.03"/>
    </edge>
    <edge id=":440_17" function="internal">
        <lane id=":440_17_0" index="0" disallow="pedestrian" speed="8.47" length="12.98" shape="292.78,106.95 290.29,109.29 286.22,109.56 281.37,106.99"/>
    </edge>
    <edge id=":440_7" function="internal">
        <lane id=":440_7_0" index="0" disallow="pedestrian" speed="6.21" length="6.19" shape="285.26,101.90 287.91,103.39 290.09,103.46 290.85,102.86"/>
    </edge>
    <edge id=":440_8" function="internal">
        <lane id=":440_8_0" index="0" disallow="pedestrian" speed="13.89" length="21.02" shape="285.26,101.90 301.75,115.03"/>
        <lane id=":440_8_1" index="1" disallow="pedestrian" speed="13.89" length="21.02" shape="283.32,104.44 299.70,117.49"/>
    </edge>
    <edge id=":440_10" function="internal">
        <lane id=":440_10_0" index="0" disallow="pedestrian" speed="11.20" length="5.86" shape="283.32,104.44 287.27,108.28 287.44,108.58"/>
    </edge>
    <edge id=":440_18" function="internal">
        <lane id=":440_18_0" index="0" disallow="pedestrian" speed="6.21" length="4.26" shape="290.85,102.86 291.80,102.11 293.05,99.34"/>
    </edge>
    <edge id=":440_19" function="internal">
        <lane id=":440_19_0" index="0" disallow="pedestrian" speed="11.20" length="14.53" shape="287.44,108.58 289.67,112.55 290.52,117.26 289.81,122.41"/>
    </edge>
    <edge id=":440_11" function="internal">
        <lane id=":440_11_0" index="0" disallow="pedestrian" speed="8.95" length="8.68" shape="283.64,120.70 284.06,117.54 283.50,114.63 282.24,112.44"/>
    </edge>
    <edge id=":440_12" function="internal">
        <lane id=":440_12_0" index="0" disallow="pedestrian" speed="13.89" length="23.41" shape="283.64,120.70 286.03,113.97 288.47,109.40 290.84,105.15 293.05,99.34"/>
    </edge>
    <edge id=":440_13" function="internal">
        <lane id=":440_13_0" index="0" disallow="pedestrian" speed="7.78" length="5.78" shape="286.73,121.56 288.79,116.77 289.24,116.42"/>
    </edge>
    <edge id=":440_20" function="internal">
        <lane id=":440_20_0" index="0" disallow="pedestrian" speed="8.95" length="4.07" shape="282.24,112.44 281.95,111.96 279.43,109.53"/>
    </edge>
    <edge id=":440_21" function="internal">
        <lane id=":440_21_0" index="0" disallow="pedestrian" speed="7.78" length="11.93" shape="289.24,116.42 291.64,114.50 295.28,114.74 299.70,117.49"/>
    </edge>
    <edge id=":440_c0" function="crossing" crossingEdges="736 -736">
        <lane id=":440_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="301.24,112.53 295.10,119.90" outlineShape="302.84,113.73 296.63,121.18 295.40,120.32 294.30,119.92 293.35,119.97 292.55,120.47 293.56,118.62 299.70,111.25 300.43,110.37 300.54,110.78 301.46,112.42"/>
    </edge>
    <edge id=":440_c1" function="crossing" crossingEdges="742 -742">
        <lane id=":440_c1_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="290.95,100.81 300.17,103.49" outlineShape="291.51,98.89 300.73,101.57 300.83,101.60 300.73,101.57 300.10,104.27 299.98,105.52 299.61,105.41 290.40,102.73 288.55,101.76 289.50,101.69 290.31,101.18 290.98,100.25"/>
    </edge>
    <edge id=":440_c2" function="crossing" crossingEdges="740 -740">
        <lane id=":440_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="280.05,112.02 287.82,101.84" outlineShape="278.46,110.80 286.23,100.63 287.46,101.41 288.55,101.76 289.50,101.69 290.31,101.18 289.41,103.06 281.64,113.23 281.24,113.75 281.16,113.61 280.00,112.16"/>
    </edge>
    <edge id=":440_c3" function="crossing" crossingEdges="-441 441">
        <lane id=":440_c3_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="291.89,120.91 282.63,118.35" outlineShape="291.35,122.84 282.10,120.28 282.43,118.48 282.38,116.77 282.22,116.16 283.17,116.42 292.42,118.98 294.30,119.92 293.35,119.97 292.55,120.47 291.88,121.42"/>
    </edge>
    <edge id=":440_w0" function="walkingarea">
        <lane id=":440_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.36" width="4.00" shape="291.35,122.84 293.28,123.37 295.35,122.72 296.63,121.18 295.40,120.32 294.30,119.92 293.35,119.97 292.55,120.47 291.88,121.42"/>
    </edge>
    <edge id=":440_w1" function="walkingarea">
        <lane id=":440_w1_0" index="0" allow="pedestrian" speed="2.78" length="7.61" width="4.00" shape="302.77,113.80 304.05,112.27 302.65,102.13 300.73,101.57 300.10,104.27 299.86,106.70 300.01,108.87 300.54,110.78 301.46,112.42"/>
    </edge>
    <edge id=":440_w2" function="walkingarea">
        <lane id=":440_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.36" width="4.00" shape="291.51,98.89 289.59,98.33 287.44,99.04 286.23,100.63 287.46,101.41 288.55,101.76 289.50,101.69 290.31,101.18 290.98,100.25"/>
    </edge>
    <edge id=":440_w3" function="walkingarea">
        <lane id=":440_w3_0" index="0" allow="pedestrian" speed="2.78" length="6.12" width="4.00" shape="278.46,110.80 277.24,112.39 280.17,119.74 282.10,120.28 282.43,118.48 282.38,116.77 281.96,115.15 281.16,113.61 280.00,112.16"/>
    </edge>
    <edge id=":464_0" function="internal">
        <lane id=":464_0_0" index="0" disallow="pedestrian" speed="13.89" length="25.39" shape="486.60,193.71 485.97,201.04 483.31,205.94 479.29,209.99 474.56,214.80"/>
    </edge>
    <edge id=":464_1" function="internal">
        <lane id=":464_1_0" index="0" disallow="pedestrian" speed="8.27" length="4.88" shape="483.41,193.92 482.87,198.63 482.79,198.73"/>
    </edge>
    <edge id=":464_6" function="internal">
        <lane id=":464_6_0" index="0" disallow="pedestrian" speed="8.27" length="13.93" shape="482.79,198.73 480.52,201.52 476.35,202.57 470.37,201.78"/>
    </edge>
    <edge id=":464_2" function="internal">
        <lane id=":464_2_0" index="0" disallow="pedestrian" speed="6.83" length="12.42" shape="471.13,198.68 475.28,199.28 478.17,198.72 479.82,197.00 480.22,194.13"/>
    </edge>
    <edge id=":464_3" function="internal">
        <lane id=":464_3_0" index="0" disallow="pedestrian" speed="8.48" length="21.76" shape="471.13,198.68 476.66,201.00 479.08,204.46 478.37,209.06 474.56,214.80"/>
    </edge>
    <edge id=":464_4" function="internal">
        <lane id=":464_4_0" index="0" disallow="pedestrian" speed="6.18" length="6.68" shape="472.12,212.72 473.87,210.00 474.03,207.79 473.24,206.84"/>
    </edge>
    <edge id=":464_5" function="internal">
        <lane id=":464_5_0" index="0" disallow="pedestrian" speed="13.89" length="17.15" shape="472.12,212.72 476.21,208.01 478.85,204.31 480.14,200.17 480.17,198.14"/>
    </edge>
    <edge id=":464_7" function="internal">
        <lane id=":464_7_0" index="0" disallow="pedestrian" speed="6.18" length="4.22" shape="473.24,206.84 472.60,206.08 469.60,204.89"/>
    </edge>
    <edge id=":464_8" function="internal">
        <lane id=":464_8_0" index="0" disallow="pedestrian" speed="13.89" length="4.01" shape="480.17,198.14 480.22,194.13"/>
    </edge>
    <edge id=":464_c0" function="crossing" crossingEdges="767 -767">
        <lane id=":464_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="478.75,196.23 488.33,195.60" outlineShape="478.62,194.23 488.20,193.60 489.96,197.49 490.20,193.47 488.30,193.60 488.46,197.59 478.88,198.22 476.68,197.38 477.00,197.32 477.97,196.65 478.51,195.62"/>
    </edge>
    <edge id=":464_c1" function="crossing" crossingEdges="743 -743">
        <lane id=":464_c1_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="471.16,206.92 473.46,197.60" outlineShape="469.19,206.54 471.52,197.12 473.77,197.55 475.52,197.61 475.40,198.08 473.10,207.40 472.22,209.33 472.18,208.38 471.66,207.58 470.67,206.94"/>
    </edge>
    <edge id=":464_c2" function="crossing" crossingEdges="-465 465">
        <lane id=":464_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="477.07,214.31 472.20,210.16" outlineShape="475.78,215.83 470.90,211.68 470.83,211.62 470.90,211.68 471.80,210.43 472.22,209.33 472.18,208.38 471.66,207.58 473.50,208.64 478.37,212.79 478.50,212.90"/>
    </edge>
    <edge id=":464_w0" function="walkingarea">
        <lane id=":464_w0_0" index="0" allow="pedestrian" speed="2.78" length="16.76" width="4.00" shape="475.78,215.83 477.30,217.13 480.55,213.43 483.67,209.83 486.42,206.19 488.58,202.35 489.92,198.16 490.20,193.47 488.20,193.60 488.14,198.99 487.18,202.86 485.40,205.85 482.85,208.59 479.62,211.70"/>
    </edge>
    <edge id=":464_w1" function="walkingarea">
        <lane id=":464_w1_0" index="0" allow="pedestrian" speed="2.78" length="4.73" width="4.00" shape="478.62,194.23 476.62,194.36 472.00,195.18 471.52,197.12 473.77,197.55 475.60,197.62 477.00,197.32 477.97,196.65 478.51,195.62"/>
    </edge>
    <edge id=":464_w2" function="walkingarea">
        <lane id=":464_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.36" width="4.00" shape="469.22,206.44 468.74,208.39 469.38,210.39 470.90,211.68 471.80,210.43 472.22,209.33 472.18,208.38 471.66,207.58 470.67,206.94"/>
    </edge>
    <edge id=":470_0" function="internal">
        <lane id=":470_0_0" index="0" disallow="pedestrian" speed="7.38" length="6.17" shape="700.49,153.16 700.18,151.61 699.56,150.25 698.61,149.09 697.35,148.13"/>
        <lane id=":470_0_1" index="1" disallow="pedestrian" speed="8.31" length="7.97" shape="700.49,153.16 700.34,151.60 700.03,149.10 699.58,146.68 699.00,145.39"/>
    </edge>
    <edge id=":470_2" function="internal">
        <lane id=":470_2_0" index="0" disallow="pedestrian" speed="10.81" length="13.86" shape="702.31,139.91 703.95,141.52 705.26,144.18 706.23,147.87 706.86,152.60"/>
        <lane id=":470_2_1" index="1" disallow="pedestrian" speed="9.63" length="10.89" shape="700.65,142.65 701.68,143.79 702.53,145.88 703.19,148.91 703.68,152.88"/>
    </edge>
    <edge id=":470_c0" function="crossing" crossingEdges="-879 879">
        <lane id=":470_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="708.28,150.47 698.72,151.31" outlineShape="708.46,152.46 698.89,153.30 698.77,152.50 698.53,151.77 698.19,151.10 697.74,150.50 697.18,149.96 696.52,149.50 698.54,149.32 708.11,148.48 707.94,148.49 708.03,148.93"/>
    </edge>
    <edge id=":470_w0" function="walkingarea">
        <lane id=":470_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.90" width="4.00" shape="696.52,149.50 695.49,151.21 696.90,153.48 698.89,153.30 698.77,152.50 698.53,151.77 698.19,151.10 697.74,150.50 697.18,149.96"/>
    </edge>
    <edge id=":470_w1" function="walkingarea">
        <lane id=":470_w1_0" index="0" allow="pedestrian" speed="2.78" length="10.54" width="4.00" shape="708.46,152.46 710.45,152.28 709.97,148.43 709.27,145.09 708.34,142.26 707.17,139.94 705.78,138.13 704.17,136.83 703.13,138.54 704.48,139.65 705.65,141.25 706.63,143.32 707.42,145.89 708.03,148.93"/>
    </edge>
    <edge id=":472_w0" function="walkingarea">
        <lane id=":472_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.80" width="2.00" shape="655.22,28.85 657.21,29.06 640.49,27.32 642.48,27.53"/>
    </edge>
    <edge id=":476_0" function="internal">
        <lane id=":476_0_0" index="0" disallow="pedestrian" speed="13.89" length="15.11" shape="563.36,85.26 559.10,83.99 555.99,83.56 552.92,84.06 548.77,85.57"/>
    </edge>
    <edge id=":476_1" function="internal">
        <lane id=":476_1_0" index="0" disallow="pedestrian" speed="13.89" length="4.86" shape="563.36,85.26 559.13,83.38 558.95,83.24"/>
    </edge>
    <edge id=":476_6" function="internal">
        <lane id=":476_6_0" index="0" disallow="pedestrian" speed="13.89" length="14.97" shape="558.95,83.24 555.36,80.56 552.04,76.81 549.17,72.12"/>
    </edge>
    <edge id=":476_2" function="internal">
        <lane id=":476_2_0" index="0" disallow="pedestrian" speed="13.23" length="11.89" shape="554.87,69.20 557.76,74.50 560.30,78.43 561.06,79.32"/>
    </edge>
    <edge id=":476_3" function="internal">
        <lane id=":476_3_0" index="0" disallow="pedestrian" speed="8.59" length="13.60" shape="552.02,70.66 553.99,75.82 554.10,80.02 552.36,83.27 552.20,83.38"/>
    </edge>
    <edge id=":476_7" function="internal">
        <lane id=":476_7_0" index="0" disallow="pedestrian" speed="13.23" length="4.42" shape="561.06,79.32 562.49,81.00 564.33,82.22"/>
    </edge>
    <edge id=":476_8" function="internal">
        <lane id=":476_8_0" index="0" disallow="pedestrian" speed="8.59" length="4.07" shape="552.20,83.38 548.77,85.57"/>
    </edge>
    <edge id=":476_4" function="internal">
        <lane id=":476_4_0" index="0" disallow="pedestrian" speed="6.41" length="5.05" shape="546.38,79.63 548.62,78.33 549.83,76.65 549.87,76.27"/>
    </edge>
    <edge id=":476_5" function="internal">
        <lane id=":476_5_0" index="0" disallow="pedestrian" speed="13.89" length="17.36" shape="547.57,82.60 552.35,80.86 555.87,80.28 559.44,80.76 564.33,82.22"/>
    </edge>
    <edge id=":476_9" function="internal">
        <lane id=":476_9_0" index="0" disallow="pedestrian" speed="6.41" length="4.29" shape="549.87,76.27 550.02,74.58 549.17,72.12"/>
    </edge>
    <edge id=":476_c0" function="crossing" crossingEdges="-477 477">
        <lane id=":476_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="562.91,80.08 560.97,86.18" outlineShape="564.82,80.69 562.87,86.79 560.07,85.92 559.03,85.66 561.62,77.57 562.67,78.95 563.83,80.11"/>
    </edge>
    <edge id=":476_c1" function="crossing" crossingEdges="878 -878">
        <lane id=":476_c1_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="548.66,74.63 557.20,70.25" outlineShape="547.75,72.85 556.29,68.47 558.15,71.97 549.58,76.41 547.54,77.03 547.72,76.87 548.21,76.04 548.38,75.10 548.23,74.04"/>
    </edge>
    <edge id=":476_c2" function="crossing" crossingEdges="872 -872">
        <lane id=":476_c2_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="551.22,86.31 547.63,77.40" outlineShape="549.37,87.05 545.78,78.15 546.91,77.57 547.72,76.87 548.21,76.04 548.38,75.10 548.35,74.86 549.49,76.66 553.08,85.56 553.14,85.72 552.09,86.02"/>
    </edge>
    <edge id=":476_w0" function="walkingarea">
        <lane id=":476_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.31" width="4.00" shape="549.37,87.05 550.11,88.91 562.26,88.69 562.87,86.79 560.07,85.92 557.90,85.38 556.05,85.20 554.22,85.41 552.09,86.02"/>
    </edge>
    <edge id=":476_w1" function="walkingarea">
        <lane id=":476_w1_0" index="0" allow="pedestrian" speed="2.78" length="9.29" width="4.00" shape="564.82,80.69 565.43,78.79 558.07,67.56 556.29,68.47 558.15,71.97 559.83,74.88 561.34,77.21 562.67,78.95 563.83,80.11"/>
    </edge>
    <edge id=":476_w2" function="walkingarea">
        <lane id=":476_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.32" width="4.00" shape="547.75,72.85 545.97,73.77 545.03,76.30 545.78,78.15 546.91,77.57 547.72,76.87 548.21,76.04 548.38,75.10 548.23,74.04"/>
    </edge>
    <edge id=":49_0" function="internal">
        <lane id=":49_0_0" index="0" disallow="pedestrian" speed="5.60" length="3.59" shape="196.49,476.51 195.65,476.12 194.80,475.95 193.94,476.03 193.06,476.33"/>
        <lane id=":49_0_1" index="1" disallow="pedestrian" speed="7.43" length="6.79" shape="198.17,473.78 196.58,473.04 194.97,472.73 193.33,472.87 191.68,473.44"/>
    </edge>
    <edge id=":49_2" function="internal">
        <lane id=":49_2_0" index="0" disallow="pedestrian" speed="8.90" length="9.98" shape="190.30,470.56 192.73,469.71 195.14,469.51 197.51,469.96 199.84,471.06"/>
    </edge>
    <edge id=":49_c0" function="crossing" crossingEdges="-50 50">
        <lane id=":49_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="198.97,468.65 193.95,476.83" outlineShape="200.68,469.69 195.66,477.87 193.75,477.77 194.61,479.58 195.60,477.96 192.25,475.78 197.27,467.60 196.93,468.14 197.06,468.16 198.88,468.76"/>
    </edge>
    <edge id=":49_w0" function="walkingarea">
        <lane id=":49_w0_0" index="0" allow="pedestrian" speed="2.78" length="1.68" width="4.00" shape="193.75,477.77 194.61,479.58 195.66,477.87 195.35,477.71 195.03,477.61 194.72,477.56 194.40,477.58 194.07,477.65"/>
    </edge>
    <edge id=":49_w1" function="walkingarea">
        <lane id=":49_w1_0" index="0" allow="pedestrian" speed="2.78" length="8.03" width="4.00" shape="200.68,469.69 201.72,467.99 199.61,466.89 197.48,466.19 195.33,465.88 193.15,465.97 190.96,466.44 188.75,467.31 189.61,469.11 191.50,468.37 193.37,467.97 195.22,467.90 197.06,468.16 198.88,468.76"/>
    </edge>
    <edge id=":51_0" function="internal">
        <lane id=":51_0_0" index="0" disallow="pedestrian" speed="6.18" length="6.86" shape="236.30,636.03 233.25,634.77 231.03,635.01 230.20,636.05"/>
    </edge>
    <edge id=":51_1" function="internal">
        <lane id=":51_1_0" index="0" disallow="pedestrian" speed="12.07" length="13.97" shape="236.30,636.03 232.01,634.11 227.70,633.31 223.38,633.64 222.85,633.81"/>
        <lane id=":51_1_1" index="1" disallow="pedestrian" speed="13.03" length="17.05" shape="237.90,633.27 232.89,631.02 227.85,630.09 222.78,630.48 221.50,630.91"/>
    </edge>
    <edge id=":51_3" function="internal">
        <lane id=":51_3_0" index="0" disallow="pedestrian" speed="9.65" length="3.14" shape="237.90,633.27 235.40,631.37"/>
    </edge>
    <edge id=":51_13" function="internal">
        <lane id=":51_13_0" index="0" disallow="pedestrian" speed="6.18" length="4.21" shape="230.20,636.05 229.64,636.76 229.09,640.01"/>
    </edge>
    <edge id=":51_14" function="internal">
        <lane id=":51_14_0" index="0" disallow="pedestrian" speed="12.07" length="4.02" shape="222.85,633.81 219.04,635.09"/>
        <lane id=":51_14_1" index="1" disallow="pedestrian" speed="13.03" length="4.02" shape="221.50,630.91 217.69,632.19"/>
    </edge>
    <edge id=":51_15" function="internal">
        <lane id=":51_15_0" index="0" disallow="pedestrian" speed="9.65" length="17.83" shape="235.40,631.37 232.98,629.54 230.30,625.40 229.87,620.85 231.69,615.88"/>
    </edge>
    <edge id=":51_4" function="internal">
        <lane id=":51_4_0" index="0" disallow="pedestrian" speed="7.06" length="6.67" shape="237.25,619.04 236.46,621.40 236.84,623.64 237.98,625.18"/>
    </edge>
    <edge id=":51_5" function="internal">
        <lane id=":51_5_0" index="0" disallow="pedestrian" speed="13.89" length="22.87" shape="237.25,619.04 233.68,625.04 231.21,629.45 229.73,633.90 229.09,640.01"/>
    </edge>
    <edge id=":51_6" function="internal">
        <lane id=":51_6_0" index="0" disallow="pedestrian" speed="13.89" length="7.07" shape="234.47,617.46 230.94,623.20 230.72,623.45"/>
    </edge>
    <edge id=":51_16" function="internal">
        <lane id=":51_16_0" index="0" disallow="pedestrian" speed="7.06" length="4.08" shape="237.98,625.18 238.40,625.75 241.12,627.74"/>
    </edge>
    <edge id=":51_17" function="internal">
        <lane id=":51_17_0" index="0" disallow="pedestrian" speed="13.89" length="15.90" shape="230.72,623.45 227.81,626.70 223.81,629.27 217.69,632.19"/>
    </edge>
    <edge id=":51_7" function="internal">
        <lane id=":51_7_0" index="0" disallow="pedestrian" speed="13.89" length="20.16" shape="216.34,629.29 221.36,626.40 224.14,623.44 226.15,619.65 228.91,614.30"/>
    </edge>
    <edge id=":51_8" function="internal">
        <lane id=":51_8_0" index="0" disallow="pedestrian" speed="13.89" length="20.14" shape="216.34,629.29 222.18,627.32 227.99,626.87 233.77,627.93 235.84,628.86"/>
    </edge>
    <edge id=":51_9" function="internal">
        <lane id=":51_9_0" index="0" disallow="pedestrian" speed="8.52" length="6.72" shape="216.34,629.29 222.13,627.64 222.80,627.84"/>
    </edge>
    <edge id=":51_18" function="internal">
        <lane id=":51_18_0" index="0" disallow="pedestrian" speed="13.89" length="4.02" shape="235.84,628.86 239.51,630.50"/>
    </edge>
    <edge id=":51_19" function="internal">
        <lane id=":51_19_0" index="0" disallow="pedestrian" speed="8.52" length="15.32" shape="222.80,627.84 226.19,628.87 228.51,633.00 229.09,640.01"/>
    </edge>
    <edge id=":51_10" function="internal">
        <lane id=":51_10_0" index="0" disallow="pedestrian" speed="6.23" length="6.89" shape="225.89,639.90 225.57,636.56 224.32,634.64 223.11,634.37"/>
    </edge>
    <edge id=":51_11" function="internal">
        <lane id=":51_11_0" index="0" disallow="pedestrian" speed="13.89" length="25.10" shape="225.89,639.90 226.08,633.45 226.63,628.17 228.25,622.76 231.69,615.88"/>
    </edge>
    <edge id=":51_12" function="internal">
        <lane id=":51_12_0" index="0" disallow="pedestrian" speed="8.49" length="8.35" shape="225.89,639.90 226.96,632.94 227.69,631.86"/>
    </edge>
    <edge id=":51_20" function="internal">
        <lane id=":51_20_0" index="0" disallow="pedestrian" speed="6.23" length="4.24" shape="223.11,634.37 222.14,634.15 219.04,635.09"/>
    </edge>
    <edge id=":51_21" function="internal">
        <lane id=":51_21_0" index="0" disallow="pedestrian" speed="8.49" length="13.82" shape="227.69,631.86 229.59,629.06 233.77,628.24 239.51,630.50"/>
    </edge>
    <edge id=":51_c0" function="crossing" crossingEdges="73 -73">
        <lane id=":51_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="240.20,625.35 233.76,636.41" outlineShape="241.93,626.35 235.49,637.42 234.07,636.74 232.90,636.52 231.98,636.73 231.30,637.40 232.03,635.40 238.47,624.34 238.84,623.71 239.23,624.27 240.38,625.32"/>
    </edge>
    <edge id=":51_c1" function="crossing" crossingEdges="-52 52">
        <lane id=":51_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="226.53,615.25 237.65,621.57" outlineShape="227.52,613.51 238.64,619.84 238.19,620.98 238.13,622.10 238.48,623.19 238.97,623.90 236.67,623.31 225.54,616.99 225.65,617.05"/>
    </edge>
    <edge id=":51_c2" function="crossing" crossingEdges="85 -85">
        <lane id=":51_c2_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="221.53,635.70 217.48,627.00" outlineShape="219.71,636.55 215.66,627.84 219.15,625.98 219.29,626.15 223.34,634.86 223.82,636.97 223.24,636.26 222.34,635.93 221.17,636.02"/>
    </edge>
    <edge id=":51_c3" function="crossing" crossingEdges="181 -181">
        <lane id=":51_c3_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="230.76,638.07 224.36,637.85" outlineShape="230.79,640.07 224.19,639.85 224.22,638.22 223.87,637.03 223.24,636.26 222.37,635.94 224.43,635.85 230.83,636.07 232.90,636.52 231.98,636.73 231.30,637.40 230.87,638.51"/>
    </edge>
    <edge id=":51_w0" function="walkingarea">
        <lane id=":51_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.36" width="4.00" shape="230.69,640.07 232.69,640.14 234.48,639.14 235.49,637.42 234.07,636.74 232.90,636.52 231.98,636.73 231.30,637.40 230.87,638.51"/>
    </edge>
    <edge id=":51_w1" function="walkingarea">
        <lane id=":51_w1_0" index="0" allow="pedestrian" speed="2.78" length="4.37" width="4.00" shape="241.93,626.35 242.93,624.62 240.38,620.82 238.64,619.84 238.19,620.98 238.13,622.10 238.48,623.19 239.23,624.27 240.38,625.32"/>
    </edge>
    <edge id=":51_w2" function="walkingarea">
        <lane id=":51_w2_0" index="0" allow="pedestrian" speed="2.78" length="11.71" width="4.00" shape="227.52,613.51 225.78,612.52 214.82,626.03 215.66,627.84 219.15,625.98 221.46,624.18 223.03,622.24 224.27,619.95 225.63,617.11"/>
    </edge>
    <edge id=":51_w3" function="walkingarea">
        <lane id=":51_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.45" width="4.00" shape="219.71,636.55 220.56,638.36 222.29,639.78 224.29,639.85 224.22,638.22 223.87,637.03 223.24,636.26 222.34,635.93 221.17,636.02"/>
    </edge>
    <edge id=":57_0" function="internal">
        <lane id=":57_0_0" index="0" disallow="pedestrian" speed="6.67" length="5.43" shape="320.85,444.35 318.39,443.98 316.36,444.58 315.77,445.16"/>
    </edge>
    <edge id=":57_1" function="internal">
        <lane id=":57_1_0" index="0" disallow="pedestrian" speed="13.89" length="21.63" shape="320.85,444.35 314.94,442.51 310.49,441.25 306.00,440.17 299.95,438.86"/>
    </edge>
    <edge id=":57_2" function="internal">
        <lane id=":57_2_0" index="0" disallow="pedestrian" speed="10.38" length="6.01" shape="320.85,444.35 316.04,442.00 315.59,441.53"/>
    </edge>
    <edge id=":57_14" function="internal">
        <lane id=":57_14_0" index="0" disallow="pedestrian" speed="6.67" length="4.19" shape="315.77,445.16 314.77,446.15 313.63,448.69"/>
    </edge>
    <edge id=":57_15" function="internal">
        <lane id=":57_15_0" index="0" disallow="pedestrian" speed="10.38" length="14.74" shape="315.59,441.53 312.78,438.53 311.08,433.93 310.95,428.21"/>
    </edge>
    <edge id=":57_3" function="internal">
        <lane id=":57_3_0" index="0" disallow="pedestrian" speed="9.26" length="12.28" shape="314.13,428.53 314.23,433.08 315.54,436.72 318.07,439.46 318.19,439.52"/>
    </edge>
    <edge id=":57_4" function="internal">
        <lane id=":57_4_0" index="0" disallow="pedestrian" speed="13.89" length="19.96" shape="314.13,428.53 314.04,434.52 314.61,438.73 314.81,442.87 313.63,448.69"/>
        <lane id=":57_4_1" index="1" disallow="pedestrian" speed="13.89" length="19.96" shape="314.13,428.53 313.56,434.32 313.05,438.28 312.20,442.17 310.57,447.75"/>
    </edge>
    <edge id=":57_6" function="internal">
        <lane id=":57_6_0" index="0" disallow="pedestrian" speed="9.18" length="4.84" shape="314.13,428.53 312.95,433.23"/>
    </edge>
    <edge id=":57_16" function="internal">
        <lane id=":57_16_0" index="0" disallow="pedestrian" speed="9.26" length="4.04" shape="318.19,439.52 321.82,441.30"/>
    </edge>
    <edge id=":57_17" function="internal">
        <lane id=":57_17_0" index="0" disallow="pedestrian" speed="9.18" length="15.70" shape="312.95,433.23 312.74,434.08 309.91,437.65 305.65,439.24 299.95,438.86"/>
    </edge>
    <edge id=":57_7" function="internal">
        <lane id=":57_7_0" index="0" disallow="pedestrian" speed="6.40" length="5.11" shape="301.28,432.60 303.89,432.78 305.84,432.05 306.09,431.73"/>
    </edge>
    <edge id=":57_8" function="internal">
        <lane id=":57_8_0" index="0" disallow="pedestrian" speed="13.89" length="22.39" shape="301.28,432.60 307.75,434.52 312.07,436.69 316.13,438.99 321.82,441.30"/>
    </edge>
    <edge id=":57_9" function="internal">
        <lane id=":57_9_0" index="0" disallow="pedestrian" speed="8.68" length="5.88" shape="300.61,435.73 306.04,437.51 306.18,437.61"/>
    </edge>
    <edge id=":57_18" function="internal">
        <lane id=":57_18_0" index="0" disallow="pedestrian" speed="6.40" length="4.29" shape="306.09,431.73 307.13,430.41 307.77,427.88"/>
    </edge>
    <edge id=":57_19" function="internal">
        <lane id=":57_19_0" index="0" disallow="pedestrian" speed="8.68" length="12.15" shape="306.18,437.61 309.51,440.10 311.02,443.51 310.57,447.75"/>
    </edge>
    <edge id=":57_10" function="internal">
        <lane id=":57_10_0" index="0" disallow="pedestrian" speed="6.52" length="5.47" shape="304.45,445.87 304.82,443.30 304.20,441.28 303.63,440.76"/>
    </edge>
    <edge id=":57_11" function="internal">
        <lane id=":57_11_0" index="0" disallow="pedestrian" speed="13.89" length="18.66" shape="304.45,445.87 305.97,440.65 306.77,437.01 307.23,433.30 307.77,427.88"/>
        <lane id=":57_11_1" index="1" disallow="pedestrian" speed="13.89" length="18.66" shape="307.51,446.81 309.08,441.41 309.91,437.64 310.40,433.81 310.95,428.21"/>
    </edge>
    <edge id=":57_13" function="internal">
        <lane id=":57_13_0" index="0" disallow="pedestrian" speed="8.79" length="3.75" shape="307.51,446.81 309.23,443.48"/>
    </edge>
    <edge id=":57_20" function="internal">
        <lane id=":57_20_0" index="0" disallow="pedestrian" speed="6.52" length="4.22" shape="303.63,440.76 302.57,439.80 299.95,438.86"/>
    </edge>
    <edge id=":57_21" function="internal">
        <lane id=":57_21_0" index="0" disallow="pedestrian" speed="8.79" length="13.71" shape="309.23,443.48 309.46,443.03 312.50,440.85 316.62,440.27 321.82,441.30"/>
    </edge>
    <edge id=":57_c0" function="crossing" crossingEdges="-59 59">
        <lane id=":57_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="320.40,439.17 318.46,445.27" outlineShape="322.31,439.77 320.37,445.87 319.16,445.63 318.09,445.70 317.15,446.09 316.35,446.79 316.56,444.66 318.49,438.56 318.73,437.83 320.05,438.81"/>
    </edge>
    <edge id=":57_c1" function="crossing" crossingEdges="220 -220">
        <lane id=":57_c1_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="305.97,429.70 315.52,430.69" outlineShape="306.18,427.71 315.73,428.70 315.66,431.42 315.88,432.73 315.32,432.68 305.77,431.69 303.73,431.09 303.95,431.06 304.82,430.65 305.48,429.95 305.93,428.97"/>
    </edge>
    <edge id=":57_c2" function="crossing" crossingEdges="-610 610">
        <lane id=":57_c2_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="301.57,440.85 303.57,431.46" outlineShape="299.61,440.43 301.63,430.94 302.88,431.19 303.95,431.06 304.82,430.65 305.48,429.95 305.57,429.75 305.52,431.87 303.53,441.26 303.11,443.21 303.10,443.07 302.71,442.15 302.00,441.41 300.97,440.84"/>
    </edge>
    <edge id=":57_c3" function="crossing" crossingEdges="-58 58">
        <lane id=":57_c3_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="315.74,447.25 303.51,443.48" outlineShape="315.16,449.16 302.92,445.40 302.83,445.37 302.92,445.40 303.17,444.15 303.10,443.07 302.71,442.15 302.00,441.41 304.10,441.57 316.33,445.33 317.84,445.80 317.15,446.09 316.35,446.79 315.68,447.82"/>
    </edge>
    <edge id=":57_w0" function="walkingarea">
        <lane id=":57_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.62" width="4.00" shape="315.16,449.16 317.07,449.74 319.76,447.78 320.37,445.87 319.16,445.63 318.09,445.70 317.15,446.09 316.35,446.79 315.68,447.82"/>
    </edge>
    <edge id=":57_w1" function="walkingarea">
        <lane id=":57_w1_0" index="0" allow="pedestrian" speed="2.78" length="7.94" width="4.00" shape="322.31,439.77 322.91,437.87 317.71,428.90 315.73,428.70 315.66,431.42 316.06,433.79 316.92,435.82 318.25,437.49 320.05,438.81"/>
    </edge>
    <edge id=":57_w2" function="walkingarea">
        <lane id=":57_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.32" width="4.00" shape="306.18,427.71 304.19,427.51 302.03,429.08 301.61,431.04 302.88,431.19 303.95,431.06 304.82,430.65 305.48,429.95 305.93,428.97"/>
    </edge>
    <edge id=":57_w3" function="walkingarea">
        <lane id=":57_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.52" width="4.00" shape="299.61,440.43 299.20,442.39 301.01,444.81 302.92,445.40 303.17,444.15 303.10,443.07 302.71,442.15 302.00,441.41 300.97,440.84"/>
    </edge>
    <edge id=":583_0" function="internal">
        <lane id=":583_0_0" index="0" disallow="pedestrian" speed="6.40" length="5.09" shape="385.37,755.21 382.89,754.41 380.82,754.64 380.50,754.88"/>
    </edge>
    <edge id=":583_1" function="internal">
        <lane id=":583_1_0" index="0" disallow="pedestrian" speed="13.89" length="18.97" shape="385.37,755.21 379.91,753.15 375.83,752.16 372.22,750.59 368.15,746.75"/>
        <lane id=":583_1_1" index="1" disallow="pedestrian" speed="13.89" length="18.97" shape="385.37,755.21 380.45,752.87 377.11,751.08 374.22,748.72 370.61,744.70"/>
    </edge>
    <edge id=":583_8" function="internal">
        <lane id=":583_8_0" index="0" disallow="pedestrian" speed="6.40" length="4.29" shape="380.50,754.88 379.16,755.90 377.92,758.19"/>
    </edge>
    <edge id=":583_3" function="internal">
        <lane id=":583_3_0" index="0" disallow="pedestrian" speed="13.89" length="16.51" shape="375.54,740.61 378.46,744.58 380.37,747.48 382.67,749.88 386.78,752.34"/>
    </edge>
    <edge id=":583_4" function="internal">
        <lane id=":583_4_0" index="0" disallow="pedestrian" speed="10.55" length="3.83" shape="373.08,742.66 375.05,745.80 375.08,745.91"/>
    </edge>
    <edge id=":583_9" function="internal">
        <lane id=":583_9_0" index="0" disallow="pedestrian" speed="10.55" length="11.44" shape="375.08,745.91 376.02,749.25 375.97,753.01 374.92,757.08"/>
    </edge>
    <edge id=":583_5" function="internal">
        <lane id=":583_5_0" index="0" disallow="pedestrian" speed="8.02" length="4.23" shape="368.92,754.86 369.56,752.49 369.63,750.72"/>
        <lane id=":583_5_1" index="1" disallow="pedestrian" speed="9.37" length="7.76" shape="371.92,755.97 372.77,752.75 372.83,749.80 372.45,748.38"/>
    </edge>
    <edge id=":583_7" function="internal">
        <lane id=":583_7_0" index="0" disallow="pedestrian" speed="8.58" length="13.74" shape="371.92,755.97 374.13,752.28 377.34,750.44 381.56,750.46 382.99,750.98"/>
    </edge>
    <edge id=":583_10" function="internal">
        <lane id=":583_10_0" index="0" disallow="pedestrian" speed="8.02" length="4.32" shape="369.63,750.72 369.65,750.34 369.18,748.43 368.15,746.75"/>
        <lane id=":583_10_1" index="1" disallow="pedestrian" speed="9.37" length="4.15" shape="372.45,748.38 372.11,747.12 370.61,744.70"/>
    </edge>
    <edge id=":583_11" function="internal">
        <lane id=":583_11_0" index="0" disallow="pedestrian" speed="8.58" length="4.02" shape="382.99,750.98 386.78,752.34"/>
    </edge>
    <edge id=":583_c0" function="crossing" crossingEdges="-584 584">
        <lane id=":583_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="385.68,750.02 382.87,755.77" outlineShape="387.48,750.90 384.66,756.65 383.47,756.19 382.40,756.06 381.46,756.25 380.65,756.76 380.50,756.94 381.07,754.89 383.89,749.14 384.04,748.84 384.60,749.29"/>
    </edge>
    <edge id=":583_c1" function="crossing" crossingEdges="891 -891">
        <lane id=":583_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="368.20,749.31 378.05,741.13" outlineShape="366.92,747.77 376.77,739.59 376.85,739.53 378.80,742.27 379.15,742.81 367.98,752.09 368.04,751.75 368.05,750.62 367.87,749.57 367.49,748.62"/>
    </edge>
    <edge id=":583_c2" function="crossing" crossingEdges="895 -895">
        <lane id=":583_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="380.11,756.87 368.11,752.43" outlineShape="379.42,758.75 367.41,754.31 367.82,752.98 368.04,751.75 368.05,750.62 367.99,750.25 368.80,750.56 380.81,755.00 382.63,756.09 382.40,756.06 381.46,756.25 380.65,756.76 379.97,757.59"/>
    </edge>
    <edge id=":583_w0" function="walkingarea">
        <lane id=":583_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.32" width="4.00" shape="379.42,758.75 381.30,759.44 383.79,758.45 384.66,756.65 383.47,756.19 382.40,756.06 381.46,756.25 380.65,756.76 379.97,757.59"/>
    </edge>
    <edge id=":583_w1" function="walkingarea">
        <lane id=":583_w1_0" index="0" allow="pedestrian" speed="2.78" length="9.73" width="4.00" shape="387.48,750.90 388.36,749.11 378.31,738.31 376.77,739.59 378.80,742.27 380.20,744.43 381.37,746.21 382.70,747.78 384.60,749.29"/>
    </edge>
    <edge id=":583_w2" function="walkingarea">
        <lane id=":583_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.77" width="4.00" shape="366.92,747.77 365.38,749.05 365.54,753.61 367.41,754.31 367.82,752.98 368.04,751.75 368.05,750.62 367.87,749.57 367.49,748.62"/>
    </edge>
    <edge id=":585_0" function="internal">
        <lane id=":585_0_0" index="0" disallow="pedestrian" speed="10.85" length="12.38" shape="564.52,788.85 562.44,787.43 559.79,786.53 556.56,786.16 552.75,786.31"/>
    </edge>
    <edge id=":585_1" function="internal">
        <lane id=":585_1_0" index="0" disallow="pedestrian" speed="10.24" length="11.98" shape="564.52,788.85 562.52,786.51 561.18,783.92 560.52,781.09 560.54,778.01"/>
    </edge>
    <edge id=":585_2" function="internal">
        <lane id=":585_2_0" index="0" disallow="pedestrian" speed="7.45" length="1.80" shape="566.90,778.69 566.89,780.26 566.95,780.49"/>
        <lane id=":585_2_1" index="1" disallow="pedestrian" speed="8.95" length="4.93" shape="563.72,778.35 563.71,780.68 564.21,782.81 564.39,783.18"/>
    </edge>
    <edge id=":585_4" function="internal">
        <lane id=":585_4_0" index="0" disallow="pedestrian" speed="8.84" length="14.74" shape="563.72,778.35 562.75,781.44 560.60,783.80 557.27,785.42 552.75,786.31"/>
    </edge>
    <edge id=":585_7" function="internal">
        <lane id=":585_7_0" index="0" disallow="pedestrian" speed="7.45" length="4.30" shape="566.95,780.49 567.23,781.70 567.91,783.02 568.92,784.21"/>
        <lane id=":585_7_1" index="1" disallow="pedestrian" speed="8.95" length="4.11" shape="564.39,783.18 565.21,784.77 566.72,786.53"/>
    </edge>
    <edge id=":585_5" function="internal">
        <lane id=":585_5_0" index="0" disallow="pedestrian" speed="6.69" length="8.05" shape="552.42,783.13 554.38,782.62 555.85,781.54 556.84,779.89 557.35,777.67"/>
    </edge>
    <edge id=":585_6" function="internal">
        <lane id=":585_6_0" index="0" disallow="pedestrian" speed="11.95" length="15.14" shape="552.42,783.13 556.94,782.97 560.83,783.48 564.09,784.67 566.72,786.53"/>
    </edge>
    <edge id=":585_c0" function="crossing" crossingEdges="1457 -1457">
        <lane id=":585_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="568.58,781.68 561.96,788.64" outlineShape="570.03,783.05 563.41,790.01 562.28,789.16 560.90,788.50 559.66,788.15 560.51,787.26 567.13,780.30 568.50,778.87 568.46,779.67 568.54,780.43 568.74,781.15 569.05,781.83 569.48,782.46"/>
    </edge>
    <edge id=":585_c1" function="crossing" crossingEdges="1453 -1453">
        <lane id=":585_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="555.55,779.48 568.27,780.85" outlineShape="555.66,777.48 568.59,778.88 568.46,779.67 568.54,780.43 568.74,781.15 569.05,781.83 569.48,782.46 570.03,783.05 568.06,782.84 555.33,781.47 553.38,781.26 554.03,780.95 554.69,780.37 555.20,779.60 555.55,778.64"/>
    </edge>
    <edge id=":585_c2" function="crossing" crossingEdges="-586 586">
        <lane id=":585_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="554.91,787.70 554.25,781.33" outlineShape="552.92,787.91 552.26,781.54 553.22,781.34 554.03,780.95 554.69,780.37 555.20,779.60 555.45,778.92 556.24,781.13 556.90,787.49 556.93,787.79 555.28,787.75"/>
    </edge>
    <edge id=":585_w0" function="walkingarea">
        <lane id=":585_w0_0" index="0" allow="pedestrian" speed="2.78" length="6.47" width="4.00" shape="552.92,787.91 553.12,789.90 562.04,791.46 563.41,790.01 562.28,789.16 560.90,788.50 559.27,788.05 557.40,787.80 555.28,787.75"/>
    </edge>
    <edge id=":585_w1" function="walkingarea">
        <lane id=":585_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.44" width="4.00" shape="570.03,783.05 571.40,781.60 570.48,779.08 568.49,778.87 568.46,779.67 568.54,780.43 568.74,781.15 569.05,781.83 569.48,782.46"/>
    </edge>
    <edge id=":585_w2" function="walkingarea">
        <lane id=":585_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.06" width="4.00" shape="555.76,777.49 553.77,777.28 552.05,779.55 552.26,781.54 553.22,781.34 554.03,780.95 554.69,780.37 555.20,779.60 555.55,778.64"/>
    </edge>
    <edge id=":598_w0" function="walkingarea">
        <lane id=":598_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.80" width="2.00" shape="25.51,359.27 24.07,357.89 36.15,369.55 34.71,368.17"/>
    </edge>
    <edge id=":6_0" function="internal">
        <lane id=":6_0_0" index="0" disallow="pedestrian" speed="13.89" length="18.44" shape="476.68,794.18 471.26,794.66 467.46,794.53 463.83,793.49 458.90,791.23"/>
    </edge>
    <edge id=":6_1" function="internal">
        <lane id=":6_1_0" index="0" disallow="pedestrian" speed="7.80" length="4.86" shape="476.68,794.18 471.82,793.99"/>
    </edge>
    <edge id=":6_6" function="internal">
        <lane id=":6_6_0" index="0" disallow="pedestrian" speed="7.80" length="11.96" shape="471.82,793.99 468.72,792.25 467.39,788.96 467.83,784.12"/>
    </edge>
    <edge id=":6_2" function="internal">
        <lane id=":6_2_0" index="0" disallow="pedestrian" speed="6.23" length="10.28" shape="470.94,784.85 470.67,787.81 471.49,789.82 473.38,790.88 476.35,790.99"/>
    </edge>
    <edge id=":6_3" function="internal">
        <lane id=":6_3_0" index="0" disallow="pedestrian" speed="7.97" length="16.49" shape="470.94,784.85 469.22,789.38 466.64,791.95 463.20,792.57 458.90,791.23"/>
    </edge>
    <edge id=":6_4" function="internal">
        <lane id=":6_4_0" index="0" disallow="pedestrian" speed="6.46" length="6.26" shape="460.31,788.35 462.97,789.16 465.11,788.73 466.01,787.80"/>
    </edge>
    <edge id=":6_5" function="internal">
        <lane id=":6_5_0" index="0" disallow="pedestrian" speed="13.89" length="16.64" shape="460.31,788.35 464.76,790.39 468.03,791.33 471.46,791.44 476.35,790.99"/>
    </edge>
    <edge id=":6_7" function="internal">
        <lane id=":6_7_0" index="0" disallow="pedestrian" speed="6.46" length="4.17" shape="466.01,787.80 466.73,787.05 467.83,784.12"/>
    </edge>
    <edge id=":6_c0" function="crossing" crossingEdges="586 -586">
        <lane id=":6_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="474.19,789.61 474.85,795.97" outlineShape="476.18,789.40 476.84,795.77 473.07,798.14 477.05,797.76 476.84,795.77 472.86,796.18 472.21,789.81 472.42,787.76 472.87,788.60 473.65,789.16 474.75,789.42"/>
    </edge>
    <edge id=":6_c1" function="crossing" crossingEdges="-7 7">
        <lane id=":6_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="465.81,785.70 472.04,787.16" outlineShape="466.27,783.75 472.50,785.21 472.60,785.24 472.30,786.63 472.42,787.76 472.87,788.60 473.65,789.16 471.59,789.11 465.35,787.65 463.84,787.29 464.35,787.12 465.15,786.39 465.79,785.27"/>
    </edge>
    <edge id=":6_c2" function="crossing" crossingEdges="584 -584">
        <lane id=":6_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="459.99,793.54 462.81,787.80" outlineShape="458.20,792.66 461.01,786.92 462.28,787.38 463.39,787.45 464.35,787.12 465.09,786.45 464.60,788.68 461.79,794.42"/>
    </edge>
    <edge id=":6_w0" function="walkingarea">
        <lane id=":6_w0_0" index="0" allow="pedestrian" speed="2.78" length="12.25" width="4.00" shape="458.20,792.66 457.32,794.46 461.20,796.30 464.21,797.50 466.82,798.14 469.51,798.34 472.76,798.17 477.05,797.76 476.84,795.77 472.79,796.16 469.72,796.32 467.18,796.14 464.71,795.53 461.87,794.40"/>
    </edge>
    <edge id=":6_w1" function="walkingarea">
        <lane id=":6_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.36" width="4.00" shape="476.18,789.40 475.98,787.41 474.45,785.67 472.50,785.21 472.30,786.63 472.42,787.76 472.87,788.60 473.65,789.16 474.75,789.42"/>
    </edge>
    <edge id=":6_w2" function="walkingarea">
        <lane id=":6_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.67" width="4.00" shape="466.27,783.75 464.32,783.30 461.89,785.12 461.01,786.92 462.28,787.38 463.39,787.45 464.35,787.12 465.15,786.39 465.79,785.27"/>
    </edge>
    <edge id=":608_w0" function="walkingarea">
        <lane id=":608_w0_0" index="0" allow="pedestrian" speed="2.78" length="11.60" width="2.00" shape="7.52,221.45 8.18,219.57 3.66,232.39 4.33,230.51"/>
    </edge>
    <edge id=":627_0" function="internal">
        <lane id=":627_0_0" index="0" disallow="pedestrian" speed="13.68" length="10.56" shape="135.00,472.28 132.80,473.99 131.67,475.57 130.90,477.47 129.78,480.14"/>
        <lane id=":627_0_1" index="1" disallow="pedestrian" speed="13.89" length="10.56" shape="133.27,469.59 130.63,471.59 129.23,473.42 128.25,475.63 126.89,478.76"/>
    </edge>
    <edge id=":627_2" function="internal">
        <lane id=":627_2_0" index="0" disallow="pedestrian" speed="9.03" length="2.46" shape="133.27,469.59 130.95,470.42"/>
    </edge>
    <edge id=":627_8" function="internal">
        <lane id=":627_8_0" index="0" disallow="pedestrian" speed="9.03" length="10.59" shape="130.95,470.42 128.18,470.21 124.94,468.97 121.25,466.68"/>
    </edge>
    <edge id=":627_3" function="internal">
        <lane id=":627_3_0" index="0" disallow="pedestrian" speed="6.84" length="2.77" shape="123.11,464.08 124.75,464.96 125.64,465.13"/>
    </edge>
    <edge id=":627_4" function="internal">
        <lane id=":627_4_0" index="0" disallow="pedestrian" speed="9.24" length="12.66" shape="123.11,464.08 126.36,467.15 128.08,470.62 128.26,474.49 128.12,474.91"/>
    </edge>
    <edge id=":627_9" function="internal">
        <lane id=":627_9_0" index="0" disallow="pedestrian" speed="6.84" length="4.38" shape="125.64,465.13 126.42,465.28 128.10,465.03 129.81,464.21"/>
    </edge>
    <edge id=":627_10" function="internal">
        <lane id=":627_10_0" index="0" disallow="pedestrian" speed="9.24" length="4.04" shape="128.12,474.91 126.89,478.76"/>
    </edge>
    <edge id=":627_5" function="internal">
        <lane id=":627_5_0" index="0" disallow="pedestrian" speed="6.43" length="3.15" shape="121.12,476.00 121.74,474.05 121.69,472.95"/>
    </edge>
    <edge id=":627_6" function="internal">
        <lane id=":627_6_0" index="0" disallow="pedestrian" speed="13.89" length="14.10" shape="121.12,476.00 122.94,471.93 124.34,469.11 126.30,466.80 129.81,464.21"/>
        <lane id=":627_6_1" index="1" disallow="pedestrian" speed="13.89" length="14.10" shape="124.01,477.38 125.59,473.78 126.78,471.27 128.47,469.19 131.54,466.90"/>
    </edge>
    <edge id=":627_11" function="internal">
        <lane id=":627_11_0" index="0" disallow="pedestrian" speed="6.43" length="4.48" shape="121.69,472.95 121.66,472.28 120.88,470.69 119.39,469.29"/>
    </edge>
    <edge id=":627_c0" function="crossing" crossingEdges="-628 628">
        <lane id=":627_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="127.26,463.95 134.19,474.71" outlineShape="128.94,462.87 135.87,473.63 134.40,474.70 133.47,475.67 132.97,476.51 124.18,462.86 124.84,463.25 125.64,463.55 126.46,463.65 127.28,463.58 128.11,463.31"/>
    </edge>
    <edge id=":627_c1" function="crossing" crossingEdges="1117 -1117">
        <lane id=":627_c1_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="120.09,471.75 125.66,463.94" outlineShape="118.46,470.59 124.04,462.78 124.84,463.25 125.64,463.55 126.46,463.65 127.28,463.58 128.11,463.31 128.31,463.20 127.29,465.10 121.72,472.91 120.02,474.38 120.15,473.51 120.06,472.69 119.75,471.94 119.21,471.24"/>
    </edge>
    <edge id=":627_c2" function="crossing" crossingEdges="1115 -1115">
        <lane id=":627_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="132.09,479.02 120.54,473.50" outlineShape="131.22,480.83 119.68,475.31 120.02,474.38 120.15,473.51 120.06,472.69 119.75,471.94 119.21,471.24 121.40,471.70 132.95,477.22 132.71,477.10 132.45,477.76 131.96,479.11"/>
    </edge>
    <edge id=":627_w0" function="walkingarea">
        <lane id=":627_w0_0" index="0" allow="pedestrian" speed="2.78" length="5.07" width="4.00" shape="131.22,480.83 133.03,481.69 136.95,475.31 135.87,473.63 134.40,474.70 133.47,475.67 132.89,476.65 132.45,477.76 131.96,479.11"/>
    </edge>
    <edge id=":627_w1" function="walkingarea">
        <lane id=":627_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.75" width="4.00" shape="128.94,462.87 127.86,461.19 125.20,461.15 124.04,462.78 124.84,463.25 125.64,463.55 126.46,463.65 127.28,463.58 128.11,463.31"/>
    </edge>
    <edge id=":627_w2" function="walkingarea">
        <lane id=":627_w2_0" index="0" allow="pedestrian" speed="2.78" length="2.77" width="4.00" shape="118.46,470.59 117.30,472.22 117.87,474.44 119.68,475.31 120.02,474.38 120.15,473.51 120.06,472.69 119.75,471.94 119.21,471.24"/>
    </edge>
    <edge id=":66_0" function="internal">
        <lane id=":66_0_0" index="0" disallow="pedestrian" speed="9.84" length="17.87" shape="547.27,486.24 545.50,482.67 542.49,480.17 538.25,478.73 532.77,478.36"/>
    </edge>
    <edge id=":66_1" function="internal">
        <lane id=":66_1_0" index="0" disallow="pedestrian" speed="9.23" length="18.46" shape="547.27,486.24 546.60,481.26 547.65,477.18 550.42,474.02 554.91,471.76"/>
    </edge>
    <edge id=":66_2" function="internal">
        <lane id=":66_2_0" index="0" disallow="pedestrian" speed="6.46" length="4.26" shape="556.96,477.82 554.89,478.86 553.61,480.33"/>
        <lane id=":66_2_1" index="1" disallow="pedestrian" speed="7.97" length="9.40" shape="555.94,474.79 552.66,476.44 550.63,478.76 549.97,481.33"/>
    </edge>
    <edge id=":66_4" function="internal">
        <lane id=":66_4_0" index="0" disallow="pedestrian" speed="13.89" length="23.59" shape="555.94,474.79 549.04,476.89 543.94,477.88 539.04,478.22 532.77,478.36"/>
    </edge>
    <edge id=":66_8" function="internal">
        <lane id=":66_8_0" index="0" disallow="pedestrian" speed="6.46" length="4.26" shape="553.61,480.33 553.12,482.21 553.43,484.51"/>
        <lane id=":66_8_1" index="1" disallow="pedestrian" speed="7.97" length="4.09" shape="549.97,481.33 549.86,481.73 550.35,485.37"/>
    </edge>
    <edge id=":66_5" function="internal">
        <lane id=":66_5_0" index="0" disallow="pedestrian" speed="13.89" length="22.48" shape="532.68,475.16 538.74,474.54 543.10,473.17 547.55,471.19 553.89,468.73"/>
        <lane id=":66_5_1" index="1" disallow="pedestrian" speed="13.89" length="22.48" shape="532.68,475.16 538.88,475.02 543.55,474.71 548.35,473.77 554.91,471.76"/>
    </edge>
    <edge id=":66_7" function="internal">
        <lane id=":66_7_0" index="0" disallow="pedestrian" speed="10.91" length="6.63" shape="532.68,475.16 539.30,475.65"/>
    </edge>
    <edge id=":66_9" function="internal">
        <lane id=":66_9_0" index="0" disallow="pedestrian" speed="10.91" length="15.50" shape="539.30,475.65 544.44,477.52 548.13,480.76 550.35,485.37"/>
    </edge>
    <edge id=":66_c0" function="crossing" crossingEdges="183 -183">
        <lane id=":66_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="554.43,482.15 545.19,484.74" outlineShape="554.97,484.08 545.73,486.67 544.82,484.54 543.65,483.10 544.65,482.82 553.89,480.23 556.09,480.05 555.64,480.39 555.10,481.11 554.80,481.97 554.76,482.96"/>
    </edge>
    <edge id=":66_c1" function="crossing" crossingEdges="189 -189">
        <lane id=":66_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="551.48,467.85 555.58,479.98" outlineShape="553.38,467.21 557.47,479.34 556.43,479.80 555.64,480.39 555.10,481.11 554.80,481.97 554.78,482.53 553.68,480.62 549.59,468.49 549.63,468.63"/>
    </edge>
    <edge id=":66_c2" function="crossing" crossingEdges="-67 67">
        <lane id=":66_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="534.81,479.91 534.64,473.51" outlineShape="532.81,479.96 532.64,473.56 536.63,473.28 536.82,480.17 536.21,480.07"/>
    </edge>
    <edge id=":66_w0" function="walkingarea">
        <lane id=":66_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.06" width="4.00" shape="532.81,479.96 532.87,481.96 543.80,487.21 545.73,486.67 544.82,484.54 543.42,482.81 541.52,481.49 539.11,480.58 536.21,480.07"/>
    </edge>
    <edge id=":66_w1" function="walkingarea">
        <lane id=":66_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.10" width="4.00" shape="554.97,484.08 556.90,483.54 558.11,481.23 557.47,479.34 556.43,479.80 555.64,480.39 555.10,481.11 554.80,481.97 554.76,482.96"/>
    </edge>
    <edge id=":66_w2" function="walkingarea">
        <lane id=":66_w2_0" index="0" allow="pedestrian" speed="2.78" length="13.81" width="4.00" shape="553.38,467.21 552.74,465.32 532.59,471.56 532.64,473.56 537.23,473.23 540.55,472.56 543.22,471.58 545.84,470.34 549.03,468.87"/>
    </edge>
    <edge id=":72_0" function="internal">
        <lane id=":72_0_0" index="0" disallow="pedestrian" speed="9.10" length="1.83" shape="313.99,681.50 313.75,681.22 313.56,681.03 313.35,680.88 313.03,680.69"/>
        <lane id=":72_0_1" index="1" disallow="pedestrian" speed="12.34" length="1.83" shape="316.45,679.46 315.99,678.92 315.64,678.57 315.25,678.29 314.64,677.92"/>
    </edge>
    <edge id=":72_2" function="internal">
        <lane id=":72_2_0" index="0" disallow="pedestrian" speed="13.89" length="4.09" shape="317.86,672.39 319.04,673.10 319.81,673.65 320.48,674.32 321.37,675.37"/>
        <lane id=":72_2_1" index="1" disallow="pedestrian" speed="13.89" length="4.09" shape="316.25,675.16 317.14,675.69 317.73,676.11 318.24,676.62 318.91,677.41"/>
    </edge>
    <edge id=":72_c0" function="crossing" crossingEdges="-891 891">
        <lane id=":72_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="321.33,672.81 311.48,680.98" outlineShape="322.61,674.35 312.76,682.52 311.91,682.61 311.22,683.80 312.68,682.59 310.20,679.45 320.05,671.27 319.66,671.60 320.31,672.01 320.85,672.42 321.35,672.89 321.90,673.50"/>
    </edge>
    <edge id=":72_w0" function="walkingarea">
        <lane id=":72_w0_0" index="0" allow="pedestrian" speed="2.78" length="1.52" width="4.00" shape="312.22,682.07 311.22,683.80 312.76,682.52 312.66,682.41 312.59,682.33 312.52,682.26 312.45,682.21 312.35,682.15"/>
    </edge>
    <edge id=":72_w1" function="walkingarea">
        <lane id=":72_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.73" width="4.00" shape="322.61,674.35 324.14,673.07 323.34,672.11 322.71,671.41 322.15,670.88 321.54,670.42 320.75,669.92 319.67,669.28 318.66,671.01 319.61,671.57 320.31,672.01 320.85,672.42 321.35,672.89 321.90,673.50"/>
    </edge>
    <edge id=":735_0" function="internal">
        <lane id=":735_0_0" index="0" disallow="pedestrian" speed="13.89" length="12.47" shape="376.34,181.86 372.77,180.93 370.39,180.01 368.24,178.64 365.38,176.32"/>
    </edge>
    <edge id=":735_1" function="internal">
        <lane id=":735_1_0" index="0" disallow="pedestrian" speed="13.89" length="9.56" shape="369.47,171.40 371.67,173.18 373.31,174.23 375.14,174.93 377.87,175.65"/>
    </edge>
    <edge id=":735_c0" function="crossing" crossingEdges="-743 743">
        <lane id=":735_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="376.31,173.62 374.01,182.94" outlineShape="378.25,174.09 375.95,183.42 373.25,182.73 372.09,182.38 374.42,172.94 375.11,173.23 376.45,173.64"/>
    </edge>
    <edge id=":735_w0" function="walkingarea">
        <lane id=":735_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.99" width="4.00" shape="364.35,177.55 363.07,179.09 365.38,180.98 367.16,182.32 368.75,183.26 370.45,183.98 372.58,184.62 375.47,185.36 375.95,183.42 373.25,182.73 371.25,182.13 369.66,181.46 368.18,180.57 366.51,179.32"/>
    </edge>
    <edge id=":735_w1" function="walkingarea">
        <lane id=":735_w1_0" index="0" allow="pedestrian" speed="2.78" length="5.72" width="4.00" shape="378.25,174.09 378.73,172.15 371.78,168.64 370.50,170.17 371.94,171.36 373.05,172.19 374.04,172.79 375.11,173.23 376.45,173.64"/>
    </edge>
    <edge id=":739_w0" function="walkingarea">
        <lane id=":739_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.80" width="2.00" shape="210.35,42.65 211.56,41.07 201.36,54.41 202.57,52.83"/>
    </edge>
    <edge id=":741_w0" function="walkingarea">
        <lane id=":741_w0_0" index="0" allow="pedestrian" speed="2.78" length="11.60" width="2.00" shape="323.26,24.08 325.18,24.63 312.12,20.84 314.04,21.40"/>
    </edge>
    <edge id=":766_0" function="internal">
        <lane id=":766_0_0" index="0" disallow="pedestrian" speed="9.43" length="15.25" shape="475.17,117.28 475.43,113.26 476.77,109.92 479.19,107.27 482.70,105.29"/>
        <lane id=":766_0_1" index="1" disallow="pedestrian" speed="8.86" length="13.36" shape="475.17,117.28 475.58,114.71 477.18,112.34 479.95,110.20 483.90,108.26"/>
    </edge>
    <edge id=":766_2" function="internal">
        <lane id=":766_2_0" index="0" disallow="pedestrian" speed="6.64" length="2.72" shape="485.10,111.23 483.45,112.15 482.89,112.76"/>
        <lane id=":766_2_1" index="1" disallow="pedestrian" speed="7.51" length="3.68" shape="485.10,111.23 482.07,112.64 481.79,112.84"/>
    </edge>
    <edge id=":766_4" function="internal">
        <lane id=":766_4_0" index="0" disallow="pedestrian" speed="6.64" length="4.45" shape="482.89,112.76 482.31,113.40 481.68,114.97 481.56,116.86"/>
        <lane id=":766_4_1" index="1" disallow="pedestrian" speed="7.51" length="5.70" shape="481.79,112.84 479.95,114.08 478.71,115.56 478.36,117.07"/>
    </edge>
    <edge id=":766_c0" function="crossing" crossingEdges="-767 767">
        <lane id=":766_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="483.02,114.76 473.44,115.39" outlineShape="483.25,116.75 473.47,117.39 471.74,113.50 471.64,113.94 471.58,117.52 473.57,117.38 473.31,113.39 482.89,112.76 485.08,113.02 484.86,113.13 484.20,113.65 483.69,114.27 483.35,115.00 483.17,115.83"/>
    </edge>
    <edge id=":766_w0" function="walkingarea">
        <lane id=":766_w0_0" index="0" allow="pedestrian" speed="2.78" length="11.48" width="4.00" shape="482.11,103.81 481.36,101.95 478.16,103.56 475.59,105.57 473.65,107.96 472.33,110.75 471.64,113.94 471.58,117.52 473.57,117.38 473.63,114.26 474.23,111.49 475.38,109.05 477.08,106.96 479.32,105.21"/>
    </edge>
    <edge id=":766_w1" function="walkingarea">
        <lane id=":766_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.03" width="4.00" shape="483.15,116.75 485.15,116.62 486.44,114.57 485.69,112.71 484.86,113.13 484.20,113.65 483.69,114.27 483.35,115.00 483.17,115.83"/>
    </edge>
    <edge id=":84_0" function="internal">
        <lane id=":84_0_0" index="0" disallow="pedestrian" speed="8.50" length="18.61" shape="116.68,682.73 111.64,684.24 107.64,683.62 104.67,680.87 102.73,675.99"/>
        <lane id=":84_0_1" index="1" disallow="pedestrian" speed="7.11" length="12.66" shape="115.33,679.83 111.90,680.86 109.18,680.44 107.16,678.56 105.84,675.24"/>
    </edge>
    <edge id=":84_2" function="internal">
        <lane id=":84_2_0" index="0" disallow="pedestrian" speed="5.37" length="6.70" shape="108.96,674.50 109.65,676.26 110.72,677.25 112.16,677.47 113.98,676.92"/>
    </edge>
    <edge id=":84_c0" function="crossing" crossingEdges="-85 85">
        <lane id=":84_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="111.49,676.32 115.54,685.02" outlineShape="113.30,675.47 117.35,684.18 114.42,687.35 118.19,685.99 117.39,684.27 113.72,685.86 109.67,677.16 110.71,674.71 110.75,674.82 111.08,675.33 111.49,675.65 112.00,675.78 112.61,675.72"/>
    </edge>
    <edge id=":84_w0" function="walkingarea">
        <lane id=":84_w0_0" index="0" allow="pedestrian" speed="2.78" length="13.08" width="4.00" shape="101.18,676.36 99.23,676.82 100.83,681.57 103.06,685.04 105.91,687.21 109.38,688.09 113.48,687.69 118.19,685.99 117.35,684.18 113.33,685.62 109.83,685.97 106.87,685.22 104.44,683.36 102.54,680.41"/>
    </edge>
    <edge id=":84_w1" function="walkingarea">
        <lane id=":84_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.07" width="4.00" shape="113.30,675.47 112.46,673.66 110.51,674.13 110.75,674.82 111.08,675.33 111.49,675.65 112.00,675.78 112.61,675.72"/>
    </edge>
    <edge id=":877_w0" function="walkingarea">
        <lane id=":877_w0_0" index="0" allow="pedestrian" speed="2.78" length="11.60" width="2.00" shape="519.64,-2.92 521.42,-3.84 509.32,2.37 511.10,1.46"/>
    </edge>
    <edge id=":886_0" function="internal">
        <lane id=":886_0_0" index="0" disallow="pedestrian" speed="6.30" length="5.52" shape="836.67,227.14 835.66,224.55 834.11,223.10 833.50,223.01"/>
    </edge>
    <edge id=":886_1" function="internal">
        <lane id=":886_1_0" index="0" disallow="pedestrian" speed="13.89" length="16.89" shape="836.67,227.14 835.87,222.14 835.46,218.53 834.28,215.35 831.15,211.70"/>
    </edge>
    <edge id=":886_2" function="internal">
        <lane id=":886_2_0" index="0" disallow="pedestrian" speed="10.97" length="5.13" shape="839.79,226.42 839.15,221.78 839.19,221.33"/>
    </edge>
    <edge id=":886_12" function="internal">
        <lane id=":886_12_0" index="0" disallow="pedestrian" speed="6.30" length="4.29" shape="833.50,223.01 832.01,222.78 829.36,223.60"/>
    </edge>
    <edge id=":886_13" function="internal">
        <lane id=":886_13_0" index="0" disallow="pedestrian" speed="10.97" length="11.21" shape="839.19,221.33 839.50,217.70 840.84,214.17 843.18,211.20"/>
    </edge>
    <edge id=":886_3" function="internal">
        <lane id=":886_3_0" index="0" disallow="pedestrian" speed="9.23" length="7.07" shape="847.59,215.83 845.16,218.49 843.57,221.02 843.42,221.47"/>
    </edge>
    <edge id=":886_4" function="internal">
        <lane id=":886_4_0" index="0" disallow="pedestrian" speed="13.89" length="20.09" shape="847.59,215.83 842.98,219.33 839.14,220.69 834.98,221.56 829.36,223.60"/>
    </edge>
    <edge id=":886_5" function="internal">
        <lane id=":886_5_0" index="0" disallow="pedestrian" speed="8.66" length="3.79" shape="845.39,213.51 842.21,215.58"/>
    </edge>
    <edge id=":886_14" function="internal">
        <lane id=":886_14_0" index="0" disallow="pedestrian" speed="9.23" length="4.32" shape="843.42,221.47 842.81,223.42 842.90,225.69"/>
    </edge>
    <edge id=":886_15" function="internal">
        <lane id=":886_15_0" index="0" disallow="pedestrian" speed="8.66" length="12.29" shape="842.21,215.58 838.78,215.96 835.09,214.67 831.15,211.70"/>
    </edge>
    <edge id=":886_6" function="internal">
        <lane id=":886_6_0" index="0" disallow="pedestrian" speed="7.31" length="6.60" shape="833.34,209.37 836.18,211.56 838.76,212.60 838.98,212.59"/>
    </edge>
    <edge id=":886_7" function="internal">
        <lane id=":886_7_0" index="0" disallow="pedestrian" speed="13.89" length="19.42" shape="833.34,209.37 837.45,213.35 839.91,216.50 841.48,220.16 842.90,225.69"/>
    </edge>
    <edge id=":886_8" function="internal">
        <lane id=":886_8_0" index="0" disallow="pedestrian" speed="8.11" length="5.46" shape="833.34,209.37 836.37,213.33 836.42,213.80"/>
    </edge>
    <edge id=":886_16" function="internal">
        <lane id=":886_16_0" index="0" disallow="pedestrian" speed="7.31" length="4.56" shape="838.98,212.59 841.10,212.48 843.18,211.20"/>
    </edge>
    <edge id=":886_17" function="internal">
        <lane id=":886_17_0" index="0" disallow="pedestrian" speed="8.11" length="13.31" shape="836.42,213.80 836.72,217.02 834.38,220.45 829.36,223.60"/>
    </edge>
    <edge id=":886_9" function="internal">
        <lane id=":886_9_0" index="0" disallow="pedestrian" speed="6.61" length="7.57" shape="827.99,220.71 831.37,218.64 833.02,216.45 832.99,215.59"/>
    </edge>
    <edge id=":886_10" function="internal">
        <lane id=":886_10_0" index="0" disallow="pedestrian" speed="13.89" length="18.07" shape="827.99,220.71 832.86,218.47 836.18,216.83 839.21,214.75 843.18,211.20"/>
    </edge>
    <edge id=":886_11" function="internal">
        <lane id=":886_11_0" index="0" disallow="pedestrian" speed="8.51" length="7.57" shape="827.99,220.71 833.57,218.82 835.24,218.89"/>
    </edge>
    <edge id=":886_18" function="internal">
        <lane id=":886_18_0" index="0" disallow="pedestrian" speed="6.61" length="4.48" shape="832.99,215.59 832.95,214.13 831.15,211.70"/>
    </edge>
    <edge id=":886_19" function="internal">
        <lane id=":886_19_0" index="0" disallow="pedestrian" speed="8.51" length="11.32" shape="835.24,218.89 837.92,219.01 841.03,221.31 842.90,225.69"/>
    </edge>
    <edge id=":886_c0" function="crossing" crossingEdges="1333 -1333">
        <lane id=":886_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="844.01,223.39 834.66,225.55" outlineShape="844.46,225.33 835.11,227.50 834.69,226.21 834.10,225.28 833.34,224.70 832.41,224.47 832.31,224.48 834.21,223.60 843.56,221.44 845.40,221.01 845.11,221.48 844.57,222.84 844.35,224.12"/>
    </edge>
    <edge id=":886_c1" function="crossing" crossingEdges="1331 -1331">
        <lane id=":886_c1_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="840.63,211.42 847.25,218.37" outlineShape="842.08,210.04 848.77,217.06 847.18,218.56 846.03,219.99 845.80,219.75 839.18,212.80 838.06,210.66 838.76,210.92 839.98,211.03 841.08,210.73"/>
    </edge>
    <edge id=":886_c2" function="crossing" crossingEdges="1347 -1347">
        <lane id=":886_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="831.52,214.24 835.89,209.57" outlineShape="830.06,212.87 834.43,208.20 835.99,209.51 837.43,210.41 837.73,210.53 837.35,210.93 832.98,215.61 830.89,216.56 831.17,216.16 831.35,215.08 830.98,213.99"/>
    </edge>
    <edge id=":886_c3" function="crossing" crossingEdges="-887 887">
        <lane id=":886_c3_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="831.85,224.19 829.11,218.41" outlineShape="830.09,225.14 827.26,219.18 829.14,218.25 830.43,217.21 830.62,216.94 830.91,217.55 833.66,223.33 834.15,225.37 834.10,225.28 833.34,224.70 832.41,224.47 831.31,224.58"/>
    </edge>
    <edge id=":886_w0" function="walkingarea">
        <lane id=":886_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.34" width="4.00" shape="830.05,225.05 830.90,226.86 833.16,227.95 835.11,227.50 834.69,226.21 834.10,225.28 833.34,224.70 832.41,224.47 831.31,224.58"/>
    </edge>
    <edge id=":886_w1" function="walkingarea">
        <lane id=":886_w1_0" index="0" allow="pedestrian" speed="2.78" length="5.60" width="4.00" shape="844.46,225.33 846.41,224.88 850.08,218.44 848.70,216.99 847.18,218.56 845.98,220.05 845.11,221.48 844.57,222.84 844.35,224.12"/>
    </edge>
    <edge id=":886_w2" function="walkingarea">
        <lane id=":886_w2_0" index="0" allow="pedestrian" speed="2.78" length="4.73" width="4.00" shape="842.08,210.04 840.70,208.59 835.80,206.74 834.43,208.20 835.99,209.51 837.43,210.41 838.76,210.92 839.98,211.03 841.08,210.73"/>
    </edge>
    <edge id=":886_w3" function="walkingarea">
        <lane id=":886_w3_0" index="0" allow="pedestrian" speed="2.78" length="4.28" width="4.00" shape="830.06,212.87 828.69,214.33 826.44,217.46 827.30,219.27 829.14,218.25 830.43,217.21 831.17,216.16 831.35,215.08 830.98,213.99"/>
    </edge>
    <edge id=":894_w0" function="walkingarea">
        <lane id=":894_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.80" width="2.00" shape="337.03,836.45 335.15,835.76 350.91,841.58 349.03,840.89"/>
    </edge>

    <edge id="-1005" from="1004" to="49" priority="-1">
        <lane id="-1005_0" index="0" allow="pedestrian" speed="13.89" length="65.71" width="2.00" shape="129.89,496.55 189.18,468.21"/>
        <lane id="-1005_1" index="1" disallow="pedestrian" speed="13.89" length="65.71" shape="131.01,498.90 190.30,470.56"/>
    </edge>
    <edge id="-1115" from="1114" to="627" priority="-1">
        <lane id="-1115_0" index="0" allow="pedestrian" speed="13.89" length="95.46" width="2.00" shape="77.60,561.00 118.77,474.88"/>
        <lane id="-1115_1" index="1" disallow="pedestrian" speed="13.89" length="95.46" shape="79.94,562.12 121.12,476.00"/>
        <lane id="-1115_2" index="2" disallow="pedestrian" speed="13.89" length="95.46" shape="82.83,563.50 124.01,477.38"/>
    </edge>
    <edge id="-1117" from="1116" to="627" priority="-1">
        <lane id="-1117_0" index="0" allow="pedestrian" speed="13.89" length="118.74" width="2.00" shape="27.96,392.99 124.62,461.96"/>
        <lane id="-1117_1" index="1" disallow="pedestrian" speed="13.89" length="118.74" shape="26.45,395.11 123.11,464.08"/>
    </edge>
    <edge id="-1331" from="1330" to="886" priority="-1">
        <lane id="-1331_0" index="0" allow="pedestrian" speed="13.89" length="110.74" width="2.00" shape="929.58,141.35 849.39,217.71"/>
        <lane id="-1331_1" index="1" disallow="pedestrian" speed="13.89" length="110.74" shape="927.79,139.46 847.59,215.83"/>
        <lane id="-1331_2" index="2" disallow="pedestrian" speed="13.89" length="110.74" shape="925.58,137.15 845.39,213.51"/>
    </edge>
    <edge id="-1333" from="1332" to="886" priority="-1">
        <lane id="-1333_0" index="0" allow="pedestrian" speed="13.89" length="99.41" width="2.00" shape="856.52,324.58 834.14,227.72"/>
        <lane id="-1333_1" index="1" disallow="pedestrian" speed="13.89" length="99.41" shape="859.05,323.99 836.67,227.14"/>
        <lane id="-1333_2" index="2" disallow="pedestrian" speed="13.89" length="99.41" shape="862.17,323.27 839.79,226.42"/>
    </edge>
    <edge id="-1347" from="1346" to="886" priority="-1">
        <lane id="-1347_0" index="0" allow="pedestrian" speed="13.89" length="105.23" width="2.00" shape="758.28,135.56 835.11,207.47"/>
        <lane id="-1347_1" index="1" disallow="pedestrian" speed="13.89" length="105.23" shape="756.50,137.46 833.34,209.37"/>
    </edge>
    <edge id="-1453" from="24" to="585" priority="-1">
        <lane id="-1453_0" index="0" allow="pedestrian" speed="13.89" length="64.21" width="2.00" shape="576.37,715.13 569.48,778.97"/>
        <lane id="-1453_1" index="1" disallow="pedestrian" speed="13.89" length="64.21" shape="573.78,714.86 566.90,778.69"/>
        <lane id="-1453_2" index="2" disallow="pedestrian" speed="13.89" length="64.21" shape="570.60,714.51 563.72,778.35"/>
    </edge>
    <edge id="-1457" from="1456" to="585" priority="-1">
        <lane id="-1457_0" index="0" allow="pedestrian" speed="13.89" length="99.73" width="2.00" shape="635.02,859.43 562.72,790.74"/>
        <lane id="-1457_1" index="1" disallow="pedestrian" speed="13.89" length="99.73" shape="636.81,857.55 564.52,788.85"/>
    </edge>
    <edge id="-1464" from="1463" to="180" priority="-1">
        <lane id="-1464_0" index="0" allow="pedestrian" speed="13.89" length="78.58" width="2.00" shape="194.94,780.47 220.97,706.33"/>
        <lane id="-1464_1" index="1" disallow="pedestrian" speed="13.89" length="78.58" shape="197.39,781.33 223.43,707.19"/>
    </edge>
    <edge id="-1468" from="84" to="1114" priority="-1">
        <lane id="-1468_0" index="0" allow="pedestrian" speed="13.89" length="100.59" width="2.00" shape="100.20,676.59 76.81,578.76"/>
        <lane id="-1468_1" index="1" disallow="pedestrian" speed="13.89" length="100.59" shape="102.73,675.99 79.34,578.15"/>
        <lane id="-1468_2" index="2" disallow="pedestrian" speed="13.89" length="100.59" shape="105.84,675.24 82.45,577.41"/>
    </edge>
    <edge id="-1474" from="1473" to="1114" priority="-1">
        <lane id="-1474_0" index="0" allow="pedestrian" speed="13.89" length="75.70" width="2.00" shape="1.05,543.57 74.35,562.51"/>
        <lane id="-1474_1" index="1" disallow="pedestrian" speed="13.89" length="75.70" shape="0.40,546.09 73.70,565.03"/>
    </edge>
    <edge id="-1594" from="1593" to="438" priority="-1">
        <lane id="-1594_0" index="0" allow="pedestrian" speed="13.89" length="60.83" width="2.00" shape="149.67,164.49 192.64,207.53"/>
        <lane id="-1594_1" index="1" disallow="pedestrian" speed="13.89" length="60.83" shape="147.83,166.33 190.80,209.37"/>
        <lane id="-1594_2" index="2" disallow="pedestrian" speed="13.89" length="60.83" shape="145.56,168.59 188.54,211.63"/>
    </edge>
    <edge id="-1706" from="1705" to="1330" priority="-1">
        <lane id="-1706_0" index="0" allow="pedestrian" speed="13.89" length="107.05" width="2.00" shape="963.73,17.93 943.20,122.99"/>
        <lane id="-1706_1" index="1" disallow="pedestrian" speed="13.89" length="107.05" shape="961.18,17.43 940.64,122.49"/>
        <lane id="-1706_2" index="2" disallow="pedestrian" speed="13.89" length="107.05" shape="958.04,16.82 937.50,121.88"/>
    </edge>
    <edge id="-1714" from="1713" to="1330" priority="-1">
        <lane id="-1714_0" index="0" allow="pedestrian" speed="13.89" length="115.91" width="2.00" shape="974.41,250.60 933.36,142.21"/>
        <lane id="-1714_1" index="1" disallow="pedestrian" speed="13.89" length="115.91" shape="976.84,249.68 935.79,141.29"/>
        <lane id="-1714_2" index="2" disallow="pedestrian" speed="13.89" length="115.91" shape="979.83,248.55 938.78,140.15"/>
    </edge>
    <edge id="-181" from="180" to="51" priority="-1">
        <lane id="-181_0" index="0" allow="pedestrian" speed="13.89" length="66.25" width="2.00" shape="221.03,706.03 223.29,639.82"/>
        <lane id="-181_1" index="1" disallow="pedestrian" speed="13.89" length="66.25" shape="223.63,706.12 225.89,639.90"/>
    </edge>
    <edge id="-183" from="4" to="66" priority="-1">
        <lane id="-183_0" index="0" allow="pedestrian" speed="13.89" length="116.97" width="2.00" shape="576.35,599.56 544.76,486.94"/>
        <lane id="-183_1" index="1" disallow="pedestrian" speed="13.89" length="116.97" shape="578.86,598.86 547.27,486.24"/>
    </edge>
    <edge id="-189" from="188" to="66" priority="-1">
        <lane id="-189_0" index="0" allow="pedestrian" speed="13.89" length="115.03" width="2.00" shape="666.78,443.47 557.79,480.28"/>
        <lane id="-189_1" index="1" disallow="pedestrian" speed="13.89" length="115.03" shape="665.95,441.01 556.96,477.82"/>
        <lane id="-189_2" index="2" disallow="pedestrian" speed="13.89" length="115.03" shape="664.92,437.97 555.94,474.79"/>
    </edge>
    <edge id="-205" from="204" to="188" priority="-1">
        <lane id="-205_0" index="0" allow="pedestrian" speed="13.89" length="93.84" width="2.00" shape="634.36,335.73 674.18,420.70"/>
        <lane id="-205_1" index="1" disallow="pedestrian" speed="13.89" length="93.84" shape="632.01,336.84 671.82,421.81"/>
        <lane id="-205_2" index="2" disallow="pedestrian" speed="13.89" length="93.84" shape="629.11,338.19 668.92,423.16"/>
    </edge>
    <edge id="-207" from="206" to="188" priority="-1">
        <lane id="-207_0" index="0" allow="pedestrian" speed="13.89" length="87.36" width="2.00" shape="756.19,381.03 685.89,432.90"/>
        <lane id="-207_1" index="1" disallow="pedestrian" speed="13.89" length="87.36" shape="754.64,378.94 684.35,430.81"/>
        <lane id="-207_2" index="2" disallow="pedestrian" speed="13.89" length="87.36" shape="752.74,376.37 682.45,428.24"/>
    </edge>
    <edge id="-220" from="219" to="57" priority="-1">
        <lane id="-220_0" index="0" allow="pedestrian" speed="13.89" length="99.57" width="2.00" shape="326.92,329.75 316.72,428.80"/>
        <lane id="-220_1" index="1" disallow="pedestrian" speed="13.89" length="99.57" shape="324.33,329.49 314.13,428.53"/>
    </edge>
    <edge id="-223" from="222" to="204" priority="-1">
        <lane id="-223_0" index="0" allow="pedestrian" speed="13.89" length="100.02" width="2.00" shape="584.85,231.89 625.26,323.39"/>
        <lane id="-223_1" index="1" disallow="pedestrian" speed="13.89" length="100.02" shape="582.47,232.94 622.88,324.44"/>
    </edge>
    <edge id="-235" from="234" to="204" priority="-1">
        <lane id="-235_0" index="0" allow="pedestrian" speed="13.89" length="99.44" width="2.00" shape="515.78,353.48 612.81,331.72"/>
        <lane id="-235_1" index="1" disallow="pedestrian" speed="13.89" length="99.44" shape="516.35,356.02 613.38,334.26"/>
    </edge>
    <edge id="-237" from="236" to="206" priority="-1">
        <lane id="-237_0" index="0" allow="pedestrian" speed="13.89" length="88.32" width="2.00" shape="723.23,280.28 765.94,357.59"/>
        <lane id="-237_1" index="1" disallow="pedestrian" speed="13.89" length="88.32" shape="720.96,281.54 763.66,358.85"/>
        <lane id="-237_2" index="2" disallow="pedestrian" speed="13.89" length="88.32" shape="718.16,283.09 760.86,360.40"/>
    </edge>
    <edge id="-241" from="240" to="206" priority="-1">
        <lane id="-241_0" index="0" allow="pedestrian" speed="13.89" length="111.31" width="2.00" shape="795.22,487.81 759.97,382.23"/>
        <lane id="-241_1" index="1" disallow="pedestrian" speed="13.89" length="111.31" shape="797.69,486.99 762.44,381.41"/>
        <lane id="-241_2" index="2" disallow="pedestrian" speed="13.89" length="111.31" shape="800.72,485.98 765.47,380.39"/>
    </edge>
    <edge id="-25" from="24" to="1" priority="-1">
        <lane id="-25_0" index="0" allow="pedestrian" speed="13.89" length="63.59" width="2.00" shape="560.08,710.30 506.28,676.40"/>
        <lane id="-25_1" index="1" disallow="pedestrian" speed="13.89" length="63.59" shape="561.47,708.10 507.67,674.20"/>
    </edge>
    <edge id="-261" from="260" to="206" priority="-1">
        <lane id="-261_0" index="0" allow="pedestrian" speed="13.89" length="75.68" width="2.00" shape="848.76,378.47 773.17,374.93"/>
        <lane id="-261_1" index="1" disallow="pedestrian" speed="13.89" length="75.68" shape="848.89,375.87 773.29,372.33"/>
        <lane id="-261_2" index="2" disallow="pedestrian" speed="13.89" length="75.68" shape="849.04,372.68 773.44,369.14"/>
    </edge>
    <edge id="-270" from="269" to="219" priority="-1">
        <lane id="-270_0" index="0" allow="pedestrian" speed="13.89" length="115.14" width="2.00" shape="197.29,304.86 312.29,310.54"/>
        <lane id="-270_1" index="1" disallow="pedestrian" speed="13.89" length="115.14" shape="197.17,307.46 312.16,313.14"/>
        <lane id="-270_2" index="2" disallow="pedestrian" speed="13.89" length="115.14" shape="197.01,310.66 312.01,316.33"/>
    </edge>
    <edge id="-280" from="279" to="219" priority="-1">
        <lane id="-280_0" index="0" allow="pedestrian" speed="13.89" length="114.05" width="2.00" shape="276.86,199.41 322.17,304.07"/>
        <lane id="-280_1" index="1" disallow="pedestrian" speed="13.89" length="114.05" shape="274.48,200.44 319.79,305.10"/>
    </edge>
    <edge id="-286" from="285" to="219" priority="-1">
        <lane id="-286_0" index="0" allow="pedestrian" speed="13.89" length="79.93" width="2.00" shape="406.54,291.47 331.86,319.96"/>
        <lane id="-286_1" index="1" disallow="pedestrian" speed="13.89" length="79.93" shape="405.61,289.04 330.94,317.53"/>
    </edge>
    <edge id="-293" from="292" to="222" priority="-1">
        <lane id="-293_0" index="0" allow="pedestrian" speed="13.89" length="115.51" width="2.00" shape="489.51,319.27 561.41,228.88"/>
        <lane id="-293_1" index="1" disallow="pedestrian" speed="13.89" length="115.51" shape="491.54,320.89 563.45,230.49"/>
        <lane id="-293_2" index="2" disallow="pedestrian" speed="13.89" length="115.51" shape="494.05,322.88 565.95,232.49"/>
    </edge>
    <edge id="-3" from="2" to="1" priority="-1">
        <lane id="-3_0" index="0" allow="pedestrian" speed="13.89" length="123.37" width="2.00" shape="410.57,564.54 493.74,655.67"/>
        <lane id="-3_1" index="1" disallow="pedestrian" speed="13.89" length="123.37" shape="408.65,566.29 491.82,657.43"/>
    </edge>
    <edge id="-303" from="302" to="222" priority="-1">
        <lane id="-303_0" index="0" allow="pedestrian" speed="13.89" length="115.92" width="2.00" shape="639.01,119.50 581.97,220.41"/>
        <lane id="-303_1" index="1" disallow="pedestrian" speed="13.89" length="115.92" shape="636.75,118.22 579.71,219.13"/>
    </edge>
    <edge id="-304" from="285" to="234" priority="-1">
        <lane id="-304_0" index="0" allow="pedestrian" speed="13.89" length="112.77" width="2.00" shape="421.70,285.59 512.29,352.75"/>
        <lane id="-304_1" index="1" disallow="pedestrian" speed="13.89" length="112.77" shape="420.15,287.68 510.75,354.83"/>
    </edge>
    <edge id="-31" from="30" to="2" priority="-1">
        <lane id="-31_0" index="0" allow="pedestrian" speed="13.89" length="104.83" width="2.00" shape="296.19,524.41 395.95,556.63"/>
        <lane id="-31_1" index="1" disallow="pedestrian" speed="13.89" length="104.83" shape="295.39,526.88 395.15,559.11"/>
    </edge>
    <edge id="-419" from="418" to="269" priority="-1">
        <lane id="-419_0" index="0" allow="pedestrian" speed="13.89" length="62.94" width="2.00" shape="132.59,270.59 185.10,305.28"/>
        <lane id="-419_1" index="1" disallow="pedestrian" speed="13.89" length="62.94" shape="131.16,272.76 183.66,307.45"/>
    </edge>
    <edge id="-433" from="432" to="269" priority="-1">
        <lane id="-433_0" index="0" allow="pedestrian" speed="13.89" length="88.35" width="2.00" shape="201.23,411.52 182.62,325.16"/>
        <lane id="-433_1" index="1" disallow="pedestrian" speed="13.89" length="88.35" shape="203.77,410.98 185.16,324.61"/>
        <lane id="-433_2" index="2" disallow="pedestrian" speed="13.89" length="88.35" shape="206.90,410.30 188.29,323.93"/>
    </edge>
    <edge id="-439" from="438" to="279" priority="-1">
        <lane id="-439_0" index="0" allow="pedestrian" speed="13.89" length="61.53" width="2.00" shape="202.40,213.84 259.54,191.02"/>
        <lane id="-439_1" index="1" disallow="pedestrian" speed="13.89" length="61.53" shape="203.36,216.26 260.51,193.43"/>
    </edge>
    <edge id="-441" from="440" to="279" priority="-1">
        <lane id="-441_0" index="0" allow="pedestrian" speed="13.89" length="68.68" width="2.00" shape="292.32,123.10 274.02,189.30"/>
        <lane id="-441_1" index="1" disallow="pedestrian" speed="13.89" length="68.68" shape="289.81,122.41 271.51,188.61"/>
    </edge>
    <edge id="-45" from="44" to="2" priority="-1">
        <lane id="-45_0" index="0" allow="pedestrian" speed="13.89" length="76.04" width="2.00" shape="437.57,488.05 410.37,559.07"/>
        <lane id="-45_1" index="1" disallow="pedestrian" speed="13.89" length="76.04" shape="435.14,487.12 407.94,558.14"/>
    </edge>
    <edge id="-465" from="464" to="285" priority="-1">
        <lane id="-465_0" index="0" allow="pedestrian" speed="13.89" length="85.31" width="2.00" shape="476.54,216.48 421.22,281.42"/>
        <lane id="-465_1" index="1" disallow="pedestrian" speed="13.89" length="85.31" shape="474.56,214.80 419.24,279.74"/>
    </edge>
    <edge id="-471" from="470" to="302" priority="-1">
        <lane id="-471_0" index="0" allow="pedestrian" speed="13.89" length="61.79" width="2.00" shape="696.00,150.35 643.10,118.43"/>
        <lane id="-471_1" index="1" disallow="pedestrian" speed="13.89" length="61.79" shape="697.35,148.13 644.44,116.20"/>
        <lane id="-471_2" index="2" disallow="pedestrian" speed="13.89" length="61.79" shape="699.00,145.39 646.09,113.46"/>
    </edge>
    <edge id="-473" from="472" to="302" priority="-1">
        <lane id="-473_0" index="0" allow="pedestrian" speed="13.89" length="71.42" width="2.00" shape="656.21,28.95 648.85,99.99"/>
        <lane id="-473_1" index="1" disallow="pedestrian" speed="13.89" length="71.42" shape="653.62,28.68 646.26,99.73"/>
        <lane id="-473_2" index="2" disallow="pedestrian" speed="13.89" length="71.42" shape="650.44,28.35 643.08,99.40"/>
    </edge>
    <edge id="-477" from="476" to="302" priority="-1">
        <lane id="-477_0" index="0" allow="pedestrian" speed="13.89" length="68.86" width="2.00" shape="565.12,79.74 630.71,100.70"/>
        <lane id="-477_1" index="1" disallow="pedestrian" speed="13.89" length="68.86" shape="564.33,82.22 629.92,103.17"/>
    </edge>
    <edge id="-5" from="4" to="1" priority="-1">
        <lane id="-5_0" index="0" allow="pedestrian" speed="13.89" length="88.53" width="2.00" shape="583.54,615.13 510.68,665.42"/>
        <lane id="-5_1" index="1" disallow="pedestrian" speed="13.89" length="88.53" shape="582.06,612.99 509.20,663.28"/>
        <lane id="-5_2" index="2" disallow="pedestrian" speed="13.89" length="88.53" shape="580.24,610.35 507.39,660.65"/>
    </edge>
    <edge id="-50" from="49" to="30" priority="-1">
        <lane id="-50_0" index="0" allow="pedestrian" speed="13.89" length="88.96" width="2.00" shape="201.20,468.84 277.03,515.37"/>
        <lane id="-50_1" index="1" disallow="pedestrian" speed="13.89" length="88.96" shape="199.84,471.06 275.67,517.58"/>
    </edge>
    <edge id="-52" from="51" to="30" priority="-1">
        <lane id="-52_0" index="0" allow="pedestrian" speed="13.89" length="95.07" width="2.00" shape="226.65,613.01 273.63,530.37"/>
        <lane id="-52_1" index="1" disallow="pedestrian" speed="13.89" length="95.07" shape="228.91,614.30 275.89,531.66"/>
        <lane id="-52_2" index="2" disallow="pedestrian" speed="13.89" length="95.07" shape="231.69,615.88 278.68,533.24"/>
    </edge>
    <edge id="-58" from="57" to="30" priority="-1">
        <lane id="-58_0" index="0" allow="pedestrian" speed="13.89" length="72.02" width="2.00" shape="316.11,449.45 294.94,518.29"/>
        <lane id="-58_1" index="1" disallow="pedestrian" speed="13.89" length="72.02" shape="313.63,448.69 292.46,517.53"/>
        <lane id="-58_2" index="2" disallow="pedestrian" speed="13.89" length="72.02" shape="310.57,447.75 289.40,516.59"/>
    </edge>
    <edge id="-584" from="583" to="6" priority="-1">
        <lane id="-584_0" index="0" allow="pedestrian" speed="13.89" length="81.88" width="2.00" shape="387.92,750.00 461.45,786.02"/>
        <lane id="-584_1" index="1" disallow="pedestrian" speed="13.89" length="81.88" shape="386.78,752.34 460.31,788.35"/>
    </edge>
    <edge id="-586" from="585" to="6" priority="-1">
        <lane id="-586_0" index="0" allow="pedestrian" speed="13.89" length="76.48" width="2.00" shape="553.02,788.90 476.94,796.76"/>
        <lane id="-586_1" index="1" disallow="pedestrian" speed="13.89" length="76.48" shape="552.75,786.31 476.68,794.18"/>
    </edge>
    <edge id="-59" from="57" to="44" priority="-1">
        <lane id="-59_0" index="0" allow="pedestrian" speed="13.89" length="110.01" width="2.00" shape="322.61,438.82 427.46,472.11"/>
        <lane id="-59_1" index="1" disallow="pedestrian" speed="13.89" length="110.01" shape="321.82,441.30 426.67,474.59"/>
    </edge>
    <edge id="-593" from="438" to="418" priority="-1">
        <lane id="-593_0" index="0" allow="pedestrian" speed="13.89" length="68.64" width="2.00" shape="190.29,229.53 132.61,266.73"/>
        <lane id="-593_1" index="1" disallow="pedestrian" speed="13.89" length="68.64" shape="188.88,227.34 131.20,264.54"/>
    </edge>
    <edge id="-599" from="598" to="418" priority="-1">
        <lane id="-599_0" index="0" allow="pedestrian" speed="13.89" length="120.67" width="2.00" shape="24.79,358.58 108.61,271.77"/>
        <lane id="-599_1" index="1" disallow="pedestrian" speed="13.89" length="120.67" shape="26.66,360.39 110.48,273.58"/>
        <lane id="-599_2" index="2" disallow="pedestrian" speed="13.89" length="120.67" shape="28.96,362.61 112.78,275.80"/>
    </edge>
    <edge id="-609" from="608" to="418" priority="-1">
        <lane id="-609_0" index="0" allow="pedestrian" speed="13.89" length="109.99" width="2.00" shape="7.85,220.51 111.58,257.09"/>
        <lane id="-609_1" index="1" disallow="pedestrian" speed="13.89" length="109.99" shape="6.99,222.96 110.72,259.55"/>
        <lane id="-609_2" index="2" disallow="pedestrian" speed="13.89" length="109.99" shape="5.92,225.98 109.65,262.56"/>
    </edge>
    <edge id="-610" from="57" to="432" priority="-1">
        <lane id="-610_0" index="0" allow="pedestrian" speed="13.89" length="83.88" width="2.00" shape="299.40,441.41 217.36,423.96"/>
        <lane id="-610_1" index="1" disallow="pedestrian" speed="13.89" length="83.88" shape="299.95,438.86 217.90,421.42"/>
    </edge>
    <edge id="-628" from="627" to="432" priority="-1">
        <lane id="-628_0" index="0" allow="pedestrian" speed="13.89" length="85.24" width="2.00" shape="128.40,462.03 200.07,415.89"/>
        <lane id="-628_1" index="1" disallow="pedestrian" speed="13.89" length="85.24" shape="129.81,464.21 201.48,418.07"/>
        <lane id="-628_2" index="2" disallow="pedestrian" speed="13.89" length="85.24" shape="131.54,466.90 203.21,420.76"/>
    </edge>
    <edge id="-67" from="66" to="44" priority="-1">
        <lane id="-67_0" index="0" allow="pedestrian" speed="13.89" length="90.89" width="2.00" shape="532.84,480.96 441.99,483.41"/>
        <lane id="-67_1" index="1" disallow="pedestrian" speed="13.89" length="90.89" shape="532.77,478.36 441.92,480.81"/>
    </edge>
    <edge id="-7" from="6" to="1" priority="-1">
        <lane id="-7_0" index="0" allow="pedestrian" speed="13.89" length="112.69" width="2.00" shape="465.29,783.52 491.01,673.81"/>
        <lane id="-7_1" index="1" disallow="pedestrian" speed="13.89" length="112.69" shape="467.83,784.12 493.54,674.40"/>
    </edge>
    <edge id="-73" from="72" to="51" priority="-1">
        <lane id="-73_0" index="0" allow="pedestrian" speed="13.89" length="88.78" width="2.00" shape="311.72,682.94 234.99,638.28"/>
        <lane id="-73_1" index="1" disallow="pedestrian" speed="13.89" length="88.78" shape="313.03,680.69 236.30,636.03"/>
        <lane id="-73_2" index="2" disallow="pedestrian" speed="13.89" length="88.78" shape="314.64,677.92 237.90,633.27"/>
    </edge>
    <edge id="-736" from="735" to="440" priority="-1">
        <lane id="-736_0" index="0" allow="pedestrian" speed="13.89" length="88.11" width="2.00" shape="363.71,178.32 295.99,121.95"/>
        <lane id="-736_1" index="1" disallow="pedestrian" speed="13.89" length="88.11" shape="365.38,176.32 297.66,119.95"/>
    </edge>
    <edge id="-740" from="739" to="440" priority="-1">
        <lane id="-740_0" index="0" allow="pedestrian" speed="13.89" length="95.50" width="2.00" shape="210.95,41.86 286.84,99.83"/>
        <lane id="-740_1" index="1" disallow="pedestrian" speed="13.89" length="95.50" shape="209.37,43.93 285.26,101.90"/>
        <lane id="-740_2" index="2" disallow="pedestrian" speed="13.89" length="95.50" shape="207.43,46.47 283.32,104.44"/>
    </edge>
    <edge id="-742" from="741" to="440" priority="-1">
        <lane id="-742_0" index="0" allow="pedestrian" speed="13.89" length="80.70" width="2.00" shape="324.22,24.36 301.69,101.85"/>
        <lane id="-742_1" index="1" disallow="pedestrian" speed="13.89" length="80.70" shape="321.72,23.63 299.19,101.13"/>
        <lane id="-742_2" index="2" disallow="pedestrian" speed="13.89" length="80.70" shape="318.65,22.74 296.12,100.23"/>
    </edge>
    <edge id="-743" from="735" to="464" priority="-1">
        <lane id="-743_0" index="0" allow="pedestrian" speed="13.89" length="96.06" width="2.00" shape="378.49,173.12 471.76,196.15"/>
        <lane id="-743_1" index="1" disallow="pedestrian" speed="13.89" length="96.06" shape="377.87,175.65 471.13,198.68"/>
    </edge>
    <edge id="-767" from="766" to="464" priority="-1">
        <lane id="-767_0" index="0" allow="pedestrian" speed="13.89" length="77.01" width="2.00" shape="484.15,116.69 489.20,193.54"/>
        <lane id="-767_1" index="1" disallow="pedestrian" speed="13.89" length="77.01" shape="481.56,116.86 486.60,193.71"/>
        <lane id="-767_2" index="2" disallow="pedestrian" speed="13.89" length="77.01" shape="478.36,117.07 483.41,193.92"/>
    </edge>
    <edge id="-85" from="84" to="51" priority="-1">
        <lane id="-85_0" index="0" allow="pedestrian" speed="13.89" length="112.90" width="2.00" shape="112.88,674.57 215.24,626.93"/>
        <lane id="-85_1" index="1" disallow="pedestrian" speed="13.89" length="112.90" shape="113.98,676.92 216.34,629.29"/>
    </edge>
    <edge id="-872" from="766" to="476" priority="-1">
        <lane id="-872_0" index="0" allow="pedestrian" speed="13.89" length="68.65" width="2.00" shape="481.73,102.88 545.40,77.22"/>
        <lane id="-872_1" index="1" disallow="pedestrian" speed="13.89" length="68.65" shape="482.70,105.29 546.38,79.63"/>
        <lane id="-872_2" index="2" disallow="pedestrian" speed="13.89" length="68.65" shape="483.90,108.26 547.57,82.60"/>
    </edge>
    <edge id="-878" from="877" to="476" priority="-1">
        <lane id="-878_0" index="0" allow="pedestrian" speed="13.89" length="80.25" width="2.00" shape="520.53,-3.38 557.18,68.01"/>
        <lane id="-878_1" index="1" disallow="pedestrian" speed="13.89" length="80.25" shape="518.22,-2.19 554.87,69.20"/>
        <lane id="-878_2" index="2" disallow="pedestrian" speed="13.89" length="80.25" shape="515.37,-0.73 552.02,70.66"/>
    </edge>
    <edge id="-879" from="470" to="236" priority="-1">
        <lane id="-879_0" index="0" allow="pedestrian" speed="13.89" length="113.89" width="2.00" shape="709.45,152.37 719.45,265.83"/>
        <lane id="-879_1" index="1" disallow="pedestrian" speed="13.89" length="113.89" shape="706.86,152.60 716.86,266.05"/>
        <lane id="-879_2" index="2" disallow="pedestrian" speed="13.89" length="113.89" shape="703.68,152.88 713.68,266.33"/>
    </edge>
    <edge id="-887" from="886" to="236" priority="-1">
        <lane id="-887_0" index="0" allow="pedestrian" speed="13.89" length="115.15" width="2.00" shape="830.47,225.95 726.47,275.36"/>
        <lane id="-887_1" index="1" disallow="pedestrian" speed="13.89" length="115.15" shape="829.36,223.60 725.35,273.01"/>
    </edge>
    <edge id="-891" from="72" to="583" priority="-1">
        <lane id="-891_0" index="0" allow="pedestrian" speed="13.89" length="84.80" width="2.00" shape="323.37,673.71 377.54,738.95"/>
        <lane id="-891_1" index="1" disallow="pedestrian" speed="13.89" length="84.80" shape="321.37,675.37 375.54,740.61"/>
        <lane id="-891_2" index="2" disallow="pedestrian" speed="13.89" length="84.80" shape="318.91,677.41 373.08,742.66"/>
    </edge>
    <edge id="-895" from="894" to="583" priority="-1">
        <lane id="-895_0" index="0" allow="pedestrian" speed="13.89" length="87.58" width="2.00" shape="336.09,836.10 366.48,753.96"/>
        <lane id="-895_1" index="1" disallow="pedestrian" speed="13.89" length="87.58" shape="338.53,837.00 368.92,754.86"/>
        <lane id="-895_2" index="2" disallow="pedestrian" speed="13.89" length="87.58" shape="341.53,838.11 371.92,755.97"/>
    </edge>
    <edge id="1005" from="49" to="1004" priority="-1">
        <lane id="1005_0" index="0" allow="pedestrian" speed="13.89" length="65.71" width="2.00" shape="194.18,478.68 134.89,507.02"/>
        <lane id="1005_1" index="1" disallow="pedestrian" speed="13.89" length="65.71" shape="193.06,476.33 133.77,504.67"/>
        <lane id="1005_2" index="2" disallow="pedestrian" speed="13.89" length="65.71" shape="191.68,473.44 132.39,501.78"/>
    </edge>
    <edge id="1115" from="627" to="1114" priority="-1">
        <lane id="1115_0" index="0" allow="pedestrian" speed="13.89" length="95.46" width="2.00" shape="132.13,481.26 90.95,567.38"/>
        <lane id="1115_1" index="1" disallow="pedestrian" speed="13.89" length="95.46" shape="129.78,480.14 88.60,566.26"/>
        <lane id="1115_2" index="2" disallow="pedestrian" speed="13.89" length="95.46" shape="126.89,478.76 85.72,564.88"/>
    </edge>
    <edge id="1117" from="627" to="1116" priority="-1">
        <lane id="1117_0" index="0" allow="pedestrian" speed="13.89" length="118.74" width="2.00" shape="117.88,471.41 21.22,402.43"/>
        <lane id="1117_1" index="1" disallow="pedestrian" speed="13.89" length="118.74" shape="119.39,469.29 22.73,400.32"/>
        <lane id="1117_2" index="2" disallow="pedestrian" speed="13.89" length="118.74" shape="121.25,466.68 24.59,397.71"/>
    </edge>
    <edge id="1331" from="886" to="1330" priority="-1">
        <lane id="1331_0" index="0" allow="pedestrian" speed="13.89" length="110.74" width="2.00" shape="841.39,209.31 921.58,132.95"/>
        <lane id="1331_1" index="1" disallow="pedestrian" speed="13.89" length="110.74" shape="843.18,211.20 923.37,134.83"/>
    </edge>
    <edge id="1333" from="886" to="1332" priority="-1">
        <lane id="1333_0" index="0" allow="pedestrian" speed="13.89" length="99.41" width="2.00" shape="845.44,225.11 867.82,321.96"/>
        <lane id="1333_1" index="1" disallow="pedestrian" speed="13.89" length="99.41" shape="842.90,225.69 865.29,322.55"/>
    </edge>
    <edge id="1347" from="886" to="1346" priority="-1">
        <lane id="1347_0" index="0" allow="pedestrian" speed="13.89" length="105.23" width="2.00" shape="829.37,213.60 752.54,141.70"/>
        <lane id="1347_1" index="1" disallow="pedestrian" speed="13.89" length="105.23" shape="831.15,211.70 754.32,139.80"/>
    </edge>
    <edge id="1453" from="585" to="24" priority="-1">
        <lane id="1453_0" index="0" allow="pedestrian" speed="13.89" length="64.21" width="2.00" shape="554.77,777.39 561.65,713.55"/>
        <lane id="1453_1" index="1" disallow="pedestrian" speed="13.89" length="64.21" shape="557.35,777.67 564.24,713.83"/>
        <lane id="1453_2" index="2" disallow="pedestrian" speed="13.89" length="64.21" shape="560.54,778.01 567.42,714.17"/>
    </edge>
    <edge id="1457" from="585" to="1456" priority="-1">
        <lane id="1457_0" index="0" allow="pedestrian" speed="13.89" length="99.73" width="2.00" shape="570.72,782.33 643.01,851.03"/>
        <lane id="1457_1" index="1" disallow="pedestrian" speed="13.89" length="99.73" shape="568.92,784.21 641.22,852.91"/>
        <lane id="1457_2" index="2" disallow="pedestrian" speed="13.89" length="99.73" shape="566.72,786.53 639.01,855.23"/>
    </edge>
    <edge id="1464" from="180" to="1463" priority="-1">
        <lane id="1464_0" index="0" allow="pedestrian" speed="13.89" length="78.58" width="2.00" shape="228.90,709.11 202.86,783.25"/>
        <lane id="1464_1" index="1" disallow="pedestrian" speed="13.89" length="78.58" shape="226.45,708.25 200.41,782.39"/>
    </edge>
    <edge id="1468" from="1114" to="84" priority="-1">
        <lane id="1468_0" index="0" allow="pedestrian" speed="13.89" length="100.59" width="2.00" shape="88.09,576.06 111.48,673.89"/>
        <lane id="1468_1" index="1" disallow="pedestrian" speed="13.89" length="100.59" shape="85.57,576.66 108.96,674.50"/>
    </edge>
    <edge id="1474" from="1114" to="1473" priority="-1">
        <lane id="1474_0" index="0" allow="pedestrian" speed="13.89" length="75.70" width="2.00" shape="71.44,573.74 -1.85,554.80"/>
        <lane id="1474_1" index="1" disallow="pedestrian" speed="13.89" length="75.70" shape="72.09,571.23 -1.20,552.29"/>
        <lane id="1474_2" index="2" disallow="pedestrian" speed="13.89" length="75.70" shape="72.90,568.13 -0.40,549.19"/>
    </edge>
    <edge id="1594" from="438" to="1593" priority="-1">
        <lane id="1594_0" index="0" allow="pedestrian" speed="13.89" length="60.83" width="2.00" shape="184.43,215.73 141.46,172.69"/>
        <lane id="1594_1" index="1" disallow="pedestrian" speed="13.89" length="60.83" shape="186.27,213.89 143.30,170.85"/>
    </edge>
    <edge id="1706" from="1330" to="1705" priority="-1">
        <lane id="1706_0" index="0" allow="pedestrian" speed="13.89" length="107.05" width="2.00" shape="928.67,120.15 949.21,15.09"/>
        <lane id="1706_1" index="1" disallow="pedestrian" speed="13.89" length="107.05" shape="931.22,120.65 951.76,15.59"/>
        <lane id="1706_2" index="2" disallow="pedestrian" speed="13.89" length="107.05" shape="934.36,121.26 954.90,16.20"/>
    </edge>
    <edge id="1714" from="1330" to="1713" priority="-1">
        <lane id="1714_0" index="0" allow="pedestrian" speed="13.89" length="115.91" width="2.00" shape="947.20,136.97 988.25,245.36"/>
        <lane id="1714_1" index="1" disallow="pedestrian" speed="13.89" length="115.91" shape="944.77,137.89 985.82,246.28"/>
        <lane id="1714_2" index="2" disallow="pedestrian" speed="13.89" length="115.91" shape="941.78,139.02 982.83,247.41"/>
    </edge>
    <edge id="181" from="51" to="180" priority="-1">
        <lane id="181_0" index="0" allow="pedestrian" speed="13.89" length="66.25" width="2.00" shape="231.69,640.10 229.42,706.32"/>
        <lane id="181_1" index="1" disallow="pedestrian" speed="13.89" length="66.25" shape="229.09,640.01 226.83,706.23"/>
    </edge>
    <edge id="183" from="66" to="4" priority="-1">
        <lane id="183_0" index="0" allow="pedestrian" speed="13.89" length="116.97" width="2.00" shape="555.93,483.81 587.52,596.42"/>
        <lane id="183_1" index="1" disallow="pedestrian" speed="13.89" length="116.97" shape="553.43,484.51 585.02,597.13"/>
        <lane id="183_2" index="2" disallow="pedestrian" speed="13.89" length="116.97" shape="550.35,485.37 581.94,597.99"/>
    </edge>
    <edge id="189" from="66" to="188" priority="-1">
        <lane id="189_0" index="0" allow="pedestrian" speed="13.89" length="115.03" width="2.00" shape="553.06,466.26 662.04,429.45"/>
        <lane id="189_1" index="1" disallow="pedestrian" speed="13.89" length="115.03" shape="553.89,468.73 662.87,431.91"/>
        <lane id="189_2" index="2" disallow="pedestrian" speed="13.89" length="115.03" shape="554.91,471.76 663.90,434.94"/>
    </edge>
    <edge id="205" from="188" to="204" priority="-1">
        <lane id="205_0" index="0" allow="pedestrian" speed="13.89" length="93.84" width="2.00" shape="663.67,425.62 623.86,340.65"/>
        <lane id="205_1" index="1" disallow="pedestrian" speed="13.89" length="93.84" shape="666.03,424.52 626.21,339.55"/>
    </edge>
    <edge id="207" from="188" to="206" priority="-1">
        <lane id="207_0" index="0" allow="pedestrian" speed="13.89" length="87.36" width="2.00" shape="679.01,423.57 749.30,371.70"/>
        <lane id="207_1" index="1" disallow="pedestrian" speed="13.89" length="87.36" shape="680.55,425.66 750.84,373.79"/>
    </edge>
    <edge id="220" from="57" to="219" priority="-1">
        <lane id="220_0" index="0" allow="pedestrian" speed="13.89" length="99.57" width="2.00" shape="305.18,427.61 315.38,328.56"/>
        <lane id="220_1" index="1" disallow="pedestrian" speed="13.89" length="99.57" shape="307.77,427.88 317.96,328.83"/>
        <lane id="220_2" index="2" disallow="pedestrian" speed="13.89" length="99.57" shape="310.95,428.21 321.15,329.16"/>
    </edge>
    <edge id="223" from="204" to="222" priority="-1">
        <lane id="223_0" index="0" allow="pedestrian" speed="13.89" length="100.02" width="2.00" shape="614.65,328.07 574.24,236.58"/>
        <lane id="223_1" index="1" disallow="pedestrian" speed="13.89" length="100.02" shape="617.03,327.02 576.62,235.53"/>
        <lane id="223_2" index="2" disallow="pedestrian" speed="13.89" length="100.02" shape="619.96,325.73 579.55,234.24"/>
    </edge>
    <edge id="235" from="204" to="234" priority="-1">
        <lane id="235_0" index="0" allow="pedestrian" speed="13.89" length="99.44" width="2.00" shape="614.65,339.91 517.62,361.68"/>
        <lane id="235_1" index="1" disallow="pedestrian" speed="13.89" length="99.44" shape="614.08,337.38 517.05,359.14"/>
    </edge>
    <edge id="237" from="206" to="236" priority="-1">
        <lane id="237_0" index="0" allow="pedestrian" speed="13.89" length="88.32" width="2.00" shape="755.79,363.20 713.08,285.89"/>
        <lane id="237_1" index="1" disallow="pedestrian" speed="13.89" length="88.32" shape="758.06,361.94 715.35,284.64"/>
    </edge>
    <edge id="241" from="206" to="240" priority="-1">
        <lane id="241_0" index="0" allow="pedestrian" speed="13.89" length="111.31" width="2.00" shape="770.98,378.56 806.22,484.14"/>
        <lane id="241_1" index="1" disallow="pedestrian" speed="13.89" length="111.31" shape="768.51,379.38 803.76,484.96"/>
    </edge>
    <edge id="25" from="1" to="24" priority="-1">
        <lane id="25_0" index="0" allow="pedestrian" speed="13.89" length="63.59" width="2.00" shape="510.76,669.29 564.56,703.20"/>
        <lane id="25_1" index="1" disallow="pedestrian" speed="13.89" length="63.59" shape="509.38,671.49 563.18,705.40"/>
    </edge>
    <edge id="261" from="206" to="260" priority="-1">
        <lane id="261_0" index="0" allow="pedestrian" speed="13.89" length="75.68" width="2.00" shape="773.86,360.14 849.46,363.69"/>
        <lane id="261_1" index="1" disallow="pedestrian" speed="13.89" length="75.68" shape="773.74,362.74 849.33,366.29"/>
        <lane id="261_2" index="2" disallow="pedestrian" speed="13.89" length="75.68" shape="773.59,365.94 849.18,369.48"/>
    </edge>
    <edge id="270" from="219" to="269" priority="-1">
        <lane id="270_0" index="0" allow="pedestrian" speed="13.89" length="115.14" width="2.00" shape="311.56,325.32 196.57,319.65"/>
        <lane id="270_1" index="1" disallow="pedestrian" speed="13.89" length="115.14" shape="311.69,322.73 196.69,317.05"/>
        <lane id="270_2" index="2" disallow="pedestrian" speed="13.89" length="115.14" shape="311.85,319.53 196.85,313.85"/>
    </edge>
    <edge id="280" from="219" to="279" priority="-1">
        <lane id="280_0" index="0" allow="pedestrian" speed="13.89" length="114.05" width="2.00" shape="314.46,307.41 269.16,202.75"/>
        <lane id="280_1" index="1" disallow="pedestrian" speed="13.89" length="114.05" shape="316.85,306.37 271.54,201.71"/>
    </edge>
    <edge id="286" from="219" to="285" priority="-1">
        <lane id="286_0" index="0" allow="pedestrian" speed="13.89" length="79.93" width="2.00" shape="328.87,312.11 403.54,283.62"/>
        <lane id="286_1" index="1" disallow="pedestrian" speed="13.89" length="79.93" shape="329.80,314.54 404.47,286.05"/>
    </edge>
    <edge id="293" from="222" to="292" priority="-1">
        <lane id="293_0" index="0" allow="pedestrian" speed="13.89" length="115.51" width="2.00" shape="570.49,236.10 498.59,326.49"/>
        <lane id="293_1" index="1" disallow="pedestrian" speed="13.89" length="115.51" shape="568.46,234.48 496.55,324.88"/>
    </edge>
    <edge id="3" from="1" to="2" priority="-1">
        <lane id="3_0" index="0" allow="pedestrian" speed="13.89" length="123.37" width="2.00" shape="487.53,661.34 404.37,570.20"/>
        <lane id="3_1" index="1" disallow="pedestrian" speed="13.89" length="123.37" shape="489.45,659.58 406.29,568.45"/>
    </edge>
    <edge id="303" from="222" to="302" priority="-1">
        <lane id="303_0" index="0" allow="pedestrian" speed="13.89" length="115.92" width="2.00" shape="571.88,214.71 628.92,113.79"/>
        <lane id="303_1" index="1" disallow="pedestrian" speed="13.89" length="115.92" shape="574.14,215.98 631.18,115.07"/>
        <lane id="303_2" index="2" disallow="pedestrian" speed="13.89" length="115.92" shape="576.93,217.56 633.97,116.65"/>
    </edge>
    <edge id="304" from="234" to="285" priority="-1">
        <lane id="304_0" index="0" allow="pedestrian" speed="13.89" length="112.77" width="2.00" shape="505.39,362.06 414.79,294.91"/>
        <lane id="304_1" index="1" disallow="pedestrian" speed="13.89" length="112.77" shape="506.93,359.98 416.34,292.82"/>
        <lane id="304_2" index="2" disallow="pedestrian" speed="13.89" length="112.77" shape="508.84,357.40 418.24,290.25"/>
    </edge>
    <edge id="31" from="2" to="30" priority="-1">
        <lane id="31_0" index="0" allow="pedestrian" speed="13.89" length="104.83" width="2.00" shape="393.36,564.63 293.61,532.40"/>
        <lane id="31_1" index="1" disallow="pedestrian" speed="13.89" length="104.83" shape="394.16,562.15 294.41,529.93"/>
    </edge>
    <edge id="419" from="269" to="418" priority="-1">
        <lane id="419_0" index="0" allow="pedestrian" speed="13.89" length="62.94" width="2.00" shape="178.70,314.96 126.19,280.27"/>
        <lane id="419_1" index="1" disallow="pedestrian" speed="13.89" length="62.94" shape="180.14,312.79 127.63,278.10"/>
        <lane id="419_2" index="2" disallow="pedestrian" speed="13.89" length="62.94" shape="181.90,310.12 129.39,275.43"/>
    </edge>
    <edge id="433" from="269" to="432" priority="-1">
        <lane id="433_0" index="0" allow="pedestrian" speed="13.89" length="88.35" width="2.00" shape="193.96,322.71 212.57,409.08"/>
        <lane id="433_1" index="1" disallow="pedestrian" speed="13.89" length="88.35" shape="191.42,323.26 210.03,409.63"/>
    </edge>
    <edge id="439" from="279" to="438" priority="-1">
        <lane id="439_0" index="0" allow="pedestrian" speed="13.89" length="61.53" width="2.00" shape="263.84,201.79 206.70,224.62"/>
        <lane id="439_1" index="1" disallow="pedestrian" speed="13.89" length="61.53" shape="262.88,199.38 205.74,222.20"/>
        <lane id="439_2" index="2" disallow="pedestrian" speed="13.89" length="61.53" shape="261.69,196.40 204.55,219.23"/>
    </edge>
    <edge id="441" from="279" to="440" priority="-1">
        <lane id="441_0" index="0" allow="pedestrian" speed="13.89" length="68.68" width="2.00" shape="262.84,186.21 281.14,120.01"/>
        <lane id="441_1" index="1" disallow="pedestrian" speed="13.89" length="68.68" shape="265.35,186.90 283.64,120.70"/>
        <lane id="441_2" index="2" disallow="pedestrian" speed="13.89" length="68.68" shape="268.43,187.76 286.73,121.56"/>
    </edge>
    <edge id="45" from="2" to="44" priority="-1">
        <lane id="45_0" index="0" allow="pedestrian" speed="13.89" length="76.04" width="2.00" shape="399.53,554.92 426.74,483.90"/>
        <lane id="45_1" index="1" disallow="pedestrian" speed="13.89" length="76.04" shape="401.96,555.85 429.16,484.83"/>
        <lane id="45_2" index="2" disallow="pedestrian" speed="13.89" length="76.04" shape="404.95,556.99 432.15,485.98"/>
    </edge>
    <edge id="465" from="285" to="464" priority="-1">
        <lane id="465_0" index="0" allow="pedestrian" speed="13.89" length="85.31" width="2.00" shape="414.83,275.98 470.14,211.04"/>
        <lane id="465_1" index="1" disallow="pedestrian" speed="13.89" length="85.31" shape="416.81,277.66 472.12,212.72"/>
    </edge>
    <edge id="471" from="302" to="470" priority="-1">
        <lane id="471_0" index="0" allow="pedestrian" speed="13.89" length="61.79" width="2.00" shape="650.74,105.76 703.65,137.68"/>
        <lane id="471_1" index="1" disallow="pedestrian" speed="13.89" length="61.79" shape="649.40,107.98 702.31,139.91"/>
        <lane id="471_2" index="2" disallow="pedestrian" speed="13.89" length="61.79" shape="647.75,110.72 700.65,142.65"/>
    </edge>
    <edge id="473" from="302" to="472" priority="-1">
        <lane id="473_0" index="0" allow="pedestrian" speed="13.89" length="71.42" width="2.00" shape="634.12,98.47 641.49,27.43"/>
        <lane id="473_1" index="1" disallow="pedestrian" speed="13.89" length="71.42" shape="636.71,98.74 644.08,27.70"/>
        <lane id="473_2" index="2" disallow="pedestrian" speed="13.89" length="71.42" shape="639.89,99.07 647.26,28.03"/>
    </edge>
    <edge id="477" from="302" to="476" priority="-1">
        <lane id="477_0" index="0" allow="pedestrian" speed="13.89" length="68.86" width="2.00" shape="628.16,108.70 562.57,87.74"/>
        <lane id="477_1" index="1" disallow="pedestrian" speed="13.89" length="68.86" shape="628.95,106.22 563.36,85.26"/>
    </edge>
    <edge id="5" from="1" to="4" priority="-1">
        <lane id="5_0" index="0" allow="pedestrian" speed="13.89" length="88.53" width="2.00" shape="502.27,653.24 575.13,602.95"/>
        <lane id="5_1" index="1" disallow="pedestrian" speed="13.89" length="88.53" shape="503.75,655.38 576.61,605.09"/>
        <lane id="5_2" index="2" disallow="pedestrian" speed="13.89" length="88.53" shape="505.57,658.01 578.43,607.72"/>
    </edge>
    <edge id="50" from="30" to="49" priority="-1">
        <lane id="50_0" index="0" allow="pedestrian" speed="13.89" length="88.96" width="2.00" shape="270.96,525.25 195.13,478.73"/>
        <lane id="50_1" index="1" disallow="pedestrian" speed="13.89" length="88.96" shape="272.32,523.04 196.49,476.51"/>
        <lane id="50_2" index="2" disallow="pedestrian" speed="13.89" length="88.96" shape="273.99,520.31 198.17,473.78"/>
    </edge>
    <edge id="52" from="30" to="51" priority="-1">
        <lane id="52_0" index="0" allow="pedestrian" speed="13.89" length="95.07" width="2.00" shape="286.50,537.69 239.51,620.33"/>
        <lane id="52_1" index="1" disallow="pedestrian" speed="13.89" length="95.07" shape="284.24,536.40 237.25,619.04"/>
        <lane id="52_2" index="2" disallow="pedestrian" speed="13.89" length="95.07" shape="281.46,534.82 234.47,617.46"/>
    </edge>
    <edge id="58" from="30" to="57" priority="-1">
        <lane id="58_0" index="0" allow="pedestrian" speed="13.89" length="72.02" width="2.00" shape="280.80,513.94 301.97,445.10"/>
        <lane id="58_1" index="1" disallow="pedestrian" speed="13.89" length="72.02" shape="283.28,514.71 304.45,445.87"/>
        <lane id="58_2" index="2" disallow="pedestrian" speed="13.89" length="72.02" shape="286.34,515.65 307.51,446.81"/>
    </edge>
    <edge id="584" from="6" to="583" priority="-1">
        <lane id="584_0" index="0" allow="pedestrian" speed="13.89" length="81.88" width="2.00" shape="457.76,793.56 384.23,757.55"/>
        <lane id="584_1" index="1" disallow="pedestrian" speed="13.89" length="81.88" shape="458.90,791.23 385.37,755.21"/>
    </edge>
    <edge id="586" from="6" to="585" priority="-1">
        <lane id="586_0" index="0" allow="pedestrian" speed="13.89" length="76.48" width="2.00" shape="476.08,788.41 552.16,780.55"/>
        <lane id="586_1" index="1" disallow="pedestrian" speed="13.89" length="76.48" shape="476.35,790.99 552.42,783.13"/>
    </edge>
    <edge id="59" from="44" to="57" priority="-1">
        <lane id="59_0" index="0" allow="pedestrian" speed="13.89" length="110.01" width="2.00" shape="424.91,480.12 320.07,446.83"/>
        <lane id="59_1" index="1" disallow="pedestrian" speed="13.89" length="110.01" shape="425.70,477.64 320.85,444.35"/>
    </edge>
    <edge id="593" from="418" to="438" priority="-1">
        <lane id="593_0" index="0" allow="pedestrian" speed="13.89" length="68.64" width="2.00" shape="126.32,256.98 184.00,219.78"/>
        <lane id="593_1" index="1" disallow="pedestrian" speed="13.89" length="68.64" shape="127.73,259.16 185.41,221.96"/>
        <lane id="593_2" index="2" disallow="pedestrian" speed="13.89" length="68.64" shape="129.47,261.85 187.14,224.65"/>
    </edge>
    <edge id="599" from="418" to="598" priority="-1">
        <lane id="599_0" index="0" allow="pedestrian" speed="13.89" length="120.67" width="2.00" shape="119.25,282.06 35.43,368.86"/>
        <lane id="599_1" index="1" disallow="pedestrian" speed="13.89" length="120.67" shape="117.38,280.25 33.56,367.05"/>
        <lane id="599_2" index="2" disallow="pedestrian" speed="13.89" length="120.67" shape="115.08,278.03 31.26,364.83"/>
    </edge>
    <edge id="609" from="418" to="608" priority="-1">
        <lane id="609_0" index="0" allow="pedestrian" speed="13.89" length="109.99" width="2.00" shape="107.72,268.03 3.99,231.45"/>
        <lane id="609_1" index="1" disallow="pedestrian" speed="13.89" length="109.99" shape="108.59,265.58 4.86,229.00"/>
    </edge>
    <edge id="610" from="432" to="57" priority="-1">
        <lane id="610_0" index="0" allow="pedestrian" speed="13.89" length="83.88" width="2.00" shape="219.78,412.61 301.82,430.06"/>
        <lane id="610_1" index="1" disallow="pedestrian" speed="13.89" length="83.88" shape="219.23,415.16 301.28,432.60"/>
        <lane id="610_2" index="2" disallow="pedestrian" speed="13.89" length="83.88" shape="218.57,418.29 300.61,435.73"/>
    </edge>
    <edge id="628" from="432" to="627" priority="-1">
        <lane id="628_0" index="0" allow="pedestrian" speed="13.89" length="85.24" width="2.00" shape="208.08,428.33 136.41,474.47"/>
        <lane id="628_1" index="1" disallow="pedestrian" speed="13.89" length="85.24" shape="206.68,426.15 135.00,472.28"/>
        <lane id="628_2" index="2" disallow="pedestrian" speed="13.89" length="85.24" shape="204.95,423.45 133.27,469.59"/>
    </edge>
    <edge id="67" from="44" to="66" priority="-1">
        <lane id="67_0" index="0" allow="pedestrian" speed="13.89" length="90.89" width="2.00" shape="441.76,475.01 532.61,472.56"/>
        <lane id="67_1" index="1" disallow="pedestrian" speed="13.89" length="90.89" shape="441.83,477.61 532.68,475.16"/>
    </edge>
    <edge id="7" from="1" to="6" priority="-1">
        <lane id="7_0" index="0" allow="pedestrian" speed="13.89" length="112.69" width="2.00" shape="499.19,675.73 473.47,785.44"/>
        <lane id="7_1" index="1" disallow="pedestrian" speed="13.89" length="112.69" shape="496.66,675.13 470.94,784.85"/>
    </edge>
    <edge id="73" from="51" to="72" priority="-1">
        <lane id="73_0" index="0" allow="pedestrian" speed="13.89" length="88.78" width="2.00" shape="242.43,625.49 319.17,670.15"/>
        <lane id="73_1" index="1" disallow="pedestrian" speed="13.89" length="88.78" shape="241.12,627.74 317.86,672.39"/>
        <lane id="73_2" index="2" disallow="pedestrian" speed="13.89" length="88.78" shape="239.51,630.50 316.25,675.16"/>
    </edge>
    <edge id="736" from="440" to="735" priority="-1">
        <lane id="736_0" index="0" allow="pedestrian" speed="13.89" length="88.11" width="2.00" shape="303.41,113.04 371.14,169.40"/>
        <lane id="736_1" index="1" disallow="pedestrian" speed="13.89" length="88.11" shape="301.75,115.03 369.47,171.40"/>
        <lane id="736_2" index="2" disallow="pedestrian" speed="13.89" length="88.11" shape="299.70,117.49 367.42,173.86"/>
    </edge>
    <edge id="740" from="440" to="739" priority="-1">
        <lane id="740_0" index="0" allow="pedestrian" speed="13.89" length="95.50" width="2.00" shape="277.85,111.60 201.97,53.62"/>
        <lane id="740_1" index="1" disallow="pedestrian" speed="13.89" length="95.50" shape="279.43,109.53 203.55,51.55"/>
        <lane id="740_2" index="2" disallow="pedestrian" speed="13.89" length="95.50" shape="281.37,106.99 205.49,49.01"/>
    </edge>
    <edge id="742" from="440" to="741" priority="-1">
        <lane id="742_0" index="0" allow="pedestrian" speed="13.89" length="80.70" width="2.00" shape="290.55,98.61 313.08,21.12"/>
        <lane id="742_1" index="1" disallow="pedestrian" speed="13.89" length="80.70" shape="293.05,99.34 315.57,21.84"/>
    </edge>
    <edge id="743" from="464" to="735" priority="-1">
        <lane id="743_0" index="0" allow="pedestrian" speed="13.89" length="96.06" width="2.00" shape="468.98,207.41 375.71,184.39"/>
        <lane id="743_1" index="1" disallow="pedestrian" speed="13.89" length="96.06" shape="469.60,204.89 376.34,181.86"/>
        <lane id="743_2" index="2" disallow="pedestrian" speed="13.89" length="96.06" shape="470.37,201.78 377.10,178.76"/>
    </edge>
    <edge id="767" from="464" to="766" priority="-1">
        <lane id="767_0" index="0" allow="pedestrian" speed="13.89" length="77.01" width="2.00" shape="477.62,194.30 472.58,117.45"/>
        <lane id="767_1" index="1" disallow="pedestrian" speed="13.89" length="77.01" shape="480.22,194.13 475.17,117.28"/>
    </edge>
    <edge id="85" from="51" to="84" priority="-1">
        <lane id="85_0" index="0" allow="pedestrian" speed="13.89" length="112.90" width="2.00" shape="220.14,637.45 117.77,685.08"/>
        <lane id="85_1" index="1" disallow="pedestrian" speed="13.89" length="112.90" shape="219.04,635.09 116.68,682.73"/>
        <lane id="85_2" index="2" disallow="pedestrian" speed="13.89" length="112.90" shape="217.69,632.19 115.33,679.83"/>
    </edge>
    <edge id="872" from="476" to="766" priority="-1">
        <lane id="872_0" index="0" allow="pedestrian" speed="13.89" length="68.65" width="2.00" shape="549.74,87.98 486.07,113.64"/>
        <lane id="872_1" index="1" disallow="pedestrian" speed="13.89" length="68.65" shape="548.77,85.57 485.10,111.23"/>
    </edge>
    <edge id="878" from="476" to="877" priority="-1">
        <lane id="878_0" index="0" allow="pedestrian" speed="13.89" length="80.25" width="2.00" shape="546.86,73.31 510.21,1.92"/>
        <lane id="878_1" index="1" disallow="pedestrian" speed="13.89" length="80.25" shape="549.17,72.12 512.53,0.73"/>
    </edge>
    <edge id="879" from="236" to="470" priority="-1">
        <lane id="879_0" index="0" allow="pedestrian" speed="13.89" length="113.89" width="2.00" shape="707.90,266.84 697.90,153.39"/>
        <lane id="879_1" index="1" disallow="pedestrian" speed="13.89" length="113.89" shape="710.49,266.62 700.49,153.16"/>
    </edge>
    <edge id="887" from="236" to="886" priority="-1">
        <lane id="887_0" index="0" allow="pedestrian" speed="13.89" length="115.15" width="2.00" shape="722.86,267.77 826.87,218.37"/>
        <lane id="887_1" index="1" disallow="pedestrian" speed="13.89" length="115.15" shape="723.98,270.12 827.99,220.71"/>
    </edge>
    <edge id="891" from="583" to="72" priority="-1">
        <lane id="891_0" index="0" allow="pedestrian" speed="13.89" length="84.80" width="2.00" shape="366.15,748.41 311.99,683.16"/>
        <lane id="891_1" index="1" disallow="pedestrian" speed="13.89" length="84.80" shape="368.15,746.75 313.99,681.50"/>
        <lane id="891_2" index="2" disallow="pedestrian" speed="13.89" length="84.80" shape="370.61,744.70 316.45,679.46"/>
    </edge>
    <edge id="895" from="583" to="894" priority="-1">
        <lane id="895_0" index="0" allow="pedestrian" speed="13.89" length="87.58" width="2.00" shape="380.36,759.09 349.97,841.24"/>
        <lane id="895_1" index="1" disallow="pedestrian" speed="13.89" length="87.58" shape="377.92,758.19 347.53,840.34"/>
        <lane id="895_2" index="2" disallow="pedestrian" speed="13.89" length="87.58" shape="374.92,757.08 344.53,839.23"/>
    </edge>

    <tlLogic id="1" type="static" programID="0" offset="0">
        <phase duration="33" state="gGgrrrgGgrrrrrGrG"/>
        <phase duration="5"  state="gGgrrrgGgrrrrrrrr"/>
        <phase duration="3"  state="yyyrrryyyrrrrrrrr"/>
        <phase duration="32" state="rrrgGgrrrgGGgGrGr"/>
        <phase duration="5"  state="rrrgGgrrrgGGgrrrr"/>
        <phase duration="3"  state="rrryygrrryyygrrrr"/>
        <phase duration="6"  state="rrrrrGrrrrrrGrrrr"/>
        <phase duration="3"  state="rrrrryrrrrrryrrrr"/>
    </tlLogic>
    <tlLogic id="1114" type="static" programID="0" offset="0">
        <phase duration="33" state="gGGGgrrrrG"/>
        <phase duration="5"  state="gGGGgrrrrr"/>
        <phase duration="3"  state="yyyGgrrrrr"/>
        <phase duration="6"  state="rrrGGrrrrr"/>
        <phase duration="3"  state="rrryyrrrrr"/>
        <phase duration="32" state="rrrrrggGGr"/>
        <phase duration="5"  state="rrrrrggrrr"/>
        <phase duration="3"  state="rrrrryyrrr"/>
    </tlLogic>
    <tlLogic id="1330" type="static" programID="0" offset="0">
        <phase duration="33" state="gGGGGggrrrrr"/>
        <phase duration="3"  state="gyyyyggrrrrr"/>
        <phase duration="6"  state="grrrrGGrrrrr"/>
        <phase duration="3"  state="yrrrryyrrrrr"/>
        <phase duration="27" state="rrrrrrrGgGrr"/>
        <phase duration="5"  state="rrrrrrrGgrrr"/>
        <phase duration="3"  state="rrrrrrryyrrr"/>
        <phase duration="5"  state="rrrrrrrrrGGG"/>
        <phase duration="5"  state="rrrrrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="188" type="static" programID="0" offset="0">
        <phase duration="37" state="GGgrrrgGrGr"/>
        <phase duration="5"  state="GGgrrrgGrrr"/>
        <phase duration="3"  state="yyyrrryyrrr"/>
        <phase duration="37" state="rrrgggrrGrG"/>
        <phase duration="5"  state="rrrgggrrrrr"/>
        <phase duration="3"  state="rrryyyrrrrr"/>
    </tlLogic>
    <tlLogic id="206" type="static" programID="0" offset="0">
        <phase duration="33" state="gGgrrrrgGgrrrrrGrG"/>
        <phase duration="5"  state="gGgrrrrgGgrrrrrrrr"/>
        <phase duration="3"  state="yygrrrryygrrrrrrrr"/>
        <phase duration="6"  state="rrGrrrrrrGrrrrrrrr"/>
        <phase duration="3"  state="rryrrrrrryrrrrrrrr"/>
        <phase duration="32" state="rrrgGGgrrrgGGgGrGr"/>
        <phase duration="5"  state="rrrgGGgrrrgGGgrrrr"/>
        <phase duration="3"  state="rrryyyyrrryyyyrrrr"/>
    </tlLogic>
    <tlLogic id="219" type="static" programID="0" offset="0">
        <phase duration="28" state="gGGgrrrgGgrrrrGrG"/>
        <phase duration="5"  state="gGGgrrrgGgrrrrrrr"/>
        <phase duration="3"  state="yyygrrryygrrrrrrr"/>
        <phase duration="6"  state="rrrGrrrrrGrrrrrrr"/>
        <phase duration="3"  state="rrryrrrrryrrrrrrr"/>
        <phase duration="28" state="rrrrgGgrrrgGgGrGr"/>
        <phase duration="5"  state="rrrrgGgrrrgGgrrrr"/>
        <phase duration="3"  state="rrrryygrrryygrrrr"/>
        <phase duration="6"  state="rrrrrrGrrrrrGrrrr"/>
        <phase duration="3"  state="rrrrrryrrrrryrrrr"/>
    </tlLogic>
    <tlLogic id="222" type="static" programID="0" offset="0">
        <phase duration="37" state="rrgGGGgGrr"/>
        <phase duration="5"  state="rrgGGGgrrr"/>
        <phase duration="3"  state="rryyyyyrrr"/>
        <phase duration="37" state="ggrrrrrrGG"/>
        <phase duration="5"  state="ggrrrrrrrr"/>
        <phase duration="3"  state="yyrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="269" type="static" programID="0" offset="0">
        <phase duration="37" state="rrrgGGGGgGrr"/>
        <phase duration="5"  state="rrrgGGGGgrrr"/>
        <phase duration="3"  state="rrryyyyyyrrr"/>
        <phase duration="37" state="gggrrrrrrrGG"/>
        <phase duration="5"  state="gggrrrrrrrrr"/>
        <phase duration="3"  state="yyyrrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="30" type="static" programID="0" offset="0">
        <phase duration="37" state="rrrrgGGgrrrgGGgGrGr"/>
        <phase duration="5"  state="rrrrgGGgrrrgGGgrrrr"/>
        <phase duration="3"  state="rrrryyyyrrryyyyrrrr"/>
        <phase duration="37" state="gGGgrrrrgGgrrrrrGrG"/>
        <phase duration="5"  state="gGGgrrrrgGgrrrrrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="302" type="static" programID="0" offset="0">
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
    <tlLogic id="418" type="static" programID="0" offset="0">
        <phase duration="33" state="gGgrrrrgGgrrrrrGrG"/>
        <phase duration="5"  state="gGgrrrrgGgrrrrrrrr"/>
        <phase duration="3"  state="yygrrrryygrrrrrrrr"/>
        <phase duration="6"  state="rrGrrrrrrGrrrrrrrr"/>
        <phase duration="3"  state="rryrrrrrryrrrrrrrr"/>
        <phase duration="32" state="rrrgGGgrrrgGGgGrGr"/>
        <phase duration="5"  state="rrrgGGgrrrgGGgrrrr"/>
        <phase duration="3"  state="rrryyyyrrryyyyrrrr"/>
    </tlLogic>
    <tlLogic id="438" type="static" programID="0" offset="0">
        <phase duration="33" state="GgrrgGrGr"/>
        <phase duration="5"  state="GgrrgGrrr"/>
        <phase duration="3"  state="Ggrryyrrr"/>
        <phase duration="6"  state="GGrrrrrrr"/>
        <phase duration="3"  state="yyrrrrrrr"/>
        <phase duration="32" state="rrggrrGrG"/>
        <phase duration="5"  state="rrggrrrrr"/>
        <phase duration="3"  state="rryyrrrrr"/>
    </tlLogic>
    <tlLogic id="440" type="static" programID="0" offset="0">
        <phase duration="33" state="rrrrgGgrrrrgGgGrGr"/>
        <phase duration="5"  state="rrrrgGgrrrrgGgrrrr"/>
        <phase duration="3"  state="rrrryygrrrryygrrrr"/>
        <phase duration="6"  state="rrrrrrGrrrrrrGrrrr"/>
        <phase duration="3"  state="rrrrrryrrrrrryrrrr"/>
        <phase duration="32" state="gGGgrrrgGGgrrrrGrG"/>
        <phase duration="5"  state="gGGgrrrgGGgrrrrrrr"/>
        <phase duration="3"  state="yyyyrrryyyyrrrrrrr"/>
    </tlLogic>
    <tlLogic id="476" type="static" programID="0" offset="0">
        <phase duration="37" state="GgrrgGrGr"/>
        <phase duration="5"  state="GgrrgGrrr"/>
        <phase duration="3"  state="yyrryyrrr"/>
        <phase duration="37" state="rrggrrGrG"/>
        <phase duration="5"  state="rrggrrrrr"/>
        <phase duration="3"  state="rryyrrrrr"/>
    </tlLogic>
    <tlLogic id="51" type="static" programID="0" offset="0">
        <phase duration="23" state="rrrrgGgrrrGGgGrrr"/>
        <phase duration="5"  state="rrrrgGgrrrGGgrrrr"/>
        <phase duration="3"  state="rrrryygrrryygrrrr"/>
        <phase duration="6"  state="rrrrrrGrrrrrGrrrr"/>
        <phase duration="3"  state="rrrrrryrrrrryrrrr"/>
        <phase duration="23" state="gGGgrrrGGgrrrrrrG"/>
        <phase duration="5"  state="gGGgrrrGGgrrrrrrr"/>
        <phase duration="3"  state="yyygrrryygrrrrrrr"/>
        <phase duration="6"  state="rrrGrrrrrGrrrrrrr"/>
        <phase duration="3"  state="rrryrrrrryrrrrrrr"/>
        <phase duration="5"  state="rrrrrrrrrrrrrGGGG"/>
        <phase duration="5"  state="rrrrrrrrrrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="57" type="static" programID="0" offset="0">
        <phase duration="33" state="gGgrrrrgGgrrrrrGrG"/>
        <phase duration="5"  state="gGgrrrrgGgrrrrrrrr"/>
        <phase duration="3"  state="yygrrrryygrrrrrrrr"/>
        <phase duration="6"  state="rrGrrrrrrGrrrrrrrr"/>
        <phase duration="3"  state="rryrrrrrryrrrrrrrr"/>
        <phase duration="32" state="rrrgGGgrrrgGGgGrGr"/>
        <phase duration="5"  state="rrrgGGgrrrgGGgrrrr"/>
        <phase duration="3"  state="rrryyyyrrryyyyrrrr"/>
    </tlLogic>
    <tlLogic id="583" type="static" programID="0" offset="0">
        <phase duration="33" state="gGGGgrrrrrG"/>
        <phase duration="5"  state="gGGGgrrrrrr"/>
        <phase duration="3"  state="yyyGgrrrrrr"/>
        <phase duration="6"  state="rrrGGrrrrrr"/>
        <phase duration="3"  state="rrryyrrrrrr"/>
        <phase duration="32" state="rrrrrgggGGr"/>
        <phase duration="5"  state="rrrrrgggrrr"/>
        <phase duration="3"  state="rrrrryyyrrr"/>
    </tlLogic>
    <tlLogic id="627" type="static" programID="0" offset="0">
        <phase duration="37" state="GGgrrgGGrGr"/>
        <phase duration="5"  state="GGgrrgGGrrr"/>
        <phase duration="3"  state="yyyrryyyrrr"/>
        <phase duration="37" state="rrrggrrrGrG"/>
        <phase duration="5"  state="rrrggrrrrrr"/>
        <phase duration="3"  state="rrryyrrrrrr"/>
    </tlLogic>
    <tlLogic id="886" type="static" programID="0" offset="0">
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

    <junction id="1" type="traffic_light" x="497.22" y="665.72" incLanes="-25_0 -25_1 -5_0 -5_1 -5_2 -3_0 -3_1 -7_0 -7_1 :1_w1_0 :1_w2_0 :1_w3_0 :1_w0_0" intLanes=":1_13_0 :1_1_0 :1_14_0 :1_15_0 :1_4_0 :1_16_0 :1_17_0 :1_7_0 :1_18_0 :1_19_0 :1_10_0 :1_10_1 :1_20_0 :1_c0_0 :1_c1_0 :1_c2_0 :1_c3_0" shape="505.75,677.24 511.30,668.44 510.54,667.73 510.44,667.36 510.52,666.99 510.79,666.62 511.25,666.24 501.71,652.42 499.87,653.62 498.29,654.51 496.96,655.09 495.88,655.37 495.05,655.34 494.48,655.00 486.79,662.01 488.20,663.77 489.26,665.60 489.97,667.50 490.34,669.46 490.36,671.49 490.04,673.58 500.16,675.96 500.99,675.23 501.79,675.30 502.85,675.66 504.17,676.31">
        <request index="0"  response="10010000000000000" foes="10010000100010000" cont="1"/>
        <request index="1"  response="01011001000100000" foes="01011111100110000" cont="0"/>
        <request index="2"  response="00111000010100000" foes="00111110010110000" cont="1"/>
        <request index="3"  response="00110000010000000" foes="00111000010000000" cont="1"/>
        <request index="4"  response="10100000110000111" foes="10101000110000111" cont="0"/>
        <request index="5"  response="01100111110000110" foes="01100111110000110" cont="1"/>
        <request index="6"  response="01100000000000000" foes="01100110000000000" cont="1"/>
        <request index="7"  response="01011000000101000" foes="01011110000111100" cont="0"/>
        <request index="8"  response="11001000000100011" foes="11001110000110011" cont="1"/>
        <request index="9"  response="11000000000000010" foes="11000000000100010" cont="1"/>
        <request index="10" response="10100000111000110" foes="10100000111100110" cont="0"/>
        <request index="11" response="10100000111000110" foes="10100000111100110" cont="0"/>
        <request index="12" response="10010000110011110" foes="10010000110011110" cont="1"/>
        <request index="13" response="00000000000000000" foes="00001000010001111" cont="0"/>
        <request index="14" response="00000000000000000" foes="00000110001111100" cont="0"/>
        <request index="15" response="00000000000000000" foes="00000001111100010" cont="0"/>
        <request index="16" response="00000000000000000" foes="00001111100010001" cont="0"/>
    </junction>
    <junction id="1004" type="dead_end" x="131.70" y="500.34" incLanes="1005_0 1005_1 1005_2" intLanes="" shape="131.70,500.34 135.32,507.92 131.70,500.34"/>
    <junction id="1114" type="traffic_light" x="82.05" y="568.84" incLanes="-1468_0 -1468_1 -1468_2 1115_0 1115_1 1115_2 -1474_0 -1474_1 :1114_w1_0 :1114_w2_0 :1114_w0_0" intLanes=":1114_7_0 :1114_1_0 :1114_1_1 :1114_3_0 :1114_8_0 :1114_9_0 :1114_10_0 :1114_c0_0 :1114_c1_0 :1114_c2_0" shape="75.84,578.99 89.07,575.83 88.94,572.77 89.40,571.71 90.10,570.67 90.94,569.45 91.85,567.81 76.70,560.57 76.17,561.28 75.85,561.49 75.47,561.60 75.06,561.62 74.60,561.54 71.19,574.71 73.43,575.63 74.29,576.28 74.97,577.06 75.49,577.96">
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
    <junction id="1116" type="dead_end" x="25.52" y="396.41" incLanes="1117_0 1117_1 1117_2" intLanes="" shape="25.52,396.41 20.64,403.25 25.52,396.41"/>
    <junction id="1330" type="traffic_light" x="935.09" y="125.88" incLanes="-1714_0 -1714_1 -1714_2 -1706_0 -1706_1 -1706_2 1331_0 1331_1 :1330_w1_0 :1330_w2_0 :1330_w0_0" intLanes=":1330_9_0 :1330_1_0 :1330_1_1 :1330_10_0 :1330_10_1 :1330_5_0 :1330_5_1 :1330_7_0 :1330_11_0 :1330_c0_0 :1330_c1_0 :1330_c2_0" shape="932.43,142.56 948.14,136.61 946.89,133.82 945.71,131.75 944.72,130.02 944.06,128.26 943.83,126.11 944.18,123.18 927.69,119.96 927.07,122.92 926.46,125.12 925.69,126.86 924.61,128.42 923.06,130.11 920.89,132.22 930.27,142.07 931.15,141.51 931.53,141.50 931.87,141.68 932.17,142.03">
        <request index="0"  response="101001100000" foes="101001100000" cont="1"/>
        <request index="1"  response="011100000000" foes="011111100000" cont="0"/>
        <request index="2"  response="011100000000" foes="011111100000" cont="0"/>
        <request index="3"  response="011000000000" foes="011100000000" cont="1"/>
        <request index="4"  response="011100000000" foes="011100000000" cont="1"/>
        <request index="5"  response="110100000110" foes="110100000111" cont="0"/>
        <request index="6"  response="110100000110" foes="110100000111" cont="0"/>
        <request index="7"  response="110000000110" foes="110000000110" cont="0"/>
        <request index="8"  response="101001111110" foes="101001111110" cont="1"/>
        <request index="9"  response="000000000000" foes="000100011111" cont="0"/>
        <request index="10" response="000000000000" foes="000011111110" cont="0"/>
        <request index="11" response="000000000000" foes="000111100001" cont="0"/>
    </junction>
    <junction id="1332" type="dead_end" x="863.73" y="322.91" incLanes="1333_0 1333_1" intLanes="" shape="863.73,322.91 868.80,321.74 863.73,322.91"/>
    <junction id="1346" type="dead_end" x="755.41" y="138.63" incLanes="1347_0 1347_1" intLanes="" shape="755.41,138.63 751.86,142.43 755.41,138.63"/>
    <junction id="1456" type="dead_end" x="637.91" y="856.39" incLanes="1457_0 1457_1 1457_2" intLanes="" shape="637.91,856.39 643.70,850.30 637.91,856.39"/>
    <junction id="1463" type="dead_end" x="198.90" y="781.86" incLanes="1464_0 1464_1" intLanes="" shape="198.90,781.86 203.81,783.58 198.90,781.86"/>
    <junction id="1473" type="dead_end" x="0.00" y="547.64" incLanes="1474_0 1474_1 1474_2" intLanes="" shape="0.00,547.64 -2.10,555.77 0.00,547.64"/>
    <junction id="1593" type="dead_end" x="144.43" y="169.72" incLanes="1594_0 1594_1" intLanes="" shape="144.43,169.72 140.75,173.39 144.43,169.72"/>
    <junction id="1705" type="dead_end" x="956.47" y="16.51" incLanes="1706_0 1706_1 1706_2" intLanes="" shape="956.47,16.51 948.23,14.90 956.47,16.51"/>
    <junction id="1713" type="dead_end" x="981.33" y="247.98" incLanes="1714_0 1714_1 1714_2" intLanes="" shape="981.33,247.98 989.19,245.01 981.33,247.98"/>
    <junction id="180" type="priority_stop" x="225.20" y="706.97" incLanes="181_0 181_1 -1464_0 -1464_1 :180_w1_0" intLanes=":180_0_0 :180_1_0 :180_c0_0" shape="230.42,706.35 220.03,706.00 229.84,709.44 230.21,708.33 230.31,707.93 230.37,707.52 230.40,707.02">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="000" foes="100" cont="0"/>
        <request index="2" response="011" foes="011" cont="0"/>
    </junction>
    <junction id="188" type="traffic_light" x="672.16" y="433.84" incLanes="-207_0 -207_1 -207_2 -205_0 -205_1 -205_2 189_0 189_1 189_2 :188_w1_0 :188_w2_0 :188_w0_0" intLanes=":188_0_0 :188_0_1 :188_8_0 :188_9_0 :188_10_0 :188_10_1 :188_11_0 :188_7_0 :188_c0_0 :188_c1_0 :188_c2_0" shape="686.49,433.71 678.41,422.76 677.33,423.02 676.77,422.74 676.22,422.19 675.65,421.37 675.08,420.28 662.77,426.05 663.03,427.13 662.93,427.57 662.68,427.94 662.28,428.25 661.72,428.50 667.10,444.42 671.56,442.85 674.81,441.53 677.39,440.20 679.83,438.62 682.69,436.54">
        <request index="0"  response="10100010000" foes="10100110000" cont="0"/>
        <request index="1"  response="10100110000" foes="10100110000" cont="0"/>
        <request index="2"  response="01111110000" foes="01111110000" cont="1"/>
        <request index="3"  response="01110000000" foes="01110000000" cont="1"/>
        <request index="4"  response="11010000111" foes="11010000111" cont="1"/>
        <request index="5"  response="11010000111" foes="11010000111" cont="1"/>
        <request index="6"  response="11000000000" foes="11000000100" cont="1"/>
        <request index="7"  response="10100111000" foes="10100111100" cont="0"/>
        <request index="8"  response="00000000000" foes="00010001111" cont="0"/>
        <request index="9"  response="00000000000" foes="00001111100" cont="0"/>
        <request index="10" response="00000000000" foes="00011110011" cont="0"/>
    </junction>
    <junction id="2" type="priority_stop" x="404.10" y="563.68" incLanes="3_0 3_1 -45_0 -45_1 -31_0 -31_1 :2_w1_0 :2_w2_0 :2_w0_0" intLanes=":2_0_0 :2_6_0 :2_2_0 :2_3_0 :2_7_0 :2_5_0 :2_c0_0 :2_c1_0 :2_c2_0" shape="403.63,570.88 411.31,563.87 410.77,562.79 410.70,562.09 410.77,561.30 410.97,560.41 411.30,559.42 398.60,554.56 398.05,555.43 397.69,555.68 397.27,555.80 396.79,555.80 396.25,555.68 393.06,565.58 395.52,566.30 397.41,566.79 398.96,567.27 400.37,567.97 401.85,569.10">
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
    <junction id="204" type="priority_stop" x="625.04" y="333.28" incLanes="205_0 205_1 -223_0 -223_1 -235_0 -235_1 :204_w1_0 :204_w2_0 :204_w0_0" intLanes=":204_7_0 :204_1_0 :204_2_0 :204_2_1 :204_8_0 :204_5_0 :204_6_0 :204_c0_0 :204_c1_0 :204_c2_0" shape="622.95,341.08 635.27,335.31 633.68,332.47 632.15,330.59 630.66,329.17 629.19,327.75 627.70,325.85 626.18,322.98 613.74,328.48 613.97,329.54 613.85,329.96 613.59,330.30 613.17,330.56 612.59,330.74 614.87,340.89 617.10,340.45 618.98,340.19 620.51,340.13 621.68,340.25 622.49,340.57">
        <request index="0" response="1000000000" foes="1010010000" cont="1"/>
        <request index="1" response="0000000000" foes="0111010000" cont="0"/>
        <request index="2" response="0000000000" foes="0111000000" cont="0"/>
        <request index="3" response="0000000000" foes="0111000000" cont="0"/>
        <request index="4" response="1000000011" foes="1101000011" cont="1"/>
        <request index="5" response="0100000000" foes="1100000000" cont="0"/>
        <request index="6" response="0010011110" foes="1010011110" cont="0"/>
        <request index="7" response="0000001111" foes="0001001111" cont="0"/>
        <request index="8" response="0000011110" foes="0000111110" cont="0"/>
        <request index="9" response="0001100000" foes="0001110001" cont="0"/>
    </junction>
    <junction id="206" type="traffic_light" x="762.70" y="367.03" incLanes="-241_0 -241_1 -241_2 -261_0 -261_1 -261_2 -237_0 -237_1 -237_2 207_0 207_1 :206_w1_0 :206_w2_0 :206_w3_0 :206_w0_0" intLanes=":206_14_0 :206_1_0 :206_15_0 :206_16_0 :206_4_0 :206_4_1 :206_17_0 :206_18_0 :206_8_0 :206_19_0 :206_20_0 :206_11_0 :206_11_1 :206_21_0 :206_c0_0 :206_c1_0 :206_c2_0 :206_c3_0" shape="759.02,382.55 771.92,378.24 771.70,376.91 771.82,376.46 772.10,376.14 772.53,375.97 773.12,375.93 773.91,359.15 770.40,358.79 769.07,358.49 768.03,358.11 767.28,357.65 766.82,357.11 754.91,363.68 754.68,365.32 753.88,366.42 752.61,367.72 750.89,369.21 748.71,370.89 756.78,381.84 757.75,381.39 758.15,381.42 758.49,381.62 758.79,382.00">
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
    <junction id="219" type="traffic_light" x="323.85" y="318.52" incLanes="-286_0 -286_1 -280_0 -280_1 -270_0 -270_1 -270_2 220_0 220_1 220_2 :219_w1_0 :219_w2_0 :219_w3_0 :219_w0_0" intLanes=":219_13_0 :219_1_0 :219_1_1 :219_14_0 :219_15_0 :219_5_0 :219_16_0 :219_17_0 :219_8_0 :219_18_0 :219_19_0 :219_11_0 :219_20_0 :219_c0_0 :219_c1_0 :219_c2_0 :219_c3_0" shape="332.22,320.89 328.51,311.17 327.08,310.66 326.22,309.66 325.27,308.16 324.23,306.16 323.09,303.67 313.55,307.80 313.76,308.81 313.64,309.16 313.36,309.39 312.93,309.52 312.34,309.54 311.51,326.32 313.20,326.63 313.77,326.93 314.15,327.34 314.36,327.85 314.38,328.46 327.91,329.86 328.25,327.49 328.74,325.47 329.38,323.81 330.17,322.49 331.12,321.51">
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
    <junction id="222" type="traffic_light" x="576.05" y="222.36" incLanes="223_0 223_1 223_2 -303_0 -303_1 -293_0 -293_1 -293_2 :222_w1_0 :222_w2_0 :222_w0_0" intLanes=":222_7_0 :222_8_0 :222_9_0 :222_3_0 :222_4_0 :222_4_1 :222_10_0 :222_c0_0 :222_c1_0 :222_c2_0" shape="573.33,236.98 585.77,231.49 584.60,228.74 583.71,226.38 583.08,224.42 582.73,222.86 582.65,221.68 582.85,220.91 571.01,214.21 569.12,217.42 567.61,219.71 566.24,221.52 564.78,223.27 562.99,225.37 560.63,228.25 571.27,236.72 572.05,236.05 572.41,236.00 572.74,236.14 573.04,236.47">
        <request index="0" response="1010001000" foes="1010001000" cont="1"/>
        <request index="1" response="0111111000" foes="0111111000" cont="1"/>
        <request index="2" response="0110000000" foes="0111000000" cont="1"/>
        <request index="3" response="1100000011" foes="1101000011" cont="0"/>
        <request index="4" response="1100000000" foes="1100000010" cont="0"/>
        <request index="5" response="1100000010" foes="1100000010" cont="0"/>
        <request index="6" response="1010001110" foes="1010001110" cont="1"/>
        <request index="7" response="0000000000" foes="0001000111" cont="0"/>
        <request index="8" response="0000000000" foes="0000111110" cont="0"/>
        <request index="9" response="0000000000" foes="0001111001" cont="0"/>
    </junction>
    <junction id="234" type="priority_stop" x="512.91" y="358.43" incLanes="235_0 235_1 -304_0 -304_1 :234_w1_0" intLanes=":234_0_0 :234_0_1 :234_3_0 :234_c0_0" shape="517.83,362.65 515.56,352.51 514.61,352.59 514.16,352.53 513.72,352.40 513.30,352.21 512.89,351.94 504.79,362.87 507.49,363.77 509.46,363.86 511.84,363.70 514.63,363.30">
        <request index="0" response="0000" foes="1000" cont="0"/>
        <request index="1" response="0000" foes="1000" cont="0"/>
        <request index="2" response="1000" foes="1000" cont="1"/>
        <request index="3" response="0011" foes="0111" cont="0"/>
    </junction>
    <junction id="236" type="priority_stop" x="713.02" y="277.10" incLanes="237_0 237_1 -887_0 -887_1 -879_0 -879_1 -879_2 :236_w1_0 :236_w2_0 :236_w0_0" intLanes=":236_0_0 :236_7_0 :236_2_0 :236_3_0 :236_8_0 :236_5_0 :236_5_1 :236_c0_0 :236_c1_0 :236_c2_0" shape="712.20,286.38 724.11,279.80 723.99,278.63 724.32,278.04 724.92,277.45 725.78,276.86 726.90,276.27 722.43,266.87 721.41,267.13 721.03,267.02 720.75,266.75 720.55,266.32 720.45,265.74 706.90,266.93 707.26,271.24 707.59,274.47 708.06,277.11 708.86,279.65 710.18,282.57">
        <request index="0" response="0000000000" foes="1010001000" cont="0"/>
        <request index="1" response="0101110000" foes="0111111000" cont="1"/>
        <request index="2" response="0011100000" foes="0111100000" cont="0"/>
        <request index="3" response="1001100011" foes="1101100011" cont="0"/>
        <request index="4" response="0100000000" foes="1100000010" cont="1"/>
        <request index="5" response="0000000000" foes="1010001110" cont="0"/>
        <request index="6" response="0000000000" foes="1010001110" cont="0"/>
        <request index="7" response="0001100011" foes="0001100111" cont="0"/>
        <request index="8" response="0000001100" foes="0000011110" cont="0"/>
        <request index="9" response="0001110001" foes="0001111001" cont="0"/>
    </junction>
    <junction id="24" type="priority_stop" x="569.35" y="711.18" incLanes="25_0 25_1 1453_0 1453_1 1453_2 :24_w1_0" intLanes=":24_0_0 :24_0_1 :24_3_0 :24_c0_0" shape="565.09,702.35 559.55,711.15 560.24,711.76 560.46,712.12 560.61,712.52 560.67,712.96 560.66,713.44 577.36,715.24 576.23,711.66 574.55,709.60 572.14,707.37 568.99,704.95">
        <request index="0" response="0000" foes="1000" cont="0"/>
        <request index="1" response="0000" foes="1000" cont="0"/>
        <request index="2" response="1000" foes="1000" cont="1"/>
        <request index="3" response="0011" foes="0111" cont="0"/>
    </junction>
    <junction id="240" type="dead_end" x="802.24" y="485.47" incLanes="241_0 241_1" intLanes="" shape="802.24,485.47 807.17,483.82 802.24,485.47"/>
    <junction id="260" type="dead_end" x="849.11" y="371.08" incLanes="261_0 261_1 261_2" intLanes="" shape="849.11,371.08 849.50,362.69 849.11,371.08"/>
    <junction id="269" type="traffic_light" x="187.31" y="311.78" incLanes="-433_0 -433_1 -433_2 270_0 270_1 270_2 -419_0 -419_1 :269_w1_0 :269_w2_0 :269_w0_0" intLanes=":269_9_0 :269_9_1 :269_10_0 :269_11_0 :269_4_0 :269_4_1 :269_6_0 :269_6_1 :269_12_0 :269_c0_0 :269_c1_0 :269_c2_0" shape="181.64,325.37 194.94,322.50 194.93,321.43 195.12,321.06 195.45,320.81 195.92,320.67 196.52,320.64 197.34,303.87 194.79,304.03 192.80,304.61 191.14,305.26 189.55,305.67 187.81,305.51 185.65,304.45 178.15,315.80 179.81,317.13 180.71,318.42 181.09,319.77 181.21,321.30 181.31,323.12">
        <request index="0"  response="101000110000" foes="101000110000" cont="1"/>
        <request index="1"  response="101000110000" foes="101000110000" cont="1"/>
        <request index="2"  response="011111110000" foes="011111110000" cont="1"/>
        <request index="3"  response="011000000000" foes="011100000000" cont="1"/>
        <request index="4"  response="110000000111" foes="110100000111" cont="0"/>
        <request index="5"  response="110000000110" foes="110100000111" cont="0"/>
        <request index="6"  response="110000000000" foes="110000000100" cont="0"/>
        <request index="7"  response="110000000100" foes="110000000100" cont="0"/>
        <request index="8"  response="101000111100" foes="101000111100" cont="1"/>
        <request index="9"  response="000000000000" foes="000100001111" cont="0"/>
        <request index="10" response="000000000000" foes="000011111100" cont="0"/>
        <request index="11" response="000000000000" foes="000111110011" cont="0"/>
    </junction>
    <junction id="279" type="priority_stop" x="268.98" y="191.77" incLanes="280_0 280_1 -441_0 -441_1 -439_0 -439_1 :279_w1_0 :279_w2_0 :279_w0_0" intLanes=":279_6_0 :279_1_0 :279_2_0 :279_7_0 :279_4_0 :279_5_0 :279_c0_0 :279_c1_0 :279_c2_0" shape="268.24,203.14 277.78,199.01 276.80,197.07 275.89,195.61 275.16,194.38 274.69,193.12 274.60,191.60 274.98,189.57 261.88,185.94 261.15,187.94 260.72,188.70 260.25,189.32 259.73,189.78 259.17,190.09 264.22,202.72 266.12,202.18 266.86,202.17 267.46,202.33 267.92,202.65">
        <request index="0" response="100000000" foes="101000000" cont="1"/>
        <request index="1" response="000000000" foes="011101000" cont="0"/>
        <request index="2" response="000000000" foes="011100000" cont="0"/>
        <request index="3" response="100000010" foes="110100010" cont="1"/>
        <request index="4" response="010000000" foes="110000000" cont="0"/>
        <request index="5" response="001001110" foes="101001110" cont="0"/>
        <request index="6" response="000000111" foes="000100111" cont="0"/>
        <request index="7" response="000001110" foes="000011110" cont="0"/>
        <request index="8" response="000110000" foes="000111001" cont="0"/>
    </junction>
    <junction id="285" type="priority_stop" x="413.12" y="284.46" incLanes="304_0 304_1 304_2 -465_0 -465_1 286_0 286_1 :285_w1_0 :285_w2_0 :285_w0_0" intLanes=":285_6_0 :285_1_0 :285_2_0 :285_3_0 :285_4_0 :285_5_0 :285_c0_0 :285_c1_0 :285_c2_0" shape="414.19,295.71 422.29,284.79 421.54,283.96 421.41,283.51 421.44,283.05 421.63,282.57 421.98,282.07 414.07,275.33 412.21,277.45 410.72,278.94 409.33,280.00 407.79,280.85 405.83,281.67 403.19,282.68 406.90,292.40 408.54,292.45 409.65,292.87 410.97,293.56 412.48,294.50">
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
    <junction id="292" type="dead_end" x="495.30" y="323.88" incLanes="293_0 293_1" intLanes="" shape="495.30,323.88 499.37,327.12 495.30,323.88"/>
    <junction id="30" type="traffic_light" x="285.07" y="525.23" incLanes="31_0 31_1 -58_0 -58_1 -58_2 -50_0 -50_1 -52_0 -52_1 -52_2 :30_w1_0 :30_w2_0 :30_w3_0 :30_w0_0" intLanes=":30_15_0 :30_1_0 :30_1_1 :30_16_0 :30_17_0 :30_5_0 :30_5_1 :30_18_0 :30_19_0 :30_9_0 :30_20_0 :30_21_0 :30_12_0 :30_12_1 :30_22_0 :30_c0_0 :30_c1_0 :30_c2_0 :30_c3_0" shape="293.30,533.35 296.50,523.46 295.58,522.64 295.40,521.93 295.39,521.02 295.55,519.90 295.90,518.59 279.84,513.65 279.33,514.60 278.98,514.82 278.56,514.88 278.09,514.78 277.55,514.51 270.44,526.11 272.17,527.43 272.68,528.07 272.94,528.69 272.97,529.29 272.76,529.88 287.37,538.18 288.43,536.47 289.47,535.11 290.47,534.13 291.44,533.50 292.39,533.25">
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
    <junction id="302" type="traffic_light" x="640.55" y="108.25" incLanes="-471_0 -471_1 -471_2 -473_0 -473_1 -473_2 -477_0 -477_1 303_0 303_1 303_2 :302_w1_0 :302_w2_0 :302_w3_0 :302_w0_0" intLanes=":302_14_0 :302_1_0 :302_15_0 :302_16_0 :302_4_0 :302_17_0 :302_18_0 :302_7_0 :302_7_1 :302_19_0 :302_20_0 :302_11_0 :302_11_1 :302_21_0 :302_c0_0 :302_c1_0 :302_c2_0 :302_c3_0" shape="642.58,119.29 651.26,104.90 650.30,103.88 650.00,103.16 649.83,102.28 649.77,101.26 649.84,100.10 633.13,98.36 632.80,99.40 632.50,99.70 632.10,99.86 631.61,99.88 631.02,99.75 627.85,109.65 628.72,110.33 628.86,110.87 628.79,111.55 628.52,112.36 628.05,113.30 639.88,119.99 640.62,119.14 641.05,118.95 641.52,118.91 642.03,119.02">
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
    <junction id="4" type="priority_stop" x="582.72" y="606.70" incLanes="183_0 183_1 183_2 5_0 5_1 5_2 :4_w1_0" intLanes=":4_0_0 :4_0_1 :4_3_0 :4_c0_0" shape="588.49,596.15 575.39,599.83 575.48,600.72 575.39,601.12 575.20,601.49 574.93,601.82 574.56,602.12 584.11,615.95 586.54,613.80 588.29,611.20 589.36,608.13 589.75,604.60 589.46,600.61">
        <request index="0" response="0000" foes="1000" cont="0"/>
        <request index="1" response="0000" foes="1000" cont="0"/>
        <request index="2" response="1000" foes="1000" cont="1"/>
        <request index="3" response="0011" foes="0111" cont="0"/>
    </junction>
    <junction id="418" type="traffic_light" x="121.96" y="268.60" incLanes="419_0 419_1 419_2 -593_0 -593_1 -609_0 -609_1 -609_2 -599_0 -599_1 -599_2 :418_w1_0 :418_w2_0 :418_w3_0 :418_w0_0" intLanes=":418_14_0 :418_1_0 :418_15_0 :418_16_0 :418_4_0 :418_4_1 :418_17_0 :418_18_0 :418_8_0 :418_19_0 :418_20_0 :418_11_0 :418_11_1 :418_21_0 :418_c0_0 :418_c1_0 :418_c2_0 :418_c3_0" shape="125.64,281.10 133.14,269.76 132.40,269.02 132.31,268.66 132.40,268.29 132.69,267.93 133.15,267.57 125.78,256.14 122.06,257.55 119.86,257.73 117.43,257.55 114.79,257.03 111.91,256.15 107.39,268.98 108.28,269.51 108.46,269.83 108.45,270.21 108.26,270.62 107.89,271.08 119.97,282.75 122.02,281.10 122.98,280.69 123.91,280.55 124.79,280.69">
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
    <junction id="432" type="priority_stop" x="210.23" y="418.15" incLanes="-610_0 -610_1 433_0 433_1 -628_0 -628_1 -628_2 :432_w1_0 :432_w2_0 :432_w0_0" intLanes=":432_7_0 :432_8_0 :432_2_0 :432_3_0 :432_9_0 :432_5_0 :432_5_1 :432_c0_0 :432_c1_0 :432_c2_0" shape="217.15,424.94 219.98,411.64 216.55,410.75 215.32,410.29 214.40,409.83 213.82,409.35 213.55,408.87 200.25,411.73 200.41,413.21 200.34,413.81 200.17,414.32 199.90,414.73 199.53,415.05 208.63,429.17 210.32,427.90 211.58,426.71 212.65,425.72 213.76,425.02 215.18,424.73">
        <request index="0" response="1000000000" foes="1010000000" cont="1"/>
        <request index="1" response="0101100000" foes="0111101000" cont="1"/>
        <request index="2" response="0011100000" foes="0111100000" cont="0"/>
        <request index="3" response="1001100010" foes="1101100010" cont="0"/>
        <request index="4" response="0100000000" foes="1100000000" cont="1"/>
        <request index="5" response="0010000000" foes="1010001110" cont="0"/>
        <request index="6" response="0010000000" foes="1010001110" cont="0"/>
        <request index="7" response="0000000011" foes="0001100111" cont="0"/>
        <request index="8" response="0000001100" foes="0000011110" cont="0"/>
        <request index="9" response="0001110000" foes="0001111001" cont="0"/>
    </junction>
    <junction id="438" type="traffic_light" x="195.68" y="221.05" incLanes="439_0 439_1 439_2 -1594_0 -1594_1 -1594_2 593_0 593_1 593_2 :438_w1_0 :438_w2_0 :438_w0_0" intLanes=":438_0_0 :438_6_0 :438_7_0 :438_8_0 :438_9_0 :438_5_0 :438_c0_0 :438_c1_0 :438_c2_0" shape="207.07,225.55 202.03,212.92 200.24,212.57 198.93,211.76 197.35,210.54 195.49,208.89 193.35,206.83 183.73,216.44 184.32,217.34 184.37,217.77 184.24,218.18 183.93,218.57 183.46,218.94 190.83,230.37 193.96,228.63 196.46,227.77 198.67,227.41 200.95,227.17 203.63,226.67">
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
    <junction id="44" type="priority_stop" x="436.40" y="479.36" incLanes="-67_0 -67_1 -59_0 -59_1 45_0 45_1 45_2 :44_w1_0 :44_w2_0 :44_w0_0" intLanes=":44_0_0 :44_1_0 :44_2_0 :44_3_0 :44_6_0 :44_5_0 :44_c0_0 :44_c1_0 :44_c2_0" shape="442.01,484.41 441.73,474.01 438.69,474.02 436.45,473.84 434.62,473.47 432.82,472.90 430.66,472.13 427.76,471.16 424.61,481.07 425.59,481.62 425.86,481.99 425.99,482.44 425.97,482.96 425.80,483.55 438.50,488.41 439.56,486.21 440.14,485.44 440.73,484.88 441.36,484.54">
        <request index="0" response="100000000" foes="101001000" cont="0"/>
        <request index="1" response="000110000" foes="011111000" cont="0"/>
        <request index="2" response="000100000" foes="011100000" cont="0"/>
        <request index="3" response="100100011" foes="110100011" cont="0"/>
        <request index="4" response="010000000" foes="110000010" cont="1"/>
        <request index="5" response="001000000" foes="101001110" cont="0"/>
        <request index="6" response="000000111" foes="000100111" cont="0"/>
        <request index="7" response="000001110" foes="000011110" cont="0"/>
        <request index="8" response="000110000" foes="000111001" cont="0"/>
    </junction>
    <junction id="440" type="traffic_light" x="290.95" y="112.29" incLanes="-736_0 -736_1 -742_0 -742_1 -742_2 -740_0 -740_1 -740_2 441_0 441_1 441_2 :440_w1_0 :440_w2_0 :440_w3_0 :440_w0_0" intLanes=":440_14_0 :440_1_0 :440_1_1 :440_15_0 :440_16_0 :440_5_0 :440_17_0 :440_18_0 :440_8_0 :440_8_1 :440_19_0 :440_20_0 :440_12_0 :440_21_0 :440_c0_0 :440_c1_0 :440_c2_0 :440_c3_0" shape="295.35,122.72 304.05,112.27 302.34,109.85 301.95,108.28 301.87,106.47 302.11,104.42 302.65,102.13 289.59,98.33 289.10,99.27 288.78,99.47 288.39,99.50 287.94,99.36 287.44,99.04 277.24,112.39 279.39,114.60 280.03,115.79 280.37,117.05 280.42,118.37 280.17,119.74 293.28,123.37 293.75,122.44 294.07,122.24 294.44,122.22 294.87,122.38">
        <request index="0"  response="100100000000100000" foes="100100010000100000" cont="1"/>
        <request index="1"  response="010111100001100000" foes="010111110001100000" cont="0"/>
        <request index="2"  response="010111100001100000" foes="010111110001100000" cont="0"/>
        <request index="3"  response="001111001111100000" foes="001111001111100000" cont="1"/>
        <request index="4"  response="001100000000000000" foes="001100001100000000" cont="1"/>
        <request index="5"  response="101000010000001001" foes="101010011100001111" cont="0"/>
        <request index="6"  response="011001010000001000" foes="011001011100001110" cont="1"/>
        <request index="7"  response="011001000000000000" foes="011001000000001000" cont="1"/>
        <request index="8"  response="010111000001110000" foes="010111000001111000" cont="0"/>
        <request index="9"  response="010111000001110000" foes="010111000001111000" cont="0"/>
        <request index="10" response="110011000001100111" foes="110011000001100111" cont="1"/>
        <request index="11" response="110000000000000000" foes="110000000000000110" cont="1"/>
        <request index="12" response="101000010010001000" foes="101000011111001110" cont="0"/>
        <request index="13" response="100100010000101000" foes="100100011100101110" cont="1"/>
        <request index="14" response="000000000000000000" foes="000010001100011111" cont="0"/>
        <request index="15" response="000000000000000000" foes="000001000011111000" cont="0"/>
        <request index="16" response="000000000000000000" foes="000000111111000110" cont="0"/>
        <request index="17" response="000000000000000000" foes="000011110000100001" cont="0"/>
    </junction>
    <junction id="464" type="priority_stop" x="482.41" y="203.11" incLanes="-767_0 -767_1 -767_2 -743_0 -743_1 465_0 465_1 :464_w1_0 :464_w2_0 :464_w0_0" intLanes=":464_0_0 :464_6_0 :464_2_0 :464_3_0 :464_7_0 :464_8_0 :464_c0_0 :464_c1_0 :464_c2_0" shape="490.20,193.47 476.62,194.36 476.17,195.34 475.53,195.56 474.63,195.61 473.45,195.49 472.00,195.18 468.74,208.39 469.67,208.82 469.87,209.13 469.89,209.49 469.72,209.91 469.38,210.39 477.30,217.13 481.35,212.75 484.72,209.43 487.35,206.50 489.19,203.30 490.15,199.18">
        <request index="0" response="000000000" foes="101001000" cont="0"/>
        <request index="1" response="010100000" foes="011101000" cont="1"/>
        <request index="2" response="001100000" foes="011100000" cont="0"/>
        <request index="3" response="100100011" foes="110100011" cont="0"/>
        <request index="4" response="010000000" foes="110000000" cont="1"/>
        <request index="5" response="000000000" foes="101001110" cont="1"/>
        <request index="6" response="000100011" foes="000100111" cont="0"/>
        <request index="7" response="000001100" foes="000011110" cont="0"/>
        <request index="8" response="000110001" foes="000111001" cont="0"/>
    </junction>
    <junction id="470" type="priority_stop" x="701.37" y="144.95" incLanes="879_0 879_1 471_0 471_1 471_2 :470_w1_0" intLanes=":470_0_0 :470_0_1 :470_2_0 :470_2_1 :470_c0_0" shape="696.90,153.48 710.45,152.28 709.97,148.43 709.27,145.09 708.34,142.26 707.17,139.94 705.78,138.13 704.17,136.83 695.49,151.21 696.21,151.81 696.48,152.16 696.69,152.56 696.83,153.00">
        <request index="0" response="00000" foes="10000" cont="0"/>
        <request index="1" response="00000" foes="10000" cont="0"/>
        <request index="2" response="10000" foes="10000" cont="0"/>
        <request index="3" response="10000" foes="10000" cont="0"/>
        <request index="4" response="00011" foes="01111" cont="0"/>
    </junction>
    <junction id="472" type="dead_end" x="648.85" y="28.19" incLanes="473_0 473_1 473_2" intLanes="" shape="648.85,28.19 640.49,27.32 648.85,28.19"/>
    <junction id="476" type="traffic_light" x="555.58" y="81.10" incLanes="477_0 477_1 -878_0 -878_1 -878_2 -872_0 -872_1 -872_2 :476_w1_0 :476_w2_0 :476_w0_0" intLanes=":476_0_0 :476_6_0 :476_7_0 :476_8_0 :476_9_0 :476_5_0 :476_c0_0 :476_c1_0 :476_c2_0" shape="562.26,88.69 565.43,78.79 563.76,77.27 562.64,75.68 561.31,73.53 559.79,70.82 558.07,67.56 545.97,73.77 546.27,74.84 546.19,75.29 545.96,75.68 545.57,76.02 545.03,76.30 550.11,88.91 552.57,87.98 554.48,87.43 556.13,87.26 557.79,87.42 559.74,87.91">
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
    <junction id="49" type="priority_stop" x="195.11" y="470.03" incLanes="50_0 50_1 50_2 -1005_0 -1005_1 :49_w1_0" intLanes=":49_0_0 :49_0_1 :49_2_0 :49_c0_0" shape="194.61,479.58 201.72,467.99 199.61,466.89 197.48,466.19 195.33,465.88 193.15,465.97 190.96,466.44 188.75,467.31">
        <request index="0" response="0000" foes="1000" cont="0"/>
        <request index="1" response="0000" foes="1000" cont="0"/>
        <request index="2" response="1000" foes="1000" cont="0"/>
        <request index="3" response="0011" foes="0111" cont="0"/>
    </junction>
    <junction id="51" type="traffic_light" x="227.98" y="625.64" incLanes="-73_0 -73_1 -73_2 52_0 52_1 52_2 -85_0 -85_1 -181_0 -181_1 :51_w1_0 :51_w2_0 :51_w3_0 :51_w0_0" intLanes=":51_13_0 :51_14_0 :51_14_1 :51_15_0 :51_16_0 :51_5_0 :51_17_0 :51_7_0 :51_18_0 :51_19_0 :51_20_0 :51_11_0 :51_21_0 :51_c0_0 :51_c1_0 :51_c2_0 :51_c3_0" shape="234.48,639.14 242.93,624.62 241.08,623.29 240.53,622.64 240.23,622.02 240.18,621.41 240.38,620.82 225.78,612.52 224.02,615.89 222.78,618.57 221.64,620.73 220.21,622.58 218.07,624.28 214.82,626.03 220.56,638.36 221.56,638.14 221.90,638.29 222.14,638.62 222.27,639.11 222.29,639.78 232.69,640.14 232.92,639.14 233.17,638.89 233.52,638.81 233.95,638.89">
        <request index="0"  response="10010000000100000" foes="10010001000100000" cont="1"/>
        <request index="1"  response="01011110001100000" foes="01011111001100000" cont="1"/>
        <request index="2"  response="01011110001100000" foes="01011111001100000" cont="1"/>
        <request index="3"  response="00111100101100000" foes="00111100101100000" cont="1"/>
        <request index="4"  response="00110000000000000" foes="00110000000000000" cont="1"/>
        <request index="5"  response="10100001100001111" foes="10101001100001111" cont="0"/>
        <request index="6"  response="01100101100001100" foes="01100101100001110" cont="1"/>
        <request index="7"  response="01100000000000000" foes="01100000000000000" cont="0"/>
        <request index="8"  response="01011100001100000" foes="01011100001101000" cont="1"/>
        <request index="9"  response="11001100001100111" foes="11001100001100111" cont="1"/>
        <request index="10" response="11000000000000010" foes="11000000000000110" cont="1"/>
        <request index="11" response="10100001100001110" foes="10100001101001110" cont="0"/>
        <request index="12" response="10010001100101110" foes="10010001100101110" cont="1"/>
        <request index="13" response="00000000000000000" foes="00001000100011111" cont="0"/>
        <request index="14" response="00000000000000000" foes="00000100011111000" cont="0"/>
        <request index="15" response="00000000000000000" foes="00000011111000110" cont="0"/>
        <request index="16" response="00000000000000000" foes="00001111000100001" cont="0"/>
    </junction>
    <junction id="57" type="traffic_light" x="311.38" y="439.66" incLanes="59_0 59_1 -220_0 -220_1 610_0 610_1 610_2 58_0 58_1 58_2 :57_w1_0 :57_w2_0 :57_w3_0 :57_w0_0" intLanes=":57_14_0 :57_1_0 :57_15_0 :57_16_0 :57_4_0 :57_4_1 :57_17_0 :57_18_0 :57_8_0 :57_19_0 :57_20_0 :57_11_0 :57_11_1 :57_21_0 :57_c0_0 :57_c1_0 :57_c2_0 :57_c3_0" shape="319.76,447.78 322.91,437.87 319.70,436.03 318.65,434.68 317.97,433.05 317.66,431.12 317.71,428.90 304.19,427.51 303.86,428.57 303.54,428.90 303.13,429.09 302.63,429.15 302.03,429.08 299.20,442.39 300.46,442.88 300.85,443.25 301.07,443.69 301.12,444.21 301.01,444.81 317.07,449.74 317.72,448.38 318.14,447.97 318.62,447.73 319.16,447.66">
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
    <junction id="583" type="traffic_light" x="376.22" y="748.95" incLanes="584_0 584_1 -891_0 -891_1 -891_2 -895_0 -895_1 -895_2 :583_w1_0 :583_w2_0 :583_w0_0" intLanes=":583_8_0 :583_1_0 :583_1_1 :583_3_0 :583_9_0 :583_10_0 :583_10_1 :583_11_0 :583_c0_0 :583_c1_0 :583_c2_0" shape="383.79,758.45 388.36,749.11 385.64,747.57 383.86,746.13 382.62,744.62 381.54,742.91 380.23,740.86 378.31,738.31 365.38,749.05 365.97,750.24 366.06,750.96 366.02,751.76 365.85,752.64 365.54,753.61 381.30,759.44 381.88,758.50 382.26,758.25 382.71,758.17 383.22,758.23">
        <request index="0"  response="10100000000" foes="10100000000" cont="1"/>
        <request index="1"  response="01111100000" foes="01111110000" cont="0"/>
        <request index="2"  response="01111000000" foes="01111110000" cont="0"/>
        <request index="3"  response="01110000000" foes="01110000000" cont="0"/>
        <request index="4"  response="11010000110" foes="11010000110" cont="1"/>
        <request index="5"  response="11000000110" foes="11000000110" cont="1"/>
        <request index="6"  response="11000000110" foes="11000000110" cont="1"/>
        <request index="7"  response="10100011110" foes="10100011110" cont="1"/>
        <request index="8"  response="00000000000" foes="00010001111" cont="0"/>
        <request index="9"  response="00000000000" foes="00001111110" cont="0"/>
        <request index="10" response="00000000000" foes="00011110001" cont="0"/>
    </junction>
    <junction id="585" type="priority_stop" x="561.52" y="783.80" incLanes="-1457_0 -1457_1 -1453_0 -1453_1 -1453_2 586_0 586_1 :585_w1_0 :585_w2_0 :585_w0_0" intLanes=":585_0_0 :585_1_0 :585_7_0 :585_7_1 :585_4_0 :585_5_0 :585_6_0 :585_c0_0 :585_c1_0 :585_c2_0" shape="562.04,791.46 571.40,781.60 570.82,780.87 570.63,780.46 570.51,780.02 570.46,779.56 570.48,779.08 553.77,777.28 553.48,778.47 553.23,778.91 552.91,779.23 552.52,779.44 552.05,779.55 553.12,789.90 555.19,789.75 557.02,789.77 558.63,789.95 560.00,790.29 561.13,790.80">
        <request index="0" response="1000010000" foes="1010010000" cont="0"/>
        <request index="1" response="0101010000" foes="0111010000" cont="0"/>
        <request index="2" response="0010000000" foes="0111000000" cont="1"/>
        <request index="3" response="0010000000" foes="0111000000" cont="1"/>
        <request index="4" response="1000000000" foes="1101000011" cont="0"/>
        <request index="5" response="0100000000" foes="1100000000" cont="0"/>
        <request index="6" response="0010011100" foes="1010011110" cont="0"/>
        <request index="7" response="0000000011" foes="0001001111" cont="0"/>
        <request index="8" response="0000011100" foes="0000111110" cont="0"/>
        <request index="9" response="0001100000" foes="0001110001" cont="0"/>
    </junction>
    <junction id="598" type="dead_end" x="30.11" y="363.72" incLanes="599_0 599_1 599_2" intLanes="" shape="30.11,363.72 36.15,369.55 30.11,363.72"/>
    <junction id="6" type="priority_stop" x="467.26" y="793.54" incLanes="-586_0 -586_1 7_0 7_1 -584_0 -584_1 :6_w1_0 :6_w2_0 :6_w0_0" intLanes=":6_0_0 :6_6_0 :6_2_0 :6_3_0 :6_7_0 :6_5_0 :6_c0_0 :6_c1_0 :6_c2_0" shape="477.05,797.76 475.98,787.41 474.92,787.31 474.60,787.08 474.41,786.73 474.36,786.26 474.45,785.67 464.32,783.30 463.77,784.70 463.40,785.10 462.96,785.31 462.46,785.31 461.89,785.12 457.32,794.46 461.21,796.30 464.21,797.50 466.82,798.14 469.51,798.34 472.76,798.17">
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
    <junction id="608" type="dead_end" x="5.39" y="227.49" incLanes="609_0 609_1" intLanes="" shape="5.39,227.49 3.66,232.39 5.39,227.49"/>
    <junction id="627" type="traffic_light" x="129.14" y="470.35" incLanes="628_0 628_1 628_2 -1117_0 -1117_1 -1115_0 -1115_1 -1115_2 :627_w1_0 :627_w2_0 :627_w0_0" intLanes=":627_0_0 :627_0_1 :627_8_0 :627_9_0 :627_10_0 :627_11_0 :627_6_0 :627_6_1 :627_c0_0 :627_c1_0 :627_c2_0" shape="136.95,475.31 127.86,461.19 126.95,461.57 126.51,461.62 126.07,461.56 125.63,461.41 125.20,461.15 117.30,472.22 117.90,472.85 118.05,473.21 118.10,473.60 118.04,474.01 117.87,474.44 133.03,481.69 134.06,478.99 134.42,477.99 134.89,477.12 135.68,476.25">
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
    <junction id="66" type="priority_stop" x="546.17" y="476.40" incLanes="-183_0 -183_1 -189_0 -189_1 -189_2 67_0 67_1 :66_w1_0 :66_w2_0 :66_w0_0" intLanes=":66_0_0 :66_1_0 :66_8_0 :66_8_1 :66_4_0 :66_5_0 :66_5_1 :66_9_0 :66_c0_0 :66_c1_0 :66_c2_0" shape="543.80,487.21 556.90,483.54 556.82,482.51 556.96,482.10 557.22,481.74 557.61,481.46 558.11,481.23 552.74,465.32 548.51,466.93 545.41,468.37 542.87,469.60 540.28,470.57 537.05,471.24 532.59,471.56 532.87,481.96 535.78,482.04 538.26,482.43 540.30,483.15 541.90,484.18 543.07,485.54">
        <request index="0"  response="10000010000" foes="10100010000" cont="0"/>
        <request index="1"  response="01011110000" foes="01111110000" cont="0"/>
        <request index="2"  response="00100000000" foes="01110000000" cont="1"/>
        <request index="3"  response="00100000000" foes="01110000000" cont="1"/>
        <request index="4"  response="00000000000" foes="11010000011" cont="0"/>
        <request index="5"  response="00000000000" foes="11000000010" cont="0"/>
        <request index="6"  response="00000000000" foes="11000000010" cont="0"/>
        <request index="7"  response="00100011100" foes="10100011110" cont="1"/>
        <request index="8"  response="00000000011" foes="00010001111" cont="0"/>
        <request index="9"  response="00001111100" foes="00001111110" cont="0"/>
        <request index="10" response="00011110000" foes="00011110001" cont="0"/>
    </junction>
    <junction id="72" type="priority_stop" x="316.73" y="677.29" incLanes="891_0 891_1 891_2 73_0 73_1 73_2 :72_w1_0" intLanes=":72_0_0 :72_0_1 :72_2_0 :72_2_1 :72_c0_0" shape="311.22,683.80 324.14,673.07 322.71,671.41 322.15,670.88 321.54,670.42 320.75,669.92 319.67,669.28">
        <request index="0" response="00000" foes="10000" cont="0"/>
        <request index="1" response="00000" foes="10000" cont="0"/>
        <request index="2" response="00000" foes="10000" cont="0"/>
        <request index="3" response="00000" foes="10000" cont="0"/>
        <request index="4" response="01111" foes="01111" cont="0"/>
    </junction>
    <junction id="735" type="priority_stop" x="365.33" y="174.20" incLanes="743_0 743_1 743_2 736_0 736_1 736_2 :735_w1_0" intLanes=":735_0_0 :735_1_0 :735_c0_0" shape="375.47,185.36 378.73,172.15 375.91,171.38 374.96,170.98 374.07,170.45 373.07,169.70 371.78,168.64 363.07,179.09 365.38,180.98 367.16,182.32 368.75,183.26 370.45,183.98 372.58,184.62">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="000" foes="100" cont="0"/>
        <request index="2" response="011" foes="011" cont="0"/>
    </junction>
    <junction id="739" type="dead_end" x="206.46" y="47.74" incLanes="740_0 740_1 740_2" intLanes="" shape="206.46,47.74 201.36,54.41 206.46,47.74"/>
    <junction id="741" type="dead_end" x="317.11" y="22.29" incLanes="742_0 742_1" intLanes="" shape="317.11,22.29 312.12,20.84 317.11,22.29"/>
    <junction id="766" type="priority_stop" x="476.49" y="112.97" incLanes="767_0 767_1 872_0 872_1 :766_w1_0" intLanes=":766_0_0 :766_0_1 :766_4_0 :766_4_1 :766_c0_0" shape="471.58,117.52 485.15,116.62 485.25,115.73 485.42,115.36 485.68,115.04 486.02,114.78 486.44,114.57 481.36,101.95 478.16,103.56 475.59,105.57 473.65,107.96 472.33,110.75 471.64,113.94">
        <request index="0" response="00000" foes="10000" cont="0"/>
        <request index="1" response="00000" foes="10000" cont="0"/>
        <request index="2" response="10000" foes="10000" cont="1"/>
        <request index="3" response="10000" foes="10000" cont="1"/>
        <request index="4" response="00011" foes="01111" cont="0"/>
    </junction>
    <junction id="84" type="priority_stop" x="108.88" y="681.06" incLanes="85_0 85_1 85_2 1468_0 1468_1 :84_w1_0" intLanes=":84_0_0 :84_0_1 :84_2_0 :84_c0_0" shape="118.19,685.99 112.46,673.66 99.23,676.82 100.83,681.57 103.06,685.04 105.91,687.21 109.38,688.09 113.48,687.69">
        <request index="0" response="0000" foes="1000" cont="0"/>
        <request index="1" response="0000" foes="1000" cont="0"/>
        <request index="2" response="1000" foes="1000" cont="0"/>
        <request index="3" response="0011" foes="0111" cont="0"/>
    </junction>
    <junction id="877" type="dead_end" x="513.95" y="0.00" incLanes="878_0 878_1" intLanes="" shape="513.95,-0.00 509.32,2.37 513.95,-0.00"/>
    <junction id="886" type="traffic_light" x="839.28" y="217.12" incLanes="-1333_0 -1333_1 -1333_2 -1331_0 -1331_1 -1331_2 -1347_0 -1347_1 887_0 887_1 :886_w1_0 :886_w2_0 :886_w3_0 :886_w0_0" intLanes=":886_12_0 :886_1_0 :886_13_0 :886_14_0 :886_4_0 :886_15_0 :886_16_0 :886_7_0 :886_17_0 :886_18_0 :886_10_0 :886_19_0 :886_c0_0 :886_c1_0 :886_c2_0 :886_c3_0" shape="833.16,227.95 846.41,224.88 846.57,223.09 847.05,222.06 847.79,220.94 848.80,219.73 850.08,218.44 840.70,208.59 839.51,209.00 838.75,208.82 837.88,208.38 836.89,207.69 835.80,206.74 828.69,214.33 829.09,215.29 828.86,215.80 828.34,216.33 827.53,216.89 826.44,217.46 830.90,226.86 831.96,226.60 832.37,226.70 832.71,226.96 832.97,227.37">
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
    <junction id="894" type="dead_end" x="343.03" y="838.67" incLanes="895_0 895_1 895_2" intLanes="" shape="343.03,838.67 350.91,841.58 343.03,838.67"/>

    <junction id=":1_13_0" type="internal" x="499.65" y="671.73" incLanes=":1_0_0" intLanes=":1_4_0 :1_8_0 :1_c0_0 :1_c3_0"/>
    <junction id=":1_14_0" type="internal" x="502.91" y="670.34" incLanes=":1_2_0 -3_1" intLanes=":1_4_0 :1_5_0 :1_6_0 :1_7_0 :1_10_0 :1_10_1 :1_12_0 :1_c0_0 :1_c1_0"/>
    <junction id=":1_15_0" type="internal" x="506.58" y="668.43" incLanes=":1_3_0" intLanes=":1_7_0 :1_12_0 :1_c0_0 :1_c1_0"/>
    <junction id=":1_16_0" type="internal" x="502.81" y="663.04" incLanes=":1_5_0 -7_1" intLanes=":1_1_0 :1_2_0 :1_7_0 :1_8_0 :1_9_0 :1_10_0 :1_10_1 :1_c1_0 :1_c2_0"/>
    <junction id=":1_17_0" type="internal" x="500.30" y="657.42" incLanes=":1_6_0" intLanes=":1_2_0 :1_10_0 :1_10_1 :1_c1_0 :1_c2_0"/>
    <junction id=":1_18_0" type="internal" x="494.80" y="661.47" incLanes=":1_8_0 -25_1" intLanes=":1_0_0 :1_1_0 :1_4_0 :1_5_0 :1_10_0 :1_10_1 :1_12_0 :1_c2_0 :1_c3_0"/>
    <junction id=":1_19_0" type="internal" x="491.84" y="662.82" incLanes=":1_9_0" intLanes=":1_1_0 :1_5_0 :1_c2_0 :1_c3_0"/>
    <junction id=":1_20_0" type="internal" x="495.83" y="669.82" incLanes=":1_12_0 -5_1" intLanes=":1_1_0 :1_2_0 :1_3_0 :1_4_0 :1_7_0 :1_8_0 :1_c0_0 :1_c3_0"/>
    <junction id=":1114_7_0" type="internal" x="75.78" y="572.94" incLanes=":1114_0_0" intLanes=":1114_c0_0 :1114_c2_0"/>
    <junction id=":1114_8_0" type="internal" x="84.09" y="566.99" incLanes=":1114_4_0 -1468_1 -1468_2" intLanes=":1114_1_0 :1114_1_1 :1114_6_0 :1114_c1_0 :1114_c2_0"/>
    <junction id=":1114_9_0" type="internal" x="76.74" y="565.02" incLanes=":1114_5_0" intLanes=":1114_1_0 :1114_1_1 :1114_c1_0 :1114_c2_0"/>
    <junction id=":1114_10_0" type="internal" x="84.15" y="572.89" incLanes=":1114_6_0" intLanes=":1114_1_0 :1114_1_1 :1114_3_0 :1114_4_0 :1114_c0_0 :1114_c2_0"/>
    <junction id=":1330_9_0" type="internal" x="931.44" y="137.50" incLanes=":1330_0_0" intLanes=":1330_5_0 :1330_5_1 :1330_c0_0 :1330_c2_0"/>
    <junction id=":1330_10_0" type="internal" x="943.09" y="134.25" incLanes=":1330_3_0" intLanes=":1330_8_0 :1330_c0_0 :1330_c1_0"/>
    <junction id=":1330_10_1" type="internal" x="940.13" y="135.37" incLanes=":1330_3_1" intLanes=":1330_8_0 :1330_c0_0 :1330_c1_0"/>
    <junction id=":1330_11_0" type="internal" x="939.84" y="135.48" incLanes=":1330_8_0" intLanes=":1330_1_0 :1330_1_1 :1330_3_0 :1330_3_1 :1330_5_0 :1330_5_1 :1330_c0_0 :1330_c2_0"/>
    <junction id=":188_8_0" type="internal" x="678.06" y="430.62" incLanes=":188_2_0 189_1 189_2" intLanes=":188_4_0 :188_4_1 :188_6_0 :188_7_0 :188_c0_0 :188_c1_0"/>
    <junction id=":188_9_0" type="internal" x="676.31" y="426.65" incLanes=":188_3_0" intLanes=":188_7_0 :188_c0_0 :188_c1_0"/>
    <junction id=":188_10_0" type="internal" x="669.51" y="439.06" incLanes=":188_4_0" intLanes=":188_0_0 :188_0_1 :188_2_0 :188_7_0 :188_c1_0 :188_c2_0"/>
    <junction id=":188_10_1" type="internal" x="668.47" y="435.99" incLanes=":188_4_1" intLanes=":188_0_0 :188_0_1 :188_2_0 :188_7_0 :188_c1_0 :188_c2_0"/>
    <junction id=":188_11_0" type="internal" x="666.57" y="428.68" incLanes=":188_6_0" intLanes=":188_2_0 :188_c1_0 :188_c2_0"/>
    <junction id=":2_6_0" type="internal" x="404.65" y="565.92" incLanes=":2_1_0 -31_1" intLanes=":2_3_0 :2_5_0 :2_c0_0 :2_c1_0"/>
    <junction id=":2_7_0" type="internal" x="399.33" y="559.09" incLanes=":2_4_0" intLanes=":2_c1_0 :2_c2_0"/>
    <junction id=":204_7_0" type="internal" x="618.04" y="336.76" incLanes=":204_0_0" intLanes=":204_4_0 :204_c0_0 :204_c2_0"/>
    <junction id=":204_8_0" type="internal" x="623.79" y="328.17" incLanes=":204_4_0 205_1" intLanes=":204_0_0 :204_1_0 :204_6_0 :204_c1_0 :204_c2_0"/>
    <junction id=":206_14_0" type="internal" x="758.56" y="377.51" incLanes=":206_0_0" intLanes=":206_4_0 :206_4_1 :206_9_0 :206_c0_0 :206_c3_0"/>
    <junction id=":206_15_0" type="internal" x="764.46" y="371.98" incLanes=":206_2_0 -237_1" intLanes=":206_4_0 :206_4_1 :206_6_0 :206_7_0 :206_8_0 :206_11_0 :206_11_1 :206_13_0 :206_c0_0 :206_c1_0"/>
    <junction id=":206_16_0" type="internal" x="768.11" y="375.30" incLanes=":206_3_0" intLanes=":206_8_0 :206_13_0 :206_c0_0 :206_c1_0"/>
    <junction id=":206_17_0" type="internal" x="768.53" y="368.53" incLanes=":206_6_0 207_1" intLanes=":206_1_0 :206_2_0 :206_8_0 :206_9_0 :206_10_0 :206_11_0 :206_11_1 :206_c1_0 :206_c2_0"/>
    <junction id=":206_18_0" type="internal" x="769.75" y="362.27" incLanes=":206_7_0" intLanes=":206_2_0 :206_11_0 :206_11_1 :206_c1_0 :206_c2_0"/>
    <junction id=":206_19_0" type="internal" x="761.82" y="364.05" incLanes=":206_9_0 -241_1" intLanes=":206_0_0 :206_1_0 :206_4_0 :206_4_1 :206_6_0 :206_11_0 :206_11_1 :206_13_0 :206_c2_0 :206_c3_0"/>
    <junction id=":206_20_0" type="internal" x="757.73" y="366.70" incLanes=":206_10_0" intLanes=":206_1_0 :206_6_0 :206_c2_0 :206_c3_0"/>
    <junction id=":206_21_0" type="internal" x="755.46" y="371.30" incLanes=":206_13_0 -261_1 -261_2" intLanes=":206_1_0 :206_2_0 :206_3_0 :206_4_0 :206_4_1 :206_8_0 :206_9_0 :206_c0_0 :206_c3_0"/>
    <junction id=":219_13_0" type="internal" x="325.04" y="325.54" incLanes=":219_0_0" intLanes=":219_5_0 :219_9_0 :219_c0_0 :219_c3_0"/>
    <junction id=":219_14_0" type="internal" x="326.94" y="317.90" incLanes=":219_3_0 -270_1" intLanes=":219_5_0 :219_6_0 :219_7_0 :219_8_0 :219_11_0 :219_12_0 :219_c0_0 :219_c1_0"/>
    <junction id=":219_15_0" type="internal" x="325.06" y="313.34" incLanes=":219_4_0" intLanes=":219_8_0 :219_12_0 :219_c0_0 :219_c1_0"/>
    <junction id=":219_16_0" type="internal" x="321.54" y="313.13" incLanes=":219_6_0 220_1" intLanes=":219_1_0 :219_1_1 :219_3_0 :219_8_0 :219_9_0 :219_10_0 :219_11_0 :219_c1_0 :219_c2_0"/>
    <junction id=":219_17_0" type="internal" x="317.49" y="310.45" incLanes=":219_7_0" intLanes=":219_3_0 :219_11_0 :219_c1_0 :219_c2_0"/>
    <junction id=":219_18_0" type="internal" x="317.77" y="317.39" incLanes=":219_9_0 -286_1" intLanes=":219_0_0 :219_1_0 :219_1_1 :219_5_0 :219_6_0 :219_11_0 :219_12_0 :219_c2_0 :219_c3_0"/>
    <junction id=":219_19_0" type="internal" x="315.64" y="323.81" incLanes=":219_10_0" intLanes=":219_1_0 :219_1_1 :219_6_0 :219_c2_0 :219_c3_0"/>
    <junction id=":219_20_0" type="internal" x="322.05" y="324.30" incLanes=":219_12_0 -280_1" intLanes=":219_1_0 :219_1_1 :219_3_0 :219_4_0 :219_5_0 :219_8_0 :219_9_0 :219_c0_0 :219_c3_0"/>
    <junction id=":222_7_0" type="internal" x="571.72" y="231.97" incLanes=":222_0_0" intLanes=":222_3_0 :222_c0_0 :222_c2_0"/>
    <junction id=":222_8_0" type="internal" x="576.15" y="221.71" incLanes=":222_1_0" intLanes=":222_3_0 :222_4_0 :222_4_1 :222_6_0 :222_c0_0 :222_c1_0"/>
    <junction id=":222_9_0" type="internal" x="580.99" y="229.22" incLanes=":222_2_0" intLanes=":222_6_0 :222_c0_0 :222_c1_0"/>
    <junction id=":222_10_0" type="internal" x="570.81" y="227.68" incLanes=":222_6_0 -303_1" intLanes=":222_1_0 :222_2_0 :222_3_0 :222_c0_0 :222_c2_0"/>
    <junction id=":234_3_0" type="internal" x="512.16" y="355.65" incLanes=":234_2_0" intLanes=":234_c0_0"/>
    <junction id=":236_7_0" type="internal" x="714.29" y="280.99" incLanes=":236_1_0 -879_1 -879_2" intLanes=":236_3_0 :236_4_0 :236_5_0 :236_5_1 :236_c0_0 :236_c1_0"/>
    <junction id=":236_8_0" type="internal" x="719.87" y="270.81" incLanes=":236_4_0" intLanes=":236_1_0 :236_c1_0 :236_c2_0"/>
    <junction id=":24_3_0" type="internal" x="564.05" y="711.52" incLanes=":24_2_0" intLanes=":24_c0_0"/>
    <junction id=":269_9_0" type="internal" x="183.12" y="315.53" incLanes=":269_0_0" intLanes=":269_4_0 :269_4_1 :269_c0_0 :269_c2_0"/>
    <junction id=":269_9_1" type="internal" x="184.99" y="312.70" incLanes=":269_0_1" intLanes=":269_4_0 :269_4_1 :269_c0_0 :269_c2_0"/>
    <junction id=":269_10_0" type="internal" x="192.98" y="311.16" incLanes=":269_2_0" intLanes=":269_4_0 :269_4_1 :269_6_0 :269_6_1 :269_8_0 :269_c0_0 :269_c1_0"/>
    <junction id=":269_11_0" type="internal" x="191.76" y="319.09" incLanes=":269_3_0" intLanes=":269_8_0 :269_c0_0 :269_c1_0"/>
    <junction id=":269_12_0" type="internal" x="187.15" y="310.30" incLanes=":269_8_0 270_1 270_2" intLanes=":269_2_0 :269_3_0 :269_4_0 :269_4_1 :269_c0_0 :269_c2_0"/>
    <junction id=":279_6_0" type="internal" x="266.87" y="198.59" incLanes=":279_0_0" intLanes=":279_c0_0 :279_c2_0"/>
    <junction id=":279_7_0" type="internal" x="270.45" y="190.73" incLanes=":279_3_0 280_1" intLanes=":279_1_0 :279_5_0 :279_c1_0 :279_c2_0"/>
    <junction id=":285_6_0" type="internal" x="409.97" y="289.24" incLanes=":285_0_0" intLanes=":285_3_0 :285_c0_0 :285_c2_0"/>
    <junction id=":30_15_0" type="internal" x="286.51" y="533.09" incLanes=":30_0_0" intLanes=":30_5_0 :30_5_1 :30_10_0 :30_c0_0 :30_c3_0"/>
    <junction id=":30_16_0" type="internal" x="289.65" y="527.66" incLanes=":30_3_0 -50_1" intLanes=":30_5_0 :30_5_1 :30_7_0 :30_8_0 :30_9_0 :30_12_0 :30_12_1 :30_14_0 :30_c0_0 :30_c1_0"/>
    <junction id=":30_17_0" type="internal" x="292.15" y="523.90" incLanes=":30_4_0" intLanes=":30_9_0 :30_14_0 :30_c0_0 :30_c1_0"/>
    <junction id=":30_18_0" type="internal" x="287.44" y="520.43" incLanes=":30_7_0 -52_1 -52_2" intLanes=":30_1_0 :30_1_1 :30_3_0 :30_9_0 :30_10_0 :30_11_0 :30_12_0 :30_12_1 :30_c1_0 :30_c2_0"/>
    <junction id=":30_19_0" type="internal" x="280.94" y="518.17" incLanes=":30_8_0" intLanes=":30_3_0 :30_12_0 :30_12_1 :30_c1_0 :30_c2_0"/>
    <junction id=":30_20_0" type="internal" x="279.94" y="520.98" incLanes=":30_10_0 31_1" intLanes=":30_0_0 :30_1_0 :30_1_1 :30_5_0 :30_5_1 :30_7_0 :30_12_0 :30_12_1 :30_14_0 :30_c2_0 :30_c3_0"/>
    <junction id=":30_21_0" type="internal" x="275.37" y="525.71" incLanes=":30_11_0" intLanes=":30_1_0 :30_1_1 :30_7_0 :30_c2_0 :30_c3_0"/>
    <junction id=":30_22_0" type="internal" x="281.73" y="529.26" incLanes=":30_14_0 -58_1 -58_2" intLanes=":30_1_0 :30_1_1 :30_3_0 :30_4_0 :30_5_0 :30_5_1 :30_9_0 :30_10_0 :30_c0_0 :30_c3_0"/>
    <junction id=":302_14_0" type="internal" x="639.83" y="115.37" incLanes=":302_0_0" intLanes=":302_4_0 :302_9_0 :302_c0_0 :302_c3_0"/>
    <junction id=":302_15_0" type="internal" x="642.99" y="110.93" incLanes=":302_2_0 -477_1" intLanes=":302_4_0 :302_5_0 :302_6_0 :302_7_0 :302_7_1 :302_11_0 :302_11_1 :302_13_0 :302_c0_0 :302_c1_0"/>
    <junction id=":302_16_0" type="internal" x="646.73" y="104.78" incLanes=":302_3_0" intLanes=":302_7_0 :302_7_1 :302_13_0 :302_c0_0 :302_c1_0"/>
    <junction id=":302_17_0" type="internal" x="641.83" y="103.72" incLanes=":302_5_0 303_1 303_2" intLanes=":302_1_0 :302_2_0 :302_7_0 :302_7_1 :302_9_0 :302_10_0 :302_11_0 :302_11_1 :302_c1_0 :302_c2_0"/>
    <junction id=":302_18_0" type="internal" x="635.06" y="102.59" incLanes=":302_6_0" intLanes=":302_2_0 :302_11_0 :302_11_1 :302_c1_0 :302_c2_0"/>
    <junction id=":302_19_0" type="internal" x="636.07" y="106.65" incLanes=":302_9_0 -471_1" intLanes=":302_0_0 :302_1_0 :302_4_0 :302_5_0 :302_11_0 :302_11_1 :302_13_0 :302_c2_0 :302_c3_0"/>
    <junction id=":302_20_0" type="internal" x="632.28" y="108.95" incLanes=":302_10_0" intLanes=":302_1_0 :302_5_0 :302_c2_0 :302_c3_0"/>
    <junction id=":302_21_0" type="internal" x="638.23" y="111.45" incLanes=":302_13_0 -473_1" intLanes=":302_1_0 :302_2_0 :302_3_0 :302_4_0 :302_7_0 :302_7_1 :302_9_0 :302_c0_0 :302_c3_0"/>
    <junction id=":4_3_0" type="internal" x="578.40" y="603.14" incLanes=":4_2_0" intLanes=":4_c0_0"/>
    <junction id=":418_14_0" type="internal" x="120.62" y="277.81" incLanes=":418_0_0" intLanes=":418_4_0 :418_4_1 :418_9_0 :418_c0_0 :418_c3_0"/>
    <junction id=":418_15_0" type="internal" x="125.39" y="271.69" incLanes=":418_2_0 -609_1" intLanes=":418_4_0 :418_4_1 :418_6_0 :418_7_0 :418_8_0 :418_11_0 :418_11_1 :418_13_0 :418_c0_0 :418_c1_0"/>
    <junction id=":418_16_0" type="internal" x="128.42" y="269.65" incLanes=":418_3_0" intLanes=":418_8_0 :418_13_0 :418_c0_0 :418_c1_0"/>
    <junction id=":418_17_0" type="internal" x="126.77" y="266.62" incLanes=":418_6_0 -599_1 -599_2" intLanes=":418_1_0 :418_2_0 :418_8_0 :418_9_0 :418_10_0 :418_11_0 :418_11_1 :418_c1_0 :418_c2_0"/>
    <junction id=":418_18_0" type="internal" x="124.01" y="260.77" incLanes=":418_7_0" intLanes=":418_2_0 :418_11_0 :418_11_1 :418_c1_0 :418_c2_0"/>
    <junction id=":418_19_0" type="internal" x="116.47" y="266.49" incLanes=":418_9_0 419_1" intLanes=":418_0_0 :418_1_0 :418_4_0 :418_4_1 :418_6_0 :418_11_0 :418_11_1 :418_13_0 :418_c2_0 :418_c3_0"/>
    <junction id=":418_20_0" type="internal" x="112.01" y="267.92" incLanes=":418_10_0" intLanes=":418_1_0 :418_6_0 :418_c2_0 :418_c3_0"/>
    <junction id=":418_21_0" type="internal" x="117.29" y="272.14" incLanes=":418_13_0 -593_1" intLanes=":418_1_0 :418_2_0 :418_3_0 :418_4_0 :418_4_1 :418_8_0 :418_9_0 :418_c0_0 :418_c3_0"/>
    <junction id=":432_7_0" type="internal" x="209.88" y="423.74" incLanes=":432_0_0" intLanes=":432_c0_0 :432_c2_0"/>
    <junction id=":432_8_0" type="internal" x="213.83" y="420.00" incLanes=":432_1_0 -628_1 -628_2" intLanes=":432_3_0 :432_5_0 :432_5_1 :432_c0_0 :432_c1_0"/>
    <junction id=":432_9_0" type="internal" x="203.76" y="415.07" incLanes=":432_4_0" intLanes=":432_c1_0 :432_c2_0"/>
    <junction id=":438_6_0" type="internal" x="200.23" y="220.22" incLanes=":438_1_0 593_1 593_2" intLanes=":438_3_0 :438_4_0 :438_5_0 :438_c0_0 :438_c1_0"/>
    <junction id=":438_7_0" type="internal" x="198.78" y="215.57" incLanes=":438_2_0" intLanes=":438_5_0 :438_c0_0 :438_c1_0"/>
    <junction id=":438_8_0" type="internal" x="191.85" y="224.57" incLanes=":438_3_0" intLanes=":438_0_0 :438_1_0 :438_5_0 :438_c1_0 :438_c2_0"/>
    <junction id=":438_9_0" type="internal" x="188.22" y="217.60" incLanes=":438_4_0" intLanes=":438_1_0 :438_c1_0 :438_c2_0"/>
    <junction id=":44_6_0" type="internal" x="429.13" y="480.07" incLanes=":44_4_0" intLanes=":44_1_0 :44_c1_0 :44_c2_0"/>
    <junction id=":440_14_0" type="internal" x="291.91" y="118.84" incLanes=":440_0_0" intLanes=":440_5_0 :440_10_0 :440_c0_0 :440_c3_0"/>
    <junction id=":440_15_0" type="internal" x="294.95" y="116.89" incLanes=":440_3_0 -740_1 -740_2" intLanes=":440_5_0 :440_6_0 :440_7_0 :440_8_0 :440_8_1 :440_12_0 :440_13_0 :440_c0_0 :440_c1_0"/>
    <junction id=":440_16_0" type="internal" x="299.31" y="111.71" incLanes=":440_4_0" intLanes=":440_8_0 :440_8_1 :440_13_0 :440_c0_0 :440_c1_0"/>
    <junction id=":440_17_0" type="internal" x="292.78" y="106.95" incLanes=":440_6_0 441_1" intLanes=":440_1_0 :440_1_1 :440_3_0 :440_8_0 :440_8_1 :440_10_0 :440_11_0 :440_12_0 :440_c1_0 :440_c2_0"/>
    <junction id=":440_18_0" type="internal" x="290.85" y="102.86" incLanes=":440_7_0" intLanes=":440_3_0 :440_12_0 :440_c1_0 :440_c2_0"/>
    <junction id=":440_19_0" type="internal" x="287.44" y="108.58" incLanes=":440_10_0 -736_1" intLanes=":440_0_0 :440_1_0 :440_1_1 :440_5_0 :440_6_0 :440_12_0 :440_13_0 :440_c2_0 :440_c3_0"/>
    <junction id=":440_20_0" type="internal" x="282.24" y="112.44" incLanes=":440_11_0" intLanes=":440_1_0 :440_1_1 :440_6_0 :440_c2_0 :440_c3_0"/>
    <junction id=":440_21_0" type="internal" x="289.24" y="116.42" incLanes=":440_13_0 -742_1" intLanes=":440_1_0 :440_1_1 :440_3_0 :440_4_0 :440_5_0 :440_8_0 :440_8_1 :440_10_0 :440_c0_0 :440_c3_0"/>
    <junction id=":464_6_0" type="internal" x="482.79" y="198.73" incLanes=":464_1_0 465_1" intLanes=":464_3_0 :464_5_0 :464_c0_0 :464_c1_0"/>
    <junction id=":464_7_0" type="internal" x="473.24" y="206.84" incLanes=":464_4_0" intLanes=":464_c1_0 :464_c2_0"/>
    <junction id=":464_8_0" type="internal" x="480.17" y="198.14" incLanes=":464_5_0" intLanes=":464_1_0 :464_2_0 :464_3_0 :464_c0_0 :464_c2_0"/>
    <junction id=":476_6_0" type="internal" x="558.95" y="83.24" incLanes=":476_1_0 -872_1 -872_2" intLanes=":476_3_0 :476_4_0 :476_5_0 :476_c0_0 :476_c1_0"/>
    <junction id=":476_7_0" type="internal" x="561.06" y="79.32" incLanes=":476_2_0" intLanes=":476_5_0 :476_c0_0 :476_c1_0"/>
    <junction id=":476_8_0" type="internal" x="552.20" y="83.38" incLanes=":476_3_0" intLanes=":476_0_0 :476_1_0 :476_5_0 :476_c1_0 :476_c2_0"/>
    <junction id=":476_9_0" type="internal" x="549.87" y="76.27" incLanes=":476_4_0" intLanes=":476_1_0 :476_c1_0 :476_c2_0"/>
    <junction id=":51_13_0" type="internal" x="230.20" y="636.05" incLanes=":51_0_0" intLanes=":51_5_0 :51_9_0 :51_c0_0 :51_c3_0"/>
    <junction id=":51_14_0" type="internal" x="222.85" y="633.81" incLanes=":51_1_0" intLanes=":51_5_0 :51_6_0 :51_9_0 :51_10_0 :51_11_0 :51_12_0 :51_c0_0 :51_c2_0"/>
    <junction id=":51_14_1" type="internal" x="221.50" y="630.91" incLanes=":51_1_1" intLanes=":51_5_0 :51_6_0 :51_9_0 :51_10_0 :51_11_0 :51_12_0 :51_c0_0 :51_c2_0"/>
    <junction id=":51_15_0" type="internal" x="235.40" y="631.37" incLanes=":51_3_0 -85_1" intLanes=":51_5_0 :51_6_0 :51_7_0 :51_8_0 :51_11_0 :51_12_0 :51_c0_0 :51_c1_0"/>
    <junction id=":51_16_0" type="internal" x="237.98" y="625.18" incLanes=":51_4_0" intLanes=":51_8_0 :51_12_0 :51_c0_0 :51_c1_0"/>
    <junction id=":51_17_0" type="internal" x="230.72" y="623.45" incLanes=":51_6_0 -181_1" intLanes=":51_1_0 :51_1_1 :51_3_0 :51_8_0 :51_9_0 :51_10_0 :51_11_0 :51_c1_0 :51_c2_0"/>
    <junction id=":51_18_0" type="internal" x="235.84" y="628.86" incLanes=":51_8_0" intLanes=":51_3_0 :51_4_0 :51_5_0 :51_6_0 :51_11_0 :51_12_0 :51_c0_0 :51_c2_0"/>
    <junction id=":51_19_0" type="internal" x="222.80" y="627.84" incLanes=":51_9_0 -73_1 -73_2" intLanes=":51_0_0 :51_1_0 :51_1_1 :51_5_0 :51_6_0 :51_11_0 :51_12_0 :51_c2_0 :51_c3_0"/>
    <junction id=":51_20_0" type="internal" x="223.11" y="634.37" incLanes=":51_10_0" intLanes=":51_1_0 :51_1_1 :51_6_0 :51_c2_0 :51_c3_0"/>
    <junction id=":51_21_0" type="internal" x="227.69" y="631.86" incLanes=":51_12_0 52_1" intLanes=":51_1_0 :51_1_1 :51_3_0 :51_4_0 :51_5_0 :51_8_0 :51_9_0 :51_c0_0 :51_c3_0"/>
    <junction id=":57_14_0" type="internal" x="315.77" y="445.16" incLanes=":57_0_0" intLanes=":57_4_0 :57_4_1 :57_9_0 :57_c0_0 :57_c3_0"/>
    <junction id=":57_15_0" type="internal" x="315.59" y="441.53" incLanes=":57_2_0 610_1" intLanes=":57_4_0 :57_4_1 :57_6_0 :57_7_0 :57_8_0 :57_11_0 :57_11_1 :57_13_0 :57_c0_0 :57_c1_0"/>
    <junction id=":57_16_0" type="internal" x="318.19" y="439.52" incLanes=":57_3_0" intLanes=":57_8_0 :57_13_0 :57_c0_0 :57_c1_0"/>
    <junction id=":57_17_0" type="internal" x="312.95" y="433.23" incLanes=":57_6_0 58_1 58_2" intLanes=":57_1_0 :57_2_0 :57_8_0 :57_9_0 :57_10_0 :57_11_0 :57_11_1 :57_c1_0 :57_c2_0"/>
    <junction id=":57_18_0" type="internal" x="306.09" y="431.73" incLanes=":57_7_0" intLanes=":57_2_0 :57_11_0 :57_11_1 :57_c1_0 :57_c2_0"/>
    <junction id=":57_19_0" type="internal" x="306.18" y="437.61" incLanes=":57_9_0 59_1" intLanes=":57_0_0 :57_1_0 :57_4_0 :57_4_1 :57_6_0 :57_11_0 :57_11_1 :57_13_0 :57_c2_0 :57_c3_0"/>
    <junction id=":57_20_0" type="internal" x="303.63" y="440.76" incLanes=":57_10_0" intLanes=":57_1_0 :57_6_0 :57_c2_0 :57_c3_0"/>
    <junction id=":57_21_0" type="internal" x="309.23" y="443.48" incLanes=":57_13_0 -220_1" intLanes=":57_1_0 :57_2_0 :57_3_0 :57_4_0 :57_4_1 :57_8_0 :57_9_0 :57_c0_0 :57_c3_0"/>
    <junction id=":583_8_0" type="internal" x="380.50" y="754.88" incLanes=":583_0_0" intLanes=":583_c0_0 :583_c2_0"/>
    <junction id=":583_9_0" type="internal" x="375.08" y="745.91" incLanes=":583_4_0 584_1" intLanes=":583_1_0 :583_1_1 :583_7_0 :583_c1_0 :583_c2_0"/>
    <junction id=":583_10_0" type="internal" x="369.63" y="750.72" incLanes=":583_5_0" intLanes=":583_1_0 :583_1_1 :583_c1_0 :583_c2_0"/>
    <junction id=":583_10_1" type="internal" x="372.45" y="748.38" incLanes=":583_5_1" intLanes=":583_1_0 :583_1_1 :583_c1_0 :583_c2_0"/>
    <junction id=":583_11_0" type="internal" x="382.99" y="750.98" incLanes=":583_7_0" intLanes=":583_1_0 :583_1_1 :583_3_0 :583_4_0 :583_c0_0 :583_c2_0"/>
    <junction id=":585_7_0" type="internal" x="566.95" y="780.49" incLanes=":585_2_0" intLanes=":585_6_0 :585_c0_0 :585_c1_0"/>
    <junction id=":585_7_1" type="internal" x="564.39" y="783.18" incLanes=":585_2_1" intLanes=":585_6_0 :585_c0_0 :585_c1_0"/>
    <junction id=":6_6_0" type="internal" x="471.82" y="793.99" incLanes=":6_1_0 -584_1" intLanes=":6_3_0 :6_4_0 :6_5_0 :6_c0_0 :6_c1_0"/>
    <junction id=":6_7_0" type="internal" x="466.01" y="787.80" incLanes=":6_4_0" intLanes=":6_1_0 :6_c1_0 :6_c2_0"/>
    <junction id=":627_8_0" type="internal" x="130.95" y="470.42" incLanes=":627_2_0 -1115_1 -1115_2" intLanes=":627_4_0 :627_6_0 :627_6_1 :627_c0_0 :627_c1_0"/>
    <junction id=":627_9_0" type="internal" x="125.64" y="465.13" incLanes=":627_3_0" intLanes=":627_6_0 :627_6_1 :627_c0_0 :627_c1_0"/>
    <junction id=":627_10_0" type="internal" x="128.12" y="474.91" incLanes=":627_4_0" intLanes=":627_0_0 :627_0_1 :627_2_0 :627_6_0 :627_6_1 :627_c1_0 :627_c2_0"/>
    <junction id=":627_11_0" type="internal" x="121.69" y="472.95" incLanes=":627_5_0" intLanes=":627_c1_0 :627_c2_0"/>
    <junction id=":66_8_0" type="internal" x="553.61" y="480.33" incLanes=":66_2_0" intLanes=":66_7_0 :66_c0_0 :66_c1_0"/>
    <junction id=":66_8_1" type="internal" x="549.97" y="481.33" incLanes=":66_2_1" intLanes=":66_7_0 :66_c0_0 :66_c1_0"/>
    <junction id=":66_9_0" type="internal" x="539.30" y="475.65" incLanes=":66_7_0 -189_1 -189_2" intLanes=":66_1_0 :66_2_0 :66_2_1 :66_4_0 :66_c0_0 :66_c2_0"/>
    <junction id=":766_4_0" type="internal" x="482.89" y="112.76" incLanes=":766_2_0" intLanes=":766_c0_0"/>
    <junction id=":766_4_1" type="internal" x="481.79" y="112.84" incLanes=":766_2_1" intLanes=":766_c0_0"/>
    <junction id=":886_12_0" type="internal" x="833.50" y="223.01" incLanes=":886_0_0" intLanes=":886_4_0 :886_8_0 :886_c0_0 :886_c3_0"/>
    <junction id=":886_13_0" type="internal" x="839.19" y="221.33" incLanes=":886_2_0 -1347_1" intLanes=":886_4_0 :886_5_0 :886_6_0 :886_7_0 :886_10_0 :886_11_0 :886_c0_0 :886_c1_0"/>
    <junction id=":886_14_0" type="internal" x="843.42" y="221.47" incLanes=":886_3_0" intLanes=":886_7_0 :886_11_0 :886_c0_0 :886_c1_0"/>
    <junction id=":886_15_0" type="internal" x="842.21" y="215.58" incLanes=":886_5_0 887_1" intLanes=":886_1_0 :886_2_0 :886_7_0 :886_8_0 :886_9_0 :886_10_0 :886_c1_0 :886_c2_0"/>
    <junction id=":886_16_0" type="internal" x="838.98" y="212.59" incLanes=":886_6_0" intLanes=":886_2_0 :886_10_0 :886_c1_0 :886_c2_0"/>
    <junction id=":886_17_0" type="internal" x="836.42" y="213.80" incLanes=":886_8_0 -1333_1" intLanes=":886_0_0 :886_1_0 :886_4_0 :886_5_0 :886_10_0 :886_11_0 :886_c2_0 :886_c3_0"/>
    <junction id=":886_18_0" type="internal" x="832.99" y="215.59" incLanes=":886_9_0" intLanes=":886_1_0 :886_5_0 :886_c2_0 :886_c3_0"/>
    <junction id=":886_19_0" type="internal" x="835.24" y="218.89" incLanes=":886_11_0 -1331_1" intLanes=":886_1_0 :886_2_0 :886_3_0 :886_4_0 :886_7_0 :886_8_0 :886_c0_0 :886_c3_0"/>

    <connection from="-1005" to="-50" fromLane="1" toLane="1" via=":49_2_0" dir="l" state="s"/>
    <connection from="-1115" to="1117" fromLane="1" toLane="1" via=":627_5_0" tl="627" linkIndex="5" dir="r" state="o"/>
    <connection from="-1115" to="-628" fromLane="1" toLane="1" via=":627_6_0" tl="627" linkIndex="6" dir="s" state="o"/>
    <connection from="-1115" to="-628" fromLane="2" toLane="2" via=":627_6_1" tl="627" linkIndex="7" dir="s" state="o"/>
    <connection from="-1117" to="-628" fromLane="1" toLane="1" via=":627_3_0" tl="627" linkIndex="3" dir="r" state="o"/>
    <connection from="-1117" to="1115" fromLane="1" toLane="2" via=":627_4_0" tl="627" linkIndex="4" dir="l" state="o"/>
    <connection from="-1331" to="1333" fromLane="1" toLane="1" via=":886_3_0" tl="886" linkIndex="3" dir="r" state="o"/>
    <connection from="-1331" to="-887" fromLane="1" toLane="1" via=":886_4_0" tl="886" linkIndex="4" dir="s" state="o"/>
    <connection from="-1331" to="1347" fromLane="2" toLane="1" via=":886_5_0" tl="886" linkIndex="5" dir="l" state="o"/>
    <connection from="-1333" to="-887" fromLane="1" toLane="1" via=":886_0_0" tl="886" linkIndex="0" dir="r" state="o"/>
    <connection from="-1333" to="1347" fromLane="1" toLane="1" via=":886_1_0" tl="886" linkIndex="1" dir="s" state="o"/>
    <connection from="-1333" to="1331" fromLane="2" toLane="1" via=":886_2_0" tl="886" linkIndex="2" dir="l" state="o"/>
    <connection from="-1347" to="1331" fromLane="1" toLane="1" via=":886_6_0" tl="886" linkIndex="6" dir="r" state="o"/>
    <connection from="-1347" to="1333" fromLane="1" toLane="1" via=":886_7_0" tl="886" linkIndex="7" dir="s" state="o"/>
    <connection from="-1347" to="-887" fromLane="1" toLane="1" via=":886_8_0" tl="886" linkIndex="8" dir="l" state="o"/>
    <connection from="-1453" to="1457" fromLane="1" toLane="1" via=":585_2_0" dir="r" state="m"/>
    <connection from="-1453" to="1457" fromLane="2" toLane="2" via=":585_2_1" dir="r" state="m"/>
    <connection from="-1453" to="-586" fromLane="2" toLane="1" via=":585_4_0" dir="l" state="m"/>
    <connection from="-1457" to="-586" fromLane="1" toLane="1" via=":585_0_0" dir="r" state="s"/>
    <connection from="-1457" to="1453" fromLane="1" toLane="2" via=":585_1_0" dir="l" state="s"/>
    <connection from="-1464" to="-181" fromLane="1" toLane="1" via=":180_1_0" dir="s" state="M"/>
    <connection from="-1468" to="1474" fromLane="1" toLane="1" via=":1114_0_0" tl="1114" linkIndex="0" dir="r" state="o"/>
    <connection from="-1468" to="-1115" fromLane="1" toLane="1" via=":1114_1_0" tl="1114" linkIndex="1" dir="s" state="o"/>
    <connection from="-1468" to="-1115" fromLane="2" toLane="2" via=":1114_1_1" tl="1114" linkIndex="2" dir="s" state="o"/>
    <connection from="-1474" to="-1115" fromLane="1" toLane="1" via=":1114_5_0" tl="1114" linkIndex="5" dir="r" state="o"/>
    <connection from="-1474" to="1468" fromLane="1" toLane="1" via=":1114_6_0" tl="1114" linkIndex="6" dir="l" state="o"/>
    <connection from="-1594" to="-439" fromLane="1" toLane="1" via=":438_2_0" tl="438" linkIndex="2" dir="r" state="o"/>
    <connection from="-1594" to="-593" fromLane="2" toLane="1" via=":438_3_0" tl="438" linkIndex="3" dir="l" state="o"/>
    <connection from="-1706" to="1714" fromLane="1" toLane="1" via=":1330_3_0" tl="1330" linkIndex="3" dir="R" state="o"/>
    <connection from="-1706" to="1714" fromLane="2" toLane="2" via=":1330_3_1" tl="1330" linkIndex="4" dir="R" state="o"/>
    <connection from="-1706" to="-1331" fromLane="2" toLane="1" via=":1330_5_0" tl="1330" linkIndex="5" dir="s" state="o"/>
    <connection from="-1706" to="-1331" fromLane="2" toLane="2" via=":1330_5_1" tl="1330" linkIndex="6" dir="s" state="o"/>
    <connection from="-1714" to="-1331" fromLane="1" toLane="1" via=":1330_0_0" tl="1330" linkIndex="0" dir="r" state="o"/>
    <connection from="-1714" to="1706" fromLane="1" toLane="1" via=":1330_1_0" tl="1330" linkIndex="1" dir="s" state="o"/>
    <connection from="-1714" to="1706" fromLane="2" toLane="2" via=":1330_1_1" tl="1330" linkIndex="2" dir="s" state="o"/>
    <connection from="-181" to="85" fromLane="1" toLane="1" via=":51_10_0" tl="51" linkIndex="10" dir="r" state="o"/>
    <connection from="-181" to="-52" fromLane="1" toLane="2" via=":51_11_0" tl="51" linkIndex="11" dir="s" state="o"/>
    <connection from="-181" to="73" fromLane="1" toLane="2" via=":51_12_0" tl="51" linkIndex="12" dir="l" state="o"/>
    <connection from="-183" to="-67" fromLane="1" toLane="1" via=":66_0_0" dir="r" state="s"/>
    <connection from="-183" to="189" fromLane="1" toLane="2" via=":66_1_0" dir="l" state="s"/>
    <connection from="-189" to="183" fromLane="1" toLane="1" via=":66_2_0" dir="r" state="m"/>
    <connection from="-189" to="183" fromLane="2" toLane="2" via=":66_2_1" dir="r" state="m"/>
    <connection from="-189" to="-67" fromLane="2" toLane="1" via=":66_4_0" dir="s" state="M"/>
    <connection from="-205" to="207" fromLane="1" toLane="1" via=":188_3_0" tl="188" linkIndex="3" dir="r" state="o"/>
    <connection from="-205" to="-189" fromLane="1" toLane="1" via=":188_4_0" tl="188" linkIndex="4" dir="l" state="o"/>
    <connection from="-205" to="-189" fromLane="2" toLane="2" via=":188_4_1" tl="188" linkIndex="5" dir="l" state="o"/>
    <connection from="-207" to="-189" fromLane="1" toLane="1" via=":188_0_0" tl="188" linkIndex="0" dir="s" state="o"/>
    <connection from="-207" to="-189" fromLane="2" toLane="2" via=":188_0_1" tl="188" linkIndex="1" dir="s" state="o"/>
    <connection from="-207" to="205" fromLane="2" toLane="1" via=":188_2_0" tl="188" linkIndex="2" dir="l" state="o"/>
    <connection from="-220" to="-59" fromLane="1" toLane="1" via=":57_3_0" tl="57" linkIndex="3" dir="r" state="o"/>
    <connection from="-220" to="-58" fromLane="1" toLane="1" via=":57_4_0" tl="57" linkIndex="4" dir="s" state="o"/>
    <connection from="-220" to="-58" fromLane="1" toLane="2" via=":57_4_1" tl="57" linkIndex="5" dir="s" state="o"/>
    <connection from="-220" to="-610" fromLane="1" toLane="1" via=":57_6_0" tl="57" linkIndex="6" dir="l" state="o"/>
    <connection from="-223" to="-205" fromLane="1" toLane="1" via=":204_2_0" dir="s" state="M"/>
    <connection from="-223" to="-205" fromLane="1" toLane="2" via=":204_2_1" dir="s" state="M"/>
    <connection from="-223" to="235" fromLane="1" toLane="1" via=":204_4_0" dir="l" state="m"/>
    <connection from="-235" to="223" fromLane="1" toLane="1" via=":204_5_0" dir="r" state="s"/>
    <connection from="-235" to="-205" fromLane="1" toLane="2" via=":204_6_0" dir="l" state="s"/>
    <connection from="-237" to="261" fromLane="1" toLane="1" via=":206_7_0" tl="206" linkIndex="7" dir="r" state="o"/>
    <connection from="-237" to="241" fromLane="1" toLane="1" via=":206_8_0" tl="206" linkIndex="8" dir="s" state="o"/>
    <connection from="-237" to="-207" fromLane="2" toLane="2" via=":206_9_0" tl="206" linkIndex="9" dir="l" state="o"/>
    <connection from="-241" to="-207" fromLane="1" toLane="1" via=":206_0_0" tl="206" linkIndex="0" dir="r" state="o"/>
    <connection from="-241" to="237" fromLane="1" toLane="1" via=":206_1_0" tl="206" linkIndex="1" dir="s" state="o"/>
    <connection from="-241" to="261" fromLane="2" toLane="2" via=":206_2_0" tl="206" linkIndex="2" dir="l" state="o"/>
    <connection from="-25" to="7" fromLane="1" toLane="1" via=":1_0_0" tl="1" linkIndex="0" dir="r" state="o"/>
    <connection from="-25" to="3" fromLane="1" toLane="1" via=":1_1_0" tl="1" linkIndex="1" dir="s" state="o"/>
    <connection from="-25" to="5" fromLane="1" toLane="2" via=":1_2_0" tl="1" linkIndex="2" dir="l" state="o"/>
    <connection from="-261" to="241" fromLane="1" toLane="1" via=":206_3_0" tl="206" linkIndex="3" dir="r" state="o"/>
    <connection from="-261" to="-207" fromLane="1" toLane="1" via=":206_4_0" tl="206" linkIndex="4" dir="s" state="o"/>
    <connection from="-261" to="-207" fromLane="2" toLane="2" via=":206_4_1" tl="206" linkIndex="5" dir="s" state="o"/>
    <connection from="-261" to="237" fromLane="2" toLane="1" via=":206_6_0" tl="206" linkIndex="6" dir="l" state="o"/>
    <connection from="-270" to="280" fromLane="1" toLane="1" via=":219_7_0" tl="219" linkIndex="7" dir="r" state="o"/>
    <connection from="-270" to="286" fromLane="1" toLane="1" via=":219_8_0" tl="219" linkIndex="8" dir="s" state="o"/>
    <connection from="-270" to="-220" fromLane="2" toLane="1" via=":219_9_0" tl="219" linkIndex="9" dir="l" state="o"/>
    <connection from="-280" to="286" fromLane="1" toLane="1" via=":219_4_0" tl="219" linkIndex="4" dir="r" state="o"/>
    <connection from="-280" to="-220" fromLane="1" toLane="1" via=":219_5_0" tl="219" linkIndex="5" dir="s" state="o"/>
    <connection from="-280" to="270" fromLane="1" toLane="2" via=":219_6_0" tl="219" linkIndex="6" dir="l" state="o"/>
    <connection from="-286" to="-220" fromLane="1" toLane="1" via=":219_0_0" tl="219" linkIndex="0" dir="r" state="o"/>
    <connection from="-286" to="270" fromLane="1" toLane="1" via=":219_1_0" tl="219" linkIndex="1" dir="s" state="o"/>
    <connection from="-286" to="270" fromLane="1" toLane="2" via=":219_1_1" tl="219" linkIndex="2" dir="s" state="o"/>
    <connection from="-286" to="280" fromLane="1" toLane="1" via=":219_3_0" tl="219" linkIndex="3" dir="l" state="o"/>
    <connection from="-293" to="303" fromLane="1" toLane="1" via=":222_4_0" tl="222" linkIndex="4" dir="s" state="o"/>
    <connection from="-293" to="303" fromLane="2" toLane="2" via=":222_4_1" tl="222" linkIndex="5" dir="s" state="o"/>
    <connection from="-293" to="-223" fromLane="2" toLane="1" via=":222_6_0" tl="222" linkIndex="6" dir="l" state="o"/>
    <connection from="-3" to="5" fromLane="1" toLane="1" via=":1_6_0" tl="1" linkIndex="6" dir="r" state="o"/>
    <connection from="-3" to="25" fromLane="1" toLane="1" via=":1_7_0" tl="1" linkIndex="7" dir="s" state="o"/>
    <connection from="-3" to="7" fromLane="1" toLane="1" via=":1_8_0" tl="1" linkIndex="8" dir="l" state="o"/>
    <connection from="-303" to="-223" fromLane="1" toLane="1" via=":222_2_0" tl="222" linkIndex="2" dir="r" state="o"/>
    <connection from="-303" to="293" fromLane="1" toLane="1" via=":222_3_0" tl="222" linkIndex="3" dir="s" state="o"/>
    <connection from="-304" to="-235" fromLane="1" toLane="1" via=":234_2_0" dir="r" state="m"/>
    <connection from="-31" to="45" fromLane="1" toLane="1" via=":2_4_0" dir="r" state="m"/>
    <connection from="-31" to="-3" fromLane="1" toLane="1" via=":2_5_0" dir="s" state="M"/>
    <connection from="-419" to="-270" fromLane="1" toLane="1" via=":269_6_0" tl="269" linkIndex="6" dir="s" state="o"/>
    <connection from="-419" to="-270" fromLane="1" toLane="2" via=":269_6_1" tl="269" linkIndex="7" dir="s" state="o"/>
    <connection from="-419" to="433" fromLane="1" toLane="1" via=":269_8_0" tl="269" linkIndex="8" dir="l" state="o"/>
    <connection from="-433" to="419" fromLane="1" toLane="1" via=":269_0_0" tl="269" linkIndex="0" dir="r" state="o"/>
    <connection from="-433" to="419" fromLane="2" toLane="2" via=":269_0_1" tl="269" linkIndex="1" dir="r" state="o"/>
    <connection from="-433" to="-270" fromLane="2" toLane="2" via=":269_2_0" tl="269" linkIndex="2" dir="l" state="o"/>
    <connection from="-439" to="441" fromLane="1" toLane="1" via=":279_4_0" dir="r" state="s"/>
    <connection from="-439" to="-280" fromLane="1" toLane="1" via=":279_5_0" dir="l" state="s"/>
    <connection from="-441" to="-280" fromLane="1" toLane="1" via=":279_2_0" dir="s" state="M"/>
    <connection from="-441" to="439" fromLane="1" toLane="2" via=":279_3_0" dir="l" state="m"/>
    <connection from="-45" to="-3" fromLane="1" toLane="1" via=":2_2_0" dir="r" state="s"/>
    <connection from="-45" to="31" fromLane="1" toLane="1" via=":2_3_0" dir="l" state="s"/>
    <connection from="-465" to="-304" fromLane="1" toLane="1" via=":285_2_0" dir="r" state="s"/>
    <connection from="-465" to="-286" fromLane="1" toLane="1" via=":285_3_0" dir="s" state="s"/>
    <connection from="-471" to="-303" fromLane="1" toLane="1" via=":302_0_0" tl="302" linkIndex="0" dir="r" state="o"/>
    <connection from="-471" to="477" fromLane="1" toLane="1" via=":302_1_0" tl="302" linkIndex="1" dir="s" state="o"/>
    <connection from="-471" to="473" fromLane="2" toLane="2" via=":302_2_0" tl="302" linkIndex="2" dir="l" state="o"/>
    <connection from="-473" to="471" fromLane="1" toLane="1" via=":302_3_0" tl="302" linkIndex="3" dir="r" state="o"/>
    <connection from="-473" to="-303" fromLane="1" toLane="1" via=":302_4_0" tl="302" linkIndex="4" dir="s" state="o"/>
    <connection from="-473" to="477" fromLane="2" toLane="1" via=":302_5_0" tl="302" linkIndex="5" dir="l" state="o"/>
    <connection from="-477" to="473" fromLane="1" toLane="1" via=":302_6_0" tl="302" linkIndex="6" dir="r" state="o"/>
    <connection from="-477" to="471" fromLane="1" toLane="1" via=":302_7_0" tl="302" linkIndex="7" dir="s" state="o"/>
    <connection from="-477" to="471" fromLane="1" toLane="2" via=":302_7_1" tl="302" linkIndex="8" dir="s" state="o"/>
    <connection from="-477" to="-303" fromLane="1" toLane="1" via=":302_9_0" tl="302" linkIndex="9" dir="l" state="o"/>
    <connection from="-5" to="25" fromLane="1" toLane="1" via=":1_3_0" tl="1" linkIndex="3" dir="r" state="o"/>
    <connection from="-5" to="7" fromLane="1" toLane="1" via=":1_4_0" tl="1" linkIndex="4" dir="s" state="o"/>
    <connection from="-5" to="3" fromLane="2" toLane="1" via=":1_5_0" tl="1" linkIndex="5" dir="l" state="o"/>
    <connection from="-50" to="58" fromLane="1" toLane="1" via=":30_8_0" tl="30" linkIndex="8" dir="r" state="o"/>
    <connection from="-50" to="-31" fromLane="1" toLane="1" via=":30_9_0" tl="30" linkIndex="9" dir="s" state="o"/>
    <connection from="-50" to="52" fromLane="1" toLane="2" via=":30_10_0" tl="30" linkIndex="10" dir="l" state="o"/>
    <connection from="-52" to="50" fromLane="1" toLane="1" via=":30_11_0" tl="30" linkIndex="11" dir="r" state="o"/>
    <connection from="-52" to="58" fromLane="1" toLane="1" via=":30_12_0" tl="30" linkIndex="12" dir="s" state="o"/>
    <connection from="-52" to="58" fromLane="2" toLane="2" via=":30_12_1" tl="30" linkIndex="13" dir="s" state="o"/>
    <connection from="-52" to="-31" fromLane="2" toLane="1" via=":30_14_0" tl="30" linkIndex="14" dir="l" state="o"/>
    <connection from="-58" to="-31" fromLane="1" toLane="1" via=":30_4_0" tl="30" linkIndex="4" dir="r" state="o"/>
    <connection from="-58" to="52" fromLane="1" toLane="1" via=":30_5_0" tl="30" linkIndex="5" dir="s" state="o"/>
    <connection from="-58" to="52" fromLane="2" toLane="2" via=":30_5_1" tl="30" linkIndex="6" dir="s" state="o"/>
    <connection from="-58" to="50" fromLane="2" toLane="2" via=":30_7_0" tl="30" linkIndex="7" dir="l" state="o"/>
    <connection from="-584" to="-7" fromLane="1" toLane="1" via=":6_4_0" dir="r" state="m"/>
    <connection from="-584" to="586" fromLane="1" toLane="1" via=":6_5_0" dir="s" state="M"/>
    <connection from="-586" to="584" fromLane="1" toLane="1" via=":6_0_0" dir="s" state="M"/>
    <connection from="-586" to="-7" fromLane="1" toLane="1" via=":6_1_0" dir="l" state="m"/>
    <connection from="-59" to="67" fromLane="1" toLane="1" via=":44_2_0" dir="s" state="s"/>
    <connection from="-59" to="-45" fromLane="1" toLane="1" via=":44_3_0" dir="l" state="s"/>
    <connection from="-593" to="-419" fromLane="1" toLane="1" via=":418_3_0" tl="418" linkIndex="3" dir="r" state="o"/>
    <connection from="-593" to="599" fromLane="1" toLane="1" via=":418_4_0" tl="418" linkIndex="4" dir="s" state="o"/>
    <connection from="-593" to="599" fromLane="1" toLane="2" via=":418_4_1" tl="418" linkIndex="5" dir="s" state="o"/>
    <connection from="-593" to="609" fromLane="1" toLane="1" via=":418_6_0" tl="418" linkIndex="6" dir="l" state="o"/>
    <connection from="-599" to="609" fromLane="1" toLane="1" via=":418_10_0" tl="418" linkIndex="10" dir="r" state="o"/>
    <connection from="-599" to="593" fromLane="1" toLane="1" via=":418_11_0" tl="418" linkIndex="11" dir="s" state="o"/>
    <connection from="-599" to="593" fromLane="2" toLane="2" via=":418_11_1" tl="418" linkIndex="12" dir="s" state="o"/>
    <connection from="-599" to="-419" fromLane="2" toLane="1" via=":418_13_0" tl="418" linkIndex="13" dir="l" state="o"/>
    <connection from="-609" to="593" fromLane="1" toLane="1" via=":418_7_0" tl="418" linkIndex="7" dir="r" state="o"/>
    <connection from="-609" to="-419" fromLane="1" toLane="1" via=":418_8_0" tl="418" linkIndex="8" dir="s" state="o"/>
    <connection from="-609" to="599" fromLane="2" toLane="2" via=":418_9_0" tl="418" linkIndex="9" dir="l" state="o"/>
    <connection from="-610" to="628" fromLane="1" toLane="1" via=":432_0_0" dir="r" state="m"/>
    <connection from="-610" to="-433" fromLane="1" toLane="2" via=":432_1_0" dir="l" state="m"/>
    <connection from="-628" to="-433" fromLane="1" toLane="1" via=":432_4_0" dir="r" state="m"/>
    <connection from="-628" to="610" fromLane="1" toLane="1" via=":432_5_0" dir="l" state="m"/>
    <connection from="-628" to="610" fromLane="2" toLane="2" via=":432_5_1" dir="l" state="m"/>
    <connection from="-67" to="-45" fromLane="1" toLane="1" via=":44_0_0" dir="r" state="s"/>
    <connection from="-67" to="59" fromLane="1" toLane="1" via=":44_1_0" dir="s" state="s"/>
    <connection from="-7" to="3" fromLane="1" toLane="1" via=":1_9_0" tl="1" linkIndex="9" dir="r" state="o"/>
    <connection from="-7" to="5" fromLane="1" toLane="1" via=":1_10_0" tl="1" linkIndex="10" dir="s" state="o"/>
    <connection from="-7" to="5" fromLane="1" toLane="2" via=":1_10_1" tl="1" linkIndex="11" dir="s" state="o"/>
    <connection from="-7" to="25" fromLane="1" toLane="1" via=":1_12_0" tl="1" linkIndex="12" dir="l" state="o"/>
    <connection from="-73" to="181" fromLane="1" toLane="1" via=":51_0_0" tl="51" linkIndex="0" dir="r" state="o"/>
    <connection from="-73" to="85" fromLane="1" toLane="1" via=":51_1_0" tl="51" linkIndex="1" dir="R" state="o"/>
    <connection from="-73" to="85" fromLane="2" toLane="2" via=":51_1_1" tl="51" linkIndex="2" dir="R" state="o"/>
    <connection from="-73" to="-52" fromLane="2" toLane="2" via=":51_3_0" tl="51" linkIndex="3" dir="l" state="o"/>
    <connection from="-736" to="-441" fromLane="1" toLane="1" via=":440_0_0" tl="440" linkIndex="0" dir="r" state="o"/>
    <connection from="-736" to="740" fromLane="1" toLane="1" via=":440_1_0" tl="440" linkIndex="1" dir="s" state="o"/>
    <connection from="-736" to="740" fromLane="1" toLane="2" via=":440_1_1" tl="440" linkIndex="2" dir="s" state="o"/>
    <connection from="-736" to="742" fromLane="1" toLane="1" via=":440_3_0" tl="440" linkIndex="3" dir="l" state="o"/>
    <connection from="-740" to="742" fromLane="1" toLane="1" via=":440_7_0" tl="440" linkIndex="7" dir="r" state="o"/>
    <connection from="-740" to="736" fromLane="1" toLane="1" via=":440_8_0" tl="440" linkIndex="8" dir="s" state="o"/>
    <connection from="-740" to="736" fromLane="2" toLane="2" via=":440_8_1" tl="440" linkIndex="9" dir="s" state="o"/>
    <connection from="-740" to="-441" fromLane="2" toLane="1" via=":440_10_0" tl="440" linkIndex="10" dir="l" state="o"/>
    <connection from="-742" to="736" fromLane="1" toLane="1" via=":440_4_0" tl="440" linkIndex="4" dir="r" state="o"/>
    <connection from="-742" to="-441" fromLane="1" toLane="1" via=":440_5_0" tl="440" linkIndex="5" dir="s" state="o"/>
    <connection from="-742" to="740" fromLane="2" toLane="2" via=":440_6_0" tl="440" linkIndex="6" dir="l" state="o"/>
    <connection from="-743" to="767" fromLane="1" toLane="1" via=":464_2_0" dir="r" state="s"/>
    <connection from="-743" to="-465" fromLane="1" toLane="1" via=":464_3_0" dir="l" state="s"/>
    <connection from="-767" to="-465" fromLane="1" toLane="1" via=":464_0_0" dir="L" state="M"/>
    <connection from="-767" to="743" fromLane="2" toLane="2" via=":464_1_0" dir="l" state="m"/>
    <connection from="-85" to="-52" fromLane="1" toLane="1" via=":51_7_0" tl="51" linkIndex="7" dir="s" state="o"/>
    <connection from="-85" to="73" fromLane="1" toLane="2" via=":51_8_0" tl="51" linkIndex="8" dir="L" state="o"/>
    <connection from="-85" to="181" fromLane="1" toLane="1" via=":51_9_0" tl="51" linkIndex="9" dir="l" state="o"/>
    <connection from="-872" to="878" fromLane="1" toLane="1" via=":476_4_0" tl="476" linkIndex="4" dir="r" state="o"/>
    <connection from="-872" to="-477" fromLane="2" toLane="1" via=":476_5_0" tl="476" linkIndex="5" dir="s" state="o"/>
    <connection from="-878" to="-477" fromLane="1" toLane="1" via=":476_2_0" tl="476" linkIndex="2" dir="r" state="o"/>
    <connection from="-878" to="872" fromLane="2" toLane="1" via=":476_3_0" tl="476" linkIndex="3" dir="l" state="o"/>
    <connection from="-879" to="887" fromLane="1" toLane="1" via=":236_4_0" dir="r" state="m"/>
    <connection from="-879" to="-237" fromLane="1" toLane="1" via=":236_5_0" dir="s" state="M"/>
    <connection from="-879" to="-237" fromLane="2" toLane="2" via=":236_5_1" dir="s" state="M"/>
    <connection from="-887" to="-237" fromLane="1" toLane="1" via=":236_2_0" dir="r" state="s"/>
    <connection from="-887" to="879" fromLane="1" toLane="1" via=":236_3_0" dir="l" state="s"/>
    <connection from="-891" to="-584" fromLane="1" toLane="1" via=":583_3_0" tl="583" linkIndex="3" dir="s" state="o"/>
    <connection from="-891" to="895" fromLane="2" toLane="2" via=":583_4_0" tl="583" linkIndex="4" dir="l" state="o"/>
    <connection from="-895" to="891" fromLane="1" toLane="1" via=":583_5_0" tl="583" linkIndex="5" dir="r" state="o"/>
    <connection from="-895" to="891" fromLane="2" toLane="2" via=":583_5_1" tl="583" linkIndex="6" dir="r" state="o"/>
    <connection from="-895" to="-584" fromLane="2" toLane="1" via=":583_7_0" tl="583" linkIndex="7" dir="l" state="o"/>
    <connection from="1115" to="1468" fromLane="1" toLane="1" via=":1114_3_0" tl="1114" linkIndex="3" dir="s" state="o"/>
    <connection from="1115" to="1474" fromLane="2" toLane="2" via=":1114_4_0" tl="1114" linkIndex="4" dir="l" state="o"/>
    <connection from="1331" to="1706" fromLane="1" toLane="1" via=":1330_7_0" tl="1330" linkIndex="7" dir="s" state="o"/>
    <connection from="1331" to="1714" fromLane="1" toLane="2" via=":1330_8_0" tl="1330" linkIndex="8" dir="l" state="o"/>
    <connection from="1453" to="-25" fromLane="1" toLane="1" via=":24_2_0" dir="r" state="m"/>
    <connection from="1468" to="-85" fromLane="1" toLane="1" via=":84_2_0" dir="r" state="s"/>
    <connection from="181" to="1464" fromLane="1" toLane="1" via=":180_0_0" dir="s" state="M"/>
    <connection from="183" to="-5" fromLane="1" toLane="1" via=":4_0_0" dir="l" state="M"/>
    <connection from="183" to="-5" fromLane="2" toLane="2" via=":4_0_1" dir="l" state="M"/>
    <connection from="189" to="205" fromLane="1" toLane="1" via=":188_6_0" tl="188" linkIndex="6" dir="r" state="o"/>
    <connection from="189" to="207" fromLane="2" toLane="1" via=":188_7_0" tl="188" linkIndex="7" dir="s" state="o"/>
    <connection from="205" to="235" fromLane="1" toLane="1" via=":204_0_0" dir="r" state="m"/>
    <connection from="205" to="223" fromLane="1" toLane="2" via=":204_1_0" dir="s" state="M"/>
    <connection from="207" to="237" fromLane="1" toLane="1" via=":206_10_0" tl="206" linkIndex="10" dir="r" state="o"/>
    <connection from="207" to="261" fromLane="1" toLane="1" via=":206_11_0" tl="206" linkIndex="11" dir="s" state="o"/>
    <connection from="207" to="261" fromLane="1" toLane="2" via=":206_11_1" tl="206" linkIndex="12" dir="s" state="o"/>
    <connection from="207" to="241" fromLane="1" toLane="1" via=":206_13_0" tl="206" linkIndex="13" dir="l" state="o"/>
    <connection from="220" to="270" fromLane="1" toLane="1" via=":219_10_0" tl="219" linkIndex="10" dir="r" state="o"/>
    <connection from="220" to="280" fromLane="1" toLane="1" via=":219_11_0" tl="219" linkIndex="11" dir="s" state="o"/>
    <connection from="220" to="286" fromLane="2" toLane="1" via=":219_12_0" tl="219" linkIndex="12" dir="l" state="o"/>
    <connection from="223" to="293" fromLane="1" toLane="1" via=":222_0_0" tl="222" linkIndex="0" dir="r" state="o"/>
    <connection from="223" to="303" fromLane="2" toLane="2" via=":222_1_0" tl="222" linkIndex="1" dir="l" state="o"/>
    <connection from="235" to="304" fromLane="1" toLane="1" via=":234_0_0" dir="l" state="M"/>
    <connection from="235" to="304" fromLane="1" toLane="2" via=":234_0_1" dir="l" state="M"/>
    <connection from="237" to="879" fromLane="1" toLane="1" via=":236_0_0" dir="s" state="M"/>
    <connection from="237" to="887" fromLane="1" toLane="1" via=":236_1_0" dir="l" state="m"/>
    <connection from="25" to="-1453" fromLane="1" toLane="1" via=":24_0_0" dir="l" state="M"/>
    <connection from="25" to="-1453" fromLane="1" toLane="2" via=":24_0_1" dir="l" state="M"/>
    <connection from="270" to="433" fromLane="1" toLane="1" via=":269_3_0" tl="269" linkIndex="3" dir="r" state="o"/>
    <connection from="270" to="419" fromLane="1" toLane="1" via=":269_4_0" tl="269" linkIndex="4" dir="s" state="o"/>
    <connection from="270" to="419" fromLane="2" toLane="2" via=":269_4_1" tl="269" linkIndex="5" dir="s" state="o"/>
    <connection from="280" to="439" fromLane="1" toLane="1" via=":279_0_0" dir="r" state="m"/>
    <connection from="280" to="441" fromLane="1" toLane="2" via=":279_1_0" dir="s" state="M"/>
    <connection from="286" to="465" fromLane="1" toLane="1" via=":285_4_0" dir="s" state="s"/>
    <connection from="286" to="-304" fromLane="1" toLane="1" via=":285_5_0" dir="l" state="s"/>
    <connection from="3" to="31" fromLane="1" toLane="1" via=":2_0_0" dir="s" state="M"/>
    <connection from="3" to="45" fromLane="1" toLane="2" via=":2_1_0" dir="l" state="m"/>
    <connection from="303" to="477" fromLane="1" toLane="1" via=":302_10_0" tl="302" linkIndex="10" dir="r" state="o"/>
    <connection from="303" to="473" fromLane="1" toLane="1" via=":302_11_0" tl="302" linkIndex="11" dir="s" state="o"/>
    <connection from="303" to="473" fromLane="2" toLane="2" via=":302_11_1" tl="302" linkIndex="12" dir="s" state="o"/>
    <connection from="303" to="471" fromLane="2" toLane="2" via=":302_13_0" tl="302" linkIndex="13" dir="l" state="o"/>
    <connection from="304" to="-286" fromLane="1" toLane="1" via=":285_0_0" dir="r" state="m"/>
    <connection from="304" to="465" fromLane="2" toLane="1" via=":285_1_0" dir="l" state="m"/>
    <connection from="31" to="52" fromLane="1" toLane="1" via=":30_0_0" tl="30" linkIndex="0" dir="r" state="o"/>
    <connection from="31" to="50" fromLane="1" toLane="1" via=":30_1_0" tl="30" linkIndex="1" dir="s" state="o"/>
    <connection from="31" to="50" fromLane="1" toLane="2" via=":30_1_1" tl="30" linkIndex="2" dir="s" state="o"/>
    <connection from="31" to="58" fromLane="1" toLane="2" via=":30_3_0" tl="30" linkIndex="3" dir="l" state="o"/>
    <connection from="419" to="599" fromLane="1" toLane="1" via=":418_0_0" tl="418" linkIndex="0" dir="r" state="o"/>
    <connection from="419" to="609" fromLane="1" toLane="1" via=":418_1_0" tl="418" linkIndex="1" dir="s" state="o"/>
    <connection from="419" to="593" fromLane="2" toLane="2" via=":418_2_0" tl="418" linkIndex="2" dir="l" state="o"/>
    <connection from="433" to="610" fromLane="1" toLane="1" via=":432_2_0" dir="r" state="s"/>
    <connection from="433" to="628" fromLane="1" toLane="2" via=":432_3_0" dir="l" state="s"/>
    <connection from="439" to="-593" fromLane="1" toLane="1" via=":438_0_0" tl="438" linkIndex="0" dir="s" state="o"/>
    <connection from="439" to="1594" fromLane="2" toLane="1" via=":438_1_0" tl="438" linkIndex="1" dir="l" state="o"/>
    <connection from="441" to="740" fromLane="1" toLane="1" via=":440_11_0" tl="440" linkIndex="11" dir="r" state="o"/>
    <connection from="441" to="742" fromLane="1" toLane="1" via=":440_12_0" tl="440" linkIndex="12" dir="s" state="o"/>
    <connection from="441" to="736" fromLane="2" toLane="2" via=":440_13_0" tl="440" linkIndex="13" dir="l" state="o"/>
    <connection from="45" to="59" fromLane="1" toLane="1" via=":44_4_0" dir="r" state="m"/>
    <connection from="45" to="67" fromLane="2" toLane="1" via=":44_5_0" dir="l" state="m"/>
    <connection from="465" to="743" fromLane="1" toLane="1" via=":464_4_0" dir="r" state="m"/>
    <connection from="465" to="767" fromLane="1" toLane="1" via=":464_5_0" dir="R" state="M"/>
    <connection from="471" to="-879" fromLane="1" toLane="1" via=":470_2_0" dir="l" state="m"/>
    <connection from="471" to="-879" fromLane="2" toLane="2" via=":470_2_1" dir="l" state="m"/>
    <connection from="477" to="872" fromLane="1" toLane="1" via=":476_0_0" tl="476" linkIndex="0" dir="s" state="o"/>
    <connection from="477" to="878" fromLane="1" toLane="1" via=":476_1_0" tl="476" linkIndex="1" dir="l" state="o"/>
    <connection from="5" to="-183" fromLane="1" toLane="1" via=":4_2_0" dir="r" state="m"/>
    <connection from="50" to="1005" fromLane="1" toLane="1" via=":49_0_0" dir="r" state="M"/>
    <connection from="50" to="1005" fromLane="2" toLane="2" via=":49_0_1" dir="r" state="M"/>
    <connection from="52" to="73" fromLane="1" toLane="1" via=":51_4_0" tl="51" linkIndex="4" dir="r" state="o"/>
    <connection from="52" to="181" fromLane="1" toLane="1" via=":51_5_0" tl="51" linkIndex="5" dir="s" state="o"/>
    <connection from="52" to="85" fromLane="2" toLane="2" via=":51_6_0" tl="51" linkIndex="6" dir="L" state="o"/>
    <connection from="58" to="-610" fromLane="1" toLane="1" via=":57_10_0" tl="57" linkIndex="10" dir="r" state="o"/>
    <connection from="58" to="220" fromLane="1" toLane="1" via=":57_11_0" tl="57" linkIndex="11" dir="s" state="o"/>
    <connection from="58" to="220" fromLane="2" toLane="2" via=":57_11_1" tl="57" linkIndex="12" dir="s" state="o"/>
    <connection from="58" to="-59" fromLane="2" toLane="1" via=":57_13_0" tl="57" linkIndex="13" dir="l" state="o"/>
    <connection from="584" to="895" fromLane="1" toLane="1" via=":583_0_0" tl="583" linkIndex="0" dir="r" state="o"/>
    <connection from="584" to="891" fromLane="1" toLane="1" via=":583_1_0" tl="583" linkIndex="1" dir="s" state="o"/>
    <connection from="584" to="891" fromLane="1" toLane="2" via=":583_1_1" tl="583" linkIndex="2" dir="s" state="o"/>
    <connection from="586" to="1453" fromLane="1" toLane="1" via=":585_5_0" dir="r" state="s"/>
    <connection from="586" to="1457" fromLane="1" toLane="2" via=":585_6_0" dir="l" state="s"/>
    <connection from="59" to="-58" fromLane="1" toLane="1" via=":57_0_0" tl="57" linkIndex="0" dir="r" state="o"/>
    <connection from="59" to="-610" fromLane="1" toLane="1" via=":57_1_0" tl="57" linkIndex="1" dir="s" state="o"/>
    <connection from="59" to="220" fromLane="1" toLane="2" via=":57_2_0" tl="57" linkIndex="2" dir="l" state="o"/>
    <connection from="593" to="1594" fromLane="1" toLane="1" via=":438_4_0" tl="438" linkIndex="4" dir="r" state="o"/>
    <connection from="593" to="-439" fromLane="2" toLane="1" via=":438_5_0" tl="438" linkIndex="5" dir="s" state="o"/>
    <connection from="610" to="220" fromLane="1" toLane="1" via=":57_7_0" tl="57" linkIndex="7" dir="r" state="o"/>
    <connection from="610" to="-59" fromLane="1" toLane="1" via=":57_8_0" tl="57" linkIndex="8" dir="s" state="o"/>
    <connection from="610" to="-58" fromLane="2" toLane="2" via=":57_9_0" tl="57" linkIndex="9" dir="l" state="o"/>
    <connection from="628" to="1115" fromLane="1" toLane="1" via=":627_0_0" tl="627" linkIndex="0" dir="s" state="o"/>
    <connection from="628" to="1115" fromLane="2" toLane="2" via=":627_0_1" tl="627" linkIndex="1" dir="s" state="o"/>
    <connection from="628" to="1117" fromLane="2" toLane="2" via=":627_2_0" tl="627" linkIndex="2" dir="l" state="o"/>
    <connection from="67" to="189" fromLane="1" toLane="1" via=":66_5_0" dir="s" state="M"/>
    <connection from="67" to="189" fromLane="1" toLane="2" via=":66_5_1" dir="s" state="M"/>
    <connection from="67" to="183" fromLane="1" toLane="2" via=":66_7_0" dir="l" state="m"/>
    <connection from="7" to="586" fromLane="1" toLane="1" via=":6_2_0" dir="r" state="s"/>
    <connection from="7" to="584" fromLane="1" toLane="1" via=":6_3_0" dir="l" state="s"/>
    <connection from="73" to="-891" fromLane="1" toLane="1" via=":72_2_0" dir="s" state="M"/>
    <connection from="73" to="-891" fromLane="2" toLane="2" via=":72_2_1" dir="s" state="M"/>
    <connection from="736" to="-743" fromLane="1" toLane="1" via=":735_1_0" dir="s" state="M"/>
    <connection from="743" to="-736" fromLane="1" toLane="1" via=":735_0_0" dir="s" state="M"/>
    <connection from="767" to="-872" fromLane="1" toLane="1" via=":766_0_0" dir="l" state="M"/>
    <connection from="767" to="-872" fromLane="1" toLane="2" via=":766_0_1" dir="l" state="M"/>
    <connection from="85" to="-1468" fromLane="1" toLane="1" via=":84_0_0" dir="l" state="M"/>
    <connection from="85" to="-1468" fromLane="2" toLane="2" via=":84_0_1" dir="l" state="M"/>
    <connection from="872" to="-767" fromLane="1" toLane="1" via=":766_2_0" dir="r" state="m"/>
    <connection from="872" to="-767" fromLane="1" toLane="2" via=":766_2_1" dir="r" state="m"/>
    <connection from="879" to="-471" fromLane="1" toLane="1" via=":470_0_0" dir="r" state="M"/>
    <connection from="879" to="-471" fromLane="1" toLane="2" via=":470_0_1" dir="r" state="M"/>
    <connection from="887" to="1347" fromLane="1" toLane="1" via=":886_9_0" tl="886" linkIndex="9" dir="r" state="o"/>
    <connection from="887" to="1331" fromLane="1" toLane="1" via=":886_10_0" tl="886" linkIndex="10" dir="s" state="o"/>
    <connection from="887" to="1333" fromLane="1" toLane="1" via=":886_11_0" tl="886" linkIndex="11" dir="l" state="o"/>
    <connection from="891" to="-73" fromLane="1" toLane="1" via=":72_0_0" dir="s" state="M"/>
    <connection from="891" to="-73" fromLane="2" toLane="2" via=":72_0_1" dir="s" state="M"/>

    <connection from=":1_0" to="7" fromLane="0" toLane="1" via=":1_13_0" dir="r" state="m"/>
    <connection from=":1_13" to="7" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":1_1" to="3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1_2" to="5" fromLane="0" toLane="2" via=":1_14_0" dir="l" state="m"/>
    <connection from=":1_14" to="5" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":1_3" to="25" fromLane="0" toLane="1" via=":1_15_0" dir="r" state="m"/>
    <connection from=":1_15" to="25" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":1_4" to="7" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1_5" to="3" fromLane="0" toLane="1" via=":1_16_0" dir="l" state="m"/>
    <connection from=":1_16" to="3" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":1_6" to="5" fromLane="0" toLane="1" via=":1_17_0" dir="r" state="m"/>
    <connection from=":1_17" to="5" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":1_7" to="25" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1_8" to="7" fromLane="0" toLane="1" via=":1_18_0" dir="l" state="m"/>
    <connection from=":1_18" to="7" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":1_9" to="3" fromLane="0" toLane="1" via=":1_19_0" dir="r" state="m"/>
    <connection from=":1_19" to="3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":1_10" to="5" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1_10" to="5" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1_12" to="25" fromLane="0" toLane="1" via=":1_20_0" dir="l" state="m"/>
    <connection from=":1_20" to="25" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":1114_0" to="1474" fromLane="0" toLane="1" via=":1114_7_0" dir="r" state="m"/>
    <connection from=":1114_7" to="1474" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":1114_1" to="-1115" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1114_1" to="-1115" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1114_3" to="1468" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1114_4" to="1474" fromLane="0" toLane="2" via=":1114_8_0" dir="l" state="m"/>
    <connection from=":1114_8" to="1474" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":1114_5" to="-1115" fromLane="0" toLane="1" via=":1114_9_0" dir="r" state="m"/>
    <connection from=":1114_9" to="-1115" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":1114_6" to="1468" fromLane="0" toLane="1" via=":1114_10_0" dir="l" state="m"/>
    <connection from=":1114_10" to="1468" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":1330_0" to="-1331" fromLane="0" toLane="1" via=":1330_9_0" dir="r" state="m"/>
    <connection from=":1330_9" to="-1331" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":1330_1" to="1706" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1330_1" to="1706" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1330_3" to="1714" fromLane="0" toLane="1" via=":1330_10_0" dir="R" state="m"/>
    <connection from=":1330_10" to="1714" fromLane="0" toLane="1" dir="R" state="m"/>
    <connection from=":1330_3" to="1714" fromLane="1" toLane="2" via=":1330_10_1" dir="R" state="m"/>
    <connection from=":1330_10" to="1714" fromLane="1" toLane="2" dir="R" state="m"/>
    <connection from=":1330_5" to="-1331" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1330_5" to="-1331" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1330_7" to="1706" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1330_8" to="1714" fromLane="0" toLane="2" via=":1330_11_0" dir="l" state="m"/>
    <connection from=":1330_11" to="1714" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":180_0" to="1464" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":180_1" to="-181" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":188_0" to="-189" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":188_0" to="-189" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":188_2" to="205" fromLane="0" toLane="1" via=":188_8_0" dir="l" state="m"/>
    <connection from=":188_8" to="205" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":188_3" to="207" fromLane="0" toLane="1" via=":188_9_0" dir="r" state="m"/>
    <connection from=":188_9" to="207" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":188_4" to="-189" fromLane="0" toLane="1" via=":188_10_0" dir="l" state="m"/>
    <connection from=":188_10" to="-189" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":188_4" to="-189" fromLane="1" toLane="2" via=":188_10_1" dir="l" state="m"/>
    <connection from=":188_10" to="-189" fromLane="1" toLane="2" dir="l" state="m"/>
    <connection from=":188_6" to="205" fromLane="0" toLane="1" via=":188_11_0" dir="r" state="m"/>
    <connection from=":188_11" to="205" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":188_7" to="207" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":2_0" to="31" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":2_1" to="45" fromLane="0" toLane="2" via=":2_6_0" dir="l" state="m"/>
    <connection from=":2_6" to="45" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":2_2" to="-3" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":2_3" to="31" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":2_4" to="45" fromLane="0" toLane="1" via=":2_7_0" dir="r" state="m"/>
    <connection from=":2_7" to="45" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":2_5" to="-3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":204_0" to="235" fromLane="0" toLane="1" via=":204_7_0" dir="r" state="m"/>
    <connection from=":204_7" to="235" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":204_1" to="223" fromLane="0" toLane="2" dir="s" state="M"/>
    <connection from=":204_2" to="-205" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":204_2" to="-205" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":204_4" to="235" fromLane="0" toLane="1" via=":204_8_0" dir="l" state="m"/>
    <connection from=":204_8" to="235" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":204_5" to="223" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":204_6" to="-205" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":206_0" to="-207" fromLane="0" toLane="1" via=":206_14_0" dir="r" state="m"/>
    <connection from=":206_14" to="-207" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":206_1" to="237" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":206_2" to="261" fromLane="0" toLane="2" via=":206_15_0" dir="l" state="m"/>
    <connection from=":206_15" to="261" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":206_3" to="241" fromLane="0" toLane="1" via=":206_16_0" dir="r" state="m"/>
    <connection from=":206_16" to="241" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":206_4" to="-207" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":206_4" to="-207" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":206_6" to="237" fromLane="0" toLane="1" via=":206_17_0" dir="l" state="m"/>
    <connection from=":206_17" to="237" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":206_7" to="261" fromLane="0" toLane="1" via=":206_18_0" dir="r" state="m"/>
    <connection from=":206_18" to="261" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":206_8" to="241" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":206_9" to="-207" fromLane="0" toLane="2" via=":206_19_0" dir="l" state="m"/>
    <connection from=":206_19" to="-207" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":206_10" to="237" fromLane="0" toLane="1" via=":206_20_0" dir="r" state="m"/>
    <connection from=":206_20" to="237" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":206_11" to="261" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":206_11" to="261" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":206_13" to="241" fromLane="0" toLane="1" via=":206_21_0" dir="l" state="m"/>
    <connection from=":206_21" to="241" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":219_0" to="-220" fromLane="0" toLane="1" via=":219_13_0" dir="r" state="m"/>
    <connection from=":219_13" to="-220" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":219_1" to="270" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":219_1" to="270" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":219_3" to="280" fromLane="0" toLane="1" via=":219_14_0" dir="l" state="m"/>
    <connection from=":219_14" to="280" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":219_4" to="286" fromLane="0" toLane="1" via=":219_15_0" dir="r" state="m"/>
    <connection from=":219_15" to="286" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":219_5" to="-220" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":219_6" to="270" fromLane="0" toLane="2" via=":219_16_0" dir="l" state="m"/>
    <connection from=":219_16" to="270" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":219_7" to="280" fromLane="0" toLane="1" via=":219_17_0" dir="r" state="m"/>
    <connection from=":219_17" to="280" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":219_8" to="286" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":219_9" to="-220" fromLane="0" toLane="1" via=":219_18_0" dir="l" state="m"/>
    <connection from=":219_18" to="-220" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":219_10" to="270" fromLane="0" toLane="1" via=":219_19_0" dir="r" state="m"/>
    <connection from=":219_19" to="270" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":219_11" to="280" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":219_12" to="286" fromLane="0" toLane="1" via=":219_20_0" dir="l" state="m"/>
    <connection from=":219_20" to="286" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":222_0" to="293" fromLane="0" toLane="1" via=":222_7_0" dir="r" state="m"/>
    <connection from=":222_7" to="293" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":222_1" to="303" fromLane="0" toLane="2" via=":222_8_0" dir="l" state="m"/>
    <connection from=":222_8" to="303" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":222_2" to="-223" fromLane="0" toLane="1" via=":222_9_0" dir="r" state="m"/>
    <connection from=":222_9" to="-223" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":222_3" to="293" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":222_4" to="303" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":222_4" to="303" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":222_6" to="-223" fromLane="0" toLane="1" via=":222_10_0" dir="l" state="m"/>
    <connection from=":222_10" to="-223" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":234_0" to="304" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":234_0" to="304" fromLane="1" toLane="2" dir="l" state="M"/>
    <connection from=":234_2" to="-235" fromLane="0" toLane="1" via=":234_3_0" dir="r" state="m"/>
    <connection from=":234_3" to="-235" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":236_0" to="879" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":236_1" to="887" fromLane="0" toLane="1" via=":236_7_0" dir="l" state="m"/>
    <connection from=":236_7" to="887" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":236_2" to="-237" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":236_3" to="879" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":236_4" to="887" fromLane="0" toLane="1" via=":236_8_0" dir="r" state="m"/>
    <connection from=":236_8" to="887" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":236_5" to="-237" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":236_5" to="-237" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":24_0" to="-1453" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":24_0" to="-1453" fromLane="1" toLane="2" dir="l" state="M"/>
    <connection from=":24_2" to="-25" fromLane="0" toLane="1" via=":24_3_0" dir="r" state="m"/>
    <connection from=":24_3" to="-25" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":269_0" to="419" fromLane="0" toLane="1" via=":269_9_0" dir="r" state="m"/>
    <connection from=":269_9" to="419" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":269_0" to="419" fromLane="1" toLane="2" via=":269_9_1" dir="r" state="m"/>
    <connection from=":269_9" to="419" fromLane="1" toLane="2" dir="r" state="m"/>
    <connection from=":269_2" to="-270" fromLane="0" toLane="2" via=":269_10_0" dir="l" state="m"/>
    <connection from=":269_10" to="-270" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":269_3" to="433" fromLane="0" toLane="1" via=":269_11_0" dir="r" state="m"/>
    <connection from=":269_11" to="433" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":269_4" to="419" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":269_4" to="419" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":269_6" to="-270" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":269_6" to="-270" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":269_8" to="433" fromLane="0" toLane="1" via=":269_12_0" dir="l" state="m"/>
    <connection from=":269_12" to="433" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":279_0" to="439" fromLane="0" toLane="1" via=":279_6_0" dir="r" state="m"/>
    <connection from=":279_6" to="439" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":279_1" to="441" fromLane="0" toLane="2" dir="s" state="M"/>
    <connection from=":279_2" to="-280" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":279_3" to="439" fromLane="0" toLane="2" via=":279_7_0" dir="l" state="m"/>
    <connection from=":279_7" to="439" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":279_4" to="441" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":279_5" to="-280" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":285_0" to="-286" fromLane="0" toLane="1" via=":285_6_0" dir="r" state="m"/>
    <connection from=":285_6" to="-286" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":285_1" to="465" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":285_2" to="-304" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":285_3" to="-286" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":285_4" to="465" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":285_5" to="-304" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":30_0" to="52" fromLane="0" toLane="1" via=":30_15_0" dir="r" state="m"/>
    <connection from=":30_15" to="52" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":30_1" to="50" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":30_1" to="50" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":30_3" to="58" fromLane="0" toLane="2" via=":30_16_0" dir="l" state="m"/>
    <connection from=":30_16" to="58" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":30_4" to="-31" fromLane="0" toLane="1" via=":30_17_0" dir="r" state="m"/>
    <connection from=":30_17" to="-31" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":30_5" to="52" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":30_5" to="52" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":30_7" to="50" fromLane="0" toLane="2" via=":30_18_0" dir="l" state="m"/>
    <connection from=":30_18" to="50" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":30_8" to="58" fromLane="0" toLane="1" via=":30_19_0" dir="r" state="m"/>
    <connection from=":30_19" to="58" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":30_9" to="-31" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":30_10" to="52" fromLane="0" toLane="2" via=":30_20_0" dir="l" state="m"/>
    <connection from=":30_20" to="52" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":30_11" to="50" fromLane="0" toLane="1" via=":30_21_0" dir="r" state="m"/>
    <connection from=":30_21" to="50" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":30_12" to="58" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":30_12" to="58" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":30_14" to="-31" fromLane="0" toLane="1" via=":30_22_0" dir="l" state="m"/>
    <connection from=":30_22" to="-31" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":302_0" to="-303" fromLane="0" toLane="1" via=":302_14_0" dir="r" state="m"/>
    <connection from=":302_14" to="-303" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":302_1" to="477" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":302_2" to="473" fromLane="0" toLane="2" via=":302_15_0" dir="l" state="m"/>
    <connection from=":302_15" to="473" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":302_3" to="471" fromLane="0" toLane="1" via=":302_16_0" dir="r" state="m"/>
    <connection from=":302_16" to="471" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":302_4" to="-303" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":302_5" to="477" fromLane="0" toLane="1" via=":302_17_0" dir="l" state="m"/>
    <connection from=":302_17" to="477" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":302_6" to="473" fromLane="0" toLane="1" via=":302_18_0" dir="r" state="m"/>
    <connection from=":302_18" to="473" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":302_7" to="471" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":302_7" to="471" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":302_9" to="-303" fromLane="0" toLane="1" via=":302_19_0" dir="l" state="m"/>
    <connection from=":302_19" to="-303" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":302_10" to="477" fromLane="0" toLane="1" via=":302_20_0" dir="r" state="m"/>
    <connection from=":302_20" to="477" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":302_11" to="473" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":302_11" to="473" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":302_13" to="471" fromLane="0" toLane="2" via=":302_21_0" dir="l" state="m"/>
    <connection from=":302_21" to="471" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":4_0" to="-5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":4_0" to="-5" fromLane="1" toLane="2" dir="l" state="M"/>
    <connection from=":4_2" to="-183" fromLane="0" toLane="1" via=":4_3_0" dir="r" state="m"/>
    <connection from=":4_3" to="-183" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":418_0" to="599" fromLane="0" toLane="1" via=":418_14_0" dir="r" state="m"/>
    <connection from=":418_14" to="599" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":418_1" to="609" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":418_2" to="593" fromLane="0" toLane="2" via=":418_15_0" dir="l" state="m"/>
    <connection from=":418_15" to="593" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":418_3" to="-419" fromLane="0" toLane="1" via=":418_16_0" dir="r" state="m"/>
    <connection from=":418_16" to="-419" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":418_4" to="599" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":418_4" to="599" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":418_6" to="609" fromLane="0" toLane="1" via=":418_17_0" dir="l" state="m"/>
    <connection from=":418_17" to="609" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":418_7" to="593" fromLane="0" toLane="1" via=":418_18_0" dir="r" state="m"/>
    <connection from=":418_18" to="593" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":418_8" to="-419" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":418_9" to="599" fromLane="0" toLane="2" via=":418_19_0" dir="l" state="m"/>
    <connection from=":418_19" to="599" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":418_10" to="609" fromLane="0" toLane="1" via=":418_20_0" dir="r" state="m"/>
    <connection from=":418_20" to="609" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":418_11" to="593" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":418_11" to="593" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":418_13" to="-419" fromLane="0" toLane="1" via=":418_21_0" dir="l" state="m"/>
    <connection from=":418_21" to="-419" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":432_0" to="628" fromLane="0" toLane="1" via=":432_7_0" dir="r" state="m"/>
    <connection from=":432_7" to="628" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":432_1" to="-433" fromLane="0" toLane="2" via=":432_8_0" dir="l" state="m"/>
    <connection from=":432_8" to="-433" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":432_2" to="610" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":432_3" to="628" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":432_4" to="-433" fromLane="0" toLane="1" via=":432_9_0" dir="r" state="m"/>
    <connection from=":432_9" to="-433" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":432_5" to="610" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":432_5" to="610" fromLane="1" toLane="2" dir="l" state="M"/>
    <connection from=":438_0" to="-593" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":438_1" to="1594" fromLane="0" toLane="1" via=":438_6_0" dir="l" state="m"/>
    <connection from=":438_6" to="1594" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":438_2" to="-439" fromLane="0" toLane="1" via=":438_7_0" dir="r" state="m"/>
    <connection from=":438_7" to="-439" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":438_3" to="-593" fromLane="0" toLane="1" via=":438_8_0" dir="l" state="m"/>
    <connection from=":438_8" to="-593" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":438_4" to="1594" fromLane="0" toLane="1" via=":438_9_0" dir="r" state="m"/>
    <connection from=":438_9" to="1594" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":438_5" to="-439" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":44_0" to="-45" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":44_1" to="59" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":44_2" to="67" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":44_3" to="-45" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":44_4" to="59" fromLane="0" toLane="1" via=":44_6_0" dir="r" state="m"/>
    <connection from=":44_6" to="59" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":44_5" to="67" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":440_0" to="-441" fromLane="0" toLane="1" via=":440_14_0" dir="r" state="m"/>
    <connection from=":440_14" to="-441" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":440_1" to="740" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":440_1" to="740" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":440_3" to="742" fromLane="0" toLane="1" via=":440_15_0" dir="l" state="m"/>
    <connection from=":440_15" to="742" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":440_4" to="736" fromLane="0" toLane="1" via=":440_16_0" dir="r" state="m"/>
    <connection from=":440_16" to="736" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":440_5" to="-441" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":440_6" to="740" fromLane="0" toLane="2" via=":440_17_0" dir="l" state="m"/>
    <connection from=":440_17" to="740" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":440_7" to="742" fromLane="0" toLane="1" via=":440_18_0" dir="r" state="m"/>
    <connection from=":440_18" to="742" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":440_8" to="736" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":440_8" to="736" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":440_10" to="-441" fromLane="0" toLane="1" via=":440_19_0" dir="l" state="m"/>
    <connection from=":440_19" to="-441" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":440_11" to="740" fromLane="0" toLane="1" via=":440_20_0" dir="r" state="m"/>
    <connection from=":440_20" to="740" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":440_12" to="742" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":440_13" to="736" fromLane="0" toLane="2" via=":440_21_0" dir="l" state="m"/>
    <connection from=":440_21" to="736" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":464_0" to="-465" fromLane="0" toLane="1" dir="L" state="M"/>
    <connection from=":464_1" to="743" fromLane="0" toLane="2" via=":464_6_0" dir="l" state="m"/>
    <connection from=":464_6" to="743" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":464_2" to="767" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":464_3" to="-465" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":464_4" to="743" fromLane="0" toLane="1" via=":464_7_0" dir="r" state="m"/>
    <connection from=":464_7" to="743" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":464_5" to="767" fromLane="0" toLane="1" via=":464_8_0" dir="R" state="m"/>
    <connection from=":464_8" to="767" fromLane="0" toLane="1" dir="R" state="m"/>
    <connection from=":470_0" to="-471" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":470_0" to="-471" fromLane="1" toLane="2" dir="r" state="M"/>
    <connection from=":470_2" to="-879" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":470_2" to="-879" fromLane="1" toLane="2" dir="l" state="M"/>
    <connection from=":476_0" to="872" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":476_1" to="878" fromLane="0" toLane="1" via=":476_6_0" dir="l" state="m"/>
    <connection from=":476_6" to="878" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":476_2" to="-477" fromLane="0" toLane="1" via=":476_7_0" dir="r" state="m"/>
    <connection from=":476_7" to="-477" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":476_3" to="872" fromLane="0" toLane="1" via=":476_8_0" dir="l" state="m"/>
    <connection from=":476_8" to="872" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":476_4" to="878" fromLane="0" toLane="1" via=":476_9_0" dir="r" state="m"/>
    <connection from=":476_9" to="878" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":476_5" to="-477" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":49_0" to="1005" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":49_0" to="1005" fromLane="1" toLane="2" dir="r" state="M"/>
    <connection from=":49_2" to="-50" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":51_0" to="181" fromLane="0" toLane="1" via=":51_13_0" dir="r" state="m"/>
    <connection from=":51_13" to="181" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":51_1" to="85" fromLane="0" toLane="1" via=":51_14_0" dir="R" state="m"/>
    <connection from=":51_14" to="85" fromLane="0" toLane="1" dir="R" state="m"/>
    <connection from=":51_1" to="85" fromLane="1" toLane="2" via=":51_14_1" dir="R" state="m"/>
    <connection from=":51_14" to="85" fromLane="1" toLane="2" dir="R" state="m"/>
    <connection from=":51_3" to="-52" fromLane="0" toLane="2" via=":51_15_0" dir="l" state="m"/>
    <connection from=":51_15" to="-52" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":51_4" to="73" fromLane="0" toLane="1" via=":51_16_0" dir="r" state="m"/>
    <connection from=":51_16" to="73" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":51_5" to="181" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":51_6" to="85" fromLane="0" toLane="2" via=":51_17_0" dir="L" state="m"/>
    <connection from=":51_17" to="85" fromLane="0" toLane="2" dir="L" state="m"/>
    <connection from=":51_7" to="-52" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":51_8" to="73" fromLane="0" toLane="2" via=":51_18_0" dir="L" state="m"/>
    <connection from=":51_18" to="73" fromLane="0" toLane="2" dir="L" state="m"/>
    <connection from=":51_9" to="181" fromLane="0" toLane="1" via=":51_19_0" dir="l" state="m"/>
    <connection from=":51_19" to="181" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":51_10" to="85" fromLane="0" toLane="1" via=":51_20_0" dir="r" state="m"/>
    <connection from=":51_20" to="85" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":51_11" to="-52" fromLane="0" toLane="2" dir="s" state="M"/>
    <connection from=":51_12" to="73" fromLane="0" toLane="2" via=":51_21_0" dir="l" state="m"/>
    <connection from=":51_21" to="73" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":57_0" to="-58" fromLane="0" toLane="1" via=":57_14_0" dir="r" state="m"/>
    <connection from=":57_14" to="-58" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":57_1" to="-610" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":57_2" to="220" fromLane="0" toLane="2" via=":57_15_0" dir="l" state="m"/>
    <connection from=":57_15" to="220" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":57_3" to="-59" fromLane="0" toLane="1" via=":57_16_0" dir="r" state="m"/>
    <connection from=":57_16" to="-59" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":57_4" to="-58" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":57_4" to="-58" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":57_6" to="-610" fromLane="0" toLane="1" via=":57_17_0" dir="l" state="m"/>
    <connection from=":57_17" to="-610" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":57_7" to="220" fromLane="0" toLane="1" via=":57_18_0" dir="r" state="m"/>
    <connection from=":57_18" to="220" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":57_8" to="-59" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":57_9" to="-58" fromLane="0" toLane="2" via=":57_19_0" dir="l" state="m"/>
    <connection from=":57_19" to="-58" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":57_10" to="-610" fromLane="0" toLane="1" via=":57_20_0" dir="r" state="m"/>
    <connection from=":57_20" to="-610" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":57_11" to="220" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":57_11" to="220" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":57_13" to="-59" fromLane="0" toLane="1" via=":57_21_0" dir="l" state="m"/>
    <connection from=":57_21" to="-59" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":583_0" to="895" fromLane="0" toLane="1" via=":583_8_0" dir="r" state="m"/>
    <connection from=":583_8" to="895" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":583_1" to="891" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":583_1" to="891" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":583_3" to="-584" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":583_4" to="895" fromLane="0" toLane="2" via=":583_9_0" dir="l" state="m"/>
    <connection from=":583_9" to="895" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":583_5" to="891" fromLane="0" toLane="1" via=":583_10_0" dir="r" state="m"/>
    <connection from=":583_10" to="891" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":583_5" to="891" fromLane="1" toLane="2" via=":583_10_1" dir="r" state="m"/>
    <connection from=":583_10" to="891" fromLane="1" toLane="2" dir="r" state="m"/>
    <connection from=":583_7" to="-584" fromLane="0" toLane="1" via=":583_11_0" dir="l" state="m"/>
    <connection from=":583_11" to="-584" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":585_0" to="-586" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":585_1" to="1453" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":585_2" to="1457" fromLane="0" toLane="1" via=":585_7_0" dir="r" state="m"/>
    <connection from=":585_7" to="1457" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":585_2" to="1457" fromLane="1" toLane="2" via=":585_7_1" dir="r" state="m"/>
    <connection from=":585_7" to="1457" fromLane="1" toLane="2" dir="r" state="m"/>
    <connection from=":585_4" to="-586" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":585_5" to="1453" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":585_6" to="1457" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":6_0" to="584" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":6_1" to="-7" fromLane="0" toLane="1" via=":6_6_0" dir="l" state="m"/>
    <connection from=":6_6" to="-7" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":6_2" to="586" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":6_3" to="584" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":6_4" to="-7" fromLane="0" toLane="1" via=":6_7_0" dir="r" state="m"/>
    <connection from=":6_7" to="-7" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":6_5" to="586" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":627_0" to="1115" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":627_0" to="1115" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":627_2" to="1117" fromLane="0" toLane="2" via=":627_8_0" dir="l" state="m"/>
    <connection from=":627_8" to="1117" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":627_3" to="-628" fromLane="0" toLane="1" via=":627_9_0" dir="r" state="m"/>
    <connection from=":627_9" to="-628" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":627_4" to="1115" fromLane="0" toLane="2" via=":627_10_0" dir="l" state="m"/>
    <connection from=":627_10" to="1115" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":627_5" to="1117" fromLane="0" toLane="1" via=":627_11_0" dir="r" state="m"/>
    <connection from=":627_11" to="1117" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":627_6" to="-628" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":627_6" to="-628" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":66_0" to="-67" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":66_1" to="189" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":66_2" to="183" fromLane="0" toLane="1" via=":66_8_0" dir="r" state="m"/>
    <connection from=":66_8" to="183" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":66_2" to="183" fromLane="1" toLane="2" via=":66_8_1" dir="r" state="m"/>
    <connection from=":66_8" to="183" fromLane="1" toLane="2" dir="r" state="m"/>
    <connection from=":66_4" to="-67" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":66_5" to="189" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":66_5" to="189" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":66_7" to="183" fromLane="0" toLane="2" via=":66_9_0" dir="l" state="m"/>
    <connection from=":66_9" to="183" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":72_0" to="-73" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":72_0" to="-73" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":72_2" to="-891" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":72_2" to="-891" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":735_0" to="-736" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":735_1" to="-743" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":766_0" to="-872" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":766_0" to="-872" fromLane="1" toLane="2" dir="l" state="M"/>
    <connection from=":766_2" to="-767" fromLane="0" toLane="1" via=":766_4_0" dir="r" state="m"/>
    <connection from=":766_4" to="-767" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":766_2" to="-767" fromLane="1" toLane="2" via=":766_4_1" dir="r" state="m"/>
    <connection from=":766_4" to="-767" fromLane="1" toLane="2" dir="r" state="m"/>
    <connection from=":84_0" to="-1468" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":84_0" to="-1468" fromLane="1" toLane="2" dir="l" state="M"/>
    <connection from=":84_2" to="-85" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":886_0" to="-887" fromLane="0" toLane="1" via=":886_12_0" dir="r" state="m"/>
    <connection from=":886_12" to="-887" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":886_1" to="1347" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":886_2" to="1331" fromLane="0" toLane="1" via=":886_13_0" dir="l" state="m"/>
    <connection from=":886_13" to="1331" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":886_3" to="1333" fromLane="0" toLane="1" via=":886_14_0" dir="r" state="m"/>
    <connection from=":886_14" to="1333" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":886_4" to="-887" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":886_5" to="1347" fromLane="0" toLane="1" via=":886_15_0" dir="l" state="m"/>
    <connection from=":886_15" to="1347" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":886_6" to="1331" fromLane="0" toLane="1" via=":886_16_0" dir="r" state="m"/>
    <connection from=":886_16" to="1331" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":886_7" to="1333" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":886_8" to="-887" fromLane="0" toLane="1" via=":886_17_0" dir="l" state="m"/>
    <connection from=":886_17" to="-887" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":886_9" to="1347" fromLane="0" toLane="1" via=":886_18_0" dir="r" state="m"/>
    <connection from=":886_18" to="1347" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":886_10" to="1331" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":886_11" to="1333" fromLane="0" toLane="1" via=":886_19_0" dir="l" state="m"/>
    <connection from=":886_19" to="1333" fromLane="0" toLane="1" dir="l" state="m"/>

    <connection from=":1_c0" to=":1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1_c1" to=":1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1_c2" to=":1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1_c3" to=":1_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1_w0" to=":1_c3" fromLane="0" toLane="0" tl="1" linkIndex="16" dir="s" state="M"/>
    <connection from=":1_w0" to="7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-25" to=":1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1_w1" to=":1_c0" fromLane="0" toLane="0" tl="1" linkIndex="13" dir="s" state="M"/>
    <connection from=":1_w1" to="25" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-5" to=":1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1_w2" to=":1_c1" fromLane="0" toLane="0" tl="1" linkIndex="14" dir="s" state="M"/>
    <connection from=":1_w2" to="5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-3" to=":1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1_w3" to=":1_c2" fromLane="0" toLane="0" tl="1" linkIndex="15" dir="s" state="M"/>
    <connection from=":1_w3" to="3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-7" to=":1_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1004_w0" to="-1005" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1005" to=":1004_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1114_c0" to=":1114_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1114_c1" to=":1114_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1114_c2" to=":1114_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1114_w0" to=":1114_c2" fromLane="0" toLane="0" tl="1114" linkIndex="9" dir="s" state="M"/>
    <connection from=":1114_w0" to="1474" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1468" to=":1114_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1114_w1" to=":1114_c0" fromLane="0" toLane="0" tl="1114" linkIndex="7" dir="s" state="M"/>
    <connection from=":1114_w1" to="1468" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1115" to=":1114_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1114_w2" to=":1114_c1" fromLane="0" toLane="0" tl="1114" linkIndex="8" dir="s" state="M"/>
    <connection from=":1114_w2" to="-1115" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1474" to=":1114_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1116_w0" to="-1117" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1117" to=":1116_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1330_c0" to=":1330_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1330_c1" to=":1330_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1330_c2" to=":1330_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1330_w0" to=":1330_c2" fromLane="0" toLane="0" tl="1330" linkIndex="11" dir="s" state="M"/>
    <connection from=":1330_w0" to="-1331" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1714" to=":1330_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1330_w1" to=":1330_c0" fromLane="0" toLane="0" tl="1330" linkIndex="9" dir="s" state="M"/>
    <connection from=":1330_w1" to="1714" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1706" to=":1330_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1330_w2" to=":1330_c1" fromLane="0" toLane="0" tl="1330" linkIndex="10" dir="s" state="M"/>
    <connection from=":1330_w2" to="1706" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1331" to=":1330_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1332_w0" to="-1333" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1333" to=":1332_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1346_w0" to="-1347" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1347" to=":1346_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1456_w0" to="-1457" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1457" to=":1456_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1463_w0" to="-1464" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1464" to=":1463_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1473_w0" to="-1474" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1474" to=":1473_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1593_w0" to="-1594" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1594" to=":1593_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1705_w0" to="-1706" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1706" to=":1705_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1713_w0" to="-1714" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1714" to=":1713_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":180_c0" to=":180_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":180_w0" to="1464" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="181" to=":180_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":180_w1" to=":180_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":180_w1" to="-181" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1464" to=":180_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":188_c0" to=":188_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":188_c1" to=":188_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":188_c2" to=":188_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":188_w0" to=":188_c2" fromLane="0" toLane="0" tl="188" linkIndex="10" dir="s" state="M"/>
    <connection from=":188_w0" to="-189" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-207" to=":188_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":188_w1" to=":188_c0" fromLane="0" toLane="0" tl="188" linkIndex="8" dir="s" state="M"/>
    <connection from=":188_w1" to="207" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-205" to=":188_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":188_w2" to=":188_c1" fromLane="0" toLane="0" tl="188" linkIndex="9" dir="s" state="M"/>
    <connection from=":188_w2" to="205" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="189" to=":188_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2_c0" to=":2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2_c1" to=":2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2_c2" to=":2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2_w0" to=":2_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":2_w0" to="31" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="3" to=":2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2_w1" to=":2_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":2_w1" to="-3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-45" to=":2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2_w2" to=":2_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":2_w2" to="45" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-31" to=":2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":204_c0" to=":204_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":204_c1" to=":204_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":204_c2" to=":204_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":204_w0" to=":204_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":204_w0" to="235" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="205" to=":204_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":204_w1" to=":204_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":204_w1" to="-205" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-223" to=":204_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":204_w2" to=":204_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":204_w2" to="223" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-235" to=":204_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":206_c0" to=":206_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":206_c1" to=":206_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":206_c2" to=":206_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":206_c3" to=":206_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":206_w0" to=":206_c3" fromLane="0" toLane="0" tl="206" linkIndex="17" dir="s" state="M"/>
    <connection from=":206_w0" to="-207" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-241" to=":206_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":206_w1" to=":206_c0" fromLane="0" toLane="0" tl="206" linkIndex="14" dir="s" state="M"/>
    <connection from=":206_w1" to="241" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-261" to=":206_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":206_w2" to=":206_c1" fromLane="0" toLane="0" tl="206" linkIndex="15" dir="s" state="M"/>
    <connection from=":206_w2" to="261" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-237" to=":206_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":206_w3" to=":206_c2" fromLane="0" toLane="0" tl="206" linkIndex="16" dir="s" state="M"/>
    <connection from=":206_w3" to="237" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="207" to=":206_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":219_c0" to=":219_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":219_c1" to=":219_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":219_c2" to=":219_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":219_c3" to=":219_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":219_w0" to=":219_c3" fromLane="0" toLane="0" tl="219" linkIndex="16" dir="s" state="M"/>
    <connection from=":219_w0" to="-220" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-286" to=":219_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":219_w1" to=":219_c0" fromLane="0" toLane="0" tl="219" linkIndex="13" dir="s" state="M"/>
    <connection from=":219_w1" to="286" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-280" to=":219_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":219_w2" to=":219_c1" fromLane="0" toLane="0" tl="219" linkIndex="14" dir="s" state="M"/>
    <connection from=":219_w2" to="280" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-270" to=":219_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":219_w3" to=":219_c2" fromLane="0" toLane="0" tl="219" linkIndex="15" dir="s" state="M"/>
    <connection from=":219_w3" to="270" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="220" to=":219_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":222_c0" to=":222_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":222_c1" to=":222_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":222_c2" to=":222_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":222_w0" to=":222_c2" fromLane="0" toLane="0" tl="222" linkIndex="9" dir="s" state="M"/>
    <connection from=":222_w0" to="293" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="223" to=":222_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":222_w1" to=":222_c0" fromLane="0" toLane="0" tl="222" linkIndex="7" dir="s" state="M"/>
    <connection from=":222_w1" to="-223" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-303" to=":222_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":222_w2" to=":222_c1" fromLane="0" toLane="0" tl="222" linkIndex="8" dir="s" state="M"/>
    <connection from=":222_w2" to="303" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-293" to=":222_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":234_c0" to=":234_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":234_w0" to="304" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="235" to=":234_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":234_w1" to=":234_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":234_w1" to="-235" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-304" to=":234_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":236_c0" to=":236_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":236_c1" to=":236_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":236_c2" to=":236_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":236_w0" to=":236_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":236_w0" to="879" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="237" to=":236_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":236_w1" to=":236_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":236_w1" to="-237" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-887" to=":236_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":236_w2" to=":236_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":236_w2" to="887" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-879" to=":236_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":24_c0" to=":24_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":24_w0" to="-1453" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="25" to=":24_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":24_w1" to=":24_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":24_w1" to="-25" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1453" to=":24_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":240_w0" to="-241" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="241" to=":240_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":260_w0" to="-261" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="261" to=":260_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":269_c0" to=":269_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":269_c1" to=":269_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":269_c2" to=":269_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":269_w0" to=":269_c2" fromLane="0" toLane="0" tl="269" linkIndex="11" dir="s" state="M"/>
    <connection from=":269_w0" to="419" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-433" to=":269_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":269_w1" to=":269_c0" fromLane="0" toLane="0" tl="269" linkIndex="9" dir="s" state="M"/>
    <connection from=":269_w1" to="433" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="270" to=":269_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":269_w2" to=":269_c1" fromLane="0" toLane="0" tl="269" linkIndex="10" dir="s" state="M"/>
    <connection from=":269_w2" to="-270" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-419" to=":269_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":279_c0" to=":279_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":279_c1" to=":279_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":279_c2" to=":279_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":279_w0" to=":279_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":279_w0" to="439" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="280" to=":279_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":279_w1" to=":279_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":279_w1" to="-280" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-441" to=":279_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":279_w2" to=":279_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":279_w2" to="441" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-439" to=":279_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":285_c0" to=":285_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":285_c1" to=":285_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":285_c2" to=":285_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":285_w0" to=":285_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":285_w0" to="-286" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="304" to=":285_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":285_w1" to=":285_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":285_w1" to="-304" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-465" to=":285_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":285_w2" to=":285_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":285_w2" to="465" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="286" to=":285_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":292_w0" to="-293" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="293" to=":292_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":30_c0" to=":30_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":30_c1" to=":30_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":30_c2" to=":30_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":30_c3" to=":30_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":30_w0" to=":30_c3" fromLane="0" toLane="0" tl="30" linkIndex="18" dir="s" state="M"/>
    <connection from=":30_w0" to="52" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="31" to=":30_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":30_w1" to=":30_c0" fromLane="0" toLane="0" tl="30" linkIndex="15" dir="s" state="M"/>
    <connection from=":30_w1" to="-31" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-58" to=":30_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":30_w2" to=":30_c1" fromLane="0" toLane="0" tl="30" linkIndex="16" dir="s" state="M"/>
    <connection from=":30_w2" to="58" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-50" to=":30_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":30_w3" to=":30_c2" fromLane="0" toLane="0" tl="30" linkIndex="17" dir="s" state="M"/>
    <connection from=":30_w3" to="50" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-52" to=":30_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":302_c0" to=":302_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":302_c1" to=":302_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":302_c2" to=":302_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":302_c3" to=":302_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":302_w0" to=":302_c3" fromLane="0" toLane="0" tl="302" linkIndex="17" dir="s" state="M"/>
    <connection from=":302_w0" to="-303" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-471" to=":302_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":302_w1" to=":302_c0" fromLane="0" toLane="0" tl="302" linkIndex="14" dir="s" state="M"/>
    <connection from=":302_w1" to="471" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-473" to=":302_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":302_w2" to=":302_c1" fromLane="0" toLane="0" tl="302" linkIndex="15" dir="s" state="M"/>
    <connection from=":302_w2" to="473" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-477" to=":302_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":302_w3" to=":302_c2" fromLane="0" toLane="0" tl="302" linkIndex="16" dir="s" state="M"/>
    <connection from=":302_w3" to="477" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="303" to=":302_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":4_c0" to=":4_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":4_w0" to="-5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="183" to=":4_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":4_w1" to=":4_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":4_w1" to="-183" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="5" to=":4_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":418_c0" to=":418_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":418_c1" to=":418_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":418_c2" to=":418_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":418_c3" to=":418_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":418_w0" to=":418_c3" fromLane="0" toLane="0" tl="418" linkIndex="17" dir="s" state="M"/>
    <connection from=":418_w0" to="599" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="419" to=":418_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":418_w1" to=":418_c0" fromLane="0" toLane="0" tl="418" linkIndex="14" dir="s" state="M"/>
    <connection from=":418_w1" to="-419" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-593" to=":418_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":418_w2" to=":418_c1" fromLane="0" toLane="0" tl="418" linkIndex="15" dir="s" state="M"/>
    <connection from=":418_w2" to="593" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-609" to=":418_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":418_w3" to=":418_c2" fromLane="0" toLane="0" tl="418" linkIndex="16" dir="s" state="M"/>
    <connection from=":418_w3" to="609" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-599" to=":418_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":432_c0" to=":432_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":432_c1" to=":432_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":432_c2" to=":432_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":432_w0" to=":432_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":432_w0" to="628" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-610" to=":432_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":432_w1" to=":432_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":432_w1" to="610" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="433" to=":432_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":432_w2" to=":432_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":432_w2" to="-433" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-628" to=":432_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":438_c0" to=":438_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":438_c1" to=":438_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":438_c2" to=":438_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":438_w0" to=":438_c2" fromLane="0" toLane="0" tl="438" linkIndex="8" dir="s" state="M"/>
    <connection from=":438_w0" to="-593" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="439" to=":438_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":438_w1" to=":438_c0" fromLane="0" toLane="0" tl="438" linkIndex="6" dir="s" state="M"/>
    <connection from=":438_w1" to="-439" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1594" to=":438_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":438_w2" to=":438_c1" fromLane="0" toLane="0" tl="438" linkIndex="7" dir="s" state="M"/>
    <connection from=":438_w2" to="1594" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="593" to=":438_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":44_c0" to=":44_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":44_c1" to=":44_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":44_c2" to=":44_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":44_w0" to=":44_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":44_w0" to="-45" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-67" to=":44_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":44_w1" to=":44_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":44_w1" to="67" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-59" to=":44_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":44_w2" to=":44_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":44_w2" to="59" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="45" to=":44_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":440_c0" to=":440_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":440_c1" to=":440_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":440_c2" to=":440_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":440_c3" to=":440_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":440_w0" to=":440_c3" fromLane="0" toLane="0" tl="440" linkIndex="17" dir="s" state="M"/>
    <connection from=":440_w0" to="-441" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-736" to=":440_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":440_w1" to=":440_c0" fromLane="0" toLane="0" tl="440" linkIndex="14" dir="s" state="M"/>
    <connection from=":440_w1" to="736" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-742" to=":440_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":440_w2" to=":440_c1" fromLane="0" toLane="0" tl="440" linkIndex="15" dir="s" state="M"/>
    <connection from=":440_w2" to="742" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-740" to=":440_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":440_w3" to=":440_c2" fromLane="0" toLane="0" tl="440" linkIndex="16" dir="s" state="M"/>
    <connection from=":440_w3" to="740" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="441" to=":440_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":464_c0" to=":464_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":464_c1" to=":464_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":464_c2" to=":464_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":464_w0" to=":464_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":464_w0" to="-465" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-767" to=":464_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":464_w1" to=":464_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":464_w1" to="767" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-743" to=":464_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":464_w2" to=":464_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":464_w2" to="743" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="465" to=":464_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":470_c0" to=":470_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":470_w0" to="-471" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="879" to=":470_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":470_w1" to=":470_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":470_w1" to="-879" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="471" to=":470_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":472_w0" to="-473" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="473" to=":472_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":476_c0" to=":476_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":476_c1" to=":476_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":476_c2" to=":476_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":476_w0" to=":476_c2" fromLane="0" toLane="0" tl="476" linkIndex="8" dir="s" state="M"/>
    <connection from=":476_w0" to="872" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="477" to=":476_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":476_w1" to=":476_c0" fromLane="0" toLane="0" tl="476" linkIndex="6" dir="s" state="M"/>
    <connection from=":476_w1" to="-477" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-878" to=":476_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":476_w2" to=":476_c1" fromLane="0" toLane="0" tl="476" linkIndex="7" dir="s" state="M"/>
    <connection from=":476_w2" to="878" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-872" to=":476_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":49_c0" to=":49_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":49_w0" to="1005" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="50" to=":49_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":49_w1" to=":49_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":49_w1" to="-50" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1005" to=":49_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":51_c0" to=":51_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":51_c1" to=":51_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":51_c2" to=":51_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":51_c3" to=":51_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":51_w0" to=":51_c3" fromLane="0" toLane="0" tl="51" linkIndex="16" dir="s" state="M"/>
    <connection from=":51_w0" to="181" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-73" to=":51_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":51_w1" to=":51_c0" fromLane="0" toLane="0" tl="51" linkIndex="13" dir="s" state="M"/>
    <connection from=":51_w1" to="73" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="52" to=":51_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":51_w2" to=":51_c1" fromLane="0" toLane="0" tl="51" linkIndex="14" dir="s" state="M"/>
    <connection from=":51_w2" to="-52" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-85" to=":51_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":51_w3" to=":51_c2" fromLane="0" toLane="0" tl="51" linkIndex="15" dir="s" state="M"/>
    <connection from=":51_w3" to="85" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-181" to=":51_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":57_c0" to=":57_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":57_c1" to=":57_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":57_c2" to=":57_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":57_c3" to=":57_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":57_w0" to=":57_c3" fromLane="0" toLane="0" tl="57" linkIndex="17" dir="s" state="M"/>
    <connection from=":57_w0" to="-58" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="59" to=":57_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":57_w1" to=":57_c0" fromLane="0" toLane="0" tl="57" linkIndex="14" dir="s" state="M"/>
    <connection from=":57_w1" to="-59" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-220" to=":57_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":57_w2" to=":57_c1" fromLane="0" toLane="0" tl="57" linkIndex="15" dir="s" state="M"/>
    <connection from=":57_w2" to="220" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="610" to=":57_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":57_w3" to=":57_c2" fromLane="0" toLane="0" tl="57" linkIndex="16" dir="s" state="M"/>
    <connection from=":57_w3" to="-610" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="58" to=":57_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":583_c0" to=":583_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":583_c1" to=":583_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":583_c2" to=":583_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":583_w0" to=":583_c2" fromLane="0" toLane="0" tl="583" linkIndex="10" dir="s" state="M"/>
    <connection from=":583_w0" to="895" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="584" to=":583_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":583_w1" to=":583_c0" fromLane="0" toLane="0" tl="583" linkIndex="8" dir="s" state="M"/>
    <connection from=":583_w1" to="-584" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-891" to=":583_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":583_w2" to=":583_c1" fromLane="0" toLane="0" tl="583" linkIndex="9" dir="s" state="M"/>
    <connection from=":583_w2" to="891" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-895" to=":583_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":585_c0" to=":585_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":585_c1" to=":585_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":585_c2" to=":585_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":585_w0" to=":585_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":585_w0" to="-586" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1457" to=":585_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":585_w1" to=":585_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":585_w1" to="1457" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1453" to=":585_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":585_w2" to=":585_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":585_w2" to="1453" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="586" to=":585_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":598_w0" to="-599" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="599" to=":598_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":6_c0" to=":6_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":6_c1" to=":6_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":6_c2" to=":6_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":6_w0" to=":6_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":6_w0" to="584" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-586" to=":6_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":6_w1" to=":6_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":6_w1" to="586" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="7" to=":6_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":6_w2" to=":6_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":6_w2" to="-7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-584" to=":6_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":608_w0" to="-609" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="609" to=":608_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":627_c0" to=":627_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":627_c1" to=":627_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":627_c2" to=":627_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":627_w0" to=":627_c2" fromLane="0" toLane="0" tl="627" linkIndex="10" dir="s" state="M"/>
    <connection from=":627_w0" to="1115" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="628" to=":627_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":627_w1" to=":627_c0" fromLane="0" toLane="0" tl="627" linkIndex="8" dir="s" state="M"/>
    <connection from=":627_w1" to="-628" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1117" to=":627_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":627_w2" to=":627_c1" fromLane="0" toLane="0" tl="627" linkIndex="9" dir="s" state="M"/>
    <connection from=":627_w2" to="1117" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1115" to=":627_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":66_c0" to=":66_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":66_c1" to=":66_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":66_c2" to=":66_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":66_w0" to=":66_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":66_w0" to="-67" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-183" to=":66_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":66_w1" to=":66_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":66_w1" to="183" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-189" to=":66_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":66_w2" to=":66_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":66_w2" to="189" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="67" to=":66_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":72_c0" to=":72_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":72_w0" to="-73" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="891" to=":72_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":72_w1" to=":72_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":72_w1" to="-891" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="73" to=":72_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":735_c0" to=":735_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":735_w0" to="-736" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="743" to=":735_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":735_w1" to=":735_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":735_w1" to="-743" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="736" to=":735_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":739_w0" to="-740" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="740" to=":739_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":741_w0" to="-742" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="742" to=":741_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":766_c0" to=":766_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":766_w0" to="-872" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="767" to=":766_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":766_w1" to=":766_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":766_w1" to="-767" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="872" to=":766_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":84_c0" to=":84_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":84_w0" to="-1468" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="85" to=":84_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":84_w1" to=":84_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":84_w1" to="-85" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1468" to=":84_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":877_w0" to="-878" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="878" to=":877_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":886_c0" to=":886_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":886_c1" to=":886_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":886_c2" to=":886_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":886_c3" to=":886_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":886_w0" to=":886_c3" fromLane="0" toLane="0" tl="886" linkIndex="15" dir="s" state="M"/>
    <connection from=":886_w0" to="-887" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1333" to=":886_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":886_w1" to=":886_c0" fromLane="0" toLane="0" tl="886" linkIndex="12" dir="s" state="M"/>
    <connection from=":886_w1" to="1333" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1331" to=":886_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":886_w2" to=":886_c1" fromLane="0" toLane="0" tl="886" linkIndex="13" dir="s" state="M"/>
    <connection from=":886_w2" to="1331" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1347" to=":886_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":886_w3" to=":886_c2" fromLane="0" toLane="0" tl="886" linkIndex="14" dir="s" state="M"/>
    <connection from=":886_w3" to="1347" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="887" to=":886_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":894_w0" to="-895" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="895" to=":894_w0" fromLane="0" toLane="0" dir="s" state="M"/>
</net>
