<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-20T20:43:11.862349+00:00 by Eclipse SUMO netgenerate 1.28.0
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
        <output-file value="results/unseen_screen/networks/screen_300.net.xml"/>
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
        <seed value="300"/>
    </random_number>

</netgenerateConfiguration>
-->

<net version="1.20" junctionCornerDetail="5" walkingareas="true" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="196.72,647.74" convBoundary="0.00,0.00,836.13,1109.20" origBoundary="-196.72,-647.74,639.42,461.46" projParameter="!"/>

    <edge id=":1_0" function="internal">
        <lane id=":1_0_0" index="0" disallow="pedestrian" speed="10.09" length="12.89" shape="197.22,659.09 195.84,654.63 193.57,651.24 190.41,648.89 190.21,648.83"/>
    </edge>
    <edge id=":1_1" function="internal">
        <lane id=":1_1_0" index="0" disallow="pedestrian" speed="13.89" length="24.81" shape="197.22,659.09 195.68,652.78 194.27,647.59 193.67,641.94 194.56,634.30"/>
        <lane id=":1_1_1" index="1" disallow="pedestrian" speed="13.89" length="24.81" shape="197.22,659.09 196.18,652.83 195.86,647.76 196.35,642.32 197.70,634.94"/>
    </edge>
    <edge id=":1_3" function="internal">
        <lane id=":1_3_0" index="0" disallow="pedestrian" speed="9.25" length="6.14" shape="197.22,659.09 197.08,653.42 197.28,652.99"/>
    </edge>
    <edge id=":1_14" function="internal">
        <lane id=":1_14_0" index="0" disallow="pedestrian" speed="10.09" length="4.04" shape="190.21,648.83 186.36,647.60"/>
    </edge>
    <edge id=":1_15" function="internal">
        <lane id=":1_15_0" index="0" disallow="pedestrian" speed="9.25" length="15.28" shape="197.28,652.99 199.05,649.28 203.15,646.68 209.38,645.61"/>
    </edge>
    <edge id=":1_4" function="internal">
        <lane id=":1_4_0" index="0" disallow="pedestrian" speed="7.33" length="8.19" shape="209.64,652.01 205.16,652.58 202.12,653.85 201.88,654.14"/>
    </edge>
    <edge id=":1_5" function="internal">
        <lane id=":1_5_0" index="0" disallow="pedestrian" speed="13.89" length="23.83" shape="209.64,652.01 202.40,651.76 197.26,650.62 192.50,649.07 186.36,647.60"/>
    </edge>
    <edge id=":1_6" function="internal">
        <lane id=":1_6_0" index="0" disallow="pedestrian" speed="9.11" length="5.17" shape="209.51,648.81 204.37,648.29"/>
    </edge>
    <edge id=":1_16" function="internal">
        <lane id=":1_16_0" index="0" disallow="pedestrian" speed="7.33" length="4.84" shape="201.88,654.14 200.52,655.82 200.37,658.49"/>
    </edge>
    <edge id=":1_17" function="internal">
        <lane id=":1_17_0" index="0" disallow="pedestrian" speed="9.11" length="17.01" shape="204.37,648.29 203.23,648.17 199.17,645.65 197.33,641.24 197.70,634.94"/>
    </edge>
    <edge id=":1_7" function="internal">
        <lane id=":1_7_0" index="0" disallow="pedestrian" speed="6.29" length="5.62" shape="203.97,636.22 203.80,639.04 204.63,641.01 205.20,641.36"/>
    </edge>
    <edge id=":1_8" function="internal">
        <lane id=":1_8_0" index="0" disallow="pedestrian" speed="13.89" length="22.84" shape="203.97,636.22 202.20,642.98 200.63,647.82 199.83,652.42 200.37,658.49"/>
    </edge>
    <edge id=":1_9" function="internal">
        <lane id=":1_9_0" index="0" disallow="pedestrian" speed="9.80" length="5.19" shape="200.83,635.58 199.21,640.51"/>
    </edge>
    <edge id=":1_18" function="internal">
        <lane id=":1_18_0" index="0" disallow="pedestrian" speed="6.29" length="4.28" shape="205.20,641.36 206.44,642.13 209.24,642.42"/>
    </edge>
    <edge id=":1_19" function="internal">
        <lane id=":1_19_0" index="0" disallow="pedestrian" speed="9.80" length="16.06" shape="199.21,640.51 198.86,641.58 195.79,645.58 191.62,647.59 186.36,647.60"/>
    </edge>
    <edge id=":1_10" function="internal">
        <lane id=":1_10_0" index="0" disallow="pedestrian" speed="8.04" length="9.95" shape="186.90,644.45 189.41,644.16 191.52,642.37 193.24,639.09 193.49,638.17"/>
    </edge>
    <edge id=":1_11" function="internal">
        <lane id=":1_11_0" index="0" disallow="pedestrian" speed="13.89" length="22.57" shape="186.90,644.45 192.97,644.90 197.57,644.23 202.41,643.17 209.24,642.42"/>
        <lane id=":1_11_1" index="1" disallow="pedestrian" speed="13.89" length="22.57" shape="186.90,644.45 192.99,645.40 197.62,645.83 202.51,645.86 209.38,645.61"/>
    </edge>
    <edge id=":1_13" function="internal">
        <lane id=":1_13_0" index="0" disallow="pedestrian" speed="11.16" length="5.98" shape="186.90,644.45 191.94,646.04 192.50,646.45"/>
    </edge>
    <edge id=":1_20" function="internal">
        <lane id=":1_20_0" index="0" disallow="pedestrian" speed="8.04" length="4.01" shape="193.49,638.17 194.56,634.30"/>
    </edge>
    <edge id=":1_21" function="internal">
        <lane id=":1_21_0" index="0" disallow="pedestrian" speed="11.16" length="14.87" shape="192.50,646.45 195.86,648.91 198.67,653.06 200.37,658.49"/>
    </edge>
    <edge id=":1_c0" function="crossing" crossingEdges="3 -3">
        <lane id=":1_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="201.57,656.23 195.28,657.42" outlineShape="201.94,658.20 195.65,659.38 194.92,656.64 194.42,655.54 194.91,655.45 201.20,654.27 203.59,654.89 203.48,654.93 202.45,655.81 201.93,656.89"/>
    </edge>
    <edge id=":1_c1" function="crossing" crossingEdges="11 -11">
        <lane id=":1_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="207.18,640.90 207.71,653.69" outlineShape="209.18,640.82 209.71,653.61 207.11,653.83 205.73,654.13 205.71,653.77 205.18,640.98 205.53,638.93 205.99,639.84 206.75,640.43 207.81,640.75"/>
    </edge>
    <edge id=":1_c2" function="crossing" crossingEdges="9 -9">
        <lane id=":1_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="192.60,635.94 205.14,638.50" outlineShape="193.00,633.98 205.54,636.54 205.39,637.90 205.54,639.00 205.99,639.84 206.75,640.43 204.74,640.46 192.20,637.90 191.95,637.85 192.29,636.88"/>
    </edge>
    <edge id=":1_c3" function="crossing" crossingEdges="35 -35">
        <lane id=":1_c3_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="188.07,649.52 189.14,643.21" outlineShape="186.10,649.18 187.17,642.87 188.41,642.81 189.54,642.18 190.56,640.98 191.11,643.54 190.04,649.85 189.92,650.53 188.55,649.84"/>
    </edge>
    <edge id=":1_w0" function="walkingarea">
        <lane id=":1_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.64" width="4.00" shape="186.10,649.18 185.76,651.15 193.68,659.75 195.65,659.38 194.92,656.64 193.85,654.31 192.43,652.40 190.66,650.91 188.55,649.84"/>
    </edge>
    <edge id=":1_w1" function="walkingarea">
        <lane id=":1_w1_0" index="0" allow="pedestrian" speed="2.78" length="5.59" width="4.00" shape="201.94,658.20 203.91,657.83 209.79,655.61 209.71,653.61 207.11,653.83 205.04,654.28 203.48,654.93 202.45,655.81 201.93,656.89"/>
    </edge>
    <edge id=":1_w2" function="walkingarea">
        <lane id=":1_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.35" width="4.00" shape="209.18,640.82 209.09,638.82 207.50,636.94 205.54,636.54 205.39,637.90 205.54,639.00 205.99,639.84 206.75,640.43 207.81,640.75"/>
    </edge>
    <edge id=":1_w3" function="walkingarea">
        <lane id=":1_w3_0" index="0" allow="pedestrian" speed="2.78" length="6.61" width="4.00" shape="193.00,633.98 191.04,633.58 187.50,640.90 187.17,642.87 188.41,642.81 189.54,642.18 190.56,640.98 191.48,639.21 192.29,636.88"/>
    </edge>
    <edge id=":10_0" function="internal">
        <lane id=":10_0_0" index="0" disallow="pedestrian" speed="6.29" length="5.60" shape="332.78,652.26 330.10,651.43 327.99,651.76 327.52,652.22"/>
    </edge>
    <edge id=":10_1" function="internal">
        <lane id=":10_1_0" index="0" disallow="pedestrian" speed="13.89" length="20.35" shape="332.78,652.26 327.55,649.75 323.79,648.28 319.86,647.65 314.12,647.68"/>
        <lane id=":10_1_1" index="1" disallow="pedestrian" speed="13.89" length="20.35" shape="334.15,649.37 328.51,646.67 324.44,645.10 320.19,644.44 313.98,644.48"/>
    </edge>
    <edge id=":10_7" function="internal">
        <lane id=":10_7_0" index="0" disallow="pedestrian" speed="6.29" length="4.28" shape="327.52,652.22 326.46,653.24 325.50,655.88"/>
    </edge>
    <edge id=":10_3" function="internal">
        <lane id=":10_3_0" index="0" disallow="pedestrian" speed="13.89" length="23.86" shape="313.72,638.09 320.78,638.59 325.61,640.49 329.95,643.29 335.53,646.48"/>
    </edge>
    <edge id=":10_4" function="internal">
        <lane id=":10_4_0" index="0" disallow="pedestrian" speed="8.62" length="4.67" shape="313.85,641.28 318.48,641.94"/>
    </edge>
    <edge id=":10_8" function="internal">
        <lane id=":10_8_0" index="0" disallow="pedestrian" speed="8.62" length="15.09" shape="318.48,641.94 318.70,641.98 321.74,644.53 322.96,648.95 322.37,655.23"/>
    </edge>
    <edge id=":10_5" function="internal">
        <lane id=":10_5_0" index="0" disallow="pedestrian" speed="6.43" length="6.11" shape="319.24,654.58 319.48,651.46 318.70,649.27 318.17,648.89"/>
    </edge>
    <edge id=":10_6" function="internal">
        <lane id=":10_6_0" index="0" disallow="pedestrian" speed="9.11" length="18.08" shape="319.24,654.58 321.38,648.67 324.80,645.35 329.52,644.62 331.66,645.28"/>
    </edge>
    <edge id=":10_9" function="internal">
        <lane id=":10_9_0" index="0" disallow="pedestrian" speed="6.43" length="4.35" shape="318.17,648.89 316.92,648.01 314.12,647.68"/>
    </edge>
    <edge id=":10_10" function="internal">
        <lane id=":10_10_0" index="0" disallow="pedestrian" speed="9.11" length="4.04" shape="331.66,645.28 335.53,646.48"/>
    </edge>
    <edge id=":10_c0" function="crossing" crossingEdges="55 -55">
        <lane id=":10_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="334.40,644.17 330.29,652.85" outlineShape="336.21,645.03 332.10,653.71 330.82,653.23 329.72,653.12 328.79,653.36 328.04,653.95 328.48,651.99 332.60,643.32 332.68,643.15"/>
    </edge>
    <edge id=":10_c1" function="crossing" crossingEdges="-11 11">
        <lane id=":10_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="316.18,649.19 315.65,636.40" outlineShape="314.18,649.28 313.65,636.49 317.58,634.67 313.57,634.49 313.65,636.39 317.65,636.32 318.18,649.11 317.73,651.34 317.33,650.43 316.60,649.75 315.55,649.36"/>
    </edge>
    <edge id=":10_c2" function="crossing" crossingEdges="51 -51">
        <lane id=":10_c2_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="327.48,654.25 318.08,652.30" outlineShape="327.07,656.21 317.67,654.26 317.87,652.68 317.76,651.41 317.33,650.43 316.88,650.01 318.48,650.34 327.88,652.29 329.80,653.13 328.79,653.36 328.04,653.95 327.47,654.90"/>
    </edge>
    <edge id=":10_w0" function="walkingarea">
        <lane id=":10_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.35" width="4.00" shape="327.07,656.21 329.03,656.61 331.24,655.51 332.10,653.71 330.82,653.23 329.72,653.12 328.79,653.36 328.04,653.95 327.47,654.90"/>
    </edge>
    <edge id=":10_w1" function="walkingarea">
        <lane id=":10_w1_0" index="0" allow="pedestrian" speed="2.78" length="15.71" width="4.00" shape="336.21,645.03 337.07,643.22 332.88,641.06 329.18,638.96 325.68,637.10 322.09,635.62 318.15,634.70 313.57,634.49 313.65,636.49 318.75,636.59 322.43,637.33 325.36,638.63 328.20,640.41 331.59,642.57"/>
    </edge>
    <edge id=":10_w2" function="walkingarea">
        <lane id=":10_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.64" width="4.00" shape="314.18,649.28 314.27,651.28 315.71,653.85 317.67,654.26 317.87,652.68 317.76,651.41 317.33,650.43 316.60,649.75 315.55,649.36"/>
    </edge>
    <edge id=":121_0" function="internal">
        <lane id=":121_0_0" index="0" disallow="pedestrian" speed="13.89" length="12.99" shape="357.80,377.58 355.91,374.20 354.53,371.81 352.67,369.97 349.37,368.20"/>
    </edge>
    <edge id=":121_1" function="internal">
        <lane id=":121_1_0" index="0" disallow="pedestrian" speed="7.79" length="17.18" shape="357.80,377.58 355.82,372.99 356.09,369.41 358.59,366.84 363.35,365.29"/>
    </edge>
    <edge id=":121_2" function="internal">
        <lane id=":121_2_0" index="0" disallow="pedestrian" speed="6.21" length="6.19" shape="363.91,368.44 361.02,369.39 359.49,370.95 359.42,371.91"/>
    </edge>
    <edge id=":121_3" function="internal">
        <lane id=":121_3_0" index="0" disallow="pedestrian" speed="13.89" length="14.93" shape="363.91,368.44 359.56,369.35 356.46,369.89 353.45,369.64 349.37,368.20"/>
    </edge>
    <edge id=":121_7" function="internal">
        <lane id=":121_7_0" index="0" disallow="pedestrian" speed="6.21" length="4.26" shape="359.42,371.91 359.33,373.12 360.54,375.92"/>
    </edge>
    <edge id=":121_4" function="internal">
        <lane id=":121_4_0" index="0" disallow="pedestrian" speed="13.87" length="12.10" shape="351.94,362.33 354.98,363.35 357.22,363.41 359.54,362.88 362.79,362.14"/>
        <lane id=":121_4_1" index="1" disallow="pedestrian" speed="13.89" length="12.10" shape="350.66,365.26 354.21,366.50 356.84,366.65 359.55,366.11 363.35,365.29"/>
    </edge>
    <edge id=":121_6" function="internal">
        <lane id=":121_6_0" index="0" disallow="pedestrian" speed="13.89" length="4.32" shape="350.66,365.26 354.48,367.28"/>
    </edge>
    <edge id=":121_8" function="internal">
        <lane id=":121_8_0" index="0" disallow="pedestrian" speed="13.89" length="10.63" shape="354.48,367.28 356.68,369.35 358.33,372.04 360.54,375.92"/>
    </edge>
    <edge id=":121_c0" function="crossing" crossingEdges="-271 271">
        <lane id=":121_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="360.86,373.38 355.40,376.70" outlineShape="361.90,375.08 356.44,378.41 356.35,378.46 356.44,378.41 355.18,376.20 354.51,374.90 354.36,374.99 359.82,371.67 361.78,370.96 361.19,371.72 361.02,372.65 361.26,373.78"/>
    </edge>
    <edge id=":121_c1" function="crossing" crossingEdges="150 -150">
        <lane id=":121_c1_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="360.54,360.92 362.22,370.37" outlineShape="362.50,360.57 364.19,370.02 364.21,370.11 364.19,370.02 362.78,370.40 361.78,370.96 361.19,371.72 361.02,372.65 360.25,370.72 358.57,361.27 358.61,361.51 358.77,361.47 360.39,361.03"/>
    </edge>
    <edge id=":121_c2" function="crossing" crossingEdges="-122 122">
        <lane id=":121_c2_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="350.57,370.46 354.41,361.67" outlineShape="348.69,369.75 352.62,360.77 354.55,361.59 356.09,361.87 356.52,361.84 352.21,371.70 350.95,370.78"/>
    </edge>
    <edge id=":121_w0" function="walkingarea">
        <lane id=":121_w0_0" index="0" allow="pedestrian" speed="2.78" length="7.10" width="4.00" shape="348.73,369.66 347.93,371.50 354.73,379.45 356.44,378.41 355.18,376.20 354.28,374.45 353.45,373.05 352.43,371.86 350.95,370.78"/>
    </edge>
    <edge id=":121_w1" function="walkingarea">
        <lane id=":121_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.36" width="4.00" shape="361.90,375.08 363.61,374.04 364.54,371.99 364.19,370.02 362.78,370.40 361.78,370.96 361.19,371.72 361.02,372.65 361.26,373.78"/>
    </edge>
    <edge id=":121_w2" function="walkingarea">
        <lane id=":121_w2_0" index="0" allow="pedestrian" speed="2.78" length="5.97" width="4.00" shape="362.50,360.57 362.15,358.60 353.38,359.03 352.58,360.87 354.55,361.59 356.09,361.87 357.41,361.79 358.77,361.47 360.39,361.03"/>
    </edge>
    <edge id=":149_0" function="internal">
        <lane id=":149_0_0" index="0" disallow="pedestrian" speed="6.94" length="5.71" shape="463.71,357.86 462.74,354.88 461.30,352.88 461.20,352.83"/>
    </edge>
    <edge id=":149_1" function="internal">
        <lane id=":149_1_0" index="0" disallow="pedestrian" speed="11.24" length="14.40" shape="463.71,357.86 463.37,353.31 464.33,349.09 466.58,345.19 467.29,344.47"/>
    </edge>
    <edge id=":149_6" function="internal">
        <lane id=":149_6_0" index="0" disallow="pedestrian" speed="6.94" length="4.47" shape="461.20,352.83 459.37,351.87 456.96,351.85"/>
    </edge>
    <edge id=":149_7" function="internal">
        <lane id=":149_7_0" index="0" disallow="pedestrian" speed="11.24" length="4.02" shape="467.29,344.47 470.12,341.62"/>
    </edge>
    <edge id=":149_2" function="internal">
        <lane id=":149_2_0" index="0" disallow="pedestrian" speed="9.64" length="8.76" shape="474.16,346.58 470.65,349.73 468.26,352.55 468.10,352.86"/>
    </edge>
    <edge id=":149_3" function="internal">
        <lane id=":149_3_0" index="0" disallow="pedestrian" speed="13.89" length="17.38" shape="472.14,344.10 468.16,347.37 465.22,349.43 461.94,350.77 456.96,351.85"/>
    </edge>
    <edge id=":149_8" function="internal">
        <lane id=":149_8_0" index="0" disallow="pedestrian" speed="9.64" length="4.62" shape="468.10,352.86 466.99,355.04 466.84,357.20"/>
    </edge>
    <edge id=":149_4" function="internal">
        <lane id=":149_4_0" index="0" disallow="pedestrian" speed="13.89" length="15.16" shape="455.84,345.55 460.34,345.05 463.56,344.85 466.49,344.02 470.12,341.62"/>
    </edge>
    <edge id=":149_5" function="internal">
        <lane id=":149_5_0" index="0" disallow="pedestrian" speed="8.36" length="3.48" shape="456.40,348.70 459.88,348.68"/>
    </edge>
    <edge id=":149_9" function="internal">
        <lane id=":149_9_0" index="0" disallow="pedestrian" speed="8.36" length="11.74" shape="459.88,348.68 460.19,348.67 463.19,350.08 465.41,352.93 466.84,357.20"/>
    </edge>
    <edge id=":149_c0" function="crossing" crossingEdges="163 -163">
        <lane id=":149_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="468.00,354.92 461.73,356.23" outlineShape="468.41,356.88 462.14,358.18 461.69,356.54 461.10,355.24 460.48,354.44 470.39,352.38 469.78,353.10 468.88,354.52 468.42,355.78"/>
    </edge>
    <edge id=":149_c1" function="crossing" crossingEdges="171 -171">
        <lane id=":149_c1_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="467.56,341.64 473.62,349.08" outlineShape="469.11,340.38 475.17,347.82 475.23,347.90 475.17,347.82 472.93,349.74 472.18,350.48 465.72,342.54 466.70,342.09"/>
    </edge>
    <edge id=":149_c2" function="crossing" crossingEdges="-150 150">
        <lane id=":149_c2_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="459.21,353.08 457.53,343.63" outlineShape="457.24,353.43 455.56,343.98 455.54,343.88 455.56,343.98 458.58,343.59 459.54,343.54 459.50,343.27 461.18,352.73 460.99,355.11 460.35,354.28 459.46,353.66 458.43,353.37"/>
    </edge>
    <edge id=":149_w0" function="walkingarea">
        <lane id=":149_w0_0" index="0" allow="pedestrian" speed="2.78" length="4.05" width="4.00" shape="457.24,353.43 457.59,355.40 460.18,358.59 462.14,358.18 461.69,356.54 461.10,355.24 460.35,354.28 459.46,353.66 458.43,353.37"/>
    </edge>
    <edge id=":149_w1" function="walkingarea">
        <lane id=":149_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.94" width="4.00" shape="468.41,356.88 470.37,356.47 476.43,349.37 475.17,347.82 472.93,349.74 471.13,351.50 469.78,353.10 468.88,354.52 468.42,355.78"/>
    </edge>
    <edge id=":149_w2" function="walkingarea">
        <lane id=":149_w2_0" index="0" allow="pedestrian" speed="2.78" length="8.69" width="4.00" shape="469.11,340.38 467.85,338.82 455.21,342.01 455.56,343.98 458.58,343.59 460.93,343.48 462.88,343.37 464.71,343.00 466.70,342.09"/>
    </edge>
    <edge id=":162_0" function="internal">
        <lane id=":162_0_0" index="0" disallow="pedestrian" speed="13.89" length="26.40" shape="489.85,467.66 491.61,474.00 493.42,479.39 494.71,485.44 494.88,493.72"/>
        <lane id=":162_0_1" index="1" disallow="pedestrian" speed="13.89" length="26.40" shape="489.85,467.66 491.11,474.01 491.82,479.41 492.00,485.41 491.69,493.54"/>
    </edge>
    <edge id=":162_2" function="internal">
        <lane id=":162_2_0" index="0" disallow="pedestrian" speed="8.48" length="19.98" shape="489.85,467.66 490.40,473.90 489.02,478.15 485.72,480.42 480.49,480.71"/>
    </edge>
    <edge id=":162_3" function="internal">
        <lane id=":162_3_0" index="0" disallow="pedestrian" speed="6.24" length="5.95" shape="481.21,474.35 484.16,474.27 486.06,473.24 486.39,472.46"/>
    </edge>
    <edge id=":162_4" function="internal">
        <lane id=":162_4_0" index="0" disallow="pedestrian" speed="11.02" length="26.66" shape="481.21,474.35 487.58,476.19 491.97,480.03 494.41,485.88 494.88,493.72"/>
        <lane id=":162_4_1" index="1" disallow="pedestrian" speed="9.98" length="21.71" shape="480.85,477.53 485.91,479.03 489.40,482.20 491.33,487.03 491.69,493.54"/>
    </edge>
    <edge id=":162_8" function="internal">
        <lane id=":162_8_0" index="0" disallow="pedestrian" speed="6.24" length="4.27" shape="486.39,472.46 486.91,471.25 486.72,468.31"/>
    </edge>
    <edge id=":162_6" function="internal">
        <lane id=":162_6_0" index="0" disallow="pedestrian" speed="8.18" length="14.23" shape="488.49,493.35 488.15,489.59 486.64,486.76 483.97,484.86 480.12,483.89"/>
    </edge>
    <edge id=":162_7" function="internal">
        <lane id=":162_7_0" index="0" disallow="pedestrian" speed="13.89" length="25.20" shape="488.49,493.35 488.75,486.61 488.59,480.76 487.94,474.95 486.72,468.31"/>
    </edge>
    <edge id=":162_c0" function="crossing" crossingEdges="-163 163">
        <lane id=":162_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="485.56,470.59 491.83,469.29" outlineShape="485.06,468.66 491.42,467.33 492.38,471.22 492.24,471.25 485.97,472.55 483.91,472.54 484.70,472.00 485.17,471.17 485.32,470.05"/>
    </edge>
    <edge id=":162_c1" function="crossing" crossingEdges="188 -188">
        <lane id=":162_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="481.93,485.71 483.38,472.99" outlineShape="479.94,485.48 481.39,472.76 482.81,472.80 483.91,472.54 484.70,472.00 485.17,471.17 485.37,473.21 483.92,485.93 483.84,486.65 482.18,485.93"/>
    </edge>
    <edge id=":162_c2" function="crossing" crossingEdges="184 -184">
        <lane id=":162_c2_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="496.59,491.82 487.01,491.27" outlineShape="496.48,493.82 486.89,493.26 486.79,493.26 486.89,493.26 486.81,491.12 486.30,489.31 486.24,489.22 496.54,489.81"/>
    </edge>
    <edge id=":162_w0" function="walkingarea">
        <lane id=":162_w0_0" index="0" allow="pedestrian" speed="2.78" length="17.50" width="4.00" shape="496.48,493.82 498.47,493.93 498.44,489.14 497.86,484.67 496.91,480.35 495.73,476.06 494.50,471.63 493.38,466.92 491.42,467.33 492.80,472.94 494.13,477.07 495.27,480.48 496.12,483.90 496.56,488.10"/>
    </edge>
    <edge id=":162_w1" function="walkingarea">
        <lane id=":162_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.35" width="4.00" shape="485.16,468.64 483.20,469.04 481.62,470.77 481.39,472.76 482.81,472.80 483.91,472.54 484.70,472.00 485.17,471.17 485.32,470.05"/>
    </edge>
    <edge id=":162_w2" function="walkingarea">
        <lane id=":162_w2_0" index="0" allow="pedestrian" speed="2.78" length="6.36" width="4.00" shape="479.94,485.48 479.72,487.47 484.90,493.15 486.89,493.26 486.81,491.12 486.30,489.31 485.36,487.84 483.98,486.72 482.18,485.93"/>
    </edge>
    <edge id=":170_0" function="internal">
        <lane id=":170_0_0" index="0" disallow="pedestrian" speed="6.30" length="5.56" shape="558.79,285.90 557.22,283.59 555.37,282.53 554.74,282.59"/>
    </edge>
    <edge id=":170_1" function="internal">
        <lane id=":170_1_0" index="0" disallow="pedestrian" speed="13.89" length="18.56" shape="558.79,285.90 556.41,280.93 554.71,277.55 552.71,274.36 549.42,269.96"/>
    </edge>
    <edge id=":170_2" function="internal">
        <lane id=":170_2_0" index="0" disallow="pedestrian" speed="8.71" length="5.06" shape="558.79,285.90 557.26,281.08"/>
    </edge>
    <edge id=":170_13" function="internal">
        <lane id=":170_13_0" index="0" disallow="pedestrian" speed="6.30" length="4.28" shape="554.74,282.59 553.25,282.72 550.86,284.16"/>
    </edge>
    <edge id=":170_14" function="internal">
        <lane id=":170_14_0" index="0" disallow="pedestrian" speed="8.71" length="16.03" shape="557.26,281.08 557.00,280.26 557.81,275.93 561.20,272.91 567.18,271.21"/>
    </edge>
    <edge id=":170_3" function="internal">
        <lane id=":170_3_0" index="0" disallow="pedestrian" speed="6.57" length="11.44" shape="567.64,274.38 564.87,275.29 563.43,277.05 563.32,279.65 564.54,283.09"/>
    </edge>
    <edge id=":170_4" function="internal">
        <lane id=":170_4_0" index="0" disallow="pedestrian" speed="13.89" length="20.25" shape="567.64,274.38 562.02,275.63 558.47,277.49 555.30,280.24 550.86,284.16"/>
        <lane id=":170_4_1" index="1" disallow="pedestrian" speed="13.89" length="20.25" shape="567.64,274.38 561.62,275.22 557.46,276.17 553.68,278.05 548.84,281.67"/>
    </edge>
    <edge id=":170_6" function="internal">
        <lane id=":170_6_0" index="0" disallow="pedestrian" speed="11.86" length="19.59" shape="567.64,274.38 561.51,274.82 556.43,274.23 552.40,272.61 549.42,269.96"/>
    </edge>
    <edge id=":170_7" function="internal">
        <lane id=":170_7_0" index="0" disallow="pedestrian" speed="10.83" length="12.22" shape="551.95,267.99 554.32,270.02 557.64,271.23 561.93,271.63 563.19,271.53"/>
    </edge>
    <edge id=":170_8" function="internal">
        <lane id=":170_8_0" index="0" disallow="pedestrian" speed="13.89" length="19.21" shape="551.95,267.99 555.35,272.55 557.43,275.85 559.20,279.35 561.67,284.49"/>
    </edge>
    <edge id=":170_9" function="internal">
        <lane id=":170_9_0" index="0" disallow="pedestrian" speed="8.50" length="3.86" shape="551.95,267.99 553.74,271.41"/>
    </edge>
    <edge id=":170_15" function="internal">
        <lane id=":170_15_0" index="0" disallow="pedestrian" speed="10.83" length="4.01" shape="563.19,271.53 567.18,271.21"/>
    </edge>
    <edge id=":170_16" function="internal">
        <lane id=":170_16_0" index="0" disallow="pedestrian" speed="8.50" length="12.00" shape="553.74,271.41 553.82,274.83 552.19,278.25 548.84,281.67"/>
    </edge>
    <edge id=":170_10" function="internal">
        <lane id=":170_10_0" index="0" disallow="pedestrian" speed="7.11" length="10.80" shape="546.82,279.19 549.22,276.79 550.46,274.45 550.53,272.17 549.42,269.96"/>
    </edge>
    <edge id=":170_11" function="internal">
        <lane id=":170_11_0" index="0" disallow="pedestrian" speed="13.89" length="22.29" shape="546.82,279.19 551.88,275.48 556.20,273.37 560.92,272.17 567.18,271.21"/>
    </edge>
    <edge id=":170_12" function="internal">
        <lane id=":170_12_0" index="0" disallow="pedestrian" speed="8.51" length="19.01" shape="546.82,279.19 551.03,276.85 554.91,276.95 558.46,279.50 561.67,284.49"/>
    </edge>
    <edge id=":170_c0" function="crossing" crossingEdges="192 -192">
        <lane id=":170_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="565.10,280.59 556.48,284.81" outlineShape="565.98,282.39 557.35,286.60 556.65,285.44 555.86,284.67 554.99,284.27 554.03,284.26 555.60,283.01 564.22,278.79 565.00,278.41 564.94,279.12 565.25,280.61"/>
    </edge>
    <edge id=":170_c1" function="crossing" crossingEdges="200 -200">
        <lane id=":170_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="564.98,269.91 565.88,276.24" outlineShape="566.96,269.63 567.86,275.96 566.51,276.33 565.57,276.97 565.04,277.90 564.98,278.58 563.91,276.53 563.00,270.19 562.97,269.98 563.65,269.97"/>
    </edge>
    <edge id=":170_c2" function="crossing" crossingEdges="190 -190">
        <lane id=":170_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="549.38,272.52 554.44,268.59" outlineShape="548.16,270.94 553.21,267.01 554.48,268.23 556.16,269.14 556.77,269.31 555.66,270.17 550.61,274.10 548.40,275.01 548.78,274.25 548.97,273.11 548.77,272.00"/>
    </edge>
    <edge id=":170_c3" function="crossing" crossingEdges="-171 171">
        <lane id=":170_c3_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="553.42,284.14 547.36,276.69" outlineShape="551.87,285.40 545.81,277.95 547.20,276.68 548.19,275.44 548.47,274.89 548.91,275.43 554.97,282.87 555.93,284.73 554.99,284.27 554.03,284.26 552.99,284.64"/>
    </edge>
    <edge id=":170_w0" function="walkingarea">
        <lane id=":170_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.35" width="4.00" shape="551.87,285.40 553.13,286.95 555.56,287.48 557.35,286.60 556.65,285.44 555.86,284.67 554.99,284.27 554.03,284.26 552.99,284.64"/>
    </edge>
    <edge id=":170_w1" function="walkingarea">
        <lane id=":170_w1_0" index="0" allow="pedestrian" speed="2.78" length="4.08" width="4.00" shape="565.98,282.39 567.77,281.51 568.15,277.94 567.86,275.96 566.51,276.33 565.57,276.97 565.04,277.90 564.94,279.12 565.25,280.61"/>
    </edge>
    <edge id=":170_w2" function="walkingarea">
        <lane id=":170_w2_0" index="0" allow="pedestrian" speed="2.78" length="8.67" width="4.00" shape="566.96,269.63 566.67,267.65 554.79,265.79 553.21,267.01 554.48,268.23 556.16,269.14 558.25,269.73 560.74,270.01 563.65,269.97"/>
    </edge>
    <edge id=":170_w3" function="walkingarea">
        <lane id=":170_w3_0" index="0" allow="pedestrian" speed="2.78" length="4.43" width="4.00" shape="548.16,270.94 546.58,272.17 544.54,276.40 545.81,277.95 547.20,276.68 548.19,275.44 548.78,274.25 548.97,273.11 548.77,272.00"/>
    </edge>
    <edge id=":175_0" function="internal">
        <lane id=":175_0_0" index="0" disallow="pedestrian" speed="11.50" length="17.92" shape="441.43,816.12 437.54,810.84 433.29,807.33 428.67,805.59 427.75,805.60"/>
    </edge>
    <edge id=":175_1" function="internal">
        <lane id=":175_1_0" index="0" disallow="pedestrian" speed="13.89" length="27.72" shape="441.43,816.12 437.55,810.67 433.73,806.04 430.08,800.53 426.71,792.43"/>
        <lane id=":175_1_1" index="1" disallow="pedestrian" speed="13.89" length="27.72" shape="441.43,816.12 438.02,810.48 435.22,805.44 432.61,799.59 429.76,791.46"/>
    </edge>
    <edge id=":175_3" function="internal">
        <lane id=":175_3_0" index="0" disallow="pedestrian" speed="9.11" length="5.64" shape="441.43,816.12 439.21,810.93"/>
    </edge>
    <edge id=":175_14" function="internal">
        <lane id=":175_14_0" index="0" disallow="pedestrian" speed="11.50" length="4.06" shape="427.75,805.60 423.69,805.63"/>
    </edge>
    <edge id=":175_15" function="internal">
        <lane id=":175_15_0" index="0" disallow="pedestrian" speed="9.11" length="19.60" shape="439.21,810.93 438.48,809.25 438.95,804.13 442.83,800.75 450.13,799.12"/>
    </edge>
    <edge id=":175_4" function="internal">
        <lane id=":175_4_0" index="0" disallow="pedestrian" speed="6.19" length="6.65" shape="450.66,805.50 447.52,806.20 445.85,807.66 445.74,808.86"/>
    </edge>
    <edge id=":175_5" function="internal">
        <lane id=":175_5_0" index="0" disallow="pedestrian" speed="13.89" length="27.03" shape="450.66,805.50 442.16,805.75 435.83,805.33 430.17,805.03 423.69,805.63"/>
    </edge>
    <edge id=":175_6" function="internal">
        <lane id=":175_6_0" index="0" disallow="pedestrian" speed="11.55" length="9.99" shape="450.40,802.31 442.84,802.16 440.51,801.43"/>
    </edge>
    <edge id=":175_16" function="internal">
        <lane id=":175_16_0" index="0" disallow="pedestrian" speed="6.19" length="4.22" shape="445.74,808.86 445.65,809.86 446.91,812.82"/>
    </edge>
    <edge id=":175_17" function="internal">
        <lane id=":175_17_0" index="0" disallow="pedestrian" speed="11.55" length="15.39" shape="440.51,801.43 436.88,800.30 432.52,796.73 429.76,791.46"/>
    </edge>
    <edge id=":175_7" function="internal">
        <lane id=":175_7_0" index="0" disallow="pedestrian" speed="10.55" length="17.03" shape="432.81,790.48 435.07,794.71 438.71,797.56 443.73,799.03 446.11,799.06"/>
    </edge>
    <edge id=":175_8" function="internal">
        <lane id=":175_8_0" index="0" disallow="pedestrian" speed="13.89" length="26.58" shape="432.81,790.48 435.34,796.40 438.45,800.98 442.27,805.89 446.91,812.82"/>
        <lane id=":175_8_1" index="1" disallow="pedestrian" speed="13.89" length="26.58" shape="432.81,790.48 434.91,796.65 437.07,801.78 439.94,807.26 444.17,814.47"/>
    </edge>
    <edge id=":175_10" function="internal">
        <lane id=":175_10_0" index="0" disallow="pedestrian" speed="9.16" length="4.18" shape="432.81,790.48 433.50,794.60"/>
    </edge>
    <edge id=":175_18" function="internal">
        <lane id=":175_18_0" index="0" disallow="pedestrian" speed="10.55" length="4.02" shape="446.11,799.06 450.13,799.12"/>
    </edge>
    <edge id=":175_19" function="internal">
        <lane id=":175_19_0" index="0" disallow="pedestrian" speed="9.16" length="16.65" shape="433.50,794.60 433.77,796.22 432.57,800.66 429.21,803.80 423.69,805.63"/>
    </edge>
    <edge id=":175_11" function="internal">
        <lane id=":175_11_0" index="0" disallow="pedestrian" speed="6.37" length="5.20" shape="422.56,799.33 425.08,798.50 426.61,797.07 426.72,796.63"/>
    </edge>
    <edge id=":175_12" function="internal">
        <lane id=":175_12_0" index="0" disallow="pedestrian" speed="13.89" length="27.65" shape="422.56,799.33 431.19,798.39 437.70,798.63 443.53,799.17 450.13,799.12"/>
    </edge>
    <edge id=":175_13" function="internal">
        <lane id=":175_13_0" index="0" disallow="pedestrian" speed="12.44" length="6.40" shape="423.13,802.48 429.13,802.39 429.50,802.52"/>
    </edge>
    <edge id=":175_20" function="internal">
        <lane id=":175_20_0" index="0" disallow="pedestrian" speed="6.37" length="4.29" shape="426.72,796.63 427.15,795.05 426.71,792.43"/>
    </edge>
    <edge id=":175_21" function="internal">
        <lane id=":175_21_0" index="0" disallow="pedestrian" speed="12.44" length="19.47" shape="429.50,802.52 434.64,804.36 439.65,808.38 444.17,814.47"/>
    </edge>
    <edge id=":175_c0" function="crossing" crossingEdges="227 -227">
        <lane id=":175_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="447.26,810.28 439.03,815.23" outlineShape="448.29,812.00 440.06,816.94 437.79,813.63 438.00,813.51 446.23,808.57 448.21,807.83 447.57,808.54 447.37,809.47 447.61,810.62"/>
    </edge>
    <edge id=":175_c1" function="crossing" crossingEdges="205 -205">
        <lane id=":175_c1_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="448.00,797.70 448.80,807.26" outlineShape="450.00,797.53 450.80,807.09 450.80,807.19 450.80,807.09 449.28,807.35 448.21,807.83 447.57,808.54 447.37,809.47 446.81,807.43 446.01,797.86 445.99,797.62"/>
    </edge>
    <edge id=":175_c2" function="crossing" crossingEdges="-176 176">
        <lane id=":175_c2_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="425.80,794.83 434.94,791.90" outlineShape="425.19,792.92 434.33,789.99 435.53,792.60 436.35,793.55 435.55,793.80 426.41,796.73 424.30,796.98 424.48,796.88 425.11,796.17 425.45,795.27 425.47,794.19"/>
    </edge>
    <edge id=":175_c3" function="crossing" crossingEdges="221 -221">
        <lane id=":175_c3_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="425.94,806.85 424.25,797.41" outlineShape="423.99,807.31 422.28,797.76 423.53,797.41 424.48,796.88 425.11,796.17 425.45,795.27 425.45,795.07 426.21,797.05 427.91,806.50 428.04,807.21 426.99,807.02"/>
    </edge>
    <edge id=":175_w0" function="walkingarea">
        <lane id=":175_w0_0" index="0" allow="pedestrian" speed="2.78" length="11.85" width="4.00" shape="423.97,807.21 424.33,809.18 438.34,817.97 440.06,816.94 437.71,813.51 435.23,810.80 432.61,808.81 429.87,807.55 426.99,807.02"/>
    </edge>
    <edge id=":175_w1" function="walkingarea">
        <lane id=":175_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.36" width="4.00" shape="448.29,812.00 450.00,810.97 450.96,809.09 450.80,807.09 449.28,807.35 448.21,807.83 447.57,808.54 447.37,809.47 447.61,810.62"/>
    </edge>
    <edge id=":175_w2" function="walkingarea">
        <lane id=":175_w2_0" index="0" allow="pedestrian" speed="2.78" length="10.94" width="4.00" shape="450.00,797.53 449.83,795.54 436.23,789.38 434.33,789.99 435.53,792.60 437.30,794.66 439.63,796.18 442.52,797.17 445.98,797.62"/>
    </edge>
    <edge id=":175_w3" function="walkingarea">
        <lane id=":175_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.33" width="4.00" shape="425.19,792.92 423.28,793.53 421.92,795.79 422.28,797.76 423.53,797.41 424.48,796.88 425.11,796.17 425.45,795.27 425.47,794.19"/>
    </edge>
    <edge id=":183_0" function="internal">
        <lane id=":183_0_0" index="0" disallow="pedestrian" speed="10.09" length="11.21" shape="489.96,620.54 487.70,620.06 484.64,620.73 480.78,622.53 479.50,623.34"/>
    </edge>
    <edge id=":183_1" function="internal">
        <lane id=":183_1_0" index="0" disallow="pedestrian" speed="13.89" length="22.63" shape="489.96,620.54 470.28,609.37"/>
    </edge>
    <edge id=":183_2" function="internal">
        <lane id=":183_2_0" index="0" disallow="pedestrian" speed="12.18" length="4.12" shape="489.96,620.54 486.79,617.92"/>
    </edge>
    <edge id=":183_14" function="internal">
        <lane id=":183_14_0" index="0" disallow="pedestrian" speed="10.09" length="4.00" shape="479.50,623.34 476.12,625.47"/>
    </edge>
    <edge id=":183_15" function="internal">
        <lane id=":183_15_0" index="0" disallow="pedestrian" speed="12.18" length="18.21" shape="486.79,617.92 486.27,617.50 483.77,613.19 482.43,607.62 482.28,600.79"/>
    </edge>
    <edge id=":183_3" function="internal">
        <lane id=":183_3_0" index="0" disallow="pedestrian" speed="10.13" length="10.90" shape="488.67,601.16 488.71,606.13 489.46,610.08 490.31,611.79"/>
    </edge>
    <edge id=":183_4" function="internal">
        <lane id=":183_4_0" index="0" disallow="pedestrian" speed="13.89" length="24.31" shape="488.67,601.16 487.53,608.78 485.06,615.37 481.26,620.93 479.14,622.81"/>
        <lane id=":183_4_1" index="1" disallow="pedestrian" speed="13.89" length="21.41" shape="485.47,600.97 484.46,607.86 482.25,613.79 478.87,618.79 477.31,620.17"/>
    </edge>
    <edge id=":183_6" function="internal">
        <lane id=":183_6_0" index="0" disallow="pedestrian" speed="8.71" length="11.08" shape="485.47,600.97 484.17,607.69 481.49,610.97"/>
    </edge>
    <edge id=":183_16" function="internal">
        <lane id=":183_16_0" index="0" disallow="pedestrian" speed="10.13" length="4.30" shape="490.31,611.79 490.93,613.03 493.11,614.97"/>
    </edge>
    <edge id=":183_17" function="internal">
        <lane id=":183_17_0" index="0" disallow="pedestrian" speed="13.89" length="4.03" shape="479.14,622.81 476.12,625.47"/>
        <lane id=":183_17_1" index="1" disallow="pedestrian" speed="13.89" length="4.03" shape="477.31,620.17 474.29,622.84"/>
    </edge>
    <edge id=":183_18" function="internal">
        <lane id=":183_18_0" index="0" disallow="pedestrian" speed="8.71" length="11.89" shape="481.49,610.97 481.20,611.32 476.57,611.88 470.28,609.37"/>
    </edge>
    <edge id=":183_7" function="internal">
        <lane id=":183_7_0" index="0" disallow="pedestrian" speed="6.51" length="7.83" shape="473.45,603.81 477.15,605.41 479.85,605.44 480.66,604.70"/>
    </edge>
    <edge id=":183_8" function="internal">
        <lane id=":183_8_0" index="0" disallow="pedestrian" speed="13.89" length="22.61" shape="473.45,603.81 493.11,614.97"/>
        <lane id=":183_8_1" index="1" disallow="pedestrian" speed="13.89" length="22.61" shape="471.87,606.59 491.53,617.76"/>
    </edge>
    <edge id=":183_10" function="internal">
        <lane id=":183_10_0" index="0" disallow="pedestrian" speed="8.48" length="5.89" shape="471.87,606.59 476.60,610.09"/>
    </edge>
    <edge id=":183_19" function="internal">
        <lane id=":183_19_0" index="0" disallow="pedestrian" speed="6.51" length="4.39" shape="480.66,604.70 481.56,603.90 482.28,600.79"/>
    </edge>
    <edge id=":183_20" function="internal">
        <lane id=":183_20_0" index="0" disallow="pedestrian" speed="8.48" length="15.65" shape="476.60,610.09 477.35,610.64 479.58,614.70 478.56,618.76 474.29,622.84"/>
    </edge>
    <edge id=":183_11" function="internal">
        <lane id=":183_11_0" index="0" disallow="pedestrian" speed="6.19" length="6.59" shape="470.65,617.58 473.00,615.42 473.73,613.33 473.24,612.25"/>
    </edge>
    <edge id=":183_12" function="internal">
        <lane id=":183_12_0" index="0" disallow="pedestrian" speed="13.58" length="17.07" shape="470.65,617.58 475.54,613.65 479.11,609.53 481.35,605.25 481.46,604.75"/>
    </edge>
    <edge id=":183_13" function="internal">
        <lane id=":183_13_0" index="0" disallow="pedestrian" speed="11.60" length="3.30" shape="472.47,620.21 475.35,618.59"/>
    </edge>
    <edge id=":183_21" function="internal">
        <lane id=":183_21_0" index="0" disallow="pedestrian" speed="6.19" length="4.23" shape="473.24,612.25 472.82,611.31 470.28,609.37"/>
    </edge>
    <edge id=":183_22" function="internal">
        <lane id=":183_22_0" index="0" disallow="pedestrian" speed="13.58" length="4.04" shape="481.46,604.75 482.28,600.79"/>
    </edge>
    <edge id=":183_23" function="internal">
        <lane id=":183_23_0" index="0" disallow="pedestrian" speed="11.60" length="17.01" shape="475.35,618.59 477.60,617.33 482.49,615.95 487.14,616.10 491.53,617.76"/>
    </edge>
    <edge id=":183_c0" function="crossing" crossingEdges="248 -248">
        <lane id=":183_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="492.15,612.59 487.43,620.95" outlineShape="493.94,613.49 489.17,621.93 488.05,621.62 486.56,621.76 484.72,622.35 484.21,622.59 491.23,610.16 491.62,611.15 492.63,612.57"/>
    </edge>
    <edge id=":183_c1" function="crossing" crossingEdges="-184 184">
        <lane id=":183_c1_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="480.57,602.69 490.15,603.25" outlineShape="480.68,600.70 490.26,601.25 490.36,601.26 490.26,601.25 490.21,604.36 490.28,605.26 490.03,605.24 480.45,604.69 478.42,603.75 478.92,603.73 479.83,603.20 480.42,602.19"/>
    </edge>
    <edge id=":183_c2" function="crossing" crossingEdges="270 -270">
        <lane id=":183_c2_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="471.23,611.75 475.98,603.41" outlineShape="469.49,610.76 474.25,602.42 474.29,602.33 474.25,602.42 476.13,603.34 477.69,603.78 478.08,603.76 477.72,604.40 472.97,612.74 471.60,614.34 471.80,613.41 471.52,612.51 470.75,611.62"/>
    </edge>
    <edge id=":183_c3" function="crossing" crossingEdges="-228 228">
        <lane id=":183_c3_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="478.67,625.65 471.38,615.13" outlineShape="477.03,626.79 469.74,616.27 469.68,616.18 469.74,616.27 470.91,615.29 471.60,614.34 471.80,613.41 471.52,612.51 473.02,613.99 480.32,624.51 480.39,624.61 479.95,624.86"/>
    </edge>
    <edge id=":183_w0" function="walkingarea">
        <lane id=":183_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.13" width="4.00" shape="477.03,626.79 478.17,628.43 488.19,623.68 489.17,621.93 488.05,621.62 486.56,621.76 484.72,622.35 482.52,623.38 479.95,624.86"/>
    </edge>
    <edge id=":183_w1" function="walkingarea">
        <lane id=":183_w1_0" index="0" allow="pedestrian" speed="2.78" length="7.92" width="4.00" shape="493.89,613.58 494.88,611.84 492.26,601.37 490.26,601.25 490.21,604.36 490.41,607.04 490.88,609.31 491.62,611.15 492.63,612.57"/>
    </edge>
    <edge id=":183_w2" function="walkingarea">
        <lane id=":183_w2_0" index="0" allow="pedestrian" speed="2.78" length="4.12" width="4.00" shape="480.68,600.70 478.68,600.58 475.24,600.68 474.25,602.42 476.13,603.34 477.69,603.78 478.92,603.73 479.83,603.20 480.42,602.19"/>
    </edge>
    <edge id=":183_w3" function="walkingarea">
        <lane id=":183_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.36" width="4.00" shape="469.49,610.76 468.50,612.49 468.60,614.62 469.74,616.27 470.91,615.29 471.60,614.34 471.80,613.41 471.52,612.51 470.75,611.62"/>
    </edge>
    <edge id=":187_0" function="internal">
        <lane id=":187_0_0" index="0" disallow="pedestrian" speed="10.66" length="12.88" shape="418.07,476.83 416.69,475.17 414.60,471.59 412.59,467.86 411.48,465.79"/>
    </edge>
    <edge id=":187_1" function="internal">
        <lane id=":187_1_0" index="0" disallow="pedestrian" speed="7.48" length="6.07" shape="414.22,464.13 415.16,465.37 416.30,466.31 417.63,466.95 419.16,467.29"/>
        <lane id=":187_1_1" index="1" disallow="pedestrian" speed="8.43" length="7.87" shape="414.22,464.13 415.01,465.47 416.33,467.58 417.73,469.55 418.79,470.47"/>
    </edge>
    <edge id=":187_c0" function="crossing" crossingEdges="-188 188">
        <lane id=":187_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="417.35,465.47 415.90,478.19" outlineShape="419.34,465.70 417.89,478.42 414.08,476.47 414.54,477.13 415.92,478.91 416.96,480.00 417.66,480.40 417.89,478.42 413.91,477.96 415.36,465.25 415.61,463.29 416.05,463.95 416.57,464.51 417.17,464.96 417.82,465.31 418.55,465.55"/>
    </edge>
    <edge id=":187_w0" function="walkingarea">
        <lane id=":187_w0_0" index="0" allow="pedestrian" speed="2.78" length="10.02" width="4.00" shape="410.12,466.63 408.41,467.67 410.79,471.51 412.83,474.66 414.54,477.13 415.92,478.91 416.96,480.00 417.66,480.40 417.89,478.42 417.00,477.56 415.55,475.50 413.83,472.80 412.14,470.04 410.80,467.79"/>
    </edge>
    <edge id=":187_w1" function="walkingarea">
        <lane id=":187_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.88" width="4.00" shape="419.34,465.70 419.56,463.71 417.29,462.26 415.58,463.30 416.05,463.95 416.57,464.51 417.17,464.96 417.82,465.31 418.55,465.55"/>
    </edge>
    <edge id=":189_0" function="internal">
        <lane id=":189_0_0" index="0" disallow="pedestrian" speed="11.91" length="15.63" shape="508.76,217.63 505.10,213.84 501.02,211.34 496.51,210.13 495.59,210.14"/>
    </edge>
    <edge id=":189_1" function="internal">
        <lane id=":189_1_0" index="0" disallow="pedestrian" speed="13.89" length="25.72" shape="508.76,217.63 504.63,212.18 501.13,207.27 497.81,202.24 494.20,196.44"/>
    </edge>
    <edge id=":189_2" function="internal">
        <lane id=":189_2_0" index="0" disallow="pedestrian" speed="8.49" length="7.22" shape="508.76,217.63 505.61,212.43 505.44,211.30"/>
    </edge>
    <edge id=":189_13" function="internal">
        <lane id=":189_13_0" index="0" disallow="pedestrian" speed="11.91" length="4.03" shape="495.59,210.14 491.56,210.20"/>
    </edge>
    <edge id=":189_14" function="internal">
        <lane id=":189_14_0" index="0" disallow="pedestrian" speed="8.49" length="12.21" shape="505.44,211.30 504.93,208.07 506.70,204.55 510.92,201.87"/>
    </edge>
    <edge id=":189_3" function="internal">
        <lane id=":189_3_0" index="0" disallow="pedestrian" speed="6.27" length="5.73" shape="513.37,207.78 510.91,209.24 509.74,211.04 509.78,211.76"/>
    </edge>
    <edge id=":189_4" function="internal">
        <lane id=":189_4_0" index="0" disallow="pedestrian" speed="13.89" length="22.13" shape="513.37,207.78 507.08,209.74 502.38,210.05 497.73,209.84 491.56,210.20"/>
    </edge>
    <edge id=":189_5" function="internal">
        <lane id=":189_5_0" index="0" disallow="pedestrian" speed="10.41" length="4.24" shape="512.14,204.83 508.00,205.72"/>
    </edge>
    <edge id=":189_15" function="internal">
        <lane id=":189_15_0" index="0" disallow="pedestrian" speed="6.27" length="4.28" shape="509.78,211.76 509.87,213.18 511.28,215.66"/>
    </edge>
    <edge id=":189_16" function="internal">
        <lane id=":189_16_0" index="0" disallow="pedestrian" speed="10.41" length="17.56" shape="508.00,205.72 507.19,205.89 502.54,204.85 498.22,201.70 494.20,196.44"/>
    </edge>
    <edge id=":189_6" function="internal">
        <lane id=":189_6_0" index="0" disallow="pedestrian" speed="8.05" length="8.13" shape="499.66,193.10 502.11,196.45 504.60,198.53 505.30,198.76"/>
    </edge>
    <edge id=":189_7" function="internal">
        <lane id=":189_7_0" index="0" disallow="pedestrian" speed="13.89" length="25.44" shape="499.66,193.10 503.41,200.08 505.65,205.48 507.81,210.33 511.28,215.66"/>
    </edge>
    <edge id=":189_8" function="internal">
        <lane id=":189_8_0" index="0" disallow="pedestrian" speed="8.47" length="5.57" shape="496.93,194.77 499.25,199.83"/>
    </edge>
    <edge id=":189_17" function="internal">
        <lane id=":189_17_0" index="0" disallow="pedestrian" speed="8.05" length="4.53" shape="505.30,198.76 507.13,199.35 509.70,198.91"/>
    </edge>
    <edge id=":189_18" function="internal">
        <lane id=":189_18_0" index="0" disallow="pedestrian" speed="8.47" length="15.51" shape="499.25,199.83 499.70,200.81 499.73,205.40 497.02,208.53 491.56,210.20"/>
    </edge>
    <edge id=":189_9" function="internal">
        <lane id=":189_9_0" index="0" disallow="pedestrian" speed="6.20" length="6.40" shape="490.68,203.86 493.69,203.01 495.28,201.49 495.36,200.42"/>
    </edge>
    <edge id=":189_10" function="internal">
        <lane id=":189_10_0" index="0" disallow="pedestrian" speed="13.89" length="20.15" shape="490.68,203.86 496.48,203.05 500.44,202.29 504.26,201.08 509.70,198.91"/>
        <lane id=":189_10_1" index="1" disallow="pedestrian" speed="13.89" length="20.15" shape="491.12,207.03 497.16,206.18 501.28,205.39 505.26,204.13 510.92,201.87"/>
    </edge>
    <edge id=":189_12" function="internal">
        <lane id=":189_12_0" index="0" disallow="pedestrian" speed="12.86" length="7.34" shape="491.12,207.03 496.94,206.94 498.41,207.33"/>
    </edge>
    <edge id=":189_19" function="internal">
        <lane id=":189_19_0" index="0" disallow="pedestrian" speed="6.20" length="4.24" shape="495.36,200.42 495.45,199.30 494.20,196.44"/>
    </edge>
    <edge id=":189_20" function="internal">
        <lane id=":189_20_0" index="0" disallow="pedestrian" speed="12.86" length="15.69" shape="498.41,207.33 502.23,208.35 507.02,211.26 511.28,215.66"/>
    </edge>
    <edge id=":189_c0" function="crossing" crossingEdges="-190 190">
        <lane id=":189_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="511.32,213.10 506.26,217.03" outlineShape="512.55,214.68 507.49,218.61 505.30,216.16 504.73,215.69 505.04,215.45 510.09,211.52 511.96,210.62 511.49,211.50 511.44,212.46 511.80,213.52"/>
    </edge>
    <edge id=":189_c1" function="crossing" crossingEdges="284 -284">
        <lane id=":189_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="507.24,198.20 512.13,210.03" outlineShape="509.08,197.44 514.02,209.35 512.75,209.90 511.92,210.65 511.49,211.50 511.44,212.46 510.28,210.79 505.39,198.97 504.90,196.78 505.11,196.95 506.45,197.58 507.77,197.74"/>
    </edge>
    <edge id=":189_c2" function="crossing" crossingEdges="274 -274">
        <lane id=":189_c2_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="493.88,198.98 502.07,193.97" outlineShape="492.83,197.27 501.02,192.26 502.40,194.29 503.43,195.48 503.11,195.68 494.92,200.69 492.95,201.41 493.56,200.68 493.74,199.75 493.50,198.61"/>
    </edge>
    <edge id=":189_c3" function="crossing" crossingEdges="278 -278">
        <lane id=":189_c3_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="493.77,211.51 492.45,202.00" outlineShape="491.80,211.89 490.46,202.28 491.92,201.95 492.95,201.41 493.56,200.68 493.74,199.75 494.43,201.73 495.75,211.24 495.82,211.74 494.83,211.61 491.78,211.79"/>
    </edge>
    <edge id=":189_w0" function="walkingarea">
        <lane id=":189_w0_0" index="0" allow="pedestrian" speed="2.78" length="10.71" width="4.00" shape="491.78,211.79 492.06,213.77 505.91,219.84 507.49,218.61 505.30,216.16 502.94,214.24 500.41,212.84 497.70,211.97 494.83,211.61"/>
    </edge>
    <edge id=":189_w1" function="walkingarea">
        <lane id=":189_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.35" width="4.00" shape="512.55,214.68 514.12,213.45 514.75,211.11 513.98,209.26 512.75,209.90 511.92,210.65 511.49,211.50 511.44,212.46 511.80,213.52"/>
    </edge>
    <edge id=":189_w2" function="walkingarea">
        <lane id=":189_w2_0" index="0" allow="pedestrian" speed="2.78" length="5.83" width="4.00" shape="509.08,197.44 508.32,195.59 502.73,191.22 501.02,192.26 502.40,194.29 503.76,195.86 505.11,196.95 506.45,197.58 507.77,197.74"/>
    </edge>
    <edge id=":189_w3" function="walkingarea">
        <lane id=":189_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.36" width="4.00" shape="492.83,197.27 491.13,198.32 490.19,200.30 490.46,202.28 491.92,201.95 492.95,201.41 493.56,200.68 493.74,199.75 493.50,198.61"/>
    </edge>
    <edge id=":191_0" function="internal">
        <lane id=":191_0_0" index="0" disallow="pedestrian" speed="8.57" length="13.66" shape="615.91,388.10 617.06,391.56 616.99,394.75 615.70,397.66 613.18,400.30"/>
        <lane id=":191_0_1" index="1" disallow="pedestrian" speed="7.17" length="9.29" shape="613.04,389.51 613.82,391.86 613.77,394.03 612.89,396.01 611.18,397.80"/>
    </edge>
    <edge id=":191_2" function="internal">
        <lane id=":191_2_0" index="0" disallow="pedestrian" speed="5.41" length="4.92" shape="609.18,395.30 610.09,394.35 610.55,393.31 610.58,392.16 610.16,390.91"/>
    </edge>
    <edge id=":191_c0" function="crossing" crossingEdges="-192 192">
        <lane id=":191_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="609.61,393.41 618.23,389.19" outlineShape="608.73,391.62 617.35,387.40 620.47,390.32 620.37,389.70 619.15,386.52 617.44,387.35 619.11,390.99 610.48,395.21 608.18,394.06 608.54,393.71 608.80,393.34 608.94,392.95 608.98,392.53 608.91,392.08"/>
    </edge>
    <edge id=":191_w0" function="walkingarea">
        <lane id=":191_w0_0" index="0" allow="pedestrian" speed="2.78" length="10.52" width="4.00" shape="614.18,401.55 615.44,403.11 617.90,400.76 619.62,398.24 620.61,395.56 620.86,392.71 620.37,389.70 619.15,386.52 617.35,387.40 618.40,390.11 618.81,392.68 618.60,395.11 617.76,397.39 616.29,399.54"/>
    </edge>
    <edge id=":191_w1" function="walkingarea">
        <lane id=":191_w1_0" index="0" allow="pedestrian" speed="2.78" length="1.85" width="4.00" shape="608.73,391.62 606.93,392.50 608.18,394.06 608.54,393.71 608.80,393.34 608.94,392.95 608.98,392.53 608.91,392.08"/>
    </edge>
    <edge id=":199_0" function="internal">
        <lane id=":199_0_0" index="0" disallow="pedestrian" speed="13.89" length="19.51" shape="647.41,260.76 642.07,262.96 638.29,264.13 634.36,264.83 628.63,265.62"/>
    </edge>
    <edge id=":199_1" function="internal">
        <lane id=":199_1_0" index="0" disallow="pedestrian" speed="8.02" length="4.33" shape="647.41,260.76 643.34,261.83 643.22,261.81"/>
    </edge>
    <edge id=":199_6" function="internal">
        <lane id=":199_6_0" index="0" disallow="pedestrian" speed="8.02" length="11.24" shape="643.22,261.81 640.02,261.19 637.43,258.83 635.59,254.75"/>
    </edge>
    <edge id=":199_2" function="internal">
        <lane id=":199_2_0" index="0" disallow="pedestrian" speed="6.53" length="9.94" shape="638.66,253.84 639.84,256.49 641.48,258.04 643.58,258.49 646.13,257.82"/>
    </edge>
    <edge id=":199_3" function="internal">
        <lane id=":199_3_0" index="0" disallow="pedestrian" speed="8.55" length="18.20" shape="638.66,253.84 639.14,258.29 637.63,261.75 634.13,264.19 628.63,265.62"/>
    </edge>
    <edge id=":199_4" function="internal">
        <lane id=":199_4_0" index="0" disallow="pedestrian" speed="6.36" length="5.25" shape="628.18,262.46 630.74,261.70 632.32,260.32 632.45,259.86"/>
    </edge>
    <edge id=":199_5" function="internal">
        <lane id=":199_5_0" index="0" disallow="pedestrian" speed="13.89" length="18.65" shape="628.18,262.46 633.66,261.70 637.41,261.04 641.03,259.93 646.13,257.82"/>
    </edge>
    <edge id=":199_7" function="internal">
        <lane id=":199_7_0" index="0" disallow="pedestrian" speed="6.36" length="4.29" shape="632.45,259.86 632.91,258.31 632.52,255.66"/>
    </edge>
    <edge id=":199_c0" function="crossing" crossingEdges="936 -936">
        <lane id=":199_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="643.66,257.16 646.21,263.02" outlineShape="645.49,256.36 648.05,262.22 645.16,265.61 648.85,264.06 648.09,262.32 644.38,263.82 641.82,257.96 641.40,255.79 642.21,256.47 643.16,256.78 644.26,256.75"/>
    </edge>
    <edge id=":199_c1" function="crossing" crossingEdges="286 -286">
        <lane id=":199_c1_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="631.56,258.04 640.76,255.30" outlineShape="630.99,256.12 640.29,253.35 640.72,254.76 641.40,255.79 642.21,256.47 642.98,256.72 641.33,257.21 632.13,259.95 630.02,260.16 630.19,260.07 630.85,259.38 631.20,258.49 631.25,257.40"/>
    </edge>
    <edge id=":199_c2" function="crossing" crossingEdges="-200 200">
        <lane id=":199_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="630.84,266.92 629.93,260.59" outlineShape="628.86,267.21 627.95,260.87 629.22,260.57 630.19,260.07 630.85,259.38 631.20,258.49 631.21,258.31 631.91,260.30 632.82,266.64 628.86,267.21 629.14,269.19 633.40,268.59 636.61,268.11 639.27,267.59 641.86,266.85 644.89,265.73 648.85,264.06 648.05,262.22 644.15,263.87 641.21,264.96 638.72,265.67 636.17,266.17 633.06,266.62 632.82,266.66"/>
    </edge>
    <edge id=":199_w0" function="walkingarea">
        <lane id=":199_w0_0" index="0" allow="pedestrian" speed="2.78" length="12.74" width="4.00" shape="628.86,267.21 629.14,269.19 633.40,268.59 636.61,268.11 639.27,267.59 641.86,266.85 644.89,265.73 648.85,264.06 648.05,262.22 644.15,263.87 641.21,264.96 638.72,265.67 636.17,266.17 633.06,266.62"/>
    </edge>
    <edge id=":199_w1" function="walkingarea">
        <lane id=":199_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.60" width="4.00" shape="645.49,256.36 644.69,254.52 642.11,252.81 640.19,253.38 640.72,254.76 641.40,255.79 642.21,256.47 643.16,256.78 644.26,256.75"/>
    </edge>
    <edge id=":199_w2" function="walkingarea">
        <lane id=":199_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.33" width="4.00" shape="630.99,256.12 629.07,256.69 627.66,258.89 627.95,260.87 629.22,260.57 630.19,260.07 630.85,259.38 631.20,258.49 631.25,257.40"/>
    </edge>
    <edge id=":2_0" function="internal">
        <lane id=":2_0_0" index="0" disallow="pedestrian" speed="13.89" length="19.52" shape="215.45,738.82 216.88,744.64 218.02,748.74 218.23,752.77 216.86,758.39"/>
        <lane id=":2_0_1" index="1" disallow="pedestrian" speed="13.89" length="19.52" shape="215.45,738.82 216.35,744.33 216.41,748.21 215.59,752.03 213.83,757.35"/>
    </edge>
    <edge id=":2_2" function="internal">
        <lane id=":2_2_0" index="0" disallow="pedestrian" speed="8.44" length="4.28" shape="215.45,738.82 215.43,743.09"/>
    </edge>
    <edge id=":2_7" function="internal">
        <lane id=":2_7_0" index="0" disallow="pedestrian" speed="8.44" length="14.53" shape="215.43,743.09 215.42,743.35 213.37,746.48 209.30,748.21 203.20,748.54"/>
    </edge>
    <edge id=":2_3" function="internal">
        <lane id=":2_3_0" index="0" disallow="pedestrian" speed="7.05" length="12.74" shape="203.37,745.34 207.74,745.17 210.68,744.12 212.20,742.20 212.31,739.41"/>
    </edge>
    <edge id=":2_4" function="internal">
        <lane id=":2_4_0" index="0" disallow="pedestrian" speed="8.49" length="19.51" shape="203.37,745.34 209.39,746.37 213.13,748.72 214.62,752.38 213.83,757.35"/>
    </edge>
    <edge id=":2_5" function="internal">
        <lane id=":2_5_0" index="0" disallow="pedestrian" speed="6.26" length="5.76" shape="207.77,755.29 208.30,752.47 207.72,750.40 207.13,749.95"/>
    </edge>
    <edge id=":2_6" function="internal">
        <lane id=":2_6_0" index="0" disallow="pedestrian" speed="13.89" length="17.32" shape="210.80,756.32 212.41,751.46 213.17,747.98 213.12,744.44 212.31,739.41"/>
    </edge>
    <edge id=":2_8" function="internal">
        <lane id=":2_8_0" index="0" disallow="pedestrian" speed="6.26" length="4.28" shape="207.13,749.95 206.02,749.09 203.20,748.54"/>
    </edge>
    <edge id=":2_c0" function="crossing" crossingEdges="-3 3">
        <lane id=":2_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="211.10,741.67 217.39,740.49" outlineShape="210.74,739.70 217.03,738.52 217.91,742.43 217.76,742.45 211.47,743.64 209.14,743.02 209.33,742.95 210.30,742.14 210.77,741.06"/>
    </edge>
    <edge id=":2_c1" function="crossing" crossingEdges="37 -37">
        <lane id=":2_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="205.12,750.24 205.45,743.85" outlineShape="203.12,750.13 203.45,743.74 205.91,743.75 207.47,743.54 207.45,743.95 207.11,750.34 206.58,752.35 206.22,751.42 205.53,750.76 204.49,750.33"/>
    </edge>
    <edge id=":2_c2" function="crossing" crossingEdges="41 -41">
        <lane id=":2_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="219.02,757.01 206.90,752.88" outlineShape="218.37,758.90 206.26,754.77 206.59,753.42 206.57,752.30 206.22,751.42 205.53,750.76 207.55,750.99 219.66,755.12 219.46,755.05"/>
    </edge>
    <edge id=":2_w0" function="walkingarea">
        <lane id=":2_w0_0" index="0" allow="pedestrian" speed="2.78" length="13.25" width="4.00" shape="218.37,758.90 220.27,759.55 221.42,755.36 221.78,751.98 221.53,748.99 220.86,745.96 219.95,742.49 218.99,738.15 217.03,738.52 218.01,742.85 218.94,746.12 219.64,748.85 219.91,751.55 219.55,754.73"/>
    </edge>
    <edge id=":2_w1" function="walkingarea">
        <lane id=":2_w1_0" index="0" allow="pedestrian" speed="2.78" length="5.15" width="4.00" shape="210.74,739.70 208.77,740.07 203.56,741.75 203.45,743.74 205.91,743.75 207.87,743.48 209.33,742.95 210.30,742.14 210.77,741.06"/>
    </edge>
    <edge id=":2_w2" function="walkingarea">
        <lane id=":2_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.35" width="4.00" shape="203.12,750.13 203.01,752.13 204.36,754.13 206.26,754.77 206.59,753.42 206.57,752.30 206.22,751.42 205.53,750.76 204.49,750.33"/>
    </edge>
    <edge id=":204_0" function="internal">
        <lane id=":204_0_0" index="0" disallow="pedestrian" speed="13.89" length="23.11" shape="557.77,797.20 551.66,796.48 546.96,796.77 541.96,797.58 534.98,798.44"/>
        <lane id=":204_0_1" index="1" disallow="pedestrian" speed="13.89" length="23.11" shape="557.77,797.20 551.64,795.98 546.88,795.17 541.80,794.89 534.72,795.25"/>
    </edge>
    <edge id=":204_2" function="internal">
        <lane id=":204_2_0" index="0" disallow="pedestrian" speed="9.33" length="7.33" shape="557.77,797.20 550.86,795.31 550.71,795.22"/>
    </edge>
    <edge id=":204_7" function="internal">
        <lane id=":204_7_0" index="0" disallow="pedestrian" speed="9.33" length="13.33" shape="550.71,795.22 546.26,792.67 543.97,789.30 543.98,785.18"/>
    </edge>
    <edge id=":204_3" function="internal">
        <lane id=":204_3_0" index="0" disallow="pedestrian" speed="8.11" length="15.37" shape="547.08,785.98 547.23,788.61 549.16,790.83 552.88,792.65 558.36,794.06"/>
    </edge>
    <edge id=":204_4" function="internal">
        <lane id=":204_4_0" index="0" disallow="pedestrian" speed="9.91" length="16.58" shape="547.08,785.98 545.49,789.72 542.90,792.51 539.31,794.35 534.72,795.25"/>
    </edge>
    <edge id=":204_5" function="internal">
        <lane id=":204_5_0" index="0" disallow="pedestrian" speed="8.05" length="6.64" shape="534.45,792.06 536.55,791.44 538.33,789.95 539.44,788.13"/>
    </edge>
    <edge id=":204_6" function="internal">
        <lane id=":204_6_0" index="0" disallow="pedestrian" speed="13.89" length="24.10" shape="534.45,792.06 541.01,791.76 546.46,792.05 551.88,792.84 558.36,794.06"/>
    </edge>
    <edge id=":204_8" function="internal">
        <lane id=":204_8_0" index="0" disallow="pedestrian" speed="8.05" length="4.04" shape="539.44,788.13 539.77,787.60 540.88,784.38"/>
    </edge>
    <edge id=":204_c0" function="crossing" crossingEdges="-911 911">
        <lane id=":204_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="556.70,792.11 555.51,798.40" outlineShape="558.66,792.48 557.47,798.77 553.51,798.19 554.76,791.56 555.31,791.73"/>
    </edge>
    <edge id=":204_c1" function="crossing" crossingEdges="-309 309">
        <lane id=":204_c1_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="538.83,785.91 548.12,788.32" outlineShape="539.33,783.97 548.63,786.38 548.62,787.67 549.28,788.84 550.38,789.73 547.62,790.26 538.33,787.84 537.89,787.73 538.06,787.45 538.75,785.88"/>
    </edge>
    <edge id=":204_c2" function="crossing" crossingEdges="-205 205">
        <lane id=":204_c2_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="537.11,799.87 536.31,790.30" outlineShape="535.12,800.04 534.32,790.47 535.40,790.21 536.39,789.62 537.27,788.70 538.06,787.45 539.09,799.57"/>
    </edge>
    <edge id=":204_w0" function="walkingarea">
        <lane id=":204_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.28" width="4.00" shape="535.12,800.04 535.28,802.03 557.10,800.74 557.47,798.77 552.77,798.08 549.27,797.97 546.35,798.27 543.43,798.83 539.88,799.47"/>
    </edge>
    <edge id=":204_w1" function="walkingarea">
        <lane id=":204_w1_0" index="0" allow="pedestrian" speed="2.78" length="7.41" width="4.00" shape="558.66,792.48 559.03,790.52 550.56,786.89 548.63,786.38 548.62,787.67 549.28,788.84 550.62,789.91 552.62,790.88 555.31,791.73"/>
    </edge>
    <edge id=":204_w2" function="walkingarea">
        <lane id=":204_w2_0" index="0" allow="pedestrian" speed="2.78" length="4.89" width="4.00" shape="539.33,783.97 537.40,783.47 534.15,788.48 534.32,790.47 535.40,790.21 536.39,789.62 537.27,788.70 538.06,787.45 538.75,785.88"/>
    </edge>
    <edge id=":220_0" function="internal">
        <lane id=":220_0_0" index="0" disallow="pedestrian" speed="8.06" length="3.34" shape="363.68,816.40 362.12,816.92 360.72,817.88"/>
    </edge>
    <edge id=":220_1" function="internal">
        <lane id=":220_1_0" index="0" disallow="pedestrian" speed="10.57" length="12.48" shape="363.68,816.40 359.42,816.64 355.58,815.75 352.17,813.73 351.96,813.50"/>
    </edge>
    <edge id=":220_7" function="internal">
        <lane id=":220_7_0" index="0" disallow="pedestrian" speed="8.06" length="4.04" shape="360.72,817.88 359.46,819.29 358.36,821.14"/>
    </edge>
    <edge id=":220_8" function="internal">
        <lane id=":220_8_0" index="0" disallow="pedestrian" speed="10.57" length="4.03" shape="351.96,813.50 349.19,810.58"/>
    </edge>
    <edge id=":220_2" function="internal">
        <lane id=":220_2_0" index="0" disallow="pedestrian" speed="8.09" length="5.22" shape="354.32,806.75 356.03,808.56 357.96,809.72 358.43,809.83"/>
    </edge>
    <edge id=":220_3" function="internal">
        <lane id=":220_3_0" index="0" disallow="pedestrian" speed="9.17" length="7.59" shape="351.76,808.66 354.07,812.14 355.46,815.14 355.48,815.24"/>
    </edge>
    <edge id=":220_9" function="internal">
        <lane id=":220_9_0" index="0" disallow="pedestrian" speed="8.09" length="4.16" shape="358.43,809.83 360.14,810.23 362.55,810.10"/>
    </edge>
    <edge id=":220_10" function="internal">
        <lane id=":220_10_0" index="0" disallow="pedestrian" speed="9.17" length="4.56" shape="355.48,815.24 355.93,817.67 355.49,819.72"/>
    </edge>
    <edge id=":220_4" function="internal">
        <lane id=":220_4_0" index="0" disallow="pedestrian" speed="6.94" length="2.29" shape="349.76,816.87 350.34,815.23 350.38,814.68"/>
    </edge>
    <edge id=":220_5" function="internal">
        <lane id=":220_5_0" index="0" disallow="pedestrian" speed="11.26" length="10.92" shape="349.76,816.87 351.47,814.61 354.17,812.73 357.86,811.22 358.65,811.04"/>
        <lane id=":220_5_1" index="1" disallow="pedestrian" speed="10.12" length="7.92" shape="352.62,818.29 353.93,816.68 356.11,815.30 359.17,814.16"/>
    </edge>
    <edge id=":220_11" function="internal">
        <lane id=":220_11_0" index="0" disallow="pedestrian" speed="6.94" length="4.39" shape="350.38,814.68 350.44,813.64 350.06,812.08 349.19,810.58"/>
    </edge>
    <edge id=":220_12" function="internal">
        <lane id=":220_12_0" index="0" disallow="pedestrian" speed="11.26" length="4.01" shape="358.65,811.04 362.55,810.10"/>
        <lane id=":220_12_1" index="1" disallow="pedestrian" speed="10.12" length="4.05" shape="359.17,814.16 363.11,813.25"/>
    </edge>
    <edge id=":220_c0" function="crossing" crossingEdges="-221 221">
        <lane id=":220_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="360.30,808.88 361.99,818.33" outlineShape="362.26,808.53 363.96,817.98 363.16,818.21 362.40,818.61 361.68,819.17 361.01,819.90 360.40,820.77 358.10,807.96 358.56,808.21 359.71,808.55 360.95,808.66"/>
    </edge>
    <edge id=":220_c1" function="crossing" crossingEdges="-290 290">
        <lane id=":220_c1_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="349.10,813.14 356.80,807.40" outlineShape="347.91,811.53 355.61,805.80 355.69,805.74 355.61,805.80 356.51,806.83 357.49,807.64 358.56,808.21 358.92,808.32 358.00,809.00 350.30,814.74 348.46,815.84 348.65,815.35 348.82,814.56 348.83,813.78 348.68,813.02 348.37,812.27"/>
    </edge>
    <edge id=":220_c2" function="crossing" crossingEdges="298 -298">
        <lane id=":220_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="360.68,820.06 349.21,814.37" outlineShape="359.79,821.85 348.32,816.16 348.65,815.35 348.82,814.56 348.83,813.78 348.68,813.02 348.37,812.27 348.09,811.83 350.10,812.58 361.57,818.27 362.34,818.65 361.68,819.17 361.01,819.90 360.38,820.79"/>
    </edge>
    <edge id=":220_w0" function="walkingarea">
        <lane id=":220_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.20" width="4.00" shape="359.79,821.85 361.58,822.74 364.31,819.95 363.96,817.98 363.16,818.21 362.40,818.61 361.68,819.17 361.01,819.90 360.38,820.79"/>
    </edge>
    <edge id=":220_w1" function="walkingarea">
        <lane id=":220_w1_0" index="0" allow="pedestrian" speed="2.78" length="4.18" width="4.00" shape="362.26,808.53 361.91,806.56 357.21,804.60 355.61,805.80 356.51,806.83 357.49,807.64 358.56,808.21 359.71,808.55 360.95,808.66"/>
    </edge>
    <edge id=":220_w2" function="walkingarea">
        <lane id=":220_w2_0" index="0" allow="pedestrian" speed="2.78" length="2.58" width="4.00" shape="347.91,811.53 346.30,812.73 346.53,815.27 348.32,816.16 348.65,815.35 348.82,814.56 348.83,813.78 348.68,813.02 348.37,812.27"/>
    </edge>
    <edge id=":226_w0" function="walkingarea">
        <lane id=":226_w0_0" index="0" allow="pedestrian" speed="2.78" length="11.60" width="2.00" shape="493.59,906.07 491.87,907.10 503.53,900.09 501.82,901.12"/>
    </edge>
    <edge id=":239_0" function="internal">
        <lane id=":239_0_0" index="0" disallow="pedestrian" speed="6.21" length="10.52" shape="355.69,467.19 354.31,464.45 352.53,463.18 350.35,463.38 347.77,465.05"/>
    </edge>
    <edge id=":239_1" function="internal">
        <lane id=":239_1_0" index="0" disallow="pedestrian" speed="9.59" length="27.00" shape="343.57,460.22 350.15,455.92 356.11,454.96 361.10,457.59 364.78,464.08"/>
        <lane id=":239_1_1" index="1" disallow="pedestrian" speed="8.47" length="20.77" shape="345.67,462.64 351.08,458.97 355.56,458.16 359.12,460.21 361.75,465.12"/>
    </edge>
    <edge id=":239_c0" function="crossing" crossingEdges="304 -304">
        <lane id=":239_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="365.65,461.67 353.53,465.81" outlineShape="366.29,463.56 354.18,467.70 353.59,466.36 352.87,465.45 352.04,464.99 351.08,464.97 352.89,463.92 365.00,459.78 363.94,460.14 364.05,460.21"/>
    </edge>
    <edge id=":239_w0" function="walkingarea">
        <lane id=":239_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.45" width="4.00" shape="348.82,466.26 350.13,467.77 352.29,468.35 354.18,467.70 353.59,466.36 352.87,465.45 352.04,464.99 351.08,464.97 350.01,465.40"/>
    </edge>
    <edge id=":239_w1" function="walkingarea">
        <lane id=":239_w1_0" index="0" allow="pedestrian" speed="2.78" length="17.37" width="4.00" shape="366.29,463.56 368.19,462.92 365.65,459.19 361.41,456.48 356.14,454.87 350.55,454.45 345.34,455.30 341.21,457.51 342.52,459.02 346.22,456.98 350.81,456.15 355.71,456.44 360.32,457.82 364.05,460.21"/>
    </edge>
    <edge id=":247_0" function="internal">
        <lane id=":247_0_0" index="0" disallow="pedestrian" speed="6.67" length="5.94" shape="584.01,672.16 580.98,671.40 578.59,671.68 578.27,671.93"/>
    </edge>
    <edge id=":247_1" function="internal">
        <lane id=":247_1_0" index="0" disallow="pedestrian" speed="13.89" length="21.94" shape="584.01,672.16 578.22,669.84 573.93,667.86 569.75,665.64 564.32,662.57"/>
    </edge>
    <edge id=":247_2" function="internal">
        <lane id=":247_2_0" index="0" disallow="pedestrian" speed="11.75" length="5.20" shape="584.01,672.16 579.89,669.60 579.69,669.32"/>
    </edge>
    <edge id=":247_12" function="internal">
        <lane id=":247_12_0" index="0" disallow="pedestrian" speed="6.67" length="4.41" shape="578.27,671.93 576.86,673.02 575.77,675.42"/>
    </edge>
    <edge id=":247_13" function="internal">
        <lane id=":247_13_0" index="0" disallow="pedestrian" speed="11.75" length="17.67" shape="579.69,669.32 576.94,665.52 575.17,659.94 574.57,652.84"/>
    </edge>
    <edge id=":247_3" function="internal">
        <lane id=":247_3_0" index="0" disallow="pedestrian" speed="10.32" length="12.52" shape="580.97,652.83 581.24,659.38 582.03,664.29 582.40,665.21"/>
    </edge>
    <edge id=":247_4" function="internal">
        <lane id=":247_4_0" index="0" disallow="pedestrian" speed="13.89" length="23.32" shape="580.97,652.83 580.52,659.89 579.32,664.84 577.65,669.43 575.77,675.42"/>
    </edge>
    <edge id=":247_5" function="internal">
        <lane id=":247_5_0" index="0" disallow="pedestrian" speed="8.50" length="8.32" shape="577.77,652.84 576.94,659.95 576.32,660.93"/>
    </edge>
    <edge id=":247_14" function="internal">
        <lane id=":247_14_0" index="0" disallow="pedestrian" speed="10.32" length="4.96" shape="582.40,665.21 583.34,667.55 585.16,669.18"/>
    </edge>
    <edge id=":247_15" function="internal">
        <lane id=":247_15_0" index="0" disallow="pedestrian" speed="8.50" length="14.17" shape="576.32,660.93 574.42,663.94 570.21,664.81 564.32,662.57"/>
    </edge>
    <edge id=":247_6" function="internal">
        <lane id=":247_6_0" index="0" disallow="pedestrian" speed="6.18" length="7.00" shape="567.46,656.99 570.58,658.24 572.80,657.97 573.63,656.84"/>
    </edge>
    <edge id=":247_7" function="internal">
        <lane id=":247_7_0" index="0" disallow="pedestrian" speed="13.89" length="21.60" shape="567.46,656.99 572.86,660.62 576.32,663.72 579.77,666.50 585.16,669.18"/>
    </edge>
    <edge id=":247_8" function="internal">
        <lane id=":247_8_0" index="0" disallow="pedestrian" speed="10.44" length="6.65" shape="565.89,659.78 571.07,663.33 571.32,663.61"/>
    </edge>
    <edge id=":247_16" function="internal">
        <lane id=":247_16_0" index="0" disallow="pedestrian" speed="6.18" length="4.19" shape="573.63,656.84 574.13,656.17 574.57,652.84"/>
    </edge>
    <edge id=":247_17" function="internal">
        <lane id=":247_17_0" index="0" disallow="pedestrian" speed="10.44" length="13.29" shape="571.32,663.61 574.44,667.12 576.01,671.15 575.77,675.42"/>
    </edge>
    <edge id=":247_9" function="internal">
        <lane id=":247_9_0" index="0" disallow="pedestrian" speed="8.67" length="9.42" shape="569.58,673.81 569.95,670.40 569.20,667.39 567.51,665.04"/>
    </edge>
    <edge id=":247_10" function="internal">
        <lane id=":247_10_0" index="0" disallow="pedestrian" speed="13.89" length="21.68" shape="569.58,673.81 571.50,667.54 573.10,663.16 574.18,658.87 574.57,652.84"/>
    </edge>
    <edge id=":247_11" function="internal">
        <lane id=":247_11_0" index="0" disallow="pedestrian" speed="8.13" length="4.45" shape="572.68,674.61 574.36,670.78 574.57,670.61"/>
    </edge>
    <edge id=":247_18" function="internal">
        <lane id=":247_18_0" index="0" disallow="pedestrian" speed="8.67" length="4.06" shape="567.51,665.04 567.32,664.78 564.32,662.57"/>
    </edge>
    <edge id=":247_19" function="internal">
        <lane id=":247_19_0" index="0" disallow="pedestrian" speed="8.13" length="11.49" shape="574.57,670.61 577.01,668.60 580.61,668.06 585.16,669.18"/>
    </edge>
    <edge id=":247_c0" function="crossing" crossingEdges="323 -323">
        <lane id=":247_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="583.87,666.96 581.57,672.94" outlineShape="585.74,667.68 583.40,673.75 581.87,673.18 580.51,673.03 579.38,673.22 583.30,662.88 583.37,663.36 583.99,665.49 584.77,666.93"/>
    </edge>
    <edge id=":247_c1" function="crossing" crossingEdges="311 -311">
        <lane id=":247_c1_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="572.98,654.84 582.58,654.83" outlineShape="572.97,652.84 582.57,652.83 582.66,656.83 572.98,656.84 570.89,656.48 571.80,656.25 572.45,655.56 572.85,654.43"/>
    </edge>
    <edge id=":247_c2" function="crossing" crossingEdges="-248 248">
        <lane id=":247_c2_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="565.27,664.94 569.99,656.59" outlineShape="563.53,663.96 568.25,655.60 569.70,656.27 570.88,656.48 571.80,656.25 572.45,655.57 571.73,657.57 567.01,665.93 566.69,666.50 565.34,665.17"/>
    </edge>
    <edge id=":247_c3" function="crossing" crossingEdges="309 -309">
        <lane id=":247_c3_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="577.82,673.88 568.53,671.47" outlineShape="577.42,675.84 568.03,673.41 568.34,671.47 568.22,669.68 568.10,669.29 569.03,669.53 578.33,671.95 580.37,673.06 579.38,673.22 578.48,673.75 577.79,674.62"/>
    </edge>
    <edge id=":247_w0" function="walkingarea">
        <lane id=":247_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.87" width="4.00" shape="577.32,675.82 579.26,676.32 582.72,675.52 583.44,673.66 581.87,673.18 580.51,673.03 579.38,673.22 578.48,673.75 577.79,674.62"/>
    </edge>
    <edge id=":247_w1" function="walkingarea">
        <lane id=":247_w1_0" index="0" allow="pedestrian" speed="2.78" length="9.56" width="4.00" shape="585.74,667.68 586.45,665.82 584.57,652.83 582.57,652.83 582.67,657.03 582.93,660.54 583.37,663.36 583.99,665.49 584.77,666.93"/>
    </edge>
    <edge id=":247_w2" function="walkingarea">
        <lane id=":247_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.36" width="4.00" shape="572.97,652.84 570.97,652.84 569.24,653.86 568.25,655.60 569.70,656.27 570.88,656.48 571.80,656.25 572.45,655.56 572.85,654.43"/>
    </edge>
    <edge id=":247_w3" function="walkingarea">
        <lane id=":247_w3_0" index="0" allow="pedestrian" speed="2.78" length="6.34" width="4.00" shape="563.53,663.96 562.54,665.70 566.09,672.90 568.03,673.41 568.34,671.47 568.22,669.68 567.69,668.03 566.72,666.53 565.34,665.17"/>
    </edge>
    <edge id=":269_0" function="internal">
        <lane id=":269_0_0" index="0" disallow="pedestrian" speed="12.12" length="11.11" shape="397.12,567.68 393.83,566.22 391.29,565.35 389.33,564.00 387.79,561.10"/>
        <lane id=":269_0_1" index="1" disallow="pedestrian" speed="11.26" length="11.11" shape="397.12,567.68 394.55,566.11 392.96,564.70 391.88,562.88 390.82,560.06"/>
    </edge>
    <edge id=":269_2" function="internal">
        <lane id=":269_2_0" index="0" disallow="pedestrian" speed="8.40" length="6.74" shape="396.88,557.99 397.45,559.52 398.04,560.51 398.90,561.27 400.29,562.12"/>
        <lane id=":269_2_1" index="1" disallow="pedestrian" speed="9.93" length="6.74" shape="393.85,559.03 394.66,561.20 395.50,562.61 396.73,563.69 398.71,564.90"/>
    </edge>
    <edge id=":269_c0" function="crossing" crossingEdges="-270 270">
        <lane id=":269_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="399.35,559.74 394.59,568.08" outlineShape="401.08,560.73 396.33,569.07 396.28,569.15 396.33,569.07 393.84,567.85 392.67,567.41 392.86,567.09 397.61,558.75 398.72,557.36 398.39,557.47 398.70,558.33 398.99,558.97 399.31,559.46 399.72,559.86 400.29,560.26"/>
    </edge>
    <edge id=":269_w0" function="walkingarea">
        <lane id=":269_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.85" width="4.00" shape="386.28,561.61 384.39,562.26 385.56,564.94 386.89,566.63 388.44,567.71 390.32,568.52 392.59,569.43 395.34,570.80 396.33,569.07 393.84,567.85 391.76,567.07 390.03,566.40 388.58,565.49 387.35,564.01"/>
    </edge>
    <edge id=":269_w1" function="walkingarea">
        <lane id=":269_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.78" width="4.00" shape="401.08,560.73 402.07,558.99 400.29,556.83 398.39,557.47 398.70,558.33 398.99,558.97 399.31,559.46 399.72,559.86 400.29,560.26"/>
    </edge>
    <edge id=":273_0" function="internal">
        <lane id=":273_0_0" index="0" disallow="pedestrian" speed="9.11" length="22.38" shape="446.62,118.65 444.10,112.78 444.35,107.98 447.37,104.24 453.17,101.57"/>
        <lane id=":273_0_1" index="1" disallow="pedestrian" speed="8.50" length="19.33" shape="446.62,118.65 444.81,114.03 445.44,110.16 448.53,107.03 454.08,104.63"/>
    </edge>
    <edge id=":273_2" function="internal">
        <lane id=":273_2_0" index="0" disallow="pedestrian" speed="6.27" length="5.69" shape="455.00,107.70 452.42,108.89 451.07,110.56 451.03,111.26"/>
        <lane id=":273_2_1" index="1" disallow="pedestrian" speed="7.11" length="8.75" shape="455.00,107.70 451.06,109.35 448.80,111.45 448.50,112.81"/>
    </edge>
    <edge id=":273_4" function="internal">
        <lane id=":273_4_0" index="0" disallow="pedestrian" speed="6.27" length="4.28" shape="451.03,111.26 450.96,112.69 452.08,115.31"/>
        <lane id=":273_4_1" index="1" disallow="pedestrian" speed="7.11" length="4.40" shape="448.50,112.81 448.23,113.99 449.35,116.98"/>
    </edge>
    <edge id=":273_c0" function="crossing" crossingEdges="-274 274">
        <lane id=":273_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="452.41,112.77 444.22,117.77" outlineShape="453.45,114.47 445.26,119.48 442.21,116.66 443.55,120.52 445.26,119.48 443.17,116.07 451.36,111.06 453.32,110.36 452.75,111.20 452.61,112.15 452.84,113.24"/>
    </edge>
    <edge id=":273_w0" function="walkingarea">
        <lane id=":273_w0_0" index="0" allow="pedestrian" speed="2.78" length="15.02" width="4.00" shape="452.71,100.03 452.14,98.12 448.55,100.10 445.58,103.43 443.41,107.62 442.22,112.19 442.21,116.65 443.55,120.52 445.26,119.48 442.99,114.90 442.13,110.85 442.67,107.34 444.61,104.37 447.96,101.93"/>
    </edge>
    <edge id=":273_w1" function="walkingarea">
        <lane id=":273_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.49" width="4.00" shape="453.45,114.47 455.16,113.43 456.03,111.15 455.46,109.23 454.18,109.74 453.27,110.40 452.75,111.20 452.61,112.15 452.84,113.24"/>
    </edge>
    <edge id=":277_0" function="internal">
        <lane id=":277_0_0" index="0" disallow="pedestrian" speed="13.89" length="0.60" shape="367.41,227.43 367.23,227.46 367.11,227.48 367.00,227.51 366.83,227.57"/>
    </edge>
    <edge id=":277_1" function="internal">
        <lane id=":277_1_0" index="0" disallow="pedestrian" speed="13.89" length="1.41" shape="364.90,221.46 365.38,221.32 365.71,221.23 366.04,221.17 366.53,221.10"/>
        <lane id=":277_1_1" index="1" disallow="pedestrian" speed="13.89" length="1.41" shape="365.86,224.51 366.19,224.41 366.41,224.36 366.64,224.31 366.97,224.27"/>
    </edge>
    <edge id=":277_c0" function="crossing" crossingEdges="-278 278">
        <lane id=":277_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="364.33,219.79 365.65,229.29" outlineShape="366.31,219.51 367.63,229.02 367.71,230.37 367.91,231.00 367.65,229.12 363.67,229.57 362.35,220.06 363.82,218.03 364.42,219.94 364.82,219.81 365.11,219.73 365.35,219.66 365.60,219.62 365.90,219.57"/>
    </edge>
    <edge id=":277_w0" function="walkingarea">
        <lane id=":277_w0_0" index="0" allow="pedestrian" speed="2.78" length="1.50" width="4.00" shape="367.31,229.09 367.91,231.00 367.63,229.02 367.56,229.03 367.51,229.04 367.47,229.05 367.42,229.06 367.37,229.07"/>
    </edge>
    <edge id=":277_w1" function="walkingarea">
        <lane id=":277_w1_0" index="0" allow="pedestrian" speed="2.78" length="1.72" width="4.00" shape="366.31,219.51 366.04,217.53 365.56,217.60 365.20,217.65 364.91,217.71 364.63,217.78 364.28,217.88 363.82,218.03 364.42,219.94 364.82,219.81 365.11,219.73 365.35,219.66 365.60,219.62 365.90,219.57"/>
    </edge>
    <edge id=":283_0" function="internal">
        <lane id=":283_0_0" index="0" disallow="pedestrian" speed="6.40" length="5.09" shape="608.45,174.86 607.36,172.49 605.78,171.13 605.39,171.06"/>
    </edge>
    <edge id=":283_1" function="internal">
        <lane id=":283_1_0" index="0" disallow="pedestrian" speed="13.89" length="19.43" shape="608.45,174.86 606.69,169.17 605.66,165.16 605.38,161.10 605.86,155.21"/>
        <lane id=":283_1_1" index="1" disallow="pedestrian" speed="13.89" length="19.43" shape="611.52,173.95 609.86,168.63 608.88,164.89 608.60,161.08 609.03,155.58"/>
    </edge>
    <edge id=":283_8" function="internal">
        <lane id=":283_8_0" index="0" disallow="pedestrian" speed="6.40" length="4.29" shape="605.39,171.06 603.73,170.77 601.20,171.41"/>
    </edge>
    <edge id=":283_3" function="internal">
        <lane id=":283_3_0" index="0" disallow="pedestrian" speed="13.89" length="17.47" shape="612.21,155.95 611.82,161.07 612.10,164.61 613.03,168.08 614.58,173.04"/>
    </edge>
    <edge id=":283_4" function="internal">
        <lane id=":283_4_0" index="0" disallow="pedestrian" speed="11.42" length="3.44" shape="612.21,155.95 611.23,159.24"/>
    </edge>
    <edge id=":283_9" function="internal">
        <lane id=":283_9_0" index="0" disallow="pedestrian" speed="11.42" length="14.89" shape="611.23,159.24 611.11,159.66 608.70,162.99 604.99,165.92 599.98,168.46"/>
    </edge>
    <edge id=":283_5" function="internal">
        <lane id=":283_5_0" index="0" disallow="pedestrian" speed="9.15" length="7.10" shape="597.53,162.54 600.99,160.87 603.54,159.08 603.63,158.97"/>
        <lane id=":283_5_1" index="1" disallow="pedestrian" speed="10.35" length="10.70" shape="598.76,165.50 602.99,163.39 606.12,161.04 607.37,159.41"/>
    </edge>
    <edge id=":283_7" function="internal">
        <lane id=":283_7_0" index="0" disallow="pedestrian" speed="9.18" length="16.45" shape="598.76,165.50 604.28,164.09 608.76,164.88 612.19,167.86 612.89,169.37"/>
    </edge>
    <edge id=":283_10" function="internal">
        <lane id=":283_10_0" index="0" disallow="pedestrian" speed="9.15" length="4.45" shape="603.63,158.97 605.16,157.20 605.86,155.21"/>
        <lane id=":283_10_1" index="1" disallow="pedestrian" speed="10.35" length="4.23" shape="607.37,159.41 608.13,158.43 609.03,155.58"/>
    </edge>
    <edge id=":283_11" function="internal">
        <lane id=":283_11_0" index="0" disallow="pedestrian" speed="9.18" length="4.04" shape="612.89,169.37 614.58,173.04"/>
    </edge>
    <edge id=":283_c0" function="crossing" crossingEdges="-286 286">
        <lane id=":283_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="615.55,170.66 606.35,173.40" outlineShape="616.12,172.58 606.92,175.32 606.82,175.35 606.44,174.13 605.81,173.25 605.04,172.69 604.11,172.44 603.88,172.46 605.77,171.49 614.97,168.75 615.06,169.17"/>
    </edge>
    <edge id=":283_c1" function="crossing" crossingEdges="329 -329">
        <lane id=":283_c1_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="604.04,157.01 613.57,158.12" outlineShape="604.17,155.01 613.80,156.13 613.47,159.66 613.47,160.12 601.39,158.71 602.25,158.11 603.29,157.09 603.96,156.07 604.27,155.02"/>
    </edge>
    <edge id=":283_c2" function="crossing" crossingEdges="-284 284">
        <lane id=":283_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="603.66,172.13 598.77,160.30" outlineShape="601.82,172.89 596.92,161.07 599.06,160.09 600.51,159.29 600.61,159.53 605.51,171.36 605.95,173.44 605.81,173.25 605.04,172.69 604.11,172.44 603.04,172.51"/>
    </edge>
    <edge id=":283_w0" function="walkingarea">
        <lane id=":283_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.32" width="4.00" shape="601.82,172.89 602.58,174.74 605.00,175.89 606.92,175.32 606.44,174.13 605.81,173.25 605.04,172.69 604.11,172.44 603.04,172.51"/>
    </edge>
    <edge id=":283_w1" function="walkingarea">
        <lane id=":283_w1_0" index="0" allow="pedestrian" speed="2.78" length="10.40" width="4.00" shape="616.12,172.58 618.03,172.01 615.79,156.37 613.80,156.13 613.47,159.66 613.45,162.30 613.71,164.47 614.25,166.61 615.06,169.17"/>
    </edge>
    <edge id=":283_w2" function="walkingarea">
        <lane id=":283_w2_0" index="0" allow="pedestrian" speed="2.78" length="5.73" width="4.00" shape="604.27,155.02 602.28,154.79 596.15,159.22 596.92,161.07 599.06,160.09 600.84,159.11 602.25,158.11 603.29,157.09 603.96,156.07"/>
    </edge>
    <edge id=":297_0" function="internal">
        <lane id=":297_0_0" index="0" disallow="pedestrian" speed="6.91" length="6.99" shape="313.81,916.79 311.97,914.95 309.76,914.37 307.72,914.90"/>
    </edge>
    <edge id=":297_1" function="internal">
        <lane id=":297_1_0" index="0" disallow="pedestrian" speed="13.89" length="20.58" shape="313.81,916.79 310.47,912.01 307.77,908.99 304.46,906.64 299.33,903.86"/>
        <lane id=":297_1_1" index="1" disallow="pedestrian" speed="13.89" length="20.58" shape="316.47,915.00 312.85,909.83 309.93,906.57 306.36,904.03 300.81,901.02"/>
    </edge>
    <edge id=":297_3" function="internal">
        <lane id=":297_3_0" index="0" disallow="pedestrian" speed="12.40" length="6.91" shape="316.47,915.00 313.81,909.94 313.54,908.78"/>
    </edge>
    <edge id=":297_15" function="internal">
        <lane id=":297_15_0" index="0" disallow="pedestrian" speed="6.91" length="4.07" shape="307.72,914.90 307.18,915.04 304.25,916.97"/>
    </edge>
    <edge id=":297_16" function="internal">
        <lane id=":297_16_0" index="0" disallow="pedestrian" speed="12.40" length="14.59" shape="313.54,908.78 312.64,904.86 312.96,899.75 314.77,894.61"/>
    </edge>
    <edge id=":297_4" function="internal">
        <lane id=":297_4_0" index="0" disallow="pedestrian" speed="10.91" length="12.34" shape="320.51,897.46 318.51,902.29 317.61,906.53 317.77,909.30"/>
    </edge>
    <edge id=":297_5" function="internal">
        <lane id=":297_5_0" index="0" disallow="pedestrian" speed="13.89" length="25.07" shape="320.51,897.46 316.96,904.17 313.94,908.46 310.14,912.12 304.25,916.97"/>
        <lane id=":297_5_1" index="1" disallow="pedestrian" speed="13.89" length="25.07" shape="317.64,896.04 314.28,902.39 311.41,906.44 307.80,909.91 302.22,914.50"/>
    </edge>
    <edge id=":297_7" function="internal">
        <lane id=":297_7_0" index="0" disallow="pedestrian" speed="9.36" length="5.38" shape="317.64,896.04 314.55,900.44"/>
    </edge>
    <edge id=":297_17" function="internal">
        <lane id=":297_17_0" index="0" disallow="pedestrian" speed="10.91" length="4.18" shape="317.77,909.30 317.82,910.17 319.12,913.21"/>
    </edge>
    <edge id=":297_18" function="internal">
        <lane id=":297_18_0" index="0" disallow="pedestrian" speed="9.36" length="14.72" shape="314.55,900.44 310.72,902.75 306.14,902.94 300.81,901.02"/>
    </edge>
    <edge id=":297_8" function="internal">
        <lane id=":297_8_0" index="0" disallow="pedestrian" speed="6.65" length="5.28" shape="303.77,895.35 306.38,896.31 308.61,896.27 308.84,896.14"/>
    </edge>
    <edge id=":297_9" function="internal">
        <lane id=":297_9_0" index="0" disallow="pedestrian" speed="13.89" length="24.03" shape="303.77,895.35 309.79,899.27 313.26,903.21 315.83,907.69 319.12,913.21"/>
    </edge>
    <edge id=":297_10" function="internal">
        <lane id=":297_10_0" index="0" disallow="pedestrian" speed="8.47" length="4.92" shape="302.29,898.19 306.23,901.13"/>
    </edge>
    <edge id=":297_19" function="internal">
        <lane id=":297_19_0" index="0" disallow="pedestrian" speed="6.65" length="4.35" shape="308.84,896.14 310.45,895.23 311.90,893.19"/>
    </edge>
    <edge id=":297_20" function="internal">
        <lane id=":297_20_0" index="0" disallow="pedestrian" speed="8.47" length="16.05" shape="306.23,901.13 306.82,901.57 308.32,905.42 306.79,909.73 302.22,914.50"/>
    </edge>
    <edge id=":297_11" function="internal">
        <lane id=":297_11_0" index="0" disallow="pedestrian" speed="6.20" length="6.35" shape="300.19,912.03 302.29,909.75 302.85,907.62 302.38,906.68"/>
    </edge>
    <edge id=":297_12" function="internal">
        <lane id=":297_12_0" index="0" disallow="pedestrian" speed="13.89" length="22.74" shape="300.19,912.03 304.58,907.80 307.09,903.96 309.08,899.43 311.90,893.19"/>
        <lane id=":297_12_1" index="1" disallow="pedestrian" speed="13.89" length="22.74" shape="300.19,912.03 305.01,908.06 308.48,904.76 311.45,900.73 314.77,894.61"/>
    </edge>
    <edge id=":297_14" function="internal">
        <lane id=":297_14_0" index="0" disallow="pedestrian" speed="9.54" length="5.72" shape="300.19,912.03 305.02,908.97"/>
    </edge>
    <edge id=":297_21" function="internal">
        <lane id=":297_21_0" index="0" disallow="pedestrian" speed="6.20" length="4.25" shape="302.38,906.68 301.86,905.66 299.33,903.86"/>
    </edge>
    <edge id=":297_22" function="internal">
        <lane id=":297_22_0" index="0" disallow="pedestrian" speed="9.54" length="16.37" shape="305.02,908.97 305.74,908.51 310.75,907.53 315.21,909.10 319.12,913.21"/>
    </edge>
    <edge id=":297_c0" function="crossing" crossingEdges="354 -354">
        <lane id=":297_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="319.33,910.66 311.37,916.03" outlineShape="320.45,912.32 312.49,917.68 311.63,916.73 310.64,916.20 309.51,916.08 308.77,916.25 310.25,914.37 318.21,909.00 319.20,908.33 319.20,908.65 319.60,910.61"/>
    </edge>
    <edge id=":297_c1" function="crossing" crossingEdges="-298 298">
        <lane id=":297_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="309.58,894.27 321.05,899.96" outlineShape="310.47,892.48 321.94,898.17 320.60,901.18 320.38,901.86 320.16,901.75 308.69,896.06 306.99,894.73 308.08,894.65 309.01,894.25 309.81,893.53"/>
    </edge>
    <edge id=":297_c2" function="crossing" crossingEdges="412 -412">
        <lane id=":297_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="300.37,906.20 306.28,894.85" outlineShape="298.59,905.28 304.51,893.93 304.55,893.84 304.51,893.93 305.83,894.49 307.02,894.73 308.08,894.65 308.80,894.34 308.05,895.77 302.14,907.13 300.83,908.76 300.97,907.82 300.64,906.92 299.85,906.08"/>
    </edge>
    <edge id=":297_c3" function="crossing" crossingEdges="346 -346">
        <lane id=":297_c3_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="306.81,916.94 300.71,909.52" outlineShape="305.27,918.21 299.17,910.79 299.11,910.72 300.23,909.75 300.83,908.76 300.97,907.82 300.64,906.92 302.26,908.25 308.36,915.67 308.82,916.23 308.23,916.37 306.82,917.08"/>
    </edge>
    <edge id=":297_w0" function="walkingarea">
        <lane id=":297_w0_0" index="0" allow="pedestrian" speed="2.78" length="4.36" width="4.00" shape="305.27,918.21 306.54,919.75 310.83,918.80 312.49,917.68 311.63,916.73 310.64,916.20 309.51,916.08 308.23,916.37 306.82,917.08"/>
    </edge>
    <edge id=":297_w1" function="walkingarea">
        <lane id=":297_w1_0" index="0" allow="pedestrian" speed="2.78" length="8.82" width="4.00" shape="320.45,912.32 322.10,911.20 323.73,899.06 321.94,898.17 320.60,901.18 319.69,903.93 319.23,906.42 319.20,908.65 319.60,910.61"/>
    </edge>
    <edge id=":297_w2" function="walkingarea">
        <lane id=":297_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.61" width="4.00" shape="310.47,892.48 308.68,891.59 305.43,892.15 304.51,893.93 305.83,894.49 307.02,894.73 308.08,894.65 309.01,894.25 309.81,893.53"/>
    </edge>
    <edge id=":297_w3" function="walkingarea">
        <lane id=":297_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.36" width="4.00" shape="298.59,905.28 297.67,907.05 297.90,909.25 299.17,910.79 300.23,909.75 300.83,908.76 300.97,907.82 300.64,906.92 299.85,906.08"/>
    </edge>
    <edge id=":310_0" function="internal">
        <lane id=":310_0_0" index="0" disallow="pedestrian" speed="12.56" length="14.64" shape="574.47,553.60 574.03,550.75 572.72,547.72 570.54,544.51 567.48,541.12"/>
    </edge>
    <edge id=":310_1" function="internal">
        <lane id=":310_1_0" index="0" disallow="pedestrian" speed="13.89" length="21.12" shape="574.47,553.60 574.62,547.44 575.49,543.09 577.64,539.26 581.67,534.64"/>
    </edge>
    <edge id=":310_2" function="internal">
        <lane id=":310_2_0" index="0" disallow="pedestrian" speed="8.47" length="20.45" shape="574.47,553.60 575.36,548.24 578.03,545.17 582.49,544.40 588.73,545.93"/>
    </edge>
    <edge id=":310_3" function="internal">
        <lane id=":310_3_0" index="0" disallow="pedestrian" speed="6.22" length="6.14" shape="587.60,548.92 584.66,548.27 582.55,548.83 582.01,549.59"/>
    </edge>
    <edge id=":310_4" function="internal">
        <lane id=":310_4_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" shape="587.60,548.92 581.88,546.89 577.88,545.29 574.28,542.98 569.74,538.85"/>
    </edge>
    <edge id=":310_5" function="internal">
        <lane id=":310_5_0" index="0" disallow="pedestrian" speed="8.24" length="5.54" shape="587.60,548.92 582.66,546.42"/>
    </edge>
    <edge id=":310_13" function="internal">
        <lane id=":310_13_0" index="0" disallow="pedestrian" speed="6.22" length="4.26" shape="582.01,549.59 581.29,550.60 580.87,553.60"/>
    </edge>
    <edge id=":310_14" function="internal">
        <lane id=":310_14_0" index="0" disallow="pedestrian" speed="8.24" length="14.20" shape="582.66,546.42 581.85,546.01 578.94,542.66 578.88,538.87 581.67,534.64"/>
    </edge>
    <edge id=":310_6" function="internal">
        <lane id=":310_6_0" index="0" disallow="pedestrian" speed="6.78" length="12.91" shape="584.00,536.84 582.37,539.43 582.62,541.81 584.74,543.98 588.73,545.93"/>
    </edge>
    <edge id=":310_7" function="internal">
        <lane id=":310_7_0" index="0" disallow="pedestrian" speed="13.89" length="18.25" shape="584.00,536.84 581.03,540.87 580.23,544.34 580.53,548.25 580.87,553.60"/>
        <lane id=":310_7_1" index="1" disallow="pedestrian" speed="13.89" length="18.25" shape="584.00,536.84 580.41,540.94 578.52,544.30 577.79,548.12 577.67,553.60"/>
    </edge>
    <edge id=":310_9" function="internal">
        <lane id=":310_9_0" index="0" disallow="pedestrian" speed="8.50" length="16.43" shape="584.00,536.84 580.14,540.10 576.48,541.51 573.01,541.10 569.74,538.85"/>
    </edge>
    <edge id=":310_10" function="internal">
        <lane id=":310_10_0" index="0" disallow="pedestrian" speed="7.11" length="7.15" shape="572.00,536.58 574.11,537.97 576.43,538.11 578.54,537.18"/>
    </edge>
    <edge id=":310_11" function="internal">
        <lane id=":310_11_0" index="0" disallow="pedestrian" speed="13.89" length="19.44" shape="572.00,536.58 576.21,540.42 579.54,542.53 583.28,544.00 588.73,545.93"/>
    </edge>
    <edge id=":310_12" function="internal">
        <lane id=":310_12_0" index="0" disallow="pedestrian" speed="13.89" length="4.03" shape="572.00,536.58 574.47,539.76"/>
    </edge>
    <edge id=":310_15" function="internal">
        <lane id=":310_15_0" index="0" disallow="pedestrian" speed="7.11" length="4.05" shape="578.54,537.18 578.95,537.00 581.67,534.64"/>
    </edge>
    <edge id=":310_16" function="internal">
        <lane id=":310_16_0" index="0" disallow="pedestrian" speed="13.89" length="14.35" shape="574.47,539.76 576.25,543.66 577.31,548.27 577.67,553.60"/>
    </edge>
    <edge id=":310_c0" function="crossing" crossingEdges="-311 311">
        <lane id=":310_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="582.47,551.59 572.87,551.60" outlineShape="582.47,553.59 572.87,553.60 572.69,551.94 572.14,550.18 571.86,549.61 572.87,549.60 582.47,549.59 584.50,550.01 583.61,550.36 582.98,551.07 582.60,552.15"/>
    </edge>
    <edge id=":310_c1" function="crossing" crossingEdges="582 -582">
        <lane id=":310_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="587.42,543.73 585.17,549.72" outlineShape="589.29,544.43 587.04,550.42 587.01,550.51 587.04,550.42 585.64,550.03 584.50,550.01 583.61,550.36 582.98,551.07 583.30,549.02 585.54,543.02 585.70,542.60 587.07,543.46"/>
    </edge>
    <edge id=":310_c2" function="crossing" crossingEdges="524 -524">
        <lane id=":310_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="579.14,534.99 583.78,539.40" outlineShape="580.51,533.54 585.16,537.95 584.31,539.14 584.08,540.28 584.46,541.39 584.60,541.53 582.41,540.85 577.76,536.44 577.32,536.02 577.68,535.87 579.05,534.92"/>
    </edge>
    <edge id=":310_c3" function="crossing" crossingEdges="550 -550">
        <lane id=":310_c3_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="567.77,543.66 574.54,536.86" outlineShape="566.35,542.25 573.12,535.45 574.13,536.19 575.22,536.51 576.41,536.40 577.07,536.13 575.96,538.27 569.18,545.08 569.03,545.23 568.34,544.37"/>
    </edge>
    <edge id=":310_w0" function="walkingarea">
        <lane id=":310_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.04" width="4.00" shape="566.35,542.25 564.94,543.67 570.87,553.61 572.87,553.60 572.69,551.94 572.14,550.18 571.24,548.34 569.97,546.40 568.34,544.37"/>
    </edge>
    <edge id=":310_w1" function="walkingarea">
        <lane id=":310_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.36" width="4.00" shape="582.47,553.59 584.47,553.59 586.34,552.29 587.04,550.42 585.64,550.03 584.50,550.01 583.61,550.36 582.98,551.07 582.60,552.15"/>
    </edge>
    <edge id=":310_w2" function="walkingarea">
        <lane id=":310_w2_0" index="0" allow="pedestrian" speed="2.78" length="4.79" width="4.00" shape="589.29,544.43 589.99,542.55 586.61,539.32 585.16,537.95 584.31,539.14 584.08,540.28 584.46,541.39 585.46,542.44 587.07,543.46"/>
    </edge>
    <edge id=":310_w3" function="walkingarea">
        <lane id=":310_w3_0" index="0" allow="pedestrian" speed="2.78" length="4.60" width="4.00" shape="580.51,533.54 579.06,532.17 574.54,534.03 573.12,535.45 574.13,536.19 575.22,536.51 576.41,536.40 577.68,535.87 579.05,534.92"/>
    </edge>
    <edge id=":322_0" function="internal">
        <lane id=":322_0_0" index="0" disallow="pedestrian" speed="13.89" length="13.37" shape="649.54,687.88 647.69,691.36 645.82,693.49 644.18,695.69 643.03,699.36"/>
    </edge>
    <edge id=":322_1" function="internal">
        <lane id=":322_1_0" index="0" disallow="pedestrian" speed="8.00" length="4.06" shape="646.55,686.74 644.66,690.16 644.54,690.26"/>
    </edge>
    <edge id=":322_6" function="internal">
        <lane id=":322_6_0" index="0" disallow="pedestrian" speed="8.00" length="10.16" shape="644.54,690.26 642.14,692.14 638.98,692.70 635.17,691.83"/>
    </edge>
    <edge id=":322_2" function="internal">
        <lane id=":322_2_0" index="0" disallow="pedestrian" speed="6.50" length="9.05" shape="636.32,688.84 638.74,689.40 640.75,689.04 642.36,687.78 643.56,685.61"/>
    </edge>
    <edge id=":322_3" function="internal">
        <lane id=":322_3_0" index="0" disallow="pedestrian" speed="8.50" length="13.67" shape="636.32,688.84 639.73,690.65 641.98,693.00 643.08,695.91 643.03,699.36"/>
    </edge>
    <edge id=":322_4" function="internal">
        <lane id=":322_4_0" index="0" disallow="pedestrian" speed="7.08" length="5.09" shape="639.87,698.83 639.89,696.56 639.11,694.64 638.58,694.11"/>
    </edge>
    <edge id=":322_5" function="internal">
        <lane id=":322_5_0" index="0" disallow="pedestrian" speed="13.89" length="13.76" shape="639.87,698.83 640.59,694.81 641.23,692.09 642.11,689.43 643.56,685.61"/>
    </edge>
    <edge id=":322_7" function="internal">
        <lane id=":322_7_0" index="0" disallow="pedestrian" speed="7.08" length="4.15" shape="638.58,694.11 637.54,693.06 635.17,691.83"/>
    </edge>
    <edge id=":322_c0" function="crossing" crossingEdges="583 -583">
        <lane id=":322_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="641.35,686.91 650.33,690.32" outlineShape="642.06,685.04 651.13,688.48 650.86,692.66 652.91,689.16 651.22,688.52 649.62,692.19 640.64,688.78 638.79,687.72 639.13,687.73 640.06,687.49 640.85,686.96 641.52,686.15"/>
    </edge>
    <edge id=":322_c1" function="crossing" crossingEdges="-323 323">
        <lane id=":322_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="636.47,694.04 638.76,688.07" outlineShape="634.60,693.32 636.93,687.26 638.08,687.69 639.13,687.73 640.06,687.49 640.85,686.96 641.07,686.70 640.63,688.79 638.33,694.76 637.90,695.89 637.67,695.46 636.92,694.64 635.90,693.93"/>
    </edge>
    <edge id=":322_c2" function="crossing" crossingEdges="587 -587">
        <lane id=":322_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="644.94,697.65 638.63,696.59" outlineShape="644.61,699.63 638.30,698.56 638.36,697.42 638.15,696.39 637.67,695.46 636.92,694.64 636.22,694.16 645.95,695.79 645.30,697.01"/>
    </edge>
    <edge id=":322_w0" function="walkingarea">
        <lane id=":322_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.03" width="4.00" shape="644.61,699.63 646.58,699.96 652.91,689.16 651.04,688.45 649.84,690.93 648.59,692.61 647.37,693.91 646.24,695.24 645.30,697.01"/>
    </edge>
    <edge id=":322_w1" function="walkingarea">
        <lane id=":322_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="642.06,685.04 640.19,684.33 637.61,685.48 636.90,687.35 638.08,687.69 639.13,687.73 640.06,687.49 640.85,686.96 641.52,686.15"/>
    </edge>
    <edge id=":322_w2" function="walkingarea">
        <lane id=":322_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.73" width="4.00" shape="634.60,693.32 633.88,695.19 636.32,698.23 638.30,698.56 638.36,697.42 638.15,696.39 637.67,695.46 636.92,694.64 635.90,693.93"/>
    </edge>
    <edge id=":328_0" function="internal">
        <lane id=":328_0_0" index="0" disallow="pedestrian" speed="6.20" length="6.39" shape="629.38,68.15 626.49,66.98 624.30,67.20 623.58,67.99"/>
    </edge>
    <edge id=":328_1" function="internal">
        <lane id=":328_1_0" index="0" disallow="pedestrian" speed="13.89" length="17.92" shape="630.98,65.39 626.20,63.26 621.06,62.23 615.57,62.28 613.65,62.65"/>
    </edge>
    <edge id=":328_6" function="internal">
        <lane id=":328_6_0" index="0" disallow="pedestrian" speed="6.20" length="4.24" shape="623.58,67.99 622.82,68.82 622.03,71.84"/>
    </edge>
    <edge id=":328_7" function="internal">
        <lane id=":328_7_0" index="0" disallow="pedestrian" speed="13.89" length="4.01" shape="613.65,62.65 609.71,63.41"/>
    </edge>
    <edge id=":328_2" function="internal">
        <lane id=":328_2_0" index="0" disallow="pedestrian" speed="13.89" length="20.46" shape="608.86,60.33 615.35,59.08 621.47,59.04 627.22,60.22 628.91,60.98"/>
    </edge>
    <edge id=":328_3" function="internal">
        <lane id=":328_3_0" index="0" disallow="pedestrian" speed="8.78" length="7.05" shape="608.86,60.33 615.31,59.48 615.81,59.67"/>
    </edge>
    <edge id=":328_8" function="internal">
        <lane id=":328_8_0" index="0" disallow="pedestrian" speed="13.89" length="4.02" shape="628.91,60.98 632.59,62.62"/>
    </edge>
    <edge id=":328_9" function="internal">
        <lane id=":328_9_0" index="0" disallow="pedestrian" speed="8.78" length="15.40" shape="615.81,59.67 619.66,61.12 621.90,65.23 622.03,71.84"/>
    </edge>
    <edge id=":328_4" function="internal">
        <lane id=":328_4_0" index="0" disallow="pedestrian" speed="6.65" length="7.79" shape="615.68,71.09 615.73,66.99 614.75,64.35 614.00,63.90"/>
    </edge>
    <edge id=":328_5" function="internal">
        <lane id=":328_5_0" index="0" disallow="pedestrian" speed="8.47" length="17.00" shape="618.86,71.46 620.40,65.01 623.21,61.38 627.27,60.59 628.80,61.17"/>
    </edge>
    <edge id=":328_10" function="internal">
        <lane id=":328_10_0" index="0" disallow="pedestrian" speed="6.65" length="4.51" shape="614.00,63.90 612.75,63.15 609.71,63.41"/>
    </edge>
    <edge id=":328_11" function="internal">
        <lane id=":328_11_0" index="0" disallow="pedestrian" speed="8.47" length="4.05" shape="628.80,61.17 632.59,62.62"/>
    </edge>
    <edge id=":328_c0" function="crossing" crossingEdges="595 -595">
        <lane id=":328_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="631.66,60.23 626.84,68.54" outlineShape="633.39,61.23 628.58,69.54 627.22,68.90 626.08,68.69 625.15,68.89 624.43,69.52 625.11,67.53 629.93,59.23 629.79,59.47"/>
    </edge>
    <edge id=":328_c1" function="crossing" crossingEdges="593 -593">
        <lane id=":328_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="612.07,64.42 610.35,58.25" outlineShape="610.14,64.95 608.43,58.79 611.80,56.00 607.89,56.86 608.40,58.69 612.28,57.72 614.00,63.88 613.68,66.15 613.53,65.77 612.71,65.02 611.59,64.75"/>
    </edge>
    <edge id=":328_c2" function="crossing" crossingEdges="-329 329">
        <lane id=":328_c2_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="623.86,70.03 614.32,68.92" outlineShape="623.62,72.02 614.09,70.91 613.99,70.90 614.09,70.91 614.21,68.72 614.03,67.01 613.97,66.87 614.55,66.93 624.09,68.05 626.08,68.69 625.15,68.89 624.43,69.52 623.92,70.56"/>
    </edge>
    <edge id=":328_w0" function="walkingarea">
        <lane id=":328_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.36" width="4.00" shape="623.62,72.02 625.61,72.25 627.57,71.27 628.58,69.54 627.22,68.90 626.08,68.69 625.15,68.89 624.43,69.52 623.92,70.56"/>
    </edge>
    <edge id=":328_w1" function="walkingarea">
        <lane id=":328_w1_0" index="0" allow="pedestrian" speed="2.78" length="16.50" width="4.00" shape="633.39,61.23 634.39,59.50 630.41,57.55 626.26,56.20 621.93,55.46 617.42,55.32 612.74,55.79 607.89,56.86 608.43,58.79 613.01,57.77 617.43,57.33 621.67,57.45 625.75,58.14 629.65,59.40"/>
    </edge>
    <edge id=":328_w2" function="walkingarea">
        <lane id=":328_w2_0" index="0" allow="pedestrian" speed="2.78" length="4.41" width="4.00" shape="610.14,64.95 610.68,66.88 612.10,70.68 614.09,70.91 614.21,68.72 614.03,67.01 613.53,65.77 612.71,65.02 611.59,64.75"/>
    </edge>
    <edge id=":335_0" function="internal">
        <lane id=":335_0_0" index="0" disallow="pedestrian" speed="13.66" length="16.55" shape="109.93,482.09 102.99,484.80 97.78,487.47 95.19,489.42"/>
    </edge>
    <edge id=":335_1" function="internal">
        <lane id=":335_1_0" index="0" disallow="pedestrian" speed="13.89" length="25.09" shape="109.93,482.09 102.62,484.75 97.29,486.21 91.98,486.08 84.70,483.95"/>
        <lane id=":335_1_1" index="1" disallow="pedestrian" speed="13.89" length="25.09" shape="108.87,479.07 102.19,481.53 97.31,482.93 92.45,482.86 85.80,480.95"/>
    </edge>
    <edge id=":335_3" function="internal">
        <lane id=":335_3_0" index="0" disallow="pedestrian" speed="8.50" length="8.23" shape="108.87,479.07 101.84,480.63 100.84,480.40"/>
    </edge>
    <edge id=":335_13" function="internal">
        <lane id=":335_13_0" index="0" disallow="pedestrian" speed="13.66" length="4.29" shape="95.19,489.42 94.28,490.11 92.50,492.71"/>
    </edge>
    <edge id=":335_14" function="internal">
        <lane id=":335_14_0" index="0" disallow="pedestrian" speed="8.50" length="14.36" shape="100.84,480.40 97.24,479.56 95.05,475.85 95.28,469.50"/>
    </edge>
    <edge id=":335_4" function="internal">
        <lane id=":335_4_0" index="0" disallow="pedestrian" speed="6.17" length="7.04" shape="101.57,470.68 101.39,474.05 102.37,476.07 103.73,476.49"/>
    </edge>
    <edge id=":335_5" function="internal">
        <lane id=":335_5_0" index="0" disallow="pedestrian" speed="13.89" length="23.93" shape="101.57,470.68 99.70,477.74 97.47,482.56 95.02,486.94 92.50,492.71"/>
    </edge>
    <edge id=":335_6" function="internal">
        <lane id=":335_6_0" index="0" disallow="pedestrian" speed="8.80" length="6.37" shape="98.42,470.09 96.62,476.19"/>
    </edge>
    <edge id=":335_15" function="internal">
        <lane id=":335_15_0" index="0" disallow="pedestrian" speed="6.17" length="4.19" shape="103.73,476.49 104.51,476.73 107.81,476.05"/>
    </edge>
    <edge id=":335_16" function="internal">
        <lane id=":335_16_0" index="0" disallow="pedestrian" speed="8.80" length="13.20" shape="96.62,476.19 93.91,480.04 90.30,481.62 85.80,480.95"/>
    </edge>
    <edge id=":335_7" function="internal">
        <lane id=":335_7_0" index="0" disallow="pedestrian" speed="6.68" length="6.65" shape="87.99,474.93 90.64,475.40 92.74,474.64 93.81,473.29"/>
    </edge>
    <edge id=":335_8" function="internal">
        <lane id=":335_8_0" index="0" disallow="pedestrian" speed="13.89" length="20.56" shape="87.99,474.93 93.70,477.00 97.89,478.00 102.07,477.74 107.81,476.05"/>
    </edge>
    <edge id=":335_9" function="internal">
        <lane id=":335_9_0" index="0" disallow="pedestrian" speed="8.96" length="3.09" shape="86.89,477.94 89.58,479.46"/>
    </edge>
    <edge id=":335_17" function="internal">
        <lane id=":335_17_0" index="0" disallow="pedestrian" speed="6.68" length="4.11" shape="93.81,473.29 94.29,472.68 95.28,469.50"/>
    </edge>
    <edge id=":335_18" function="internal">
        <lane id=":335_18_0" index="0" disallow="pedestrian" speed="8.96" length="14.87" shape="89.58,479.46 90.85,480.18 93.11,483.39 93.66,487.57 92.50,492.71"/>
    </edge>
    <edge id=":335_10" function="internal">
        <lane id=":335_10_0" index="0" disallow="pedestrian" speed="6.91" length="6.15" shape="89.48,491.63 89.89,489.18 89.23,487.09 88.19,486.05"/>
    </edge>
    <edge id=":335_11" function="internal">
        <lane id=":335_11_0" index="0" disallow="pedestrian" speed="13.89" length="22.92" shape="89.48,491.63 91.55,485.58 92.95,480.72 94.07,475.78 95.28,469.50"/>
    </edge>
    <edge id=":335_12" function="internal">
        <lane id=":335_12_0" index="0" disallow="pedestrian" speed="13.89" length="6.43" shape="89.48,491.63 92.03,486.73 92.65,486.06"/>
    </edge>
    <edge id=":335_19" function="internal">
        <lane id=":335_19_0" index="0" disallow="pedestrian" speed="6.91" length="4.11" shape="88.19,486.05 87.50,485.34 84.70,483.95"/>
    </edge>
    <edge id=":335_20" function="internal">
        <lane id=":335_20_0" index="0" disallow="pedestrian" speed="13.89" length="18.42" shape="92.65,486.06 95.94,482.50 101.20,478.94 107.81,476.05"/>
    </edge>
    <edge id=":335_c0" function="crossing" crossingEdges="-336 336">
        <lane id=":335_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="105.40,475.20 108.57,484.26" outlineShape="107.29,474.54 110.46,483.60 106.71,485.00 103.51,475.86 103.16,473.77 103.67,474.55 104.54,474.94 105.74,474.94"/>
    </edge>
    <edge id=":335_c1" function="crossing" crossingEdges="666 -666">
        <lane id=":335_c1_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="93.34,471.17 102.77,472.94" outlineShape="93.61,469.18 103.24,471.00 102.98,472.57 103.15,473.76 103.67,474.55 104.52,474.94 102.40,474.91 92.97,473.13 92.02,472.96 92.65,472.22 93.26,470.91"/>
    </edge>
    <edge id=":335_c2" function="crossing" crossingEdges="614 -614">
        <lane id=":335_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="86.03,486.14 90.42,474.12" outlineShape="84.15,485.46 88.54,473.43 88.57,473.34 89.82,473.73 90.93,473.62 91.88,473.12 92.44,472.46 92.30,474.80 87.91,486.83 87.59,487.70 86.87,486.92 85.69,486.14"/>
    </edge>
    <edge id=":335_c3" function="crossing" crossingEdges="604 -604">
        <lane id=":335_c3_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="94.68,491.37 88.65,489.21" outlineShape="94.00,493.25 87.98,491.09 88.24,489.89 88.15,488.80 87.69,487.81 87.00,487.06 89.32,487.33 95.35,489.48 96.82,490.01 96.54,490.20 94.90,491.75"/>
    </edge>
    <edge id=":335_w0" function="walkingarea">
        <lane id=":335_w0_0" index="0" allow="pedestrian" speed="2.78" length="12.05" width="4.00" shape="94.00,493.25 95.89,493.92 111.12,485.49 110.46,483.60 105.87,485.31 102.02,486.98 98.91,488.61 96.54,490.20 94.90,491.75"/>
    </edge>
    <edge id=":335_w1" function="walkingarea">
        <lane id=":335_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.36" width="4.00" shape="107.29,474.54 106.63,472.65 105.11,471.35 103.14,470.98 102.98,472.57 103.15,473.76 103.67,474.55 104.54,474.94 105.74,474.94"/>
    </edge>
    <edge id=":335_w2" function="walkingarea">
        <lane id=":335_w2_0" index="0" allow="pedestrian" speed="2.78" length="4.01" width="4.00" shape="93.71,469.20 91.74,468.83 89.22,471.55 88.54,473.43 89.82,473.73 90.93,473.62 91.88,473.12 92.65,472.22 93.26,470.91"/>
    </edge>
    <edge id=":335_w3" function="walkingarea">
        <lane id=":335_w3_0" index="0" allow="pedestrian" speed="2.78" length="4.04" width="4.00" shape="84.15,485.46 83.47,487.33 86.09,490.42 87.98,491.09 88.24,489.89 88.15,488.80 87.69,487.81 86.87,486.92 85.69,486.14"/>
    </edge>
    <edge id=":34_0" function="internal">
        <lane id=":34_0_0" index="0" disallow="pedestrian" speed="7.80" length="14.24" shape="106.44,634.02 103.83,634.31 101.81,636.20 100.40,639.66 99.58,644.71"/>
    </edge>
    <edge id=":34_1" function="internal">
        <lane id=":34_1_0" index="0" disallow="pedestrian" speed="13.89" length="20.33" shape="106.44,634.02 100.63,633.75 96.72,634.95 92.82,636.87 87.07,638.75"/>
        <lane id=":34_1_1" index="1" disallow="pedestrian" speed="13.89" length="20.33" shape="106.44,634.02 100.52,633.26 96.39,633.38 92.27,634.22 86.38,635.62"/>
    </edge>
    <edge id=":34_3" function="internal">
        <lane id=":34_3_0" index="0" disallow="pedestrian" speed="13.89" length="21.57" shape="85.69,632.50 91.75,631.10 96.30,630.24 100.86,630.11 106.97,630.86"/>
    </edge>
    <edge id=":34_4" function="internal">
        <lane id=":34_4_0" index="0" disallow="pedestrian" speed="9.10" length="23.00" shape="85.69,632.50 92.29,632.00 96.80,633.87 99.23,638.10 99.58,644.71"/>
    </edge>
    <edge id=":34_5" function="internal">
        <lane id=":34_5_0" index="0" disallow="pedestrian" speed="6.25" length="5.89" shape="93.21,644.14 93.05,641.22 91.98,639.35 91.23,639.04"/>
        <lane id=":34_5_1" index="1" disallow="pedestrian" speed="7.80" length="12.54" shape="96.39,644.43 96.14,639.66 94.39,636.61 91.14,635.26 90.41,635.32"/>
    </edge>
    <edge id=":34_7" function="internal">
        <lane id=":34_7_0" index="0" disallow="pedestrian" speed="9.06" length="19.61" shape="96.39,644.43 97.56,637.90 99.71,633.47 102.85,631.12 106.97,630.86"/>
    </edge>
    <edge id=":34_8" function="internal">
        <lane id=":34_8_0" index="0" disallow="pedestrian" speed="6.25" length="4.27" shape="91.23,639.04 89.98,638.53 87.07,638.75"/>
        <lane id=":34_8_1" index="1" disallow="pedestrian" speed="7.80" length="4.04" shape="90.41,635.32 86.38,635.62"/>
    </edge>
    <edge id=":34_c0" function="crossing" crossingEdges="-35 35">
        <lane id=":34_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="105.27,628.95 104.20,635.26" outlineShape="107.24,629.28 106.17,635.59 104.89,635.66 103.79,636.31 102.87,637.56 102.22,634.92 103.30,628.61"/>
    </edge>
    <edge id=":34_c1" function="crossing" crossingEdges="58 -58">
        <lane id=":34_c1_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="89.37,639.88 87.30,630.51" outlineShape="87.41,640.31 85.34,630.94 85.32,630.84 89.24,630.03 91.32,639.45 91.34,641.51 90.77,640.72 89.93,640.27 88.81,640.13"/>
    </edge>
    <edge id=":34_c2" function="crossing" crossingEdges="56 -56">
        <lane id=":34_c2_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="101.35,642.86 91.79,642.01" outlineShape="101.18,644.85 91.61,644.00 91.51,643.99 91.61,642.59 91.33,641.50 90.77,640.72 89.93,640.27 91.97,640.02 101.53,640.87 101.78,640.89 101.56,641.83"/>
    </edge>
    <edge id=":34_w0" function="walkingarea">
        <lane id=":34_w0_0" index="0" allow="pedestrian" speed="2.78" length="6.58" width="4.00" shape="101.18,644.85 103.17,645.03 105.83,637.57 106.17,635.59 104.89,635.66 103.79,636.31 102.87,637.56 102.12,639.40 101.56,641.83"/>
    </edge>
    <edge id=":34_w1" function="walkingarea">
        <lane id=":34_w1_0" index="0" allow="pedestrian" speed="2.78" length="14.21" width="4.00" shape="107.24,629.28 107.58,627.31 103.15,626.70 99.49,626.52 96.21,626.71 92.94,627.22 89.30,628.00 84.91,628.98 85.34,630.94 89.94,629.87 93.38,629.05 96.25,628.53 99.14,628.37 102.60,628.60"/>
    </edge>
    <edge id=":34_w2" function="walkingarea">
        <lane id=":34_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.35" width="4.00" shape="87.41,640.31 87.84,642.26 89.62,643.83 91.61,644.00 91.61,642.59 91.33,641.50 90.77,640.72 89.93,640.27 88.81,640.13"/>
    </edge>
    <edge id=":345_0" function="internal">
        <lane id=":345_0_0" index="0" disallow="pedestrian" speed="7.86" length="6.93" shape="224.81,981.06 223.87,978.23 222.28,976.16 221.13,975.48"/>
    </edge>
    <edge id=":345_1" function="internal">
        <lane id=":345_1_0" index="0" disallow="pedestrian" speed="13.89" length="19.91" shape="224.81,981.06 224.10,975.20 224.14,971.09 223.93,967.04 222.50,961.37"/>
    </edge>
    <edge id=":345_2" function="internal">
        <lane id=":345_2_0" index="0" disallow="pedestrian" speed="10.85" length="3.83" shape="227.95,980.46 227.80,976.63"/>
    </edge>
    <edge id=":345_13" function="internal">
        <lane id=":345_13_0" index="0" disallow="pedestrian" speed="7.86" length="4.17" shape="221.13,975.48 220.06,974.85 217.19,974.29"/>
    </edge>
    <edge id=":345_14" function="internal">
        <lane id=":345_14_0" index="0" disallow="pedestrian" speed="10.85" length="12.88" shape="227.80,976.63 228.85,972.94 231.10,969.40 234.56,965.99"/>
    </edge>
    <edge id=":345_3" function="internal">
        <lane id=":345_3_0" index="0" disallow="pedestrian" speed="8.44" length="5.48" shape="238.62,970.94 236.41,973.05 235.02,975.03"/>
    </edge>
    <edge id=":345_4" function="internal">
        <lane id=":345_4_0" index="0" disallow="pedestrian" speed="13.89" length="22.61" shape="238.62,970.94 233.14,974.44 228.51,975.40 223.57,974.97 217.19,974.29"/>
    </edge>
    <edge id=":345_5" function="internal">
        <lane id=":345_5_0" index="0" disallow="pedestrian" speed="8.34" length="5.33" shape="236.59,968.46 232.27,970.85 231.87,970.81"/>
    </edge>
    <edge id=":345_15" function="internal">
        <lane id=":345_15_0" index="0" disallow="pedestrian" speed="8.44" length="4.37" shape="235.02,975.03 234.94,975.14 234.21,977.21 234.23,979.25"/>
    </edge>
    <edge id=":345_16" function="internal">
        <lane id=":345_16_0" index="0" disallow="pedestrian" speed="8.34" length="14.46" shape="231.87,970.81 228.48,970.46 225.23,967.30 222.50,961.37"/>
    </edge>
    <edge id=":345_6" function="internal">
        <lane id=":345_6_0" index="0" disallow="pedestrian" speed="6.90" length="8.46" shape="225.54,960.35 227.39,964.54 229.51,966.88 230.22,967.02"/>
    </edge>
    <edge id=":345_7" function="internal">
        <lane id=":345_7_0" index="0" disallow="pedestrian" speed="13.89" length="20.62" shape="225.54,960.35 227.97,965.87 230.34,969.53 232.49,973.32 234.23,979.25"/>
        <lane id=":345_7_1" index="1" disallow="pedestrian" speed="13.89" length="20.62" shape="225.54,960.35 227.48,966.00 228.79,969.93 229.86,973.94 231.09,979.86"/>
    </edge>
    <edge id=":345_9" function="internal">
        <lane id=":345_9_0" index="0" disallow="pedestrian" speed="8.47" length="7.96" shape="225.54,960.35 226.87,966.72 226.56,968.15"/>
    </edge>
    <edge id=":345_17" function="internal">
        <lane id=":345_17_0" index="0" disallow="pedestrian" speed="6.90" length="4.70" shape="230.22,967.02 231.90,967.36 234.56,965.99"/>
    </edge>
    <edge id=":345_18" function="internal">
        <lane id=":345_18_0" index="0" disallow="pedestrian" speed="8.47" length="12.72" shape="226.56,968.15 225.92,971.17 222.69,973.69 217.19,974.29"/>
    </edge>
    <edge id=":345_10" function="internal">
        <lane id=":345_10_0" index="0" disallow="pedestrian" speed="6.21" length="6.23" shape="217.54,967.90 220.58,967.64 222.43,966.47 222.72,965.52"/>
    </edge>
    <edge id=":345_11" function="internal">
        <lane id=":345_11_0" index="0" disallow="pedestrian" speed="13.89" length="17.90" shape="217.54,967.90 222.87,968.57 226.77,969.16 230.31,968.65 234.56,965.99"/>
    </edge>
    <edge id=":345_12" function="internal">
        <lane id=":345_12_0" index="0" disallow="pedestrian" speed="9.77" length="7.00" shape="217.36,971.10 222.79,971.89 224.19,972.48"/>
    </edge>
    <edge id=":345_19" function="internal">
        <lane id=":345_19_0" index="0" disallow="pedestrian" speed="6.21" length="4.25" shape="222.72,965.52 223.07,964.38 222.50,961.37"/>
    </edge>
    <edge id=":345_20" function="internal">
        <lane id=":345_20_0" index="0" disallow="pedestrian" speed="9.77" length="10.62" shape="224.19,972.48 226.88,973.62 229.65,976.27 231.09,979.86"/>
    </edge>
    <edge id=":345_c0" function="crossing" crossingEdges="682 -682">
        <lane id=":345_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="235.43,976.98 222.86,979.40" outlineShape="235.80,978.95 223.24,981.37 222.79,979.77 222.11,978.45 221.41,977.64 237.20,974.61 236.46,975.69 235.96,976.80 235.74,977.89"/>
    </edge>
    <edge id=":345_c1" function="crossing" crossingEdges="-346 346">
        <lane id=":345_c1_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="231.99,966.03 238.09,973.44" outlineShape="233.54,964.76 239.64,972.17 238.30,973.37 237.24,974.55 236.86,975.10 236.55,974.71 230.45,967.30 229.97,965.02 231.14,965.59 232.31,965.49"/>
    </edge>
    <edge id=":345_c2" function="crossing" crossingEdges="-518 518">
        <lane id=":345_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="221.63,963.78 227.69,961.74" outlineShape="220.89,961.92 227.05,959.84 227.98,962.21 228.72,963.50 228.33,963.64 222.26,965.68 220.19,965.93 220.94,965.33 221.32,964.46 221.33,963.31"/>
    </edge>
    <edge id=":345_c3" function="crossing" crossingEdges="678 -678">
        <lane id=":345_c3_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="219.10,976.00 219.62,966.41" outlineShape="217.10,975.89 217.62,966.31 219.09,966.26 220.19,965.93 220.94,965.33 221.32,964.46 221.62,966.52 221.10,976.11 221.03,977.28 220.07,976.62 218.70,976.12"/>
    </edge>
    <edge id=":345_w0" function="walkingarea">
        <lane id=":345_w0_0" index="0" allow="pedestrian" speed="2.78" length="4.87" width="4.00" shape="217.10,975.89 216.99,977.89 221.27,981.74 223.24,981.37 222.79,979.77 222.11,978.45 221.20,977.40 220.07,976.62 218.70,976.12"/>
    </edge>
    <edge id=":345_w1" function="walkingarea">
        <lane id=":345_w1_0" index="0" allow="pedestrian" speed="2.78" length="4.58" width="4.00" shape="235.80,978.95 237.77,978.57 240.91,973.72 239.64,972.17 238.30,973.37 237.24,974.55 236.46,975.69 235.96,976.80 235.74,977.89"/>
    </edge>
    <edge id=":345_w2" function="walkingarea">
        <lane id=":345_w2_0" index="0" allow="pedestrian" speed="2.78" length="5.08" width="4.00" shape="233.54,964.76 232.27,963.21 228.95,959.21 227.05,959.84 227.98,962.21 228.97,963.96 230.03,965.09 231.14,965.59 232.31,965.49"/>
    </edge>
    <edge id=":345_w3" function="walkingarea">
        <lane id=":345_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.36" width="4.00" shape="220.99,961.88 219.09,962.52 217.73,964.31 217.62,966.31 219.09,966.26 220.19,965.93 220.94,965.33 221.32,964.46 221.33,963.31"/>
    </edge>
    <edge id=":353_0" function="internal">
        <lane id=":353_0_0" index="0" disallow="pedestrian" speed="7.43" length="9.60" shape="384.05,1017.13 381.53,1013.57 378.85,1011.75 376.85,1011.71"/>
    </edge>
    <edge id=":353_1" function="internal">
        <lane id=":353_1_0" index="0" disallow="pedestrian" speed="13.89" length="21.04" shape="384.05,1017.13 380.73,1012.14 377.71,1009.04 374.49,1005.94 370.58,1000.97"/>
        <lane id=":353_1_1" index="1" disallow="pedestrian" speed="13.89" length="21.04" shape="384.05,1017.13 381.15,1011.86 379.03,1008.13 376.72,1004.42 373.23,999.18"/>
    </edge>
    <edge id=":353_3" function="internal">
        <lane id=":353_3_0" index="0" disallow="pedestrian" speed="8.50" length="5.91" shape="384.05,1017.13 381.82,1011.66"/>
    </edge>
    <edge id=":353_14" function="internal">
        <lane id=":353_14_0" index="0" disallow="pedestrian" speed="7.43" length="4.26" shape="376.85,1011.71 376.01,1011.69 373.03,1013.37"/>
    </edge>
    <edge id=":353_15" function="internal">
        <lane id=":353_15_0" index="0" disallow="pedestrian" speed="8.50" length="13.43" shape="381.82,1011.66 381.77,1011.53 381.76,1007.13 384.02,1003.92 388.56,1001.91"/>
    </edge>
    <edge id=":353_4" function="internal">
        <lane id=":353_4_0" index="0" disallow="pedestrian" speed="6.27" length="5.69" shape="390.11,1008.12 387.47,1009.19 386.05,1010.79 385.98,1011.50"/>
    </edge>
    <edge id=":353_5" function="internal">
        <lane id=":353_5_0" index="0" disallow="pedestrian" speed="13.89" length="18.22" shape="390.11,1008.12 384.75,1009.05 380.89,1009.41 377.37,1010.44 373.03,1013.37"/>
    </edge>
    <edge id=":353_6" function="internal">
        <lane id=":353_6_0" index="0" disallow="pedestrian" speed="10.47" length="4.95" shape="389.33,1005.01 384.42,1005.62"/>
    </edge>
    <edge id=":353_16" function="internal">
        <lane id=":353_16_0" index="0" disallow="pedestrian" speed="6.27" length="4.28" shape="385.98,1011.50 385.85,1012.93 386.85,1015.59"/>
    </edge>
    <edge id=":353_17" function="internal">
        <lane id=":353_17_0" index="0" disallow="pedestrian" speed="10.47" length="13.41" shape="384.42,1005.62 380.10,1004.86 376.37,1002.71 373.23,999.18"/>
    </edge>
    <edge id=":353_7" function="internal">
        <lane id=":353_7_0" index="0" disallow="pedestrian" speed="8.76" length="8.63" shape="375.89,997.39 377.58,998.89 380.12,999.62 383.53,999.59 383.84,999.54"/>
    </edge>
    <edge id=":353_8" function="internal">
        <lane id=":353_8_0" index="0" disallow="pedestrian" speed="13.89" length="21.25" shape="375.89,997.39 379.28,1002.50 381.65,1006.32 383.89,1010.22 386.85,1015.59"/>
    </edge>
    <edge id=":353_9" function="internal">
        <lane id=":353_9_0" index="0" disallow="pedestrian" speed="9.32" length="4.72" shape="375.89,997.39 377.91,1001.65"/>
    </edge>
    <edge id=":353_18" function="internal">
        <lane id=":353_18_0" index="0" disallow="pedestrian" speed="8.76" length="4.01" shape="383.84,999.54 387.78,998.80"/>
    </edge>
    <edge id=":353_19" function="internal">
        <lane id=":353_19_0" index="0" disallow="pedestrian" speed="9.32" length="13.39" shape="377.91,1001.65 378.11,1005.74 376.48,1009.64 373.03,1013.37"/>
    </edge>
    <edge id=":353_10" function="internal">
        <lane id=":353_10_0" index="0" disallow="pedestrian" speed="7.38" length="6.95" shape="370.98,1010.91 372.47,1009.02 372.90,1006.74 372.39,1004.58"/>
    </edge>
    <edge id=":353_11" function="internal">
        <lane id=":353_11_0" index="0" disallow="pedestrian" speed="13.89" length="20.57" shape="370.98,1010.91 375.43,1006.67 378.49,1003.40 382.00,1000.85 387.78,998.80"/>
        <lane id=":353_11_1" index="1" disallow="pedestrian" speed="13.89" length="20.57" shape="370.98,1010.91 375.58,1007.17 379.02,1004.94 382.83,1003.44 388.56,1001.91"/>
    </edge>
    <edge id=":353_13" function="internal">
        <lane id=":353_13_0" index="0" disallow="pedestrian" speed="8.77" length="5.51" shape="370.98,1010.91 375.38,1008.35 375.80,1008.35"/>
    </edge>
    <edge id=":353_20" function="internal">
        <lane id=":353_20_0" index="0" disallow="pedestrian" speed="7.38" length="4.05" shape="372.39,1004.58 372.27,1004.06 370.58,1000.97"/>
    </edge>
    <edge id=":353_21" function="internal">
        <lane id=":353_21_0" index="0" disallow="pedestrian" speed="8.77" length="14.25" shape="375.80,1008.35 379.50,1008.28 383.32,1010.69 386.85,1015.59"/>
    </edge>
    <edge id=":353_c0" function="crossing" crossingEdges="696 -696">
        <lane id=":353_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="387.29,1013.06 381.68,1016.15" outlineShape="388.25,1014.81 382.65,1017.90 382.56,1017.95 381.31,1015.82 380.23,1014.67 380.72,1014.40 386.32,1011.31 388.31,1010.71 387.70,1011.51 387.51,1012.45 387.70,1013.55"/>
    </edge>
    <edge id=":353_c1" function="crossing" crossingEdges="684 -684">
        <lane id=":353_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="385.45,997.74 388.55,1010.16" outlineShape="387.39,997.25 390.49,1009.67 390.52,1009.77 390.49,1009.67 389.19,1010.12 388.26,1010.74 387.70,1011.51 387.51,1012.45 386.61,1010.64 383.51,998.22 383.45,997.98 384.81,997.81"/>
    </edge>
    <edge id=":353_c2" function="crossing" crossingEdges="-354 354">
        <lane id=":353_c2_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="370.37,1003.52 378.33,998.16" outlineShape="369.26,1001.87 377.21,996.50 378.03,997.30 379.19,997.84 380.71,998.10 382.01,998.09 371.02,1005.50 370.94,1005.12 370.28,1003.58"/>
    </edge>
    <edge id=":353_c3" function="crossing" crossingEdges="688 -688">
        <lane id=":353_c3_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="375.59,1013.31 371.49,1008.40" outlineShape="374.05,1014.59 369.95,1009.68 370.75,1008.78 371.18,1007.73 371.24,1006.51 370.94,1005.12 370.50,1004.08 378.30,1013.45 377.07,1013.24 375.58,1013.61"/>
    </edge>
    <edge id=":353_w0" function="walkingarea">
        <lane id=":353_w0_0" index="0" allow="pedestrian" speed="2.78" length="5.66" width="4.00" shape="374.05,1014.59 375.33,1016.13 380.90,1018.87 382.65,1017.90 381.31,1015.82 379.93,1014.35 378.52,1013.49 377.07,1013.24 375.58,1013.61"/>
    </edge>
    <edge id=":353_w1" function="walkingarea">
        <lane id=":353_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.35" width="4.00" shape="388.25,1014.81 390.00,1013.85 390.98,1011.61 390.49,1009.67 389.19,1010.12 388.26,1010.74 387.70,1011.51 387.51,1012.45 387.70,1013.55"/>
    </edge>
    <edge id=":353_w2" function="walkingarea">
        <lane id=":353_w2_0" index="0" allow="pedestrian" speed="2.78" length="6.23" width="4.00" shape="387.39,997.25 386.91,995.31 378.87,995.38 377.21,996.50 378.03,997.30 379.19,997.84 380.71,998.10 382.58,998.09 384.81,997.81"/>
    </edge>
    <edge id=":353_w3" function="walkingarea">
        <lane id=":353_w3_0" index="0" allow="pedestrian" speed="2.78" length="4.70" width="4.00" shape="369.26,1001.87 367.60,1002.99 368.67,1008.14 369.95,1009.68 370.75,1008.78 371.18,1007.73 371.24,1006.51 370.94,1005.12 370.28,1003.58"/>
    </edge>
    <edge id=":36_0" function="internal">
        <lane id=":36_0_0" index="0" disallow="pedestrian" speed="8.64" length="17.17" shape="96.72,742.93 91.41,742.07 87.74,740.16 85.70,737.19 85.29,733.15"/>
        <lane id=":36_0_1" index="1" disallow="pedestrian" speed="7.97" length="14.45" shape="96.72,742.93 92.81,742.15 90.14,740.32 88.69,737.41 88.48,733.44"/>
    </edge>
    <edge id=":36_2" function="internal">
        <lane id=":36_2_0" index="0" disallow="pedestrian" speed="6.47" length="4.87" shape="91.67,733.72 91.80,736.24 92.72,738.08 92.96,738.24"/>
    </edge>
    <edge id=":36_3" function="internal">
        <lane id=":36_3_0" index="0" disallow="pedestrian" speed="6.47" length="4.29" shape="92.96,738.24 94.41,739.24 96.88,739.73"/>
    </edge>
    <edge id=":36_c0" function="crossing" crossingEdges="-37 37">
        <lane id=":36_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="94.97,738.03 94.64,744.42" outlineShape="96.97,738.13 96.63,744.52 92.55,746.02 96.53,746.52 96.63,744.62 92.64,744.31 92.97,737.92 93.44,735.84 93.51,736.14 94.01,736.96 94.75,737.56 95.74,737.96"/>
    </edge>
    <edge id=":36_w0" function="walkingarea">
        <lane id=":36_w0_0" index="0" allow="pedestrian" speed="2.78" length="12.52" width="4.00" shape="83.70,733.01 81.71,732.83 81.80,736.78 82.85,740.06 84.84,742.68 87.79,744.63 91.68,745.91 96.53,746.52 96.63,744.52 92.41,744.00 89.02,742.92 86.45,741.28 84.71,739.08 83.79,736.33"/>
    </edge>
    <edge id=":36_w1" function="walkingarea">
        <lane id=":36_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.53" width="4.00" shape="96.97,738.13 97.07,736.14 95.25,734.04 93.26,733.86 93.26,735.11 93.51,736.14 94.01,736.96 94.75,737.56 95.74,737.96"/>
    </edge>
    <edge id=":40_0" function="internal">
        <lane id=":40_0_0" index="0" disallow="pedestrian" speed="13.07" length="10.51" shape="184.88,849.49 182.94,846.57 180.53,844.86 178.78,843.15 178.84,840.23"/>
        <lane id=":40_0_1" index="1" disallow="pedestrian" speed="11.56" length="10.51" shape="184.88,849.49 183.62,847.04 182.32,845.38 181.55,843.71 181.87,841.26"/>
    </edge>
    <edge id=":40_2" function="internal">
        <lane id=":40_2_0" index="0" disallow="pedestrian" speed="8.90" length="5.31" shape="187.93,843.32 187.46,844.81 187.30,845.90 187.45,846.98 187.92,848.47"/>
    </edge>
    <edge id=":40_c0" function="crossing" crossingEdges="518 -518">
        <lane id=":40_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="188.79,846.07 182.73,848.11" outlineShape="189.53,847.93 183.37,850.00 182.12,847.67 181.02,846.57 182.09,846.21 188.16,844.17 189.90,844.00 189.44,843.84 189.16,844.69 189.00,845.34 188.94,845.90 188.99,846.46 189.16,847.12"/>
    </edge>
    <edge id=":40_w0" function="walkingarea">
        <lane id=":40_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.50" width="4.00" shape="177.32,839.71 175.43,839.07 175.00,841.64 175.60,843.44 176.88,844.85 178.51,846.26 180.15,848.06 181.47,850.64 183.37,850.00 182.12,847.67 180.53,846.08 178.91,844.86 177.61,843.63 176.97,842.04"/>
    </edge>
    <edge id=":40_w1" function="walkingarea">
        <lane id=":40_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.73" width="4.00" shape="189.43,847.96 191.33,847.33 191.33,844.48 189.44,843.84 189.16,844.69 189.00,845.34 188.94,845.90 188.99,846.46 189.16,847.12"/>
    </edge>
    <edge id=":411_0" function="internal">
        <lane id=":411_0_0" index="0" disallow="pedestrian" speed="9.76" length="23.27" shape="234.26,869.98 229.64,866.43 227.60,861.96 228.16,856.55 231.31,850.21"/>
    </edge>
    <edge id=":411_1" function="internal">
        <lane id=":411_1_0" index="0" disallow="pedestrian" speed="6.40" length="5.08" shape="236.67,853.71 235.57,856.07 235.54,858.15 235.74,858.49"/>
        <lane id=":411_1_1" index="1" disallow="pedestrian" speed="7.91" length="10.87" shape="233.99,851.96 232.24,855.71 232.20,859.02 233.86,861.89 233.94,861.95"/>
    </edge>
    <edge id=":411_3" function="internal">
        <lane id=":411_3_0" index="0" disallow="pedestrian" speed="6.40" length="4.29" shape="235.74,858.49 236.58,859.95 238.70,861.47"/>
        <lane id=":411_3_1" index="1" disallow="pedestrian" speed="7.91" length="4.04" shape="233.94,861.95 237.22,864.31"/>
    </edge>
    <edge id=":411_c0" function="crossing" crossingEdges="-412 412">
        <lane id=":411_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="237.66,859.13 231.75,870.48" outlineShape="239.44,860.05 233.53,871.40 229.25,870.95 232.60,873.18 233.48,871.49 229.98,869.56 235.89,858.20 237.20,856.53 237.14,856.76 237.21,857.71 237.62,858.58 238.36,859.36"/>
    </edge>
    <edge id=":411_w0" function="walkingarea">
        <lane id=":411_w0_0" index="0" allow="pedestrian" speed="2.78" length="15.97" width="4.00" shape="229.97,849.33 228.30,848.24 225.34,853.63 223.86,858.53 223.84,862.94 225.29,866.85 228.21,870.26 232.60,873.18 233.53,871.40 229.70,868.85 227.17,865.85 225.93,862.39 225.98,858.49 227.33,854.14"/>
    </edge>
    <edge id=":411_w1" function="walkingarea">
        <lane id=":411_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.52" width="4.00" shape="239.44,860.05 240.36,858.28 239.68,855.68 238.01,854.58 237.41,855.71 237.14,856.76 237.21,857.71 237.62,858.58 238.36,859.36"/>
    </edge>
    <edge id=":42_0" function="internal">
        <lane id=":42_0_0" index="0" disallow="pedestrian" speed="13.89" length="11.76" shape="300.50,506.13 297.84,508.39 295.87,509.77 293.70,510.79 290.42,511.97"/>
        <lane id=":42_0_1" index="1" disallow="pedestrian" speed="13.89" length="11.76" shape="300.50,506.13 297.70,507.90 295.34,508.25 292.79,508.24 289.37,508.94"/>
    </edge>
    <edge id=":42_2" function="internal">
        <lane id=":42_2_0" index="0" disallow="pedestrian" speed="13.89" length="9.95" shape="288.32,505.92 290.92,504.99 292.64,504.18 294.20,503.09 296.30,501.30"/>
        <lane id=":42_2_1" index="1" disallow="pedestrian" speed="13.89" length="9.95" shape="288.32,505.92 291.40,505.34 293.73,505.46 295.87,505.25 298.40,503.72"/>
    </edge>
    <edge id=":42_c0" function="crossing" crossingEdges="240 -240">
        <lane id=":42_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="293.74,501.41 300.04,508.65" outlineShape="295.25,500.10 301.55,507.34 299.56,509.05 298.48,509.91 292.12,502.59 292.78,502.16 293.85,501.30"/>
    </edge>
    <edge id=":42_w0" function="walkingarea">
        <lane id=":42_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.46" width="4.00" shape="290.94,513.48 291.60,515.37 294.22,514.44 296.16,513.68 297.69,512.91 299.12,511.96 300.75,510.67 302.86,508.85 301.55,507.34 299.56,509.05 298.03,510.27 296.68,511.17 295.24,511.89 293.42,512.61"/>
    </edge>
    <edge id=":42_w1" function="walkingarea">
        <lane id=":42_w1_0" index="0" allow="pedestrian" speed="2.78" length="5.69" width="4.00" shape="295.25,500.10 293.94,498.59 287.14,502.52 287.80,504.41 289.54,503.80 290.82,503.29 291.83,502.78 292.78,502.16 293.85,501.30"/>
    </edge>
    <edge id=":44_0" function="internal">
        <lane id=":44_0_0" index="0" disallow="pedestrian" speed="6.26" length="5.82" shape="212.04,453.30 211.50,450.45 210.19,448.75 209.44,448.54"/>
        <lane id=":44_0_1" index="1" disallow="pedestrian" speed="7.81" length="12.40" shape="215.24,453.15 214.35,448.52 212.22,445.73 208.84,444.80 208.18,444.93"/>
    </edge>
    <edge id=":44_2" function="internal">
        <lane id=":44_2_0" index="0" disallow="pedestrian" speed="13.89" length="18.68" shape="215.24,453.15 214.88,447.61 214.62,443.80 214.72,440.01 215.45,434.54"/>
    </edge>
    <edge id=":44_8" function="internal">
        <lane id=":44_8_0" index="0" disallow="pedestrian" speed="6.26" length="4.28" shape="209.44,448.54 208.11,448.17 205.27,448.73"/>
        <lane id=":44_8_1" index="1" disallow="pedestrian" speed="7.81" length="4.04" shape="208.18,444.93 204.22,445.71"/>
    </edge>
    <edge id=":44_3" function="internal">
        <lane id=":44_3_0" index="0" disallow="pedestrian" speed="13.89" length="18.14" shape="218.60,435.05 218.41,440.32 219.42,443.91 220.77,447.51 221.63,452.84"/>
        <lane id=":44_3_1" index="1" disallow="pedestrian" speed="13.89" length="18.14" shape="218.60,435.05 217.91,440.33 217.82,443.98 218.08,447.65 218.43,453.00"/>
    </edge>
    <edge id=":44_5" function="internal">
        <lane id=":44_5_0" index="0" disallow="pedestrian" speed="11.42" length="2.67" shape="218.60,435.05 217.54,437.49"/>
    </edge>
    <edge id=":44_9" function="internal">
        <lane id=":44_9_0" index="0" disallow="pedestrian" speed="11.42" length="15.93" shape="217.54,437.49 217.34,437.95 214.52,440.70 210.15,443.28 204.22,445.71"/>
    </edge>
    <edge id=":44_6" function="internal">
        <lane id=":44_6_0" index="0" disallow="pedestrian" speed="10.37" length="15.21" shape="203.16,442.69 208.29,440.66 212.04,438.62 214.43,436.58 215.45,434.54"/>
    </edge>
    <edge id=":44_7" function="internal">
        <lane id=":44_7_0" index="0" disallow="pedestrian" speed="9.10" length="22.78" shape="203.16,442.69 209.57,441.43 214.25,442.72 217.21,446.58 218.43,453.00"/>
    </edge>
    <edge id=":44_c0" function="crossing" crossingEdges="-45 45">
        <lane id=":44_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="223.13,450.77 210.35,451.37" outlineShape="223.23,452.77 210.44,453.37 210.25,451.99 209.83,450.95 209.17,450.25 208.28,449.90 210.25,449.38 223.04,448.77 222.69,448.79 222.76,449.01"/>
    </edge>
    <edge id=":44_c1" function="crossing" crossingEdges="91 -91">
        <lane id=":44_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="213.55,436.25 219.86,437.28" outlineShape="213.87,434.28 220.18,435.30 219.89,439.02 219.93,439.31 210.44,437.78 210.80,437.58 212.39,436.45 213.41,435.35"/>
    </edge>
    <edge id=":44_c2" function="crossing" crossingEdges="336 -336">
        <lane id=":44_c2_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="207.69,449.58 204.52,440.52" outlineShape="205.80,450.24 202.63,441.18 205.92,439.95 206.37,439.75 206.41,439.86 209.58,448.92 209.84,450.97 209.17,450.25 208.28,449.90 207.16,449.90"/>
    </edge>
    <edge id=":44_w0" function="walkingarea">
        <lane id=":44_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.35" width="4.00" shape="205.80,450.24 206.46,452.13 208.44,453.47 210.44,453.37 210.25,451.99 209.83,450.95 209.17,450.25 208.28,449.90 207.16,449.90"/>
    </edge>
    <edge id=":44_w1" function="walkingarea">
        <lane id=":44_w1_0" index="0" allow="pedestrian" speed="2.78" length="11.23" width="4.00" shape="223.23,452.77 225.23,452.67 222.16,435.62 220.18,435.30 219.89,439.02 220.25,441.75 221.02,444.00 221.94,446.25 222.76,449.01"/>
    </edge>
    <edge id=":44_w2" function="walkingarea">
        <lane id=":44_w2_0" index="0" allow="pedestrian" speed="2.78" length="8.19" width="4.00" shape="213.87,434.28 211.89,433.96 201.97,439.29 202.63,441.18 205.92,439.95 208.65,438.75 210.80,437.58 212.39,436.45 213.41,435.35"/>
    </edge>
    <edge id=":50_0" function="internal">
        <lane id=":50_0_0" index="0" disallow="pedestrian" speed="6.22" length="10.36" shape="308.56,756.02 306.44,753.89 304.37,753.22 302.35,754.01 300.37,756.28"/>
    </edge>
    <edge id=":50_1" function="internal">
        <lane id=":50_1_0" index="0" disallow="pedestrian" speed="13.55" length="18.99" shape="308.56,756.02 305.09,750.86 302.80,746.27 301.70,742.24 301.77,738.78"/>
    </edge>
    <edge id=":50_2" function="internal">
        <lane id=":50_2_0" index="0" disallow="pedestrian" speed="11.53" length="9.63" shape="308.03,740.08 308.11,742.17 309.08,744.88 310.94,748.23 311.41,748.91"/>
    </edge>
    <edge id=":50_3" function="internal">
        <lane id=":50_3_0" index="0" disallow="pedestrian" speed="13.89" length="17.52" shape="308.03,740.08 306.76,745.26 305.36,748.66 303.38,751.81 300.37,756.28"/>
        <lane id=":50_3_1" index="1" disallow="pedestrian" speed="13.89" length="17.52" shape="304.90,739.43 303.70,744.26 302.37,747.42 300.51,750.36 297.69,754.52"/>
    </edge>
    <edge id=":50_7" function="internal">
        <lane id=":50_7_0" index="0" disallow="pedestrian" speed="11.53" length="4.00" shape="311.41,748.91 313.69,752.20"/>
    </edge>
    <edge id=":50_5" function="internal">
        <lane id=":50_5_0" index="0" disallow="pedestrian" speed="13.89" length="15.71" shape="295.01,752.77 297.64,748.91 299.39,746.19 300.64,743.26 301.77,738.78"/>
    </edge>
    <edge id=":50_6" function="internal">
        <lane id=":50_6_0" index="0" disallow="pedestrian" speed="8.48" length="4.78" shape="295.01,752.77 298.25,749.26"/>
    </edge>
    <edge id=":50_8" function="internal">
        <lane id=":50_8_0" index="0" disallow="pedestrian" speed="8.48" length="15.58" shape="298.25,749.26 298.67,748.80 302.57,747.70 306.72,749.47 311.12,754.11"/>
    </edge>
    <edge id=":50_c0" function="crossing" crossingEdges="290 -290">
        <lane id=":50_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="313.78,749.64 306.08,755.38" outlineShape="314.97,751.25 307.27,756.98 307.19,757.04 307.27,756.98 306.31,755.90 305.36,755.27 304.43,755.07 303.51,755.32 304.88,753.77 312.58,748.04 312.68,747.97 313.17,748.72"/>
    </edge>
    <edge id=":50_c1" function="crossing" crossingEdges="-51 51">
        <lane id=":50_c1_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="299.79,740.41 309.19,742.36" outlineShape="300.20,738.45 309.60,740.41 309.70,740.43 309.60,740.41 309.59,741.49 309.93,742.87 310.65,744.53 310.76,744.73 299.22,742.34 299.47,741.56"/>
    </edge>
    <edge id=":50_c2" function="crossing" crossingEdges="-697 697">
        <lane id=":50_c2_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="302.80,755.48 294.76,750.22" outlineShape="301.79,757.21 293.59,751.84 295.47,749.24 295.92,748.59 303.89,753.80 305.36,755.27 304.43,755.07 303.51,755.32 302.60,756.02"/>
    </edge>
    <edge id=":50_w0" function="walkingarea">
        <lane id=":50_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.36" width="4.00" shape="301.71,757.15 303.38,758.25 305.67,758.18 307.27,756.98 306.31,755.90 305.36,755.27 304.43,755.07 303.51,755.32 302.60,756.02"/>
    </edge>
    <edge id=":50_w1" function="walkingarea">
        <lane id=":50_w1_0" index="0" allow="pedestrian" speed="2.78" length="7.42" width="4.00" shape="314.97,751.25 316.58,750.05 311.56,740.81 309.60,740.41 309.59,741.49 309.93,742.87 310.65,744.53 311.73,746.48 313.17,748.72"/>
    </edge>
    <edge id=":50_w2" function="walkingarea">
        <lane id=":50_w2_0" index="0" allow="pedestrian" speed="2.78" length="9.30" width="4.00" shape="300.20,738.45 298.24,738.05 292.00,750.80 293.67,751.90 295.47,749.24 296.84,747.26 297.90,745.57 298.74,743.80 299.47,741.56"/>
    </edge>
    <edge id=":523_w0" function="walkingarea">
        <lane id=":523_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.40" width="2.00" shape="656.38,462.82 657.83,464.20 650.29,457.04 651.74,458.42"/>
    </edge>
    <edge id=":54_0" function="internal">
        <lane id=":54_0_0" index="0" disallow="pedestrian" speed="11.10" length="7.95" shape="392.59,685.96 391.36,683.04 389.70,680.58 388.38,679.33"/>
        <lane id=":54_0_1" index="1" disallow="pedestrian" speed="12.21" length="10.60" shape="395.64,684.98 394.15,681.44 392.11,678.46 389.82,676.30"/>
    </edge>
    <edge id=":54_2" function="internal">
        <lane id=":54_2_0" index="0" disallow="pedestrian" speed="8.83" length="4.25" shape="395.64,684.98 394.65,680.84"/>
    </edge>
    <edge id=":54_7" function="internal">
        <lane id=":54_7_0" index="0" disallow="pedestrian" speed="11.10" length="4.07" shape="388.38,679.33 387.59,678.58 385.04,677.03"/>
        <lane id=":54_7_1" index="1" disallow="pedestrian" speed="12.21" length="4.04" shape="389.82,676.30 389.54,676.03 386.42,674.14"/>
    </edge>
    <edge id=":54_8" function="internal">
        <lane id=":54_8_0" index="0" disallow="pedestrian" speed="8.83" length="9.28" shape="394.65,680.84 394.61,680.66 394.52,677.13 395.38,674.38 397.19,672.40"/>
    </edge>
    <edge id=":54_3" function="internal">
        <lane id=":54_3_0" index="0" disallow="pedestrian" speed="6.61" length="2.78" shape="400.84,677.66 399.42,678.95 399.00,679.70"/>
    </edge>
    <edge id=":54_4" function="internal">
        <lane id=":54_4_0" index="0" disallow="pedestrian" speed="9.83" length="9.18" shape="399.02,675.03 396.60,676.11 393.69,676.32 390.30,675.66 390.15,675.61"/>
    </edge>
    <edge id=":54_9" function="internal">
        <lane id=":54_9_0" index="0" disallow="pedestrian" speed="6.61" length="4.46" shape="399.00,679.70 398.59,680.43 398.35,682.12 398.69,684.00"/>
    </edge>
    <edge id=":54_10" function="internal">
        <lane id=":54_10_0" index="0" disallow="pedestrian" speed="9.83" length="4.01" shape="390.15,675.61 386.42,674.14"/>
    </edge>
    <edge id=":54_5" function="internal">
        <lane id=":54_5_0" index="0" disallow="pedestrian" speed="7.80" length="4.01" shape="387.79,671.25 389.47,671.73 391.30,671.65 391.71,671.51"/>
    </edge>
    <edge id=":54_6" function="internal">
        <lane id=":54_6_0" index="0" disallow="pedestrian" speed="13.23" length="13.24" shape="387.79,671.25 391.48,673.48 394.53,676.34 396.93,679.85 397.12,680.30"/>
    </edge>
    <edge id=":54_11" function="internal">
        <lane id=":54_11_0" index="0" disallow="pedestrian" speed="7.80" length="4.07" shape="391.71,671.51 393.27,671.00 395.37,669.77"/>
    </edge>
    <edge id=":54_12" function="internal">
        <lane id=":54_12_0" index="0" disallow="pedestrian" speed="13.23" length="4.02" shape="397.12,680.30 398.69,684.00"/>
    </edge>
    <edge id=":54_c0" function="crossing" crossingEdges="176 -176">
        <lane id=":54_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="399.60,681.61 390.46,684.54" outlineShape="400.21,683.51 391.07,686.44 390.38,684.66 389.52,683.05 389.34,682.80 389.85,682.63 398.99,679.71 401.18,679.45 401.03,679.58 400.49,680.24 400.14,680.96 399.98,681.75 400.00,682.60"/>
    </edge>
    <edge id=":54_c1" function="crossing" crossingEdges="228 -228">
        <lane id=":54_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="392.81,669.60 400.11,680.12" outlineShape="394.46,668.46 401.75,678.98 401.81,679.06 401.03,679.58 400.49,680.24 400.14,680.96 399.98,681.75 400.00,682.60 400.05,682.80 398.46,681.26 391.17,670.74 390.73,670.10 391.17,670.04 392.20,669.71 393.30,669.19"/>
    </edge>
    <edge id=":54_c2" function="crossing" crossingEdges="-55 55">
        <lane id=":54_c2_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="386.17,679.34 390.28,670.66" outlineShape="384.36,678.48 388.47,669.81 389.30,670.08 390.20,670.16 391.17,670.04 392.20,669.71 393.16,669.25 387.68,680.81 387.28,680.40 385.91,679.35"/>
    </edge>
    <edge id=":54_w0" function="walkingarea">
        <lane id=":54_w0_0" index="0" allow="pedestrian" speed="2.78" length="6.26" width="4.00" shape="384.36,678.48 383.50,680.29 389.16,687.05 391.07,686.44 390.38,684.66 389.52,683.05 388.49,681.63 387.28,680.40 385.91,679.35"/>
    </edge>
    <edge id=":54_w1" function="walkingarea">
        <lane id=":54_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.70" width="4.00" shape="400.21,683.51 402.12,682.90 402.89,680.62 401.75,678.98 401.03,679.58 400.49,680.24 400.14,680.96 399.98,681.75 400.00,682.60"/>
    </edge>
    <edge id=":54_w2" function="walkingarea">
        <lane id=":54_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.51" width="4.00" shape="394.46,668.46 393.32,666.81 389.33,668.00 388.47,669.81 389.30,670.08 390.20,670.16 391.17,670.04 392.20,669.71 393.30,669.19"/>
    </edge>
    <edge id=":549_0" function="internal">
        <lane id=":549_0_0" index="0" disallow="pedestrian" speed="9.17" length="20.60" shape="514.29,488.15 510.85,483.56 509.86,479.11 511.32,474.79 515.24,470.60"/>
    </edge>
    <edge id=":549_1" function="internal">
        <lane id=":549_1_0" index="0" disallow="pedestrian" speed="6.39" length="5.12" shape="519.24,475.59 517.45,477.51 516.78,479.48 516.87,479.89"/>
    </edge>
    <edge id=":549_2" function="internal">
        <lane id=":549_2_0" index="0" disallow="pedestrian" speed="6.39" length="4.29" shape="516.87,479.89 517.23,481.52 518.81,483.61"/>
    </edge>
    <edge id=":549_c0" function="crossing" crossingEdges="-550 550">
        <lane id=":549_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="518.52,481.07 511.75,487.87" outlineShape="519.94,482.48 513.16,489.28 509.18,487.62 511.75,490.70 513.16,489.28 510.33,486.46 517.10,479.66 518.86,478.46 518.74,478.65 518.51,479.58 518.64,480.53 519.11,481.49"/>
    </edge>
    <edge id=":549_w0" function="walkingarea">
        <lane id=":549_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.36" width="4.00" shape="514.24,469.35 512.99,467.79 509.22,471.42 506.88,475.12 505.96,478.90 506.47,482.76 508.40,486.69 511.75,490.70 513.16,489.28 510.25,485.79 508.57,482.37 508.13,479.02 508.93,475.73 510.96,472.51"/>
    </edge>
    <edge id=":549_w1" function="walkingarea">
        <lane id=":549_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.52" width="4.00" shape="519.94,482.48 521.35,481.06 521.49,478.40 520.24,476.84 519.32,477.73 518.74,478.65 518.51,479.58 518.64,480.53 519.11,481.49"/>
    </edge>
    <edge id=":57_w0" function="walkingarea">
        <lane id=":57_w0_0" index="0" allow="pedestrian" speed="2.78" length="11.60" width="2.00" shape="4.85,648.71 4.42,646.75 7.35,660.03 6.92,658.08"/>
    </edge>
    <edge id=":581_0" function="internal">
        <lane id=":581_0_0" index="0" disallow="pedestrian" speed="8.67" length="16.89" shape="677.86,579.31 682.59,581.67 685.52,584.54 686.65,587.91 685.99,591.79"/>
        <lane id=":581_0_1" index="1" disallow="pedestrian" speed="8.00" length="14.22" shape="677.86,579.31 681.28,581.18 683.28,583.69 683.85,586.85 682.99,590.66"/>
    </edge>
    <edge id=":581_2" function="internal">
        <lane id=":581_2_0" index="0" disallow="pedestrian" speed="6.50" length="4.76" shape="680.00,589.52 680.55,587.10 680.18,585.09 680.03,584.91"/>
    </edge>
    <edge id=":581_3" function="internal">
        <lane id=":581_3_0" index="0" disallow="pedestrian" speed="6.50" length="4.28" shape="680.03,584.91 678.91,583.50 676.74,582.31"/>
    </edge>
    <edge id=":581_c0" function="crossing" crossingEdges="-582 582">
        <lane id=":581_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="678.05,584.51 680.29,578.51" outlineShape="676.17,583.80 678.42,577.81 682.77,577.61 679.12,575.94 678.45,577.72 682.17,579.21 679.92,585.21 678.87,587.07 678.88,586.72 678.63,585.80 678.10,585.00 677.28,584.34"/>
    </edge>
    <edge id=":581_w0" function="walkingarea">
        <lane id=":581_w0_0" index="0" allow="pedestrian" speed="2.78" length="12.38" width="4.00" shape="687.48,592.36 689.35,593.07 690.30,589.36 690.18,585.99 689.00,582.96 686.77,580.28 683.47,577.94 679.12,575.94 678.42,577.81 682.22,579.54 685.10,581.55 687.07,583.84 688.12,586.40 688.26,589.24"/>
    </edge>
    <edge id=":581_w1" function="walkingarea">
        <lane id=":581_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.53" width="4.00" shape="676.17,583.80 675.47,585.68 676.64,588.25 678.51,588.96 678.84,587.77 678.88,586.72 678.63,585.80 678.10,585.00 677.28,584.34"/>
    </edge>
    <edge id=":586_0" function="internal">
        <lane id=":586_0_0" index="0" disallow="pedestrian" speed="12.10" length="10.46" shape="624.84,812.33 622.70,810.20 620.86,809.16 618.71,808.65 615.65,808.14"/>
    </edge>
    <edge id=":586_1" function="internal">
        <lane id=":586_1_0" index="0" disallow="pedestrian" speed="10.70" length="2.91" shape="624.84,812.33 623.43,810.12 623.35,809.85"/>
    </edge>
    <edge id=":586_6" function="internal">
        <lane id=":586_6_0" index="0" disallow="pedestrian" speed="10.70" length="9.53" shape="623.35,809.85 622.61,807.40 622.38,804.17 622.76,800.45"/>
    </edge>
    <edge id=":586_2" function="internal">
        <lane id=":586_2_0" index="0" disallow="pedestrian" speed="9.46" length="9.62" shape="625.91,800.98 625.59,803.98 625.70,806.52 626.26,808.61 627.26,810.23"/>
    </edge>
    <edge id=":586_3" function="internal">
        <lane id=":586_3_0" index="0" disallow="pedestrian" speed="7.98" length="14.33" shape="625.91,800.98 624.71,804.73 622.60,807.18 619.58,808.31 615.65,808.14"/>
    </edge>
    <edge id=":586_4" function="internal">
        <lane id=":586_4_0" index="0" disallow="pedestrian" speed="6.48" length="4.81" shape="616.24,804.99 618.74,805.10 620.66,804.38 620.83,804.18"/>
    </edge>
    <edge id=":586_5" function="internal">
        <lane id=":586_5_0" index="0" disallow="pedestrian" speed="13.25" length="12.61" shape="616.24,804.99 619.93,805.64 622.49,806.31 624.69,807.63 627.26,810.23"/>
    </edge>
    <edge id=":586_7" function="internal">
        <lane id=":586_7_0" index="0" disallow="pedestrian" speed="6.48" length="4.28" shape="620.83,804.18 621.99,802.83 622.76,800.45"/>
    </edge>
    <edge id=":586_c0" function="crossing" crossingEdges="915 -915">
        <lane id=":586_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="627.15,807.67 622.32,811.88" outlineShape="628.46,809.18 623.64,813.38 622.30,811.98 621.16,811.10 620.52,810.80 627.19,804.98 627.25,806.09 627.49,807.31 627.90,808.34"/>
    </edge>
    <edge id=":586_c1" function="crossing" crossingEdges="-587 587">
        <lane id=":586_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="620.85,802.16 627.16,803.22" outlineShape="621.18,800.19 627.49,801.25 627.25,803.06 627.17,804.67 627.20,805.26 626.82,805.19 620.51,804.13 618.49,803.44 618.82,803.39 619.68,802.99 620.36,802.32 620.86,801.38"/>
    </edge>
    <edge id=":586_c2" function="crossing" crossingEdges="911 -911">
        <lane id=":586_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="617.31,810.08 618.50,803.79" outlineShape="615.35,809.71 616.54,803.42 617.77,803.54 618.82,803.39 619.68,802.99 620.36,802.32 620.52,802.03 620.47,804.16 619.28,810.45 618.82,810.28 617.30,810.04"/>
    </edge>
    <edge id=":586_w0" function="walkingarea">
        <lane id=":586_w0_0" index="0" allow="pedestrian" speed="2.78" length="5.38" width="4.00" shape="615.35,809.71 614.98,811.67 622.13,814.70 623.64,813.38 622.30,811.98 621.16,811.10 620.05,810.58 618.82,810.28 617.30,810.04"/>
    </edge>
    <edge id=":586_w1" function="walkingarea">
        <lane id=":586_w1_0" index="0" allow="pedestrian" speed="2.78" length="4.69" width="4.00" shape="628.46,809.18 629.97,807.87 629.46,801.58 627.49,801.25 627.25,803.06 627.17,804.67 627.25,806.09 627.49,807.31 627.90,808.34"/>
    </edge>
    <edge id=":586_w2" function="walkingarea">
        <lane id=":586_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="621.18,800.19 619.21,799.85 616.91,801.45 616.54,803.42 617.77,803.54 618.82,803.39 619.68,802.99 620.36,802.32 620.86,801.38"/>
    </edge>
    <edge id=":592_0" function="internal">
        <lane id=":592_0_0" index="0" disallow="pedestrian" speed="13.89" length="13.82" shape="521.76,87.92 508.47,91.72"/>
    </edge>
    <edge id=":592_1" function="internal">
        <lane id=":592_1_0" index="0" disallow="pedestrian" speed="8.10" length="4.16" shape="521.76,87.92 517.62,88.37"/>
    </edge>
    <edge id=":592_6" function="internal">
        <lane id=":592_6_0" index="0" disallow="pedestrian" speed="8.10" length="12.37" shape="517.62,88.37 517.42,88.39 514.17,87.11 512.00,84.06 510.92,79.24"/>
    </edge>
    <edge id=":592_2" function="internal">
        <lane id=":592_2_0" index="0" disallow="pedestrian" speed="6.63" length="10.68" shape="514.11,78.94 514.80,82.15 516.16,84.21 518.19,85.10 520.90,84.83"/>
    </edge>
    <edge id=":592_3" function="internal">
        <lane id=":592_3_0" index="0" disallow="pedestrian" speed="8.92" length="15.20" shape="514.11,78.94 514.14,83.79 513.21,87.54 511.32,90.18 508.47,91.72"/>
    </edge>
    <edge id=":592_4" function="internal">
        <lane id=":592_4_0" index="0" disallow="pedestrian" speed="6.78" length="4.20" shape="506.64,85.59 508.69,84.66 510.08,83.30"/>
    </edge>
    <edge id=":592_5" function="internal">
        <lane id=":592_5_0" index="0" disallow="pedestrian" speed="13.89" length="13.88" shape="507.56,88.66 520.90,84.83"/>
    </edge>
    <edge id=":592_7" function="internal">
        <lane id=":592_7_0" index="0" disallow="pedestrian" speed="6.78" length="4.20" shape="510.08,83.30 510.83,81.49 510.92,79.24"/>
    </edge>
    <edge id=":592_c0" function="crossing" crossingEdges="-593 593">
        <lane id=":592_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="518.54,83.83 520.26,89.99" outlineShape="520.47,83.29 522.18,89.46 522.21,89.55 522.18,89.46 518.33,90.53 516.61,84.37 516.63,82.03 517.16,82.76 518.06,83.32 519.16,83.49"/>
    </edge>
    <edge id=":592_c1" function="crossing" crossingEdges="928 -928">
        <lane id=":592_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="509.52,81.38 515.89,80.78" outlineShape="509.33,79.39 515.70,78.79 515.80,78.78 515.70,78.79 515.98,80.49 516.47,81.82 517.10,82.68 507.30,83.60 508.08,83.08 508.71,82.37 509.13,81.52 509.34,80.53"/>
    </edge>
    <edge id=":592_c2" function="crossing" crossingEdges="920 -920">
        <lane id=":592_c2_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="510.85,92.69 508.10,83.49" outlineShape="508.93,93.26 506.18,84.06 506.15,83.96 506.18,84.06 507.24,83.64 508.08,83.08 508.71,82.37 509.13,81.52 509.32,80.60 512.76,92.11 508.93,93.26 509.50,95.17 522.72,91.38 522.18,89.46 518.33,90.53 512.76,92.11"/>
    </edge>
    <edge id=":592_w0" function="walkingarea">
        <lane id=":592_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.61" width="4.00" shape="512.76,92.11 508.93,93.26 509.50,95.17 522.72,91.38 522.18,89.46 518.33,90.53"/>
    </edge>
    <edge id=":592_w1" function="walkingarea">
        <lane id=":592_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.93" width="4.00" shape="520.47,83.29 519.93,81.37 517.69,78.60 515.70,78.79 515.98,80.49 516.47,81.82 517.16,82.76 518.06,83.32 519.16,83.49"/>
    </edge>
    <edge id=":592_w2" function="walkingarea">
        <lane id=":592_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.23" width="4.00" shape="509.33,79.39 507.34,79.58 505.61,82.14 506.18,84.06 507.24,83.64 508.08,83.08 508.71,82.37 509.13,81.52 509.34,80.53"/>
    </edge>
    <edge id=":594_0" function="internal">
        <lane id=":594_0_0" index="0" disallow="pedestrian" speed="9.06" length="10.23" shape="733.41,135.33 733.01,132.09 732.24,129.50 731.10,127.55 729.58,126.24"/>
    </edge>
    <edge id=":594_1" function="internal">
        <lane id=":594_1_0" index="0" disallow="pedestrian" speed="8.48" length="21.57" shape="733.41,135.33 733.98,129.44 736.55,126.12 741.13,125.38 747.71,127.20"/>
    </edge>
    <edge id=":594_2" function="internal">
        <lane id=":594_2_0" index="0" disallow="pedestrian" speed="6.19" length="6.61" shape="746.49,130.16 743.39,129.36 741.24,129.89 740.60,130.89"/>
    </edge>
    <edge id=":594_3" function="internal">
        <lane id=":594_3_0" index="0" disallow="pedestrian" speed="13.89" length="16.73" shape="746.49,130.16 741.86,128.37 738.65,127.20 735.54,125.84 731.19,123.47"/>
    </edge>
    <edge id=":594_7" function="internal">
        <lane id=":594_7_0" index="0" disallow="pedestrian" speed="6.19" length="4.23" shape="740.60,130.89 740.04,131.75 739.80,134.95"/>
    </edge>
    <edge id=":594_4" function="internal">
        <lane id=":594_4_0" index="0" disallow="pedestrian" speed="13.89" length="16.49" shape="732.79,120.71 737.25,122.56 740.67,122.85 744.18,122.95 748.92,124.24"/>
        <lane id=":594_4_1" index="1" disallow="pedestrian" speed="13.89" length="16.49" shape="732.79,120.71 737.03,123.01 740.07,124.33 743.19,125.46 747.71,127.20"/>
    </edge>
    <edge id=":594_6" function="internal">
        <lane id=":594_6_0" index="0" disallow="pedestrian" speed="10.97" length="2.09" shape="732.79,120.71 734.18,122.27"/>
    </edge>
    <edge id=":594_8" function="internal">
        <lane id=":594_8_0" index="0" disallow="pedestrian" speed="10.97" length="13.16" shape="734.18,122.27 735.27,125.20 736.08,129.49 736.61,135.14"/>
    </edge>
    <edge id=":594_c0" function="crossing" crossingEdges="934 -934">
        <lane id=":594_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="741.28,132.85 731.70,133.43" outlineShape="741.40,134.85 731.82,135.42 731.63,133.47 731.31,131.78 731.21,131.45 731.58,131.43 741.16,130.86 743.25,131.12 742.36,131.46 741.76,132.19 741.44,133.32"/>
    </edge>
    <edge id=":594_c1" function="crossing" crossingEdges="930 -930">
        <lane id=":594_c1_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="747.68,122.00 744.03,130.88" outlineShape="749.53,122.76 745.88,131.64 744.43,131.18 743.25,131.12 742.36,131.46 741.76,132.19 742.18,130.12 745.83,121.24 745.66,121.65 746.22,121.72"/>
    </edge>
    <edge id=":594_c2" function="crossing" crossingEdges="-595 595">
        <lane id=":594_c2_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="730.51,128.63 735.32,120.33" outlineShape="728.78,127.63 733.59,119.32 736.70,120.78 737.29,120.92 731.20,131.43 730.87,130.35 730.30,129.18 729.60,128.27"/>
    </edge>
    <edge id=":594_w0" function="walkingarea">
        <lane id=":594_w0_0" index="0" allow="pedestrian" speed="2.78" length="4.95" width="4.00" shape="728.78,127.63 727.78,129.36 729.82,135.54 731.82,135.42 731.63,133.47 731.31,131.78 730.87,130.35 730.30,129.18 729.60,128.27"/>
    </edge>
    <edge id=":594_w1" function="walkingarea">
        <lane id=":594_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.36" width="4.00" shape="741.40,134.85 743.39,134.73 745.12,133.49 745.88,131.64 744.43,131.18 743.25,131.12 742.36,131.46 741.76,132.19 741.44,133.32"/>
    </edge>
    <edge id=":594_w2" function="walkingarea">
        <lane id=":594_w2_0" index="0" allow="pedestrian" speed="2.78" length="10.30" width="4.00" shape="749.53,122.76 750.29,120.91 734.60,117.59 733.59,119.32 736.70,120.78 739.18,121.34 741.38,121.41 743.61,121.40 746.22,121.72"/>
    </edge>
    <edge id=":603_w0" function="walkingarea">
        <lane id=":603_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.40" width="2.00" shape="66.13,552.19 64.24,551.52 74.04,555.02 72.15,554.35"/>
    </edge>
    <edge id=":613_w0" function="walkingarea">
        <lane id=":613_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.80" width="2.00" shape="2.19,441.94 2.88,440.06 -2.88,455.84 -2.19,453.96"/>
    </edge>
    <edge id=":665_0" function="internal">
        <lane id=":665_0_0" index="0" disallow="pedestrian" speed="10.99" length="10.73" shape="119.92,352.20 121.57,354.87 122.35,356.95 122.43,359.18 121.95,362.28"/>
        <lane id=":665_0_1" index="1" disallow="pedestrian" speed="10.66" length="10.08" shape="119.92,352.20 120.98,354.70 120.68,356.68 119.72,358.79 118.81,361.69"/>
    </edge>
    <edge id=":665_2" function="internal">
        <lane id=":665_2_0" index="0" disallow="pedestrian" speed="8.15" length="1.46" shape="115.66,361.10 115.89,359.65"/>
        <lane id=":665_2_1" index="1" disallow="pedestrian" speed="9.15" length="1.56" shape="115.66,361.10 116.00,359.58"/>
    </edge>
    <edge id=":665_4" function="internal">
        <lane id=":665_4_0" index="0" disallow="pedestrian" speed="8.15" length="4.26" shape="115.89,359.65 115.92,359.44 115.88,358.26 115.46,357.15 114.58,355.72"/>
        <lane id=":665_4_1" index="1" disallow="pedestrian" speed="9.15" length="5.76" shape="116.00,359.58 117.25,353.96"/>
    </edge>
    <edge id=":665_c0" function="crossing" crossingEdges="942 -942">
        <lane id=":665_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="114.35,358.27 122.36,352.99" outlineShape="113.16,356.66 121.34,351.26 124.99,353.65 124.44,352.60 122.93,350.22 121.26,351.32 123.46,354.66 115.45,359.94 113.83,360.75 114.09,360.80 114.25,359.89 114.31,359.18 114.26,358.59 114.07,358.02 113.74,357.39"/>
    </edge>
    <edge id=":665_w0" function="walkingarea">
        <lane id=":665_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.16" width="4.00" shape="123.52,362.58 125.49,362.95 125.96,360.16 126.15,358.01 126.00,356.22 125.45,354.51 124.44,352.60 122.93,350.22 121.26,351.32 122.60,353.42 123.49,355.11 123.97,356.63 124.11,358.21 123.94,360.12"/>
    </edge>
    <edge id=":665_w1" function="walkingarea">
        <lane id=":665_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.81" width="4.00" shape="113.24,356.61 111.57,357.71 112.12,360.43 114.09,360.80 114.25,359.89 114.31,359.18 114.26,358.59 114.07,358.02 113.74,357.39"/>
    </edge>
    <edge id=":677_w0" function="walkingarea">
        <lane id=":677_w0_0" index="0" allow="pedestrian" speed="2.78" length="11.60" width="2.00" shape="134.41,961.78 134.52,959.78 133.78,973.36 133.89,971.37"/>
    </edge>
    <edge id=":681_w0" function="walkingarea">
        <lane id=":681_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.80" width="2.00" shape="237.94,1057.84 235.97,1058.22 252.47,1055.04 250.50,1055.42"/>
    </edge>
    <edge id=":683_w0" function="walkingarea">
        <lane id=":683_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.80" width="2.00" shape="472.86,989.10 473.35,991.04 469.27,974.74 469.76,976.68"/>
    </edge>
    <edge id=":687_w0" function="walkingarea">
        <lane id=":687_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.40" width="2.00" shape="307.35,1061.82 306.07,1060.28 312.73,1068.28 311.45,1066.74"/>
    </edge>
    <edge id=":695_w0" function="walkingarea">
        <lane id=":695_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.40" width="2.00" shape="433.87,1110.75 432.12,1111.71 441.22,1106.69 439.47,1107.65"/>
    </edge>
    <edge id=":8_0" function="internal">
        <lane id=":8_0_0" index="0" disallow="pedestrian" speed="9.68" length="8.06" shape="233.70,531.63 229.70,533.25 226.73,534.97 226.50,535.18"/>
        <lane id=":8_0_1" index="1" disallow="pedestrian" speed="10.82" length="11.59" shape="232.66,528.61 227.88,530.60 224.30,532.84 222.79,534.43"/>
    </edge>
    <edge id=":8_2" function="internal">
        <lane id=":8_2_0" index="0" disallow="pedestrian" speed="8.49" length="15.57" shape="232.66,528.61 226.66,529.92 222.29,529.15 219.56,526.27 219.33,525.27"/>
    </edge>
    <edge id=":8_9" function="internal">
        <lane id=":8_9_0" index="0" disallow="pedestrian" speed="9.68" length="4.49" shape="226.50,535.18 224.78,536.80 223.87,538.73"/>
        <lane id=":8_9_1" index="1" disallow="pedestrian" speed="10.82" length="4.26" shape="222.79,534.43 221.92,535.34 220.73,538.09"/>
    </edge>
    <edge id=":8_10" function="internal">
        <lane id=":8_10_0" index="0" disallow="pedestrian" speed="8.49" length="4.06" shape="219.33,525.27 218.46,521.31"/>
    </edge>
    <edge id=":8_3" function="internal">
        <lane id=":8_3_0" index="0" disallow="pedestrian" speed="6.26" length="5.81" shape="224.85,521.01 225.39,523.85 226.70,525.56 227.44,525.76"/>
    </edge>
    <edge id=":8_4" function="internal">
        <lane id=":8_4_0" index="0" disallow="pedestrian" speed="13.89" length="17.43" shape="224.85,521.01 225.12,526.29 225.18,529.93 224.83,533.54 223.87,538.73"/>
        <lane id=":8_4_1" index="1" disallow="pedestrian" speed="13.89" length="17.43" shape="221.65,521.16 221.91,526.21 221.98,529.68 221.65,533.13 220.73,538.09"/>
    </edge>
    <edge id=":8_11" function="internal">
        <lane id=":8_11_0" index="0" disallow="pedestrian" speed="6.26" length="4.28" shape="227.44,525.76 228.77,526.13 231.61,525.58"/>
    </edge>
    <edge id=":8_6" function="internal">
        <lane id=":8_6_0" index="0" disallow="pedestrian" speed="13.89" length="15.84" shape="214.46,536.81 215.28,532.31 215.57,529.19 215.50,526.04 215.26,521.46"/>
        <lane id=":8_6_1" index="1" disallow="pedestrian" speed="13.89" length="15.84" shape="217.60,537.45 218.46,532.72 218.77,529.44 218.71,526.12 218.46,521.31"/>
    </edge>
    <edge id=":8_8" function="internal">
        <lane id=":8_8_0" index="0" disallow="pedestrian" speed="11.85" length="3.54" shape="217.60,537.45 218.93,534.17"/>
    </edge>
    <edge id=":8_12" function="internal">
        <lane id=":8_12_0" index="0" disallow="pedestrian" speed="11.85" length="15.60" shape="218.93,534.17 219.05,533.88 221.87,530.71 226.05,527.95 231.61,525.58"/>
    </edge>
    <edge id=":8_c0" function="crossing" crossingEdges="43 -43">
        <lane id=":8_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="229.19,524.73 232.34,533.80" outlineShape="231.08,524.07 234.23,533.14 231.72,534.09 230.52,534.64 230.45,534.45 227.30,525.38 227.05,523.33 227.72,524.05 228.61,524.40 229.73,524.41"/>
    </edge>
    <edge id=":8_c1" function="crossing" crossingEdges="45 -45">
        <lane id=":8_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="213.75,523.53 226.54,522.93" outlineShape="213.66,521.54 226.45,520.93 226.55,520.93 226.45,520.93 226.64,522.32 227.06,523.36 227.72,524.05 228.61,524.40 226.63,524.93 213.85,525.53 213.83,524.73"/>
    </edge>
    <edge id=":8_c2" function="crossing" crossingEdges="-9 9">
        <lane id=":8_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="225.83,537.09 213.29,534.53" outlineShape="225.43,539.05 212.89,536.49 212.79,536.47 213.49,533.35 213.61,532.55 228.65,535.62 227.95,536.03 226.69,537.03 225.85,538.03"/>
    </edge>
    <edge id=":8_w0" function="walkingarea">
        <lane id=":8_w0_0" index="0" allow="pedestrian" speed="2.78" length="6.45" width="4.00" shape="225.43,539.05 227.39,539.45 234.88,535.03 234.23,533.14 231.72,534.09 229.62,535.06 227.95,536.03 226.69,537.03 225.85,538.03"/>
    </edge>
    <edge id=":8_w1" function="walkingarea">
        <lane id=":8_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.35" width="4.00" shape="231.08,524.07 230.43,522.18 228.44,520.84 226.45,520.93 226.64,522.32 227.06,523.36 227.72,524.05 228.61,524.40 229.73,524.41"/>
    </edge>
    <edge id=":8_w2" function="walkingarea">
        <lane id=":8_w2_0" index="0" allow="pedestrian" speed="2.78" length="9.34" width="4.00" shape="213.66,521.54 211.66,521.63 210.93,536.09 212.89,536.49 213.49,533.35 213.84,531.01 213.97,529.07 213.95,527.11 213.83,524.73"/>
    </edge>
    <edge id=":90_0" function="internal">
        <lane id=":90_0_0" index="0" disallow="pedestrian" speed="6.41" length="10.41" shape="244.02,322.17 241.04,321.31 238.76,321.63 237.18,323.13 236.30,325.82"/>
    </edge>
    <edge id=":90_1" function="internal">
        <lane id=":90_1_0" index="0" disallow="pedestrian" speed="8.51" length="19.05" shape="244.02,322.17 239.99,319.49 238.30,315.99 238.96,311.67 241.96,306.52"/>
    </edge>
    <edge id=":90_2" function="internal">
        <lane id=":90_2_0" index="0" disallow="pedestrian" speed="6.29" length="5.58" shape="244.51,308.45 243.17,310.90 243.06,313.03 243.41,313.58"/>
    </edge>
    <edge id=":90_3" function="internal">
        <lane id=":90_3_0" index="0" disallow="pedestrian" speed="13.89" length="19.56" shape="244.51,308.45 241.01,313.07 238.82,316.46 237.42,320.18 236.30,325.82"/>
    </edge>
    <edge id=":90_7" function="internal">
        <lane id=":90_7_0" index="0" disallow="pedestrian" speed="6.29" length="4.28" shape="243.41,313.58 244.20,314.83 246.58,316.31"/>
    </edge>
    <edge id=":90_4" function="internal">
        <lane id=":90_4_0" index="0" disallow="pedestrian" speed="13.89" length="21.57" shape="233.14,325.31 233.88,319.12 234.43,314.49 235.90,310.10 239.40,304.60"/>
        <lane id=":90_4_1" index="1" disallow="pedestrian" speed="13.89" length="21.57" shape="233.14,325.31 234.31,319.37 235.81,315.32 238.17,311.57 241.96,306.52"/>
    </edge>
    <edge id=":90_6" function="internal">
        <lane id=":90_6_0" index="0" disallow="pedestrian" speed="7.93" length="4.72" shape="233.14,325.31 234.54,320.94 234.64,320.84"/>
    </edge>
    <edge id=":90_8" function="internal">
        <lane id=":90_8_0" index="0" disallow="pedestrian" speed="7.93" length="11.86" shape="234.64,320.84 237.04,318.48 240.63,317.91 245.30,319.24"/>
    </edge>
    <edge id=":90_c0" function="crossing" crossingEdges="122 -122">
        <lane id=":90_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="245.39,314.04 241.55,322.84" outlineShape="247.22,314.84 243.38,323.64 241.90,323.13 240.65,322.98 239.62,323.20 239.01,323.65 239.71,322.04 243.56,313.24 244.77,311.54 244.79,312.58 245.22,313.43 246.03,314.19"/>
    </edge>
    <edge id=":90_c1" function="crossing" crossingEdges="100 -100">
        <lane id=":90_c1_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="236.92,305.24 244.59,311.01" outlineShape="238.04,303.58 245.79,309.41 245.08,310.56 244.74,311.62 244.79,312.58 245.22,313.43 243.39,312.61 235.72,306.84 235.85,306.94"/>
    </edge>
    <edge id=":90_c2" function="crossing" crossingEdges="-91 91">
        <lane id=":90_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="238.20,324.10 231.88,323.08" outlineShape="237.88,326.07 231.56,325.05 232.09,321.08 232.20,321.10 238.52,322.12 240.61,322.99 239.62,323.20 238.81,323.79 238.23,324.75"/>
    </edge>
    <edge id=":90_w0" function="walkingarea">
        <lane id=":90_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.60" width="4.00" shape="237.88,326.07 239.85,326.39 242.58,325.47 243.38,323.64 241.90,323.13 240.65,322.98 239.62,323.20 238.81,323.79 238.23,324.75"/>
    </edge>
    <edge id=":90_w1" function="walkingarea">
        <lane id=":90_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.35" width="4.00" shape="247.22,314.84 248.02,313.01 247.39,310.61 245.79,309.41 245.08,310.56 244.74,311.62 244.79,312.58 245.22,313.43 246.03,314.19"/>
    </edge>
    <edge id=":90_w2" function="walkingarea">
        <lane id=":90_w2_0" index="0" allow="pedestrian" speed="2.78" length="14.55" width="4.00" shape="238.12,303.64 236.52,302.44 234.03,306.18 232.41,309.58 231.40,312.88 230.76,316.34 230.24,320.21 229.59,324.73 231.56,325.05 232.20,320.25 232.56,316.58 232.99,313.56 233.83,310.71 235.42,307.57"/>
    </edge>
    <edge id=":914_w0" function="walkingarea">
        <lane id=":914_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.40" width="2.00" shape="693.41,893.42 691.90,894.74 699.74,887.90 698.23,889.22"/>
    </edge>
    <edge id=":927_w0" function="walkingarea">
        <lane id=":927_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.40" width="2.00" shape="508.25,-0.30 510.24,-0.49 499.88,0.49 501.87,0.30"/>
    </edge>
    <edge id=":929_w0" function="walkingarea">
        <lane id=":929_w0_0" index="0" allow="pedestrian" speed="2.78" length="11.60" width="2.00" shape="834.92,168.17 834.16,170.02 839.32,157.44 838.56,159.29"/>
    </edge>
    <edge id=":933_0" function="internal">
        <lane id=":933_0_0" index="0" disallow="pedestrian" speed="8.92" length="13.09" shape="744.50,213.20 744.08,215.66 742.52,217.97 739.81,220.12 735.96,222.13"/>
    </edge>
    <edge id=":933_1" function="internal">
        <lane id=":933_1_0" index="0" disallow="pedestrian" speed="6.70" length="7.06" shape="734.68,219.20 736.27,218.24 737.38,216.99 737.99,215.44 738.12,213.58"/>
    </edge>
    <edge id=":933_c0" function="crossing" crossingEdges="-934 934">
        <lane id=":933_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="736.64,215.68 746.22,215.10" outlineShape="736.52,213.68 746.10,213.10 747.36,217.03 747.93,215.43 748.10,212.98 746.20,213.10 746.34,217.10 736.76,217.67 734.57,217.44 734.84,217.29 735.49,216.76 735.98,216.14 736.32,215.41 736.50,214.59"/>
    </edge>
    <edge id=":933_w0" function="walkingarea">
        <lane id=":933_w0_0" index="0" allow="pedestrian" speed="2.78" length="10.23" width="4.00" shape="736.60,223.60 737.40,225.43 740.79,223.73 743.54,221.88 745.65,219.88 747.11,217.73 747.93,215.43 748.10,212.98 746.10,213.10 745.94,215.11 745.21,217.02 743.91,218.82 742.04,220.51 739.60,222.11"/>
    </edge>
    <edge id=":933_w1" function="walkingarea">
        <lane id=":933_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.02" width="4.00" shape="736.52,213.68 734.52,213.80 733.24,215.90 734.04,217.73 734.84,217.29 735.49,216.76 735.98,216.14 736.32,215.41 736.50,214.59"/>
    </edge>
    <edge id=":941_w0" function="walkingarea">
        <lane id=":941_w0_0" index="0" allow="pedestrian" speed="2.78" length="11.60" width="2.00" shape="77.96,285.71 79.63,284.61 68.28,292.10 69.95,290.99"/>
    </edge>
    <edge id=":99_0" function="internal">
        <lane id=":99_0_0" index="0" disallow="pedestrian" speed="6.25" length="2.27" shape="287.30,252.60 286.67,252.82 286.26,253.03 285.92,253.35 285.51,253.88"/>
    </edge>
    <edge id=":99_1" function="internal">
        <lane id=":99_1_0" index="0" disallow="pedestrian" speed="10.03" length="5.29" shape="280.39,250.03 281.53,248.58 282.48,247.69 283.63,247.10 285.38,246.50"/>
        <lane id=":99_1_1" index="1" disallow="pedestrian" speed="8.36" length="5.29" shape="282.95,251.95 283.73,250.97 284.37,250.36 285.15,249.96 286.34,249.55"/>
    </edge>
    <edge id=":99_c0" function="crossing" crossingEdges="307 -307">
        <lane id=":99_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="282.99,245.57 285.88,254.73" outlineShape="284.87,244.88 287.81,254.23 286.79,254.84 288.38,256.04 287.78,254.13 283.97,255.33 281.09,246.18 281.23,246.62 281.54,246.36 282.37,245.88 283.45,245.45"/>
    </edge>
    <edge id=":99_w0" function="walkingarea">
        <lane id=":99_w0_0" index="0" allow="pedestrian" speed="2.78" length="1.57" width="4.00" shape="286.79,254.84 288.38,256.04 287.78,254.13 287.53,254.21 287.35,254.29 287.20,254.37 287.08,254.48 286.95,254.63"/>
    </edge>
    <edge id=":99_w1" function="walkingarea">
        <lane id=":99_w1_0" index="0" allow="pedestrian" speed="2.78" length="5.15" width="4.00" shape="284.90,244.97 284.30,243.07 282.59,243.62 281.33,244.13 280.35,244.69 279.50,245.42 278.61,246.45 277.51,247.87 279.11,249.07 280.04,247.86 280.81,246.99 281.54,246.36 282.37,245.88 283.45,245.45"/>
    </edge>

    <edge id="-100" from="99" to="90" priority="-1">
        <lane id="-100_0" index="0" allow="pedestrian" speed="13.89" length="68.25" width="2.00" shape="287.59,255.44 246.59,310.01"/>
        <lane id="-100_1" index="1" disallow="pedestrian" speed="13.89" length="68.25" shape="285.51,253.88 244.51,308.45"/>
    </edge>
    <edge id="-11" from="10" to="1" priority="-1">
        <lane id="-11_0" index="0" allow="pedestrian" speed="13.89" length="104.56" width="2.00" shape="314.22,650.28 209.75,654.61"/>
        <lane id="-11_1" index="1" disallow="pedestrian" speed="13.89" length="104.56" shape="314.12,647.68 209.64,652.01"/>
        <lane id="-11_2" index="2" disallow="pedestrian" speed="13.89" length="104.56" shape="313.98,644.48 209.51,648.81"/>
    </edge>
    <edge id="-122" from="121" to="90" priority="-1">
        <lane id="-122_0" index="0" allow="pedestrian" speed="13.89" length="114.97" width="2.00" shape="348.33,370.58 242.98,324.55"/>
        <lane id="-122_1" index="1" disallow="pedestrian" speed="13.89" length="114.97" shape="349.37,368.20 244.02,322.17"/>
    </edge>
    <edge id="-150" from="149" to="121" priority="-1">
        <lane id="-150_0" index="0" allow="pedestrian" speed="13.89" length="94.52" width="2.00" shape="457.42,354.41 364.36,371.00"/>
        <lane id="-150_1" index="1" disallow="pedestrian" speed="13.89" length="94.52" shape="456.96,351.85 363.91,368.44"/>
    </edge>
    <edge id="-163" from="162" to="149" priority="-1">
        <lane id="-163_0" index="0" allow="pedestrian" speed="13.89" length="112.82" width="2.00" shape="484.18,468.84 461.16,358.39"/>
        <lane id="-163_1" index="1" disallow="pedestrian" speed="13.89" length="112.82" shape="486.72,468.31 463.71,357.86"/>
    </edge>
    <edge id="-171" from="170" to="149" priority="-1">
        <lane id="-171_0" index="0" allow="pedestrian" speed="13.89" length="98.89" width="2.00" shape="552.50,286.17 475.80,348.60"/>
        <lane id="-171_1" index="1" disallow="pedestrian" speed="13.89" length="98.89" shape="550.86,284.16 474.16,346.58"/>
        <lane id="-171_2" index="2" disallow="pedestrian" speed="13.89" length="98.89" shape="548.84,281.67 472.14,344.10"/>
    </edge>
    <edge id="-176" from="175" to="54" priority="-1">
        <lane id="-176_0" index="0" allow="pedestrian" speed="13.89" length="111.81" width="2.00" shape="424.24,793.23 390.12,686.75"/>
        <lane id="-176_1" index="1" disallow="pedestrian" speed="13.89" length="111.81" shape="426.71,792.43 392.59,685.96"/>
        <lane id="-176_2" index="2" disallow="pedestrian" speed="13.89" length="111.81" shape="429.76,791.46 395.64,684.98"/>
    </edge>
    <edge id="-184" from="183" to="162" priority="-1">
        <lane id="-184_0" index="0" allow="pedestrian" speed="13.89" length="107.61" width="2.00" shape="479.68,600.64 485.90,493.20"/>
        <lane id="-184_1" index="1" disallow="pedestrian" speed="13.89" length="107.61" shape="482.28,600.79 488.49,493.35"/>
    </edge>
    <edge id="-188" from="187" to="162" priority="-1">
        <lane id="-188_0" index="0" allow="pedestrian" speed="13.89" length="62.46" width="2.00" shape="419.45,464.70 481.50,471.77"/>
        <lane id="-188_1" index="1" disallow="pedestrian" speed="13.89" length="62.46" shape="419.16,467.29 481.21,474.35"/>
        <lane id="-188_2" index="2" disallow="pedestrian" speed="13.89" length="62.46" shape="418.79,470.47 480.85,477.53"/>
    </edge>
    <edge id="-190" from="189" to="170" priority="-1">
        <lane id="-190_0" index="0" allow="pedestrian" speed="13.89" length="66.27" width="2.00" shape="513.33,214.07 554.00,266.40"/>
        <lane id="-190_1" index="1" disallow="pedestrian" speed="13.89" length="66.27" shape="511.28,215.66 551.95,267.99"/>
    </edge>
    <edge id="-192" from="191" to="170" priority="-1">
        <lane id="-192_0" index="0" allow="pedestrian" speed="13.89" length="116.91" width="2.00" shape="607.83,392.06 556.46,287.04"/>
        <lane id="-192_1" index="1" disallow="pedestrian" speed="13.89" length="116.91" shape="610.16,390.91 558.79,285.90"/>
    </edge>
    <edge id="-200" from="199" to="170" priority="-1">
        <lane id="-200_0" index="0" allow="pedestrian" speed="13.89" length="61.62" width="2.00" shape="629.00,268.20 568.01,276.95"/>
        <lane id="-200_1" index="1" disallow="pedestrian" speed="13.89" length="61.62" shape="628.63,265.62 567.64,274.38"/>
    </edge>
    <edge id="-205" from="204" to="175" priority="-1">
        <lane id="-205_0" index="0" allow="pedestrian" speed="13.89" length="84.62" width="2.00" shape="535.20,801.03 450.88,808.09"/>
        <lane id="-205_1" index="1" disallow="pedestrian" speed="13.89" length="84.62" shape="534.98,798.44 450.66,805.50"/>
        <lane id="-205_2" index="2" disallow="pedestrian" speed="13.89" length="84.62" shape="534.72,795.25 450.40,802.31"/>
    </edge>
    <edge id="-221" from="220" to="175" priority="-1">
        <lane id="-221_0" index="0" allow="pedestrian" speed="13.89" length="60.97" width="2.00" shape="362.09,807.55 422.10,796.77"/>
        <lane id="-221_1" index="1" disallow="pedestrian" speed="13.89" length="60.97" shape="362.55,810.10 422.56,799.33"/>
        <lane id="-221_2" index="2" disallow="pedestrian" speed="13.89" length="60.97" shape="363.11,813.25 423.13,802.48"/>
    </edge>
    <edge id="-227" from="226" to="175" priority="-1">
        <lane id="-227_0" index="0" allow="pedestrian" speed="13.89" length="103.97" width="2.00" shape="492.73,906.58 439.20,817.46"/>
        <lane id="-227_1" index="1" disallow="pedestrian" speed="13.89" length="103.97" shape="494.96,905.24 441.43,816.12"/>
    </edge>
    <edge id="-228" from="183" to="54" priority="-1">
        <lane id="-228_0" index="0" allow="pedestrian" speed="13.89" length="91.60" width="2.00" shape="477.60,627.61 402.32,679.80"/>
        <lane id="-228_1" index="1" disallow="pedestrian" speed="13.89" length="91.60" shape="476.12,625.47 400.84,677.66"/>
        <lane id="-228_2" index="2" disallow="pedestrian" speed="13.89" length="91.60" shape="474.29,622.84 399.02,675.03"/>
    </edge>
    <edge id="-240" from="239" to="42" priority="-1">
        <lane id="-240_0" index="0" allow="pedestrian" speed="13.89" length="62.63" width="2.00" shape="349.48,467.02 302.21,508.10"/>
        <lane id="-240_1" index="1" disallow="pedestrian" speed="13.89" length="62.63" shape="347.77,465.05 300.50,506.13"/>
    </edge>
    <edge id="-248" from="247" to="183" priority="-1">
        <lane id="-248_0" index="0" allow="pedestrian" speed="13.89" length="85.41" width="2.00" shape="563.04,664.83 488.68,622.80"/>
        <lane id="-248_1" index="1" disallow="pedestrian" speed="13.89" length="85.41" shape="564.32,662.57 489.96,620.54"/>
    </edge>
    <edge id="-270" from="269" to="183" priority="-1">
        <lane id="-270_0" index="0" allow="pedestrian" speed="13.89" length="84.21" width="2.00" shape="401.58,559.86 474.74,601.55"/>
        <lane id="-270_1" index="1" disallow="pedestrian" speed="13.89" length="84.21" shape="400.29,562.12 473.45,603.81"/>
        <lane id="-270_2" index="2" disallow="pedestrian" speed="13.89" length="84.21" shape="398.71,564.90 471.87,606.59"/>
    </edge>
    <edge id="-271" from="121" to="187" priority="-1">
        <lane id="-271_0" index="0" allow="pedestrian" speed="13.89" length="103.26" width="2.00" shape="362.76,374.56 416.44,462.78"/>
        <lane id="-271_1" index="1" disallow="pedestrian" speed="13.89" length="103.26" shape="360.54,375.92 414.22,464.13"/>
    </edge>
    <edge id="-274" from="273" to="189" priority="-1">
        <lane id="-274_0" index="0" allow="pedestrian" speed="13.89" length="91.19" width="2.00" shape="454.30,113.95 501.88,191.74"/>
        <lane id="-274_1" index="1" disallow="pedestrian" speed="13.89" length="91.19" shape="452.08,115.31 499.66,193.10"/>
        <lane id="-274_2" index="2" disallow="pedestrian" speed="13.89" length="91.19" shape="449.35,116.98 496.93,194.77"/>
    </edge>
    <edge id="-278" from="277" to="189" priority="-1">
        <lane id="-278_0" index="0" allow="pedestrian" speed="13.89" length="125.34" width="2.00" shape="366.17,218.52 490.33,201.29"/>
        <lane id="-278_1" index="1" disallow="pedestrian" speed="13.89" length="125.34" shape="366.53,221.10 490.68,203.86"/>
        <lane id="-278_2" index="2" disallow="pedestrian" speed="13.89" length="125.34" shape="366.97,224.27 491.12,207.03"/>
    </edge>
    <edge id="-284" from="283" to="189" priority="-1">
        <lane id="-284_0" index="0" allow="pedestrian" speed="13.89" length="95.07" width="2.00" shape="602.20,173.82 514.36,210.19"/>
        <lane id="-284_1" index="1" disallow="pedestrian" speed="13.89" length="95.07" shape="601.20,171.41 513.37,207.78"/>
        <lane id="-284_2" index="2" disallow="pedestrian" speed="13.89" length="95.07" shape="599.98,168.46 512.14,204.83"/>
    </edge>
    <edge id="-286" from="283" to="199" priority="-1">
        <lane id="-286_0" index="0" allow="pedestrian" speed="13.89" length="84.31" width="2.00" shape="617.08,172.29 641.15,253.09"/>
        <lane id="-286_1" index="1" disallow="pedestrian" speed="13.89" length="84.31" shape="614.58,173.04 638.66,253.84"/>
    </edge>
    <edge id="-290" from="220" to="50" priority="-1">
        <lane id="-290_0" index="0" allow="pedestrian" speed="13.89" length="68.02" width="2.00" shape="347.11,812.13 306.47,757.58"/>
        <lane id="-290_1" index="1" disallow="pedestrian" speed="13.89" length="68.02" shape="349.19,810.58 308.56,756.02"/>
    </edge>
    <edge id="-298" from="297" to="220" priority="-1">
        <lane id="-298_0" index="0" allow="pedestrian" speed="13.89" length="85.19" width="2.00" shape="309.58,892.04 347.43,815.72"/>
        <lane id="-298_1" index="1" disallow="pedestrian" speed="13.89" length="85.19" shape="311.90,893.19 349.76,816.87"/>
        <lane id="-298_2" index="2" disallow="pedestrian" speed="13.89" length="85.19" shape="314.77,894.61 352.62,818.29"/>
    </edge>
    <edge id="-3" from="2" to="1" priority="-1">
        <lane id="-3_0" index="0" allow="pedestrian" speed="13.89" length="81.73" width="2.00" shape="209.75,739.89 194.67,659.57"/>
        <lane id="-3_1" index="1" disallow="pedestrian" speed="13.89" length="81.73" shape="212.31,739.41 197.22,659.09"/>
    </edge>
    <edge id="-304" from="269" to="239" priority="-1">
        <lane id="-304_0" index="0" allow="pedestrian" speed="13.89" length="99.24" width="2.00" shape="385.33,561.94 353.23,468.03"/>
        <lane id="-304_1" index="1" disallow="pedestrian" speed="13.89" length="99.24" shape="387.79,561.10 355.69,467.19"/>
        <lane id="-304_2" index="2" disallow="pedestrian" speed="13.89" length="99.24" shape="390.82,560.06 358.72,466.15"/>
    </edge>
    <edge id="-307" from="277" to="99" priority="-1">
        <lane id="-307_0" index="0" allow="pedestrian" speed="13.89" length="83.37" width="2.00" shape="367.61,230.05 288.08,255.08"/>
        <lane id="-307_1" index="1" disallow="pedestrian" speed="13.89" length="83.37" shape="366.83,227.57 287.30,252.60"/>
    </edge>
    <edge id="-309" from="204" to="247" priority="-1">
        <lane id="-309_0" index="0" allow="pedestrian" speed="13.89" length="114.23" width="2.00" shape="538.37,783.72 567.06,673.15"/>
        <lane id="-309_1" index="1" disallow="pedestrian" speed="13.89" length="114.23" shape="540.88,784.38 569.58,673.81"/>
        <lane id="-309_2" index="2" disallow="pedestrian" speed="13.89" length="114.23" shape="543.98,785.18 572.68,674.61"/>
    </edge>
    <edge id="-311" from="310" to="247" priority="-1">
        <lane id="-311_0" index="0" allow="pedestrian" speed="13.89" length="99.24" width="2.00" shape="583.47,553.59 583.57,652.83"/>
        <lane id="-311_1" index="1" disallow="pedestrian" speed="13.89" length="99.24" shape="580.87,553.60 580.97,652.83"/>
        <lane id="-311_2" index="2" disallow="pedestrian" speed="13.89" length="99.24" shape="577.67,553.60 577.77,652.84"/>
    </edge>
    <edge id="-323" from="322" to="247" priority="-1">
        <lane id="-323_0" index="0" allow="pedestrian" speed="13.89" length="54.81" width="2.00" shape="634.24,694.26 583.08,674.59"/>
        <lane id="-323_1" index="1" disallow="pedestrian" speed="13.89" length="54.81" shape="635.17,691.83 584.01,672.16"/>
    </edge>
    <edge id="-329" from="328" to="283" priority="-1">
        <lane id="-329_0" index="0" allow="pedestrian" speed="13.89" length="84.69" width="2.00" shape="624.62,72.14 614.80,156.25"/>
        <lane id="-329_1" index="1" disallow="pedestrian" speed="13.89" length="84.69" shape="622.03,71.84 612.21,155.95"/>
    </edge>
    <edge id="-336" from="335" to="44" priority="-1">
        <lane id="-336_0" index="0" allow="pedestrian" speed="13.89" length="101.01" width="2.00" shape="106.96,473.60 202.30,440.24"/>
        <lane id="-336_1" index="1" disallow="pedestrian" speed="13.89" length="101.01" shape="107.81,476.05 203.16,442.69"/>
    </edge>
    <edge id="-346" from="345" to="297" priority="-1">
        <lane id="-346_0" index="0" allow="pedestrian" speed="13.89" length="84.97" width="2.00" shape="232.90,963.98 298.53,910.02"/>
        <lane id="-346_1" index="1" disallow="pedestrian" speed="13.89" length="84.97" shape="234.56,965.99 300.19,912.03"/>
    </edge>
    <edge id="-35" from="34" to="1" priority="-1">
        <lane id="-35_0" index="0" allow="pedestrian" speed="13.89" length="81.07" width="2.00" shape="107.41,628.30 187.34,641.88"/>
        <lane id="-35_1" index="1" disallow="pedestrian" speed="13.89" length="81.07" shape="106.97,630.86 186.90,644.45"/>
    </edge>
    <edge id="-354" from="353" to="297" priority="-1">
        <lane id="-354_0" index="0" allow="pedestrian" speed="13.89" length="101.53" width="2.00" shape="368.43,1002.43 311.66,918.24"/>
        <lane id="-354_1" index="1" disallow="pedestrian" speed="13.89" length="101.53" shape="370.58,1000.97 313.81,916.79"/>
        <lane id="-354_2" index="2" disallow="pedestrian" speed="13.89" length="101.53" shape="373.23,999.18 316.47,915.00"/>
    </edge>
    <edge id="-37" from="36" to="2" priority="-1">
        <lane id="-37_0" index="0" allow="pedestrian" speed="13.89" length="106.63" width="2.00" shape="97.02,737.13 203.51,742.74"/>
        <lane id="-37_1" index="1" disallow="pedestrian" speed="13.89" length="106.63" shape="96.88,739.73 203.37,745.34"/>
    </edge>
    <edge id="-41" from="40" to="2" priority="-1">
        <lane id="-41_0" index="0" allow="pedestrian" speed="13.89" length="89.73" width="2.00" shape="176.38,839.39 205.31,754.45"/>
        <lane id="-41_1" index="1" disallow="pedestrian" speed="13.89" length="89.73" shape="178.84,840.23 207.77,755.29"/>
        <lane id="-41_2" index="2" disallow="pedestrian" speed="13.89" length="89.73" shape="181.87,841.26 210.80,756.32"/>
    </edge>
    <edge id="-412" from="411" to="297" priority="-1">
        <lane id="-412_0" index="0" allow="pedestrian" speed="13.89" length="73.36" width="2.00" shape="239.90,859.16 304.97,893.04"/>
        <lane id="-412_1" index="1" disallow="pedestrian" speed="13.89" length="73.36" shape="238.70,861.47 303.77,895.35"/>
        <lane id="-412_2" index="2" disallow="pedestrian" speed="13.89" length="73.36" shape="237.22,864.31 302.29,898.19"/>
    </edge>
    <edge id="-43" from="42" to="8" priority="-1">
        <lane id="-43_0" index="0" allow="pedestrian" speed="13.89" length="60.03" width="2.00" shape="291.27,514.42 234.56,534.09"/>
        <lane id="-43_1" index="1" disallow="pedestrian" speed="13.89" length="60.03" shape="290.42,511.97 233.70,531.63"/>
        <lane id="-43_2" index="2" disallow="pedestrian" speed="13.89" length="60.03" shape="289.37,508.94 232.66,528.61"/>
    </edge>
    <edge id="-45" from="44" to="8" priority="-1">
        <lane id="-45_0" index="0" allow="pedestrian" speed="13.89" length="68.24" width="2.00" shape="224.23,452.72 227.45,520.89"/>
        <lane id="-45_1" index="1" disallow="pedestrian" speed="13.89" length="68.24" shape="221.63,452.84 224.85,521.01"/>
        <lane id="-45_2" index="2" disallow="pedestrian" speed="13.89" length="68.24" shape="218.43,453.00 221.65,521.16"/>
    </edge>
    <edge id="-51" from="50" to="10" priority="-1">
        <lane id="-51_0" index="0" allow="pedestrian" speed="13.89" length="85.99" width="2.00" shape="299.22,738.25 316.69,654.05"/>
        <lane id="-51_1" index="1" disallow="pedestrian" speed="13.89" length="85.99" shape="301.77,738.78 319.24,654.58"/>
    </edge>
    <edge id="-518" from="345" to="40" priority="-1">
        <lane id="-518_0" index="0" allow="pedestrian" speed="13.89" length="118.04" width="2.00" shape="220.04,962.20 182.42,850.32"/>
        <lane id="-518_1" index="1" disallow="pedestrian" speed="13.89" length="118.04" shape="222.50,961.37 184.88,849.49"/>
    </edge>
    <edge id="-524" from="523" to="310" priority="-1">
        <lane id="-524_0" index="0" allow="pedestrian" speed="13.89" length="103.52" width="2.00" shape="657.11,463.51 585.88,538.63"/>
        <lane id="-524_1" index="1" disallow="pedestrian" speed="13.89" length="103.52" shape="655.22,461.72 584.00,536.84"/>
    </edge>
    <edge id="-55" from="54" to="10" priority="-1">
        <lane id="-55_0" index="0" allow="pedestrian" speed="13.89" length="57.84" width="2.00" shape="383.93,679.38 331.67,654.61"/>
        <lane id="-55_1" index="1" disallow="pedestrian" speed="13.89" length="57.84" shape="385.04,677.03 332.78,652.26"/>
        <lane id="-55_2" index="2" disallow="pedestrian" speed="13.89" length="57.84" shape="386.42,674.14 334.15,649.37"/>
    </edge>
    <edge id="-550" from="549" to="310" priority="-1">
        <lane id="-550_0" index="0" allow="pedestrian" speed="13.89" length="75.06" width="2.00" shape="520.64,481.77 573.83,534.74"/>
        <lane id="-550_1" index="1" disallow="pedestrian" speed="13.89" length="75.06" shape="518.81,483.61 572.00,536.58"/>
    </edge>
    <edge id="-56" from="36" to="34" priority="-1">
        <lane id="-56_0" index="0" allow="pedestrian" speed="13.89" length="89.36" width="2.00" shape="82.70,732.92 90.62,643.91"/>
        <lane id="-56_1" index="1" disallow="pedestrian" speed="13.89" length="89.36" shape="85.29,733.15 93.21,644.14"/>
        <lane id="-56_2" index="2" disallow="pedestrian" speed="13.89" length="89.36" shape="88.48,733.44 96.39,644.43"/>
    </edge>
    <edge id="-58" from="57" to="34" priority="-1">
        <lane id="-58_0" index="0" allow="pedestrian" speed="13.89" length="82.43" width="2.00" shape="4.63,647.73 85.13,629.96"/>
        <lane id="-58_1" index="1" disallow="pedestrian" speed="13.89" length="82.43" shape="5.20,650.27 85.69,632.50"/>
    </edge>
    <edge id="-582" from="581" to="310" priority="-1">
        <lane id="-582_0" index="0" allow="pedestrian" speed="13.89" length="95.18" width="2.00" shape="675.82,584.74 586.69,551.36"/>
        <lane id="-582_1" index="1" disallow="pedestrian" speed="13.89" length="95.18" shape="676.74,582.31 587.60,548.92"/>
    </edge>
    <edge id="-583" from="581" to="322" priority="-1">
        <lane id="-583_0" index="0" allow="pedestrian" speed="13.89" length="102.76" width="2.00" shape="688.42,592.72 651.97,688.80"/>
        <lane id="-583_1" index="1" disallow="pedestrian" speed="13.89" length="102.76" shape="685.99,591.79 649.54,687.88"/>
        <lane id="-583_2" index="2" disallow="pedestrian" speed="13.89" length="102.76" shape="682.99,590.66 646.55,686.74"/>
    </edge>
    <edge id="-587" from="586" to="322" priority="-1">
        <lane id="-587_0" index="0" allow="pedestrian" speed="13.89" length="103.05" width="2.00" shape="620.19,800.02 637.31,698.40"/>
        <lane id="-587_1" index="1" disallow="pedestrian" speed="13.89" length="103.05" shape="622.76,800.45 639.87,698.83"/>
    </edge>
    <edge id="-593" from="592" to="328" priority="-1">
        <lane id="-593_0" index="0" allow="pedestrian" speed="13.89" length="91.31" width="2.00" shape="520.20,82.33 608.16,57.83"/>
        <lane id="-593_1" index="1" disallow="pedestrian" speed="13.89" length="91.31" shape="520.90,84.83 608.86,60.33"/>
    </edge>
    <edge id="-595" from="594" to="328" priority="-1">
        <lane id="-595_0" index="0" allow="pedestrian" speed="13.89" length="115.82" width="2.00" shape="728.28,128.49 628.07,70.40"/>
        <lane id="-595_1" index="1" disallow="pedestrian" speed="13.89" length="115.82" shape="729.58,126.24 629.38,68.15"/>
        <lane id="-595_2" index="2" disallow="pedestrian" speed="13.89" length="115.82" shape="731.19,123.47 630.98,65.39"/>
    </edge>
    <edge id="-604" from="603" to="335" priority="-1">
        <lane id="-604_0" index="0" allow="pedestrian" speed="13.89" length="64.89" width="2.00" shape="65.19,551.86 87.03,490.76"/>
        <lane id="-604_1" index="1" disallow="pedestrian" speed="13.89" length="64.89" shape="67.63,552.73 89.48,491.63"/>
    </edge>
    <edge id="-614" from="613" to="335" priority="-1">
        <lane id="-614_0" index="0" allow="pedestrian" speed="13.89" length="91.91" width="2.00" shape="2.54,441.00 88.88,472.49"/>
        <lane id="-614_1" index="1" disallow="pedestrian" speed="13.89" length="91.91" shape="1.64,443.44 87.99,474.93"/>
        <lane id="-614_2" index="2" disallow="pedestrian" speed="13.89" length="91.91" shape="0.55,446.45 86.89,477.94"/>
    </edge>
    <edge id="-666" from="665" to="335" priority="-1">
        <lane id="-666_0" index="0" allow="pedestrian" speed="13.89" length="110.30" width="2.00" shape="124.51,362.76 104.12,471.16"/>
        <lane id="-666_1" index="1" disallow="pedestrian" speed="13.89" length="110.30" shape="121.95,362.28 101.57,470.68"/>
        <lane id="-666_2" index="2" disallow="pedestrian" speed="13.89" length="110.30" shape="118.81,361.69 98.42,470.09"/>
    </edge>
    <edge id="-678" from="677" to="345" priority="-1">
        <lane id="-678_0" index="0" allow="pedestrian" speed="13.89" length="83.34" width="2.00" shape="134.46,960.78 217.68,965.31"/>
        <lane id="-678_1" index="1" disallow="pedestrian" speed="13.89" length="83.34" shape="134.32,963.38 217.54,967.90"/>
        <lane id="-678_2" index="2" disallow="pedestrian" speed="13.89" length="83.34" shape="134.15,966.57 217.36,971.10"/>
    </edge>
    <edge id="-682" from="681" to="345" priority="-1">
        <lane id="-682_0" index="0" allow="pedestrian" speed="13.89" length="77.87" width="2.00" shape="236.95,1058.03 222.25,981.55"/>
        <lane id="-682_1" index="1" disallow="pedestrian" speed="13.89" length="77.87" shape="239.51,1057.54 224.81,981.06"/>
        <lane id="-682_2" index="2" disallow="pedestrian" speed="13.89" length="77.87" shape="242.65,1056.93 227.95,980.46"/>
    </edge>
    <edge id="-684" from="683" to="353" priority="-1">
        <lane id="-684_0" index="0" allow="pedestrian" speed="13.89" length="84.90" width="2.00" shape="473.10,990.07 390.74,1010.64"/>
        <lane id="-684_1" index="1" disallow="pedestrian" speed="13.89" length="84.90" shape="472.47,987.55 390.11,1008.12"/>
        <lane id="-684_2" index="2" disallow="pedestrian" speed="13.89" length="84.90" shape="471.70,984.44 389.33,1005.01"/>
    </edge>
    <edge id="-688" from="687" to="353" priority="-1">
        <lane id="-688_0" index="0" allow="pedestrian" speed="13.89" length="81.47" width="2.00" shape="306.71,1061.05 369.31,1008.91"/>
        <lane id="-688_1" index="1" disallow="pedestrian" speed="13.89" length="81.47" shape="308.38,1063.05 370.98,1010.91"/>
    </edge>
    <edge id="-696" from="695" to="353" priority="-1">
        <lane id="-696_0" index="0" allow="pedestrian" speed="13.89" length="106.03" width="2.00" shape="432.99,1111.23 381.77,1018.39"/>
        <lane id="-696_1" index="1" disallow="pedestrian" speed="13.89" length="106.03" shape="435.27,1109.97 384.05,1017.13"/>
    </edge>
    <edge id="-697" from="50" to="411" priority="-1">
        <lane id="-697_0" index="0" allow="pedestrian" speed="13.89" length="116.41" width="2.00" shape="302.54,757.70 238.84,855.13"/>
        <lane id="-697_1" index="1" disallow="pedestrian" speed="13.89" length="116.41" shape="300.37,756.28 236.67,853.71"/>
        <lane id="-697_2" index="2" disallow="pedestrian" speed="13.89" length="116.41" shape="297.69,754.52 233.99,851.96"/>
    </edge>
    <edge id="-808" from="191" to="549" priority="-1">
        <lane id="-808_0" index="0" allow="pedestrian" speed="13.89" length="120.39" width="2.00" shape="614.81,402.33 520.87,477.62"/>
        <lane id="-808_1" index="1" disallow="pedestrian" speed="13.89" length="120.39" shape="613.18,400.30 519.24,475.59"/>
        <lane id="-808_2" index="2" disallow="pedestrian" speed="13.89" length="120.39" shape="611.18,397.80 517.24,473.10"/>
    </edge>
    <edge id="-9" from="8" to="1" priority="-1">
        <lane id="-9_0" index="0" allow="pedestrian" speed="13.89" length="99.50" width="2.00" shape="226.41,539.25 206.52,636.74"/>
        <lane id="-9_1" index="1" disallow="pedestrian" speed="13.89" length="99.50" shape="223.87,538.73 203.97,636.22"/>
        <lane id="-9_2" index="2" disallow="pedestrian" speed="13.89" length="99.50" shape="220.73,538.09 200.83,635.58"/>
    </edge>
    <edge id="-91" from="90" to="44" priority="-1">
        <lane id="-91_0" index="0" allow="pedestrian" speed="13.89" length="110.65" width="2.00" shape="238.86,326.23 221.17,435.46"/>
        <lane id="-91_1" index="1" disallow="pedestrian" speed="13.89" length="110.65" shape="236.30,325.82 218.60,435.05"/>
    </edge>
    <edge id="-911" from="204" to="586" priority="-1">
        <lane id="-911_0" index="0" allow="pedestrian" speed="13.89" length="58.90" width="2.00" shape="558.85,791.50 616.72,802.44"/>
        <lane id="-911_1" index="1" disallow="pedestrian" speed="13.89" length="58.90" shape="558.36,794.06 616.24,804.99"/>
    </edge>
    <edge id="-915" from="914" to="586" priority="-1">
        <lane id="-915_0" index="0" allow="pedestrian" speed="13.89" length="106.18" width="2.00" shape="692.65,894.08 622.88,814.04"/>
        <lane id="-915_1" index="1" disallow="pedestrian" speed="13.89" length="106.18" shape="694.61,892.37 624.84,812.33"/>
    </edge>
    <edge id="-920" from="273" to="592" priority="-1">
        <lane id="-920_0" index="0" allow="pedestrian" speed="13.89" length="55.81" width="2.00" shape="452.42,99.08 505.90,83.10"/>
        <lane id="-920_1" index="1" disallow="pedestrian" speed="13.89" length="55.81" shape="453.17,101.57 506.64,85.59"/>
        <lane id="-920_2" index="2" disallow="pedestrian" speed="13.89" length="55.81" shape="454.08,104.63 507.56,88.66"/>
    </edge>
    <edge id="-928" from="927" to="592" priority="-1">
        <lane id="-928_0" index="0" allow="pedestrian" speed="13.89" length="79.44" width="2.00" shape="509.24,-0.39 516.70,78.70"/>
        <lane id="-928_1" index="1" disallow="pedestrian" speed="13.89" length="79.44" shape="506.65,-0.15 514.11,78.94"/>
    </edge>
    <edge id="-930" from="929" to="594" priority="-1">
        <lane id="-930_0" index="0" allow="pedestrian" speed="13.89" length="96.23" width="2.00" shape="834.54,169.10 745.50,132.57"/>
        <lane id="-930_1" index="1" disallow="pedestrian" speed="13.89" length="96.23" shape="835.52,166.69 746.49,130.16"/>
    </edge>
    <edge id="-934" from="933" to="594" priority="-1">
        <lane id="-934_0" index="0" allow="pedestrian" speed="13.89" length="78.40" width="2.00" shape="735.52,213.74 730.82,135.48"/>
        <lane id="-934_1" index="1" disallow="pedestrian" speed="13.89" length="78.40" shape="738.12,213.58 733.41,135.33"/>
    </edge>
    <edge id="-936" from="933" to="199" priority="-1">
        <lane id="-936_0" index="0" allow="pedestrian" speed="13.89" length="96.61" width="2.00" shape="737.00,224.51 648.45,263.14"/>
        <lane id="-936_1" index="1" disallow="pedestrian" speed="13.89" length="96.61" shape="735.96,222.13 647.41,260.76"/>
    </edge>
    <edge id="-942" from="941" to="665" priority="-1">
        <lane id="-942_0" index="0" allow="pedestrian" speed="13.89" length="78.61" width="2.00" shape="78.80,285.16 122.09,350.77"/>
        <lane id="-942_1" index="1" disallow="pedestrian" speed="13.89" length="78.61" shape="76.63,286.59 119.92,352.20"/>
    </edge>
    <edge id="100" from="90" to="99" priority="-1">
        <lane id="100_0" index="0" allow="pedestrian" speed="13.89" length="68.25" width="2.00" shape="237.32,303.04 278.31,248.47"/>
        <lane id="100_1" index="1" disallow="pedestrian" speed="13.89" length="68.25" shape="239.40,304.60 280.39,250.03"/>
        <lane id="100_2" index="2" disallow="pedestrian" speed="13.89" length="68.25" shape="241.96,306.52 282.95,251.95"/>
    </edge>
    <edge id="11" from="1" to="10" priority="-1">
        <lane id="11_0" index="0" allow="pedestrian" speed="13.89" length="104.56" width="2.00" shape="209.14,639.82 313.61,635.49"/>
        <lane id="11_1" index="1" disallow="pedestrian" speed="13.89" length="104.56" shape="209.24,642.42 313.72,638.09"/>
        <lane id="11_2" index="2" disallow="pedestrian" speed="13.89" length="104.56" shape="209.38,645.61 313.85,641.28"/>
    </edge>
    <edge id="122" from="90" to="121" priority="-1">
        <lane id="122_0" index="0" allow="pedestrian" speed="13.89" length="114.97" width="2.00" shape="247.62,313.92 352.98,359.95"/>
        <lane id="122_1" index="1" disallow="pedestrian" speed="13.89" length="114.97" shape="246.58,316.31 351.94,362.33"/>
        <lane id="122_2" index="2" disallow="pedestrian" speed="13.89" length="114.97" shape="245.30,319.24 350.66,365.26"/>
    </edge>
    <edge id="150" from="121" to="149" priority="-1">
        <lane id="150_0" index="0" allow="pedestrian" speed="13.89" length="94.52" width="2.00" shape="362.33,359.58 455.38,342.99"/>
        <lane id="150_1" index="1" disallow="pedestrian" speed="13.89" length="94.52" shape="362.79,362.14 455.84,345.55"/>
        <lane id="150_2" index="2" disallow="pedestrian" speed="13.89" length="94.52" shape="363.35,365.29 456.40,348.70"/>
    </edge>
    <edge id="163" from="149" to="162" priority="-1">
        <lane id="163_0" index="0" allow="pedestrian" speed="13.89" length="112.82" width="2.00" shape="469.39,356.67 492.40,467.13"/>
        <lane id="163_1" index="1" disallow="pedestrian" speed="13.89" length="112.82" shape="466.84,357.20 489.85,467.66"/>
    </edge>
    <edge id="171" from="149" to="170" priority="-1">
        <lane id="171_0" index="0" allow="pedestrian" speed="13.89" length="98.89" width="2.00" shape="468.48,339.60 545.17,277.18"/>
        <lane id="171_1" index="1" disallow="pedestrian" speed="13.89" length="98.89" shape="470.12,341.62 546.82,279.19"/>
    </edge>
    <edge id="176" from="54" to="175" priority="-1">
        <lane id="176_0" index="0" allow="pedestrian" speed="13.89" length="111.81" width="2.00" shape="401.16,683.21 435.28,789.69"/>
        <lane id="176_1" index="1" disallow="pedestrian" speed="13.89" length="111.81" shape="398.69,684.00 432.81,790.48"/>
    </edge>
    <edge id="184" from="162" to="183" priority="-1">
        <lane id="184_0" index="0" allow="pedestrian" speed="13.89" length="107.61" width="2.00" shape="497.48,493.87 491.26,601.31"/>
        <lane id="184_1" index="1" disallow="pedestrian" speed="13.89" length="107.61" shape="494.88,493.72 488.67,601.16"/>
        <lane id="184_2" index="2" disallow="pedestrian" speed="13.89" length="107.61" shape="491.69,493.54 485.47,600.97"/>
    </edge>
    <edge id="188" from="162" to="187" priority="-1">
        <lane id="188_0" index="0" allow="pedestrian" speed="13.89" length="62.46" width="2.00" shape="479.83,486.47 417.78,479.41"/>
        <lane id="188_1" index="1" disallow="pedestrian" speed="13.89" length="62.46" shape="480.12,483.89 418.07,476.83"/>
        <lane id="188_2" index="2" disallow="pedestrian" speed="13.89" length="62.46" shape="480.49,480.71 418.43,473.65"/>
    </edge>
    <edge id="190" from="170" to="189" priority="-1">
        <lane id="190_0" index="0" allow="pedestrian" speed="13.89" length="66.27" width="2.00" shape="547.37,271.55 506.70,219.22"/>
        <lane id="190_1" index="1" disallow="pedestrian" speed="13.89" length="66.27" shape="549.42,269.96 508.76,217.63"/>
    </edge>
    <edge id="192" from="170" to="191" priority="-1">
        <lane id="192_0" index="0" allow="pedestrian" speed="13.89" length="116.91" width="2.00" shape="566.88,281.95 618.25,386.96"/>
        <lane id="192_1" index="1" disallow="pedestrian" speed="13.89" length="116.91" shape="564.54,283.09 615.91,388.10"/>
        <lane id="192_2" index="2" disallow="pedestrian" speed="13.89" length="116.91" shape="561.67,284.49 613.04,389.51"/>
    </edge>
    <edge id="200" from="170" to="199" priority="-1">
        <lane id="200_0" index="0" allow="pedestrian" speed="13.89" length="61.62" width="2.00" shape="566.81,268.64 627.81,259.88"/>
        <lane id="200_1" index="1" disallow="pedestrian" speed="13.89" length="61.62" shape="567.18,271.21 628.18,262.46"/>
    </edge>
    <edge id="205" from="175" to="204" priority="-1">
        <lane id="205_0" index="0" allow="pedestrian" speed="13.89" length="84.62" width="2.00" shape="449.91,796.53 534.23,789.47"/>
        <lane id="205_1" index="1" disallow="pedestrian" speed="13.89" length="84.62" shape="450.13,799.12 534.45,792.06"/>
    </edge>
    <edge id="221" from="175" to="220" priority="-1">
        <lane id="221_0" index="0" allow="pedestrian" speed="13.89" length="60.97" width="2.00" shape="424.15,808.19 364.14,818.96"/>
        <lane id="221_1" index="1" disallow="pedestrian" speed="13.89" length="60.97" shape="423.69,805.63 363.68,816.40"/>
    </edge>
    <edge id="227" from="175" to="226" priority="-1">
        <lane id="227_0" index="0" allow="pedestrian" speed="13.89" length="103.97" width="2.00" shape="449.14,811.48 502.67,900.61"/>
        <lane id="227_1" index="1" disallow="pedestrian" speed="13.89" length="103.97" shape="446.91,812.82 500.44,901.95"/>
        <lane id="227_2" index="2" disallow="pedestrian" speed="13.89" length="103.97" shape="444.17,814.47 497.70,903.60"/>
    </edge>
    <edge id="228" from="54" to="183" priority="-1">
        <lane id="228_0" index="0" allow="pedestrian" speed="13.89" length="91.60" width="2.00" shape="393.89,667.64 469.17,615.45"/>
        <lane id="228_1" index="1" disallow="pedestrian" speed="13.89" length="91.60" shape="395.37,669.77 470.65,617.58"/>
        <lane id="228_2" index="2" disallow="pedestrian" speed="13.89" length="91.60" shape="397.19,672.40 472.47,620.21"/>
    </edge>
    <edge id="240" from="42" to="239" priority="-1">
        <lane id="240_0" index="0" allow="pedestrian" speed="13.89" length="62.63" width="2.00" shape="294.60,499.34 341.87,458.26"/>
        <lane id="240_1" index="1" disallow="pedestrian" speed="13.89" length="62.63" shape="296.30,501.30 343.57,460.22"/>
        <lane id="240_2" index="2" disallow="pedestrian" speed="13.89" length="62.63" shape="298.40,503.72 345.67,462.64"/>
    </edge>
    <edge id="248" from="183" to="247" priority="-1">
        <lane id="248_0" index="0" allow="pedestrian" speed="13.89" length="85.41" width="2.00" shape="494.39,612.71 568.74,654.73"/>
        <lane id="248_1" index="1" disallow="pedestrian" speed="13.89" length="85.41" shape="493.11,614.97 567.46,656.99"/>
        <lane id="248_2" index="2" disallow="pedestrian" speed="13.89" length="85.41" shape="491.53,617.76 565.89,659.78"/>
    </edge>
    <edge id="270" from="183" to="269" priority="-1">
        <lane id="270_0" index="0" allow="pedestrian" speed="13.89" length="84.21" width="2.00" shape="469.00,611.62 395.84,569.94"/>
        <lane id="270_1" index="1" disallow="pedestrian" speed="13.89" length="84.21" shape="470.28,609.37 397.12,567.68"/>
    </edge>
    <edge id="271" from="187" to="121" priority="-1">
        <lane id="271_0" index="0" allow="pedestrian" speed="13.89" length="103.26" width="2.00" shape="409.26,467.15 355.58,378.93"/>
        <lane id="271_1" index="1" disallow="pedestrian" speed="13.89" length="103.26" shape="411.48,465.79 357.80,377.58"/>
    </edge>
    <edge id="274" from="189" to="273" priority="-1">
        <lane id="274_0" index="0" allow="pedestrian" speed="13.89" length="91.19" width="2.00" shape="491.98,197.79 444.41,120.00"/>
        <lane id="274_1" index="1" disallow="pedestrian" speed="13.89" length="91.19" shape="494.20,196.44 446.62,118.65"/>
    </edge>
    <edge id="278" from="189" to="277" priority="-1">
        <lane id="278_0" index="0" allow="pedestrian" speed="13.89" length="125.34" width="2.00" shape="491.92,212.78 367.77,230.01"/>
        <lane id="278_1" index="1" disallow="pedestrian" speed="13.89" length="125.34" shape="491.56,210.20 367.41,227.43"/>
    </edge>
    <edge id="284" from="189" to="283" priority="-1">
        <lane id="284_0" index="0" allow="pedestrian" speed="13.89" length="95.07" width="2.00" shape="508.70,196.51 596.54,160.14"/>
        <lane id="284_1" index="1" disallow="pedestrian" speed="13.89" length="95.07" shape="509.70,198.91 597.53,162.54"/>
        <lane id="284_2" index="2" disallow="pedestrian" speed="13.89" length="95.07" shape="510.92,201.87 598.76,165.50"/>
    </edge>
    <edge id="286" from="199" to="283" priority="-1">
        <lane id="286_0" index="0" allow="pedestrian" speed="13.89" length="84.31" width="2.00" shape="630.03,256.41 605.96,175.61"/>
        <lane id="286_1" index="1" disallow="pedestrian" speed="13.89" length="84.31" shape="632.52,255.66 608.45,174.86"/>
        <lane id="286_2" index="2" disallow="pedestrian" speed="13.89" length="84.31" shape="635.59,254.75 611.52,173.95"/>
    </edge>
    <edge id="290" from="50" to="220" priority="-1">
        <lane id="290_0" index="0" allow="pedestrian" speed="13.89" length="68.02" width="2.00" shape="315.77,750.65 356.41,805.20"/>
        <lane id="290_1" index="1" disallow="pedestrian" speed="13.89" length="68.02" shape="313.69,752.20 354.32,806.75"/>
        <lane id="290_2" index="2" disallow="pedestrian" speed="13.89" length="68.02" shape="311.12,754.11 351.76,808.66"/>
    </edge>
    <edge id="298" from="220" to="297" priority="-1">
        <lane id="298_0" index="0" allow="pedestrian" speed="13.89" length="85.19" width="2.00" shape="360.69,822.29 322.83,898.61"/>
        <lane id="298_1" index="1" disallow="pedestrian" speed="13.89" length="85.19" shape="358.36,821.14 320.51,897.46"/>
        <lane id="298_2" index="2" disallow="pedestrian" speed="13.89" length="85.19" shape="355.49,819.72 317.64,896.04"/>
    </edge>
    <edge id="3" from="1" to="2" priority="-1">
        <lane id="3_0" index="0" allow="pedestrian" speed="13.89" length="81.73" width="2.00" shape="202.92,658.01 218.01,738.34"/>
        <lane id="3_1" index="1" disallow="pedestrian" speed="13.89" length="81.73" shape="200.37,658.49 215.45,738.82"/>
    </edge>
    <edge id="304" from="239" to="269" priority="-1">
        <lane id="304_0" index="0" allow="pedestrian" speed="13.89" length="99.24" width="2.00" shape="367.24,463.24 399.34,557.15"/>
        <lane id="304_1" index="1" disallow="pedestrian" speed="13.89" length="99.24" shape="364.78,464.08 396.88,557.99"/>
        <lane id="304_2" index="2" disallow="pedestrian" speed="13.89" length="99.24" shape="361.75,465.12 393.85,559.03"/>
    </edge>
    <edge id="307" from="99" to="277" priority="-1">
        <lane id="307_0" index="0" allow="pedestrian" speed="13.89" length="83.37" width="2.00" shape="284.60,244.02 364.12,218.98"/>
        <lane id="307_1" index="1" disallow="pedestrian" speed="13.89" length="83.37" shape="285.38,246.50 364.90,221.46"/>
        <lane id="307_2" index="2" disallow="pedestrian" speed="13.89" length="83.37" shape="286.34,249.55 365.86,224.51"/>
    </edge>
    <edge id="309" from="247" to="204" priority="-1">
        <lane id="309_0" index="0" allow="pedestrian" speed="13.89" length="114.23" width="2.00" shape="578.29,676.07 549.59,786.64"/>
        <lane id="309_1" index="1" disallow="pedestrian" speed="13.89" length="114.23" shape="575.77,675.42 547.08,785.98"/>
    </edge>
    <edge id="311" from="247" to="310" priority="-1">
        <lane id="311_0" index="0" allow="pedestrian" speed="13.89" length="99.24" width="2.00" shape="571.97,652.84 571.87,553.61"/>
        <lane id="311_1" index="1" disallow="pedestrian" speed="13.89" length="99.24" shape="574.57,652.84 574.47,553.60"/>
    </edge>
    <edge id="323" from="247" to="322" priority="-1">
        <lane id="323_0" index="0" allow="pedestrian" speed="13.89" length="54.81" width="2.00" shape="586.10,666.75 637.25,686.42"/>
        <lane id="323_1" index="1" disallow="pedestrian" speed="13.89" length="54.81" shape="585.16,669.18 636.32,688.84"/>
    </edge>
    <edge id="329" from="283" to="328" priority="-1">
        <lane id="329_0" index="0" allow="pedestrian" speed="13.89" length="84.69" width="2.00" shape="603.27,154.91 613.09,70.79"/>
        <lane id="329_1" index="1" disallow="pedestrian" speed="13.89" length="84.69" shape="605.86,155.21 615.68,71.09"/>
        <lane id="329_2" index="2" disallow="pedestrian" speed="13.89" length="84.69" shape="609.03,155.58 618.86,71.46"/>
    </edge>
    <edge id="336" from="44" to="335" priority="-1">
        <lane id="336_0" index="0" allow="pedestrian" speed="13.89" length="101.01" width="2.00" shape="206.13,451.19 110.79,484.54"/>
        <lane id="336_1" index="1" disallow="pedestrian" speed="13.89" length="101.01" shape="205.27,448.73 109.93,482.09"/>
        <lane id="336_2" index="2" disallow="pedestrian" speed="13.89" length="101.01" shape="204.22,445.71 108.87,479.07"/>
    </edge>
    <edge id="346" from="297" to="345" priority="-1">
        <lane id="346_0" index="0" allow="pedestrian" speed="13.89" length="84.97" width="2.00" shape="305.90,918.98 240.27,972.94"/>
        <lane id="346_1" index="1" disallow="pedestrian" speed="13.89" length="84.97" shape="304.25,916.97 238.62,970.94"/>
        <lane id="346_2" index="2" disallow="pedestrian" speed="13.89" length="84.97" shape="302.22,914.50 236.59,968.46"/>
    </edge>
    <edge id="35" from="1" to="34" priority="-1">
        <lane id="35_0" index="0" allow="pedestrian" speed="13.89" length="81.07" width="2.00" shape="185.93,650.17 106.00,636.58"/>
        <lane id="35_1" index="1" disallow="pedestrian" speed="13.89" length="81.07" shape="186.36,647.60 106.44,634.02"/>
    </edge>
    <edge id="354" from="297" to="353" priority="-1">
        <lane id="354_0" index="0" allow="pedestrian" speed="13.89" length="101.53" width="2.00" shape="321.27,911.76 378.04,995.94"/>
        <lane id="354_1" index="1" disallow="pedestrian" speed="13.89" length="101.53" shape="319.12,913.21 375.89,997.39"/>
    </edge>
    <edge id="37" from="2" to="36" priority="-1">
        <lane id="37_0" index="0" allow="pedestrian" speed="13.89" length="106.63" width="2.00" shape="203.07,751.13 96.58,745.52"/>
        <lane id="37_1" index="1" disallow="pedestrian" speed="13.89" length="106.63" shape="203.20,748.54 96.72,742.93"/>
    </edge>
    <edge id="41" from="2" to="40" priority="-1">
        <lane id="41_0" index="0" allow="pedestrian" speed="13.89" length="89.73" width="2.00" shape="219.32,759.22 190.39,844.16"/>
        <lane id="41_1" index="1" disallow="pedestrian" speed="13.89" length="89.73" shape="216.86,758.39 187.93,843.32"/>
        <lane id="41_2" index="2" disallow="pedestrian" speed="13.89" length="89.73" shape="213.83,757.35 184.90,842.29"/>
    </edge>
    <edge id="412" from="297" to="411" priority="-1">
        <lane id="412_0" index="0" allow="pedestrian" speed="13.89" length="73.36" width="2.00" shape="298.13,906.17 233.06,872.29"/>
        <lane id="412_1" index="1" disallow="pedestrian" speed="13.89" length="73.36" shape="299.33,903.86 234.26,869.98"/>
        <lane id="412_2" index="2" disallow="pedestrian" speed="13.89" length="73.36" shape="300.81,901.02 235.74,867.15"/>
    </edge>
    <edge id="43" from="8" to="42" priority="-1">
        <lane id="43_0" index="0" allow="pedestrian" speed="13.89" length="60.03" width="2.00" shape="230.76,523.13 287.47,503.46"/>
        <lane id="43_1" index="1" disallow="pedestrian" speed="13.89" length="60.03" shape="231.61,525.58 288.32,505.92"/>
    </edge>
    <edge id="45" from="8" to="44" priority="-1">
        <lane id="45_0" index="0" allow="pedestrian" speed="13.89" length="68.24" width="2.00" shape="212.66,521.58 209.44,453.42"/>
        <lane id="45_1" index="1" disallow="pedestrian" speed="13.89" length="68.24" shape="215.26,521.46 212.04,453.30"/>
        <lane id="45_2" index="2" disallow="pedestrian" speed="13.89" length="68.24" shape="218.46,521.31 215.24,453.15"/>
    </edge>
    <edge id="51" from="10" to="50" priority="-1">
        <lane id="51_0" index="0" allow="pedestrian" speed="13.89" length="85.99" width="2.00" shape="328.05,656.41 310.58,740.61"/>
        <lane id="51_1" index="1" disallow="pedestrian" speed="13.89" length="85.99" shape="325.50,655.88 308.03,740.08"/>
        <lane id="51_2" index="2" disallow="pedestrian" speed="13.89" length="85.99" shape="322.37,655.23 304.90,739.43"/>
    </edge>
    <edge id="518" from="40" to="345" priority="-1">
        <lane id="518_0" index="0" allow="pedestrian" speed="13.89" length="118.04" width="2.00" shape="190.38,847.65 228.00,959.53"/>
        <lane id="518_1" index="1" disallow="pedestrian" speed="13.89" length="118.04" shape="187.92,848.47 225.54,960.35"/>
    </edge>
    <edge id="524" from="310" to="523" priority="-1">
        <lane id="524_0" index="0" allow="pedestrian" speed="13.89" length="103.52" width="2.00" shape="579.79,532.85 651.01,457.73"/>
        <lane id="524_1" index="1" disallow="pedestrian" speed="13.89" length="103.52" shape="581.67,534.64 652.90,459.52"/>
    </edge>
    <edge id="55" from="10" to="54" priority="-1">
        <lane id="55_0" index="0" allow="pedestrian" speed="13.89" length="57.84" width="2.00" shape="336.64,644.13 388.90,668.90"/>
        <lane id="55_1" index="1" disallow="pedestrian" speed="13.89" length="57.84" shape="335.53,646.48 387.79,671.25"/>
    </edge>
    <edge id="550" from="310" to="549" priority="-1">
        <lane id="550_0" index="0" allow="pedestrian" speed="13.89" length="75.06" width="2.00" shape="565.64,542.96 512.46,489.99"/>
        <lane id="550_1" index="1" disallow="pedestrian" speed="13.89" length="75.06" shape="567.48,541.12 514.29,488.15"/>
        <lane id="550_2" index="2" disallow="pedestrian" speed="13.89" length="75.06" shape="569.74,538.85 516.55,485.88"/>
    </edge>
    <edge id="56" from="34" to="36" priority="-1">
        <lane id="56_0" index="0" allow="pedestrian" speed="13.89" length="89.36" width="2.00" shape="102.17,644.94 94.26,733.95"/>
        <lane id="56_1" index="1" disallow="pedestrian" speed="13.89" length="89.36" shape="99.58,644.71 91.67,733.72"/>
    </edge>
    <edge id="58" from="34" to="57" priority="-1">
        <lane id="58_0" index="0" allow="pedestrian" speed="13.89" length="82.43" width="2.00" shape="87.63,641.29 7.14,659.06"/>
        <lane id="58_1" index="1" disallow="pedestrian" speed="13.89" length="82.43" shape="87.07,638.75 6.57,656.52"/>
        <lane id="58_2" index="2" disallow="pedestrian" speed="13.89" length="82.43" shape="86.38,635.62 5.88,653.39"/>
    </edge>
    <edge id="582" from="310" to="581" priority="-1">
        <lane id="582_0" index="0" allow="pedestrian" speed="13.89" length="95.18" width="2.00" shape="589.64,543.49 678.77,576.87"/>
        <lane id="582_1" index="1" disallow="pedestrian" speed="13.89" length="95.18" shape="588.73,545.93 677.86,579.31"/>
    </edge>
    <edge id="583" from="322" to="581" priority="-1">
        <lane id="583_0" index="0" allow="pedestrian" speed="13.89" length="102.76" width="2.00" shape="641.12,684.69 677.57,588.60"/>
        <lane id="583_1" index="1" disallow="pedestrian" speed="13.89" length="102.76" shape="643.56,685.61 680.00,589.52"/>
    </edge>
    <edge id="587" from="322" to="586" priority="-1">
        <lane id="587_0" index="0" allow="pedestrian" speed="13.89" length="103.05" width="2.00" shape="645.59,699.79 628.47,801.41"/>
        <lane id="587_1" index="1" disallow="pedestrian" speed="13.89" length="103.05" shape="643.03,699.36 625.91,800.98"/>
    </edge>
    <edge id="593" from="328" to="592" priority="-1">
        <lane id="593_0" index="0" allow="pedestrian" speed="13.89" length="91.31" width="2.00" shape="610.41,65.92 522.45,90.42"/>
        <lane id="593_1" index="1" disallow="pedestrian" speed="13.89" length="91.31" shape="609.71,63.41 521.76,87.92"/>
    </edge>
    <edge id="595" from="328" to="594" priority="-1">
        <lane id="595_0" index="0" allow="pedestrian" speed="13.89" length="115.82" width="2.00" shape="633.89,60.37 734.10,118.46"/>
        <lane id="595_1" index="1" disallow="pedestrian" speed="13.89" length="115.82" shape="632.59,62.62 732.79,120.71"/>
    </edge>
    <edge id="604" from="335" to="603" priority="-1">
        <lane id="604_0" index="0" allow="pedestrian" speed="13.89" length="64.89" width="2.00" shape="94.94,493.59 73.09,554.68"/>
        <lane id="604_1" index="1" disallow="pedestrian" speed="13.89" length="64.89" shape="92.50,492.71 70.65,553.81"/>
    </edge>
    <edge id="614" from="335" to="613" priority="-1">
        <lane id="614_0" index="0" allow="pedestrian" speed="13.89" length="91.91" width="2.00" shape="83.81,486.39 -2.54,454.90"/>
        <lane id="614_1" index="1" disallow="pedestrian" speed="13.89" length="91.91" shape="84.70,483.95 -1.64,452.46"/>
        <lane id="614_2" index="2" disallow="pedestrian" speed="13.89" length="91.91" shape="85.80,480.95 -0.55,449.45"/>
    </edge>
    <edge id="666" from="335" to="665" priority="-1">
        <lane id="666_0" index="0" allow="pedestrian" speed="13.89" length="110.30" width="2.00" shape="92.72,469.02 113.11,360.62"/>
        <lane id="666_1" index="1" disallow="pedestrian" speed="13.89" length="110.30" shape="95.28,469.50 115.66,361.10"/>
    </edge>
    <edge id="678" from="345" to="677" priority="-1">
        <lane id="678_0" index="0" allow="pedestrian" speed="13.89" length="83.34" width="2.00" shape="217.05,976.89 133.83,972.36"/>
        <lane id="678_1" index="1" disallow="pedestrian" speed="13.89" length="83.34" shape="217.19,974.29 133.97,969.77"/>
    </edge>
    <edge id="682" from="345" to="681" priority="-1">
        <lane id="682_0" index="0" allow="pedestrian" speed="13.89" length="77.87" width="2.00" shape="236.79,978.76 251.49,1055.23"/>
        <lane id="682_1" index="1" disallow="pedestrian" speed="13.89" length="77.87" shape="234.23,979.25 248.93,1055.72"/>
        <lane id="682_2" index="2" disallow="pedestrian" speed="13.89" length="77.87" shape="231.09,979.86 245.79,1056.33"/>
    </edge>
    <edge id="684" from="353" to="683" priority="-1">
        <lane id="684_0" index="0" allow="pedestrian" speed="13.89" length="84.90" width="2.00" shape="387.15,996.28 469.52,975.71"/>
        <lane id="684_1" index="1" disallow="pedestrian" speed="13.89" length="84.90" shape="387.78,998.80 470.15,978.23"/>
        <lane id="684_2" index="2" disallow="pedestrian" speed="13.89" length="84.90" shape="388.56,1001.91 470.92,981.34"/>
    </edge>
    <edge id="688" from="353" to="687" priority="-1">
        <lane id="688_0" index="0" allow="pedestrian" speed="13.89" length="81.47" width="2.00" shape="374.69,1015.36 312.09,1067.51"/>
        <lane id="688_1" index="1" disallow="pedestrian" speed="13.89" length="81.47" shape="373.03,1013.37 310.42,1065.51"/>
    </edge>
    <edge id="696" from="353" to="695" priority="-1">
        <lane id="696_0" index="0" allow="pedestrian" speed="13.89" length="106.03" width="2.00" shape="389.13,1014.33 440.35,1107.17"/>
        <lane id="696_1" index="1" disallow="pedestrian" speed="13.89" length="106.03" shape="386.85,1015.59 438.07,1108.43"/>
    </edge>
    <edge id="697" from="411" to="50" priority="-1">
        <lane id="697_0" index="0" allow="pedestrian" speed="13.89" length="116.41" width="2.00" shape="229.13,848.78 292.83,751.35"/>
        <lane id="697_1" index="1" disallow="pedestrian" speed="13.89" length="116.41" shape="231.31,850.21 295.01,752.77"/>
    </edge>
    <edge id="808" from="549" to="191" priority="-1">
        <lane id="808_0" index="0" allow="pedestrian" speed="13.89" length="120.39" width="2.00" shape="513.61,468.57 607.56,393.28"/>
        <lane id="808_1" index="1" disallow="pedestrian" speed="13.89" length="120.39" shape="515.24,470.60 609.18,395.30"/>
    </edge>
    <edge id="9" from="1" to="8" priority="-1">
        <lane id="9_0" index="0" allow="pedestrian" speed="13.89" length="99.50" width="2.00" shape="192.02,633.78 211.91,536.29"/>
        <lane id="9_1" index="1" disallow="pedestrian" speed="13.89" length="99.50" shape="194.56,634.30 214.46,536.81"/>
        <lane id="9_2" index="2" disallow="pedestrian" speed="13.89" length="99.50" shape="197.70,634.94 217.60,537.45"/>
    </edge>
    <edge id="91" from="44" to="90" priority="-1">
        <lane id="91_0" index="0" allow="pedestrian" speed="13.89" length="110.65" width="2.00" shape="212.88,434.12 230.57,324.89"/>
        <lane id="91_1" index="1" disallow="pedestrian" speed="13.89" length="110.65" shape="215.45,434.54 233.14,325.31"/>
    </edge>
    <edge id="911" from="586" to="204" priority="-1">
        <lane id="911_0" index="0" allow="pedestrian" speed="13.89" length="58.90" width="2.00" shape="615.16,810.69 557.29,799.75"/>
        <lane id="911_1" index="1" disallow="pedestrian" speed="13.89" length="58.90" shape="615.65,808.14 557.77,797.20"/>
    </edge>
    <edge id="915" from="586" to="914" priority="-1">
        <lane id="915_0" index="0" allow="pedestrian" speed="13.89" length="106.18" width="2.00" shape="629.22,808.52 698.99,888.56"/>
        <lane id="915_1" index="1" disallow="pedestrian" speed="13.89" length="106.18" shape="627.26,810.23 697.03,890.27"/>
    </edge>
    <edge id="920" from="592" to="273" priority="-1">
        <lane id="920_0" index="0" allow="pedestrian" speed="13.89" length="55.81" width="2.00" shape="509.22,94.22 455.74,110.19"/>
        <lane id="920_1" index="1" disallow="pedestrian" speed="13.89" length="55.81" shape="508.47,91.72 455.00,107.70"/>
    </edge>
    <edge id="928" from="592" to="927" priority="-1">
        <lane id="928_0" index="0" allow="pedestrian" speed="13.89" length="79.44" width="2.00" shape="508.33,79.49 500.88,0.39"/>
        <lane id="928_1" index="1" disallow="pedestrian" speed="13.89" length="79.44" shape="510.92,79.24 503.47,0.15"/>
    </edge>
    <edge id="930" from="594" to="929" priority="-1">
        <lane id="930_0" index="0" allow="pedestrian" speed="13.89" length="96.23" width="2.00" shape="749.91,121.83 838.94,158.36"/>
        <lane id="930_1" index="1" disallow="pedestrian" speed="13.89" length="96.23" shape="748.92,124.24 837.95,160.77"/>
        <lane id="930_2" index="2" disallow="pedestrian" speed="13.89" length="96.23" shape="747.71,127.20 836.74,163.73"/>
    </edge>
    <edge id="934" from="594" to="933" priority="-1">
        <lane id="934_0" index="0" allow="pedestrian" speed="13.89" length="78.40" width="2.00" shape="742.40,134.79 747.10,213.04"/>
        <lane id="934_1" index="1" disallow="pedestrian" speed="13.89" length="78.40" shape="739.80,134.95 744.50,213.20"/>
        <lane id="934_2" index="2" disallow="pedestrian" speed="13.89" length="78.40" shape="736.61,135.14 741.31,213.39"/>
    </edge>
    <edge id="936" from="199" to="933" priority="-1">
        <lane id="936_0" index="0" allow="pedestrian" speed="13.89" length="96.61" width="2.00" shape="645.09,255.44 733.64,216.81"/>
        <lane id="936_1" index="1" disallow="pedestrian" speed="13.89" length="96.61" shape="646.13,257.82 734.68,219.20"/>
    </edge>
    <edge id="942" from="665" to="941" priority="-1">
        <lane id="942_0" index="0" allow="pedestrian" speed="13.89" length="78.61" width="2.00" shape="112.41,357.16 69.11,291.55"/>
        <lane id="942_1" index="1" disallow="pedestrian" speed="13.89" length="78.61" shape="114.58,355.72 71.28,290.11"/>
        <lane id="942_2" index="2" disallow="pedestrian" speed="13.89" length="78.61" shape="117.25,353.96 73.95,288.35"/>
    </edge>

    <tlLogic id="1" type="static" programID="0" offset="0">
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
    <tlLogic id="10" type="static" programID="0" offset="0">
        <phase duration="33" state="gGGGgrrrrG"/>
        <phase duration="5"  state="gGGGgrrrrr"/>
        <phase duration="3"  state="yyyGgrrrrr"/>
        <phase duration="6"  state="rrrGGrrrrr"/>
        <phase duration="3"  state="rrryyrrrrr"/>
        <phase duration="32" state="rrrrrggGGr"/>
        <phase duration="5"  state="rrrrrggrrr"/>
        <phase duration="3"  state="rrrrryyrrr"/>
    </tlLogic>
    <tlLogic id="149" type="static" programID="0" offset="0">
        <phase duration="33" state="rrgGGgGrr"/>
        <phase duration="5"  state="rrgGGgrrr"/>
        <phase duration="3"  state="rryyGgrrr"/>
        <phase duration="6"  state="rrrrGGrrr"/>
        <phase duration="3"  state="rrrryyrrr"/>
        <phase duration="32" state="ggrrrrrGG"/>
        <phase duration="5"  state="ggrrrrrrr"/>
        <phase duration="3"  state="yyrrrrrrr"/>
    </tlLogic>
    <tlLogic id="175" type="static" programID="0" offset="0">
        <phase duration="33" state="rrrrgGgrrrrgGgGrGr"/>
        <phase duration="5"  state="rrrrgGgrrrrgGgrrrr"/>
        <phase duration="3"  state="rrrryygrrrryygrrrr"/>
        <phase duration="6"  state="rrrrrrGrrrrrrGrrrr"/>
        <phase duration="3"  state="rrrrrryrrrrrryrrrr"/>
        <phase duration="32" state="gGGgrrrgGGgrrrrGrG"/>
        <phase duration="5"  state="gGGgrrrgGGgrrrrrrr"/>
        <phase duration="3"  state="yyyyrrryyyyrrrrrrr"/>
    </tlLogic>
    <tlLogic id="183" type="static" programID="0" offset="0">
        <phase duration="33" state="gGgrrrrgGGgrrrrGrG"/>
        <phase duration="5"  state="gGgrrrrgGGgrrrrrrr"/>
        <phase duration="3"  state="yyyrrrryyyyrrrrrrr"/>
        <phase duration="32" state="rrrgGGgrrrrgGgGrGr"/>
        <phase duration="5"  state="rrrgGGgrrrrgGgrrrr"/>
        <phase duration="3"  state="rrryyygrrrryygrrrr"/>
        <phase duration="6"  state="rrrrrrGrrrrrrGrrrr"/>
        <phase duration="3"  state="rrrrrryrrrrrryrrrr"/>
    </tlLogic>
    <tlLogic id="189" type="static" programID="0" offset="0">
        <phase duration="28" state="rrrgGgrrrgGGgGrGr"/>
        <phase duration="5"  state="rrrgGgrrrgGGgrrrr"/>
        <phase duration="3"  state="rrryygrrryyygrrrr"/>
        <phase duration="6"  state="rrrrrGrrrrrrGrrrr"/>
        <phase duration="3"  state="rrrrryrrrrrryrrrr"/>
        <phase duration="28" state="gGgrrrgGgrrrrrGrG"/>
        <phase duration="5"  state="gGgrrrgGgrrrrrrrr"/>
        <phase duration="3"  state="yygrrryygrrrrrrrr"/>
        <phase duration="6"  state="rrGrrrrrGrrrrrrrr"/>
        <phase duration="3"  state="rryrrrrryrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="220" type="static" programID="0" offset="0">
        <phase duration="22" state="rrggrrrGrG"/>
        <phase duration="5"  state="rrggrrrrrr"/>
        <phase duration="3"  state="rryyrrrrrr"/>
        <phase duration="22" state="rrrrgggGGr"/>
        <phase duration="5"  state="rrrrgggrrr"/>
        <phase duration="3"  state="rrrryyyrrr"/>
        <phase duration="22" state="ggrrrrrrGG"/>
        <phase duration="5"  state="ggrrrrrrrr"/>
        <phase duration="3"  state="yyrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="247" type="static" programID="0" offset="0">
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
    <tlLogic id="283" type="static" programID="0" offset="0">
        <phase duration="37" state="gGGGgrrrrrG"/>
        <phase duration="5"  state="gGGGgrrrrrr"/>
        <phase duration="3"  state="yyyyyrrrrrr"/>
        <phase duration="37" state="rrrrrgggGGr"/>
        <phase duration="5"  state="rrrrrgggrrr"/>
        <phase duration="3"  state="rrrrryyyrrr"/>
    </tlLogic>
    <tlLogic id="297" type="static" programID="0" offset="0">
        <phase duration="33" state="gGGgrrrrgGgrrrrrGrG"/>
        <phase duration="5"  state="gGGgrrrrgGgrrrrrrrr"/>
        <phase duration="3"  state="yyygrrrryygrrrrrrrr"/>
        <phase duration="6"  state="rrrGrrrrrrGrrrrrrrr"/>
        <phase duration="3"  state="rrryrrrrrryrrrrrrrr"/>
        <phase duration="32" state="rrrrgGGgrrrgGGgGrGr"/>
        <phase duration="5"  state="rrrrgGGgrrrgGGgrrrr"/>
        <phase duration="3"  state="rrrryyyyrrryyyyrrrr"/>
    </tlLogic>
    <tlLogic id="328" type="static" programID="0" offset="0">
        <phase duration="37" state="gGGgrrrrG"/>
        <phase duration="5"  state="gGGgrrrrr"/>
        <phase duration="3"  state="yyyyrrrrr"/>
        <phase duration="37" state="rrrrggGGr"/>
        <phase duration="5"  state="rrrrggrrr"/>
        <phase duration="3"  state="rrrryyrrr"/>
    </tlLogic>
    <tlLogic id="335" type="static" programID="0" offset="0">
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
    <tlLogic id="345" type="static" programID="0" offset="0">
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
    <tlLogic id="353" type="static" programID="0" offset="0">
        <phase duration="33" state="gGGgrrrgGgrrrrrGrG"/>
        <phase duration="5"  state="gGGgrrrgGgrrrrrrrr"/>
        <phase duration="3"  state="yyyyrrryyyrrrrrrrr"/>
        <phase duration="32" state="rrrrgGgrrrgGGgGrGr"/>
        <phase duration="5"  state="rrrrgGgrrrgGGgrrrr"/>
        <phase duration="3"  state="rrrryygrrryyygrrrr"/>
        <phase duration="6"  state="rrrrrrGrrrrrrGrrrr"/>
        <phase duration="3"  state="rrrrrryrrrrrryrrrr"/>
    </tlLogic>
    <tlLogic id="54" type="static" programID="0" offset="0">
        <phase duration="37" state="GGgrrgGrGr"/>
        <phase duration="5"  state="GGgrrgGrrr"/>
        <phase duration="3"  state="yyyrryyrrr"/>
        <phase duration="37" state="rrrggrrGrG"/>
        <phase duration="5"  state="rrrggrrrrr"/>
        <phase duration="3"  state="rrryyrrrrr"/>
    </tlLogic>
    <tlLogic id="8" type="static" programID="0" offset="0">
        <phase duration="37" state="rrrgGGGGgGrr"/>
        <phase duration="5"  state="rrrgGGGGgrrr"/>
        <phase duration="3"  state="rrryyyyyyrrr"/>
        <phase duration="37" state="gggrrrrrrrGG"/>
        <phase duration="5"  state="gggrrrrrrrrr"/>
        <phase duration="3"  state="yyyrrrrrrrrr"/>
    </tlLogic>

    <junction id="1" type="traffic_light" x="196.72" y="647.74" incLanes="-3_0 -3_1 -11_0 -11_1 -11_2 -9_0 -9_1 -9_2 -35_0 -35_1 :1_w1_0 :1_w2_0 :1_w3_0 :1_w0_0" intLanes=":1_14_0 :1_1_0 :1_1_1 :1_15_0 :1_16_0 :1_5_0 :1_17_0 :1_18_0 :1_8_0 :1_19_0 :1_20_0 :1_11_0 :1_11_1 :1_21_0 :1_c0_0 :1_c1_0 :1_c2_0 :1_c3_0" shape="193.68,659.75 203.91,657.83 204.40,656.71 205.19,656.29 206.36,655.97 207.89,655.74 209.79,655.61 209.09,638.82 208.03,638.65 207.70,638.39 207.50,638.02 207.43,637.54 207.50,636.94 191.04,633.58 190.50,635.91 189.95,637.80 189.37,639.24 188.77,640.23 188.15,640.79 187.50,640.90 185.76,651.15 187.79,651.70 189.54,652.60 191.00,653.86 192.18,655.47 193.07,657.43">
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
    <junction id="10" type="traffic_light" x="323.38" y="642.49" incLanes="-55_0 -55_1 -55_2 11_0 11_1 11_2 -51_0 -51_1 :10_w1_0 :10_w2_0 :10_w0_0" intLanes=":10_7_0 :10_1_0 :10_1_1 :10_3_0 :10_8_0 :10_9_0 :10_10_0 :10_c0_0 :10_c1_0 :10_c2_0" shape="331.24,655.51 337.07,643.22 332.26,640.68 328.72,638.46 325.77,636.65 322.71,635.33 318.87,634.58 313.57,634.49 314.27,651.28 315.31,651.52 315.63,651.88 315.80,652.38 315.82,653.04 315.71,653.85 329.03,656.61 329.45,655.62 329.78,655.36 330.19,655.25 330.68,655.31">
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
    <junction id="121" type="priority_stop" x="354.18" y="368.55" incLanes="271_0 271_1 -150_0 -150_1 122_0 122_1 122_2 :121_w1_0 :121_w2_0 :121_w0_0" intLanes=":121_0_0 :121_1_0 :121_7_0 :121_3_0 :121_4_0 :121_4_1 :121_8_0 :121_c0_0 :121_c1_0 :121_c2_0" shape="354.73,379.45 363.61,374.04 363.25,373.06 363.32,372.68 363.56,372.37 363.97,372.14 364.54,371.99 362.15,358.60 358.85,359.44 357.65,359.76 356.48,359.87 355.13,359.66 353.38,359.03 347.93,371.50 349.91,372.50 351.22,373.50 352.11,374.58 352.82,375.87 353.61,377.46">
        <request index="0" response="0000001000" foes="1010001000" cont="0"/>
        <request index="1" response="0101111000" foes="0111111000" cont="0"/>
        <request index="2" response="0010000000" foes="0111000000" cont="1"/>
        <request index="3" response="0000000000" foes="1101000011" cont="0"/>
        <request index="4" response="0000000000" foes="1100000010" cont="0"/>
        <request index="5" response="0000000000" foes="1100000010" cont="0"/>
        <request index="6" response="0000001100" foes="1010001110" cont="1"/>
        <request index="7" response="0001000011" foes="0001000111" cont="0"/>
        <request index="8" response="0000111100" foes="0000111110" cont="0"/>
        <request index="9" response="0001111001" foes="0001111001" cont="0"/>
    </junction>
    <junction id="149" type="traffic_light" x="463.51" y="349.06" incLanes="-163_0 -163_1 -171_0 -171_1 -171_2 150_0 150_1 150_2 :149_w1_0 :149_w2_0 :149_w0_0" intLanes=":149_6_0 :149_7_0 :149_8_0 :149_3_0 :149_4_0 :149_9_0 :149_c0_0 :149_c1_0 :149_c2_0" shape="460.18,358.59 470.37,356.47 470.87,354.86 471.69,353.77 472.89,352.50 474.47,351.03 476.43,349.37 467.85,338.82 465.60,340.41 463.75,341.22 462.04,341.53 458.02,341.66 455.21,342.01 457.59,355.40 458.71,355.60 459.17,356.03 459.57,356.67 459.91,357.52">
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
    <junction id="162" type="priority_stop" x="490.85" y="480.28" incLanes="163_0 163_1 -188_0 -188_1 -188_2 -184_0 -184_1 :162_w1_0 :162_w2_0 :162_w0_0" intLanes=":162_0_0 :162_0_1 :162_2_0 :162_8_0 :162_4_0 :162_4_1 :162_6_0 :162_7_0 :162_c0_0 :162_c1_0 :162_c2_0" shape="493.38,466.92 483.20,469.04 483.20,470.11 483.01,470.45 482.68,470.68 482.21,470.79 481.62,470.77 479.72,487.47 482.73,488.37 483.75,489.20 484.45,490.27 484.83,491.58 484.90,493.15 498.47,493.93 498.57,488.10 498.13,483.82 497.28,480.33 496.12,476.86 494.78,472.64">
        <request index="0"  response="00000110000" foes="10100110000" cont="0"/>
        <request index="1"  response="00000110000" foes="10100110000" cont="0"/>
        <request index="2"  response="01010110000" foes="01110110000" cont="0"/>
        <request index="3"  response="00100000000" foes="01110000000" cont="1"/>
        <request index="4"  response="10000000000" foes="11010000111" cont="0"/>
        <request index="5"  response="10000000000" foes="11010000111" cont="0"/>
        <request index="6"  response="01000000000" foes="11000000000" cont="0"/>
        <request index="7"  response="00000111000" foes="10100111100" cont="0"/>
        <request index="8"  response="00010000111" foes="00010001111" cont="0"/>
        <request index="9"  response="00000111000" foes="00001111100" cont="0"/>
        <request index="10" response="00011000011" foes="00011110011" cont="0"/>
    </junction>
    <junction id="170" type="priority_stop" x="555.03" y="274.57" incLanes="-192_0 -192_1 -200_0 -200_1 -190_0 -190_1 171_0 171_1 :170_w1_0 :170_w2_0 :170_w3_0 :170_w0_0" intLanes=":170_13_0 :170_1_0 :170_14_0 :170_3_0 :170_4_0 :170_4_1 :170_6_0 :170_15_0 :170_8_0 :170_16_0 :170_10_0 :170_11_0 :170_12_0 :170_c0_0 :170_c1_0 :170_c2_0 :170_c3_0" shape="555.56,287.48 567.77,281.51 567.10,279.65 567.07,278.97 567.23,278.46 567.59,278.12 568.15,277.94 566.67,267.65 563.73,267.97 561.18,268.04 559.01,267.85 557.22,267.42 555.81,266.73 554.79,265.79 546.58,272.17 546.90,273.34 546.68,274.02 546.22,274.75 545.51,275.55 544.54,276.40 553.13,286.95 554.09,286.45 554.51,286.45 554.90,286.62 555.25,286.97">
        <request index="0"  response="10000000000000000" foes="10010000000110000" cont="1"/>
        <request index="1"  response="00000000000000000" foes="01011111001110000" cont="0"/>
        <request index="2"  response="00100000110000000" foes="00111100111110000" cont="1"/>
        <request index="3"  response="00010000000000000" foes="00110000000000000" cont="0"/>
        <request index="4"  response="00000001100000111" foes="10101001100000111" cont="0"/>
        <request index="5"  response="00000001100000111" foes="10101001100000111" cont="0"/>
        <request index="6"  response="01000111100000110" foes="01100111100000110" cont="0"/>
        <request index="7"  response="00100000000000000" foes="01100100000000100" cont="1"/>
        <request index="8"  response="00000000000000000" foes="01011100001110100" cont="0"/>
        <request index="9"  response="10000000000000010" foes="11001100001110010" cont="1"/>
        <request index="10" response="01000000000000010" foes="11000000001000010" cont="0"/>
        <request index="11" response="00000001110000110" foes="10100001111000110" cont="0"/>
        <request index="12" response="00010001100110110" foes="10010001100110110" cont="0"/>
        <request index="13" response="00000000100000111" foes="00001000100001111" cont="0"/>
        <request index="14" response="00000100001111000" foes="00000100011111100" cont="0"/>
        <request index="15" response="00000001110000010" foes="00000011111000010" cont="0"/>
        <request index="16" response="00001110000110000" foes="00001111000110001" cont="0"/>
    </junction>
    <junction id="175" type="traffic_light" x="434.82" y="802.01" incLanes="-227_0 -227_1 -205_0 -205_1 -205_2 176_0 176_1 -221_0 -221_1 -221_2 :175_w1_0 :175_w2_0 :175_w3_0 :175_w0_0" intLanes=":175_14_0 :175_1_0 :175_1_1 :175_15_0 :175_16_0 :175_5_0 :175_17_0 :175_18_0 :175_8_0 :175_8_1 :175_19_0 :175_20_0 :175_12_0 :175_21_0 :175_c0_0 :175_c1_0 :175_c2_0 :175_c3_0" shape="438.34,817.97 450.00,810.97 449.65,810.00 449.73,809.64 449.97,809.37 450.38,809.19 450.96,809.09 449.83,795.54 446.31,795.63 443.29,795.27 440.77,794.47 438.76,793.22 437.24,791.53 436.23,789.38 423.28,793.53 423.40,794.63 423.25,795.05 422.95,795.38 422.51,795.63 421.92,795.79 424.33,809.18 426.91,809.03 429.39,809.52 431.77,810.67 434.06,812.46 436.25,814.89">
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
    <junction id="183" type="traffic_light" x="483.07" y="614.81" incLanes="-248_0 -248_1 184_0 184_1 184_2 -270_0 -270_1 -270_2 228_0 228_1 228_2 :183_w1_0 :183_w2_0 :183_w3_0 :183_w0_0" intLanes=":183_14_0 :183_1_0 :183_15_0 :183_16_0 :183_17_0 :183_17_1 :183_18_0 :183_19_0 :183_8_0 :183_8_1 :183_20_0 :183_21_0 :183_22_0 :183_23_0 :183_c0_0 :183_c1_0 :183_c2_0 :183_c3_0" shape="488.19,623.68 494.88,611.84 493.20,609.89 492.66,608.34 492.33,606.40 492.19,604.07 492.26,601.37 478.68,600.58 478.25,601.48 477.76,601.60 477.10,601.51 476.26,601.20 475.24,600.68 468.50,612.49 469.28,613.17 469.39,613.52 469.32,613.88 469.05,614.25 468.60,614.62 478.17,628.43 480.75,626.70 482.96,625.35 484.81,624.37 486.30,623.77 487.42,623.53">
        <request index="0"  response="100100000000010000" foes="100100000000110000" cont="1"/>
        <request index="1"  response="010111100001110000" foes="010111110001110000" cont="0"/>
        <request index="2"  response="001111001111110000" foes="001111001111110000" cont="1"/>
        <request index="3"  response="001100001100000000" foes="001100001100000000" cont="1"/>
        <request index="4"  response="101000011100000111" foes="101010011100000111" cont="1"/>
        <request index="5"  response="101000011100000111" foes="101010011100000111" cont="1"/>
        <request index="6"  response="011001111100000110" foes="011001111100000110" cont="1"/>
        <request index="7"  response="011001000000000000" foes="011001000000000100" cont="1"/>
        <request index="8"  response="010101000001111000" foes="010111000001111100" cont="0"/>
        <request index="9"  response="010111000001110000" foes="010111000001111100" cont="0"/>
        <request index="10" response="110011000001100010" foes="110011000001110010" cont="1"/>
        <request index="11" response="110000000000000010" foes="110000000001000010" cont="1"/>
        <request index="12" response="101000011110000110" foes="101000011111000110" cont="1"/>
        <request index="13" response="100100011100110110" foes="100100011100110110" cont="1"/>
        <request index="14" response="000000000000000000" foes="000010001100001111" cont="0"/>
        <request index="15" response="000000000000000000" foes="000001000011111100" cont="0"/>
        <request index="16" response="000000000000000000" foes="000000111111000010" cont="0"/>
        <request index="17" response="000000000000000000" foes="000011110000110001" cont="0"/>
    </junction>
    <junction id="187" type="priority_stop" x="417.06" y="471.88" incLanes="188_0 188_1 188_2 -271_0 -271_1 :187_w1_0" intLanes=":187_0_0 :187_1_0 :187_1_1 :187_c0_0" shape="417.66,480.40 419.56,463.71 418.65,463.47 418.25,463.26 417.89,462.99 417.57,462.66 417.29,462.26 408.41,467.67 410.79,471.51 412.83,474.66 414.54,477.13 415.92,478.91 416.96,480.00">
        <request index="0" response="0000" foes="1000" cont="0"/>
        <request index="1" response="1000" foes="1000" cont="0"/>
        <request index="2" response="1000" foes="1000" cont="0"/>
        <request index="3" response="0001" foes="0111" cont="0"/>
    </junction>
    <junction id="189" type="traffic_light" x="502.57" y="207.06" incLanes="190_0 190_1 -284_0 -284_1 -284_2 -274_0 -274_1 -274_2 -278_0 -278_1 -278_2 :189_w1_0 :189_w2_0 :189_w3_0 :189_w0_0" intLanes=":189_13_0 :189_1_0 :189_14_0 :189_15_0 :189_4_0 :189_16_0 :189_17_0 :189_7_0 :189_18_0 :189_19_0 :189_10_0 :189_10_1 :189_20_0 :189_c0_0 :189_c1_0 :189_c2_0 :189_c3_0" shape="505.91,219.84 514.12,213.45 513.65,212.49 513.67,212.08 513.85,211.71 514.21,211.39 514.75,211.11 508.32,195.59 506.66,195.53 505.76,194.98 504.80,194.08 503.79,192.82 502.73,191.22 491.13,198.32 491.49,199.30 491.41,199.66 491.17,199.96 490.77,200.17 490.19,200.30 492.06,213.77 494.74,213.62 497.26,213.93 499.65,214.71 501.88,215.96 503.97,217.66">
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
    <junction id="191" type="priority_stop" x="613.43" y="393.95" incLanes="192_0 192_1 192_2 808_0 808_1 :191_w1_0" intLanes=":191_0_0 :191_0_1 :191_2_0 :191_c0_0" shape="619.15,386.52 606.93,392.50 615.44,403.11 617.90,400.76 619.62,398.24 620.61,395.56 620.86,392.71 620.37,389.70">
        <request index="0" response="0000" foes="1000" cont="0"/>
        <request index="1" response="0000" foes="1000" cont="0"/>
        <request index="2" response="1000" foes="1000" cont="0"/>
        <request index="3" response="0011" foes="0111" cont="0"/>
    </junction>
    <junction id="199" type="priority_stop" x="639.55" y="262.44" incLanes="-936_0 -936_1 -286_0 -286_1 200_0 200_1 :199_w1_0 :199_w2_0 :199_w0_0" intLanes=":199_0_0 :199_6_0 :199_2_0 :199_3_0 :199_7_0 :199_5_0 :199_c0_0 :199_c1_0 :199_c2_0" shape="648.85,264.06 644.69,254.52 643.59,254.69 643.13,254.50 642.73,254.12 642.39,253.56 642.11,252.81 629.07,256.69 629.17,257.79 629.01,258.20 628.70,258.52 628.25,258.75 627.66,258.89 629.14,269.19 633.45,268.59 636.66,268.12 639.27,267.61 641.83,266.88 644.85,265.75">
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
    <junction id="2" type="priority_stop" x="215.47" y="747.58" incLanes="3_0 3_1 -37_0 -37_1 -41_0 -41_1 -41_2 :2_w1_0 :2_w2_0 :2_w0_0" intLanes=":2_0_0 :2_0_1 :2_7_0 :2_3_0 :2_4_0 :2_8_0 :2_6_0 :2_c0_0 :2_c1_0 :2_c2_0" shape="218.99,738.15 208.77,740.07 208.35,741.13 207.65,741.47 206.62,741.69 205.25,741.78 203.56,741.75 203.01,752.13 204.05,752.40 204.35,752.68 204.50,753.07 204.51,753.55 204.36,754.13 220.27,759.55 221.51,755.17 221.91,751.83 221.67,749.00 220.97,746.13 220.01,742.69">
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
    <junction id="204" type="priority_stop" x="543.63" y="792.90" incLanes="911_0 911_1 309_0 309_1 205_0 205_1 :204_w1_0 :204_w2_0 :204_w0_0" intLanes=":204_0_0 :204_0_1 :204_7_0 :204_3_0 :204_4_0 :204_8_0 :204_6_0 :204_c0_0 :204_c1_0 :204_c2_0" shape="557.10,800.74 559.03,790.52 556.30,789.95 554.10,789.36 552.43,788.76 551.28,788.15 550.66,787.53 550.56,786.89 537.40,783.47 536.48,786.18 535.96,787.14 535.40,787.85 534.79,788.29 534.15,788.48 535.28,802.03 539.94,801.48 543.39,800.84 546.25,800.28 549.09,799.97 552.51,800.07">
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
    <junction id="220" type="traffic_light" x="355.42" y="816.26" incLanes="221_0 221_1 290_0 290_1 290_2 -298_0 -298_1 -298_2 :220_w1_0 :220_w2_0 :220_w0_0" intLanes=":220_7_0 :220_8_0 :220_9_0 :220_10_0 :220_11_0 :220_12_0 :220_12_1 :220_c0_0 :220_c1_0 :220_c2_0" shape="364.31,819.95 361.91,806.56 360.12,806.57 359.31,806.33 358.55,805.92 357.85,805.34 357.21,804.60 346.30,812.73 346.73,813.54 346.81,813.96 346.80,814.39 346.71,814.83 346.53,815.27 361.58,822.74 362.44,821.31 362.89,820.78 363.35,820.37 363.83,820.10">
        <request index="0" response="1010000000" foes="1010000000" cont="1"/>
        <request index="1" response="0111111000" foes="0111111000" cont="1"/>
        <request index="2" response="0110100000" foes="0111100000" cont="1"/>
        <request index="3" response="1101100010" foes="1101100010" cont="1"/>
        <request index="4" response="1100000010" foes="1100000010" cont="1"/>
        <request index="5" response="1010001110" foes="1010001110" cont="1"/>
        <request index="6" response="1010001110" foes="1010001110" cont="1"/>
        <request index="7" response="0000000000" foes="0001100111" cont="0"/>
        <request index="8" response="0000000000" foes="0000011110" cont="0"/>
        <request index="9" response="0000000000" foes="0001111001" cont="0"/>
    </junction>
    <junction id="226" type="dead_end" x="496.33" y="904.42" incLanes="227_0 227_1 227_2" intLanes="" shape="496.33,904.42 503.53,900.09 496.33,904.42"/>
    <junction id="239" type="priority_stop" x="356.67" y="455.20" incLanes="-304_0 -304_1 -304_2 240_0 240_1 240_2 :239_w1_0" intLanes=":239_0_0 :239_1_0 :239_1_1 :239_c0_0" shape="352.29,468.35 368.19,462.92 365.32,456.59 361.81,452.43 357.64,450.44 352.82,450.63 347.34,452.98 341.21,457.51 350.13,467.77 351.04,467.25 351.43,467.26 351.76,467.45 352.05,467.81">
        <request index="0" response="0000" foes="1000" cont="0"/>
        <request index="1" response="1000" foes="1000" cont="0"/>
        <request index="2" response="1000" foes="1000" cont="0"/>
        <request index="3" response="0001" foes="0111" cont="0"/>
    </junction>
    <junction id="247" type="traffic_light" x="576.19" y="667.44" incLanes="-323_0 -323_1 -311_0 -311_1 -311_2 248_0 248_1 248_2 -309_0 -309_1 -309_2 :247_w1_0 :247_w2_0 :247_w3_0 :247_w0_0" intLanes=":247_12_0 :247_1_0 :247_13_0 :247_14_0 :247_4_0 :247_15_0 :247_16_0 :247_7_0 :247_17_0 :247_18_0 :247_10_0 :247_19_0 :247_c0_0 :247_c1_0 :247_c2_0 :247_c3_0" shape="582.72,675.52 586.45,665.82 585.42,664.05 585.05,662.21 584.79,659.73 584.63,656.60 584.57,652.83 570.97,652.84 570.78,653.85 570.54,654.10 570.20,654.19 569.77,654.11 569.24,653.86 562.54,665.70 565.04,667.69 565.79,668.84 566.22,670.09 566.32,671.44 566.09,672.90 579.26,676.32 579.87,675.37 580.38,675.15 581.02,675.10 581.80,675.23">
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
    <junction id="269" type="priority_stop" x="393.85" y="563.97" incLanes="270_0 270_1 304_0 304_1 304_2 :269_w1_0" intLanes=":269_0_0 :269_0_1 :269_2_0 :269_2_1 :269_c0_0" shape="395.34,570.80 402.07,558.99 401.17,558.41 400.89,558.14 400.68,557.82 400.49,557.40 400.29,556.83 384.39,562.26 385.56,564.94 386.89,566.63 388.44,567.71 390.32,568.52 392.59,569.43">
        <request index="0" response="00000" foes="10000" cont="0"/>
        <request index="1" response="00000" foes="10000" cont="0"/>
        <request index="2" response="00000" foes="10000" cont="0"/>
        <request index="3" response="00000" foes="10000" cont="0"/>
        <request index="4" response="01111" foes="01111" cont="0"/>
    </junction>
    <junction id="273" type="priority_stop" x="442.98" y="109.62" incLanes="274_0 274_1 920_0 920_1 :273_w1_0" intLanes=":273_0_0 :273_0_1 :273_4_0 :273_4_1 :273_c0_0" shape="443.55,120.52 455.16,113.43 454.79,112.42 454.85,112.01 455.08,111.66 455.47,111.37 456.03,111.15 452.14,98.12 446.66,100.30 442.81,103.11 440.57,106.53 439.95,110.58 440.94,115.24">
        <request index="0" response="00000" foes="10000" cont="0"/>
        <request index="1" response="00000" foes="10000" cont="0"/>
        <request index="2" response="10000" foes="10000" cont="1"/>
        <request index="3" response="10000" foes="10000" cont="1"/>
        <request index="4" response="00011" foes="01111" cont="0"/>
    </junction>
    <junction id="277" type="priority_stop" x="366.76" y="225.91" incLanes="278_0 278_1 307_0 307_1 307_2 :277_w1_0" intLanes=":277_0_0 :277_1_0 :277_1_1 :277_c0_0" shape="367.91,231.00 366.04,217.53 365.20,217.65 364.91,217.71 364.63,217.78 364.28,217.88 363.82,218.03">
        <request index="0" response="0000" foes="1000" cont="0"/>
        <request index="1" response="0000" foes="1000" cont="0"/>
        <request index="2" response="0000" foes="1000" cont="0"/>
        <request index="3" response="0111" foes="0111" cont="0"/>
    </junction>
    <junction id="283" type="traffic_light" x="609.82" y="162.65" incLanes="286_0 286_1 286_2 -329_0 -329_1 284_0 284_1 284_2 :283_w1_0 :283_w2_0 :283_w0_0" intLanes=":283_8_0 :283_1_0 :283_1_1 :283_3_0 :283_9_0 :283_10_0 :283_10_1 :283_11_0 :283_c0_0 :283_c1_0 :283_c2_0" shape="605.00,175.89 618.03,172.01 617.02,168.76 616.25,166.33 615.72,164.29 615.46,162.23 615.48,159.72 615.79,156.37 602.28,154.79 601.50,156.16 600.63,156.89 599.45,157.64 597.96,158.42 596.15,159.22 602.58,174.74 603.67,174.53 604.11,174.64 604.48,174.91 604.77,175.33">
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
    <junction id="297" type="traffic_light" x="311.51" y="904.79" incLanes="-354_0 -354_1 -354_2 298_0 298_1 298_2 -412_0 -412_1 -412_2 -346_0 -346_1 :297_w1_0 :297_w2_0 :297_w3_0 :297_w0_0" intLanes=":297_15_0 :297_1_0 :297_1_1 :297_16_0 :297_17_0 :297_5_0 :297_5_1 :297_18_0 :297_19_0 :297_9_0 :297_20_0 :297_21_0 :297_12_0 :297_12_1 :297_22_0 :297_c0_0 :297_c1_0 :297_c2_0 :297_c3_0" shape="310.83,918.80 322.10,911.20 321.16,908.18 321.24,906.29 321.70,904.13 322.53,901.72 323.73,899.06 308.68,891.59 307.92,892.45 307.42,892.63 306.84,892.64 306.18,892.48 305.43,892.15 297.67,907.05 298.48,907.71 298.61,908.07 298.56,908.44 298.32,908.83 297.90,909.25 306.54,919.75 308.42,918.49 309.20,918.21 309.85,918.17 310.40,918.37">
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
    <junction id="310" type="priority_stop" x="576.06" y="542.89" incLanes="311_0 311_1 -582_0 -582_1 -524_0 -524_1 -550_0 -550_1 :310_w1_0 :310_w2_0 :310_w3_0 :310_w0_0" intLanes=":310_0_0 :310_1_0 :310_2_0 :310_13_0 :310_4_0 :310_14_0 :310_6_0 :310_7_0 :310_7_1 :310_9_0 :310_15_0 :310_11_0 :310_16_0 :310_c0_0 :310_c1_0 :310_c2_0 :310_c3_0" shape="570.87,553.61 584.47,553.59 584.68,552.56 584.94,552.27 585.30,552.13 585.77,552.13 586.34,552.29 589.99,542.55 587.50,541.40 586.77,540.86 586.37,540.33 586.32,539.81 586.61,539.32 579.06,532.17 577.18,533.83 576.38,534.27 575.67,534.45 575.06,534.37 574.54,534.03 564.94,543.67 566.75,545.59 568.23,547.40 569.39,549.11 570.21,550.71 570.71,552.21">
        <request index="0"  response="10000000000000000" foes="10010000000000000" cont="0"/>
        <request index="1"  response="00001110000110000" foes="01011111000110000" cont="0"/>
        <request index="2"  response="00101100111110000" foes="00111100111110000" cont="0"/>
        <request index="3"  response="00010000000000000" foes="00110000110000000" cont="1"/>
        <request index="4"  response="00000000000000000" foes="10101001110000110" cont="0"/>
        <request index="5"  response="01000110000000000" foes="01100111110000110" cont="1"/>
        <request index="6"  response="00100100000000000" foes="01100100000000100" cont="0"/>
        <request index="7"  response="00001100000111000" foes="01011100000111100" cont="0"/>
        <request index="8"  response="00001100000111000" foes="01011100000111100" cont="0"/>
        <request index="9"  response="10001100000110010" foes="11001100000110010" cont="0"/>
        <request index="10" response="01000000000000000" foes="11000000000100010" cont="1"/>
        <request index="11" response="00000000000000000" foes="10100001111100110" cont="0"/>
        <request index="12" response="00010000000010000" foes="10010001110010110" cont="1"/>
        <request index="13" response="00000000110000111" foes="00001000110001111" cont="0"/>
        <request index="14" response="00000100000111000" foes="00000100001111100" cont="0"/>
        <request index="15" response="00000001111000010" foes="00000011111100010" cont="0"/>
        <request index="16" response="00001110000010000" foes="00001111000010001" cont="0"/>
    </junction>
    <junction id="322" type="priority_stop" x="642.49" y="692.93" incLanes="-583_0 -583_1 -583_2 323_0 323_1 -587_0 -587_1 :322_w1_0 :322_w2_0 :322_w0_0" intLanes=":322_0_0 :322_6_0 :322_2_0 :322_3_0 :322_7_0 :322_5_0 :322_c0_0 :322_c1_0 :322_c2_0" shape="652.91,689.16 640.19,684.33 639.59,685.29 639.19,685.55 638.73,685.68 638.20,685.65 637.61,685.48 633.88,695.19 635.39,696.00 635.88,696.48 636.20,697.02 636.35,697.60 636.32,698.23 646.58,699.96 647.25,697.42 648.19,695.71 649.30,694.44 650.51,693.19 651.74,691.56">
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
    <junction id="328" type="traffic_light" x="622.00" y="58.33" incLanes="-595_0 -595_1 -595_2 -593_0 -593_1 329_0 329_1 329_2 :328_w1_0 :328_w2_0 :328_w0_0" intLanes=":328_6_0 :328_7_0 :328_8_0 :328_9_0 :328_10_0 :328_11_0 :328_c0_0 :328_c1_0 :328_c2_0" shape="627.57,71.27 634.39,59.50 630.41,57.55 626.26,56.20 621.93,55.46 617.42,55.32 612.74,55.79 607.89,56.86 610.68,66.88 611.69,67.06 612.00,67.56 612.17,68.33 612.20,69.37 612.10,70.68 625.61,72.25 625.93,71.26 626.22,71.01 626.58,70.93 627.04,71.02">
        <request index="0" response="101000000" foes="101001000" cont="1"/>
        <request index="1" response="011110000" foes="011111000" cont="1"/>
        <request index="2" response="011100000" foes="011100000" cont="1"/>
        <request index="3" response="110100011" foes="110100011" cont="1"/>
        <request index="4" response="110000010" foes="110000010" cont="1"/>
        <request index="5" response="101001110" foes="101001110" cont="1"/>
        <request index="6" response="000000000" foes="000100111" cont="0"/>
        <request index="7" response="000000000" foes="000011110" cont="0"/>
        <request index="8" response="000000000" foes="000111001" cont="0"/>
    </junction>
    <junction id="335" type="traffic_light" x="94.48" y="482.41" incLanes="336_0 336_1 336_2 -666_0 -666_1 -666_2 -614_0 -614_1 -614_2 -604_0 -604_1 :335_w1_0 :335_w2_0 :335_w3_0 :335_w0_0" intLanes=":335_13_0 :335_1_0 :335_1_1 :335_14_0 :335_15_0 :335_5_0 :335_16_0 :335_17_0 :335_8_0 :335_18_0 :335_19_0 :335_11_0 :335_20_0 :335_c0_0 :335_c1_0 :335_c2_0 :335_c3_0" shape="111.12,485.49 106.63,472.65 105.62,472.80 105.30,472.66 105.11,472.37 105.05,471.93 105.11,471.35 91.74,468.83 91.18,470.65 90.79,471.21 90.34,471.55 89.81,471.67 89.22,471.55 83.47,487.33 85.22,488.21 85.77,488.71 86.10,489.24 86.21,489.81 86.09,490.42 95.89,493.92 98.14,491.41 100.33,490.04 103.22,488.60 106.82,487.08">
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
    <junction id="34" type="priority_stop" x="99.18" y="631.16" incLanes="35_0 35_1 -58_0 -58_1 -56_0 -56_1 -56_2 :34_w1_0 :34_w2_0 :34_w0_0" intLanes=":34_0_0 :34_1_0 :34_1_1 :34_3_0 :34_4_0 :34_8_0 :34_8_1 :34_7_0 :34_c0_0 :34_c1_0 :34_c2_0" shape="105.83,637.57 107.58,627.31 102.78,626.61 99.19,626.36 96.20,626.52 93.23,627.04 89.67,627.88 84.91,628.98 87.84,642.26 88.91,642.25 89.27,642.44 89.50,642.77 89.62,643.23 89.62,643.83 103.17,645.03 103.43,642.66 103.77,640.73 104.18,639.26 104.66,638.25 105.21,637.68">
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
    <junction id="345" type="traffic_light" x="228.20" y="973.29" incLanes="-682_0 -682_1 -682_2 346_0 346_1 346_2 518_0 518_1 -678_0 -678_1 -678_2 :345_w1_0 :345_w2_0 :345_w3_0 :345_w0_0" intLanes=":345_13_0 :345_1_0 :345_14_0 :345_15_0 :345_4_0 :345_16_0 :345_17_0 :345_7_0 :345_7_1 :345_18_0 :345_19_0 :345_11_0 :345_20_0 :345_c0_0 :345_c1_0 :345_c2_0 :345_c3_0" shape="221.27,981.74 237.77,978.57 237.95,977.16 238.36,976.38 239.00,975.54 239.84,974.65 240.91,973.72 232.27,963.21 231.21,963.33 230.67,962.85 230.11,962.00 229.54,960.78 228.95,959.21 219.09,962.52 219.22,963.56 219.07,963.92 218.77,964.16 218.33,964.29 217.73,964.31 216.99,977.89 219.06,978.40 219.85,978.95 220.48,979.69 220.96,980.62">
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
    <junction id="353" type="traffic_light" x="379.62" y="1005.79" incLanes="-696_0 -696_1 -684_0 -684_1 -684_2 354_0 354_1 -688_0 -688_1 :353_w1_0 :353_w2_0 :353_w3_0 :353_w0_0" intLanes=":353_14_0 :353_1_0 :353_1_1 :353_15_0 :353_16_0 :353_5_0 :353_17_0 :353_18_0 :353_8_0 :353_19_0 :353_20_0 :353_11_0 :353_11_1 :353_21_0 :353_c0_0 :353_c1_0 :353_c2_0 :353_c3_0" shape="380.90,1018.87 390.00,1013.85 389.68,1012.82 389.76,1012.41 390.01,1012.08 390.41,1011.81 390.98,1011.61 386.91,995.31 384.76,995.79 382.94,996.09 381.44,996.19 380.26,996.11 379.41,995.84 378.87,995.38 367.60,1002.99 368.88,1005.28 369.17,1006.21 369.24,1007.00 369.07,1007.64 368.67,1008.14 375.33,1016.13 377.18,1015.41 378.11,1015.66 379.04,1016.32 379.97,1017.39">
        <request index="0"  response="100100000000000000" foes="100100001000100000" cont="1"/>
        <request index="1"  response="010110010000000000" foes="010111111001100000" cont="0"/>
        <request index="2"  response="010110000001000000" foes="010111111001100000" cont="0"/>
        <request index="3"  response="001110000101000000" foes="001111100101100000" cont="1"/>
        <request index="4"  response="001100000100000000" foes="001110000100000000" cont="1"/>
        <request index="5"  response="101000001100001111" foes="101010001100001111" cont="0"/>
        <request index="6"  response="011001101100001110" foes="011001101100001110" cont="1"/>
        <request index="7"  response="011000000000000000" foes="011001100000000000" cont="1"/>
        <request index="8"  response="010110000001010000" foes="010111100001111000" cont="0"/>
        <request index="9"  response="110010000001000111" foes="110011100001100111" cont="1"/>
        <request index="10" response="110000000000000110" foes="110000000000000110" cont="1"/>
        <request index="11" response="101000001110001110" foes="101000001111001110" cont="0"/>
        <request index="12" response="101000001110001110" foes="101000001111001110" cont="0"/>
        <request index="13" response="100100001100111110" foes="100100001100111110" cont="1"/>
        <request index="14" response="000000000000000000" foes="000010000100011111" cont="0"/>
        <request index="15" response="000000000000000000" foes="000001100011111000" cont="0"/>
        <request index="16" response="000000000000000000" foes="000000011111000110" cont="0"/>
        <request index="17" response="000000000000000000" foes="000011111000100001" cont="0"/>
    </junction>
    <junction id="36" type="priority_stop" x="89.42" y="740.94" incLanes="37_0 37_1 56_0 56_1 :36_w1_0" intLanes=":36_0_0 :36_0_1 :36_3_0 :36_c0_0" shape="96.53,746.52 97.07,736.14 95.98,735.86 95.62,735.56 95.38,735.16 95.26,734.65 95.25,734.04 81.71,732.83 81.80,736.78 82.85,740.06 84.84,742.68 87.79,744.63 91.68,745.91">
        <request index="0" response="0000" foes="1000" cont="0"/>
        <request index="1" response="0000" foes="1000" cont="0"/>
        <request index="2" response="1000" foes="1000" cont="1"/>
        <request index="3" response="0011" foes="0111" cont="0"/>
    </junction>
    <junction id="40" type="priority_stop" x="183.68" y="840.90" incLanes="-518_0 -518_1 41_0 41_1 41_2 :40_w1_0" intLanes=":40_0_0 :40_0_1 :40_2_0 :40_c0_0" shape="181.47,850.64 191.33,847.33 191.03,846.29 190.99,845.91 191.03,845.52 191.14,845.07 191.33,844.48 175.43,839.07 175.00,841.64 175.60,843.44 176.88,844.85 178.51,846.26 180.15,848.06">
        <request index="0" response="0000" foes="1000" cont="0"/>
        <request index="1" response="0000" foes="1000" cont="0"/>
        <request index="2" response="0000" foes="1000" cont="0"/>
        <request index="3" response="0111" foes="0111" cont="0"/>
    </junction>
    <junction id="411" type="priority_stop" x="226.48" y="860.52" incLanes="412_0 412_1 412_2 -697_0 -697_1 -697_2 :411_w1_0" intLanes=":411_0_0 :411_3_0 :411_3_1 :411_c0_0" shape="232.60,873.18 240.36,858.28 239.50,857.58 239.30,857.17 239.27,856.71 239.40,856.22 239.68,855.68 228.30,848.24 225.34,853.63 223.86,858.53 223.84,862.94 225.29,866.85 228.21,870.26">
        <request index="0" response="0000" foes="1000" cont="0"/>
        <request index="1" response="1000" foes="1000" cont="1"/>
        <request index="2" response="1000" foes="1000" cont="1"/>
        <request index="3" response="0001" foes="0111" cont="0"/>
    </junction>
    <junction id="42" type="priority_stop" x="301.69" y="502.98" incLanes="-240_0 -240_1 43_0 43_1 :42_w1_0" intLanes=":42_0_0 :42_0_1 :42_2_0 :42_2_1 :42_c0_0" shape="302.86,508.85 293.94,498.59 291.69,500.46 290.82,501.04 289.90,501.50 288.73,501.96 287.14,502.52 291.60,515.37 294.22,514.44 296.16,513.68 297.69,512.91 299.12,511.96 300.75,510.67">
        <request index="0" response="00000" foes="10000" cont="0"/>
        <request index="1" response="00000" foes="10000" cont="0"/>
        <request index="2" response="00000" foes="10000" cont="0"/>
        <request index="3" response="00000" foes="10000" cont="0"/>
        <request index="4" response="01111" foes="01111" cont="0"/>
    </junction>
    <junction id="44" type="priority_stop" x="216.21" y="439.82" incLanes="45_0 45_1 45_2 -91_0 -91_1 -336_0 -336_1 :44_w1_0 :44_w2_0 :44_w0_0" intLanes=":44_8_0 :44_8_1 :44_2_0 :44_3_0 :44_3_1 :44_9_0 :44_6_0 :44_7_0 :44_c0_0 :44_c1_0 :44_c2_0" shape="208.44,453.47 225.23,452.67 224.76,449.00 223.94,446.31 223.02,444.11 222.25,441.92 221.88,439.25 222.16,435.62 211.89,433.96 210.65,435.43 209.25,436.28 207.34,437.21 204.91,438.21 201.97,439.29 206.46,452.13 207.52,451.98 207.90,452.13 208.18,452.43 208.36,452.87">
        <request index="0"  response="10000000000" foes="10100100000" cont="1"/>
        <request index="1"  response="10000000000" foes="10100100000" cont="1"/>
        <request index="2"  response="00000000000" foes="01111100000" cont="0"/>
        <request index="3"  response="00000000000" foes="01110000000" cont="0"/>
        <request index="4"  response="00000000000" foes="01110000000" cont="0"/>
        <request index="5"  response="10000000111" foes="11010000111" cont="1"/>
        <request index="6"  response="01000000100" foes="11000000100" cont="0"/>
        <request index="7"  response="00100111100" foes="10100111100" cont="0"/>
        <request index="8"  response="00000011111" foes="00010011111" cont="0"/>
        <request index="9"  response="00000111100" foes="00001111100" cont="0"/>
        <request index="10" response="00011000000" foes="00011100011" cont="0"/>
    </junction>
    <junction id="50" type="priority_stop" x="302.16" y="744.76" incLanes="-290_0 -290_1 51_0 51_1 51_2 697_0 697_1 :50_w1_0 :50_w2_0 :50_w0_0" intLanes=":50_0_0 :50_1_0 :50_7_0 :50_3_0 :50_3_1 :50_5_0 :50_8_0 :50_c0_0 :50_c1_0 :50_c2_0" shape="305.67,758.18 316.58,750.05 314.93,747.77 313.61,745.79 312.61,744.10 311.94,742.71 311.58,741.61 311.56,740.81 298.24,738.05 297.55,740.99 296.84,743.12 296.04,744.80 295.02,746.40 293.71,748.28 292.00,750.80 303.38,758.25 304.12,757.49 304.50,757.39 304.88,757.47 305.27,757.73">
        <request index="0" response="1000011000" foes="1010011000" cont="0"/>
        <request index="1" response="0101111000" foes="0111111000" cont="0"/>
        <request index="2" response="0010000000" foes="0110000000" cont="1"/>
        <request index="3" response="0000000000" foes="1101000011" cont="0"/>
        <request index="4" response="0000000000" foes="1101000011" cont="0"/>
        <request index="5" response="0000000000" foes="1100000010" cont="0"/>
        <request index="6" response="0010011000" foes="1010011010" cont="1"/>
        <request index="7" response="0000000011" foes="0001000111" cont="0"/>
        <request index="8" response="0000111100" foes="0000111110" cont="0"/>
        <request index="9" response="0001111000" foes="0001111001" cont="0"/>
    </junction>
    <junction id="523" type="dead_end" x="654.06" y="460.62" incLanes="524_0 524_1" intLanes="" shape="654.06,460.62 650.29,457.04 654.06,460.62"/>
    <junction id="54" type="traffic_light" x="394.51" y="676.21" incLanes="-176_0 -176_1 -176_2 -228_0 -228_1 -228_2 55_0 55_1 :54_w1_0 :54_w2_0 :54_w0_0" intLanes=":54_7_0 :54_7_1 :54_8_0 :54_9_0 :54_10_0 :54_11_0 :54_12_0 :54_c0_0 :54_c1_0 :54_c2_0" shape="389.16,687.05 402.12,682.90 402.00,682.02 402.08,681.62 402.26,681.25 402.53,680.92 402.89,680.62 393.32,666.81 391.70,667.76 391.00,668.02 390.37,668.15 389.82,668.14 389.33,668.00 383.50,680.29 385.96,681.91 386.98,682.96 387.85,684.16 388.58,685.53">
        <request index="0" response="1010000000" foes="1010010000" cont="1"/>
        <request index="1" response="1010010000" foes="1010010000" cont="1"/>
        <request index="2" response="0111010000" foes="0111010000" cont="1"/>
        <request index="3" response="0111000000" foes="0111000000" cont="1"/>
        <request index="4" response="1101000111" foes="1101000111" cont="1"/>
        <request index="5" response="1100000000" foes="1100000000" cont="1"/>
        <request index="6" response="1010011000" foes="1010011100" cont="1"/>
        <request index="7" response="0000000000" foes="0001001111" cont="0"/>
        <request index="8" response="0000000000" foes="0000111100" cont="0"/>
        <request index="9" response="0000000000" foes="0001110011" cont="0"/>
    </junction>
    <junction id="549" type="priority_stop" x="509.86" y="476.96" incLanes="550_0 550_1 550_2 -808_0 -808_1 -808_2 :549_w1_0" intLanes=":549_0_0 :549_2_0 :549_c0_0" shape="511.75,490.70 521.35,481.06 520.74,480.14 520.68,479.69 520.78,479.25 521.06,478.82 521.49,478.40 512.99,467.79 509.22,471.42 506.88,475.12 505.96,478.90 506.47,482.76 508.40,486.69">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="100" foes="100" cont="1"/>
        <request index="2" response="001" foes="011" cont="0"/>
    </junction>
    <junction id="57" type="dead_end" x="5.54" y="651.83" incLanes="58_0 58_1 58_2" intLanes="" shape="5.54,651.83 7.35,660.03 5.54,651.83"/>
    <junction id="581" type="priority_stop" x="684.06" y="583.34" incLanes="582_0 582_1 583_0 583_1 :581_w1_0" intLanes=":581_0_0 :581_0_1 :581_3_0 :581_c0_0" shape="679.12,575.94 675.47,585.68 676.43,586.27 676.70,586.67 676.82,587.13 676.80,587.66 676.64,588.25 689.35,593.07 690.30,589.36 690.18,585.99 689.00,582.96 686.77,580.28 683.47,577.94">
        <request index="0" response="0000" foes="1000" cont="0"/>
        <request index="1" response="0000" foes="1000" cont="0"/>
        <request index="2" response="1000" foes="1000" cont="1"/>
        <request index="3" response="0011" foes="0111" cont="0"/>
    </junction>
    <junction id="586" type="priority_stop" x="623.12" y="807.92" incLanes="-915_0 -915_1 587_0 587_1 -911_0 -911_1 :586_w1_0 :586_w2_0 :586_w0_0" intLanes=":586_0_0 :586_6_0 :586_2_0 :586_3_0 :586_7_0 :586_5_0 :586_c0_0 :586_c1_0 :586_c2_0" shape="622.13,814.70 629.97,807.87 629.33,806.50 629.19,805.54 629.16,804.40 629.25,803.08 629.46,801.58 619.21,799.85 618.80,800.91 618.47,801.24 618.04,801.44 617.52,801.51 616.91,801.45 614.98,811.67 617.96,812.13 619.03,812.36 619.99,812.77 620.98,813.51">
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
    <junction id="592" type="priority_stop" x="513.41" y="88.58" incLanes="593_0 593_1 -928_0 -928_1 -920_0 -920_1 -920_2 :592_w1_0 :592_w2_0 :592_w0_0" intLanes=":592_0_0 :592_6_0 :592_2_0 :592_3_0 :592_7_0 :592_5_0 :592_c0_0 :592_c1_0 :592_c2_0" shape="522.72,91.38 519.93,81.37 518.83,81.30 518.41,80.94 518.08,80.38 517.84,79.60 517.69,78.60 507.34,79.58 507.23,80.75 507.00,81.22 506.65,81.60 506.19,81.91 505.61,82.14 509.50,95.17">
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
    <junction id="594" type="priority_stop" x="734.30" y="123.43" incLanes="-934_0 -934_1 -930_0 -930_1 595_0 595_1 :594_w1_0 :594_w2_0 :594_w0_0" intLanes=":594_0_0 :594_1_0 :594_7_0 :594_3_0 :594_4_0 :594_4_1 :594_8_0 :594_c0_0 :594_c1_0 :594_c2_0" shape="729.82,135.54 743.39,134.73 743.53,133.70 743.77,133.42 744.11,133.29 744.56,133.32 745.12,133.49 750.29,120.91 747.03,119.89 744.46,119.59 742.26,119.62 740.10,119.56 737.65,119.02 734.60,117.59 727.78,129.36 728.77,130.49 729.15,131.41 729.45,132.55 729.68,133.93">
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
    <junction id="603" type="dead_end" x="69.14" y="553.27" incLanes="604_0 604_1" intLanes="" shape="69.14,553.27 74.04,555.02 69.14,553.27"/>
    <junction id="613" type="dead_end" x="0.00" y="447.95" incLanes="614_0 614_1 614_2" intLanes="" shape="-0.00,447.95 -2.88,455.84 -0.00,447.95"/>
    <junction id="665" type="priority_stop" x="118.75" y="353.33" incLanes="-942_0 -942_1 666_0 666_1 :665_w1_0" intLanes=":665_0_0 :665_0_1 :665_4_0 :665_4_1 :665_c0_0" shape="122.93,350.22 111.57,357.71 112.11,358.63 112.23,358.99 112.27,359.38 112.23,359.84 112.12,360.43 125.49,362.95 125.96,360.16 126.15,358.01 126.00,356.22 125.45,354.51 124.44,352.60">
        <request index="0" response="00000" foes="10000" cont="0"/>
        <request index="1" response="00000" foes="10000" cont="0"/>
        <request index="2" response="10000" foes="10000" cont="1"/>
        <request index="3" response="10000" foes="10000" cont="1"/>
        <request index="4" response="00011" foes="01111" cont="0"/>
    </junction>
    <junction id="677" type="dead_end" x="134.06" y="968.17" incLanes="678_0 678_1" intLanes="" shape="134.06,968.17 133.78,973.36 134.06,968.17"/>
    <junction id="681" type="dead_end" x="244.22" y="1056.63" incLanes="682_0 682_1 682_2" intLanes="" shape="244.22,1056.63 252.47,1055.04 244.22,1056.63"/>
    <junction id="683" type="dead_end" x="471.31" y="982.89" incLanes="684_0 684_1 684_2" intLanes="" shape="471.31,982.89 469.27,974.74 471.31,982.89"/>
    <junction id="687" type="dead_end" x="309.40" y="1064.28" incLanes="688_0 688_1" intLanes="" shape="309.40,1064.28 312.73,1068.28 309.40,1064.28"/>
    <junction id="695" type="dead_end" x="436.67" y="1109.20" incLanes="696_0 696_1" intLanes="" shape="436.67,1109.20 441.22,1106.69 436.67,1109.20"/>
    <junction id="8" type="traffic_light" x="220.52" y="531.12" incLanes="-43_0 -43_1 -43_2 -45_0 -45_1 -45_2 9_0 9_1 9_2 :8_w1_0 :8_w2_0 :8_w0_0" intLanes=":8_9_0 :8_9_1 :8_10_0 :8_11_0 :8_4_0 :8_4_1 :8_6_0 :8_6_1 :8_12_0 :8_c0_0 :8_c1_0 :8_c2_0" shape="234.88,535.03 230.43,522.18 229.37,522.32 228.99,522.17 228.71,521.88 228.53,521.43 228.44,520.84 211.66,521.63 211.83,524.72 211.95,527.02 211.97,528.91 211.84,530.80 211.51,533.06 210.93,536.09 227.39,539.45 228.40,538.09 229.47,537.36 230.90,536.61 232.71,535.84">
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
    <junction id="90" type="priority_stop" x="236.11" y="316.97" incLanes="-122_0 -122_1 -100_0 -100_1 91_0 91_1 :90_w1_0 :90_w2_0 :90_w0_0" intLanes=":90_0_0 :90_1_0 :90_7_0 :90_3_0 :90_4_0 :90_4_1 :90_8_0 :90_c0_0 :90_c1_0 :90_c2_0" shape="242.58,325.47 248.02,313.01 247.14,312.39 246.95,312.01 246.93,311.59 247.08,311.12 247.39,310.61 236.52,302.44 233.70,306.53 232.02,309.81 231.12,312.76 230.65,315.90 230.26,319.73 229.59,324.73 239.85,326.39 240.30,325.41 240.69,325.18 241.21,325.11 241.83,325.20">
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
    <junction id="914" type="dead_end" x="695.82" y="891.32" incLanes="915_0 915_1" intLanes="" shape="695.82,891.32 699.74,887.90 695.82,891.32"/>
    <junction id="927" type="dead_end" x="505.06" y="0.00" incLanes="928_0 928_1" intLanes="" shape="505.06,-0.00 499.88,0.49 505.06,-0.00"/>
    <junction id="929" type="dead_end" x="836.13" y="165.21" incLanes="930_0 930_1 930_2" intLanes="" shape="836.13,165.21 839.32,157.44 836.13,165.21"/>
    <junction id="933" type="priority_stop" x="740.02" y="218.61" incLanes="934_0 934_1 934_2 936_0 936_1 :933_w1_0" intLanes=":933_0_0 :933_1_0 :933_c0_0" shape="748.10,212.98 734.52,213.80 734.42,214.70 734.25,215.07 733.99,215.40 733.65,215.67 733.24,215.90 737.40,225.43 740.79,223.73 743.54,221.88 745.65,219.88 747.11,217.73 747.93,215.43">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="100" foes="100" cont="0"/>
        <request index="2" response="001" foes="011" cont="0"/>
    </junction>
    <junction id="941" type="dead_end" x="75.29" y="287.47" incLanes="942_0 942_1 942_2" intLanes="" shape="75.29,287.47 68.28,292.10 75.29,287.47"/>
    <junction id="99" type="priority_stop" x="285.23" y="251.58" incLanes="-307_0 -307_1 100_0 100_1 100_2 :99_w1_0" intLanes=":99_0_0 :99_1_0 :99_1_1 :99_c0_0" shape="288.38,256.04 284.30,243.07 281.33,244.13 280.35,244.69 279.50,245.42 278.61,246.45 277.51,247.87">
        <request index="0" response="0000" foes="1000" cont="0"/>
        <request index="1" response="0000" foes="1000" cont="0"/>
        <request index="2" response="0000" foes="1000" cont="0"/>
        <request index="3" response="0111" foes="0111" cont="0"/>
    </junction>

    <junction id=":1_14_0" type="internal" x="190.21" y="648.83" incLanes=":1_0_0" intLanes=":1_5_0 :1_9_0 :1_c0_0 :1_c3_0"/>
    <junction id=":1_15_0" type="internal" x="197.28" y="652.99" incLanes=":1_3_0 -9_1" intLanes=":1_5_0 :1_6_0 :1_7_0 :1_8_0 :1_11_0 :1_11_1 :1_13_0 :1_c0_0 :1_c1_0"/>
    <junction id=":1_16_0" type="internal" x="201.88" y="654.14" incLanes=":1_4_0" intLanes=":1_8_0 :1_13_0 :1_c0_0 :1_c1_0"/>
    <junction id=":1_17_0" type="internal" x="204.37" y="648.29" incLanes=":1_6_0 -35_1" intLanes=":1_1_0 :1_1_1 :1_3_0 :1_8_0 :1_9_0 :1_10_0 :1_11_0 :1_11_1 :1_c1_0 :1_c2_0"/>
    <junction id=":1_18_0" type="internal" x="205.20" y="641.36" incLanes=":1_7_0" intLanes=":1_3_0 :1_11_0 :1_11_1 :1_c1_0 :1_c2_0"/>
    <junction id=":1_19_0" type="internal" x="199.21" y="640.51" incLanes=":1_9_0 -3_1" intLanes=":1_0_0 :1_1_0 :1_1_1 :1_5_0 :1_6_0 :1_11_0 :1_11_1 :1_13_0 :1_c2_0 :1_c3_0"/>
    <junction id=":1_20_0" type="internal" x="193.49" y="638.17" incLanes=":1_10_0" intLanes=":1_1_0 :1_1_1 :1_6_0 :1_c2_0 :1_c3_0"/>
    <junction id=":1_21_0" type="internal" x="192.50" y="646.45" incLanes=":1_13_0 -11_1" intLanes=":1_1_0 :1_1_1 :1_3_0 :1_4_0 :1_5_0 :1_8_0 :1_9_0 :1_c0_0 :1_c3_0"/>
    <junction id=":10_7_0" type="internal" x="327.52" y="652.22" incLanes=":10_0_0" intLanes=":10_c0_0 :10_c2_0"/>
    <junction id=":10_8_0" type="internal" x="318.48" y="641.94" incLanes=":10_4_0 -55_1 -55_2" intLanes=":10_1_0 :10_1_1 :10_6_0 :10_c1_0 :10_c2_0"/>
    <junction id=":10_9_0" type="internal" x="318.17" y="648.89" incLanes=":10_5_0" intLanes=":10_1_0 :10_1_1 :10_c1_0 :10_c2_0"/>
    <junction id=":10_10_0" type="internal" x="331.66" y="645.28" incLanes=":10_6_0" intLanes=":10_1_0 :10_1_1 :10_3_0 :10_4_0 :10_c0_0 :10_c2_0"/>
    <junction id=":121_7_0" type="internal" x="359.42" y="371.91" incLanes=":121_2_0" intLanes=":121_6_0 :121_c0_0 :121_c1_0"/>
    <junction id=":121_8_0" type="internal" x="354.48" y="367.28" incLanes=":121_6_0 -150_1" intLanes=":121_1_0 :121_2_0 :121_3_0 :121_c0_0 :121_c2_0"/>
    <junction id=":149_6_0" type="internal" x="461.20" y="352.83" incLanes=":149_0_0" intLanes=":149_3_0 :149_c0_0 :149_c2_0"/>
    <junction id=":149_7_0" type="internal" x="467.29" y="344.47" incLanes=":149_1_0" intLanes=":149_3_0 :149_4_0 :149_5_0 :149_c0_0 :149_c1_0"/>
    <junction id=":149_8_0" type="internal" x="468.10" y="352.86" incLanes=":149_2_0" intLanes=":149_5_0 :149_c0_0 :149_c1_0"/>
    <junction id=":149_9_0" type="internal" x="459.88" y="348.68" incLanes=":149_5_0 -171_1 -171_2" intLanes=":149_1_0 :149_2_0 :149_3_0 :149_c0_0 :149_c2_0"/>
    <junction id=":162_8_0" type="internal" x="486.39" y="472.46" incLanes=":162_3_0" intLanes=":162_7_0 :162_c0_0 :162_c1_0"/>
    <junction id=":170_13_0" type="internal" x="554.74" y="282.59" incLanes=":170_0_0" intLanes=":170_4_0 :170_4_1 :170_9_0 :170_c0_0 :170_c3_0"/>
    <junction id=":170_14_0" type="internal" x="557.26" y="281.08" incLanes=":170_2_0 -190_1" intLanes=":170_4_0 :170_4_1 :170_6_0 :170_7_0 :170_8_0 :170_11_0 :170_12_0 :170_c0_0 :170_c1_0"/>
    <junction id=":170_15_0" type="internal" x="563.19" y="271.53" incLanes=":170_7_0" intLanes=":170_2_0 :170_11_0 :170_c1_0 :170_c2_0"/>
    <junction id=":170_16_0" type="internal" x="553.74" y="271.41" incLanes=":170_9_0 -192_1" intLanes=":170_0_0 :170_1_0 :170_4_0 :170_4_1 :170_6_0 :170_11_0 :170_12_0 :170_c2_0 :170_c3_0"/>
    <junction id=":175_14_0" type="internal" x="427.75" y="805.60" incLanes=":175_0_0" intLanes=":175_5_0 :175_10_0 :175_c0_0 :175_c3_0"/>
    <junction id=":175_15_0" type="internal" x="439.21" y="810.93" incLanes=":175_3_0 176_1" intLanes=":175_5_0 :175_6_0 :175_7_0 :175_8_0 :175_8_1 :175_12_0 :175_13_0 :175_c0_0 :175_c1_0"/>
    <junction id=":175_16_0" type="internal" x="445.74" y="808.86" incLanes=":175_4_0" intLanes=":175_8_0 :175_8_1 :175_13_0 :175_c0_0 :175_c1_0"/>
    <junction id=":175_17_0" type="internal" x="440.51" y="801.43" incLanes=":175_6_0 -221_1" intLanes=":175_1_0 :175_1_1 :175_3_0 :175_8_0 :175_8_1 :175_10_0 :175_11_0 :175_12_0 :175_c1_0 :175_c2_0"/>
    <junction id=":175_18_0" type="internal" x="446.11" y="799.06" incLanes=":175_7_0" intLanes=":175_3_0 :175_12_0 :175_c1_0 :175_c2_0"/>
    <junction id=":175_19_0" type="internal" x="433.50" y="794.60" incLanes=":175_10_0 -227_1" intLanes=":175_0_0 :175_1_0 :175_1_1 :175_5_0 :175_6_0 :175_12_0 :175_13_0 :175_c2_0 :175_c3_0"/>
    <junction id=":175_20_0" type="internal" x="426.72" y="796.63" incLanes=":175_11_0" intLanes=":175_1_0 :175_1_1 :175_6_0 :175_c2_0 :175_c3_0"/>
    <junction id=":175_21_0" type="internal" x="429.50" y="802.52" incLanes=":175_13_0 -205_1" intLanes=":175_1_0 :175_1_1 :175_3_0 :175_4_0 :175_5_0 :175_8_0 :175_8_1 :175_10_0 :175_c0_0 :175_c3_0"/>
    <junction id=":183_14_0" type="internal" x="479.50" y="623.34" incLanes=":183_0_0" intLanes=":183_4_0 :183_4_1 :183_10_0 :183_c0_0 :183_c3_0"/>
    <junction id=":183_15_0" type="internal" x="486.79" y="617.92" incLanes=":183_2_0 -270_1 -270_2" intLanes=":183_4_0 :183_4_1 :183_6_0 :183_7_0 :183_8_0 :183_8_1 :183_12_0 :183_13_0 :183_c0_0 :183_c1_0"/>
    <junction id=":183_16_0" type="internal" x="490.31" y="611.79" incLanes=":183_3_0" intLanes=":183_8_0 :183_8_1 :183_13_0 :183_c0_0 :183_c1_0"/>
    <junction id=":183_17_0" type="internal" x="479.14" y="622.81" incLanes=":183_4_0" intLanes=":183_0_0 :183_1_0 :183_2_0 :183_8_0 :183_8_1 :183_10_0 :183_13_0 :183_c1_0 :183_c3_0"/>
    <junction id=":183_17_1" type="internal" x="477.31" y="620.17" incLanes=":183_4_1" intLanes=":183_0_0 :183_1_0 :183_2_0 :183_8_0 :183_8_1 :183_10_0 :183_13_0 :183_c1_0 :183_c3_0"/>
    <junction id=":183_18_0" type="internal" x="481.49" y="610.97" incLanes=":183_6_0 228_1" intLanes=":183_1_0 :183_2_0 :183_8_0 :183_8_1 :183_10_0 :183_11_0 :183_12_0 :183_c1_0 :183_c2_0"/>
    <junction id=":183_19_0" type="internal" x="480.66" y="604.70" incLanes=":183_7_0" intLanes=":183_2_0 :183_12_0 :183_c1_0 :183_c2_0"/>
    <junction id=":183_20_0" type="internal" x="476.60" y="610.09" incLanes=":183_10_0 -248_1" intLanes=":183_0_0 :183_1_0 :183_4_0 :183_4_1 :183_6_0 :183_12_0 :183_13_0 :183_c2_0 :183_c3_0"/>
    <junction id=":183_21_0" type="internal" x="473.24" y="612.25" incLanes=":183_11_0" intLanes=":183_1_0 :183_6_0 :183_c2_0 :183_c3_0"/>
    <junction id=":183_22_0" type="internal" x="481.46" y="604.75" incLanes=":183_12_0" intLanes=":183_1_0 :183_2_0 :183_6_0 :183_7_0 :183_8_0 :183_8_1 :183_10_0 :183_c1_0 :183_c3_0"/>
    <junction id=":183_23_0" type="internal" x="475.35" y="618.59" incLanes=":183_13_0 184_1 184_2" intLanes=":183_1_0 :183_2_0 :183_3_0 :183_4_0 :183_4_1 :183_8_0 :183_8_1 :183_10_0 :183_c0_0 :183_c3_0"/>
    <junction id=":189_13_0" type="internal" x="495.59" y="210.14" incLanes=":189_0_0" intLanes=":189_4_0 :189_8_0 :189_c0_0 :189_c3_0"/>
    <junction id=":189_14_0" type="internal" x="505.44" y="211.30" incLanes=":189_2_0 -274_1" intLanes=":189_4_0 :189_5_0 :189_6_0 :189_7_0 :189_10_0 :189_10_1 :189_12_0 :189_c0_0 :189_c1_0"/>
    <junction id=":189_15_0" type="internal" x="509.78" y="211.76" incLanes=":189_3_0" intLanes=":189_7_0 :189_12_0 :189_c0_0 :189_c1_0"/>
    <junction id=":189_16_0" type="internal" x="508.00" y="205.72" incLanes=":189_5_0 -278_1 -278_2" intLanes=":189_1_0 :189_2_0 :189_7_0 :189_8_0 :189_9_0 :189_10_0 :189_10_1 :189_c1_0 :189_c2_0"/>
    <junction id=":189_17_0" type="internal" x="505.30" y="198.76" incLanes=":189_6_0" intLanes=":189_2_0 :189_10_0 :189_10_1 :189_c1_0 :189_c2_0"/>
    <junction id=":189_18_0" type="internal" x="499.25" y="199.83" incLanes=":189_8_0 190_1" intLanes=":189_0_0 :189_1_0 :189_4_0 :189_5_0 :189_10_0 :189_10_1 :189_12_0 :189_c2_0 :189_c3_0"/>
    <junction id=":189_19_0" type="internal" x="495.36" y="200.42" incLanes=":189_9_0" intLanes=":189_1_0 :189_5_0 :189_c2_0 :189_c3_0"/>
    <junction id=":189_20_0" type="internal" x="498.41" y="207.33" incLanes=":189_12_0 -284_1" intLanes=":189_1_0 :189_2_0 :189_3_0 :189_4_0 :189_7_0 :189_8_0 :189_c0_0 :189_c3_0"/>
    <junction id=":199_6_0" type="internal" x="643.22" y="261.81" incLanes=":199_1_0 200_1" intLanes=":199_3_0 :199_5_0 :199_c0_0 :199_c1_0"/>
    <junction id=":199_7_0" type="internal" x="632.45" y="259.86" incLanes=":199_4_0" intLanes=":199_c1_0 :199_c2_0"/>
    <junction id=":2_7_0" type="internal" x="215.43" y="743.09" incLanes=":2_2_0 -41_1 -41_2" intLanes=":2_4_0 :2_5_0 :2_6_0 :2_c0_0 :2_c1_0"/>
    <junction id=":2_8_0" type="internal" x="207.13" y="749.95" incLanes=":2_5_0" intLanes=":2_2_0 :2_c1_0 :2_c2_0"/>
    <junction id=":204_7_0" type="internal" x="550.71" y="795.22" incLanes=":204_2_0 205_1" intLanes=":204_4_0 :204_6_0 :204_c0_0 :204_c1_0"/>
    <junction id=":204_8_0" type="internal" x="539.44" y="788.13" incLanes=":204_5_0" intLanes=":204_c1_0 :204_c2_0"/>
    <junction id=":220_7_0" type="internal" x="360.72" y="817.88" incLanes=":220_0_0" intLanes=":220_c0_0 :220_c2_0"/>
    <junction id=":220_8_0" type="internal" x="351.96" y="813.50" incLanes=":220_1_0" intLanes=":220_3_0 :220_4_0 :220_5_0 :220_5_1 :220_c0_0 :220_c1_0"/>
    <junction id=":220_9_0" type="internal" x="358.43" y="809.83" incLanes=":220_2_0" intLanes=":220_5_0 :220_5_1 :220_c0_0 :220_c1_0"/>
    <junction id=":220_10_0" type="internal" x="355.48" y="815.24" incLanes=":220_3_0" intLanes=":220_1_0 :220_5_0 :220_5_1 :220_c1_0 :220_c2_0"/>
    <junction id=":220_11_0" type="internal" x="350.38" y="814.68" incLanes=":220_4_0" intLanes=":220_1_0 :220_c1_0 :220_c2_0"/>
    <junction id=":220_12_0" type="internal" x="358.65" y="811.04" incLanes=":220_5_0" intLanes=":220_1_0 :220_2_0 :220_3_0 :220_c0_0 :220_c2_0"/>
    <junction id=":220_12_1" type="internal" x="359.17" y="814.16" incLanes=":220_5_1" intLanes=":220_1_0 :220_2_0 :220_3_0 :220_c0_0 :220_c2_0"/>
    <junction id=":247_12_0" type="internal" x="578.27" y="671.93" incLanes=":247_0_0" intLanes=":247_4_0 :247_8_0 :247_c0_0 :247_c3_0"/>
    <junction id=":247_13_0" type="internal" x="579.69" y="669.32" incLanes=":247_2_0 248_1" intLanes=":247_4_0 :247_5_0 :247_6_0 :247_7_0 :247_10_0 :247_11_0 :247_c0_0 :247_c1_0"/>
    <junction id=":247_14_0" type="internal" x="582.40" y="665.21" incLanes=":247_3_0" intLanes=":247_7_0 :247_11_0 :247_c0_0 :247_c1_0"/>
    <junction id=":247_15_0" type="internal" x="576.32" y="660.93" incLanes=":247_5_0 -309_1" intLanes=":247_1_0 :247_2_0 :247_7_0 :247_8_0 :247_9_0 :247_10_0 :247_c1_0 :247_c2_0"/>
    <junction id=":247_16_0" type="internal" x="573.63" y="656.84" incLanes=":247_6_0" intLanes=":247_2_0 :247_10_0 :247_c1_0 :247_c2_0"/>
    <junction id=":247_17_0" type="internal" x="571.32" y="663.61" incLanes=":247_8_0 -323_1" intLanes=":247_0_0 :247_1_0 :247_4_0 :247_5_0 :247_10_0 :247_11_0 :247_c2_0 :247_c3_0"/>
    <junction id=":247_18_0" type="internal" x="567.51" y="665.04" incLanes=":247_9_0" intLanes=":247_1_0 :247_5_0 :247_c2_0 :247_c3_0"/>
    <junction id=":247_19_0" type="internal" x="574.57" y="670.61" incLanes=":247_11_0 -311_1" intLanes=":247_1_0 :247_2_0 :247_3_0 :247_4_0 :247_7_0 :247_8_0 :247_c0_0 :247_c3_0"/>
    <junction id=":273_4_0" type="internal" x="451.03" y="111.26" incLanes=":273_2_0" intLanes=":273_c0_0"/>
    <junction id=":273_4_1" type="internal" x="448.50" y="112.81" incLanes=":273_2_1" intLanes=":273_c0_0"/>
    <junction id=":283_8_0" type="internal" x="605.39" y="171.06" incLanes=":283_0_0" intLanes=":283_c0_0 :283_c2_0"/>
    <junction id=":283_9_0" type="internal" x="611.23" y="159.24" incLanes=":283_4_0 286_1 286_2" intLanes=":283_1_0 :283_1_1 :283_7_0 :283_c1_0 :283_c2_0"/>
    <junction id=":283_10_0" type="internal" x="603.63" y="158.97" incLanes=":283_5_0" intLanes=":283_1_0 :283_1_1 :283_c1_0 :283_c2_0"/>
    <junction id=":283_10_1" type="internal" x="607.37" y="159.41" incLanes=":283_5_1" intLanes=":283_1_0 :283_1_1 :283_c1_0 :283_c2_0"/>
    <junction id=":283_11_0" type="internal" x="612.89" y="169.37" incLanes=":283_7_0" intLanes=":283_1_0 :283_1_1 :283_3_0 :283_4_0 :283_c0_0 :283_c2_0"/>
    <junction id=":297_15_0" type="internal" x="307.72" y="914.90" incLanes=":297_0_0" intLanes=":297_5_0 :297_5_1 :297_10_0 :297_c0_0 :297_c3_0"/>
    <junction id=":297_16_0" type="internal" x="313.54" y="908.78" incLanes=":297_3_0 -412_1" intLanes=":297_5_0 :297_5_1 :297_7_0 :297_8_0 :297_9_0 :297_12_0 :297_12_1 :297_14_0 :297_c0_0 :297_c1_0"/>
    <junction id=":297_17_0" type="internal" x="317.77" y="909.30" incLanes=":297_4_0" intLanes=":297_9_0 :297_14_0 :297_c0_0 :297_c1_0"/>
    <junction id=":297_18_0" type="internal" x="314.55" y="900.44" incLanes=":297_7_0 -346_1" intLanes=":297_1_0 :297_1_1 :297_3_0 :297_9_0 :297_10_0 :297_11_0 :297_12_0 :297_12_1 :297_c1_0 :297_c2_0"/>
    <junction id=":297_19_0" type="internal" x="308.84" y="896.14" incLanes=":297_8_0" intLanes=":297_3_0 :297_12_0 :297_12_1 :297_c1_0 :297_c2_0"/>
    <junction id=":297_20_0" type="internal" x="306.23" y="901.13" incLanes=":297_10_0 -354_1 -354_2" intLanes=":297_0_0 :297_1_0 :297_1_1 :297_5_0 :297_5_1 :297_7_0 :297_12_0 :297_12_1 :297_14_0 :297_c2_0 :297_c3_0"/>
    <junction id=":297_21_0" type="internal" x="302.38" y="906.68" incLanes=":297_11_0" intLanes=":297_1_0 :297_1_1 :297_7_0 :297_c2_0 :297_c3_0"/>
    <junction id=":297_22_0" type="internal" x="305.02" y="908.97" incLanes=":297_14_0 298_1 298_2" intLanes=":297_1_0 :297_1_1 :297_3_0 :297_4_0 :297_5_0 :297_5_1 :297_9_0 :297_10_0 :297_c0_0 :297_c3_0"/>
    <junction id=":310_13_0" type="internal" x="582.01" y="549.59" incLanes=":310_3_0" intLanes=":310_7_0 :310_7_1 :310_12_0 :310_c0_0 :310_c1_0"/>
    <junction id=":310_14_0" type="internal" x="582.66" y="546.42" incLanes=":310_5_0 -550_1" intLanes=":310_1_0 :310_2_0 :310_7_0 :310_7_1 :310_9_0 :310_10_0 :310_11_0 :310_c1_0 :310_c2_0"/>
    <junction id=":310_15_0" type="internal" x="578.54" y="537.18" incLanes=":310_10_0" intLanes=":310_1_0 :310_5_0 :310_c2_0 :310_c3_0"/>
    <junction id=":310_16_0" type="internal" x="574.47" y="539.76" incLanes=":310_12_0 -582_1" intLanes=":310_1_0 :310_2_0 :310_3_0 :310_4_0 :310_7_0 :310_7_1 :310_9_0 :310_c0_0 :310_c3_0"/>
    <junction id=":322_6_0" type="internal" x="644.54" y="690.26" incLanes=":322_1_0 -587_1" intLanes=":322_3_0 :322_4_0 :322_5_0 :322_c0_0 :322_c1_0"/>
    <junction id=":322_7_0" type="internal" x="638.58" y="694.11" incLanes=":322_4_0" intLanes=":322_1_0 :322_c1_0 :322_c2_0"/>
    <junction id=":328_6_0" type="internal" x="623.58" y="67.99" incLanes=":328_0_0" intLanes=":328_3_0 :328_c0_0 :328_c2_0"/>
    <junction id=":328_7_0" type="internal" x="613.65" y="62.65" incLanes=":328_1_0" intLanes=":328_3_0 :328_4_0 :328_5_0 :328_c0_0 :328_c1_0"/>
    <junction id=":328_8_0" type="internal" x="628.91" y="60.98" incLanes=":328_2_0" intLanes=":328_5_0 :328_c0_0 :328_c1_0"/>
    <junction id=":328_9_0" type="internal" x="615.81" y="59.67" incLanes=":328_3_0 -595_1 -595_2" intLanes=":328_0_0 :328_1_0 :328_5_0 :328_c1_0 :328_c2_0"/>
    <junction id=":328_10_0" type="internal" x="614.00" y="63.90" incLanes=":328_4_0" intLanes=":328_1_0 :328_c1_0 :328_c2_0"/>
    <junction id=":328_11_0" type="internal" x="628.80" y="61.17" incLanes=":328_5_0" intLanes=":328_1_0 :328_2_0 :328_3_0 :328_c0_0 :328_c2_0"/>
    <junction id=":335_13_0" type="internal" x="95.19" y="489.42" incLanes=":335_0_0" intLanes=":335_5_0 :335_9_0 :335_c0_0 :335_c3_0"/>
    <junction id=":335_14_0" type="internal" x="100.84" y="480.40" incLanes=":335_3_0 -614_1" intLanes=":335_5_0 :335_6_0 :335_7_0 :335_8_0 :335_11_0 :335_12_0 :335_c0_0 :335_c1_0"/>
    <junction id=":335_15_0" type="internal" x="103.73" y="476.49" incLanes=":335_4_0" intLanes=":335_8_0 :335_12_0 :335_c0_0 :335_c1_0"/>
    <junction id=":335_16_0" type="internal" x="96.62" y="476.19" incLanes=":335_6_0 -604_1" intLanes=":335_1_0 :335_1_1 :335_3_0 :335_8_0 :335_9_0 :335_10_0 :335_11_0 :335_c1_0 :335_c2_0"/>
    <junction id=":335_17_0" type="internal" x="93.81" y="473.29" incLanes=":335_7_0" intLanes=":335_3_0 :335_11_0 :335_c1_0 :335_c2_0"/>
    <junction id=":335_18_0" type="internal" x="89.58" y="479.46" incLanes=":335_9_0 336_1 336_2" intLanes=":335_0_0 :335_1_0 :335_1_1 :335_5_0 :335_6_0 :335_11_0 :335_12_0 :335_c2_0 :335_c3_0"/>
    <junction id=":335_19_0" type="internal" x="88.19" y="486.05" incLanes=":335_10_0" intLanes=":335_1_0 :335_1_1 :335_6_0 :335_c2_0 :335_c3_0"/>
    <junction id=":335_20_0" type="internal" x="92.65" y="486.06" incLanes=":335_12_0 -666_1" intLanes=":335_1_0 :335_1_1 :335_3_0 :335_4_0 :335_5_0 :335_8_0 :335_9_0 :335_c0_0 :335_c3_0"/>
    <junction id=":34_8_0" type="internal" x="91.23" y="639.04" incLanes=":34_5_0" intLanes=":34_1_0 :34_1_1 :34_c1_0 :34_c2_0"/>
    <junction id=":34_8_1" type="internal" x="90.41" y="635.32" incLanes=":34_5_1" intLanes=":34_1_0 :34_1_1 :34_c1_0 :34_c2_0"/>
    <junction id=":345_13_0" type="internal" x="221.13" y="975.48" incLanes=":345_0_0" intLanes=":345_4_0 :345_9_0 :345_c0_0 :345_c3_0"/>
    <junction id=":345_14_0" type="internal" x="227.80" y="976.63" incLanes=":345_2_0 518_1" intLanes=":345_4_0 :345_5_0 :345_6_0 :345_7_0 :345_7_1 :345_11_0 :345_12_0 :345_c0_0 :345_c1_0"/>
    <junction id=":345_15_0" type="internal" x="235.02" y="975.03" incLanes=":345_3_0" intLanes=":345_7_0 :345_7_1 :345_12_0 :345_c0_0 :345_c1_0"/>
    <junction id=":345_16_0" type="internal" x="231.87" y="970.81" incLanes=":345_5_0 -678_1" intLanes=":345_1_0 :345_2_0 :345_7_0 :345_7_1 :345_9_0 :345_10_0 :345_11_0 :345_c1_0 :345_c2_0"/>
    <junction id=":345_17_0" type="internal" x="230.22" y="967.02" incLanes=":345_6_0" intLanes=":345_2_0 :345_11_0 :345_c1_0 :345_c2_0"/>
    <junction id=":345_18_0" type="internal" x="226.56" y="968.15" incLanes=":345_9_0 -682_1" intLanes=":345_0_0 :345_1_0 :345_4_0 :345_5_0 :345_11_0 :345_12_0 :345_c2_0 :345_c3_0"/>
    <junction id=":345_19_0" type="internal" x="222.72" y="965.52" incLanes=":345_10_0" intLanes=":345_1_0 :345_5_0 :345_c2_0 :345_c3_0"/>
    <junction id=":345_20_0" type="internal" x="224.19" y="972.48" incLanes=":345_12_0 346_1" intLanes=":345_1_0 :345_2_0 :345_3_0 :345_4_0 :345_7_0 :345_7_1 :345_9_0 :345_c0_0 :345_c3_0"/>
    <junction id=":353_14_0" type="internal" x="376.85" y="1011.71" incLanes=":353_0_0" intLanes=":353_5_0 :353_9_0 :353_c0_0 :353_c3_0"/>
    <junction id=":353_15_0" type="internal" x="381.82" y="1011.66" incLanes=":353_3_0 354_1" intLanes=":353_5_0 :353_6_0 :353_7_0 :353_8_0 :353_11_0 :353_11_1 :353_13_0 :353_c0_0 :353_c1_0"/>
    <junction id=":353_16_0" type="internal" x="385.98" y="1011.50" incLanes=":353_4_0" intLanes=":353_8_0 :353_13_0 :353_c0_0 :353_c1_0"/>
    <junction id=":353_17_0" type="internal" x="384.42" y="1005.62" incLanes=":353_6_0 -688_1" intLanes=":353_1_0 :353_1_1 :353_3_0 :353_8_0 :353_9_0 :353_10_0 :353_11_0 :353_11_1 :353_c1_0 :353_c2_0"/>
    <junction id=":353_18_0" type="internal" x="383.84" y="999.54" incLanes=":353_7_0" intLanes=":353_3_0 :353_11_0 :353_11_1 :353_c1_0 :353_c2_0"/>
    <junction id=":353_19_0" type="internal" x="377.91" y="1001.65" incLanes=":353_9_0 -696_1" intLanes=":353_0_0 :353_1_0 :353_1_1 :353_5_0 :353_6_0 :353_11_0 :353_11_1 :353_13_0 :353_c2_0 :353_c3_0"/>
    <junction id=":353_20_0" type="internal" x="372.39" y="1004.58" incLanes=":353_10_0" intLanes=":353_1_0 :353_1_1 :353_6_0 :353_c2_0 :353_c3_0"/>
    <junction id=":353_21_0" type="internal" x="375.80" y="1008.35" incLanes=":353_13_0 -684_1" intLanes=":353_1_0 :353_1_1 :353_3_0 :353_4_0 :353_5_0 :353_8_0 :353_9_0 :353_c0_0 :353_c3_0"/>
    <junction id=":36_3_0" type="internal" x="92.96" y="738.24" incLanes=":36_2_0" intLanes=":36_c0_0"/>
    <junction id=":411_3_0" type="internal" x="235.74" y="858.49" incLanes=":411_1_0" intLanes=":411_c0_0"/>
    <junction id=":411_3_1" type="internal" x="233.94" y="861.95" incLanes=":411_1_1" intLanes=":411_c0_0"/>
    <junction id=":44_8_0" type="internal" x="209.44" y="448.54" incLanes=":44_0_0" intLanes=":44_5_0 :44_c0_0 :44_c2_0"/>
    <junction id=":44_8_1" type="internal" x="208.18" y="444.93" incLanes=":44_0_1" intLanes=":44_5_0 :44_c0_0 :44_c2_0"/>
    <junction id=":44_9_0" type="internal" x="217.54" y="437.49" incLanes=":44_5_0 45_1 45_2" intLanes=":44_0_0 :44_0_1 :44_2_0 :44_7_0 :44_c1_0 :44_c2_0"/>
    <junction id=":50_7_0" type="internal" x="311.41" y="748.91" incLanes=":50_2_0" intLanes=":50_c0_0 :50_c1_0"/>
    <junction id=":50_8_0" type="internal" x="298.25" y="749.26" incLanes=":50_6_0 51_1 51_2" intLanes=":50_1_0 :50_3_0 :50_3_1 :50_c0_0 :50_c2_0"/>
    <junction id=":54_7_0" type="internal" x="388.38" y="679.33" incLanes=":54_0_0" intLanes=":54_4_0 :54_c0_0 :54_c2_0"/>
    <junction id=":54_7_1" type="internal" x="389.82" y="676.30" incLanes=":54_0_1" intLanes=":54_4_0 :54_c0_0 :54_c2_0"/>
    <junction id=":54_8_0" type="internal" x="394.65" y="680.84" incLanes=":54_2_0 55_1" intLanes=":54_4_0 :54_6_0 :54_c0_0 :54_c1_0"/>
    <junction id=":54_9_0" type="internal" x="399.00" y="679.70" incLanes=":54_3_0" intLanes=":54_6_0 :54_c0_0 :54_c1_0"/>
    <junction id=":54_10_0" type="internal" x="390.15" y="675.61" incLanes=":54_4_0" intLanes=":54_0_0 :54_0_1 :54_2_0 :54_6_0 :54_c1_0 :54_c2_0"/>
    <junction id=":54_11_0" type="internal" x="391.71" y="671.51" incLanes=":54_5_0" intLanes=":54_c1_0 :54_c2_0"/>
    <junction id=":54_12_0" type="internal" x="397.12" y="680.30" incLanes=":54_6_0" intLanes=":54_2_0 :54_3_0 :54_4_0 :54_c0_0 :54_c2_0"/>
    <junction id=":549_2_0" type="internal" x="516.87" y="479.89" incLanes=":549_1_0" intLanes=":549_c0_0"/>
    <junction id=":581_3_0" type="internal" x="680.03" y="584.91" incLanes=":581_2_0" intLanes=":581_c0_0"/>
    <junction id=":586_6_0" type="internal" x="623.35" y="809.85" incLanes=":586_1_0 -911_1" intLanes=":586_3_0 :586_4_0 :586_5_0 :586_c0_0 :586_c1_0"/>
    <junction id=":586_7_0" type="internal" x="620.83" y="804.18" incLanes=":586_4_0" intLanes=":586_1_0 :586_c1_0 :586_c2_0"/>
    <junction id=":592_6_0" type="internal" x="517.62" y="88.37" incLanes=":592_1_0 -920_1 -920_2" intLanes=":592_3_0 :592_4_0 :592_5_0 :592_c0_0 :592_c1_0"/>
    <junction id=":592_7_0" type="internal" x="510.08" y="83.30" incLanes=":592_4_0" intLanes=":592_1_0 :592_c1_0 :592_c2_0"/>
    <junction id=":594_7_0" type="internal" x="740.60" y="130.89" incLanes=":594_2_0" intLanes=":594_c0_0 :594_c1_0"/>
    <junction id=":594_8_0" type="internal" x="734.18" y="122.27" incLanes=":594_6_0 -930_1" intLanes=":594_1_0 :594_3_0 :594_c0_0 :594_c2_0"/>
    <junction id=":665_4_0" type="internal" x="115.89" y="359.65" incLanes=":665_2_0" intLanes=":665_c0_0"/>
    <junction id=":665_4_1" type="internal" x="116.00" y="359.58" incLanes=":665_2_1" intLanes=":665_c0_0"/>
    <junction id=":8_9_0" type="internal" x="226.50" y="535.18" incLanes=":8_0_0" intLanes=":8_4_0 :8_4_1 :8_c0_0 :8_c2_0"/>
    <junction id=":8_9_1" type="internal" x="222.79" y="534.43" incLanes=":8_0_1" intLanes=":8_4_0 :8_4_1 :8_c0_0 :8_c2_0"/>
    <junction id=":8_10_0" type="internal" x="219.33" y="525.27" incLanes=":8_2_0" intLanes=":8_4_0 :8_4_1 :8_6_0 :8_6_1 :8_8_0 :8_c0_0 :8_c1_0"/>
    <junction id=":8_11_0" type="internal" x="227.44" y="525.76" incLanes=":8_3_0" intLanes=":8_8_0 :8_c0_0 :8_c1_0"/>
    <junction id=":8_12_0" type="internal" x="218.93" y="534.17" incLanes=":8_8_0 -45_1 -45_2" intLanes=":8_2_0 :8_3_0 :8_4_0 :8_4_1 :8_c0_0 :8_c2_0"/>
    <junction id=":90_7_0" type="internal" x="243.41" y="313.58" incLanes=":90_2_0" intLanes=":90_c0_0 :90_c1_0"/>
    <junction id=":90_8_0" type="internal" x="234.64" y="320.84" incLanes=":90_6_0 -100_1" intLanes=":90_1_0 :90_3_0 :90_c0_0 :90_c2_0"/>

    <connection from="-100" to="122" fromLane="1" toLane="1" via=":90_2_0" dir="r" state="m"/>
    <connection from="-100" to="-91" fromLane="1" toLane="1" via=":90_3_0" dir="s" state="M"/>
    <connection from="-11" to="3" fromLane="1" toLane="1" via=":1_4_0" tl="1" linkIndex="4" dir="r" state="o"/>
    <connection from="-11" to="35" fromLane="1" toLane="1" via=":1_5_0" tl="1" linkIndex="5" dir="s" state="o"/>
    <connection from="-11" to="9" fromLane="2" toLane="2" via=":1_6_0" tl="1" linkIndex="6" dir="l" state="o"/>
    <connection from="-122" to="-91" fromLane="1" toLane="1" via=":90_0_0" dir="r" state="s"/>
    <connection from="-122" to="100" fromLane="1" toLane="2" via=":90_1_0" dir="l" state="s"/>
    <connection from="-150" to="-271" fromLane="1" toLane="1" via=":121_2_0" dir="r" state="m"/>
    <connection from="-150" to="-122" fromLane="1" toLane="1" via=":121_3_0" dir="s" state="M"/>
    <connection from="-163" to="-150" fromLane="1" toLane="1" via=":149_0_0" tl="149" linkIndex="0" dir="r" state="o"/>
    <connection from="-163" to="171" fromLane="1" toLane="1" via=":149_1_0" tl="149" linkIndex="1" dir="l" state="o"/>
    <connection from="-171" to="163" fromLane="1" toLane="1" via=":149_2_0" tl="149" linkIndex="2" dir="r" state="o"/>
    <connection from="-171" to="-150" fromLane="2" toLane="1" via=":149_3_0" tl="149" linkIndex="3" dir="s" state="o"/>
    <connection from="-176" to="-55" fromLane="1" toLane="1" via=":54_0_0" tl="54" linkIndex="0" dir="r" state="o"/>
    <connection from="-176" to="-55" fromLane="2" toLane="2" via=":54_0_1" tl="54" linkIndex="1" dir="r" state="o"/>
    <connection from="-176" to="228" fromLane="2" toLane="2" via=":54_2_0" tl="54" linkIndex="2" dir="l" state="o"/>
    <connection from="-184" to="188" fromLane="1" toLane="1" via=":162_6_0" dir="r" state="s"/>
    <connection from="-184" to="-163" fromLane="1" toLane="1" via=":162_7_0" dir="s" state="s"/>
    <connection from="-188" to="-163" fromLane="1" toLane="1" via=":162_3_0" dir="r" state="m"/>
    <connection from="-188" to="184" fromLane="1" toLane="1" via=":162_4_0" dir="l" state="m"/>
    <connection from="-188" to="184" fromLane="2" toLane="2" via=":162_4_1" dir="l" state="m"/>
    <connection from="-190" to="200" fromLane="1" toLane="1" via=":170_7_0" dir="r" state="m"/>
    <connection from="-190" to="192" fromLane="1" toLane="2" via=":170_8_0" dir="s" state="M"/>
    <connection from="-190" to="-171" fromLane="1" toLane="2" via=":170_9_0" dir="l" state="m"/>
    <connection from="-192" to="-171" fromLane="1" toLane="1" via=":170_0_0" dir="r" state="m"/>
    <connection from="-192" to="190" fromLane="1" toLane="1" via=":170_1_0" dir="s" state="M"/>
    <connection from="-192" to="200" fromLane="1" toLane="1" via=":170_2_0" dir="l" state="m"/>
    <connection from="-200" to="192" fromLane="1" toLane="1" via=":170_3_0" dir="r" state="s"/>
    <connection from="-200" to="-171" fromLane="1" toLane="1" via=":170_4_0" dir="s" state="s"/>
    <connection from="-200" to="-171" fromLane="1" toLane="2" via=":170_4_1" dir="s" state="s"/>
    <connection from="-200" to="190" fromLane="1" toLane="1" via=":170_6_0" dir="l" state="s"/>
    <connection from="-205" to="227" fromLane="1" toLane="1" via=":175_4_0" tl="175" linkIndex="4" dir="r" state="o"/>
    <connection from="-205" to="221" fromLane="1" toLane="1" via=":175_5_0" tl="175" linkIndex="5" dir="s" state="o"/>
    <connection from="-205" to="-176" fromLane="2" toLane="2" via=":175_6_0" tl="175" linkIndex="6" dir="l" state="o"/>
    <connection from="-221" to="-176" fromLane="1" toLane="1" via=":175_11_0" tl="175" linkIndex="11" dir="r" state="o"/>
    <connection from="-221" to="205" fromLane="1" toLane="1" via=":175_12_0" tl="175" linkIndex="12" dir="s" state="o"/>
    <connection from="-221" to="227" fromLane="2" toLane="2" via=":175_13_0" tl="175" linkIndex="13" dir="l" state="o"/>
    <connection from="-227" to="221" fromLane="1" toLane="1" via=":175_0_0" tl="175" linkIndex="0" dir="r" state="o"/>
    <connection from="-227" to="-176" fromLane="1" toLane="1" via=":175_1_0" tl="175" linkIndex="1" dir="s" state="o"/>
    <connection from="-227" to="-176" fromLane="1" toLane="2" via=":175_1_1" tl="175" linkIndex="2" dir="s" state="o"/>
    <connection from="-227" to="205" fromLane="1" toLane="1" via=":175_3_0" tl="175" linkIndex="3" dir="l" state="o"/>
    <connection from="-228" to="176" fromLane="1" toLane="1" via=":54_3_0" tl="54" linkIndex="3" dir="r" state="o"/>
    <connection from="-228" to="-55" fromLane="2" toLane="2" via=":54_4_0" tl="54" linkIndex="4" dir="l" state="o"/>
    <connection from="-240" to="-43" fromLane="1" toLane="1" via=":42_0_0" dir="s" state="M"/>
    <connection from="-240" to="-43" fromLane="1" toLane="2" via=":42_0_1" dir="s" state="M"/>
    <connection from="-248" to="-228" fromLane="1" toLane="1" via=":183_0_0" tl="183" linkIndex="0" dir="r" state="o"/>
    <connection from="-248" to="270" fromLane="1" toLane="1" via=":183_1_0" tl="183" linkIndex="1" dir="s" state="o"/>
    <connection from="-248" to="-184" fromLane="1" toLane="1" via=":183_2_0" tl="183" linkIndex="2" dir="l" state="o"/>
    <connection from="-270" to="-184" fromLane="1" toLane="1" via=":183_7_0" tl="183" linkIndex="7" dir="r" state="o"/>
    <connection from="-270" to="248" fromLane="1" toLane="1" via=":183_8_0" tl="183" linkIndex="8" dir="s" state="o"/>
    <connection from="-270" to="248" fromLane="2" toLane="2" via=":183_8_1" tl="183" linkIndex="9" dir="s" state="o"/>
    <connection from="-270" to="-228" fromLane="2" toLane="2" via=":183_10_0" tl="183" linkIndex="10" dir="l" state="o"/>
    <connection from="-271" to="-188" fromLane="1" toLane="1" via=":187_1_0" dir="r" state="s"/>
    <connection from="-271" to="-188" fromLane="1" toLane="2" via=":187_1_1" dir="r" state="s"/>
    <connection from="-274" to="284" fromLane="1" toLane="1" via=":189_6_0" tl="189" linkIndex="6" dir="r" state="o"/>
    <connection from="-274" to="-190" fromLane="1" toLane="1" via=":189_7_0" tl="189" linkIndex="7" dir="s" state="o"/>
    <connection from="-274" to="278" fromLane="2" toLane="1" via=":189_8_0" tl="189" linkIndex="8" dir="l" state="o"/>
    <connection from="-278" to="274" fromLane="1" toLane="1" via=":189_9_0" tl="189" linkIndex="9" dir="r" state="o"/>
    <connection from="-278" to="284" fromLane="1" toLane="1" via=":189_10_0" tl="189" linkIndex="10" dir="s" state="o"/>
    <connection from="-278" to="284" fromLane="2" toLane="2" via=":189_10_1" tl="189" linkIndex="11" dir="s" state="o"/>
    <connection from="-278" to="-190" fromLane="2" toLane="1" via=":189_12_0" tl="189" linkIndex="12" dir="l" state="o"/>
    <connection from="-284" to="-190" fromLane="1" toLane="1" via=":189_3_0" tl="189" linkIndex="3" dir="r" state="o"/>
    <connection from="-284" to="278" fromLane="1" toLane="1" via=":189_4_0" tl="189" linkIndex="4" dir="s" state="o"/>
    <connection from="-284" to="274" fromLane="2" toLane="1" via=":189_5_0" tl="189" linkIndex="5" dir="l" state="o"/>
    <connection from="-286" to="936" fromLane="1" toLane="1" via=":199_2_0" dir="r" state="s"/>
    <connection from="-286" to="-200" fromLane="1" toLane="1" via=":199_3_0" dir="l" state="s"/>
    <connection from="-290" to="-697" fromLane="1" toLane="1" via=":50_0_0" dir="r" state="s"/>
    <connection from="-290" to="-51" fromLane="1" toLane="1" via=":50_1_0" dir="l" state="s"/>
    <connection from="-298" to="-290" fromLane="1" toLane="1" via=":220_4_0" tl="220" linkIndex="4" dir="r" state="o"/>
    <connection from="-298" to="-221" fromLane="1" toLane="1" via=":220_5_0" tl="220" linkIndex="5" dir="l" state="o"/>
    <connection from="-298" to="-221" fromLane="2" toLane="2" via=":220_5_1" tl="220" linkIndex="6" dir="l" state="o"/>
    <connection from="-3" to="35" fromLane="1" toLane="1" via=":1_0_0" tl="1" linkIndex="0" dir="r" state="o"/>
    <connection from="-3" to="9" fromLane="1" toLane="1" via=":1_1_0" tl="1" linkIndex="1" dir="s" state="o"/>
    <connection from="-3" to="9" fromLane="1" toLane="2" via=":1_1_1" tl="1" linkIndex="2" dir="s" state="o"/>
    <connection from="-3" to="11" fromLane="1" toLane="2" via=":1_3_0" tl="1" linkIndex="3" dir="l" state="o"/>
    <connection from="-304" to="-240" fromLane="1" toLane="1" via=":239_0_0" dir="r" state="M"/>
    <connection from="-307" to="-100" fromLane="1" toLane="1" via=":99_0_0" dir="s" state="M"/>
    <connection from="-309" to="-248" fromLane="1" toLane="1" via=":247_9_0" tl="247" linkIndex="9" dir="r" state="o"/>
    <connection from="-309" to="311" fromLane="1" toLane="1" via=":247_10_0" tl="247" linkIndex="10" dir="s" state="o"/>
    <connection from="-309" to="323" fromLane="2" toLane="1" via=":247_11_0" tl="247" linkIndex="11" dir="l" state="o"/>
    <connection from="-311" to="323" fromLane="1" toLane="1" via=":247_3_0" tl="247" linkIndex="3" dir="r" state="o"/>
    <connection from="-311" to="309" fromLane="1" toLane="1" via=":247_4_0" tl="247" linkIndex="4" dir="s" state="o"/>
    <connection from="-311" to="-248" fromLane="2" toLane="1" via=":247_5_0" tl="247" linkIndex="5" dir="l" state="o"/>
    <connection from="-323" to="309" fromLane="1" toLane="1" via=":247_0_0" tl="247" linkIndex="0" dir="r" state="o"/>
    <connection from="-323" to="-248" fromLane="1" toLane="1" via=":247_1_0" tl="247" linkIndex="1" dir="s" state="o"/>
    <connection from="-323" to="311" fromLane="1" toLane="1" via=":247_2_0" tl="247" linkIndex="2" dir="l" state="o"/>
    <connection from="-329" to="-286" fromLane="1" toLane="1" via=":283_3_0" tl="283" linkIndex="3" dir="s" state="o"/>
    <connection from="-329" to="-284" fromLane="1" toLane="2" via=":283_4_0" tl="283" linkIndex="4" dir="l" state="o"/>
    <connection from="-336" to="91" fromLane="1" toLane="1" via=":44_6_0" dir="r" state="s"/>
    <connection from="-336" to="-45" fromLane="1" toLane="2" via=":44_7_0" dir="l" state="s"/>
    <connection from="-346" to="412" fromLane="1" toLane="1" via=":297_11_0" tl="297" linkIndex="11" dir="r" state="o"/>
    <connection from="-346" to="-298" fromLane="1" toLane="1" via=":297_12_0" tl="297" linkIndex="12" dir="s" state="o"/>
    <connection from="-346" to="-298" fromLane="1" toLane="2" via=":297_12_1" tl="297" linkIndex="13" dir="s" state="o"/>
    <connection from="-346" to="354" fromLane="1" toLane="1" via=":297_14_0" tl="297" linkIndex="14" dir="l" state="o"/>
    <connection from="-35" to="9" fromLane="1" toLane="1" via=":1_10_0" tl="1" linkIndex="10" dir="r" state="o"/>
    <connection from="-35" to="11" fromLane="1" toLane="1" via=":1_11_0" tl="1" linkIndex="11" dir="s" state="o"/>
    <connection from="-35" to="11" fromLane="1" toLane="2" via=":1_11_1" tl="1" linkIndex="12" dir="s" state="o"/>
    <connection from="-35" to="3" fromLane="1" toLane="1" via=":1_13_0" tl="1" linkIndex="13" dir="l" state="o"/>
    <connection from="-354" to="346" fromLane="1" toLane="1" via=":297_0_0" tl="297" linkIndex="0" dir="r" state="o"/>
    <connection from="-354" to="412" fromLane="1" toLane="1" via=":297_1_0" tl="297" linkIndex="1" dir="s" state="o"/>
    <connection from="-354" to="412" fromLane="2" toLane="2" via=":297_1_1" tl="297" linkIndex="2" dir="s" state="o"/>
    <connection from="-354" to="-298" fromLane="2" toLane="2" via=":297_3_0" tl="297" linkIndex="3" dir="l" state="o"/>
    <connection from="-37" to="-3" fromLane="1" toLane="1" via=":2_3_0" dir="r" state="s"/>
    <connection from="-37" to="41" fromLane="1" toLane="2" via=":2_4_0" dir="l" state="s"/>
    <connection from="-41" to="37" fromLane="1" toLane="1" via=":2_5_0" dir="r" state="m"/>
    <connection from="-41" to="-3" fromLane="2" toLane="1" via=":2_6_0" dir="s" state="M"/>
    <connection from="-412" to="-298" fromLane="1" toLane="1" via=":297_8_0" tl="297" linkIndex="8" dir="r" state="o"/>
    <connection from="-412" to="354" fromLane="1" toLane="1" via=":297_9_0" tl="297" linkIndex="9" dir="s" state="o"/>
    <connection from="-412" to="346" fromLane="2" toLane="2" via=":297_10_0" tl="297" linkIndex="10" dir="l" state="o"/>
    <connection from="-43" to="-9" fromLane="1" toLane="1" via=":8_0_0" tl="8" linkIndex="0" dir="r" state="o"/>
    <connection from="-43" to="-9" fromLane="2" toLane="2" via=":8_0_1" tl="8" linkIndex="1" dir="r" state="o"/>
    <connection from="-43" to="45" fromLane="2" toLane="2" via=":8_2_0" tl="8" linkIndex="2" dir="l" state="o"/>
    <connection from="-45" to="43" fromLane="1" toLane="1" via=":8_3_0" tl="8" linkIndex="3" dir="r" state="o"/>
    <connection from="-45" to="-9" fromLane="1" toLane="1" via=":8_4_0" tl="8" linkIndex="4" dir="s" state="o"/>
    <connection from="-45" to="-9" fromLane="2" toLane="2" via=":8_4_1" tl="8" linkIndex="5" dir="s" state="o"/>
    <connection from="-51" to="-11" fromLane="1" toLane="1" via=":10_5_0" tl="10" linkIndex="5" dir="r" state="o"/>
    <connection from="-51" to="55" fromLane="1" toLane="1" via=":10_6_0" tl="10" linkIndex="6" dir="l" state="o"/>
    <connection from="-518" to="-41" fromLane="1" toLane="1" via=":40_0_0" dir="s" state="M"/>
    <connection from="-518" to="-41" fromLane="1" toLane="2" via=":40_0_1" dir="s" state="M"/>
    <connection from="-524" to="582" fromLane="1" toLane="1" via=":310_6_0" dir="r" state="s"/>
    <connection from="-524" to="-311" fromLane="1" toLane="1" via=":310_7_0" dir="s" state="s"/>
    <connection from="-524" to="-311" fromLane="1" toLane="2" via=":310_7_1" dir="s" state="s"/>
    <connection from="-524" to="550" fromLane="1" toLane="2" via=":310_9_0" dir="l" state="s"/>
    <connection from="-55" to="51" fromLane="1" toLane="1" via=":10_0_0" tl="10" linkIndex="0" dir="r" state="o"/>
    <connection from="-55" to="-11" fromLane="1" toLane="1" via=":10_1_0" tl="10" linkIndex="1" dir="s" state="o"/>
    <connection from="-55" to="-11" fromLane="2" toLane="2" via=":10_1_1" tl="10" linkIndex="2" dir="s" state="o"/>
    <connection from="-550" to="524" fromLane="1" toLane="1" via=":310_10_0" dir="r" state="m"/>
    <connection from="-550" to="582" fromLane="1" toLane="1" via=":310_11_0" dir="s" state="M"/>
    <connection from="-550" to="-311" fromLane="1" toLane="2" via=":310_12_0" dir="l" state="m"/>
    <connection from="-56" to="58" fromLane="1" toLane="1" via=":34_5_0" dir="r" state="m"/>
    <connection from="-56" to="58" fromLane="2" toLane="2" via=":34_5_1" dir="r" state="m"/>
    <connection from="-56" to="-35" fromLane="2" toLane="1" via=":34_7_0" dir="l" state="m"/>
    <connection from="-58" to="-35" fromLane="1" toLane="1" via=":34_3_0" dir="s" state="s"/>
    <connection from="-58" to="56" fromLane="1" toLane="1" via=":34_4_0" dir="l" state="s"/>
    <connection from="-582" to="-311" fromLane="1" toLane="1" via=":310_3_0" dir="r" state="m"/>
    <connection from="-582" to="550" fromLane="1" toLane="2" via=":310_4_0" dir="s" state="M"/>
    <connection from="-582" to="524" fromLane="1" toLane="1" via=":310_5_0" dir="l" state="m"/>
    <connection from="-583" to="587" fromLane="1" toLane="1" via=":322_0_0" dir="s" state="M"/>
    <connection from="-583" to="-323" fromLane="2" toLane="1" via=":322_1_0" dir="l" state="m"/>
    <connection from="-587" to="-323" fromLane="1" toLane="1" via=":322_4_0" dir="r" state="m"/>
    <connection from="-587" to="583" fromLane="1" toLane="1" via=":322_5_0" dir="s" state="M"/>
    <connection from="-593" to="595" fromLane="1" toLane="1" via=":328_2_0" tl="328" linkIndex="2" dir="L" state="o"/>
    <connection from="-593" to="-329" fromLane="1" toLane="1" via=":328_3_0" tl="328" linkIndex="3" dir="l" state="o"/>
    <connection from="-595" to="-329" fromLane="1" toLane="1" via=":328_0_0" tl="328" linkIndex="0" dir="r" state="o"/>
    <connection from="-595" to="593" fromLane="2" toLane="1" via=":328_1_0" tl="328" linkIndex="1" dir="R" state="o"/>
    <connection from="-604" to="614" fromLane="1" toLane="1" via=":335_10_0" tl="335" linkIndex="10" dir="r" state="o"/>
    <connection from="-604" to="666" fromLane="1" toLane="1" via=":335_11_0" tl="335" linkIndex="11" dir="s" state="o"/>
    <connection from="-604" to="-336" fromLane="1" toLane="1" via=":335_12_0" tl="335" linkIndex="12" dir="l" state="o"/>
    <connection from="-614" to="666" fromLane="1" toLane="1" via=":335_7_0" tl="335" linkIndex="7" dir="r" state="o"/>
    <connection from="-614" to="-336" fromLane="1" toLane="1" via=":335_8_0" tl="335" linkIndex="8" dir="s" state="o"/>
    <connection from="-614" to="604" fromLane="2" toLane="1" via=":335_9_0" tl="335" linkIndex="9" dir="l" state="o"/>
    <connection from="-666" to="-336" fromLane="1" toLane="1" via=":335_4_0" tl="335" linkIndex="4" dir="r" state="o"/>
    <connection from="-666" to="604" fromLane="1" toLane="1" via=":335_5_0" tl="335" linkIndex="5" dir="s" state="o"/>
    <connection from="-666" to="614" fromLane="2" toLane="2" via=":335_6_0" tl="335" linkIndex="6" dir="l" state="o"/>
    <connection from="-678" to="-518" fromLane="1" toLane="1" via=":345_10_0" tl="345" linkIndex="10" dir="r" state="o"/>
    <connection from="-678" to="-346" fromLane="1" toLane="1" via=":345_11_0" tl="345" linkIndex="11" dir="s" state="o"/>
    <connection from="-678" to="682" fromLane="2" toLane="2" via=":345_12_0" tl="345" linkIndex="12" dir="l" state="o"/>
    <connection from="-682" to="678" fromLane="1" toLane="1" via=":345_0_0" tl="345" linkIndex="0" dir="r" state="o"/>
    <connection from="-682" to="-518" fromLane="1" toLane="1" via=":345_1_0" tl="345" linkIndex="1" dir="s" state="o"/>
    <connection from="-682" to="-346" fromLane="2" toLane="1" via=":345_2_0" tl="345" linkIndex="2" dir="l" state="o"/>
    <connection from="-684" to="696" fromLane="1" toLane="1" via=":353_4_0" tl="353" linkIndex="4" dir="r" state="o"/>
    <connection from="-684" to="688" fromLane="1" toLane="1" via=":353_5_0" tl="353" linkIndex="5" dir="s" state="o"/>
    <connection from="-684" to="-354" fromLane="2" toLane="2" via=":353_6_0" tl="353" linkIndex="6" dir="l" state="o"/>
    <connection from="-688" to="-354" fromLane="1" toLane="1" via=":353_10_0" tl="353" linkIndex="10" dir="r" state="o"/>
    <connection from="-688" to="684" fromLane="1" toLane="1" via=":353_11_0" tl="353" linkIndex="11" dir="s" state="o"/>
    <connection from="-688" to="684" fromLane="1" toLane="2" via=":353_11_1" tl="353" linkIndex="12" dir="s" state="o"/>
    <connection from="-688" to="696" fromLane="1" toLane="1" via=":353_13_0" tl="353" linkIndex="13" dir="l" state="o"/>
    <connection from="-696" to="688" fromLane="1" toLane="1" via=":353_0_0" tl="353" linkIndex="0" dir="r" state="o"/>
    <connection from="-696" to="-354" fromLane="1" toLane="1" via=":353_1_0" tl="353" linkIndex="1" dir="s" state="o"/>
    <connection from="-696" to="-354" fromLane="1" toLane="2" via=":353_1_1" tl="353" linkIndex="2" dir="s" state="o"/>
    <connection from="-696" to="684" fromLane="1" toLane="2" via=":353_3_0" tl="353" linkIndex="3" dir="l" state="o"/>
    <connection from="-697" to="-412" fromLane="1" toLane="1" via=":411_1_0" dir="r" state="m"/>
    <connection from="-697" to="-412" fromLane="2" toLane="2" via=":411_1_1" dir="r" state="m"/>
    <connection from="-808" to="-550" fromLane="1" toLane="1" via=":549_1_0" dir="r" state="m"/>
    <connection from="-9" to="11" fromLane="1" toLane="1" via=":1_7_0" tl="1" linkIndex="7" dir="r" state="o"/>
    <connection from="-9" to="3" fromLane="1" toLane="1" via=":1_8_0" tl="1" linkIndex="8" dir="s" state="o"/>
    <connection from="-9" to="35" fromLane="2" toLane="1" via=":1_9_0" tl="1" linkIndex="9" dir="l" state="o"/>
    <connection from="-91" to="-45" fromLane="1" toLane="1" via=":44_3_0" dir="s" state="M"/>
    <connection from="-91" to="-45" fromLane="1" toLane="2" via=":44_3_1" dir="s" state="M"/>
    <connection from="-91" to="336" fromLane="1" toLane="2" via=":44_5_0" dir="l" state="m"/>
    <connection from="-911" to="-587" fromLane="1" toLane="1" via=":586_4_0" dir="r" state="m"/>
    <connection from="-911" to="915" fromLane="1" toLane="1" via=":586_5_0" dir="s" state="M"/>
    <connection from="-915" to="911" fromLane="1" toLane="1" via=":586_0_0" dir="s" state="M"/>
    <connection from="-915" to="-587" fromLane="1" toLane="1" via=":586_1_0" dir="l" state="m"/>
    <connection from="-920" to="928" fromLane="1" toLane="1" via=":592_4_0" dir="r" state="m"/>
    <connection from="-920" to="-593" fromLane="2" toLane="1" via=":592_5_0" dir="s" state="M"/>
    <connection from="-928" to="-593" fromLane="1" toLane="1" via=":592_2_0" dir="r" state="s"/>
    <connection from="-928" to="920" fromLane="1" toLane="1" via=":592_3_0" dir="l" state="s"/>
    <connection from="-930" to="934" fromLane="1" toLane="1" via=":594_2_0" dir="r" state="m"/>
    <connection from="-930" to="-595" fromLane="1" toLane="2" via=":594_3_0" dir="s" state="M"/>
    <connection from="-934" to="-595" fromLane="1" toLane="1" via=":594_0_0" dir="r" state="s"/>
    <connection from="-934" to="930" fromLane="1" toLane="2" via=":594_1_0" dir="l" state="s"/>
    <connection from="-936" to="-200" fromLane="1" toLane="1" via=":199_0_0" dir="s" state="M"/>
    <connection from="-936" to="286" fromLane="1" toLane="2" via=":199_1_0" dir="l" state="m"/>
    <connection from="-942" to="-666" fromLane="1" toLane="1" via=":665_0_0" dir="l" state="M"/>
    <connection from="-942" to="-666" fromLane="1" toLane="2" via=":665_0_1" dir="l" state="M"/>
    <connection from="100" to="307" fromLane="1" toLane="1" via=":99_1_0" dir="s" state="M"/>
    <connection from="100" to="307" fromLane="2" toLane="2" via=":99_1_1" dir="s" state="M"/>
    <connection from="11" to="55" fromLane="1" toLane="1" via=":10_3_0" tl="10" linkIndex="3" dir="s" state="o"/>
    <connection from="11" to="51" fromLane="2" toLane="2" via=":10_4_0" tl="10" linkIndex="4" dir="l" state="o"/>
    <connection from="122" to="150" fromLane="1" toLane="1" via=":121_4_0" dir="s" state="M"/>
    <connection from="122" to="150" fromLane="2" toLane="2" via=":121_4_1" dir="s" state="M"/>
    <connection from="122" to="-271" fromLane="2" toLane="1" via=":121_6_0" dir="L" state="m"/>
    <connection from="150" to="171" fromLane="1" toLane="1" via=":149_4_0" tl="149" linkIndex="4" dir="s" state="o"/>
    <connection from="150" to="163" fromLane="2" toLane="1" via=":149_5_0" tl="149" linkIndex="5" dir="l" state="o"/>
    <connection from="163" to="184" fromLane="1" toLane="1" via=":162_0_0" dir="s" state="s"/>
    <connection from="163" to="184" fromLane="1" toLane="2" via=":162_0_1" dir="s" state="s"/>
    <connection from="163" to="188" fromLane="1" toLane="2" via=":162_2_0" dir="l" state="s"/>
    <connection from="171" to="190" fromLane="1" toLane="1" via=":170_10_0" dir="r" state="s"/>
    <connection from="171" to="200" fromLane="1" toLane="1" via=":170_11_0" dir="s" state="s"/>
    <connection from="171" to="192" fromLane="1" toLane="2" via=":170_12_0" dir="l" state="s"/>
    <connection from="176" to="205" fromLane="1" toLane="1" via=":175_7_0" tl="175" linkIndex="7" dir="r" state="o"/>
    <connection from="176" to="227" fromLane="1" toLane="1" via=":175_8_0" tl="175" linkIndex="8" dir="s" state="o"/>
    <connection from="176" to="227" fromLane="1" toLane="2" via=":175_8_1" tl="175" linkIndex="9" dir="s" state="o"/>
    <connection from="176" to="221" fromLane="1" toLane="1" via=":175_10_0" tl="175" linkIndex="10" dir="l" state="o"/>
    <connection from="184" to="248" fromLane="1" toLane="1" via=":183_3_0" tl="183" linkIndex="3" dir="r" state="o"/>
    <connection from="184" to="-228" fromLane="1" toLane="1" via=":183_4_0" tl="183" linkIndex="4" dir="L" state="o"/>
    <connection from="184" to="-228" fromLane="2" toLane="2" via=":183_4_1" tl="183" linkIndex="5" dir="L" state="o"/>
    <connection from="184" to="270" fromLane="2" toLane="1" via=":183_6_0" tl="183" linkIndex="6" dir="l" state="o"/>
    <connection from="188" to="271" fromLane="1" toLane="1" via=":187_0_0" dir="l" state="M"/>
    <connection from="190" to="278" fromLane="1" toLane="1" via=":189_0_0" tl="189" linkIndex="0" dir="r" state="o"/>
    <connection from="190" to="274" fromLane="1" toLane="1" via=":189_1_0" tl="189" linkIndex="1" dir="s" state="o"/>
    <connection from="190" to="284" fromLane="1" toLane="2" via=":189_2_0" tl="189" linkIndex="2" dir="l" state="o"/>
    <connection from="192" to="-808" fromLane="1" toLane="1" via=":191_0_0" dir="l" state="M"/>
    <connection from="192" to="-808" fromLane="2" toLane="2" via=":191_0_1" dir="l" state="M"/>
    <connection from="200" to="286" fromLane="1" toLane="1" via=":199_4_0" dir="r" state="m"/>
    <connection from="200" to="936" fromLane="1" toLane="1" via=":199_5_0" dir="s" state="M"/>
    <connection from="205" to="-309" fromLane="1" toLane="1" via=":204_5_0" dir="r" state="m"/>
    <connection from="205" to="-911" fromLane="1" toLane="1" via=":204_6_0" dir="s" state="M"/>
    <connection from="221" to="298" fromLane="1" toLane="1" via=":220_0_0" tl="220" linkIndex="0" dir="r" state="o"/>
    <connection from="221" to="-290" fromLane="1" toLane="1" via=":220_1_0" tl="220" linkIndex="1" dir="l" state="o"/>
    <connection from="228" to="270" fromLane="1" toLane="1" via=":183_11_0" tl="183" linkIndex="11" dir="r" state="o"/>
    <connection from="228" to="-184" fromLane="1" toLane="1" via=":183_12_0" tl="183" linkIndex="12" dir="R" state="o"/>
    <connection from="228" to="248" fromLane="2" toLane="2" via=":183_13_0" tl="183" linkIndex="13" dir="l" state="o"/>
    <connection from="240" to="304" fromLane="1" toLane="1" via=":239_1_0" dir="l" state="m"/>
    <connection from="240" to="304" fromLane="2" toLane="2" via=":239_1_1" dir="l" state="m"/>
    <connection from="248" to="311" fromLane="1" toLane="1" via=":247_6_0" tl="247" linkIndex="6" dir="r" state="o"/>
    <connection from="248" to="323" fromLane="1" toLane="1" via=":247_7_0" tl="247" linkIndex="7" dir="s" state="o"/>
    <connection from="248" to="309" fromLane="2" toLane="1" via=":247_8_0" tl="247" linkIndex="8" dir="l" state="o"/>
    <connection from="270" to="-304" fromLane="1" toLane="1" via=":269_0_0" dir="s" state="M"/>
    <connection from="270" to="-304" fromLane="1" toLane="2" via=":269_0_1" dir="s" state="M"/>
    <connection from="271" to="-122" fromLane="1" toLane="1" via=":121_0_0" dir="s" state="s"/>
    <connection from="271" to="150" fromLane="1" toLane="2" via=":121_1_0" dir="l" state="s"/>
    <connection from="274" to="-920" fromLane="1" toLane="1" via=":273_0_0" dir="l" state="M"/>
    <connection from="274" to="-920" fromLane="1" toLane="2" via=":273_0_1" dir="l" state="M"/>
    <connection from="278" to="-307" fromLane="1" toLane="1" via=":277_0_0" dir="s" state="M"/>
    <connection from="284" to="329" fromLane="1" toLane="1" via=":283_5_0" tl="283" linkIndex="5" dir="r" state="o"/>
    <connection from="284" to="329" fromLane="2" toLane="2" via=":283_5_1" tl="283" linkIndex="6" dir="r" state="o"/>
    <connection from="284" to="-286" fromLane="2" toLane="1" via=":283_7_0" tl="283" linkIndex="7" dir="l" state="o"/>
    <connection from="286" to="-284" fromLane="1" toLane="1" via=":283_0_0" tl="283" linkIndex="0" dir="r" state="o"/>
    <connection from="286" to="329" fromLane="1" toLane="1" via=":283_1_0" tl="283" linkIndex="1" dir="s" state="o"/>
    <connection from="286" to="329" fromLane="2" toLane="2" via=":283_1_1" tl="283" linkIndex="2" dir="s" state="o"/>
    <connection from="290" to="-221" fromLane="1" toLane="1" via=":220_2_0" tl="220" linkIndex="2" dir="r" state="o"/>
    <connection from="290" to="298" fromLane="2" toLane="2" via=":220_3_0" tl="220" linkIndex="3" dir="l" state="o"/>
    <connection from="298" to="354" fromLane="1" toLane="1" via=":297_4_0" tl="297" linkIndex="4" dir="r" state="o"/>
    <connection from="298" to="346" fromLane="1" toLane="1" via=":297_5_0" tl="297" linkIndex="5" dir="s" state="o"/>
    <connection from="298" to="346" fromLane="2" toLane="2" via=":297_5_1" tl="297" linkIndex="6" dir="s" state="o"/>
    <connection from="298" to="412" fromLane="2" toLane="2" via=":297_7_0" tl="297" linkIndex="7" dir="l" state="o"/>
    <connection from="3" to="41" fromLane="1" toLane="1" via=":2_0_0" dir="s" state="M"/>
    <connection from="3" to="41" fromLane="1" toLane="2" via=":2_0_1" dir="s" state="M"/>
    <connection from="3" to="37" fromLane="1" toLane="1" via=":2_2_0" dir="l" state="m"/>
    <connection from="304" to="-270" fromLane="1" toLane="1" via=":269_2_0" dir="s" state="M"/>
    <connection from="304" to="-270" fromLane="2" toLane="2" via=":269_2_1" dir="s" state="M"/>
    <connection from="307" to="-278" fromLane="1" toLane="1" via=":277_1_0" dir="s" state="M"/>
    <connection from="307" to="-278" fromLane="2" toLane="2" via=":277_1_1" dir="s" state="M"/>
    <connection from="309" to="-911" fromLane="1" toLane="1" via=":204_3_0" dir="r" state="s"/>
    <connection from="309" to="-205" fromLane="1" toLane="2" via=":204_4_0" dir="l" state="s"/>
    <connection from="311" to="550" fromLane="1" toLane="1" via=":310_0_0" dir="r" state="s"/>
    <connection from="311" to="524" fromLane="1" toLane="1" via=":310_1_0" dir="s" state="s"/>
    <connection from="311" to="582" fromLane="1" toLane="1" via=":310_2_0" dir="l" state="s"/>
    <connection from="323" to="583" fromLane="1" toLane="1" via=":322_2_0" dir="r" state="s"/>
    <connection from="323" to="587" fromLane="1" toLane="1" via=":322_3_0" dir="l" state="s"/>
    <connection from="329" to="593" fromLane="1" toLane="1" via=":328_4_0" tl="328" linkIndex="4" dir="r" state="o"/>
    <connection from="329" to="595" fromLane="2" toLane="1" via=":328_5_0" tl="328" linkIndex="5" dir="l" state="o"/>
    <connection from="336" to="604" fromLane="1" toLane="1" via=":335_0_0" tl="335" linkIndex="0" dir="r" state="o"/>
    <connection from="336" to="614" fromLane="1" toLane="1" via=":335_1_0" tl="335" linkIndex="1" dir="s" state="o"/>
    <connection from="336" to="614" fromLane="2" toLane="2" via=":335_1_1" tl="335" linkIndex="2" dir="s" state="o"/>
    <connection from="336" to="666" fromLane="2" toLane="1" via=":335_3_0" tl="335" linkIndex="3" dir="l" state="o"/>
    <connection from="346" to="682" fromLane="1" toLane="1" via=":345_3_0" tl="345" linkIndex="3" dir="r" state="o"/>
    <connection from="346" to="678" fromLane="1" toLane="1" via=":345_4_0" tl="345" linkIndex="4" dir="s" state="o"/>
    <connection from="346" to="-518" fromLane="2" toLane="1" via=":345_5_0" tl="345" linkIndex="5" dir="l" state="o"/>
    <connection from="35" to="56" fromLane="1" toLane="1" via=":34_0_0" dir="r" state="s"/>
    <connection from="35" to="58" fromLane="1" toLane="1" via=":34_1_0" dir="s" state="s"/>
    <connection from="35" to="58" fromLane="1" toLane="2" via=":34_1_1" dir="s" state="s"/>
    <connection from="354" to="684" fromLane="1" toLane="1" via=":353_7_0" tl="353" linkIndex="7" dir="r" state="o"/>
    <connection from="354" to="696" fromLane="1" toLane="1" via=":353_8_0" tl="353" linkIndex="8" dir="s" state="o"/>
    <connection from="354" to="688" fromLane="1" toLane="1" via=":353_9_0" tl="353" linkIndex="9" dir="l" state="o"/>
    <connection from="37" to="-56" fromLane="1" toLane="1" via=":36_0_0" dir="l" state="M"/>
    <connection from="37" to="-56" fromLane="1" toLane="2" via=":36_0_1" dir="l" state="M"/>
    <connection from="41" to="518" fromLane="1" toLane="1" via=":40_2_0" dir="s" state="M"/>
    <connection from="412" to="697" fromLane="1" toLane="1" via=":411_0_0" dir="l" state="M"/>
    <connection from="43" to="240" fromLane="1" toLane="1" via=":42_2_0" dir="s" state="M"/>
    <connection from="43" to="240" fromLane="1" toLane="2" via=":42_2_1" dir="s" state="M"/>
    <connection from="45" to="336" fromLane="1" toLane="1" via=":44_0_0" dir="r" state="m"/>
    <connection from="45" to="336" fromLane="2" toLane="2" via=":44_0_1" dir="r" state="m"/>
    <connection from="45" to="91" fromLane="2" toLane="1" via=":44_2_0" dir="s" state="M"/>
    <connection from="51" to="290" fromLane="1" toLane="1" via=":50_2_0" dir="r" state="m"/>
    <connection from="51" to="-697" fromLane="1" toLane="1" via=":50_3_0" dir="s" state="M"/>
    <connection from="51" to="-697" fromLane="2" toLane="2" via=":50_3_1" dir="s" state="M"/>
    <connection from="518" to="-346" fromLane="1" toLane="1" via=":345_6_0" tl="345" linkIndex="6" dir="r" state="o"/>
    <connection from="518" to="682" fromLane="1" toLane="1" via=":345_7_0" tl="345" linkIndex="7" dir="s" state="o"/>
    <connection from="518" to="682" fromLane="1" toLane="2" via=":345_7_1" tl="345" linkIndex="8" dir="s" state="o"/>
    <connection from="518" to="678" fromLane="1" toLane="1" via=":345_9_0" tl="345" linkIndex="9" dir="l" state="o"/>
    <connection from="55" to="228" fromLane="1" toLane="1" via=":54_5_0" tl="54" linkIndex="5" dir="r" state="o"/>
    <connection from="55" to="176" fromLane="1" toLane="1" via=":54_6_0" tl="54" linkIndex="6" dir="l" state="o"/>
    <connection from="550" to="808" fromLane="1" toLane="1" via=":549_0_0" dir="l" state="M"/>
    <connection from="56" to="-37" fromLane="1" toLane="1" via=":36_2_0" dir="r" state="m"/>
    <connection from="582" to="-583" fromLane="1" toLane="1" via=":581_0_0" dir="l" state="M"/>
    <connection from="582" to="-583" fromLane="1" toLane="2" via=":581_0_1" dir="l" state="M"/>
    <connection from="583" to="-582" fromLane="1" toLane="1" via=":581_2_0" dir="r" state="m"/>
    <connection from="587" to="915" fromLane="1" toLane="1" via=":586_2_0" dir="r" state="s"/>
    <connection from="587" to="911" fromLane="1" toLane="1" via=":586_3_0" dir="l" state="s"/>
    <connection from="593" to="920" fromLane="1" toLane="1" via=":592_0_0" dir="s" state="M"/>
    <connection from="593" to="928" fromLane="1" toLane="1" via=":592_1_0" dir="l" state="m"/>
    <connection from="595" to="930" fromLane="1" toLane="1" via=":594_4_0" dir="s" state="M"/>
    <connection from="595" to="930" fromLane="1" toLane="2" via=":594_4_1" dir="s" state="M"/>
    <connection from="595" to="934" fromLane="1" toLane="2" via=":594_6_0" dir="l" state="m"/>
    <connection from="666" to="942" fromLane="1" toLane="1" via=":665_2_0" dir="r" state="m"/>
    <connection from="666" to="942" fromLane="1" toLane="2" via=":665_2_1" dir="r" state="m"/>
    <connection from="697" to="-51" fromLane="1" toLane="1" via=":50_5_0" dir="s" state="M"/>
    <connection from="697" to="290" fromLane="1" toLane="2" via=":50_6_0" dir="l" state="m"/>
    <connection from="808" to="-192" fromLane="1" toLane="1" via=":191_2_0" dir="r" state="s"/>
    <connection from="9" to="45" fromLane="1" toLane="1" via=":8_6_0" tl="8" linkIndex="6" dir="s" state="o"/>
    <connection from="9" to="45" fromLane="2" toLane="2" via=":8_6_1" tl="8" linkIndex="7" dir="s" state="o"/>
    <connection from="9" to="43" fromLane="2" toLane="1" via=":8_8_0" tl="8" linkIndex="8" dir="l" state="o"/>
    <connection from="91" to="100" fromLane="1" toLane="1" via=":90_4_0" dir="s" state="M"/>
    <connection from="91" to="100" fromLane="1" toLane="2" via=":90_4_1" dir="s" state="M"/>
    <connection from="91" to="122" fromLane="1" toLane="2" via=":90_6_0" dir="l" state="m"/>
    <connection from="911" to="-205" fromLane="1" toLane="1" via=":204_0_0" dir="s" state="M"/>
    <connection from="911" to="-205" fromLane="1" toLane="2" via=":204_0_1" dir="s" state="M"/>
    <connection from="911" to="-309" fromLane="1" toLane="2" via=":204_2_0" dir="l" state="m"/>
    <connection from="920" to="-274" fromLane="1" toLane="1" via=":273_2_0" dir="r" state="m"/>
    <connection from="920" to="-274" fromLane="1" toLane="2" via=":273_2_1" dir="r" state="m"/>
    <connection from="934" to="-936" fromLane="1" toLane="1" via=":933_0_0" dir="l" state="M"/>
    <connection from="936" to="-934" fromLane="1" toLane="1" via=":933_1_0" dir="r" state="s"/>

    <connection from=":1_0" to="35" fromLane="0" toLane="1" via=":1_14_0" dir="r" state="m"/>
    <connection from=":1_14" to="35" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":1_1" to="9" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1_1" to="9" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1_3" to="11" fromLane="0" toLane="2" via=":1_15_0" dir="l" state="m"/>
    <connection from=":1_15" to="11" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":1_4" to="3" fromLane="0" toLane="1" via=":1_16_0" dir="r" state="m"/>
    <connection from=":1_16" to="3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":1_5" to="35" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1_6" to="9" fromLane="0" toLane="2" via=":1_17_0" dir="l" state="m"/>
    <connection from=":1_17" to="9" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":1_7" to="11" fromLane="0" toLane="1" via=":1_18_0" dir="r" state="m"/>
    <connection from=":1_18" to="11" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":1_8" to="3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1_9" to="35" fromLane="0" toLane="1" via=":1_19_0" dir="l" state="m"/>
    <connection from=":1_19" to="35" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":1_10" to="9" fromLane="0" toLane="1" via=":1_20_0" dir="r" state="m"/>
    <connection from=":1_20" to="9" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":1_11" to="11" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1_11" to="11" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1_13" to="3" fromLane="0" toLane="1" via=":1_21_0" dir="l" state="m"/>
    <connection from=":1_21" to="3" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":10_0" to="51" fromLane="0" toLane="1" via=":10_7_0" dir="r" state="m"/>
    <connection from=":10_7" to="51" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":10_1" to="-11" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":10_1" to="-11" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":10_3" to="55" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":10_4" to="51" fromLane="0" toLane="2" via=":10_8_0" dir="l" state="m"/>
    <connection from=":10_8" to="51" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":10_5" to="-11" fromLane="0" toLane="1" via=":10_9_0" dir="r" state="m"/>
    <connection from=":10_9" to="-11" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":10_6" to="55" fromLane="0" toLane="1" via=":10_10_0" dir="l" state="m"/>
    <connection from=":10_10" to="55" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":121_0" to="-122" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":121_1" to="150" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":121_2" to="-271" fromLane="0" toLane="1" via=":121_7_0" dir="r" state="m"/>
    <connection from=":121_7" to="-271" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":121_3" to="-122" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":121_4" to="150" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":121_4" to="150" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":121_6" to="-271" fromLane="0" toLane="1" via=":121_8_0" dir="L" state="m"/>
    <connection from=":121_8" to="-271" fromLane="0" toLane="1" dir="L" state="m"/>
    <connection from=":149_0" to="-150" fromLane="0" toLane="1" via=":149_6_0" dir="r" state="m"/>
    <connection from=":149_6" to="-150" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":149_1" to="171" fromLane="0" toLane="1" via=":149_7_0" dir="l" state="m"/>
    <connection from=":149_7" to="171" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":149_2" to="163" fromLane="0" toLane="1" via=":149_8_0" dir="r" state="m"/>
    <connection from=":149_8" to="163" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":149_3" to="-150" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":149_4" to="171" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":149_5" to="163" fromLane="0" toLane="1" via=":149_9_0" dir="l" state="m"/>
    <connection from=":149_9" to="163" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":162_0" to="184" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":162_0" to="184" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":162_2" to="188" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":162_3" to="-163" fromLane="0" toLane="1" via=":162_8_0" dir="r" state="m"/>
    <connection from=":162_8" to="-163" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":162_4" to="184" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":162_4" to="184" fromLane="1" toLane="2" dir="l" state="M"/>
    <connection from=":162_6" to="188" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":162_7" to="-163" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":170_0" to="-171" fromLane="0" toLane="1" via=":170_13_0" dir="r" state="m"/>
    <connection from=":170_13" to="-171" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":170_1" to="190" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":170_2" to="200" fromLane="0" toLane="1" via=":170_14_0" dir="l" state="m"/>
    <connection from=":170_14" to="200" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":170_3" to="192" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":170_4" to="-171" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":170_4" to="-171" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":170_6" to="190" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":170_7" to="200" fromLane="0" toLane="1" via=":170_15_0" dir="r" state="m"/>
    <connection from=":170_15" to="200" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":170_8" to="192" fromLane="0" toLane="2" dir="s" state="M"/>
    <connection from=":170_9" to="-171" fromLane="0" toLane="2" via=":170_16_0" dir="l" state="m"/>
    <connection from=":170_16" to="-171" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":170_10" to="190" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":170_11" to="200" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":170_12" to="192" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":175_0" to="221" fromLane="0" toLane="1" via=":175_14_0" dir="r" state="m"/>
    <connection from=":175_14" to="221" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":175_1" to="-176" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":175_1" to="-176" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":175_3" to="205" fromLane="0" toLane="1" via=":175_15_0" dir="l" state="m"/>
    <connection from=":175_15" to="205" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":175_4" to="227" fromLane="0" toLane="1" via=":175_16_0" dir="r" state="m"/>
    <connection from=":175_16" to="227" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":175_5" to="221" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":175_6" to="-176" fromLane="0" toLane="2" via=":175_17_0" dir="l" state="m"/>
    <connection from=":175_17" to="-176" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":175_7" to="205" fromLane="0" toLane="1" via=":175_18_0" dir="r" state="m"/>
    <connection from=":175_18" to="205" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":175_8" to="227" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":175_8" to="227" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":175_10" to="221" fromLane="0" toLane="1" via=":175_19_0" dir="l" state="m"/>
    <connection from=":175_19" to="221" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":175_11" to="-176" fromLane="0" toLane="1" via=":175_20_0" dir="r" state="m"/>
    <connection from=":175_20" to="-176" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":175_12" to="205" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":175_13" to="227" fromLane="0" toLane="2" via=":175_21_0" dir="l" state="m"/>
    <connection from=":175_21" to="227" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":183_0" to="-228" fromLane="0" toLane="1" via=":183_14_0" dir="r" state="m"/>
    <connection from=":183_14" to="-228" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":183_1" to="270" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":183_2" to="-184" fromLane="0" toLane="1" via=":183_15_0" dir="l" state="m"/>
    <connection from=":183_15" to="-184" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":183_3" to="248" fromLane="0" toLane="1" via=":183_16_0" dir="r" state="m"/>
    <connection from=":183_16" to="248" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":183_4" to="-228" fromLane="0" toLane="1" via=":183_17_0" dir="L" state="m"/>
    <connection from=":183_17" to="-228" fromLane="0" toLane="1" dir="L" state="m"/>
    <connection from=":183_4" to="-228" fromLane="1" toLane="2" via=":183_17_1" dir="L" state="m"/>
    <connection from=":183_17" to="-228" fromLane="1" toLane="2" dir="L" state="m"/>
    <connection from=":183_6" to="270" fromLane="0" toLane="1" via=":183_18_0" dir="l" state="m"/>
    <connection from=":183_18" to="270" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":183_7" to="-184" fromLane="0" toLane="1" via=":183_19_0" dir="r" state="m"/>
    <connection from=":183_19" to="-184" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":183_8" to="248" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":183_8" to="248" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":183_10" to="-228" fromLane="0" toLane="2" via=":183_20_0" dir="l" state="m"/>
    <connection from=":183_20" to="-228" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":183_11" to="270" fromLane="0" toLane="1" via=":183_21_0" dir="r" state="m"/>
    <connection from=":183_21" to="270" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":183_12" to="-184" fromLane="0" toLane="1" via=":183_22_0" dir="R" state="m"/>
    <connection from=":183_22" to="-184" fromLane="0" toLane="1" dir="R" state="m"/>
    <connection from=":183_13" to="248" fromLane="0" toLane="2" via=":183_23_0" dir="l" state="m"/>
    <connection from=":183_23" to="248" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":187_0" to="271" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":187_1" to="-188" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":187_1" to="-188" fromLane="1" toLane="2" dir="r" state="M"/>
    <connection from=":189_0" to="278" fromLane="0" toLane="1" via=":189_13_0" dir="r" state="m"/>
    <connection from=":189_13" to="278" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":189_1" to="274" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":189_2" to="284" fromLane="0" toLane="2" via=":189_14_0" dir="l" state="m"/>
    <connection from=":189_14" to="284" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":189_3" to="-190" fromLane="0" toLane="1" via=":189_15_0" dir="r" state="m"/>
    <connection from=":189_15" to="-190" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":189_4" to="278" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":189_5" to="274" fromLane="0" toLane="1" via=":189_16_0" dir="l" state="m"/>
    <connection from=":189_16" to="274" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":189_6" to="284" fromLane="0" toLane="1" via=":189_17_0" dir="r" state="m"/>
    <connection from=":189_17" to="284" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":189_7" to="-190" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":189_8" to="278" fromLane="0" toLane="1" via=":189_18_0" dir="l" state="m"/>
    <connection from=":189_18" to="278" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":189_9" to="274" fromLane="0" toLane="1" via=":189_19_0" dir="r" state="m"/>
    <connection from=":189_19" to="274" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":189_10" to="284" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":189_10" to="284" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":189_12" to="-190" fromLane="0" toLane="1" via=":189_20_0" dir="l" state="m"/>
    <connection from=":189_20" to="-190" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":191_0" to="-808" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":191_0" to="-808" fromLane="1" toLane="2" dir="l" state="M"/>
    <connection from=":191_2" to="-192" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":199_0" to="-200" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":199_1" to="286" fromLane="0" toLane="2" via=":199_6_0" dir="l" state="m"/>
    <connection from=":199_6" to="286" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":199_2" to="936" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":199_3" to="-200" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":199_4" to="286" fromLane="0" toLane="1" via=":199_7_0" dir="r" state="m"/>
    <connection from=":199_7" to="286" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":199_5" to="936" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":2_0" to="41" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":2_0" to="41" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":2_2" to="37" fromLane="0" toLane="1" via=":2_7_0" dir="l" state="m"/>
    <connection from=":2_7" to="37" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":2_3" to="-3" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":2_4" to="41" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":2_5" to="37" fromLane="0" toLane="1" via=":2_8_0" dir="r" state="m"/>
    <connection from=":2_8" to="37" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":2_6" to="-3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":204_0" to="-205" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":204_0" to="-205" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":204_2" to="-309" fromLane="0" toLane="2" via=":204_7_0" dir="l" state="m"/>
    <connection from=":204_7" to="-309" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":204_3" to="-911" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":204_4" to="-205" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":204_5" to="-309" fromLane="0" toLane="1" via=":204_8_0" dir="r" state="m"/>
    <connection from=":204_8" to="-309" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":204_6" to="-911" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":220_0" to="298" fromLane="0" toLane="1" via=":220_7_0" dir="r" state="m"/>
    <connection from=":220_7" to="298" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":220_1" to="-290" fromLane="0" toLane="1" via=":220_8_0" dir="l" state="m"/>
    <connection from=":220_8" to="-290" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":220_2" to="-221" fromLane="0" toLane="1" via=":220_9_0" dir="r" state="m"/>
    <connection from=":220_9" to="-221" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":220_3" to="298" fromLane="0" toLane="2" via=":220_10_0" dir="l" state="m"/>
    <connection from=":220_10" to="298" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":220_4" to="-290" fromLane="0" toLane="1" via=":220_11_0" dir="r" state="m"/>
    <connection from=":220_11" to="-290" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":220_5" to="-221" fromLane="0" toLane="1" via=":220_12_0" dir="l" state="m"/>
    <connection from=":220_12" to="-221" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":220_5" to="-221" fromLane="1" toLane="2" via=":220_12_1" dir="l" state="m"/>
    <connection from=":220_12" to="-221" fromLane="1" toLane="2" dir="l" state="m"/>
    <connection from=":239_0" to="-240" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":239_1" to="304" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":239_1" to="304" fromLane="1" toLane="2" dir="l" state="M"/>
    <connection from=":247_0" to="309" fromLane="0" toLane="1" via=":247_12_0" dir="r" state="m"/>
    <connection from=":247_12" to="309" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":247_1" to="-248" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":247_2" to="311" fromLane="0" toLane="1" via=":247_13_0" dir="l" state="m"/>
    <connection from=":247_13" to="311" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":247_3" to="323" fromLane="0" toLane="1" via=":247_14_0" dir="r" state="m"/>
    <connection from=":247_14" to="323" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":247_4" to="309" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":247_5" to="-248" fromLane="0" toLane="1" via=":247_15_0" dir="l" state="m"/>
    <connection from=":247_15" to="-248" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":247_6" to="311" fromLane="0" toLane="1" via=":247_16_0" dir="r" state="m"/>
    <connection from=":247_16" to="311" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":247_7" to="323" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":247_8" to="309" fromLane="0" toLane="1" via=":247_17_0" dir="l" state="m"/>
    <connection from=":247_17" to="309" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":247_9" to="-248" fromLane="0" toLane="1" via=":247_18_0" dir="r" state="m"/>
    <connection from=":247_18" to="-248" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":247_10" to="311" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":247_11" to="323" fromLane="0" toLane="1" via=":247_19_0" dir="l" state="m"/>
    <connection from=":247_19" to="323" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":269_0" to="-304" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":269_0" to="-304" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":269_2" to="-270" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":269_2" to="-270" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":273_0" to="-920" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":273_0" to="-920" fromLane="1" toLane="2" dir="l" state="M"/>
    <connection from=":273_2" to="-274" fromLane="0" toLane="1" via=":273_4_0" dir="r" state="m"/>
    <connection from=":273_4" to="-274" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":273_2" to="-274" fromLane="1" toLane="2" via=":273_4_1" dir="r" state="m"/>
    <connection from=":273_4" to="-274" fromLane="1" toLane="2" dir="r" state="m"/>
    <connection from=":277_0" to="-307" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":277_1" to="-278" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":277_1" to="-278" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":283_0" to="-284" fromLane="0" toLane="1" via=":283_8_0" dir="r" state="m"/>
    <connection from=":283_8" to="-284" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":283_1" to="329" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":283_1" to="329" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":283_3" to="-286" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":283_4" to="-284" fromLane="0" toLane="2" via=":283_9_0" dir="l" state="m"/>
    <connection from=":283_9" to="-284" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":283_5" to="329" fromLane="0" toLane="1" via=":283_10_0" dir="r" state="m"/>
    <connection from=":283_10" to="329" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":283_5" to="329" fromLane="1" toLane="2" via=":283_10_1" dir="r" state="m"/>
    <connection from=":283_10" to="329" fromLane="1" toLane="2" dir="r" state="m"/>
    <connection from=":283_7" to="-286" fromLane="0" toLane="1" via=":283_11_0" dir="l" state="m"/>
    <connection from=":283_11" to="-286" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":297_0" to="346" fromLane="0" toLane="1" via=":297_15_0" dir="r" state="m"/>
    <connection from=":297_15" to="346" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":297_1" to="412" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":297_1" to="412" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":297_3" to="-298" fromLane="0" toLane="2" via=":297_16_0" dir="l" state="m"/>
    <connection from=":297_16" to="-298" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":297_4" to="354" fromLane="0" toLane="1" via=":297_17_0" dir="r" state="m"/>
    <connection from=":297_17" to="354" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":297_5" to="346" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":297_5" to="346" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":297_7" to="412" fromLane="0" toLane="2" via=":297_18_0" dir="l" state="m"/>
    <connection from=":297_18" to="412" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":297_8" to="-298" fromLane="0" toLane="1" via=":297_19_0" dir="r" state="m"/>
    <connection from=":297_19" to="-298" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":297_9" to="354" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":297_10" to="346" fromLane="0" toLane="2" via=":297_20_0" dir="l" state="m"/>
    <connection from=":297_20" to="346" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":297_11" to="412" fromLane="0" toLane="1" via=":297_21_0" dir="r" state="m"/>
    <connection from=":297_21" to="412" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":297_12" to="-298" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":297_12" to="-298" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":297_14" to="354" fromLane="0" toLane="1" via=":297_22_0" dir="l" state="m"/>
    <connection from=":297_22" to="354" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":310_0" to="550" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":310_1" to="524" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":310_2" to="582" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":310_3" to="-311" fromLane="0" toLane="1" via=":310_13_0" dir="r" state="m"/>
    <connection from=":310_13" to="-311" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":310_4" to="550" fromLane="0" toLane="2" dir="s" state="M"/>
    <connection from=":310_5" to="524" fromLane="0" toLane="1" via=":310_14_0" dir="l" state="m"/>
    <connection from=":310_14" to="524" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":310_6" to="582" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":310_7" to="-311" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":310_7" to="-311" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":310_9" to="550" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":310_10" to="524" fromLane="0" toLane="1" via=":310_15_0" dir="r" state="m"/>
    <connection from=":310_15" to="524" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":310_11" to="582" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":310_12" to="-311" fromLane="0" toLane="2" via=":310_16_0" dir="l" state="m"/>
    <connection from=":310_16" to="-311" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":322_0" to="587" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":322_1" to="-323" fromLane="0" toLane="1" via=":322_6_0" dir="l" state="m"/>
    <connection from=":322_6" to="-323" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":322_2" to="583" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":322_3" to="587" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":322_4" to="-323" fromLane="0" toLane="1" via=":322_7_0" dir="r" state="m"/>
    <connection from=":322_7" to="-323" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":322_5" to="583" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":328_0" to="-329" fromLane="0" toLane="1" via=":328_6_0" dir="r" state="m"/>
    <connection from=":328_6" to="-329" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":328_1" to="593" fromLane="0" toLane="1" via=":328_7_0" dir="R" state="m"/>
    <connection from=":328_7" to="593" fromLane="0" toLane="1" dir="R" state="m"/>
    <connection from=":328_2" to="595" fromLane="0" toLane="1" via=":328_8_0" dir="L" state="m"/>
    <connection from=":328_8" to="595" fromLane="0" toLane="1" dir="L" state="m"/>
    <connection from=":328_3" to="-329" fromLane="0" toLane="1" via=":328_9_0" dir="l" state="m"/>
    <connection from=":328_9" to="-329" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":328_4" to="593" fromLane="0" toLane="1" via=":328_10_0" dir="r" state="m"/>
    <connection from=":328_10" to="593" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":328_5" to="595" fromLane="0" toLane="1" via=":328_11_0" dir="l" state="m"/>
    <connection from=":328_11" to="595" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":335_0" to="604" fromLane="0" toLane="1" via=":335_13_0" dir="r" state="m"/>
    <connection from=":335_13" to="604" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":335_1" to="614" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":335_1" to="614" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":335_3" to="666" fromLane="0" toLane="1" via=":335_14_0" dir="l" state="m"/>
    <connection from=":335_14" to="666" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":335_4" to="-336" fromLane="0" toLane="1" via=":335_15_0" dir="r" state="m"/>
    <connection from=":335_15" to="-336" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":335_5" to="604" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":335_6" to="614" fromLane="0" toLane="2" via=":335_16_0" dir="l" state="m"/>
    <connection from=":335_16" to="614" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":335_7" to="666" fromLane="0" toLane="1" via=":335_17_0" dir="r" state="m"/>
    <connection from=":335_17" to="666" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":335_8" to="-336" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":335_9" to="604" fromLane="0" toLane="1" via=":335_18_0" dir="l" state="m"/>
    <connection from=":335_18" to="604" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":335_10" to="614" fromLane="0" toLane="1" via=":335_19_0" dir="r" state="m"/>
    <connection from=":335_19" to="614" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":335_11" to="666" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":335_12" to="-336" fromLane="0" toLane="1" via=":335_20_0" dir="l" state="m"/>
    <connection from=":335_20" to="-336" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":34_0" to="56" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":34_1" to="58" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":34_1" to="58" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":34_3" to="-35" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":34_4" to="56" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":34_5" to="58" fromLane="0" toLane="1" via=":34_8_0" dir="r" state="m"/>
    <connection from=":34_8" to="58" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":34_5" to="58" fromLane="1" toLane="2" via=":34_8_1" dir="r" state="m"/>
    <connection from=":34_8" to="58" fromLane="1" toLane="2" dir="r" state="m"/>
    <connection from=":34_7" to="-35" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":345_0" to="678" fromLane="0" toLane="1" via=":345_13_0" dir="r" state="m"/>
    <connection from=":345_13" to="678" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":345_1" to="-518" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":345_2" to="-346" fromLane="0" toLane="1" via=":345_14_0" dir="l" state="m"/>
    <connection from=":345_14" to="-346" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":345_3" to="682" fromLane="0" toLane="1" via=":345_15_0" dir="r" state="m"/>
    <connection from=":345_15" to="682" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":345_4" to="678" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":345_5" to="-518" fromLane="0" toLane="1" via=":345_16_0" dir="l" state="m"/>
    <connection from=":345_16" to="-518" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":345_6" to="-346" fromLane="0" toLane="1" via=":345_17_0" dir="r" state="m"/>
    <connection from=":345_17" to="-346" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":345_7" to="682" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":345_7" to="682" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":345_9" to="678" fromLane="0" toLane="1" via=":345_18_0" dir="l" state="m"/>
    <connection from=":345_18" to="678" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":345_10" to="-518" fromLane="0" toLane="1" via=":345_19_0" dir="r" state="m"/>
    <connection from=":345_19" to="-518" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":345_11" to="-346" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":345_12" to="682" fromLane="0" toLane="2" via=":345_20_0" dir="l" state="m"/>
    <connection from=":345_20" to="682" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":353_0" to="688" fromLane="0" toLane="1" via=":353_14_0" dir="r" state="m"/>
    <connection from=":353_14" to="688" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":353_1" to="-354" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":353_1" to="-354" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":353_3" to="684" fromLane="0" toLane="2" via=":353_15_0" dir="l" state="m"/>
    <connection from=":353_15" to="684" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":353_4" to="696" fromLane="0" toLane="1" via=":353_16_0" dir="r" state="m"/>
    <connection from=":353_16" to="696" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":353_5" to="688" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":353_6" to="-354" fromLane="0" toLane="2" via=":353_17_0" dir="l" state="m"/>
    <connection from=":353_17" to="-354" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":353_7" to="684" fromLane="0" toLane="1" via=":353_18_0" dir="r" state="m"/>
    <connection from=":353_18" to="684" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":353_8" to="696" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":353_9" to="688" fromLane="0" toLane="1" via=":353_19_0" dir="l" state="m"/>
    <connection from=":353_19" to="688" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":353_10" to="-354" fromLane="0" toLane="1" via=":353_20_0" dir="r" state="m"/>
    <connection from=":353_20" to="-354" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":353_11" to="684" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":353_11" to="684" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":353_13" to="696" fromLane="0" toLane="1" via=":353_21_0" dir="l" state="m"/>
    <connection from=":353_21" to="696" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":36_0" to="-56" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":36_0" to="-56" fromLane="1" toLane="2" dir="l" state="M"/>
    <connection from=":36_2" to="-37" fromLane="0" toLane="1" via=":36_3_0" dir="r" state="m"/>
    <connection from=":36_3" to="-37" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":40_0" to="-41" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":40_0" to="-41" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":40_2" to="518" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":411_0" to="697" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":411_1" to="-412" fromLane="0" toLane="1" via=":411_3_0" dir="r" state="m"/>
    <connection from=":411_3" to="-412" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":411_1" to="-412" fromLane="1" toLane="2" via=":411_3_1" dir="r" state="m"/>
    <connection from=":411_3" to="-412" fromLane="1" toLane="2" dir="r" state="m"/>
    <connection from=":42_0" to="-43" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":42_0" to="-43" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":42_2" to="240" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":42_2" to="240" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":44_0" to="336" fromLane="0" toLane="1" via=":44_8_0" dir="r" state="m"/>
    <connection from=":44_8" to="336" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":44_0" to="336" fromLane="1" toLane="2" via=":44_8_1" dir="r" state="m"/>
    <connection from=":44_8" to="336" fromLane="1" toLane="2" dir="r" state="m"/>
    <connection from=":44_2" to="91" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":44_3" to="-45" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":44_3" to="-45" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":44_5" to="336" fromLane="0" toLane="2" via=":44_9_0" dir="l" state="m"/>
    <connection from=":44_9" to="336" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":44_6" to="91" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":44_7" to="-45" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":50_0" to="-697" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":50_1" to="-51" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":50_2" to="290" fromLane="0" toLane="1" via=":50_7_0" dir="r" state="m"/>
    <connection from=":50_7" to="290" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":50_3" to="-697" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":50_3" to="-697" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":50_5" to="-51" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":50_6" to="290" fromLane="0" toLane="2" via=":50_8_0" dir="l" state="m"/>
    <connection from=":50_8" to="290" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":54_0" to="-55" fromLane="0" toLane="1" via=":54_7_0" dir="r" state="m"/>
    <connection from=":54_7" to="-55" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":54_0" to="-55" fromLane="1" toLane="2" via=":54_7_1" dir="r" state="m"/>
    <connection from=":54_7" to="-55" fromLane="1" toLane="2" dir="r" state="m"/>
    <connection from=":54_2" to="228" fromLane="0" toLane="2" via=":54_8_0" dir="l" state="m"/>
    <connection from=":54_8" to="228" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":54_3" to="176" fromLane="0" toLane="1" via=":54_9_0" dir="r" state="m"/>
    <connection from=":54_9" to="176" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":54_4" to="-55" fromLane="0" toLane="2" via=":54_10_0" dir="l" state="m"/>
    <connection from=":54_10" to="-55" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":54_5" to="228" fromLane="0" toLane="1" via=":54_11_0" dir="r" state="m"/>
    <connection from=":54_11" to="228" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":54_6" to="176" fromLane="0" toLane="1" via=":54_12_0" dir="l" state="m"/>
    <connection from=":54_12" to="176" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":549_0" to="808" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":549_1" to="-550" fromLane="0" toLane="1" via=":549_2_0" dir="r" state="m"/>
    <connection from=":549_2" to="-550" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":581_0" to="-583" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":581_0" to="-583" fromLane="1" toLane="2" dir="l" state="M"/>
    <connection from=":581_2" to="-582" fromLane="0" toLane="1" via=":581_3_0" dir="r" state="m"/>
    <connection from=":581_3" to="-582" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":586_0" to="911" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":586_1" to="-587" fromLane="0" toLane="1" via=":586_6_0" dir="l" state="m"/>
    <connection from=":586_6" to="-587" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":586_2" to="915" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":586_3" to="911" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":586_4" to="-587" fromLane="0" toLane="1" via=":586_7_0" dir="r" state="m"/>
    <connection from=":586_7" to="-587" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":586_5" to="915" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":592_0" to="920" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":592_1" to="928" fromLane="0" toLane="1" via=":592_6_0" dir="l" state="m"/>
    <connection from=":592_6" to="928" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":592_2" to="-593" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":592_3" to="920" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":592_4" to="928" fromLane="0" toLane="1" via=":592_7_0" dir="r" state="m"/>
    <connection from=":592_7" to="928" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":592_5" to="-593" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":594_0" to="-595" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":594_1" to="930" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":594_2" to="934" fromLane="0" toLane="1" via=":594_7_0" dir="r" state="m"/>
    <connection from=":594_7" to="934" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":594_3" to="-595" fromLane="0" toLane="2" dir="s" state="M"/>
    <connection from=":594_4" to="930" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":594_4" to="930" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":594_6" to="934" fromLane="0" toLane="2" via=":594_8_0" dir="l" state="m"/>
    <connection from=":594_8" to="934" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":665_0" to="-666" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":665_0" to="-666" fromLane="1" toLane="2" dir="l" state="M"/>
    <connection from=":665_2" to="942" fromLane="0" toLane="1" via=":665_4_0" dir="r" state="m"/>
    <connection from=":665_4" to="942" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":665_2" to="942" fromLane="1" toLane="2" via=":665_4_1" dir="r" state="m"/>
    <connection from=":665_4" to="942" fromLane="1" toLane="2" dir="r" state="m"/>
    <connection from=":8_0" to="-9" fromLane="0" toLane="1" via=":8_9_0" dir="r" state="m"/>
    <connection from=":8_9" to="-9" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":8_0" to="-9" fromLane="1" toLane="2" via=":8_9_1" dir="r" state="m"/>
    <connection from=":8_9" to="-9" fromLane="1" toLane="2" dir="r" state="m"/>
    <connection from=":8_2" to="45" fromLane="0" toLane="2" via=":8_10_0" dir="l" state="m"/>
    <connection from=":8_10" to="45" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":8_3" to="43" fromLane="0" toLane="1" via=":8_11_0" dir="r" state="m"/>
    <connection from=":8_11" to="43" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":8_4" to="-9" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":8_4" to="-9" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":8_6" to="45" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":8_6" to="45" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":8_8" to="43" fromLane="0" toLane="1" via=":8_12_0" dir="l" state="m"/>
    <connection from=":8_12" to="43" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":90_0" to="-91" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":90_1" to="100" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":90_2" to="122" fromLane="0" toLane="1" via=":90_7_0" dir="r" state="m"/>
    <connection from=":90_7" to="122" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":90_3" to="-91" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":90_4" to="100" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":90_4" to="100" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":90_6" to="122" fromLane="0" toLane="2" via=":90_8_0" dir="l" state="m"/>
    <connection from=":90_8" to="122" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":933_0" to="-936" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":933_1" to="-934" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":99_0" to="-100" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":99_1" to="307" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":99_1" to="307" fromLane="1" toLane="2" dir="s" state="M"/>

    <connection from=":1_c0" to=":1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1_c1" to=":1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1_c2" to=":1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1_c3" to=":1_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1_w0" to=":1_c3" fromLane="0" toLane="0" tl="1" linkIndex="17" dir="s" state="M"/>
    <connection from=":1_w0" to="35" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-3" to=":1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1_w1" to=":1_c0" fromLane="0" toLane="0" tl="1" linkIndex="14" dir="s" state="M"/>
    <connection from=":1_w1" to="3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-11" to=":1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1_w2" to=":1_c1" fromLane="0" toLane="0" tl="1" linkIndex="15" dir="s" state="M"/>
    <connection from=":1_w2" to="11" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-9" to=":1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1_w3" to=":1_c2" fromLane="0" toLane="0" tl="1" linkIndex="16" dir="s" state="M"/>
    <connection from=":1_w3" to="9" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-35" to=":1_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":10_c0" to=":10_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":10_c1" to=":10_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":10_c2" to=":10_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":10_w0" to=":10_c2" fromLane="0" toLane="0" tl="10" linkIndex="9" dir="s" state="M"/>
    <connection from=":10_w0" to="51" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-55" to=":10_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":10_w1" to=":10_c0" fromLane="0" toLane="0" tl="10" linkIndex="7" dir="s" state="M"/>
    <connection from=":10_w1" to="55" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="11" to=":10_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":10_w2" to=":10_c1" fromLane="0" toLane="0" tl="10" linkIndex="8" dir="s" state="M"/>
    <connection from=":10_w2" to="-11" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-51" to=":10_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":121_c0" to=":121_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":121_c1" to=":121_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":121_c2" to=":121_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":121_w0" to=":121_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":121_w0" to="-122" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="271" to=":121_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":121_w1" to=":121_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":121_w1" to="-271" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-150" to=":121_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":121_w2" to=":121_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":121_w2" to="150" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="122" to=":121_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":149_c0" to=":149_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":149_c1" to=":149_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":149_c2" to=":149_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":149_w0" to=":149_c2" fromLane="0" toLane="0" tl="149" linkIndex="8" dir="s" state="M"/>
    <connection from=":149_w0" to="-150" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-163" to=":149_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":149_w1" to=":149_c0" fromLane="0" toLane="0" tl="149" linkIndex="6" dir="s" state="M"/>
    <connection from=":149_w1" to="163" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-171" to=":149_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":149_w2" to=":149_c1" fromLane="0" toLane="0" tl="149" linkIndex="7" dir="s" state="M"/>
    <connection from=":149_w2" to="171" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="150" to=":149_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":162_c0" to=":162_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":162_c1" to=":162_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":162_c2" to=":162_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":162_w0" to=":162_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":162_w0" to="184" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="163" to=":162_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":162_w1" to=":162_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":162_w1" to="-163" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-188" to=":162_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":162_w2" to=":162_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":162_w2" to="188" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-184" to=":162_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":170_c0" to=":170_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":170_c1" to=":170_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":170_c2" to=":170_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":170_c3" to=":170_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":170_w0" to=":170_c3" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":170_w0" to="-171" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-192" to=":170_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":170_w1" to=":170_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":170_w1" to="192" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-200" to=":170_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":170_w2" to=":170_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":170_w2" to="200" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-190" to=":170_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":170_w3" to=":170_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":170_w3" to="190" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="171" to=":170_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":175_c0" to=":175_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":175_c1" to=":175_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":175_c2" to=":175_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":175_c3" to=":175_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":175_w0" to=":175_c3" fromLane="0" toLane="0" tl="175" linkIndex="17" dir="s" state="M"/>
    <connection from=":175_w0" to="221" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-227" to=":175_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":175_w1" to=":175_c0" fromLane="0" toLane="0" tl="175" linkIndex="14" dir="s" state="M"/>
    <connection from=":175_w1" to="227" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-205" to=":175_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":175_w2" to=":175_c1" fromLane="0" toLane="0" tl="175" linkIndex="15" dir="s" state="M"/>
    <connection from=":175_w2" to="205" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="176" to=":175_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":175_w3" to=":175_c2" fromLane="0" toLane="0" tl="175" linkIndex="16" dir="s" state="M"/>
    <connection from=":175_w3" to="-176" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-221" to=":175_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":183_c0" to=":183_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":183_c1" to=":183_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":183_c2" to=":183_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":183_c3" to=":183_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":183_w0" to=":183_c3" fromLane="0" toLane="0" tl="183" linkIndex="17" dir="s" state="M"/>
    <connection from=":183_w0" to="-228" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-248" to=":183_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":183_w1" to=":183_c0" fromLane="0" toLane="0" tl="183" linkIndex="14" dir="s" state="M"/>
    <connection from=":183_w1" to="248" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="184" to=":183_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":183_w2" to=":183_c1" fromLane="0" toLane="0" tl="183" linkIndex="15" dir="s" state="M"/>
    <connection from=":183_w2" to="-184" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-270" to=":183_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":183_w3" to=":183_c2" fromLane="0" toLane="0" tl="183" linkIndex="16" dir="s" state="M"/>
    <connection from=":183_w3" to="270" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="228" to=":183_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":187_c0" to=":187_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":187_w0" to="271" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="188" to=":187_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":187_w1" to=":187_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":187_w1" to="-188" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-271" to=":187_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":189_c0" to=":189_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":189_c1" to=":189_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":189_c2" to=":189_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":189_c3" to=":189_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":189_w0" to=":189_c3" fromLane="0" toLane="0" tl="189" linkIndex="16" dir="s" state="M"/>
    <connection from=":189_w0" to="278" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="190" to=":189_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":189_w1" to=":189_c0" fromLane="0" toLane="0" tl="189" linkIndex="13" dir="s" state="M"/>
    <connection from=":189_w1" to="-190" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-284" to=":189_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":189_w2" to=":189_c1" fromLane="0" toLane="0" tl="189" linkIndex="14" dir="s" state="M"/>
    <connection from=":189_w2" to="284" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-274" to=":189_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":189_w3" to=":189_c2" fromLane="0" toLane="0" tl="189" linkIndex="15" dir="s" state="M"/>
    <connection from=":189_w3" to="274" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-278" to=":189_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":191_c0" to=":191_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":191_w0" to="-808" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="192" to=":191_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":191_w1" to=":191_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":191_w1" to="-192" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="808" to=":191_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":199_c0" to=":199_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":199_c1" to=":199_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":199_c2" to=":199_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":199_w0" to=":199_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":199_w0" to="-200" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-936" to=":199_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":199_w1" to=":199_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":199_w1" to="936" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-286" to=":199_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":199_w2" to=":199_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":199_w2" to="286" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="200" to=":199_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2_c0" to=":2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2_c1" to=":2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2_c2" to=":2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2_w0" to=":2_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":2_w0" to="41" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="3" to=":2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2_w1" to=":2_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":2_w1" to="-3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-37" to=":2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2_w2" to=":2_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":2_w2" to="37" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-41" to=":2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":204_c0" to=":204_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":204_c1" to=":204_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":204_c2" to=":204_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":204_w0" to=":204_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":204_w0" to="-205" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="911" to=":204_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":204_w1" to=":204_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":204_w1" to="-911" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="309" to=":204_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":204_w2" to=":204_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":204_w2" to="-309" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="205" to=":204_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":220_c0" to=":220_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":220_c1" to=":220_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":220_c2" to=":220_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":220_w0" to=":220_c2" fromLane="0" toLane="0" tl="220" linkIndex="9" dir="s" state="M"/>
    <connection from=":220_w0" to="298" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="221" to=":220_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":220_w1" to=":220_c0" fromLane="0" toLane="0" tl="220" linkIndex="7" dir="s" state="M"/>
    <connection from=":220_w1" to="-221" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="290" to=":220_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":220_w2" to=":220_c1" fromLane="0" toLane="0" tl="220" linkIndex="8" dir="s" state="M"/>
    <connection from=":220_w2" to="-290" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-298" to=":220_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":226_w0" to="-227" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="227" to=":226_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":239_c0" to=":239_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":239_w0" to="-240" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-304" to=":239_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":239_w1" to=":239_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":239_w1" to="304" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="240" to=":239_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":247_c0" to=":247_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":247_c1" to=":247_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":247_c2" to=":247_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":247_c3" to=":247_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":247_w0" to=":247_c3" fromLane="0" toLane="0" tl="247" linkIndex="15" dir="s" state="M"/>
    <connection from=":247_w0" to="309" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-323" to=":247_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":247_w1" to=":247_c0" fromLane="0" toLane="0" tl="247" linkIndex="12" dir="s" state="M"/>
    <connection from=":247_w1" to="323" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-311" to=":247_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":247_w2" to=":247_c1" fromLane="0" toLane="0" tl="247" linkIndex="13" dir="s" state="M"/>
    <connection from=":247_w2" to="311" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="248" to=":247_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":247_w3" to=":247_c2" fromLane="0" toLane="0" tl="247" linkIndex="14" dir="s" state="M"/>
    <connection from=":247_w3" to="-248" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-309" to=":247_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":269_c0" to=":269_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":269_w0" to="-304" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="270" to=":269_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":269_w1" to=":269_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":269_w1" to="-270" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="304" to=":269_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":273_c0" to=":273_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":273_w0" to="-920" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="274" to=":273_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":273_w1" to=":273_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":273_w1" to="-274" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="920" to=":273_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":277_c0" to=":277_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":277_w0" to="-307" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="278" to=":277_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":277_w1" to=":277_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":277_w1" to="-278" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="307" to=":277_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":283_c0" to=":283_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":283_c1" to=":283_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":283_c2" to=":283_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":283_w0" to=":283_c2" fromLane="0" toLane="0" tl="283" linkIndex="10" dir="s" state="M"/>
    <connection from=":283_w0" to="-284" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="286" to=":283_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":283_w1" to=":283_c0" fromLane="0" toLane="0" tl="283" linkIndex="8" dir="s" state="M"/>
    <connection from=":283_w1" to="-286" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-329" to=":283_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":283_w2" to=":283_c1" fromLane="0" toLane="0" tl="283" linkIndex="9" dir="s" state="M"/>
    <connection from=":283_w2" to="329" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="284" to=":283_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":297_c0" to=":297_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":297_c1" to=":297_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":297_c2" to=":297_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":297_c3" to=":297_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":297_w0" to=":297_c3" fromLane="0" toLane="0" tl="297" linkIndex="18" dir="s" state="M"/>
    <connection from=":297_w0" to="346" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-354" to=":297_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":297_w1" to=":297_c0" fromLane="0" toLane="0" tl="297" linkIndex="15" dir="s" state="M"/>
    <connection from=":297_w1" to="354" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="298" to=":297_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":297_w2" to=":297_c1" fromLane="0" toLane="0" tl="297" linkIndex="16" dir="s" state="M"/>
    <connection from=":297_w2" to="-298" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-412" to=":297_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":297_w3" to=":297_c2" fromLane="0" toLane="0" tl="297" linkIndex="17" dir="s" state="M"/>
    <connection from=":297_w3" to="412" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-346" to=":297_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":310_c0" to=":310_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":310_c1" to=":310_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":310_c2" to=":310_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":310_c3" to=":310_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":310_w0" to=":310_c3" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":310_w0" to="550" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="311" to=":310_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":310_w1" to=":310_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":310_w1" to="-311" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-582" to=":310_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":310_w2" to=":310_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":310_w2" to="582" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-524" to=":310_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":310_w3" to=":310_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":310_w3" to="524" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-550" to=":310_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":322_c0" to=":322_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":322_c1" to=":322_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":322_c2" to=":322_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":322_w0" to=":322_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":322_w0" to="587" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-583" to=":322_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":322_w1" to=":322_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":322_w1" to="583" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="323" to=":322_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":322_w2" to=":322_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":322_w2" to="-323" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-587" to=":322_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":328_c0" to=":328_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":328_c1" to=":328_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":328_c2" to=":328_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":328_w0" to=":328_c2" fromLane="0" toLane="0" tl="328" linkIndex="8" dir="s" state="M"/>
    <connection from=":328_w0" to="-329" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-595" to=":328_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":328_w1" to=":328_c0" fromLane="0" toLane="0" tl="328" linkIndex="6" dir="s" state="M"/>
    <connection from=":328_w1" to="595" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-593" to=":328_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":328_w2" to=":328_c1" fromLane="0" toLane="0" tl="328" linkIndex="7" dir="s" state="M"/>
    <connection from=":328_w2" to="593" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="329" to=":328_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":335_c0" to=":335_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":335_c1" to=":335_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":335_c2" to=":335_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":335_c3" to=":335_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":335_w0" to=":335_c3" fromLane="0" toLane="0" tl="335" linkIndex="16" dir="s" state="M"/>
    <connection from=":335_w0" to="604" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="336" to=":335_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":335_w1" to=":335_c0" fromLane="0" toLane="0" tl="335" linkIndex="13" dir="s" state="M"/>
    <connection from=":335_w1" to="-336" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-666" to=":335_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":335_w2" to=":335_c1" fromLane="0" toLane="0" tl="335" linkIndex="14" dir="s" state="M"/>
    <connection from=":335_w2" to="666" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-614" to=":335_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":335_w3" to=":335_c2" fromLane="0" toLane="0" tl="335" linkIndex="15" dir="s" state="M"/>
    <connection from=":335_w3" to="614" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-604" to=":335_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":34_c0" to=":34_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":34_c1" to=":34_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":34_c2" to=":34_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":34_w0" to=":34_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":34_w0" to="56" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="35" to=":34_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":34_w1" to=":34_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":34_w1" to="-35" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-58" to=":34_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":34_w2" to=":34_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":34_w2" to="58" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-56" to=":34_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":345_c0" to=":345_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":345_c1" to=":345_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":345_c2" to=":345_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":345_c3" to=":345_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":345_w0" to=":345_c3" fromLane="0" toLane="0" tl="345" linkIndex="16" dir="s" state="M"/>
    <connection from=":345_w0" to="678" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-682" to=":345_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":345_w1" to=":345_c0" fromLane="0" toLane="0" tl="345" linkIndex="13" dir="s" state="M"/>
    <connection from=":345_w1" to="682" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="346" to=":345_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":345_w2" to=":345_c1" fromLane="0" toLane="0" tl="345" linkIndex="14" dir="s" state="M"/>
    <connection from=":345_w2" to="-346" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="518" to=":345_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":345_w3" to=":345_c2" fromLane="0" toLane="0" tl="345" linkIndex="15" dir="s" state="M"/>
    <connection from=":345_w3" to="-518" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-678" to=":345_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":353_c0" to=":353_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":353_c1" to=":353_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":353_c2" to=":353_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":353_c3" to=":353_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":353_w0" to=":353_c3" fromLane="0" toLane="0" tl="353" linkIndex="17" dir="s" state="M"/>
    <connection from=":353_w0" to="688" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-696" to=":353_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":353_w1" to=":353_c0" fromLane="0" toLane="0" tl="353" linkIndex="14" dir="s" state="M"/>
    <connection from=":353_w1" to="696" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-684" to=":353_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":353_w2" to=":353_c1" fromLane="0" toLane="0" tl="353" linkIndex="15" dir="s" state="M"/>
    <connection from=":353_w2" to="684" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="354" to=":353_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":353_w3" to=":353_c2" fromLane="0" toLane="0" tl="353" linkIndex="16" dir="s" state="M"/>
    <connection from=":353_w3" to="-354" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-688" to=":353_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":36_c0" to=":36_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":36_w0" to="-56" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="37" to=":36_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":36_w1" to=":36_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":36_w1" to="-37" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="56" to=":36_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":40_c0" to=":40_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":40_w0" to="-41" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-518" to=":40_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":40_w1" to=":40_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":40_w1" to="518" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="41" to=":40_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":411_c0" to=":411_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":411_w0" to="697" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="412" to=":411_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":411_w1" to=":411_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":411_w1" to="-412" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-697" to=":411_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":42_c0" to=":42_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":42_w0" to="-43" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-240" to=":42_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":42_w1" to=":42_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":42_w1" to="240" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="43" to=":42_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":44_c0" to=":44_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":44_c1" to=":44_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":44_c2" to=":44_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":44_w0" to=":44_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":44_w0" to="336" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="45" to=":44_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":44_w1" to=":44_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":44_w1" to="-45" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-91" to=":44_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":44_w2" to=":44_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":44_w2" to="91" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-336" to=":44_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":50_c0" to=":50_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":50_c1" to=":50_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":50_c2" to=":50_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":50_w0" to=":50_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":50_w0" to="-697" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-290" to=":50_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":50_w1" to=":50_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":50_w1" to="290" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="51" to=":50_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":50_w2" to=":50_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":50_w2" to="-51" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="697" to=":50_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":523_w0" to="-524" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="524" to=":523_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":54_c0" to=":54_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":54_c1" to=":54_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":54_c2" to=":54_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":54_w0" to=":54_c2" fromLane="0" toLane="0" tl="54" linkIndex="9" dir="s" state="M"/>
    <connection from=":54_w0" to="-55" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-176" to=":54_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":54_w1" to=":54_c0" fromLane="0" toLane="0" tl="54" linkIndex="7" dir="s" state="M"/>
    <connection from=":54_w1" to="176" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-228" to=":54_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":54_w2" to=":54_c1" fromLane="0" toLane="0" tl="54" linkIndex="8" dir="s" state="M"/>
    <connection from=":54_w2" to="228" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="55" to=":54_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":549_c0" to=":549_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":549_w0" to="808" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="550" to=":549_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":549_w1" to=":549_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":549_w1" to="-550" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-808" to=":549_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":57_w0" to="-58" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="58" to=":57_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":581_c0" to=":581_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":581_w0" to="-583" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="582" to=":581_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":581_w1" to=":581_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":581_w1" to="-582" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="583" to=":581_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":586_c0" to=":586_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":586_c1" to=":586_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":586_c2" to=":586_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":586_w0" to=":586_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":586_w0" to="911" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-915" to=":586_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":586_w1" to=":586_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":586_w1" to="915" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="587" to=":586_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":586_w2" to=":586_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":586_w2" to="-587" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-911" to=":586_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":592_c0" to=":592_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":592_c1" to=":592_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":592_c2" to=":592_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":592_w0" to=":592_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":592_w0" to="920" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="593" to=":592_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":592_w1" to=":592_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":592_w1" to="-593" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-928" to=":592_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":592_w2" to=":592_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":592_w2" to="928" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-920" to=":592_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":594_c0" to=":594_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":594_c1" to=":594_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":594_c2" to=":594_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":594_w0" to=":594_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":594_w0" to="-595" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-934" to=":594_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":594_w1" to=":594_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":594_w1" to="934" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-930" to=":594_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":594_w2" to=":594_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":594_w2" to="930" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="595" to=":594_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":603_w0" to="-604" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="604" to=":603_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":613_w0" to="-614" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="614" to=":613_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":665_c0" to=":665_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":665_w0" to="-666" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-942" to=":665_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":665_w1" to=":665_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":665_w1" to="942" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="666" to=":665_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":677_w0" to="-678" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="678" to=":677_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":681_w0" to="-682" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="682" to=":681_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":683_w0" to="-684" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="684" to=":683_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":687_w0" to="-688" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="688" to=":687_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":695_w0" to="-696" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="696" to=":695_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":8_c0" to=":8_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":8_c1" to=":8_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":8_c2" to=":8_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":8_w0" to=":8_c2" fromLane="0" toLane="0" tl="8" linkIndex="11" dir="s" state="M"/>
    <connection from=":8_w0" to="-9" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-43" to=":8_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":8_w1" to=":8_c0" fromLane="0" toLane="0" tl="8" linkIndex="9" dir="s" state="M"/>
    <connection from=":8_w1" to="43" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-45" to=":8_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":8_w2" to=":8_c1" fromLane="0" toLane="0" tl="8" linkIndex="10" dir="s" state="M"/>
    <connection from=":8_w2" to="45" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="9" to=":8_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":90_c0" to=":90_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":90_c1" to=":90_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":90_c2" to=":90_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":90_w0" to=":90_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":90_w0" to="-91" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-122" to=":90_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":90_w1" to=":90_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":90_w1" to="122" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-100" to=":90_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":90_w2" to=":90_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":90_w2" to="100" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="91" to=":90_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":914_w0" to="-915" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="915" to=":914_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":927_w0" to="-928" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="928" to=":927_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":929_w0" to="-930" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="930" to=":929_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":933_c0" to=":933_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":933_w0" to="-936" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="934" to=":933_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":933_w1" to=":933_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":933_w1" to="-934" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="936" to=":933_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":941_w0" to="-942" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="942" to=":941_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":99_c0" to=":99_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":99_w0" to="-100" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-307" to=":99_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":99_w1" to=":99_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":99_w1" to="307" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="100" to=":99_w1" fromLane="0" toLane="0" dir="s" state="M"/>
</net>
