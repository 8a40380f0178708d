<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-20T20:43:13.099508+00:00 by Eclipse SUMO netgenerate 1.28.0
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
        <output-file value="results/unseen_screen/networks/screen_302.net.xml"/>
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
        <seed value="302"/>
    </random_number>

</netgenerateConfiguration>
-->

<net version="1.20" junctionCornerDetail="5" walkingareas="true" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="297.39,283.96" convBoundary="0.00,0.00,739.04,1072.06" origBoundary="-297.39,-283.96,441.65,788.11" projParameter="!"/>

    <edge id=":1_0" function="internal">
        <lane id=":1_0_0" index="0" disallow="pedestrian" speed="6.21" length="6.27" shape="301.73,298.60 299.64,296.34 297.58,295.61 296.64,295.98"/>
    </edge>
    <edge id=":1_1" function="internal">
        <lane id=":1_1_0" index="0" disallow="pedestrian" speed="13.89" length="26.75" shape="301.73,298.60 297.40,291.44 294.91,285.73 292.90,280.46 289.98,274.63"/>
    </edge>
    <edge id=":1_2" function="internal">
        <lane id=":1_2_0" index="0" disallow="pedestrian" speed="10.53" length="7.82" shape="304.36,296.77 300.87,290.61 300.69,289.89"/>
    </edge>
    <edge id=":1_14" function="internal">
        <lane id=":1_14_0" index="0" disallow="pedestrian" speed="6.21" length="4.25" shape="296.64,295.98 295.54,296.41 293.53,298.73"/>
    </edge>
    <edge id=":1_15" function="internal">
        <lane id=":1_15_0" index="0" disallow="pedestrian" speed="10.53" length="14.55" shape="300.69,289.89 299.48,285.17 300.19,280.44 302.99,276.42"/>
    </edge>
    <edge id=":1_3" function="internal">
        <lane id=":1_3_0" index="0" disallow="pedestrian" speed="9.44" length="13.79" shape="305.19,278.74 303.16,281.79 302.79,285.50 304.06,289.89 304.97,291.46"/>
    </edge>
    <edge id=":1_4" function="internal">
        <lane id=":1_4_0" index="0" disallow="pedestrian" speed="13.89" length="23.30" shape="305.19,278.74 301.20,283.40 299.01,287.68 296.99,292.48 293.53,298.73"/>
        <lane id=":1_4_1" index="1" disallow="pedestrian" speed="13.89" length="23.30" shape="305.19,278.74 300.78,283.13 297.67,286.80 294.73,291.00 290.84,296.99"/>
    </edge>
    <edge id=":1_6" function="internal">
        <lane id=":1_6_0" index="0" disallow="pedestrian" speed="8.51" length="3.55" shape="305.19,278.74 302.24,280.69"/>
    </edge>
    <edge id=":1_16" function="internal">
        <lane id=":1_16_0" index="0" disallow="pedestrian" speed="9.44" length="4.01" shape="304.97,291.46 306.98,294.94"/>
    </edge>
    <edge id=":1_17" function="internal">
        <lane id=":1_17_0" index="0" disallow="pedestrian" speed="8.51" length="15.43" shape="302.24,280.69 301.18,281.39 297.31,281.59 293.58,279.34 289.98,274.63"/>
    </edge>
    <edge id=":1_7" function="internal">
        <lane id=":1_7_0" index="0" disallow="pedestrian" speed="6.30" length="5.55" shape="292.73,273.00 294.48,275.17 296.41,276.07 297.03,275.97"/>
    </edge>
    <edge id=":1_8" function="internal">
        <lane id=":1_8_0" index="0" disallow="pedestrian" speed="13.89" length="26.16" shape="292.73,273.00 306.98,294.94"/>
    </edge>
    <edge id=":1_9" function="internal">
        <lane id=":1_9_0" index="0" disallow="pedestrian" speed="12.99" length="6.67" shape="292.73,273.00 295.07,278.62 295.11,279.20"/>
    </edge>
    <edge id=":1_18" function="internal">
        <lane id=":1_18_0" index="0" disallow="pedestrian" speed="6.30" length="4.28" shape="297.03,275.97 298.51,275.72 300.78,274.10"/>
    </edge>
    <edge id=":1_19" function="internal">
        <lane id=":1_19_0" index="0" disallow="pedestrian" speed="12.99" length="18.75" shape="295.11,279.20 295.53,284.49 294.12,290.62 290.84,296.99"/>
    </edge>
    <edge id=":1_10" function="internal">
        <lane id=":1_10_0" index="0" disallow="pedestrian" speed="12.07" length="17.81" shape="288.16,295.24 291.03,289.71 292.29,284.43 291.94,279.41 291.52,278.37"/>
    </edge>
    <edge id=":1_11" function="internal">
        <lane id=":1_11_0" index="0" disallow="pedestrian" speed="13.89" length="24.44" shape="288.16,295.24 291.17,289.60 293.17,284.71 295.81,279.81 300.78,274.10"/>
        <lane id=":1_11_1" index="1" disallow="pedestrian" speed="13.89" length="24.44" shape="288.16,295.24 291.55,289.93 294.36,285.79 297.77,281.67 302.99,276.42"/>
    </edge>
    <edge id=":1_13" function="internal">
        <lane id=":1_13_0" index="0" disallow="pedestrian" speed="9.09" length="5.13" shape="288.16,295.24 291.52,291.37"/>
    </edge>
    <edge id=":1_20" function="internal">
        <lane id=":1_20_0" index="0" disallow="pedestrian" speed="12.07" length="4.04" shape="291.52,278.37 289.98,274.63"/>
    </edge>
    <edge id=":1_21" function="internal">
        <lane id=":1_21_0" index="0" disallow="pedestrian" speed="9.09" length="19.02" shape="291.52,291.37 292.78,289.92 297.46,288.09 302.19,289.77 306.98,294.94"/>
    </edge>
    <edge id=":1_c0" function="crossing" crossingEdges="13 -13">
        <lane id=":1_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="307.15,292.38 299.28,297.87" outlineShape="308.30,294.02 300.42,299.51 300.34,299.57 299.47,298.38 298.54,297.71 297.61,297.49 296.69,297.74 298.13,296.23 306.01,290.74 306.21,290.60 306.38,290.95"/>
    </edge>
    <edge id=":1_c1" function="crossing" crossingEdges="11 -11">
        <lane id=":1_c1_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="298.23,274.32 304.85,281.27" outlineShape="299.67,272.94 306.30,279.89 305.04,281.53 304.42,283.46 304.43,283.73 303.40,282.65 296.78,275.70 295.67,273.92 296.65,274.31 297.60,274.24 298.61,273.79"/>
    </edge>
    <edge id=":1_c2" function="crossing" crossingEdges="3 -3">
        <lane id=":1_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="289.63,277.17 295.13,273.90" outlineShape="288.52,275.50 294.19,272.13 294.90,273.28 295.75,273.99 296.65,274.31 297.60,274.24 296.15,275.62 290.65,278.89 290.15,279.19 289.95,278.32 288.60,275.45"/>
    </edge>
    <edge id=":1_c3" function="crossing" crossingEdges="5 -5">
        <lane id=":1_c3_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="295.96,297.92 287.90,292.70" outlineShape="294.87,299.60 286.82,294.37 288.76,290.93 288.99,291.02 297.05,296.24 298.54,297.71 297.61,297.49 296.69,297.74 295.77,298.44"/>
    </edge>
    <edge id=":1_w0" function="walkingarea">
        <lane id=":1_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.36" width="4.00" shape="294.87,299.60 296.55,300.69 298.78,300.65 300.42,299.51 299.47,298.38 298.54,297.71 297.61,297.49 296.69,297.74 295.77,298.44"/>
    </edge>
    <edge id=":1_w1" function="walkingarea">
        <lane id=":1_w1_0" index="0" allow="pedestrian" speed="2.78" length="8.92" width="4.00" shape="308.30,294.02 309.94,292.88 307.68,281.34 306.30,279.89 305.04,281.53 304.42,283.46 304.44,285.67 305.09,288.17 306.38,290.95"/>
    </edge>
    <edge id=":1_w2" function="walkingarea">
        <lane id=":1_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.34" width="4.00" shape="299.67,272.94 298.29,271.50 295.82,271.16 294.11,272.18 294.90,273.28 295.75,273.99 296.65,274.31 297.60,274.24 298.61,273.79"/>
    </edge>
    <edge id=":1_w3" function="walkingarea">
        <lane id=":1_w3_0" index="0" allow="pedestrian" speed="2.78" length="11.97" width="4.00" shape="288.60,275.45 286.89,276.47 285.14,293.28 286.82,294.37 288.76,290.93 290.04,287.61 290.67,284.40 290.64,281.30 289.95,278.32"/>
    </edge>
    <edge id=":10_0" function="internal">
        <lane id=":10_0_0" index="0" disallow="pedestrian" speed="13.89" length="11.41" shape="386.47,198.62 384.92,201.63 383.69,203.60 382.16,205.36 379.74,207.71"/>
    </edge>
    <edge id=":10_1" function="internal">
        <lane id=":10_1_0" index="0" disallow="pedestrian" speed="13.89" length="9.20" shape="375.32,203.08 377.27,201.18 378.51,199.76 379.50,198.17 380.75,195.75"/>
    </edge>
    <edge id=":10_c0" function="crossing" crossingEdges="73 -73">
        <lane id=":10_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="378.42,196.82 387.00,201.13" outlineShape="379.32,195.03 387.99,199.38 388.08,199.43 387.90,199.34 386.75,201.60 386.04,202.88 377.38,198.54 377.83,197.86 378.49,196.67"/>
    </edge>
    <edge id=":10_w0" function="walkingarea">
        <lane id=":10_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.17" width="4.00" shape="380.84,208.87 382.22,210.32 384.16,208.46 385.55,207.03 386.60,205.76 387.51,204.38 388.47,202.63 389.69,200.24 387.90,199.34 386.75,201.60 385.84,203.26 384.98,204.56 383.99,205.76 382.67,207.11"/>
    </edge>
    <edge id=":10_w1" function="walkingarea">
        <lane id=":10_w1_0" index="0" allow="pedestrian" speed="2.78" length="5.67" width="4.00" shape="379.32,195.03 377.53,194.14 372.84,200.47 374.22,201.92 375.54,200.65 376.49,199.67 377.21,198.80 377.83,197.86 378.49,196.67"/>
    </edge>
    <edge id=":1023_w0" function="walkingarea">
        <lane id=":1023_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.40" width="2.00" shape="125.84,128.31 126.70,126.50 122.24,135.90 123.10,134.09"/>
    </edge>
    <edge id=":1032_0" function="internal">
        <lane id=":1032_0_0" index="0" disallow="pedestrian" speed="6.89" length="7.28" shape="209.27,1002.40 207.70,1001.43 206.05,1001.03 204.30,1001.20 202.46,1001.95"/>
    </edge>
    <edge id=":1032_1" function="internal">
        <lane id=":1032_1_0" index="0" disallow="pedestrian" speed="8.75" length="14.30" shape="209.27,1002.40 206.18,999.29 204.42,996.19 204.00,993.09 204.91,989.99"/>
    </edge>
    <edge id=":1032_2" function="internal">
        <lane id=":1032_2_0" index="0" disallow="pedestrian" speed="7.39" length="5.90" shape="207.76,991.45 207.23,993.44 207.65,995.52 208.56,996.98"/>
    </edge>
    <edge id=":1032_3" function="internal">
        <lane id=":1032_3_0" index="0" disallow="pedestrian" speed="13.28" length="10.56" shape="207.76,991.45 206.34,994.24 205.16,996.09 203.57,997.54 200.93,999.14"/>
    </edge>
    <edge id=":1032_7" function="internal">
        <lane id=":1032_7_0" index="0" disallow="pedestrian" speed="7.39" length="4.05" shape="208.56,996.98 209.01,997.69 211.31,999.93"/>
    </edge>
    <edge id=":1032_4" function="internal">
        <lane id=":1032_4_0" index="0" disallow="pedestrian" speed="10.64" length="7.66" shape="197.86,993.52 199.52,992.49 200.48,991.53 201.18,990.32 202.06,988.54"/>
        <lane id=":1032_4_1" index="1" disallow="pedestrian" speed="12.03" length="7.66" shape="199.40,996.33 201.54,995.02 202.82,993.81 203.76,992.28 204.91,989.99"/>
    </edge>
    <edge id=":1032_6" function="internal">
        <lane id=":1032_6_0" index="0" disallow="pedestrian" speed="9.07" length="2.55" shape="199.40,996.33 201.85,995.62"/>
    </edge>
    <edge id=":1032_8" function="internal">
        <lane id=":1032_8_0" index="0" disallow="pedestrian" speed="9.07" length="10.60" shape="201.85,995.62 204.65,995.99 207.80,997.43 211.31,999.93"/>
    </edge>
    <edge id=":1032_c0" function="crossing" crossingEdges="1527 -1527">
        <lane id=":1032_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="210.78,997.43 206.71,1002.36" outlineShape="212.33,998.70 208.25,1003.63 207.50,1003.12 206.71,1002.79 205.89,1002.65 205.04,1002.70 204.15,1002.93 203.32,1003.31 209.60,995.72 209.95,996.30 210.97,997.47"/>
    </edge>
    <edge id=":1032_c1" function="crossing" crossingEdges="-1033 1033">
        <lane id=":1032_c1_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="199.72,989.60 208.28,993.96" outlineShape="200.63,987.82 209.27,992.22 208.88,993.12 208.91,994.13 209.26,995.19 209.88,996.19 207.37,995.74 198.81,991.38 198.49,991.22 198.82,990.96 199.31,990.40 199.69,989.74 200.10,988.90"/>
    </edge>
    <edge id=":1032_c2" function="crossing" crossingEdges="1523 -1523">
        <lane id=":1032_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="204.99,1002.39 198.85,991.16" outlineShape="203.23,1003.35 197.10,992.12 198.12,991.51 198.82,990.96 199.31,990.40 199.69,989.74 200.00,989.10 207.76,1003.30 207.50,1003.12 206.71,1002.79 205.89,1002.65 205.04,1002.70 204.15,1002.93"/>
    </edge>
    <edge id=":1032_w0" function="walkingarea">
        <lane id=":1032_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.82" width="4.00" shape="203.23,1003.35 204.19,1005.11 206.97,1005.17 208.25,1003.63 207.50,1003.12 206.71,1002.79 205.89,1002.65 205.04,1002.70 204.15,1002.93"/>
    </edge>
    <edge id=":1032_w1" function="walkingarea">
        <lane id=":1032_w1_0" index="0" allow="pedestrian" speed="2.78" length="4.30" width="4.00" shape="212.33,998.70 213.60,997.16 210.97,993.08 209.18,992.17 208.88,993.12 208.91,994.13 209.26,995.19 209.95,996.30 210.97,997.47"/>
    </edge>
    <edge id=":1032_w2" function="walkingarea">
        <lane id=":1032_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.11" width="4.00" shape="200.63,987.82 198.85,986.91 196.14,990.36 197.10,992.12 198.12,991.51 198.82,990.96 199.31,990.40 199.69,989.74 200.10,988.90"/>
    </edge>
    <edge id=":106_0" function="internal">
        <lane id=":106_0_0" index="0" disallow="pedestrian" speed="7.79" length="5.82" shape="350.55,99.41 349.06,99.37 347.66,99.63 346.36,100.18 345.14,101.03"/>
        <lane id=":106_0_1" index="1" disallow="pedestrian" speed="8.81" length="7.58" shape="350.55,99.41 349.07,99.14 346.72,98.72 344.41,98.44 343.06,98.60"/>
    </edge>
    <edge id=":106_2" function="internal">
        <lane id=":106_2_0" index="0" disallow="pedestrian" speed="11.26" length="12.65" shape="338.90,93.73 340.53,92.96 343.15,92.60 346.75,92.63 351.34,93.06"/>
        <lane id=":106_2_1" index="1" disallow="pedestrian" speed="10.08" length="10.06" shape="340.98,96.17 342.05,95.79 344.07,95.67 347.03,95.82 350.94,96.23"/>
    </edge>
    <edge id=":106_c0" function="crossing" crossingEdges="-107 107">
        <lane id=":106_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="349.55,91.22 348.37,100.75" outlineShape="351.53,91.47 350.35,101.00 346.28,102.37 347.48,103.77 350.10,102.98 350.34,101.10 346.38,100.50 347.56,90.98 347.55,91.10 348.14,91.12"/>
    </edge>
    <edge id=":106_w0" function="walkingarea">
        <lane id=":106_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.84" width="4.00" shape="346.18,102.25 347.48,103.77 350.10,102.98 350.35,101.00 349.58,100.95 348.84,101.01 348.13,101.16 347.45,101.42 346.80,101.79"/>
    </edge>
    <edge id=":106_w1" function="walkingarea">
        <lane id=":106_w1_0" index="0" allow="pedestrian" speed="2.78" length="9.69" width="4.00" shape="351.53,91.47 351.78,89.49 348.10,89.12 344.87,89.01 342.11,89.13 339.80,89.51 337.95,90.13 336.56,91.00 337.86,92.52 339.02,91.82 340.63,91.34 342.68,91.06 345.19,90.99 348.14,91.12"/>
    </edge>
    <edge id=":1153_0" function="internal">
        <lane id=":1153_0_0" index="0" disallow="pedestrian" speed="6.42" length="5.02" shape="134.35,496.74 133.75,494.23 132.49,492.58 132.15,492.44"/>
    </edge>
    <edge id=":1153_1" function="internal">
        <lane id=":1153_1_0" index="0" disallow="pedestrian" speed="13.89" length="17.52" shape="137.54,496.44 137.10,491.27 136.97,487.71 137.10,484.15 137.45,478.96"/>
    </edge>
    <edge id=":1153_6" function="internal">
        <lane id=":1153_6_0" index="0" disallow="pedestrian" speed="6.42" length="4.29" shape="132.15,492.44 130.57,491.79 127.99,491.87"/>
    </edge>
    <edge id=":1153_2" function="internal">
        <lane id=":1153_2_0" index="0" disallow="pedestrian" speed="13.89" length="17.01" shape="140.64,479.18 140.30,484.22 140.18,487.67 140.30,491.13 140.72,496.15"/>
    </edge>
    <edge id=":1153_3" function="internal">
        <lane id=":1153_3_0" index="0" disallow="pedestrian" speed="10.24" length="4.70" shape="140.64,479.18 139.62,483.76"/>
    </edge>
    <edge id=":1153_7" function="internal">
        <lane id=":1153_7_0" index="0" disallow="pedestrian" speed="10.24" length="14.81" shape="139.62,483.76 139.58,483.95 137.12,487.65 133.26,490.29 127.99,491.87"/>
    </edge>
    <edge id=":1153_4" function="internal">
        <lane id=":1153_4_0" index="0" disallow="pedestrian" speed="8.53" length="8.53" shape="126.89,485.57 131.38,484.48 134.64,483.02 134.89,482.80"/>
    </edge>
    <edge id=":1153_5" function="internal">
        <lane id=":1153_5_0" index="0" disallow="pedestrian" speed="8.60" length="13.52" shape="127.44,488.72 132.92,488.37 136.96,489.49 139.56,492.08 139.61,492.24"/>
    </edge>
    <edge id=":1153_8" function="internal">
        <lane id=":1153_8_0" index="0" disallow="pedestrian" speed="8.53" length="4.76" shape="134.89,482.80 136.67,481.18 137.45,478.96"/>
    </edge>
    <edge id=":1153_9" function="internal">
        <lane id=":1153_9_0" index="0" disallow="pedestrian" speed="8.60" length="4.07" shape="139.61,492.24 140.72,496.15"/>
    </edge>
    <edge id=":1153_c0" function="crossing" crossingEdges="-1154 1154">
        <lane id=":1153_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="142.14,494.02 132.58,494.89" outlineShape="142.32,496.01 132.76,496.88 132.53,495.63 132.09,494.65 131.45,493.95 130.59,493.51 130.34,493.47 132.39,492.90 141.95,492.02 142.01,492.46"/>
    </edge>
    <edge id=":1153_c1" function="crossing" crossingEdges="1631 -1631">
        <lane id=":1153_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="135.72,480.85 142.10,481.28" outlineShape="135.85,478.85 142.24,479.29 142.34,479.29 142.24,479.29 141.99,482.84 141.97,483.28 131.91,482.60 133.42,481.92 134.72,481.01 135.53,479.99"/>
    </edge>
    <edge id=":1153_c2" function="crossing" crossingEdges="1635 -1635">
        <lane id=":1153_c2_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="130.24,493.10 128.58,483.65" outlineShape="128.27,493.45 126.61,483.99 129.37,483.41 130.51,483.06 130.55,483.30 132.21,492.76 132.19,494.89 132.09,494.65 131.45,493.95 130.59,493.51 129.53,493.34"/>
    </edge>
    <edge id=":1153_w0" function="walkingarea">
        <lane id=":1153_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.32" width="4.00" shape="128.27,493.45 128.61,495.42 130.77,497.06 132.76,496.88 132.53,495.63 132.09,494.65 131.45,493.95 130.59,493.51 129.53,493.34"/>
    </edge>
    <edge id=":1153_w1" function="walkingarea">
        <lane id=":1153_w1_0" index="0" allow="pedestrian" speed="2.78" length="10.52" width="4.00" shape="142.32,496.01 144.31,495.82 144.23,479.42 142.24,479.29 141.99,482.84 141.84,485.48 141.78,487.65 141.83,489.83 142.01,492.46"/>
    </edge>
    <edge id=":1153_w2" function="walkingarea">
        <lane id=":1153_w2_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="135.85,478.85 133.86,478.72 126.26,482.02 126.61,483.99 129.37,483.41 131.64,482.72 133.42,481.92 134.72,481.01 135.53,479.99"/>
    </edge>
    <edge id=":1155_w0" function="walkingarea">
        <lane id=":1155_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.40" width="2.00" shape="80.83,692.43 79.24,691.21 87.48,697.57 85.89,696.35"/>
    </edge>
    <edge id=":1159_w0" function="walkingarea">
        <lane id=":1159_w0_0" index="0" allow="pedestrian" speed="2.78" length="11.60" width="2.00" shape="559.00,1029.53 557.69,1031.05 566.58,1020.75 565.27,1022.27"/>
    </edge>
    <edge id=":1179_0" function="internal">
        <lane id=":1179_0_0" index="0" disallow="pedestrian" speed="11.20" length="10.36" shape="559.65,902.06 558.41,904.83 557.19,906.60 555.49,907.90 552.79,909.29"/>
    </edge>
    <edge id=":1179_1" function="internal">
        <lane id=":1179_1_0" index="0" disallow="pedestrian" speed="8.35" length="5.59" shape="550.04,903.51 551.50,902.76 552.41,902.06 553.07,901.11 553.74,899.61"/>
    </edge>
    <edge id=":1179_c0" function="crossing" crossingEdges="1739 -1739">
        <lane id=":1179_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="551.50,900.84 560.37,904.52" outlineShape="552.26,899.00 561.23,902.71 561.30,907.07 561.90,905.94 562.98,903.44 561.13,902.67 559.60,906.37 550.73,902.69 549.21,901.77 549.35,902.07 550.17,901.66 550.77,901.30 551.22,900.92 551.57,900.46 551.90,899.84"/>
    </edge>
    <edge id=":1179_w0" function="walkingarea">
        <lane id=":1179_w0_0" index="0" allow="pedestrian" speed="2.78" length="7.89" width="4.00" shape="553.48,910.73 554.34,912.54 556.78,911.33 558.56,910.27 559.88,909.15 560.93,907.78 561.90,905.94 562.98,903.44 561.13,902.67 560.17,904.89 559.32,906.51 558.39,907.73 557.22,908.72 555.64,909.66"/>
    </edge>
    <edge id=":1179_w1" function="walkingarea">
        <lane id=":1179_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.78" width="4.00" shape="552.26,899.00 550.42,898.23 548.49,900.26 549.35,902.07 550.17,901.66 550.77,901.30 551.22,900.92 551.57,900.46 551.90,899.84"/>
    </edge>
    <edge id=":1183_0" function="internal">
        <lane id=":1183_0_0" index="0" disallow="pedestrian" speed="13.89" length="19.81" shape="407.73,1051.93 402.21,1050.27 398.41,1049.12 394.54,1048.43 388.82,1048.14"/>
        <lane id=":1183_0_1" index="1" disallow="pedestrian" speed="13.89" length="19.81" shape="408.59,1048.85 402.84,1047.12 398.87,1045.94 394.83,1045.23 388.87,1044.94"/>
    </edge>
    <edge id=":1183_2" function="internal">
        <lane id=":1183_2_0" index="0" disallow="pedestrian" speed="9.09" length="5.90" shape="408.59,1048.85 403.18,1046.49"/>
    </edge>
    <edge id=":1183_8" function="internal">
        <lane id=":1183_8_0" index="0" disallow="pedestrian" speed="9.09" length="18.20" shape="403.18,1046.49 402.14,1046.04 399.00,1042.13 399.17,1037.12 402.64,1031.00"/>
    </edge>
    <edge id=":1183_3" function="internal">
        <lane id=":1183_3_0" index="0" disallow="pedestrian" speed="6.21" length="6.26" shape="407.71,1034.90 406.20,1037.57 406.13,1039.75 406.75,1040.54"/>
    </edge>
    <edge id=":1183_4" function="internal">
        <lane id=":1183_4_0" index="0" disallow="pedestrian" speed="13.27" length="16.70" shape="405.18,1032.95 400.67,1038.23 396.45,1041.99 392.88,1044.02"/>
    </edge>
    <edge id=":1183_9" function="internal">
        <lane id=":1183_9_0" index="0" disallow="pedestrian" speed="6.21" length="4.25" shape="406.75,1040.54 407.50,1041.46 410.31,1042.68"/>
    </edge>
    <edge id=":1183_10" function="internal">
        <lane id=":1183_10_0" index="0" disallow="pedestrian" speed="13.27" length="4.14" shape="392.88,1044.02 392.52,1044.23 388.87,1044.94"/>
    </edge>
    <edge id=":1183_5" function="internal">
        <lane id=":1183_5_0" index="0" disallow="pedestrian" speed="11.30" length="10.96" shape="388.96,1038.54 391.08,1037.97 393.65,1036.20 396.65,1033.22 397.55,1032.13"/>
    </edge>
    <edge id=":1183_6" function="internal">
        <lane id=":1183_6_0" index="0" disallow="pedestrian" speed="13.89" length="21.46" shape="388.96,1038.54 395.41,1038.84 399.78,1039.58 404.08,1040.83 410.31,1042.68"/>
        <lane id=":1183_6_1" index="1" disallow="pedestrian" speed="13.89" length="21.46" shape="388.91,1041.74 395.12,1042.04 399.32,1042.76 403.46,1043.97 409.45,1045.77"/>
    </edge>
    <edge id=":1183_11" function="internal">
        <lane id=":1183_11_0" index="0" disallow="pedestrian" speed="11.30" length="4.00" shape="397.55,1032.13 400.10,1029.05"/>
    </edge>
    <edge id=":1183_c0" function="crossing" crossingEdges="1757 -1757">
        <lane id=":1183_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="408.81,1040.61 405.38,1052.94" outlineShape="410.74,1041.14 407.30,1053.47 403.47,1052.34 406.88,1040.07 407.83,1038.21 407.91,1039.16 408.42,1039.97 409.36,1040.63"/>
    </edge>
    <edge id=":1183_c1" function="crossing" crossingEdges="-1184 1184">
        <lane id=":1183_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="397.62,1029.66 407.76,1037.46" outlineShape="398.83,1028.07 408.98,1035.88 408.19,1037.12 407.83,1038.21 407.91,1039.16 408.42,1039.97 406.54,1039.05 396.40,1031.24 396.32,1031.18 396.66,1030.80"/>
    </edge>
    <edge id=":1183_c2" function="crossing" crossingEdges="1741 -1741">
        <lane id=":1183_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="390.80,1049.77 390.98,1036.97" outlineShape="388.80,1049.74 388.98,1036.94 390.09,1036.71 391.41,1035.98 392.94,1034.75 392.80,1049.89"/>
    </edge>
    <edge id=":1183_w0" function="walkingarea">
        <lane id=":1183_w0_0" index="0" allow="pedestrian" speed="2.78" length="11.94" width="4.00" shape="388.80,1049.74 388.77,1051.74 406.77,1055.40 407.30,1053.47 403.43,1052.33 400.56,1051.41 398.18,1050.71 395.77,1050.21 392.82,1049.89"/>
    </edge>
    <edge id=":1183_w1" function="walkingarea">
        <lane id=":1183_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.36" width="4.00" shape="410.74,1041.14 411.27,1039.22 410.57,1037.09 408.98,1035.88 408.19,1037.12 407.83,1038.21 407.91,1039.16 408.42,1039.97 409.36,1040.63"/>
    </edge>
    <edge id=":1183_w2" function="walkingarea">
        <lane id=":1183_w2_0" index="0" allow="pedestrian" speed="2.78" length="8.21" width="4.00" shape="398.83,1028.07 397.25,1026.85 389.01,1034.94 388.98,1036.94 390.09,1036.71 391.41,1035.98 392.94,1034.75 394.69,1033.02 396.66,1030.80"/>
    </edge>
    <edge id=":12_0" function="internal">
        <lane id=":12_0_0" index="0" disallow="pedestrian" speed="13.89" length="18.61" shape="368.01,387.63 364.29,383.51 361.20,381.16 358.17,378.78 354.61,374.54"/>
        <lane id=":12_0_1" index="1" disallow="pedestrian" speed="13.89" length="18.61" shape="368.01,387.63 357.23,372.71"/>
    </edge>
    <edge id=":12_2" function="internal">
        <lane id=":12_2_0" index="0" disallow="pedestrian" speed="8.56" length="4.27" shape="368.01,387.63 366.10,383.81"/>
    </edge>
    <edge id=":12_7" function="internal">
        <lane id=":12_7_0" index="0" disallow="pedestrian" speed="8.56" length="13.87" shape="366.10,383.81 366.02,383.64 366.22,379.89 368.63,376.38 373.24,373.10"/>
    </edge>
    <edge id=":12_3" function="internal">
        <lane id=":12_3_0" index="0" disallow="pedestrian" speed="6.37" length="9.51" shape="374.79,375.89 372.68,377.50 371.69,379.35 371.84,381.44 373.12,383.78"/>
    </edge>
    <edge id=":12_4" function="internal">
        <lane id=":12_4_0" index="0" disallow="pedestrian" speed="9.75" length="19.91" shape="374.79,375.89 369.54,378.00 364.87,378.17 360.76,376.40 357.23,372.71"/>
    </edge>
    <edge id=":12_5" function="internal">
        <lane id=":12_5_0" index="0" disallow="pedestrian" speed="7.96" length="8.92" shape="359.86,370.88 361.72,372.46 364.32,372.89 367.64,372.17 368.05,371.98"/>
    </edge>
    <edge id=":12_6" function="internal">
        <lane id=":12_6_0" index="0" disallow="pedestrian" speed="13.89" length="18.28" shape="359.86,370.88 370.56,385.70"/>
    </edge>
    <edge id=":12_8" function="internal">
        <lane id=":12_8_0" index="0" disallow="pedestrian" speed="7.96" length="4.01" shape="368.05,371.98 371.69,370.30"/>
    </edge>
    <edge id=":12_c0" function="crossing" crossingEdges="293 -293">
        <lane id=":12_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="373.19,381.22 365.53,386.99" outlineShape="374.40,382.81 366.73,388.59 364.14,385.55 364.32,385.40 371.99,379.62 373.89,378.69 373.77,378.83 373.40,379.72 373.38,380.67 373.71,381.71"/>
    </edge>
    <edge id=":12_c1" function="crossing" crossingEdges="285 -285">
        <lane id=":12_c1_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="369.17,369.87 373.82,378.26" outlineShape="370.92,368.90 375.57,377.29 374.49,378.03 373.77,378.83 373.40,379.72 373.38,380.67 373.44,380.85 372.07,379.23 367.42,370.84 367.27,370.57 368.54,370.09"/>
    </edge>
    <edge id=":12_c2" function="crossing" crossingEdges="-13 13">
        <lane id=":12_c2_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="354.44,377.09 362.32,371.61" outlineShape="353.29,375.45 361.17,369.97 361.26,369.91 362.05,370.81 363.22,371.24 364.70,371.26 364.91,371.22 363.46,373.25 355.58,378.74 355.78,378.60"/>
    </edge>
    <edge id=":12_w0" function="walkingarea">
        <lane id=":12_w0_0" index="0" allow="pedestrian" speed="2.78" length="11.98" width="4.00" shape="353.29,375.45 351.65,376.60 354.13,379.74 356.28,381.78 358.29,383.27 360.31,384.75 362.54,386.74 365.13,389.79 366.73,388.59 364.14,385.55 361.93,383.56 359.91,382.10 357.91,380.62 355.76,378.58"/>
    </edge>
    <edge id=":12_w1" function="walkingarea">
        <lane id=":12_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.33" width="4.00" shape="374.40,382.81 375.99,381.61 376.54,379.04 375.57,377.29 374.49,378.03 373.77,378.83 373.40,379.72 373.38,380.67 373.71,381.71"/>
    </edge>
    <edge id=":12_w2" function="walkingarea">
        <lane id=":12_w2_0" index="0" allow="pedestrian" speed="2.78" length="6.03" width="4.00" shape="370.92,368.90 369.95,367.15 362.81,368.83 361.17,369.97 362.05,370.81 363.22,371.24 364.70,371.26 366.47,370.88 368.54,370.09"/>
    </edge>
    <edge id=":1293_0" function="internal">
        <lane id=":1293_0_0" index="0" disallow="pedestrian" speed="13.89" length="17.77" shape="626.57,369.94 621.39,370.22 617.82,370.39 614.31,370.84 609.28,372.02"/>
        <lane id=":1293_0_1" index="1" disallow="pedestrian" speed="13.89" length="17.77" shape="626.33,366.74 620.97,367.05 617.29,367.22 613.66,367.71 608.46,368.93"/>
    </edge>
    <edge id=":1293_2" function="internal">
        <lane id=":1293_2_0" index="0" disallow="pedestrian" speed="8.48" length="6.76" shape="626.33,366.74 619.58,366.45"/>
    </edge>
    <edge id=":1293_7" function="internal">
        <lane id=":1293_7_0" index="0" disallow="pedestrian" speed="8.48" length="14.63" shape="619.58,366.45 615.47,364.35 614.00,360.44 615.17,354.72"/>
    </edge>
    <edge id=":1293_3" function="internal">
        <lane id=":1293_3_0" index="0" disallow="pedestrian" speed="6.19" length="6.53" shape="621.16,356.98 620.46,360.07 621.05,362.20 622.02,362.80"/>
    </edge>
    <edge id=":1293_4" function="internal">
        <lane id=":1293_4_0" index="0" disallow="pedestrian" speed="11.75" length="12.51" shape="618.16,355.85 615.91,361.04 613.54,364.95 611.98,366.61"/>
    </edge>
    <edge id=":1293_8" function="internal">
        <lane id=":1293_8_0" index="0" disallow="pedestrian" speed="6.19" length="4.23" shape="622.02,362.80 622.92,363.36 626.09,363.55"/>
    </edge>
    <edge id=":1293_9" function="internal">
        <lane id=":1293_9_0" index="0" disallow="pedestrian" speed="11.75" length="4.27" shape="611.98,366.61 611.06,367.58 608.46,368.93"/>
    </edge>
    <edge id=":1293_5" function="internal">
        <lane id=":1293_5_0" index="0" disallow="pedestrian" speed="10.68" length="9.76" shape="607.64,365.83 609.50,364.77 611.38,362.56 613.27,359.21 613.61,358.41"/>
    </edge>
    <edge id=":1293_6" function="internal">
        <lane id=":1293_6_0" index="0" disallow="pedestrian" speed="13.89" length="18.65" shape="607.64,365.83 613.01,364.57 616.76,364.06 620.56,363.87 626.09,363.55"/>
    </edge>
    <edge id=":1293_10" function="internal">
        <lane id=":1293_10_0" index="0" disallow="pedestrian" speed="10.68" length="4.00" shape="613.61,358.41 615.17,354.72"/>
    </edge>
    <edge id=":1293_c0" function="crossing" crossingEdges="1964 -1964">
        <lane id=":1293_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="623.97,362.11 624.70,371.68" outlineShape="625.97,361.96 626.69,371.53 623.04,371.75 622.70,371.77 621.98,362.26 622.22,360.17 622.58,361.05 623.33,361.64 624.45,361.94"/>
    </edge>
    <edge id=":1293_c1" function="crossing" crossingEdges="1962 -1962">
        <lane id=":1293_c1_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="612.97,356.03 621.95,359.41" outlineShape="613.67,354.16 622.66,357.54 622.75,357.57 622.66,357.54 622.25,359.00 622.22,360.17 622.58,361.05 623.33,361.64 621.25,361.28 612.26,357.90 612.13,357.86 612.51,357.04"/>
    </edge>
    <edge id=":1293_c2" function="crossing" crossingEdges="-1294 1294">
        <lane id=":1293_c2_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="611.62,373.05 609.16,363.77" outlineShape="609.69,373.57 607.23,364.29 607.20,364.19 607.23,364.29 608.22,363.79 609.24,362.82 610.30,361.37 610.50,361.02 613.58,372.63 613.23,372.70"/>
    </edge>
    <edge id=":1293_w0" function="walkingarea">
        <lane id=":1293_w0_0" index="0" allow="pedestrian" speed="2.78" length="10.79" width="4.00" shape="609.69,373.57 610.20,375.50 626.84,373.53 626.69,371.53 623.04,371.75 620.33,371.86 618.09,371.97 615.88,372.21 613.23,372.70"/>
    </edge>
    <edge id=":1293_w1" function="walkingarea">
        <lane id=":1293_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.36" width="4.00" shape="625.97,361.96 625.82,359.96 624.53,358.24 622.66,357.54 622.25,359.00 622.22,360.17 622.58,361.05 623.33,361.64 624.45,361.94"/>
    </edge>
    <edge id=":1293_w2" function="walkingarea">
        <lane id=":1293_w2_0" index="0" allow="pedestrian" speed="2.78" length="7.37" width="4.00" shape="613.67,354.16 611.80,353.46 606.71,362.35 607.23,364.29 608.22,363.79 609.24,362.82 610.30,361.37 611.39,359.44 612.51,357.04"/>
    </edge>
    <edge id=":1311_0" function="internal">
        <lane id=":1311_0_0" index="0" disallow="pedestrian" speed="13.89" length="13.08" shape="48.64,185.33 45.10,187.01 42.50,188.14 40.45,189.76 38.54,192.95"/>
    </edge>
    <edge id=":1311_1" function="internal">
        <lane id=":1311_1_0" index="0" disallow="pedestrian" speed="8.63" length="2.96" shape="47.08,182.54 44.26,183.44"/>
    </edge>
    <edge id=":1311_6" function="internal">
        <lane id=":1311_6_0" index="0" disallow="pedestrian" speed="8.63" length="12.85" shape="44.26,183.44 43.69,183.62 40.40,183.05 37.18,180.82 34.05,176.93"/>
    </edge>
    <edge id=":1311_2" function="internal">
        <lane id=":1311_2_0" index="0" disallow="pedestrian" speed="6.44" length="8.36" shape="36.73,175.18 38.22,176.88 39.93,177.75 41.84,177.77 43.95,176.95"/>
    </edge>
    <edge id=":1311_3" function="internal">
        <lane id=":1311_3_0" index="0" disallow="pedestrian" speed="11.92" length="18.68" shape="36.73,175.18 39.03,179.63 40.10,184.08 39.94,188.52 38.54,192.95"/>
    </edge>
    <edge id=":1311_4" function="internal">
        <lane id=":1311_4_0" index="0" disallow="pedestrian" speed="10.88" length="11.43" shape="35.63,191.62 36.77,187.99 36.88,184.33 35.98,180.64 35.90,180.50"/>
    </edge>
    <edge id=":1311_5" function="internal">
        <lane id=":1311_5_0" index="0" disallow="pedestrian" speed="13.89" length="15.92" shape="35.63,191.62 37.58,187.33 39.24,184.46 41.57,182.20 45.51,179.74"/>
    </edge>
    <edge id=":1311_7" function="internal">
        <lane id=":1311_7_0" index="0" disallow="pedestrian" speed="10.88" length="4.02" shape="35.90,180.50 34.05,176.93"/>
    </edge>
    <edge id=":1311_c0" function="crossing" crossingEdges="-1312 1312">
        <lane id=":1311_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="41.42,176.53 47.67,187.70" outlineShape="43.12,175.47 49.47,186.81 49.42,186.72 47.12,187.85 45.77,188.39 45.93,188.68 39.68,177.51 43.07,175.38 42.19,173.81 39.74,173.21 38.06,174.30 38.75,175.17 39.01,175.38"/>
    </edge>
    <edge id=":1311_c1" function="crossing" crossingEdges="1973 -1973">
        <lane id=":1311_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="33.81,179.48 39.16,175.97" outlineShape="32.71,177.81 38.06,174.30 38.75,175.17 39.51,175.78 40.33,176.12 41.21,176.19 41.83,176.07 40.26,177.65 34.90,181.15 34.50,181.42 33.97,180.04"/>
    </edge>
    <edge id=":1311_c2" function="crossing" crossingEdges="1969 -1969">
        <lane id=":1311_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="40.83,191.79 35.00,189.14" outlineShape="40.00,193.61 34.17,190.96 34.95,188.80 35.25,187.05 42.26,190.24 41.18,191.45"/>
    </edge>
    <edge id=":1311_w0" function="walkingarea">
        <lane id=":1311_w0_0" index="0" allow="pedestrian" speed="2.78" length="7.13" width="4.00" shape="40.00,193.61 41.82,194.44 50.40,188.47 49.42,186.72 47.12,187.85 45.25,188.60 43.71,189.24 42.38,190.10 41.18,191.45"/>
    </edge>
    <edge id=":1311_w1" function="walkingarea">
        <lane id=":1311_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.03" width="4.00" shape="43.17,175.55 42.19,173.81 39.74,173.21 38.06,174.30 38.75,175.17 39.51,175.78 40.33,176.12 41.21,176.19 42.16,176.01"/>
    </edge>
    <edge id=":1311_w2" function="walkingarea">
        <lane id=":1311_w2_0" index="0" allow="pedestrian" speed="2.78" length="8.13" width="4.00" shape="32.71,177.81 31.04,178.90 32.35,190.13 34.17,190.96 34.95,188.80 35.32,186.64 35.27,184.45 34.83,182.25 33.97,180.04"/>
    </edge>
    <edge id=":1522_w0" function="walkingarea">
        <lane id=":1522_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.80" width="2.00" shape="86.96,1052.26 86.00,1050.51 94.06,1065.25 93.10,1063.50"/>
    </edge>
    <edge id=":1526_0" function="internal">
        <lane id=":1526_0_0" index="0" disallow="pedestrian" speed="12.79" length="12.02" shape="258.37,1046.32 255.55,1045.39 254.49,1043.17 253.67,1040.28 251.57,1037.38"/>
    </edge>
    <edge id=":1526_1" function="internal">
        <lane id=":1526_1_0" index="0" disallow="pedestrian" speed="8.71" length="6.18" shape="253.61,1034.92 254.85,1035.90 255.83,1036.43 256.92,1036.66 258.51,1036.72"/>
        <lane id=":1526_1_1" index="1" disallow="pedestrian" speed="9.84" length="6.18" shape="253.61,1034.92 258.46,1039.92"/>
    </edge>
    <edge id=":1526_c0" function="crossing" crossingEdges="-1741 1741">
        <lane id=":1526_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="256.53,1035.09 256.35,1047.89" outlineShape="258.53,1035.02 258.35,1048.02 254.34,1048.43 255.70,1049.46 258.32,1049.92 258.35,1047.92 254.35,1047.86 254.53,1035.07 254.90,1033.35 254.63,1033.69 255.33,1034.25 255.89,1034.64 256.40,1034.89 256.95,1035.03 257.63,1035.10"/>
    </edge>
    <edge id=":1526_w0" function="walkingarea">
        <lane id=":1526_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.54" width="4.00" shape="250.55,1038.62 249.27,1040.16 251.26,1042.35 252.42,1044.55 253.23,1046.60 254.16,1048.29 255.70,1049.46 258.32,1049.92 258.35,1047.92 255.99,1047.47 254.67,1046.33 253.93,1044.69 253.30,1042.73 252.33,1040.64"/>
    </edge>
    <edge id=":1526_w1" function="walkingarea">
        <lane id=":1526_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.75" width="4.00" shape="258.53,1035.12 258.56,1033.12 255.90,1032.14 254.63,1033.69 255.33,1034.25 255.89,1034.64 256.40,1034.89 256.95,1035.03 257.63,1035.10"/>
    </edge>
    <edge id=":1634_w0" function="walkingarea">
        <lane id=":1634_w0_0" index="0" allow="pedestrian" speed="2.78" length="11.60" width="2.00" shape="18.66,502.94 18.32,500.97 20.67,514.36 20.32,512.39"/>
    </edge>
    <edge id=":1756_w0" function="walkingarea">
        <lane id=":1756_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.80" width="2.00" shape="496.13,1078.23 495.60,1080.15 500.10,1063.97 499.57,1065.89"/>
    </edge>
    <edge id=":1850_0" function="internal">
        <lane id=":1850_0_0" index="0" disallow="pedestrian" speed="5.77" length="2.99" shape="346.33,473.82 345.61,474.08 344.99,474.47 344.46,474.98 344.04,475.62"/>
    </edge>
    <edge id=":1850_1" function="internal">
        <lane id=":1850_1_0" index="0" disallow="pedestrian" speed="7.68" length="5.65" shape="341.22,474.11 342.02,472.91 343.00,471.94 344.18,471.21 345.54,470.72"/>
    </edge>
    <edge id=":1850_c0" function="crossing" crossingEdges="-1965 1965">
        <lane id=":1850_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="343.20,469.67 344.78,475.87" outlineShape="345.14,469.17 346.72,475.37 345.45,476.37 347.22,477.31 346.74,475.44 342.85,476.36 341.26,470.16 341.51,471.13 342.01,470.68 342.95,470.04 344.00,469.54"/>
    </edge>
    <edge id=":1850_w0" function="walkingarea">
        <lane id=":1850_w0_0" index="0" allow="pedestrian" speed="2.78" length="1.62" width="4.00" shape="345.45,476.37 347.22,477.31 346.72,475.37 346.45,475.46 346.20,475.58 345.98,475.73 345.78,475.91 345.60,476.13"/>
    </edge>
    <edge id=":1850_w1" function="walkingarea">
        <lane id=":1850_w1_0" index="0" allow="pedestrian" speed="2.78" length="5.06" width="4.00" shape="345.14,469.17 344.65,467.23 343.23,467.69 341.94,468.31 340.77,469.10 339.74,470.04 338.83,471.15 338.04,472.41 339.81,473.36 340.44,472.33 341.18,471.44 342.01,470.68 342.95,470.04 344.00,469.54"/>
    </edge>
    <edge id=":1961_w0" function="walkingarea">
        <lane id=":1961_w0_0" index="0" allow="pedestrian" speed="2.78" length="11.60" width="2.00" shape="650.42,283.68 652.29,284.39 639.56,279.60 641.43,280.30"/>
    </edge>
    <edge id=":1963_w0" function="walkingarea">
        <lane id=":1963_w0_0" index="0" allow="pedestrian" speed="2.78" length="11.60" width="2.00" shape="739.52,363.00 739.67,365.00 738.65,351.43 738.80,353.43"/>
    </edge>
    <edge id=":1972_w0" function="walkingarea">
        <lane id=":1972_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.40" width="2.00" shape="2.68,120.29 4.35,119.19 -4.35,124.89 -2.68,123.79"/>
    </edge>
    <edge id=":2_0" function="internal">
        <lane id=":2_0_0" index="0" disallow="pedestrian" speed="6.25" length="5.84" shape="243.77,196.96 241.95,194.70 239.99,193.80 239.22,193.98"/>
    </edge>
    <edge id=":2_1" function="internal">
        <lane id=":2_1_0" index="0" disallow="pedestrian" speed="13.89" length="20.06" shape="243.77,196.96 240.75,191.84 238.32,188.45 235.17,185.85 229.99,183.09"/>
    </edge>
    <edge id=":2_2" function="internal">
        <lane id=":2_2_0" index="0" disallow="pedestrian" speed="9.52" length="6.65" shape="243.77,196.96 241.05,191.51 240.91,190.97"/>
    </edge>
    <edge id=":2_14" function="internal">
        <lane id=":2_14_0" index="0" disallow="pedestrian" speed="6.25" length="4.27" shape="239.22,193.98 237.89,194.28 235.65,196.13"/>
    </edge>
    <edge id=":2_15" function="internal">
        <lane id=":2_15_0" index="0" disallow="pedestrian" speed="9.52" length="11.22" shape="240.91,190.97 239.88,186.96 240.27,183.29 242.23,180.52"/>
    </edge>
    <edge id=":2_3" function="internal">
        <lane id=":2_3_0" index="0" disallow="pedestrian" speed="7.54" length="6.81" shape="246.38,185.38 244.96,187.23 244.50,189.50 244.91,191.62"/>
    </edge>
    <edge id=":2_4" function="internal">
        <lane id=":2_4_0" index="0" disallow="pedestrian" speed="13.89" length="15.41" shape="246.38,185.38 242.99,188.35 240.77,190.50 238.67,192.78 235.65,196.13"/>
        <lane id=":2_4_1" index="1" disallow="pedestrian" speed="13.89" length="15.41" shape="244.30,182.95 240.82,186.00 238.54,188.20 236.39,190.53 233.28,193.97"/>
    </edge>
    <edge id=":2_6" function="internal">
        <lane id=":2_6_0" index="0" disallow="pedestrian" speed="9.91" length="3.31" shape="244.30,182.95 241.45,184.63"/>
    </edge>
    <edge id=":2_16" function="internal">
        <lane id=":2_16_0" index="0" disallow="pedestrian" speed="7.54" length="4.05" shape="244.91,191.62 245.03,192.20 246.52,195.32"/>
    </edge>
    <edge id=":2_17" function="internal">
        <lane id=":2_17_0" index="0" disallow="pedestrian" speed="9.91" length="11.84" shape="241.45,184.63 238.11,185.22 234.29,184.70 229.99,183.09"/>
    </edge>
    <edge id=":2_7" function="internal">
        <lane id=":2_7_0" index="0" disallow="pedestrian" speed="7.98" length="5.50" shape="231.36,180.20 233.43,180.79 235.58,180.63 236.69,180.19"/>
    </edge>
    <edge id=":2_8" function="internal">
        <lane id=":2_8_0" index="0" disallow="pedestrian" speed="13.89" length="21.91" shape="231.36,180.20 236.82,183.17 240.41,186.15 243.27,189.94 246.52,195.32"/>
    </edge>
    <edge id=":2_9" function="internal">
        <lane id=":2_9_0" index="0" disallow="pedestrian" speed="7.96" length="4.87" shape="231.36,180.20 235.27,182.86 235.34,182.99"/>
    </edge>
    <edge id=":2_18" function="internal">
        <lane id=":2_18_0" index="0" disallow="pedestrian" speed="7.98" length="4.08" shape="236.69,180.19 237.82,179.73 240.15,178.08"/>
    </edge>
    <edge id=":2_19" function="internal">
        <lane id=":2_19_0" index="0" disallow="pedestrian" speed="7.96" length="12.34" shape="235.34,182.99 236.90,186.04 236.23,189.75 233.28,193.97"/>
    </edge>
    <edge id=":2_10" function="internal">
        <lane id=":2_10_0" index="0" disallow="pedestrian" speed="6.45" length="6.47" shape="230.92,191.81 232.84,189.10 233.32,186.75 233.00,186.07"/>
    </edge>
    <edge id=":2_11" function="internal">
        <lane id=":2_11_0" index="0" disallow="pedestrian" speed="13.89" length="16.34" shape="230.92,191.81 233.83,187.85 235.27,184.67 236.84,181.63 240.15,178.08"/>
        <lane id=":2_11_1" index="1" disallow="pedestrian" speed="13.89" length="16.34" shape="230.92,191.81 234.10,188.29 236.31,185.90 238.65,183.64 242.23,180.52"/>
    </edge>
    <edge id=":2_13" function="internal">
        <lane id=":2_13_0" index="0" disallow="pedestrian" speed="8.49" length="4.08" shape="230.92,191.81 234.15,189.31"/>
    </edge>
    <edge id=":2_20" function="internal">
        <lane id=":2_20_0" index="0" disallow="pedestrian" speed="6.45" length="4.37" shape="233.00,186.07 232.37,184.74 229.99,183.09"/>
    </edge>
    <edge id=":2_21" function="internal">
        <lane id=":2_21_0" index="0" disallow="pedestrian" speed="8.49" length="15.63" shape="234.15,189.31 234.96,188.67 238.91,188.21 242.76,190.42 246.52,195.32"/>
    </edge>
    <edge id=":2_c0" function="crossing" crossingEdges="-3 3">
        <lane id=":2_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="246.87,192.78 241.37,196.05" outlineShape="247.90,194.50 242.40,197.77 241.57,196.64 240.71,195.92 239.80,195.61 238.85,195.73 240.35,194.34 245.85,191.06 246.32,190.79 246.39,191.17 246.97,192.75"/>
    </edge>
    <edge id=":2_c1" function="crossing" crossingEdges="211 -211">
        <lane id=":2_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="237.59,178.16 245.90,187.90" outlineShape="239.11,176.87 247.42,186.60 247.49,186.67 247.42,186.60 246.66,187.48 246.23,188.54 246.14,189.77 246.39,191.17 246.63,191.83 235.61,178.93 236.57,178.57 237.82,177.85"/>
    </edge>
    <edge id=":2_c2" function="crossing" crossingEdges="1024 -1024">
        <lane id=":2_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="231.11,185.40 233.86,179.62" outlineShape="229.31,184.54 232.09,178.67 233.11,179.12 234.22,179.20 235.37,179.02 236.50,178.60 235.66,180.47 232.92,186.25 231.42,187.97 231.54,187.10 231.24,186.12 230.50,185.27"/>
    </edge>
    <edge id=":2_c3" function="crossing" crossingEdges="243 -243">
        <lane id=":2_c3_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="238.18,195.73 231.09,189.26" outlineShape="236.83,197.21 229.74,190.74 230.79,189.40 231.39,188.19 231.54,187.10 231.48,186.91 232.43,187.78 239.53,194.25 240.73,195.93 239.80,195.61 238.85,195.73 237.86,196.26"/>
    </edge>
    <edge id=":2_w0" function="walkingarea">
        <lane id=":2_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.35" width="4.00" shape="236.83,197.21 238.31,198.55 240.68,198.80 242.40,197.77 241.57,196.64 240.71,195.92 239.80,195.61 238.85,195.73 237.86,196.26"/>
    </edge>
    <edge id=":2_w1" function="walkingarea">
        <lane id=":2_w1_0" index="0" allow="pedestrian" speed="2.78" length="4.73" width="4.00" shape="247.90,194.50 249.62,193.48 248.72,188.12 247.42,186.60 246.66,187.48 246.23,188.54 246.14,189.77 246.39,191.17 246.97,192.75"/>
    </edge>
    <edge id=":2_w2" function="walkingarea">
        <lane id=":2_w2_0" index="0" allow="pedestrian" speed="2.78" length="4.27" width="4.00" shape="239.11,176.87 237.81,175.34 232.91,176.95 232.05,178.76 233.11,179.12 234.22,179.20 235.37,179.02 236.57,178.57 237.82,177.85"/>
    </edge>
    <edge id=":2_w3" function="walkingarea">
        <lane id=":2_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.75" width="4.00" shape="229.31,184.54 228.45,186.35 228.26,189.39 229.74,190.74 230.79,189.40 231.39,188.19 231.54,187.10 231.24,186.12 230.50,185.27"/>
    </edge>
    <edge id=":223_w0" function="walkingarea">
        <lane id=":223_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.40" width="2.00" shape="203.81,660.01 202.35,658.65 209.97,665.71 208.51,664.35"/>
    </edge>
    <edge id=":229_0" function="internal">
        <lane id=":229_0_0" index="0" disallow="pedestrian" speed="6.50" length="4.70" shape="384.84,602.88 382.39,603.17 380.63,604.18 380.51,604.35"/>
    </edge>
    <edge id=":229_1" function="internal">
        <lane id=":229_1_0" index="0" disallow="pedestrian" speed="13.89" length="13.40" shape="384.91,599.68 380.93,599.59 378.20,599.37 375.54,598.78 371.76,597.59"/>
    </edge>
    <edge id=":229_7" function="internal">
        <lane id=":229_7_0" index="0" disallow="pedestrian" speed="6.50" length="4.28" shape="380.51,604.35 379.54,605.89 379.12,608.32"/>
    </edge>
    <edge id=":229_2" function="internal">
        <lane id=":229_2_0" index="0" disallow="pedestrian" speed="13.89" length="11.96" shape="373.79,591.52 377.03,592.54 379.31,593.03 381.64,593.20 385.05,593.28"/>
        <lane id=":229_2_1" index="1" disallow="pedestrian" speed="13.89" length="11.96" shape="372.77,594.55 376.28,595.66 378.76,596.20 381.29,596.40 384.98,596.48"/>
    </edge>
    <edge id=":229_4" function="internal">
        <lane id=":229_4_0" index="0" disallow="pedestrian" speed="9.62" length="3.19" shape="372.77,594.55 375.53,596.17"/>
    </edge>
    <edge id=":229_8" function="internal">
        <lane id=":229_8_0" index="0" disallow="pedestrian" speed="9.62" length="13.04" shape="375.53,596.17 375.67,596.25 377.69,599.11 378.84,603.13 379.12,608.32"/>
    </edge>
    <edge id=":229_5" function="internal">
        <lane id=":229_5_0" index="0" disallow="pedestrian" speed="8.39" length="7.54" shape="375.92,608.23 375.76,604.13 375.01,600.99 374.90,600.81"/>
    </edge>
    <edge id=":229_6" function="internal">
        <lane id=":229_6_0" index="0" disallow="pedestrian" speed="8.67" length="12.66" shape="375.92,608.23 376.61,603.02 378.35,599.32 380.96,597.28"/>
    </edge>
    <edge id=":229_9" function="internal">
        <lane id=":229_9_0" index="0" disallow="pedestrian" speed="8.39" length="4.62" shape="374.90,600.81 373.67,598.81 371.76,597.59"/>
    </edge>
    <edge id=":229_10" function="internal">
        <lane id=":229_10_0" index="0" disallow="pedestrian" speed="8.67" length="4.12" shape="380.96,597.28 381.14,597.14 384.98,596.48"/>
    </edge>
    <edge id=":229_c0" function="crossing" crossingEdges="250 -250">
        <lane id=":229_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="383.08,591.64 382.80,604.43" outlineShape="385.08,591.58 384.80,604.48 383.58,604.56 382.58,604.87 381.79,605.40 381.22,606.16 381.10,606.51 380.80,604.39 381.08,591.59 382.75,591.63"/>
    </edge>
    <edge id=":229_c1" function="crossing" crossingEdges="-230 230">
        <lane id=":229_c1_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="373.15,599.74 376.19,590.64" outlineShape="371.25,599.11 374.29,590.00 374.33,589.91 374.29,590.00 376.51,590.72 378.12,591.16 374.03,603.43 373.66,601.93 373.05,600.60 372.25,599.66"/>
    </edge>
    <edge id=":229_c2" function="crossing" crossingEdges="256 -256">
        <lane id=":229_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="380.78,606.36 374.38,606.19" outlineShape="380.72,608.36 374.32,608.19 374.30,605.72 374.14,604.18 374.43,604.19 380.83,604.36 382.93,604.76 382.58,604.87 381.79,605.40 381.22,606.16 380.87,607.15"/>
    </edge>
    <edge id=":229_w0" function="walkingarea">
        <lane id=":229_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.28" width="4.00" shape="380.72,608.36 382.72,608.41 384.76,606.48 384.80,604.48 383.58,604.56 382.58,604.87 381.79,605.40 381.22,606.16 380.87,607.15"/>
    </edge>
    <edge id=":229_w1" function="walkingarea">
        <lane id=":229_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.64" width="4.00" shape="385.08,591.68 385.13,589.68 374.93,588.10 374.29,590.00 376.51,590.72 378.18,591.18 379.58,591.44 381.01,591.58 382.75,591.63"/>
    </edge>
    <edge id=":229_w2" function="walkingarea">
        <lane id=":229_w2_0" index="0" allow="pedestrian" speed="2.78" length="5.82" width="4.00" shape="371.25,599.11 370.62,601.00 372.33,608.14 374.32,608.19 374.30,605.72 374.08,603.63 373.66,601.93 373.05,600.60 372.25,599.66"/>
    </edge>
    <edge id=":242_0" function="internal">
        <lane id=":242_0_0" index="0" disallow="pedestrian" speed="13.89" length="22.10" shape="181.94,254.98 177.12,259.41 173.01,261.63 168.58,263.13 162.81,265.41"/>
    </edge>
    <edge id=":242_1" function="internal">
        <lane id=":242_1_0" index="0" disallow="pedestrian" speed="7.80" length="5.42" shape="179.57,252.82 175.42,256.31"/>
    </edge>
    <edge id=":242_6" function="internal">
        <lane id=":242_6_0" index="0" disallow="pedestrian" speed="7.80" length="13.26" shape="175.42,256.31 175.28,256.42 171.61,257.14 168.55,254.98 166.12,249.94"/>
    </edge>
    <edge id=":242_2" function="internal">
        <lane id=":242_2_0" index="0" disallow="pedestrian" speed="6.18" length="11.18" shape="169.16,248.94 170.62,251.96 172.44,253.25 174.64,252.82 177.21,250.67"/>
    </edge>
    <edge id=":242_3" function="internal">
        <lane id=":242_3_0" index="0" disallow="pedestrian" speed="9.76" length="19.63" shape="169.16,248.94 170.20,254.36 169.49,258.91 167.03,262.60 162.81,265.41"/>
    </edge>
    <edge id=":242_4" function="internal">
        <lane id=":242_4_0" index="0" disallow="pedestrian" speed="7.96" length="8.73" shape="161.45,262.51 163.32,260.97 164.21,258.52 164.13,255.18 164.04,254.83"/>
    </edge>
    <edge id=":242_5" function="internal">
        <lane id=":242_5_0" index="0" disallow="pedestrian" speed="13.89" length="19.95" shape="161.45,262.51 166.75,259.93 170.19,257.76 173.20,255.00 177.21,250.67"/>
    </edge>
    <edge id=":242_7" function="internal">
        <lane id=":242_7_0" index="0" disallow="pedestrian" speed="7.96" length="4.01" shape="164.04,254.83 163.08,250.94"/>
    </edge>
    <edge id=":242_c0" function="crossing" crossingEdges="-243 243">
        <lane id=":242_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="174.68,251.07 181.77,257.54" outlineShape="175.95,249.52 183.12,256.06 181.71,260.19 184.59,257.41 183.12,256.06 180.42,259.02 173.33,252.54 172.03,250.86 172.86,251.31 173.81,251.24 174.86,250.67"/>
    </edge>
    <edge id=":242_c1" function="crossing" crossingEdges="327 -327">
        <lane id=":242_c1_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="162.18,253.34 171.30,250.34" outlineShape="161.56,251.44 170.68,248.44 171.30,249.91 172.02,250.86 172.86,251.31 173.80,251.24 171.93,252.24 162.80,255.24 162.51,255.34 162.27,253.94"/>
    </edge>
    <edge id=":242_c2" function="crossing" crossingEdges="295 -295">
        <lane id=":242_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="165.30,266.02 162.59,260.22" outlineShape="163.48,266.86 160.77,261.06 161.75,260.35 162.38,259.28 162.68,257.86 162.67,257.58 164.40,259.37 167.11,265.17 167.17,265.31"/>
    </edge>
    <edge id=":242_w0" function="walkingarea">
        <lane id=":242_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.52" width="4.00" shape="163.48,266.86 164.33,268.67 168.51,266.88 172.11,265.51 175.33,264.22 178.36,262.67 181.38,260.51 184.59,257.41 183.12,256.06 179.75,259.41 176.93,261.49 174.27,262.79 171.41,263.79 167.94,264.99"/>
    </edge>
    <edge id=":242_w1" function="walkingarea">
        <lane id=":242_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.36" width="4.00" shape="176.03,249.59 174.55,248.24 172.58,247.82 170.68,248.44 171.30,249.91 172.02,250.86 172.86,251.31 173.81,251.24 174.86,250.67"/>
    </edge>
    <edge id=":242_w2" function="walkingarea">
        <lane id=":242_w2_0" index="0" allow="pedestrian" speed="2.78" length="5.92" width="4.00" shape="161.56,251.44 159.66,252.06 159.93,259.25 160.77,261.06 161.75,260.35 162.38,259.28 162.68,257.86 162.64,256.08 162.27,253.94"/>
    </edge>
    <edge id=":249_0" function="internal">
        <lane id=":249_0_0" index="0" disallow="pedestrian" speed="7.24" length="7.36" shape="489.81,607.56 487.36,607.06 485.12,607.81 483.34,609.57"/>
    </edge>
    <edge id=":249_1" function="internal">
        <lane id=":249_1_0" index="0" disallow="pedestrian" speed="13.89" length="16.90" shape="489.81,607.56 485.35,605.80 482.13,605.06 478.79,604.89 473.96,604.84"/>
        <lane id=":249_1_1" index="1" disallow="pedestrian" speed="13.89" length="16.90" shape="491.09,604.62 486.29,602.73 482.83,601.91 479.23,601.71 474.03,601.65"/>
    </edge>
    <edge id=":249_3" function="internal">
        <lane id=":249_3_0" index="0" disallow="pedestrian" speed="9.76" length="4.27" shape="491.09,604.62 487.81,602.47 487.61,602.18"/>
    </edge>
    <edge id=":249_13" function="internal">
        <lane id=":249_13_0" index="0" disallow="pedestrian" speed="7.24" length="4.04" shape="483.34,609.57 483.10,609.81 481.30,613.05"/>
    </edge>
    <edge id=":249_14" function="internal">
        <lane id=":249_14_0" index="0" disallow="pedestrian" speed="9.76" length="12.64" shape="487.61,602.18 485.67,599.36 484.67,595.29 484.79,590.26"/>
    </edge>
    <edge id=":249_4" function="internal">
        <lane id=":249_4_0" index="0" disallow="pedestrian" speed="8.54" length="8.47" shape="487.97,590.66 487.83,594.59 488.52,597.74 489.23,598.85"/>
    </edge>
    <edge id=":249_5" function="internal">
        <lane id=":249_5_0" index="0" disallow="pedestrian" speed="13.89" length="23.47" shape="487.97,590.66 486.96,597.06 485.67,602.14 483.86,607.08 481.30,613.05"/>
    </edge>
    <edge id=":249_6" function="internal">
        <lane id=":249_6_0" index="0" disallow="pedestrian" speed="9.73" length="5.11" shape="487.97,590.66 486.56,595.57"/>
    </edge>
    <edge id=":249_15" function="internal">
        <lane id=":249_15_0" index="0" disallow="pedestrian" speed="8.54" length="4.30" shape="489.23,598.85 490.03,600.10 492.36,601.69"/>
    </edge>
    <edge id=":249_16" function="internal">
        <lane id=":249_16_0" index="0" disallow="pedestrian" speed="9.73" length="14.69" shape="486.56,595.57 483.77,599.04 479.59,601.06 474.03,601.65"/>
    </edge>
    <edge id=":249_7" function="internal">
        <lane id=":249_7_0" index="0" disallow="pedestrian" speed="7.93" length="8.04" shape="474.17,595.25 478.57,595.02 481.81,594.11 482.03,593.94"/>
    </edge>
    <edge id=":249_8" function="internal">
        <lane id=":249_8_0" index="0" disallow="pedestrian" speed="13.89" length="19.57" shape="474.17,595.25 479.84,595.80 483.56,597.10 487.14,599.09 492.36,601.69"/>
    </edge>
    <edge id=":249_9" function="internal">
        <lane id=":249_9_0" index="0" disallow="pedestrian" speed="8.47" length="4.15" shape="474.10,598.45 478.18,599.21"/>
    </edge>
    <edge id=":249_17" function="internal">
        <lane id=":249_17_0" index="0" disallow="pedestrian" speed="7.93" length="4.78" shape="482.03,593.94 483.88,592.53 484.79,590.26"/>
    </edge>
    <edge id=":249_18" function="internal">
        <lane id=":249_18_0" index="0" disallow="pedestrian" speed="8.47" length="16.67" shape="478.18,599.21 479.60,599.47 482.63,602.24 483.20,606.77 481.30,613.05"/>
    </edge>
    <edge id=":249_10" function="internal">
        <lane id=":249_10_0" index="0" disallow="pedestrian" speed="6.21" length="6.29" shape="478.37,611.76 479.21,608.80 478.75,606.66 477.93,606.04"/>
    </edge>
    <edge id=":249_11" function="internal">
        <lane id=":249_11_0" index="0" disallow="pedestrian" speed="13.89" length="22.56" shape="478.37,611.76 480.89,605.93 482.62,601.30 483.83,596.52 484.79,590.26"/>
    </edge>
    <edge id=":249_12" function="internal">
        <lane id=":249_12_0" index="0" disallow="pedestrian" speed="9.25" length="6.71" shape="478.37,611.76 481.47,606.04 481.61,605.90"/>
    </edge>
    <edge id=":249_19" function="internal">
        <lane id=":249_19_0" index="0" disallow="pedestrian" speed="6.21" length="4.25" shape="477.93,606.04 477.00,605.34 473.96,604.84"/>
    </edge>
    <edge id=":249_20" function="internal">
        <lane id=":249_20_0" index="0" disallow="pedestrian" speed="9.25" length="12.58" shape="481.61,605.90 484.84,602.46 488.47,601.00 492.36,601.69"/>
    </edge>
    <edge id=":249_c0" function="crossing" crossingEdges="332 -332">
        <lane id=":249_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="491.17,599.42 487.34,608.22" outlineShape="493.00,600.22 489.17,609.02 487.98,608.71 486.83,608.83 485.74,609.39 485.27,609.85 485.50,607.43 489.33,598.62 490.01,597.06 490.67,598.33 491.69,599.43"/>
    </edge>
    <edge id=":249_c1" function="crossing" crossingEdges="340 -340">
        <lane id=":249_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="482.96,592.05 489.30,592.85" outlineShape="483.11,590.05 489.56,590.86 489.39,593.19 489.50,594.89 489.05,594.83 482.70,594.03 480.48,592.91 480.72,592.84 481.99,592.14 482.82,591.21"/>
    </edge>
    <edge id=":249_c2" function="crossing" crossingEdges="-250 250">
        <lane id=":249_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="475.92,606.49 476.20,593.69" outlineShape="473.92,606.54 474.20,593.65 476.82,593.60 478.21,593.43 478.20,593.74 477.92,606.53 477.46,608.57 477.16,607.67 476.47,607.01 475.39,606.60"/>
    </edge>
    <edge id=":249_c3" function="crossing" crossingEdges="344 -344">
        <lane id=":249_c3_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="483.57,611.86 477.71,609.29" outlineShape="482.77,613.69 476.91,611.12 477.38,609.72 477.46,608.57 477.16,607.67 476.47,607.01 478.51,607.46 484.37,610.02 484.86,610.24 484.70,610.39 483.71,611.82"/>
    </edge>
    <edge id=":249_w0" function="walkingarea">
        <lane id=":249_w0_0" index="0" allow="pedestrian" speed="2.78" length="4.79" width="4.00" shape="482.77,613.69 484.60,614.49 488.37,610.86 489.17,609.02 487.98,608.71 486.83,608.83 485.74,609.39 484.70,610.39 483.71,611.82"/>
    </edge>
    <edge id=":249_w1" function="walkingarea">
        <lane id=":249_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.03" width="4.00" shape="493.00,600.22 493.80,598.38 491.54,591.11 489.56,590.86 489.39,593.19 489.52,595.21 489.95,596.93 490.67,598.33 491.69,599.43"/>
    </edge>
    <edge id=":249_w2" function="walkingarea">
        <lane id=":249_w2_0" index="0" allow="pedestrian" speed="2.78" length="5.95" width="4.00" shape="483.21,590.06 481.22,589.81 474.25,591.65 474.20,593.65 476.82,593.60 478.99,593.33 480.72,592.84 481.99,592.14 482.82,591.21"/>
    </edge>
    <edge id=":249_w3" function="walkingarea">
        <lane id=":249_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.36" width="4.00" shape="473.92,606.44 473.88,608.44 475.07,610.32 476.91,611.12 477.38,609.72 477.46,608.57 477.16,607.67 476.47,607.01 475.39,606.60"/>
    </edge>
    <edge id=":255_0" function="internal">
        <lane id=":255_0_0" index="0" disallow="pedestrian" speed="7.99" length="7.25" shape="377.07,695.95 375.77,694.97 374.21,694.36 372.38,694.13 370.29,694.27"/>
    </edge>
    <edge id=":255_1" function="internal">
        <lane id=":255_1_0" index="0" disallow="pedestrian" speed="11.95" length="13.87" shape="377.07,695.95 375.60,693.85 374.59,690.96 374.03,687.26 373.93,682.76"/>
    </edge>
    <edge id=":255_2" function="internal">
        <lane id=":255_2_0" index="0" disallow="pedestrian" speed="10.17" length="9.92" shape="377.13,682.84 377.37,684.89 378.19,687.00 379.60,689.18 381.60,691.42"/>
    </edge>
    <edge id=":255_3" function="internal">
        <lane id=":255_3_0" index="0" disallow="pedestrian" speed="8.65" length="14.53" shape="377.13,682.84 376.60,687.48 375.28,690.93 373.18,693.19 370.29,694.27"/>
    </edge>
    <edge id=":255_4" function="internal">
        <lane id=":255_4_0" index="0" disallow="pedestrian" speed="6.43" length="3.15" shape="369.34,687.94 371.31,687.37 372.19,686.71"/>
    </edge>
    <edge id=":255_5" function="internal">
        <lane id=":255_5_0" index="0" disallow="pedestrian" speed="10.62" length="13.22" shape="369.34,687.94 372.97,687.73 376.22,688.24 379.10,689.47 381.60,691.42"/>
        <lane id=":255_5_1" index="1" disallow="pedestrian" speed="9.40" length="10.23" shape="369.82,691.11 372.67,690.93 375.21,691.30 377.43,692.22 379.33,693.69"/>
    </edge>
    <edge id=":255_7" function="internal">
        <lane id=":255_7_0" index="0" disallow="pedestrian" speed="6.43" length="4.48" shape="372.19,686.71 372.73,686.31 373.60,684.78 373.93,682.76"/>
    </edge>
    <edge id=":255_c0" function="crossing" crossingEdges="350 -350">
        <lane id=":255_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="381.31,688.88 374.53,695.67" outlineShape="382.73,690.29 375.94,697.08 375.30,696.56 374.55,696.16 373.70,695.89 372.75,695.75 371.69,695.74 380.17,687.19 380.47,687.66 381.48,688.95"/>
    </edge>
    <edge id=":255_c1" function="crossing" crossingEdges="-256 256">
        <lane id=":255_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="372.28,684.72 378.68,684.89" outlineShape="372.33,682.72 378.73,682.89 378.82,684.02 379.14,685.19 379.69,686.40 380.01,686.92 378.63,686.89 372.23,686.72 370.07,686.13 370.86,685.75 371.49,685.22 371.94,684.53 372.22,683.70"/>
    </edge>
    <edge id=":255_c2" function="crossing" crossingEdges="346 -346">
        <lane id=":255_c2_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="372.50,695.56 371.08,686.07" outlineShape="370.52,695.86 369.11,686.36 369.09,686.26 370.07,686.13 370.86,685.75 371.49,685.22 371.94,684.53 372.22,683.70 373.06,685.77 374.48,695.27 374.62,696.20 373.70,695.89 372.75,695.75 371.69,695.74"/>
    </edge>
    <edge id=":255_w0" function="walkingarea">
        <lane id=":255_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.12" width="4.00" shape="370.52,695.86 370.82,697.83 374.53,698.50 375.94,697.08 375.30,696.56 374.55,696.16 373.70,695.89 372.75,695.75 371.69,695.74"/>
    </edge>
    <edge id=":255_w1" function="walkingarea">
        <lane id=":255_w1_0" index="0" allow="pedestrian" speed="2.78" length="4.96" width="4.00" shape="382.73,690.29 384.14,688.88 380.73,682.94 378.73,682.89 378.82,684.02 379.14,685.19 379.69,686.40 380.47,687.66 381.48,688.95"/>
    </edge>
    <edge id=":255_w2" function="walkingarea">
        <lane id=":255_w2_0" index="0" allow="pedestrian" speed="2.78" length="2.77" width="4.00" shape="372.33,682.72 370.34,682.66 368.81,684.38 369.11,686.36 370.07,686.13 370.86,685.75 371.49,685.22 371.94,684.53 372.22,683.70"/>
    </edge>
    <edge id=":274_w0" function="walkingarea">
        <lane id=":274_w0_0" index="0" allow="pedestrian" speed="2.78" length="11.60" width="2.00" shape="153.18,324.13 154.12,322.37 147.68,334.35 148.63,332.59"/>
    </edge>
    <edge id=":284_0" function="internal">
        <lane id=":284_0_0" index="0" disallow="pedestrian" speed="5.36" length="5.87" shape="447.42,339.83 446.46,338.53 445.32,337.86 444.00,337.81 442.49,338.38"/>
    </edge>
    <edge id=":284_1" function="internal">
        <lane id=":284_1_0" index="0" disallow="pedestrian" speed="8.49" length="16.31" shape="439.39,332.78 443.58,331.19 447.25,331.33 450.41,333.21 453.06,336.82"/>
        <lane id=":284_1_1" index="1" disallow="pedestrian" speed="7.10" length="11.09" shape="440.94,335.58 443.79,334.50 446.29,334.59 448.44,335.87 450.24,338.33"/>
    </edge>
    <edge id=":284_c0" function="crossing" crossingEdges="652 -652">
        <lane id=":284_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="453.53,334.30 445.06,338.82" outlineShape="454.47,336.07 446.00,340.59 443.27,339.78 444.24,341.53 445.92,340.63 444.12,337.06 452.59,332.54 452.18,332.76 452.49,333.05"/>
    </edge>
    <edge id=":284_w0" function="walkingarea">
        <lane id=":284_w0_0" index="0" allow="pedestrian" speed="2.78" length="1.97" width="4.00" shape="443.27,339.78 444.24,341.53 446.00,340.59 445.66,340.07 445.27,339.70 444.84,339.49 444.36,339.43 443.84,339.53"/>
    </edge>
    <edge id=":284_w1" function="walkingarea">
        <lane id=":284_w1_0" index="0" allow="pedestrian" speed="2.78" length="12.02" width="4.00" shape="454.47,336.07 456.24,335.13 453.91,331.59 451.28,329.10 448.34,327.66 445.08,327.27 441.52,327.93 437.65,329.63 438.62,331.38 441.92,329.93 444.96,329.36 447.74,329.70 450.25,330.93 452.49,333.05"/>
    </edge>
    <edge id=":292_0" function="internal">
        <lane id=":292_0_0" index="0" disallow="pedestrian" speed="13.89" length="18.77" shape="432.23,461.45 426.41,458.62 421.64,456.87 416.74,456.41 414.48,456.78"/>
    </edge>
    <edge id=":292_1" function="internal">
        <lane id=":292_1_0" index="0" disallow="pedestrian" speed="13.89" length="25.03" shape="432.23,461.45 426.20,458.39 421.23,455.36 416.82,451.67 412.45,446.60"/>
    </edge>
    <edge id=":292_2" function="internal">
        <lane id=":292_2_0" index="0" disallow="pedestrian" speed="9.10" length="4.80" shape="432.23,461.45 428.25,458.76"/>
    </edge>
    <edge id=":292_13" function="internal">
        <lane id=":292_13_0" index="0" disallow="pedestrian" speed="13.89" length="4.01" shape="414.48,456.78 410.52,457.45"/>
    </edge>
    <edge id=":292_14" function="internal">
        <lane id=":292_14_0" index="0" disallow="pedestrian" speed="9.10" length="19.71" shape="428.25,458.76 426.27,457.42 423.90,452.94 425.12,448.03 429.92,442.67"/>
    </edge>
    <edge id=":292_3" function="internal">
        <lane id=":292_3_0" index="0" disallow="pedestrian" speed="6.20" length="6.40" shape="434.05,447.56 431.97,449.88 431.44,452.02 431.95,452.97"/>
    </edge>
    <edge id=":292_4" function="internal">
        <lane id=":292_4_0" index="0" disallow="pedestrian" speed="13.89" length="25.90" shape="434.05,447.56 427.63,452.23 422.27,454.67 416.91,456.02 410.52,457.45"/>
    </edge>
    <edge id=":292_5" function="internal">
        <lane id=":292_5_0" index="0" disallow="pedestrian" speed="9.73" length="7.22" shape="431.99,445.11 426.03,449.21"/>
    </edge>
    <edge id=":292_15" function="internal">
        <lane id=":292_15_0" index="0" disallow="pedestrian" speed="6.20" length="4.24" shape="431.95,452.97 432.47,453.96 435.05,455.71"/>
    </edge>
    <edge id=":292_16" function="internal">
        <lane id=":292_16_0" index="0" disallow="pedestrian" speed="9.73" length="15.17" shape="426.03,449.21 420.79,450.82 416.27,449.95 412.45,446.60"/>
    </edge>
    <edge id=":292_6" function="internal">
        <lane id=":292_6_0" index="0" disallow="pedestrian" speed="7.85" length="10.19" shape="417.56,442.75 420.12,445.12 423.04,445.90 426.30,445.08 426.57,444.90"/>
    </edge>
    <edge id=":292_7" function="internal">
        <lane id=":292_7_0" index="0" disallow="pedestrian" speed="13.89" length="22.90" shape="417.56,442.75 421.68,447.76 425.10,450.69 429.12,452.88 435.05,455.71"/>
        <lane id=":292_7_1" index="1" disallow="pedestrian" speed="13.89" length="22.90" shape="415.00,444.67 419.40,450.04 423.03,453.18 427.31,455.55 433.64,458.58"/>
    </edge>
    <edge id=":292_9" function="internal">
        <lane id=":292_9_0" index="0" disallow="pedestrian" speed="7.79" length="3.51" shape="415.00,444.67 416.71,447.74"/>
    </edge>
    <edge id=":292_17" function="internal">
        <lane id=":292_17_0" index="0" disallow="pedestrian" speed="7.85" length="4.03" shape="426.57,444.90 429.92,442.67"/>
    </edge>
    <edge id=":292_18" function="internal">
        <lane id=":292_18_0" index="0" disallow="pedestrian" speed="7.79" length="13.91" shape="416.71,447.74 417.48,449.13 417.56,452.74 415.24,455.52 410.52,457.45"/>
    </edge>
    <edge id=":292_10" function="internal">
        <lane id=":292_10_0" index="0" disallow="pedestrian" speed="6.20" length="6.32" shape="409.73,454.34 412.59,453.17 414.00,451.49 413.97,450.46"/>
    </edge>
    <edge id=":292_11" function="internal">
        <lane id=":292_11_0" index="0" disallow="pedestrian" speed="13.89" length="23.61" shape="409.73,454.34 415.90,452.39 420.59,450.00 424.91,446.87 429.92,442.67"/>
    </edge>
    <edge id=":292_12" function="internal">
        <lane id=":292_12_0" index="0" disallow="pedestrian" speed="13.89" length="7.77" shape="409.73,454.34 416.02,453.21 417.39,453.29"/>
    </edge>
    <edge id=":292_19" function="internal">
        <lane id=":292_19_0" index="0" disallow="pedestrian" speed="6.20" length="4.25" shape="413.97,450.46 413.95,449.30 412.45,446.60"/>
    </edge>
    <edge id=":292_20" function="internal">
        <lane id=":292_20_0" index="0" disallow="pedestrian" speed="13.89" length="17.27" shape="417.39,453.29 421.23,453.53 426.67,455.31 433.64,458.58"/>
    </edge>
    <edge id=":292_c0" function="crossing" crossingEdges="358 -358">
        <lane id=":292_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="433.97,453.39 429.73,462.01" outlineShape="435.76,454.28 431.52,462.89 427.96,461.08 432.17,452.51 433.45,450.84 433.32,451.79 433.67,452.67 434.48,453.50"/>
    </edge>
    <edge id=":292_c1" function="crossing" crossingEdges="372 -372">
        <lane id=":292_c1_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="427.36,442.74 433.56,450.07" outlineShape="428.89,441.45 435.09,448.78 435.15,448.86 434.03,449.84 433.45,450.84 433.32,451.79 433.67,452.67 432.03,451.36 425.83,444.03 425.47,443.61 426.86,442.94"/>
    </edge>
    <edge id=":292_c2" function="crossing" crossingEdges="-293 293">
        <lane id=":292_c2_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="412.37,449.16 420.04,443.38" outlineShape="411.17,447.56 418.84,441.78 420.16,443.16 421.62,443.96 422.44,444.08 421.24,444.98 413.58,450.76 411.69,451.66 412.22,450.87 412.30,449.92 411.96,448.82"/>
    </edge>
    <edge id=":292_c3" function="crossing" crossingEdges="1965 -1965">
        <lane id=":292_c3_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="412.85,458.50 411.27,452.30" outlineShape="410.92,459.00 409.33,452.79 409.31,452.70 409.33,452.79 410.73,452.31 411.69,451.66 412.22,450.87 412.30,449.92 413.21,451.81 414.79,458.01 414.83,458.17"/>
    </edge>
    <edge id=":292_w0" function="walkingarea">
        <lane id=":292_w0_0" index="0" allow="pedestrian" speed="2.78" length="13.27" width="4.00" shape="410.92,459.00 411.41,460.93 430.64,464.68 431.52,462.89 427.43,460.81 424.26,459.25 421.50,458.23 418.68,457.82 415.32,458.06"/>
    </edge>
    <edge id=":292_w1" function="walkingarea">
        <lane id=":292_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.36" width="4.00" shape="435.76,454.28 436.64,452.48 436.38,450.31 435.09,448.78 434.03,449.84 433.45,450.84 433.32,451.79 433.67,452.67 434.48,453.50"/>
    </edge>
    <edge id=":292_w2" function="walkingarea">
        <lane id=":292_w2_0" index="0" allow="pedestrian" speed="2.78" length="6.16" width="4.00" shape="428.89,441.45 427.59,439.92 420.43,440.58 418.84,441.78 420.16,443.16 421.62,443.96 423.23,444.19 424.97,443.85 426.86,442.94"/>
    </edge>
    <edge id=":292_w3" function="walkingarea">
        <lane id=":292_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.36" width="4.00" shape="411.17,447.56 409.57,448.76 408.84,450.86 409.33,452.79 410.73,452.31 411.69,451.66 412.22,450.87 412.30,449.92 411.96,448.82"/>
    </edge>
    <edge id=":294_0" function="internal">
        <lane id=":294_0_0" index="0" disallow="pedestrian" speed="6.21" length="6.20" shape="76.34,314.78 74.34,312.49 72.30,311.70 71.38,312.02"/>
    </edge>
    <edge id=":294_1" function="internal">
        <lane id=":294_1_0" index="0" disallow="pedestrian" speed="13.89" length="19.00" shape="76.34,314.78 73.22,310.10 70.86,307.03 68.15,304.26 63.97,300.49"/>
    </edge>
    <edge id=":294_2" function="internal">
        <lane id=":294_2_0" index="0" disallow="pedestrian" speed="8.74" length="4.16" shape="76.34,314.78 74.66,310.98"/>
    </edge>
    <edge id=":294_13" function="internal">
        <lane id=":294_13_0" index="0" disallow="pedestrian" speed="6.21" length="4.26" shape="71.38,312.02 70.24,312.41 68.14,314.62"/>
    </edge>
    <edge id=":294_14" function="internal">
        <lane id=":294_14_0" index="0" disallow="pedestrian" speed="8.74" length="14.84" shape="74.66,310.98 74.34,310.25 74.60,306.21 77.13,302.69 81.92,299.67"/>
    </edge>
    <edge id=":294_3" function="internal">
        <lane id=":294_3_0" index="0" disallow="pedestrian" speed="6.63" length="6.29" shape="83.27,302.57 81.08,304.09 80.09,306.05 80.21,307.47"/>
    </edge>
    <edge id=":294_4" function="internal">
        <lane id=":294_4_0" index="0" disallow="pedestrian" speed="13.89" length="19.73" shape="83.27,302.57 78.00,305.07 74.53,307.17 71.64,309.99 68.14,314.62"/>
    </edge>
    <edge id=":294_5" function="internal">
        <lane id=":294_5_0" index="0" disallow="pedestrian" speed="11.41" length="7.07" shape="83.27,302.57 77.89,304.39 76.51,304.46"/>
    </edge>
    <edge id=":294_15" function="internal">
        <lane id=":294_15_0" index="0" disallow="pedestrian" speed="6.63" length="4.14" shape="80.21,307.47 80.30,308.44 81.70,311.28"/>
    </edge>
    <edge id=":294_16" function="internal">
        <lane id=":294_16_0" index="0" disallow="pedestrian" speed="11.41" length="13.59" shape="76.51,304.46 72.88,304.65 68.24,303.35 63.97,300.49"/>
    </edge>
    <edge id=":294_6" function="internal">
        <lane id=":294_6_0" index="0" disallow="pedestrian" speed="10.37" length="12.89" shape="66.10,298.10 69.56,300.40 73.35,301.43 77.47,301.18 78.11,300.97"/>
    </edge>
    <edge id=":294_7" function="internal">
        <lane id=":294_7_0" index="0" disallow="pedestrian" speed="13.89" length="20.23" shape="66.10,298.10 70.90,301.76 74.60,303.98 77.95,306.55 81.70,311.28"/>
        <lane id=":294_7_1" index="1" disallow="pedestrian" speed="13.89" length="20.23" shape="66.10,298.10 70.47,302.04 73.30,304.93 75.76,308.14 79.02,313.03"/>
    </edge>
    <edge id=":294_9" function="internal">
        <lane id=":294_9_0" index="0" disallow="pedestrian" speed="9.45" length="5.08" shape="66.10,298.10 69.40,301.96"/>
    </edge>
    <edge id=":294_17" function="internal">
        <lane id=":294_17_0" index="0" disallow="pedestrian" speed="10.37" length="4.02" shape="78.11,300.97 81.92,299.67"/>
    </edge>
    <edge id=":294_18" function="internal">
        <lane id=":294_18_0" index="0" disallow="pedestrian" speed="9.45" length="13.49" shape="69.40,301.96 70.84,305.99 70.42,310.21 68.14,314.62"/>
    </edge>
    <edge id=":294_10" function="internal">
        <lane id=":294_10_0" index="0" disallow="pedestrian" speed="7.56" length="6.91" shape="62.93,310.90 64.85,307.65 65.66,304.83 65.64,304.63"/>
    </edge>
    <edge id=":294_11" function="internal">
        <lane id=":294_11_0" index="0" disallow="pedestrian" speed="13.89" length="22.57" shape="62.93,310.90 67.33,305.95 71.43,303.50 76.03,301.94 81.92,299.67"/>
    </edge>
    <edge id=":294_12" function="internal">
        <lane id=":294_12_0" index="0" disallow="pedestrian" speed="7.79" length="5.00" shape="65.54,312.76 68.98,309.13"/>
    </edge>
    <edge id=":294_19" function="internal">
        <lane id=":294_19_0" index="0" disallow="pedestrian" speed="7.56" length="4.61" shape="65.64,304.63 65.37,302.45 63.97,300.49"/>
    </edge>
    <edge id=":294_20" function="internal">
        <lane id=":294_20_0" index="0" disallow="pedestrian" speed="7.79" length="12.18" shape="68.98,309.13 72.38,307.97 75.72,309.27 79.02,313.03"/>
    </edge>
    <edge id=":294_c0" function="crossing" crossingEdges="375 -375">
        <lane id=":294_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="81.94,308.73 73.91,313.99" outlineShape="83.03,310.40 75.00,315.66 74.10,314.51 73.19,313.82 72.26,313.57 71.33,313.78 72.81,312.31 80.84,307.06 81.80,306.43 81.77,306.52 81.81,307.67 82.23,308.96"/>
    </edge>
    <edge id=":294_c1" function="crossing" crossingEdges="-295 295">
        <lane id=":294_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="79.43,299.06 82.14,304.86" outlineShape="81.24,298.22 83.95,304.02 82.84,304.70 82.11,305.54 81.77,306.52 81.80,307.50 80.33,305.71 77.62,299.91 77.42,299.49 78.55,299.25"/>
    </edge>
    <edge id=":294_c2" function="crossing" crossingEdges="379 -379">
        <lane id=":294_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="64.40,303.02 68.65,298.23" outlineShape="62.91,301.69 67.16,296.91 67.23,296.83 67.16,296.91 69.17,298.38 70.62,299.04 70.15,299.56 65.89,304.35 63.83,305.64 64.00,305.02 64.02,303.73 63.66,302.62"/>
    </edge>
    <edge id=":294_c3" function="crossing" crossingEdges="381 -381">
        <lane id=":294_c3_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="70.60,313.92 62.79,308.34" outlineShape="69.44,315.55 61.63,309.97 62.81,308.14 63.60,306.49 63.95,306.71 71.77,312.29 73.19,313.82 72.26,313.57 71.33,313.78 70.39,314.44"/>
    </edge>
    <edge id=":294_w0" function="walkingarea">
        <lane id=":294_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.36" width="4.00" shape="69.44,315.55 71.07,316.71 73.33,316.75 75.00,315.66 74.10,314.51 73.19,313.82 72.26,313.57 71.33,313.78 70.39,314.44"/>
    </edge>
    <edge id=":294_w1" function="walkingarea">
        <lane id=":294_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.85" width="4.00" shape="83.03,310.40 84.71,309.31 84.80,305.83 83.95,304.02 82.84,304.70 82.11,305.54 81.77,306.52 81.81,307.67 82.23,308.96"/>
    </edge>
    <edge id=":294_w2" function="walkingarea">
        <lane id=":294_w2_0" index="0" allow="pedestrian" speed="2.78" length="8.75" width="4.00" shape="81.24,298.22 80.39,296.41 68.49,295.41 67.16,296.91 69.17,298.38 71.31,299.35 73.59,299.82 76.00,299.79 78.55,299.25"/>
    </edge>
    <edge id=":294_w3" function="walkingarea">
        <lane id=":294_w3_0" index="0" allow="pedestrian" speed="2.78" length="5.06" width="4.00" shape="62.91,301.69 61.58,303.18 60.00,308.81 61.63,309.97 62.81,308.14 63.60,306.49 64.00,305.02 64.02,303.73 63.66,302.62"/>
    </edge>
    <edge id=":326_0" function="internal">
        <lane id=":326_0_0" index="0" disallow="pedestrian" speed="6.32" length="9.71" shape="129.09,147.49 127.87,145.04 126.21,143.73 124.10,143.57 121.54,144.55"/>
        <lane id=":326_0_1" index="1" disallow="pedestrian" speed="7.85" length="15.63" shape="132.13,146.50 130.17,142.55 127.49,140.44 124.09,140.18 119.98,141.76"/>
    </edge>
    <edge id=":326_2" function="internal">
        <lane id=":326_2_0" index="0" disallow="pedestrian" speed="9.71" length="24.55" shape="116.85,136.17 122.83,134.05 127.87,134.90 131.99,138.72 135.17,145.50"/>
    </edge>
    <edge id=":326_c0" function="crossing" crossingEdges="-327 327">
        <lane id=":326_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="136.06,143.10 126.94,146.09" outlineShape="136.69,145.00 127.57,147.99 127.04,146.77 126.37,145.90 125.56,145.38 124.62,145.22 124.49,145.24 126.32,144.19 135.44,141.20 135.14,141.29"/>
    </edge>
    <edge id=":326_w0" function="walkingarea">
        <lane id=":326_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.51" width="4.00" shape="122.32,145.95 123.30,147.69 125.67,148.62 127.57,147.99 127.04,146.77 126.37,145.90 125.56,145.38 124.62,145.22 123.54,145.41"/>
    </edge>
    <edge id=":326_w1" function="walkingarea">
        <lane id=":326_w1_0" index="0" allow="pedestrian" speed="2.78" length="16.41" width="4.00" shape="136.69,145.00 138.59,144.37 136.43,140.37 132.98,136.82 128.67,134.01 123.96,132.25 119.28,131.82 115.10,133.03 116.07,134.78 120.69,132.80 124.84,132.29 128.51,133.26 131.71,135.70 134.44,139.61"/>
    </edge>
    <edge id=":331_0" function="internal">
        <lane id=":331_0_0" index="0" disallow="pedestrian" speed="13.89" length="20.03" shape="615.33,643.13 615.02,649.01 614.01,652.97 612.86,656.94 612.13,662.82"/>
    </edge>
    <edge id=":331_1" function="internal">
        <lane id=":331_1_0" index="0" disallow="pedestrian" speed="8.48" length="5.55" shape="612.13,643.23 611.42,648.73"/>
    </edge>
    <edge id=":331_7" function="internal">
        <lane id=":331_7_0" index="0" disallow="pedestrian" speed="8.48" length="15.90" shape="611.42,648.73 611.38,649.04 608.72,652.27 604.14,652.91 597.65,650.96"/>
    </edge>
    <edge id=":331_2" function="internal">
        <lane id=":331_2_0" index="0" disallow="pedestrian" speed="6.19" length="6.55" shape="598.92,648.03 601.99,648.89 604.15,648.40 604.80,647.45"/>
    </edge>
    <edge id=":331_3" function="internal">
        <lane id=":331_3_0" index="0" disallow="pedestrian" speed="11.27" length="16.96" shape="598.92,648.03 604.85,651.17 609.03,654.68 611.45,658.56 611.49,658.78"/>
    </edge>
    <edge id=":331_8" function="internal">
        <lane id=":331_8_0" index="0" disallow="pedestrian" speed="6.19" length="4.23" shape="604.80,647.45 605.39,646.58 605.73,643.42"/>
    </edge>
    <edge id=":331_9" function="internal">
        <lane id=":331_9_0" index="0" disallow="pedestrian" speed="11.27" length="4.08" shape="611.49,658.78 612.13,662.82"/>
    </edge>
    <edge id=":331_4" function="internal">
        <lane id=":331_4_0" index="0" disallow="pedestrian" speed="9.07" length="9.36" shape="605.73,662.53 605.22,660.31 603.49,658.13 600.54,655.99 599.95,655.70"/>
    </edge>
    <edge id=":331_5" function="internal">
        <lane id=":331_5_0" index="0" disallow="pedestrian" speed="13.89" length="19.23" shape="605.73,662.53 605.73,643.42"/>
        <lane id=":331_5_1" index="1" disallow="pedestrian" speed="13.89" length="19.23" shape="608.93,662.67 608.93,643.32"/>
    </edge>
    <edge id=":331_10" function="internal">
        <lane id=":331_10_0" index="0" disallow="pedestrian" speed="9.07" length="4.01" shape="599.95,655.70 596.37,653.90"/>
    </edge>
    <edge id=":331_c0" function="crossing" crossingEdges="389 -389">
        <lane id=":331_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="604.19,645.46 616.99,645.08" outlineShape="604.13,643.46 616.93,643.08 618.83,647.03 618.93,643.02 616.93,643.08 617.05,647.08 604.25,647.46 602.17,647.13 603.07,646.81 603.69,646.10 604.05,644.98"/>
    </edge>
    <edge id=":331_c1" function="crossing" crossingEdges="-332 332">
        <lane id=":331_c1_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="597.57,656.16 601.40,647.36" outlineShape="595.73,655.36 599.56,646.56 601.00,647.04 602.17,647.13 603.07,646.81 603.69,646.10 603.23,648.15 599.40,656.96 599.32,657.15 598.34,656.59"/>
    </edge>
    <edge id=":331_c2" function="crossing" crossingEdges="387 -387">
        <lane id=":331_c2_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="613.82,660.89 604.23,660.46" outlineShape="613.73,662.89 604.14,662.46 603.94,661.32 603.27,660.17 602.11,659.00 601.18,658.32 614.12,658.90"/>
    </edge>
    <edge id=":331_w0" function="walkingarea">
        <lane id=":331_w0_0" index="0" allow="pedestrian" speed="2.78" length="12.84" width="4.00" shape="613.73,662.89 615.72,662.98 616.14,658.73 616.82,655.59 617.61,653.00 618.33,650.42 618.82,647.28 618.93,643.02 616.93,643.08 616.83,647.33 616.33,650.45 615.61,652.99 614.82,655.53 614.14,658.64"/>
    </edge>
    <edge id=":331_w1" function="walkingarea">
        <lane id=":331_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.36" width="4.00" shape="604.13,643.46 602.13,643.52 600.36,644.72 599.56,646.56 601.00,647.04 602.17,647.13 603.07,646.81 603.69,646.10 604.05,644.98"/>
    </edge>
    <edge id=":331_w2" function="walkingarea">
        <lane id=":331_w2_0" index="0" allow="pedestrian" speed="2.78" length="6.75" width="4.00" shape="595.73,655.36 594.94,657.20 602.14,662.37 604.14,662.46 603.94,661.32 603.27,660.17 602.11,659.00 600.47,657.80 598.34,656.59"/>
    </edge>
    <edge id=":339_0" function="internal">
        <lane id=":339_0_0" index="0" disallow="pedestrian" speed="8.89" length="13.25" shape="496.21,485.80 498.19,487.42 499.43,489.96 499.93,493.41 499.69,497.78"/>
    </edge>
    <edge id=":339_1" function="internal">
        <lane id=":339_1_0" index="0" disallow="pedestrian" speed="6.67" length="7.12" shape="496.52,497.38 496.51,495.50 495.99,493.90 494.94,492.58 493.38,491.55"/>
    </edge>
    <edge id=":339_c0" function="crossing" crossingEdges="-358 358">
        <lane id=":339_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="494.47,493.86 498.71,485.25" outlineShape="492.67,492.98 496.91,484.37 500.96,485.20 499.90,483.97 497.80,482.57 496.96,484.28 500.50,486.13 496.26,494.75 494.96,496.52 494.97,496.25 494.84,495.42 494.55,494.68 494.09,494.02 493.47,493.46"/>
    </edge>
    <edge id=":339_w0" function="walkingarea">
        <lane id=":339_w0_0" index="0" allow="pedestrian" speed="2.78" length="10.34" width="4.00" shape="501.28,497.98 503.27,498.23 503.54,494.40 503.34,491.07 502.67,488.21 501.52,485.85 499.90,483.97 497.80,482.57 496.91,484.37 498.63,485.53 499.95,487.13 500.87,489.18 501.40,491.67 501.54,494.60"/>
    </edge>
    <edge id=":339_w1" function="walkingarea">
        <lane id=":339_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.02" width="4.00" shape="492.67,492.98 491.79,494.78 492.95,496.93 494.93,497.18 494.97,496.25 494.84,495.42 494.55,494.68 494.09,494.02 493.47,493.46"/>
    </edge>
    <edge id=":343_0" function="internal">
        <lane id=":343_0_0" index="0" disallow="pedestrian" speed="13.89" length="25.64" shape="443.22,712.13 441.92,705.44 441.84,699.46 442.99,693.57 445.37,687.16"/>
    </edge>
    <edge id=":343_1" function="internal">
        <lane id=":343_1_0" index="0" disallow="pedestrian" speed="8.59" length="20.33" shape="443.22,712.13 442.41,706.00 443.69,701.70 447.06,699.24 452.50,698.60"/>
    </edge>
    <edge id=":343_2" function="internal">
        <lane id=":343_2_0" index="0" disallow="pedestrian" speed="6.41" length="6.37" shape="452.23,705.00 448.99,705.27 446.92,706.41 446.61,707.11"/>
    </edge>
    <edge id=":343_3" function="internal">
        <lane id=":343_3_0" index="0" disallow="pedestrian" speed="8.47" length="20.57" shape="452.36,701.80 447.00,700.67 444.04,697.85 443.50,693.35 445.37,687.16"/>
    </edge>
    <edge id=":343_6" function="internal">
        <lane id=":343_6_0" index="0" disallow="pedestrian" speed="6.41" length="4.35" shape="446.61,707.11 446.03,708.43 446.32,711.32"/>
    </edge>
    <edge id=":343_4" function="internal">
        <lane id=":343_4_0" index="0" disallow="pedestrian" speed="6.21" length="10.44" shape="448.30,688.45 447.49,691.37 447.94,693.51 449.65,694.85 452.64,695.41"/>
    </edge>
    <edge id=":343_5" function="internal">
        <lane id=":343_5_0" index="0" disallow="pedestrian" speed="13.89" length="23.57" shape="448.30,688.45 445.95,694.52 444.86,699.69 444.99,704.95 446.32,711.32"/>
    </edge>
    <edge id=":343_c0" function="crossing" crossingEdges="396 -396">
        <lane id=":343_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="447.36,708.98 441.17,710.61" outlineShape="447.96,710.89 441.67,712.54 438.92,709.13 439.74,713.05 441.67,712.54 440.66,708.67 446.85,707.05 449.12,707.05 448.34,707.56 447.81,708.41 447.65,709.53"/>
    </edge>
    <edge id=":343_c1" function="crossing" crossingEdges="438 -438">
        <lane id=":343_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="450.71,693.72 450.16,706.51" outlineShape="452.71,693.81 452.16,706.59 450.51,706.65 449.24,706.97 448.34,707.56 448.09,707.95 448.16,706.42 448.72,693.63 449.22,691.61 449.52,692.52 450.20,693.19 451.27,693.62"/>
    </edge>
    <edge id=":343_c2" function="crossing" crossingEdges="-344 344">
        <lane id=":343_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="443.11,688.35 448.97,690.92" outlineShape="443.91,686.52 449.77,689.09 449.30,690.47 449.22,691.61 449.52,692.52 450.20,693.19 448.17,692.75 442.30,690.19"/>
    </edge>
    <edge id=":343_w0" function="walkingarea">
        <lane id=":343_w0_0" index="0" allow="pedestrian" speed="2.78" length="17.11" width="4.00" shape="443.91,686.52 442.08,685.72 440.33,690.25 439.12,694.73 438.45,699.19 438.33,703.70 438.75,708.30 439.74,713.05 441.67,712.54 440.33,707.06 439.62,702.84 439.58,699.28 440.27,695.78 441.69,691.73"/>
    </edge>
    <edge id=":343_w1" function="walkingarea">
        <lane id=":343_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.67" width="4.00" shape="447.87,710.91 449.80,710.41 452.07,708.59 452.16,706.59 450.51,706.65 449.24,706.97 448.34,707.56 447.81,708.41 447.65,709.53"/>
    </edge>
    <edge id=":343_w2" function="walkingarea">
        <lane id=":343_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.36" width="4.00" shape="452.71,693.81 452.80,691.81 451.60,689.89 449.77,689.09 449.30,690.47 449.22,691.61 449.52,692.52 450.20,693.19 451.27,693.62"/>
    </edge>
    <edge id=":345_0" function="internal">
        <lane id=":345_0_0" index="0" disallow="pedestrian" speed="7.41" length="7.83" shape="245.87,712.85 244.16,713.38 242.72,714.44 241.55,716.02 240.66,718.13"/>
    </edge>
    <edge id=":345_1" function="internal">
        <lane id=":345_1_0" index="0" disallow="pedestrian" speed="10.63" length="14.89" shape="245.87,712.85 241.60,713.10 237.91,712.52 234.77,711.09 232.21,708.82"/>
    </edge>
    <edge id=":345_2" function="internal">
        <lane id=":345_2_0" index="0" disallow="pedestrian" speed="8.10" length="4.33" shape="237.09,704.68 238.43,705.79 240.18,706.47 240.88,706.55"/>
    </edge>
    <edge id=":345_3" function="internal">
        <lane id=":345_3_0" index="0" disallow="pedestrian" speed="10.53" length="14.54" shape="237.09,704.68 239.45,708.04 240.84,711.41 241.24,714.77 240.66,718.13"/>
        <lane id=":345_3_1" index="1" disallow="pedestrian" speed="9.34" length="11.30" shape="234.65,706.75 236.54,709.42 237.67,712.04 238.03,714.62 237.61,717.15"/>
    </edge>
    <edge id=":345_7" function="internal">
        <lane id=":345_7_0" index="0" disallow="pedestrian" speed="8.10" length="4.06" shape="240.88,706.55 242.34,706.71 244.92,706.52"/>
    </edge>
    <edge id=":345_5" function="internal">
        <lane id=":345_5_0" index="0" disallow="pedestrian" speed="7.96" length="8.06" shape="234.56,716.18 234.81,714.47 234.51,712.67 233.64,710.79 232.21,708.82"/>
    </edge>
    <edge id=":345_6" function="internal">
        <lane id=":345_6_0" index="0" disallow="pedestrian" speed="9.49" length="13.27" shape="234.56,716.18 235.85,713.85 238.09,711.99 241.27,710.60 245.40,709.68"/>
    </edge>
    <edge id=":345_c0" function="crossing" crossingEdges="-346 346">
        <lane id=":345_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="242.71,705.23 244.13,714.72" outlineShape="244.67,704.84 246.10,714.43 245.24,714.66 244.46,715.07 243.77,715.68 243.16,716.47 242.63,717.45 242.54,717.67 240.64,704.93 240.75,704.96 241.89,705.10 243.21,705.09"/>
    </edge>
    <edge id=":345_c1" function="crossing" crossingEdges="677 -677">
        <lane id=":345_c1_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="232.28,711.38 239.60,705.17" outlineShape="230.99,709.85 238.31,703.64 238.38,703.58 238.31,703.64 238.95,704.23 239.77,704.67 240.75,704.96 241.89,705.10 242.78,705.10 233.02,713.37 232.92,712.99 232.48,711.99 231.83,710.95"/>
    </edge>
    <edge id=":345_c2" function="crossing" crossingEdges="669 -669">
        <lane id=":345_c2_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="242.79,716.71 233.65,713.79" outlineShape="242.18,718.61 233.04,715.69 233.20,714.84 233.16,713.94 232.92,712.99 232.48,711.99 231.96,711.15 244.41,715.12 243.77,715.68 243.16,716.47 242.63,717.45"/>
    </edge>
    <edge id=":345_w0" function="walkingarea">
        <lane id=":345_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.26" width="4.00" shape="242.18,718.61 244.09,719.22 246.40,716.41 246.10,714.43 245.24,714.66 244.46,715.07 243.77,715.68 243.16,716.47 242.63,717.45"/>
    </edge>
    <edge id=":345_w1" function="walkingarea">
        <lane id=":345_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.75" width="4.00" shape="244.69,704.93 244.39,702.96 239.83,702.35 238.31,703.64 238.95,704.23 239.77,704.67 240.75,704.96 241.89,705.10 243.21,705.09"/>
    </edge>
    <edge id=":345_w2" function="walkingarea">
        <lane id=":345_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.54" width="4.00" shape="230.99,709.85 229.46,711.15 231.13,715.08 233.04,715.69 233.20,714.84 233.16,713.94 232.92,712.99 232.48,711.99 231.83,710.95"/>
    </edge>
    <edge id=":349_0" function="internal">
        <lane id=":349_0_0" index="0" disallow="pedestrian" speed="8.52" length="14.86" shape="459.14,768.85 461.56,772.05 462.49,775.34 461.93,778.71 459.89,782.16"/>
        <lane id=":349_0_1" index="1" disallow="pedestrian" speed="7.13" length="10.11" shape="456.88,771.11 458.52,773.29 459.16,775.52 458.78,777.82 457.39,780.16"/>
    </edge>
    <edge id=":349_2" function="internal">
        <lane id=":349_2_0" index="0" disallow="pedestrian" speed="5.38" length="5.35" shape="454.89,778.17 455.62,776.92 455.82,775.71 455.49,774.53 454.62,773.37"/>
    </edge>
    <edge id=":349_c0" function="crossing" crossingEdges="-350 350">
        <lane id=":349_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="454.90,775.92 461.68,769.13" outlineShape="453.49,774.51 460.27,767.71 464.22,769.42 464.10,769.19 461.68,766.30 460.34,767.64 463.10,770.54 456.32,777.33 453.64,777.17 453.94,776.71 454.12,776.25 454.16,775.80 454.07,775.36 453.84,774.93"/>
    </edge>
    <edge id=":349_w0" function="walkingarea">
        <lane id=":349_w0_0" index="0" allow="pedestrian" speed="2.78" length="11.23" width="4.00" shape="461.14,783.16 462.70,784.41 464.78,781.26 465.96,778.17 466.24,775.12 465.62,772.13 464.10,769.19 461.68,766.30 460.27,767.71 462.33,770.18 463.63,772.69 464.16,775.24 463.92,777.84 462.91,780.48"/>
    </edge>
    <edge id=":349_w1" function="walkingarea">
        <lane id=":349_w1_0" index="0" allow="pedestrian" speed="2.78" length="1.90" width="4.00" shape="453.49,774.51 452.07,775.92 453.64,777.17 453.94,776.71 454.12,776.25 454.16,775.80 454.07,775.36 453.84,774.93"/>
    </edge>
    <edge id=":371_0" function="internal">
        <lane id=":371_0_0" index="0" disallow="pedestrian" speed="13.89" length="13.06" shape="491.64,403.24 488.08,404.12 485.63,404.84 483.41,406.01 480.55,408.23"/>
        <lane id=":371_0_1" index="1" disallow="pedestrian" speed="13.89" length="13.06" shape="490.82,400.14 486.85,401.14 484.13,401.97 481.67,403.30 478.48,405.78"/>
    </edge>
    <edge id=":371_2" function="internal">
        <lane id=":371_2_0" index="0" disallow="pedestrian" speed="8.92" length="5.34" shape="490.82,400.14 486.31,400.90 485.55,400.83"/>
    </edge>
    <edge id=":371_7" function="internal">
        <lane id=":371_7_0" index="0" disallow="pedestrian" speed="8.92" length="9.39" shape="485.55,400.83 482.62,400.56 479.75,399.13 477.71,396.60"/>
    </edge>
    <edge id=":371_3" function="internal">
        <lane id=":371_3_0" index="0" disallow="pedestrian" speed="6.79" length="3.59" shape="483.35,393.59 484.68,395.52 485.66,396.29"/>
    </edge>
    <edge id=":371_4" function="internal">
        <lane id=":371_4_0" index="0" disallow="pedestrian" speed="8.01" length="7.77" shape="480.53,395.10 481.63,398.08 481.66,400.85 480.97,402.54"/>
    </edge>
    <edge id=":371_8" function="internal">
        <lane id=":371_8_0" index="0" disallow="pedestrian" speed="6.79" length="4.58" shape="485.66,396.29 486.23,396.74 488.01,397.25 490.00,397.05"/>
    </edge>
    <edge id=":371_9" function="internal">
        <lane id=":371_9_0" index="0" disallow="pedestrian" speed="8.01" length="4.14" shape="480.97,402.54 480.61,403.42 478.48,405.78"/>
    </edge>
    <edge id=":371_5" function="internal">
        <lane id=":371_5_0" index="0" disallow="pedestrian" speed="6.48" length="3.03" shape="476.41,403.34 477.76,401.85 478.15,400.90"/>
    </edge>
    <edge id=":371_6" function="internal">
        <lane id=":371_6_0" index="0" disallow="pedestrian" speed="13.89" length="15.20" shape="476.41,403.34 479.93,400.59 482.64,399.10 485.63,398.16 490.00,397.05"/>
    </edge>
    <edge id=":371_10" function="internal">
        <lane id=":371_10_0" index="0" disallow="pedestrian" speed="6.48" length="4.48" shape="478.15,400.90 478.42,400.23 478.40,398.48 477.71,396.60"/>
    </edge>
    <edge id=":371_c0" function="crossing" crossingEdges="1294 -1294">
        <lane id=":371_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="487.66,396.02 490.12,405.29" outlineShape="489.59,395.50 492.05,404.78 489.66,405.38 488.17,405.74 485.72,396.53 485.68,394.18 486.12,394.67 486.89,395.23 487.73,395.56 488.63,395.65"/>
    </edge>
    <edge id=":371_c1" function="crossing" crossingEdges="-652 652">
        <lane id=":371_c1_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="477.24,399.12 485.70,394.60" outlineShape="476.29,397.36 484.76,392.84 485.41,393.87 486.12,394.67 486.89,395.23 487.73,395.56 488.09,395.59 486.65,396.37 478.18,400.89 476.04,401.46 476.54,400.69 476.80,399.92 476.84,399.11 476.68,398.25"/>
    </edge>
    <edge id=":371_c2" function="crossing" crossingEdges="-372 372">
        <lane id=":371_c2_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="483.11,408.16 476.91,400.83" outlineShape="481.58,409.45 475.38,402.12 475.32,402.04 476.07,401.43 476.54,400.69 476.80,399.92 476.84,399.11 476.68,398.25 478.44,399.53 484.64,406.86 484.80,407.06 483.49,407.92"/>
    </edge>
    <edge id=":371_w0" function="walkingarea">
        <lane id=":371_w0_0" index="0" allow="pedestrian" speed="2.78" length="6.98" width="4.00" shape="481.58,409.45 482.87,410.97 492.56,406.71 492.05,404.78 489.66,405.38 487.85,405.82 486.38,406.28 485.01,406.92 483.49,407.92"/>
    </edge>
    <edge id=":371_w1" function="walkingarea">
        <lane id=":371_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.16" width="4.00" shape="489.59,395.50 489.08,393.57 486.53,391.90 484.76,392.84 485.41,393.87 486.12,394.67 486.89,395.23 487.73,395.56 488.63,395.65"/>
    </edge>
    <edge id=":371_w2" function="walkingarea">
        <lane id=":371_w2_0" index="0" allow="pedestrian" speed="2.78" length="2.75" width="4.00" shape="476.29,397.36 474.53,398.30 474.09,400.59 475.38,402.12 476.07,401.43 476.54,400.69 476.80,399.92 476.84,399.11 476.68,398.25"/>
    </edge>
    <edge id=":374_0" function="internal">
        <lane id=":374_0_0" index="0" disallow="pedestrian" speed="11.61" length="9.14" shape="145.67,409.06 146.59,411.34 146.25,413.14 145.40,415.06 144.81,417.74"/>
    </edge>
    <edge id=":374_1" function="internal">
        <lane id=":374_1_0" index="0" disallow="pedestrian" speed="8.94" length="5.29" shape="141.61,417.53 141.68,415.97 141.56,414.89 141.14,413.88 140.32,412.56"/>
    </edge>
    <edge id=":374_c0" function="crossing" crossingEdges="-375 375">
        <lane id=":374_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="140.07,415.11 148.10,409.86" outlineShape="138.98,413.44 147.01,408.18 149.98,411.02 150.02,410.73 149.72,409.10 148.68,407.09 147.01,408.18 149.20,411.53 141.17,416.78 139.53,417.39 140.02,417.42 140.07,416.53 140.06,415.86 139.97,415.30 139.78,414.78 139.45,414.19"/>
    </edge>
    <edge id=":374_w0" function="walkingarea">
        <lane id=":374_w0_0" index="0" allow="pedestrian" speed="2.78" length="6.88" width="4.00" shape="146.40,417.85 148.40,417.99 148.76,415.61 149.30,413.76 149.80,412.21 150.02,410.73 149.72,409.10 148.68,407.09 147.01,408.18 147.91,409.97 148.10,411.42 147.82,412.72 147.30,414.10 146.75,415.74"/>
    </edge>
    <edge id=":374_w1" function="walkingarea">
        <lane id=":374_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.73" width="4.00" shape="138.98,413.44 137.30,414.53 138.02,417.28 140.02,417.42 140.07,416.53 140.06,415.86 139.97,415.30 139.78,414.78 139.45,414.19"/>
    </edge>
    <edge id=":378_0" function="internal">
        <lane id=":378_0_0" index="0" disallow="pedestrian" speed="7.20" length="8.72" shape="12.27,254.48 10.76,252.74 9.98,250.84 9.93,248.79 10.60,246.59"/>
    </edge>
    <edge id=":378_1" function="internal">
        <lane id=":378_1_0" index="0" disallow="pedestrian" speed="5.44" length="4.61" shape="13.52,247.91 13.16,249.08 13.19,250.17 13.60,251.17 14.40,252.09"/>
    </edge>
    <edge id=":378_c0" function="crossing" crossingEdges="-379 379">
        <lane id=":378_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="13.97,249.57 9.71,254.35" outlineShape="15.53,250.82 11.21,255.68 7.33,254.02 8.22,255.42 9.88,257.17 11.21,255.68 8.22,253.02 12.47,248.24 14.97,248.58 14.82,249.01 14.75,249.43 14.79,249.83 14.92,250.20 15.14,250.56"/>
    </edge>
    <edge id=":378_w0" function="walkingarea">
        <lane id=":378_w0_0" index="0" allow="pedestrian" speed="2.78" length="7.45" width="4.00" shape="9.15,245.92 7.33,245.10 6.51,247.37 6.20,249.54 6.38,251.60 7.05,253.57 8.22,255.42 9.88,257.17 11.21,255.68 9.86,254.26 8.92,252.77 8.38,251.18 8.23,249.51 8.49,247.76"/>
    </edge>
    <edge id=":378_w1" function="walkingarea">
        <lane id=":378_w1_0" index="0" allow="pedestrian" speed="2.78" length="1.81" width="4.00" shape="15.46,250.90 16.79,249.40 14.97,248.58 14.82,249.01 14.75,249.43 14.79,249.83 14.92,250.20 15.14,250.56"/>
    </edge>
    <edge id=":380_w0" function="walkingarea">
        <lane id=":380_w0_0" index="0" allow="pedestrian" speed="2.78" length="11.60" width="2.00" shape="22.80,364.35 21.17,363.19 32.24,371.09 30.61,369.93"/>
    </edge>
    <edge id=":386_0" function="internal">
        <lane id=":386_0_0" index="0" disallow="pedestrian" speed="13.89" length="11.46" shape="606.68,783.53 606.49,786.91 606.17,789.22 605.48,791.45 604.22,794.60"/>
        <lane id=":386_0_1" index="1" disallow="pedestrian" speed="13.89" length="11.46" shape="606.68,783.53 606.03,786.70 604.68,788.61 602.98,790.43 601.26,793.37"/>
    </edge>
    <edge id=":386_2" function="internal">
        <lane id=":386_2_0" index="0" disallow="pedestrian" speed="13.89" length="9.82" shape="598.31,792.14 599.32,789.62 599.88,787.82 600.14,785.96 600.29,783.24"/>
        <lane id=":386_2_1" index="1" disallow="pedestrian" speed="13.89" length="9.82" shape="598.31,792.14 599.91,789.51 601.54,787.91 602.85,786.23 603.49,783.38"/>
    </edge>
    <edge id=":386_c0" function="crossing" crossingEdges="-387 387">
        <lane id=":386_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="598.60,785.16 608.19,785.60" outlineShape="598.69,783.16 608.28,783.60 608.15,786.14 608.03,787.59 598.35,787.15 598.49,786.36 598.60,785.00"/>
    </edge>
    <edge id=":386_w0" function="walkingarea">
        <lane id=":386_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.20" width="4.00" shape="605.70,795.21 607.54,795.97 608.56,793.48 609.26,791.60 609.71,790.01 609.98,788.38 610.14,786.38 610.28,783.69 608.28,783.60 608.15,786.14 608.00,788.03 607.74,789.57 607.32,791.08 606.66,792.85"/>
    </edge>
    <edge id=":386_w1" function="walkingarea">
        <lane id=":386_w1_0" index="0" allow="pedestrian" speed="2.78" length="5.68" width="4.00" shape="598.69,783.16 596.69,783.07 594.98,790.77 596.83,791.53 597.52,789.83 598.00,788.55 598.30,787.47 598.49,786.36 598.60,785.00"/>
    </edge>
    <edge id=":388_w0" function="walkingarea">
        <lane id=":388_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.80" width="2.00" shape="614.93,576.05 616.93,575.99 600.13,576.49 602.13,576.43"/>
    </edge>
    <edge id=":395_w0" function="walkingarea">
        <lane id=":395_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.40" width="2.00" shape="472.78,831.02 470.85,831.53 480.91,828.89 478.98,829.40"/>
    </edge>
    <edge id=":4_0" function="internal">
        <lane id=":4_0_0" index="0" disallow="pedestrian" speed="13.89" length="12.03" shape="246.53,371.12 244.79,373.95 243.87,376.05 243.41,378.31 243.07,381.62"/>
        <lane id=":4_0_1" index="1" disallow="pedestrian" speed="13.89" length="12.03" shape="243.85,369.38 241.87,372.59 240.80,374.98 240.27,377.56 239.88,381.32"/>
    </edge>
    <edge id=":4_2" function="internal">
        <lane id=":4_2_0" index="0" disallow="pedestrian" speed="8.13" length="3.56" shape="243.85,369.38 241.47,372.04"/>
    </edge>
    <edge id=":4_7" function="internal">
        <lane id=":4_7_0" index="0" disallow="pedestrian" speed="8.13" length="10.19" shape="241.47,372.04 238.68,373.35 235.46,373.30 231.83,371.91"/>
    </edge>
    <edge id=":4_3" function="internal">
        <lane id=":4_3_0" index="0" disallow="pedestrian" speed="6.66" length="4.43" shape="233.34,369.09 235.74,370.03 237.59,370.09"/>
    </edge>
    <edge id=":4_4" function="internal">
        <lane id=":4_4_0" index="0" disallow="pedestrian" speed="9.68" length="10.73" shape="233.34,369.09 236.50,371.33 238.64,374.12 239.72,377.29"/>
    </edge>
    <edge id=":4_8" function="internal">
        <lane id=":4_8_0" index="0" disallow="pedestrian" speed="6.66" length="4.47" shape="237.59,370.09 237.85,370.10 239.65,369.30 241.16,367.64"/>
    </edge>
    <edge id=":4_9" function="internal">
        <lane id=":4_9_0" index="0" disallow="pedestrian" speed="9.68" length="4.04" shape="239.72,377.29 239.77,377.45 239.88,381.32"/>
    </edge>
    <edge id=":4_5" function="internal">
        <lane id=":4_5_0" index="0" disallow="pedestrian" speed="6.94" length="2.87" shape="233.51,380.71 233.46,378.82 233.15,377.90"/>
    </edge>
    <edge id=":4_6" function="internal">
        <lane id=":4_6_0" index="0" disallow="pedestrian" speed="13.89" length="14.35" shape="236.70,381.02 237.14,376.80 237.74,373.91 238.94,371.24 241.16,367.64"/>
    </edge>
    <edge id=":4_10" function="internal">
        <lane id=":4_10_0" index="0" disallow="pedestrian" speed="6.94" length="4.37" shape="233.15,377.90 232.91,377.19 231.86,375.82 230.31,374.73"/>
    </edge>
    <edge id=":4_c0" function="crossing" crossingEdges="-5 5">
        <lane id=":4_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="238.73,368.44 246.78,373.67" outlineShape="239.82,366.77 247.87,371.99 246.70,373.86 245.90,375.31 245.85,375.45 245.70,375.35 237.64,370.12 236.11,368.41 236.43,368.49 237.43,368.47 238.33,368.18 239.13,367.61"/>
    </edge>
    <edge id=":4_c1" function="crossing" crossingEdges="275 -275">
        <lane id=":4_c1_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="231.31,377.08 235.86,368.63" outlineShape="229.55,376.13 234.10,367.68 234.15,367.59 235.32,368.22 236.43,368.49 237.43,368.47 238.33,368.18 231.93,380.17 231.93,379.60 231.78,378.74 231.47,377.96 230.99,377.26 230.36,376.65"/>
    </edge>
    <edge id=":4_c2" function="crossing" crossingEdges="46 -46">
        <lane id=":4_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="244.85,379.79 232.11,378.57" outlineShape="244.66,381.78 231.92,380.56 231.93,379.60 231.78,378.74 231.47,377.96 230.99,377.26 230.36,376.65 229.88,376.35 245.12,377.80 245.09,377.92 244.87,379.57"/>
    </edge>
    <edge id=":4_w0" function="walkingarea">
        <lane id=":4_w0_0" index="0" allow="pedestrian" speed="2.78" length="6.20" width="4.00" shape="244.66,381.78 246.65,381.97 249.55,373.08 247.87,371.99 246.70,373.86 245.90,375.31 245.40,376.58 245.09,377.92 244.87,379.57"/>
    </edge>
    <edge id=":4_w1" function="walkingarea">
        <lane id=":4_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.37" width="4.00" shape="239.82,366.77 238.14,365.68 235.05,365.92 234.10,367.68 235.32,368.22 236.43,368.49 237.43,368.47 238.33,368.18 239.13,367.61"/>
    </edge>
    <edge id=":4_w2" function="walkingarea">
        <lane id=":4_w2_0" index="0" allow="pedestrian" speed="2.78" length="2.81" width="4.00" shape="229.55,376.13 228.61,377.90 229.93,380.37 231.92,380.56 231.93,379.60 231.78,378.74 231.47,377.96 230.99,377.26 230.36,376.65"/>
    </edge>
    <edge id=":437_w0" function="walkingarea">
        <lane id=":437_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.80" width="2.00" shape="535.33,710.21 535.24,712.21 535.98,695.43 535.89,697.43"/>
    </edge>
    <edge id=":45_0" function="internal">
        <lane id=":45_0_0" index="0" disallow="pedestrian" speed="6.20" length="6.41" shape="233.54,494.83 231.40,492.55 229.32,491.85 228.32,492.27"/>
    </edge>
    <edge id=":45_1" function="internal">
        <lane id=":45_1_0" index="0" disallow="pedestrian" speed="13.89" length="17.97" shape="233.54,494.83 229.73,490.54 226.53,487.66 224.48,484.47 224.11,479.26"/>
        <lane id=":45_1_1" index="1" disallow="pedestrian" speed="13.89" length="17.97" shape="236.16,492.98 232.70,489.24 229.70,486.81 227.71,484.11 227.30,479.56"/>
    </edge>
    <edge id=":45_9" function="internal">
        <lane id=":45_9_0" index="0" disallow="pedestrian" speed="6.20" length="4.24" shape="228.32,492.27 227.30,492.71 225.33,495.14"/>
    </edge>
    <edge id=":45_3" function="internal">
        <lane id=":45_3_0" index="0" disallow="pedestrian" speed="12.59" length="8.58" shape="233.67,480.17 233.73,483.73 234.69,486.06 236.27,488.00"/>
    </edge>
    <edge id=":45_4" function="internal">
        <lane id=":45_4_0" index="0" disallow="pedestrian" speed="13.89" length="16.79" shape="233.67,480.17 232.64,485.07 230.85,488.10 228.38,490.90 225.33,495.14"/>
        <lane id=":45_4_1" index="1" disallow="pedestrian" speed="13.89" length="16.79" shape="230.48,479.86 229.50,484.35 227.78,487.09 225.43,489.62 222.59,493.50"/>
    </edge>
    <edge id=":45_10" function="internal">
        <lane id=":45_10_0" index="0" disallow="pedestrian" speed="12.59" length="4.01" shape="236.27,488.00 236.42,488.19 238.77,491.14"/>
    </edge>
    <edge id=":45_6" function="internal">
        <lane id=":45_6_0" index="0" disallow="pedestrian" speed="13.89" length="14.00" shape="217.10,490.20 219.52,487.05 221.63,485.07 223.23,482.91 224.11,479.26"/>
        <lane id=":45_6_1" index="1" disallow="pedestrian" speed="13.89" length="14.00" shape="219.85,491.85 222.48,488.34 224.70,486.08 226.37,483.63 227.30,479.56"/>
    </edge>
    <edge id=":45_8" function="internal">
        <lane id=":45_8_0" index="0" disallow="pedestrian" speed="9.10" length="8.36" shape="219.85,491.85 224.37,486.24 225.43,485.79"/>
    </edge>
    <edge id=":45_11" function="internal">
        <lane id=":45_11_0" index="0" disallow="pedestrian" speed="9.10" length="16.19" shape="225.43,485.79 229.03,484.25 233.83,485.88 238.77,491.14"/>
    </edge>
    <edge id=":45_c0" function="crossing" crossingEdges="62 -62">
        <lane id=":45_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="238.92,488.58 231.08,494.13" outlineShape="240.07,490.21 232.16,495.82 232.24,495.76 231.27,494.62 230.32,493.95 229.39,493.75 228.48,494.02 229.93,492.49 237.76,486.95 237.52,487.12 238.58,488.30"/>
    </edge>
    <edge id=":45_c1" function="crossing" crossingEdges="-46 46">
        <lane id=":45_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="222.33,481.10 235.07,482.31" outlineShape="222.52,479.10 235.26,480.32 235.22,482.64 235.57,484.32 221.36,483.01 222.03,481.63"/>
    </edge>
    <edge id=":45_c2" function="crossing" crossingEdges="52 -52">
        <lane id=":45_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="227.74,494.25 216.76,487.67" outlineShape="226.71,495.97 215.73,489.38 216.29,485.05 214.02,488.35 215.65,489.33 217.79,485.95 228.77,492.54 230.32,493.95 229.39,493.75 228.48,494.02 227.58,494.76"/>
    </edge>
    <edge id=":45_w0" function="walkingarea">
        <lane id=":45_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.36" width="4.00" shape="226.71,495.97 228.42,497.00 230.61,496.92 232.24,495.76 231.27,494.62 230.32,493.95 229.39,493.75 228.48,494.02 227.58,494.76"/>
    </edge>
    <edge id=":45_w1" function="walkingarea">
        <lane id=":45_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.68" width="4.00" shape="240.07,490.21 241.70,489.05 237.25,480.51 235.26,480.32 235.22,482.64 235.57,484.32 236.28,485.64 237.30,486.87 238.58,488.30"/>
    </edge>
    <edge id=":45_w2" function="walkingarea">
        <lane id=":45_w2_0" index="0" allow="pedestrian" speed="2.78" length="7.60" width="4.00" shape="222.52,479.10 220.53,478.91 214.02,488.35 215.73,489.38 217.29,487.21 218.77,485.73 220.10,484.56 221.20,483.32 222.03,481.63"/>
    </edge>
    <edge id=":51_w0" function="walkingarea">
        <lane id=":51_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.80" width="2.00" shape="175.66,556.13 173.95,555.10 188.35,563.74 186.64,562.71"/>
    </edge>
    <edge id=":543_0" function="internal">
        <lane id=":543_0_0" index="0" disallow="pedestrian" speed="10.19" length="11.87" shape="401.11,861.23 399.18,859.91 395.98,859.38 391.51,859.62 389.73,859.95"/>
    </edge>
    <edge id=":543_1" function="internal">
        <lane id=":543_1_0" index="0" disallow="pedestrian" speed="13.89" length="19.92" shape="401.11,861.23 397.14,856.80 393.93,854.14 390.88,851.37 387.41,846.57"/>
        <lane id=":543_1_1" index="1" disallow="pedestrian" speed="13.89" length="19.92" shape="401.11,861.23 397.60,856.57 395.30,853.30 393.16,849.92 390.15,844.92"/>
    </edge>
    <edge id=":543_3" function="internal">
        <lane id=":543_3_0" index="0" disallow="pedestrian" speed="10.60" length="4.05" shape="401.11,861.23 399.29,857.62"/>
    </edge>
    <edge id=":543_15" function="internal">
        <lane id=":543_15_0" index="0" disallow="pedestrian" speed="10.19" length="4.00" shape="389.73,859.95 385.79,860.66"/>
    </edge>
    <edge id=":543_16" function="internal">
        <lane id=":543_16_0" index="0" disallow="pedestrian" speed="10.60" length="16.83" shape="399.29,857.62 398.99,857.03 398.73,852.44 400.33,847.49 403.81,842.15"/>
    </edge>
    <edge id=":543_4" function="internal">
        <lane id=":543_4_0" index="0" disallow="pedestrian" speed="8.27" length="7.82" shape="408.81,846.14 406.51,849.52 405.31,852.52 405.29,853.02"/>
    </edge>
    <edge id=":543_5" function="internal">
        <lane id=":543_5_0" index="0" disallow="pedestrian" speed="13.89" length="27.04" shape="408.81,846.14 403.50,852.48 399.09,856.27 393.79,858.63 385.79,860.66"/>
        <lane id=":543_5_1" index="1" disallow="pedestrian" speed="13.89" length="27.04" shape="406.31,844.15 401.41,849.99 397.35,853.49 392.47,855.66 385.09,857.53"/>
    </edge>
    <edge id=":543_7" function="internal">
        <lane id=":543_7_0" index="0" disallow="pedestrian" speed="8.48" length="6.74" shape="406.31,844.15 401.75,848.65 401.43,848.77"/>
    </edge>
    <edge id=":543_17" function="internal">
        <lane id=":543_17_0" index="0" disallow="pedestrian" speed="8.27" length="4.55" shape="405.29,853.02 405.21,855.13 406.20,857.35"/>
    </edge>
    <edge id=":543_18" function="internal">
        <lane id=":543_18_0" index="0" disallow="pedestrian" speed="8.48" length="13.66" shape="401.43,848.77 397.53,850.27 393.67,849.03 390.15,844.92"/>
    </edge>
    <edge id=":543_8" function="internal">
        <lane id=":543_8_0" index="0" disallow="pedestrian" speed="6.22" length="6.12" shape="395.63,841.61 397.53,843.95 399.53,844.82 400.42,844.56"/>
    </edge>
    <edge id=":543_9" function="internal">
        <lane id=":543_9_0" index="0" disallow="pedestrian" speed="13.89" length="19.15" shape="395.63,841.61 398.54,846.44 400.60,849.70 402.82,852.86 406.20,857.35"/>
        <lane id=":543_9_1" index="1" disallow="pedestrian" speed="13.89" length="19.15" shape="392.89,843.26 395.85,848.18 397.95,851.50 400.21,854.71 403.66,859.29"/>
    </edge>
    <edge id=":543_11" function="internal">
        <lane id=":543_11_0" index="0" disallow="pedestrian" speed="8.53" length="4.38" shape="392.89,843.26 394.51,847.34"/>
    </edge>
    <edge id=":543_19" function="internal">
        <lane id=":543_19_0" index="0" disallow="pedestrian" speed="6.22" length="4.26" shape="400.42,844.56 401.62,844.22 403.81,842.15"/>
    </edge>
    <edge id=":543_20" function="internal">
        <lane id=":543_20_0" index="0" disallow="pedestrian" speed="8.53" length="15.90" shape="394.51,847.34 394.89,848.29 394.26,852.35 390.99,855.43 385.09,857.53"/>
    </edge>
    <edge id=":543_12" function="internal">
        <lane id=":543_12_0" index="0" disallow="pedestrian" speed="6.31" length="6.30" shape="384.39,854.41 387.14,853.35 388.56,851.69 388.60,850.52"/>
    </edge>
    <edge id=":543_13" function="internal">
        <lane id=":543_13_0" index="0" disallow="pedestrian" speed="13.89" length="23.59" shape="384.39,854.41 390.66,852.67 395.42,850.39 399.51,847.06 403.81,842.15"/>
    </edge>
    <edge id=":543_14" function="internal">
        <lane id=":543_14_0" index="0" disallow="pedestrian" speed="11.67" length="6.00" shape="384.39,854.41 390.34,853.63"/>
    </edge>
    <edge id=":543_21" function="internal">
        <lane id=":543_21_0" index="0" disallow="pedestrian" speed="6.31" length="4.21" shape="388.60,850.52 388.65,849.43 387.41,846.57"/>
    </edge>
    <edge id=":543_22" function="internal">
        <lane id=":543_22_0" index="0" disallow="pedestrian" speed="11.67" length="15.04" shape="390.34,853.63 390.57,853.60 395.85,854.14 400.21,856.04 403.66,859.29"/>
    </edge>
    <edge id=":543_c0" function="crossing" crossingEdges="959 -959">
        <lane id=":543_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="406.27,854.79 398.63,860.61" outlineShape="407.48,856.38 399.84,862.20 398.91,861.48 397.43,861.04 395.42,860.90 394.91,860.93 407.38,851.43 406.95,852.54 406.72,853.99 406.90,855.27"/>
    </edge>
    <edge id=":543_c1" function="crossing" crossingEdges="-544 544">
        <lane id=":543_c1_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="401.31,842.72 408.81,848.71" outlineShape="402.56,841.15 410.06,847.14 410.14,847.21 408.62,849.11 407.83,850.48 407.56,850.27 400.06,844.28 398.74,842.68 399.65,842.97 400.59,842.81 401.56,842.20"/>
    </edge>
    <edge id=":543_c2" function="crossing" crossingEdges="989 -989">
        <lane id=":543_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="387.07,849.11 398.03,842.50" outlineShape="386.04,847.39 397.00,840.79 397.85,841.96 398.74,842.68 399.65,842.97 400.59,842.81 399.07,844.21 388.10,850.82 386.33,851.78 386.87,850.96 387.00,849.96 386.72,848.77"/>
    </edge>
    <edge id=":543_c3" function="crossing" crossingEdges="953 -953">
        <lane id=":543_c3_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="388.09,861.78 385.99,852.41" outlineShape="386.14,862.22 384.04,852.85 385.39,852.41 386.33,851.78 386.87,850.96 387.00,849.96 387.94,851.98 390.04,861.34 390.06,861.45 389.77,861.49"/>
    </edge>
    <edge id=":543_w0" function="walkingarea">
        <lane id=":543_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.55" width="4.00" shape="386.14,862.22 386.58,864.17 398.25,863.42 399.84,862.20 398.91,861.48 397.43,861.04 395.42,860.90 392.87,861.05 389.77,861.49"/>
    </edge>
    <edge id=":543_w1" function="walkingarea">
        <lane id=":543_w1_0" index="0" allow="pedestrian" speed="2.78" length="5.83" width="4.00" shape="407.48,856.38 409.07,855.17 411.62,848.39 410.06,847.14 408.62,849.11 407.58,850.91 406.95,852.54 406.72,853.99 406.90,855.27"/>
    </edge>
    <edge id=":543_w2" function="walkingarea">
        <lane id=":543_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.36" width="4.00" shape="402.56,841.15 400.99,839.91 398.72,839.76 397.00,840.79 397.85,841.96 398.74,842.68 399.65,842.97 400.59,842.81 401.56,842.20"/>
    </edge>
    <edge id=":543_w3" function="walkingarea">
        <lane id=":543_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.50" width="4.00" shape="386.04,847.39 384.32,848.43 383.60,850.90 384.04,852.85 385.39,852.41 386.33,851.78 386.87,850.96 387.00,849.96 386.72,848.77"/>
    </edge>
    <edge id=":61_0" function="internal">
        <lane id=":61_0_0" index="0" disallow="pedestrian" speed="9.69" length="14.39" shape="299.94,573.60 296.39,572.93 293.04,573.33 289.88,574.82 286.91,577.38"/>
    </edge>
    <edge id=":61_1" function="internal">
        <lane id=":61_1_0" index="0" disallow="pedestrian" speed="13.89" length="20.35" shape="299.94,573.60 294.00,571.87 289.74,570.52 286.16,568.22 282.25,563.60"/>
        <lane id=":61_1_1" index="1" disallow="pedestrian" speed="13.89" length="20.35" shape="299.94,573.60 294.52,571.57 291.07,569.47 288.28,566.48 284.86,561.75"/>
    </edge>
    <edge id=":61_3" function="internal">
        <lane id=":61_3_0" index="0" disallow="pedestrian" speed="8.54" length="18.41" shape="299.94,573.60 295.93,571.40 293.96,568.15 294.04,563.86 296.15,558.52"/>
    </edge>
    <edge id=":61_4" function="internal">
        <lane id=":61_4_0" index="0" disallow="pedestrian" speed="6.34" length="5.33" shape="298.97,560.02 298.05,562.57 298.24,564.66 298.57,565.07"/>
    </edge>
    <edge id=":61_5" function="internal">
        <lane id=":61_5_0" index="0" disallow="pedestrian" speed="13.89" length="21.23" shape="298.97,560.02 296.06,565.43 293.73,569.26 291.00,572.81 286.91,577.38"/>
    </edge>
    <edge id=":61_6" function="internal">
        <lane id=":61_6_0" index="0" disallow="pedestrian" speed="7.92" length="5.62" shape="298.97,560.02 295.72,564.61"/>
    </edge>
    <edge id=":61_14" function="internal">
        <lane id=":61_14_0" index="0" disallow="pedestrian" speed="6.34" length="4.29" shape="298.57,565.07 299.55,566.32 301.96,567.53"/>
    </edge>
    <edge id=":61_15" function="internal">
        <lane id=":61_15_0" index="0" disallow="pedestrian" speed="7.92" length="13.20" shape="295.72,564.61 295.62,564.76 292.15,566.63 288.56,565.63 284.86,561.75"/>
    </edge>
    <edge id=":61_7" function="internal">
        <lane id=":61_7_0" index="0" disallow="pedestrian" speed="6.36" length="11.61" shape="287.47,559.90 289.71,562.21 291.91,562.75 294.05,561.52 296.15,558.52"/>
    </edge>
    <edge id=":61_8" function="internal">
        <lane id=":61_8_0" index="0" disallow="pedestrian" speed="13.89" length="17.31" shape="287.47,559.90 290.64,563.55 293.58,565.25 297.09,566.19 301.96,567.53"/>
        <lane id=":61_8_1" index="1" disallow="pedestrian" speed="13.89" length="17.31" shape="287.47,559.90 290.53,564.15 293.02,566.84 296.10,568.74 300.95,570.57"/>
    </edge>
    <edge id=":61_10" function="internal">
        <lane id=":61_10_0" index="0" disallow="pedestrian" speed="10.00" length="19.15" shape="287.47,559.90 289.98,564.58 290.72,569.05 289.70,573.32 286.91,577.38"/>
    </edge>
    <edge id=":61_11" function="internal">
        <lane id=":61_11_0" index="0" disallow="pedestrian" speed="8.24" length="8.70" shape="284.57,575.20 285.68,573.13 285.66,570.50 284.52,567.32 284.34,567.03"/>
    </edge>
    <edge id=":61_12" function="internal">
        <lane id=":61_12_0" index="0" disallow="pedestrian" speed="13.89" length="20.41" shape="284.57,575.20 288.58,570.74 291.14,567.42 293.31,563.81 296.15,558.52"/>
    </edge>
    <edge id=":61_13" function="internal">
        <lane id=":61_13_0" index="0" disallow="pedestrian" speed="10.81" length="4.89" shape="284.57,575.20 288.27,572.02"/>
    </edge>
    <edge id=":61_16" function="internal">
        <lane id=":61_16_0" index="0" disallow="pedestrian" speed="8.24" length="4.01" shape="284.34,567.03 282.25,563.60"/>
    </edge>
    <edge id=":61_17" function="internal">
        <lane id=":61_17_0" index="0" disallow="pedestrian" speed="10.81" length="13.19" shape="288.27,572.02 292.24,570.19 296.46,569.70 300.95,570.57"/>
    </edge>
    <edge id=":61_c0" function="crossing" crossingEdges="230 -230">
        <lane id=":61_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="300.57,565.38 297.53,574.49" outlineShape="302.47,566.02 299.43,575.12 299.40,575.22 297.37,574.63 295.40,574.56 295.63,573.85 298.68,564.75 299.73,562.92 299.70,563.07 299.88,564.01 300.40,564.82 301.26,565.49"/>
    </edge>
    <edge id=":61_c1" function="crossing" crossingEdges="1851 -1851">
        <lane id=":61_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="293.80,559.53 299.44,562.54" outlineShape="294.74,557.76 300.38,560.78 299.87,561.99 299.70,563.07 299.88,564.01 300.40,564.82 300.52,564.92 298.50,564.31 292.85,561.29 291.87,560.77 292.77,560.34 293.76,559.32"/>
    </edge>
    <edge id=":61_c2" function="crossing" crossingEdges="-62 62">
        <lane id=":61_c2_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="282.10,566.16 289.94,560.61" outlineShape="280.95,564.53 288.78,558.98 289.79,560.13 290.79,560.74 291.78,560.81 292.44,560.50 291.09,562.24 283.26,567.79 283.02,567.96 282.38,566.72"/>
    </edge>
    <edge id=":61_c3" function="crossing" crossingEdges="224 -224">
        <lane id=":61_c3_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="289.45,577.00 284.75,572.65" outlineShape="288.09,578.47 283.39,574.12 284.01,573.11 284.22,571.87 284.01,570.39 283.40,568.67 291.22,575.92 289.80,576.86"/>
    </edge>
    <edge id=":61_w0" function="walkingarea">
        <lane id=":61_w0_0" index="0" allow="pedestrian" speed="2.78" length="7.21" width="4.00" shape="288.09,578.47 289.55,579.83 298.79,577.02 299.43,575.12 297.37,574.63 295.37,574.56 293.45,574.91 291.59,575.67 289.80,576.86"/>
    </edge>
    <edge id=":61_w1" function="walkingarea">
        <lane id=":61_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.34" width="4.00" shape="302.47,566.02 303.10,564.12 302.15,561.72 300.38,560.78 299.87,561.99 299.70,563.07 299.88,564.01 300.40,564.82 301.26,565.49"/>
    </edge>
    <edge id=":61_w2" function="walkingarea">
        <lane id=":61_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.73" width="4.00" shape="294.74,557.76 292.97,556.82 290.41,557.82 288.78,558.98 289.79,560.13 290.79,560.74 291.78,560.81 292.77,560.34 293.76,559.32"/>
    </edge>
    <edge id=":61_w3" function="walkingarea">
        <lane id=":61_w3_0" index="0" allow="pedestrian" speed="2.78" length="6.06" width="4.00" shape="280.95,564.53 279.31,565.68 281.93,572.76 283.39,574.12 284.01,573.11 284.22,571.87 284.01,570.39 283.40,568.67 282.38,566.72"/>
    </edge>
    <edge id=":668_0" function="internal">
        <lane id=":668_0_0" index="0" disallow="pedestrian" speed="10.03" length="12.65" shape="202.00,840.74 198.80,838.91 195.13,838.40 190.99,839.20 190.03,839.64"/>
    </edge>
    <edge id=":668_1" function="internal">
        <lane id=":668_1_0" index="0" disallow="pedestrian" speed="13.89" length="22.96" shape="202.00,840.74 196.76,836.47 193.03,833.74 189.15,831.20 183.47,827.53"/>
        <lane id=":668_1_1" index="1" disallow="pedestrian" speed="13.89" length="22.96" shape="204.05,838.28 198.73,833.95 194.94,831.17 191.00,828.59 185.23,824.86"/>
    </edge>
    <edge id=":668_3" function="internal">
        <lane id=":668_3_0" index="0" disallow="pedestrian" speed="10.15" length="4.09" shape="204.05,838.28 201.32,835.24"/>
    </edge>
    <edge id=":668_14" function="internal">
        <lane id=":668_14_0" index="0" disallow="pedestrian" speed="10.03" length="4.02" shape="190.03,839.64 186.38,841.31"/>
    </edge>
    <edge id=":668_15" function="internal">
        <lane id=":668_15_0" index="0" disallow="pedestrian" speed="10.15" length="12.43" shape="201.32,835.24 199.79,831.72 199.49,827.71 200.39,823.22"/>
    </edge>
    <edge id=":668_4" function="internal">
        <lane id=":668_4_0" index="0" disallow="pedestrian" speed="7.59" length="4.57" shape="206.49,825.17 205.95,827.70 206.04,829.68"/>
    </edge>
    <edge id=":668_5" function="internal">
        <lane id=":668_5_0" index="0" disallow="pedestrian" speed="13.89" length="26.89" shape="206.49,825.17 202.91,832.18 198.22,835.99 192.64,838.43 186.38,841.31"/>
    </edge>
    <edge id=":668_6" function="internal">
        <lane id=":668_6_0" index="0" disallow="pedestrian" speed="8.94" length="4.83" shape="203.44,824.20 201.05,828.16 200.86,828.23"/>
    </edge>
    <edge id=":668_16" function="internal">
        <lane id=":668_16_0" index="0" disallow="pedestrian" speed="7.59" length="4.35" shape="206.04,829.68 206.05,829.91 206.78,831.80 208.16,833.38"/>
    </edge>
    <edge id=":668_17" function="internal">
        <lane id=":668_17_0" index="0" disallow="pedestrian" speed="8.94" length="16.90" shape="200.86,828.23 197.22,829.59 191.95,828.49 185.23,824.86"/>
    </edge>
    <edge id=":668_7" function="internal">
        <lane id=":668_7_0" index="0" disallow="pedestrian" speed="7.66" length="10.22" shape="186.99,822.18 192.09,825.05 196.01,826.18 196.30,826.12"/>
    </edge>
    <edge id=":668_8" function="internal">
        <lane id=":668_8_0" index="0" disallow="pedestrian" speed="13.89" length="23.78" shape="186.99,822.18 192.53,825.17 197.27,826.96 202.15,829.16 208.16,833.38"/>
        <lane id=":668_8_1" index="1" disallow="pedestrian" speed="13.89" length="23.78" shape="186.99,822.18 192.24,825.58 196.31,828.24 200.50,831.29 206.10,835.83"/>
    </edge>
    <edge id=":668_10" function="internal">
        <lane id=":668_10_0" index="0" disallow="pedestrian" speed="9.11" length="4.98" shape="186.99,822.18 190.75,825.46"/>
    </edge>
    <edge id=":668_18" function="internal">
        <lane id=":668_18_0" index="0" disallow="pedestrian" speed="7.66" length="5.39" shape="196.30,826.12 198.78,825.57 200.39,823.22"/>
    </edge>
    <edge id=":668_19" function="internal">
        <lane id=":668_19_0" index="0" disallow="pedestrian" speed="9.11" length="20.46" shape="190.75,825.46 192.69,827.15 194.48,832.00 192.38,836.72 186.38,841.31"/>
    </edge>
    <edge id=":668_11" function="internal">
        <lane id=":668_11_0" index="0" disallow="pedestrian" speed="6.18" length="6.72" shape="183.21,835.75 185.79,833.78 186.69,831.75 186.26,830.57"/>
    </edge>
    <edge id=":668_12" function="internal">
        <lane id=":668_12_0" index="0" disallow="pedestrian" speed="13.89" length="22.21" shape="183.21,835.75 189.36,832.91 194.12,831.09 197.72,828.46 200.39,823.22"/>
    </edge>
    <edge id=":668_13" function="internal">
        <lane id=":668_13_0" index="0" disallow="pedestrian" speed="11.64" length="12.97" shape="184.80,838.53 191.60,835.24 196.83,833.85"/>
    </edge>
    <edge id=":668_20" function="internal">
        <lane id=":668_20_0" index="0" disallow="pedestrian" speed="6.18" length="4.22" shape="186.26,830.57 185.92,829.67 183.47,827.53"/>
    </edge>
    <edge id=":668_21" function="internal">
        <lane id=":668_21_0" index="0" disallow="pedestrian" speed="11.64" length="9.76" shape="196.83,833.85 197.42,833.69 202.26,833.89 206.10,835.83"/>
    </edge>
    <edge id=":668_c0" function="crossing" crossingEdges="802 -802">
        <lane id=":668_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="207.65,830.86 199.43,840.68" outlineShape="209.19,832.15 200.97,841.96 199.18,840.81 197.24,840.18 207.57,827.84 207.52,828.31 207.61,829.45 207.92,830.47 208.44,831.37"/>
    </edge>
    <edge id=":668_c1" function="crossing" crossingEdges="-669 669">
        <lane id=":668_c1_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="198.26,824.64 207.40,827.56" outlineShape="198.87,822.74 208.01,825.66 207.66,827.05 207.52,828.31 207.61,829.45 207.70,829.76 206.79,829.47 197.65,826.55 195.76,824.48 197.02,824.49 198.17,823.91"/>
    </edge>
    <edge id=":668_c2" function="crossing" crossingEdges="850 -850">
        <lane id=":668_c2_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="184.26,829.97 189.54,821.95" outlineShape="182.59,828.87 187.87,820.85 187.93,820.76 187.87,820.85 190.84,822.65 191.32,822.88 191.21,823.05 185.94,831.06 184.47,832.59 184.75,831.69 184.53,830.76 183.81,829.82"/>
    </edge>
    <edge id=":668_c3" function="crossing" crossingEdges="806 -806">
        <lane id=":668_c3_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="188.91,841.71 184.16,833.37" outlineShape="187.17,842.70 182.42,834.36 182.37,834.28 182.42,834.36 183.69,833.49 184.47,832.59 184.75,831.69 184.53,830.76 185.89,832.38 190.65,840.72 190.82,841.01 189.98,841.30"/>
    </edge>
    <edge id=":668_w0" function="walkingarea">
        <lane id=":668_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.55" width="4.00" shape="187.17,842.70 188.16,844.44 199.68,843.50 200.97,841.96 199.18,840.81 197.19,840.16 194.99,840.03 192.59,840.41 189.98,841.30"/>
    </edge>
    <edge id=":668_w1" function="walkingarea">
        <lane id=":668_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.81" width="4.00" shape="209.19,832.15 210.47,830.62 209.92,826.27 208.01,825.66 207.66,827.05 207.52,828.31 207.61,829.45 207.92,830.47 208.44,831.37"/>
    </edge>
    <edge id=":668_w2" function="walkingarea">
        <lane id=":668_w2_0" index="0" allow="pedestrian" speed="2.78" length="7.11" width="4.00" shape="198.87,822.74 196.96,822.13 188.97,819.18 187.87,820.85 190.84,822.65 193.35,823.86 195.41,824.47 197.02,824.49 198.17,823.91"/>
    </edge>
    <edge id=":668_w3" function="walkingarea">
        <lane id=":668_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.36" width="4.00" shape="182.59,828.87 181.49,830.54 181.43,832.63 182.42,834.36 183.69,833.49 184.47,832.59 184.75,831.69 184.53,830.76 183.81,829.82"/>
    </edge>
    <edge id=":676_0" function="internal">
        <lane id=":676_0_0" index="0" disallow="pedestrian" speed="6.38" length="5.79" shape="153.66,616.26 151.58,614.44 149.50,613.91 148.67,614.21"/>
    </edge>
    <edge id=":676_1" function="internal">
        <lane id=":676_1_0" index="0" disallow="pedestrian" speed="12.83" length="10.20" shape="153.66,616.26 151.46,614.13 149.69,612.73 148.44,611.13 147.78,608.35"/>
    </edge>
    <edge id=":676_7" function="internal">
        <lane id=":676_7_0" index="0" disallow="pedestrian" speed="6.38" length="4.23" shape="148.67,614.21 147.42,614.66 145.35,616.70"/>
    </edge>
    <edge id=":676_2" function="internal">
        <lane id=":676_2_0" index="0" disallow="pedestrian" speed="12.24" length="8.79" shape="150.97,608.06 151.93,610.04 153.86,610.46 156.24,610.70 158.54,612.12"/>
        <lane id=":676_2_1" index="1" disallow="pedestrian" speed="11.61" length="8.79" shape="150.97,608.06 151.56,610.27 152.70,611.47 154.26,612.50 156.10,614.19"/>
    </edge>
    <edge id=":676_4" function="internal">
        <lane id=":676_4_0" index="0" disallow="pedestrian" speed="11.26" length="2.31" shape="150.97,608.06 150.78,610.36"/>
    </edge>
    <edge id=":676_8" function="internal">
        <lane id=":676_8_0" index="0" disallow="pedestrian" speed="11.26" length="8.52" shape="150.78,610.36 150.73,611.00 149.52,612.77 147.63,614.35 145.35,616.70"/>
    </edge>
    <edge id=":676_5" function="internal">
        <lane id=":676_5_0" index="0" disallow="pedestrian" speed="8.90" length="6.62" shape="142.82,614.74 143.96,613.17 144.54,611.94 144.71,610.58 144.60,608.64"/>
    </edge>
    <edge id=":676_6" function="internal">
        <lane id=":676_6_0" index="0" disallow="pedestrian" speed="7.90" length="16.01" shape="142.82,614.74 146.11,611.53 149.42,610.36 152.75,611.25 156.10,614.19"/>
    </edge>
    <edge id=":676_c0" function="crossing" crossingEdges="-677 677">
        <lane id=":676_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="158.47,609.56 151.15,615.77" outlineShape="159.76,611.08 152.44,617.29 152.36,617.36 152.44,617.29 151.48,616.36 150.51,615.82 149.54,615.68 148.57,615.95 149.85,614.24 157.17,608.03 155.05,609.83 155.34,609.84 156.84,609.80 158.37,610.08"/>
    </edge>
    <edge id=":676_c1" function="crossing" crossingEdges="1154 -1154">
        <lane id=":676_c1_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="143.18,610.78 152.74,609.90" outlineShape="143.00,608.79 152.56,607.91 152.66,607.90 152.56,607.91 153.04,609.30 154.02,609.81 154.97,609.83 152.93,611.90 143.37,612.77 142.22,612.88 142.69,612.14 142.96,611.48 143.08,610.77 143.09,609.91"/>
    </edge>
    <edge id=":676_c2" function="crossing" crossingEdges="1156 -1156">
        <lane id=":676_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="147.84,616.09 142.78,612.18" outlineShape="146.62,617.68 141.55,613.77 142.23,612.86 142.69,612.14 142.96,611.48 143.08,610.77 143.09,609.91 151.41,616.32 150.51,615.82 149.54,615.68 148.57,615.95 147.59,616.61"/>
    </edge>
    <edge id=":676_w0" function="walkingarea">
        <lane id=":676_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.47" width="4.00" shape="146.62,617.68 148.20,618.90 150.92,618.59 152.44,617.29 151.48,616.36 150.51,615.82 149.54,615.68 148.57,615.95 147.59,616.61"/>
    </edge>
    <edge id=":676_w1" function="walkingarea">
        <lane id=":676_w1_0" index="0" allow="pedestrian" speed="2.78" length="5.11" width="4.00" shape="159.76,611.08 161.28,609.79 154.55,607.73 152.56,607.91 153.04,609.30 154.02,609.81 155.34,609.84 156.84,609.80 158.37,610.08"/>
    </edge>
    <edge id=":676_w2" function="walkingarea">
        <lane id=":676_w2_0" index="0" allow="pedestrian" speed="2.78" length="2.86" width="4.00" shape="143.00,608.79 141.01,608.97 139.97,612.54 141.55,613.77 142.23,612.86 142.69,612.14 142.96,611.48 143.08,610.77 143.09,609.91"/>
    </edge>
    <edge id=":72_0" function="internal">
        <lane id=":72_0_0" index="0" disallow="pedestrian" speed="8.42" length="7.48" shape="436.97,113.35 433.62,113.29 430.84,114.02 429.80,114.73"/>
    </edge>
    <edge id=":72_1" function="internal">
        <lane id=":72_1_0" index="0" disallow="pedestrian" speed="13.89" length="20.42" shape="436.97,113.35 431.05,112.12 427.14,110.53 423.25,108.94 417.43,107.71"/>
    </edge>
    <edge id=":72_2" function="internal">
        <lane id=":72_2_0" index="0" disallow="pedestrian" speed="9.04" length="6.22" shape="437.36,110.18 432.10,108.79 431.48,108.31"/>
    </edge>
    <edge id=":72_13" function="internal">
        <lane id=":72_13_0" index="0" disallow="pedestrian" speed="8.42" length="4.21" shape="429.80,114.73 428.64,115.52 427.01,117.80"/>
    </edge>
    <edge id=":72_14" function="internal">
        <lane id=":72_14_0" index="0" disallow="pedestrian" speed="9.04" length="13.00" shape="431.48,108.31 428.65,106.13 427.01,102.22 427.16,97.04"/>
    </edge>
    <edge id=":72_3" function="internal">
        <lane id=":72_3_0" index="0" disallow="pedestrian" speed="7.04" length="6.66" shape="433.46,98.19 433.17,101.78 433.79,104.44 434.01,104.69"/>
    </edge>
    <edge id=":72_4" function="internal">
        <lane id=":72_4_0" index="0" disallow="pedestrian" speed="13.89" length="20.32" shape="433.46,98.19 432.32,104.24 431.28,108.35 429.71,112.27 427.01,117.80"/>
        <lane id=":72_4_1" index="1" disallow="pedestrian" speed="13.89" length="20.32" shape="430.31,97.62 429.22,103.40 428.23,107.33 426.73,111.08 424.15,116.37"/>
    </edge>
    <edge id=":72_6" function="internal">
        <lane id=":72_6_0" index="0" disallow="pedestrian" speed="9.24" length="5.17" shape="430.31,97.62 428.72,102.54"/>
    </edge>
    <edge id=":72_15" function="internal">
        <lane id=":72_15_0" index="0" disallow="pedestrian" speed="7.04" length="4.56" shape="434.01,104.69 435.32,106.18 437.75,107.00"/>
    </edge>
    <edge id=":72_16" function="internal">
        <lane id=":72_16_0" index="0" disallow="pedestrian" speed="9.24" length="13.26" shape="428.72,102.54 426.05,105.86 422.28,107.59 417.43,107.71"/>
    </edge>
    <edge id=":72_7" function="internal">
        <lane id=":72_7_0" index="0" disallow="pedestrian" speed="7.29" length="6.53" shape="418.22,101.36 421.77,101.46 424.44,100.78 424.61,100.64"/>
    </edge>
    <edge id=":72_8" function="internal">
        <lane id=":72_8_0" index="0" disallow="pedestrian" speed="13.89" length="20.41" shape="418.22,101.36 424.13,102.60 428.05,104.19 431.93,105.78 437.75,107.00"/>
    </edge>
    <edge id=":72_9" function="internal">
        <lane id=":72_9_0" index="0" disallow="pedestrian" speed="7.79" length="5.52" shape="417.82,104.54 422.55,105.82 423.01,106.24"/>
    </edge>
    <edge id=":72_17" function="internal">
        <lane id=":72_17_0" index="0" disallow="pedestrian" speed="7.29" length="4.55" shape="424.61,100.64 426.24,99.30 427.16,97.04"/>
    </edge>
    <edge id=":72_18" function="internal">
        <lane id=":72_18_0" index="0" disallow="pedestrian" speed="7.79" length="11.39" shape="423.01,106.24 425.18,108.21 425.71,111.73 424.15,116.37"/>
    </edge>
    <edge id=":72_10" function="internal">
        <lane id=":72_10_0" index="0" disallow="pedestrian" speed="6.23" length="6.05" shape="421.29,114.93 422.24,112.10 421.92,109.96 421.25,109.35"/>
    </edge>
    <edge id=":72_11" function="internal">
        <lane id=":72_11_0" index="0" disallow="pedestrian" speed="13.89" length="18.95" shape="421.29,114.93 423.75,109.89 425.18,106.31 426.13,102.56 427.16,97.04"/>
    </edge>
    <edge id=":72_12" function="internal">
        <lane id=":72_12_0" index="0" disallow="pedestrian" speed="10.77" length="4.63" shape="421.29,114.93 423.94,111.13"/>
    </edge>
    <edge id=":72_19" function="internal">
        <lane id=":72_19_0" index="0" disallow="pedestrian" speed="6.23" length="4.26" shape="421.25,109.35 420.31,108.49 417.43,107.71"/>
    </edge>
    <edge id=":72_20" function="internal">
        <lane id=":72_20_0" index="0" disallow="pedestrian" speed="10.77" length="14.97" shape="423.94,111.13 424.08,110.92 427.76,108.26 432.31,106.95 437.75,107.00"/>
    </edge>
    <edge id=":72_c0" function="crossing" crossingEdges="85 -85">
        <lane id=":72_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="435.96,105.17 434.79,114.70" outlineShape="437.95,105.41 436.78,114.94 434.83,114.83 433.11,115.00 432.72,115.12 432.81,114.45 433.98,104.92 435.00,102.74 435.17,103.43 435.81,104.42 436.73,105.08"/>
    </edge>
    <edge id=":72_c1" function="crossing" crossingEdges="83 -83">
        <lane id=":72_c1_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="425.23,98.72 434.67,100.45" outlineShape="425.59,96.75 435.03,98.48 434.79,100.46 434.84,102.11 434.94,102.53 434.31,102.41 424.87,100.69 422.71,99.63 423.45,99.42 424.48,98.79 425.20,97.90"/>
    </edge>
    <edge id=":72_c2" function="crossing" crossingEdges="107 -107">
        <lane id=":72_c2_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="419.22,109.55 420.40,100.02" outlineShape="417.23,109.30 418.41,99.77 418.43,99.68 418.41,99.77 420.41,99.91 422.09,99.80 422.45,99.70 422.38,100.27 421.20,109.79 420.53,111.75 420.29,110.83 419.65,110.11 418.64,109.60"/>
    </edge>
    <edge id=":72_c3" function="crossing" crossingEdges="-73 73">
        <lane id=":72_c3_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="429.34,116.73 420.76,112.43" outlineShape="428.44,118.52 419.77,114.17 420.39,112.88 420.53,111.75 420.29,110.83 419.65,110.11 421.65,110.64 430.23,114.95 431.44,115.55 430.33,116.20 429.28,117.22"/>
    </edge>
    <edge id=":72_w0" function="walkingarea">
        <lane id=":72_w0_0" index="0" allow="pedestrian" speed="2.78" length="5.42" width="4.00" shape="428.44,118.52 430.23,119.42 436.53,116.93 436.78,114.94 434.83,114.83 433.11,115.00 431.61,115.46 430.33,116.20 429.28,117.22"/>
    </edge>
    <edge id=":72_w1" function="walkingarea">
        <lane id=":72_w1_0" index="0" allow="pedestrian" speed="2.78" length="4.54" width="4.00" shape="437.95,105.41 438.19,103.43 437.00,98.84 435.03,98.48 434.79,100.46 434.84,102.11 435.17,103.43 435.81,104.42 436.73,105.08"/>
    </edge>
    <edge id=":72_w2" function="walkingarea">
        <lane id=":72_w2_0" index="0" allow="pedestrian" speed="2.78" length="4.68" width="4.00" shape="425.59,96.75 423.62,96.39 418.66,97.79 418.41,99.77 420.41,99.91 422.09,99.80 423.45,99.42 424.48,98.79 425.20,97.90"/>
    </edge>
    <edge id=":72_w3" function="walkingarea">
        <lane id=":72_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.36" width="4.00" shape="417.23,109.30 416.98,111.29 418.07,113.32 419.86,114.22 420.39,112.88 420.53,111.75 420.29,110.83 419.65,110.11 418.64,109.60"/>
    </edge>
    <edge id=":801_0" function="internal">
        <lane id=":801_0_0" index="0" disallow="pedestrian" speed="10.80" length="8.05" shape="269.78,886.66 265.42,887.80 262.09,889.03"/>
    </edge>
    <edge id=":801_1" function="internal">
        <lane id=":801_1_0" index="0" disallow="pedestrian" speed="11.99" length="3.43" shape="269.08,883.54 265.68,883.94"/>
    </edge>
    <edge id=":801_6" function="internal">
        <lane id=":801_6_0" index="0" disallow="pedestrian" speed="10.80" length="4.54" shape="262.09,889.03 259.80,890.36 258.54,891.77"/>
    </edge>
    <edge id=":801_7" function="internal">
        <lane id=":801_7_0" index="0" disallow="pedestrian" speed="11.99" length="13.18" shape="265.68,883.94 264.86,884.03 260.86,883.56 257.08,882.12 253.53,879.72"/>
    </edge>
    <edge id=":801_2" function="internal">
        <lane id=":801_2_0" index="0" disallow="pedestrian" speed="10.41" length="7.92" shape="257.64,874.81 261.14,877.53 264.10,879.37"/>
    </edge>
    <edge id=":801_3" function="internal">
        <lane id=":801_3_0" index="0" disallow="pedestrian" speed="9.30" length="12.13" shape="255.58,877.27 258.49,880.45 259.95,883.93 259.96,887.70 259.87,887.96"/>
    </edge>
    <edge id=":801_8" function="internal">
        <lane id=":801_8_0" index="0" disallow="pedestrian" speed="10.41" length="4.47" shape="264.10,879.37 266.51,880.34 268.38,880.42"/>
    </edge>
    <edge id=":801_9" function="internal">
        <lane id=":801_9_0" index="0" disallow="pedestrian" speed="9.30" length="4.04" shape="259.87,887.96 258.54,891.77"/>
    </edge>
    <edge id=":801_4" function="internal">
        <lane id=":801_4_0" index="0" disallow="pedestrian" speed="6.50" length="2.99" shape="252.84,888.87 253.49,886.99 253.49,885.99"/>
    </edge>
    <edge id=":801_5" function="internal">
        <lane id=":801_5_0" index="0" disallow="pedestrian" speed="12.36" length="12.62" shape="255.69,890.32 258.00,886.71 260.89,883.86 264.35,881.76 264.57,881.69"/>
    </edge>
    <edge id=":801_10" function="internal">
        <lane id=":801_10_0" index="0" disallow="pedestrian" speed="6.50" length="4.48" shape="253.49,885.99 253.49,885.25 252.81,883.64 251.47,882.17"/>
    </edge>
    <edge id=":801_11" function="internal">
        <lane id=":801_11_0" index="0" disallow="pedestrian" speed="12.36" length="4.02" shape="264.57,881.69 268.38,880.42"/>
    </edge>
    <edge id=":801_c0" function="crossing" crossingEdges="-953 953">
        <lane id=":801_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="266.08,879.29 268.18,888.66" outlineShape="268.03,878.86 270.13,888.22 267.34,888.90 266.26,889.22 263.57,877.25 264.48,877.81 265.91,878.51 267.10,878.86"/>
    </edge>
    <edge id=":801_c1" function="crossing" crossingEdges="-802 802">
        <lane id=":801_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="251.98,884.68 260.20,874.87" outlineShape="250.44,883.40 258.66,873.59 260.85,875.35 261.82,876.05 261.73,876.15 253.51,885.97 251.75,887.31 251.93,886.39 251.87,885.58 251.60,884.81 251.13,884.08"/>
    </edge>
    <edge id=":801_c2" function="crossing" crossingEdges="1033 -1033">
        <lane id=":801_c2_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="260.87,890.72 252.32,886.36" outlineShape="259.96,892.50 251.41,888.14 251.77,887.24 251.93,886.39 251.87,885.58 251.60,884.81 251.13,884.08 253.23,884.58 261.78,888.93 263.65,890.09 263.08,890.30 261.60,891.02 260.57,891.75"/>
    </edge>
    <edge id=":801_w0" function="walkingarea">
        <lane id=":801_w0_0" index="0" allow="pedestrian" speed="2.78" length="6.73" width="4.00" shape="259.96,892.50 261.75,893.41 270.57,890.18 270.13,888.22 267.34,888.90 264.99,889.60 263.08,890.30 261.60,891.02 260.57,891.75"/>
    </edge>
    <edge id=":801_w1" function="walkingarea">
        <lane id=":801_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.55" width="4.00" shape="268.03,878.86 267.59,876.90 259.95,872.05 258.66,873.59 260.85,875.35 262.79,876.76 264.48,877.81 265.91,878.51 267.10,878.86"/>
    </edge>
    <edge id=":801_w2" function="walkingarea">
        <lane id=":801_w2_0" index="0" allow="pedestrian" speed="2.78" length="2.74" width="4.00" shape="250.44,883.40 249.16,884.93 249.63,887.23 251.41,888.14 251.77,887.24 251.93,886.39 251.87,885.58 251.60,884.81 251.13,884.08"/>
    </edge>
    <edge id=":805_w0" function="walkingarea">
        <lane id=":805_w0_0" index="0" allow="pedestrian" speed="2.78" length="11.60" width="2.00" shape="89.90,887.12 88.91,885.38 95.65,897.20 94.66,895.46"/>
    </edge>
    <edge id=":82_w0" function="walkingarea">
        <lane id=":82_w0_0" index="0" allow="pedestrian" speed="2.78" length="11.60" width="2.00" shape="452.81,1.15 454.77,1.51 441.39,-0.93 443.36,-0.57"/>
    </edge>
    <edge id=":84_w0" function="walkingarea">
        <lane id=":84_w0_0" index="0" allow="pedestrian" speed="2.78" length="11.60" width="2.00" shape="513.90,124.42 513.65,126.41 515.31,112.91 515.07,114.89"/>
    </edge>
    <edge id=":849_w0" function="walkingarea">
        <lane id=":849_w0_0" index="0" allow="pedestrian" speed="2.78" length="11.60" width="2.00" shape="91.79,757.58 92.89,755.91 85.41,767.27 86.51,765.60"/>
    </edge>
    <edge id=":958_0" function="internal">
        <lane id=":958_0_0" index="0" disallow="pedestrian" speed="6.61" length="5.40" shape="476.42,956.14 474.06,954.58 471.86,954.12 471.55,954.22"/>
    </edge>
    <edge id=":958_1" function="internal">
        <lane id=":958_1_0" index="0" disallow="pedestrian" speed="13.89" length="20.95" shape="476.42,956.14 471.82,952.15 468.62,949.14 465.71,945.87 461.95,941.08"/>
    </edge>
    <edge id=":958_2" function="internal">
        <lane id=":958_2_0" index="0" disallow="pedestrian" speed="8.47" length="4.47" shape="476.42,956.14 473.54,952.72"/>
    </edge>
    <edge id=":958_15" function="internal">
        <lane id=":958_15_0" index="0" disallow="pedestrian" speed="6.61" length="4.35" shape="471.55,954.22 469.84,954.77 467.98,956.52"/>
    </edge>
    <edge id=":958_16" function="internal">
        <lane id=":958_16_0" index="0" disallow="pedestrian" speed="8.47" length="16.64" shape="473.54,952.72 472.74,951.76 472.17,947.66 474.69,943.82 480.32,940.27"/>
    </edge>
    <edge id=":958_3" function="internal">
        <lane id=":958_3_0" index="0" disallow="pedestrian" speed="6.20" length="6.41" shape="481.70,943.16 479.09,944.88 478.03,946.81 478.28,947.86"/>
    </edge>
    <edge id=":958_4" function="internal">
        <lane id=":958_4_0" index="0" disallow="pedestrian" speed="13.89" length="19.85" shape="481.70,943.16 476.73,945.91 473.79,948.53 471.37,951.81 467.98,956.52"/>
        <lane id=":958_4_1" index="1" disallow="pedestrian" speed="13.89" length="19.85" shape="481.70,943.16 476.23,945.63 472.48,947.51 469.28,950.06 465.44,954.57"/>
    </edge>
    <edge id=":958_6" function="internal">
        <lane id=":958_6_0" index="0" disallow="pedestrian" speed="10.60" length="6.96" shape="481.70,943.16 475.47,945.41 475.13,945.43"/>
    </edge>
    <edge id=":958_17" function="internal">
        <lane id=":958_17_0" index="0" disallow="pedestrian" speed="6.20" length="4.24" shape="478.28,947.86 478.54,948.95 480.61,951.30"/>
    </edge>
    <edge id=":958_18" function="internal">
        <lane id=":958_18_0" index="0" disallow="pedestrian" speed="10.60" length="14.68" shape="475.13,945.43 470.10,945.81 465.60,944.37 461.95,941.08"/>
    </edge>
    <edge id=":958_7" function="internal">
        <lane id=":958_7_0" index="0" disallow="pedestrian" speed="8.28" length="8.85" shape="467.04,937.20 469.01,938.82 471.66,939.39 474.97,938.91 475.20,938.82"/>
    </edge>
    <edge id=":958_8" function="internal">
        <lane id=":958_8_0" index="0" disallow="pedestrian" speed="13.89" length="19.96" shape="467.04,937.20 470.62,941.78 473.27,944.77 476.20,947.49 480.61,951.30"/>
        <lane id=":958_8_1" index="1" disallow="pedestrian" speed="13.89" length="19.96" shape="464.50,939.14 468.20,943.88 470.93,946.97 473.96,949.78 478.51,953.72"/>
    </edge>
    <edge id=":958_10" function="internal">
        <lane id=":958_10_0" index="0" disallow="pedestrian" speed="9.63" length="4.94" shape="464.50,939.14 466.95,943.24 466.99,943.40"/>
    </edge>
    <edge id=":958_19" function="internal">
        <lane id=":958_19_0" index="0" disallow="pedestrian" speed="8.28" length="4.01" shape="475.20,938.82 478.95,937.38"/>
    </edge>
    <edge id=":958_20" function="internal">
        <lane id=":958_20_0" index="0" disallow="pedestrian" speed="9.63" length="11.82" shape="466.99,943.40 467.92,947.18 467.42,950.95 465.44,954.57"/>
    </edge>
    <edge id=":958_11" function="internal">
        <lane id=":958_11_0" index="0" disallow="pedestrian" speed="7.72" length="5.96" shape="460.37,950.67 462.14,947.89 463.00,945.36"/>
    </edge>
    <edge id=":958_12" function="internal">
        <lane id=":958_12_0" index="0" disallow="pedestrian" speed="13.89" length="22.48" shape="460.37,950.67 464.76,945.46 468.40,942.47 472.67,940.25 478.95,937.38"/>
        <lane id=":958_12_1" index="1" disallow="pedestrian" speed="13.89" length="22.48" shape="462.91,952.62 467.02,947.76 470.44,944.99 474.45,942.94 480.32,940.27"/>
    </edge>
    <edge id=":958_14" function="internal">
        <lane id=":958_14_0" index="0" disallow="pedestrian" speed="8.75" length="4.14" shape="462.91,952.62 466.03,949.90"/>
    </edge>
    <edge id=":958_21" function="internal">
        <lane id=":958_21_0" index="0" disallow="pedestrian" speed="7.72" length="4.52" shape="463.00,945.36 462.94,943.09 461.95,941.08"/>
    </edge>
    <edge id=":958_22" function="internal">
        <lane id=":958_22_0" index="0" disallow="pedestrian" speed="8.75" length="13.78" shape="466.03,949.90 469.67,949.18 473.83,950.45 478.51,953.72"/>
    </edge>
    <edge id=":958_c0" function="crossing" crossingEdges="1160 -1160">
        <lane id=":958_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="480.14,948.78 473.86,956.05" outlineShape="481.65,950.09 475.38,957.35 474.20,956.49 473.09,955.98 472.04,955.83 471.28,955.98 472.35,954.74 478.62,947.47 480.28,946.18 479.92,947.06 480.03,948.01 480.61,949.01"/>
    </edge>
    <edge id=":958_c1" function="crossing" crossingEdges="1180 -1180">
        <lane id=":958_c1_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="476.45,936.79 480.58,945.46" outlineShape="478.26,935.93 482.39,944.60 482.43,944.69 481.10,945.36 480.28,946.18 479.92,947.06 480.03,948.01 478.78,946.32 474.65,937.65 474.50,937.35 475.91,936.93"/>
    </edge>
    <edge id=":958_c2" function="crossing" crossingEdges="-959 959">
        <lane id=":958_c2_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="461.89,943.64 469.53,937.82" outlineShape="460.68,942.05 468.32,936.23 469.28,937.12 470.53,937.64 472.04,937.78 473.05,937.65 460.76,947.01 460.93,946.69 461.36,945.36 461.46,944.14 461.23,943.04"/>
    </edge>
    <edge id=":958_c3" function="crossing" crossingEdges="1184 -1184">
        <lane id=":958_c3_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="470.47,955.91 460.32,948.11" outlineShape="469.25,957.49 459.10,949.69 460.18,948.13 460.93,946.69 461.10,946.18 461.54,946.52 471.69,954.32 473.09,955.98 472.04,955.83 471.05,956.03 470.12,956.58"/>
    </edge>
    <edge id=":958_w0" function="walkingarea">
        <lane id=":958_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.61" width="4.00" shape="469.25,957.49 470.84,958.71 474.07,958.87 475.38,957.35 474.20,956.49 473.09,955.98 472.04,955.83 471.05,956.03 470.12,956.58"/>
    </edge>
    <edge id=":958_w1" function="walkingarea">
        <lane id=":958_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.36" width="4.00" shape="481.65,950.09 482.96,948.57 483.25,946.41 482.39,944.60 481.10,945.36 480.28,946.18 479.92,947.06 480.03,948.01 480.61,949.01"/>
    </edge>
    <edge id=":958_w2" function="walkingarea">
        <lane id=":958_w2_0" index="0" allow="pedestrian" speed="2.78" length="6.07" width="4.00" shape="478.26,935.93 477.40,934.13 469.91,935.02 468.32,936.23 469.28,937.12 470.53,937.64 472.04,937.78 473.84,937.55 475.91,936.93"/>
    </edge>
    <edge id=":958_w3" function="walkingarea">
        <lane id=":958_w3_0" index="0" allow="pedestrian" speed="2.78" length="4.64" width="4.00" shape="460.68,942.05 459.09,943.26 457.52,948.47 459.10,949.69 460.18,948.13 460.93,946.69 461.36,945.36 461.46,944.14 461.23,943.04"/>
    </edge>
    <edge id=":988_w0" function="walkingarea">
        <lane id=":988_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.80" width="2.00" shape="354.87,770.86 356.59,769.83 342.19,778.49 343.91,777.46"/>
    </edge>

    <edge id="-1024" from="1023" to="2" priority="-1">
        <lane id="-1024_0" index="0" allow="pedestrian" speed="13.89" length="117.58" width="2.00" shape="126.27,127.41 232.48,177.85"/>
        <lane id="-1024_1" index="1" disallow="pedestrian" speed="13.89" length="117.58" shape="125.16,129.75 231.36,180.20"/>
    </edge>
    <edge id="-1033" from="1032" to="801" priority="-1">
        <lane id="-1033_0" index="0" allow="pedestrian" speed="13.89" length="111.87" width="2.00" shape="199.74,987.36 250.52,887.69"/>
        <lane id="-1033_1" index="1" disallow="pedestrian" speed="13.89" length="111.87" shape="202.06,988.54 252.84,888.87"/>
        <lane id="-1033_2" index="2" disallow="pedestrian" speed="13.89" length="111.87" shape="204.91,989.99 255.69,890.32"/>
    </edge>
    <edge id="-107" from="106" to="72" priority="-1">
        <lane id="-107_0" index="0" allow="pedestrian" speed="13.89" length="67.39" width="2.00" shape="351.66,90.48 418.54,98.78"/>
        <lane id="-107_1" index="1" disallow="pedestrian" speed="13.89" length="67.39" shape="351.34,93.06 418.22,101.36"/>
        <lane id="-107_2" index="2" disallow="pedestrian" speed="13.89" length="67.39" shape="350.94,96.23 417.82,104.54"/>
    </edge>
    <edge id="-11" from="10" to="1" priority="-1">
        <lane id="-11_0" index="0" allow="pedestrian" speed="13.89" length="102.96" width="2.00" shape="381.53,209.59 306.99,280.62"/>
        <lane id="-11_1" index="1" disallow="pedestrian" speed="13.89" length="102.96" shape="379.74,207.71 305.19,278.74"/>
    </edge>
    <edge id="-1154" from="1153" to="676" priority="-1">
        <lane id="-1154_0" index="0" allow="pedestrian" speed="13.89" length="112.37" width="2.00" shape="143.31,495.92 153.56,607.82"/>
        <lane id="-1154_1" index="1" disallow="pedestrian" speed="13.89" length="112.37" shape="140.72,496.15 150.97,608.06"/>
    </edge>
    <edge id="-1156" from="1155" to="676" priority="-1">
        <lane id="-1156_0" index="0" allow="pedestrian" speed="13.89" length="99.38" width="2.00" shape="80.04,691.82 140.76,613.16"/>
        <lane id="-1156_1" index="1" disallow="pedestrian" speed="13.89" length="99.38" shape="82.09,693.41 142.82,614.74"/>
    </edge>
    <edge id="-1160" from="1159" to="958" priority="-1">
        <lane id="-1160_0" index="0" allow="pedestrian" speed="13.89" length="110.46" width="2.00" shape="558.35,1030.29 474.72,958.11"/>
        <lane id="-1160_1" index="1" disallow="pedestrian" speed="13.89" length="110.46" shape="560.04,1028.32 476.42,956.14"/>
    </edge>
    <edge id="-1180" from="1179" to="958" priority="-1">
        <lane id="-1180_0" index="0" allow="pedestrian" speed="13.89" length="78.74" width="2.00" shape="553.91,911.64 482.82,945.50"/>
        <lane id="-1180_1" index="1" disallow="pedestrian" speed="13.89" length="78.74" shape="552.79,909.29 481.70,943.16"/>
    </edge>
    <edge id="-1184" from="1183" to="958" priority="-1">
        <lane id="-1184_0" index="0" allow="pedestrian" speed="13.89" length="98.87" width="2.00" shape="398.04,1027.46 458.31,949.08"/>
        <lane id="-1184_1" index="1" disallow="pedestrian" speed="13.89" length="98.87" shape="400.10,1029.05 460.37,950.67"/>
        <lane id="-1184_2" index="2" disallow="pedestrian" speed="13.89" length="98.87" shape="402.64,1031.00 462.91,952.62"/>
    </edge>
    <edge id="-1294" from="1293" to="371" priority="-1">
        <lane id="-1294_0" index="0" allow="pedestrian" speed="13.89" length="121.71" width="2.00" shape="609.94,374.53 492.31,405.75"/>
        <lane id="-1294_1" index="1" disallow="pedestrian" speed="13.89" length="121.71" shape="609.28,372.02 491.64,403.24"/>
        <lane id="-1294_2" index="2" disallow="pedestrian" speed="13.89" length="121.71" shape="608.46,368.93 490.82,400.14"/>
    </edge>
    <edge id="-13" from="12" to="1" priority="-1">
        <lane id="-13_0" index="0" allow="pedestrian" speed="13.89" length="92.54" width="2.00" shape="352.47,376.02 299.60,300.08"/>
        <lane id="-13_1" index="1" disallow="pedestrian" speed="13.89" length="92.54" shape="354.61,374.54 301.73,298.60"/>
        <lane id="-13_2" index="2" disallow="pedestrian" speed="13.89" length="92.54" shape="357.23,372.71 304.36,296.77"/>
    </edge>
    <edge id="-1312" from="1311" to="326" priority="-1">
        <lane id="-1312_0" index="0" allow="pedestrian" speed="13.89" length="83.53" width="2.00" shape="42.68,174.68 115.58,133.90"/>
        <lane id="-1312_1" index="1" disallow="pedestrian" speed="13.89" length="83.53" shape="43.95,176.95 116.85,136.17"/>
        <lane id="-1312_2" index="2" disallow="pedestrian" speed="13.89" length="83.53" shape="45.51,179.74 118.42,138.97"/>
    </edge>
    <edge id="-1523" from="1522" to="1032" priority="-1">
        <lane id="-1523_0" index="0" allow="pedestrian" speed="13.89" length="125.49" width="2.00" shape="86.48,1051.39 196.62,991.24"/>
        <lane id="-1523_1" index="1" disallow="pedestrian" speed="13.89" length="125.49" shape="87.73,1053.67 197.86,993.52"/>
        <lane id="-1523_2" index="2" disallow="pedestrian" speed="13.89" length="125.49" shape="89.26,1056.48 199.40,996.33"/>
    </edge>
    <edge id="-1527" from="1526" to="1032" priority="-1">
        <lane id="-1527_0" index="0" allow="pedestrian" speed="13.89" length="54.89" width="2.00" shape="249.91,1039.39 207.61,1004.40"/>
        <lane id="-1527_1" index="1" disallow="pedestrian" speed="13.89" length="54.89" shape="251.57,1037.38 209.27,1002.40"/>
    </edge>
    <edge id="-1631" from="374" to="1153" priority="-1">
        <lane id="-1631_0" index="0" allow="pedestrian" speed="13.89" length="61.58" width="2.00" shape="147.40,417.92 143.23,479.36"/>
        <lane id="-1631_1" index="1" disallow="pedestrian" speed="13.89" length="61.58" shape="144.81,417.74 140.64,479.18"/>
    </edge>
    <edge id="-1635" from="1634" to="1153" priority="-1">
        <lane id="-1635_0" index="0" allow="pedestrian" speed="13.89" length="109.59" width="2.00" shape="18.49,501.95 126.44,483.01"/>
        <lane id="-1635_1" index="1" disallow="pedestrian" speed="13.89" length="109.59" shape="18.94,504.51 126.89,485.57"/>
        <lane id="-1635_2" index="2" disallow="pedestrian" speed="13.89" length="109.59" shape="19.49,507.66 127.44,488.72"/>
    </edge>
    <edge id="-1739" from="386" to="1179" priority="-1">
        <lane id="-1739_0" index="0" allow="pedestrian" speed="13.89" length="116.34" width="2.00" shape="606.62,795.59 562.06,903.06"/>
        <lane id="-1739_1" index="1" disallow="pedestrian" speed="13.89" length="116.34" shape="604.22,794.60 559.65,902.06"/>
        <lane id="-1739_2" index="2" disallow="pedestrian" speed="13.89" length="116.34" shape="601.26,793.37 556.70,900.84"/>
    </edge>
    <edge id="-1741" from="1526" to="1183" priority="-1">
        <lane id="-1741_0" index="0" allow="pedestrian" speed="13.89" length="130.46" width="2.00" shape="258.54,1034.12 388.99,1035.94"/>
        <lane id="-1741_1" index="1" disallow="pedestrian" speed="13.89" length="130.46" shape="258.51,1036.72 388.96,1038.54"/>
        <lane id="-1741_2" index="2" disallow="pedestrian" speed="13.89" length="130.46" shape="258.46,1039.92 388.91,1041.74"/>
    </edge>
    <edge id="-1757" from="1756" to="1183" priority="-1">
        <lane id="-1757_0" index="0" allow="pedestrian" speed="13.89" length="92.21" width="2.00" shape="495.86,1079.19 407.03,1054.44"/>
        <lane id="-1757_1" index="1" disallow="pedestrian" speed="13.89" length="92.21" shape="496.56,1076.68 407.73,1051.93"/>
        <lane id="-1757_2" index="2" disallow="pedestrian" speed="13.89" length="92.21" shape="497.42,1073.60 408.59,1048.85"/>
    </edge>
    <edge id="-1851" from="1850" to="61" priority="-1">
        <lane id="-1851_0" index="0" allow="pedestrian" speed="13.89" length="95.69" width="2.00" shape="346.34,476.84 301.27,561.25"/>
        <lane id="-1851_1" index="1" disallow="pedestrian" speed="13.89" length="95.69" shape="344.04,475.62 298.97,560.02"/>
    </edge>
    <edge id="-1962" from="1961" to="1293" priority="-1">
        <lane id="-1962_0" index="0" allow="pedestrian" speed="13.89" length="78.90" width="2.00" shape="651.36,284.03 623.59,357.89"/>
        <lane id="-1962_1" index="1" disallow="pedestrian" speed="13.89" length="78.90" shape="648.92,283.12 621.16,356.98"/>
        <lane id="-1962_2" index="2" disallow="pedestrian" speed="13.89" length="78.90" shape="645.93,281.99 618.16,355.85"/>
    </edge>
    <edge id="-1964" from="1963" to="1293" priority="-1">
        <lane id="-1964_0" index="0" allow="pedestrian" speed="13.89" length="113.15" width="2.00" shape="739.60,364.00 626.77,372.53"/>
        <lane id="-1964_1" index="1" disallow="pedestrian" speed="13.89" length="113.15" shape="739.40,361.41 626.57,369.94"/>
        <lane id="-1964_2" index="2" disallow="pedestrian" speed="13.89" length="113.15" shape="739.16,358.22 626.33,366.74"/>
    </edge>
    <edge id="-1965" from="1850" to="292" priority="-1">
        <lane id="-1965_0" index="0" allow="pedestrian" speed="13.89" length="66.25" width="2.00" shape="344.89,468.20 409.09,451.83"/>
        <lane id="-1965_1" index="1" disallow="pedestrian" speed="13.89" length="66.25" shape="345.54,470.72 409.73,454.34"/>
    </edge>
    <edge id="-1969" from="378" to="1311" priority="-1">
        <lane id="-1969_0" index="0" allow="pedestrian" speed="13.89" length="60.40" width="2.00" shape="8.24,245.51 33.26,190.54"/>
        <lane id="-1969_1" index="1" disallow="pedestrian" speed="13.89" length="60.40" shape="10.60,246.59 35.63,191.62"/>
    </edge>
    <edge id="-1973" from="1972" to="1311" priority="-1">
        <lane id="-1973_0" index="0" allow="pedestrian" speed="13.89" length="64.57" width="2.00" shape="3.51,119.74 38.90,173.75"/>
        <lane id="-1973_1" index="1" disallow="pedestrian" speed="13.89" length="64.57" shape="1.34,121.16 36.73,175.18"/>
    </edge>
    <edge id="-211" from="106" to="2" priority="-1">
        <lane id="-211_0" index="0" allow="pedestrian" speed="13.89" length="129.87" width="2.00" shape="346.83,103.01 248.07,187.36"/>
        <lane id="-211_1" index="1" disallow="pedestrian" speed="13.89" length="129.87" shape="345.14,101.03 246.38,185.38"/>
        <lane id="-211_2" index="2" disallow="pedestrian" speed="13.89" length="129.87" shape="343.06,98.60 244.30,182.95"/>
    </edge>
    <edge id="-224" from="223" to="61" priority="-1">
        <lane id="-224_0" index="0" allow="pedestrian" speed="13.89" length="117.09" width="2.00" shape="203.08,659.33 282.66,573.44"/>
        <lane id="-224_1" index="1" disallow="pedestrian" speed="13.89" length="117.09" shape="204.99,661.09 284.57,575.20"/>
    </edge>
    <edge id="-230" from="229" to="61" priority="-1">
        <lane id="-230_0" index="0" allow="pedestrian" speed="13.89" length="75.72" width="2.00" shape="370.94,600.06 299.11,576.07"/>
        <lane id="-230_1" index="1" disallow="pedestrian" speed="13.89" length="75.72" shape="371.76,597.59 299.94,573.60"/>
    </edge>
    <edge id="-243" from="242" to="2" priority="-1">
        <lane id="-243_0" index="0" allow="pedestrian" speed="13.89" length="79.68" width="2.00" shape="175.29,248.92 229.00,190.06"/>
        <lane id="-243_1" index="1" disallow="pedestrian" speed="13.89" length="79.68" shape="177.21,250.67 230.92,191.81"/>
    </edge>
    <edge id="-250" from="249" to="229" priority="-1">
        <lane id="-250_0" index="0" allow="pedestrian" speed="13.89" length="89.14" width="2.00" shape="473.90,607.44 384.78,605.48"/>
        <lane id="-250_1" index="1" disallow="pedestrian" speed="13.89" length="89.14" shape="473.96,604.84 384.84,602.88"/>
        <lane id="-250_2" index="2" disallow="pedestrian" speed="13.89" length="89.14" shape="474.03,601.65 384.91,599.68"/>
    </edge>
    <edge id="-256" from="255" to="229" priority="-1">
        <lane id="-256_0" index="0" allow="pedestrian" speed="13.89" length="74.55" width="2.00" shape="371.33,682.69 373.32,608.16"/>
        <lane id="-256_1" index="1" disallow="pedestrian" speed="13.89" length="74.55" shape="373.93,682.76 375.92,608.23"/>
    </edge>
    <edge id="-275" from="274" to="4" priority="-1">
        <lane id="-275_0" index="0" allow="pedestrian" speed="13.89" length="91.90" width="2.00" shape="153.65,323.25 234.58,366.80"/>
        <lane id="-275_1" index="1" disallow="pedestrian" speed="13.89" length="91.90" shape="152.42,325.54 233.34,369.09"/>
    </edge>
    <edge id="-285" from="284" to="12" priority="-1">
        <lane id="-285_0" index="0" allow="pedestrian" speed="13.89" length="77.40" width="2.00" shape="443.75,340.65 376.05,378.17"/>
        <lane id="-285_1" index="1" disallow="pedestrian" speed="13.89" length="77.40" shape="442.49,338.38 374.79,375.89"/>
    </edge>
    <edge id="-293" from="292" to="12" priority="-1">
        <lane id="-293_0" index="0" allow="pedestrian" speed="13.89" length="73.84" width="2.00" shape="410.37,448.16 365.93,389.19"/>
        <lane id="-293_1" index="1" disallow="pedestrian" speed="13.89" length="73.84" shape="412.45,446.60 368.01,387.63"/>
    </edge>
    <edge id="-295" from="294" to="242" priority="-1">
        <lane id="-295_0" index="0" allow="pedestrian" speed="13.89" length="87.78" width="2.00" shape="80.82,297.31 160.35,260.16"/>
        <lane id="-295_1" index="1" disallow="pedestrian" speed="13.89" length="87.78" shape="81.92,299.67 161.45,262.51"/>
    </edge>
    <edge id="-3" from="2" to="1" priority="-1">
        <lane id="-3_0" index="0" allow="pedestrian" speed="13.89" length="90.38" width="2.00" shape="248.76,193.99 294.96,271.67"/>
        <lane id="-3_1" index="1" disallow="pedestrian" speed="13.89" length="90.38" shape="246.52,195.32 292.73,273.00"/>
    </edge>
    <edge id="-327" from="326" to="242" priority="-1">
        <lane id="-327_0" index="0" allow="pedestrian" speed="13.89" length="108.89" width="2.00" shape="137.64,144.69 171.63,248.13"/>
        <lane id="-327_1" index="1" disallow="pedestrian" speed="13.89" length="108.89" shape="135.17,145.50 169.16,248.94"/>
    </edge>
    <edge id="-332" from="331" to="249" priority="-1">
        <lane id="-332_0" index="0" allow="pedestrian" speed="13.89" length="116.20" width="2.00" shape="595.34,656.28 488.77,609.94"/>
        <lane id="-332_1" index="1" disallow="pedestrian" speed="13.89" length="116.20" shape="596.37,653.90 489.81,607.56"/>
        <lane id="-332_2" index="2" disallow="pedestrian" speed="13.89" length="116.20" shape="597.65,650.96 491.09,604.62"/>
    </edge>
    <edge id="-340" from="339" to="249" priority="-1">
        <lane id="-340_0" index="0" allow="pedestrian" speed="13.89" length="93.62" width="2.00" shape="502.27,498.10 490.55,590.99"/>
        <lane id="-340_1" index="1" disallow="pedestrian" speed="13.89" length="93.62" shape="499.69,497.78 487.97,590.66"/>
    </edge>
    <edge id="-344" from="343" to="249" priority="-1">
        <lane id="-344_0" index="0" allow="pedestrian" speed="13.89" length="82.30" width="2.00" shape="442.99,686.12 475.99,610.72"/>
        <lane id="-344_1" index="1" disallow="pedestrian" speed="13.89" length="82.30" shape="445.37,687.16 478.37,611.76"/>
    </edge>
    <edge id="-346" from="345" to="255" priority="-1">
        <lane id="-346_0" index="0" allow="pedestrian" speed="13.89" length="125.80" width="2.00" shape="244.54,703.95 368.96,685.37"/>
        <lane id="-346_1" index="1" disallow="pedestrian" speed="13.89" length="125.80" shape="244.92,706.52 369.34,687.94"/>
        <lane id="-346_2" index="2" disallow="pedestrian" speed="13.89" length="125.80" shape="245.40,709.68 369.82,691.11"/>
    </edge>
    <edge id="-350" from="349" to="255" priority="-1">
        <lane id="-350_0" index="0" allow="pedestrian" speed="13.89" length="109.58" width="2.00" shape="452.78,775.21 375.24,697.79"/>
        <lane id="-350_1" index="1" disallow="pedestrian" speed="13.89" length="109.58" shape="454.62,773.37 377.07,695.95"/>
    </edge>
    <edge id="-358" from="339" to="292" priority="-1">
        <lane id="-358_0" index="0" allow="pedestrian" speed="13.89" length="68.15" width="2.00" shape="492.23,493.88 431.08,463.79"/>
        <lane id="-358_1" index="1" disallow="pedestrian" speed="13.89" length="68.15" shape="493.38,491.55 432.23,461.45"/>
    </edge>
    <edge id="-372" from="371" to="292" priority="-1">
        <lane id="-372_0" index="0" allow="pedestrian" speed="13.89" length="60.90" width="2.00" shape="482.23,410.21 435.73,449.54"/>
        <lane id="-372_1" index="1" disallow="pedestrian" speed="13.89" length="60.90" shape="480.55,408.23 434.05,447.56"/>
        <lane id="-372_2" index="2" disallow="pedestrian" speed="13.89" length="60.90" shape="478.48,405.78 431.99,445.11"/>
    </edge>
    <edge id="-375" from="374" to="294" priority="-1">
        <lane id="-375_0" index="0" allow="pedestrian" speed="13.89" length="116.85" width="2.00" shape="138.14,413.99 74.16,316.21"/>
        <lane id="-375_1" index="1" disallow="pedestrian" speed="13.89" length="116.85" shape="140.32,412.56 76.34,314.78"/>
    </edge>
    <edge id="-379" from="378" to="294" priority="-1">
        <lane id="-379_0" index="0" allow="pedestrian" speed="13.89" length="69.20" width="2.00" shape="16.13,250.15 67.82,296.16"/>
        <lane id="-379_1" index="1" disallow="pedestrian" speed="13.89" length="69.20" shape="14.40,252.09 66.10,298.10"/>
    </edge>
    <edge id="-381" from="380" to="294" priority="-1">
        <lane id="-381_0" index="0" allow="pedestrian" speed="13.89" length="66.82" width="2.00" shape="21.99,363.77 60.82,309.39"/>
        <lane id="-381_1" index="1" disallow="pedestrian" speed="13.89" length="66.82" shape="24.10,365.28 62.93,310.90"/>
        <lane id="-381_2" index="2" disallow="pedestrian" speed="13.89" length="66.82" shape="26.71,367.14 65.54,312.76"/>
    </edge>
    <edge id="-387" from="386" to="331" priority="-1">
        <lane id="-387_0" index="0" allow="pedestrian" speed="13.89" length="120.83" width="2.00" shape="597.69,783.12 603.14,662.41"/>
        <lane id="-387_1" index="1" disallow="pedestrian" speed="13.89" length="120.83" shape="600.29,783.24 605.73,662.53"/>
        <lane id="-387_2" index="2" disallow="pedestrian" speed="13.89" length="120.83" shape="603.49,783.38 608.93,662.67"/>
    </edge>
    <edge id="-389" from="388" to="331" priority="-1">
        <lane id="-389_0" index="0" allow="pedestrian" speed="13.89" length="67.06" width="2.00" shape="615.93,576.02 617.93,643.05"/>
        <lane id="-389_1" index="1" disallow="pedestrian" speed="13.89" length="67.06" shape="613.33,576.10 615.33,643.13"/>
        <lane id="-389_2" index="2" disallow="pedestrian" speed="13.89" length="67.06" shape="610.13,576.19 612.13,643.23"/>
    </edge>
    <edge id="-396" from="395" to="343" priority="-1">
        <lane id="-396_0" index="0" allow="pedestrian" speed="13.89" length="122.50" width="2.00" shape="471.82,831.28 440.71,712.79"/>
        <lane id="-396_1" index="1" disallow="pedestrian" speed="13.89" length="122.50" shape="474.33,830.62 443.22,712.13"/>
    </edge>
    <edge id="-438" from="437" to="343" priority="-1">
        <lane id="-438_0" index="0" allow="pedestrian" speed="13.89" length="83.25" width="2.00" shape="535.29,711.21 452.11,707.59"/>
        <lane id="-438_1" index="1" disallow="pedestrian" speed="13.89" length="83.25" shape="535.40,708.62 452.23,705.00"/>
        <lane id="-438_2" index="2" disallow="pedestrian" speed="13.89" length="83.25" shape="535.54,705.42 452.36,701.80"/>
    </edge>
    <edge id="-46" from="45" to="4" priority="-1">
        <lane id="-46_0" index="0" allow="pedestrian" speed="13.89" length="98.99" width="2.00" shape="221.52,479.01 230.92,380.47"/>
        <lane id="-46_1" index="1" disallow="pedestrian" speed="13.89" length="98.99" shape="224.11,479.26 233.51,380.71"/>
        <lane id="-46_2" index="2" disallow="pedestrian" speed="13.89" length="98.99" shape="227.30,479.56 236.70,381.02"/>
    </edge>
    <edge id="-5" from="4" to="1" priority="-1">
        <lane id="-5_0" index="0" allow="pedestrian" speed="13.89" length="86.31" width="2.00" shape="238.98,366.22 285.98,293.83"/>
        <lane id="-5_1" index="1" disallow="pedestrian" speed="13.89" length="86.31" shape="241.16,367.64 288.16,295.24"/>
    </edge>
    <edge id="-52" from="51" to="45" priority="-1">
        <lane id="-52_0" index="0" allow="pedestrian" speed="13.89" length="77.85" width="2.00" shape="174.81,555.61 214.87,488.87"/>
        <lane id="-52_1" index="1" disallow="pedestrian" speed="13.89" length="77.85" shape="177.03,556.95 217.10,490.20"/>
        <lane id="-52_2" index="2" disallow="pedestrian" speed="13.89" length="77.85" shape="179.78,558.60 219.85,491.85"/>
    </edge>
    <edge id="-544" from="543" to="349" priority="-1">
        <lane id="-544_0" index="0" allow="pedestrian" speed="13.89" length="81.87" width="2.00" shape="401.78,840.53 452.85,776.55"/>
        <lane id="-544_1" index="1" disallow="pedestrian" speed="13.89" length="81.87" shape="403.81,842.15 454.89,778.17"/>
    </edge>
    <edge id="-62" from="61" to="45" priority="-1">
        <lane id="-62_0" index="0" allow="pedestrian" speed="13.89" length="84.27" width="2.00" shape="280.13,565.11 231.42,496.34"/>
        <lane id="-62_1" index="1" disallow="pedestrian" speed="13.89" length="84.27" shape="282.25,563.60 233.54,494.83"/>
        <lane id="-62_2" index="2" disallow="pedestrian" speed="13.89" length="84.27" shape="284.86,561.75 236.16,492.98"/>
    </edge>
    <edge id="-652" from="371" to="284" priority="-1">
        <lane id="-652_0" index="0" allow="pedestrian" speed="13.89" length="64.35" width="2.00" shape="475.41,397.83 445.12,341.06"/>
        <lane id="-652_1" index="1" disallow="pedestrian" speed="13.89" length="64.35" shape="477.71,396.60 447.42,339.83"/>
    </edge>
    <edge id="-669" from="668" to="345" priority="-1">
        <lane id="-669_0" index="0" allow="pedestrian" speed="13.89" length="112.37" width="2.00" shape="197.91,822.43 232.09,715.39"/>
        <lane id="-669_1" index="1" disallow="pedestrian" speed="13.89" length="112.37" shape="200.39,823.22 234.56,716.18"/>
    </edge>
    <edge id="-677" from="676" to="345" priority="-1">
        <lane id="-677_0" index="0" allow="pedestrian" speed="13.89" length="121.40" width="2.00" shape="160.52,610.43 239.07,703.00"/>
        <lane id="-677_1" index="1" disallow="pedestrian" speed="13.89" length="121.40" shape="158.54,612.12 237.09,704.68"/>
        <lane id="-677_2" index="2" disallow="pedestrian" speed="13.89" length="121.40" shape="156.10,614.19 234.65,706.75"/>
    </edge>
    <edge id="-73" from="72" to="10" priority="-1">
        <lane id="-73_0" index="0" allow="pedestrian" speed="13.89" length="90.42" width="2.00" shape="429.33,118.97 388.79,199.79"/>
        <lane id="-73_1" index="1" disallow="pedestrian" speed="13.89" length="90.42" shape="427.01,117.80 386.47,198.62"/>
        <lane id="-73_2" index="2" disallow="pedestrian" speed="13.89" length="90.42" shape="424.15,116.37 383.61,197.19"/>
    </edge>
    <edge id="-802" from="801" to="668" priority="-1">
        <lane id="-802_0" index="0" allow="pedestrian" speed="13.89" length="64.54" width="2.00" shape="249.80,884.17 200.33,842.73"/>
        <lane id="-802_1" index="1" disallow="pedestrian" speed="13.89" length="64.54" shape="251.47,882.17 202.00,840.74"/>
        <lane id="-802_2" index="2" disallow="pedestrian" speed="13.89" length="64.54" shape="253.53,879.72 204.05,838.28"/>
    </edge>
    <edge id="-806" from="805" to="668" priority="-1">
        <lane id="-806_0" index="0" allow="pedestrian" speed="13.89" length="106.50" width="2.00" shape="89.40,886.25 181.92,833.49"/>
        <lane id="-806_1" index="1" disallow="pedestrian" speed="13.89" length="106.50" shape="90.69,888.51 183.21,835.75"/>
        <lane id="-806_2" index="2" disallow="pedestrian" speed="13.89" length="106.50" shape="92.28,891.29 184.80,838.53"/>
    </edge>
    <edge id="-83" from="82" to="72" priority="-1">
        <lane id="-83_0" index="0" allow="pedestrian" speed="13.89" length="98.94" width="2.00" shape="453.79,1.33 436.02,98.66"/>
        <lane id="-83_1" index="1" disallow="pedestrian" speed="13.89" length="98.94" shape="451.23,0.86 433.46,98.19"/>
        <lane id="-83_2" index="2" disallow="pedestrian" speed="13.89" length="98.94" shape="448.08,0.29 430.31,97.62"/>
    </edge>
    <edge id="-85" from="84" to="72" priority="-1">
        <lane id="-85_0" index="0" allow="pedestrian" speed="13.89" length="77.70" width="2.00" shape="513.78,125.41 436.65,115.93"/>
        <lane id="-85_1" index="1" disallow="pedestrian" speed="13.89" length="77.70" shape="514.09,122.83 436.97,113.35"/>
        <lane id="-85_2" index="2" disallow="pedestrian" speed="13.89" length="77.70" shape="514.48,119.66 437.36,110.18"/>
    </edge>
    <edge id="-850" from="849" to="668" priority="-1">
        <lane id="-850_0" index="0" allow="pedestrian" speed="13.89" length="115.04" width="2.00" shape="92.34,756.74 188.42,820.01"/>
        <lane id="-850_1" index="1" disallow="pedestrian" speed="13.89" length="115.04" shape="90.91,758.91 186.99,822.18"/>
    </edge>
    <edge id="-953" from="801" to="543" priority="-1">
        <lane id="-953_0" index="0" allow="pedestrian" speed="13.89" length="118.88" width="2.00" shape="267.81,877.88 383.82,851.88"/>
        <lane id="-953_1" index="1" disallow="pedestrian" speed="13.89" length="118.88" shape="268.38,880.42 384.39,854.41"/>
    </edge>
    <edge id="-959" from="958" to="543" priority="-1">
        <lane id="-959_0" index="0" allow="pedestrian" speed="13.89" length="100.38" width="2.00" shape="459.89,942.65 399.05,862.81"/>
        <lane id="-959_1" index="1" disallow="pedestrian" speed="13.89" length="100.38" shape="461.95,941.08 401.11,861.23"/>
    </edge>
    <edge id="-989" from="988" to="543" priority="-1">
        <lane id="-989_0" index="0" allow="pedestrian" speed="13.89" length="81.64" width="2.00" shape="355.73,770.34 397.86,840.27"/>
        <lane id="-989_1" index="1" disallow="pedestrian" speed="13.89" length="81.64" shape="353.50,771.68 395.63,841.61"/>
        <lane id="-989_2" index="2" disallow="pedestrian" speed="13.89" length="81.64" shape="350.76,773.33 392.89,843.26"/>
    </edge>
    <edge id="1024" from="2" to="1023" priority="-1">
        <lane id="1024_0" index="0" allow="pedestrian" speed="13.89" length="117.58" width="2.00" shape="228.88,185.44 122.67,134.99"/>
        <lane id="1024_1" index="1" disallow="pedestrian" speed="13.89" length="117.58" shape="229.99,183.09 123.78,132.65"/>
    </edge>
    <edge id="1033" from="801" to="1032" priority="-1">
        <lane id="1033_0" index="0" allow="pedestrian" speed="13.89" length="111.87" width="2.00" shape="260.86,892.95 210.07,992.63"/>
        <lane id="1033_1" index="1" disallow="pedestrian" speed="13.89" length="111.87" shape="258.54,891.77 207.76,991.45"/>
    </edge>
    <edge id="107" from="72" to="106" priority="-1">
        <lane id="107_0" index="0" allow="pedestrian" speed="13.89" length="67.39" width="2.00" shape="417.11,110.29 350.23,101.99"/>
        <lane id="107_1" index="1" disallow="pedestrian" speed="13.89" length="67.39" shape="417.43,107.71 350.55,99.41"/>
    </edge>
    <edge id="11" from="1" to="10" priority="-1">
        <lane id="11_0" index="0" allow="pedestrian" speed="13.89" length="102.96" width="2.00" shape="298.98,272.22 373.53,201.20"/>
        <lane id="11_1" index="1" disallow="pedestrian" speed="13.89" length="102.96" shape="300.78,274.10 375.32,203.08"/>
        <lane id="11_2" index="2" disallow="pedestrian" speed="13.89" length="102.96" shape="302.99,276.42 377.53,205.40"/>
    </edge>
    <edge id="1154" from="676" to="1153" priority="-1">
        <lane id="1154_0" index="0" allow="pedestrian" speed="13.89" length="112.37" width="2.00" shape="142.01,608.88 131.76,496.97"/>
        <lane id="1154_1" index="1" disallow="pedestrian" speed="13.89" length="112.37" shape="144.60,608.64 134.35,496.74"/>
        <lane id="1154_2" index="2" disallow="pedestrian" speed="13.89" length="112.37" shape="147.78,608.35 137.54,496.44"/>
    </edge>
    <edge id="1156" from="676" to="1155" priority="-1">
        <lane id="1156_0" index="0" allow="pedestrian" speed="13.89" length="99.38" width="2.00" shape="147.41,618.29 86.68,696.96"/>
        <lane id="1156_1" index="1" disallow="pedestrian" speed="13.89" length="99.38" shape="145.35,616.70 84.63,695.37"/>
    </edge>
    <edge id="1160" from="958" to="1159" priority="-1">
        <lane id="1160_0" index="0" allow="pedestrian" speed="13.89" length="110.46" width="2.00" shape="482.30,949.33 565.93,1021.51"/>
        <lane id="1160_1" index="1" disallow="pedestrian" speed="13.89" length="110.46" shape="480.61,951.30 564.23,1023.48"/>
        <lane id="1160_2" index="2" disallow="pedestrian" speed="13.89" length="110.46" shape="478.51,953.72 562.14,1025.90"/>
    </edge>
    <edge id="1180" from="958" to="1179" priority="-1">
        <lane id="1180_0" index="0" allow="pedestrian" speed="13.89" length="78.74" width="2.00" shape="477.83,935.03 548.92,901.16"/>
        <lane id="1180_1" index="1" disallow="pedestrian" speed="13.89" length="78.74" shape="478.95,937.38 550.04,903.51"/>
        <lane id="1180_2" index="2" disallow="pedestrian" speed="13.89" length="78.74" shape="480.32,940.27 551.41,906.40"/>
    </edge>
    <edge id="1184" from="958" to="1183" priority="-1">
        <lane id="1184_0" index="0" allow="pedestrian" speed="13.89" length="98.87" width="2.00" shape="470.04,958.10 409.77,1036.49"/>
        <lane id="1184_1" index="1" disallow="pedestrian" speed="13.89" length="98.87" shape="467.98,956.52 407.71,1034.90"/>
        <lane id="1184_2" index="2" disallow="pedestrian" speed="13.89" length="98.87" shape="465.44,954.57 405.18,1032.95"/>
    </edge>
    <edge id="1294" from="371" to="1293" priority="-1">
        <lane id="1294_0" index="0" allow="pedestrian" speed="13.89" length="121.71" width="2.00" shape="489.33,394.54 606.97,363.32"/>
        <lane id="1294_1" index="1" disallow="pedestrian" speed="13.89" length="121.71" shape="490.00,397.05 607.64,365.83"/>
    </edge>
    <edge id="13" from="1" to="12" priority="-1">
        <lane id="13_0" index="0" allow="pedestrian" speed="13.89" length="92.54" width="2.00" shape="309.12,293.45 361.99,369.40"/>
        <lane id="13_1" index="1" disallow="pedestrian" speed="13.89" length="92.54" shape="306.98,294.94 359.86,370.88"/>
    </edge>
    <edge id="1312" from="326" to="1311" priority="-1">
        <lane id="1312_0" index="0" allow="pedestrian" speed="13.89" length="83.53" width="2.00" shape="122.81,146.82 49.91,187.60"/>
        <lane id="1312_1" index="1" disallow="pedestrian" speed="13.89" length="83.53" shape="121.54,144.55 48.64,185.33"/>
        <lane id="1312_2" index="2" disallow="pedestrian" speed="13.89" length="83.53" shape="119.98,141.76 47.08,182.54"/>
    </edge>
    <edge id="1523" from="1032" to="1522" priority="-1">
        <lane id="1523_0" index="0" allow="pedestrian" speed="13.89" length="125.49" width="2.00" shape="203.71,1004.23 93.58,1064.37"/>
        <lane id="1523_1" index="1" disallow="pedestrian" speed="13.89" length="125.49" shape="202.46,1001.95 92.33,1062.09"/>
        <lane id="1523_2" index="2" disallow="pedestrian" speed="13.89" length="125.49" shape="200.93,999.14 90.80,1059.28"/>
    </edge>
    <edge id="1527" from="1032" to="1526" priority="-1">
        <lane id="1527_0" index="0" allow="pedestrian" speed="13.89" length="54.89" width="2.00" shape="212.96,997.93 255.26,1032.92"/>
        <lane id="1527_1" index="1" disallow="pedestrian" speed="13.89" length="54.89" shape="211.31,999.93 253.61,1034.92"/>
    </edge>
    <edge id="1631" from="1153" to="374" priority="-1">
        <lane id="1631_0" index="0" allow="pedestrian" speed="13.89" length="61.58" width="2.00" shape="134.85,478.79 139.02,417.35"/>
        <lane id="1631_1" index="1" disallow="pedestrian" speed="13.89" length="61.58" shape="137.45,478.96 141.61,417.53"/>
    </edge>
    <edge id="1635" from="1153" to="1634" priority="-1">
        <lane id="1635_0" index="0" allow="pedestrian" speed="13.89" length="109.59" width="2.00" shape="128.44,494.43 20.50,513.38"/>
        <lane id="1635_1" index="1" disallow="pedestrian" speed="13.89" length="109.59" shape="127.99,491.87 20.05,510.82"/>
    </edge>
    <edge id="1739" from="1179" to="386" priority="-1">
        <lane id="1739_0" index="0" allow="pedestrian" speed="13.89" length="116.34" width="2.00" shape="551.34,898.61 595.90,791.15"/>
        <lane id="1739_1" index="1" disallow="pedestrian" speed="13.89" length="116.34" shape="553.74,899.61 598.31,792.14"/>
    </edge>
    <edge id="1741" from="1183" to="1526" priority="-1">
        <lane id="1741_0" index="0" allow="pedestrian" speed="13.89" length="130.46" width="2.00" shape="388.79,1050.74 258.34,1048.92"/>
        <lane id="1741_1" index="1" disallow="pedestrian" speed="13.89" length="130.46" shape="388.82,1048.14 258.37,1046.32"/>
        <lane id="1741_2" index="2" disallow="pedestrian" speed="13.89" length="130.46" shape="388.87,1044.94 258.42,1043.12"/>
    </edge>
    <edge id="1757" from="1183" to="1756" priority="-1">
        <lane id="1757_0" index="0" allow="pedestrian" speed="13.89" length="92.21" width="2.00" shape="411.01,1040.18 499.84,1064.93"/>
        <lane id="1757_1" index="1" disallow="pedestrian" speed="13.89" length="92.21" shape="410.31,1042.68 499.14,1067.44"/>
        <lane id="1757_2" index="2" disallow="pedestrian" speed="13.89" length="92.21" shape="409.45,1045.77 498.28,1070.52"/>
    </edge>
    <edge id="1851" from="61" to="1850" priority="-1">
        <lane id="1851_0" index="0" allow="pedestrian" speed="13.89" length="95.69" width="2.00" shape="293.86,557.29 338.93,472.88"/>
        <lane id="1851_1" index="1" disallow="pedestrian" speed="13.89" length="95.69" shape="296.15,558.52 341.22,474.11"/>
    </edge>
    <edge id="1962" from="1293" to="1961" priority="-1">
        <lane id="1962_0" index="0" allow="pedestrian" speed="13.89" length="78.90" width="2.00" shape="612.73,353.81 640.50,279.95"/>
        <lane id="1962_1" index="1" disallow="pedestrian" speed="13.89" length="78.90" shape="615.17,354.72 642.93,280.87"/>
    </edge>
    <edge id="1964" from="1293" to="1963" priority="-1">
        <lane id="1964_0" index="0" allow="pedestrian" speed="13.89" length="113.15" width="2.00" shape="625.89,360.96 738.72,352.43"/>
        <lane id="1964_1" index="1" disallow="pedestrian" speed="13.89" length="113.15" shape="626.09,363.55 738.92,355.02"/>
    </edge>
    <edge id="1965" from="292" to="1850" priority="-1">
        <lane id="1965_0" index="0" allow="pedestrian" speed="13.89" length="66.25" width="2.00" shape="411.16,459.96 346.97,476.34"/>
        <lane id="1965_1" index="1" disallow="pedestrian" speed="13.89" length="66.25" shape="410.52,457.45 346.33,473.82"/>
    </edge>
    <edge id="1969" from="1311" to="378" priority="-1">
        <lane id="1969_0" index="0" allow="pedestrian" speed="13.89" length="60.40" width="2.00" shape="40.91,194.03 15.88,248.99"/>
        <lane id="1969_1" index="1" disallow="pedestrian" speed="13.89" length="60.40" shape="38.54,192.95 13.52,247.91"/>
    </edge>
    <edge id="1973" from="1311" to="1972" priority="-1">
        <lane id="1973_0" index="0" allow="pedestrian" speed="13.89" length="64.57" width="2.00" shape="31.87,178.36 -3.51,124.34"/>
        <lane id="1973_1" index="1" disallow="pedestrian" speed="13.89" length="64.57" shape="34.05,176.93 -1.34,122.92"/>
    </edge>
    <edge id="211" from="2" to="106" priority="-1">
        <lane id="211_0" index="0" allow="pedestrian" speed="13.89" length="129.87" width="2.00" shape="238.46,176.11 337.21,91.76"/>
        <lane id="211_1" index="1" disallow="pedestrian" speed="13.89" length="129.87" shape="240.15,178.08 338.90,93.73"/>
        <lane id="211_2" index="2" disallow="pedestrian" speed="13.89" length="129.87" shape="242.23,180.52 340.98,96.17"/>
    </edge>
    <edge id="224" from="61" to="223" priority="-1">
        <lane id="224_0" index="0" allow="pedestrian" speed="13.89" length="117.09" width="2.00" shape="288.82,579.15 209.24,665.03"/>
        <lane id="224_1" index="1" disallow="pedestrian" speed="13.89" length="117.09" shape="286.91,577.38 207.33,663.27"/>
    </edge>
    <edge id="230" from="61" to="229" priority="-1">
        <lane id="230_0" index="0" allow="pedestrian" speed="13.89" length="75.72" width="2.00" shape="302.79,565.07 374.61,589.05"/>
        <lane id="230_1" index="1" disallow="pedestrian" speed="13.89" length="75.72" shape="301.96,567.53 373.79,591.52"/>
        <lane id="230_2" index="2" disallow="pedestrian" speed="13.89" length="75.72" shape="300.95,570.57 372.77,594.55"/>
    </edge>
    <edge id="243" from="2" to="242" priority="-1">
        <lane id="243_0" index="0" allow="pedestrian" speed="13.89" length="79.68" width="2.00" shape="237.57,197.88 183.86,256.73"/>
        <lane id="243_1" index="1" disallow="pedestrian" speed="13.89" length="79.68" shape="235.65,196.13 181.94,254.98"/>
        <lane id="243_2" index="2" disallow="pedestrian" speed="13.89" length="79.68" shape="233.28,193.97 179.57,252.82"/>
    </edge>
    <edge id="250" from="229" to="249" priority="-1">
        <lane id="250_0" index="0" allow="pedestrian" speed="13.89" length="89.14" width="2.00" shape="385.10,590.68 474.23,592.65"/>
        <lane id="250_1" index="1" disallow="pedestrian" speed="13.89" length="89.14" shape="385.05,593.28 474.17,595.25"/>
        <lane id="250_2" index="2" disallow="pedestrian" speed="13.89" length="89.14" shape="384.98,596.48 474.10,598.45"/>
    </edge>
    <edge id="256" from="229" to="255" priority="-1">
        <lane id="256_0" index="0" allow="pedestrian" speed="13.89" length="74.55" width="2.00" shape="381.72,608.39 379.73,682.91"/>
        <lane id="256_1" index="1" disallow="pedestrian" speed="13.89" length="74.55" shape="379.12,608.32 377.13,682.84"/>
    </edge>
    <edge id="275" from="4" to="274" priority="-1">
        <lane id="275_0" index="0" allow="pedestrian" speed="13.89" length="91.90" width="2.00" shape="229.08,377.02 148.15,333.47"/>
        <lane id="275_1" index="1" disallow="pedestrian" speed="13.89" length="91.90" shape="230.31,374.73 149.39,331.18"/>
        <lane id="275_2" index="2" disallow="pedestrian" speed="13.89" length="91.90" shape="231.83,371.91 150.90,328.36"/>
    </edge>
    <edge id="285" from="12" to="284" priority="-1">
        <lane id="285_0" index="0" allow="pedestrian" speed="13.89" length="77.40" width="2.00" shape="370.43,368.02 438.13,330.51"/>
        <lane id="285_1" index="1" disallow="pedestrian" speed="13.89" length="77.40" shape="371.69,370.30 439.39,332.78"/>
        <lane id="285_2" index="2" disallow="pedestrian" speed="13.89" length="77.40" shape="373.24,373.10 440.94,335.58"/>
    </edge>
    <edge id="293" from="12" to="292" priority="-1">
        <lane id="293_0" index="0" allow="pedestrian" speed="13.89" length="73.84" width="2.00" shape="375.20,382.21 419.64,441.18"/>
        <lane id="293_1" index="1" disallow="pedestrian" speed="13.89" length="73.84" shape="373.12,383.78 417.56,442.75"/>
        <lane id="293_2" index="2" disallow="pedestrian" speed="13.89" length="73.84" shape="370.56,385.70 415.00,444.67"/>
    </edge>
    <edge id="295" from="242" to="294" priority="-1">
        <lane id="295_0" index="0" allow="pedestrian" speed="13.89" length="87.78" width="2.00" shape="163.91,267.77 84.37,304.92"/>
        <lane id="295_1" index="1" disallow="pedestrian" speed="13.89" length="87.78" shape="162.81,265.41 83.27,302.57"/>
    </edge>
    <edge id="3" from="1" to="2" priority="-1">
        <lane id="3_0" index="0" allow="pedestrian" speed="13.89" length="90.38" width="2.00" shape="287.75,275.96 241.54,198.28"/>
        <lane id="3_1" index="1" disallow="pedestrian" speed="13.89" length="90.38" shape="289.98,274.63 243.77,196.96"/>
    </edge>
    <edge id="327" from="242" to="326" priority="-1">
        <lane id="327_0" index="0" allow="pedestrian" speed="13.89" length="108.89" width="2.00" shape="160.61,251.75 126.62,148.31"/>
        <lane id="327_1" index="1" disallow="pedestrian" speed="13.89" length="108.89" shape="163.08,250.94 129.09,147.49"/>
        <lane id="327_2" index="2" disallow="pedestrian" speed="13.89" length="108.89" shape="166.12,249.94 132.13,146.50"/>
    </edge>
    <edge id="332" from="249" to="331" priority="-1">
        <lane id="332_0" index="0" allow="pedestrian" speed="13.89" length="116.20" width="2.00" shape="493.40,599.30 599.96,645.64"/>
        <lane id="332_1" index="1" disallow="pedestrian" speed="13.89" length="116.20" shape="492.36,601.69 598.92,648.03"/>
    </edge>
    <edge id="340" from="249" to="339" priority="-1">
        <lane id="340_0" index="0" allow="pedestrian" speed="13.89" length="93.62" width="2.00" shape="482.21,589.94 493.94,497.05"/>
        <lane id="340_1" index="1" disallow="pedestrian" speed="13.89" length="93.62" shape="484.79,590.26 496.52,497.38"/>
    </edge>
    <edge id="344" from="249" to="343" priority="-1">
        <lane id="344_0" index="0" allow="pedestrian" speed="13.89" length="82.30" width="2.00" shape="483.69,614.09 450.69,689.49"/>
        <lane id="344_1" index="1" disallow="pedestrian" speed="13.89" length="82.30" shape="481.30,613.05 448.30,688.45"/>
    </edge>
    <edge id="346" from="255" to="345" priority="-1">
        <lane id="346_0" index="0" allow="pedestrian" speed="13.89" length="125.80" width="2.00" shape="370.67,696.85 246.25,715.42"/>
        <lane id="346_1" index="1" disallow="pedestrian" speed="13.89" length="125.80" shape="370.29,694.27 245.87,712.85"/>
    </edge>
    <edge id="350" from="255" to="349" priority="-1">
        <lane id="350_0" index="0" allow="pedestrian" speed="13.89" length="109.58" width="2.00" shape="383.43,689.58 460.98,767.01"/>
        <lane id="350_1" index="1" disallow="pedestrian" speed="13.89" length="109.58" shape="381.60,691.42 459.14,768.85"/>
        <lane id="350_2" index="2" disallow="pedestrian" speed="13.89" length="109.58" shape="379.33,693.69 456.88,771.11"/>
    </edge>
    <edge id="358" from="292" to="339" priority="-1">
        <lane id="358_0" index="0" allow="pedestrian" speed="13.89" length="68.15" width="2.00" shape="436.20,453.38 497.35,483.47"/>
        <lane id="358_1" index="1" disallow="pedestrian" speed="13.89" length="68.15" shape="435.05,455.71 496.21,485.80"/>
        <lane id="358_2" index="2" disallow="pedestrian" speed="13.89" length="68.15" shape="433.64,458.58 494.79,488.67"/>
    </edge>
    <edge id="372" from="292" to="371" priority="-1">
        <lane id="372_0" index="0" allow="pedestrian" speed="13.89" length="60.90" width="2.00" shape="428.24,440.69 474.74,401.35"/>
        <lane id="372_1" index="1" disallow="pedestrian" speed="13.89" length="60.90" shape="429.92,442.67 476.41,403.34"/>
    </edge>
    <edge id="375" from="294" to="374" priority="-1">
        <lane id="375_0" index="0" allow="pedestrian" speed="13.89" length="116.85" width="2.00" shape="83.87,309.86 147.85,407.63"/>
        <lane id="375_1" index="1" disallow="pedestrian" speed="13.89" length="116.85" shape="81.70,311.28 145.67,409.06"/>
        <lane id="375_2" index="2" disallow="pedestrian" speed="13.89" length="116.85" shape="79.02,313.03 142.99,410.81"/>
    </edge>
    <edge id="379" from="294" to="378" priority="-1">
        <lane id="379_0" index="0" allow="pedestrian" speed="13.89" length="69.20" width="2.00" shape="62.24,302.43 10.54,256.43"/>
        <lane id="379_1" index="1" disallow="pedestrian" speed="13.89" length="69.20" shape="63.97,300.49 12.27,254.48"/>
    </edge>
    <edge id="381" from="294" to="380" priority="-1">
        <lane id="381_0" index="0" allow="pedestrian" speed="13.89" length="66.82" width="2.00" shape="70.26,316.13 31.43,370.51"/>
        <lane id="381_1" index="1" disallow="pedestrian" speed="13.89" length="66.82" shape="68.14,314.62 29.31,369.00"/>
    </edge>
    <edge id="387" from="331" to="386" priority="-1">
        <lane id="387_0" index="0" allow="pedestrian" speed="13.89" length="120.83" width="2.00" shape="614.73,662.93 609.28,783.64"/>
        <lane id="387_1" index="1" disallow="pedestrian" speed="13.89" length="120.83" shape="612.13,662.82 606.68,783.53"/>
    </edge>
    <edge id="389" from="331" to="388" priority="-1">
        <lane id="389_0" index="0" allow="pedestrian" speed="13.89" length="67.06" width="2.00" shape="603.13,643.49 601.13,576.46"/>
        <lane id="389_1" index="1" disallow="pedestrian" speed="13.89" length="67.06" shape="605.73,643.42 603.73,576.38"/>
        <lane id="389_2" index="2" disallow="pedestrian" speed="13.89" length="67.06" shape="608.93,643.32 606.93,576.29"/>
    </edge>
    <edge id="396" from="343" to="395" priority="-1">
        <lane id="396_0" index="0" allow="pedestrian" speed="13.89" length="122.50" width="2.00" shape="448.83,710.66 479.94,829.14"/>
        <lane id="396_1" index="1" disallow="pedestrian" speed="13.89" length="122.50" shape="446.32,711.32 477.43,829.80"/>
    </edge>
    <edge id="438" from="343" to="437" priority="-1">
        <lane id="438_0" index="0" allow="pedestrian" speed="13.89" length="83.25" width="2.00" shape="452.76,692.81 535.93,696.43"/>
        <lane id="438_1" index="1" disallow="pedestrian" speed="13.89" length="83.25" shape="452.64,695.41 535.82,699.02"/>
        <lane id="438_2" index="2" disallow="pedestrian" speed="13.89" length="83.25" shape="452.50,698.60 535.68,702.22"/>
    </edge>
    <edge id="46" from="4" to="45" priority="-1">
        <lane id="46_0" index="0" allow="pedestrian" speed="13.89" length="98.99" width="2.00" shape="245.66,381.87 236.26,480.41"/>
        <lane id="46_1" index="1" disallow="pedestrian" speed="13.89" length="98.99" shape="243.07,381.62 233.67,480.17"/>
        <lane id="46_2" index="2" disallow="pedestrian" speed="13.89" length="98.99" shape="239.88,381.32 230.48,479.86"/>
    </edge>
    <edge id="5" from="1" to="4" priority="-1">
        <lane id="5_0" index="0" allow="pedestrian" speed="13.89" length="86.31" width="2.00" shape="295.71,300.14 248.71,372.54"/>
        <lane id="5_1" index="1" disallow="pedestrian" speed="13.89" length="86.31" shape="293.53,298.73 246.53,371.12"/>
        <lane id="5_2" index="2" disallow="pedestrian" speed="13.89" length="86.31" shape="290.84,296.99 243.85,369.38"/>
    </edge>
    <edge id="52" from="45" to="51" priority="-1">
        <lane id="52_0" index="0" allow="pedestrian" speed="13.89" length="77.85" width="2.00" shape="227.56,496.48 187.49,563.23"/>
        <lane id="52_1" index="1" disallow="pedestrian" speed="13.89" length="77.85" shape="225.33,495.14 185.27,561.89"/>
        <lane id="52_2" index="2" disallow="pedestrian" speed="13.89" length="77.85" shape="222.59,493.50 182.52,560.24"/>
    </edge>
    <edge id="544" from="349" to="543" priority="-1">
        <lane id="544_0" index="0" allow="pedestrian" speed="13.89" length="81.87" width="2.00" shape="461.92,783.78 410.84,847.77"/>
        <lane id="544_1" index="1" disallow="pedestrian" speed="13.89" length="81.87" shape="459.89,782.16 408.81,846.14"/>
        <lane id="544_2" index="2" disallow="pedestrian" speed="13.89" length="81.87" shape="457.39,780.16 406.31,844.15"/>
    </edge>
    <edge id="62" from="45" to="61" priority="-1">
        <lane id="62_0" index="0" allow="pedestrian" speed="13.89" length="84.27" width="2.00" shape="240.89,489.63 289.60,558.40"/>
        <lane id="62_1" index="1" disallow="pedestrian" speed="13.89" length="84.27" shape="238.77,491.14 287.47,559.90"/>
    </edge>
    <edge id="652" from="284" to="371" priority="-1">
        <lane id="652_0" index="0" allow="pedestrian" speed="13.89" length="64.35" width="2.00" shape="455.36,335.60 485.65,392.37"/>
        <lane id="652_1" index="1" disallow="pedestrian" speed="13.89" length="64.35" shape="453.06,336.82 483.35,393.59"/>
        <lane id="652_2" index="2" disallow="pedestrian" speed="13.89" length="64.35" shape="450.24,338.33 480.53,395.10"/>
    </edge>
    <edge id="669" from="345" to="668" priority="-1">
        <lane id="669_0" index="0" allow="pedestrian" speed="13.89" length="112.37" width="2.00" shape="243.14,718.92 208.96,825.96"/>
        <lane id="669_1" index="1" disallow="pedestrian" speed="13.89" length="112.37" shape="240.66,718.13 206.49,825.17"/>
        <lane id="669_2" index="2" disallow="pedestrian" speed="13.89" length="112.37" shape="237.61,717.15 203.44,824.20"/>
    </edge>
    <edge id="677" from="345" to="676" priority="-1">
        <lane id="677_0" index="0" allow="pedestrian" speed="13.89" length="121.40" width="2.00" shape="230.22,710.50 151.68,617.94"/>
        <lane id="677_1" index="1" disallow="pedestrian" speed="13.89" length="121.40" shape="232.21,708.82 153.66,616.26"/>
    </edge>
    <edge id="73" from="10" to="72" priority="-1">
        <lane id="73_0" index="0" allow="pedestrian" speed="13.89" length="90.42" width="2.00" shape="378.42,194.59 418.97,113.77"/>
        <lane id="73_1" index="1" disallow="pedestrian" speed="13.89" length="90.42" shape="380.75,195.75 421.29,114.93"/>
    </edge>
    <edge id="802" from="668" to="801" priority="-1">
        <lane id="802_0" index="0" allow="pedestrian" speed="13.89" length="64.54" width="2.00" shape="209.83,831.38 259.30,872.82"/>
        <lane id="802_1" index="1" disallow="pedestrian" speed="13.89" length="64.54" shape="208.16,833.38 257.64,874.81"/>
        <lane id="802_2" index="2" disallow="pedestrian" speed="13.89" length="64.54" shape="206.10,835.83 255.58,877.27"/>
    </edge>
    <edge id="806" from="668" to="805" priority="-1">
        <lane id="806_0" index="0" allow="pedestrian" speed="13.89" length="106.50" width="2.00" shape="187.67,843.57 95.15,896.33"/>
        <lane id="806_1" index="1" disallow="pedestrian" speed="13.89" length="106.50" shape="186.38,841.31 93.86,894.07"/>
    </edge>
    <edge id="83" from="72" to="82" priority="-1">
        <lane id="83_0" index="0" allow="pedestrian" speed="13.89" length="98.94" width="2.00" shape="424.61,96.57 442.38,-0.75"/>
        <lane id="83_1" index="1" disallow="pedestrian" speed="13.89" length="98.94" shape="427.16,97.04 444.94,-0.29"/>
    </edge>
    <edge id="85" from="72" to="84" priority="-1">
        <lane id="85_0" index="0" allow="pedestrian" speed="13.89" length="77.70" width="2.00" shape="438.07,104.42 515.19,113.90"/>
        <lane id="85_1" index="1" disallow="pedestrian" speed="13.89" length="77.70" shape="437.75,107.00 514.88,116.48"/>
    </edge>
    <edge id="850" from="668" to="849" priority="-1">
        <lane id="850_0" index="0" allow="pedestrian" speed="13.89" length="115.04" width="2.00" shape="182.04,829.70 85.96,766.43"/>
        <lane id="850_1" index="1" disallow="pedestrian" speed="13.89" length="115.04" shape="183.47,827.53 87.39,764.26"/>
        <lane id="850_2" index="2" disallow="pedestrian" speed="13.89" length="115.04" shape="185.23,824.86 89.15,761.59"/>
    </edge>
    <edge id="953" from="543" to="801" priority="-1">
        <lane id="953_0" index="0" allow="pedestrian" speed="13.89" length="118.88" width="2.00" shape="386.36,863.19 270.35,889.20"/>
        <lane id="953_1" index="1" disallow="pedestrian" speed="13.89" length="118.88" shape="385.79,860.66 269.78,886.66"/>
        <lane id="953_2" index="2" disallow="pedestrian" speed="13.89" length="118.88" shape="385.09,857.53 269.08,883.54"/>
    </edge>
    <edge id="959" from="543" to="958" priority="-1">
        <lane id="959_0" index="0" allow="pedestrian" speed="13.89" length="100.38" width="2.00" shape="408.27,855.78 469.11,935.62"/>
        <lane id="959_1" index="1" disallow="pedestrian" speed="13.89" length="100.38" shape="406.20,857.35 467.04,937.20"/>
        <lane id="959_2" index="2" disallow="pedestrian" speed="13.89" length="100.38" shape="403.66,859.29 464.50,939.14"/>
    </edge>
    <edge id="989" from="543" to="988" priority="-1">
        <lane id="989_0" index="0" allow="pedestrian" speed="13.89" length="81.64" width="2.00" shape="385.18,847.91 343.05,777.98"/>
        <lane id="989_1" index="1" disallow="pedestrian" speed="13.89" length="81.64" shape="387.41,846.57 345.28,776.64"/>
        <lane id="989_2" index="2" disallow="pedestrian" speed="13.89" length="81.64" shape="390.15,844.92 348.02,774.99"/>
    </edge>

    <tlLogic id="1" type="static" programID="0" offset="0">
        <phase duration="33" state="gGgrrrrgGgrrrrrGrG"/>
        <phase duration="5"  state="gGgrrrrgGgrrrrrrrr"/>
        <phase duration="3"  state="yygrrrryygrrrrrrrr"/>
        <phase duration="6"  state="rrGrrrrrrGrrrrrrrr"/>
        <phase duration="3"  state="rryrrrrrryrrrrrrrr"/>
        <phase duration="32" state="rrrgGGgrrrgGGgGrGr"/>
        <phase duration="5"  state="rrrgGGgrrrgGGgrrrr"/>
        <phase duration="3"  state="rrryyyyrrryyyyrrrr"/>
    </tlLogic>
    <tlLogic id="1153" type="static" programID="0" offset="0">
        <phase duration="37" state="gGGgrrrrG"/>
        <phase duration="5"  state="gGGgrrrrr"/>
        <phase duration="3"  state="yyyyrrrrr"/>
        <phase duration="37" state="rrrrggGGr"/>
        <phase duration="5"  state="rrrrggrrr"/>
        <phase duration="3"  state="rrrryyrrr"/>
    </tlLogic>
    <tlLogic id="1183" type="static" programID="0" offset="0">
        <phase duration="37" state="GGgrrgGGrGr"/>
        <phase duration="5"  state="GGgrrgGGrrr"/>
        <phase duration="3"  state="yyyrryyyrrr"/>
        <phase duration="37" state="rrrggrrrGrG"/>
        <phase duration="5"  state="rrrggrrrrrr"/>
        <phase duration="3"  state="rrryyrrrrrr"/>
    </tlLogic>
    <tlLogic id="1293" type="static" programID="0" offset="0">
        <phase duration="37" state="GGgrrgGrGr"/>
        <phase duration="5"  state="GGgrrgGrrr"/>
        <phase duration="3"  state="yyyrryyrrr"/>
        <phase duration="37" state="rrrggrrGrG"/>
        <phase duration="5"  state="rrrggrrrrr"/>
        <phase duration="3"  state="rrryyrrrrr"/>
    </tlLogic>
    <tlLogic id="2" type="static" programID="0" offset="0">
        <phase duration="37" state="rrrgGGgrrrgGGgGrGr"/>
        <phase duration="5"  state="rrrgGGgrrrgGGgrrrr"/>
        <phase duration="3"  state="rrryyyyrrryyyyrrrr"/>
        <phase duration="37" state="gGgrrrrgGgrrrrrGrG"/>
        <phase duration="5"  state="gGgrrrrgGgrrrrrrrr"/>
        <phase duration="3"  state="yyyrrrryyyrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="229" type="static" programID="0" offset="0">
        <phase duration="37" state="gGGGgrrrrG"/>
        <phase duration="5"  state="gGGGgrrrrr"/>
        <phase duration="3"  state="yyyyyrrrrr"/>
        <phase duration="37" state="rrrrrggGGr"/>
        <phase duration="5"  state="rrrrrggrrr"/>
        <phase duration="3"  state="rrrrryyrrr"/>
    </tlLogic>
    <tlLogic id="249" type="static" programID="0" offset="0">
        <phase duration="33" state="gGGgrrrgGgrrrrGrG"/>
        <phase duration="5"  state="gGGgrrrgGgrrrrrrr"/>
        <phase duration="3"  state="yyygrrryygrrrrrrr"/>
        <phase duration="6"  state="rrrGrrrrrGrrrrrrr"/>
        <phase duration="3"  state="rrryrrrrryrrrrrrr"/>
        <phase duration="32" state="rrrrgGgrrrgGgGrGr"/>
        <phase duration="5"  state="rrrrgGgrrrgGgrrrr"/>
        <phase duration="3"  state="rrrryyyrrryyyrrrr"/>
    </tlLogic>
    <tlLogic id="292" type="static" programID="0" offset="0">
        <phase duration="28" state="rrrGGgrrrrgGgrrGr"/>
        <phase duration="5"  state="rrrGGgrrrrgGgrrrr"/>
        <phase duration="3"  state="rrryygrrrryygrrrr"/>
        <phase duration="6"  state="rrrrrGrrrrrrGrrrr"/>
        <phase duration="3"  state="rrrrryrrrrrryrrrr"/>
        <phase duration="27" state="GGgrrrgGGgrrrrGrr"/>
        <phase duration="5"  state="GGgrrrgGGgrrrrrrr"/>
        <phase duration="3"  state="yyyrrryyyyrrrrrrr"/>
        <phase duration="5"  state="rrrrrrrrrrrrrGGGG"/>
        <phase duration="5"  state="rrrrrrrrrrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="294" type="static" programID="0" offset="0">
        <phase duration="33" state="gGgrrrgGGgrrrrGrG"/>
        <phase duration="5"  state="gGgrrrgGGgrrrrrrr"/>
        <phase duration="3"  state="yyyrrryyyyrrrrrrr"/>
        <phase duration="32" state="rrrgGgrrrrgGgGrGr"/>
        <phase duration="5"  state="rrrgGgrrrrgGgrrrr"/>
        <phase duration="3"  state="rrryygrrrryygrrrr"/>
        <phase duration="6"  state="rrrrrGrrrrrrGrrrr"/>
        <phase duration="3"  state="rrrrryrrrrrryrrrr"/>
    </tlLogic>
    <tlLogic id="331" type="static" programID="0" offset="0">
        <phase duration="33" state="GgrrgGGrGr"/>
        <phase duration="5"  state="GgrrgGGrrr"/>
        <phase duration="3"  state="Ggrryyyrrr"/>
        <phase duration="6"  state="GGrrrrrrrr"/>
        <phase duration="3"  state="yyrrrrrrrr"/>
        <phase duration="32" state="rrggrrrGrG"/>
        <phase duration="5"  state="rrggrrrrrr"/>
        <phase duration="3"  state="rryyrrrrrr"/>
    </tlLogic>
    <tlLogic id="371" type="static" programID="0" offset="0">
        <phase duration="37" state="GGgrrgGrGr"/>
        <phase duration="5"  state="GGgrrgGrrr"/>
        <phase duration="3"  state="yyyrryyrrr"/>
        <phase duration="37" state="rrrggrrGrG"/>
        <phase duration="5"  state="rrrggrrrrr"/>
        <phase duration="3"  state="rrryyrrrrr"/>
    </tlLogic>
    <tlLogic id="4" type="static" programID="0" offset="0">
        <phase duration="37" state="GGgrrgGrGr"/>
        <phase duration="5"  state="GGgrrgGrrr"/>
        <phase duration="3"  state="yyyrryyrrr"/>
        <phase duration="37" state="rrrggrrGrG"/>
        <phase duration="5"  state="rrrggrrrrr"/>
        <phase duration="3"  state="rrryyrrrrr"/>
    </tlLogic>
    <tlLogic id="45" type="static" programID="0" offset="0">
        <phase duration="37" state="rrrGGGGGgrrr"/>
        <phase duration="3"  state="rrryyyyyyrrr"/>
        <phase duration="32" state="gGGrrrrrrrrG"/>
        <phase duration="5"  state="gGGrrrrrrrrr"/>
        <phase duration="3"  state="yyyrrrrrrrrr"/>
        <phase duration="5"  state="rrrrrrrrrGGG"/>
        <phase duration="5"  state="rrrrrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="543" type="static" programID="0" offset="0">
        <phase duration="37" state="gGGgrrrrgGGgrrrrGrG"/>
        <phase duration="5"  state="gGGgrrrrgGGgrrrrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrrrrr"/>
        <phase duration="37" state="rrrrgGGgrrrrgGgGrGr"/>
        <phase duration="5"  state="rrrrgGGgrrrrgGgrrrr"/>
        <phase duration="3"  state="rrrryyyyrrrryyyrrrr"/>
    </tlLogic>
    <tlLogic id="668" type="static" programID="0" offset="0">
        <phase duration="33" state="rrrrgGgrrrrgGgGrGr"/>
        <phase duration="5"  state="rrrrgGgrrrrgGgrrrr"/>
        <phase duration="3"  state="rrrryygrrrryygrrrr"/>
        <phase duration="6"  state="rrrrrrGrrrrrrGrrrr"/>
        <phase duration="3"  state="rrrrrryrrrrrryrrrr"/>
        <phase duration="32" state="gGGgrrrgGGgrrrrGrG"/>
        <phase duration="5"  state="gGGgrrrgGGgrrrrrrr"/>
        <phase duration="3"  state="yyyyrrryyyyrrrrrrr"/>
    </tlLogic>
    <tlLogic id="72" type="static" programID="0" offset="0">
        <phase duration="33" state="gGgrrrrgGgrrrrGrG"/>
        <phase duration="5"  state="gGgrrrrgGgrrrrrrr"/>
        <phase duration="3"  state="yygrrrryygrrrrrrr"/>
        <phase duration="6"  state="rrGrrrrrrGrrrrrrr"/>
        <phase duration="3"  state="rryrrrrrryrrrrrrr"/>
        <phase duration="32" state="rrrgGGgrrrgGgGrGr"/>
        <phase duration="5"  state="rrrgGGgrrrgGgrrrr"/>
        <phase duration="3"  state="rrryyyyrrryyyrrrr"/>
    </tlLogic>
    <tlLogic id="801" type="static" programID="0" offset="0">
        <phase duration="33" state="GgrrgGrGr"/>
        <phase duration="5"  state="GgrrgGrrr"/>
        <phase duration="3"  state="Ggrryyrrr"/>
        <phase duration="6"  state="GGrrrrrrr"/>
        <phase duration="3"  state="yyrrrrrrr"/>
        <phase duration="32" state="rrggrrGrG"/>
        <phase duration="5"  state="rrggrrrrr"/>
        <phase duration="3"  state="rryyrrrrr"/>
    </tlLogic>
    <tlLogic id="958" type="static" programID="0" offset="0">
        <phase duration="37" state="gGgrrrrgGGgrrrrrGrG"/>
        <phase duration="5"  state="gGgrrrrgGGgrrrrrrrr"/>
        <phase duration="3"  state="yyyrrrryyyyrrrrrrrr"/>
        <phase duration="37" state="rrrgGGgrrrrgGGgGrGr"/>
        <phase duration="5"  state="rrrgGGgrrrrgGGgrrrr"/>
        <phase duration="3"  state="rrryyyyrrrryyyyrrrr"/>
    </tlLogic>

    <junction id="1" type="traffic_light" x="297.39" y="283.96" incLanes="-13_0 -13_1 -13_2 -11_0 -11_1 -3_0 -3_1 -5_0 -5_1 :1_w1_0 :1_w2_0 :1_w3_0 :1_w0_0" intLanes=":1_14_0 :1_1_0 :1_15_0 :1_16_0 :1_4_0 :1_4_1 :1_17_0 :1_18_0 :1_8_0 :1_19_0 :1_20_0 :1_11_0 :1_11_1 :1_21_0 :1_c0_0 :1_c1_0 :1_c2_0 :1_c3_0" shape="298.78,300.65 309.94,292.88 308.28,290.27 307.14,287.94 306.51,285.88 306.38,284.09 306.77,282.58 307.68,281.34 298.29,271.50 297.38,272.07 296.95,272.10 296.55,271.96 296.18,271.64 295.82,271.16 286.89,276.47 288.05,278.99 288.64,281.62 288.64,284.36 288.06,287.22 286.89,290.19 285.14,293.28 296.55,300.69 297.28,299.94 297.65,299.84 298.02,299.93 298.40,300.20">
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
    <junction id="10" type="priority_stop" x="375.73" y="209.32" incLanes="-73_0 -73_1 -73_2 11_0 11_1 11_2 :10_w1_0" intLanes=":10_0_0 :10_1_0 :10_c0_0" shape="389.69,200.24 377.53,194.14 376.16,196.74 375.59,197.61 374.93,198.40 374.05,199.30 372.84,200.47 382.22,210.32 384.16,208.46 385.55,207.03 386.60,205.76 387.51,204.38 388.47,202.63">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="000" foes="100" cont="0"/>
        <request index="2" response="011" foes="011" cont="0"/>
    </junction>
    <junction id="1023" type="dead_end" x="124.47" y="131.20" incLanes="1024_0 1024_1" intLanes="" shape="124.47,131.20 122.24,135.90 124.47,131.20"/>
    <junction id="1032" type="priority_stop" x="203.76" y="995.77" incLanes="-1527_0 -1527_1 1033_0 1033_1 -1523_0 -1523_1 -1523_2 :1032_w1_0 :1032_w2_0 :1032_w0_0" intLanes=":1032_0_0 :1032_1_0 :1032_7_0 :1032_3_0 :1032_4_0 :1032_4_1 :1032_8_0 :1032_c0_0 :1032_c1_0 :1032_c2_0" shape="206.97,1005.17 213.60,997.16 211.83,995.49 211.28,994.77 210.96,994.13 210.85,993.57 210.97,993.08 198.85,986.91 198.13,988.44 197.84,988.97 197.48,989.43 196.94,989.88 196.14,990.36 204.19,1005.11 205.22,1004.72 205.70,1004.68 206.15,1004.74 206.57,1004.91">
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
    <junction id="106" type="priority_stop" x="342.68" y="96.82" incLanes="107_0 107_1 211_0 211_1 211_2 :106_w1_0" intLanes=":106_0_0 :106_0_1 :106_2_0 :106_2_1 :106_c0_0" shape="350.10,102.98 351.78,89.49 348.10,89.12 344.87,89.01 342.11,89.13 339.80,89.51 337.95,90.13 336.56,91.00 347.48,103.77 348.27,103.25 348.70,103.09 349.15,102.99 349.62,102.95">
        <request index="0" response="00000" foes="10000" cont="0"/>
        <request index="1" response="00000" foes="10000" cont="0"/>
        <request index="2" response="10000" foes="10000" cont="0"/>
        <request index="3" response="10000" foes="10000" cont="0"/>
        <request index="4" response="00011" foes="01111" cont="0"/>
    </junction>
    <junction id="1153" type="traffic_light" x="138.41" y="488.42" incLanes="1154_0 1154_1 1154_2 -1631_0 -1631_1 -1635_0 -1635_1 -1635_2 :1153_w1_0 :1153_w2_0 :1153_w0_0" intLanes=":1153_6_0 :1153_1_0 :1153_2_0 :1153_7_0 :1153_8_0 :1153_9_0 :1153_c0_0 :1153_c1_0 :1153_c2_0" shape="130.77,497.06 144.31,495.82 144.01,492.34 143.83,489.76 143.78,487.63 143.84,485.50 143.99,482.91 144.23,479.42 133.86,478.72 132.95,479.97 131.89,480.54 130.42,481.07 128.55,481.57 126.26,482.02 128.61,495.42 129.73,495.45 130.14,495.66 130.45,496.00 130.66,496.47">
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
    <junction id="1155" type="dead_end" x="83.36" y="694.39" incLanes="1156_0 1156_1" intLanes="" shape="83.36,694.39 87.48,697.57 83.36,694.39"/>
    <junction id="1159" type="dead_end" x="561.09" y="1027.11" incLanes="1160_0 1160_1 1160_2" intLanes="" shape="561.09,1027.11 566.58,1020.75 561.09,1027.11"/>
    <junction id="1179" type="priority_stop" x="552.05" y="907.87" incLanes="-1739_0 -1739_1 -1739_2 1180_0 1180_1 1180_2 :1179_w1_0" intLanes=":1179_0_0 :1179_1_0 :1179_c0_0" shape="562.98,903.44 550.42,898.23 549.96,899.20 549.73,899.51 549.43,899.76 549.03,899.99 548.49,900.26 554.34,912.54 556.78,911.33 558.56,910.27 559.88,909.15 560.93,907.78 561.90,905.94">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="000" foes="100" cont="0"/>
        <request index="2" response="011" foes="011" cont="0"/>
    </junction>
    <junction id="1183" type="traffic_light" x="395.10" y="1043.43" incLanes="-1757_0 -1757_1 -1757_2 1184_0 1184_1 1184_2 -1741_0 -1741_1 -1741_2 :1183_w1_0 :1183_w2_0 :1183_w0_0" intLanes=":1183_0_0 :1183_0_1 :1183_8_0 :1183_9_0 :1183_10_0 :1183_11_0 :1183_6_0 :1183_6_1 :1183_c0_0 :1183_c1_0 :1183_c2_0" shape="406.77,1055.40 411.27,1039.22 410.34,1038.74 410.13,1038.42 410.10,1038.04 410.25,1037.59 410.57,1037.09 397.25,1026.85 395.29,1029.33 393.56,1031.36 392.07,1032.94 390.81,1034.06 389.79,1034.73 389.01,1034.94 388.77,1051.74 392.68,1051.89 395.55,1052.20 397.90,1052.70 400.21,1053.39 403.00,1054.28">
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
    <junction id="12" type="priority_stop" x="364.21" y="379.93" incLanes="-293_0 -293_1 -285_0 -285_1 13_0 13_1 :12_w1_0 :12_w2_0 :12_w0_0" intLanes=":12_0_0 :12_0_1 :12_7_0 :12_3_0 :12_4_0 :12_8_0 :12_6_0 :12_c0_0 :12_c1_0 :12_c2_0" shape="365.13,389.79 375.99,381.61 375.52,380.61 375.53,380.17 375.70,379.76 376.04,379.38 376.54,379.04 369.95,367.15 368.09,368.12 366.49,368.81 365.17,369.23 364.12,369.37 363.33,369.23 362.81,368.83 351.65,376.60 354.13,379.74 356.28,381.78 358.29,383.27 360.31,384.75 362.54,386.74">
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
    <junction id="1293" type="traffic_light" x="612.57" y="366.18" incLanes="-1964_0 -1964_1 -1964_2 -1962_0 -1962_1 -1962_2 1294_0 1294_1 :1293_w1_0 :1293_w2_0 :1293_w0_0" intLanes=":1293_0_0 :1293_0_1 :1293_7_0 :1293_8_0 :1293_9_0 :1293_10_0 :1293_6_0 :1293_c0_0 :1293_c1_0 :1293_c2_0" shape="626.84,373.53 625.82,359.96 624.79,359.84 624.50,359.61 624.36,359.27 624.37,358.81 624.53,358.24 611.80,353.46 610.78,356.03 609.83,358.17 608.95,359.87 608.14,361.14 607.39,361.96 606.71,362.35 610.20,375.50 613.67,374.65 616.26,374.17 618.43,373.94 620.61,373.84 623.27,373.74">
        <request index="0" response="1010000000" foes="1010010000" cont="0"/>
        <request index="1" response="1010010000" foes="1010010000" cont="0"/>
        <request index="2" response="0111110000" foes="0111110000" cont="1"/>
        <request index="3" response="0111000000" foes="0111000000" cont="1"/>
        <request index="4" response="1101000111" foes="1101000111" cont="1"/>
        <request index="5" response="1100000000" foes="1100000100" cont="1"/>
        <request index="6" response="1010011000" foes="1010011100" cont="0"/>
        <request index="7" response="0000000000" foes="0001001111" cont="0"/>
        <request index="8" response="0000000000" foes="0000111100" cont="0"/>
        <request index="9" response="0000000000" foes="0001110011" cont="0"/>
    </junction>
    <junction id="1311" type="priority_stop" x="40.75" y="184.24" incLanes="1312_0 1312_1 1312_2 -1973_0 -1973_1 -1969_0 -1969_1 :1311_w1_0 :1311_w2_0 :1311_w0_0" intLanes=":1311_0_0 :1311_6_0 :1311_2_0 :1311_3_0 :1311_7_0 :1311_5_0 :1311_c0_0 :1311_c1_0 :1311_c2_0" shape="50.40,188.47 42.19,173.81 41.25,174.12 40.83,174.08 40.43,173.92 40.07,173.62 39.74,173.21 31.04,178.90 32.13,180.82 32.87,182.72 33.26,184.60 33.31,186.47 33.01,188.31 32.35,190.13 41.82,194.44 42.89,192.52 43.99,191.35 45.21,190.63 46.63,190.09 48.33,189.47">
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
    <junction id="1522" type="dead_end" x="90.03" y="1057.88" incLanes="1523_0 1523_1 1523_2" intLanes="" shape="90.03,1057.88 94.06,1065.25 90.03,1057.88"/>
    <junction id="1526" type="priority_stop" x="259.09" y="1041.53" incLanes="1741_0 1741_1 1741_2 1527_0 1527_1 :1526_w1_0" intLanes=":1526_0_0 :1526_1_0 :1526_1_1 :1526_c0_0" shape="258.32,1049.92 258.56,1033.12 257.48,1033.06 257.11,1032.96 256.76,1032.79 256.38,1032.53 255.90,1032.14 249.27,1040.16 251.26,1042.35 252.42,1044.55 253.23,1046.60 254.16,1048.29 255.70,1049.46">
        <request index="0" response="0000" foes="1000" cont="0"/>
        <request index="1" response="0000" foes="1000" cont="0"/>
        <request index="2" response="0000" foes="1000" cont="0"/>
        <request index="3" response="0111" foes="0111" cont="0"/>
    </junction>
    <junction id="1634" type="dead_end" x="19.77" y="509.24" incLanes="1635_0 1635_1" intLanes="" shape="19.77,509.24 20.67,514.36 19.77,509.24"/>
    <junction id="1756" type="dead_end" x="497.85" y="1072.06" incLanes="1757_0 1757_1 1757_2" intLanes="" shape="497.85,1072.06 500.10,1063.97 497.85,1072.06"/>
    <junction id="1850" type="priority_stop" x="343.71" y="472.84" incLanes="1965_0 1965_1 1851_0 1851_1 :1850_w1_0" intLanes=":1850_0_0 :1850_1_0 :1850_c0_0" shape="347.22,477.31 344.65,467.23 341.94,468.31 340.77,469.10 339.74,470.04 338.83,471.15 338.04,472.41">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="100" foes="100" cont="0"/>
        <request index="2" response="001" foes="011" cont="0"/>
    </junction>
    <junction id="1961" type="dead_end" x="644.43" y="281.43" incLanes="1962_0 1962_1" intLanes="" shape="644.43,281.43 639.56,279.60 644.43,281.43"/>
    <junction id="1963" type="dead_end" x="739.04" y="356.62" incLanes="1964_0 1964_1" intLanes="" shape="739.04,356.62 738.65,351.43 739.04,356.62"/>
    <junction id="1972" type="dead_end" x="0.00" y="122.04" incLanes="1973_0 1973_1" intLanes="" shape="0.00,122.04 -4.35,124.89 0.00,122.04"/>
    <junction id="2" type="traffic_light" x="238.83" y="185.52" incLanes="3_0 3_1 -211_0 -211_1 -211_2 -1024_0 -1024_1 -243_0 -243_1 :2_w1_0 :2_w2_0 :2_w3_0 :2_w0_0" intLanes=":2_14_0 :2_1_0 :2_15_0 :2_16_0 :2_4_0 :2_4_1 :2_17_0 :2_18_0 :2_8_0 :2_19_0 :2_20_0 :2_11_0 :2_11_1 :2_21_0 :2_c0_0 :2_c1_0 :2_c2_0 :2_c3_0" shape="240.68,198.80 249.62,193.48 248.44,191.08 248.18,190.11 248.14,189.29 248.32,188.63 248.72,188.12 237.81,175.34 235.95,176.65 235.10,177.01 234.32,177.18 233.58,177.16 232.91,176.95 228.45,186.35 229.23,187.06 229.30,187.53 229.17,188.08 228.82,188.70 228.26,189.39 238.31,198.55 239.17,197.92 239.57,197.88 239.96,198.01 240.33,198.31">
        <request index="0"  response="100100000000110000" foes="100100000000110000" cont="1"/>
        <request index="1"  response="010111110001110000" foes="010111111001110000" cont="0"/>
        <request index="2"  response="001111100101110000" foes="001111100101110000" cont="1"/>
        <request index="3"  response="001100000000000000" foes="001110000100000000" cont="1"/>
        <request index="4"  response="101000000000000101" foes="101010001100000111" cont="0"/>
        <request index="5"  response="101000001000000100" foes="101010001100000111" cont="0"/>
        <request index="6"  response="011001111000000100" foes="011001111100000110" cont="1"/>
        <request index="7"  response="011001100000000000" foes="011001100000000000" cont="1"/>
        <request index="8"  response="010111100001111000" foes="010111100001111100" cont="0"/>
        <request index="9"  response="110011100001110010" foes="110011100001110010" cont="1"/>
        <request index="10" response="110000000000000000" foes="110000000001000010" cont="1"/>
        <request index="11" response="101000001010000000" foes="101000001111000110" cont="0"/>
        <request index="12" response="101000001000000100" foes="101000001111000110" cont="0"/>
        <request index="13" response="100100001000111100" foes="100100001100111110" cont="1"/>
        <request index="14" response="000000000000000000" foes="000010000100001111" cont="0"/>
        <request index="15" response="000000000000000000" foes="000001100011111100" cont="0"/>
        <request index="16" response="000000000000000000" foes="000000011111000010" cont="0"/>
        <request index="17" response="000000000000000000" foes="000011111000110001" cont="0"/>
    </junction>
    <junction id="223" type="dead_end" x="206.16" y="662.18" incLanes="224_0 224_1" intLanes="" shape="206.16,662.18 209.97,665.71 206.16,662.18"/>
    <junction id="229" type="traffic_light" x="377.80" y="597.92" incLanes="-250_0 -250_1 -250_2 230_0 230_1 230_2 -256_0 -256_1 :229_w1_0 :229_w2_0 :229_w0_0" intLanes=":229_7_0 :229_1_0 :229_2_0 :229_2_1 :229_8_0 :229_9_0 :229_10_0 :229_c0_0 :229_c1_0 :229_c2_0" shape="384.76,606.48 385.13,589.68 382.92,589.64 381.28,589.58 379.93,589.46 378.60,589.21 377.02,588.78 374.93,588.10 370.62,601.00 371.64,602.08 371.99,603.10 372.21,604.45 372.33,606.13 372.33,608.14 382.72,608.41 382.97,607.32 383.26,606.94 383.65,606.67 384.15,606.52">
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
    <junction id="242" type="priority_stop" x="171.04" y="259.80" incLanes="243_0 243_1 243_2 -327_0 -327_1 -295_0 -295_1 :242_w1_0 :242_w2_0 :242_w0_0" intLanes=":242_0_0 :242_6_0 :242_2_0 :242_3_0 :242_7_0 :242_5_0 :242_c0_0 :242_c1_0 :242_c2_0" shape="184.59,257.41 174.55,248.24 173.73,248.85 173.38,248.87 173.07,248.71 172.80,248.36 172.58,247.82 159.66,252.06 160.24,254.02 160.61,255.68 160.77,257.03 160.70,258.08 160.42,258.82 159.93,259.25 164.33,268.67 168.93,266.73 172.51,265.48 175.47,264.41 178.20,263.04 181.11,260.88">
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
    <junction id="249" type="traffic_light" x="485.14" y="600.29" incLanes="-332_0 -332_1 -332_2 -340_0 -340_1 250_0 250_1 250_2 -344_0 -344_1 :249_w1_0 :249_w2_0 :249_w3_0 :249_w0_0" intLanes=":249_13_0 :249_1_0 :249_1_1 :249_14_0 :249_15_0 :249_5_0 :249_16_0 :249_17_0 :249_8_0 :249_18_0 :249_19_0 :249_11_0 :249_20_0 :249_c0_0 :249_c1_0 :249_c2_0 :249_c3_0" shape="488.37,610.86 493.80,598.38 492.21,597.00 491.73,595.91 491.46,594.57 491.39,592.97 491.54,591.11 481.22,589.81 480.34,590.90 479.35,591.26 478.01,591.51 476.31,591.64 474.25,591.65 473.88,608.44 474.90,608.67 475.18,608.93 475.30,609.30 475.26,609.76 475.07,610.32 484.60,614.49 485.88,612.12 486.51,611.37 487.14,610.91 487.76,610.74">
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
    <junction id="255" type="priority_stop" x="375.29" y="691.91" incLanes="-350_0 -350_1 256_0 256_1 -346_0 -346_1 -346_2 :255_w1_0 :255_w2_0 :255_w0_0" intLanes=":255_0_0 :255_1_0 :255_2_0 :255_3_0 :255_7_0 :255_5_0 :255_5_1 :255_c0_0 :255_c1_0 :255_c2_0" shape="374.53,698.50 384.14,688.88 382.22,686.67 381.55,685.66 381.08,684.70 380.81,683.79 380.73,682.94 370.34,682.66 370.15,683.52 369.93,683.84 369.64,684.09 369.27,684.27 368.81,684.38 370.82,697.83 372.41,697.73 373.07,697.80 373.65,697.95 374.13,698.19">
        <request index="0" response="1000000000" foes="1010001000" cont="0"/>
        <request index="1" response="0101110000" foes="0111111000" cont="0"/>
        <request index="2" response="0011100000" foes="0111100000" cont="0"/>
        <request index="3" response="1001100011" foes="1101100011" cont="0"/>
        <request index="4" response="0100000000" foes="1100000010" cont="1"/>
        <request index="5" response="0010000000" foes="1010001110" cont="0"/>
        <request index="6" response="0010000000" foes="1010001110" cont="0"/>
        <request index="7" response="0000000011" foes="0001100111" cont="0"/>
        <request index="8" response="0000001100" foes="0000011110" cont="0"/>
        <request index="9" response="0001110000" foes="0001111001" cont="0"/>
    </junction>
    <junction id="274" type="dead_end" x="151.66" y="326.95" incLanes="275_0 275_1 275_2" intLanes="" shape="151.66,326.95 147.68,334.35 151.66,326.95"/>
    <junction id="284" type="priority_stop" x="446.34" y="334.42" incLanes="-652_0 -652_1 285_0 285_1 285_2 :284_w1_0" intLanes=":284_0_0 :284_1_0 :284_1_1 :284_c0_0" shape="444.24,341.53 456.24,335.13 453.91,331.59 451.28,329.10 448.34,327.66 445.08,327.27 441.52,327.93 437.65,329.63">
        <request index="0" response="0000" foes="1000" cont="0"/>
        <request index="1" response="1000" foes="1000" cont="0"/>
        <request index="2" response="1000" foes="1000" cont="0"/>
        <request index="3" response="0001" foes="0111" cont="0"/>
    </junction>
    <junction id="292" type="traffic_light" x="419.63" y="453.47" incLanes="-358_0 -358_1 -372_0 -372_1 -372_2 293_0 293_1 293_2 -1965_0 -1965_1 :292_w1_0 :292_w2_0 :292_w3_0 :292_w0_0" intLanes=":292_13_0 :292_1_0 :292_14_0 :292_15_0 :292_4_0 :292_16_0 :292_17_0 :292_7_0 :292_7_1 :292_18_0 :292_19_0 :292_11_0 :292_20_0 :292_c0_0 :292_c1_0 :292_c2_0 :292_c3_0" shape="430.64,464.68 436.64,452.48 435.82,451.85 435.68,451.50 435.73,451.12 435.96,450.73 436.38,450.31 427.59,439.92 424.72,441.75 423.47,442.06 422.33,441.97 421.32,441.48 420.43,440.58 409.57,448.76 410.03,449.71 409.99,450.09 409.78,450.40 409.40,450.66 408.84,450.86 411.41,460.93 415.52,460.07 418.66,459.87 421.29,460.28 423.86,461.25 426.82,462.74">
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
    <junction id="294" type="traffic_light" x="72.42" y="305.87" incLanes="-375_0 -375_1 295_0 295_1 -379_0 -379_1 -381_0 -381_1 -381_2 :294_w1_0 :294_w2_0 :294_w3_0 :294_w0_0" intLanes=":294_13_0 :294_1_0 :294_14_0 :294_15_0 :294_4_0 :294_16_0 :294_17_0 :294_7_0 :294_7_1 :294_18_0 :294_19_0 :294_11_0 :294_20_0 :294_c0_0 :294_c1_0 :294_c2_0 :294_c3_0" shape="73.33,316.75 84.71,309.31 83.95,307.75 83.87,307.12 83.98,306.59 84.29,306.16 84.80,305.83 80.39,296.41 78.10,297.30 75.93,297.76 73.88,297.81 71.96,297.43 70.16,296.63 68.49,295.41 61.58,303.18 62.06,304.40 61.93,305.25 61.54,306.27 60.90,307.46 60.00,308.81 71.07,316.71 71.84,315.99 72.22,315.91 72.59,316.01 72.96,316.29">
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
    <junction id="326" type="priority_stop" x="129.84" y="134.41" incLanes="327_0 327_1 327_2 -1312_0 -1312_1 -1312_2 :326_w1_0" intLanes=":326_0_0 :326_0_1 :326_2_0 :326_c0_0" shape="125.67,148.62 138.59,144.37 136.05,138.31 132.96,133.92 129.32,131.20 125.13,130.14 120.39,130.75 115.10,133.03 123.30,147.69 124.34,147.36 124.76,147.44 125.13,147.67 125.43,148.06">
        <request index="0" response="0000" foes="1000" cont="0"/>
        <request index="1" response="0000" foes="1000" cont="0"/>
        <request index="2" response="1000" foes="1000" cont="0"/>
        <request index="3" response="0011" foes="0111" cont="0"/>
    </junction>
    <junction id="331" type="traffic_light" x="610.88" y="654.97" incLanes="-389_0 -389_1 -389_2 332_0 332_1 -387_0 -387_1 -387_2 :331_w1_0 :331_w2_0 :331_w0_0" intLanes=":331_0_0 :331_7_0 :331_8_0 :331_9_0 :331_10_0 :331_5_0 :331_5_1 :331_c0_0 :331_c1_0 :331_c2_0" shape="618.93,643.02 602.13,643.52 601.96,644.55 601.72,644.82 601.37,644.95 600.92,644.91 600.36,644.72 594.94,657.20 597.16,658.22 598.98,659.18 600.38,660.07 601.38,660.90 601.96,661.67 602.14,662.37 615.72,662.98 616.14,658.70 616.82,655.56 617.61,653.00 618.33,650.44 618.83,647.31">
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
    <junction id="339" type="priority_stop" x="498.76" y="492.41" incLanes="358_0 358_1 358_2 340_0 340_1 :339_w1_0" intLanes=":339_0_0 :339_1_0 :339_c0_0" shape="497.80,482.57 491.79,494.78 492.52,495.31 492.75,495.64 492.90,496.03 492.97,496.45 492.95,496.93 503.27,498.23 503.54,494.40 503.34,491.07 502.67,488.21 501.52,485.85 499.90,483.97">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="100" foes="100" cont="0"/>
        <request index="2" response="001" foes="011" cont="0"/>
    </junction>
    <junction id="343" type="priority_stop" x="441.62" y="699.73" incLanes="-396_0 -396_1 -438_0 -438_1 -438_2 344_0 344_1 :343_w1_0 :343_w2_0 :343_w0_0" intLanes=":343_0_0 :343_1_0 :343_6_0 :343_3_0 :343_4_0 :343_5_0 :343_c0_0 :343_c1_0 :343_c2_0" shape="439.74,713.05 449.80,710.41 449.83,709.34 450.11,708.99 450.58,708.74 451.23,708.61 452.07,708.59 452.80,691.81 451.78,691.56 451.50,691.29 451.38,690.92 451.41,690.45 451.60,689.89 442.08,685.72 439.75,691.19 438.25,695.44 437.54,699.12 437.58,702.86 438.32,707.29">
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
    <junction id="345" type="priority_stop" x="237.42" y="712.49" incLanes="346_0 346_1 -677_0 -677_1 -677_2 -669_0 -669_1 :345_w1_0 :345_w2_0 :345_w0_0" intLanes=":345_0_0 :345_1_0 :345_7_0 :345_3_0 :345_3_1 :345_5_0 :345_6_0 :345_c0_0 :345_c1_0 :345_c2_0" shape="246.40,716.41 244.39,702.96 242.29,703.13 241.46,703.07 240.77,702.92 240.23,702.68 239.83,702.35 229.46,711.15 230.59,712.70 230.94,713.39 231.15,714.01 231.21,714.58 231.13,715.08 244.09,719.22 244.71,717.76 245.08,717.22 245.48,716.82 245.92,716.55">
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
    <junction id="349" type="priority_stop" x="459.04" y="775.53" incLanes="350_0 350_1 350_2 -544_0 -544_1 :349_w1_0" intLanes=":349_0_0 :349_0_1 :349_2_0 :349_c0_0" shape="461.68,766.30 452.07,775.92 462.70,784.41 464.78,781.26 465.96,778.17 466.24,775.12 465.62,772.13 464.10,769.19">
        <request index="0" response="0000" foes="1000" cont="0"/>
        <request index="1" response="0000" foes="1000" cont="0"/>
        <request index="2" response="1000" foes="1000" cont="0"/>
        <request index="3" response="0011" foes="0111" cont="0"/>
    </junction>
    <junction id="371" type="traffic_light" x="481.80" y="400.88" incLanes="-1294_0 -1294_1 -1294_2 652_0 652_1 652_2 372_0 372_1 :371_w1_0 :371_w2_0 :371_w0_0" intLanes=":371_0_0 :371_0_1 :371_7_0 :371_8_0 :371_9_0 :371_10_0 :371_6_0 :371_c0_0 :371_c1_0 :371_c2_0" shape="492.56,406.71 489.08,393.57 488.15,393.55 487.71,393.34 487.30,393.00 486.90,392.51 486.53,391.90 474.53,398.30 474.79,399.14 474.77,399.53 474.65,399.91 474.42,400.26 474.09,400.59 482.87,410.97 484.64,409.57 486.04,408.65 487.32,408.07 488.68,407.66 490.35,407.26">
        <request index="0" response="1010000000" foes="1010010000" cont="0"/>
        <request index="1" response="1010010000" foes="1010010000" cont="0"/>
        <request index="2" response="0111110000" foes="0111110000" cont="1"/>
        <request index="3" response="0111000000" foes="0111000000" cont="1"/>
        <request index="4" response="1101000111" foes="1101000111" cont="1"/>
        <request index="5" response="1100000000" foes="1100000100" cont="1"/>
        <request index="6" response="1010011000" foes="1010011100" cont="0"/>
        <request index="7" response="0000000000" foes="0001001111" cont="0"/>
        <request index="8" response="0000000000" foes="0000111100" cont="0"/>
        <request index="9" response="0000000000" foes="0001110011" cont="0"/>
    </junction>
    <junction id="374" type="priority_stop" x="143.43" y="414.40" incLanes="375_0 375_1 375_2 1631_0 1631_1 :374_w1_0" intLanes=":374_0_0 :374_1_0 :374_c0_0" shape="148.68,407.09 137.30,414.53 137.86,415.46 137.99,415.82 138.05,416.20 138.06,416.67 138.02,417.28 148.40,417.99 148.76,415.61 149.30,413.76 149.80,412.21 150.02,410.73 149.72,409.10">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="000" foes="100" cont="0"/>
        <request index="2" response="011" foes="011" cont="0"/>
    </junction>
    <junction id="378" type="priority_stop" x="10.47" y="250.74" incLanes="379_0 379_1 1969_0 1969_1 :378_w1_0" intLanes=":378_0_0 :378_1_0 :378_c0_0" shape="9.88,257.17 16.79,249.40 7.33,245.10 6.51,247.37 6.20,249.54 6.38,251.60 7.05,253.57 8.22,255.42">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="100" foes="100" cont="0"/>
        <request index="2" response="001" foes="011" cont="0"/>
    </junction>
    <junction id="380" type="dead_end" x="28.01" y="368.07" incLanes="381_0 381_1" intLanes="" shape="28.01,368.07 32.24,371.09 28.01,368.07"/>
    <junction id="386" type="priority_stop" x="605.26" y="779.55" incLanes="387_0 387_1 1739_0 1739_1 :386_w1_0" intLanes=":386_0_0 :386_0_1 :386_2_0 :386_2_1 :386_c0_0" shape="610.28,783.69 596.69,783.07 596.50,786.01 596.34,787.03 596.06,788.03 595.62,789.21 594.98,790.77 607.54,795.97 608.56,793.48 609.26,791.60 609.71,790.01 609.98,788.38 610.14,786.38">
        <request index="0" response="00000" foes="10000" cont="0"/>
        <request index="1" response="00000" foes="10000" cont="0"/>
        <request index="2" response="00000" foes="10000" cont="0"/>
        <request index="3" response="00000" foes="10000" cont="0"/>
        <request index="4" response="01111" foes="01111" cont="0"/>
    </junction>
    <junction id="388" type="dead_end" x="608.53" y="576.24" incLanes="389_0 389_1 389_2" intLanes="" shape="608.53,576.24 600.13,576.49 608.53,576.24"/>
    <junction id="395" type="dead_end" x="475.88" y="830.21" incLanes="396_0 396_1" intLanes="" shape="475.88,830.21 480.91,828.89 475.88,830.21"/>
    <junction id="4" type="traffic_light" x="238.98" y="373.94" incLanes="5_0 5_1 5_2 -275_0 -275_1 -46_0 -46_1 -46_2 :4_w1_0 :4_w2_0 :4_w0_0" intLanes=":4_0_0 :4_0_1 :4_7_0 :4_8_0 :4_9_0 :4_10_0 :4_6_0 :4_c0_0 :4_c1_0 :4_c2_0" shape="249.55,373.08 238.14,365.68 237.39,366.33 236.91,366.45 236.36,366.41 235.74,366.24 235.05,365.92 228.61,377.90 229.41,378.53 229.68,378.91 229.85,379.35 229.94,379.84 229.93,380.37 246.65,381.97 246.84,379.97 247.04,378.47 247.31,377.25 247.77,376.09 248.48,374.78">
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
    <junction id="437" type="dead_end" x="535.61" y="703.82" incLanes="438_0 438_1 438_2" intLanes="" shape="535.61,703.82 535.98,695.43 535.61,703.82"/>
    <junction id="45" type="traffic_light" x="228.87" y="479.93" incLanes="-62_0 -62_1 -62_2 46_0 46_1 46_2 -52_0 -52_1 -52_2 :45_w1_0 :45_w2_0 :45_w0_0" intLanes=":45_9_0 :45_1_0 :45_1_1 :45_10_0 :45_4_0 :45_4_1 :45_6_0 :45_6_1 :45_11_0 :45_c0_0 :45_c1_0 :45_c2_0" shape="230.61,496.92 241.70,489.05 240.38,487.39 239.21,486.16 238.26,485.11 237.58,483.98 237.23,482.53 237.25,480.51 220.53,478.91 220.06,481.25 219.25,482.80 218.18,483.93 216.90,484.99 215.49,486.34 214.02,488.35 228.42,497.00 229.12,496.23 229.48,496.12 229.85,496.20 230.22,496.46">
        <request index="0"  response="101000110000" foes="101000110000" cont="1"/>
        <request index="1"  response="011111110000" foes="011111110000" cont="0"/>
        <request index="2"  response="011111110000" foes="011111110000" cont="0"/>
        <request index="3"  response="011000000000" foes="011100000000" cont="1"/>
        <request index="4"  response="110000000001" foes="110100000111" cont="0"/>
        <request index="5"  response="110000000000" foes="110100000111" cont="0"/>
        <request index="6"  response="110000000000" foes="110000000110" cont="0"/>
        <request index="7"  response="110000000000" foes="110000000110" cont="0"/>
        <request index="8"  response="101000111000" foes="101000111110" cont="1"/>
        <request index="9"  response="000000000000" foes="000100001111" cont="0"/>
        <request index="10" response="000000000000" foes="000011111110" cont="0"/>
        <request index="11" response="000000000000" foes="000111110001" cont="0"/>
    </junction>
    <junction id="51" type="dead_end" x="181.15" y="559.42" incLanes="52_0 52_1 52_2" intLanes="" shape="181.15,559.42 188.35,563.74 181.15,559.42"/>
    <junction id="543" type="traffic_light" x="397.02" y="853.22" incLanes="-959_0 -959_1 544_0 544_1 544_2 -989_0 -989_1 -989_2 -953_0 -953_1 :543_w1_0 :543_w2_0 :543_w3_0 :543_w0_0" intLanes=":543_15_0 :543_1_0 :543_1_1 :543_16_0 :543_17_0 :543_5_0 :543_5_1 :543_18_0 :543_19_0 :543_9_0 :543_9_1 :543_20_0 :543_21_0 :543_13_0 :543_22_0 :543_c0_0 :543_c1_0 :543_c2_0 :543_c3_0" shape="398.25,863.42 409.07,855.17 408.73,853.60 409.01,852.56 409.58,851.34 410.46,849.95 411.62,848.39 400.99,839.91 400.19,840.58 399.80,840.65 399.43,840.53 399.07,840.24 398.72,839.76 384.32,848.43 384.79,849.61 384.76,850.06 384.55,850.43 384.16,850.71 383.60,850.90 386.58,864.17 389.81,863.50 392.52,863.04 394.73,862.81 396.41,862.79 397.59,862.99">
        <request index="0"  response="1001000000000000000" foes="1001000000001100000" cont="1"/>
        <request index="1"  response="0101101000000000000" foes="0101111100011100000" cont="0"/>
        <request index="2"  response="0101100000010000000" foes="0101111100011100000" cont="0"/>
        <request index="3"  response="0011100011110000000" foes="0011110011111100000" cont="1"/>
        <request index="4"  response="0011000011000000000" foes="0011000011000000000" cont="1"/>
        <request index="5"  response="1010000111000001111" foes="1010100111000001111" cont="0"/>
        <request index="6"  response="1010000111000001111" foes="1010100111000001111" cont="0"/>
        <request index="7"  response="0110010111000001110" foes="0110010111000001110" cont="1"/>
        <request index="8"  response="0110000000000000000" foes="0110010000000001000" cont="1"/>
        <request index="9"  response="0101000000010010000" foes="0101110000011111000" cont="0"/>
        <request index="10" response="0101100000010000000" foes="0101110000011111000" cont="0"/>
        <request index="11" response="1100100000010000110" foes="1100110000011100110" cont="1"/>
        <request index="12" response="1100000000000000110" foes="1100000000000000110" cont="1"/>
        <request index="13" response="1010000111100001110" foes="1010000111110001110" cont="0"/>
        <request index="14" response="1001000111001101110" foes="1001000111001101110" cont="1"/>
        <request index="15" response="0000000000000000000" foes="0000100011000011111" cont="0"/>
        <request index="16" response="0000000000000000000" foes="0000010000111111000" cont="0"/>
        <request index="17" response="0000000000000000000" foes="0000001111110000110" cont="0"/>
        <request index="18" response="0000000000000000000" foes="0000111100001100001" cont="0"/>
    </junction>
    <junction id="61" type="priority_stop" x="292.19" y="569.33" incLanes="-230_0 -230_1 -1851_0 -1851_1 62_0 62_1 -224_0 -224_1 :61_w1_0 :61_w2_0 :61_w3_0 :61_w0_0" intLanes=":61_0_0 :61_1_0 :61_1_1 :61_3_0 :61_14_0 :61_5_0 :61_15_0 :61_7_0 :61_8_0 :61_8_1 :61_10_0 :61_16_0 :61_12_0 :61_17_0 :61_c0_0 :61_c1_0 :61_c2_0 :61_c3_0" shape="298.79,577.02 303.10,564.12 302.15,563.57 301.92,563.20 301.84,562.77 301.91,562.28 302.15,561.72 292.97,556.82 292.06,558.10 291.63,558.39 291.21,558.44 290.80,558.25 290.41,557.82 279.31,565.68 280.49,567.44 281.37,568.96 281.95,570.26 282.24,571.32 282.23,572.15 281.93,572.76 289.55,579.83 292.43,577.51 293.95,576.87 295.51,576.58 297.13,576.63">
        <request index="0"  response="100000000000100000" foes="100100010000100000" cont="0"/>
        <request index="1"  response="000011100001100000" foes="010111110001100000" cont="0"/>
        <request index="2"  response="000011100001100000" foes="010111110001100000" cont="0"/>
        <request index="3"  response="001011001111100000" foes="001111001111100000" cont="0"/>
        <request index="4"  response="000100000000000000" foes="001100001100000000" cont="1"/>
        <request index="5"  response="000000000000000000" foes="101010011100001111" cont="0"/>
        <request index="6"  response="010001000000000000" foes="011001011100001110" cont="1"/>
        <request index="7"  response="001001000000000000" foes="011001000000001000" cont="0"/>
        <request index="8"  response="000011000001110000" foes="010111000001111000" cont="0"/>
        <request index="9"  response="000011000001110000" foes="010111000001111000" cont="0"/>
        <request index="10" response="100011000001100111" foes="110011000001100111" cont="0"/>
        <request index="11" response="010000000000000000" foes="110000000000000110" cont="1"/>
        <request index="12" response="000000000000000000" foes="101000011111001110" cont="0"/>
        <request index="13" response="000100000000100000" foes="100100011100101110" cont="1"/>
        <request index="14" response="000000001100001111" foes="000010001100011111" cont="0"/>
        <request index="15" response="000001000001110000" foes="000001000011111000" cont="0"/>
        <request index="16" response="000000011110000110" foes="000000111111000110" cont="0"/>
        <request index="17" response="000011100000100000" foes="000011110000100001" cont="0"/>
    </junction>
    <junction id="668" type="traffic_light" x="199.22" y="832.15" incLanes="-802_0 -802_1 -802_2 669_0 669_1 669_2 -850_0 -850_1 -806_0 -806_1 -806_2 :668_w1_0 :668_w2_0 :668_w3_0 :668_w0_0" intLanes=":668_14_0 :668_1_0 :668_1_1 :668_15_0 :668_16_0 :668_5_0 :668_17_0 :668_18_0 :668_8_0 :668_8_1 :668_19_0 :668_20_0 :668_12_0 :668_21_0 :668_c0_0 :668_c1_0 :668_c2_0 :668_c3_0" shape="199.68,843.50 210.47,830.62 209.73,829.56 209.57,828.89 209.54,828.11 209.66,827.24 209.92,826.27 196.96,822.13 195.80,822.65 194.66,822.34 193.14,821.66 191.25,820.61 188.97,819.18 181.49,830.54 182.23,831.26 182.31,831.61 182.21,831.95 181.91,832.29 181.43,832.63 188.16,844.44 190.57,843.22 192.79,842.43 194.81,842.06 196.63,842.11 198.25,842.59">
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
    <junction id="676" type="priority_stop" x="149.43" y="608.80" incLanes="677_0 677_1 -1154_0 -1154_1 -1156_0 -1156_1 :676_w1_0 :676_w2_0 :676_w0_0" intLanes=":676_7_0 :676_1_0 :676_2_0 :676_2_1 :676_8_0 :676_5_0 :676_6_0 :676_c0_0 :676_c1_0 :676_c2_0" shape="150.92,618.59 161.28,609.79 154.55,607.73 141.01,608.97 141.07,610.39 140.98,610.90 140.78,611.37 140.45,611.90 139.97,612.54 148.20,618.90 149.13,618.05 149.59,617.90 150.04,617.94 150.48,618.17">
        <request index="0" response="1000000000" foes="1010010000" cont="1"/>
        <request index="1" response="0000000000" foes="0111010000" cont="0"/>
        <request index="2" response="0000000000" foes="0111000000" cont="0"/>
        <request index="3" response="0000000000" foes="0111000000" cont="0"/>
        <request index="4" response="0000000011" foes="1101000011" cont="1"/>
        <request index="5" response="0000000000" foes="1100000000" cont="0"/>
        <request index="6" response="0010011110" foes="1010011110" cont="0"/>
        <request index="7" response="0000001111" foes="0001001111" cont="0"/>
        <request index="8" response="0000111110" foes="0000111110" cont="0"/>
        <request index="9" response="0001110000" foes="0001110001" cont="0"/>
    </junction>
    <junction id="72" type="traffic_light" x="426.92" y="107.28" incLanes="-85_0 -85_1 -85_2 -83_0 -83_1 -83_2 -107_0 -107_1 -107_2 73_0 73_1 :72_w1_0 :72_w2_0 :72_w3_0 :72_w0_0" intLanes=":72_13_0 :72_1_0 :72_14_0 :72_15_0 :72_4_0 :72_4_1 :72_16_0 :72_17_0 :72_8_0 :72_18_0 :72_19_0 :72_11_0 :72_20_0 :72_c0_0 :72_c1_0 :72_c2_0 :72_c3_0" shape="436.53,116.93 438.19,103.43 437.18,102.81 436.90,102.16 436.78,101.28 436.81,100.17 437.00,98.84 423.62,96.39 422.91,97.42 422.20,97.73 421.26,97.89 420.08,97.91 418.66,97.79 416.98,111.29 417.99,111.62 418.25,111.92 418.35,112.30 418.29,112.77 418.07,113.32 430.23,119.42 431.62,117.77 432.58,117.26 433.72,116.94 435.04,116.83">
        <request index="0"  response="10010000000000000" foes="10010000000110000" cont="1"/>
        <request index="1"  response="01011010001000000" foes="01011111001110000" cont="0"/>
        <request index="2"  response="00111000111000000" foes="00111100111110000" cont="1"/>
        <request index="3"  response="00110000100000000" foes="00111000100000000" cont="1"/>
        <request index="4"  response="10100001100000111" foes="10101001100000111" cont="0"/>
        <request index="5"  response="10100001100000111" foes="10101001100000111" cont="0"/>
        <request index="6"  response="01100111100000110" foes="01100111100000110" cont="1"/>
        <request index="7"  response="01100000000000000" foes="01100100000000100" cont="1"/>
        <request index="8"  response="01011000001001000" foes="01011100001111100" cont="0"/>
        <request index="9"  response="11001000001000010" foes="11001100001110010" cont="1"/>
        <request index="10" response="11000000000000010" foes="11000000001000010" cont="1"/>
        <request index="11" response="10100001110000110" foes="10100001111000110" cont="0"/>
        <request index="12" response="10010001100111110" foes="10010001100111110" cont="1"/>
        <request index="13" response="00000000000000000" foes="00001000100001111" cont="0"/>
        <request index="14" response="00000000000000000" foes="00000100011111100" cont="0"/>
        <request index="15" response="00000000000000000" foes="00000011111000010" cont="0"/>
        <request index="16" response="00000000000000000" foes="00001111000110001" cont="0"/>
    </junction>
    <junction id="801" type="traffic_light" x="260.83" y="883.75" incLanes="953_0 953_1 953_2 802_0 802_1 802_2 -1033_0 -1033_1 -1033_2 :801_w1_0 :801_w2_0 :801_w0_0" intLanes=":801_6_0 :801_7_0 :801_8_0 :801_9_0 :801_10_0 :801_11_0 :801_c0_0 :801_c1_0 :801_c2_0" shape="270.57,890.18 267.59,876.90 266.09,876.51 264.95,875.86 263.54,874.89 261.88,873.63 259.95,872.05 249.16,884.93 249.72,885.62 249.85,885.99 249.88,886.38 249.80,886.80 249.63,887.23 261.75,893.41 263.05,892.42 264.31,891.89 265.99,891.34 268.07,890.77">
        <request index="0" response="101001000" foes="101001000" cont="1"/>
        <request index="1" response="011101000" foes="011101000" cont="1"/>
        <request index="2" response="011100000" foes="011100000" cont="1"/>
        <request index="3" response="110100011" foes="110100011" cont="1"/>
        <request index="4" response="110000000" foes="110000000" cont="1"/>
        <request index="5" response="101001100" foes="101001110" cont="1"/>
        <request index="6" response="000000000" foes="000100111" cont="0"/>
        <request index="7" response="000000000" foes="000011110" cont="0"/>
        <request index="8" response="000000000" foes="000111001" cont="0"/>
    </junction>
    <junction id="805" type="dead_end" x="93.07" y="892.68" incLanes="806_0 806_1" intLanes="" shape="93.07,892.68 95.65,897.20 93.07,892.68"/>
    <junction id="82" type="dead_end" x="446.51" y="0.00" incLanes="83_0 83_1" intLanes="" shape="446.51,-0.00 441.39,-0.93 446.51,0.00"/>
    <junction id="84" type="dead_end" x="514.68" y="118.07" incLanes="85_0 85_1" intLanes="" shape="514.68,118.07 515.31,112.91 514.68,118.07"/>
    <junction id="849" type="dead_end" x="90.03" y="760.25" incLanes="850_0 850_1 850_2" intLanes="" shape="90.03,760.25 85.41,767.27 90.03,760.25"/>
    <junction id="958" type="traffic_light" x="468.86" y="947.50" incLanes="-1160_0 -1160_1 -1180_0 -1180_1 959_0 959_1 959_2 -1184_0 -1184_1 -1184_2 :958_w1_0 :958_w2_0 :958_w3_0 :958_w0_0" intLanes=":958_15_0 :958_1_0 :958_16_0 :958_17_0 :958_4_0 :958_4_1 :958_18_0 :958_19_0 :958_8_0 :958_8_1 :958_20_0 :958_21_0 :958_12_0 :958_12_1 :958_22_0 :958_c0_0 :958_c1_0 :958_c2_0 :958_c3_0" shape="474.07,958.87 482.96,948.57 482.32,947.75 482.27,947.38 482.41,947.03 482.74,946.70 483.25,946.41 477.40,934.13 475.53,934.94 473.90,935.49 472.53,935.78 471.41,935.79 470.53,935.54 469.91,935.02 459.09,943.26 459.45,944.54 459.30,945.36 458.93,946.28 458.33,947.32 457.52,948.47 470.84,958.71 471.74,958.02 472.25,957.96 472.82,958.08 473.42,958.38">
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
    <junction id="988" type="dead_end" x="349.39" y="774.16" incLanes="989_0 989_1 989_2" intLanes="" shape="349.39,774.16 342.19,778.49 349.39,774.16"/>

    <junction id=":1_14_0" type="internal" x="296.64" y="295.98" incLanes=":1_0_0" intLanes=":1_4_0 :1_4_1 :1_9_0 :1_c0_0 :1_c3_0"/>
    <junction id=":1_15_0" type="internal" x="300.69" y="289.89" incLanes=":1_2_0 -3_1" intLanes=":1_4_0 :1_4_1 :1_6_0 :1_7_0 :1_8_0 :1_11_0 :1_11_1 :1_13_0 :1_c0_0 :1_c1_0"/>
    <junction id=":1_16_0" type="internal" x="304.97" y="291.46" incLanes=":1_3_0" intLanes=":1_8_0 :1_13_0 :1_c0_0 :1_c1_0"/>
    <junction id=":1_17_0" type="internal" x="302.24" y="280.69" incLanes=":1_6_0 -5_1" intLanes=":1_1_0 :1_2_0 :1_8_0 :1_9_0 :1_10_0 :1_11_0 :1_11_1 :1_c1_0 :1_c2_0"/>
    <junction id=":1_18_0" type="internal" x="297.03" y="275.97" incLanes=":1_7_0" intLanes=":1_2_0 :1_11_0 :1_11_1 :1_c1_0 :1_c2_0"/>
    <junction id=":1_19_0" type="internal" x="295.11" y="279.20" incLanes=":1_9_0 -13_1" intLanes=":1_0_0 :1_1_0 :1_4_0 :1_4_1 :1_6_0 :1_11_0 :1_11_1 :1_13_0 :1_c2_0 :1_c3_0"/>
    <junction id=":1_20_0" type="internal" x="291.52" y="278.37" incLanes=":1_10_0" intLanes=":1_1_0 :1_6_0 :1_c2_0 :1_c3_0"/>
    <junction id=":1_21_0" type="internal" x="291.52" y="291.37" incLanes=":1_13_0 -11_1" intLanes=":1_1_0 :1_2_0 :1_3_0 :1_4_0 :1_4_1 :1_8_0 :1_9_0 :1_c0_0 :1_c3_0"/>
    <junction id=":1032_7_0" type="internal" x="208.56" y="996.98" incLanes=":1032_2_0" intLanes=":1032_6_0 :1032_c0_0 :1032_c1_0"/>
    <junction id=":1032_8_0" type="internal" x="201.85" y="995.62" incLanes=":1032_6_0 1033_1" intLanes=":1032_1_0 :1032_2_0 :1032_3_0 :1032_c0_0 :1032_c2_0"/>
    <junction id=":1153_6_0" type="internal" x="132.15" y="492.44" incLanes=":1153_0_0" intLanes=":1153_3_0 :1153_c0_0 :1153_c2_0"/>
    <junction id=":1153_7_0" type="internal" x="139.62" y="483.76" incLanes=":1153_3_0 1154_1 1154_2" intLanes=":1153_0_0 :1153_1_0 :1153_5_0 :1153_c1_0 :1153_c2_0"/>
    <junction id=":1153_8_0" type="internal" x="134.89" y="482.80" incLanes=":1153_4_0" intLanes=":1153_1_0 :1153_c1_0 :1153_c2_0"/>
    <junction id=":1153_9_0" type="internal" x="139.61" y="492.24" incLanes=":1153_5_0" intLanes=":1153_1_0 :1153_2_0 :1153_3_0 :1153_c0_0 :1153_c2_0"/>
    <junction id=":1183_8_0" type="internal" x="403.18" y="1046.49" incLanes=":1183_2_0 -1741_1 -1741_2" intLanes=":1183_4_0 :1183_6_0 :1183_6_1 :1183_c0_0 :1183_c1_0"/>
    <junction id=":1183_9_0" type="internal" x="406.75" y="1040.54" incLanes=":1183_3_0" intLanes=":1183_6_0 :1183_6_1 :1183_c0_0 :1183_c1_0"/>
    <junction id=":1183_10_0" type="internal" x="392.88" y="1044.02" incLanes=":1183_4_0" intLanes=":1183_0_0 :1183_0_1 :1183_2_0 :1183_6_0 :1183_6_1 :1183_c1_0 :1183_c2_0"/>
    <junction id=":1183_11_0" type="internal" x="397.55" y="1032.13" incLanes=":1183_5_0" intLanes=":1183_c1_0 :1183_c2_0"/>
    <junction id=":12_7_0" type="internal" x="366.10" y="383.81" incLanes=":12_2_0 13_1" intLanes=":12_4_0 :12_6_0 :12_c0_0 :12_c1_0"/>
    <junction id=":12_8_0" type="internal" x="368.05" y="371.98" incLanes=":12_5_0" intLanes=":12_c1_0 :12_c2_0"/>
    <junction id=":1293_7_0" type="internal" x="619.58" y="366.45" incLanes=":1293_2_0 1294_1" intLanes=":1293_4_0 :1293_5_0 :1293_6_0 :1293_c0_0 :1293_c1_0"/>
    <junction id=":1293_8_0" type="internal" x="622.02" y="362.80" incLanes=":1293_3_0" intLanes=":1293_6_0 :1293_c0_0 :1293_c1_0"/>
    <junction id=":1293_9_0" type="internal" x="611.98" y="366.61" incLanes=":1293_4_0" intLanes=":1293_0_0 :1293_0_1 :1293_2_0 :1293_6_0 :1293_c1_0 :1293_c2_0"/>
    <junction id=":1293_10_0" type="internal" x="613.61" y="358.41" incLanes=":1293_5_0" intLanes=":1293_2_0 :1293_c1_0 :1293_c2_0"/>
    <junction id=":1311_6_0" type="internal" x="44.26" y="183.44" incLanes=":1311_1_0 -1969_1" intLanes=":1311_3_0 :1311_4_0 :1311_5_0 :1311_c0_0 :1311_c1_0"/>
    <junction id=":1311_7_0" type="internal" x="35.90" y="180.50" incLanes=":1311_4_0" intLanes=":1311_1_0 :1311_c1_0 :1311_c2_0"/>
    <junction id=":2_14_0" type="internal" x="239.22" y="193.98" incLanes=":2_0_0" intLanes=":2_4_0 :2_4_1 :2_9_0 :2_c0_0 :2_c3_0"/>
    <junction id=":2_15_0" type="internal" x="240.91" y="190.97" incLanes=":2_2_0 -1024_1" intLanes=":2_4_0 :2_4_1 :2_6_0 :2_7_0 :2_8_0 :2_11_0 :2_11_1 :2_13_0 :2_c0_0 :2_c1_0"/>
    <junction id=":2_16_0" type="internal" x="244.91" y="191.62" incLanes=":2_3_0" intLanes=":2_8_0 :2_13_0 :2_c0_0 :2_c1_0"/>
    <junction id=":2_17_0" type="internal" x="241.45" y="184.63" incLanes=":2_6_0 -243_1" intLanes=":2_1_0 :2_2_0 :2_8_0 :2_9_0 :2_10_0 :2_11_0 :2_11_1 :2_c1_0 :2_c2_0"/>
    <junction id=":2_18_0" type="internal" x="236.69" y="180.19" incLanes=":2_7_0" intLanes=":2_2_0 :2_11_0 :2_11_1 :2_c1_0 :2_c2_0"/>
    <junction id=":2_19_0" type="internal" x="235.34" y="182.99" incLanes=":2_9_0 3_1" intLanes=":2_0_0 :2_1_0 :2_4_0 :2_4_1 :2_6_0 :2_11_0 :2_11_1 :2_13_0 :2_c2_0 :2_c3_0"/>
    <junction id=":2_20_0" type="internal" x="233.00" y="186.07" incLanes=":2_10_0" intLanes=":2_1_0 :2_6_0 :2_c2_0 :2_c3_0"/>
    <junction id=":2_21_0" type="internal" x="234.15" y="189.31" incLanes=":2_13_0 -211_1 -211_2" intLanes=":2_1_0 :2_2_0 :2_3_0 :2_4_0 :2_4_1 :2_8_0 :2_9_0 :2_c0_0 :2_c3_0"/>
    <junction id=":229_7_0" type="internal" x="380.51" y="604.35" incLanes=":229_0_0" intLanes=":229_4_0 :229_c0_0 :229_c2_0"/>
    <junction id=":229_8_0" type="internal" x="375.53" y="596.17" incLanes=":229_4_0 -250_1 -250_2" intLanes=":229_0_0 :229_1_0 :229_6_0 :229_c1_0 :229_c2_0"/>
    <junction id=":229_9_0" type="internal" x="374.90" y="600.81" incLanes=":229_5_0" intLanes=":229_1_0 :229_c1_0 :229_c2_0"/>
    <junction id=":229_10_0" type="internal" x="380.96" y="597.28" incLanes=":229_6_0" intLanes=":229_1_0 :229_2_0 :229_2_1 :229_4_0 :229_c0_0 :229_c2_0"/>
    <junction id=":242_6_0" type="internal" x="175.42" y="256.31" incLanes=":242_1_0 -295_1" intLanes=":242_3_0 :242_5_0 :242_c0_0 :242_c1_0"/>
    <junction id=":242_7_0" type="internal" x="164.04" y="254.83" incLanes=":242_4_0" intLanes=":242_c1_0 :242_c2_0"/>
    <junction id=":249_13_0" type="internal" x="483.34" y="609.57" incLanes=":249_0_0" intLanes=":249_5_0 :249_9_0 :249_c0_0 :249_c3_0"/>
    <junction id=":249_14_0" type="internal" x="487.61" y="602.18" incLanes=":249_3_0 250_1" intLanes=":249_5_0 :249_6_0 :249_7_0 :249_8_0 :249_11_0 :249_12_0 :249_c0_0 :249_c1_0"/>
    <junction id=":249_15_0" type="internal" x="489.23" y="598.85" incLanes=":249_4_0" intLanes=":249_8_0 :249_12_0 :249_c0_0 :249_c1_0"/>
    <junction id=":249_16_0" type="internal" x="486.56" y="595.57" incLanes=":249_6_0 -344_1" intLanes=":249_1_0 :249_1_1 :249_3_0 :249_8_0 :249_9_0 :249_10_0 :249_11_0 :249_c1_0 :249_c2_0"/>
    <junction id=":249_17_0" type="internal" x="482.03" y="593.94" incLanes=":249_7_0" intLanes=":249_3_0 :249_11_0 :249_c1_0 :249_c2_0"/>
    <junction id=":249_18_0" type="internal" x="478.18" y="599.21" incLanes=":249_9_0 -332_1 -332_2" intLanes=":249_0_0 :249_1_0 :249_1_1 :249_5_0 :249_6_0 :249_11_0 :249_12_0 :249_c2_0 :249_c3_0"/>
    <junction id=":249_19_0" type="internal" x="477.93" y="606.04" incLanes=":249_10_0" intLanes=":249_1_0 :249_1_1 :249_6_0 :249_c2_0 :249_c3_0"/>
    <junction id=":249_20_0" type="internal" x="481.61" y="605.90" incLanes=":249_12_0 -340_1" intLanes=":249_1_0 :249_1_1 :249_3_0 :249_4_0 :249_5_0 :249_8_0 :249_9_0 :249_c0_0 :249_c3_0"/>
    <junction id=":255_7_0" type="internal" x="372.19" y="686.71" incLanes=":255_4_0" intLanes=":255_1_0 :255_c1_0 :255_c2_0"/>
    <junction id=":292_13_0" type="internal" x="414.48" y="456.78" incLanes=":292_0_0" intLanes=":292_4_0 :292_9_0 :292_c0_0 :292_c3_0"/>
    <junction id=":292_14_0" type="internal" x="428.25" y="458.76" incLanes=":292_2_0 293_1 293_2" intLanes=":292_4_0 :292_5_0 :292_6_0 :292_7_0 :292_7_1 :292_11_0 :292_12_0 :292_c0_0 :292_c1_0"/>
    <junction id=":292_15_0" type="internal" x="431.95" y="452.97" incLanes=":292_3_0" intLanes=":292_7_0 :292_7_1 :292_12_0 :292_c0_0 :292_c1_0"/>
    <junction id=":292_16_0" type="internal" x="426.03" y="449.21" incLanes=":292_5_0 -1965_1" intLanes=":292_1_0 :292_2_0 :292_7_0 :292_7_1 :292_9_0 :292_10_0 :292_11_0 :292_c1_0 :292_c2_0"/>
    <junction id=":292_17_0" type="internal" x="426.57" y="444.90" incLanes=":292_6_0" intLanes=":292_2_0 :292_11_0 :292_c1_0 :292_c2_0"/>
    <junction id=":292_18_0" type="internal" x="416.71" y="447.74" incLanes=":292_9_0 -358_1" intLanes=":292_0_0 :292_1_0 :292_4_0 :292_5_0 :292_11_0 :292_12_0 :292_c2_0 :292_c3_0"/>
    <junction id=":292_19_0" type="internal" x="413.97" y="450.46" incLanes=":292_10_0" intLanes=":292_1_0 :292_5_0 :292_c2_0 :292_c3_0"/>
    <junction id=":292_20_0" type="internal" x="417.39" y="453.29" incLanes=":292_12_0 -372_1" intLanes=":292_1_0 :292_2_0 :292_3_0 :292_4_0 :292_7_0 :292_7_1 :292_9_0 :292_c0_0 :292_c3_0"/>
    <junction id=":294_13_0" type="internal" x="71.38" y="312.02" incLanes=":294_0_0" intLanes=":294_4_0 :294_9_0 :294_c0_0 :294_c3_0"/>
    <junction id=":294_14_0" type="internal" x="74.66" y="310.98" incLanes=":294_2_0 -379_1" intLanes=":294_4_0 :294_5_0 :294_6_0 :294_7_0 :294_7_1 :294_11_0 :294_12_0 :294_c0_0 :294_c1_0"/>
    <junction id=":294_15_0" type="internal" x="80.21" y="307.47" incLanes=":294_3_0" intLanes=":294_7_0 :294_7_1 :294_12_0 :294_c0_0 :294_c1_0"/>
    <junction id=":294_16_0" type="internal" x="76.51" y="304.46" incLanes=":294_5_0 -381_1" intLanes=":294_1_0 :294_2_0 :294_7_0 :294_7_1 :294_9_0 :294_10_0 :294_11_0 :294_c1_0 :294_c2_0"/>
    <junction id=":294_17_0" type="internal" x="78.11" y="300.97" incLanes=":294_6_0" intLanes=":294_2_0 :294_11_0 :294_c1_0 :294_c2_0"/>
    <junction id=":294_18_0" type="internal" x="69.40" y="301.96" incLanes=":294_9_0 -375_1" intLanes=":294_0_0 :294_1_0 :294_4_0 :294_5_0 :294_11_0 :294_12_0 :294_c2_0 :294_c3_0"/>
    <junction id=":294_19_0" type="internal" x="65.64" y="304.63" incLanes=":294_10_0" intLanes=":294_1_0 :294_5_0 :294_c2_0 :294_c3_0"/>
    <junction id=":294_20_0" type="internal" x="68.98" y="309.13" incLanes=":294_12_0 295_1" intLanes=":294_1_0 :294_2_0 :294_3_0 :294_4_0 :294_7_0 :294_7_1 :294_9_0 :294_c0_0 :294_c3_0"/>
    <junction id=":331_7_0" type="internal" x="611.42" y="648.73" incLanes=":331_1_0 -387_1 -387_2" intLanes=":331_3_0 :331_5_0 :331_5_1 :331_c0_0 :331_c1_0"/>
    <junction id=":331_8_0" type="internal" x="604.80" y="647.45" incLanes=":331_2_0" intLanes=":331_5_0 :331_5_1 :331_c0_0 :331_c1_0"/>
    <junction id=":331_9_0" type="internal" x="611.49" y="658.78" incLanes=":331_3_0" intLanes=":331_0_0 :331_1_0 :331_5_0 :331_5_1 :331_c1_0 :331_c2_0"/>
    <junction id=":331_10_0" type="internal" x="599.95" y="655.70" incLanes=":331_4_0" intLanes=":331_c1_0 :331_c2_0"/>
    <junction id=":343_6_0" type="internal" x="446.61" y="707.11" incLanes=":343_2_0" intLanes=":343_5_0 :343_c0_0 :343_c1_0"/>
    <junction id=":345_7_0" type="internal" x="240.88" y="706.55" incLanes=":345_2_0" intLanes=":345_c0_0 :345_c1_0"/>
    <junction id=":371_7_0" type="internal" x="485.55" y="400.83" incLanes=":371_2_0 372_1" intLanes=":371_4_0 :371_5_0 :371_6_0 :371_c0_0 :371_c1_0"/>
    <junction id=":371_8_0" type="internal" x="485.66" y="396.29" incLanes=":371_3_0" intLanes=":371_6_0 :371_c0_0 :371_c1_0"/>
    <junction id=":371_9_0" type="internal" x="480.97" y="402.54" incLanes=":371_4_0" intLanes=":371_0_0 :371_0_1 :371_2_0 :371_6_0 :371_c1_0 :371_c2_0"/>
    <junction id=":371_10_0" type="internal" x="478.15" y="400.90" incLanes=":371_5_0" intLanes=":371_2_0 :371_c1_0 :371_c2_0"/>
    <junction id=":4_7_0" type="internal" x="241.47" y="372.04" incLanes=":4_2_0 -46_2" intLanes=":4_4_0 :4_6_0 :4_c0_0 :4_c1_0"/>
    <junction id=":4_8_0" type="internal" x="237.59" y="370.09" incLanes=":4_3_0" intLanes=":4_6_0 :4_c0_0 :4_c1_0"/>
    <junction id=":4_9_0" type="internal" x="239.72" y="377.29" incLanes=":4_4_0" intLanes=":4_0_0 :4_0_1 :4_2_0 :4_6_0 :4_c1_0 :4_c2_0"/>
    <junction id=":4_10_0" type="internal" x="233.15" y="377.90" incLanes=":4_5_0" intLanes=":4_c1_0 :4_c2_0"/>
    <junction id=":45_9_0" type="internal" x="228.32" y="492.27" incLanes=":45_0_0" intLanes=":45_4_0 :45_4_1 :45_c0_0 :45_c2_0"/>
    <junction id=":45_10_0" type="internal" x="236.27" y="488.00" incLanes=":45_3_0" intLanes=":45_8_0 :45_c0_0 :45_c1_0"/>
    <junction id=":45_11_0" type="internal" x="225.43" y="485.79" incLanes=":45_8_0 46_1 46_2" intLanes=":45_1_0 :45_1_1 :45_3_0 :45_4_0 :45_4_1 :45_c0_0 :45_c2_0"/>
    <junction id=":543_15_0" type="internal" x="389.73" y="859.95" incLanes=":543_0_0" intLanes=":543_5_0 :543_5_1 :543_11_0 :543_c0_0 :543_c3_0"/>
    <junction id=":543_16_0" type="internal" x="399.29" y="857.62" incLanes=":543_3_0 -989_1 -989_2" intLanes=":543_5_0 :543_5_1 :543_7_0 :543_8_0 :543_9_0 :543_9_1 :543_13_0 :543_14_0 :543_c0_0 :543_c1_0"/>
    <junction id=":543_17_0" type="internal" x="405.29" y="853.02" incLanes=":543_4_0" intLanes=":543_9_0 :543_9_1 :543_14_0 :543_c0_0 :543_c1_0"/>
    <junction id=":543_18_0" type="internal" x="401.43" y="848.77" incLanes=":543_7_0 -953_1" intLanes=":543_1_0 :543_1_1 :543_3_0 :543_9_0 :543_9_1 :543_11_0 :543_12_0 :543_13_0 :543_c1_0 :543_c2_0"/>
    <junction id=":543_19_0" type="internal" x="400.42" y="844.56" incLanes=":543_8_0" intLanes=":543_3_0 :543_13_0 :543_c1_0 :543_c2_0"/>
    <junction id=":543_20_0" type="internal" x="394.51" y="847.34" incLanes=":543_11_0 -959_1" intLanes=":543_0_0 :543_1_0 :543_1_1 :543_5_0 :543_5_1 :543_7_0 :543_13_0 :543_14_0 :543_c2_0 :543_c3_0"/>
    <junction id=":543_21_0" type="internal" x="388.60" y="850.52" incLanes=":543_12_0" intLanes=":543_1_0 :543_1_1 :543_7_0 :543_c2_0 :543_c3_0"/>
    <junction id=":543_22_0" type="internal" x="390.34" y="853.63" incLanes=":543_14_0 544_1 544_2" intLanes=":543_1_0 :543_1_1 :543_3_0 :543_4_0 :543_5_0 :543_5_1 :543_9_0 :543_9_1 :543_11_0 :543_c0_0 :543_c3_0"/>
    <junction id=":61_14_0" type="internal" x="298.57" y="565.07" incLanes=":61_4_0" intLanes=":61_8_0 :61_8_1 :61_13_0 :61_c0_0 :61_c1_0"/>
    <junction id=":61_15_0" type="internal" x="295.72" y="564.61" incLanes=":61_6_0 -224_1" intLanes=":61_1_0 :61_1_1 :61_3_0 :61_8_0 :61_8_1 :61_10_0 :61_11_0 :61_12_0 :61_c1_0 :61_c2_0"/>
    <junction id=":61_16_0" type="internal" x="284.34" y="567.03" incLanes=":61_11_0" intLanes=":61_1_0 :61_1_1 :61_6_0 :61_c2_0 :61_c3_0"/>
    <junction id=":61_17_0" type="internal" x="288.27" y="572.02" incLanes=":61_13_0 -1851_1" intLanes=":61_1_0 :61_1_1 :61_3_0 :61_4_0 :61_5_0 :61_8_0 :61_8_1 :61_10_0 :61_c0_0 :61_c3_0"/>
    <junction id=":668_14_0" type="internal" x="190.03" y="839.64" incLanes=":668_0_0" intLanes=":668_5_0 :668_10_0 :668_c0_0 :668_c3_0"/>
    <junction id=":668_15_0" type="internal" x="201.32" y="835.24" incLanes=":668_3_0 -850_1" intLanes=":668_5_0 :668_6_0 :668_7_0 :668_8_0 :668_8_1 :668_12_0 :668_13_0 :668_c0_0 :668_c1_0"/>
    <junction id=":668_16_0" type="internal" x="206.04" y="829.68" incLanes=":668_4_0" intLanes=":668_8_0 :668_8_1 :668_13_0 :668_c0_0 :668_c1_0"/>
    <junction id=":668_17_0" type="internal" x="200.86" y="828.23" incLanes=":668_6_0 -806_1" intLanes=":668_1_0 :668_1_1 :668_3_0 :668_8_0 :668_8_1 :668_10_0 :668_11_0 :668_12_0 :668_c1_0 :668_c2_0"/>
    <junction id=":668_18_0" type="internal" x="196.30" y="826.12" incLanes=":668_7_0" intLanes=":668_3_0 :668_12_0 :668_c1_0 :668_c2_0"/>
    <junction id=":668_19_0" type="internal" x="190.75" y="825.46" incLanes=":668_10_0 -802_1 -802_2" intLanes=":668_0_0 :668_1_0 :668_1_1 :668_5_0 :668_6_0 :668_12_0 :668_13_0 :668_c2_0 :668_c3_0"/>
    <junction id=":668_20_0" type="internal" x="186.26" y="830.57" incLanes=":668_11_0" intLanes=":668_1_0 :668_1_1 :668_6_0 :668_c2_0 :668_c3_0"/>
    <junction id=":668_21_0" type="internal" x="196.83" y="833.85" incLanes=":668_13_0 669_1" intLanes=":668_1_0 :668_1_1 :668_3_0 :668_4_0 :668_5_0 :668_8_0 :668_8_1 :668_10_0 :668_c0_0 :668_c3_0"/>
    <junction id=":676_7_0" type="internal" x="148.67" y="614.21" incLanes=":676_0_0" intLanes=":676_4_0 :676_c0_0 :676_c2_0"/>
    <junction id=":676_8_0" type="internal" x="150.78" y="610.36" incLanes=":676_4_0 677_1" intLanes=":676_0_0 :676_1_0 :676_6_0 :676_c1_0 :676_c2_0"/>
    <junction id=":72_13_0" type="internal" x="429.80" y="114.73" incLanes=":72_0_0" intLanes=":72_4_0 :72_4_1 :72_9_0 :72_c0_0 :72_c3_0"/>
    <junction id=":72_14_0" type="internal" x="431.48" y="108.31" incLanes=":72_2_0 -107_1" intLanes=":72_4_0 :72_4_1 :72_6_0 :72_7_0 :72_8_0 :72_11_0 :72_12_0 :72_c0_0 :72_c1_0"/>
    <junction id=":72_15_0" type="internal" x="434.01" y="104.69" incLanes=":72_3_0" intLanes=":72_8_0 :72_12_0 :72_c0_0 :72_c1_0"/>
    <junction id=":72_16_0" type="internal" x="428.72" y="102.54" incLanes=":72_6_0 73_1" intLanes=":72_1_0 :72_2_0 :72_8_0 :72_9_0 :72_10_0 :72_11_0 :72_c1_0 :72_c2_0"/>
    <junction id=":72_17_0" type="internal" x="424.61" y="100.64" incLanes=":72_7_0" intLanes=":72_2_0 :72_11_0 :72_c1_0 :72_c2_0"/>
    <junction id=":72_18_0" type="internal" x="423.01" y="106.24" incLanes=":72_9_0 -85_1" intLanes=":72_0_0 :72_1_0 :72_4_0 :72_4_1 :72_6_0 :72_11_0 :72_12_0 :72_c2_0 :72_c3_0"/>
    <junction id=":72_19_0" type="internal" x="421.25" y="109.35" incLanes=":72_10_0" intLanes=":72_1_0 :72_6_0 :72_c2_0 :72_c3_0"/>
    <junction id=":72_20_0" type="internal" x="423.94" y="111.13" incLanes=":72_12_0 -83_1 -83_2" intLanes=":72_1_0 :72_2_0 :72_3_0 :72_4_0 :72_4_1 :72_8_0 :72_9_0 :72_c0_0 :72_c3_0"/>
    <junction id=":801_6_0" type="internal" x="262.09" y="889.03" incLanes=":801_0_0" intLanes=":801_3_0 :801_c0_0 :801_c2_0"/>
    <junction id=":801_7_0" type="internal" x="265.68" y="883.94" incLanes=":801_1_0 -1033_2" intLanes=":801_3_0 :801_5_0 :801_c0_0 :801_c1_0"/>
    <junction id=":801_8_0" type="internal" x="264.10" y="879.37" incLanes=":801_2_0" intLanes=":801_5_0 :801_c0_0 :801_c1_0"/>
    <junction id=":801_9_0" type="internal" x="259.87" y="887.96" incLanes=":801_3_0" intLanes=":801_0_0 :801_1_0 :801_5_0 :801_c1_0 :801_c2_0"/>
    <junction id=":801_10_0" type="internal" x="253.49" y="885.99" incLanes=":801_4_0" intLanes=":801_c1_0 :801_c2_0"/>
    <junction id=":801_11_0" type="internal" x="264.57" y="881.69" incLanes=":801_5_0" intLanes=":801_1_0 :801_2_0 :801_3_0 :801_c0_0 :801_c2_0"/>
    <junction id=":958_15_0" type="internal" x="471.55" y="954.22" incLanes=":958_0_0" intLanes=":958_4_0 :958_4_1 :958_10_0 :958_c0_0 :958_c3_0"/>
    <junction id=":958_16_0" type="internal" x="473.54" y="952.72" incLanes=":958_2_0 959_1 959_2" intLanes=":958_4_0 :958_4_1 :958_6_0 :958_7_0 :958_8_0 :958_8_1 :958_12_0 :958_12_1 :958_14_0 :958_c0_0 :958_c1_0"/>
    <junction id=":958_17_0" type="internal" x="478.28" y="947.86" incLanes=":958_3_0" intLanes=":958_8_0 :958_8_1 :958_14_0 :958_c0_0 :958_c1_0"/>
    <junction id=":958_18_0" type="internal" x="475.13" y="945.43" incLanes=":958_6_0 -1184_1 -1184_2" intLanes=":958_1_0 :958_2_0 :958_8_0 :958_8_1 :958_10_0 :958_11_0 :958_12_0 :958_12_1 :958_c1_0 :958_c2_0"/>
    <junction id=":958_19_0" type="internal" x="475.20" y="938.82" incLanes=":958_7_0" intLanes=":958_2_0 :958_12_0 :958_12_1 :958_c1_0 :958_c2_0"/>
    <junction id=":958_20_0" type="internal" x="466.99" y="943.40" incLanes=":958_10_0 -1160_1" intLanes=":958_0_0 :958_1_0 :958_4_0 :958_4_1 :958_6_0 :958_12_0 :958_12_1 :958_14_0 :958_c2_0 :958_c3_0"/>
    <junction id=":958_21_0" type="internal" x="463.00" y="945.36" incLanes=":958_11_0" intLanes=":958_1_0 :958_6_0 :958_c2_0 :958_c3_0"/>
    <junction id=":958_22_0" type="internal" x="466.03" y="949.90" incLanes=":958_14_0 -1180_1" intLanes=":958_1_0 :958_2_0 :958_3_0 :958_4_0 :958_4_1 :958_8_0 :958_8_1 :958_10_0 :958_c0_0 :958_c3_0"/>

    <connection from="-1024" to="211" fromLane="1" toLane="1" via=":2_7_0" tl="2" linkIndex="7" dir="r" state="o"/>
    <connection from="-1024" to="-3" fromLane="1" toLane="1" via=":2_8_0" tl="2" linkIndex="8" dir="s" state="o"/>
    <connection from="-1024" to="243" fromLane="1" toLane="2" via=":2_9_0" tl="2" linkIndex="9" dir="l" state="o"/>
    <connection from="-1033" to="-802" fromLane="1" toLane="1" via=":801_4_0" tl="801" linkIndex="4" dir="r" state="o"/>
    <connection from="-1033" to="-953" fromLane="2" toLane="1" via=":801_5_0" tl="801" linkIndex="5" dir="l" state="o"/>
    <connection from="-107" to="83" fromLane="1" toLane="1" via=":72_7_0" tl="72" linkIndex="7" dir="r" state="o"/>
    <connection from="-107" to="85" fromLane="1" toLane="1" via=":72_8_0" tl="72" linkIndex="8" dir="s" state="o"/>
    <connection from="-107" to="-73" fromLane="2" toLane="2" via=":72_9_0" tl="72" linkIndex="9" dir="l" state="o"/>
    <connection from="-11" to="13" fromLane="1" toLane="1" via=":1_3_0" tl="1" linkIndex="3" dir="r" state="o"/>
    <connection from="-11" to="5" fromLane="1" toLane="1" via=":1_4_0" tl="1" linkIndex="4" dir="s" state="o"/>
    <connection from="-11" to="5" fromLane="1" toLane="2" via=":1_4_1" tl="1" linkIndex="5" dir="s" state="o"/>
    <connection from="-11" to="3" fromLane="1" toLane="1" via=":1_6_0" tl="1" linkIndex="6" dir="l" state="o"/>
    <connection from="-1154" to="-677" fromLane="1" toLane="1" via=":676_2_0" dir="s" state="M"/>
    <connection from="-1154" to="-677" fromLane="1" toLane="2" via=":676_2_1" dir="s" state="M"/>
    <connection from="-1154" to="1156" fromLane="1" toLane="1" via=":676_4_0" dir="L" state="m"/>
    <connection from="-1156" to="1154" fromLane="1" toLane="1" via=":676_5_0" dir="s" state="M"/>
    <connection from="-1156" to="-677" fromLane="1" toLane="2" via=":676_6_0" dir="l" state="s"/>
    <connection from="-1160" to="1184" fromLane="1" toLane="1" via=":958_0_0" tl="958" linkIndex="0" dir="r" state="o"/>
    <connection from="-1160" to="-959" fromLane="1" toLane="1" via=":958_1_0" tl="958" linkIndex="1" dir="s" state="o"/>
    <connection from="-1160" to="1180" fromLane="1" toLane="2" via=":958_2_0" tl="958" linkIndex="2" dir="l" state="o"/>
    <connection from="-1180" to="1160" fromLane="1" toLane="1" via=":958_3_0" tl="958" linkIndex="3" dir="r" state="o"/>
    <connection from="-1180" to="1184" fromLane="1" toLane="1" via=":958_4_0" tl="958" linkIndex="4" dir="s" state="o"/>
    <connection from="-1180" to="1184" fromLane="1" toLane="2" via=":958_4_1" tl="958" linkIndex="5" dir="s" state="o"/>
    <connection from="-1180" to="-959" fromLane="1" toLane="1" via=":958_6_0" tl="958" linkIndex="6" dir="l" state="o"/>
    <connection from="-1184" to="-959" fromLane="1" toLane="1" via=":958_11_0" tl="958" linkIndex="11" dir="r" state="o"/>
    <connection from="-1184" to="1180" fromLane="1" toLane="1" via=":958_12_0" tl="958" linkIndex="12" dir="s" state="o"/>
    <connection from="-1184" to="1180" fromLane="2" toLane="2" via=":958_12_1" tl="958" linkIndex="13" dir="s" state="o"/>
    <connection from="-1184" to="1160" fromLane="2" toLane="2" via=":958_14_0" tl="958" linkIndex="14" dir="l" state="o"/>
    <connection from="-1294" to="-372" fromLane="1" toLane="1" via=":371_0_0" tl="371" linkIndex="0" dir="s" state="o"/>
    <connection from="-1294" to="-372" fromLane="2" toLane="2" via=":371_0_1" tl="371" linkIndex="1" dir="s" state="o"/>
    <connection from="-1294" to="-652" fromLane="2" toLane="1" via=":371_2_0" tl="371" linkIndex="2" dir="l" state="o"/>
    <connection from="-13" to="5" fromLane="1" toLane="1" via=":1_0_0" tl="1" linkIndex="0" dir="r" state="o"/>
    <connection from="-13" to="3" fromLane="1" toLane="1" via=":1_1_0" tl="1" linkIndex="1" dir="s" state="o"/>
    <connection from="-13" to="11" fromLane="2" toLane="2" via=":1_2_0" tl="1" linkIndex="2" dir="l" state="o"/>
    <connection from="-1312" to="-327" fromLane="1" toLane="1" via=":326_2_0" dir="l" state="m"/>
    <connection from="-1523" to="-1033" fromLane="1" toLane="1" via=":1032_4_0" dir="s" state="M"/>
    <connection from="-1523" to="-1033" fromLane="2" toLane="2" via=":1032_4_1" dir="s" state="M"/>
    <connection from="-1523" to="1527" fromLane="2" toLane="1" via=":1032_6_0" dir="l" state="m"/>
    <connection from="-1527" to="1523" fromLane="1" toLane="1" via=":1032_0_0" dir="r" state="s"/>
    <connection from="-1527" to="-1033" fromLane="1" toLane="2" via=":1032_1_0" dir="l" state="s"/>
    <connection from="-1631" to="-1154" fromLane="1" toLane="1" via=":1153_2_0" tl="1153" linkIndex="2" dir="s" state="o"/>
    <connection from="-1631" to="1635" fromLane="1" toLane="1" via=":1153_3_0" tl="1153" linkIndex="3" dir="l" state="o"/>
    <connection from="-1635" to="1631" fromLane="1" toLane="1" via=":1153_4_0" tl="1153" linkIndex="4" dir="r" state="o"/>
    <connection from="-1635" to="-1154" fromLane="2" toLane="1" via=":1153_5_0" tl="1153" linkIndex="5" dir="l" state="o"/>
    <connection from="-1739" to="-1180" fromLane="1" toLane="1" via=":1179_0_0" dir="s" state="M"/>
    <connection from="-1741" to="-1184" fromLane="1" toLane="1" via=":1183_5_0" tl="1183" linkIndex="5" dir="r" state="o"/>
    <connection from="-1741" to="1757" fromLane="1" toLane="1" via=":1183_6_0" tl="1183" linkIndex="6" dir="s" state="o"/>
    <connection from="-1741" to="1757" fromLane="2" toLane="2" via=":1183_6_1" tl="1183" linkIndex="7" dir="s" state="o"/>
    <connection from="-1757" to="1741" fromLane="1" toLane="1" via=":1183_0_0" tl="1183" linkIndex="0" dir="s" state="o"/>
    <connection from="-1757" to="1741" fromLane="2" toLane="2" via=":1183_0_1" tl="1183" linkIndex="1" dir="s" state="o"/>
    <connection from="-1757" to="-1184" fromLane="2" toLane="2" via=":1183_2_0" tl="1183" linkIndex="2" dir="l" state="o"/>
    <connection from="-1851" to="230" fromLane="1" toLane="1" via=":61_4_0" dir="r" state="m"/>
    <connection from="-1851" to="224" fromLane="1" toLane="1" via=":61_5_0" dir="s" state="M"/>
    <connection from="-1851" to="-62" fromLane="1" toLane="2" via=":61_6_0" dir="l" state="m"/>
    <connection from="-1962" to="1964" fromLane="1" toLane="1" via=":1293_3_0" tl="1293" linkIndex="3" dir="r" state="o"/>
    <connection from="-1962" to="-1294" fromLane="2" toLane="2" via=":1293_4_0" tl="1293" linkIndex="4" dir="l" state="o"/>
    <connection from="-1964" to="-1294" fromLane="1" toLane="1" via=":1293_0_0" tl="1293" linkIndex="0" dir="s" state="o"/>
    <connection from="-1964" to="-1294" fromLane="2" toLane="2" via=":1293_0_1" tl="1293" linkIndex="1" dir="s" state="o"/>
    <connection from="-1964" to="1962" fromLane="2" toLane="1" via=":1293_2_0" tl="1293" linkIndex="2" dir="l" state="o"/>
    <connection from="-1965" to="-293" fromLane="1" toLane="1" via=":292_10_0" tl="292" linkIndex="10" dir="r" state="o"/>
    <connection from="-1965" to="372" fromLane="1" toLane="1" via=":292_11_0" tl="292" linkIndex="11" dir="s" state="o"/>
    <connection from="-1965" to="358" fromLane="1" toLane="2" via=":292_12_0" tl="292" linkIndex="12" dir="L" state="o"/>
    <connection from="-1969" to="1973" fromLane="1" toLane="1" via=":1311_4_0" dir="r" state="m"/>
    <connection from="-1969" to="-1312" fromLane="1" toLane="2" via=":1311_5_0" dir="s" state="M"/>
    <connection from="-1973" to="-1312" fromLane="1" toLane="1" via=":1311_2_0" dir="r" state="s"/>
    <connection from="-1973" to="1969" fromLane="1" toLane="1" via=":1311_3_0" dir="l" state="s"/>
    <connection from="-211" to="-3" fromLane="1" toLane="1" via=":2_3_0" tl="2" linkIndex="3" dir="r" state="o"/>
    <connection from="-211" to="243" fromLane="1" toLane="1" via=":2_4_0" tl="2" linkIndex="4" dir="s" state="o"/>
    <connection from="-211" to="243" fromLane="2" toLane="2" via=":2_4_1" tl="2" linkIndex="5" dir="s" state="o"/>
    <connection from="-211" to="1024" fromLane="2" toLane="1" via=":2_6_0" tl="2" linkIndex="6" dir="l" state="o"/>
    <connection from="-224" to="-62" fromLane="1" toLane="1" via=":61_11_0" dir="r" state="m"/>
    <connection from="-224" to="1851" fromLane="1" toLane="1" via=":61_12_0" dir="s" state="M"/>
    <connection from="-224" to="230" fromLane="1" toLane="2" via=":61_13_0" dir="l" state="m"/>
    <connection from="-230" to="224" fromLane="1" toLane="1" via=":61_0_0" dir="r" state="s"/>
    <connection from="-230" to="-62" fromLane="1" toLane="1" via=":61_1_0" dir="s" state="s"/>
    <connection from="-230" to="-62" fromLane="1" toLane="2" via=":61_1_1" dir="s" state="s"/>
    <connection from="-230" to="1851" fromLane="1" toLane="1" via=":61_3_0" dir="l" state="s"/>
    <connection from="-243" to="1024" fromLane="1" toLane="1" via=":2_10_0" tl="2" linkIndex="10" dir="r" state="o"/>
    <connection from="-243" to="211" fromLane="1" toLane="1" via=":2_11_0" tl="2" linkIndex="11" dir="s" state="o"/>
    <connection from="-243" to="211" fromLane="1" toLane="2" via=":2_11_1" tl="2" linkIndex="12" dir="s" state="o"/>
    <connection from="-243" to="-3" fromLane="1" toLane="1" via=":2_13_0" tl="2" linkIndex="13" dir="l" state="o"/>
    <connection from="-250" to="256" fromLane="1" toLane="1" via=":229_0_0" tl="229" linkIndex="0" dir="r" state="o"/>
    <connection from="-250" to="-230" fromLane="2" toLane="1" via=":229_1_0" tl="229" linkIndex="1" dir="s" state="o"/>
    <connection from="-256" to="-230" fromLane="1" toLane="1" via=":229_5_0" tl="229" linkIndex="5" dir="r" state="o"/>
    <connection from="-256" to="250" fromLane="1" toLane="2" via=":229_6_0" tl="229" linkIndex="6" dir="l" state="o"/>
    <connection from="-275" to="-5" fromLane="1" toLane="1" via=":4_3_0" tl="4" linkIndex="3" dir="r" state="o"/>
    <connection from="-275" to="46" fromLane="1" toLane="2" via=":4_4_0" tl="4" linkIndex="4" dir="l" state="o"/>
    <connection from="-285" to="293" fromLane="1" toLane="1" via=":12_3_0" dir="r" state="s"/>
    <connection from="-285" to="-13" fromLane="1" toLane="2" via=":12_4_0" dir="l" state="s"/>
    <connection from="-293" to="-13" fromLane="1" toLane="1" via=":12_0_0" dir="s" state="M"/>
    <connection from="-293" to="-13" fromLane="1" toLane="2" via=":12_0_1" dir="s" state="M"/>
    <connection from="-293" to="285" fromLane="1" toLane="2" via=":12_2_0" dir="l" state="m"/>
    <connection from="-295" to="327" fromLane="1" toLane="1" via=":242_4_0" dir="r" state="m"/>
    <connection from="-295" to="-243" fromLane="1" toLane="1" via=":242_5_0" dir="s" state="M"/>
    <connection from="-3" to="11" fromLane="1" toLane="1" via=":1_7_0" tl="1" linkIndex="7" dir="r" state="o"/>
    <connection from="-3" to="13" fromLane="1" toLane="1" via=":1_8_0" tl="1" linkIndex="8" dir="s" state="o"/>
    <connection from="-3" to="5" fromLane="1" toLane="2" via=":1_9_0" tl="1" linkIndex="9" dir="l" state="o"/>
    <connection from="-327" to="-243" fromLane="1" toLane="1" via=":242_2_0" dir="r" state="s"/>
    <connection from="-327" to="295" fromLane="1" toLane="1" via=":242_3_0" dir="l" state="s"/>
    <connection from="-332" to="344" fromLane="1" toLane="1" via=":249_0_0" tl="249" linkIndex="0" dir="r" state="o"/>
    <connection from="-332" to="-250" fromLane="1" toLane="1" via=":249_1_0" tl="249" linkIndex="1" dir="s" state="o"/>
    <connection from="-332" to="-250" fromLane="2" toLane="2" via=":249_1_1" tl="249" linkIndex="2" dir="s" state="o"/>
    <connection from="-332" to="340" fromLane="2" toLane="1" via=":249_3_0" tl="249" linkIndex="3" dir="l" state="o"/>
    <connection from="-340" to="332" fromLane="1" toLane="1" via=":249_4_0" tl="249" linkIndex="4" dir="r" state="o"/>
    <connection from="-340" to="344" fromLane="1" toLane="1" via=":249_5_0" tl="249" linkIndex="5" dir="s" state="o"/>
    <connection from="-340" to="-250" fromLane="1" toLane="2" via=":249_6_0" tl="249" linkIndex="6" dir="l" state="o"/>
    <connection from="-344" to="-250" fromLane="1" toLane="1" via=":249_10_0" tl="249" linkIndex="10" dir="r" state="o"/>
    <connection from="-344" to="340" fromLane="1" toLane="1" via=":249_11_0" tl="249" linkIndex="11" dir="s" state="o"/>
    <connection from="-344" to="332" fromLane="1" toLane="1" via=":249_12_0" tl="249" linkIndex="12" dir="l" state="o"/>
    <connection from="-346" to="-256" fromLane="1" toLane="1" via=":255_4_0" dir="r" state="m"/>
    <connection from="-346" to="350" fromLane="1" toLane="1" via=":255_5_0" dir="l" state="m"/>
    <connection from="-346" to="350" fromLane="2" toLane="2" via=":255_5_1" dir="l" state="m"/>
    <connection from="-350" to="346" fromLane="1" toLane="1" via=":255_0_0" dir="r" state="s"/>
    <connection from="-350" to="-256" fromLane="1" toLane="1" via=":255_1_0" dir="l" state="s"/>
    <connection from="-358" to="1965" fromLane="1" toLane="1" via=":292_0_0" tl="292" linkIndex="0" dir="R" state="o"/>
    <connection from="-358" to="-293" fromLane="1" toLane="1" via=":292_1_0" tl="292" linkIndex="1" dir="s" state="o"/>
    <connection from="-358" to="372" fromLane="1" toLane="1" via=":292_2_0" tl="292" linkIndex="2" dir="l" state="o"/>
    <connection from="-372" to="358" fromLane="1" toLane="1" via=":292_3_0" tl="292" linkIndex="3" dir="r" state="o"/>
    <connection from="-372" to="1965" fromLane="1" toLane="1" via=":292_4_0" tl="292" linkIndex="4" dir="s" state="o"/>
    <connection from="-372" to="-293" fromLane="2" toLane="1" via=":292_5_0" tl="292" linkIndex="5" dir="l" state="o"/>
    <connection from="-375" to="381" fromLane="1" toLane="1" via=":294_0_0" tl="294" linkIndex="0" dir="r" state="o"/>
    <connection from="-375" to="379" fromLane="1" toLane="1" via=":294_1_0" tl="294" linkIndex="1" dir="s" state="o"/>
    <connection from="-375" to="-295" fromLane="1" toLane="1" via=":294_2_0" tl="294" linkIndex="2" dir="l" state="o"/>
    <connection from="-379" to="-295" fromLane="1" toLane="1" via=":294_6_0" tl="294" linkIndex="6" dir="r" state="o"/>
    <connection from="-379" to="375" fromLane="1" toLane="1" via=":294_7_0" tl="294" linkIndex="7" dir="s" state="o"/>
    <connection from="-379" to="375" fromLane="1" toLane="2" via=":294_7_1" tl="294" linkIndex="8" dir="s" state="o"/>
    <connection from="-379" to="381" fromLane="1" toLane="1" via=":294_9_0" tl="294" linkIndex="9" dir="l" state="o"/>
    <connection from="-381" to="379" fromLane="1" toLane="1" via=":294_10_0" tl="294" linkIndex="10" dir="r" state="o"/>
    <connection from="-381" to="-295" fromLane="1" toLane="1" via=":294_11_0" tl="294" linkIndex="11" dir="s" state="o"/>
    <connection from="-381" to="375" fromLane="2" toLane="2" via=":294_12_0" tl="294" linkIndex="12" dir="l" state="o"/>
    <connection from="-387" to="-332" fromLane="1" toLane="1" via=":331_4_0" tl="331" linkIndex="4" dir="r" state="o"/>
    <connection from="-387" to="389" fromLane="1" toLane="1" via=":331_5_0" tl="331" linkIndex="5" dir="s" state="o"/>
    <connection from="-387" to="389" fromLane="2" toLane="2" via=":331_5_1" tl="331" linkIndex="6" dir="s" state="o"/>
    <connection from="-389" to="387" fromLane="1" toLane="1" via=":331_0_0" tl="331" linkIndex="0" dir="s" state="o"/>
    <connection from="-389" to="-332" fromLane="2" toLane="2" via=":331_1_0" tl="331" linkIndex="1" dir="l" state="o"/>
    <connection from="-396" to="-344" fromLane="1" toLane="1" via=":343_0_0" dir="s" state="s"/>
    <connection from="-396" to="438" fromLane="1" toLane="2" via=":343_1_0" dir="l" state="s"/>
    <connection from="-438" to="396" fromLane="1" toLane="1" via=":343_2_0" dir="r" state="m"/>
    <connection from="-438" to="-344" fromLane="2" toLane="1" via=":343_3_0" dir="l" state="m"/>
    <connection from="-46" to="275" fromLane="1" toLane="1" via=":4_5_0" tl="4" linkIndex="5" dir="r" state="o"/>
    <connection from="-46" to="-5" fromLane="2" toLane="1" via=":4_6_0" tl="4" linkIndex="6" dir="s" state="o"/>
    <connection from="-5" to="3" fromLane="1" toLane="1" via=":1_10_0" tl="1" linkIndex="10" dir="r" state="o"/>
    <connection from="-5" to="11" fromLane="1" toLane="1" via=":1_11_0" tl="1" linkIndex="11" dir="s" state="o"/>
    <connection from="-5" to="11" fromLane="1" toLane="2" via=":1_11_1" tl="1" linkIndex="12" dir="s" state="o"/>
    <connection from="-5" to="13" fromLane="1" toLane="1" via=":1_13_0" tl="1" linkIndex="13" dir="l" state="o"/>
    <connection from="-52" to="-46" fromLane="1" toLane="1" via=":45_6_0" tl="45" linkIndex="6" dir="s" state="o"/>
    <connection from="-52" to="-46" fromLane="2" toLane="2" via=":45_6_1" tl="45" linkIndex="7" dir="s" state="o"/>
    <connection from="-52" to="62" fromLane="2" toLane="1" via=":45_8_0" tl="45" linkIndex="8" dir="l" state="o"/>
    <connection from="-544" to="-350" fromLane="1" toLane="1" via=":349_2_0" dir="r" state="s"/>
    <connection from="-62" to="52" fromLane="1" toLane="1" via=":45_0_0" tl="45" linkIndex="0" dir="r" state="o"/>
    <connection from="-62" to="-46" fromLane="1" toLane="1" via=":45_1_0" tl="45" linkIndex="1" dir="s" state="o"/>
    <connection from="-62" to="-46" fromLane="2" toLane="2" via=":45_1_1" tl="45" linkIndex="2" dir="s" state="o"/>
    <connection from="-652" to="-285" fromLane="1" toLane="1" via=":284_0_0" dir="r" state="M"/>
    <connection from="-669" to="677" fromLane="1" toLane="1" via=":345_5_0" dir="r" state="s"/>
    <connection from="-669" to="-346" fromLane="1" toLane="2" via=":345_6_0" dir="l" state="s"/>
    <connection from="-677" to="-346" fromLane="1" toLane="1" via=":345_2_0" dir="r" state="m"/>
    <connection from="-677" to="669" fromLane="1" toLane="1" via=":345_3_0" dir="l" state="m"/>
    <connection from="-677" to="669" fromLane="2" toLane="2" via=":345_3_1" dir="l" state="m"/>
    <connection from="-73" to="-11" fromLane="1" toLane="1" via=":10_0_0" dir="s" state="M"/>
    <connection from="-802" to="806" fromLane="1" toLane="1" via=":668_0_0" tl="668" linkIndex="0" dir="r" state="o"/>
    <connection from="-802" to="850" fromLane="1" toLane="1" via=":668_1_0" tl="668" linkIndex="1" dir="s" state="o"/>
    <connection from="-802" to="850" fromLane="2" toLane="2" via=":668_1_1" tl="668" linkIndex="2" dir="s" state="o"/>
    <connection from="-802" to="-669" fromLane="2" toLane="1" via=":668_3_0" tl="668" linkIndex="3" dir="l" state="o"/>
    <connection from="-806" to="850" fromLane="1" toLane="1" via=":668_11_0" tl="668" linkIndex="11" dir="r" state="o"/>
    <connection from="-806" to="-669" fromLane="1" toLane="1" via=":668_12_0" tl="668" linkIndex="12" dir="s" state="o"/>
    <connection from="-806" to="802" fromLane="2" toLane="2" via=":668_13_0" tl="668" linkIndex="13" dir="l" state="o"/>
    <connection from="-83" to="85" fromLane="1" toLane="1" via=":72_3_0" tl="72" linkIndex="3" dir="r" state="o"/>
    <connection from="-83" to="-73" fromLane="1" toLane="1" via=":72_4_0" tl="72" linkIndex="4" dir="s" state="o"/>
    <connection from="-83" to="-73" fromLane="2" toLane="2" via=":72_4_1" tl="72" linkIndex="5" dir="s" state="o"/>
    <connection from="-83" to="107" fromLane="2" toLane="1" via=":72_6_0" tl="72" linkIndex="6" dir="l" state="o"/>
    <connection from="-85" to="-73" fromLane="1" toLane="1" via=":72_0_0" tl="72" linkIndex="0" dir="r" state="o"/>
    <connection from="-85" to="107" fromLane="1" toLane="1" via=":72_1_0" tl="72" linkIndex="1" dir="s" state="o"/>
    <connection from="-85" to="83" fromLane="2" toLane="1" via=":72_2_0" tl="72" linkIndex="2" dir="l" state="o"/>
    <connection from="-850" to="-669" fromLane="1" toLane="1" via=":668_7_0" tl="668" linkIndex="7" dir="r" state="o"/>
    <connection from="-850" to="802" fromLane="1" toLane="1" via=":668_8_0" tl="668" linkIndex="8" dir="s" state="o"/>
    <connection from="-850" to="802" fromLane="1" toLane="2" via=":668_8_1" tl="668" linkIndex="9" dir="s" state="o"/>
    <connection from="-850" to="806" fromLane="1" toLane="1" via=":668_10_0" tl="668" linkIndex="10" dir="l" state="o"/>
    <connection from="-953" to="989" fromLane="1" toLane="1" via=":543_12_0" tl="543" linkIndex="12" dir="r" state="o"/>
    <connection from="-953" to="-544" fromLane="1" toLane="1" via=":543_13_0" tl="543" linkIndex="13" dir="s" state="o"/>
    <connection from="-953" to="959" fromLane="1" toLane="2" via=":543_14_0" tl="543" linkIndex="14" dir="l" state="o"/>
    <connection from="-959" to="953" fromLane="1" toLane="1" via=":543_0_0" tl="543" linkIndex="0" dir="r" state="o"/>
    <connection from="-959" to="989" fromLane="1" toLane="1" via=":543_1_0" tl="543" linkIndex="1" dir="s" state="o"/>
    <connection from="-959" to="989" fromLane="1" toLane="2" via=":543_1_1" tl="543" linkIndex="2" dir="s" state="o"/>
    <connection from="-959" to="-544" fromLane="1" toLane="1" via=":543_3_0" tl="543" linkIndex="3" dir="l" state="o"/>
    <connection from="-989" to="-544" fromLane="1" toLane="1" via=":543_8_0" tl="543" linkIndex="8" dir="r" state="o"/>
    <connection from="-989" to="959" fromLane="1" toLane="1" via=":543_9_0" tl="543" linkIndex="9" dir="s" state="o"/>
    <connection from="-989" to="959" fromLane="2" toLane="2" via=":543_9_1" tl="543" linkIndex="10" dir="s" state="o"/>
    <connection from="-989" to="953" fromLane="2" toLane="2" via=":543_11_0" tl="543" linkIndex="11" dir="l" state="o"/>
    <connection from="1033" to="1527" fromLane="1" toLane="1" via=":1032_2_0" dir="r" state="m"/>
    <connection from="1033" to="1523" fromLane="1" toLane="2" via=":1032_3_0" dir="s" state="M"/>
    <connection from="107" to="-211" fromLane="1" toLane="1" via=":106_0_0" dir="r" state="M"/>
    <connection from="107" to="-211" fromLane="1" toLane="2" via=":106_0_1" dir="r" state="M"/>
    <connection from="11" to="73" fromLane="1" toLane="1" via=":10_1_0" dir="s" state="M"/>
    <connection from="1154" to="1635" fromLane="1" toLane="1" via=":1153_0_0" tl="1153" linkIndex="0" dir="r" state="o"/>
    <connection from="1154" to="1631" fromLane="2" toLane="1" via=":1153_1_0" tl="1153" linkIndex="1" dir="s" state="o"/>
    <connection from="1180" to="1739" fromLane="1" toLane="1" via=":1179_1_0" dir="s" state="M"/>
    <connection from="1184" to="1757" fromLane="1" toLane="1" via=":1183_3_0" tl="1183" linkIndex="3" dir="r" state="o"/>
    <connection from="1184" to="1741" fromLane="2" toLane="2" via=":1183_4_0" tl="1183" linkIndex="4" dir="l" state="o"/>
    <connection from="1294" to="1962" fromLane="1" toLane="1" via=":1293_5_0" tl="1293" linkIndex="5" dir="r" state="o"/>
    <connection from="1294" to="1964" fromLane="1" toLane="1" via=":1293_6_0" tl="1293" linkIndex="6" dir="s" state="o"/>
    <connection from="13" to="285" fromLane="1" toLane="1" via=":12_5_0" dir="r" state="m"/>
    <connection from="13" to="293" fromLane="1" toLane="2" via=":12_6_0" dir="s" state="M"/>
    <connection from="1312" to="1969" fromLane="1" toLane="1" via=":1311_0_0" dir="s" state="M"/>
    <connection from="1312" to="1973" fromLane="2" toLane="1" via=":1311_1_0" dir="l" state="m"/>
    <connection from="1527" to="-1741" fromLane="1" toLane="1" via=":1526_1_0" dir="s" state="M"/>
    <connection from="1527" to="-1741" fromLane="1" toLane="2" via=":1526_1_1" dir="s" state="M"/>
    <connection from="1631" to="-375" fromLane="1" toLane="1" via=":374_1_0" dir="s" state="M"/>
    <connection from="1739" to="-387" fromLane="1" toLane="1" via=":386_2_0" dir="s" state="M"/>
    <connection from="1739" to="-387" fromLane="1" toLane="2" via=":386_2_1" dir="s" state="M"/>
    <connection from="1741" to="-1527" fromLane="1" toLane="1" via=":1526_0_0" dir="s" state="M"/>
    <connection from="1851" to="-1965" fromLane="1" toLane="1" via=":1850_1_0" dir="l" state="m"/>
    <connection from="1965" to="-1851" fromLane="1" toLane="1" via=":1850_0_0" dir="r" state="M"/>
    <connection from="1969" to="-379" fromLane="1" toLane="1" via=":378_1_0" dir="r" state="m"/>
    <connection from="211" to="-107" fromLane="1" toLane="1" via=":106_2_0" dir="l" state="m"/>
    <connection from="211" to="-107" fromLane="2" toLane="2" via=":106_2_1" dir="l" state="m"/>
    <connection from="230" to="250" fromLane="1" toLane="1" via=":229_2_0" tl="229" linkIndex="2" dir="s" state="o"/>
    <connection from="230" to="250" fromLane="2" toLane="2" via=":229_2_1" tl="229" linkIndex="3" dir="s" state="o"/>
    <connection from="230" to="256" fromLane="2" toLane="1" via=":229_4_0" tl="229" linkIndex="4" dir="l" state="o"/>
    <connection from="243" to="295" fromLane="1" toLane="1" via=":242_0_0" dir="s" state="M"/>
    <connection from="243" to="327" fromLane="2" toLane="2" via=":242_1_0" dir="l" state="m"/>
    <connection from="250" to="340" fromLane="1" toLane="1" via=":249_7_0" tl="249" linkIndex="7" dir="r" state="o"/>
    <connection from="250" to="332" fromLane="1" toLane="1" via=":249_8_0" tl="249" linkIndex="8" dir="s" state="o"/>
    <connection from="250" to="344" fromLane="2" toLane="1" via=":249_9_0" tl="249" linkIndex="9" dir="l" state="o"/>
    <connection from="256" to="350" fromLane="1" toLane="1" via=":255_2_0" dir="r" state="s"/>
    <connection from="256" to="346" fromLane="1" toLane="1" via=":255_3_0" dir="l" state="s"/>
    <connection from="285" to="652" fromLane="1" toLane="1" via=":284_1_0" dir="l" state="m"/>
    <connection from="285" to="652" fromLane="2" toLane="2" via=":284_1_1" dir="l" state="m"/>
    <connection from="293" to="372" fromLane="1" toLane="1" via=":292_6_0" tl="292" linkIndex="6" dir="r" state="o"/>
    <connection from="293" to="358" fromLane="1" toLane="1" via=":292_7_0" tl="292" linkIndex="7" dir="s" state="o"/>
    <connection from="293" to="358" fromLane="2" toLane="2" via=":292_7_1" tl="292" linkIndex="8" dir="s" state="o"/>
    <connection from="293" to="1965" fromLane="2" toLane="1" via=":292_9_0" tl="292" linkIndex="9" dir="l" state="o"/>
    <connection from="295" to="375" fromLane="1" toLane="1" via=":294_3_0" tl="294" linkIndex="3" dir="r" state="o"/>
    <connection from="295" to="381" fromLane="1" toLane="1" via=":294_4_0" tl="294" linkIndex="4" dir="s" state="o"/>
    <connection from="295" to="379" fromLane="1" toLane="1" via=":294_5_0" tl="294" linkIndex="5" dir="l" state="o"/>
    <connection from="3" to="243" fromLane="1" toLane="1" via=":2_0_0" tl="2" linkIndex="0" dir="r" state="o"/>
    <connection from="3" to="1024" fromLane="1" toLane="1" via=":2_1_0" tl="2" linkIndex="1" dir="s" state="o"/>
    <connection from="3" to="211" fromLane="1" toLane="2" via=":2_2_0" tl="2" linkIndex="2" dir="l" state="o"/>
    <connection from="327" to="1312" fromLane="1" toLane="1" via=":326_0_0" dir="r" state="M"/>
    <connection from="327" to="1312" fromLane="2" toLane="2" via=":326_0_1" dir="r" state="M"/>
    <connection from="332" to="389" fromLane="1" toLane="1" via=":331_2_0" tl="331" linkIndex="2" dir="r" state="o"/>
    <connection from="332" to="387" fromLane="1" toLane="1" via=":331_3_0" tl="331" linkIndex="3" dir="l" state="o"/>
    <connection from="340" to="-358" fromLane="1" toLane="1" via=":339_1_0" dir="r" state="s"/>
    <connection from="344" to="438" fromLane="1" toLane="1" via=":343_4_0" dir="r" state="s"/>
    <connection from="344" to="396" fromLane="1" toLane="1" via=":343_5_0" dir="s" state="s"/>
    <connection from="346" to="669" fromLane="1" toLane="1" via=":345_0_0" dir="r" state="s"/>
    <connection from="346" to="677" fromLane="1" toLane="1" via=":345_1_0" dir="l" state="s"/>
    <connection from="350" to="544" fromLane="1" toLane="1" via=":349_0_0" dir="l" state="M"/>
    <connection from="350" to="544" fromLane="2" toLane="2" via=":349_0_1" dir="l" state="M"/>
    <connection from="358" to="-340" fromLane="1" toLane="1" via=":339_0_0" dir="l" state="M"/>
    <connection from="372" to="-652" fromLane="1" toLane="1" via=":371_5_0" tl="371" linkIndex="5" dir="r" state="o"/>
    <connection from="372" to="1294" fromLane="1" toLane="1" via=":371_6_0" tl="371" linkIndex="6" dir="s" state="o"/>
    <connection from="375" to="-1631" fromLane="1" toLane="1" via=":374_0_0" dir="s" state="M"/>
    <connection from="379" to="-1969" fromLane="1" toLane="1" via=":378_0_0" dir="l" state="M"/>
    <connection from="387" to="-1739" fromLane="1" toLane="1" via=":386_0_0" dir="s" state="M"/>
    <connection from="387" to="-1739" fromLane="1" toLane="2" via=":386_0_1" dir="s" state="M"/>
    <connection from="46" to="62" fromLane="1" toLane="1" via=":45_3_0" tl="45" linkIndex="3" dir="R" state="o"/>
    <connection from="46" to="52" fromLane="1" toLane="1" via=":45_4_0" tl="45" linkIndex="4" dir="s" state="o"/>
    <connection from="46" to="52" fromLane="2" toLane="2" via=":45_4_1" tl="45" linkIndex="5" dir="s" state="o"/>
    <connection from="5" to="46" fromLane="1" toLane="1" via=":4_0_0" tl="4" linkIndex="0" dir="s" state="o"/>
    <connection from="5" to="46" fromLane="2" toLane="2" via=":4_0_1" tl="4" linkIndex="1" dir="s" state="o"/>
    <connection from="5" to="275" fromLane="2" toLane="2" via=":4_2_0" tl="4" linkIndex="2" dir="l" state="o"/>
    <connection from="544" to="959" fromLane="1" toLane="1" via=":543_4_0" tl="543" linkIndex="4" dir="r" state="o"/>
    <connection from="544" to="953" fromLane="1" toLane="1" via=":543_5_0" tl="543" linkIndex="5" dir="s" state="o"/>
    <connection from="544" to="953" fromLane="2" toLane="2" via=":543_5_1" tl="543" linkIndex="6" dir="s" state="o"/>
    <connection from="544" to="989" fromLane="2" toLane="2" via=":543_7_0" tl="543" linkIndex="7" dir="l" state="o"/>
    <connection from="62" to="1851" fromLane="1" toLane="1" via=":61_7_0" dir="r" state="s"/>
    <connection from="62" to="230" fromLane="1" toLane="1" via=":61_8_0" dir="s" state="s"/>
    <connection from="62" to="230" fromLane="1" toLane="2" via=":61_8_1" dir="s" state="s"/>
    <connection from="62" to="224" fromLane="1" toLane="1" via=":61_10_0" dir="l" state="s"/>
    <connection from="652" to="1294" fromLane="1" toLane="1" via=":371_3_0" tl="371" linkIndex="3" dir="r" state="o"/>
    <connection from="652" to="-372" fromLane="2" toLane="2" via=":371_4_0" tl="371" linkIndex="4" dir="l" state="o"/>
    <connection from="669" to="802" fromLane="1" toLane="1" via=":668_4_0" tl="668" linkIndex="4" dir="r" state="o"/>
    <connection from="669" to="806" fromLane="1" toLane="1" via=":668_5_0" tl="668" linkIndex="5" dir="s" state="o"/>
    <connection from="669" to="850" fromLane="2" toLane="2" via=":668_6_0" tl="668" linkIndex="6" dir="l" state="o"/>
    <connection from="677" to="1156" fromLane="1" toLane="1" via=":676_0_0" dir="r" state="m"/>
    <connection from="677" to="1154" fromLane="1" toLane="2" via=":676_1_0" dir="s" state="M"/>
    <connection from="73" to="107" fromLane="1" toLane="1" via=":72_10_0" tl="72" linkIndex="10" dir="r" state="o"/>
    <connection from="73" to="83" fromLane="1" toLane="1" via=":72_11_0" tl="72" linkIndex="11" dir="s" state="o"/>
    <connection from="73" to="85" fromLane="1" toLane="1" via=":72_12_0" tl="72" linkIndex="12" dir="l" state="o"/>
    <connection from="802" to="-953" fromLane="1" toLane="1" via=":801_2_0" tl="801" linkIndex="2" dir="r" state="o"/>
    <connection from="802" to="1033" fromLane="2" toLane="1" via=":801_3_0" tl="801" linkIndex="3" dir="l" state="o"/>
    <connection from="953" to="1033" fromLane="1" toLane="1" via=":801_0_0" tl="801" linkIndex="0" dir="r" state="o"/>
    <connection from="953" to="-802" fromLane="2" toLane="2" via=":801_1_0" tl="801" linkIndex="1" dir="l" state="o"/>
    <connection from="959" to="1180" fromLane="1" toLane="1" via=":958_7_0" tl="958" linkIndex="7" dir="r" state="o"/>
    <connection from="959" to="1160" fromLane="1" toLane="1" via=":958_8_0" tl="958" linkIndex="8" dir="s" state="o"/>
    <connection from="959" to="1160" fromLane="2" toLane="2" via=":958_8_1" tl="958" linkIndex="9" dir="s" state="o"/>
    <connection from="959" to="1184" fromLane="2" toLane="2" via=":958_10_0" tl="958" linkIndex="10" dir="l" state="o"/>

    <connection from=":1_0" to="5" fromLane="0" toLane="1" via=":1_14_0" dir="r" state="m"/>
    <connection from=":1_14" to="5" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":1_1" to="3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1_2" to="11" fromLane="0" toLane="2" via=":1_15_0" dir="l" state="m"/>
    <connection from=":1_15" to="11" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":1_3" to="13" fromLane="0" toLane="1" via=":1_16_0" dir="r" state="m"/>
    <connection from=":1_16" to="13" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":1_4" to="5" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1_4" to="5" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1_6" to="3" fromLane="0" toLane="1" via=":1_17_0" dir="l" state="m"/>
    <connection from=":1_17" to="3" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":1_7" to="11" fromLane="0" toLane="1" via=":1_18_0" dir="r" state="m"/>
    <connection from=":1_18" to="11" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":1_8" to="13" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1_9" to="5" fromLane="0" toLane="2" via=":1_19_0" dir="l" state="m"/>
    <connection from=":1_19" to="5" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":1_10" to="3" fromLane="0" toLane="1" via=":1_20_0" dir="r" state="m"/>
    <connection from=":1_20" to="3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":1_11" to="11" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1_11" to="11" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1_13" to="13" fromLane="0" toLane="1" via=":1_21_0" dir="l" state="m"/>
    <connection from=":1_21" to="13" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":10_0" to="-11" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":10_1" to="73" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1032_0" to="1523" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":1032_1" to="-1033" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":1032_2" to="1527" fromLane="0" toLane="1" via=":1032_7_0" dir="r" state="m"/>
    <connection from=":1032_7" to="1527" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":1032_3" to="1523" fromLane="0" toLane="2" dir="s" state="M"/>
    <connection from=":1032_4" to="-1033" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1032_4" to="-1033" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1032_6" to="1527" fromLane="0" toLane="1" via=":1032_8_0" dir="l" state="m"/>
    <connection from=":1032_8" to="1527" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":106_0" to="-211" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":106_0" to="-211" fromLane="1" toLane="2" dir="r" state="M"/>
    <connection from=":106_2" to="-107" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":106_2" to="-107" fromLane="1" toLane="2" dir="l" state="M"/>
    <connection from=":1153_0" to="1635" fromLane="0" toLane="1" via=":1153_6_0" dir="r" state="m"/>
    <connection from=":1153_6" to="1635" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":1153_1" to="1631" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1153_2" to="-1154" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1153_3" to="1635" fromLane="0" toLane="1" via=":1153_7_0" dir="l" state="m"/>
    <connection from=":1153_7" to="1635" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":1153_4" to="1631" fromLane="0" toLane="1" via=":1153_8_0" dir="r" state="m"/>
    <connection from=":1153_8" to="1631" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":1153_5" to="-1154" fromLane="0" toLane="1" via=":1153_9_0" dir="l" state="m"/>
    <connection from=":1153_9" to="-1154" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":1179_0" to="-1180" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1179_1" to="1739" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1183_0" to="1741" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1183_0" to="1741" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1183_2" to="-1184" fromLane="0" toLane="2" via=":1183_8_0" dir="l" state="m"/>
    <connection from=":1183_8" to="-1184" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":1183_3" to="1757" fromLane="0" toLane="1" via=":1183_9_0" dir="r" state="m"/>
    <connection from=":1183_9" to="1757" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":1183_4" to="1741" fromLane="0" toLane="2" via=":1183_10_0" dir="l" state="m"/>
    <connection from=":1183_10" to="1741" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":1183_5" to="-1184" fromLane="0" toLane="1" via=":1183_11_0" dir="r" state="m"/>
    <connection from=":1183_11" to="-1184" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":1183_6" to="1757" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1183_6" to="1757" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":12_0" to="-13" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":12_0" to="-13" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":12_2" to="285" fromLane="0" toLane="2" via=":12_7_0" dir="l" state="m"/>
    <connection from=":12_7" to="285" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":12_3" to="293" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":12_4" to="-13" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":12_5" to="285" fromLane="0" toLane="1" via=":12_8_0" dir="r" state="m"/>
    <connection from=":12_8" to="285" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":12_6" to="293" fromLane="0" toLane="2" dir="s" state="M"/>
    <connection from=":1293_0" to="-1294" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1293_0" to="-1294" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1293_2" to="1962" fromLane="0" toLane="1" via=":1293_7_0" dir="l" state="m"/>
    <connection from=":1293_7" to="1962" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":1293_3" to="1964" fromLane="0" toLane="1" via=":1293_8_0" dir="r" state="m"/>
    <connection from=":1293_8" to="1964" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":1293_4" to="-1294" fromLane="0" toLane="2" via=":1293_9_0" dir="l" state="m"/>
    <connection from=":1293_9" to="-1294" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":1293_5" to="1962" fromLane="0" toLane="1" via=":1293_10_0" dir="r" state="m"/>
    <connection from=":1293_10" to="1962" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":1293_6" to="1964" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1311_0" to="1969" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1311_1" to="1973" fromLane="0" toLane="1" via=":1311_6_0" dir="l" state="m"/>
    <connection from=":1311_6" to="1973" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":1311_2" to="-1312" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":1311_3" to="1969" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":1311_4" to="1973" fromLane="0" toLane="1" via=":1311_7_0" dir="r" state="m"/>
    <connection from=":1311_7" to="1973" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":1311_5" to="-1312" fromLane="0" toLane="2" dir="s" state="M"/>
    <connection from=":1526_0" to="-1527" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1526_1" to="-1741" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1526_1" to="-1741" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1850_0" to="-1851" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":1850_1" to="-1965" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":2_0" to="243" fromLane="0" toLane="1" via=":2_14_0" dir="r" state="m"/>
    <connection from=":2_14" to="243" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":2_1" to="1024" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":2_2" to="211" fromLane="0" toLane="2" via=":2_15_0" dir="l" state="m"/>
    <connection from=":2_15" to="211" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":2_3" to="-3" fromLane="0" toLane="1" via=":2_16_0" dir="r" state="m"/>
    <connection from=":2_16" to="-3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":2_4" to="243" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":2_4" to="243" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":2_6" to="1024" fromLane="0" toLane="1" via=":2_17_0" dir="l" state="m"/>
    <connection from=":2_17" to="1024" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":2_7" to="211" fromLane="0" toLane="1" via=":2_18_0" dir="r" state="m"/>
    <connection from=":2_18" to="211" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":2_8" to="-3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":2_9" to="243" fromLane="0" toLane="2" via=":2_19_0" dir="l" state="m"/>
    <connection from=":2_19" to="243" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":2_10" to="1024" fromLane="0" toLane="1" via=":2_20_0" dir="r" state="m"/>
    <connection from=":2_20" to="1024" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":2_11" to="211" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":2_11" to="211" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":2_13" to="-3" fromLane="0" toLane="1" via=":2_21_0" dir="l" state="m"/>
    <connection from=":2_21" to="-3" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":229_0" to="256" fromLane="0" toLane="1" via=":229_7_0" dir="r" state="m"/>
    <connection from=":229_7" to="256" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":229_1" to="-230" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":229_2" to="250" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":229_2" to="250" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":229_4" to="256" fromLane="0" toLane="1" via=":229_8_0" dir="l" state="m"/>
    <connection from=":229_8" to="256" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":229_5" to="-230" fromLane="0" toLane="1" via=":229_9_0" dir="r" state="m"/>
    <connection from=":229_9" to="-230" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":229_6" to="250" fromLane="0" toLane="2" via=":229_10_0" dir="l" state="m"/>
    <connection from=":229_10" to="250" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":242_0" to="295" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":242_1" to="327" fromLane="0" toLane="2" via=":242_6_0" dir="l" state="m"/>
    <connection from=":242_6" to="327" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":242_2" to="-243" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":242_3" to="295" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":242_4" to="327" fromLane="0" toLane="1" via=":242_7_0" dir="r" state="m"/>
    <connection from=":242_7" to="327" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":242_5" to="-243" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":249_0" to="344" fromLane="0" toLane="1" via=":249_13_0" dir="r" state="m"/>
    <connection from=":249_13" to="344" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":249_1" to="-250" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":249_1" to="-250" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":249_3" to="340" fromLane="0" toLane="1" via=":249_14_0" dir="l" state="m"/>
    <connection from=":249_14" to="340" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":249_4" to="332" fromLane="0" toLane="1" via=":249_15_0" dir="r" state="m"/>
    <connection from=":249_15" to="332" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":249_5" to="344" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":249_6" to="-250" fromLane="0" toLane="2" via=":249_16_0" dir="l" state="m"/>
    <connection from=":249_16" to="-250" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":249_7" to="340" fromLane="0" toLane="1" via=":249_17_0" dir="r" state="m"/>
    <connection from=":249_17" to="340" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":249_8" to="332" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":249_9" to="344" fromLane="0" toLane="1" via=":249_18_0" dir="l" state="m"/>
    <connection from=":249_18" to="344" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":249_10" to="-250" fromLane="0" toLane="1" via=":249_19_0" dir="r" state="m"/>
    <connection from=":249_19" to="-250" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":249_11" to="340" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":249_12" to="332" fromLane="0" toLane="1" via=":249_20_0" dir="l" state="m"/>
    <connection from=":249_20" to="332" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":255_0" to="346" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":255_1" to="-256" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":255_2" to="350" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":255_3" to="346" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":255_4" to="-256" fromLane="0" toLane="1" via=":255_7_0" dir="r" state="m"/>
    <connection from=":255_7" to="-256" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":255_5" to="350" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":255_5" to="350" fromLane="1" toLane="2" dir="l" state="M"/>
    <connection from=":284_0" to="-285" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":284_1" to="652" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":284_1" to="652" fromLane="1" toLane="2" dir="l" state="M"/>
    <connection from=":292_0" to="1965" fromLane="0" toLane="1" via=":292_13_0" dir="R" state="m"/>
    <connection from=":292_13" to="1965" fromLane="0" toLane="1" dir="R" state="m"/>
    <connection from=":292_1" to="-293" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":292_2" to="372" fromLane="0" toLane="1" via=":292_14_0" dir="l" state="m"/>
    <connection from=":292_14" to="372" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":292_3" to="358" fromLane="0" toLane="1" via=":292_15_0" dir="r" state="m"/>
    <connection from=":292_15" to="358" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":292_4" to="1965" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":292_5" to="-293" fromLane="0" toLane="1" via=":292_16_0" dir="l" state="m"/>
    <connection from=":292_16" to="-293" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":292_6" to="372" fromLane="0" toLane="1" via=":292_17_0" dir="r" state="m"/>
    <connection from=":292_17" to="372" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":292_7" to="358" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":292_7" to="358" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":292_9" to="1965" fromLane="0" toLane="1" via=":292_18_0" dir="l" state="m"/>
    <connection from=":292_18" to="1965" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":292_10" to="-293" fromLane="0" toLane="1" via=":292_19_0" dir="r" state="m"/>
    <connection from=":292_19" to="-293" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":292_11" to="372" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":292_12" to="358" fromLane="0" toLane="2" via=":292_20_0" dir="L" state="m"/>
    <connection from=":292_20" to="358" fromLane="0" toLane="2" dir="L" state="m"/>
    <connection from=":294_0" to="381" fromLane="0" toLane="1" via=":294_13_0" dir="r" state="m"/>
    <connection from=":294_13" to="381" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":294_1" to="379" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":294_2" to="-295" fromLane="0" toLane="1" via=":294_14_0" dir="l" state="m"/>
    <connection from=":294_14" to="-295" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":294_3" to="375" fromLane="0" toLane="1" via=":294_15_0" dir="r" state="m"/>
    <connection from=":294_15" to="375" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":294_4" to="381" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":294_5" to="379" fromLane="0" toLane="1" via=":294_16_0" dir="l" state="m"/>
    <connection from=":294_16" to="379" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":294_6" to="-295" fromLane="0" toLane="1" via=":294_17_0" dir="r" state="m"/>
    <connection from=":294_17" to="-295" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":294_7" to="375" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":294_7" to="375" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":294_9" to="381" fromLane="0" toLane="1" via=":294_18_0" dir="l" state="m"/>
    <connection from=":294_18" to="381" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":294_10" to="379" fromLane="0" toLane="1" via=":294_19_0" dir="r" state="m"/>
    <connection from=":294_19" to="379" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":294_11" to="-295" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":294_12" to="375" fromLane="0" toLane="2" via=":294_20_0" dir="l" state="m"/>
    <connection from=":294_20" to="375" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":326_0" to="1312" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":326_0" to="1312" fromLane="1" toLane="2" dir="r" state="M"/>
    <connection from=":326_2" to="-327" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":331_0" to="387" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":331_1" to="-332" fromLane="0" toLane="2" via=":331_7_0" dir="l" state="m"/>
    <connection from=":331_7" to="-332" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":331_2" to="389" fromLane="0" toLane="1" via=":331_8_0" dir="r" state="m"/>
    <connection from=":331_8" to="389" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":331_3" to="387" fromLane="0" toLane="1" via=":331_9_0" dir="l" state="m"/>
    <connection from=":331_9" to="387" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":331_4" to="-332" fromLane="0" toLane="1" via=":331_10_0" dir="r" state="m"/>
    <connection from=":331_10" to="-332" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":331_5" to="389" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":331_5" to="389" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":339_0" to="-340" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":339_1" to="-358" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":343_0" to="-344" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":343_1" to="438" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":343_2" to="396" fromLane="0" toLane="1" via=":343_6_0" dir="r" state="m"/>
    <connection from=":343_6" to="396" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":343_3" to="-344" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":343_4" to="438" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":343_5" to="396" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":345_0" to="669" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":345_1" to="677" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":345_2" to="-346" fromLane="0" toLane="1" via=":345_7_0" dir="r" state="m"/>
    <connection from=":345_7" to="-346" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":345_3" to="669" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":345_3" to="669" fromLane="1" toLane="2" dir="l" state="M"/>
    <connection from=":345_5" to="677" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":345_6" to="-346" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":349_0" to="544" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":349_0" to="544" fromLane="1" toLane="2" dir="l" state="M"/>
    <connection from=":349_2" to="-350" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":371_0" to="-372" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":371_0" to="-372" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":371_2" to="-652" fromLane="0" toLane="1" via=":371_7_0" dir="l" state="m"/>
    <connection from=":371_7" to="-652" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":371_3" to="1294" fromLane="0" toLane="1" via=":371_8_0" dir="r" state="m"/>
    <connection from=":371_8" to="1294" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":371_4" to="-372" fromLane="0" toLane="2" via=":371_9_0" dir="l" state="m"/>
    <connection from=":371_9" to="-372" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":371_5" to="-652" fromLane="0" toLane="1" via=":371_10_0" dir="r" state="m"/>
    <connection from=":371_10" to="-652" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":371_6" to="1294" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":374_0" to="-1631" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":374_1" to="-375" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":378_0" to="-1969" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":378_1" to="-379" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":386_0" to="-1739" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":386_0" to="-1739" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":386_2" to="-387" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":386_2" to="-387" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":4_0" to="46" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":4_0" to="46" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":4_2" to="275" fromLane="0" toLane="2" via=":4_7_0" dir="l" state="m"/>
    <connection from=":4_7" to="275" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":4_3" to="-5" fromLane="0" toLane="1" via=":4_8_0" dir="r" state="m"/>
    <connection from=":4_8" to="-5" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":4_4" to="46" fromLane="0" toLane="2" via=":4_9_0" dir="l" state="m"/>
    <connection from=":4_9" to="46" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":4_5" to="275" fromLane="0" toLane="1" via=":4_10_0" dir="r" state="m"/>
    <connection from=":4_10" to="275" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":4_6" to="-5" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":45_0" to="52" fromLane="0" toLane="1" via=":45_9_0" dir="r" state="m"/>
    <connection from=":45_9" to="52" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":45_1" to="-46" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":45_1" to="-46" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":45_3" to="62" fromLane="0" toLane="1" via=":45_10_0" dir="R" state="m"/>
    <connection from=":45_10" to="62" fromLane="0" toLane="1" dir="R" state="m"/>
    <connection from=":45_4" to="52" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":45_4" to="52" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":45_6" to="-46" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":45_6" to="-46" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":45_8" to="62" fromLane="0" toLane="1" via=":45_11_0" dir="l" state="m"/>
    <connection from=":45_11" to="62" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":543_0" to="953" fromLane="0" toLane="1" via=":543_15_0" dir="r" state="m"/>
    <connection from=":543_15" to="953" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":543_1" to="989" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":543_1" to="989" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":543_3" to="-544" fromLane="0" toLane="1" via=":543_16_0" dir="l" state="m"/>
    <connection from=":543_16" to="-544" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":543_4" to="959" fromLane="0" toLane="1" via=":543_17_0" dir="r" state="m"/>
    <connection from=":543_17" to="959" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":543_5" to="953" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":543_5" to="953" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":543_7" to="989" fromLane="0" toLane="2" via=":543_18_0" dir="l" state="m"/>
    <connection from=":543_18" to="989" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":543_8" to="-544" fromLane="0" toLane="1" via=":543_19_0" dir="r" state="m"/>
    <connection from=":543_19" to="-544" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":543_9" to="959" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":543_9" to="959" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":543_11" to="953" fromLane="0" toLane="2" via=":543_20_0" dir="l" state="m"/>
    <connection from=":543_20" to="953" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":543_12" to="989" fromLane="0" toLane="1" via=":543_21_0" dir="r" state="m"/>
    <connection from=":543_21" to="989" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":543_13" to="-544" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":543_14" to="959" fromLane="0" toLane="2" via=":543_22_0" dir="l" state="m"/>
    <connection from=":543_22" to="959" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":61_0" to="224" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":61_1" to="-62" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":61_1" to="-62" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":61_3" to="1851" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":61_4" to="230" fromLane="0" toLane="1" via=":61_14_0" dir="r" state="m"/>
    <connection from=":61_14" to="230" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":61_5" to="224" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":61_6" to="-62" fromLane="0" toLane="2" via=":61_15_0" dir="l" state="m"/>
    <connection from=":61_15" to="-62" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":61_7" to="1851" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":61_8" to="230" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":61_8" to="230" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":61_10" to="224" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":61_11" to="-62" fromLane="0" toLane="1" via=":61_16_0" dir="r" state="m"/>
    <connection from=":61_16" to="-62" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":61_12" to="1851" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":61_13" to="230" fromLane="0" toLane="2" via=":61_17_0" dir="l" state="m"/>
    <connection from=":61_17" to="230" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":668_0" to="806" fromLane="0" toLane="1" via=":668_14_0" dir="r" state="m"/>
    <connection from=":668_14" to="806" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":668_1" to="850" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":668_1" to="850" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":668_3" to="-669" fromLane="0" toLane="1" via=":668_15_0" dir="l" state="m"/>
    <connection from=":668_15" to="-669" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":668_4" to="802" fromLane="0" toLane="1" via=":668_16_0" dir="r" state="m"/>
    <connection from=":668_16" to="802" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":668_5" to="806" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":668_6" to="850" fromLane="0" toLane="2" via=":668_17_0" dir="l" state="m"/>
    <connection from=":668_17" to="850" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":668_7" to="-669" fromLane="0" toLane="1" via=":668_18_0" dir="r" state="m"/>
    <connection from=":668_18" to="-669" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":668_8" to="802" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":668_8" to="802" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":668_10" to="806" fromLane="0" toLane="1" via=":668_19_0" dir="l" state="m"/>
    <connection from=":668_19" to="806" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":668_11" to="850" fromLane="0" toLane="1" via=":668_20_0" dir="r" state="m"/>
    <connection from=":668_20" to="850" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":668_12" to="-669" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":668_13" to="802" fromLane="0" toLane="2" via=":668_21_0" dir="l" state="m"/>
    <connection from=":668_21" to="802" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":676_0" to="1156" fromLane="0" toLane="1" via=":676_7_0" dir="r" state="m"/>
    <connection from=":676_7" to="1156" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":676_1" to="1154" fromLane="0" toLane="2" dir="s" state="M"/>
    <connection from=":676_2" to="-677" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":676_2" to="-677" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":676_4" to="1156" fromLane="0" toLane="1" via=":676_8_0" dir="L" state="m"/>
    <connection from=":676_8" to="1156" fromLane="0" toLane="1" dir="L" state="m"/>
    <connection from=":676_5" to="1154" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":676_6" to="-677" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":72_0" to="-73" fromLane="0" toLane="1" via=":72_13_0" dir="r" state="m"/>
    <connection from=":72_13" to="-73" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":72_1" to="107" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":72_2" to="83" fromLane="0" toLane="1" via=":72_14_0" dir="l" state="m"/>
    <connection from=":72_14" to="83" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":72_3" to="85" fromLane="0" toLane="1" via=":72_15_0" dir="r" state="m"/>
    <connection from=":72_15" to="85" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":72_4" to="-73" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":72_4" to="-73" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":72_6" to="107" fromLane="0" toLane="1" via=":72_16_0" dir="l" state="m"/>
    <connection from=":72_16" to="107" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":72_7" to="83" fromLane="0" toLane="1" via=":72_17_0" dir="r" state="m"/>
    <connection from=":72_17" to="83" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":72_8" to="85" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":72_9" to="-73" fromLane="0" toLane="2" via=":72_18_0" dir="l" state="m"/>
    <connection from=":72_18" to="-73" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":72_10" to="107" fromLane="0" toLane="1" via=":72_19_0" dir="r" state="m"/>
    <connection from=":72_19" to="107" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":72_11" to="83" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":72_12" to="85" fromLane="0" toLane="1" via=":72_20_0" dir="l" state="m"/>
    <connection from=":72_20" to="85" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":801_0" to="1033" fromLane="0" toLane="1" via=":801_6_0" dir="r" state="m"/>
    <connection from=":801_6" to="1033" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":801_1" to="-802" fromLane="0" toLane="2" via=":801_7_0" dir="l" state="m"/>
    <connection from=":801_7" to="-802" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":801_2" to="-953" fromLane="0" toLane="1" via=":801_8_0" dir="r" state="m"/>
    <connection from=":801_8" to="-953" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":801_3" to="1033" fromLane="0" toLane="1" via=":801_9_0" dir="l" state="m"/>
    <connection from=":801_9" to="1033" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":801_4" to="-802" fromLane="0" toLane="1" via=":801_10_0" dir="r" state="m"/>
    <connection from=":801_10" to="-802" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":801_5" to="-953" fromLane="0" toLane="1" via=":801_11_0" dir="l" state="m"/>
    <connection from=":801_11" to="-953" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":958_0" to="1184" fromLane="0" toLane="1" via=":958_15_0" dir="r" state="m"/>
    <connection from=":958_15" to="1184" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":958_1" to="-959" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":958_2" to="1180" fromLane="0" toLane="2" via=":958_16_0" dir="l" state="m"/>
    <connection from=":958_16" to="1180" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":958_3" to="1160" fromLane="0" toLane="1" via=":958_17_0" dir="r" state="m"/>
    <connection from=":958_17" to="1160" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":958_4" to="1184" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":958_4" to="1184" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":958_6" to="-959" fromLane="0" toLane="1" via=":958_18_0" dir="l" state="m"/>
    <connection from=":958_18" to="-959" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":958_7" to="1180" fromLane="0" toLane="1" via=":958_19_0" dir="r" state="m"/>
    <connection from=":958_19" to="1180" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":958_8" to="1160" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":958_8" to="1160" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":958_10" to="1184" fromLane="0" toLane="2" via=":958_20_0" dir="l" state="m"/>
    <connection from=":958_20" to="1184" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":958_11" to="-959" fromLane="0" toLane="1" via=":958_21_0" dir="r" state="m"/>
    <connection from=":958_21" to="-959" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":958_12" to="1180" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":958_12" to="1180" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":958_14" to="1160" fromLane="0" toLane="2" via=":958_22_0" dir="l" state="m"/>
    <connection from=":958_22" to="1160" fromLane="0" toLane="2" dir="l" state="m"/>

    <connection from=":1_c0" to=":1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1_c1" to=":1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1_c2" to=":1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1_c3" to=":1_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1_w0" to=":1_c3" fromLane="0" toLane="0" tl="1" linkIndex="17" dir="s" state="M"/>
    <connection from=":1_w0" to="5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-13" to=":1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1_w1" to=":1_c0" fromLane="0" toLane="0" tl="1" linkIndex="14" dir="s" state="M"/>
    <connection from=":1_w1" to="13" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-11" to=":1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1_w2" to=":1_c1" fromLane="0" toLane="0" tl="1" linkIndex="15" dir="s" state="M"/>
    <connection from=":1_w2" to="11" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-3" to=":1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1_w3" to=":1_c2" fromLane="0" toLane="0" tl="1" linkIndex="16" dir="s" state="M"/>
    <connection from=":1_w3" to="3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-5" to=":1_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":10_c0" to=":10_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":10_w0" to="-11" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-73" to=":10_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":10_w1" to=":10_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":10_w1" to="73" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="11" to=":10_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1023_w0" to="-1024" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1024" to=":1023_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1032_c0" to=":1032_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1032_c1" to=":1032_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1032_c2" to=":1032_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1032_w0" to=":1032_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1032_w0" to="1523" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1527" to=":1032_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1032_w1" to=":1032_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1032_w1" to="1527" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1033" to=":1032_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1032_w2" to=":1032_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1032_w2" to="-1033" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1523" to=":1032_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":106_c0" to=":106_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":106_w0" to="-211" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="107" to=":106_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":106_w1" to=":106_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":106_w1" to="-107" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="211" to=":106_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1153_c0" to=":1153_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1153_c1" to=":1153_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1153_c2" to=":1153_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1153_w0" to=":1153_c2" fromLane="0" toLane="0" tl="1153" linkIndex="8" dir="s" state="M"/>
    <connection from=":1153_w0" to="1635" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1154" to=":1153_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1153_w1" to=":1153_c0" fromLane="0" toLane="0" tl="1153" linkIndex="6" dir="s" state="M"/>
    <connection from=":1153_w1" to="-1154" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1631" to=":1153_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1153_w2" to=":1153_c1" fromLane="0" toLane="0" tl="1153" linkIndex="7" dir="s" state="M"/>
    <connection from=":1153_w2" to="1631" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1635" to=":1153_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1155_w0" to="-1156" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1156" to=":1155_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1159_w0" to="-1160" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1160" to=":1159_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1179_c0" to=":1179_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1179_w0" to="-1180" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1739" to=":1179_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1179_w1" to=":1179_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1179_w1" to="1739" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1180" to=":1179_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1183_c0" to=":1183_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1183_c1" to=":1183_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1183_c2" to=":1183_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1183_w0" to=":1183_c2" fromLane="0" toLane="0" tl="1183" linkIndex="10" dir="s" state="M"/>
    <connection from=":1183_w0" to="1741" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1757" to=":1183_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1183_w1" to=":1183_c0" fromLane="0" toLane="0" tl="1183" linkIndex="8" dir="s" state="M"/>
    <connection from=":1183_w1" to="1757" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1184" to=":1183_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1183_w2" to=":1183_c1" fromLane="0" toLane="0" tl="1183" linkIndex="9" dir="s" state="M"/>
    <connection from=":1183_w2" to="-1184" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1741" to=":1183_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":12_c0" to=":12_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":12_c1" to=":12_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":12_c2" to=":12_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":12_w0" to=":12_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":12_w0" to="-13" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-293" to=":12_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":12_w1" to=":12_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":12_w1" to="293" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-285" to=":12_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":12_w2" to=":12_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":12_w2" to="285" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="13" to=":12_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1293_c0" to=":1293_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1293_c1" to=":1293_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1293_c2" to=":1293_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1293_w0" to=":1293_c2" fromLane="0" toLane="0" tl="1293" linkIndex="9" dir="s" state="M"/>
    <connection from=":1293_w0" to="-1294" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1964" to=":1293_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1293_w1" to=":1293_c0" fromLane="0" toLane="0" tl="1293" linkIndex="7" dir="s" state="M"/>
    <connection from=":1293_w1" to="1964" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1962" to=":1293_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1293_w2" to=":1293_c1" fromLane="0" toLane="0" tl="1293" linkIndex="8" dir="s" state="M"/>
    <connection from=":1293_w2" to="1962" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1294" to=":1293_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1311_c0" to=":1311_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1311_c1" to=":1311_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1311_c2" to=":1311_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1311_w0" to=":1311_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1311_w0" to="1969" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1312" to=":1311_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1311_w1" to=":1311_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1311_w1" to="-1312" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1973" to=":1311_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1311_w2" to=":1311_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1311_w2" to="1973" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1969" to=":1311_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1522_w0" to="-1523" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1523" to=":1522_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1526_c0" to=":1526_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1526_w0" to="-1527" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1741" to=":1526_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1526_w1" to=":1526_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1526_w1" to="-1741" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1527" to=":1526_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1634_w0" to="-1635" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1635" to=":1634_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1756_w0" to="-1757" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1757" to=":1756_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1850_c0" to=":1850_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1850_w0" to="-1851" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1965" to=":1850_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1850_w1" to=":1850_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1850_w1" to="-1965" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1851" to=":1850_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1961_w0" to="-1962" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1962" to=":1961_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1963_w0" to="-1964" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1964" to=":1963_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1972_w0" to="-1973" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1973" to=":1972_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2_c0" to=":2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2_c1" to=":2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2_c2" to=":2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2_c3" to=":2_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2_w0" to=":2_c3" fromLane="0" toLane="0" tl="2" linkIndex="17" dir="s" state="M"/>
    <connection from=":2_w0" to="243" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="3" to=":2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2_w1" to=":2_c0" fromLane="0" toLane="0" tl="2" linkIndex="14" dir="s" state="M"/>
    <connection from=":2_w1" to="-3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-211" to=":2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2_w2" to=":2_c1" fromLane="0" toLane="0" tl="2" linkIndex="15" dir="s" state="M"/>
    <connection from=":2_w2" to="211" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1024" to=":2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2_w3" to=":2_c2" fromLane="0" toLane="0" tl="2" linkIndex="16" dir="s" state="M"/>
    <connection from=":2_w3" to="1024" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-243" to=":2_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":223_w0" to="-224" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="224" to=":223_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":229_c0" to=":229_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":229_c1" to=":229_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":229_c2" to=":229_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":229_w0" to=":229_c2" fromLane="0" toLane="0" tl="229" linkIndex="9" dir="s" state="M"/>
    <connection from=":229_w0" to="256" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-250" to=":229_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":229_w1" to=":229_c0" fromLane="0" toLane="0" tl="229" linkIndex="7" dir="s" state="M"/>
    <connection from=":229_w1" to="250" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="230" to=":229_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":229_w2" to=":229_c1" fromLane="0" toLane="0" tl="229" linkIndex="8" dir="s" state="M"/>
    <connection from=":229_w2" to="-230" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-256" to=":229_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":242_c0" to=":242_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":242_c1" to=":242_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":242_c2" to=":242_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":242_w0" to=":242_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":242_w0" to="295" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="243" to=":242_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":242_w1" to=":242_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":242_w1" to="-243" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-327" to=":242_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":242_w2" to=":242_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":242_w2" to="327" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-295" to=":242_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":249_c0" to=":249_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":249_c1" to=":249_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":249_c2" to=":249_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":249_c3" to=":249_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":249_w0" to=":249_c3" fromLane="0" toLane="0" tl="249" linkIndex="16" dir="s" state="M"/>
    <connection from=":249_w0" to="344" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-332" to=":249_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":249_w1" to=":249_c0" fromLane="0" toLane="0" tl="249" linkIndex="13" dir="s" state="M"/>
    <connection from=":249_w1" to="332" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-340" to=":249_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":249_w2" to=":249_c1" fromLane="0" toLane="0" tl="249" linkIndex="14" dir="s" state="M"/>
    <connection from=":249_w2" to="340" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="250" to=":249_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":249_w3" to=":249_c2" fromLane="0" toLane="0" tl="249" linkIndex="15" dir="s" state="M"/>
    <connection from=":249_w3" to="-250" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-344" to=":249_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":255_c0" to=":255_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":255_c1" to=":255_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":255_c2" to=":255_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":255_w0" to=":255_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":255_w0" to="346" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-350" to=":255_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":255_w1" to=":255_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":255_w1" to="350" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="256" to=":255_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":255_w2" to=":255_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":255_w2" to="-256" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-346" to=":255_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":274_w0" to="-275" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="275" to=":274_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":284_c0" to=":284_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":284_w0" to="-285" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-652" to=":284_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":284_w1" to=":284_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":284_w1" to="652" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="285" to=":284_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":292_c0" to=":292_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":292_c1" to=":292_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":292_c2" to=":292_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":292_c3" to=":292_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":292_w0" to=":292_c3" fromLane="0" toLane="0" tl="292" linkIndex="16" dir="s" state="M"/>
    <connection from=":292_w0" to="1965" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-358" to=":292_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":292_w1" to=":292_c0" fromLane="0" toLane="0" tl="292" linkIndex="13" dir="s" state="M"/>
    <connection from=":292_w1" to="358" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-372" to=":292_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":292_w2" to=":292_c1" fromLane="0" toLane="0" tl="292" linkIndex="14" dir="s" state="M"/>
    <connection from=":292_w2" to="372" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="293" to=":292_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":292_w3" to=":292_c2" fromLane="0" toLane="0" tl="292" linkIndex="15" dir="s" state="M"/>
    <connection from=":292_w3" to="-293" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1965" to=":292_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":294_c0" to=":294_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":294_c1" to=":294_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":294_c2" to=":294_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":294_c3" to=":294_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":294_w0" to=":294_c3" fromLane="0" toLane="0" tl="294" linkIndex="16" dir="s" state="M"/>
    <connection from=":294_w0" to="381" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-375" to=":294_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":294_w1" to=":294_c0" fromLane="0" toLane="0" tl="294" linkIndex="13" dir="s" state="M"/>
    <connection from=":294_w1" to="375" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="295" to=":294_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":294_w2" to=":294_c1" fromLane="0" toLane="0" tl="294" linkIndex="14" dir="s" state="M"/>
    <connection from=":294_w2" to="-295" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-379" to=":294_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":294_w3" to=":294_c2" fromLane="0" toLane="0" tl="294" linkIndex="15" dir="s" state="M"/>
    <connection from=":294_w3" to="379" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-381" to=":294_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":326_c0" to=":326_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":326_w0" to="1312" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="327" to=":326_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":326_w1" to=":326_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":326_w1" to="-327" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1312" to=":326_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":331_c0" to=":331_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":331_c1" to=":331_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":331_c2" to=":331_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":331_w0" to=":331_c2" fromLane="0" toLane="0" tl="331" linkIndex="9" dir="s" state="M"/>
    <connection from=":331_w0" to="387" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-389" to=":331_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":331_w1" to=":331_c0" fromLane="0" toLane="0" tl="331" linkIndex="7" dir="s" state="M"/>
    <connection from=":331_w1" to="389" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="332" to=":331_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":331_w2" to=":331_c1" fromLane="0" toLane="0" tl="331" linkIndex="8" dir="s" state="M"/>
    <connection from=":331_w2" to="-332" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-387" to=":331_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":339_c0" to=":339_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":339_w0" to="-340" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="358" to=":339_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":339_w1" to=":339_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":339_w1" to="-358" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="340" to=":339_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":343_c0" to=":343_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":343_c1" to=":343_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":343_c2" to=":343_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":343_w0" to=":343_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":343_w0" to="-344" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-396" to=":343_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":343_w1" to=":343_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":343_w1" to="396" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-438" to=":343_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":343_w2" to=":343_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":343_w2" to="438" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="344" to=":343_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":345_c0" to=":345_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":345_c1" to=":345_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":345_c2" to=":345_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":345_w0" to=":345_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":345_w0" to="669" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="346" to=":345_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":345_w1" to=":345_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":345_w1" to="-346" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-677" to=":345_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":345_w2" to=":345_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":345_w2" to="677" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-669" to=":345_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":349_c0" to=":349_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":349_w0" to="544" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="350" to=":349_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":349_w1" to=":349_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":349_w1" to="-350" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-544" to=":349_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":371_c0" to=":371_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":371_c1" to=":371_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":371_c2" to=":371_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":371_w0" to=":371_c2" fromLane="0" toLane="0" tl="371" linkIndex="9" dir="s" state="M"/>
    <connection from=":371_w0" to="-372" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1294" to=":371_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":371_w1" to=":371_c0" fromLane="0" toLane="0" tl="371" linkIndex="7" dir="s" state="M"/>
    <connection from=":371_w1" to="1294" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="652" to=":371_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":371_w2" to=":371_c1" fromLane="0" toLane="0" tl="371" linkIndex="8" dir="s" state="M"/>
    <connection from=":371_w2" to="-652" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="372" to=":371_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":374_c0" to=":374_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":374_w0" to="-1631" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="375" to=":374_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":374_w1" to=":374_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":374_w1" to="-375" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1631" to=":374_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":378_c0" to=":378_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":378_w0" to="-1969" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="379" to=":378_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":378_w1" to=":378_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":378_w1" to="-379" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1969" to=":378_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":380_w0" to="-381" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="381" to=":380_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":386_c0" to=":386_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":386_w0" to="-1739" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="387" to=":386_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":386_w1" to=":386_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":386_w1" to="-387" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1739" to=":386_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":388_w0" to="-389" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="389" to=":388_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":395_w0" to="-396" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="396" to=":395_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":4_c0" to=":4_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":4_c1" to=":4_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":4_c2" to=":4_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":4_w0" to=":4_c2" fromLane="0" toLane="0" tl="4" linkIndex="9" dir="s" state="M"/>
    <connection from=":4_w0" to="46" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="5" to=":4_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":4_w1" to=":4_c0" fromLane="0" toLane="0" tl="4" linkIndex="7" dir="s" state="M"/>
    <connection from=":4_w1" to="-5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-275" to=":4_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":4_w2" to=":4_c1" fromLane="0" toLane="0" tl="4" linkIndex="8" dir="s" state="M"/>
    <connection from=":4_w2" to="275" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-46" to=":4_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":437_w0" to="-438" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="438" to=":437_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":45_c0" to=":45_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":45_c1" to=":45_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":45_c2" to=":45_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":45_w0" to=":45_c2" fromLane="0" toLane="0" tl="45" linkIndex="11" dir="s" state="M"/>
    <connection from=":45_w0" to="52" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-62" to=":45_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":45_w1" to=":45_c0" fromLane="0" toLane="0" tl="45" linkIndex="9" dir="s" state="M"/>
    <connection from=":45_w1" to="62" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="46" to=":45_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":45_w2" to=":45_c1" fromLane="0" toLane="0" tl="45" linkIndex="10" dir="s" state="M"/>
    <connection from=":45_w2" to="-46" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-52" to=":45_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":51_w0" to="-52" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="52" to=":51_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":543_c0" to=":543_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":543_c1" to=":543_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":543_c2" to=":543_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":543_c3" to=":543_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":543_w0" to=":543_c3" fromLane="0" toLane="0" tl="543" linkIndex="18" dir="s" state="M"/>
    <connection from=":543_w0" to="953" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-959" to=":543_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":543_w1" to=":543_c0" fromLane="0" toLane="0" tl="543" linkIndex="15" dir="s" state="M"/>
    <connection from=":543_w1" to="959" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="544" to=":543_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":543_w2" to=":543_c1" fromLane="0" toLane="0" tl="543" linkIndex="16" dir="s" state="M"/>
    <connection from=":543_w2" to="-544" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-989" to=":543_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":543_w3" to=":543_c2" fromLane="0" toLane="0" tl="543" linkIndex="17" dir="s" state="M"/>
    <connection from=":543_w3" to="989" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-953" to=":543_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":61_c0" to=":61_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":61_c1" to=":61_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":61_c2" to=":61_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":61_c3" to=":61_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":61_w0" to=":61_c3" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":61_w0" to="224" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-230" to=":61_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":61_w1" to=":61_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":61_w1" to="230" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1851" to=":61_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":61_w2" to=":61_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":61_w2" to="1851" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="62" to=":61_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":61_w3" to=":61_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":61_w3" to="-62" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-224" to=":61_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":668_c0" to=":668_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":668_c1" to=":668_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":668_c2" to=":668_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":668_c3" to=":668_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":668_w0" to=":668_c3" fromLane="0" toLane="0" tl="668" linkIndex="17" dir="s" state="M"/>
    <connection from=":668_w0" to="806" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-802" to=":668_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":668_w1" to=":668_c0" fromLane="0" toLane="0" tl="668" linkIndex="14" dir="s" state="M"/>
    <connection from=":668_w1" to="802" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="669" to=":668_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":668_w2" to=":668_c1" fromLane="0" toLane="0" tl="668" linkIndex="15" dir="s" state="M"/>
    <connection from=":668_w2" to="-669" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-850" to=":668_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":668_w3" to=":668_c2" fromLane="0" toLane="0" tl="668" linkIndex="16" dir="s" state="M"/>
    <connection from=":668_w3" to="850" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-806" to=":668_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":676_c0" to=":676_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":676_c1" to=":676_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":676_c2" to=":676_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":676_w0" to=":676_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":676_w0" to="1156" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="677" to=":676_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":676_w1" to=":676_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":676_w1" to="-677" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1154" to=":676_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":676_w2" to=":676_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":676_w2" to="1154" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1156" to=":676_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":72_c0" to=":72_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":72_c1" to=":72_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":72_c2" to=":72_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":72_c3" to=":72_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":72_w0" to=":72_c3" fromLane="0" toLane="0" tl="72" linkIndex="16" dir="s" state="M"/>
    <connection from=":72_w0" to="-73" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-85" to=":72_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":72_w1" to=":72_c0" fromLane="0" toLane="0" tl="72" linkIndex="13" dir="s" state="M"/>
    <connection from=":72_w1" to="85" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-83" to=":72_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":72_w2" to=":72_c1" fromLane="0" toLane="0" tl="72" linkIndex="14" dir="s" state="M"/>
    <connection from=":72_w2" to="83" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-107" to=":72_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":72_w3" to=":72_c2" fromLane="0" toLane="0" tl="72" linkIndex="15" dir="s" state="M"/>
    <connection from=":72_w3" to="107" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="73" to=":72_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":801_c0" to=":801_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":801_c1" to=":801_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":801_c2" to=":801_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":801_w0" to=":801_c2" fromLane="0" toLane="0" tl="801" linkIndex="8" dir="s" state="M"/>
    <connection from=":801_w0" to="1033" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="953" to=":801_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":801_w1" to=":801_c0" fromLane="0" toLane="0" tl="801" linkIndex="6" dir="s" state="M"/>
    <connection from=":801_w1" to="-953" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="802" to=":801_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":801_w2" to=":801_c1" fromLane="0" toLane="0" tl="801" linkIndex="7" dir="s" state="M"/>
    <connection from=":801_w2" to="-802" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1033" to=":801_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":805_w0" to="-806" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="806" to=":805_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":82_w0" to="-83" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="83" to=":82_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":84_w0" to="-85" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="85" to=":84_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":849_w0" to="-850" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="850" to=":849_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":958_c0" to=":958_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":958_c1" to=":958_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":958_c2" to=":958_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":958_c3" to=":958_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":958_w0" to=":958_c3" fromLane="0" toLane="0" tl="958" linkIndex="18" dir="s" state="M"/>
    <connection from=":958_w0" to="1184" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1160" to=":958_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":958_w1" to=":958_c0" fromLane="0" toLane="0" tl="958" linkIndex="15" dir="s" state="M"/>
    <connection from=":958_w1" to="1160" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1180" to=":958_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":958_w2" to=":958_c1" fromLane="0" toLane="0" tl="958" linkIndex="16" dir="s" state="M"/>
    <connection from=":958_w2" to="1180" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="959" to=":958_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":958_w3" to=":958_c2" fromLane="0" toLane="0" tl="958" linkIndex="17" dir="s" state="M"/>
    <connection from=":958_w3" to="-959" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1184" to=":958_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":988_w0" to="-989" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="989" to=":988_w0" fromLane="0" toLane="0" dir="s" state="M"/>
</net>
