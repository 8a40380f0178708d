<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-21T11:45:58.907969+00:00 by Eclipse SUMO netgenerate 1.28.0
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
        <output-file value="results/unseen_screen_s18/networks/screen_342.net.xml"/>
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
        <seed value="342"/>
    </random_number>

</netgenerateConfiguration>
-->

<net version="1.20" junctionCornerDetail="5" walkingareas="true" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="229.68,361.74" convBoundary="0.00,0.00,914.38,1089.60" origBoundary="-229.68,-361.74,684.70,727.86" projParameter="!"/>

    <edge id=":1_0" function="internal">
        <lane id=":1_0_0" index="0" disallow="pedestrian" speed="10.18" length="9.76" shape="242.28,365.44 237.99,366.14 234.57,367.37 233.12,368.39"/>
    </edge>
    <edge id=":1_1" function="internal">
        <lane id=":1_1_0" index="0" disallow="pedestrian" speed="13.89" length="23.81" shape="242.28,365.44 234.17,365.87 228.47,365.03 223.34,362.37 220.08,359.81"/>
        <lane id=":1_1_1" index="1" disallow="pedestrian" speed="13.89" length="21.25" shape="242.00,362.26 234.63,362.64 229.46,361.88 224.80,359.46 222.14,357.36"/>
    </edge>
    <edge id=":1_3" function="internal">
        <lane id=":1_3_0" index="0" disallow="pedestrian" speed="9.17" length="6.46" shape="242.00,362.26 235.94,361.79 235.62,361.57"/>
    </edge>
    <edge id=":1_14" function="internal">
        <lane id=":1_14_0" index="0" disallow="pedestrian" speed="10.18" length="4.22" shape="233.12,368.39 232.02,369.16 230.34,371.50"/>
    </edge>
    <edge id=":1_15" function="internal">
        <lane id=":1_15_0" index="0" disallow="pedestrian" speed="13.89" length="4.00" shape="220.08,359.81 216.94,357.34"/>
        <lane id=":1_15_1" index="1" disallow="pedestrian" speed="13.89" length="4.00" shape="222.14,357.36 218.99,354.89"/>
    </edge>
    <edge id=":1_16" function="internal">
        <lane id=":1_16_0" index="0" disallow="pedestrian" speed="9.17" length="16.53" shape="235.62,361.57 232.07,359.13 230.37,354.27 230.86,347.22"/>
    </edge>
    <edge id=":1_4" function="internal">
        <lane id=":1_4_0" index="0" disallow="pedestrian" speed="7.22" length="8.85" shape="237.14,348.43 236.61,353.31 237.20,356.71 237.53,357.08"/>
    </edge>
    <edge id=":1_5" function="internal">
        <lane id=":1_5_0" index="0" disallow="pedestrian" speed="13.89" length="23.76" shape="237.14,348.43 235.84,355.49 234.83,360.32 233.27,364.97 230.34,371.50"/>
        <lane id=":1_5_1" index="1" disallow="pedestrian" speed="13.89" length="23.76" shape="234.00,347.82 232.75,354.65 231.78,359.32 230.28,363.81 227.45,370.12"/>
    </edge>
    <edge id=":1_7" function="internal">
        <lane id=":1_7_0" index="0" disallow="pedestrian" speed="8.49" length="8.28" shape="234.00,347.82 231.84,354.60 231.04,355.45"/>
    </edge>
    <edge id=":1_17" function="internal">
        <lane id=":1_17_0" index="0" disallow="pedestrian" speed="7.22" length="4.92" shape="237.53,357.08 238.90,358.63 241.72,359.07"/>
    </edge>
    <edge id=":1_18" function="internal">
        <lane id=":1_18_0" index="0" disallow="pedestrian" speed="8.49" length="14.07" shape="231.04,355.45 228.62,358.03 224.33,358.13 218.99,354.89"/>
    </edge>
    <edge id=":1_8" function="internal">
        <lane id=":1_8_0" index="0" disallow="pedestrian" speed="6.18" length="6.94" shape="223.10,349.98 225.92,351.75 228.15,351.89 229.16,350.96"/>
    </edge>
    <edge id=":1_9" function="internal">
        <lane id=":1_9_0" index="0" disallow="pedestrian" speed="13.89" length="17.64" shape="223.10,349.98 227.96,354.33 231.65,357.35 235.73,358.95 237.70,358.99"/>
    </edge>
    <edge id=":1_10" function="internal">
        <lane id=":1_10_0" index="0" disallow="pedestrian" speed="10.50" length="5.66" shape="221.05,352.43 225.02,356.45"/>
    </edge>
    <edge id=":1_19" function="internal">
        <lane id=":1_19_0" index="0" disallow="pedestrian" speed="6.18" length="4.20" shape="229.16,350.96 229.79,350.38 230.86,347.22"/>
    </edge>
    <edge id=":1_20" function="internal">
        <lane id=":1_20_0" index="0" disallow="pedestrian" speed="13.89" length="4.02" shape="237.70,358.99 241.72,359.07"/>
    </edge>
    <edge id=":1_21" function="internal">
        <lane id=":1_21_0" index="0" disallow="pedestrian" speed="10.50" length="14.70" shape="225.02,356.45 225.43,356.87 227.95,361.29 228.63,365.71 227.45,370.12"/>
    </edge>
    <edge id=":1_11" function="internal">
        <lane id=":1_11_0" index="0" disallow="pedestrian" speed="8.13" length="7.92" shape="221.68,367.36 222.16,365.11 221.53,362.69 219.79,360.10"/>
    </edge>
    <edge id=":1_12" function="internal">
        <lane id=":1_12_0" index="0" disallow="pedestrian" speed="13.89" length="22.26" shape="221.68,367.36 224.86,361.38 227.34,357.22 229.29,353.10 230.86,347.22"/>
    </edge>
    <edge id=":1_13" function="internal">
        <lane id=":1_13_0" index="0" disallow="pedestrian" speed="12.27" length="4.02" shape="224.56,368.74 226.83,365.42"/>
    </edge>
    <edge id=":1_22" function="internal">
        <lane id=":1_22_0" index="0" disallow="pedestrian" speed="8.13" length="3.97" shape="219.79,360.10 216.94,357.34"/>
    </edge>
    <edge id=":1_23" function="internal">
        <lane id=":1_23_0" index="0" disallow="pedestrian" speed="12.27" length="16.59" shape="226.83,365.42 227.16,364.94 230.89,362.06 235.74,360.11 241.72,359.07"/>
    </edge>
    <edge id=":1_c0" function="crossing" crossingEdges="3 -3">
        <lane id=":1_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="239.59,357.65 240.43,367.21" outlineShape="241.58,357.47 242.42,367.04 239.76,367.39 238.47,367.70 238.44,367.39 237.59,357.83 238.54,355.49 239.20,356.69 240.21,357.35"/>
    </edge>
    <edge id=":1_c1" function="crossing" crossingEdges="55 -55">
        <lane id=":1_c1_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="228.91,348.88 238.33,350.70" outlineShape="229.29,346.91 238.71,348.74 238.30,351.52 238.27,352.72 237.95,352.66 228.53,350.84 226.54,350.08 227.48,350.02 228.26,349.47 228.86,348.44"/>
    </edge>
    <edge id=":1_c2" function="crossing" crossingEdges="13 -13">
        <lane id=":1_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="217.45,359.85 225.66,350.03" outlineShape="215.91,358.57 224.12,348.75 225.42,349.66 226.54,350.08 227.48,350.02 228.26,349.47 227.19,351.32 218.98,361.13 218.77,361.39 217.66,360.15"/>
    </edge>
    <edge id=":1_c3" function="crossing" crossingEdges="9 -9">
        <lane id=":1_c3_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="232.65,370.38 221.10,364.86" outlineShape="231.87,372.23 220.23,366.67 220.54,365.55 220.43,364.34 219.92,363.04 218.99,361.64 234.73,369.16 233.90,369.66 232.66,370.82"/>
    </edge>
    <edge id=":1_w0" function="walkingarea">
        <lane id=":1_w0_0" index="0" allow="pedestrian" speed="2.78" length="7.22" width="4.00" shape="231.78,372.18 233.59,373.05 242.60,369.03 242.42,367.04 239.76,367.39 237.45,367.95 235.49,368.70 233.90,369.66 232.66,370.82"/>
    </edge>
    <edge id=":1_w1" function="walkingarea">
        <lane id=":1_w1_0" index="0" allow="pedestrian" speed="2.78" length="5.77" width="4.00" shape="241.58,357.47 241.40,355.48 240.67,349.11 238.71,348.74 238.30,351.52 238.24,353.77 238.54,355.49 239.20,356.69 240.21,357.35"/>
    </edge>
    <edge id=":1_w2" function="walkingarea">
        <lane id=":1_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.36" width="4.00" shape="229.29,346.91 227.32,346.53 225.41,347.22 224.12,348.75 225.42,349.66 226.54,350.08 227.48,350.02 228.26,349.47 228.86,348.44"/>
    </edge>
    <edge id=":1_w3" function="walkingarea">
        <lane id=":1_w3_0" index="0" allow="pedestrian" speed="2.78" length="5.56" width="4.00" shape="215.91,358.57 214.63,360.10 218.43,365.81 220.23,366.67 220.54,365.55 220.43,364.34 219.92,363.04 218.99,361.64 217.66,360.15"/>
    </edge>
    <edge id=":100_0" function="internal">
        <lane id=":100_0_0" index="0" disallow="pedestrian" speed="8.30" length="9.49" shape="376.58,502.00 374.98,501.12 372.93,500.83 370.44,501.15 367.50,502.06"/>
    </edge>
    <edge id=":100_1" function="internal">
        <lane id=":100_1_0" index="0" disallow="pedestrian" speed="10.05" length="14.59" shape="376.58,502.00 373.62,498.96 371.72,495.83 370.90,492.60 371.15,489.26"/>
    </edge>
    <edge id=":100_2" function="internal">
        <lane id=":100_2_0" index="0" disallow="pedestrian" speed="8.83" length="11.09" shape="374.26,489.98 374.12,492.41 374.80,494.82 376.31,497.20 378.66,499.57"/>
    </edge>
    <edge id=":100_3" function="internal">
        <lane id=":100_3_0" index="0" disallow="pedestrian" speed="10.04" length="12.56" shape="374.26,489.98 373.19,493.04 371.52,495.58 369.24,497.59 366.36,499.07"/>
    </edge>
    <edge id=":100_4" function="internal">
        <lane id=":100_4_0" index="0" disallow="pedestrian" speed="7.26" length="1.96" shape="364.07,493.09 365.51,492.35 365.77,492.12"/>
        <lane id=":100_4_1" index="1" disallow="pedestrian" speed="8.76" length="5.30" shape="365.21,496.08 367.38,494.97 369.09,493.46 369.41,492.97"/>
    </edge>
    <edge id=":100_6" function="internal">
        <lane id=":100_6_0" index="0" disallow="pedestrian" speed="10.17" length="14.60" shape="365.21,496.08 368.48,495.37 371.81,495.71 375.20,497.11 378.66,499.57"/>
    </edge>
    <edge id=":100_7" function="internal">
        <lane id=":100_7_0" index="0" disallow="pedestrian" speed="7.26" length="4.33" shape="365.77,492.12 366.65,491.34 367.49,490.07 368.03,488.54"/>
        <lane id=":100_7_1" index="1" disallow="pedestrian" speed="8.76" length="4.12" shape="369.41,492.97 370.34,491.56 371.15,489.26"/>
    </edge>
    <edge id=":100_c0" function="crossing" crossingEdges="-705 705">
        <lane id=":100_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="378.18,497.05 374.02,501.92" outlineShape="379.70,498.35 375.54,503.22 374.77,502.74 373.80,502.48 372.65,502.43 371.31,502.59 370.69,502.74 376.98,495.38 377.14,495.65 378.26,496.99"/>
    </edge>
    <edge id=":100_c1" function="crossing" crossingEdges="-101 101">
        <lane id=":100_c1_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="366.02,490.13 375.37,492.29" outlineShape="366.47,488.18 375.82,490.35 375.92,490.37 375.82,490.35 375.68,491.66 375.85,492.98 376.34,494.31 376.52,494.61 374.92,494.24 365.57,492.08 363.59,491.55 364.25,491.25 364.89,490.81 365.44,490.28 365.88,489.67 366.23,488.97"/>
    </edge>
    <edge id=":100_c2" function="crossing" crossingEdges="139 -139">
        <lane id=":100_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="369.94,502.84 365.37,490.88" outlineShape="368.07,503.55 363.50,491.60 364.25,491.25 364.89,490.81 365.44,490.28 365.88,489.67 366.23,488.97 366.47,488.18 367.23,490.17 371.81,502.12 371.96,502.51 371.31,502.59 369.79,502.96"/>
    </edge>
    <edge id=":100_w0" function="walkingarea">
        <lane id=":100_w0_0" index="0" allow="pedestrian" speed="2.78" length="4.40" width="4.00" shape="368.07,503.55 368.78,505.42 374.25,504.74 375.54,503.22 374.77,502.74 373.80,502.48 372.65,502.43 371.31,502.59 369.79,502.96"/>
    </edge>
    <edge id=":100_w1" function="walkingarea">
        <lane id=":100_w1_0" index="0" allow="pedestrian" speed="2.78" length="5.29" width="4.00" shape="379.70,498.35 381.00,496.83 377.77,490.80 375.82,490.35 375.68,491.66 375.85,492.98 376.34,494.31 377.14,495.65 378.26,496.99"/>
    </edge>
    <edge id=":100_w2" function="walkingarea">
        <lane id=":100_w2_0" index="0" allow="pedestrian" speed="2.78" length="2.49" width="4.00" shape="366.47,488.18 364.52,487.73 362.78,489.73 363.50,491.60 364.25,491.25 364.89,490.81 365.44,490.28 365.88,489.67 366.23,488.97"/>
    </edge>
    <edge id=":1003_w0" function="walkingarea">
        <lane id=":1003_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.80" width="2.00" shape="68.77,966.15 66.99,965.25 81.97,972.83 80.19,971.93"/>
    </edge>
    <edge id=":1011_w0" function="walkingarea">
        <lane id=":1011_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.80" width="2.00" shape="0.23,856.80 0.30,854.81 -0.30,871.59 -0.23,869.60"/>
    </edge>
    <edge id=":102_0" function="internal">
        <lane id=":102_0_0" index="0" disallow="pedestrian" speed="8.31" length="1.98" shape="470.12,417.82 469.79,417.59 469.55,417.46 469.28,417.36 468.89,417.26"/>
        <lane id=":102_0_1" index="1" disallow="pedestrian" speed="11.24" length="1.98" shape="471.96,415.20 471.33,414.77 470.87,414.51 470.38,414.34 469.63,414.15"/>
    </edge>
    <edge id=":102_2" function="internal">
        <lane id=":102_2_0" index="0" disallow="pedestrian" speed="13.56" length="3.80" shape="470.38,411.04 471.47,411.31 472.20,411.57 472.88,411.95 473.81,412.59"/>
    </edge>
    <edge id=":102_c0" function="crossing" crossingEdges="1334 -1334">
        <lane id=":102_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="473.09,410.13 467.57,417.98" outlineShape="474.73,411.28 469.20,419.13 468.40,419.33 468.05,420.77 469.15,419.21 465.93,416.83 471.46,408.98 471.05,409.56 471.66,409.71 472.33,409.90 472.86,410.10 473.37,410.37 473.96,410.74"/>
    </edge>
    <edge id=":102_w0" function="walkingarea">
        <lane id=":102_w0_0" index="0" allow="pedestrian" speed="2.78" length="1.52" width="4.00" shape="468.52,418.82 468.05,420.77 469.20,419.13 469.07,419.04 468.97,418.97 468.88,418.93 468.79,418.89 468.67,418.86"/>
    </edge>
    <edge id=":102_w1" function="walkingarea">
        <lane id=":102_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.21" width="4.00" shape="474.73,411.28 475.88,409.64 474.98,409.02 474.29,408.58 473.69,408.26 473.06,408.02 472.28,407.80 471.21,407.54 470.75,409.48 471.66,409.71 472.33,409.90 472.86,410.10 473.37,410.37 473.96,410.74"/>
    </edge>
    <edge id=":1028_w0" function="walkingarea">
        <lane id=":1028_w0_0" index="0" allow="pedestrian" speed="2.78" length="11.60" width="2.00" shape="324.83,145.73 325.69,147.54 319.90,135.23 320.75,137.04"/>
    </edge>
    <edge id=":1030_0" function="internal">
        <lane id=":1030_0_0" index="0" disallow="pedestrian" speed="6.84" length="6.83" shape="163.72,114.70 161.10,113.15 158.69,112.91 157.46,113.50"/>
    </edge>
    <edge id=":1030_1" function="internal">
        <lane id=":1030_1_0" index="0" disallow="pedestrian" speed="13.89" length="18.17" shape="163.72,114.70 159.49,111.41 156.32,109.49 152.84,108.18 147.67,106.70"/>
    </edge>
    <edge id=":1030_2" function="internal">
        <lane id=":1030_2_0" index="0" disallow="pedestrian" speed="13.89" length="6.58" shape="163.72,114.70 159.43,110.91 158.92,110.22"/>
    </edge>
    <edge id=":1030_12" function="internal">
        <lane id=":1030_12_0" index="0" disallow="pedestrian" speed="6.84" length="4.20" shape="157.46,113.50 156.48,113.97 154.47,116.35"/>
    </edge>
    <edge id=":1030_13" function="internal">
        <lane id=":1030_13_0" index="0" disallow="pedestrian" speed="13.89" length="13.04" shape="158.92,110.22 157.02,107.68 155.69,103.81 154.66,98.13"/>
    </edge>
    <edge id=":1030_3" function="internal">
        <lane id=":1030_3_0" index="0" disallow="pedestrian" speed="13.89" length="12.54" shape="160.97,97.08 161.40,102.05 161.53,105.71 162.58,108.85 162.98,109.27"/>
    </edge>
    <edge id=":1030_4" function="internal">
        <lane id=":1030_4_0" index="0" disallow="pedestrian" speed="13.89" length="19.78" shape="157.82,97.61 158.66,103.36 158.63,107.48 157.35,111.34 154.47,116.35"/>
    </edge>
    <edge id=":1030_5" function="internal">
        <lane id=":1030_5_0" index="0" disallow="pedestrian" speed="7.78" length="5.27" shape="157.82,97.61 157.96,102.87"/>
    </edge>
    <edge id=":1030_14" function="internal">
        <lane id=":1030_14_0" index="0" disallow="pedestrian" speed="13.89" length="4.04" shape="162.98,109.27 165.74,112.22"/>
    </edge>
    <edge id=":1030_15" function="internal">
        <lane id=":1030_15_0" index="0" disallow="pedestrian" speed="7.78" length="12.59" shape="157.96,102.87 156.32,106.14 152.89,107.42 147.67,106.70"/>
    </edge>
    <edge id=":1030_6" function="internal">
        <lane id=":1030_6_0" index="0" disallow="pedestrian" speed="6.19" length="6.54" shape="148.53,103.62 151.68,104.05 153.75,103.28 154.27,102.25"/>
    </edge>
    <edge id=":1030_7" function="internal">
        <lane id=":1030_7_0" index="0" disallow="pedestrian" speed="13.89" length="19.48" shape="148.53,103.62 154.08,105.20 157.81,106.62 161.20,108.68 165.74,112.22"/>
    </edge>
    <edge id=":1030_8" function="internal">
        <lane id=":1030_8_0" index="0" disallow="pedestrian" speed="7.60" length="4.68" shape="148.53,103.62 151.72,105.58 152.26,106.34"/>
    </edge>
    <edge id=":1030_16" function="internal">
        <lane id=":1030_16_0" index="0" disallow="pedestrian" speed="6.19" length="4.23" shape="154.27,102.25 154.75,101.31 154.66,98.13"/>
    </edge>
    <edge id=":1030_17" function="internal">
        <lane id=":1030_17_0" index="0" disallow="pedestrian" speed="7.60" length="10.84" shape="152.26,106.34 154.13,108.97 155.23,112.87 154.47,116.35"/>
    </edge>
    <edge id=":1030_9" function="internal">
        <lane id=":1030_9_0" index="0" disallow="pedestrian" speed="6.50" length="6.89" shape="151.76,114.64 152.87,111.98 152.56,109.77 151.31,108.51"/>
    </edge>
    <edge id=":1030_10" function="internal">
        <lane id=":1030_10_0" index="0" disallow="pedestrian" speed="13.89" length="17.42" shape="151.76,114.64 154.30,110.23 155.40,106.83 155.41,103.20 154.66,98.13"/>
    </edge>
    <edge id=":1030_11" function="internal">
        <lane id=":1030_11_0" index="0" disallow="pedestrian" speed="8.28" length="3.96" shape="151.76,114.64 154.32,111.63"/>
    </edge>
    <edge id=":1030_18" function="internal">
        <lane id=":1030_18_0" index="0" disallow="pedestrian" speed="6.50" length="4.12" shape="151.31,108.51 150.82,108.01 147.67,106.70"/>
    </edge>
    <edge id=":1030_19" function="internal">
        <lane id=":1030_19_0" index="0" disallow="pedestrian" speed="8.28" length="12.70" shape="154.32,111.63 154.79,111.07 158.13,109.48 161.78,109.86 165.74,112.22"/>
    </edge>
    <edge id=":1030_c0" function="crossing" crossingEdges="-1031 1031">
        <lane id=":1030_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="165.19,109.72 161.16,114.68" outlineShape="166.75,110.98 162.71,115.95 161.40,115.07 160.15,114.63 158.97,114.62 158.47,114.81 164.04,107.98 164.53,108.82"/>
    </edge>
    <edge id=":1030_c1" function="crossing" crossingEdges="1345 -1345">
        <lane id=":1030_c1_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="153.41,100.36 162.88,98.80" outlineShape="153.08,98.39 162.55,96.82 162.88,100.08 162.89,100.82 163.20,100.77 153.73,102.34 151.63,102.28 152.47,101.85 153.00,101.06 153.20,99.90"/>
    </edge>
    <edge id=":1030_c2" function="crossing" crossingEdges="1339 -1339">
        <lane id=":1030_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="149.16,108.78 150.89,102.62" outlineShape="147.24,108.24 148.97,102.08 150.46,102.36 151.63,102.28 152.47,101.85 153.00,101.06 152.82,103.16 151.09,109.32 150.80,110.34 150.11,109.56 148.90,108.83"/>
    </edge>
    <edge id=":1030_c3" function="crossing" crossingEdges="1337 -1337">
        <lane id=":1030_c3_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="156.89,115.51 151.48,112.10" outlineShape="155.83,117.20 150.41,113.79 151.02,112.54 151.17,111.41 150.87,110.42 150.32,109.80 152.54,110.41 157.96,113.82 159.24,114.62 158.97,114.62 157.86,115.05 156.81,115.91"/>
    </edge>
    <edge id=":1030_w0" function="walkingarea">
        <lane id=":1030_w0_0" index="0" allow="pedestrian" speed="2.78" length="4.18" width="4.00" shape="155.83,117.20 157.52,118.27 161.45,117.50 162.71,115.95 161.40,115.07 160.15,114.63 158.97,114.62 157.86,115.05 156.81,115.91"/>
    </edge>
    <edge id=":1030_w1" function="walkingarea">
        <lane id=":1030_w1_0" index="0" allow="pedestrian" speed="2.78" length="9.19" width="4.00" shape="166.75,110.98 168.01,109.43 164.52,96.50 162.55,96.82 162.88,100.08 162.90,102.70 162.95,104.89 163.38,106.86 164.53,108.82"/>
    </edge>
    <edge id=":1030_w2" function="walkingarea">
        <lane id=":1030_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.36" width="4.00" shape="153.08,98.39 151.11,98.72 149.51,100.15 148.97,102.08 150.46,102.36 151.63,102.28 152.47,101.85 153.00,101.06 153.20,99.90"/>
    </edge>
    <edge id=":1030_w3" function="walkingarea">
        <lane id=":1030_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.87" width="4.00" shape="147.24,108.24 146.69,110.16 148.72,112.72 150.41,113.79 151.02,112.54 151.17,111.41 150.87,110.42 150.11,109.56 148.90,108.83"/>
    </edge>
    <edge id=":1035_0" function="internal">
        <lane id=":1035_0_0" index="0" disallow="pedestrian" speed="7.81" length="8.22" shape="428.03,266.78 424.94,263.48 422.10,261.59 421.82,261.53"/>
    </edge>
    <edge id=":1035_1" function="internal">
        <lane id=":1035_1_0" index="0" disallow="pedestrian" speed="8.51" length="14.91" shape="428.03,266.78 424.87,261.76 424.06,257.48 425.60,253.92 426.21,253.48"/>
    </edge>
    <edge id=":1035_6" function="internal">
        <lane id=":1035_6_0" index="0" disallow="pedestrian" speed="7.81" length="4.83" shape="421.82,261.53 419.52,261.10 417.20,262.02"/>
    </edge>
    <edge id=":1035_7" function="internal">
        <lane id=":1035_7_0" index="0" disallow="pedestrian" speed="8.51" length="4.06" shape="426.21,253.48 429.49,251.09"/>
    </edge>
    <edge id=":1035_2" function="internal">
        <lane id=":1035_2_0" index="0" disallow="pedestrian" speed="6.30" length="5.55" shape="432.29,256.84 429.99,258.41 428.92,260.25 428.98,260.88"/>
    </edge>
    <edge id=":1035_3" function="internal">
        <lane id=":1035_3_0" index="0" disallow="pedestrian" speed="13.89" length="15.93" shape="430.89,253.97 426.64,256.03 423.77,257.53 421.03,259.26 417.20,262.02"/>
    </edge>
    <edge id=":1035_8" function="internal">
        <lane id=":1035_8_0" index="0" disallow="pedestrian" speed="6.30" length="4.28" shape="428.98,260.88 429.10,262.37 430.52,264.77"/>
    </edge>
    <edge id=":1035_4" function="internal">
        <lane id=":1035_4_0" index="0" disallow="pedestrian" speed="13.89" length="17.25" shape="413.40,256.87 417.73,254.35 421.14,253.48 424.70,252.86 429.49,251.09"/>
    </edge>
    <edge id=":1035_5" function="internal">
        <lane id=":1035_5_0" index="0" disallow="pedestrian" speed="9.08" length="3.51" shape="415.30,259.44 418.51,258.02"/>
    </edge>
    <edge id=":1035_9" function="internal">
        <lane id=":1035_9_0" index="0" disallow="pedestrian" speed="9.08" length="14.48" shape="418.51,258.02 418.82,257.88 422.53,258.24 426.43,260.54 430.52,264.77"/>
    </edge>
    <edge id=":1035_c0" function="crossing" crossingEdges="1362 -1362">
        <lane id=":1035_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="430.52,262.21 425.53,266.22" outlineShape="431.77,263.77 426.79,267.78 425.02,265.77 424.04,264.86 424.28,264.67 429.26,260.65 431.12,259.70 430.66,260.64 430.65,261.60 431.02,262.64"/>
    </edge>
    <edge id=":1035_c1" function="crossing" crossingEdges="1348 -1348">
        <lane id=":1035_c1_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="426.99,250.53 431.20,259.16" outlineShape="428.79,249.65 433.00,258.28 431.83,258.98 431.06,259.77 430.66,260.64 430.65,261.60 429.40,260.03 425.20,251.40 425.06,251.13 425.35,251.05"/>
    </edge>
    <edge id=":1035_c2" function="crossing" crossingEdges="-1036 1036">
        <lane id=":1035_c2_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="419.76,262.12 414.06,254.40" outlineShape="418.15,263.31 412.45,255.58 414.67,251.86 414.42,251.96 411.26,253.98 412.39,255.50 415.67,253.21 421.37,260.93 422.02,263.35 421.89,263.26 420.51,262.77 419.27,262.78"/>
    </edge>
    <edge id=":1035_w0" function="walkingarea">
        <lane id=":1035_w0_0" index="0" allow="pedestrian" speed="2.78" length="5.99" width="4.00" shape="418.15,263.31 419.34,264.91 425.23,269.04 426.79,267.78 425.02,265.77 423.39,264.26 421.89,263.26 420.51,262.77 419.27,262.78"/>
    </edge>
    <edge id=":1035_w1" function="walkingarea">
        <lane id=":1035_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.34" width="4.00" shape="431.77,263.77 433.33,262.51 433.87,260.08 433.00,258.28 431.83,258.98 431.06,259.77 430.66,260.64 430.65,261.60 431.02,262.64"/>
    </edge>
    <edge id=":1035_w2" function="walkingarea">
        <lane id=":1035_w2_0" index="0" allow="pedestrian" speed="2.78" length="11.11" width="4.00" shape="428.79,249.65 427.92,247.85 424.41,249.29 421.64,249.99 419.27,250.39 416.98,250.91 414.42,251.96 411.26,253.98 412.45,255.58 415.54,253.61 418.06,252.60 420.31,252.11 422.63,251.73 425.35,251.05"/>
    </edge>
    <edge id=":1045_0" function="internal">
        <lane id=":1045_0_0" index="0" disallow="pedestrian" speed="7.64" length="5.79" shape="114.12,178.72 113.84,177.26 113.87,175.85 114.22,174.48 114.88,173.15"/>
    </edge>
    <edge id=":1045_1" function="internal">
        <lane id=":1045_1_0" index="0" disallow="pedestrian" speed="5.74" length="3.07" shape="117.59,174.86 117.24,175.56 117.05,176.29 117.04,177.03 117.19,177.80"/>
    </edge>
    <edge id=":1045_c0" function="crossing" crossingEdges="-1046 1046">
        <lane id=":1045_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="118.15,175.43 112.01,177.26" outlineShape="118.72,177.35 112.59,179.17 110.27,175.69 110.20,176.79 110.33,178.25 110.67,179.74 112.49,179.20 111.44,175.34 117.58,173.51 118.94,175.71 118.80,175.97 118.70,176.23 118.65,176.50 118.63,176.78 118.65,177.06"/>
    </edge>
    <edge id=":1045_w0" function="walkingarea">
        <lane id=":1045_w0_0" index="0" allow="pedestrian" speed="2.78" length="5.18" width="4.00" shape="113.53,172.30 111.84,171.23 111.11,172.58 110.59,173.95 110.29,175.35 110.20,176.79 110.33,178.25 110.67,179.74 112.59,179.17 112.31,177.97 112.21,176.79 112.28,175.63 112.52,174.49 112.94,173.38"/>
    </edge>
    <edge id=":1045_w1" function="walkingarea">
        <lane id=":1045_w1_0" index="0" allow="pedestrian" speed="2.78" length="1.63" width="4.00" shape="118.72,177.35 120.64,176.78 118.94,175.71 118.80,175.97 118.70,176.23 118.65,176.50 118.63,176.78 118.65,177.06"/>
    </edge>
    <edge id=":1152_0" function="internal">
        <lane id=":1152_0_0" index="0" disallow="pedestrian" speed="7.82" length="7.46" shape="798.74,799.99 798.02,795.97 796.76,793.08 796.60,792.92"/>
    </edge>
    <edge id=":1152_1" function="internal">
        <lane id=":1152_1_0" index="0" disallow="pedestrian" speed="13.89" length="28.33" shape="798.74,799.99 798.07,791.39 798.50,785.38 800.50,779.68 804.53,772.06"/>
        <lane id=":1152_1_1" index="1" disallow="pedestrian" speed="13.89" length="28.33" shape="801.93,799.67 801.30,791.65 801.70,786.04 803.56,780.73 807.32,773.61"/>
    </edge>
    <edge id=":1152_3" function="internal">
        <lane id=":1152_3_0" index="0" disallow="pedestrian" speed="9.11" length="5.90" shape="801.93,799.67 802.17,793.77"/>
    </edge>
    <edge id=":1152_16" function="internal">
        <lane id=":1152_16_0" index="0" disallow="pedestrian" speed="7.82" length="4.68" shape="796.60,792.92 794.98,791.32 792.67,790.67"/>
    </edge>
    <edge id=":1152_17" function="internal">
        <lane id=":1152_17_0" index="0" disallow="pedestrian" speed="9.11" length="17.09" shape="802.17,793.77 802.20,793.08 804.59,788.82 809.09,786.89 815.70,787.28"/>
    </edge>
    <edge id=":1152_4" function="internal">
        <lane id=":1152_4_0" index="0" disallow="pedestrian" speed="6.26" length="5.92" shape="814.42,793.56 811.48,793.38 809.48,794.23 809.09,794.92"/>
    </edge>
    <edge id=":1152_5" function="internal">
        <lane id=":1152_5_0" index="0" disallow="pedestrian" speed="13.89" length="22.27" shape="814.42,793.56 808.03,792.23 803.63,791.43 799.18,790.96 792.67,790.67"/>
        <lane id=":1152_5_1" index="1" disallow="pedestrian" speed="13.89" length="22.27" shape="815.06,790.42 808.51,789.07 804.00,788.24 799.44,787.77 792.77,787.48"/>
    </edge>
    <edge id=":1152_7" function="internal">
        <lane id=":1152_7_0" index="0" disallow="pedestrian" speed="9.10" length="4.97" shape="815.06,790.42 810.38,788.76"/>
    </edge>
    <edge id=":1152_18" function="internal">
        <lane id=":1152_18_0" index="0" disallow="pedestrian" speed="6.26" length="4.28" shape="809.09,794.92 808.42,796.11 808.29,799.02"/>
    </edge>
    <edge id=":1152_19" function="internal">
        <lane id=":1152_19_0" index="0" disallow="pedestrian" speed="9.10" length="18.05" shape="810.38,788.76 808.82,788.20 805.45,784.66 804.95,779.80 807.32,773.61"/>
    </edge>
    <edge id=":1152_8" function="internal">
        <lane id=":1152_8_0" index="0" disallow="pedestrian" speed="6.25" length="5.90" shape="812.92,776.72 811.87,779.46 812.09,781.60 812.65,782.19"/>
    </edge>
    <edge id=":1152_9" function="internal">
        <lane id=":1152_9_0" index="0" disallow="pedestrian" speed="13.89" length="24.39" shape="812.92,776.72 809.70,782.81 808.10,787.36 807.75,792.16 808.29,799.02"/>
        <lane id=":1152_9_1" index="1" disallow="pedestrian" speed="13.89" length="24.39" shape="810.12,775.17 806.63,781.77 804.90,786.70 804.52,791.90 805.11,799.35"/>
    </edge>
    <edge id=":1152_11" function="internal">
        <lane id=":1152_11_0" index="0" disallow="pedestrian" speed="12.34" length="6.54" shape="810.12,775.17 806.46,780.59"/>
    </edge>
    <edge id=":1152_20" function="internal">
        <lane id=":1152_20_0" index="0" disallow="pedestrian" speed="6.25" length="4.27" shape="812.65,782.19 813.58,783.17 816.33,784.15"/>
    </edge>
    <edge id=":1152_21" function="internal">
        <lane id=":1152_21_0" index="0" disallow="pedestrian" speed="12.34" length="15.86" shape="806.46,780.59 806.40,780.67 802.27,784.56 797.72,786.83 792.77,787.48"/>
    </edge>
    <edge id=":1152_12" function="internal">
        <lane id=":1152_12_0" index="0" disallow="pedestrian" speed="10.94" length="13.44" shape="792.87,784.28 795.39,783.57 798.17,781.30 801.22,777.46 802.44,775.47"/>
    </edge>
    <edge id=":1152_13" function="internal">
        <lane id=":1152_13_0" index="0" disallow="pedestrian" speed="13.89" length="23.32" shape="792.87,784.28 799.13,784.06 804.04,783.45 809.22,783.23 816.33,784.15"/>
        <lane id=":1152_13_1" index="1" disallow="pedestrian" speed="13.89" length="23.32" shape="792.87,784.28 799.06,784.56 803.80,785.04 808.78,785.89 815.70,787.28"/>
    </edge>
    <edge id=":1152_15" function="internal">
        <lane id=":1152_15_0" index="0" disallow="pedestrian" speed="10.23" length="4.10" shape="792.87,784.28 796.87,785.17"/>
    </edge>
    <edge id=":1152_22" function="internal">
        <lane id=":1152_22_0" index="0" disallow="pedestrian" speed="10.94" length="4.00" shape="802.44,775.47 804.53,772.06"/>
    </edge>
    <edge id=":1152_23" function="internal">
        <lane id=":1152_23_0" index="0" disallow="pedestrian" speed="10.23" length="17.34" shape="796.87,785.17 797.66,785.35 801.30,788.21 803.79,792.88 805.11,799.35"/>
    </edge>
    <edge id=":1152_c0" function="crossing" crossingEdges="1386 -1386">
        <lane id=":1152_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="809.68,796.87 796.95,798.16" outlineShape="809.88,798.86 797.15,800.15 796.81,797.78 796.40,796.20 796.75,796.17 809.48,794.88 811.55,795.12 810.70,795.58 810.14,796.36 809.87,797.46"/>
    </edge>
    <edge id=":1152_c1" function="crossing" crossingEdges="1376 -1376">
        <lane id=":1152_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="814.69,782.18 812.15,794.73" outlineShape="816.65,782.58 814.11,795.12 814.09,795.22 814.11,795.12 812.68,794.96 811.55,795.12 810.70,795.58 810.14,796.36 810.19,794.33 812.73,781.78 813.55,779.90 813.75,780.84 814.33,781.60 815.30,782.18"/>
    </edge>
    <edge id=":1152_c2" function="crossing" crossingEdges="1378 -1378">
        <lane id=":1152_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="802.16,773.03 813.34,779.25" outlineShape="803.13,771.28 814.32,777.50 813.74,778.79 813.55,779.91 813.75,780.84 814.33,781.60 812.37,781.00 801.19,774.78"/>
    </edge>
    <edge id=":1152_c3" function="crossing" crossingEdges="-1153 1153">
        <lane id=":1152_c3_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="794.61,792.34 794.92,782.74" outlineShape="792.62,792.27 792.92,782.68 794.26,782.39 795.74,781.46 796.71,780.53 796.91,782.80 796.61,792.40 795.81,794.72 795.62,794.30 794.79,793.20 793.78,792.53"/>
    </edge>
    <edge id=":1152_w0" function="walkingarea">
        <lane id=":1152_w0_0" index="0" allow="pedestrian" speed="2.78" length="5.53" width="4.00" shape="792.62,792.27 792.55,794.27 795.16,800.35 797.15,800.15 796.81,797.78 796.30,795.83 795.62,794.30 794.79,793.20 793.78,792.53"/>
    </edge>
    <edge id=":1152_w1" function="walkingarea">
        <lane id=":1152_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.38" width="4.00" shape="809.88,798.86 811.87,798.66 813.71,797.08 814.11,795.12 812.68,794.96 811.55,795.12 810.70,795.58 810.14,796.36 809.87,797.46"/>
    </edge>
    <edge id=":1152_w2" function="walkingarea">
        <lane id=":1152_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.35" width="4.00" shape="816.65,782.58 817.05,780.62 816.06,778.48 814.32,777.50 813.74,778.79 813.55,779.91 813.75,780.84 814.33,781.60 815.30,782.18"/>
    </edge>
    <edge id=":1152_w3" function="walkingarea">
        <lane id=":1152_w3_0" index="0" allow="pedestrian" speed="2.78" length="9.59" width="4.00" shape="803.13,771.28 801.38,770.31 792.98,780.68 792.92,782.68 794.26,782.39 795.74,781.46 797.37,779.89 799.15,777.67 801.07,774.80"/>
    </edge>
    <edge id=":1163_0" function="internal">
        <lane id=":1163_0_0" index="0" disallow="pedestrian" speed="13.89" length="16.37" shape="582.04,501.87 579.59,497.87 577.94,495.04 575.90,492.58 572.29,489.70"/>
        <lane id=":1163_0_1" index="1" disallow="pedestrian" speed="13.89" length="16.37" shape="584.70,500.10 582.05,495.80 580.25,492.78 578.02,490.17 574.13,487.08"/>
    </edge>
    <edge id=":1163_2" function="internal">
        <lane id=":1163_2_0" index="0" disallow="pedestrian" speed="9.11" length="6.24" shape="584.70,500.10 582.01,494.46"/>
    </edge>
    <edge id=":1163_8" function="internal">
        <lane id=":1163_8_0" index="0" disallow="pedestrian" speed="9.11" length="16.18" shape="582.01,494.46 581.94,494.33 582.01,489.51 584.89,485.66 590.60,482.77"/>
    </edge>
    <edge id=":1163_3" function="internal">
        <lane id=":1163_3_0" index="0" disallow="pedestrian" speed="6.27" length="5.70" shape="592.65,488.83 590.11,490.12 588.83,491.84 588.82,492.55"/>
    </edge>
    <edge id=":1163_4" function="internal">
        <lane id=":1163_4_0" index="0" disallow="pedestrian" speed="12.27" length="13.72" shape="591.63,485.80 585.65,487.54 580.74,488.33 578.22,488.23"/>
    </edge>
    <edge id=":1163_9" function="internal">
        <lane id=":1163_9_0" index="0" disallow="pedestrian" speed="6.27" length="4.28" shape="588.82,492.55 588.80,493.98 590.03,496.55"/>
    </edge>
    <edge id=":1163_10" function="internal">
        <lane id=":1163_10_0" index="0" disallow="pedestrian" speed="12.27" length="4.29" shape="578.22,488.23 576.90,488.18 574.13,487.08"/>
    </edge>
    <edge id=":1163_5" function="internal">
        <lane id=":1163_5_0" index="0" disallow="pedestrian" speed="11.25" length="11.05" shape="575.98,484.46 578.06,485.18 581.20,485.14 585.38,484.34 586.77,483.92"/>
    </edge>
    <edge id=":1163_6" function="internal">
        <lane id=":1163_6_0" index="0" disallow="pedestrian" speed="13.89" length="18.45" shape="575.98,484.46 580.65,487.52 583.92,489.61 586.73,492.16 590.03,496.55"/>
        <lane id=":1163_6_1" index="1" disallow="pedestrian" speed="13.89" length="18.45" shape="575.98,484.46 580.15,487.76 582.56,490.53 584.52,493.73 587.37,498.32"/>
    </edge>
    <edge id=":1163_11" function="internal">
        <lane id=":1163_11_0" index="0" disallow="pedestrian" speed="11.25" length="4.00" shape="586.77,483.92 590.60,482.77"/>
    </edge>
    <edge id=":1163_c0" function="crossing" crossingEdges="-1164 1164">
        <lane id=":1163_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="590.25,494.00 579.60,501.10" outlineShape="591.36,495.66 580.71,502.76 579.00,500.02 578.62,499.35 578.49,499.43 589.14,492.33 591.07,491.56 590.53,492.42 590.42,493.37 590.70,494.45"/>
    </edge>
    <edge id=":1163_c1" function="crossing" crossingEdges="1496 -1496">
        <lane id=":1163_c1_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="588.19,481.90 591.27,490.99" outlineShape="590.09,481.26 593.17,490.35 593.20,490.44 593.17,490.35 591.90,490.91 591.03,491.60 590.53,492.42 590.42,493.37 589.38,491.63 586.30,482.54 586.27,482.44 586.74,482.32"/>
    </edge>
    <edge id=":1163_c2" function="crossing" crossingEdges="-1334 1334">
        <lane id=":1163_c2_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="573.01,492.16 578.53,484.30" outlineShape="571.37,491.00 576.90,483.15 577.95,483.58 579.46,483.71 581.43,483.55 574.50,493.52 573.91,492.94"/>
    </edge>
    <edge id=":1163_w0" function="walkingarea">
        <lane id=":1163_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.35" width="4.00" shape="571.37,491.00 570.22,492.64 579.05,503.87 580.71,502.76 579.00,500.02 577.80,497.90 576.78,496.16 575.60,494.58 573.91,492.94"/>
    </edge>
    <edge id=":1163_w1" function="walkingarea">
        <lane id=":1163_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.35" width="4.00" shape="591.36,495.66 593.02,494.55 593.81,492.24 593.17,490.35 591.90,490.91 591.03,491.60 590.53,492.42 590.42,493.37 590.70,494.45"/>
    </edge>
    <edge id=":1163_w2" function="walkingarea">
        <lane id=":1163_w2_0" index="0" allow="pedestrian" speed="2.78" length="8.26" width="4.00" shape="590.09,481.26 589.45,479.36 578.05,481.52 576.90,483.15 577.95,483.58 579.46,483.71 581.43,483.55 583.86,483.08 586.74,482.32"/>
    </edge>
    <edge id=":1173_w0" function="walkingarea">
        <lane id=":1173_w0_0" index="0" allow="pedestrian" speed="2.78" length="11.60" width="2.00" shape="749.53,610.25 748.94,612.16 752.91,599.15 752.33,601.07"/>
    </edge>
    <edge id=":12_0" function="internal">
        <lane id=":12_0_0" index="0" disallow="pedestrian" speed="6.46" length="4.27" shape="152.50,303.44 150.53,302.21 148.61,301.88"/>
    </edge>
    <edge id=":12_1" function="internal">
        <lane id=":12_1_0" index="0" disallow="pedestrian" speed="13.89" length="16.43" shape="154.55,300.98 151.01,297.74 149.02,295.04 147.76,291.87 146.38,287.20"/>
    </edge>
    <edge id=":12_7" function="internal">
        <lane id=":12_7_0" index="0" disallow="pedestrian" speed="6.46" length="4.27" shape="148.61,301.88 146.75,302.45 144.94,303.92"/>
    </edge>
    <edge id=":12_2" function="internal">
        <lane id=":12_2_0" index="0" disallow="pedestrian" speed="13.89" length="14.19" shape="149.45,286.29 150.97,289.93 152.84,291.98 155.32,293.63 158.66,296.07"/>
        <lane id=":12_2_1" index="1" disallow="pedestrian" speed="13.89" length="14.19" shape="149.45,286.29 150.66,290.43 151.75,293.25 153.48,295.65 156.61,298.53"/>
    </edge>
    <edge id=":12_4" function="internal">
        <lane id=":12_4_0" index="0" disallow="pedestrian" speed="11.83" length="5.04" shape="149.45,286.29 150.25,291.01 150.22,291.26"/>
    </edge>
    <edge id=":12_8" function="internal">
        <lane id=":12_8_0" index="0" disallow="pedestrian" speed="11.83" length="14.04" shape="150.22,291.26 149.76,295.53 147.99,299.83 144.94,303.92"/>
    </edge>
    <edge id=":12_5" function="internal">
        <lane id=":12_5_0" index="0" disallow="pedestrian" speed="10.29" length="9.83" shape="140.25,299.57 143.42,295.79 145.50,292.47 145.81,291.55"/>
    </edge>
    <edge id=":12_6" function="internal">
        <lane id=":12_6_0" index="0" disallow="pedestrian" speed="8.64" length="11.90" shape="142.59,301.74 146.39,298.39 150.00,296.73 152.86,296.77"/>
    </edge>
    <edge id=":12_9" function="internal">
        <lane id=":12_9_0" index="0" disallow="pedestrian" speed="10.29" length="4.46" shape="145.81,291.55 146.49,289.61 146.38,287.20"/>
    </edge>
    <edge id=":12_10" function="internal">
        <lane id=":12_10_0" index="0" disallow="pedestrian" speed="8.64" length="4.19" shape="152.86,296.77 153.40,296.78 156.61,298.53"/>
    </edge>
    <edge id=":12_c0" function="crossing" crossingEdges="-13 13">
        <lane id=":12_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="158.15,293.56 149.94,303.38" outlineShape="159.69,294.85 151.47,304.66 150.54,304.01 149.62,303.65 148.71,303.56 147.83,303.76 147.34,304.03 148.41,302.10 156.62,292.28 156.42,292.52 157.50,293.20"/>
    </edge>
    <edge id=":12_c1" function="crossing" crossingEdges="1046 -1046">
        <lane id=":12_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="145.42,289.58 151.56,287.75" outlineShape="144.85,287.66 150.99,285.84 151.92,288.31 152.68,289.50 143.92,292.11 144.67,290.40 144.98,288.92"/>
    </edge>
    <edge id=":12_c2" function="crossing" crossingEdges="251 -251">
        <lane id=":12_c2_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="147.47,303.54 140.43,297.01" outlineShape="146.19,305.07 139.07,298.48 141.13,296.14 141.66,295.43 141.79,295.55 148.83,302.07 150.13,303.85 149.62,303.65 148.71,303.56 147.83,303.76 146.96,304.24"/>
    </edge>
    <edge id=":12_w0" function="walkingarea">
        <lane id=":12_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.11" width="4.00" shape="146.12,305.00 147.58,306.36 150.19,306.20 151.47,304.66 150.54,304.01 149.62,303.65 148.71,303.56 147.83,303.76 146.96,304.24"/>
    </edge>
    <edge id=":12_w1" function="walkingarea">
        <lane id=":12_w1_0" index="0" allow="pedestrian" speed="2.78" length="7.70" width="4.00" shape="159.69,294.85 160.97,293.31 152.90,285.26 150.99,285.84 151.92,288.31 152.97,289.95 154.20,291.08 155.69,292.06 157.50,293.20"/>
    </edge>
    <edge id=":12_w2" function="walkingarea">
        <lane id=":12_w2_0" index="0" allow="pedestrian" speed="2.78" length="7.55" width="4.00" shape="144.85,287.66 142.93,288.23 137.61,297.12 139.07,298.48 141.13,296.14 142.74,294.01 143.92,292.10 144.67,290.40 144.98,288.92"/>
    </edge>
    <edge id=":1223_w0" function="walkingarea">
        <lane id=":1223_w0_0" index="0" allow="pedestrian" speed="2.78" length="11.60" width="2.00" shape="544.65,509.14 546.47,508.31 534.10,513.98 535.92,513.14"/>
    </edge>
    <edge id=":1338_w0" function="walkingarea">
        <lane id=":1338_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.40" width="2.00" shape="67.91,79.29 68.45,77.36 65.63,87.38 66.17,85.45"/>
    </edge>
    <edge id=":1344_w0" function="walkingarea">
        <lane id=":1344_w0_0" index="0" allow="pedestrian" speed="2.78" length="11.60" width="2.00" shape="146.34,-1.05 148.32,-1.37 134.90,0.85 136.87,0.52"/>
    </edge>
    <edge id=":1347_w0" function="walkingarea">
        <lane id=":1347_w0_0" index="0" allow="pedestrian" speed="2.78" length="11.60" width="2.00" shape="488.31,231.34 489.19,233.14 483.23,220.91 484.11,222.71"/>
    </edge>
    <edge id=":1361_w0" function="walkingarea">
        <lane id=":1361_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.40" width="2.00" shape="504.11,363.75 502.55,365.00 510.65,358.48 509.09,359.73"/>
    </edge>
    <edge id=":1368_w0" function="walkingarea">
        <lane id=":1368_w0_0" index="0" allow="pedestrian" speed="2.78" length="11.60" width="2.00" shape="53.49,254.16 55.28,253.26 43.14,259.38 44.92,258.48"/>
    </edge>
    <edge id=":1375_w0" function="walkingarea">
        <lane id=":1375_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.80" width="2.00" shape="913.11,815.23 912.71,817.19 916.05,800.73 915.65,802.69"/>
    </edge>
    <edge id=":1377_w0" function="walkingarea">
        <lane id=":1377_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.80" width="2.00" shape="861.15,693.31 862.90,694.28 848.22,686.12 849.97,687.09"/>
    </edge>
    <edge id=":138_0" function="internal">
        <lane id=":138_0_0" index="0" disallow="pedestrian" speed="13.89" length="23.48" shape="306.61,533.43 303.02,527.17 300.60,522.50 297.90,518.50 293.43,514.23"/>
    </edge>
    <edge id=":138_1" function="internal">
        <lane id=":138_1_0" index="0" disallow="pedestrian" speed="8.52" length="4.87" shape="309.32,531.71 307.19,527.33"/>
    </edge>
    <edge id=":138_6" function="internal">
        <lane id=":138_6_0" index="0" disallow="pedestrian" speed="8.52" length="13.86" shape="307.19,527.33 306.77,526.45 306.41,522.13 308.25,518.76 312.28,516.33"/>
    </edge>
    <edge id=":138_2" function="internal">
        <lane id=":138_2_0" index="0" disallow="pedestrian" speed="6.32" length="5.45" shape="314.56,522.30 312.16,523.64 310.94,525.37 310.92,525.95"/>
    </edge>
    <edge id=":138_3" function="internal">
        <lane id=":138_3_0" index="0" disallow="pedestrian" speed="12.50" length="17.59" shape="313.42,519.31 308.69,520.33 303.78,519.82 298.70,517.79 296.76,516.48"/>
    </edge>
    <edge id=":138_7" function="internal">
        <lane id=":138_7_0" index="0" disallow="pedestrian" speed="6.32" length="4.29" shape="310.92,525.95 310.89,527.49 312.02,530.00"/>
    </edge>
    <edge id=":138_8" function="internal">
        <lane id=":138_8_0" index="0" disallow="pedestrian" speed="12.50" length="4.01" shape="296.76,516.48 293.43,514.23"/>
    </edge>
    <edge id=":138_4" function="internal">
        <lane id=":138_4_0" index="0" disallow="pedestrian" speed="10.99" length="12.53" shape="295.44,511.74 298.82,513.77 302.56,514.72 306.67,514.57 307.26,514.41"/>
    </edge>
    <edge id=":138_5" function="internal">
        <lane id=":138_5_0" index="0" disallow="pedestrian" speed="13.89" length="24.80" shape="295.44,511.74 300.56,516.05 304.64,520.06 308.26,524.47 312.02,530.00"/>
    </edge>
    <edge id=":138_9" function="internal">
        <lane id=":138_9_0" index="0" disallow="pedestrian" speed="10.99" length="4.02" shape="307.26,514.41 311.13,513.34"/>
    </edge>
    <edge id=":138_c0" function="crossing" crossingEdges="152 -152">
        <lane id=":138_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="312.29,527.45 304.19,532.60" outlineShape="313.37,529.14 305.26,534.29 303.26,530.82 303.12,530.91 311.22,525.76 313.19,525.02 313.09,525.10 312.62,525.93 312.50,526.88 312.75,527.95"/>
    </edge>
    <edge id=":138_c1" function="crossing" crossingEdges="-139 139">
        <lane id=":138_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="308.70,512.56 313.27,524.51" outlineShape="310.53,511.75 315.17,523.89 313.93,524.39 313.09,525.10 312.62,525.93 312.50,526.88 312.53,527.00 311.40,525.23 306.83,513.27 306.68,512.89 307.83,512.70"/>
    </edge>
    <edge id=":138_c2" function="crossing" crossingEdges="-143 143">
        <lane id=":138_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="293.99,516.73 298.00,511.75" outlineShape="292.43,515.48 296.51,510.42 298.41,511.80 300.00,512.46 295.42,518.14"/>
    </edge>
    <edge id=":138_w0" function="walkingarea">
        <lane id=":138_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.53" width="4.00" shape="292.43,515.48 291.17,517.03 303.58,535.36 305.26,534.29 302.81,530.05 301.19,526.73 299.88,523.96 298.34,521.39 296.03,518.68"/>
    </edge>
    <edge id=":138_w1" function="walkingarea">
        <lane id=":138_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.34" width="4.00" shape="313.37,529.14 315.06,528.07 315.85,525.67 315.14,523.80 313.93,524.39 313.09,525.10 312.62,525.93 312.50,526.88 312.75,527.95"/>
    </edge>
    <edge id=":138_w2" function="walkingarea">
        <lane id=":138_w2_0" index="0" allow="pedestrian" speed="2.78" length="8.76" width="4.00" shape="310.56,511.84 309.85,509.97 297.70,508.94 296.44,510.49 298.41,511.80 300.54,512.68 302.81,513.12 305.24,513.13 307.83,512.70"/>
    </edge>
    <edge id=":1385_w0" function="walkingarea">
        <lane id=":1385_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.80" width="2.00" shape="806.11,888.87 804.12,889.07 820.84,887.39 818.85,887.59"/>
    </edge>
    <edge id=":1495_w0" function="walkingarea">
        <lane id=":1495_w0_0" index="0" allow="pedestrian" speed="2.78" length="11.60" width="2.00" shape="674.00,462.98 674.64,464.88 670.28,451.99 670.92,453.89"/>
    </edge>
    <edge id=":151_0" function="internal">
        <lane id=":151_0_0" index="0" disallow="pedestrian" speed="7.38" length="8.62" shape="359.27,623.34 358.60,620.43 356.85,618.48 354.00,617.51"/>
    </edge>
    <edge id=":151_1" function="internal">
        <lane id=":151_1_0" index="0" disallow="pedestrian" speed="13.89" length="18.71" shape="359.27,623.34 358.86,618.13 357.92,614.62 356.16,611.36 353.29,606.91"/>
        <lane id=":151_1_1" index="1" disallow="pedestrian" speed="13.89" length="18.71" shape="362.47,623.22 362.03,617.51 361.03,613.65 359.12,610.08 356.00,605.20"/>
    </edge>
    <edge id=":151_3" function="internal">
        <lane id=":151_3_0" index="0" disallow="pedestrian" speed="10.55" length="4.63" shape="362.47,623.22 362.75,618.73 362.78,618.61"/>
    </edge>
    <edge id=":151_13" function="internal">
        <lane id=":151_13_0" index="0" disallow="pedestrian" speed="7.38" length="3.93" shape="354.00,617.51 350.07,617.51"/>
    </edge>
    <edge id=":151_14" function="internal">
        <lane id=":151_14_0" index="0" disallow="pedestrian" speed="10.55" length="11.34" shape="362.78,618.61 363.93,614.95 366.01,611.89 369.00,609.54"/>
    </edge>
    <edge id=":151_4" function="internal">
        <lane id=":151_4_0" index="0" disallow="pedestrian" speed="8.76" length="6.37" shape="372.20,615.09 369.28,617.03 367.23,619.02"/>
    </edge>
    <edge id=":151_5" function="internal">
        <lane id=":151_5_0" index="0" disallow="pedestrian" speed="13.89" length="22.69" shape="372.20,615.09 366.07,617.66 361.25,617.98 356.37,617.46 350.07,617.51"/>
    </edge>
    <edge id=":151_6" function="internal">
        <lane id=":151_6_0" index="0" disallow="pedestrian" speed="9.11" length="3.86" shape="370.60,612.31 366.92,613.47"/>
    </edge>
    <edge id=":151_15" function="internal">
        <lane id=":151_15_0" index="0" disallow="pedestrian" speed="8.76" length="4.45" shape="367.23,619.02 366.02,621.04 365.67,623.11"/>
    </edge>
    <edge id=":151_16" function="internal">
        <lane id=":151_16_0" index="0" disallow="pedestrian" speed="9.11" length="14.26" shape="366.92,613.47 363.26,612.66 359.62,609.91 356.00,605.20"/>
    </edge>
    <edge id=":151_7" function="internal">
        <lane id=":151_7_0" index="0" disallow="pedestrian" speed="7.85" length="8.33" shape="358.70,603.48 361.43,607.15 364.06,609.39 364.34,609.48"/>
    </edge>
    <edge id=":151_8" function="internal">
        <lane id=":151_8_0" index="0" disallow="pedestrian" speed="13.89" length="21.24" shape="358.70,603.48 362.00,608.70 364.06,612.71 365.18,617.01 365.67,623.11"/>
    </edge>
    <edge id=":151_9" function="internal">
        <lane id=":151_9_0" index="0" disallow="pedestrian" speed="8.48" length="4.47" shape="358.70,603.48 360.48,607.58"/>
    </edge>
    <edge id=":151_17" function="internal">
        <lane id=":151_17_0" index="0" disallow="pedestrian" speed="7.85" length="4.85" shape="364.34,609.48 366.58,610.19 369.00,609.54"/>
    </edge>
    <edge id=":151_18" function="internal">
        <lane id=":151_18_0" index="0" disallow="pedestrian" speed="8.48" length="17.22" shape="360.48,607.58 361.08,608.95 360.43,613.11 356.76,615.97 350.07,617.51"/>
    </edge>
    <edge id=":151_10" function="internal">
        <lane id=":151_10_0" index="0" disallow="pedestrian" speed="6.19" length="6.66" shape="349.73,614.32 352.85,613.55 354.49,612.05 354.57,610.84"/>
    </edge>
    <edge id=":151_11" function="internal">
        <lane id=":151_11_0" index="0" disallow="pedestrian" speed="13.89" length="20.13" shape="349.73,614.32 355.69,613.83 359.84,613.40 363.75,612.23 369.00,609.54"/>
    </edge>
    <edge id=":151_12" function="internal">
        <lane id=":151_12_0" index="0" disallow="pedestrian" speed="9.35" length="10.72" shape="349.73,614.32 356.56,614.24 360.29,615.33"/>
    </edge>
    <edge id=":151_19" function="internal">
        <lane id=":151_19_0" index="0" disallow="pedestrian" speed="6.19" length="4.22" shape="354.57,610.84 354.64,609.84 353.29,606.91"/>
    </edge>
    <edge id=":151_20" function="internal">
        <lane id=":151_20_0" index="0" disallow="pedestrian" speed="9.35" length="10.11" shape="360.29,615.33 361.49,615.68 364.53,618.63 365.67,623.11"/>
    </edge>
    <edge id=":151_c0" function="crossing" crossingEdges="256 -256">
        <lane id=":151_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="367.19,621.05 357.60,621.40" outlineShape="367.27,623.05 357.67,623.40 357.42,621.87 356.77,620.66 355.72,619.78 354.98,619.50 369.50,618.96 368.64,619.80 367.85,620.89 367.39,621.98"/>
    </edge>
    <edge id=":151_c1" function="crossing" crossingEdges="554 -554">
        <lane id=":151_c1_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="366.47,609.16 371.27,617.47" outlineShape="368.20,608.16 373.00,616.47 371.21,617.59 369.76,618.70 369.53,618.47 364.73,610.16 364.37,607.67 364.46,607.75 365.79,608.41 367.03,608.55"/>
    </edge>
    <edge id=":151_c2" function="crossing" crossingEdges="-152 152">
        <lane id=":151_c2_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="353.02,609.46 361.12,604.31" outlineShape="351.94,607.77 360.05,602.62 360.13,602.57 361.60,604.86 362.44,605.84 362.19,606.00 354.09,611.15 352.12,611.93 352.74,611.21 352.92,610.28 352.65,609.13"/>
    </edge>
    <edge id=":151_c3" function="crossing" crossingEdges="-367 367">
        <lane id=":151_c3_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="352.23,618.88 351.54,612.52" outlineShape="350.24,619.10 349.55,612.73 351.06,612.44 352.12,611.93 352.74,611.21 352.92,610.28 353.53,612.30 354.22,618.67 354.28,619.23 352.46,619.00"/>
    </edge>
    <edge id=":151_w0" function="walkingarea">
        <lane id=":151_w0_0" index="0" allow="pedestrian" speed="2.78" length="5.22" width="4.00" shape="350.24,619.10 350.46,621.09 355.68,623.47 357.67,623.40 357.42,621.87 356.77,620.66 355.72,619.78 354.29,619.23 352.46,619.00"/>
    </edge>
    <edge id=":151_w1" function="walkingarea">
        <lane id=":151_w1_0" index="0" allow="pedestrian" speed="2.78" length="5.20" width="4.00" shape="367.27,623.05 369.27,622.98 374.00,618.20 373.00,616.47 371.21,617.59 369.76,618.70 368.64,619.80 367.85,620.89 367.39,621.98"/>
    </edge>
    <edge id=":151_w2" function="walkingarea">
        <lane id=":151_w2_0" index="0" allow="pedestrian" speed="2.78" length="6.08" width="4.00" shape="368.20,608.16 367.20,606.42 361.73,601.55 360.05,602.62 361.60,604.86 363.07,606.57 364.46,607.75 365.79,608.41 367.03,608.55"/>
    </edge>
    <edge id=":151_w3" function="walkingarea">
        <lane id=":151_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.36" width="4.00" shape="351.94,607.77 350.26,608.84 349.34,610.75 349.55,612.73 351.06,612.44 352.12,611.93 352.74,611.21 352.92,610.28 352.65,609.13"/>
    </edge>
    <edge id=":168_0" function="internal">
        <lane id=":168_0_0" index="0" disallow="pedestrian" speed="13.89" length="12.82" shape="365.46,300.24 362.44,302.55 360.46,304.24 358.58,306.04 355.82,308.67"/>
    </edge>
    <edge id=":168_1" function="internal">
        <lane id=":168_1_0" index="0" disallow="pedestrian" speed="9.42" length="2.50" shape="365.46,300.24 363.16,301.22"/>
    </edge>
    <edge id=":168_6" function="internal">
        <lane id=":168_6_0" index="0" disallow="pedestrian" speed="9.42" length="11.11" shape="363.16,301.22 360.26,301.21 356.76,300.21 352.65,298.23"/>
    </edge>
    <edge id=":168_2" function="internal">
        <lane id=":168_2_0" index="0" disallow="pedestrian" speed="7.31" length="7.91" shape="354.22,295.44 356.17,296.25 358.06,296.47 359.89,296.08 361.66,295.09"/>
    </edge>
    <edge id=":168_3" function="internal">
        <lane id=":168_3_0" index="0" disallow="pedestrian" speed="7.80" length="16.57" shape="354.22,295.44 358.00,298.34 359.53,301.51 358.80,304.95 355.82,308.67"/>
    </edge>
    <edge id=":168_4" function="internal">
        <lane id=":168_4_0" index="0" disallow="pedestrian" speed="6.25" length="5.88" shape="353.63,306.34 355.46,304.06 355.90,301.95 355.56,301.22"/>
    </edge>
    <edge id=":168_5" function="internal">
        <lane id=":168_5_0" index="0" disallow="pedestrian" speed="13.89" length="13.20" shape="353.63,306.34 356.47,303.63 358.41,301.78 360.45,300.04 363.56,297.67"/>
    </edge>
    <edge id=":168_7" function="internal">
        <lane id=":168_7_0" index="0" disallow="pedestrian" speed="6.25" length="4.27" shape="355.56,301.22 354.97,300.00 352.65,298.23"/>
    </edge>
    <edge id=":168_c0" function="crossing" crossingEdges="1036 -1036">
        <lane id=":168_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="359.10,294.99 364.81,302.71" outlineShape="360.71,293.81 366.47,301.61 364.27,303.14 363.24,303.97 356.32,294.60 357.00,294.78 357.96,294.84 358.90,294.70 359.82,294.36"/>
    </edge>
    <edge id=":168_c1" function="crossing" crossingEdges="186 -186">
        <lane id=":168_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="353.61,300.60 356.75,295.03" outlineShape="351.87,299.62 355.01,294.04 356.02,294.51 357.00,294.78 357.96,294.84 358.90,294.70 359.32,294.54 358.49,296.01 355.35,301.58 353.99,303.13 354.09,302.17 353.77,301.27 353.03,300.42"/>
    </edge>
    <edge id=":168_c2" function="crossing" crossingEdges="-169 169">
        <lane id=":168_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="358.38,308.47 354.00,303.80" outlineShape="356.92,309.84 352.54,305.17 353.48,304.12 353.99,303.12 354.09,302.17 353.77,301.27 355.46,302.43 359.84,307.10 358.87,307.98"/>
    </edge>
    <edge id=":168_w0" function="walkingarea">
        <lane id=":168_w0_0" index="0" allow="pedestrian" speed="2.78" length="7.81" width="4.00" shape="356.92,309.84 358.29,311.30 367.60,303.14 366.42,301.53 364.27,303.14 362.72,304.39 361.49,305.47 360.30,306.60 358.87,307.98"/>
    </edge>
    <edge id=":168_w1" function="walkingarea">
        <lane id=":168_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.23" width="4.00" shape="360.71,293.81 359.52,292.20 355.99,292.30 355.01,294.04 356.02,294.51 357.00,294.78 357.96,294.84 358.90,294.70 359.82,294.36"/>
    </edge>
    <edge id=":168_w2" function="walkingarea">
        <lane id=":168_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.35" width="4.00" shape="351.87,299.62 350.89,301.36 351.17,303.71 352.54,305.17 353.48,304.12 353.99,303.12 354.09,302.17 353.77,301.27 353.03,300.42"/>
    </edge>
    <edge id=":175_0" function="internal">
        <lane id=":175_0_0" index="0" disallow="pedestrian" speed="8.49" length="22.24" shape="179.05,263.02 172.42,260.56 169.14,257.20 169.21,252.93 172.63,247.75"/>
        <lane id=":175_0_1" index="1" disallow="pedestrian" speed="7.79" length="18.50" shape="179.05,263.02 173.90,261.02 171.51,258.16 171.88,254.46 175.01,249.90"/>
    </edge>
    <edge id=":175_2" function="internal">
        <lane id=":175_2_0" index="0" disallow="pedestrian" speed="6.18" length="6.89" shape="177.38,252.05 175.50,254.78 175.28,257.00 176.14,258.03"/>
    </edge>
    <edge id=":175_3" function="internal">
        <lane id=":175_3_0" index="0" disallow="pedestrian" speed="6.18" length="4.20" shape="176.14,258.03 176.71,258.71 179.80,259.91"/>
    </edge>
    <edge id=":175_c0" function="crossing" crossingEdges="-176 176">
        <lane id=":175_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="178.23,257.89 176.73,264.11" outlineShape="180.18,258.36 178.67,264.58 174.55,264.59 174.68,264.72 178.20,266.52 178.67,264.58 174.78,263.64 176.29,257.42 177.14,255.47 177.17,256.42 177.68,257.22 178.69,257.86"/>
    </edge>
    <edge id=":175_w0" function="walkingarea">
        <lane id=":175_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.11" width="4.00" shape="171.45,246.68 169.96,245.34 168.30,248.73 168.20,252.93 169.41,257.37 171.66,261.49 174.68,264.72 178.20,266.52 178.67,264.58 175.67,263.06 173.06,260.33 171.09,256.85 170.01,253.10 170.05,249.55"/>
    </edge>
    <edge id=":175_w1" function="walkingarea">
        <lane id=":175_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.41" width="4.00" shape="180.18,258.36 180.65,256.42 180.05,254.46 178.56,253.12 177.61,254.37 177.14,255.47 177.17,256.42 177.68,257.22 178.69,257.86"/>
    </edge>
    <edge id=":185_0" function="internal">
        <lane id=":185_0_0" index="0" disallow="pedestrian" speed="13.64" length="10.19" shape="287.54,261.53 284.24,260.74 281.39,261.21 278.99,261.26 277.02,259.22"/>
        <lane id=":185_0_1" index="1" disallow="pedestrian" speed="12.00" length="10.19" shape="287.54,261.53 285.05,260.62 283.02,260.34 281.35,259.74 279.91,257.84"/>
    </edge>
    <edge id=":185_2" function="internal">
        <lane id=":185_2_0" index="0" disallow="pedestrian" speed="9.26" length="5.17" shape="285.68,255.08 286.36,256.43 286.98,257.30 287.80,257.97 289.11,258.75"/>
    </edge>
    <edge id=":185_c0" function="crossing" crossingEdges="-186 186">
        <lane id=":185_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="288.15,256.37 285.01,261.95" outlineShape="289.90,257.35 286.75,262.93 284.35,262.08 282.66,262.05 283.27,260.96 286.41,255.39 287.63,254.14 287.12,254.38 287.51,255.17 287.84,255.75 288.17,256.18 288.59,256.55 289.14,256.91"/>
    </edge>
    <edge id=":185_w0" function="walkingarea">
        <lane id=":185_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.26" width="4.00" shape="275.58,259.92 273.77,260.78 275.23,262.83 276.87,263.63 278.73,263.70 280.83,263.55 283.17,263.70 285.77,264.67 286.75,262.93 284.35,262.08 282.17,262.04 280.21,262.31 278.47,262.39 276.92,261.75"/>
    </edge>
    <edge id=":185_w1" function="walkingarea">
        <lane id=":185_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.71" width="4.00" shape="289.90,257.35 290.88,255.61 288.92,253.52 287.12,254.38 287.51,255.17 287.84,255.75 288.17,256.18 288.59,256.55 289.14,256.91"/>
    </edge>
    <edge id=":2_0" function="internal">
        <lane id=":2_0_0" index="0" disallow="pedestrian" speed="13.89" length="13.77" shape="312.38,364.07 308.92,362.34 306.50,361.03 303.99,360.31 300.24,360.32"/>
        <lane id=":2_0_1" index="1" disallow="pedestrian" speed="13.89" length="13.77" shape="313.66,361.13 309.76,359.22 307.02,357.83 304.18,357.09 299.96,357.13"/>
    </edge>
    <edge id=":2_2" function="internal">
        <lane id=":2_2_0" index="0" disallow="pedestrian" speed="8.47" length="5.51" shape="313.66,361.13 309.02,358.16"/>
    </edge>
    <edge id=":2_7" function="internal">
        <lane id=":2_7_0" index="0" disallow="pedestrian" speed="8.47" length="15.52" shape="309.02,358.16 308.87,358.07 307.10,354.33 308.35,349.92 312.61,344.84"/>
    </edge>
    <edge id=":2_3" function="internal">
        <lane id=":2_3_0" index="0" disallow="pedestrian" speed="6.20" length="10.62" shape="314.80,347.17 312.84,349.60 312.43,351.75 313.55,353.64 316.21,355.26"/>
    </edge>
    <edge id=":2_4" function="internal">
        <lane id=":2_4_0" index="0" disallow="pedestrian" speed="13.89" length="18.52" shape="314.80,347.17 310.98,351.20 308.28,354.15 305.12,356.10 299.96,357.13"/>
    </edge>
    <edge id=":2_5" function="internal">
        <lane id=":2_5_0" index="0" disallow="pedestrian" speed="13.89" length="12.40" shape="299.68,353.94 304.21,352.99 306.94,351.16 309.27,348.45 309.88,347.78"/>
    </edge>
    <edge id=":2_6" function="internal">
        <lane id=":2_6_0" index="0" disallow="pedestrian" speed="13.89" length="16.16" shape="299.68,353.94 304.37,353.87 307.54,354.63 310.59,356.11 314.93,358.20"/>
    </edge>
    <edge id=":2_8" function="internal">
        <lane id=":2_8_0" index="0" disallow="pedestrian" speed="13.89" length="4.01" shape="309.88,347.78 312.61,344.84"/>
    </edge>
    <edge id=":2_c0" function="crossing" crossingEdges="95 -95">
        <lane id=":2_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="315.01,353.00 309.91,364.74" outlineShape="316.84,353.80 311.74,365.54 311.70,365.63 309.42,364.41 308.18,363.70 308.08,363.94 313.17,352.20 314.37,350.48 314.29,351.43 314.68,352.30 315.53,353.09"/>
    </edge>
    <edge id=":2_c1" function="crossing" crossingEdges="169 -169">
        <lane id=":2_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="310.06,345.04 314.44,349.71" outlineShape="311.52,343.67 315.90,348.34 314.90,349.45 314.37,350.48 314.29,351.43 314.68,352.30 312.98,351.08 308.60,346.41 308.79,346.61 309.27,346.03"/>
    </edge>
    <edge id=":2_c2" function="crossing" crossingEdges="-3 3">
        <lane id=":2_c2_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="302.38,361.73 301.53,352.17" outlineShape="300.38,361.91 299.54,352.35 302.61,351.83 303.48,351.46 304.41,362.04 302.91,361.83"/>
    </edge>
    <edge id=":2_w0" function="walkingarea">
        <lane id=":2_w0_0" index="0" allow="pedestrian" speed="2.78" length="7.30" width="4.00" shape="300.38,361.91 300.56,363.90 310.95,367.37 311.74,365.54 309.42,364.41 307.69,363.42 306.24,362.64 304.75,362.09 302.91,361.83"/>
    </edge>
    <edge id=":2_w1" function="walkingarea">
        <lane id=":2_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.36" width="4.00" shape="316.84,353.80 317.64,351.96 317.26,349.80 315.90,348.34 314.90,349.45 314.37,350.48 314.29,351.43 314.68,352.30 315.53,353.09"/>
    </edge>
    <edge id=":2_w2" function="walkingarea">
        <lane id=":2_w2_0" index="0" allow="pedestrian" speed="2.78" length="9.20" width="4.00" shape="311.52,343.67 310.15,342.21 299.36,350.35 299.54,352.35 302.61,351.83 304.72,350.93 306.27,349.66 307.65,348.03 309.27,346.03"/>
    </edge>
    <edge id=":250_0" function="internal">
        <lane id=":250_0_0" index="0" disallow="pedestrian" speed="13.89" length="23.72" shape="99.71,362.48 94.81,357.45 92.54,352.82 91.12,347.88 88.79,341.93"/>
    </edge>
    <edge id=":250_1" function="internal">
        <lane id=":250_1_0" index="0" disallow="pedestrian" speed="9.25" length="3.83" shape="101.72,359.98 99.37,356.96"/>
    </edge>
    <edge id=":250_6" function="internal">
        <lane id=":250_6_0" index="0" disallow="pedestrian" speed="9.25" length="16.53" shape="99.37,356.96 99.11,356.62 98.78,352.57 100.73,347.81 104.96,342.36"/>
    </edge>
    <edge id=":250_2" function="internal">
        <lane id=":250_2_0" index="0" disallow="pedestrian" speed="8.02" length="10.05" shape="107.31,344.54 103.93,348.75 102.21,352.32 102.19,353.00"/>
    </edge>
    <edge id=":250_3" function="internal">
        <lane id=":250_3_0" index="0" disallow="pedestrian" speed="9.09" length="19.67" shape="107.31,344.54 101.97,348.89 97.11,349.90 92.71,347.58 91.09,345.24"/>
    </edge>
    <edge id=":250_7" function="internal">
        <lane id=":250_7_0" index="0" disallow="pedestrian" speed="8.02" length="4.98" shape="102.19,353.00 102.14,355.23 103.72,357.49"/>
    </edge>
    <edge id=":250_8" function="internal">
        <lane id=":250_8_0" index="0" disallow="pedestrian" speed="9.09" length="4.04" shape="91.09,345.24 88.79,341.93"/>
    </edge>
    <edge id=":250_4" function="internal">
        <lane id=":250_4_0" index="0" disallow="pedestrian" speed="6.22" length="6.13" shape="94.50,339.04 96.22,341.52 98.15,342.54 99.06,342.35"/>
    </edge>
    <edge id=":250_5" function="internal">
        <lane id=":250_5_0" index="0" disallow="pedestrian" speed="13.89" length="21.14" shape="91.64,340.49 94.42,346.19 96.52,350.13 99.21,353.50 103.72,357.49"/>
    </edge>
    <edge id=":250_9" function="internal">
        <lane id=":250_9_0" index="0" disallow="pedestrian" speed="6.22" length="4.26" shape="99.06,342.35 100.28,342.09 102.62,340.19"/>
    </edge>
    <edge id=":250_c0" function="crossing" crossingEdges="-263 263">
        <lane id=":250_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="103.16,354.99 97.15,362.47" outlineShape="104.72,356.24 98.71,363.73 94.57,362.50 97.46,365.29 98.71,363.73 95.59,361.22 101.60,353.74 103.88,352.38 103.59,353.82 103.86,355.17"/>
    </edge>
    <edge id=":250_c1" function="crossing" crossingEdges="-251 251">
        <lane id=":250_c1_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="100.08,340.57 107.13,347.09" outlineShape="101.44,339.10 108.49,345.63 106.37,348.09 105.94,348.72 105.77,348.56 98.72,342.04 97.52,340.35 98.41,340.70 99.36,340.61 100.37,340.07"/>
    </edge>
    <edge id=":250_c2" function="crossing" crossingEdges="1369 -1369">
        <lane id=":250_c2_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="88.26,344.43 96.83,340.11" outlineShape="87.27,342.69 96.02,338.28 96.69,339.56 97.52,340.35 98.41,340.70 99.36,340.61 97.73,341.90 89.16,346.22 88.95,346.32"/>
    </edge>
    <edge id=":250_w0" function="walkingarea">
        <lane id=":250_w0_0" index="0" allow="pedestrian" speed="2.78" length="15.57" width="4.00" shape="87.36,342.65 85.57,343.55 87.47,347.82 88.92,351.76 90.28,355.42 91.91,358.85 94.19,362.12 97.46,365.29 98.71,363.73 95.00,360.30 92.82,357.31 91.56,354.38 90.62,351.20 89.42,347.40"/>
    </edge>
    <edge id=":250_w1" function="walkingarea">
        <lane id=":250_w1_0" index="0" allow="pedestrian" speed="2.78" length="7.06" width="4.00" shape="104.72,356.24 105.98,354.68 109.95,346.98 108.49,345.63 106.37,348.09 104.85,350.28 103.92,352.19 103.59,353.82 103.86,355.17"/>
    </edge>
    <edge id=":250_w2" function="walkingarea">
        <lane id=":250_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.36" width="4.00" shape="101.44,339.10 99.98,337.74 97.72,337.42 95.93,338.32 96.69,339.56 97.52,340.35 98.41,340.70 99.36,340.61 100.37,340.07"/>
    </edge>
    <edge id=":255_0" function="internal">
        <lane id=":255_0_0" index="0" disallow="pedestrian" speed="6.58" length="7.75" shape="375.64,753.46 372.89,752.28 370.63,752.70 369.01,754.56"/>
    </edge>
    <edge id=":255_1" function="internal">
        <lane id=":255_1_0" index="0" disallow="pedestrian" speed="13.89" length="20.15" shape="375.64,753.46 370.54,750.85 366.57,750.28 362.30,750.50 356.33,750.29"/>
        <lane id=":255_1_1" index="1" disallow="pedestrian" speed="13.89" length="20.15" shape="375.64,753.46 370.56,750.31 366.76,748.65 362.67,747.82 356.70,747.11"/>
    </edge>
    <edge id=":255_3" function="internal">
        <lane id=":255_3_0" index="0" disallow="pedestrian" speed="13.19" length="5.78" shape="375.64,753.46 371.84,750.18 371.42,749.55"/>
    </edge>
    <edge id=":255_14" function="internal">
        <lane id=":255_14_0" index="0" disallow="pedestrian" speed="6.58" length="4.05" shape="369.01,754.56 368.87,754.72 367.61,758.34"/>
    </edge>
    <edge id=":255_15" function="internal">
        <lane id=":255_15_0" index="0" disallow="pedestrian" speed="13.19" length="15.45" shape="371.42,749.55 369.07,746.04 367.31,741.03 366.57,735.16"/>
    </edge>
    <edge id=":255_4" function="internal">
        <lane id=":255_4_0" index="0" disallow="pedestrian" speed="12.23" length="14.15" shape="369.77,735.05 370.40,740.14 371.88,744.46 374.21,748.01 374.36,748.14"/>
    </edge>
    <edge id=":255_5" function="internal">
        <lane id=":255_5_0" index="0" disallow="pedestrian" speed="13.89" length="23.49" shape="369.77,735.05 369.90,741.53 369.67,746.78 368.94,751.99 367.61,758.34"/>
    </edge>
    <edge id=":255_6" function="internal">
        <lane id=":255_6_0" index="0" disallow="pedestrian" speed="9.15" length="5.18" shape="369.77,735.05 369.22,740.20"/>
    </edge>
    <edge id=":255_16" function="internal">
        <lane id=":255_16_0" index="0" disallow="pedestrian" speed="12.23" length="4.04" shape="374.36,748.14 377.40,750.79"/>
    </edge>
    <edge id=":255_17" function="internal">
        <lane id=":255_17_0" index="0" disallow="pedestrian" speed="9.15" length="15.90" shape="369.22,740.20 369.14,740.92 366.75,744.89 362.60,746.95 356.70,747.11"/>
    </edge>
    <edge id=":255_7" function="internal">
        <lane id=":255_7_0" index="0" disallow="pedestrian" speed="6.35" length="5.27" shape="357.44,740.75 360.12,740.68 362.00,739.74 362.26,739.32"/>
    </edge>
    <edge id=":255_8" function="internal">
        <lane id=":255_8_0" index="0" disallow="pedestrian" speed="13.89" length="22.74" shape="357.44,740.75 364.07,742.09 368.45,744.19 372.32,747.08 377.40,750.79"/>
    </edge>
    <edge id=":255_9" function="internal">
        <lane id=":255_9_0" index="0" disallow="pedestrian" speed="9.24" length="5.17" shape="357.07,743.93 362.08,745.24"/>
    </edge>
    <edge id=":255_18" function="internal">
        <lane id=":255_18_0" index="0" disallow="pedestrian" speed="6.35" length="4.29" shape="362.26,739.32 363.09,737.94 363.37,735.28"/>
    </edge>
    <edge id=":255_19" function="internal">
        <lane id=":255_19_0" index="0" disallow="pedestrian" speed="9.24" length="15.73" shape="362.08,745.24 362.79,745.42 366.45,748.32 368.06,752.63 367.61,758.34"/>
    </edge>
    <edge id=":255_10" function="internal">
        <lane id=":255_10_0" index="0" disallow="pedestrian" speed="6.49" length="5.51" shape="361.37,756.90 361.56,754.29 360.78,752.31 360.17,751.85"/>
    </edge>
    <edge id=":255_11" function="internal">
        <lane id=":255_11_0" index="0" disallow="pedestrian" speed="13.89" length="22.25" shape="361.37,756.90 362.77,750.58 363.43,746.19 363.57,741.75 363.37,735.28"/>
        <lane id=":255_11_1" index="1" disallow="pedestrian" speed="13.89" length="22.25" shape="364.49,757.62 365.94,751.06 366.63,746.50 366.77,741.88 366.57,735.16"/>
    </edge>
    <edge id=":255_13" function="internal">
        <lane id=":255_13_0" index="0" disallow="pedestrian" speed="8.08" length="5.12" shape="364.49,757.62 366.22,752.81"/>
    </edge>
    <edge id=":255_20" function="internal">
        <lane id=":255_20_0" index="0" disallow="pedestrian" speed="6.49" length="4.23" shape="360.17,751.85 359.04,750.98 356.33,750.29"/>
    </edge>
    <edge id=":255_21" function="internal">
        <lane id=":255_21_0" index="0" disallow="pedestrian" speed="8.08" length="13.33" shape="366.22,752.81 366.45,752.19 369.25,749.24 372.90,748.78 377.40,750.79"/>
    </edge>
    <edge id=":255_c0" function="crossing" crossingEdges="273 -273">
        <lane id=":255_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="376.62,748.35 373.09,753.69" outlineShape="378.28,749.45 374.76,754.79 373.47,754.15 372.33,754.03 371.32,754.42 370.93,754.84 371.42,752.59 374.95,747.25 375.30,746.72 376.27,747.85"/>
    </edge>
    <edge id=":255_c1" function="crossing" crossingEdges="-256 256">
        <lane id=":255_c1_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="361.85,737.34 371.44,736.99" outlineShape="361.77,735.34 371.37,734.99 371.66,738.21 371.83,738.97 371.51,738.98 361.92,739.34 359.83,739.00 360.00,738.96 360.82,738.46 361.38,737.69 361.70,736.65"/>
    </edge>
    <edge id=":255_c2" function="crossing" crossingEdges="269 -269">
        <lane id=":255_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="358.13,752.11 359.62,739.40" outlineShape="356.14,751.88 357.63,739.16 358.94,739.20 360.00,738.96 360.82,738.46 361.38,737.69 361.43,737.52 361.60,739.63 360.12,752.34 359.84,754.33 359.82,754.19 359.37,753.31 358.60,752.64 357.53,752.16"/>
    </edge>
    <edge id=":255_c3" function="crossing" crossingEdges="281 -281">
        <lane id=":255_c3_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="369.61,756.75 360.26,754.59" outlineShape="369.17,758.70 359.81,756.54 359.97,755.27 359.82,754.19 359.37,753.31 358.60,752.64 360.71,752.64 370.06,754.80 370.80,754.97 370.46,755.33 369.74,756.76"/>
    </edge>
    <edge id=":255_w0" function="walkingarea">
        <lane id=":255_w0_0" index="0" allow="pedestrian" speed="2.78" length="4.18" width="4.00" shape="369.17,758.70 371.11,759.15 373.65,756.46 374.76,754.79 373.47,754.15 372.33,754.03 371.32,754.42 370.46,755.33 369.74,756.76"/>
    </edge>
    <edge id=":255_w1" function="walkingarea">
        <lane id=":255_w1_0" index="0" allow="pedestrian" speed="2.78" length="9.99" width="4.00" shape="378.28,749.45 379.39,747.78 373.36,734.91 371.37,734.99 371.66,738.21 372.30,741.10 373.28,743.67 374.61,745.92 376.27,747.85"/>
    </edge>
    <edge id=":255_w2" function="walkingarea">
        <lane id=":255_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.33" width="4.00" shape="361.77,735.34 359.77,735.41 357.86,737.18 357.63,739.16 358.94,739.20 360.00,738.96 360.82,738.46 361.38,737.69 361.70,736.65"/>
    </edge>
    <edge id=":255_w3" function="walkingarea">
        <lane id=":255_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.50" width="4.00" shape="356.14,751.88 355.91,753.86 357.86,756.09 359.81,756.54 359.97,755.27 359.82,754.19 359.37,753.31 358.60,752.64 357.53,752.16"/>
    </edge>
    <edge id=":268_0" function="internal">
        <lane id=":268_0_0" index="0" disallow="pedestrian" speed="13.89" length="18.05" shape="245.28,737.31 240.10,736.19 236.73,734.65 233.38,733.03 228.23,731.69"/>
    </edge>
    <edge id=":268_1" function="internal">
        <lane id=":268_1_0" index="0" disallow="pedestrian" speed="9.56" length="4.86" shape="245.65,734.13 241.25,732.99 240.99,732.82"/>
    </edge>
    <edge id=":268_8" function="internal">
        <lane id=":268_8_0" index="0" disallow="pedestrian" speed="9.56" length="12.29" shape="240.99,732.82 237.95,730.75 235.75,727.39 234.65,722.92"/>
    </edge>
    <edge id=":268_2" function="internal">
        <lane id=":268_2_0" index="0" disallow="pedestrian" speed="6.87" length="4.15" shape="241.02,722.23 241.56,724.44 242.57,726.01"/>
        <lane id=":268_2_1" index="1" disallow="pedestrian" speed="8.32" length="8.68" shape="237.84,722.58 238.65,725.92 240.29,728.43 242.14,729.69"/>
    </edge>
    <edge id=":268_4" function="internal">
        <lane id=":268_4_0" index="0" disallow="pedestrian" speed="7.82" length="12.22" shape="237.84,722.58 237.68,727.22 236.02,730.29 232.87,731.78 232.27,731.77"/>
    </edge>
    <edge id=":268_9" function="internal">
        <lane id=":268_9_0" index="0" disallow="pedestrian" speed="6.87" length="4.29" shape="242.57,726.01 242.63,726.10 244.25,727.21 246.40,727.77"/>
        <lane id=":268_9_1" index="1" disallow="pedestrian" speed="8.32" length="4.12" shape="242.14,729.69 242.75,730.10 246.02,730.95"/>
    </edge>
    <edge id=":268_10" function="internal">
        <lane id=":268_10_0" index="0" disallow="pedestrian" speed="7.82" length="4.04" shape="232.27,731.77 228.23,731.69"/>
    </edge>
    <edge id=":268_5" function="internal">
        <lane id=":268_5_0" index="0" disallow="pedestrian" speed="6.27" length="5.73" shape="228.74,728.54 231.60,728.59 233.54,727.67 233.88,727.03"/>
    </edge>
    <edge id=":268_6" function="internal">
        <lane id=":268_6_0" index="0" disallow="pedestrian" speed="13.89" length="17.61" shape="228.74,728.54 233.94,728.87 237.55,728.30 241.16,727.66 246.40,727.77"/>
        <lane id=":268_6_1" index="1" disallow="pedestrian" speed="13.89" length="17.61" shape="228.74,728.54 246.02,730.95"/>
    </edge>
    <edge id=":268_11" function="internal">
        <lane id=":268_11_0" index="0" disallow="pedestrian" speed="6.27" length="4.28" shape="233.88,727.03 234.56,725.78 234.65,722.92"/>
    </edge>
    <edge id=":268_c0" function="crossing" crossingEdges="-269 269">
        <lane id=":268_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="244.59,725.95 243.11,738.66" outlineShape="246.58,726.18 245.09,738.90 245.08,739.00 245.09,738.90 241.34,738.22 241.15,738.15 242.89,723.34 243.23,724.17 243.80,724.94 244.55,725.54 245.48,725.95"/>
    </edge>
    <edge id=":268_c1" function="crossing" crossingEdges="299 -299">
        <lane id=":268_c1_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="233.28,725.09 242.82,724.05" outlineShape="233.06,723.10 242.61,722.06 242.83,723.20 243.23,724.17 243.80,724.94 244.55,725.54 245.05,725.76 243.04,726.04 233.50,727.07 231.43,726.87 232.30,726.36 232.83,725.57 233.09,724.48"/>
    </edge>
    <edge id=":268_c2" function="crossing" crossingEdges="293 -293">
        <lane id=":268_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="229.95,733.59 230.97,727.28" outlineShape="227.97,733.27 229.00,726.96 229.01,726.86 229.00,726.96 230.38,727.05 231.48,726.86 232.30,726.36 232.83,725.57 232.95,727.60 231.92,733.91 231.88,734.18 231.71,734.12"/>
    </edge>
    <edge id=":268_w0" function="walkingarea">
        <lane id=":268_w0_0" index="0" allow="pedestrian" speed="2.78" length="11.48" width="4.00" shape="227.97,733.27 227.65,735.25 231.40,736.10 234.09,737.12 236.24,738.22 238.39,739.28 241.09,740.20 244.86,740.88 245.09,738.90 241.34,738.22 238.65,737.29 236.51,736.23 234.38,735.14 231.71,734.12"/>
    </edge>
    <edge id=":268_w1" function="walkingarea">
        <lane id=":268_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.28" width="4.00" shape="246.58,726.18 246.81,724.20 244.60,721.84 242.61,722.06 242.83,723.20 243.23,724.17 243.80,724.94 244.55,725.54 245.48,725.95"/>
    </edge>
    <edge id=":268_w2" function="walkingarea">
        <lane id=":268_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.35" width="4.00" shape="233.06,723.10 231.08,723.31 229.32,724.98 229.00,726.96 230.38,727.05 231.48,726.86 232.30,726.36 232.83,725.57 233.09,724.48"/>
    </edge>
    <edge id=":272_0" function="internal">
        <lane id=":272_0_0" index="0" disallow="pedestrian" speed="13.89" length="27.22" shape="483.64,824.35 475.87,820.96 470.60,817.45 466.15,813.74 460.87,809.76"/>
    </edge>
    <edge id=":272_1" function="internal">
        <lane id=":272_1_0" index="0" disallow="pedestrian" speed="10.05" length="6.89" shape="484.70,821.33 478.48,818.38"/>
    </edge>
    <edge id=":272_6" function="internal">
        <lane id=":272_6_0" index="0" disallow="pedestrian" speed="10.05" length="15.47" shape="478.48,818.38 474.54,814.66 472.87,810.18 473.48,804.94"/>
    </edge>
    <edge id=":272_2" function="internal">
        <lane id=":272_2_0" index="0" disallow="pedestrian" speed="8.36" length="15.17" shape="476.54,805.89 476.57,808.44 478.29,810.86 481.71,813.14 486.82,815.29"/>
    </edge>
    <edge id=":272_3" function="internal">
        <lane id=":272_3_0" index="0" disallow="pedestrian" speed="8.54" length="19.84" shape="476.54,805.89 474.18,810.56 470.78,812.76 466.35,812.49 460.87,809.76"/>
    </edge>
    <edge id=":272_4" function="internal">
        <lane id=":272_4_0" index="0" disallow="pedestrian" speed="6.34" length="6.13" shape="462.63,807.09 465.24,808.30 467.41,808.19 468.24,807.50"/>
    </edge>
    <edge id=":272_5" function="internal">
        <lane id=":272_5_0" index="0" disallow="pedestrian" speed="13.89" length="25.80" shape="462.63,807.09 468.06,810.57 472.77,813.18 478.20,815.54 485.76,818.31"/>
    </edge>
    <edge id=":272_7" function="internal">
        <lane id=":272_7_0" index="0" disallow="pedestrian" speed="6.34" length="4.22" shape="468.24,807.50 469.14,806.75 470.43,803.99"/>
    </edge>
    <edge id=":272_c0" function="crossing" crossingEdges="305 -305">
        <lane id=":272_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="485.46,813.12 481.23,825.20" outlineShape="487.35,813.78 483.11,825.86 479.39,824.39 483.63,812.29 484.19,812.56"/>
    </edge>
    <edge id=":272_c1" function="crossing" crossingEdges="307 -307">
        <lane id=":272_c1_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="468.31,805.42 477.47,808.28" outlineShape="468.90,803.51 478.16,806.40 478.00,807.62 478.58,808.86 479.64,809.94 476.88,810.19 467.71,807.33 465.82,806.65 466.80,806.48 467.64,805.90 468.34,804.91"/>
    </edge>
    <edge id=":272_c2" function="crossing" crossingEdges="-273 273">
        <lane id=":272_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="461.65,812.20 465.18,806.86" outlineShape="459.99,811.10 463.51,805.76 464.74,806.41 465.84,806.65 466.80,806.48 467.64,805.90 466.85,807.96 463.32,813.30 463.25,813.42"/>
    </edge>
    <edge id=":272_w0" function="walkingarea">
        <lane id=":272_w0_0" index="0" allow="pedestrian" speed="2.78" length="17.81" width="4.00" shape="459.99,811.10 458.88,812.77 462.87,815.56 466.60,818.37 470.26,821.09 474.00,823.62 478.01,825.88 482.45,827.75 483.11,825.86 477.70,823.72 473.91,821.70 470.99,819.62 468.19,817.28 464.77,814.50"/>
    </edge>
    <edge id=":272_w1" function="walkingarea">
        <lane id=":272_w1_0" index="0" allow="pedestrian" speed="2.78" length="7.46" width="4.00" shape="487.35,813.78 488.01,811.90 479.98,806.97 478.07,806.37 478.00,807.62 478.58,808.86 479.80,810.10 481.67,811.33 484.19,812.56"/>
    </edge>
    <edge id=":272_w2" function="walkingarea">
        <lane id=":272_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.50" width="4.00" shape="468.90,803.51 466.99,802.92 464.62,804.09 463.51,805.76 464.74,806.41 465.84,806.65 466.80,806.48 467.64,805.90 468.34,804.91"/>
    </edge>
    <edge id=":280_0" function="internal">
        <lane id=":280_0_0" index="0" disallow="pedestrian" speed="12.64" length="17.97" shape="343.71,888.66 340.42,884.97 336.81,882.30 332.90,880.64 328.67,879.99"/>
    </edge>
    <edge id=":280_1" function="internal">
        <lane id=":280_1_0" index="0" disallow="pedestrian" speed="13.89" length="21.69" shape="343.71,888.66 340.72,883.78 338.95,878.74 338.38,873.54 339.03,868.18"/>
    </edge>
    <edge id=":280_2" function="internal">
        <lane id=":280_2_0" index="0" disallow="pedestrian" speed="8.47" length="21.00" shape="343.71,888.66 341.09,883.64 341.40,879.52 344.66,876.30 350.87,873.99"/>
    </edge>
    <edge id=":280_3" function="internal">
        <lane id=":280_3_0" index="0" disallow="pedestrian" speed="6.20" length="6.37" shape="351.62,877.10 348.73,878.24 347.30,879.91 347.32,880.97"/>
    </edge>
    <edge id=":280_4" function="internal">
        <lane id=":280_4_0" index="0" disallow="pedestrian" speed="13.89" length="23.23" shape="351.62,877.10 345.34,878.59 340.25,879.55 335.11,880.00 328.67,879.99"/>
    </edge>
    <edge id=":280_5" function="internal">
        <lane id=":280_5_0" index="0" disallow="pedestrian" speed="8.20" length="6.50" shape="351.62,877.10 345.17,877.93"/>
    </edge>
    <edge id=":280_12" function="internal">
        <lane id=":280_12_0" index="0" disallow="pedestrian" speed="6.20" length="4.24" shape="347.32,880.97 347.34,882.11 348.84,884.83"/>
    </edge>
    <edge id=":280_13" function="internal">
        <lane id=":280_13_0" index="0" disallow="pedestrian" speed="8.20" length="13.76" shape="345.17,877.93 345.02,877.95 340.72,876.75 338.72,873.49 339.03,868.18"/>
    </edge>
    <edge id=":280_6" function="internal">
        <lane id=":280_6_0" index="0" disallow="pedestrian" speed="6.71" length="13.09" shape="342.15,868.90 342.03,872.08 343.45,873.99 346.39,874.63 350.87,873.99"/>
    </edge>
    <edge id=":280_7" function="internal">
        <lane id=":280_7_0" index="0" disallow="pedestrian" speed="13.26" length="18.91" shape="342.15,868.90 341.59,873.55 342.09,878.08 343.65,882.47 346.27,886.75"/>
    </edge>
    <edge id=":280_8" function="internal">
        <lane id=":280_8_0" index="0" disallow="pedestrian" speed="9.95" length="19.15" shape="342.15,868.90 340.32,873.88 337.46,877.39 333.58,879.43 328.67,879.99"/>
    </edge>
    <edge id=":280_9" function="internal">
        <lane id=":280_9_0" index="0" disallow="pedestrian" speed="8.18" length="8.64" shape="328.77,876.79 331.07,876.27 333.03,874.54 334.64,871.60 334.74,871.30"/>
    </edge>
    <edge id=":280_10" function="internal">
        <lane id=":280_10_0" index="0" disallow="pedestrian" speed="13.89" length="22.38" shape="328.77,876.79 335.07,876.82 339.92,876.39 344.72,875.47 350.87,873.99"/>
    </edge>
    <edge id=":280_11" function="internal">
        <lane id=":280_11_0" index="0" disallow="pedestrian" speed="13.59" length="4.83" shape="328.77,876.79 333.55,877.51"/>
    </edge>
    <edge id=":280_14" function="internal">
        <lane id=":280_14_0" index="0" disallow="pedestrian" speed="8.18" length="4.01" shape="334.74,871.30 335.91,867.47"/>
    </edge>
    <edge id=":280_15" function="internal">
        <lane id=":280_15_0" index="0" disallow="pedestrian" speed="13.59" length="16.00" shape="333.55,877.51 333.73,877.54 338.30,879.44 342.48,882.51 346.27,886.75"/>
    </edge>
    <edge id=":280_c0" function="crossing" crossingEdges="311 -311">
        <lane id=":280_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="348.92,882.27 341.23,888.02" outlineShape="350.12,883.87 342.43,889.62 340.43,887.24 339.76,886.62 340.03,886.42 347.72,880.67 349.61,879.76 349.08,880.55 348.99,881.50 349.33,882.61"/>
    </edge>
    <edge id=":280_c1" function="crossing" crossingEdges="355 -355">
        <lane id=":280_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="348.55,872.91 350.05,879.13" outlineShape="350.49,872.44 352.00,878.66 350.58,879.13 349.61,879.76 349.08,880.55 348.99,881.50 348.11,879.60 346.60,873.38 346.50,872.93 348.09,872.89"/>
    </edge>
    <edge id=":280_c2" function="crossing" crossingEdges="-281 281">
        <lane id=":280_c2_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="333.90,869.06 343.26,871.21" outlineShape="334.35,867.11 343.70,869.26 343.80,869.28 343.70,869.26 343.57,870.77 343.94,871.88 344.81,872.61 344.99,872.65 342.81,873.16 333.45,871.01 333.17,870.94 333.67,869.61"/>
    </edge>
    <edge id=":280_c3" function="crossing" crossingEdges="313 -313">
        <lane id=":280_c3_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="330.62,881.65 330.82,875.26" outlineShape="328.62,881.59 328.82,875.19 329.98,875.00 331.05,874.35 332.02,873.23 332.90,871.65 332.94,871.55 332.60,882.28 331.22,881.88"/>
    </edge>
    <edge id=":280_w0" function="walkingarea">
        <lane id=":280_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.94" width="4.00" shape="328.62,881.59 328.56,883.59 340.83,890.82 342.43,889.62 340.43,887.24 338.31,885.27 336.07,883.72 333.71,882.59 331.22,881.88"/>
    </edge>
    <edge id=":280_w1" function="walkingarea">
        <lane id=":280_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.36" width="4.00" shape="350.12,883.87 351.72,882.68 352.47,880.60 352.00,878.66 350.58,879.13 349.61,879.76 349.08,880.55 348.99,881.50 349.33,882.61"/>
    </edge>
    <edge id=":280_w2" function="walkingarea">
        <lane id=":280_w2_0" index="0" allow="pedestrian" speed="2.78" length="4.69" width="4.00" shape="350.49,872.44 350.02,870.49 345.65,869.71 343.70,869.26 343.57,870.77 343.94,871.88 344.81,872.61 346.20,872.94 348.09,872.89"/>
    </edge>
    <edge id=":280_w3" function="walkingarea">
        <lane id=":280_w3_0" index="0" allow="pedestrian" speed="2.78" length="5.99" width="4.00" shape="334.35,867.11 332.40,866.66 328.88,873.20 328.82,875.19 329.98,875.00 331.05,874.35 332.02,873.23 332.90,871.65 333.67,869.61"/>
    </edge>
    <edge id=":292_0" function="internal">
        <lane id=":292_0_0" index="0" disallow="pedestrian" speed="10.29" length="12.18" shape="153.87,727.90 152.64,723.92 151.26,720.87 149.73,718.75 148.05,717.56"/>
    </edge>
    <edge id=":292_1" function="internal">
        <lane id=":292_1_0" index="0" disallow="pedestrian" speed="7.78" length="17.62" shape="153.87,727.90 153.26,722.76 154.59,719.37 157.83,717.74 163.01,717.86"/>
    </edge>
    <edge id=":292_2" function="internal">
        <lane id=":292_2_0" index="0" disallow="pedestrian" speed="6.20" length="6.42" shape="162.50,721.02 159.36,720.95 157.40,721.94 157.00,722.95"/>
    </edge>
    <edge id=":292_3" function="internal">
        <lane id=":292_3_0" index="0" disallow="pedestrian" speed="13.89" length="14.92" shape="162.50,721.02 158.11,720.38 155.10,719.91 152.17,719.13 148.05,717.56"/>
    </edge>
    <edge id=":292_6" function="internal">
        <lane id=":292_6_0" index="0" disallow="pedestrian" speed="6.20" length="4.24" shape="157.00,722.95 156.60,723.98 156.96,727.09"/>
    </edge>
    <edge id=":292_4" function="internal">
        <lane id=":292_4_0" index="0" disallow="pedestrian" speed="13.89" length="14.17" shape="149.28,714.60 153.20,716.10 155.98,716.82 158.84,717.26 163.01,717.86"/>
    </edge>
    <edge id=":292_5" function="internal">
        <lane id=":292_5_0" index="0" disallow="pedestrian" speed="11.42" length="2.94" shape="149.28,714.60 151.63,716.16 151.70,716.26"/>
    </edge>
    <edge id=":292_7" function="internal">
        <lane id=":292_7_0" index="0" disallow="pedestrian" speed="11.42" length="12.17" shape="151.70,716.26 153.69,718.76 155.47,722.40 156.96,727.09"/>
    </edge>
    <edge id=":292_c0" function="crossing" crossingEdges="-600 600">
        <lane id=":292_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="158.01,724.76 151.82,726.37" outlineShape="158.51,726.69 152.32,728.31 151.60,725.79 151.13,724.48 151.31,724.43 157.50,722.82 159.60,722.69 158.81,723.22 158.36,724.06 158.26,725.22"/>
    </edge>
    <edge id=":292_c1" function="crossing" crossingEdges="-293 293">
        <lane id=":292_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="161.29,715.96 160.26,722.28" outlineShape="163.26,716.28 162.24,722.60 162.22,722.70 162.24,722.60 160.75,722.49 159.60,722.69 158.81,723.22 158.36,724.06 158.29,721.96 159.32,715.64 160.36,715.85"/>
    </edge>
    <edge id=":292_c2" function="crossing" crossingEdges="567 -567">
        <lane id=":292_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="149.29,719.80 151.74,713.89" outlineShape="147.44,719.04 149.90,713.13 152.62,714.20 153.64,714.53 150.32,722.53 150.04,721.93 149.21,720.58 148.34,719.61"/>
    </edge>
    <edge id=":292_w0" function="walkingarea">
        <lane id=":292_w0_0" index="0" allow="pedestrian" speed="2.78" length="6.35" width="4.00" shape="147.44,719.04 146.67,720.88 150.38,728.81 152.32,728.31 151.60,725.79 150.84,723.67 150.04,721.93 149.21,720.58 148.34,719.61"/>
    </edge>
    <edge id=":292_w1" function="walkingarea">
        <lane id=":292_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.36" width="4.00" shape="158.51,726.69 160.45,726.19 161.92,724.57 162.24,722.60 160.75,722.49 159.60,722.69 158.81,723.22 158.36,724.06 158.26,725.22"/>
    </edge>
    <edge id=":292_w2" function="walkingarea">
        <lane id=":292_w2_0" index="0" allow="pedestrian" speed="2.78" length="8.52" width="4.00" shape="163.26,716.28 163.59,714.31 150.67,711.28 149.90,713.13 152.62,714.20 154.67,714.87 156.42,715.28 158.20,715.56 160.36,715.85"/>
    </edge>
    <edge id=":298_0" function="internal">
        <lane id=":298_0_0" index="0" disallow="pedestrian" speed="8.64" length="12.04" shape="225.59,639.53 224.48,637.22 221.76,635.68 217.43,634.91 215.48,634.91"/>
    </edge>
    <edge id=":298_1" function="internal">
        <lane id=":298_1_0" index="0" disallow="pedestrian" speed="13.89" length="24.17" shape="225.59,639.53 224.24,633.50 221.93,629.11 218.81,624.60 215.02,618.20"/>
        <lane id=":298_1_1" index="1" disallow="pedestrian" speed="13.89" length="24.17" shape="225.59,639.53 224.69,633.28 223.38,628.43 221.24,623.42 217.87,616.74"/>
    </edge>
    <edge id=":298_3" function="internal">
        <lane id=":298_3_0" index="0" disallow="pedestrian" speed="9.21" length="4.12" shape="225.59,639.53 225.74,635.41"/>
    </edge>
    <edge id=":298_15" function="internal">
        <lane id=":298_15_0" index="0" disallow="pedestrian" speed="8.64" length="4.01" shape="215.48,634.91 211.47,634.91"/>
    </edge>
    <edge id=":298_16" function="internal">
        <lane id=":298_16_0" index="0" disallow="pedestrian" speed="9.21" length="15.02" shape="225.74,635.41 225.78,634.35 227.62,630.46 231.11,627.87 236.25,626.57"/>
    </edge>
    <edge id=":298_4" function="internal">
        <lane id=":298_4_0" index="0" disallow="pedestrian" speed="7.26" length="7.46" shape="236.60,629.75 234.22,630.55 232.65,632.33 231.97,634.82"/>
    </edge>
    <edge id=":298_5" function="internal">
        <lane id=":298_5_0" index="0" disallow="pedestrian" speed="13.89" length="25.54" shape="236.60,629.75 230.28,630.91 225.11,632.46 219.40,633.95 211.47,634.91"/>
        <lane id=":298_5_1" index="1" disallow="pedestrian" speed="13.89" length="25.54" shape="236.60,629.75 211.29,631.71"/>
    </edge>
    <edge id=":298_7" function="internal">
        <lane id=":298_7_0" index="0" disallow="pedestrian" speed="12.09" length="5.81" shape="236.60,629.75 231.14,629.40 230.83,629.26"/>
    </edge>
    <edge id=":298_17" function="internal">
        <lane id=":298_17_0" index="0" disallow="pedestrian" speed="7.26" length="4.04" shape="231.97,634.82 231.89,635.09 231.95,638.84"/>
    </edge>
    <edge id=":298_18" function="internal">
        <lane id=":298_18_0" index="0" disallow="pedestrian" speed="12.09" length="18.51" shape="230.83,629.26 226.20,627.12 221.77,622.90 217.87,616.74"/>
    </edge>
    <edge id=":298_8" function="internal">
        <lane id=":298_8_0" index="0" disallow="pedestrian" speed="10.68" length="14.29" shape="223.57,613.83 226.93,619.64 230.16,623.70 232.07,625.12"/>
    </edge>
    <edge id=":298_9" function="internal">
        <lane id=":298_9_0" index="0" disallow="pedestrian" speed="13.89" length="26.07" shape="223.57,613.83 227.21,620.85 229.48,625.82 230.88,631.05 231.95,638.84"/>
        <lane id=":298_9_1" index="1" disallow="pedestrian" speed="13.89" length="26.07" shape="220.72,615.28 224.21,621.99 226.39,626.74 227.74,631.74 228.77,639.19"/>
    </edge>
    <edge id=":298_11" function="internal">
        <lane id=":298_11_0" index="0" disallow="pedestrian" speed="9.10" length="5.40" shape="220.72,615.28 222.50,620.38"/>
    </edge>
    <edge id=":298_19" function="internal">
        <lane id=":298_19_0" index="0" disallow="pedestrian" speed="10.68" length="4.53" shape="232.07,625.12 233.27,626.01 236.25,626.57"/>
    </edge>
    <edge id=":298_20" function="internal">
        <lane id=":298_20_0" index="0" disallow="pedestrian" speed="9.10" length="19.20" shape="222.50,620.38 223.10,622.11 222.31,627.12 218.38,630.32 211.29,631.71"/>
    </edge>
    <edge id=":298_12" function="internal">
        <lane id=":298_12_0" index="0" disallow="pedestrian" speed="6.20" length="6.43" shape="210.93,625.32 214.01,624.72 215.71,623.33 215.88,622.25"/>
    </edge>
    <edge id=":298_13" function="internal">
        <lane id=":298_13_0" index="0" disallow="pedestrian" speed="13.89" length="25.41" shape="210.93,625.32 218.83,625.37 224.61,626.08 229.88,626.73 236.25,626.57"/>
    </edge>
    <edge id=":298_14" function="internal">
        <lane id=":298_14_0" index="0" disallow="pedestrian" speed="10.27" length="5.82" shape="211.11,628.52 216.93,628.78"/>
    </edge>
    <edge id=":298_21" function="internal">
        <lane id=":298_21_0" index="0" disallow="pedestrian" speed="6.20" length="4.24" shape="215.88,622.25 216.05,621.16 215.02,618.20"/>
    </edge>
    <edge id=":298_22" function="internal">
        <lane id=":298_22_0" index="0" disallow="pedestrian" speed="10.27" length="17.27" shape="216.93,628.78 218.36,628.84 223.72,630.72 227.19,634.17 228.77,639.19"/>
    </edge>
    <edge id=":298_c0" function="crossing" crossingEdges="-299 299">
        <lane id=":298_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="233.32,636.68 223.78,637.72" outlineShape="233.54,638.67 223.99,639.71 223.53,638.54 222.43,637.63 221.12,637.14 223.56,635.73 233.11,634.69 233.61,634.64 233.56,634.79 233.42,636.55"/>
    </edge>
    <edge id=":298_c1" function="crossing" crossingEdges="367 -367">
        <lane id=":298_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="234.09,625.20 234.78,631.56" outlineShape="236.07,624.88 236.77,631.34 235.57,631.67 234.64,632.35 233.97,633.39 233.80,633.99 232.79,631.77 232.10,625.41 232.04,623.26 232.74,623.89 234.45,624.79"/>
    </edge>
    <edge id=":298_c2" function="crossing" crossingEdges="880 -880">
        <lane id=":298_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="214.51,620.71 225.91,614.88" outlineShape="213.51,618.97 225.08,613.05 226.92,616.61 226.82,616.66 215.42,622.49 213.40,623.06 214.06,622.38 214.32,621.46 214.16,620.31 213.60,618.92"/>
    </edge>
    <edge id=":298_c3" function="crossing" crossingEdges="846 -846">
        <lane id=":298_c3_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="213.56,636.39 212.84,623.61" outlineShape="211.56,636.50 210.84,623.72 212.33,623.51 213.40,623.06 214.06,622.38 214.32,621.46 214.84,623.50 215.55,636.28 215.56,636.42 215.24,636.41"/>
    </edge>
    <edge id=":298_w0" function="walkingarea">
        <lane id=":298_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.10" width="4.00" shape="211.56,636.50 211.67,638.50 222.01,639.92 223.99,639.71 223.53,638.54 222.43,637.63 220.68,636.97 218.28,636.56 215.24,636.41"/>
    </edge>
    <edge id=":298_w1" function="walkingarea">
        <lane id=":298_w1_0" index="0" allow="pedestrian" speed="2.78" length="4.84" width="4.00" shape="233.54,638.67 235.53,638.45 236.98,633.33 236.77,631.34 235.57,631.67 234.64,632.35 233.97,633.39 233.56,634.79 233.42,636.55"/>
    </edge>
    <edge id=":298_w2" function="walkingarea">
        <lane id=":298_w2_0" index="0" allow="pedestrian" speed="2.78" length="10.23" width="4.00" shape="236.08,624.98 235.87,622.99 226.78,612.19 225.00,613.10 227.06,616.87 229.04,619.93 230.94,622.27 232.74,623.89 234.45,624.79"/>
    </edge>
    <edge id=":298_w3" function="walkingarea">
        <lane id=":298_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.36" width="4.00" shape="213.60,618.92 211.82,619.83 210.73,621.73 210.84,623.72 212.33,623.51 213.40,623.06 214.06,622.38 214.32,621.46 214.16,620.31"/>
    </edge>
    <edge id=":304_0" function="internal">
        <lane id=":304_0_0" index="0" disallow="pedestrian" speed="10.94" length="13.46" shape="582.61,850.33 578.53,852.70 575.10,854.22 572.32,854.87 570.19,854.67"/>
        <lane id=":304_0_1" index="1" disallow="pedestrian" speed="10.29" length="11.85" shape="582.61,850.33 579.89,851.69 577.08,852.37 574.20,852.35 571.24,851.65"/>
    </edge>
    <edge id=":304_2" function="internal">
        <lane id=":304_2_0" index="0" disallow="pedestrian" speed="7.50" length="1.76" shape="573.36,845.61 574.87,845.97 575.08,845.97"/>
        <lane id=":304_2_1" index="1" disallow="pedestrian" speed="9.00" length="4.84" shape="572.30,848.63 574.54,849.16 576.71,849.17 577.07,849.09"/>
    </edge>
    <edge id=":304_4" function="internal">
        <lane id=":304_4_0" index="0" disallow="pedestrian" speed="7.50" length="4.29" shape="575.08,845.97 576.34,845.97 577.78,845.63 579.17,844.93"/>
        <lane id=":304_4_1" index="1" disallow="pedestrian" speed="9.00" length="4.11" shape="577.07,849.09 578.83,848.66 580.89,847.63"/>
    </edge>
    <edge id=":304_c0" function="crossing" crossingEdges="884 -884">
        <lane id=":304_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="576.62,844.66 581.78,852.75" outlineShape="578.31,843.58 583.47,851.68 581.09,855.40 581.26,855.31 584.54,853.37 583.52,851.76 580.09,853.83 574.93,845.73 573.90,844.06 574.66,844.31 575.42,844.40 576.16,844.38 576.89,844.23 577.60,843.97"/>
    </edge>
    <edge id=":304_w0" function="walkingarea">
        <lane id=":304_w0_0" index="0" allow="pedestrian" speed="2.78" length="10.27" width="4.00" shape="569.66,856.18 569.00,858.06 570.89,858.45 573.07,858.36 575.52,857.81 578.25,856.80 581.26,855.31 584.54,853.37 583.47,851.68 580.46,853.48 577.73,854.86 575.29,855.81 573.13,856.35 571.25,856.47"/>
    </edge>
    <edge id=":304_w1" function="walkingarea">
        <lane id=":304_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.88" width="4.00" shape="578.31,843.58 577.23,841.90 574.55,842.21 573.89,844.10 574.66,844.31 575.42,844.40 576.16,844.38 576.89,844.23 577.60,843.97"/>
    </edge>
    <edge id=":306_0" function="internal">
        <lane id=":306_0_0" index="0" disallow="pedestrian" speed="11.38" length="11.93" shape="507.58,727.33 504.08,729.34 501.43,731.28 499.62,733.14 498.66,734.91"/>
    </edge>
    <edge id=":306_1" function="internal">
        <lane id=":306_1_0" index="0" disallow="pedestrian" speed="8.50" length="19.24" shape="507.58,727.33 502.89,728.83 499.08,727.94 496.15,724.67 494.09,719.02"/>
    </edge>
    <edge id=":306_2" function="internal">
        <lane id=":306_2_0" index="0" disallow="pedestrian" speed="6.28" length="5.65" shape="497.20,718.28 498.24,720.92 499.82,722.36 500.50,722.44"/>
    </edge>
    <edge id=":306_3" function="internal">
        <lane id=":306_3_0" index="0" disallow="pedestrian" speed="13.89" length="17.08" shape="497.20,718.28 498.59,723.19 499.58,726.66 499.75,730.09 498.66,734.91"/>
    </edge>
    <edge id=":306_7" function="internal">
        <lane id=":306_7_0" index="0" disallow="pedestrian" speed="6.28" length="4.28" shape="500.50,722.44 501.94,722.61 504.61,721.66"/>
    </edge>
    <edge id=":306_4" function="internal">
        <lane id=":306_4_0" index="0" disallow="pedestrian" speed="13.89" length="14.52" shape="492.55,733.01 493.36,729.16 493.08,726.43 492.15,723.67 490.97,719.76"/>
        <lane id=":306_4_1" index="1" disallow="pedestrian" speed="13.89" length="14.52" shape="495.60,733.96 496.55,729.63 496.33,726.54 495.37,723.43 494.09,719.02"/>
    </edge>
    <edge id=":306_6" function="internal">
        <lane id=":306_6_0" index="0" disallow="pedestrian" speed="12.48" length="2.66" shape="495.60,733.96 496.81,731.59"/>
    </edge>
    <edge id=":306_8" function="internal">
        <lane id=":306_8_0" index="0" disallow="pedestrian" speed="12.48" length="11.77" shape="496.81,731.59 498.96,729.22 502.06,726.86 506.09,724.50"/>
    </edge>
    <edge id=":306_c0" function="crossing" crossingEdges="373 -373">
        <lane id=":306_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="502.10,721.17 506.55,729.68" outlineShape="503.87,720.24 508.32,728.75 506.08,729.99 504.86,730.76 504.78,730.60 500.32,722.10 499.76,720.10 500.56,720.72 501.50,720.93 502.60,720.77"/>
    </edge>
    <edge id=":306_c1" function="crossing" crossingEdges="391 -391">
        <lane id=":306_c1_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="489.88,722.07 499.22,719.86" outlineShape="489.42,720.13 498.76,717.92 499.19,719.22 499.80,720.15 500.56,720.72 501.50,720.93 499.68,721.81 490.34,724.02 490.61,723.96 490.17,722.74"/>
    </edge>
    <edge id=":306_c2" function="crossing" crossingEdges="-307 307">
        <lane id=":306_c2_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="500.78,733.48 491.62,730.62" outlineShape="500.19,735.39 490.93,732.50 491.65,729.96 491.72,728.56 502.98,732.07 502.66,732.31 501.48,733.39 500.66,734.41"/>
    </edge>
    <edge id=":306_w0" function="walkingarea">
        <lane id=":306_w0_0" index="0" allow="pedestrian" speed="2.78" length="6.35" width="4.00" shape="500.19,735.39 502.10,735.98 509.25,730.52 508.32,728.75 506.08,729.99 504.20,731.17 502.66,732.31 501.48,733.39 500.66,734.41"/>
    </edge>
    <edge id=":306_w1" function="walkingarea">
        <lane id=":306_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.35" width="4.00" shape="503.87,720.24 502.94,718.47 500.71,717.46 498.76,717.92 499.19,719.22 499.80,720.15 500.56,720.72 501.50,720.93 502.60,720.77"/>
    </edge>
    <edge id=":306_w2" function="walkingarea">
        <lane id=":306_w2_0" index="0" allow="pedestrian" speed="2.78" length="7.68" width="4.00" shape="489.42,720.13 487.47,720.59 489.11,731.94 491.02,732.53 491.65,729.96 491.75,728.01 491.46,726.37 490.89,724.72 490.17,722.74"/>
    </edge>
    <edge id=":310_0" function="internal">
        <lane id=":310_0_0" index="0" disallow="pedestrian" speed="9.11" length="25.12" shape="382.85,930.32 386.45,936.82 386.51,941.95 383.02,945.71 375.99,948.11"/>
    </edge>
    <edge id=":310_1" function="internal">
        <lane id=":310_1_0" index="0" disallow="pedestrian" speed="6.19" length="6.61" shape="374.77,941.83 377.80,940.79 379.30,939.17 379.29,937.98"/>
    </edge>
    <edge id=":310_2" function="internal">
        <lane id=":310_2_0" index="0" disallow="pedestrian" speed="6.19" length="4.23" shape="379.29,937.98 379.28,936.96 377.73,934.15"/>
    </edge>
    <edge id=":310_c0" function="crossing" crossingEdges="-311 311">
        <lane id=":310_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="377.64,936.71 385.33,930.96" outlineShape="376.45,935.11 384.13,929.36 387.32,931.97 385.74,928.16 384.13,929.36 386.53,932.56 378.84,938.31 376.95,939.24 377.50,938.47 377.61,937.53 377.25,936.41"/>
    </edge>
    <edge id=":310_w0" function="walkingarea">
        <lane id=":310_w0_0" index="0" allow="pedestrian" speed="2.78" length="15.77" width="4.00" shape="376.29,949.68 376.67,951.64 380.55,949.81 383.80,946.34 386.18,941.82 387.45,936.88 387.38,932.12 385.74,928.16 384.13,929.36 385.56,932.79 385.62,936.90 384.52,941.18 382.46,945.09 379.65,948.10"/>
    </edge>
    <edge id=":310_w1" function="walkingarea">
        <lane id=":310_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.43" width="4.00" shape="376.45,935.11 374.85,936.31 374.08,938.29 374.46,940.25 375.93,939.84 376.95,939.24 377.50,938.47 377.61,937.53 377.25,936.41"/>
    </edge>
    <edge id=":312_0" function="internal">
        <lane id=":312_0_0" index="0" disallow="pedestrian" speed="6.27" length="5.69" shape="243.68,889.51 242.32,887.01 240.58,885.77 239.88,885.78"/>
    </edge>
    <edge id=":312_1" function="internal">
        <lane id=":312_1_0" index="0" disallow="pedestrian" speed="13.89" length="20.46" shape="243.68,889.51 241.69,884.03 240.04,880.32 237.65,877.12 233.45,873.16"/>
        <lane id=":312_1_1" index="1" disallow="pedestrian" speed="13.89" length="20.46" shape="246.68,888.40 244.52,882.48 242.71,878.48 240.10,875.03 235.56,870.75"/>
    </edge>
    <edge id=":312_3" function="internal">
        <lane id=":312_3_0" index="0" disallow="pedestrian" speed="8.72" length="4.74" shape="246.68,888.40 245.68,883.77"/>
    </edge>
    <edge id=":312_14" function="internal">
        <lane id=":312_14_0" index="0" disallow="pedestrian" speed="6.27" length="4.28" shape="239.88,885.78 238.44,885.80 235.90,887.09"/>
    </edge>
    <edge id=":312_15" function="internal">
        <lane id=":312_15_0" index="0" disallow="pedestrian" speed="8.72" length="17.34" shape="245.68,883.77 245.34,882.16 246.59,877.77 250.46,875.24 256.92,874.55"/>
    </edge>
    <edge id=":312_4" function="internal">
        <lane id=":312_4_0" index="0" disallow="pedestrian" speed="6.57" length="7.88" shape="256.82,877.75 253.81,878.19 252.12,879.74 251.76,882.26"/>
    </edge>
    <edge id=":312_5" function="internal">
        <lane id=":312_5_0" index="0" disallow="pedestrian" speed="13.89" length="20.37" shape="256.82,877.75 250.42,877.71 245.34,878.43 240.31,880.50 237.44,882.32"/>
    </edge>
    <edge id=":312_6" function="internal">
        <lane id=":312_6_0" index="0" disallow="pedestrian" speed="13.89" length="23.13" shape="256.82,877.75 250.47,877.56 245.60,876.89 241.03,874.91 235.56,870.75"/>
    </edge>
    <edge id=":312_16" function="internal">
        <lane id=":312_16_0" index="0" disallow="pedestrian" speed="6.57" length="4.04" shape="251.76,882.26 251.74,882.41 252.68,886.19"/>
    </edge>
    <edge id=":312_17" function="internal">
        <lane id=":312_17_0" index="0" disallow="pedestrian" speed="13.89" length="4.00" shape="237.44,882.32 234.06,884.47"/>
    </edge>
    <edge id=":312_7" function="internal">
        <lane id=":312_7_0" index="0" disallow="pedestrian" speed="13.89" length="16.94" shape="237.66,868.34 242.44,872.04 246.37,873.79 250.76,874.37 252.92,874.44"/>
    </edge>
    <edge id=":312_8" function="internal">
        <lane id=":312_8_0" index="0" disallow="pedestrian" speed="13.89" length="23.30" shape="237.66,868.34 242.62,872.36 246.48,875.62 249.69,879.71 252.68,886.19"/>
        <lane id=":312_8_1" index="1" disallow="pedestrian" speed="13.89" length="23.30" shape="237.66,868.34 242.17,872.59 245.04,876.33 247.22,880.82 249.68,887.30"/>
    </edge>
    <edge id=":312_10" function="internal">
        <lane id=":312_10_0" index="0" disallow="pedestrian" speed="8.66" length="4.65" shape="237.66,868.34 240.53,871.99"/>
    </edge>
    <edge id=":312_18" function="internal">
        <lane id=":312_18_0" index="0" disallow="pedestrian" speed="13.89" length="4.00" shape="252.92,874.44 256.92,874.55"/>
    </edge>
    <edge id=":312_19" function="internal">
        <lane id=":312_19_0" index="0" disallow="pedestrian" speed="8.66" length="15.28" shape="240.53,871.99 240.67,872.17 241.08,876.14 238.88,880.24 234.06,884.47"/>
    </edge>
    <edge id=":312_11" function="internal">
        <lane id=":312_11_0" index="0" disallow="pedestrian" speed="6.49" length="6.26" shape="232.23,881.85 234.63,879.67 235.63,877.50 235.52,876.88"/>
    </edge>
    <edge id=":312_12" function="internal">
        <lane id=":312_12_0" index="0" disallow="pedestrian" speed="13.89" length="26.27" shape="232.23,881.85 238.13,878.24 243.90,875.93 250.00,874.75 256.92,874.55"/>
    </edge>
    <edge id=":312_13" function="internal">
        <lane id=":312_13_0" index="0" disallow="pedestrian" speed="9.11" length="6.38" shape="232.23,881.85 237.92,878.96"/>
    </edge>
    <edge id=":312_20" function="internal">
        <lane id=":312_20_0" index="0" disallow="pedestrian" speed="6.49" length="4.38" shape="235.52,876.88 235.24,875.33 233.45,873.16"/>
    </edge>
    <edge id=":312_21" function="internal">
        <lane id=":312_21_0" index="0" disallow="pedestrian" speed="9.11" length="16.00" shape="237.92,878.96 242.72,878.90 246.64,881.68 249.68,887.30"/>
    </edge>
    <edge id=":312_c0" function="crossing" crossingEdges="499 -499">
        <lane id=":312_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="253.49,883.76 241.48,888.19" outlineShape="254.18,885.63 242.18,890.07 241.59,888.82 240.87,887.96 240.04,887.49 239.09,887.41 240.79,886.31 252.80,881.88 253.50,881.62 253.42,882.07 253.60,883.67"/>
    </edge>
    <edge id=":312_c1" function="crossing" crossingEdges="-313 313">
        <lane id=":312_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="254.97,872.89 254.77,879.29" outlineShape="256.97,872.95 256.77,879.35 255.32,879.48 254.28,879.98 253.64,880.84 253.54,881.38 252.78,879.22 252.97,872.83"/>
    </edge>
    <edge id=":312_c2" function="crossing" crossingEdges="541 -541">
        <lane id=":312_c2_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="233.91,875.68 240.22,868.45" outlineShape="232.40,874.37 238.71,867.13 241.82,869.66 241.72,869.76 235.42,877.00 233.50,878.27 233.84,877.41 233.80,876.38 233.32,875.37"/>
    </edge>
    <edge id=":312_c3" function="crossing" crossingEdges="497 -497">
        <lane id=":312_c3_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="238.46,887.25 232.94,879.39" outlineShape="236.82,888.39 231.31,880.54 232.59,879.48 233.44,878.44 233.84,877.41 233.83,877.18 234.58,878.24 240.10,886.10 240.91,888.01 240.04,887.49 239.09,887.41 238.02,887.71"/>
    </edge>
    <edge id=":312_w0" function="walkingarea">
        <lane id=":312_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.35" width="4.00" shape="236.82,888.39 237.97,890.03 240.30,890.76 242.18,890.07 241.59,888.82 240.87,887.96 240.04,887.49 239.09,887.41 238.02,887.71"/>
    </edge>
    <edge id=":312_w1" function="walkingarea">
        <lane id=":312_w1_0" index="0" allow="pedestrian" speed="2.78" length="4.17" width="4.00" shape="254.18,885.63 256.06,884.94 256.71,881.35 256.77,879.35 255.32,879.48 254.28,879.98 253.64,880.84 253.42,882.07 253.60,883.67"/>
    </edge>
    <edge id=":312_w2" function="walkingarea">
        <lane id=":312_w2_0" index="0" allow="pedestrian" speed="2.78" length="12.07" width="4.00" shape="256.97,872.95 257.04,870.95 240.02,865.63 238.71,867.13 241.91,869.73 244.53,871.38 246.96,872.29 249.59,872.71 252.80,872.85"/>
    </edge>
    <edge id=":312_w3" function="walkingarea">
        <lane id=":312_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.76" width="4.00" shape="232.40,874.37 231.09,875.88 230.16,878.90 231.31,880.54 232.59,879.48 233.44,878.44 233.84,877.41 233.80,876.38 233.32,875.37"/>
    </edge>
    <edge id=":354_w0" function="walkingarea">
        <lane id=":354_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.40" width="2.00" shape="451.29,854.66 451.76,856.60 449.32,846.50 449.79,848.44"/>
    </edge>
    <edge id=":372_0" function="internal">
        <lane id=":372_0_0" index="0" disallow="pedestrian" speed="6.47" length="3.07" shape="599.80,683.91 598.33,682.53 597.37,682.12"/>
    </edge>
    <edge id=":372_1" function="internal">
        <lane id=":372_1_0" index="0" disallow="pedestrian" speed="9.24" length="6.69" shape="602.29,681.90 600.75,679.52 599.91,677.04 599.84,675.80"/>
    </edge>
    <edge id=":372_7" function="internal">
        <lane id=":372_7_0" index="0" disallow="pedestrian" speed="6.47" length="4.48" shape="597.37,682.12 596.72,681.84 594.96,681.84 593.06,682.52"/>
    </edge>
    <edge id=":372_8" function="internal">
        <lane id=":372_8_0" index="0" disallow="pedestrian" speed="9.24" length="4.11" shape="599.84,675.80 599.76,674.44 600.31,671.74"/>
    </edge>
    <edge id=":372_2" function="internal">
        <lane id=":372_2_0" index="0" disallow="pedestrian" speed="7.84" length="3.42" shape="603.35,672.73 602.97,674.63 603.06,676.12"/>
    </edge>
    <edge id=":372_3" function="internal">
        <lane id=":372_3_0" index="0" disallow="pedestrian" speed="12.80" length="10.85" shape="603.35,672.73 601.70,676.65 599.74,678.93 597.02,680.55 596.64,680.74"/>
    </edge>
    <edge id=":372_9" function="internal">
        <lane id=":372_9_0" index="0" disallow="pedestrian" speed="7.84" length="4.19" shape="603.06,676.12 603.08,676.45 603.68,678.20 604.77,679.88"/>
    </edge>
    <edge id=":372_10" function="internal">
        <lane id=":372_10_0" index="0" disallow="pedestrian" speed="12.80" length="4.00" shape="596.64,680.74 593.06,682.52"/>
    </edge>
    <edge id=":372_4" function="internal">
        <lane id=":372_4_0" index="0" disallow="pedestrian" speed="10.51" length="5.68" shape="590.09,676.86 592.77,675.61 594.70,674.67 595.11,674.26"/>
        <lane id=":372_4_1" index="1" disallow="pedestrian" speed="11.71" length="8.28" shape="591.58,679.69 594.89,678.08 597.22,676.80 598.54,675.37"/>
    </edge>
    <edge id=":372_6" function="internal">
        <lane id=":372_6_0" index="0" disallow="pedestrian" speed="8.68" length="5.59" shape="591.58,679.69 595.83,677.90 596.80,677.75"/>
    </edge>
    <edge id=":372_11" function="internal">
        <lane id=":372_11_0" index="0" disallow="pedestrian" speed="10.51" length="4.18" shape="595.11,674.26 596.12,673.29 597.27,670.76"/>
        <lane id=":372_11_1" index="1" disallow="pedestrian" speed="11.71" length="4.07" shape="598.54,675.37 598.91,674.97 600.31,671.74"/>
    </edge>
    <edge id=":372_12" function="internal">
        <lane id=":372_12_0" index="0" disallow="pedestrian" speed="8.68" length="8.74" shape="596.80,677.75 599.45,677.34 602.43,678.00 604.77,679.88"/>
    </edge>
    <edge id=":372_c0" function="crossing" crossingEdges="886 -886">
        <lane id=":372_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="604.76,677.32 597.30,683.37" outlineShape="606.02,678.87 598.56,684.92 597.88,684.22 597.15,683.73 596.38,683.46 595.57,683.40 594.71,683.56 596.04,681.82 603.50,675.77 604.59,674.88 604.56,675.20 604.67,676.15 604.94,677.08 605.39,677.99"/>
    </edge>
    <edge id=":372_c1" function="crossing" crossingEdges="896 -896">
        <lane id=":372_c1_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="595.13,672.16 604.26,675.13" outlineShape="595.75,670.26 604.88,673.23 604.63,674.23 604.56,675.20 604.67,676.15 604.94,677.08 605.17,677.53 593.29,673.67 593.44,673.60 594.33,672.92 595.08,671.87"/>
    </edge>
    <edge id=":372_c2" function="crossing" crossingEdges="-373 373">
        <lane id=":372_c2_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="595.58,683.01 591.12,674.51" outlineShape="593.81,683.94 589.35,675.44 589.30,675.35 589.35,675.44 591.00,674.66 592.34,674.12 593.01,673.80 592.89,673.58 597.35,682.09 597.89,684.23 597.15,683.73 596.38,683.46 595.57,683.40 594.71,683.56"/>
    </edge>
    <edge id=":372_w0" function="walkingarea">
        <lane id=":372_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.76" width="4.00" shape="593.81,683.94 594.73,685.71 597.01,686.18 598.56,684.92 597.88,684.22 597.15,683.73 596.38,683.46 595.57,683.40 594.71,683.56"/>
    </edge>
    <edge id=":372_w1" function="walkingarea">
        <lane id=":372_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.24" width="4.00" shape="606.02,678.87 607.57,677.61 606.78,673.85 604.88,673.23 604.63,674.23 604.56,675.20 604.67,676.15 604.94,677.08 605.39,677.99"/>
    </edge>
    <edge id=":372_w2" function="walkingarea">
        <lane id=":372_w2_0" index="0" allow="pedestrian" speed="2.78" length="4.86" width="4.00" shape="595.75,670.26 593.84,669.64 588.42,673.67 589.35,675.44 591.00,674.66 592.34,674.12 593.44,673.60 594.33,672.92 595.08,671.87"/>
    </edge>
    <edge id=":390_0" function="internal">
        <lane id=":390_0_0" index="0" disallow="pedestrian" speed="13.89" length="13.86" shape="476.78,659.82 473.15,646.57"/>
        <lane id=":390_0_1" index="1" disallow="pedestrian" speed="13.89" length="13.86" shape="479.90,659.08 476.20,645.59"/>
    </edge>
    <edge id=":390_2" function="internal">
        <lane id=":390_2_0" index="0" disallow="pedestrian" speed="7.89" length="4.01" shape="479.90,659.08 479.54,655.09"/>
    </edge>
    <edge id=":390_7" function="internal">
        <lane id=":390_7_0" index="0" disallow="pedestrian" speed="7.89" length="11.13" shape="479.54,655.09 479.52,654.87 480.64,651.72 483.25,649.63 487.35,648.60"/>
    </edge>
    <edge id=":390_3" function="internal">
        <lane id=":390_3_0" index="0" disallow="pedestrian" speed="6.37" length="9.48" shape="487.68,651.78 485.11,652.42 483.48,653.73 482.78,655.71 483.01,658.34"/>
    </edge>
    <edge id=":390_4" function="internal">
        <lane id=":390_4_0" index="0" disallow="pedestrian" speed="8.70" length="14.25" shape="487.68,651.78 483.52,651.75 480.22,650.70 477.78,648.65 476.20,645.59"/>
    </edge>
    <edge id=":390_5" function="internal">
        <lane id=":390_5_0" index="0" disallow="pedestrian" speed="7.33" length="5.76" shape="479.24,644.60 480.32,646.60 482.02,647.94 483.30,648.30"/>
    </edge>
    <edge id=":390_6" function="internal">
        <lane id=":390_6_0" index="0" disallow="pedestrian" speed="13.89" length="14.25" shape="479.24,644.60 483.01,658.34"/>
    </edge>
    <edge id=":390_8" function="internal">
        <lane id=":390_8_0" index="0" disallow="pedestrian" speed="7.33" length="4.09" shape="483.30,648.30 484.37,648.60 487.35,648.60"/>
    </edge>
    <edge id=":390_c0" function="crossing" crossingEdges="-391 391">
        <lane id=":390_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="484.11,656.03 474.77,658.24" outlineShape="484.57,657.97 475.23,660.18 474.31,656.29 483.65,654.08 485.77,653.99 485.58,654.08 484.89,654.74 484.49,655.61 484.39,656.69"/>
    </edge>
    <edge id=":390_c1" function="crossing" crossingEdges="590 -590">
        <lane id=":390_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="485.20,647.21 485.85,653.58" outlineShape="487.18,647.01 487.84,653.37 486.57,653.62 485.58,654.08 484.89,654.74 484.49,655.61 484.47,655.81 483.86,653.78 483.21,647.42 483.12,646.62 484.11,646.93 485.53,647.08"/>
    </edge>
    <edge id=":390_c2" function="crossing" crossingEdges="572 -572">
        <lane id=":390_c2_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="472.25,648.96 481.38,646.01" outlineShape="471.63,647.06 480.77,644.11 480.86,644.08 480.77,644.11 481.25,645.15 481.97,645.96 482.93,646.55 484.11,646.93 484.82,647.00 472.86,650.87 471.54,647.09 469.73,647.68 473.28,660.65 475.23,660.18 474.31,656.29 472.86,650.87"/>
    </edge>
    <edge id=":390_w0" function="walkingarea">
        <lane id=":390_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.47" width="4.00" shape="472.86,650.87 471.63,647.06 469.73,647.68 473.28,660.65 475.23,660.18 474.31,656.29"/>
    </edge>
    <edge id=":390_w1" function="walkingarea">
        <lane id=":390_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.33" width="4.00" shape="484.57,657.97 486.52,657.51 488.04,655.36 487.84,653.37 486.57,653.62 485.58,654.08 484.89,654.74 484.49,655.61 484.39,656.69"/>
    </edge>
    <edge id=":390_w2" function="walkingarea">
        <lane id=":390_w2_0" index="0" allow="pedestrian" speed="2.78" length="4.14" width="4.00" shape="487.18,647.01 486.98,645.02 482.67,643.49 480.77,644.11 481.25,645.15 481.97,645.96 482.93,646.55 484.11,646.93 485.53,647.08"/>
    </edge>
    <edge id=":496_w0" function="walkingarea">
        <lane id=":496_w0_0" index="0" allow="pedestrian" speed="2.78" length="11.60" width="2.00" shape="184.05,913.71 182.90,912.07 190.72,923.21 189.57,921.57"/>
    </edge>
    <edge id=":498_0" function="internal">
        <lane id=":498_0_0" index="0" disallow="pedestrian" speed="6.18" length="6.68" shape="278.37,981.96 276.75,979.16 274.86,978.00 273.66,978.26"/>
    </edge>
    <edge id=":498_1" function="internal">
        <lane id=":498_1_0" index="0" disallow="pedestrian" speed="13.89" length="24.82" shape="278.37,981.96 269.26,958.81"/>
        <lane id=":498_1_1" index="1" disallow="pedestrian" speed="13.89" length="24.82" shape="281.33,980.75 272.26,957.70"/>
    </edge>
    <edge id=":498_3" function="internal">
        <lane id=":498_3_0" index="0" disallow="pedestrian" speed="9.23" length="11.59" shape="281.33,980.75 279.12,973.52 279.10,969.50"/>
    </edge>
    <edge id=":498_15" function="internal">
        <lane id=":498_15_0" index="0" disallow="pedestrian" speed="6.18" length="4.22" shape="273.66,978.26 272.70,978.47 270.25,980.59"/>
    </edge>
    <edge id=":498_16" function="internal">
        <lane id=":498_16_0" index="0" disallow="pedestrian" speed="9.23" length="10.49" shape="279.10,969.50 279.09,968.05 281.25,964.35 285.60,962.41"/>
    </edge>
    <edge id=":498_4" function="internal">
        <lane id=":498_4_0" index="0" disallow="pedestrian" speed="7.99" length="12.25" shape="286.21,965.55 283.44,966.94 282.20,969.73 282.48,973.93 283.06,975.72"/>
    </edge>
    <edge id=":498_5" function="internal">
        <lane id=":498_5_0" index="0" disallow="pedestrian" speed="13.89" length="22.90" shape="286.21,965.55 280.59,967.54 277.26,970.70 274.42,975.03 270.25,980.59"/>
        <lane id=":498_5_1" index="1" disallow="pedestrian" speed="13.89" length="22.90" shape="286.21,965.55 280.24,967.19 276.13,969.57 272.46,973.17 267.85,978.48"/>
    </edge>
    <edge id=":498_7" function="internal">
        <lane id=":498_7_0" index="0" disallow="pedestrian" speed="9.44" length="3.52" shape="286.21,965.55 282.69,965.74"/>
    </edge>
    <edge id=":498_17" function="internal">
        <lane id=":498_17_0" index="0" disallow="pedestrian" speed="7.99" length="4.01" shape="283.06,975.72 284.29,979.54"/>
    </edge>
    <edge id=":498_18" function="internal">
        <lane id=":498_18_0" index="0" disallow="pedestrian" speed="9.44" length="14.14" shape="282.69,965.74 281.47,965.81 277.57,964.59 274.50,961.88 272.26,957.70"/>
    </edge>
    <edge id=":498_8" function="internal">
        <lane id=":498_8_0" index="0" disallow="pedestrian" speed="6.72" length="4.26" shape="278.27,955.48 279.34,957.50 280.82,958.80"/>
    </edge>
    <edge id=":498_9" function="internal">
        <lane id=":498_9_0" index="0" disallow="pedestrian" speed="13.89" length="24.85" shape="278.27,955.48 280.49,962.85 281.48,968.40 282.36,973.51 284.29,979.54"/>
    </edge>
    <edge id=":498_10" function="internal">
        <lane id=":498_10_0" index="0" disallow="pedestrian" speed="12.97" length="3.54" shape="275.27,956.59 275.87,960.08"/>
    </edge>
    <edge id=":498_19" function="internal">
        <lane id=":498_19_0" index="0" disallow="pedestrian" speed="6.72" length="4.26" shape="280.82,958.80 282.70,959.39 284.99,959.27"/>
    </edge>
    <edge id=":498_20" function="internal">
        <lane id=":498_20_0" index="0" disallow="pedestrian" speed="12.97" length="20.67" shape="275.87,960.08 276.11,961.51 275.16,966.80 272.41,972.45 267.85,978.48"/>
    </edge>
    <edge id=":498_11" function="internal">
        <lane id=":498_11_0" index="0" disallow="pedestrian" speed="11.04" length="13.10" shape="263.04,974.26 266.58,969.71 268.79,965.62 269.44,963.01"/>
    </edge>
    <edge id=":498_12" function="internal">
        <lane id=":498_12_0" index="0" disallow="pedestrian" speed="13.89" length="26.39" shape="263.04,974.26 268.34,968.06 272.41,963.97 277.29,961.27 284.99,959.27"/>
        <lane id=":498_12_1" index="1" disallow="pedestrian" speed="13.89" length="26.39" shape="265.45,976.37 270.32,970.63 274.04,966.81 278.51,964.28 285.60,962.41"/>
    </edge>
    <edge id=":498_14" function="internal">
        <lane id=":498_14_0" index="0" disallow="pedestrian" speed="9.11" length="5.04" shape="265.45,976.37 269.25,973.07"/>
    </edge>
    <edge id=":498_21" function="internal">
        <lane id=":498_21_0" index="0" disallow="pedestrian" speed="11.04" length="4.26" shape="269.44,963.01 269.69,961.98 269.26,958.81"/>
    </edge>
    <edge id=":498_22" function="internal">
        <lane id=":498_22_0" index="0" disallow="pedestrian" speed="9.11" length="20.29" shape="269.25,973.07 271.12,971.45 276.15,970.34 280.54,973.04 284.29,979.54"/>
    </edge>
    <edge id=":498_c0" function="crossing" crossingEdges="599 -599">
        <lane id=":498_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="285.02,977.09 276.13,980.71" outlineShape="285.78,978.94 276.89,982.56 276.19,981.19 275.40,980.31 274.54,979.91 273.59,980.00 275.38,978.86 284.26,975.23 284.46,975.15 284.57,975.60"/>
    </edge>
    <edge id=":498_c1" function="crossing" crossingEdges="-591 591">
        <lane id=":498_c1_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="282.72,958.08 284.55,967.50" outlineShape="284.68,957.69 286.53,967.22 285.06,967.72 284.14,968.88 283.87,970.05 282.59,967.88 280.76,958.46 280.56,956.35 280.88,956.78 281.64,957.36 282.52,957.70 283.54,957.81"/>
    </edge>
    <edge id=":498_c2" function="crossing" crossingEdges="-499 499">
        <lane id=":498_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="268.45,961.24 280.46,956.81" outlineShape="267.76,959.36 279.77,954.93 279.86,954.89 279.77,954.93 280.26,955.97 280.88,956.78 281.64,957.36 282.52,957.70 283.51,957.81 267.76,963.63 267.92,963.12 268.11,961.13"/>
    </edge>
    <edge id=":498_c3" function="crossing" crossingEdges="597 -597">
        <lane id=":498_c3_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="272.78,980.15 263.16,971.70" outlineShape="271.53,981.71 261.84,973.20 264.16,970.36 264.35,970.08 264.48,970.20 274.10,978.64 275.40,980.31 274.54,979.91 273.59,980.00 272.57,980.58"/>
    </edge>
    <edge id=":498_w0" function="walkingarea">
        <lane id=":498_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.36" width="4.00" shape="271.46,981.65 272.96,982.97 275.03,983.32 276.89,982.56 276.19,981.19 275.40,980.31 274.54,979.91 273.59,980.00 272.57,980.58"/>
    </edge>
    <edge id=":498_w1" function="walkingarea">
        <lane id=":498_w1_0" index="0" allow="pedestrian" speed="2.78" length="7.49" width="4.00" shape="285.78,978.94 287.63,978.18 286.89,969.08 286.51,967.12 285.06,967.72 284.14,968.88 283.75,970.57 283.90,972.82 284.57,975.60"/>
    </edge>
    <edge id=":498_w2" function="walkingarea">
        <lane id=":498_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.24" width="4.00" shape="284.68,957.69 284.30,955.73 281.64,954.24 279.77,954.93 280.26,955.97 280.88,956.78 281.64,957.36 282.52,957.70 283.54,957.81"/>
    </edge>
    <edge id=":498_w3" function="walkingarea">
        <lane id=":498_w3_0" index="0" allow="pedestrian" speed="2.78" length="9.38" width="4.00" shape="267.76,959.36 265.88,960.05 260.34,971.88 261.84,973.20 264.16,970.36 265.95,967.73 267.20,965.32 267.92,963.12 268.11,961.13"/>
    </edge>
    <edge id=":54_0" function="internal">
        <lane id=":54_0_0" index="0" disallow="pedestrian" speed="8.65" length="16.15" shape="239.73,274.43 244.53,276.11 247.73,278.46 249.34,281.47 249.37,285.15"/>
        <lane id=":54_0_1" index="1" disallow="pedestrian" speed="7.97" length="13.57" shape="239.73,274.43 243.16,275.79 245.39,277.93 246.41,280.85 246.22,284.54"/>
    </edge>
    <edge id=":54_2" function="internal">
        <lane id=":54_2_0" index="0" disallow="pedestrian" speed="6.46" length="4.29" shape="243.08,283.93 243.20,281.60 242.55,279.76"/>
    </edge>
    <edge id=":54_3" function="internal">
        <lane id=":54_3_0" index="0" disallow="pedestrian" speed="6.46" length="4.29" shape="242.55,279.76 241.15,278.40 238.97,277.54"/>
    </edge>
    <edge id=":54_c0" function="crossing" crossingEdges="176 -176">
        <lane id=":54_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="240.54,279.57 242.05,273.34" outlineShape="238.60,279.09 240.10,272.87 244.40,272.14 240.58,270.93 240.10,272.87 243.99,273.82 242.49,280.04 241.57,282.04 241.50,281.50 241.14,280.67 240.53,279.99 239.68,279.46"/>
    </edge>
    <edge id=":54_w0" function="walkingarea">
        <lane id=":54_w0_0" index="0" allow="pedestrian" speed="2.78" length="11.99" width="4.00" shape="250.94,285.45 252.90,285.83 253.17,282.25 252.51,279.12 250.92,276.41 248.40,274.15 244.95,272.32 240.58,270.93 240.10,272.87 243.92,274.08 246.94,275.64 249.15,277.55 250.55,279.83 251.15,282.46"/>
    </edge>
    <edge id=":54_w1" function="walkingarea">
        <lane id=":54_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.37" width="4.00" shape="238.60,279.09 238.13,281.04 239.55,283.25 241.51,283.63 241.63,282.49 241.50,281.50 241.14,280.67 240.53,279.99 239.68,279.46"/>
    </edge>
    <edge id=":540_0" function="internal">
        <lane id=":540_0_0" index="0" disallow="pedestrian" speed="6.39" length="3.39" shape="180.60,827.07 178.82,825.91 177.58,825.64"/>
    </edge>
    <edge id=":540_1" function="internal">
        <lane id=":540_1_0" index="0" disallow="pedestrian" speed="13.69" length="11.22" shape="182.70,824.65 180.22,822.46 178.67,820.73 177.64,818.68 176.70,815.53"/>
    </edge>
    <edge id=":540_6" function="internal">
        <lane id=":540_6_0" index="0" disallow="pedestrian" speed="6.39" length="4.47" shape="177.58,825.64 177.05,825.53 175.29,825.93 173.53,827.11"/>
    </edge>
    <edge id=":540_2" function="internal">
        <lane id=":540_2_0" index="0" disallow="pedestrian" speed="12.48" length="9.28" shape="179.79,814.72 180.58,817.32 181.45,819.01 182.74,820.43 184.80,822.24"/>
    </edge>
    <edge id=":540_3" function="internal">
        <lane id=":540_3_0" index="0" disallow="pedestrian" speed="10.02" length="2.84" shape="179.79,814.72 179.94,817.56"/>
    </edge>
    <edge id=":540_7" function="internal">
        <lane id=":540_7_0" index="0" disallow="pedestrian" speed="10.02" length="11.70" shape="179.94,817.56 178.94,820.57 176.81,823.75 173.53,827.11"/>
    </edge>
    <edge id=":540_4" function="internal">
        <lane id=":540_4_0" index="0" disallow="pedestrian" speed="8.79" length="11.06" shape="171.39,824.73 174.07,822.06 175.84,819.63 176.72,817.46 176.70,815.53"/>
    </edge>
    <edge id=":540_5" function="internal">
        <lane id=":540_5_0" index="0" disallow="pedestrian" speed="8.61" length="15.03" shape="171.39,824.73 175.24,821.88 178.76,820.51 181.94,820.64 184.80,822.24"/>
    </edge>
    <edge id=":540_c0" function="crossing" crossingEdges="-541 541">
        <lane id=":540_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="184.35,819.72 178.04,826.96" outlineShape="185.92,820.96 179.48,828.35 178.72,827.67 177.89,827.31 177.06,827.19 176.24,827.32 175.45,827.68 176.53,825.64 182.84,818.41 182.95,818.28 183.55,818.98 184.53,819.89"/>
    </edge>
    <edge id=":540_c1" function="crossing" crossingEdges="600 -600">
        <lane id=":540_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="175.65,817.87 181.84,816.25" outlineShape="175.15,815.93 181.34,814.32 181.82,815.99 182.29,817.21 182.79,818.07 173.26,820.56 174.29,819.17 174.92,817.96 175.21,816.88"/>
    </edge>
    <edge id=":540_c2" function="crossing" crossingEdges="602 -602">
        <lane id=":540_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="176.09,826.97 171.82,822.20" outlineShape="174.66,828.38 170.33,823.54 171.99,821.95 173.14,820.68 173.31,820.87 177.58,825.64 178.68,827.65 177.89,827.31 177.06,827.19 176.24,827.32 175.42,827.69"/>
    </edge>
    <edge id=":540_w0" function="walkingarea">
        <lane id=":540_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.83" width="4.00" shape="174.60,828.30 175.93,829.79 178.23,829.78 179.54,828.27 178.72,827.67 177.89,827.31 177.06,827.19 176.24,827.32 175.42,827.69"/>
    </edge>
    <edge id=":540_w1" function="walkingarea">
        <lane id=":540_w1_0" index="0" allow="pedestrian" speed="2.78" length="4.74" width="4.00" shape="185.85,821.04 187.17,819.53 183.28,813.81 181.34,814.32 181.82,815.99 182.29,817.21 182.84,818.15 183.55,818.98 184.53,819.89"/>
    </edge>
    <edge id=":540_w2" function="walkingarea">
        <lane id=":540_w2_0" index="0" allow="pedestrian" speed="2.78" length="5.41" width="4.00" shape="175.15,815.93 173.21,816.44 168.99,822.05 170.33,823.54 171.99,821.95 173.31,820.50 174.29,819.17 174.92,817.96 175.21,816.88"/>
    </edge>
    <edge id=":553_0" function="internal">
        <lane id=":553_0_0" index="0" disallow="pedestrian" speed="6.31" length="5.49" shape="450.68,577.06 449.47,574.58 447.80,573.27 447.20,573.23"/>
        <lane id=":553_0_1" index="1" disallow="pedestrian" speed="7.84" length="11.74" shape="453.73,576.08 451.76,572.07 449.07,569.95 445.66,569.72 445.26,569.88"/>
    </edge>
    <edge id=":553_2" function="internal">
        <lane id=":553_2_0" index="0" disallow="pedestrian" speed="13.89" length="20.53" shape="453.73,576.08 451.86,570.29 450.20,566.36 447.69,563.01 443.28,558.94"/>
    </edge>
    <edge id=":553_7" function="internal">
        <lane id=":553_7_0" index="0" disallow="pedestrian" speed="6.31" length="4.29" shape="447.20,573.23 445.68,573.12 443.11,574.15"/>
        <lane id=":553_7_1" index="1" disallow="pedestrian" speed="7.84" length="4.04" shape="445.26,569.88 441.51,571.38"/>
    </edge>
    <edge id=":553_3" function="internal">
        <lane id=":553_3_0" index="0" disallow="pedestrian" speed="13.89" length="22.25" shape="445.36,556.51 449.92,560.81 452.76,564.67 454.76,569.09 456.77,575.10"/>
    </edge>
    <edge id=":553_4" function="internal">
        <lane id=":553_4_0" index="0" disallow="pedestrian" speed="8.27" length="4.69" shape="445.36,556.51 448.33,560.14"/>
    </edge>
    <edge id=":553_8" function="internal">
        <lane id=":553_8_0" index="0" disallow="pedestrian" speed="8.27" length="14.49" shape="448.33,560.14 448.43,560.27 448.82,564.00 446.51,567.70 441.51,571.38"/>
    </edge>
    <edge id=":553_5" function="internal">
        <lane id=":553_5_0" index="0" disallow="pedestrian" speed="6.82" length="12.64" shape="439.91,568.61 443.41,566.11 445.14,563.66 445.10,561.27 443.28,558.94"/>
    </edge>
    <edge id=":553_6" function="internal">
        <lane id=":553_6_0" index="0" disallow="pedestrian" speed="9.12" length="21.78" shape="439.91,568.61 445.63,566.32 450.35,566.64 454.06,569.56 456.77,575.10"/>
    </edge>
    <edge id=":553_c0" function="crossing" crossingEdges="-572 572">
        <lane id=":553_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="457.68,572.70 448.55,575.65" outlineShape="458.30,574.60 449.16,577.56 448.63,576.32 447.97,575.44 447.16,574.92 446.22,574.77 446.11,574.79 447.93,573.75 457.07,570.80"/>
    </edge>
    <edge id=":553_c1" function="crossing" crossingEdges="705 -705">
        <lane id=":553_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="443.76,561.46 447.92,556.59" outlineShape="442.24,560.16 446.40,555.29 450.64,556.48 447.70,553.77 446.46,555.21 449.44,557.89 445.29,562.75 443.15,563.71 443.30,563.49 443.53,562.34 443.18,561.22"/>
    </edge>
    <edge id=":553_c2" function="crossing" crossingEdges="-554 554">
        <lane id=":553_c2_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="445.64,574.54 440.84,566.22" outlineShape="443.91,575.54 439.11,567.22 441.09,565.93 442.34,564.82 442.58,565.22 447.37,573.54 448.03,575.53 447.97,575.44 447.16,574.92 446.22,574.77 445.13,574.97"/>
    </edge>
    <edge id=":553_w0" function="walkingarea">
        <lane id=":553_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.34" width="4.00" shape="443.91,575.54 444.91,577.27 447.26,578.17 449.16,577.56 448.63,576.32 447.97,575.44 447.16,574.92 446.22,574.77 445.13,574.97"/>
    </edge>
    <edge id=":553_w1" function="walkingarea">
        <lane id=":553_w1_0" index="0" allow="pedestrian" speed="2.78" length="14.77" width="4.00" shape="458.30,574.60 460.20,573.99 458.73,569.64 457.28,565.96 455.65,562.74 453.63,559.78 451.05,556.86 447.70,553.77 446.40,555.29 450.03,558.53 452.54,561.17 454.27,563.66 455.58,566.44 456.80,569.94"/>
    </edge>
    <edge id=":553_w2" function="walkingarea">
        <lane id=":553_w2_0" index="0" allow="pedestrian" speed="2.78" length="4.79" width="4.00" shape="442.24,560.16 440.94,561.68 438.11,565.49 439.11,567.22 441.09,565.93 442.48,564.69 443.30,563.49 443.53,562.34 443.18,561.22"/>
    </edge>
    <edge id=":566_w0" function="walkingarea">
        <lane id=":566_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.40" width="2.00" shape="67.36,678.81 68.13,676.96 64.13,686.56 64.90,684.71"/>
    </edge>
    <edge id=":589_0" function="internal">
        <lane id=":589_0_0" index="0" disallow="pedestrian" speed="8.48" length="20.08" shape="597.57,628.51 598.94,633.60 597.80,637.46 594.16,640.08 588.02,641.46"/>
    </edge>
    <edge id=":589_1" function="internal">
        <lane id=":589_1_0" index="0" disallow="pedestrian" speed="6.23" length="10.25" shape="587.69,638.28 590.56,637.56 592.20,636.14 592.59,634.01 591.75,631.17"/>
    </edge>
    <edge id=":589_c0" function="crossing" crossingEdges="1224 -1224">
        <lane id=":589_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="591.13,633.66 599.86,629.66" outlineShape="590.30,631.84 599.02,627.84 601.35,631.18 601.48,630.60 600.84,627.01 599.02,627.84 600.69,631.48 591.96,635.48 589.95,635.93 590.60,635.23 590.88,634.31 590.77,633.18"/>
    </edge>
    <edge id=":589_w0" function="walkingarea">
        <lane id=":589_w0_0" index="0" allow="pedestrian" speed="2.78" length="13.67" width="4.00" shape="588.18,643.05 588.39,645.04 592.04,643.91 595.52,641.51 598.48,638.23 600.58,634.47 601.48,630.60 600.84,627.01 599.02,627.84 600.44,632.00 600.56,635.51 599.40,638.37 596.95,640.58 593.21,642.14"/>
    </edge>
    <edge id=":589_w1" function="walkingarea">
        <lane id=":589_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.47" width="4.00" shape="590.30,631.84 588.48,632.67 587.32,634.69 587.53,636.68 588.93,636.41 589.95,635.93 590.60,635.23 590.88,634.31 590.77,633.18"/>
    </edge>
    <edge id=":596_w0" function="walkingarea">
        <lane id=":596_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.80" width="2.00" shape="206.48,1036.22 204.98,1034.90 217.60,1045.98 216.10,1044.66"/>
    </edge>
    <edge id=":598_w0" function="walkingarea">
        <lane id=":598_w0_0" index="0" allow="pedestrian" speed="2.78" length="11.60" width="2.00" shape="321.51,1092.02 319.66,1092.77 332.26,1087.64 330.40,1088.39"/>
    </edge>
    <edge id=":601_0" function="internal">
        <lane id=":601_0_0" index="0" disallow="pedestrian" speed="13.89" length="23.02" shape="133.31,863.12 129.30,867.68 127.38,871.97 125.89,876.91 123.20,883.41"/>
        <lane id=":601_0_1" index="1" disallow="pedestrian" speed="13.89" length="23.02" shape="133.31,863.12 128.86,867.45 125.97,871.22 123.50,875.65 120.35,881.96"/>
    </edge>
    <edge id=":601_2" function="internal">
        <lane id=":601_2_0" index="0" disallow="pedestrian" speed="13.89" length="5.37" shape="133.31,863.12 129.00,866.33"/>
    </edge>
    <edge id=":601_7" function="internal">
        <lane id=":601_7_0" index="0" disallow="pedestrian" speed="13.89" length="18.94" shape="129.00,866.33 128.26,866.88 123.54,868.62 118.02,869.02 110.57,868.79"/>
    </edge>
    <edge id=":601_3" function="internal">
        <lane id=":601_3_0" index="0" disallow="pedestrian" speed="13.89" length="21.45" shape="110.80,862.40 117.25,863.23 122.02,864.21 126.28,863.86 131.17,860.74"/>
    </edge>
    <edge id=":601_4" function="internal">
        <lane id=":601_4_0" index="0" disallow="pedestrian" speed="9.10" length="20.80" shape="110.69,865.60 117.90,866.86 121.91,870.00 122.73,875.04 121.66,878.14"/>
    </edge>
    <edge id=":601_8" function="internal">
        <lane id=":601_8_0" index="0" disallow="pedestrian" speed="9.10" length="4.04" shape="121.66,878.14 120.35,881.96"/>
    </edge>
    <edge id=":601_5" function="internal">
        <lane id=":601_5_0" index="0" disallow="pedestrian" speed="6.19" length="6.51" shape="114.64,879.07 115.67,876.08 115.31,873.90 114.42,873.20"/>
    </edge>
    <edge id=":601_6" function="internal">
        <lane id=":601_6_0" index="0" disallow="pedestrian" speed="13.89" length="24.26" shape="117.49,880.52 120.87,873.84 123.57,869.11 126.66,865.13 131.17,860.74"/>
    </edge>
    <edge id=":601_9" function="internal">
        <lane id=":601_9_0" index="0" disallow="pedestrian" speed="6.19" length="4.23" shape="114.42,873.20 113.58,872.54 110.46,871.99"/>
    </edge>
    <edge id=":601_c0" function="crossing" crossingEdges="-602 602">
        <lane id=":601_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="128.61,860.88 132.88,865.65" outlineShape="130.11,859.55 134.37,864.31 131.59,867.20 126.84,861.90"/>
    </edge>
    <edge id=":601_c1" function="crossing" crossingEdges="1012 -1012">
        <lane id=":601_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="112.40,873.66 112.86,860.87" outlineShape="110.40,873.59 110.86,860.80 110.87,860.70 110.86,860.80 114.85,861.24 114.86,860.94 114.40,873.73 113.92,875.79 113.66,874.87 112.99,874.20 111.90,873.77"/>
    </edge>
    <edge id=":601_c2" function="crossing" crossingEdges="1004 -1004">
        <lane id=":601_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="125.53,882.34 114.11,876.56" outlineShape="124.63,884.13 113.21,878.35 113.77,876.95 113.92,875.79 113.66,874.87 112.99,874.20 115.01,874.78 126.43,880.56 126.21,880.45"/>
    </edge>
    <edge id=":601_w0" function="walkingarea">
        <lane id=":601_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.08" width="4.00" shape="124.63,884.13 126.41,885.03 135.71,865.80 134.37,864.31 131.14,867.65 129.30,870.54 128.29,873.29 127.54,876.25 126.51,879.75"/>
    </edge>
    <edge id=":601_w1" function="walkingarea">
        <lane id=":601_w1_0" index="0" allow="pedestrian" speed="2.78" length="12.21" width="4.00" shape="130.11,859.55 128.77,858.06 110.93,858.80 110.86,860.80 115.13,861.27 118.54,862.06 121.40,862.71 124.06,862.81 126.85,861.90"/>
    </edge>
    <edge id=":601_w2" function="walkingarea">
        <lane id=":601_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.36" width="4.00" shape="110.40,873.59 110.33,875.59 111.42,877.45 113.21,878.35 113.77,876.95 113.92,875.79 113.66,874.87 112.99,874.20 111.90,873.77"/>
    </edge>
    <edge id=":716_0" function="internal">
        <lane id=":716_0_0" index="0" disallow="pedestrian" speed="6.21" length="6.28" shape="243.47,189.19 241.77,186.63 239.85,185.58 238.85,185.79"/>
    </edge>
    <edge id=":716_1" function="internal">
        <lane id=":716_1_0" index="0" disallow="pedestrian" speed="13.89" length="20.44" shape="243.47,189.19 241.21,183.52 239.88,179.39 237.91,175.78 233.72,171.65"/>
    </edge>
    <edge id=":716_2" function="internal">
        <lane id=":716_2_0" index="0" disallow="pedestrian" speed="9.36" length="4.58" shape="246.35,187.81 244.95,183.45"/>
    </edge>
    <edge id=":716_13" function="internal">
        <lane id=":716_13_0" index="0" disallow="pedestrian" speed="6.21" length="4.25" shape="238.85,185.79 237.71,186.04 235.35,188.01"/>
    </edge>
    <edge id=":716_14" function="internal">
        <lane id=":716_14_0" index="0" disallow="pedestrian" speed="9.36" length="15.33" shape="244.95,183.45 244.64,182.49 244.98,177.96 247.37,174.21 251.80,171.25"/>
    </edge>
    <edge id=":716_3" function="internal">
        <lane id=":716_3_0" index="0" disallow="pedestrian" speed="6.65" length="5.34" shape="254.53,177.04 252.47,178.44 251.38,180.24 251.34,180.98"/>
    </edge>
    <edge id=":716_4" function="internal">
        <lane id=":716_4_0" index="0" disallow="pedestrian" speed="13.89" length="22.37" shape="254.53,177.04 248.26,179.70 243.70,181.51 239.77,183.83 235.35,188.01"/>
    </edge>
    <edge id=":716_5" function="internal">
        <lane id=":716_5_0" index="0" disallow="pedestrian" speed="11.71" length="6.12" shape="253.17,174.15 248.06,175.82 247.32,175.84"/>
    </edge>
    <edge id=":716_15" function="internal">
        <lane id=":716_15_0" index="0" disallow="pedestrian" speed="6.65" length="4.20" shape="251.34,180.98 251.27,182.44 252.13,185.05"/>
    </edge>
    <edge id=":716_16" function="internal">
        <lane id=":716_16_0" index="0" disallow="pedestrian" speed="11.71" length="14.64" shape="247.32,175.84 243.12,175.96 238.34,174.57 233.72,171.65"/>
    </edge>
    <edge id=":716_6" function="internal">
        <lane id=":716_6_0" index="0" disallow="pedestrian" speed="10.68" length="13.12" shape="235.74,169.17 239.56,171.59 243.51,172.74 247.59,172.63 247.97,172.50"/>
    </edge>
    <edge id=":716_7" function="internal">
        <lane id=":716_7_0" index="0" disallow="pedestrian" speed="13.89" length="22.71" shape="235.74,169.17 240.88,172.86 244.99,175.61 248.58,179.11 252.13,185.05"/>
        <lane id=":716_7_1" index="1" disallow="pedestrian" speed="13.89" length="22.71" shape="235.74,169.17 240.46,173.14 243.62,176.46 246.22,180.45 249.24,186.43"/>
    </edge>
    <edge id=":716_9" function="internal">
        <lane id=":716_9_0" index="0" disallow="pedestrian" speed="9.59" length="5.79" shape="235.74,169.17 239.31,173.27 239.40,173.61"/>
    </edge>
    <edge id=":716_17" function="internal">
        <lane id=":716_17_0" index="0" disallow="pedestrian" speed="10.68" length="4.03" shape="247.97,172.50 251.80,171.25"/>
    </edge>
    <edge id=":716_18" function="internal">
        <lane id=":716_18_0" index="0" disallow="pedestrian" speed="9.59" length="15.91" shape="239.40,173.61 240.44,177.78 239.12,182.69 235.35,188.01"/>
    </edge>
    <edge id=":716_10" function="internal">
        <lane id=":716_10_0" index="0" disallow="pedestrian" speed="7.79" length="8.93" shape="230.60,183.72 233.65,179.81 235.19,176.49 235.19,176.18"/>
    </edge>
    <edge id=":716_11" function="internal">
        <lane id=":716_11_0" index="0" disallow="pedestrian" speed="13.89" length="24.91" shape="230.60,183.72 236.12,178.52 240.90,175.66 245.83,173.71 251.80,171.25"/>
    </edge>
    <edge id=":716_12" function="internal">
        <lane id=":716_12_0" index="0" disallow="pedestrian" speed="8.47" length="7.96" shape="232.97,185.86 237.91,181.57 239.27,181.15"/>
    </edge>
    <edge id=":716_19" function="internal">
        <lane id=":716_19_0" index="0" disallow="pedestrian" speed="7.79" length="5.00" shape="235.19,176.18 235.21,173.77 233.72,171.65"/>
    </edge>
    <edge id=":716_20" function="internal">
        <lane id=":716_20_0" index="0" disallow="pedestrian" speed="8.47" length="12.83" shape="239.27,181.15 242.27,180.23 246.05,181.85 249.24,186.43"/>
    </edge>
    <edge id=":716_c0" function="crossing" crossingEdges="-717 717">
        <lane id=":716_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="252.70,182.55 241.16,188.08" outlineShape="253.57,184.35 242.02,189.88 241.93,189.93 242.02,189.88 241.27,188.62 240.46,187.80 239.58,187.44 238.63,187.53 240.30,186.28 251.84,180.75 253.35,180.02 252.98,180.81 252.87,181.85 253.06,183.04"/>
    </edge>
    <edge id=":716_c1" function="crossing" crossingEdges="1029 -1029">
        <lane id=":716_c1_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="249.31,170.65 253.40,179.34" outlineShape="251.12,169.80 255.21,178.49 254.15,179.13 253.41,179.90 252.98,180.81 252.87,181.85 251.59,180.19 247.50,171.50 247.26,170.99 248.60,170.75"/>
    </edge>
    <edge id=":716_c2" function="crossing" crossingEdges="1031 -1031">
        <lane id=":716_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="234.26,174.15 238.30,169.19" outlineShape="232.71,172.89 236.75,167.92 239.02,169.50 240.19,170.04 239.85,170.45 235.81,175.41 233.48,176.62 233.76,175.12 233.50,173.88"/>
    </edge>
    <edge id=":716_c3" function="crossing" crossingEdges="-723 723">
        <lane id=":716_c3_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="237.87,187.60 230.76,181.16" outlineShape="236.53,189.09 229.41,182.64 229.34,182.58 229.41,182.64 231.31,180.38 231.90,179.50 232.10,179.68 239.22,186.12 240.46,187.80 239.58,187.44 238.63,187.53 237.61,188.08"/>
    </edge>
    <edge id=":716_w0" function="walkingarea">
        <lane id=":716_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.36" width="4.00" shape="236.53,189.09 238.01,190.43 240.22,190.75 242.02,189.88 241.27,188.62 240.46,187.80 239.58,187.44 238.63,187.53 237.61,188.08"/>
    </edge>
    <edge id=":716_w1" function="walkingarea">
        <lane id=":716_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.57" width="4.00" shape="253.57,184.35 255.37,183.49 256.06,180.30 255.21,178.49 254.15,179.13 253.41,179.90 252.98,180.81 252.87,181.85 253.06,183.04"/>
    </edge>
    <edge id=":716_w2" function="walkingarea">
        <lane id=":716_w2_0" index="0" allow="pedestrian" speed="2.78" length="8.97" width="4.00" shape="251.12,169.80 250.27,167.99 238.01,166.37 236.75,167.92 239.02,169.50 241.34,170.57 243.71,171.13 246.13,171.19 248.60,170.75"/>
    </edge>
    <edge id=":716_w3" function="walkingarea">
        <lane id=":716_w3_0" index="0" allow="pedestrian" speed="2.78" length="6.42" width="4.00" shape="232.71,172.89 231.45,174.44 227.93,181.30 229.41,182.64 231.31,180.38 232.66,178.38 233.48,176.62 233.76,175.12 233.50,173.88"/>
    </edge>
    <edge id=":8_0" function="internal">
        <lane id=":8_0_0" index="0" disallow="pedestrian" speed="13.89" length="21.40" shape="201.83,440.39 196.83,437.00 192.78,435.15 188.61,433.22 183.27,429.57"/>
        <lane id=":8_0_1" index="1" disallow="pedestrian" speed="13.89" length="21.40" shape="201.83,440.39 185.28,427.08"/>
    </edge>
    <edge id=":8_2" function="internal">
        <lane id=":8_2_0" index="0" disallow="pedestrian" speed="9.87" length="18.18" shape="201.83,440.39 198.49,436.87 196.75,432.99 196.62,428.75 198.09,424.15"/>
    </edge>
    <edge id=":8_3" function="internal">
        <lane id=":8_3_0" index="0" disallow="pedestrian" speed="8.05" length="7.21" shape="203.87,426.91 202.44,430.58 201.96,433.64 202.00,433.82"/>
    </edge>
    <edge id=":8_4" function="internal">
        <lane id=":8_4_0" index="0" disallow="pedestrian" speed="8.51" length="19.04" shape="200.98,425.53 198.17,429.47 194.61,431.03 190.31,430.24 185.28,427.08"/>
    </edge>
    <edge id=":8_7" function="internal">
        <lane id=":8_7_0" index="0" disallow="pedestrian" speed="8.05" length="4.61" shape="202.00,433.82 202.43,436.08 203.84,437.90"/>
    </edge>
    <edge id=":8_5" function="internal">
        <lane id=":8_5_0" index="0" disallow="pedestrian" speed="6.29" length="9.86" shape="187.28,424.58 189.69,426.01 191.81,426.18 193.65,425.10 195.20,422.77"/>
    </edge>
    <edge id=":8_6" function="internal">
        <lane id=":8_6_0" index="0" disallow="pedestrian" speed="13.89" length="21.25" shape="187.28,424.58 203.84,437.90"/>
    </edge>
    <edge id=":8_c0" function="crossing" crossingEdges="143 -143">
        <lane id=":8_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="203.29,435.40 199.27,440.39" outlineShape="204.85,436.66 200.83,441.64 197.59,439.29 203.85,431.52 203.81,431.63 203.57,433.27 203.66,434.65 204.09,435.78"/>
    </edge>
    <edge id=":8_c1" function="crossing" crossingEdges="-9 9">
        <lane id=":8_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="192.90,423.89 204.45,429.41" outlineShape="193.67,422.04 205.31,427.60 204.39,429.74 203.90,431.36 203.59,431.21 192.04,425.69 190.38,424.43 191.42,424.44 192.29,424.04 193.07,423.25"/>
    </edge>
    <edge id=":8_c2" function="crossing" crossingEdges="263 -263">
        <lane id=":8_c2_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="183.83,432.07 189.84,424.59" outlineShape="182.27,430.82 188.28,423.33 189.41,424.09 190.46,424.45 191.42,424.44 192.29,424.04 191.40,425.84 185.39,433.32 185.52,433.16"/>
    </edge>
    <edge id=":8_w0" function="walkingarea">
        <lane id=":8_w0_0" index="0" allow="pedestrian" speed="2.78" length="13.76" width="4.00" shape="182.27,430.82 181.02,432.38 199.58,443.20 200.83,441.64 197.13,438.97 194.16,437.33 191.56,436.22 188.95,435.12 185.97,433.49"/>
    </edge>
    <edge id=":8_w1" function="walkingarea">
        <lane id=":8_w1_0" index="0" allow="pedestrian" speed="2.78" length="5.49" width="4.00" shape="204.85,436.66 206.10,435.10 207.12,428.46 205.31,427.60 204.39,429.74 203.81,431.63 203.57,433.27 203.66,434.65 204.09,435.78"/>
    </edge>
    <edge id=":8_w2" function="walkingarea">
        <lane id=":8_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.35" width="4.00" shape="193.76,422.08 191.96,421.22 189.53,421.78 188.28,423.33 189.41,424.09 190.46,424.45 191.42,424.44 192.29,424.04 193.07,423.25"/>
    </edge>
    <edge id=":845_w0" function="walkingarea">
        <lane id=":845_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.80" width="2.00" shape="147.79,627.26 147.68,625.26 148.62,642.04 148.51,640.04"/>
    </edge>
    <edge id=":879_w0" function="walkingarea">
        <lane id=":879_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.80" width="2.00" shape="192.28,549.10 194.06,548.19 179.10,555.83 180.88,554.92"/>
    </edge>
    <edge id=":883_0" function="internal">
        <lane id=":883_0_0" index="0" disallow="pedestrian" speed="13.89" length="13.61" shape="690.23,787.46 686.19,787.28 683.34,787.33 680.69,788.09 677.23,790.02"/>
    </edge>
    <edge id=":883_1" function="internal">
        <lane id=":883_1_0" index="0" disallow="pedestrian" speed="12.46" length="2.52" shape="690.33,784.27 687.88,783.67"/>
    </edge>
    <edge id=":883_6" function="internal">
        <lane id=":883_6_0" index="0" disallow="pedestrian" speed="12.46" length="13.82" shape="687.88,783.67 687.61,783.61 684.58,781.79 681.23,778.81 677.56,774.67"/>
    </edge>
    <edge id=":883_2" function="internal">
        <lane id=":883_2_0" index="0" disallow="pedestrian" speed="11.41" length="9.22" shape="680.05,772.66 683.22,776.29 686.01,778.91 686.48,779.22"/>
    </edge>
    <edge id=":883_3" function="internal">
        <lane id=":883_3_0" index="0" disallow="pedestrian" speed="9.17" length="16.58" shape="680.05,772.66 682.99,777.59 683.51,782.13 681.59,786.27 680.29,787.38"/>
    </edge>
    <edge id=":883_7" function="internal">
        <lane id=":883_7_0" index="0" disallow="pedestrian" speed="11.41" length="4.41" shape="686.48,779.22 688.41,780.50 690.43,781.07"/>
    </edge>
    <edge id=":883_8" function="internal">
        <lane id=":883_8_0" index="0" disallow="pedestrian" speed="9.17" length="4.04" shape="680.29,787.38 677.23,790.02"/>
    </edge>
    <edge id=":883_4" function="internal">
        <lane id=":883_4_0" index="0" disallow="pedestrian" speed="6.39" length="5.13" shape="673.79,784.62 675.78,782.91 676.66,781.01 676.61,780.60"/>
    </edge>
    <edge id=":883_5" function="internal">
        <lane id=":883_5_0" index="0" disallow="pedestrian" speed="13.89" length="16.64" shape="675.51,787.32 679.58,784.47 682.49,782.47 685.64,781.33 690.43,781.07"/>
    </edge>
    <edge id=":883_9" function="internal">
        <lane id=":883_9_0" index="0" disallow="pedestrian" speed="6.39" length="4.29" shape="676.61,780.60 676.42,778.94 675.08,776.69"/>
    </edge>
    <edge id=":883_c0" function="crossing" crossingEdges="1153 -1153">
        <lane id=":883_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="688.48,779.41 688.18,789.00" outlineShape="690.48,779.47 690.18,789.06 687.51,788.94 686.18,788.87 686.54,777.30 686.72,777.47 688.16,778.56 689.41,779.23"/>
    </edge>
    <edge id=":883_c1" function="crossing" crossingEdges="-886 886">
        <lane id=":883_c1_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="675.10,779.25 682.55,773.20" outlineShape="673.76,777.76 681.29,771.65 683.29,774.01 683.91,774.67 683.81,774.75 676.36,780.80 674.49,781.81 674.62,781.64 674.95,780.74 674.92,779.78 674.55,778.77"/>
    </edge>
    <edge id=":883_c2" function="crossing" crossingEdges="-884 884">
        <lane id=":883_c2_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="679.78,790.29 674.62,782.20" outlineShape="678.09,791.37 672.93,783.27 672.88,783.19 672.93,783.27 673.95,782.48 674.62,781.64 674.95,780.74 674.92,779.78 674.85,779.57 676.30,781.12 681.46,789.22 681.64,789.48 680.36,790.03"/>
    </edge>
    <edge id=":883_w0" function="walkingarea">
        <lane id=":883_w0_0" index="0" allow="pedestrian" speed="2.78" length="7.52" width="4.00" shape="678.09,791.37 679.17,793.05 690.11,791.06 690.18,789.06 687.51,788.94 685.46,788.84 683.77,788.90 682.16,789.26 680.36,790.03"/>
    </edge>
    <edge id=":883_w1" function="walkingarea">
        <lane id=":883_w1_0" index="0" allow="pedestrian" speed="2.78" length="7.40" width="4.00" shape="690.48,779.47 690.54,777.47 682.84,770.39 681.29,771.65 683.29,774.01 685.10,775.95 686.72,777.47 688.16,778.56 689.41,779.23"/>
    </edge>
    <edge id=":883_w2" function="walkingarea">
        <lane id=":883_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.33" width="4.00" shape="673.84,777.70 672.28,778.96 671.86,781.58 672.93,783.27 673.95,782.48 674.62,781.64 674.95,780.74 674.92,779.78 674.55,778.77"/>
    </edge>
    <edge id=":895_0" function="internal">
        <lane id=":895_0_0" index="0" disallow="pedestrian" speed="6.49" length="4.57" shape="640.74,575.42 638.35,575.05 636.40,575.52 636.29,575.62"/>
    </edge>
    <edge id=":895_1" function="internal">
        <lane id=":895_1_0" index="0" disallow="pedestrian" speed="13.89" length="14.62" shape="640.74,575.42 636.21,574.45 632.83,573.97 630.02,572.73 627.16,569.51"/>
        <lane id=":895_1_1" index="1" disallow="pedestrian" speed="13.54" length="14.62" shape="640.74,575.42 636.86,574.18 634.27,572.93 632.19,571.01 629.82,567.74"/>
    </edge>
    <edge id=":895_9" function="internal">
        <lane id=":895_9_0" index="0" disallow="pedestrian" speed="6.49" length="4.29" shape="636.29,575.62 634.89,576.85 633.83,579.02"/>
    </edge>
    <edge id=":895_3" function="internal">
        <lane id=":895_3_0" index="0" disallow="pedestrian" speed="11.21" length="10.48" shape="635.14,564.19 636.76,566.39 638.19,567.66 639.97,568.47 642.60,569.30"/>
        <lane id=":895_3_1" index="1" disallow="pedestrian" speed="12.43" length="10.48" shape="632.48,565.96 634.48,568.70 636.23,570.30 638.41,571.33 641.67,572.36"/>
    </edge>
    <edge id=":895_5" function="internal">
        <lane id=":895_5_0" index="0" disallow="pedestrian" speed="11.00" length="9.56" shape="632.48,565.96 633.98,568.89 634.70,572.04 634.65,575.08"/>
    </edge>
    <edge id=":895_10" function="internal">
        <lane id=":895_10_0" index="0" disallow="pedestrian" speed="11.00" length="4.03" shape="634.65,575.08 634.65,575.42 633.83,579.02"/>
    </edge>
    <edge id=":895_6" function="internal">
        <lane id=":895_6_0" index="0" disallow="pedestrian" speed="8.45" length="3.54" shape="627.74,577.04 628.25,574.89 628.30,573.56"/>
        <lane id=":895_6_1" index="1" disallow="pedestrian" speed="9.81" length="6.58" shape="630.78,578.03 631.45,575.16 631.51,572.48 631.31,571.56"/>
    </edge>
    <edge id=":895_8" function="internal">
        <lane id=":895_8_0" index="0" disallow="pedestrian" speed="7.99" length="3.10" shape="630.78,578.03 632.15,575.25"/>
    </edge>
    <edge id=":895_11" function="internal">
        <lane id=":895_11_0" index="0" disallow="pedestrian" speed="8.45" length="4.27" shape="628.30,573.56 628.32,572.92 627.96,571.13 627.16,569.51"/>
        <lane id=":895_11_1" index="1" disallow="pedestrian" speed="9.81" length="4.13" shape="631.31,571.56 630.97,570.01 629.82,567.74"/>
    </edge>
    <edge id=":895_12" function="internal">
        <lane id=":895_12_0" index="0" disallow="pedestrian" speed="7.99" length="10.85" shape="632.15,575.25 632.46,574.61 634.84,572.52 637.91,571.77 641.67,572.36"/>
    </edge>
    <edge id=":895_c0" function="crossing" crossingEdges="1174 -1174">
        <lane id=":895_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="641.16,567.18 638.36,576.37" outlineShape="643.07,567.77 640.27,576.95 640.24,577.05 640.27,576.95 639.10,576.71 638.07,576.73 637.18,577.03 636.43,577.59 636.18,577.93 636.45,575.78 639.25,566.60 639.30,566.41 640.16,566.83 641.41,567.26"/>
    </edge>
    <edge id=":895_c1" function="crossing" crossingEdges="1164 -1164">
        <lane id=":895_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="626.94,572.07 637.59,564.96" outlineShape="625.83,570.40 636.48,563.30 637.47,564.70 638.32,565.67 639.15,566.32 626.65,574.66 626.72,574.20 626.73,573.14 626.59,572.16 626.28,571.24"/>
    </edge>
    <edge id=":895_c2" function="crossing" crossingEdges="-896 896">
        <lane id=":895_c2_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="635.97,577.61 626.84,574.65" outlineShape="635.35,579.52 626.22,576.55 626.55,575.34 626.72,574.20 626.73,573.14 626.63,572.48 627.46,572.74 636.59,575.71 638.50,576.72 638.07,576.73 637.18,577.03 636.43,577.59 635.82,578.42"/>
    </edge>
    <edge id=":895_w0" function="walkingarea">
        <lane id=":895_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.23" width="4.00" shape="635.35,579.52 637.25,580.13 639.69,578.86 640.27,576.95 639.10,576.71 638.07,576.73 637.18,577.03 636.43,577.59 635.82,578.42"/>
    </edge>
    <edge id=":895_w1" function="walkingarea">
        <lane id=":895_w1_0" index="0" allow="pedestrian" speed="2.78" length="4.65" width="4.00" shape="643.07,567.77 643.65,565.85 638.14,562.19 636.48,563.30 637.47,564.70 638.32,565.67 639.17,566.34 640.16,566.83 641.41,567.26"/>
    </edge>
    <edge id=":895_w2" function="walkingarea">
        <lane id=":895_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.49" width="4.00" shape="625.83,570.40 624.16,571.51 624.32,575.93 626.22,576.55 626.55,575.34 626.72,574.20 626.73,573.14 626.59,572.16 626.28,571.24"/>
    </edge>
    <edge id=":94_0" function="internal">
        <lane id=":94_0_0" index="0" disallow="pedestrian" speed="6.50" length="4.77" shape="400.65,400.95 398.17,400.72 396.22,401.34 396.05,401.51"/>
    </edge>
    <edge id=":94_1" function="internal">
        <lane id=":94_1_0" index="0" disallow="pedestrian" speed="13.89" length="16.79" shape="400.65,400.95 395.73,399.72 392.42,398.71 389.19,397.43 384.54,395.41"/>
        <lane id=":94_1_1" index="1" disallow="pedestrian" speed="13.89" length="16.79" shape="401.39,397.83 396.64,396.65 393.43,395.67 390.31,394.43 385.81,392.47"/>
    </edge>
    <edge id=":94_8" function="internal">
        <lane id=":94_8_0" index="0" disallow="pedestrian" speed="6.50" length="4.28" shape="396.05,401.51 394.80,402.80 393.91,405.12"/>
    </edge>
    <edge id=":94_3" function="internal">
        <lane id=":94_3_0" index="0" disallow="pedestrian" speed="13.89" length="16.13" shape="388.36,386.60 392.51,388.96 395.08,391.16 397.73,393.12 402.13,394.72"/>
    </edge>
    <edge id=":94_4" function="internal">
        <lane id=":94_4_0" index="0" disallow="pedestrian" speed="9.78" length="4.56" shape="387.09,389.54 390.94,391.98"/>
    </edge>
    <edge id=":94_9" function="internal">
        <lane id=":94_9_0" index="0" disallow="pedestrian" speed="9.78" length="14.13" shape="390.94,391.98 391.07,392.06 393.53,395.49 394.47,399.85 393.91,405.12"/>
    </edge>
    <edge id=":94_5" function="internal">
        <lane id=":94_5_0" index="0" disallow="pedestrian" speed="7.19" length="5.26" shape="387.67,403.68 388.02,400.81 387.61,398.47"/>
        <lane id=":94_5_1" index="1" disallow="pedestrian" speed="8.58" length="10.05" shape="390.79,404.40 391.25,400.33 390.57,396.98 389.13,394.89"/>
    </edge>
    <edge id=":94_7" function="internal">
        <lane id=":94_7_0" index="0" disallow="pedestrian" speed="8.66" length="12.81" shape="390.79,404.40 392.52,399.39 394.98,396.11 398.05,394.62"/>
    </edge>
    <edge id=":94_10" function="internal">
        <lane id=":94_10_0" index="0" disallow="pedestrian" speed="7.19" length="4.43" shape="387.61,398.47 386.45,396.67 384.54,395.41"/>
        <lane id=":94_10_1" index="1" disallow="pedestrian" speed="8.58" length="4.14" shape="389.13,394.89 388.76,394.36 385.81,392.47"/>
    </edge>
    <edge id=":94_11" function="internal">
        <lane id=":94_11_0" index="0" disallow="pedestrian" speed="8.66" length="4.11" shape="398.05,394.62 398.19,394.55 402.13,394.72"/>
    </edge>
    <edge id=":94_c0" function="crossing" crossingEdges="103 -103">
        <lane id=":94_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="400.56,392.70 398.33,402.04" outlineShape="402.51,393.17 400.27,402.50 399.06,402.33 398.00,402.42 397.12,402.78 396.40,403.41 396.22,403.70 396.38,401.57 398.62,392.24 398.72,391.80 399.35,392.15"/>
    </edge>
    <edge id=":94_c1" function="crossing" crossingEdges="-95 95">
        <lane id=":94_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="385.74,397.67 390.84,385.93" outlineShape="383.90,396.88 389.00,385.14 391.97,386.69 392.51,387.09 386.37,401.23 386.38,400.39 386.14,399.22 385.64,398.24 384.90,397.46"/>
    </edge>
    <edge id=":94_c2" function="crossing" crossingEdges="101 -101">
        <lane id=":94_c2_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="395.92,403.53 386.56,401.37" outlineShape="395.46,405.48 386.11,403.32 386.01,403.29 386.11,403.32 386.37,401.75 386.38,400.39 386.14,399.22 387.01,399.42 396.37,401.58 398.35,402.39 398.00,402.42 397.12,402.78 396.40,403.41 395.85,404.31"/>
    </edge>
    <edge id=":94_w0" function="walkingarea">
        <lane id=":94_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="395.46,405.48 397.41,405.93 399.81,404.45 400.27,402.50 399.06,402.33 398.00,402.42 397.12,402.78 396.40,403.41 395.85,404.31"/>
    </edge>
    <edge id=":94_w1" function="walkingarea">
        <lane id=":94_w1_0" index="0" allow="pedestrian" speed="2.78" length="9.89" width="4.00" shape="402.51,393.17 402.97,391.22 389.80,383.30 389.00,385.14 391.97,386.69 394.01,388.20 395.59,389.64 397.21,390.97 399.35,392.15"/>
    </edge>
    <edge id=":94_w2" function="walkingarea">
        <lane id=":94_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.99" width="4.00" shape="383.90,396.88 383.11,398.71 384.16,402.87 386.11,403.32 386.37,401.75 386.38,400.39 386.14,399.22 385.64,398.24 384.90,397.46"/>
    </edge>

    <edge id="-1004" from="1003" to="601" priority="-1">
        <lane id="-1004_0" index="0" allow="pedestrian" speed="13.89" length="98.41" width="2.00" shape="67.88,965.70 112.32,877.90"/>
        <lane id="-1004_1" index="1" disallow="pedestrian" speed="13.89" length="98.41" shape="70.20,966.87 114.64,879.07"/>
        <lane id="-1004_2" index="2" disallow="pedestrian" speed="13.89" length="98.41" shape="73.05,968.32 117.49,880.52"/>
    </edge>
    <edge id="-101" from="100" to="94" priority="-1">
        <lane id="-101_0" index="0" allow="pedestrian" speed="13.89" length="87.11" width="2.00" shape="365.50,487.96 385.14,403.09"/>
        <lane id="-101_1" index="1" disallow="pedestrian" speed="13.89" length="87.11" shape="368.03,488.54 387.67,403.68"/>
        <lane id="-101_2" index="2" disallow="pedestrian" speed="13.89" length="87.11" shape="371.15,489.26 390.79,404.40"/>
    </edge>
    <edge id="-1012" from="1011" to="601" priority="-1">
        <lane id="-1012_0" index="0" allow="pedestrian" speed="13.89" length="110.70" width="2.00" shape="0.27,855.80 110.90,859.80"/>
        <lane id="-1012_1" index="1" disallow="pedestrian" speed="13.89" length="110.70" shape="0.17,858.40 110.80,862.40"/>
        <lane id="-1012_2" index="2" disallow="pedestrian" speed="13.89" length="110.70" shape="0.06,861.60 110.69,865.60"/>
    </edge>
    <edge id="-1029" from="1028" to="716" priority="-1">
        <lane id="-1029_0" index="0" allow="pedestrian" speed="13.89" length="76.95" width="2.00" shape="325.26,146.64 255.63,179.39"/>
        <lane id="-1029_1" index="1" disallow="pedestrian" speed="13.89" length="76.95" shape="324.15,144.28 254.53,177.04"/>
        <lane id="-1029_2" index="2" disallow="pedestrian" speed="13.89" length="76.95" shape="322.79,141.39 253.17,174.15"/>
    </edge>
    <edge id="-103" from="102" to="94" priority="-1">
        <lane id="-103_0" index="0" allow="pedestrian" speed="13.89" length="70.17" width="2.00" shape="468.28,419.79 400.04,403.48"/>
        <lane id="-103_1" index="1" disallow="pedestrian" speed="13.89" length="70.17" shape="468.89,417.26 400.65,400.95"/>
        <lane id="-103_2" index="2" disallow="pedestrian" speed="13.89" length="70.17" shape="469.63,414.15 401.39,397.83"/>
    </edge>
    <edge id="-1031" from="1030" to="716" priority="-1">
        <lane id="-1031_0" index="0" allow="pedestrian" speed="13.89" length="90.24" width="2.00" shape="167.38,110.21 237.38,167.15"/>
        <lane id="-1031_1" index="1" disallow="pedestrian" speed="13.89" length="90.24" shape="165.74,112.22 235.74,169.17"/>
    </edge>
    <edge id="-1036" from="1035" to="168" priority="-1">
        <lane id="-1036_0" index="0" allow="pedestrian" speed="13.89" length="64.32" width="2.00" shape="418.75,264.11 367.01,302.33"/>
        <lane id="-1036_1" index="1" disallow="pedestrian" speed="13.89" length="64.32" shape="417.20,262.02 365.46,300.24"/>
    </edge>
    <edge id="-1046" from="1045" to="12" priority="-1">
        <lane id="-1046_0" index="0" allow="pedestrian" speed="13.89" length="113.18" width="2.00" shape="119.68,177.06 151.94,285.55"/>
        <lane id="-1046_1" index="1" disallow="pedestrian" speed="13.89" length="113.18" shape="117.19,177.80 149.45,286.29"/>
    </edge>
    <edge id="-1153" from="1152" to="883" priority="-1">
        <lane id="-1153_0" index="0" allow="pedestrian" speed="13.89" length="102.49" width="2.00" shape="792.58,793.27 690.14,790.06"/>
        <lane id="-1153_1" index="1" disallow="pedestrian" speed="13.89" length="102.49" shape="792.67,790.67 690.23,787.46"/>
        <lane id="-1153_2" index="2" disallow="pedestrian" speed="13.89" length="102.49" shape="792.77,787.48 690.33,784.27"/>
    </edge>
    <edge id="-1164" from="1163" to="895" priority="-1">
        <lane id="-1164_0" index="0" allow="pedestrian" speed="13.89" length="81.31" width="2.00" shape="592.19,495.10 637.31,562.74"/>
        <lane id="-1164_1" index="1" disallow="pedestrian" speed="13.89" length="81.31" shape="590.03,496.55 635.14,564.19"/>
        <lane id="-1164_2" index="2" disallow="pedestrian" speed="13.89" length="81.31" shape="587.37,498.32 632.48,565.96"/>
    </edge>
    <edge id="-1174" from="1173" to="895" priority="-1">
        <lane id="-1174_0" index="0" allow="pedestrian" speed="13.89" length="114.22" width="2.00" shape="749.24,611.21 639.98,577.91"/>
        <lane id="-1174_1" index="1" disallow="pedestrian" speed="13.89" length="114.22" shape="749.99,608.72 640.74,575.42"/>
    </edge>
    <edge id="-1224" from="1223" to="589" priority="-1">
        <lane id="-1224_0" index="0" allow="pedestrian" speed="13.89" length="130.56" width="2.00" shape="545.56,508.73 599.93,627.42"/>
        <lane id="-1224_1" index="1" disallow="pedestrian" speed="13.89" length="130.56" shape="543.19,509.81 597.57,628.51"/>
        <lane id="-1224_2" index="2" disallow="pedestrian" speed="13.89" length="130.56" shape="540.28,511.14 594.66,629.84"/>
    </edge>
    <edge id="-13" from="12" to="1" priority="-1">
        <lane id="-13_0" index="0" allow="pedestrian" speed="13.89" length="84.01" width="2.00" shape="160.33,294.08 224.77,347.98"/>
        <lane id="-13_1" index="1" disallow="pedestrian" speed="13.89" length="84.01" shape="158.66,296.07 223.10,349.98"/>
        <lane id="-13_2" index="2" disallow="pedestrian" speed="13.89" length="84.01" shape="156.61,298.53 221.05,352.43"/>
    </edge>
    <edge id="-1334" from="1163" to="102" priority="-1">
        <lane id="-1334_0" index="0" allow="pedestrian" speed="13.89" length="124.92" width="2.00" shape="570.80,491.82 468.63,419.95"/>
        <lane id="-1334_1" index="1" disallow="pedestrian" speed="13.89" length="124.92" shape="572.29,489.70 470.12,417.82"/>
        <lane id="-1334_2" index="2" disallow="pedestrian" speed="13.89" length="124.92" shape="574.13,487.08 471.96,415.20"/>
    </edge>
    <edge id="-1337" from="1045" to="1030" priority="-1">
        <lane id="-1337_0" index="0" allow="pedestrian" speed="13.89" length="69.16" width="2.00" shape="112.68,171.77 149.57,113.26"/>
        <lane id="-1337_1" index="1" disallow="pedestrian" speed="13.89" length="69.16" shape="114.88,173.15 151.76,114.64"/>
    </edge>
    <edge id="-1339" from="1338" to="1030" priority="-1">
        <lane id="-1339_0" index="0" allow="pedestrian" speed="13.89" length="84.20" width="2.00" shape="68.18,78.33 149.24,101.11"/>
        <lane id="-1339_1" index="1" disallow="pedestrian" speed="13.89" length="84.20" shape="67.47,80.83 148.53,103.62"/>
    </edge>
    <edge id="-1345" from="1344" to="1030" priority="-1">
        <lane id="-1345_0" index="0" allow="pedestrian" speed="13.89" length="99.20" width="2.00" shape="147.33,-1.21 163.54,96.66"/>
        <lane id="-1345_1" index="1" disallow="pedestrian" speed="13.89" length="99.20" shape="144.77,-0.78 160.97,97.08"/>
        <lane id="-1345_2" index="2" disallow="pedestrian" speed="13.89" length="99.20" shape="141.61,-0.26 157.82,97.61"/>
    </edge>
    <edge id="-1348" from="1347" to="1035" priority="-1">
        <lane id="-1348_0" index="0" allow="pedestrian" speed="13.89" length="61.53" width="2.00" shape="488.75,232.24 433.43,259.18"/>
        <lane id="-1348_1" index="1" disallow="pedestrian" speed="13.89" length="61.53" shape="487.61,229.91 432.29,256.84"/>
        <lane id="-1348_2" index="2" disallow="pedestrian" speed="13.89" length="61.53" shape="486.21,227.03 430.89,253.97"/>
    </edge>
    <edge id="-1362" from="1361" to="1035" priority="-1">
        <lane id="-1362_0" index="0" allow="pedestrian" speed="13.89" length="123.24" width="2.00" shape="503.33,364.38 426.01,268.41"/>
        <lane id="-1362_1" index="1" disallow="pedestrian" speed="13.89" length="123.24" shape="505.35,362.74 428.03,266.78"/>
    </edge>
    <edge id="-1369" from="1368" to="250" priority="-1">
        <lane id="-1369_0" index="0" allow="pedestrian" speed="13.89" length="94.26" width="2.00" shape="54.39,253.71 96.82,337.87"/>
        <lane id="-1369_1" index="1" disallow="pedestrian" speed="13.89" length="94.26" shape="52.07,254.88 94.50,339.04"/>
        <lane id="-1369_2" index="2" disallow="pedestrian" speed="13.89" length="94.26" shape="49.21,256.32 91.64,340.49"/>
    </edge>
    <edge id="-1376" from="1375" to="1152" priority="-1">
        <lane id="-1376_0" index="0" allow="pedestrian" speed="13.89" length="101.02" width="2.00" shape="912.91,816.21 813.91,796.10"/>
        <lane id="-1376_1" index="1" disallow="pedestrian" speed="13.89" length="101.02" shape="913.42,813.66 814.42,793.56"/>
        <lane id="-1376_2" index="2" disallow="pedestrian" speed="13.89" length="101.02" shape="914.06,810.53 815.06,790.42"/>
    </edge>
    <edge id="-1378" from="1377" to="1152" priority="-1">
        <lane id="-1378_0" index="0" allow="pedestrian" speed="13.89" length="96.34" width="2.00" shape="862.03,693.80 815.19,777.99"/>
        <lane id="-1378_1" index="1" disallow="pedestrian" speed="13.89" length="96.34" shape="859.75,692.53 812.92,776.72"/>
        <lane id="-1378_2" index="2" disallow="pedestrian" speed="13.89" length="96.34" shape="856.96,690.98 810.12,775.17"/>
    </edge>
    <edge id="-1386" from="1385" to="1152" priority="-1">
        <lane id="-1386_0" index="0" allow="pedestrian" speed="13.89" length="89.18" width="2.00" shape="805.12,888.97 796.15,800.25"/>
        <lane id="-1386_1" index="1" disallow="pedestrian" speed="13.89" length="89.18" shape="807.70,888.71 798.74,799.99"/>
        <lane id="-1386_2" index="2" disallow="pedestrian" speed="13.89" length="89.18" shape="810.89,888.39 801.93,799.67"/>
    </edge>
    <edge id="-139" from="138" to="100" priority="-1">
        <lane id="-139_0" index="0" allow="pedestrian" speed="13.89" length="56.67" width="2.00" shape="310.21,510.91 363.14,490.66"/>
        <lane id="-139_1" index="1" disallow="pedestrian" speed="13.89" length="56.67" shape="311.13,513.34 364.07,493.09"/>
        <lane id="-139_2" index="2" disallow="pedestrian" speed="13.89" length="56.67" shape="312.28,516.33 365.21,496.08"/>
    </edge>
    <edge id="-143" from="138" to="8" priority="-1">
        <lane id="-143_0" index="0" allow="pedestrian" speed="13.89" length="117.65" width="2.00" shape="291.80,516.25 200.20,442.42"/>
        <lane id="-143_1" index="1" disallow="pedestrian" speed="13.89" length="117.65" shape="293.43,514.23 201.83,440.39"/>
    </edge>
    <edge id="-1496" from="1495" to="1163" priority="-1">
        <lane id="-1496_0" index="0" allow="pedestrian" speed="13.89" length="85.34" width="2.00" shape="674.32,463.93 593.49,491.30"/>
        <lane id="-1496_1" index="1" disallow="pedestrian" speed="13.89" length="85.34" shape="673.49,461.47 592.65,488.83"/>
        <lane id="-1496_2" index="2" disallow="pedestrian" speed="13.89" length="85.34" shape="672.46,458.44 591.63,485.80"/>
    </edge>
    <edge id="-152" from="151" to="138" priority="-1">
        <lane id="-152_0" index="0" allow="pedestrian" speed="13.89" length="87.06" width="2.00" shape="351.10,608.31 304.42,534.82"/>
        <lane id="-152_1" index="1" disallow="pedestrian" speed="13.89" length="87.06" shape="353.29,606.91 306.61,533.43"/>
        <lane id="-152_2" index="2" disallow="pedestrian" speed="13.89" length="87.06" shape="356.00,605.20 309.32,531.71"/>
    </edge>
    <edge id="-169" from="168" to="2" priority="-1">
        <lane id="-169_0" index="0" allow="pedestrian" speed="13.89" length="56.26" width="2.00" shape="357.60,310.57 316.58,349.07"/>
        <lane id="-169_1" index="1" disallow="pedestrian" speed="13.89" length="56.26" shape="355.82,308.67 314.80,347.17"/>
    </edge>
    <edge id="-176" from="175" to="54" priority="-1">
        <lane id="-176_0" index="0" allow="pedestrian" speed="13.89" length="61.66" width="2.00" shape="180.41,257.39 240.34,271.90"/>
        <lane id="-176_1" index="1" disallow="pedestrian" speed="13.89" length="61.66" shape="179.80,259.91 239.73,274.43"/>
    </edge>
    <edge id="-186" from="185" to="168" priority="-1">
        <lane id="-186_0" index="0" allow="pedestrian" speed="13.89" length="74.74" width="2.00" shape="290.39,256.48 355.50,293.17"/>
        <lane id="-186_1" index="1" disallow="pedestrian" speed="13.89" length="74.74" shape="289.11,258.75 354.22,295.44"/>
    </edge>
    <edge id="-251" from="250" to="12" priority="-1">
        <lane id="-251_0" index="0" allow="pedestrian" speed="13.89" length="55.37" width="2.00" shape="100.71,338.42 138.34,297.80"/>
        <lane id="-251_1" index="1" disallow="pedestrian" speed="13.89" length="55.37" shape="102.62,340.19 140.25,299.57"/>
        <lane id="-251_2" index="2" disallow="pedestrian" speed="13.89" length="55.37" shape="104.96,342.36 142.59,301.74"/>
    </edge>
    <edge id="-256" from="255" to="151" priority="-1">
        <lane id="-256_0" index="0" allow="pedestrian" speed="13.89" length="112.01" width="2.00" shape="360.77,735.37 356.68,623.44"/>
        <lane id="-256_1" index="1" disallow="pedestrian" speed="13.89" length="112.01" shape="363.37,735.28 359.27,623.34"/>
        <lane id="-256_2" index="2" disallow="pedestrian" speed="13.89" length="112.01" shape="366.57,735.16 362.47,623.22"/>
    </edge>
    <edge id="-263" from="250" to="8" priority="-1">
        <lane id="-263_0" index="0" allow="pedestrian" speed="13.89" length="107.16" width="2.00" shape="105.35,355.46 188.91,422.55"/>
        <lane id="-263_1" index="1" disallow="pedestrian" speed="13.89" length="107.16" shape="103.72,357.49 187.28,424.58"/>
    </edge>
    <edge id="-269" from="268" to="255" priority="-1">
        <lane id="-269_0" index="0" allow="pedestrian" speed="13.89" length="111.80" width="2.00" shape="246.70,725.19 357.74,738.17"/>
        <lane id="-269_1" index="1" disallow="pedestrian" speed="13.89" length="111.80" shape="246.40,727.77 357.44,740.75"/>
        <lane id="-269_2" index="2" disallow="pedestrian" speed="13.89" length="111.80" shape="246.02,730.95 357.07,743.93"/>
    </edge>
    <edge id="-273" from="272" to="255" priority="-1">
        <lane id="-273_0" index="0" allow="pedestrian" speed="13.89" length="102.15" width="2.00" shape="459.43,811.93 374.21,755.63"/>
        <lane id="-273_1" index="1" disallow="pedestrian" speed="13.89" length="102.15" shape="460.87,809.76 375.64,753.46"/>
    </edge>
    <edge id="-281" from="280" to="255" priority="-1">
        <lane id="-281_0" index="0" allow="pedestrian" speed="13.89" length="113.46" width="2.00" shape="333.38,866.88 358.84,756.32"/>
        <lane id="-281_1" index="1" disallow="pedestrian" speed="13.89" length="113.46" shape="335.91,867.47 361.37,756.90"/>
        <lane id="-281_2" index="2" disallow="pedestrian" speed="13.89" length="113.46" shape="339.03,868.18 364.49,757.62"/>
    </edge>
    <edge id="-293" from="292" to="268" priority="-1">
        <lane id="-293_0" index="0" allow="pedestrian" speed="13.89" length="66.59" width="2.00" shape="163.42,715.29 229.16,725.97"/>
        <lane id="-293_1" index="1" disallow="pedestrian" speed="13.89" length="66.59" shape="163.01,717.86 228.74,728.54"/>
    </edge>
    <edge id="-299" from="298" to="268" priority="-1">
        <lane id="-299_0" index="0" allow="pedestrian" speed="13.89" length="83.88" width="2.00" shape="234.53,638.56 243.60,721.95"/>
        <lane id="-299_1" index="1" disallow="pedestrian" speed="13.89" length="83.88" shape="231.95,638.84 241.02,722.23"/>
        <lane id="-299_2" index="2" disallow="pedestrian" speed="13.89" length="83.88" shape="228.77,639.19 237.84,722.58"/>
    </edge>
    <edge id="-3" from="2" to="1" priority="-1">
        <lane id="-3_0" index="0" allow="pedestrian" speed="13.89" length="58.19" width="2.00" shape="300.47,362.91 242.51,368.03"/>
        <lane id="-3_1" index="1" disallow="pedestrian" speed="13.89" length="58.19" shape="300.24,360.32 242.28,365.44"/>
        <lane id="-3_2" index="2" disallow="pedestrian" speed="13.89" length="58.19" shape="299.96,357.13 242.00,362.26"/>
    </edge>
    <edge id="-305" from="304" to="272" priority="-1">
        <lane id="-305_0" index="0" allow="pedestrian" speed="13.89" length="91.70" width="2.00" shape="569.33,857.12 482.78,826.81"/>
        <lane id="-305_1" index="1" disallow="pedestrian" speed="13.89" length="91.70" shape="570.19,854.67 483.64,824.35"/>
        <lane id="-305_2" index="2" disallow="pedestrian" speed="13.89" length="91.70" shape="571.24,851.65 484.70,821.33"/>
    </edge>
    <edge id="-307" from="306" to="272" priority="-1">
        <lane id="-307_0" index="0" allow="pedestrian" speed="13.89" length="74.35" width="2.00" shape="501.14,735.68 479.02,806.67"/>
        <lane id="-307_1" index="1" disallow="pedestrian" speed="13.89" length="74.35" shape="498.66,734.91 476.54,805.89"/>
    </edge>
    <edge id="-311" from="310" to="280" priority="-1">
        <lane id="-311_0" index="0" allow="pedestrian" speed="13.89" length="56.80" width="2.00" shape="375.65,935.71 341.63,890.22"/>
        <lane id="-311_1" index="1" disallow="pedestrian" speed="13.89" length="56.80" shape="377.73,934.15 343.71,888.66"/>
    </edge>
    <edge id="-313" from="312" to="280" priority="-1">
        <lane id="-313_0" index="0" allow="pedestrian" speed="13.89" length="71.88" width="2.00" shape="257.00,871.95 328.85,874.19"/>
        <lane id="-313_1" index="1" disallow="pedestrian" speed="13.89" length="71.88" shape="256.92,874.55 328.77,876.79"/>
    </edge>
    <edge id="-355" from="354" to="280" priority="-1">
        <lane id="-355_0" index="0" allow="pedestrian" speed="13.89" length="102.16" width="2.00" shape="451.53,855.63 352.23,879.63"/>
        <lane id="-355_1" index="1" disallow="pedestrian" speed="13.89" length="102.16" shape="450.92,853.11 351.62,877.10"/>
    </edge>
    <edge id="-367" from="151" to="298" priority="-1">
        <lane id="-367_0" index="0" allow="pedestrian" speed="13.89" length="114.13" width="2.00" shape="350.35,620.09 236.87,632.34"/>
        <lane id="-367_1" index="1" disallow="pedestrian" speed="13.89" length="114.13" shape="350.07,617.51 236.60,629.75"/>
    </edge>
    <edge id="-373" from="372" to="306" priority="-1">
        <lane id="-373_0" index="0" allow="pedestrian" speed="13.89" length="96.51" width="2.00" shape="594.27,684.83 508.79,729.63"/>
        <lane id="-373_1" index="1" disallow="pedestrian" speed="13.89" length="96.51" shape="593.06,682.52 507.58,727.33"/>
    </edge>
    <edge id="-391" from="390" to="306" priority="-1">
        <lane id="-391_0" index="0" allow="pedestrian" speed="13.89" length="61.60" width="2.00" shape="485.54,657.74 499.73,717.69"/>
        <lane id="-391_1" index="1" disallow="pedestrian" speed="13.89" length="61.60" shape="483.01,658.34 497.20,718.28"/>
    </edge>
    <edge id="-497" from="496" to="312" priority="-1">
        <lane id="-497_0" index="0" allow="pedestrian" speed="13.89" length="57.74" width="2.00" shape="183.48,912.89 230.73,879.72"/>
        <lane id="-497_1" index="1" disallow="pedestrian" speed="13.89" length="57.74" shape="184.97,915.02 232.23,881.85"/>
    </edge>
    <edge id="-499" from="498" to="312" priority="-1">
        <lane id="-499_0" index="0" allow="pedestrian" speed="13.89" length="73.87" width="2.00" shape="266.82,959.71 241.24,890.41"/>
        <lane id="-499_1" index="1" disallow="pedestrian" speed="13.89" length="73.87" shape="269.26,958.81 243.68,889.51"/>
        <lane id="-499_2" index="2" disallow="pedestrian" speed="13.89" length="73.87" shape="272.26,957.70 246.68,888.40"/>
    </edge>
    <edge id="-541" from="540" to="312" priority="-1">
        <lane id="-541_0" index="0" allow="pedestrian" speed="13.89" length="70.13" width="2.00" shape="186.51,820.28 239.37,866.38"/>
        <lane id="-541_1" index="1" disallow="pedestrian" speed="13.89" length="70.13" shape="184.80,822.24 237.66,868.34"/>
    </edge>
    <edge id="-55" from="54" to="1" priority="-1">
        <lane id="-55_0" index="0" allow="pedestrian" speed="13.89" length="64.46" width="2.00" shape="251.92,285.64 239.69,348.92"/>
        <lane id="-55_1" index="1" disallow="pedestrian" speed="13.89" length="64.46" shape="249.37,285.15 237.14,348.43"/>
        <lane id="-55_2" index="2" disallow="pedestrian" speed="13.89" length="64.46" shape="246.22,284.54 234.00,347.82"/>
    </edge>
    <edge id="-554" from="553" to="151" priority="-1">
        <lane id="-554_0" index="0" allow="pedestrian" speed="13.89" length="81.88" width="2.00" shape="444.41,576.40 373.50,617.34"/>
        <lane id="-554_1" index="1" disallow="pedestrian" speed="13.89" length="81.88" shape="443.11,574.15 372.20,615.09"/>
        <lane id="-554_2" index="2" disallow="pedestrian" speed="13.89" length="81.88" shape="441.51,571.38 370.60,612.31"/>
    </edge>
    <edge id="-567" from="566" to="292" priority="-1">
        <lane id="-567_0" index="0" allow="pedestrian" speed="13.89" length="89.39" width="2.00" shape="67.74,677.88 150.28,712.20"/>
        <lane id="-567_1" index="1" disallow="pedestrian" speed="13.89" length="89.39" shape="66.74,680.28 149.28,714.60"/>
    </edge>
    <edge id="-572" from="553" to="390" priority="-1">
        <lane id="-572_0" index="0" allow="pedestrian" speed="13.89" length="73.05" width="2.00" shape="459.25,574.30 481.72,643.80"/>
        <lane id="-572_1" index="1" disallow="pedestrian" speed="13.89" length="73.05" shape="456.77,575.10 479.24,644.60"/>
    </edge>
    <edge id="-590" from="589" to="390" priority="-1">
        <lane id="-590_0" index="0" allow="pedestrian" speed="13.89" length="100.87" width="2.00" shape="588.28,644.05 487.94,654.37"/>
        <lane id="-590_1" index="1" disallow="pedestrian" speed="13.89" length="100.87" shape="588.02,641.46 487.68,651.78"/>
    </edge>
    <edge id="-591" from="498" to="310" priority="-1">
        <lane id="-591_0" index="0" allow="pedestrian" speed="13.89" length="91.46" width="2.00" shape="284.49,956.71 374.27,939.27"/>
        <lane id="-591_1" index="1" disallow="pedestrian" speed="13.89" length="91.46" shape="284.99,959.27 374.77,941.83"/>
        <lane id="-591_2" index="2" disallow="pedestrian" speed="13.89" length="91.46" shape="285.60,962.41 375.38,944.97"/>
    </edge>
    <edge id="-597" from="596" to="498" priority="-1">
        <lane id="-597_0" index="0" allow="pedestrian" speed="13.89" length="83.88" width="2.00" shape="205.73,1035.56 261.09,972.54"/>
        <lane id="-597_1" index="1" disallow="pedestrian" speed="13.89" length="83.88" shape="207.68,1037.27 263.04,974.26"/>
        <lane id="-597_2" index="2" disallow="pedestrian" speed="13.89" length="83.88" shape="210.09,1039.38 265.45,976.37"/>
    </edge>
    <edge id="-599" from="598" to="498" priority="-1">
        <lane id="-599_0" index="0" allow="pedestrian" speed="13.89" length="118.20" width="2.00" shape="320.59,1092.39 275.96,982.94"/>
        <lane id="-599_1" index="1" disallow="pedestrian" speed="13.89" length="118.20" shape="323.00,1091.41 278.37,981.96"/>
        <lane id="-599_2" index="2" disallow="pedestrian" speed="13.89" length="118.20" shape="325.96,1090.20 281.33,980.75"/>
    </edge>
    <edge id="-600" from="292" to="540" priority="-1">
        <lane id="-600_0" index="0" allow="pedestrian" speed="13.89" length="90.55" width="2.00" shape="159.48,726.44 182.31,814.07"/>
        <lane id="-600_1" index="1" disallow="pedestrian" speed="13.89" length="90.55" shape="156.96,727.09 179.79,814.72"/>
    </edge>
    <edge id="-602" from="601" to="540" priority="-1">
        <lane id="-602_0" index="0" allow="pedestrian" speed="13.89" length="53.99" width="2.00" shape="129.44,858.80 169.66,822.79"/>
        <lane id="-602_1" index="1" disallow="pedestrian" speed="13.89" length="53.99" shape="131.17,860.74 171.39,824.73"/>
    </edge>
    <edge id="-705" from="100" to="553" priority="-1">
        <lane id="-705_0" index="0" allow="pedestrian" speed="13.89" length="87.70" width="2.00" shape="380.35,497.59 447.05,554.53"/>
        <lane id="-705_1" index="1" disallow="pedestrian" speed="13.89" length="87.70" shape="378.66,499.57 445.36,556.51"/>
    </edge>
    <edge id="-717" from="716" to="185" priority="-1">
        <lane id="-717_0" index="0" allow="pedestrian" speed="13.89" length="77.65" width="2.00" shape="254.47,183.92 288.02,253.95"/>
        <lane id="-717_1" index="1" disallow="pedestrian" speed="13.89" length="77.65" shape="252.13,185.05 285.68,255.08"/>
        <lane id="-717_2" index="2" disallow="pedestrian" speed="13.89" length="77.65" shape="249.24,186.43 282.79,256.46"/>
    </edge>
    <edge id="-723" from="716" to="175" priority="-1">
        <lane id="-723_0" index="0" allow="pedestrian" speed="13.89" length="86.37" width="2.00" shape="237.27,189.76 179.31,253.79"/>
        <lane id="-723_1" index="1" disallow="pedestrian" speed="13.89" length="86.37" shape="235.35,188.01 177.38,252.05"/>
    </edge>
    <edge id="-846" from="845" to="298" priority="-1">
        <lane id="-846_0" index="0" allow="pedestrian" speed="13.89" length="63.15" width="2.00" shape="147.74,626.26 210.79,622.73"/>
        <lane id="-846_1" index="1" disallow="pedestrian" speed="13.89" length="63.15" shape="147.88,628.86 210.93,625.32"/>
        <lane id="-846_2" index="2" disallow="pedestrian" speed="13.89" length="63.15" shape="148.06,632.05 211.11,628.52"/>
    </edge>
    <edge id="-880" from="879" to="298" priority="-1">
        <lane id="-880_0" index="0" allow="pedestrian" speed="13.89" length="71.88" width="2.00" shape="193.17,548.64 225.89,612.64"/>
        <lane id="-880_1" index="1" disallow="pedestrian" speed="13.89" length="71.88" shape="190.85,549.83 223.57,613.83"/>
        <lane id="-880_2" index="2" disallow="pedestrian" speed="13.89" length="71.88" shape="188.00,551.28 220.72,615.28"/>
    </edge>
    <edge id="-884" from="883" to="304" priority="-1">
        <lane id="-884_0" index="0" allow="pedestrian" speed="13.89" length="112.21" width="2.00" shape="678.63,792.21 584.00,852.52"/>
        <lane id="-884_1" index="1" disallow="pedestrian" speed="13.89" length="112.21" shape="677.23,790.02 582.61,850.33"/>
    </edge>
    <edge id="-886" from="883" to="372" priority="-1">
        <lane id="-886_0" index="0" allow="pedestrian" speed="13.89" length="119.47" width="2.00" shape="673.06,778.33 597.78,685.55"/>
        <lane id="-886_1" index="1" disallow="pedestrian" speed="13.89" length="119.47" shape="675.08,776.69 599.80,683.91"/>
        <lane id="-886_2" index="2" disallow="pedestrian" speed="13.89" length="119.47" shape="677.56,774.67 602.29,681.90"/>
    </edge>
    <edge id="-896" from="895" to="372" priority="-1">
        <lane id="-896_0" index="0" allow="pedestrian" speed="13.89" length="98.54" width="2.00" shape="636.30,579.83 605.83,673.54"/>
        <lane id="-896_1" index="1" disallow="pedestrian" speed="13.89" length="98.54" shape="633.83,579.02 603.35,672.73"/>
    </edge>
    <edge id="-9" from="8" to="1" priority="-1">
        <lane id="-9_0" index="0" allow="pedestrian" speed="13.89" length="61.42" width="2.00" shape="192.86,421.65 219.33,366.24"/>
        <lane id="-9_1" index="1" disallow="pedestrian" speed="13.89" length="61.42" shape="195.20,422.77 221.68,367.36"/>
        <lane id="-9_2" index="2" disallow="pedestrian" speed="13.89" length="61.42" shape="198.09,424.15 224.56,368.74"/>
    </edge>
    <edge id="-95" from="94" to="2" priority="-1">
        <lane id="-95_0" index="0" allow="pedestrian" speed="13.89" length="78.67" width="2.00" shape="383.50,397.79 311.35,366.45"/>
        <lane id="-95_1" index="1" disallow="pedestrian" speed="13.89" length="78.67" shape="384.54,395.41 312.38,364.07"/>
        <lane id="-95_2" index="2" disallow="pedestrian" speed="13.89" length="78.67" shape="385.81,392.47 313.66,361.13"/>
    </edge>
    <edge id="1004" from="601" to="1003" priority="-1">
        <lane id="1004_0" index="0" allow="pedestrian" speed="13.89" length="98.41" width="2.00" shape="125.52,884.58 81.08,972.38"/>
        <lane id="1004_1" index="1" disallow="pedestrian" speed="13.89" length="98.41" shape="123.20,883.41 78.76,971.21"/>
        <lane id="1004_2" index="2" disallow="pedestrian" speed="13.89" length="98.41" shape="120.35,881.96 75.91,969.76"/>
    </edge>
    <edge id="101" from="94" to="100" priority="-1">
        <lane id="101_0" index="0" allow="pedestrian" speed="13.89" length="87.11" width="2.00" shape="396.44,405.71 376.80,490.57"/>
        <lane id="101_1" index="1" disallow="pedestrian" speed="13.89" length="87.11" shape="393.91,405.12 374.26,489.98"/>
    </edge>
    <edge id="1012" from="601" to="1011" priority="-1">
        <lane id="1012_0" index="0" allow="pedestrian" speed="13.89" length="110.70" width="2.00" shape="110.36,874.59 -0.27,870.60"/>
        <lane id="1012_1" index="1" disallow="pedestrian" speed="13.89" length="110.70" shape="110.46,871.99 -0.17,868.00"/>
        <lane id="1012_2" index="2" disallow="pedestrian" speed="13.89" length="110.70" shape="110.57,868.79 -0.06,864.80"/>
    </edge>
    <edge id="1029" from="716" to="1028" priority="-1">
        <lane id="1029_0" index="0" allow="pedestrian" speed="13.89" length="76.95" width="2.00" shape="250.70,168.90 320.32,136.14"/>
        <lane id="1029_1" index="1" disallow="pedestrian" speed="13.89" length="76.95" shape="251.80,171.25 321.43,138.49"/>
    </edge>
    <edge id="103" from="94" to="102" priority="-1">
        <lane id="103_0" index="0" allow="pedestrian" speed="13.89" length="70.17" width="2.00" shape="402.74,392.19 470.98,408.51"/>
        <lane id="103_1" index="1" disallow="pedestrian" speed="13.89" length="70.17" shape="402.13,394.72 470.38,411.04"/>
    </edge>
    <edge id="1031" from="716" to="1030" priority="-1">
        <lane id="1031_0" index="0" allow="pedestrian" speed="13.89" length="90.24" width="2.00" shape="232.08,173.66 162.08,116.72"/>
        <lane id="1031_1" index="1" disallow="pedestrian" speed="13.89" length="90.24" shape="233.72,171.65 163.72,114.70"/>
    </edge>
    <edge id="1036" from="168" to="1035" priority="-1">
        <lane id="1036_0" index="0" allow="pedestrian" speed="13.89" length="64.32" width="2.00" shape="360.12,293.00 411.85,254.78"/>
        <lane id="1036_1" index="1" disallow="pedestrian" speed="13.89" length="64.32" shape="361.66,295.09 413.40,256.87"/>
        <lane id="1036_2" index="2" disallow="pedestrian" speed="13.89" length="64.32" shape="363.56,297.67 415.30,259.44"/>
    </edge>
    <edge id="1046" from="12" to="1045" priority="-1">
        <lane id="1046_0" index="0" allow="pedestrian" speed="13.89" length="113.18" width="2.00" shape="143.89,287.94 111.63,179.46"/>
        <lane id="1046_1" index="1" disallow="pedestrian" speed="13.89" length="113.18" shape="146.38,287.20 114.12,178.72"/>
    </edge>
    <edge id="1153" from="883" to="1152" priority="-1">
        <lane id="1153_0" index="0" allow="pedestrian" speed="13.89" length="102.49" width="2.00" shape="690.51,778.47 792.95,781.68"/>
        <lane id="1153_1" index="1" disallow="pedestrian" speed="13.89" length="102.49" shape="690.43,781.07 792.87,784.28"/>
    </edge>
    <edge id="1164" from="895" to="1163" priority="-1">
        <lane id="1164_0" index="0" allow="pedestrian" speed="13.89" length="81.31" width="2.00" shape="625.00,570.96 579.88,503.32"/>
        <lane id="1164_1" index="1" disallow="pedestrian" speed="13.89" length="81.31" shape="627.16,569.51 582.04,501.87"/>
        <lane id="1164_2" index="2" disallow="pedestrian" speed="13.89" length="81.31" shape="629.82,567.74 584.70,500.10"/>
    </edge>
    <edge id="1174" from="895" to="1173" priority="-1">
        <lane id="1174_0" index="0" allow="pedestrian" speed="13.89" length="114.22" width="2.00" shape="643.36,566.81 752.62,600.11"/>
        <lane id="1174_1" index="1" disallow="pedestrian" speed="13.89" length="114.22" shape="642.60,569.30 751.86,602.60"/>
        <lane id="1174_2" index="2" disallow="pedestrian" speed="13.89" length="114.22" shape="641.67,572.36 750.93,605.66"/>
    </edge>
    <edge id="1224" from="589" to="1223" priority="-1">
        <lane id="1224_0" index="0" allow="pedestrian" speed="13.89" length="130.56" width="2.00" shape="589.39,632.25 535.01,513.56"/>
        <lane id="1224_1" index="1" disallow="pedestrian" speed="13.89" length="130.56" shape="591.75,631.17 537.38,512.48"/>
    </edge>
    <edge id="13" from="1" to="12" priority="-1">
        <lane id="13_0" index="0" allow="pedestrian" speed="13.89" length="84.01" width="2.00" shape="215.27,359.33 150.83,305.43"/>
        <lane id="13_1" index="1" disallow="pedestrian" speed="13.89" length="84.01" shape="216.94,357.34 152.50,303.44"/>
        <lane id="13_2" index="2" disallow="pedestrian" speed="13.89" length="84.01" shape="218.99,354.89 154.55,300.98"/>
    </edge>
    <edge id="1334" from="102" to="1163" priority="-1">
        <lane id="1334_0" index="0" allow="pedestrian" speed="13.89" length="124.92" width="2.00" shape="475.30,410.46 577.47,482.34"/>
        <lane id="1334_1" index="1" disallow="pedestrian" speed="13.89" length="124.92" shape="473.81,412.59 575.98,484.46"/>
    </edge>
    <edge id="1337" from="1030" to="1045" priority="-1">
        <lane id="1337_0" index="0" allow="pedestrian" speed="13.89" length="69.16" width="2.00" shape="156.67,117.74 119.79,176.24"/>
        <lane id="1337_1" index="1" disallow="pedestrian" speed="13.89" length="69.16" shape="154.47,116.35 117.59,174.86"/>
    </edge>
    <edge id="1339" from="1030" to="1338" priority="-1">
        <lane id="1339_0" index="0" allow="pedestrian" speed="13.89" length="84.20" width="2.00" shape="146.96,109.20 65.90,86.41"/>
        <lane id="1339_1" index="1" disallow="pedestrian" speed="13.89" length="84.20" shape="147.67,106.70 66.61,83.91"/>
    </edge>
    <edge id="1345" from="1030" to="1344" priority="-1">
        <lane id="1345_0" index="0" allow="pedestrian" speed="13.89" length="99.20" width="2.00" shape="152.09,98.55 135.89,0.69"/>
        <lane id="1345_1" index="1" disallow="pedestrian" speed="13.89" length="99.20" shape="154.66,98.13 138.45,0.26"/>
    </edge>
    <edge id="1348" from="1035" to="1347" priority="-1">
        <lane id="1348_0" index="0" allow="pedestrian" speed="13.89" length="61.53" width="2.00" shape="428.35,248.75 483.67,221.81"/>
        <lane id="1348_1" index="1" disallow="pedestrian" speed="13.89" length="61.53" shape="429.49,251.09 484.81,224.15"/>
    </edge>
    <edge id="1362" from="1035" to="1361" priority="-1">
        <lane id="1362_0" index="0" allow="pedestrian" speed="13.89" length="123.24" width="2.00" shape="432.55,263.14 509.87,359.10"/>
        <lane id="1362_1" index="1" disallow="pedestrian" speed="13.89" length="123.24" shape="430.52,264.77 507.85,360.74"/>
    </edge>
    <edge id="1369" from="250" to="1368" priority="-1">
        <lane id="1369_0" index="0" allow="pedestrian" speed="13.89" length="94.26" width="2.00" shape="86.46,343.10 44.03,258.93"/>
        <lane id="1369_1" index="1" disallow="pedestrian" speed="13.89" length="94.26" shape="88.79,341.93 46.35,257.76"/>
    </edge>
    <edge id="1376" from="1152" to="1375" priority="-1">
        <lane id="1376_0" index="0" allow="pedestrian" speed="13.89" length="101.02" width="2.00" shape="816.85,781.60 915.85,801.71"/>
        <lane id="1376_1" index="1" disallow="pedestrian" speed="13.89" length="101.02" shape="816.33,784.15 915.34,804.26"/>
        <lane id="1376_2" index="2" disallow="pedestrian" speed="13.89" length="101.02" shape="815.70,787.28 914.70,807.39"/>
    </edge>
    <edge id="1378" from="1152" to="1377" priority="-1">
        <lane id="1378_0" index="0" allow="pedestrian" speed="13.89" length="96.34" width="2.00" shape="802.26,770.79 849.09,686.60"/>
        <lane id="1378_1" index="1" disallow="pedestrian" speed="13.89" length="96.34" shape="804.53,772.06 851.37,687.87"/>
        <lane id="1378_2" index="2" disallow="pedestrian" speed="13.89" length="96.34" shape="807.32,773.61 854.16,689.42"/>
    </edge>
    <edge id="1386" from="1152" to="1385" priority="-1">
        <lane id="1386_0" index="0" allow="pedestrian" speed="13.89" length="89.18" width="2.00" shape="810.88,798.76 819.84,887.49"/>
        <lane id="1386_1" index="1" disallow="pedestrian" speed="13.89" length="89.18" shape="808.29,799.02 817.26,887.75"/>
        <lane id="1386_2" index="2" disallow="pedestrian" speed="13.89" length="89.18" shape="805.11,799.35 814.07,888.07"/>
    </edge>
    <edge id="139" from="100" to="138" priority="-1">
        <lane id="139_0" index="0" allow="pedestrian" speed="13.89" length="56.67" width="2.00" shape="368.43,504.48 315.49,524.73"/>
        <lane id="139_1" index="1" disallow="pedestrian" speed="13.89" length="56.67" shape="367.50,502.06 314.56,522.30"/>
        <lane id="139_2" index="2" disallow="pedestrian" speed="13.89" length="56.67" shape="366.36,499.07 313.42,519.31"/>
    </edge>
    <edge id="143" from="8" to="138" priority="-1">
        <lane id="143_0" index="0" allow="pedestrian" speed="13.89" length="117.65" width="2.00" shape="205.47,435.88 297.07,509.71"/>
        <lane id="143_1" index="1" disallow="pedestrian" speed="13.89" length="117.65" shape="203.84,437.90 295.44,511.74"/>
    </edge>
    <edge id="1496" from="1163" to="1495" priority="-1">
        <lane id="1496_0" index="0" allow="pedestrian" speed="13.89" length="85.34" width="2.00" shape="589.77,480.31 670.60,452.94"/>
        <lane id="1496_1" index="1" disallow="pedestrian" speed="13.89" length="85.34" shape="590.60,482.77 671.44,455.40"/>
    </edge>
    <edge id="152" from="138" to="151" priority="-1">
        <lane id="152_0" index="0" allow="pedestrian" speed="13.89" length="87.06" width="2.00" shape="314.21,528.60 360.89,602.09"/>
        <lane id="152_1" index="1" disallow="pedestrian" speed="13.89" length="87.06" shape="312.02,530.00 358.70,603.48"/>
    </edge>
    <edge id="169" from="2" to="168" priority="-1">
        <lane id="169_0" index="0" allow="pedestrian" speed="13.89" length="56.26" width="2.00" shape="310.83,342.94 351.85,304.44"/>
        <lane id="169_1" index="1" disallow="pedestrian" speed="13.89" length="56.26" shape="312.61,344.84 353.63,306.34"/>
    </edge>
    <edge id="176" from="54" to="175" priority="-1">
        <lane id="176_0" index="0" allow="pedestrian" speed="13.89" length="61.66" width="2.00" shape="238.36,280.07 178.44,265.55"/>
        <lane id="176_1" index="1" disallow="pedestrian" speed="13.89" length="61.66" shape="238.97,277.54 179.05,263.02"/>
    </edge>
    <edge id="186" from="168" to="185" priority="-1">
        <lane id="186_0" index="0" allow="pedestrian" speed="13.89" length="74.74" width="2.00" shape="351.38,300.49 286.26,263.80"/>
        <lane id="186_1" index="1" disallow="pedestrian" speed="13.89" length="74.74" shape="352.65,298.23 287.54,261.53"/>
    </edge>
    <edge id="251" from="12" to="250" priority="-1">
        <lane id="251_0" index="0" allow="pedestrian" speed="13.89" length="55.37" width="2.00" shape="146.85,305.68 109.22,346.31"/>
        <lane id="251_1" index="1" disallow="pedestrian" speed="13.89" length="55.37" shape="144.94,303.92 107.31,344.54"/>
    </edge>
    <edge id="256" from="151" to="255" priority="-1">
        <lane id="256_0" index="0" allow="pedestrian" speed="13.89" length="112.01" width="2.00" shape="368.27,623.01 372.37,734.95"/>
        <lane id="256_1" index="1" disallow="pedestrian" speed="13.89" length="112.01" shape="365.67,623.11 369.77,735.05"/>
    </edge>
    <edge id="263" from="8" to="250" priority="-1">
        <lane id="263_0" index="0" allow="pedestrian" speed="13.89" length="107.16" width="2.00" shape="181.65,431.60 98.09,364.51"/>
        <lane id="263_1" index="1" disallow="pedestrian" speed="13.89" length="107.16" shape="183.27,429.57 99.71,362.48"/>
        <lane id="263_2" index="2" disallow="pedestrian" speed="13.89" length="107.16" shape="185.28,427.08 101.72,359.98"/>
    </edge>
    <edge id="269" from="255" to="268" priority="-1">
        <lane id="269_0" index="0" allow="pedestrian" speed="13.89" length="111.80" width="2.00" shape="356.03,752.87 244.98,739.89"/>
        <lane id="269_1" index="1" disallow="pedestrian" speed="13.89" length="111.80" shape="356.33,750.29 245.28,737.31"/>
        <lane id="269_2" index="2" disallow="pedestrian" speed="13.89" length="111.80" shape="356.70,747.11 245.65,734.13"/>
    </edge>
    <edge id="273" from="255" to="272" priority="-1">
        <lane id="273_0" index="0" allow="pedestrian" speed="13.89" length="102.15" width="2.00" shape="378.84,748.62 464.06,804.92"/>
        <lane id="273_1" index="1" disallow="pedestrian" speed="13.89" length="102.15" shape="377.40,750.79 462.63,807.09"/>
    </edge>
    <edge id="281" from="255" to="280" priority="-1">
        <lane id="281_0" index="0" allow="pedestrian" speed="13.89" length="113.46" width="2.00" shape="370.14,758.92 344.68,869.49"/>
        <lane id="281_1" index="1" disallow="pedestrian" speed="13.89" length="113.46" shape="367.61,758.34 342.15,868.90"/>
    </edge>
    <edge id="293" from="268" to="292" priority="-1">
        <lane id="293_0" index="0" allow="pedestrian" speed="13.89" length="66.59" width="2.00" shape="227.81,734.26 162.08,723.59"/>
        <lane id="293_1" index="1" disallow="pedestrian" speed="13.89" length="66.59" shape="228.23,731.69 162.50,721.02"/>
    </edge>
    <edge id="299" from="268" to="298" priority="-1">
        <lane id="299_0" index="0" allow="pedestrian" speed="13.89" length="83.88" width="2.00" shape="232.07,723.21 223.00,639.81"/>
        <lane id="299_1" index="1" disallow="pedestrian" speed="13.89" length="83.88" shape="234.65,722.92 225.59,639.53"/>
    </edge>
    <edge id="3" from="1" to="2" priority="-1">
        <lane id="3_0" index="0" allow="pedestrian" speed="13.89" length="58.19" width="2.00" shape="241.49,356.48 299.45,351.35"/>
        <lane id="3_1" index="1" disallow="pedestrian" speed="13.89" length="58.19" shape="241.72,359.07 299.68,353.94"/>
    </edge>
    <edge id="305" from="272" to="304" priority="-1">
        <lane id="305_0" index="0" allow="pedestrian" speed="13.89" length="91.70" width="2.00" shape="487.68,812.84 574.22,843.15"/>
        <lane id="305_1" index="1" disallow="pedestrian" speed="13.89" length="91.70" shape="486.82,815.29 573.36,845.61"/>
        <lane id="305_2" index="2" disallow="pedestrian" speed="13.89" length="91.70" shape="485.76,818.31 572.30,848.63"/>
    </edge>
    <edge id="307" from="272" to="306" priority="-1">
        <lane id="307_0" index="0" allow="pedestrian" speed="13.89" length="74.35" width="2.00" shape="467.95,803.22 490.07,732.23"/>
        <lane id="307_1" index="1" disallow="pedestrian" speed="13.89" length="74.35" shape="470.43,803.99 492.55,733.01"/>
        <lane id="307_2" index="2" disallow="pedestrian" speed="13.89" length="74.35" shape="473.48,804.94 495.60,733.96"/>
    </edge>
    <edge id="311" from="280" to="310" priority="-1">
        <lane id="311_0" index="0" allow="pedestrian" speed="13.89" length="56.80" width="2.00" shape="350.92,883.27 384.94,928.76"/>
        <lane id="311_1" index="1" disallow="pedestrian" speed="13.89" length="56.80" shape="348.84,884.83 382.85,930.32"/>
        <lane id="311_2" index="2" disallow="pedestrian" speed="13.89" length="56.80" shape="346.27,886.75 380.29,932.24"/>
    </edge>
    <edge id="313" from="280" to="312" priority="-1">
        <lane id="313_0" index="0" allow="pedestrian" speed="13.89" length="71.88" width="2.00" shape="328.59,882.59 256.74,880.35"/>
        <lane id="313_1" index="1" disallow="pedestrian" speed="13.89" length="71.88" shape="328.67,879.99 256.82,877.75"/>
    </edge>
    <edge id="355" from="280" to="354" priority="-1">
        <lane id="355_0" index="0" allow="pedestrian" speed="13.89" length="102.16" width="2.00" shape="350.26,871.47 449.55,847.47"/>
        <lane id="355_1" index="1" disallow="pedestrian" speed="13.89" length="102.16" shape="350.87,873.99 450.16,849.99"/>
    </edge>
    <edge id="367" from="298" to="151" priority="-1">
        <lane id="367_0" index="0" allow="pedestrian" speed="13.89" length="114.13" width="2.00" shape="235.97,623.99 349.45,611.74"/>
        <lane id="367_1" index="1" disallow="pedestrian" speed="13.89" length="114.13" shape="236.25,626.57 349.73,614.32"/>
    </edge>
    <edge id="373" from="306" to="372" priority="-1">
        <lane id="373_0" index="0" allow="pedestrian" speed="13.89" length="96.51" width="2.00" shape="503.40,719.36 588.88,674.55"/>
        <lane id="373_1" index="1" disallow="pedestrian" speed="13.89" length="96.51" shape="504.61,721.66 590.09,676.86"/>
        <lane id="373_2" index="2" disallow="pedestrian" speed="13.89" length="96.51" shape="506.09,724.50 591.58,679.69"/>
    </edge>
    <edge id="391" from="306" to="390" priority="-1">
        <lane id="391_0" index="0" allow="pedestrian" speed="13.89" length="61.60" width="2.00" shape="488.44,720.36 474.25,660.42"/>
        <lane id="391_1" index="1" disallow="pedestrian" speed="13.89" length="61.60" shape="490.97,719.76 476.78,659.82"/>
        <lane id="391_2" index="2" disallow="pedestrian" speed="13.89" length="61.60" shape="494.09,719.02 479.90,659.08"/>
    </edge>
    <edge id="497" from="312" to="496" priority="-1">
        <lane id="497_0" index="0" allow="pedestrian" speed="13.89" length="57.74" width="2.00" shape="237.40,889.21 190.14,922.39"/>
        <lane id="497_1" index="1" disallow="pedestrian" speed="13.89" length="57.74" shape="235.90,887.09 188.65,920.26"/>
        <lane id="497_2" index="2" disallow="pedestrian" speed="13.89" length="57.74" shape="234.06,884.47 186.81,917.64"/>
    </edge>
    <edge id="499" from="312" to="498" priority="-1">
        <lane id="499_0" index="0" allow="pedestrian" speed="13.89" length="73.87" width="2.00" shape="255.12,885.29 280.71,954.58"/>
        <lane id="499_1" index="1" disallow="pedestrian" speed="13.89" length="73.87" shape="252.68,886.19 278.27,955.48"/>
        <lane id="499_2" index="2" disallow="pedestrian" speed="13.89" length="73.87" shape="249.68,887.30 275.27,956.59"/>
    </edge>
    <edge id="541" from="312" to="540" priority="-1">
        <lane id="541_0" index="0" allow="pedestrian" speed="13.89" length="70.13" width="2.00" shape="231.74,875.12 178.89,829.02"/>
        <lane id="541_1" index="1" disallow="pedestrian" speed="13.89" length="70.13" shape="233.45,873.16 180.60,827.07"/>
        <lane id="541_2" index="2" disallow="pedestrian" speed="13.89" length="70.13" shape="235.56,870.75 182.70,824.65"/>
    </edge>
    <edge id="55" from="1" to="54" priority="-1">
        <lane id="55_0" index="0" allow="pedestrian" speed="13.89" length="64.46" width="2.00" shape="228.30,346.72 240.53,283.44"/>
        <lane id="55_1" index="1" disallow="pedestrian" speed="13.89" length="64.46" shape="230.86,347.22 243.08,283.93"/>
    </edge>
    <edge id="554" from="151" to="553" priority="-1">
        <lane id="554_0" index="0" allow="pedestrian" speed="13.89" length="81.88" width="2.00" shape="367.70,607.29 438.61,566.36"/>
        <lane id="554_1" index="1" disallow="pedestrian" speed="13.89" length="81.88" shape="369.00,609.54 439.91,568.61"/>
    </edge>
    <edge id="567" from="292" to="566" priority="-1">
        <lane id="567_0" index="0" allow="pedestrian" speed="13.89" length="89.39" width="2.00" shape="147.06,719.96 64.52,685.64"/>
        <lane id="567_1" index="1" disallow="pedestrian" speed="13.89" length="89.39" shape="148.05,717.56 65.52,683.24"/>
    </edge>
    <edge id="572" from="390" to="553" priority="-1">
        <lane id="572_0" index="0" allow="pedestrian" speed="13.89" length="73.05" width="2.00" shape="470.68,647.37 448.21,577.86"/>
        <lane id="572_1" index="1" disallow="pedestrian" speed="13.89" length="73.05" shape="473.15,646.57 450.68,577.06"/>
        <lane id="572_2" index="2" disallow="pedestrian" speed="13.89" length="73.05" shape="476.20,645.59 453.73,576.08"/>
    </edge>
    <edge id="590" from="390" to="589" priority="-1">
        <lane id="590_0" index="0" allow="pedestrian" speed="13.89" length="100.87" width="2.00" shape="487.08,646.01 587.42,635.69"/>
        <lane id="590_1" index="1" disallow="pedestrian" speed="13.89" length="100.87" shape="487.35,648.60 587.69,638.28"/>
    </edge>
    <edge id="591" from="310" to="498" priority="-1">
        <lane id="591_0" index="0" allow="pedestrian" speed="13.89" length="91.46" width="2.00" shape="376.48,950.66 286.70,968.10"/>
        <lane id="591_1" index="1" disallow="pedestrian" speed="13.89" length="91.46" shape="375.99,948.11 286.21,965.55"/>
    </edge>
    <edge id="597" from="498" to="596" priority="-1">
        <lane id="597_0" index="0" allow="pedestrian" speed="13.89" length="83.88" width="2.00" shape="272.21,982.31 216.85,1045.32"/>
        <lane id="597_1" index="1" disallow="pedestrian" speed="13.89" length="83.88" shape="270.25,980.59 214.90,1043.61"/>
        <lane id="597_2" index="2" disallow="pedestrian" speed="13.89" length="83.88" shape="267.85,978.48 212.49,1041.50"/>
    </edge>
    <edge id="599" from="498" to="598" priority="-1">
        <lane id="599_0" index="0" allow="pedestrian" speed="13.89" length="118.20" width="2.00" shape="286.70,978.56 331.33,1088.01"/>
        <lane id="599_1" index="1" disallow="pedestrian" speed="13.89" length="118.20" shape="284.29,979.54 328.92,1089.00"/>
    </edge>
    <edge id="600" from="540" to="292" priority="-1">
        <lane id="600_0" index="0" allow="pedestrian" speed="13.89" length="90.55" width="2.00" shape="174.18,816.18 151.35,728.56"/>
        <lane id="600_1" index="1" disallow="pedestrian" speed="13.89" length="90.55" shape="176.70,815.53 153.87,727.90"/>
    </edge>
    <edge id="602" from="540" to="601" priority="-1">
        <lane id="602_0" index="0" allow="pedestrian" speed="13.89" length="53.99" width="2.00" shape="175.26,829.05 135.04,865.06"/>
        <lane id="602_1" index="1" disallow="pedestrian" speed="13.89" length="53.99" shape="173.53,827.11 133.31,863.12"/>
    </edge>
    <edge id="705" from="553" to="100" priority="-1">
        <lane id="705_0" index="0" allow="pedestrian" speed="13.89" length="87.70" width="2.00" shape="441.59,560.92 374.89,503.98"/>
        <lane id="705_1" index="1" disallow="pedestrian" speed="13.89" length="87.70" shape="443.28,558.94 376.58,502.00"/>
    </edge>
    <edge id="717" from="185" to="716" priority="-1">
        <lane id="717_0" index="0" allow="pedestrian" speed="13.89" length="77.65" width="2.00" shape="274.67,260.35 241.12,190.32"/>
        <lane id="717_1" index="1" disallow="pedestrian" speed="13.89" length="77.65" shape="277.02,259.22 243.47,189.19"/>
        <lane id="717_2" index="2" disallow="pedestrian" speed="13.89" length="77.65" shape="279.91,257.84 246.35,187.81"/>
    </edge>
    <edge id="723" from="175" to="716" priority="-1">
        <lane id="723_0" index="0" allow="pedestrian" speed="13.89" length="86.37" width="2.00" shape="170.71,246.01 228.67,181.97"/>
        <lane id="723_1" index="1" disallow="pedestrian" speed="13.89" length="86.37" shape="172.63,247.75 230.60,183.72"/>
        <lane id="723_2" index="2" disallow="pedestrian" speed="13.89" length="86.37" shape="175.01,249.90 232.97,185.86"/>
    </edge>
    <edge id="846" from="298" to="845" priority="-1">
        <lane id="846_0" index="0" allow="pedestrian" speed="13.89" length="63.15" width="2.00" shape="211.62,637.50 148.56,641.04"/>
        <lane id="846_1" index="1" disallow="pedestrian" speed="13.89" length="63.15" shape="211.47,634.91 148.42,638.44"/>
        <lane id="846_2" index="2" disallow="pedestrian" speed="13.89" length="63.15" shape="211.29,631.71 148.24,635.25"/>
    </edge>
    <edge id="880" from="298" to="879" priority="-1">
        <lane id="880_0" index="0" allow="pedestrian" speed="13.89" length="71.88" width="2.00" shape="212.71,619.38 179.99,555.38"/>
        <lane id="880_1" index="1" disallow="pedestrian" speed="13.89" length="71.88" shape="215.02,618.20 182.31,554.19"/>
        <lane id="880_2" index="2" disallow="pedestrian" speed="13.89" length="71.88" shape="217.87,616.74 185.16,552.74"/>
    </edge>
    <edge id="884" from="304" to="883" priority="-1">
        <lane id="884_0" index="0" allow="pedestrian" speed="13.89" length="112.21" width="2.00" shape="577.77,842.74 672.39,782.43"/>
        <lane id="884_1" index="1" disallow="pedestrian" speed="13.89" length="112.21" shape="579.17,844.93 673.79,784.62"/>
        <lane id="884_2" index="2" disallow="pedestrian" speed="13.89" length="112.21" shape="580.89,847.63 675.51,787.32"/>
    </edge>
    <edge id="886" from="372" to="883" priority="-1">
        <lane id="886_0" index="0" allow="pedestrian" speed="13.89" length="119.47" width="2.00" shape="606.79,678.24 682.07,771.02"/>
        <lane id="886_1" index="1" disallow="pedestrian" speed="13.89" length="119.47" shape="604.77,679.88 680.05,772.66"/>
    </edge>
    <edge id="896" from="372" to="895" priority="-1">
        <lane id="896_0" index="0" allow="pedestrian" speed="13.89" length="98.54" width="2.00" shape="594.79,669.95 625.27,576.24"/>
        <lane id="896_1" index="1" disallow="pedestrian" speed="13.89" length="98.54" shape="597.27,670.76 627.74,577.04"/>
        <lane id="896_2" index="2" disallow="pedestrian" speed="13.89" length="98.54" shape="600.31,671.74 630.78,578.03"/>
    </edge>
    <edge id="9" from="1" to="8" priority="-1">
        <lane id="9_0" index="0" allow="pedestrian" speed="13.89" length="61.42" width="2.00" shape="232.69,372.62 206.21,428.03"/>
        <lane id="9_1" index="1" disallow="pedestrian" speed="13.89" length="61.42" shape="230.34,371.50 203.87,426.91"/>
        <lane id="9_2" index="2" disallow="pedestrian" speed="13.89" length="61.42" shape="227.45,370.12 200.98,425.53"/>
    </edge>
    <edge id="95" from="2" to="94" priority="-1">
        <lane id="95_0" index="0" allow="pedestrian" speed="13.89" length="78.67" width="2.00" shape="317.24,352.88 389.40,384.22"/>
        <lane id="95_1" index="1" disallow="pedestrian" speed="13.89" length="78.67" shape="316.21,355.26 388.36,386.60"/>
        <lane id="95_2" index="2" disallow="pedestrian" speed="13.89" length="78.67" shape="314.93,358.20 387.09,389.54"/>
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
    <tlLogic id="1030" type="static" programID="0" offset="0">
        <phase duration="32" state="gGgrrrGGgrrrrrrG"/>
        <phase duration="5"  state="gGgrrrGGgrrrrrrr"/>
        <phase duration="3"  state="yyyrrryyyrrrrrrr"/>
        <phase duration="32" state="rrrGGgrrrgGgrrGr"/>
        <phase duration="5"  state="rrrGGgrrrgGgrrrr"/>
        <phase duration="3"  state="rrryyyrrryyyrrrr"/>
        <phase duration="5"  state="rrrrrrrrrrrrGGGG"/>
        <phase duration="5"  state="rrrrrrrrrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="1035" type="static" programID="0" offset="0">
        <phase duration="33" state="rrgGGgGrr"/>
        <phase duration="5"  state="rrgGGgrrr"/>
        <phase duration="3"  state="rryyGgrrr"/>
        <phase duration="6"  state="rrrrGGrrr"/>
        <phase duration="3"  state="rrrryyrrr"/>
        <phase duration="32" state="ggrrrrrGG"/>
        <phase duration="5"  state="ggrrrrrrr"/>
        <phase duration="3"  state="yyrrrrrrr"/>
    </tlLogic>
    <tlLogic id="1152" type="static" programID="0" offset="0">
        <phase duration="37" state="gGGgrrrrgGGgrrrrrGrG"/>
        <phase duration="5"  state="gGGgrrrrgGGgrrrrrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrrrrrr"/>
        <phase duration="37" state="rrrrgGGgrrrrgGGgGrGr"/>
        <phase duration="5"  state="rrrrgGGgrrrrgGGgrrrr"/>
        <phase duration="3"  state="rrrryyyyrrrryyyyrrrr"/>
    </tlLogic>
    <tlLogic id="1163" type="static" programID="0" offset="0">
        <phase duration="37" state="GGgrrgGGrGr"/>
        <phase duration="5"  state="GGgrrgGGrrr"/>
        <phase duration="3"  state="yyyrryyyrrr"/>
        <phase duration="37" state="rrrggrrrGrG"/>
        <phase duration="5"  state="rrrggrrrrrr"/>
        <phase duration="3"  state="rrryyrrrrrr"/>
    </tlLogic>
    <tlLogic id="12" type="static" programID="0" offset="0">
        <phase duration="37" state="gGGGgrrrrG"/>
        <phase duration="5"  state="gGGGgrrrrr"/>
        <phase duration="3"  state="yyyyyrrrrr"/>
        <phase duration="37" state="rrrrrggGGr"/>
        <phase duration="5"  state="rrrrrggrrr"/>
        <phase duration="3"  state="rrrrryyrrr"/>
    </tlLogic>
    <tlLogic id="138" type="static" programID="0" offset="0">
        <phase duration="33" state="GgrrgGrGr"/>
        <phase duration="5"  state="GgrrgGrrr"/>
        <phase duration="3"  state="Ggrryyrrr"/>
        <phase duration="6"  state="GGrrrrrrr"/>
        <phase duration="3"  state="yyrrrrrrr"/>
        <phase duration="32" state="rrggrrGrG"/>
        <phase duration="5"  state="rrggrrrrr"/>
        <phase duration="3"  state="rryyrrrrr"/>
    </tlLogic>
    <tlLogic id="151" type="static" programID="0" offset="0">
        <phase duration="33" state="rrrrgGgrrrgGgGrGr"/>
        <phase duration="5"  state="rrrrgGgrrrgGgrrrr"/>
        <phase duration="3"  state="rrrryygrrryygrrrr"/>
        <phase duration="6"  state="rrrrrrGrrrrrGrrrr"/>
        <phase duration="3"  state="rrrrrryrrrrryrrrr"/>
        <phase duration="32" state="gGGgrrrgGgrrrrGrG"/>
        <phase duration="5"  state="gGGgrrrgGgrrrrrrr"/>
        <phase duration="3"  state="yyyyrrryyyrrrrrrr"/>
    </tlLogic>
    <tlLogic id="250" type="static" programID="0" offset="0">
        <phase duration="33" state="GgrrgGrGr"/>
        <phase duration="5"  state="GgrrgGrrr"/>
        <phase duration="3"  state="Ggrryyrrr"/>
        <phase duration="6"  state="GGrrrrrrr"/>
        <phase duration="3"  state="yyrrrrrrr"/>
        <phase duration="32" state="rrggrrGrG"/>
        <phase duration="5"  state="rrggrrrrr"/>
        <phase duration="3"  state="rryyrrrrr"/>
    </tlLogic>
    <tlLogic id="255" type="static" programID="0" offset="0">
        <phase duration="33" state="rrrrgGgrrrgGGgGrGr"/>
        <phase duration="5"  state="rrrrgGgrrrgGGgrrrr"/>
        <phase duration="3"  state="rrrryyyrrryyyyrrrr"/>
        <phase duration="32" state="gGGgrrrgGgrrrrrGrG"/>
        <phase duration="5"  state="gGGgrrrgGgrrrrrrrr"/>
        <phase duration="3"  state="yyygrrryygrrrrrrrr"/>
        <phase duration="6"  state="rrrGrrrrrGrrrrrrrr"/>
        <phase duration="3"  state="rrryrrrrryrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="268" type="static" programID="0" offset="0">
        <phase duration="33" state="GgrrrgGGrGr"/>
        <phase duration="5"  state="GgrrrgGGrrr"/>
        <phase duration="3"  state="Ggrrryyyrrr"/>
        <phase duration="6"  state="GGrrrrrrrrr"/>
        <phase duration="3"  state="yyrrrrrrrrr"/>
        <phase duration="32" state="rrgggrrrGrG"/>
        <phase duration="5"  state="rrgggrrrrrr"/>
        <phase duration="3"  state="rryyyrrrrrr"/>
    </tlLogic>
    <tlLogic id="298" type="static" programID="0" offset="0">
        <phase duration="33" state="rrrrgGGgrrrrgGgGrGr"/>
        <phase duration="5"  state="rrrrgGGgrrrrgGgrrrr"/>
        <phase duration="3"  state="rrrryyygrrrryygrrrr"/>
        <phase duration="6"  state="rrrrrrrGrrrrrrGrrrr"/>
        <phase duration="3"  state="rrrrrrryrrrrrryrrrr"/>
        <phase duration="32" state="gGGgrrrrgGGgrrrrGrG"/>
        <phase duration="5"  state="gGGgrrrrgGGgrrrrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrrrrr"/>
    </tlLogic>
    <tlLogic id="312" type="static" programID="0" offset="0">
        <phase duration="28" state="gGGgrrrGGGgrrrrrrG"/>
        <phase duration="5"  state="gGGgrrrGGGgrrrrrrr"/>
        <phase duration="3"  state="yyyyrrryyyyrrrrrrr"/>
        <phase duration="27" state="rrrrgGgrrrrgGgGrrr"/>
        <phase duration="5"  state="rrrrgGgrrrrgGgrrrr"/>
        <phase duration="3"  state="rrrryygrrrrgygrrrr"/>
        <phase duration="6"  state="rrrrrrGrrrrgrGrrrr"/>
        <phase duration="3"  state="rrrrrryrrrryryrrrr"/>
        <phase duration="5"  state="rrrrrrrrrrrrrrGGGG"/>
        <phase duration="5"  state="rrrrrrrrrrrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="372" type="static" programID="0" offset="0">
        <phase duration="37" state="rrgGGGgGrr"/>
        <phase duration="5"  state="rrgGGGgrrr"/>
        <phase duration="3"  state="rryyyyyrrr"/>
        <phase duration="37" state="ggrrrrrrGG"/>
        <phase duration="5"  state="ggrrrrrrrr"/>
        <phase duration="3"  state="yyrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="498" type="static" programID="0" offset="0">
        <phase duration="33" state="gGGgrrrrgGgrrrrrGrG"/>
        <phase duration="5"  state="gGGgrrrrgGgrrrrrrrr"/>
        <phase duration="3"  state="yyygrrrryygrrrrrrrr"/>
        <phase duration="6"  state="rrrGrrrrrrGrrrrrrrr"/>
        <phase duration="3"  state="rrryrrrrrryrrrrrrrr"/>
        <phase duration="32" state="rrrrgGGgrrrgGGgGrGr"/>
        <phase duration="5"  state="rrrrgGGgrrrgGGgrrrr"/>
        <phase duration="3"  state="rrrryyyyrrryyyyrrrr"/>
    </tlLogic>
    <tlLogic id="601" type="static" programID="0" offset="0">
        <phase duration="37" state="GGgrrGGrrr"/>
        <phase duration="3"  state="yyyrryyrrr"/>
        <phase duration="32" state="rrrGgrrrrG"/>
        <phase duration="5"  state="rrrGgrrrrr"/>
        <phase duration="3"  state="rrryyrrrrr"/>
        <phase duration="5"  state="rrrrrrrGGG"/>
        <phase duration="5"  state="rrrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="716" type="static" programID="0" offset="0">
        <phase duration="28" state="rrrgGgrrrrgGgGrGr"/>
        <phase duration="5"  state="rrrgGgrrrrgGgrrrr"/>
        <phase duration="3"  state="rrryygrrrryygrrrr"/>
        <phase duration="6"  state="rrrrrGrrrrrrGrrrr"/>
        <phase duration="3"  state="rrrrryrrrrrryrrrr"/>
        <phase duration="28" state="gGgrrrgGGgrrrrGrG"/>
        <phase duration="5"  state="gGgrrrgGGgrrrrrrr"/>
        <phase duration="3"  state="yygrrryyygrrrrrrr"/>
        <phase duration="6"  state="rrGrrrrrrGrrrrrrr"/>
        <phase duration="3"  state="rryrrrrrryrrrrrrr"/>
    </tlLogic>
    <tlLogic id="883" type="static" programID="0" offset="0">
        <phase duration="33" state="GgrrgGrGr"/>
        <phase duration="5"  state="GgrrgGrrr"/>
        <phase duration="3"  state="Ggrryyrrr"/>
        <phase duration="6"  state="GGrrrrrrr"/>
        <phase duration="3"  state="yyrrrrrrr"/>
        <phase duration="32" state="rrggrrGrG"/>
        <phase duration="5"  state="rrggrrrrr"/>
        <phase duration="3"  state="rryyrrrrr"/>
    </tlLogic>
    <tlLogic id="895" type="static" programID="0" offset="0">
        <phase duration="37" state="rrrGGGGGgrrr"/>
        <phase duration="3"  state="rrryyyyyyrrr"/>
        <phase duration="32" state="gGGrrrrrrrrG"/>
        <phase duration="5"  state="gGGrrrrrrrrr"/>
        <phase duration="3"  state="yyyrrrrrrrrr"/>
        <phase duration="5"  state="rrrrrrrrrGGG"/>
        <phase duration="5"  state="rrrrrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="94" type="static" programID="0" offset="0">
        <phase duration="33" state="gGGGgrrrrrG"/>
        <phase duration="5"  state="gGGGgrrrrrr"/>
        <phase duration="3"  state="yyyGgrrrrrr"/>
        <phase duration="6"  state="rrrGGrrrrrr"/>
        <phase duration="3"  state="rrryyrrrrrr"/>
        <phase duration="32" state="rrrrrgggGGr"/>
        <phase duration="5"  state="rrrrrgggrrr"/>
        <phase duration="3"  state="rrrrryyyrrr"/>
    </tlLogic>

    <junction id="1" type="traffic_light" x="229.68" y="361.74" incLanes="-3_0 -3_1 -3_2 -55_0 -55_1 -55_2 -13_0 -13_1 -13_2 -9_0 -9_1 -9_2 :1_w1_0 :1_w2_0 :1_w3_0 :1_w0_0" intLanes=":1_14_0 :1_15_0 :1_15_1 :1_16_0 :1_17_0 :1_5_0 :1_5_1 :1_18_0 :1_19_0 :1_20_0 :1_21_0 :1_22_0 :1_12_0 :1_23_0 :1_c0_0 :1_c1_0 :1_c2_0 :1_c3_0" shape="242.60,369.03 241.40,355.48 240.44,354.85 240.22,353.98 240.19,352.73 240.34,351.11 240.67,349.11 227.32,346.53 226.94,347.48 226.65,347.69 226.30,347.71 225.89,347.55 225.41,347.22 214.63,360.10 217.12,362.47 217.91,363.48 218.39,364.37 218.56,365.15 218.43,365.81 233.59,373.05 235.30,371.11 236.64,370.36 238.31,369.77 240.29,369.32">
        <request index="0"  response="100100000001100000" foes="100100000001100000" cont="1"/>
        <request index="1"  response="010111100011100000" foes="010111110011100000" cont="1"/>
        <request index="2"  response="010111100011100000" foes="010111110011100000" cont="1"/>
        <request index="3"  response="001111001111100000" foes="001111001111100000" cont="1"/>
        <request index="4"  response="001100001000000000" foes="001110001000000000" cont="1"/>
        <request index="5"  response="101000001000001111" foes="101010011000001111" cont="0"/>
        <request index="6"  response="101000011000001110" foes="101010011000001111" cont="0"/>
        <request index="7"  response="011001011000001100" foes="011001011000001110" cont="1"/>
        <request index="8"  response="011001000000000000" foes="011001000000001000" cont="1"/>
        <request index="9"  response="010111000011110000" foes="010111000011111000" cont="1"/>
        <request index="10" response="110011000011100110" foes="110011000011100110" cont="1"/>
        <request index="11" response="110000000000000010" foes="110000000000000110" cont="1"/>
        <request index="12" response="101000011100001110" foes="101000011110001110" cont="0"/>
        <request index="13" response="100100011001111110" foes="100100011001111110" cont="1"/>
        <request index="14" response="000000000000000000" foes="000010001000011111" cont="0"/>
        <request index="15" response="000000000000000000" foes="000001000111111000" cont="0"/>
        <request index="16" response="000000000000000000" foes="000000111110000110" cont="0"/>
        <request index="17" response="000000000000000000" foes="000011110001100001" cont="0"/>
    </junction>
    <junction id="100" type="priority_stop" x="371.36" y="495.44" incLanes="705_0 705_1 101_0 101_1 -139_0 -139_1 -139_2 :100_w1_0 :100_w2_0 :100_w0_0" intLanes=":100_0_0 :100_1_0 :100_2_0 :100_3_0 :100_7_0 :100_7_1 :100_6_0 :100_c0_0 :100_c1_0 :100_c2_0" shape="374.25,504.74 381.00,496.83 378.92,494.70 378.26,493.67 377.85,492.68 377.69,491.72 377.77,490.80 364.52,487.73 364.18,488.60 363.92,488.96 363.60,489.27 363.22,489.52 362.78,489.73 368.78,505.42 371.31,504.61 372.31,504.42 373.13,504.38 373.78,504.49">
        <request index="0" response="1000000000" foes="1010000000" cont="0"/>
        <request index="1" response="0101110000" foes="0111111000" cont="0"/>
        <request index="2" response="0011000000" foes="0111000000" cont="0"/>
        <request index="3" response="1001000010" foes="1101000010" cont="0"/>
        <request index="4" response="0100000000" foes="1100000010" cont="1"/>
        <request index="5" response="0100000000" foes="1100000010" cont="1"/>
        <request index="6" response="0010000000" foes="1010001110" cont="0"/>
        <request index="7" response="0000000011" foes="0001000111" cont="0"/>
        <request index="8" response="0000001100" foes="0000111110" cont="0"/>
        <request index="9" response="0001110000" foes="0001111001" cont="0"/>
    </junction>
    <junction id="1003" type="dead_end" x="74.48" y="969.04" incLanes="1004_0 1004_1 1004_2" intLanes="" shape="74.48,969.04 81.97,972.83 74.48,969.04"/>
    <junction id="1011" type="dead_end" x="0.00" y="863.20" incLanes="1012_0 1012_1 1012_2" intLanes="" shape="-0.00,863.20 -0.30,871.59 -0.00,863.20"/>
    <junction id="102" type="priority_stop" x="471.57" y="412.97" incLanes="-1334_0 -1334_1 -1334_2 103_0 103_1 :102_w1_0" intLanes=":102_0_0 :102_0_1 :102_2_0 :102_c0_0" shape="468.05,420.77 475.88,409.64 474.29,408.58 473.69,408.26 473.06,408.02 472.28,407.80 471.21,407.54">
        <request index="0" response="0000" foes="1000" cont="0"/>
        <request index="1" response="0000" foes="1000" cont="0"/>
        <request index="2" response="0000" foes="1000" cont="0"/>
        <request index="3" response="0111" foes="0111" cont="0"/>
    </junction>
    <junction id="1028" type="dead_end" x="322.11" y="139.94" incLanes="1029_0 1029_1" intLanes="" shape="322.11,139.94 319.90,135.23 322.11,139.94"/>
    <junction id="1030" type="traffic_light" x="157.90" y="107.91" incLanes="1031_0 1031_1 -1345_0 -1345_1 -1345_2 -1339_0 -1339_1 -1337_0 -1337_1 :1030_w1_0 :1030_w2_0 :1030_w3_0 :1030_w0_0" intLanes=":1030_12_0 :1030_1_0 :1030_13_0 :1030_14_0 :1030_4_0 :1030_15_0 :1030_16_0 :1030_7_0 :1030_17_0 :1030_18_0 :1030_10_0 :1030_19_0 :1030_c0_0 :1030_c1_0 :1030_c2_0 :1030_c3_0" shape="161.45,117.50 168.01,109.43 166.02,107.46 165.04,105.67 164.73,103.86 164.76,101.85 164.80,99.45 164.52,96.50 151.11,98.72 151.07,99.75 150.87,100.06 150.54,100.23 150.09,100.26 149.51,100.15 146.69,110.16 148.29,110.83 148.75,111.24 148.97,111.69 148.96,112.18 148.72,112.72 157.52,118.27 158.69,117.02 159.33,116.76 160.00,116.76 160.70,117.00">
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
    <junction id="1035" type="traffic_light" x="421.87" y="256.58" incLanes="-1362_0 -1362_1 -1348_0 -1348_1 -1348_2 1036_0 1036_1 1036_2 :1035_w1_0 :1035_w2_0 :1035_w0_0" intLanes=":1035_6_0 :1035_7_0 :1035_8_0 :1035_3_0 :1035_4_0 :1035_9_0 :1035_c0_0 :1035_c1_0 :1035_c2_0" shape="425.23,269.04 433.33,262.51 432.83,261.55 432.84,261.13 433.01,260.74 433.36,260.39 433.87,260.08 427.92,247.85 424.41,249.29 421.64,249.99 419.27,250.39 416.98,250.91 414.42,251.96 411.26,253.98 419.34,264.91 420.71,264.84 421.62,265.35 422.67,266.22 423.88,267.45">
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
    <junction id="1045" type="priority_stop" x="114.98" y="176.00" incLanes="1046_0 1046_1 1337_0 1337_1 :1045_w1_0" intLanes=":1045_0_0 :1045_1_0 :1045_c0_0" shape="110.67,179.74 120.64,176.78 111.84,171.23 110.59,173.95 110.29,175.35 110.20,176.79 110.33,178.25">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="100" foes="100" cont="0"/>
        <request index="2" response="001" foes="011" cont="0"/>
    </junction>
    <junction id="1152" type="traffic_light" x="802.17" y="786.17" incLanes="-1386_0 -1386_1 -1386_2 -1376_0 -1376_1 -1376_2 -1378_0 -1378_1 -1378_2 1153_0 1153_1 :1152_w1_0 :1152_w2_0 :1152_w3_0 :1152_w0_0" intLanes=":1152_16_0 :1152_1_0 :1152_1_1 :1152_17_0 :1152_18_0 :1152_5_0 :1152_5_1 :1152_19_0 :1152_20_0 :1152_9_0 :1152_9_1 :1152_21_0 :1152_22_0 :1152_13_0 :1152_13_1 :1152_23_0 :1152_c0_0 :1152_c1_0 :1152_c2_0 :1152_c3_0" shape="795.16,800.35 811.87,798.66 811.99,797.60 812.23,797.27 812.60,797.08 813.09,797.01 813.71,797.08 817.05,780.62 816.07,780.21 815.82,779.89 815.74,779.49 815.82,779.02 816.06,778.48 801.38,770.31 799.53,773.50 797.86,776.11 796.37,778.13 795.06,779.56 793.93,780.41 792.98,780.68 792.55,794.27 793.73,794.98 794.20,795.82 794.60,797.00 794.92,798.51">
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
    <junction id="1163" type="traffic_light" x="578.85" y="488.44" incLanes="1164_0 1164_1 1164_2 -1496_0 -1496_1 -1496_2 1334_0 1334_1 :1163_w1_0 :1163_w2_0 :1163_w0_0" intLanes=":1163_0_0 :1163_0_1 :1163_8_0 :1163_9_0 :1163_10_0 :1163_11_0 :1163_6_0 :1163_6_1 :1163_c0_0 :1163_c1_0 :1163_c2_0" shape="579.05,503.87 593.02,494.55 592.62,493.55 592.66,493.14 592.88,492.79 593.26,492.49 593.81,492.24 589.45,479.36 586.42,480.34 583.84,481.07 581.71,481.55 580.04,481.79 578.82,481.78 578.05,481.52 570.22,492.64 572.63,494.49 574.23,496.06 575.34,497.57 576.30,499.23 577.42,501.26">
        <request index="0"  response="10100000000" foes="10100010000" cont="0"/>
        <request index="1"  response="10100010000" foes="10100010000" cont="0"/>
        <request index="2"  response="01111110000" foes="01111110000" cont="1"/>
        <request index="3"  response="01111000000" foes="01111000000" cont="1"/>
        <request index="4"  response="11011000111" foes="11011000111" cont="1"/>
        <request index="5"  response="11000000000" foes="11000000100" cont="1"/>
        <request index="6"  response="10100011000" foes="10100011100" cont="0"/>
        <request index="7"  response="10100010000" foes="10100011100" cont="0"/>
        <request index="8"  response="00000000000" foes="00011001111" cont="0"/>
        <request index="9"  response="00000000000" foes="00000111100" cont="0"/>
        <request index="10" response="00000000000" foes="00011110011" cont="0"/>
    </junction>
    <junction id="1173" type="dead_end" x="750.46" y="607.19" incLanes="1174_0 1174_1 1174_2" intLanes="" shape="750.46,607.19 752.91,599.15 750.46,607.19"/>
    <junction id="12" type="traffic_light" x="150.53" y="295.53" incLanes="13_0 13_1 13_2 -1046_0 -1046_1 -251_0 -251_1 -251_2 :12_w1_0 :12_w2_0 :12_w0_0" intLanes=":12_7_0 :12_1_0 :12_2_0 :12_2_1 :12_8_0 :12_9_0 :12_10_0 :12_c0_0 :12_c1_0 :12_c2_0" shape="150.19,306.20 160.97,293.31 158.97,291.83 157.30,290.81 155.91,289.97 154.74,288.97 153.76,287.50 152.90,285.26 142.93,288.23 142.66,290.27 141.96,291.64 140.88,293.24 139.43,295.06 137.61,297.12 147.58,306.36 148.42,305.76 148.85,305.66 149.29,305.70 149.73,305.88">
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
    <junction id="1223" type="dead_end" x="538.83" y="511.81" incLanes="1224_0 1224_1" intLanes="" shape="538.83,511.81 534.10,513.98 538.83,511.81"/>
    <junction id="1338" type="dead_end" x="67.04" y="82.37" incLanes="1339_0 1339_1" intLanes="" shape="67.04,82.37 65.63,87.38 67.04,82.37"/>
    <junction id="1344" type="dead_end" x="140.03" y="0.00" incLanes="1345_0 1345_1" intLanes="" shape="140.03,0.00 134.90,0.85 140.03,0.00"/>
    <junction id="1347" type="dead_end" x="485.51" y="225.59" incLanes="1348_0 1348_1" intLanes="" shape="485.51,225.59 483.23,220.91 485.51,225.59"/>
    <junction id="1361" type="dead_end" x="506.60" y="361.74" incLanes="1362_0 1362_1" intLanes="" shape="506.60,361.74 510.65,358.48 506.60,361.74"/>
    <junction id="1368" type="dead_end" x="47.78" y="257.04" incLanes="1369_0 1369_1" intLanes="" shape="47.78,257.04 43.14,259.38 47.78,257.04"/>
    <junction id="1375" type="dead_end" x="914.38" y="808.96" incLanes="1376_0 1376_1 1376_2" intLanes="" shape="914.38,808.96 916.05,800.73 914.38,808.96"/>
    <junction id="1377" type="dead_end" x="855.56" y="690.20" incLanes="1378_0 1378_1 1378_2" intLanes="" shape="855.56,690.20 848.22,686.12 855.56,690.20"/>
    <junction id="138" type="traffic_light" x="304.43" y="521.04" incLanes="-152_0 -152_1 -152_2 139_0 139_1 139_2 143_0 143_1 :138_w1_0 :138_w2_0 :138_w0_0" intLanes=":138_0_0 :138_6_0 :138_7_0 :138_8_0 :138_9_0 :138_5_0 :138_c0_0 :138_c1_0 :138_c2_0" shape="303.58,535.36 315.06,528.07 314.67,527.05 314.72,526.62 314.93,526.25 315.31,525.93 315.85,525.67 309.85,509.97 307.47,510.73 305.23,511.11 303.13,511.12 301.18,510.76 299.37,510.04 297.70,508.94 291.17,517.03 294.67,520.15 296.90,522.80 298.38,525.30 299.64,528.00 301.19,531.24">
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
    <junction id="1385" type="dead_end" x="812.48" y="888.23" incLanes="1386_0 1386_1 1386_2" intLanes="" shape="812.48,888.23 820.84,887.39 812.48,888.23"/>
    <junction id="1495" type="dead_end" x="671.95" y="456.92" incLanes="1496_0 1496_1" intLanes="" shape="671.95,456.92 670.28,451.99 671.95,456.92"/>
    <junction id="151" type="traffic_light" x="363.75" y="614.42" incLanes="-256_0 -256_1 -256_2 -554_0 -554_1 -554_2 152_0 152_1 367_0 367_1 :151_w1_0 :151_w2_0 :151_w3_0 :151_w0_0" intLanes=":151_13_0 :151_1_0 :151_1_1 :151_14_0 :151_15_0 :151_5_0 :151_16_0 :151_17_0 :151_8_0 :151_18_0 :151_19_0 :151_11_0 :151_20_0 :151_c0_0 :151_c1_0 :151_c2_0 :151_c3_0" shape="355.68,623.47 369.27,622.98 369.76,621.56 370.41,620.78 371.34,619.97 372.53,619.11 374.00,618.20 367.20,606.42 365.82,606.33 364.97,605.71 364.00,604.70 362.92,603.32 361.73,601.55 350.26,608.84 350.63,609.80 350.56,610.16 350.32,610.44 349.92,610.63 349.34,610.75 350.46,621.09 353.31,621.11 354.32,621.41 355.05,621.90 355.50,622.59">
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
    <junction id="168" type="priority_stop" x="361.35" y="301.29" incLanes="-1036_0 -1036_1 -186_0 -186_1 169_0 169_1 :168_w1_0 :168_w2_0 :168_w0_0" intLanes=":168_0_0 :168_6_0 :168_2_0 :168_3_0 :168_7_0 :168_5_0 :168_c0_0 :168_c1_0 :168_c2_0" shape="367.60,303.14 359.52,292.20 358.42,292.74 357.84,292.82 357.24,292.77 356.62,292.60 355.99,292.30 350.89,301.36 351.69,302.06 351.83,302.44 351.79,302.84 351.57,303.27 351.17,303.71 358.29,311.30 360.20,309.48 361.60,308.11 362.77,307.01 363.98,305.94 365.50,304.72">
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
    <junction id="175" type="priority_stop" x="168.98" y="258.94" incLanes="176_0 176_1 -723_0 -723_1 :175_w1_0" intLanes=":175_0_0 :175_0_1 :175_3_0 :175_c0_0" shape="178.20,266.52 180.65,256.42 179.72,255.99 179.53,255.69 179.52,255.34 179.69,254.93 180.05,254.46 169.96,245.34 166.24,250.30 164.55,254.69 164.90,258.50 167.29,261.75 171.73,264.42">
        <request index="0" response="0000" foes="1000" cont="0"/>
        <request index="1" response="0000" foes="1000" cont="0"/>
        <request index="2" response="1000" foes="1000" cont="1"/>
        <request index="3" response="0011" foes="0111" cont="0"/>
    </junction>
    <junction id="185" type="priority_stop" x="280.73" y="255.86" incLanes="186_0 186_1 -717_0 -717_1 -717_2 :185_w1_0" intLanes=":185_0_0 :185_0_1 :185_2_0 :185_c0_0" shape="285.77,264.67 290.88,255.61 289.96,255.04 289.67,254.79 289.43,254.48 289.20,254.07 288.92,253.52 273.77,260.78 275.23,262.83 276.87,263.63 278.73,263.70 280.83,263.55 283.17,263.70">
        <request index="0" response="0000" foes="1000" cont="0"/>
        <request index="1" response="0000" foes="1000" cont="0"/>
        <request index="2" response="0000" foes="1000" cont="0"/>
        <request index="3" response="0111" foes="0111" cont="0"/>
    </junction>
    <junction id="2" type="priority_stop" x="303.94" y="355.17" incLanes="-95_0 -95_1 -95_2 -169_0 -169_1 3_0 3_1 :2_w1_0 :2_w2_0 :2_w0_0" intLanes=":2_0_0 :2_0_1 :2_7_0 :2_3_0 :2_4_0 :2_8_0 :2_6_0 :2_c0_0 :2_c1_0 :2_c2_0" shape="310.95,367.37 317.64,351.96 316.78,351.37 316.63,351.02 316.66,350.65 316.87,350.24 317.26,349.80 310.15,342.21 308.10,344.38 306.66,346.25 305.43,347.79 304.05,349.01 302.16,349.87 299.36,350.35 300.56,363.90 302.87,363.84 304.56,364.10 305.92,364.64 307.23,365.40 308.81,366.32">
        <request index="0" response="0000000000" foes="1010010000" cont="0"/>
        <request index="1" response="0000000000" foes="1010010000" cont="0"/>
        <request index="2" response="0101100000" foes="0111110000" cont="1"/>
        <request index="3" response="0010000000" foes="0110000000" cont="0"/>
        <request index="4" response="0001000111" foes="1101000111" cont="0"/>
        <request index="5" response="0000000000" foes="1100000100" cont="1"/>
        <request index="6" response="0000000000" foes="1010010100" cont="0"/>
        <request index="7" response="0001000111" foes="0001001111" cont="0"/>
        <request index="8" response="0000111000" foes="0000111100" cont="0"/>
        <request index="9" response="0001110011" foes="0001110011" cont="0"/>
    </junction>
    <junction id="250" type="traffic_light" x="96.56" y="353.79" incLanes="263_0 263_1 263_2 251_0 251_1 -1369_0 -1369_1 -1369_2 :250_w1_0 :250_w2_0 :250_w0_0" intLanes=":250_0_0 :250_6_0 :250_7_0 :250_8_0 :250_9_0 :250_5_0 :250_c0_0 :250_c1_0 :250_c2_0" shape="97.46,365.29 105.98,354.68 105.61,353.18 106.07,352.03 106.94,350.62 108.23,348.93 109.95,346.98 99.98,337.74 99.12,338.36 98.73,338.40 98.37,338.25 98.03,337.93 97.72,337.42 85.57,343.55 87.72,348.46 88.99,352.38 89.99,355.66 91.32,358.66 93.61,361.75">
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
    <junction id="255" type="traffic_light" x="368.60" y="746.89" incLanes="-273_0 -273_1 256_0 256_1 -269_0 -269_1 -269_2 -281_0 -281_1 -281_2 :255_w1_0 :255_w2_0 :255_w3_0 :255_w0_0" intLanes=":255_14_0 :255_1_0 :255_1_1 :255_15_0 :255_16_0 :255_5_0 :255_17_0 :255_18_0 :255_8_0 :255_19_0 :255_20_0 :255_11_0 :255_11_1 :255_21_0 :255_c0_0 :255_c1_0 :255_c2_0 :255_c3_0" shape="373.65,756.46 379.39,747.78 377.64,746.38 376.19,744.68 375.04,742.69 374.18,740.39 373.62,737.80 373.36,734.91 359.77,735.41 359.59,736.50 359.33,736.85 358.96,737.08 358.47,737.19 357.86,737.18 355.91,753.86 357.19,754.24 357.60,754.56 357.84,754.98 357.93,755.49 357.86,756.09 371.11,759.15 371.78,757.16 372.19,756.58 372.63,756.27 373.12,756.23">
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
    <junction id="268" type="traffic_light" x="237.20" y="731.53" incLanes="269_0 269_1 269_2 -299_0 -299_1 -299_2 -293_0 -293_1 :268_w1_0 :268_w2_0 :268_w0_0" intLanes=":268_0_0 :268_8_0 :268_9_0 :268_9_1 :268_10_0 :268_11_0 :268_6_0 :268_6_1 :268_c0_0 :268_c1_0 :268_c2_0" shape="244.86,740.88 246.81,724.20 245.68,723.83 245.27,723.49 244.94,723.05 244.72,722.50 244.60,721.84 231.08,723.31 230.98,724.38 230.74,724.73 230.39,724.94 229.92,725.02 229.32,724.98 227.65,735.25 231.40,736.10 234.09,737.12 236.24,738.22 238.39,739.28 241.09,740.20">
        <request index="0"  response="10100010000" foes="10100010000" cont="0"/>
        <request index="1"  response="01111110000" foes="01111110000" cont="1"/>
        <request index="2"  response="01111000000" foes="01111000000" cont="1"/>
        <request index="3"  response="01111000000" foes="01111000000" cont="1"/>
        <request index="4"  response="11011000011" foes="11011000011" cont="1"/>
        <request index="5"  response="11000000000" foes="11000000010" cont="1"/>
        <request index="6"  response="10100011100" foes="10100011110" cont="0"/>
        <request index="7"  response="10100011000" foes="10100011110" cont="0"/>
        <request index="8"  response="00000000000" foes="00011001111" cont="0"/>
        <request index="9"  response="00000000000" foes="00000111110" cont="0"/>
        <request index="10" response="00000000000" foes="00011110001" cont="0"/>
    </junction>
    <junction id="272" type="priority_stop" x="471.97" y="815.18" incLanes="-305_0 -305_1 -305_2 -307_0 -307_1 273_0 273_1 :272_w1_0 :272_w2_0 :272_w0_0" intLanes=":272_0_0 :272_6_0 :272_2_0 :272_3_0 :272_7_0 :272_5_0 :272_c0_0 :272_c1_0 :272_c2_0" shape="482.45,827.75 488.01,811.90 485.39,810.92 483.28,810.01 481.69,809.15 480.60,808.36 480.03,807.63 479.98,806.97 466.99,802.92 466.41,804.06 466.04,804.35 465.62,804.45 465.14,804.36 464.62,804.09 458.88,812.77 463.76,816.23 467.24,819.05 470.09,821.41 473.07,823.53 476.94,825.57">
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
    <junction id="280" type="priority_stop" x="338.25" y="878.69" incLanes="-311_0 -311_1 -355_0 -355_1 281_0 281_1 -313_0 -313_1 :280_w1_0 :280_w2_0 :280_w3_0 :280_w0_0" intLanes=":280_0_0 :280_1_0 :280_2_0 :280_12_0 :280_4_0 :280_13_0 :280_6_0 :280_7_0 :280_8_0 :280_14_0 :280_10_0 :280_15_0 :280_c0_0 :280_c1_0 :280_c2_0 :280_c3_0" shape="340.83,890.82 351.72,882.68 351.27,881.73 351.31,881.36 351.52,881.04 351.90,880.79 352.47,880.60 350.02,870.49 347.40,870.93 346.52,870.88 345.94,870.66 345.65,870.27 345.65,869.71 332.40,866.66 331.88,868.67 331.33,870.32 330.76,871.59 330.16,872.50 329.54,873.03 328.88,873.20 328.56,883.59 330.85,883.85 333.04,884.49 335.14,885.51 337.13,886.90 339.03,888.67">
        <request index="0"  response="1000000000010000" foes="1001000100010000" cont="0"/>
        <request index="1"  response="0000110000110000" foes="0101110100110000" cont="0"/>
        <request index="2"  response="0010110011110000" foes="0011110011110000" cont="0"/>
        <request index="3"  response="0001000000000000" foes="0011000000000000" cont="1"/>
        <request index="4"  response="0000000000000000" foes="1010100110000111" cont="0"/>
        <request index="5"  response="0100010000000000" foes="0110010110000110" cont="1"/>
        <request index="6"  response="0010010000000000" foes="0110010000000100" cont="0"/>
        <request index="7"  response="0000110000110000" foes="0101110000110100" cont="0"/>
        <request index="8"  response="1000110000110011" foes="1100110000110011" cont="0"/>
        <request index="9"  response="0100000000000000" foes="1100000000000000" cont="1"/>
        <request index="10" response="0000000000000000" foes="1010000111100110" cont="0"/>
        <request index="11" response="0001000000010000" foes="1001000110010110" cont="1"/>
        <request index="12" response="0000000010000111" foes="0000100010001111" cont="0"/>
        <request index="13" response="0000010000111000" foes="0000010001111100" cont="0"/>
        <request index="14" response="0000000111000010" foes="0000001111100010" cont="0"/>
        <request index="15" response="0000111000010000" foes="0000111100010001" cont="0"/>
    </junction>
    <junction id="292" type="priority_stop" x="152.90" y="717.84" incLanes="600_0 600_1 293_0 293_1 -567_0 -567_1 :292_w1_0 :292_w2_0 :292_w0_0" intLanes=":292_0_0 :292_1_0 :292_6_0 :292_3_0 :292_4_0 :292_7_0 :292_c0_0 :292_c1_0 :292_c2_0" shape="150.38,728.81 160.45,726.19 160.39,725.15 160.56,724.82 160.88,724.61 161.33,724.53 161.92,724.57 163.59,714.31 160.78,713.89 158.69,713.62 156.97,713.35 155.28,712.96 153.29,712.31 150.67,711.28 146.67,720.88 147.91,722.10 148.52,723.25 149.14,724.75 149.76,726.60">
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
    <junction id="298" type="traffic_light" x="226.08" y="629.28" incLanes="299_0 299_1 -367_0 -367_1 -880_0 -880_1 -880_2 -846_0 -846_1 -846_2 :298_w1_0 :298_w2_0 :298_w3_0 :298_w0_0" intLanes=":298_15_0 :298_1_0 :298_1_1 :298_16_0 :298_17_0 :298_5_0 :298_5_1 :298_18_0 :298_19_0 :298_9_0 :298_9_1 :298_20_0 :298_21_0 :298_13_0 :298_22_0 :298_c0_0 :298_c1_0 :298_c2_0 :298_c3_0" shape="222.01,639.92 235.53,638.45 235.45,635.70 235.62,634.72 235.94,634.00 236.39,633.54 236.98,633.33 235.87,622.99 233.35,621.95 231.90,620.47 230.32,618.35 228.62,615.59 226.78,612.19 211.82,619.83 212.10,620.84 212.00,621.20 211.74,621.47 211.32,621.64 210.73,621.73 211.67,638.50 214.77,638.38 217.32,638.41 219.31,638.57 220.76,638.88 221.66,639.33">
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
    <junction id="304" type="priority_stop" x="577.04" y="851.98" incLanes="-884_0 -884_1 305_0 305_1 305_2 :304_w1_0" intLanes=":304_0_0 :304_0_1 :304_4_0 :304_4_1 :304_c0_0" shape="584.54,853.37 577.23,841.90 576.37,842.29 575.93,842.38 575.48,842.39 575.02,842.34 574.55,842.21 569.00,858.06 573.07,858.36 575.52,857.81 578.25,856.80 581.26,855.31">
        <request index="0" response="00000" foes="10000" cont="0"/>
        <request index="1" response="00000" foes="10000" cont="0"/>
        <request index="2" response="10000" foes="10000" cont="1"/>
        <request index="3" response="10000" foes="10000" cont="1"/>
        <request index="4" response="00011" foes="01111" cont="0"/>
    </junction>
    <junction id="306" type="priority_stop" x="498.41" y="730.33" incLanes="-373_0 -373_1 -391_0 -391_1 307_0 307_1 307_2 :306_w1_0 :306_w2_0 :306_w0_0" intLanes=":306_0_0 :306_1_0 :306_7_0 :306_3_0 :306_4_0 :306_4_1 :306_8_0 :306_c0_0 :306_c1_0 :306_c2_0" shape="509.25,730.52 502.94,718.47 501.90,718.77 501.49,718.68 501.16,718.43 500.90,718.02 500.71,717.46 487.47,720.59 488.17,722.99 488.86,724.79 489.43,726.30 489.74,727.80 489.67,729.58 489.11,731.94 502.10,735.98 503.17,734.47 504.20,733.59 505.56,732.64 507.24,731.62">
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
    <junction id="310" type="priority_stop" x="387.30" y="944.28" incLanes="311_0 311_1 311_2 -591_0 -591_1 -591_2 :310_w1_0" intLanes=":310_0_0 :310_2_0 :310_c0_0" shape="385.74,928.16 374.85,936.31 375.29,937.24 375.25,937.60 375.04,937.90 374.65,938.13 374.08,938.29 376.67,951.64 383.38,949.74 388.01,947.03 390.56,943.51 391.03,939.20 389.42,934.08">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="100" foes="100" cont="1"/>
        <request index="2" response="001" foes="011" cont="0"/>
    </junction>
    <junction id="312" type="traffic_light" x="243.71" y="875.74" incLanes="-499_0 -499_1 -499_2 313_0 313_1 -541_0 -541_1 -497_0 -497_1 :312_w1_0 :312_w2_0 :312_w3_0 :312_w0_0" intLanes=":312_14_0 :312_1_0 :312_1_1 :312_15_0 :312_16_0 :312_17_0 :312_6_0 :312_18_0 :312_8_0 :312_8_1 :312_19_0 :312_20_0 :312_12_0 :312_21_0 :312_c0_0 :312_c1_0 :312_c2_0 :312_c3_0" shape="240.30,890.76 256.06,884.94 255.53,882.92 255.55,882.22 255.75,881.72 256.14,881.43 256.71,881.35 257.04,870.95 253.15,870.87 250.16,870.75 247.71,870.38 245.44,869.55 243.00,868.04 240.02,865.63 231.09,875.88 231.65,876.80 231.61,877.29 231.34,877.80 230.86,878.34 230.16,878.90 237.97,890.03 238.96,889.60 239.37,889.64 239.73,889.84 240.04,890.22">
        <request index="0"  response="100100000000000000" foes="100100000000000000" cont="1"/>
        <request index="1"  response="010110100000100000" foes="010111110001100000" cont="0"/>
        <request index="2"  response="010110000000100000" foes="010111110001100000" cont="0"/>
        <request index="3"  response="001110001110100000" foes="001111001111100000" cont="1"/>
        <request index="4"  response="001100001100000000" foes="001100001100000000" cont="1"/>
        <request index="5"  response="101000011100001110" foes="101010011100001110" cont="1"/>
        <request index="6"  response="011001011100001110" foes="011001011100001110" cont="0"/>
        <request index="7"  response="011000000000000000" foes="011001000000001000" cont="1"/>
        <request index="8"  response="010100000000110000" foes="010111000001111000" cont="0"/>
        <request index="9"  response="010110000000100000" foes="010111000001111000" cont="0"/>
        <request index="10" response="110010000000100110" foes="110011000001100110" cont="1"/>
        <request index="11" response="110000000000000110" foes="110000000000000110" cont="1"/>
        <request index="12" response="101000011110001110" foes="101000011111001110" cont="0"/>
        <request index="13" response="100100011100101110" foes="100100011100101110" cont="1"/>
        <request index="14" response="000000000000000000" foes="000010001100011111" cont="0"/>
        <request index="15" response="000000000000000000" foes="000001000011111000" cont="0"/>
        <request index="16" response="000000000000000000" foes="000000111111000110" cont="0"/>
        <request index="17" response="000000000000000000" foes="000011110000100001" cont="0"/>
    </junction>
    <junction id="354" type="dead_end" x="450.54" y="851.55" incLanes="355_0 355_1" intLanes="" shape="450.54,851.55 449.32,846.50 450.54,851.55"/>
    <junction id="372" type="traffic_light" x="600.31" y="676.92" incLanes="-886_0 -886_1 -886_2 -896_0 -896_1 373_0 373_1 373_2 :372_w1_0 :372_w2_0 :372_w0_0" intLanes=":372_7_0 :372_8_0 :372_9_0 :372_10_0 :372_11_0 :372_11_1 :372_12_0 :372_c0_0 :372_c1_0 :372_c2_0" shape="597.01,686.18 607.57,677.61 606.84,676.41 606.65,675.78 606.58,675.15 606.62,674.51 606.78,673.85 593.84,669.64 592.64,671.76 591.86,672.27 590.92,672.64 589.79,673.05 588.42,673.67 594.73,685.71 595.58,685.46 595.97,685.48 596.34,685.61 596.68,685.85">
        <request index="0" response="1010001000" foes="1010001000" cont="1"/>
        <request index="1" response="0111111000" foes="0111111000" cont="1"/>
        <request index="2" response="0110000000" foes="0111000000" cont="1"/>
        <request index="3" response="1100000011" foes="1101000011" cont="1"/>
        <request index="4" response="1100000000" foes="1100000010" cont="1"/>
        <request index="5" response="1100000010" foes="1100000010" cont="1"/>
        <request index="6" response="1010001110" foes="1010001110" cont="1"/>
        <request index="7" response="0000000000" foes="0001000111" cont="0"/>
        <request index="8" response="0000000000" foes="0000111110" cont="0"/>
        <request index="9" response="0000000000" foes="0001111001" cont="0"/>
    </junction>
    <junction id="390" type="priority_stop" x="479.63" y="651.00" incLanes="391_0 391_1 391_2 -590_0 -590_1 -572_0 -572_1 :390_w1_0 :390_w2_0 :390_w0_0" intLanes=":390_0_0 :390_0_1 :390_7_0 :390_3_0 :390_4_0 :390_8_0 :390_6_0 :390_c0_0 :390_c1_0 :390_c2_0" shape="473.28,660.65 486.52,657.51 486.48,656.41 486.67,656.00 486.99,655.69 487.45,655.48 488.04,655.36 486.98,645.02 484.86,645.02 484.05,644.83 483.42,644.51 482.96,644.06 482.67,643.49 469.73,647.68">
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
    <junction id="496" type="dead_end" x="185.89" y="916.33" incLanes="497_0 497_1 497_2" intLanes="" shape="185.89,916.33 190.72,923.21 185.89,916.33"/>
    <junction id="498" type="traffic_light" x="276.93" y="965.72" incLanes="-599_0 -599_1 -599_2 591_0 591_1 499_0 499_1 499_2 -597_0 -597_1 -597_2 :498_w1_0 :498_w2_0 :498_w3_0 :498_w0_0" intLanes=":498_15_0 :498_1_0 :498_1_1 :498_16_0 :498_17_0 :498_5_0 :498_5_1 :498_18_0 :498_19_0 :498_9_0 :498_20_0 :498_21_0 :498_12_0 :498_12_1 :498_22_0 :498_c0_0 :498_c1_0 :498_c2_0 :498_c3_0" shape="275.03,983.32 287.63,978.18 286.64,975.55 285.99,973.36 285.70,971.62 285.75,970.33 286.15,969.48 286.89,969.08 284.30,955.73 283.13,955.73 282.65,955.55 282.25,955.24 281.91,954.80 281.64,954.24 265.88,960.05 265.90,963.09 265.21,964.95 264.06,967.04 262.43,969.35 260.34,971.88 272.96,982.97 273.78,982.34 274.14,982.30 274.47,982.46 274.77,982.79">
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
    <junction id="54" type="priority_stop" x="245.94" y="277.58" incLanes="-176_0 -176_1 55_0 55_1 :54_w1_0" intLanes=":54_0_0 :54_0_1 :54_3_0 :54_c0_0" shape="240.58,270.93 238.13,281.04 239.07,281.47 239.37,281.80 239.54,282.21 239.60,282.69 239.55,283.25 252.90,285.83 253.17,282.25 252.51,279.12 250.92,276.41 248.40,274.15 244.95,272.32">
        <request index="0" response="0000" foes="1000" cont="0"/>
        <request index="1" response="0000" foes="1000" cont="0"/>
        <request index="2" response="1000" foes="1000" cont="1"/>
        <request index="3" response="0011" foes="0111" cont="0"/>
    </junction>
    <junction id="540" type="priority_stop" x="179.43" y="819.68" incLanes="541_0 541_1 541_2 -600_0 -600_1 -602_0 -602_1 :540_w1_0 :540_w2_0 :540_w0_0" intLanes=":540_6_0 :540_1_0 :540_2_0 :540_7_0 :540_4_0 :540_5_0 :540_c0_0 :540_c1_0 :540_c2_0" shape="178.23,829.78 187.17,819.53 185.19,817.78 184.57,817.07 184.09,816.28 183.69,815.24 183.28,813.81 173.21,816.44 172.91,817.72 172.35,818.58 171.51,819.59 170.39,820.74 168.99,822.05 175.93,829.79 176.69,829.34 177.08,829.28 177.46,829.33 177.84,829.50">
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
    <junction id="553" type="priority_stop" x="451.44" y="563.80" incLanes="572_0 572_1 572_2 -705_0 -705_1 554_0 554_1 :553_w1_0 :553_w2_0 :553_w0_0" intLanes=":553_7_0 :553_7_1 :553_2_0 :553_3_0 :553_8_0 :553_5_0 :553_6_0 :553_c0_0 :553_c1_0 :553_c2_0" shape="447.26,578.17 460.20,573.99 458.63,569.10 457.34,565.43 455.97,562.53 454.14,559.93 451.51,557.16 447.70,553.77 440.94,561.68 441.31,562.68 441.00,563.28 440.36,563.95 439.40,564.69 438.11,565.49 444.91,577.27 445.94,576.92 446.36,576.99 446.72,577.23 447.02,577.62">
        <request index="0" response="1000000000" foes="1010010000" cont="1"/>
        <request index="1" response="1000000000" foes="1010010000" cont="1"/>
        <request index="2" response="0000000000" foes="0111110000" cont="0"/>
        <request index="3" response="0000000000" foes="0111000000" cont="0"/>
        <request index="4" response="1000000111" foes="1101000111" cont="1"/>
        <request index="5" response="0100000100" foes="1100000100" cont="0"/>
        <request index="6" response="0010011100" foes="1010011100" cont="0"/>
        <request index="7" response="0000001111" foes="0001001111" cont="0"/>
        <request index="8" response="0000011100" foes="0000111100" cont="0"/>
        <request index="9" response="0001100000" foes="0001110011" cont="0"/>
    </junction>
    <junction id="566" type="dead_end" x="66.13" y="681.76" incLanes="567_0 567_1" intLanes="" shape="66.13,681.76 64.13,686.56 66.13,681.76"/>
    <junction id="589" type="priority_stop" x="597.06" y="638.92" incLanes="-1224_0 -1224_1 -1224_2 590_0 590_1 :589_w1_0" intLanes=":589_0_0 :589_1_0 :589_c0_0" shape="600.84,627.01 588.48,632.67 588.72,633.70 588.61,634.09 588.33,634.38 587.91,634.58 587.32,634.69 588.39,645.04 594.23,643.97 598.56,642.13 601.39,639.51 602.72,636.12 602.53,631.95">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="100" foes="100" cont="0"/>
        <request index="2" response="001" foes="011" cont="0"/>
    </junction>
    <junction id="596" type="dead_end" x="211.29" y="1040.44" incLanes="597_0 597_1 597_2" intLanes="" shape="211.29,1040.44 217.60,1045.98 211.29,1040.44"/>
    <junction id="598" type="dead_end" x="327.44" y="1089.60" incLanes="599_0 599_1" intLanes="" shape="327.44,1089.60 332.26,1087.64 327.44,1089.60"/>
    <junction id="601" type="traffic_light" x="125.75" y="867.74" incLanes="602_0 602_1 -1012_0 -1012_1 -1012_2 -1004_0 -1004_1 -1004_2 :601_w1_0 :601_w2_0 :601_w0_0" intLanes=":601_0_0 :601_0_1 :601_7_0 :601_3_0 :601_8_0 :601_9_0 :601_6_0 :601_c0_0 :601_c1_0 :601_c2_0" shape="135.71,865.80 128.77,858.06 125.76,860.20 123.17,860.97 120.70,860.78 118.05,860.07 114.89,859.27 110.93,858.80 110.33,875.59 111.34,875.83 111.60,876.09 111.70,876.45 111.64,876.90 111.42,877.45 126.41,885.03 128.22,880.79 129.20,877.40 129.89,874.52 130.83,871.84 132.59,869.04">
        <request index="0" response="1010000000" foes="1010010000" cont="0"/>
        <request index="1" response="1010010000" foes="1010010000" cont="0"/>
        <request index="2" response="0111010000" foes="0111010000" cont="1"/>
        <request index="3" response="0111000000" foes="0111000000" cont="0"/>
        <request index="4" response="1101000111" foes="1101000111" cont="1"/>
        <request index="5" response="1100000000" foes="1100000000" cont="1"/>
        <request index="6" response="1010010000" foes="1010011100" cont="0"/>
        <request index="7" response="0000000000" foes="0001001111" cont="0"/>
        <request index="8" response="0000000000" foes="0000111100" cont="0"/>
        <request index="9" response="0000000000" foes="0001110011" cont="0"/>
    </junction>
    <junction id="716" type="traffic_light" x="243.02" y="177.15" incLanes="717_0 717_1 717_2 -1029_0 -1029_1 -1029_2 -1031_0 -1031_1 723_0 723_1 723_2 :716_w1_0 :716_w2_0 :716_w3_0 :716_w0_0" intLanes=":716_13_0 :716_1_0 :716_14_0 :716_15_0 :716_4_0 :716_16_0 :716_17_0 :716_7_0 :716_7_1 :716_18_0 :716_19_0 :716_11_0 :716_20_0 :716_c0_0 :716_c1_0 :716_c2_0 :716_c3_0" shape="240.22,190.75 255.37,183.49 254.95,182.10 254.98,181.52 255.18,181.03 255.54,180.62 256.06,180.30 250.27,167.99 248.12,168.80 246.02,169.17 243.95,169.12 241.93,168.63 239.95,167.72 238.01,166.37 231.45,174.44 231.75,175.76 231.35,176.79 230.58,178.05 229.44,179.56 227.93,181.30 238.01,190.43 238.86,189.80 239.24,189.77 239.59,189.91 239.92,190.24">
        <request index="0"  response="10010000000010000" foes="10010001000010000" cont="1"/>
        <request index="1"  response="01011110000110000" foes="01011111000110000" cont="0"/>
        <request index="2"  response="00111100111110000" foes="00111100111110000" cont="1"/>
        <request index="3"  response="00110000000000000" foes="00110000110000000" cont="1"/>
        <request index="4"  response="10100001000000101" foes="10101001110000111" cont="0"/>
        <request index="5"  response="01100111000000100" foes="01100111110000110" cont="1"/>
        <request index="6"  response="01100100000000000" foes="01100100000000100" cont="1"/>
        <request index="7"  response="01011100000111000" foes="01011100000111100" cont="0"/>
        <request index="8"  response="01011100000111000" foes="01011100000111100" cont="0"/>
        <request index="9"  response="11001100000110011" foes="11001100000110011" cont="1"/>
        <request index="10" response="11000000000000000" foes="11000000000100010" cont="1"/>
        <request index="11" response="10100001001000100" foes="10100001111100110" cont="0"/>
        <request index="12" response="10010001000010100" foes="10010001110010110" cont="1"/>
        <request index="13" response="00000000000000000" foes="00001000110001111" cont="0"/>
        <request index="14" response="00000000000000000" foes="00000100001111100" cont="0"/>
        <request index="15" response="00000000000000000" foes="00000011111100010" cont="0"/>
        <request index="16" response="00000000000000000" foes="00001111000010001" cont="0"/>
    </junction>
    <junction id="8" type="priority_stop" x="195.52" y="433.25" incLanes="-143_0 -143_1 9_0 9_1 9_2 -263_0 -263_1 :8_w1_0 :8_w2_0 :8_w0_0" intLanes=":8_0_0 :8_0_1 :8_2_0 :8_7_0 :8_4_0 :8_5_0 :8_6_0 :8_c0_0 :8_c1_0 :8_c2_0" shape="199.58,443.20 206.10,435.10 205.52,433.81 205.58,432.81 205.86,431.59 206.37,430.14 207.12,428.46 191.96,421.22 191.30,422.09 190.92,422.26 190.50,422.27 190.04,422.11 189.53,421.78 181.02,432.38 184.72,435.05 187.69,436.68 192.91,438.89 195.88,440.52">
        <request index="0" response="0000010000" foes="1010010000" cont="0"/>
        <request index="1" response="0000010000" foes="1010010000" cont="0"/>
        <request index="2" response="0101010000" foes="0111010000" cont="0"/>
        <request index="3" response="0010000000" foes="0111000000" cont="1"/>
        <request index="4" response="1000000000" foes="1101000111" cont="0"/>
        <request index="5" response="0100000000" foes="1100000000" cont="0"/>
        <request index="6" response="0000011000" foes="1010011100" cont="0"/>
        <request index="7" response="0001000111" foes="0001001111" cont="0"/>
        <request index="8" response="0000011000" foes="0000111100" cont="0"/>
        <request index="9" response="0001100011" foes="0001110011" cont="0"/>
    </junction>
    <junction id="845" type="dead_end" x="148.15" y="633.65" incLanes="846_0 846_1 846_2" intLanes="" shape="148.15,633.65 148.62,642.04 148.15,633.65"/>
    <junction id="879" type="dead_end" x="186.58" y="552.01" incLanes="880_0 880_1 880_2" intLanes="" shape="186.58,552.01 179.10,555.83 186.58,552.01"/>
    <junction id="883" type="traffic_light" x="686.00" y="782.53" incLanes="-1153_0 -1153_1 -1153_2 886_0 886_1 884_0 884_1 884_2 :883_w1_0 :883_w2_0 :883_w0_0" intLanes=":883_0_0 :883_6_0 :883_7_0 :883_8_0 :883_9_0 :883_5_0 :883_c0_0 :883_c1_0 :883_c2_0" shape="690.11,791.06 690.54,777.47 688.80,776.65 687.62,775.67 686.23,774.29 684.64,772.53 682.84,770.39 672.28,778.96 672.80,779.94 672.81,780.39 672.65,780.81 672.34,781.21 671.86,781.58 679.17,793.05 681.22,791.85 682.85,791.17 684.31,790.87 685.85,790.84 687.70,790.94">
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
    <junction id="895" type="traffic_light" x="634.48" y="571.84" incLanes="-1174_0 -1174_1 -1164_0 -1164_1 -1164_2 896_0 896_1 896_2 :895_w1_0 :895_w2_0 :895_w0_0" intLanes=":895_9_0 :895_1_0 :895_1_1 :895_3_0 :895_3_1 :895_10_0 :895_11_0 :895_11_1 :895_12_0 :895_c0_0 :895_c1_0 :895_c2_0" shape="639.69,578.86 643.65,565.85 641.23,565.09 640.40,564.69 639.68,564.15 638.97,563.35 638.14,562.19 624.16,571.51 624.66,572.71 624.74,573.42 624.71,574.19 624.57,575.02 624.32,575.93 637.25,580.13 637.79,579.18 638.16,578.90 638.60,578.76 639.11,578.74">
        <request index="0"  response="101000100000" foes="101000100000" cont="1"/>
        <request index="1"  response="011111100000" foes="011111100000" cont="0"/>
        <request index="2"  response="011111100000" foes="011111100000" cont="0"/>
        <request index="3"  response="011000000000" foes="011100000000" cont="0"/>
        <request index="4"  response="011000000000" foes="011100000000" cont="0"/>
        <request index="5"  response="110000000001" foes="110100000111" cont="1"/>
        <request index="6"  response="110000000000" foes="110000000110" cont="1"/>
        <request index="7"  response="110000000000" foes="110000000110" cont="1"/>
        <request index="8"  response="101000111000" foes="101000111110" cont="1"/>
        <request index="9"  response="000000000000" foes="000100011111" cont="0"/>
        <request index="10" response="000000000000" foes="000011111110" cont="0"/>
        <request index="11" response="000000000000" foes="000111100001" cont="0"/>
    </junction>
    <junction id="94" type="traffic_light" x="394.70" y="394.59" incLanes="-103_0 -103_1 -103_2 95_0 95_1 95_2 -101_0 -101_1 -101_2 :94_w1_0 :94_w2_0 :94_w0_0" intLanes=":94_8_0 :94_1_0 :94_1_1 :94_3_0 :94_9_0 :94_10_0 :94_10_1 :94_11_0 :94_c0_0 :94_c1_0 :94_c2_0" shape="399.81,404.45 402.97,391.22 399.89,390.23 397.80,389.05 396.23,387.74 394.69,386.32 392.70,384.83 389.80,383.30 383.11,398.71 384.04,399.53 384.29,400.15 384.39,400.91 384.35,401.82 384.16,402.87 397.41,405.93 397.88,404.90 398.24,404.59 398.68,404.41 399.20,404.36">
        <request index="0"  response="10100000000" foes="10100010000" cont="1"/>
        <request index="1"  response="01111100000" foes="01111110000" cont="0"/>
        <request index="2"  response="01111000000" foes="01111110000" cont="0"/>
        <request index="3"  response="01110000000" foes="01110000000" cont="0"/>
        <request index="4"  response="11010000111" foes="11010000111" cont="1"/>
        <request index="5"  response="11000000110" foes="11000000110" cont="1"/>
        <request index="6"  response="11000000110" foes="11000000110" cont="1"/>
        <request index="7"  response="10100011110" foes="10100011110" cont="1"/>
        <request index="8"  response="00000000000" foes="00010001111" cont="0"/>
        <request index="9"  response="00000000000" foes="00001111110" cont="0"/>
        <request index="10" response="00000000000" foes="00011110001" cont="0"/>
    </junction>

    <junction id=":1_14_0" type="internal" x="233.12" y="368.39" incLanes=":1_0_0" intLanes=":1_5_0 :1_5_1 :1_10_0 :1_c0_0 :1_c3_0"/>
    <junction id=":1_15_0" type="internal" x="220.08" y="359.81" incLanes=":1_1_0" intLanes=":1_5_0 :1_5_1 :1_7_0 :1_10_0 :1_11_0 :1_12_0 :1_13_0 :1_c0_0 :1_c2_0"/>
    <junction id=":1_15_1" type="internal" x="222.14" y="357.36" incLanes=":1_1_1" intLanes=":1_5_0 :1_5_1 :1_7_0 :1_10_0 :1_11_0 :1_12_0 :1_13_0 :1_c0_0 :1_c2_0"/>
    <junction id=":1_16_0" type="internal" x="235.62" y="361.57" incLanes=":1_3_0 -13_1" intLanes=":1_5_0 :1_5_1 :1_7_0 :1_8_0 :1_9_0 :1_12_0 :1_13_0 :1_c0_0 :1_c1_0"/>
    <junction id=":1_17_0" type="internal" x="237.53" y="357.08" incLanes=":1_4_0" intLanes=":1_9_0 :1_13_0 :1_c0_0 :1_c1_0"/>
    <junction id=":1_18_0" type="internal" x="231.04" y="355.45" incLanes=":1_7_0 -9_1" intLanes=":1_1_0 :1_1_1 :1_3_0 :1_9_0 :1_10_0 :1_11_0 :1_12_0 :1_c1_0 :1_c2_0"/>
    <junction id=":1_19_0" type="internal" x="229.16" y="350.96" incLanes=":1_8_0" intLanes=":1_3_0 :1_12_0 :1_c1_0 :1_c2_0"/>
    <junction id=":1_20_0" type="internal" x="237.70" y="358.99" incLanes=":1_9_0" intLanes=":1_3_0 :1_4_0 :1_5_0 :1_5_1 :1_7_0 :1_12_0 :1_13_0 :1_c0_0 :1_c2_0"/>
    <junction id=":1_21_0" type="internal" x="225.02" y="356.45" incLanes=":1_10_0 -3_1 -3_2" intLanes=":1_0_0 :1_1_0 :1_1_1 :1_5_0 :1_5_1 :1_7_0 :1_12_0 :1_13_0 :1_c2_0 :1_c3_0"/>
    <junction id=":1_22_0" type="internal" x="219.79" y="360.10" incLanes=":1_11_0" intLanes=":1_1_0 :1_1_1 :1_7_0 :1_c2_0 :1_c3_0"/>
    <junction id=":1_23_0" type="internal" x="226.83" y="365.42" incLanes=":1_13_0 -55_1 -55_2" intLanes=":1_1_0 :1_1_1 :1_3_0 :1_4_0 :1_5_0 :1_5_1 :1_9_0 :1_10_0 :1_c0_0 :1_c3_0"/>
    <junction id=":100_7_0" type="internal" x="365.77" y="492.12" incLanes=":100_4_0" intLanes=":100_1_0 :100_c1_0 :100_c2_0"/>
    <junction id=":100_7_1" type="internal" x="369.41" y="492.97" incLanes=":100_4_1" intLanes=":100_1_0 :100_c1_0 :100_c2_0"/>
    <junction id=":1030_12_0" type="internal" x="157.46" y="113.50" incLanes=":1030_0_0" intLanes=":1030_4_0 :1030_8_0 :1030_c0_0 :1030_c3_0"/>
    <junction id=":1030_13_0" type="internal" x="158.92" y="110.22" incLanes=":1030_2_0 -1339_1" intLanes=":1030_4_0 :1030_5_0 :1030_6_0 :1030_7_0 :1030_10_0 :1030_11_0 :1030_c0_0 :1030_c1_0"/>
    <junction id=":1030_14_0" type="internal" x="162.98" y="109.27" incLanes=":1030_3_0" intLanes=":1030_7_0 :1030_11_0 :1030_c0_0 :1030_c1_0"/>
    <junction id=":1030_15_0" type="internal" x="157.96" y="102.87" incLanes=":1030_5_0 -1337_1" intLanes=":1030_1_0 :1030_2_0 :1030_7_0 :1030_8_0 :1030_9_0 :1030_10_0 :1030_c1_0 :1030_c2_0"/>
    <junction id=":1030_16_0" type="internal" x="154.27" y="102.25" incLanes=":1030_6_0" intLanes=":1030_2_0 :1030_10_0 :1030_c1_0 :1030_c2_0"/>
    <junction id=":1030_17_0" type="internal" x="152.26" y="106.34" incLanes=":1030_8_0 1031_1" intLanes=":1030_0_0 :1030_1_0 :1030_4_0 :1030_5_0 :1030_10_0 :1030_11_0 :1030_c2_0 :1030_c3_0"/>
    <junction id=":1030_18_0" type="internal" x="151.31" y="108.51" incLanes=":1030_9_0" intLanes=":1030_1_0 :1030_5_0 :1030_c2_0 :1030_c3_0"/>
    <junction id=":1030_19_0" type="internal" x="154.32" y="111.63" incLanes=":1030_11_0 -1345_1 -1345_2" intLanes=":1030_1_0 :1030_2_0 :1030_3_0 :1030_4_0 :1030_7_0 :1030_8_0 :1030_c0_0 :1030_c3_0"/>
    <junction id=":1035_6_0" type="internal" x="421.82" y="261.53" incLanes=":1035_0_0" intLanes=":1035_3_0 :1035_c0_0 :1035_c2_0"/>
    <junction id=":1035_7_0" type="internal" x="426.21" y="253.48" incLanes=":1035_1_0" intLanes=":1035_3_0 :1035_4_0 :1035_5_0 :1035_c0_0 :1035_c1_0"/>
    <junction id=":1035_8_0" type="internal" x="428.98" y="260.88" incLanes=":1035_2_0" intLanes=":1035_5_0 :1035_c0_0 :1035_c1_0"/>
    <junction id=":1035_9_0" type="internal" x="418.51" y="258.02" incLanes=":1035_5_0 -1348_1 -1348_2" intLanes=":1035_1_0 :1035_2_0 :1035_3_0 :1035_c0_0 :1035_c2_0"/>
    <junction id=":1152_16_0" type="internal" x="796.60" y="792.92" incLanes=":1152_0_0" intLanes=":1152_5_0 :1152_5_1 :1152_11_0 :1152_c0_0 :1152_c3_0"/>
    <junction id=":1152_17_0" type="internal" x="802.17" y="793.77" incLanes=":1152_3_0 -1378_1 -1378_2" intLanes=":1152_5_0 :1152_5_1 :1152_7_0 :1152_8_0 :1152_9_0 :1152_9_1 :1152_13_0 :1152_13_1 :1152_15_0 :1152_c0_0 :1152_c1_0"/>
    <junction id=":1152_18_0" type="internal" x="809.09" y="794.92" incLanes=":1152_4_0" intLanes=":1152_9_0 :1152_9_1 :1152_15_0 :1152_c0_0 :1152_c1_0"/>
    <junction id=":1152_19_0" type="internal" x="810.38" y="788.76" incLanes=":1152_7_0 1153_1" intLanes=":1152_1_0 :1152_1_1 :1152_3_0 :1152_9_0 :1152_9_1 :1152_11_0 :1152_12_0 :1152_13_0 :1152_13_1 :1152_c1_0 :1152_c2_0"/>
    <junction id=":1152_20_0" type="internal" x="812.65" y="782.19" incLanes=":1152_8_0" intLanes=":1152_3_0 :1152_13_0 :1152_13_1 :1152_c1_0 :1152_c2_0"/>
    <junction id=":1152_21_0" type="internal" x="806.46" y="780.59" incLanes=":1152_11_0 -1386_1 -1386_2" intLanes=":1152_0_0 :1152_1_0 :1152_1_1 :1152_5_0 :1152_5_1 :1152_7_0 :1152_13_0 :1152_13_1 :1152_15_0 :1152_c2_0 :1152_c3_0"/>
    <junction id=":1152_22_0" type="internal" x="802.44" y="775.47" incLanes=":1152_12_0" intLanes=":1152_1_0 :1152_1_1 :1152_7_0 :1152_c2_0 :1152_c3_0"/>
    <junction id=":1152_23_0" type="internal" x="796.87" y="785.17" incLanes=":1152_15_0 -1376_1 -1376_2" intLanes=":1152_1_0 :1152_1_1 :1152_3_0 :1152_4_0 :1152_5_0 :1152_5_1 :1152_9_0 :1152_9_1 :1152_11_0 :1152_c0_0 :1152_c3_0"/>
    <junction id=":1163_8_0" type="internal" x="582.01" y="494.46" incLanes=":1163_2_0 1334_1" intLanes=":1163_4_0 :1163_5_0 :1163_6_0 :1163_6_1 :1163_c0_0 :1163_c1_0"/>
    <junction id=":1163_9_0" type="internal" x="588.82" y="492.55" incLanes=":1163_3_0" intLanes=":1163_6_0 :1163_6_1 :1163_c0_0 :1163_c1_0"/>
    <junction id=":1163_10_0" type="internal" x="578.22" y="488.23" incLanes=":1163_4_0" intLanes=":1163_0_0 :1163_0_1 :1163_2_0 :1163_6_0 :1163_6_1 :1163_c1_0 :1163_c2_0"/>
    <junction id=":1163_11_0" type="internal" x="586.77" y="483.92" incLanes=":1163_5_0" intLanes=":1163_2_0 :1163_c1_0 :1163_c2_0"/>
    <junction id=":12_7_0" type="internal" x="148.61" y="301.88" incLanes=":12_0_0" intLanes=":12_4_0 :12_c0_0 :12_c2_0"/>
    <junction id=":12_8_0" type="internal" x="150.22" y="291.26" incLanes=":12_4_0 13_1 13_2" intLanes=":12_0_0 :12_1_0 :12_6_0 :12_c1_0 :12_c2_0"/>
    <junction id=":12_9_0" type="internal" x="145.81" y="291.55" incLanes=":12_5_0" intLanes=":12_1_0 :12_c1_0 :12_c2_0"/>
    <junction id=":12_10_0" type="internal" x="152.86" y="296.77" incLanes=":12_6_0" intLanes=":12_1_0 :12_2_0 :12_2_1 :12_4_0 :12_c0_0 :12_c2_0"/>
    <junction id=":138_6_0" type="internal" x="307.19" y="527.33" incLanes=":138_1_0 143_1" intLanes=":138_3_0 :138_5_0 :138_c0_0 :138_c1_0"/>
    <junction id=":138_7_0" type="internal" x="310.92" y="525.95" incLanes=":138_2_0" intLanes=":138_5_0 :138_c0_0 :138_c1_0"/>
    <junction id=":138_8_0" type="internal" x="296.76" y="516.48" incLanes=":138_3_0" intLanes=":138_0_0 :138_1_0 :138_5_0 :138_c1_0 :138_c2_0"/>
    <junction id=":138_9_0" type="internal" x="307.26" y="514.41" incLanes=":138_4_0" intLanes=":138_c1_0 :138_c2_0"/>
    <junction id=":151_13_0" type="internal" x="354.00" y="617.51" incLanes=":151_0_0" intLanes=":151_5_0 :151_9_0 :151_c0_0 :151_c3_0"/>
    <junction id=":151_14_0" type="internal" x="362.78" y="618.61" incLanes=":151_3_0 152_1" intLanes=":151_5_0 :151_6_0 :151_7_0 :151_8_0 :151_11_0 :151_12_0 :151_c0_0 :151_c1_0"/>
    <junction id=":151_15_0" type="internal" x="367.23" y="619.02" incLanes=":151_4_0" intLanes=":151_8_0 :151_12_0 :151_c0_0 :151_c1_0"/>
    <junction id=":151_16_0" type="internal" x="366.92" y="613.47" incLanes=":151_6_0 367_1" intLanes=":151_1_0 :151_1_1 :151_3_0 :151_8_0 :151_9_0 :151_10_0 :151_11_0 :151_c1_0 :151_c2_0"/>
    <junction id=":151_17_0" type="internal" x="364.34" y="609.48" incLanes=":151_7_0" intLanes=":151_3_0 :151_11_0 :151_c1_0 :151_c2_0"/>
    <junction id=":151_18_0" type="internal" x="360.48" y="607.58" incLanes=":151_9_0 -256_1 -256_2" intLanes=":151_0_0 :151_1_0 :151_1_1 :151_5_0 :151_6_0 :151_11_0 :151_12_0 :151_c2_0 :151_c3_0"/>
    <junction id=":151_19_0" type="internal" x="354.57" y="610.84" incLanes=":151_10_0" intLanes=":151_1_0 :151_1_1 :151_6_0 :151_c2_0 :151_c3_0"/>
    <junction id=":151_20_0" type="internal" x="360.29" y="615.33" incLanes=":151_12_0 -554_1" intLanes=":151_1_0 :151_1_1 :151_3_0 :151_4_0 :151_5_0 :151_8_0 :151_9_0 :151_c0_0 :151_c3_0"/>
    <junction id=":168_6_0" type="internal" x="363.16" y="301.22" incLanes=":168_1_0 169_1" intLanes=":168_3_0 :168_4_0 :168_5_0 :168_c0_0 :168_c1_0"/>
    <junction id=":168_7_0" type="internal" x="355.56" y="301.22" incLanes=":168_4_0" intLanes=":168_1_0 :168_c1_0 :168_c2_0"/>
    <junction id=":175_3_0" type="internal" x="176.14" y="258.03" incLanes=":175_2_0" intLanes=":175_c0_0"/>
    <junction id=":2_7_0" type="internal" x="309.02" y="358.16" incLanes=":2_2_0 3_1" intLanes=":2_4_0 :2_5_0 :2_6_0 :2_c0_0 :2_c1_0"/>
    <junction id=":2_8_0" type="internal" x="309.88" y="347.78" incLanes=":2_5_0" intLanes=":2_2_0 :2_c1_0 :2_c2_0"/>
    <junction id=":250_6_0" type="internal" x="99.37" y="356.96" incLanes=":250_1_0 -1369_2" intLanes=":250_3_0 :250_5_0 :250_c0_0 :250_c1_0"/>
    <junction id=":250_7_0" type="internal" x="102.19" y="353.00" incLanes=":250_2_0" intLanes=":250_5_0 :250_c0_0 :250_c1_0"/>
    <junction id=":250_8_0" type="internal" x="91.09" y="345.24" incLanes=":250_3_0" intLanes=":250_0_0 :250_1_0 :250_5_0 :250_c1_0 :250_c2_0"/>
    <junction id=":250_9_0" type="internal" x="99.06" y="342.35" incLanes=":250_4_0" intLanes=":250_c1_0 :250_c2_0"/>
    <junction id=":255_14_0" type="internal" x="369.01" y="754.56" incLanes=":255_0_0" intLanes=":255_5_0 :255_9_0 :255_c0_0 :255_c3_0"/>
    <junction id=":255_15_0" type="internal" x="371.42" y="749.55" incLanes=":255_3_0 -269_1" intLanes=":255_5_0 :255_6_0 :255_7_0 :255_8_0 :255_11_0 :255_11_1 :255_13_0 :255_c0_0 :255_c1_0"/>
    <junction id=":255_16_0" type="internal" x="374.36" y="748.14" incLanes=":255_4_0" intLanes=":255_8_0 :255_13_0 :255_c0_0 :255_c1_0"/>
    <junction id=":255_17_0" type="internal" x="369.22" y="740.20" incLanes=":255_6_0 -281_1 -281_2" intLanes=":255_1_0 :255_1_1 :255_3_0 :255_8_0 :255_9_0 :255_10_0 :255_11_0 :255_11_1 :255_c1_0 :255_c2_0"/>
    <junction id=":255_18_0" type="internal" x="362.26" y="739.32" incLanes=":255_7_0" intLanes=":255_3_0 :255_11_0 :255_11_1 :255_c1_0 :255_c2_0"/>
    <junction id=":255_19_0" type="internal" x="362.08" y="745.24" incLanes=":255_9_0 -273_1" intLanes=":255_0_0 :255_1_0 :255_1_1 :255_5_0 :255_6_0 :255_11_0 :255_11_1 :255_13_0 :255_c2_0 :255_c3_0"/>
    <junction id=":255_20_0" type="internal" x="360.17" y="751.85" incLanes=":255_10_0" intLanes=":255_1_0 :255_1_1 :255_6_0 :255_c2_0 :255_c3_0"/>
    <junction id=":255_21_0" type="internal" x="366.22" y="752.81" incLanes=":255_13_0 256_1" intLanes=":255_1_0 :255_1_1 :255_3_0 :255_4_0 :255_5_0 :255_8_0 :255_9_0 :255_c0_0 :255_c3_0"/>
    <junction id=":268_8_0" type="internal" x="240.99" y="732.82" incLanes=":268_1_0 -293_1" intLanes=":268_4_0 :268_5_0 :268_6_0 :268_6_1 :268_c0_0 :268_c1_0"/>
    <junction id=":268_9_0" type="internal" x="242.57" y="726.01" incLanes=":268_2_0" intLanes=":268_6_0 :268_6_1 :268_c0_0 :268_c1_0"/>
    <junction id=":268_9_1" type="internal" x="242.14" y="729.69" incLanes=":268_2_1" intLanes=":268_6_0 :268_6_1 :268_c0_0 :268_c1_0"/>
    <junction id=":268_10_0" type="internal" x="232.27" y="731.77" incLanes=":268_4_0" intLanes=":268_0_0 :268_1_0 :268_6_0 :268_6_1 :268_c1_0 :268_c2_0"/>
    <junction id=":268_11_0" type="internal" x="233.88" y="727.03" incLanes=":268_5_0" intLanes=":268_1_0 :268_c1_0 :268_c2_0"/>
    <junction id=":272_6_0" type="internal" x="478.48" y="818.38" incLanes=":272_1_0 273_1" intLanes=":272_3_0 :272_5_0 :272_c0_0 :272_c1_0"/>
    <junction id=":272_7_0" type="internal" x="468.24" y="807.50" incLanes=":272_4_0" intLanes=":272_c1_0 :272_c2_0"/>
    <junction id=":280_12_0" type="internal" x="347.32" y="880.97" incLanes=":280_3_0" intLanes=":280_7_0 :280_11_0 :280_c0_0 :280_c1_0"/>
    <junction id=":280_13_0" type="internal" x="345.17" y="877.93" incLanes=":280_5_0 -313_1" intLanes=":280_1_0 :280_2_0 :280_7_0 :280_8_0 :280_9_0 :280_10_0 :280_c1_0 :280_c2_0"/>
    <junction id=":280_14_0" type="internal" x="334.74" y="871.30" incLanes=":280_9_0" intLanes=":280_1_0 :280_5_0 :280_c2_0 :280_c3_0"/>
    <junction id=":280_15_0" type="internal" x="333.55" y="877.51" incLanes=":280_11_0 -355_1" intLanes=":280_1_0 :280_2_0 :280_3_0 :280_4_0 :280_7_0 :280_8_0 :280_c0_0 :280_c3_0"/>
    <junction id=":292_6_0" type="internal" x="157.00" y="722.95" incLanes=":292_2_0" intLanes=":292_5_0 :292_c0_0 :292_c1_0"/>
    <junction id=":292_7_0" type="internal" x="151.70" y="716.26" incLanes=":292_5_0 293_1" intLanes=":292_1_0 :292_2_0 :292_3_0 :292_c0_0 :292_c2_0"/>
    <junction id=":298_15_0" type="internal" x="215.48" y="634.91" incLanes=":298_0_0" intLanes=":298_5_0 :298_5_1 :298_11_0 :298_c0_0 :298_c3_0"/>
    <junction id=":298_16_0" type="internal" x="225.74" y="635.41" incLanes=":298_3_0 -880_1 -880_2" intLanes=":298_5_0 :298_5_1 :298_7_0 :298_8_0 :298_9_0 :298_9_1 :298_13_0 :298_14_0 :298_c0_0 :298_c1_0"/>
    <junction id=":298_17_0" type="internal" x="231.97" y="634.82" incLanes=":298_4_0" intLanes=":298_9_0 :298_9_1 :298_14_0 :298_c0_0 :298_c1_0"/>
    <junction id=":298_18_0" type="internal" x="230.83" y="629.26" incLanes=":298_7_0 -846_1" intLanes=":298_1_0 :298_1_1 :298_3_0 :298_9_0 :298_9_1 :298_11_0 :298_12_0 :298_13_0 :298_c1_0 :298_c2_0"/>
    <junction id=":298_19_0" type="internal" x="232.07" y="625.12" incLanes=":298_8_0" intLanes=":298_3_0 :298_13_0 :298_c1_0 :298_c2_0"/>
    <junction id=":298_20_0" type="internal" x="222.50" y="620.38" incLanes=":298_11_0 299_1" intLanes=":298_0_0 :298_1_0 :298_1_1 :298_5_0 :298_5_1 :298_7_0 :298_13_0 :298_14_0 :298_c2_0 :298_c3_0"/>
    <junction id=":298_21_0" type="internal" x="215.88" y="622.25" incLanes=":298_12_0" intLanes=":298_1_0 :298_1_1 :298_7_0 :298_c2_0 :298_c3_0"/>
    <junction id=":298_22_0" type="internal" x="216.93" y="628.78" incLanes=":298_14_0 -367_1" intLanes=":298_1_0 :298_1_1 :298_3_0 :298_4_0 :298_5_0 :298_5_1 :298_9_0 :298_9_1 :298_11_0 :298_c0_0 :298_c3_0"/>
    <junction id=":304_4_0" type="internal" x="575.08" y="845.97" incLanes=":304_2_0" intLanes=":304_c0_0"/>
    <junction id=":304_4_1" type="internal" x="577.07" y="849.09" incLanes=":304_2_1" intLanes=":304_c0_0"/>
    <junction id=":306_7_0" type="internal" x="500.50" y="722.44" incLanes=":306_2_0" intLanes=":306_c0_0 :306_c1_0"/>
    <junction id=":306_8_0" type="internal" x="496.81" y="731.59" incLanes=":306_6_0 -391_1" intLanes=":306_1_0 :306_3_0 :306_c0_0 :306_c2_0"/>
    <junction id=":310_2_0" type="internal" x="379.29" y="937.98" incLanes=":310_1_0" intLanes=":310_c0_0"/>
    <junction id=":312_14_0" type="internal" x="239.88" y="885.78" incLanes=":312_0_0" intLanes=":312_5_0 :312_10_0 :312_c0_0 :312_c3_0"/>
    <junction id=":312_15_0" type="internal" x="245.68" y="883.77" incLanes=":312_3_0 -541_1" intLanes=":312_5_0 :312_6_0 :312_7_0 :312_8_0 :312_8_1 :312_12_0 :312_13_0 :312_c0_0 :312_c1_0"/>
    <junction id=":312_16_0" type="internal" x="251.76" y="882.26" incLanes=":312_4_0" intLanes=":312_8_0 :312_8_1 :312_13_0 :312_c0_0 :312_c1_0"/>
    <junction id=":312_17_0" type="internal" x="237.44" y="882.32" incLanes=":312_5_0" intLanes=":312_0_0 :312_1_0 :312_1_1 :312_3_0 :312_8_0 :312_8_1 :312_10_0 :312_13_0 :312_c1_0 :312_c3_0"/>
    <junction id=":312_18_0" type="internal" x="252.92" y="874.44" incLanes=":312_7_0" intLanes=":312_3_0 :312_12_0 :312_c1_0 :312_c2_0"/>
    <junction id=":312_19_0" type="internal" x="240.53" y="871.99" incLanes=":312_10_0 -499_1 -499_2" intLanes=":312_0_0 :312_1_0 :312_1_1 :312_5_0 :312_6_0 :312_12_0 :312_13_0 :312_c2_0 :312_c3_0"/>
    <junction id=":312_20_0" type="internal" x="235.52" y="876.88" incLanes=":312_11_0" intLanes=":312_1_0 :312_1_1 :312_6_0 :312_c2_0 :312_c3_0"/>
    <junction id=":312_21_0" type="internal" x="237.92" y="878.96" incLanes=":312_13_0 313_1" intLanes=":312_1_0 :312_1_1 :312_3_0 :312_4_0 :312_5_0 :312_8_0 :312_8_1 :312_10_0 :312_c0_0 :312_c3_0"/>
    <junction id=":372_7_0" type="internal" x="597.37" y="682.12" incLanes=":372_0_0" intLanes=":372_3_0 :372_c0_0 :372_c2_0"/>
    <junction id=":372_8_0" type="internal" x="599.84" y="675.80" incLanes=":372_1_0" intLanes=":372_3_0 :372_4_0 :372_4_1 :372_6_0 :372_c0_0 :372_c1_0"/>
    <junction id=":372_9_0" type="internal" x="603.06" y="676.12" incLanes=":372_2_0" intLanes=":372_6_0 :372_c0_0 :372_c1_0"/>
    <junction id=":372_10_0" type="internal" x="596.64" y="680.74" incLanes=":372_3_0" intLanes=":372_0_0 :372_1_0 :372_6_0 :372_c1_0 :372_c2_0"/>
    <junction id=":372_11_0" type="internal" x="595.11" y="674.26" incLanes=":372_4_0" intLanes=":372_1_0 :372_c1_0 :372_c2_0"/>
    <junction id=":372_11_1" type="internal" x="598.54" y="675.37" incLanes=":372_4_1" intLanes=":372_1_0 :372_c1_0 :372_c2_0"/>
    <junction id=":372_12_0" type="internal" x="596.80" y="677.75" incLanes=":372_6_0 -896_1" intLanes=":372_1_0 :372_2_0 :372_3_0 :372_c0_0 :372_c2_0"/>
    <junction id=":390_7_0" type="internal" x="479.54" y="655.09" incLanes=":390_2_0 -572_1" intLanes=":390_4_0 :390_5_0 :390_6_0 :390_c0_0 :390_c1_0"/>
    <junction id=":390_8_0" type="internal" x="483.30" y="648.30" incLanes=":390_5_0" intLanes=":390_2_0 :390_c1_0 :390_c2_0"/>
    <junction id=":498_15_0" type="internal" x="273.66" y="978.26" incLanes=":498_0_0" intLanes=":498_5_0 :498_5_1 :498_10_0 :498_c0_0 :498_c3_0"/>
    <junction id=":498_16_0" type="internal" x="279.10" y="969.50" incLanes=":498_3_0 499_1" intLanes=":498_5_0 :498_5_1 :498_7_0 :498_8_0 :498_9_0 :498_12_0 :498_12_1 :498_14_0 :498_c0_0 :498_c1_0"/>
    <junction id=":498_17_0" type="internal" x="283.06" y="975.72" incLanes=":498_4_0" intLanes=":498_9_0 :498_14_0 :498_c0_0 :498_c1_0"/>
    <junction id=":498_18_0" type="internal" x="282.69" y="965.74" incLanes=":498_7_0 -597_1 -597_2" intLanes=":498_1_0 :498_1_1 :498_3_0 :498_9_0 :498_10_0 :498_11_0 :498_12_0 :498_12_1 :498_c1_0 :498_c2_0"/>
    <junction id=":498_19_0" type="internal" x="280.82" y="958.80" incLanes=":498_8_0" intLanes=":498_3_0 :498_12_0 :498_12_1 :498_c1_0 :498_c2_0"/>
    <junction id=":498_20_0" type="internal" x="275.87" y="960.08" incLanes=":498_10_0 -599_1 -599_2" intLanes=":498_0_0 :498_1_0 :498_1_1 :498_5_0 :498_5_1 :498_7_0 :498_12_0 :498_12_1 :498_14_0 :498_c2_0 :498_c3_0"/>
    <junction id=":498_21_0" type="internal" x="269.44" y="963.01" incLanes=":498_11_0" intLanes=":498_1_0 :498_1_1 :498_7_0 :498_c2_0 :498_c3_0"/>
    <junction id=":498_22_0" type="internal" x="269.25" y="973.07" incLanes=":498_14_0 591_1" intLanes=":498_1_0 :498_1_1 :498_3_0 :498_4_0 :498_5_0 :498_5_1 :498_9_0 :498_10_0 :498_c0_0 :498_c3_0"/>
    <junction id=":54_3_0" type="internal" x="242.55" y="279.76" incLanes=":54_2_0" intLanes=":54_c0_0"/>
    <junction id=":540_6_0" type="internal" x="177.58" y="825.64" incLanes=":540_0_0" intLanes=":540_3_0 :540_c0_0 :540_c2_0"/>
    <junction id=":540_7_0" type="internal" x="179.94" y="817.56" incLanes=":540_3_0 541_1 541_2" intLanes=":540_0_0 :540_1_0 :540_5_0 :540_c1_0 :540_c2_0"/>
    <junction id=":553_7_0" type="internal" x="447.20" y="573.23" incLanes=":553_0_0" intLanes=":553_4_0 :553_c0_0 :553_c2_0"/>
    <junction id=":553_7_1" type="internal" x="445.26" y="569.88" incLanes=":553_0_1" intLanes=":553_4_0 :553_c0_0 :553_c2_0"/>
    <junction id=":553_8_0" type="internal" x="448.33" y="560.14" incLanes=":553_4_0 572_1 572_2" intLanes=":553_0_0 :553_0_1 :553_2_0 :553_6_0 :553_c1_0 :553_c2_0"/>
    <junction id=":601_7_0" type="internal" x="129.00" y="866.33" incLanes=":601_2_0 -1004_2" intLanes=":601_4_0 :601_6_0 :601_c0_0 :601_c1_0"/>
    <junction id=":601_8_0" type="internal" x="121.66" y="878.14" incLanes=":601_4_0" intLanes=":601_0_0 :601_0_1 :601_2_0 :601_6_0 :601_c1_0 :601_c2_0"/>
    <junction id=":601_9_0" type="internal" x="114.42" y="873.20" incLanes=":601_5_0" intLanes=":601_c1_0 :601_c2_0"/>
    <junction id=":716_13_0" type="internal" x="238.85" y="185.79" incLanes=":716_0_0" intLanes=":716_4_0 :716_9_0 :716_c0_0 :716_c3_0"/>
    <junction id=":716_14_0" type="internal" x="244.95" y="183.45" incLanes=":716_2_0 -1031_1" intLanes=":716_4_0 :716_5_0 :716_6_0 :716_7_0 :716_7_1 :716_11_0 :716_12_0 :716_c0_0 :716_c1_0"/>
    <junction id=":716_15_0" type="internal" x="251.34" y="180.98" incLanes=":716_3_0" intLanes=":716_7_0 :716_7_1 :716_12_0 :716_c0_0 :716_c1_0"/>
    <junction id=":716_16_0" type="internal" x="247.32" y="175.84" incLanes=":716_5_0 723_1" intLanes=":716_1_0 :716_2_0 :716_7_0 :716_7_1 :716_9_0 :716_10_0 :716_11_0 :716_c1_0 :716_c2_0"/>
    <junction id=":716_17_0" type="internal" x="247.97" y="172.50" incLanes=":716_6_0" intLanes=":716_2_0 :716_11_0 :716_c1_0 :716_c2_0"/>
    <junction id=":716_18_0" type="internal" x="239.40" y="173.61" incLanes=":716_9_0 717_1" intLanes=":716_0_0 :716_1_0 :716_4_0 :716_5_0 :716_11_0 :716_12_0 :716_c2_0 :716_c3_0"/>
    <junction id=":716_19_0" type="internal" x="235.19" y="176.18" incLanes=":716_10_0" intLanes=":716_1_0 :716_5_0 :716_c2_0 :716_c3_0"/>
    <junction id=":716_20_0" type="internal" x="239.27" y="181.15" incLanes=":716_12_0 -1029_1" intLanes=":716_1_0 :716_2_0 :716_3_0 :716_4_0 :716_7_0 :716_7_1 :716_9_0 :716_c0_0 :716_c3_0"/>
    <junction id=":8_7_0" type="internal" x="202.00" y="433.82" incLanes=":8_3_0" intLanes=":8_6_0 :8_c0_0 :8_c1_0"/>
    <junction id=":883_6_0" type="internal" x="687.88" y="783.67" incLanes=":883_1_0 884_2" intLanes=":883_3_0 :883_5_0 :883_c0_0 :883_c1_0"/>
    <junction id=":883_7_0" type="internal" x="686.48" y="779.22" incLanes=":883_2_0" intLanes=":883_5_0 :883_c0_0 :883_c1_0"/>
    <junction id=":883_8_0" type="internal" x="680.29" y="787.38" incLanes=":883_3_0" intLanes=":883_0_0 :883_1_0 :883_5_0 :883_c1_0 :883_c2_0"/>
    <junction id=":883_9_0" type="internal" x="676.61" y="780.60" incLanes=":883_4_0" intLanes=":883_c1_0 :883_c2_0"/>
    <junction id=":895_9_0" type="internal" x="636.29" y="575.62" incLanes=":895_0_0" intLanes=":895_5_0 :895_c0_0 :895_c2_0"/>
    <junction id=":895_10_0" type="internal" x="634.65" y="575.08" incLanes=":895_5_0" intLanes=":895_0_0 :895_1_0 :895_1_1 :895_8_0 :895_c1_0 :895_c2_0"/>
    <junction id=":895_11_0" type="internal" x="628.30" y="573.56" incLanes=":895_6_0" intLanes=":895_1_0 :895_1_1 :895_c1_0 :895_c2_0"/>
    <junction id=":895_11_1" type="internal" x="631.31" y="571.56" incLanes=":895_6_1" intLanes=":895_1_0 :895_1_1 :895_c1_0 :895_c2_0"/>
    <junction id=":895_12_0" type="internal" x="632.15" y="575.25" incLanes=":895_8_0 -1164_1 -1164_2" intLanes=":895_1_0 :895_1_1 :895_3_0 :895_3_1 :895_5_0 :895_c0_0 :895_c2_0"/>
    <junction id=":94_8_0" type="internal" x="396.05" y="401.51" incLanes=":94_0_0" intLanes=":94_4_0 :94_c0_0 :94_c2_0"/>
    <junction id=":94_9_0" type="internal" x="390.94" y="391.98" incLanes=":94_4_0 -103_1 -103_2" intLanes=":94_0_0 :94_1_0 :94_1_1 :94_7_0 :94_c1_0 :94_c2_0"/>
    <junction id=":94_10_0" type="internal" x="387.61" y="398.47" incLanes=":94_5_0" intLanes=":94_1_0 :94_1_1 :94_c1_0 :94_c2_0"/>
    <junction id=":94_10_1" type="internal" x="389.13" y="394.89" incLanes=":94_5_1" intLanes=":94_1_0 :94_1_1 :94_c1_0 :94_c2_0"/>
    <junction id=":94_11_0" type="internal" x="398.05" y="394.62" incLanes=":94_7_0" intLanes=":94_1_0 :94_1_1 :94_3_0 :94_4_0 :94_c0_0 :94_c2_0"/>

    <connection from="-1004" to="1012" fromLane="1" toLane="1" via=":601_5_0" tl="601" linkIndex="5" dir="r" state="o"/>
    <connection from="-1004" to="-602" fromLane="2" toLane="1" via=":601_6_0" tl="601" linkIndex="6" dir="s" state="o"/>
    <connection from="-101" to="-95" fromLane="1" toLane="1" via=":94_5_0" tl="94" linkIndex="5" dir="r" state="o"/>
    <connection from="-101" to="-95" fromLane="2" toLane="2" via=":94_5_1" tl="94" linkIndex="6" dir="r" state="o"/>
    <connection from="-101" to="103" fromLane="2" toLane="1" via=":94_7_0" tl="94" linkIndex="7" dir="l" state="o"/>
    <connection from="-1012" to="-602" fromLane="1" toLane="1" via=":601_3_0" tl="601" linkIndex="3" dir="s" state="o"/>
    <connection from="-1012" to="1004" fromLane="2" toLane="2" via=":601_4_0" tl="601" linkIndex="4" dir="l" state="o"/>
    <connection from="-1029" to="-717" fromLane="1" toLane="1" via=":716_3_0" tl="716" linkIndex="3" dir="r" state="o"/>
    <connection from="-1029" to="-723" fromLane="1" toLane="1" via=":716_4_0" tl="716" linkIndex="4" dir="s" state="o"/>
    <connection from="-1029" to="1031" fromLane="2" toLane="1" via=":716_5_0" tl="716" linkIndex="5" dir="l" state="o"/>
    <connection from="-103" to="101" fromLane="1" toLane="1" via=":94_0_0" tl="94" linkIndex="0" dir="r" state="o"/>
    <connection from="-103" to="-95" fromLane="1" toLane="1" via=":94_1_0" tl="94" linkIndex="1" dir="s" state="o"/>
    <connection from="-103" to="-95" fromLane="2" toLane="2" via=":94_1_1" tl="94" linkIndex="2" dir="s" state="o"/>
    <connection from="-1031" to="1029" fromLane="1" toLane="1" via=":716_6_0" tl="716" linkIndex="6" dir="r" state="o"/>
    <connection from="-1031" to="-717" fromLane="1" toLane="1" via=":716_7_0" tl="716" linkIndex="7" dir="s" state="o"/>
    <connection from="-1031" to="-717" fromLane="1" toLane="2" via=":716_7_1" tl="716" linkIndex="8" dir="s" state="o"/>
    <connection from="-1031" to="-723" fromLane="1" toLane="1" via=":716_9_0" tl="716" linkIndex="9" dir="l" state="o"/>
    <connection from="-1036" to="-169" fromLane="1" toLane="1" via=":168_0_0" dir="s" state="M"/>
    <connection from="-1036" to="186" fromLane="1" toLane="1" via=":168_1_0" dir="l" state="m"/>
    <connection from="-1046" to="-13" fromLane="1" toLane="1" via=":12_2_0" tl="12" linkIndex="2" dir="s" state="o"/>
    <connection from="-1046" to="-13" fromLane="1" toLane="2" via=":12_2_1" tl="12" linkIndex="3" dir="s" state="o"/>
    <connection from="-1046" to="251" fromLane="1" toLane="1" via=":12_4_0" tl="12" linkIndex="4" dir="l" state="o"/>
    <connection from="-1153" to="-884" fromLane="1" toLane="1" via=":883_0_0" tl="883" linkIndex="0" dir="s" state="o"/>
    <connection from="-1153" to="-886" fromLane="2" toLane="2" via=":883_1_0" tl="883" linkIndex="1" dir="l" state="o"/>
    <connection from="-1164" to="1174" fromLane="1" toLane="1" via=":895_3_0" tl="895" linkIndex="3" dir="s" state="o"/>
    <connection from="-1164" to="1174" fromLane="2" toLane="2" via=":895_3_1" tl="895" linkIndex="4" dir="s" state="o"/>
    <connection from="-1164" to="-896" fromLane="2" toLane="1" via=":895_5_0" tl="895" linkIndex="5" dir="l" state="o"/>
    <connection from="-1174" to="-896" fromLane="1" toLane="1" via=":895_0_0" tl="895" linkIndex="0" dir="r" state="o"/>
    <connection from="-1174" to="1164" fromLane="1" toLane="1" via=":895_1_0" tl="895" linkIndex="1" dir="s" state="o"/>
    <connection from="-1174" to="1164" fromLane="1" toLane="2" via=":895_1_1" tl="895" linkIndex="2" dir="s" state="o"/>
    <connection from="-1224" to="-590" fromLane="1" toLane="1" via=":589_0_0" dir="l" state="M"/>
    <connection from="-13" to="55" fromLane="1" toLane="1" via=":1_8_0" tl="1" linkIndex="8" dir="r" state="o"/>
    <connection from="-13" to="3" fromLane="1" toLane="1" via=":1_9_0" tl="1" linkIndex="9" dir="R" state="o"/>
    <connection from="-13" to="9" fromLane="2" toLane="2" via=":1_10_0" tl="1" linkIndex="10" dir="l" state="o"/>
    <connection from="-1334" to="-103" fromLane="1" toLane="1" via=":102_0_0" dir="s" state="M"/>
    <connection from="-1334" to="-103" fromLane="2" toLane="2" via=":102_0_1" dir="s" state="M"/>
    <connection from="-1337" to="1339" fromLane="1" toLane="1" via=":1030_9_0" tl="1030" linkIndex="9" dir="r" state="o"/>
    <connection from="-1337" to="1345" fromLane="1" toLane="1" via=":1030_10_0" tl="1030" linkIndex="10" dir="s" state="o"/>
    <connection from="-1337" to="-1031" fromLane="1" toLane="1" via=":1030_11_0" tl="1030" linkIndex="11" dir="l" state="o"/>
    <connection from="-1339" to="1345" fromLane="1" toLane="1" via=":1030_6_0" tl="1030" linkIndex="6" dir="r" state="o"/>
    <connection from="-1339" to="-1031" fromLane="1" toLane="1" via=":1030_7_0" tl="1030" linkIndex="7" dir="s" state="o"/>
    <connection from="-1339" to="1337" fromLane="1" toLane="1" via=":1030_8_0" tl="1030" linkIndex="8" dir="l" state="o"/>
    <connection from="-1345" to="-1031" fromLane="1" toLane="1" via=":1030_3_0" tl="1030" linkIndex="3" dir="R" state="o"/>
    <connection from="-1345" to="1337" fromLane="2" toLane="1" via=":1030_4_0" tl="1030" linkIndex="4" dir="s" state="o"/>
    <connection from="-1345" to="1339" fromLane="2" toLane="1" via=":1030_5_0" tl="1030" linkIndex="5" dir="l" state="o"/>
    <connection from="-1348" to="1362" fromLane="1" toLane="1" via=":1035_2_0" tl="1035" linkIndex="2" dir="r" state="o"/>
    <connection from="-1348" to="-1036" fromLane="2" toLane="1" via=":1035_3_0" tl="1035" linkIndex="3" dir="s" state="o"/>
    <connection from="-1362" to="-1036" fromLane="1" toLane="1" via=":1035_0_0" tl="1035" linkIndex="0" dir="r" state="o"/>
    <connection from="-1362" to="1348" fromLane="1" toLane="1" via=":1035_1_0" tl="1035" linkIndex="1" dir="l" state="o"/>
    <connection from="-1369" to="-251" fromLane="1" toLane="1" via=":250_4_0" tl="250" linkIndex="4" dir="r" state="o"/>
    <connection from="-1369" to="-263" fromLane="2" toLane="1" via=":250_5_0" tl="250" linkIndex="5" dir="s" state="o"/>
    <connection from="-1376" to="1386" fromLane="1" toLane="1" via=":1152_4_0" tl="1152" linkIndex="4" dir="r" state="o"/>
    <connection from="-1376" to="-1153" fromLane="1" toLane="1" via=":1152_5_0" tl="1152" linkIndex="5" dir="s" state="o"/>
    <connection from="-1376" to="-1153" fromLane="2" toLane="2" via=":1152_5_1" tl="1152" linkIndex="6" dir="s" state="o"/>
    <connection from="-1376" to="1378" fromLane="2" toLane="2" via=":1152_7_0" tl="1152" linkIndex="7" dir="l" state="o"/>
    <connection from="-1378" to="1376" fromLane="1" toLane="1" via=":1152_8_0" tl="1152" linkIndex="8" dir="r" state="o"/>
    <connection from="-1378" to="1386" fromLane="1" toLane="1" via=":1152_9_0" tl="1152" linkIndex="9" dir="s" state="o"/>
    <connection from="-1378" to="1386" fromLane="2" toLane="2" via=":1152_9_1" tl="1152" linkIndex="10" dir="s" state="o"/>
    <connection from="-1378" to="-1153" fromLane="2" toLane="2" via=":1152_11_0" tl="1152" linkIndex="11" dir="l" state="o"/>
    <connection from="-1386" to="-1153" fromLane="1" toLane="1" via=":1152_0_0" tl="1152" linkIndex="0" dir="r" state="o"/>
    <connection from="-1386" to="1378" fromLane="1" toLane="1" via=":1152_1_0" tl="1152" linkIndex="1" dir="s" state="o"/>
    <connection from="-1386" to="1378" fromLane="2" toLane="2" via=":1152_1_1" tl="1152" linkIndex="2" dir="s" state="o"/>
    <connection from="-1386" to="1376" fromLane="2" toLane="2" via=":1152_3_0" tl="1152" linkIndex="3" dir="l" state="o"/>
    <connection from="-139" to="-101" fromLane="1" toLane="1" via=":100_4_0" dir="r" state="m"/>
    <connection from="-139" to="-101" fromLane="2" toLane="2" via=":100_4_1" dir="r" state="m"/>
    <connection from="-139" to="-705" fromLane="2" toLane="1" via=":100_6_0" dir="l" state="m"/>
    <connection from="-143" to="263" fromLane="1" toLane="1" via=":8_0_0" dir="s" state="s"/>
    <connection from="-143" to="263" fromLane="1" toLane="2" via=":8_0_1" dir="s" state="s"/>
    <connection from="-143" to="-9" fromLane="1" toLane="2" via=":8_2_0" dir="l" state="s"/>
    <connection from="-1496" to="-1164" fromLane="1" toLane="1" via=":1163_3_0" tl="1163" linkIndex="3" dir="r" state="o"/>
    <connection from="-1496" to="-1334" fromLane="2" toLane="2" via=":1163_4_0" tl="1163" linkIndex="4" dir="l" state="o"/>
    <connection from="-152" to="-143" fromLane="1" toLane="1" via=":138_0_0" tl="138" linkIndex="0" dir="s" state="o"/>
    <connection from="-152" to="-139" fromLane="2" toLane="2" via=":138_1_0" tl="138" linkIndex="1" dir="l" state="o"/>
    <connection from="-169" to="95" fromLane="1" toLane="1" via=":2_3_0" dir="r" state="s"/>
    <connection from="-169" to="-3" fromLane="1" toLane="2" via=":2_4_0" dir="s" state="s"/>
    <connection from="-176" to="-55" fromLane="1" toLane="1" via=":54_0_0" dir="l" state="M"/>
    <connection from="-176" to="-55" fromLane="1" toLane="2" via=":54_0_1" dir="l" state="M"/>
    <connection from="-186" to="1036" fromLane="1" toLane="1" via=":168_2_0" dir="r" state="s"/>
    <connection from="-186" to="-169" fromLane="1" toLane="1" via=":168_3_0" dir="l" state="s"/>
    <connection from="-251" to="1046" fromLane="1" toLane="1" via=":12_5_0" tl="12" linkIndex="5" dir="r" state="o"/>
    <connection from="-251" to="-13" fromLane="2" toLane="2" via=":12_6_0" tl="12" linkIndex="6" dir="l" state="o"/>
    <connection from="-256" to="-367" fromLane="1" toLane="1" via=":151_0_0" tl="151" linkIndex="0" dir="r" state="o"/>
    <connection from="-256" to="-152" fromLane="1" toLane="1" via=":151_1_0" tl="151" linkIndex="1" dir="s" state="o"/>
    <connection from="-256" to="-152" fromLane="2" toLane="2" via=":151_1_1" tl="151" linkIndex="2" dir="s" state="o"/>
    <connection from="-256" to="554" fromLane="2" toLane="1" via=":151_3_0" tl="151" linkIndex="3" dir="l" state="o"/>
    <connection from="-263" to="-9" fromLane="1" toLane="1" via=":8_5_0" dir="r" state="s"/>
    <connection from="-263" to="143" fromLane="1" toLane="1" via=":8_6_0" dir="s" state="s"/>
    <connection from="-269" to="-256" fromLane="1" toLane="1" via=":255_7_0" tl="255" linkIndex="7" dir="r" state="o"/>
    <connection from="-269" to="273" fromLane="1" toLane="1" via=":255_8_0" tl="255" linkIndex="8" dir="s" state="o"/>
    <connection from="-269" to="281" fromLane="2" toLane="1" via=":255_9_0" tl="255" linkIndex="9" dir="l" state="o"/>
    <connection from="-273" to="281" fromLane="1" toLane="1" via=":255_0_0" tl="255" linkIndex="0" dir="r" state="o"/>
    <connection from="-273" to="269" fromLane="1" toLane="1" via=":255_1_0" tl="255" linkIndex="1" dir="s" state="o"/>
    <connection from="-273" to="269" fromLane="1" toLane="2" via=":255_1_1" tl="255" linkIndex="2" dir="s" state="o"/>
    <connection from="-273" to="-256" fromLane="1" toLane="2" via=":255_3_0" tl="255" linkIndex="3" dir="l" state="o"/>
    <connection from="-281" to="269" fromLane="1" toLane="1" via=":255_10_0" tl="255" linkIndex="10" dir="r" state="o"/>
    <connection from="-281" to="-256" fromLane="1" toLane="1" via=":255_11_0" tl="255" linkIndex="11" dir="s" state="o"/>
    <connection from="-281" to="-256" fromLane="2" toLane="2" via=":255_11_1" tl="255" linkIndex="12" dir="s" state="o"/>
    <connection from="-281" to="273" fromLane="2" toLane="1" via=":255_13_0" tl="255" linkIndex="13" dir="l" state="o"/>
    <connection from="-293" to="299" fromLane="1" toLane="1" via=":268_5_0" tl="268" linkIndex="5" dir="r" state="o"/>
    <connection from="-293" to="-269" fromLane="1" toLane="1" via=":268_6_0" tl="268" linkIndex="6" dir="s" state="o"/>
    <connection from="-293" to="-269" fromLane="1" toLane="2" via=":268_6_1" tl="268" linkIndex="7" dir="s" state="o"/>
    <connection from="-299" to="-269" fromLane="1" toLane="1" via=":268_2_0" tl="268" linkIndex="2" dir="r" state="o"/>
    <connection from="-299" to="-269" fromLane="2" toLane="2" via=":268_2_1" tl="268" linkIndex="3" dir="r" state="o"/>
    <connection from="-299" to="293" fromLane="2" toLane="1" via=":268_4_0" tl="268" linkIndex="4" dir="l" state="o"/>
    <connection from="-3" to="9" fromLane="1" toLane="1" via=":1_0_0" tl="1" linkIndex="0" dir="r" state="o"/>
    <connection from="-3" to="13" fromLane="1" toLane="1" via=":1_1_0" tl="1" linkIndex="1" dir="L" state="o"/>
    <connection from="-3" to="13" fromLane="2" toLane="2" via=":1_1_1" tl="1" linkIndex="2" dir="L" state="o"/>
    <connection from="-3" to="55" fromLane="2" toLane="1" via=":1_3_0" tl="1" linkIndex="3" dir="l" state="o"/>
    <connection from="-305" to="-273" fromLane="1" toLane="1" via=":272_0_0" dir="s" state="M"/>
    <connection from="-305" to="307" fromLane="2" toLane="2" via=":272_1_0" dir="l" state="m"/>
    <connection from="-307" to="305" fromLane="1" toLane="1" via=":272_2_0" dir="r" state="s"/>
    <connection from="-307" to="-273" fromLane="1" toLane="1" via=":272_3_0" dir="l" state="s"/>
    <connection from="-311" to="313" fromLane="1" toLane="1" via=":280_0_0" dir="r" state="s"/>
    <connection from="-311" to="-281" fromLane="1" toLane="2" via=":280_1_0" dir="L" state="s"/>
    <connection from="-311" to="355" fromLane="1" toLane="1" via=":280_2_0" dir="l" state="s"/>
    <connection from="-313" to="-281" fromLane="1" toLane="1" via=":280_9_0" dir="r" state="m"/>
    <connection from="-313" to="355" fromLane="1" toLane="1" via=":280_10_0" dir="s" state="M"/>
    <connection from="-313" to="311" fromLane="1" toLane="2" via=":280_11_0" dir="l" state="m"/>
    <connection from="-355" to="311" fromLane="1" toLane="1" via=":280_3_0" dir="r" state="m"/>
    <connection from="-355" to="313" fromLane="1" toLane="1" via=":280_4_0" dir="s" state="M"/>
    <connection from="-355" to="-281" fromLane="1" toLane="2" via=":280_5_0" dir="l" state="m"/>
    <connection from="-367" to="-299" fromLane="1" toLane="1" via=":298_4_0" tl="298" linkIndex="4" dir="r" state="o"/>
    <connection from="-367" to="846" fromLane="1" toLane="1" via=":298_5_0" tl="298" linkIndex="5" dir="s" state="o"/>
    <connection from="-367" to="846" fromLane="1" toLane="2" via=":298_5_1" tl="298" linkIndex="6" dir="s" state="o"/>
    <connection from="-367" to="880" fromLane="1" toLane="2" via=":298_7_0" tl="298" linkIndex="7" dir="l" state="o"/>
    <connection from="-373" to="-307" fromLane="1" toLane="1" via=":306_0_0" dir="r" state="s"/>
    <connection from="-373" to="391" fromLane="1" toLane="2" via=":306_1_0" dir="l" state="s"/>
    <connection from="-391" to="373" fromLane="1" toLane="1" via=":306_2_0" dir="r" state="m"/>
    <connection from="-391" to="-307" fromLane="1" toLane="1" via=":306_3_0" dir="s" state="M"/>
    <connection from="-497" to="541" fromLane="1" toLane="1" via=":312_11_0" tl="312" linkIndex="11" dir="r" state="o"/>
    <connection from="-497" to="-313" fromLane="1" toLane="1" via=":312_12_0" tl="312" linkIndex="12" dir="s" state="o"/>
    <connection from="-497" to="499" fromLane="1" toLane="2" via=":312_13_0" tl="312" linkIndex="13" dir="l" state="o"/>
    <connection from="-499" to="497" fromLane="1" toLane="1" via=":312_0_0" tl="312" linkIndex="0" dir="r" state="o"/>
    <connection from="-499" to="541" fromLane="1" toLane="1" via=":312_1_0" tl="312" linkIndex="1" dir="s" state="o"/>
    <connection from="-499" to="541" fromLane="2" toLane="2" via=":312_1_1" tl="312" linkIndex="2" dir="s" state="o"/>
    <connection from="-499" to="-313" fromLane="2" toLane="1" via=":312_3_0" tl="312" linkIndex="3" dir="l" state="o"/>
    <connection from="-541" to="-313" fromLane="1" toLane="1" via=":312_7_0" tl="312" linkIndex="7" dir="R" state="o"/>
    <connection from="-541" to="499" fromLane="1" toLane="1" via=":312_8_0" tl="312" linkIndex="8" dir="s" state="o"/>
    <connection from="-541" to="499" fromLane="1" toLane="2" via=":312_8_1" tl="312" linkIndex="9" dir="s" state="o"/>
    <connection from="-541" to="497" fromLane="1" toLane="2" via=":312_10_0" tl="312" linkIndex="10" dir="l" state="o"/>
    <connection from="-55" to="3" fromLane="1" toLane="1" via=":1_4_0" tl="1" linkIndex="4" dir="r" state="o"/>
    <connection from="-55" to="9" fromLane="1" toLane="1" via=":1_5_0" tl="1" linkIndex="5" dir="s" state="o"/>
    <connection from="-55" to="9" fromLane="2" toLane="2" via=":1_5_1" tl="1" linkIndex="6" dir="s" state="o"/>
    <connection from="-55" to="13" fromLane="2" toLane="2" via=":1_7_0" tl="1" linkIndex="7" dir="l" state="o"/>
    <connection from="-554" to="256" fromLane="1" toLane="1" via=":151_4_0" tl="151" linkIndex="4" dir="r" state="o"/>
    <connection from="-554" to="-367" fromLane="1" toLane="1" via=":151_5_0" tl="151" linkIndex="5" dir="s" state="o"/>
    <connection from="-554" to="-152" fromLane="2" toLane="2" via=":151_6_0" tl="151" linkIndex="6" dir="l" state="o"/>
    <connection from="-567" to="-293" fromLane="1" toLane="1" via=":292_4_0" dir="s" state="M"/>
    <connection from="-567" to="-600" fromLane="1" toLane="1" via=":292_5_0" dir="l" state="m"/>
    <connection from="-572" to="590" fromLane="1" toLane="1" via=":390_5_0" dir="r" state="m"/>
    <connection from="-572" to="-391" fromLane="1" toLane="1" via=":390_6_0" dir="s" state="M"/>
    <connection from="-590" to="-391" fromLane="1" toLane="1" via=":390_3_0" dir="r" state="s"/>
    <connection from="-590" to="572" fromLane="1" toLane="2" via=":390_4_0" dir="l" state="s"/>
    <connection from="-591" to="-311" fromLane="1" toLane="1" via=":310_1_0" dir="r" state="m"/>
    <connection from="-597" to="-499" fromLane="1" toLane="1" via=":498_11_0" tl="498" linkIndex="11" dir="r" state="o"/>
    <connection from="-597" to="-591" fromLane="1" toLane="1" via=":498_12_0" tl="498" linkIndex="12" dir="s" state="o"/>
    <connection from="-597" to="-591" fromLane="2" toLane="2" via=":498_12_1" tl="498" linkIndex="13" dir="s" state="o"/>
    <connection from="-597" to="599" fromLane="2" toLane="1" via=":498_14_0" tl="498" linkIndex="14" dir="l" state="o"/>
    <connection from="-599" to="597" fromLane="1" toLane="1" via=":498_0_0" tl="498" linkIndex="0" dir="r" state="o"/>
    <connection from="-599" to="-499" fromLane="1" toLane="1" via=":498_1_0" tl="498" linkIndex="1" dir="s" state="o"/>
    <connection from="-599" to="-499" fromLane="2" toLane="2" via=":498_1_1" tl="498" linkIndex="2" dir="s" state="o"/>
    <connection from="-599" to="-591" fromLane="2" toLane="2" via=":498_3_0" tl="498" linkIndex="3" dir="l" state="o"/>
    <connection from="-600" to="-541" fromLane="1" toLane="1" via=":540_2_0" dir="s" state="M"/>
    <connection from="-600" to="602" fromLane="1" toLane="1" via=":540_3_0" dir="l" state="m"/>
    <connection from="-602" to="600" fromLane="1" toLane="1" via=":540_4_0" dir="r" state="s"/>
    <connection from="-602" to="-541" fromLane="1" toLane="1" via=":540_5_0" dir="l" state="s"/>
    <connection from="-705" to="-572" fromLane="1" toLane="1" via=":553_3_0" dir="s" state="M"/>
    <connection from="-705" to="-554" fromLane="1" toLane="2" via=":553_4_0" dir="l" state="m"/>
    <connection from="-717" to="-186" fromLane="1" toLane="1" via=":185_2_0" dir="s" state="M"/>
    <connection from="-723" to="-176" fromLane="1" toLane="1" via=":175_2_0" dir="r" state="m"/>
    <connection from="-846" to="880" fromLane="1" toLane="1" via=":298_12_0" tl="298" linkIndex="12" dir="r" state="o"/>
    <connection from="-846" to="367" fromLane="1" toLane="1" via=":298_13_0" tl="298" linkIndex="13" dir="s" state="o"/>
    <connection from="-846" to="-299" fromLane="2" toLane="2" via=":298_14_0" tl="298" linkIndex="14" dir="l" state="o"/>
    <connection from="-880" to="367" fromLane="1" toLane="1" via=":298_8_0" tl="298" linkIndex="8" dir="r" state="o"/>
    <connection from="-880" to="-299" fromLane="1" toLane="1" via=":298_9_0" tl="298" linkIndex="9" dir="s" state="o"/>
    <connection from="-880" to="-299" fromLane="2" toLane="2" via=":298_9_1" tl="298" linkIndex="10" dir="s" state="o"/>
    <connection from="-880" to="846" fromLane="2" toLane="2" via=":298_11_0" tl="298" linkIndex="11" dir="l" state="o"/>
    <connection from="-884" to="-305" fromLane="1" toLane="1" via=":304_0_0" dir="l" state="M"/>
    <connection from="-884" to="-305" fromLane="1" toLane="2" via=":304_0_1" dir="l" state="M"/>
    <connection from="-886" to="-373" fromLane="1" toLane="1" via=":372_0_0" tl="372" linkIndex="0" dir="r" state="o"/>
    <connection from="-886" to="896" fromLane="2" toLane="2" via=":372_1_0" tl="372" linkIndex="1" dir="l" state="o"/>
    <connection from="-896" to="886" fromLane="1" toLane="1" via=":372_2_0" tl="372" linkIndex="2" dir="r" state="o"/>
    <connection from="-896" to="-373" fromLane="1" toLane="1" via=":372_3_0" tl="372" linkIndex="3" dir="l" state="o"/>
    <connection from="-9" to="13" fromLane="1" toLane="1" via=":1_11_0" tl="1" linkIndex="11" dir="r" state="o"/>
    <connection from="-9" to="55" fromLane="1" toLane="1" via=":1_12_0" tl="1" linkIndex="12" dir="s" state="o"/>
    <connection from="-9" to="3" fromLane="2" toLane="1" via=":1_13_0" tl="1" linkIndex="13" dir="l" state="o"/>
    <connection from="-95" to="-3" fromLane="1" toLane="1" via=":2_0_0" dir="s" state="M"/>
    <connection from="-95" to="-3" fromLane="2" toLane="2" via=":2_0_1" dir="s" state="M"/>
    <connection from="-95" to="169" fromLane="2" toLane="1" via=":2_2_0" dir="l" state="m"/>
    <connection from="101" to="-705" fromLane="1" toLane="1" via=":100_2_0" dir="r" state="s"/>
    <connection from="101" to="139" fromLane="1" toLane="2" via=":100_3_0" dir="l" state="s"/>
    <connection from="103" to="1334" fromLane="1" toLane="1" via=":102_2_0" dir="s" state="M"/>
    <connection from="1031" to="1337" fromLane="1" toLane="1" via=":1030_0_0" tl="1030" linkIndex="0" dir="r" state="o"/>
    <connection from="1031" to="1339" fromLane="1" toLane="1" via=":1030_1_0" tl="1030" linkIndex="1" dir="s" state="o"/>
    <connection from="1031" to="1345" fromLane="1" toLane="1" via=":1030_2_0" tl="1030" linkIndex="2" dir="L" state="o"/>
    <connection from="1036" to="1348" fromLane="1" toLane="1" via=":1035_4_0" tl="1035" linkIndex="4" dir="s" state="o"/>
    <connection from="1036" to="1362" fromLane="2" toLane="1" via=":1035_5_0" tl="1035" linkIndex="5" dir="l" state="o"/>
    <connection from="1046" to="-1337" fromLane="1" toLane="1" via=":1045_0_0" dir="l" state="M"/>
    <connection from="1153" to="1378" fromLane="1" toLane="1" via=":1152_12_0" tl="1152" linkIndex="12" dir="r" state="o"/>
    <connection from="1153" to="1376" fromLane="1" toLane="1" via=":1152_13_0" tl="1152" linkIndex="13" dir="s" state="o"/>
    <connection from="1153" to="1376" fromLane="1" toLane="2" via=":1152_13_1" tl="1152" linkIndex="14" dir="s" state="o"/>
    <connection from="1153" to="1386" fromLane="1" toLane="2" via=":1152_15_0" tl="1152" linkIndex="15" dir="l" state="o"/>
    <connection from="1164" to="-1334" fromLane="1" toLane="1" via=":1163_0_0" tl="1163" linkIndex="0" dir="s" state="o"/>
    <connection from="1164" to="-1334" fromLane="2" toLane="2" via=":1163_0_1" tl="1163" linkIndex="1" dir="s" state="o"/>
    <connection from="1164" to="1496" fromLane="2" toLane="1" via=":1163_2_0" tl="1163" linkIndex="2" dir="l" state="o"/>
    <connection from="13" to="251" fromLane="1" toLane="1" via=":12_0_0" tl="12" linkIndex="0" dir="r" state="o"/>
    <connection from="13" to="1046" fromLane="2" toLane="1" via=":12_1_0" tl="12" linkIndex="1" dir="s" state="o"/>
    <connection from="1334" to="1496" fromLane="1" toLane="1" via=":1163_5_0" tl="1163" linkIndex="5" dir="r" state="o"/>
    <connection from="1334" to="-1164" fromLane="1" toLane="1" via=":1163_6_0" tl="1163" linkIndex="6" dir="s" state="o"/>
    <connection from="1334" to="-1164" fromLane="1" toLane="2" via=":1163_6_1" tl="1163" linkIndex="7" dir="s" state="o"/>
    <connection from="1337" to="-1046" fromLane="1" toLane="1" via=":1045_1_0" dir="r" state="m"/>
    <connection from="139" to="152" fromLane="1" toLane="1" via=":138_2_0" tl="138" linkIndex="2" dir="r" state="o"/>
    <connection from="139" to="-143" fromLane="2" toLane="1" via=":138_3_0" tl="138" linkIndex="3" dir="l" state="o"/>
    <connection from="143" to="-139" fromLane="1" toLane="1" via=":138_4_0" tl="138" linkIndex="4" dir="r" state="o"/>
    <connection from="143" to="152" fromLane="1" toLane="1" via=":138_5_0" tl="138" linkIndex="5" dir="s" state="o"/>
    <connection from="152" to="554" fromLane="1" toLane="1" via=":151_7_0" tl="151" linkIndex="7" dir="r" state="o"/>
    <connection from="152" to="256" fromLane="1" toLane="1" via=":151_8_0" tl="151" linkIndex="8" dir="s" state="o"/>
    <connection from="152" to="-367" fromLane="1" toLane="1" via=":151_9_0" tl="151" linkIndex="9" dir="l" state="o"/>
    <connection from="169" to="186" fromLane="1" toLane="1" via=":168_4_0" dir="r" state="m"/>
    <connection from="169" to="1036" fromLane="1" toLane="2" via=":168_5_0" dir="s" state="M"/>
    <connection from="176" to="723" fromLane="1" toLane="1" via=":175_0_0" dir="l" state="M"/>
    <connection from="176" to="723" fromLane="1" toLane="2" via=":175_0_1" dir="l" state="M"/>
    <connection from="186" to="717" fromLane="1" toLane="1" via=":185_0_0" dir="s" state="M"/>
    <connection from="186" to="717" fromLane="1" toLane="2" via=":185_0_1" dir="s" state="M"/>
    <connection from="251" to="-263" fromLane="1" toLane="1" via=":250_2_0" tl="250" linkIndex="2" dir="r" state="o"/>
    <connection from="251" to="1369" fromLane="1" toLane="1" via=":250_3_0" tl="250" linkIndex="3" dir="l" state="o"/>
    <connection from="256" to="273" fromLane="1" toLane="1" via=":255_4_0" tl="255" linkIndex="4" dir="r" state="o"/>
    <connection from="256" to="281" fromLane="1" toLane="1" via=":255_5_0" tl="255" linkIndex="5" dir="s" state="o"/>
    <connection from="256" to="269" fromLane="1" toLane="2" via=":255_6_0" tl="255" linkIndex="6" dir="l" state="o"/>
    <connection from="263" to="1369" fromLane="1" toLane="1" via=":250_0_0" tl="250" linkIndex="0" dir="s" state="o"/>
    <connection from="263" to="-251" fromLane="2" toLane="2" via=":250_1_0" tl="250" linkIndex="1" dir="l" state="o"/>
    <connection from="269" to="293" fromLane="1" toLane="1" via=":268_0_0" tl="268" linkIndex="0" dir="s" state="o"/>
    <connection from="269" to="299" fromLane="2" toLane="1" via=":268_1_0" tl="268" linkIndex="1" dir="l" state="o"/>
    <connection from="273" to="307" fromLane="1" toLane="1" via=":272_4_0" dir="r" state="m"/>
    <connection from="273" to="305" fromLane="1" toLane="2" via=":272_5_0" dir="s" state="M"/>
    <connection from="281" to="355" fromLane="1" toLane="1" via=":280_6_0" dir="r" state="s"/>
    <connection from="281" to="311" fromLane="1" toLane="2" via=":280_7_0" dir="R" state="s"/>
    <connection from="281" to="313" fromLane="1" toLane="1" via=":280_8_0" dir="l" state="s"/>
    <connection from="293" to="-600" fromLane="1" toLane="1" via=":292_2_0" dir="r" state="m"/>
    <connection from="293" to="567" fromLane="1" toLane="1" via=":292_3_0" dir="s" state="M"/>
    <connection from="299" to="846" fromLane="1" toLane="1" via=":298_0_0" tl="298" linkIndex="0" dir="r" state="o"/>
    <connection from="299" to="880" fromLane="1" toLane="1" via=":298_1_0" tl="298" linkIndex="1" dir="s" state="o"/>
    <connection from="299" to="880" fromLane="1" toLane="2" via=":298_1_1" tl="298" linkIndex="2" dir="s" state="o"/>
    <connection from="299" to="367" fromLane="1" toLane="1" via=":298_3_0" tl="298" linkIndex="3" dir="l" state="o"/>
    <connection from="3" to="169" fromLane="1" toLane="1" via=":2_5_0" dir="R" state="M"/>
    <connection from="3" to="95" fromLane="1" toLane="2" via=":2_6_0" dir="s" state="M"/>
    <connection from="305" to="884" fromLane="1" toLane="1" via=":304_2_0" dir="r" state="m"/>
    <connection from="305" to="884" fromLane="2" toLane="2" via=":304_2_1" dir="r" state="m"/>
    <connection from="307" to="391" fromLane="1" toLane="1" via=":306_4_0" dir="s" state="M"/>
    <connection from="307" to="391" fromLane="2" toLane="2" via=":306_4_1" dir="s" state="M"/>
    <connection from="307" to="373" fromLane="2" toLane="2" via=":306_6_0" dir="l" state="m"/>
    <connection from="311" to="591" fromLane="1" toLane="1" via=":310_0_0" dir="l" state="M"/>
    <connection from="313" to="499" fromLane="1" toLane="1" via=":312_4_0" tl="312" linkIndex="4" dir="r" state="o"/>
    <connection from="313" to="497" fromLane="1" toLane="2" via=":312_5_0" tl="312" linkIndex="5" dir="R" state="o"/>
    <connection from="313" to="541" fromLane="1" toLane="2" via=":312_6_0" tl="312" linkIndex="6" dir="s" state="o"/>
    <connection from="367" to="-152" fromLane="1" toLane="1" via=":151_10_0" tl="151" linkIndex="10" dir="r" state="o"/>
    <connection from="367" to="554" fromLane="1" toLane="1" via=":151_11_0" tl="151" linkIndex="11" dir="s" state="o"/>
    <connection from="367" to="256" fromLane="1" toLane="1" via=":151_12_0" tl="151" linkIndex="12" dir="l" state="o"/>
    <connection from="373" to="896" fromLane="1" toLane="1" via=":372_4_0" tl="372" linkIndex="4" dir="r" state="o"/>
    <connection from="373" to="896" fromLane="2" toLane="2" via=":372_4_1" tl="372" linkIndex="5" dir="r" state="o"/>
    <connection from="373" to="886" fromLane="2" toLane="1" via=":372_6_0" tl="372" linkIndex="6" dir="l" state="o"/>
    <connection from="391" to="572" fromLane="1" toLane="1" via=":390_0_0" dir="s" state="M"/>
    <connection from="391" to="572" fromLane="2" toLane="2" via=":390_0_1" dir="s" state="M"/>
    <connection from="391" to="590" fromLane="2" toLane="1" via=":390_2_0" dir="l" state="m"/>
    <connection from="499" to="-591" fromLane="1" toLane="1" via=":498_8_0" tl="498" linkIndex="8" dir="r" state="o"/>
    <connection from="499" to="599" fromLane="1" toLane="1" via=":498_9_0" tl="498" linkIndex="9" dir="s" state="o"/>
    <connection from="499" to="597" fromLane="2" toLane="2" via=":498_10_0" tl="498" linkIndex="10" dir="l" state="o"/>
    <connection from="541" to="602" fromLane="1" toLane="1" via=":540_0_0" dir="r" state="m"/>
    <connection from="541" to="600" fromLane="2" toLane="1" via=":540_1_0" dir="s" state="M"/>
    <connection from="55" to="176" fromLane="1" toLane="1" via=":54_2_0" dir="r" state="m"/>
    <connection from="554" to="705" fromLane="1" toLane="1" via=":553_5_0" dir="r" state="s"/>
    <connection from="554" to="-572" fromLane="1" toLane="1" via=":553_6_0" dir="l" state="s"/>
    <connection from="572" to="-554" fromLane="1" toLane="1" via=":553_0_0" dir="r" state="m"/>
    <connection from="572" to="-554" fromLane="2" toLane="2" via=":553_0_1" dir="r" state="m"/>
    <connection from="572" to="705" fromLane="2" toLane="1" via=":553_2_0" dir="s" state="M"/>
    <connection from="590" to="1224" fromLane="1" toLane="1" via=":589_1_0" dir="r" state="s"/>
    <connection from="591" to="599" fromLane="1" toLane="1" via=":498_4_0" tl="498" linkIndex="4" dir="r" state="o"/>
    <connection from="591" to="597" fromLane="1" toLane="1" via=":498_5_0" tl="498" linkIndex="5" dir="s" state="o"/>
    <connection from="591" to="597" fromLane="1" toLane="2" via=":498_5_1" tl="498" linkIndex="6" dir="s" state="o"/>
    <connection from="591" to="-499" fromLane="1" toLane="2" via=":498_7_0" tl="498" linkIndex="7" dir="l" state="o"/>
    <connection from="600" to="567" fromLane="1" toLane="1" via=":292_0_0" dir="r" state="s"/>
    <connection from="600" to="-293" fromLane="1" toLane="1" via=":292_1_0" dir="l" state="s"/>
    <connection from="602" to="1004" fromLane="1" toLane="1" via=":601_0_0" tl="601" linkIndex="0" dir="s" state="o"/>
    <connection from="602" to="1004" fromLane="1" toLane="2" via=":601_0_1" tl="601" linkIndex="1" dir="s" state="o"/>
    <connection from="602" to="1012" fromLane="1" toLane="2" via=":601_2_0" tl="601" linkIndex="2" dir="L" state="o"/>
    <connection from="705" to="139" fromLane="1" toLane="1" via=":100_0_0" dir="r" state="s"/>
    <connection from="705" to="-101" fromLane="1" toLane="2" via=":100_1_0" dir="l" state="s"/>
    <connection from="717" to="-723" fromLane="1" toLane="1" via=":716_0_0" tl="716" linkIndex="0" dir="r" state="o"/>
    <connection from="717" to="1031" fromLane="1" toLane="1" via=":716_1_0" tl="716" linkIndex="1" dir="s" state="o"/>
    <connection from="717" to="1029" fromLane="2" toLane="1" via=":716_2_0" tl="716" linkIndex="2" dir="l" state="o"/>
    <connection from="723" to="1031" fromLane="1" toLane="1" via=":716_10_0" tl="716" linkIndex="10" dir="r" state="o"/>
    <connection from="723" to="1029" fromLane="1" toLane="1" via=":716_11_0" tl="716" linkIndex="11" dir="s" state="o"/>
    <connection from="723" to="-717" fromLane="2" toLane="2" via=":716_12_0" tl="716" linkIndex="12" dir="l" state="o"/>
    <connection from="884" to="-886" fromLane="1" toLane="1" via=":883_4_0" tl="883" linkIndex="4" dir="r" state="o"/>
    <connection from="884" to="1153" fromLane="2" toLane="1" via=":883_5_0" tl="883" linkIndex="5" dir="s" state="o"/>
    <connection from="886" to="1153" fromLane="1" toLane="1" via=":883_2_0" tl="883" linkIndex="2" dir="r" state="o"/>
    <connection from="886" to="-884" fromLane="1" toLane="1" via=":883_3_0" tl="883" linkIndex="3" dir="l" state="o"/>
    <connection from="896" to="1164" fromLane="1" toLane="1" via=":895_6_0" tl="895" linkIndex="6" dir="r" state="o"/>
    <connection from="896" to="1164" fromLane="2" toLane="2" via=":895_6_1" tl="895" linkIndex="7" dir="r" state="o"/>
    <connection from="896" to="1174" fromLane="2" toLane="2" via=":895_8_0" tl="895" linkIndex="8" dir="l" state="o"/>
    <connection from="9" to="143" fromLane="1" toLane="1" via=":8_3_0" dir="r" state="m"/>
    <connection from="9" to="263" fromLane="2" toLane="2" via=":8_4_0" dir="l" state="m"/>
    <connection from="95" to="103" fromLane="1" toLane="1" via=":94_3_0" tl="94" linkIndex="3" dir="s" state="o"/>
    <connection from="95" to="101" fromLane="2" toLane="1" via=":94_4_0" tl="94" linkIndex="4" dir="l" state="o"/>

    <connection from=":1_0" to="9" fromLane="0" toLane="1" via=":1_14_0" dir="r" state="m"/>
    <connection from=":1_14" to="9" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":1_1" to="13" fromLane="0" toLane="1" via=":1_15_0" dir="L" state="m"/>
    <connection from=":1_15" to="13" fromLane="0" toLane="1" dir="L" state="m"/>
    <connection from=":1_1" to="13" fromLane="1" toLane="2" via=":1_15_1" dir="L" state="m"/>
    <connection from=":1_15" to="13" fromLane="1" toLane="2" dir="L" state="m"/>
    <connection from=":1_3" to="55" fromLane="0" toLane="1" via=":1_16_0" dir="l" state="m"/>
    <connection from=":1_16" to="55" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":1_4" to="3" fromLane="0" toLane="1" via=":1_17_0" dir="r" state="m"/>
    <connection from=":1_17" to="3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":1_5" to="9" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1_5" to="9" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1_7" to="13" fromLane="0" toLane="2" via=":1_18_0" dir="l" state="m"/>
    <connection from=":1_18" to="13" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":1_8" to="55" fromLane="0" toLane="1" via=":1_19_0" dir="r" state="m"/>
    <connection from=":1_19" to="55" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":1_9" to="3" fromLane="0" toLane="1" via=":1_20_0" dir="R" state="m"/>
    <connection from=":1_20" to="3" fromLane="0" toLane="1" dir="R" state="m"/>
    <connection from=":1_10" to="9" fromLane="0" toLane="2" via=":1_21_0" dir="l" state="m"/>
    <connection from=":1_21" to="9" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":1_11" to="13" fromLane="0" toLane="1" via=":1_22_0" dir="r" state="m"/>
    <connection from=":1_22" to="13" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":1_12" to="55" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1_13" to="3" fromLane="0" toLane="1" via=":1_23_0" dir="l" state="m"/>
    <connection from=":1_23" to="3" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":100_0" to="139" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":100_1" to="-101" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":100_2" to="-705" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":100_3" to="139" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":100_4" to="-101" fromLane="0" toLane="1" via=":100_7_0" dir="r" state="m"/>
    <connection from=":100_7" to="-101" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":100_4" to="-101" fromLane="1" toLane="2" via=":100_7_1" dir="r" state="m"/>
    <connection from=":100_7" to="-101" fromLane="1" toLane="2" dir="r" state="m"/>
    <connection from=":100_6" to="-705" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":102_0" to="-103" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":102_0" to="-103" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":102_2" to="1334" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1030_0" to="1337" fromLane="0" toLane="1" via=":1030_12_0" dir="r" state="m"/>
    <connection from=":1030_12" to="1337" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":1030_1" to="1339" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1030_2" to="1345" fromLane="0" toLane="1" via=":1030_13_0" dir="L" state="m"/>
    <connection from=":1030_13" to="1345" fromLane="0" toLane="1" dir="L" state="m"/>
    <connection from=":1030_3" to="-1031" fromLane="0" toLane="1" via=":1030_14_0" dir="R" state="m"/>
    <connection from=":1030_14" to="-1031" fromLane="0" toLane="1" dir="R" state="m"/>
    <connection from=":1030_4" to="1337" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1030_5" to="1339" fromLane="0" toLane="1" via=":1030_15_0" dir="l" state="m"/>
    <connection from=":1030_15" to="1339" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":1030_6" to="1345" fromLane="0" toLane="1" via=":1030_16_0" dir="r" state="m"/>
    <connection from=":1030_16" to="1345" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":1030_7" to="-1031" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1030_8" to="1337" fromLane="0" toLane="1" via=":1030_17_0" dir="l" state="m"/>
    <connection from=":1030_17" to="1337" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":1030_9" to="1339" fromLane="0" toLane="1" via=":1030_18_0" dir="r" state="m"/>
    <connection from=":1030_18" to="1339" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":1030_10" to="1345" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1030_11" to="-1031" fromLane="0" toLane="1" via=":1030_19_0" dir="l" state="m"/>
    <connection from=":1030_19" to="-1031" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":1035_0" to="-1036" fromLane="0" toLane="1" via=":1035_6_0" dir="r" state="m"/>
    <connection from=":1035_6" to="-1036" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":1035_1" to="1348" fromLane="0" toLane="1" via=":1035_7_0" dir="l" state="m"/>
    <connection from=":1035_7" to="1348" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":1035_2" to="1362" fromLane="0" toLane="1" via=":1035_8_0" dir="r" state="m"/>
    <connection from=":1035_8" to="1362" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":1035_3" to="-1036" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1035_4" to="1348" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1035_5" to="1362" fromLane="0" toLane="1" via=":1035_9_0" dir="l" state="m"/>
    <connection from=":1035_9" to="1362" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":1045_0" to="-1337" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":1045_1" to="-1046" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":1152_0" to="-1153" fromLane="0" toLane="1" via=":1152_16_0" dir="r" state="m"/>
    <connection from=":1152_16" to="-1153" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":1152_1" to="1378" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1152_1" to="1378" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1152_3" to="1376" fromLane="0" toLane="2" via=":1152_17_0" dir="l" state="m"/>
    <connection from=":1152_17" to="1376" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":1152_4" to="1386" fromLane="0" toLane="1" via=":1152_18_0" dir="r" state="m"/>
    <connection from=":1152_18" to="1386" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":1152_5" to="-1153" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1152_5" to="-1153" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1152_7" to="1378" fromLane="0" toLane="2" via=":1152_19_0" dir="l" state="m"/>
    <connection from=":1152_19" to="1378" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":1152_8" to="1376" fromLane="0" toLane="1" via=":1152_20_0" dir="r" state="m"/>
    <connection from=":1152_20" to="1376" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":1152_9" to="1386" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1152_9" to="1386" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1152_11" to="-1153" fromLane="0" toLane="2" via=":1152_21_0" dir="l" state="m"/>
    <connection from=":1152_21" to="-1153" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":1152_12" to="1378" fromLane="0" toLane="1" via=":1152_22_0" dir="r" state="m"/>
    <connection from=":1152_22" to="1378" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":1152_13" to="1376" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1152_13" to="1376" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1152_15" to="1386" fromLane="0" toLane="2" via=":1152_23_0" dir="l" state="m"/>
    <connection from=":1152_23" to="1386" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":1163_0" to="-1334" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1163_0" to="-1334" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1163_2" to="1496" fromLane="0" toLane="1" via=":1163_8_0" dir="l" state="m"/>
    <connection from=":1163_8" to="1496" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":1163_3" to="-1164" fromLane="0" toLane="1" via=":1163_9_0" dir="r" state="m"/>
    <connection from=":1163_9" to="-1164" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":1163_4" to="-1334" fromLane="0" toLane="2" via=":1163_10_0" dir="l" state="m"/>
    <connection from=":1163_10" to="-1334" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":1163_5" to="1496" fromLane="0" toLane="1" via=":1163_11_0" dir="r" state="m"/>
    <connection from=":1163_11" to="1496" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":1163_6" to="-1164" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1163_6" to="-1164" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":12_0" to="251" fromLane="0" toLane="1" via=":12_7_0" dir="r" state="m"/>
    <connection from=":12_7" to="251" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":12_1" to="1046" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":12_2" to="-13" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":12_2" to="-13" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":12_4" to="251" fromLane="0" toLane="1" via=":12_8_0" dir="l" state="m"/>
    <connection from=":12_8" to="251" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":12_5" to="1046" fromLane="0" toLane="1" via=":12_9_0" dir="r" state="m"/>
    <connection from=":12_9" to="1046" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":12_6" to="-13" fromLane="0" toLane="2" via=":12_10_0" dir="l" state="m"/>
    <connection from=":12_10" to="-13" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":138_0" to="-143" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":138_1" to="-139" fromLane="0" toLane="2" via=":138_6_0" dir="l" state="m"/>
    <connection from=":138_6" to="-139" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":138_2" to="152" fromLane="0" toLane="1" via=":138_7_0" dir="r" state="m"/>
    <connection from=":138_7" to="152" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":138_3" to="-143" fromLane="0" toLane="1" via=":138_8_0" dir="l" state="m"/>
    <connection from=":138_8" to="-143" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":138_4" to="-139" fromLane="0" toLane="1" via=":138_9_0" dir="r" state="m"/>
    <connection from=":138_9" to="-139" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":138_5" to="152" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":151_0" to="-367" fromLane="0" toLane="1" via=":151_13_0" dir="r" state="m"/>
    <connection from=":151_13" to="-367" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":151_1" to="-152" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":151_1" to="-152" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":151_3" to="554" fromLane="0" toLane="1" via=":151_14_0" dir="l" state="m"/>
    <connection from=":151_14" to="554" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":151_4" to="256" fromLane="0" toLane="1" via=":151_15_0" dir="r" state="m"/>
    <connection from=":151_15" to="256" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":151_5" to="-367" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":151_6" to="-152" fromLane="0" toLane="2" via=":151_16_0" dir="l" state="m"/>
    <connection from=":151_16" to="-152" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":151_7" to="554" fromLane="0" toLane="1" via=":151_17_0" dir="r" state="m"/>
    <connection from=":151_17" to="554" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":151_8" to="256" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":151_9" to="-367" fromLane="0" toLane="1" via=":151_18_0" dir="l" state="m"/>
    <connection from=":151_18" to="-367" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":151_10" to="-152" fromLane="0" toLane="1" via=":151_19_0" dir="r" state="m"/>
    <connection from=":151_19" to="-152" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":151_11" to="554" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":151_12" to="256" fromLane="0" toLane="1" via=":151_20_0" dir="l" state="m"/>
    <connection from=":151_20" to="256" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":168_0" to="-169" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":168_1" to="186" fromLane="0" toLane="1" via=":168_6_0" dir="l" state="m"/>
    <connection from=":168_6" to="186" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":168_2" to="1036" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":168_3" to="-169" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":168_4" to="186" fromLane="0" toLane="1" via=":168_7_0" dir="r" state="m"/>
    <connection from=":168_7" to="186" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":168_5" to="1036" fromLane="0" toLane="2" dir="s" state="M"/>
    <connection from=":175_0" to="723" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":175_0" to="723" fromLane="1" toLane="2" dir="l" state="M"/>
    <connection from=":175_2" to="-176" fromLane="0" toLane="1" via=":175_3_0" dir="r" state="m"/>
    <connection from=":175_3" to="-176" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":185_0" to="717" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":185_0" to="717" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":185_2" to="-186" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":2_0" to="-3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":2_0" to="-3" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":2_2" to="169" fromLane="0" toLane="1" via=":2_7_0" dir="l" state="m"/>
    <connection from=":2_7" to="169" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":2_3" to="95" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":2_4" to="-3" fromLane="0" toLane="2" dir="s" state="M"/>
    <connection from=":2_5" to="169" fromLane="0" toLane="1" via=":2_8_0" dir="R" state="m"/>
    <connection from=":2_8" to="169" fromLane="0" toLane="1" dir="R" state="m"/>
    <connection from=":2_6" to="95" fromLane="0" toLane="2" dir="s" state="M"/>
    <connection from=":250_0" to="1369" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":250_1" to="-251" fromLane="0" toLane="2" via=":250_6_0" dir="l" state="m"/>
    <connection from=":250_6" to="-251" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":250_2" to="-263" fromLane="0" toLane="1" via=":250_7_0" dir="r" state="m"/>
    <connection from=":250_7" to="-263" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":250_3" to="1369" fromLane="0" toLane="1" via=":250_8_0" dir="l" state="m"/>
    <connection from=":250_8" to="1369" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":250_4" to="-251" fromLane="0" toLane="1" via=":250_9_0" dir="r" state="m"/>
    <connection from=":250_9" to="-251" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":250_5" to="-263" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":255_0" to="281" fromLane="0" toLane="1" via=":255_14_0" dir="r" state="m"/>
    <connection from=":255_14" to="281" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":255_1" to="269" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":255_1" to="269" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":255_3" to="-256" fromLane="0" toLane="2" via=":255_15_0" dir="l" state="m"/>
    <connection from=":255_15" to="-256" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":255_4" to="273" fromLane="0" toLane="1" via=":255_16_0" dir="r" state="m"/>
    <connection from=":255_16" to="273" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":255_5" to="281" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":255_6" to="269" fromLane="0" toLane="2" via=":255_17_0" dir="l" state="m"/>
    <connection from=":255_17" to="269" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":255_7" to="-256" fromLane="0" toLane="1" via=":255_18_0" dir="r" state="m"/>
    <connection from=":255_18" to="-256" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":255_8" to="273" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":255_9" to="281" fromLane="0" toLane="1" via=":255_19_0" dir="l" state="m"/>
    <connection from=":255_19" to="281" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":255_10" to="269" fromLane="0" toLane="1" via=":255_20_0" dir="r" state="m"/>
    <connection from=":255_20" to="269" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":255_11" to="-256" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":255_11" to="-256" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":255_13" to="273" fromLane="0" toLane="1" via=":255_21_0" dir="l" state="m"/>
    <connection from=":255_21" to="273" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":268_0" to="293" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":268_1" to="299" fromLane="0" toLane="1" via=":268_8_0" dir="l" state="m"/>
    <connection from=":268_8" to="299" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":268_2" to="-269" fromLane="0" toLane="1" via=":268_9_0" dir="r" state="m"/>
    <connection from=":268_9" to="-269" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":268_2" to="-269" fromLane="1" toLane="2" via=":268_9_1" dir="r" state="m"/>
    <connection from=":268_9" to="-269" fromLane="1" toLane="2" dir="r" state="m"/>
    <connection from=":268_4" to="293" fromLane="0" toLane="1" via=":268_10_0" dir="l" state="m"/>
    <connection from=":268_10" to="293" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":268_5" to="299" fromLane="0" toLane="1" via=":268_11_0" dir="r" state="m"/>
    <connection from=":268_11" to="299" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":268_6" to="-269" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":268_6" to="-269" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":272_0" to="-273" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":272_1" to="307" fromLane="0" toLane="2" via=":272_6_0" dir="l" state="m"/>
    <connection from=":272_6" to="307" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":272_2" to="305" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":272_3" to="-273" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":272_4" to="307" fromLane="0" toLane="1" via=":272_7_0" dir="r" state="m"/>
    <connection from=":272_7" to="307" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":272_5" to="305" fromLane="0" toLane="2" dir="s" state="M"/>
    <connection from=":280_0" to="313" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":280_1" to="-281" fromLane="0" toLane="2" dir="L" state="M"/>
    <connection from=":280_2" to="355" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":280_3" to="311" fromLane="0" toLane="1" via=":280_12_0" dir="r" state="m"/>
    <connection from=":280_12" to="311" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":280_4" to="313" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":280_5" to="-281" fromLane="0" toLane="2" via=":280_13_0" dir="l" state="m"/>
    <connection from=":280_13" to="-281" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":280_6" to="355" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":280_7" to="311" fromLane="0" toLane="2" dir="R" state="M"/>
    <connection from=":280_8" to="313" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":280_9" to="-281" fromLane="0" toLane="1" via=":280_14_0" dir="r" state="m"/>
    <connection from=":280_14" to="-281" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":280_10" to="355" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":280_11" to="311" fromLane="0" toLane="2" via=":280_15_0" dir="l" state="m"/>
    <connection from=":280_15" to="311" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":292_0" to="567" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":292_1" to="-293" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":292_2" to="-600" fromLane="0" toLane="1" via=":292_6_0" dir="r" state="m"/>
    <connection from=":292_6" to="-600" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":292_3" to="567" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":292_4" to="-293" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":292_5" to="-600" fromLane="0" toLane="1" via=":292_7_0" dir="l" state="m"/>
    <connection from=":292_7" to="-600" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":298_0" to="846" fromLane="0" toLane="1" via=":298_15_0" dir="r" state="m"/>
    <connection from=":298_15" to="846" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":298_1" to="880" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":298_1" to="880" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":298_3" to="367" fromLane="0" toLane="1" via=":298_16_0" dir="l" state="m"/>
    <connection from=":298_16" to="367" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":298_4" to="-299" fromLane="0" toLane="1" via=":298_17_0" dir="r" state="m"/>
    <connection from=":298_17" to="-299" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":298_5" to="846" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":298_5" to="846" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":298_7" to="880" fromLane="0" toLane="2" via=":298_18_0" dir="l" state="m"/>
    <connection from=":298_18" to="880" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":298_8" to="367" fromLane="0" toLane="1" via=":298_19_0" dir="r" state="m"/>
    <connection from=":298_19" to="367" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":298_9" to="-299" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":298_9" to="-299" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":298_11" to="846" fromLane="0" toLane="2" via=":298_20_0" dir="l" state="m"/>
    <connection from=":298_20" to="846" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":298_12" to="880" fromLane="0" toLane="1" via=":298_21_0" dir="r" state="m"/>
    <connection from=":298_21" to="880" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":298_13" to="367" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":298_14" to="-299" fromLane="0" toLane="2" via=":298_22_0" dir="l" state="m"/>
    <connection from=":298_22" to="-299" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":304_0" to="-305" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":304_0" to="-305" fromLane="1" toLane="2" dir="l" state="M"/>
    <connection from=":304_2" to="884" fromLane="0" toLane="1" via=":304_4_0" dir="r" state="m"/>
    <connection from=":304_4" to="884" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":304_2" to="884" fromLane="1" toLane="2" via=":304_4_1" dir="r" state="m"/>
    <connection from=":304_4" to="884" fromLane="1" toLane="2" dir="r" state="m"/>
    <connection from=":306_0" to="-307" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":306_1" to="391" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":306_2" to="373" fromLane="0" toLane="1" via=":306_7_0" dir="r" state="m"/>
    <connection from=":306_7" to="373" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":306_3" to="-307" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":306_4" to="391" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":306_4" to="391" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":306_6" to="373" fromLane="0" toLane="2" via=":306_8_0" dir="l" state="m"/>
    <connection from=":306_8" to="373" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":310_0" to="591" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":310_1" to="-311" fromLane="0" toLane="1" via=":310_2_0" dir="r" state="m"/>
    <connection from=":310_2" to="-311" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":312_0" to="497" fromLane="0" toLane="1" via=":312_14_0" dir="r" state="m"/>
    <connection from=":312_14" to="497" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":312_1" to="541" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":312_1" to="541" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":312_3" to="-313" fromLane="0" toLane="1" via=":312_15_0" dir="l" state="m"/>
    <connection from=":312_15" to="-313" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":312_4" to="499" fromLane="0" toLane="1" via=":312_16_0" dir="r" state="m"/>
    <connection from=":312_16" to="499" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":312_5" to="497" fromLane="0" toLane="2" via=":312_17_0" dir="R" state="m"/>
    <connection from=":312_17" to="497" fromLane="0" toLane="2" dir="R" state="m"/>
    <connection from=":312_6" to="541" fromLane="0" toLane="2" dir="s" state="M"/>
    <connection from=":312_7" to="-313" fromLane="0" toLane="1" via=":312_18_0" dir="R" state="m"/>
    <connection from=":312_18" to="-313" fromLane="0" toLane="1" dir="R" state="m"/>
    <connection from=":312_8" to="499" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":312_8" to="499" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":312_10" to="497" fromLane="0" toLane="2" via=":312_19_0" dir="l" state="m"/>
    <connection from=":312_19" to="497" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":312_11" to="541" fromLane="0" toLane="1" via=":312_20_0" dir="r" state="m"/>
    <connection from=":312_20" to="541" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":312_12" to="-313" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":312_13" to="499" fromLane="0" toLane="2" via=":312_21_0" dir="l" state="m"/>
    <connection from=":312_21" to="499" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":372_0" to="-373" fromLane="0" toLane="1" via=":372_7_0" dir="r" state="m"/>
    <connection from=":372_7" to="-373" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":372_1" to="896" fromLane="0" toLane="2" via=":372_8_0" dir="l" state="m"/>
    <connection from=":372_8" to="896" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":372_2" to="886" fromLane="0" toLane="1" via=":372_9_0" dir="r" state="m"/>
    <connection from=":372_9" to="886" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":372_3" to="-373" fromLane="0" toLane="1" via=":372_10_0" dir="l" state="m"/>
    <connection from=":372_10" to="-373" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":372_4" to="896" fromLane="0" toLane="1" via=":372_11_0" dir="r" state="m"/>
    <connection from=":372_11" to="896" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":372_4" to="896" fromLane="1" toLane="2" via=":372_11_1" dir="r" state="m"/>
    <connection from=":372_11" to="896" fromLane="1" toLane="2" dir="r" state="m"/>
    <connection from=":372_6" to="886" fromLane="0" toLane="1" via=":372_12_0" dir="l" state="m"/>
    <connection from=":372_12" to="886" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":390_0" to="572" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":390_0" to="572" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":390_2" to="590" fromLane="0" toLane="1" via=":390_7_0" dir="l" state="m"/>
    <connection from=":390_7" to="590" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":390_3" to="-391" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":390_4" to="572" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":390_5" to="590" fromLane="0" toLane="1" via=":390_8_0" dir="r" state="m"/>
    <connection from=":390_8" to="590" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":390_6" to="-391" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":498_0" to="597" fromLane="0" toLane="1" via=":498_15_0" dir="r" state="m"/>
    <connection from=":498_15" to="597" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":498_1" to="-499" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":498_1" to="-499" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":498_3" to="-591" fromLane="0" toLane="2" via=":498_16_0" dir="l" state="m"/>
    <connection from=":498_16" to="-591" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":498_4" to="599" fromLane="0" toLane="1" via=":498_17_0" dir="r" state="m"/>
    <connection from=":498_17" to="599" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":498_5" to="597" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":498_5" to="597" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":498_7" to="-499" fromLane="0" toLane="2" via=":498_18_0" dir="l" state="m"/>
    <connection from=":498_18" to="-499" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":498_8" to="-591" fromLane="0" toLane="1" via=":498_19_0" dir="r" state="m"/>
    <connection from=":498_19" to="-591" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":498_9" to="599" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":498_10" to="597" fromLane="0" toLane="2" via=":498_20_0" dir="l" state="m"/>
    <connection from=":498_20" to="597" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":498_11" to="-499" fromLane="0" toLane="1" via=":498_21_0" dir="r" state="m"/>
    <connection from=":498_21" to="-499" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":498_12" to="-591" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":498_12" to="-591" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":498_14" to="599" fromLane="0" toLane="1" via=":498_22_0" dir="l" state="m"/>
    <connection from=":498_22" to="599" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":54_0" to="-55" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":54_0" to="-55" fromLane="1" toLane="2" dir="l" state="M"/>
    <connection from=":54_2" to="176" fromLane="0" toLane="1" via=":54_3_0" dir="r" state="m"/>
    <connection from=":54_3" to="176" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":540_0" to="602" fromLane="0" toLane="1" via=":540_6_0" dir="r" state="m"/>
    <connection from=":540_6" to="602" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":540_1" to="600" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":540_2" to="-541" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":540_3" to="602" fromLane="0" toLane="1" via=":540_7_0" dir="l" state="m"/>
    <connection from=":540_7" to="602" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":540_4" to="600" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":540_5" to="-541" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":553_0" to="-554" fromLane="0" toLane="1" via=":553_7_0" dir="r" state="m"/>
    <connection from=":553_7" to="-554" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":553_0" to="-554" fromLane="1" toLane="2" via=":553_7_1" dir="r" state="m"/>
    <connection from=":553_7" to="-554" fromLane="1" toLane="2" dir="r" state="m"/>
    <connection from=":553_2" to="705" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":553_3" to="-572" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":553_4" to="-554" fromLane="0" toLane="2" via=":553_8_0" dir="l" state="m"/>
    <connection from=":553_8" to="-554" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":553_5" to="705" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":553_6" to="-572" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":589_0" to="-590" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":589_1" to="1224" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":601_0" to="1004" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":601_0" to="1004" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":601_2" to="1012" fromLane="0" toLane="2" via=":601_7_0" dir="L" state="m"/>
    <connection from=":601_7" to="1012" fromLane="0" toLane="2" dir="L" state="m"/>
    <connection from=":601_3" to="-602" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":601_4" to="1004" fromLane="0" toLane="2" via=":601_8_0" dir="l" state="m"/>
    <connection from=":601_8" to="1004" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":601_5" to="1012" fromLane="0" toLane="1" via=":601_9_0" dir="r" state="m"/>
    <connection from=":601_9" to="1012" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":601_6" to="-602" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":716_0" to="-723" fromLane="0" toLane="1" via=":716_13_0" dir="r" state="m"/>
    <connection from=":716_13" to="-723" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":716_1" to="1031" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":716_2" to="1029" fromLane="0" toLane="1" via=":716_14_0" dir="l" state="m"/>
    <connection from=":716_14" to="1029" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":716_3" to="-717" fromLane="0" toLane="1" via=":716_15_0" dir="r" state="m"/>
    <connection from=":716_15" to="-717" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":716_4" to="-723" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":716_5" to="1031" fromLane="0" toLane="1" via=":716_16_0" dir="l" state="m"/>
    <connection from=":716_16" to="1031" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":716_6" to="1029" fromLane="0" toLane="1" via=":716_17_0" dir="r" state="m"/>
    <connection from=":716_17" to="1029" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":716_7" to="-717" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":716_7" to="-717" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":716_9" to="-723" fromLane="0" toLane="1" via=":716_18_0" dir="l" state="m"/>
    <connection from=":716_18" to="-723" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":716_10" to="1031" fromLane="0" toLane="1" via=":716_19_0" dir="r" state="m"/>
    <connection from=":716_19" to="1031" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":716_11" to="1029" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":716_12" to="-717" fromLane="0" toLane="2" via=":716_20_0" dir="l" state="m"/>
    <connection from=":716_20" to="-717" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":8_0" to="263" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":8_0" to="263" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":8_2" to="-9" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":8_3" to="143" fromLane="0" toLane="1" via=":8_7_0" dir="r" state="m"/>
    <connection from=":8_7" to="143" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":8_4" to="263" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":8_5" to="-9" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":8_6" to="143" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":883_0" to="-884" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":883_1" to="-886" fromLane="0" toLane="2" via=":883_6_0" dir="l" state="m"/>
    <connection from=":883_6" to="-886" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":883_2" to="1153" fromLane="0" toLane="1" via=":883_7_0" dir="r" state="m"/>
    <connection from=":883_7" to="1153" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":883_3" to="-884" fromLane="0" toLane="1" via=":883_8_0" dir="l" state="m"/>
    <connection from=":883_8" to="-884" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":883_4" to="-886" fromLane="0" toLane="1" via=":883_9_0" dir="r" state="m"/>
    <connection from=":883_9" to="-886" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":883_5" to="1153" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":895_0" to="-896" fromLane="0" toLane="1" via=":895_9_0" dir="r" state="m"/>
    <connection from=":895_9" to="-896" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":895_1" to="1164" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":895_1" to="1164" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":895_3" to="1174" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":895_3" to="1174" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":895_5" to="-896" fromLane="0" toLane="1" via=":895_10_0" dir="l" state="m"/>
    <connection from=":895_10" to="-896" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":895_6" to="1164" fromLane="0" toLane="1" via=":895_11_0" dir="r" state="m"/>
    <connection from=":895_11" to="1164" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":895_6" to="1164" fromLane="1" toLane="2" via=":895_11_1" dir="r" state="m"/>
    <connection from=":895_11" to="1164" fromLane="1" toLane="2" dir="r" state="m"/>
    <connection from=":895_8" to="1174" fromLane="0" toLane="2" via=":895_12_0" dir="l" state="m"/>
    <connection from=":895_12" to="1174" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":94_0" to="101" fromLane="0" toLane="1" via=":94_8_0" dir="r" state="m"/>
    <connection from=":94_8" to="101" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":94_1" to="-95" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":94_1" to="-95" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":94_3" to="103" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":94_4" to="101" fromLane="0" toLane="1" via=":94_9_0" dir="l" state="m"/>
    <connection from=":94_9" to="101" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":94_5" to="-95" fromLane="0" toLane="1" via=":94_10_0" dir="r" state="m"/>
    <connection from=":94_10" to="-95" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":94_5" to="-95" fromLane="1" toLane="2" via=":94_10_1" dir="r" state="m"/>
    <connection from=":94_10" to="-95" fromLane="1" toLane="2" dir="r" state="m"/>
    <connection from=":94_7" to="103" fromLane="0" toLane="1" via=":94_11_0" dir="l" state="m"/>
    <connection from=":94_11" to="103" fromLane="0" toLane="1" dir="l" state="m"/>

    <connection from=":1_c0" to=":1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1_c1" to=":1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1_c2" to=":1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1_c3" to=":1_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1_w0" to=":1_c3" fromLane="0" toLane="0" tl="1" linkIndex="17" dir="s" state="M"/>
    <connection from=":1_w0" to="9" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-3" to=":1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1_w1" to=":1_c0" fromLane="0" toLane="0" tl="1" linkIndex="14" dir="s" state="M"/>
    <connection from=":1_w1" to="3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-55" to=":1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1_w2" to=":1_c1" fromLane="0" toLane="0" tl="1" linkIndex="15" dir="s" state="M"/>
    <connection from=":1_w2" to="55" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-13" to=":1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1_w3" to=":1_c2" fromLane="0" toLane="0" tl="1" linkIndex="16" dir="s" state="M"/>
    <connection from=":1_w3" to="13" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-9" to=":1_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":100_c0" to=":100_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":100_c1" to=":100_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":100_c2" to=":100_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":100_w0" to=":100_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":100_w0" to="139" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="705" to=":100_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":100_w1" to=":100_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":100_w1" to="-705" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="101" to=":100_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":100_w2" to=":100_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":100_w2" to="-101" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-139" to=":100_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1003_w0" to="-1004" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1004" to=":1003_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1011_w0" to="-1012" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1012" to=":1011_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":102_c0" to=":102_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":102_w0" to="-103" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1334" to=":102_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":102_w1" to=":102_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":102_w1" to="1334" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="103" to=":102_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1028_w0" to="-1029" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1029" to=":1028_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1030_c0" to=":1030_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1030_c1" to=":1030_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1030_c2" to=":1030_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1030_c3" to=":1030_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1030_w0" to=":1030_c3" fromLane="0" toLane="0" tl="1030" linkIndex="15" dir="s" state="M"/>
    <connection from=":1030_w0" to="1337" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1031" to=":1030_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1030_w1" to=":1030_c0" fromLane="0" toLane="0" tl="1030" linkIndex="12" dir="s" state="M"/>
    <connection from=":1030_w1" to="-1031" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1345" to=":1030_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1030_w2" to=":1030_c1" fromLane="0" toLane="0" tl="1030" linkIndex="13" dir="s" state="M"/>
    <connection from=":1030_w2" to="1345" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1339" to=":1030_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1030_w3" to=":1030_c2" fromLane="0" toLane="0" tl="1030" linkIndex="14" dir="s" state="M"/>
    <connection from=":1030_w3" to="1339" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1337" to=":1030_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1035_c0" to=":1035_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1035_c1" to=":1035_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1035_c2" to=":1035_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1035_w0" to=":1035_c2" fromLane="0" toLane="0" tl="1035" linkIndex="8" dir="s" state="M"/>
    <connection from=":1035_w0" to="-1036" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1362" to=":1035_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1035_w1" to=":1035_c0" fromLane="0" toLane="0" tl="1035" linkIndex="6" dir="s" state="M"/>
    <connection from=":1035_w1" to="1362" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1348" to=":1035_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1035_w2" to=":1035_c1" fromLane="0" toLane="0" tl="1035" linkIndex="7" dir="s" state="M"/>
    <connection from=":1035_w2" to="1348" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1036" to=":1035_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1045_c0" to=":1045_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1045_w0" to="-1337" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1046" to=":1045_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1045_w1" to=":1045_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1045_w1" to="-1046" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1337" to=":1045_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1152_c0" to=":1152_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1152_c1" to=":1152_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1152_c2" to=":1152_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1152_c3" to=":1152_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1152_w0" to=":1152_c3" fromLane="0" toLane="0" tl="1152" linkIndex="19" dir="s" state="M"/>
    <connection from=":1152_w0" to="-1153" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1386" to=":1152_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1152_w1" to=":1152_c0" fromLane="0" toLane="0" tl="1152" linkIndex="16" dir="s" state="M"/>
    <connection from=":1152_w1" to="1386" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1376" to=":1152_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1152_w2" to=":1152_c1" fromLane="0" toLane="0" tl="1152" linkIndex="17" dir="s" state="M"/>
    <connection from=":1152_w2" to="1376" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1378" to=":1152_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1152_w3" to=":1152_c2" fromLane="0" toLane="0" tl="1152" linkIndex="18" dir="s" state="M"/>
    <connection from=":1152_w3" to="1378" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1153" to=":1152_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1163_c0" to=":1163_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1163_c1" to=":1163_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1163_c2" to=":1163_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1163_w0" to=":1163_c2" fromLane="0" toLane="0" tl="1163" linkIndex="10" dir="s" state="M"/>
    <connection from=":1163_w0" to="-1334" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1164" to=":1163_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1163_w1" to=":1163_c0" fromLane="0" toLane="0" tl="1163" linkIndex="8" dir="s" state="M"/>
    <connection from=":1163_w1" to="-1164" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1496" to=":1163_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1163_w2" to=":1163_c1" fromLane="0" toLane="0" tl="1163" linkIndex="9" dir="s" state="M"/>
    <connection from=":1163_w2" to="1496" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1334" to=":1163_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1173_w0" to="-1174" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1174" to=":1173_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":12_c0" to=":12_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":12_c1" to=":12_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":12_c2" to=":12_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":12_w0" to=":12_c2" fromLane="0" toLane="0" tl="12" linkIndex="9" dir="s" state="M"/>
    <connection from=":12_w0" to="251" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="13" to=":12_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":12_w1" to=":12_c0" fromLane="0" toLane="0" tl="12" linkIndex="7" dir="s" state="M"/>
    <connection from=":12_w1" to="-13" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1046" to=":12_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":12_w2" to=":12_c1" fromLane="0" toLane="0" tl="12" linkIndex="8" dir="s" state="M"/>
    <connection from=":12_w2" to="1046" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-251" to=":12_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1223_w0" to="-1224" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1224" to=":1223_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1338_w0" to="-1339" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1339" to=":1338_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1344_w0" to="-1345" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1345" to=":1344_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1347_w0" to="-1348" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1348" to=":1347_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1361_w0" to="-1362" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1362" to=":1361_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1368_w0" to="-1369" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1369" to=":1368_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1375_w0" to="-1376" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1376" to=":1375_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1377_w0" to="-1378" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1378" to=":1377_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":138_c0" to=":138_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":138_c1" to=":138_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":138_c2" to=":138_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":138_w0" to=":138_c2" fromLane="0" toLane="0" tl="138" linkIndex="8" dir="s" state="M"/>
    <connection from=":138_w0" to="-143" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-152" to=":138_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":138_w1" to=":138_c0" fromLane="0" toLane="0" tl="138" linkIndex="6" dir="s" state="M"/>
    <connection from=":138_w1" to="152" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="139" to=":138_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":138_w2" to=":138_c1" fromLane="0" toLane="0" tl="138" linkIndex="7" dir="s" state="M"/>
    <connection from=":138_w2" to="-139" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="143" to=":138_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1385_w0" to="-1386" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1386" to=":1385_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1495_w0" to="-1496" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1496" to=":1495_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":151_c0" to=":151_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":151_c1" to=":151_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":151_c2" to=":151_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":151_c3" to=":151_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":151_w0" to=":151_c3" fromLane="0" toLane="0" tl="151" linkIndex="16" dir="s" state="M"/>
    <connection from=":151_w0" to="-367" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-256" to=":151_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":151_w1" to=":151_c0" fromLane="0" toLane="0" tl="151" linkIndex="13" dir="s" state="M"/>
    <connection from=":151_w1" to="256" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-554" to=":151_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":151_w2" to=":151_c1" fromLane="0" toLane="0" tl="151" linkIndex="14" dir="s" state="M"/>
    <connection from=":151_w2" to="554" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="152" to=":151_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":151_w3" to=":151_c2" fromLane="0" toLane="0" tl="151" linkIndex="15" dir="s" state="M"/>
    <connection from=":151_w3" to="-152" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="367" to=":151_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":168_c0" to=":168_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":168_c1" to=":168_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":168_c2" to=":168_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":168_w0" to=":168_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":168_w0" to="-169" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1036" to=":168_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":168_w1" to=":168_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":168_w1" to="1036" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-186" to=":168_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":168_w2" to=":168_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":168_w2" to="186" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="169" to=":168_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":175_c0" to=":175_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":175_w0" to="723" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="176" to=":175_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":175_w1" to=":175_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":175_w1" to="-176" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-723" to=":175_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":185_c0" to=":185_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":185_w0" to="717" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="186" to=":185_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":185_w1" to=":185_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":185_w1" to="-186" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-717" to=":185_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2_c0" to=":2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2_c1" to=":2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2_c2" to=":2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2_w0" to=":2_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":2_w0" to="-3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-95" to=":2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2_w1" to=":2_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":2_w1" to="95" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-169" to=":2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2_w2" to=":2_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":2_w2" to="169" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="3" to=":2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":250_c0" to=":250_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":250_c1" to=":250_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":250_c2" to=":250_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":250_w0" to=":250_c2" fromLane="0" toLane="0" tl="250" linkIndex="8" dir="s" state="M"/>
    <connection from=":250_w0" to="1369" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="263" to=":250_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":250_w1" to=":250_c0" fromLane="0" toLane="0" tl="250" linkIndex="6" dir="s" state="M"/>
    <connection from=":250_w1" to="-263" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="251" to=":250_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":250_w2" to=":250_c1" fromLane="0" toLane="0" tl="250" linkIndex="7" dir="s" state="M"/>
    <connection from=":250_w2" to="-251" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1369" to=":250_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":255_c0" to=":255_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":255_c1" to=":255_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":255_c2" to=":255_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":255_c3" to=":255_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":255_w0" to=":255_c3" fromLane="0" toLane="0" tl="255" linkIndex="17" dir="s" state="M"/>
    <connection from=":255_w0" to="281" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-273" to=":255_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":255_w1" to=":255_c0" fromLane="0" toLane="0" tl="255" linkIndex="14" dir="s" state="M"/>
    <connection from=":255_w1" to="273" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="256" to=":255_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":255_w2" to=":255_c1" fromLane="0" toLane="0" tl="255" linkIndex="15" dir="s" state="M"/>
    <connection from=":255_w2" to="-256" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-269" to=":255_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":255_w3" to=":255_c2" fromLane="0" toLane="0" tl="255" linkIndex="16" dir="s" state="M"/>
    <connection from=":255_w3" to="269" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-281" to=":255_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":268_c0" to=":268_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":268_c1" to=":268_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":268_c2" to=":268_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":268_w0" to=":268_c2" fromLane="0" toLane="0" tl="268" linkIndex="10" dir="s" state="M"/>
    <connection from=":268_w0" to="293" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="269" to=":268_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":268_w1" to=":268_c0" fromLane="0" toLane="0" tl="268" linkIndex="8" dir="s" state="M"/>
    <connection from=":268_w1" to="-269" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-299" to=":268_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":268_w2" to=":268_c1" fromLane="0" toLane="0" tl="268" linkIndex="9" dir="s" state="M"/>
    <connection from=":268_w2" to="299" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-293" to=":268_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":272_c0" to=":272_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":272_c1" to=":272_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":272_c2" to=":272_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":272_w0" to=":272_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":272_w0" to="-273" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-305" to=":272_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":272_w1" to=":272_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":272_w1" to="305" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-307" to=":272_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":272_w2" to=":272_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":272_w2" to="307" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="273" to=":272_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":280_c0" to=":280_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":280_c1" to=":280_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":280_c2" to=":280_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":280_c3" to=":280_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":280_w0" to=":280_c3" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":280_w0" to="313" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-311" to=":280_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":280_w1" to=":280_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":280_w1" to="311" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-355" to=":280_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":280_w2" to=":280_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":280_w2" to="355" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="281" to=":280_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":280_w3" to=":280_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":280_w3" to="-281" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-313" to=":280_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":292_c0" to=":292_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":292_c1" to=":292_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":292_c2" to=":292_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":292_w0" to=":292_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":292_w0" to="567" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="600" to=":292_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":292_w1" to=":292_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":292_w1" to="-600" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="293" to=":292_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":292_w2" to=":292_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":292_w2" to="-293" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-567" to=":292_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":298_c0" to=":298_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":298_c1" to=":298_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":298_c2" to=":298_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":298_c3" to=":298_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":298_w0" to=":298_c3" fromLane="0" toLane="0" tl="298" linkIndex="18" dir="s" state="M"/>
    <connection from=":298_w0" to="846" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="299" to=":298_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":298_w1" to=":298_c0" fromLane="0" toLane="0" tl="298" linkIndex="15" dir="s" state="M"/>
    <connection from=":298_w1" to="-299" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-367" to=":298_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":298_w2" to=":298_c1" fromLane="0" toLane="0" tl="298" linkIndex="16" dir="s" state="M"/>
    <connection from=":298_w2" to="367" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-880" to=":298_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":298_w3" to=":298_c2" fromLane="0" toLane="0" tl="298" linkIndex="17" dir="s" state="M"/>
    <connection from=":298_w3" to="880" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-846" to=":298_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":304_c0" to=":304_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":304_w0" to="-305" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-884" to=":304_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":304_w1" to=":304_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":304_w1" to="884" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="305" to=":304_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":306_c0" to=":306_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":306_c1" to=":306_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":306_c2" to=":306_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":306_w0" to=":306_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":306_w0" to="-307" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-373" to=":306_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":306_w1" to=":306_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":306_w1" to="373" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-391" to=":306_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":306_w2" to=":306_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":306_w2" to="391" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="307" to=":306_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":310_c0" to=":310_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":310_w0" to="591" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="311" to=":310_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":310_w1" to=":310_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":310_w1" to="-311" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-591" to=":310_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":312_c0" to=":312_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":312_c1" to=":312_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":312_c2" to=":312_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":312_c3" to=":312_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":312_w0" to=":312_c3" fromLane="0" toLane="0" tl="312" linkIndex="17" dir="s" state="M"/>
    <connection from=":312_w0" to="497" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-499" to=":312_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":312_w1" to=":312_c0" fromLane="0" toLane="0" tl="312" linkIndex="14" dir="s" state="M"/>
    <connection from=":312_w1" to="499" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="313" to=":312_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":312_w2" to=":312_c1" fromLane="0" toLane="0" tl="312" linkIndex="15" dir="s" state="M"/>
    <connection from=":312_w2" to="-313" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-541" to=":312_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":312_w3" to=":312_c2" fromLane="0" toLane="0" tl="312" linkIndex="16" dir="s" state="M"/>
    <connection from=":312_w3" to="541" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-497" to=":312_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":354_w0" to="-355" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="355" to=":354_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":372_c0" to=":372_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":372_c1" to=":372_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":372_c2" to=":372_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":372_w0" to=":372_c2" fromLane="0" toLane="0" tl="372" linkIndex="9" dir="s" state="M"/>
    <connection from=":372_w0" to="-373" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-886" to=":372_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":372_w1" to=":372_c0" fromLane="0" toLane="0" tl="372" linkIndex="7" dir="s" state="M"/>
    <connection from=":372_w1" to="886" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-896" to=":372_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":372_w2" to=":372_c1" fromLane="0" toLane="0" tl="372" linkIndex="8" dir="s" state="M"/>
    <connection from=":372_w2" to="896" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="373" to=":372_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":390_c0" to=":390_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":390_c1" to=":390_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":390_c2" to=":390_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":390_w0" to=":390_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":390_w0" to="572" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="391" to=":390_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":390_w1" to=":390_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":390_w1" to="-391" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-590" to=":390_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":390_w2" to=":390_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":390_w2" to="590" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-572" to=":390_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":496_w0" to="-497" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="497" to=":496_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":498_c0" to=":498_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":498_c1" to=":498_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":498_c2" to=":498_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":498_c3" to=":498_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":498_w0" to=":498_c3" fromLane="0" toLane="0" tl="498" linkIndex="18" dir="s" state="M"/>
    <connection from=":498_w0" to="597" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-599" to=":498_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":498_w1" to=":498_c0" fromLane="0" toLane="0" tl="498" linkIndex="15" dir="s" state="M"/>
    <connection from=":498_w1" to="599" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="591" to=":498_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":498_w2" to=":498_c1" fromLane="0" toLane="0" tl="498" linkIndex="16" dir="s" state="M"/>
    <connection from=":498_w2" to="-591" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="499" to=":498_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":498_w3" to=":498_c2" fromLane="0" toLane="0" tl="498" linkIndex="17" dir="s" state="M"/>
    <connection from=":498_w3" to="-499" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-597" to=":498_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":54_c0" to=":54_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":54_w0" to="-55" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-176" to=":54_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":54_w1" to=":54_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":54_w1" to="176" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="55" to=":54_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":540_c0" to=":540_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":540_c1" to=":540_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":540_c2" to=":540_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":540_w0" to=":540_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":540_w0" to="602" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="541" to=":540_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":540_w1" to=":540_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":540_w1" to="-541" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-600" to=":540_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":540_w2" to=":540_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":540_w2" to="600" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-602" to=":540_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":553_c0" to=":553_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":553_c1" to=":553_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":553_c2" to=":553_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":553_w0" to=":553_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":553_w0" to="-554" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="572" to=":553_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":553_w1" to=":553_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":553_w1" to="-572" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-705" to=":553_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":553_w2" to=":553_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":553_w2" to="705" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="554" to=":553_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":566_w0" to="-567" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="567" to=":566_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":589_c0" to=":589_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":589_w0" to="-590" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1224" to=":589_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":589_w1" to=":589_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":589_w1" to="1224" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="590" to=":589_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":596_w0" to="-597" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="597" to=":596_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":598_w0" to="-599" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="599" to=":598_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":601_c0" to=":601_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":601_c1" to=":601_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":601_c2" to=":601_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":601_w0" to=":601_c2" fromLane="0" toLane="0" tl="601" linkIndex="9" dir="s" state="M"/>
    <connection from=":601_w0" to="1004" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="602" to=":601_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":601_w1" to=":601_c0" fromLane="0" toLane="0" tl="601" linkIndex="7" dir="s" state="M"/>
    <connection from=":601_w1" to="-602" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1012" to=":601_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":601_w2" to=":601_c1" fromLane="0" toLane="0" tl="601" linkIndex="8" dir="s" state="M"/>
    <connection from=":601_w2" to="1012" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1004" to=":601_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":716_c0" to=":716_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":716_c1" to=":716_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":716_c2" to=":716_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":716_c3" to=":716_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":716_w0" to=":716_c3" fromLane="0" toLane="0" tl="716" linkIndex="16" dir="s" state="M"/>
    <connection from=":716_w0" to="-723" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="717" to=":716_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":716_w1" to=":716_c0" fromLane="0" toLane="0" tl="716" linkIndex="13" dir="s" state="M"/>
    <connection from=":716_w1" to="-717" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1029" to=":716_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":716_w2" to=":716_c1" fromLane="0" toLane="0" tl="716" linkIndex="14" dir="s" state="M"/>
    <connection from=":716_w2" to="1029" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1031" to=":716_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":716_w3" to=":716_c2" fromLane="0" toLane="0" tl="716" linkIndex="15" dir="s" state="M"/>
    <connection from=":716_w3" to="1031" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="723" to=":716_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":8_c0" to=":8_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":8_c1" to=":8_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":8_c2" to=":8_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":8_w0" to=":8_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":8_w0" to="263" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-143" to=":8_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":8_w1" to=":8_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":8_w1" to="143" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="9" to=":8_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":8_w2" to=":8_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":8_w2" to="-9" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-263" to=":8_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":845_w0" to="-846" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="846" to=":845_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":879_w0" to="-880" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="880" to=":879_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":883_c0" to=":883_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":883_c1" to=":883_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":883_c2" to=":883_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":883_w0" to=":883_c2" fromLane="0" toLane="0" tl="883" linkIndex="8" dir="s" state="M"/>
    <connection from=":883_w0" to="-884" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1153" to=":883_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":883_w1" to=":883_c0" fromLane="0" toLane="0" tl="883" linkIndex="6" dir="s" state="M"/>
    <connection from=":883_w1" to="1153" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="886" to=":883_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":883_w2" to=":883_c1" fromLane="0" toLane="0" tl="883" linkIndex="7" dir="s" state="M"/>
    <connection from=":883_w2" to="-886" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="884" to=":883_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":895_c0" to=":895_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":895_c1" to=":895_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":895_c2" to=":895_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":895_w0" to=":895_c2" fromLane="0" toLane="0" tl="895" linkIndex="11" dir="s" state="M"/>
    <connection from=":895_w0" to="-896" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1174" to=":895_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":895_w1" to=":895_c0" fromLane="0" toLane="0" tl="895" linkIndex="9" dir="s" state="M"/>
    <connection from=":895_w1" to="1174" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1164" to=":895_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":895_w2" to=":895_c1" fromLane="0" toLane="0" tl="895" linkIndex="10" dir="s" state="M"/>
    <connection from=":895_w2" to="1164" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="896" to=":895_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":94_c0" to=":94_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":94_c1" to=":94_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":94_c2" to=":94_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":94_w0" to=":94_c2" fromLane="0" toLane="0" tl="94" linkIndex="10" dir="s" state="M"/>
    <connection from=":94_w0" to="101" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-103" to=":94_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":94_w1" to=":94_c0" fromLane="0" toLane="0" tl="94" linkIndex="8" dir="s" state="M"/>
    <connection from=":94_w1" to="103" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="95" to=":94_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":94_w2" to=":94_c1" fromLane="0" toLane="0" tl="94" linkIndex="9" dir="s" state="M"/>
    <connection from=":94_w2" to="-95" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-101" to=":94_w2" fromLane="0" toLane="0" dir="s" state="M"/>
</net>
