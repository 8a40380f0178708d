<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-21T11:45:58.070598+00:00 by Eclipse SUMO netgenerate 1.28.0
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
        <output-file value="results/unseen_screen_s18/networks/screen_340.net.xml"/>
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
        <seed value="340"/>
    </random_number>

</netgenerateConfiguration>
-->

<net version="1.20" junctionCornerDetail="5" walkingareas="true" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="275.22,344.60" convBoundary="0.00,0.00,1025.61,797.47" origBoundary="-275.22,-344.60,750.39,452.87" projParameter="!"/>

    <edge id=":1_0" function="internal">
        <lane id=":1_0_0" index="0" disallow="pedestrian" speed="6.18" length="6.90" shape="285.11,355.20 282.32,353.40 280.10,353.23 279.09,354.13"/>
    </edge>
    <edge id=":1_1" function="internal">
        <lane id=":1_1_0" index="0" disallow="pedestrian" speed="13.89" length="23.51" shape="285.11,355.20 280.13,350.99 275.86,347.88 271.20,345.48 265.07,343.42"/>
    </edge>
    <edge id=":1_2" function="internal">
        <lane id=":1_2_0" index="0" disallow="pedestrian" speed="10.76" length="7.21" shape="285.11,355.20 280.22,350.14 280.14,349.99"/>
    </edge>
    <edge id=":1_14" function="internal">
        <lane id=":1_14_0" index="0" disallow="pedestrian" speed="6.18" length="4.20" shape="279.09,354.13 278.42,354.71 277.31,357.84"/>
    </edge>
    <edge id=":1_15" function="internal">
        <lane id=":1_15_0" index="0" disallow="pedestrian" speed="10.76" length="15.32" shape="280.14,349.99 277.47,345.19 276.88,340.36 278.43,335.65"/>
    </edge>
    <edge id=":1_3" function="internal">
        <lane id=":1_3_0" index="0" disallow="pedestrian" speed="8.49" length="9.69" shape="284.00,338.79 283.33,341.29 283.99,344.05 285.97,347.07 286.43,347.53"/>
    </edge>
    <edge id=":1_4" function="internal">
        <lane id=":1_4_0" index="0" disallow="pedestrian" speed="13.89" length="20.82" shape="284.00,338.79 281.16,344.09 279.59,347.91 278.54,351.93 277.31,357.84"/>
        <lane id=":1_4_1" index="1" disallow="pedestrian" speed="13.89" length="20.82" shape="281.21,337.22 278.23,342.77 276.58,346.77 275.48,350.98 274.18,357.17"/>
    </edge>
    <edge id=":1_6" function="internal">
        <lane id=":1_6_0" index="0" disallow="pedestrian" speed="10.07" length="5.42" shape="281.21,337.22 278.25,341.08 277.78,341.37"/>
    </edge>
    <edge id=":1_16" function="internal">
        <lane id=":1_16_0" index="0" disallow="pedestrian" speed="8.49" length="4.01" shape="286.43,347.53 289.28,350.35"/>
    </edge>
    <edge id=":1_17" function="internal">
        <lane id=":1_17_0" index="0" disallow="pedestrian" speed="10.07" length="13.42" shape="277.78,341.37 274.57,343.40 270.18,344.18 265.07,343.42"/>
    </edge>
    <edge id=":1_7" function="internal">
        <lane id=":1_7_0" index="0" disallow="pedestrian" speed="8.31" length="7.89" shape="266.79,337.26 271.00,338.13 274.33,338.15 274.58,338.07"/>
    </edge>
    <edge id=":1_8" function="internal">
        <lane id=":1_8_0" index="0" disallow="pedestrian" speed="13.89" length="25.70" shape="266.79,337.26 274.21,339.59 279.03,341.94 283.36,345.22 289.28,350.35"/>
        <lane id=":1_8_1" index="1" disallow="pedestrian" speed="13.89" length="25.70" shape="265.93,340.34 272.94,342.56 277.51,344.79 281.60,347.92 287.19,352.78"/>
    </edge>
    <edge id=":1_10" function="internal">
        <lane id=":1_10_0" index="0" disallow="pedestrian" speed="9.86" length="5.20" shape="265.93,340.34 270.63,342.56"/>
    </edge>
    <edge id=":1_18" function="internal">
        <lane id=":1_18_0" index="0" disallow="pedestrian" speed="8.31" length="4.68" shape="274.58,338.07 276.81,337.32 278.43,335.65"/>
    </edge>
    <edge id=":1_19" function="internal">
        <lane id=":1_19_0" index="0" disallow="pedestrian" speed="9.86" length="15.84" shape="270.63,342.56 273.58,346.11 274.76,350.98 274.18,357.17"/>
    </edge>
    <edge id=":1_11" function="internal">
        <lane id=":1_11_0" index="0" disallow="pedestrian" speed="8.11" length="8.97" shape="267.92,355.84 268.62,350.95 268.37,347.25 268.24,346.96"/>
    </edge>
    <edge id=":1_12" function="internal">
        <lane id=":1_12_0" index="0" disallow="pedestrian" speed="13.89" length="22.97" shape="267.92,355.84 269.87,349.21 272.22,344.83 275.05,340.91 278.43,335.65"/>
    </edge>
    <edge id=":1_13" function="internal">
        <lane id=":1_13_0" index="0" disallow="pedestrian" speed="8.49" length="4.62" shape="271.05,356.50 272.68,352.18"/>
    </edge>
    <edge id=":1_20" function="internal">
        <lane id=":1_20_0" index="0" disallow="pedestrian" speed="8.11" length="4.95" shape="268.24,346.96 267.19,344.74 265.07,343.42"/>
    </edge>
    <edge id=":1_21" function="internal">
        <lane id=":1_21_0" index="0" disallow="pedestrian" speed="8.49" length="17.65" shape="272.68,352.18 273.24,350.69 276.67,348.13 281.32,348.83 287.19,352.78"/>
    </edge>
    <edge id=":1_c0" function="crossing" crossingEdges="15 -15">
        <lane id=":1_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="288.80,347.83 282.55,355.11" outlineShape="290.32,349.14 284.06,356.42 282.79,355.49 281.68,355.06 280.73,355.11 279.95,355.64 281.03,353.81 287.29,346.53 287.47,346.32 288.25,347.21"/>
    </edge>
    <edge id=":1_c1" function="crossing" crossingEdges="35 -35">
        <lane id=":1_c1_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="276.05,336.60 284.41,341.31" outlineShape="277.03,334.86 285.48,339.62 284.97,340.84 285.04,342.23 285.62,343.76 286.15,344.58 272.01,336.63 273.70,336.63 275.16,336.34 276.27,335.75"/>
    </edge>
    <edge id=":1_c2" function="crossing" crossingEdges="5 -5">
        <lane id=":1_c2_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="266.57,345.50 269.15,336.26" outlineShape="264.64,344.97 267.22,335.72 269.73,336.32 271.15,336.52 271.08,336.80 268.49,346.04 266.94,348.12 266.49,346.60 265.73,345.55"/>
    </edge>
    <edge id=":1_c3" function="crossing" crossingEdges="3 -3">
        <lane id=":1_c3_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="279.29,356.21 266.77,353.55" outlineShape="278.87,358.17 266.35,355.50 266.25,355.48 266.35,355.50 266.87,352.57 266.95,351.54 267.19,351.59 279.70,354.26 281.68,355.06 280.73,355.11 279.95,355.64 279.33,356.66"/>
    </edge>
    <edge id=":1_w0" function="walkingarea">
        <lane id=":1_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.36" width="4.00" shape="278.87,358.17 280.83,358.59 282.76,357.94 284.06,356.42 282.79,355.49 281.68,355.06 280.73,355.11 279.95,355.64 279.33,356.66"/>
    </edge>
    <edge id=":1_w1" function="walkingarea">
        <lane id=":1_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.62" width="4.00" shape="290.32,349.14 291.62,347.62 287.14,340.55 285.40,339.57 284.97,340.84 285.04,342.23 285.62,343.76 286.69,345.42 288.25,347.21"/>
    </edge>
    <edge id=":1_w2" function="walkingarea">
        <lane id=":1_w2_0" index="0" allow="pedestrian" speed="2.78" length="6.01" width="4.00" shape="277.03,334.86 275.29,333.88 267.76,333.79 267.22,335.72 269.73,336.32 271.89,336.63 273.70,336.63 275.16,336.34 276.27,335.75"/>
    </edge>
    <edge id=":1_w3" function="walkingarea">
        <lane id=":1_w3_0" index="0" allow="pedestrian" speed="2.78" length="6.63" width="4.00" shape="264.64,344.97 264.10,346.89 264.40,355.09 266.35,355.50 266.87,352.57 267.06,350.11 266.94,348.12 266.49,346.60 265.73,345.55"/>
    </edge>
    <edge id=":1039_w0" function="walkingarea">
        <lane id=":1039_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.80" width="2.00" shape="461.41,1.89 463.32,2.48 447.28,-2.48 449.19,-1.89"/>
    </edge>
    <edge id=":1043_0" function="internal">
        <lane id=":1043_0_0" index="0" disallow="pedestrian" speed="5.37" length="6.63" shape="343.13,22.73 341.38,22.07 339.94,22.18 338.80,23.07 337.97,24.74"/>
        <lane id=":1043_0_1" index="1" disallow="pedestrian" speed="7.10" length="12.52" shape="344.68,19.94 341.39,18.68 338.66,18.90 336.51,20.58 334.93,23.73"/>
    </edge>
    <edge id=":1043_2" function="internal">
        <lane id=":1043_2_0" index="0" disallow="pedestrian" speed="8.49" length="18.42" shape="331.89,22.72 334.22,18.08 337.38,15.61 341.39,15.29 346.24,17.14"/>
    </edge>
    <edge id=":1043_c0" function="crossing" crossingEdges="-1044 1044">
        <lane id=":1043_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="345.27,14.77 340.60,23.16" outlineShape="347.02,15.74 342.35,24.13 341.69,23.84 341.10,23.74 340.58,23.83 340.14,24.11 339.77,24.58 339.71,24.74 338.86,22.19 343.52,13.80 343.34,14.12"/>
    </edge>
    <edge id=":1043_w0" function="walkingarea">
        <lane id=":1043_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.06" width="4.00" shape="339.48,25.25 341.38,25.88 342.35,24.13 341.69,23.84 341.10,23.74 340.58,23.83 340.14,24.11 339.77,24.58"/>
    </edge>
    <edge id=":1043_w1" function="walkingarea">
        <lane id=":1043_w1_0" index="0" allow="pedestrian" speed="2.78" length="13.00" width="4.00" shape="347.02,15.74 347.99,13.99 343.46,11.99 339.45,11.30 335.94,11.91 332.95,13.83 330.46,17.05 328.48,21.59 330.38,22.22 332.06,18.35 334.19,15.60 336.74,13.96 339.73,13.44 343.16,14.04"/>
    </edge>
    <edge id=":107_0" function="internal">
        <lane id=":107_0_0" index="0" disallow="pedestrian" speed="6.62" length="2.76" shape="578.22,507.00 576.89,505.63 576.14,505.24"/>
    </edge>
    <edge id=":107_1" function="internal">
        <lane id=":107_1_0" index="0" disallow="pedestrian" speed="13.89" length="13.63" shape="578.22,507.00 575.22,502.78 573.61,499.47 573.16,495.87 573.26,494.74"/>
        <lane id=":107_1_1" index="1" disallow="pedestrian" speed="12.89" length="11.10" shape="580.79,505.09 578.21,501.48 576.81,498.65 576.40,495.56 576.44,495.17"/>
    </edge>
    <edge id=":107_9" function="internal">
        <lane id=":107_9_0" index="0" disallow="pedestrian" speed="6.62" length="4.45" shape="576.14,505.24 575.39,504.85 573.70,504.65 571.83,505.04"/>
    </edge>
    <edge id=":107_10" function="internal">
        <lane id=":107_10_0" index="0" disallow="pedestrian" speed="13.89" length="4.00" shape="573.26,494.74 573.63,490.75"/>
        <lane id=":107_10_1" index="1" disallow="pedestrian" speed="12.89" length="4.00" shape="576.44,495.17 576.80,491.18"/>
    </edge>
    <edge id=":107_3" function="internal">
        <lane id=":107_3_0" index="0" disallow="pedestrian" speed="10.59" length="6.05" shape="583.14,492.04 582.90,494.95 583.21,497.00 583.70,497.94"/>
        <lane id=":107_3_1" index="1" disallow="pedestrian" speed="11.80" length="8.58" shape="579.97,491.61 579.65,495.26 580.01,497.82 581.06,499.90"/>
    </edge>
    <edge id=":107_5" function="internal">
        <lane id=":107_5_0" index="0" disallow="pedestrian" speed="10.04" length="3.61" shape="579.97,491.61 579.01,495.10"/>
    </edge>
    <edge id=":107_11" function="internal">
        <lane id=":107_11_0" index="0" disallow="pedestrian" speed="10.59" length="4.01" shape="583.70,497.94 584.18,498.87 585.92,501.27"/>
        <lane id=":107_11_1" index="1" disallow="pedestrian" speed="11.80" length="4.01" shape="581.06,499.90 581.19,500.17 583.35,503.18"/>
    </edge>
    <edge id=":107_12" function="internal">
        <lane id=":107_12_0" index="0" disallow="pedestrian" speed="10.04" length="11.05" shape="579.01,495.10 577.16,497.99 574.41,500.30 570.78,502.02"/>
    </edge>
    <edge id=":107_6" function="internal">
        <lane id=":107_6_0" index="0" disallow="pedestrian" speed="7.37" length="3.13" shape="568.66,495.98 570.65,495.07 571.39,494.48"/>
        <lane id=":107_6_1" index="1" disallow="pedestrian" speed="8.81" length="6.97" shape="569.72,499.00 572.53,497.69 574.65,495.94 575.26,495.01"/>
    </edge>
    <edge id=":107_8" function="internal">
        <lane id=":107_8_0" index="0" disallow="pedestrian" speed="9.41" length="11.32" shape="569.72,499.00 573.70,498.17 577.30,498.59 580.52,500.26"/>
    </edge>
    <edge id=":107_13" function="internal">
        <lane id=":107_13_0" index="0" disallow="pedestrian" speed="7.37" length="4.47" shape="571.39,494.48 572.14,493.89 573.13,492.45 573.63,490.75"/>
        <lane id=":107_13_1" index="1" disallow="pedestrian" speed="8.81" length="4.17" shape="575.26,495.01 576.07,493.77 576.80,491.18"/>
    </edge>
    <edge id=":107_14" function="internal">
        <lane id=":107_14_0" index="0" disallow="pedestrian" speed="9.41" length="4.07" shape="580.52,500.26 583.35,503.18"/>
    </edge>
    <edge id=":107_c0" function="crossing" crossingEdges="138 -138">
        <lane id=":107_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="586.01,498.71 575.74,506.35" outlineShape="587.20,500.31 576.94,507.96 576.86,508.02 576.94,507.96 576.32,507.26 575.64,506.74 574.91,506.41 574.12,506.27 573.27,506.32 573.06,506.37 574.55,504.75 584.82,497.10 584.99,496.97 585.32,497.65 586.11,498.83"/>
    </edge>
    <edge id=":107_c1" function="crossing" crossingEdges="-108 108">
        <lane id=":107_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="571.77,492.51 584.46,494.24" outlineShape="572.04,490.53 584.73,492.26 584.54,494.07 584.56,495.45 584.75,496.30 568.92,494.15 569.23,494.02 570.14,493.48 570.88,492.87 571.45,492.17 571.83,491.39"/>
    </edge>
    <edge id=":107_c2" function="crossing" crossingEdges="-113 113">
        <lane id=":107_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="574.25,505.89 570.02,493.81" outlineShape="572.36,506.55 568.14,494.47 568.10,494.38 569.23,494.02 570.14,493.48 570.88,492.87 571.45,492.17 571.52,492.03 571.91,493.15 576.14,505.23 576.46,507.42 576.32,507.26 575.64,506.74 574.91,506.41 574.12,506.27 573.27,506.32"/>
    </edge>
    <edge id=":107_w0" function="walkingarea">
        <lane id=":107_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.69" width="4.00" shape="572.36,506.55 573.02,508.44 575.33,509.15 576.94,507.96 576.32,507.26 575.64,506.74 574.91,506.41 574.12,506.27 573.27,506.32"/>
    </edge>
    <edge id=":107_w1" function="walkingarea">
        <lane id=":107_w1_0" index="0" allow="pedestrian" speed="2.78" length="4.95" width="4.00" shape="587.20,500.31 588.81,499.12 586.71,492.53 584.73,492.26 584.54,494.07 584.56,495.45 584.81,496.58 585.32,497.65 586.11,498.83"/>
    </edge>
    <edge id=":107_w2" function="walkingarea">
        <lane id=":107_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.14" width="4.00" shape="572.04,490.53 570.06,490.26 567.47,492.58 568.14,494.47 569.23,494.02 570.14,493.48 570.88,492.87 571.45,492.17 571.83,491.39"/>
    </edge>
    <edge id=":110_0" function="internal">
        <lane id=":110_0_0" index="0" disallow="pedestrian" speed="6.41" length="5.29" shape="444.10,73.32 441.52,72.76 439.47,73.22 439.08,73.60"/>
    </edge>
    <edge id=":110_1" function="internal">
        <lane id=":110_1_0" index="0" disallow="pedestrian" speed="13.89" length="23.24" shape="444.10,73.32 438.10,71.55 433.25,70.68 428.23,69.40 421.74,66.42"/>
        <lane id=":110_1_1" index="1" disallow="pedestrian" speed="13.89" length="23.24" shape="444.10,73.32 438.31,71.10 433.95,69.24 429.46,67.00 423.30,63.63"/>
    </edge>
    <edge id=":110_3" function="internal">
        <lane id=":110_3_0" index="0" disallow="pedestrian" speed="9.40" length="5.70" shape="444.10,73.32 439.14,70.74 439.06,70.66"/>
    </edge>
    <edge id=":110_15" function="internal">
        <lane id=":110_15_0" index="0" disallow="pedestrian" speed="6.41" length="4.27" shape="439.08,73.60 437.95,74.70 436.95,77.20"/>
    </edge>
    <edge id=":110_16" function="internal">
        <lane id=":110_16_0" index="0" disallow="pedestrian" speed="9.40" length="13.33" shape="439.06,70.66 436.04,67.45 434.80,63.46 435.44,58.76"/>
    </edge>
    <edge id=":110_4" function="internal">
        <lane id=":110_4_0" index="0" disallow="pedestrian" speed="7.46" length="7.33" shape="441.55,60.65 440.92,64.03 441.32,66.78 441.95,67.69"/>
    </edge>
    <edge id=":110_5" function="internal">
        <lane id=":110_5_0" index="0" disallow="pedestrian" speed="13.89" length="17.28" shape="441.55,60.65 436.95,77.20"/>
        <lane id=":110_5_1" index="1" disallow="pedestrian" speed="13.89" length="17.28" shape="438.49,59.70 433.84,76.44"/>
    </edge>
    <edge id=":110_7" function="internal">
        <lane id=":110_7_0" index="0" disallow="pedestrian" speed="8.52" length="3.50" shape="438.49,59.70 436.89,62.81"/>
    </edge>
    <edge id=":110_17" function="internal">
        <lane id=":110_17_0" index="0" disallow="pedestrian" speed="7.46" length="4.30" shape="441.95,67.69 442.76,68.87 445.23,70.32"/>
    </edge>
    <edge id=":110_18" function="internal">
        <lane id=":110_18_0" index="0" disallow="pedestrian" speed="8.52" length="15.30" shape="436.89,62.81 436.32,63.90 433.06,65.96 428.72,65.87 423.30,63.63"/>
    </edge>
    <edge id=":110_8" function="internal">
        <lane id=":110_8_0" index="0" disallow="pedestrian" speed="6.31" length="5.48" shape="424.85,60.83 427.43,61.81 429.55,61.64 430.01,61.26"/>
    </edge>
    <edge id=":110_9" function="internal">
        <lane id=":110_9_0" index="0" disallow="pedestrian" speed="13.89" length="22.51" shape="424.85,60.83 430.41,63.87 434.81,66.07 439.33,68.03 445.23,70.32"/>
    </edge>
    <edge id=":110_10" function="internal">
        <lane id=":110_10_0" index="0" disallow="pedestrian" speed="10.36" length="5.97" shape="424.85,60.83 429.64,64.15 429.73,64.26"/>
    </edge>
    <edge id=":110_19" function="internal">
        <lane id=":110_19_0" index="0" disallow="pedestrian" speed="6.31" length="4.29" shape="430.01,61.26 431.20,60.30 432.38,57.81"/>
    </edge>
    <edge id=":110_20" function="internal">
        <lane id=":110_20_0" index="0" disallow="pedestrian" speed="10.36" length="13.51" shape="429.73,64.26 432.74,67.87 434.14,71.96 433.84,76.44"/>
    </edge>
    <edge id=":110_11" function="internal">
        <lane id=":110_11_0" index="0" disallow="pedestrian" speed="7.94" length="7.07" shape="427.63,74.93 427.68,72.67 426.72,70.50 425.04,68.73"/>
    </edge>
    <edge id=":110_12" function="internal">
        <lane id=":110_12_0" index="0" disallow="pedestrian" speed="13.89" length="17.67" shape="427.63,74.93 432.38,57.81"/>
        <lane id=":110_12_1" index="1" disallow="pedestrian" speed="13.89" length="17.67" shape="430.74,75.69 435.44,58.76"/>
    </edge>
    <edge id=":110_14" function="internal">
        <lane id=":110_14_0" index="0" disallow="pedestrian" speed="8.59" length="4.34" shape="430.74,75.69 432.51,71.72"/>
    </edge>
    <edge id=":110_21" function="internal">
        <lane id=":110_21_0" index="0" disallow="pedestrian" speed="7.94" length="4.03" shape="425.04,68.73 424.74,68.42 421.74,66.42"/>
    </edge>
    <edge id=":110_22" function="internal">
        <lane id=":110_22_0" index="0" disallow="pedestrian" speed="8.59" length="13.72" shape="432.51,71.72 432.55,71.63 435.57,69.38 439.80,68.95 445.23,70.32"/>
    </edge>
    <edge id=":110_c0" function="crossing" crossingEdges="1036 -1036">
        <lane id=":110_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="443.92,68.12 441.66,74.11" outlineShape="445.79,68.83 443.53,74.81 442.29,74.47 441.20,74.45 440.29,74.75 439.53,75.37 439.45,75.50 439.79,73.40 442.05,67.41 442.74,65.59 442.83,66.04 443.46,67.20 444.45,68.13"/>
    </edge>
    <edge id=":110_c1" function="crossing" crossingEdges="1040 -1040">
        <lane id=":110_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="430.26,59.25 442.49,63.03" outlineShape="430.85,57.34 443.08,61.12 442.64,63.00 442.56,64.64 442.66,65.18 441.90,64.94 429.67,61.16 427.83,60.14 427.94,60.16 428.89,59.99 429.68,59.46 430.34,58.58"/>
    </edge>
    <edge id=":110_c2" function="crossing" crossingEdges="1044 -1044">
        <lane id=":110_c2_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="422.71,68.79 427.38,60.40" outlineShape="420.97,67.82 425.63,59.43 425.68,59.34 425.63,59.43 426.86,59.98 427.94,60.16 428.89,59.99 429.68,59.46 429.75,59.37 429.13,61.37 424.46,69.77 424.26,70.13 424.17,70.04 422.76,68.93"/>
    </edge>
    <edge id=":110_c3" function="crossing" crossingEdges="-111 111">
        <lane id=":110_c3_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="438.98,75.64 426.55,72.61" outlineShape="438.61,77.60 425.98,74.52 426.16,73.41 425.88,72.28 425.21,71.15 424.67,70.57 427.02,70.66 439.46,73.69 441.39,74.46 441.20,74.45 440.29,74.75 439.53,75.37 438.94,76.32"/>
    </edge>
    <edge id=":110_w0" function="walkingarea">
        <lane id=":110_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.38" width="4.00" shape="438.51,77.58 440.45,78.05 442.83,76.69 443.53,74.81 442.29,74.47 441.20,74.45 440.29,74.75 439.53,75.37 438.94,76.32"/>
    </edge>
    <edge id=":110_w1" function="walkingarea">
        <lane id=":110_w1_0" index="0" allow="pedestrian" speed="2.78" length="4.89" width="4.00" shape="445.79,68.83 446.50,66.96 444.99,61.71 443.08,61.12 442.64,63.00 442.56,64.64 442.83,66.04 443.46,67.20 444.45,68.13"/>
    </edge>
    <edge id=":110_w2" function="walkingarea">
        <lane id=":110_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.34" width="4.00" shape="430.85,57.34 428.94,56.74 426.60,57.68 425.63,59.43 426.86,59.98 427.94,60.16 428.89,59.99 429.68,59.46 430.34,58.58"/>
    </edge>
    <edge id=":110_w3" function="walkingarea">
        <lane id=":110_w3_0" index="0" allow="pedestrian" speed="2.78" length="5.06" width="4.00" shape="420.97,67.82 419.99,69.57 424.13,74.08 426.07,74.55 426.16,73.41 425.88,72.28 425.21,71.15 424.17,70.04 422.76,68.93"/>
    </edge>
    <edge id=":114_0" function="internal">
        <lane id=":114_0_0" index="0" disallow="pedestrian" speed="10.23" length="14.29" shape="460.37,655.49 457.96,654.80 454.41,655.57 449.70,657.81 447.22,659.38"/>
    </edge>
    <edge id=":114_1" function="internal">
        <lane id=":114_1_0" index="0" disallow="pedestrian" speed="13.89" length="24.69" shape="460.37,655.49 455.06,652.14 450.26,650.31 444.90,648.55 437.92,645.40"/>
        <lane id=":114_1_1" index="1" disallow="pedestrian" speed="13.89" length="24.69" shape="460.37,655.49 455.30,651.70 451.01,648.90 446.17,646.17 439.43,642.57"/>
    </edge>
    <edge id=":114_3" function="internal">
        <lane id=":114_3_0" index="0" disallow="pedestrian" speed="11.66" length="4.66" shape="460.37,655.49 457.10,652.18"/>
    </edge>
    <edge id=":114_15" function="internal">
        <lane id=":114_15_0" index="0" disallow="pedestrian" speed="10.23" length="4.00" shape="447.22,659.38 443.83,661.52"/>
    </edge>
    <edge id=":114_16" function="internal">
        <lane id=":114_16_0" index="0" disallow="pedestrian" speed="11.66" length="14.73" shape="457.10,652.18 456.99,652.08 454.84,648.05 453.92,643.40 454.22,638.14"/>
    </edge>
    <edge id=":114_4" function="internal">
        <lane id=":114_4_0" index="0" disallow="pedestrian" speed="10.07" length="10.29" shape="457.38,638.66 457.46,641.52 458.64,644.44 460.92,647.41 461.32,647.76"/>
    </edge>
    <edge id=":114_5" function="internal">
        <lane id=":114_5_0" index="0" disallow="pedestrian" speed="13.89" length="22.05" shape="457.38,638.66 455.75,644.00 452.64,649.15 448.07,654.11 445.16,656.40"/>
    </edge>
    <edge id=":114_6" function="internal">
        <lane id=":114_6_0" index="0" disallow="pedestrian" speed="8.96" length="5.48" shape="457.38,638.66 455.49,643.55 455.29,643.68"/>
    </edge>
    <edge id=":114_17" function="internal">
        <lane id=":114_17_0" index="0" disallow="pedestrian" speed="10.07" length="4.01" shape="461.32,647.76 464.30,650.44"/>
    </edge>
    <edge id=":114_18" function="internal">
        <lane id=":114_18_0" index="0" disallow="pedestrian" speed="13.89" length="4.01" shape="445.16,656.40 442.02,658.88"/>
    </edge>
    <edge id=":114_19" function="internal">
        <lane id=":114_19_0" index="0" disallow="pedestrian" speed="8.96" length="17.09" shape="455.29,643.68 451.87,645.84 446.52,645.51 439.43,642.57"/>
    </edge>
    <edge id=":114_7" function="internal">
        <lane id=":114_7_0" index="0" disallow="pedestrian" speed="6.86" length="8.05" shape="440.93,639.75 444.94,641.42 447.96,641.61 448.54,641.26"/>
    </edge>
    <edge id=":114_8" function="internal">
        <lane id=":114_8_0" index="0" disallow="pedestrian" speed="13.89" length="25.52" shape="440.93,639.75 446.88,642.30 452.12,643.90 457.61,646.10 464.30,650.44"/>
        <lane id=":114_8_1" index="1" disallow="pedestrian" speed="13.89" length="25.52" shape="440.93,639.75 446.60,642.71 451.22,645.23 456.05,648.30 462.34,652.97"/>
    </edge>
    <edge id=":114_10" function="internal">
        <lane id=":114_10_0" index="0" disallow="pedestrian" speed="9.12" length="5.27" shape="440.93,639.75 445.20,642.83"/>
    </edge>
    <edge id=":114_20" function="internal">
        <lane id=":114_20_0" index="0" disallow="pedestrian" speed="6.86" length="4.65" shape="448.54,641.26 450.00,640.35 451.06,637.62"/>
    </edge>
    <edge id=":114_21" function="internal">
        <lane id=":114_21_0" index="0" disallow="pedestrian" speed="9.12" length="20.30" shape="445.20,642.83 447.10,644.20 449.33,648.87 447.64,653.77 442.02,658.88"/>
    </edge>
    <edge id=":114_11" function="internal">
        <lane id=":114_11_0" index="0" disallow="pedestrian" speed="6.18" length="6.76" shape="438.39,653.61 440.80,651.42 441.53,649.31 440.98,648.16"/>
    </edge>
    <edge id=":114_12" function="internal">
        <lane id=":114_12_0" index="0" disallow="pedestrian" speed="13.89" length="16.88" shape="438.39,653.61 443.43,649.69 447.22,645.71 449.76,641.69 449.83,641.47"/>
        <lane id=":114_12_1" index="1" disallow="pedestrian" speed="13.89" length="19.45" shape="440.20,656.25 445.75,651.90 449.93,647.43 452.76,642.84 453.02,641.99"/>
    </edge>
    <edge id=":114_14" function="internal">
        <lane id=":114_14_0" index="0" disallow="pedestrian" speed="11.65" length="4.86" shape="440.20,656.25 444.41,653.82"/>
    </edge>
    <edge id=":114_22" function="internal">
        <lane id=":114_22_0" index="0" disallow="pedestrian" speed="6.18" length="4.21" shape="440.98,648.16 440.57,647.31 437.92,645.40"/>
    </edge>
    <edge id=":114_23" function="internal">
        <lane id=":114_23_0" index="0" disallow="pedestrian" speed="13.89" length="4.04" shape="449.83,641.47 451.06,637.62"/>
        <lane id=":114_23_1" index="1" disallow="pedestrian" speed="13.89" length="4.04" shape="453.02,641.99 454.22,638.14"/>
    </edge>
    <edge id=":114_24" function="internal">
        <lane id=":114_24_0" index="0" disallow="pedestrian" speed="11.65" length="19.08" shape="444.41,653.82 446.83,652.43 452.72,650.61 457.89,650.79 462.34,652.97"/>
    </edge>
    <edge id=":114_c0" function="crossing" crossingEdges="143 -143">
        <lane id=":114_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="463.71,647.95 457.81,655.53" outlineShape="465.28,649.18 459.39,656.75 458.22,656.33 456.55,656.48 455.34,656.89 456.23,654.30 462.13,646.72 462.30,646.50 463.13,647.36"/>
    </edge>
    <edge id=":114_c1" function="crossing" crossingEdges="-115 115">
        <lane id=":114_c1_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="449.16,639.33 458.63,640.89" outlineShape="449.48,637.36 458.96,638.92 458.92,640.51 459.31,642.16 459.78,643.10 458.31,642.86 448.83,641.30 446.91,639.95 447.15,639.97 448.27,639.57 449.05,638.70"/>
    </edge>
    <edge id=":114_c2" function="crossing" crossingEdges="155 -155">
        <lane id=":114_c2_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="438.93,647.75 443.45,639.28" outlineShape="437.17,646.81 441.69,638.34 443.85,639.35 445.43,639.82 445.22,640.22 440.70,648.69 439.38,650.35 439.58,649.42 439.27,648.52 438.47,647.65"/>
    </edge>
    <edge id=":114_c3" function="crossing" crossingEdges="147 -147">
        <lane id=":114_c3_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="446.39,661.70 439.13,651.16" outlineShape="444.74,662.84 437.48,652.30 438.68,651.31 439.38,650.35 439.58,649.42 439.27,648.52 440.77,650.03 448.04,660.57"/>
    </edge>
    <edge id=":114_w0" function="walkingarea">
        <lane id=":114_w0_0" index="0" allow="pedestrian" speed="2.78" length="10.04" width="4.00" shape="444.74,662.84 445.88,664.48 458.16,658.33 459.39,656.75 458.22,656.33 456.55,656.48 454.36,657.21 451.66,658.51 448.46,660.39"/>
    </edge>
    <edge id=":114_w1" function="walkingarea">
        <lane id=":114_w1_0" index="0" allow="pedestrian" speed="2.78" length="7.38" width="4.00" shape="465.28,649.18 466.51,647.60 460.93,639.24 458.96,638.92 458.92,640.51 459.31,642.16 460.15,643.85 461.42,645.58 463.13,647.36"/>
    </edge>
    <edge id=":114_w2" function="walkingarea">
        <lane id=":114_w2_0" index="0" allow="pedestrian" speed="2.78" length="4.87" width="4.00" shape="449.48,637.36 447.51,637.03 442.63,636.57 441.69,638.34 443.85,639.35 445.67,639.89 447.15,639.97 448.27,639.57 449.05,638.70"/>
    </edge>
    <edge id=":114_w3" function="walkingarea">
        <lane id=":114_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.36" width="4.00" shape="437.17,646.81 436.23,648.57 436.34,650.65 437.48,652.30 438.68,651.31 439.38,650.35 439.58,649.42 439.27,648.52 438.47,647.65"/>
    </edge>
    <edge id=":121_0" function="internal">
        <lane id=":121_0_0" index="0" disallow="pedestrian" speed="13.89" length="18.70" shape="725.10,432.45 721.15,428.60 718.78,425.57 717.28,422.03 715.93,416.70"/>
    </edge>
    <edge id=":121_1" function="internal">
        <lane id=":121_1_0" index="0" disallow="pedestrian" speed="7.80" length="4.86" shape="725.10,432.45 722.06,428.66"/>
    </edge>
    <edge id=":121_6" function="internal">
        <lane id=":121_6_0" index="0" disallow="pedestrian" speed="7.80" length="11.95" shape="722.06,428.66 721.35,425.18 722.96,422.02 726.90,419.17"/>
    </edge>
    <edge id=":121_2" function="internal">
        <lane id=":121_2_0" index="0" disallow="pedestrian" speed="6.23" length="10.27" shape="728.39,422.00 725.99,423.74 725.00,425.67 725.44,427.80 727.29,430.11"/>
    </edge>
    <edge id=":121_3" function="internal">
        <lane id=":121_3_0" index="0" disallow="pedestrian" speed="7.90" length="16.59" shape="728.39,422.00 723.84,423.66 720.25,423.33 717.61,421.01 715.93,416.70"/>
    </edge>
    <edge id=":121_4" function="internal">
        <lane id=":121_4_0" index="0" disallow="pedestrian" speed="6.38" length="6.16" shape="719.06,416.00 720.10,418.65 721.75,420.06 722.89,420.15"/>
    </edge>
    <edge id=":121_5" function="internal">
        <lane id=":121_5_0" index="0" disallow="pedestrian" speed="13.89" length="16.78" shape="719.06,416.00 720.26,420.78 721.62,423.95 723.75,426.67 727.29,430.11"/>
    </edge>
    <edge id=":121_7" function="internal">
        <lane id=":121_7_0" index="0" disallow="pedestrian" speed="6.38" length="4.20" shape="722.89,420.15 724.02,420.23 726.90,419.17"/>
    </edge>
    <edge id=":121_c0" function="crossing" crossingEdges="275 -275">
        <lane id=":121_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="726.93,427.58 722.55,432.24" outlineShape="728.39,428.95 724.01,433.61 719.75,432.30 722.64,435.07 724.01,433.61 721.09,430.87 725.47,426.21 727.17,425.03 726.83,425.92 726.92,426.87 727.44,427.88"/>
    </edge>
    <edge id=":121_c1" function="crossing" crossingEdges="321 -321">
        <lane id=":121_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="724.38,418.69 727.37,424.35" outlineShape="726.15,417.76 729.14,423.42 727.94,424.19 727.17,425.03 726.83,425.92 726.92,426.87 725.60,425.28 722.61,419.62 721.70,417.89 722.51,418.42 723.53,418.58 724.74,418.36"/>
    </edge>
    <edge id=":121_c2" function="crossing" crossingEdges="-122 122">
        <lane id=":121_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="714.81,419.00 721.06,417.59" outlineShape="714.28,417.08 720.71,415.62 721.05,416.95 721.68,417.88 722.51,418.42 723.53,418.58 721.50,419.55 715.25,420.95"/>
    </edge>
    <edge id=":121_w0" function="walkingarea">
        <lane id=":121_w0_0" index="0" allow="pedestrian" speed="2.78" length="12.44" width="4.00" shape="714.37,417.05 712.42,417.49 713.44,421.71 714.43,424.86 715.62,427.37 717.24,429.64 719.50,432.07 722.64,435.07 724.01,433.61 721.02,430.76 718.88,428.48 717.36,426.38 716.26,424.04 715.33,421.07"/>
    </edge>
    <edge id=":121_w1" function="walkingarea">
        <lane id=":121_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.36" width="4.00" shape="728.39,428.95 729.76,427.49 730.07,425.19 729.14,423.42 727.94,424.19 727.17,425.03 726.83,425.92 726.92,426.87 727.44,427.88"/>
    </edge>
    <edge id=":121_w2" function="walkingarea">
        <lane id=":121_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.55" width="4.00" shape="726.15,417.76 725.22,415.99 722.57,415.20 720.62,415.64 721.05,416.95 721.68,417.88 722.51,418.42 723.53,418.58 724.74,418.36"/>
    </edge>
    <edge id=":131_0" function="internal">
        <lane id=":131_0_0" index="0" disallow="pedestrian" speed="13.89" length="18.72" shape="836.72,270.43 831.24,274.68 827.32,277.98 824.79,281.84 824.36,283.84"/>
    </edge>
    <edge id=":131_1" function="internal">
        <lane id=":131_1_0" index="0" disallow="pedestrian" speed="13.89" length="25.90" shape="836.72,270.43 830.61,275.46 826.05,278.55 820.96,280.51 813.28,282.14"/>
        <lane id=":131_1_1" index="1" disallow="pedestrian" speed="13.89" length="25.90" shape="834.68,267.97 828.96,272.69 824.68,275.60 819.92,277.45 812.72,278.99"/>
    </edge>
    <edge id=":131_3" function="internal">
        <lane id=":131_3_0" index="0" disallow="pedestrian" speed="8.48" length="6.65" shape="834.68,267.97 829.09,271.57"/>
    </edge>
    <edge id=":131_14" function="internal">
        <lane id=":131_14_0" index="0" disallow="pedestrian" speed="13.89" length="4.03" shape="824.36,283.84 823.50,287.78"/>
    </edge>
    <edge id=":131_15" function="internal">
        <lane id=":131_15_0" index="0" disallow="pedestrian" speed="8.48" length="14.83" shape="829.09,271.57 828.97,271.65 824.39,272.30 820.94,269.93 818.62,264.53"/>
    </edge>
    <edge id=":131_4" function="internal">
        <lane id=":131_4_0" index="0" disallow="pedestrian" speed="6.19" length="6.57" shape="824.82,262.95 826.02,265.91 827.72,267.32 828.89,267.25"/>
    </edge>
    <edge id=":131_5" function="internal">
        <lane id=":131_5_0" index="0" disallow="pedestrian" speed="13.89" length="25.13" shape="824.82,262.95 826.04,270.51 825.66,276.15 824.54,281.39 823.50,287.78"/>
    </edge>
    <edge id=":131_6" function="internal">
        <lane id=":131_6_0" index="0" disallow="pedestrian" speed="9.28" length="5.88" shape="821.72,263.74 822.40,269.59"/>
    </edge>
    <edge id=":131_16" function="internal">
        <lane id=":131_16_0" index="0" disallow="pedestrian" speed="6.19" length="4.23" shape="828.89,267.25 829.93,267.18 832.64,265.50"/>
    </edge>
    <edge id=":131_17" function="internal">
        <lane id=":131_17_0" index="0" disallow="pedestrian" speed="9.28" length="14.64" shape="822.40,269.59 821.13,274.07 817.90,277.21 812.72,278.99"/>
    </edge>
    <edge id=":131_7" function="internal">
        <lane id=":131_7_0" index="0" disallow="pedestrian" speed="7.37" length="8.53" shape="812.15,275.84 814.53,274.79 815.88,272.69 816.21,269.53 816.17,269.28"/>
    </edge>
    <edge id=":131_8" function="internal">
        <lane id=":131_8_0" index="0" disallow="pedestrian" speed="13.89" length="23.31" shape="812.15,275.84 818.42,274.38 823.20,272.40 827.57,269.56 832.64,265.50"/>
    </edge>
    <edge id=":131_9" function="internal">
        <lane id=":131_9_0" index="0" disallow="pedestrian" speed="8.65" length="3.78" shape="812.15,275.84 815.93,275.76"/>
    </edge>
    <edge id=":131_18" function="internal">
        <lane id=":131_18_0" index="0" disallow="pedestrian" speed="7.37" length="4.01" shape="816.17,269.28 815.52,265.32"/>
    </edge>
    <edge id=":131_19" function="internal">
        <lane id=":131_19_0" index="0" disallow="pedestrian" speed="8.65" length="16.44" shape="815.93,275.76 817.62,275.73 821.34,277.69 823.30,281.70 823.50,287.78"/>
    </edge>
    <edge id=":131_10" function="internal">
        <lane id=":131_10_0" index="0" disallow="pedestrian" speed="6.49" length="6.69" shape="820.32,287.47 820.12,284.62 818.88,282.78 817.36,282.23"/>
    </edge>
    <edge id=":131_11" function="internal">
        <lane id=":131_11_0" index="0" disallow="pedestrian" speed="13.89" length="23.04" shape="820.32,287.47 820.36,281.36 819.32,276.78 817.58,272.02 815.52,265.32"/>
        <lane id=":131_11_1" index="1" disallow="pedestrian" speed="13.89" length="23.04" shape="820.32,287.47 820.85,281.26 820.88,276.45 820.21,271.42 818.62,264.53"/>
    </edge>
    <edge id=":131_13" function="internal">
        <lane id=":131_13_0" index="0" disallow="pedestrian" speed="13.89" length="9.63" shape="820.32,287.47 821.56,280.74 822.65,278.18"/>
    </edge>
    <edge id=":131_20" function="internal">
        <lane id=":131_20_0" index="0" disallow="pedestrian" speed="6.49" length="4.13" shape="817.36,282.23 816.60,281.96 813.28,282.14"/>
    </edge>
    <edge id=":131_21" function="internal">
        <lane id=":131_21_0" index="0" disallow="pedestrian" speed="13.89" length="16.34" shape="822.65,278.18 823.94,275.15 827.60,270.23 832.64,265.50"/>
    </edge>
    <edge id=":131_c0" function="crossing" crossingEdges="891 -891">
        <lane id=":131_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="830.08,265.55 836.20,272.94" outlineShape="831.55,264.19 837.74,271.67 834.56,274.10 834.66,274.22 828.54,266.82 827.52,264.97 828.32,265.49 829.27,265.54 830.37,265.14"/>
    </edge>
    <edge id=":131_c1" function="crossing" crossingEdges="893 -893">
        <lane id=":131_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="814.46,267.65 826.86,264.50" outlineShape="813.87,265.74 826.47,262.54 826.87,264.00 827.52,264.97 828.32,265.49 829.27,265.54 827.36,266.44 814.95,269.59 814.58,269.69 814.46,268.12"/>
    </edge>
    <edge id=":131_c2" function="crossing" crossingEdges="-132 132">
        <lane id=":131_c2_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="815.53,283.36 813.84,273.91" outlineShape="813.56,283.71 811.87,274.26 813.06,273.82 813.92,272.99 814.44,271.76 814.47,271.48 815.81,273.56 817.50,283.01 817.71,284.17 816.62,283.67 815.26,283.53"/>
    </edge>
    <edge id=":131_c3" function="crossing" crossingEdges="-885 885">
        <lane id=":131_c3_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="825.29,285.94 818.91,285.33" outlineShape="825.10,287.93 818.73,287.32 818.70,285.94 818.35,284.87 817.65,284.11 816.85,283.76 819.10,283.34 825.47,283.94 825.76,283.97"/>
    </edge>
    <edge id=":131_w0" function="walkingarea">
        <lane id=":131_w0_0" index="0" allow="pedestrian" speed="2.78" length="13.04" width="4.00" shape="825.10,287.93 827.09,288.12 839.02,273.21 837.74,271.67 834.12,274.44 831.15,276.52 828.81,278.41 827.04,280.61 825.82,283.62"/>
    </edge>
    <edge id=":131_w1" function="walkingarea">
        <lane id=":131_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.36" width="4.00" shape="831.62,264.27 830.34,262.73 828.31,262.07 826.37,262.56 826.87,264.00 827.52,264.97 828.32,265.49 829.27,265.54 830.37,265.14"/>
    </edge>
    <edge id=":131_w2" function="walkingarea">
        <lane id=":131_w2_0" index="0" allow="pedestrian" speed="2.78" length="5.41" width="4.00" shape="813.97,265.71 812.03,266.21 811.52,272.29 811.87,274.26 813.06,273.82 813.92,272.99 814.44,271.76 814.62,270.14 814.46,268.12"/>
    </edge>
    <edge id=":131_w3" function="walkingarea">
        <lane id=":131_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.80" width="4.00" shape="813.56,283.71 813.91,285.68 816.73,287.13 818.73,287.32 818.70,285.94 818.35,284.87 817.65,284.11 816.62,283.67 815.26,283.53"/>
    </edge>
    <edge id=":133_0" function="internal">
        <lane id=":133_0_0" index="0" disallow="pedestrian" speed="13.89" length="24.12" shape="638.49,259.26 633.61,254.86 630.28,250.55 627.92,245.59 625.97,239.28"/>
    </edge>
    <edge id=":133_1" function="internal">
        <lane id=":133_1_0" index="0" disallow="pedestrian" speed="9.59" length="4.89" shape="638.49,259.26 635.28,255.57"/>
    </edge>
    <edge id=":133_6" function="internal">
        <lane id=":133_6_0" index="0" disallow="pedestrian" speed="9.59" length="17.95" shape="635.28,255.57 634.80,255.02 633.84,250.36 635.60,245.28 640.09,239.79"/>
    </edge>
    <edge id=":133_2" function="internal">
        <lane id=":133_2_0" index="0" disallow="pedestrian" speed="7.79" length="9.53" shape="644.55,244.38 640.99,248.37 639.13,251.77 639.11,252.07"/>
    </edge>
    <edge id=":133_3" function="internal">
        <lane id=":133_3_0" index="0" disallow="pedestrian" speed="8.49" length="18.35" shape="642.32,242.09 636.67,246.42 632.05,247.40 628.49,245.02 627.60,242.98"/>
    </edge>
    <edge id=":133_7" function="internal">
        <lane id=":133_7_0" index="0" disallow="pedestrian" speed="7.79" length="5.17" shape="639.11,252.07 638.96,254.56 640.49,256.76"/>
    </edge>
    <edge id=":133_8" function="internal">
        <lane id=":133_8_0" index="0" disallow="pedestrian" speed="8.49" length="4.05" shape="627.60,242.98 625.97,239.28"/>
    </edge>
    <edge id=":133_4" function="internal">
        <lane id=":133_4_0" index="0" disallow="pedestrian" speed="6.18" length="6.96" shape="632.15,237.61 633.44,240.69 635.19,242.08 636.56,241.90"/>
    </edge>
    <edge id=":133_5" function="internal">
        <lane id=":133_5_0" index="0" disallow="pedestrian" speed="13.89" length="22.19" shape="629.06,238.44 630.93,244.83 632.90,249.17 635.80,252.73 640.49,256.76"/>
    </edge>
    <edge id=":133_9" function="internal">
        <lane id=":133_9_0" index="0" disallow="pedestrian" speed="6.18" length="4.20" shape="636.56,241.90 637.41,241.78 640.09,239.79"/>
    </edge>
    <edge id=":133_c0" function="crossing" crossingEdges="-134 134">
        <lane id=":133_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="639.92,254.26 635.93,259.26" outlineShape="641.49,255.51 637.50,260.51 633.24,259.43 636.25,262.07 637.43,260.59 634.37,258.01 638.36,253.01 640.84,251.77 640.47,253.21 640.68,254.49"/>
    </edge>
    <edge id=":133_c1" function="crossing" crossingEdges="427 -427">
        <lane id=":133_c1_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="637.54,240.04 644.24,246.92" outlineShape="638.97,238.65 645.67,245.53 643.47,247.84 642.96,248.48 642.80,248.32 636.11,241.44 634.91,239.68 635.72,240.17 636.67,240.16 637.75,239.65"/>
    </edge>
    <edge id=":133_c2" function="crossing" crossingEdges="469 -469">
        <lane id=":133_c2_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="624.94,241.62 634.21,239.13" outlineShape="624.42,239.69 633.69,237.20 634.23,238.69 634.91,239.68 635.72,240.17 636.66,240.16 634.73,241.06 625.46,243.55"/>
    </edge>
    <edge id=":133_w0" function="walkingarea">
        <lane id=":133_w0_0" index="0" allow="pedestrian" speed="2.78" length="16.07" width="4.00" shape="624.42,239.69 622.49,240.21 623.87,244.75 625.48,248.78 627.41,252.42 629.79,255.78 632.70,258.96 636.25,262.07 637.50,260.51 633.41,257.13 630.55,254.34 628.56,251.68 627.10,248.66 625.83,244.82"/>
    </edge>
    <edge id=":133_w1" function="walkingarea">
        <lane id=":133_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.81" width="4.00" shape="641.49,255.51 642.74,253.94 647.07,246.96 645.67,245.53 643.47,247.84 641.86,249.89 640.87,251.68 640.47,253.21 640.68,254.49"/>
    </edge>
    <edge id=":133_w2" function="walkingarea">
        <lane id=":133_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.36" width="4.00" shape="638.97,238.65 637.58,237.21 635.63,236.68 633.69,237.20 634.23,238.69 634.91,239.68 635.72,240.17 636.67,240.16 637.75,239.65"/>
    </edge>
    <edge id=":1359_w0" function="walkingarea">
        <lane id=":1359_w0_0" index="0" allow="pedestrian" speed="2.78" length="11.60" width="2.00" shape="133.72,523.36 132.26,521.99 142.20,531.27 140.74,529.91"/>
    </edge>
    <edge id=":1363_w0" function="walkingarea">
        <lane id=":1363_w0_0" index="0" allow="pedestrian" speed="2.78" length="11.60" width="2.00" shape="270.62,510.11 269.24,511.55 278.66,501.74 277.28,503.19"/>
    </edge>
    <edge id=":137_0" function="internal">
        <lane id=":137_0_0" index="0" disallow="pedestrian" speed="9.32" length="12.40" shape="653.52,604.93 651.27,602.25 648.07,600.79 643.90,600.56 642.71,600.79"/>
    </edge>
    <edge id=":137_1" function="internal">
        <lane id=":137_1_0" index="0" disallow="pedestrian" speed="13.89" length="19.32" shape="653.52,604.93 650.38,600.21 647.47,597.53 644.35,594.99 640.53,590.70"/>
        <lane id=":137_1_1" index="1" disallow="pedestrian" speed="13.89" length="19.32" shape="653.52,604.93 650.78,599.92 648.76,596.57 646.51,593.37 643.10,588.79"/>
    </edge>
    <edge id=":137_3" function="internal">
        <lane id=":137_3_0" index="0" disallow="pedestrian" speed="12.12" length="5.32" shape="653.52,604.93 651.99,600.47 651.99,599.86"/>
    </edge>
    <edge id=":137_13" function="internal">
        <lane id=":137_13_0" index="0" disallow="pedestrian" speed="9.32" length="4.02" shape="642.71,600.79 638.77,601.54"/>
    </edge>
    <edge id=":137_14" function="internal">
        <lane id=":137_14_0" index="0" disallow="pedestrian" speed="12.12" length="15.91" shape="651.99,599.86 651.99,595.66 653.51,590.49 656.57,584.97"/>
    </edge>
    <edge id=":137_4" function="internal">
        <lane id=":137_4_0" index="0" disallow="pedestrian" speed="10.69" length="11.63" shape="661.89,588.52 658.72,593.66 656.74,597.86 656.52,598.78"/>
    </edge>
    <edge id=":137_5" function="internal">
        <lane id=":137_5_0" index="0" disallow="pedestrian" speed="13.89" length="27.43" shape="661.89,588.52 656.51,594.82 651.17,598.14 645.40,599.91 638.77,601.54"/>
    </edge>
    <edge id=":137_6" function="internal">
        <lane id=":137_6_0" index="0" disallow="pedestrian" speed="8.51" length="6.75" shape="659.23,586.74 655.08,591.56 654.72,591.73"/>
    </edge>
    <edge id=":137_15" function="internal">
        <lane id=":137_15_0" index="0" disallow="pedestrian" speed="10.69" length="4.73" shape="656.52,598.78 655.95,601.11 656.34,603.42"/>
    </edge>
    <edge id=":137_16" function="internal">
        <lane id=":137_16_0" index="0" disallow="pedestrian" speed="8.51" length="13.66" shape="654.72,591.73 651.02,593.50 647.02,592.58 643.10,588.79"/>
    </edge>
    <edge id=":137_7" function="internal">
        <lane id=":137_7_0" index="0" disallow="pedestrian" speed="6.28" length="6.21" shape="648.23,584.97 650.40,587.18 652.51,587.92 653.34,587.62"/>
    </edge>
    <edge id=":137_8" function="internal">
        <lane id=":137_8_0" index="0" disallow="pedestrian" speed="13.89" length="20.26" shape="648.23,584.97 651.37,590.02 652.77,593.92 653.93,597.95 656.34,603.42"/>
    </edge>
    <edge id=":137_9" function="internal">
        <lane id=":137_9_0" index="0" disallow="pedestrian" speed="8.47" length="4.35" shape="645.66,586.88 647.65,590.75"/>
    </edge>
    <edge id=":137_17" function="internal">
        <lane id=":137_17_0" index="0" disallow="pedestrian" speed="6.28" length="4.29" shape="653.34,587.62 654.56,587.18 656.57,584.97"/>
    </edge>
    <edge id=":137_18" function="internal">
        <lane id=":137_18_0" index="0" disallow="pedestrian" speed="8.47" length="16.15" shape="647.65,590.75 648.16,591.73 647.84,595.79 644.71,599.06 638.77,601.54"/>
    </edge>
    <edge id=":137_10" function="internal">
        <lane id=":137_10_0" index="0" disallow="pedestrian" speed="6.22" length="6.16" shape="637.90,598.46 640.66,597.24 642.03,595.54 642.01,594.59"/>
    </edge>
    <edge id=":137_11" function="internal">
        <lane id=":137_11_0" index="0" disallow="pedestrian" speed="13.89" length="23.71" shape="637.90,598.46 644.09,596.37 648.75,593.81 652.66,590.20 656.57,584.97"/>
    </edge>
    <edge id=":137_12" function="internal">
        <lane id=":137_12_0" index="0" disallow="pedestrian" speed="10.43" length="7.23" shape="637.90,598.46 644.19,597.31 645.01,597.38"/>
    </edge>
    <edge id=":137_19" function="internal">
        <lane id=":137_19_0" index="0" disallow="pedestrian" speed="6.22" length="4.26" shape="642.01,594.59 641.98,593.36 640.53,590.70"/>
    </edge>
    <edge id=":137_20" function="internal">
        <lane id=":137_20_0" index="0" disallow="pedestrian" speed="10.43" length="13.56" shape="645.01,597.38 649.36,597.75 653.41,599.79 656.34,603.42"/>
    </edge>
    <edge id=":137_c0" function="crossing" crossingEdges="933 -933">
        <lane id=":137_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="656.80,600.90 651.16,603.92" outlineShape="657.75,602.66 652.10,605.68 650.94,604.10 649.38,602.98 648.95,602.83 658.45,597.75 658.36,597.94 657.68,599.94 657.48,601.51"/>
    </edge>
    <edge id=":137_c1" function="crossing" crossingEdges="929 -929">
        <lane id=":137_c1_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="654.12,585.74 662.10,591.08" outlineShape="655.24,584.08 663.22,589.41 661.13,592.68 661.06,592.79 653.01,587.40 651.50,585.83 652.46,586.07 653.41,585.85 654.33,585.19"/>
    </edge>
    <edge id=":137_c2" function="crossing" crossingEdges="-138 138">
        <lane id=":137_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="640.44,593.26 650.71,585.62" outlineShape="639.25,591.66 649.59,583.95 650.52,585.15 651.50,585.83 652.46,586.07 653.41,585.85 651.90,587.22 641.63,594.86 639.75,595.74 640.26,594.94 640.35,593.99 640.01,592.89"/>
    </edge>
    <edge id=":137_c3" function="crossing" crossingEdges="917 -917">
        <lane id=":137_c3_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="641.13,602.53 639.38,596.38" outlineShape="639.21,603.08 637.46,596.92 638.82,596.41 639.75,595.74 640.26,594.94 640.35,593.99 641.31,595.83 643.06,601.99 643.14,602.29 642.34,602.36"/>
    </edge>
    <edge id=":137_w0" function="walkingarea">
        <lane id=":137_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.16" width="4.00" shape="639.21,603.08 639.75,605.00 650.34,606.63 652.10,605.68 650.94,604.10 649.38,602.98 647.43,602.31 645.08,602.11 642.34,602.36"/>
    </edge>
    <edge id=":137_w1" function="walkingarea">
        <lane id=":137_w1_0" index="0" allow="pedestrian" speed="2.78" length="8.96" width="4.00" shape="657.75,602.66 659.51,601.72 664.88,590.53 663.22,589.41 661.13,592.68 659.51,595.52 658.36,597.94 657.68,599.94 657.48,601.51"/>
    </edge>
    <edge id=":137_w2" function="walkingarea">
        <lane id=":137_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.45" width="4.00" shape="655.24,584.08 653.57,582.96 651.12,582.82 649.51,584.01 650.52,585.15 651.50,585.83 652.46,586.07 653.41,585.85 654.33,585.19"/>
    </edge>
    <edge id=":137_w3" function="walkingarea">
        <lane id=":137_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.36" width="4.00" shape="639.25,591.66 637.64,592.85 636.91,595.00 637.46,596.92 638.82,596.41 639.75,595.74 640.26,594.94 640.35,593.99 640.01,592.89"/>
    </edge>
    <edge id=":14_0" function="internal">
        <lane id=":14_0_0" index="0" disallow="pedestrian" speed="13.89" length="14.80" shape="354.57,417.75 352.82,413.82 350.98,411.48 348.57,409.52 345.12,406.77"/>
    </edge>
    <edge id=":14_1" function="internal">
        <lane id=":14_1_0" index="0" disallow="pedestrian" speed="11.17" length="2.67" shape="354.57,417.75 354.20,415.10"/>
    </edge>
    <edge id=":14_7" function="internal">
        <lane id=":14_7_0" index="0" disallow="pedestrian" speed="11.17" length="13.50" shape="354.20,415.10 354.16,414.81 354.89,411.38 356.76,407.46 359.77,403.03"/>
    </edge>
    <edge id=":14_2" function="internal">
        <lane id=":14_2_0" index="0" disallow="pedestrian" speed="10.05" length="13.00" shape="362.31,404.98 359.73,408.69 358.08,411.87 357.36,414.53 357.57,416.66"/>
    </edge>
    <edge id=":14_3" function="internal">
        <lane id=":14_3_0" index="0" disallow="pedestrian" speed="9.21" length="19.97" shape="362.31,404.98 358.37,408.84 354.19,410.42 349.77,409.73 345.12,406.77"/>
    </edge>
    <edge id=":14_4" function="internal">
        <lane id=":14_4_0" index="0" disallow="pedestrian" speed="6.45" length="4.93" shape="349.29,401.91 351.44,403.28 353.48,403.60 353.78,403.49"/>
        <lane id=":14_4_1" index="1" disallow="pedestrian" speed="7.95" length="10.56" shape="347.21,404.34 350.61,406.51 353.83,407.01 356.89,405.85"/>
    </edge>
    <edge id=":14_6" function="internal">
        <lane id=":14_6_0" index="0" disallow="pedestrian" speed="13.89" length="16.44" shape="347.21,404.34 351.02,407.42 353.65,409.63 355.66,412.28 357.57,416.66"/>
    </edge>
    <edge id=":14_8" function="internal">
        <lane id=":14_8_0" index="0" disallow="pedestrian" speed="6.45" length="4.29" shape="353.78,403.49 355.41,402.87 357.23,401.09"/>
        <lane id=":14_8_1" index="1" disallow="pedestrian" speed="7.95" length="4.03" shape="356.89,405.85 359.77,403.03"/>
    </edge>
    <edge id=":14_c0" function="crossing" crossingEdges="-1151 1151">
        <lane id=":14_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="358.40,414.23 352.38,416.41" outlineShape="359.08,416.11 353.06,418.29 352.97,418.33 351.95,415.61 351.38,414.65 359.98,411.54 359.68,412.12 359.11,413.69 358.91,415.02"/>
    </edge>
    <edge id=":14_c1" function="crossing" crossingEdges="54 -54">
        <lane id=":14_c1_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="354.74,401.70 362.36,407.54" outlineShape="355.96,400.12 363.58,405.95 363.66,406.01 363.58,405.95 361.91,408.25 361.29,409.24 361.15,409.13 353.53,403.29 352.08,401.72 352.35,401.83 353.30,401.90 354.22,401.63 355.11,401.04"/>
    </edge>
    <edge id=":14_c2" function="crossing" crossingEdges="-15 15">
        <lane id=":14_c2_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="345.59,409.29 351.85,402.00" outlineShape="344.01,408.06 350.40,400.63 351.36,401.43 352.35,401.83 353.30,401.90 354.22,401.63 354.46,401.47 353.37,403.31 347.11,410.59 347.21,410.47 346.38,409.85"/>
    </edge>
    <edge id=":14_w0" function="walkingarea">
        <lane id=":14_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.45" width="4.00" shape="344.08,407.98 342.77,409.50 351.18,418.98 353.06,418.29 351.95,415.61 350.85,413.75 349.64,412.40 348.19,411.21 346.38,409.85"/>
    </edge>
    <edge id=":14_w1" function="walkingarea">
        <lane id=":14_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.79" width="4.00" shape="359.08,416.11 360.96,415.43 365.17,407.17 363.58,405.95 361.91,408.25 360.61,410.31 359.68,412.12 359.11,413.69 358.91,415.02"/>
    </edge>
    <edge id=":14_w2" function="walkingarea">
        <lane id=":14_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.31" width="4.00" shape="355.96,400.12 354.37,398.90 351.64,399.18 350.33,400.70 351.36,401.43 352.35,401.83 353.30,401.90 354.22,401.63 355.11,401.04"/>
    </edge>
    <edge id=":142_0" function="internal">
        <lane id=":142_0_0" index="0" disallow="pedestrian" speed="6.19" length="6.58" shape="523.84,713.04 522.85,710.00 521.26,708.48 520.08,708.47"/>
    </edge>
    <edge id=":142_1" function="internal">
        <lane id=":142_1_0" index="0" disallow="pedestrian" speed="13.89" length="14.45" shape="523.84,713.04 522.74,707.74 521.33,704.19 518.89,701.25 517.82,700.36"/>
    </edge>
    <edge id=":142_2" function="internal">
        <lane id=":142_2_0" index="0" disallow="pedestrian" speed="13.89" length="23.06" shape="523.84,713.04 523.01,706.69 523.19,701.61 524.36,696.63 526.53,690.56"/>
    </edge>
    <edge id=":142_13" function="internal">
        <lane id=":142_13_0" index="0" disallow="pedestrian" speed="6.19" length="4.23" shape="520.08,708.47 519.04,708.46 516.22,709.95"/>
    </edge>
    <edge id=":142_14" function="internal">
        <lane id=":142_14_0" index="0" disallow="pedestrian" speed="13.89" length="4.00" shape="517.82,700.36 514.74,697.80"/>
    </edge>
    <edge id=":142_3" function="internal">
        <lane id=":142_3_0" index="0" disallow="pedestrian" speed="13.89" length="20.71" shape="529.52,691.70 527.86,697.40 527.82,701.58 528.79,705.87 530.14,711.92"/>
    </edge>
    <edge id=":142_4" function="internal">
        <lane id=":142_4_0" index="0" disallow="pedestrian" speed="13.89" length="19.05" shape="529.52,691.70 527.08,697.67 524.58,702.14 521.22,705.95 519.35,707.45"/>
    </edge>
    <edge id=":142_5" function="internal">
        <lane id=":142_5_0" index="0" disallow="pedestrian" speed="8.49" length="6.18" shape="529.52,691.70 526.65,697.17"/>
    </edge>
    <edge id=":142_15" function="internal">
        <lane id=":142_15_0" index="0" disallow="pedestrian" speed="13.89" length="4.01" shape="519.35,707.45 516.22,709.95"/>
    </edge>
    <edge id=":142_16" function="internal">
        <lane id=":142_16_0" index="0" disallow="pedestrian" speed="8.49" length="13.55" shape="526.65,697.17 523.23,700.01 519.26,700.22 514.74,697.80"/>
    </edge>
    <edge id=":142_6" function="internal">
        <lane id=":142_6_0" index="0" disallow="pedestrian" speed="6.25" length="5.85" shape="518.67,692.75 521.19,694.19 523.34,694.31 523.99,693.87"/>
    </edge>
    <edge id=":142_7" function="internal">
        <lane id=":142_7_0" index="0" disallow="pedestrian" speed="13.89" length="22.03" shape="518.67,692.75 523.90,697.09 526.97,700.78 528.76,705.25 530.14,711.92"/>
        <lane id=":142_7_1" index="1" disallow="pedestrian" speed="13.89" length="22.03" shape="516.70,695.28 521.40,699.17 524.15,702.49 525.75,706.49 526.99,712.48"/>
    </edge>
    <edge id=":142_9" function="internal">
        <lane id=":142_9_0" index="0" disallow="pedestrian" speed="8.18" length="5.15" shape="516.70,695.28 520.26,698.99"/>
    </edge>
    <edge id=":142_17" function="internal">
        <lane id=":142_17_0" index="0" disallow="pedestrian" speed="6.25" length="4.27" shape="523.99,693.87 525.12,693.10 526.53,690.56"/>
    </edge>
    <edge id=":142_18" function="internal">
        <lane id=":142_18_0" index="0" disallow="pedestrian" speed="8.18" length="12.99" shape="520.26,698.99 521.37,702.67 520.02,706.33 516.22,709.95"/>
    </edge>
    <edge id=":142_10" function="internal">
        <lane id=":142_10_0" index="0" disallow="pedestrian" speed="6.71" length="7.60" shape="514.35,707.35 516.85,704.98 517.74,702.60 517.28,701.04"/>
    </edge>
    <edge id=":142_11" function="internal">
        <lane id=":142_11_0" index="0" disallow="pedestrian" speed="13.89" length="21.24" shape="514.35,707.35 519.18,703.58 522.15,700.27 524.27,696.30 526.53,690.56"/>
    </edge>
    <edge id=":142_12" function="internal">
        <lane id=":142_12_0" index="0" disallow="pedestrian" speed="7.78" length="3.80" shape="514.35,707.35 517.72,705.57"/>
    </edge>
    <edge id=":142_19" function="internal">
        <lane id=":142_19_0" index="0" disallow="pedestrian" speed="6.71" length="4.20" shape="517.28,701.04 517.04,700.21 514.74,697.80"/>
    </edge>
    <edge id=":142_20" function="internal">
        <lane id=":142_20_0" index="0" disallow="pedestrian" speed="7.78" length="14.12" shape="517.72,705.57 519.04,704.88 522.71,704.91 525.36,707.44 526.99,712.48"/>
    </edge>
    <edge id=":142_c0" function="crossing" crossingEdges="576 -576">
        <lane id=":142_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="531.36,709.66 521.91,711.36" outlineShape="531.71,711.63 522.26,713.32 522.17,713.34 522.26,713.32 521.87,711.85 521.29,710.83 520.53,710.26 519.59,710.14 521.56,709.39 531.01,707.70 530.87,707.72"/>
    </edge>
    <edge id=":142_c1" function="crossing" crossingEdges="584 -584">
        <lane id=":142_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="524.32,691.85 530.30,694.14" outlineShape="525.04,689.99 531.02,692.27 529.78,696.08 529.59,696.01 523.61,693.72 521.88,692.60 522.85,692.56 523.69,692.10 524.42,691.25"/>
    </edge>
    <edge id=":142_c2" function="crossing" crossingEdges="-143 143">
        <lane id=":142_c2_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="515.33,700.29 521.23,692.72" outlineShape="513.69,699.14 519.71,691.41 519.65,691.49 520.83,692.25 521.90,692.60 522.85,692.56 523.69,692.10 522.81,693.95 516.91,701.52 515.83,702.90 515.93,702.57 515.72,701.40 515.00,700.23 513.75,699.06"/>
    </edge>
    <edge id=":142_c3" function="crossing" crossingEdges="578 -578">
        <lane id=":142_c3_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="518.78,710.08 515.05,704.88" outlineShape="517.15,711.25 513.42,706.05 514.78,704.89 515.61,703.73 515.91,702.64 516.67,703.72 520.40,708.92 521.29,710.83 520.53,710.26 519.59,710.14 518.46,710.47"/>
    </edge>
    <edge id=":142_w0" function="walkingarea">
        <lane id=":142_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.36" width="4.00" shape="517.15,711.25 518.32,712.87 520.29,713.68 522.26,713.32 521.87,711.85 521.29,710.83 520.53,710.26 519.59,710.14 518.46,710.47"/>
    </edge>
    <edge id=":142_w1" function="walkingarea">
        <lane id=":142_w1_0" index="0" allow="pedestrian" speed="2.78" length="12.23" width="4.00" shape="531.71,711.63 533.68,711.28 532.89,692.99 531.02,692.27 529.75,696.19 529.28,699.19 529.43,701.77 530.01,704.39 530.83,707.52"/>
    </edge>
    <edge id=":142_w2" function="walkingarea">
        <lane id=":142_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.35" width="4.00" shape="525.04,689.99 523.17,689.27 520.88,689.91 519.65,691.49 520.83,692.25 521.90,692.60 522.85,692.56 523.69,692.10 524.42,691.25"/>
    </edge>
    <edge id=":142_w3" function="walkingarea">
        <lane id=":142_w3_0" index="0" allow="pedestrian" speed="2.78" length="4.23" width="4.00" shape="513.75,699.06 512.53,700.64 512.26,704.42 513.42,706.05 514.78,704.89 515.61,703.73 515.93,702.57 515.72,701.40 515.00,700.23"/>
    </edge>
    <edge id=":146_w0" function="walkingarea">
        <lane id=":146_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.80" width="2.00" shape="387.51,686.73 386.37,685.08 395.91,698.92 394.77,697.27"/>
    </edge>
    <edge id=":1467_w0" function="walkingarea">
        <lane id=":1467_w0_0" index="0" allow="pedestrian" speed="2.78" length="11.60" width="2.00" shape="1.39,136.80 1.82,134.85 -1.13,148.13 -0.69,146.17"/>
    </edge>
    <edge id=":1469_w0" function="walkingarea">
        <lane id=":1469_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.80" width="2.00" shape="103.27,283.87 101.28,284.06 118.00,282.46 116.01,282.65"/>
    </edge>
    <edge id=":1472_w0" function="walkingarea">
        <lane id=":1472_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.40" width="2.00" shape="861.21,501.63 860.77,503.58 863.07,493.44 862.63,495.39"/>
    </edge>
    <edge id=":154_0" function="internal">
        <lane id=":154_0_0" index="0" disallow="pedestrian" speed="7.80" length="8.31" shape="375.97,612.34 373.62,611.75 371.19,612.43 368.66,614.40 368.56,614.52"/>
    </edge>
    <edge id=":154_1" function="internal">
        <lane id=":154_1_0" index="0" disallow="pedestrian" speed="13.89" length="20.03" shape="375.97,612.34 370.83,609.72 367.13,608.28 363.24,607.40 357.53,606.47"/>
        <lane id=":154_1_1" index="1" disallow="pedestrian" speed="13.89" length="20.03" shape="377.48,609.51 372.06,606.75 368.17,605.23 364.07,604.30 358.05,603.31"/>
    </edge>
    <edge id=":154_3" function="internal">
        <lane id=":154_3_0" index="0" disallow="pedestrian" speed="8.76" length="4.99" shape="377.48,609.51 373.44,606.78 373.37,606.70"/>
    </edge>
    <edge id=":154_15" function="internal">
        <lane id=":154_15_0" index="0" disallow="pedestrian" speed="7.80" length="4.01" shape="368.56,614.52 366.05,617.64"/>
    </edge>
    <edge id=":154_16" function="internal">
        <lane id=":154_16_0" index="0" disallow="pedestrian" speed="8.76" length="10.90" shape="373.37,606.70 370.99,603.76 370.14,600.44 370.88,596.82"/>
    </edge>
    <edge id=":154_4" function="internal">
        <lane id=":154_4_0" index="0" disallow="pedestrian" speed="7.42" length="7.08" shape="373.84,598.03 373.42,600.39 374.14,602.62 375.68,604.38"/>
    </edge>
    <edge id=":154_5" function="internal">
        <lane id=":154_5_0" index="0" disallow="pedestrian" speed="13.89" length="20.97" shape="373.84,598.03 371.87,603.77 370.76,608.04 369.25,612.21 366.05,617.64"/>
        <lane id=":154_5_1" index="1" disallow="pedestrian" speed="13.89" length="20.97" shape="373.84,598.03 371.44,603.52 369.39,607.21 366.96,610.76 363.41,615.83"/>
    </edge>
    <edge id=":154_7" function="internal">
        <lane id=":154_7_0" index="0" disallow="pedestrian" speed="9.79" length="3.64" shape="373.84,598.03 371.79,601.03"/>
    </edge>
    <edge id=":154_17" function="internal">
        <lane id=":154_17_0" index="0" disallow="pedestrian" speed="7.42" length="4.04" shape="375.68,604.38 375.99,604.72 378.98,606.69"/>
    </edge>
    <edge id=":154_18" function="internal">
        <lane id=":154_18_0" index="0" disallow="pedestrian" speed="9.79" length="14.37" shape="371.79,601.03 371.73,601.13 368.39,603.04 363.83,603.76 358.05,603.31"/>
    </edge>
    <edge id=":154_8" function="internal">
        <lane id=":154_8_0" index="0" disallow="pedestrian" speed="7.87" length="7.12" shape="358.57,600.15 361.79,600.30 364.42,599.59 365.35,598.88"/>
    </edge>
    <edge id=":154_9" function="internal">
        <lane id=":154_9_0" index="0" disallow="pedestrian" speed="13.89" length="21.59" shape="358.57,600.15 364.68,601.19 369.17,602.26 373.46,603.91 378.98,606.69"/>
    </edge>
    <edge id=":154_10" function="internal">
        <lane id=":154_10_0" index="0" disallow="pedestrian" speed="8.48" length="4.55" shape="358.57,600.15 362.89,601.58"/>
    </edge>
    <edge id=":154_19" function="internal">
        <lane id=":154_19_0" index="0" disallow="pedestrian" speed="7.87" length="4.23" shape="365.35,598.88 366.46,598.03 367.92,595.61"/>
    </edge>
    <edge id=":154_20" function="internal">
        <lane id=":154_20_0" index="0" disallow="pedestrian" speed="8.48" length="16.87" shape="362.89,601.58 364.12,601.99 366.78,605.22 366.54,609.83 363.41,615.83"/>
    </edge>
    <edge id=":154_11" function="internal">
        <lane id=":154_11_0" index="0" disallow="pedestrian" speed="6.19" length="6.54" shape="360.77,614.03 362.19,611.18 362.12,608.98 361.31,608.15"/>
    </edge>
    <edge id=":154_12" function="internal">
        <lane id=":154_12_0" index="0" disallow="pedestrian" speed="13.89" length="19.96" shape="360.77,614.03 363.71,609.00 365.03,605.19 366.01,601.20 367.92,595.61"/>
        <lane id=":154_12_1" index="1" disallow="pedestrian" speed="13.89" length="19.96" shape="360.77,614.03 364.19,609.16 366.52,605.80 368.50,602.25 370.88,596.82"/>
    </edge>
    <edge id=":154_14" function="internal">
        <lane id=":154_14_0" index="0" disallow="pedestrian" speed="10.21" length="6.88" shape="360.77,614.03 365.11,608.88 365.24,608.80"/>
    </edge>
    <edge id=":154_21" function="internal">
        <lane id=":154_21_0" index="0" disallow="pedestrian" speed="6.19" length="4.23" shape="361.31,608.15 360.57,607.40 357.53,606.47"/>
    </edge>
    <edge id=":154_22" function="internal">
        <lane id=":154_22_0" index="0" disallow="pedestrian" speed="10.21" length="14.88" shape="365.24,608.80 369.60,605.95 374.22,605.22 378.98,606.69"/>
    </edge>
    <edge id=":154_c0" function="crossing" crossingEdges="-155 155">
        <lane id=":154_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="377.97,604.34 373.45,612.81" outlineShape="379.74,605.28 375.22,613.75 374.07,613.39 372.86,613.49 371.58,614.06 371.26,614.30 371.69,611.87 376.21,603.40 376.46,602.93 376.65,603.15 377.99,604.23"/>
    </edge>
    <edge id=":154_c1" function="crossing" crossingEdges="593 -593">
        <lane id=":154_c1_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="365.68,596.85 374.57,600.49" outlineShape="366.44,595.00 375.33,598.63 375.05,599.80 375.18,600.94 375.71,602.06 376.20,602.63 373.81,602.34 364.93,598.70 363.59,598.16 364.77,597.41 365.71,596.36"/>
    </edge>
    <edge id=":154_c2" function="crossing" crossingEdges="595 -595">
        <lane id=":154_c2_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="359.25,608.37 360.80,598.90" outlineShape="357.28,608.04 358.83,598.57 360.64,598.74 362.24,598.60 362.92,598.38 362.78,599.22 361.22,608.69 360.50,610.67 360.36,609.73 359.77,608.98 358.75,608.42"/>
    </edge>
    <edge id=":154_c3" function="crossing" crossingEdges="591 -591">
        <lane id=":154_c3_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="368.50,616.90 360.58,611.47" outlineShape="367.37,618.55 359.45,613.12 359.36,613.07 359.45,613.12 360.19,611.80 360.50,610.67 360.36,609.73 359.77,608.98 361.71,609.82 369.63,615.25 369.91,615.44 368.84,616.58"/>
    </edge>
    <edge id=":154_w0" function="walkingarea">
        <lane id=":154_w0_0" index="0" allow="pedestrian" speed="2.78" length="5.62" width="4.00" shape="367.37,618.55 369.02,619.68 374.28,615.51 375.22,613.75 374.07,613.39 372.86,613.49 371.58,614.06 370.24,615.09 368.84,616.58"/>
    </edge>
    <edge id=":154_w1" function="walkingarea">
        <lane id=":154_w1_0" index="0" allow="pedestrian" speed="2.78" length="4.79" width="4.00" shape="379.74,605.28 380.68,603.52 377.18,599.39 375.33,598.63 375.05,599.80 375.18,600.94 375.71,602.06 376.65,603.15 377.99,604.23"/>
    </edge>
    <edge id=":154_w2" function="walkingarea">
        <lane id=":154_w2_0" index="0" allow="pedestrian" speed="2.78" length="5.00" width="4.00" shape="366.44,595.00 364.59,594.25 359.15,596.60 358.83,598.57 360.64,598.74 362.24,598.60 363.61,598.15 364.77,597.41 365.71,596.36"/>
    </edge>
    <edge id=":154_w3" function="walkingarea">
        <lane id=":154_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.36" width="4.00" shape="357.28,608.04 356.95,610.02 357.80,611.99 359.45,613.12 360.19,611.80 360.50,610.67 360.36,609.73 359.77,608.98 358.75,608.42"/>
    </edge>
    <edge id=":1564_w0" function="walkingarea">
        <lane id=":1564_w0_0" index="0" allow="pedestrian" speed="2.78" length="11.60" width="2.00" shape="786.70,604.05 784.71,604.26 798.24,602.88 796.25,603.08"/>
    </edge>
    <edge id=":1572_w0" function="walkingarea">
        <lane id=":1572_w0_0" index="0" allow="pedestrian" speed="2.78" length="11.60" width="2.00" shape="1022.62,392.46 1021.93,394.34 1026.61,381.57 1025.92,383.45"/>
    </edge>
    <edge id=":1574_w0" function="walkingarea">
        <lane id=":1574_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.40" width="2.00" shape="1028.08,274.74 1029.62,276.02 1021.60,269.40 1023.14,270.68"/>
    </edge>
    <edge id=":2_w0" function="walkingarea">
        <lane id=":2_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.80" width="2.00" shape="250.26,431.00 248.30,430.58 264.74,434.08 262.78,433.66"/>
    </edge>
    <edge id=":259_0" function="internal">
        <lane id=":259_0_0" index="0" disallow="pedestrian" speed="11.07" length="12.05" shape="127.58,414.20 121.86,411.78 117.29,410.39 116.23,410.27"/>
    </edge>
    <edge id=":259_1" function="internal">
        <lane id=":259_1_0" index="0" disallow="pedestrian" speed="13.89" length="25.40" shape="127.58,414.20 121.30,410.46 116.11,405.59 112.03,399.59 110.59,396.16"/>
        <lane id=":259_1_1" index="1" disallow="pedestrian" speed="13.89" length="22.75" shape="128.93,411.29 123.23,407.90 118.52,403.47 114.81,398.00 113.64,395.19"/>
    </edge>
    <edge id=":259_3" function="internal">
        <lane id=":259_3_0" index="0" disallow="pedestrian" speed="8.65" length="7.91" shape="128.93,411.29 123.51,407.85 122.73,406.59"/>
    </edge>
    <edge id=":259_14" function="internal">
        <lane id=":259_14_0" index="0" disallow="pedestrian" speed="11.07" length="4.71" shape="116.23,410.27 113.88,410.02 111.63,410.67"/>
    </edge>
    <edge id=":259_15" function="internal">
        <lane id=":259_15_0" index="0" disallow="pedestrian" speed="13.89" length="4.02" shape="110.59,396.16 109.04,392.45"/>
        <lane id=":259_15_1" index="1" disallow="pedestrian" speed="13.89" length="4.02" shape="113.64,395.19 112.09,391.49"/>
    </edge>
    <edge id=":259_16" function="internal">
        <lane id=":259_16_0" index="0" disallow="pedestrian" speed="8.65" length="13.50" shape="122.73,406.59 121.11,403.96 121.73,399.61 125.36,394.81"/>
    </edge>
    <edge id=":259_4" function="internal">
        <lane id=":259_4_0" index="0" disallow="pedestrian" speed="6.47" length="7.00" shape="129.84,399.39 127.57,402.19 126.89,404.62 127.24,405.42"/>
    </edge>
    <edge id=":259_5" function="internal">
        <lane id=":259_5_0" index="0" disallow="pedestrian" speed="13.89" length="21.52" shape="129.84,399.39 124.91,403.50 120.94,405.69 116.86,407.55 111.63,410.67"/>
    </edge>
    <edge id=":259_6" function="internal">
        <lane id=":259_6_0" index="0" disallow="pedestrian" speed="8.48" length="4.53" shape="127.60,397.10 123.91,399.73"/>
    </edge>
    <edge id=":259_17" function="internal">
        <lane id=":259_17_0" index="0" disallow="pedestrian" speed="6.47" length="4.39" shape="127.24,405.42 127.79,406.69 130.28,408.39"/>
    </edge>
    <edge id=":259_18" function="internal">
        <lane id=":259_18_0" index="0" disallow="pedestrian" speed="8.48" length="17.28" shape="123.91,399.73 122.70,400.59 118.48,400.82 114.94,397.79 112.09,391.49"/>
    </edge>
    <edge id=":259_7" function="internal">
        <lane id=":259_7_0" index="0" disallow="pedestrian" speed="6.18" length="6.71" shape="115.14,390.52 116.53,393.46 118.32,394.77 119.56,394.59"/>
    </edge>
    <edge id=":259_8" function="internal">
        <lane id=":259_8_0" index="0" disallow="pedestrian" speed="13.89" length="20.08" shape="115.14,390.52 117.60,396.41 120.94,401.35 125.16,405.34 126.82,406.33"/>
    </edge>
    <edge id=":259_9" function="internal">
        <lane id=":259_9_0" index="0" disallow="pedestrian" speed="11.14" length="4.02" shape="115.14,390.52 116.02,394.45"/>
    </edge>
    <edge id=":259_19" function="internal">
        <lane id=":259_19_0" index="0" disallow="pedestrian" speed="6.18" length="4.22" shape="119.56,394.59 120.52,394.45 123.13,392.52"/>
    </edge>
    <edge id=":259_20" function="internal">
        <lane id=":259_20_0" index="0" disallow="pedestrian" speed="13.89" length="4.02" shape="126.82,406.33 130.28,408.39"/>
    </edge>
    <edge id=":259_21" function="internal">
        <lane id=":259_21_0" index="0" disallow="pedestrian" speed="11.14" length="17.91" shape="116.02,394.45 116.64,397.22 116.56,402.81 114.89,407.30 111.63,410.67"/>
    </edge>
    <edge id=":259_10" function="internal">
        <lane id=":259_10_0" index="0" disallow="pedestrian" speed="8.94" length="9.81" shape="107.97,405.42 109.63,403.50 110.36,400.70 110.16,397.02 110.00,396.35"/>
    </edge>
    <edge id=":259_11" function="internal">
        <lane id=":259_11_0" index="0" disallow="pedestrian" speed="13.89" length="20.20" shape="107.97,405.42 112.79,401.98 115.94,399.45 118.91,396.67 123.13,392.52"/>
        <lane id=":259_11_1" index="1" disallow="pedestrian" speed="13.89" length="20.20" shape="109.80,408.04 114.74,404.52 117.99,401.92 121.03,399.07 125.36,394.81"/>
    </edge>
    <edge id=":259_13" function="internal">
        <lane id=":259_13_0" index="0" disallow="pedestrian" speed="12.46" length="5.28" shape="109.80,408.04 114.04,406.01 114.61,405.93"/>
    </edge>
    <edge id=":259_22" function="internal">
        <lane id=":259_22_0" index="0" disallow="pedestrian" speed="8.94" length="4.01" shape="110.00,396.35 109.04,392.45"/>
    </edge>
    <edge id=":259_23" function="internal">
        <lane id=":259_23_0" index="0" disallow="pedestrian" speed="12.46" length="16.15" shape="114.61,405.93 118.86,405.38 124.28,406.18 130.28,408.39"/>
    </edge>
    <edge id=":259_c0" function="crossing" crossingEdges="740 -740">
        <lane id=":259_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="129.13,406.10 125.09,414.81" outlineShape="130.99,406.85 126.87,415.74 123.25,414.03 127.32,405.26 128.88,403.60 128.73,404.31 128.98,405.31 129.72,406.19"/>
    </edge>
    <edge id=":259_c1" function="crossing" crossingEdges="-260 260">
        <lane id=":259_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="120.58,392.78 129.52,401.93" outlineShape="122.01,391.38 130.95,400.53 129.72,401.92 128.98,403.18 128.79,404.04 128.09,403.33 119.15,394.17 117.97,392.41 118.80,392.88 119.75,392.86 120.82,392.36"/>
    </edge>
    <edge id=":259_c2" function="crossing" crossingEdges="704 -704">
        <lane id=":259_c2_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="108.12,394.84 117.27,391.95" outlineShape="107.52,392.94 116.67,390.04 117.26,391.47 117.97,392.41 118.80,392.88 119.75,392.86 117.88,393.86 108.72,396.75 108.48,396.82 108.28,395.72"/>
    </edge>
    <edge id=":259_c3" function="crossing" crossingEdges="700 -700">
        <lane id=":259_c3_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="114.19,410.84 108.70,402.96" outlineShape="112.55,411.98 107.06,404.10 107.98,403.16 108.56,401.85 108.81,400.17 108.78,399.57 117.43,412.00 115.29,411.59 113.66,411.58"/>
    </edge>
    <edge id=":259_w0" function="walkingarea">
        <lane id=":259_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.28" width="4.00" shape="112.55,411.98 113.69,413.62 126.07,417.46 126.91,415.65 123.24,414.03 120.08,412.81 117.43,412.00 115.29,411.59 113.66,411.58"/>
    </edge>
    <edge id=":259_w1" function="walkingarea">
        <lane id=":259_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.90" width="4.00" shape="130.95,406.94 131.79,405.13 132.35,401.96 130.95,400.53 129.72,401.92 128.98,403.18 128.73,404.31 128.98,405.31 129.72,406.19"/>
    </edge>
    <edge id=":259_w2" function="walkingarea">
        <lane id=":259_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.36" width="4.00" shape="122.01,391.38 120.61,389.95 118.58,389.44 116.67,390.04 117.26,391.47 117.97,392.41 118.80,392.88 119.75,392.86 120.82,392.36"/>
    </edge>
    <edge id=":259_w3" function="walkingarea">
        <lane id=":259_w3_0" index="0" allow="pedestrian" speed="2.78" length="6.87" width="4.00" shape="107.52,392.94 105.61,393.54 105.92,402.46 107.06,404.10 107.98,403.16 108.56,401.85 108.81,400.17 108.72,398.13 108.28,395.72"/>
    </edge>
    <edge id=":270_0" function="internal">
        <lane id=":270_0_0" index="0" disallow="pedestrian" speed="6.75" length="6.27" shape="187.77,137.85 186.54,135.13 184.79,133.54 183.89,133.35"/>
    </edge>
    <edge id=":270_1" function="internal">
        <lane id=":270_1_0" index="0" disallow="pedestrian" speed="13.89" length="19.71" shape="187.77,137.85 186.06,132.38 184.63,128.72 182.82,125.21 180.00,120.21"/>
        <lane id=":270_1_1" index="1" disallow="pedestrian" speed="13.89" length="19.71" shape="190.84,136.94 189.07,131.27 187.59,127.47 185.71,123.83 182.79,118.64"/>
    </edge>
    <edge id=":270_3" function="internal">
        <lane id=":270_3_0" index="0" disallow="pedestrian" speed="7.81" length="4.49" shape="190.84,136.94 190.18,132.50"/>
    </edge>
    <edge id=":270_13" function="internal">
        <lane id=":270_13_0" index="0" disallow="pedestrian" speed="6.75" length="4.26" shape="183.89,133.35 182.52,133.07 179.73,133.74"/>
    </edge>
    <edge id=":270_14" function="internal">
        <lane id=":270_14_0" index="0" disallow="pedestrian" speed="7.81" length="11.89" shape="190.18,132.50 190.16,132.30 191.25,128.98 194.12,126.97 198.76,126.29"/>
    </edge>
    <edge id=":270_4" function="internal">
        <lane id=":270_4_0" index="0" disallow="pedestrian" speed="6.26" length="5.79" shape="198.77,129.49 195.92,129.91 194.16,131.14 193.92,131.86"/>
    </edge>
    <edge id=":270_5" function="internal">
        <lane id=":270_5_0" index="0" disallow="pedestrian" speed="13.89" length="19.73" shape="198.77,129.49 192.95,129.66 188.99,130.26 185.15,131.54 179.73,133.74"/>
    </edge>
    <edge id=":270_6" function="internal">
        <lane id=":270_6_0" index="0" disallow="pedestrian" speed="11.98" length="5.35" shape="198.77,129.49 194.07,128.83 193.53,128.57"/>
    </edge>
    <edge id=":270_15" function="internal">
        <lane id=":270_15_0" index="0" disallow="pedestrian" speed="6.26" length="4.28" shape="193.92,131.86 193.49,133.18 193.91,136.04"/>
    </edge>
    <edge id=":270_16" function="internal">
        <lane id=":270_16_0" index="0" disallow="pedestrian" speed="11.98" length="14.94" shape="193.53,128.57 189.84,126.80 186.08,123.41 182.79,118.64"/>
    </edge>
    <edge id=":270_7" function="internal">
        <lane id=":270_7_0" index="0" disallow="pedestrian" speed="10.96" length="12.82" shape="185.58,117.08 188.35,121.12 191.47,124.00 194.76,125.64"/>
    </edge>
    <edge id=":270_8" function="internal">
        <lane id=":270_8_0" index="0" disallow="pedestrian" speed="13.89" length="20.78" shape="185.58,117.08 188.55,122.37 190.52,126.23 192.10,130.25 193.91,136.04"/>
    </edge>
    <edge id=":270_9" function="internal">
        <lane id=":270_9_0" index="0" disallow="pedestrian" speed="9.16" length="4.92" shape="185.58,117.08 187.35,121.66"/>
    </edge>
    <edge id=":270_17" function="internal">
        <lane id=":270_17_0" index="0" disallow="pedestrian" speed="10.96" length="4.07" shape="194.76,125.64 194.94,125.73 198.76,126.29"/>
    </edge>
    <edge id=":270_18" function="internal">
        <lane id=":270_18_0" index="0" disallow="pedestrian" speed="9.16" length="15.86" shape="187.35,121.66 187.67,122.49 187.39,127.07 184.74,130.82 179.73,133.74"/>
    </edge>
    <edge id=":270_10" function="internal">
        <lane id=":270_10_0" index="0" disallow="pedestrian" speed="6.38" length="5.18" shape="177.33,127.80 179.62,126.47 180.83,124.76 180.85,124.32"/>
    </edge>
    <edge id=":270_11" function="internal">
        <lane id=":270_11_0" index="0" disallow="pedestrian" speed="13.89" length="21.76" shape="177.33,127.80 183.48,125.88 188.03,125.56 192.59,125.98 198.76,126.29"/>
    </edge>
    <edge id=":270_12" function="internal">
        <lane id=":270_12_0" index="0" disallow="pedestrian" speed="8.85" length="5.80" shape="178.53,130.77 184.12,129.23"/>
    </edge>
    <edge id=":270_19" function="internal">
        <lane id=":270_19_0" index="0" disallow="pedestrian" speed="6.38" length="4.29" shape="180.85,124.32 180.95,122.68 180.00,120.21"/>
    </edge>
    <edge id=":270_20" function="internal">
        <lane id=":270_20_0" index="0" disallow="pedestrian" speed="8.85" length="13.08" shape="184.12,129.23 188.55,129.60 191.81,131.86 193.91,136.04"/>
    </edge>
    <edge id=":270_c0" function="crossing" crossingEdges="-271 271">
        <lane id=":270_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="194.87,133.67 185.67,136.39" outlineShape="195.44,135.58 186.14,138.33 185.67,136.86 184.94,135.79 184.04,135.09 183.52,134.93 185.10,134.47 194.31,131.75 196.37,131.59 195.61,132.22 195.22,133.10 195.16,134.22"/>
    </edge>
    <edge id=":270_c1" function="crossing" crossingEdges="843 -843">
        <lane id=":270_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="196.75,124.70 196.78,131.10" outlineShape="198.75,124.69 198.78,131.09 197.39,131.22 196.34,131.60 195.61,132.22 195.22,133.10 194.78,131.11 194.75,124.71 194.75,123.91 196.47,124.46"/>
    </edge>
    <edge id=":270_c2" function="crossing" crossingEdges="849 -849">
        <lane id=":270_c2_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="179.58,122.74 187.96,118.04" outlineShape="178.61,120.99 186.98,116.29 188.62,118.87 189.24,119.61 188.93,119.78 180.56,124.48 178.55,125.15 178.70,125.02 179.18,124.19 179.33,123.24 179.13,122.18"/>
    </edge>
    <edge id=":270_c3" function="crossing" crossingEdges="883 -883">
        <lane id=":270_c3_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="182.18,134.47 178.59,125.57" outlineShape="180.33,135.22 176.74,126.32 177.89,125.73 178.70,125.02 179.18,124.19 179.33,123.24 179.29,123.04 180.44,124.82 184.04,133.72 184.74,135.64 184.04,135.09 182.97,134.76 181.73,134.81"/>
    </edge>
    <edge id=":270_w0" function="walkingarea">
        <lane id=":270_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.96" width="4.00" shape="180.33,135.22 181.08,137.08 184.32,138.87 186.23,138.30 185.67,136.86 184.94,135.79 184.04,135.09 182.97,134.76 181.73,134.81"/>
    </edge>
    <edge id=":270_w1" function="walkingarea">
        <lane id=":270_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.35" width="4.00" shape="195.44,135.58 197.36,135.02 198.79,133.09 198.78,131.09 197.39,131.22 196.34,131.60 195.61,132.22 195.22,133.10 195.16,134.22"/>
    </edge>
    <edge id=":270_w2" function="walkingarea">
        <lane id=":270_w2_0" index="0" allow="pedestrian" speed="2.78" length="8.95" width="4.00" shape="198.75,124.69 198.74,122.69 188.72,115.31 186.98,116.29 188.62,118.87 190.39,120.97 192.29,122.61 194.31,123.77 196.47,124.46"/>
    </edge>
    <edge id=":270_w3" function="walkingarea">
        <lane id=":270_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.33" width="4.00" shape="178.61,120.99 176.86,121.97 175.99,124.47 176.74,126.32 177.89,125.73 178.70,125.02 179.18,124.19 179.33,123.24 179.13,122.18"/>
    </edge>
    <edge id=":274_0" function="internal">
        <lane id=":274_0_0" index="0" disallow="pedestrian" speed="6.20" length="10.86" shape="776.67,489.65 775.92,486.52 774.44,484.85 772.23,484.66 769.30,485.94"/>
    </edge>
    <edge id=":274_1" function="internal">
        <lane id=":274_1_0" index="0" disallow="pedestrian" speed="13.89" length="17.46" shape="776.67,489.65 776.09,484.54 775.16,481.02 773.25,477.99 769.70,474.35"/>
    </edge>
    <edge id=":274_2" function="internal">
        <lane id=":274_2_0" index="0" disallow="pedestrian" speed="8.48" length="20.06" shape="776.67,489.65 777.02,484.39 779.34,481.11 783.62,479.80 789.88,480.46"/>
    </edge>
    <edge id=":274_3" function="internal">
        <lane id=":274_3_0" index="0" disallow="pedestrian" speed="6.24" length="5.98" shape="789.17,483.58 786.22,483.34 784.22,484.16 783.80,484.90"/>
    </edge>
    <edge id=":274_4" function="internal">
        <lane id=":274_4_0" index="0" disallow="pedestrian" speed="13.89" length="16.88" shape="789.17,483.58 783.15,482.28 778.78,481.97 774.63,483.06 772.82,484.03"/>
    </edge>
    <edge id=":274_5" function="internal">
        <lane id=":274_5_0" index="0" disallow="pedestrian" speed="13.89" length="21.96" shape="789.17,483.58 783.04,482.17 778.51,480.70 774.44,478.37 769.70,474.35"/>
    </edge>
    <edge id=":274_12" function="internal">
        <lane id=":274_12_0" index="0" disallow="pedestrian" speed="6.24" length="4.27" shape="783.80,484.90 783.16,486.05 783.04,489.00"/>
    </edge>
    <edge id=":274_13" function="internal">
        <lane id=":274_13_0" index="0" disallow="pedestrian" speed="13.89" length="4.01" shape="772.82,484.03 769.30,485.94"/>
    </edge>
    <edge id=":274_6" function="internal">
        <lane id=":274_6_0" index="0" disallow="pedestrian" speed="13.89" length="20.30" shape="771.89,472.01 776.39,475.89 779.97,477.96 784.00,479.17 789.88,480.46"/>
    </edge>
    <edge id=":274_7" function="internal">
        <lane id=":274_7_0" index="0" disallow="pedestrian" speed="13.89" length="6.18" shape="771.89,472.01 775.93,476.14 776.14,476.48"/>
    </edge>
    <edge id=":274_8" function="internal">
        <lane id=":274_8_0" index="0" disallow="pedestrian" speed="8.06" length="3.39" shape="771.89,472.01 773.95,474.70"/>
    </edge>
    <edge id=":274_14" function="internal">
        <lane id=":274_14_0" index="0" disallow="pedestrian" speed="13.89" length="13.60" shape="776.14,476.48 778.11,479.56 779.18,483.54 779.86,489.33"/>
    </edge>
    <edge id=":274_15" function="internal">
        <lane id=":274_15_0" index="0" disallow="pedestrian" speed="8.06" length="13.96" shape="773.95,474.70 774.71,475.69 775.22,479.23 773.42,482.65 769.30,485.94"/>
    </edge>
    <edge id=":274_9" function="internal">
        <lane id=":274_9_0" index="0" disallow="pedestrian" speed="6.57" length="11.11" shape="767.63,483.21 770.37,481.06 771.63,478.86 771.40,476.63 769.70,474.35"/>
    </edge>
    <edge id=":274_10" function="internal">
        <lane id=":274_10_0" index="0" disallow="pedestrian" speed="13.89" length="23.23" shape="767.63,483.21 773.33,480.26 778.30,479.05 783.49,479.22 789.88,480.46"/>
    </edge>
    <edge id=":274_11" function="internal">
        <lane id=":274_11_0" index="0" disallow="pedestrian" speed="7.79" length="17.99" shape="767.63,483.21 772.49,481.08 776.15,481.40 778.60,484.14 779.86,489.33"/>
    </edge>
    <edge id=":274_c0" function="crossing" crossingEdges="1565 -1565">
        <lane id=":274_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="784.43,486.85 774.88,487.82" outlineShape="784.63,488.84 775.08,489.81 774.80,488.29 774.30,487.22 773.58,486.58 772.65,486.38 774.68,485.83 784.23,484.86 786.27,485.08 785.43,485.54 784.88,486.31 784.61,487.42"/>
    </edge>
    <edge id=":274_c1" function="crossing" crossingEdges="1473 -1473">
        <lane id=":274_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="788.28,478.46 786.86,484.70" outlineShape="790.23,478.90 788.79,485.24 787.40,484.95 786.27,485.08 785.43,485.54 784.88,486.31 784.91,484.25 786.33,478.01"/>
    </edge>
    <edge id=":274_c2" function="crossing" crossingEdges="-275 275">
        <lane id=":274_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="770.06,476.88 774.44,472.22" outlineShape="768.60,475.51 772.98,470.85 775.97,473.51 775.90,473.59 771.52,478.25 769.48,479.37 769.83,478.68 769.90,477.62 769.49,476.57"/>
    </edge>
    <edge id=":274_c3" function="crossing" crossingEdges="1471 -1471">
        <lane id=":274_c3_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="771.84,486.26 768.50,480.80" outlineShape="770.19,487.39 766.74,481.76 766.69,481.67 766.80,481.84 768.28,480.79 769.30,479.73 769.70,478.93 770.21,479.75 773.55,485.22 774.30,487.22 773.58,486.58 772.65,486.38 771.50,486.62"/>
    </edge>
    <edge id=":274_w0" function="walkingarea">
        <lane id=":274_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.38" width="4.00" shape="770.13,487.30 771.18,489.01 773.09,490.01 775.08,489.81 774.80,488.29 774.30,487.22 773.58,486.58 772.65,486.38 771.50,486.62"/>
    </edge>
    <edge id=":274_w1" function="walkingarea">
        <lane id=":274_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.36" width="4.00" shape="784.63,488.84 786.62,488.64 788.37,487.09 788.81,485.14 787.40,484.95 786.27,485.08 785.43,485.54 784.88,486.31 784.61,487.42"/>
    </edge>
    <edge id=":274_w2" function="walkingarea">
        <lane id=":274_w2_0" index="0" allow="pedestrian" speed="2.78" length="12.00" width="4.00" shape="790.23,478.90 790.68,476.95 774.35,469.39 772.98,470.85 776.03,473.56 778.48,475.36 780.73,476.53 783.18,477.32 786.22,478.02"/>
    </edge>
    <edge id=":274_w3" function="walkingarea">
        <lane id=":274_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.98" width="4.00" shape="768.60,475.51 767.23,476.97 765.75,480.13 766.80,481.84 768.28,480.79 769.30,479.73 769.83,478.68 769.90,477.62 769.49,476.57"/>
    </edge>
    <edge id=":320_0" function="internal">
        <lane id=":320_0_0" index="0" disallow="pedestrian" speed="13.89" length="19.01" shape="822.85,379.25 817.18,379.41 813.19,379.28 809.39,379.82 804.31,381.97"/>
    </edge>
    <edge id=":320_1" function="internal">
        <lane id=":320_1_0" index="0" disallow="pedestrian" speed="8.53" length="3.52" shape="822.56,376.06 819.05,375.75"/>
    </edge>
    <edge id=":320_6" function="internal">
        <lane id=":320_6_0" index="0" disallow="pedestrian" speed="8.53" length="15.04" shape="819.05,375.75 817.94,375.65 814.83,373.44 813.21,369.44 813.09,363.65"/>
    </edge>
    <edge id=":320_2" function="internal">
        <lane id=":320_2_0" index="0" disallow="pedestrian" speed="6.33" length="9.68" shape="816.28,363.95 816.41,366.67 817.41,368.54 819.27,369.54 821.99,369.69"/>
    </edge>
    <edge id=":320_3" function="internal">
        <lane id=":320_3_0" index="0" disallow="pedestrian" speed="13.22" length="22.58" shape="816.28,363.95 815.09,369.70 812.70,374.62 809.11,378.70 804.31,381.97"/>
    </edge>
    <edge id=":320_4" function="internal">
        <lane id=":320_4_0" index="0" disallow="pedestrian" speed="12.28" length="15.38" shape="802.82,379.14 806.94,376.33 810.02,372.82 812.08,368.59 812.28,367.59"/>
    </edge>
    <edge id=":320_5" function="internal">
        <lane id=":320_5_0" index="0" disallow="pedestrian" speed="13.89" length="20.68" shape="802.82,379.14 808.16,376.32 812.05,374.60 816.19,373.58 822.27,372.88"/>
    </edge>
    <edge id=":320_7" function="internal">
        <lane id=":320_7_0" index="0" disallow="pedestrian" speed="12.28" length="4.02" shape="812.28,367.59 813.09,363.65"/>
    </edge>
    <edge id=":320_c0" function="crossing" crossingEdges="887 -887">
        <lane id=":320_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="819.85,368.27 821.00,381.02" outlineShape="821.85,368.09 822.99,380.84 819.09,381.02 819.01,381.20 817.86,368.45 818.10,366.36 818.13,366.49 818.66,367.29 819.45,367.83 820.52,368.09"/>
    </edge>
    <edge id=":320_c1" function="crossing" crossingEdges="885 -885">
        <lane id=":320_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="811.31,365.49 817.68,366.09" outlineShape="811.50,363.50 817.87,364.10 817.87,365.43 818.13,366.49 818.66,367.29 819.45,367.83 819.59,367.86 817.49,368.08 811.12,367.48 810.70,367.44 810.98,366.60"/>
    </edge>
    <edge id=":320_c2" function="crossing" crossingEdges="-321 321">
        <lane id=":320_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="806.83,382.45 803.84,376.79" outlineShape="805.06,383.38 802.07,377.72 804.70,376.08 805.40,375.46 808.71,381.74 808.54,381.78"/>
    </edge>
    <edge id=":320_w0" function="walkingarea">
        <lane id=":320_w0_0" index="0" allow="pedestrian" speed="2.78" length="11.42" width="4.00" shape="805.06,383.38 805.99,385.15 823.17,382.84 822.99,380.84 819.09,381.02 816.11,380.92 813.65,380.83 811.26,381.03 808.54,381.78"/>
    </edge>
    <edge id=":320_w1" function="walkingarea">
        <lane id=":320_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.34" width="4.00" shape="821.85,368.09 821.67,366.10 819.86,364.29 817.87,364.10 817.87,365.43 818.13,366.49 818.66,367.29 819.45,367.83 820.52,368.09"/>
    </edge>
    <edge id=":320_w2" function="walkingarea">
        <lane id=":320_w2_0" index="0" allow="pedestrian" speed="2.78" length="10.67" width="4.00" shape="811.50,363.50 809.51,363.31 801.14,375.95 802.07,377.72 804.70,376.08 806.90,374.15 808.68,371.92 810.04,369.41 810.98,366.60"/>
    </edge>
    <edge id=":34_0" function="internal">
        <lane id=":34_0_0" index="0" disallow="pedestrian" speed="6.79" length="6.62" shape="338.24,254.61 335.87,253.51 333.63,253.68 332.18,254.68"/>
    </edge>
    <edge id=":34_1" function="internal">
        <lane id=":34_1_0" index="0" disallow="pedestrian" speed="13.89" length="24.18" shape="338.24,254.61 332.67,251.12 327.64,248.99 322.27,247.71 315.71,246.79"/>
    </edge>
    <edge id=":34_2" function="internal">
        <lane id=":34_2_0" index="0" disallow="pedestrian" speed="13.89" length="6.81" shape="338.24,254.61 333.17,250.57 332.97,250.32"/>
    </edge>
    <edge id=":34_14" function="internal">
        <lane id=":34_14_0" index="0" disallow="pedestrian" speed="6.79" length="4.10" shape="332.18,254.68 331.54,255.12 329.59,257.82"/>
    </edge>
    <edge id=":34_15" function="internal">
        <lane id=":34_15_0" index="0" disallow="pedestrian" speed="13.89" length="18.91" shape="332.97,250.32 329.74,246.39 327.25,241.03 324.98,233.44"/>
    </edge>
    <edge id=":34_3" function="internal">
        <lane id=":34_3_0" index="0" disallow="pedestrian" speed="13.89" length="22.49" shape="331.17,231.81 332.78,237.92 334.39,242.10 337.08,245.53 341.94,249.39"/>
        <lane id=":34_3_1" index="1" disallow="pedestrian" speed="13.89" length="22.49" shape="328.08,232.62 329.87,239.38 331.68,243.98 334.70,247.74 340.09,252.00"/>
    </edge>
    <edge id=":34_5" function="internal">
        <lane id=":34_5_0" index="0" disallow="pedestrian" speed="13.89" length="20.70" shape="328.08,232.62 329.97,239.69 330.75,244.86 329.88,249.82 328.53,252.63"/>
    </edge>
    <edge id=":34_6" function="internal">
        <lane id=":34_6_0" index="0" disallow="pedestrian" speed="9.09" length="5.17" shape="328.08,232.62 328.69,237.76"/>
    </edge>
    <edge id=":34_16" function="internal">
        <lane id=":34_16_0" index="0" disallow="pedestrian" speed="13.89" length="4.01" shape="328.53,252.63 326.81,256.25"/>
    </edge>
    <edge id=":34_17" function="internal">
        <lane id=":34_17_0" index="0" disallow="pedestrian" speed="9.09" length="18.87" shape="328.69,237.76 328.91,239.59 327.12,244.27 322.72,246.67 315.71,246.79"/>
    </edge>
    <edge id=":34_7" function="internal">
        <lane id=":34_7_0" index="0" disallow="pedestrian" speed="6.21" length="6.24" shape="316.49,240.43 319.55,240.38 321.47,239.34 321.83,238.41"/>
    </edge>
    <edge id=":34_8" function="internal">
        <lane id=":34_8_0" index="0" disallow="pedestrian" speed="13.89" length="26.68" shape="316.49,240.43 324.57,241.43 330.11,242.61 335.20,244.93 341.94,249.39"/>
        <lane id=":34_8_1" index="1" disallow="pedestrian" speed="13.89" length="26.68" shape="316.10,243.61 323.71,244.54 328.94,245.63 333.74,247.81 340.09,252.00"/>
    </edge>
    <edge id=":34_10" function="internal">
        <lane id=":34_10_0" index="0" disallow="pedestrian" speed="8.48" length="7.37" shape="316.10,243.61 323.02,245.17 323.25,245.32"/>
    </edge>
    <edge id=":34_18" function="internal">
        <lane id=":34_18_0" index="0" disallow="pedestrian" speed="6.21" length="4.25" shape="321.83,238.41 322.25,237.29 321.89,234.25"/>
    </edge>
    <edge id=":34_19" function="internal">
        <lane id=":34_19_0" index="0" disallow="pedestrian" speed="8.48" length="13.50" shape="323.25,245.32 327.11,247.80 328.37,251.49 326.81,256.25"/>
    </edge>
    <edge id=":34_11" function="internal">
        <lane id=":34_11_0" index="0" disallow="pedestrian" speed="7.08" length="10.12" shape="324.02,254.68 324.85,251.78 323.75,249.49 320.70,247.83 319.64,247.61"/>
    </edge>
    <edge id=":34_12" function="internal">
        <lane id=":34_12_0" index="0" disallow="pedestrian" speed="13.89" length="18.15" shape="324.02,254.68 326.62,249.13 327.36,244.65 326.67,239.87 326.00,237.31"/>
    </edge>
    <edge id=":34_13" function="internal">
        <lane id=":34_13_0" index="0" disallow="pedestrian" speed="8.86" length="3.20" shape="324.02,254.68 326.01,252.18"/>
    </edge>
    <edge id=":34_20" function="internal">
        <lane id=":34_20_0" index="0" disallow="pedestrian" speed="7.08" length="4.01" shape="319.64,247.61 315.71,246.79"/>
    </edge>
    <edge id=":34_21" function="internal">
        <lane id=":34_21_0" index="0" disallow="pedestrian" speed="13.89" length="4.00" shape="326.00,237.31 324.98,233.44"/>
    </edge>
    <edge id=":34_22" function="internal">
        <lane id=":34_22_0" index="0" disallow="pedestrian" speed="8.86" length="15.84" shape="326.01,252.18 327.14,250.74 330.86,248.98 335.18,249.40 340.09,252.00"/>
    </edge>
    <edge id=":34_c0" function="crossing" crossingEdges="46 -46">
        <lane id=":34_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="341.23,246.93 335.68,254.76" outlineShape="342.86,248.08 337.32,255.92 337.26,256.00 337.32,255.92 336.18,255.32 335.08,255.13 334.01,255.37 333.27,255.84 334.05,253.61 339.60,245.77 339.67,245.66"/>
    </edge>
    <edge id=":34_c1" function="crossing" crossingEdges="50 -50">
        <lane id=":34_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="320.85,236.60 333.23,233.34" outlineShape="320.34,234.66 332.72,231.40 333.72,235.28 321.36,238.53 319.28,238.65 320.06,238.10 320.50,237.26 320.59,236.11"/>
    </edge>
    <edge id=":34_c2" function="crossing" crossingEdges="42 -42">
        <lane id=":34_c2_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="317.50,248.62 318.67,239.09" outlineShape="315.51,248.37 316.69,238.85 318.16,238.90 319.28,238.65 320.06,238.10 320.50,237.26 320.66,239.33 319.48,248.86 319.44,249.18 318.37,248.85"/>
    </edge>
    <edge id=":34_c3" function="crossing" crossingEdges="-35 35">
        <lane id=":34_c3_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="331.97,256.86 323.60,252.15" outlineShape="330.99,258.61 322.62,253.90 322.54,253.85 322.62,253.90 323.10,252.54 322.92,251.35 322.07,250.34 324.59,250.41 332.95,255.12 333.72,255.55 332.97,256.03 331.96,257.11"/>
    </edge>
    <edge id=":34_w0" function="walkingarea">
        <lane id=":34_w0_0" index="0" allow="pedestrian" speed="2.78" length="4.12" width="4.00" shape="330.99,258.61 332.73,259.59 336.16,257.55 337.32,255.92 336.18,255.32 335.08,255.13 334.01,255.37 332.97,256.03 331.96,257.11"/>
    </edge>
    <edge id=":34_w1" function="walkingarea">
        <lane id=":34_w1_0" index="0" allow="pedestrian" speed="2.78" length="12.31" width="4.00" shape="342.86,248.08 344.02,246.45 334.65,230.89 332.72,231.40 333.78,235.52 334.68,238.67 335.74,241.17 337.24,243.35 339.52,245.54"/>
    </edge>
    <edge id=":34_w2" function="walkingarea">
        <lane id=":34_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.36" width="4.00" shape="320.34,234.66 318.41,235.17 316.93,236.86 316.69,238.85 318.16,238.90 319.28,238.65 320.06,238.10 320.50,237.26 320.59,236.11"/>
    </edge>
    <edge id=":34_w3" function="walkingarea">
        <lane id=":34_w3_0" index="0" allow="pedestrian" speed="2.78" length="5.69" width="4.00" shape="315.51,248.37 315.27,250.36 320.88,252.91 322.62,253.90 323.10,252.54 322.92,251.35 322.07,250.34 320.55,249.51 318.37,248.85"/>
    </edge>
    <edge id=":4_0" function="internal">
        <lane id=":4_0_0" index="0" disallow="pedestrian" speed="7.35" length="7.08" shape="208.18,327.52 206.37,327.23 204.68,327.42 203.11,328.07 201.66,329.19"/>
    </edge>
    <edge id=":4_1" function="internal">
        <lane id=":4_1_0" index="0" disallow="pedestrian" speed="9.01" length="17.61" shape="208.18,327.52 204.12,325.64 201.58,322.69 200.57,318.68 201.08,313.61"/>
    </edge>
    <edge id=":4_2" function="internal">
        <lane id=":4_2_0" index="0" disallow="pedestrian" speed="6.98" length="6.07" shape="204.20,314.32 204.12,316.68 205.05,318.64 206.24,319.61"/>
    </edge>
    <edge id=":4_3" function="internal">
        <lane id=":4_3_0" index="0" disallow="pedestrian" speed="13.89" length="13.83" shape="204.20,314.32 203.50,318.40 203.05,321.31 201.99,323.88 199.42,326.91"/>
    </edge>
    <edge id=":4_6" function="internal">
        <lane id=":4_6_0" index="0" disallow="pedestrian" speed="6.98" length="4.09" shape="206.24,319.61 206.97,320.20 209.91,321.36"/>
    </edge>
    <edge id=":4_4" function="internal">
        <lane id=":4_4_0" index="0" disallow="pedestrian" speed="13.89" length="10.94" shape="194.95,322.33 197.35,320.12 199.00,318.52 200.16,316.64 201.08,313.61"/>
    </edge>
    <edge id=":4_5" function="internal">
        <lane id=":4_5_0" index="0" disallow="pedestrian" speed="9.51" length="2.06" shape="197.18,324.62 198.97,323.59"/>
    </edge>
    <edge id=":4_7" function="internal">
        <lane id=":4_7_0" index="0" disallow="pedestrian" speed="9.51" length="10.22" shape="198.97,323.59 201.54,323.21 204.90,323.50 209.05,324.44"/>
    </edge>
    <edge id=":4_c0" function="crossing" crossingEdges="-5 5">
        <lane id=":4_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="208.41,319.28 205.83,328.52" outlineShape="210.34,319.82 207.75,329.06 206.82,328.88 205.93,328.85 205.08,328.98 204.27,329.27 203.50,329.73 203.39,329.82 206.71,317.96 207.43,318.58 208.71,319.25"/>
    </edge>
    <edge id=":4_c1" function="crossing" crossingEdges="52 -52">
        <lane id=":4_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="199.08,315.20 205.32,316.63" outlineShape="199.52,313.25 205.76,314.68 205.66,315.83 205.90,316.86 206.49,317.78 207.30,318.46 204.87,318.58 198.63,317.15 198.08,317.03 198.34,316.67 198.97,315.26"/>
    </edge>
    <edge id=":4_c2" function="crossing" crossingEdges="260 -260">
        <lane id=":4_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="204.20,328.94 195.26,319.79" outlineShape="202.77,330.34 193.83,321.18 193.76,321.11 193.83,321.18 195.39,319.74 196.61,318.67 196.79,318.49 206.97,328.91 206.82,328.88 205.93,328.85 205.08,328.98 204.27,329.27 203.50,329.73"/>
    </edge>
    <edge id=":4_w0" function="walkingarea">
        <lane id=":4_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.87" width="4.00" shape="202.77,330.34 204.17,331.77 207.22,330.99 207.75,329.06 206.82,328.88 205.93,328.85 205.08,328.98 204.27,329.27 203.50,329.73"/>
    </edge>
    <edge id=":4_w1" function="walkingarea">
        <lane id=":4_w1_0" index="0" allow="pedestrian" speed="2.78" length="4.08" width="4.00" shape="210.34,319.82 210.88,317.89 207.71,315.13 205.76,314.68 205.66,315.83 205.90,316.86 206.49,317.78 207.43,318.58 208.71,319.25"/>
    </edge>
    <edge id=":4_w2" function="walkingarea">
        <lane id=":4_w2_0" index="0" allow="pedestrian" speed="2.78" length="5.85" width="4.00" shape="199.52,313.25 197.58,312.81 192.43,319.75 193.83,321.18 195.39,319.74 196.61,318.67 197.58,317.72 198.34,316.67 198.97,315.26"/>
    </edge>
    <edge id=":41_0" function="internal">
        <lane id=":41_0_0" index="0" disallow="pedestrian" speed="7.33" length="10.82" shape="227.11,235.86 224.89,236.09 223.04,237.38 221.58,239.72 220.49,243.12"/>
    </edge>
    <edge id=":41_1" function="internal">
        <lane id=":41_1_0" index="0" disallow="pedestrian" speed="9.83" length="15.07" shape="227.11,235.86 223.75,234.89 220.96,232.89 218.74,229.86 217.10,225.79"/>
    </edge>
    <edge id=":41_2" function="internal">
        <lane id=":41_2_0" index="0" disallow="pedestrian" speed="7.91" length="5.46" shape="220.17,224.89 221.08,226.60 222.67,227.95 223.99,228.51"/>
    </edge>
    <edge id=":41_3" function="internal">
        <lane id=":41_3_0" index="0" disallow="pedestrian" speed="13.89" length="18.60" shape="220.17,224.89 221.60,230.17 222.06,233.95 221.66,237.75 220.49,243.12"/>
    </edge>
    <edge id=":41_7" function="internal">
        <lane id=":41_7_0" index="0" disallow="pedestrian" speed="7.91" length="4.05" shape="223.99,228.51 224.94,228.91 227.90,229.51"/>
    </edge>
    <edge id=":41_4" function="internal">
        <lane id=":41_4_0" index="0" disallow="pedestrian" speed="13.89" length="16.69" shape="217.37,242.40 217.93,237.73 217.23,234.50 215.77,231.30 214.03,226.70"/>
        <lane id=":41_4_1" index="1" disallow="pedestrian" speed="13.89" length="16.69" shape="217.37,242.40 218.44,237.51 218.82,234.05 218.40,230.61 217.10,225.79"/>
    </edge>
    <edge id=":41_6" function="internal">
        <lane id=":41_6_0" index="0" disallow="pedestrian" speed="8.68" length="5.22" shape="217.37,242.40 218.92,237.80 219.13,237.50"/>
    </edge>
    <edge id=":41_8" function="internal">
        <lane id=":41_8_0" index="0" disallow="pedestrian" speed="8.68" length="10.35" shape="219.13,237.50 221.12,234.64 223.99,232.94 227.50,232.68"/>
    </edge>
    <edge id=":41_c0" function="crossing" crossingEdges="-42 42">
        <lane id=":41_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="226.11,227.67 224.93,237.20" outlineShape="228.09,227.92 226.92,237.45 225.84,237.50 224.87,237.93 224.00,238.75 223.54,239.48 222.95,236.96 224.12,227.43 224.19,226.91 224.91,227.23 226.37,227.63"/>
    </edge>
    <edge id=":41_c1" function="crossing" crossingEdges="271 -271">
        <lane id=":41_c1_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="213.07,229.07 222.27,226.35" outlineShape="212.40,227.18 221.80,224.40 221.71,224.43 222.11,225.31 222.78,226.07 223.72,226.71 224.91,227.23 225.66,227.44 213.91,230.91 213.61,230.28"/>
    </edge>
    <edge id=":41_c2" function="crossing" crossingEdges="-52 52">
        <lane id=":41_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="222.50,241.53 216.26,240.10" outlineShape="222.05,243.48 215.81,242.05 216.31,238.87 216.27,238.05 223.41,239.68 223.25,239.94 222.60,241.52"/>
    </edge>
    <edge id=":41_w0" function="walkingarea">
        <lane id=":41_w0_0" index="0" allow="pedestrian" speed="2.78" length="4.66" width="4.00" shape="222.05,243.48 224.00,243.92 226.67,239.43 226.92,237.45 225.84,237.50 224.87,237.93 224.00,238.75 223.25,239.94 222.60,241.52"/>
    </edge>
    <edge id=":41_w1" function="walkingarea">
        <lane id=":41_w1_0" index="0" allow="pedestrian" speed="2.78" length="4.27" width="4.00" shape="228.09,227.92 228.34,225.93 223.62,223.87 221.71,224.43 222.11,225.31 222.78,226.07 223.72,226.71 224.91,227.23 226.37,227.63"/>
    </edge>
    <edge id=":41_w2" function="walkingarea">
        <lane id=":41_w2_0" index="0" allow="pedestrian" speed="2.78" length="9.52" width="4.00" shape="212.50,227.15 210.58,227.72 213.86,241.60 215.81,242.05 216.31,238.87 216.19,236.51 215.61,234.56 214.70,232.61 213.61,230.28"/>
    </edge>
    <edge id=":426_w0" function="walkingarea">
        <lane id=":426_w0_0" index="0" allow="pedestrian" speed="2.78" length="11.60" width="2.00" shape="728.68,164.72 730.08,166.15 720.59,156.40 721.99,157.84"/>
    </edge>
    <edge id=":45_0" function="internal">
        <lane id=":45_0_0" index="0" disallow="pedestrian" speed="6.25" length="6.23" shape="429.89,328.05 427.91,325.69 425.87,324.81 424.98,325.07"/>
    </edge>
    <edge id=":45_1" function="internal">
        <lane id=":45_1_0" index="0" disallow="pedestrian" speed="13.89" length="20.34" shape="429.89,328.05 427.03,322.71 425.31,318.77 423.06,315.34 418.60,311.51"/>
    </edge>
    <edge id=":45_2" function="internal">
        <lane id=":45_2_0" index="0" disallow="pedestrian" speed="9.22" length="4.64" shape="432.60,326.34 430.71,322.10"/>
    </edge>
    <edge id=":45_13" function="internal">
        <lane id=":45_13_0" index="0" disallow="pedestrian" speed="6.25" length="4.28" shape="424.98,325.07 423.77,325.43 421.62,327.53"/>
    </edge>
    <edge id=":45_14" function="internal">
        <lane id=":45_14_0" index="0" disallow="pedestrian" speed="9.22" length="15.25" shape="430.71,322.10 430.36,321.33 430.32,316.87 432.48,312.97 436.83,309.62"/>
    </edge>
    <edge id=":45_3" function="internal">
        <lane id=":45_3_0" index="0" disallow="pedestrian" speed="6.45" length="4.91" shape="439.97,315.20 437.96,316.75 436.96,318.55 436.96,318.86"/>
    </edge>
    <edge id=":45_4" function="internal">
        <lane id=":45_4_0" index="0" disallow="pedestrian" speed="13.89" length="22.39" shape="439.97,315.20 433.89,318.30 429.46,320.42 425.69,323.02 421.62,327.53"/>
    </edge>
    <edge id=":45_5" function="internal">
        <lane id=":45_5_0" index="0" disallow="pedestrian" speed="11.73" length="6.37" shape="438.40,312.41 433.29,314.53 432.46,314.63"/>
    </edge>
    <edge id=":45_15" function="internal">
        <lane id=":45_15_0" index="0" disallow="pedestrian" speed="6.45" length="4.29" shape="436.96,318.86 436.98,320.61 438.02,322.93"/>
    </edge>
    <edge id=":45_16" function="internal">
        <lane id=":45_16_0" index="0" disallow="pedestrian" speed="11.73" length="14.64" shape="432.46,314.63 428.29,315.09 423.40,314.08 418.60,311.51"/>
    </edge>
    <edge id=":45_6" function="internal">
        <lane id=":45_6_0" index="0" disallow="pedestrian" speed="10.19" length="11.42" shape="422.30,306.29 426.61,308.90 430.46,310.33 432.73,310.49"/>
    </edge>
    <edge id=":45_7" function="internal">
        <lane id=":45_7_0" index="0" disallow="pedestrian" speed="13.89" length="22.53" shape="422.30,306.29 427.84,310.32 431.37,313.46 434.30,317.18 438.02,322.93"/>
        <lane id=":45_7_1" index="1" disallow="pedestrian" speed="13.89" length="22.53" shape="420.45,308.90 425.69,312.71 429.03,315.68 431.79,319.20 435.31,324.64"/>
    </edge>
    <edge id=":45_9" function="internal">
        <lane id=":45_9_0" index="0" disallow="pedestrian" speed="9.59" length="5.78" shape="420.45,308.90 424.28,312.72 424.40,313.08"/>
    </edge>
    <edge id=":45_17" function="internal">
        <lane id=":45_17_0" index="0" disallow="pedestrian" speed="10.19" length="4.25" shape="432.73,310.49 433.87,310.57 436.83,309.62"/>
    </edge>
    <edge id=":45_18" function="internal">
        <lane id=":45_18_0" index="0" disallow="pedestrian" speed="9.59" length="15.64" shape="424.40,313.08 425.75,317.10 424.86,322.04 421.62,327.53"/>
    </edge>
    <edge id=":45_10" function="internal">
        <lane id=":45_10_0" index="0" disallow="pedestrian" speed="7.78" length="8.76" shape="416.54,323.64 419.20,319.58 420.43,316.20 420.40,315.89"/>
    </edge>
    <edge id=":45_11" function="internal">
        <lane id=":45_11_0" index="0" disallow="pedestrian" speed="13.89" length="25.00" shape="416.54,323.64 421.64,318.01 426.23,314.80 431.04,312.51 436.83,309.62"/>
    </edge>
    <edge id=":45_12" function="internal">
        <lane id=":45_12_0" index="0" disallow="pedestrian" speed="8.50" length="7.82" shape="419.08,325.59 423.55,321.01 424.86,320.48"/>
    </edge>
    <edge id=":45_19" function="internal">
        <lane id=":45_19_0" index="0" disallow="pedestrian" speed="7.78" length="4.96" shape="420.40,315.89 420.23,313.51 418.60,311.51"/>
    </edge>
    <edge id=":45_20" function="internal">
        <lane id=":45_20_0" index="0" disallow="pedestrian" speed="8.50" length="12.70" shape="424.86,320.48 427.75,319.32 431.67,320.53 435.31,324.64"/>
    </edge>
    <edge id=":45_c0" function="crossing" crossingEdges="64 -64">
        <lane id=":45_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="438.30,320.39 427.47,327.21" outlineShape="439.37,322.08 428.54,328.90 427.64,327.71 426.72,326.96 425.78,326.67 424.83,326.83 426.41,325.52 437.24,318.69 439.21,317.88 439.01,318.10 438.62,318.97 438.55,319.93 438.80,320.96"/>
    </edge>
    <edge id=":45_c1" function="crossing" crossingEdges="58 -58">
        <lane id=":45_c1_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="434.30,309.21 439.01,317.58" outlineShape="436.05,308.23 440.76,316.60 440.81,316.68 440.76,316.60 439.72,317.31 439.01,318.10 438.62,318.97 438.55,319.93 438.62,320.21 437.27,318.56 432.56,310.19 431.84,308.90 432.58,309.02 434.42,308.86"/>
    </edge>
    <edge id=":45_c2" function="crossing" crossingEdges="-46 46">
        <lane id=":45_c2_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="419.31,313.97 424.86,306.14" outlineShape="417.68,312.82 423.23,304.98 425.87,306.69 426.64,307.08 426.49,307.29 420.94,315.13 418.74,316.46 418.89,314.96 418.54,313.74"/>
    </edge>
    <edge id=":45_c3" function="crossing" crossingEdges="-54 54">
        <lane id=":45_c3_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="424.10,326.92 416.48,321.08" outlineShape="422.89,328.51 415.19,322.61 416.93,320.31 417.48,319.33 417.70,319.49 425.32,325.33 426.72,326.96 425.78,326.67 424.83,326.83 423.87,327.44"/>
    </edge>
    <edge id=":45_w0" function="walkingarea">
        <lane id=":45_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.42" width="4.00" shape="422.89,328.51 424.47,329.72 426.85,329.97 428.54,328.90 427.64,327.71 426.72,326.96 425.78,326.67 424.83,326.83 423.87,327.44"/>
    </edge>
    <edge id=":45_w1" function="walkingarea">
        <lane id=":45_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.31" width="4.00" shape="439.37,322.08 441.06,321.01 441.74,318.34 440.76,316.60 439.72,317.31 439.01,318.10 438.62,318.97 438.55,319.93 438.80,320.96"/>
    </edge>
    <edge id=":45_w2" function="walkingarea">
        <lane id=":45_w2_0" index="0" allow="pedestrian" speed="2.78" length="8.17" width="4.00" shape="436.05,308.23 435.07,306.49 424.38,303.35 423.23,304.98 425.87,306.69 428.31,307.93 430.55,308.71 432.58,309.02 434.42,308.86"/>
    </edge>
    <edge id=":45_w3" function="walkingarea">
        <lane id=":45_w3_0" index="0" allow="pedestrian" speed="2.78" length="6.31" width="4.00" shape="417.68,312.82 416.52,314.45 413.68,321.45 415.27,322.67 416.93,320.31 418.08,318.24 418.74,316.46 418.89,314.96 418.54,313.74"/>
    </edge>
    <edge id=":468_0" function="internal">
        <lane id=":468_0_0" index="0" disallow="pedestrian" speed="11.67" length="11.52" shape="599.99,142.72 598.83,140.82 596.35,138.77 592.53,136.56 591.01,135.86"/>
    </edge>
    <edge id=":468_1" function="internal">
        <lane id=":468_1_0" index="0" disallow="pedestrian" speed="13.89" length="22.05" shape="599.99,142.72 598.55,136.64 597.93,131.93 597.84,127.15 597.98,120.88"/>
    </edge>
    <edge id=":468_2" function="internal">
        <lane id=":468_2_0" index="0" disallow="pedestrian" speed="9.52" length="4.53" shape="599.99,142.72 599.52,138.21"/>
    </edge>
    <edge id=":468_13" function="internal">
        <lane id=":468_13_0" index="0" disallow="pedestrian" speed="11.67" length="4.00" shape="591.01,135.86 587.38,134.19"/>
    </edge>
    <edge id=":468_14" function="internal">
        <lane id=":468_14_0" index="0" disallow="pedestrian" speed="9.52" length="13.57" shape="599.52,138.21 600.69,134.33 603.50,131.06 607.96,128.40"/>
    </edge>
    <edge id=":468_3" function="internal">
        <lane id=":468_3_0" index="0" disallow="pedestrian" speed="7.61" length="7.16" shape="609.26,131.33 607.16,132.78 605.94,134.89 605.68,137.04"/>
    </edge>
    <edge id=":468_4" function="internal">
        <lane id=":468_4_0" index="0" disallow="pedestrian" speed="13.89" length="17.22" shape="609.26,131.33 604.24,132.98 599.13,133.51 593.92,132.93 592.44,132.46"/>
    </edge>
    <edge id=":468_5" function="internal">
        <lane id=":468_5_0" index="0" disallow="pedestrian" speed="8.20" length="8.49" shape="609.26,131.33 604.20,132.61 601.14,131.48"/>
    </edge>
    <edge id=":468_15" function="internal">
        <lane id=":468_15_0" index="0" disallow="pedestrian" speed="7.61" length="4.06" shape="605.68,137.04 605.61,137.65 606.17,141.05"/>
    </edge>
    <edge id=":468_16" function="internal">
        <lane id=":468_16_0" index="0" disallow="pedestrian" speed="13.89" length="4.02" shape="592.44,132.46 588.62,131.24"/>
    </edge>
    <edge id=":468_17" function="internal">
        <lane id=":468_17_0" index="0" disallow="pedestrian" speed="8.20" length="11.49" shape="601.14,131.48 600.63,131.29 598.56,127.38 597.98,120.88"/>
    </edge>
    <edge id=":468_6" function="internal">
        <lane id=":468_6_0" index="0" disallow="pedestrian" speed="6.72" length="8.39" shape="601.18,120.95 601.52,125.38 602.76,128.09 603.63,128.50"/>
    </edge>
    <edge id=":468_7" function="internal">
        <lane id=":468_7_0" index="0" disallow="pedestrian" speed="13.89" length="21.02" shape="601.18,120.95 601.49,126.90 602.59,131.00 604.22,135.10 606.17,141.05"/>
        <lane id=":468_7_1" index="1" disallow="pedestrian" speed="13.89" length="21.02" shape="601.18,120.95 601.00,127.01 601.03,131.36 601.60,135.74 603.08,141.89"/>
    </edge>
    <edge id=":468_9" function="internal">
        <lane id=":468_9_0" index="0" disallow="pedestrian" speed="8.47" length="6.01" shape="601.18,120.95 600.34,126.90"/>
    </edge>
    <edge id=":468_18" function="internal">
        <lane id=":468_18_0" index="0" disallow="pedestrian" speed="6.72" length="4.55" shape="603.63,128.50 604.91,129.10 607.96,128.40"/>
    </edge>
    <edge id=":468_19" function="internal">
        <lane id=":468_19_0" index="0" disallow="pedestrian" speed="8.47" length="14.65" shape="600.34,126.90 600.27,127.38 597.87,131.24 593.99,132.53 588.62,131.24"/>
    </edge>
    <edge id=":468_10" function="internal">
        <lane id=":468_10_0" index="0" disallow="pedestrian" speed="6.21" length="6.22" shape="591.10,125.34 594.05,126.12 596.18,125.64 596.77,124.85"/>
    </edge>
    <edge id=":468_11" function="internal">
        <lane id=":468_11_0" index="0" disallow="pedestrian" speed="13.33" length="13.24" shape="591.10,125.34 596.73,127.46 601.41,128.67 603.80,128.87"/>
    </edge>
    <edge id=":468_12" function="internal">
        <lane id=":468_12_0" index="0" disallow="pedestrian" speed="13.08" length="4.06" shape="589.86,128.29 593.46,130.18"/>
    </edge>
    <edge id=":468_20" function="internal">
        <lane id=":468_20_0" index="0" disallow="pedestrian" speed="6.21" length="4.25" shape="596.77,124.85 597.49,123.89 597.98,120.88"/>
    </edge>
    <edge id=":468_21" function="internal">
        <lane id=":468_21_0" index="0" disallow="pedestrian" speed="13.33" length="4.23" shape="603.80,128.87 605.16,128.99 607.96,128.40"/>
    </edge>
    <edge id=":468_22" function="internal">
        <lane id=":468_22_0" index="0" disallow="pedestrian" speed="13.08" length="15.57" shape="593.46,130.18 594.73,130.84 598.56,133.96 601.34,137.64 603.08,141.89"/>
    </edge>
    <edge id=":468_c0" function="crossing" crossingEdges="-469 469">
        <lane id=":468_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="607.19,138.71 597.92,141.20" outlineShape="607.71,140.64 598.44,143.13 597.90,142.13 596.80,141.03 595.19,139.87 607.29,136.61 607.22,137.04 607.32,138.72"/>
    </edge>
    <edge id=":468_c1" function="crossing" crossingEdges="900 -900">
        <lane id=":468_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="605.49,127.75 608.08,133.60" outlineShape="607.32,126.94 609.95,132.88 608.78,133.48 607.96,134.42 607.44,135.61 607.34,136.28 606.26,134.41 603.66,128.56 603.74,126.30 603.83,126.50 604.72,127.21 605.88,127.35"/>
    </edge>
    <edge id=":468_c2" function="crossing" crossingEdges="916 -916">
        <lane id=":468_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="596.34,122.84 602.74,122.98" outlineShape="596.38,120.84 602.78,120.98 602.86,123.38 603.16,124.99 602.70,124.98 596.30,124.84 594.26,124.38 595.16,124.07 595.82,123.38 596.22,122.30"/>
    </edge>
    <edge id=":468_c3" function="crossing" crossingEdges="910 -910">
        <lane id=":468_c3_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="588.60,136.44 593.56,124.64" outlineShape="586.76,135.67 591.72,123.87 593.12,124.32 594.26,124.38 595.16,124.07 595.82,123.38 595.41,125.42 590.44,137.22 590.11,137.15"/>
    </edge>
    <edge id=":468_w0" function="walkingarea">
        <lane id=":468_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.61" width="4.00" shape="586.76,135.67 585.98,137.51 596.51,143.65 598.44,143.13 597.90,142.13 596.80,141.03 595.14,139.83 592.91,138.54 590.11,137.15"/>
    </edge>
    <edge id=":468_w1" function="walkingarea">
        <lane id=":468_w1_0" index="0" allow="pedestrian" speed="2.78" length="4.87" width="4.00" shape="607.71,140.64 609.65,140.12 610.72,134.62 609.91,132.79 608.78,133.48 607.96,134.42 607.44,135.61 607.22,137.04 607.32,138.72"/>
    </edge>
    <edge id=":468_w2" function="walkingarea">
        <lane id=":468_w2_0" index="0" allow="pedestrian" speed="2.78" length="4.67" width="4.00" shape="607.32,126.94 606.50,125.11 604.78,121.02 602.78,120.98 602.86,123.38 603.21,125.22 603.83,126.50 604.72,127.21 605.88,127.35"/>
    </edge>
    <edge id=":468_w3" function="walkingarea">
        <lane id=":468_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.36" width="4.00" shape="596.38,120.84 594.38,120.80 592.50,122.02 591.72,123.87 593.12,124.32 594.26,124.38 595.16,124.07 595.82,123.38 596.22,122.30"/>
    </edge>
    <edge id=":49_0" function="internal">
        <lane id=":49_0_0" index="0" disallow="pedestrian" speed="6.54" length="2.90" shape="295.28,133.20 294.53,131.38 293.90,130.68"/>
    </edge>
    <edge id=":49_1" function="internal">
        <lane id=":49_1_0" index="0" disallow="pedestrian" speed="13.78" length="10.70" shape="298.37,132.38 297.65,129.32 297.50,127.14 297.90,124.97 298.85,121.96"/>
    </edge>
    <edge id=":49_7" function="internal">
        <lane id=":49_7_0" index="0" disallow="pedestrian" speed="6.54" length="4.47" shape="293.90,130.68 293.38,130.09 291.84,129.32 289.90,129.07"/>
    </edge>
    <edge id=":49_2" function="internal">
        <lane id=":49_2_0" index="0" disallow="pedestrian" speed="11.18" length="7.89" shape="304.93,123.98 304.30,125.94 304.02,127.34 304.10,128.76 304.56,130.75"/>
        <lane id=":49_2_1" index="1" disallow="pedestrian" speed="12.55" length="7.89" shape="301.89,122.97 301.10,125.45 300.76,127.24 300.88,129.04 301.46,131.57"/>
    </edge>
    <edge id=":49_4" function="internal">
        <lane id=":49_4_0" index="0" disallow="pedestrian" speed="9.21" length="3.05" shape="301.89,122.97 300.39,125.62"/>
    </edge>
    <edge id=":49_8" function="internal">
        <lane id=":49_8_0" index="0" disallow="pedestrian" speed="9.21" length="11.33" shape="300.39,125.62 297.88,127.52 294.39,128.67 289.90,129.07"/>
    </edge>
    <edge id=":49_5" function="internal">
        <lane id=":49_5_0" index="0" disallow="pedestrian" speed="7.91" length="5.62" shape="289.88,125.87 293.32,125.61 295.41,125.03"/>
    </edge>
    <edge id=":49_6" function="internal">
        <lane id=":49_6_0" index="0" disallow="pedestrian" speed="8.76" length="9.48" shape="289.88,125.87 294.38,126.21 297.81,127.27 298.91,128.10"/>
    </edge>
    <edge id=":49_9" function="internal">
        <lane id=":49_9_0" index="0" disallow="pedestrian" speed="7.91" length="4.78" shape="295.41,125.03 295.97,124.88 297.81,123.66 298.85,121.96"/>
    </edge>
    <edge id=":49_10" function="internal">
        <lane id=":49_10_0" index="0" disallow="pedestrian" speed="8.76" length="4.40" shape="298.91,128.10 300.17,129.06 301.46,131.57"/>
    </edge>
    <edge id=":49_c0" function="crossing" crossingEdges="-50 50">
        <lane id=":49_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="305.60,128.41 293.22,131.67" outlineShape="306.11,130.34 293.73,133.60 293.41,132.70 292.96,131.97 292.38,131.40 291.68,130.99 290.86,130.75 290.74,130.74 292.71,129.74 305.09,126.48 305.88,126.27 305.78,126.61 305.65,127.40 305.66,128.18 305.81,129.12"/>
    </edge>
    <edge id=":49_c1" function="crossing" crossingEdges="1254 -1254">
        <lane id=":49_c1_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="296.70,123.35 305.81,126.39" outlineShape="297.34,121.46 306.44,124.49 306.05,125.69 305.78,126.61 305.65,127.40 305.66,128.18 305.70,128.46 292.58,124.09 293.61,123.94 295.01,123.55 296.10,123.01 296.87,122.31"/>
    </edge>
    <edge id=":49_c2" function="crossing" crossingEdges="-843 843">
        <lane id=":49_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="291.90,130.66 291.87,124.26" outlineShape="289.90,130.67 289.87,124.27 291.90,124.18 293.61,123.94 293.87,123.87 293.87,124.25 293.90,130.65 293.45,132.82 293.41,132.70 292.96,131.97 292.38,131.40 291.68,130.99 290.86,130.75"/>
    </edge>
    <edge id=":49_w0" function="walkingarea">
        <lane id=":49_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.72" width="4.00" shape="289.90,130.67 289.91,132.67 291.79,134.11 293.73,133.60 293.41,132.70 292.96,131.97 292.38,131.40 291.68,130.99 290.86,130.75"/>
    </edge>
    <edge id=":49_w1" function="walkingarea">
        <lane id=":49_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.29" width="4.00" shape="306.11,130.34 308.04,129.84 308.34,125.12 306.44,124.49 306.05,125.69 305.78,126.61 305.65,127.40 305.66,128.18 305.81,129.12"/>
    </edge>
    <edge id=":49_w2" function="walkingarea">
        <lane id=":49_w2_0" index="0" allow="pedestrian" speed="2.78" length="4.76" width="4.00" shape="297.34,121.46 295.44,120.82 289.86,122.27 289.87,124.27 291.90,124.18 293.61,123.94 295.01,123.55 296.10,123.01 296.87,122.31"/>
    </edge>
    <edge id=":57_0" function="internal">
        <lane id=":57_0_0" index="0" disallow="pedestrian" speed="6.89" length="5.40" shape="516.53,278.15 514.88,276.44 512.92,275.65 512.01,275.71"/>
    </edge>
    <edge id=":57_1" function="internal">
        <lane id=":57_1_0" index="0" disallow="pedestrian" speed="13.89" length="19.37" shape="516.53,278.15 513.58,273.18 511.75,269.53 509.43,266.39 505.00,262.95"/>
    </edge>
    <edge id=":57_2" function="internal">
        <lane id=":57_2_0" index="0" disallow="pedestrian" speed="13.89" length="17.11" shape="519.17,276.33 515.84,271.09 514.21,267.02 513.79,262.65 513.89,260.53"/>
    </edge>
    <edge id=":57_13" function="internal">
        <lane id=":57_13_0" index="0" disallow="pedestrian" speed="6.89" length="4.16" shape="512.01,275.71 510.65,275.79 508.07,276.87"/>
    </edge>
    <edge id=":57_14" function="internal">
        <lane id=":57_14_0" index="0" disallow="pedestrian" speed="13.89" length="4.00" shape="513.89,260.53 514.07,256.53"/>
    </edge>
    <edge id=":57_3" function="internal">
        <lane id=":57_3_0" index="0" disallow="pedestrian" speed="13.89" length="17.89" shape="520.46,256.93 520.22,261.87 520.53,265.35 521.80,268.55 524.44,272.70"/>
        <lane id=":57_3_1" index="1" disallow="pedestrian" speed="13.89" length="17.89" shape="517.26,256.73 517.00,262.31 517.37,266.22 518.82,269.84 521.80,274.52"/>
    </edge>
    <edge id=":57_5" function="internal">
        <lane id=":57_5_0" index="0" disallow="pedestrian" speed="12.81" length="5.55" shape="517.26,256.73 516.32,262.20"/>
    </edge>
    <edge id=":57_6" function="internal">
        <lane id=":57_6_0" index="0" disallow="pedestrian" speed="7.79" length="4.77" shape="517.26,256.73 516.34,261.41"/>
    </edge>
    <edge id=":57_15" function="internal">
        <lane id=":57_15_0" index="0" disallow="pedestrian" speed="12.81" length="15.77" shape="516.32,262.20 514.21,266.92 510.94,270.87 506.51,274.08"/>
    </edge>
    <edge id=":57_16" function="internal">
        <lane id=":57_16_0" index="0" disallow="pedestrian" speed="7.79" length="13.86" shape="516.34,261.41 516.19,262.20 513.78,265.06 510.05,265.31 505.00,262.95"/>
    </edge>
    <edge id=":57_7" function="internal">
        <lane id=":57_7_0" index="0" disallow="pedestrian" speed="6.18" length="6.95" shape="506.73,260.26 509.75,261.67 511.99,261.52 512.87,260.47"/>
    </edge>
    <edge id=":57_8" function="internal">
        <lane id=":57_8_0" index="0" disallow="pedestrian" speed="13.89" length="21.00" shape="506.73,260.26 511.81,263.56 515.22,266.21 518.15,269.44 521.80,274.52"/>
    </edge>
    <edge id=":57_9" function="internal">
        <lane id=":57_9_0" index="0" disallow="pedestrian" speed="7.82" length="14.49" shape="506.73,260.26 510.98,263.86 512.36,267.36 510.87,270.77 509.72,271.64"/>
    </edge>
    <edge id=":57_17" function="internal">
        <lane id=":57_17_0" index="0" disallow="pedestrian" speed="6.18" length="4.20" shape="512.87,260.47 513.42,259.81 514.07,256.53"/>
    </edge>
    <edge id=":57_18" function="internal">
        <lane id=":57_18_0" index="0" disallow="pedestrian" speed="7.82" length="4.04" shape="509.72,271.64 506.51,274.08"/>
    </edge>
    <edge id=":57_10" function="internal">
        <lane id=":57_10_0" index="0" disallow="pedestrian" speed="6.21" length="7.00" shape="504.94,271.29 507.55,269.30 508.43,267.25 507.88,265.87"/>
    </edge>
    <edge id=":57_11" function="internal">
        <lane id=":57_11_0" index="0" disallow="pedestrian" speed="11.84" length="14.11" shape="504.94,271.29 508.70,268.57 511.48,265.20 513.27,261.19 513.39,260.50"/>
    </edge>
    <edge id=":57_12" function="internal">
        <lane id=":57_12_0" index="0" disallow="pedestrian" speed="9.54" length="15.16" shape="504.94,271.29 509.95,269.26 514.43,269.13 518.38,270.88 519.03,271.57"/>
    </edge>
    <edge id=":57_19" function="internal">
        <lane id=":57_19_0" index="0" disallow="pedestrian" speed="6.21" length="4.18" shape="507.88,265.87 507.58,265.13 505.00,262.95"/>
    </edge>
    <edge id=":57_20" function="internal">
        <lane id=":57_20_0" index="0" disallow="pedestrian" speed="11.84" length="4.02" shape="513.39,260.50 514.07,256.53"/>
    </edge>
    <edge id=":57_21" function="internal">
        <lane id=":57_21_0" index="0" disallow="pedestrian" speed="9.54" length="4.05" shape="519.03,271.57 521.80,274.52"/>
    </edge>
    <edge id=":57_c0" function="crossing" crossingEdges="71 -71">
        <lane id=":57_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="524.62,270.15 514.08,277.41" outlineShape="525.76,271.80 515.22,279.06 514.44,278.16 513.54,277.57 512.54,277.28 511.43,277.30 510.26,277.61 523.61,268.42 523.95,269.05"/>
    </edge>
    <edge id=":57_c1" function="crossing" crossingEdges="73 -73">
        <lane id=":57_c1_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="512.35,258.43 521.93,259.02" outlineShape="512.47,256.43 522.06,257.02 522.16,257.03 522.06,257.02 521.87,260.32 521.86,261.02 512.23,260.43 510.16,259.93 511.09,259.75 511.78,259.11 512.25,258.00"/>
    </edge>
    <edge id=":57_c2" function="crossing" crossingEdges="77 -77">
        <lane id=":57_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="505.82,265.38 509.28,259.99" outlineShape="504.14,264.30 507.59,258.91 508.99,259.65 510.16,259.93 511.09,259.75 511.78,259.11 510.96,261.07 507.51,266.46 506.22,268.08 506.47,267.19 506.21,266.25 505.43,265.28"/>
    </edge>
    <edge id=":57_c3" function="crossing" crossingEdges="-58 58">
        <lane id=":57_c3_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="510.60,277.28 505.89,268.91" outlineShape="508.86,278.26 504.15,269.89 505.44,269.01 506.21,268.11 506.47,267.19 506.23,266.31 507.64,267.93 512.35,276.30 512.97,277.40 512.54,277.28 511.43,277.30 510.20,277.63"/>
    </edge>
    <edge id=":57_w0" function="walkingarea">
        <lane id=":57_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.75" width="4.00" shape="508.86,278.26 509.84,280.00 513.57,280.19 515.22,279.06 514.44,278.16 513.54,277.57 512.54,277.28 511.43,277.30 510.20,277.63"/>
    </edge>
    <edge id=":57_w1" function="walkingarea">
        <lane id=":57_w1_0" index="0" allow="pedestrian" speed="2.78" length="9.45" width="4.00" shape="525.76,271.80 527.40,270.66 524.05,257.15 522.06,257.02 521.87,260.32 521.85,262.84 522.11,264.91 522.77,266.87 523.95,269.05"/>
    </edge>
    <edge id=":57_w2" function="walkingarea">
        <lane id=":57_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.36" width="4.00" shape="512.47,256.43 510.48,256.31 508.67,257.23 507.59,258.91 508.99,259.65 510.16,259.93 511.09,259.75 511.78,259.11 512.25,258.00"/>
    </edge>
    <edge id=":57_w3" function="walkingarea">
        <lane id=":57_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.42" width="4.00" shape="504.14,264.30 503.06,265.98 503.17,268.15 504.15,269.89 505.44,269.01 506.21,268.11 506.47,267.19 506.21,266.25 505.43,265.28"/>
    </edge>
    <edge id=":575_w0" function="walkingarea">
        <lane id=":575_w0_0" index="0" allow="pedestrian" speed="2.78" length="11.60" width="2.00" shape="537.42,798.03 535.45,798.39 548.84,795.99 546.87,796.34"/>
    </edge>
    <edge id=":577_w0" function="walkingarea">
        <lane id=":577_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.40" width="2.00" shape="443.16,756.43 441.99,754.80 448.05,763.26 446.88,761.63"/>
    </edge>
    <edge id=":583_0" function="internal">
        <lane id=":583_0_0" index="0" disallow="pedestrian" speed="5.66" length="3.35" shape="556.62,624.89 555.82,625.21 555.16,625.68 554.63,626.30 554.24,627.06"/>
    </edge>
    <edge id=":583_1" function="internal">
        <lane id=":583_1_0" index="0" disallow="pedestrian" speed="7.52" length="6.32" shape="551.26,625.92 551.99,624.47 552.99,623.30 554.24,622.42 555.75,621.81"/>
    </edge>
    <edge id=":583_c0" function="crossing" crossingEdges="-917 917">
        <lane id=":583_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="553.39,620.82 555.14,626.97" outlineShape="555.31,620.27 557.06,626.43 555.74,627.64 557.61,628.35 557.06,626.43 553.21,627.52 551.46,621.36 551.73,622.30 551.90,622.11 552.90,621.35 554.03,620.73"/>
    </edge>
    <edge id=":583_w0" function="walkingarea">
        <lane id=":583_w0_0" index="0" allow="pedestrian" speed="2.78" length="1.66" width="4.00" shape="555.74,627.64 557.61,628.35 557.06,626.43 556.76,626.54 556.48,626.68 556.25,626.87 556.04,627.09 555.87,627.34"/>
    </edge>
    <edge id=":583_w1" function="walkingarea">
        <lane id=":583_w1_0" index="0" allow="pedestrian" speed="2.78" length="5.61" width="4.00" shape="555.31,620.27 554.76,618.35 553.18,618.92 551.77,619.68 550.54,620.63 549.48,621.77 548.60,623.11 547.89,624.63 549.76,625.35 550.33,624.12 551.05,623.04 551.90,622.11 552.90,621.35 554.03,620.73"/>
    </edge>
    <edge id=":590_w0" function="walkingarea">
        <lane id=":590_w0_0" index="0" allow="pedestrian" speed="2.78" length="11.60" width="2.00" shape="300.53,699.17 298.88,698.04 310.10,705.73 308.45,704.60"/>
    </edge>
    <edge id=":592_0" function="internal">
        <lane id=":592_0_0" index="0" disallow="pedestrian" speed="10.88" length="9.82" shape="397.02,525.58 398.37,528.21 399.68,530.05 400.35,531.88 399.82,534.47"/>
    </edge>
    <edge id=":592_1" function="internal">
        <lane id=":592_1_0" index="0" disallow="pedestrian" speed="8.33" length="5.60" shape="393.90,532.05 394.48,530.52 394.68,529.37 394.52,528.23 394.01,526.67"/>
    </edge>
    <edge id=":592_c0" function="crossing" crossingEdges="1151 -1151">
        <lane id=":592_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="393.19,529.09 399.20,526.91" outlineShape="392.50,527.21 398.52,525.03 399.48,527.14 400.39,528.61 399.88,528.79 393.87,530.97 392.12,531.33 392.42,531.45 392.75,530.59 392.96,529.92 393.03,529.34 392.98,528.76 392.80,528.08"/>
    </edge>
    <edge id=":592_w0" function="walkingarea">
        <lane id=":592_w0_0" index="0" allow="pedestrian" speed="2.78" length="7.47" width="4.00" shape="401.30,535.08 403.16,535.84 403.87,533.47 403.88,531.66 403.37,530.13 402.51,528.58 401.46,526.75 400.40,524.35 398.52,525.03 399.48,527.14 400.47,528.74 401.32,530.08 401.85,531.42 401.91,533.00"/>
    </edge>
    <edge id=":592_w1" function="walkingarea">
        <lane id=":592_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.79" width="4.00" shape="392.50,527.21 390.62,527.89 390.57,530.69 392.42,531.45 392.75,530.59 392.96,529.92 393.03,529.34 392.98,528.76 392.80,528.08"/>
    </edge>
    <edge id=":594_w0" function="walkingarea">
        <lane id=":594_w0_0" index="0" allow="pedestrian" speed="2.78" length="11.60" width="2.00" shape="260.81,582.48 261.13,580.51 258.93,593.93 259.25,591.96"/>
    </edge>
    <edge id=":63_0" function="internal">
        <lane id=":63_0_0" index="0" disallow="pedestrian" speed="9.95" length="13.90" shape="500.76,415.77 497.39,417.39 494.82,419.59 493.04,422.36 492.06,425.70"/>
    </edge>
    <edge id=":63_1" function="internal">
        <lane id=":63_1_0" index="0" disallow="pedestrian" speed="8.72" length="14.14" shape="500.76,415.77 496.34,416.94 492.71,417.02 489.87,416.01 487.81,413.93"/>
    </edge>
    <edge id=":63_2" function="internal">
        <lane id=":63_2_0" index="0" disallow="pedestrian" speed="6.50" length="3.00" shape="493.23,410.51 494.51,412.04 495.37,412.55"/>
    </edge>
    <edge id=":63_3" function="internal">
        <lane id=":63_3_0" index="0" disallow="pedestrian" speed="13.15" length="14.10" shape="490.52,412.22 492.44,415.81 493.05,418.60 492.78,421.58 492.06,425.70"/>
    </edge>
    <edge id=":63_7" function="internal">
        <lane id=":63_7_0" index="0" disallow="pedestrian" speed="6.50" length="4.48" shape="495.37,412.55 496.01,412.93 497.74,413.16 499.69,412.76"/>
    </edge>
    <edge id=":63_4" function="internal">
        <lane id=":63_4_0" index="0" disallow="pedestrian" speed="11.51" length="11.24" shape="488.90,425.19 489.04,422.17 488.34,420.14 486.97,418.25 485.11,415.63"/>
        <lane id=":63_4_1" index="1" disallow="pedestrian" speed="12.04" length="11.24" shape="488.90,425.19 489.53,421.75 489.83,419.26 489.38,416.92 487.81,413.93"/>
    </edge>
    <edge id=":63_6" function="internal">
        <lane id=":63_6_0" index="0" disallow="pedestrian" speed="11.06" length="4.78" shape="488.90,425.19 490.13,420.99 490.34,420.66"/>
    </edge>
    <edge id=":63_8" function="internal">
        <lane id=":63_8_0" index="0" disallow="pedestrian" speed="11.06" length="12.56" shape="490.34,420.66 492.33,417.52 495.52,414.77 499.69,412.76"/>
    </edge>
    <edge id=":63_c0" function="crossing" crossingEdges="-92 92">
        <lane id=":63_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="497.27,411.92 499.41,417.95" outlineShape="499.16,411.25 501.29,417.28 499.24,418.17 497.71,419.15 497.52,418.62 495.39,412.58 495.13,410.39 495.82,411.00 496.55,411.37 497.35,411.53 498.22,411.49"/>
    </edge>
    <edge id=":63_c1" function="crossing" crossingEdges="-64 64">
        <lane id=":63_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="484.82,418.18 495.65,411.35" outlineShape="483.75,416.49 494.58,409.66 494.67,409.61 494.58,409.66 495.17,410.43 495.82,411.00 496.55,411.37 497.35,411.53 498.22,411.49 496.71,413.05 485.89,419.87 486.15,419.70 485.93,419.40 484.92,418.15"/>
    </edge>
    <edge id=":63_c2" function="crossing" crossingEdges="85 -85">
        <lane id=":63_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="493.96,423.98 487.64,422.96" outlineShape="493.64,425.96 487.32,424.94 487.22,424.92 487.32,424.94 487.48,423.01 487.26,421.60 486.89,420.82 494.98,422.12 494.13,423.96"/>
    </edge>
    <edge id=":63_w0" function="walkingarea">
        <lane id=":63_w0_0" index="0" allow="pedestrian" speed="2.78" length="7.04" width="4.00" shape="493.64,425.96 495.61,426.28 501.96,419.17 501.29,417.28 499.24,418.17 497.49,419.29 496.06,420.63 494.94,422.18 494.13,423.96"/>
    </edge>
    <edge id=":63_w1" function="walkingarea">
        <lane id=":63_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.74" width="4.00" shape="499.16,411.25 498.49,409.36 496.27,408.59 494.58,409.66 495.17,410.43 495.82,411.00 496.55,411.37 497.35,411.53 498.22,411.49"/>
    </edge>
    <edge id=":63_w2" function="walkingarea">
        <lane id=":63_w2_0" index="0" allow="pedestrian" speed="2.78" length="5.48" width="4.00" shape="483.75,416.49 482.06,417.55 485.34,424.62 487.32,424.94 487.48,423.01 487.26,421.60 486.73,420.47 485.93,419.40 484.92,418.15"/>
    </edge>
    <edge id=":699_w0" function="walkingarea">
        <lane id=":699_w0_0" index="0" allow="pedestrian" speed="2.78" length="11.60" width="2.00" shape="55.35,440.11 54.21,438.47 61.98,449.63 60.84,447.99"/>
    </edge>
    <edge id=":70_0" function="internal">
        <lane id=":70_0_0" index="0" disallow="pedestrian" speed="13.89" length="14.84" shape="604.83,377.89 600.77,381.59 598.52,384.74 597.33,388.49 597.09,390.01"/>
    </edge>
    <edge id=":70_1" function="internal">
        <lane id=":70_1_0" index="0" disallow="pedestrian" speed="13.89" length="26.40" shape="604.83,377.89 598.16,382.45 592.50,384.57 586.95,385.75 580.59,387.48"/>
    </edge>
    <edge id=":70_2" function="internal">
        <lane id=":70_2_0" index="0" disallow="pedestrian" speed="8.86" length="14.87" shape="602.77,375.44 598.12,378.42 593.86,379.22 590.02,377.81 589.38,377.15"/>
    </edge>
    <edge id=":70_14" function="internal">
        <lane id=":70_14_0" index="0" disallow="pedestrian" speed="13.89" length="4.00" shape="597.09,390.01 596.48,393.96"/>
    </edge>
    <edge id=":70_15" function="internal">
        <lane id=":70_15_0" index="0" disallow="pedestrian" speed="8.86" length="4.05" shape="589.38,377.15 586.58,374.22"/>
    </edge>
    <edge id=":70_3" function="internal">
        <lane id=":70_3_0" index="0" disallow="pedestrian" speed="6.79" length="6.19" shape="591.85,370.59 594.02,373.08 596.22,374.31 596.59,374.30"/>
    </edge>
    <edge id=":70_4" function="internal">
        <lane id=":70_4_0" index="0" disallow="pedestrian" speed="13.89" length="23.59" shape="591.85,370.59 595.66,376.72 597.31,381.53 597.39,386.71 596.48,393.96"/>
        <lane id=":70_4_1" index="1" disallow="pedestrian" speed="13.89" length="23.59" shape="589.22,372.40 592.64,377.94 594.10,382.29 594.14,386.98 593.31,393.53"/>
    </edge>
    <edge id=":70_6" function="internal">
        <lane id=":70_6_0" index="0" disallow="pedestrian" speed="8.82" length="16.97" shape="589.22,372.40 591.17,376.97 590.39,381.00 586.86,384.50 584.22,385.76"/>
    </edge>
    <edge id=":70_16" function="internal">
        <lane id=":70_16_0" index="0" disallow="pedestrian" speed="6.79" length="4.46" shape="596.59,374.30 598.45,374.28 600.71,372.99"/>
    </edge>
    <edge id=":70_17" function="internal">
        <lane id=":70_17_0" index="0" disallow="pedestrian" speed="8.82" length="4.02" shape="584.22,385.76 580.59,387.48"/>
    </edge>
    <edge id=":70_7" function="internal">
        <lane id=":70_7_0" index="0" disallow="pedestrian" speed="6.70" length="7.05" shape="579.52,384.46 582.88,382.84 584.74,380.90 584.84,380.28"/>
    </edge>
    <edge id=":70_8" function="internal">
        <lane id=":70_8_0" index="0" disallow="pedestrian" speed="13.89" length="24.28" shape="579.52,384.46 585.73,382.16 590.78,379.88 595.50,377.02 600.71,372.99"/>
    </edge>
    <edge id=":70_9" function="internal">
        <lane id=":70_9_0" index="0" disallow="pedestrian" speed="8.48" length="17.88" shape="579.52,384.46 586.30,382.93 590.86,383.93 593.20,387.47 593.24,389.49"/>
    </edge>
    <edge id=":70_18" function="internal">
        <lane id=":70_18_0" index="0" disallow="pedestrian" speed="6.70" length="4.51" shape="584.84,380.28 585.10,378.63 583.95,376.03"/>
    </edge>
    <edge id=":70_19" function="internal">
        <lane id=":70_19_0" index="0" disallow="pedestrian" speed="8.48" length="4.05" shape="593.24,389.49 593.31,393.53"/>
    </edge>
    <edge id=":70_10" function="internal">
        <lane id=":70_10_0" index="0" disallow="pedestrian" speed="6.18" length="6.76" shape="586.97,392.67 586.97,389.41 585.91,387.46 584.69,387.09"/>
    </edge>
    <edge id=":70_11" function="internal">
        <lane id=":70_11_0" index="0" disallow="pedestrian" speed="13.89" length="18.45" shape="586.97,392.67 587.65,387.52 587.69,383.82 586.60,380.39 583.95,376.03"/>
        <lane id=":70_11_1" index="1" disallow="pedestrian" speed="13.89" length="18.45" shape="586.97,392.67 588.17,387.00 589.21,382.86 589.03,379.02 586.58,374.22"/>
    </edge>
    <edge id=":70_13" function="internal">
        <lane id=":70_13_0" index="0" disallow="pedestrian" speed="13.89" length="19.54" shape="590.14,393.10 591.36,386.11 593.13,381.24 596.05,377.26 597.76,375.69"/>
    </edge>
    <edge id=":70_20" function="internal">
        <lane id=":70_20_0" index="0" disallow="pedestrian" speed="6.18" length="4.22" shape="584.69,387.09 583.78,386.81 580.59,387.48"/>
    </edge>
    <edge id=":70_21" function="internal">
        <lane id=":70_21_0" index="0" disallow="pedestrian" speed="13.89" length="4.00" shape="597.76,375.69 600.71,372.99"/>
    </edge>
    <edge id=":70_c0" function="crossing" crossingEdges="96 -96">
        <lane id=":70_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="598.15,373.05 604.33,380.40" outlineShape="599.68,371.76 605.86,379.11 605.93,379.19 605.86,379.11 603.11,381.54 602.88,381.78 602.80,381.68 596.62,374.34 595.65,372.19 596.45,372.59 597.53,372.73 598.61,372.45"/>
    </edge>
    <edge id=":70_c1" function="crossing" crossingEdges="-71 71">
        <lane id=":70_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="583.76,378.59 594.31,371.33" outlineShape="582.63,376.94 593.25,369.62 594.27,371.07 595.36,372.04 596.19,372.46 595.44,372.97 584.90,380.23 582.62,380.80 583.03,380.34 583.39,379.29 583.26,378.16"/>
    </edge>
    <edge id=":70_c2" function="crossing" crossingEdges="92 -92">
        <lane id=":70_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="583.01,388.32 580.87,382.29" outlineShape="581.15,389.08 578.95,382.86 580.82,382.17 582.17,381.30 582.51,380.92 582.75,381.62 584.89,387.65 585.23,389.74 584.68,388.97 583.81,388.59 582.62,388.59"/>
    </edge>
    <edge id=":70_c3" function="crossing" crossingEdges="108 -108">
        <lane id=":70_c3_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="598.34,392.20 585.66,390.47" outlineShape="598.07,394.18 585.39,392.45 585.47,390.90 585.23,389.74 584.68,388.97 583.81,388.59 585.93,388.49 598.61,390.22 598.59,390.52"/>
    </edge>
    <edge id=":70_w0" function="walkingarea">
        <lane id=":70_w0_0" index="0" allow="pedestrian" speed="2.78" length="10.60" width="4.00" shape="598.07,394.18 600.05,394.45 607.15,380.64 605.86,379.11 603.11,381.54 601.21,383.58 599.96,385.54 599.16,387.75 598.59,390.52"/>
    </edge>
    <edge id=":70_w1" function="walkingarea">
        <lane id=":70_w1_0" index="0" allow="pedestrian" speed="2.78" length="4.09" width="4.00" shape="599.68,371.76 598.40,370.23 594.82,368.54 593.17,369.68 594.27,371.07 595.36,372.04 596.45,372.59 597.53,372.73 598.61,372.45"/>
    </edge>
    <edge id=":70_w2" function="walkingarea">
        <lane id=":70_w2_0" index="0" allow="pedestrian" speed="2.78" length="4.28" width="4.00" shape="582.63,376.94 580.98,378.07 578.32,381.07 578.98,382.95 580.82,382.17 582.17,381.30 583.03,380.34 583.39,379.29 583.26,378.16"/>
    </edge>
    <edge id=":70_w3" function="walkingarea">
        <lane id=":70_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.36" width="4.00" shape="581.12,388.99 581.79,390.87 583.41,392.19 585.39,392.45 585.47,390.90 585.23,389.74 584.68,388.97 583.81,388.59 582.62,388.59"/>
    </edge>
    <edge id=":703_w0" function="walkingarea">
        <lane id=":703_w0_0" index="0" allow="pedestrian" speed="2.78" length="11.60" width="2.00" shape="96.14,325.12 98.05,324.51 85.08,328.61 86.99,328.01"/>
    </edge>
    <edge id=":72_w0" function="walkingarea">
        <lane id=":72_w0_0" index="0" allow="pedestrian" speed="2.78" length="11.60" width="2.00" shape="528.27,156.30 530.26,156.43 516.69,155.59 518.69,155.71"/>
    </edge>
    <edge id=":739_0" function="internal">
        <lane id=":739_0_0" index="0" disallow="pedestrian" speed="7.79" length="9.53" shape="215.94,455.32 213.70,454.11 211.03,454.37 207.95,456.12 207.39,456.63"/>
    </edge>
    <edge id=":739_1" function="internal">
        <lane id=":739_1_0" index="0" disallow="pedestrian" speed="13.89" length="20.06" shape="215.94,455.32 211.63,451.24 208.44,448.68 204.91,446.61 199.55,444.06"/>
    </edge>
    <edge id=":739_7" function="internal">
        <lane id=":739_7_0" index="0" disallow="pedestrian" speed="7.79" length="4.01" shape="207.39,456.63 204.44,459.35"/>
    </edge>
    <edge id=":739_2" function="internal">
        <lane id=":739_2_0" index="0" disallow="pedestrian" speed="13.89" length="21.53" shape="200.90,441.15 206.67,443.37 211.11,444.69 215.31,446.64 220.38,450.71"/>
        <lane id=":739_2_1" index="1" disallow="pedestrian" speed="13.89" length="21.53" shape="200.90,441.15 206.36,443.76 210.10,445.94 213.55,448.69 218.16,453.02"/>
    </edge>
    <edge id=":739_4" function="internal">
        <lane id=":739_4_0" index="0" disallow="pedestrian" speed="8.48" length="4.53" shape="200.90,441.15 204.63,443.72"/>
    </edge>
    <edge id=":739_8" function="internal">
        <lane id=":739_8_0" index="0" disallow="pedestrian" speed="8.48" length="15.43" shape="204.63,443.72 205.20,444.12 206.84,447.78 205.81,452.13 202.11,457.17"/>
    </edge>
    <edge id=":739_5" function="internal">
        <lane id=":739_5_0" index="0" disallow="pedestrian" speed="6.24" length="10.21" shape="199.77,454.99 201.45,452.57 201.75,450.43 200.67,448.56 198.20,446.96"/>
    </edge>
    <edge id=":739_6" function="internal">
        <lane id=":739_6_0" index="0" disallow="pedestrian" speed="9.60" length="21.12" shape="199.77,454.99 204.54,450.98 209.20,449.32 213.74,450.00 218.16,453.02"/>
    </edge>
    <edge id=":739_c0" function="crossing" crossingEdges="1364 -1364">
        <lane id=":739_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="220.05,448.17 213.39,455.09" outlineShape="221.49,449.56 214.83,456.48 213.77,455.81 212.52,455.68 211.08,456.07 211.95,453.70 218.60,446.78 218.46,446.93"/>
    </edge>
    <edge id=":739_c1" function="crossing" crossingEdges="-740 740">
        <lane id=":739_c1_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="199.34,449.25 203.38,440.54" outlineShape="197.49,448.50 201.61,439.61 205.27,441.23 205.20,441.39 201.16,450.09 199.92,451.74 199.96,450.78 199.57,449.91 198.76,449.12"/>
    </edge>
    <edge id=":739_c2" function="crossing" crossingEdges="1360 -1360">
        <lane id=":739_c2_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="206.98,458.99 199.96,452.43" outlineShape="205.61,460.45 198.60,453.89 199.47,452.78 199.92,451.74 199.96,450.78 199.57,449.91 201.33,450.97 208.34,457.52 208.55,457.72 207.62,458.46"/>
    </edge>
    <edge id=":739_w0" function="walkingarea">
        <lane id=":739_w0_0" index="0" allow="pedestrian" speed="2.78" length="6.23" width="4.00" shape="205.61,460.45 207.08,461.81 213.45,457.92 214.83,456.48 213.77,455.81 212.52,455.68 211.08,456.07 209.45,457.00 207.62,458.46"/>
    </edge>
    <edge id=":739_w1" function="walkingarea">
        <lane id=":739_w1_0" index="0" allow="pedestrian" speed="2.78" length="14.37" width="4.00" shape="221.49,449.56 222.87,448.11 219.48,445.24 216.38,443.32 213.34,441.98 210.15,440.87 206.58,439.63 202.41,437.89 201.57,439.70 205.99,441.52 209.43,442.62 212.30,443.50 215.00,444.62 217.93,446.48"/>
    </edge>
    <edge id=":739_w2" function="walkingarea">
        <lane id=":739_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.35" width="4.00" shape="197.53,448.41 196.69,450.23 197.14,452.53 198.60,453.89 199.47,452.78 199.92,451.74 199.96,450.78 199.57,449.91 198.76,449.12"/>
    </edge>
    <edge id=":76_0" function="internal">
        <lane id=":76_0_0" index="0" disallow="pedestrian" speed="9.60" length="15.60" shape="409.49,201.74 404.72,198.39 401.45,195.42 399.69,192.83 399.43,190.62"/>
        <lane id=":76_0_1" index="1" disallow="pedestrian" speed="8.88" length="13.25" shape="409.49,201.74 405.98,199.12 403.66,196.52 402.51,193.94 402.54,191.38"/>
    </edge>
    <edge id=":76_2" function="internal">
        <lane id=":76_2_0" index="0" disallow="pedestrian" speed="6.67" length="2.68" shape="408.76,192.89 408.55,194.76 408.71,195.54"/>
    </edge>
    <edge id=":76_3" function="internal">
        <lane id=":76_3_0" index="0" disallow="pedestrian" speed="6.67" length="4.44" shape="408.71,195.54 408.89,196.41 409.78,197.83 411.22,199.04"/>
    </edge>
    <edge id=":76_c0" function="crossing" crossingEdges="-77 77">
        <lane id=":76_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="410.40,196.61 406.95,202.00" outlineShape="412.14,197.61 408.58,203.17 404.26,202.49 407.55,204.77 408.52,203.25 405.26,200.92 408.72,195.54 410.21,193.92 410.17,194.18 410.20,195.03 410.41,195.80 410.79,196.50 411.35,197.13"/>
    </edge>
    <edge id=":76_w0" function="walkingarea">
        <lane id=":76_w0_0" index="0" allow="pedestrian" speed="2.78" length="11.91" width="4.00" shape="397.88,190.24 395.93,189.77 395.81,192.00 396.52,194.34 398.04,196.78 400.39,199.34 403.56,202.00 407.55,204.77 408.63,203.08 405.00,200.59 402.10,198.23 399.94,196.02 398.51,193.95 397.83,192.03"/>
    </edge>
    <edge id=":76_w1" function="walkingarea">
        <lane id=":76_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.02" width="4.00" shape="412.08,197.69 413.16,196.01 412.25,193.74 410.31,193.27 410.17,194.18 410.20,195.03 410.41,195.80 410.79,196.50 411.35,197.13"/>
    </edge>
    <edge id=":84_0" function="internal">
        <lane id=":84_0_0" index="0" disallow="pedestrian" speed="10.68" length="11.41" shape="486.23,534.99 480.71,537.16 476.67,539.29 475.96,539.87"/>
    </edge>
    <edge id=":84_1" function="internal">
        <lane id=":84_1_0" index="0" disallow="pedestrian" speed="8.49" length="18.19" shape="485.17,531.97 479.09,533.10 475.13,531.51 473.29,527.18 473.42,524.15"/>
    </edge>
    <edge id=":84_6" function="internal">
        <lane id=":84_6_0" index="0" disallow="pedestrian" speed="10.68" length="4.71" shape="475.96,539.87 474.12,541.39 473.04,543.45"/>
    </edge>
    <edge id=":84_7" function="internal">
        <lane id=":84_7_0" index="0" disallow="pedestrian" speed="8.49" length="4.03" shape="473.42,524.15 473.59,520.13"/>
    </edge>
    <edge id=":84_2" function="internal">
        <lane id=":84_2_0" index="0" disallow="pedestrian" speed="6.18" length="6.88" shape="476.75,520.64 476.66,523.95 477.69,525.93 478.96,526.33"/>
    </edge>
    <edge id=":84_3" function="internal">
        <lane id=":84_3_0" index="0" disallow="pedestrian" speed="13.89" length="23.11" shape="476.75,520.64 473.04,543.45"/>
    </edge>
    <edge id=":84_8" function="internal">
        <lane id=":84_8_0" index="0" disallow="pedestrian" speed="6.18" length="4.20" shape="478.96,526.33 479.82,526.59 483.06,525.92"/>
    </edge>
    <edge id=":84_4" function="internal">
        <lane id=":84_4_0" index="0" disallow="pedestrian" speed="13.89" length="23.37" shape="466.73,542.41 468.37,535.46 470.27,530.66 472.11,526.16 473.59,520.13"/>
    </edge>
    <edge id=":84_5" function="internal">
        <lane id=":84_5_0" index="0" disallow="pedestrian" speed="12.11" length="4.48" shape="469.88,542.93 471.30,538.67"/>
    </edge>
    <edge id=":84_9" function="internal">
        <lane id=":84_9_0" index="0" disallow="pedestrian" speed="12.11" length="16.47" shape="471.30,538.67 471.36,538.47 474.23,534.65 478.48,531.48 484.12,528.94"/>
    </edge>
    <edge id=":84_c0" function="crossing" crossingEdges="113 -113">
        <lane id=":84_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="480.64,525.07 484.87,537.16" outlineShape="482.50,524.32 486.79,536.59 483.19,537.83 483.01,537.90 478.76,525.73 478.41,523.64 478.95,524.42 479.82,524.81 481.01,524.81 482.53,524.41"/>
    </edge>
    <edge id=":84_c1" function="crossing" crossingEdges="-85 85">
        <lane id=":84_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="471.69,521.85 478.01,522.87" outlineShape="472.01,519.87 478.33,520.89 478.21,522.46 478.41,523.64 478.95,524.42 479.82,524.81 477.69,524.84 471.37,523.82 471.18,523.79"/>
    </edge>
    <edge id=":84_c2" function="crossing" crossingEdges="115 -115">
        <lane id=":84_c2_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="474.94,541.73 465.47,540.17" outlineShape="474.62,543.71 465.15,542.15 465.99,538.23 478.11,540.23 477.91,540.33 476.20,541.51 475.10,542.63"/>
    </edge>
    <edge id=":84_w0" function="walkingarea">
        <lane id=":84_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.81" width="4.00" shape="474.62,543.71 476.59,544.03 487.42,538.38 486.76,536.50 483.19,537.83 480.24,539.10 477.91,540.33 476.20,541.51 475.10,542.63"/>
    </edge>
    <edge id=":84_w1" function="walkingarea">
        <lane id=":84_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.36" width="4.00" shape="482.53,524.41 481.87,522.53 480.30,521.21 478.33,520.89 478.21,522.46 478.41,523.64 478.95,524.42 479.82,524.81 481.01,524.81"/>
    </edge>
    <edge id=":84_w2" function="walkingarea">
        <lane id=":84_w2_0" index="0" allow="pedestrian" speed="2.78" length="14.97" width="4.00" shape="472.01,519.87 470.03,519.56 463.17,541.82 465.15,542.15 466.18,537.30 467.35,533.82 468.59,531.01 469.83,528.21 470.99,524.72"/>
    </edge>
    <edge id=":848_w0" function="walkingarea">
        <lane id=":848_w0_0" index="0" allow="pedestrian" speed="2.78" length="11.60" width="2.00" shape="137.11,27.48 138.85,26.50 127.00,33.16 128.74,32.18"/>
    </edge>
    <edge id=":882_0" function="internal">
        <lane id=":882_0_0" index="0" disallow="pedestrian" speed="6.70" length="2.87" shape="93.99,169.75 93.56,167.81 93.11,167.05"/>
    </edge>
    <edge id=":882_1" function="internal">
        <lane id=":882_1_0" index="0" disallow="pedestrian" speed="8.81" length="9.58" shape="97.18,169.44 97.52,166.76 99.08,164.31 101.85,162.11 102.24,161.91"/>
    </edge>
    <edge id=":882_7" function="internal">
        <lane id=":882_7_0" index="0" disallow="pedestrian" speed="6.70" length="4.47" shape="93.11,167.05 92.68,166.31 91.35,165.23 89.56,164.57"/>
    </edge>
    <edge id=":882_8" function="internal">
        <lane id=":882_8_0" index="0" disallow="pedestrian" speed="8.81" length="4.01" shape="102.24,161.91 105.83,160.13"/>
    </edge>
    <edge id=":882_2" function="internal">
        <lane id=":882_2_0" index="0" disallow="pedestrian" speed="6.60" length="2.80" shape="107.03,163.10 105.36,164.05 104.77,164.70"/>
    </edge>
    <edge id=":882_3" function="internal">
        <lane id=":882_3_0" index="0" disallow="pedestrian" speed="13.89" length="18.01" shape="107.03,163.10 102.08,164.98 98.46,165.78 94.76,165.60 89.56,164.57"/>
    </edge>
    <edge id=":882_9" function="internal">
        <lane id=":882_9_0" index="0" disallow="pedestrian" speed="6.60" length="4.46" shape="104.77,164.70 104.22,165.32 103.62,166.91 103.55,168.83"/>
    </edge>
    <edge id=":882_4" function="internal">
        <lane id=":882_4_0" index="0" disallow="pedestrian" speed="13.89" length="15.08" shape="90.95,158.32 95.02,159.13 97.92,159.27 100.75,158.64 104.64,157.16"/>
        <lane id=":882_4_1" index="1" disallow="pedestrian" speed="13.89" length="15.08" shape="90.26,161.44 94.89,162.37 98.19,162.52 101.42,161.81 105.83,160.13"/>
    </edge>
    <edge id=":882_6" function="internal">
        <lane id=":882_6_0" index="0" disallow="pedestrian" speed="8.90" length="5.25" shape="90.26,161.44 94.48,162.72 95.21,163.13"/>
    </edge>
    <edge id=":882_10" function="internal">
        <lane id=":882_10_0" index="0" disallow="pedestrian" speed="8.90" length="8.30" shape="95.21,163.13 97.57,164.43 99.53,166.57 100.36,169.14"/>
    </edge>
    <edge id=":882_c0" function="crossing" crossingEdges="1470 -1470">
        <lane id=":882_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="104.95,166.69 92.21,167.91" outlineShape="105.14,168.68 92.40,169.90 92.23,168.92 91.91,168.09 91.45,167.39 90.85,166.83 90.11,166.41 89.95,166.36 92.02,165.91 104.76,164.70 106.96,164.92 106.79,165.01 106.12,165.54 105.62,166.17 105.29,166.90 105.13,167.74"/>
    </edge>
    <edge id=":882_c1" function="crossing" crossingEdges="-883 883">
        <lane id=":882_c1_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="102.18,156.43 105.78,165.33" outlineShape="104.04,155.68 107.63,164.58 106.79,165.01 106.12,165.54 105.62,166.17 105.29,166.90 105.13,167.74 105.13,167.93 103.92,166.08 100.33,157.18 100.29,157.07 101.47,156.69"/>
    </edge>
    <edge id=":882_c2" function="crossing" crossingEdges="1468 -1468">
        <lane id=":882_c2_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="91.17,166.56 93.25,157.19" outlineShape="89.22,166.13 91.32,156.66 91.30,156.76 94.00,157.33 95.23,157.51 95.20,157.63 93.12,167.00 92.25,169.03 92.23,168.92 91.91,168.09 91.45,167.39 90.85,166.83 90.11,166.41"/>
    </edge>
    <edge id=":882_w0" function="walkingarea">
        <lane id=":882_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.78" width="4.00" shape="89.22,166.13 88.78,168.08 90.41,170.09 92.40,169.90 92.23,168.92 91.91,168.09 91.45,167.39 90.85,166.83 90.11,166.41"/>
    </edge>
    <edge id=":882_w1" function="walkingarea">
        <lane id=":882_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.70" width="4.00" shape="105.14,168.68 107.13,168.49 108.38,166.44 107.63,164.58 106.79,165.01 106.12,165.54 105.62,166.17 105.29,166.90 105.13,167.74"/>
    </edge>
    <edge id=":882_w2" function="walkingarea">
        <lane id=":882_w2_0" index="0" allow="pedestrian" speed="2.78" length="7.84" width="4.00" shape="104.04,155.68 103.29,153.83 91.73,154.81 91.30,156.76 94.00,157.33 96.06,157.63 97.78,157.64 99.49,157.33 101.47,156.69"/>
    </edge>
    <edge id=":886_0" function="internal">
        <lane id=":886_0_0" index="0" disallow="pedestrian" speed="13.89" length="10.67" shape="960.75,368.08 957.90,367.24 955.84,367.12 953.72,367.40 950.71,367.78"/>
        <lane id=":886_0_1" index="1" disallow="pedestrian" speed="13.89" length="10.67" shape="960.75,368.08 957.74,366.68 955.70,365.45 953.61,364.67 950.42,364.59"/>
    </edge>
    <edge id=":886_2" function="internal">
        <lane id=":886_2_0" index="0" disallow="pedestrian" speed="8.50" length="5.77" shape="960.75,368.08 956.04,365.41 955.87,365.11"/>
    </edge>
    <edge id=":886_8" function="internal">
        <lane id=":886_8_0" index="0" disallow="pedestrian" speed="8.50" length="14.57" shape="955.87,365.11 954.04,361.86 954.74,357.41 958.15,352.07"/>
    </edge>
    <edge id=":886_3" function="internal">
        <lane id=":886_3_0" index="0" disallow="pedestrian" speed="6.27" length="10.45" shape="960.62,354.10 959.08,356.65 958.95,358.83 960.25,360.64 962.96,362.07"/>
    </edge>
    <edge id=":886_4" function="internal">
        <lane id=":886_4_0" index="0" disallow="pedestrian" speed="12.53" length="14.71" shape="960.62,354.10 956.79,358.64 953.81,361.90 951.69,363.88 950.42,364.59"/>
    </edge>
    <edge id=":886_5" function="internal">
        <lane id=":886_5_0" index="0" disallow="pedestrian" speed="10.67" length="6.54" shape="949.85,358.22 951.68,357.72 953.67,356.53 955.42,355.00"/>
    </edge>
    <edge id=":886_6" function="internal">
        <lane id=":886_6_0" index="0" disallow="pedestrian" speed="13.89" length="13.21" shape="949.85,358.22 953.86,358.23 956.55,359.04 959.16,360.39 962.96,362.07"/>
        <lane id=":886_6_1" index="1" disallow="pedestrian" speed="13.89" length="13.21" shape="950.13,361.41 953.73,361.45 956.13,362.24 958.45,363.54 961.85,365.08"/>
    </edge>
    <edge id=":886_9" function="internal">
        <lane id=":886_9_0" index="0" disallow="pedestrian" speed="10.67" length="4.01" shape="955.42,355.00 955.83,354.64 958.15,352.07"/>
    </edge>
    <edge id=":886_c0" function="crossing" crossingEdges="1573 -1573">
        <lane id=":886_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="961.63,359.88 958.32,368.90" outlineShape="963.51,360.57 960.17,369.68 958.31,368.98 956.86,368.72 956.26,368.72 956.45,368.21 959.75,359.19 960.68,357.38 960.73,358.34 961.23,359.20 962.15,359.94"/>
    </edge>
    <edge id=":886_c1" function="crossing" crossingEdges="1575 -1575">
        <lane id=":886_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="955.64,352.59 960.58,356.66" outlineShape="956.92,351.05 961.85,355.12 961.05,356.31 960.68,357.38 960.73,358.34 961.23,359.20 959.31,358.21 954.37,354.14 954.20,354.00 955.50,352.68"/>
    </edge>
    <edge id=":886_c2" function="crossing" crossingEdges="-887 887">
        <lane id=":886_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="952.84,369.20 951.70,356.45" outlineShape="950.85,369.38 949.70,356.63 950.69,356.40 951.76,355.89 952.92,355.11 953.54,354.58 954.82,368.83 954.37,368.89 952.85,369.13"/>
    </edge>
    <edge id=":886_w0" function="walkingarea">
        <lane id=":886_w0_0" index="0" allow="pedestrian" speed="2.78" length="5.59" width="4.00" shape="950.85,369.38 951.03,371.37 959.51,371.46 960.20,369.59 958.31,368.98 956.86,368.72 955.63,368.72 954.37,368.89 952.85,369.13"/>
    </edge>
    <edge id=":886_w1" function="walkingarea">
        <lane id=":886_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.43" width="4.00" shape="963.51,360.57 964.19,358.69 963.40,356.39 961.85,355.12 961.05,356.31 960.68,357.38 960.73,358.34 961.23,359.20 962.15,359.94"/>
    </edge>
    <edge id=":886_w2" function="walkingarea">
        <lane id=":886_w2_0" index="0" allow="pedestrian" speed="2.78" length="5.43" width="4.00" shape="956.92,351.05 955.37,349.78 949.53,354.63 949.70,356.63 950.69,356.40 951.76,355.89 952.92,355.11 954.16,354.04 955.50,352.68"/>
    </edge>
    <edge id=":890_w0" function="walkingarea">
        <lane id=":890_w0_0" index="0" allow="pedestrian" speed="2.78" length="11.60" width="2.00" shape="885.76,231.91 887.04,233.45 878.36,222.97 879.64,224.52"/>
    </edge>
    <edge id=":892_w0" function="walkingarea">
        <lane id=":892_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.80" width="2.00" shape="804.25,175.58 806.19,175.09 789.91,179.23 791.85,178.74"/>
    </edge>
    <edge id=":899_w0" function="walkingarea">
        <lane id=":899_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.40" width="2.00" shape="724.73,81.80 725.54,83.63 721.32,74.13 722.13,75.96"/>
    </edge>
    <edge id=":909_0" function="internal">
        <lane id=":909_0_0" index="0" disallow="pedestrian" speed="13.89" length="8.63" shape="513.33,103.03 511.30,101.63 510.32,100.04 509.33,98.48 507.27,97.17"/>
    </edge>
    <edge id=":909_1" function="internal">
        <lane id=":909_1_0" index="0" disallow="pedestrian" speed="13.89" length="8.42" shape="508.40,94.17 510.90,94.58 512.75,94.12 514.59,93.69 517.06,94.18"/>
        <lane id=":909_1_1" index="1" disallow="pedestrian" speed="13.89" length="8.42" shape="508.40,94.17 515.82,97.13"/>
    </edge>
    <edge id=":909_c0" function="crossing" crossingEdges="-910 910">
        <lane id=":909_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="515.83,91.93 510.87,103.73" outlineShape="517.68,92.71 512.71,104.51 511.20,103.61 510.31,102.60 509.73,101.53 509.67,101.43 513.37,92.63 514.54,92.29 515.92,92.23"/>
    </edge>
    <edge id=":909_w0" function="walkingarea">
        <lane id=":909_w0_0" index="0" allow="pedestrian" speed="2.78" length="5.57" width="4.00" shape="506.70,98.66 505.99,100.53 511.94,106.35 512.71,104.51 511.20,103.61 510.31,102.60 509.73,101.53 509.14,100.47 508.24,99.50"/>
    </edge>
    <edge id=":909_w1" function="walkingarea">
        <lane id=":909_w1_0" index="0" allow="pedestrian" speed="2.78" length="5.84" width="4.00" shape="517.68,92.71 518.45,90.87 516.68,90.38 515.29,90.44 514.08,90.78 512.87,91.13 511.46,91.23 509.67,90.80 508.96,92.68 510.74,93.10 512.14,92.99 513.34,92.64 514.54,92.29 515.92,92.23"/>
    </edge>
    <edge id=":915_w0" function="walkingarea">
        <lane id=":915_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.40" width="2.00" shape="605.14,11.81 607.14,11.85 596.74,11.63 598.74,11.67"/>
    </edge>
    <edge id=":928_0" function="internal">
        <lane id=":928_0_0" index="0" disallow="pedestrian" speed="13.89" length="10.15" shape="707.80,523.52 705.42,525.02 703.90,526.22 702.64,527.69 701.04,530.00"/>
        <lane id=":928_0_1" index="1" disallow="pedestrian" speed="13.89" length="10.15" shape="707.80,523.52 704.84,524.80 702.50,525.26 700.46,526.03 698.38,528.22"/>
    </edge>
    <edge id=":928_2" function="internal">
        <lane id=":928_2_0" index="0" disallow="pedestrian" speed="13.89" length="12.13" shape="695.73,526.44 698.03,523.92 700.27,522.93 702.83,522.29 706.13,520.79"/>
    </edge>
    <edge id=":928_c0" function="crossing" crossingEdges="-1471 1471">
        <lane id=":928_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="703.59,520.47 706.92,525.93" outlineShape="705.24,519.34 708.63,524.89 707.05,525.87 705.90,526.65 705.32,527.14 701.61,521.07 702.88,520.65"/>
    </edge>
    <edge id=":928_w0" function="walkingarea">
        <lane id=":928_w0_0" index="0" allow="pedestrian" speed="2.78" length="5.71" width="4.00" shape="702.37,530.89 704.04,532.00 709.67,526.59 708.63,524.89 707.05,525.87 705.90,526.65 705.02,527.39 704.25,528.24 703.42,529.35"/>
    </edge>
    <edge id=":928_w1" function="walkingarea">
        <lane id=":928_w1_0" index="0" allow="pedestrian" speed="2.78" length="8.72" width="4.00" shape="705.29,519.43 704.25,517.72 701.68,519.04 699.56,519.78 697.75,520.31 696.10,521.01 694.48,522.26 692.73,524.44 694.40,525.55 696.04,523.52 697.58,522.38 699.15,521.76 700.87,521.31 702.88,520.65"/>
    </edge>
    <edge id=":932_w0" function="walkingarea">
        <lane id=":932_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.40" width="2.00" shape="690.36,677.18 688.60,678.12 697.76,673.22 696.00,674.16"/>
    </edge>
    <edge id=":95_0" function="internal">
        <lane id=":95_0_0" index="0" disallow="pedestrian" speed="6.18" length="6.76" shape="692.59,313.30 691.45,310.24 689.77,308.78 688.50,308.86"/>
    </edge>
    <edge id=":95_1" function="internal">
        <lane id=":95_1_0" index="0" disallow="pedestrian" speed="13.89" length="20.95" shape="692.59,313.30 691.35,307.23 690.16,302.93 687.92,299.28 683.52,295.19"/>
    </edge>
    <edge id=":95_2" function="internal">
        <lane id=":95_2_0" index="0" disallow="pedestrian" speed="9.31" length="7.09" shape="692.59,313.30 691.64,306.45 691.66,306.28"/>
    </edge>
    <edge id=":95_13" function="internal">
        <lane id=":95_13_0" index="0" disallow="pedestrian" speed="6.18" length="4.21" shape="688.50,308.86 687.55,308.93 684.79,310.67"/>
    </edge>
    <edge id=":95_14" function="internal">
        <lane id=":95_14_0" index="0" disallow="pedestrian" speed="9.31" length="13.17" shape="691.66,306.28 692.26,301.32 694.45,297.92 698.22,296.24"/>
    </edge>
    <edge id=":95_3" function="internal">
        <lane id=":95_3_0" index="0" disallow="pedestrian" speed="7.32" length="8.05" shape="699.35,302.54 696.99,303.55 695.60,305.56 695.18,308.58"/>
    </edge>
    <edge id=":95_4" function="internal">
        <lane id=":95_4_0" index="0" disallow="pedestrian" speed="13.89" length="17.87" shape="699.35,302.54 694.51,303.67 691.39,305.14 688.61,307.34 684.79,310.67"/>
        <lane id=":95_4_1" index="1" disallow="pedestrian" speed="13.89" length="17.87" shape="698.79,299.39 693.46,300.62 690.01,302.20 686.93,304.58 682.73,308.22"/>
    </edge>
    <edge id=":95_6" function="internal">
        <lane id=":95_6_0" index="0" disallow="pedestrian" speed="12.52" length="4.22" shape="698.79,299.39 694.76,299.68 694.58,299.65"/>
    </edge>
    <edge id=":95_15" function="internal">
        <lane id=":95_15_0" index="0" disallow="pedestrian" speed="7.32" length="4.05" shape="695.18,308.58 695.71,312.59"/>
    </edge>
    <edge id=":95_16" function="internal">
        <lane id=":95_16_0" index="0" disallow="pedestrian" speed="12.52" length="12.11" shape="694.58,299.65 690.88,299.07 687.13,297.58 683.52,295.19"/>
    </edge>
    <edge id=":95_7" function="internal">
        <lane id=":95_7_0" index="0" disallow="pedestrian" speed="11.46" length="9.54" shape="685.51,292.69 688.54,294.70 691.67,295.96 694.18,296.36"/>
    </edge>
    <edge id=":95_8" function="internal">
        <lane id=":95_8_0" index="0" disallow="pedestrian" speed="13.89" length="23.01" shape="685.51,292.69 690.10,297.06 692.72,301.32 694.29,306.25 695.71,312.59"/>
    </edge>
    <edge id=":95_9" function="internal">
        <lane id=":95_9_0" index="0" disallow="pedestrian" speed="8.53" length="4.42" shape="685.51,292.69 688.36,296.07"/>
    </edge>
    <edge id=":95_17" function="internal">
        <lane id=":95_17_0" index="0" disallow="pedestrian" speed="11.46" length="4.06" shape="694.18,296.36 694.90,296.47 698.22,296.24"/>
    </edge>
    <edge id=":95_18" function="internal">
        <lane id=":95_18_0" index="0" disallow="pedestrian" speed="8.53" length="14.30" shape="688.36,296.07 688.84,299.79 686.97,303.84 682.73,308.22"/>
    </edge>
    <edge id=":95_10" function="internal">
        <lane id=":95_10_0" index="0" disallow="pedestrian" speed="7.16" length="8.06" shape="680.68,305.77 683.79,302.64 685.31,299.83 685.29,299.38"/>
    </edge>
    <edge id=":95_11" function="internal">
        <lane id=":95_11_0" index="0" disallow="pedestrian" speed="13.89" length="20.39" shape="680.68,305.77 685.26,301.82 688.63,299.26 692.41,297.57 698.22,296.24"/>
    </edge>
    <edge id=":95_12" function="internal">
        <lane id=":95_12_0" index="0" disallow="pedestrian" speed="8.48" length="4.23" shape="680.68,305.77 684.29,303.58"/>
    </edge>
    <edge id=":95_19" function="internal">
        <lane id=":95_19_0" index="0" disallow="pedestrian" speed="7.16" length="4.78" shape="685.29,299.38 685.21,297.35 683.52,295.19"/>
    </edge>
    <edge id=":95_20" function="internal">
        <lane id=":95_20_0" index="0" disallow="pedestrian" speed="8.48" length="17.71" shape="684.29,303.58 685.87,302.62 690.11,302.71 693.39,306.03 695.71,312.59"/>
    </edge>
    <edge id=":95_c0" function="crossing" crossingEdges="122 -122">
        <lane id=":95_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="696.84,310.29 690.59,311.70" outlineShape="697.28,312.24 691.03,313.65 690.56,312.17 689.94,311.16 689.15,310.63 688.20,310.58 690.15,309.75 696.39,308.34 696.80,308.25 696.88,309.96"/>
    </edge>
    <edge id=":95_c1" function="crossing" crossingEdges="132 -132">
        <lane id=":95_c1_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="695.97,295.02 697.66,304.47" outlineShape="697.94,294.66 699.63,304.11 698.45,304.54 697.58,305.34 697.03,306.51 696.96,306.93 695.69,304.82 694.00,295.37 693.89,294.77 695.95,294.87"/>
    </edge>
    <edge id=":95_c2" function="crossing" crossingEdges="134 -134">
        <lane id=":95_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="684.08,297.69 688.07,292.69" outlineShape="682.52,296.44 686.51,291.44 686.57,291.36 686.51,291.44 688.33,292.73 689.92,293.58 689.64,293.94 685.65,298.94 683.46,300.00 683.54,299.85 683.74,298.58 683.40,297.44"/>
    </edge>
    <edge id=":95_c3" function="crossing" crossingEdges="-96 96">
        <lane id=":95_c3_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="687.35,310.61 681.18,303.26" outlineShape="685.82,311.90 679.65,304.55 679.58,304.47 679.65,304.55 681.49,302.84 682.46,301.67 682.71,301.97 688.89,309.32 689.94,311.16 689.15,310.63 688.20,310.58 687.09,311.00"/>
    </edge>
    <edge id=":95_w0" function="walkingarea">
        <lane id=":95_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.36" width="4.00" shape="685.82,311.90 687.11,313.43 689.08,314.09 691.03,313.65 690.56,312.17 689.94,311.16 689.15,310.63 688.20,310.58 687.09,311.00"/>
    </edge>
    <edge id=":95_w1" function="walkingarea">
        <lane id=":95_w1_0" index="0" allow="pedestrian" speed="2.78" length="5.17" width="4.00" shape="697.28,312.24 699.23,311.80 699.98,306.08 699.63,304.11 698.45,304.54 697.58,305.34 697.03,306.51 696.79,308.05 696.88,309.96"/>
    </edge>
    <edge id=":95_w2" function="walkingarea">
        <lane id=":95_w2_0" index="0" allow="pedestrian" speed="2.78" length="7.22" width="4.00" shape="697.94,294.66 697.59,292.70 687.76,289.88 686.51,291.44 688.33,292.73 690.18,293.71 692.06,294.40 693.99,294.79 695.95,294.87"/>
    </edge>
    <edge id=":95_w3" function="walkingarea">
        <lane id=":95_w3_0" index="0" allow="pedestrian" speed="2.78" length="5.32" width="4.00" shape="682.52,296.44 681.27,298.01 678.36,303.02 679.65,304.55 681.49,302.84 682.79,301.28 683.54,299.85 683.74,298.58 683.40,297.44"/>
    </edge>

    <edge id="-1036" from="909" to="110" priority="-1">
        <lane id="-1036_0" index="0" allow="pedestrian" speed="13.89" length="67.52" width="2.00" shape="506.35,99.60 443.18,75.75"/>
        <lane id="-1036_1" index="1" disallow="pedestrian" speed="13.89" length="67.52" shape="507.27,97.17 444.10,73.32"/>
    </edge>
    <edge id="-1040" from="1039" to="110" priority="-1">
        <lane id="-1040_0" index="0" allow="pedestrian" speed="13.89" length="62.00" width="2.00" shape="462.37,2.19 444.03,61.42"/>
        <lane id="-1040_1" index="1" disallow="pedestrian" speed="13.89" length="62.00" shape="459.89,1.42 441.55,60.65"/>
        <lane id="-1040_2" index="2" disallow="pedestrian" speed="13.89" length="62.00" shape="456.83,0.47 438.49,59.70"/>
    </edge>
    <edge id="-1044" from="1043" to="110" priority="-1">
        <lane id="-1044_0" index="0" allow="pedestrian" speed="13.89" length="89.94" width="2.00" shape="347.50,14.87 426.11,58.56"/>
        <lane id="-1044_1" index="1" disallow="pedestrian" speed="13.89" length="89.94" shape="346.24,17.14 424.85,60.83"/>
    </edge>
    <edge id="-108" from="107" to="70" priority="-1">
        <lane id="-108_0" index="0" allow="pedestrian" speed="13.89" length="98.98" width="2.00" shape="571.05,490.40 584.40,392.32"/>
        <lane id="-108_1" index="1" disallow="pedestrian" speed="13.89" length="98.98" shape="573.63,490.75 586.97,392.67"/>
        <lane id="-108_2" index="2" disallow="pedestrian" speed="13.89" length="98.98" shape="576.80,491.18 590.14,393.10"/>
    </edge>
    <edge id="-111" from="110" to="76" priority="-1">
        <lane id="-111_0" index="0" allow="pedestrian" speed="13.89" length="119.08" width="2.00" shape="439.48,77.82 411.28,193.51"/>
        <lane id="-111_1" index="1" disallow="pedestrian" speed="13.89" length="119.08" shape="436.95,77.20 408.76,192.89"/>
        <lane id="-111_2" index="2" disallow="pedestrian" speed="13.89" length="119.08" shape="433.84,76.44 405.65,192.13"/>
    </edge>
    <edge id="-113" from="107" to="84" priority="-1">
        <lane id="-113_0" index="0" allow="pedestrian" speed="13.89" length="90.69" width="2.00" shape="572.69,507.50 487.09,537.44"/>
        <lane id="-113_1" index="1" disallow="pedestrian" speed="13.89" length="90.69" shape="571.83,505.04 486.23,534.99"/>
        <lane id="-113_2" index="2" disallow="pedestrian" speed="13.89" length="90.69" shape="570.78,502.02 485.17,531.97"/>
    </edge>
    <edge id="-115" from="114" to="84" priority="-1">
        <lane id="-115_0" index="0" allow="pedestrian" speed="13.89" length="96.49" width="2.00" shape="448.50,637.19 464.16,541.98"/>
        <lane id="-115_1" index="1" disallow="pedestrian" speed="13.89" length="96.49" shape="451.06,637.62 466.73,542.41"/>
        <lane id="-115_2" index="2" disallow="pedestrian" speed="13.89" length="96.49" shape="454.22,638.14 469.88,542.93"/>
    </edge>
    <edge id="-1151" from="14" to="592" priority="-1">
        <lane id="-1151_0" index="0" allow="pedestrian" speed="13.89" length="115.84" width="2.00" shape="360.02,415.77 399.46,524.69"/>
        <lane id="-1151_1" index="1" disallow="pedestrian" speed="13.89" length="115.84" shape="357.57,416.66 397.02,525.58"/>
    </edge>
    <edge id="-122" from="121" to="95" priority="-1">
        <lane id="-122_0" index="0" allow="pedestrian" speed="13.89" length="106.00" width="2.00" shape="713.40,417.27 690.06,313.87"/>
        <lane id="-122_1" index="1" disallow="pedestrian" speed="13.89" length="106.00" shape="715.93,416.70 692.59,313.30"/>
    </edge>
    <edge id="-1254" from="1043" to="49" priority="-1">
        <lane id="-1254_0" index="0" allow="pedestrian" speed="13.89" length="104.59" width="2.00" shape="340.43,25.57 307.39,124.80"/>
        <lane id="-1254_1" index="1" disallow="pedestrian" speed="13.89" length="104.59" shape="337.97,24.74 304.93,123.98"/>
        <lane id="-1254_2" index="2" disallow="pedestrian" speed="13.89" length="104.59" shape="334.93,23.73 301.89,122.97"/>
    </edge>
    <edge id="-132" from="131" to="95" priority="-1">
        <lane id="-132_0" index="0" allow="pedestrian" speed="13.89" length="115.74" width="2.00" shape="813.74,284.70 699.81,305.10"/>
        <lane id="-132_1" index="1" disallow="pedestrian" speed="13.89" length="115.74" shape="813.28,282.14 699.35,302.54"/>
        <lane id="-132_2" index="2" disallow="pedestrian" speed="13.89" length="115.74" shape="812.72,278.99 698.79,299.39"/>
    </edge>
    <edge id="-134" from="133" to="95" priority="-1">
        <lane id="-134_0" index="0" allow="pedestrian" speed="13.89" length="57.61" width="2.00" shape="642.11,254.72 687.14,290.66"/>
        <lane id="-134_1" index="1" disallow="pedestrian" speed="13.89" length="57.61" shape="640.49,256.76 685.51,292.69"/>
    </edge>
    <edge id="-1360" from="1359" to="739" priority="-1">
        <lane id="-1360_0" index="0" allow="pedestrian" speed="13.89" length="95.05" width="2.00" shape="132.99,522.67 197.87,453.21"/>
        <lane id="-1360_1" index="1" disallow="pedestrian" speed="13.89" length="95.05" shape="134.89,524.45 199.77,454.99"/>
    </edge>
    <edge id="-1364" from="1363" to="739" priority="-1">
        <lane id="-1364_0" index="0" allow="pedestrian" speed="13.89" length="77.39" width="2.00" shape="269.93,510.83 214.14,457.20"/>
        <lane id="-1364_1" index="1" disallow="pedestrian" speed="13.89" length="77.39" shape="271.73,508.95 215.94,455.32"/>
    </edge>
    <edge id="-138" from="137" to="107" priority="-1">
        <lane id="-138_0" index="0" allow="pedestrian" speed="13.89" length="104.35" width="2.00" shape="638.44,592.25 576.14,508.55"/>
        <lane id="-138_1" index="1" disallow="pedestrian" speed="13.89" length="104.35" shape="640.53,590.70 578.22,507.00"/>
        <lane id="-138_2" index="2" disallow="pedestrian" speed="13.89" length="104.35" shape="643.10,588.79 580.79,505.09"/>
    </edge>
    <edge id="-143" from="142" to="114" priority="-1">
        <lane id="-143_0" index="0" allow="pedestrian" speed="13.89" length="68.89" width="2.00" shape="513.14,699.85 458.77,657.54"/>
        <lane id="-143_1" index="1" disallow="pedestrian" speed="13.89" length="68.89" shape="514.74,697.80 460.37,655.49"/>
    </edge>
    <edge id="-1468" from="1467" to="882" priority="-1">
        <lane id="-1468_0" index="0" allow="pedestrian" speed="13.89" length="92.10" width="2.00" shape="1.60,135.83 91.51,155.78"/>
        <lane id="-1468_1" index="1" disallow="pedestrian" speed="13.89" length="92.10" shape="1.04,138.36 90.95,158.32"/>
        <lane id="-1468_2" index="2" disallow="pedestrian" speed="13.89" length="92.10" shape="0.35,141.49 90.26,161.44"/>
    </edge>
    <edge id="-147" from="146" to="114" priority="-1">
        <lane id="-147_0" index="0" allow="pedestrian" speed="13.89" length="60.69" width="2.00" shape="386.94,685.91 436.91,651.47"/>
        <lane id="-147_1" index="1" disallow="pedestrian" speed="13.89" length="60.69" shape="388.42,688.05 438.39,653.61"/>
        <lane id="-147_2" index="2" disallow="pedestrian" speed="13.89" length="60.69" shape="390.23,690.68 440.20,656.25"/>
    </edge>
    <edge id="-1470" from="1469" to="882" priority="-1">
        <lane id="-1470_0" index="0" allow="pedestrian" speed="13.89" length="114.49" width="2.00" shape="102.27,283.96 91.40,169.99"/>
        <lane id="-1470_1" index="1" disallow="pedestrian" speed="13.89" length="114.49" shape="104.86,283.72 93.99,169.75"/>
        <lane id="-1470_2" index="2" disallow="pedestrian" speed="13.89" length="114.49" shape="108.05,283.41 97.18,169.44"/>
    </edge>
    <edge id="-1471" from="928" to="274" priority="-1">
        <lane id="-1471_0" index="0" allow="pedestrian" speed="13.89" length="72.08" width="2.00" shape="704.77,518.57 766.27,480.99"/>
        <lane id="-1471_1" index="1" disallow="pedestrian" speed="13.89" length="72.08" shape="706.13,520.79 767.63,483.21"/>
    </edge>
    <edge id="-1473" from="1472" to="274" priority="-1">
        <lane id="-1473_0" index="0" allow="pedestrian" speed="13.89" length="74.25" width="2.00" shape="860.99,502.61 788.59,486.12"/>
        <lane id="-1473_1" index="1" disallow="pedestrian" speed="13.89" length="74.25" shape="861.56,500.07 789.17,483.58"/>
    </edge>
    <edge id="-15" from="14" to="1" priority="-1">
        <lane id="-15_0" index="0" allow="pedestrian" speed="13.89" length="79.12" width="2.00" shape="343.43,408.74 283.41,357.18"/>
        <lane id="-15_1" index="1" disallow="pedestrian" speed="13.89" length="79.12" shape="345.12,406.77 285.11,355.20"/>
    </edge>
    <edge id="-155" from="154" to="114" priority="-1">
        <lane id="-155_0" index="0" allow="pedestrian" speed="13.89" length="70.22" width="2.00" shape="380.21,604.40 442.16,637.46"/>
        <lane id="-155_1" index="1" disallow="pedestrian" speed="13.89" length="70.22" shape="378.98,606.69 440.93,639.75"/>
    </edge>
    <edge id="-1565" from="1564" to="274" priority="-1">
        <lane id="-1565_0" index="0" allow="pedestrian" speed="13.89" length="114.83" width="2.00" shape="785.70,604.15 774.09,489.91"/>
        <lane id="-1565_1" index="1" disallow="pedestrian" speed="13.89" length="114.83" shape="788.29,603.89 776.67,489.65"/>
    </edge>
    <edge id="-1573" from="1572" to="886" priority="-1">
        <lane id="-1573_0" index="0" allow="pedestrian" speed="13.89" length="66.48" width="2.00" shape="1022.27,393.40 959.86,370.52"/>
        <lane id="-1573_1" index="1" disallow="pedestrian" speed="13.89" length="66.48" shape="1023.17,390.96 960.75,368.08"/>
    </edge>
    <edge id="-1575" from="1574" to="886" priority="-1">
        <lane id="-1575_0" index="0" allow="pedestrian" speed="13.89" length="104.14" width="2.00" shape="1028.85,275.38 962.63,355.76"/>
        <lane id="-1575_1" index="1" disallow="pedestrian" speed="13.89" length="104.14" shape="1026.84,273.73 960.62,354.10"/>
    </edge>
    <edge id="-260" from="259" to="4" priority="-1">
        <lane id="-260_0" index="0" allow="pedestrian" speed="13.89" length="100.43" width="2.00" shape="121.31,390.66 193.13,320.47"/>
        <lane id="-260_1" index="1" disallow="pedestrian" speed="13.89" length="100.43" shape="123.13,392.52 194.95,322.33"/>
        <lane id="-260_2" index="2" disallow="pedestrian" speed="13.89" length="100.43" shape="125.36,394.81 197.18,324.62"/>
    </edge>
    <edge id="-271" from="270" to="41" priority="-1">
        <lane id="-271_0" index="0" allow="pedestrian" speed="13.89" length="92.65" width="2.00" shape="196.40,135.30 222.67,224.15"/>
        <lane id="-271_1" index="1" disallow="pedestrian" speed="13.89" length="92.65" shape="193.91,136.04 220.17,224.89"/>
    </edge>
    <edge id="-275" from="274" to="121" priority="-1">
        <lane id="-275_0" index="0" allow="pedestrian" speed="13.89" length="61.19" width="2.00" shape="767.92,476.24 723.32,434.34"/>
        <lane id="-275_1" index="1" disallow="pedestrian" speed="13.89" length="61.19" shape="769.70,474.35 725.10,432.45"/>
    </edge>
    <edge id="-3" from="2" to="1" priority="-1">
        <lane id="-3_0" index="0" allow="pedestrian" speed="13.89" length="77.19" width="2.00" shape="249.28,430.79 265.37,355.29"/>
        <lane id="-3_1" index="1" disallow="pedestrian" speed="13.89" length="77.19" shape="251.83,431.33 267.92,355.84"/>
        <lane id="-3_2" index="2" disallow="pedestrian" speed="13.89" length="77.19" shape="254.96,432.00 271.05,356.50"/>
    </edge>
    <edge id="-321" from="320" to="121" priority="-1">
        <lane id="-321_0" index="0" allow="pedestrian" speed="13.89" length="85.83" width="2.00" shape="805.53,384.27 729.60,424.30"/>
        <lane id="-321_1" index="1" disallow="pedestrian" speed="13.89" length="85.83" shape="804.31,381.97 728.39,422.00"/>
    </edge>
    <edge id="-35" from="34" to="1" priority="-1">
        <lane id="-35_0" index="0" allow="pedestrian" speed="13.89" length="92.92" width="2.00" shape="331.86,259.10 286.27,340.06"/>
        <lane id="-35_1" index="1" disallow="pedestrian" speed="13.89" length="92.92" shape="329.59,257.82 284.00,338.79"/>
        <lane id="-35_2" index="2" disallow="pedestrian" speed="13.89" length="92.92" shape="326.81,256.25 281.21,337.22"/>
    </edge>
    <edge id="-42" from="41" to="34" priority="-1">
        <lane id="-42_0" index="0" allow="pedestrian" speed="13.89" length="89.27" width="2.00" shape="228.21,226.93 316.81,237.85"/>
        <lane id="-42_1" index="1" disallow="pedestrian" speed="13.89" length="89.27" shape="227.90,229.51 316.49,240.43"/>
        <lane id="-42_2" index="2" disallow="pedestrian" speed="13.89" length="89.27" shape="227.50,232.68 316.10,243.61"/>
    </edge>
    <edge id="-427" from="426" to="133" priority="-1">
        <lane id="-427_0" index="0" allow="pedestrian" speed="13.89" length="115.85" width="2.00" shape="729.38,165.43 646.37,246.24"/>
        <lane id="-427_1" index="1" disallow="pedestrian" speed="13.89" length="115.85" shape="727.57,163.57 644.55,244.38"/>
        <lane id="-427_2" index="2" disallow="pedestrian" speed="13.89" length="115.85" shape="725.34,161.28 642.32,242.09"/>
    </edge>
    <edge id="-46" from="45" to="34" priority="-1">
        <lane id="-46_0" index="0" allow="pedestrian" speed="13.89" length="98.47" width="2.00" shape="417.10,313.63 336.74,256.73"/>
        <lane id="-46_1" index="1" disallow="pedestrian" speed="13.89" length="98.47" shape="418.60,311.51 338.24,254.61"/>
    </edge>
    <edge id="-469" from="468" to="133" priority="-1">
        <lane id="-469_0" index="0" allow="pedestrian" speed="13.89" length="99.99" width="2.00" shape="608.68,140.38 634.66,236.94"/>
        <lane id="-469_1" index="1" disallow="pedestrian" speed="13.89" length="99.99" shape="606.17,141.05 632.15,237.61"/>
        <lane id="-469_2" index="2" disallow="pedestrian" speed="13.89" length="99.99" shape="603.08,141.89 629.06,238.44"/>
    </edge>
    <edge id="-5" from="4" to="1" priority="-1">
        <lane id="-5_0" index="0" allow="pedestrian" speed="13.89" length="59.07" width="2.00" shape="210.61,318.85 267.49,334.76"/>
        <lane id="-5_1" index="1" disallow="pedestrian" speed="13.89" length="59.07" shape="209.91,321.36 266.79,337.26"/>
        <lane id="-5_2" index="2" disallow="pedestrian" speed="13.89" length="59.07" shape="209.05,324.44 265.93,340.34"/>
    </edge>
    <edge id="-50" from="49" to="34" priority="-1">
        <lane id="-50_0" index="0" allow="pedestrian" speed="13.89" length="104.50" width="2.00" shape="307.07,130.09 333.69,231.15"/>
        <lane id="-50_1" index="1" disallow="pedestrian" speed="13.89" length="104.50" shape="304.56,130.75 331.17,231.81"/>
        <lane id="-50_2" index="2" disallow="pedestrian" speed="13.89" length="104.50" shape="301.46,131.57 328.08,232.62"/>
    </edge>
    <edge id="-52" from="41" to="4" priority="-1">
        <lane id="-52_0" index="0" allow="pedestrian" speed="13.89" length="73.04" width="2.00" shape="223.03,243.70 206.74,314.90"/>
        <lane id="-52_1" index="1" disallow="pedestrian" speed="13.89" length="73.04" shape="220.49,243.12 204.20,314.32"/>
    </edge>
    <edge id="-54" from="45" to="14" priority="-1">
        <lane id="-54_0" index="0" allow="pedestrian" speed="13.89" length="97.55" width="2.00" shape="423.68,329.11 364.37,406.56"/>
        <lane id="-54_1" index="1" disallow="pedestrian" speed="13.89" length="97.55" shape="421.62,327.53 362.31,404.98"/>
    </edge>
    <edge id="-576" from="575" to="142" priority="-1">
        <lane id="-576_0" index="0" allow="pedestrian" speed="13.89" length="86.05" width="2.00" shape="536.44,798.21 521.28,713.50"/>
        <lane id="-576_1" index="1" disallow="pedestrian" speed="13.89" length="86.05" shape="539.00,797.75 523.84,713.04"/>
    </edge>
    <edge id="-578" from="577" to="142" priority="-1">
        <lane id="-578_0" index="0" allow="pedestrian" speed="13.89" length="86.46" width="2.00" shape="442.57,755.62 512.84,705.23"/>
        <lane id="-578_1" index="1" disallow="pedestrian" speed="13.89" length="86.46" shape="444.09,757.73 514.35,707.35"/>
    </edge>
    <edge id="-58" from="57" to="45" priority="-1">
        <lane id="-58_0" index="0" allow="pedestrian" speed="13.89" length="78.15" width="2.00" shape="509.35,279.13 441.25,317.47"/>
        <lane id="-58_1" index="1" disallow="pedestrian" speed="13.89" length="78.15" shape="508.07,276.87 439.97,315.20"/>
        <lane id="-58_2" index="2" disallow="pedestrian" speed="13.89" length="78.15" shape="506.51,274.08 438.40,312.41"/>
    </edge>
    <edge id="-584" from="583" to="142" priority="-1">
        <lane id="-584_0" index="0" allow="pedestrian" speed="13.89" length="69.20" width="2.00" shape="556.67,627.99 531.95,692.63"/>
        <lane id="-584_1" index="1" disallow="pedestrian" speed="13.89" length="69.20" shape="554.24,627.06 529.52,691.70"/>
    </edge>
    <edge id="-591" from="590" to="154" priority="-1">
        <lane id="-591_0" index="0" allow="pedestrian" speed="13.89" length="104.29" width="2.00" shape="299.70,698.61 358.62,612.56"/>
        <lane id="-591_1" index="1" disallow="pedestrian" speed="13.89" length="104.29" shape="301.85,700.08 360.77,614.03"/>
    </edge>
    <edge id="-593" from="592" to="154" priority="-1">
        <lane id="-593_0" index="0" allow="pedestrian" speed="13.89" length="68.66" width="2.00" shape="402.23,535.46 376.25,599.01"/>
        <lane id="-593_1" index="1" disallow="pedestrian" speed="13.89" length="68.66" shape="399.82,534.47 373.84,598.03"/>
    </edge>
    <edge id="-595" from="594" to="154" priority="-1">
        <lane id="-595_0" index="0" allow="pedestrian" speed="13.89" length="99.33" width="2.00" shape="260.97,581.50 358.99,597.58"/>
        <lane id="-595_1" index="1" disallow="pedestrian" speed="13.89" length="99.33" shape="260.55,584.06 358.57,600.15"/>
    </edge>
    <edge id="-64" from="63" to="45" priority="-1">
        <lane id="-64_0" index="0" allow="pedestrian" speed="13.89" length="103.53" width="2.00" shape="482.91,417.02 427.69,329.44"/>
        <lane id="-64_1" index="1" disallow="pedestrian" speed="13.89" length="103.53" shape="485.11,415.63 429.89,328.05"/>
        <lane id="-64_2" index="2" disallow="pedestrian" speed="13.89" length="103.53" shape="487.81,413.93 432.60,326.34"/>
    </edge>
    <edge id="-700" from="699" to="259" priority="-1">
        <lane id="-700_0" index="0" allow="pedestrian" speed="13.89" length="63.01" width="2.00" shape="54.78,439.29 106.49,403.28"/>
        <lane id="-700_1" index="1" disallow="pedestrian" speed="13.89" length="63.01" shape="56.27,441.42 107.97,405.42"/>
        <lane id="-700_2" index="2" disallow="pedestrian" speed="13.89" length="63.01" shape="58.10,444.05 109.80,408.04"/>
    </edge>
    <edge id="-704" from="703" to="259" priority="-1">
        <lane id="-704_0" index="0" allow="pedestrian" speed="13.89" length="68.09" width="2.00" shape="97.09,324.81 117.62,389.74"/>
        <lane id="-704_1" index="1" disallow="pedestrian" speed="13.89" length="68.09" shape="94.62,325.60 115.14,390.52"/>
    </edge>
    <edge id="-71" from="70" to="57" priority="-1">
        <lane id="-71_0" index="0" allow="pedestrian" speed="13.89" length="118.85" width="2.00" shape="581.81,377.51 514.39,279.62"/>
        <lane id="-71_1" index="1" disallow="pedestrian" speed="13.89" length="118.85" shape="583.95,376.03 516.53,278.15"/>
        <lane id="-71_2" index="2" disallow="pedestrian" speed="13.89" length="118.85" shape="586.58,374.22 519.17,276.33"/>
    </edge>
    <edge id="-73" from="72" to="57" priority="-1">
        <lane id="-73_0" index="0" allow="pedestrian" speed="13.89" length="100.91" width="2.00" shape="529.27,156.37 523.05,257.09"/>
        <lane id="-73_1" index="1" disallow="pedestrian" speed="13.89" length="100.91" shape="526.67,156.21 520.46,256.93"/>
        <lane id="-73_2" index="2" disallow="pedestrian" speed="13.89" length="100.91" shape="523.48,156.01 517.26,256.73"/>
    </edge>
    <edge id="-740" from="739" to="259" priority="-1">
        <lane id="-740_0" index="0" allow="pedestrian" speed="13.89" length="77.85" width="2.00" shape="197.11,449.32 126.49,416.56"/>
        <lane id="-740_1" index="1" disallow="pedestrian" speed="13.89" length="77.85" shape="198.20,446.96 127.58,414.20"/>
        <lane id="-740_2" index="2" disallow="pedestrian" speed="13.89" length="77.85" shape="199.55,444.06 128.93,411.29"/>
    </edge>
    <edge id="-77" from="76" to="57" priority="-1">
        <lane id="-77_0" index="0" allow="pedestrian" speed="13.89" length="113.44" width="2.00" shape="412.62,196.85 508.13,258.07"/>
        <lane id="-77_1" index="1" disallow="pedestrian" speed="13.89" length="113.44" shape="411.22,199.04 506.73,260.26"/>
    </edge>
    <edge id="-843" from="49" to="270" priority="-1">
        <lane id="-843_0" index="0" allow="pedestrian" speed="13.89" length="91.12" width="2.00" shape="289.91,131.67 198.79,132.09"/>
        <lane id="-843_1" index="1" disallow="pedestrian" speed="13.89" length="91.12" shape="289.90,129.07 198.77,129.49"/>
    </edge>
    <edge id="-849" from="848" to="270" priority="-1">
        <lane id="-849_0" index="0" allow="pedestrian" speed="13.89" length="101.85" width="2.00" shape="137.98,26.99 187.85,115.80"/>
        <lane id="-849_1" index="1" disallow="pedestrian" speed="13.89" length="101.85" shape="135.72,28.27 185.58,117.08"/>
    </edge>
    <edge id="-85" from="84" to="63" priority="-1">
        <lane id="-85_0" index="0" allow="pedestrian" speed="13.89" length="96.16" width="2.00" shape="471.02,519.72 486.33,424.78"/>
        <lane id="-85_1" index="1" disallow="pedestrian" speed="13.89" length="96.16" shape="473.59,520.13 488.90,425.19"/>
    </edge>
    <edge id="-883" from="882" to="270" priority="-1">
        <lane id="-883_0" index="0" allow="pedestrian" speed="13.89" length="78.40" width="2.00" shape="103.66,154.75 176.36,125.39"/>
        <lane id="-883_1" index="1" disallow="pedestrian" speed="13.89" length="78.40" shape="104.64,157.16 177.33,127.80"/>
        <lane id="-883_2" index="2" disallow="pedestrian" speed="13.89" length="78.40" shape="105.83,160.13 178.53,130.77"/>
    </edge>
    <edge id="-885" from="131" to="320" priority="-1">
        <lane id="-885_0" index="0" allow="pedestrian" speed="13.89" length="76.52" width="2.00" shape="826.09,288.02 818.87,364.20"/>
        <lane id="-885_1" index="1" disallow="pedestrian" speed="13.89" length="76.52" shape="823.50,287.78 816.28,363.95"/>
    </edge>
    <edge id="-887" from="886" to="320" priority="-1">
        <lane id="-887_0" index="0" allow="pedestrian" speed="13.89" length="128.37" width="2.00" shape="950.94,370.37 823.08,381.84"/>
        <lane id="-887_1" index="1" disallow="pedestrian" speed="13.89" length="128.37" shape="950.71,367.78 822.85,379.25"/>
        <lane id="-887_2" index="2" disallow="pedestrian" speed="13.89" length="128.37" shape="950.42,364.59 822.56,376.06"/>
    </edge>
    <edge id="-891" from="890" to="131" priority="-1">
        <lane id="-891_0" index="0" allow="pedestrian" speed="13.89" length="62.34" width="2.00" shape="886.40,232.68 838.38,272.44"/>
        <lane id="-891_1" index="1" disallow="pedestrian" speed="13.89" length="62.34" shape="884.74,230.68 836.72,270.43"/>
        <lane id="-891_2" index="2" disallow="pedestrian" speed="13.89" length="62.34" shape="882.70,228.21 834.68,267.97"/>
    </edge>
    <edge id="-893" from="892" to="131" priority="-1">
        <lane id="-893_0" index="0" allow="pedestrian" speed="13.89" length="89.75" width="2.00" shape="805.22,175.34 827.34,262.31"/>
        <lane id="-893_1" index="1" disallow="pedestrian" speed="13.89" length="89.75" shape="802.70,175.98 824.82,262.95"/>
        <lane id="-893_2" index="2" disallow="pedestrian" speed="13.89" length="89.75" shape="799.60,176.77 821.72,263.74"/>
    </edge>
    <edge id="-900" from="899" to="468" priority="-1">
        <lane id="-900_0" index="0" allow="pedestrian" speed="13.89" length="125.63" width="2.00" shape="725.13,82.72 610.32,133.70"/>
        <lane id="-900_1" index="1" disallow="pedestrian" speed="13.89" length="125.63" shape="724.08,80.34 609.26,131.33"/>
    </edge>
    <edge id="-910" from="909" to="468" priority="-1">
        <lane id="-910_0" index="0" allow="pedestrian" speed="13.89" length="80.33" width="2.00" shape="518.07,91.79 592.11,122.95"/>
        <lane id="-910_1" index="1" disallow="pedestrian" speed="13.89" length="80.33" shape="517.06,94.18 591.10,125.34"/>
        <lane id="-910_2" index="2" disallow="pedestrian" speed="13.89" length="80.33" shape="515.82,97.13 589.86,128.29"/>
    </edge>
    <edge id="-916" from="915" to="468" priority="-1">
        <lane id="-916_0" index="0" allow="pedestrian" speed="13.89" length="109.20" width="2.00" shape="606.14,11.83 603.78,121.00"/>
        <lane id="-916_1" index="1" disallow="pedestrian" speed="13.89" length="109.20" shape="603.54,11.77 601.18,120.95"/>
    </edge>
    <edge id="-917" from="583" to="137" priority="-1">
        <lane id="-917_0" index="0" allow="pedestrian" speed="13.89" length="85.40" width="2.00" shape="555.04,619.31 637.18,595.96"/>
        <lane id="-917_1" index="1" disallow="pedestrian" speed="13.89" length="85.40" shape="555.75,621.81 637.90,598.46"/>
    </edge>
    <edge id="-92" from="63" to="70" priority="-1">
        <lane id="-92_0" index="0" allow="pedestrian" speed="13.89" length="84.69" width="2.00" shape="498.82,410.31 578.65,382.01"/>
        <lane id="-92_1" index="1" disallow="pedestrian" speed="13.89" length="84.69" shape="499.69,412.76 579.52,384.46"/>
    </edge>
    <edge id="-929" from="928" to="137" priority="-1">
        <lane id="-929_0" index="0" allow="pedestrian" speed="13.89" length="70.41" width="2.00" shape="703.20,531.45 664.05,589.97"/>
        <lane id="-929_1" index="1" disallow="pedestrian" speed="13.89" length="70.41" shape="701.04,530.00 661.89,588.52"/>
        <lane id="-929_2" index="2" disallow="pedestrian" speed="13.89" length="70.41" shape="698.38,528.22 659.23,586.74"/>
    </edge>
    <edge id="-933" from="932" to="137" priority="-1">
        <lane id="-933_0" index="0" allow="pedestrian" speed="13.89" length="81.09" width="2.00" shape="689.48,677.65 651.22,606.15"/>
        <lane id="-933_1" index="1" disallow="pedestrian" speed="13.89" length="81.09" shape="691.77,676.42 653.52,604.93"/>
    </edge>
    <edge id="-96" from="95" to="70" priority="-1">
        <lane id="-96_0" index="0" allow="pedestrian" speed="13.89" length="104.46" width="2.00" shape="686.47,312.66 606.51,379.88"/>
        <lane id="-96_1" index="1" disallow="pedestrian" speed="13.89" length="104.46" shape="684.79,310.67 604.83,377.89"/>
        <lane id="-96_2" index="2" disallow="pedestrian" speed="13.89" length="104.46" shape="682.73,308.22 602.77,375.44"/>
    </edge>
    <edge id="1036" from="110" to="909" priority="-1">
        <lane id="1036_0" index="0" allow="pedestrian" speed="13.89" length="67.52" width="2.00" shape="446.15,67.89 509.31,91.74"/>
        <lane id="1036_1" index="1" disallow="pedestrian" speed="13.89" length="67.52" shape="445.23,70.32 508.40,94.17"/>
    </edge>
    <edge id="1040" from="110" to="1039" priority="-1">
        <lane id="1040_0" index="0" allow="pedestrian" speed="13.89" length="62.00" width="2.00" shape="429.90,57.04 448.23,-2.19"/>
        <lane id="1040_1" index="1" disallow="pedestrian" speed="13.89" length="62.00" shape="432.38,57.81 450.71,-1.42"/>
        <lane id="1040_2" index="2" disallow="pedestrian" speed="13.89" length="62.00" shape="435.44,58.76 453.77,-0.47"/>
    </edge>
    <edge id="1044" from="110" to="1043" priority="-1">
        <lane id="1044_0" index="0" allow="pedestrian" speed="13.89" length="89.94" width="2.00" shape="420.48,68.70 341.87,25.01"/>
        <lane id="1044_1" index="1" disallow="pedestrian" speed="13.89" length="89.94" shape="421.74,66.42 343.13,22.73"/>
        <lane id="1044_2" index="2" disallow="pedestrian" speed="13.89" length="89.94" shape="423.30,63.63 344.68,19.94"/>
    </edge>
    <edge id="108" from="70" to="107" priority="-1">
        <lane id="108_0" index="0" allow="pedestrian" speed="13.89" length="98.98" width="2.00" shape="599.06,394.31 585.72,492.39"/>
        <lane id="108_1" index="1" disallow="pedestrian" speed="13.89" length="98.98" shape="596.48,393.96 583.14,492.04"/>
        <lane id="108_2" index="2" disallow="pedestrian" speed="13.89" length="98.98" shape="593.31,393.53 579.97,491.61"/>
    </edge>
    <edge id="111" from="76" to="110" priority="-1">
        <lane id="111_0" index="0" allow="pedestrian" speed="13.89" length="119.08" width="2.00" shape="396.90,190.00 425.10,74.31"/>
        <lane id="111_1" index="1" disallow="pedestrian" speed="13.89" length="119.08" shape="399.43,190.62 427.63,74.93"/>
        <lane id="111_2" index="2" disallow="pedestrian" speed="13.89" length="119.08" shape="402.54,191.38 430.74,75.69"/>
    </edge>
    <edge id="113" from="84" to="107" priority="-1">
        <lane id="113_0" index="0" allow="pedestrian" speed="13.89" length="90.69" width="2.00" shape="482.20,523.47 567.81,493.53"/>
        <lane id="113_1" index="1" disallow="pedestrian" speed="13.89" length="90.69" shape="483.06,525.92 568.66,495.98"/>
        <lane id="113_2" index="2" disallow="pedestrian" speed="13.89" length="90.69" shape="484.12,528.94 569.72,499.00"/>
    </edge>
    <edge id="115" from="84" to="114" priority="-1">
        <lane id="115_0" index="0" allow="pedestrian" speed="13.89" length="96.49" width="2.00" shape="475.61,543.87 459.94,639.08"/>
        <lane id="115_1" index="1" disallow="pedestrian" speed="13.89" length="96.49" shape="473.04,543.45 457.38,638.66"/>
    </edge>
    <edge id="1151" from="592" to="14" priority="-1">
        <lane id="1151_0" index="0" allow="pedestrian" speed="13.89" length="115.84" width="2.00" shape="391.56,527.55 352.12,418.63"/>
        <lane id="1151_1" index="1" disallow="pedestrian" speed="13.89" length="115.84" shape="394.01,526.67 354.57,417.75"/>
    </edge>
    <edge id="122" from="95" to="121" priority="-1">
        <lane id="122_0" index="0" allow="pedestrian" speed="13.89" length="106.00" width="2.00" shape="698.25,312.02 721.59,415.42"/>
        <lane id="122_1" index="1" disallow="pedestrian" speed="13.89" length="106.00" shape="695.71,312.59 719.06,416.00"/>
    </edge>
    <edge id="1254" from="49" to="1043" priority="-1">
        <lane id="1254_0" index="0" allow="pedestrian" speed="13.89" length="104.59" width="2.00" shape="296.39,121.14 329.43,21.90"/>
        <lane id="1254_1" index="1" disallow="pedestrian" speed="13.89" length="104.59" shape="298.85,121.96 331.89,22.72"/>
    </edge>
    <edge id="132" from="95" to="131" priority="-1">
        <lane id="132_0" index="0" allow="pedestrian" speed="13.89" length="115.74" width="2.00" shape="697.76,293.68 811.69,273.28"/>
        <lane id="132_1" index="1" disallow="pedestrian" speed="13.89" length="115.74" shape="698.22,296.24 812.15,275.84"/>
    </edge>
    <edge id="134" from="95" to="133" priority="-1">
        <lane id="134_0" index="0" allow="pedestrian" speed="13.89" length="57.61" width="2.00" shape="681.90,297.23 636.87,261.29"/>
        <lane id="134_1" index="1" disallow="pedestrian" speed="13.89" length="57.61" shape="683.52,295.19 638.49,259.26"/>
    </edge>
    <edge id="1360" from="739" to="1359" priority="-1">
        <lane id="1360_0" index="0" allow="pedestrian" speed="13.89" length="95.05" width="2.00" shape="206.34,461.13 141.47,530.59"/>
        <lane id="1360_1" index="1" disallow="pedestrian" speed="13.89" length="95.05" shape="204.44,459.35 139.57,528.82"/>
        <lane id="1360_2" index="2" disallow="pedestrian" speed="13.89" length="95.05" shape="202.11,457.17 137.23,526.63"/>
    </edge>
    <edge id="1364" from="739" to="1363" priority="-1">
        <lane id="1364_0" index="0" allow="pedestrian" speed="13.89" length="77.39" width="2.00" shape="222.18,448.84 277.97,502.47"/>
        <lane id="1364_1" index="1" disallow="pedestrian" speed="13.89" length="77.39" shape="220.38,450.71 276.17,504.34"/>
        <lane id="1364_2" index="2" disallow="pedestrian" speed="13.89" length="77.39" shape="218.16,453.02 273.95,506.65"/>
    </edge>
    <edge id="138" from="107" to="137" priority="-1">
        <lane id="138_0" index="0" allow="pedestrian" speed="13.89" length="104.35" width="2.00" shape="588.01,499.72 650.31,583.42"/>
        <lane id="138_1" index="1" disallow="pedestrian" speed="13.89" length="104.35" shape="585.92,501.27 648.23,584.97"/>
        <lane id="138_2" index="2" disallow="pedestrian" speed="13.89" length="104.35" shape="583.35,503.18 645.66,586.88"/>
    </edge>
    <edge id="143" from="114" to="142" priority="-1">
        <lane id="143_0" index="0" allow="pedestrian" speed="13.89" length="68.89" width="2.00" shape="465.90,648.39 520.26,690.70"/>
        <lane id="143_1" index="1" disallow="pedestrian" speed="13.89" length="68.89" shape="464.30,650.44 518.67,692.75"/>
        <lane id="143_2" index="2" disallow="pedestrian" speed="13.89" length="68.89" shape="462.34,652.97 516.70,695.28"/>
    </edge>
    <edge id="1468" from="882" to="1467" priority="-1">
        <lane id="1468_0" index="0" allow="pedestrian" speed="13.89" length="92.10" width="2.00" shape="89.00,167.11 -0.91,147.15"/>
        <lane id="1468_1" index="1" disallow="pedestrian" speed="13.89" length="92.10" shape="89.56,164.57 -0.35,144.61"/>
    </edge>
    <edge id="147" from="114" to="146" priority="-1">
        <lane id="147_0" index="0" allow="pedestrian" speed="13.89" length="60.69" width="2.00" shape="445.31,663.66 395.34,698.09"/>
        <lane id="147_1" index="1" disallow="pedestrian" speed="13.89" length="60.69" shape="443.83,661.52 393.86,695.95"/>
        <lane id="147_2" index="2" disallow="pedestrian" speed="13.89" length="60.69" shape="442.02,658.88 392.05,693.32"/>
    </edge>
    <edge id="1470" from="882" to="1469" priority="-1">
        <lane id="1470_0" index="0" allow="pedestrian" speed="13.89" length="114.49" width="2.00" shape="106.14,168.59 117.01,282.56"/>
        <lane id="1470_1" index="1" disallow="pedestrian" speed="13.89" length="114.49" shape="103.55,168.83 114.42,282.80"/>
        <lane id="1470_2" index="2" disallow="pedestrian" speed="13.89" length="114.49" shape="100.36,169.14 111.23,283.11"/>
    </edge>
    <edge id="1471" from="274" to="928" priority="-1">
        <lane id="1471_0" index="0" allow="pedestrian" speed="13.89" length="72.08" width="2.00" shape="770.65,488.15 709.15,525.74"/>
        <lane id="1471_1" index="1" disallow="pedestrian" speed="13.89" length="72.08" shape="769.30,485.94 707.80,523.52"/>
    </edge>
    <edge id="1473" from="274" to="1472" priority="-1">
        <lane id="1473_0" index="0" allow="pedestrian" speed="13.89" length="74.25" width="2.00" shape="790.46,477.93 862.85,494.41"/>
        <lane id="1473_1" index="1" disallow="pedestrian" speed="13.89" length="74.25" shape="789.88,480.46 862.28,496.95"/>
    </edge>
    <edge id="15" from="1" to="14" priority="-1">
        <lane id="15_0" index="0" allow="pedestrian" speed="13.89" length="79.12" width="2.00" shape="290.97,348.38 350.99,399.94"/>
        <lane id="15_1" index="1" disallow="pedestrian" speed="13.89" length="79.12" shape="289.28,350.35 349.29,401.91"/>
        <lane id="15_2" index="2" disallow="pedestrian" speed="13.89" length="79.12" shape="287.19,352.78 347.21,404.34"/>
    </edge>
    <edge id="155" from="114" to="154" priority="-1">
        <lane id="155_0" index="0" allow="pedestrian" speed="13.89" length="70.22" width="2.00" shape="436.70,647.69 374.75,614.63"/>
        <lane id="155_1" index="1" disallow="pedestrian" speed="13.89" length="70.22" shape="437.92,645.40 375.97,612.34"/>
        <lane id="155_2" index="2" disallow="pedestrian" speed="13.89" length="70.22" shape="439.43,642.57 377.48,609.51"/>
    </edge>
    <edge id="1565" from="274" to="1564" priority="-1">
        <lane id="1565_0" index="0" allow="pedestrian" speed="13.89" length="114.83" width="2.00" shape="785.63,488.74 797.24,602.98"/>
        <lane id="1565_1" index="1" disallow="pedestrian" speed="13.89" length="114.83" shape="783.04,489.00 794.66,603.24"/>
        <lane id="1565_2" index="2" disallow="pedestrian" speed="13.89" length="114.83" shape="779.86,489.33 791.47,603.57"/>
    </edge>
    <edge id="1573" from="886" to="1572" priority="-1">
        <lane id="1573_0" index="0" allow="pedestrian" speed="13.89" length="66.48" width="2.00" shape="963.85,359.63 1026.27,382.51"/>
        <lane id="1573_1" index="1" disallow="pedestrian" speed="13.89" length="66.48" shape="962.96,362.07 1025.37,384.95"/>
        <lane id="1573_2" index="2" disallow="pedestrian" speed="13.89" length="66.48" shape="961.85,365.08 1024.27,387.96"/>
    </edge>
    <edge id="1575" from="886" to="1574" priority="-1">
        <lane id="1575_0" index="0" allow="pedestrian" speed="13.89" length="104.14" width="2.00" shape="956.14,350.41 1022.37,270.04"/>
        <lane id="1575_1" index="1" disallow="pedestrian" speed="13.89" length="104.14" shape="958.15,352.07 1024.38,271.69"/>
    </edge>
    <edge id="260" from="4" to="259" priority="-1">
        <lane id="260_0" index="0" allow="pedestrian" speed="13.89" length="100.43" width="2.00" shape="203.47,331.05 131.65,401.25"/>
        <lane id="260_1" index="1" disallow="pedestrian" speed="13.89" length="100.43" shape="201.66,329.19 129.84,399.39"/>
        <lane id="260_2" index="2" disallow="pedestrian" speed="13.89" length="100.43" shape="199.42,326.91 127.60,397.10"/>
    </edge>
    <edge id="271" from="41" to="270" priority="-1">
        <lane id="271_0" index="0" allow="pedestrian" speed="13.89" length="92.65" width="2.00" shape="211.54,227.44 185.27,138.59"/>
        <lane id="271_1" index="1" disallow="pedestrian" speed="13.89" length="92.65" shape="214.03,226.70 187.77,137.85"/>
        <lane id="271_2" index="2" disallow="pedestrian" speed="13.89" length="92.65" shape="217.10,225.79 190.84,136.94"/>
    </edge>
    <edge id="275" from="121" to="274" priority="-1">
        <lane id="275_0" index="0" allow="pedestrian" speed="13.89" length="61.19" width="2.00" shape="729.07,428.22 773.67,470.12"/>
        <lane id="275_1" index="1" disallow="pedestrian" speed="13.89" length="61.19" shape="727.29,430.11 771.89,472.01"/>
    </edge>
    <edge id="3" from="1" to="2" priority="-1">
        <lane id="3_0" index="0" allow="pedestrian" speed="13.89" length="77.19" width="2.00" shape="279.85,358.38 263.76,433.87"/>
        <lane id="3_1" index="1" disallow="pedestrian" speed="13.89" length="77.19" shape="277.31,357.84 261.21,433.33"/>
        <lane id="3_2" index="2" disallow="pedestrian" speed="13.89" length="77.19" shape="274.18,357.17 258.08,432.66"/>
    </edge>
    <edge id="321" from="121" to="320" priority="-1">
        <lane id="321_0" index="0" allow="pedestrian" speed="13.89" length="85.83" width="2.00" shape="725.69,416.87 801.61,376.84"/>
        <lane id="321_1" index="1" disallow="pedestrian" speed="13.89" length="85.83" shape="726.90,419.17 802.82,379.14"/>
    </edge>
    <edge id="35" from="1" to="34" priority="-1">
        <lane id="35_0" index="0" allow="pedestrian" speed="13.89" length="92.92" width="2.00" shape="276.16,334.37 321.75,253.40"/>
        <lane id="35_1" index="1" disallow="pedestrian" speed="13.89" length="92.92" shape="278.43,335.65 324.02,254.68"/>
    </edge>
    <edge id="42" from="34" to="41" priority="-1">
        <lane id="42_0" index="0" allow="pedestrian" speed="13.89" length="89.27" width="2.00" shape="315.39,249.37 226.79,238.44"/>
        <lane id="42_1" index="1" disallow="pedestrian" speed="13.89" length="89.27" shape="315.71,246.79 227.11,235.86"/>
    </edge>
    <edge id="427" from="133" to="426" priority="-1">
        <lane id="427_0" index="0" allow="pedestrian" speed="13.89" length="115.85" width="2.00" shape="638.28,237.93 721.29,157.12"/>
        <lane id="427_1" index="1" disallow="pedestrian" speed="13.89" length="115.85" shape="640.09,239.79 723.10,158.98"/>
    </edge>
    <edge id="46" from="34" to="45" priority="-1">
        <lane id="46_0" index="0" allow="pedestrian" speed="13.89" length="98.47" width="2.00" shape="343.44,247.27 423.80,304.16"/>
        <lane id="46_1" index="1" disallow="pedestrian" speed="13.89" length="98.47" shape="341.94,249.39 422.30,306.29"/>
        <lane id="46_2" index="2" disallow="pedestrian" speed="13.89" length="98.47" shape="340.09,252.00 420.45,308.90"/>
    </edge>
    <edge id="469" from="133" to="468" priority="-1">
        <lane id="469_0" index="0" allow="pedestrian" speed="13.89" length="99.99" width="2.00" shape="623.46,239.95 597.48,143.39"/>
        <lane id="469_1" index="1" disallow="pedestrian" speed="13.89" length="99.99" shape="625.97,239.28 599.99,142.72"/>
    </edge>
    <edge id="5" from="1" to="4" priority="-1">
        <lane id="5_0" index="0" allow="pedestrian" speed="13.89" length="59.07" width="2.00" shape="264.37,345.93 207.48,330.03"/>
        <lane id="5_1" index="1" disallow="pedestrian" speed="13.89" length="59.07" shape="265.07,343.42 208.18,327.52"/>
    </edge>
    <edge id="50" from="34" to="49" priority="-1">
        <lane id="50_0" index="0" allow="pedestrian" speed="13.89" length="104.50" width="2.00" shape="319.38,234.92 292.76,133.86"/>
        <lane id="50_1" index="1" disallow="pedestrian" speed="13.89" length="104.50" shape="321.89,234.25 295.28,133.20"/>
        <lane id="50_2" index="2" disallow="pedestrian" speed="13.89" length="104.50" shape="324.98,233.44 298.37,132.38"/>
    </edge>
    <edge id="52" from="4" to="41" priority="-1">
        <lane id="52_0" index="0" allow="pedestrian" speed="13.89" length="73.04" width="2.00" shape="198.55,313.03 214.84,241.83"/>
        <lane id="52_1" index="1" disallow="pedestrian" speed="13.89" length="73.04" shape="201.08,313.61 217.37,242.40"/>
    </edge>
    <edge id="54" from="14" to="45" priority="-1">
        <lane id="54_0" index="0" allow="pedestrian" speed="13.89" length="97.55" width="2.00" shape="355.16,399.51 414.47,322.06"/>
        <lane id="54_1" index="1" disallow="pedestrian" speed="13.89" length="97.55" shape="357.23,401.09 416.54,323.64"/>
        <lane id="54_2" index="2" disallow="pedestrian" speed="13.89" length="97.55" shape="359.77,403.03 419.08,325.59"/>
    </edge>
    <edge id="576" from="142" to="575" priority="-1">
        <lane id="576_0" index="0" allow="pedestrian" speed="13.89" length="86.05" width="2.00" shape="532.70,711.46 547.85,796.17"/>
        <lane id="576_1" index="1" disallow="pedestrian" speed="13.89" length="86.05" shape="530.14,711.92 545.29,796.62"/>
        <lane id="576_2" index="2" disallow="pedestrian" speed="13.89" length="86.05" shape="526.99,712.48 542.14,797.19"/>
    </edge>
    <edge id="578" from="142" to="577" priority="-1">
        <lane id="578_0" index="0" allow="pedestrian" speed="13.89" length="86.46" width="2.00" shape="517.73,712.06 447.47,762.44"/>
        <lane id="578_1" index="1" disallow="pedestrian" speed="13.89" length="86.46" shape="516.22,709.95 445.95,760.33"/>
    </edge>
    <edge id="58" from="45" to="57" priority="-1">
        <lane id="58_0" index="0" allow="pedestrian" speed="13.89" length="78.15" width="2.00" shape="435.56,307.36 503.66,269.02"/>
        <lane id="58_1" index="1" disallow="pedestrian" speed="13.89" length="78.15" shape="436.83,309.62 504.94,271.29"/>
    </edge>
    <edge id="584" from="142" to="583" priority="-1">
        <lane id="584_0" index="0" allow="pedestrian" speed="13.89" length="69.20" width="2.00" shape="524.11,689.63 548.83,624.99"/>
        <lane id="584_1" index="1" disallow="pedestrian" speed="13.89" length="69.20" shape="526.53,690.56 551.26,625.92"/>
    </edge>
    <edge id="591" from="154" to="590" priority="-1">
        <lane id="591_0" index="0" allow="pedestrian" speed="13.89" length="104.29" width="2.00" shape="368.19,619.11 309.28,705.16"/>
        <lane id="591_1" index="1" disallow="pedestrian" speed="13.89" length="104.29" shape="366.05,617.64 307.13,703.69"/>
        <lane id="591_2" index="2" disallow="pedestrian" speed="13.89" length="104.29" shape="363.41,615.83 304.49,701.88"/>
    </edge>
    <edge id="593" from="154" to="592" priority="-1">
        <lane id="593_0" index="0" allow="pedestrian" speed="13.89" length="68.66" width="2.00" shape="365.51,594.62 391.49,531.07"/>
        <lane id="593_1" index="1" disallow="pedestrian" speed="13.89" length="68.66" shape="367.92,595.61 393.90,532.05"/>
        <lane id="593_2" index="2" disallow="pedestrian" speed="13.89" length="68.66" shape="370.88,596.82 396.86,533.26"/>
    </edge>
    <edge id="595" from="154" to="594" priority="-1">
        <lane id="595_0" index="0" allow="pedestrian" speed="13.89" length="99.33" width="2.00" shape="357.11,609.03 259.09,592.94"/>
        <lane id="595_1" index="1" disallow="pedestrian" speed="13.89" length="99.33" shape="357.53,606.47 259.51,590.38"/>
        <lane id="595_2" index="2" disallow="pedestrian" speed="13.89" length="99.33" shape="358.05,603.31 260.03,587.22"/>
    </edge>
    <edge id="64" from="45" to="63" priority="-1">
        <lane id="64_0" index="0" allow="pedestrian" speed="13.89" length="103.53" width="2.00" shape="440.21,321.54 495.43,409.13"/>
        <lane id="64_1" index="1" disallow="pedestrian" speed="13.89" length="103.53" shape="438.02,322.93 493.23,410.51"/>
        <lane id="64_2" index="2" disallow="pedestrian" speed="13.89" length="103.53" shape="435.31,324.64 490.52,412.22"/>
    </edge>
    <edge id="700" from="259" to="699" priority="-1">
        <lane id="700_0" index="0" allow="pedestrian" speed="13.89" length="63.01" width="2.00" shape="113.12,412.80 61.41,448.81"/>
        <lane id="700_1" index="1" disallow="pedestrian" speed="13.89" length="63.01" shape="111.63,410.67 59.92,446.67"/>
    </edge>
    <edge id="704" from="259" to="703" priority="-1">
        <lane id="704_0" index="0" allow="pedestrian" speed="13.89" length="68.09" width="2.00" shape="106.56,393.24 86.03,328.31"/>
        <lane id="704_1" index="1" disallow="pedestrian" speed="13.89" length="68.09" shape="109.04,392.45 88.51,327.53"/>
        <lane id="704_2" index="2" disallow="pedestrian" speed="13.89" length="68.09" shape="112.09,391.49 91.56,326.56"/>
    </edge>
    <edge id="71" from="57" to="70" priority="-1">
        <lane id="71_0" index="0" allow="pedestrian" speed="13.89" length="118.85" width="2.00" shape="526.58,271.23 594.00,369.11"/>
        <lane id="71_1" index="1" disallow="pedestrian" speed="13.89" length="118.85" shape="524.44,272.70 591.85,370.59"/>
        <lane id="71_2" index="2" disallow="pedestrian" speed="13.89" length="118.85" shape="521.80,274.52 589.22,372.40"/>
    </edge>
    <edge id="73" from="57" to="72" priority="-1">
        <lane id="73_0" index="0" allow="pedestrian" speed="13.89" length="100.91" width="2.00" shape="511.48,256.37 517.69,155.65"/>
        <lane id="73_1" index="1" disallow="pedestrian" speed="13.89" length="100.91" shape="514.07,256.53 520.28,155.81"/>
    </edge>
    <edge id="740" from="259" to="739" priority="-1">
        <lane id="740_0" index="0" allow="pedestrian" speed="13.89" length="77.85" width="2.00" shape="131.37,406.03 201.99,438.80"/>
        <lane id="740_1" index="1" disallow="pedestrian" speed="13.89" length="77.85" shape="130.28,408.39 200.90,441.15"/>
    </edge>
    <edge id="77" from="57" to="76" priority="-1">
        <lane id="77_0" index="0" allow="pedestrian" speed="13.89" length="113.44" width="2.00" shape="503.60,265.14 408.09,203.92"/>
        <lane id="77_1" index="1" disallow="pedestrian" speed="13.89" length="113.44" shape="505.00,262.95 409.49,201.74"/>
    </edge>
    <edge id="843" from="270" to="49" priority="-1">
        <lane id="843_0" index="0" allow="pedestrian" speed="13.89" length="91.12" width="2.00" shape="198.75,123.69 289.87,123.27"/>
        <lane id="843_1" index="1" disallow="pedestrian" speed="13.89" length="91.12" shape="198.76,126.29 289.88,125.87"/>
    </edge>
    <edge id="849" from="270" to="848" priority="-1">
        <lane id="849_0" index="0" allow="pedestrian" speed="13.89" length="101.85" width="2.00" shape="177.73,121.48 127.87,32.67"/>
        <lane id="849_1" index="1" disallow="pedestrian" speed="13.89" length="101.85" shape="180.00,120.21 130.13,31.40"/>
        <lane id="849_2" index="2" disallow="pedestrian" speed="13.89" length="101.85" shape="182.79,118.64 132.92,29.83"/>
    </edge>
    <edge id="85" from="63" to="84" priority="-1">
        <lane id="85_0" index="0" allow="pedestrian" speed="13.89" length="96.16" width="2.00" shape="494.62,426.12 479.31,521.05"/>
        <lane id="85_1" index="1" disallow="pedestrian" speed="13.89" length="96.16" shape="492.06,425.70 476.75,520.64"/>
    </edge>
    <edge id="883" from="270" to="882" priority="-1">
        <lane id="883_0" index="0" allow="pedestrian" speed="13.89" length="78.40" width="2.00" shape="180.70,136.15 108.01,165.51"/>
        <lane id="883_1" index="1" disallow="pedestrian" speed="13.89" length="78.40" shape="179.73,133.74 107.03,163.10"/>
    </edge>
    <edge id="885" from="320" to="131" priority="-1">
        <lane id="885_0" index="0" allow="pedestrian" speed="13.89" length="76.52" width="2.00" shape="810.51,363.40 817.73,287.23"/>
        <lane id="885_1" index="1" disallow="pedestrian" speed="13.89" length="76.52" shape="813.09,363.65 820.32,287.47"/>
    </edge>
    <edge id="887" from="320" to="886" priority="-1">
        <lane id="887_0" index="0" allow="pedestrian" speed="13.89" length="128.37" width="2.00" shape="821.76,367.10 949.62,355.63"/>
        <lane id="887_1" index="1" disallow="pedestrian" speed="13.89" length="128.37" shape="821.99,369.69 949.85,358.22"/>
        <lane id="887_2" index="2" disallow="pedestrian" speed="13.89" length="128.37" shape="822.27,372.88 950.13,361.41"/>
    </edge>
    <edge id="891" from="131" to="890" priority="-1">
        <lane id="891_0" index="0" allow="pedestrian" speed="13.89" length="62.34" width="2.00" shape="830.98,263.50 879.00,223.74"/>
        <lane id="891_1" index="1" disallow="pedestrian" speed="13.89" length="62.34" shape="832.64,265.50 880.66,225.75"/>
    </edge>
    <edge id="893" from="131" to="892" priority="-1">
        <lane id="893_0" index="0" allow="pedestrian" speed="13.89" length="89.75" width="2.00" shape="813.00,265.96 790.88,178.98"/>
        <lane id="893_1" index="1" disallow="pedestrian" speed="13.89" length="89.75" shape="815.52,265.32 793.40,178.34"/>
        <lane id="893_2" index="2" disallow="pedestrian" speed="13.89" length="89.75" shape="818.62,264.53 796.50,177.55"/>
    </edge>
    <edge id="900" from="468" to="899" priority="-1">
        <lane id="900_0" index="0" allow="pedestrian" speed="13.89" length="125.63" width="2.00" shape="606.91,126.03 721.73,75.04"/>
        <lane id="900_1" index="1" disallow="pedestrian" speed="13.89" length="125.63" shape="607.96,128.40 722.78,77.42"/>
    </edge>
    <edge id="910" from="468" to="909" priority="-1">
        <lane id="910_0" index="0" allow="pedestrian" speed="13.89" length="80.33" width="2.00" shape="586.37,136.59 512.32,105.43"/>
        <lane id="910_1" index="1" disallow="pedestrian" speed="13.89" length="80.33" shape="587.38,134.19 513.33,103.03"/>
        <lane id="910_2" index="2" disallow="pedestrian" speed="13.89" length="80.33" shape="588.62,131.24 514.57,100.08"/>
    </edge>
    <edge id="916" from="468" to="915" priority="-1">
        <lane id="916_0" index="0" allow="pedestrian" speed="13.89" length="109.20" width="2.00" shape="595.38,120.82 597.74,11.65"/>
        <lane id="916_1" index="1" disallow="pedestrian" speed="13.89" length="109.20" shape="597.98,120.88 600.34,11.71"/>
    </edge>
    <edge id="917" from="137" to="583" priority="-1">
        <lane id="917_0" index="0" allow="pedestrian" speed="13.89" length="85.40" width="2.00" shape="639.48,604.04 557.33,627.39"/>
        <lane id="917_1" index="1" disallow="pedestrian" speed="13.89" length="85.40" shape="638.77,601.54 556.62,624.89"/>
    </edge>
    <edge id="92" from="70" to="63" priority="-1">
        <lane id="92_0" index="0" allow="pedestrian" speed="13.89" length="84.69" width="2.00" shape="581.46,389.93 501.63,418.22"/>
        <lane id="92_1" index="1" disallow="pedestrian" speed="13.89" length="84.69" shape="580.59,387.48 500.76,415.77"/>
    </edge>
    <edge id="929" from="137" to="928" priority="-1">
        <lane id="929_0" index="0" allow="pedestrian" speed="13.89" length="70.41" width="2.00" shape="654.41,583.52 693.56,525.00"/>
        <lane id="929_1" index="1" disallow="pedestrian" speed="13.89" length="70.41" shape="656.57,584.97 695.73,526.44"/>
    </edge>
    <edge id="933" from="137" to="932" priority="-1">
        <lane id="933_0" index="0" allow="pedestrian" speed="13.89" length="81.09" width="2.00" shape="658.63,602.19 696.88,673.69"/>
        <lane id="933_1" index="1" disallow="pedestrian" speed="13.89" length="81.09" shape="656.34,603.42 694.59,674.92"/>
    </edge>
    <edge id="96" from="70" to="95" priority="-1">
        <lane id="96_0" index="0" allow="pedestrian" speed="13.89" length="104.46" width="2.00" shape="599.04,371.00 679.00,303.78"/>
        <lane id="96_1" index="1" disallow="pedestrian" speed="13.89" length="104.46" shape="600.71,372.99 680.68,305.77"/>
    </edge>

    <tlLogic id="1" type="static" programID="0" offset="0">
        <phase duration="33" state="rrrgGGgrrrrgGgGrGr"/>
        <phase duration="5"  state="rrrgGGgrrrrgGgrrrr"/>
        <phase duration="3"  state="rrryyygrrrryygrrrr"/>
        <phase duration="6"  state="rrrrrrGrrrrrrGrrrr"/>
        <phase duration="3"  state="rrrrrryrrrrrryrrrr"/>
        <phase duration="32" state="gGgrrrrgGGgrrrrGrG"/>
        <phase duration="5"  state="gGgrrrrgGGgrrrrrrr"/>
        <phase duration="3"  state="yyyrrrryyyyrrrrrrr"/>
    </tlLogic>
    <tlLogic id="107" type="static" programID="0" offset="0">
        <phase duration="37" state="gGGGGgrrrrrG"/>
        <phase duration="5"  state="gGGGGgrrrrrr"/>
        <phase duration="3"  state="yyyyyyrrrrrr"/>
        <phase duration="37" state="rrrrrrgggGGr"/>
        <phase duration="5"  state="rrrrrrgggrrr"/>
        <phase duration="3"  state="rrrrrryyyrrr"/>
    </tlLogic>
    <tlLogic id="110" type="static" programID="0" offset="0">
        <phase duration="37" state="rrrrgGGgrrrgGGgGrGr"/>
        <phase duration="5"  state="rrrrgGGgrrrgGGgrrrr"/>
        <phase duration="3"  state="rrrryyyyrrryyyyrrrr"/>
        <phase duration="37" state="gGGgrrrrgGgrrrrrGrG"/>
        <phase duration="5"  state="gGGgrrrrgGgrrrrrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="114" type="static" programID="0" offset="0">
        <phase duration="37" state="gGGgrrrgGGgrrrrrGrG"/>
        <phase duration="5"  state="gGGgrrrgGGgrrrrrrrr"/>
        <phase duration="3"  state="yyyyrrryyyyrrrrrrrr"/>
        <phase duration="37" state="rrrrgGgrrrrgGGgGrGr"/>
        <phase duration="5"  state="rrrrgGgrrrrgGGgrrrr"/>
        <phase duration="3"  state="rrrryyyrrrryyyyrrrr"/>
    </tlLogic>
    <tlLogic id="131" type="static" programID="0" offset="0">
        <phase duration="33" state="rrrrgGgrrrgGGgGrGr"/>
        <phase duration="5"  state="rrrrgGgrrrgGGgrrrr"/>
        <phase duration="3"  state="rrrryygrrryyygrrrr"/>
        <phase duration="6"  state="rrrrrrGrrrrrrGrrrr"/>
        <phase duration="3"  state="rrrrrryrrrrrryrrrr"/>
        <phase duration="32" state="gGGgrrrgGgrrrrrGrG"/>
        <phase duration="5"  state="gGGgrrrgGgrrrrrrrr"/>
        <phase duration="3"  state="yyyyrrryyyrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="133" type="static" programID="0" offset="0">
        <phase duration="37" state="GgrrgGrGr"/>
        <phase duration="5"  state="GgrrgGrrr"/>
        <phase duration="3"  state="yyrryyrrr"/>
        <phase duration="37" state="rrggrrGrG"/>
        <phase duration="5"  state="rrggrrrrr"/>
        <phase duration="3"  state="rryyrrrrr"/>
    </tlLogic>
    <tlLogic id="137" type="static" programID="0" offset="0">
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
    <tlLogic id="142" type="static" programID="0" offset="0">
        <phase duration="23" state="gGgrrrgGGgrrrrrrG"/>
        <phase duration="5"  state="gGgrrrgGGgrrrrrrr"/>
        <phase duration="3"  state="yygrrrgyygrrrrrrr"/>
        <phase duration="6"  state="rrGrrrgrrGrrrrrrr"/>
        <phase duration="3"  state="rryrrryrryrrrrrrr"/>
        <phase duration="23" state="rrrGGgrrrrgGgrrGr"/>
        <phase duration="5"  state="rrrGGgrrrrgGgrrrr"/>
        <phase duration="3"  state="rrryygrrrryygrrrr"/>
        <phase duration="6"  state="rrrrrGrrrrrrGrrrr"/>
        <phase duration="3"  state="rrrrryrrrrrryrrrr"/>
        <phase duration="5"  state="rrrrrrrrrrrrrGGGG"/>
        <phase duration="5"  state="rrrrrrrrrrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="154" type="static" programID="0" offset="0">
        <phase duration="37" state="gGGgrrrrgGgrrrrrGrG"/>
        <phase duration="5"  state="gGGgrrrrgGgrrrrrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyrrrrrrrr"/>
        <phase duration="37" state="rrrrgGGgrrrgGGgGrGr"/>
        <phase duration="5"  state="rrrrgGGgrrrgGGgrrrr"/>
        <phase duration="3"  state="rrrryyyyrrryyyyrrrr"/>
    </tlLogic>
    <tlLogic id="259" type="static" programID="0" offset="0">
        <phase duration="33" state="rrrrgGgrrrgGGgGrGr"/>
        <phase duration="5"  state="rrrrgGgrrrgGGgrrrr"/>
        <phase duration="3"  state="rrrryygrrryyygrrrr"/>
        <phase duration="6"  state="rrrrrrGrrrrrrGrrrr"/>
        <phase duration="3"  state="rrrrrryrrrrrryrrrr"/>
        <phase duration="32" state="gGGgrrrgGgrrrrrGrG"/>
        <phase duration="5"  state="gGGgrrrgGgrrrrrrrr"/>
        <phase duration="3"  state="yyyyrrryyyrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="270" type="static" programID="0" offset="0">
        <phase duration="33" state="gGGgrrrgGgrrrrGrG"/>
        <phase duration="5"  state="gGGgrrrgGgrrrrrrr"/>
        <phase duration="3"  state="yyyyrrryyyrrrrrrr"/>
        <phase duration="32" state="rrrrgGgrrrgGgGrGr"/>
        <phase duration="5"  state="rrrrgGgrrrgGgrrrr"/>
        <phase duration="3"  state="rrrryygrrryygrrrr"/>
        <phase duration="6"  state="rrrrrrGrrrrrGrrrr"/>
        <phase duration="3"  state="rrrrrryrrrrryrrrr"/>
    </tlLogic>
    <tlLogic id="34" type="static" programID="0" offset="0">
        <phase duration="28" state="gGgrrrrGGGgrrrrrrG"/>
        <phase duration="5"  state="gGgrrrrGGGgrrrrrrr"/>
        <phase duration="3"  state="yyyrrrryyyyrrrrrrr"/>
        <phase duration="27" state="rrrGGGgrrrrgGgrrGr"/>
        <phase duration="5"  state="rrrGGGgrrrrgGgrrrr"/>
        <phase duration="3"  state="rrryyygrrrryygrrrr"/>
        <phase duration="6"  state="rrrrrrGrrrrrrGrrrr"/>
        <phase duration="3"  state="rrrrrryrrrrrryrrrr"/>
        <phase duration="5"  state="rrrrrrrrrrrrrrGGGG"/>
        <phase duration="5"  state="rrrrrrrrrrrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="45" type="static" programID="0" offset="0">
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
    <tlLogic id="468" type="static" programID="0" offset="0">
        <phase duration="33" state="gGgrrrgGGgrrrrGrG"/>
        <phase duration="5"  state="gGgrrrgGGgrrrrrrr"/>
        <phase duration="3"  state="yyyrrryyyyrrrrrrr"/>
        <phase duration="32" state="rrrgGgrrrrgGgGrGr"/>
        <phase duration="5"  state="rrrgGgrrrrgGgrrrr"/>
        <phase duration="3"  state="rrryygrrrryygrrrr"/>
        <phase duration="6"  state="rrrrrGrrrrrrGrrrr"/>
        <phase duration="3"  state="rrrrryrrrrrryrrrr"/>
    </tlLogic>
    <tlLogic id="49" type="static" programID="0" offset="0">
        <phase duration="37" state="gGGGgrrrrG"/>
        <phase duration="5"  state="gGGGgrrrrr"/>
        <phase duration="3"  state="yyyyyrrrrr"/>
        <phase duration="37" state="rrrrrggGGr"/>
        <phase duration="5"  state="rrrrrggrrr"/>
        <phase duration="3"  state="rrrrryyrrr"/>
    </tlLogic>
    <tlLogic id="57" type="static" programID="0" offset="0">
        <phase duration="24" state="GGGGGggrrrrrrrrrr"/>
        <phase duration="3"  state="yyyGGggrrrrrrrrrr"/>
        <phase duration="6"  state="rrrGGGGrrrrrrrrrr"/>
        <phase duration="3"  state="rrryyyyrrrrrrrrrr"/>
        <phase duration="19" state="rrrrrrrrrrgGgGrGr"/>
        <phase duration="5"  state="rrrrrrrrrrgGgrrrr"/>
        <phase duration="3"  state="rrrrrrrrrryyyrrrr"/>
        <phase duration="19" state="rrrrrrrgGgrrrrGrG"/>
        <phase duration="5"  state="rrrrrrrgGgrrrrrrr"/>
        <phase duration="3"  state="rrrrrrryyyrrrrrrr"/>
    </tlLogic>
    <tlLogic id="70" type="static" programID="0" offset="0">
        <phase duration="13" state="GGgrrrrrrrrrrrrGrr"/>
        <phase duration="5"  state="GGgrrrrrrrrrrrrrrr"/>
        <phase duration="3"  state="yyyrrrrrrrrrrrrrrr"/>
        <phase duration="15" state="rrrrrrrrrrgGGGrrGr"/>
        <phase duration="5"  state="rrrrrrrrrrgGGGrrrr"/>
        <phase duration="3"  state="rrrrrrrrrryyyyrrrr"/>
        <phase duration="15" state="rrrgGGgrrrrrrrGrGr"/>
        <phase duration="5"  state="rrrgGGgrrrrrrrrrrr"/>
        <phase duration="3"  state="rrryyyyrrrrrrrrrrr"/>
        <phase duration="15" state="rrrrrrrgGgrrrrrGrG"/>
        <phase duration="5"  state="rrrrrrrgGgrrrrrrrr"/>
        <phase duration="3"  state="rrrrrrryyyrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="84" type="static" programID="0" offset="0">
        <phase duration="33" state="rrgGGgGrr"/>
        <phase duration="5"  state="rrgGGgrrr"/>
        <phase duration="3"  state="rryyGgrrr"/>
        <phase duration="6"  state="rrrrGGrrr"/>
        <phase duration="3"  state="rrrryyrrr"/>
        <phase duration="32" state="ggrrrrrGG"/>
        <phase duration="5"  state="ggrrrrrrr"/>
        <phase duration="3"  state="yyrrrrrrr"/>
    </tlLogic>
    <tlLogic id="882" type="static" programID="0" offset="0">
        <phase duration="37" state="rrgGGGgGrr"/>
        <phase duration="5"  state="rrgGGGgrrr"/>
        <phase duration="3"  state="rryyyyyrrr"/>
        <phase duration="37" state="ggrrrrrrGG"/>
        <phase duration="5"  state="ggrrrrrrrr"/>
        <phase duration="3"  state="yyrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="95" type="static" programID="0" offset="0">
        <phase duration="37" state="rrrgGGgrrrgGgGrGr"/>
        <phase duration="5"  state="rrrgGGgrrrgGgrrrr"/>
        <phase duration="3"  state="rrryyyyrrryyyrrrr"/>
        <phase duration="37" state="gGgrrrrgGgrrrrGrG"/>
        <phase duration="5"  state="gGgrrrrgGgrrrrrrr"/>
        <phase duration="3"  state="yyyrrrryyyrrrrrrr"/>
    </tlLogic>

    <junction id="1" type="traffic_light" x="275.22" y="344.60" incLanes="-15_0 -15_1 -35_0 -35_1 -35_2 -5_0 -5_1 -5_2 -3_0 -3_1 -3_2 :1_w1_0 :1_w2_0 :1_w3_0 :1_w0_0" intLanes=":1_14_0 :1_1_0 :1_15_0 :1_16_0 :1_4_0 :1_4_1 :1_17_0 :1_18_0 :1_8_0 :1_8_1 :1_19_0 :1_20_0 :1_12_0 :1_21_0 :1_c0_0 :1_c1_0 :1_c2_0 :1_c3_0" shape="282.76,357.94 291.62,347.62 289.91,346.06 288.59,344.66 287.65,343.40 287.10,342.30 286.92,341.35 287.14,340.55 275.29,333.88 274.02,334.65 272.92,334.73 271.51,334.62 269.79,334.30 267.76,333.79 264.10,346.89 264.99,348.04 265.14,349.21 265.09,350.77 264.84,352.73 264.40,355.09 280.83,358.59 281.23,357.65 281.52,357.45 281.87,357.43 282.29,357.59">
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
    <junction id="1039" type="dead_end" x="455.30" y="0.00" incLanes="1040_0 1040_1 1040_2" intLanes="" shape="455.30,0.00 447.28,-2.48 455.30,0.00"/>
    <junction id="1043" type="priority_stop" x="336.61" y="13.62" incLanes="1044_0 1044_1 1044_2 1254_0 1254_1 :1043_w1_0" intLanes=":1043_0_0 :1043_0_1 :1043_2_0 :1043_c0_0" shape="341.38,25.88 347.99,13.99 343.46,11.99 339.45,11.30 335.94,11.91 332.95,13.83 330.46,17.05 328.48,21.59">
        <request index="0" response="0000" foes="1000" cont="0"/>
        <request index="1" response="0000" foes="1000" cont="0"/>
        <request index="2" response="1000" foes="1000" cont="0"/>
        <request index="3" response="0011" foes="0111" cont="0"/>
    </junction>
    <junction id="107" type="traffic_light" x="577.49" y="497.98" incLanes="-138_0 -138_1 -138_2 108_0 108_1 108_2 113_0 113_1 113_2 :107_w1_0 :107_w2_0 :107_w0_0" intLanes=":107_9_0 :107_10_0 :107_10_1 :107_11_0 :107_11_1 :107_12_0 :107_13_0 :107_13_1 :107_14_0 :107_c0_0 :107_c1_0 :107_c2_0" shape="575.33,509.15 588.81,499.12 587.24,496.94 586.81,496.07 586.59,495.14 586.56,494.01 586.71,492.53 570.06,490.26 569.69,491.18 569.31,491.59 568.82,491.96 568.21,492.29 567.47,492.58 573.02,508.44 573.91,508.30 574.31,508.37 574.68,508.54 575.02,508.80">
        <request index="0"  response="101000000000" foes="101000000000" cont="1"/>
        <request index="1"  response="011111000000" foes="011111100000" cont="1"/>
        <request index="2"  response="011110000000" foes="011111100000" cont="1"/>
        <request index="3"  response="011000000000" foes="011100000000" cont="1"/>
        <request index="4"  response="011100000000" foes="011100000000" cont="1"/>
        <request index="5"  response="110100000110" foes="110100000110" cont="1"/>
        <request index="6"  response="110000000110" foes="110000000110" cont="1"/>
        <request index="7"  response="110000000110" foes="110000000110" cont="1"/>
        <request index="8"  response="101000111110" foes="101000111110" cont="1"/>
        <request index="9"  response="000000000000" foes="000100011111" cont="0"/>
        <request index="10" response="000000000000" foes="000011111110" cont="0"/>
        <request index="11" response="000000000000" foes="000111100001" cont="0"/>
    </junction>
    <junction id="110" type="traffic_light" x="434.28" y="67.90" incLanes="-1036_0 -1036_1 -1040_0 -1040_1 -1040_2 -1044_0 -1044_1 111_0 111_1 111_2 :110_w1_0 :110_w2_0 :110_w3_0 :110_w0_0" intLanes=":110_15_0 :110_1_0 :110_1_1 :110_16_0 :110_17_0 :110_5_0 :110_5_1 :110_18_0 :110_19_0 :110_9_0 :110_20_0 :110_21_0 :110_12_0 :110_12_1 :110_22_0 :110_c0_0 :110_c1_0 :110_c2_0 :110_c3_0" shape="442.83,76.69 446.50,66.96 445.09,65.90 444.72,65.12 444.58,64.15 444.67,63.02 444.99,61.71 428.94,56.74 428.42,57.70 428.06,57.93 427.64,58.01 427.15,57.93 426.60,57.68 419.99,69.57 422.50,71.21 423.33,71.98 423.88,72.71 424.15,73.41 424.13,74.08 440.45,78.05 440.94,76.98 441.30,76.67 441.73,76.52 442.24,76.53">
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
    <junction id="114" type="traffic_light" x="454.12" y="648.60" incLanes="-143_0 -143_1 115_0 115_1 -155_0 -155_1 -147_0 -147_1 -147_2 :114_w1_0 :114_w2_0 :114_w3_0 :114_w0_0" intLanes=":114_15_0 :114_1_0 :114_1_1 :114_16_0 :114_17_0 :114_18_0 :114_19_0 :114_20_0 :114_8_0 :114_8_1 :114_21_0 :114_22_0 :114_23_0 :114_23_1 :114_24_0 :114_c0_0 :114_c1_0 :114_c2_0 :114_c3_0" shape="458.16,658.33 466.51,647.60 464.64,646.03 463.15,644.54 462.03,643.11 461.29,641.75 460.92,640.46 460.93,639.24 447.51,637.03 446.82,637.86 446.13,637.90 445.20,637.71 444.03,637.26 442.63,636.57 436.23,648.57 437.02,649.22 437.14,649.56 437.06,649.91 436.80,650.28 436.34,650.65 445.88,664.48 449.19,662.26 452.00,660.52 454.30,659.26 456.09,658.47 457.38,658.16">
        <request index="0"  response="1001000000000000000" foes="1001000000000000000" cont="1"/>
        <request index="1"  response="0101111100000100000" foes="0101111110001100000" cont="0"/>
        <request index="2"  response="0101111000001100000" foes="0101111110001100000" cont="0"/>
        <request index="3"  response="0011110001101100000" foes="0011111001101100000" cont="1"/>
        <request index="4"  response="0011000001100000000" foes="0011000001100000000" cont="1"/>
        <request index="5"  response="1010000011100001110" foes="1010100011100001110" cont="1"/>
        <request index="6"  response="0110011011100001110" foes="0110011011100001110" cont="1"/>
        <request index="7"  response="0110001000000000000" foes="0110011000000000000" cont="1"/>
        <request index="8"  response="0101011000001110000" foes="0101111000001111000" cont="0"/>
        <request index="9"  response="0101111000001100000" foes="0101111000001111000" cont="0"/>
        <request index="10" response="1100111000001100110" foes="1100111000001100110" cont="1"/>
        <request index="11" response="1100000000000000110" foes="1100000000000000110" cont="1"/>
        <request index="12" response="1010000011110001110" foes="1010000011111001110" cont="1"/>
        <request index="13" response="1010000011110001110" foes="1010000011111001110" cont="1"/>
        <request index="14" response="1001000011100101110" foes="1001000011100101110" cont="1"/>
        <request index="15" response="0000000000000000000" foes="0000100001100011111" cont="0"/>
        <request index="16" response="0000000000000000000" foes="0000011000011111000" cont="0"/>
        <request index="17" response="0000000000000000000" foes="0000000111111000110" cont="0"/>
        <request index="18" response="0000000000000000000" foes="0000111110000100001" cont="0"/>
    </junction>
    <junction id="121" type="priority_stop" x="719.43" y="424.92" incLanes="-275_0 -275_1 -321_0 -321_1 122_0 122_1 :121_w1_0 :121_w2_0 :121_w0_0" intLanes=":121_0_0 :121_6_0 :121_2_0 :121_3_0 :121_7_0 :121_5_0 :121_c0_0 :121_c1_0 :121_c2_0" shape="722.64,435.07 729.76,427.49 729.15,426.63 729.11,426.23 729.25,425.86 729.57,425.51 730.07,425.19 725.22,415.99 723.94,416.42 723.45,416.38 723.06,416.16 722.76,415.77 722.57,415.20 712.42,417.49 713.44,421.75 714.42,424.91 715.59,427.39 717.19,429.62 719.46,432.04">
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
    <junction id="131" type="traffic_light" x="823.06" y="275.51" incLanes="-891_0 -891_1 -891_2 -893_0 -893_1 -893_2 132_0 132_1 885_0 885_1 :131_w1_0 :131_w2_0 :131_w3_0 :131_w0_0" intLanes=":131_14_0 :131_1_0 :131_1_1 :131_15_0 :131_16_0 :131_5_0 :131_17_0 :131_18_0 :131_8_0 :131_19_0 :131_20_0 :131_11_0 :131_11_1 :131_21_0 :131_c0_0 :131_c1_0 :131_c2_0 :131_c3_0" shape="839.02,273.21 830.34,262.73 829.43,263.22 829.06,263.20 828.75,263.00 828.50,262.62 828.31,262.07 812.03,266.21 812.62,269.43 812.63,270.60 812.45,271.46 812.08,272.03 811.52,272.29 813.91,285.68 815.56,285.60 816.12,285.77 816.50,286.09 816.71,286.54 816.73,287.13 827.09,288.12 827.77,284.13 828.95,281.38 830.63,279.38 832.85,277.67 835.64,275.76">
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
    <junction id="133" type="traffic_light" x="630.80" y="251.07" incLanes="134_0 134_1 -427_0 -427_1 -427_2 -469_0 -469_1 -469_2 :133_w1_0 :133_w2_0 :133_w0_0" intLanes=":133_0_0 :133_6_0 :133_7_0 :133_8_0 :133_9_0 :133_5_0 :133_c0_0 :133_c1_0 :133_c2_0" shape="636.25,262.07 642.74,253.94 642.52,252.61 643.04,251.57 643.97,250.28 645.31,248.75 647.07,246.96 637.58,237.21 636.73,237.77 636.37,237.78 636.07,237.60 635.82,237.23 635.63,236.68 622.49,240.21 623.98,245.60 625.31,249.63 626.84,252.80 628.94,255.59 631.96,258.52">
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
    <junction id="1359" type="dead_end" x="136.06" y="525.54" incLanes="1360_0 1360_1 1360_2" intLanes="" shape="136.06,525.54 142.20,531.27 136.06,525.54"/>
    <junction id="1363" type="dead_end" x="272.84" y="507.80" incLanes="1364_0 1364_1 1364_2" intLanes="" shape="272.84,507.80 278.66,501.74 272.84,507.80"/>
    <junction id="137" type="traffic_light" x="650.80" y="596.46" incLanes="-933_0 -933_1 -929_0 -929_1 -929_2 138_0 138_1 138_2 -917_0 -917_1 :137_w1_0 :137_w2_0 :137_w3_0 :137_w0_0" intLanes=":137_13_0 :137_1_0 :137_1_1 :137_14_0 :137_15_0 :137_5_0 :137_16_0 :137_17_0 :137_8_0 :137_18_0 :137_19_0 :137_11_0 :137_20_0 :137_c0_0 :137_c1_0 :137_c2_0 :137_c3_0" shape="650.34,606.63 659.51,601.72 659.69,599.69 660.38,598.04 661.48,595.96 662.98,593.46 664.88,590.53 653.57,582.96 652.81,583.69 652.40,583.76 651.99,583.64 651.56,583.32 651.12,582.82 637.64,592.85 638.09,593.80 638.06,594.19 637.85,594.52 637.47,594.79 636.91,595.00 639.75,605.00 642.39,604.38 644.68,604.12 646.62,604.21 648.21,604.66 649.45,605.46">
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
    <junction id="14" type="priority_stop" x="354.42" y="412.65" incLanes="1151_0 1151_1 -54_0 -54_1 15_0 15_1 15_2 :14_w1_0 :14_w2_0 :14_w0_0" intLanes=":14_0_0 :14_7_0 :14_2_0 :14_3_0 :14_8_0 :14_8_1 :14_6_0 :14_c0_0 :14_c1_0 :14_c2_0" shape="351.18,418.98 360.96,415.43 361.12,413.68 361.67,412.43 362.53,410.92 363.69,409.17 365.17,407.17 354.37,398.90 353.53,399.64 353.08,399.76 352.61,399.73 352.13,399.54 351.64,399.18 342.77,409.50 344.91,411.22 346.61,412.47 347.97,413.55 349.11,414.79 350.14,416.49">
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
    <junction id="142" type="traffic_light" x="523.61" y="702.68" incLanes="-576_0 -576_1 -584_0 -584_1 143_0 143_1 143_2 -578_0 -578_1 :142_w1_0 :142_w2_0 :142_w3_0 :142_w0_0" intLanes=":142_13_0 :142_14_0 :142_2_0 :142_3_0 :142_15_0 :142_16_0 :142_17_0 :142_7_0 :142_7_1 :142_18_0 :142_19_0 :142_11_0 :142_20_0 :142_c0_0 :142_c1_0 :142_c2_0 :142_c3_0" shape="520.29,713.68 533.68,711.28 532.84,707.39 532.03,704.43 531.45,701.96 531.28,699.53 531.70,696.68 532.89,692.99 523.17,689.27 522.60,690.17 522.24,690.36 521.83,690.39 521.38,690.23 520.88,689.91 512.53,700.64 513.56,701.89 513.66,702.52 513.47,703.15 513.01,703.79 512.26,704.42 518.32,712.87 519.26,712.44 519.62,712.49 519.92,712.71 520.14,713.11">
        <request index="0"  response="10010000000010000" foes="10010001000010000" cont="1"/>
        <request index="1"  response="01011010000110000" foes="01011111000110000" cont="1"/>
        <request index="2"  response="00111000110110000" foes="00111100111110000" cont="0"/>
        <request index="3"  response="00110000110000000" foes="00110000110000000" cont="0"/>
        <request index="4"  response="10100001110000111" foes="10101001110000111" cont="1"/>
        <request index="5"  response="01100111110000110" foes="01100111110000110" cont="1"/>
        <request index="6"  response="01100000000000100" foes="01100100000000100" cont="1"/>
        <request index="7"  response="01010000000110000" foes="01011100000111100" cont="0"/>
        <request index="8"  response="01011000000110000" foes="01011100000111100" cont="0"/>
        <request index="9"  response="11001000000110011" foes="11001100000110011" cont="1"/>
        <request index="10" response="11000000000000010" foes="11000000000100010" cont="1"/>
        <request index="11" response="10100001111000110" foes="10100001111100110" cont="0"/>
        <request index="12" response="10010001110010110" foes="10010001110010110" cont="1"/>
        <request index="13" response="00000000000000000" foes="00001000110001111" cont="0"/>
        <request index="14" response="00000000000000000" foes="00000100001111100" cont="0"/>
        <request index="15" response="00000000000000000" foes="00000011111100010" cont="0"/>
        <request index="16" response="00000000000000000" foes="00001111000010001" cont="0"/>
    </junction>
    <junction id="146" type="dead_end" x="391.14" y="692.00" incLanes="147_0 147_1 147_2" intLanes="" shape="391.14,692.00 395.91,698.92 391.14,692.00"/>
    <junction id="1467" type="dead_end" x="0.00" y="143.05" incLanes="1468_0 1468_1" intLanes="" shape="-0.00,143.05 -1.13,148.13 -0.00,143.05"/>
    <junction id="1469" type="dead_end" x="109.64" y="283.26" incLanes="1470_0 1470_1 1470_2" intLanes="" shape="109.64,283.26 118.00,282.46 109.64,283.26"/>
    <junction id="1472" type="dead_end" x="861.92" y="498.51" incLanes="1473_0 1473_1" intLanes="" shape="861.92,498.51 863.07,493.44 861.92,498.51"/>
    <junction id="154" type="traffic_light" x="369.83" y="603.62" incLanes="155_0 155_1 155_2 -593_0 -593_1 -595_0 -595_1 -591_0 -591_1 :154_w1_0 :154_w2_0 :154_w3_0 :154_w0_0" intLanes=":154_15_0 :154_1_0 :154_1_1 :154_16_0 :154_17_0 :154_5_0 :154_5_1 :154_18_0 :154_19_0 :154_9_0 :154_20_0 :154_21_0 :154_12_0 :154_12_1 :154_22_0 :154_c0_0 :154_c1_0 :154_c2_0 :154_c3_0" shape="374.28,615.51 380.68,603.52 378.40,602.05 377.67,601.35 377.23,600.67 377.06,600.02 377.18,599.39 364.59,594.25 363.43,595.86 362.61,596.35 361.62,596.64 360.47,596.72 359.15,596.60 356.95,610.02 357.92,610.38 358.15,610.67 358.20,611.04 358.09,611.48 357.80,611.99 369.02,619.68 371.15,616.95 372.08,616.08 372.91,615.56 373.64,615.37">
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
    <junction id="1564" type="dead_end" x="789.88" y="603.73" incLanes="1565_0 1565_1 1565_2" intLanes="" shape="789.88,603.73 798.24,602.88 789.88,603.73"/>
    <junction id="1572" type="dead_end" x="1023.72" y="389.46" incLanes="1573_0 1573_1 1573_2" intLanes="" shape="1023.72,389.46 1026.61,381.57 1023.72,389.46"/>
    <junction id="1574" type="dead_end" x="1025.61" y="272.71" incLanes="1575_0 1575_1" intLanes="" shape="1025.61,272.71 1021.60,269.40 1025.61,272.71"/>
    <junction id="2" type="dead_end" x="256.52" y="432.33" incLanes="3_0 3_1 3_2" intLanes="" shape="256.52,432.33 264.74,434.08 256.52,432.33"/>
    <junction id="259" type="traffic_light" x="117.85" y="404.39" incLanes="-740_0 -740_1 -740_2 260_0 260_1 260_2 -704_0 -704_1 -700_0 -700_1 -700_2 :259_w1_0 :259_w2_0 :259_w3_0 :259_w0_0" intLanes=":259_14_0 :259_15_0 :259_15_1 :259_16_0 :259_17_0 :259_5_0 :259_18_0 :259_19_0 :259_20_0 :259_21_0 :259_22_0 :259_11_0 :259_11_1 :259_23_0 :259_c0_0 :259_c1_0 :259_c2_0 :259_c3_0" shape="126.07,417.46 131.79,405.13 131.05,404.40 131.02,403.91 131.23,403.35 131.68,402.69 132.35,401.96 120.61,389.95 119.75,390.51 119.39,390.52 119.07,390.34 118.80,389.98 118.58,389.44 105.61,393.54 106.28,395.87 106.70,397.86 106.87,399.51 106.80,400.83 106.48,401.82 105.92,402.46 113.69,413.62 115.79,413.54 117.60,414.01 119.92,414.82 122.74,415.97">
        <request index="0"  response="100100000000100000" foes="100100001000100000" cont="1"/>
        <request index="1"  response="010111110001100000" foes="010111111001100000" cont="1"/>
        <request index="2"  response="010111110001100000" foes="010111111001100000" cont="1"/>
        <request index="3"  response="001111100101100000" foes="001111100101100000" cont="1"/>
        <request index="4"  response="001100000100000000" foes="001110000100000000" cont="1"/>
        <request index="5"  response="101000001100001111" foes="101010001100001111" cont="0"/>
        <request index="6"  response="011001101100001100" foes="011001101100001110" cont="1"/>
        <request index="7"  response="011001100000000000" foes="011001100000000000" cont="1"/>
        <request index="8"  response="010111100001110000" foes="010111100001111000" cont="1"/>
        <request index="9"  response="110011100001100111" foes="110011100001100111" cont="1"/>
        <request index="10" response="110000000000000010" foes="110000000000000110" cont="1"/>
        <request index="11" response="101000001110000110" foes="101000001111001110" cont="0"/>
        <request index="12" response="101000001100001110" foes="101000001111001110" cont="0"/>
        <request index="13" response="100100001100111110" foes="100100001100111110" cont="1"/>
        <request index="14" response="000000000000000000" foes="000010000100011111" cont="0"/>
        <request index="15" response="000000000000000000" foes="000001100011111000" cont="0"/>
        <request index="16" response="000000000000000000" foes="000000011111000110" cont="0"/>
        <request index="17" response="000000000000000000" foes="000011111000100001" cont="0"/>
    </junction>
    <junction id="270" type="traffic_light" x="189.84" y="127.93" incLanes="271_0 271_1 271_2 -843_0 -843_1 -849_0 -849_1 -883_0 -883_1 -883_2 :270_w1_0 :270_w2_0 :270_w3_0 :270_w0_0" intLanes=":270_13_0 :270_1_0 :270_1_1 :270_14_0 :270_15_0 :270_5_0 :270_16_0 :270_17_0 :270_8_0 :270_18_0 :270_19_0 :270_11_0 :270_20_0 :270_c0_0 :270_c1_0 :270_c2_0 :270_c3_0" shape="184.32,138.87 197.36,135.02 197.26,133.95 197.43,133.58 197.74,133.31 198.19,133.15 198.79,133.09 198.74,122.69 195.02,121.88 193.30,120.86 191.68,119.42 190.15,117.58 188.72,115.31 176.86,121.97 177.20,123.03 177.13,123.47 176.91,123.86 176.53,124.19 175.99,124.47 181.08,137.08 182.51,136.84 183.10,137.04 183.59,137.44 184.00,138.05">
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
    <junction id="274" type="priority_stop" x="777.22" y="479.22" incLanes="-1565_0 -1565_1 -1473_0 -1473_1 275_0 275_1 -1471_0 -1471_1 :274_w1_0 :274_w2_0 :274_w3_0 :274_w0_0" intLanes=":274_0_0 :274_1_0 :274_2_0 :274_12_0 :274_13_0 :274_5_0 :274_6_0 :274_14_0 :274_15_0 :274_9_0 :274_10_0 :274_11_0 :274_c0_0 :274_c1_0 :274_c2_0 :274_c3_0" shape="773.09,490.01 786.62,488.64 786.73,487.58 786.96,487.26 787.31,487.07 787.78,487.01 788.37,487.09 790.68,476.95 786.88,476.13 784.00,475.47 781.68,474.73 779.55,473.64 777.23,471.95 774.35,469.39 767.23,476.97 767.71,477.93 767.59,478.45 767.22,478.98 766.61,479.55 765.75,480.13 771.18,489.01 772.15,488.66 772.51,488.74 772.79,488.99 772.98,489.42">
        <request index="0"  response="1000000100010000" foes="1001000100010000" cont="0"/>
        <request index="1"  response="0000000100110000" foes="0101111100110000" cont="0"/>
        <request index="2"  response="0010110011110000" foes="0011110011110000" cont="0"/>
        <request index="3"  response="0001000000000000" foes="0011000000000000" cont="1"/>
        <request index="4"  response="0000000000000000" foes="1010100110000111" cont="1"/>
        <request index="5"  response="0000000000000000" foes="0110011110000110" cont="0"/>
        <request index="6"  response="0000000000000000" foes="0110010000000100" cont="0"/>
        <request index="7"  response="0000000000110000" foes="0101110000110100" cont="1"/>
        <request index="8"  response="1000000000110000" foes="1100110000110011" cont="1"/>
        <request index="9"  response="0100000000100010" foes="1100000000100010" cont="0"/>
        <request index="10" response="0000000111100010" foes="1010000111100110" cont="0"/>
        <request index="11" response="0001000110010010" foes="1001000110010110" cont="0"/>
        <request index="12" response="0000000010000111" foes="0000100010001111" cont="0"/>
        <request index="13" response="0000010001111000" foes="0000010001111100" cont="0"/>
        <request index="14" response="0000000111100010" foes="0000001111100010" cont="0"/>
        <request index="15" response="0000111000010000" foes="0000111100010001" cont="0"/>
    </junction>
    <junction id="320" type="priority_stop" x="813.60" y="375.26" incLanes="-887_0 -887_1 -887_2 -885_0 -885_1 321_0 321_1 :320_w1_0 :320_w2_0 :320_w0_0" intLanes=":320_0_0 :320_6_0 :320_2_0 :320_3_0 :320_7_0 :320_5_0 :320_c0_0 :320_c1_0 :320_c2_0" shape="823.17,382.84 821.67,366.10 820.58,365.98 820.22,365.74 819.98,365.38 819.86,364.89 819.86,364.29 809.51,363.31 809.05,366.07 808.22,368.56 807.01,370.80 805.43,372.78 803.47,374.49 801.14,375.95 805.99,385.15 809.33,383.63 811.93,382.93 814.22,382.77 816.58,382.88 819.43,383.00">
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
    <junction id="34" type="traffic_light" x="330.20" y="246.96" incLanes="-46_0 -46_1 -50_0 -50_1 -50_2 -42_0 -42_1 -42_2 35_0 35_1 :34_w1_0 :34_w2_0 :34_w3_0 :34_w0_0" intLanes=":34_14_0 :34_1_0 :34_15_0 :34_3_0 :34_3_1 :34_16_0 :34_17_0 :34_18_0 :34_8_0 :34_8_1 :34_19_0 :34_20_0 :34_21_0 :34_22_0 :34_c0_0 :34_c1_0 :34_c2_0 :34_c3_0" shape="336.16,257.55 344.02,246.45 340.91,244.09 338.81,242.04 337.42,240.00 336.46,237.66 335.64,234.73 334.65,230.89 318.41,235.17 318.47,236.22 318.29,236.56 317.98,236.78 317.53,236.88 316.93,236.86 315.27,250.36 317.26,250.65 318.82,251.00 319.97,251.40 320.69,251.86 321.00,252.36 320.88,252.91 332.73,259.59 333.91,257.94 334.49,257.48 335.05,257.26 335.61,257.29">
        <request index="0"  response="100100000000000000" foes="100100000000000000" cont="1"/>
        <request index="1"  response="010111100001100000" foes="010111110001100000" cont="0"/>
        <request index="2"  response="001111001101100000" foes="001111001101100000" cont="1"/>
        <request index="3"  response="001100001100000000" foes="001110001100000000" cont="0"/>
        <request index="4"  response="001100001100000000" foes="001110001100000000" cont="0"/>
        <request index="5"  response="101000011100000110" foes="101010011100000110" cont="1"/>
        <request index="6"  response="011001111100000110" foes="011001111100000110" cont="1"/>
        <request index="7"  response="011000000000000000" foes="011000000000000000" cont="1"/>
        <request index="8"  response="010101000001100000" foes="010111000001111100" cont="0"/>
        <request index="9"  response="010111000001100000" foes="010111000001111100" cont="0"/>
        <request index="10" response="110011000001100010" foes="110011000001100010" cont="1"/>
        <request index="11" response="110000000000000010" foes="110000000001000010" cont="1"/>
        <request index="12" response="101000011100000110" foes="101000011101000110" cont="1"/>
        <request index="13" response="100100011100111110" foes="100100011100111110" cont="1"/>
        <request index="14" response="000000000000000000" foes="000010001100011111" cont="0"/>
        <request index="15" response="000000000000000000" foes="000001000011111100" cont="0"/>
        <request index="16" response="000000000000000000" foes="000000111111000010" cont="0"/>
        <request index="17" response="000000000000000000" foes="000011110000100001" cont="0"/>
    </junction>
    <junction id="4" type="priority_stop" x="200.42" y="323.69" incLanes="5_0 5_1 -52_0 -52_1 -260_0 -260_1 -260_2 :4_w1_0 :4_w2_0 :4_w0_0" intLanes=":4_0_0 :4_1_0 :4_6_0 :4_3_0 :4_4_0 :4_7_0 :4_c0_0 :4_c1_0 :4_c2_0" shape="207.22,330.99 210.88,317.89 208.94,317.14 208.30,316.70 207.89,316.22 207.69,315.69 207.71,315.13 197.58,312.81 196.50,315.81 195.80,316.73 194.92,317.55 193.82,318.48 192.43,319.75 204.17,331.77 205.09,331.12 205.58,330.94 206.10,330.86 206.65,330.88">
        <request index="0" response="100000000" foes="101000000" cont="0"/>
        <request index="1" response="010111000" foes="011111000" cont="0"/>
        <request index="2" response="001000000" foes="011000000" cont="1"/>
        <request index="3" response="000000000" foes="110100010" cont="0"/>
        <request index="4" response="000000000" foes="110000010" cont="0"/>
        <request index="5" response="001001000" foes="101001010" cont="1"/>
        <request index="6" response="000000011" foes="000100111" cont="0"/>
        <request index="7" response="000011100" foes="000011110" cont="0"/>
        <request index="8" response="000111000" foes="000111001" cont="0"/>
    </junction>
    <junction id="41" type="priority_stop" x="221.05" y="233.50" incLanes="42_0 42_1 -271_0 -271_1 52_0 52_1 :41_w1_0 :41_w2_0 :41_w0_0" intLanes=":41_0_0 :41_1_0 :41_7_0 :41_3_0 :41_4_0 :41_4_1 :41_8_0 :41_c0_0 :41_c1_0 :41_c2_0" shape="226.67,239.43 228.34,225.93 225.92,225.47 225.03,225.16 224.35,224.78 223.88,224.35 223.62,223.87 210.58,227.72 211.64,230.64 212.68,232.81 213.58,234.62 214.17,236.43 214.31,238.63 213.86,241.60 224.00,243.92 224.77,241.34 225.20,240.46 225.66,239.84 226.15,239.50">
        <request index="0" response="1000001000" foes="1010001000" cont="0"/>
        <request index="1" response="0101111000" foes="0111111000" cont="0"/>
        <request index="2" response="0010000000" foes="0110000000" cont="1"/>
        <request index="3" response="0000000000" foes="1101000011" cont="0"/>
        <request index="4" response="0000000000" foes="1100000010" cont="0"/>
        <request index="5" response="0000000000" foes="1100000010" cont="0"/>
        <request index="6" response="0010001000" foes="1010001010" cont="1"/>
        <request index="7" response="0000000011" foes="0001000111" cont="0"/>
        <request index="8" response="0000111100" foes="0000111110" cont="0"/>
        <request index="9" response="0001111000" foes="0001111001" cont="0"/>
    </junction>
    <junction id="426" type="dead_end" x="724.22" y="160.13" incLanes="427_0 427_1" intLanes="" shape="724.22,160.13 720.59,156.40 724.22,160.13"/>
    <junction id="45" type="traffic_light" x="428.18" y="316.33" incLanes="-64_0 -64_1 -64_2 -58_0 -58_1 -58_2 46_0 46_1 46_2 54_0 54_1 54_2 :45_w1_0 :45_w2_0 :45_w3_0 :45_w0_0" intLanes=":45_13_0 :45_1_0 :45_14_0 :45_15_0 :45_4_0 :45_16_0 :45_17_0 :45_7_0 :45_7_1 :45_18_0 :45_19_0 :45_11_0 :45_20_0 :45_c0_0 :45_c1_0 :45_c2_0 :45_c3_0" shape="426.85,329.97 441.06,321.01 440.66,319.96 440.70,319.50 440.89,319.07 441.23,318.68 441.74,318.34 435.07,306.49 432.33,307.01 430.65,306.68 428.77,305.96 426.68,304.85 424.38,303.35 416.52,314.45 416.93,315.74 416.63,316.78 415.98,318.07 415.00,319.63 413.68,321.45 424.47,329.72 425.28,329.04 425.68,328.99 426.07,329.13 426.46,329.45">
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
    <junction id="468" type="traffic_light" x="599.30" y="134.00" incLanes="469_0 469_1 -900_0 -900_1 -916_0 -916_1 -910_0 -910_1 -910_2 :468_w1_0 :468_w2_0 :468_w3_0 :468_w0_0" intLanes=":468_13_0 :468_1_0 :468_14_0 :468_15_0 :468_16_0 :468_17_0 :468_18_0 :468_7_0 :468_7_1 :468_19_0 :468_20_0 :468_21_0 :468_22_0 :468_c0_0 :468_c1_0 :468_c2_0 :468_c3_0" shape="596.51,143.65 609.65,140.12 609.23,137.51 609.31,136.50 609.59,135.68 610.06,135.05 610.72,134.62 606.50,125.11 605.50,125.02 605.16,124.50 604.93,123.66 604.80,122.50 604.78,121.02 594.38,120.80 594.16,121.82 593.89,122.11 593.53,122.23 593.06,122.21 592.50,122.02 585.98,137.51 589.05,138.85 591.60,140.06 593.62,141.15 595.11,142.11 596.08,142.95">
        <request index="0"  response="10010000000000000" foes="10010000000000000" cont="1"/>
        <request index="1"  response="01011110000110000" foes="01011111000110000" cont="0"/>
        <request index="2"  response="00111100111110000" foes="00111100111110000" cont="1"/>
        <request index="3"  response="00110000110000000" foes="00110000110000000" cont="1"/>
        <request index="4"  response="10100001110000110" foes="10101001110000110" cont="1"/>
        <request index="5"  response="01100111110000110" foes="01100111110000110" cont="1"/>
        <request index="6"  response="01100100000000000" foes="01100100000000100" cont="1"/>
        <request index="7"  response="01010100000111000" foes="01011100000111100" cont="0"/>
        <request index="8"  response="01011100000110000" foes="01011100000111100" cont="0"/>
        <request index="9"  response="11001100000110010" foes="11001100000110010" cont="1"/>
        <request index="10" response="11000000000000010" foes="11000000000100010" cont="1"/>
        <request index="11" response="10100001111000110" foes="10100001111100110" cont="1"/>
        <request index="12" response="10010001110010110" foes="10010001110010110" cont="1"/>
        <request index="13" response="00000000000000000" foes="00001000110001111" cont="0"/>
        <request index="14" response="00000000000000000" foes="00000100001111100" cont="0"/>
        <request index="15" response="00000000000000000" foes="00000011111100010" cont="0"/>
        <request index="16" response="00000000000000000" foes="00001111000010001" cont="0"/>
    </junction>
    <junction id="49" type="traffic_light" x="298.72" y="127.43" incLanes="50_0 50_1 50_2 -1254_0 -1254_1 -1254_2 843_0 843_1 :49_w1_0 :49_w2_0 :49_w0_0" intLanes=":49_7_0 :49_1_0 :49_2_0 :49_2_1 :49_8_0 :49_9_0 :49_10_0 :49_c0_0 :49_c1_0 :49_c2_0" shape="291.79,134.11 308.04,129.84 307.69,128.10 307.69,127.46 307.80,126.83 308.02,126.09 308.34,125.12 295.44,120.82 294.61,121.62 293.81,121.90 292.75,122.10 291.44,122.22 289.86,122.27 289.91,132.67 290.79,132.83 291.13,133.03 291.42,133.31 291.64,133.67">
        <request index="0" response="1010000000" foes="1010010000" cont="1"/>
        <request index="1" response="0111100000" foes="0111110000" cont="0"/>
        <request index="2" response="0110000000" foes="0111000000" cont="0"/>
        <request index="3" response="0111000000" foes="0111000000" cont="0"/>
        <request index="4" response="1101000011" foes="1101000011" cont="1"/>
        <request index="5" response="1100000010" foes="1100000010" cont="1"/>
        <request index="6" response="1010011110" foes="1010011110" cont="1"/>
        <request index="7" response="0000000000" foes="0001001111" cont="0"/>
        <request index="8" response="0000000000" foes="0000111110" cont="0"/>
        <request index="9" response="0000000000" foes="0001110001" cont="0"/>
    </junction>
    <junction id="57" type="traffic_light" x="515.00" y="267.46" incLanes="-71_0 -71_1 -71_2 -73_0 -73_1 -73_2 -77_0 -77_1 58_0 58_1 :57_w1_0 :57_w2_0 :57_w3_0 :57_w0_0" intLanes=":57_13_0 :57_1_0 :57_14_0 :57_3_0 :57_3_1 :57_15_0 :57_16_0 :57_17_0 :57_8_0 :57_18_0 :57_19_0 :57_20_0 :57_21_0 :57_c0_0 :57_c1_0 :57_c2_0 :57_c3_0" shape="513.57,280.19 527.40,270.66 525.76,268.15 524.69,266.15 524.09,264.36 523.85,262.47 523.88,260.16 524.05,257.15 510.48,256.31 510.22,257.30 509.96,257.54 509.62,257.60 509.19,257.50 508.67,257.23 503.06,265.98 503.90,266.75 504.01,267.12 503.93,267.47 503.65,267.82 503.17,268.15 509.84,280.00 511.41,279.38 512.07,279.32 512.65,279.44 513.15,279.73">
        <request index="0"  response="10010000000000000" foes="10010000000000000" cont="1"/>
        <request index="1"  response="01011111000000000" foes="01011111001100000" cont="0"/>
        <request index="2"  response="00111101010000000" foes="00111101111100000" cont="1"/>
        <request index="3"  response="00110000000000000" foes="00111000100000000" cont="0"/>
        <request index="4"  response="00111000000000000" foes="00111000100000000" cont="0"/>
        <request index="5"  response="10101001000000110" foes="10101001100000110" cont="1"/>
        <request index="6"  response="01100111000000110" foes="01100111100000110" cont="1"/>
        <request index="7"  response="01100100000000100" foes="01100100000000100" cont="1"/>
        <request index="8"  response="01011100001111100" foes="01011100001111100" cont="0"/>
        <request index="9"  response="11001100001100010" foes="11001100001100110" cont="1"/>
        <request index="10" response="11000000001000010" foes="11000000001000010" cont="1"/>
        <request index="11" response="10100001111000110" foes="10100001111000110" cont="1"/>
        <request index="12" response="10010001100111110" foes="10010001100111110" cont="1"/>
        <request index="13" response="00000000000000000" foes="00001000100011111" cont="0"/>
        <request index="14" response="00000000000000000" foes="00000100011111100" cont="0"/>
        <request index="15" response="00000000000000000" foes="00000011111000010" cont="0"/>
        <request index="16" response="00000000000000000" foes="00001111000100001" cont="0"/>
    </junction>
    <junction id="575" type="dead_end" x="540.57" y="797.47" incLanes="576_0 576_1 576_2" intLanes="" shape="540.57,797.47 548.84,795.99 540.57,797.47"/>
    <junction id="577" type="dead_end" x="445.02" y="759.03" incLanes="578_0 578_1" intLanes="" shape="445.02,759.03 448.05,763.26 445.02,759.03"/>
    <junction id="583" type="priority_stop" x="553.68" y="624.06" incLanes="917_0 917_1 584_0 584_1 :583_w1_0" intLanes=":583_0_0 :583_1_0 :583_c0_0" shape="557.61,628.35 554.76,618.35 551.77,619.68 550.54,620.63 549.48,621.77 548.60,623.11 547.89,624.63">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="100" foes="100" cont="0"/>
        <request index="2" response="001" foes="011" cont="0"/>
    </junction>
    <junction id="590" type="dead_end" x="303.17" y="700.98" incLanes="591_0 591_1 591_2" intLanes="" shape="303.17,700.98 310.10,705.73 303.17,700.98"/>
    <junction id="592" type="priority_stop" x="398.33" y="533.90" incLanes="-1151_0 -1151_1 593_0 593_1 593_2 :592_w1_0" intLanes=":592_0_0 :592_1_0 :592_c0_0" shape="400.40,524.35 390.62,527.89 390.94,528.91 390.97,529.30 390.92,529.68 390.79,530.13 390.57,530.69 403.16,535.84 403.87,533.47 403.88,531.66 403.37,530.13 402.51,528.58 401.46,526.75">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="000" foes="100" cont="0"/>
        <request index="2" response="011" foes="011" cont="0"/>
    </junction>
    <junction id="594" type="dead_end" x="260.29" y="585.64" incLanes="595_0 595_1 595_2" intLanes="" shape="260.29,585.64 258.93,593.93 260.29,585.64"/>
    <junction id="63" type="priority_stop" x="491.80" y="417.25" incLanes="92_0 92_1 64_0 64_1 64_2 -85_0 -85_1 :63_w1_0 :63_w2_0 :63_w0_0" intLanes=":63_0_0 :63_1_0 :63_7_0 :63_3_0 :63_4_0 :63_4_1 :63_8_0 :63_c0_0 :63_c1_0 :63_c2_0" shape="501.96,419.17 498.49,409.36 497.61,409.50 497.23,409.42 496.88,409.24 496.56,408.97 496.27,408.59 482.06,417.55 483.97,420.00 484.71,420.88 485.23,421.81 485.46,422.99 485.34,424.62 495.61,426.28 496.69,423.20 497.61,421.92 498.80,420.82 500.25,419.91">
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
    <junction id="699" type="dead_end" x="59.01" y="445.36" incLanes="700_0 700_1" intLanes="" shape="59.01,445.36 61.98,449.63 59.01,445.36"/>
    <junction id="70" type="traffic_light" x="593.37" y="381.25" incLanes="-96_0 -96_1 -96_2 71_0 71_1 71_2 -92_0 -92_1 -108_0 -108_1 -108_2 :70_w1_0 :70_w2_0 :70_w3_0 :70_w0_0" intLanes=":70_14_0 :70_1_0 :70_15_0 :70_16_0 :70_4_0 :70_4_1 :70_17_0 :70_18_0 :70_8_0 :70_19_0 :70_20_0 :70_11_0 :70_11_1 :70_21_0 :70_c0_0 :70_c1_0 :70_c2_0 :70_c3_0" shape="607.15,380.64 598.40,370.23 597.32,370.62 596.74,370.45 596.13,370.05 595.49,369.42 594.82,368.54 580.98,378.07 581.19,379.14 580.88,379.65 580.30,380.14 579.45,380.61 578.32,381.07 581.79,390.87 582.81,390.72 583.14,390.87 583.35,391.16 583.44,391.60 583.41,392.19 600.05,394.45 600.53,391.10 601.04,388.56 601.76,386.53 602.90,384.73 604.63,382.86">
        <request index="0"  response="100100000000000000" foes="100100000000110000" cont="1"/>
        <request index="1"  response="010111111001000000" foes="010111111001110000" cont="0"/>
        <request index="2"  response="001111100001000000" foes="001111100101110000" cont="1"/>
        <request index="3"  response="001110000100000000" foes="001110000100000000" cont="1"/>
        <request index="4"  response="101010000000000111" foes="101010001100000111" cont="0"/>
        <request index="5"  response="101010001000000111" foes="101010001100000111" cont="0"/>
        <request index="6"  response="011001111100000110" foes="011001111100000110" cont="1"/>
        <request index="7"  response="011001100000000000" foes="011001100000000000" cont="1"/>
        <request index="8"  response="010111100001111100" foes="010111100001111100" cont="0"/>
        <request index="9"  response="110011100001110010" foes="110011100001110010" cont="1"/>
        <request index="10" response="110000000001000010" foes="110000000001000010" cont="1"/>
        <request index="11" response="101000001011000000" foes="101000001111000110" cont="0"/>
        <request index="12" response="101000001001000100" foes="101000001111000110" cont="0"/>
        <request index="13" response="100100001000001110" foes="100100001100111110" cont="1"/>
        <request index="14" response="000000000000000000" foes="000010000100001111" cont="0"/>
        <request index="15" response="000000000000000000" foes="000001100011111100" cont="0"/>
        <request index="16" response="000000000000000000" foes="000000011111000010" cont="0"/>
        <request index="17" response="000000000000000000" foes="000011111000110001" cont="0"/>
    </junction>
    <junction id="703" type="dead_end" x="93.09" y="326.08" incLanes="704_0 704_1 704_2" intLanes="" shape="93.09,326.08 85.08,328.61 93.09,326.08"/>
    <junction id="72" type="dead_end" x="521.88" y="155.91" incLanes="73_0 73_1" intLanes="" shape="521.88,155.91 516.69,155.59 521.88,155.91"/>
    <junction id="739" type="priority_stop" x="209.50" y="446.91" incLanes="-1364_0 -1364_1 740_0 740_1 -1360_0 -1360_1 :739_w1_0 :739_w2_0 :739_w0_0" intLanes=":739_7_0 :739_1_0 :739_2_0 :739_2_1 :739_8_0 :739_5_0 :739_6_0 :739_c0_0 :739_c1_0 :739_c2_0" shape="213.45,457.92 222.87,448.11 219.22,444.94 216.21,443.01 213.44,441.83 210.50,440.92 206.96,439.77 202.41,437.89 196.69,450.23 197.54,450.86 197.71,451.22 197.69,451.62 197.50,452.06 197.14,452.53 207.08,461.81 208.62,460.24 209.98,459.03 211.13,458.20 212.10,457.74 212.87,457.64">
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
    <junction id="76" type="priority_stop" x="403.12" y="195.75" incLanes="77_0 77_1 -111_0 -111_1 -111_2 :76_w1_0" intLanes=":76_0_0 :76_0_1 :76_3_0 :76_c0_0" shape="407.55,204.77 413.16,196.01 412.50,195.40 412.30,195.04 412.20,194.64 412.18,194.21 412.25,193.74 395.93,189.77 395.81,192.00 396.52,194.34 398.04,196.78 400.39,199.34 403.56,202.00">
        <request index="0" response="0000" foes="1000" cont="0"/>
        <request index="1" response="0000" foes="1000" cont="0"/>
        <request index="2" response="1000" foes="1000" cont="1"/>
        <request index="3" response="0011" foes="0111" cont="0"/>
    </junction>
    <junction id="84" type="traffic_light" x="472.88" y="534.57" incLanes="-113_0 -113_1 -113_2 85_0 85_1 -115_0 -115_1 -115_2 :84_w1_0 :84_w2_0 :84_w0_0" intLanes=":84_6_0 :84_7_0 :84_8_0 :84_3_0 :84_4_0 :84_9_0 :84_c0_0 :84_c1_0 :84_c2_0" shape="487.42,538.38 481.87,522.53 480.86,522.67 480.53,522.53 480.33,522.24 480.26,521.80 480.30,521.21 470.03,519.56 469.01,524.40 467.85,527.89 466.62,530.69 465.38,533.50 464.21,536.98 463.17,541.82 476.59,544.03 477.94,542.53 479.46,541.63 481.55,540.64 484.20,539.56">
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
    <junction id="848" type="dead_end" x="134.32" y="29.05" incLanes="849_0 849_1 849_2" intLanes="" shape="134.32,29.05 127.00,33.16 134.32,29.05"/>
    <junction id="882" type="traffic_light" x="98.35" y="164.88" incLanes="-1470_0 -1470_1 -1470_2 883_0 883_1 -1468_0 -1468_1 -1468_2 :882_w1_0 :882_w2_0 :882_w0_0" intLanes=":882_7_0 :882_8_0 :882_9_0 :882_3_0 :882_4_0 :882_4_1 :882_10_0 :882_c0_0 :882_c1_0 :882_c2_0" shape="90.41,170.09 107.13,168.49 107.21,167.60 107.37,167.23 107.62,166.91 107.96,166.65 108.38,166.44 103.29,153.83 100.96,154.74 99.16,155.32 97.62,155.60 96.05,155.59 94.18,155.32 91.73,154.81 88.78,168.08 89.62,168.45 89.92,168.75 90.16,169.12 90.32,169.56">
        <request index="0" response="1010001000" foes="1010001000" cont="1"/>
        <request index="1" response="0111111000" foes="0111111000" cont="1"/>
        <request index="2" response="0110000000" foes="0110000000" cont="1"/>
        <request index="3" response="1100000011" foes="1101000011" cont="0"/>
        <request index="4" response="1100000000" foes="1100000010" cont="0"/>
        <request index="5" response="1100000010" foes="1100000010" cont="0"/>
        <request index="6" response="1010001010" foes="1010001010" cont="1"/>
        <request index="7" response="0000000000" foes="0001000111" cont="0"/>
        <request index="8" response="0000000000" foes="0000111110" cont="0"/>
        <request index="9" response="0000000000" foes="0001111001" cont="0"/>
    </junction>
    <junction id="886" type="priority_stop" x="951.29" y="362.91" incLanes="-1573_0 -1573_1 -1575_0 -1575_1 887_0 887_1 887_2 :886_w1_0 :886_w2_0 :886_w0_0" intLanes=":886_0_0 :886_0_1 :886_8_0 :886_3_0 :886_4_0 :886_9_0 :886_6_0 :886_6_1 :886_c0_0 :886_c1_0 :886_c2_0" shape="959.51,371.46 964.19,358.69 963.19,358.10 962.96,357.74 962.92,357.33 963.07,356.88 963.40,356.39 955.37,349.78 953.01,352.40 951.98,353.33 951.06,354.02 950.24,354.45 949.53,354.63 951.03,371.37 954.22,370.90 955.36,370.73 956.48,370.70 957.80,370.92">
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
    <junction id="890" type="dead_end" x="881.68" y="226.98" incLanes="891_0 891_1" intLanes="" shape="881.68,226.98 878.36,222.97 881.68,226.98"/>
    <junction id="892" type="dead_end" x="798.05" y="177.16" incLanes="893_0 893_1 893_2" intLanes="" shape="798.05,177.16 789.91,179.23 798.05,177.16"/>
    <junction id="899" type="dead_end" x="723.43" y="78.88" incLanes="900_0 900_1" intLanes="" shape="723.43,78.88 721.32,74.13 723.43,78.88"/>
    <junction id="909" type="priority_stop" x="511.54" y="97.07" incLanes="910_0 910_1 910_2 1036_0 1036_1 :909_w1_0" intLanes=":909_0_0 :909_1_0 :909_1_1 :909_c0_0" shape="511.94,106.35 518.45,90.87 515.29,90.44 514.08,90.78 512.87,91.13 511.46,91.23 509.67,90.80 505.99,100.53 508.41,102.34 508.99,103.39 509.56,104.45 510.44,105.46">
        <request index="0" response="0000" foes="1000" cont="0"/>
        <request index="1" response="0000" foes="1000" cont="0"/>
        <request index="2" response="0000" foes="1000" cont="0"/>
        <request index="3" response="0111" foes="0111" cont="0"/>
    </junction>
    <junction id="915" type="dead_end" x="601.94" y="11.74" incLanes="916_0 916_1" intLanes="" shape="601.94,11.74 596.74,11.63 601.94,11.74"/>
    <junction id="928" type="priority_stop" x="696.06" y="528.82" incLanes="1471_0 1471_1 929_0 929_1 :928_w1_0" intLanes=":928_0_0 :928_0_1 :928_2_0 :928_c0_0" shape="709.67,526.59 704.25,517.72 701.68,519.04 699.56,519.78 697.75,520.31 696.10,521.01 694.48,522.26 692.73,524.44 704.04,532.00 705.72,529.61 706.42,528.85 707.21,528.18 708.25,527.48">
        <request index="0" response="0000" foes="1000" cont="0"/>
        <request index="1" response="0000" foes="1000" cont="0"/>
        <request index="2" response="0000" foes="1000" cont="0"/>
        <request index="3" response="0111" foes="0111" cont="0"/>
    </junction>
    <junction id="932" type="dead_end" x="693.18" y="675.67" incLanes="933_0 933_1" intLanes="" shape="693.18,675.67 697.76,673.22 693.18,675.67"/>
    <junction id="95" type="traffic_light" x="691.04" y="299.15" incLanes="-122_0 -122_1 -132_0 -132_1 -132_2 -134_0 -134_1 96_0 96_1 :95_w1_0 :95_w2_0 :95_w3_0 :95_w0_0" intLanes=":95_13_0 :95_1_0 :95_14_0 :95_15_0 :95_4_0 :95_4_1 :95_16_0 :95_17_0 :95_8_0 :95_18_0 :95_19_0 :95_11_0 :95_20_0 :95_c0_0 :95_c1_0 :95_c2_0 :95_c3_0" shape="689.08,314.09 699.23,311.80 698.77,308.78 698.81,307.69 699.02,306.87 699.42,306.34 699.98,306.08 697.59,292.70 694.21,292.79 692.56,292.45 690.93,291.85 689.33,290.99 687.76,289.88 681.27,298.01 681.64,299.12 681.33,299.88 680.67,300.79 679.68,301.83 678.36,303.02 687.11,313.43 688.01,312.93 688.37,312.95 688.67,313.15 688.90,313.53">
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

    <junction id=":1_14_0" type="internal" x="279.09" y="354.13" incLanes=":1_0_0" intLanes=":1_4_0 :1_4_1 :1_10_0 :1_c0_0 :1_c3_0"/>
    <junction id=":1_15_0" type="internal" x="280.14" y="349.99" incLanes=":1_2_0 -5_1 -5_2" intLanes=":1_4_0 :1_4_1 :1_6_0 :1_7_0 :1_8_0 :1_8_1 :1_12_0 :1_13_0 :1_c0_0 :1_c1_0"/>
    <junction id=":1_16_0" type="internal" x="286.43" y="347.53" incLanes=":1_3_0" intLanes=":1_8_0 :1_8_1 :1_13_0 :1_c0_0 :1_c1_0"/>
    <junction id=":1_17_0" type="internal" x="277.78" y="341.37" incLanes=":1_6_0 -3_1" intLanes=":1_1_0 :1_2_0 :1_8_0 :1_8_1 :1_10_0 :1_11_0 :1_12_0 :1_c1_0 :1_c2_0"/>
    <junction id=":1_18_0" type="internal" x="274.58" y="338.07" incLanes=":1_7_0" intLanes=":1_2_0 :1_12_0 :1_c1_0 :1_c2_0"/>
    <junction id=":1_19_0" type="internal" x="270.63" y="342.56" incLanes=":1_10_0 -15_1" intLanes=":1_0_0 :1_1_0 :1_4_0 :1_4_1 :1_6_0 :1_12_0 :1_13_0 :1_c2_0 :1_c3_0"/>
    <junction id=":1_20_0" type="internal" x="268.24" y="346.96" incLanes=":1_11_0" intLanes=":1_1_0 :1_6_0 :1_c2_0 :1_c3_0"/>
    <junction id=":1_21_0" type="internal" x="272.68" y="352.18" incLanes=":1_13_0 -35_1 -35_2" intLanes=":1_1_0 :1_2_0 :1_3_0 :1_4_0 :1_4_1 :1_8_0 :1_8_1 :1_10_0 :1_c0_0 :1_c3_0"/>
    <junction id=":107_9_0" type="internal" x="576.14" y="505.24" incLanes=":107_0_0" intLanes=":107_c0_0 :107_c2_0"/>
    <junction id=":107_10_0" type="internal" x="573.26" y="494.74" incLanes=":107_1_0" intLanes=":107_5_0 :107_6_0 :107_6_1 :107_8_0 :107_c0_0 :107_c1_0"/>
    <junction id=":107_10_1" type="internal" x="576.44" y="495.17" incLanes=":107_1_1" intLanes=":107_5_0 :107_6_0 :107_6_1 :107_8_0 :107_c0_0 :107_c1_0"/>
    <junction id=":107_11_0" type="internal" x="583.70" y="497.94" incLanes=":107_3_0" intLanes=":107_8_0 :107_c0_0 :107_c1_0"/>
    <junction id=":107_11_1" type="internal" x="581.06" y="499.90" incLanes=":107_3_1" intLanes=":107_8_0 :107_c0_0 :107_c1_0"/>
    <junction id=":107_12_0" type="internal" x="579.01" y="495.10" incLanes=":107_5_0 -138_1 -138_2" intLanes=":107_1_0 :107_1_1 :107_8_0 :107_c1_0 :107_c2_0"/>
    <junction id=":107_13_0" type="internal" x="571.39" y="494.48" incLanes=":107_6_0" intLanes=":107_1_0 :107_1_1 :107_c1_0 :107_c2_0"/>
    <junction id=":107_13_1" type="internal" x="575.26" y="495.01" incLanes=":107_6_1" intLanes=":107_1_0 :107_1_1 :107_c1_0 :107_c2_0"/>
    <junction id=":107_14_0" type="internal" x="580.52" y="500.26" incLanes=":107_8_0" intLanes=":107_1_0 :107_1_1 :107_3_0 :107_3_1 :107_5_0 :107_c0_0 :107_c2_0"/>
    <junction id=":110_15_0" type="internal" x="439.08" y="73.60" incLanes=":110_0_0" intLanes=":110_5_0 :110_5_1 :110_10_0 :110_c0_0 :110_c3_0"/>
    <junction id=":110_16_0" type="internal" x="439.06" y="70.66" incLanes=":110_3_0 -1044_1" intLanes=":110_5_0 :110_5_1 :110_7_0 :110_8_0 :110_9_0 :110_12_0 :110_12_1 :110_14_0 :110_c0_0 :110_c1_0"/>
    <junction id=":110_17_0" type="internal" x="441.95" y="67.69" incLanes=":110_4_0" intLanes=":110_9_0 :110_14_0 :110_c0_0 :110_c1_0"/>
    <junction id=":110_18_0" type="internal" x="436.89" y="62.81" incLanes=":110_7_0 111_1 111_2" intLanes=":110_1_0 :110_1_1 :110_3_0 :110_9_0 :110_10_0 :110_11_0 :110_12_0 :110_12_1 :110_c1_0 :110_c2_0"/>
    <junction id=":110_19_0" type="internal" x="430.01" y="61.26" incLanes=":110_8_0" intLanes=":110_3_0 :110_12_0 :110_12_1 :110_c1_0 :110_c2_0"/>
    <junction id=":110_20_0" type="internal" x="429.73" y="64.26" incLanes=":110_10_0 -1036_1" intLanes=":110_0_0 :110_1_0 :110_1_1 :110_5_0 :110_5_1 :110_7_0 :110_12_0 :110_12_1 :110_14_0 :110_c2_0 :110_c3_0"/>
    <junction id=":110_21_0" type="internal" x="425.04" y="68.73" incLanes=":110_11_0" intLanes=":110_1_0 :110_1_1 :110_7_0 :110_c2_0 :110_c3_0"/>
    <junction id=":110_22_0" type="internal" x="432.51" y="71.72" incLanes=":110_14_0 -1040_1 -1040_2" intLanes=":110_1_0 :110_1_1 :110_3_0 :110_4_0 :110_5_0 :110_5_1 :110_9_0 :110_10_0 :110_c0_0 :110_c3_0"/>
    <junction id=":114_15_0" type="internal" x="447.22" y="659.38" incLanes=":114_0_0" intLanes=":114_5_0 :114_10_0 :114_c0_0 :114_c3_0"/>
    <junction id=":114_16_0" type="internal" x="457.10" y="652.18" incLanes=":114_3_0 -155_1" intLanes=":114_5_0 :114_6_0 :114_7_0 :114_8_0 :114_8_1 :114_12_0 :114_12_1 :114_14_0 :114_c0_0 :114_c1_0"/>
    <junction id=":114_17_0" type="internal" x="461.32" y="647.76" incLanes=":114_4_0" intLanes=":114_8_0 :114_8_1 :114_14_0 :114_c0_0 :114_c1_0"/>
    <junction id=":114_18_0" type="internal" x="445.16" y="656.40" incLanes=":114_5_0" intLanes=":114_0_0 :114_1_0 :114_1_1 :114_3_0 :114_8_0 :114_8_1 :114_10_0 :114_14_0 :114_c1_0 :114_c3_0"/>
    <junction id=":114_19_0" type="internal" x="455.29" y="643.68" incLanes=":114_6_0 -147_1 -147_2" intLanes=":114_1_0 :114_1_1 :114_3_0 :114_8_0 :114_8_1 :114_10_0 :114_11_0 :114_12_0 :114_12_1 :114_c1_0 :114_c2_0"/>
    <junction id=":114_20_0" type="internal" x="448.54" y="641.26" incLanes=":114_7_0" intLanes=":114_3_0 :114_12_0 :114_12_1 :114_c1_0 :114_c2_0"/>
    <junction id=":114_21_0" type="internal" x="445.20" y="642.83" incLanes=":114_10_0 -143_1" intLanes=":114_0_0 :114_1_0 :114_1_1 :114_5_0 :114_6_0 :114_12_0 :114_12_1 :114_14_0 :114_c2_0 :114_c3_0"/>
    <junction id=":114_22_0" type="internal" x="440.98" y="648.16" incLanes=":114_11_0" intLanes=":114_1_0 :114_1_1 :114_6_0 :114_c2_0 :114_c3_0"/>
    <junction id=":114_23_0" type="internal" x="449.83" y="641.47" incLanes=":114_12_0" intLanes=":114_1_0 :114_1_1 :114_3_0 :114_6_0 :114_7_0 :114_8_0 :114_8_1 :114_10_0 :114_c1_0 :114_c3_0"/>
    <junction id=":114_23_1" type="internal" x="453.02" y="641.99" incLanes=":114_12_1" intLanes=":114_1_0 :114_1_1 :114_3_0 :114_6_0 :114_7_0 :114_8_0 :114_8_1 :114_10_0 :114_c1_0 :114_c3_0"/>
    <junction id=":114_24_0" type="internal" x="444.41" y="653.82" incLanes=":114_14_0 115_1" intLanes=":114_1_0 :114_1_1 :114_3_0 :114_4_0 :114_5_0 :114_8_0 :114_8_1 :114_10_0 :114_c0_0 :114_c3_0"/>
    <junction id=":121_6_0" type="internal" x="722.06" y="428.66" incLanes=":121_1_0 122_1" intLanes=":121_3_0 :121_4_0 :121_5_0 :121_c0_0 :121_c1_0"/>
    <junction id=":121_7_0" type="internal" x="722.89" y="420.15" incLanes=":121_4_0" intLanes=":121_1_0 :121_c1_0 :121_c2_0"/>
    <junction id=":131_14_0" type="internal" x="824.36" y="283.84" incLanes=":131_0_0" intLanes=":131_5_0 :131_9_0 :131_c0_0 :131_c3_0"/>
    <junction id=":131_15_0" type="internal" x="829.09" y="271.57" incLanes=":131_3_0 132_1" intLanes=":131_5_0 :131_6_0 :131_7_0 :131_8_0 :131_11_0 :131_11_1 :131_13_0 :131_c0_0 :131_c1_0"/>
    <junction id=":131_16_0" type="internal" x="828.89" y="267.25" incLanes=":131_4_0" intLanes=":131_8_0 :131_13_0 :131_c0_0 :131_c1_0"/>
    <junction id=":131_17_0" type="internal" x="822.40" y="269.59" incLanes=":131_6_0 885_1" intLanes=":131_1_0 :131_1_1 :131_3_0 :131_8_0 :131_9_0 :131_10_0 :131_11_0 :131_11_1 :131_c1_0 :131_c2_0"/>
    <junction id=":131_18_0" type="internal" x="816.17" y="269.28" incLanes=":131_7_0" intLanes=":131_3_0 :131_11_0 :131_11_1 :131_c1_0 :131_c2_0"/>
    <junction id=":131_19_0" type="internal" x="815.93" y="275.76" incLanes=":131_9_0 -891_1 -891_2" intLanes=":131_0_0 :131_1_0 :131_1_1 :131_5_0 :131_6_0 :131_11_0 :131_11_1 :131_13_0 :131_c2_0 :131_c3_0"/>
    <junction id=":131_20_0" type="internal" x="817.36" y="282.23" incLanes=":131_10_0" intLanes=":131_1_0 :131_1_1 :131_6_0 :131_c2_0 :131_c3_0"/>
    <junction id=":131_21_0" type="internal" x="822.65" y="278.18" incLanes=":131_13_0 -893_1" intLanes=":131_1_0 :131_1_1 :131_3_0 :131_4_0 :131_5_0 :131_8_0 :131_9_0 :131_c0_0 :131_c3_0"/>
    <junction id=":133_6_0" type="internal" x="635.28" y="255.57" incLanes=":133_1_0 -469_1 -469_2" intLanes=":133_3_0 :133_4_0 :133_5_0 :133_c0_0 :133_c1_0"/>
    <junction id=":133_7_0" type="internal" x="639.11" y="252.07" incLanes=":133_2_0" intLanes=":133_5_0 :133_c0_0 :133_c1_0"/>
    <junction id=":133_8_0" type="internal" x="627.60" y="242.98" incLanes=":133_3_0" intLanes=":133_0_0 :133_1_0 :133_5_0 :133_c1_0 :133_c2_0"/>
    <junction id=":133_9_0" type="internal" x="636.56" y="241.90" incLanes=":133_4_0" intLanes=":133_1_0 :133_c1_0 :133_c2_0"/>
    <junction id=":137_13_0" type="internal" x="642.71" y="600.79" incLanes=":137_0_0" intLanes=":137_5_0 :137_9_0 :137_c0_0 :137_c3_0"/>
    <junction id=":137_14_0" type="internal" x="651.99" y="599.86" incLanes=":137_3_0 138_1" intLanes=":137_5_0 :137_6_0 :137_7_0 :137_8_0 :137_11_0 :137_12_0 :137_c0_0 :137_c1_0"/>
    <junction id=":137_15_0" type="internal" x="656.52" y="598.78" incLanes=":137_4_0" intLanes=":137_8_0 :137_12_0 :137_c0_0 :137_c1_0"/>
    <junction id=":137_16_0" type="internal" x="654.72" y="591.73" incLanes=":137_6_0 -917_1" intLanes=":137_1_0 :137_1_1 :137_3_0 :137_8_0 :137_9_0 :137_10_0 :137_11_0 :137_c1_0 :137_c2_0"/>
    <junction id=":137_17_0" type="internal" x="653.34" y="587.62" incLanes=":137_7_0" intLanes=":137_3_0 :137_11_0 :137_c1_0 :137_c2_0"/>
    <junction id=":137_18_0" type="internal" x="647.65" y="590.75" incLanes=":137_9_0 -933_1" intLanes=":137_0_0 :137_1_0 :137_1_1 :137_5_0 :137_6_0 :137_11_0 :137_12_0 :137_c2_0 :137_c3_0"/>
    <junction id=":137_19_0" type="internal" x="642.01" y="594.59" incLanes=":137_10_0" intLanes=":137_1_0 :137_1_1 :137_6_0 :137_c2_0 :137_c3_0"/>
    <junction id=":137_20_0" type="internal" x="645.01" y="597.38" incLanes=":137_12_0 -929_1" intLanes=":137_1_0 :137_1_1 :137_3_0 :137_4_0 :137_5_0 :137_8_0 :137_9_0 :137_c0_0 :137_c3_0"/>
    <junction id=":14_7_0" type="internal" x="354.20" y="415.10" incLanes=":14_1_0 15_1 15_2" intLanes=":14_3_0 :14_4_0 :14_4_1 :14_6_0 :14_c0_0 :14_c1_0"/>
    <junction id=":14_8_0" type="internal" x="353.78" y="403.49" incLanes=":14_4_0" intLanes=":14_1_0 :14_c1_0 :14_c2_0"/>
    <junction id=":14_8_1" type="internal" x="356.89" y="405.85" incLanes=":14_4_1" intLanes=":14_1_0 :14_c1_0 :14_c2_0"/>
    <junction id=":142_13_0" type="internal" x="520.08" y="708.47" incLanes=":142_0_0" intLanes=":142_4_0 :142_9_0 :142_c0_0 :142_c3_0"/>
    <junction id=":142_14_0" type="internal" x="517.82" y="700.36" incLanes=":142_1_0" intLanes=":142_4_0 :142_5_0 :142_9_0 :142_10_0 :142_11_0 :142_12_0 :142_c0_0 :142_c2_0"/>
    <junction id=":142_15_0" type="internal" x="519.35" y="707.45" incLanes=":142_4_0" intLanes=":142_0_0 :142_1_0 :142_2_0 :142_7_0 :142_7_1 :142_9_0 :142_12_0 :142_c1_0 :142_c3_0"/>
    <junction id=":142_16_0" type="internal" x="526.65" y="697.17" incLanes=":142_5_0 -578_1" intLanes=":142_1_0 :142_2_0 :142_7_0 :142_7_1 :142_9_0 :142_10_0 :142_11_0 :142_c1_0 :142_c2_0"/>
    <junction id=":142_17_0" type="internal" x="523.99" y="693.87" incLanes=":142_6_0" intLanes=":142_2_0 :142_11_0 :142_c1_0 :142_c2_0"/>
    <junction id=":142_18_0" type="internal" x="520.26" y="698.99" incLanes=":142_9_0 -576_1" intLanes=":142_0_0 :142_1_0 :142_4_0 :142_5_0 :142_11_0 :142_12_0 :142_c2_0 :142_c3_0"/>
    <junction id=":142_19_0" type="internal" x="517.28" y="701.04" incLanes=":142_10_0" intLanes=":142_1_0 :142_5_0 :142_c2_0 :142_c3_0"/>
    <junction id=":142_20_0" type="internal" x="517.72" y="705.57" incLanes=":142_12_0 -584_1" intLanes=":142_1_0 :142_2_0 :142_3_0 :142_4_0 :142_7_0 :142_7_1 :142_9_0 :142_c0_0 :142_c3_0"/>
    <junction id=":154_15_0" type="internal" x="368.56" y="614.52" incLanes=":154_0_0" intLanes=":154_5_0 :154_5_1 :154_10_0 :154_c0_0 :154_c3_0"/>
    <junction id=":154_16_0" type="internal" x="373.37" y="606.70" incLanes=":154_3_0 -595_1" intLanes=":154_5_0 :154_5_1 :154_7_0 :154_8_0 :154_9_0 :154_12_0 :154_12_1 :154_14_0 :154_c0_0 :154_c1_0"/>
    <junction id=":154_17_0" type="internal" x="375.68" y="604.38" incLanes=":154_4_0" intLanes=":154_9_0 :154_14_0 :154_c0_0 :154_c1_0"/>
    <junction id=":154_18_0" type="internal" x="371.79" y="601.03" incLanes=":154_7_0 -591_1" intLanes=":154_1_0 :154_1_1 :154_3_0 :154_9_0 :154_10_0 :154_11_0 :154_12_0 :154_12_1 :154_c1_0 :154_c2_0"/>
    <junction id=":154_19_0" type="internal" x="365.35" y="598.88" incLanes=":154_8_0" intLanes=":154_3_0 :154_12_0 :154_12_1 :154_c1_0 :154_c2_0"/>
    <junction id=":154_20_0" type="internal" x="362.89" y="601.58" incLanes=":154_10_0 155_1 155_2" intLanes=":154_0_0 :154_1_0 :154_1_1 :154_5_0 :154_5_1 :154_7_0 :154_12_0 :154_12_1 :154_14_0 :154_c2_0 :154_c3_0"/>
    <junction id=":154_21_0" type="internal" x="361.31" y="608.15" incLanes=":154_11_0" intLanes=":154_1_0 :154_1_1 :154_7_0 :154_c2_0 :154_c3_0"/>
    <junction id=":154_22_0" type="internal" x="365.24" y="608.80" incLanes=":154_14_0 -593_1" intLanes=":154_1_0 :154_1_1 :154_3_0 :154_4_0 :154_5_0 :154_5_1 :154_9_0 :154_10_0 :154_c0_0 :154_c3_0"/>
    <junction id=":259_14_0" type="internal" x="116.23" y="410.27" incLanes=":259_0_0" intLanes=":259_5_0 :259_9_0 :259_c0_0 :259_c3_0"/>
    <junction id=":259_15_0" type="internal" x="110.59" y="396.16" incLanes=":259_1_0" intLanes=":259_5_0 :259_6_0 :259_9_0 :259_10_0 :259_11_0 :259_11_1 :259_13_0 :259_c0_0 :259_c2_0"/>
    <junction id=":259_15_1" type="internal" x="113.64" y="395.19" incLanes=":259_1_1" intLanes=":259_5_0 :259_6_0 :259_9_0 :259_10_0 :259_11_0 :259_11_1 :259_13_0 :259_c0_0 :259_c2_0"/>
    <junction id=":259_16_0" type="internal" x="122.73" y="406.59" incLanes=":259_3_0 -704_1" intLanes=":259_5_0 :259_6_0 :259_7_0 :259_8_0 :259_11_0 :259_11_1 :259_13_0 :259_c0_0 :259_c1_0"/>
    <junction id=":259_17_0" type="internal" x="127.24" y="405.42" incLanes=":259_4_0" intLanes=":259_8_0 :259_13_0 :259_c0_0 :259_c1_0"/>
    <junction id=":259_18_0" type="internal" x="123.91" y="399.73" incLanes=":259_6_0 -700_1 -700_2" intLanes=":259_1_0 :259_1_1 :259_3_0 :259_8_0 :259_9_0 :259_10_0 :259_11_0 :259_11_1 :259_c1_0 :259_c2_0"/>
    <junction id=":259_19_0" type="internal" x="119.56" y="394.59" incLanes=":259_7_0" intLanes=":259_3_0 :259_11_0 :259_11_1 :259_c1_0 :259_c2_0"/>
    <junction id=":259_20_0" type="internal" x="126.82" y="406.33" incLanes=":259_8_0" intLanes=":259_3_0 :259_4_0 :259_5_0 :259_6_0 :259_11_0 :259_11_1 :259_13_0 :259_c0_0 :259_c2_0"/>
    <junction id=":259_21_0" type="internal" x="116.02" y="394.45" incLanes=":259_9_0 -740_1 -740_2" intLanes=":259_0_0 :259_1_0 :259_1_1 :259_5_0 :259_6_0 :259_11_0 :259_11_1 :259_13_0 :259_c2_0 :259_c3_0"/>
    <junction id=":259_22_0" type="internal" x="110.00" y="396.35" incLanes=":259_10_0" intLanes=":259_1_0 :259_1_1 :259_6_0 :259_c2_0 :259_c3_0"/>
    <junction id=":259_23_0" type="internal" x="114.61" y="405.93" incLanes=":259_13_0 260_1" intLanes=":259_1_0 :259_1_1 :259_3_0 :259_4_0 :259_5_0 :259_8_0 :259_9_0 :259_c0_0 :259_c3_0"/>
    <junction id=":270_13_0" type="internal" x="183.89" y="133.35" incLanes=":270_0_0" intLanes=":270_5_0 :270_9_0 :270_c0_0 :270_c3_0"/>
    <junction id=":270_14_0" type="internal" x="190.18" y="132.50" incLanes=":270_3_0 -849_1" intLanes=":270_5_0 :270_6_0 :270_7_0 :270_8_0 :270_11_0 :270_12_0 :270_c0_0 :270_c1_0"/>
    <junction id=":270_15_0" type="internal" x="193.92" y="131.86" incLanes=":270_4_0" intLanes=":270_8_0 :270_12_0 :270_c0_0 :270_c1_0"/>
    <junction id=":270_16_0" type="internal" x="193.53" y="128.57" incLanes=":270_6_0 -883_1" intLanes=":270_1_0 :270_1_1 :270_3_0 :270_8_0 :270_9_0 :270_10_0 :270_11_0 :270_c1_0 :270_c2_0"/>
    <junction id=":270_17_0" type="internal" x="194.76" y="125.64" incLanes=":270_7_0" intLanes=":270_3_0 :270_11_0 :270_c1_0 :270_c2_0"/>
    <junction id=":270_18_0" type="internal" x="187.35" y="121.66" incLanes=":270_9_0 271_1 271_2" intLanes=":270_0_0 :270_1_0 :270_1_1 :270_5_0 :270_6_0 :270_11_0 :270_12_0 :270_c2_0 :270_c3_0"/>
    <junction id=":270_19_0" type="internal" x="180.85" y="124.32" incLanes=":270_10_0" intLanes=":270_1_0 :270_1_1 :270_6_0 :270_c2_0 :270_c3_0"/>
    <junction id=":270_20_0" type="internal" x="184.12" y="129.23" incLanes=":270_12_0 -843_1" intLanes=":270_1_0 :270_1_1 :270_3_0 :270_4_0 :270_5_0 :270_8_0 :270_9_0 :270_c0_0 :270_c3_0"/>
    <junction id=":274_12_0" type="internal" x="783.80" y="484.90" incLanes=":274_3_0" intLanes=":274_7_0 :274_11_0 :274_c0_0 :274_c1_0"/>
    <junction id=":274_13_0" type="internal" x="772.82" y="484.03" incLanes=":274_4_0" intLanes=":274_0_0 :274_1_0 :274_2_0 :274_7_0 :274_8_0 :274_11_0 :274_c1_0 :274_c3_0"/>
    <junction id=":274_14_0" type="internal" x="776.14" y="476.48" incLanes=":274_7_0 -1473_1" intLanes=":274_2_0 :274_3_0 :274_4_0 :274_5_0 :274_10_0 :274_11_0 :274_c0_0 :274_c2_0"/>
    <junction id=":274_15_0" type="internal" x="773.95" y="474.70" incLanes=":274_8_0 -1473_1" intLanes=":274_0_0 :274_1_0 :274_4_0 :274_5_0 :274_10_0 :274_11_0 :274_c2_0 :274_c3_0"/>
    <junction id=":320_6_0" type="internal" x="819.05" y="375.75" incLanes=":320_1_0 321_1" intLanes=":320_3_0 :320_4_0 :320_5_0 :320_c0_0 :320_c1_0"/>
    <junction id=":320_7_0" type="internal" x="812.28" y="367.59" incLanes=":320_4_0" intLanes=":320_1_0 :320_c1_0 :320_c2_0"/>
    <junction id=":34_14_0" type="internal" x="332.18" y="254.68" incLanes=":34_0_0" intLanes=":34_5_0 :34_10_0 :34_c0_0 :34_c3_0"/>
    <junction id=":34_15_0" type="internal" x="332.97" y="250.32" incLanes=":34_2_0 -42_1 -42_2" intLanes=":34_5_0 :34_6_0 :34_7_0 :34_8_0 :34_8_1 :34_12_0 :34_13_0 :34_c0_0 :34_c1_0"/>
    <junction id=":34_16_0" type="internal" x="328.53" y="252.63" incLanes=":34_5_0" intLanes=":34_0_0 :34_1_0 :34_2_0 :34_8_0 :34_8_1 :34_10_0 :34_13_0 :34_c1_0 :34_c3_0"/>
    <junction id=":34_17_0" type="internal" x="328.69" y="237.76" incLanes=":34_6_0 35_1" intLanes=":34_1_0 :34_2_0 :34_8_0 :34_8_1 :34_10_0 :34_11_0 :34_12_0 :34_c1_0 :34_c2_0"/>
    <junction id=":34_18_0" type="internal" x="321.83" y="238.41" incLanes=":34_7_0" intLanes=":34_2_0 :34_12_0 :34_c1_0 :34_c2_0"/>
    <junction id=":34_19_0" type="internal" x="323.25" y="245.32" incLanes=":34_10_0 -46_1" intLanes=":34_0_0 :34_1_0 :34_5_0 :34_6_0 :34_12_0 :34_13_0 :34_c2_0 :34_c3_0"/>
    <junction id=":34_20_0" type="internal" x="319.64" y="247.61" incLanes=":34_11_0" intLanes=":34_1_0 :34_6_0 :34_c2_0 :34_c3_0"/>
    <junction id=":34_21_0" type="internal" x="326.00" y="237.31" incLanes=":34_12_0" intLanes=":34_1_0 :34_2_0 :34_6_0 :34_7_0 :34_8_0 :34_8_1 :34_10_0 :34_c1_0 :34_c3_0"/>
    <junction id=":34_22_0" type="internal" x="326.01" y="252.18" incLanes=":34_13_0 -50_1 -50_2" intLanes=":34_1_0 :34_2_0 :34_3_0 :34_3_1 :34_5_0 :34_8_0 :34_8_1 :34_10_0 :34_c0_0 :34_c3_0"/>
    <junction id=":4_6_0" type="internal" x="206.24" y="319.61" incLanes=":4_2_0" intLanes=":4_c0_0 :4_c1_0"/>
    <junction id=":4_7_0" type="internal" x="198.97" y="323.59" incLanes=":4_5_0 -52_1" intLanes=":4_1_0 :4_3_0 :4_c0_0 :4_c2_0"/>
    <junction id=":41_7_0" type="internal" x="223.99" y="228.51" incLanes=":41_2_0" intLanes=":41_c0_0 :41_c1_0"/>
    <junction id=":41_8_0" type="internal" x="219.13" y="237.50" incLanes=":41_6_0 -271_1" intLanes=":41_1_0 :41_3_0 :41_c0_0 :41_c2_0"/>
    <junction id=":45_13_0" type="internal" x="424.98" y="325.07" incLanes=":45_0_0" intLanes=":45_4_0 :45_9_0 :45_c0_0 :45_c3_0"/>
    <junction id=":45_14_0" type="internal" x="430.71" y="322.10" incLanes=":45_2_0 46_1 46_2" intLanes=":45_4_0 :45_5_0 :45_6_0 :45_7_0 :45_7_1 :45_11_0 :45_12_0 :45_c0_0 :45_c1_0"/>
    <junction id=":45_15_0" type="internal" x="436.96" y="318.86" incLanes=":45_3_0" intLanes=":45_7_0 :45_7_1 :45_12_0 :45_c0_0 :45_c1_0"/>
    <junction id=":45_16_0" type="internal" x="432.46" y="314.63" incLanes=":45_5_0 54_1" intLanes=":45_1_0 :45_2_0 :45_7_0 :45_7_1 :45_9_0 :45_10_0 :45_11_0 :45_c1_0 :45_c2_0"/>
    <junction id=":45_17_0" type="internal" x="432.73" y="310.49" incLanes=":45_6_0" intLanes=":45_2_0 :45_11_0 :45_c1_0 :45_c2_0"/>
    <junction id=":45_18_0" type="internal" x="424.40" y="313.08" incLanes=":45_9_0 -64_1" intLanes=":45_0_0 :45_1_0 :45_4_0 :45_5_0 :45_11_0 :45_12_0 :45_c2_0 :45_c3_0"/>
    <junction id=":45_19_0" type="internal" x="420.40" y="315.89" incLanes=":45_10_0" intLanes=":45_1_0 :45_5_0 :45_c2_0 :45_c3_0"/>
    <junction id=":45_20_0" type="internal" x="424.86" y="320.48" incLanes=":45_12_0 -58_1" intLanes=":45_1_0 :45_2_0 :45_3_0 :45_4_0 :45_7_0 :45_7_1 :45_9_0 :45_c0_0 :45_c3_0"/>
    <junction id=":468_13_0" type="internal" x="591.01" y="135.86" incLanes=":468_0_0" intLanes=":468_4_0 :468_9_0 :468_c0_0 :468_c3_0"/>
    <junction id=":468_14_0" type="internal" x="599.52" y="138.21" incLanes=":468_2_0 -916_1" intLanes=":468_4_0 :468_5_0 :468_6_0 :468_7_0 :468_7_1 :468_11_0 :468_12_0 :468_c0_0 :468_c1_0"/>
    <junction id=":468_15_0" type="internal" x="605.68" y="137.04" incLanes=":468_3_0" intLanes=":468_7_0 :468_7_1 :468_12_0 :468_c0_0 :468_c1_0"/>
    <junction id=":468_16_0" type="internal" x="592.44" y="132.46" incLanes=":468_4_0" intLanes=":468_0_0 :468_1_0 :468_2_0 :468_7_0 :468_7_1 :468_9_0 :468_12_0 :468_c1_0 :468_c3_0"/>
    <junction id=":468_17_0" type="internal" x="601.14" y="131.48" incLanes=":468_5_0 -910_1" intLanes=":468_1_0 :468_2_0 :468_7_0 :468_7_1 :468_9_0 :468_10_0 :468_11_0 :468_c1_0 :468_c2_0"/>
    <junction id=":468_18_0" type="internal" x="603.63" y="128.50" incLanes=":468_6_0" intLanes=":468_2_0 :468_11_0 :468_c1_0 :468_c2_0"/>
    <junction id=":468_19_0" type="internal" x="600.34" y="126.90" incLanes=":468_9_0 469_1" intLanes=":468_0_0 :468_1_0 :468_4_0 :468_5_0 :468_11_0 :468_12_0 :468_c2_0 :468_c3_0"/>
    <junction id=":468_20_0" type="internal" x="596.77" y="124.85" incLanes=":468_10_0" intLanes=":468_1_0 :468_5_0 :468_c2_0 :468_c3_0"/>
    <junction id=":468_21_0" type="internal" x="603.80" y="128.87" incLanes=":468_11_0" intLanes=":468_1_0 :468_2_0 :468_5_0 :468_6_0 :468_7_0 :468_7_1 :468_9_0 :468_c1_0 :468_c3_0"/>
    <junction id=":468_22_0" type="internal" x="593.46" y="130.18" incLanes=":468_12_0 -900_1" intLanes=":468_1_0 :468_2_0 :468_3_0 :468_4_0 :468_7_0 :468_7_1 :468_9_0 :468_c0_0 :468_c3_0"/>
    <junction id=":49_7_0" type="internal" x="293.90" y="130.68" incLanes=":49_0_0" intLanes=":49_4_0 :49_c0_0 :49_c2_0"/>
    <junction id=":49_8_0" type="internal" x="300.39" y="125.62" incLanes=":49_4_0 50_1 50_2" intLanes=":49_0_0 :49_1_0 :49_6_0 :49_c1_0 :49_c2_0"/>
    <junction id=":49_9_0" type="internal" x="295.41" y="125.03" incLanes=":49_5_0" intLanes=":49_1_0 :49_c1_0 :49_c2_0"/>
    <junction id=":49_10_0" type="internal" x="298.91" y="128.10" incLanes=":49_6_0" intLanes=":49_1_0 :49_2_0 :49_2_1 :49_4_0 :49_c0_0 :49_c2_0"/>
    <junction id=":57_13_0" type="internal" x="512.01" y="275.71" incLanes=":57_0_0" intLanes=":57_5_0 :57_9_0 :57_c0_0 :57_c3_0"/>
    <junction id=":57_14_0" type="internal" x="513.89" y="260.53" incLanes=":57_2_0" intLanes=":57_5_0 :57_6_0 :57_7_0 :57_8_0 :57_11_0 :57_12_0 :57_c0_0 :57_c1_0"/>
    <junction id=":57_15_0" type="internal" x="516.32" y="262.20" incLanes=":57_5_0 -71_1 -71_2" intLanes=":57_0_0 :57_1_0 :57_2_0 :57_8_0 :57_9_0 :57_12_0 :57_c1_0 :57_c3_0"/>
    <junction id=":57_16_0" type="internal" x="516.34" y="261.41" incLanes=":57_6_0 -71_1 -71_2" intLanes=":57_1_0 :57_2_0 :57_8_0 :57_9_0 :57_10_0 :57_11_0 :57_c1_0 :57_c2_0"/>
    <junction id=":57_17_0" type="internal" x="512.87" y="260.47" incLanes=":57_7_0" intLanes=":57_2_0 :57_11_0 :57_c1_0 :57_c2_0"/>
    <junction id=":57_18_0" type="internal" x="509.72" y="271.64" incLanes=":57_9_0" intLanes=":57_0_0 :57_1_0 :57_5_0 :57_6_0 :57_11_0 :57_12_0 :57_c2_0 :57_c3_0"/>
    <junction id=":57_19_0" type="internal" x="507.88" y="265.87" incLanes=":57_10_0" intLanes=":57_1_0 :57_6_0 :57_c2_0 :57_c3_0"/>
    <junction id=":57_20_0" type="internal" x="513.39" y="260.50" incLanes=":57_11_0" intLanes=":57_1_0 :57_2_0 :57_6_0 :57_7_0 :57_8_0 :57_9_0 :57_c1_0 :57_c3_0"/>
    <junction id=":57_21_0" type="internal" x="519.03" y="271.57" incLanes=":57_12_0" intLanes=":57_1_0 :57_2_0 :57_3_0 :57_3_1 :57_5_0 :57_8_0 :57_9_0 :57_c0_0 :57_c3_0"/>
    <junction id=":63_7_0" type="internal" x="495.37" y="412.55" incLanes=":63_2_0" intLanes=":63_6_0 :63_c0_0 :63_c1_0"/>
    <junction id=":63_8_0" type="internal" x="490.34" y="420.66" incLanes=":63_6_0 64_1 64_2" intLanes=":63_1_0 :63_2_0 :63_3_0 :63_c0_0 :63_c2_0"/>
    <junction id=":70_14_0" type="internal" x="597.09" y="390.01" incLanes=":70_0_0" intLanes=":70_4_0 :70_4_1 :70_9_0 :70_c0_0 :70_c3_0"/>
    <junction id=":70_15_0" type="internal" x="589.38" y="377.15" incLanes=":70_2_0" intLanes=":70_4_0 :70_4_1 :70_6_0 :70_7_0 :70_8_0 :70_11_0 :70_11_1 :70_13_0 :70_c0_0 :70_c1_0"/>
    <junction id=":70_16_0" type="internal" x="596.59" y="374.30" incLanes=":70_3_0" intLanes=":70_8_0 :70_13_0 :70_c0_0 :70_c1_0"/>
    <junction id=":70_17_0" type="internal" x="584.22" y="385.76" incLanes=":70_6_0" intLanes=":70_1_0 :70_2_0 :70_8_0 :70_9_0 :70_10_0 :70_11_0 :70_11_1 :70_c1_0 :70_c2_0"/>
    <junction id=":70_18_0" type="internal" x="584.84" y="380.28" incLanes=":70_7_0" intLanes=":70_2_0 :70_11_0 :70_11_1 :70_c1_0 :70_c2_0"/>
    <junction id=":70_19_0" type="internal" x="593.24" y="389.49" incLanes=":70_9_0" intLanes=":70_0_0 :70_1_0 :70_4_0 :70_4_1 :70_6_0 :70_11_0 :70_11_1 :70_13_0 :70_c2_0 :70_c3_0"/>
    <junction id=":70_20_0" type="internal" x="584.69" y="387.09" incLanes=":70_10_0" intLanes=":70_1_0 :70_6_0 :70_c2_0 :70_c3_0"/>
    <junction id=":70_21_0" type="internal" x="597.76" y="375.69" incLanes=":70_13_0" intLanes=":70_1_0 :70_2_0 :70_3_0 :70_4_0 :70_4_1 :70_8_0 :70_9_0 :70_c0_0 :70_c3_0"/>
    <junction id=":739_7_0" type="internal" x="207.39" y="456.63" incLanes=":739_0_0" intLanes=":739_c0_0 :739_c2_0"/>
    <junction id=":739_8_0" type="internal" x="204.63" y="443.72" incLanes=":739_4_0 -1364_1" intLanes=":739_1_0 :739_6_0 :739_c1_0 :739_c2_0"/>
    <junction id=":76_3_0" type="internal" x="408.71" y="195.54" incLanes=":76_2_0" intLanes=":76_c0_0"/>
    <junction id=":84_6_0" type="internal" x="475.96" y="539.87" incLanes=":84_0_0" intLanes=":84_3_0 :84_c0_0 :84_c2_0"/>
    <junction id=":84_7_0" type="internal" x="473.42" y="524.15" incLanes=":84_1_0" intLanes=":84_3_0 :84_4_0 :84_5_0 :84_c0_0 :84_c1_0"/>
    <junction id=":84_8_0" type="internal" x="478.96" y="526.33" incLanes=":84_2_0" intLanes=":84_c0_0 :84_c1_0"/>
    <junction id=":84_9_0" type="internal" x="471.30" y="538.67" incLanes=":84_5_0 85_1" intLanes=":84_1_0 :84_3_0 :84_c0_0 :84_c2_0"/>
    <junction id=":882_7_0" type="internal" x="93.11" y="167.05" incLanes=":882_0_0" intLanes=":882_3_0 :882_c0_0 :882_c2_0"/>
    <junction id=":882_8_0" type="internal" x="102.24" y="161.91" incLanes=":882_1_0" intLanes=":882_3_0 :882_4_0 :882_4_1 :882_6_0 :882_c0_0 :882_c1_0"/>
    <junction id=":882_9_0" type="internal" x="104.77" y="164.70" incLanes=":882_2_0" intLanes=":882_c0_0 :882_c1_0"/>
    <junction id=":882_10_0" type="internal" x="95.21" y="163.13" incLanes=":882_6_0 883_1" intLanes=":882_1_0 :882_3_0 :882_c0_0 :882_c2_0"/>
    <junction id=":886_8_0" type="internal" x="955.87" y="365.11" incLanes=":886_2_0 887_1 887_2" intLanes=":886_4_0 :886_5_0 :886_6_0 :886_6_1 :886_c0_0 :886_c1_0"/>
    <junction id=":886_9_0" type="internal" x="955.42" y="355.00" incLanes=":886_5_0" intLanes=":886_2_0 :886_c1_0 :886_c2_0"/>
    <junction id=":95_13_0" type="internal" x="688.50" y="308.86" incLanes=":95_0_0" intLanes=":95_4_0 :95_4_1 :95_9_0 :95_c0_0 :95_c3_0"/>
    <junction id=":95_14_0" type="internal" x="691.66" y="306.28" incLanes=":95_2_0 -134_1" intLanes=":95_4_0 :95_4_1 :95_6_0 :95_7_0 :95_8_0 :95_11_0 :95_12_0 :95_c0_0 :95_c1_0"/>
    <junction id=":95_15_0" type="internal" x="695.18" y="308.58" incLanes=":95_3_0" intLanes=":95_8_0 :95_12_0 :95_c0_0 :95_c1_0"/>
    <junction id=":95_16_0" type="internal" x="694.58" y="299.65" incLanes=":95_6_0 96_1" intLanes=":95_1_0 :95_2_0 :95_8_0 :95_9_0 :95_10_0 :95_11_0 :95_c1_0 :95_c2_0"/>
    <junction id=":95_17_0" type="internal" x="694.18" y="296.36" incLanes=":95_7_0" intLanes=":95_2_0 :95_11_0 :95_c1_0 :95_c2_0"/>
    <junction id=":95_18_0" type="internal" x="688.36" y="296.07" incLanes=":95_9_0 -122_1" intLanes=":95_0_0 :95_1_0 :95_4_0 :95_4_1 :95_6_0 :95_11_0 :95_12_0 :95_c2_0 :95_c3_0"/>
    <junction id=":95_19_0" type="internal" x="685.29" y="299.38" incLanes=":95_10_0" intLanes=":95_1_0 :95_6_0 :95_c2_0 :95_c3_0"/>
    <junction id=":95_20_0" type="internal" x="684.29" y="303.58" incLanes=":95_12_0 -132_1 -132_2" intLanes=":95_1_0 :95_2_0 :95_3_0 :95_4_0 :95_4_1 :95_8_0 :95_9_0 :95_c0_0 :95_c3_0"/>

    <connection from="-1036" to="-111" fromLane="1" toLane="1" via=":110_0_0" tl="110" linkIndex="0" dir="r" state="o"/>
    <connection from="-1036" to="1044" fromLane="1" toLane="1" via=":110_1_0" tl="110" linkIndex="1" dir="s" state="o"/>
    <connection from="-1036" to="1044" fromLane="1" toLane="2" via=":110_1_1" tl="110" linkIndex="2" dir="s" state="o"/>
    <connection from="-1036" to="1040" fromLane="1" toLane="2" via=":110_3_0" tl="110" linkIndex="3" dir="l" state="o"/>
    <connection from="-1040" to="1036" fromLane="1" toLane="1" via=":110_4_0" tl="110" linkIndex="4" dir="r" state="o"/>
    <connection from="-1040" to="-111" fromLane="1" toLane="1" via=":110_5_0" tl="110" linkIndex="5" dir="s" state="o"/>
    <connection from="-1040" to="-111" fromLane="2" toLane="2" via=":110_5_1" tl="110" linkIndex="6" dir="s" state="o"/>
    <connection from="-1040" to="1044" fromLane="2" toLane="2" via=":110_7_0" tl="110" linkIndex="7" dir="l" state="o"/>
    <connection from="-1044" to="1040" fromLane="1" toLane="1" via=":110_8_0" tl="110" linkIndex="8" dir="r" state="o"/>
    <connection from="-1044" to="1036" fromLane="1" toLane="1" via=":110_9_0" tl="110" linkIndex="9" dir="s" state="o"/>
    <connection from="-1044" to="-111" fromLane="1" toLane="2" via=":110_10_0" tl="110" linkIndex="10" dir="l" state="o"/>
    <connection from="-108" to="92" fromLane="1" toLane="1" via=":70_10_0" tl="70" linkIndex="10" dir="r" state="o"/>
    <connection from="-108" to="-71" fromLane="1" toLane="1" via=":70_11_0" tl="70" linkIndex="11" dir="s" state="o"/>
    <connection from="-108" to="-71" fromLane="1" toLane="2" via=":70_11_1" tl="70" linkIndex="12" dir="s" state="o"/>
    <connection from="-108" to="96" fromLane="2" toLane="1" via=":70_13_0" tl="70" linkIndex="13" dir="L" state="o"/>
    <connection from="-111" to="-77" fromLane="1" toLane="1" via=":76_2_0" dir="r" state="m"/>
    <connection from="-113" to="115" fromLane="1" toLane="1" via=":84_0_0" tl="84" linkIndex="0" dir="r" state="o"/>
    <connection from="-113" to="-85" fromLane="2" toLane="1" via=":84_1_0" tl="84" linkIndex="1" dir="l" state="o"/>
    <connection from="-115" to="-85" fromLane="1" toLane="1" via=":84_4_0" tl="84" linkIndex="4" dir="s" state="o"/>
    <connection from="-115" to="113" fromLane="2" toLane="2" via=":84_5_0" tl="84" linkIndex="5" dir="l" state="o"/>
    <connection from="-1151" to="-593" fromLane="1" toLane="1" via=":592_0_0" dir="s" state="M"/>
    <connection from="-122" to="-96" fromLane="1" toLane="1" via=":95_0_0" tl="95" linkIndex="0" dir="r" state="o"/>
    <connection from="-122" to="134" fromLane="1" toLane="1" via=":95_1_0" tl="95" linkIndex="1" dir="s" state="o"/>
    <connection from="-122" to="132" fromLane="1" toLane="1" via=":95_2_0" tl="95" linkIndex="2" dir="l" state="o"/>
    <connection from="-1254" to="-50" fromLane="1" toLane="1" via=":49_2_0" tl="49" linkIndex="2" dir="s" state="o"/>
    <connection from="-1254" to="-50" fromLane="2" toLane="2" via=":49_2_1" tl="49" linkIndex="3" dir="s" state="o"/>
    <connection from="-1254" to="-843" fromLane="2" toLane="1" via=":49_4_0" tl="49" linkIndex="4" dir="l" state="o"/>
    <connection from="-132" to="122" fromLane="1" toLane="1" via=":95_3_0" tl="95" linkIndex="3" dir="r" state="o"/>
    <connection from="-132" to="-96" fromLane="1" toLane="1" via=":95_4_0" tl="95" linkIndex="4" dir="s" state="o"/>
    <connection from="-132" to="-96" fromLane="2" toLane="2" via=":95_4_1" tl="95" linkIndex="5" dir="s" state="o"/>
    <connection from="-132" to="134" fromLane="2" toLane="1" via=":95_6_0" tl="95" linkIndex="6" dir="l" state="o"/>
    <connection from="-134" to="132" fromLane="1" toLane="1" via=":95_7_0" tl="95" linkIndex="7" dir="r" state="o"/>
    <connection from="-134" to="122" fromLane="1" toLane="1" via=":95_8_0" tl="95" linkIndex="8" dir="s" state="o"/>
    <connection from="-134" to="-96" fromLane="1" toLane="2" via=":95_9_0" tl="95" linkIndex="9" dir="l" state="o"/>
    <connection from="-1360" to="-740" fromLane="1" toLane="1" via=":739_5_0" dir="r" state="s"/>
    <connection from="-1360" to="1364" fromLane="1" toLane="2" via=":739_6_0" dir="l" state="s"/>
    <connection from="-1364" to="1360" fromLane="1" toLane="1" via=":739_0_0" dir="r" state="m"/>
    <connection from="-1364" to="-740" fromLane="1" toLane="2" via=":739_1_0" dir="s" state="M"/>
    <connection from="-138" to="-113" fromLane="1" toLane="1" via=":107_0_0" tl="107" linkIndex="0" dir="r" state="o"/>
    <connection from="-138" to="-108" fromLane="1" toLane="1" via=":107_1_0" tl="107" linkIndex="1" dir="l" state="o"/>
    <connection from="-138" to="-108" fromLane="2" toLane="2" via=":107_1_1" tl="107" linkIndex="2" dir="l" state="o"/>
    <connection from="-143" to="147" fromLane="1" toLane="1" via=":114_0_0" tl="114" linkIndex="0" dir="r" state="o"/>
    <connection from="-143" to="155" fromLane="1" toLane="1" via=":114_1_0" tl="114" linkIndex="1" dir="s" state="o"/>
    <connection from="-143" to="155" fromLane="1" toLane="2" via=":114_1_1" tl="114" linkIndex="2" dir="s" state="o"/>
    <connection from="-143" to="-115" fromLane="1" toLane="2" via=":114_3_0" tl="114" linkIndex="3" dir="l" state="o"/>
    <connection from="-1468" to="-883" fromLane="1" toLane="1" via=":882_4_0" tl="882" linkIndex="4" dir="s" state="o"/>
    <connection from="-1468" to="-883" fromLane="2" toLane="2" via=":882_4_1" tl="882" linkIndex="5" dir="s" state="o"/>
    <connection from="-1468" to="1470" fromLane="2" toLane="2" via=":882_6_0" tl="882" linkIndex="6" dir="l" state="o"/>
    <connection from="-147" to="155" fromLane="1" toLane="1" via=":114_11_0" tl="114" linkIndex="11" dir="r" state="o"/>
    <connection from="-147" to="-115" fromLane="1" toLane="1" via=":114_12_0" tl="114" linkIndex="12" dir="R" state="o"/>
    <connection from="-147" to="-115" fromLane="2" toLane="2" via=":114_12_1" tl="114" linkIndex="13" dir="R" state="o"/>
    <connection from="-147" to="143" fromLane="2" toLane="2" via=":114_14_0" tl="114" linkIndex="14" dir="l" state="o"/>
    <connection from="-1470" to="1468" fromLane="1" toLane="1" via=":882_0_0" tl="882" linkIndex="0" dir="r" state="o"/>
    <connection from="-1470" to="-883" fromLane="2" toLane="2" via=":882_1_0" tl="882" linkIndex="1" dir="l" state="o"/>
    <connection from="-1471" to="-275" fromLane="1" toLane="1" via=":274_9_0" dir="r" state="s"/>
    <connection from="-1471" to="1473" fromLane="1" toLane="1" via=":274_10_0" dir="L" state="s"/>
    <connection from="-1471" to="1565" fromLane="1" toLane="2" via=":274_11_0" dir="l" state="s"/>
    <connection from="-1473" to="1565" fromLane="1" toLane="1" via=":274_3_0" dir="r" state="m"/>
    <connection from="-1473" to="1471" fromLane="1" toLane="1" via=":274_4_0" dir="R" state="M"/>
    <connection from="-1473" to="-275" fromLane="1" toLane="1" via=":274_5_0" dir="s" state="M"/>
    <connection from="-15" to="3" fromLane="1" toLane="1" via=":1_0_0" tl="1" linkIndex="0" dir="r" state="o"/>
    <connection from="-15" to="5" fromLane="1" toLane="1" via=":1_1_0" tl="1" linkIndex="1" dir="s" state="o"/>
    <connection from="-15" to="35" fromLane="1" toLane="1" via=":1_2_0" tl="1" linkIndex="2" dir="l" state="o"/>
    <connection from="-155" to="-115" fromLane="1" toLane="1" via=":114_7_0" tl="114" linkIndex="7" dir="r" state="o"/>
    <connection from="-155" to="143" fromLane="1" toLane="1" via=":114_8_0" tl="114" linkIndex="8" dir="s" state="o"/>
    <connection from="-155" to="143" fromLane="1" toLane="2" via=":114_8_1" tl="114" linkIndex="9" dir="s" state="o"/>
    <connection from="-155" to="147" fromLane="1" toLane="2" via=":114_10_0" tl="114" linkIndex="10" dir="l" state="o"/>
    <connection from="-1565" to="1471" fromLane="1" toLane="1" via=":274_0_0" dir="r" state="s"/>
    <connection from="-1565" to="-275" fromLane="1" toLane="1" via=":274_1_0" dir="s" state="s"/>
    <connection from="-1565" to="1473" fromLane="1" toLane="1" via=":274_2_0" dir="l" state="s"/>
    <connection from="-1573" to="-887" fromLane="1" toLane="1" via=":886_0_0" dir="s" state="M"/>
    <connection from="-1573" to="-887" fromLane="1" toLane="2" via=":886_0_1" dir="s" state="M"/>
    <connection from="-1573" to="1575" fromLane="1" toLane="1" via=":886_2_0" dir="l" state="m"/>
    <connection from="-1575" to="1573" fromLane="1" toLane="1" via=":886_3_0" dir="r" state="s"/>
    <connection from="-1575" to="-887" fromLane="1" toLane="2" via=":886_4_0" dir="l" state="s"/>
    <connection from="-260" to="52" fromLane="1" toLane="1" via=":4_4_0" dir="s" state="M"/>
    <connection from="-260" to="-5" fromLane="2" toLane="2" via=":4_5_0" dir="l" state="m"/>
    <connection from="-271" to="-42" fromLane="1" toLane="1" via=":41_2_0" dir="r" state="m"/>
    <connection from="-271" to="-52" fromLane="1" toLane="1" via=":41_3_0" dir="s" state="M"/>
    <connection from="-275" to="-122" fromLane="1" toLane="1" via=":121_0_0" dir="s" state="M"/>
    <connection from="-275" to="321" fromLane="1" toLane="1" via=":121_1_0" dir="l" state="m"/>
    <connection from="-3" to="5" fromLane="1" toLane="1" via=":1_11_0" tl="1" linkIndex="11" dir="r" state="o"/>
    <connection from="-3" to="35" fromLane="1" toLane="1" via=":1_12_0" tl="1" linkIndex="12" dir="s" state="o"/>
    <connection from="-3" to="15" fromLane="2" toLane="2" via=":1_13_0" tl="1" linkIndex="13" dir="l" state="o"/>
    <connection from="-321" to="275" fromLane="1" toLane="1" via=":121_2_0" dir="r" state="s"/>
    <connection from="-321" to="-122" fromLane="1" toLane="1" via=":121_3_0" dir="l" state="s"/>
    <connection from="-35" to="15" fromLane="1" toLane="1" via=":1_3_0" tl="1" linkIndex="3" dir="r" state="o"/>
    <connection from="-35" to="3" fromLane="1" toLane="1" via=":1_4_0" tl="1" linkIndex="4" dir="s" state="o"/>
    <connection from="-35" to="3" fromLane="2" toLane="2" via=":1_4_1" tl="1" linkIndex="5" dir="s" state="o"/>
    <connection from="-35" to="5" fromLane="2" toLane="1" via=":1_6_0" tl="1" linkIndex="6" dir="l" state="o"/>
    <connection from="-42" to="50" fromLane="1" toLane="1" via=":34_7_0" tl="34" linkIndex="7" dir="r" state="o"/>
    <connection from="-42" to="46" fromLane="1" toLane="1" via=":34_8_0" tl="34" linkIndex="8" dir="s" state="o"/>
    <connection from="-42" to="46" fromLane="2" toLane="2" via=":34_8_1" tl="34" linkIndex="9" dir="s" state="o"/>
    <connection from="-42" to="-35" fromLane="2" toLane="2" via=":34_10_0" tl="34" linkIndex="10" dir="l" state="o"/>
    <connection from="-427" to="-134" fromLane="1" toLane="1" via=":133_2_0" tl="133" linkIndex="2" dir="r" state="o"/>
    <connection from="-427" to="469" fromLane="2" toLane="1" via=":133_3_0" tl="133" linkIndex="3" dir="l" state="o"/>
    <connection from="-46" to="-35" fromLane="1" toLane="1" via=":34_0_0" tl="34" linkIndex="0" dir="r" state="o"/>
    <connection from="-46" to="42" fromLane="1" toLane="1" via=":34_1_0" tl="34" linkIndex="1" dir="s" state="o"/>
    <connection from="-46" to="50" fromLane="1" toLane="2" via=":34_2_0" tl="34" linkIndex="2" dir="L" state="o"/>
    <connection from="-469" to="427" fromLane="1" toLane="1" via=":133_4_0" tl="133" linkIndex="4" dir="r" state="o"/>
    <connection from="-469" to="-134" fromLane="2" toLane="1" via=":133_5_0" tl="133" linkIndex="5" dir="s" state="o"/>
    <connection from="-5" to="35" fromLane="1" toLane="1" via=":1_7_0" tl="1" linkIndex="7" dir="r" state="o"/>
    <connection from="-5" to="15" fromLane="1" toLane="1" via=":1_8_0" tl="1" linkIndex="8" dir="s" state="o"/>
    <connection from="-5" to="15" fromLane="2" toLane="2" via=":1_8_1" tl="1" linkIndex="9" dir="s" state="o"/>
    <connection from="-5" to="3" fromLane="2" toLane="2" via=":1_10_0" tl="1" linkIndex="10" dir="l" state="o"/>
    <connection from="-50" to="46" fromLane="1" toLane="1" via=":34_3_0" tl="34" linkIndex="3" dir="s" state="o"/>
    <connection from="-50" to="46" fromLane="2" toLane="2" via=":34_3_1" tl="34" linkIndex="4" dir="s" state="o"/>
    <connection from="-50" to="-35" fromLane="2" toLane="2" via=":34_5_0" tl="34" linkIndex="5" dir="L" state="o"/>
    <connection from="-50" to="42" fromLane="2" toLane="1" via=":34_6_0" tl="34" linkIndex="6" dir="l" state="o"/>
    <connection from="-52" to="-5" fromLane="1" toLane="1" via=":4_2_0" dir="r" state="m"/>
    <connection from="-52" to="260" fromLane="1" toLane="2" via=":4_3_0" dir="s" state="M"/>
    <connection from="-54" to="-1151" fromLane="1" toLane="1" via=":14_2_0" dir="r" state="s"/>
    <connection from="-54" to="-15" fromLane="1" toLane="1" via=":14_3_0" dir="l" state="s"/>
    <connection from="-576" to="578" fromLane="1" toLane="1" via=":142_0_0" tl="142" linkIndex="0" dir="r" state="o"/>
    <connection from="-576" to="-143" fromLane="1" toLane="1" via=":142_1_0" tl="142" linkIndex="1" dir="R" state="o"/>
    <connection from="-576" to="584" fromLane="1" toLane="1" via=":142_2_0" tl="142" linkIndex="2" dir="s" state="o"/>
    <connection from="-578" to="-143" fromLane="1" toLane="1" via=":142_10_0" tl="142" linkIndex="10" dir="r" state="o"/>
    <connection from="-578" to="584" fromLane="1" toLane="1" via=":142_11_0" tl="142" linkIndex="11" dir="s" state="o"/>
    <connection from="-578" to="576" fromLane="1" toLane="2" via=":142_12_0" tl="142" linkIndex="12" dir="l" state="o"/>
    <connection from="-58" to="64" fromLane="1" toLane="1" via=":45_3_0" tl="45" linkIndex="3" dir="r" state="o"/>
    <connection from="-58" to="-54" fromLane="1" toLane="1" via=":45_4_0" tl="45" linkIndex="4" dir="s" state="o"/>
    <connection from="-58" to="-46" fromLane="2" toLane="1" via=":45_5_0" tl="45" linkIndex="5" dir="l" state="o"/>
    <connection from="-584" to="576" fromLane="1" toLane="1" via=":142_3_0" tl="142" linkIndex="3" dir="s" state="o"/>
    <connection from="-584" to="578" fromLane="1" toLane="1" via=":142_4_0" tl="142" linkIndex="4" dir="L" state="o"/>
    <connection from="-584" to="-143" fromLane="1" toLane="1" via=":142_5_0" tl="142" linkIndex="5" dir="l" state="o"/>
    <connection from="-591" to="595" fromLane="1" toLane="1" via=":154_11_0" tl="154" linkIndex="11" dir="r" state="o"/>
    <connection from="-591" to="593" fromLane="1" toLane="1" via=":154_12_0" tl="154" linkIndex="12" dir="s" state="o"/>
    <connection from="-591" to="593" fromLane="1" toLane="2" via=":154_12_1" tl="154" linkIndex="13" dir="s" state="o"/>
    <connection from="-591" to="-155" fromLane="1" toLane="1" via=":154_14_0" tl="154" linkIndex="14" dir="l" state="o"/>
    <connection from="-593" to="-155" fromLane="1" toLane="1" via=":154_4_0" tl="154" linkIndex="4" dir="r" state="o"/>
    <connection from="-593" to="591" fromLane="1" toLane="1" via=":154_5_0" tl="154" linkIndex="5" dir="s" state="o"/>
    <connection from="-593" to="591" fromLane="1" toLane="2" via=":154_5_1" tl="154" linkIndex="6" dir="s" state="o"/>
    <connection from="-593" to="595" fromLane="1" toLane="2" via=":154_7_0" tl="154" linkIndex="7" dir="l" state="o"/>
    <connection from="-595" to="593" fromLane="1" toLane="1" via=":154_8_0" tl="154" linkIndex="8" dir="r" state="o"/>
    <connection from="-595" to="-155" fromLane="1" toLane="1" via=":154_9_0" tl="154" linkIndex="9" dir="s" state="o"/>
    <connection from="-595" to="591" fromLane="1" toLane="2" via=":154_10_0" tl="154" linkIndex="10" dir="l" state="o"/>
    <connection from="-64" to="-54" fromLane="1" toLane="1" via=":45_0_0" tl="45" linkIndex="0" dir="r" state="o"/>
    <connection from="-64" to="-46" fromLane="1" toLane="1" via=":45_1_0" tl="45" linkIndex="1" dir="s" state="o"/>
    <connection from="-64" to="58" fromLane="2" toLane="1" via=":45_2_0" tl="45" linkIndex="2" dir="l" state="o"/>
    <connection from="-700" to="704" fromLane="1" toLane="1" via=":259_10_0" tl="259" linkIndex="10" dir="r" state="o"/>
    <connection from="-700" to="-260" fromLane="1" toLane="1" via=":259_11_0" tl="259" linkIndex="11" dir="s" state="o"/>
    <connection from="-700" to="-260" fromLane="2" toLane="2" via=":259_11_1" tl="259" linkIndex="12" dir="s" state="o"/>
    <connection from="-700" to="740" fromLane="2" toLane="1" via=":259_13_0" tl="259" linkIndex="13" dir="l" state="o"/>
    <connection from="-704" to="-260" fromLane="1" toLane="1" via=":259_7_0" tl="259" linkIndex="7" dir="r" state="o"/>
    <connection from="-704" to="740" fromLane="1" toLane="1" via=":259_8_0" tl="259" linkIndex="8" dir="R" state="o"/>
    <connection from="-704" to="700" fromLane="1" toLane="1" via=":259_9_0" tl="259" linkIndex="9" dir="l" state="o"/>
    <connection from="-71" to="-58" fromLane="1" toLane="1" via=":57_0_0" tl="57" linkIndex="0" dir="r" state="o"/>
    <connection from="-71" to="77" fromLane="1" toLane="1" via=":57_1_0" tl="57" linkIndex="1" dir="s" state="o"/>
    <connection from="-71" to="73" fromLane="2" toLane="1" via=":57_2_0" tl="57" linkIndex="2" dir="L" state="o"/>
    <connection from="-73" to="71" fromLane="1" toLane="1" via=":57_3_0" tl="57" linkIndex="3" dir="s" state="o"/>
    <connection from="-73" to="71" fromLane="2" toLane="2" via=":57_3_1" tl="57" linkIndex="4" dir="s" state="o"/>
    <connection from="-73" to="-58" fromLane="2" toLane="2" via=":57_5_0" tl="57" linkIndex="5" dir="L" state="o"/>
    <connection from="-73" to="77" fromLane="2" toLane="1" via=":57_6_0" tl="57" linkIndex="6" dir="l" state="o"/>
    <connection from="-740" to="700" fromLane="1" toLane="1" via=":259_0_0" tl="259" linkIndex="0" dir="r" state="o"/>
    <connection from="-740" to="704" fromLane="1" toLane="1" via=":259_1_0" tl="259" linkIndex="1" dir="L" state="o"/>
    <connection from="-740" to="704" fromLane="2" toLane="2" via=":259_1_1" tl="259" linkIndex="2" dir="L" state="o"/>
    <connection from="-740" to="-260" fromLane="2" toLane="2" via=":259_3_0" tl="259" linkIndex="3" dir="l" state="o"/>
    <connection from="-77" to="73" fromLane="1" toLane="1" via=":57_7_0" tl="57" linkIndex="7" dir="r" state="o"/>
    <connection from="-77" to="71" fromLane="1" toLane="2" via=":57_8_0" tl="57" linkIndex="8" dir="s" state="o"/>
    <connection from="-77" to="-58" fromLane="1" toLane="2" via=":57_9_0" tl="57" linkIndex="9" dir="l" state="o"/>
    <connection from="-843" to="-271" fromLane="1" toLane="1" via=":270_4_0" tl="270" linkIndex="4" dir="r" state="o"/>
    <connection from="-843" to="883" fromLane="1" toLane="1" via=":270_5_0" tl="270" linkIndex="5" dir="s" state="o"/>
    <connection from="-843" to="849" fromLane="1" toLane="2" via=":270_6_0" tl="270" linkIndex="6" dir="l" state="o"/>
    <connection from="-849" to="843" fromLane="1" toLane="1" via=":270_7_0" tl="270" linkIndex="7" dir="r" state="o"/>
    <connection from="-849" to="-271" fromLane="1" toLane="1" via=":270_8_0" tl="270" linkIndex="8" dir="s" state="o"/>
    <connection from="-849" to="883" fromLane="1" toLane="1" via=":270_9_0" tl="270" linkIndex="9" dir="l" state="o"/>
    <connection from="-85" to="-64" fromLane="1" toLane="1" via=":63_4_0" dir="s" state="M"/>
    <connection from="-85" to="-64" fromLane="1" toLane="2" via=":63_4_1" dir="s" state="M"/>
    <connection from="-85" to="-92" fromLane="1" toLane="1" via=":63_6_0" dir="l" state="m"/>
    <connection from="-883" to="849" fromLane="1" toLane="1" via=":270_10_0" tl="270" linkIndex="10" dir="r" state="o"/>
    <connection from="-883" to="843" fromLane="1" toLane="1" via=":270_11_0" tl="270" linkIndex="11" dir="s" state="o"/>
    <connection from="-883" to="-271" fromLane="2" toLane="1" via=":270_12_0" tl="270" linkIndex="12" dir="l" state="o"/>
    <connection from="-885" to="887" fromLane="1" toLane="1" via=":320_2_0" dir="r" state="s"/>
    <connection from="-885" to="-321" fromLane="1" toLane="1" via=":320_3_0" dir="l" state="s"/>
    <connection from="-887" to="-321" fromLane="1" toLane="1" via=":320_0_0" dir="s" state="M"/>
    <connection from="-887" to="885" fromLane="2" toLane="1" via=":320_1_0" dir="l" state="m"/>
    <connection from="-891" to="-885" fromLane="1" toLane="1" via=":131_0_0" tl="131" linkIndex="0" dir="r" state="o"/>
    <connection from="-891" to="-132" fromLane="1" toLane="1" via=":131_1_0" tl="131" linkIndex="1" dir="s" state="o"/>
    <connection from="-891" to="-132" fromLane="2" toLane="2" via=":131_1_1" tl="131" linkIndex="2" dir="s" state="o"/>
    <connection from="-891" to="893" fromLane="2" toLane="2" via=":131_3_0" tl="131" linkIndex="3" dir="l" state="o"/>
    <connection from="-893" to="891" fromLane="1" toLane="1" via=":131_4_0" tl="131" linkIndex="4" dir="r" state="o"/>
    <connection from="-893" to="-885" fromLane="1" toLane="1" via=":131_5_0" tl="131" linkIndex="5" dir="s" state="o"/>
    <connection from="-893" to="-132" fromLane="2" toLane="2" via=":131_6_0" tl="131" linkIndex="6" dir="l" state="o"/>
    <connection from="-900" to="-469" fromLane="1" toLane="1" via=":468_3_0" tl="468" linkIndex="3" dir="r" state="o"/>
    <connection from="-900" to="910" fromLane="1" toLane="2" via=":468_4_0" tl="468" linkIndex="4" dir="L" state="o"/>
    <connection from="-900" to="916" fromLane="1" toLane="1" via=":468_5_0" tl="468" linkIndex="5" dir="l" state="o"/>
    <connection from="-910" to="916" fromLane="1" toLane="1" via=":468_10_0" tl="468" linkIndex="10" dir="r" state="o"/>
    <connection from="-910" to="900" fromLane="1" toLane="1" via=":468_11_0" tl="468" linkIndex="11" dir="R" state="o"/>
    <connection from="-910" to="-469" fromLane="2" toLane="2" via=":468_12_0" tl="468" linkIndex="12" dir="l" state="o"/>
    <connection from="-916" to="900" fromLane="1" toLane="1" via=":468_6_0" tl="468" linkIndex="6" dir="r" state="o"/>
    <connection from="-916" to="-469" fromLane="1" toLane="1" via=":468_7_0" tl="468" linkIndex="7" dir="s" state="o"/>
    <connection from="-916" to="-469" fromLane="1" toLane="2" via=":468_7_1" tl="468" linkIndex="8" dir="s" state="o"/>
    <connection from="-916" to="910" fromLane="1" toLane="2" via=":468_9_0" tl="468" linkIndex="9" dir="l" state="o"/>
    <connection from="-917" to="-138" fromLane="1" toLane="1" via=":137_10_0" tl="137" linkIndex="10" dir="r" state="o"/>
    <connection from="-917" to="929" fromLane="1" toLane="1" via=":137_11_0" tl="137" linkIndex="11" dir="s" state="o"/>
    <connection from="-917" to="933" fromLane="1" toLane="1" via=":137_12_0" tl="137" linkIndex="12" dir="l" state="o"/>
    <connection from="-92" to="-71" fromLane="1" toLane="1" via=":70_7_0" tl="70" linkIndex="7" dir="r" state="o"/>
    <connection from="-92" to="96" fromLane="1" toLane="1" via=":70_8_0" tl="70" linkIndex="8" dir="s" state="o"/>
    <connection from="-92" to="108" fromLane="1" toLane="2" via=":70_9_0" tl="70" linkIndex="9" dir="l" state="o"/>
    <connection from="-929" to="933" fromLane="1" toLane="1" via=":137_4_0" tl="137" linkIndex="4" dir="r" state="o"/>
    <connection from="-929" to="917" fromLane="1" toLane="1" via=":137_5_0" tl="137" linkIndex="5" dir="s" state="o"/>
    <connection from="-929" to="-138" fromLane="2" toLane="2" via=":137_6_0" tl="137" linkIndex="6" dir="l" state="o"/>
    <connection from="-933" to="917" fromLane="1" toLane="1" via=":137_0_0" tl="137" linkIndex="0" dir="r" state="o"/>
    <connection from="-933" to="-138" fromLane="1" toLane="1" via=":137_1_0" tl="137" linkIndex="1" dir="s" state="o"/>
    <connection from="-933" to="-138" fromLane="1" toLane="2" via=":137_1_1" tl="137" linkIndex="2" dir="s" state="o"/>
    <connection from="-933" to="929" fromLane="1" toLane="1" via=":137_3_0" tl="137" linkIndex="3" dir="l" state="o"/>
    <connection from="-96" to="108" fromLane="1" toLane="1" via=":70_0_0" tl="70" linkIndex="0" dir="R" state="o"/>
    <connection from="-96" to="92" fromLane="1" toLane="1" via=":70_1_0" tl="70" linkIndex="1" dir="s" state="o"/>
    <connection from="-96" to="-71" fromLane="2" toLane="2" via=":70_2_0" tl="70" linkIndex="2" dir="l" state="o"/>
    <connection from="1036" to="-910" fromLane="1" toLane="1" via=":909_1_0" dir="s" state="M"/>
    <connection from="1036" to="-910" fromLane="1" toLane="2" via=":909_1_1" dir="s" state="M"/>
    <connection from="1044" to="-1254" fromLane="1" toLane="1" via=":1043_0_0" dir="r" state="M"/>
    <connection from="1044" to="-1254" fromLane="2" toLane="2" via=":1043_0_1" dir="r" state="M"/>
    <connection from="108" to="138" fromLane="1" toLane="1" via=":107_3_0" tl="107" linkIndex="3" dir="r" state="o"/>
    <connection from="108" to="138" fromLane="2" toLane="2" via=":107_3_1" tl="107" linkIndex="4" dir="r" state="o"/>
    <connection from="108" to="-113" fromLane="2" toLane="2" via=":107_5_0" tl="107" linkIndex="5" dir="l" state="o"/>
    <connection from="111" to="1044" fromLane="1" toLane="1" via=":110_11_0" tl="110" linkIndex="11" dir="r" state="o"/>
    <connection from="111" to="1040" fromLane="1" toLane="1" via=":110_12_0" tl="110" linkIndex="12" dir="s" state="o"/>
    <connection from="111" to="1040" fromLane="2" toLane="2" via=":110_12_1" tl="110" linkIndex="13" dir="s" state="o"/>
    <connection from="111" to="1036" fromLane="2" toLane="1" via=":110_14_0" tl="110" linkIndex="14" dir="l" state="o"/>
    <connection from="113" to="-108" fromLane="1" toLane="1" via=":107_6_0" tl="107" linkIndex="6" dir="r" state="o"/>
    <connection from="113" to="-108" fromLane="2" toLane="2" via=":107_6_1" tl="107" linkIndex="7" dir="r" state="o"/>
    <connection from="113" to="138" fromLane="2" toLane="2" via=":107_8_0" tl="107" linkIndex="8" dir="l" state="o"/>
    <connection from="115" to="143" fromLane="1" toLane="1" via=":114_4_0" tl="114" linkIndex="4" dir="r" state="o"/>
    <connection from="115" to="147" fromLane="1" toLane="2" via=":114_5_0" tl="114" linkIndex="5" dir="L" state="o"/>
    <connection from="115" to="155" fromLane="1" toLane="2" via=":114_6_0" tl="114" linkIndex="6" dir="l" state="o"/>
    <connection from="1151" to="-15" fromLane="1" toLane="1" via=":14_0_0" dir="s" state="M"/>
    <connection from="1151" to="54" fromLane="1" toLane="2" via=":14_1_0" dir="l" state="m"/>
    <connection from="122" to="321" fromLane="1" toLane="1" via=":121_4_0" dir="r" state="m"/>
    <connection from="122" to="275" fromLane="1" toLane="1" via=":121_5_0" dir="s" state="M"/>
    <connection from="1254" to="-1044" fromLane="1" toLane="1" via=":1043_2_0" dir="l" state="s"/>
    <connection from="132" to="893" fromLane="1" toLane="1" via=":131_7_0" tl="131" linkIndex="7" dir="r" state="o"/>
    <connection from="132" to="891" fromLane="1" toLane="1" via=":131_8_0" tl="131" linkIndex="8" dir="s" state="o"/>
    <connection from="132" to="-885" fromLane="1" toLane="1" via=":131_9_0" tl="131" linkIndex="9" dir="l" state="o"/>
    <connection from="134" to="469" fromLane="1" toLane="1" via=":133_0_0" tl="133" linkIndex="0" dir="s" state="o"/>
    <connection from="134" to="427" fromLane="1" toLane="1" via=":133_1_0" tl="133" linkIndex="1" dir="l" state="o"/>
    <connection from="138" to="929" fromLane="1" toLane="1" via=":137_7_0" tl="137" linkIndex="7" dir="r" state="o"/>
    <connection from="138" to="933" fromLane="1" toLane="1" via=":137_8_0" tl="137" linkIndex="8" dir="s" state="o"/>
    <connection from="138" to="917" fromLane="2" toLane="1" via=":137_9_0" tl="137" linkIndex="9" dir="l" state="o"/>
    <connection from="143" to="584" fromLane="1" toLane="1" via=":142_6_0" tl="142" linkIndex="6" dir="r" state="o"/>
    <connection from="143" to="576" fromLane="1" toLane="1" via=":142_7_0" tl="142" linkIndex="7" dir="s" state="o"/>
    <connection from="143" to="576" fromLane="2" toLane="2" via=":142_7_1" tl="142" linkIndex="8" dir="s" state="o"/>
    <connection from="143" to="578" fromLane="2" toLane="1" via=":142_9_0" tl="142" linkIndex="9" dir="l" state="o"/>
    <connection from="1471" to="-929" fromLane="1" toLane="1" via=":928_0_0" dir="s" state="M"/>
    <connection from="1471" to="-929" fromLane="1" toLane="2" via=":928_0_1" dir="s" state="M"/>
    <connection from="15" to="54" fromLane="1" toLane="1" via=":14_4_0" dir="r" state="m"/>
    <connection from="15" to="54" fromLane="2" toLane="2" via=":14_4_1" dir="r" state="m"/>
    <connection from="15" to="-1151" fromLane="2" toLane="1" via=":14_6_0" dir="s" state="M"/>
    <connection from="155" to="591" fromLane="1" toLane="1" via=":154_0_0" tl="154" linkIndex="0" dir="r" state="o"/>
    <connection from="155" to="595" fromLane="1" toLane="1" via=":154_1_0" tl="154" linkIndex="1" dir="s" state="o"/>
    <connection from="155" to="595" fromLane="2" toLane="2" via=":154_1_1" tl="154" linkIndex="2" dir="s" state="o"/>
    <connection from="155" to="593" fromLane="2" toLane="2" via=":154_3_0" tl="154" linkIndex="3" dir="l" state="o"/>
    <connection from="260" to="740" fromLane="1" toLane="1" via=":259_4_0" tl="259" linkIndex="4" dir="r" state="o"/>
    <connection from="260" to="700" fromLane="1" toLane="1" via=":259_5_0" tl="259" linkIndex="5" dir="s" state="o"/>
    <connection from="260" to="704" fromLane="2" toLane="2" via=":259_6_0" tl="259" linkIndex="6" dir="l" state="o"/>
    <connection from="271" to="883" fromLane="1" toLane="1" via=":270_0_0" tl="270" linkIndex="0" dir="r" state="o"/>
    <connection from="271" to="849" fromLane="1" toLane="1" via=":270_1_0" tl="270" linkIndex="1" dir="s" state="o"/>
    <connection from="271" to="849" fromLane="2" toLane="2" via=":270_1_1" tl="270" linkIndex="2" dir="s" state="o"/>
    <connection from="271" to="843" fromLane="2" toLane="1" via=":270_3_0" tl="270" linkIndex="3" dir="l" state="o"/>
    <connection from="275" to="1473" fromLane="1" toLane="1" via=":274_6_0" dir="s" state="M"/>
    <connection from="275" to="1565" fromLane="1" toLane="2" via=":274_7_0" dir="L" state="m"/>
    <connection from="275" to="1471" fromLane="1" toLane="1" via=":274_8_0" dir="l" state="m"/>
    <connection from="321" to="885" fromLane="1" toLane="1" via=":320_4_0" dir="r" state="m"/>
    <connection from="321" to="887" fromLane="1" toLane="2" via=":320_5_0" dir="s" state="M"/>
    <connection from="35" to="42" fromLane="1" toLane="1" via=":34_11_0" tl="34" linkIndex="11" dir="r" state="o"/>
    <connection from="35" to="50" fromLane="1" toLane="2" via=":34_12_0" tl="34" linkIndex="12" dir="R" state="o"/>
    <connection from="35" to="46" fromLane="1" toLane="2" via=":34_13_0" tl="34" linkIndex="13" dir="l" state="o"/>
    <connection from="42" to="-52" fromLane="1" toLane="1" via=":41_0_0" dir="r" state="s"/>
    <connection from="42" to="271" fromLane="1" toLane="2" via=":41_1_0" dir="l" state="s"/>
    <connection from="46" to="58" fromLane="1" toLane="1" via=":45_6_0" tl="45" linkIndex="6" dir="r" state="o"/>
    <connection from="46" to="64" fromLane="1" toLane="1" via=":45_7_0" tl="45" linkIndex="7" dir="s" state="o"/>
    <connection from="46" to="64" fromLane="2" toLane="2" via=":45_7_1" tl="45" linkIndex="8" dir="s" state="o"/>
    <connection from="46" to="-54" fromLane="2" toLane="1" via=":45_9_0" tl="45" linkIndex="9" dir="l" state="o"/>
    <connection from="469" to="910" fromLane="1" toLane="1" via=":468_0_0" tl="468" linkIndex="0" dir="r" state="o"/>
    <connection from="469" to="916" fromLane="1" toLane="1" via=":468_1_0" tl="468" linkIndex="1" dir="s" state="o"/>
    <connection from="469" to="900" fromLane="1" toLane="1" via=":468_2_0" tl="468" linkIndex="2" dir="l" state="o"/>
    <connection from="5" to="260" fromLane="1" toLane="1" via=":4_0_0" dir="r" state="s"/>
    <connection from="5" to="52" fromLane="1" toLane="1" via=":4_1_0" dir="l" state="s"/>
    <connection from="50" to="-843" fromLane="1" toLane="1" via=":49_0_0" tl="49" linkIndex="0" dir="r" state="o"/>
    <connection from="50" to="1254" fromLane="2" toLane="1" via=":49_1_0" tl="49" linkIndex="1" dir="s" state="o"/>
    <connection from="52" to="271" fromLane="1" toLane="1" via=":41_4_0" dir="s" state="M"/>
    <connection from="52" to="271" fromLane="1" toLane="2" via=":41_4_1" dir="s" state="M"/>
    <connection from="52" to="-42" fromLane="1" toLane="2" via=":41_6_0" dir="l" state="m"/>
    <connection from="54" to="-46" fromLane="1" toLane="1" via=":45_10_0" tl="45" linkIndex="10" dir="r" state="o"/>
    <connection from="54" to="58" fromLane="1" toLane="1" via=":45_11_0" tl="45" linkIndex="11" dir="s" state="o"/>
    <connection from="54" to="64" fromLane="2" toLane="2" via=":45_12_0" tl="45" linkIndex="12" dir="l" state="o"/>
    <connection from="58" to="77" fromLane="1" toLane="1" via=":57_10_0" tl="57" linkIndex="10" dir="r" state="o"/>
    <connection from="58" to="73" fromLane="1" toLane="1" via=":57_11_0" tl="57" linkIndex="11" dir="R" state="o"/>
    <connection from="58" to="71" fromLane="1" toLane="2" via=":57_12_0" tl="57" linkIndex="12" dir="l" state="o"/>
    <connection from="584" to="-917" fromLane="1" toLane="1" via=":583_1_0" dir="l" state="m"/>
    <connection from="593" to="1151" fromLane="1" toLane="1" via=":592_1_0" dir="s" state="M"/>
    <connection from="64" to="-92" fromLane="1" toLane="1" via=":63_2_0" dir="r" state="m"/>
    <connection from="64" to="85" fromLane="2" toLane="1" via=":63_3_0" dir="s" state="M"/>
    <connection from="71" to="96" fromLane="1" toLane="1" via=":70_3_0" tl="70" linkIndex="3" dir="r" state="o"/>
    <connection from="71" to="108" fromLane="1" toLane="1" via=":70_4_0" tl="70" linkIndex="4" dir="s" state="o"/>
    <connection from="71" to="108" fromLane="2" toLane="2" via=":70_4_1" tl="70" linkIndex="5" dir="s" state="o"/>
    <connection from="71" to="92" fromLane="2" toLane="1" via=":70_6_0" tl="70" linkIndex="6" dir="l" state="o"/>
    <connection from="740" to="1364" fromLane="1" toLane="1" via=":739_2_0" dir="s" state="M"/>
    <connection from="740" to="1364" fromLane="1" toLane="2" via=":739_2_1" dir="s" state="M"/>
    <connection from="740" to="1360" fromLane="1" toLane="2" via=":739_4_0" dir="l" state="m"/>
    <connection from="77" to="111" fromLane="1" toLane="1" via=":76_0_0" dir="l" state="M"/>
    <connection from="77" to="111" fromLane="1" toLane="2" via=":76_0_1" dir="l" state="M"/>
    <connection from="843" to="1254" fromLane="1" toLane="1" via=":49_5_0" tl="49" linkIndex="5" dir="r" state="o"/>
    <connection from="843" to="-50" fromLane="1" toLane="2" via=":49_6_0" tl="49" linkIndex="6" dir="l" state="o"/>
    <connection from="85" to="113" fromLane="1" toLane="1" via=":84_2_0" tl="84" linkIndex="2" dir="r" state="o"/>
    <connection from="85" to="115" fromLane="1" toLane="1" via=":84_3_0" tl="84" linkIndex="3" dir="s" state="o"/>
    <connection from="883" to="1470" fromLane="1" toLane="1" via=":882_2_0" tl="882" linkIndex="2" dir="r" state="o"/>
    <connection from="883" to="1468" fromLane="1" toLane="1" via=":882_3_0" tl="882" linkIndex="3" dir="s" state="o"/>
    <connection from="885" to="-132" fromLane="1" toLane="1" via=":131_10_0" tl="131" linkIndex="10" dir="r" state="o"/>
    <connection from="885" to="893" fromLane="1" toLane="1" via=":131_11_0" tl="131" linkIndex="11" dir="s" state="o"/>
    <connection from="885" to="893" fromLane="1" toLane="2" via=":131_11_1" tl="131" linkIndex="12" dir="s" state="o"/>
    <connection from="885" to="891" fromLane="1" toLane="1" via=":131_13_0" tl="131" linkIndex="13" dir="l" state="o"/>
    <connection from="887" to="1575" fromLane="1" toLane="1" via=":886_5_0" dir="r" state="m"/>
    <connection from="887" to="1573" fromLane="1" toLane="1" via=":886_6_0" dir="s" state="M"/>
    <connection from="887" to="1573" fromLane="2" toLane="2" via=":886_6_1" dir="s" state="M"/>
    <connection from="910" to="-1036" fromLane="1" toLane="1" via=":909_0_0" dir="s" state="M"/>
    <connection from="917" to="-584" fromLane="1" toLane="1" via=":583_0_0" dir="r" state="M"/>
    <connection from="92" to="85" fromLane="1" toLane="1" via=":63_0_0" dir="r" state="s"/>
    <connection from="92" to="-64" fromLane="1" toLane="2" via=":63_1_0" dir="l" state="s"/>
    <connection from="929" to="-1471" fromLane="1" toLane="1" via=":928_2_0" dir="s" state="M"/>
    <connection from="96" to="134" fromLane="1" toLane="1" via=":95_10_0" tl="95" linkIndex="10" dir="r" state="o"/>
    <connection from="96" to="132" fromLane="1" toLane="1" via=":95_11_0" tl="95" linkIndex="11" dir="s" state="o"/>
    <connection from="96" to="122" fromLane="1" toLane="1" via=":95_12_0" tl="95" linkIndex="12" dir="l" state="o"/>

    <connection from=":1_0" to="3" fromLane="0" toLane="1" via=":1_14_0" dir="r" state="m"/>
    <connection from=":1_14" to="3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":1_1" to="5" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1_2" to="35" fromLane="0" toLane="1" via=":1_15_0" dir="l" state="m"/>
    <connection from=":1_15" to="35" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":1_3" to="15" fromLane="0" toLane="1" via=":1_16_0" dir="r" state="m"/>
    <connection from=":1_16" to="15" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":1_4" to="3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1_4" to="3" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1_6" to="5" fromLane="0" toLane="1" via=":1_17_0" dir="l" state="m"/>
    <connection from=":1_17" to="5" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":1_7" to="35" fromLane="0" toLane="1" via=":1_18_0" dir="r" state="m"/>
    <connection from=":1_18" to="35" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":1_8" to="15" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1_8" to="15" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1_10" to="3" fromLane="0" toLane="2" via=":1_19_0" dir="l" state="m"/>
    <connection from=":1_19" to="3" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":1_11" to="5" fromLane="0" toLane="1" via=":1_20_0" dir="r" state="m"/>
    <connection from=":1_20" to="5" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":1_12" to="35" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1_13" to="15" fromLane="0" toLane="2" via=":1_21_0" dir="l" state="m"/>
    <connection from=":1_21" to="15" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":1043_0" to="-1254" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":1043_0" to="-1254" fromLane="1" toLane="2" dir="r" state="M"/>
    <connection from=":1043_2" to="-1044" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":107_0" to="-113" fromLane="0" toLane="1" via=":107_9_0" dir="r" state="m"/>
    <connection from=":107_9" to="-113" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":107_1" to="-108" fromLane="0" toLane="1" via=":107_10_0" dir="l" state="m"/>
    <connection from=":107_10" to="-108" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":107_1" to="-108" fromLane="1" toLane="2" via=":107_10_1" dir="l" state="m"/>
    <connection from=":107_10" to="-108" fromLane="1" toLane="2" dir="l" state="m"/>
    <connection from=":107_3" to="138" fromLane="0" toLane="1" via=":107_11_0" dir="r" state="m"/>
    <connection from=":107_11" to="138" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":107_3" to="138" fromLane="1" toLane="2" via=":107_11_1" dir="r" state="m"/>
    <connection from=":107_11" to="138" fromLane="1" toLane="2" dir="r" state="m"/>
    <connection from=":107_5" to="-113" fromLane="0" toLane="2" via=":107_12_0" dir="l" state="m"/>
    <connection from=":107_12" to="-113" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":107_6" to="-108" fromLane="0" toLane="1" via=":107_13_0" dir="r" state="m"/>
    <connection from=":107_13" to="-108" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":107_6" to="-108" fromLane="1" toLane="2" via=":107_13_1" dir="r" state="m"/>
    <connection from=":107_13" to="-108" fromLane="1" toLane="2" dir="r" state="m"/>
    <connection from=":107_8" to="138" fromLane="0" toLane="2" via=":107_14_0" dir="l" state="m"/>
    <connection from=":107_14" to="138" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":110_0" to="-111" fromLane="0" toLane="1" via=":110_15_0" dir="r" state="m"/>
    <connection from=":110_15" to="-111" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":110_1" to="1044" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":110_1" to="1044" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":110_3" to="1040" fromLane="0" toLane="2" via=":110_16_0" dir="l" state="m"/>
    <connection from=":110_16" to="1040" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":110_4" to="1036" fromLane="0" toLane="1" via=":110_17_0" dir="r" state="m"/>
    <connection from=":110_17" to="1036" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":110_5" to="-111" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":110_5" to="-111" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":110_7" to="1044" fromLane="0" toLane="2" via=":110_18_0" dir="l" state="m"/>
    <connection from=":110_18" to="1044" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":110_8" to="1040" fromLane="0" toLane="1" via=":110_19_0" dir="r" state="m"/>
    <connection from=":110_19" to="1040" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":110_9" to="1036" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":110_10" to="-111" fromLane="0" toLane="2" via=":110_20_0" dir="l" state="m"/>
    <connection from=":110_20" to="-111" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":110_11" to="1044" fromLane="0" toLane="1" via=":110_21_0" dir="r" state="m"/>
    <connection from=":110_21" to="1044" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":110_12" to="1040" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":110_12" to="1040" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":110_14" to="1036" fromLane="0" toLane="1" via=":110_22_0" dir="l" state="m"/>
    <connection from=":110_22" to="1036" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":114_0" to="147" fromLane="0" toLane="1" via=":114_15_0" dir="r" state="m"/>
    <connection from=":114_15" to="147" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":114_1" to="155" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":114_1" to="155" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":114_3" to="-115" fromLane="0" toLane="2" via=":114_16_0" dir="l" state="m"/>
    <connection from=":114_16" to="-115" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":114_4" to="143" fromLane="0" toLane="1" via=":114_17_0" dir="r" state="m"/>
    <connection from=":114_17" to="143" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":114_5" to="147" fromLane="0" toLane="2" via=":114_18_0" dir="L" state="m"/>
    <connection from=":114_18" to="147" fromLane="0" toLane="2" dir="L" state="m"/>
    <connection from=":114_6" to="155" fromLane="0" toLane="2" via=":114_19_0" dir="l" state="m"/>
    <connection from=":114_19" to="155" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":114_7" to="-115" fromLane="0" toLane="1" via=":114_20_0" dir="r" state="m"/>
    <connection from=":114_20" to="-115" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":114_8" to="143" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":114_8" to="143" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":114_10" to="147" fromLane="0" toLane="2" via=":114_21_0" dir="l" state="m"/>
    <connection from=":114_21" to="147" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":114_11" to="155" fromLane="0" toLane="1" via=":114_22_0" dir="r" state="m"/>
    <connection from=":114_22" to="155" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":114_12" to="-115" fromLane="0" toLane="1" via=":114_23_0" dir="R" state="m"/>
    <connection from=":114_23" to="-115" fromLane="0" toLane="1" dir="R" state="m"/>
    <connection from=":114_12" to="-115" fromLane="1" toLane="2" via=":114_23_1" dir="R" state="m"/>
    <connection from=":114_23" to="-115" fromLane="1" toLane="2" dir="R" state="m"/>
    <connection from=":114_14" to="143" fromLane="0" toLane="2" via=":114_24_0" dir="l" state="m"/>
    <connection from=":114_24" to="143" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":121_0" to="-122" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":121_1" to="321" fromLane="0" toLane="1" via=":121_6_0" dir="l" state="m"/>
    <connection from=":121_6" to="321" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":121_2" to="275" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":121_3" to="-122" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":121_4" to="321" fromLane="0" toLane="1" via=":121_7_0" dir="r" state="m"/>
    <connection from=":121_7" to="321" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":121_5" to="275" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":131_0" to="-885" fromLane="0" toLane="1" via=":131_14_0" dir="r" state="m"/>
    <connection from=":131_14" to="-885" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":131_1" to="-132" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":131_1" to="-132" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":131_3" to="893" fromLane="0" toLane="2" via=":131_15_0" dir="l" state="m"/>
    <connection from=":131_15" to="893" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":131_4" to="891" fromLane="0" toLane="1" via=":131_16_0" dir="r" state="m"/>
    <connection from=":131_16" to="891" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":131_5" to="-885" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":131_6" to="-132" fromLane="0" toLane="2" via=":131_17_0" dir="l" state="m"/>
    <connection from=":131_17" to="-132" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":131_7" to="893" fromLane="0" toLane="1" via=":131_18_0" dir="r" state="m"/>
    <connection from=":131_18" to="893" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":131_8" to="891" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":131_9" to="-885" fromLane="0" toLane="1" via=":131_19_0" dir="l" state="m"/>
    <connection from=":131_19" to="-885" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":131_10" to="-132" fromLane="0" toLane="1" via=":131_20_0" dir="r" state="m"/>
    <connection from=":131_20" to="-132" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":131_11" to="893" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":131_11" to="893" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":131_13" to="891" fromLane="0" toLane="1" via=":131_21_0" dir="l" state="m"/>
    <connection from=":131_21" to="891" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":133_0" to="469" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":133_1" to="427" fromLane="0" toLane="1" via=":133_6_0" dir="l" state="m"/>
    <connection from=":133_6" to="427" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":133_2" to="-134" fromLane="0" toLane="1" via=":133_7_0" dir="r" state="m"/>
    <connection from=":133_7" to="-134" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":133_3" to="469" fromLane="0" toLane="1" via=":133_8_0" dir="l" state="m"/>
    <connection from=":133_8" to="469" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":133_4" to="427" fromLane="0" toLane="1" via=":133_9_0" dir="r" state="m"/>
    <connection from=":133_9" to="427" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":133_5" to="-134" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":137_0" to="917" fromLane="0" toLane="1" via=":137_13_0" dir="r" state="m"/>
    <connection from=":137_13" to="917" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":137_1" to="-138" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":137_1" to="-138" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":137_3" to="929" fromLane="0" toLane="1" via=":137_14_0" dir="l" state="m"/>
    <connection from=":137_14" to="929" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":137_4" to="933" fromLane="0" toLane="1" via=":137_15_0" dir="r" state="m"/>
    <connection from=":137_15" to="933" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":137_5" to="917" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":137_6" to="-138" fromLane="0" toLane="2" via=":137_16_0" dir="l" state="m"/>
    <connection from=":137_16" to="-138" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":137_7" to="929" fromLane="0" toLane="1" via=":137_17_0" dir="r" state="m"/>
    <connection from=":137_17" to="929" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":137_8" to="933" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":137_9" to="917" fromLane="0" toLane="1" via=":137_18_0" dir="l" state="m"/>
    <connection from=":137_18" to="917" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":137_10" to="-138" fromLane="0" toLane="1" via=":137_19_0" dir="r" state="m"/>
    <connection from=":137_19" to="-138" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":137_11" to="929" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":137_12" to="933" fromLane="0" toLane="1" via=":137_20_0" dir="l" state="m"/>
    <connection from=":137_20" to="933" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":14_0" to="-15" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":14_1" to="54" fromLane="0" toLane="2" via=":14_7_0" dir="l" state="m"/>
    <connection from=":14_7" to="54" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":14_2" to="-1151" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":14_3" to="-15" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":14_4" to="54" fromLane="0" toLane="1" via=":14_8_0" dir="r" state="m"/>
    <connection from=":14_8" to="54" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":14_4" to="54" fromLane="1" toLane="2" via=":14_8_1" dir="r" state="m"/>
    <connection from=":14_8" to="54" fromLane="1" toLane="2" dir="r" state="m"/>
    <connection from=":14_6" to="-1151" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":142_0" to="578" fromLane="0" toLane="1" via=":142_13_0" dir="r" state="m"/>
    <connection from=":142_13" to="578" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":142_1" to="-143" fromLane="0" toLane="1" via=":142_14_0" dir="R" state="m"/>
    <connection from=":142_14" to="-143" fromLane="0" toLane="1" dir="R" state="m"/>
    <connection from=":142_2" to="584" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":142_3" to="576" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":142_4" to="578" fromLane="0" toLane="1" via=":142_15_0" dir="L" state="m"/>
    <connection from=":142_15" to="578" fromLane="0" toLane="1" dir="L" state="m"/>
    <connection from=":142_5" to="-143" fromLane="0" toLane="1" via=":142_16_0" dir="l" state="m"/>
    <connection from=":142_16" to="-143" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":142_6" to="584" fromLane="0" toLane="1" via=":142_17_0" dir="r" state="m"/>
    <connection from=":142_17" to="584" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":142_7" to="576" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":142_7" to="576" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":142_9" to="578" fromLane="0" toLane="1" via=":142_18_0" dir="l" state="m"/>
    <connection from=":142_18" to="578" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":142_10" to="-143" fromLane="0" toLane="1" via=":142_19_0" dir="r" state="m"/>
    <connection from=":142_19" to="-143" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":142_11" to="584" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":142_12" to="576" fromLane="0" toLane="2" via=":142_20_0" dir="l" state="m"/>
    <connection from=":142_20" to="576" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":154_0" to="591" fromLane="0" toLane="1" via=":154_15_0" dir="r" state="m"/>
    <connection from=":154_15" to="591" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":154_1" to="595" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":154_1" to="595" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":154_3" to="593" fromLane="0" toLane="2" via=":154_16_0" dir="l" state="m"/>
    <connection from=":154_16" to="593" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":154_4" to="-155" fromLane="0" toLane="1" via=":154_17_0" dir="r" state="m"/>
    <connection from=":154_17" to="-155" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":154_5" to="591" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":154_5" to="591" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":154_7" to="595" fromLane="0" toLane="2" via=":154_18_0" dir="l" state="m"/>
    <connection from=":154_18" to="595" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":154_8" to="593" fromLane="0" toLane="1" via=":154_19_0" dir="r" state="m"/>
    <connection from=":154_19" to="593" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":154_9" to="-155" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":154_10" to="591" fromLane="0" toLane="2" via=":154_20_0" dir="l" state="m"/>
    <connection from=":154_20" to="591" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":154_11" to="595" fromLane="0" toLane="1" via=":154_21_0" dir="r" state="m"/>
    <connection from=":154_21" to="595" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":154_12" to="593" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":154_12" to="593" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":154_14" to="-155" fromLane="0" toLane="1" via=":154_22_0" dir="l" state="m"/>
    <connection from=":154_22" to="-155" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":259_0" to="700" fromLane="0" toLane="1" via=":259_14_0" dir="r" state="m"/>
    <connection from=":259_14" to="700" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":259_1" to="704" fromLane="0" toLane="1" via=":259_15_0" dir="L" state="m"/>
    <connection from=":259_15" to="704" fromLane="0" toLane="1" dir="L" state="m"/>
    <connection from=":259_1" to="704" fromLane="1" toLane="2" via=":259_15_1" dir="L" state="m"/>
    <connection from=":259_15" to="704" fromLane="1" toLane="2" dir="L" state="m"/>
    <connection from=":259_3" to="-260" fromLane="0" toLane="2" via=":259_16_0" dir="l" state="m"/>
    <connection from=":259_16" to="-260" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":259_4" to="740" fromLane="0" toLane="1" via=":259_17_0" dir="r" state="m"/>
    <connection from=":259_17" to="740" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":259_5" to="700" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":259_6" to="704" fromLane="0" toLane="2" via=":259_18_0" dir="l" state="m"/>
    <connection from=":259_18" to="704" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":259_7" to="-260" fromLane="0" toLane="1" via=":259_19_0" dir="r" state="m"/>
    <connection from=":259_19" to="-260" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":259_8" to="740" fromLane="0" toLane="1" via=":259_20_0" dir="R" state="m"/>
    <connection from=":259_20" to="740" fromLane="0" toLane="1" dir="R" state="m"/>
    <connection from=":259_9" to="700" fromLane="0" toLane="1" via=":259_21_0" dir="l" state="m"/>
    <connection from=":259_21" to="700" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":259_10" to="704" fromLane="0" toLane="1" via=":259_22_0" dir="r" state="m"/>
    <connection from=":259_22" to="704" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":259_11" to="-260" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":259_11" to="-260" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":259_13" to="740" fromLane="0" toLane="1" via=":259_23_0" dir="l" state="m"/>
    <connection from=":259_23" to="740" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":270_0" to="883" fromLane="0" toLane="1" via=":270_13_0" dir="r" state="m"/>
    <connection from=":270_13" to="883" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":270_1" to="849" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":270_1" to="849" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":270_3" to="843" fromLane="0" toLane="1" via=":270_14_0" dir="l" state="m"/>
    <connection from=":270_14" to="843" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":270_4" to="-271" fromLane="0" toLane="1" via=":270_15_0" dir="r" state="m"/>
    <connection from=":270_15" to="-271" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":270_5" to="883" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":270_6" to="849" fromLane="0" toLane="2" via=":270_16_0" dir="l" state="m"/>
    <connection from=":270_16" to="849" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":270_7" to="843" fromLane="0" toLane="1" via=":270_17_0" dir="r" state="m"/>
    <connection from=":270_17" to="843" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":270_8" to="-271" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":270_9" to="883" fromLane="0" toLane="1" via=":270_18_0" dir="l" state="m"/>
    <connection from=":270_18" to="883" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":270_10" to="849" fromLane="0" toLane="1" via=":270_19_0" dir="r" state="m"/>
    <connection from=":270_19" to="849" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":270_11" to="843" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":270_12" to="-271" fromLane="0" toLane="1" via=":270_20_0" dir="l" state="m"/>
    <connection from=":270_20" to="-271" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":274_0" to="1471" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":274_1" to="-275" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":274_2" to="1473" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":274_3" to="1565" fromLane="0" toLane="1" via=":274_12_0" dir="r" state="m"/>
    <connection from=":274_12" to="1565" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":274_4" to="1471" fromLane="0" toLane="1" via=":274_13_0" dir="R" state="m"/>
    <connection from=":274_13" to="1471" fromLane="0" toLane="1" dir="R" state="m"/>
    <connection from=":274_5" to="-275" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":274_6" to="1473" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":274_7" to="1565" fromLane="0" toLane="2" via=":274_14_0" dir="L" state="m"/>
    <connection from=":274_14" to="1565" fromLane="0" toLane="2" dir="L" state="m"/>
    <connection from=":274_8" to="1471" fromLane="0" toLane="1" via=":274_15_0" dir="l" state="m"/>
    <connection from=":274_15" to="1471" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":274_9" to="-275" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":274_10" to="1473" fromLane="0" toLane="1" dir="L" state="M"/>
    <connection from=":274_11" to="1565" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":320_0" to="-321" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":320_1" to="885" fromLane="0" toLane="1" via=":320_6_0" dir="l" state="m"/>
    <connection from=":320_6" to="885" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":320_2" to="887" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":320_3" to="-321" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":320_4" to="885" fromLane="0" toLane="1" via=":320_7_0" dir="r" state="m"/>
    <connection from=":320_7" to="885" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":320_5" to="887" fromLane="0" toLane="2" dir="s" state="M"/>
    <connection from=":34_0" to="-35" fromLane="0" toLane="1" via=":34_14_0" dir="r" state="m"/>
    <connection from=":34_14" to="-35" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":34_1" to="42" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":34_2" to="50" fromLane="0" toLane="2" via=":34_15_0" dir="L" state="m"/>
    <connection from=":34_15" to="50" fromLane="0" toLane="2" dir="L" state="m"/>
    <connection from=":34_3" to="46" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":34_3" to="46" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":34_5" to="-35" fromLane="0" toLane="2" via=":34_16_0" dir="L" state="m"/>
    <connection from=":34_16" to="-35" fromLane="0" toLane="2" dir="L" state="m"/>
    <connection from=":34_6" to="42" fromLane="0" toLane="1" via=":34_17_0" dir="l" state="m"/>
    <connection from=":34_17" to="42" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":34_7" to="50" fromLane="0" toLane="1" via=":34_18_0" dir="r" state="m"/>
    <connection from=":34_18" to="50" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":34_8" to="46" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":34_8" to="46" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":34_10" to="-35" fromLane="0" toLane="2" via=":34_19_0" dir="l" state="m"/>
    <connection from=":34_19" to="-35" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":34_11" to="42" fromLane="0" toLane="1" via=":34_20_0" dir="r" state="m"/>
    <connection from=":34_20" to="42" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":34_12" to="50" fromLane="0" toLane="2" via=":34_21_0" dir="R" state="m"/>
    <connection from=":34_21" to="50" fromLane="0" toLane="2" dir="R" state="m"/>
    <connection from=":34_13" to="46" fromLane="0" toLane="2" via=":34_22_0" dir="l" state="m"/>
    <connection from=":34_22" to="46" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":4_0" to="260" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":4_1" to="52" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":4_2" to="-5" fromLane="0" toLane="1" via=":4_6_0" dir="r" state="m"/>
    <connection from=":4_6" to="-5" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":4_3" to="260" fromLane="0" toLane="2" dir="s" state="M"/>
    <connection from=":4_4" to="52" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":4_5" to="-5" fromLane="0" toLane="2" via=":4_7_0" dir="l" state="m"/>
    <connection from=":4_7" to="-5" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":41_0" to="-52" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":41_1" to="271" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":41_2" to="-42" fromLane="0" toLane="1" via=":41_7_0" dir="r" state="m"/>
    <connection from=":41_7" to="-42" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":41_3" to="-52" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":41_4" to="271" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":41_4" to="271" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":41_6" to="-42" fromLane="0" toLane="2" via=":41_8_0" dir="l" state="m"/>
    <connection from=":41_8" to="-42" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":45_0" to="-54" fromLane="0" toLane="1" via=":45_13_0" dir="r" state="m"/>
    <connection from=":45_13" to="-54" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":45_1" to="-46" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":45_2" to="58" fromLane="0" toLane="1" via=":45_14_0" dir="l" state="m"/>
    <connection from=":45_14" to="58" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":45_3" to="64" fromLane="0" toLane="1" via=":45_15_0" dir="r" state="m"/>
    <connection from=":45_15" to="64" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":45_4" to="-54" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":45_5" to="-46" fromLane="0" toLane="1" via=":45_16_0" dir="l" state="m"/>
    <connection from=":45_16" to="-46" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":45_6" to="58" fromLane="0" toLane="1" via=":45_17_0" dir="r" state="m"/>
    <connection from=":45_17" to="58" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":45_7" to="64" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":45_7" to="64" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":45_9" to="-54" fromLane="0" toLane="1" via=":45_18_0" dir="l" state="m"/>
    <connection from=":45_18" to="-54" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":45_10" to="-46" fromLane="0" toLane="1" via=":45_19_0" dir="r" state="m"/>
    <connection from=":45_19" to="-46" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":45_11" to="58" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":45_12" to="64" fromLane="0" toLane="2" via=":45_20_0" dir="l" state="m"/>
    <connection from=":45_20" to="64" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":468_0" to="910" fromLane="0" toLane="1" via=":468_13_0" dir="r" state="m"/>
    <connection from=":468_13" to="910" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":468_1" to="916" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":468_2" to="900" fromLane="0" toLane="1" via=":468_14_0" dir="l" state="m"/>
    <connection from=":468_14" to="900" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":468_3" to="-469" fromLane="0" toLane="1" via=":468_15_0" dir="r" state="m"/>
    <connection from=":468_15" to="-469" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":468_4" to="910" fromLane="0" toLane="2" via=":468_16_0" dir="L" state="m"/>
    <connection from=":468_16" to="910" fromLane="0" toLane="2" dir="L" state="m"/>
    <connection from=":468_5" to="916" fromLane="0" toLane="1" via=":468_17_0" dir="l" state="m"/>
    <connection from=":468_17" to="916" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":468_6" to="900" fromLane="0" toLane="1" via=":468_18_0" dir="r" state="m"/>
    <connection from=":468_18" to="900" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":468_7" to="-469" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":468_7" to="-469" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":468_9" to="910" fromLane="0" toLane="2" via=":468_19_0" dir="l" state="m"/>
    <connection from=":468_19" to="910" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":468_10" to="916" fromLane="0" toLane="1" via=":468_20_0" dir="r" state="m"/>
    <connection from=":468_20" to="916" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":468_11" to="900" fromLane="0" toLane="1" via=":468_21_0" dir="R" state="m"/>
    <connection from=":468_21" to="900" fromLane="0" toLane="1" dir="R" state="m"/>
    <connection from=":468_12" to="-469" fromLane="0" toLane="2" via=":468_22_0" dir="l" state="m"/>
    <connection from=":468_22" to="-469" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":49_0" to="-843" fromLane="0" toLane="1" via=":49_7_0" dir="r" state="m"/>
    <connection from=":49_7" to="-843" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":49_1" to="1254" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":49_2" to="-50" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":49_2" to="-50" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":49_4" to="-843" fromLane="0" toLane="1" via=":49_8_0" dir="l" state="m"/>
    <connection from=":49_8" to="-843" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":49_5" to="1254" fromLane="0" toLane="1" via=":49_9_0" dir="r" state="m"/>
    <connection from=":49_9" to="1254" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":49_6" to="-50" fromLane="0" toLane="2" via=":49_10_0" dir="l" state="m"/>
    <connection from=":49_10" to="-50" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":57_0" to="-58" fromLane="0" toLane="1" via=":57_13_0" dir="r" state="m"/>
    <connection from=":57_13" to="-58" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":57_1" to="77" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":57_2" to="73" fromLane="0" toLane="1" via=":57_14_0" dir="L" state="m"/>
    <connection from=":57_14" to="73" fromLane="0" toLane="1" dir="L" state="m"/>
    <connection from=":57_3" to="71" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":57_3" to="71" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":57_5" to="-58" fromLane="0" toLane="2" via=":57_15_0" dir="L" state="m"/>
    <connection from=":57_15" to="-58" fromLane="0" toLane="2" dir="L" state="m"/>
    <connection from=":57_6" to="77" fromLane="0" toLane="1" via=":57_16_0" dir="l" state="m"/>
    <connection from=":57_16" to="77" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":57_7" to="73" fromLane="0" toLane="1" via=":57_17_0" dir="r" state="m"/>
    <connection from=":57_17" to="73" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":57_8" to="71" fromLane="0" toLane="2" dir="s" state="M"/>
    <connection from=":57_9" to="-58" fromLane="0" toLane="2" via=":57_18_0" dir="l" state="m"/>
    <connection from=":57_18" to="-58" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":57_10" to="77" fromLane="0" toLane="1" via=":57_19_0" dir="r" state="m"/>
    <connection from=":57_19" to="77" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":57_11" to="73" fromLane="0" toLane="1" via=":57_20_0" dir="R" state="m"/>
    <connection from=":57_20" to="73" fromLane="0" toLane="1" dir="R" state="m"/>
    <connection from=":57_12" to="71" fromLane="0" toLane="2" via=":57_21_0" dir="l" state="m"/>
    <connection from=":57_21" to="71" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":583_0" to="-584" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":583_1" to="-917" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":592_0" to="-593" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":592_1" to="1151" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":63_0" to="85" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":63_1" to="-64" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":63_2" to="-92" fromLane="0" toLane="1" via=":63_7_0" dir="r" state="m"/>
    <connection from=":63_7" to="-92" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":63_3" to="85" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":63_4" to="-64" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":63_4" to="-64" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":63_6" to="-92" fromLane="0" toLane="1" via=":63_8_0" dir="l" state="m"/>
    <connection from=":63_8" to="-92" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":70_0" to="108" fromLane="0" toLane="1" via=":70_14_0" dir="R" state="m"/>
    <connection from=":70_14" to="108" fromLane="0" toLane="1" dir="R" state="m"/>
    <connection from=":70_1" to="92" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":70_2" to="-71" fromLane="0" toLane="2" via=":70_15_0" dir="l" state="m"/>
    <connection from=":70_15" to="-71" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":70_3" to="96" fromLane="0" toLane="1" via=":70_16_0" dir="r" state="m"/>
    <connection from=":70_16" to="96" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":70_4" to="108" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":70_4" to="108" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":70_6" to="92" fromLane="0" toLane="1" via=":70_17_0" dir="l" state="m"/>
    <connection from=":70_17" to="92" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":70_7" to="-71" fromLane="0" toLane="1" via=":70_18_0" dir="r" state="m"/>
    <connection from=":70_18" to="-71" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":70_8" to="96" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":70_9" to="108" fromLane="0" toLane="2" via=":70_19_0" dir="l" state="m"/>
    <connection from=":70_19" to="108" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":70_10" to="92" fromLane="0" toLane="1" via=":70_20_0" dir="r" state="m"/>
    <connection from=":70_20" to="92" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":70_11" to="-71" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":70_11" to="-71" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":70_13" to="96" fromLane="0" toLane="1" via=":70_21_0" dir="L" state="m"/>
    <connection from=":70_21" to="96" fromLane="0" toLane="1" dir="L" state="m"/>
    <connection from=":739_0" to="1360" fromLane="0" toLane="1" via=":739_7_0" dir="r" state="m"/>
    <connection from=":739_7" to="1360" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":739_1" to="-740" fromLane="0" toLane="2" dir="s" state="M"/>
    <connection from=":739_2" to="1364" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":739_2" to="1364" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":739_4" to="1360" fromLane="0" toLane="2" via=":739_8_0" dir="l" state="m"/>
    <connection from=":739_8" to="1360" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":739_5" to="-740" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":739_6" to="1364" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":76_0" to="111" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":76_0" to="111" fromLane="1" toLane="2" dir="l" state="M"/>
    <connection from=":76_2" to="-77" fromLane="0" toLane="1" via=":76_3_0" dir="r" state="m"/>
    <connection from=":76_3" to="-77" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":84_0" to="115" fromLane="0" toLane="1" via=":84_6_0" dir="r" state="m"/>
    <connection from=":84_6" to="115" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":84_1" to="-85" fromLane="0" toLane="1" via=":84_7_0" dir="l" state="m"/>
    <connection from=":84_7" to="-85" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":84_2" to="113" fromLane="0" toLane="1" via=":84_8_0" dir="r" state="m"/>
    <connection from=":84_8" to="113" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":84_3" to="115" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":84_4" to="-85" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":84_5" to="113" fromLane="0" toLane="2" via=":84_9_0" dir="l" state="m"/>
    <connection from=":84_9" to="113" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":882_0" to="1468" fromLane="0" toLane="1" via=":882_7_0" dir="r" state="m"/>
    <connection from=":882_7" to="1468" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":882_1" to="-883" fromLane="0" toLane="2" via=":882_8_0" dir="l" state="m"/>
    <connection from=":882_8" to="-883" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":882_2" to="1470" fromLane="0" toLane="1" via=":882_9_0" dir="r" state="m"/>
    <connection from=":882_9" to="1470" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":882_3" to="1468" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":882_4" to="-883" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":882_4" to="-883" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":882_6" to="1470" fromLane="0" toLane="2" via=":882_10_0" dir="l" state="m"/>
    <connection from=":882_10" to="1470" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":886_0" to="-887" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":886_0" to="-887" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":886_2" to="1575" fromLane="0" toLane="1" via=":886_8_0" dir="l" state="m"/>
    <connection from=":886_8" to="1575" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":886_3" to="1573" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":886_4" to="-887" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":886_5" to="1575" fromLane="0" toLane="1" via=":886_9_0" dir="r" state="m"/>
    <connection from=":886_9" to="1575" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":886_6" to="1573" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":886_6" to="1573" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":909_0" to="-1036" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":909_1" to="-910" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":909_1" to="-910" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":928_0" to="-929" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":928_0" to="-929" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":928_2" to="-1471" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":95_0" to="-96" fromLane="0" toLane="1" via=":95_13_0" dir="r" state="m"/>
    <connection from=":95_13" to="-96" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":95_1" to="134" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":95_2" to="132" fromLane="0" toLane="1" via=":95_14_0" dir="l" state="m"/>
    <connection from=":95_14" to="132" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":95_3" to="122" fromLane="0" toLane="1" via=":95_15_0" dir="r" state="m"/>
    <connection from=":95_15" to="122" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":95_4" to="-96" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":95_4" to="-96" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":95_6" to="134" fromLane="0" toLane="1" via=":95_16_0" dir="l" state="m"/>
    <connection from=":95_16" to="134" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":95_7" to="132" fromLane="0" toLane="1" via=":95_17_0" dir="r" state="m"/>
    <connection from=":95_17" to="132" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":95_8" to="122" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":95_9" to="-96" fromLane="0" toLane="2" via=":95_18_0" dir="l" state="m"/>
    <connection from=":95_18" to="-96" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":95_10" to="134" fromLane="0" toLane="1" via=":95_19_0" dir="r" state="m"/>
    <connection from=":95_19" to="134" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":95_11" to="132" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":95_12" to="122" fromLane="0" toLane="1" via=":95_20_0" dir="l" state="m"/>
    <connection from=":95_20" to="122" fromLane="0" toLane="1" dir="l" state="m"/>

    <connection from=":1_c0" to=":1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1_c1" to=":1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1_c2" to=":1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1_c3" to=":1_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1_w0" to=":1_c3" fromLane="0" toLane="0" tl="1" linkIndex="17" dir="s" state="M"/>
    <connection from=":1_w0" to="3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-15" to=":1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1_w1" to=":1_c0" fromLane="0" toLane="0" tl="1" linkIndex="14" dir="s" state="M"/>
    <connection from=":1_w1" to="15" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-35" to=":1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1_w2" to=":1_c1" fromLane="0" toLane="0" tl="1" linkIndex="15" dir="s" state="M"/>
    <connection from=":1_w2" to="35" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-5" to=":1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1_w3" to=":1_c2" fromLane="0" toLane="0" tl="1" linkIndex="16" dir="s" state="M"/>
    <connection from=":1_w3" to="5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-3" to=":1_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1039_w0" to="-1040" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1040" to=":1039_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1043_c0" to=":1043_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1043_w0" to="-1254" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1044" to=":1043_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1043_w1" to=":1043_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1043_w1" to="-1044" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1254" to=":1043_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":107_c0" to=":107_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":107_c1" to=":107_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":107_c2" to=":107_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":107_w0" to=":107_c2" fromLane="0" toLane="0" tl="107" linkIndex="11" dir="s" state="M"/>
    <connection from=":107_w0" to="-113" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-138" to=":107_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":107_w1" to=":107_c0" fromLane="0" toLane="0" tl="107" linkIndex="9" dir="s" state="M"/>
    <connection from=":107_w1" to="138" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="108" to=":107_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":107_w2" to=":107_c1" fromLane="0" toLane="0" tl="107" linkIndex="10" dir="s" state="M"/>
    <connection from=":107_w2" to="-108" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="113" to=":107_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":110_c0" to=":110_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":110_c1" to=":110_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":110_c2" to=":110_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":110_c3" to=":110_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":110_w0" to=":110_c3" fromLane="0" toLane="0" tl="110" linkIndex="18" dir="s" state="M"/>
    <connection from=":110_w0" to="-111" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1036" to=":110_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":110_w1" to=":110_c0" fromLane="0" toLane="0" tl="110" linkIndex="15" dir="s" state="M"/>
    <connection from=":110_w1" to="1036" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1040" to=":110_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":110_w2" to=":110_c1" fromLane="0" toLane="0" tl="110" linkIndex="16" dir="s" state="M"/>
    <connection from=":110_w2" to="1040" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1044" to=":110_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":110_w3" to=":110_c2" fromLane="0" toLane="0" tl="110" linkIndex="17" dir="s" state="M"/>
    <connection from=":110_w3" to="1044" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="111" to=":110_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":114_c0" to=":114_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":114_c1" to=":114_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":114_c2" to=":114_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":114_c3" to=":114_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":114_w0" to=":114_c3" fromLane="0" toLane="0" tl="114" linkIndex="18" dir="s" state="M"/>
    <connection from=":114_w0" to="147" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-143" to=":114_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":114_w1" to=":114_c0" fromLane="0" toLane="0" tl="114" linkIndex="15" dir="s" state="M"/>
    <connection from=":114_w1" to="143" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="115" to=":114_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":114_w2" to=":114_c1" fromLane="0" toLane="0" tl="114" linkIndex="16" dir="s" state="M"/>
    <connection from=":114_w2" to="-115" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-155" to=":114_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":114_w3" to=":114_c2" fromLane="0" toLane="0" tl="114" linkIndex="17" dir="s" state="M"/>
    <connection from=":114_w3" to="155" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-147" to=":114_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":121_c0" to=":121_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":121_c1" to=":121_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":121_c2" to=":121_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":121_w0" to=":121_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":121_w0" to="-122" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-275" to=":121_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":121_w1" to=":121_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":121_w1" to="275" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-321" to=":121_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":121_w2" to=":121_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":121_w2" to="321" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="122" to=":121_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":131_c0" to=":131_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":131_c1" to=":131_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":131_c2" to=":131_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":131_c3" to=":131_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":131_w0" to=":131_c3" fromLane="0" toLane="0" tl="131" linkIndex="17" dir="s" state="M"/>
    <connection from=":131_w0" to="-885" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-891" to=":131_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":131_w1" to=":131_c0" fromLane="0" toLane="0" tl="131" linkIndex="14" dir="s" state="M"/>
    <connection from=":131_w1" to="891" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-893" to=":131_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":131_w2" to=":131_c1" fromLane="0" toLane="0" tl="131" linkIndex="15" dir="s" state="M"/>
    <connection from=":131_w2" to="893" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="132" to=":131_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":131_w3" to=":131_c2" fromLane="0" toLane="0" tl="131" linkIndex="16" dir="s" state="M"/>
    <connection from=":131_w3" to="-132" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="885" to=":131_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":133_c0" to=":133_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":133_c1" to=":133_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":133_c2" to=":133_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":133_w0" to=":133_c2" fromLane="0" toLane="0" tl="133" linkIndex="8" dir="s" state="M"/>
    <connection from=":133_w0" to="469" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="134" to=":133_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":133_w1" to=":133_c0" fromLane="0" toLane="0" tl="133" linkIndex="6" dir="s" state="M"/>
    <connection from=":133_w1" to="-134" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-427" to=":133_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":133_w2" to=":133_c1" fromLane="0" toLane="0" tl="133" linkIndex="7" dir="s" state="M"/>
    <connection from=":133_w2" to="427" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-469" to=":133_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1359_w0" to="-1360" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1360" to=":1359_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1363_w0" to="-1364" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1364" to=":1363_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":137_c0" to=":137_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":137_c1" to=":137_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":137_c2" to=":137_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":137_c3" to=":137_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":137_w0" to=":137_c3" fromLane="0" toLane="0" tl="137" linkIndex="16" dir="s" state="M"/>
    <connection from=":137_w0" to="917" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-933" to=":137_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":137_w1" to=":137_c0" fromLane="0" toLane="0" tl="137" linkIndex="13" dir="s" state="M"/>
    <connection from=":137_w1" to="933" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-929" to=":137_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":137_w2" to=":137_c1" fromLane="0" toLane="0" tl="137" linkIndex="14" dir="s" state="M"/>
    <connection from=":137_w2" to="929" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="138" to=":137_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":137_w3" to=":137_c2" fromLane="0" toLane="0" tl="137" linkIndex="15" dir="s" state="M"/>
    <connection from=":137_w3" to="-138" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-917" to=":137_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":14_c0" to=":14_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":14_c1" to=":14_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":14_c2" to=":14_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":14_w0" to=":14_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":14_w0" to="-15" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1151" to=":14_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":14_w1" to=":14_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":14_w1" to="-1151" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-54" to=":14_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":14_w2" to=":14_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":14_w2" to="54" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="15" to=":14_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":142_c0" to=":142_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":142_c1" to=":142_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":142_c2" to=":142_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":142_c3" to=":142_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":142_w0" to=":142_c3" fromLane="0" toLane="0" tl="142" linkIndex="16" dir="s" state="M"/>
    <connection from=":142_w0" to="578" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-576" to=":142_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":142_w1" to=":142_c0" fromLane="0" toLane="0" tl="142" linkIndex="13" dir="s" state="M"/>
    <connection from=":142_w1" to="576" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-584" to=":142_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":142_w2" to=":142_c1" fromLane="0" toLane="0" tl="142" linkIndex="14" dir="s" state="M"/>
    <connection from=":142_w2" to="584" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="143" to=":142_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":142_w3" to=":142_c2" fromLane="0" toLane="0" tl="142" linkIndex="15" dir="s" state="M"/>
    <connection from=":142_w3" to="-143" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-578" to=":142_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":146_w0" to="-147" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="147" to=":146_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1467_w0" to="-1468" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1468" to=":1467_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1469_w0" to="-1470" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1470" to=":1469_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1472_w0" to="-1473" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1473" to=":1472_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":154_c0" to=":154_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":154_c1" to=":154_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":154_c2" to=":154_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":154_c3" to=":154_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":154_w0" to=":154_c3" fromLane="0" toLane="0" tl="154" linkIndex="18" dir="s" state="M"/>
    <connection from=":154_w0" to="591" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="155" to=":154_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":154_w1" to=":154_c0" fromLane="0" toLane="0" tl="154" linkIndex="15" dir="s" state="M"/>
    <connection from=":154_w1" to="-155" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-593" to=":154_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":154_w2" to=":154_c1" fromLane="0" toLane="0" tl="154" linkIndex="16" dir="s" state="M"/>
    <connection from=":154_w2" to="593" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-595" to=":154_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":154_w3" to=":154_c2" fromLane="0" toLane="0" tl="154" linkIndex="17" dir="s" state="M"/>
    <connection from=":154_w3" to="595" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-591" to=":154_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1564_w0" to="-1565" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1565" to=":1564_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1572_w0" to="-1573" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1573" to=":1572_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1574_w0" to="-1575" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1575" to=":1574_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2_w0" to="-3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="3" to=":2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":259_c0" to=":259_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":259_c1" to=":259_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":259_c2" to=":259_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":259_c3" to=":259_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":259_w0" to=":259_c3" fromLane="0" toLane="0" tl="259" linkIndex="17" dir="s" state="M"/>
    <connection from=":259_w0" to="700" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-740" to=":259_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":259_w1" to=":259_c0" fromLane="0" toLane="0" tl="259" linkIndex="14" dir="s" state="M"/>
    <connection from=":259_w1" to="740" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="260" to=":259_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":259_w2" to=":259_c1" fromLane="0" toLane="0" tl="259" linkIndex="15" dir="s" state="M"/>
    <connection from=":259_w2" to="-260" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-704" to=":259_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":259_w3" to=":259_c2" fromLane="0" toLane="0" tl="259" linkIndex="16" dir="s" state="M"/>
    <connection from=":259_w3" to="704" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-700" to=":259_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":270_c0" to=":270_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":270_c1" to=":270_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":270_c2" to=":270_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":270_c3" to=":270_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":270_w0" to=":270_c3" fromLane="0" toLane="0" tl="270" linkIndex="16" dir="s" state="M"/>
    <connection from=":270_w0" to="883" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="271" to=":270_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":270_w1" to=":270_c0" fromLane="0" toLane="0" tl="270" linkIndex="13" dir="s" state="M"/>
    <connection from=":270_w1" to="-271" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-843" to=":270_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":270_w2" to=":270_c1" fromLane="0" toLane="0" tl="270" linkIndex="14" dir="s" state="M"/>
    <connection from=":270_w2" to="843" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-849" to=":270_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":270_w3" to=":270_c2" fromLane="0" toLane="0" tl="270" linkIndex="15" dir="s" state="M"/>
    <connection from=":270_w3" to="849" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-883" to=":270_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":274_c0" to=":274_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":274_c1" to=":274_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":274_c2" to=":274_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":274_c3" to=":274_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":274_w0" to=":274_c3" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":274_w0" to="1471" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1565" to=":274_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":274_w1" to=":274_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":274_w1" to="1565" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1473" to=":274_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":274_w2" to=":274_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":274_w2" to="1473" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="275" to=":274_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":274_w3" to=":274_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":274_w3" to="-275" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1471" to=":274_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":320_c0" to=":320_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":320_c1" to=":320_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":320_c2" to=":320_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":320_w0" to=":320_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":320_w0" to="-321" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-887" to=":320_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":320_w1" to=":320_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":320_w1" to="887" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-885" to=":320_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":320_w2" to=":320_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":320_w2" to="885" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="321" to=":320_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":34_c0" to=":34_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":34_c1" to=":34_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":34_c2" to=":34_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":34_c3" to=":34_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":34_w0" to=":34_c3" fromLane="0" toLane="0" tl="34" linkIndex="17" dir="s" state="M"/>
    <connection from=":34_w0" to="-35" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-46" to=":34_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":34_w1" to=":34_c0" fromLane="0" toLane="0" tl="34" linkIndex="14" dir="s" state="M"/>
    <connection from=":34_w1" to="46" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-50" to=":34_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":34_w2" to=":34_c1" fromLane="0" toLane="0" tl="34" linkIndex="15" dir="s" state="M"/>
    <connection from=":34_w2" to="50" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-42" to=":34_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":34_w3" to=":34_c2" fromLane="0" toLane="0" tl="34" linkIndex="16" dir="s" state="M"/>
    <connection from=":34_w3" to="42" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="35" to=":34_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":4_c0" to=":4_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":4_c1" to=":4_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":4_c2" to=":4_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":4_w0" to=":4_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":4_w0" to="260" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="5" to=":4_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":4_w1" to=":4_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":4_w1" to="-5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-52" to=":4_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":4_w2" to=":4_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":4_w2" to="52" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-260" to=":4_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":41_c0" to=":41_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":41_c1" to=":41_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":41_c2" to=":41_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":41_w0" to=":41_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":41_w0" to="-52" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="42" to=":41_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":41_w1" to=":41_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":41_w1" to="-42" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-271" to=":41_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":41_w2" to=":41_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":41_w2" to="271" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="52" to=":41_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":426_w0" to="-427" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="427" to=":426_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":45_c0" to=":45_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":45_c1" to=":45_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":45_c2" to=":45_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":45_c3" to=":45_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":45_w0" to=":45_c3" fromLane="0" toLane="0" tl="45" linkIndex="16" dir="s" state="M"/>
    <connection from=":45_w0" to="-54" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-64" to=":45_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":45_w1" to=":45_c0" fromLane="0" toLane="0" tl="45" linkIndex="13" dir="s" state="M"/>
    <connection from=":45_w1" to="64" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-58" to=":45_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":45_w2" to=":45_c1" fromLane="0" toLane="0" tl="45" linkIndex="14" dir="s" state="M"/>
    <connection from=":45_w2" to="58" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="46" to=":45_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":45_w3" to=":45_c2" fromLane="0" toLane="0" tl="45" linkIndex="15" dir="s" state="M"/>
    <connection from=":45_w3" to="-46" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="54" to=":45_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":468_c0" to=":468_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":468_c1" to=":468_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":468_c2" to=":468_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":468_c3" to=":468_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":468_w0" to=":468_c3" fromLane="0" toLane="0" tl="468" linkIndex="16" dir="s" state="M"/>
    <connection from=":468_w0" to="910" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="469" to=":468_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":468_w1" to=":468_c0" fromLane="0" toLane="0" tl="468" linkIndex="13" dir="s" state="M"/>
    <connection from=":468_w1" to="-469" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-900" to=":468_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":468_w2" to=":468_c1" fromLane="0" toLane="0" tl="468" linkIndex="14" dir="s" state="M"/>
    <connection from=":468_w2" to="900" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-916" to=":468_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":468_w3" to=":468_c2" fromLane="0" toLane="0" tl="468" linkIndex="15" dir="s" state="M"/>
    <connection from=":468_w3" to="916" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-910" to=":468_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":49_c0" to=":49_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":49_c1" to=":49_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":49_c2" to=":49_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":49_w0" to=":49_c2" fromLane="0" toLane="0" tl="49" linkIndex="9" dir="s" state="M"/>
    <connection from=":49_w0" to="-843" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="50" to=":49_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":49_w1" to=":49_c0" fromLane="0" toLane="0" tl="49" linkIndex="7" dir="s" state="M"/>
    <connection from=":49_w1" to="-50" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1254" to=":49_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":49_w2" to=":49_c1" fromLane="0" toLane="0" tl="49" linkIndex="8" dir="s" state="M"/>
    <connection from=":49_w2" to="1254" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="843" to=":49_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":57_c0" to=":57_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":57_c1" to=":57_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":57_c2" to=":57_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":57_c3" to=":57_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":57_w0" to=":57_c3" fromLane="0" toLane="0" tl="57" linkIndex="16" dir="s" state="M"/>
    <connection from=":57_w0" to="-58" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-71" to=":57_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":57_w1" to=":57_c0" fromLane="0" toLane="0" tl="57" linkIndex="13" dir="s" state="M"/>
    <connection from=":57_w1" to="71" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-73" to=":57_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":57_w2" to=":57_c1" fromLane="0" toLane="0" tl="57" linkIndex="14" dir="s" state="M"/>
    <connection from=":57_w2" to="73" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-77" to=":57_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":57_w3" to=":57_c2" fromLane="0" toLane="0" tl="57" linkIndex="15" dir="s" state="M"/>
    <connection from=":57_w3" to="77" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="58" to=":57_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":575_w0" to="-576" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="576" to=":575_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":577_w0" to="-578" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="578" to=":577_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":583_c0" to=":583_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":583_w0" to="-584" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="917" to=":583_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":583_w1" to=":583_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":583_w1" to="-917" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="584" to=":583_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":590_w0" to="-591" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="591" to=":590_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":592_c0" to=":592_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":592_w0" to="-593" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1151" to=":592_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":592_w1" to=":592_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":592_w1" to="1151" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="593" to=":592_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":594_w0" to="-595" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="595" to=":594_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":63_c0" to=":63_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":63_c1" to=":63_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":63_c2" to=":63_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":63_w0" to=":63_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":63_w0" to="85" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="92" to=":63_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":63_w1" to=":63_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":63_w1" to="-92" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="64" to=":63_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":63_w2" to=":63_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":63_w2" to="-64" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-85" to=":63_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":699_w0" to="-700" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="700" to=":699_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":70_c0" to=":70_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":70_c1" to=":70_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":70_c2" to=":70_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":70_c3" to=":70_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":70_w0" to=":70_c3" fromLane="0" toLane="0" tl="70" linkIndex="17" dir="s" state="M"/>
    <connection from=":70_w0" to="108" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-96" to=":70_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":70_w1" to=":70_c0" fromLane="0" toLane="0" tl="70" linkIndex="14" dir="s" state="M"/>
    <connection from=":70_w1" to="96" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="71" to=":70_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":70_w2" to=":70_c1" fromLane="0" toLane="0" tl="70" linkIndex="15" dir="s" state="M"/>
    <connection from=":70_w2" to="-71" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-92" to=":70_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":70_w3" to=":70_c2" fromLane="0" toLane="0" tl="70" linkIndex="16" dir="s" state="M"/>
    <connection from=":70_w3" to="92" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-108" to=":70_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":703_w0" to="-704" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="704" to=":703_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":72_w0" to="-73" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="73" to=":72_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":739_c0" to=":739_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":739_c1" to=":739_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":739_c2" to=":739_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":739_w0" to=":739_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":739_w0" to="1360" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1364" to=":739_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":739_w1" to=":739_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":739_w1" to="1364" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="740" to=":739_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":739_w2" to=":739_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":739_w2" to="-740" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1360" to=":739_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":76_c0" to=":76_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":76_w0" to="111" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="77" to=":76_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":76_w1" to=":76_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":76_w1" to="-77" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-111" to=":76_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":84_c0" to=":84_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":84_c1" to=":84_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":84_c2" to=":84_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":84_w0" to=":84_c2" fromLane="0" toLane="0" tl="84" linkIndex="8" dir="s" state="M"/>
    <connection from=":84_w0" to="115" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-113" to=":84_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":84_w1" to=":84_c0" fromLane="0" toLane="0" tl="84" linkIndex="6" dir="s" state="M"/>
    <connection from=":84_w1" to="113" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="85" to=":84_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":84_w2" to=":84_c1" fromLane="0" toLane="0" tl="84" linkIndex="7" dir="s" state="M"/>
    <connection from=":84_w2" to="-85" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-115" to=":84_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":848_w0" to="-849" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="849" to=":848_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":882_c0" to=":882_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":882_c1" to=":882_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":882_c2" to=":882_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":882_w0" to=":882_c2" fromLane="0" toLane="0" tl="882" linkIndex="9" dir="s" state="M"/>
    <connection from=":882_w0" to="1468" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1470" to=":882_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":882_w1" to=":882_c0" fromLane="0" toLane="0" tl="882" linkIndex="7" dir="s" state="M"/>
    <connection from=":882_w1" to="1470" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="883" to=":882_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":882_w2" to=":882_c1" fromLane="0" toLane="0" tl="882" linkIndex="8" dir="s" state="M"/>
    <connection from=":882_w2" to="-883" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1468" to=":882_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":886_c0" to=":886_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":886_c1" to=":886_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":886_c2" to=":886_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":886_w0" to=":886_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":886_w0" to="-887" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1573" to=":886_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":886_w1" to=":886_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":886_w1" to="1573" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1575" to=":886_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":886_w2" to=":886_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":886_w2" to="1575" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="887" to=":886_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":890_w0" to="-891" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="891" to=":890_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":892_w0" to="-893" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="893" to=":892_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":899_w0" to="-900" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="900" to=":899_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":909_c0" to=":909_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":909_w0" to="-1036" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="910" to=":909_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":909_w1" to=":909_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":909_w1" to="-910" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1036" to=":909_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":915_w0" to="-916" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="916" to=":915_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":928_c0" to=":928_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":928_w0" to="-929" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1471" to=":928_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":928_w1" to=":928_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":928_w1" to="-1471" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="929" to=":928_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":932_w0" to="-933" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="933" to=":932_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":95_c0" to=":95_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":95_c1" to=":95_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":95_c2" to=":95_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":95_c3" to=":95_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":95_w0" to=":95_c3" fromLane="0" toLane="0" tl="95" linkIndex="16" dir="s" state="M"/>
    <connection from=":95_w0" to="-96" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-122" to=":95_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":95_w1" to=":95_c0" fromLane="0" toLane="0" tl="95" linkIndex="13" dir="s" state="M"/>
    <connection from=":95_w1" to="122" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-132" to=":95_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":95_w2" to=":95_c1" fromLane="0" toLane="0" tl="95" linkIndex="14" dir="s" state="M"/>
    <connection from=":95_w2" to="132" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-134" to=":95_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":95_w3" to=":95_c2" fromLane="0" toLane="0" tl="95" linkIndex="15" dir="s" state="M"/>
    <connection from=":95_w3" to="134" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="96" to=":95_w3" fromLane="0" toLane="0" dir="s" state="M"/>
</net>
